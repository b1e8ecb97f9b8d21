"""Geometry tests of the front camera on the real Town05 scene (docs/design.md §3)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cogtf_bench.benchmarks.sensor_bench import bench_camera, run_sensor_bench
from cogtf_bench.configuration import ConfigError, from_mapping
from cogtf_bench.geometry import boxes_overlap
from cogtf_bench.sensors.camera import MIXED, Camera, CameraConfig, material_tiles
from cogtf_bench.sensors.scene import (
    BICYCLE,
    BUILDING,
    BUS,
    CAR,
    LAMP_RED,
    LAMP_YELLOW,
    PERSON,
    RIDER,
    SKY,
    TERRAIN,
    TRAFFIC_LIGHT,
    TRAIN,
    SceneBoxes,
    StaticScene,
    dynamic_boxes,
)
from cogtf_bench.sensors.weather import TRAINING_WEATHERS, weather_preset
from cogtf_bench.world.actors import KIND_BICYCLE, KIND_PEDESTRIAN, ActorSnapshot

TOWN = str(Path(__file__).resolve().parents[1] / "envs" / "Town05")


@pytest.fixture(scope="module")
def scene() -> StaticScene:
    return StaticScene.for_town(f"{TOWN}/Town05.net.xml", f"{TOWN}/layout.json")


@pytest.fixture(scope="module")
def full(scene) -> Camera:
    return Camera(CameraConfig(crop=None), scene)


def open_pose(scene) -> tuple[float, float, float]:
    """A pose in the terrain margin outside the town, looking away from it: nothing in view."""
    g = scene.ground
    return g.x0 + 20.0, g.y0 + 20.0, math.radians(-135.0)


def ahead(pose, distance, lateral=0.0):
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * distance - s * lateral, y + s * distance + c * lateral


def box(x, y, yaw, hl, hw, z0, z1, semantic, colour=(200, 30, 30)) -> SceneBoxes:
    return SceneBoxes.from_rows([(x, y, yaw, hl, hw, z0, z1, semantic, *colour, -1)])


def test_intrinsics_and_horizon(scene, full):
    k = full.config.intrinsics()
    assert k[0, 0] == pytest.approx(200.0 / math.tan(math.radians(50.0)))
    assert full.horizon_row == 150  # pitch 0: the first row below the image centre (149.5)
    assert Camera(CameraConfig(), scene).horizon_row == 128  # 256 crop starts at row 22
    frame = full.render(*open_pose(scene))
    assert (frame.semantic[:150] == SKY).all()
    assert (frame.semantic[150:] == TERRAIN).all()


@pytest.mark.parametrize("distance", [10.0, 20.0])
def test_vehicle_lands_where_the_pinhole_model_puts_it(scene, full, distance):
    pose = open_pose(scene)
    hl, hw, z0, z1 = 2.25, 0.95, 0.2, 1.5
    cx, cy = ahead(pose, distance)  # box centre `distance` m ahead of the ego's centre
    frame = full.render(*pose, box(cx, cy, pose[2], hl, hw, z0, z1, CAR))
    rows, cols = np.nonzero(frame.semantic == CAR)
    # Expected: the hull of the 8 projected corners (camera 1.3 m ahead, 2.3 m up).
    k = full.config.intrinsics()
    f, u0, v0 = k[0, 0], k[0, 2], k[1, 2]
    corners = [(distance + sx * hl - 1.3, sy * hw, z - 2.3)
               for sx in (-1, 1) for sy in (-1, 1) for z in (z0, z1)]  # fmt: skip
    u = [u0 - f * y / x for x, y, _ in corners]
    v = [v0 - f * z / x for x, _, z in corners]
    assert cols.min() == pytest.approx(min(u), abs=1.5)
    assert cols.max() == pytest.approx(max(u), abs=1.5)
    assert rows.min() == pytest.approx(min(v), abs=1.5)
    assert rows.max() == pytest.approx(max(v), abs=1.5)
    # Its pixels carry its (shaded) red body colour or the dark glass: never road/terrain colours.
    rgb = frame.rgb[rows, cols].astype(int)
    body = (rgb[:, 0] > rgb[:, 1] + 60) | (rgb.max(1) < 110)
    assert body.mean() > 0.98


def test_something_behind_a_building_is_not_drawn(scene, full):
    g = scene.boxes.geometry
    sel = np.flatnonzero((scene.boxes.semantic == BUILDING) & (g[:, 6] > 8) & (g[:, 4] > 5))
    b = g[sel[0]]
    # The ego 40 m out along the building's local -y axis, facing it; a 3 m tall "train" box
    # 3 m beyond the building's far side, and a control copy in front of it.
    yaw_in = b[2] + math.pi / 2
    d_out = b[4] + 40.0
    ex, ey = b[0] - math.cos(yaw_in) * d_out, b[1] - math.sin(yaw_in) * d_out
    pose = (ex, ey, yaw_in)
    bx, by = ahead(pose, d_out + b[4] + 3.0)
    hidden = full.render(*pose, box(bx, by, yaw_in, 1.0, 2.0, 0.0, 3.0, TRAIN))
    assert not (hidden.semantic == TRAIN).any()
    px, py = full.project(*pose, np.array([[b[0], b[1], 4.0]]))[0][0]
    assert hidden.semantic[int(round(py)), int(round(px))] == BUILDING
    fx, fy = ahead(pose, d_out - b[4] - 3.0)
    shown = full.render(*pose, box(fx, fy, yaw_in, 1.0, 2.0, 0.0, 3.0, TRAIN))
    assert (shown.semantic == TRAIN).sum() > 100


def test_a_car_beside_a_long_bus_at_a_steep_angle_stays_in_front(scene, full):
    # A 12 m bus crossing the view at 45°, its near end about 10 m from the camera and its far
    # end 19 m; a car in the next lane between the camera and the bus's middle. The bus's
    # nearest point is nearer than the car's, so an order by nearest distance (the painter's
    # algorithm this camera used before its z-buffer) drew the bus over the car.
    pose = open_pose(scene)
    yaw = pose[2] + math.radians(45.0)
    bus_xy, car_xy = ahead(pose, 16.0), ahead(pose, 14.2, 1.63)
    bus = (*bus_xy, yaw, 6.0, 1.25)
    car = (*car_xy, yaw, 2.25, 0.95)
    assert not boxes_overlap(bus, car)
    alone = full.render(*pose, box(*car, 0.2, 1.5, CAR), depth=True)
    both = full.render(*pose, SceneBoxes.concat([box(*bus, 0.3, 3.2, BUS), box(*car, 0.2, 1.5, CAR)]),
                       depth=True)  # fmt: skip
    car_alone = alone.semantic == CAR
    assert car_alone.sum() > 1000
    assert ((both.semantic == CAR) == car_alone).all()  # nothing of the car is hidden
    assert np.allclose(both.depth[car_alone], alone.depth[car_alone], rtol=1e-4)
    # Where the car covers the bus, the bus alone is farther there: the car hides it rightly.
    bus_alone = full.render(*pose, box(*bus, 0.3, 3.2, BUS), depth=True)
    overlap = car_alone & (bus_alone.semantic == BUS)
    assert overlap.sum() > 500
    assert (bus_alone.depth[overlap] > alone.depth[overlap]).all()
    assert (both.semantic == BUS).sum() > 2000


def test_ground_labels_follow_the_material_map(scene, full):
    head = scene.heads[0]
    pose = (head.x + 25 * math.cos(head.yaw), head.y + 25 * math.sin(head.yaw), head.yaw + math.pi)
    frame = full.render(*pose, depth=True)
    hz = full.horizon_row
    # Ground pixels not covered by a face: their label is the material's at the ray's hit point.
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    res = scene.ground.resolution
    gx, gy = full._gx * res, full._gy * res
    wx, wy = x + c * gx - s * gy, y + s * gx + c * gy
    from cogtf_bench.sensors.scene import MATERIAL_SEMANTIC

    expected = MATERIAL_SEMANTIC[scene.ground.lookup(wx, wy)]
    free = np.isclose(frame.depth[hz:], full.ground_depth[:, None])
    assert free.mean() > 0.5
    assert (frame.semantic[hz:][free] == expected[free]).mean() > 0.999


def test_red_light_ahead_is_reported_and_visible(scene, full):
    head = scene.heads[0]
    pose = (head.x + 25 * math.cos(head.yaw), head.y + 25 * math.sin(head.yaw), head.yaw + math.pi)
    lamps = np.full(len(scene.heads), LAMP_RED, np.uint8)
    frame = full.render(*pose, lamps=lamps)
    report = [t for t in frame.traffic_lights if t["index"] == head.index]
    assert report and report[0]["state"] == "red"
    x0, y0, x1, y1 = report[0]["box"]
    patch = frame.rgb[y0 : y1 + 1, x0 : x1 + 1].astype(int)
    red = (patch[..., 0] > 200) & (patch[..., 1] < 90)
    assert red.any()
    assert (frame.semantic[y0 : y1 + 1, x0 : x1 + 1] == TRAFFIC_LIGHT).mean() > 0.3
    # Seen from behind, the same head is not reported.
    back = (head.x - 25 * math.cos(head.yaw), head.y - 25 * math.sin(head.yaw), head.yaw)
    assert all(t["index"] != head.index for t in full.render(*back, lamps=lamps).traffic_lights)


def test_crop_is_the_centre_of_the_full_frame(scene, full):
    head = scene.heads[3]
    pose = (head.x + 30 * math.cos(head.yaw), head.y + 30 * math.sin(head.yaw), head.yaw + math.pi)
    big = full.render(*pose).rgb
    small = Camera(CameraConfig(), scene).render(*pose).rgb
    assert small.shape == (256, 256, 3)
    assert (small == big[22:278, 72:328]).all(axis=-1).mean() > 0.995


def test_weather_presets():
    assert len(TRAINING_WEATHERS) == 14 and "ClearNoon" in TRAINING_WEATHERS
    assert weather_preset("ClearSunset").sun_altitude_angle == 15.0
    with pytest.raises(ValueError):
        weather_preset("Nope")


def test_bench_camera_reports_per_part_timings():
    result = bench_camera(steps=3, n_actors=10)
    for key in ("ground_ms", "cull_ms", "boxes_ms", "colour_ms", "total_ms"):
        assert result[key] > 0
    assert result["total_ms"] >= result["boxes_ms"]
    assert result["fragments"] > 1000 and result["boxes_in_view"] > 10


def _runs(mask_row: np.ndarray) -> int:
    """Number of separate runs of True in a 1-D mask."""
    padded = np.concatenate([[False], mask_row, [False]]).astype(np.int8)
    return int((np.diff(padded) == 1).sum())


def test_people_and_bicycles_have_their_shape(scene, full):
    pose = open_pose(scene)
    yaw = pose[2]
    person_xy, bike_xy = ahead(pose, 5.3), ahead(pose, 9.3)
    actors = ActorSnapshot(
        ["ped", "bike"], ["pedestrian", "bicycle"], np.array([KIND_PEDESTRIAN, KIND_BICYCLE], np.int8),
        np.array([[*person_xy, yaw + math.pi, 0.25, 0.3], [*bike_xy, yaw + math.pi / 2, 0.9, 0.325]]),
        np.zeros(2), np.array([1.75, 1.7]),
    )  # fmt: skip
    person_only = full.render(*pose, dynamic_boxes(_one(actors, 0)))
    bike_only = full.render(*pose, dynamic_boxes(_one(actors, 1)))

    def row_at(xy, z):
        u, v = full.project(*pose, np.array([[*xy, z]]))[0][0]
        return int(round(v)), int(round(u))

    person = person_only.semantic == PERSON
    knee, centre = row_at(person_xy, 0.25)
    assert _runs(person[knee]) == 2 and not person[knee, centre]  # two legs, a gap between
    head, _ = row_at(person_xy, 1.65)
    chest, _ = row_at(person_xy, 1.2)
    assert 0 < person[head].sum() < 0.5 * person[chest].sum()  # a head narrower than shoulders
    bike = bike_only.semantic == BICYCLE
    low, centre = row_at(bike_xy, 0.2)
    assert _runs(bike[low]) == 2 and not bike[low, centre]  # two wheels, nothing between
    assert (bike_only.semantic == RIDER).sum() > 100  # and its rider


def _one(actors: ActorSnapshot, i: int) -> ActorSnapshot:
    return ActorSnapshot([actors.ids[i]], [actors.types[i]], actors.kinds[i : i + 1],
                         actors.boxes[i : i + 1], actors.speeds[i : i + 1], actors.heights[i : i + 1])  # fmt: skip


@pytest.mark.slow
def test_bench_sensors_reports_every_part():
    result = run_sensor_bench(routes=1, steps=5)
    assert result.sensor_env_steps_per_s > 0 and result.env_steps_per_s > 0
    assert result.parts_ms["camera rgb + semantic + TL boxes"] > 0
    assert result.parts_cpu_ms["lidar BEV histogram"] > 0
    text = "\n".join(result.lines())
    assert "camera parts per step" in text and "boxes" in text


def test_a_tilted_camera_is_refused_with_the_key_named(scene):
    with pytest.raises(ConfigError, match="pitch"):
        Camera(CameraConfig(pitch=5.0), scene)
    with pytest.raises(ConfigError, match=r"camera: pitch 5\.0 is not supported"):
        from_mapping(CameraConfig, {"pitch": 5.0}, where="camera")


def test_head_lamps_follow_every_change_of_the_signals(scene):
    """head_lamps repeats its last answer for unchanged signals, and only then."""
    ids = sorted({head.tls_id for head in scene.heads})
    red = {tls: "r" * 64 for tls in ids}
    green = {tls: "G" * 64 for tls in ids}
    one_yellow = {**red, ids[0]: "y" * 64}
    first = scene.head_lamps(red)
    assert (first == LAMP_RED).all()
    first[:] = 0  # the caller's copy: changing it changes nothing inside
    assert (scene.head_lamps(red) == LAMP_RED).all()
    assert (scene.head_lamps(green) != LAMP_RED).all()
    mixed = scene.head_lamps(one_yellow)
    mine = np.array([head.tls_id == ids[0] for head in scene.heads])
    assert (mixed[mine] == LAMP_YELLOW).all() and (mixed[~mine] == LAMP_RED).all()
    assert (scene.head_lamps(red) == LAMP_RED).all()


def test_material_tiles_name_a_material_only_where_every_cell_has_it():
    rng = np.random.default_rng(0)
    material = np.repeat(np.repeat(rng.integers(0, 7, (5, 6)), 8, 0), 8, 1).astype(np.uint8)
    material = np.pad(material, ((0, 3), (0, 5)), mode="edge")  # partial tiles at the edges
    material[9, 17] = (material[9, 17] + 1) % 7  # tile (1, 2) becomes mixed
    tiles = material_tiles(material)
    assert tiles.shape == (6, 7)
    assert tiles[1, 2] == MIXED and (tiles[5] == MIXED).all() and (tiles[:, 6] == MIXED).all()
    rows, cols = np.indices(material.shape)
    named = tiles[rows >> 3, cols >> 3]
    assert ((named == MIXED) | (named == material)).all()
    assert (named != MIXED).sum() == 5 * 6 * 64 - 64


def _brute_force_depth(boxes, width, height, f, near):
    """Per pixel, the nearest box (index, −1: none) and its depth along the optical axis: every
    pixel-centre ray against every box in 3-D (slab tests), no spans, no culls."""
    cx, cy = (width - 1) / 2, (height - 1) / 2
    k = -(np.arange(width) - cx) / f  # Y / X per column
    m = ((cy - np.arange(height)) / f)[:, None]  # Z / X per row
    best = np.full((height, width), np.inf)
    which = np.full((height, width), -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        for b, (x, y, c, s, hl, hw, z0, z1) in enumerate(boxes):
            ox, oy = -(c * x + s * y), s * x - c * y
            dx, dy = c + s * k, c * k - s
            ax, bx = (-hl - ox) / dx, (hl - ox) / dx
            ay, by = (-hw - oy) / dy, (hw - oy) / dy
            x_in = np.maximum(np.minimum(ax, bx), np.minimum(ay, by))[None, :]
            x_out = np.minimum(np.maximum(ax, bx), np.maximum(ay, by))[None, :]
            lo = np.where(m > 0, z0 / m, np.where(m < 0, z1 / m, -np.inf))
            hi = np.where(m > 0, z1 / m, np.where(m < 0, z0 / m, np.inf))
            lo = np.where((m == 0) & ((z0 > 0) | (z1 < 0)), np.inf, lo)
            entry = np.maximum(np.maximum(x_in, lo), near)
            hit = (entry <= np.minimum(x_out, hi)) & (entry < best)
            best[hit], which[hit] = entry[hit], b
    return which, best


def test_the_z_buffer_equals_a_brute_force_ray_cast():
    """Random upright boxes around a level camera, some crossing the near plane, some lifted,
    some taller than the camera: the rasteriser's nearest box and depth per pixel are those of
    casting every pixel's ray against every box."""
    from cogtf_bench.sensors.raster import FACE_CODES, ColumnRaster, key_depths

    rng = np.random.default_rng(5)
    width, height, f, near, mount = 96, 72, 40.0, 0.15, 2.3
    raster = ColumnRaster(width, height, f, f, (width - 1) / 2, (height - 1) / 2, near, mount)
    for _ in range(6):
        n = 25
        yaw = rng.uniform(-np.pi, np.pi, n)
        z0 = np.where(rng.random(n) < 0.3, rng.uniform(0.3, 3.0, n), 0.0) - mount
        boxes = np.stack([rng.uniform(-2, 30, n), rng.uniform(-15, 15, n), np.cos(yaw),
                          np.sin(yaw), rng.uniform(0.2, 6, n), rng.uniform(0.2, 2, n), z0,
                          z0 + rng.uniform(0.3, 5, n)], 1)  # fmt: skip
        background = np.zeros((height, width), np.int32)
        keys = raster.render(boxes, None, background)
        codes = raster.codes
        got = np.where(codes > 0, (codes - 1) // FACE_CODES, -1)
        want, depth = _brute_force_depth(boxes, width, height, f, near)
        assert (want >= 0).mean() > 0.3  # the boxes fill a good part of the view
        agree = got == want
        assert agree.mean() > 0.995  # only pixels a rounding away from an edge may differ
        hit = agree & (want >= 0)
        np.testing.assert_allclose(key_depths(keys)[hit], depth[hit], rtol=1e-6)


def test_an_episode_renders_the_same_rain_whatever_the_process_rendered_before(scene):
    # A pool worker drives runs in a different order each time: an episode's frames must not
    # depend on how many frames its camera rendered in earlier episodes (the rain's layer cycle).
    from cogtf_bench.sensors.suite import SensorsConfig, SensorSuite
    from cogtf_bench.world.ego import EgoState

    suite = SensorSuite(SensorsConfig(observations=["rgb"]), scene)
    x, y, yaw = open_pose(scene)
    ego = EgoState(x, y, yaw + math.pi)  # towards the town

    def episode(frames: int) -> list[np.ndarray]:
        suite.start_episode("HardRainNoon")
        return [suite.render(("rgb",), k, ego, ActorSnapshot.empty(), lambda tls: "")["rgb"].copy()
                for k in range(frames)]  # fmt: skip

    first = episode(3)
    episode(2)  # another run in between
    again = episode(3)
    assert not np.array_equal(first[0], first[1])  # the rain moves frame by frame
    for a, b in zip(first, again, strict=True):
        np.testing.assert_array_equal(a, b)
