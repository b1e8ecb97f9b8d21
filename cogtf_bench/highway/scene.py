"""The sensor scene of a highway-env road network: what the SUMO towns' StaticScene is to SUMO.

The camera and the LiDAR (:mod:`cogtf_bench.sensors.camera`, :mod:`cogtf_bench.sensors.lidar`)
read a scene through four things: ``ground`` (a :class:`GroundMap` of materials), ``boxes``
(static :class:`SceneBoxes`), ``heads`` (traffic-light heads; none here) and ``head_lamps``.
:class:`HighwayScene` builds them from highway-env's lanes (sampled with ``lane.position(s, r)``):

* road surface under every lane, joined across the small gaps highway-env leaves between a lane's
  end and the next lane's start (the roundabout's entries and exits);
* a 3 m sidewalk band around all roads, terrain elsewhere;
* lane markings from each lane's ``line_types`` (striped: 3 m dashes every 9 m; continuous:
  solid), white, 0.15 m wide, as the towns' markings;
* trees and low buildings on the terrain beside the roads (deterministic), as static boxes.

World frame throughout (x east, y north; :mod:`cogtf_bench.highway.frames`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from cogtf_bench.geometry import boxes_overlap_many
from cogtf_bench.highway.frames import points_to_world
from cogtf_bench.highway.routes import lane_id
from cogtf_bench.sensors.scene import (
    BUILDING,
    BUILDING_PALETTE,
    GROUND_RESOLUTION,
    MARKING_WHITE,
    ROAD_MATERIAL,
    SIDEWALK_MATERIAL,
    TERRAIN_MATERIAL,
    VEGETATION,
    GroundMap,
    SceneBoxes,
    TrafficLightHead,
)

SIDEWALK_WIDTH = 3.0  # m beyond the outer lane edges
MARGIN = 60.0  # m of terrain drawn around the network
JOIN_GAP = 8.0  # m: lane ends closer than this to a successor's start are joined with road
MARKING_WIDTH = 0.15
SAMPLE_STEP = 0.5  # m between lane samples for the raster
STRIPED, CONTINUOUS, CONTINUOUS_LINE = 1, 2, 3  # highway_env.road.lane.LineType


@dataclass(frozen=True)
class LaneGeometry:
    """One highway-env lane sampled in the world frame: centre line and both borders (N, 2)."""

    index: tuple[str, str, int]
    centre: np.ndarray
    left: np.ndarray  # driver's left border
    right: np.ndarray
    line_types: tuple[int, int]  # (left, right) highway-env LineType


def lane_geometries(network: Any) -> list[LaneGeometry]:
    """Every lane of ``network`` sampled every 0.5 m."""
    result = []
    for a, targets in network.graph.items():
        for b, lanes in targets.items():
            for i, lane in enumerate(lanes):
                length = float(lane.length)
                count = max(int(math.ceil(length / SAMPLE_STEP)), 1)
                # 0.1 m past both ends: consecutive lanes overlap instead of leaving a seam.
                stations = np.linspace(-0.1, length + 0.1, count + 1)
                half = [0.5 * float(lane.width_at(s)) for s in stations]
                centre = points_to_world([lane.position(s, 0.0) for s in stations])
                # highway-env's lateral axis points to the driver's right.
                left = points_to_world(
                    [lane.position(s, -h) for s, h in zip(stations, half, strict=True)]
                )
                right = points_to_world(
                    [lane.position(s, h) for s, h in zip(stations, half, strict=True)]
                )
                types = tuple(int(t) for t in (lane.line_types or (0, 0)))
                result.append(LaneGeometry((a, b, i), centre, left, right, types))  # type: ignore[arg-type]
    return result


class RoadsideObjects:
    """The footprints the ego can collide with (tree trunks, buildings): ``boxes`` (M, 5)
    ``(cx, cy, yaw, half_length, half_width)`` in the world frame and their ``ids`` (the
    interface of the towns' :class:`~cogtf_bench.world.layout.StaticLayout`)."""

    def __init__(self, boxes: np.ndarray, ids: list[str]) -> None:
        self.boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
        self.ids = ids

    def within(self, x: float, y: float, radius: float) -> np.ndarray:
        """Indices of objects whose centre is within ``radius`` m of (x, y)."""
        if not len(self.boxes):
            return np.zeros(0, dtype=np.int64)
        return np.flatnonzero(np.hypot(self.boxes[:, 0] - x, self.boxes[:, 1] - y) <= radius)

    def overlapping(self, box: tuple[float, float, float, float, float]) -> np.ndarray:
        """Indices of objects whose footprint overlaps ``box`` (cx, cy, yaw, hl, hw)."""
        if not len(self.boxes):
            return np.zeros(0, dtype=np.int64)
        near = np.flatnonzero(np.hypot(self.boxes[:, 0] - box[0], self.boxes[:, 1] - box[1]) < 15.0)
        if not len(near):
            return near
        return near[boxes_overlap_many(box, self.boxes[near])]


class HighwayScene:
    """Ground map and static boxes of a highway-env road network (see the module docstring).

    ``layout`` holds the :class:`RoadsideObjects` the ego can collide with.
    """

    def __init__(self, network: Any, roadside_objects: bool = True, seed: int = 0) -> None:
        self.lanes = lane_geometries(network)
        self._lane_by_id = {lane_id(g.index): g for g in self.lanes}
        self.ground = build_ground(self.lanes)
        rows, footprints, ids = (
            roadside_rows(self.lanes, self.ground, seed) if roadside_objects else ([], [], [])
        )
        self.boxes = SceneBoxes.from_rows(rows)
        self.heads: list[TrafficLightHead] = []  # highway-env has no traffic lights
        self.layout = RoadsideObjects(np.asarray(footprints, dtype=np.float64), ids)
        g = self.boxes.geometry
        self._radius = np.hypot(g[:, 3], g[:, 4]) if len(g) else np.zeros(0)

    def boxes_within(self, x: float, y: float, radius: float) -> np.ndarray:
        """Indices of static boxes whose footprint comes within ``radius`` m of (x, y)."""
        g = self.boxes.geometry
        d2 = (g[:, 0] - x) ** 2 + (g[:, 1] - y) ** 2
        return np.flatnonzero(d2 <= (radius + self._radius) ** 2)

    def head_lamps(self, tls_states: dict[str, str]) -> np.ndarray:
        """No heads: an empty lamp array (the camera's interface)."""
        return np.zeros(0, dtype=np.uint8)


def build_ground(lanes: list[LaneGeometry], resolution: float = GROUND_RESOLUTION) -> GroundMap:
    """Rasterise sidewalks, roads (with joins) and lane markings."""
    everything = np.concatenate([np.concatenate([g.left, g.right]) for g in lanes])
    x0, y0 = everything.min(axis=0) - MARGIN
    x1, y1 = everything.max(axis=0) + MARGIN
    cols = int(math.ceil((x1 - x0) / resolution))
    rows = int(math.ceil((y1 - y0) / resolution))
    material = np.full((rows, cols), TERRAIN_MATERIAL, dtype=np.uint8)
    shift = 3
    scale = (1 << shift) / resolution

    def px(points: np.ndarray) -> np.ndarray:
        points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        return np.round((points - (x0, y0)) * scale - (1 << (shift - 1))).astype(np.int32)

    def fill_strip(left: np.ndarray, right: np.ndarray, value: int) -> None:
        # Quad by quad: a lane polygon of a tight arc may self-intersect as one polygon.
        quads = [
            px(np.array([left[i], left[i + 1], right[i + 1], right[i]]))
            for i in range(len(left) - 1)
        ]
        cv2.fillPoly(material, quads, value, lineType=cv2.LINE_8, shift=shift)

    def widen(g: LaneGeometry, extra: float) -> tuple[np.ndarray, np.ndarray]:
        across = g.left - g.right
        norm = np.maximum(np.hypot(across[:, 0], across[:, 1]), 1e-9)[:, None]
        return g.left + across / norm * extra, g.right - across / norm * extra

    joins = _joins(lanes)
    for g in lanes:
        fill_strip(*widen(g, SIDEWALK_WIDTH), SIDEWALK_MATERIAL)
    for a, b in joins:
        fill_strip(*_join_strip(a, b, SIDEWALK_WIDTH), SIDEWALK_MATERIAL)
    for g in lanes:
        fill_strip(g.left, g.right, ROAD_MATERIAL)
    for a, b in joins:
        fill_strip(*_join_strip(a, b, 0.0), ROAD_MATERIAL)

    thickness = max(1, int(round(MARKING_WIDTH / resolution)))
    for g in lanes:
        for border, other, kind in (
            (g.left, g.right, g.line_types[0]),
            (g.right, g.left, g.line_types[1]),
        ):
            if kind not in (STRIPED, CONTINUOUS, CONTINUOUS_LINE):
                continue
            # 0.1 m inside the border, so the line lies on this lane's asphalt.
            inward = other - border
            inward /= np.maximum(np.hypot(inward[:, 0], inward[:, 1]), 1e-9)[:, None]
            line = border + 0.1 * inward
            pieces = _dashes(line, 3.0, 6.0) if kind == STRIPED else [line]
            cv2.polylines(material, [px(p) for p in pieces], False, MARKING_WHITE, thickness,
                          lineType=cv2.LINE_8, shift=shift)  # fmt: skip
    return GroundMap(material, float(x0), float(y0), resolution)


def _joins(lanes: list[LaneGeometry]) -> list[tuple[LaneGeometry, LaneGeometry]]:
    """Pairs (lane, successor) whose end and start are apart (> 0.1 m) but close (< 8 m)."""
    by_start: dict[str, list[LaneGeometry]] = {}
    for g in lanes:
        by_start.setdefault(g.index[0], []).append(g)
    pairs = []
    for g in lanes:
        for nxt in by_start.get(g.index[1], []):
            gap = float(np.hypot(*(nxt.centre[0] - g.centre[-1])))
            if 0.1 < gap < JOIN_GAP:
                pairs.append((g, nxt))
    return pairs


def _join_strip(a: LaneGeometry, b: LaneGeometry, extra: float) -> tuple[np.ndarray, np.ndarray]:
    """The two-point strip from lane a's end cross-section to lane b's start, widened by extra."""

    def section(left, right):
        across = left - right
        across = across / max(float(np.hypot(*across)), 1e-9)
        return left + across * extra, right - across * extra

    la, ra = section(a.left[-1], a.right[-1])
    lb, rb = section(b.left[0], b.right[0])
    return np.array([la, lb]), np.array([ra, rb])


def _dashes(polyline: np.ndarray, dash: float, gap: float) -> list[np.ndarray]:
    steps = np.hypot(*np.diff(polyline, axis=0).T)
    cumulative = np.concatenate([[0.0], np.cumsum(steps)])
    pieces = []
    start = gap / 2
    while start < cumulative[-1]:
        end = min(start + dash, cumulative[-1])
        stations = np.linspace(start, end, 4)
        pieces.append(np.stack([np.interp(stations, cumulative, polyline[:, 0]),
                                np.interp(stations, cumulative, polyline[:, 1])], 1))  # fmt: skip
        start += dash + gap
    return pieces


def roadside_rows(
    lanes: list[LaneGeometry], ground: GroundMap, seed: int
) -> tuple[list[tuple], list[tuple], list[str]]:
    """Trees and low buildings on terrain 2-14 m beyond the sidewalks, every ~15 m of lane.

    Returns scene-box rows, collision footprints (cx, cy, yaw, hl, hw) and ids.
    """
    rng = np.random.default_rng(seed)
    rows: list[tuple] = []
    footprints: list[tuple] = []
    ids: list[str] = []
    placed: list[tuple[float, float, float]] = []  # x, y, radius
    for g in lanes:
        for i in range(0, len(g.centre) - 1, 30):  # every 15 m of lane
            right = g.right[i] - g.centre[i]
            right /= max(float(np.hypot(*right)), 1e-9)
            building = rng.random() < 0.3
            distance = rng.uniform(8.0, 14.0) if building else rng.uniform(2.0, 6.0)
            offset = float(np.hypot(*(g.right[i] - g.centre[i]))) + SIDEWALK_WIDTH + distance
            x, y = g.centre[i] + right * offset
            tangent = g.centre[i + 1] - g.centre[i]
            yaw = math.atan2(tangent[1], tangent[0])
            if building:
                hl, hw, height = rng.uniform(3.0, 6.0), rng.uniform(3.0, 5.0), rng.uniform(4.0, 9.0)
            else:
                hl = hw = 0.2
                height = rng.uniform(4.0, 7.0)
            radius = math.hypot(hl, hw) if building else 1.6
            if not _clear(ground, x, y, radius + 1.0) or any(
                math.hypot(x - px_, y - py_) < radius + pr + 0.5 for px_, py_, pr in placed
            ):
                continue
            placed.append((x, y, radius))
            object_id = f"{'building' if building else 'tree'}_{len(ids)}"
            ids.append(object_id)
            footprints.append((x, y, yaw, hl, hw))
            if building:
                colour = BUILDING_PALETTE[len(ids) % len(BUILDING_PALETTE)]
                rows.append((x, y, yaw, hl, hw, 0.0, height, BUILDING, *colour, -1))
            else:
                base = 0.35 * height
                rows.append((x, y, yaw, hl, hw, 0.0, base, VEGETATION, 90, 65, 40, -1))
                side = 1.5 / math.sqrt(2.0) * 1.08
                for rotation in (0.0, math.pi / 4):
                    rows.append(
                        (
                            x,
                            y,
                            yaw + rotation,
                            side,
                            side,
                            base,
                            height,
                            VEGETATION,
                            60,
                            110,
                            45,
                            -1,
                        )
                    )
    return rows, footprints, ids


def _clear(ground: GroundMap, x: float, y: float, radius: float) -> bool:
    """Whether the disc of ``radius`` m around (x, y) is all terrain."""
    angles = np.linspace(0.0, 2 * math.pi, 12, endpoint=False)
    xs = np.concatenate([[x], x + radius * np.cos(angles), x + 0.5 * radius * np.cos(angles)])
    ys = np.concatenate([[y], y + radius * np.sin(angles), y + 0.5 * radius * np.sin(angles)])
    return bool((ground.lookup(xs, ys) == TERRAIN_MATERIAL).all())
