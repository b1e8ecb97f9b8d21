"""The driving-agent interface, in the spirit of CARLA's ``AutonomousAgent``.

An agent declares up front which observation keys it reads (``sensors``) and whether it is
privileged (only the expert and the reference followers are). For each route it is set up once
with the route plan, then asked for one action per simulation step::

    class MyAgent(Agent):
        sensors = ("rgb", "lidar", "speed", "target_point", "command")

        def setup(self, route):            # route: RoutePlan (dense 1 m route + target points)
            ...

        def run_step(self, observation, privileged=None):
            return np.array([steer, throttle, brake])

The runner (``cogtf_bench.episode.run_episode``) hands a non-privileged agent only the keys it
declared and ``privileged=None``; the environment renders only the sensors some agent reads.
A config in agents/ may name any importable ``module:Class`` implementing this interface.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.sensors.suite import OBSERVATION_KEYS, SENSOR_ICONS, SENSOR_OBSERVATIONS

# OBSERVATION_KEYS and SENSOR_ICONS (imported above) are declared with the sensors (sensors/suite.py).
PRIVILEGED_ICON = "privileged"  # ours: ground truth, which no leaderboard track hands out

# The route an agent is set up with: the dense 1 m route (world frame) with its road options and
# sparse target points (``route.sparse_indices``), exactly what the environment uses.
RoutePlan = DenseRoute


class Agent(ABC):
    """Base class of everything that drives an episode.

    Attributes:
        sensors: observation keys the agent reads (a subset of :data:`OBSERVATION_KEYS`).
        privileged: whether the agent receives ``info["privileged"]`` (ground truth). Learned
            agents must leave this False; the leaderboard runner enforces what they see.
        last_step_inferred: whether the last ``run_step`` computed its action (a learned agent:
            ran its network) rather than repeating the previous one. The episode runner's
            inference time is the mean ``run_step`` time over the steps where it is True, so an
            agent that runs its network every n-th step reports the time of one forward.
        tl_view: for an agent that reads the ``tl_view`` key, the environment's
            ``sensors.tl_view`` it needs (a :class:`~cogtf_bench.sensors.tl_view.TLViewConfig`
            mapping, ``{"rows": 160, "width": None}``: sensors/tl_view.py); None otherwise. A
            ModelAgent sets it from its checkpoint (the size its TL detector was trained on).
    """

    sensors: ClassVar[tuple[str, ...]] = ("speed", "target_point", "command")
    privileged: ClassVar[bool] = False
    last_step_inferred: bool = True
    tl_view: dict[str, Any] | None = None

    def setup(self, route: RoutePlan) -> None:  # noqa: B027  (optional hook)
        """Called once per route before the first step."""

    @abstractmethod
    def run_step(
        self, observation: dict[str, Any], privileged: dict[str, Any] | None = None
    ) -> np.ndarray:
        """The action (steer, throttle, brake) for this step; see the module docstring."""

    def reads_next_observation(self) -> bool:
        """Whether the next ``run_step`` will read its camera and LiDAR inputs. An agent that
        repeats its control between network steps returns False for those steps, and the
        episode runner then lets the environment skip rendering them (the observation holds the
        previous frames). Default True."""
        return True

    def destroy(self) -> None:  # noqa: B027  (optional hook)
        """Called when the route ends (release resources)."""


def validate_sensors(agent: Agent) -> tuple[str, ...]:
    """The agent's declared sensors, checked against :data:`OBSERVATION_KEYS`."""
    unknown = [key for key in agent.sensors if key not in OBSERVATION_KEYS]
    if unknown:
        raise ValueError(
            f"{type(agent).__name__}.sensors has unknown key(s) {unknown}; valid: {', '.join(OBSERVATION_KEYS)}"
        )
    return tuple(agent.sensors)


def rendered_sensors(agent: Agent) -> list[str]:
    """The sensor observations (``SensorsConfig.observations``) the environment must render for
    the agent: its declared keys that are sensors, not measurements."""
    return [key for key in validate_sensors(agent) if key in SENSOR_OBSERVATIONS]


def sensors_section(agent: Agent) -> dict[str, Any]:
    """The environment's ``sensors`` overrides for the agent: ``observations``
    (:func:`rendered_sensors`) and, for an agent that reads the TL view, its ``tl_view``."""
    observations = rendered_sensors(agent)
    if "tl_view" not in observations:
        return {"observations": observations}
    view = getattr(agent, "tl_view", None)
    if view is None:
        raise ValueError(f"{type(agent).__name__} reads tl_view but sets no tl_view (its size)")
    return {"observations": observations, "tl_view": dict(view)}


def sensor_icons(agent: Agent) -> list[str]:
    """The results file's ``sensors``: the leaderboard icons of the agent's declared keys, in
    order, then :data:`PRIVILEGED_ICON` for a privileged agent."""
    icons = [icon for key in validate_sensors(agent) for icon in SENSOR_ICONS[key]]
    return icons + ([PRIVILEGED_ICON] if agent.privileged else [])
