"""TransFuser's waypoint PID controller: steering direction, braking, and the standstill rule."""

from __future__ import annotations

import numpy as np

from cogtf_bench.control.creep import CreepConfig, CreepRule, obstacle_ahead
from cogtf_bench.control.waypoint_pid import WaypointController, WaypointControllerConfig
from cogtf_bench.sensors.lidar import bev_histogram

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


# The creep rule (cogtf_bench/control/creep.py): the released TransFuser agent's unblocking.


def _histogram(*points):
    """The BEV histogram of a few ego-frame points (x ahead, y left, z up; metres)."""
    return bev_histogram(np.array(points, dtype=np.float32).reshape(-1, 3))


def test_obstacle_ahead_sees_only_raised_points_in_the_box_before_the_bumper():
    box, half = CreepConfig().box_ahead_m, CreepConfig().box_half_width_m
    assert obstacle_ahead(_histogram((3.5, 0.0, 1.0)), box, half)  # 1 m past the bumper
    assert obstacle_ahead(_histogram((4.9, -0.8, 0.7)), box, half)  # the box's far right corner
    assert not obstacle_ahead(_histogram((3.5, 0.0, 0.2)), box, half)  # ground
    assert not obstacle_ahead(_histogram((3.5, 2.0, 1.0)), box, half)  # beside the lane
    assert not obstacle_ahead(_histogram((6.0, 0.0, 1.0)), box, half)  # beyond the box
    assert not obstacle_ahead(_histogram((1.0, 0.0, 1.0)), box, half)  # inside the ego's length


def test_a_car_stuck_for_55_s_creeps_for_1_s_then_drives_on_its_own():
    rule, stop = CreepRule(), np.array([0.2, 0.0, 1.0])
    clear = _histogram((20.0, 0.0, 1.0))  # something far ahead only
    for _ in range(1100):  # 55 s at 20 Hz standing still: the model's braking is kept
        assert np.array_equal(rule.apply(stop, 0.0, clear), stop)
    creeping = rule.apply(stop, 0.0, clear)
    assert creeping.tolist() == [0.2, 0.4, 0.0] and rule.creeps == 1  # steer kept, throttle 0.4
    for _ in range(19):  # moving now: the creep runs out its 20 steps
        assert rule.apply(stop, 1.0, clear)[1] == 0.4
    assert np.array_equal(rule.apply(stop, 1.0, clear), stop)  # then the model's control again
    assert rule.creeps == 1


def test_a_creep_waits_while_something_is_just_ahead():
    rule, stop = CreepRule(CreepConfig(stuck_steps=10)), np.array([0.0, 0.0, 1.0])
    blocked = _histogram((3.5, 0.0, 1.0))
    for _ in range(30):
        assert rule.apply(stop, 0.0, blocked).tolist() == [0.0, 0.0, 1.0]
    assert rule.apply(stop, 0.0, _histogram((20.0, 0.0, 1.0)))[1] == 0.4  # cleared: it creeps
    rule.reset()
    assert rule.apply(stop, 0.0, None)[1] == 0.0  # a new route starts the count again


def test_the_model_agents_pid_follows_recorded_expert_waypoints_through_a_junction_turn():
    # Real SUMO, Town05 Short route 2 (a 73 m route with an 8 m right turn, the tightest kind):
    # the expert drives it, then ModelAgent's control path (ReplayAgent) drives it on the
    # expert's recorded positions 0.5-2 s ahead, its PID every step (pid_every_step).
    from cogtf_bench.benchmarks.controller_bench import (
        QUIET_TOWN,
        ReplayAgent,
        drive_expert,
        drive_replay,
        turn_errors,
    )
    from cogtf_bench.environments.sumo import CogTFEnv

    env = CogTFEnv("Town05Short", config=QUIET_TOWN)
    try:
        poses, record = drive_expert(env, "2")
        route = env.route
        expert = turn_errors(route, poses)
        replay, replay_record = drive_replay(env, "2", poses)  # the default: PID every step
        repeated, _ = drive_replay(env, "2", poses, pid_every_step=False)  # action repeated
    finally:
        env.close()
    assert record["status"] == replay_record["status"] == "Completed"
    assert len(expert) == 1 and 6.0 <= expert[0].length_m <= 16.0  # one junction turn
    follower = turn_errors(route, replay)[0].peak_m
    tracking = turn_errors(route, replay, reference=poses[:, :2])[0].peak_m
    assert 0.0 < follower <= 1.5 * expert[0].peak_m, (follower, expert[0].peak_m)
    assert 0.0 < tracking <= 1.5 * expert[0].peak_m, (tracking, expert[0].peak_m)
    assert not np.allclose(replay, repeated[: len(replay)])  # the option changes the drive
    # The replay's waypoints are the expert's future in the ego frame: ahead, 0.5 s apart.
    agent = ReplayAgent(poses, pid_every_step=True)
    agent.setup(route)
    x, y, yaw = poses[100]
    agent.run_step({"speed": np.array([4.0])}, {"ego": {"x": x, "y": y, "yaw": yaw}})
    assert agent.last_waypoints.shape == (4, 2) and np.all(np.diff(agent.last_waypoints[:, 0]) > 0)
