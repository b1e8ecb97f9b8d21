"""Per-pixel depth (a z-buffer) for upright boxes seen by a level pinhole camera.

Every object of the scene is an upright box (cogtf_bench/sensors/scene.py) and the camera is level
(pitch 0, no roll), so each image column is a vertical plane through the camera. In that plane a
box is the rectangle [X_in, X_out] × [z0, z1] (X = depth along the optical axis; X_in/X_out from a
2-D slab test of the column's ray against the footprint, as the LiDAR does per azimuth), and the
rows that see it are one run of at most three spans:

* the side face the ray enters by, at the same depth X_in for every row (with a glass span inside
  it on glazed boxes: car cabins, the upper band of buses and trucks);
* the top face above it (a box below the camera), depth ``(z1 − h) / slope(row)``;
* the bottom face below it (a lifted box above the camera), depth ``(z0 − h) / slope(row)``.

Every pixel of every span is a fragment with the key ``float32 bits of its depth << 32 | code``
(positive floats order like their bits); the z-buffer keeps the smallest key of each pixel, so
occlusion is exact per pixel whatever the sizes and angles of the boxes. Fragments behind a
column's nearest wall (a ground-standing box taller than the camera) and below its top edge are
never generated: they could not win.

The loops (boxes → columns → rows) are one compiled kernel (cogtf_bench/sensors/compiled.py):
NumPy spent most of this in per-call overhead and memory passes over ≈ 2000 (column, box) pairs.

The z-buffer starts from a background code image (the ground and sky) at infinite depth, so after
the minimum the low 32 bits of every key are the pixel's final code. Box codes:
``box_code_base + box * FACE_CODES + face``, faces 0–3 the sides (footprint edge j from corner j
to j + 1 of the corners (+l, +w), (−l, +w), (−l, −w), (+l, −w): the +y, −x, −y and +x faces),
4 top, 5 bottom, 6–9 glass on sides 0–3.
"""

from __future__ import annotations

import math

import numpy as np

from cogtf_bench.sensors.compiled import kernel, nan_max, nan_min

FACE_CODES = 10
TOP, BOTTOM, GLASS = 4, 5, 6
_FAR = np.int64(np.float32(np.inf).view(np.int32)) << 32  # the background's depth: inf
_SX = np.array([1.0, -1.0, -1.0, 1.0])  # footprint corners (+l, +w), (−l, +w), (−l, −w), (+l, −w)
_SY = np.array([1.0, 1.0, -1.0, -1.0])


class ColumnRaster:
    """The z-buffer of one camera: ``width`` × ``height`` px, focal ``fx``, ``fy`` px, principal
    point ``cx``, ``cy`` px (pixel centres at integer coordinates), near plane ``near`` m, the
    camera ``mount_z`` m above the flat ground."""

    def __init__(self, width: int, height: int, fx: float, fy: float, cx: float, cy: float,
                 near: float, mount_z: float) -> None:  # fmt: skip
        self.width, self.height = width, height
        self.fx, self.fy, self.cx, self.cy, self.near = fx, fy, cx, cy, near
        self.column_slope = -(np.arange(width) - cx) / fx  # Y / X of each column's ray
        slope = (cy - np.arange(height)) / fy  # z / X of each row's ray
        with np.errstate(divide="ignore"):
            # Depth per metre of height below/above the camera, per row (caps: X = dz · this).
            self.depth_per_dz = (1.0 / slope).astype(np.float32)
        self._zbuffer = np.empty(width * height, np.int64)
        self.codes = np.empty((height, width), np.int32)  # the last render's codes
        self.fragments = 0  # of the last render (for the benchmark)
        self._wall_z0 = 0.05 - mount_z  # boxes standing on the ground start below this
        self._no_glass = np.full((1, 3), np.nan)

    def render(
        self,
        boxes: np.ndarray,
        glass: np.ndarray | None,
        background: np.ndarray,
        box_code_base: int = 1,
    ) -> np.ndarray:
        """The z-buffer keys (height, width) int64 of ``boxes`` (B, 8) in the camera frame:
        X (forward), Y (left) of the centre m, cos and sin of the yaw relative to the optical
        axis, half length, half width m, z0 and z1 m relative to the camera height, in front of
        ``background`` (height, width) int32 codes at infinite depth.
        ``glass`` (B, 3): glass band bottom and top (relative heights, m) and the inset fraction
        at each end of a side, NaN rows for boxes without glass (None: no glass at all).
        Decode with :func:`key_codes` (every pixel's code; also left in ``self.codes``) and
        :func:`key_depths`."""
        boxes = np.ascontiguousarray(boxes, np.float64).reshape(-1, 8)
        has_glass = glass is not None
        glass = np.ascontiguousarray(glass, np.float64) if has_glass else self._no_glass
        self.fragments = _render(
            boxes, glass, has_glass, int(box_code_base), np.ascontiguousarray(background, np.int32),
            self.column_slope, self.depth_per_dz, self.fx, self.fy, self.cx, self.cy, self.near,
            self._wall_z0, self._zbuffer, self.codes,
        )  # fmt: skip
        return self._zbuffer.reshape(self.height, self.width)


# --------------------------------------------------------------------------------- kernels
# Each step rounds as the NumPy version of this rasteriser did (same operations, same order,
# float64 unless noted), so the images are bit-identical to it.
@kernel
def _key(depth, code):
    """The z-buffer key of a fragment: float32 bits of ``depth`` above the int32 ``code``."""
    return (np.int64(np.float32(depth).view(np.int32)) << 32) | code


@kernel
def _column_range(x, y, c, s, hl, hw, fx, cx, near, width):
    """First and last column (inclusive) whose ray centre sees the footprint's part in front of
    the near plane (last < first: none)."""
    px, py = np.empty(4), np.empty(4)
    for j in range(4):
        px[j] = x + c * (_SX[j] * hl) - s * (_SY[j] * hw)
        py[j] = y + s * (_SX[j] * hl) + c * (_SY[j] * hw)
    u_min, u_max = np.inf, -np.inf
    if px.min() >= near:  # the common case: wholly in front
        for j in range(4):
            u = cx - fx * py[j] / px[j]
            u_min, u_max = min(u_min, u), max(u_max, u)
    else:  # the corners in front and the edges' crossings of the near plane
        for j in range(4):
            q = (j + 1) % 4
            if px[j] >= near:
                u = cx - fx * py[j] / px[j]
                u_min, u_max = min(u_min, u), max(u_max, u)
            if (px[j] - near) * (px[q] - near) < 0:
                cut_y = py[j] + (near - px[j]) / (px[q] - px[j]) * (py[q] - py[j])
                u = cx - (fx / near) * cut_y
                u_min, u_max = min(u_min, u), max(u_max, u)
    first = math.ceil(min(max(u_min, -1.0), width))
    last = math.floor(min(max(u_max, -1.0), width))
    return max(first, 0), min(last, width - 1)


@kernel
def _slab(x, y, c, s, hl, hw, k, near):
    """The column ray (1, k) per metre of X against the footprint: whether it meets it in front
    of the near plane, X_in (≥ near), X_out, the entry side (0–3) and the entry point's fraction
    along that side."""
    ox, oy = -(c * x + s * y), s * x - c * y  # the camera in the box frame
    dx, dy = c + s * k, c * k - s  # the ray per metre of X, in the box frame
    inv_x, inv_y = 1.0 / dx, 1.0 / dy
    ax, bx = (-hl - ox) * inv_x, (hl - ox) * inv_x
    ay, by = (-hw - oy) * inv_y, (hw - oy) * inv_y
    near_x, near_y = nan_min(ax, bx), nan_min(ay, by)
    x_in = nan_max(near_x, near_y)
    x_out = nan_min(nan_max(ax, bx), nan_max(ay, by))
    if not (x_in <= x_out and x_out >= near):
        return False, 0.0, 0.0, 0, 0.0
    x_in = nan_max(x_in, near)
    if near_x >= near_y:  # entered through an end (±x face)
        side = 1 if dx > 0 else 3
        frac = (oy + x_in * dy + hw) / (2 * hw)
    else:
        side = 2 if dy > 0 else 0
        frac = (ox + x_in * dx + hl) / (2 * hl)
    return True, x_in, x_out, side, frac


@kernel
def _span(zb, column, r0, r1, key, width, height):
    """Rows r0…r1 (floats, clipped to the image) of ``column`` at one key; the pixels drawn."""
    first = np.int32(max(r0, 0.0))
    last = np.int32(min(r1, height - 1.0))
    for row in range(first, last + 1):
        i = row * width + column
        if key < zb[i]:
            zb[i] = key
    return max(last - first + 1, 0)


@kernel
def _cap(zb, column, r0, r1, dz, code, depth_per_dz, width, height):
    """A top or bottom face's rows r0…r1 of ``column``: depth dz · depth_per_dz[row] (float32)."""
    first = np.int32(max(r0, 0.0))
    last = np.int32(min(r1, height - 1.0))
    dz32 = np.float32(dz)
    for row in range(first, last + 1):
        i = row * width + column
        key = _key(dz32 * depth_per_dz[row], code)
        if key < zb[i]:
            zb[i] = key
    return max(last - first + 1, 0)


@kernel
def _walls(boxes, columns, column_slope, fx, fy, cx, cy, near, wall_z0, width):
    """Per column, the depth X_out of its nearest wall (a ground-standing box taller than the
    camera; inf: none) and the last row above that wall's top edge."""
    occ_x32 = np.full(width, np.float32(np.inf))
    occ_x = np.full(width, np.inf)
    occ_top = np.zeros(width, np.int64)
    for b in range(boxes.shape[0]):
        x, y, c, s, hl, hw, z0, z1 = boxes[b]
        if not (z1 >= 0 and z0 <= wall_z0):
            continue
        for col in range(columns[b, 0], columns[b, 1] + 1):
            hit, x_in, x_out, _, _ = _slab(x, y, c, s, hl, hw, column_slope[col], near)
            # The nearest by float32 depth, the first box on ties (as a packed-key minimum).
            if hit and np.float32(x_out) < occ_x32[col]:
                occ_x32[col], occ_x[col] = np.float32(x_out), x_out
                occ_top[col] = np.int64(math.ceil(cy - fy * z1 / x_in)) - 1
    return occ_x, occ_top


@kernel
def _render(boxes, glass, has_glass, code_base, background, column_slope, depth_per_dz, fx, fy,
            cx, cy, near, wall_z0, zb, codes):  # fmt: skip
    """Fill ``zb`` (H·W int64 keys) and ``codes`` (H, W) int32; the number of fragments."""
    height, width = codes.shape
    far = np.int64(np.float32(np.inf).view(np.int32)) << 32
    flat_bg = background.reshape(-1)
    for i in range(zb.shape[0]):
        zb[i] = far | flat_bg[i]
    n = boxes.shape[0]
    columns = np.empty((n, 2), np.int64)
    for b in range(n):
        x, y, c, s, hl, hw = boxes[b, :6]
        columns[b, 0], columns[b, 1] = _column_range(x, y, c, s, hl, hw, fx, cx, near, width)
    occ_x, occ_top = _walls(boxes, columns, column_slope, fx, fy, cx, cy, near, wall_z0, width)
    fragments = 0
    for b in range(n):
        x, y, c, s, hl, hw, z0, z1 = boxes[b]
        code = b * 10 + code_base
        g_lo, g_hi, inset = glass[b] if has_glass else glass[0]
        for col in range(columns[b, 0], columns[b, 1] + 1):
            hit, x_in, x_out, side, frac = _slab(x, y, c, s, hl, hw, column_slope[col], near)
            if not hit:
                continue
            limit = float(occ_top[col]) if x_in > occ_x[col] else height - 1.0
            first = math.ceil(cy - fy * z1 / x_in)  # the side face's rows, unclipped
            last = math.floor(cy - fy * z0 / x_in)
            r1 = min(float(last), limit)
            key = _key(x_in, code + side)
            if frac >= inset and frac <= 1.0 - inset:  # glazed (NaN: never)
                g0 = math.ceil(cy - fy * g_hi / x_in)
                g1 = math.floor(cy - fy * g_lo / x_in)
                glass_key = _key(x_in, code + 6 + side)
                fragments += _span(zb, col, first, min(r1, g0 - 1.0), key, width, height)
                fragments += _span(zb, col, max(first, g0), min(r1, g1), glass_key, width, height)
                fragments += _span(zb, col, max(first, g1 + 1), r1, key, width, height)
            else:
                fragments += _span(zb, col, first, r1, key, width, height)
            # Caps: the top of a box below the camera, the bottom of one above it.
            if z1 < 0:
                r0 = math.ceil(cy - fy * z1 / x_out)
                fragments += _cap(zb, col, r0, min(first - 1.0, limit), z1, code + 4,
                                  depth_per_dz, width, height)  # fmt: skip
            elif z0 > 0:
                r_end = math.floor(cy - fy * z0 / x_out)
                fragments += _cap(zb, col, last + 1.0, min(float(r_end), limit), z0, code + 5,
                                  depth_per_dz, width, height)  # fmt: skip
    flat_codes = codes.reshape(-1)
    for i in range(zb.shape[0]):
        flat_codes[i] = np.int32(zb[i] & 0xFFFFFFFF)
    return fragments


def key_codes(keys: np.ndarray) -> np.ndarray:
    """The code of every pixel of a z-buffer (int32: the keys' low 32 bits)."""
    return keys.astype(np.int32)  # an int64 → int32 cast keeps the low 32 bits


def key_depths(keys: np.ndarray) -> np.ndarray:
    """The depth of every pixel (m along the optical axis, float32; inf on the background)."""
    return (keys >> 32).astype(np.int32).view(np.float32)
