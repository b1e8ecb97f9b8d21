"""What a study will write, before it writes it: the disk estimate every ``cogtf-bench
benchmark`` prints (and refuses to start on when it does not fit), from the profile alone.

Sizes (bytes) per part, from the profile's settings and the models' parameter counts:

- data: recorded frames ≈ metres of every planned route run × ``FRAMES_PER_METRE`` (the paper
  collection: ≈ 125k frames over 124.6 km, `cogtf-bench bench collect`), each
  ``DISK_BYTES_PER_FRAME`` (PNG camera + PNG semantics + compressed LiDAR counts + measurements,
  measured on a paper-profile route: 3.3 MB for 68 frames);
- decoded copies (``in_memory``): per frame 3·S² (rgb) + 2·L² (LiDAR counts, uint8) or 8·L²
  (a resized BEV, float32) + S² (semantics) + 64 (scalars), one copy per set of keys the rows
  read, or one in all with ``decode_all``; counted on the file system of ``decoded_dir``;
- checkpoints: per training 4 bytes a parameter for best.pt (×3 with the Adam moments unless
  ``slim_best``) and ×3 for last.pt — of every run when ``keep_last``, else of the
  ``train_concurrent`` runs in flight at once.
"""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from pathlib import Path

FRAMES_PER_METRE = 125_000 / 124_572  # paper collection: frames (bench collect) / planned metres
DISK_BYTES_PER_FRAME = 48_912  # paper profile, town01_short route 1: 3,326,042 B / 68 frames
SCALAR_BYTES = 64  # speed, target point, command, waypoints, tl state, control per frame
ADAM_FACTOR = 3  # weights + Adam's two moments, float32 each
GB = 1e9


@dataclass(frozen=True)
class Need:
    """Bytes one part of the study will hold at once on the file system holding ``where``."""

    part: str
    bytes: float
    where: Path


def _existing(path: Path) -> Path:
    """``path`` or its nearest existing parent (where the free space is asked)."""
    path = path.resolve()
    while not path.exists():
        path = path.parent
    return path


def _folder_bytes(path: Path) -> int:
    """Bytes of the files under ``path`` (0 when it does not exist)."""
    if not path.exists():
        return 0
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file() and not f.is_symlink())


def collection_frames(collection: str) -> float:
    """Frames the collection profile records (≈ planned metres × ``FRAMES_PER_METRE``)."""
    import tempfile

    from cogtf_bench.benchmarks.collect_bench import _keypoint_length
    from cogtf_bench.data.collection import load_collection_profile, plan_jobs
    from cogtf_bench.planning.route_files import load_route_set

    with tempfile.TemporaryDirectory() as folder:
        jobs = plan_jobs(load_collection_profile(collection), Path(folder))
    lengths: dict[tuple[str, str], float] = {}
    for job in jobs:
        key = (job.key.route_set, job.key.route_id)
        if key not in lengths:
            route = next(r for r in load_route_set(key[0]) if r.id == key[1])
            lengths[key] = _keypoint_length(route)
    metres = sum(lengths[(j.key.route_set, j.key.route_id)] for j in jobs)
    return metres * FRAMES_PER_METRE


def decoded_frame_bytes(image_size: int, lidar_size: int | None, semantics: bool) -> int:
    """Bytes of one decoded frame (data.dataset.InMemoryDataset); ``lidar_size`` None: no BEV,
    256: the recorded counts (uint8), other sides: a resized float32 BEV."""
    lidar = 0 if lidar_size is None else (2 if lidar_size == 256 else 8) * lidar_size**2
    return 3 * image_size**2 + lidar + (image_size**2 if semantics else 0) + SCALAR_BYTES


def row_facts(rows: list[str], model_profile: str) -> dict[str, tuple[int, tuple]]:
    """``{row: (parameters, decode key (image, lidar side or None, semantics))}``."""
    import torch

    from cogtf_bench.models.registry import build_model, load_model_config

    facts = {}
    with torch.random.fork_rng():  # building draws initial weights: leave the caller's RNG be
        for row in rows:
            facts[row] = _row_fact(row, model_profile, build_model, load_model_config)
    return facts


def _row_fact(row: str, model_profile: str, build_model, load_model_config) -> tuple[int, tuple]:
    from cogtf_bench.models.registry import architecture_of, row_heads

    config = load_model_config(row, model_profile)
    params = sum(p.numel() for p in build_model(config).state_dict().values())
    lidar = getattr(config, "lidar_size", None) if architecture_of(config).lidar else None
    semantics = "ss" in row_heads(config)
    return params, (config.image_size, lidar, semantics)


def estimate_needs(profile, rows: list[str], frames: float | None = None) -> list[Need]:
    """What the study at ``profile`` (benchmarks.study.StudyProfile) will hold on disk; parts
    already written (the data folder's files, finished runs) are subtracted."""
    from cogtf_bench.benchmarks.study import training_configs
    from cogtf_bench.training.config import load_training_config

    config = training_configs(profile).get("model") or load_training_config(
        profile.model_profile, "model"
    )
    frames = collection_frames(profile.collection) if frames is None else frames
    data = Path(profile.data)
    needs = [Need("data", max(0.0, frames * DISK_BYTES_PER_FRAME - _folder_bytes(data)), data)]
    facts = row_facts(rows, profile.model_profile)
    if config.in_memory:
        keys = {key for _, key in facts.values()}
        if config.decode_all:  # one copy with every key at each image size
            keys = {(size, 256, True) for size, _, _ in keys}
        per_frame = sum(decoded_frame_bytes(*key) for key in keys)
        folder = Path(config.decoded_dir) if config.decoded_dir else data / ".decoded"
        needs.append(Need("decoded copies", frames * per_frame - _folder_bytes(folder), folder))
    runs = len(rows) * profile.seeds
    params = sum(p for p, _ in facts.values()) / max(len(facts), 1)
    best = 4 * params * (1 if config.slim_best else ADAM_FACTOR)
    in_flight = runs if config.keep_last else min(profile.train_concurrent, runs)
    checkpoints = runs * best + in_flight * 4 * params * ADAM_FACTOR
    needs.append(Need("checkpoints", checkpoints - _folder_bytes(Path(profile.runs)),
                      Path(profile.runs)))  # fmt: skip
    return [Need(n.part, max(0.0, n.bytes), n.where) for n in needs]


def disk_lines(needs: list[Need]) -> list[str]:
    """The estimate as printed before a study starts (GB = 10⁹ bytes)."""
    total = sum(n.bytes for n in needs)
    parts = ", ".join(f"{n.part} {n.bytes / GB:.1f} GB ({n.where})" for n in needs)
    return [f"disk estimate: {total / GB:.1f} GB still to write: {parts}"]


def check_free_space(needs: list[Need], free=None) -> None:
    """Raise :class:`~cogtf_bench.configuration.ConfigError` (one line: needed vs free bytes and
    the fix) where the parts on one file system need more than it has free. ``free``: a
    ``path → bytes`` function (default: shutil.disk_usage's free)."""
    from cogtf_bench.configuration import ConfigError

    free = free or (lambda path: shutil.disk_usage(path).free)
    by_device: dict[int, list[Need]] = {}
    for need in needs:
        by_device.setdefault(os.stat(_existing(need.where)).st_dev, []).append(need)
    for group in by_device.values():
        where = _existing(group[0].where)
        needed, available = sum(n.bytes for n in group), free(where)
        if needed > available:
            parts = " + ".join(f"{n.part} {n.bytes:,.0f}" for n in group)
            raise ConfigError(
                f"the study needs {needed:,.0f} bytes ({parts}) on the file system of {where} but "
                f"{available:,.0f} are free; free space there, or point data/runs (envs/benchmark.yaml) "
                "or decoded_dir (agents/shared/training.yaml) at a larger disk"
            )
