"""AIM: the image-only TransFuser baseline (Prakash et al., CVPR 2021, Table 1's "AIM").

A ResNet34 on the camera image, globally pooled to 512-d, then TransFuser's waypoint decoder
(MLP 512 → 256 → 128 → 64, GRUCell rolled out 4 steps toward the target point). No LiDAR and no
transformers. Same inputs as :class:`~cogtf_bench.models.transfuser.TransFuser` (``lidar`` and
``speed`` accepted and ignored, so agents and benchmarks call every model the same way).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import torch
import torch.nn as nn
import torch.nn.functional as F

from cogtf_bench.configuration import ConfigError
from cogtf_bench.models.transfuser import (
    ImageBranchConfig,
    WaypointDecoder,
    init_image_branch,
    normalize_imagenet,
    waypoint_l1_loss,
)


@dataclass(frozen=True)
class AIMConfig(ImageBranchConfig):
    """image_size: input side, px; width_mult: ResNet width; pred_len, gru_hidden: decoder."""

    architecture: Literal["aim"] = "aim"
    pred_len: int = 4
    gru_hidden: int = 64

    def validate(self) -> None:
        super().validate()
        if self.pred_len < 1 or self.gru_hidden < 1:
            raise ConfigError("pred_len and gru_hidden must be >= 1")


class AIM(nn.Module):
    def __init__(self, config: AIMConfig | None = None):
        super().__init__()
        config = config or AIMConfig()
        init_image_branch(self, config)
        self.decoder = WaypointDecoder(
            self.image_encoder.widths[-1], config.pred_len, config.gru_hidden
        )

    def forward(
        self,
        image: torch.Tensor,
        target_point: torch.Tensor | None = None,
        **_: object,
    ) -> dict[str, torch.Tensor]:
        """image (B, 3, H, W) in [0, 255], target_point (B, 2) m → ``waypoints`` (B, pred_len, 2);
        other inputs (``lidar``, ``speed``) are accepted as keywords and ignored."""
        if target_point is None:
            raise ValueError("AIM needs target_point (B, 2)")
        x = self.image_encoder.features(normalize_imagenet(image, self.mean, self.std))[-1]
        features = torch.flatten(F.adaptive_avg_pool2d(x, 1), 1)
        return {"waypoints": self.decoder(features, target_point.to(features.dtype))}

    def loss(self, outputs: dict, targets: dict) -> dict[str, torch.Tensor]:
        wp = waypoint_l1_loss(outputs["waypoints"], targets["waypoints"])
        return {"loss": wp, "wp": wp}
