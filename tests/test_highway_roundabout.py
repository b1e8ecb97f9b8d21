"""Right of way at the highway-env roundabout (cogtf_bench/highway/roundabout.py): entering cars
yield to the ring (the ego included), followers see leaders across lane segments, nobody
reverses, and the ring does not lock at the preset's spawn rate. Real highway-env vehicles."""

from __future__ import annotations

import numpy as np
import pytest
from highway_env.vehicle.behavior import IDMVehicle

from cogtf_bench.highway import traffic
from cogtf_bench.highway.frames import heading_to_yaw, to_world
from cogtf_bench.highway.roundabout import YIELD_STATION

EGO_LENGTH, EGO_WIDTH = 4.9, 2.12
FAR = (500.0, 500.0, 0.0)  # world pose far off the map: the ego out of the way


def _world(rules: bool = True) -> traffic.HighwayWorld:
    world = traffic.HighwayWorld("roundabout", {}, EGO_LENGTH, EGO_WIDTH)
    world.start(0, *FAR)
    if not rules:
        world.rules = None  # highway-env's own roundabout: the control
    world.env.road.vehicles = [world.ego]
    return world


def _car(world, lane, s, speed, goal) -> IDMVehicle:
    car = IDMVehicle.make_on_lane(world.env.road, lane, s, speed=speed)
    car.plan_route_to(goal)
    car.target_speed = speed
    world.env.road.vehicles.append(car)
    return car


def _merges(rules: bool) -> tuple[int, list[float]]:
    """Crashes over 15 timings of a car entering from the east while another circulates towards
    the same merge, and how far (m) the entering car's front stopped before its yield line."""
    crashes, stopped_before = 0, []
    for entering_at in (100.0, 105.0, 110.0, 115.0, 120.0):
        for ring_at in (0.0, 5.0, 10.0):
            world = _world(rules)
            entering = _car(world, ("eer", "ees", 0), entering_at, 8.0, "wxr")
            circulating = _car(world, ("se", "ex", 1), ring_at, 8.0, "nxr")
            slowest = np.inf
            for _ in range(160):  # 8 s: both reach the merge by then
                world.step(0.05, 0.0)
                if entering.lane_index[:2] == ("ees", "ee"):
                    s = world.network.get_lane(entering.lane_index).local_coordinates(
                        entering.position
                    )[0]
                    if entering.speed < 0.1:
                        slowest = min(slowest, YIELD_STATION - (s + entering.LENGTH / 2))
            crashes += entering.crashed or circulating.crashed
            if np.isfinite(slowest):
                stopped_before.append(float(slowest))
    return crashes, stopped_before


@pytest.mark.slow
def test_an_entering_car_stops_at_its_line_for_a_ring_car():
    crashes, stopped = _merges(rules=True)
    assert crashes == 0
    # Some timings made it wait, with its front at the line (not in the ring).
    assert stopped and all(-2.5 <= d <= 3.0 for d in stopped), stopped
    # The control: highway-env's roundabout lets them drive into each other.
    control, _ = _merges(rules=False)
    assert control >= 3


def _ring_pose(world, lane, s):
    lane_geometry = world.network.get_lane(lane)
    x, y = to_world(*lane_geometry.position(s, 0.0))
    return x, y, heading_to_yaw(lane_geometry.heading_at(s))


def _ego_merges(rules: bool) -> int:
    """Crashes over 6 timings of a car entering from the east while the ego, driven along the
    ring's outer lane at 8 m/s, passes the entry."""
    lanes = [("se", "ex", 1), ("ex", "ee", 1), ("ee", "nx", 1), ("nx", "ne", 1), ("ne", "wx", 1)]
    crashes = 0
    for entering_at, ego_at in ((110.0, 0.0), (115.0, 0.0), (115.0, 4.0), (120.0, 4.0),
                                (120.0, 8.0), (110.0, 4.0)):  # fmt: skip
        world = _world(rules)
        entering = _car(world, ("eer", "ees", 0), entering_at, 8.0, "wxr")
        station = ego_at
        for _ in range(160):
            remaining, k = station, 0
            while remaining > world.network.get_lane(lanes[k]).length:
                remaining -= world.network.get_lane(lanes[k]).length
                k += 1
            world.ego.set_pose(*_ring_pose(world, lanes[k], remaining), 8.0)
            world.step(0.05, 0.0)
            station += 8.0 * 0.05
        crashes += entering.crashed
    return crashes


def test_an_entering_car_yields_to_the_ego_on_the_ring():
    """The ego counts as a ring vehicle (its mirrored lane is the ring's)."""
    assert _ego_merges(rules=True) == 0
    assert _ego_merges(rules=False) >= 3  # the control: cars drive into the ego


@pytest.mark.parametrize("rules", [True, False])
def test_a_follower_sees_the_ego_across_a_lane_segment_boundary(rules):
    """The ego stands 8 m into ring segment ee-nx; a car 15 m behind it on segment ex-ee (the
    previous one) stops behind it instead of driving into it."""
    world = _world(rules)
    world.ego.set_pose(*_ring_pose(world, ("ee", "nx", 1), 8.0), 0.0)
    follower = _car(world, ("ex", "ee", 1), 5.0, 8.0, "wxr")
    for _ in range(200):
        world.ego.set_pose(*_ring_pose(world, ("ee", "nx", 1), 8.0), 0.0)
        world.step(0.05, 0.0)
    assert follower.crashed is (not rules)
    if rules:
        assert follower.speed == pytest.approx(0.0, abs=0.05)


def test_no_background_car_reverses():
    """A car placed 3 m behind a standing one: IDM asks for a hard negative acceleration, which
    highway-env integrates into a negative speed (backwards); here it stands."""
    speeds = {}
    for rules in (True, False):
        world = _world(rules)
        _car(world, ("eer", "ees", 0), 60.0, 0.0, "wxr").target_speed = 0.0
        follower = _car(world, ("eer", "ees", 0), 55.5, 0.0, "wxr")
        lowest = 0.0
        for _ in range(40):
            world.step(0.05, 0.0)
            lowest = min(lowest, float(follower.speed))
        speeds[rules] = lowest
    assert speeds[True] >= 0.0
    assert speeds[False] < -0.1  # the control reverses


@pytest.mark.slow
def test_the_ring_does_not_lock_at_the_preset_spawn_rate():
    """Two minutes of the preset's traffic (a spawn try per second at 0.3, random entries and
    exits), ego out of the way: no crash, vehicles keep leaving, few stand at the end. Seed 1
    gave 13 crashed cars and 17 of 23 standing with highway-env's own roundabout."""
    world = traffic.HighwayWorld("roundabout", {}, EGO_LENGTH, EGO_WIDTH)
    world.start(1, *FAR)
    crashed, left = set(), set()
    for _ in range(int(120 / 0.05)):
        world.step(0.05, 0.3)
        for v in world.env.road.vehicles:
            if v is world.ego:
                continue
            if v.crashed:
                crashed.add(id(v))
            if v.lane_index[1].endswith("xr"):  # on an exit road
                left.add(id(v))
    others = [v for v in world.env.road.vehicles if v is not world.ego]
    standing = sum(1 for v in others if v.speed < 0.5)
    assert not crashed
    assert len(left) >= 20
    assert standing <= max(3, len(others) // 3), (standing, len(others))


def test_the_ego_is_told_to_yield_at_its_entry():
    """The environment's right-of-way duty for the ego (privileged ``right_of_way``): wait at
    the yield line while a ring car comes, go when the ring is clear."""
    world = _world()
    world.ego.set_pose(*_ring_pose(world, ("eer", "ees", 0), 115.0), 0.0)
    assert world.rules.ego_yield(world.ego, world.env.road.vehicles) is None  # ring clear
    ring_car = _car(world, ("se", "ex", 1), 5.0, 8.0, "wxr")
    world.step(0.05, 0.0)
    duty = world.rules.ego_yield(world.ego, world.env.road.vehicles)
    assert duty is not None and duty[1] is ring_car
    lane_left = world.network.get_lane(("eer", "ees", 0)).length - 115.0
    assert duty[0] == pytest.approx(lane_left + YIELD_STATION - EGO_LENGTH / 2, abs=0.5)


@pytest.mark.slow
def test_the_expert_waits_for_the_ring_at_its_entry():
    """south_first_exit, seed 2 (traced): a ring car at 15.7 m/s; without the right-of-way duty
    the expert entered in front of it and was hit."""
    import gymnasium as gym

    from cogtf_bench.episode import EpisodeHook, run_episode
    from cogtf_bench.expert.agent import ExpertAgent

    class DropDuty(EpisodeHook):
        def before_step(self, step, observation, info):
            info["privileged"].pop("right_of_way", None)

    records = {}
    for duty in (True, False):
        env = gym.make(
            "CogTF-HighwayRoundabout-v0", config={"sensors": {"observations": []}}
        ).unwrapped
        agent = ExpertAgent(None, env.config.ego)
        hooks = [] if duty else [DropDuty()]
        records[duty] = run_episode(
            env, agent, "south_first_exit", 2, hooks=hooks, max_seconds=None if duty else 30.0
        ).record
        env.close()
    assert records[True]["infractions"]["collisions_vehicle"] == []
    assert records[True]["status"] == "Completed"
    assert records[False]["infractions"]["collisions_vehicle"]  # the control is hit


def test_roundabout_traffic_does_not_inherit_the_intersections_idm_parameters():
    """highway-env's intersection sets IDM parameters on the vehicle class for the whole process
    at each reset; a roundabout started after it drives with highway-env's own values again."""
    intersection = traffic.HighwayWorld("intersection", {}, EGO_LENGTH, EGO_WIDTH)
    intersection.start(0, *FAR)
    assert IDMVehicle.DISTANCE_WANTED == 7  # what highway-env did
    _world()
    assert IDMVehicle.DISTANCE_WANTED == 5.0 + IDMVehicle.LENGTH
    assert (IDMVehicle.COMFORT_ACC_MAX, IDMVehicle.COMFORT_ACC_MIN) == (3.0, -5.0)
