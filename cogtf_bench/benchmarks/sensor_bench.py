"""`cogtf-bench bench sensors`: SUMO, the environment, and the environment with every sensor.

One environment (libsumo: one simulation per process), the same routes, seeds and traffic for
every phase, the ego driven by the pure-pursuit follower:

1. bare SUMO ``simulationStep()``;
2. environment steps without sensors;
3. environment steps with all sensors — the camera at its full 400×300 frame with semantic
   labels and traffic-light boxes, and the LiDAR BEV histogram — timed per part.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from cogtf_bench.benchmarks.env_bench import timed_drive
from cogtf_bench.env import CogTFEnv
from cogtf_bench.sensors.scene import dynamic_boxes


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

    def lines(self) -> list[str]:
        lines = [
            f"preset {self.preset}: {self.routes} routes x {self.steps} steps, one process, one core",
            f"bare SUMO steps/s:                      {self.sumo_steps_per_s:9.1f}",
            f"environment steps/s, no sensors:        {self.env_steps_per_s:9.1f}",
            f"environment steps/s, all sensors:       {self.sensor_env_steps_per_s:9.1f}  (target >= 100, aim 300)",
            "per step, all sensors (ms):",
        ]
        lines += [f"  {name:34s} {ms:7.2f}" for name, ms in self.parts_ms.items()]
        return lines


def run_sensor_bench(
    preset: str = "Town05Short", routes: int = 2, steps: int = 400, seed: int = 0
) -> SensorBenchResult:
    """Measure the three phases on the first ``routes`` routes of ``preset``."""
    env = CogTFEnv(preset, config={"sensors": {"observations": [], "camera": {"crop": None}}})
    totals = {"sumo": 0.0, "env": 0.0, "sensor_env": 0.0}
    parts = {"env.step (world, criteria)": 0.0, "actor boxes": 0.0, "camera rgb + semantic + TL boxes": 0.0,
             "lidar BEV histogram": 0.0}  # fmt: skip
    try:
        route_ids = env.route_ids[:routes]
        suite = env.sensors  # built before timing: the scene and face tables are per-town setup
        suite.camera, suite.lidar  # noqa: B018  (build now)
        for route in route_ids:
            env.reset(seed=seed, options={"route": route})
            start = time.perf_counter()
            for _ in range(steps):
                env.sim.step()
            totals["sumo"] += time.perf_counter() - start

            totals["env"] += timed_drive(env, route, seed, steps, lambda: None)

            def sensors() -> None:
                t0 = time.perf_counter()
                dynamic = dynamic_boxes(env._actors)
                t1 = time.perf_counter()
                lamps = suite.scene.head_lamps(
                    {t: env.sim.traffic_light_state(t) for t in suite.tls_ids}
                )
                suite.camera.render(
                    env.ego.x, env.ego.y, env.ego.yaw, dynamic, lamps, suite.weather, semantic=True
                )
                t2 = time.perf_counter()
                suite.lidar.histogram(env.ego.x, env.ego.y, env.ego.yaw, dynamic)
                t3 = time.perf_counter()
                parts["actor boxes"] += t1 - t0
                parts["camera rgb + semantic + TL boxes"] += t2 - t1
                parts["lidar BEV histogram"] += t3 - t2

            totals["sensor_env"] += timed_drive(env, route, seed, steps, sensors)
    finally:
        env.close()
    count = len(route_ids) * steps
    sensor_time = sum(v for k, v in parts.items() if k != "env.step (world, criteria)")
    parts["env.step (world, criteria)"] = totals["sensor_env"] - sensor_time
    return SensorBenchResult(
        preset, len(route_ids), steps,
        count / totals["sumo"], count / totals["env"], count / totals["sensor_env"],
        {name: 1000.0 * value / count for name, value in parts.items()},
    )  # fmt: skip
