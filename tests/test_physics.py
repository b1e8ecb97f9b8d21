"""The ego as a rigid body: walls, parked cars and vehicles stop it, what it hits stops, and SUMO's
traffic sees it on every lane its footprint covers (real SUMO, Town05, no background traffic)."""

import math

import numpy as np
import pytest

from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.geometry import boxes_overlap
from cogtf_bench.world.actors import ActorSnapshot
from cogtf_bench.world.contact import SKIN, EgoContact, penetration
from cogtf_bench.world.ego import EgoState

QUIET = {
    "traffic": {"vehicles": 0, "pedestrians": 0},
    "scenarios": False,
    "sensors": {"observations": []},
    # The ego is placed off its route on purpose: no deviation end.
    "criteria": {"deviation_distance_m": 1e6, "deviation_safe_distance_m": 1e6},
}  # fmt: skip


@pytest.fixture
def make_env():
    made = []

    def factory(**criteria):
        config = {**QUIET, "criteria": {**QUIET["criteria"], **criteria}}
        environment = CogTFEnv("Town05Short", config=config)
        made.append(environment)
        environment.reset(seed=0)
        return environment

    yield factory
    for environment in made:
        environment.close()


# ------------------------------------------------------------------------------ geometry only
def test_penetration_depth_and_direction_of_two_boxes():
    depth, ux, uy = penetration((0.0, 0.0, 0.0, 2.0, 1.0), (3.5, 0.0, 0.0, 2.0, 1.0))
    assert depth == pytest.approx(0.5) and (ux, uy) == pytest.approx((-1.0, 0.0))
    assert penetration((0.0, 0.0, 0.0, 2.0, 1.0), (4.5, 0.0, 0.3, 2.0, 1.0))[0] == 0.0


def test_a_move_into_a_wall_is_cut_at_the_contact_and_a_move_away_is_kept():
    wall = np.array([[10.0, 0.0, 0.0, 0.5, 5.0]])  # face at x = 9.5

    def overlapping(box):
        return [0] if boxes_overlap(box, tuple(wall[0])) else []

    contact = EgoContact(2.45, 1.06, overlapping, wall)
    state = EgoState(7.3, 0.0, 0.0, speed=8.0)  # moved 0.4 m from x = 6.9 into the wall
    assert contact.resolve(state, (6.9, 0.0, 0.0), ActorSnapshot.empty(), 0.05)
    assert state.speed == 0.0
    assert 9.5 < state.x + 2.45 <= 9.5 + SKIN + 1e-6  # front bumper at the face, within skin
    # Steering away from the overlap it rests in is not blocked.
    away = EgoState(state.x - 0.1, 0.3, 0.05, speed=1.0)
    assert not contact.resolve(away, (state.x, state.y, state.yaw), ActorSnapshot.empty(), 0.05)
    assert away.speed == 1.0


# ------------------------------------------------------------------------------ in SUMO
def _approach(env, kind):
    """A pose 10 m in front of a layout object of ``kind``, on a lane, facing it, with nothing
    else between; returns (object index, x, y, yaw)."""
    layout, hl, hw = env.layout, 0.5 * env.config.ego.length, 0.5 * env.config.ego.width
    for k in np.flatnonzero(layout.kinds == kind):
        bx, by, byaw, _, bhw = layout.boxes[k]
        for side in (1.0, -1.0):
            nx, ny = -math.sin(byaw) * side, math.cos(byaw) * side
            x, y = bx + nx * (bhw + hl + 10.0), by + ny * (bhw + hl + 10.0)
            yaw = math.atan2(-ny, -nx)
            corridor = ((x + bx + nx * bhw) / 2, (y + by + ny * bhw) / 2, yaw, hl + 5.2, hw + 0.3)
            others = [i for i in layout.overlapping(corridor) if i != k]
            if not others and env.network.lane_at(x, y) >= 0:
                return int(k), x, y, yaw
    raise AssertionError(f"no free approach to a {kind} in Town05")


@pytest.mark.parametrize("kind", ["building", "parked_car"])
def test_driving_at_an_obstacle_stops_the_ego_in_front_of_it(make_env, kind):
    env = make_env(blocked_time_s=3.0)  # the route ends blocked 3 s after the stop
    k, x, y, yaw = _approach(env, kind)
    ego = env.ego
    ego.x, ego.y, ego.yaw, ego.speed = x, y, yaw, 8.0
    events, info, ended = [], {}, False
    for _ in range(200):  # 10 s of throttle: it would be 60 m past the obstacle
        _, _, terminated, truncated, info = env.step([0.0, 0.5, 0.0])
        events += [e["kind"] for e in info["events"]]
        if terminated or truncated:
            ended = True
            break
    depth, _, _ = penetration(env.bicycle.box(ego), tuple(env.layout.boxes[k]))
    assert ego.speed == 0.0
    assert 0.0 < depth <= SKIN + 1e-6  # touching its face, not inside it
    assert events.count("collisions_layout") == 1
    assert ended and "vehicle_blocked" in events
    assert info["route_record"]["status"] == "Failed - Agent got blocked"


def _straight_two_lane_edge(env):
    for lane in env.network.lanes:
        if lane.function == "" and lane.allows_passenger and lane.length > 80:
            lanes = [x for x in env.network.edge_lanes(lane.edge_id) if x.allows_passenger]
            if len(lanes) == 2 and abs(lane.start_yaw - lane.end_yaw) < 0.01:
                return lanes
    raise AssertionError("Town05 has no straight two-lane edge")


def _straddle(env, lanes):
    """The ego standing at 15° across both lanes, 45 m along them."""
    a, b = lanes
    yaw = a.start_yaw
    ahead = 45.0 * np.array([math.cos(yaw), math.sin(yaw)])
    mid = 0.5 * (a.shape[0] + b.shape[0]) + ahead
    ego = env.ego
    ego.x, ego.y, ego.yaw, ego.speed = float(mid[0]), float(mid[1]), yaw + math.radians(15), 0.0
    env.step([0.0, 0.0, 1.0])
    api = env.sim.api
    api.route.add("straddle_route", [a.edge_id])
    for lane in lanes:
        api.vehicle.add(f"follower_{lane.lane_index}", "straddle_route", typeID="car_sedan",
                        departLane=str(lane.lane_index), departPos="0", departSpeed="10")  # fmt: skip
    touched, info = False, {}
    for _ in range(300):  # 15 s: at 10 m/s both reach the ego after about 4 s
        _, _, _, _, info = env.step([0.0, 0.0, 1.0])
        actors = info["privileged"]["actors"]
        box = env.bicycle.box(ego)
        touched |= any(boxes_overlap(box, tuple(b)) for b in actors.boxes)
    return touched, info["privileged"]["actors"]


def test_followers_in_both_lanes_stop_behind_an_ego_standing_across_them(make_env):
    env = make_env()
    touched, actors = _straddle(env, _straight_two_lane_edge(env))
    assert not touched
    assert sorted(actors.ids) == ["follower_1", "follower_2"]
    assert np.all(actors.speeds < 0.1)  # both stopped behind it, neither drove on


def test_without_the_shadow_the_second_lane_drives_into_the_ego(make_env):
    env = make_env()
    # The control: SUMO alone sees the ego on one lane only.
    env.body.occupancy.update = lambda *pose: None
    touched, _ = _straddle(env, _straight_two_lane_edge(env))
    assert touched


def test_a_vehicle_the_ego_runs_into_stops_and_so_does_the_ego(make_env):
    env = make_env()
    lanes = _straight_two_lane_edge(env)
    lane = lanes[0]
    api = env.sim.api
    api.route.add("slow_route", [lane.edge_id])
    api.vehicle.add("slow", "slow_route", typeID="car_sedan", departLane=str(lane.lane_index),
                    departPos="40", departSpeed="2")  # fmt: skip
    api.vehicle.setMaxSpeed("slow", 2.0)
    ego = env.ego
    start = lane.shape[0] + 20.0 * np.array([math.cos(lane.start_yaw), math.sin(lane.start_yaw)])
    ego.x, ego.y, ego.yaw, ego.speed = float(start[0]), float(start[1]), lane.start_yaw, 8.0
    events, speeds = [], []
    for _ in range(120):
        _, _, _, _, info = env.step([0.0, 0.6, 0.0])
        events += [e["kind"] for e in info["events"]]
        actors = info["privileged"]["actors"]
        if "collisions_vehicle" in events:
            speeds.append((ego.speed, float(actors.speeds[actors.ids.index("slow")])))
    assert events.count("collisions_vehicle") == 1
    # Both stand for the hold's 2 s after the hit (then the car drives on, and the ego after it).
    assert len(speeds) > 30 and np.allclose(speeds[:30], 0.0)
    assert any(v > 0.5 for _, v in speeds[45:])
