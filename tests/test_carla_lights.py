"""CARLA's default traffic-light cycle (cogtf_bench/world/carla_lights.py)."""

from __future__ import annotations

import numpy as np
import pytest

from cogtf_bench.world.carla_lights import (
    GREEN,
    RED,
    YELLOW,
    JunctionCycle,
    junction_cycles,
    junction_offset,
)


def _timeline(cycle: JunctionCycle, start: float, end: float, step: float = 0.1):
    return [cycle.states(t) for t in np.arange(start, end, step)]


def test_one_approach_at_a_time_green_yellow_then_all_red() -> None:
    cycle = JunctionCycle(4)
    assert (cycle.green, cycle.yellow, cycle.red) == (10.0, 3.0, 2.0)  # CARLA's defaults
    assert cycle.period == 60.0
    for states in _timeline(cycle, 0.05, 2 * cycle.period):
        assert sum(s != RED for s in states) <= 1
    # Controller 0 starts green (CARLA's ResetGroup), then yellow, then all red, then controller 1.
    assert cycle.states(0.0) == (GREEN, RED, RED, RED)
    assert cycle.states(9.95) == (GREEN, RED, RED, RED)
    assert cycle.states(10.05) == (YELLOW, RED, RED, RED)
    assert cycle.states(13.05) == (RED, RED, RED, RED)
    assert cycle.states(15.05) == (RED, GREEN, RED, RED)
    assert cycle.states(59.95) == (RED,) * 4 and cycle.states(60.05) == (GREEN, RED, RED, RED)
    # Every controller gets the same share: 10 s green, 3 s yellow per period.
    timeline = np.array(_timeline(cycle, 0.05, cycle.period))
    for k in range(4):
        assert np.sum(timeline[:, k] == GREEN) == 100 and np.sum(timeline[:, k] == YELLOW) == 30
    assert np.sum((timeline == RED).all(axis=1)) == 4 * 20  # 2 s all-red after each approach


def test_offset_shifts_the_phase_and_negative_times_wrap() -> None:
    shifted = JunctionCycle(3, offset=15.0)
    assert shifted.states(0.0) == (RED, GREEN, RED)
    assert shifted.states(-15.0) == (GREEN, RED, RED)
    assert shifted.state(2, 26.0) == YELLOW  # 41 s into the 45 s cycle: controller 2's yellow
    assert shifted.states(30.0) == (GREEN, RED, RED)  # 45 s: one period, controller 0 again


def test_seeded_offsets_differ_between_seeds_and_repeat_for_a_seed() -> None:
    junctions = {f"j{i}": 2 + i % 3 for i in range(12)}
    a, b = junction_cycles(0, junctions), junction_cycles(1, junctions)
    assert a == junction_cycles(0, junctions)
    assert all(0.0 <= c.offset < c.period for c in a.values())
    assert sum(a[j].offset != b[j].offset for j in junctions) == len(junctions)
    # A junction's offset does not depend on which other junctions exist.
    assert junction_cycles(0, {"j5": junctions["j5"]})["j5"] == a["j5"]
    assert junction_offset(0, "j5", a["j5"].period) == a["j5"].offset


def test_bad_cycles_are_refused() -> None:
    with pytest.raises(ValueError, match="at least one controller"):
        JunctionCycle(0)
    with pytest.raises(ValueError, match="stage times"):
        JunctionCycle(2, green=0.0)
