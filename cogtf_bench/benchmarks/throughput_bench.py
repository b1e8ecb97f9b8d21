"""`cogtf-bench bench throughput`: training samples/s and closed-loop simulated s per wall s of a
model row on this machine, each candidate speed-up against today's baseline, side by side in one
run.

Training (:func:`run_train_throughput`).

Candidates are cumulative (each adds one change to the one before, ``compile`` to
``channels_last``), so every ratio shows what that change brings on top:

- ``baseline``: the dataset decoded from PNG/NPZ per sample, batch 16, float32 (quick profile
  before the bench);
- ``memory``: the dataset decoded once into uint8 tensors (:class:`InMemoryDataset`);
- ``batch64``: batch 64;
- ``channels_last``: model and image/LiDAR batches in NHWC;
- ``bf16``: bfloat16 autocast on the CPU (AMX-BF16 where the CPU has it);
- ``compile`` (with ``--compile``): ``torch.compile`` of the model, on top of ``channels_last``
  in float32, not of ``bf16``: the profiles train float32, and bf16 autocast is a property of
  the CPU (10× slower than float32 on one without native bfloat16, docs/benchmarks.md).

A step is what :func:`cogtf_bench.training.loop.fit` times: the batch from the loader, forward,
loss, backward and an Adam step. Steps interleave the candidates (A B C … A B C …) so a load
change on a shared machine hits all of them alike; each figure is the median over rounds.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch
from torch.utils.data import DataLoader

from cogtf_bench.data.dataset import DrivingDataset, InMemoryDataset, collate
from cogtf_bench.models.registry import (
    architecture_of,
    build_model,
    load_model_config,
    row_heads,
)
from cogtf_bench.training.trainer import channels_last_batch, model_inputs

CANDIDATES = ("baseline", "memory", "batch64", "channels_last", "bf16", "compile")


@dataclass(frozen=True)
class Candidate:
    name: str
    in_memory: bool
    batch_size: int
    channels_last: bool
    bf16: bool
    compile: bool


def candidates(with_compile: bool = False) -> list[Candidate]:
    """The chain of the module docstring (cumulative but for ``compile``)."""
    chain = [
        Candidate("baseline", False, 16, False, False, False),
        Candidate("memory", True, 16, False, False, False),
        Candidate("batch64", True, 64, False, False, False),
        Candidate("channels_last", True, 64, True, False, False),
        Candidate("bf16", True, 64, True, True, False),
    ]
    if with_compile:
        chain.append(Candidate("compile", True, 64, True, False, True))
    return chain


@dataclass
class ThroughputRow:
    candidate: Candidate
    rates: list[float]  # samples/s per round

    @property
    def rate(self) -> float:
        return statistics.median(self.rates)


def _stepper(model: torch.nn.Module, arch: str, cand: Candidate) -> Callable[[dict], None]:
    net = torch.compile(model) if cand.compile else model
    optimizer = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], lr=1e-4)

    def step(batch: dict[str, Any]) -> None:
        if cand.channels_last:
            batch = channels_last_batch(batch)
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=cand.bf16):
            outputs = net(**model_inputs(arch, batch))
            loss = model.loss(outputs, batch)["loss"]
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()

    return step


def _forever(loader: DataLoader):
    if len(loader) == 0:
        raise ValueError("the training split is smaller than one batch; collect more data")
    while True:
        yield from loader


def run_train_throughput(
    data_root: str | Path,
    agent: str = "transfuser",
    profile: str = "quick",
    samples: int = 256,
    rounds: int = 3,
    threads: int = 2,
    with_compile: bool = False,
    log: Callable[[str], None] = print,
) -> tuple[list[ThroughputRow], float]:
    """Samples/s of every candidate (``samples`` per round, after two warm-up steps) and the
    one-off seconds :class:`InMemoryDataset` took to decode the training split."""
    torch.set_num_threads(threads)
    config = load_model_config(agent, profile)
    arch = config.architecture
    disk = DrivingDataset(data_root, "train", image_size=config.image_size,
                          lidar_size=getattr(config, "lidar_size", None),
                          with_semantic="ss" in row_heads(config),
                          with_lidar=architecture_of(config).lidar)  # fmt: skip
    started = time.perf_counter()
    memory = InMemoryDataset(disk)
    cache_s = time.perf_counter() - started
    log(f"decoded {len(memory)} training frames into memory in {cache_s:.1f} s")
    chain = candidates(with_compile)
    states = []
    for cand in chain:
        torch.manual_seed(0)
        model = build_model(config).train()
        if cand.channels_last:
            model = model.to(memory_format=torch.channels_last)
        states.append((model, _stepper(model, arch, cand)))
    rows = [ThroughputRow(c, []) for c in chain]
    feeds = []
    for row, (_, step) in zip(rows, states, strict=True):
        cand = row.candidate
        loader = DataLoader(memory if cand.in_memory else disk, batch_size=cand.batch_size,
                            shuffle=True, collate_fn=collate,
                            drop_last=len(memory) > cand.batch_size,
                            generator=torch.Generator().manual_seed(0))  # fmt: skip
        batches = _forever(loader)
        for _ in range(2):  # warm-up (allocator; compile traces here), not timed
            step(next(batches))
        feeds.append(batches)
    # Step-level interleaving (A B C … A B C …): on a shared machine a load change hits every
    # candidate alike; a round is about `samples` samples of each.
    for round_ in range(rounds):
        spent = [0.0] * len(rows)
        done = [0] * len(rows)
        cycles = -(-samples // min(r.candidate.batch_size for r in rows))
        for cycle in range(cycles):
            for i, (row, (_, step)) in enumerate(zip(rows, states, strict=True)):
                # Large-batch candidates step less often, spread evenly over the round.
                if done[i] >= min(samples, samples * (cycle + 1) / cycles):
                    continue
                start = time.perf_counter()
                step(next(feeds[i]))  # loading timed too: that is the disk candidate's cost
                spent[i] += time.perf_counter() - start
                done[i] += row.candidate.batch_size
        for i, row in enumerate(rows):
            row.rates.append(done[i] / spent[i])
            log(
                f"round {round_ + 1}/{rounds} {row.candidate.name:14s} {row.rates[-1]:7.1f} samples/s"
            )
    return rows, cache_s


def report_lines(rows: list[ThroughputRow]) -> list[str]:
    base = rows[0].rate
    return [f"{r.candidate.name:14s} {r.rate:7.1f} samples/s  ×{r.rate / base:5.2f} vs baseline  "
            f"(rounds: {', '.join(f'{x:.1f}' for x in r.rates)})" for r in rows]  # fmt: skip


# --- Closed loop ------------------------------------------------------------------------------

CLOSED_LOOP = (
    # (name, ModelAgent keyword arguments): cumulative, as the training chain.
    ("every step (baseline)", {"inference_every": 1, "skip_sensors": False, "bf16": False}),
    ("every 2nd step", {"inference_every": 2, "skip_sensors": False, "bf16": False}),
    ("+ sensors skipped between", {"inference_every": 2, "skip_sensors": True, "bf16": False}),
    ("+ bf16", {"inference_every": 2, "skip_sensors": True, "bf16": True}),
)


@dataclass
class ClosedLoopRow:
    name: str
    simulated_s: float
    wall_s: float

    @property
    def rate(self) -> float:
        return self.simulated_s / self.wall_s


def run_closed_loop_throughput(
    profile: str = "quick",
    seconds: float = 20.0,
    rounds: int = 2,
    threads: int = 2,
    route: str = "3",
    log: Callable[[str], None] = print,
) -> list[ClosedLoopRow]:
    """Simulated s per wall s of TransFuser (fresh weights: they do not change the cost) on a
    Town05 Long route for each :data:`CLOSED_LOOP` option, rounds interleaved, summed."""
    import tempfile

    from cogtf_bench.benchmarks.evaluate_bench import drive_timed
    from cogtf_bench.configuration import to_mapping

    torch.set_num_threads(threads)
    config = load_model_config("transfuser", profile)
    rows = [ClosedLoopRow(name, 0.0, 0.0) for name, _ in CLOSED_LOOP]
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "transfuser.pt"
        torch.manual_seed(0)
        torch.save({"model": build_model(config).state_dict(), "model_config": to_mapping(config)},
                   path)  # fmt: skip
        for round_ in range(rounds):
            for row, (_, options) in zip(rows, CLOSED_LOOP, strict=True):
                simulated, wall = drive_timed("transfuser", path, seconds, route, **options)
                row.simulated_s += simulated
                row.wall_s += wall
                log(
                    f"round {round_ + 1}/{rounds} {row.name:24s} {simulated / wall:5.2f} simulated s per wall s"
                )
    return rows


def closed_loop_lines(rows: list[ClosedLoopRow]) -> list[str]:
    base = rows[0].rate
    return [f"{r.name:24s} {r.rate:6.2f} simulated s per wall s  ×{r.rate / base:5.2f} vs baseline"
            for r in rows]  # fmt: skip
