"""Several trainings (model rows, training seeds) sharing one device at once.

One paper-size TransFuser at the paper's batch 10 leaves a large GPU mostly idle (kernel-launch
bound, issue 23), so the study can run ``train_concurrent`` trainings side by side, each in its own
spawned process. Each process fixes its torch CPU threads (``threads``) before it trains, and
every training seeds itself (checkpoint.seed_everything), so a training's weights do not depend
on which others run beside it or how the OS schedules them: they are bit for bit those of
:func:`~cogtf_bench.training.trainer.train` run alone with the same ``threads`` on the same
device (tests/test_training_concurrent.py compares them on the CPU).
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class TrainJob:
    """One :func:`~cogtf_bench.training.trainer.train` call: its positional arguments and its
    keyword options (picklable: no ``log``; the worker prints with a ``[row seed s]`` prefix)."""

    agent: str
    data_root: str
    out_dir: str
    options: dict[str, Any] = field(default_factory=dict)

    @property
    def label(self) -> str:
        return f"{Path(self.agent).stem} seed {self.options.get('seed', 0)}"


def threads_for(concurrent: int, cores: int | None = None) -> int:
    """torch CPU threads of each of ``concurrent`` trainings: the machine's cores shared."""
    return max(1, (cores or os.cpu_count() or 1) // max(concurrent, 1))


def with_threads(job: TrainJob, threads: int) -> TrainJob:
    """``job`` with its TrainingConfig's ``threads`` set (an override: the row's settings stay)."""
    overrides = {**(job.options.get("overrides") or {}), "threads": threads}
    return TrainJob(job.agent, job.data_root, job.out_dir, {**job.options, "overrides": overrides})


def _run_job(job: TrainJob) -> tuple[str, float, str]:
    """Worker process: train one job; (best.pt, best validation value, selection metric)."""
    from cogtf_bench.training.trainer import train

    def log(*parts: Any) -> None:
        print(f"   [{job.label}]", *parts, flush=True)

    result = train(job.agent, job.data_root, job.out_dir, log=log, **job.options)
    return str(result.best), float(result.best_val_loss), result.selection


def train_concurrently(
    jobs: list[TrainJob], concurrent: int, log: Callable[..., None] = print
) -> list[str]:
    """Train ``jobs``, ``concurrent`` at a time in spawned processes (on Python ≥ 3.11 a fresh
    interpreter per job; every job seeds all its generators itself either way); returns each
    job's best.pt, in order.

    Give every job the same ``threads`` override (:func:`with_threads`): the thread count fixes
    the floating-point reduction order, so it is what makes the result reproducible alone."""
    # ProcessPoolExecutor, not multiprocessing.Pool: its workers are not daemons, so a training
    # may start its own DataLoader workers.
    context = multiprocessing.get_context("spawn")
    fresh = {"max_tasks_per_child": 1} if sys.version_info >= (3, 11) else {}
    workers = max(1, min(concurrent, len(jobs)))
    with ProcessPoolExecutor(workers, mp_context=context, **fresh) as pool:
        pending = [pool.submit(_run_job, job) for job in jobs]
        best = []
        for number, (job, handle) in enumerate(zip(jobs, pending, strict=True), start=1):
            path, value, selection = handle.result()
            log(f"   ({number}/{len(jobs)}) {job.label}: best {path} (val {selection} {value:.4f})")
            best.append(path)
    return best
