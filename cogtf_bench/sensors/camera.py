"""The front camera: RGB, aligned semantic labels, optional depth, traffic-light boxes.

A pinhole camera rigidly mounted on the ego (DESIGN.md §3): ``mount_x`` m ahead of the ego's box
centre, ``mount_z`` m above the ground, looking along the ego's heading (``pitch`` positive = nose
up). Intrinsics for a ``width`` × ``height`` image with horizontal field of view ``fov``::

    fx = fy = (width / 2) / tan(fov / 2)          # 167.8 px for 400 px and 100°
    cx = (width - 1) / 2,  cy = (height - 1) / 2  # pixel centres at integer coordinates

A point (X forward, Y left, Z up) in the camera frame (origin at the mount) lands at
``u = cx - fx·Y/X``, ``v = cy - fy·Z/X``; pixel (row r, col c) covers ``|u - c| ≤ ½, |v - r| ≤ ½``.
The centre crop keeps columns ``(width - crop) // 2 …`` and rows ``(height - crop) // 2 …`` and is
rendered directly (the rest of the frame is never computed).

How a frame is made, fast (≈ 2–4 ms for a Town05 street on one core):

* Every pixel gets an int32 *code*; one ``np.take`` of a per-frame colour table by the code image
  gives the RGB image and one take of a label table gives the semantic image.
* Ground and sky: the world is flat and the camera rigid, so each pixel below the horizon always
  sees the ground at the same ego-frame point and depth (precomputed). A frame only moves those
  points into the world (one affine map) and gathers the town's material raster and a tiling
  asphalt-noise texture; code = row band × material × noise, so lighting, wetness and fog by
  depth live in the colour table (cached per weather). Sky pixels have fixed codes into a
  per-weather sky image.
* Boxes (static faces precomputed once per town, dynamic actors per frame): back faces and faces
  outside the range culled, near-plane clipped, projected, sorted far to near and drawn into the
  code image with ``cv2.fillConvexPoly`` (painter's algorithm). Long faces (buildings, walls,
  buses) are split into ≤ 4 m segments sorted by their own closest distance, so a car in front
  of a long facade is drawn over it; the parts of one object (car body and cabin, trunk and
  crown, pole and head) share a key and are ordered by their height relative to the camera.
* Traffic-light heads get three lamp discs on their front face (red top, yellow middle, green
  bottom; the lit one bright), drawn right after that face so occlusion holds.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import lru_cache

import cv2
import numpy as np

from cogtf_bench.sensors.scene import (
    BUS,
    CAR,
    CROSSWALK,
    LAMP_GREEN,
    LAMP_OFF,
    LAMP_RED,
    LAMP_YELLOW,
    MARKING_WHITE,
    MARKING_YELLOW,
    MATERIAL_SEMANTIC,
    ROAD_MATERIAL,
    SIDEWALK_MATERIAL,
    SKY,
    STOP_LINE,
    TERRAIN_MATERIAL,
    TRAFFIC_LIGHT,
    TRUCK,
    SceneBoxes,
    StaticScene,
)
from cogtf_bench.sensors.weather import (
    Weather,
    fog_colour,
    fog_factor,
    light_colour,
    rain_layers,
    sky_image,
    weather_preset,
)

LAMP_NAMES = {LAMP_RED: "red", LAMP_YELLOW: "yellow", LAMP_GREEN: "green", LAMP_OFF: "off"}

# Ground colours (RGB) per material, before light; noise modulates them.
MATERIAL_COLOUR = np.zeros((7, 3))
MATERIAL_COLOUR[TERRAIN_MATERIAL] = (92, 110, 62)
MATERIAL_COLOUR[ROAD_MATERIAL] = (88, 88, 92)
MATERIAL_COLOUR[SIDEWALK_MATERIAL] = (158, 152, 145)
MATERIAL_COLOUR[MARKING_WHITE] = (225, 225, 220)
MATERIAL_COLOUR[MARKING_YELLOW] = (225, 185, 40)
MATERIAL_COLOUR[CROSSWALK] = (225, 225, 220)
MATERIAL_COLOUR[STOP_LINE] = (230, 230, 225)
MATERIAL_NOISE = np.array([0.35, 0.16, 0.12, 0.08, 0.08, 0.08, 0.08])  # ± relative brightness
ROAD_LIKE = np.array([m in (1, 3, 4, 5, 6) for m in range(7)])
NOISE_LEVELS = 16
GROUND_CODES = 7 * NOISE_LEVELS  # codes per ground row band

GRID_CELL = 16.0  # m: cells of the static-face grid
SEGMENT_LENGTH = 4.0  # m: long faces are split into pieces at most this long (painter's order)
BIG_BOX = 3.0  # m: boxes with a half extent above this sort face by face
LAMP_RADIUS = 0.11  # m
LAMP_OFFSETS = (0.3, 0.0, -0.3)  # m above the head centre: red, yellow, green
LAMP_COLOURS = np.array(
    [[[70, 12, 10], [255, 40, 30]], [[70, 55, 10], [255, 200, 30]], [[10, 60, 25], [40, 255, 110]]],
    dtype=np.float64,
)  # (lamp, lit) RGB
VEHICLE_CLASSES = (CAR, TRUCK, BUS)


@dataclass(frozen=True)
class CameraConfig:
    """Front camera (DESIGN.md §3). Lengths in m, angles in degrees, sizes in px."""

    width: int = 400
    height: int = 300
    fov: float = 100.0  # horizontal
    mount_x: float = 1.3  # ahead of the ego's box centre
    mount_y: float = 0.0  # left of it
    mount_z: float = 2.3  # above the ground
    pitch: float = 0.0  # deg, positive looks up
    crop: int | None = 256  # centre crop (square); None = the full frame
    max_distance: float = 120.0  # boxes farther than this are not drawn (fog/haze hides them)
    near: float = 0.15  # near clipping plane, m along the optical axis
    traffic_light_range: float = 60.0  # heads reported within this distance
    traffic_light_facing: float = 60.0  # deg: heads facing the camera within this angle
    seed: int = 0  # textures, clouds and rain

    @property
    def focal(self) -> float:
        return (self.width / 2.0) / math.tan(math.radians(self.fov) / 2.0)

    @property
    def offset(self) -> tuple[int, int]:
        """(column, row) of the crop's top-left pixel in the full frame."""
        if self.crop is None:
            return 0, 0
        return (self.width - self.crop) // 2, (self.height - self.crop) // 2

    @property
    def size(self) -> tuple[int, int]:
        """(height, width) of the rendered image."""
        if self.crop is None:
            return self.height, self.width
        return self.crop, self.crop

    def intrinsics(self) -> np.ndarray:
        """3×3 K of the rendered (cropped) image, pixel centres at integer coordinates."""
        ox, oy = self.offset
        f = self.focal
        return np.array(
            [[f, 0, (self.width - 1) / 2 - ox], [0, f, (self.height - 1) / 2 - oy], [0, 0, 1.0]]
        )


@dataclass
class CameraFrame:
    """One rendering. ``rgb`` (H, W, 3) uint8; ``semantic`` (H, W) uint8 Cityscapes train ids
    (or None); ``depth`` (H, W) float32 m along the optical axis, inf for sky (or None);
    ``traffic_lights``: dicts ``{index, tls_id, box [x0, y0, x1, y1] px, state, visible_fraction}``
    for every head in view that faces the camera; ``timings`` s per part."""

    rgb: np.ndarray
    semantic: np.ndarray | None
    depth: np.ndarray | None
    traffic_lights: list[dict]
    timings: dict[str, float] = field(default_factory=dict)


# ------------------------------------------------------------------------------ face building
@dataclass
class Faces:
    """Planar polygons (quads) in the world with what the painter needs to draw and sort them.

    ``verts`` (F, 4, 3) world m; ``normal`` (F, 3) outward unit normal; ``colour`` (F, 3) base
    RGB; ``semantic`` (F,); ``head`` (F,) traffic-light head index of the owning box or -1;
    ``front`` (F,) bool: the head's lamp face; ``big`` (F,) bool: sorted by its own segment
    distance (``seg`` (F, 4) = x0, y0, x1, y1 of its ground segment, ``seg_pad`` half width),
    else by its group circle ``group`` (F, 3) = cx, cy, radius; ``zrange`` (F, 2) of the box;
    ``window`` (F,) bool: a glass panel drawn just after its parent face.
    """

    verts: np.ndarray
    normal: np.ndarray
    colour: np.ndarray
    semantic: np.ndarray
    head: np.ndarray
    front: np.ndarray
    big: np.ndarray
    seg: np.ndarray
    seg_pad: np.ndarray
    group: np.ndarray
    zrange: np.ndarray
    window: np.ndarray

    def __len__(self) -> int:
        return len(self.verts)

    def select(self, index: np.ndarray) -> Faces:
        return Faces(*(getattr(self, name)[index] for name in _FACE_FIELDS))


_FACE_FIELDS = ("verts", "normal", "colour", "semantic", "head", "front", "big", "seg", "seg_pad",
                "group", "zrange", "window")  # fmt: skip


def _groups(geometry: np.ndarray) -> np.ndarray:
    """Group id per box: consecutive boxes whose centres lie within 1 m are parts of one object
    (scene.py appends an object's parts together: car body + cabin, trunk + crown, pole + head)."""
    n = len(geometry)
    if n == 0:
        return np.zeros(0, np.int64)
    step = np.hypot(np.diff(geometry[:, 0]), np.diff(geometry[:, 1]))
    return np.concatenate([[0], np.cumsum(step > 1.0)])


def build_faces(boxes: SceneBoxes, windows: bool = True) -> Faces:
    """All faces of ``boxes`` (sides, top, and bottom when lifted off the ground), long ones split."""
    g = boxes.geometry
    n = len(g)
    if n == 0:
        return _empty_faces()
    cx, cy, yaw, hl, hw, z0, z1 = (g[:, i] for i in range(7))
    group = _groups(g)
    # Group circle: centre = mean of member centres, radius covers every member's footprint.
    counts = np.bincount(group)
    gx = np.bincount(group, cx) / counts
    gy = np.bincount(group, cy) / counts
    reach = np.hypot(cx - gx[group], cy - gy[group]) + np.hypot(hl, hw)
    gr = np.zeros(len(counts))
    np.maximum.at(gr, group, reach)
    circle = np.stack([gx[group], gy[group], gr[group]], 1)
    single = counts[group] == 1
    big = single & (np.maximum(hl, hw) > BIG_BOX)

    c, s = np.cos(yaw), np.sin(yaw)
    signs = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]], dtype=np.float64)  # CCW footprint
    lx = signs[None, :, 0] * hl[:, None]
    ly = signs[None, :, 1] * hw[:, None]
    fx = cx[:, None] + c[:, None] * lx - s[:, None] * ly  # (n, 4)
    fy = cy[:, None] + s[:, None] * lx + c[:, None] * ly

    out: dict[str, list] = {name: [] for name in _FACE_FIELDS}
    zr = np.stack([z0, z1], 1)
    is_vehicle = np.isin(boxes.semantic, VEHICLE_CLASSES)
    cabin = is_vehicle & (z0 > 0.5)
    bus_like = is_vehicle & (z0 <= 0.5) & (z1 > 2.2)

    def emit(mask, verts, normal, pieces_seg, pad, front, window_of=None):
        index = np.flatnonzero(mask) if window_of is None else window_of
        if len(index) == 0:
            return
        out["verts"].append(verts)
        out["normal"].append(normal)
        out["colour"].append(boxes.colour[index].astype(np.float64))
        out["semantic"].append(boxes.semantic[index])
        out["head"].append(boxes.instance[index])
        out["front"].append(front)
        out["big"].append(big[index])
        out["seg"].append(pieces_seg)
        out["seg_pad"].append(pad)
        out["group"].append(circle[index])
        out["zrange"].append(zr[index])
        out["window"].append(np.full(len(index), window_of is not None))

    # Sides: edge j from corner j to j + 1, split into equal pieces ≤ SEGMENT_LENGTH where big.
    for j in range(4):
        k = (j + 1) % 4
        ax, ay, bx, by = fx[:, j], fy[:, j], fx[:, k], fy[:, k]
        length = np.hypot(bx - ax, by - ay)
        nx, ny = (by - ay) / np.maximum(length, 1e-9), -(bx - ax) / np.maximum(length, 1e-9)
        pieces = np.where(big, np.ceil(length / SEGMENT_LENGTH), 1).astype(int)
        front = (boxes.instance >= 0) & (j == 3)  # corner 3→0 is the +x (yaw) end: the lamp face
        for p in range(int(pieces.max())):
            mask = pieces > p
            idx = np.flatnonzero(mask)
            t0, t1 = p / pieces[idx], (p + 1) / pieces[idx]
            px0, py0 = ax[idx] + (bx[idx] - ax[idx]) * t0, ay[idx] + (by[idx] - ay[idx]) * t0
            px1, py1 = ax[idx] + (bx[idx] - ax[idx]) * t1, ay[idx] + (by[idx] - ay[idx]) * t1
            lo, hi = z0[idx], z1[idx]
            verts = np.stack([np.stack([px0, py0, lo], 1), np.stack([px1, py1, lo], 1),
                              np.stack([px1, py1, hi], 1), np.stack([px0, py0, hi], 1)], 1)  # fmt: skip
            normal = np.stack([nx[idx], ny[idx], np.zeros(len(idx))], 1)
            seg = np.stack([px0, py0, px1, py1], 1)
            emit(mask, verts, normal, seg, np.zeros(len(idx)), front[idx])
            if windows:
                wmask = cabin[idx] | bus_like[idx]
                if wmask.any():
                    w = idx[wmask]
                    f_lo = np.where(cabin[w], 0.12, 0.55)
                    f_hi = np.where(cabin[w], 0.88, 0.85)
                    inset = np.where(cabin[w], 0.1, 0.06)
                    q0x = px0[wmask] + (px1[wmask] - px0[wmask]) * inset
                    q0y = py0[wmask] + (py1[wmask] - py0[wmask]) * inset
                    q1x = px1[wmask] - (px1[wmask] - px0[wmask]) * inset
                    q1y = py1[wmask] - (py1[wmask] - py0[wmask]) * inset
                    wl = z0[w] + (z1[w] - z0[w]) * f_lo
                    wh = z0[w] + (z1[w] - z0[w]) * f_hi
                    off = 0.01  # out of the face, so the panel is in front of it
                    ox, oy = nx[w] * off, ny[w] * off
                    verts = np.stack(
                        [np.stack([q0x + ox, q0y + oy, wl], 1), np.stack([q1x + ox, q1y + oy, wl], 1),
                         np.stack([q1x + ox, q1y + oy, wh], 1), np.stack([q0x + ox, q0y + oy, wh], 1)],
                        1,
                    )  # fmt: skip
                    emit(None, verts, normal[wmask], seg[wmask], np.zeros(len(w)),
                         np.zeros(len(w), bool), window_of=w)  # fmt: skip

    # Top (always) and bottom (lifted boxes), whole; big ones sort by their centre line.
    for top in (True, False):
        mask = np.ones(n, bool) if top else z0 > 0.05
        idx = np.flatnonzero(mask)
        z = (z1 if top else z0)[idx]
        order = [0, 1, 2, 3] if top else [3, 2, 1, 0]
        verts = np.stack([np.stack([fx[idx, i], fy[idx, i], z], 1) for i in order], 1)
        normal = np.zeros((len(idx), 3))
        normal[:, 2] = 1.0 if top else -1.0
        along = hl[idx] >= hw[idx]
        half_long = np.where(along, hl[idx], hw[idx])
        ux = np.where(along, c[idx], -s[idx]) * half_long
        uy = np.where(along, s[idx], c[idx]) * half_long
        seg = np.stack([cx[idx] - ux, cy[idx] - uy, cx[idx] + ux, cy[idx] + uy], 1)
        pad = np.where(along, hw[idx], hl[idx])
        emit(mask, verts, normal, seg, pad, np.zeros(len(idx), bool))

    return Faces(*(np.concatenate(out[name]) for name in _FACE_FIELDS))


_SIDE = np.array([[(j, 0), ((j + 1) % 4, 0), ((j + 1) % 4, 1), (j, 1)] for j in range(4)])
_FACE_CORNERS = np.concatenate(
    [_SIDE, [[(0, 1), (1, 1), (2, 1), (3, 1)]], [[(3, 0), (2, 0), (1, 0), (0, 0)]]]
)  # (6 faces, 4 vertices, (footprint corner, level))
_FACE_INDEX = _FACE_CORNERS[..., 0] * 2 + _FACE_CORNERS[..., 1]  # into the 8 corners


def build_faces_fast(boxes: SceneBoxes) -> Faces:
    """The faces of per-frame actor boxes, fully vectorised: six faces per box (the bottom only
    of lifted boxes) and glass panels on cabin sides; long faces are not split (a bus is one
    piece, sorted by its own side distance)."""
    g = boxes.geometry
    n = len(g)
    if n == 0:
        return _empty_faces()
    cx, cy, yaw, hl, hw, z0, z1 = (g[:, i] for i in range(7))
    group = _groups(g)
    counts = np.bincount(group)
    gx, gy = np.bincount(group, cx) / counts, np.bincount(group, cy) / counts
    reach = np.hypot(cx - gx[group], cy - gy[group]) + np.hypot(hl, hw)
    gr = np.zeros(len(counts))
    np.maximum.at(gr, group, reach)
    circle = np.stack([gx[group], gy[group], gr[group]], 1)
    big = (counts[group] == 1) & (np.maximum(hl, hw) > BIG_BOX)

    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    sx = np.array([1.0, -1.0, -1.0, 1.0])
    sy = np.array([1.0, 1.0, -1.0, -1.0])
    px = cx[:, None] + c * sx * hl[:, None] - s * sy * hw[:, None]  # (n, 4) CCW footprint
    py = cy[:, None] + s * sx * hl[:, None] + c * sy * hw[:, None]
    corners = np.empty((n, 8, 3))
    corners[:, 0::2, 0] = corners[:, 1::2, 0] = px
    corners[:, 0::2, 1] = corners[:, 1::2, 1] = py
    corners[:, 0::2, 2] = z0[:, None]
    corners[:, 1::2, 2] = z1[:, None]
    verts = corners[:, _FACE_INDEX]  # (n, 6, 4, 3)
    ex, ey = np.roll(px, -1, 1) - px, np.roll(py, -1, 1) - py
    length = np.maximum(np.hypot(ex, ey), 1e-9)
    normal = np.zeros((n, 6, 3))
    normal[:, :4, 0], normal[:, :4, 1] = ey / length, -ex / length
    normal[:, 4, 2], normal[:, 5, 2] = 1.0, -1.0
    seg = np.zeros((n, 6, 4))
    seg[:, :4] = np.stack([px, py, np.roll(px, -1, 1), np.roll(py, -1, 1)], -1)
    seg[:, 4:] = np.stack([cx, cy, cx, cy], 1)[:, None]
    pad = np.zeros((n, 6))
    pad[:, 4:] = np.hypot(hl, hw)[:, None]
    front = np.zeros((n, 6), bool)
    front[:, 3] = boxes.instance >= 0  # side 3→0: the +x end
    keep = np.ones((n, 6), bool)
    keep[:, 5] = z0 > 0.05

    # Glass: a panel inset in each side of cabins (and the upper band of buses and trucks).
    is_vehicle = np.isin(boxes.semantic, VEHICLE_CLASSES)
    cabin = is_vehicle & (z0 > 0.5)
    bus_like = is_vehicle & (z0 <= 0.5) & (z1 > 2.2)
    wb = np.flatnonzero(cabin | bus_like)
    f_lo = np.where(cabin[wb], 0.12, 0.55)[:, None, None]
    f_hi = np.where(cabin[wb], 0.88, 0.85)[:, None, None]
    inset = np.where(cabin[wb], 0.1, 0.06)[:, None, None]
    side = verts[wb, :4]  # (m, 4 sides, 4 verts, 3)
    a, b = side[:, :, 0], side[:, :, 1]
    a2, b2 = a + (b - a) * inset, b - (b - a) * inset
    off = normal[wb, :4] * 0.01
    zl = (z0[wb, None, None] + (z1 - z0)[wb, None, None] * f_lo)[..., 0]
    zh = (z0[wb, None, None] + (z1 - z0)[wb, None, None] * f_hi)[..., 0]
    glass = np.stack([a2, b2, b2, a2], 2) + off[:, :, None]
    glass[:, :, :2, 2] = zl[:, :, None]
    glass[:, :, 2:, 2] = zh[:, :, None]

    k = keep.ravel()
    rep = np.repeat(np.arange(n), 6)[k]
    wrep = np.repeat(wb, 4)
    m = len(wb) * 4
    return Faces(
        verts=np.concatenate([verts.reshape(-1, 4, 3)[k], glass.reshape(m, 4, 3)]),
        normal=np.concatenate([normal.reshape(-1, 3)[k], normal[wb, :4].reshape(m, 3)]),
        colour=boxes.colour[np.concatenate([rep, wrep])].astype(np.float64),
        semantic=boxes.semantic[np.concatenate([rep, wrep])],
        head=boxes.instance[np.concatenate([rep, wrep])],
        front=np.concatenate([front.ravel()[k], np.zeros(m, bool)]),
        big=big[np.concatenate([rep, wrep])],
        seg=np.concatenate([seg.reshape(-1, 4)[k], seg[wb, :4].reshape(m, 4)]),
        seg_pad=np.concatenate([pad.ravel()[k], np.zeros(m)]),
        group=circle[np.concatenate([rep, wrep])],
        zrange=np.stack([z0, z1], 1)[np.concatenate([rep, wrep])],
        window=np.concatenate([np.zeros(len(rep), bool), np.ones(m, bool)]),
    )


def _empty_faces() -> Faces:
    return Faces(np.zeros((0, 4, 3)), np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0, np.uint8),
                 np.zeros(0, np.int32), np.zeros(0, bool), np.zeros(0, bool), np.zeros((0, 4)),
                 np.zeros(0), np.zeros((0, 3)), np.zeros((0, 2)), np.zeros(0, bool))  # fmt: skip


def _concat_faces(a: Faces, b: Faces) -> Faces:
    return Faces(*(np.concatenate([getattr(a, n), getattr(b, n)]) for n in _FACE_FIELDS))


@lru_cache(maxsize=4)
def _static_faces(scene_id: int, scene: StaticScene) -> Faces:
    return build_faces(scene.boxes)


def _segment_distance(seg: np.ndarray, px: float, py: float) -> np.ndarray:
    """2-D distance from (px, py) to segments (F, 4) = x0, y0, x1, y1."""
    ax, ay = seg[:, 0] - px, seg[:, 1] - py
    dx, dy = seg[:, 2] - seg[:, 0], seg[:, 3] - seg[:, 1]
    t = np.clip(-(ax * dx + ay * dy) / np.maximum(dx * dx + dy * dy, 1e-12), 0.0, 1.0)
    return np.hypot(ax + t * dx, ay + t * dy)


def _clip_near(poly: np.ndarray, near: float) -> np.ndarray:
    """Sutherland–Hodgman: the part of polygon (K, 3) (camera frame, x forward) with x ≥ near."""
    result = []
    k = len(poly)
    for i in range(k):
        a, b = poly[i], poly[(i + 1) % k]
        a_in, b_in = a[0] >= near, b[0] >= near
        if a_in:
            result.append(a)
        if a_in != b_in:
            t = (near - a[0]) / (b[0] - a[0])
            result.append(a + t * (b - a))
    return np.array(result)


# ------------------------------------------------------------------------------ the camera
class Camera:
    """Renders the front camera of one town (see the module docstring for the method)."""

    def __init__(self, config: CameraConfig | None = None, scene: StaticScene | None = None):
        if scene is None:
            raise ValueError("Camera needs the town's StaticScene")
        self.config = cfg = config or CameraConfig()
        self.scene = scene
        self.static_faces = _static_faces(id(scene), scene)
        self._face_xy = self.static_faces.verts[:, :, :2].mean(axis=1)
        self._face_reach = np.abs(self.static_faces.verts[:, :, :2] - self._face_xy[:, None]).max(
            axis=(1, 2)
        )
        # Faces sorted into a coarse grid, so a frame only looks at the cells around the camera.
        f = self.static_faces
        self._plane_d = np.einsum("ij,ij->i", f.normal, f.verts[:, 0])
        cell = GRID_CELL
        gx0, gy0 = self._face_xy.min(axis=0) - cell
        cells_x = int((self._face_xy[:, 0].max() - gx0) // cell) + 2
        ij = ((self._face_xy - (gx0, gy0)) // cell).astype(np.int64)
        cell_id = ij[:, 1] * cells_x + ij[:, 0]
        sort = np.argsort(cell_id, kind="stable")
        self.static_faces = f = f.select(sort)
        self._face_xy, self._face_reach = self._face_xy[sort], self._face_reach[sort]
        self._plane_d = self._plane_d[sort]
        n_cells = int(cell_id.max()) + 1
        self._cell_start = np.searchsorted(cell_id[sort], np.arange(n_cells + 1))
        self._grid0 = (gx0, gy0, cells_x, n_cells // cells_x + 1)
        self._max_reach = float(self._face_reach.max())
        h, w = cfg.size
        self.shape = (h, w)
        k = cfg.intrinsics()
        self.fx, self.fy, self.cx, self.cy = k[0, 0], k[1, 1], k[0, 2], k[1, 2]
        pitch = math.radians(cfg.pitch)
        self._cp, self._sp = math.cos(pitch), math.sin(pitch)

        # Pixel rays in the (level) ego-aligned frame: camera axes rotated back by the pitch.
        u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        ray_cam = np.stack(
            [np.ones_like(u), -(u - self.cx) / self.fx, -(v - self.cy) / self.fy], -1
        )
        ray = np.stack(
            [self._cp * ray_cam[..., 0] - self._sp * ray_cam[..., 2], ray_cam[..., 1],
             self._sp * ray_cam[..., 0] + self._cp * ray_cam[..., 2]], -1,
        )  # fmt: skip
        # Horizon: rows whose rays point down (no roll, so each row is all ground or all sky).
        row_down = ray[:, w // 2, 2] < -1e-9
        self.horizon_row = int(np.argmax(row_down)) if row_down.any() else h  # first ground row
        hz = self.horizon_row
        self._ground_rows = h - hz
        t = cfg.mount_z / -ray[hz:, :, 2]  # ray parameter = depth along the optical axis
        gx = cfg.mount_x + t * ray[hz:, :, 0]  # ego frame ground hit
        gy = cfg.mount_y + t * ray[hz:, :, 1]
        res = scene.ground.resolution
        self._gx = (gx / res).astype(np.float32)  # in ground cells, for one affine per frame
        self._gy = (gy / res).astype(np.float32)
        self.ground_depth = t[:, 0].astype(np.float32)  # per ground row (constant along a row)
        self._sky_dirs = ray[:hz]

        # Code layout: 0 unused | faces | lamps | sky pixels | ground (row band × material × noise).
        self.max_faces = 6000
        self._lamp_base = self.max_faces + 1
        self._sky_base = self._lamp_base + 8
        self._ground_base = self._sky_base + hz * w
        n_codes = self._ground_base + self._ground_rows * GROUND_CODES
        self._code_base = np.empty((h, w), np.int32)
        self._code_base[:hz] = (self._sky_base + np.arange(hz * w)).reshape(hz, w)
        band = np.arange(self._ground_rows, dtype=np.int32)[:, None] * GROUND_CODES
        self._code_base[hz:] = self._ground_base + band
        self._lut4 = np.zeros((n_codes, 4), np.uint8)  # RGBA rows; taken as packed uint32
        self._lut = self._lut4[:, :3]
        self._lut32 = self._lut4.view(np.uint32).reshape(n_codes)
        self._sem_lut = np.zeros(n_codes, np.uint8)
        self._sem_lut[self._lamp_base : self._sky_base] = TRAFFIC_LIGHT
        self._sem_lut[self._sky_base : self._ground_base] = SKY
        ground_sem = np.repeat(MATERIAL_SEMANTIC, NOISE_LEVELS)
        self._sem_lut[self._ground_base :] = np.tile(ground_sem, self._ground_rows)
        self._weather_key: tuple | None = None

        # Tiling asphalt texture, 25.6 m at the ground resolution: fine grain + soft patches.
        rng = np.random.default_rng(cfg.seed)
        fine = rng.random((256, 256))
        tiled = np.tile(rng.random((256, 256)), (3, 3))  # blur a 3×3 tiling: seamless wrap
        coarse = cv2.GaussianBlur(tiled, (0, 0), 6)[256:512, 256:512]
        coarse = (coarse - coarse.mean()) / (coarse.std() + 1e-9)
        tex = 0.55 * fine + 0.45 * np.clip(0.5 + 0.18 * coarse, 0, 1)
        self._noise = np.clip(tex * NOISE_LEVELS, 0, NOISE_LEVELS - 1).astype(np.int32).ravel()
        ground = scene.ground
        self._material = ground.material.ravel()
        self._grid = ground.material.shape
        self._frame = 0

        # Lamp centres of every head, world (heads, 3, 3): on the head's front face.
        head_rows = np.flatnonzero(scene.boxes.instance >= 0)
        self._lamps_world = np.zeros((len(scene.heads), 3, 3))
        self._head_box = np.zeros((len(scene.heads), 7))
        for r in head_rows:
            hx, hy, hyaw, hhl, _, hz0, hz1 = scene.boxes.geometry[r]
            head = int(scene.boxes.instance[r])
            self._head_box[head] = scene.boxes.geometry[r]
            zc = 0.5 * (hz0 + hz1)
            fxp, fyp = hx + (hhl + 0.01) * math.cos(hyaw), hy + (hhl + 0.01) * math.sin(hyaw)
            for k_, dz in enumerate(LAMP_OFFSETS):
                self._lamps_world[head, k_] = (fxp, fyp, zc + dz)

    # --------------------------------------------------------------------------- weather
    def _prepare_weather(self, weather: Weather) -> None:
        key = weather.key()
        if key == self._weather_key:
            return
        self._weather_key = key
        self._light = light_colour(weather)
        self._fog_rgb = fog_colour(weather)
        self._weather = weather
        h, w = self.shape
        hz = self.horizon_row
        # Sky pixels (fogged towards the fog colour at a far depth).
        sky = sky_image(weather, self._sky_dirs, self.config.seed).reshape(-1, 3)
        f_sky = float(fog_factor(weather, np.array([2000.0]))[0]) if weather.fog_density else 0.0
        sky = sky * (1 - f_sky) + self._fog_rgb * f_sky
        self._lut[self._sky_base : self._ground_base] = np.clip(sky, 0, 255).astype(np.uint8)
        # Ground: band (row) × material × noise.
        depth = self.ground_depth.astype(np.float64)
        noise = (np.arange(NOISE_LEVELS) + 0.5) / NOISE_LEVELS * 2 - 1  # −1 … 1
        # Far rows average many cells: fade the texture with distance (cheap anti-aliasing).
        fade = np.clip(12.0 / np.maximum(depth, 1.0), 0.15, 1.0)
        base = MATERIAL_COLOUR[None, :, None, :] * (
            1
            + MATERIAL_NOISE[None, :, None, None]
            * noise[None, None, :, None]
            * fade[:, None, None, None]
        )  # fmt: skip  (rows, 7, noise, 3)
        wet = weather.road_wetness
        if wet > 0:
            base[:, ROAD_LIKE] *= 1 - 0.45 * wet
            base[:, SIDEWALK_MATERIAL] *= 1 - 0.2 * wet
        light = self._light
        if weather.is_night:
            # The ego's headlights light the road up to ~40 m ahead.
            beam = np.clip(1.2 * np.exp(-depth / 18.0) * (depth > 2.0), 0, 1.2)
            light = light[None, :] + beam[:, None] * np.array([0.9, 0.88, 0.8])
            colour = base * light[:, None, None, :]
        else:
            colour = base * light
        if wet > 0:
            # Wet asphalt mirrors the sky, more at grazing angles (rows near the horizon).
            grazing = np.arctan2(self.config.mount_z, depth)
            fresnel = wet * 0.75 * (1 - np.sin(grazing)) ** 4
            sky_mean = sky.reshape(hz, w, 3)[-max(1, hz // 4) :].mean(axis=(0, 1)) if hz else 0
            refl = fresnel[:, None, None, None] * ROAD_LIKE[None, :, None, None]
            colour = colour * (1 - refl) + sky_mean * refl
        f = fog_factor(weather, depth)[:, None, None, None]
        colour = colour * (1 - f) + self._fog_rgb * f
        self._lut[self._ground_base :] = np.clip(colour, 0, 255).astype(np.uint8).reshape(-1, 3)
        # Lamps: unlit dark glass, lit emissive (not dimmed by the night).
        lamps = np.zeros((8, 3))
        lamps[:6] = LAMP_COLOURS.reshape(6, 3)
        lamps[0::2][:3] *= max(0.3, float(light.mean()) if np.ndim(light) == 1 else 0.5)
        self._lut[self._lamp_base : self._sky_base] = np.clip(lamps, 0, 255).astype(np.uint8)
        self._rain = (
            rain_layers(h, w, weather.precipitation, self.config.seed)
            if weather.precipitation > 0
            else None
        )
        # Face shading: sun direction, ambient by cloudiness.
        self._sun = weather.sun_direction()
        cloud = weather.cloudiness / 100.0
        self._ambient = 0.55 + 0.25 * cloud
        self._diffuse = (0.0 if weather.is_night else 0.55) * (1 - 0.7 * cloud)

    # --------------------------------------------------------------------------- render
    def render(
        self,
        ego_x: float,
        ego_y: float,
        ego_yaw: float,
        dynamic: SceneBoxes | None = None,
        lamps: np.ndarray | None = None,
        weather: Weather | None = None,
        semantic: bool = True,
        depth: bool = False,
    ) -> CameraFrame:
        """Render the camera of an ego at (ego_x, ego_y) m facing ``ego_yaw`` rad (world frame).

        ``dynamic``: boxes of the actors (``scene.dynamic_boxes(actors)``); ``lamps``: the lamp
        state of every head (``scene.head_lamps(tls_states)``; None = all off); ``weather``:
        default ClearNoon.
        """
        cfg = self.config
        t0 = time.perf_counter()
        self._prepare_weather(weather or weather_preset("ClearNoon"))
        c, s = math.cos(ego_yaw), math.sin(ego_yaw)
        cam_x = ego_x + c * cfg.mount_x - s * cfg.mount_y
        cam_y = ego_y + s * cfg.mount_x + c * cfg.mount_y
        h, w = self.shape
        hz = self.horizon_row

        # Ground: ego-frame hit points → world cells → material and noise codes.
        ground = self.scene.ground
        inv = 1.0 / ground.resolution
        col = (c * self._gx - s * self._gy) + np.float32((ego_x - ground.x0) * inv)
        row = (s * self._gx + c * self._gy) + np.float32((ego_y - ground.y0) * inv)
        rows, cols = self._grid
        ci = np.clip(col, 0, cols - 1).astype(np.int32)
        ri = np.clip(row, 0, rows - 1).astype(np.int32)
        material = self._material.take(ri * cols + ci)
        noise = self._noise.take(((ri & 255) << 8) | (ci & 255))
        code = self._code_base.copy()
        code[hz:] += material * NOISE_LEVELS + noise
        t1 = time.perf_counter()

        # Boxes.
        self._lamp_depth = np.full((h, w), np.inf, np.float32) if depth else None
        faces = self._visible_faces(cam_x, cam_y, c, s, dynamic)
        t2 = time.perf_counter()
        lights = self._draw_faces(code, faces, cam_x, cam_y, c, s, lamps)
        t3 = time.perf_counter()

        rgba = self._lut32.take(code).view(np.uint8).reshape(h, w, 4)
        rgb = cv2.cvtColor(rgba, cv2.COLOR_RGBA2RGB)
        sem = self._sem_lut.take(code) if semantic else None
        t4 = time.perf_counter()
        if self._rain is not None:
            layer = self._rain[self._frame % len(self._rain)]
            flat = rgb.reshape(-1, 3)
            flat[layer] = (flat[layer] * 0.55 + self._fog_rgb * 0.45 + 20).clip(0, 255)
        self._frame += 1
        dep = self._depth(code, faces) if depth else None
        t5 = time.perf_counter()
        timings = {"ground": t1 - t0, "cull": t2 - t1, "boxes": t3 - t2, "colour": t4 - t3,
                   "weather": t5 - t4, "total": t5 - t0}  # fmt: skip
        return CameraFrame(rgb, sem, dep, lights, timings)

    def project(self, ego_x, ego_y, ego_yaw, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates (N, 2) = (u, v) of world points (N, 3) in the rendered image, and
        their depth (N,) along the optical axis (≤ 0: behind the camera)."""
        cfg = self.config
        c, s = math.cos(ego_yaw), math.sin(ego_yaw)
        cam_x = ego_x + c * cfg.mount_x - s * cfg.mount_y
        cam_y = ego_y + s * cfg.mount_x + c * cfg.mount_y
        xc, yc, zc = self._to_camera(np.asarray(points, np.float64), cam_x, cam_y, c, s)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = self.cx - self.fx * yc / xc
            v = self.cy - self.fy * zc / xc
        return np.stack([u, v], -1), xc

    def _to_camera(self, p: np.ndarray, cam_x, cam_y, c, s):
        dx, dy = p[..., 0] - cam_x, p[..., 1] - cam_y
        x = c * dx + s * dy
        y = -s * dx + c * dy
        z = p[..., 2] - self.config.mount_z
        return self._cp * x + self._sp * z, y, -self._sp * x + self._cp * z

    def _visible_faces(self, cam_x, cam_y, c, s, dynamic: SceneBoxes | None) -> Faces:
        cfg = self.config
        r = cfg.max_distance
        # Cells overlapping the view sector's bounding box (apex + two far corners of the cone).
        gx0, gy0, cells_x, cells_y = self._grid0
        spread = 1.3 * r
        xs = (cam_x, cam_x + c * r - s * spread, cam_x + c * r + s * spread)
        ys = (cam_y, cam_y + s * r + c * spread, cam_y + s * r - c * spread)
        m = self._max_reach + GRID_CELL
        i0 = max(int((min(xs) - m - gx0) // GRID_CELL), 0)
        i1 = min(int((max(xs) + m - gx0) // GRID_CELL), cells_x - 1)
        j0 = max(int((min(ys) - m - gy0) // GRID_CELL), 0)
        j1 = min(int((max(ys) + m - gy0) // GRID_CELL), cells_y - 1)
        start = self._cell_start
        n_cells = len(start) - 1
        pieces = []
        for j in range(j0, j1 + 1):
            a, b = j * cells_x + i0, min(j * cells_x + i1 + 1, n_cells)
            if a < b and start[a] < start[b]:
                pieces.append(np.arange(start[a], start[b]))
        cand = np.concatenate(pieces) if pieces else np.zeros(0, np.int64)
        xy = self._face_xy[cand]
        dx, dy = xy[:, 0] - cam_x, xy[:, 1] - cam_y
        reach = self._face_reach[cand]
        ahead = c * dx + s * dy
        lateral = np.abs(-s * dx + c * dy)
        # In range, not wholly behind, roughly inside the 100° cone (tan 50° ≈ 1.19; margin).
        keep = (
            (ahead > -reach)
            & (ahead < r + reach)
            & (lateral < 1.3 * np.maximum(ahead, 0) + reach + 1)
        )
        idx = cand[keep]
        f = self.static_faces
        n = f.normal[idx]
        facing = n[:, 0] * cam_x + n[:, 1] * cam_y + n[:, 2] * cfg.mount_z > self._plane_d[idx]
        faces = f.select(idx[facing])
        if dynamic is not None and len(dynamic):
            d = build_faces_fast(dynamic)
            p0 = d.verts[:, 0]
            facing = (
                d.normal[:, 0] * (cam_x - p0[:, 0])
                + d.normal[:, 1] * (cam_y - p0[:, 1])
                + d.normal[:, 2] * (cfg.mount_z - p0[:, 2])
            ) > 0
            faces = _concat_faces(faces, d.select(np.flatnonzero(facing)))
        return faces

    def _draw_faces(self, code, faces: Faces, cam_x, cam_y, c, s, lamps) -> list[dict]:
        cfg = self.config
        h, w = self.shape
        if len(faces) == 0:
            return []
        xc, yc, zc = self._to_camera(faces.verts, cam_x, cam_y, c, s)  # (F, 4)
        near = cfg.near
        in_front = xc >= near
        all_in = in_front.all(axis=1)
        some_in = in_front.any(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = self.cx - self.fx * yc / xc
            v = self.cy - self.fy * zc / xc
        # Screen-bounds cull (faces wholly in front only; clipped ones are checked after clipping).
        outside = all_in & ((u.max(1) < -1) | (u.min(1) > w) | (v.max(1) < -1) | (v.min(1) > h))
        drawn = some_in & ~outside
        idx = np.flatnonzero(drawn)
        if len(idx) == 0:
            return []
        if len(idx) > self.max_faces:  # keep the nearest
            idx = idx[np.argsort(xc[idx].min(1))[: self.max_faces]]
        # Sort keys: far to near, then parts farther from the camera's height first, windows last.
        big = faces.big[idx]
        seg_d = _segment_distance(faces.seg[idx], cam_x, cam_y) - faces.seg_pad[idx]
        grp = faces.group[idx]
        grp_d = np.hypot(grp[:, 0] - cam_x, grp[:, 1] - cam_y) - grp[:, 2]
        key = np.maximum(np.where(big, seg_d, grp_d), 0.0)
        zr = faces.zrange[idx]
        zdist = np.maximum(np.maximum(zr[:, 0] - cfg.mount_z, cfg.mount_z - zr[:, 1]), 0.0)
        order = idx[np.lexsort((faces.window[idx], -zdist, -key))]

        # Colours of the drawn faces (code = 1 + position in draw order).
        n_draw = len(order)
        normal = faces.normal[order]
        lam = self._ambient + self._diffuse * np.maximum(normal @ self._sun, 0.0)
        lam = lam + 0.12 * normal[:, 2] - 0.06 * np.abs(normal[:, 0] * s - normal[:, 1] * c)
        mean_depth = np.maximum(xc[order].mean(1), 0.0)
        base = faces.colour[order] * lam[:, None]
        window = faces.window[order]
        base[window] = np.array([45.0, 55.0, 68.0]) * (0.8 + 0.5 * lam[window, None])
        light = self._light
        if self._weather.is_night:
            beam = (
                1.1
                * np.exp(-mean_depth / 18.0)
                * (np.abs(yc[order].mean(1)) < 0.5 * mean_depth + 2)
            )
            col = base * (light[None, :] + beam[:, None] * 0.85)
        else:
            col = base * light
        fog = fog_factor(self._weather, mean_depth)[:, None]
        col = col * (1 - fog) + self._fog_rgb * fog
        self._lut[1 : n_draw + 1] = np.clip(col, 0, 255).astype(np.uint8)
        self._sem_lut[1 : n_draw + 1] = faces.semantic[order]
        self._drawn_faces = (order, xc, yc, zc)

        # Pixel polygons, 4 fractional bits.
        scale = 16.0
        pts = np.empty((n_draw, 4, 2), np.int32)
        uo, vo = u[order], v[order]
        ok = all_in[order]
        pts[ok, :, 0] = np.round(np.clip(uo[ok], -4e4, 4e4) * scale)
        pts[ok, :, 1] = np.round(np.clip(vo[ok], -4e4, 4e4) * scale)
        polys: list[np.ndarray] = list(pts)
        for k in np.flatnonzero(~ok):
            i = order[k]
            poly = _clip_near(np.stack([xc[i], yc[i], zc[i]], 1), near)
            if len(poly) < 3:
                polys[k] = None
                continue
            pu = self.cx - self.fx * poly[:, 1] / poly[:, 0]
            pv = self.cy - self.fy * poly[:, 2] / poly[:, 0]
            polys[k] = np.round(np.stack([np.clip(pu, -4e4, 4e4), np.clip(pv, -4e4, 4e4)], 1)
                                * scale).astype(np.int32)  # fmt: skip

        # Draw far to near; lamps right after their head's front face.
        head = faces.head[order]
        front = faces.front[order]
        lamp_at = set(np.flatnonzero(front).tolist())
        fill = cv2.fillConvexPoly
        for k in range(n_draw):
            poly = polys[k]
            if poly is not None:
                fill(code, poly, k + 1, cv2.LINE_8, 4)
                if k in lamp_at:
                    self._draw_lamps(code, int(head[k]), cam_x, cam_y, c, s, lamps)
        return self._traffic_lights(code, order, head, cam_x, cam_y, c, s, lamps)

    def _draw_lamps(self, code, head, cam_x, cam_y, c, s, lamps) -> None:
        xc, yc, zc = self._to_camera(self._lamps_world[head], cam_x, cam_y, c, s)
        if (xc < self.config.near).any():
            return
        state = LAMP_OFF if lamps is None else int(lamps[head])
        lit = {LAMP_RED: 0, LAMP_YELLOW: 1, LAMP_GREEN: 2}.get(state, -1)
        for k in range(3):
            u = self.cx - self.fx * yc[k] / xc[k]
            v = self.cy - self.fy * zc[k] / xc[k]
            radius = LAMP_RADIUS * self.fx / xc[k]
            centre = (int(round(u * 16)), int(round(v * 16)))
            value = self._lamp_base + 2 * k + (1 if k == lit else 0)
            radius = max(int(round(radius * 16)), 8)
            cv2.circle(code, centre, radius, value, -1, cv2.LINE_8, 4)
            if self._lamp_depth is not None:
                cv2.circle(self._lamp_depth, centre, radius, float(xc[k]), -1, cv2.LINE_8, 4)

    def _traffic_lights(self, code, order, head, cam_x, cam_y, c, s, lamps) -> list[dict]:
        cfg = self.config
        h, w = self.shape
        heads = np.unique(head[head >= 0])
        result = []
        for index in heads.tolist():
            info = self.scene.heads[index]
            dx, dy = cam_x - info.x, cam_y - info.y
            dist = math.hypot(dx, dy)
            if dist > cfg.traffic_light_range or dist < 1e-6:
                continue
            facing = (dx * math.cos(info.yaw) + dy * math.sin(info.yaw)) / dist
            if facing < math.cos(math.radians(cfg.traffic_light_facing)):
                continue
            g = self._head_box[index]
            corners = _box_corners(g)
            xc, yc, zc = self._to_camera(corners, cam_x, cam_y, c, s)
            if (xc < cfg.near).any():
                continue
            u = self.cx - self.fx * yc / xc
            v = self.cy - self.fy * zc / xc
            x0, x1 = (
                max(int(math.floor(u.min() + 0.5)), 0),
                min(int(math.floor(u.max() + 0.5)), w - 1),
            )
            y0, y1 = (
                max(int(math.floor(v.min() + 0.5)), 0),
                min(int(math.floor(v.max() + 0.5)), h - 1),
            )
            if x1 < x0 or y1 < y0:
                continue
            codes = np.flatnonzero(head == index) + 1
            window = code[y0 : y1 + 1, x0 : x1 + 1]
            mine = np.isin(window, codes) | (
                (window >= self._lamp_base) & (window < self._sky_base)
            )
            visible = int(mine.sum())
            if visible == 0:
                continue
            hull = cv2.convexHull(np.stack([u, v], 1).astype(np.float32))
            area = max(float(cv2.contourArea(hull)), 1.0)
            state = LAMP_OFF if lamps is None else int(lamps[index])
            result.append(
                {
                    "index": index,
                    "tls_id": info.tls_id,
                    "box": [x0, y0, x1, y1],
                    "state": LAMP_NAMES[state],
                    "visible_fraction": min(1.0, visible / area),
                    "distance": dist,
                }
            )
        return result

    def _depth(self, code: np.ndarray, faces: Faces) -> np.ndarray:
        """Per-pixel depth along the optical axis: the ground's precomputed, the faces' exact
        (1/depth is affine in the pixel coordinates on a plane), inf for the sky."""
        h, w = self.shape
        hz = self.horizon_row
        depth = np.empty((h, w), np.float32)
        depth[:hz] = np.inf
        depth[hz:] = self.ground_depth[:, None]
        order, xc, yc, zc = getattr(self, "_drawn_faces", (np.zeros(0, int), None, None, None))
        if len(order) == 0:
            return depth
        p = np.stack([xc[order], yc[order], zc[order]], -1)  # (n, 4, 3)
        normal = np.cross(p[:, 1] - p[:, 0], p[:, 3] - p[:, 0])
        d = np.einsum("ij,ij->i", normal, p[:, 0])
        d = np.where(np.abs(d) < 1e-9, 1e-9, d)
        a = -normal[:, 1] / (self.fx * d)
        b = -normal[:, 2] / (self.fy * d)
        c0 = (
            normal[:, 0] + normal[:, 1] * self.cx / self.fx + normal[:, 2] * self.cy / self.fy
        ) / d
        is_face = (code >= 1) & (code <= len(order))
        rr, cc = np.nonzero(is_face)
        k = code[rr, cc] - 1
        inv = a[k] * cc + b[k] * rr + c0[k]
        depth[rr, cc] = 1.0 / np.maximum(inv, 1e-6)
        is_lamp = (code >= self._lamp_base) & (code < self._sky_base)
        depth[is_lamp] = self._lamp_depth[is_lamp]
        return depth


def semantic_palette() -> np.ndarray:
    """(256, 3) uint8 RGB: Cityscapes' colours for the 19 train ids, black for ignore."""
    palette = np.zeros((256, 3), np.uint8)
    palette[:19] = [
        (128, 64, 128), (244, 35, 232), (70, 70, 70), (102, 102, 156), (190, 153, 153),
        (153, 153, 153), (250, 170, 30), (220, 220, 0), (107, 142, 35), (152, 251, 152),
        (70, 130, 180), (220, 20, 60), (255, 0, 0), (0, 0, 142), (0, 0, 70), (0, 60, 100),
        (0, 80, 100), (0, 0, 230), (119, 11, 32),
    ]  # fmt: skip
    return palette


def _box_corners(g: np.ndarray) -> np.ndarray:
    cx, cy, yaw, hl, hw, z0, z1 = g
    c, s = math.cos(yaw), math.sin(yaw)
    out = []
    for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
        x = cx + c * sx * hl - s * sy * hw
        y = cy + s * sx * hl + c * sy * hw
        out.append((x, y, z0))
        out.append((x, y, z1))
    return np.array(out)


# ------------------------------------------------------------------------------ benchmark
def bench_camera(
    camera: Camera,
    poses: list[tuple[float, float, float]],
    dynamic: list[SceneBoxes] | None = None,
    lamps: np.ndarray | None = None,
    weather: Weather | None = None,
    repeats: int = 1,
) -> dict[str, float]:
    """Mean seconds per frame of each part over ``poses`` (x, y, yaw) × ``repeats``, plus the
    mean number of faces drawn. ``dynamic``: one SceneBoxes per pose (or None)."""
    totals: dict[str, float] = {}
    n = 0
    camera.render(*poses[0], dynamic[0] if dynamic else None, lamps, weather)  # warm the caches
    for _ in range(repeats):
        for i, pose in enumerate(poses):
            frame = camera.render(*pose, dynamic[i] if dynamic else None, lamps, weather)
            for key, value in frame.timings.items():
                totals[key] = totals.get(key, 0.0) + value
            totals["faces"] = totals.get("faces", 0.0) + len(camera._drawn_faces[0])
            n += 1
    return {key: value / n for key, value in totals.items()}
