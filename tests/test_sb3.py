"""Stable-Baselines3 and Gymnasium's vector API as clients: SB3's env checker with sensors on and
in the low-dimensional configuration, ``gymnasium.make_vec`` with its defaults, and the PPO
example (a few hundred steps on a SubprocVecEnv of 2, then `cogtf-bench evaluate`)."""

import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest

import cogtf_bench  # noqa: F401  (registers the ids)
from cogtf_bench.leaderboard import scoring

env_checker = pytest.importorskip("stable_baselines3.common.env_checker", reason="the rl extra")
REPO = Path(__file__).resolve().parents[1]
LIGHT = {"traffic": {"vehicles": 10, "pedestrians": 5}}
LOW_DIMENSIONAL = {**LIGHT, "sensors": {"observations": []}}


@pytest.mark.parametrize("config", [LIGHT, LOW_DIMENSIONAL], ids=["sensors", "low-dimensional"])
def test_sb3_check_env_passes(config):
    env = gymnasium.make("CogTF-Town05Short-v0", config=config)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            env_checker.check_env(env, warn=True)  # raises on any broken space, reset or step
        assert set(env.observation_space.spaces) >= {"speed", "target_point", "command"}
        # SB3's own advice, not errors: the action box is [-1, 1] x [0, 1] x [0, 1] as CARLA's,
        # and the LiDAR grid is float32 (normalised counts), not an 8-bit image.
        advice = ("symmetric and normalized Box action space", "lidar")
        assert all(any(a in str(w.message) for a in advice) for w in caught), [
            str(w.message) for w in caught
        ]
    finally:
        env.close()


@pytest.mark.slow
def test_make_vec_runs_one_sumo_per_process_and_seeds_reproducibly():
    vector = gymnasium.make_vec("CogTF-Town05Short-v0", num_envs=2, config=LOW_DIMENSIONAL)
    try:
        assert isinstance(vector, gymnasium.vector.AsyncVectorEnv)
        first, _ = vector.reset(seed=0)
        for _ in range(20):
            vector.step(np.tile([0.0, 0.5, 0.0], (2, 1)))
        again, _ = vector.reset(seed=0)
        for key in first:
            np.testing.assert_array_equal(first[key], again[key])
        assert first["speed"].shape == (2, 1) and first["target_point"].shape == (2, 2)
    finally:
        vector.close()


@pytest.mark.slow
def test_the_ppo_example_trains_and_is_evaluated_through_the_agent_interface(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    done = subprocess.run(
        [sys.executable, "examples/sb3_ppo.py", "--timesteps", "512", "--routes", "0",
         "--out", str(tmp_path)],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert "total_timesteps" in done.stdout  # PPO's own progress table
    assert (tmp_path / "ppo.zip").is_file()
    results = scoring.load_results(tmp_path / "ppo__town05_short.json")
    (record,) = results["_checkpoint"]["records"]
    assert record["agent"] == "PPO (Stable-Baselines3, low-dimensional)"
    assert record["route_id"] == "0" and record["status"] != scoring.STATUS_AGENT_CRASHED
    assert record["scores"]["score_route"] > 0  # it moved along the route
    assert json.loads((tmp_path / "ppo__town05_short.json").read_text())["entry_status"]
