"""Inference latency and training throughput of every model config (``cogtf-bench bench models``).

Latency is batch-1 inference in eval mode under ``torch.inference_mode`` — the frozen auxiliary
networks run inside the model, so SS-fusion rows include the SS network's cost as the paper's
Table 1 does; auxiliary heads are training-only and cost nothing. The value is the median over
``iters`` timed calls after ``warmup`` untimed ones, in milliseconds. Training throughput is
forward + loss + backward + Adam step in train mode, samples per second.
"""

from __future__ import annotations

import time
from dataclasses import replace

import torch

from cogtf_bench.models.registry import (
    ModelConfig,
    architecture_of,
    build_model,
    list_model_configs,
    load_model_config,
    model_row_name,
)
from cogtf_bench.models.transfuser import LossWeights, TransFuserConfig, count_parameters
from cogtf_bench.sensors.camera import CameraConfig
from cogtf_bench.sensors.tl_view import TL_VIEW_SIZES, tl_view_camera

TL_VIEW_QUICK_SIZE = tl_view_camera(CameraConfig(), TL_VIEW_SIZES["quick"]).size  # (160, 400)


def example_inputs(
    config: ModelConfig,
    batch: int,
    device: str | torch.device = "cpu",
    tl_view_size: tuple[int, int] = TL_VIEW_QUICK_SIZE,
) -> dict:
    """Random inputs with the observation's shapes and ranges (docs/design.md §3); with a
    ``tl_view`` (``tl_view_size`` (h, w) px: the quick view's 160 × 400 by default) for a row
    whose TL detector reads the TL view."""
    g = torch.Generator().manual_seed(0)
    size = config.image_size
    lidar = getattr(config, "lidar_size", size)
    inputs = {
        "image": torch.rand(batch, 3, size, size, generator=g) * 255.0,
        "lidar": torch.rand(batch, 2, lidar, lidar, generator=g),
        "speed": torch.rand(batch, generator=g) * 8.0,
        "target_point": torch.randn(batch, 2, generator=g) * 10.0,
        "command": torch.randint(0, 6, (batch,), generator=g),
    }
    if "command" not in architecture_of(config).inputs:
        inputs.pop("command")
    if getattr(config, "reads_tl_view", False):
        inputs["tl_view"] = torch.rand(batch, 3, *tl_view_size, generator=g) * 255.0
    return {k: v.to(device) for k, v in inputs.items()}


def example_targets(config: ModelConfig, batch: int, device: str | torch.device = "cpu") -> dict:
    g = torch.Generator().manual_seed(1)
    size = config.image_size
    if architecture_of(config).output == "control":
        targets = {
            "control": torch.rand(batch, 3, generator=g),
            "speed": torch.rand(batch, generator=g),
        }
    else:
        targets = {
            "waypoints": torch.randn(batch, getattr(config, "pred_len", 4), 2, generator=g),
            "tl_state": torch.randint(0, 2, (batch,), generator=g),
            "semantics": torch.randint(0, 19, (batch, size, size), generator=g),
        }
    return {k: v.to(device) for k, v in targets.items()}


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def measure_latency(
    config: ModelConfig,
    batch: int = 1,
    warmup: int = 3,
    iters: int = 10,
    device: str | torch.device = "cpu",
    model: torch.nn.Module | None = None,
) -> float:
    """Median inference time of one forward pass at ``batch``, ms."""
    device = torch.device(device)
    model = (model or build_model(config)).to(device).eval()
    inputs = example_inputs(config, batch, device)
    times = []
    with torch.inference_mode():
        for i in range(warmup + iters):
            _sync(device)
            start = time.perf_counter()
            model(**inputs)
            _sync(device)
            if i >= warmup:
                times.append((time.perf_counter() - start) * 1000.0)
    return sorted(times)[len(times) // 2]


def measure_training(
    config: ModelConfig,
    batch: int = 8,
    warmup: int = 1,
    iters: int = 3,
    device: str | torch.device = "cpu",
) -> float:
    """Training samples/s: forward + loss + backward + Adam step (median step time)."""
    device = torch.device(device)
    model = build_model(config).to(device).train()
    params = [p for p in model.parameters() if p.requires_grad]
    optimizer = torch.optim.Adam(params, lr=1e-4)
    inputs = example_inputs(config, batch, device)
    targets = example_targets(config, batch, device)
    times = []
    for i in range(warmup + iters):
        _sync(device)
        start = time.perf_counter()
        loss = model.loss(model(**inputs), targets)["loss"]
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        _sync(device)
        if i >= warmup:
            times.append(time.perf_counter() - start)
    return batch / sorted(times)[len(times) // 2]


def _inference_key(config: ModelConfig) -> ModelConfig:
    """Configs that differ only in training-only parts share one inference graph."""
    if isinstance(config, TransFuserConfig):
        return replace(config, aux_heads="none", loss_weights=LossWeights())
    return config


def bench_models(
    profile: str = "paper",
    names: list[str] | None = None,
    warmup: int = 2,
    iters: int = 5,
    train_batch: int = 4,
    train_iters: int = 2,
    device: str | torch.device = "cpu",
    verbose: bool = True,
) -> list[dict]:
    """Latency (batch 1), FPS, ratio to TransFuser and training samples/s for every model row.

    Rows whose configs differ only in training-only heads share one latency measurement (their
    inference graph is identical). ``train_iters = 0`` skips the training measurement.
    """
    names = names or list_model_configs()
    if "transfuser" in names:  # the baseline first: every ratio refers to it
        names = ["transfuser"] + [n for n in names if n != "transfuser"]
    cache: dict[ModelConfig, float] = {}
    rows = []
    baseline = None
    for name in names:
        config = load_model_config(name, profile)
        model = build_model(config)
        key = _inference_key(config)
        if key not in cache:
            cache[key] = measure_latency(config, 1, warmup, iters, device, model=model)
        ms = cache[key]
        if name == "transfuser":
            baseline = ms
        row = {
            "config": name,
            "row": model_row_name(name),
            "params_m": count_parameters(model) / 1e6,
            "trainable_params_m": count_parameters(model, trainable_only=True) / 1e6,
            "latency_ms": ms,
            "fps": 1000.0 / ms,
            "ratio_to_transfuser": ms / baseline if baseline else float("nan"),
            "train_samples_per_s": (
                measure_training(config, train_batch, 1, train_iters, device)
                if train_iters > 0
                else float("nan")
            ),
        }
        rows.append(row)
        if verbose:
            print(format_row(row), flush=True)
    return rows


def format_row(row: dict) -> str:
    return (
        f"{row['row']:<42} {row['params_m']:7.2f} M  {row['latency_ms']:8.1f} ms  "
        f"{row['fps']:6.1f} FPS  ×{row['ratio_to_transfuser']:.2f}  "
        f"train {row['train_samples_per_s']:6.2f} samples/s"
    )


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", default="paper", choices=("quick", "paper"))
    parser.add_argument("--threads", type=int, default=0, help="torch threads (0 = default)")
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--iters", type=int, default=5)
    parser.add_argument("--train-batch", type=int, default=4)
    parser.add_argument("--train-iters", type=int, default=2)
    parser.add_argument("--device", default="cpu")
    args = parser.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    bench_models(
        args.profile,
        warmup=args.warmup,
        iters=args.iters,
        train_batch=args.train_batch,
        train_iters=args.train_iters,
        device=args.device,
    )
