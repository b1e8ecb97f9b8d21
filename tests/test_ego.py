"""The kinematic bicycle: accelerates, brakes, turns the CARLA way round, clips its inputs."""

import math

import pytest

from cogtf_bench.configuration import ConfigError, from_mapping
from cogtf_bench.world.ego import EgoState, EgoVehicleConfig, KinematicBicycle

DT = 0.05


def drive(model, state, steer, throttle, brake, seconds):
    for _ in range(int(round(seconds / DT))):
        model.step(state, steer, throttle, brake, DT)
    return state


def test_full_throttle_accelerates_straight_along_heading():
    model = KinematicBicycle()
    state = drive(model, EgoState(0.0, 0.0, math.pi / 2), 0.0, 1.0, 0.0, 2.0)
    assert 5.0 < state.speed < 8.0  # ~ 4 m/s² falling with speed, minus resistance
    assert abs(state.x) < 1e-9 and state.y > 5.0  # heading +y: moves north only


def test_braking_stops_without_reversing():
    model = KinematicBicycle()
    state = EgoState(0.0, 0.0, 0.0, speed=10.0)
    drive(model, state, 0.0, 0.0, 1.0, 3.0)
    assert state.speed == 0.0
    stopped_x = state.x
    drive(model, state, 0.0, 0.0, 1.0, 1.0)
    assert state.x == stopped_x
    # 10 m/s at about 7 m/s² stops in about 10²/(2·7) ≈ 7 m
    assert 6.0 < stopped_x < 8.5


def test_positive_steer_turns_right_as_in_carla():
    model = KinematicBicycle()
    state = EgoState(0.0, 0.0, 0.0, speed=5.0)
    drive(model, state, 0.5, 0.3, 0.0, 1.0)
    assert state.yaw < -0.1 and state.y < 0.0
    state = EgoState(0.0, 0.0, 0.0, speed=5.0)
    drive(model, state, -0.5, 0.3, 0.0, 1.0)
    assert state.yaw > 0.1 and state.y > 0.0


def test_turning_radius_matches_geometry_at_full_steer():
    config = EgoVehicleConfig()
    model = KinematicBicycle(config)
    state = EgoState(0.0, 0.0, 0.0, speed=3.0, steer_angle=-config.max_steer)
    yaw_rate_expected = 3.0 * math.tan(config.max_steer) / config.wheelbase
    beta = math.atan(config.rear_axle_to_centre / config.wheelbase * math.tan(config.max_steer))
    yaw_rate_expected *= math.cos(beta)
    before = state.yaw
    model.step(state, 1.0, 0.0, 0.0, DT)
    # Resistance slows it slightly within the step: compare to the mean speed's yaw rate.
    assert (before - state.yaw) / DT == pytest.approx(yaw_rate_expected, rel=0.02)


def test_out_of_range_controls_are_clipped():
    a = drive(KinematicBicycle(), EgoState(0.0, 0.0, 0.0), 5.0, 3.0, -1.0, 1.0)
    b = drive(KinematicBicycle(), EgoState(0.0, 0.0, 0.0), 1.0, 1.0, 0.0, 1.0)
    assert (a.x, a.y, a.yaw, a.speed) == (b.x, b.y, b.yaw, b.speed)


def test_config_rejects_bad_values_naming_the_key():
    with pytest.raises(ConfigError, match="wheelbase"):
        from_mapping(EgoVehicleConfig, {"wheelbase": -1.0})
    with pytest.raises(ConfigError, match="wheel_base"):
        from_mapping(EgoVehicleConfig, {"wheel_base": 2.0})
