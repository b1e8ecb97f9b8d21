"""Executors: how independent jobs (route runs of collection and evaluation) are dispatched.

A job is a picklable object; a job function is a module-level function ``fn(job) -> result``.
The local process pool is the default. libsumo allows one simulation per process, so workers are
processes (spawned, not forked: a parent holding a SUMO simulation must not leak it into its
children), and a worker keeps its environment between jobs of the same town.

A cluster executor implements the same two methods (``map_unordered`` and ``close``) and can be
passed wherever an executor is taken; scoring and results files never see how jobs ran
(``--executor ray``: cogtf_bench/execution/ray_executor.py, docs/cluster.md).

``on_lost(job, message) -> result`` stands in for the result of a job whose worker process died
under it (SUMO taking it down, the OOM killer, a node lost) on its retry too (workers.py); the
inline executor, which cannot lose a worker without losing the caller, ignores it. ``close()``
after a map that was not run to its end (an interrupt, an exception in the caller) stops the
workers at once instead of letting them finish (cogtf_bench/execution/interrupts.py).
"""

from __future__ import annotations

import multiprocessing
import os
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from multiprocessing.connection import wait
from multiprocessing.pool import ExceptionWithTraceback
from typing import Any, Protocol, TypeVar

from cogtf_bench.configuration import ConfigError
from cogtf_bench.execution.workers import RETRIES, LostHandler, init_worker, lost_result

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


def threads_per_worker(workers: int) -> int:
    """CPU threads each of ``workers`` processes may use without oversubscribing the machine."""
    cores = (
        len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    )
    return max(1, cores // max(workers, 1))


def _serve(connection, threads: int) -> None:
    """A local worker process: runs the parent's ``(fn, job)`` pairs until the pipe closes."""
    init_worker(threads)
    while True:
        try:
            fn, job = connection.recv()
        except EOFError:
            return
        try:
            reply = (True, fn(job))
        except Exception as error:  # the job function's own error: raised again in the parent
            reply = (False, ExceptionWithTraceback(error, error.__traceback__))
        connection.send(reply)


class LocalProcessExecutor:
    """``workers`` spawned processes, each running one job at a time; results stream back as
    they finish. A job whose process dies under it (SUMO taking it down, the OOM killer) is
    retried once on a fresh process, then ``on_lost`` stands in for it (workers.py)."""

    def __init__(self, workers: int, retries: int = RETRIES) -> None:
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.workers, self.retries, self.lost_workers = workers, retries, 0
        self._context = multiprocessing.get_context("spawn")
        self._threads = threads_per_worker(workers)
        self._slots = [self._start() for _ in range(workers)]
        self._unfinished = False

    def _start(self) -> tuple[Any, Any]:
        parent, child = self._context.Pipe()
        process = self._context.Process(target=_serve, args=(child, self._threads), daemon=True)
        process.start()
        child.close()  # only the worker holds its end: its death reads as EOF here
        return process, parent

    def _send(self, slot: int, fn: Callable[[Any], Any], job: Any) -> None:
        try:
            self._slots[slot][1].send((fn, job))
        except (BrokenPipeError, ConnectionResetError):  # it died while idle: not the job's fault
            self._replace(slot)
            self._slots[slot][1].send((fn, job))

    def _replace(self, slot: int) -> str:
        process, connection = self._slots[slot]
        connection.close()
        process.join(timeout=5)
        self._slots[slot] = self._start()
        return f"worker process died (exit code {process.exitcode})"

    def map_unordered(
        self, fn: Callable[[J], R], jobs: Iterable[J], on_lost: LostHandler | None = None
    ) -> Iterator[tuple[J, R]]:
        queue = deque(enumerate(jobs))
        attempts: dict[int, int] = {}
        busy: dict[int, tuple[int, Any]] = {}  # slot -> (job number, job)
        self._unfinished = True
        while queue or busy:
            for slot in range(self.workers):
                if slot not in busy and queue:
                    busy[slot] = queue.popleft()
                    self._send(slot, fn, busy[slot][1])
            ready = set(wait([self._slots[slot][1] for slot in busy]))
            for slot in [s for s in list(busy) if self._slots[s][1] in ready]:
                number, job = busy.pop(slot)
                try:
                    ok, payload = self._slots[slot][1].recv()
                except (EOFError, ConnectionResetError):
                    self.lost_workers += 1
                    message = self._replace(slot)
                    attempts[number] = attempts.get(number, 0) + 1
                    if attempts[number] <= self.retries:
                        queue.appendleft((number, job))
                    else:
                        yield job, lost_result(job, f"worker lost twice: {message}", on_lost)
                    continue
                if not ok:
                    raise payload
                yield job, payload
        self._unfinished = False

    def close(self) -> None:
        """Let the workers exit; terminate them at once if a map was left unfinished."""
        for process, connection in self._slots:
            if self._unfinished:
                process.terminate()  # SIGTERM: the worker and its in-process SUMO end at once
            connection.close()  # an idle worker reads EOF and returns
        for process, _ in self._slots:
            process.join(timeout=10)
            if process.is_alive():
                process.kill()
                process.join()
        self._slots = []


EXECUTORS = ("local", "ray")


def make_executor(workers: int, kind: str = "local", address: str | None = None) -> Executor:
    """An executor of ``workers`` workers: ``local`` (inline for one worker, a process pool
    otherwise) or ``ray`` (one Ray actor per worker; ``address`` None starts a local Ray,
    ``auto`` or ``HOST:PORT`` joins a running cluster, docs/cluster.md)."""
    if kind == "ray":
        from cogtf_bench.execution.ray_executor import RayExecutor

        return RayExecutor(workers, address)
    if kind != "local":
        raise ConfigError(f"executor {kind!r} is not one of {', '.join(EXECUTORS)}")
    if address is not None:
        raise ConfigError("--address is for --executor ray; drop it or add --executor ray")
    return InlineExecutor() if workers <= 1 else LocalProcessExecutor(workers)
