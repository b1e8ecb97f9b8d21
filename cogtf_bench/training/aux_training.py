"""`cogtf-bench train-aux ss|tl`: pre-train the auxiliary networks the Cognitive TransFuser
variants fuse (then frozen), with the same loop, checkpoints and logs as `cogtf-bench train`.

- ``ss``: the STDC-style segmentation network (cogtf_bench/models/stdc.py) on (rgb, semantics),
  cross entropy (ignore 255) + STDC's boundary loss. Reported on the Town05 validation frames:
  mIoU over the 19 Cityscapes classes (classes absent from both prediction and labels are left
  out of the mean), per-class IoU, and batch-1 frames/s.
- ``tl``: the CenterNet-style traffic-light detector (cogtf_bench/models/tl_detector.py) on
  (rgb, the recorded traffic-light boxes whose state is one of its classes — red, yellow, green
  by default; ``off`` lights are not targets). Reported: mAP@0.5 (VOC all-point) over classes with
  ground truth, per-class AP, batch-1 frames/s, and the per-frame state accuracy
  (``state_accuracy`` over ``state_frames``: red/yellow vs green vs none, the highest-scoring
  box's class against the governing light's state, on the validation frames whose governing head
  is in view within 30 m; :class:`DetectionMeter`).

Network sizes are the profile's (``STDC_SIZES`` / ``TL_SIZES``, the same as the ``ss_net`` /
``tl_net`` overrides of the model rows' quick profiles); the input side is
``<profile>.<kind>.image_size`` of agents/shared/training.yaml — the models' image_size, since the
fused network sees the model's input. With ``tl_input: tl_view`` the detector trains on the
recorded TL view instead (sensors/tl_view.py, its own pixels and boxes; issue 21 item 1), and its
files say so (``input``: ``tl_view``, ``image_size`` null, ``tl_view_size`` [h, w], ``tl_view``
the collection's ``sensors.tl_view`` mapping, from run.json); the TL-feature rows that fuse such a
detector read the TL view too (``tl_input`` of the model config follows the file: trainer.py).

Files in ``out_dir``: ``last.pt``, ``best.pt`` (fit's checkpoints), ``metrics.csv``,
``metrics.json`` (the best epoch's metrics plus frames/s; the report reads it) and
``<kind>_net.pt`` — ``{"state_dict", "config", "image_size", "metrics"}`` of the best epoch,
loadable with ``torch.load(weights_only=True)``: the file ``model.ss_net_weights`` /
``model.tl_net_weights`` (or ``train --aux-dir``) points at.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch
import torch.nn as nn

from cogtf_bench.atomic_files import write_json_atomic
from cogtf_bench.configuration import ConfigError, to_mapping
from cogtf_bench.data.dataset import DrivingDataset, collate
from cogtf_bench.models.stdc import IGNORE_LABEL, STDC_SIZES, STDCSeg, segmentation_loss
from cogtf_bench.models.tl_detector import (
    TL_SIZES,
    TLDetector,
    decode_detections,
    detection_loss,
    encode_targets,
    frame_state,
    mean_average_precision,
    state_accuracy,
)
from cogtf_bench.training.checkpoint import (
    dataset_fingerprint,
    load_training_checkpoint,
    save_checkpoint,
    seed_everything,
)
from cogtf_bench.training.config import TrainingConfig
from cogtf_bench.training.loop import Meter, Task, TrainResult, fit, resolve_device
from cogtf_bench.training.trainer import JobOptions, job_settings

if TYPE_CHECKING:
    from typing import Unpack

KINDS = ("ss", "tl")
METRICS_JSON = "metrics.json"


class ConfusionMeter(Meter):
    """Pixel confusion matrix (rows: label, columns: prediction), ignore 255 → IoU per class."""

    def __init__(self, num_classes: int, names: tuple[str, ...]):
        self.n = num_classes
        self.names = names
        self.matrix = torch.zeros(num_classes, num_classes, dtype=torch.int64)

    def update(self, outputs: dict[str, torch.Tensor], batch: dict[str, Any]) -> None:
        pred = outputs["logits"].argmax(1).cpu().reshape(-1)
        label = batch["semantics"].cpu().reshape(-1)
        keep = label != IGNORE_LABEL
        index = label[keep] * self.n + pred[keep]
        self.matrix += torch.bincount(index, minlength=self.n**2).reshape(self.n, self.n)

    def compute(self) -> dict[str, Any]:
        m = self.matrix.double()
        tp = m.diag()
        union = m.sum(0) + m.sum(1) - tp
        iou = torch.where(union > 0, tp / union.clamp(min=1), torch.full_like(tp, math.nan))
        valid = iou[~iou.isnan()]
        return {
            "miou": float(valid.mean()) if len(valid) else math.nan,
            "pixel_accuracy": float(tp.sum() / m.sum().clamp(min=1)),
            "per_class_iou": {name: float(v) for name, v in zip(self.names, iou, strict=True)},
        }


class DetectionMeter(Meter):
    """Decoded detections and ground-truth boxes of every validation frame → mAP@0.5, and the
    per-frame state probe: :func:`frame_state` (the highest-scoring box's class, none below
    ``STATE_SCORE_THRESHOLD``) against ``tl_view_state`` on the frames whose governing head is
    in view within 30 m (a miss there counts as wrong: the head is visible)."""

    def __init__(self, classes: tuple[str, ...]):
        self.classes = classes
        self.predictions: list[dict[str, np.ndarray]] = []
        self.ground_truth: list[dict[str, np.ndarray]] = []
        self.states: list[int] = []
        self.true_states: list[int] = []

    def update(self, outputs: dict[str, torch.Tensor], batch: dict[str, Any]) -> None:
        detections = decode_detections({k: v.float() for k, v in outputs.items()})
        for det, boxes, labels in zip(
            detections, batch["tl_boxes"], batch["tl_labels"], strict=True
        ):
            self.predictions.append({k: v.cpu().numpy() for k, v in det.items()})
            self.ground_truth.append({"boxes": boxes.numpy(), "labels": labels.numpy()})
            self.states.append(frame_state(det, self.classes))
        if "tl_view_state" in batch:
            self.true_states.extend(int(t) for t in batch["tl_view_state"].cpu())

    def compute(self) -> dict[str, Any]:
        mean_ap, per_class = mean_average_precision(
            self.predictions, self.ground_truth, len(self.classes), iou_threshold=0.5
        )
        boxes = sum(len(g["labels"]) for g in self.ground_truth)
        truth = self.true_states if len(self.true_states) == len(self.states) else []
        accuracy, frames = state_accuracy(self.states[: len(truth)], truth)
        return {
            "map50": mean_ap,
            "per_class_ap50": dict(zip(self.classes, per_class, strict=True)),
            "gt_boxes": boxes,
            "state_accuracy": accuracy,
            "state_frames": frames,
        }


def class_names() -> tuple[str, ...]:
    from cogtf_bench.sensors.scene import CLASS_NAMES  # the 19 Cityscapes names, docs/design.md §3

    return tuple(CLASS_NAMES)


@torch.inference_mode()
def frames_per_second(
    net: nn.Module,
    image_size: int | tuple[int, int],
    device: torch.device,
    warmup: int = 5,
    iters: int = 20,
) -> float:
    """Batch-1 inference rate of ``net`` (eval mode) on an ``image_size`` (side, or (h, w)) px
    image, from the median time of ``iters`` calls."""
    net.eval()
    h, w = (image_size, image_size) if isinstance(image_size, int) else image_size
    image = torch.rand(1, 3, h, w, device=device) * 255.0
    times = []
    for i in range(warmup + iters):
        start = time.perf_counter()
        net(image)
        if device.type == "cuda":
            torch.cuda.synchronize(device)
        if i >= warmup:
            times.append(time.perf_counter() - start)
    return 1.0 / float(np.median(times))


def _json_safe(value: Any) -> Any:
    """NaN (no ground truth for a class) → null, so metrics.json is strict JSON."""
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, Mapping):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_json_safe(v) for v in value]
    return value


def train_aux(
    kind: str, data_root: str | Path, out_dir: str | Path, **options: Unpack[JobOptions]
) -> TrainResult:
    """Pre-train the SS network (``kind="ss"``) or TL detector (``"tl"``); writes out_dir's
    checkpoints, ``metrics.json`` and ``<kind>_net.pt``. ``options`` as :func:`trainer.train`'s
    (the training settings from the ``<profile>.<kind>`` section)."""
    if kind not in KINDS:
        raise ConfigError(f"unknown auxiliary network {kind!r}; choose one of {', '.join(KINDS)}")
    config, o = job_settings(kind, options)
    profile, device, seed, log = o["profile"], o["device"], o["seed"], o["log"]
    out_dir = Path(out_dir)
    tl_view = kind == "tl" and config.tl_input == "tl_view"
    image_size = None if tl_view else config.image_size or 256
    net_config = (STDC_SIZES if kind == "ss" else TL_SIZES)[profile]
    train_set, val_set = (_dataset(data_root, s, kind, image_size, net_config, tl_view)
                          for s in ("train", "val"))  # fmt: skip
    seed_everything(seed)
    net, step, meter = _network(kind, net_config, config)
    identity = {"kind": kind, "profile": profile, "net_config": to_mapping(net_config),
                "image_size": image_size}  # fmt: skip
    if tl_view:  # only then: the default's identity (and its checkpoints) stay as they were
        identity.update(input="tl_view", tl_view_size=list(train_set[0]["tl_view"].shape[1:]))
    # The sensors.tl_view that rendered the view (None: collected before run.json kept it), so
    # a row fusing this detector is evaluated on the same view (evaluation/model_agent.py).
    view = {"tl_view": train_set.recorded_tl_view()} if tl_view else {}
    task = Task(
        name=f"{kind}-net",
        model=net,
        train_set=train_set,
        val_set=val_set,
        step=step,
        collate=collate,
        meter=meter,
        identity=identity,
        metadata={
            "weights": "random init",
            "data": dataset_fingerprint(data_root, len(train_set), len(val_set)),
            **view,
        },
    )
    size = f"TL view {identity['tl_view_size']}" if tl_view else image_size
    log(f"[{task.name}] {type(net).__name__} ({profile}, {size} px): {len(train_set)} "
        f"train / {len(val_set)} val frames, batch {config.batch_size}, {config.epochs} epoch(s)")  # fmt: skip
    result = fit(task, config, out_dir, device=device, resume=o["resume"], seed=seed, log=log)
    if int(os.environ.get("RANK", "0")) != 0 or not result.best.is_file():
        return result  # only rank 0 writes; nothing to report before a first epoch
    _write_outputs(task, result, device, (len(train_set), len(val_set)), log)
    return result


def _dataset(
    data_root, split: str, kind: str, image_size: int | None, net_config, tl_view: bool = False
) -> DrivingDataset:
    """One split with the targets ``kind`` trains on (semantics, or traffic-light boxes; with
    ``tl_view`` the TL view and its boxes)."""
    return DrivingDataset(
        data_root,
        split,
        image_size=image_size,
        with_semantic=kind == "ss",
        with_lidar=False,
        with_tl_boxes=kind == "tl",
        tl_classes=getattr(net_config, "classes", ("red", "yellow", "green")),
        with_tl_view=tl_view,
    )


def _network(kind: str, net_config, config: TrainingConfig):
    """(network, fit's step, the validation meter factory) of ``kind`` (seed the RNGs first)."""
    if kind == "ss":
        net: nn.Module = STDCSeg(net_config)
        names = class_names()

        def step(model: nn.Module, batch: dict[str, Any]):
            logits, detail = model(batch["rgb"].float(), with_detail=True)
            loss = segmentation_loss(logits, batch["semantics"], detail, config.detail_weight)
            return {"logits": logits}, {"loss": loss}

        def meter() -> Meter:
            return ConfusionMeter(net_config.num_classes, names)

        return net, step, meter
    net = TLDetector(net_config)
    classes = net_config.classes
    image_key = "tl_view" if config.tl_input == "tl_view" else "rgb"

    def tl_step(model: nn.Module, batch: dict[str, Any]):
        outputs = model(batch[image_key].float())
        targets = encode_targets(
            batch["tl_boxes"], batch["tl_labels"], tuple(outputs["heatmap"].shape[-2:]),
            len(classes),
        )  # fmt: skip
        device_ = outputs["heatmap"].device
        targets = {k: v.to(device_) for k, v in targets.items()}
        return outputs, {"loss": detection_loss(outputs, targets)}

    def tl_meter() -> Meter:
        return DetectionMeter(classes)

    return net, tl_step, tl_meter


def _view_fields(task: Task) -> dict[str, Any]:
    """What a TL-view detector's metrics.json and tl_net.pt say of its input: ``input``,
    ``tl_view_size`` [h, w] px and ``tl_view`` (the collection's ``sensors.tl_view``)."""
    return {"input": "tl_view", "tl_view_size": task.identity["tl_view_size"],
            "tl_view": task.metadata.get("tl_view")}  # fmt: skip


def _write_outputs(
    task: Task, result: TrainResult, device: str, frames: tuple[int, int], log
) -> None:
    """The report's numbers (the best epoch's validation metrics plus the network's speed) to
    ``metrics.json`` and both checkpoints, and the best weights to ``<kind>_net.pt``."""
    kind, profile = task.identity["kind"], task.identity["profile"]
    image_size, net_config, net = (
        task.identity["image_size"],
        task.identity["net_config"],
        task.model,
    )
    out_dir = result.out_dir
    best = load_training_checkpoint(result.best)
    net.load_state_dict(best["model"])
    device_ = resolve_device(device)
    net.to(device_)
    tl_view = task.identity.get("input") == "tl_view"
    fps = frames_per_second(net, task.identity["tl_view_size"] if tl_view else image_size, device_)
    val = best["metadata"]["val"]
    metrics = {
        "kind": kind,
        "profile": profile,
        "network": type(net).__name__,
        "image_size": image_size,
        **(_view_fields(task) if tl_view else {}),
        "best_epoch": best["epoch"],
        "val_loss": val["loss"],
        **{k: v for k, v in val.items() if k != "loss"},
        "fps": fps,
        "fps_batch": 1,
        "fps_device": str(device_),
        "val_frames": frames[1],
        "train_frames": frames[0],
        "checkpoint": str(result.best),
        "weights_file": str(out_dir / f"{kind}_net.pt"),
    }
    metrics = _json_safe(metrics)
    write_json_atomic(out_dir / METRICS_JSON, metrics)
    for path in (result.best, result.last):  # the metrics travel with the checkpoints too
        ckpt = best if path == result.best else load_training_checkpoint(path)
        ckpt["metadata"]["metrics"] = metrics
        save_checkpoint(path, ckpt)
    save_checkpoint(
        out_dir / f"{kind}_net.pt",
        {
            "state_dict": best["model"],
            "config": net_config,
            "image_size": image_size,
            **(_view_fields(task) if tl_view else {}),
            "metrics": metrics,
        },
    )
    headline = f"mIoU {metrics.get('miou')}" if kind == "ss" else f"mAP@0.5 {metrics.get('map50')}"
    log(f"[{task.name}] {headline}, {fps:.1f} frames/s (batch 1, {device_}) → {out_dir / METRICS_JSON}")  # fmt: skip
