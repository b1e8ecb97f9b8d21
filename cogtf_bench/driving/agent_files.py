"""The one reader of agents/*.yaml: a row's file found by name or path, its top level checked.

Schema of ``agents/<row>.yaml`` (``base: shared/<file>.yaml`` deep-merges a shared file under the
row first, :func:`cogtf_bench.configuration.load_config_file`)::

    name: Expert (privileged autopilot)       # the leaderboard row label (default: the stem)
    class: cogtf_bench.expert.agent:ExpertAgent   # any importable Agent subclass (module:Class)
    params: {target_speed: 7.0}                # keyword arguments of the class
    model: {architecture: transfuser, ...}     # a model row: read by cogtf_bench.models.registry
    profiles: {quick: {...}, paper: {}}        # a model row: per-profile overrides of ``model``

Who reads which part: :mod:`cogtf_bench.driving.config` (``name``, ``class``, ``params``: the
driving agent), :mod:`cogtf_bench.models.registry` (``model``, ``profiles``: the network),
:func:`cogtf_bench.expert.agent.load_expert_config` (the expert's ``params``). A model row
without ``class`` is driven by the class the evaluation layer registers with
:func:`cogtf_bench.driving.config.register_model_agent`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cogtf_bench.configuration import ConfigError, load_config_file
from cogtf_bench.resources import agents_dir

TOP_LEVEL_KEYS = ("name", "class", "params", "model", "profiles")
MOVED_TRAINING_FILE = "training.yaml"  # agents/training.yaml: now agents/shared/training.yaml


@dataclass(frozen=True)
class AgentFile:
    """One agents/ file after its ``base`` merge: where it is and its checked top level."""

    path: Path
    data: dict[str, Any]

    @property
    def is_model(self) -> bool:
        """Whether it is a model row (a ``model`` section)."""
        return "model" in self.data

    @property
    def params(self) -> dict[str, Any]:
        return dict(self.data.get("params") or {})


def agent_file_path(name_or_path: str | Path) -> Path:
    """Resolve ``expert`` or ``agents/expert.yaml`` or any path to a YAML file."""
    candidate = Path(name_or_path)
    if candidate.suffix in (".yaml", ".yml") or (
        isinstance(name_or_path, Path) and candidate.is_file()
    ):
        if not candidate.is_file():
            raise ConfigError(f"agent config {candidate} does not exist")
        return candidate
    path = agents_dir() / f"{name_or_path}.yaml"
    if not path.is_file():
        names = ", ".join(sorted(p.stem for p in agents_dir().glob("*.yaml")))
        raise ConfigError(f"unknown agent {str(name_or_path)!r}; available in agents/: {names}")
    return path


def read_agent_file(name_or_path: str | Path) -> AgentFile:
    """Load an agents/ file and check its top level (errors name the file and key)."""
    path = agent_file_path(name_or_path)
    if path.resolve() == (agents_dir() / MOVED_TRAINING_FILE).resolve():
        raise ConfigError(
            f"{path} is not an agent row: the training settings live in "
            f"agents/shared/training.yaml (moved from agents/training.yaml)"
        )
    data = load_config_file(path) or {}
    if not isinstance(data, Mapping):
        raise ConfigError(f"{path}: expected a mapping at the top level")
    unknown = sorted(str(k) for k in data if k not in TOP_LEVEL_KEYS)
    if unknown:
        raise ConfigError(f"{path}: unknown key(s) {unknown}; valid: {', '.join(TOP_LEVEL_KEYS)}")
    for key in ("params", "model"):
        if data.get(key) is not None and not isinstance(data[key], Mapping):
            raise ConfigError(f"{path}: {key} must be a mapping")
    return AgentFile(path, dict(data))


def list_agent_files(models_only: bool = False) -> list[str]:
    """File stems of agents/*.yaml (only the model rows with ``models_only``)."""
    stems = sorted(p.stem for p in agents_dir().glob("*.yaml") if p.name != MOVED_TRAINING_FILE)
    return [s for s in stems if not models_only or read_agent_file(s).is_model]
