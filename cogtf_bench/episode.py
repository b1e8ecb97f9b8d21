"""Driving one episode: an :class:`~cogtf_bench.agent_api.Agent` through an environment.

The one loop every driver goes through (``cogtf-bench drive``, the benchmarks, the tests, and the
leaderboard runner): the agent is set up with the route plan, then gets exactly the observation
keys it declared, and ``info["privileged"]`` only if it is a privileged agent.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from cogtf_bench.agent_api import Agent, validate_sensors
from cogtf_bench.control.pure_pursuit import PurePursuitAgent
from cogtf_bench.env import CogTFEnv


@dataclass
class EpisodeResult:
    """What one episode produced: its route record, step count and every event."""

    record: dict[str, Any]
    steps: int
    events: list[dict[str, Any]]
    last_info: dict[str, Any]


def run_episode(
    env: CogTFEnv,
    agent: Agent,
    route: str | int,
    seed: int,
    max_steps: int | None = None,
    max_seconds: float | None = None,
    weather: str | None = None,
    before_step: Callable[[], None] | None = None,
) -> EpisodeResult:
    """Drive ``route`` with ``agent`` until the episode ends, or ``max_steps`` steps or
    ``max_seconds`` simulated seconds have passed. ``before_step`` runs before every step (the
    video grabs its frames there); ``weather`` overrides the environment's for this episode."""
    keys = validate_sensors(agent)
    options = {"route": route, **({"weather": weather} if weather else {})}
    observation, info = env.reset(seed=seed, options=options)
    agent.setup(env.route)
    events: list[dict[str, Any]] = []
    steps = 0
    try:
        while True:
            if before_step is not None:
                before_step()
            seen = {key: observation[key] for key in keys}
            action = agent.run_step(seen, info["privileged"] if agent.privileged else None)
            observation, _, terminated, truncated, info = env.step(
                np.asarray(action, dtype=np.float64)
            )
            steps += 1
            events.extend(info["events"])
            if terminated or truncated:
                return EpisodeResult(info["route_record"], steps, events, info)
            if (max_steps is not None and steps >= max_steps) or (
                max_seconds is not None and info["time"] >= max_seconds
            ):
                return EpisodeResult(env.current_record(), steps, events, info)
    finally:
        agent.destroy()


def drive_route(
    env: CogTFEnv, route: str | int, seed: int, max_steps: int | None = None
) -> EpisodeResult:
    """Drive ``route`` with the privileged pure-pursuit follower (ignores lights and traffic)."""
    return run_episode(env, PurePursuitAgent(env.config.ego), route, seed, max_steps)
