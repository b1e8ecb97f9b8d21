"""The road network of a town, read once from its SUMO ``.net.xml`` (docs/design.md §3-4).

Everything is in the world frame (SUMO network x/y, metres; towns are built with
``--offset.disable-normalization`` so net coordinates are world coordinates) and headings are
radians counter-clockwise from +x.

What it offers:

- ``lanes``: every lane of the net (normal, internal junction lanes, sidewalks, crossings and
  walking areas) as :class:`Lane` records, ``lane_index_of[lane_id]`` maps ids to indices.
- ``connections_from(lane_id)``: the lane-level graph (to lane, via internal lane, direction,
  traffic light, link index).
- ``stop_lines`` / ``stop_lines_near(x, y, r)``: the end cross-section of every lane governed by a
  traffic light.
- ``lane_at(x, y)``: an O(1) raster lookup of the drivable area. Conventions:

  * ``>= 0``: index into ``lanes`` of the normal (non-internal) passenger lane covering the point;
  * ``JUNCTION`` (-2): inside a junction (its shape or one of its internal passenger lanes);
  * ``OFF_ROAD`` (-1): anywhere else, including outside the raster bounds.

  Where a lane and a junction overlap, the lane wins; where two lanes touch, the one drawn last
  (higher index) wins, so results at a lane boundary are arbitrary within one raster cell.
- ``is_sidewalk_at(x, y)``: the same raster for sidewalks and walking areas (not crossings,
  which lie on the road).
- ``nearest_lane(x, y, yaw)``: the closest passenger lane, optionally one whose direction agrees
  with a heading; used to map route keypoints onto the network.

``RoadNetwork.load`` caches per path within a process: the net is read once per worker.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import sumolib

from cogtf_bench.geometry import buffer_polyline

OFF_ROAD = -1
JUNCTION = -2

# Raster resolution of lane_at() in metres per cell. 0.25 m keeps lane borders within a hand's
# width; nets too large for that fall back to a coarser grid (see _MAX_RASTER_CELLS).
RASTER_RESOLUTION = 0.25
_MAX_RASTER_CELLS = 40_000_000
# Cell size of the stop-line grid index (metres).
_STOP_LINE_CELL = 25.0

# SUMO's connection direction codes: s straight, l/r left/right, L/R partially left/right,
# t turnaround (SUMO also knows "invalid"; mapped to s).
DIRECTIONS = ("s", "l", "r", "t", "L", "R")


@dataclass(frozen=True)
class Lane:
    """One SUMO lane. ``shape`` is its centre line (M, 2) in world metres, in driving direction."""

    index: int
    id: str
    edge_id: str
    lane_index: int  # index on its edge, 0 = rightmost
    shape: np.ndarray
    width: float  # metres
    length: float  # metres (SUMO's length, which may differ slightly from the shape's)
    speed: float  # speed limit, m/s
    function: str  # "" normal, "internal", "crossing" or "walkingarea"
    is_internal: bool  # a junction-internal lane (function "internal")
    is_sidewalk: bool  # a normal lane that only pedestrians may use
    allows_passenger: bool

    @property
    def start_yaw(self) -> float:
        """Heading (radians, CCW from +x) of the first shape segment."""
        return _segment_yaw(self.shape, 0)

    @property
    def end_yaw(self) -> float:
        """Heading (radians, CCW from +x) of the last shape segment."""
        return _segment_yaw(self.shape, len(self.shape) - 2)


@dataclass(frozen=True)
class Connection:
    """A lane-to-lane link. ``via`` is the first internal lane crossing the junction (or None)."""

    to_lane_id: str
    via_lane_id: str | None
    direction: str  # one of DIRECTIONS
    tls_id: str | None
    link_index: int  # index in the traffic light's state string, -1 if unsignalised

    def __iter__(self):
        # Unpacks as the tuple (to_lane_id, via, direction, tls_id, link_index).
        return iter(
            (self.to_lane_id, self.via_lane_id, self.direction, self.tls_id, self.link_index)
        )


@dataclass(frozen=True)
class StopLine:
    """The end cross-section of a lane governed by a traffic light.

    ``p0``/``p1`` are the right and left end points (lane end ∓ width/2 across the lane), ``yaw``
    the lane heading at its end; ``link_indices`` are the TLS link indices of the lane's
    connections (a lane may feed several signal groups, e.g. straight and left).
    """

    lane_id: str
    tls_id: str
    link_indices: tuple[int, ...]
    p0: tuple[float, float]
    p1: tuple[float, float]
    yaw: float

    @property
    def centre(self) -> tuple[float, float]:
        return (0.5 * (self.p0[0] + self.p1[0]), 0.5 * (self.p0[1] + self.p1[1]))


@dataclass(frozen=True)
class Junction:
    """A SUMO junction (node). ``shape`` is its outline polygon (K, 2); K may be 0 for dead ends."""

    id: str
    type: str  # SUMO node type: "traffic_light", "priority", "dead_end", ...
    x: float
    y: float
    shape: np.ndarray
    tls_id: str | None


@dataclass
class RoadNetwork:
    """A town's lanes, lane graph, stop lines, junctions and raster lookups. Build with ``load``."""

    path: Path
    sumo_net: Any  # sumolib.net.Net, read with internal lanes and pedestrian connections
    lanes: list[Lane]
    lane_index_of: dict[str, int]
    drivable_edges: list[str]
    stop_lines: list[StopLine]
    junctions: list[Junction]
    bounds: tuple[float, float, float, float]  # x_min, y_min, x_max, y_max of all lane shapes
    _connections: dict[str, list[Connection]]
    _raster: np.ndarray  # (rows, cols) int16/int32 lane_at values
    _sidewalk_raster: np.ndarray  # (rows, cols) uint8
    _raster_origin: tuple[float, float]
    _raster_inv_res: float
    _stop_line_grid: dict[tuple[int, int], list[int]]
    # Derived structures other modules attach lazily (e.g. the A* edge graph), keyed by name.
    cache: dict[str, Any] = field(default_factory=dict)

    # ----------------------------------------------------------------------------- loading
    @classmethod
    def load(cls, net_path: str | os.PathLike) -> RoadNetwork:
        """Read ``net_path`` (cached per resolved path and modification time in this process)."""
        path = Path(net_path).resolve()
        key = (str(path), path.stat().st_mtime_ns)
        network = _CACHE.get(key)
        if network is None:
            network = _build(path)
            _CACHE[key] = network
        return network

    # ----------------------------------------------------------------------------- lanes
    def lane(self, lane_id: str) -> Lane:
        """The lane with SUMO id ``lane_id`` (KeyError names it if unknown)."""
        try:
            return self.lanes[self.lane_index_of[lane_id]]
        except KeyError:
            raise KeyError(f"lane {lane_id!r} is not in {self.path.name}") from None

    def edge_lanes(self, edge_id: str) -> list[Lane]:
        """The lanes of an edge, rightmost (lane index 0) first."""
        edge = self.sumo_net.getEdge(edge_id)
        return [self.lanes[self.lane_index_of[lane.getID()]] for lane in edge.getLanes()]

    @property
    def sidewalk_lanes(self) -> list[Lane]:
        """Normal lanes reserved for pedestrians."""
        return [lane for lane in self.lanes if lane.is_sidewalk]

    @property
    def crossings(self) -> list[Lane]:
        """Pedestrian crossings (lanes of function "crossing"), shape from one kerb to the other."""
        return [lane for lane in self.lanes if lane.function == "crossing"]

    @property
    def walking_areas(self) -> list[Lane]:
        return [lane for lane in self.lanes if lane.function == "walkingarea"]

    def connections_from(self, lane_id: str) -> list[Connection]:
        """Outgoing connections of a lane (normal or internal); empty for dead ends."""
        return self._connections.get(lane_id, [])

    # ----------------------------------------------------------------------------- point queries
    def lane_at(self, x: float, y: float) -> int:
        """Lane index of the passenger lane at world (x, y), ``JUNCTION`` or ``OFF_ROAD``."""
        ox, oy = self._raster_origin
        col = int((x - ox) * self._raster_inv_res)
        row = int((y - oy) * self._raster_inv_res)
        raster = self._raster
        if 0 <= row < raster.shape[0] and 0 <= col < raster.shape[1] and x >= ox and y >= oy:
            return int(raster[row, col])
        return OFF_ROAD

    def is_sidewalk_at(self, x: float, y: float) -> bool:
        """Whether world (x, y) lies on a sidewalk or walking area."""
        ox, oy = self._raster_origin
        col = int((x - ox) * self._raster_inv_res)
        row = int((y - oy) * self._raster_inv_res)
        raster = self._sidewalk_raster
        if 0 <= row < raster.shape[0] and 0 <= col < raster.shape[1] and x >= ox and y >= oy:
            return bool(raster[row, col])
        return False

    def stop_lines_near(self, x: float, y: float, radius: float) -> list[StopLine]:
        """Stop lines whose centre lies within ``radius`` metres of (x, y)."""
        cell = _STOP_LINE_CELL
        reach = int(math.ceil(radius / cell))
        cx, cy = int(math.floor(x / cell)), int(math.floor(y / cell))
        found = []
        r2 = radius * radius
        for i in range(cx - reach, cx + reach + 1):
            for j in range(cy - reach, cy + reach + 1):
                for index in self._stop_line_grid.get((i, j), ()):
                    line = self.stop_lines[index]
                    mx, my = line.centre
                    if (mx - x) ** 2 + (my - y) ** 2 <= r2:
                        found.append(line)
        return found

    def nearest_lane(
        self, x: float, y: float, yaw: float | None = None, max_angle: float = math.pi / 2
    ) -> tuple[int, float, float]:
        """The closest normal passenger lane to (x, y).

        With ``yaw`` given, only lanes whose local direction differs from it by less than
        ``max_angle`` radians count. Returns (lane index, distance along the lane in metres,
        lateral distance in metres); raises ValueError when no lane qualifies.
        """
        seg = self.cache.get("lane_segments")
        if seg is None:
            seg = self.cache["lane_segments"] = _lane_segments(self.lanes)
        lane_of, ax, ay, dx, dy, seg_len, s0, seg_yaw = seg
        length2 = np.maximum(seg_len * seg_len, 1e-12)
        t = np.clip(((x - ax) * dx + (y - ay) * dy) / length2, 0.0, 1.0)
        px, py = ax + t * dx, ay + t * dy
        dist = np.hypot(px - x, py - y)
        if yaw is not None:
            diff = np.abs((seg_yaw - yaw + math.pi) % (2 * math.pi) - math.pi)
            dist = np.where(diff < max_angle, dist, np.inf)
        best = int(np.argmin(dist))
        if not np.isfinite(dist[best]):
            raise ValueError(
                f"no passenger lane near ({x:.1f}, {y:.1f}) heading {yaw} in {self.path.name}"
            )
        lane = self.lanes[int(lane_of[best])]
        # Convert the shape station to SUMO lane position (they differ when length != shape length).
        shape_len = _polyline_length(lane.shape)
        station = float(s0[best] + t[best] * seg_len[best])
        position = station * (lane.length / shape_len if shape_len > 0 else 1.0)
        return lane.index, position, float(dist[best])


_CACHE: dict[tuple[str, int], RoadNetwork] = {}


# --------------------------------------------------------------------------------- building
def _build(path: Path) -> RoadNetwork:
    """Read a SUMO net with its internal lanes and pedestrian connections and derive every
    structure of :class:`RoadNetwork`."""
    net = sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)
    lanes = _read_lanes(net)
    connections = _read_connections(net)
    drivable_edges = [
        edge.getID()
        for edge in net.getEdges(withInternal=False)
        if edge.getFunction() == "" and edge.allows("passenger")
    ]
    stop_lines = _stop_lines(lanes, connections)
    junctions = _read_junctions(net)
    all_points = np.concatenate([lane.shape for lane in lanes]) if lanes else np.zeros((1, 2))
    margin = 10.0
    x_min, y_min = all_points.min(axis=0) - margin
    x_max, y_max = all_points.max(axis=0) + margin
    resolution = RASTER_RESOLUTION
    while ((x_max - x_min) / resolution) * ((y_max - y_min) / resolution) > _MAX_RASTER_CELLS:
        resolution *= 2
    origin = (float(x_min), float(y_min))
    raster, sidewalk = _rasterise(lanes, junctions, origin, resolution, x_max, y_max)

    return RoadNetwork(
        path=path,
        sumo_net=net,
        lanes=lanes,
        lane_index_of={lane.id: lane.index for lane in lanes},
        drivable_edges=drivable_edges,
        stop_lines=stop_lines,
        junctions=junctions,
        bounds=(
            float(x_min + margin),
            float(y_min + margin),
            float(x_max - margin),
            float(y_max - margin),
        ),
        _connections=connections,
        _raster=raster,
        _sidewalk_raster=sidewalk,
        _raster_origin=origin,
        _raster_inv_res=1.0 / resolution,
        _stop_line_grid=_stop_line_grid(stop_lines),
    )


def _read_lanes(net: Any) -> list[Lane]:
    """Every lane of the net, internal ones included, in SUMO's edge order (shapes world frame,
    m; a one-point shape doubled)."""
    lanes: list[Lane] = []
    for edge in net.getEdges(withInternal=True):
        function = edge.getFunction()
        for sumo_lane in edge.getLanes():
            shape = np.asarray(sumo_lane.getShape(), dtype=np.float64)[:, :2]
            if len(shape) == 1:
                shape = np.vstack([shape, shape])
            passenger = sumo_lane.allows("passenger")
            pedestrian_only = (
                function == ""
                and not passenger
                and sumo_lane.allows("pedestrian")
                and sumo_lane.getPermissions() <= {"pedestrian"}
            )
            lanes.append(
                Lane(
                    index=len(lanes),
                    id=sumo_lane.getID(),
                    edge_id=edge.getID(),
                    lane_index=sumo_lane.getIndex(),
                    shape=shape,
                    width=float(sumo_lane.getWidth()),
                    length=float(sumo_lane.getLength()),
                    speed=float(sumo_lane.getSpeed()),
                    function=function,
                    is_internal=function == "internal",
                    is_sidewalk=pedestrian_only,
                    allows_passenger=bool(passenger) and function in ("", "internal"),
                )
            )
    return lanes


def _read_connections(net: Any) -> dict[str, list[Connection]]:
    """The outgoing connections of every lane that has any, keyed by lane id."""
    connections: dict[str, list[Connection]] = {}
    for edge in net.getEdges(withInternal=True):
        for sumo_lane in edge.getLanes():
            out = []
            for conn in sumo_lane.getOutgoing():
                direction = conn.getDirection() or "s"
                out.append(
                    Connection(
                        to_lane_id=conn.getToLane().getID(),
                        via_lane_id=conn.getViaLaneID() or None,
                        direction=direction if direction in DIRECTIONS else "s",
                        tls_id=conn.getTLSID() or None,
                        link_index=int(conn.getTLLinkIndex()) if conn.getTLSID() else -1,
                    )
                )
            if out:
                connections[sumo_lane.getID()] = out

    return connections


def _stop_lines(lanes: list[Lane], connections: dict[str, list[Connection]]) -> list[StopLine]:
    """A stop line across the end of every normal driving lane with a signalled connection."""
    stop_lines = []
    for lane in lanes:
        if lane.function != "" or not lane.allows_passenger:
            continue
        signalled = [c for c in connections.get(lane.id, []) if c.tls_id is not None]
        if not signalled:
            continue
        ex, ey = lane.shape[-1]
        yaw = lane.end_yaw
        nx, ny = -math.sin(yaw) * lane.width / 2, math.cos(yaw) * lane.width / 2  # left normal
        stop_lines.append(
            StopLine(
                lane_id=lane.id,
                tls_id=signalled[0].tls_id,
                link_indices=tuple(sorted({c.link_index for c in signalled})),
                p0=(float(ex - nx), float(ey - ny)),
                p1=(float(ex + nx), float(ey + ny)),
                yaw=yaw,
            )
        )
    return stop_lines


def _stop_line_grid(stop_lines: list[StopLine]) -> dict[tuple[int, int], list[int]]:
    """Stop-line indices by the _STOP_LINE_CELL grid cell of their centre."""
    grid: dict[tuple[int, int], list[int]] = {}
    for index, line in enumerate(stop_lines):
        mx, my = line.centre
        grid.setdefault(
            (int(math.floor(mx / _STOP_LINE_CELL)), int(math.floor(my / _STOP_LINE_CELL))), []
        ).append(index)

    return grid


def _read_junctions(net: Any) -> list[Junction]:
    """Every node of the net with its outline and traffic light."""
    # The traffic light of a junction is the one its incoming connections refer to (a joined TLS
    # may carry a different id than the node).
    node_tls: dict[str, str] = {}
    for edge in net.getEdges(withInternal=False):
        for sumo_lane in edge.getLanes():
            for conn in sumo_lane.getOutgoing():
                if conn.getTLSID():
                    node_tls.setdefault(edge.getToNode().getID(), conn.getTLSID())
    junctions = []
    for node in net.getNodes():
        outline = [point[:2] for point in (node.getShape() or [])]
        shape = np.asarray(outline, dtype=np.float64).reshape(-1, 2)
        x, y = node.getCoord()[:2]
        junctions.append(
            Junction(
                id=node.getID(),
                type=node.getType(),
                x=float(x),
                y=float(y),
                shape=shape,
                tls_id=node_tls.get(node.getID()),
            )
        )

    return junctions


# fillPoly works on integer pixel coordinates; a fixed-point shift keeps sub-cell precision.
_SHIFT = 3


def _rasterise(
    lanes: list[Lane],
    junctions: list[Junction],
    origin: tuple[float, float],
    resolution: float,
    x_max: float,
    y_max: float,
) -> tuple[np.ndarray, np.ndarray]:
    cols = int(math.ceil((x_max - origin[0]) / resolution)) + 1
    rows = int(math.ceil((y_max - origin[1]) / resolution)) + 1
    dtype = np.int16 if len(lanes) < 32_000 else np.int32
    # Row = y, column = x, no flip: cell (r, c) covers [oy + r*res, oy + (r+1)*res) etc.
    raster = np.full((rows, cols), OFF_ROAD, dtype=np.int32)
    sidewalk = np.zeros((rows, cols), dtype=np.uint8)
    scale = (1 << _SHIFT) / resolution

    def pixels(polygon: np.ndarray) -> np.ndarray:
        # Pixel centres sit at integer coordinates in fillPoly, so shift by half a cell.
        return np.round((polygon - origin) * scale - (1 << (_SHIFT - 1))).astype(np.int32)

    junction_polys = [pixels(j.shape) for j in junctions if len(j.shape) >= 3]
    internal_polys = [
        pixels(_lane_polygon(lane)) for lane in lanes if lane.is_internal and lane.allows_passenger
    ]
    # Zero-length lanes (netconvert's joints between OpenDRIVE roads, e.g. CARLA's nets) cover
    # no area: their buffered outline is empty.
    internal_polys = [p for p in internal_polys if len(p) >= 3]
    # One fillPoly call per polygon: a single call with several overlapping contours fills them
    # with an even-odd rule, leaving holes where they overlap (e.g. mid-junction).
    for polygon in junction_polys + internal_polys:
        cv2.fillPoly(raster, [polygon], JUNCTION, lineType=cv2.LINE_8, shift=_SHIFT)
    for lane in lanes:
        polygon = _lane_polygon(lane) if lane.function == "" and lane.allows_passenger else ()
        if len(polygon) >= 3:
            cv2.fillPoly(raster, [pixels(polygon)], lane.index, lineType=cv2.LINE_8, shift=_SHIFT)
    walk_polys = [pixels(_lane_polygon(lane)) for lane in lanes if lane.is_sidewalk]
    walk_polys += [
        pixels(_walkingarea_polygon(lane)) for lane in lanes if lane.function == "walkingarea"
    ]
    walk_polys = [p for p in walk_polys if len(p) >= 3]
    for polygon in walk_polys:
        cv2.fillPoly(sidewalk, [polygon], 1, lineType=cv2.LINE_8, shift=_SHIFT)
    return raster.astype(dtype), sidewalk


def _lane_polygon(lane: Lane) -> np.ndarray:
    """The lane's area: its centre line buffered by width/2 with mitred joints (K, 2)."""
    return buffer_polyline(lane.shape, lane.width / 2)


def _walkingarea_polygon(lane: Lane) -> np.ndarray:
    # SUMO gives walking areas as a closed outline rather than a centre line.
    return _dedupe(lane.shape) if len(lane.shape) >= 3 else _lane_polygon(lane)


def _dedupe(shape: np.ndarray) -> np.ndarray:
    keep = np.ones(len(shape), dtype=bool)
    keep[1:] = np.hypot(*np.diff(shape, axis=0).T) > 1e-6
    return shape[keep]


def _lane_segments(lanes: list[Lane]):
    """Flat arrays of the shape segments of all normal passenger lanes, for nearest_lane()."""
    lane_of, ax, ay, dx, dy, seg_len, s0 = [], [], [], [], [], [], []
    for lane in lanes:
        if lane.function != "" or not lane.allows_passenger:
            continue
        shape = _dedupe(lane.shape)
        if len(shape) < 2:
            continue
        d = np.diff(shape, axis=0)
        length = np.hypot(d[:, 0], d[:, 1])
        lane_of.append(np.full(len(d), lane.index))
        ax.append(shape[:-1, 0])
        ay.append(shape[:-1, 1])
        dx.append(d[:, 0])
        dy.append(d[:, 1])
        seg_len.append(length)
        s0.append(np.concatenate([[0.0], np.cumsum(length)[:-1]]))
    arrays = [np.concatenate(a) for a in (lane_of, ax, ay, dx, dy, seg_len, s0)]
    arrays.append(np.arctan2(arrays[4], arrays[3]))
    return tuple(arrays)


def _polyline_length(shape: np.ndarray) -> float:
    return float(np.sum(np.hypot(*np.diff(shape, axis=0).T))) if len(shape) > 1 else 0.0


def _segment_yaw(shape: np.ndarray, i: int) -> float:
    i = max(0, min(i, len(shape) - 2))
    # Skip zero-length segments that SUMO shapes sometimes carry.
    for j in list(range(i, len(shape) - 1)) + list(range(i - 1, -1, -1)):
        dx, dy = shape[j + 1] - shape[j]
        if dx * dx + dy * dy > 1e-12:
            return float(math.atan2(dy, dx))
    return 0.0
