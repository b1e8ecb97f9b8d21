"""The 3-D scene every sensor sees: a ground material map plus boxes (static and dynamic).

The world is flat (z = 0 is the ground). Everything standing on it is an oriented box
``(cx, cy, yaw, half_length, half_width, z0, z1)`` in world metres with a Cityscapes train id, a
colour and an instance id: buildings, walls, poles, signs, trees (trunk + a crown of two boxes
rotated 45°, an octagonal prism), parked cars, traffic-light poles and heads from the town's
layout.json; vehicles, cyclists and pedestrians from the simulation each step. The camera and the
LiDAR both read this one scene, so what the camera draws is what the LiDAR hits.

The ground is a raster of materials (road, sidewalk, terrain, lane markings, stop lines,
crosswalks) at ``GROUND_RESOLUTION`` metres per cell, drawn once per town from the road network.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np

from cogtf_bench.geometry import buffer_polyline, offset_polyline
from cogtf_bench.world.actors import (
    KIND_BICYCLE,
    KIND_PEDESTRIAN,
    PEDESTRIAN_HEIGHT,
    PEDESTRIAN_LENGTH,
    PEDESTRIAN_WIDTH,
    VEHICLE_TYPE_BY_NAME,
    ActorSnapshot,
)
from cogtf_bench.world.layout import StaticLayout
from cogtf_bench.world.road_network import RoadNetwork

# Cityscapes train ids (docs/design.md §3); 255 = ignore.
ROAD, SIDEWALK, BUILDING, WALL, FENCE, POLE, TRAFFIC_LIGHT, TRAFFIC_SIGN = 0, 1, 2, 3, 4, 5, 6, 7
VEGETATION, TERRAIN, SKY, PERSON, RIDER, CAR, TRUCK, BUS, TRAIN, MOTORCYCLE, BICYCLE = range(8, 19)
IGNORE = 255
CLASS_NAMES = (
    "road", "sidewalk", "building", "wall", "fence", "pole", "traffic light", "traffic sign",
    "vegetation", "terrain", "sky", "person", "rider", "car", "truck", "bus", "train", "motorcycle",
    "bicycle",
)  # fmt: skip
CLASS_ID = {name: i for i, name in enumerate(CLASS_NAMES)}

# Ground materials (values of GroundMap.material) and their semantic class.
TERRAIN_MATERIAL, ROAD_MATERIAL, SIDEWALK_MATERIAL = 0, 1, 2
MARKING_WHITE, MARKING_YELLOW, CROSSWALK, STOP_LINE = 3, 4, 5, 6
MATERIAL_SEMANTIC = np.array([TERRAIN, ROAD, SIDEWALK, ROAD, ROAD, ROAD, ROAD], dtype=np.uint8)
GROUND_RESOLUTION = 0.1  # m per cell: lane markings are 0.15 m wide
GROUND_MARGIN = 80.0  # m of terrain drawn around the network

# Traffic-light head states (what its lit lamp shows).
LAMP_RED, LAMP_YELLOW, LAMP_GREEN, LAMP_OFF = 0, 1, 2, 3


@dataclass
class SceneBoxes:
    """N boxes as parallel arrays: ``geometry`` (N, 7) = cx, cy, yaw, half_length, half_width,
    z0, z1 (world m, rad); ``semantic`` (N,) Cityscapes train ids; ``colour`` (N, 3) RGB uint8;
    ``instance`` (N,) int32 (traffic-light head index for heads, -1 otherwise)."""

    geometry: np.ndarray
    semantic: np.ndarray
    colour: np.ndarray
    instance: np.ndarray

    @classmethod
    def empty(cls) -> SceneBoxes:
        return cls(
            np.zeros((0, 7)),
            np.zeros(0, np.uint8),
            np.zeros((0, 3), np.uint8),
            np.zeros(0, np.int32),
        )

    @classmethod
    def from_rows(cls, rows: list[tuple]) -> SceneBoxes:
        """From rows (cx, cy, yaw, hl, hw, z0, z1, semantic, r, g, b, instance)."""
        if not rows:
            return cls.empty()
        table = np.asarray(rows, dtype=np.float64)
        return cls(
            geometry=table[:, :7].copy(),
            semantic=table[:, 7].astype(np.uint8),
            colour=table[:, 8:11].astype(np.uint8),
            instance=table[:, 11].astype(np.int32),
        )

    def __len__(self) -> int:
        return len(self.geometry)

    def select(self, indices: np.ndarray) -> SceneBoxes:
        return SceneBoxes(
            self.geometry[indices],
            self.semantic[indices],
            self.colour[indices],
            self.instance[indices],
        )

    @staticmethod
    def concat(parts: list[SceneBoxes]) -> SceneBoxes:
        parts = [p for p in parts if len(p)]
        if not parts:
            return SceneBoxes.empty()
        return SceneBoxes(
            np.concatenate([p.geometry for p in parts]),
            np.concatenate([p.semantic for p in parts]),
            np.concatenate([p.colour for p in parts]),
            np.concatenate([p.instance for p in parts]),
        )


@dataclass(frozen=True)
class TrafficLightHead:
    """A signal head: where it stands, which way it faces, which SUMO links it shows."""

    index: int
    tls_id: str
    link_indices: tuple[int, ...]
    x: float
    y: float
    z: float  # centre height of the head, m
    yaw: float  # direction the lamps face (towards the approaching traffic), rad


@dataclass
class GroundMap:
    """Ground materials on a grid: cell (row, col) covers world x in [x0 + col·res, +res),
    y in [y0 + row·res, +res). Outside the grid is terrain."""

    material: np.ndarray  # (rows, cols) uint8
    x0: float
    y0: float
    resolution: float

    def lookup(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Materials at world points (any shape); terrain outside the map."""
        inv = 1.0 / self.resolution
        col = np.floor((x - self.x0) * inv).astype(np.int64)
        row = np.floor((y - self.y0) * inv).astype(np.int64)
        rows, cols = self.material.shape
        inside = (row >= 0) & (row < rows) & (col >= 0) & (col < cols)
        out = np.full(np.shape(x), TERRAIN_MATERIAL, dtype=np.uint8)
        out[inside] = self.material[row[inside], col[inside]]
        return out


def _hash_colour(key: str, palette: np.ndarray) -> tuple[int, int, int]:
    return tuple(int(v) for v in palette[zlib.crc32(key.encode()) % len(palette)])


BUILDING_PALETTE = np.array(
    [[150, 130, 110], [170, 160, 150], [120, 110, 105], [185, 170, 140], [140, 120, 100],
     [110, 115, 125], [160, 140, 125], [200, 190, 170]], dtype=np.uint8,
)  # fmt: skip
VEHICLE_PALETTE = np.array(
    [[200, 30, 30], [30, 60, 160], [230, 230, 230], [20, 20, 20], [120, 120, 125], [200, 170, 40],
     [40, 120, 60], [150, 150, 160], [90, 20, 30], [60, 130, 190]], dtype=np.uint8,
)  # fmt: skip
CLOTHES_PALETTE = np.array(
    [[40, 40, 60], [150, 40, 40], [60, 90, 140], [200, 200, 190], [70, 100, 60], [120, 90, 60]],
    dtype=np.uint8,
)


class StaticScene:
    """A town's static scene: ground map, static boxes and traffic-light heads (cached per town)."""

    def __init__(self, network: RoadNetwork, layout: StaticLayout) -> None:
        self.network = network
        self.layout = layout
        self.ground = build_ground_map(network)
        rows, heads = _static_rows(layout)
        self.boxes = SceneBoxes.from_rows(rows)
        self.heads: list[TrafficLightHead] = heads
        g = self.boxes.geometry
        # Bounding-circle radius of each box footprint, for culling by distance.
        self._radius = np.hypot(g[:, 3], g[:, 4]) if len(g) else np.zeros(0)
        self._last_lamps: tuple[tuple, np.ndarray] | None = None  # head_lamps' last answer

    @classmethod
    def for_town(cls, net_path: str | Path, layout_path: str | Path) -> StaticScene:
        """The scene of a town, built once per process."""
        return _scene_cache(str(Path(net_path).resolve()), str(Path(layout_path).resolve()))

    def boxes_within(self, x: float, y: float, radius: float) -> np.ndarray:
        """Indices of static boxes whose footprint comes within ``radius`` m of (x, y)."""
        g = self.boxes.geometry
        d2 = (g[:, 0] - x) ** 2 + (g[:, 1] - y) ** 2
        return np.flatnonzero(d2 <= (radius + self._radius) ** 2)

    def head_lamps(self, tls_states: dict[str, str]) -> np.ndarray:
        """Lamp state (LAMP_*) of every head from SUMO signal strings per tls id.

        A head shows red when all its links are red, yellow when any is yellow, green otherwise;
        off when its light is not in ``tls_states``.
        """
        # Signals change every few seconds, a step is 0.05 s: repeat the last answer when the
        # states are the same (the loop over heads cost ≈ 0.2 ms a step).
        key = tuple(tls_states.items())
        if self._last_lamps is not None and self._last_lamps[0] == key:
            return self._last_lamps[1].copy()
        lamps = self._head_lamps(tls_states)
        self._last_lamps = (key, lamps.copy())
        return lamps

    def _head_lamps(self, tls_states: dict[str, str]) -> np.ndarray:
        lamps = np.full(len(self.heads), LAMP_OFF, dtype=np.uint8)
        for head in self.heads:
            state = tls_states.get(head.tls_id)
            if state is None:
                continue
            chars = [state[i] for i in head.link_indices if i < len(state)]
            if not chars:
                continue
            if any(c in "yY" for c in chars):
                lamps[head.index] = LAMP_YELLOW
            elif all(c in "ru" for c in chars):
                lamps[head.index] = LAMP_RED
            else:
                lamps[head.index] = LAMP_GREEN
        return lamps


@lru_cache(maxsize=4)
def _scene_cache(net_path: str, layout_path: str) -> StaticScene:
    return StaticScene(RoadNetwork.load(net_path), StaticLayout.load(layout_path))


def _static_rows(layout: StaticLayout) -> tuple[list[tuple], list[TrafficLightHead]]:
    rows: list[tuple] = []
    heads: list[TrafficLightHead] = []
    for obj in layout.objects:
        kind = obj["kind"]
        x, y, yaw = obj["x"], obj["y"], obj["yaw"]
        hl, hw, h = obj["length"] / 2, obj["width"] / 2, obj["height"]
        z = obj.get("z", 0.0)
        if kind == "building":
            rows.append(
                (
                    x,
                    y,
                    yaw,
                    hl,
                    hw,
                    z,
                    z + h,
                    BUILDING,
                    *_hash_colour(obj["id"], BUILDING_PALETTE),
                    -1,
                )
            )
        elif kind == "wall":
            rows.append((x, y, yaw, hl, hw, z, z + h, WALL, 175, 165, 150, -1))
        elif kind == "pole":
            rows.append((x, y, yaw, hl, hw, z, z + h, POLE, 90, 90, 95, -1))
        elif kind == "sign":
            bottom = obj.get("plate_bottom", h - 0.7)
            rows.append((x, y, yaw, 0.04, 0.04, z, z + bottom, POLE, 110, 110, 115, -1))
            rows.append((x, y, yaw, hl, hw, z + bottom, z + h, TRAFFIC_SIGN, 220, 200, 40, -1))
        elif kind == "tree":
            base, radius = obj.get("crown_base", h * 0.35), obj.get("crown_radius", 1.5)
            rows.append((x, y, yaw, hl, hw, z, z + base, VEGETATION, 90, 65, 40, -1))
            side = radius / math.sqrt(2.0) * 1.08  # two rotated squares ≈ an octagon of this radius
            for rotation in (0.0, math.pi / 4):
                rows.append(
                    (x, y, yaw + rotation, side, side, z + base, z + h, VEGETATION, 60, 110, 45, -1)
                )
        elif kind == "parked_car":
            colour = tuple(obj.get("color", (120, 120, 120)))
            rows.extend(_car_rows(x, y, yaw, hl, hw, h, CAR, colour))
        elif kind == "traffic_light":
            head_z = obj.get("head_height", 5.0)
            rows.append((x, y, yaw, 0.1, 0.1, z, z + head_z - 0.45, POLE, 70, 70, 75, -1))
            index = len(heads)
            heads.append(
                TrafficLightHead(
                    index, obj["tls_id"], tuple(obj.get("link_indices", ())), x, y, z + head_z, yaw
                )
            )
            # The head hangs just in front of the pole, towards the traffic it faces.
            hx, hy = x + 0.2 * math.cos(yaw), y + 0.2 * math.sin(yaw)
            rows.append(
                (
                    hx,
                    hy,
                    yaw,
                    0.15,
                    0.2,
                    z + head_z - 0.5,
                    z + head_z + 0.5,
                    TRAFFIC_LIGHT,
                    35,
                    35,
                    35,
                    index,
                )
            )
        else:
            semantic = CLASS_ID.get(obj.get("semantic", ""), BUILDING)
            rows.append((x, y, yaw, hl, hw, z, z + h, semantic, 128, 128, 128, -1))
    return rows, heads


def _car_rows(x, y, yaw, hl, hw, h, semantic, colour) -> list[tuple]:
    """A car as a body box and a narrower, shorter cabin box on top (z from 0.2 m clearance)."""
    body_top = 0.2 + 0.5 * (h - 0.2)
    return [
        (x, y, yaw, hl, hw, 0.2, body_top, semantic, *colour, -1),
        (x - 0.1 * hl * math.cos(yaw), y - 0.1 * hl * math.sin(yaw), yaw, 0.55 * hl, 0.88 * hw, body_top, h,
         semantic, *(int(c * 0.75) for c in colour), -1),
    ]  # fmt: skip


_VCLASS_SEMANTIC = {
    "passenger": CAR,
    "delivery": CAR,
    "truck": TRUCK,
    "bus": BUS,
    "motorcycle": MOTORCYCLE,
}


def standing_actors(actors: list[tuple[str, str, int, float, float, float]]) -> ActorSnapshot:
    """An :class:`ActorSnapshot` of actors at rest, each ``(id, type name, kind, x, y, yaw)``
    (world frame, m, rad), sized by its type (a pedestrian's size for ``KIND_PEDESTRIAN``)."""
    boxes, heights = [], []
    for _, type_name, kind, x, y, yaw in actors:
        if kind == KIND_PEDESTRIAN:
            length, width, height = PEDESTRIAN_LENGTH, PEDESTRIAN_WIDTH, PEDESTRIAN_HEIGHT
        else:
            spec = VEHICLE_TYPE_BY_NAME[type_name]
            length, width, height = spec.length, spec.width, spec.height
        boxes.append((x, y, yaw, length / 2, width / 2))
        heights.append(height)
    return ActorSnapshot(
        [a[0] for a in actors],
        [a[1] for a in actors],
        np.asarray([a[2] for a in actors], np.int8),
        np.asarray(boxes, np.float64).reshape(-1, 5),
        np.zeros(len(actors)),
        np.asarray(heights, np.float64),
    )


def dynamic_boxes(actors: ActorSnapshot) -> SceneBoxes:
    """Boxes of the simulated actors: cars (body + cabin), trucks/buses, pedestrians (legs in
    stride, torso, arms, head) and two-wheelers (wheels, frame, handlebar) with their rider."""
    rows: list[tuple] = []
    for i, actor_id in enumerate(actors.ids):
        cx, cy, yaw, hl, hw = actors.boxes[i]
        height = float(actors.heights[i])
        kind = int(actors.kinds[i])
        if kind == KIND_PEDESTRIAN:
            rows.extend(_pedestrian_rows(actor_id, cx, cy, yaw, height))
            continue
        spec = VEHICLE_TYPE_BY_NAME.get(actors.types[i])
        vclass = spec.vclass if spec else "passenger"
        colour = _hash_colour(actor_id, VEHICLE_PALETTE)
        if kind == KIND_BICYCLE or vclass == "motorcycle":
            rows.extend(_two_wheeler_rows(actor_id, cx, cy, yaw, hl, height, kind == KIND_BICYCLE,
                                          colour))  # fmt: skip
        elif vclass in ("truck", "bus"):
            semantic = _VCLASS_SEMANTIC[vclass]
            rows.append((cx, cy, yaw, hl, hw, 0.3, height, semantic, *colour, -1))
        else:
            rows.extend(
                _car_rows(cx, cy, yaw, hl, hw, height, _VCLASS_SEMANTIC.get(vclass, CAR), colour)
            )
    return SceneBoxes.from_rows(rows)


SKIN_PALETTE = np.array([[224, 172, 135], [198, 134, 94], [141, 85, 54], [241, 194, 160]],
                        dtype=np.uint8)  # fmt: skip


def _parts(cx, cy, yaw, parts, semantic) -> list[tuple]:
    """Rows of boxes given in the actor's frame: (ahead, left, half length, half width, z0, z1,
    colour) each, placed at (cx, cy) facing yaw."""
    c, s = math.cos(yaw), math.sin(yaw)
    return [
        (cx + c * ax - s * ay, cy + s * ax + c * ay, yaw, hl, hw, z0, z1, semantic, *colour, -1)
        for ax, ay, hl, hw, z0, z1, colour in parts
    ]


def _pedestrian_rows(actor_id: str, cx, cy, yaw, height) -> list[tuple]:
    """A walking person of ``height`` m: two legs a stride apart, torso, arms swinging against
    the legs, head (body proportions: legs 47 %, torso to 82 %, head from 87 %)."""
    shirt = _hash_colour(actor_id, CLOTHES_PALETTE)
    trousers = _hash_colour(actor_id + "legs", CLOTHES_PALETTE)
    skin = _hash_colour(actor_id + "skin", SKIN_PALETTE)
    h = height
    stride = 0.12 if zlib.crc32(actor_id.encode()) % 2 else -0.12  # which leg is ahead
    parts = [
        (stride, 0.1, 0.08, 0.07, 0.0, 0.47 * h, trousers),
        (-stride, -0.1, 0.08, 0.07, 0.0, 0.47 * h, trousers),
        (0.0, 0.0, 0.11, 0.18, 0.47 * h, 0.82 * h, shirt),
        (-0.6 * stride, 0.23, 0.06, 0.05, 0.5 * h, 0.8 * h, shirt),
        (0.6 * stride, -0.23, 0.06, 0.05, 0.5 * h, 0.8 * h, shirt),
        (0.0, 0.0, 0.09, 0.08, 0.87 * h, h, skin),
    ]
    return _parts(cx, cy, yaw, parts, PERSON)


def _two_wheeler_rows(actor_id, cx, cy, yaw, hl, height, bicycle: bool, colour) -> list[tuple]:
    """A bicycle (thin frame) or a motorcycle (a body between the wheels) ``2·hl`` m long, and
    its seated rider (head at ``height``, at least 1.6 m). Wheels are stepped discs (three
    slices) in the vertical plane of the frame."""
    tyre = (30, 30, 32)
    radius = 0.34 if bicycle else 0.31
    width = 0.025 if bicycle else 0.06
    axle = max(hl - radius, 0.3)  # wheel centres ahead of and behind the box centre
    parts = []
    for ax in (axle, -axle):
        for z0, z1, half in ((0.0, 0.3, 0.62), (0.3, 0.7, 1.0), (0.7, 1.0, 0.62)):
            parts.append((ax, 0.0, radius * half, width, 2 * radius * z0, 2 * radius * z1, tyre))
    top = 2 * radius + 0.05
    if bicycle:
        parts += [
            (0.0, 0.0, axle * 0.75, 0.02, top - 0.06, top, colour),  # top tube
            (-0.2, 0.0, 0.025, 0.02, radius, top + 0.1, colour),  # seat post
            (axle - 0.1, 0.0, 0.025, 0.02, radius, top + 0.2, colour),  # head tube
            (axle - 0.1, 0.0, 0.025, 0.25, top + 0.2, top + 0.24, (40, 40, 40)),  # handlebar
        ]
        two = BICYCLE
    else:
        parts += [
            (0.0, 0.0, axle * 0.8, 0.2, radius, top + 0.25, colour),  # tank, engine, seat
            (axle - 0.15, 0.0, 0.03, 0.3, top + 0.3, top + 0.34, (40, 40, 40)),  # handlebar
        ]
        two = MOTORCYCLE
    head = max(height, 1.6)
    seat = top + 0.12
    rider = _hash_colour(actor_id + "rider", CLOTHES_PALETTE)
    trousers = _hash_colour(actor_id + "legs", CLOTHES_PALETTE)
    skin = _hash_colour(actor_id + "skin", SKIN_PALETTE)
    body = [
        (-0.05, 0.12, 0.09, 0.07, radius * 0.6, seat, trousers),  # legs down to the pedals
        (-0.05, -0.12, 0.09, 0.07, radius * 0.6, seat, trousers),
        (-0.1, 0.0, 0.13, 0.18, seat, head - 0.28, rider),  # torso
        (0.15, 0.2, 0.2, 0.05, head - 0.55, head - 0.45, rider),  # arms to the handlebar
        (0.15, -0.2, 0.2, 0.05, head - 0.55, head - 0.45, rider),
        (-0.05, 0.0, 0.09, 0.08, head - 0.24, head, skin),
    ]
    return _parts(cx, cy, yaw, parts, two) + _parts(cx, cy, yaw, body, RIDER)


# ---------------------------------------------------------------------------------- ground
def build_ground_map(network: RoadNetwork, resolution: float = GROUND_RESOLUTION) -> GroundMap:
    """Rasterise roads, sidewalks, lane markings, stop lines and crosswalks of a town."""
    x_min, y_min, x_max, y_max = network.bounds
    x0, y0 = x_min - GROUND_MARGIN, y_min - GROUND_MARGIN
    cols = int(math.ceil((x_max + GROUND_MARGIN - x0) / resolution))
    rows = int(math.ceil((y_max + GROUND_MARGIN - y0) / resolution))
    material = np.zeros((rows, cols), dtype=np.uint8)
    shift = 3
    scale = (1 << shift) / resolution

    def px(points) -> np.ndarray:
        points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        return np.round((points - (x0, y0)) * scale - (1 << (shift - 1))).astype(np.int32)

    def fill(polygon, value: int) -> None:
        if len(polygon) >= 3:
            cv2.fillPoly(material, [px(polygon)], value, lineType=cv2.LINE_8, shift=shift)

    def line(points, value: int, width: float) -> None:
        thickness = max(1, int(round(width / resolution)))
        cv2.polylines(
            material, [px(points)], False, value, thickness, lineType=cv2.LINE_8, shift=shift
        )

    lanes = network.lanes
    for lane in lanes:
        if lane.is_sidewalk:
            fill(buffer_polyline(lane.shape, lane.width / 2), SIDEWALK_MATERIAL)
        elif lane.function == "walkingarea" and len(lane.shape) >= 3:
            fill(lane.shape, SIDEWALK_MATERIAL)
    for junction in network.junctions:
        fill(junction.shape, ROAD_MATERIAL)
    for lane in lanes:
        if lane.allows_passenger and lane.function in ("", "internal"):
            fill(buffer_polyline(lane.shape, lane.width / 2), ROAD_MATERIAL)
    for lane in lanes:
        if lane.function == "crossing":
            _draw_crosswalk(lane.shape, lane.width, fill)

    reverse_of = _reverse_edges(network)
    for edge_id in network.drivable_edges:
        drive = [lane for lane in network.edge_lanes(edge_id) if lane.allows_passenger]
        if not drive:
            continue
        for right in drive[:-1]:  # borders between same-direction lanes: dashed white
            border = offset_polyline(right.shape, right.width / 2)
            for dash in _dashes(border, 3.0, 6.0):
                line(dash, MARKING_WHITE, 0.15)
        outer = drive[-1]
        centre = offset_polyline(outer.shape, outer.width / 2 - 0.12)
        line(centre, MARKING_YELLOW if edge_id in reverse_of else MARKING_WHITE, 0.15)
        if len(drive) > 1 or edge_id not in reverse_of:
            line(offset_polyline(drive[0].shape, -drive[0].width / 2 + 0.25), MARKING_WHITE, 0.15)
    for stop in network.stop_lines:
        line(_offset_along(stop, -0.3), STOP_LINE, 0.4)
    return GroundMap(material, x0, y0, resolution)


def _reverse_edges(network: RoadNetwork) -> set[str]:
    """Edges whose opposite-direction twin exists (a two-way road: yellow centre line)."""
    net = network.sumo_net
    result = set()
    for edge_id in network.drivable_edges:
        edge = net.getEdge(edge_id)
        if any(
            o.getToNode() == edge.getFromNode()
            for o in edge.getToNode().getOutgoing()
            if o.getFunction() == ""
        ):
            result.add(edge_id)
    return result


def _offset_along(stop, distance: float) -> np.ndarray:
    dx, dy = math.cos(stop.yaw) * distance, math.sin(stop.yaw) * distance
    return np.array([[stop.p0[0] + dx, stop.p0[1] + dy], [stop.p1[0] + dx, stop.p1[1] + dy]])


def _dashes(polyline: np.ndarray, dash: float, gap: float) -> list[np.ndarray]:
    """Pieces of ``polyline`` dash m long every dash + gap m."""
    if len(polyline) < 2:
        return []
    steps = np.hypot(*np.diff(polyline, axis=0).T)
    cumulative = np.concatenate([[0.0], np.cumsum(steps)])
    total = cumulative[-1]
    pieces = []
    start = gap / 2
    while start < total:
        end = min(start + dash, total)
        stations = np.linspace(start, end, 4)
        pieces.append(np.stack([np.interp(stations, cumulative, polyline[:, 0]),
                                np.interp(stations, cumulative, polyline[:, 1])], 1))  # fmt: skip
        start += dash + gap
    return pieces


def _draw_crosswalk(shape: np.ndarray, width: float, fill) -> None:
    """Zebra stripes: 0.5 m bars across the crossing's width, every 1 m along it."""
    shape = np.asarray(shape, dtype=np.float64)
    if len(shape) < 2:
        return
    start, end = shape[0], shape[-1]
    length = float(np.hypot(*(end - start)))
    if length < 1e-3:
        return
    along = (end - start) / length
    across = np.array([-along[1], along[0]]) * (width / 2 - 0.2)
    s = 0.5
    while s + 0.5 <= length:
        a, b = start + along * s, start + along * (s + 0.5)
        fill(np.array([a - across, b - across, b + across, a + across]), CROSSWALK)
        s += 1.0
