"""Pseudo-LiDAR: a spinning 64-channel LiDAR ray-cast against the shared 3-D scene, and its BEV.

The model (DESIGN.md §3, docs/sensors.md "LiDAR"): ``channels`` beams evenly spaced in elevation
from ``upper_fov_deg`` down to ``lower_fov_deg``, ``azimuth_steps`` evenly spaced azimuths per
revolution (azimuth 0 = straight ahead), one full 360° sweep per step. Every ray is cast from the
mount against the flat ground (z = 0) and every box of the scene (side faces, tops and bottoms);
only the first hit is kept (occlusion), hits farther than ``range_m`` are dropped. The ego's own
box is not in the scene: the sensor does not see its own car (CARLA users filter those points).

Points come back in the **ego frame** (origin = centre of the ego's bounding box, x forward,
y left, z = height above the flat ground) as float32 ``(N, 4)``: x, y, z, Cityscapes train id of
what was hit (ground points take the id of the ground material under them: road, sidewalk or
terrain).

How it is fast (≈1 ms per BEV step on one core, see ``bench_lidar``): the ground is flat and the
sensor fixed on the ego, so ground hits are a constant table in the ego frame. Only rays that meet
a box need work, and they are found by structure rather than brute force: each box covers an
azimuth interval seen from the sensor; for each (azimuth column, box) pair a 2-D ray/rectangle
slab test gives the horizontal entry/exit distances [s_in, s_out]; for all channels at once the
ray's height z(s) = h + s·tan(elevation) is clipped to the box's [z0, z1] (which covers side faces,
tops and bottoms alike), and the first hit per ray is a segmented minimum over the column's boxes.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from cogtf_bench.sensors.scene import MATERIAL_SEMANTIC, ROAD, SceneBoxes

# Low bits of the packed (distance, box) sort key that hold the candidate-box index.
_BOX_BITS = 20
_BOX_MASK = (1 << _BOX_BITS) - 1
_NO_HIT_KEY = int(np.float32(np.inf).view(np.int32)) << _BOX_BITS


@dataclass(frozen=True)
class LidarConfig:
    """Pseudo-LiDAR settings (metres, degrees). Defaults are DESIGN.md §3.

    ``azimuth_steps`` rays per channel per revolution: 1024 gives 64 × 1024 = 65,536 rays per
    sweep, about CARLA's TransFuser setting (600,000 points/s at 10 Hz rotation = 937.5 azimuths).
    The mount is ``mount_x`` ahead of the ego origin (bounding-box centre) and ``mount_z`` above
    the ground. ``noise_std_m`` adds seeded Gaussian noise to each point's range (0 = exact).
    ``raw_points`` asks the environment to also return the full point cloud (the histogram alone
    is computed from the cheaper BEV-only sweep otherwise).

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
    raw_points: bool = False
    bev_ahead_m: float = 32.0
    bev_half_width_m: float = 16.0
    bev_pixels_per_m: float = 8.0
    bev_split_m: float = 0.5
    bev_max_count: int = 5
    # Bound on (column, box) pairs processed at once: memory ≈ pairs × channels × 8 bytes × ~4.
    chunk_pairs: int = 4096

    @property
    def bev_shape(self) -> tuple[int, int, int]:
        """(2, rows, cols) of the histogram: (2, 256, 256) by default."""
        rows = int(round(self.bev_ahead_m * self.bev_pixels_per_m))
        cols = int(round(2 * self.bev_half_width_m * self.bev_pixels_per_m))
        return 2, rows, cols

    @property
    def points_per_sweep(self) -> int:
        """Rays per full sweep (the most points a sweep can return)."""
        return self.channels * self.azimuth_steps


class BoxScene(Protocol):
    """What the LiDAR needs of a scene: static ``boxes`` and, optionally, a ``ground`` map
    (``GroundMap``) for the ground points' labels. ``StaticScene`` is one."""

    boxes: SceneBoxes


class Lidar:
    """A spinning LiDAR on the ego looking at ``scene`` (static boxes) plus per-step dynamic boxes.

    Build once per town (the ray tables and the ground table are precomputed), then call
    ``sweep`` every step.
    """

    def __init__(self, config: LidarConfig, scene: BoxScene) -> None:
        self.config = config
        c = config
        geometry = np.asarray(scene.boxes.geometry, dtype=np.float64).reshape(-1, 7)
        self._static_geometry = geometry
        self._static_semantic = np.asarray(scene.boxes.semantic, dtype=np.uint8)
        self._static_radius = np.hypot(geometry[:, 3], geometry[:, 4])
        self._ground = getattr(scene, "ground", None)
        self._rng = np.random.default_rng(c.seed)

        # Ray tables. Ray (column j, channel k) has id j · channels + k everywhere below.
        self.elevations = np.radians(np.linspace(c.upper_fov_deg, c.lower_fov_deg, c.channels))
        self.azimuths = np.arange(c.azimuth_steps) * (2 * math.pi / c.azimuth_steps)
        tan = np.tan(self.elevations)
        tan = np.where(np.abs(tan) < 1e-9, 1e-9, tan)  # a level beam never meets a z-plane
        self._tan = tan.astype(np.float32)
        self._inv_tan = (1.0 / tan).astype(np.float32)[None, :]
        # Horizontal distance at which each channel reaches the range limit.
        self._s_range = (c.range_m * np.cos(self.elevations)).astype(np.float32)[None, :]
        self._cos_az = np.cos(self.azimuths)
        self._sin_az = np.sin(self.azimuths)
        self._bev_exit = self._bev_exit_distances().astype(np.float32)

        # Ground hits: s = h / tan(-elevation) for downward beams; constant in the ego frame.
        ids, points = self._ground_table()
        self._ground_ids_full, self._ground_points_full = ids, points
        inside = self._in_bev_area(points[:, 0], points[:, 1])
        self._ground_ids_bev, self._ground_points_bev = ids[inside], points[inside]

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
        |y| <= bev_half_width_m in the ego frame) and returns only those points: its histogram is
        identical to a full sweep's. ``full=True`` returns the whole sweep within range.
        ``labels=False`` skips the ground-material lookup (4th column 255 for ground points).

        Returns float32 (N, 4): ego-frame x, y, z (m above ground) and the Cityscapes train id.
        """
        c = self.config
        boxes, semantic = self._candidates(ego_x, ego_y, ego_yaw, dynamic, full)
        cols, keys = self._cast(boxes, full)

        # Box hits: decode the packed minimum (distance bits, candidate index).
        hit_rows, hit_channels = np.nonzero(keys < _NO_HIT_KEY)
        hit_keys = keys[hit_rows, hit_channels]
        s = (hit_keys >> _BOX_BITS).astype(np.int32).view(np.float32)
        hit_cols = cols[hit_rows]
        box_points = np.empty((len(s), 4), dtype=np.float32)
        box_points[:, 0] = c.mount_x + s * self._cos_az[hit_cols]
        box_points[:, 1] = s * self._sin_az[hit_cols]
        box_points[:, 2] = c.mount_z + s * self._tan[hit_channels]
        box_points[:, 3] = semantic[hit_keys & _BOX_MASK]

        # Ground hits of the rays that met no box first.
        ground_ids = self._ground_ids_full if full else self._ground_ids_bev
        ground_xyz = self._ground_points_full if full else self._ground_points_bev
        blocked = np.zeros(c.azimuth_steps * c.channels, dtype=bool)
        blocked[hit_cols * c.channels + hit_channels] = True
        keep = ~blocked[ground_ids]
        ground_points = np.empty((int(keep.sum()), 4), dtype=np.float32)
        ground_points[:, :3] = ground_xyz[keep]
        if labels:
            ground_points[:, 3] = self._ground_labels(ground_points, ego_x, ego_y, ego_yaw)
        else:
            ground_points[:, 3] = 255
        points = np.concatenate([ground_points, box_points])
        if c.noise_std_m > 0:
            points = self._add_noise(points)
        return points

    def histogram(
        self, ego_x: float, ego_y: float, ego_yaw: float, dynamic: SceneBoxes | None = None
    ) -> np.ndarray:
        """The (2, rows, cols) BEV histogram from a BEV-only sweep (what ``obs["lidar"]`` is)."""
        return bev_histogram(
            self.sweep(ego_x, ego_y, ego_yaw, dynamic, full=False, labels=False), self.config
        )

    # ----------------------------------------------------------------------------- tables
    def _bev_exit_distances(self) -> np.ndarray:
        """Per azimuth column, the horizontal distance at which the ray leaves the BEV area.

        The sensor is inside the (convex) area, so a ray never comes back once it has left it:
        beyond this distance nothing it hits can land in the histogram.
        """
        c = self.config
        front, back = c.bev_ahead_m - c.mount_x, c.mount_x  # area edges relative to the sensor
        with np.errstate(divide="ignore"):
            cos, sin = self._cos_az, self._sin_az
            sx = np.where(cos > 0, front / cos, np.where(cos < 0, back / -cos, np.inf))
            sy = np.where(sin != 0, c.bev_half_width_m / np.abs(sin), np.inf)
        return np.minimum(sx, sy)

    def _ground_table(self) -> tuple[np.ndarray, np.ndarray]:
        """Ray ids and ego-frame points of every ground hit within range (no boxes)."""
        c = self.config
        down = np.flatnonzero(self.elevations < 0)
        s = c.mount_z / np.tan(-self.elevations[down])  # horizontal distance of the ground ring
        in_range = c.mount_z / np.sin(-self.elevations[down]) <= c.range_m
        down, s = down[in_range], s[in_range]
        col = np.repeat(np.arange(c.azimuth_steps), len(down))
        channel = np.tile(down, c.azimuth_steps)
        ring = np.tile(s, c.azimuth_steps)
        points = np.zeros((len(col), 3), dtype=np.float32)
        points[:, 0] = c.mount_x + ring * self._cos_az[col]
        points[:, 1] = ring * self._sin_az[col]
        return col * c.channels + channel, points

    def _in_bev_area(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        c = self.config
        return (x >= 0) & (x <= c.bev_ahead_m) & (np.abs(y) <= c.bev_half_width_m)

    # ----------------------------------------------------------------------------- casting
    def _candidates(
        self, ego_x: float, ego_y: float, ego_yaw: float, dynamic: SceneBoxes | None, full: bool
    ) -> tuple[np.ndarray, np.ndarray]:
        """Boxes that can be hit, in the sensor frame: (B, 8) float64 rows
        (u, v, cos(rel_yaw), sin(rel_yaw), hl, hw, z0, z1) and their (B,) semantic ids."""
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
            if full:  # footprint circle within range of the sensor
                keep = dx * dx + dy * dy <= (c.range_m + radius) ** 2
            else:  # footprint circle touching the BEV rectangle (sensor frame)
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

    def _cast(self, boxes: np.ndarray, full: bool) -> tuple[np.ndarray, np.ndarray]:
        """First box hit of every ray that meets a box.

        Returns the distinct azimuth columns (K,) that meet some box and an int64 (K, channels)
        table of packed keys: float32 bits of the horizontal hit distance << _BOX_BITS | box
        index (_NO_HIT_KEY = no box). Positive float32 bit patterns order like the floats, so
        one integer minimum gives the nearest hit and which box it was.
        """
        c = self.config
        n_az = c.azimuth_steps
        if len(boxes) == 0:
            return np.zeros(0, np.int64), np.zeros((0, c.channels), np.int64)
        u, v, cb, sb, hl, hw, z0, z1 = boxes.T
        ox = -(cb * u + sb * v)  # the sensor in each box's frame
        oy = -(-sb * u + cb * v)

        # Azimuth interval each footprint covers, from its corners' bearings about the centre's.
        corner_l = np.array([1, 1, -1, -1])[None, :] * hl[:, None]
        corner_w = np.array([1, -1, 1, -1])[None, :] * hw[:, None]
        cu = u[:, None] + cb[:, None] * corner_l - sb[:, None] * corner_w
        cv = v[:, None] + sb[:, None] * corner_l + cb[:, None] * corner_w
        bearing = np.arctan2(v, u)
        delta = np.arctan2(u[:, None] * cv - v[:, None] * cu, u[:, None] * cu + v[:, None] * cv)
        step = 2 * math.pi / n_az
        first = np.floor((bearing + delta.min(axis=1)) / step).astype(np.int64)  # 1-column margin
        last = np.ceil((bearing + delta.max(axis=1)) / step).astype(np.int64)
        inside = (np.abs(ox) <= hl) & (np.abs(oy) <= hw)  # sensor above/below/in the footprint
        first[inside], last[inside] = 0, n_az - 1
        count = np.minimum(last - first + 1, n_az)

        # (column, box) pairs, ordered by column for the segmented minimum.
        box_of = np.repeat(np.arange(len(boxes)), count)
        starts = np.cumsum(count) - count
        col = (np.repeat(first - starts, count) + np.arange(len(box_of))) % n_az
        order = np.argsort(col, kind="stable")
        col, box_of = col[order], box_of[order]

        # 2-D slab test of the horizontal ray against the footprint, in the box's frame.
        cos_az, sin_az = self._cos_az[col], self._sin_az[col]
        cbp, sbp = cb[box_of], sb[box_of]
        dx = (cos_az * cbp + sin_az * sbp).astype(np.float32)
        dy = (sin_az * cbp - cos_az * sbp).astype(np.float32)
        oxp, oyp = ox[box_of].astype(np.float32), oy[box_of].astype(np.float32)
        hlp, hwp = hl[box_of].astype(np.float32), hw[box_of].astype(np.float32)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv_x, inv_y = 1 / dx, 1 / dy
            ax, bx = (-hlp - oxp) * inv_x, (hlp - oxp) * inv_x
            ay, by = (-hwp - oyp) * inv_y, (hwp - oyp) * inv_y
            s_in = np.maximum(np.maximum(np.minimum(ax, bx), np.minimum(ay, by)), 0)
            s_out = np.minimum(np.maximum(ax, bx), np.maximum(ay, by))
        if not full:
            s_out = np.minimum(s_out, self._bev_exit[col])
        meets = s_in <= s_out
        col, box_of, s_in, s_out = col[meets], box_of[meets], s_in[meets], s_out[meets]
        if len(col) == 0:
            return np.zeros(0, np.int64), np.zeros((0, c.channels), np.int64)

        # Height slab for all channels at once, chunked at column boundaries to bound memory.
        z0p = z0[box_of].astype(np.float32)[:, None]
        z1p = z1[box_of].astype(np.float32)[:, None]
        group = np.flatnonzero(np.diff(col, prepend=-1))  # first pair of each column
        out_cols, out_keys = col[group], []
        chunk_groups = _chunk_groups(group, len(col), c.chunk_pairs)
        for g0, g1 in chunk_groups:
            p0 = group[g0]
            p1 = group[g1] if g1 < len(group) else len(col)
            a = z0p[p0:p1] * self._inv_tan  # where the beam crosses z0 and z1 (horizontal m)
            b = z1p[p0:p1] * self._inv_tan
            lo = np.maximum(np.minimum(a, b), s_in[p0:p1, None])
            hi = np.minimum(np.maximum(a, b), s_out[p0:p1, None])
            if full:
                hi = np.minimum(hi, self._s_range)
            lo[~(lo <= hi)] = np.inf
            key = lo.view(np.int32).astype(np.int64)
            key <<= _BOX_BITS
            key |= box_of[p0:p1, None]
            out_keys.append(np.minimum.reduceat(key, group[g0:g1] - p0, axis=0))
        return out_cols, np.concatenate(out_keys)

    # ----------------------------------------------------------------------------- points
    def _ground_labels(
        self, points: np.ndarray, ego_x: float, ego_y: float, ego_yaw: float
    ) -> np.ndarray:
        if self._ground is None:
            return np.full(len(points), ROAD, dtype=np.float32)
        cos_e, sin_e = math.cos(ego_yaw), math.sin(ego_yaw)
        x, y = points[:, 0].astype(np.float64), points[:, 1].astype(np.float64)
        wx = ego_x + cos_e * x - sin_e * y
        wy = ego_y + sin_e * x + cos_e * y
        return MATERIAL_SEMANTIC[self._ground.lookup(wx, wy)]

    def _add_noise(self, points: np.ndarray) -> np.ndarray:
        """Gaussian range noise along each ray; points pushed beyond range or behind the sensor
        are dropped."""
        c = self.config
        ray = points[:, :3] - np.array([c.mount_x, 0.0, c.mount_z], dtype=np.float32)
        t = np.sqrt(np.einsum("ij,ij->i", ray, ray))
        noisy = t + self._rng.normal(0.0, c.noise_std_m, len(t)).astype(np.float32)
        keep = (noisy > 0) & (noisy <= c.range_m)
        points = points[keep]
        points[:, :3] = ray[keep] * (noisy[keep] / np.maximum(t[keep], 1e-6))[:, None]
        points[:, :3] += np.array([c.mount_x, 0.0, c.mount_z], dtype=np.float32)
        return points


def _chunk_groups(group_starts: np.ndarray, n_pairs: int, limit: int) -> list[tuple[int, int]]:
    """Split consecutive column groups into runs of about ``limit`` pairs (a column's pairs are
    never split, so each run's segmented minimum is final)."""
    if n_pairs <= limit:
        return [(0, len(group_starts))]
    bounds = np.searchsorted(group_starts, np.arange(0, n_pairs, limit), side="right") - 1
    bounds = np.unique(np.concatenate([bounds, [len(group_starts)]]))
    return [(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]


def bev_histogram(points: np.ndarray, config: LidarConfig | None = None) -> np.ndarray:
    """The two-channel BEV histogram of ego-frame ``points`` (N, >=3), float32 (2, rows, cols).

    Reference = the ego origin (bounding-box centre), the frame of the waypoints. Cell (row, col)
    covers x in [ahead - (row + 1)/ppm, ahead - row/ppm), y in [half - (col + 1)/ppm,
    half - col/ppm): row 0 is the farthest strip (32 m ahead), the ego sits at the bottom edge,
    centred; +y (left) is on the left of the image. Channel 0 counts points with z <= split
    (0.5 m: the ground), channel 1 points above (obstacles), TransFuser's [below, above] order.
    Counts are capped at ``bev_max_count`` (5) and divided by it.
    """
    c = config or LidarConfig()
    _, rows, cols = c.bev_shape
    ppm = np.float32(c.bev_pixels_per_m)
    fx = np.floor(points[:, 0] * ppm)  # metres ahead, in cells
    fy = np.floor((points[:, 1] + np.float32(c.bev_half_width_m)) * ppm)
    valid = (fx >= 0) & (fx < rows) & (fy >= 0) & (fy < cols)
    fx, fy = fx[valid].astype(np.int64), fy[valid].astype(np.int64)
    above = points[valid, 2] > c.bev_split_m
    index = above * (rows * cols) + (rows - 1 - fx) * cols + (cols - 1 - fy)
    counts = np.bincount(index, minlength=2 * rows * cols)
    hist = np.minimum(counts, c.bev_max_count).astype(np.float32)
    hist *= np.float32(1.0 / c.bev_max_count)
    return hist.reshape(2, rows, cols)


# --------------------------------------------------------------------------------- benchmark
def bench_lidar(
    town: str = "Town05",
    steps: int = 100,
    n_actors: int = 30,
    seed: int = 0,
    config: LidarConfig | None = None,
) -> dict[str, Any]:
    """Time the LiDAR on ``steps`` random ego poses on ``town``'s drivable lanes, each with
    ``n_actors`` vehicles and pedestrians placed on lanes within 40 m.

    Returns mean milliseconds per step for the BEV-only path (``bev_cast_ms`` = sweep without
    ground labels, ``bev_hist_ms`` = histogram, ``bev_total_ms``) and the full sweep
    (``full_cast_ms`` with labels, ``full_hist_ms``, ``full_total_ms``), plus mean scene sizes.
    """
    from cogtf_bench.resources import envs_dir
    from cogtf_bench.sensors.scene import StaticScene, dynamic_boxes

    folder = envs_dir() / town
    scene = StaticScene.for_town(folder / f"{town}.net.xml", folder / "layout.json")
    lidar = Lidar(config or LidarConfig(), scene)
    rng = np.random.default_rng(seed)
    lanes = [lane for lane in scene.network.lanes if lane.allows_passenger and lane.function == ""]
    walks = scene.network.sidewalk_lanes
    road, walk = _lane_samples(lanes), _lane_samples(walks)

    totals = dict.fromkeys(
        ("bev_cast_ms", "bev_hist_ms", "full_cast_ms", "full_hist_ms", "bev_points", "full_points",
         "static_boxes_in_range", "dynamic_boxes"), 0.0
    )  # fmt: skip
    for _ in range(steps):
        ego_x, ego_y, ego_yaw = road[rng.integers(len(road))]
        dynamic = dynamic_boxes(_random_actors(rng, road, walk, ego_x, ego_y, n_actors))
        t0 = time.perf_counter()
        bev_points = lidar.sweep(ego_x, ego_y, ego_yaw, dynamic, full=False, labels=False)
        t1 = time.perf_counter()
        bev_histogram(bev_points, lidar.config)
        t2 = time.perf_counter()
        full_points = lidar.sweep(ego_x, ego_y, ego_yaw, dynamic, full=True)
        t3 = time.perf_counter()
        bev_histogram(full_points, lidar.config)
        t4 = time.perf_counter()
        totals["bev_cast_ms"] += (t1 - t0) * 1e3
        totals["bev_hist_ms"] += (t2 - t1) * 1e3
        totals["full_cast_ms"] += (t3 - t2) * 1e3
        totals["full_hist_ms"] += (t4 - t3) * 1e3
        totals["bev_points"] += len(bev_points)
        totals["full_points"] += len(full_points)
        g = scene.boxes.geometry
        near = np.hypot(g[:, 0] - ego_x, g[:, 1] - ego_y) <= lidar.config.range_m
        totals["static_boxes_in_range"] += int(near.sum())
        totals["dynamic_boxes"] += len(dynamic)
    result: dict[str, Any] = {key: value / steps for key, value in totals.items()}
    result["bev_total_ms"] = result["bev_cast_ms"] + result["bev_hist_ms"]
    result["full_total_ms"] = result["full_cast_ms"] + result["full_hist_ms"]
    result["steps"] = steps
    return result


def _lane_samples(lanes: list, spacing: float = 5.0) -> np.ndarray:
    """(M, 3) points x, y, heading every ``spacing`` m along the lanes' centre lines."""
    rows = []
    for lane in lanes:
        shape = np.asarray(lane.shape, dtype=np.float64)
        for p, q in zip(shape[:-1], shape[1:], strict=True):
            length = float(np.hypot(*(q - p)))
            if length < 1e-6:
                continue
            yaw = math.atan2(q[1] - p[1], q[0] - p[0])
            for f in np.arange(0.0, length, spacing) / length:
                rows.append((*(p + f * (q - p)), yaw))
    return np.asarray(rows, dtype=np.float64).reshape(-1, 3)


def _random_actors(rng, road: np.ndarray, walk: np.ndarray, x: float, y: float, n: int):
    """An ActorSnapshot of ``n`` actors (≈80 % vehicles on lanes, the rest pedestrians on
    sidewalks) within 40 m of (x, y), none on top of the ego."""
    from cogtf_bench.world.simulation import (
        KIND_BICYCLE,
        KIND_PEDESTRIAN,
        KIND_VEHICLE,
        PEDESTRIAN_HEIGHT,
        PEDESTRIAN_LENGTH,
        PEDESTRIAN_WIDTH,
        VEHICLE_TYPES,
        ActorSnapshot,
    )

    def near(samples: np.ndarray) -> np.ndarray:
        if len(samples) == 0:
            return samples
        d = np.hypot(samples[:, 0] - x, samples[:, 1] - y)
        return samples[(d < 40) & (d > 6)]

    road_near, walk_near = near(road), near(walk)
    ids, types, kinds, boxes, heights = [], [], [], [], []
    for i in range(n):
        pedestrian = len(walk_near) and (rng.random() < 0.2 or not len(road_near))
        pool = walk_near if pedestrian else road_near
        if not len(pool):
            break
        px, py, yaw = pool[rng.integers(len(pool))]
        if pedestrian:
            spec_name, kind = "pedestrian", KIND_PEDESTRIAN
            hl, hw, h = PEDESTRIAN_LENGTH / 2, PEDESTRIAN_WIDTH / 2, PEDESTRIAN_HEIGHT
        else:
            spec = VEHICLE_TYPES[rng.integers(len(VEHICLE_TYPES))]
            spec_name = spec.name
            kind = KIND_BICYCLE if spec.vclass == "bicycle" else KIND_VEHICLE
            hl, hw, h = spec.length / 2, spec.width / 2, spec.height
        ids.append(f"a{i}")
        types.append(spec_name)
        kinds.append(kind)
        boxes.append((px, py, yaw, hl, hw))
        heights.append(h)
    return ActorSnapshot(
        ids,
        types,
        np.asarray(kinds, np.int8),
        np.asarray(boxes, np.float64).reshape(-1, 5),
        np.zeros(len(ids)),
        np.asarray(heights, np.float64),
    )
