"""The old import paths of the modules that moved into sub-packages (kept for one release).

``cogtf_bench/env.py`` and its siblings are aliases: each warns once, on import, with a
:class:`MovedModuleWarning` (a FutureWarning) naming the new path, and re-exports the new module's
public names (the same objects, so ``cogtf_bench.env:CogTFEnv`` entry points, pickles naming an old
path and ``isinstance`` checks keep working). Nothing inside the package imports an alias
(tests/test_layering.py puts them above every layer).
"""

from __future__ import annotations

import warnings
from types import ModuleType
from typing import Any

# old module (under cogtf_bench.) -> new module; the aliases at the old paths read this.
MOVED: dict[str, str] = {
    "env": "environments.sumo",
    "env_core": "environments.core",
    "env_config": "environments.config",
    "carla_env": "environments.carla_towns",
    "registration": "environments.registration",
    "vector": "environments.vector",
    "agent_api": "driving.agent",
    "agent_config": "driving.config",
    "agent_files": "driving.agent_files",
    "sb3_agent": "driving.sb3",
    "executor": "execution.executor",
    "ray_executor": "execution.ray_executor",
    "workers": "execution.workers",
    "interrupts": "execution.interrupts",
    "progress": "execution.progress",
    "criteria": "leaderboard.criteria",
    "scoring": "leaderboard.scoring",
    "infractions": "leaderboard.infractions",
}


class MovedModuleWarning(FutureWarning):
    """An old import path of a moved module was used; it goes in the next release."""


def reexport(old_name: str, new: ModuleType, namespace: dict[str, Any]) -> None:
    """Warn that ``old_name`` moved to ``new`` and fill the alias's ``namespace`` with ``new``'s
    public names (every name not starting with ``_``; ``__all__`` as ``new`` declares it)."""
    warnings.warn(
        f"{old_name} moved to {new.__name__}; import it from there "
        f"({old_name} goes in the next release)",
        MovedModuleWarning,
        stacklevel=3,
    )
    namespace.update({k: v for k, v in vars(new).items() if not k.startswith("_")})
    if hasattr(new, "__all__"):
        namespace["__all__"] = list(new.__all__)
