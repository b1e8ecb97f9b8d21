"""One DistributedDataParallel training step of TransFuser (quick size on the CPU, paper size on
CUDA), run by ``cogtf-bench bench gpu`` under ``torchrun``; prints one ``DDP_STEP`` line."""

from __future__ import annotations

import torch
import torch.distributed as dist
import torch.nn as nn

from cogtf_bench.models.latency import example_inputs, example_targets
from cogtf_bench.models.registry import build_model, load_model_config
from cogtf_bench.training.loop import resolve_device, setup_distributed


def main() -> None:
    rank, world, local_rank = setup_distributed()
    device = resolve_device("auto", local_rank)
    if not dist.is_initialized():  # the trainer skips the group at WORLD_SIZE 1; DDP needs one
        dist.init_process_group("nccl" if device.type == "cuda" else "gloo")
    config = load_model_config("transfuser", "paper" if device.type == "cuda" else "quick")
    model = build_model(config).to(device).train()
    net = nn.parallel.DistributedDataParallel(
        model, device_ids=[local_rank] if device.type == "cuda" else None
    )
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-4)
    inputs = example_inputs(config, 2, device)
    loss = model.loss(net(**inputs), example_targets(config, 2, device))["loss"]
    optimizer.zero_grad(set_to_none=True)
    loss.backward()  # DDP all-reduces the gradients here
    optimizer.step()
    if rank == 0:
        backend = dist.get_backend() if dist.is_initialized() else "none"
        print(f"DDP_STEP backend={backend} world={world} loss={float(loss):.6f}", flush=True)
    if dist.is_initialized():
        dist.destroy_process_group()


if __name__ == "__main__":
    main()
