"""`cogtf-bench bench throughput`'s closed loop (cogtf_bench/benchmarks/throughput_bench.py) runs
every option on real SUMO and a real quick TransFuser; its figures are speeds, not asserted."""

from __future__ import annotations

import pytest

from cogtf_bench.benchmarks.throughput_bench import (
    CLOSED_LOOP,
    closed_loop_lines,
    run_closed_loop_throughput,
)


@pytest.mark.slow
def test_closed_loop_drives_every_option_for_the_asked_time():
    lines: list[str] = []
    rows = run_closed_loop_throughput("quick", seconds=1.0, rounds=1, threads=1, log=lines.append)
    assert [row.name for row in rows] == [name for name, _ in CLOSED_LOOP]
    for row in rows:
        assert row.simulated_s == pytest.approx(1.0, abs=0.06) and row.wall_s > 0
    assert len(lines) == len(CLOSED_LOOP)
    assert closed_loop_lines(rows)[0].endswith("× 1.00 vs baseline")
