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


class LocalProcessExecutor:
    """A pool of ``workers`` spawned processes; each job runs in one of them."""

    def __init__(self, workers: int) -> None:
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.workers = workers
        self._pool = multiprocessing.get_context("spawn").Pool(
            processes=workers, maxtasksperchild=None
        )

    def map_unordered(self, fn: Callable[[J], R], jobs: Iterable[J]) -> Iterator[tuple[J, R]]:
        yield from self._pool.imap_unordered(_call, ((fn, job) for job in jobs), chunksize=1)

    def close(self) -> None:
        self._pool.close()
        self._pool.join()


def make_executor(workers: int) -> InlineExecutor | LocalProcessExecutor:
    """The default executor: inline for one worker, a local process pool otherwise."""
    return InlineExecutor() if workers <= 1 else LocalProcessExecutor(workers)
