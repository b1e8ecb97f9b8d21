"""Model configs in agents/, the architectures, and the one place that turns them into modules.

The file is read by :mod:`cogtf_bench.driving.agent_files` (the one reader of agents/); the model part of
an agents/<row>.yaml (after its ``base``, e.g. agents/shared/transfuser.yaml, is deep-merged under
it: :func:`cogtf_bench.configuration.load_config_file`)::

    base: shared/transfuser.yaml       # optional: the shared fields, relative to the row's folder
    name: Early fusion (SS)            # the leaderboard row label (docs/design.md §1 Table 1)
    class: module:AgentClass           # optional: the driving agent (default: ModelAgent)
    params: {...}                      # optional: agent parameters (controller etc.), not read here
    model:                             # the model section; keys of the architecture's config
      architecture: transfuser         #   transfuser | aim | cilrs
      ss_fusion: early                 #   transfuser only: none | early | late | all
      tl_fusion: none                  #   transfuser only: none | early | late | all
      aux_heads: none                  #   transfuser only: none | tl | ss | tl_ss
      loss_weights: {wp: 1.0, tl: 1.0, ss: 0.3}
      ...                              #   any other field of TransFuserConfig / AIMConfig / CILRSConfig
    profiles:                          # per-profile overrides, deep-merged into `model`
      quick: {image_size: 128, width_mult: 0.25, n_layer: 2, anchors: 4, ss_net: {...}}
      paper: {}

Unknown keys anywhere, an unknown architecture or profile, and knobs that do not apply to the
architecture raise :class:`~cogtf_bench.configuration.ConfigError` naming the file and key.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch.nn as nn

from cogtf_bench.configuration import ConfigError, deep_merge, from_mapping, profile_section
from cogtf_bench.driving.agent_files import list_agent_files, read_agent_file
from cogtf_bench.models.aim import AIM, AIMConfig
from cogtf_bench.models.cilrs import CILRS, CILRSConfig
from cogtf_bench.models.transfuser import TransFuser, TransFuserConfig
from cogtf_bench.resources import agents_dir
from cogtf_bench.sensors.suite import MEASUREMENTS


@dataclass(frozen=True)
class Architecture:
    """Everything the package knows of an architecture: the one place its name is branched on.

    config, module: its config dataclass and ``nn.Module``.
    sensors: the observation keys its driving agent reads (cogtf_bench.sensors.suite names).
    inputs: the ``forward`` arguments a training batch feeds besides ``image`` (the dataset's
        ``rgb``), by dataset key.
    output: what drives: ``waypoints`` (ego frame, m, through the PID) or ``control`` (steer,
        throttle, brake).
    select: the validation term that picks best.pt (training/loop.py ``Task.select``).
    knobs: the Cognitive TransFuser fields it has (ss/tl fusion, auxiliary heads; ``forward``
        then takes ``with_heads``); other architectures accept them only at ``none``.
    """

    config: type
    module: type[nn.Module]
    sensors: tuple[str, ...]
    inputs: tuple[str, ...]
    output: str
    select: str
    knobs: tuple[str, ...] = ()

    @property
    def lidar(self) -> bool:
        """Whether it reads the LiDAR BEV (dataset ``lidar``, observation ``lidar``)."""
        return "lidar" in self.inputs


# The Cognitive TransFuser knobs exist on TransFuser only.
TRANSFUSER_ONLY = ("ss_fusion", "tl_fusion", "aux_heads")
# best.pt by the waypoint L1 alone (both released codes), so rows with auxiliary heads are
# picked by the same criterion as TransFuser; CILRS has no waypoints: its loss.
ARCHITECTURES: dict[str, Architecture] = {
    "transfuser": Architecture(TransFuserConfig, TransFuser, ("rgb", "lidar", *MEASUREMENTS),
                               ("lidar", "speed", "target_point"), "waypoints", "wp",
                               TRANSFUSER_ONLY),
    "aim": Architecture(AIMConfig, AIM, ("rgb", *MEASUREMENTS), ("speed", "target_point"),
                        "waypoints", "wp"),
    "cilrs": Architecture(CILRSConfig, CILRS, ("rgb", *MEASUREMENTS),
                          ("speed", "target_point", "command"), "control", "loss"),
}  # fmt: skip
DEFAULT_ARCHITECTURE = "transfuser"  # a model section without ``architecture``
PROFILES = ("quick", "paper")

ModelConfig = TransFuserConfig | AIMConfig | CILRSConfig


def model_config_path(path_or_name: str | Path) -> Path:
    """A path to a YAML file, or a row's file stem in agents/ (``early_fusion_ss``)."""
    path = Path(path_or_name)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return path
    candidate = agents_dir() / f"{path_or_name}.yaml"
    if not candidate.is_file():
        raise ConfigError(
            f"no model config {path_or_name!r}: {candidate} does not exist; "
            f"available: {', '.join(list_model_configs())}"
        )
    return candidate


def list_model_configs() -> list[str]:
    """File stems of agents/*.yaml that have a ``model`` section."""
    return list_agent_files(models_only=True)


def read_model_file(path_or_name: str | Path) -> tuple[Path, dict[str, Any]]:
    """The checked top level of a model row's file (cogtf_bench.driving.agent_files, the one reader),
    which must have a ``name`` and a ``model`` section."""
    file = read_agent_file(model_config_path(path_or_name))
    for key in ("name", "model"):
        if key not in file.data:
            raise ConfigError(f"{file.path}: missing required key {key!r}")
    return file.path, file.data


def model_config_from_mapping(data: Mapping[str, Any], where: str = "model") -> ModelConfig:
    """Pick the architecture's config class and validate ``data`` into it."""
    data = dict(data)
    arch = data.get("architecture", DEFAULT_ARCHITECTURE)
    if arch not in ARCHITECTURES:
        raise ConfigError(
            f"{where}.architecture: {arch!r} is not one of {', '.join(map(repr, ARCHITECTURES))}"
        )
    entry = ARCHITECTURES[arch]
    for key in (k for k in TRANSFUSER_ONLY if k not in entry.knobs):
        if key in data and data[key] != "none":
            owners = " ".join(repr(n) for n, a in ARCHITECTURES.items() if key in a.knobs)
            raise ConfigError(
                f"{where}.{key}: {data[key]!r} is invalid for architecture {arch!r}; "
                f"{key} applies to architecture {owners} only (use 'none')"
            )
        data.pop(key, None)
    return from_mapping(entry.config, data, where=where)


def architecture_of(config: ModelConfig) -> Architecture:
    """The :class:`Architecture` entry of a model config."""
    return ARCHITECTURES[config.architecture]


def row_heads(config: ModelConfig) -> tuple[str, ...]:
    """The auxiliary outputs a row trains (``ss``, ``tl``; TransFuserConfig.heads), () for an
    architecture without the Cognitive TransFuser knobs."""
    return config.heads if architecture_of(config).knobs else ()


def load_model_config(path_or_name: str | Path, profile: str = "paper") -> ModelConfig:
    """Model config of one leaderboard row at one profile (``quick`` or ``paper``)."""
    path, data = read_model_file(path_or_name)
    overrides = profile_section(data.get("profiles"), profile, f"{path}:profiles", choices=PROFILES)
    merged = deep_merge(data["model"], overrides)
    return model_config_from_mapping(merged, where=f"{path}:model[{profile}]")


def model_row_name(path_or_name: str | Path) -> str:
    """The leaderboard row label (``name``) of a model config."""
    path, data = read_model_file(path_or_name)
    if not isinstance(data["name"], str):
        raise ConfigError(f"{path}: 'name' must be a string")
    return data["name"]


def build_model(config: ModelConfig) -> nn.Module:
    """The module for a config (TransFuser with its variant knobs, AIM or CILRS)."""
    for entry in ARCHITECTURES.values():
        if isinstance(config, entry.config):
            return entry.module(config)
    raise TypeError(f"build_model: {type(config).__name__} is not a model config")
