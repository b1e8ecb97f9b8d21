"""What every executor's worker processes share (cogtf_bench/execution/executor.py, ray_executor.py): how a
worker process starts, the handler that stands in for a job whose worker died, and the one
object a worker keeps between jobs (its environment, for evaluation its agent too)."""

from __future__ import annotations

import os
from collections.abc import Callable, Hashable
from typing import Any

from cogtf_bench.execution.interrupts import ignore_in_worker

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


# What this worker process keeps between jobs: one slot, so a job that needs something else (an
# environment of another town, another agent) releases the old one first (libsumo runs one
# simulation per process).
_HELD: dict[str, Any] = {}


def worker_resource(key: Hashable, build: Callable[[], Any], close: Callable[[Any], None]) -> Any:
    """The object this process keeps for jobs with ``key`` (e.g. an environment and its agent):
    the one held when the key matches, else the held one is released (``close`` of its own
    call) and ``build()`` makes the new one. Jobs of one key in a row reuse it."""
    if "key" not in _HELD or _HELD["key"] != key:
        release_worker_resource()
        value = build()
        _HELD.update(key=key, value=value, close=close)
    return _HELD["value"]


def release_worker_resource() -> None:
    """Close and forget what this process keeps (a crashed job's environment, the end of a run)."""
    held = dict(_HELD)
    _HELD.clear()
    if "value" in held:
        held["close"](held["value"])
