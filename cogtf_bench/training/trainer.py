"""`cogtf-bench train`: imitation learning of one driving model row (TransFuser, every Cognitive
TransFuser variant, AIM, CILRS) on a collected dataset.

Training uses the training towns (``split="train"``) and validates on the Town05 frames
(``split="val"``), which training never sees. Settings come from ``agents/shared/training.yaml``
(``<profile>.model``, :class:`~cogtf_bench.training.config.TrainingConfig`), the model from
``agents/<row>.yaml`` at the same profile.

Targets per architecture (cogtf_bench/data/dataset.py keys): TransFuser / AIM ``waypoints``
(4, 2) m, plus ``tl_state`` for a TL head and ``semantics`` for an SS head; CILRS ``control``
(steer, throttle, brake) and ``speed`` (its speed-prediction head).

SS / TL feature-fusion variants need the frozen auxiliary networks that ``cogtf-bench train-aux``
makes: ``model.ss_net_weights`` / ``model.tl_net_weights`` in the row's config, or else
``<aux_dir>/ss/ss_net.pt`` and ``<aux_dir>/tl/tl_net.pt`` (``aux_dir`` defaults to
``<out_dir>/../aux``, the layout ``train-aux --out <runs>/aux/<kind>`` writes). A TL-feature row
feeds its detector the image that detector was trained on: a tl_net.pt of ``train-aux tl
--tl-input tl_view`` makes the row read the TL view (model config ``tl_input: tl_view``, the
dataset's ``tl_view`` key; a collection without the view is refused naming
``cogtf-bench collect --tl-view``), and the row's checkpoint metadata records which view
(``auxiliary_networks.tl.tl_view``), which the evaluation then renders (evaluation/model_agent.py).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypedDict

import torch
import torch.nn as nn
from torch.utils.data import Dataset

from cogtf_bench.configuration import ConfigError, from_mapping, to_mapping
from cogtf_bench.data.dataset import DrivingDataset, KeySubset, collate, decoded_dataset
from cogtf_bench.data.format import sha256_of
from cogtf_bench.models.registry import (
    ARCHITECTURES,
    architecture_of,
    build_model,
    load_model_config,
    row_heads,
)
from cogtf_bench.models.registry import model_row_name as _row_name
from cogtf_bench.training.checkpoint import dataset_fingerprint, seed_everything
from cogtf_bench.training.config import TrainingConfig, load_training_config
from cogtf_bench.training.loop import Meter, Task, TrainResult, fit, resolve_device
from cogtf_bench.training.sampling import balanced_weights

if TYPE_CHECKING:
    from typing import Unpack

# Where train-aux puts each auxiliary network's plain weights file, relative to aux_dir.
AUX_WEIGHTS = {"ss": Path("ss") / "ss_net.pt", "tl": Path("tl") / "tl_net.pt"}
AUX_FIELDS = {"ss": ("ss_fusion", "ss_net_weights", "ss_net"), "tl": ("tl_fusion", "tl_net_weights", "tl_net")}  # fmt: skip


def channels_last_batch(batch: Mapping[str, Any]) -> dict[str, Any]:
    """4-D image/LiDAR tensors of a batch in NHWC memory order (shapes unchanged)."""
    return {k: v.contiguous(memory_format=torch.channels_last)
            if isinstance(v, torch.Tensor) and v.dim() == 4 else v for k, v in batch.items()}  # fmt: skip


def model_inputs(architecture: str, batch: Mapping[str, Any]) -> dict[str, Any]:
    """The forward arguments of a model from a dataset batch (rgb uint8 → float in [0, 255]):
    the architecture's ``inputs`` (models/registry.py ARCHITECTURES)."""
    entry = ARCHITECTURES[architecture]
    inputs = {"image": batch["rgb"].float(), **{key: batch[key] for key in entry.inputs}}
    if "tl_view" in batch:  # the dataset gives it to rows whose TL detector reads it
        inputs["tl_view"] = batch["tl_view"].float()
    if entry.knobs:
        inputs["with_heads"] = True  # auxiliary heads' losses in validation too: one objective
    return inputs


def _aux_missing(kind: str, path: Path | None, field: str, agent: str, data_root, profile,
                 flags: str = "") -> str:  # fmt: skip
    where = f"{path} does not exist" if path else f"no {field} and no aux_dir"
    out = path.parent if path else Path("runs") / profile / "aux" / kind
    return (
        f"{agent} fuses {kind.upper()} features from a frozen, pre-trained network, but {where}. "
        f"Make it with `cogtf-bench train-aux {kind}{flags} --data {data_root} --profile {profile} "
        f"--out {out}` (or set model.{field} in the row's config / pass --aux-dir)"
    )


def resolve_aux_weights(
    config, agent: str, aux_dir: Path | None, data_root, profile: str
) -> tuple[Any, dict[str, Any]]:
    """The config with each fused network's weights file filled in and checked; and metadata
    describing each file (path, sha256, its metrics). Missing files fail naming the command."""
    used: dict[str, Any] = {}
    if not architecture_of(config).knobs:  # no fused auxiliary networks
        return config, used
    for kind, (fusion_field, weights_field, net_field) in AUX_FIELDS.items():
        if getattr(config, fusion_field) == "none":
            continue
        path = getattr(config, weights_field)
        path = Path(path) if path else (aux_dir / AUX_WEIGHTS[kind] if aux_dir else None)
        if path is None or not path.is_file():
            view = kind == "tl" and config.tl_input == "tl_view"
            raise FileNotFoundError(_aux_missing(kind, path, weights_field, agent, data_root,
                                                 profile, " --tl-input tl_view" if view else ""))  # fmt: skip
        saved = torch.load(path, map_location="cpu", weights_only=True)
        expected = to_mapping(getattr(config, net_field))
        if isinstance(saved, dict) and saved.get("config") not in (None, expected):
            raise ConfigError(
                f"{path} holds a {kind.upper()} network of config {saved['config']}, but {agent} "
                f"at profile {profile!r} needs {net_field} = {expected}; retrain it with "
                f"`cogtf-bench train-aux {kind} --profile {profile} --out {path.parent}`"
            )
        saved = saved if isinstance(saved, dict) else {}
        if kind == "tl":
            config = _follow_tl_input(config, saved, path, agent, (data_root, profile))
        config = replace(config, **{weights_field: str(path)})
        used[kind] = {
            "path": str(path.resolve()),
            "sha256": sha256_of(path),
            "image_size": saved.get("image_size"),
            "metrics": saved.get("metrics"),
        }
        if kind == "tl" and config.reads_tl_view:  # what the evaluation renders for it
            used[kind].update({k: saved[k] for k in ("input", "tl_view_size", "tl_view")})
    return config, used


def _follow_tl_input(config, saved: Mapping[str, Any], path: Path, agent: str, where):
    """The row's config reading what its TL detector file was trained on (``input``:
    ``tl_view``, or the model image where the file says nothing): ``tl_input`` None follows the
    file; an explicit one that differs, or a TL-view detector whose file does not say which
    view rendered it, is a ConfigError naming the fix."""
    data_root, profile = where
    trained_on = saved.get("input", "image")
    if config.tl_input not in (None, trained_on):
        fix = (f"`cogtf-bench train-aux tl --tl-input {config.tl_input} --data {data_root} "
               f"--profile {profile} --out {path.parent}`")  # fmt: skip
        raise ConfigError(
            f"{agent} reads the {'TL view' if config.tl_input == 'tl_view' else 'model image'} "
            f"(tl_input: {config.tl_input}) but {path} is a TL detector trained on the "
            f"{'TL view' if trained_on == 'tl_view' else 'model image'}; train one on its input "
            f"with {fix}, or drop the row's tl_input (it then follows the detector)"
        )
    if trained_on == "tl_view" and not saved.get("tl_view"):
        raise ConfigError(
            f"{path} is a TL-view detector that does not record its view's sensors.tl_view; "
            f"collect with `cogtf-bench collect --tl-view quick` and train it again with "
            f"`cogtf-bench train-aux tl --tl-input tl_view --data {data_root} --profile {profile} "
            f"--out {path.parent}`"
        )
    return replace(config, tl_input="tl_view") if trained_on == "tl_view" else config


def training_settings(
    profile: str,
    job: str,
    training_config: TrainingConfig | str | Path | None,
    overrides: Mapping[str, Any],
) -> TrainingConfig:
    """The job's TrainingConfig (given, or from a training.yaml), with non-None overrides."""
    if isinstance(training_config, TrainingConfig):
        values = {
            **to_mapping(training_config),
            **{k: v for k, v in overrides.items() if v is not None},
        }
        return from_mapping(TrainingConfig, values, where=f"training config ({job})")
    return load_training_config(profile, job, training_config, **overrides)


def _aux_state(model: nn.Module) -> dict[str, torch.Tensor]:
    return {
        k: v.detach().cpu().clone()
        for k, v in model.state_dict().items()
        if k.startswith(("ss_net.", "tl_net."))
    }


def frozen_check(model: nn.Module) -> Callable[[nn.Module], None]:
    """An invariant for fit(): the frozen auxiliary networks keep ``requires_grad = False``, eval
    mode, no gradients, and exactly the weights (and BatchNorm statistics) they were loaded with."""
    reference = _aux_state(model)

    def check(m: nn.Module) -> None:
        for name in ("ss_net", "tl_net"):
            aux = getattr(m, name, None)
            if aux is None:
                continue
            # The wrapped network is what runs (FrozenAuxiliary itself has no dropout or BN).
            if any(mod.training for mod in aux.net.modules()):
                raise RuntimeError(f"frozen {name} is in training mode")
            for pname, p in aux.named_parameters():
                if p.requires_grad or p.grad is not None:
                    raise RuntimeError(f"frozen {name}.{pname} has requires_grad or a gradient")
        now = _aux_state(m)
        for key, value in reference.items():
            if not torch.equal(value, now[key]):
                raise RuntimeError(f"frozen auxiliary tensor {key} changed during training")

    return check


class JobOptions(TypedDict, total=False):
    """The keyword arguments :func:`train` and ``aux_training.train_aux`` share (defaults in
    ``JOB_DEFAULTS``); :func:`train`'s docstring says what each means."""

    profile: str
    device: str
    resume: bool
    epochs: int | None
    seed: int
    workers: int | None
    batch_size: int | None
    training_config: TrainingConfig | str | Path | None
    overrides: Mapping[str, Any] | None
    log: Callable[..., None]


JOB_DEFAULTS: dict[str, Any] = {"profile": "quick", "device": "auto", "resume": True,
                                "epochs": None, "seed": 0, "workers": None, "batch_size": None,
                                "training_config": None, "overrides": None, "log": print}  # fmt: skip


def job_settings(job: str, options: Mapping[str, Any]) -> tuple[TrainingConfig, dict[str, Any]]:
    """(the job's TrainingConfig, every :class:`JobOptions` key with its default filled in);
    the device is checked first, so a wrong one fails before any data is read."""
    unknown = sorted(set(options) - set(JOB_DEFAULTS))
    if unknown:
        raise TypeError(f"unexpected keyword argument(s): {', '.join(unknown)}")
    o = {**JOB_DEFAULTS, **options}
    sizes = {"epochs": o["epochs"], "workers": o["workers"], "batch_size": o["batch_size"]}
    config = training_settings(
        o["profile"], job, o["training_config"], {**(o["overrides"] or {}), **sizes}
    )
    resolve_device(o["device"])
    return config, o


def train(
    agent: str | Path,
    data_root: str | Path,
    out_dir: str | Path,
    aux_dir: str | Path | None = None,
    image_init: str | Path | None = None,
    **options: Unpack[JobOptions],
) -> TrainResult:
    """Train one model row; returns the :class:`TrainResult` (checkpoints under ``out_dir``).

    agent: a row of agents/ (``transfuser``, ``cogtf``, ...) or a model-config YAML path.
    data_root: a collected dataset (``cogtf-bench collect``); train towns train, Town05 validates.
    aux_dir: where ``train-aux`` wrote ``ss/ss_net.pt`` / ``tl/tl_net.pt`` (default
        ``out_dir/../aux``); used by the SS/TL fusion variants unless their config names a file.
    image_init: a pre-trained image-encoder file (training/pretrain.py) every row starts its image
        branch from; ignored when the row's config names ``imagenet_weights`` (those win).
    options (keywords, :class:`JobOptions`):
        profile: ``quick`` (default) or ``paper`` — the model's profile and the training.yaml
        section. device: ``auto`` (default) | ``cpu`` | ``cuda``. resume: continue
        ``out_dir/last.pt`` if present (default True). seed: the initialisation and data-order
        seed (default 0). epochs, workers, batch_size, overrides: replace TrainingConfig fields.
        training_config: a TrainingConfig, or a training.yaml path (default:
        agents/shared/training.yaml). log: where progress lines go (default print).
    """
    config, o = job_settings("model", options)
    profile, seed, log = o["profile"], o["seed"], o["log"]
    out_dir = Path(out_dir)
    agent_name = Path(agent).stem  # "cogtf" or the YAML file's stem
    aux_dir = Path(aux_dir) if aux_dir is not None else out_dir.parent / "aux"
    model_config, aux_used = _row_config(agent, agent_name, profile, aux_dir, data_root, log)
    train_set, val_set = (_dataset(data_root, s, model_config, config) for s in ("train", "val"))
    seed_everything(seed)  # before building: the initialisation is part of the run
    model = _build(model_config, config, image_init)
    task = _task(agent, agent_name, profile, model, model_config, config, aux_used,
                 (train_set, val_set), data_root)  # fmt: skip
    if config.sampler == "balanced":
        task.sample_weights = _balanced_weights(data_root, config, len(train_set), log, agent_name)
    log(f"[{agent_name}] {task.metadata['row']} ({profile}): {len(train_set)} train / "
        f"{len(val_set)} val frames, batch {config.batch_size}, {config.epochs} epoch(s), "
        f"{sum(p.numel() for p in model.parameters() if p.requires_grad):,} trainable parameters, "
        f"image encoder: {task.metadata['weights']['image_encoder']}")  # fmt: skip
    return fit(task, config, out_dir, device=o["device"], resume=o["resume"], seed=seed, log=log)


def _row_config(agent, agent_name: str, profile: str, aux_dir: Path, data_root, log):
    """The row's model config with its auxiliary weights files resolved, and their metadata."""
    model_config = load_model_config(agent, profile)
    model_config, aux_used = resolve_aux_weights(
        model_config, agent_name, aux_dir, data_root, profile
    )
    if getattr(model_config, "reads_tl_view", False):
        log(f"[{agent_name}] its TL detector reads the TL view {aux_used['tl']['tl_view_size']} px "
            f"(sensors.tl_view {aux_used['tl']['tl_view']}), as {aux_used['tl']['path']} was trained")  # fmt: skip
    for kind, info in aux_used.items():
        if info["image_size"] not in (None, model_config.image_size):
            log(f"[{agent_name}] warning: the {kind.upper()} network was trained at "
                f"{info['image_size']} px but runs at the model's {model_config.image_size} px")  # fmt: skip
    return model_config, aux_used


def _dataset(data_root, split: str, model_config, config: TrainingConfig) -> Dataset:
    """One split with the inputs and targets the row's architecture and heads need."""
    heads = row_heads(model_config)
    options = {"image_size": model_config.image_size,
               "lidar_size": getattr(model_config, "lidar_size", None),
               "with_semantic": "ss" in heads, "with_lidar": architecture_of(model_config).lidar,
               "idle_keep_every": config.idle_keep_every,
               "with_tl_visibility": config.tl_label_frames == "head_in_view"
               and "tl" in heads,
               "with_tl_view": getattr(model_config, "reads_tl_view", False)}  # fmt: skip
    if not config.in_memory:
        return DrivingDataset(data_root, split, **options)
    decode = {"max_bytes": int(config.memory_gib * 2**30), "folder": config.decoded_dir}
    if not config.decode_all:
        return decoded_dataset(DrivingDataset(data_root, split, **options), **decode)
    # One decoded copy per collection and image size with every key, each row a view of it; the
    # BEV at its recorded side (lidar_size None) unless the row resizes it (image rows: never).
    everything = {**options, "with_semantic": True, "with_lidar": True, "lidar_size": None}
    whole = DrivingDataset(data_root, split, **everything)
    if options["with_lidar"] and options["lidar_size"] not in (None, whole[0]["lidar"].shape[-1]):
        whole = DrivingDataset(
            data_root, split, **{**everything, "lidar_size": options["lidar_size"]}
        )
    data = decoded_dataset(whole, **decode)
    keys = tuple(DrivingDataset(data_root, split, **options)[0])
    return KeySubset(data, keys)


def _balanced_weights(data_root, config: TrainingConfig, samples: int, log, name: str):
    """The ``balanced`` sampler's weights of the training split (its frames in the order every
    view of the split has: a decoded copy keeps the DrivingDataset's order)."""
    frames = DrivingDataset(data_root, "train", with_semantic=False, with_lidar=False,
                            idle_keep_every=config.idle_keep_every)  # fmt: skip
    if len(frames) != samples:  # a decoded copy of another selection: would mis-weight silently
        raise ConfigError(f"{data_root}: {len(frames)} weighted frames for {samples} samples")
    weights = balanced_weights(frames, config)
    red, slowing = frames.frame_classes()
    share = float(weights[torch.from_numpy(red)].sum() / weights.sum())
    log(f"[{name}] balanced sampler: {int(red.sum())} red-visible frames (x"
        f"{config.red_visible_weight:g}), {int((slowing & ~red).sum())} other decelerating (x"
        f"{config.decelerating_weight:g}) of {samples}; red-visible share of the draws "
        f"{share:.1%} (uniform: {red.mean():.1%})")  # fmt: skip
    return weights


def _build(model_config, config: TrainingConfig, image_init) -> nn.Module:
    """The row's model (seed the RNGs first), its image branch from ``image_init`` if given."""
    model = build_model(model_config)
    if image_init is not None and not getattr(model_config, "imagenet_weights", None):
        from cogtf_bench.training.pretrain import load_image_init

        model.weights_info["image_encoder"] = load_image_init(model, image_init)
    if config.channels_last:
        model = model.to(memory_format=torch.channels_last)
    return model


# Model-config fields added after trainings were kept (runs/quick): left out of a run's identity
# while at their default, so such a run still resumes (and its checkpoint loads to the same
# model: a missing field reads as its default).
LATE_DEFAULTS = {"tl_pooling": "avg", "tl_input": None}


class TLHeadMeter(Meter):
    """The TL head's stop/proceed accuracy on the validation split: ``tl_accuracy``, the
    fraction of frames whose argmax of ``tl_logits`` is the privileged ``tl_state`` label (every
    frame, the paper's label), over ``tl_frames`` frames."""

    def __init__(self) -> None:
        self.correct = 0
        self.frames = 0

    def update(self, outputs: dict[str, torch.Tensor], batch: dict[str, Any]) -> None:
        predicted = outputs["tl_logits"].detach().argmax(-1)
        self.correct += int((predicted == batch["tl_state"].to(predicted.device)).sum())
        self.frames += len(predicted)

    def compute(self) -> dict[str, Any]:
        accuracy = self.correct / self.frames if self.frames else float("nan")
        return {"tl_accuracy": accuracy, "tl_frames": self.frames}


def tl_head_accuracies(checkpoints: Mapping[tuple[str, int], str | Path]) -> dict[str, Any]:
    """The report's TL head file (``aux_metrics/tl_head.json``) from ``(row, seed) → best.pt``:
    ``{"kind": "tl_head", "rows": {row: {"seeds": {seed: tl_accuracy}, "frames": n}}}`` of the
    rows whose best epoch's validation has a TL head accuracy (rows without a TL head have none)."""
    from cogtf_bench.training.checkpoint import load_training_checkpoint

    rows: dict[str, dict[str, Any]] = {}
    for (row, seed), path in sorted(checkpoints.items()):
        val = load_training_checkpoint(path).get("metadata", {}).get("val", {})
        if isinstance(val.get("tl_accuracy"), float) and val["tl_accuracy"] == val["tl_accuracy"]:
            entry = rows.setdefault(row, {"seeds": {}, "frames": int(val["tl_frames"])})
            entry["seeds"][str(seed)] = val["tl_accuracy"]
    return {"kind": "tl_head", "rows": rows}


def config_identity(model_config) -> dict[str, Any]:
    """``to_mapping(model_config)`` without the :data:`LATE_DEFAULTS` fields at their default."""
    mapping = to_mapping(model_config)
    for name, default in LATE_DEFAULTS.items():
        if mapping.get(name, default) == default:
            mapping.pop(name, None)
    return mapping


def _task(agent, agent_name, profile, model, model_config, config, aux_used, splits, data_root):
    """The :class:`Task` fit() trains: the imitation step, identity, metadata and selection."""
    arch = model_config.architecture
    train_set, val_set = splits

    def step(net: nn.Module, batch: dict[str, Any]):
        if config.channels_last:
            batch = channels_last_batch(batch)
        outputs = net(**model_inputs(arch, batch))
        return outputs, model.loss(outputs, batch)

    weights = dict(getattr(model, "weights_info", {}))
    metadata = {
        "row": _row_name(agent),
        "weights": {
            "image_encoder": weights.get("image_encoder", "random init (no imagenet_weights)"),
            **({"lidar_encoder": "random init"} if architecture_of(model_config).lidar else {}),
        },
        "auxiliary_networks": aux_used,
        "data": dataset_fingerprint(data_root, len(train_set), len(val_set)),
    }
    return Task(
        name=agent_name,
        model=model,
        train_set=train_set,
        val_set=val_set,
        step=step,
        collate=collate,
        check=frozen_check(model) if aux_used else None,
        meter=TLHeadMeter if "tl" in row_heads(model_config) else None,  # validation metrics only
        identity={
            "kind": "model",
            "agent": agent_name,
            "profile": profile,
            "model_config": config_identity(model_config),
        },
        metadata=metadata,
        select=architecture_of(model_config).select,  # models/registry.py ARCHITECTURES
    )
