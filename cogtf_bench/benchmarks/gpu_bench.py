"""`cogtf-bench bench gpu`: is the paper profile ready for a GPU, and what would it cost?

In one run (≈ 8 min on one GPU at paper size), on CUDA when there is one, else on the CPU at the
size asked for (the fallback the tests exercise):

1. training samples/s with mixed precision (on CUDA bfloat16 autocast where the GPU supports it,
   else float16 + GradScaler, as the training loop; bfloat16 on the CPU) for TransFuser and ours (``cogtf``), synthetic batches of the paper's batch size;
2. batch-1 inference FPS of every model row (models/latency.py, under autocast on CUDA);
3. one DistributedDataParallel step under ``torchrun`` (``--nproc_per_node 1``; NCCL on CUDA,
   gloo on the CPU), the path ``cogtf-bench train`` takes under torchrun;
4. the profile's projected GPU hours per stage, from 1–2 and the profile's sizes
   (:func:`projection`).
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from dataclasses import dataclass, field
from typing import Any

import torch

from cogtf_bench.models.latency import example_inputs, example_targets, measure_latency
from cogtf_bench.models.registry import (
    architecture_of,
    build_model,
    list_model_configs,
    load_model_config,
)

TRAIN_ROWS = ("transfuser", "cogtf")
# Paper-profile sizes the projection uses (docs/benchmarks.md: collection ≈125k frames; training
# 30 epochs; aux nets 40 epochs; evaluation 32 + 10 routes × 3 repetitions, ≈ 85 s of simulated
# time per short route and ≈ 1.9 h for all long routes at 6 m/s).
PAPER_FRAMES = 125_000
PAPER_EPOCHS = 30
AUX_EPOCHS = 40
EVAL_SIMULATED_S = 3 * (32 * 85.0 + 6800.0)
STEP_HZ = 20.0


@dataclass
class GpuBenchResult:
    device: str
    profile: str
    train_samples_per_s: dict[str, float] = field(default_factory=dict)
    fps: dict[str, float] = field(default_factory=dict)
    ddp: dict[str, Any] = field(default_factory=dict)
    hours: dict[str, float] = field(default_factory=dict)

    def lines(self) -> list[str]:
        out = [f"device: {self.device}, model profile {self.profile}"]
        out += [f"train {k:12s} {v:8.1f} samples/s (mixed precision)"
                for k, v in self.train_samples_per_s.items()]  # fmt: skip
        out += [f"infer {k:16s} {v:8.1f} FPS (batch 1)" for k, v in self.fps.items()]
        out.append(f"torchrun DDP step: {'ok' if self.ddp.get('ok') else 'FAILED'} "
                   f"({self.ddp.get('backend')}, {self.ddp.get('seconds', float('nan')):.1f} s) "
                   f"{self.ddp.get('error', '')}".rstrip())  # fmt: skip
        unit = "GPU h" if "CPU" not in self.device else "h on this CPU (paper sizes would be more)"
        out += [f"projected {k:22s} {v:8.2f} {unit}" for k, v in self.hours.items()]
        return out


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def measure_amp_training(
    name: str, profile: str, batch: int, steps: int, device: torch.device
) -> float:
    """Samples/s of forward + loss + backward + Adam under mixed precision, synthetic batches."""
    config = load_model_config(name, profile)
    model = build_model(config).to(device).train()
    optimizer = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], lr=1e-4)
    cuda = device.type == "cuda"
    # As the training loop (training/loop.py autocast_settings): bfloat16 where the GPU has it.
    dtype = torch.float16 if cuda and not torch.cuda.is_bf16_supported() else torch.bfloat16
    scaler = torch.amp.GradScaler(device.type, enabled=dtype == torch.float16)
    inputs = example_inputs(config, batch, device)
    targets = example_targets(config, batch, device)
    if architecture_of(config).knobs:  # the auxiliary heads' losses, as in training
        inputs["with_heads"] = True
    elapsed = 0.0
    for i in range(steps + 2):  # two warm-up steps (cuDNN autotune, allocator)
        _sync(device)
        start = time.perf_counter()
        with torch.autocast(device.type, dtype=dtype):
            loss = model.loss(model(**inputs), targets)["loss"]
        optimizer.zero_grad(set_to_none=True)
        scaler.scale(loss).backward()
        scaler.step(optimizer)
        scaler.update()
        _sync(device)
        if i >= 2:
            elapsed += time.perf_counter() - start
    return batch * steps / elapsed


def measure_fps(
    profile: str, device: torch.device, iters: int, rows: list[str] | None = None
) -> dict[str, float]:
    """Batch-1 FPS of every model row, or of ``rows`` (autocast float16 on CUDA, float32 on the
    CPU)."""
    fps = {}
    for name in rows or list_model_configs():
        config = load_model_config(name, profile)
        with torch.autocast("cuda", dtype=torch.float16, enabled=device.type == "cuda"):
            ms = measure_latency(config, 1, warmup=3, iters=iters, device=device)
        fps[name] = 1000.0 / ms
    return fps


def ddp_step(timeout_s: float = 300.0) -> dict[str, Any]:
    """One training step of a model under ``torchrun --nproc_per_node 1`` (a child process)."""
    command = [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node",
               "1", "-m", "cogtf_bench.benchmarks.ddp_step"]  # fmt: skip
    env = {**os.environ, "OMP_NUM_THREADS": os.environ.get("OMP_NUM_THREADS", "1")}
    start = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout_s, env=env)
    except subprocess.TimeoutExpired:
        return {"ok": False, "error": f"timed out after {timeout_s:.0f} s", "backend": "?"}
    seconds = time.perf_counter() - start
    lines = [line for line in done.stdout.splitlines() if line.startswith("DDP_STEP ")]
    if done.returncode != 0 or not lines:
        tail = (done.stderr or done.stdout).strip().splitlines()[-1:] or ["no output"]
        return {"ok": False, "error": tail[0], "backend": "?", "seconds": seconds}
    fields = dict(part.split("=", 1) for part in lines[-1].split()[1:])
    return {"ok": True, "backend": fields["backend"], "world": int(fields["world"]),
            "loss": float(fields["loss"]), "seconds": seconds}  # fmt: skip


def projection(train: dict[str, float], fps: dict[str, float], seeds: int = 3) -> dict[str, float]:
    """GPU hours of the paper profile's stages, from measured rates.

    Training: frames × epochs / samples/s per row (rows other than the two measured take
    TransFuser's rate; the fusion rows sit between the two) × seeds. Auxiliary networks: at the
    TransFuser rate (a lower bound: both are smaller). Evaluation: the network's share of the
    closed loop (every 2nd step, batch 1) — the simulator runs on the CPU beside it.
    """
    rows = list(fps)
    base = train.get("transfuser", float("nan"))
    per_row = {r: PAPER_FRAMES * PAPER_EPOCHS / train.get(r, base) / 3600.0 for r in rows}
    steps = EVAL_SIMULATED_S * STEP_HZ / 2
    return {
        "training (all rows)": seeds * sum(per_row.values()),
        "training TransFuser": per_row.get("transfuser", float("nan")),
        "auxiliary networks": 2 * PAPER_FRAMES * AUX_EPOCHS / base / 3600.0,
        "evaluation (network)": seeds * sum(steps / f / 3600.0 for f in fps.values()),
    }


def run_gpu_bench(
    profile: str | None = None,
    batch: int | None = None,
    steps: int = 20,
    iters: int = 20,
    with_ddp: bool = True,
    rows: list[str] | None = None,
    log=print,
) -> GpuBenchResult:
    """The four measurements of the module docstring; ``profile`` defaults to paper on CUDA and
    quick on the CPU, ``batch`` to the paper's 10 (CPU: 4)."""
    cuda = torch.cuda.is_available()
    device = torch.device("cuda" if cuda else "cpu")
    profile = profile or ("paper" if cuda else "quick")
    batch = batch or (10 if cuda else 4)
    name = (
        torch.cuda.get_device_name(device) if cuda else f"CPU ({torch.get_num_threads()} threads)"
    )
    result = GpuBenchResult(name, profile)
    for row in TRAIN_ROWS:
        result.train_samples_per_s[row] = measure_amp_training(row, profile, batch, steps, device)
        log(f"train {row}: {result.train_samples_per_s[row]:.1f} samples/s")
    result.fps = measure_fps(profile, device, iters, rows)
    log(f"inference: {len(result.fps)} rows")
    if with_ddp:
        result.ddp = ddp_step()
    result.hours = projection(result.train_samples_per_s, result.fps)
    return result
