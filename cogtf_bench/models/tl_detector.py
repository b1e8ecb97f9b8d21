"""A one-stage, anchor-free traffic-light detector (CenterNet-style), in plain torch.

The paper uses YOLOv3 trained on LISA (six classes: go, goLeft, stop, stopLeft, warning,
warningLeft). The simulated signals here have no arrow heads, so the default classes are LISA's
three colours — ``red`` (stop), ``yellow`` (warning), ``green`` (go); docs/design.md §3's stop/proceed
state is red-or-yellow vs green. ``classes`` is configurable (e.g. the six LISA names).

Architecture: a small ResNet18 backbone (width-scaled), an FPN-lite neck merging its four stages
top-down into one stride-4 map (traffic lights are a few pixels wide, so stride 4 rather than 8),
and CenterNet heads on that map: a per-class centre heatmap (sigmoid), box size (w, h) and
sub-pixel centre offset, both in output-grid cells.

:meth:`TLDetector.features` returns the neck map, the map before the final heads:
(B, neck_channels, H/4, W/4). Images are float RGB in [0, 255], (B, 3, H, W); boxes are
(x1, y1, x2, y2) in input pixels.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from cogtf_bench.configuration import ConfigError
from cogtf_bench.models.resnet import ResNet
from cogtf_bench.models.stdc import IMAGENET_MEAN, IMAGENET_STD

STRIDE = 4


@dataclass(frozen=True)
class TLDetectorConfig:
    """Size and classes of the traffic-light detector.

    width_mult: ResNet18 backbone width (1.0 = 64…512 channels).
    neck_channels: width of the stride-4 neck map returned by ``features()``.
    classes: class names, heatmap channel order.
    """

    width_mult: float = 1.0
    neck_channels: int = 64
    classes: tuple[str, ...] = ("red", "yellow", "green")

    def validate(self) -> None:
        if not 0.0 < self.width_mult <= 2.0:
            raise ConfigError(f"tl_net.width_mult must be in (0, 2], got {self.width_mult}")
        if self.neck_channels < 8:
            raise ConfigError(f"tl_net.neck_channels must be >= 8, got {self.neck_channels}")
        if not self.classes or len(set(self.classes)) != len(self.classes):
            raise ConfigError(f"tl_net.classes must be distinct and non-empty: {self.classes}")


TL_SIZES = {
    "paper": TLDetectorConfig(),
    "quick": TLDetectorConfig(width_mult=0.25, neck_channels=16),
}


class TLDetector(nn.Module):
    """(B, 3, H, W) RGB in [0, 255] → heatmap logits (B, C, H/4, W/4), size and offset (B, 2, ...)."""

    def __init__(self, config: TLDetectorConfig | None = None):
        super().__init__()
        config = config or TLDetectorConfig()
        self.config = config
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) * 255.0)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1) * 255.0)
        self.backbone = ResNet("resnet18", 3, config.width_mult, num_classes=0)
        n = config.neck_channels
        self.lateral = nn.ModuleList(nn.Conv2d(w, n, 1) for w in self.backbone.widths)
        self.smooth = nn.Sequential(
            nn.Conv2d(n, n, 3, 1, 1, bias=False), nn.BatchNorm2d(n), nn.ReLU(inplace=True)
        )

        def head(out: int) -> nn.Sequential:
            return nn.Sequential(
                nn.Conv2d(n, n, 3, 1, 1), nn.ReLU(inplace=True), nn.Conv2d(n, out, 1)
            )

        self.heatmap = head(len(config.classes))
        self.size = head(2)
        self.offset = head(2)
        # CenterNet's prior: start with ~0.1 centre probability so the focal loss is stable.
        nn.init.constant_(self.heatmap[-1].bias, -2.19)

    @property
    def feature_channels(self) -> int:
        return self.config.neck_channels

    def features(self, image: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) in [0, 255] → neck map (B, neck_channels, H/4, W/4)."""
        stages = self.backbone.features((image - self.mean) / self.std)
        x = self.lateral[3](stages[3])
        for i in (2, 1, 0):
            x = self.lateral[i](stages[i]) + F.interpolate(
                x, size=stages[i].shape[-2:], mode="nearest"
            )
        return self.smooth(x)

    def forward(self, image: torch.Tensor) -> dict[str, torch.Tensor]:
        x = self.features(image)
        return {"heatmap": self.heatmap(x), "size": self.size(x), "offset": self.offset(x)}


# --- Training targets and loss -----------------------------------------------------------------


def encode_targets(
    boxes: list[torch.Tensor],
    labels: list[torch.Tensor],
    out_size: tuple[int, int],
    num_classes: int,
) -> dict[str, torch.Tensor]:
    """CenterNet targets for a batch.

    boxes[i]: (N_i, 4) x1, y1, x2, y2 in input pixels; labels[i]: (N_i,) class ids.
    Returns heatmap (B, C, h, w) with a Gaussian per box, and size/offset (B, 2, h, w) plus a
    (B, h, w) mask at the centre cells, in output-grid cells (input pixels / 4).
    """
    h, w = out_size
    b = len(boxes)
    heat = torch.zeros(b, num_classes, h, w)
    size = torch.zeros(b, 2, h, w)
    offset = torch.zeros(b, 2, h, w)
    mask = torch.zeros(b, h, w)
    ys, xs = torch.meshgrid(torch.arange(h).float(), torch.arange(w).float(), indexing="ij")
    for i, (bx, lb) in enumerate(zip(boxes, labels, strict=True)):
        for box, label in zip(bx.float() / STRIDE, lb.long(), strict=True):
            cx, cy = (box[0] + box[2]) / 2, (box[1] + box[3]) / 2
            bw, bh = (box[2] - box[0]).clamp(min=1e-3), (box[3] - box[1]).clamp(min=1e-3)
            ix, iy = int(cx.clamp(0, w - 1)), int(cy.clamp(0, h - 1))
            # Gaussian radius ~ a third of the box, at least half a cell (lights are tiny).
            sigma = max(float(min(bw, bh)) / 3.0, 0.5)
            g = torch.exp(-((xs - ix) ** 2 + (ys - iy) ** 2) / (2 * sigma**2))
            heat[i, label] = torch.maximum(heat[i, label], g)
            size[i, :, iy, ix] = torch.stack([bw, bh])
            offset[i, :, iy, ix] = torch.stack([cx - ix, cy - iy])
            mask[i, iy, ix] = 1.0
    return {"heatmap": heat, "size": size, "offset": offset, "mask": mask}


def detection_loss(
    outputs: dict[str, torch.Tensor], targets: dict[str, torch.Tensor], size_weight: float = 0.1
) -> torch.Tensor:
    """CenterNet loss: penalty-reduced focal loss on the heatmap + L1 on size and offset."""
    pred = torch.sigmoid(outputs["heatmap"]).clamp(1e-4, 1 - 1e-4)
    gt = targets["heatmap"].to(pred)
    pos = gt.eq(1).float()
    pos_loss = torch.log(pred) * (1 - pred) ** 2 * pos
    neg_loss = torch.log(1 - pred) * pred**2 * (1 - gt) ** 4 * (1 - pos)
    n = pos.sum().clamp(min=1.0)
    focal = -(pos_loss.sum() + neg_loss.sum()) / n
    mask = targets["mask"].to(pred)[:, None]
    m = mask.sum().clamp(min=1.0)
    size_l1 = (F.l1_loss(outputs["size"], targets["size"].to(pred), reduction="none") * mask).sum()
    off_l1 = (
        F.l1_loss(outputs["offset"], targets["offset"].to(pred), reduction="none") * mask
    ).sum()
    return focal + (size_weight * size_l1 + off_l1) / m


# --- Decoding ------------------------------------------------------------------------------------


def box_iou(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """IoU of (N, 4) and (M, 4) x1y1x2y2 boxes → (N, M)."""
    area_a = (a[:, 2] - a[:, 0]).clamp(min=0) * (a[:, 3] - a[:, 1]).clamp(min=0)
    area_b = (b[:, 2] - b[:, 0]).clamp(min=0) * (b[:, 3] - b[:, 1]).clamp(min=0)
    lt = torch.maximum(a[:, None, :2], b[None, :, :2])
    rb = torch.minimum(a[:, None, 2:], b[None, :, 2:])
    inter = (rb - lt).clamp(min=0).prod(dim=2)
    return inter / (area_a[:, None] + area_b[None, :] - inter).clamp(min=1e-9)


def nms(boxes: torch.Tensor, scores: torch.Tensor, iou_threshold: float = 0.5) -> torch.Tensor:
    """Greedy non-maximum suppression; indices of kept boxes, highest score first."""
    order = scores.argsort(descending=True)
    keep = []
    while order.numel() > 0:
        i = order[0]
        keep.append(int(i))
        if order.numel() == 1:
            break
        ious = box_iou(boxes[i][None], boxes[order[1:]])[0]
        order = order[1:][ious <= iou_threshold]
    return torch.tensor(keep, dtype=torch.long, device=boxes.device)


@torch.no_grad()
def decode_detections(
    outputs: dict[str, torch.Tensor],
    score_threshold: float = 0.1,
    top_k: int = 50,
    iou_threshold: float = 0.5,
) -> list[dict[str, torch.Tensor]]:
    """Heatmap peaks → boxes per image: [{"boxes" (N, 4) input px, "scores" (N,), "labels" (N,)}].

    Peaks are local maxima of the sigmoid heatmap (3×3 max-pool), the top_k best kept, then
    class-wise NMS (CenterNet needs little of it, but touching lights produce duplicates).
    """
    heat = torch.sigmoid(outputs["heatmap"])
    peaks = heat * (F.max_pool2d(heat, 3, 1, 1) == heat).float()
    b, c, h, w = heat.shape
    results = []
    for i in range(b):
        scores, idx = peaks[i].reshape(-1).topk(min(top_k, c * h * w))
        keep = scores > score_threshold
        scores, idx = scores[keep], idx[keep]
        labels = idx // (h * w)
        cell = idx % (h * w)
        ys, xs = (cell // w).float(), (cell % w).float()
        off = outputs["offset"][i].reshape(2, -1)[:, cell]
        wh = outputs["size"][i].reshape(2, -1)[:, cell].clamp(min=0)
        cx, cy = xs + off[0], ys + off[1]
        boxes = torch.stack([cx - wh[0] / 2, cy - wh[1] / 2, cx + wh[0] / 2, cy + wh[1] / 2], 1)
        boxes = boxes * STRIDE
        kept = []
        for label in labels.unique():
            sel = (labels == label).nonzero()[:, 0]
            kept.append(sel[nms(boxes[sel], scores[sel], iou_threshold)])
        kept = torch.cat(kept) if kept else torch.zeros(0, dtype=torch.long)
        kept = kept[scores[kept].argsort(descending=True)]
        results.append({"boxes": boxes[kept], "scores": scores[kept], "labels": labels[kept]})
    return results


# --- Evaluation ----------------------------------------------------------------------------------


def _iou_np(box: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    lt = np.maximum(box[:2], boxes[:, :2])
    rb = np.minimum(box[2:], boxes[:, 2:])
    inter = np.clip(rb - lt, 0, None).prod(axis=1)
    area = (box[2] - box[0]) * (box[3] - box[1])
    areas = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    return inter / np.maximum(area + areas - inter, 1e-9)


def mean_average_precision(
    predictions: list[dict[str, np.ndarray]],
    ground_truth: list[dict[str, np.ndarray]],
    num_classes: int,
    iou_threshold: float = 0.5,
) -> tuple[float, list[float]]:
    """mAP@iou_threshold (VOC all-point interpolation), numpy only.

    predictions[i]: {"boxes" (N, 4), "scores" (N,), "labels" (N,)} for image i;
    ground_truth[i]: {"boxes" (M, 4), "labels" (M,)}. Returns (mAP over classes that have ground
    truth, per-class AP with NaN for classes without ground truth). Each ground-truth box is matched
    at most once, to the highest-scoring prediction first.
    """
    aps = []
    for cls in range(num_classes):
        gts = {
            i: np.asarray(g["boxes"])[np.asarray(g["labels"]) == cls]
            for i, g in enumerate(ground_truth)
        }
        n_gt = sum(len(v) for v in gts.values())
        dets = [
            (float(s), i, np.asarray(b, dtype=float))
            for i, p in enumerate(predictions)
            for b, s, lab in zip(p["boxes"], p["scores"], p["labels"], strict=True)
            if int(lab) == cls
        ]
        if n_gt == 0:
            aps.append(float("nan"))
            continue
        dets.sort(key=lambda d: -d[0])
        used = {i: np.zeros(len(v), dtype=bool) for i, v in gts.items()}
        tp = np.zeros(len(dets))
        for k, (_, i, box) in enumerate(dets):
            g = gts[i]
            if len(g):
                ious = _iou_np(box, g)
                j = int(ious.argmax())
                if ious[j] >= iou_threshold and not used[i][j]:
                    used[i][j] = True
                    tp[k] = 1
        ctp, cfp = np.cumsum(tp), np.cumsum(1 - tp)
        recall = ctp / n_gt
        precision = ctp / np.maximum(ctp + cfp, 1e-9)
        mrec = np.concatenate([[0.0], recall, [1.0]])
        mpre = np.concatenate([[0.0], precision, [0.0]])
        for k in range(len(mpre) - 2, -1, -1):
            mpre[k] = max(mpre[k], mpre[k + 1])
        steps = np.nonzero(mrec[1:] != mrec[:-1])[0]
        aps.append(float(np.sum((mrec[steps + 1] - mrec[steps]) * mpre[steps + 1])))
    valid = [a for a in aps if not math.isnan(a)]
    return (float(np.mean(valid)) if valid else float("nan")), aps


# --- Per-frame state probe -----------------------------------------------------------------------

STATE_NAMES = ("red/yellow", "green", "none")  # per-frame states, in this index order
STOP_STATE, GO_STATE, NO_STATE = 0, 1, 2
STOP_CLASSES = frozenset({"red", "yellow", "red_yellow", "stop", "stopLeft", "warning", "warningLeft"})  # fmt: skip
GO_CLASSES = frozenset({"green", "go", "goLeft"})
STATE_SCORE_THRESHOLD = 0.3  # a box below it is no detection (CenterNet's usual threshold)


def frame_state(
    detection: dict[str, torch.Tensor],
    classes: tuple[str, ...],
    score_threshold: float = STATE_SCORE_THRESHOLD,
) -> int:
    """One state per frame from its detections (a :func:`decode_detections` entry): the class of
    the highest-scoring box, as :data:`STOP_STATE` (red or yellow, LISA's stop / warning),
    :data:`GO_STATE` (green / go) or :data:`NO_STATE` — no box scores at least
    ``score_threshold``, or the best box's class is neither (e.g. ``off``)."""
    scores = detection["scores"]
    if len(scores) == 0 or float(scores.max()) < score_threshold:
        return NO_STATE
    name = classes[int(detection["labels"][int(scores.argmax())])]
    return STOP_STATE if name in STOP_CLASSES else GO_STATE if name in GO_CLASSES else NO_STATE


def state_accuracy(predicted: Sequence[int], truth: Sequence[int]) -> tuple[float, int]:
    """(fraction of frames whose predicted state equals the truth, frames counted) over the
    frames with a truth (``truth >= 0``; -1: out of the probe's scope); NaN when none is."""
    pairs = [(p, t) for p, t in zip(predicted, truth, strict=True) if t >= 0]
    if not pairs:
        return math.nan, 0
    return sum(p == t for p, t in pairs) / len(pairs), len(pairs)
