"""A real-time semantic segmentation network in the spirit of STDC-Seg (Fan et al., CVPR 2021).

The paper's Cognitive TransFuser takes SS features from a pre-trained STDC-Seg50. This is that
architecture's shape in plain torch, trained here on the collected data (not loaded from the STDC
release):

- **Backbone** of Short-Term Dense Concatenate (STDC) modules: each module runs a 1×1 conv to C/2
  then 3×3 convs halving the width (C/4, C/8, C/8) and concatenates all outputs back to C
  channels — a multi-scale receptive field at a fraction of a ResNet stage's cost.
  Strides 2, 4 (plain convs), 8, 16, 32 (STDC stages).
- **Context path**: attention refinement modules (ARM) on the stride-16 and stride-32 maps plus a
  global-average context vector, upsampled top-down to stride 8.
- **Detail path**: the stride-8 backbone map (which STDC trains with a detail/boundary loss on
  Laplacian edges of the labels, :func:`detail_target`), fused with the context in a feature
  fusion module (FFM).
- **Decoder**: a 3×3 conv + 1×1 classifier to the 19 Cityscapes classes, upsampled ×8.

:meth:`STDCSeg.features` returns the FFM output — the map before the final decoder — which is
what the Cognitive TransFuser variants fuse: (B, ffm_channels, H/8, W/8).
Input images are float RGB in [0, 255], (B, 3, H, W); normalisation is inside the model.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn as nn
import torch.nn.functional as F

from cogtf_bench.configuration import ConfigError

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
NUM_CITYSCAPES_CLASSES = 19
IGNORE_LABEL = 255


@dataclass(frozen=True)
class STDCSegConfig:
    """Size of the segmentation network.

    base_channels: width at stride 4; the STDC stages have 4×, 8× and 16× that (STDC1: 64 →
        256/512/1024 channels).
    blocks_per_stage: STDC modules per stage at strides 8, 16, 32 (STDC1: 2, 2, 2).
    context_channels: width of the context path (STDC-Seg: 128).
    ffm_channels: width of the fused map returned by ``features()`` (STDC-Seg: 256).
    num_classes: 19 Cityscapes train ids.
    """

    base_channels: int = 64
    blocks_per_stage: tuple[int, int, int] = (2, 2, 2)
    context_channels: int = 128
    ffm_channels: int = 256
    num_classes: int = NUM_CITYSCAPES_CLASSES

    def validate(self) -> None:
        if self.base_channels < 8 or self.base_channels % 8:
            raise ConfigError(
                f"ss_net.base_channels must be a multiple of 8 >= 8, got {self.base_channels}"
            )
        if any(b < 1 for b in self.blocks_per_stage):
            raise ConfigError(f"ss_net.blocks_per_stage must be >= 1, got {self.blocks_per_stage}")
        if self.context_channels < 8 or self.ffm_channels < 8:
            raise ConfigError("ss_net.context_channels and ss_net.ffm_channels must be >= 8")


STDC_SIZES = {
    "paper": STDCSegConfig(),
    "quick": STDCSegConfig(
        base_channels=16, blocks_per_stage=(1, 1, 1), context_channels=32, ffm_channels=64
    ),
}


class ConvBNReLU(nn.Sequential):
    def __init__(self, cin: int, cout: int, k: int = 3, stride: int = 1, groups: int = 1):
        super().__init__(
            nn.Conv2d(cin, cout, k, stride, k // 2, groups=groups, bias=False),
            nn.BatchNorm2d(cout),
            nn.ReLU(inplace=True),
        )


class STDCModule(nn.Module):
    """Short-term dense concatenation: 1×1 → C/2, 3×3 → C/4 → C/8 → C/8, concatenated to C.

    With stride 2 the first branch is downsampled by a depthwise 3×3 conv before the chain and its
    own contribution to the concatenation is average-pooled (as STDC's CatBottleneck).
    """

    def __init__(self, cin: int, cout: int, stride: int = 1):
        super().__init__()
        widths = [cout // 2, cout // 4, cout // 8, cout - cout // 2 - cout // 4 - cout // 8]
        self.stride = stride
        self.conv1 = ConvBNReLU(cin, widths[0], 1)
        if stride == 2:
            self.down = nn.Sequential(
                nn.Conv2d(widths[0], widths[0], 3, 2, 1, groups=widths[0], bias=False),
                nn.BatchNorm2d(widths[0]),
            )
            self.skip = nn.AvgPool2d(3, 2, 1)
        self.convs = nn.ModuleList(
            ConvBNReLU(widths[i], widths[i + 1], 3) for i in range(len(widths) - 1)
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        first = self.conv1(x)
        out = self.down(first) if self.stride == 2 else first
        outs = [self.skip(first) if self.stride == 2 else first]
        for conv in self.convs:
            out = conv(out)
            outs.append(out)
        return torch.cat(outs, dim=1)


class AttentionRefinement(nn.Module):
    """3×3 conv, then channel attention from the global average (BiSeNet's ARM)."""

    def __init__(self, cin: int, cout: int):
        super().__init__()
        self.conv = ConvBNReLU(cin, cout, 3)
        self.attention = nn.Sequential(
            nn.AdaptiveAvgPool2d(1), nn.Conv2d(cout, cout, 1, bias=False), nn.BatchNorm2d(cout)
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = self.conv(x)
        return x * torch.sigmoid(self.attention(x))


class FeatureFusion(nn.Module):
    """Concatenate detail and context maps, 1×1 conv, channel re-weighting (BiSeNet's FFM)."""

    def __init__(self, cin: int, cout: int):
        super().__init__()
        self.conv = ConvBNReLU(cin, cout, 1)
        self.attention = nn.Sequential(
            nn.AdaptiveAvgPool2d(1),
            nn.Conv2d(cout, max(cout // 4, 4), 1),
            nn.ReLU(inplace=True),
            nn.Conv2d(max(cout // 4, 4), cout, 1),
            nn.Sigmoid(),
        )

    def forward(self, detail: torch.Tensor, context: torch.Tensor) -> torch.Tensor:
        x = self.conv(torch.cat([detail, context], dim=1))
        return x + x * self.attention(x)


class STDCSeg(nn.Module):
    """STDC-style real-time segmentation: (B, 3, H, W) RGB in [0, 255] → (B, 19, H, W) logits."""

    def __init__(self, config: STDCSegConfig | None = None):
        super().__init__()
        config = config or STDCSegConfig()
        self.config = config
        b, ctx = config.base_channels, config.context_channels
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) * 255.0)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1) * 255.0)
        self.stem = nn.Sequential(ConvBNReLU(3, b // 2, 3, 2), ConvBNReLU(b // 2, b, 3, 2))
        stages, cin = [], b
        for cout, blocks in zip((4 * b, 8 * b, 16 * b), config.blocks_per_stage, strict=True):
            mods = [STDCModule(cin, cout, 2)] + [STDCModule(cout, cout) for _ in range(blocks - 1)]
            stages.append(nn.Sequential(*mods))
            cin = cout
        self.stage8, self.stage16, self.stage32 = stages
        self.global_context = ConvBNReLU(16 * b, ctx, 1)
        self.arm32 = AttentionRefinement(16 * b, ctx)
        self.arm16 = AttentionRefinement(8 * b, ctx)
        self.refine32 = ConvBNReLU(ctx, ctx, 3)
        self.refine16 = ConvBNReLU(ctx, ctx, 3)
        self.ffm = FeatureFusion(4 * b + ctx, config.ffm_channels)
        # The final decoder (what features() stops before).
        self.decoder = nn.Sequential(
            ConvBNReLU(config.ffm_channels, config.ffm_channels, 3),
            nn.Conv2d(config.ffm_channels, config.num_classes, 1),
        )
        # Training only: STDC's detail head on the stride-8 map (boundary logits).
        self.detail_head = nn.Sequential(ConvBNReLU(4 * b, 64, 3), nn.Conv2d(64, 1, 1))

    @property
    def feature_channels(self) -> int:
        return self.config.ffm_channels

    def _fused(self, image: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        x = (image - self.mean) / self.std
        feat8 = self.stage8(self.stem(x))
        feat16 = self.stage16(feat8)
        feat32 = self.stage32(feat16)
        context = self.global_context(F.adaptive_avg_pool2d(feat32, 1))
        up32 = self.arm32(feat32) + context
        up32 = self.refine32(F.interpolate(up32, size=feat16.shape[-2:], mode="nearest"))
        up16 = self.arm16(feat16) + up32
        up16 = self.refine16(F.interpolate(up16, size=feat8.shape[-2:], mode="nearest"))
        return self.ffm(feat8, up16), feat8

    def features(self, image: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) in [0, 255] → the FFM map before the decoder, (B, ffm_channels, H/8, W/8)."""
        return self._fused(image)[0]

    def forward(self, image: torch.Tensor, with_detail: bool = False):
        """Logits (B, 19, H, W); with ``with_detail`` also boundary logits (B, 1, H/8, W/8)."""
        fused, feat8 = self._fused(image)
        logits = F.interpolate(
            self.decoder(fused), size=image.shape[-2:], mode="bilinear", align_corners=False
        )
        if with_detail:
            return logits, self.detail_head(feat8)
        return logits


def detail_target(labels: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """STDC's detail ground truth: label boundaries (Laplacian ≠ 0), (B, H, W) → (B, 1, *size).

    Ignore pixels (255) count as a class here; the target is 1 on boundary pixels, else 0.
    """
    lap = torch.tensor([[-1.0, -1.0, -1.0], [-1.0, 8.0, -1.0], [-1.0, -1.0, -1.0]])
    edges = F.conv2d(labels[:, None].float(), lap.view(1, 1, 3, 3).to(labels.device), padding=1)
    edges = (edges.abs() > 0.1).float()
    return (F.adaptive_max_pool2d(edges, size) > 0).float()


def segmentation_loss(
    logits: torch.Tensor,
    labels: torch.Tensor,
    detail_logits: torch.Tensor | None = None,
    detail_weight: float = 1.0,
) -> torch.Tensor:
    """Cross entropy (ignore 255) + optional detail loss (BCE + Dice on boundaries).

    logits (B, 19, h, w); labels (B, H, W) long, resized by nearest neighbour when h, w ≠ H, W.
    """
    if labels.shape[-2:] != logits.shape[-2:]:
        labels = downsample_labels(labels, tuple(logits.shape[-2:]))
    loss = F.cross_entropy(logits, labels, ignore_index=IGNORE_LABEL)
    if detail_logits is not None:
        target = detail_target(labels, tuple(detail_logits.shape[-2:]))
        prob = torch.sigmoid(detail_logits)
        dice = 1 - (2 * (prob * target).sum() + 1) / (prob.sum() + target.sum() + 1)
        bce = F.binary_cross_entropy_with_logits(detail_logits, target)
        loss = loss + detail_weight * (bce + dice)
    return loss


def downsample_labels(labels: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """Nearest-neighbour resize of a (B, H, W) label map to (B, *size), keeping 255 = ignore."""
    return F.interpolate(labels[:, None].float(), size=size, mode="nearest")[:, 0].long()
