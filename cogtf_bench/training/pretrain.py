"""A stand-in for ImageNet pre-training: the image encoder pre-trained once on our own collected
data, then the shared initialisation of every row's image branch.

The paper's image encoders start from ImageNet (torchvision's ResNet34), which cannot be
downloaded here. Instead, :func:`pretrain_image_encoder` trains the rows' image encoder (the same
ResNet depth and width as every row's ``image_encoder`` at that profile) on the collection's
camera images (training towns only, Town05 validates) and saves the encoder's state dict with
torchvision's key names. Two objectives (the ``encoder`` job's ``objective``):

- ``semantic`` (the default): a light FPN segmentation head on the collection's semantic labels
  (19 Cityscapes classes). It helps the rows clearly (docs/benchmarks.md), but it hands the
  baseline the very supervision the SS rows are meant to add (issue 21 item 6);
- ``masked``: self-supervised masked-patch reconstruction of the same images, no labels
  (training/masked_pretrain.py, where the choice of objective is argued).

Every row — TransFuser, each Cognitive TransFuser variant, AIM, CILRS — then starts its image
branch from that one file (``train(..., image_init=...)``, the study's stage 3), so no row is
favoured; the file records its ``objective`` and the run's metadata names it.

A row whose config names ``imagenet_weights`` (a local torchvision file) keeps those: the real
ImageNet path stays as it was, and wins over the stand-in.
"""

from __future__ import annotations

import hashlib
import io
from collections.abc import Callable
from pathlib import Path
from typing import Any

import torch
import torch.nn as nn

from cogtf_bench.atomic_files import write_bytes_atomic
from cogtf_bench.configuration import ConfigError
from cogtf_bench.data.dataset import DrivingDataset, InMemoryDataset, collate
from cogtf_bench.models.registry import load_model_config
from cogtf_bench.models.resnet import ResNet, load_imagenet_weights
from cogtf_bench.models.stdc import IMAGENET_MEAN, IMAGENET_STD, segmentation_loss
from cogtf_bench.models.transfuser import SegmentationHead, normalize_imagenet
from cogtf_bench.training.checkpoint import dataset_fingerprint, seed_everything
from cogtf_bench.training.config import TrainingConfig, load_training_config
from cogtf_bench.training.loop import Task, TrainResult, fit
from cogtf_bench.training.masked_pretrain import MaskedReconstruction, masked_step

ENCODER_FILE = "image_encoder.pt"


class EncoderSegmentation(nn.Module):
    """The rows' image encoder with a 19-class segmentation head at 1/8 resolution."""

    def __init__(self, backbone: str, width_mult: float, channels: int = 64) -> None:
        super().__init__()
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) * 255.0)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1) * 255.0)
        self.encoder = ResNet(backbone, 3, width_mult, num_classes=0)
        self.head = SegmentationHead(self.encoder.widths, channels)

    def forward(self, image: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) float in [0, 255] → (B, 19, H/8, W/8) logits."""
        return self.head(self.encoder.features(normalize_imagenet(image, self.mean, self.std)))


def encoder_spec(profile: str, row: str = "transfuser") -> dict[str, Any]:
    """Backbone, width and input size of the rows' image encoder at ``profile``."""
    config = load_model_config(row, profile)
    return {"backbone": config.image_backbone, "width_mult": config.width_mult,
            "image_size": config.image_size}  # fmt: skip


OBJECTIVES = ("semantic", "masked")
# How a file's weights were learned, for the run's metadata (a file without ``objective`` was
# written before there was a choice: semantic).
DESCRIPTIONS = {
    "semantic": "pre-trained on collected semantic labels",
    "masked": "self-supervised (masked-patch reconstruction, no labels) on collected images",
}


def encoder_dir_name(objective: str) -> str:
    """The study's folder under ``<runs>/aux`` for ``objective`` (semantic: ``image_encoder``, as
    before there was a choice, so its runs still resume)."""
    return "image_encoder" if objective == "semantic" else f"image_encoder_{objective}"


def pretrain_image_encoder(
    data_root: str | Path,
    out_dir: str | Path,
    profile: str = "quick",
    training_config: TrainingConfig | None = None,
    device: str = "auto",
    seed: int = 0,
    log: Callable[..., None] = print,
    objective: str | None = None,
) -> tuple[Path, TrainResult]:
    """Pre-train the rows' image encoder; write ``<out_dir>/image_encoder.pt`` (resumes).
    Settings: the ``encoder`` job of agents/shared/training.yaml unless ``training_config`` is
    given; ``objective`` (semantic | masked; None: the settings' ``objective``) what it learns
    from: the semantic labels, or the images alone (training/masked_pretrain.py)."""
    out_dir = Path(out_dir)
    spec = encoder_spec(profile)
    config = training_config or load_training_config(profile, "encoder")
    objective = objective or config.objective
    if objective not in OBJECTIVES:
        raise ConfigError(
            f"unknown encoder objective {objective!r}; choose {' or '.join(OBJECTIVES)}"
        )
    semantic = objective == "semantic"

    def dataset(split: str):
        data = DrivingDataset(data_root, split, image_size=spec["image_size"],
                              with_semantic=semantic, with_lidar=False)  # fmt: skip
        return InMemoryDataset(data) if config.in_memory else data

    train_set, val_set = dataset("train"), dataset("val")
    seed_everything(seed)
    if semantic:
        model: nn.Module = EncoderSegmentation(spec["backbone"], spec["width_mult"])
        step, what = _semantic_step, "val CE"
    else:
        model, step, what = (
            MaskedReconstruction(spec["backbone"], spec["width_mult"]),
            masked_step,
            "val masked L1",
        )
    identity = {"kind": "image_encoder", "profile": profile, "encoder": spec}
    if not semantic:  # semantic runs keep the identity they had before the choice (resume)
        identity["objective"] = objective
    task = Task("image-encoder", model, train_set, val_set, step, collate, identity=identity,
                metadata={"data": dataset_fingerprint(data_root, len(train_set), len(val_set))})  # fmt: skip
    result = fit(task, config, out_dir, device=device, seed=seed, log=log)
    best = torch.load(result.best, map_location="cpu", weights_only=False)
    model.load_state_dict(best["model"])
    path = _write_encoder(model.encoder, spec, best["val_loss"], objective, data_root, out_dir)
    log(f"[image-encoder] {spec['backbone']} ×{spec['width_mult']} at {spec['image_size']} px, "
        f"{objective}: {what} {best['val_loss']:.4f} → {path}")  # fmt: skip
    return path, result


def _semantic_step(net: nn.Module, batch: dict[str, Any]):
    logits = net(batch["rgb"].float())
    loss = segmentation_loss(logits, batch["semantics"].long())
    return {"logits": logits}, {"loss": loss}


def _write_encoder(encoder: nn.Module, spec: dict[str, Any], val_loss: float, objective: str,
                   data_root: str | Path, out_dir: Path) -> Path:  # fmt: skip
    """The file ``--image-init`` loads: the encoder's state dict (torchvision key names) and
    how it was learned, written atomically."""
    state = {k: v.detach().cpu().clone() for k, v in encoder.state_dict().items()}
    payload = {"state_dict": state, "encoder": spec, "val_loss": val_loss, "objective": objective,
               "source": f"{DESCRIPTIONS[objective]}: {Path(data_root).resolve()}"}  # fmt: skip
    buffer = io.BytesIO()
    torch.save(payload, buffer)
    return write_bytes_atomic(out_dir / ENCODER_FILE, buffer.getvalue())


def load_image_init(model: nn.Module, path: str | Path) -> str:
    """Load a pre-trained encoder file into ``model.image_encoder``; return a description for
    the run's metadata. The file must match the row's encoder exactly (depth, width)."""
    path = Path(path)
    encoder = getattr(model, "image_encoder", None)
    if not isinstance(encoder, ResNet):
        raise ConfigError(f"{type(model).__name__} has no ResNet image_encoder to initialise")
    try:
        load_imagenet_weights(encoder, path, what="pre-trained image encoder file")
    except ConfigError as error:
        raise ConfigError(
            f"{error}; pre-train a matching one with the study's stage 3 "
            "(cogtf_bench.training.pretrain.pretrain_image_encoder at this profile)"
        ) from None
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    payload = torch.load(path, map_location="cpu", weights_only=True)
    objective = payload.get("objective", "semantic") if isinstance(payload, dict) else "semantic"
    return f"{DESCRIPTIONS.get(objective, objective)}: {path} (sha256 {digest[:16]})"
