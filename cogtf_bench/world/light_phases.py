"""Where a cyclic traffic-light program is at a given time, and seeded per-junction offsets.

A SUMO static program cycles through its phases (durations in seconds) from time 0 unless the
net gives an offset; the stand-in towns' nets give none, so every route run on a route meets its
junctions at the same phases. :func:`apply_program_offsets` puts each traffic light of a running
simulation where its program is ``offset`` seconds later, the offset drawn per (seed, junction)
by :func:`cogtf_bench.world.carla_lights.junction_offset` (uniform over the program's cycle), the
same draw the CARLA towns' light cycle uses. :func:`apply_carla_cycle` replaces each light's
program of a running simulation by CARLA's default cycle (one approach green at a time,
world/carla_lights.py), what the CARLA towns write into their nets.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from cogtf_bench.world.carla_lights import carla_tls_program, junction_offset, order_approaches

CARLA_PROGRAM_ID = "carla"  # the program apply_carla_cycle adds to every traffic light


def program_phase_at(durations: Sequence[float], time: float) -> tuple[int, float]:
    """(phase index, seconds left in it) of a program cycling through phases of ``durations`` (s)
    at ``time`` s after the start of its first phase (any real time: the cycle repeats)."""
    period = sum(durations)
    if period <= 0:
        raise ValueError(f"a program needs a cycle longer than 0 s, got durations {durations}")
    phase = math.fmod(time, period)
    phase += period if phase < 0 else 0.0
    end = 0.0
    for index, duration in enumerate(durations):
        end += duration
        if phase < end:
            return index, max(end - phase, 1e-3)
    return len(durations) - 1, 1e-3  # rounding at the very end of the cycle


def active_logic(api: Any, tls_id: str) -> Any:
    """The program logic a traffic light of a running SUMO runs now (a net's own, or the one
    :func:`apply_carla_cycle` added): ``api.trafficlight.Logic`` with its ``phases``."""
    program = api.trafficlight.getProgram(tls_id)
    return next(
        logic
        for logic in api.trafficlight.getAllProgramLogics(tls_id)
        if logic.programID == program
    )


def apply_program_offsets(api: Any, seed: int, time: float) -> dict[str, float]:
    """Put every traffic light of a running SUMO (``api``: libsumo or a TraCI connection) at the
    phase its current program has ``offset`` s after sim ``time`` (s), each junction's offset
    drawn from ``seed``; returns ``{tls id: offset}`` (s). Programs of one phase are left."""
    offsets = {}
    for tls_id in api.trafficlight.getIDList():
        durations = [phase.duration for phase in active_logic(api, tls_id).phases]
        if len(durations) < 2:
            continue
        offsets[tls_id] = junction_offset(seed, tls_id, sum(durations))
        index, left = program_phase_at(durations, time + offsets[tls_id])
        api.trafficlight.setPhase(tls_id, index)
        api.trafficlight.setPhaseDuration(tls_id, left)
    return offsets


def apply_carla_cycle(api: Any) -> dict[str, int]:
    """Replace every traffic light's program of a running SUMO (``api``: libsumo or a TraCI
    connection) by CARLA's default cycle over its vehicle approaches (the incoming normal edges
    of its controlled links, ordered as the CARLA towns order them), started at its first phase
    now; returns ``{tls id: number of approaches}``. Lights with no vehicle link are left."""
    controllers = {}
    for tls_id in api.trafficlight.getIDList():
        links = api.trafficlight.getControlledLinks(tls_id)
        by_edge: dict[str, set[int]] = {}
        for index, connections in enumerate(links):
            for in_lane, _, _ in connections:
                edge = api.lane.getEdgeID(in_lane)
                if not edge.startswith(":"):  # crossings and walking areas are internal
                    by_edge.setdefault(edge, set()).add(index)
        if not by_edge:
            continue
        vectors = {}
        for edge in by_edge:  # lane 0's last segment, from the junction back (as the net build)
            (x0, y0), (x1, y1) = api.lane.getShape(f"{edge}_0")[-2:]
            vectors[edge] = (x0 - x1, y0 - y1)
        approaches = order_approaches(by_edge, vectors)
        phases = [api.trafficlight.Phase(duration, state)
                  for duration, state in carla_tls_program(approaches, len(links))]  # fmt: skip
        api.trafficlight.setProgramLogic(
            tls_id, api.trafficlight.Logic(CARLA_PROGRAM_ID, 0, 0, phases)
        )
        api.trafficlight.setProgram(tls_id, CARLA_PROGRAM_ID)
        controllers[tls_id] = len(approaches)
    return controllers
