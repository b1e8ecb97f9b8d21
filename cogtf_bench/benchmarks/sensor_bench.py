"""`cogtf-bench bench sensors`: SUMO, the environment, and the environment with every sensor.

One environment (libsumo: one simulation per process), the same routes, seeds and traffic for
every phase, the ego driven by the pure-pursuit follower:

1. bare SUMO ``simulationStep()``;
2. environment steps without sensors;
3. environment steps with all sensors — the camera at its full 400×300 frame with semantic
   labels and traffic-light boxes, and the LiDAR BEV histogram — timed per part (the camera's
   own parts too: ground, culling, z-buffer, colour, weather, traffic-light report).

Also the sensors alone on random Town05 poses with random actors (``bench_camera``,
``bench_lidar``), without SUMO.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from cogtf_bench.benchmarks.env_bench import timed_drive
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.resources import envs_dir
from cogtf_bench.sensors.camera import Camera, CameraConfig
from cogtf_bench.sensors.lidar import Lidar, LidarConfig, bev_histogram
from cogtf_bench.sensors.scene import StaticScene, dynamic_boxes, standing_actors
from cogtf_bench.sensors.weather import Weather
from cogtf_bench.world.actors import KIND_BICYCLE, KIND_PEDESTRIAN, KIND_VEHICLE, VEHICLE_TYPES

CAMERA_PARTS = ("ground", "cull", "boxes", "colour", "weather", "lights")
SENSOR_PARTS = ("actor boxes", "camera rgb + semantic + TL boxes", "lidar BEV histogram")


@dataclass
class SensorBenchResult:
    """Steps per second of each phase and mean milliseconds per sensor part."""

    preset: str
    routes: int
    steps: int
    sumo_steps_per_s: float
    env_steps_per_s: float
    sensor_env_steps_per_s: float
    parts_ms: dict[str, float] = field(default_factory=dict)
    # CPU time of this thread in the sensor parts: what they cost when other processes share
    # the core (wall time then counts the time the process waited for it).
    parts_cpu_ms: dict[str, float] = field(default_factory=dict)

    def lines(self) -> list[str]:
        lines = [
            f"preset {self.preset}: {self.routes} routes x {self.steps} steps, one process, one core",
            f"bare SUMO steps/s:                      {self.sumo_steps_per_s:9.1f}",
            f"environment steps/s, no sensors:        {self.env_steps_per_s:9.1f}",
            f"environment steps/s, all sensors:       {self.sensor_env_steps_per_s:9.1f}  (goal >= 300)",
            "per step, all sensors (ms):                wall      cpu",
        ]
        lines += [f"  {name:34s} {ms:7.2f}" + (f"  {self.parts_cpu_ms[name]:7.2f}"
                                                if name in self.parts_cpu_ms else "")
                  for name, ms in self.parts_ms.items() if not name.startswith("camera: ")]  # fmt: skip
        lines.append("camera parts per step (ms):")
        lines += [f"  {name[8:]:34s} {ms:7.2f}" for name, ms in self.parts_ms.items()
                  if name.startswith("camera: ")]  # fmt: skip
        return lines


def run_sensor_bench(
    preset: str = "Town05Short", routes: int = 2, steps: int = 400, seed: int = 0
) -> SensorBenchResult:
    """Measure the three phases on the first ``routes`` routes of ``preset``."""
    env = CogTFEnv(preset, config={"sensors": {"observations": [], "camera": {"crop": None}}})
    totals = {"sumo": 0.0, "env": 0.0, "sensor_env": 0.0}
    parts = {"env.step (world, criteria)": 0.0, "actor boxes": 0.0, "camera rgb + semantic + TL boxes": 0.0,
             "lidar BEV histogram": 0.0}  # fmt: skip
    camera_parts = dict.fromkeys(CAMERA_PARTS, 0.0)
    cpu_parts = dict.fromkeys(SENSOR_PARTS, 0.0)
    try:
        route_ids = env.route_ids[:routes]
        suite = env.sensors  # built before timing: the scene and face tables are per-town setup
        env.reset(seed=seed, options={"route": route_ids[0]})
        # One untimed frame of each: loads (or, on a first run, compiles) the sensors' kernels.
        suite.camera.render(env.ego.x, env.ego.y, env.ego.yaw, dynamic_boxes(env._actors))
        suite.lidar.histogram(env.ego.x, env.ego.y, env.ego.yaw, dynamic_boxes(env._actors))
        for route in route_ids:
            env.reset(seed=seed, options={"route": route})
            start = time.perf_counter()
            for _ in range(steps):
                env.sim.step()
            totals["sumo"] += time.perf_counter() - start

            totals["env"] += timed_drive(env, route, seed, steps, lambda: None)

            def sensors() -> None:
                c0, t0 = time.thread_time(), time.perf_counter()
                dynamic = dynamic_boxes(env._actors)
                c1, t1 = time.thread_time(), time.perf_counter()
                lamps = suite.scene.head_lamps(
                    {t: env.sim.traffic_light_state(t) for t in suite.tls_ids}
                )
                frame = suite.camera.render(
                    env.ego.x, env.ego.y, env.ego.yaw, dynamic, lamps, suite.weather, semantic=True
                )
                for name in CAMERA_PARTS:
                    camera_parts[name] += frame.timings[name]
                c2, t2 = time.thread_time(), time.perf_counter()
                suite.lidar.histogram(env.ego.x, env.ego.y, env.ego.yaw, dynamic)
                c3, t3 = time.thread_time(), time.perf_counter()
                for name, wall, cpu in zip(SENSOR_PARTS, (t1 - t0, t2 - t1, t3 - t2),
                                           (c1 - c0, c2 - c1, c3 - c2), strict=True):  # fmt: skip
                    parts[name] += wall
                    cpu_parts[name] += cpu

            totals["sensor_env"] += timed_drive(env, route, seed, steps, sensors)
    finally:
        env.close()
    count = len(route_ids) * steps
    sensor_time = sum(v for k, v in parts.items() if k != "env.step (world, criteria)")
    parts["env.step (world, criteria)"] = totals["sensor_env"] - sensor_time
    parts.update({f"camera: {name}": value for name, value in camera_parts.items()})
    return SensorBenchResult(
        preset, len(route_ids), steps,
        count / totals["sumo"], count / totals["env"], count / totals["sensor_env"],
        {name: 1000.0 * value / count for name, value in parts.items()},
        {name: 1000.0 * value / count for name, value in cpu_parts.items()},
    )  # fmt: skip


def _town_scene(town: str) -> StaticScene:
    folder = envs_dir() / town
    return StaticScene.for_town(folder / f"{town}.net.xml", folder / "layout.json")


def random_cases(scene: StaticScene, steps: int, n_actors: int, seed: int) -> list[tuple]:
    """``steps`` random ego poses (x, y, yaw) on the scene's driving lanes, each with the
    SceneBoxes of ``n_actors`` vehicles and pedestrians within 40 m."""
    rng = np.random.default_rng(seed)
    lanes = [lane for lane in scene.network.lanes if lane.allows_passenger and lane.function == ""]
    road, walk = _lane_samples(lanes), _lane_samples(scene.network.sidewalk_lanes)
    cases = []
    for _ in range(steps):
        ego_x, ego_y, ego_yaw = road[rng.integers(len(road))]
        actors = _random_actors(rng, road, walk, ego_x, ego_y, n_actors)
        cases.append((float(ego_x), float(ego_y), float(ego_yaw), dynamic_boxes(actors)))
    return cases


def bench_camera(
    town: str = "Town05",
    steps: int = 200,
    n_actors: int = 30,
    seed: int = 0,
    config: CameraConfig | None = None,
    weather: Weather | None = None,
) -> dict[str, float]:
    """Median milliseconds per frame of each camera part (``CAMERA_PARTS`` and ``total``) on
    ``steps`` random poses with ``n_actors`` actors, and the mean fragments and boxes per frame."""
    scene = _town_scene(town)
    camera = Camera(config or CameraConfig(crop=None), scene)
    cases = random_cases(scene, steps, n_actors, seed)
    lamps = np.zeros(len(scene.heads), np.uint8)
    camera.render(*cases[0][:3], cases[0][3], lamps, weather)  # the weather's tables
    timings: dict[str, list[float]] = {}
    for ego_x, ego_y, ego_yaw, dynamic in cases:
        frame = camera.render(ego_x, ego_y, ego_yaw, dynamic, lamps, weather)
        for key, value in frame.timings.items():
            timings.setdefault(key, []).append(value)
    result = {f"{k}_ms": 1e3 * float(np.median(timings[k])) for k in (*CAMERA_PARTS, "total")}
    result["fragments"] = float(np.mean(timings["fragments"]))
    result["boxes_in_view"] = float(np.mean(timings["boxes_in_view"]))
    return result


def bench_lidar(
    town: str = "Town05",
    steps: int = 200,
    n_actors: int = 30,
    seed: int = 0,
    config: LidarConfig | None = None,
) -> dict[str, float]:
    """Time the LiDAR on ``steps`` random ego poses on ``town``'s driving lanes, each with
    ``n_actors`` vehicles and pedestrians placed on lanes and sidewalks within 40 m.

    Returns median milliseconds per step: the observation path (``bev_cast_ms`` = ``cast`` in
    BEV-only mode, ``bev_hist_ms`` = ``histogram_of``, ``bev_total_ms``) and the raw point cloud
    (``full_cast_ms`` = ``sweep(full=True)`` with labels, ``full_hist_ms`` = ``bev_histogram`` of
    it, ``full_total_ms``), the two totals' means (``*_total_mean_ms``), the mean number of
    points of a full sweep, of static boxes within range and of actor boxes, and ``steps``.
    """
    scene = _town_scene(town)
    lidar = Lidar(config or LidarConfig(), scene)
    cases = random_cases(scene, steps, n_actors, seed)

    parts: dict[str, list[float]] = {
        "bev_cast_ms": [], "bev_hist_ms": [], "full_cast_ms": [], "full_hist_ms": []
    }  # fmt: skip
    sizes: dict[str, list[float]] = {"full_points": [], "static_boxes_in_range": [],
                                     "dynamic_boxes": []}  # fmt: skip
    g = scene.boxes.geometry
    for ego_x, ego_y, ego_yaw, dynamic in cases:
        t0 = time.perf_counter()
        hits = lidar.cast(ego_x, ego_y, ego_yaw, dynamic, full=False)
        t1 = time.perf_counter()
        lidar.histogram_of(hits)
        t2 = time.perf_counter()
        points = lidar.sweep(ego_x, ego_y, ego_yaw, dynamic, full=True)
        t3 = time.perf_counter()
        bev_histogram(points, lidar.config)
        t4 = time.perf_counter()
        for key, seconds in zip(parts, (t1 - t0, t2 - t1, t3 - t2, t4 - t3), strict=True):
            parts[key].append(seconds * 1e3)
        sizes["full_points"].append(len(points))
        near = np.hypot(g[:, 0] - ego_x, g[:, 1] - ego_y) <= lidar.config.range_m
        sizes["static_boxes_in_range"].append(float(near.sum()))
        sizes["dynamic_boxes"].append(len(dynamic))
    # Medians: robust to other processes on a shared machine; means alongside.
    result = {key: float(np.median(values)) for key, values in parts.items()}
    result["bev_total_ms"] = float(np.median(np.add(parts["bev_cast_ms"], parts["bev_hist_ms"])))
    result["full_total_ms"] = float(np.median(np.add(parts["full_cast_ms"], parts["full_hist_ms"])))
    result["bev_total_mean_ms"] = float(np.mean(np.add(parts["bev_cast_ms"], parts["bev_hist_ms"])))
    result["full_total_mean_ms"] = float(
        np.mean(np.add(parts["full_cast_ms"], parts["full_hist_ms"]))
    )
    result.update({key: float(np.mean(values)) for key, values in sizes.items()})
    result["steps"] = float(steps)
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

    def near(samples: np.ndarray) -> np.ndarray:
        if len(samples) == 0:
            return samples
        d = np.hypot(samples[:, 0] - x, samples[:, 1] - y)
        return samples[(d < 40) & (d > 6)]

    road_near, walk_near = near(road), near(walk)
    actors = []
    for i in range(n):
        pedestrian = len(walk_near) and (rng.random() < 0.2 or not len(road_near))
        pool = walk_near if pedestrian else road_near
        if not len(pool):
            break
        px, py, yaw = pool[rng.integers(len(pool))]
        if pedestrian:
            actors.append((f"a{i}", "pedestrian", KIND_PEDESTRIAN, px, py, yaw))
        else:
            spec = VEHICLE_TYPES[rng.integers(len(VEHICLE_TYPES))]
            kind = KIND_BICYCLE if spec.vclass == "bicycle" else KIND_VEHICLE
            actors.append((f"a{i}", spec.name, kind, px, py, yaw))
    return standing_actors(actors)
