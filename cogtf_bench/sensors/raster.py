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
(positive floats order like their bits); ``np.minimum.at`` over the z-buffer keeps the nearest
fragment of each pixel, so occlusion is exact per pixel whatever the sizes and angles of the boxes.
Fragments behind a column's nearest wall (a ground-standing box taller than the camera) and below
its top edge are never generated: they could not win.

The z-buffer starts from a background code image (the ground and sky) at infinite depth, so after
the minimum the low 32 bits of every key are the pixel's final code. Box codes:
``box_code_base + box * FACE_CODES + face``, faces 0–3 the sides (footprint edge j from corner j
to j + 1 of the corners (+l, +w), (−l, +w), (−l, −w), (+l, −w): the +y, −x, −y and +x faces),
4 top, 5 bottom, 6–9 glass on sides 0–3.
"""

from __future__ import annotations

import numpy as np

FACE_CODES = 10
TOP, BOTTOM, GLASS = 4, 5, 6
NO_HIT = np.int64(0x7FFFFFFFFFFFFFFF)  # per column, for the wall search
_FAR = np.int64(np.float32(np.inf).view(np.int32)) << 32  # the background's depth: inf
_CODE_MASK = np.int64(0xFFFFFFFF)
_SX = np.array([1.0, -1.0, -1.0, 1.0])  # footprint corners (+l, +w), (−l, +w), (−l, −w), (+l, −w)
_SY = np.array([1.0, 1.0, -1.0, -1.0])
_NEXT = np.array([1, 2, 3, 0])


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
        self.fragments = 0  # of the last render (for the benchmark)
        self._ramp = np.arange(1 << 16, dtype=np.int32)  # 0, 1, 2, … (grown on demand)
        self._ramp_rows = self._ramp * np.int32(width)  # … and as row offsets in the buffer
        self._wall_z0 = 0.05 - mount_z  # boxes standing on the ground start below this

    # ----------------------------------------------------------------------------- public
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
        Decode with :func:`key_codes` (every pixel's code) and :func:`key_depths`."""
        zb = self._zbuffer
        np.bitwise_or(background.reshape(-1), _FAR, out=zb)
        self.fragments = 0
        boxes = np.asarray(boxes, np.float64).reshape(-1, 8)
        if len(boxes):
            pairs = self._pairs(boxes)
            if len(pairs[0]):
                self._draw(zb, boxes, glass, box_code_base, *pairs)
        return zb.reshape(self.height, self.width)

    # ----------------------------------------------------------------------------- pairs
    def _column_ranges(self, boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """First and last column (inclusive) whose ray centre sees each footprint's part in front
        of the near plane (last < first: none)."""
        x, y, c, s, hl, hw = (boxes[:, i : i + 1] for i in range(6))
        px = x + c * (_SX * hl) - s * (_SY * hw)  # (B, 4) footprint corners, counter-clockwise
        py = y + s * (_SX * hl) + c * (_SY * hw)
        near = self.near
        ahead = px.min(1) >= near
        u_min, u_max = np.empty(len(boxes)), np.empty(len(boxes))
        u = self.cx - self.fx * py[ahead] / px[ahead]  # the common case: wholly in front
        u_min[ahead], u_max[ahead] = u.min(1), u.max(1)
        cut = np.flatnonzero(~ahead)
        if len(cut):  # the corners in front and the edges' crossings of the near plane
            px, py = px[cut], py[cut]
            qx, qy = px[:, _NEXT], py[:, _NEXT]
            cross = (px - near) * (qx - near) < 0
            with np.errstate(divide="ignore", invalid="ignore"):
                u_corner = np.where(px >= near, self.cx - self.fx * py / px, np.nan)
                cut_y = py + (near - px) / (qx - px) * (qy - py)
                u_cut = np.where(cross, self.cx - (self.fx / near) * cut_y, np.nan)
            u = np.concatenate([u_corner, u_cut], 1)
            seen = ~np.isnan(u).all(1)
            u_min[cut] = np.where(seen, np.fmin.reduce(u, 1), np.inf)
            u_max[cut] = np.where(seen, np.fmax.reduce(u, 1), -np.inf)
        first = np.ceil(np.clip(u_min, -1.0, self.width)).astype(np.int64)
        last = np.floor(np.clip(u_max, -1.0, self.width)).astype(np.int64)
        return np.maximum(first, 0), np.minimum(last, self.width - 1)

    def _pairs(self, boxes: np.ndarray):
        """(column, box) pairs whose ray meets the footprint in front of the near plane: column,
        box, X_in, X_out, entry side (0–3), the entry point's fraction along that side, and the
        last row not hidden behind the column's nearest wall (a ground-standing box taller than
        the camera, whose far side lies nearer than this pair's entry)."""
        first, last = self._column_ranges(boxes)
        count = np.maximum(last - first + 1, 0)
        box = np.repeat(np.arange(len(boxes)), count)
        start = np.cumsum(count) - count
        column = np.repeat(first - start, count) + np.arange(len(box))
        x, y, c, s, hl, hw = boxes[box, :6].T
        k = self.column_slope[column]
        ox, oy = -(c * x + s * y), s * x - c * y  # the camera in the box frame
        dx, dy = c + s * k, c * k - s  # the ray (1, k) per metre of X, in the box frame
        with np.errstate(divide="ignore", invalid="ignore"):
            inv_x, inv_y = 1.0 / dx, 1.0 / dy
            ax, bx = (-hl - ox) * inv_x, (hl - ox) * inv_x
            ay, by = (-hw - oy) * inv_y, (hw - oy) * inv_y
            near_x, near_y = np.minimum(ax, bx), np.minimum(ay, by)
            x_in = np.maximum(near_x, near_y)
            x_out = np.minimum(np.maximum(ax, bx), np.maximum(ay, by))
        m = np.flatnonzero((x_in <= x_out) & (x_out >= self.near))
        column, box, x_in, x_out = column[m], box[m], np.maximum(x_in[m], self.near), x_out[m]
        by_x = near_x[m] >= near_y[m]  # entered through an end (±x face)
        dx, dy = dx[m], dy[m]
        side = np.where(by_x, np.where(dx > 0, 1, 3), np.where(dy > 0, 2, 0))
        ex, ey = ox[m] + x_in * dx, oy[m] + x_in * dy  # entry point, box frame
        frac = np.where(by_x, (ey + hw[m]) / (2 * hw[m]), (ex + hl[m]) / (2 * hl[m]))

        # Occlusion cull (saves fragments, changes no pixel): rays that reach past a wall went
        # over its top edge, so rows below that edge cannot see anything behind it.
        z0, z1 = boxes[box, 6], boxes[box, 7]
        limit = np.full(len(box), self.height - 1, np.int64)
        wall = np.flatnonzero((z1 >= 0) & (z0 <= self._wall_z0))
        if len(wall):
            nearest = np.full(self.width, NO_HIT)
            key = (x_out[wall].astype(np.float32).view(np.int32).astype(np.int64) << 32) | wall
            np.minimum.at(nearest, column[wall], key)
            has = nearest != NO_HIT
            pair = (nearest[has] & _CODE_MASK).astype(np.int64)
            occ_x = np.full(self.width, np.inf)
            occ_x[has] = x_out[pair]
            occ_top = np.zeros(self.width, np.int64)
            occ_top[has] = np.ceil(self.cy - self.fy * z1[pair] / x_in[pair]) - 1
            behind = x_in > occ_x[column]
            limit[behind] = occ_top[column[behind]]
        return column, box, x_in, x_out, side, frac, z0, z1, limit

    # ----------------------------------------------------------------------------- spans
    def _draw(self, zb, boxes, glass, code_base, column, box, x_in, x_out, side, frac, z0, z1,
              limit):  # fmt: skip
        """Every fragment of every pair into the z-buffer (nearest key wins)."""
        cy, fy = self.cy, self.fy
        first = np.ceil(cy - fy * z1 / x_in)  # the side face's rows, unclipped
        last = np.floor(cy - fy * z0 / x_in)
        code = box * FACE_CODES + code_base
        # Constant-depth spans: the side face (split around its glass band where it has one).
        r0, r1, span_code, pair = first, np.minimum(last, limit), code + side, None
        if glass is not None:
            g = glass[box]
            glazed = np.flatnonzero((frac >= g[:, 2]) & (frac <= 1.0 - g[:, 2]))  # NaN: never
            if len(glazed):
                g0 = np.ceil(cy - fy * g[glazed, 1] / x_in[glazed])
                g1 = np.floor(cy - fy * g[glazed, 0] / x_in[glazed])
                upper = r1.copy()
                upper[glazed] = np.minimum(upper[glazed], g0 - 1)
                f, r = first[glazed], r1[glazed]
                r0 = np.concatenate([first, np.maximum(f, g0), np.maximum(f, g1 + 1)])
                r1 = np.concatenate([upper, np.minimum(r, g1), r])
                c, sg = code[glazed], side[glazed]
                span_code = np.concatenate([span_code, c + GLASS + sg, c + sg])
                pair = np.concatenate([np.arange(len(box)), glazed, glazed])
        span_x = x_in if pair is None else x_in[pair]
        cols = column if pair is None else column[pair]
        key = (span_x.astype(np.float32).view(np.int32).astype(np.int64) << 32) | span_code
        pixel, count, _ = self._spans(cols, r0, r1)
        np.minimum.at(zb, pixel, np.repeat(key, count))
        self.fragments = len(pixel)

        # Caps: the top of a box below the camera, the bottom of one above it.
        top = np.flatnonzero(z1 < 0)
        bottom = np.flatnonzero(z0 > 0)
        if len(top) + len(bottom) == 0:
            return
        r0 = np.concatenate([np.ceil(cy - fy * z1[top] / x_out[top]), last[bottom] + 1])
        r1 = np.concatenate([first[top] - 1, np.floor(cy - fy * z0[bottom] / x_out[bottom])])
        sel = np.concatenate([top, bottom])
        dz = np.concatenate([z1[top], z0[bottom]]).astype(np.float32)
        cap_code = np.concatenate([code[top] + TOP, code[bottom] + BOTTOM])
        pixel, count, rows = self._spans(column[sel], r0, np.minimum(r1, limit[sel]), rows=True)
        depth = np.repeat(dz, count) * self.depth_per_dz[rows]
        key = (depth.view(np.int32).astype(np.int64) << 32) | np.repeat(cap_code, count)
        np.minimum.at(zb, pixel, key)
        self.fragments += len(pixel)

    def _spans(self, column, r0, r1, rows: bool = False):
        """Row-major pixel indices (int32) of rows r0…r1 (clipped to the image) of each span in
        ``column``, the clipped row count of each span, and (``rows``) each pixel's row."""
        w = self.width
        r0 = np.maximum(r0, 0).astype(np.int32)
        count = np.minimum(r1, self.height - 1).astype(np.int32) - r0 + 1
        np.maximum(count, 0, out=count)
        start = np.cumsum(count, dtype=np.int32) - count
        total = int(start[-1] + count[-1]) if len(count) else 0
        if total > len(self._ramp):
            self._ramp = np.arange(2 * total, dtype=np.int32)
            self._ramp_rows = self._ramp * np.int32(w)
        if not rows:  # pixel = (r0 + i) · w + column, i counting from each span's start
            base = (r0 - start) * np.int32(w) + column.astype(np.int32)
            return np.repeat(base, count) + self._ramp_rows[:total], count, None
        row = np.repeat(r0 - start, count) + self._ramp[:total]
        return row * np.int32(w) + np.repeat(column.astype(np.int32), count), count, row


def key_codes(keys: np.ndarray) -> np.ndarray:
    """The code of every pixel of a z-buffer (int32: the keys' low 32 bits)."""
    return keys.astype(np.int32)  # an int64 → int32 cast keeps the low 32 bits


def key_depths(keys: np.ndarray) -> np.ndarray:
    """The depth of every pixel (m along the optical axis, float32; inf on the background)."""
    return (keys >> 32).astype(np.int32).view(np.float32)
