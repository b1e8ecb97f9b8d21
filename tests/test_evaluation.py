"""The leaderboard runner with real SUMO: results files, resume, crashes, what agents see."""

import json
import sys
import textwrap

import pytest

from cogtf_bench.evaluation import runner
from cogtf_bench.leaderboard import scoring

QUIET = {"traffic": {"vehicles": 10, "pedestrians": 5}}

AGENTS = '''
import numpy as np
from cogtf_bench.driving.agent import Agent


class PeekingAgent(Agent):
    """Drives straight on and records what it was given."""

    sensors = ("speed", "target_point")
    seen = []

    def run_step(self, observation, privileged=None):
        PeekingAgent.seen.append((sorted(observation), privileged))
        return np.array([0.0, 0.3, 0.0])


class BrokenAgent(Agent):
    sensors = ("speed",)

    def __init__(self):
        raise RuntimeError("no weights here")

    def run_step(self, observation, privileged=None):
        return np.zeros(3)


class CrashingAgent(Agent):
    sensors = ("speed",)

    def __init__(self, crash_after=5):
        self.crash_after = crash_after
        self.steps = 0

    def run_step(self, observation, privileged=None):
        self.steps += 1
        if self.steps > self.crash_after:
            raise RuntimeError("agent bug")
        return np.array([0.0, 0.5, 0.0])
'''


@pytest.fixture
def user_agents(tmp_path, monkeypatch):
    (tmp_path / "user_agents.py").write_text(textwrap.dedent(AGENTS))
    monkeypatch.syspath_prepend(str(tmp_path))
    peek = tmp_path / "peek.yaml"
    peek.write_text("name: Peeking agent\nclass: user_agents:PeekingAgent\n")
    crash = tmp_path / "crash.yaml"
    crash.write_text(
        "name: Crashing agent\nclass: user_agents:CrashingAgent\nparams: {crash_after: 60}\n"
    )
    yield peek, crash
    sys.modules.pop("user_agents", None)


def test_results_file_is_leaderboard_format_and_resumes(tmp_path, monkeypatch):
    out = tmp_path / "pp.json"
    runner.evaluate(
        "pure_pursuit", out, routes=["0", "1"], env_overrides=QUIET, log=lambda *_: None
    )
    results = json.loads(out.read_text())
    assert results["entry_status"] == "Finished" and results["_checkpoint"]["progress"] == [2, 2]
    records = results["_checkpoint"]["records"]
    assert [r["route_id"] for r in records] == ["0", "1"]
    from cogtf_bench.planning.route_files import load_route_set

    keypoints = {r.id: r.keypoints for r in load_route_set("town05_short")}
    for record in records:
        # compute_route_length: the keypoint polyline, not the dense route.
        length = scoring.keypoint_route_length(keypoints[record["route_id"]])
        assert record["meta"]["route_length"] == pytest.approx(length)
        assert set(record["infractions"]) == set(scoring.INFRACTION_KEYS)
        assert set(record["scores"]) == {"score_route", "score_penalty", "score_composed"}
        assert {"route_length", "duration_game", "duration_system"} <= set(record["meta"])
        assert (
            record["inference_ms"] >= 0 and record["seed"] == 0 and record["weather"] == "ClearNoon"
        )
    g = results["_checkpoint"]["global_record"]
    assert g["scores"]["score_composed"] == pytest.approx(
        sum(r["scores"]["score_composed"] for r in records) / 2
    )
    assert len(results["values"]) == len(results["labels"])

    def must_not_run(job):
        raise AssertionError(f"{job.route_id} was already recorded")

    monkeypatch.setattr(runner, "evaluate_route", must_not_run)
    again = runner.evaluate(
        "pure_pursuit", out, routes=["0", "1"], env_overrides=QUIET, log=lambda *_: None
    )
    assert again["_checkpoint"]["records"] == records


def test_an_interrupted_run_continues_where_it_stopped(tmp_path):
    out = tmp_path / "pp.json"
    runner.evaluate("pure_pursuit", out, routes=["0"], env_overrides=QUIET, log=lambda *_: None)
    partial = scoring.load_results(out)
    assert partial["_checkpoint"]["progress"] == [1, 1]
    results = runner.evaluate("pure_pursuit", out, routes=["0", "1"], repetitions=2, env_overrides=QUIET,
                              log=lambda *_: None)  # fmt: skip
    records = results["_checkpoint"]["records"]
    assert sorted((r["route_id"], r["repetition"]) for r in records) == [
        ("0", 0),
        ("0", 1),
        ("1", 0),
        ("1", 1),
    ]
    # The leaderboard's RouteIndexer order: route position * repetitions + repetition.
    assert {(r["route_id"], r["repetition"]): r["index"] for r in records} == {
        ("0", 0): 0,
        ("0", 1): 1,
        ("1", 0): 2,
        ("1", 1): 3,
    }
    assert {r["seed"] for r in records if r["repetition"] == 1} == {1}
    assert records[0] == partial["_checkpoint"]["records"][0]  # kept, not rerun


def test_agent_crash_is_recorded_and_the_run_goes_on(tmp_path, user_agents):
    _, crash = user_agents
    out = tmp_path / "crash.json"
    results = runner.evaluate(
        crash, out, routes=["0", "1"], env_overrides=QUIET, log=lambda *_: None
    )
    records = results["_checkpoint"]["records"]
    assert [r["status"] for r in records] == ["Failed - Agent crashed"] * 2
    assert all("agent bug" in r["error"] for r in records)
    # The leaderboard keeps the route completion reached before the crash (3 s of driving).
    for r in records:
        s = r["scores"]
        assert 0.0 < s["score_route"] < 100.0
        assert s["score_composed"] == pytest.approx(s["score_route"] * s["score_penalty"])
    assert results["entry_status"] == "Finished with agent errors"


def test_an_agent_that_cannot_be_set_up_scores_zero_and_the_run_goes_on(tmp_path, user_agents):
    from cogtf_bench.planning.route_files import load_route_set

    config = tmp_path / "broken.yaml"
    config.write_text("name: Broken agent\nclass: user_agents:BrokenAgent\n")
    out = tmp_path / "broken.json"
    results = runner.evaluate(config, out, routes=["0"], env_overrides=QUIET, log=lambda *_: None)
    (record,) = results["_checkpoint"]["records"]
    assert record["status"] == "Failed - Agent couldn't be set up"
    assert record["scores"] == {"score_route": 0.0, "score_penalty": 1.0, "score_composed": 0.0}
    assert "no weights here" in record["error"] and record["agent"] == "Broken agent"
    route = next(r for r in load_route_set("town05_short") if r.id == "0")
    assert record["meta"]["route_length"] == pytest.approx(
        scoring.keypoint_route_length(route.keypoints)
    )
    assert results["entry_status"] == "Finished with agent errors"
    # The file is its own: a rerun resumes it instead of refusing it.
    runner.evaluate(config, out, routes=["0"], env_overrides=QUIET, log=lambda *_: None)


def test_a_learned_agent_sees_only_what_it_declared(tmp_path, user_agents):
    peek, _ = user_agents
    runner.evaluate(
        peek, tmp_path / "peek.json", routes=["0"], env_overrides=QUIET, log=lambda *_: None
    )
    from user_agents import PeekingAgent

    assert PeekingAgent.seen
    assert all(
        keys == ["speed", "target_point"] and privileged is None
        for keys, privileged in PeekingAgent.seen
    )


def test_unknown_routes_and_agents_are_named(tmp_path):
    with pytest.raises(ValueError, match="valid ids"):
        runner.evaluate("pure_pursuit", tmp_path / "x.json", routes=["nope"], log=lambda *_: None)
    with pytest.raises(Exception, match="available in agents/"):
        runner.evaluate("no_such_agent", tmp_path / "x.json", log=lambda *_: None)


def test_an_environment_failure_is_a_simulation_crash_and_runs_again_on_resume(
    tmp_path, monkeypatch
):
    import gymnasium

    out = tmp_path / "pp.json"
    make = gymnasium.make

    def no_sumo(*args, **kwargs):
        raise OSError("sumo: cannot open the net")

    monkeypatch.setattr(gymnasium, "make", no_sumo)
    runner.close_worker()
    results = runner.evaluate(
        "pure_pursuit", out, routes=["0", "1"], env_overrides=QUIET, log=lambda *_: None
    )
    records = results["_checkpoint"]["records"]
    # The agent was built: the environment failed, not the agent's setup.
    assert [r["status"] for r in records] == ["Failed - Simulation crashed"] * 2
    assert all("cannot open the net" in r["error"] for r in records)
    # The leaderboard's RouteIndexer does not count them: missing data, not eligible.
    assert results["entry_status"] == "Finished with missing data"
    assert results["_checkpoint"]["progress"] == [0, 2] and results["eligible"] is False

    monkeypatch.setattr(gymnasium, "make", make)
    again = runner.evaluate(
        "pure_pursuit", out, routes=["0", "1"], env_overrides=QUIET, log=lambda *_: None
    )
    records = again["_checkpoint"]["records"]
    assert [r["route_id"] for r in records] == ["0", "1"]  # replaced, not added
    assert [r["status"] for r in records] == ["Completed"] * 2
    assert again["entry_status"] == "Finished" and again["_checkpoint"]["progress"] == [2, 2]
    # save_sensors: the agent's sensors in the leaderboard's icons (pure pursuit: speed + ground
    # truth), written by the first run that built the agent and environment.
    assert again["sensors"] == ["carla_speedometer", "privileged"]
    assert all("_sensors" not in r for r in records)


def test_sensors_are_the_leaderboard_icons_of_the_declared_keys():
    from cogtf_bench.driving.agent import Agent, sensor_icons

    class Fusion(Agent):
        sensors = ("rgb", "lidar", "speed", "target_point", "command")

        def run_step(self, observation, privileged=None):
            return None

    assert sensor_icons(Fusion()) == ["carla_camera", "carla_lidar", "carla_speedometer",
                                      "carla_gnss", "carla_imu"]  # fmt: skip
