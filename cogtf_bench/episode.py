"""Driving one episode: an :class:`~cogtf_bench.driving.agent.Agent` through an environment.

The one loop every driver goes through (``cogtf-bench drive``, ``evaluate``, ``collect``,
``video``, the benchmarks and the tests): the agent is set up with the route plan, then gets
exactly the observation keys it declared, and ``info["privileged"]`` only if it is a privileged
agent. What differs between drivers is a hook (:class:`EpisodeHook`: frame capture, recording,
steer noise) or an argument (a time limit, agent crashes recorded as a status).
"""

from __future__ import annotations

import time
import traceback
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from cogtf_bench.control.pure_pursuit import PurePursuitAgent
from cogtf_bench.driving.agent import Agent, validate_sensors
from cogtf_bench.environments.core import validate_action
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.leaderboard.scoring import STATUS_AGENT_CRASHED, STATUS_SIMULATION_CRASHED


@dataclass
class EpisodeResult:
    """What one episode produced: its route record, step count and every event.

    ``agent_seconds``: wall time spent in the agent's ``run_step`` over every step (s);
    ``inferred_seconds``, ``inferred_steps``: the same over the steps whose ``run_step``
    computed its action (``Agent.last_step_inferred``; every step for most agents). ``error``:
    the traceback of an agent crash (``catch_agent_errors``; then ``agent_crashed``), of an
    exception out of the environment's ``step`` (then ``simulation_crashed``) or the
    environment's ``info["error"]`` (a :class:`~cogtf_bench.world.actors.SimulationError` it
    recorded itself, also ``simulation_crashed``).
    """

    record: dict[str, Any]
    steps: int
    events: list[dict[str, Any]]
    last_info: dict[str, Any]
    agent_seconds: float = 0.0
    error: str | None = None
    agent_crashed: bool = False
    inferred_seconds: float = 0.0
    inferred_steps: int = 0
    simulation_crashed: bool = False

    @property
    def inference_ms(self) -> float:
        """Mean wall time of one ``run_step`` that computed its action (ms): for a learned agent
        that repeats its control between network runs, the time of one network step (the
        records' and the report's ``inference_ms``); 0 when no step did."""
        return 1000.0 * self.inferred_seconds / max(self.inferred_steps, 1)


@dataclass
class _Timing:
    """The agent's ``run_step`` wall time (s), over every step and over the inferred ones."""

    seconds: float = 0.0
    inferred_seconds: float = 0.0
    inferred_steps: int = 0

    def add(self, agent: Agent, seconds: float) -> None:
        self.seconds += seconds
        if getattr(agent, "last_step_inferred", True):
            self.inferred_seconds += seconds
            self.inferred_steps += 1

    def fields(self) -> dict[str, Any]:
        return {"agent_seconds": self.seconds, "inferred_seconds": self.inferred_seconds,
                "inferred_steps": self.inferred_steps}  # fmt: skip


class EpisodeHook:
    """Something that watches or alters an episode step by step; every method is optional.

    ``step`` counts the steps taken before this one (0 at the first); ``observation`` is the
    environment's whole observation and ``info`` its info of the last reset or step.
    """

    #: Whether the hook looks at observations. Only when no hook does may the runner let the
    #: environment skip rendering the frames the agent will not read (reads_next_observation).
    reads_observations: ClassVar[bool] = True

    def before_step(self, step: int, observation: dict[str, Any], info: dict[str, Any]) -> None:
        """Before the agent acts (a frame grab sees the state the agent sees)."""

    def on_action(
        self, step: int, observation: dict[str, Any], info: dict[str, Any], action: np.ndarray
    ) -> np.ndarray:
        """After the agent acts, before the environment steps: may record or alter ``action``
        (float64, steer/throttle/brake); returns the action the environment gets."""
        return action


class StartClock(EpisodeHook):
    """``started``: the wall time (``time.perf_counter``) of the first step, after the untimed
    reset (the speed benches' clock)."""

    reads_observations = False
    started = 0.0

    def before_step(self, step, observation, info):
        if step == 0:
            self.started = time.perf_counter()


class SteerNoise(EpisodeHook):
    """Gaussian noise on the steering (recovery data): ``std`` in steer units, in bursts of
    ``duration`` s every ``period`` s of simulated time, clipped to [-1, 1]; ``seed`` seeds the
    draws, one per noisy step."""

    def __init__(self, std: float, period: float, duration: float, seed: int) -> None:
        self.std, self.period, self.duration = std, period, duration
        self.rng = np.random.default_rng(seed)

    def on_action(self, step, observation, info, action):
        if self.std > 0 and (info["time"] % self.period) < self.duration:
            action[0] = float(np.clip(action[0] + self.rng.normal(0.0, self.std), -1.0, 1.0))
        return action


def run_episode(
    env: CogTFEnv,
    agent: Agent,
    route: str | int,
    seed: int,
    max_steps: int | None = None,
    max_seconds: float | None = None,
    weather: str | None = None,
    hooks: Sequence[EpisodeHook] = (),
    catch_agent_errors: bool = False,
) -> EpisodeResult:
    """Drive ``route`` with ``agent`` until the episode ends, or ``max_steps`` steps or
    ``max_seconds`` simulated seconds have passed; ``weather`` overrides the environment's for
    this episode; ``hooks`` run every step, in order.

    With ``catch_agent_errors`` a crash ends the episode with a status, keeping the scores
    reached (the leaderboard's ``AgentError`` vs any other exception): an exception of the
    agent's ``setup``, ``run_step`` or ``reads_next_observation``, or an action that is not
    three finite numbers, is "Failed - Agent crashed" (the crashed agent is not destroyed: its
    owner drops it); an exception out of the environment's ``step`` (SUMO, the world, the
    criteria) is "Failed - Simulation crashed" (``simulation_crashed``: the environment must not
    be reused). Otherwise both propagate, and so does an exception of a hook (the driver's own
    code) or of ``reset`` (always: the route could not start).
    """
    keys = validate_sensors(agent)
    core = env.unwrapped
    skippable = hasattr(core, "reuse_sensors_next_step") and not any(
        hook.reads_observations for hook in hooks
    )
    options = {"route": route, **({"weather": weather} if weather else {})}
    observation, info = env.reset(seed=seed, options=options)
    steps, timing = 0, _Timing()
    events: list[dict[str, Any]] = []
    crashed = False
    try:
        _guard(agent.setup, AgentCrash, env.route)
        while True:
            for hook in hooks:
                hook.before_step(steps, observation, info)
            seen = {key: observation[key] for key in keys}
            start = time.perf_counter()
            action = _guard(agent.run_step, AgentCrash, seen,
                            info["privileged"] if agent.privileged else None)  # fmt: skip
            timing.add(agent, time.perf_counter() - start)
            action = np.asarray(_guard(_checked_action, AgentCrash, action), dtype=np.float64)
            for hook in hooks:
                action = hook.on_action(steps, observation, info, action)
            if skippable and not _guard(agent.reads_next_observation, AgentCrash):
                core.reuse_sensors_next_step()  # frames nobody reads are not rendered
            observation, _, terminated, truncated, info = _guard(env.step, WorldCrash, action)
            steps += 1
            events.extend(info["events"])
            if terminated or truncated:
                record = info["route_record"]
                return EpisodeResult(record, steps, events, info, error=info.get("error"),
                                     simulation_crashed="error" in info, **timing.fields())  # fmt: skip
            if (max_steps is not None and steps >= max_steps) or (
                max_seconds is not None and info["time"] >= max_seconds
            ):
                return EpisodeResult(env.current_record(), steps, events, info, **timing.fields())
    except (AgentCrash, WorldCrash) as crash:
        if not catch_agent_errors:
            raise crash.__cause__ from None
        agent_side = isinstance(crash, AgentCrash)
        crashed = agent_side
        status = STATUS_AGENT_CRASHED if agent_side else STATUS_SIMULATION_CRASHED
        record = env.current_record(status_override=status)
        error = "".join(traceback.format_exception(crash.__cause__, limit=5))
        return EpisodeResult(record, steps, events, info, error=error, agent_crashed=agent_side,
                             simulation_crashed=not agent_side, **timing.fields())  # fmt: skip
    finally:
        if not crashed:
            agent.destroy()


class AgentCrash(Exception):
    """An exception of the agent (its ``__cause__``), told apart from the environment's."""


class WorldCrash(Exception):
    """An exception out of the environment's ``step`` (its ``__cause__``)."""


def _guard(call, wrapper: type[Exception], *args):
    """``call(*args)``, with an exception it raises wrapped in ``wrapper`` (kept as cause)."""
    try:
        return call(*args)
    except Exception as error:
        raise wrapper() from error


def _checked_action(action: Any) -> Any:
    """The agent's action, if it is one the environment accepts (ValueError otherwise: the
    agent's fault, so it is raised on the agent's side of the step)."""
    validate_action(action)
    return action


def drive_route(
    env: CogTFEnv, route: str | int, seed: int, max_steps: int | None = None
) -> EpisodeResult:
    """Drive ``route`` with the privileged pure-pursuit follower (ignores lights and traffic)."""
    return run_episode(env, PurePursuitAgent(env.config.ego), route, seed, max_steps)
