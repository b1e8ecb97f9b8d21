"""A* over the edge-level road graph (docs/design.md §4 "Keypoints are densified ... by A*").

The graph. Nodes are the normal (non-internal) edges that passenger cars may use; there is an arc
e1 → e2 when at least one lane of e1 connects to a lane of e2 for vClass ``passenger`` (the
connection and both lanes allow it). Lane changes along an edge are free here, as in SUMO's own
routers; :mod:`cogtf_bench.planning.dense_route` picks the lanes afterwards so the needed
connection exists.

Costs (metres) are exactly sumolib's ``Net.getShortestPath`` semantics, so the two can be compared
one to one: a path's cost is the sum of ``edge.getLength()`` (SUMO's length of the edge's lane 0)
over all its edges, the first and the last included, plus, between consecutive edges, the length
of the shortest internal-lane chain (via lanes, following split internal lanes) among the allowed
connections.

The heuristic is consistent by construction: every edge has an anchor point (the end of its
lane 0 shape) and ``h(e) = r · |anchor(e) − anchor(goal)|`` with ``r = min(1, min over arcs of
cost(e1→e2) / |anchor(e1) − anchor(e2)|)``. The triangle inequality then gives
``h(e1) ≤ cost(e1→e2) + h(e2)``, so A* returns optimal paths; r is close to 1 on real nets.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

from cogtf_bench.world.road_network import RoadNetwork

VCLASS = "passenger"


class NoPathError(ValueError):
    """No passenger route exists between the two edges."""


@dataclass(frozen=True)
class EdgeGraph:
    """Successor lists with arc costs, edge lengths and heuristic anchors (all in metres)."""

    successors: dict[str, list[tuple[str, float]]]
    length: dict[str, float]
    anchor: dict[str, tuple[float, float]]
    heuristic_scale: float


def edge_graph(network: RoadNetwork) -> EdgeGraph:
    """The passenger edge graph of ``network`` (built once, cached on the network)."""
    graph = network.cache.get("astar_edge_graph")
    if graph is None:
        graph = network.cache["astar_edge_graph"] = _build_graph(network)
    return graph


def _via_chain_length(network: RoadNetwork, via_lane_id: str | None) -> float | None:
    """Length of an internal-lane chain starting at ``via_lane_id`` (None when there is none)."""
    if via_lane_id is None:
        return None
    total = 0.0
    lane_id: str | None = via_lane_id
    while lane_id is not None:
        total += network.lane(lane_id).length
        out = network.connections_from(lane_id)
        # sumolib follows the first outgoing connection of each internal lane; so do we.
        lane_id = out[0].via_lane_id if out else None
    return total


def _build_graph(network: RoadNetwork) -> EdgeGraph:
    net = network.sumo_net
    drivable = set(network.drivable_edges)
    length = {e: float(net.getEdge(e).getLength()) for e in network.drivable_edges}
    anchor = {}
    for edge_id in network.drivable_edges:
        x, y = network.edge_lanes(edge_id)[0].shape[-1]
        anchor[edge_id] = (float(x), float(y))
    successors: dict[str, list[tuple[str, float]]] = {}
    scale = 1.0
    for edge_id in network.drivable_edges:
        arcs = []
        for to_edge, conns in net.getEdge(edge_id).getAllowedOutgoing(VCLASS).items():
            to_id = to_edge.getID()
            if to_id not in drivable:
                continue
            via_costs = [_via_chain_length(network, c.getViaLaneID() or None) for c in conns]
            via_costs = [v for v in via_costs if v is not None]
            cost = length[to_id] + (min(via_costs) if via_costs else 0.0)
            arcs.append((to_id, cost))
            (ax, ay), (bx, by) = anchor[edge_id], anchor[to_id]
            distance = math.hypot(bx - ax, by - ay)
            if distance > 1e-9:
                scale = min(scale, cost / distance)
        arcs.sort()  # deterministic expansion order
        successors[edge_id] = arcs
    return EdgeGraph(successors, length, anchor, max(scale, 0.0))


def shortest_path(network: RoadNetwork, from_edge: str, to_edge: str) -> tuple[list[str], float]:
    """Shortest passenger path from ``from_edge`` to ``to_edge`` (both included) and its cost.

    The cost follows sumolib's ``getShortestPath(from, to, vClass="passenger")`` (see the module
    docstring). ``from_edge == to_edge`` gives ``([from_edge], length)``. Raises
    :class:`NoPathError` when ``to_edge`` is unreachable and KeyError for non-drivable edges.
    """
    graph = edge_graph(network)
    for edge_id in (from_edge, to_edge):
        if edge_id not in graph.length:
            raise KeyError(f"edge {edge_id!r} is not a drivable edge of {network.path.name}")
    gx, gy = graph.anchor[to_edge]
    scale = graph.heuristic_scale

    def heuristic(edge_id: str) -> float:
        x, y = graph.anchor[edge_id]
        return scale * math.hypot(gx - x, gy - y)

    start_cost = graph.length[from_edge]
    best = {from_edge: start_cost}
    parent: dict[str, str | None] = {from_edge: None}
    # Entries (f, g, tie counter, edge): the counter keeps heap order independent of edge ids.
    counter = 0
    frontier = [(start_cost + heuristic(from_edge), start_cost, counter, from_edge)]
    closed = set()
    while frontier:
        _, cost, _, edge_id = heapq.heappop(frontier)
        if edge_id in closed:
            continue
        if edge_id == to_edge:
            path = [edge_id]
            while parent[path[-1]] is not None:
                path.append(parent[path[-1]])
            return path[::-1], cost
        closed.add(edge_id)
        for next_id, step in graph.successors[edge_id]:
            if next_id in closed:
                continue
            new_cost = cost + step
            if new_cost < best.get(next_id, math.inf):
                best[next_id] = new_cost
                parent[next_id] = edge_id
                counter += 1
                heapq.heappush(
                    frontier, (new_cost + heuristic(next_id), new_cost, counter, next_id)
                )
    raise NoPathError(
        f"no passenger route from edge {from_edge!r} to {to_edge!r} in {network.path.name}"
    )


def path_cost(network: RoadNetwork, edges: list[str]) -> float:
    """Cost of a given edge sequence with the same semantics as :func:`shortest_path`."""
    graph = edge_graph(network)
    total = graph.length[edges[0]]
    for a, b in zip(edges, edges[1:], strict=False):
        steps = dict(graph.successors[a])
        if b not in steps:
            raise ValueError(f"edge {b!r} does not follow {a!r} for passenger cars")
        total += steps[b]
    return total
