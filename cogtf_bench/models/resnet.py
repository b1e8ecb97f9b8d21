"""ResNet18/34 in plain torch, with torchvision's parameter names.

The module tree mirrors ``torchvision.models.resnet`` (``conv1``, ``bn1``, ``layer1.0.conv1``,
``layer1.0.downsample.0``, ..., ``fc``), so a torchvision ImageNet state-dict file loads with strict
key matching. No downloads ever: :func:`load_imagenet_weights` reads a local file the user supplies.

Two additions over torchvision: ``in_channels`` (the 2-channel LiDAR BEV stem) and ``width_mult``
(all channel counts scaled, for the quick profile; only ``width_mult == 1`` and ``in_channels == 3``
match ImageNet weights).

Shapes at a 256×256 input, ``width_mult = 1``: stem → 64×64×64 (stride 4), then the four stages
64×64², 128×32², 256×16², 512×8² (strides 4, 8, 16, 32).
"""

from __future__ import annotations

from pathlib import Path

import torch
import torch.nn as nn

from cogtf_bench.configuration import ConfigError

# Blocks per stage (torchvision's BasicBlock ResNets).
LAYERS = {"resnet18": (2, 2, 2, 2), "resnet34": (3, 4, 6, 3)}
BASE_WIDTHS = (64, 128, 256, 512)


def stage_widths(width_mult: float = 1.0) -> tuple[int, int, int, int]:
    """Channel counts of the four stages; scaled widths are rounded to a multiple of 8."""
    if width_mult == 1.0:
        return BASE_WIDTHS
    return tuple(max(8, int(round(w * width_mult / 8)) * 8) for w in BASE_WIDTHS)  # type: ignore[return-value]


class BasicBlock(nn.Module):
    """Two 3×3 convs with a residual; ``downsample`` (1×1 conv + BN) when the shape changes."""

    expansion = 1

    def __init__(self, inplanes: int, planes: int, stride: int = 1):
        super().__init__()
        self.conv1 = nn.Conv2d(inplanes, planes, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(planes)
        self.relu = nn.ReLU(inplace=True)
        self.conv2 = nn.Conv2d(planes, planes, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(planes)
        self.downsample = None
        if stride != 1 or inplanes != planes:
            self.downsample = nn.Sequential(
                nn.Conv2d(inplanes, planes, 1, stride, bias=False), nn.BatchNorm2d(planes)
            )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        identity = x if self.downsample is None else self.downsample(x)
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        return self.relu(out + identity)


class ResNet(nn.Module):
    """torchvision-layout ResNet with BasicBlocks.

    depth: ``resnet18`` or ``resnet34``.
    in_channels: 3 for RGB, 2 for the LiDAR BEV histogram.
    width_mult: scales every channel count (quick profile).
    num_classes: size of ``fc``; 0 drops it (``fc`` = Identity, as TransFuser does), so
        ``forward`` returns the pooled features.
    """

    def __init__(
        self,
        depth: str = "resnet34",
        in_channels: int = 3,
        width_mult: float = 1.0,
        num_classes: int = 1000,
    ):
        super().__init__()
        if depth not in LAYERS:
            raise ConfigError(f"unknown ResNet depth {depth!r}; choose one of {sorted(LAYERS)}")
        self.depth = depth
        self.in_channels = in_channels
        self.width_mult = width_mult
        widths = stage_widths(width_mult)
        self.widths = widths
        self.conv1 = nn.Conv2d(in_channels, widths[0], 7, 2, 3, bias=False)
        self.bn1 = nn.BatchNorm2d(widths[0])
        self.relu = nn.ReLU(inplace=True)
        self.maxpool = nn.MaxPool2d(3, 2, 1)
        inplanes = widths[0]
        stages = []
        for i, (width, blocks) in enumerate(zip(widths, LAYERS[depth], strict=True)):
            stride = 1 if i == 0 else 2
            layer = [BasicBlock(inplanes, width, stride)]
            layer += [BasicBlock(width, width) for _ in range(blocks - 1)]
            stages.append(nn.Sequential(*layer))
            inplanes = width
        self.layer1, self.layer2, self.layer3, self.layer4 = stages
        self.avgpool = nn.AdaptiveAvgPool2d(1)
        self.fc = nn.Linear(widths[-1], num_classes) if num_classes > 0 else nn.Identity()
        self.out_features = num_classes if num_classes > 0 else widths[-1]
        # torchvision's initialisation.
        for m in self.modules():
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
            elif isinstance(m, nn.BatchNorm2d):
                nn.init.ones_(m.weight)
                nn.init.zeros_(m.bias)

    @property
    def stages(self) -> tuple[nn.Sequential, nn.Sequential, nn.Sequential, nn.Sequential]:
        return (self.layer1, self.layer2, self.layer3, self.layer4)

    def stem(self, x: torch.Tensor) -> torch.Tensor:
        """(B, C_in, H, W) → (B, w0, H/4, W/4)."""
        return self.maxpool(self.relu(self.bn1(self.conv1(x))))

    def features(self, x: torch.Tensor) -> list[torch.Tensor]:
        """The four stage outputs: (B, w_i, H/2^(i+2), W/2^(i+2)) for i = 0..3."""
        x = self.stem(x)
        out = []
        for stage in self.stages:
            x = stage(x)
            out.append(x)
        return out

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """(B, C_in, H, W) → (B, num_classes), or (B, 512·width) pooled features without ``fc``."""
        x = self.features(x)[-1]
        return self.fc(torch.flatten(self.avgpool(x), 1))


def resnet18(in_channels: int = 3, width_mult: float = 1.0, num_classes: int = 1000) -> ResNet:
    return ResNet("resnet18", in_channels, width_mult, num_classes)


def resnet34(in_channels: int = 3, width_mult: float = 1.0, num_classes: int = 1000) -> ResNet:
    return ResNet("resnet34", in_channels, width_mult, num_classes)


def load_imagenet_weights(
    model: ResNet, path: str | Path, what: str = "ImageNet weights file"
) -> str:
    """Load a local torchvision-format ResNet state dict into ``model``; return a description.

    The file is a ``torch.save``-d state dict (e.g. torchvision's ``resnet34-b627a593.pth``) or a
    checkpoint holding one under ``state_dict``/``model``. Keys must match exactly, except that
    ``fc.*`` is skipped when ``model`` has no classifier (TransFuser drops it). Any other missing
    or unexpected key or shape mismatch raises :class:`ConfigError` naming the file and the first
    offending keys: a partly loaded backbone would silently train from a different start.
    The description (file, size, keys loaded) goes into run metadata; ``what`` names the file in
    error messages (the study's own pre-trained encoder is not ImageNet's).
    """
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{what} {path} does not exist (no downloads are made)")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as error:  # noqa: BLE001 - any unreadable file gets the same clear message
        raise ConfigError(f"{what} {path} is not a torch state dict: {error}") from None
    for key in ("state_dict", "model"):
        if isinstance(state, dict) and isinstance(state.get(key), dict):
            state = state[key]
    if not isinstance(state, dict) or not all(isinstance(v, torch.Tensor) for v in state.values()):
        raise ConfigError(f"{what} {path} does not hold a state dict of tensors")
    expected = model.state_dict()
    if isinstance(model.fc, nn.Identity):
        state = {k: v for k, v in state.items() if not k.startswith("fc.")}
    missing = [k for k in expected if k not in state]
    unexpected = [k for k in state if k not in expected]
    wrong_shape = [
        f"{k} (file {tuple(state[k].shape)}, model {tuple(expected[k].shape)})"
        for k in expected
        if k in state and state[k].shape != expected[k].shape
    ]
    if missing or unexpected or wrong_shape:
        parts = []
        for label, keys in (
            ("missing", missing),
            ("unexpected", unexpected),
            ("wrong shape", wrong_shape),
        ):
            if keys:
                more = f" (+{len(keys) - 5} more)" if len(keys) > 5 else ""
                parts.append(f"{label} {len(keys)}: {', '.join(keys[:5])}{more}")
        raise ConfigError(
            f"{what} {path} does not match {model.depth} "
            f"(in_channels={model.in_channels}, width_mult={model.width_mult}): " + "; ".join(parts)
        )
    model.load_state_dict(state, strict=True)
    return (
        f"{model.depth} ImageNet weights from {path} ({path.stat().st_size} bytes, "
        f"{len(state)} tensors, strict key match)"
    )
