"""Checkpoint files: atomic writes, RNG state capture/restore, and what a run records about
its inputs (dataset fingerprint, software, device).

A checkpoint is one ``torch.save`` dict (keys: see :func:`cogtf_bench.training.loop.fit`); it is
serialised to memory and renamed into place, so a reader never sees a half-written file and an
interrupted save leaves the previous ``last.pt`` intact.
"""

from __future__ import annotations

import io
import os
import platform
import random
from pathlib import Path
from typing import Any

import numpy as np
import torch

from cogtf_bench.atomic_files import write_bytes_atomic
from cogtf_bench.configuration import ConfigError
from cogtf_bench.data.format import MANIFEST, sha256_of


def save_checkpoint(path: str | Path, payload: dict[str, Any]) -> Path:
    """``torch.save`` ``payload`` to ``path`` atomically (temporary name + rename)."""
    buffer = io.BytesIO()
    torch.save(payload, buffer)
    return write_bytes_atomic(path, buffer.getvalue())


def load_training_checkpoint(path: str | Path) -> dict[str, Any]:
    """A checkpoint written by :func:`save_checkpoint`, on the CPU, errors naming the file.

    ``weights_only=False``: the RNG states hold numpy arrays and Python tuples. Only load
    checkpoints you wrote (pickle).
    """
    path = Path(path)
    try:
        return torch.load(path, map_location="cpu", weights_only=False)
    except Exception as error:  # noqa: BLE001 - any unreadable file gets the same message
        raise ConfigError(
            f"checkpoint {path} is unreadable ({error}); delete it or train with resume=False"
        ) from None


def rng_states() -> dict[str, Any]:
    """Every random generator a training step draws from: Python, numpy, torch CPU, CUDA."""
    return {
        "python": random.getstate(),
        "numpy": np.random.get_state(),
        "torch": torch.get_rng_state(),
        "cuda": torch.cuda.get_rng_state_all() if torch.cuda.is_available() else [],
    }


def set_rng_states(states: dict[str, Any]) -> None:
    """Restore :func:`rng_states` (CUDA states only when this machine has the same GPUs)."""
    random.setstate(states["python"])
    np.random.set_state(states["numpy"])
    torch.set_rng_state(states["torch"])
    cuda = states.get("cuda") or []
    if cuda and torch.cuda.is_available() and len(cuda) == torch.cuda.device_count():
        torch.cuda.set_rng_state_all(cuda)


def seed_everything(seed: int) -> None:
    """Seed Python, numpy and torch (all devices) and ask for deterministic kernels: model
    initialisation, dropout and every kernel's result follow from ``seed``.

    ``use_deterministic_algorithms(warn_only=True)``: an op without a deterministic kernel warns
    instead of failing (none on the CPU paths we use); cuDNN autotuning is off, and cuBLAS gets
    the workspace setting its deterministic mode needs (before its first use). Results are
    bit-identical for the same machine, torch build and thread count; a different
    ``threads`` setting may change floating-point reduction order.
    """
    os.environ.setdefault("CUBLAS_WORKSPACE_CONFIG", ":4096:8")
    random.seed(seed)
    np.random.seed(seed % 2**32)
    torch.manual_seed(seed)
    torch.use_deterministic_algorithms(True, warn_only=True)
    torch.backends.cudnn.deterministic = True
    torch.backends.cudnn.benchmark = False


def seed_worker(worker_id: int) -> None:
    """DataLoader ``worker_init_fn``: each worker's Python and numpy generators follow torch's
    per-worker seed (itself drawn from the loader's seeded generator), not the fork's copy."""
    seed = torch.initial_seed() % 2**32
    random.seed(seed)
    np.random.seed(seed)


def dataset_fingerprint(root: str | Path, train_frames: int, val_frames: int) -> dict[str, Any]:
    """What data a run saw: the manifest's checksum and the frames per split."""
    root = Path(root)
    return {
        "root": str(root.resolve()),
        "manifest_sha256": sha256_of(root / MANIFEST),
        "train_frames": train_frames,
        "val_frames": val_frames,
    }


def environment_info(device: torch.device) -> dict[str, Any]:
    """Software and hardware a run used."""
    info = {
        "torch": torch.__version__,
        "python": platform.python_version(),
        "device": str(device),
        "cpu_threads": torch.get_num_threads(),
    }
    if device.type == "cuda":
        info["gpu"] = torch.cuda.get_device_name(device)
    return info
