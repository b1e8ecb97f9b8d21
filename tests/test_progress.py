"""Progress ETAs and the interrupt line (their pieces; the real runs are in test_interrupt.py)."""

import signal

import pytest

from cogtf_bench.execution.interrupts import Interrupted, interrupted_line, keep_on_interrupt
from cogtf_bench.execution.progress import duration, eta


def test_durations_and_etas_read_as_the_cli_prints_them():
    assert duration(42.9) == "42s" and duration(190) == "3m10s" and duration(7500) == "2h05m"
    assert eta(0, 10, 5.0) == "eta ?"
    assert eta(2, 10, 60.0) == "eta 4m00s"  # 30 s per item, 8 to go
    assert eta(10, 10, 60.0) == "eta 0s"


def test_the_innermost_stage_says_what_was_kept():
    with (
        pytest.raises(Interrupted) as caught,
        keep_on_interrupt(lambda: "outer"),
        keep_on_interrupt(lambda: "kept 3 runs"),
    ):
        raise Interrupted(signal.SIGTERM)
    line, code = interrupted_line(caught.value)
    assert code == 143
    assert line == "interrupted by SIGTERM: kept 3 runs; rerun the same command to resume"


def test_a_plain_keyboard_interrupt_is_a_sigint():
    with pytest.raises(Interrupted) as caught, keep_on_interrupt(lambda: "kept nothing"):
        raise KeyboardInterrupt
    assert interrupted_line(caught.value) == (
        "interrupted by SIGINT: kept nothing; rerun the same command to resume",
        130,
    )
