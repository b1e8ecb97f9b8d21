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

How it is fast (≈2 ms per BEV step on one loaded core, see
``cogtf_bench.benchmarks.sensor_bench.bench_lidar``): the ground is flat
and the sensor fixed on the ego, so ground hits and their histogram are constant tables in the ego
frame. Only rays that meet a box need work, found by structure rather than brute force: each box
covers an azimuth interval seen from the sensor; for each (azimuth column, box) pair a 2-D
ray/rectangle slab test gives the horizontal entry/exit distances [s_in, s_out]; for all beams at
once the ray's height z(s) = h + s·tan(elevation) is clipped to the box's [z0, z1] (side faces,
tops and bottoms alike); the first hit per ray is one integer minimum over packed
(distance, box) keys; the histogram is the ground's, recounted only in the cells that change.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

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
_CHUNK_PAIRS = 16384  # (column, box) pairs per vertical slab test: 16384 × 64 float32 = 4 MB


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
        self._rng = np.random.default_rng(c.seed)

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

        # Ground hits (s = h / tan(-elevation) for downward beams) are constant in the ego frame.
        ids, points = self._ground_table()
        self._ground_ids_full, self._ground_points_full = ids, points
        inside = _in_bev_area(points[:, 0], points[:, 1], c)
        self._ground_ids_bev, self._ground_points_bev = ids[inside], points[inside]
        # ... and so is their histogram: a step only moves the rays that boxes block.
        cells = _bev_cells(points[:, 0], points[:, 1], points[:, 2], c)
        self._ground_cell_of_ray = np.full(c.rays_per_sweep, -1, dtype=np.int64)
        self._ground_cell_of_ray[ids] = cells
        self._ground_counts = np.bincount(cells[cells >= 0], minlength=math.prod(c.bev_shape))
        self._scratch_counts = self._ground_counts.copy()
        self._count_scale = (np.arange(c.bev_max_count + 1) / c.bev_max_count).astype(np.float32)
        self._ground_hist = self._count_scale[np.minimum(self._ground_counts, c.bev_max_count)]

    # ----------------------------------------------------------------------------- public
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
        return self.histogram_of(self.cast(ego_x, ego_y, ego_yaw, dynamic, full=False))

    def histogram_of(self, hits: LidarHits) -> np.ndarray:
        """The BEV histogram given a sweep's box hits (``cast``; noise-free configs only)."""
        c = self.config
        # Start from the ground-only histogram and recount only the cells that rays blocked by
        # boxes leave or land in (a few thousand), in a scratch copy of the ground counts.
        hist = self._ground_hist.copy()
        counts = self._scratch_counts
        ground_cells = self._ground_cell_of_ray[hits.column * c.channels + hits.channel]
        ground_cells = ground_cells[ground_cells >= 0]
        box_cells = _bev_cells(*self._hit_xyz(hits), c)
        box_cells = box_cells[box_cells >= 0]
        touched = np.concatenate([ground_cells, box_cells])
        change = np.ones(len(touched), dtype=counts.dtype)
        change[: len(ground_cells)] = -1
        np.add.at(counts, touched, change)  # unbuffered: cells repeat
        hist[touched] = self._count_scale[np.minimum(counts[touched], c.bev_max_count)]
        counts[touched] = self._ground_counts[touched]  # restore the scratch
        return hist.reshape(c.bev_shape)

    def cast(
        self, ego_x: float, ego_y: float, ego_yaw: float, dynamic: SceneBoxes | None, full: bool
    ) -> LidarHits:
        """The rays whose first hit is a box (the others hit the ground or nothing)."""
        boxes, semantic = self._candidates(ego_x, ego_y, ego_yaw, dynamic, full)
        column, box, s_in, s_out = self._column_pairs(boxes, full)
        return self._first_hits(boxes, semantic, column, box, s_in, s_out, full)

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

    def _column_pairs(
        self, boxes: np.ndarray, full: bool
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(azimuth column, box) pairs whose horizontal ray crosses the box footprint, with the
        horizontal entry and exit distances s_in <= s_out (float32, m from the sensor; s_out is
        cut at the BEV edge in BEV-only mode)."""
        n_az = self.config.azimuth_steps
        u, v, cb, sb, hl, hw = boxes[:, :6].T
        ox = -(cb * u + sb * v)  # the sensor in each box's frame
        oy = sb * u - cb * v

        # Azimuth interval of each footprint: its corners' bearings about the centre's bearing.
        corner_l = np.array([1.0, 1.0, -1.0, -1.0]) * hl[:, None]
        corner_w = np.array([1.0, -1.0, 1.0, -1.0]) * hw[:, None]
        cu = u[:, None] + cb[:, None] * corner_l - sb[:, None] * corner_w
        cv = v[:, None] + sb[:, None] * corner_l + cb[:, None] * corner_w
        bearing = np.arctan2(v, u)
        delta = np.arctan2(u[:, None] * cv - v[:, None] * cu, u[:, None] * cu + v[:, None] * cv)
        step = 2 * math.pi / n_az
        first = np.floor((bearing + delta.min(axis=1)) / step).astype(np.int64)  # ≥ 1-column
        last = np.ceil((bearing + delta.max(axis=1)) / step).astype(np.int64)  # margins
        inside = (np.abs(ox) <= hl) & (np.abs(oy) <= hw)  # sensor over/under/in the footprint
        first[inside], last[inside] = 0, n_az - 1
        count = np.minimum(last - first + 1, n_az)

        box = np.repeat(np.arange(len(boxes)), count)
        column = (np.repeat(first - (np.cumsum(count) - count), count) + np.arange(len(box))) % n_az

        # 2-D slab test of the horizontal ray against the footprint, in the box's frame.
        cos_az, sin_az = self._cos_az[column], self._sin_az[column]
        cbp, sbp = cb[box], sb[box]
        dx = (cos_az * cbp + sin_az * sbp).astype(np.float32)
        dy = (sin_az * cbp - cos_az * sbp).astype(np.float32)
        oxp, oyp = ox[box].astype(np.float32), oy[box].astype(np.float32)
        hlp, hwp = hl[box].astype(np.float32), hw[box].astype(np.float32)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv_x, inv_y = 1 / dx, 1 / dy
            ax, bx = (-hlp - oxp) * inv_x, (hlp - oxp) * inv_x
            ay, by = (-hwp - oyp) * inv_y, (hwp - oyp) * inv_y
            s_in = np.maximum(np.maximum(np.minimum(ax, bx), np.minimum(ay, by)), 0)
            s_out = np.minimum(np.maximum(ax, bx), np.maximum(ay, by))
        if not full:
            s_out = np.minimum(s_out, self._bev_exit[column])
        meets = s_in <= s_out
        return column[meets], box[meets], s_in[meets], s_out[meets]

    def _first_hits(
        self,
        boxes: np.ndarray,
        semantic: np.ndarray,
        column: np.ndarray,
        box: np.ndarray,
        s_in: np.ndarray,
        s_out: np.ndarray,
        full: bool,
    ) -> LidarHits:
        """For each (column, box) pair, the beams that hit the box (the vertical slab test, all
        beams at once), then the nearest hit per ray."""
        c = self.config
        pairs, channels, distances = [], [], []
        for start in range(0, max(len(box), 1), _CHUNK_PAIRS):  # bounded memory: ≤ 4 MB per array
            part = slice(start, start + _CHUNK_PAIRS)
            pair, channel, lo = self._beam_hits(boxes[box[part]], s_in[part], s_out[part], full)
            pairs.append(pair + start)
            channels.append(channel)
            distances.append(lo)
        pair, channel, lo = (
            np.concatenate(pairs),
            np.concatenate(channels),
            np.concatenate(distances),
        )

        # Nearest hit per ray: an integer minimum over keys (float32 bits of the distance, which
        # order like the floats for s >= 0, above the box index), so ties cannot double up.
        ray = column[pair] * c.channels + channel
        key = lo.view(np.int32).astype(np.int64) << _BOX_BITS
        key |= box[pair]
        table = self._first_key
        np.minimum.at(table, ray, key)
        first = table[ray] == key
        table[ray] = _NO_HIT_KEY  # reset for the next sweep
        pair = pair[first]
        return LidarHits(column[pair], channel[first], lo[first], semantic[box[pair]])

    def _beam_hits(
        self, boxes: np.ndarray, s_in: np.ndarray, s_out: np.ndarray, full: bool
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The vertical slab test of all beams against one box per pair (``boxes`` row per pair):
        (pair, beam) indices of the hits and their horizontal distances (float32)."""
        c = self.config
        n_up = self._n_up
        z0 = boxes[:, 6].astype(np.float32)[:, None]  # relative to the sensor
        z1 = boxes[:, 7].astype(np.float32)[:, None]
        # In the ray's vertical plane the box is the rectangle [s_in, s_out] × [z0, z1]; a beam of
        # slope tan is inside the height band between z/tan of the two faces it crosses (z0 then
        # z1 going up, z1 then z0 going down), so it hits where that interval overlaps
        # [s_in, s_out], first at ``lo``: a side face (lo = s_in), the top or the bottom.
        lo = np.empty((len(boxes), c.channels), dtype=np.float32)
        hi = np.empty_like(lo)
        up, down = self._inv_tan[None, :n_up], self._inv_tan[None, n_up:]
        np.multiply(z0, up, out=lo[:, :n_up])
        np.multiply(z1, down, out=lo[:, n_up:])
        np.multiply(z1, up, out=hi[:, :n_up])
        np.multiply(z0, down, out=hi[:, n_up:])
        np.maximum(lo, s_in[:, None], out=lo)
        np.minimum(hi, s_out[:, None], out=hi)
        if full:
            np.minimum(hi, self._s_range[None, :], out=hi)
        flat = np.flatnonzero(lo <= hi)  # 1-D: much faster than a 2-D nonzero
        pair, channel = np.divmod(flat, c.channels)
        return pair, channel, lo.reshape(-1)[flat]

    # ----------------------------------------------------------------------------- points
    def _hit_xyz(self, hits: LidarHits) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ego-frame x, y, z (float32) of box hits (one formula for points and histogram)."""
        c = self.config
        s = hits.distance
        x = np.float32(c.mount_x) + s * self._cos_az32[hits.column]
        y = s * self._sin_az32[hits.column]
        z = np.float32(c.mount_z) + s * self._tan[hits.channel]
        return x, y, z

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


def _in_bev_area(x: np.ndarray, y: np.ndarray, c: LidarConfig) -> np.ndarray:
    """Ego-frame points inside the closed BEV rectangle (what a BEV-only sweep returns)."""
    return (x >= 0) & (x <= c.bev_ahead_m) & (np.abs(y) <= c.bev_half_width_m)


def _bev_cells(x: np.ndarray, y: np.ndarray, z: np.ndarray, c: LidarConfig) -> np.ndarray:
    """Flat index into the (2, rows, cols) histogram of ego-frame float32 points, −1 outside.

    One function for ``bev_histogram`` and the incremental ``Lidar.histogram_of``, so both bin
    every point identically. Integer-valued float32 arithmetic is exact here (< 2^24).
    """
    _, rows, cols = c.bev_shape
    ppm = np.float32(c.bev_pixels_per_m)
    ahead = np.floor(x * ppm)  # whole cells ahead of the ego origin
    left = np.floor((y + np.float32(c.bev_half_width_m)) * ppm)  # whole cells from the right
    inside = (ahead >= 0) & (ahead < rows) & (left >= 0) & (left < cols)
    cell = (z > np.float32(c.bev_split_m)).astype(np.float32) * np.float32(rows * cols)
    cell += np.float32(rows * cols - 1) - ahead * np.float32(cols) - left
    return np.where(inside, cell, np.float32(-1)).astype(np.int64)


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
