"""CARLA's default traffic-light cycle as a pure function of time (the CARLA towns' lights,
world/carla_town.py: ``rewrite_tls_programs`` writes it into the net, ``apply_seeded_offsets``
puts each junction at its seeded phase).

CARLA (``Unreal/CarlaUE4/Plugins/Carla/Source/Carla/Traffic/``, carla-simulator/carla):

- ``TrafficLightController.h`` (commit 1f327df8): each controller (one OpenDRIVE signal
  controller, i.e. one approach's heads) cycles ``LightStates = {{10, Green}, {3, Yellow},
  {2, Red}}``: green 10 s, yellow 3 s, red 2 s.
- ``TrafficLightController.cpp`` (commit 0258b163): ``ResetState`` puts a controller on its last
  stage (red); ``IsCycleFinished`` is true on that stage.
- ``TrafficLightGroup.cpp`` (commit 0b4ef7a3), one group per junction: ``ResetGroup`` resets every
  controller to red and starts controller 0 (``NextState``: green); when the running controller's
  red stage ends, ``NextController`` starts the next one, modulo their number.

So within a junction one approach at a time is green, then yellow, then red for 2 s while every
other approach is red too (the all-red clearance), and the group's period is 15 s × the number of
controllers. CARLA starts every group at controller 0's green when the world loads; here each
junction's phase offset is drawn from the route run's seed (:func:`junction_cycles`), so
repetitions meet different phases.
"""

from __future__ import annotations

import math
import random
import zlib
from collections.abc import Iterable
from dataclasses import dataclass

GREEN_S = 10.0  # CARLA's default stage times (TrafficLightController.h)
YELLOW_S = 3.0
RED_S = 2.0

GREEN, YELLOW, RED = "G", "y", "r"  # SUMO's state letters


@dataclass(frozen=True)
class JunctionCycle:
    """The light cycle of one junction's group of ``controllers`` approaches.

    ``offset`` (s) is how far into the group's cycle the junction is at time 0; times in
    seconds. Controller k is green during ``[k·T, k·T + green)`` of each period (T = green +
    yellow + red), yellow for ``yellow`` s after that, red otherwise.
    """

    controllers: int
    offset: float = 0.0
    green: float = GREEN_S
    yellow: float = YELLOW_S
    red: float = RED_S

    def __post_init__(self) -> None:
        if self.controllers < 1:
            raise ValueError(f"a junction needs at least one controller, got {self.controllers}")
        if self.green <= 0 or self.yellow < 0 or self.red < 0:
            raise ValueError(
                f"stage times must be green > 0, yellow >= 0, red >= 0 s, got "
                f"{self.green}, {self.yellow}, {self.red}"
            )

    @property
    def stage_period(self) -> float:
        """Seconds one controller holds the junction (green + yellow + red)."""
        return self.green + self.yellow + self.red

    @property
    def period(self) -> float:
        """Seconds of the whole group cycle."""
        return self.controllers * self.stage_period

    def states(self, time: float) -> tuple[str, ...]:
        """Each controller's light at ``time`` (s): ``G``, ``y`` or ``r``."""
        phase = math.fmod(time + self.offset, self.period)
        phase += self.period if phase < 0 else 0.0
        running = min(int(phase // self.stage_period), self.controllers - 1)
        within = phase - running * self.stage_period
        light = (
            GREEN if within < self.green else YELLOW if within < self.green + self.yellow else RED
        )
        return tuple(light if k == running else RED for k in range(self.controllers))

    def state(self, controller: int, time: float) -> str:
        """Controller ``controller``'s light at ``time`` (s)."""
        return self.states(time)[controller]


def junction_offset(seed: int, junction_id: str, period: float) -> float:
    """The phase offset (s, in [0, period)) of one junction for one route run's seed.

    Drawn per (seed, junction) so that adding or removing a junction leaves the others' offsets
    unchanged; the same seed gives the same offset in every process.
    """
    rng = random.Random(zlib.crc32(f"{seed}:{junction_id}".encode()))
    return rng.uniform(0.0, period)


def junction_cycles(
    seed: int, controllers: dict[str, int] | Iterable[tuple[str, int]]
) -> dict[str, JunctionCycle]:
    """Every junction's cycle (``{junction id: number of controllers}``) with its seeded offset."""
    items = controllers.items() if isinstance(controllers, dict) else controllers
    cycles = {}
    for junction_id, count in items:
        cycle = JunctionCycle(count)
        cycles[junction_id] = JunctionCycle(count, junction_offset(seed, junction_id, cycle.period))
    return cycles


def order_approaches(
    links_by_edge: dict[str, set[int]], vectors: dict[str, tuple[float, float]]
) -> list[list[int]]:
    """The approaches of one traffic light in a fixed order: each incoming edge's link indices
    (``links_by_edge``), ordered by the bearing of the edge's ``vectors`` entry (from the
    junction back along its last lane segment, world frame) counter-clockwise from east, ties by
    edge id. The order is CARLA's controller order here: approach 0 is green first."""
    bearings = {edge: math.atan2(vectors[edge][1], vectors[edge][0]) % (2 * math.pi)
                for edge in links_by_edge}  # fmt: skip
    ordered = sorted(links_by_edge, key=lambda e: (round(bearings[e], 6), e))
    return [sorted(links_by_edge[e]) for e in ordered]


def carla_tls_program(approaches: list[list[int]], links: int) -> list[tuple[float, str]]:
    """CARLA's default cycle as SUMO phases ``(duration s, state)``: per approach green 10 s (its
    links ``G``, all others ``r``), yellow 3 s, then 2 s all-red. Links of no approach
    (pedestrian crossings) stay red."""
    phases = []
    for members in approaches:
        for duration, letter in ((GREEN_S, GREEN), (YELLOW_S, YELLOW), (RED_S, RED)):
            state = [RED] * links
            for k in members:
                state[k] = letter
            phases.append((duration, "".join(state)))
    return phases
