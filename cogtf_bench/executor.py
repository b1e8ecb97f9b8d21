"""Executors: how independent jobs (route runs of collection and evaluation) are dispatched.

A job is a picklable object; a job function is a module-level function ``fn(job) -> result``.
The local process pool is the default. libsumo allows one simulation per process, so workers are
processes (spawned, not forked: a parent holding a SUMO simulation must not leak it into its
children), and a worker keeps its environment between jobs of the same town.

A cluster executor implements the same two methods (``map_unordered`` and ``close``) and can be
passed wherever an executor is taken; scoring and results files never see how jobs ran
(``--executor ray``: cogtf_bench/ray_executor.py, docs/cluster.md).

``on_lost(job, message) -> result`` stands in for the result of a job whose worker process died
under it (a node lost, a worker killed) after the executor's retry; executors that cannot lose a
worker without losing the caller ignore it. ``close()`` after a map that was not run to its end
(an interrupt, an exception in the caller) stops the workers at once instead of letting them
finish (cogtf_bench/interrupts.py).
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterable, Iterator
from typing import Any, Protocol, TypeVar

from cogtf_bench.configuration import ConfigError
from cogtf_bench.workers import LostHandler, init_worker

J = TypeVar("J")
R = TypeVar("R")


class Executor(Protocol):
    """Runs ``fn`` over jobs and yields ``(job, result)`` pairs as they finish (any order)."""

    def map_unordered(
        self, fn: Callable[[J], R], jobs: Iterable[J], on_lost: LostHandler | None = None
    ) -> Iterator[tuple[J, R]]: ...

    def close(self) -> None: ...


class InlineExecutor:
    """Runs jobs one after the other in this process (debugging, tests, one worker)."""

    def map_unordered(
        self, fn: Callable[[J], R], jobs: Iterable[J], on_lost: LostHandler | None = None
    ) -> Iterator[tuple[J, R]]:
        for job in jobs:
            yield job, fn(job)

    def close(self) -> None:
        """Nothing to release."""


def _call(packed: tuple[Callable[[Any], Any], Any]) -> tuple[Any, Any]:
    fn, job = packed
    return job, fn(job)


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
            processes=workers, initializer=init_worker, initargs=(threads_per_worker(workers),)
        )

    def map_unordered(
        self, fn: Callable[[J], R], jobs: Iterable[J], on_lost: LostHandler | None = None
    ) -> Iterator[tuple[J, R]]:
        # on_lost is unused: multiprocessing.Pool replaces a dead worker but loses its job.
        self._unfinished = True
        yield from self._pool.imap_unordered(_call, ((fn, job) for job in jobs), chunksize=1)
        self._unfinished = False

    def close(self) -> None:
        """Wait for the workers to exit; terminate them if a map was left unfinished."""
        if getattr(self, "_unfinished", False):
            self._pool.terminate()  # SIGTERM: each worker and its in-process SUMO end at once
        else:
            self._pool.close()
        self._pool.join()


EXECUTORS = ("local", "ray")


def make_executor(workers: int, kind: str = "local", address: str | None = None) -> Executor:
    """An executor of ``workers`` workers: ``local`` (inline for one worker, a process pool
    otherwise) or ``ray`` (one Ray actor per worker; ``address`` None starts a local Ray,
    ``auto`` or ``HOST:PORT`` joins a running cluster, docs/cluster.md)."""
    if kind == "ray":
        from cogtf_bench.ray_executor import RayExecutor

        return RayExecutor(workers, address)
    if kind != "local":
        raise ConfigError(f"executor {kind!r} is not one of {', '.join(EXECUTORS)}")
    if address is not None:
        raise ConfigError("--address is for --executor ray; drop it or add --executor ray")
    return InlineExecutor() if workers <= 1 else LocalProcessExecutor(workers)
