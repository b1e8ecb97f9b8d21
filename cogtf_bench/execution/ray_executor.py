"""The Ray executor (``--executor ray``): route runs of collection and evaluation on a Ray cluster.

Each worker is a Ray actor, a process of its own, so each holds one SUMO (libsumo allows one per
process) and keeps its environment and agent between jobs of the same town, as a local pool worker
does. Jobs go to idle actors one at a time and results stream back as they finish
(:meth:`RayExecutor.map_unordered`), so the caller writes its results file or manifest after every
job, exactly as with the local pool: resume and crash records do not depend on the executor.

A job whose actor dies under it (a node lost, a worker killed, SUMO taking the process down) is
retried once on a fresh actor; if that one dies too, the caller's ``on_lost(job, message)`` stands
in for the result (evaluation: a "Failed - Simulation crashed" record). An exception raised by
the job function itself is not a lost worker: it is raised here, as the local pool raises it.

Ray is optional (``pip install "cogtf-bench[cluster]"``); docs/cluster.md has the cluster commands
and what must be shared between the nodes.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from cogtf_bench.configuration import ConfigError
from cogtf_bench.execution.workers import RETRIES, LostHandler, init_worker, lost_result


def import_ray():
    """The ``ray`` module, or a one-line error naming the extra that installs it."""
    try:
        import ray
    except ImportError:
        raise ConfigError(
            "--executor ray needs Ray: pip install 'cogtf-bench[cluster]' (or ray[default])"
        ) from None
    return ray


class _Worker:
    """The body of a Ray actor: one process that runs jobs (and keeps its SUMO between them)."""

    def __init__(self, threads: int) -> None:
        init_worker(threads)

    def run(self, fn: Callable[[Any], Any], job: Any) -> Any:
        return fn(job)

    def pid(self) -> int:
        return os.getpid()


class RayExecutor:
    """``workers`` Ray actors (each one CPU). ``address`` None starts a private local Ray with
    ``workers`` CPUs (stopped again by :meth:`close`); ``"auto"`` or ``"HOST:PORT"`` joins a
    running cluster (``ray start --head``). ``workers`` < 1 on a cluster: one per cluster CPU."""

    def __init__(self, workers: int, address: str | None = None, retries: int = RETRIES) -> None:
        ray = import_ray()
        self._ray = ray
        self._started = False
        if not ray.is_initialized():
            # ray.init installs a SIGTERM handler that exits at once; keep ours (interrupts.py),
            # which stops the actors and says what was kept.
            sigterm = signal.getsignal(signal.SIGTERM)
            try:
                if address is None:
                    ray.init(num_cpus=max(workers, 1), include_dashboard=False)
                    self._started = True
                else:
                    ray.init(address=address)
            finally:
                if threading.current_thread() is threading.main_thread():
                    signal.signal(signal.SIGTERM, sigterm)
        if workers < 1:
            workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        self.workers = workers
        self.retries = retries
        self._actor_class = ray.remote(num_cpus=1, max_restarts=0)(_Worker)
        self._idle: list[Any] = []
        self._busy: dict[Any, Any] = {}  # object ref -> actor
        self.lost_workers = 0

    def _new_actor(self):
        # One CPU thread per actor: Ray schedules one actor per CPU of the cluster.
        return self._actor_class.remote(1)

    def map_unordered(
        self, fn: Callable[[Any], Any], jobs: Iterable[Any], on_lost: LostHandler | None = None
    ) -> Iterator[tuple[Any, Any]]:
        """Run ``fn(job)`` on the actors; yields ``(job, result)`` as each finishes."""
        ray = self._ray
        queue = deque(enumerate(jobs))
        attempts: dict[int, int] = {}
        running: dict[Any, tuple[int, Any]] = {}
        while len(self._idle) + len(self._busy) < min(self.workers, len(queue)):
            self._idle.append(self._new_actor())
        while queue or running:
            while queue and self._idle:
                number, job = queue.popleft()
                actor = self._idle.pop()
                ref = actor.run.remote(fn, job)
                self._busy[ref] = actor
                running[ref] = (number, job)
            (ref,), _ = ray.wait(list(running), num_returns=1)
            number, job = running.pop(ref)
            actor = self._busy.pop(ref)
            try:
                result = ray.get(ref)
            except ray.exceptions.RayTaskError as error:  # fn raised: the caller's bug, not a loss
                self._idle.append(actor)
                raise error.as_instanceof_cause() from None
            except (ray.exceptions.RayActorError, ray.exceptions.WorkerCrashedError) as error:
                self.lost_workers += 1
                self._kill(actor)
                self._idle.append(self._new_actor())
                attempts[number] = attempts.get(number, 0) + 1
                if attempts[number] <= self.retries:
                    queue.appendleft((number, job))
                    continue
                message = f"worker lost twice: {type(error).__name__}: {error}".splitlines()[0]
                yield job, lost_result(job, message, on_lost)
                continue
            self._idle.append(actor)
            yield job, result

    def _kill(self, actor) -> None:
        with contextlib.suppress(Exception):  # already gone: nothing to stop
            self._ray.kill(actor, no_restart=True)

    def close(self) -> None:
        """Stop every actor at once (their SUMOs end with them); stop Ray if this started it."""
        for actor in [*self._idle, *self._busy.values()]:
            self._kill(actor)
        self._idle, self._busy = [], {}
        if self._started:
            self._ray.shutdown()
            self._started = False
