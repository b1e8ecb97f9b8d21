"""The ego vehicle: a kinematic bicycle driven by CARLA-style steer/throttle/brake at 20 Hz.

State is kept at the centre of the bounding box (the ego-frame origin, docs/design.md §3), which is
also where the bicycle model's reference point sits: the velocity there has slip angle
``beta = atan(l_r / L * tan(delta))`` to the heading. Dimensions follow CARLA's Lincoln MKZ 2017
(the leaderboard's ego). The model has no lateral tyre slip, so it can be driven off its lane and
into things, but not drifted.

Controls are CARLA's ``VehicleControl``: steer in [-1, 1] with positive steer turning RIGHT (as in
CARLA, so CARLA controllers port unchanged; in our counter-clockwise frame a right turn lowers the
yaw), throttle and brake in [0, 1]. Out-of-range values are clipped, as CARLA clips them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cogtf_bench.configuration import ConfigError


@dataclass(frozen=True)
class EgoVehicleConfig:
    """Physical parameters of the ego (SI units).

    length/width/height: bounding box, m. wheelbase: m; rear_axle_to_centre: distance from the rear
    axle to the box centre, m. max_steer: front-wheel angle at steer = ±1, rad (28.6°: a 5.2 m
    turning radius, a typical sedan's). steer_time_constant: first-order lag of the wheel angle,
    s. max_acceleration: at full throttle from standstill, m/s², falling linearly to zero at
    top_speed (m/s). max_deceleration: at full brake, m/s². rolling_resistance: m/s²;
    drag_coefficient: 1/m (deceleration = c * v²).
    """

    length: float = 4.90
    width: float = 2.12
    height: float = 1.52
    wheelbase: float = 2.85
    rear_axle_to_centre: float = 1.40
    max_steer: float = 0.50
    steer_time_constant: float = 0.10
    max_acceleration: float = 4.0
    top_speed: float = 30.0
    max_deceleration: float = 7.0
    rolling_resistance: float = 0.15
    drag_coefficient: float = 0.0004

    def validate(self) -> None:
        for name in ("length", "width", "height", "wheelbase", "max_steer", "max_acceleration",
                     "top_speed", "max_deceleration"):  # fmt: skip
            if getattr(self, name) <= 0:
                raise ConfigError(f"ego.{name} must be positive, got {getattr(self, name)}")
        if not 0 <= self.rear_axle_to_centre <= self.wheelbase:
            raise ConfigError("ego.rear_axle_to_centre must lie between 0 and the wheelbase")


@dataclass
class EgoState:
    """Pose and motion of the ego: centre (x, y) m, yaw rad, speed m/s, wheel angle rad (CCW)."""

    x: float
    y: float
    yaw: float
    speed: float = 0.0
    steer_angle: float = 0.0
    acceleration: float = 0.0


class KinematicBicycle:
    """Integrates :class:`EgoState` one step at a time (semi-implicit Euler, exact for dt→0)."""

    def __init__(self, config: EgoVehicleConfig | None = None) -> None:
        self.config = config or EgoVehicleConfig()

    def step(
        self, state: EgoState, steer: float, throttle: float, brake: float, dt: float
    ) -> EgoState:
        """Advance ``state`` by ``dt`` seconds under clipped controls; returns the same object."""
        cfg = self.config
        steer = -1.0 if steer < -1.0 else (1.0 if steer > 1.0 else steer)
        throttle = 0.0 if throttle < 0.0 else (1.0 if throttle > 1.0 else throttle)
        brake = 0.0 if brake < 0.0 else (1.0 if brake > 1.0 else brake)

        target_angle = -steer * cfg.max_steer  # wheel angle, CCW-positive; CARLA steer is CW
        blend = dt / (cfg.steer_time_constant + dt)
        state.steer_angle += blend * (target_angle - state.steer_angle)

        v = state.speed
        drive = throttle * cfg.max_acceleration * max(0.0, 1.0 - v / cfg.top_speed)
        resist = brake * cfg.max_deceleration
        if v > 0.0:
            resist += cfg.rolling_resistance + cfg.drag_coefficient * v * v
        acceleration = drive - resist
        new_speed = v + acceleration * dt
        if new_speed < 0.0:  # brakes and friction stop the car; they never reverse it
            new_speed = 0.0
        state.acceleration = (new_speed - v) / dt
        mean_speed = 0.5 * (v + new_speed)

        beta = math.atan(cfg.rear_axle_to_centre / cfg.wheelbase * math.tan(state.steer_angle))
        heading = state.yaw + beta
        state.x += mean_speed * math.cos(heading) * dt
        state.y += mean_speed * math.sin(heading) * dt
        state.yaw += mean_speed * math.cos(beta) * math.tan(state.steer_angle) / cfg.wheelbase * dt
        state.yaw = (state.yaw + math.pi) % (2.0 * math.pi) - math.pi
        state.speed = new_speed
        return state

    def box(self, state: EgoState) -> tuple[float, float, float, float, float]:
        """The ego's oriented bounding box (cx, cy, yaw, half_length, half_width)."""
        return (state.x, state.y, state.yaw, 0.5 * self.config.length, 0.5 * self.config.width)
