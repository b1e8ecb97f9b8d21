"""TransFuser's controller: predicted waypoints → steer, throttle, brake (docs/design.md §7).

Ported from TransFuser (CVPR 2021) ``control_pid`` with its PID gains and 40-sample windows (the
integral term is the window mean, the derivative the last difference). Frames: the waypoints are
in our ego frame (x forward, y left, metres); TransFuser's had y pointing backwards and x right,
so its ``angle`` becomes ``-atan2(aim_y, aim_x)`` here: positive when the aim point is to the
right, and positive steer turns right, as in CARLA.

Standstill rule (the released TransFuser agent): below ``standstill_speed`` (0.01 m/s) the
steering error fed to the turn PID is 0, so its window-mean integral does not wind up while the
car waits at a light, and the steer sent is 0.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class WaypointControllerConfig:
    """Gains (K_P, K_I, K_D) and windows of the two PIDs; speeds in m/s.

    brake_speed: brake when the desired speed is below this (0.1 m/s, docs/design.md §7;
    TransFuser's release used 0.4). brake_ratio: brake when speed / desired speed exceeds this.
    clip_delta: the speed error fed to the speed PID is clipped to [0, clip_delta]. max_throttle:
    throttle cap. standstill_speed: below it the steering error is 0 and the steer 0 (module
    docstring).
    """

    turn_pid: tuple[float, float, float] = (1.25, 0.75, 0.3)
    turn_window: int = 40
    speed_pid: tuple[float, float, float] = (5.0, 0.5, 1.0)
    speed_window: int = 40
    brake_speed: float = 0.1
    brake_ratio: float = 1.1
    clip_delta: float = 0.25
    max_throttle: float = 0.75
    standstill_speed: float = 0.01


class WindowPID:
    """PID whose integral is the mean of the last ``window`` errors (TransFuser's PIDController)."""

    def __init__(self, gains: tuple[float, float, float], window: int) -> None:
        self.kp, self.ki, self.kd = gains
        self._errors: deque[float] = deque([0.0] * window, maxlen=window)

    def step(self, error: float) -> float:
        self._errors.append(error)
        integral = sum(self._errors) / len(self._errors)
        derivative = self._errors[-1] - self._errors[-2] if len(self._errors) >= 2 else 0.0
        return self.kp * error + self.ki * integral + self.kd * derivative


class WaypointController:
    """Turns (4, 2) ego-frame waypoints (0.5 s apart) and the speed into a CARLA control."""

    def __init__(self, config: WaypointControllerConfig | None = None) -> None:
        self.config = config or WaypointControllerConfig()
        self.reset()

    def reset(self) -> None:
        """Forget the PID histories (call at the start of a route)."""
        cfg = self.config
        self.turn = WindowPID(cfg.turn_pid, cfg.turn_window)
        self.speed = WindowPID(cfg.speed_pid, cfg.speed_window)

    def step(self, waypoints: np.ndarray, speed: float) -> tuple[float, float, float]:
        """(steer, throttle, brake) for waypoints (≥ 2, 2) in metres and ``speed`` in m/s."""
        cfg = self.config
        w0, w1 = (
            np.asarray(waypoints[0], dtype=np.float64),
            np.asarray(waypoints[1], dtype=np.float64),
        )
        aim = 0.5 * (w0 + w1)
        angle = -math.degrees(math.atan2(aim[1], aim[0])) / 90.0
        standing = speed < cfg.standstill_speed
        steer = float(np.clip(self.turn.step(0.0 if standing else angle), -1.0, 1.0))
        if standing:
            steer = 0.0
        desired_speed = 2.0 * float(np.linalg.norm(w0 - w1))
        brake = (
            desired_speed < cfg.brake_speed or speed / max(desired_speed, 1e-6) > cfg.brake_ratio
        )
        delta = float(np.clip(desired_speed - speed, 0.0, cfg.clip_delta))
        throttle = float(np.clip(self.speed.step(delta), 0.0, cfg.max_throttle))
        if brake:
            throttle = 0.0
        return steer, throttle, 1.0 if brake else 0.0
