"""The leaderboard criteria's map queries on a SUMO town (:class:`SumoRouteMap`).

It answers the :class:`~cogtf_bench.world.route_map.RouteMap` questions from the
:class:`~cogtf_bench.world.road_network.RoadNetwork` of a SUMO net, as CARLA's map queries answer
them for scenario_runner's criteria (:mod:`cogtf_bench.leaderboard.criteria` holds the rules): where the ego
is (the nearest driving lane, inside a junction or not, off the road or not), whether two lanes
carry one direction on across a node that only joins two roads, and which traffic-light stop
lines the ego's tail crosses with the signal its lane shows. Where these answers depart from
CARLA's, docs/conventions.md says so. World frame, metres, radians CCW from +x.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping

import cv2
import numpy as np

from cogtf_bench.geometry import segments_intersect
from cogtf_bench.world.road_network import JUNCTION, RoadNetwork
from cogtf_bench.world.route_map import RED_STATES, Crossing, LanePosition


class SumoRouteMap:
    """:class:`~cogtf_bench.world.route_map.RouteMap` on a SUMO town's road network.

    ``red_light_distance_m``: lights whose trigger (the mean of their stop-line centres) is
    farther from the ego's centre are not examined (``RunningRedLightTest``: 15 m).
    """

    def __init__(self, network: RoadNetwork, red_light_distance_m: float = 15.0) -> None:
        self.network = network
        self.red_lights = RedLightGeometry(network, red_light_distance_m)

    def lane_position(self, x: float, y: float, allowed_m: float = 1.3) -> LanePosition:
        return lane_position(self.network, x, y, allowed_m)

    def lanes_continue(self, lane_a: str, lane_b: str) -> bool:
        return lanes_continue(self.network, lane_a, lane_b)

    def stop_line_crossings(
        self,
        x: float,
        y: float,
        yaw: float,
        half_length: float,
        signals: Callable[[str], str],
        route_links: Mapping[str, int],
    ) -> list[Crossing]:
        return self.red_lights.crossings(x, y, yaw, half_length, signals, route_links)


def _project(shape: np.ndarray, x: float, y: float) -> tuple[float, float]:
    """(distance from (x, y) to the polyline ``shape``, heading of its nearest segment)."""
    best, yaw = math.inf, 0.0
    for (ax, ay), (bx, by) in zip(shape[:-1].tolist(), shape[1:].tolist(), strict=True):
        dx, dy = bx - ax, by - ay
        length2 = dx * dx + dy * dy
        if length2 == 0.0:
            continue
        u = min(1.0, max(0.0, ((x - ax) * dx + (y - ay) * dy) / length2))
        d = math.hypot(ax + u * dx - x, ay + u * dy - y)
        if d < best:
            best, yaw = d, math.atan2(dy, dx)
    return best, yaw


def lane_position(network: RoadNetwork, x: float, y: float, allowed_m: float = 1.3) -> LanePosition:
    """The ego centre's :class:`LanePosition` (world metres). On a lane or inside a junction the
    raster answers at once; off the road the nearest normal lane is searched, and a point within
    ``allowed_m`` of a junction's area counts as at that junction (SUMO's internal lanes leave
    parts of the junction area uncovered, CARLA's junction lanes do not)."""
    index = network.lane_at(x, y)
    if index == JUNCTION:
        return _at_junction(network, x, y)
    if index >= 0:
        lane = network.lanes[index]
        return LanePosition(lane.id, False, _project(lane.shape, x, y)[1], False)
    index, _, _ = network.nearest_lane(x, y)
    lane = network.lanes[index]
    distance, yaw = _project(lane.shape, x, y)
    if distance > 0.5 * lane.width + allowed_m:
        for k in range(8):
            a = k * math.pi / 4
            px, py = x + allowed_m * math.cos(a), y + allowed_m * math.sin(a)
            if network.lane_at(px, py) == JUNCTION:
                return _at_junction(network, px, py)
        return LanePosition(lane.id, False, yaw, True)
    return LanePosition(lane.id, False, yaw, False)


def _at_junction(network: RoadNetwork, x: float, y: float) -> LanePosition:
    return LanePosition("", True, 0.0, False, joins_roads=_in_road_join(network, x, y))


def _road_joins(network: RoadNetwork) -> list[tuple[np.ndarray, tuple[float, float, float, float]]]:
    """Outlines (and bounding boxes) of the nodes that join exactly two roads: the node's
    drivable edges lead to two other nodes only (cached on the network)."""
    joins = network.cache.get("road_joins")
    if joins is None:
        joins = []
        for node in network.sumo_net.getNodes():
            others = {
                (edge.getFromNode() if edge.getToNode() is node else edge.getToNode()).getID()
                for edge in node.getIncoming() + node.getOutgoing()
                if edge.getFunction() == "" and edge.allows("passenger")
            }
            shape = np.asarray([p[:2] for p in node.getShape() or []], dtype=np.float32)
            if len(others) == 2 and len(shape) >= 3:
                low, high = shape.min(axis=0), shape.max(axis=0)
                joins.append(
                    (shape, (float(low[0]), float(low[1]), float(high[0]), float(high[1])))
                )
        network.cache["road_joins"] = joins
    return joins


def _in_road_join(network: RoadNetwork, x: float, y: float, margin_m: float = 1.5) -> bool:
    """Whether (x, y) is in (or within ``margin_m`` of: internal lanes reach a little beyond the
    outline) a node that only joins two roads."""
    for shape, (x0, y0, x1, y1) in _road_joins(network):
        near = x0 - margin_m <= x <= x1 + margin_m and y0 - margin_m <= y <= y1 + margin_m
        if near and cv2.pointPolygonTest(shape, (float(x), float(y)), True) >= -margin_m:
            return True
    return False


def lanes_continue(network: RoadNetwork, lane_a: str, lane_b: str) -> bool:
    """Whether a lane of ``lane_a``'s edge connects to one of ``lane_b``'s edge or the other way
    round: the two lanes carry one direction of traffic on from one road to the next."""
    successors = network.cache.get("edge_successors")
    if successors is None:
        successors = {}
        for lane in network.lanes:
            if lane.function == "":
                targets = successors.setdefault(lane.edge_id, set())
                targets.update(network.lane(c.to_lane_id).edge_id
                               for c in network.connections_from(lane.id))  # fmt: skip
        network.cache["edge_successors"] = successors
    edge_a, edge_b = network.lane(lane_a).edge_id, network.lane(lane_b).edge_id
    return edge_b in successors.get(edge_a, ()) or edge_a in successors.get(edge_b, ())


class RedLightGeometry:
    """``RunningRedLightTest``'s geometry on a SUMO network: which lights the ego's tail crosses.

    A light is one approach of a traffic-light junction: the stop lines of one incoming edge,
    its trigger the mean of their centres (id ``"<tls_id>:<edge_id>"``). Per step, as the
    leaderboard: the tail segment runs from ``-0.8 * half_length`` to ``-(half_length + 1 m)``
    behind the ego's centre along its heading; a light is examined when its trigger is within
    ``distance_m`` (15 m) of the centre; its lane counts when the tail's far point is in that
    lane (nearest driving lane when off the road) and the ego heads along it (positive dot
    product); the tail then crosses the lane's stop line, 0.8 of the lane width centred on the
    lane end across it. Red or not is :class:`RedLightMonitor`'s call.
    """

    def __init__(self, network: RoadNetwork, distance_m: float = 15.0):
        self.network = network
        self.distance_m = distance_m
        groups: dict[tuple[str, str], list] = {}
        for line in network.stop_lines:
            edge = network.lane(line.lane_id).edge_id
            groups.setdefault((line.tls_id, edge), []).append(line)
        self._light_of: dict[str, tuple[str, float, float]] = {}
        offset = 0.0
        for (tls_id, edge), lines in groups.items():
            cx = sum(line.centre[0] for line in lines) / len(lines)
            cy = sum(line.centre[1] for line in lines) / len(lines)
            for line in lines:
                self._light_of[line.lane_id] = (f"{tls_id}:{edge}", cx, cy)
                offset = max(offset, math.hypot(line.centre[0] - cx, line.centre[1] - cy))
        self._reach = distance_m + offset

    def light_of(self, lane_id: str) -> tuple[str, float, float]:
        """(light id, trigger x, trigger y) of the approach a governed lane belongs to."""
        return self._light_of[lane_id]

    def crossings(
        self,
        x: float,
        y: float,
        yaw: float,
        half_length: float,
        signals: Callable[[str], str],
        route_links: Mapping[str, int],
    ) -> list[Crossing]:
        """``(light_id, lane_id, signal, trigger_x, trigger_y)`` for each light whose stop line
        the tail crosses at this step. ``signals(tls_id)`` is the junction's SUMO state string;
        ``signal`` the char of the link the route takes from that lane (``route_links``), or,
        off the route, red only when every link of the lane is red."""
        lines = self.network.stop_lines_near(x, y, self._reach)
        if not lines:
            return []
        c, s = math.cos(yaw), math.sin(yaw)
        close = (x - 0.8 * half_length * c, y - 0.8 * half_length * s)
        far = (x - (half_length + 1.0) * c, y - (half_length + 1.0) * s)
        tail_lane: str | None = None
        found: list[Crossing] = []
        for line in lines:
            light_id, lx, ly = self._light_of[line.lane_id]
            if (lx - x) ** 2 + (ly - y) ** 2 > self.distance_m**2:
                continue
            if c * math.cos(line.yaw) + s * math.sin(line.yaw) <= 0.0:
                continue
            if tail_lane is None:
                tail_lane = lane_position(self.network, far[0], far[1]).lane_id
            if tail_lane != line.lane_id:
                continue
            (ax, ay), (bx, by) = line.p0, line.p1
            mx, my = 0.5 * (ax + bx), 0.5 * (ay + by)
            hx, hy = 0.4 * (bx - ax), 0.4 * (by - ay)  # 0.4 lane widths each side of the centre
            if not segments_intersect(close, far, (mx - hx, my - hy), (mx + hx, my + hy)):
                continue
            state = signals(line.tls_id)
            link = route_links.get(line.lane_id)
            if link is not None:
                signal = state[link]
            else:
                chars = [state[i] for i in line.link_indices]
                signal = next((ch for ch in chars if ch not in RED_STATES), chars[0])
            found.append((light_id, line.lane_id, signal, lx, ly))
        return found
