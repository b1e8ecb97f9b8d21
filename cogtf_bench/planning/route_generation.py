"""Deterministic generation of the route sets and their scenarios (docs/design.md §4).

From each town's ``envs/<Town>/<Town>.net.xml``:

- ``town05_short``: 32 routes, keypoints 50 m of route before and after the centre of a
  signalised junction (≈100 m driven), a balanced mix of straight / left / right turns spread
  over the signalised junctions.
- ``town05_long``: 10 routes of 500–2100 m (target lengths with mean ≈1240 m, as CARLA's
  531–2101 m, mean 1230 m), random non-repeating drives through several signalised junctions,
  some also through unsignalised ones; one keypoint on every edge so the route is unambiguous.
- ``<town>_tiny`` (≈50 m, 64 routes) and ``<town>_short`` (100–300 m, 32 routes) for every
  other (training) town.
- ``<set>_scenarios.json`` for each set (schema in docs/routes_format.md).

Everything is driven by ``random.Random`` seeded from the set name, iterates in sorted order and
writes with fixed formatting, so two runs give byte-identical files.
"""

from __future__ import annotations

import math
import os
import random
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cogtf_bench.geometry import wrap_angle
from cogtf_bench.planning.dense_route import DenseRoute, plan_route
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.planning.route_files import (
    RouteDefinition,
    route_set_name,
    write_routes,
    write_scenarios,
)
from cogtf_bench.world.road_network import RoadNetwork

EVALUATION_TOWN = "Town05"
SHORT_COUNT = 32
LONG_COUNT = 10
LONG_TARGET_LENGTHS = (560.0, 740.0, 900.0, 1050.0, 1150.0, 1250.0, 1400.0, 1550.0, 1750.0, 2050.0)
TINY_COUNT, TINY_LENGTH = 64, 50.0
TRAINING_SHORT_COUNT, TRAINING_SHORT_RANGE = 32, (100.0, 300.0)
SHORT_HALF_LENGTH = 50.0  # metres of route before and after the junction centre
EGO_APPROACH_SPEED = 7.0  # m/s, the expert's cruise speed: used to time scenario vehicles
TURN_OPTIONS = (RoadOption.LEFT, RoadOption.RIGHT, RoadOption.STRAIGHT)


def _rng(name: str) -> random.Random:
    return random.Random(zlib.crc32(name.encode("utf-8")))


# ------------------------------------------------------------------------------ route analysis
@dataclass(frozen=True)
class JunctionCrossing:
    """Where a dense route crosses a junction on internal lanes (dense indices start..end)."""

    node_id: str
    start: int
    end: int
    option: RoadOption  # LEFT/RIGHT/STRAIGHT at a decision junction, LANE_FOLLOW at a bend
    signalised: bool
    in_lane: str
    out_lane: str


def junction_crossings(network: RoadNetwork, route: DenseRoute) -> list[JunctionCrossing]:
    """The junctions a route drives through, in order."""
    crossings = []
    i, n = 0, len(route.lane_ids)
    while i < n:
        lane = network.lane(route.lane_ids[i])
        if not lane.is_internal:
            i += 1
            continue
        j = i
        while j + 1 < n and network.lane(route.lane_ids[j + 1]).is_internal:
            j += 1
        node_id = lane.edge_id[1:].rsplit("_", 1)[0]
        in_lane = route.lane_ids[i - 1] if i > 0 else route.lane_ids[i]
        out_lane = route.lane_ids[j + 1] if j + 1 < n else route.lane_ids[j]
        signalised = any(c.tls_id for c in network.connections_from(in_lane))
        crossings.append(
            JunctionCrossing(
                node_id, i, j, RoadOption(int(route.road_options[i])), signalised, in_lane, out_lane
            )
        )
        i = j + 1
    return crossings


def _is_plain(network: RoadNetwork, route: DenseRoute, index: int) -> bool:
    """A point on a normal lane, outside lane-change blends: a good keypoint or trigger."""
    return (
        route.road_options[index] == RoadOption.LANE_FOLLOW
        and not network.lane(route.lane_ids[index]).is_internal
    )


def _plain_index_near(network: RoadNetwork, route: DenseRoute, index: int, reach: int = 15) -> int:
    for offset in range(reach + 1):
        for candidate in (index - offset, index + offset):
            if 0 <= candidate < len(route) and _is_plain(network, route, candidate):
                return candidate
    raise ValueError("no plain lane point near the requested index")


def _keypoint(route: DenseRoute, index: int) -> tuple[float, float, float]:
    x, y = route.points[index]
    return (round(float(x), 3), round(float(y), 3), float(route.yaw[index]))


def _index_at(route: DenseRoute, station: float) -> int:
    return int(np.clip(np.searchsorted(route.cumulative, station), 0, len(route) - 1))


def _lane_change_ok(route: DenseRoute, min_blend: float = 8.0) -> bool:
    """Reject routes whose lane changes are squeezed into very short blends."""
    options = route.road_options
    changing = (options == RoadOption.CHANGE_LANE_LEFT) | (options == RoadOption.CHANGE_LANE_RIGHT)
    i = 0
    while i < len(options):
        if changing[i]:
            j = i
            while j + 1 < len(options) and changing[j + 1]:
                j += 1
            if route.cumulative[j] - route.cumulative[i] < min_blend:
                return False
            i = j + 1
        else:
            i += 1
    return True


# ------------------------------------------------------------------------------ route sets
def _lane_for(network: RoadNetwork, edge_id: str):
    return next(lane for lane in network.edge_lanes(edge_id) if lane.allows_passenger)


def _edge_point(network: RoadNetwork, edge_id: str, fraction: float) -> tuple[float, float, float]:
    """A keypoint on the rightmost passenger lane of an edge at a fraction of its length."""
    lane = _lane_for(network, edge_id)
    shape = lane.shape
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])
    s = fraction * cum[-1]
    x, y = np.interp(s, cum, shape[:, 0]), np.interp(s, cum, shape[:, 1])
    k = int(np.clip(np.searchsorted(cum, s) - 1, 0, len(shape) - 2))
    dx, dy = shape[k + 1] - shape[k]
    return float(x), float(y), math.atan2(dy, dx)


def _successors(network: RoadNetwork, edge_id: str) -> list[tuple[str, str]]:
    """(next edge, direction) for passenger connections out of an edge, turnarounds excluded."""
    found = {}
    for lane in network.edge_lanes(edge_id):
        if not lane.allows_passenger:
            continue
        for conn in network.connections_from(lane.id):
            to_lane = network.lane(conn.to_lane_id)
            if conn.direction != "t" and to_lane.allows_passenger and not to_lane.is_internal:
                found.setdefault(to_lane.edge_id, conn.direction)
    return sorted(found.items())


def _predecessors(network: RoadNetwork, edge_id: str) -> list[tuple[str, str]]:
    found = []
    for other in network.drivable_edges:
        for to_edge, direction in _successors(network, other):
            if to_edge == edge_id:
                found.append((other, direction))
    return sorted(found)


def _edge_length(network: RoadNetwork, edge_id: str) -> float:
    return float(network.sumo_net.getEdge(edge_id).getLength())


def _short_routes(network: RoadNetwork, town: str, count: int) -> list[RouteDefinition]:
    """``count`` routes of ±50 m around a signalised junction, balanced over turn directions."""
    rng = _rng(f"{town}_short")
    candidates: dict[str, list[tuple[str, str, str, str]]] = {"s": [], "l": [], "r": []}
    for edge_id in sorted(network.drivable_edges):
        node = network.sumo_net.getEdge(edge_id).getToNode()
        if node.getType() != "traffic_light":
            continue
        for out_edge, direction in _successors(network, edge_id):
            key = direction.lower()
            if key in candidates:
                candidates[key].append((node.getID(), edge_id, out_edge, key))
    for key in candidates:
        rng.shuffle(candidates[key])
    uses: dict[str, int] = {}
    routes: list[RouteDefinition] = []
    order = ["s", "l", "r"]
    slot = 0
    while len(routes) < count and any(candidates.values()):
        key = order[slot % 3]
        slot += 1
        pool = candidates[key] or next(v for v in candidates.values() if v)
        # Spread over junctions: take the candidate at the least-used junction (stable order).
        pool.sort(key=lambda c: uses.get(c[0], 0))
        node_id, in_edge, out_edge, _ = pool.pop(0)
        keypoints = _around_junction(network, node_id, in_edge, out_edge)
        if keypoints is None:
            continue
        uses[node_id] = uses.get(node_id, 0) + 1
        routes.append(RouteDefinition(str(len(routes)), town, keypoints))
    return routes


def _around_junction(network, node_id, in_edge, out_edge):
    """Keypoints 50 m before and after the centre of ``node_id`` on in_edge → out_edge, or None."""
    chain = [in_edge, out_edge]
    ahead = 0.0
    while _edge_length(network, chain[0]) + ahead < SHORT_HALF_LENGTH + 40:
        preds = [e for e, d in _predecessors(network, chain[0]) if e not in chain]
        if not preds:
            return None
        ahead += _edge_length(network, chain[0])
        chain.insert(0, preds[0])
    behind = 0.0
    while _edge_length(network, chain[-1]) + behind < SHORT_HALF_LENGTH + 40:
        succ = [e for e, d in _successors(network, chain[-1]) if d == "s" and e not in chain]
        succ = succ or [e for e, d in _successors(network, chain[-1]) if e not in chain]
        if not succ:
            return None
        behind += _edge_length(network, chain[-1])
        chain.append(succ[0])
    try:
        keypoints = [_edge_point(network, chain[0], 0.05)]
        keypoints += [_edge_point(network, e, 0.5) for e in chain[1:-1]]
        keypoints.append(_edge_point(network, chain[-1], 0.95))
        draft = plan_route(network, keypoints)
    except ValueError:
        return None
    target = [c for c in junction_crossings(network, draft) if c.node_id == node_id]
    if not target:
        return None
    centre = 0.5 * (draft.cumulative[target[0].start] + draft.cumulative[target[0].end])
    try:
        i0 = _plain_index_near(network, draft, _index_at(draft, centre - SHORT_HALF_LENGTH))
        i1 = _plain_index_near(network, draft, _index_at(draft, centre + SHORT_HALF_LENGTH))
        keypoints = [_keypoint(draft, i0), _keypoint(draft, i1)]
        route = plan_route(network, keypoints)
    except ValueError:
        return None
    crossing = [c for c in junction_crossings(network, route) if c.option in TURN_OPTIONS]
    if (
        len(crossing) != 1
        or crossing[0].node_id != node_id
        or crossing[0].option != target[0].option
        or not 80.0 <= route.length <= 130.0
        or not _lane_change_ok(route)
    ):
        return None
    return keypoints


def _walk_routes(
    network: RoadNetwork,
    town: str,
    set_name: str,
    lengths: list[float],
    min_signalised: int = 0,
    want_unsignalised: int = 0,
) -> list[RouteDefinition]:
    """Random non-repeating drives of the given lengths; keypoints on every edge passed."""
    rng = _rng(set_name)
    edges = sorted(network.drivable_edges)
    routes: list[RouteDefinition] = []
    for number, length in enumerate(lengths):
        need_unsignalised = number < want_unsignalised
        for _attempt in range(400):
            keypoints = _random_drive(network, rng, edges, length)
            if keypoints is None:
                continue
            route = plan_route(network, keypoints)
            crossings = [c for c in junction_crossings(network, route) if c.option in TURN_OPTIONS]
            signalised = sum(c.signalised for c in crossings)
            unsignalised = sum(not c.signalised for c in crossings)
            if signalised < min_signalised or (need_unsignalised and unsignalised == 0):
                continue
            if abs(route.length - length) > max(10.0, 0.1 * length) or not _lane_change_ok(route):
                continue
            routes.append(RouteDefinition(str(number), town, keypoints))
            break
    return routes


def _random_drive(network, rng, edges, length):
    """Keypoints of a random drive of about ``length`` metres, or None if it got stuck."""
    chain = [rng.choice(edges)]
    first_length = _edge_length(network, chain[0])
    if rng.random() < 0.5:
        start_fraction = rng.uniform(0.05, 0.5)
    else:
        # Start shortly before the edge's end so that even short drives cross a junction.
        start_fraction = min(max(0.05, 1.0 - rng.uniform(10.0, 40.0) / first_length), 0.95)
    total = _edge_length(network, chain[0]) * (1 - start_fraction)
    while total < length + 30.0:
        options = [e for e, _ in _successors(network, chain[-1]) if e not in chain]
        if not options:
            return None
        chain.append(rng.choice(options))
        total += _edge_length(network, chain[-1])
    keypoints = [_edge_point(network, chain[0], start_fraction)]
    keypoints += [_edge_point(network, e, 0.35) for e in chain[1:-1]]
    keypoints.append(_edge_point(network, chain[-1], 0.95))
    try:
        draft = plan_route(network, keypoints)
    except ValueError:
        return None
    if draft.edges != chain or draft.length < length:
        return None
    try:
        end = _plain_index_near(network, draft, _index_at(draft, length))
        inner = [k for k in draft.keypoint_indices[1:-1] if k < end - 10]
        indices = [_plain_index_near(network, draft, i) for i in (0, *inner, end)]
    except ValueError:
        return None
    keypoints = [_keypoint(draft, i) for i in indices]
    try:
        route = plan_route(network, keypoints)
    except ValueError:
        return None
    if route.edges != draft.edges[: len(route.edges)]:
        return None
    return keypoints


# ------------------------------------------------------------------------------ scenarios
def _lateral_extent(network: RoadNetwork, point, yaw: float, edge_ids) -> tuple[float, float]:
    """Right and left road edges (metres along the left normal at ``point``) of passenger lanes."""
    nx, ny = -math.sin(yaw), math.cos(yaw)
    right, left = math.inf, -math.inf
    for edge_id in edge_ids:
        for lane in network.edge_lanes(edge_id):
            if not lane.allows_passenger:
                continue
            d = lane.shape - point
            k = int(np.argmin(np.hypot(d[:, 0], d[:, 1])))
            offset = float(d[k, 0] * nx + d[k, 1] * ny)
            right = min(right, offset - lane.width / 2)
            left = max(left, offset + lane.width / 2)
    return right, left


def _reverse_edge(network: RoadNetwork, edge_id: str) -> list[str]:
    edge = network.sumo_net.getEdge(edge_id)
    for other in edge.getToNode().getOutgoing():
        back = other.getToNode() == edge.getFromNode() and other.getFunction() == ""
        if back and other.allows("passenger"):
            return [other.getID()]
    return []


def _xy(x: float, y: float) -> list[float]:
    return [round(float(x), 2), round(float(y), 2)]


def _approach_vehicle(
    network, route, crossing, relation: str, speed: float, ignore_red: bool, trigger: int
):
    """A vehicle going straight through the crossing's junction from a relative approach.

    relation: "left" (comes from the ego's left), "right" or "opposite". Its depart position
    is set so that at ``speed`` it reaches the junction when the ego, at 7 m/s from the trigger,
    does.
    """
    in_lane = network.lane(crossing.in_lane)
    ego_yaw = in_lane.end_yaw
    wanted = {"left": -math.pi / 2, "right": math.pi / 2, "opposite": math.pi}[relation]
    node = network.sumo_net.getNode(crossing.node_id)
    # Prefer going straight through; at a T-junction the side road can only turn, and its left
    # turn crosses the ego's path too.
    preference = {"s": 0, "l": 1, "L": 1, "r": 2, "R": 2}
    best = None
    for edge in sorted(node.getIncoming(), key=lambda e: e.getID()):
        edge_id = edge.getID()
        if edge_id not in network.drivable_edges or edge_id == in_lane.edge_id:
            continue
        yaw = _lane_for(network, edge_id).end_yaw
        error = abs(wrap_angle(yaw - ego_yaw - wanted))
        if error > math.radians(35):
            continue
        for lane in network.edge_lanes(edge_id):
            if not lane.allows_passenger:
                continue
            for conn in network.connections_from(lane.id):
                rank = preference.get(conn.direction)
                target = network.lane(conn.to_lane_id)
                # Pedestrian connections (to walking areas) are in the graph too: not a way out.
                if rank is None or target.function != "" or not target.allows_passenger:
                    continue
                key = (rank, error)
                if best is None or key < best[0]:
                    best = (key, edge_id, lane.lane_index, network.lane(conn.to_lane_id).edge_id)
    if best is None:
        return None
    _, edge_id, lane_index, out_edge = best
    ego_distance = route.cumulative[crossing.start] - route.cumulative[trigger]
    length = _edge_length(network, edge_id)
    depart = max(0.0, min(length - 5.0, length - speed * ego_distance / EGO_APPROACH_SPEED))
    return {
        "edges": [edge_id, out_edge],
        "lane": lane_index,
        "depart_pos": round(depart, 1),
        "speed": speed,
        "ignore_red_light": ignore_red,
    }


def _scenario(kind: str, route: DenseRoute, trigger: int, params: dict) -> dict:
    x, y = route.points[trigger]
    return {"type": kind, "trigger_index": int(trigger), "trigger": _xy(x, y), "params": params}


def _junction_scenario(network, route, crossing, kind, rng, trigger=None):
    if trigger is None:
        trigger = _index_at(route, max(0.0, route.cumulative[crossing.start] - 30.0))
    if kind == "S7":
        vehicle = _approach_vehicle(
            network, route, crossing, "left", 10.0, True, trigger
        ) or _approach_vehicle(network, route, crossing, "right", 10.0, True, trigger)
        vehicles = [vehicle] if vehicle else []
    elif kind == "S8":
        first = _approach_vehicle(network, route, crossing, "opposite", 9.0, False, trigger)
        vehicles = [first] if first else []
        if first and first["depart_pos"] >= 15.0:
            vehicles.append(dict(first, depart_pos=round(first["depart_pos"] - 15.0, 1)))
    elif kind in ("S9", "S10"):
        relation = "left" if kind == "S9" else rng.choice(["left", "right"])
        speed = 9.0 if kind == "S9" else 8.0
        vehicle = _approach_vehicle(
            network, route, crossing, relation, speed, False, trigger
        ) or _approach_vehicle(
            network,
            route,
            crossing,
            "right" if relation == "left" else "left",
            speed,
            False,
            trigger,
        )
        vehicles = [vehicle] if vehicle else []
    else:
        raise ValueError(kind)
    if not vehicles:
        return None
    return _scenario(kind, route, trigger, {"vehicles": vehicles})


def _s4_scenario(network, route, crossing, rng, trigger=None):
    exit_index = _index_at(route, route.cumulative[crossing.end] + 12.0)
    if exit_index >= len(route) - 2 or not _is_plain(network, route, exit_index):
        return None
    point = route.points[exit_index]
    yaw = float(route.yaw[exit_index])
    edge_id = network.lane(route.lane_ids[exit_index]).edge_id
    right, left = _lateral_extent(network, point, yaw, [edge_id, *_reverse_edge(network, edge_id)])
    nx, ny = -math.sin(yaw), math.cos(yaw)
    a = point + np.array([nx, ny]) * (right - 1.5)
    b = point + np.array([nx, ny]) * (left + 1.5)
    actor = rng.choice(["pedestrian", "bicycle"])
    params = {
        "actor": actor,
        "path": [_xy(*a), _xy(*b)],
        "speed": 1.4 if actor == "pedestrian" else 3.5,
    }
    if trigger is None:
        trigger = _index_at(route, max(0.0, route.cumulative[crossing.start] - 5.0))
    return _scenario("S4", route, trigger, params)


def _s3_scenario(network, route, trigger):
    car_index = _index_at(route, route.cumulative[trigger] + 25.0)
    end_index = _index_at(route, route.cumulative[trigger] + 32.0)
    if end_index >= len(route) - 1 or not all(
        _is_plain(network, route, i) for i in range(trigger, end_index + 1)
    ):
        return None
    lane = network.lane(route.lane_ids[car_index])
    if len({network.lane(route.lane_ids[i]).edge_id for i in range(trigger, end_index + 1)}) != 1:
        return None
    point = route.points[car_index]
    yaw = float(route.yaw[car_index])
    right, _ = _lateral_extent(network, point, yaw, [lane.edge_id])
    rightmost = min(la.lane_index for la in network.edge_lanes(lane.edge_id) if la.allows_passenger)
    length, width = 4.6, 1.9
    # Beside the kerb: in the right lane when the ego uses another lane, else on the verge.
    lateral = right + width / 2 + 0.3 if lane.lane_index != rightmost else right - width / 2 + 0.2
    ego_left = lane.width / 2
    fx, fy = math.cos(yaw), math.sin(yaw)
    nx, ny = -fy, fx
    car = point + np.array([nx, ny]) * lateral
    start = car + np.array([fx, fy]) * (length / 2 + 0.8)
    end = point + np.array([nx, ny]) * (ego_left + 1.5) + np.array([fx, fy]) * (length / 2 + 0.8)
    params = {
        "parked_vehicle": {
            "x": round(float(car[0]), 2),
            "y": round(float(car[1]), 2),
            "yaw": round(yaw, 4),
            "length": length,
            "width": width,
        },
        "walker_path": [_xy(*start), _xy(*end)],
        "walker_speed": 1.8,
        "start_delay_s": 0,
    }
    return _scenario("S3", route, trigger, params)


def _s1_scenario(network, route, station):
    trigger = _index_at(route, station)
    try:
        trigger = _plain_index_near(network, route, trigger)
    except ValueError:
        return None
    return _scenario("S1", route, trigger, {"duration_s": 1.5, "steer_noise_std": 0.15})


def _short_set_scenarios(network, routes, rng):
    """One scenario per short route, cycling through the types each turn direction allows."""
    cycles = {
        RoadOption.LEFT: ["S8", "S4", "S8", "S7"],
        RoadOption.RIGHT: ["S9", "S4", "S9", "S1"],
        RoadOption.STRAIGHT: ["S7", "S3", "S7", "S1"],
    }
    seen = {key: 0 for key in cycles}
    result = {}
    for definition, route in routes:
        crossing = next(c for c in junction_crossings(network, route) if c.option in TURN_OPTIONS)
        kinds = cycles[crossing.option]
        kind = kinds[seen[crossing.option] % len(kinds)]
        seen[crossing.option] += 1
        scenario = None
        for candidate in (kind, "S7", "S1"):
            scenario = _build(network, route, crossing, candidate, rng, 3.0)
            if scenario is not None:
                break
        result[definition.id] = [scenario] if scenario else []
    return result


def _build(network, route, crossing, kind, rng, s3_station):
    if kind in ("S7", "S8", "S9", "S10"):
        return _junction_scenario(network, route, crossing, kind, rng)
    if kind == "S4":
        return _s4_scenario(network, route, crossing, rng)
    if kind == "S3":
        return _s3_scenario(network, route, _index_at(route, s3_station))
    if kind == "S1":
        return _s1_scenario(network, route, 8.0)
    raise ValueError(kind)


def scenario_at(
    network: RoadNetwork, route: DenseRoute, kind: str, trigger: int, rng: random.Random
) -> dict | None:
    """A ``kind`` scenario (S1 … S10) triggered at dense index ``trigger`` of ``route``, with
    the parameters the generated sets use; None where this route cannot play it there.

    For triggers placed elsewhere (CARLA's trigger points): junction scenarios (S4, S7-S10) act
    at the route's next decision junction after the trigger, which must suit the type (S4: a
    turn; S7: signalised; S8/S9: a signalised left/right turn; S10: unsignalised); S1 moves its
    trigger to the nearest plain lane point; S3 needs a plain stretch on one edge ahead.
    """
    if kind == "S1":
        return _s1_scenario(network, route, float(route.cumulative[trigger]))
    if kind == "S3":
        return _s3_scenario(network, route, trigger)
    crossing = next(
        (
            c
            for c in junction_crossings(network, route)
            if c.start >= trigger and c.option in TURN_OPTIONS
        ),
        None,
    )
    if crossing is None:
        return None
    turn = crossing.option in (RoadOption.LEFT, RoadOption.RIGHT)
    suits = {
        "S4": turn,
        "S7": crossing.signalised,
        "S8": crossing.signalised and crossing.option == RoadOption.LEFT,
        "S9": crossing.signalised and crossing.option == RoadOption.RIGHT,
        "S10": not crossing.signalised,
    }
    if not suits[kind]:
        return None
    if kind == "S4":
        return _s4_scenario(network, route, crossing, rng, trigger)
    return _junction_scenario(network, route, crossing, kind, rng, trigger)


def _route_scenarios(network, route, rng, gap: float = 60.0, s1_probability: float = 1.0):
    """Scenarios along a longer route: one per decision junction (as its type allows), S3 on
    straight stretches between junctions, one S1, with triggers at least ``gap`` m apart."""
    events = []
    crossings = [c for c in junction_crossings(network, route) if c.option in TURN_OPTIONS]
    for crossing in crossings:
        if not crossing.signalised:
            choices = ["S10"]
        elif crossing.option == RoadOption.LEFT:
            choices = ["S8", "S8", "S4", "S7"]
        elif crossing.option == RoadOption.RIGHT:
            choices = ["S9", "S9", "S4", "S7"]
        else:
            choices = ["S7", "S7", None]
        kind = rng.choice(choices)
        if kind is not None:
            events.append((crossing, kind))
    scenarios = []
    for crossing, kind in events:
        built = _build(network, route, crossing, kind, rng, 0.0)
        if built is not None:
            scenarios.append(built)
    # Straight stretches: S3 (and one S1) where no junction event is near.
    with_s1 = rng.random() < s1_probability
    for station in np.arange(min(40.0, 0.2 * route.length), route.length - 35.0, 150.0):
        kind = "S1" if with_s1 and not any(s["type"] == "S1" for s in scenarios) else "S3"
        built = (
            _s1_scenario(network, route, float(station))
            if kind == "S1"
            else _s3_scenario(network, route, _index_at(route, float(station)))
        )
        if built is not None:
            scenarios.append(built)
    scenarios.sort(key=lambda s: s["trigger_index"])
    kept = []
    for scenario in scenarios:
        if not kept or (
            route.cumulative[scenario["trigger_index"]]
            - route.cumulative[kept[-1]["trigger_index"]]
            >= gap
        ):
            kept.append(scenario)
    return kept


# ------------------------------------------------------------------------------ entry point
def _town_nets(towns_root: Path) -> dict[str, Path]:
    nets = {}
    for folder in sorted(p for p in towns_root.iterdir() if p.is_dir()):
        net = folder / f"{folder.name}.net.xml"
        if net.is_file():
            nets[folder.name] = net
    return nets


def _write_set(routes_root: Path, name: str, network, definitions, scenario_fn) -> list[Path]:
    routes = [(d, plan_route(network, d.keypoints)) for d in definitions]
    scenarios = scenario_fn(routes)
    return [
        write_routes(routes_root / f"{name}.xml", definitions),
        write_scenarios(routes_root / f"{name}_scenarios.json", name, scenarios),
    ]


def build_routes(towns_root: str | os.PathLike, routes_root: str | os.PathLike) -> list[Path]:
    """Generate every route set and scenario file from the towns in ``towns_root``.

    Writes into ``routes_root`` and returns the written paths. Deterministic: the same towns
    give byte-identical files.
    """
    towns_root, routes_root = Path(towns_root), Path(routes_root)
    nets = _town_nets(towns_root)
    if not nets:
        raise FileNotFoundError(
            f"no <Town>/<Town>.net.xml under {towns_root}; build the towns first"
        )
    written: list[Path] = []
    for town, net_path in nets.items():
        network = RoadNetwork.load(net_path)
        if town == EVALUATION_TOWN:
            short = _short_routes(network, town, SHORT_COUNT)
            rng = _rng("town05_short_scenarios")
            written += _write_set(
                routes_root,
                "town05_short",
                network,
                short,
                lambda routes, rng=rng, net=network: _short_set_scenarios(net, routes, rng),
            )
            long = _walk_routes(
                network,
                town,
                "town05_long",
                list(LONG_TARGET_LENGTHS),
                min_signalised=3,
                want_unsignalised=5,
            )
            rng = _rng("town05_long_scenarios")
            written += _write_set(
                routes_root,
                "town05_long",
                network,
                long,
                lambda routes, rng=rng, net=network: {
                    d.id: _route_scenarios(net, r, rng) for d, r in routes
                },
            )
            continue
        rng = _rng(f"{town}_lengths")
        tiny = _walk_routes(network, town, f"{town}_tiny", [TINY_LENGTH] * TINY_COUNT)
        short_lengths = [
            round(rng.uniform(*TRAINING_SHORT_RANGE), 1) for _ in range(TRAINING_SHORT_COUNT)
        ]
        short = _walk_routes(network, town, f"{town}_short", short_lengths, min_signalised=0)
        for name, definitions in ((f"{town}_tiny", tiny), (f"{town}_short", short)):
            rng = _rng(f"{name}_scenarios")  # seeded by the historical name: files unchanged
            written += _write_set(
                routes_root,
                route_set_name(town, name.rsplit("_", 1)[1]),
                network,
                definitions,
                lambda routes, rng=rng, net=network: {
                    d.id: _route_scenarios(net, r, rng, gap=40.0, s1_probability=0.25)
                    for d, r in routes
                },
            )
    return written
