"""Static roadside layout of a town: buildings, poles, signs, trees, parked cars, walls, and the
traffic-light heads, generated deterministically from the built network and stored as JSON.

World frame (docs/design.md §3): metres, x east, y north, yaw in radians counter-clockwise from +x.
Every object is an oriented footprint box standing on the ground (``z`` = 0) — that box is what
collisions use — plus a height and kind-specific extras for the sensors.

layout.json (``"format": "cogtf-layout/1"``), written with sorted keys and floats rounded to 3
decimals so that it is byte-identical across runs::

    {"format": "cogtf-layout/1", "town": "Town05", "bounds": [xmin, ymin, xmax, ymax],
     "counts": {kind: n, ...},
     "objects": [
       {"id": "building_0001", "kind": "building", "semantic": "building",
        "x": .., "y": .., "yaw": .., "length": .., "width": .., "height": .., "z": 0.0},
       ...]}

``kind`` / ``semantic`` (Cityscapes class) and extras:

- ``building`` / building.
- ``wall`` / wall or fence: low walls and fences closing gaps between buildings.
- ``pole`` / pole: street lights beyond the sidewalk's outer edge.
- ``sign`` / traffic sign: ``sign_type`` ("speed_limit"), ``value`` (m/s), ``plate_bottom`` (m);
  the box is the sign (thin along ``yaw``, which faces the approaching traffic).
- ``tree`` / vegetation: the box is the trunk; ``crown_radius`` and ``crown_base`` (m) describe
  the crown (a sphere-ish volume from crown_base to height).
- ``parked_car`` / car: on a parking strip beyond the sidewalk; ``color`` [r, g, b] 0-255.
- ``traffic_light`` / traffic light: one pole + head per signal-controlled approach, at the right
  of the stop line, ``yaw`` facing the approaching traffic; ``tls_id``, ``junction``, ``edge``,
  ``lanes`` (controlled incoming lane ids), ``link_indices`` (SUMO link indices of those lanes'
  connections: index into the tlLogic state string), ``head_height`` (m, centre of the head),
  ``stop_line`` [x, y] (end of the rightmost controlled lane).

Placement never lets a footprint touch a driving lane, a junction, a sidewalk, a crossing or
another object: candidates are tested against a 0.25 m raster of everything paved.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from cogtf_bench.atomic_files import write_text_atomic
from cogtf_bench.geometry import Box, box_corners, boxes_overlap, boxes_overlap_many
from cogtf_bench.world.town_spec import TownSpec

FORMAT = "cogtf-layout/1"
KINDS = ("building", "wall", "pole", "sign", "tree", "parked_car", "traffic_light")
SEMANTIC = {
    "building": "building",
    "wall": "wall",
    "pole": "pole",
    "sign": "traffic sign",
    "tree": "vegetation",
    "parked_car": "car",
    "traffic_light": "traffic light",
}
RESOLUTION = 0.25  # metres per raster cell of the paved-area mask
MARGIN = 0.3  # metres kept free between a footprint and anything paved
CAR_COLORS = (
    (200, 200, 200), (30, 30, 30), (150, 20, 20), (20, 40, 120), (240, 240, 240),
    (90, 90, 100), (160, 130, 60), (30, 90, 40),
)  # fmt: skip


class _Polyline:
    """Arc-length parametrised polyline (M, 2): position and heading at a station."""

    def __init__(self, points: list[tuple[float, float]]):
        self.points = np.asarray(points, dtype=np.float64)
        steps = np.hypot(*np.diff(self.points, axis=0).T)
        self.cumulative = np.concatenate([[0.0], np.cumsum(steps)])
        self.length = float(self.cumulative[-1])

    def at(self, s: float) -> tuple[float, float, float]:
        s = min(max(s, 0.0), self.length)
        k = int(np.searchsorted(self.cumulative, s, side="right")) - 1
        k = min(max(k, 0), len(self.points) - 2)
        (x0, y0), (x1, y1) = self.points[k], self.points[k + 1]
        seg = self.cumulative[k + 1] - self.cumulative[k]
        t = (s - self.cumulative[k]) / seg if seg > 0 else 0.0
        return x0 + t * (x1 - x0), y0 + t * (y1 - y0), math.atan2(y1 - y0, x1 - x0)


class _Raster:
    """Boolean masks in a fixed grid: paved area (dilated by MARGIN) and placed footprints."""

    def __init__(self, bounds: tuple[float, float, float, float]):
        self.x0, self.y0 = bounds[0], bounds[1]
        self.w = int(math.ceil((bounds[2] - bounds[0]) / RESOLUTION)) + 1
        self.h = int(math.ceil((bounds[3] - bounds[1]) / RESOLUTION)) + 1
        self.paved = np.zeros((self.h, self.w), dtype=np.uint8)
        self.occupied = np.zeros((self.h, self.w), dtype=np.uint8)

    def pixels(self, points: np.ndarray) -> np.ndarray:
        """World points (N, 2) → integer pixel coordinates (col, row) for OpenCV (shift 0)."""
        px = (np.asarray(points)[:, 0] - self.x0) / RESOLUTION
        py = (np.asarray(points)[:, 1] - self.y0) / RESOLUTION
        return np.round(np.stack([px, py], axis=1)).astype(np.int32)

    def draw_polyline(self, points, width: float) -> None:
        thickness = max(int(math.ceil(width / RESOLUTION)), 1)
        cv2.polylines(self.paved, [self.pixels(points)], False, 1, thickness)

    def fill_polygon(self, points) -> None:
        if len(points) >= 3:
            cv2.fillPoly(self.paved, [self.pixels(points)], 1)

    def finish(self) -> None:
        size = 2 * max(int(round(MARGIN / RESOLUTION)), 1) + 1
        self.paved = cv2.dilate(self.paved, np.ones((size, size), np.uint8))

    def _patch(self, box: Box) -> tuple[tuple[slice, slice], np.ndarray] | None:
        corners = self.pixels(box_corners(box))
        c0, r0 = corners.min(axis=0) - 1
        c1, r1 = corners.max(axis=0) + 2
        if c0 < 0 or r0 < 0 or c1 > self.w or r1 > self.h:
            return None
        patch = np.zeros((r1 - r0, c1 - c0), dtype=np.uint8)
        cv2.fillConvexPoly(patch, corners - np.array([c0, r0], dtype=np.int32), 1)
        return (slice(r0, r1), slice(c0, c1)), patch

    def free(self, box: Box, check_paved: bool = True, gap: float = 0.3) -> bool:
        """Whether ``box`` (grown by ``gap`` for the object test) touches nothing."""
        grown = (box[0], box[1], box[2], box[3] + gap, box[4] + gap)
        found = self._patch(grown)
        if found is None:
            return False
        roi, patch = found
        if np.any(self.occupied[roi] & patch):
            return False
        if check_paved:
            found = self._patch(box)
            roi, patch = found
            if np.any(self.paved[roi] & patch):
                return False
        return True

    def occupy(self, box: Box) -> None:
        roi, patch = self._patch(box)
        self.occupied[roi] |= patch


def _paved_raster(net, bounds) -> _Raster:
    raster = _Raster(bounds)
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = lane.getShape()
            if edge.getFunction() == "walkingarea":
                raster.fill_polygon(shape)
            if len(shape) >= 2:
                raster.draw_polyline(shape, lane.getWidth())
    for node in net.getNodes():
        raster.fill_polygon(node.getShape())
    raster.finish()
    return raster


class _Placer:
    """Collects objects with ids per kind, rounding, and the occupancy bookkeeping."""

    def __init__(self, raster: _Raster):
        self.raster = raster
        self.objects: list[dict[str, Any]] = []
        self.counts = dict.fromkeys(KINDS, 0)

    def try_add(self, kind: str, box: Box, height: float, force: bool = False, **extra) -> bool:
        if not force and not self.raster.free(box):
            return False
        self.raster.occupy(box)
        self.counts[kind] += 1
        cx, cy, yaw, hl, hw = box
        semantic = extra.pop("semantic", SEMANTIC[kind])
        obj = {
            "id": f"{kind}_{self.counts[kind]:04d}",
            "kind": kind,
            "semantic": semantic,
            "x": cx,
            "y": cy,
            "yaw": math.atan2(math.sin(yaw), math.cos(yaw)),
            "length": 2 * hl,
            "width": 2 * hw,
            "height": height,
            "z": 0.0,
            **extra,
        }
        self.objects.append(_rounded(obj))
        return True


def _rounded(value: Any) -> Any:
    if isinstance(value, float):
        rounded = round(value, 3)
        return 0.0 if rounded == 0 else rounded  # no "-0.0"
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_rounded(v) for v in value]
    return value


def _right(x: float, y: float, heading: float, offset: float) -> tuple[float, float]:
    """The point ``offset`` metres to the right of (x, y) for travel along ``heading``."""
    return x + offset * math.sin(heading), y - offset * math.cos(heading)


class _RoadSide:
    """Boxes beside one road edge: stations along lane 0, offsets outward from the road border."""

    def __init__(self, line: _Polyline, border: float):
        self.line = line
        self.border = border  # lane-0 centre line to the road's outer border, metres

    def box(self, s: float, offset: float, hl: float, hw: float, yaw_offset: float = 0.0) -> Box:
        """Box centred ``offset`` m right of the border at station ``s``, yaw along the road."""
        x, y, heading = self.line.at(s)
        px, py = _right(x, y, heading, self.border + offset)
        return (px, py, heading + yaw_offset, hl, hw)


def _road_edges(net) -> list:
    return sorted(
        (e for e in net.getEdges(withInternal=False) if e.allows("passenger")),
        key=lambda e: e.getID(),
    )


def _place_traffic_lights(net, placer: _Placer) -> None:
    """One pole + head per signal-controlled incoming edge, right of its stop line."""
    for tls in sorted(net.getTrafficLights(), key=lambda t: t.getID()):
        by_edge: dict[str, dict[str, set]] = {}
        for in_lane, _out_lane, link_index in tls.getConnections():
            edge = in_lane.getEdge()
            if edge.getFunction() != "" or not in_lane.allows("passenger"):
                continue
            entry = by_edge.setdefault(edge.getID(), {"lanes": set(), "links": set()})
            entry["lanes"].add(in_lane.getID())
            entry["links"].add(int(link_index))
        for edge_id in sorted(by_edge):
            edge = net.getEdge(edge_id)
            outer = edge.getLanes()[0]  # the sidewalk, if any: its outer edge is the road border
            line = _Polyline(outer.getShape())
            controlled = sorted(
                by_edge[edge_id]["lanes"], key=lambda lid: net.getLane(lid).getIndex()
            )
            stop = net.getLane(controlled[0]).getShape()[-1]
            box = None
            for back in (1.0, 2.5, 4.0, 6.0, 9.0):
                for out in (0.6, 1.0, 1.6, 2.4):
                    x, y, heading = line.at(line.length - back)
                    px, py = _right(x, y, heading, outer.getWidth() / 2 + out)
                    candidate = (px, py, heading + math.pi, 0.2, 0.2)
                    if placer.raster.free(candidate):
                        box = candidate
                        break
                if box is not None:
                    break
            forced = box is None
            if forced:  # should not happen; keep the light (it is needed), as close as possible
                x, y, heading = line.at(line.length - 1.0)
                px, py = _right(x, y, heading, outer.getWidth() / 2 + 0.6)
                box = (px, py, heading + math.pi, 0.2, 0.2)
            placer.try_add(
                "traffic_light",
                box,
                5.6,
                force=forced,
                tls_id=tls.getID(),
                junction=edge.getToNode().getID(),
                edge=edge_id,
                lanes=controlled,
                link_indices=sorted(by_edge[edge_id]["links"]),
                head_height=5.0,
                stop_line=[float(stop[0]), float(stop[1])],
            )


def _place_along_edges(net, spec: TownSpec, placer: _Placer, rng: np.random.Generator) -> None:
    lay = spec.layout
    for edge in _road_edges(net):
        outer = edge.getLanes()[0]
        line = _Polyline(outer.getShape())
        if line.length < 5.0:
            continue
        border = outer.getWidth() / 2  # lane-0 centre to the road's outer border
        fast = edge.getSpeed() > 20.0  # highways: no parking, no speed-limit clutter

        box_at = _RoadSide(line, border).box

        if lay.pole_spacing > 0:
            for s in np.arange(lay.pole_spacing / 2, line.length, lay.pole_spacing):
                placer.try_add("pole", box_at(float(s), 0.8, 0.15, 0.15), 8.0)
        if lay.sign_spacing > 0:
            s = float(rng.uniform(0.3, 1.0) * lay.sign_spacing)
            while s < line.length:
                placer.try_add(
                    "sign",
                    box_at(s, 1.0, 0.05, 0.35, math.pi),
                    2.6,
                    sign_type="speed_limit",
                    value=round(edge.getSpeed(), 2),
                    plate_bottom=1.9,
                )
                s += float(rng.uniform(0.7, 1.3) * lay.sign_spacing)
        if lay.parked_car_probability > 0 and not fast:
            s = 3.0
            while s < line.length - 3.0:
                length = float(rng.uniform(4.2, 5.0))
                width = float(rng.uniform(1.8, 2.0))
                if rng.random() < lay.parked_car_probability:
                    placer.try_add(
                        "parked_car",
                        box_at(s + length / 2, 1.3 + width / 2, length / 2, width / 2),
                        float(rng.uniform(1.4, 1.7)),
                        color=list(CAR_COLORS[int(rng.integers(len(CAR_COLORS)))]),
                    )
                s += 6.0
        if lay.tree_spacing > 0:
            s = float(rng.uniform(0.2, 1.0) * lay.tree_spacing)
            while s < line.length:
                crown = float(rng.uniform(1.5, 2.8))
                if placer.raster.free(box_at(s, 1.6, crown, crown), check_paved=False, gap=0.0):
                    placer.try_add(
                        "tree",
                        box_at(s, 1.6, 0.2, 0.2),
                        float(rng.uniform(6.0, 11.0)),
                        crown_radius=crown,
                        crown_base=float(rng.uniform(2.5, 3.5)),
                    )
                s += float(rng.uniform(0.6, 1.4) * lay.tree_spacing)
        if lay.building_probability > 0:
            s = float(rng.uniform(*lay.building_gap))
            previous_end: tuple[float, float] | None = None  # (station, front offset)
            while s < line.length:
                frontage = float(rng.uniform(*lay.building_frontage))
                depth = float(rng.uniform(*lay.building_depth))
                setback = float(rng.uniform(*lay.building_setback)) + 3.5  # beyond the verge
                height = float(rng.uniform(*lay.building_height))
                placed = False
                if rng.random() < lay.building_probability:
                    # Near junctions a full footprint hits the crossing road: try smaller ones.
                    for scale in (1.0, 0.6, 0.35):
                        f = max(frontage * scale, 5.0)
                        box = box_at(s + f / 2, setback + depth / 2, f / 2, depth / 2)
                        if placer.try_add("building", box, height):
                            if previous_end is not None and rng.random() < lay.wall_probability:
                                _add_wall(placer, box_at, previous_end, s, setback, rng)
                            previous_end = (s + f, setback)
                            s += f
                            placed = True
                            break
                if not placed:
                    previous_end = None
                    s += frontage
                s += float(rng.uniform(*lay.building_gap))


def _add_wall(placer: _Placer, box_at, previous_end, s: float, setback: float, rng) -> None:
    start, front = previous_end
    gap = s - start
    if gap < 1.5:
        return
    offset = min(front, setback) + 0.3
    fence = bool(rng.random() < 0.5)
    placer.try_add(
        "wall",
        box_at(start + gap / 2, offset, gap / 2 - 0.4, 0.15),
        float(rng.uniform(1.0, 2.2)),
        semantic="fence" if fence else "wall",
    )


def generate_layout(spec: TownSpec, net) -> dict[str, Any]:
    """The layout document (see module docstring) for a sumolib ``net`` of ``spec``."""
    xmin, ymin, xmax, ymax = net.getBoundary()
    margin = 80.0  # room for buildings behind the outermost roads
    bounds = (xmin - margin, ymin - margin, xmax + margin, ymax + margin)
    raster = _paved_raster(net, bounds)
    placer = _Placer(raster)
    rng = np.random.default_rng(spec.seed)
    _place_traffic_lights(net, placer)
    _place_along_edges(net, spec, placer, rng)
    objects = placer.objects
    if objects:
        ext = [max(o["length"], o["width"]) for o in objects]
        xs = [o["x"] for o in objects]
        ys = [o["y"] for o in objects]
        xmin = min(xmin, min(x - e for x, e in zip(xs, ext, strict=True)))
        xmax = max(xmax, max(x + e for x, e in zip(xs, ext, strict=True)))
        ymin = min(ymin, min(y - e for y, e in zip(ys, ext, strict=True)))
        ymax = max(ymax, max(y + e for y, e in zip(ys, ext, strict=True)))
    return {
        "format": FORMAT,
        "town": spec.name,
        "bounds": _rounded([float(xmin), float(ymin), float(xmax), float(ymax)]),
        "counts": {k: v for k, v in placer.counts.items()},
        "objects": objects,
    }


def build_layout(spec: TownSpec, net_path: Path, out_path: Path, net=None) -> Path:
    """Generate the layout of a built town and write it (byte-stable JSON) to ``out_path``."""
    if net is None:
        import sumolib

        net = sumolib.net.readNet(str(net_path), withInternal=True, withPedestrianConnections=True)
    document = generate_layout(spec, net)
    text = json.dumps(document, sort_keys=True, separators=(",", ":"))
    # One object per line keeps diffs and greps readable without bloating the file.
    text = text.replace('},{"', '},\n{"').replace('"objects":[{', '"objects":[\n{')
    return write_text_atomic(out_path, text + "\n")


class StaticLayout:
    """A town's static layout for collision and sensor queries.

    Arrays (N objects): ``boxes`` (N, 5) footprints ``(cx, cy, yaw, half_length, half_width)``,
    ``heights`` (N,) metres, ``kinds`` (N,) str, ``ids`` list[str], ``objects`` the raw dicts.
    Queries use a uniform grid of ``cell`` metre cells over the footprints' bounding circles.
    """

    def __init__(self, document: dict[str, Any], cell: float = 10.0):
        if document.get("format") != FORMAT:
            raise ValueError(f"not a {FORMAT} document: format={document.get('format')!r}")
        self.town: str = document["town"]
        self.bounds = tuple(document["bounds"])
        self.objects: list[dict[str, Any]] = document["objects"]
        self.ids = [o["id"] for o in self.objects]
        self.kinds = np.array([o["kind"] for o in self.objects], dtype=object)
        self.boxes = np.array(
            [[o["x"], o["y"], o["yaw"], o["length"] / 2, o["width"] / 2] for o in self.objects],
            dtype=np.float64,
        ).reshape(-1, 5)
        self.heights = np.array([o["height"] for o in self.objects], dtype=np.float64)
        self.radii = np.hypot(self.boxes[:, 3], self.boxes[:, 4])
        # Sensors see crowns, not trunks: the visual radius includes them.
        self.visual_radii = np.maximum(
            self.radii, np.array([o.get("crown_radius", 0.0) for o in self.objects])
        )
        self._cell = cell
        self._grid: dict[tuple[int, int], list[int]] = {}
        self._box_tuples: list[Box] = [tuple(map(float, b)) for b in self.boxes]
        for index, (b, r) in enumerate(zip(self.boxes, self.radii, strict=True)):
            for i in range(
                int(math.floor((b[0] - r) / cell)), int(math.floor((b[0] + r) / cell)) + 1
            ):
                for j in range(
                    int(math.floor((b[1] - r) / cell)), int(math.floor((b[1] + r) / cell)) + 1
                ):
                    self._grid.setdefault((i, j), []).append(index)

    @classmethod
    def load(cls, path: str | Path) -> StaticLayout:
        with open(path, encoding="utf-8") as handle:
            return cls(json.load(handle))

    def __len__(self) -> int:
        return len(self.objects)

    def overlapping(self, box: Box) -> list[int]:
        """Indices of objects whose footprint intersects ``box`` (cx, cy, yaw, hl, hw), sorted.

        Hot path (every step): pure Python when nothing is near, numpy only for many candidates.
        """
        cx, cy, _, hl, hw = box
        r = math.hypot(hl, hw)
        cell = self._cell
        grid = self._grid
        i0, i1 = int(math.floor((cx - r) / cell)), int(math.floor((cx + r) / cell))
        j0, j1 = int(math.floor((cy - r) / cell)), int(math.floor((cy + r) / cell))
        candidates: set[int] = set()
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                found = grid.get((i, j))
                if found:
                    candidates.update(found)
        if not candidates:
            return []
        ordered = sorted(candidates)
        if len(ordered) <= 8:
            boxes = self._box_tuples
            return [k for k in ordered if boxes_overlap(box, boxes[k])]
        hits = boxes_overlap_many(box, self.boxes[ordered])
        return [k for k, hit in zip(ordered, hits, strict=True) if hit]

    def within(self, x: float, y: float, radius: float) -> np.ndarray:
        """Indices of objects (including tree crowns) reaching within ``radius`` m of (x, y)."""
        if not len(self.objects):
            return np.zeros(0, dtype=np.int64)
        d = np.hypot(self.boxes[:, 0] - x, self.boxes[:, 1] - y) - self.visual_radii
        return np.flatnonzero(d <= radius)
