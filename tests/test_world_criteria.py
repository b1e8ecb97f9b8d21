"""Leaderboard criteria in the real world: SUMO actors, the town layout and signals, measured
through the environment on a straight route across Town05's signalised junction g2_2."""

import math

import numpy as np
import pytest

from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.geometry import world_to_ego
from cogtf_bench.planning.route_files import RouteDefinition, write_routes

LANE_Y = 214.75  # g1_2_g2_2_1 and g2_2_g3_2_1: eastbound, inner of the two lanes
NO_TRAFFIC = {"traffic": {"vehicles": 0, "pedestrians": 0}, "scenarios": False, "warmup": 0.0}


@pytest.fixture
def env(tmp_path):
    route_file = tmp_path / "straight.xml"
    write_routes(
        route_file,
        [RouteDefinition("east", "Town05", [(150.0, LANE_Y, 0.0), (300.0, LANE_Y, 0.0)])],
    )
    environment = CogTFEnv("Town05Short", config={**NO_TRAFFIC, "route_set": str(route_file)})
    yield environment
    environment.close()


def hold(env, action, steps):
    info = None
    for _ in range(steps):
        _, _, terminated, truncated, info = env.step(np.asarray(action, dtype=np.float32))
        if terminated or truncated:
            break
    return info


def set_signals(env, char):
    api = env.sim.api
    state = api.trafficlight.getRedYellowGreenState("g2_2")
    api.trafficlight.setRedYellowGreenState("g2_2", char * len(state))


@pytest.mark.slow
def test_running_a_red_light_counts_once_and_green_not_at_all(env):
    env.reset(seed=0)
    set_signals(env, "r")
    record = drive_route_from_here(env)
    assert len(record["infractions"]["red_light"]) == 1, record["infractions"]
    assert "g2_2" in record["infractions"]["red_light"][0]

    env.reset(seed=0)
    set_signals(env, "G")
    record = drive_route_from_here(env)
    assert record["infractions"]["red_light"] == []


def test_reaching_the_stop_line_on_red_is_one_encounter_and_on_green_none(env):
    env.reset(seed=0)
    set_signals(env, "r")
    record = drive_route_from_here(env)  # the follower runs the red light: one approach
    assert record["meta"]["red_light_encounters"] == 1
    assert len(record["infractions"]["red_light"]) == 1

    env.reset(seed=0)
    set_signals(env, "G")
    record = drive_route_from_here(env)
    assert record["meta"]["red_light_encounters"] == 0


def drive_route_from_here(env):
    from cogtf_bench.control.pure_pursuit import PurePursuitFollower

    follower = PurePursuitFollower(env.route, env.config.ego)
    while True:
        ego = env.ego
        _, _, terminated, truncated, info = env.step(follower.act(ego.x, ego.y, ego.yaw, ego.speed))
        if terminated or truncated:
            return info["route_record"]


def test_privileged_light_ahead_reports_stop_and_distance_to_the_stop_line(env):
    _, info = env.reset(seed=0)
    set_signals(env, "r")
    light = info["privileged"]["traffic_light"]
    assert light["state"] == "proceed" and light["distance"] == math.inf  # stop line 79 m ahead
    while env.ego.x < 205.0:  # drive to 24 m before the stop line at x = 229
        _, _, _, _, info = env.step(np.array([0.0, 0.5, 0.0], np.float32))
    light = info["privileged"]["traffic_light"]
    assert light["state"] == "stop" and light["tls_id"] == "g2_2"
    assert light["distance"] == pytest.approx(229.0 - env.ego.x, abs=1.5)
    set_signals(env, "G")
    _, _, _, _, info = env.step(np.zeros(3, np.float32))
    assert info["privileged"]["traffic_light"]["state"] == "proceed"


def test_a_vehicle_ahead_is_reported_where_it_stands_and_hit_once(env):
    env.reset(seed=0)
    api = env.sim.api
    api.route.add("blocker_route", ["g1_2_g2_2"])
    # Its centre 10 m ahead of the ego's centre: front bumper at 160 + 2.35 (sedan 4.7 m).
    api.vehicle.add("blocker", "blocker_route", typeID="car_sedan", departLane="1",
                    departPos=str(160.0 + 2.35 - 131.0), departSpeed="0")  # fmt: skip
    api.vehicle.setSpeed("blocker", 0.0)
    _, _, _, _, info = env.step(np.zeros(3, np.float32))
    actors = info["privileged"]["actors"]
    i = actors.ids.index("blocker")
    ex, ey = world_to_ego(actors.boxes[i, :2], env.ego.x, env.ego.y, env.ego.yaw)
    assert ex == pytest.approx(10.0, abs=0.05) and ey == pytest.approx(0.0, abs=0.05)

    info = hold(env, [0.0, 0.6, 0.0], 200)  # drives into and through it: one collision
    record = env.current_record()
    assert len(record["infractions"]["collisions_vehicle"]) == 1, record["infractions"]
    assert "blocker" in record["infractions"]["collisions_vehicle"][0]


def test_the_s3_blocker_is_a_static_prop_hit_as_layout(env):
    # CARLA's S3 (DynamicObjectCrossing) hides the walker behind a static.prop actor: a hit is a
    # layout collision (0.65), counted once while the ego pushes against it.
    env.reset(seed=0)
    env.scenarios._add_parked({"x": 175.0, "y": LANE_Y, "yaw": 0.0})
    _, _, _, _, info = env.step(np.zeros(3, np.float32))
    actors = info["privileged"]["actors"]
    assert "scenario_parked1" in actors.ids  # seen, drawn and avoided as the car it looks like
    hold(env, [0.0, 0.6, 0.0], 200)
    record = env.current_record()
    assert record["infractions"]["collisions_vehicle"] == [], record["infractions"]
    assert len(record["infractions"]["collisions_layout"]) == 1, record["infractions"]
    assert "type=static and id=scenario_parked1" in record["infractions"]["collisions_layout"][0]
    assert record["scores"]["score_penalty"] == pytest.approx(0.65)
    assert env.ego.x < 175.0  # it stopped the car


def test_hitting_a_pedestrian_on_the_road(env):
    env.reset(seed=0)
    api = env.sim.api
    api.person.add("walker", "g1_2_g2_2", 20.0)
    api.person.appendWaitingStage("walker", 1000.0)
    for _ in range(120):  # stands on the ego's lane 20 m ahead, held there like a scenario actor
        env.sim.place_person("walker", 170.0, LANE_Y, math.pi / 2)
        hold(env, [0.0, 0.6, 0.0], 1)
    record = env.current_record()
    assert len(record["infractions"]["collisions_pedestrian"]) == 1, record["infractions"]


def test_driving_off_the_road_into_a_building(env):
    env.reset(seed=0)
    layout = env.layout
    buildings = [i for i, kind in enumerate(layout.kinds) if kind == "building"]
    cx, cy, yaw, hl, hw = layout.boxes[
        min(
            buildings,
            key=lambda i: math.hypot(layout.boxes[i, 0] - 180, layout.boxes[i, 1] - LANE_Y),
        )
    ]
    # Start 8 m from the building's centre outside its footprint, facing it.
    heading = math.atan2(cy - LANE_Y, cx - 180.0)
    env.ego.x, env.ego.y, env.ego.yaw = (
        cx - (max(hl, hw) + 6.0) * math.cos(heading),
        cy - (max(hl, hw) + 6.0) * math.sin(heading),
        heading,
    )
    hold(env, [0.0, 0.5, 0.0], 80)
    record = env.current_record()
    assert len(record["infractions"]["collisions_layout"]) >= 1, record["infractions"]
    assert "building" in record["infractions"]["collisions_layout"][0]


def test_moving_onto_the_opposite_lane_counts_as_outside_route_lanes(env):
    # From the eastbound route lane straight onto the westbound lane g2_2_g1_2_1 (y = 225.25):
    # the lane direction jumps by 180 deg, the leaderboard's wrong-lane toggle switches on.
    env.reset(seed=0)
    hold(env, [0.0, 0.5, 0.0], 10)
    env.ego.y = 225.25
    hold(env, [0.0, 0.5, 0.0], 110)
    record = env.current_record()
    assert record["meta"]["outside_route_lanes_percentage"] > 50.0
    assert len(record["infractions"]["outside_route_lanes"]) == 1


def test_outside_means_more_than_half_a_lane_plus_1_3_m_from_a_driving_lane(env):
    # Lane g1_2_g2_2_1: centre y = 214.75, 3.5 m wide, south border 213.0 (then the sidewalk).
    assert not env.route_map.lane_position(170.0, 214.75 - 1.75 - 1.25).outside  # 3.00 m
    assert env.route_map.lane_position(170.0, 214.75 - 1.75 - 1.35).outside  # 3.10 m
    # Driving with the centre 1 m beyond the lane border (on the sidewalk): not outside.
    env.reset(seed=0)
    env.ego.y = 212.0
    hold(env, [0.0, 0.5, 0.0], 60)
    assert env.current_record()["infractions"]["outside_route_lanes"] == []


def creep(env, speed, until_front_x, signal_hook=None):
    """Follow the route at about ``speed`` m/s until the front bumper passes ``until_front_x``."""
    from cogtf_bench.control.pure_pursuit import PurePursuitFollower

    follower = PurePursuitFollower(env.route, env.config.ego)
    half = 0.5 * env.config.ego.length
    while env.ego.x + half < until_front_x:
        ego = env.ego
        steer = follower.act(ego.x, ego.y, ego.yaw, ego.speed)[0]
        throttle = 0.4 if ego.speed < speed else 0.0
        _, _, terminated, truncated, info = env.step(np.array([steer, throttle, 0.0]))
        assert not (terminated or truncated)
        if signal_hook:
            signal_hook(env.ego.x + half)


def test_front_crosses_on_yellow_tail_on_red_counts(env):
    # The leaderboard judges the tail (-0.8 to -(extent + 1 m) behind the centre): the front
    # passes the stop line (x = 229) on yellow, the light turns red 0.5 s later while the tail
    # is still short of the line -> counted.
    env.reset(seed=0)
    set_signals(env, "y")
    creep(env, 5.0, 229.0)
    hold(env, [0.0, 0.3, 0.0], 10)  # 0.5 s
    assert env.ego.x - 0.8 * 2.45 < 229.0  # the tail has not reached the line yet
    set_signals(env, "r")
    record = drive_route_from_here(env)
    assert len(record["infractions"]["red_light"]) == 1, record["infractions"]
    assert "g2_2:g1_2_g2_2" in record["infractions"]["red_light"][0]


def test_creeping_1_m_past_the_line_on_red_then_leaving_on_green_is_not_counted(env):
    env.reset(seed=0)
    set_signals(env, "r")
    creep(env, 6.0, 215.0)
    creep(env, 1.0, 230.0)  # the front bumper 1 m past the stop line, on red
    hold(env, [0.0, 0.0, 1.0], 40)
    assert env.ego.speed == 0.0 and env.ego.x + 2.45 >= 230.0
    set_signals(env, "G")
    record = drive_route_from_here(env)
    assert record["infractions"]["red_light"] == [], record["infractions"]


def test_leaving_the_route_by_30_m_ends_it_as_a_deviation(env):
    env.reset(seed=0)
    env.ego.yaw = math.pi  # back west along the road: north, a building stops the car
    info = hold(env, [0.0, 1.0, 0.0], 400)
    assert info["route_record"]["status"] == "Failed - Agent deviated from the route"
    assert info["route_record"]["infractions"]["route_dev"]


@pytest.mark.slow
def test_standing_still_times_out_after_0_8_s_per_metre_plus_5_s(env):
    env.reset(seed=0)
    info = hold(env, [0.0, 0.0, 1.0], 10_000)
    record = info["route_record"]
    assert record["status"] == "Failed - Agent timed out"
    # int(0.8 s/m * dense length + 5 s) of elapsed time, 0 at the first step (t = 0.05): the
    # route ends at the first step beyond it.
    timeout = int(0.8 * env.route.length + 5.0)
    assert env.criteria.timeout_s == timeout
    assert record["meta"]["duration_game"] == pytest.approx(timeout + 0.1, abs=0.01)


@pytest.mark.slow
def test_standing_still_for_180_s_is_blocked(tmp_path):
    route_file = tmp_path / "straight.xml"
    write_routes(
        route_file,
        [RouteDefinition("east", "Town05", [(150.0, LANE_Y, 0.0), (300.0, LANE_Y, 0.0)])],
    )
    env = CogTFEnv("Town05Short", config={**NO_TRAFFIC, "route_set": str(route_file),
                                          "criteria": {"seconds_per_metre": 5.0}})  # fmt: skip
    try:
        env.reset(seed=0)
        info = hold(env, [0.0, 0.0, 1.0], 10_000)
        assert info["route_record"]["status"] == "Failed - Agent got blocked"
        assert info["time"] == pytest.approx(180.0, abs=0.2)
    finally:
        env.close()


@pytest.mark.slow
def test_completing_the_straight_route_on_green_scores_100(env):
    env.reset(seed=0)
    set_signals(env, "G")
    record = drive_route_from_here(env)
    assert record["status"] == "Completed"
    assert record["scores"]["score_composed"] == pytest.approx(100.0), record["infractions"]
