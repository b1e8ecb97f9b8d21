"""The highway-env environments (cogtf_bench/highway, docs/highway.md): Gymnasium conformance,
route following, collisions, config keys, running without SUMO, and geometry agreement of the
camera and LiDAR with the SUMO backend."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import cogtf_bench  # noqa: F401  (registers the ids)
from cogtf_bench.configuration import ConfigError
from cogtf_bench.episode import drive_route
from cogtf_bench.highway import frames
from cogtf_bench.highway.traffic import ACTOR_HEIGHT, ACTOR_TYPE
from cogtf_bench.leaderboard.criteria import STATUS_TIMED_OUT
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.sensors.camera import Camera, CameraConfig
from cogtf_bench.sensors.lidar import Lidar, LidarConfig
from cogtf_bench.sensors.scene import CAR, StaticScene, dynamic_boxes
from cogtf_bench.world.actors import KIND_VEHICLE, ActorSnapshot

INTERSECTION = "CogTF-HighwayIntersection-v0"
ROUNDABOUT = "CogTF-HighwayRoundabout-v0"
NO_SENSORS = {"sensors": {"observations": []}}
TOWN = Path(__file__).resolve().parents[1] / "envs" / "Town05"


def make(env_id: str, **config):
    return gym.make(env_id, config={**NO_SENSORS, **config}).unwrapped


@pytest.mark.parametrize("env_id", [INTERSECTION, ROUNDABOUT])
def test_check_env_passes(env_id):
    env = gym.make(env_id).unwrapped  # with the camera and LiDAR
    check_env(env, skip_render_check=True)
    observation, info = env.reset(seed=0)
    assert observation["rgb"].shape == (256, 256, 3) and observation["lidar"].shape == (2, 256, 256)
    # The roundabout adds the ego's right of way at its entry (cogtf_bench/highway/roundabout.py).
    extra = {"right_of_way"} if env_id == ROUNDABOUT else set()
    assert set(info["privileged"]) == {"ego", "traffic_light", "actors", "route"} | extra
    assert info["privileged"]["traffic_light"]["state"] == "proceed"
    env.close()


@pytest.mark.parametrize(
    ("env_id", "route", "turn"),
    [
        (INTERSECTION, "west_left", RoadOption.LEFT),
        (ROUNDABOUT, "north_first_exit", RoadOption.RIGHT),
    ],
)
def test_pure_pursuit_completes_a_route(env_id, route, turn):
    env = (
        make(env_id, initial_vehicle_count=0, spawn_probability=0.0)
        if env_id == INTERSECTION
        else make(env_id, spawn_probability=0.0)
    )
    dense = env.dense_route(route)
    assert abs(np.diff(dense.cumulative).max() - 1.0) < 1e-6  # 1 m spacing
    assert turn in set(dense.road_options.tolist())
    result = drive_route(env, route, seed=3)
    record = result.record
    assert record["status"] == "Completed", record
    assert record["scores"]["score_route"] == pytest.approx(100.0)
    assert record["red_light_applicable"] is False and record["infractions"]["red_light"] == []
    assert record["route_id"] == route
    env.close()


def test_route_sets_and_commands():
    env = make(INTERSECTION)
    assert len(env.route_ids) == 12 and env.config.route_set == "highway_intersection"
    options = {r: set(env.dense_route(r).road_options.tolist()) for r in env.route_ids}
    for route_id, found in options.items():
        expected = {
            "left": RoadOption.LEFT,
            "straight": RoadOption.STRAIGHT,
            "right": RoadOption.RIGHT,
        }[route_id.split("_")[1]]
        assert found == {int(RoadOption.LANE_FOLLOW), int(expected)}, route_id
    ring = make(ROUNDABOUT)
    assert len(ring.route_ids) == 12 and ring.config.route_set == "highway_roundabout"
    assert int(RoadOption.LEFT) in ring.dense_route("south_third_exit").road_options
    assert int(RoadOption.STRAIGHT) in ring.dense_route("south_second_exit").road_options


def test_collision_with_a_highway_env_vehicle_is_recorded():
    from highway_env.vehicle.kinematics import Vehicle

    env = make(INTERSECTION, initial_vehicle_count=0, spawn_probability=0.0)
    _, info = env.reset(seed=0, options={"route": "south_straight"})
    ego = info["privileged"]["ego"]
    # A standing highway-env car 15 m ahead on the ego's lane (highway-env frame: y south).
    x, y = ego["x"] + 15.0 * math.cos(ego["yaw"]), ego["y"] + 15.0 * math.sin(ego["yaw"])
    road = env.world.env.road
    car = Vehicle(road, [x, -y], heading=-ego["yaw"], speed=0.0)
    car.route = [car.lane_index]  # highway-env's intersection clears vehicles without a route
    road.vehicles.append(car)
    events = []
    for _ in range(100):
        _, _, terminated, truncated, info = env.step(np.array([0.0, 1.0, 0.0]))
        events += info["events"]
        if terminated or truncated:
            break
    kinds = [e["kind"] for e in events]
    assert "collisions_vehicle" in kinds
    hit = next(e for e in events if e["kind"] == "collisions_vehicle")
    assert hit["other_id"].startswith("hw_") and hit["other_kind"] == "vehicle"
    record = env.current_record()
    assert len(record["infractions"]["collisions_vehicle"]) == 1
    assert record["scores"]["score_penalty"] == pytest.approx(0.6)


def test_highway_env_config_keys_are_honoured():
    env = make(INTERSECTION, initial_vehicle_count=4, spawn_probability=0.0, duration=3.0)
    assert env.world.config["initial_vehicle_count"] == 4
    env.reset(seed=0, options={"route": 0})
    steps, truncated = 0, False
    while not truncated:
        _, _, terminated, truncated, info = env.step(np.array([0.0, 0.0, 1.0]))
        steps += 1
        assert not terminated
    # duration 3 s of elapsed time, 0 at the first step (the leaderboard's TimeOut): 62 steps.
    assert steps == 62 and info["route_record"]["status"] == STATUS_TIMED_OUT
    with pytest.raises(ConfigError, match="no_such_key"):
        make(INTERSECTION, no_such_key=1)
    with pytest.raises(ConfigError, match="belongs to the roundabout"):
        make(INTERSECTION, route_set="highway_roundabout")


def test_same_seed_same_episode():
    def run():
        env = make(ROUNDABOUT)
        env.reset(seed=7, options={"route": "west_second_exit"})
        for _ in range(60):
            _, _, _, _, info = env.step(np.array([0.0, 0.5, 0.0]))
        return info["privileged"]["actors"]

    assert run() == run()


def test_frames_round_trip():
    for yaw in (-2.5, -0.3, 0.0, 1.0, 3.0):
        assert frames.heading_to_yaw(frames.yaw_to_heading(yaw)) == pytest.approx(yaw)
    # Driving north in our frame is driving "up the screen" (y decreasing) in highway-env.
    assert frames.yaw_to_heading(math.pi / 2) == pytest.approx(-math.pi / 2)
    assert frames.to_world(3.0, 4.0) == (3.0, -4.0)


def test_runs_without_sumo_binaries_or_libsumo():
    code = (
        "import sys; sys.modules['libsumo'] = None; sys.modules['sumo'] = None\n"
        "import gymnasium as gym, numpy as np, cogtf_bench\n"
        f"env = gym.make('{ROUNDABOUT}', config={NO_SENSORS!r}).unwrapped\n"
        "env.reset(seed=0)\n"
        "[env.step(np.array([0.0, 0.5, 0.0])) for _ in range(5)]\n"
        "assert 'libsumo' not in sys.modules or sys.modules['libsumo'] is None\n"
        "print('ok')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and "ok" in out.stdout, out.stderr


# ------------------------------------------------------------------------ geometry agreement
def _relative(x, y, yaw, ahead, left):
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * ahead - s * left, y + s * ahead + c * left


@pytest.fixture(scope="module")
def placements():
    """The same relative placement (10 m ahead, 3 m left, 20° turned left, 5.0 x 2.0 m car) in
    both backends: actor boxes and both scenes with the ego's pose."""
    ahead, left, turn, length, width = 10.0, 3.0, math.radians(20.0), 5.0, 2.0
    # highway-env: a real highway-env vehicle placed by hand in ITS frame (y south, clockwise
    # headings): "left" of a driver heading h is the direction (sin h, -cos h) there.
    from highway_env.vehicle.kinematics import Vehicle

    env = make(INTERSECTION, initial_vehicle_count=0, spawn_probability=0.0)
    env.reset(seed=0, options={"route": "east_straight"})
    mirror = env.world.ego
    h = mirror.heading
    px, py = (
        mirror.position
        + ahead * np.array([math.cos(h), math.sin(h)])
        + left * np.array([math.sin(h), -math.cos(h)])
    )
    road = env.world.env.road
    car = Vehicle(road, [px, py], heading=h - turn, speed=0.0)
    car.route = [car.lane_index]
    road.vehicles.append(car)
    hw_ego = env.ego
    hw_actors = env.world.actors(hw_ego.x, hw_ego.y, 60.0)
    assert len(hw_actors) == 1 and hw_actors.types == [ACTOR_TYPE]

    # SUMO backend: the actor snapshot its boundary produces (box centres, world frame) for the
    # same relative pose, on Town05 with the ego somewhere on a road.
    town = StaticScene.for_town(TOWN / "Town05.net.xml", TOWN / "layout.json")
    from cogtf_bench.planning.route_files import load_route_set

    sx, sy, syaw = load_route_set("town05_short")[0].keypoints[0]
    cx, cy = _relative(sx, sy, syaw, ahead, left)
    sumo_actors = ActorSnapshot(["veh0"], [ACTOR_TYPE], np.array([KIND_VEHICLE], np.int8),
                                np.array([[cx, cy, syaw + turn, length / 2, width / 2]]), np.zeros(1),
                                np.array([ACTOR_HEIGHT]))  # fmt: skip
    return {
        "highway": (env.scene, (hw_ego.x, hw_ego.y, hw_ego.yaw), hw_actors),
        "sumo": (town, (sx, sy, syaw), sumo_actors),
    }


def _car_mask(scene, pose, actors):
    camera = Camera(CameraConfig(), scene)
    with_car = camera.render(*pose, dynamic_boxes(actors)).semantic
    without = camera.render(*pose, None).semantic
    return (with_car == CAR) & (without != CAR)


def test_camera_sees_the_car_at_the_same_pixels(placements):
    masks = {name: _car_mask(*placement) for name, placement in placements.items()}
    a, b = masks["highway"], masks["sumo"]
    assert a.sum() > 500
    iou = (a & b).sum() / (a | b).sum()
    assert iou > 0.97, iou
    rows_a, cols_a = np.nonzero(a)
    rows_b, cols_b = np.nonzero(b)
    for u, v in ((rows_a.min(), rows_b.min()), (rows_a.max(), rows_b.max()),
                 (cols_a.min(), cols_b.min()), (cols_a.max(), cols_b.max())):  # fmt: skip
        assert abs(int(u) - int(v)) <= 1


def test_lidar_hits_the_car_in_the_same_bins(placements):
    above = {}
    for name, (scene, pose, actors) in placements.items():
        hist = Lidar(LidarConfig(), scene).histogram(*pose, dynamic_boxes(actors))[1]
        empty = Lidar(LidarConfig(), scene).histogram(*pose, None)[1]
        above[name] = hist > empty  # the car's above-ground returns (the ground may differ)
    a, b = above["highway"], above["sumo"]
    assert a.sum() > 20
    assert (a & b).sum() / (a | b).sum() > 0.9


def test_route_files_export(tmp_path):
    from cogtf_bench.highway.env import write_route_files
    from cogtf_bench.planning.route_files import load_route_set

    paths = write_route_files(tmp_path)
    routes = load_route_set(tmp_path / "highway_intersection.xml")
    assert [p.name for p in paths] == ["highway_intersection.xml", "highway_roundabout.xml"]
    assert [r.id for r in routes] == make(INTERSECTION).route_ids
