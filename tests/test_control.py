"""TransFuser's waypoint PID controller: steering direction, braking, and the standstill rule."""

from __future__ import annotations

import numpy as np

from cogtf_bench.control.waypoint_pid import WaypointController, WaypointControllerConfig

# Four waypoints 0.5 s apart, curving right (ego frame: y left, so right is y < 0), ≈ 4 m/s.
RIGHT = np.array([[2.0, -0.4], [4.0, -1.2], [6.0, -2.4], [8.0, -4.0]])
STOP = np.array([[0.02, 0.0], [0.04, 0.0], [0.06, 0.0], [0.08, 0.0]])


def test_steers_towards_the_aim_point_and_brakes_on_short_waypoints():
    controller = WaypointController()
    steer, throttle, brake = controller.step(RIGHT, speed=2.0)
    assert steer > 0 and throttle > 0 and brake == 0.0  # positive steer turns right (CARLA)
    left = RIGHT * np.array([1.0, -1.0])
    assert WaypointController().step(left, speed=2.0)[0] < 0
    steer, throttle, brake = controller.step(STOP, speed=2.0)
    assert throttle == 0.0 and brake == 1.0


def test_standstill_keeps_the_steering_pid_from_winding_up():
    # Standing at a light for 10 s (200 steps) with waypoints that aim right: steer stays 0 ...
    waiting = WaypointController()
    for _ in range(200):
        steer, _, _ = waiting.step(RIGHT, speed=0.0)
        assert steer == 0.0
    # ... and on moving off, the steer is what a fresh controller gives: no integral built up.
    fresh = WaypointController()
    assert waiting.step(RIGHT, speed=1.0)[0] == fresh.step(RIGHT, speed=1.0)[0]


def test_without_the_rule_the_integral_winds_up():
    # The same wait with the rule switched off: the window mean fills with the aim error.
    config = WaypointControllerConfig(standstill_speed=0.0)
    waiting = WaypointController(config)
    for _ in range(200):
        waiting.step(RIGHT, speed=0.0)
    fresh = WaypointController(config)
    assert waiting.step(RIGHT, speed=1.0)[0] > fresh.step(RIGHT, speed=1.0)[0] + 0.05


def test_rule_applies_only_below_the_threshold():
    controller = WaypointController()
    assert controller.step(RIGHT, speed=0.009)[0] == 0.0
    assert controller.step(RIGHT, speed=0.011)[0] > 0.0
