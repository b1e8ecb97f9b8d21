"""Dense 1 m routes from sparse keypoints (docs/design.md §4 routes, §6 expert, §8 target-point rule).

``plan_route(network, keypoints)``:

1. Each keypoint (x, y, yaw) maps to the nearest passenger lane whose direction agrees with yaw
   (within 90°), and to a position along it.
2. A* (:mod:`cogtf_bench.planning.astar`) joins consecutive keypoints at edge level.
3. A small dynamic programme picks one entry and one exit lane per edge so that every needed
   lane connection exists, minimising lane changes (then keypoint-lane mismatch, then internal
   lane length). A lane change is a smooth lateral blend over ≈15 m (less on short edges),
   centred on the edge's driven part.
4. The lanes, blends and internal junction lanes are chained and resampled every 1 m
   (:func:`cogtf_bench.geometry.polyline_resample`).

Road options per point: LANE_FOLLOW on normal lanes; on internal lanes LEFT/RIGHT/STRAIGHT from
the SUMO connection direction when the junction offers a choice (the incoming edge leads to more
than one edge other than its turnaround), LANE_FOLLOW where it does not (a mere bend node);
CHANGE_LANE_LEFT/RIGHT over blends (SUMO lane index grows to the left).

The target point (the ONE rule for data collection, expert, training and testing): given the
index of the ego's progress along the dense route, the target point is the first sparse route
point at least ``min_distance`` (4 m) of route length ahead of it, falling back to the route's
last point; the command is that sparse point's road option (as TransFuser's planner hands out
(point, option) pairs of its downsampled global plan).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from cogtf_bench.geometry import polyline_resample
from cogtf_bench.planning.astar import NoPathError, shortest_path
from cogtf_bench.planning.road_option import DIRECTION_TO_OPTION, RoadOption
from cogtf_bench.world.road_network import Connection, Lane, RoadNetwork

SPACING = 1.0  # metres between dense route points
SPARSE_SPACING = 50.0  # metres: the longest gap between sparse points (TransFuser's value)
LANE_CHANGE_LENGTH = 15.0  # metres of one lateral lane-change blend on a long enough edge
MIN_LANE_CHANGE_LENGTH = 4.0
KEYPOINT_MAX_ANGLE = math.pi / 2  # a keypoint's lane must head within 90° of its yaw

Keypoint = tuple[float, float, float]  # x, y (world metres), yaw (radians CCW from +x)


@dataclass
class DenseRoute:
    """A route densified to points every 1 m, with per-point lanes and road options.

    All positions are world metres, yaw radians CCW from +x. ``sparse_indices`` index
    ``points`` and are the route's target points (see the module docstring for the rule).
    ``stop_lines`` lists (dense index nearest the stop line, tls id, link index, lane id) where the
    route leaves a signal-controlled lane into a junction.
    """

    points: np.ndarray  # (N, 2) float64
    yaw: np.ndarray  # (N,) float64
    road_options: np.ndarray  # (N,) int8, RoadOption values
    lane_ids: list[str]  # (N,) the lane each point lies on (the nearer one within a blend)
    cumulative: np.ndarray  # (N,) metres from the first point along the points
    edges: list[str]  # the normal edges driven, in order
    route_lane_ids: set[str]  # all lanes of those edges plus the internal lanes used
    sparse_indices: np.ndarray  # (S,) int64, increasing, first and last point included
    stop_lines: list[tuple[int, str, int, str]]
    keypoint_indices: list[int] = field(default_factory=list)  # dense index of each keypoint

    @property
    def length(self) -> float:
        """Route length in metres (along the dense points)."""
        return float(self.cumulative[-1])

    def __len__(self) -> int:
        return len(self.points)

    @cached_property
    def _sparse_cumulative(self) -> np.ndarray:
        # Route metres of the sparse points; asked for every step, computed once.
        return self.cumulative[self.sparse_indices]

    def target_point_index(self, progress_index: int, min_distance: float = 4.0) -> int:
        """Dense index of the target point: the first sparse point ≥ ``min_distance`` metres of
        route length beyond ``progress_index``; the last point when none is that far."""
        goal = self.cumulative[progress_index] + min_distance
        k = int(np.searchsorted(self._sparse_cumulative, goal - 1e-9, side="left"))
        return int(self.sparse_indices[min(k, len(self.sparse_indices) - 1)])

    def command_at(self, sparse_index: int) -> RoadOption:
        """The command handed out with the target point at dense index ``sparse_index``."""
        return RoadOption(int(self.road_options[sparse_index]))

    def locate(self, x: float, y: float, start: int = 0, window: float = 50.0) -> int:
        """Index of the dense point nearest (x, y) among those from ``start`` to ``window`` m on."""
        end = int(np.searchsorted(self.cumulative, self.cumulative[start] + window, side="right"))
        chunk = self.points[start : max(end, start + 1)]
        return start + int(np.argmin((chunk[:, 0] - x) ** 2 + (chunk[:, 1] - y) ** 2))


@dataclass(frozen=True)
class _Visit:
    """One normal edge on the route, driven from fraction f0 to f1 of its length."""

    edge_id: str
    f0: float
    f1: float


def map_keypoint(network: RoadNetwork, keypoint: Keypoint) -> tuple[Lane, float]:
    """The passenger lane for a keypoint and the fraction (0..1) of its length where it lies."""
    x, y, yaw = keypoint
    index, position, _ = network.nearest_lane(x, y, yaw=yaw, max_angle=KEYPOINT_MAX_ANGLE)
    lane = network.lanes[index]
    return lane, min(max(position / lane.length, 0.0), 1.0) if lane.length > 0 else 0.0


def plan_route(network: RoadNetwork, keypoints: list[Keypoint]) -> DenseRoute:
    """Densify ``keypoints`` (≥ 2, world x/y metres and yaw radians) into a :class:`DenseRoute`.

    Raises ValueError (naming the keypoints) when a keypoint has no lane or no route joins two.
    """
    if len(keypoints) < 2:
        raise ValueError(f"a route needs at least two keypoints, got {len(keypoints)}")
    mapped = [map_keypoint(network, kp) for kp in keypoints]
    visits, keypoint_visit = _edge_visits(network, mapped, keypoints)
    lanes = _choose_lanes(network, visits, mapped[0][0], mapped[-1][0])
    return _assemble(network, visits, lanes, keypoint_visit, keypoints)


# ------------------------------------------------------------------------------ edge sequence
def _edge_visits(
    network: RoadNetwork, mapped: list[tuple[Lane, float]], keypoints: list[Keypoint]
) -> tuple[list[_Visit], list[int]]:
    edges: list[str] = [mapped[0][0].edge_id]
    keypoint_visit = [0]
    for k in range(1, len(mapped)):
        (lane_a, f_a), (lane_b, f_b) = mapped[k - 1], mapped[k]
        a, b = lane_a.edge_id, lane_b.edge_id
        try:
            if a == b and f_b >= f_a:
                segment = [a]
            elif a == b:
                segment = _loop_path(network, a)
            else:
                segment, _ = shortest_path(network, a, b)
        except NoPathError as error:
            raise ValueError(
                f"no route from keypoint {k - 1} {keypoints[k - 1]} to keypoint {k} "
                f"{keypoints[k]}: {error}"
            ) from None
        edges.extend(segment[1:])
        keypoint_visit.append(len(edges) - 1)
    visits = []
    for i, edge_id in enumerate(edges):
        f0 = mapped[0][1] if i == 0 else 0.0
        f1 = mapped[-1][1] if i == len(edges) - 1 else 1.0
        visits.append(_Visit(edge_id, f0, f1))
    return visits, keypoint_visit


def _loop_path(network: RoadNetwork, edge_id: str) -> list[str]:
    """Shortest way from an edge back onto itself (a keypoint behind the previous on one edge)."""
    from cogtf_bench.planning.astar import edge_graph

    best: tuple[float, list[str]] | None = None
    for next_id, step in edge_graph(network).successors[edge_id]:
        try:
            path, cost = shortest_path(network, next_id, edge_id)
        except NoPathError:
            continue
        if best is None or cost + step < best[0]:
            best = (cost + step, [edge_id, *path])
    if best is None:
        raise NoPathError(f"edge {edge_id!r} cannot be re-entered")
    return best[1]


# ------------------------------------------------------------------------------ lane choice
def _passenger_lanes(network: RoadNetwork, edge_id: str) -> list[Lane]:
    return [lane for lane in network.edge_lanes(edge_id) if lane.allows_passenger]


def _choose_lanes(
    network: RoadNetwork, visits: list[_Visit], first_lane: Lane, last_lane: Lane
) -> list[tuple[Lane, Lane, Connection | None]]:
    """Per visit (entry lane, exit lane, connection to the next visit's entry lane)."""
    inf = math.inf
    # cost[k][entry lane id] = (cost, back pointer (prev entry id, prev exit id, connection)).
    layers: list[dict[str, tuple[float, tuple | None]]] = []
    first = {}
    for lane in _passenger_lanes(network, visits[0].edge_id):
        first[lane.id] = (2.0 * abs(lane.lane_index - first_lane.lane_index), None)
    layers.append(first)
    for k in range(len(visits) - 1):
        nxt_edge = visits[k + 1].edge_id
        layer: dict[str, tuple[float, tuple | None]] = {}
        for entry_id, (entry_cost, _) in layers[k].items():
            if entry_cost == inf:
                continue
            entry = network.lane(entry_id)
            for exit_lane in _passenger_lanes(network, visits[k].edge_id):
                changes = abs(exit_lane.lane_index - entry.lane_index)
                for conn in network.connections_from(exit_lane.id):
                    to_lane = network.lane(conn.to_lane_id)
                    if to_lane.edge_id != nxt_edge or not to_lane.allows_passenger:
                        continue
                    via_length = _via_length(network, conn)
                    cost = entry_cost + changes + 1e-4 * via_length
                    if cost < layer.get(to_lane.id, (inf, None))[0]:
                        layer[to_lane.id] = (cost, (entry_id, exit_lane.id, conn))
        if not layer:
            raise ValueError(f"no lane connection from edge {visits[k].edge_id!r} to {nxt_edge!r}")
        layers.append(layer)
    # Last visit: its entry lane may still change towards the final keypoint's lane.
    best = None
    for entry_id, (entry_cost, _) in layers[-1].items():
        entry = network.lane(entry_id)
        for exit_lane in _passenger_lanes(network, visits[-1].edge_id):
            cost = (
                entry_cost
                + abs(exit_lane.lane_index - entry.lane_index)
                + 0.5 * abs(exit_lane.lane_index - last_lane.lane_index)
            )
            if best is None or cost < best[0]:
                best = (cost, entry_id, exit_lane.id)
    assert best is not None
    chosen: list[tuple[Lane, Lane, Connection | None]] = []
    entry_id, exit_id, conn = best[1], best[2], None
    for k in range(len(visits) - 1, -1, -1):
        chosen.append((network.lane(entry_id), network.lane(exit_id), conn))
        back = layers[k][entry_id][1]
        if back is None:
            break
        entry_id, exit_id, conn = back
    return chosen[::-1]


def _via_chain(network: RoadNetwork, conn: Connection) -> list[Lane]:
    """The internal lanes a connection crosses the junction on (split internal lanes followed)."""
    chain = []
    lane_id = conn.via_lane_id
    while lane_id is not None:
        lane = network.lane(lane_id)
        chain.append(lane)
        out = network.connections_from(lane_id)
        lane_id = out[0].via_lane_id if out else None
    return chain


def _via_length(network: RoadNetwork, conn: Connection) -> float:
    return sum(lane.length for lane in _via_chain(network, conn))


# ------------------------------------------------------------------------------ geometry
def _shape_point(shape: np.ndarray, cumulative: np.ndarray, fraction: np.ndarray) -> np.ndarray:
    """Points at fractions of a polyline's length, (K, 2)."""
    stations = np.clip(fraction, 0.0, 1.0) * cumulative[-1]
    return np.stack(
        [
            np.interp(stations, cumulative, shape[:, 0]),
            np.interp(stations, cumulative, shape[:, 1]),
        ],
        axis=1,
    )


def _cumulative(shape: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])


def _lane_piece(lane: Lane, f0: float, f1: float) -> np.ndarray:
    """The part of a lane's centre line between fractions f0 < f1 of its length."""
    cum = _cumulative(lane.shape)
    total = cum[-1]
    if total <= 0:
        return lane.shape[:1].copy()
    inner = (cum > f0 * total + 1e-6) & (cum < f1 * total - 1e-6)
    ends = _shape_point(lane.shape, cum, np.array([f0, f1]))
    return np.vstack([ends[:1], lane.shape[inner], ends[1:]])


def _blend_piece(a: Lane, b: Lane, f0: float, f1: float) -> np.ndarray:
    """A smooth lateral move from lane a to the adjacent lane b between fractions f0 and f1."""
    length = (f1 - f0) * a.length
    count = max(int(math.ceil(length / 0.5)), 2) + 1
    t = np.linspace(0.0, 1.0, count)
    fractions = f0 + t * (f1 - f0)
    pa = _shape_point(a.shape, _cumulative(a.shape), fractions)
    pb = _shape_point(b.shape, _cumulative(b.shape), fractions)
    w = (3 * t * t - 2 * t * t * t)[:, None]  # smoothstep: zero lateral speed at both ends
    return (1 - w) * pa + w * pb


@dataclass
class _Piece:
    points: np.ndarray
    option: RoadOption
    lane_id: str
    second_lane_id: str | None = None  # blends: the lane they end on


def _edge_has_choice(network: RoadNetwork, edge_id: str) -> bool:
    """Whether a driver on ``edge_id`` chooses between several onward edges (a real junction)."""
    targets = set()
    for lane in _passenger_lanes(network, edge_id):
        for conn in network.connections_from(lane.id):
            to_lane = network.lane(conn.to_lane_id)
            if conn.direction != "t" and to_lane.allows_passenger:
                targets.add(to_lane.edge_id)
    return len(targets) > 1


def _assemble(
    network: RoadNetwork,
    visits: list[_Visit],
    lanes: list[tuple[Lane, Lane, Connection | None]],
    keypoint_visit: list[int],
    keypoints: list[Keypoint],
) -> DenseRoute:
    """The dense route of the planned edge visits: their lane pieces chained, resampled every
    SPACING m and labelled (road option, lane id), with stop lines and keypoint indices."""
    pieces, stop_marks, visit_pieces = _route_pieces(network, visits, lanes)
    raw_points, labels, piece_end_station = _chain(pieces)
    points, stations, piece_of = _resample(raw_points, labels)
    options, lane_ids = _labels(pieces, piece_of, stations, piece_end_station)
    d = np.hypot(*np.diff(points, axis=0).T)
    cumulative = np.concatenate([[0.0], np.cumsum(d)])
    stop_lines = [
        (_nearest_station(stations, piece_end_station[p]), tls, link, lane_id)
        for p, tls, link, lane_id in stop_marks
    ]
    keypoint_indices = _keypoint_indices(
        points, stations, piece_end_station, visit_pieces, keypoint_visit, keypoints
    )
    route_lane_ids: set[str] = set()
    for visit in visits:
        route_lane_ids.update(lane.id for lane in network.edge_lanes(visit.edge_id))
    route_lane_ids.update(p.lane_id for p in pieces if network.lane(p.lane_id).is_internal)
    return DenseRoute(
        points=points,
        yaw=_headings(points),
        road_options=options,
        lane_ids=lane_ids,
        cumulative=cumulative,
        edges=[v.edge_id for v in visits],
        route_lane_ids=route_lane_ids,
        sparse_indices=_sparse_indices(options, cumulative),
        stop_lines=stop_lines,
        keypoint_indices=keypoint_indices,
    )


def _route_pieces(
    network: RoadNetwork,
    visits: list[_Visit],
    lanes: list[tuple[Lane, Lane, Connection | None]],
) -> tuple[list[_Piece], list[tuple[int, str, int, str]], list[tuple[int, int]]]:
    """The pieces of every edge visit and of the junction lanes after it; the stop marks (piece
    index whose end is the stop line, tls id, link index, lane id); per visit its first and last
    piece on the edge."""
    pieces: list[_Piece] = []
    stop_marks: list[tuple[int, str, int, str]] = []
    visit_pieces: list[tuple[int, int]] = []
    for visit, (entry, exit_lane, conn) in zip(visits, lanes, strict=True):
        first_piece = len(pieces)
        pieces.extend(_edge_pieces(network, visit, entry, exit_lane))
        visit_pieces.append((first_piece, len(pieces) - 1))
        if conn is None:
            continue
        if conn.tls_id is not None:
            stop_marks.append((len(pieces) - 1, conn.tls_id, conn.link_index, exit_lane.id))
        turn = _edge_has_choice(network, visit.edge_id)
        option = DIRECTION_TO_OPTION[conn.direction] if turn else RoadOption.LANE_FOLLOW
        for via in _via_chain(network, conn):
            pieces.append(_Piece(via.shape.copy(), option, via.id))
    return pieces, stop_marks, visit_pieces


def _edge_pieces(network: RoadNetwork, visit: _Visit, entry: Lane, exit_lane: Lane) -> list[_Piece]:
    """One visit's stretch of its edge: the entry lane, or, when the exit lane differs, lane
    following, one blended lane change per lane crossed (centred on the stretch), lane following."""
    f0, f1 = visit.f0, visit.f1
    changes = exit_lane.lane_index - entry.lane_index
    if changes == 0:
        return [_Piece(_lane_piece(entry, f0, f1), RoadOption.LANE_FOLLOW, entry.id)]
    step = 1 if changes > 0 else -1
    option = RoadOption.CHANGE_LANE_LEFT if step > 0 else RoadOption.CHANGE_LANE_RIGHT
    driven = max((f1 - f0) * entry.length, 1e-6)
    blend = min(LANE_CHANGE_LENGTH, max(MIN_LANE_CHANGE_LENGTH, 0.6 * driven / abs(changes)))
    blend = min(blend, driven / abs(changes))
    start = f0 + (driven - blend * abs(changes)) / 2 / entry.length
    current = entry
    edge_lanes = network.edge_lanes(visit.edge_id)
    pieces = [_Piece(_lane_piece(current, f0, start), RoadOption.LANE_FOLLOW, current.id)]
    cursor = start
    for _ in range(abs(changes)):
        target = edge_lanes[current.lane_index + step]
        end = cursor + blend / entry.length
        pieces.append(
            _Piece(_blend_piece(current, target, cursor, end), option, current.id, target.id)
        )
        current, cursor = target, end
    pieces.append(_Piece(_lane_piece(current, cursor, f1), RoadOption.LANE_FOLLOW, current.id))
    return pieces


def _chain(pieces: list[_Piece]) -> tuple[np.ndarray, list[int], list[float]]:
    """The pieces as one polyline without repeated points: its vertices (world frame, m), each
    vertex's piece index, and the station (m) at which each piece ends. A vertex carries its
    piece's label and the segment ending at a vertex belongs to that vertex's piece."""
    raw, labels, piece_end_station = [], [], []
    total = 0.0
    last = None
    for index, piece in enumerate(pieces):
        pts = piece.points
        if last is not None and len(pts) and np.hypot(*(pts[0] - last)) < 1e-6:
            pts = pts[1:]
        for p in pts:
            if last is not None:
                step = float(np.hypot(*(p - last)))
                if step < 1e-9:
                    continue
                total += step
            raw.append(p)
            labels.append(index)
            last = p
        piece_end_station.append(total)
    return np.asarray(raw), labels, piece_end_station


def _resample(
    raw_points: np.ndarray, labels: list[int]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The polyline every SPACING m: the points, their stations (m) and their piece indices."""
    raw_cum = _cumulative(raw_points)
    points = polyline_resample(raw_points, SPACING)
    # polyline_resample places point i at station i * SPACING, the last one at the total length.
    stations = np.minimum(np.arange(len(points)) * SPACING, raw_cum[-1])
    stations[-1] = raw_cum[-1]
    vertex = np.clip(np.searchsorted(raw_cum, stations, side="left"), 0, len(raw_cum) - 1)
    return points, stations, np.asarray(labels)[vertex]


def _labels(
    pieces: list[_Piece], piece_of: np.ndarray, stations: np.ndarray, piece_end_station: list[float]
) -> tuple[np.ndarray, list[str]]:
    """Each dense point's road option and lane id; on a lane change the lane switches to the
    target lane at the change's middle."""
    options = np.empty(len(piece_of), dtype=np.int8)
    lane_ids: list[str] = []
    for i, piece_index in enumerate(piece_of):
        piece = pieces[piece_index]
        options[i] = int(piece.option)
        if piece.second_lane_id is None:
            lane_ids.append(piece.lane_id)
        else:
            start = piece_end_station[piece_index - 1] if piece_index else 0.0
            middle = 0.5 * (start + piece_end_station[piece_index])
            lane_ids.append(piece.lane_id if stations[i] < middle else piece.second_lane_id)
    return options, lane_ids


def _keypoint_indices(
    points: np.ndarray,
    stations: np.ndarray,
    piece_end_station: list[float],
    visit_pieces: list[tuple[int, int]],
    keypoint_visit: list[int],
    keypoints: list[Keypoint],
) -> list[int]:
    """The dense index of each keypoint: the first and last point for the ends, and for an inner
    keypoint the nearest dense point on the stretch of its edge visit."""
    indices = [0]
    for kp in range(1, len(keypoints) - 1):
        first, last = visit_pieces[keypoint_visit[kp]]
        lo = _nearest_station(stations, piece_end_station[first - 1] if first else 0.0)
        hi = _nearest_station(stations, piece_end_station[last]) + 1
        x, y = keypoints[kp][:2]
        chunk = points[lo:hi]
        indices.append(lo + int(np.argmin((chunk[:, 0] - x) ** 2 + (chunk[:, 1] - y) ** 2)))
    indices.append(len(points) - 1)
    return indices


def _nearest_station(stations: np.ndarray, value: float) -> int:
    return int(np.argmin(np.abs(stations - value)))


def _headings(points: np.ndarray) -> np.ndarray:
    if len(points) < 2:
        return np.zeros(len(points))
    forward = np.empty_like(points)
    forward[1:-1] = points[2:] - points[:-2]
    forward[0] = points[1] - points[0]
    forward[-1] = points[-1] - points[-2]
    return np.arctan2(forward[:, 1], forward[:, 0])


def _sparse_indices(options: np.ndarray, cumulative: np.ndarray) -> np.ndarray:
    """First point, each point where the option changes, one every 50 m since the last, last."""
    keep = [0]
    for i in range(1, len(options)):
        if options[i] != options[i - 1] or cumulative[i] - cumulative[keep[-1]] >= SPARSE_SPACING:
            keep.append(i)
    if keep[-1] != len(options) - 1:
        keep.append(len(options) - 1)
    return np.asarray(keep, dtype=np.int64)
