"""Training settings: ``agents/shared/training.yaml``, one section per profile and job.

Schema::

    quick:                 # profile (quick | paper), the same names as the model profiles
      model: {...}         # `cogtf-bench train`: every driving model row (TransFuser, variants, AIM, CILRS)
      ss: {...}            # `cogtf-bench train-aux ss`: the STDC-style segmentation network
      tl: {...}            # `cogtf-bench train-aux tl`: the traffic-light detector
      encoder: {...}       # the image encoder's pre-training (training/pretrain.py)
    paper: {...}

Each job section holds fields of :class:`TrainingConfig`; unknown keys raise
:class:`~cogtf_bench.configuration.ConfigError` naming the file and key.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from cogtf_bench.configuration import ConfigError, from_mapping, load_yaml, profile_section

TRAINING_FILE = "shared/training.yaml"  # in agents/, beside the model rows' shared bases
OLD_TRAINING_FILE = "training.yaml"  # agents/training.yaml until the move
PROFILES = ("quick", "paper", "paper-smoke")  # paper-smoke: tiny steps at paper sizes
JOBS = ("model", "ss", "tl", "encoder")


@dataclass(frozen=True)
class TrainingConfig:
    """One training job.

    epochs: passes over the training split (a resumed run continues up to this many).
    batch_size: samples per optimiser step, per process under torchrun (paper: 10).
    optimizer: ``adam`` (the paper) or ``adamw``; lr: learning rate (paper: 1e-4);
        weight_decay: Adam's L2 term, AdamW's decoupled decay.
    scheduler: ``none``, ``cosine`` (to 0 over ``epochs``) or ``step`` (lr × ``step_gamma``
        every ``step_epochs``); stepped once per epoch.
    grad_clip: max global gradient norm (0: off).
    workers: DataLoader worker processes (0: load in the main process).
    threads: torch CPU threads (0: torch's default).
    amp: mixed precision when on CUDA: bfloat16 autocast where the GPU supports it
        (``torch.cuda.is_bf16_supported()``), else float16 + GradScaler; ignored on CPU.
    bf16: bfloat16 autocast on the CPU: ``True``, ``False`` or ``"auto"`` (on where the CPU
        computes bfloat16 natively — AVX512-BF16 or AMX-BF16, training.loop.
        cpu_has_native_bfloat16 — and off elsewhere: emulated, it trains 10× slower than
        float32; docs/benchmarks.md). Ignored on CUDA (``amp`` applies there). Its numbers
        differ from float32's, so a table is reproducible per CPU family, as before.
    in_memory: decode the dataset once into memory (data.dataset.InMemoryDataset) instead of
        reading PNGs every step; driving models only.
    channels_last: model and image/LiDAR batches in NHWC memory order; driving models only.
    memory_gib: the most a decoded (``in_memory``) split may hold, GiB; a bigger one is refused
        naming this setting (the paper collection's train split: ≈ 40 GiB with its LiDAR
        counts kept as uint8, data.dataset.InMemoryDataset).
    decode_all: with ``in_memory``, decode one copy of each split with every key (rgb, LiDAR
        counts, semantics) at the row's image size, which every row (AIM, CILRS, each variant)
        reads its keys from: one ≈ 390 kB/frame copy at paper size instead of one per set of keys.
    decoded_dir: where the decoded copies are kept (None: ``<data>/.decoded``); ``/dev/shm/...``
        keeps them in RAM, shared by every concurrent training, off the disk.
    slim_best: best.pt without the optimiser, scheduler, scaler and RNG state (the weights,
        config and metadata an evaluation loads: a quarter of the bytes with Adam).
    keep_last: keep last.pt (model + optimiser + epoch + RNG state: what a resume needs) after
        the run finishes; False removes it then and writes ``finished.json`` instead, so a
        rerun sees the run as done.
    idle_keep_every: driving models only: of the frames where the ego stands still now and over
        the whole 2 s waypoint horizon (a red light, a queue), keep one in this many, in both
        splits (1: all). Small collections are ≈ 40 % such frames, and a speed-conditioned model
        trained on them learns that a car at rest stays at rest (docs/benchmarks.md, "The quick
        profile").
    tl_label_frames: driving rows with a TL head only: ``all`` (the paper: every frame's
        stop/proceed label trains the head) or ``head_in_view`` (the TL loss is masked on frames
        where a light governs the route but none of its heads is in the camera image, the
        measurement ``traffic_light_in_view``; docs/conventions.md). Rows without a TL head
        ignore it.
    sampler: driving models only: ``shuffle`` (default: each epoch a permutation of the
        training split) or ``balanced`` (each epoch draws as many samples with replacement,
        frame ``i`` with probability proportional to its weight: ``red_visible_weight`` for a
        red-visible frame (a red/yellow governing head in view while the ego moves),
        ``decelerating_weight`` for a frame whose speed falls at ≥ 1 m/s² over its 2 s horizon,
        the larger of the two for a frame that is both, 1 otherwise; training/sampling.py). The
        draw is seeded with the run's seed + epoch, so a run stays reproducible and resumes
        exactly; validation is never resampled.
    red_visible_weight, decelerating_weight: the ``balanced`` sampler's weights (>= 1).
    max_steps_per_epoch, max_val_batches: caps for smoke tests (0: the whole split).
    log_every: a progress line every this many optimiser steps.
    image_size: auxiliary networks only: input side, px (None: the recorded 256). Train it at
        the ``image_size`` of the models that fuse it (quick: 128).
    detail_weight: SS only: weight of STDC's boundary (detail) loss.
    objective: the image encoder's pre-training only (training/pretrain.py): ``semantic`` (the
        collection's semantic labels, the study's default) or ``masked`` (self-supervised
        masked-patch reconstruction of the same images, no labels: training/masked_pretrain.py).
        Other jobs ignore it.
    tl_input: TL detector only: the image it trains on — ``image`` (the model's image at
        ``image_size``, the default) or ``tl_view`` (the recorded TL view in its own pixels,
        sensors/tl_view.py; needs a collection with ``tl_view``, and ``image_size`` is then not
        used). The TL-feature rows that fuse a detector trained on the TL view read the view
        too (the model config's ``tl_input`` follows the detector's file; training/trainer.py).
    """

    epochs: int = 1
    batch_size: int = 10
    optimizer: Literal["adam", "adamw"] = "adam"
    lr: float = 1e-4
    weight_decay: float = 0.0
    scheduler: Literal["none", "cosine", "step"] = "none"
    step_epochs: int = 10
    step_gamma: float = 0.5
    grad_clip: float = 0.0
    workers: int = 0
    threads: int = 0
    amp: bool = True
    bf16: bool | Literal["auto"] = False
    in_memory: bool = False
    channels_last: bool = False
    memory_gib: float = 8.0
    decode_all: bool = False
    decoded_dir: str | None = None
    slim_best: bool = False
    keep_last: bool = True
    idle_keep_every: int = 1
    tl_label_frames: Literal["all", "head_in_view"] = "all"
    sampler: Literal["shuffle", "balanced"] = "shuffle"
    red_visible_weight: float = 6.0
    decelerating_weight: float = 2.0
    max_steps_per_epoch: int = 0
    max_val_batches: int = 0
    log_every: int = 20
    image_size: int | None = None
    detail_weight: float = 1.0
    objective: Literal["semantic", "masked"] = "semantic"
    tl_input: Literal["image", "tl_view"] = "image"

    def validate(self) -> None:
        for name in ("epochs", "batch_size", "log_every", "step_epochs"):
            if getattr(self, name) < 1:
                raise ConfigError(f"{name} must be >= 1, got {getattr(self, name)}")
        for name in ("workers", "threads", "max_steps_per_epoch", "max_val_batches"):
            if getattr(self, name) < 0:
                raise ConfigError(f"{name} must be >= 0, got {getattr(self, name)}")
        if self.memory_gib <= 0:
            raise ConfigError(f"memory_gib must be > 0, got {self.memory_gib}")
        if self.lr <= 0:
            raise ConfigError(f"lr must be > 0, got {self.lr}")
        if self.weight_decay < 0 or self.grad_clip < 0 or self.detail_weight < 0:
            raise ConfigError("weight_decay, grad_clip and detail_weight must be >= 0")
        if not 0 < self.step_gamma <= 1:
            raise ConfigError(f"step_gamma must be in (0, 1], got {self.step_gamma}")
        for name in ("red_visible_weight", "decelerating_weight"):
            if not getattr(self, name) >= 1:
                raise ConfigError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.image_size is not None and (self.image_size < 32 or self.image_size % 32):
            raise ConfigError(f"image_size must be a multiple of 32, got {self.image_size}")


def training_config_path() -> Path:
    from cogtf_bench.resources import agents_dir

    return agents_dir() / TRAINING_FILE


def load_training_config(
    profile: str, job: str = "model", path: str | Path | None = None, **overrides: object
) -> TrainingConfig:
    """The ``job`` section (model | ss | tl | encoder) of ``profile`` in agents/shared/training.yaml.

    ``overrides`` replace single fields (e.g. ``epochs=3`` from the command line).
    """
    if job not in JOBS:
        raise ConfigError(f"unknown training job {job!r}; choose one of {', '.join(JOBS)}")
    path = Path(path) if path is not None else training_config_path()
    if not path.is_file() and path.name == OLD_TRAINING_FILE and path.parent.name == "agents":
        raise ConfigError(
            f"{path} does not exist: the training settings moved to agents/{TRAINING_FILE}"
        )
    data = load_yaml(path) or {}
    section = profile_section(data, profile, str(path), choices=PROFILES)
    bad = sorted(str(k) for k in section if k not in JOBS)
    if bad:
        raise ConfigError(f"{path}: {profile}: unknown job(s) {bad}; valid: {', '.join(JOBS)}")
    values = dict(section.get(job) or {})
    values.update({k: v for k, v in overrides.items() if v is not None})
    return from_mapping(TrainingConfig, values, where=f"{path}:{profile}.{job}")
