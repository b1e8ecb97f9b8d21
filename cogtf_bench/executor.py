"""Executors: how independent jobs (route runs of collection and evaluation) are dispatched.

A job is a picklable object; a job function is a module-level function ``fn(job) -> result``.
The local process pool is the default. libsumo allows one simulation per process, so workers are
processes (spawned, not forked: a parent holding a SUMO simulation must not leak it into its
children), and a worker keeps its environment between jobs of the same town.

A cluster executor implements the same two methods (``map_unordered`` and ``close``) and can be
passed wherever an executor is taken; scoring and results files never see how jobs ran.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterable, Iterator
from typing import Any, Protocol, TypeVar

J = TypeVar("J")
R = TypeVar("R")


class Executor(Protocol):
    """Runs ``fn`` over jobs and yields ``(job, result)`` pairs as they finish (any order)."""

    def map_unordered(self, fn: Callable[[J], R], jobs: Iterable[J]) -> Iterator[tuple[J, R]]: ...

    def close(self) -> None: ...


class InlineExecutor:
    """Runs jobs one after the other in this process (debugging, tests, one worker)."""

    def map_unordered(self, fn: Callable[[J], R], jobs: Iterable[J]) -> Iterator[tuple[J, R]]:
        for job in jobs:
            yield job, fn(job)

    def close(self) -> None:
        """Nothing to release."""


def _call(packed: tuple[Callable[[Any], Any], Any]) -> tuple[Any, Any]:
    fn, job = packed
    return job, fn(job)


def _init_worker(threads: int) -> None:
    # Before torch is imported in the worker: busy-waiting OpenMP teams in as many workers as
    # cores make every forward pass crawl (measured 5-20x slower); passive waiting and a share of
    # the cores each keep the workers from fighting.
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    os.environ.setdefault("OMP_NUM_THREADS", str(threads))
    os.environ.setdefault("MKL_NUM_THREADS", str(threads))


def threads_per_worker(workers: int) -> int:
    """CPU threads each of ``workers`` processes may use without oversubscribing the machine."""
    cores = (
        len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    )
    return max(1, cores // max(workers, 1))


class LocalProcessExecutor:
    """A pool of ``workers`` spawned processes; each job runs in one of them."""

    def __init__(self, workers: int) -> None:
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.workers = workers
        self._pool = multiprocessing.get_context("spawn").Pool(
            processes=workers, initializer=_init_worker, initargs=(threads_per_worker(workers),)
        )

    def map_unordered(self, fn: Callable[[J], R], jobs: Iterable[J]) -> Iterator[tuple[J, R]]:
        yield from self._pool.imap_unordered(_call, ((fn, job) for job in jobs), chunksize=1)

    def close(self) -> None:
        self._pool.close()
        self._pool.join()


def make_executor(workers: int) -> InlineExecutor | LocalProcessExecutor:
    """The default executor: inline for one worker, a local process pool otherwise."""
    return InlineExecutor() if workers <= 1 else LocalProcessExecutor(workers)
