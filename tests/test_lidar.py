"""Geometry tests of the pseudo-LiDAR and its BEV histogram (cogtf_bench/sensors/lidar.py)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from cogtf_bench.benchmarks.sensor_bench import bench_lidar
from cogtf_bench.resources import envs_dir
from cogtf_bench.sensors.lidar import Lidar, LidarConfig, bev_histogram
from cogtf_bench.sensors.scene import (
    BUILDING,
    BUS,
    CAR,
    PERSON,
    POLE,
    SceneBoxes,
    StaticScene,
    dynamic_boxes,
)
from cogtf_bench.world.actors import KIND_PEDESTRIAN, KIND_VEHICLE, ActorSnapshot

CONFIG = LidarConfig()
BIN = 1.0 / CONFIG.bev_pixels_per_m
# A rotated, off-origin ego pose so that the world → ego transform is exercised.
EGO = (120.0, -40.0, 0.7)


@dataclass
class BoxesOnly:
    """A scene with nothing but boxes (no ground map: ground points are labelled road)."""

    boxes: SceneBoxes


def world_box(ex, ey, eyaw, semantic=CAR, yaw=0.0, hl=2.3, hw=0.95, z0=0.0, z1=1.5):
    """A scene box row at ego-frame centre (ex, ey) and ego-relative yaw, in world coordinates."""
    x0, y0, yaw0 = EGO
    c, s = math.cos(yaw0), math.sin(yaw0)
    return (x0 + c * ex - s * ey, y0 + s * ex + c * ey, yaw0 + yaw, hl, hw, z0, z1, semantic,
            128, 128, 128, -1)  # fmt: skip


def lidar_of(*rows) -> Lidar:
    return Lidar(CONFIG, BoxesOnly(SceneBoxes.from_rows(list(rows))))


def in_box_frame(points, ex, ey, yaw):
    """Ego-frame points expressed in the frame of a box at (ex, ey, yaw) (ego frame)."""
    dx, dy = points[:, 0] - ex, points[:, 1] - ey
    c, s = math.cos(yaw), math.sin(yaw)
    return c * dx + s * dy, -s * dx + c * dy


def cell_centres(mask):
    """Ego-frame (x, y) of the centres of the true cells of a (rows, cols) BEV mask."""
    rows, cols = np.nonzero(mask)
    x = (CONFIG.bev_shape[1] - 1 - rows + 0.5) * BIN
    y = CONFIG.bev_half_width_m - (cols + 0.5) * BIN
    return np.stack([x, y], axis=1)


# ------------------------------------------------------------------------------- geometry
def test_vehicle_appears_in_the_bins_its_footprint_covers():
    ex, ey, yaw, hl, hw = 11.0, 3.5, 0.4, 2.3, 0.95
    lidar = lidar_of(world_box(ex, ey, yaw, yaw=yaw, hl=hl, hw=hw))
    points = lidar.sweep(*EGO, full=True)
    on_car = points[:, 3] == CAR
    assert on_car.sum() > 200
    # Every car point lies on the box surface: a side face (|lx| = hl or |ly| = hw) or the top.
    lx, ly = in_box_frame(points[on_car], ex, ey, yaw)
    z = points[on_car, 2]
    assert np.all((np.abs(lx) <= hl + 1e-3) & (np.abs(ly) <= hw + 1e-3))
    on_face = (np.abs(np.abs(lx) - hl) < 1e-3) | (np.abs(np.abs(ly) - hw) < 1e-3)
    on_top = np.abs(z - 1.5) < 1e-3
    assert np.all(on_face | on_top)
    assert on_face.any() and on_top.any()
    # Only the faces that look at the sensor are hit (sensor at (1.3, 0), car ahead-left).
    sensor_lx, sensor_ly = in_box_frame(np.array([[CONFIG.mount_x, 0.0]]), ex, ey, yaw)
    assert np.all(np.sign(lx[np.abs(np.abs(lx) - hl) < 1e-3]) == np.sign(sensor_lx[0]))
    assert np.all(np.sign(ly[np.abs(np.abs(ly) - hw) < 1e-3]) == np.sign(sensor_ly[0]))
    # Nothing else stands above the ground in this open scene.
    assert np.all(np.abs(points[~on_car, 2]) < 1e-4)

    # In the BEV: every 'above' cell is inside the footprint dilated by one bin (cell half
    # diagonal), and the footprint's near half is populated.
    hist = bev_histogram(points, CONFIG)
    above = hist[1] > 0
    centres = cell_centres(above)
    cx, cy = in_box_frame(centres, ex, ey, yaw)
    margin = BIN * math.sqrt(2)
    assert np.all((np.abs(cx) <= hl + margin) & (np.abs(cy) <= hw + margin))
    assert above.sum() >= 20
    # ... and the ground behind the car, seen from the sensor, is in its shadow.
    bearing = math.atan2(ey, ex - CONFIG.mount_x)
    d = math.hypot(ex - CONFIG.mount_x, ey) + 5.0
    shadow = (CONFIG.mount_x + d * math.cos(bearing), d * math.sin(bearing))

    def near_shadow(p):
        return np.hypot(p[:, 0] - shadow[0], p[:, 1] - shadow[1]) < 1.5

    assert near_shadow(lidar_of().sweep(*EGO, full=True)).sum() > 20  # ground there without it
    assert near_shadow(points).sum() == 0


def test_box_behind_a_building_is_not_hit():
    pole = world_box(20.0, 0.0, 0.0, semantic=POLE, hl=0.3, hw=0.3, z1=4.0)
    building = world_box(12.0, 0.0, 0.0, semantic=BUILDING, hl=2.0, hw=5.0, z1=8.0)
    assert (lidar_of(pole).sweep(*EGO, full=True)[:, 3] == POLE).sum() > 20  # visible alone
    points = lidar_of(pole, building).sweep(*EGO, full=True)
    assert (points[:, 3] == POLE).sum() == 0
    assert (points[:, 3] == BUILDING).sum() > 500
    # Nor is the ground in the building's shadow (the points beyond it at small bearings).
    beyond = (points[:, 0] > 14.0 + 1e-3) & (np.abs(points[:, 1]) < 1.0)
    assert not beyond.any()


def test_dynamic_boxes_occlude_and_are_hit():
    lidar = lidar_of()

    def actors(with_bus: bool) -> SceneBoxes:
        names = (["bus"] if with_bus else []) + ["ped"]
        return dynamic_boxes(
            ActorSnapshot(
                ids=names,
                types=["bus" if n == "bus" else "pedestrian" for n in names],
                kinds=np.array([KIND_VEHICLE if n == "bus" else KIND_PEDESTRIAN for n in names]),
                boxes=np.array(
                    [world_box(8.0, 0.0, 0.0, hl=6.0, hw=1.275)[:5]] * with_bus
                    + [world_box(17.0, 0.0, 0.0, hl=0.25, hw=0.3)[:5]]
                ),
                speeds=np.zeros(len(names)),
                heights=np.array([3.2] * with_bus + [1.75]),
            )
        )

    alone = lidar.sweep(*EGO, actors(False), full=True)
    assert (alone[:, 3] == PERSON).sum() > 20
    hidden = lidar.sweep(*EGO, actors(True), full=True)
    assert (hidden[:, 3] == BUS).sum() > 500
    assert (hidden[:, 3] == PERSON).sum() == 0  # a bus taller than the mount hides it fully


def test_a_pedestrian_returns_a_person_shape():
    # Facing the sensor 6 m ahead: the head's points are narrower than the shoulders', and at
    # knee height there are two legs with a gap between them.
    ped = ActorSnapshot(["ped"], ["pedestrian"], np.array([KIND_PEDESTRIAN]),
                        np.array([world_box(7.3, 0.0, 0.0, yaw=math.pi, hl=0.25, hw=0.3)[:5]]), np.zeros(1),
                        np.array([1.75]))  # fmt: skip
    points = lidar_of().sweep(*EGO, dynamic_boxes(ped), full=True)
    person = points[points[:, 3] == PERSON]
    head = person[person[:, 2] > 1.55]
    chest = person[(person[:, 2] > 1.0) & (person[:, 2] < 1.35)]
    assert len(head) and len(chest)
    assert np.ptp(head[:, 1]) < 0.5 * np.ptp(chest[:, 1])
    knees = np.sort(person[(person[:, 2] > 0.15) & (person[:, 2] < 0.6), 1])
    assert knees[0] < -0.05 and knees[-1] > 0.05 and not (np.abs(knees) < 0.02).any()


def test_box_tops_and_bottoms_are_hit():
    low = world_box(6.0, -4.0, 0.0, semantic=BUILDING, hl=1.5, hw=1.5, z1=0.3)  # a low block
    overhead = world_box(1.3, 0.0, 0.0, semantic=POLE, hl=12.0, hw=12.0, z0=4.0, z1=4.5)
    points = lidar_of(low, overhead).sweep(*EGO, full=True)
    block = points[points[:, 3] == BUILDING]
    on_top = np.abs(block[:, 2] - 0.3) < 1e-4
    lx, ly = in_box_frame(block, 6.0, -4.0, 0.0)
    on_side = (np.abs(np.abs(lx) - 1.5) < 1e-3) | (np.abs(np.abs(ly) - 1.5) < 1e-3)
    assert on_top.sum() > 100 and np.all(on_top | on_side)
    assert np.all(block[:, 2] <= 0.3 + 1e-4)  # below the 0.5 m split
    bottom = points[points[:, 3] == POLE]
    assert len(bottom) and np.all(np.abs(bottom[:, 2] - 4.0) < 1e-4)  # upward beams, the bottom
    hist = bev_histogram(points, CONFIG)
    assert hist[0].sum() > 0 and hist[1].sum() > 0  # the roof above, the low top below the split


def test_ground_rings_match_mount_height_over_tan_elevation():
    lidar = lidar_of()
    points = lidar.sweep(*EGO, full=True)
    assert np.all(points[:, 2] == 0)
    radius = np.hypot(points[:, 0] - CONFIG.mount_x, points[:, 1])
    elevations = np.radians(np.linspace(10.0, -30.0, 64))
    down = elevations[elevations < 0]
    expected = CONFIG.mount_z / np.tan(-down)
    expected = expected[np.hypot(expected, CONFIG.mount_z) <= CONFIG.range_m]
    rings = np.unique(np.round(radius, 3))
    np.testing.assert_allclose(np.sort(rings), np.sort(expected), rtol=1e-5, atol=2e-3)
    assert len(points) == len(expected) * CONFIG.azimuth_steps  # every ray of every ring
    assert math.isclose(radius.min(), CONFIG.mount_z / math.tan(math.radians(30)), rel_tol=1e-5)


def test_nothing_beyond_range():
    far = world_box(90.0, 0.0, 0.0, semantic=BUILDING, hl=2.0, hw=10.0, z1=20.0)
    near = world_box(0.0, 80.0, 0.0, semantic=POLE, hl=2.0, hw=2.0, z1=20.0)
    points = lidar_of(far, near).sweep(*EGO, full=True)
    distance = np.linalg.norm(points[:, :3] - [CONFIG.mount_x, 0.0, CONFIG.mount_z], axis=1)
    assert distance.max() <= CONFIG.range_m + 1e-3
    assert (points[:, 3] == BUILDING).sum() == 0  # 88 m away
    assert (points[:, 3] == POLE).sum() > 0  # 78 m away


# ------------------------------------------------------------------------------- histogram
def test_histogram_normalisation_orientation_and_split():
    shape = CONFIG.bev_shape
    assert shape == (2, 256, 256)
    points = np.array(
        [[31.95, 15.95, 0.0]] * 7  # farthest row, leftmost column, ground: capped at 5
        + [[0.05, -15.95, 1.0]] * 2  # nearest row, rightmost column, above
        + [[16.0, 0.0, 0.5]]  # exactly 0.5 m: below (ground channel)
        + [[16.0, 0.0, 0.51]]  # above
        + [[32.0, 0.0, 0.0], [-0.01, 0.0, 0.0], [5.0, 16.0, 0.0], [5.0, -16.01, 0.0]],  # out
        dtype=np.float32,
    )
    hist = bev_histogram(points, CONFIG)
    assert hist.shape == shape and hist.dtype == np.float32
    assert hist[0, 0, 0] == 1.0  # 7 points, capped at 5, / 5
    assert hist[1, 255, 255] == pytest.approx(0.4)
    # x = 16 m is the top edge of row 127; y = 0 the right edge of column 127 (left of centre).
    assert hist[0, 127, 127] == pytest.approx(0.2) and hist[1, 127, 127] == pytest.approx(0.2)
    assert hist.sum() == pytest.approx(1.0 + 0.4 + 0.2 + 0.2)  # the four outside are dropped


def test_left_is_left_and_ahead_is_up():
    left_ahead = world_box(25.0, 10.0, 0.0, semantic=BUILDING, hl=1.0, hw=1.0, z1=3.0)
    hist = lidar_of(left_ahead).histogram(*EGO)
    rows, cols = np.nonzero(hist[1])
    assert rows.max() < 256 * (1 - 23.0 / 32) + 1  # ≥ 23 m ahead: the top part of the image
    assert cols.max() < 128 - 8 * 8  # ≥ 8 m to the left: the left part of the image


# ------------------------------------------------------------------------------- real town
@pytest.fixture(scope="module")
def town05():
    folder = envs_dir() / "Town05"
    return StaticScene.for_town(folder / "Town05.net.xml", folder / "layout.json")


def _town_cases(scene, n):
    rng = np.random.default_rng(3)
    lanes = [lane for lane in scene.network.lanes if lane.allows_passenger and lane.function == ""]
    cases = []
    for lane in rng.choice(len(lanes), n, replace=False):
        shape = lanes[lane].shape
        x, y = shape[0]
        yaw = math.atan2(shape[1][1] - y, shape[1][0] - x)
        rows = []
        for _ in range(25):  # cars and pedestrians around the ego, some overlapping the BEV edge
            bx, by = x + rng.uniform(-40, 40), y + rng.uniform(-40, 40)
            rows.append((bx, by, rng.uniform(-3, 3), 2.3, 0.95, 0.2, 1.5, CAR, 0, 0, 0, -1))
        cases.append((float(x), float(y), yaw, SceneBoxes.from_rows(rows)))
    return cases


def test_full_and_bev_only_sweeps_give_identical_histograms(town05):
    lidar = Lidar(CONFIG, town05)
    for x, y, yaw, dynamic in _town_cases(town05, 8):
        full = lidar.sweep(x, y, yaw, dynamic, full=True)
        bev = lidar.sweep(x, y, yaw, dynamic, full=False)
        reference = bev_histogram(full, CONFIG)
        assert reference[1].sum() > 0  # the town has something standing up nearby
        np.testing.assert_array_equal(bev_histogram(bev, CONFIG), reference)
        np.testing.assert_array_equal(lidar.histogram(x, y, yaw, dynamic), reference)
        assert len(bev) < len(full)
        # The ground points are labelled from the ground map (road, sidewalk or terrain).
        ground = full[full[:, 2] == 0, 3]
        assert set(np.unique(ground)) <= {0, 1, 9} and (ground == 0).any()


def test_noise_is_seeded_and_on_the_range():
    lidar_a = Lidar(LidarConfig(noise_std_m=0.05, seed=4), BoxesOnly(SceneBoxes.empty()))
    lidar_b = Lidar(LidarConfig(noise_std_m=0.05, seed=4), BoxesOnly(SceneBoxes.empty()))
    exact = lidar_of().sweep(*EGO, full=True)
    a, b = lidar_a.sweep(*EGO, full=True), lidar_b.sweep(*EGO, full=True)
    np.testing.assert_array_equal(a, b)
    sensor = np.array([CONFIG.mount_x, 0.0, CONFIG.mount_z])
    error = np.linalg.norm(a[:, :3] - sensor, axis=1) - np.linalg.norm(
        exact[:, :3] - sensor, axis=1
    )
    assert 0.045 < error.std() < 0.055
    assert lidar_a.histogram(*EGO).shape == CONFIG.bev_shape


def test_bench_lidar_reports_per_part_timings():
    result = bench_lidar(steps=2, n_actors=10)
    for key in ("bev_cast_ms", "bev_hist_ms", "bev_total_ms", "full_cast_ms", "full_total_ms"):
        assert result[key] > 0
    assert result["full_points"] > 30000


# -------------------------------------------------- the previous NumPy cast, as a reference
def _numpy_cast(lidar: Lidar, x, y, yaw, dynamic, full: bool):
    """The NumPy cast the compiled kernel replaced (commit b575e39, vectorised over (column, box)
    pairs and beams): (column, channel, distance, semantic) of every ray's first box hit, in
    (box, column, channel) order."""
    c = lidar.config
    boxes, semantic = lidar._candidates(x, y, yaw, dynamic, full)
    n_az = c.azimuth_steps
    u, v, cb, sb, hl, hw = boxes[:, :6].T
    ox, oy = -(cb * u + sb * v), sb * u - cb * v
    corner_l = np.array([1.0, 1.0, -1.0, -1.0]) * hl[:, None]
    corner_w = np.array([1.0, -1.0, 1.0, -1.0]) * hw[:, None]
    cu = u[:, None] + cb[:, None] * corner_l - sb[:, None] * corner_w
    cv = v[:, None] + sb[:, None] * corner_l + cb[:, None] * corner_w
    bearing = np.arctan2(v, u)
    delta = np.arctan2(u[:, None] * cv - v[:, None] * cu, u[:, None] * cu + v[:, None] * cv)
    step = 2 * math.pi / n_az
    first = np.floor((bearing + delta.min(axis=1)) / step).astype(np.int64)
    last = np.ceil((bearing + delta.max(axis=1)) / step).astype(np.int64)
    inside = (np.abs(ox) <= hl) & (np.abs(oy) <= hw)
    first[inside], last[inside] = 0, n_az - 1
    count = np.minimum(last - first + 1, n_az)
    box = np.repeat(np.arange(len(boxes)), count)
    column = (np.repeat(first - (np.cumsum(count) - count), count) + np.arange(len(box))) % n_az
    cos_az, sin_az = lidar._cos_az[column], lidar._sin_az[column]
    dx = (cos_az * cb[box] + sin_az * sb[box]).astype(np.float32)
    dy = (sin_az * cb[box] - cos_az * sb[box]).astype(np.float32)
    oxp, oyp = ox[box].astype(np.float32), oy[box].astype(np.float32)
    hlp, hwp = hl[box].astype(np.float32), hw[box].astype(np.float32)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_x, inv_y = 1 / dx, 1 / dy
        ax, bx = (-hlp - oxp) * inv_x, (hlp - oxp) * inv_x
        ay, by = (-hwp - oyp) * inv_y, (hwp - oyp) * inv_y
        s_in = np.maximum(np.maximum(np.minimum(ax, bx), np.minimum(ay, by)), 0)
        s_out = np.minimum(np.maximum(ax, bx), np.maximum(ay, by))
    if not full:
        s_out = np.minimum(s_out, lidar._bev_exit[column])
    meets = s_in <= s_out
    column, box, s_in, s_out = column[meets], box[meets], s_in[meets], s_out[meets]
    n_up, inv_tan = lidar._n_up, lidar._inv_tan
    z0 = boxes[box, 6].astype(np.float32)[:, None]
    z1 = boxes[box, 7].astype(np.float32)[:, None]
    lo = np.concatenate([z0 * inv_tan[None, :n_up], z1 * inv_tan[None, n_up:]], 1)
    hi = np.concatenate([z1 * inv_tan[None, :n_up], z0 * inv_tan[None, n_up:]], 1)
    lo, hi = np.maximum(lo, s_in[:, None]), np.minimum(hi, s_out[:, None])
    if full:
        hi = np.minimum(hi, lidar._s_range[None, :])
    flat = np.flatnonzero(lo <= hi)
    pair, channel = np.divmod(flat, c.channels)
    lo = lo.reshape(-1)[flat]
    ray = column[pair] * c.channels + channel
    key = (lo.view(np.int32).astype(np.int64) << 20) | box[pair]
    table = np.full(c.rays_per_sweep, np.iinfo(np.int64).max)
    np.minimum.at(table, ray, key)
    first_hit = table[ray] == key
    pair = pair[first_hit]
    return column[pair], channel[first_hit], lo[first_hit], semantic[box[pair]]


def _numpy_bev_histogram(points: np.ndarray) -> np.ndarray:
    """The previous NumPy binning (float32 cell arithmetic) of ego-frame points."""
    _, rows, cols = CONFIG.bev_shape
    x, y, z = (points[:, i].astype(np.float32) for i in range(3))
    ppm = np.float32(CONFIG.bev_pixels_per_m)
    ahead = np.floor(x * ppm)
    left = np.floor((y + np.float32(CONFIG.bev_half_width_m)) * ppm)
    inside = (ahead >= 0) & (ahead < rows) & (left >= 0) & (left < cols)
    cell = (z > np.float32(CONFIG.bev_split_m)).astype(np.float32) * np.float32(rows * cols)
    cell += np.float32(rows * cols - 1) - ahead * np.float32(cols) - left
    cells = cell[inside].astype(np.int64)
    counts = np.bincount(cells, minlength=2 * rows * cols)
    scale = np.float32(CONFIG.bev_max_count)
    return (np.minimum(counts, CONFIG.bev_max_count).astype(np.float32) / scale).reshape(
        CONFIG.bev_shape
    )


def test_the_compiled_cast_is_the_numpy_cast_bit_for_bit(town05):
    """Hits, their order and the histogram equal the previous NumPy implementation's on town
    poses with actors, in both modes (so the observation did not change)."""
    lidar = Lidar(CONFIG, town05)
    for x, y, yaw, dynamic in _town_cases(town05, 10):
        for full in (False, True):
            hits = lidar.cast(x, y, yaw, dynamic, full)
            got = (hits.column, hits.channel, hits.distance, hits.semantic)
            want = _numpy_cast(lidar, x, y, yaw, dynamic, full)
            assert len(want[0]) > 1000
            for a, b in zip(got, want, strict=True):
                np.testing.assert_array_equal(a, b)
            # Unordered (the histogram's): the same hits in another order.
            loose = lidar.cast(x, y, yaw, dynamic, full, ordered=False)
            order = np.lexsort((loose.channel, loose.column))
            ray_order = np.lexsort((hits.channel, hits.column))
            for a, b in zip((loose.column, loose.channel, loose.distance, loose.semantic), got,
                            strict=True):  # fmt: skip
                np.testing.assert_array_equal(a[order], b[ray_order])
        # The ground-only histogram corrected by the hits = every point binned afresh.
        points = lidar.sweep(x, y, yaw, dynamic, full=True, labels=False)
        reference = _numpy_bev_histogram(points)
        np.testing.assert_array_equal(bev_histogram(points, CONFIG), reference)
        np.testing.assert_array_equal(lidar.histogram(x, y, yaw, dynamic), reference)
