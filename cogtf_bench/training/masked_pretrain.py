"""Self-supervised pre-training of the image encoder: masked-patch reconstruction, no labels.

The objective (SimMIM's, Xie et al. 2022, on a ResNet): half of the 16 px patches of each
collected camera image are set to the mean colour, the rows' image encoder reads the masked
image, and a light FPN decoder (the semantic pre-training's head, 3 × 8 × 8 outputs per 1/8
cell, pixel-shuffled to full size) predicts the hidden pixels; the loss is the L1 error of the
ImageNet-normalised pixels on the hidden patches only.

Why this objective and not a two-view contrastive one: it costs one forward pass of one view per
sample — what the semantic pre-training costs per step, on the same ResNet with a decoder as
light as its FPN head — and learns from batch 16 within 150 steps, where SimCLR / BYOL double the
forward passes and need large batches or long schedules before their features beat a random
init, which 2 CPU cores in a minute or two do not give. Filling in hidden road, kerbs, vehicles
and lights from their surroundings asks for the dense, spatial layout the driving rows fuse,
with no semantic label: the baseline is not handed the SS rows' supervision (issue 21 item 6).

Reproducible: the training masks come from torch's global generator (seeded by
``seed_everything``, saved in every checkpoint's RNG states, so a resumed run draws the same
masks); the validation masks from a generator of their own at a fixed seed, the same at every
validation, so validation losses compare across epochs and runs.
"""

from __future__ import annotations

from typing import Any

import torch
import torch.nn as nn
import torch.nn.functional as F

from cogtf_bench.models.resnet import ResNet
from cogtf_bench.models.stdc import IMAGENET_MEAN, IMAGENET_STD
from cogtf_bench.models.transfuser import SegmentationHead, normalize_imagenet

MASK_PATCH = 16  # px: one 128 px image is an 8 × 8 grid (a car at 20 m is ≈ 10 px wide)
MASK_RATIO = 0.5  # hidden fraction of the patches, exactly this many per image
CELL = 8  # px: the decoder's output stride (its FPN ends at stage 2, 1/8 resolution)
VAL_MASK_SEED = 20261221  # the validation masks' generator seed


def random_patch_mask(
    batch: int,
    size: tuple[int, int],
    patch: int = MASK_PATCH,
    ratio: float = MASK_RATIO,
    generator: torch.Generator | None = None,
) -> torch.Tensor:
    """(B, 1, H, W) float mask on the CPU, 1 on hidden pixels: ``round(ratio × patches)``
    ``patch`` × ``patch`` squares per image, chosen uniformly (``size`` = (H, W), multiples of
    ``patch``)."""
    rows, cols = size[0] // patch, size[1] // patch
    if rows * patch != size[0] or cols * patch != size[1]:
        raise ValueError(f"image size {size} is not a multiple of the {patch} px mask patch")
    hidden = round(ratio * rows * cols)
    order = torch.rand(batch, rows * cols, generator=generator).argsort(dim=1)
    grid = torch.zeros(batch, rows * cols)
    grid.scatter_(1, order[:, :hidden], 1.0)
    grid = grid.view(batch, 1, rows, cols)
    return grid.repeat_interleave(patch, dim=2).repeat_interleave(patch, dim=3)


class MaskedReconstruction(nn.Module):
    """The rows' image encoder with a light decoder that predicts the pixels of hidden patches."""

    def __init__(self, backbone: str, width_mult: float, channels: int = 64) -> None:
        super().__init__()
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) * 255.0)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1) * 255.0)
        self.encoder = ResNet(backbone, 3, width_mult, num_classes=0)
        self.head = SegmentationHead(self.encoder.widths, channels, num_classes=3 * CELL * CELL)

    def normalize(self, image: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) float in [0, 255] → ImageNet-normalised, as every row's image branch."""
        return normalize_imagenet(image, self.mean, self.std)

    def forward(self, image: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``image`` (B, 3, H, W) in [0, 255], ``mask`` (B, 1, H, W), 1 = hidden → the
        reconstruction (B, 3, H, W), ImageNet-normalised. Hidden pixels enter as 0, the mean."""
        masked = self.normalize(image) * (1.0 - mask)
        cells = self.head(self.encoder.features(masked))  # (B, 3·8·8, H/8, W/8)
        return F.pixel_shuffle(cells, CELL)


def masked_loss(
    reconstruction: torch.Tensor, target: torch.Tensor, mask: torch.Tensor
) -> torch.Tensor:
    """Mean absolute error over the hidden pixels and channels (normalised units)."""
    error = (reconstruction.float() - target.float()).abs() * mask
    return error.sum() / (mask.sum() * reconstruction.shape[1]).clamp_min(1.0)


def masked_step(net: nn.Module, batch: dict[str, Any]):
    """The training loop's step (training/loop.py ``Task.step``): masks drawn for this batch
    (training: the global generator; validation: the fixed-seed one), loss on hidden pixels."""
    image = batch["rgb"].float()
    generator = None if net.training else torch.Generator().manual_seed(VAL_MASK_SEED)
    mask = random_patch_mask(image.shape[0], tuple(image.shape[-2:]), generator=generator)
    mask = mask.to(image.device)
    reconstruction = net(image, mask)
    module = net.module if isinstance(net, nn.parallel.DistributedDataParallel) else net
    loss = masked_loss(reconstruction, module.normalize(image), mask)
    return {"reconstruction": reconstruction}, {"loss": loss}
