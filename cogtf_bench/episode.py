"""Driving one episode of an environment with a privileged route follower.

Used by ``cogtf-bench drive``, ``cogtf-bench bench env`` and the tests; the leaderboard runner
(evaluation) drives learned agents through the same environment.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from cogtf_bench.control.pure_pursuit import PurePursuitFollower
from cogtf_bench.env import CogTFEnv


@dataclass
class EpisodeResult:
    """What one episode produced: its route record, step count and every event."""

    record: dict[str, Any]
    steps: int
    events: list[dict[str, Any]]
    last_info: dict[str, Any]


def drive_route(
    env: CogTFEnv, route: str | int, seed: int, max_steps: int | None = None
) -> EpisodeResult:
    """Drive ``route`` with :class:`PurePursuitFollower` until the episode ends (or max_steps)."""
    _, info = env.reset(seed=seed, options={"route": route})
    follower = PurePursuitFollower(env.route, env.config.ego)
    events: list[dict[str, Any]] = []
    steps = 0
    while True:
        ego = info["privileged"]["ego"]
        action = follower.act(ego["x"], ego["y"], ego["yaw"], ego["speed"])
        _, _, terminated, truncated, info = env.step(action)
        steps += 1
        events.extend(info["events"])
        if terminated or truncated:
            return EpisodeResult(info["route_record"], steps, events, info)
        if max_steps is not None and steps >= max_steps:
            return EpisodeResult(env.current_record(), steps, events, info)
