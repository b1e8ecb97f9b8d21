"""Agent configs in agents/: which class drives, with which parameters (one file per row).

Schema of ``agents/<row>.yaml`` (model rows add ``model``/``profiles``, read by
:mod:`cogtf_bench.models.registry`; ``base: shared/<file>.yaml`` deep-merges a shared file under
the row, :func:`cogtf_bench.configuration.load_config_file`)::

    name: Expert (privileged autopilot)       # the leaderboard row label
    class: cogtf_bench.expert.agent:ExpertAgent   # any importable Agent subclass (module:Class)
    params: {target_speed: 7.0}                # keyword arguments of the class

A model row without ``class`` is driven by :class:`cogtf_bench.evaluation.model_agent.ModelAgent`
(the trained model + TransFuser's PID controller). A user's own agent is a config naming its
class; it then goes through ``cogtf-bench evaluate`` and into the report like ours.
"""

from __future__ import annotations

import importlib
import inspect
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cogtf_bench.agent_api import Agent
from cogtf_bench.configuration import ConfigError, load_config_file
from cogtf_bench.resources import agents_dir

TOP_LEVEL_KEYS = ("name", "class", "params", "model", "profiles")
MODEL_AGENT_CLASS = "cogtf_bench.evaluation.model_agent:ModelAgent"
MOVED_TRAINING_FILE = "training.yaml"  # agents/training.yaml: now agents/shared/training.yaml


@dataclass(frozen=True)
class AgentSpec:
    """A parsed agent config: where it came from, its row name, class and parameters."""

    path: Path
    name: str
    class_path: str
    params: dict[str, Any] = field(default_factory=dict)
    is_model: bool = False

    @property
    def key(self) -> str:
        """Short identifier (the file stem), used for results file names."""
        return self.path.stem


def agent_config_path(name_or_path: str | Path) -> Path:
    """Resolve ``expert`` or ``agents/expert.yaml`` or any path to a YAML file."""
    candidate = Path(name_or_path)
    if candidate.suffix in (".yaml", ".yml"):
        if not candidate.is_file():
            raise ConfigError(f"agent config {candidate} does not exist")
        return candidate
    path = agents_dir() / f"{name_or_path}.yaml"
    if not path.is_file():
        names = ", ".join(sorted(p.stem for p in agents_dir().glob("*.yaml")))
        raise ConfigError(f"unknown agent {str(name_or_path)!r}; available in agents/: {names}")
    return path


def load_agent_spec(name_or_path: str | Path) -> AgentSpec:
    """Read and validate an agent config (errors name the file and key)."""
    path = agent_config_path(name_or_path)
    if path.resolve() == (agents_dir() / MOVED_TRAINING_FILE).resolve():
        raise ConfigError(
            f"{path} is not an agent row: the training settings live in "
            f"agents/shared/training.yaml (moved from agents/training.yaml)"
        )
    data = load_config_file(path) or {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level")
    unknown = sorted(set(data) - set(TOP_LEVEL_KEYS))
    if unknown:
        raise ConfigError(f"{path}: unknown key(s) {unknown}; valid: {', '.join(TOP_LEVEL_KEYS)}")
    is_model = "model" in data
    class_path = data.get("class") or (MODEL_AGENT_CLASS if is_model else None)
    if not class_path:
        raise ConfigError(f"{path}: needs 'class: module:Class' (or a 'model' section)")
    if ":" not in str(class_path):
        raise ConfigError(f"{path}: class {class_path!r} must look like 'package.module:ClassName'")
    params = data.get("params") or {}
    if not isinstance(params, dict):
        raise ConfigError(f"{path}: params must be a mapping")
    return AgentSpec(
        path, str(data.get("name", path.stem)), str(class_path), dict(params), is_model
    )


def import_class(class_path: str, where: str = "agent config") -> type:
    """The class named ``module:Class``, with an error naming what failed to import."""
    module_name, _, class_name = class_path.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as error:
        raise ConfigError(f"{where}: cannot import module {module_name!r} ({error})") from error
    try:
        return getattr(module, class_name)
    except AttributeError:
        raise ConfigError(f"{where}: module {module_name!r} has no class {class_name!r}") from None


def build_agent(spec: AgentSpec, **context: Any) -> Agent:
    """Instantiate the agent of ``spec``.

    ``context`` (e.g. ``checkpoint``, ``profile``, ``ego``) is passed for the keyword arguments
    the constructor names, ``config_path`` if it names that; ``params`` always are.
    """
    cls = import_class(spec.class_path, where=str(spec.path))
    if not (isinstance(cls, type) and issubclass(cls, Agent)):
        raise ConfigError(
            f"{spec.path}: {spec.class_path} is not a cogtf_bench.agent_api.Agent subclass"
        )
    signature = inspect.signature(cls.__init__)
    # Only context the constructor names explicitly: a **params catch-all is for config fields.
    kwargs = {k: v for k, v in context.items() if k in signature.parameters}
    if "config_path" in signature.parameters:
        kwargs["config_path"] = spec.path
    try:
        return cls(**spec.params, **kwargs)
    except TypeError as error:
        raise ConfigError(
            f"{spec.path}: cannot construct {spec.class_path} with params {spec.params} ({error})"
        ) from error
