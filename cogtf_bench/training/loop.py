"""The one training loop, shared by `cogtf-bench train` and `cogtf-bench train-aux`.

:func:`fit` trains a :class:`Task` — a module, its datasets and its loss — with Adam/AdamW, an
optional per-epoch scheduler, validation every epoch, a CSV log (and TensorBoard event files when
the ``tensorboard`` package is importable), plain progress lines, and a checkpoint per epoch:

- ``<out_dir>/last.pt`` after every epoch, ``<out_dir>/best.pt`` when the validation metric
  ``Task.select`` (default the loss; the waypoint L1 ``wp`` for waypoint models, as both released
  codes choose) is the lowest so far, both written atomically;
- with ``slim_best``, best.pt leaves out the optimiser, scheduler, scaler and RNG states; with
  ``keep_last: false``, last.pt is removed when the run finishes and ``finished.json`` (the
  result: epochs, steps, best value, history, identity) says it is done;
- ``<out_dir>/metrics.csv``: one row per epoch (rewritten atomically from the checkpoint's history,
  so a resumed run's CSV has no duplicate or missing rows).

Checkpoint contents (a ``torch.save`` dict)::

    format          "cogtf-checkpoint/1"
    model           state dict (frozen auxiliary networks included)
    optimizer, scheduler, scaler   their state dicts (scheduler None when ``scheduler: none``)
    epoch           epochs completed; global_step: optimiser steps taken
    best_val_loss, val_loss        lowest value of the selection metric so far, this epoch's loss
    selection       the validation metric best.pt is chosen by (``Task.select``)
    history         the metrics.csv rows
    rng             python / numpy / torch / cuda generator states (checkpoint.rng_states)
    seed, training_config          the data-order seed and the TrainingConfig mapping
    metadata        weights used, data fingerprint, software, device (Task.metadata + environment)
    ...             Task.identity: kind, agent/name, profile, model_config (see trainer/aux_training)

Exact resume: the data order of epoch ``e`` is ``torch.randperm`` seeded with ``seed + e`` alone
(a DistributedSampler, with one process too), and the checkpoint holds every RNG state as it was
after the epoch's validation, so a run resumed from ``last.pt`` takes bit-for-bit the steps an
uninterrupted one takes (on the CPU; cuDNN kernels may be nondeterministic). Under ``torchrun``
(WORLD_SIZE > 1; ``cogtf-bench train --nproc N``, training/distributed.py) the model is wrapped in
DistributedDataParallel with BatchNorm over the global batch (training/sync_batchnorm.py), rank
``r`` takes every N-th sample of the same permutation, so N processes at batch B train on the
batches one process at batch N × B trains on; the epoch's losses are averaged over every rank,
validation runs on rank 0 only and only rank 0 writes files. An interrupt keeps the last complete
epoch (cogtf_bench/execution/interrupts.py).
"""

from __future__ import annotations

import csv
import functools
import io
import json
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch
import torch.distributed as dist
import torch.nn as nn
from torch.utils.data import DataLoader, Dataset, DistributedSampler

from cogtf_bench.atomic_files import write_bytes_atomic, write_text_atomic
from cogtf_bench.configuration import ConfigError, to_mapping
from cogtf_bench.execution.interrupts import keep_on_interrupt
from cogtf_bench.execution.progress import duration, eta
from cogtf_bench.training.checkpoint import (
    environment_info,
    load_training_checkpoint,
    rng_states,
    save_checkpoint,
    seed_worker,
    set_rng_states,
)
from cogtf_bench.training.config import TrainingConfig
from cogtf_bench.training.sampling import BalancedSampler
from cogtf_bench.training.sync_batchnorm import sync_batchnorm

CHECKPOINT_FORMAT = "cogtf-checkpoint/1"
LAST, BEST, METRICS_CSV = "last.pt", "best.pt", "metrics.csv"
FINISHED = "finished.json"  # a finished run's summary where last.pt is not kept (keep_last)


class Meter:
    """Accumulates validation outputs into extra metrics (mIoU, mAP); see aux_training."""

    def update(self, outputs: dict[str, torch.Tensor], batch: dict[str, Any]) -> None:
        raise NotImplementedError

    def compute(self) -> dict[str, Any]:
        raise NotImplementedError


@dataclass
class Task:
    """What differs between training a driving model and an auxiliary network.

    model: the module; its trainable parameters are those with ``requires_grad``.
    train_set, val_set: sample datasets; collate: their batching function.
    step: ``(net, batch) → (outputs, terms)``; ``net`` is the module to call (DDP-wrapped under
        torchrun), ``batch`` is on the device; ``terms["loss"]`` is the scalar to minimise, the
        other terms are logged.
    meter: a fresh :class:`Meter` per validation (None: loss terms only).
    check: an invariant asserted before training and after every epoch (frozen networks).
    identity: stored in the checkpoint; a resumed run must match it (agent, profile, config).
    metadata: stored under the checkpoint's ``metadata``.
    select: the validation term (a key of ``terms``) that picks ``best.pt``, lower is better.
    sample_weights: per training sample, the ``balanced`` sampler's weights (training/sampling.py);
        None: each epoch shuffles the training split.
    """

    name: str
    model: nn.Module
    train_set: Dataset
    val_set: Dataset
    step: Callable[[nn.Module, dict[str, Any]], tuple[dict[str, Any], dict[str, torch.Tensor]]]
    collate: Callable | None = None
    meter: Callable[[], Meter] | None = None
    check: Callable[[nn.Module], None] | None = None
    identity: dict[str, Any] = field(default_factory=dict)
    metadata: dict[str, Any] = field(default_factory=dict)
    select: str = "loss"
    sample_weights: torch.Tensor | None = None


@dataclass
class TrainResult:
    """What :func:`fit` did. ``samples_per_second`` and ``epoch_seconds``: means over the epochs
    this call trained (all processes together), NaN when it trained none. ``model``: the
    trained module as it is in ``last.pt`` (unwrapped, on its device)."""

    out_dir: Path
    last: Path
    best: Path
    epochs: int
    global_step: int
    best_val_loss: float
    history: list[dict[str, Any]]
    samples_per_second: float
    epoch_seconds: float
    device: str
    model: nn.Module | None = None
    selection: str = "loss"


def resolve_device(name: str, local_rank: int = 0) -> torch.device:
    """``auto`` → CUDA when available, else CPU; ``cuda`` fails clearly without a GPU."""
    if name == "auto":
        name = "cuda" if torch.cuda.is_available() else "cpu"
    if name == "cuda":
        if not torch.cuda.is_available():
            raise ConfigError(
                f"device 'cuda' requested but torch {torch.__version__} sees no CUDA GPU; "
                "use --device cpu or --device auto"
            )
        return torch.device("cuda", local_rank)
    if name == "cpu":
        return torch.device("cpu")
    raise ConfigError(f"device {name!r} is not one of 'auto', 'cpu', 'cuda'")


def setup_distributed() -> tuple[int, int, int]:
    """(rank, world size, local rank); joins the process group when torchrun started us."""
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world == 1:
        return 0, 1, 0
    rank, local_rank = int(os.environ["RANK"]), int(os.environ.get("LOCAL_RANK", "0"))
    if not dist.is_initialized():
        if torch.cuda.is_available():
            torch.cuda.set_device(local_rank)
        dist.init_process_group("nccl" if torch.cuda.is_available() else "gloo")
    return rank, world, local_rank


def make_optimizer(config: TrainingConfig, params: list[nn.Parameter]) -> torch.optim.Optimizer:
    cls = torch.optim.AdamW if config.optimizer == "adamw" else torch.optim.Adam
    return cls(params, lr=config.lr, weight_decay=config.weight_decay)


def make_scheduler(config: TrainingConfig, optimizer: torch.optim.Optimizer, epochs: int):
    """Stepped once per epoch; None for ``scheduler: none``."""
    if config.scheduler == "cosine":
        return torch.optim.lr_scheduler.CosineAnnealingLR(optimizer, T_max=max(epochs, 1))
    if config.scheduler == "step":
        return torch.optim.lr_scheduler.StepLR(optimizer, config.step_epochs, config.step_gamma)
    return None


def make_loader(
    dataset: Dataset,
    config: TrainingConfig,
    collate: Callable | None,
    device: torch.device,
    *,
    shuffle: bool,
    seed: int = 0,
    epoch: int = 0,
    world: int = 1,
    rank: int = 0,
    weights: torch.Tensor | None = None,
) -> DataLoader:
    """One epoch's loader. The order depends on (seed, epoch) only, never on the global RNG;
    ``weights`` (with ``shuffle``): a weighted draw with replacement instead of a permutation."""
    # Training drops a ragged last batch: BatchNorm after global pooling fails on one sample.
    drop_last = shuffle and len(dataset) > config.batch_size
    sampler = None
    if shuffle and weights is not None:
        sampler = BalancedSampler(weights, seed, epoch, world, rank)
    elif world > 1 or shuffle:
        # One sampler for one process and for N: rank r takes every N-th index of the same
        # permutation (torch.randperm with seed + epoch), so N processes at batch B train on the
        # batches one process at batch N x B trains on (the DDP test compares them).
        sampler = DistributedSampler(
            dataset, world, rank, shuffle=shuffle, seed=seed, drop_last=drop_last
        )
        sampler.set_epoch(epoch)
    return DataLoader(
        dataset,
        batch_size=config.batch_size,
        shuffle=False,  # the sampler shuffles
        sampler=sampler,
        num_workers=config.workers,
        collate_fn=collate,
        pin_memory=device.type == "cuda",
        drop_last=drop_last,
        generator=torch.Generator().manual_seed(seed + epoch),
        worker_init_fn=seed_worker if config.workers else None,
    )


def to_device(batch: dict[str, Any], device: torch.device) -> dict[str, Any]:
    """Tensors to ``device``; lists (variable-length boxes) stay on the CPU for target encoding."""
    return {
        k: v.to(device, non_blocking=True) if isinstance(v, torch.Tensor) else v
        for k, v in batch.items()
    }


def batch_size_of(batch: dict[str, Any]) -> int:
    return int(batch["rgb"].shape[0])


_TENSORBOARD_SAID = False


def open_tensorboard(out_dir: Path, step: int, log: Callable[..., None]):
    """A SummaryWriter under ``out_dir/tensorboard``, or None (said once per process)."""
    global _TENSORBOARD_SAID
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        if not _TENSORBOARD_SAID:
            log("tensorboard is not installed: logging to metrics.csv only "
                "(pip install tensorboard for event files)")  # fmt: skip
            _TENSORBOARD_SAID = True
        return None
    return SummaryWriter(str(out_dir / "tensorboard"), purge_step=step or None)


def write_csv(path: Path, rows: list[dict[str, Any]]) -> None:
    """Scalar columns of ``rows`` (union, first-seen order) as CSV, atomically."""
    columns: list[str] = []
    for row in rows:
        columns += [k for k, v in row.items() if _scalar(v) and k not in columns]
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, columns, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_text_atomic(path, buffer.getvalue())


def _scalar(value: Any) -> bool:
    return isinstance(value, int | float | str) and not isinstance(value, bool)


def training_kept(out_dir: Path) -> str:
    """What an interrupted training run kept: the last complete epoch's checkpoint."""
    metrics = Path(out_dir) / METRICS_CSV
    if not metrics.is_file():
        return f"no epoch finished, nothing written to {out_dir}"
    with open(metrics, encoding="utf-8", newline="") as handle:
        epochs = sum(1 for _ in csv.DictReader(handle))
    return f"kept {Path(out_dir) / LAST} after {epochs} complete epoch(s)"


def _global_sums(
    sums: dict[str, torch.Tensor], samples: int, device: torch.device
) -> tuple[dict[str, torch.Tensor], int]:
    keys = sorted(sums)
    packed = torch.stack([torch.as_tensor(sums[k], dtype=torch.float64, device=device) for k in keys]
                         + [torch.tensor(float(samples), dtype=torch.float64, device=device)])  # fmt: skip
    dist.all_reduce(packed)
    return dict(zip(keys, packed[:-1], strict=True)), int(packed[-1].item())


@functools.lru_cache(maxsize=1)
def _cpu_flags() -> frozenset[str]:
    """The CPU's feature flags as Linux's /proc/cpuinfo names them (empty elsewhere); read
    once, since every validation batch asks for the autocast settings."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return frozenset()
    for line in text.splitlines():
        if line.startswith("flags"):
            return frozenset(line.partition(":")[2].split())
    return frozenset()


NATIVE_BF16_FLAGS = ("avx512_bf16", "amx_bf16")


def cpu_has_native_bfloat16() -> bool:
    """Whether this CPU has bfloat16 arithmetic instructions (x86 AVX512-BF16 or AMX-BF16).

    The quick profile's ``bf16: auto`` trains in bfloat16 autocast only then: measured 1.32× on
    top of channels_last on a Xeon (AMX) and a Zen 4 (AVX512-BF16), 0.18× of float32 on a Zen 2, where
    oneDNN emulates it (docs/benchmarks.md, "Training and closed-loop throughput"). Other
    platforms (no /proc/cpuinfo) answer False: float32, the safe choice.
    """
    return any(flag in _cpu_flags() for flag in NATIVE_BF16_FLAGS)


def autocast_settings(config: TrainingConfig, device: torch.device) -> tuple[torch.dtype, bool]:
    """(dtype, enabled) of the training autocast: on CUDA with ``amp`` bfloat16 where the GPU
    supports it (no loss scaling needed), else float16; on the CPU bfloat16 with ``bf16: true``,
    or with ``bf16: auto`` where the CPU has native bfloat16; off otherwise."""
    if device.type == "cuda":
        bf16 = torch.cuda.is_bf16_supported()
        return (torch.bfloat16 if bf16 else torch.float16), config.amp
    if device.type != "cpu":
        return torch.bfloat16, False
    enabled = config.bf16 is True or (config.bf16 == "auto" and cpu_has_native_bfloat16())
    return torch.bfloat16, enabled


@torch.no_grad()
def validate(
    task: Task, config: TrainingConfig, device: torch.device, use_amp: bool
) -> dict[str, Any]:
    """Mean loss terms over the validation split (eval mode) plus the task's meter metrics."""
    model = task.model
    model.eval()
    loader = make_loader(task.val_set, config, task.collate, device, shuffle=False)
    meter = task.meter() if task.meter else None
    sums: dict[str, float] = {}
    count = 0
    dtype, _ = autocast_settings(config, device)
    for i, batch in enumerate(loader):
        if config.max_val_batches and i >= config.max_val_batches:
            break
        batch = to_device(batch, device)
        with torch.autocast(device.type, dtype=dtype, enabled=use_amp):
            outputs, terms = task.step(model, batch)
        n = batch_size_of(batch)
        count += n
        for key, value in terms.items():
            sums[key] = sums.get(key, 0.0) + float(value) * n
        if meter is not None:
            meter.update(outputs, batch)
    metrics: dict[str, Any] = {key: value / max(count, 1) for key, value in sums.items()}
    if meter is not None:
        metrics.update(meter.compute())
    return metrics


def fit(
    task: Task,
    config: TrainingConfig,
    out_dir: str | Path,
    device: str = "auto",
    resume: bool = True,
    seed: int = 0,
    log: Callable[..., None] = print,
) -> TrainResult:
    """Train ``task`` for ``config.epochs`` epochs (continuing ``out_dir/last.pt`` if ``resume``).

    Seed the RNGs (checkpoint.seed_everything) *before* building ``task.model`` so that its
    initialisation is reproducible; ``seed`` here fixes the data order. An interrupt keeps the
    last complete epoch's checkpoint (resumed by the next run) and says so.
    """
    with keep_on_interrupt(lambda: training_kept(Path(out_dir))):
        return _fit(task, config, out_dir, device, resume, seed, log)


@dataclass
class _Run:
    """The state one :func:`fit` call carries from stage to stage."""

    task: Task
    config: TrainingConfig
    out_dir: Path
    seed: int
    say: Callable[..., None]
    rank: int
    world: int
    local_rank: int
    device: torch.device
    model: nn.Module
    params: list[nn.Parameter]
    optimizer: torch.optim.Optimizer
    scheduler: Any
    scaler: torch.amp.GradScaler
    amp_dtype: torch.dtype
    use_amp: bool
    net: nn.Module | None = None
    writer: Any = None
    start_epoch: int = 0
    step: int = 0
    best_val: float = math.inf
    history: list[dict[str, Any]] = field(default_factory=list)
    rates: list[float] = field(default_factory=list)
    durations: list[float] = field(default_factory=list)

    @property
    def main(self) -> bool:
        return self.rank == 0

    @property
    def last_path(self) -> Path:
        return self.out_dir / LAST


def _fit(task, config, out_dir, device, resume, seed, log) -> TrainResult:
    if resume and (done := _finished_result(task, config, Path(out_dir), device, log)):
        return done
    run = _prepare(task, config, Path(out_dir), device, seed, log)
    if run.use_amp:  # say it: the precision changes the numbers a run gives
        run.say(f"[{task.name}] {str(run.amp_dtype).removeprefix('torch.')} autocast on "
                f"{run.device.type}")  # fmt: skip
    if resume and run.last_path.is_file():
        _resume(run)
    epochs = config.epochs
    if run.start_epoch >= epochs:
        run.say(f"[{task.name}] already trained {run.start_epoch}/{epochs} epochs in {run.out_dir}")
    run.net = run.model
    if run.world > 1:
        run.net = nn.parallel.DistributedDataParallel(
            run.model, device_ids=[run.local_rank] if run.device.type == "cuda" else None
        )
    run.writer = open_tensorboard(run.out_dir, run.step, run.say) if run.main else None
    for epoch in range(run.start_epoch, epochs):
        lr = run.optimizer.param_groups[0]["lr"]
        sums, samples, epoch_seconds = _train_epoch(run, epoch)
        if run.scheduler is not None:
            run.scheduler.step()
        if run.world > 1:  # the epoch's training terms over every rank's samples, not rank 0's
            sums, samples = _global_sums(sums, samples, run.device)
        row: dict[str, Any] = {"epoch": epoch + 1, "step": run.step, "lr": lr}
        row.update({f"train_{k}": float(v) / max(samples, 1) for k, v in sums.items()})
        if run.world > 1:
            dist.barrier()
        if run.main:
            _finish_epoch(run, epoch, row, samples, epoch_seconds)
        if run.world > 1:
            dist.barrier()
        if task.check:
            task.check(run.model)
    if run.writer is not None:
        run.writer.close()
    _finish_run(run)
    return _result(run)


def _prepare(task, config, out_dir, device, seed, log) -> _Run:
    """Processes, device, model, optimiser, scheduler and loss scaler of a fresh run."""
    rank, world, local_rank = setup_distributed()
    device_ = resolve_device(device, local_rank)
    if config.threads:
        torch.set_num_threads(config.threads)
    model = task.model.to(device_)
    if world > 1:  # normalise by the global batch, as one process would (sync_batchnorm.py)
        model = sync_batchnorm(model, device_)
    params = [p for p in model.parameters() if p.requires_grad]
    optimizer = make_optimizer(config, params)
    scheduler = make_scheduler(config, optimizer, config.epochs)
    amp_dtype, use_amp = autocast_settings(config, device_)
    # Loss scaling is for float16 only: bfloat16 has float32's exponent range.
    scaler = torch.amp.GradScaler(device_.type, enabled=use_amp and amp_dtype == torch.float16)
    if task.check:
        task.check(model)
    return _Run(
        task=task,
        config=config,
        out_dir=out_dir,
        seed=seed,
        say=log if rank == 0 else (lambda *_: None),
        rank=rank,
        world=world,
        local_rank=local_rank,
        device=device_,
        model=model,
        params=params,
        optimizer=optimizer,
        scheduler=scheduler,
        scaler=scaler,
        amp_dtype=amp_dtype,
        use_amp=use_amp,
    )


def _resume(run: _Run) -> None:
    """Continue ``last.pt``: weights, optimiser, scheduler, scaler, counters and RNG states."""
    last_path, task = run.last_path, run.task
    ckpt = load_training_checkpoint(last_path)
    for key, value in task.identity.items():
        if ckpt.get(key) != value:
            raise ConfigError(
                f"{last_path} was written by a different run ({key} differs: "
                f"{ckpt.get(key)!r} vs {value!r}); pass another output folder or resume=False "
                "(--no-resume) to start over"
            )
    run.model.load_state_dict(ckpt["model"])
    run.optimizer.load_state_dict(ckpt["optimizer"])
    if run.scheduler is not None and ckpt.get("scheduler") is not None:
        run.scheduler.load_state_dict(ckpt["scheduler"])
    run.scaler.load_state_dict(ckpt["scaler"])
    run.start_epoch, run.step = ckpt["epoch"], ckpt["global_step"]
    run.best_val, run.history = ckpt["best_val_loss"], ckpt["history"]
    set_rng_states(ckpt["rng"])
    run.say(f"[{task.name}] resumed {last_path}: {run.start_epoch} epoch(s) done, step {run.step}")


def _train_epoch(run: _Run, epoch: int) -> tuple[dict[str, torch.Tensor], int, float]:
    """One epoch's optimiser steps: (summed loss terms × samples, samples, seconds)."""
    task, config = run.task, run.config
    loader = make_loader(task.train_set, config, task.collate, run.device, shuffle=True,
                         seed=run.seed, epoch=epoch, world=run.world, rank=run.rank,
                         weights=task.sample_weights)  # fmt: skip
    n_steps = len(loader)
    if config.max_steps_per_epoch:
        n_steps = min(n_steps, config.max_steps_per_epoch)
    run.model.train()
    sums: dict[str, torch.Tensor] = {}  # summed on the device: no per-step GPU sync
    samples = 0
    start = time.perf_counter()
    for i, batch in enumerate(loader):
        if i >= n_steps:
            break
        batch = to_device(batch, run.device)
        with torch.autocast(run.device.type, dtype=run.amp_dtype, enabled=run.use_amp):
            _, terms = task.step(run.net, batch)
        run.optimizer.zero_grad(set_to_none=True)
        run.scaler.scale(terms["loss"]).backward()
        if config.grad_clip:
            run.scaler.unscale_(run.optimizer)
            nn.utils.clip_grad_norm_(run.params, config.grad_clip)
        run.scaler.step(run.optimizer)
        run.scaler.update()
        run.step += 1
        n = batch_size_of(batch)
        samples += n
        for key, value in terms.items():
            sums[key] = sums.get(key, 0.0) + value.detach().float() * n
        if run.main and ((i + 1) % config.log_every == 0 or i + 1 == n_steps):
            _log_progress(run, epoch, i, n_steps, sums, samples, time.perf_counter() - start)
    return sums, samples, time.perf_counter() - start


def _log_progress(run: _Run, epoch: int, i: int, n_steps: int, sums, samples: int,
                  elapsed: float) -> None:  # fmt: skip
    """The progress line after step ``i`` (0-based) of ``n_steps``; train/loss to TensorBoard."""
    epochs = run.config.epochs
    mean = {k: float(v) / samples for k, v in sums.items()}
    extra = ", ".join(f"{k} {v:.4f}" for k, v in mean.items() if k != "loss")
    run.say(f"[{run.task.name}] epoch {epoch + 1}/{epochs} step {i + 1}/{n_steps} "
            f"loss {mean['loss']:.4f}{f' ({extra})' if extra else ''} "
            f"{samples * run.world / elapsed:.1f} samples/s "
            f"epoch eta {duration(elapsed / (i + 1) * (n_steps - i - 1))}, "
            f"run {eta(i + 1, n_steps * (epochs - epoch), elapsed)} (training steps)")  # fmt: skip
    if run.writer is not None:
        run.writer.add_scalar("train/loss", mean["loss"], run.step)


def _finish_epoch(run: _Run, epoch: int, row: dict[str, Any], samples: int,
                  epoch_seconds: float) -> None:  # fmt: skip
    """Rank 0 after an epoch: validate, pick best, write the checkpoints, CSV and logs."""
    task = run.task
    val = validate(task, run.config, run.device, run.use_amp)
    row.update({f"val_{k}": v for k, v in val.items()})
    row["epoch_seconds"] = epoch_seconds
    row["samples_per_second"] = samples / max(epoch_seconds, 1e-9)
    run.rates.append(row["samples_per_second"])
    run.durations.append(epoch_seconds)
    run.history.append(row)
    if task.select not in val:
        raise ConfigError(f"{task.name}: no validation term {task.select!r} to select "
                          f"best.pt by (terms: {', '.join(sorted(val))})")  # fmt: skip
    is_best = val[task.select] < run.best_val
    run.best_val = min(run.best_val, val[task.select])
    checkpoint = _checkpoint(run, epoch, val)
    buffer = io.BytesIO()
    torch.save(checkpoint, buffer)  # serialised once: last.pt (and best.pt unless slim)
    write_bytes_atomic(run.last_path, buffer.getvalue())
    if is_best and run.config.slim_best:
        save_checkpoint(run.out_dir / BEST, slim_checkpoint(checkpoint))
    elif is_best:
        write_bytes_atomic(run.out_dir / BEST, buffer.getvalue())
    write_csv(run.out_dir / METRICS_CSV, run.history)
    if run.writer is not None:
        for key, value in row.items():
            if _scalar(value) and not isinstance(value, str):
                run.writer.add_scalar(f"epoch/{key}", value, run.step)
        run.writer.flush()
    shown = ", ".join(
        f"{k} {v:.4f}" for k, v in row.items() if k.startswith("val_") and isinstance(v, float)
    )
    run.say(f"[{task.name}] epoch {epoch + 1}/{run.config.epochs} done in "
            f"{duration(epoch_seconds)} ({row['samples_per_second']:.1f} samples/s): {shown}"
            f"{' (best)' if is_best else ''} → {run.last_path}")  # fmt: skip


def _checkpoint(run: _Run, epoch: int, val: dict[str, Any]) -> dict[str, Any]:
    """The checkpoint dict after ``epoch`` (0-based); the module docstring lists its fields."""
    return {
        "format": CHECKPOINT_FORMAT,
        **run.task.identity,
        "model": run.model.state_dict(),
        "optimizer": run.optimizer.state_dict(),
        "scheduler": run.scheduler.state_dict() if run.scheduler is not None else None,
        "scaler": run.scaler.state_dict(),
        "epoch": epoch + 1,
        "global_step": run.step,
        "best_val_loss": run.best_val,
        "val_loss": val["loss"],
        "selection": run.task.select,
        "history": run.history,
        "rng": rng_states(),
        "seed": run.seed,
        "training_config": to_mapping(run.config),
        "metadata": {
            **run.task.metadata,
            "environment": {
                **environment_info(run.device),
                "world_size": run.world,
                "autocast": str(run.amp_dtype).removeprefix("torch.") if run.use_amp else "off",
            },
            "val": val,
        },
    }


RESUME_ONLY_KEYS = ("optimizer", "scheduler", "scaler", "rng")


def slim_checkpoint(checkpoint: dict[str, Any]) -> dict[str, Any]:
    """``checkpoint`` without what only a resume needs (``RESUME_ONLY_KEYS``): what best.pt
    holds with ``slim_best`` — weights, identity, config, metadata and history."""
    return {k: v for k, v in checkpoint.items() if k not in RESUME_ONLY_KEYS}


def _finish_run(run: _Run) -> None:
    """With ``keep_last: false``: write finished.json (what a rerun reports) and remove last.pt."""
    if run.config.keep_last or not run.main or not run.last_path.is_file():
        return
    done = {"epochs": run.config.epochs, "global_step": run.step, "best_val_loss": run.best_val,
            "selection": run.task.select, "history": run.history, **run.task.identity}  # fmt: skip
    write_text_atomic(run.out_dir / FINISHED, json.dumps(done, indent=1, default=str))
    run.last_path.unlink()


def _finished_result(task: Task, config: TrainingConfig, out_dir: Path, device, say):
    """The result of a run finished earlier (finished.json, no last.pt), or None."""
    path = out_dir / FINISHED
    if not path.is_file() or (out_dir / LAST).is_file():
        return None
    done = json.loads(path.read_text(encoding="utf-8"))
    for key, value in task.identity.items():
        if done.get(key) != json.loads(json.dumps(value, default=str)):
            raise ConfigError(f"{path} was written by a different run ({key} differs); pass "
                              "another output folder or resume=False (--no-resume) to start over")  # fmt: skip
    if done["epochs"] < config.epochs:
        raise ConfigError(f"{out_dir} finished {done['epochs']} epoch(s) and kept no last.pt to "
                          f"continue to {config.epochs}; pass --no-resume to train it anew")  # fmt: skip
    say(f"[{task.name}] already trained {done['epochs']}/{config.epochs} epochs in {out_dir}")
    return TrainResult(out_dir=out_dir, last=out_dir / LAST, best=out_dir / BEST,
                       epochs=done["epochs"], global_step=done["global_step"],
                       best_val_loss=done["best_val_loss"], history=done["history"],
                       samples_per_second=math.nan, epoch_seconds=math.nan, device=str(device),
                       model=None, selection=done["selection"])  # fmt: skip


def _result(run: _Run) -> TrainResult:
    rates, durations = run.rates, run.durations
    return TrainResult(
        out_dir=run.out_dir,
        last=run.last_path,
        best=run.out_dir / BEST,
        epochs=max(run.config.epochs, run.start_epoch),
        global_step=run.step,
        best_val_loss=run.best_val,
        history=run.history,
        samples_per_second=sum(rates) / len(rates) if rates else math.nan,
        epoch_seconds=sum(durations) / len(durations) if durations else math.nan,
        device=str(run.device),
        model=run.model,
        selection=run.task.select,
    )
