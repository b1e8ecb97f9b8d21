"""The route sets of the highway-env environments and their 1 m dense routes.

Routes are defined on highway-env's road graph (nodes and lanes, its frame) and densified here
into the same :class:`~cogtf_bench.planning.dense_route.DenseRoute` the SUMO towns use (world
frame, 1 m spacing, road options, sparse target points by the one rule of
:mod:`cogtf_bench.planning.dense_route`), so the criteria, the target point and every agent work
unchanged.

* ``highway_intersection``: 12 routes, each approach (south, west, north, east) × left, straight,
  right; 55 m before the junction to 40 m after it (about 110-120 m).
* ``highway_roundabout``: 12 routes, each entry × first (right), second (straight), third (left)
  exit, on the roundabout's outer lane; about 140-190 m.

Road options: LANE_FOLLOW on the approach and exit lanes; the junction part (the intersection's
turning lane, or the roundabout's ring) carries LEFT, RIGHT or STRAIGHT from the heading change
between the approach road and the exit road (> 45° to the left is LEFT, > 45° to the right is
RIGHT), as
CARLA's planner labels the waypoints inside a junction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from cogtf_bench.geometry import polyline_resample
from cogtf_bench.highway.frames import heading_to_yaw, points_to_world, wrap_angle
from cogtf_bench.planning.dense_route import SPACING, DenseRoute

# The sparse-point rule is the planner's; reusing it keeps one rule for every backend.
from cogtf_bench.planning.dense_route import _sparse_indices as sparse_indices
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.planning.route_files import RouteDefinition

LaneIndex = tuple[str, str, int]
SAMPLE_STEP = 0.25  # m between raw samples of a lane's centre line (resampled to 1 m after)
TURN_THRESHOLD = math.radians(45.0)

# Intersection nodes: o<k> outer, ir<k> inner entry, il<k> inner exit; k = 0 south, 1 west,
# 2 north, 3 east (highway-env's IntersectionEnv._make_road).
INTERSECTION_ARMS = ("south", "west", "north", "east")
# Roundabout arms counter-clockwise seen from above (the driving direction on the ring).
ROUNDABOUT_ARMS = ("south", "east", "north", "west")
RING_NODES = frozenset({"se", "ex", "ee", "nx", "ne", "wx", "we", "sx"})
RING_LANE = 1  # the outer ring lane (radius 24 m): the one the entries and exits join
EXIT_NAMES = ("first", "second", "third")


@dataclass(frozen=True)
class HighwayRoute:
    """A route on highway-env's graph: the node path, where it starts and ends (m along the
    first and the last lane), and which lane to drive on edges with several lanes."""

    id: str
    nodes: tuple[str, ...]
    start_s: float
    end_s: float
    lane: int = 0

    def lanes(self, network: Any) -> list[LaneIndex]:
        """The lane indices driven, in order."""
        result = []
        for a, b in zip(self.nodes[:-1], self.nodes[1:], strict=True):
            count = len(network.graph[a][b])
            result.append((a, b, self.lane if count > self.lane else 0))
        return result


def intersection_routes() -> list[HighwayRoute]:
    """Each approach × (left, straight, right), 55 m before to 40 m after the junction."""
    routes = []
    for k, arm in enumerate(INTERSECTION_ARMS):
        for turn, goal in (
            ("left", (k + 1) % 4),
            ("straight", (k + 2) % 4),
            ("right", (k - 1) % 4),
        ):
            nodes = (f"o{k}", f"ir{k}", f"il{goal}", f"o{goal}")
            routes.append(HighwayRoute(f"{arm}_{turn}", nodes, start_s=45.0, end_s=40.0))
    return routes


def roundabout_routes() -> list[HighwayRoute]:
    """Each entry × first, second, third exit, from 100 m before the ring to 30 m after it."""
    routes = []
    for k, arm in enumerate(ROUNDABOUT_ARMS):
        entry = arm[0]
        for n, name in enumerate(EXIT_NAMES):
            out = ROUNDABOUT_ARMS[(k + n + 1) % 4][0]
            # Approach, sine entry, the ring from the entry node to the exit node, sine exit, road.
            ring = [f"{entry}e"]
            order = ("se", "ex", "ee", "nx", "ne", "wx", "we", "sx")
            i = order.index(ring[0])
            while ring[-1] != f"{out}x":
                i = (i + 1) % len(order)
                ring.append(order[i])
            nodes = (f"{entry}er", f"{entry}es", *ring, f"{out}xs", f"{out}xr")
            routes.append(
                HighwayRoute(f"{arm}_{name}_exit", nodes, start_s=70.0, end_s=30.0, lane=RING_LANE)
            )
    return routes


ROUTE_SETS = {"highway_intersection": intersection_routes, "highway_roundabout": roundabout_routes}


def load_highway_routes(route_set: str) -> list[HighwayRoute]:
    """The routes of a highway-env route set, in order."""
    if route_set not in ROUTE_SETS:
        raise ValueError(
            f"unknown highway-env route set {route_set!r}; use one of {', '.join(ROUTE_SETS)}"
        )
    return ROUTE_SETS[route_set]()


def is_junction_edge(a: str, b: str) -> bool:
    """Whether lane a->b lies inside a junction (the intersection's interior or the ring)."""
    return a.startswith("ir") or (a in RING_NODES and b in RING_NODES)


def lane_id(index: LaneIndex) -> str:
    """A lane index as a string id ``from:to:i`` (the DenseRoute's lane ids)."""
    return f"{index[0]}:{index[1]}:{index[2]}"


def sample_lane(lane: Any, s0: float, s1: float, lateral: float = 0.0) -> np.ndarray:
    """World points (N, 2) along a highway-env lane from s0 to s1 m at ``lateral`` m (highway-env
    sign: positive to the driver's right)."""
    count = max(int(math.ceil((s1 - s0) / SAMPLE_STEP)), 1)
    stations = np.linspace(s0, s1, count + 1)
    return points_to_world([lane.position(float(s), lateral) for s in stations])


def build_dense_route(network: Any, route: HighwayRoute) -> DenseRoute:
    """The 1 m dense route of ``route`` on highway-env ``network`` (world frame)."""
    lanes = route.lanes(network)
    raw: list[np.ndarray] = []
    raw_junction: list[np.ndarray] = []
    for k, index in enumerate(lanes):
        lane = network.get_lane(index)
        s0 = route.start_s if k == 0 else 0.0
        s1 = route.end_s if k == len(lanes) - 1 else float(lane.length)
        points = sample_lane(lane, s0, s1)
        raw.append(points)
        raw_junction.append(np.full(len(points), is_junction_edge(*index[:2])))
    points = np.concatenate(raw)
    junction = np.concatenate(raw_junction)
    keep = np.concatenate([[True], np.hypot(*np.diff(points, axis=0).T) > 1e-6])
    points, junction = points[keep], junction[keep]
    raw_cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])

    dense = polyline_resample(points, SPACING)
    stations = np.minimum(np.arange(len(dense)) * SPACING, raw_cum[-1])
    stations[-1] = raw_cum[-1]
    vertex = np.clip(np.searchsorted(raw_cum, stations, side="left"), 0, len(raw_cum) - 1)
    in_junction = junction[vertex]
    yaw = _headings(dense)

    options = np.full(len(dense), int(RoadOption.LANE_FOLLOW), dtype=np.int8)
    inside = np.flatnonzero(in_junction)
    if len(inside):
        first, last = int(inside[0]), int(inside[-1])
        # Heading change from the approach road to the exit road (for the roundabout the ring
        # alone turns less than its exits do: the entry and exit lanes bend too).
        approach, leave = network.get_lane(lanes[0]), network.get_lane(lanes[-1])
        before = heading_to_yaw(approach.heading_at(approach.length))
        after = heading_to_yaw(leave.heading_at(0.0))
        turn = wrap_angle(after - before)
        if turn > TURN_THRESHOLD:
            option = RoadOption.LEFT
        elif turn < -TURN_THRESHOLD:
            option = RoadOption.RIGHT
        else:
            option = RoadOption.STRAIGHT
        options[first : last + 1] = int(option)

    # The lane of each dense point: the lane whose samples it came from.
    lane_of_raw = np.concatenate([np.full(len(r), k) for k, r in enumerate(raw)])[keep]
    lane_ids = [lane_id(lanes[int(k)]) for k in lane_of_raw[vertex]]
    route_lane_ids = {
        lane_id((a, b, i)) for a, b, _ in lanes for i in range(len(network.graph[a][b]))
    }
    cumulative = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(dense, axis=0).T))])
    return DenseRoute(
        points=dense,
        yaw=yaw,
        road_options=options,
        lane_ids=lane_ids,
        cumulative=cumulative,
        edges=[f"{a}:{b}" for a, b, _ in lanes],
        route_lane_ids=route_lane_ids,
        sparse_indices=sparse_indices(options, cumulative),
        stop_lines=[],  # no traffic lights in highway-env
        keypoint_indices=[0, len(dense) - 1],
    )


def _headings(points: np.ndarray) -> np.ndarray:
    forward = np.empty_like(points)
    forward[1:-1] = points[2:] - points[:-2]
    forward[0] = points[1] - points[0]
    forward[-1] = points[-1] - points[-2]
    return np.arctan2(forward[:, 1], forward[:, 0])


def route_definitions(network: Any, route_set: str, town: str) -> list[RouteDefinition]:
    """The route set as leaderboard-style route definitions (start and end keypoints, world
    frame), for tools that read route files (``write_routes``)."""
    definitions = []
    for route in load_highway_routes(route_set):
        dense = build_dense_route(network, route)
        keypoints = [
            (float(dense.points[i, 0]), float(dense.points[i, 1]), float(dense.yaw[i]))
            for i in (0, len(dense) - 1)
        ]
        definitions.append(RouteDefinition(route.id, town, keypoints))
    return definitions
