"""Pseudo-LiDAR: a spinning 64-channel LiDAR ray-cast against the shared 3-D scene, and its BEV.

The model (docs/design.md §3, docs/sensors.md "LiDAR"): ``channels`` beams evenly spaced in elevation
from ``upper_fov_deg`` down to ``lower_fov_deg``, ``azimuth_steps`` evenly spaced azimuths per
revolution (azimuth 0 = straight ahead), one full 360° sweep per step. Every ray is cast from the
mount against the flat ground (z = 0) and every box of the scene (side faces, tops and bottoms);
only the first hit is kept (occlusion), hits farther than ``range_m`` are dropped. The ego's own
box is not in the scene: the sensor does not see its own car (CARLA users filter those points).

Points come back in the **ego frame** (origin = centre of the ego's bounding box, x forward,
y left, z = height above the flat ground) as float32 ``(N, 4)``: x, y, z, Cityscapes train id of
what was hit (ground points take the id of the ground material under them: road, sidewalk or
terrain).

How it is fast (≈0.7 ms per BEV step on one loaded core, see
``cogtf_bench.benchmarks.sensor_bench.bench_lidar``): the ground is flat
and the sensor fixed on the ego, so ground hits and their histogram are constant tables in the ego
frame. Only rays that meet a box need work, found by structure rather than brute force: each box
covers an azimuth interval seen from the sensor; for each (azimuth column, box) pair a 2-D
ray/rectangle slab test gives the horizontal entry/exit distances [s_in, s_out]; for the beams
whose slope can reach the box (one run of channels) the ray's height z(s) = h + s·tan(elevation)
is clipped to the box's [z0, z1] (side faces, tops and bottoms alike); the first hit per ray is
the smallest packed (distance, box) key; the histogram is the ground's, recounted only in the
cells that change. The loops are compiled kernels (cogtf_bench/sensors/compiled.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from cogtf_bench.sensors.compiled import kernel, nan_max, nan_min
from cogtf_bench.sensors.scene import (
    IGNORE,
    MATERIAL_SEMANTIC,
    ROAD,
    TERRAIN_MATERIAL,
    SceneBoxes,
)

# Low bits of the packed (distance, box) sort key that hold the candidate-box index.
_BOX_BITS = 20
_BOX_MASK = (1 << _BOX_BITS) - 1
_NO_HIT_KEY = int(np.float32(np.inf).view(np.int32)) << _BOX_BITS


@dataclass(frozen=True)
class LidarConfig:
    """Pseudo-LiDAR settings (metres, degrees). Defaults are docs/design.md §3.

    ``channels`` beams evenly spaced from ``upper_fov_deg`` down to ``lower_fov_deg`` (64 beams,
    +10° … −30°, 0.635° apart); ``azimuth_steps`` rays per beam per revolution, azimuth 0 straight
    ahead, counter-clockwise: 1024 gives 64 × 1024 = 65,536 rays per sweep, about CARLA's TransFuser
    setting (600,000 points/s at 10 Hz rotation = 937.5 azimuths per beam and revolution).
    The mount is ``mount_x`` ahead of the ego origin (bounding-box centre) and ``mount_z`` above
    the ground. ``noise_std_m`` adds seeded (``seed``) Gaussian noise to each point's range
    (0 = exact). Whether the environment also returns the raw point cloud is the sensor suite's
    ``lidar_points`` switch (cogtf_bench/sensors/suite.py); the histogram never needs it.

    BEV (``bev_histogram``): ``bev_ahead_m`` ahead of the ego origin × ±``bev_half_width_m``,
    ``bev_pixels_per_m`` pixels per metre, channel 0 = points at or below ``bev_split_m`` (ground),
    channel 1 = above, counts capped at ``bev_max_count`` and divided by it.
    """

    channels: int = 64
    upper_fov_deg: float = 10.0
    lower_fov_deg: float = -30.0
    range_m: float = 85.0
    azimuth_steps: int = 1024
    mount_x: float = 1.3
    mount_z: float = 2.5
    noise_std_m: float = 0.0
    seed: int = 0
    bev_ahead_m: float = 32.0
    bev_half_width_m: float = 16.0
    bev_pixels_per_m: float = 8.0
    bev_split_m: float = 0.5
    bev_max_count: int = 5

    def __post_init__(self) -> None:
        if self.channels < 2 or self.azimuth_steps < 8:
            raise ValueError("LidarConfig needs at least 2 channels and 8 azimuth steps")
        if not self.upper_fov_deg > self.lower_fov_deg:
            raise ValueError("upper_fov_deg must be above lower_fov_deg")
        if self.mount_x < 0 or self.mount_x >= self.bev_ahead_m or self.mount_z <= 0:
            raise ValueError("the mount must be above the ground and inside the BEV area")

    @property
    def bev_shape(self) -> tuple[int, int, int]:
        """(2, rows, cols) of the histogram: (2, 256, 256) by default."""
        rows = int(round(self.bev_ahead_m * self.bev_pixels_per_m))
        cols = int(round(2 * self.bev_half_width_m * self.bev_pixels_per_m))
        return 2, rows, cols

    @property
    def rays_per_sweep(self) -> int:
        """Rays per full sweep, the most points a sweep can return (65,536 by default)."""
        return self.channels * self.azimuth_steps


class BoxScene(Protocol):
    """What the LiDAR needs of a scene: static ``boxes`` (``SceneBoxes``) and, optionally, a
    ``ground`` map (``GroundMap``) that labels the ground points. ``StaticScene`` is one."""

    boxes: SceneBoxes


@dataclass
class LidarHits:
    """The rays whose first hit is a box: azimuth column, channel, horizontal distance from the
    sensor (m, float32) and the box's Cityscapes id, as parallel (H,) arrays."""

    column: np.ndarray
    channel: np.ndarray
    distance: np.ndarray
    semantic: np.ndarray


class Lidar:
    """A spinning LiDAR on the ego looking at ``scene`` (static boxes) plus per-step dynamic boxes.

    Build once per town (ray tables, the ground table and its histogram are precomputed), then
    call ``histogram`` (the observation) and/or ``sweep`` (points) every step. Not thread-safe.
    """

    def __init__(self, config: LidarConfig, scene: BoxScene) -> None:
        self.config = c = config
        geometry = np.asarray(scene.boxes.geometry, dtype=np.float64).reshape(-1, 7)
        self._static_geometry = geometry
        self._static_semantic = np.asarray(scene.boxes.semantic, dtype=np.uint8)
        self._static_radius = np.hypot(geometry[:, 3], geometry[:, 4])
        self._ground = getattr(scene, "ground", None)
        if self._ground is not None:  # material → Cityscapes id per ground cell, terrain last
            semantic = MATERIAL_SEMANTIC[self._ground.material.reshape(-1)]
            self._ground_semantic = np.append(semantic, MATERIAL_SEMANTIC[TERRAIN_MATERIAL])
        self.start_episode()  # the raw points' noise generator

        # Ray tables. Ray (column j, channel k) has id j · channels + k everywhere below.
        self.elevations = np.radians(np.linspace(c.upper_fov_deg, c.lower_fov_deg, c.channels))
        self.azimuths = np.arange(c.azimuth_steps) * (2 * math.pi / c.azimuth_steps)
        self._n_up = int(np.count_nonzero(self.elevations > 0))  # beams sorted top down
        tan = np.tan(self.elevations)
        tan = np.where(np.abs(tan) < 1e-9, 1e-9, tan)  # a level beam never meets a z-plane
        self._tan = tan.astype(np.float32)
        self._inv_tan = (1.0 / tan).astype(np.float32)
        # Horizontal distance at which each beam reaches the range limit.
        self._s_range = (c.range_m * np.cos(self.elevations)).astype(np.float32)
        self._cos_az, self._sin_az = np.cos(self.azimuths), np.sin(self.azimuths)
        self._cos_az32 = self._cos_az.astype(np.float32)
        self._sin_az32 = self._sin_az.astype(np.float32)
        self._bev_exit = self._bev_exit_distances().astype(np.float32)
        self._first_key = np.full(c.rays_per_sweep, _NO_HIT_KEY, dtype=np.int64)
        n = c.rays_per_sweep  # at most one box hit per ray: the kernel's output buffers
        self._hits = (np.empty(n, np.int64), np.empty(n, np.int64), np.empty(n, np.float32),
                      np.empty(n, np.int64))  # fmt: skip
        self._touched = np.empty(n, np.int64)

        # Ground hits (s = h / tan(-elevation) for downward beams) are constant in the ego frame.
        ids, points = self._ground_table()
        self._ground_ids_full, self._ground_points_full = ids, points
        inside = _in_bev_area(points[:, 0], points[:, 1], c)
        self._ground_ids_bev, self._ground_points_bev = ids[inside], points[inside]
        # ... and so is their histogram: a step only moves the rays that boxes block.
        cells = _bev_cells(points[:, 0], points[:, 1], points[:, 2], c)
        # int32 tables: the recount reads them at random, half the bytes stay cached.
        self._ground_cell_of_ray = np.full(c.rays_per_sweep, -1, dtype=np.int32)
        self._ground_cell_of_ray[ids] = cells
        counts = np.bincount(cells[cells >= 0], minlength=math.prod(c.bev_shape))
        self._ground_counts = counts.astype(np.int32)
        self._scratch_counts = self._ground_counts.copy()
        self._count_scale = (np.arange(c.bev_max_count + 1) / c.bev_max_count).astype(np.float32)
        self._ground_hist = self._count_scale[np.minimum(self._ground_counts, c.bev_max_count)]

    # ----------------------------------------------------------------------------- public

    def start_episode(self) -> None:
        """Restart the raw points' range noise from the seed, as a new LiDAR would."""
        self._rng = np.random.default_rng(self.config.seed)

    def sweep(
        self,
        ego_x: float,
        ego_y: float,
        ego_yaw: float,
        dynamic: SceneBoxes | None = None,
        full: bool = False,
        labels: bool = True,
    ) -> np.ndarray:
        """One sweep with the ego at world pose (``ego_x``, ``ego_y``, ``ego_yaw``) (m, rad).

        ``dynamic``: this step's actor boxes (``scene.dynamic_boxes(actors)``), world frame.
        ``full=False`` casts only what can land in the BEV area (x in [0, bev_ahead_m],
        |y| <= bev_half_width_m in the ego frame) and returns only those points; its histogram is
        identical to a full sweep's. ``full=True`` returns every hit within range.
        ``labels=False`` skips the ground-material lookup (ground points then carry 255).

        Returns float32 (N, 4): ego-frame x, y, z (m above the ground) and the Cityscapes train id
        of what was hit. Ground points come first (ordered by ray), then box hits.
        """
        c = self.config
        hits = self.cast(ego_x, ego_y, ego_yaw, dynamic, full)
        box_points = np.empty((len(hits.distance), 4), dtype=np.float32)
        box_points[:, 0], box_points[:, 1], box_points[:, 2] = self._hit_xyz(hits)
        box_points[:, 3] = hits.semantic

        ground_ids = self._ground_ids_full if full else self._ground_ids_bev
        ground_xyz = self._ground_points_full if full else self._ground_points_bev
        blocked = np.zeros(c.rays_per_sweep, dtype=bool)
        blocked[hits.column * c.channels + hits.channel] = True
        ground_xyz = ground_xyz[~blocked[ground_ids]]
        ground_points = np.empty((len(ground_xyz), 4), dtype=np.float32)
        ground_points[:, :3] = ground_xyz
        if labels:
            ground_points[:, 3] = self._ground_labels(ground_xyz, ego_x, ego_y, ego_yaw)
        else:
            ground_points[:, 3] = IGNORE
        points = np.concatenate([ground_points, box_points])
        if c.noise_std_m > 0:
            points = self._add_noise(points)
        return points

    def histogram(
        self, ego_x: float, ego_y: float, ego_yaw: float, dynamic: SceneBoxes | None = None
    ) -> np.ndarray:
        """The BEV histogram (``obs["lidar"]``), float32 ``config.bev_shape``; equal to
        ``bev_histogram(self.sweep(..., full=True), config)`` but computed from the constant
        ground histogram, corrected only for the rays that boxes block."""
        c = self.config
        if c.noise_std_m > 0:  # noise moves the ground points too: bin every point
            return bev_histogram(self.sweep(ego_x, ego_y, ego_yaw, dynamic, labels=False), c)
        return self.histogram_of(self.cast(ego_x, ego_y, ego_yaw, dynamic, False, ordered=False))

    def histogram_of(self, hits: LidarHits) -> np.ndarray:
        """The BEV histogram given a sweep's box hits (``cast``; noise-free configs only)."""
        c = self.config
        # Start from the ground-only histogram and recount only the cells that rays blocked by
        # boxes leave or land in (a few thousand), in a scratch copy of the ground counts.
        hist = self._ground_hist.copy()
        _, rows, cols = c.bev_shape
        _recount(hits.column, hits.channel, hits.distance, self._cos_az32, self._sin_az32,
                 self._tan, np.float32(c.mount_x), np.float32(c.mount_z),
                 self._ground_cell_of_ray, np.float32(c.bev_pixels_per_m),
                 np.float32(c.bev_half_width_m), np.float32(c.bev_split_m), rows, cols,
                 self._scratch_counts, self._ground_counts, self._count_scale, c.bev_max_count,
                 hist)  # fmt: skip
        return hist.reshape(c.bev_shape)

    def cast(
        self,
        ego_x: float,
        ego_y: float,
        ego_yaw: float,
        dynamic: SceneBoxes | None,
        full: bool,
        ordered: bool = True,
    ) -> LidarHits:
        """The rays whose first hit is a box (the others hit the ground or nothing): ordered by
        box, then azimuth column, then channel, or (``ordered=False``, a little faster, what
        the histogram needs) in no particular order."""
        boxes, semantic = self._candidates(ego_x, ego_y, ego_yaw, dynamic, full)
        if len(boxes) > _BOX_MASK:
            raise ValueError(f"{len(boxes)} boxes in range: the LiDAR packs at most {_BOX_MASK}")
        column, channel, distance, box = self._hits
        n = _cast(boxes, self._cos_az, self._sin_az, self._inv_tan, self._n_up,
                  self.elevations[0], self.elevations[0] - self.elevations[1], self._bev_exit,
                  self._s_range, full, ordered, self._first_key, self._touched, column, channel,
                  distance, box)  # fmt: skip
        return LidarHits(column[:n].copy(), channel[:n].copy(), distance[:n].copy(),
                         semantic[box[:n]])  # fmt: skip

    # ----------------------------------------------------------------------------- tables
    def _bev_exit_distances(self) -> np.ndarray:
        """Per azimuth column, the horizontal distance at which the ray leaves the BEV area.

        The sensor is inside the (convex) area, so a ray never comes back once it has left it:
        beyond this distance nothing it hits can land in the histogram.
        """
        c = self.config
        front, back = c.bev_ahead_m - c.mount_x, c.mount_x  # area edges relative to the sensor
        cos, sin = self._cos_az, self._sin_az
        with np.errstate(divide="ignore"):
            sx = np.where(cos > 0, front / cos, np.where(cos < 0, back / -cos, np.inf))
            sy = np.where(sin != 0, c.bev_half_width_m / np.abs(sin), np.inf)
        return np.minimum(sx, sy)

    def _ground_table(self) -> tuple[np.ndarray, np.ndarray]:
        """Ray ids and ego-frame points (float32 (M, 3)) of every ground hit within range."""
        c = self.config
        down = np.flatnonzero(self.elevations < 0)
        in_range = c.mount_z / np.sin(-self.elevations[down]) <= c.range_m
        down = down[in_range]
        s = (c.mount_z / np.tan(-self.elevations[down])).astype(np.float32)  # ring radii
        column = np.repeat(np.arange(c.azimuth_steps), len(down))
        channel = np.tile(down, c.azimuth_steps)
        ring = np.tile(s, c.azimuth_steps)
        points = np.zeros((len(column), 3), dtype=np.float32)
        points[:, 0] = np.float32(c.mount_x) + ring * self._cos_az32[column]
        points[:, 1] = ring * self._sin_az32[column]
        return column * c.channels + channel, points

    # ----------------------------------------------------------------------------- casting
    def _candidates(
        self, ego_x: float, ego_y: float, ego_yaw: float, dynamic: SceneBoxes | None, full: bool
    ) -> tuple[np.ndarray, np.ndarray]:
        """Boxes that can be hit, in the sensor frame: (B, 8) float64 rows
        (u, v, cos(rel_yaw), sin(rel_yaw), hl, hw, z0 − h, z1 − h) and their (B,) semantic ids.

        Full sweep: footprints within range. BEV-only: footprints touching the BEV rectangle
        (a ray leaves it for good, so nothing outside can occlude anything inside).
        """
        c = self.config
        cos_e, sin_e = math.cos(ego_yaw), math.sin(ego_yaw)
        sensor_x, sensor_y = ego_x + c.mount_x * cos_e, ego_y + c.mount_x * sin_e
        parts = [(self._static_geometry, self._static_semantic, self._static_radius)]
        if dynamic is not None and len(dynamic):
            g = np.asarray(dynamic.geometry, dtype=np.float64).reshape(-1, 7)
            parts.append((g, np.asarray(dynamic.semantic, np.uint8), np.hypot(g[:, 3], g[:, 4])))

        geometry, semantic = [], []
        for g, sem, radius in parts:
            dx, dy = g[:, 0] - sensor_x, g[:, 1] - sensor_y
            if full:  # bounding circle within range of the sensor
                keep = dx * dx + dy * dy <= (c.range_m + radius) ** 2
            else:  # bounding circle touching the BEV rectangle (sensor frame)
                u = cos_e * dx + sin_e * dy
                v = -sin_e * dx + cos_e * dy
                du = np.maximum(np.maximum(-c.mount_x - u, u - (c.bev_ahead_m - c.mount_x)), 0)
                dv = np.maximum(np.abs(v) - c.bev_half_width_m, 0)
                keep = du * du + dv * dv <= radius * radius
            geometry.append(g[keep])
            semantic.append(sem[keep])
        g = np.concatenate(geometry)
        dx, dy = g[:, 0] - sensor_x, g[:, 1] - sensor_y
        rel = g[:, 2] - ego_yaw
        boxes = np.empty((len(g), 8))
        boxes[:, 0] = cos_e * dx + sin_e * dy
        boxes[:, 1] = -sin_e * dx + cos_e * dy
        boxes[:, 2] = np.cos(rel)
        boxes[:, 3] = np.sin(rel)
        boxes[:, 4:8] = g[:, 3:7]
        boxes[:, 6:8] -= c.mount_z  # heights relative to the sensor
        return boxes, np.concatenate(semantic)

    # ----------------------------------------------------------------------------- points
    def _hit_xyz(self, hits: LidarHits) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ego-frame x, y, z (float32) of box hits (``_point``: one formula for points and
        histogram)."""
        xyz = np.empty((3, len(hits.distance)), np.float32)
        _points(hits.column, hits.channel, hits.distance, self._cos_az32, self._sin_az32,
                self._tan, np.float32(self.config.mount_x), np.float32(self.config.mount_z),
                xyz)  # fmt: skip
        return xyz[0], xyz[1], xyz[2]

    def _ground_labels(
        self, xyz: np.ndarray, ego_x: float, ego_y: float, ego_yaw: float
    ) -> np.ndarray:
        """Cityscapes ids of the ground material under ego-frame points (road without a map)."""
        if self._ground is None:
            return np.full(len(xyz), ROAD, dtype=np.uint8)
        cos_e, sin_e = math.cos(ego_yaw), math.sin(ego_yaw)
        x, y = xyz[:, 0].astype(np.float64), xyz[:, 1].astype(np.float64)
        world_x = ego_x + cos_e * x - sin_e * y
        world_y = ego_y + sin_e * x + cos_e * y
        ground = self._ground
        inv = 1.0 / ground.resolution
        rows, cols = ground.material.shape
        col = np.floor((world_x - ground.x0) * inv)
        row = np.floor((world_y - ground.y0) * inv)
        inside = (row >= 0) & (row < rows) & (col >= 0) & (col < cols)
        index = np.where(inside, row * cols + col, -1).astype(np.int64)
        # GroundMap.lookup's rule (terrain outside the map) with one flat gather; the extra
        # last entry of the padded table is what index -1 reads.
        return self._ground_semantic[index]

    def _add_noise(self, points: np.ndarray) -> np.ndarray:
        """Gaussian noise on each point's range, along its ray; points pushed beyond range or
        behind the sensor are dropped."""
        c = self.config
        sensor = np.array([c.mount_x, 0.0, c.mount_z], dtype=np.float32)
        ray = points[:, :3] - sensor
        t = np.sqrt(np.einsum("ij,ij->i", ray, ray))
        noisy = t + self._rng.normal(0.0, c.noise_std_m, len(t)).astype(np.float32)
        keep = (noisy > 0) & (noisy <= c.range_m)
        points = points[keep]
        points[:, :3] = sensor + ray[keep] * (noisy[keep] / np.maximum(t[keep], 1e-6))[:, None]
        return points


# ------------------------------------------------------------------------------- the kernel
# Each step rounds as the NumPy version of the cast did (the same float32 and float64 operations
# in the same order), so the hits and the histogram are bit-identical to it.
@kernel
def _azimuth_range(u, v, cb, sb, hl, hw, n_az):
    """First azimuth column (may be negative: it wraps) and the number of columns whose ray can
    cross a footprint: its corners' bearings about the centre's, with ≥ 1-column margins."""
    bearing = math.atan2(v, u)
    lo, hi = np.inf, -np.inf
    for sl, sw in ((1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)):
        cu = u + cb * (sl * hl) - sb * (sw * hw)
        cv = v + sb * (sl * hl) + cb * (sw * hw)
        delta = math.atan2(u * cv - v * cu, u * cu + v * cv)
        lo, hi = min(lo, delta), max(hi, delta)
    step = 2 * math.pi / n_az
    first, last = math.floor((bearing + lo) / step), math.ceil((bearing + hi) / step)
    ox, oy = -(cb * u + sb * v), sb * u - cb * v  # the sensor in the box's frame
    if abs(ox) <= hl and abs(oy) <= hw:  # sensor over/under/in the footprint
        first, last = 0, n_az - 1
    return first, min(last - first + 1, n_az)


@kernel
def _horizontal_slab(u, v, cb, sb, hl, hw, cos_az, sin_az):
    """The horizontal ray of one azimuth against a footprint: entry and exit distances s_in, s_out
    (float32, m from the sensor; they meet when s_in <= s_out)."""
    dx = np.float32(cos_az * cb + sin_az * sb)  # the ray in the box's frame
    dy = np.float32(sin_az * cb - cos_az * sb)
    ox, oy = np.float32(-(cb * u + sb * v)), np.float32(sb * u - cb * v)
    hlp, hwp = np.float32(hl), np.float32(hw)
    inv_x, inv_y = np.float32(1.0) / dx, np.float32(1.0) / dy
    ax, bx = (-hlp - ox) * inv_x, (hlp - ox) * inv_x
    ay, by = (-hwp - oy) * inv_y, (hwp - oy) * inv_y
    s_in = nan_max(nan_max(nan_min(ax, bx), nan_min(ay, by)), np.float32(0.0))
    return s_in, nan_min(nan_max(ax, bx), nan_max(ay, by))


@kernel
def _beam_range(z0, z1, s_in, s_out, top, spacing, channels):
    """The channels that can hit a box of heights [z0, z1] (relative to the sensor) between
    horizontal distances [s_in, s_out]: a beam of slope t is at height t·s, so it hits when
    t ∈ [t_a, t_b] (max over s of t·s ≥ z0, min ≤ z1: both monotone in t), one run of channels
    (elevations evenly ``spacing`` rad apart from ``top`` down). A superset by one channel each
    side (the exact test decides), the first and last channel + 1."""
    t_a = z0 / (s_out if z0 >= 0 else s_in)  # z / 0 is ±inf (error_model="numpy")
    t_b = z1 / (s_in if z1 >= 0 else s_out)
    if t_a != t_a or t_b != t_b:  # 0 / 0: every channel
        return 0, channels
    first = math.floor((top - math.atan(t_b)) / spacing) - 1
    last = math.ceil((top - math.atan(t_a)) / spacing) + 1
    return max(first, 0), min(last + 1, channels)


@kernel
def _cast(boxes, cos_az, sin_az, inv_tan, n_up, top, spacing, bev_exit, s_range, full, ordered,
          table,
          touched, out_column, out_channel, out_distance, out_box):  # fmt: skip
    """The first box hit of every ray: for each (azimuth column, box) pair whose horizontal ray
    crosses the footprint, the beams inside the box's height band ([s_in, s_out] × [z0, z1] in
    the ray's vertical plane: hit first at ``lo``, a side, the top or the bottom); the smallest
    (float32 distance bits, box) key per ray in ``table`` (all no-hit on entry and on return).
    Writes the hits, in (box, column, channel) order or (not ``ordered``) in the order their rays
    were first met (``touched``: scratch), to ``out_*``; returns their number."""
    n_az, channels = cos_az.shape[0], inv_tan.shape[0]
    n = boxes.shape[0]
    ranges = np.empty((n, 2), np.int64)
    for b in range(n):
        u, v, cb, sb, hl, hw = boxes[b, :6]
        ranges[b, 0], ranges[b, 1] = _azimuth_range(u, v, cb, sb, hl, hw, n_az)
    # (box, column, first and last + 1 channel) of the pairs that meet.
    met = np.empty((max(ranges[:, 1].sum(), 1), 4), np.int64)
    n_met = n_touched = 0
    for b in range(n):
        u, v, cb, sb, hl, hw = boxes[b, :6]
        z0, z1 = np.float32(boxes[b, 6]), np.float32(boxes[b, 7])
        for i in range(ranges[b, 1]):
            col = (ranges[b, 0] + i) % n_az
            s_in, s_out = _horizontal_slab(u, v, cb, sb, hl, hw, cos_az[col], sin_az[col])
            if not full:
                s_out = nan_min(s_out, bev_exit[col])
            if not s_in <= s_out:
                continue
            k0, k1 = _beam_range(float(z0), float(z1), float(s_in), float(s_out), top, spacing,
                                 channels)  # fmt: skip
            met[n_met, 0], met[n_met, 1], met[n_met, 2], met[n_met, 3] = b, col, k0, k1
            n_met += 1
            for k in range(k0, k1):
                # z0 then z1 going up, z1 then z0 going down.
                lo = (z0 if k < n_up else z1) * inv_tan[k]
                hi = (z1 if k < n_up else z0) * inv_tan[k]
                lo, hi = nan_max(lo, s_in), nan_min(hi, s_out)
                if full:
                    hi = nan_min(hi, s_range[k])
                if lo <= hi:
                    ray = col * channels + k
                    key = (np.int64(np.float32(lo).view(np.int32)) << _BOX_BITS) | b
                    if key < table[ray]:
                        if table[ray] == _NO_HIT_KEY:
                            touched[n_touched] = ray
                            n_touched += 1
                        table[ray] = key
    if not ordered:
        for t in range(n_touched):
            ray, key = touched[t], table[touched[t]]
            out_column[t], out_channel[t] = ray // channels, ray % channels
            out_box[t] = key & _BOX_MASK
            out_distance[t] = np.int32(key >> _BOX_BITS).view(np.float32)
            table[ray] = _NO_HIT_KEY
        return n_touched
    hits = 0
    for p in range(n_met):  # the pairs again, emitting each ray's owner (and resetting it)
        b, col = met[p, 0], met[p, 1]
        for k in range(met[p, 2], met[p, 3]):
            ray = col * channels + k
            key = table[ray]
            if key != _NO_HIT_KEY and (key & _BOX_MASK) == b:
                out_column[hits], out_channel[hits], out_box[hits] = col, k, b
                out_distance[hits] = np.int32(key >> _BOX_BITS).view(np.float32)
                table[ray] = _NO_HIT_KEY
                hits += 1
    return hits


def _in_bev_area(x: np.ndarray, y: np.ndarray, c: LidarConfig) -> np.ndarray:
    """Ego-frame points inside the closed BEV rectangle (what a BEV-only sweep returns)."""
    return (x >= 0) & (x <= c.bev_ahead_m) & (np.abs(y) <= c.bev_half_width_m)


def _bev_cells(x: np.ndarray, y: np.ndarray, z: np.ndarray, c: LidarConfig) -> np.ndarray:
    """Flat index into the (2, rows, cols) histogram of ego-frame float32 points, −1 outside
    (``_cell`` per point: the one binning rule of ``bev_histogram`` and ``Lidar.histogram_of``)."""
    _, rows, cols = c.bev_shape
    out = np.empty(len(x), np.int64)
    _cells(np.ascontiguousarray(x, np.float32), np.ascontiguousarray(y, np.float32),
           np.ascontiguousarray(z, np.float32), np.float32(c.bev_pixels_per_m),
           np.float32(c.bev_half_width_m), np.float32(c.bev_split_m), rows, cols, out)  # fmt: skip
    return out


@kernel
def _cell(x, y, z, ppm, half, split, rows, cols):
    """The histogram cell of one float32 point (−1 outside): ``ahead`` whole cells ahead of the
    ego origin, ``left`` whole cells from the right edge, channel 1 above ``split``."""
    ahead = math.floor(x * ppm)
    left = math.floor((y + half) * ppm)
    if not (0 <= ahead < rows and 0 <= left < cols):
        return -1
    return (rows * cols if z > split else 0) + rows * cols - 1 - ahead * cols - left


@kernel
def _cells(x, y, z, ppm, half, split, rows, cols, out):
    for i in range(x.shape[0]):
        out[i] = _cell(x[i], y[i], z[i], ppm, half, split, rows, cols)


@kernel
def _point(column, channel, s, cos_az, sin_az, tan, mount_x, mount_z):
    """The ego-frame point (float32 x, y, z) of a hit at horizontal distance ``s`` m."""
    return mount_x + s * cos_az[column], s * sin_az[column], mount_z + s * tan[channel]


@kernel
def _points(column, channel, distance, cos_az, sin_az, tan, mount_x, mount_z, xyz):
    for i in range(column.shape[0]):
        xyz[0, i], xyz[1, i], xyz[2, i] = _point(column[i], channel[i], distance[i], cos_az,
                                                 sin_az, tan, mount_x, mount_z)  # fmt: skip


@kernel
def _recount(column, channel, distance, cos_az, sin_az, tan, mount_x, mount_z,
             ground_cell_of_ray, ppm, half, split, rows, cols, counts, ground_counts,
             count_scale, max_count, hist):  # fmt: skip
    """Correct ``hist`` (the ground-only histogram, flat) for box hits: each hit ray leaves its
    ground cell and lands in the cell of its hit point; ``counts`` is a scratch copy of
    ``ground_counts``, restored on return."""
    n, channels = column.shape[0], tan.shape[0]
    moved = np.empty(2 * n, np.int64)
    m = 0
    for i in range(n):
        x, y, z = _point(column[i], channel[i], distance[i], cos_az, sin_az, tan, mount_x, mount_z)
        cell = ground_cell_of_ray[column[i] * channels + channel[i]]
        if cell >= 0:
            counts[cell] -= 1
            moved[m] = cell
            m += 1
        cell = _cell(x, y, z, ppm, half, split, rows, cols)
        if cell >= 0:
            counts[cell] += 1
            moved[m] = cell
            m += 1
    for i in range(m):
        hist[moved[i]] = count_scale[min(counts[moved[i]], max_count)]
    for i in range(m):
        counts[moved[i]] = ground_counts[moved[i]]


def bev_histogram(points: np.ndarray, config: LidarConfig | None = None) -> np.ndarray:
    """The two-channel BEV histogram of ego-frame ``points`` (N, >=3): float32 (2, rows, cols).

    Reference = the ego origin (bounding-box centre), the frame of the waypoints. Cell (row, col)
    covers x in [(rows − 1 − row)/ppm, (rows − row)/ppm) and y in [half − (col + 1)/ppm,
    half − col/ppm): row 0 is the farthest strip (31.875…32 m ahead), the ego sits at the bottom
    edge, centred; +y (left) is on the left of the image. Channel 0 counts points with
    z <= 0.5 m (``bev_split_m``: the ground), channel 1 points above (obstacles), TransFuser's
    [below, above] order. Counts are capped at ``bev_max_count`` (5) and divided by it.
    """
    c = config or LidarConfig()
    points = np.asarray(points, dtype=np.float32)
    cells = _bev_cells(points[:, 0], points[:, 1], points[:, 2], c)
    counts = np.bincount(cells[cells >= 0], minlength=math.prod(c.bev_shape))
    hist = np.minimum(counts, c.bev_max_count).astype(np.float32) / np.float32(c.bev_max_count)
    return hist.reshape(c.bev_shape)
