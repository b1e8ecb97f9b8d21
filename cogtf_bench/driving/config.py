"""Agent configs in agents/: which class drives, with which parameters (one file per row).

The file's schema and its reader are :mod:`cogtf_bench.driving.agent_files`. ``class`` names any
importable Agent subclass (``module:Class``) and ``params`` its keyword arguments; a model row
without ``class`` is driven by the class the evaluation layer registers with
:func:`register_model_agent` (:class:`cogtf_bench.evaluation.model_agent.ModelAgent`: the trained
model + TransFuser's PID controller). A user's own agent is a config naming its class; it then
goes through ``cogtf-bench evaluate`` and into the report like ours.
"""

from __future__ import annotations

import importlib
import inspect
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cogtf_bench.configuration import ConfigError
from cogtf_bench.driving.agent import Agent
from cogtf_bench.driving.agent_files import read_agent_file

# The driver of the model rows without ``class``, registered by the layer that defines it.
_MODEL_AGENT: dict[str, type[Agent]] = {}


def register_model_agent(cls: type[Agent]) -> type[Agent]:
    """Make ``cls`` the driver of the model rows without ``class`` (a class decorator)."""
    _MODEL_AGENT["class"] = cls
    return cls


def model_agent_class() -> type[Agent]:
    """The registered model-row driver (import cogtf_bench.evaluation.model_agent first)."""
    if "class" not in _MODEL_AGENT:
        raise ConfigError(
            "no driver for model rows is registered: import cogtf_bench.evaluation.model_agent "
            "(it registers ModelAgent with agent_config.register_model_agent)"
        )
    return _MODEL_AGENT["class"]


def class_path_of(cls: type) -> str:
    """``module:Class`` of a class (the form a config's ``class`` takes)."""
    return f"{cls.__module__}:{cls.__qualname__}"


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


def load_agent_spec(name_or_path: str | Path) -> AgentSpec:
    """Read and validate an agent config (errors name the file and key). A model row without
    ``class`` gets an empty ``class_path``: :func:`build_agent` drives it with the registered
    :func:`model_agent_class`."""
    file = read_agent_file(name_or_path)
    path, data = file.path, file.data
    class_path = data.get("class") or ""
    if not class_path and not file.is_model:
        raise ConfigError(f"{path}: needs 'class: module:Class' (or a 'model' section)")
    if class_path and ":" not in str(class_path):
        raise ConfigError(f"{path}: class {class_path!r} must look like 'package.module:ClassName'")
    name = str(data.get("name", path.stem))
    return AgentSpec(path, name, str(class_path), file.params, file.is_model)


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
    cls = import_class(spec.class_path, str(spec.path)) if spec.class_path else model_agent_class()
    if not (isinstance(cls, type) and issubclass(cls, Agent)):
        raise ConfigError(
            f"{spec.path}: {spec.class_path} is not a cogtf_bench.driving.agent.Agent subclass"
        )
    class_path = spec.class_path or class_path_of(cls)
    signature = inspect.signature(cls.__init__)
    # Only context the constructor names explicitly: a **params catch-all is for config fields.
    kwargs = {k: v for k, v in context.items() if k in signature.parameters}
    if "config_path" in signature.parameters:
        kwargs["config_path"] = spec.path
    try:
        return cls(**spec.params, **kwargs)
    except TypeError as error:
        raise ConfigError(
            f"{spec.path}: cannot construct {class_path} with params {spec.params} ({error})"
        ) from error
