"""The episode runner (cogtf_bench/episode.py) with real SUMO: hooks, time limits, agent crashes,
and the per-process worker cache (cogtf_bench/execution/workers.py)."""

from __future__ import annotations

import numpy as np
import pytest

from cogtf_bench.control.pure_pursuit import PurePursuitAgent
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.episode import EpisodeHook, SteerNoise, run_episode
from cogtf_bench.execution.workers import release_worker_resource, worker_resource
from cogtf_bench.leaderboard import scoring

QUIET = {"traffic": {"vehicles": 0, "pedestrians": 0}, "scenarios": False,
         "sensors": {"observations": []}}  # fmt: skip


@pytest.fixture(scope="module")
def env():
    made = CogTFEnv("Town05Short", config=QUIET)
    yield made
    made.close()


class Log(EpisodeHook):
    """Every step number seen before the agent acts, and every action it passes on."""

    def __init__(self) -> None:
        self.before: list[int] = []
        self.actions: list[np.ndarray] = []
        self.times: list[float] = []

    def before_step(self, step, observation, info):
        self.before.append(step)

    def on_action(self, step, observation, info, action):
        self.actions.append(action.copy())
        self.times.append(info["time"])
        return action


class CrashAt(PurePursuitAgent):
    def __init__(self, step: int, ego) -> None:
        super().__init__(ego)
        self.crash_at, self.calls, self.destroyed = step, 0, False

    def run_step(self, observation, privileged=None):
        if self.calls == self.crash_at:
            raise RuntimeError("boom at step")
        self.calls += 1
        return super().run_step(observation, privileged)

    def destroy(self):
        self.destroyed = True


def test_hooks_run_in_order_and_steer_noise_only_in_its_bursts(env):
    first, last = Log(), Log()
    noise = SteerNoise(std=0.5, period=1.0, duration=0.5, seed=3)
    result = run_episode(env, PurePursuitAgent(env.config.ego), "0", seed=0, max_steps=60,
                         hooks=(first, noise, last))  # fmt: skip
    assert result.steps == 60 and first.before == list(range(60)) == last.before
    clean, noisy = np.array(first.actions), np.array(last.actions)
    in_burst = np.array([(t % 1.0) < 0.5 for t in first.times])
    assert in_burst.any() and (~in_burst).any()
    np.testing.assert_array_equal(noisy[~in_burst], clean[~in_burst])
    assert np.all(noisy[in_burst, 0] != clean[in_burst, 0])
    assert np.all(np.abs(noisy[:, 0]) <= 1.0)
    np.testing.assert_array_equal(noisy[:, 1:], clean[:, 1:])  # throttle and brake untouched


def test_time_limit_ends_the_episode_with_the_record_so_far(env):
    result = run_episode(env, PurePursuitAgent(env.config.ego), "0", seed=0, max_seconds=2.0)
    elapsed = result.last_info["time"]  # the first step at or past the limit ends it
    assert 2.0 <= elapsed < 2.0 + env.config.step_length + 1e-9
    assert result.steps == round(elapsed / env.config.step_length) and not result.agent_crashed
    assert 0 < result.record["scores"]["score_route"] < 100


def test_agent_crash_becomes_a_status_only_when_asked(env):
    agent = CrashAt(60, env.config.ego)
    result = run_episode(env, agent, "0", seed=0, catch_agent_errors=True)
    assert result.agent_crashed and result.steps == 60
    assert result.record["status"] == scoring.STATUS_AGENT_CRASHED
    assert "boom at step" in result.error
    assert result.record["scores"]["score_route"] > 0  # the completion reached is kept
    assert not agent.destroyed  # its owner drops a crashed agent

    agent = CrashAt(3, env.config.ego)
    with pytest.raises(RuntimeError, match="boom at step"):
        run_episode(env, agent, "0", seed=0)
    assert agent.destroyed


def test_an_exception_out_of_the_environment_step_is_a_simulation_crash(env, monkeypatch):
    # Not a SimulationError the env records itself: e.g. SUMO's own exception types, or a bug in
    # the world or criteria code. The agent did nothing wrong: "Failed - Simulation crashed".
    calls = {"n": 0}
    advance = type(env)._advance_world

    def flaky(self):
        calls["n"] += 1
        if calls["n"] > 40:
            raise KeyError("lost lane 'e3_0'")
        return advance(self)

    monkeypatch.setattr(type(env), "_advance_world", flaky)
    agent = CrashAt(10_000, env.config.ego)
    result = run_episode(env, agent, "0", seed=0, catch_agent_errors=True)
    assert result.simulation_crashed and not result.agent_crashed and result.steps == 40
    assert result.record["status"] == scoring.STATUS_SIMULATION_CRASHED
    assert "lost lane" in result.error and result.record["scores"]["score_route"] > 0
    assert agent.destroyed  # the agent is fine: it is released as after any route
    monkeypatch.undo()
    with pytest.raises(KeyError):  # without catch_agent_errors it propagates as raised
        monkeypatch.setattr(type(env), "_advance_world", lambda self: {}["x"])
        run_episode(env, PurePursuitAgent(env.config.ego), "0", seed=0)


class BadAction(PurePursuitAgent):
    def run_step(self, observation, privileged=None):
        return np.array([0.0, np.nan, 0.0])


def test_an_action_the_environment_refuses_is_the_agents_crash(env):
    result = run_episode(env, BadAction(env.config.ego), "0", seed=0, catch_agent_errors=True)
    assert result.agent_crashed and not result.simulation_crashed and result.steps == 0
    assert result.record["status"] == scoring.STATUS_AGENT_CRASHED
    assert "non-finite" in result.error or "finite" in result.error


def test_worker_resource_is_reused_per_key_and_closed_on_change():
    closed: list[str] = []
    try:
        a = worker_resource("a", lambda: ["a"], lambda held: closed.append(held[0]))
        assert worker_resource("a", lambda: ["other"], closed.append) is a
        b = worker_resource("b", lambda: ["b"], lambda held: closed.append(held[0]))
        assert b == ["b"] and closed == ["a"]
    finally:
        release_worker_resource()
    assert closed == ["a", "b"]
    release_worker_resource()  # nothing held: nothing to close
    assert closed == ["a", "b"]


def test_inference_ms_is_the_mean_over_the_steps_that_ran_the_network(tmp_path, monkeypatch):
    import torch

    from cogtf_bench import episode
    from cogtf_bench.configuration import to_mapping
    from cogtf_bench.evaluation.model_agent import ModelAgent
    from cogtf_bench.models.registry import build_model, load_model_config

    config = load_model_config("aim", "quick")
    path = tmp_path / "aim.pt"
    torch.save({"model": build_model(config).state_dict(), "model_config": to_mapping(config)},
               path)  # fmt: skip
    agent = ModelAgent(checkpoint=path, optimize=False, inference_every=2)
    # A fake clock: only a network forward takes time (30 ms), a repeated control none.
    clock = [0.0]
    monkeypatch.setattr(episode, "time", type("Clock", (), {"perf_counter": lambda: clock[0]}))
    forward, forwards = agent._forward, []

    def slow_forward(inputs):
        forwards.append(clock[0])
        clock[0] += 0.030
        return forward(inputs)

    agent._forward = slow_forward
    # traci: the module's env holds this process's libsumo simulation.
    camera = {**QUIET, "sensors": {"observations": ["rgb"]}, "backend": "traci"}
    sensed = CogTFEnv("Town05Short", config=camera)
    try:
        result = run_episode(sensed, agent, "0", seed=0, max_steps=7)
    finally:
        sensed.close()
    assert result.steps == 7 and len(forwards) == 4  # steps 0, 2, 4, 6 run the network
    assert result.inference_ms == pytest.approx(30.0)  # per forward, not 4 * 30 / 7 per step
    assert result.inferred_steps == 4 and result.agent_seconds == pytest.approx(4 * 0.030)
