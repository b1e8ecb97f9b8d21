"""`cogtf-bench bench env`: bare SUMO steps/s against environment steps/s, same routes and traffic.

For each route: reset the environment with a seed and time ``steps`` bare ``simulationStep()``
calls on its simulation (the same towns, traffic and ego, nothing read); reset again with the same
seed and time ``steps`` environment steps driven by the pure-pursuit follower (ego dynamics,
mirroring, actor reads, every leaderboard criterion, observation and info; no sensors, see
`bench sensors`). Resets at route ends are not timed. The ratio is
environment step time over bare SUMO step time (target: at most 2). The road network's
``lane_at`` lookup (called by the outside-route-lanes criterion every step) is timed too, over
random points of the town (target: 3 µs per call).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from cogtf_bench.control.pure_pursuit import PurePursuitFollower
from cogtf_bench.environments.sumo import CogTFEnv


@dataclass
class EnvBenchResult:
    """Mean step rates over the benchmarked routes, steps per second of wall time."""

    preset: str
    routes: int
    steps_per_route: int
    sumo_steps_per_s: float
    env_steps_per_s: float
    vehicles: float
    pedestrians: float
    lane_at_us: float = float("nan")

    @property
    def ratio(self) -> float:
        """Environment step cost / bare SUMO step cost."""
        return self.sumo_steps_per_s / self.env_steps_per_s

    def lines(self) -> list[str]:
        return [
            f"preset {self.preset}: {self.routes} routes x {self.steps_per_route} steps, "
            f"{self.vehicles:.0f} vehicles and {self.pedestrians:.0f} pedestrians on average",
            f"bare SUMO steps/s:   {self.sumo_steps_per_s:10.1f}",
            f"environment steps/s: {self.env_steps_per_s:10.1f}  (no sensors)",
            f"ratio env/SUMO step time: {self.ratio:.2f}  (target <= 2.00)",
            f"road network lane_at: {self.lane_at_us:.2f} µs per call  (target <= 3)",
        ]


def timed_drive(env: CogTFEnv, route: str, seed: int, steps: int, per_step) -> float:
    """Seconds spent in ``steps`` pure-pursuit steps, each followed by ``per_step()``; resets at
    route ends are not timed."""
    env.reset(seed=seed, options={"route": route})
    follower = PurePursuitFollower(env.route, env.config.ego)
    elapsed = 0.0
    for done in range(steps):
        ego = env.ego
        start = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(follower.act(ego.x, ego.y, ego.yaw, ego.speed))
        per_step()
        elapsed += time.perf_counter() - start
        if terminated or truncated:
            env.reset(seed=seed + done + 1, options={"route": route})
            follower = PurePursuitFollower(env.route, env.config.ego)
    return elapsed


def run_env_bench(
    preset: str = "Town05Short", routes: int = 4, steps: int = 600, seed: int = 0
) -> EnvBenchResult:
    """Measure; libsumo allows one simulation per process, so both phases share one env."""
    env = CogTFEnv(preset, config={"sensors": {"observations": []}})
    sumo_time = env_time = 0.0
    vehicles = pedestrians = 0.0
    try:
        for route in env.route_ids[:routes]:
            env.reset(seed=seed, options={"route": route})
            sim = env.sim
            start = time.perf_counter()
            for _ in range(steps):
                sim.step()
            sumo_time += time.perf_counter() - start
            vehicles += sim.vehicle_count()
            pedestrians += sim.person_count()

            env_time += timed_drive(env, route, seed, steps, lambda: None)
    finally:
        env.close()
    lane_at = time_lane_at(env)
    count = min(routes, len(env.route_ids))
    total = count * steps
    return EnvBenchResult(
        preset,
        count,
        steps,
        total / sumo_time,
        total / env_time,
        vehicles / count,
        pedestrians / count,
        lane_at,
    )


def time_lane_at(env: CogTFEnv, points: int = 20000, seed: int = 0) -> float:
    """Mean µs per ``network.lane_at`` call over uniform random points of the town's bounds."""
    x0, y0, x1, y1 = env.network.bounds
    xy = np.random.default_rng(seed).uniform([x0, y0], [x1, y1], size=(points, 2)).tolist()
    lane_at = env.network.lane_at
    start = time.perf_counter()
    for x, y in xy:
        lane_at(x, y)
    return (time.perf_counter() - start) / points * 1e6
