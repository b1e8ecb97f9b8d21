"""A pure-pursuit route follower: the simplest driver that should complete an empty route.

It reads the ego pose from ``info["privileged"]`` (so it is a privileged baseline, used by tests
and ``cogtf-bench bench env``, not a benchmark agent) and ignores traffic and lights.
"""

from __future__ import annotations

import math

import numpy as np

from cogtf_bench.driving.agent import Agent
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.world.ego import EgoVehicleConfig


class PurePursuitFollower:
    """Steers towards the route point ``lookahead`` metres ahead; P-control on speed (m/s)."""

    def __init__(
        self,
        route: DenseRoute,
        ego: EgoVehicleConfig,
        target_speed: float = 6.0,
        lookahead: float = 6.0,
        speed_gain: float = 0.5,
    ) -> None:
        self.route = route
        self.ego = ego
        self.target_speed = target_speed
        self.lookahead = lookahead
        self.speed_gain = speed_gain
        self._index = 0

    def act(self, x: float, y: float, yaw: float, speed: float) -> tuple[float, float, float]:
        """(steer, throttle, brake) for the ego at (x, y) m, heading yaw rad, speed m/s."""
        route = self.route
        self._index = route.locate(x, y, start=self._index)
        target_s = route.cumulative[self._index] + self.lookahead
        ahead = min(int(route.cumulative.searchsorted(target_s)), len(route) - 1)
        tx, ty = route.points[ahead]
        dx, dy = tx - x, ty - y
        alpha = math.atan2(dy, dx) - yaw
        alpha = (alpha + math.pi) % (2 * math.pi) - math.pi
        distance = max(math.hypot(dx, dy), 1e-3)
        wheel_angle = math.atan2(2.0 * self.ego.wheelbase * math.sin(alpha), distance)
        steer = -wheel_angle / self.ego.max_steer  # CARLA convention: positive steer turns right
        # Slow down for curvature so the kinematic model can follow the turn.
        desired = self.target_speed if abs(alpha) < 0.25 else min(self.target_speed, 4.0)
        if self._index >= len(route) - 3:
            desired = 2.0
        error = desired - speed
        throttle = max(0.0, min(0.75, self.speed_gain * error + 0.2)) if error > 0 else 0.0
        brake = max(0.0, min(1.0, -self.speed_gain * error)) if error < -0.5 else 0.0
        return max(-1.0, min(1.0, steer)), throttle, brake


class PurePursuitAgent(Agent):
    """:class:`PurePursuitFollower` as an :class:`~cogtf_bench.driving.agent.Agent` (privileged)."""

    sensors = ("speed",)
    privileged = True

    def __init__(self, ego: EgoVehicleConfig | None = None, target_speed: float = 6.0) -> None:
        self.ego = ego or EgoVehicleConfig()
        self.target_speed = target_speed
        self.follower: PurePursuitFollower | None = None

    def setup(self, route: DenseRoute) -> None:
        self.follower = PurePursuitFollower(route, self.ego, self.target_speed)

    def run_step(self, observation, privileged=None) -> np.ndarray:
        ego = privileged["ego"]
        return np.array(self.follower.act(ego["x"], ego["y"], ego["yaw"], ego["speed"]))
