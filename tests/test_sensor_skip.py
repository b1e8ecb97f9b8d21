"""Frames nobody reads are not rendered: a learned agent running its network every second step
lets the environment skip the camera and LiDAR in between (Agent.reads_next_observation,
RouteDrivingEnv.reuse_sensors_next_step), with real SUMO."""

from __future__ import annotations

import numpy as np
import pytest

from cogtf_bench.control.pure_pursuit import PurePursuitAgent
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.episode import EpisodeHook, run_episode

QUIET = {"traffic": {"vehicles": 6, "pedestrians": 0}, "scenarios": False,
         "sensors": {"observations": ["rgb", "lidar"]}}  # fmt: skip


class Log(EpisodeHook):
    """A hook that looks at every observation (reads_observations stays True)."""

    def before_step(self, step, observation, info):
        self.last = observation


class EveryOtherStep(PurePursuitAgent):
    """Pure pursuit that reads the camera and LiDAR on even steps only (as a learned agent
    running its network every second step) and keeps what it read."""

    sensors = ("rgb", "lidar", "speed", "target_point", "command")

    def __init__(self, ego, skip: bool) -> None:
        super().__init__(ego)
        self.skip, self.calls, self.frames = skip, 0, []

    def reads_next_observation(self):
        return not self.skip or self.calls % 2 == 0

    def run_step(self, observation, privileged=None):
        if self.calls % 2 == 0:
            self.frames.append((observation["rgb"].copy(), observation["lidar"].copy()))
        self.calls += 1
        return super().run_step(observation, privileged)


@pytest.mark.parametrize("hook", [None, Log])
def test_frames_nobody_reads_are_not_rendered_and_the_drive_is_unchanged(hook, monkeypatch):
    env = CogTFEnv("Town05Short", config=QUIET)
    rendered = []
    real = env.render_sensors
    monkeypatch.setattr(env, "render_sensors", lambda which: rendered.append(1) or real(which))
    try:
        runs = {}
        for skip in (False, True):
            rendered.clear()
            agent = EveryOtherStep(env.config.ego, skip)
            hooks = (hook(),) if hook else ()
            result = run_episode(env, agent, 0, seed=3, max_steps=30, hooks=hooks)
            record = dict(
                result.record,
                meta={k: v for k, v in result.record["meta"].items() if k != "duration_system"},
            )  # wall clock
            runs[skip] = (agent, record, len(rendered))
    finally:
        env.close()
    (full, record_full, n_full), (skipped, record_skipped, n_skipped) = runs[False], runs[True]
    assert record_skipped == record_full  # the world and the scores do not see the difference
    assert len(full.frames) == len(skipped.frames) == 15
    for (rgb_a, lidar_a), (rgb_b, lidar_b) in zip(full.frames, skipped.frames, strict=True):
        np.testing.assert_array_equal(rgb_a, rgb_b)  # what the agent reads is a fresh frame
        np.testing.assert_array_equal(lidar_a, lidar_b)
    assert n_full == 31  # reset + every step
    # A hook may look at every observation: then every frame is rendered.
    assert n_skipped == (31 if hook else 16)
