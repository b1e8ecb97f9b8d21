"""TransFuser (Prakash, Chitta & Geiger, CVPR 2021) and the Cognitive TransFuser variants.

One model, docs/design.md §7. Inputs (all batch-first; frames as docs/design.md §3):

- ``image``  (B, 3, H, W) float RGB in [0, 255] (the camera's uint8 values as float),
- ``tl_view`` (B, 3, h, w) float RGB in [0, 255], only with ``tl_input: tl_view``: the TL view
  (sensors/tl_view.py, its own pixels: 160 × 400 quick), which the frozen TL detector then reads
  instead of ``image``,
- ``lidar``  (B, 2, H_l, W_l) float pseudo-LiDAR BEV histogram in [0, 1],
- ``speed``  (B,) or (B, 1) ego speed, m/s,
- ``target_point`` (B, 2) next route point in the ego frame (x forward, y left), m.

Output: ``waypoints`` (B, 4, 2), ego frame, m — the ego positions 0.5…2.0 s ahead.

Architecture (widths at ``width_mult = 1``, shapes at 256×256 input):

    image ResNet34 stem ─ layer1 ─┐   ┌─ layer2 ─┐ ... layer4 ─ avgpool ─┐
                                  ├ T1┤          ├ T2 ...   T4           ├ sum → 512 → MLP → GRU
    lidar ResNet18 stem ─ layer1 ─┘   └─ layer2 ─┘ ... layer4 ─ avgpool ─┘

Each fusion transformer T_i (minGPT, pre-LN, width 64/128/256/512, 4 heads, 8 layers) takes both
stage-i maps avg-pooled to 8×8 → 2·64 = 128 tokens, plus a learnable positional embedding and a
linear speed embedding added to every token; its output tokens are reshaped back to 8×8 maps,
upsampled bilinearly and *added* to each branch before the next stage.

Fixes relative to the 2021 release: images are normalised as (x/255 − mean)/std (the release
omitted /255). Kept as released: the GRU input is the *sum* (not the concatenation) of the
current waypoint and the target point, hence ``GRUCell(2, 64)``.

Cognitive TransFuser knobs (Shao et al.'s study, the rows of docs/design.md §1 Table 1):

- ``ss_fusion`` / ``tl_fusion`` ∈ {none, early, late, all}: a frozen auxiliary network's feature map
  (before its final decoder/head), avg-pooled to 8×8, is projected to the block width with a linear
  layer, gets its own positional embedding and joins transformer 1 (early), 4 (late) or all four
  as an extra token group (concatenated along the token axis); its output tokens are dropped.
- ``aux_heads`` ∈ {none, tl, ss, tl_ss}, training only: a TL stop/proceed classifier on the fused
  512-d feature (512 → 64 ReLU → 2 logits) and/or a light decoder from the image branch's stage
  maps to the 19-class label map at 1/8 resolution. Loss weights λ_tl : λ_ss : λ_wp = 1 : 0.3 : 1.

Frozen auxiliary networks are submodules (``ss_net``, ``tl_net``) with ``requires_grad = False``
and always in eval mode (``train()`` keeps them so): inference latency then includes their cost,
as the paper reports. Training may pass their precomputed ``features()`` maps instead
(``aux_features``) to skip running them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import torch
import torch.nn as nn
import torch.nn.functional as F

from cogtf_bench.configuration import ConfigError
from cogtf_bench.models.resnet import ResNet, load_imagenet_weights, stage_widths
from cogtf_bench.models.stdc import IMAGENET_MEAN, IMAGENET_STD, STDCSeg, STDCSegConfig
from cogtf_bench.models.stdc import segmentation_loss as _segmentation_loss
from cogtf_bench.models.tl_detector import TLDetector, TLDetectorConfig

FusionMode = Literal["none", "early", "late", "all"]
AuxHeads = Literal["none", "tl", "ss", "tl_ss"]
# Which transformer blocks (0-based) a fusion mode feeds.
FUSION_BLOCKS = {"none": (), "early": (0,), "late": (3,), "all": (0, 1, 2, 3)}


@dataclass(frozen=True)
class LossWeights:
    """λ per loss term; the paper's TL & SS aux-head row uses λ_tl : λ_ss : λ_wp = 1 : 0.3 : 1."""

    wp: float = 1.0
    tl: float = 1.0
    ss: float = 0.3

    def validate(self) -> None:
        for name in ("wp", "tl", "ss"):
            if getattr(self, name) < 0:
                raise ConfigError(f"loss_weights.{name} must be >= 0, got {getattr(self, name)}")


@dataclass(frozen=True)
class TransFuserConfig:
    """TransFuser / Cognitive TransFuser. Defaults are the paper size.

    image_size, lidar_size: input side length, px (square; the camera crop and BEV are 256).
    image_backbone, lidar_backbone: ResNet depth per branch.
    width_mult: scales every ResNet (and hence transformer) width; 1.0 = 64/128/256/512.
    n_layer, n_head, block_exp: per fusion transformer (8, 4, MLP ×4).
    anchors: side of the pooled token grid (8 → 64 tokens per map); at most image_size / 32.
    embd_pdrop, attn_pdrop, resid_pdrop: dropout (0.1 each).
    pred_len: waypoints predicted (4, at 2 Hz). gru_hidden: GRU width (64).
    ss_fusion, tl_fusion, aux_heads: the Cognitive TransFuser knobs (module docstring).
    loss_weights: λ_wp, λ_tl, λ_ss.
    ss_net, tl_net: sizes of the frozen auxiliary networks (used only when fused).
    ss_head_channels: width of the SS auxiliary-head decoder.
    imagenet_weights: optional local torchvision ResNet34 state dict for the image branch.
    ss_net_weights, tl_net_weights: optional state dicts of the pre-trained auxiliary networks.
    tl_pooling: how the TL detector's feature map is pooled to the ``anchors`` grid before it
        joins the transformers: ``avg`` (the paper, as every other map) or ``max`` (a head of
        1–4 px is one cell's peak; averaging dilutes it over the cell).
    tl_input: the image the frozen TL detector reads — ``image`` (the model's image, the paper's
        rows) or ``tl_view`` (the TL view, ``forward(tl_view=...)``: sensors/tl_view.py; its
        map, pooled to the ``anchors`` grid as any, joins the same blocks). None (the default):
        what the detector was trained on, read from its weights file when training resolves it
        (``input`` of train-aux's tl_net.pt; ``image`` where it says nothing), the one place the
        choice is made (`cogtf-bench train-aux tl --tl-input tl_view`); an explicit value must
        match the file (training/trainer.py). Only with ``tl_fusion`` other than ``none``.
    """

    architecture: Literal["transfuser"] = "transfuser"
    image_size: int = 256
    lidar_size: int = 256
    lidar_channels: int = 2
    image_backbone: Literal["resnet18", "resnet34"] = "resnet34"
    lidar_backbone: Literal["resnet18", "resnet34"] = "resnet18"
    width_mult: float = 1.0
    n_layer: int = 8
    n_head: int = 4
    block_exp: int = 4
    anchors: int = 8
    embd_pdrop: float = 0.1
    attn_pdrop: float = 0.1
    resid_pdrop: float = 0.1
    pred_len: int = 4
    gru_hidden: int = 64
    ss_fusion: FusionMode = "none"
    tl_fusion: FusionMode = "none"
    aux_heads: AuxHeads = "none"
    loss_weights: LossWeights = field(default_factory=LossWeights)
    ss_net: STDCSegConfig = field(default_factory=STDCSegConfig)
    tl_net: TLDetectorConfig = field(default_factory=TLDetectorConfig)
    ss_head_channels: int = 64
    imagenet_weights: str | None = None
    ss_net_weights: str | None = None
    tl_net_weights: str | None = None
    tl_pooling: Literal["avg", "max"] = "avg"
    tl_input: Literal["image", "tl_view"] | None = None

    def validate(self) -> None:
        for name in ("image_size", "lidar_size"):
            size = getattr(self, name)
            if size < 32 or size % 32:
                raise ConfigError(f"{name} must be a multiple of 32 (ResNet stride), got {size}")
        if self.anchors < 1 or self.anchors > min(self.image_size, self.lidar_size) // 32:
            raise ConfigError(
                f"anchors must be in [1, min(image_size, lidar_size) / 32 = "
                f"{min(self.image_size, self.lidar_size) // 32}] (the stage-4 map side), "
                f"got {self.anchors}"
            )
        if not 0.0 < self.width_mult <= 2.0:
            raise ConfigError(f"width_mult must be in (0, 2], got {self.width_mult}")
        bad = [w for w in stage_widths(self.width_mult) if w % self.n_head]
        if self.n_head < 1 or bad:
            raise ConfigError(
                f"n_head={self.n_head} must divide every transformer width "
                f"{stage_widths(self.width_mult)} (width_mult={self.width_mult})"
            )
        for name in ("n_layer", "block_exp", "pred_len", "gru_hidden", "ss_head_channels"):
            if getattr(self, name) < 1:
                raise ConfigError(f"{name} must be >= 1, got {getattr(self, name)}")
        for name in ("embd_pdrop", "attn_pdrop", "resid_pdrop"):
            if not 0.0 <= getattr(self, name) < 1.0:
                raise ConfigError(f"{name} must be in [0, 1), got {getattr(self, name)}")
        heads = self.heads
        if "tl" in heads and self.loss_weights.tl == 0:
            raise ConfigError(
                "aux_heads includes 'tl' but loss_weights.tl is 0 (the head would not train)"
            )
        if "ss" in heads and self.loss_weights.ss == 0:
            raise ConfigError(
                "aux_heads includes 'ss' but loss_weights.ss is 0 (the head would not train)"
            )
        if self.loss_weights.wp <= 0:
            raise ConfigError("loss_weights.wp must be > 0 (waypoints are the driving output)")
        if self.ss_net_weights and self.ss_fusion == "none":
            raise ConfigError(
                "ss_net_weights is set but ss_fusion is 'none' (no SS network is built)"
            )
        if self.tl_net_weights and self.tl_fusion == "none":
            raise ConfigError(
                "tl_net_weights is set but tl_fusion is 'none' (no TL detector is built)"
            )
        if self.tl_input is not None and self.tl_fusion == "none":
            raise ConfigError(
                f"tl_input is {self.tl_input!r} but tl_fusion is 'none' (no TL detector reads "
                "it); drop tl_input or set tl_fusion"
            )

    @property
    def reads_tl_view(self) -> bool:
        """Whether the frozen TL detector reads the TL view (``forward``'s ``tl_view``)."""
        return self.tl_fusion != "none" and self.tl_input == "tl_view"

    @property
    def heads(self) -> tuple[str, ...]:
        return {"none": (), "tl": ("tl",), "ss": ("ss",), "tl_ss": ("tl", "ss")}[self.aux_heads]


# --- Fusion transformer (minGPT, pre-LN) ----------------------------------------------------------


class SelfAttention(nn.Module):
    """Multi-head self-attention over all tokens (no causal mask: the tokens are a spatial set)."""

    def __init__(self, n_embd: int, n_head: int, attn_pdrop: float, resid_pdrop: float):
        super().__init__()
        # Separate key/query/value projections, as minGPT and the TransFuser release name them.
        self.key = nn.Linear(n_embd, n_embd)
        self.query = nn.Linear(n_embd, n_embd)
        self.value = nn.Linear(n_embd, n_embd)
        self.proj = nn.Linear(n_embd, n_embd)
        self.n_head = n_head
        self.attn_pdrop = attn_pdrop
        self.resid_drop = nn.Dropout(resid_pdrop)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, t, c = x.shape
        # (B, T, C) → (B, nh, T, hs)
        k = self.key(x).view(b, t, self.n_head, c // self.n_head).transpose(1, 2)
        q = self.query(x).view(b, t, self.n_head, c // self.n_head).transpose(1, 2)
        v = self.value(x).view(b, t, self.n_head, c // self.n_head).transpose(1, 2)
        # Same maths as softmax(q kᵀ/√hs) v with dropout on the attention weights, fused kernel.
        y = F.scaled_dot_product_attention(
            q, k, v, dropout_p=self.attn_pdrop if self.training else 0.0
        )
        y = y.transpose(1, 2).contiguous().view(b, t, c)
        return self.resid_drop(self.proj(y))


class Block(nn.Module):
    """Pre-LN transformer block: x + attn(ln(x)), then x + mlp(ln(x))."""

    def __init__(
        self, n_embd: int, n_head: int, block_exp: int, attn_pdrop: float, resid_pdrop: float
    ):
        super().__init__()
        self.ln1 = nn.LayerNorm(n_embd)
        self.ln2 = nn.LayerNorm(n_embd)
        self.attn = SelfAttention(n_embd, n_head, attn_pdrop, resid_pdrop)
        self.mlp = nn.Sequential(
            nn.Linear(n_embd, block_exp * n_embd),
            nn.ReLU(True),  # the TransFuser release uses ReLU here, not GELU
            nn.Linear(block_exp * n_embd, n_embd),
            nn.Dropout(resid_pdrop),
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = x + self.attn(self.ln1(x))
        return x + self.mlp(self.ln2(x))


class FusionTransformer(nn.Module):
    """One of TransFuser's four GPTs, optionally with extra auxiliary token groups.

    Tokens: image (A² tokens), LiDAR (A² tokens), then one A² group per auxiliary map; A = anchors.
    """

    def __init__(self, n_embd: int, config: TransFuserConfig, aux_channels: tuple[int, ...] = ()):
        super().__init__()
        a2 = config.anchors**2
        self.n_embd = n_embd
        self.anchors = config.anchors
        self.pos_emb = nn.Parameter(torch.zeros(1, 2 * a2, n_embd))
        self.vel_emb = nn.Linear(1, n_embd)
        # Auxiliary groups: channels → width, and their own positional embedding.
        self.aux_proj = nn.ModuleList(nn.Linear(c, n_embd) for c in aux_channels)
        self.aux_pos_emb = nn.ParameterList(
            nn.Parameter(torch.zeros(1, a2, n_embd)) for _ in aux_channels
        )
        self.drop = nn.Dropout(config.embd_pdrop)
        self.blocks = nn.Sequential(
            *[
                Block(
                    n_embd, config.n_head, config.block_exp, config.attn_pdrop, config.resid_pdrop
                )
                for _ in range(config.n_layer)
            ]
        )
        self.ln_f = nn.LayerNorm(n_embd)
        self.apply(self._init_weights)

    @staticmethod
    def _init_weights(module: nn.Module) -> None:
        # minGPT's initialisation (the positional embeddings stay zero, as in the release).
        if isinstance(module, nn.Linear):
            nn.init.normal_(module.weight, mean=0.0, std=0.02)
            if module.bias is not None:
                nn.init.zeros_(module.bias)
        elif isinstance(module, nn.LayerNorm):
            nn.init.ones_(module.weight)
            nn.init.zeros_(module.bias)

    def forward(
        self,
        image: torch.Tensor,
        lidar: torch.Tensor,
        speed: torch.Tensor,
        aux: tuple[torch.Tensor, ...] = (),
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """image, lidar: (B, C, A, A) pooled maps; speed (B, 1) m/s; aux: (B, C_aux_j, A, A).

        Returns the image and LiDAR output tokens as (B, C, A, A) maps.
        """
        b, c, a, _ = image.shape
        tokens = torch.cat([image, lidar], dim=2).flatten(2).transpose(1, 2)  # (B, 2A², C)
        tokens = tokens + self.pos_emb
        groups = [tokens]
        for proj, pos, fmap in zip(self.aux_proj, self.aux_pos_emb, aux, strict=True):
            groups.append(proj(fmap.flatten(2).transpose(1, 2)) + pos)  # (B, A², C)
        x = torch.cat(groups, dim=1)
        # The speed embedding is added to every token, auxiliary ones included.
        x = self.drop(x + self.vel_emb(speed).unsqueeze(1))
        x = self.ln_f(self.blocks(x))
        x = x[:, : 2 * a * a]  # drop the auxiliary output tokens
        maps = x.transpose(1, 2).reshape(b, c, 2 * a, a)
        return maps[:, :, :a], maps[:, :, a:]


# --- Waypoint decoder (shared with AIM) -----------------------------------------------------------


class WaypointDecoder(nn.Module):
    """Fused feature (B, F) → waypoints (B, pred_len, 2), ego frame, m.

    MLP F → 256 → 128 → 64, then a GRUCell (hidden 64) rolled out ``pred_len`` steps; each step's
    input is current waypoint + target point (a sum, as released), its output a delta added to the
    current waypoint, starting from the ego origin (0, 0).
    """

    def __init__(self, in_features: int, pred_len: int = 4, hidden: int = 64):
        super().__init__()
        self.join = nn.Sequential(
            nn.Linear(in_features, 256),
            nn.ReLU(inplace=True),
            nn.Linear(256, 128),
            nn.ReLU(inplace=True),
            nn.Linear(128, hidden),
            nn.ReLU(inplace=True),
        )
        self.decoder = nn.GRUCell(input_size=2, hidden_size=hidden)
        self.output = nn.Linear(hidden, 2)
        self.pred_len = pred_len

    def forward(self, features: torch.Tensor, target_point: torch.Tensor) -> torch.Tensor:
        z = self.join(features)
        x = torch.zeros(features.shape[0], 2, dtype=features.dtype, device=features.device)
        waypoints = []
        for _ in range(self.pred_len):
            z = self.decoder(x + target_point, z)
            x = x + self.output(z)
            waypoints.append(x)
        return torch.stack(waypoints, dim=1)


def normalize_imagenet(image: torch.Tensor, mean: torch.Tensor, std: torch.Tensor) -> torch.Tensor:
    """(x/255 − mean)/std; ``mean``/``std`` are given ×255 so this is one subtract and divide."""
    return (image - mean) / std


@dataclass(frozen=True)
class ImageBranchConfig:
    """What the image-only models (AIM, CILRS) share: image_size, input side, px (a multiple
    of 32); image_backbone and width_mult, the ResNet; imagenet_weights, an optional local
    torchvision state dict for it."""

    image_size: int = 256
    image_backbone: Literal["resnet18", "resnet34"] = "resnet34"
    width_mult: float = 1.0
    imagenet_weights: str | None = None

    def validate(self) -> None:
        if self.image_size < 32 or self.image_size % 32:
            raise ConfigError(f"image_size must be a multiple of 32, got {self.image_size}")
        if not 0.0 < self.width_mult <= 2.0:
            raise ConfigError(f"width_mult must be in (0, 2], got {self.width_mult}")


def init_image_branch(owner: nn.Module, config: Any) -> None:
    """The camera side every image model shares, set on ``owner``: ``config``, ``weights_info``
    (what each encoder started from), the ImageNet ``mean``/``std`` buffers (×255, (1, 3, 1, 1))
    and ``image_encoder``, a ``config.image_backbone`` ResNet at ``config.width_mult`` without its
    classifier, loaded from ``config.imagenet_weights`` when the config names a file."""
    owner.config = config
    owner.weights_info = {}
    owner.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) * 255.0)
    owner.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1) * 255.0)
    owner.image_encoder = ResNet(config.image_backbone, 3, config.width_mult, num_classes=0)
    if config.imagenet_weights:
        owner.weights_info["image_encoder"] = load_imagenet_weights(
            owner.image_encoder, config.imagenet_weights
        )


# --- Auxiliary heads (training only) --------------------------------------------------------------


class SegmentationHead(nn.Module):
    """Light FPN decoder: image-branch stage maps 2–4 → 19-class logits at 1/8 resolution."""

    def __init__(self, widths: tuple[int, ...], channels: int, num_classes: int = 19):
        super().__init__()
        self.lateral = nn.ModuleList(nn.Conv2d(w, channels, 1) for w in widths[1:])
        self.head = nn.Sequential(
            nn.Conv2d(channels, channels, 3, 1, 1, bias=False),
            nn.BatchNorm2d(channels),
            nn.ReLU(inplace=True),
            nn.Conv2d(channels, num_classes, 1),
        )

    def forward(self, stages: list[torch.Tensor]) -> torch.Tensor:
        x = self.lateral[2](stages[3])
        for i in (1, 0):
            skip = stages[i + 1]
            x = self.lateral[i](skip) + F.interpolate(
                x, size=skip.shape[-2:], mode="bilinear", align_corners=False
            )
        return self.head(x)


class FrozenAuxiliary(nn.Module):
    """Wraps a pre-trained auxiliary network: no gradients, always eval mode, ``features()`` only."""

    def __init__(self, net: nn.Module):
        super().__init__()
        self.net = net
        self.net.requires_grad_(False)
        self.net.eval()

    def train(self, mode: bool = True) -> FrozenAuxiliary:
        super().train(False)  # BatchNorm statistics and dropout stay frozen
        return self

    @property
    def feature_channels(self) -> int:
        return self.net.feature_channels

    def forward(self, image: torch.Tensor) -> torch.Tensor:
        with torch.no_grad():
            return self.net.features(image)


def load_aux_weights(net: nn.Module, path: str, what: str) -> str:
    """Strictly load a pre-trained auxiliary network's state dict; return a description."""
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as error:  # noqa: BLE001 - any unreadable file gets the same message
        raise ConfigError(f"{what} weights file {path} cannot be read: {error}") from None
    state = state.get("state_dict", state) if isinstance(state, dict) else state
    try:
        net.load_state_dict(state, strict=True)
    except RuntimeError as error:
        raise ConfigError(
            f"{what} weights file {path} does not match the network: {error}"
        ) from None
    return f"{what} weights from {path}"


# --- The model ------------------------------------------------------------------------------------


class TransFuser(nn.Module):
    """TransFuser with the Cognitive TransFuser knobs; see the module docstring."""

    def __init__(self, config: TransFuserConfig | None = None):
        super().__init__()
        config = config or TransFuserConfig()
        init_image_branch(self, config)  # TransFuser drops both classifiers (fc = Identity)
        self.lidar_encoder = ResNet(
            config.lidar_backbone, config.lidar_channels, config.width_mult, num_classes=0
        )
        widths = self.image_encoder.widths
        ss_blocks = FUSION_BLOCKS[config.ss_fusion]
        tl_blocks = FUSION_BLOCKS[config.tl_fusion]
        self.ss_net = FrozenAuxiliary(STDCSeg(config.ss_net)) if ss_blocks else None
        self.tl_net = FrozenAuxiliary(TLDetector(config.tl_net)) if tl_blocks else None

        def aux_channels(block: int) -> tuple[int, ...]:
            chans = []
            if block in ss_blocks:
                chans.append(self.ss_net.feature_channels)
            if block in tl_blocks:
                chans.append(self.tl_net.feature_channels)
            return tuple(chans)

        self.transformers = nn.ModuleList(
            FusionTransformer(w, config, aux_channels(i)) for i, w in enumerate(widths)
        )
        self.decoder = WaypointDecoder(widths[-1], config.pred_len, config.gru_hidden)
        self.tl_head = (
            nn.Sequential(nn.Linear(widths[-1], 64), nn.ReLU(inplace=True), nn.Linear(64, 2))
            if "tl" in config.heads
            else None
        )
        self.ss_head = (
            SegmentationHead(widths, config.ss_head_channels, config.ss_net.num_classes)
            if "ss" in config.heads
            else None
        )
        if config.ss_net_weights:
            self.weights_info["ss_net"] = load_aux_weights(
                self.ss_net.net, config.ss_net_weights, "SS network"
            )
        if config.tl_net_weights:
            self.weights_info["tl_net"] = load_aux_weights(
                self.tl_net.net, config.tl_net_weights, "TL detector"
            )

    def auxiliary_features(
        self, image: torch.Tensor, tl_view: torch.Tensor | None = None
    ) -> dict[str, torch.Tensor]:
        """The frozen networks' maps for ``image`` — the TL detector's for ``tl_view`` instead
        where the config's ``tl_input`` is ``tl_view`` (what training may precompute and cache)."""
        out = {}
        if self.ss_net is not None:
            out["ss"] = self.ss_net(image)
        if self.tl_net is not None:
            if self.config.reads_tl_view:
                if tl_view is None:
                    raise ValueError(
                        "this model's TL detector reads the TL view (tl_input: tl_view): pass "
                        "tl_view, (B, 3, h, w) in [0, 255]"
                    )
                out["tl"] = self.tl_net(tl_view.to(image.dtype))
            else:
                out["tl"] = self.tl_net(image)
        return out

    def forward(
        self,
        image: torch.Tensor,
        lidar: torch.Tensor,
        speed: torch.Tensor,
        target_point: torch.Tensor,
        aux_features: dict[str, torch.Tensor] | None = None,
        with_heads: bool | None = None,
        tl_view: torch.Tensor | None = None,
    ) -> dict[str, torch.Tensor]:
        """Returns ``waypoints`` (B, pred_len, 2) m, ego frame; plus, when ``with_heads``
        (default: in training mode), ``tl_logits`` (B, 2) over :data:`cogtf_bench.labels.TL_STATES` and ``ss_logits``
        (B, 19, H/8, W/8). ``aux_features``: precomputed ``auxiliary_features(image, tl_view)``;
        ``tl_view``: the TL view, read (only) by a TL detector with ``tl_input: tl_view``.
        """
        cfg = self.config
        speed = speed.reshape(-1, 1).to(image.dtype)
        if aux_features is None:
            aux_features = self.auxiliary_features(image, tl_view)
        pool = (cfg.anchors, cfg.anchors)
        aux_pooled = {k: self._pool_aux(k, v) for k, v in aux_features.items()}
        ss_blocks = FUSION_BLOCKS[cfg.ss_fusion]
        tl_blocks = FUSION_BLOCKS[cfg.tl_fusion]

        x = self.image_encoder.stem(normalize_imagenet(image, self.mean, self.std))
        y = self.lidar_encoder.stem(lidar)
        image_stages = []
        for i, (img_stage, lid_stage, transformer) in enumerate(
            zip(
                self.image_encoder.stages, self.lidar_encoder.stages, self.transformers, strict=True
            )
        ):
            x, y = img_stage(x), lid_stage(y)
            aux = []
            if i in ss_blocks:
                aux.append(aux_pooled["ss"])
            if i in tl_blocks:
                aux.append(aux_pooled["tl"])
            xt, yt = transformer(
                F.adaptive_avg_pool2d(x, pool), F.adaptive_avg_pool2d(y, pool), speed, tuple(aux)
            )
            x = x + F.interpolate(xt, size=x.shape[-2:], mode="bilinear", align_corners=False)
            y = y + F.interpolate(yt, size=y.shape[-2:], mode="bilinear", align_corners=False)
            image_stages.append(x)
        fused = torch.flatten(F.adaptive_avg_pool2d(x, 1), 1) + torch.flatten(
            F.adaptive_avg_pool2d(y, 1), 1
        )  # (B, 512)
        out = {"waypoints": self.decoder(fused, target_point.to(fused.dtype))}
        if self.training if with_heads is None else with_heads:
            if self.tl_head is not None:
                out["tl_logits"] = self.tl_head(fused)
            if self.ss_head is not None:
                out["ss_logits"] = self.ss_head(image_stages)
        return out

    def _pool_aux(self, kind: str, features: torch.Tensor) -> torch.Tensor:
        """An auxiliary map (B, C, h, w) pooled to (B, C, anchors, anchors): average pooling,
        or max pooling for the TL detector's map with ``tl_pooling: max``."""
        pool = (self.config.anchors, self.config.anchors)
        if kind == "tl" and self.config.tl_pooling == "max":
            return F.adaptive_max_pool2d(features, pool)
        return F.adaptive_avg_pool2d(features, pool)

    def loss(
        self, outputs: dict[str, torch.Tensor], targets: dict[str, torch.Tensor]
    ) -> dict[str, torch.Tensor]:
        """Weighted loss and its terms. targets: ``waypoints`` (B, pred_len, 2); with a TL head
        ``tl_state`` (B,) long (0 stop, 1 proceed) and optionally ``tl_in_view`` (B,) float
        (0: the frame's TL label is masked); with an SS head ``semantics`` (B, H, W) long
        (19 Cityscapes ids, 255 ignore)."""
        return transfuser_loss(outputs, targets, self.config.loss_weights)


def waypoint_l1_loss(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean absolute error over batch, waypoints and x/y (TransFuser's ``F.l1_loss``), m."""
    return F.l1_loss(pred, target)


def transfuser_loss(
    outputs: dict[str, torch.Tensor], targets: dict[str, torch.Tensor], weights: LossWeights
) -> dict[str, torch.Tensor]:
    """``{"loss": λ_wp·L1 + λ_tl·CE_tl + λ_ss·CE_ss, "wp": ..., "tl": ..., "ss": ...}``.

    With ``targets["tl_in_view"]`` (the training option ``tl_label_frames: head_in_view``),
    CE_tl is the mean over the frames whose mask is 1 (0 when a batch has none): masked frames
    contribute nothing. Without it, the mean over all frames (the paper)."""
    terms = {"wp": waypoint_l1_loss(outputs["waypoints"], targets["waypoints"])}
    total = weights.wp * terms["wp"]
    if "tl_logits" in outputs:
        terms["tl"] = _tl_loss(outputs["tl_logits"], targets["tl_state"].long(),
                               targets.get("tl_in_view"))  # fmt: skip
        total = total + weights.tl * terms["tl"]
    if "ss_logits" in outputs:
        terms["ss"] = _segmentation_loss(outputs["ss_logits"], targets["semantics"].long())
        total = total + weights.ss * terms["ss"]
    return {"loss": total, **terms}


def _tl_loss(logits: torch.Tensor, labels: torch.Tensor, mask: torch.Tensor | None) -> torch.Tensor:
    """Stop/proceed cross-entropy, over all frames or over the frames ``mask`` keeps."""
    if mask is None:
        return F.cross_entropy(logits, labels)
    per_frame = F.cross_entropy(logits, labels, reduction="none")
    mask = mask.to(per_frame.dtype).reshape(per_frame.shape)
    return (per_frame * mask).sum() / mask.sum().clamp(min=1.0)


def count_parameters(model: nn.Module, trainable_only: bool = False) -> int:
    return sum(p.numel() for p in model.parameters() if p.requires_grad or not trainable_only)
