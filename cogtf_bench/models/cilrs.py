"""CILRS (Codevilla et al., ICCV 2019), the reference row as TransFuser's repository trains it.

A ResNet34 on the camera image (512-d pooled) and a speed MLP are joined and fed to one of six
command-conditioned branches (docs/design.md §3 ``command``, :class:`~cogtf_bench.planning.road_option.
RoadOption` values 0–5) predicting steer ∈ [−1, 1] (tanh), throttle and brake ∈ [0, 1] (sigmoid);
a speed-prediction head on the image features regularises against the inertia problem.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import torch
import torch.nn as nn
import torch.nn.functional as F

from cogtf_bench.configuration import ConfigError
from cogtf_bench.models.transfuser import (
    ImageBranchConfig,
    init_image_branch,
    normalize_imagenet,
)

NUM_COMMANDS = 6


@dataclass(frozen=True)
class CILRSLossWeights:
    """Per-control L1 weights (CILRS: steer 0.5, throttle 0.45, brake 0.05) and speed λ (0.08)."""

    steer: float = 0.5
    throttle: float = 0.45
    brake: float = 0.05
    speed: float = 0.08

    def validate(self) -> None:
        for name in ("steer", "throttle", "brake", "speed"):
            if getattr(self, name) < 0:
                raise ConfigError(f"loss_weights.{name} must be >= 0")


@dataclass(frozen=True)
class CILRSConfig(ImageBranchConfig):
    """image_size: px; width_mult: ResNet width; dropout: in the branches (0.5);
    max_speed: speed normalisation for input and target, m/s."""

    architecture: Literal["cilrs"] = "cilrs"
    dropout: float = 0.5
    max_speed: float = 10.0
    loss_weights: CILRSLossWeights = field(default_factory=CILRSLossWeights)

    def validate(self) -> None:
        super().validate()
        if not 0.0 <= self.dropout < 1.0 or self.max_speed <= 0:
            raise ConfigError("dropout must be in [0, 1) and max_speed > 0")


def _mlp(sizes: list[int], dropout: float = 0.0) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            layers.append(nn.ReLU(inplace=True))
            if dropout:
                layers.append(nn.Dropout(dropout))
    return nn.Sequential(*layers)


class CILRS(nn.Module):
    def __init__(self, config: CILRSConfig | None = None):
        super().__init__()
        config = config or CILRSConfig()
        init_image_branch(self, config)
        f = self.image_encoder.widths[-1]
        self.speed_in = _mlp([1, 128, 128])
        self.join = nn.Sequential(nn.Linear(f + 128, 512), nn.ReLU(inplace=True))
        self.branches = nn.ModuleList(
            _mlp([512, 256, 256, 3], config.dropout) for _ in range(NUM_COMMANDS)
        )
        self.speed_head = _mlp([f, 256, 256, 1], config.dropout)

    def forward(
        self,
        image: torch.Tensor,
        lidar: torch.Tensor | None = None,
        speed: torch.Tensor | None = None,
        target_point: torch.Tensor | None = None,
        command: torch.Tensor | None = None,
        **_: object,
    ) -> dict[str, torch.Tensor]:
        """image (B, 3, H, W) in [0, 255]; speed (B,) m/s; command (B,) long RoadOption (default
        LANE_FOLLOW). Returns ``control`` (B, 3) steer/throttle/brake for the given command,
        ``all_controls`` (B, 6, 3) and ``pred_speed`` (B,) m/s."""
        b = image.shape[0]
        if speed is None:
            raise ValueError("CILRS needs speed (B,)")
        if command is None:
            command = torch.full((b,), 3, dtype=torch.long, device=image.device)
        x = self.image_encoder.features(normalize_imagenet(image, self.mean, self.std))[-1]
        features = torch.flatten(F.adaptive_avg_pool2d(x, 1), 1)
        s = speed.reshape(-1, 1).to(features.dtype) / self.config.max_speed
        j = self.join(torch.cat([features, self.speed_in(s)], dim=1))
        raw = torch.stack([branch(j) for branch in self.branches], dim=1)  # (B, 6, 3)
        controls = torch.cat([torch.tanh(raw[..., :1]), torch.sigmoid(raw[..., 1:])], dim=-1)
        control = controls[torch.arange(b, device=image.device), command.long()]
        pred_speed = self.speed_head(features)[:, 0] * self.config.max_speed
        return {"control": control, "all_controls": controls, "pred_speed": pred_speed}

    def loss(self, outputs: dict, targets: dict) -> dict[str, torch.Tensor]:
        """targets: ``control`` (B, 3) expert steer/throttle/brake, ``speed`` (B,) m/s."""
        w = self.config.loss_weights
        err = (outputs["control"] - targets["control"]).abs().mean(dim=0)
        speed = (
            F.l1_loss(outputs["pred_speed"], targets["speed"].reshape(-1)) / self.config.max_speed
        )
        control = w.steer * err[0] + w.throttle * err[1] + w.brake * err[2]
        return {"loss": control + w.speed * speed, "control": control, "speed": speed}
