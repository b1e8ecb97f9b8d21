"""What every executor's worker processes share (cogtf_bench/executor.py, ray_executor.py): how a
worker process starts, and the handler that stands in for a job whose worker died."""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

from cogtf_bench.interrupts import ignore_in_worker

LostHandler = Callable[[Any, str], Any]  # (job, message) -> the result that stands in for it


def init_worker(threads: int) -> None:
    """Set up a worker process: its share of the CPU threads, and interrupts left to the parent."""
    ignore_in_worker()
    # Before torch is imported in the worker: busy-waiting OpenMP teams in as many workers as
    # cores make every forward pass crawl (measured 5-20x slower); passive waiting and a share of
    # the cores each keep the workers from fighting.
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    os.environ.setdefault("OMP_NUM_THREADS", str(threads))
    os.environ.setdefault("MKL_NUM_THREADS", str(threads))


RETRIES = 1  # how often a job whose worker died is run again, on a fresh worker


def lost_result(job: Any, message: str, on_lost: LostHandler | None) -> Any:
    """What stands in for ``job`` after its last retry died too: ``on_lost``'s result, or an
    error naming the job when the caller has no stand-in."""
    if on_lost is None:
        raise RuntimeError(f"job {job!r}: {message}")
    return on_lost(job, message)
