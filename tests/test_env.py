"""The Gymnasium environments with real SUMO: registration, episodes, scoring, bad input.

libsumo allows one simulation per process, so every test closes its environment, and the
tests that need several simulations at once (check_env, AsyncVectorEnv) run in subprocesses.
"""

import math
import subprocess
import sys

import gymnasium
import numpy as np
import pytest

import cogtf_bench
from cogtf_bench.configuration import ConfigError
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.episode import drive_route
from cogtf_bench.leaderboard import scoring
from cogtf_bench.world.simulation import SumoSimulation
from cogtf_bench.world.sumo_install import SumoNotFoundError

QUIET_TRAFFIC = {"traffic": {"vehicles": 0, "pedestrians": 0}, "scenarios": False}


@pytest.fixture
def make_env():
    made = []

    def factory(preset="Town05Short", config=None):
        env = CogTFEnv(preset, config=config)
        made.append(env)
        return env

    yield factory
    for env in made:
        env.close()


def test_every_preset_is_registered_on_import():
    assert "CogTF-Town05Short-v0" in cogtf_bench.ENV_IDS
    assert "CogTF-Town05Long-v0" in cogtf_bench.ENV_IDS
    for town in ("Town01", "Town02", "Town03", "Town04", "Town06", "Town07", "Town10"):
        assert f"CogTF-{town}-v0" in gymnasium.registry


def test_make_with_module_prefix_and_random_steps():
    env = gymnasium.make("cogtf_bench:CogTF-Town05Short-v0")
    try:
        obs, info = env.reset(seed=3)
        assert env.observation_space.contains(obs)
        assert set(info["privileged"]) >= {"ego", "traffic_light", "actors", "route"}
        env.action_space.seed(3)
        for _ in range(500):
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            assert env.observation_space.contains(obs)
            assert math.isfinite(reward)
            if terminated or truncated:
                assert "route_record" in info
                obs, info = env.reset()
    finally:
        env.close()


def test_pure_pursuit_completes_a_short_route_and_the_record_follows_the_formula(make_env):
    env = make_env()
    result = drive_route(env, env.route_ids[0], seed=0)
    record = result.record
    assert record["status"] == "Completed", record
    assert record["scores"]["score_route"] == 100.0
    counts = {key: len(record["infractions"][key]) for key in scoring.INFRACTION_KEYS}
    outside = record["meta"]["outside_route_lanes_percentage"]
    penalty = (
        0.5 ** counts["collisions_pedestrian"]
        * 0.6 ** counts["collisions_vehicle"]
        * 0.65 ** counts["collisions_layout"]
        * 0.7 ** counts["red_light"]
        * 0.8 ** counts["stop_infraction"]
        * (1 - outside / 100)
    )
    assert record["scores"]["score_penalty"] == pytest.approx(penalty)
    assert record["scores"]["score_composed"] == pytest.approx(100.0 * penalty)
    assert 60.0 < record["meta"]["route_length"] < 160.0


def test_same_seed_and_actions_give_identical_trajectories(make_env):
    env = make_env()
    rng = np.random.default_rng(0)
    actions = [np.array([rng.uniform(-0.2, 0.2), 0.6, 0.0], dtype=np.float32) for _ in range(150)]

    def rollout():
        obs, info = env.reset(seed=11, options={"route": 2})
        trace = []
        for action in actions:
            obs, reward, terminated, truncated, info = env.step(action)
            ego = info["privileged"]["ego"]
            actors = info["privileged"]["actors"]
            trace.append((ego["x"], ego["y"], ego["yaw"], reward, tuple(actors.ids),
                          actors.boxes.round(6).tobytes()))  # fmt: skip
            if terminated or truncated:
                break
        return trace

    assert rollout() == rollout()


def test_reset_picks_routes_in_order_or_by_id(make_env):
    env = make_env(config=QUIET_TRAFFIC)
    ids = env.route_ids
    _, info = env.reset(seed=0)
    assert info["route_id"] == ids[0]
    _, info = env.reset()
    assert info["route_id"] == ids[1]
    _, info = env.reset(options={"route": ids[5]})
    assert info["route_id"] == ids[5]
    _, info = env.reset(options={"route": 7})
    assert info["route_id"] == ids[7]
    _, info = env.reset()
    assert info["route_id"] == ids[2]
    _, info = env.reset(seed=4)  # a new seed restarts the order
    assert info["route_id"] == ids[0]


def test_unknown_route_and_town_name_the_valid_ones(make_env):
    env = make_env(config=QUIET_TRAFFIC)
    with pytest.raises(ValueError, match="valid ids: .*" + env.route_ids[0]):
        env.reset(options={"route": "no-such-route"})
    with pytest.raises(ConfigError, match="available towns: .*Town05"):
        CogTFEnv(config={"town": "Town99"})
    with pytest.raises(ConfigError, match="unknown key.*'trafic'"):
        CogTFEnv("Town05Short", config={"trafic": {}})


def test_bad_actions_raise_value_errors_that_say_why(make_env):
    env = make_env(config=QUIET_TRAFFIC)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="throttle"):
        env.step(np.array([0.0, np.nan, 0.0]))
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        env.step(np.zeros(2))
    # Out-of-range values are clipped like CARLA's VehicleControl.
    _, _, _, _, clipped = env.step(np.array([0.0, 5.0, -3.0]))
    assert clipped["privileged"]["ego"]["speed"] > 0.0


def test_simulator_error_mid_episode_ends_it_and_reset_recovers(make_env):
    env = make_env(config=QUIET_TRAFFIC)
    env.reset(seed=0)
    env.step(np.array([0.0, 0.5, 0.0]))
    env.sim.api.close()  # SUMO dies under the environment
    _, reward, terminated, truncated, info = env.step(np.array([0.0, 0.5, 0.0]))
    assert truncated and not terminated
    assert "error" in info and info["route_record"]["status"] == "Failed - Simulation crashed"
    assert info["route_record"]["scores"]["score_composed"] == 0.0
    obs, info = env.reset(seed=0)
    obs, *_ = env.step(np.array([0.0, 0.5, 0.0]))
    assert obs["speed"][0] > 0.0


def test_second_libsumo_simulation_in_one_process_is_refused(make_env):
    env = make_env(config=QUIET_TRAFFIC)
    env.reset(seed=0)
    other = SumoSimulation(env.config.net_path)
    with pytest.raises(RuntimeError, match="one simulation per process"):
        other.start(0)


def test_missing_sumo_binaries_name_the_package(monkeypatch, tmp_path):
    from cogtf_bench.world import sumo_install

    sumo_install.sumo_home.cache_clear()
    monkeypatch.setitem(sys.modules, "sumo", None)  # as if eclipse-sumo were not installed
    monkeypatch.delenv("SUMO_HOME", raising=False)
    try:
        with pytest.raises(SumoNotFoundError, match="pip install eclipse-sumo"):
            sumo_install.sumo_binary("sumo")
    finally:
        sumo_install.sumo_home.cache_clear()


def test_gymnasium_env_checker_passes():
    code = (
        "import gymnasium, cogtf_bench\n"
        "from gymnasium.utils.env_checker import check_env\n"
        "env = gymnasium.make('CogTF-Town05Short-v0').unwrapped\n"
        "check_env(env, skip_render_check=True)\n"
        "env.close()\n"
        "print('CHECK_ENV_OK')\n"
    )
    result = subprocess.run([sys.executable, "-W", "error::UserWarning", "-c", code],
                            capture_output=True, text=True, timeout=300)  # fmt: skip
    assert "CHECK_ENV_OK" in result.stdout, result.stderr[-3000:]


@pytest.mark.slow
def test_async_vector_env_with_two_workers():
    code = (
        "import functools, gymnasium, numpy as np\n"
        "make = functools.partial(gymnasium.make, 'cogtf_bench:CogTF-Town05Short-v0',\n"
        "                         config={'traffic': {'vehicles': 20, 'pedestrians': 10}})\n"
        "envs = gymnasium.vector.AsyncVectorEnv([make, make], context='spawn')\n"
        "obs, info = envs.reset(seed=[1, 2])\n"
        "for _ in range(40):\n"
        "    obs, r, term, trunc, info = envs.step(np.tile([0.0, 0.6, 0.0], (2, 1)))\n"
        "envs.close()\n"
        "print('VECTOR_OK', obs['speed'].ravel())\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True,
                            text=True, timeout=300)  # fmt: skip
    assert "VECTOR_OK" in result.stdout, result.stderr[-3000:]
    speeds = [float(v) for v in result.stdout.split("[")[-1].strip(" ]\n").split()]
    assert len(speeds) == 2 and all(v > 0.5 for v in speeds)


def test_cli_lists_environments():
    result = subprocess.run([sys.executable, "-m", "cogtf_bench.cli", "envs"], capture_output=True,
                            text=True, timeout=120)  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert "CogTF-Town05Short-v0" in result.stdout and "town05_short" in result.stdout


def test_sensor_observations_labels_and_weather(make_env):
    env = make_env(config={"traffic": {"vehicles": 20, "pedestrians": 10},
                           "sensors": {"labels": ["semantic", "traffic_light_boxes"], "weather": "random"}})  # fmt: skip
    obs, info = env.reset(seed=5)
    assert obs["rgb"].shape == (256, 256, 3) and obs["rgb"].dtype == np.uint8
    assert obs["lidar"].shape == (2, 256, 256) and obs["lidar"].dtype == np.float32
    assert obs["lidar"].min() >= 0.0 and obs["lidar"].max() <= 1.0
    assert info["privileged"]["semantic"].shape == (256, 256)
    assert isinstance(info["privileged"]["traffic_light_boxes"], list)
    from cogtf_bench.sensors.weather import TRAINING_WEATHERS

    assert info["weather"] in TRAINING_WEATHERS
    _, info = env.reset(seed=5, options={"weather": "ClearNoon"})
    assert info["weather"] == "ClearNoon"
    # Road below the horizon, sky above (Cityscapes ids 0 and 10).
    semantic = info["privileged"]["semantic"]
    assert (semantic[-20:, 100:156] == 0).mean() > 0.8 and (semantic[:10] == 10).mean() > 0.5
    again = env.render_sensors(("rgb",))["rgb"]
    assert np.array_equal(again, env._last_observation["rgb"])  # cached within the step


def test_rgb_array_render_is_a_composite(make_env):
    env = CogTFEnv("Town05Short", config=QUIET_TRAFFIC, render_mode="rgb_array")
    try:
        env.reset(seed=0)
        frame = env.render()
        assert frame.shape == (256, 768, 3) and frame.dtype == np.uint8
    finally:
        env.close()


@pytest.mark.slow
def test_video_command_writes_an_mp4(tmp_path):
    out = tmp_path / "episode.mp4"
    result = subprocess.run(
        [sys.executable, "-m", "cogtf_bench.cli", "video", "--out", str(out), "--route", "3",
         "--max-seconds", "2", "--agent", "pure_pursuit"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr[-2000:]
    assert out.is_file() and out.stat().st_size > 10_000
    import cv2

    capture = cv2.VideoCapture(str(out))
    assert int(capture.get(cv2.CAP_PROP_FRAME_COUNT)) >= 30
