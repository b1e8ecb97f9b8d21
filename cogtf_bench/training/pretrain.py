"""A stand-in for ImageNet pre-training: the image encoder pre-trained once on our own collected
data, then the shared initialisation of every row's image branch.

The paper's image encoders start from ImageNet (torchvision's ResNet34), which cannot be
downloaded here. Instead, :func:`pretrain_image_encoder` trains the rows' image encoder (the same
ResNet depth and width as every row's ``image_encoder`` at that profile) with a light FPN
segmentation head on the collection's semantic labels (19 Cityscapes classes; training towns
only, Town05 validates), and saves the encoder's state dict with torchvision's key names. Every
row — TransFuser, each Cognitive TransFuser variant, AIM, CILRS — then starts its image branch
from that one file (``train(..., image_init=...)``, the study's stage 3), so no row is favoured.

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


def pretrain_image_encoder(
    data_root: str | Path,
    out_dir: str | Path,
    profile: str = "quick",
    training_config: TrainingConfig | None = None,
    device: str = "auto",
    seed: int = 0,
    log: Callable[..., None] = print,
) -> tuple[Path, TrainResult]:
    """Pre-train on the semantic labels; write ``<out_dir>/image_encoder.pt`` (resumes).
    Settings: the ``encoder`` job of agents/shared/training.yaml unless ``training_config`` is given."""
    out_dir = Path(out_dir)
    spec = encoder_spec(profile)
    config = training_config or load_training_config(profile, "encoder")

    def dataset(split: str):
        data = DrivingDataset(data_root, split, image_size=spec["image_size"], with_semantic=True,
                              with_lidar=False)  # fmt: skip
        return InMemoryDataset(data) if config.in_memory else data

    train_set, val_set = dataset("train"), dataset("val")
    seed_everything(seed)
    model = EncoderSegmentation(spec["backbone"], spec["width_mult"])

    def step(net: nn.Module, batch: dict[str, Any]):
        logits = net(batch["rgb"].float())
        loss = segmentation_loss(logits, batch["semantics"].long())
        return {"logits": logits}, {"loss": loss}

    task = Task("image-encoder", model, train_set, val_set, step, collate,
                identity={"kind": "image_encoder", "profile": profile, "encoder": spec},
                metadata={"data": dataset_fingerprint(data_root, len(train_set), len(val_set))})  # fmt: skip
    result = fit(task, config, out_dir, device=device, seed=seed, log=log)
    best = torch.load(result.best, map_location="cpu", weights_only=False)
    model.load_state_dict(best["model"])
    state = {k: v.detach().cpu().clone() for k, v in model.encoder.state_dict().items()}
    payload = {"state_dict": state, "encoder": spec, "val_loss": best["val_loss"],
               "source": f"semantic-label pre-training on {Path(data_root).resolve()}"}  # fmt: skip
    buffer = io.BytesIO()
    torch.save(payload, buffer)
    path = write_bytes_atomic(out_dir / ENCODER_FILE, buffer.getvalue())
    log(f"[image-encoder] {spec['backbone']} ×{spec['width_mult']} at {spec['image_size']} px: "
        f"val CE {best['val_loss']:.4f} → {path}")  # fmt: skip
    return path, result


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
    return f"pre-trained on collected semantic labels: {path} (sha256 {digest[:16]})"
