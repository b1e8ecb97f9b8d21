"""The old import paths of the modules that moved into sub-packages (kept for one release).

``import cogtf_bench.env`` (and its siblings in :data:`MOVED`) still works: :class:`MovedFinder`,
installed by ``import cogtf_bench``, answers an old name with the new module itself (the same
object, so ``cogtf_bench.env:CogTFEnv`` entry points, pickles naming an old path, ``isinstance``
checks and monkeypatching keep working) and warns once, on that first import, with a
:class:`MovedModuleWarning` (a FutureWarning) naming the new path. No file stays at an old path,
so git sees each move as a rename (merges of edits made at the old path follow it). Nothing
inside the package imports an old path (tests/test_moved_modules.py).
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import warnings
from types import ModuleType

# old module (under cogtf_bench.) -> new module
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


class _MovedLoader(importlib.abc.Loader):
    """Loads an old name as its new module (imported first), warning that it moved."""

    def __init__(self, old_name: str, new_name: str) -> None:
        self.old_name, self.new_name = old_name, new_name

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> ModuleType:
        return importlib.import_module(self.new_name)

    def exec_module(self, module: ModuleType) -> None:
        warnings.warn(
            f"{self.old_name} moved to {self.new_name}; import it from there "
            f"({self.old_name} goes in the next release)",
            MovedModuleWarning,
            stacklevel=2,
        )


_OLD_TO_NEW = {f"cogtf_bench.{old}": f"cogtf_bench.{new}" for old, new in MOVED.items()}


class MovedFinder(importlib.abc.MetaPathFinder):
    """Finds the old names of :data:`MOVED` (``cogtf_bench.env``, ...), and nothing else."""

    def find_spec(self, fullname: str, path=None, target=None):
        new_name = _OLD_TO_NEW.get(fullname)
        if new_name is None:
            return None
        return importlib.machinery.ModuleSpec(fullname, _MovedLoader(fullname, new_name))


def install() -> None:
    """Put :class:`MovedFinder` on ``sys.meta_path`` (once; after the path finders, so a real
    module always wins)."""
    if not any(isinstance(finder, MovedFinder) for finder in sys.meta_path):
        sys.meta_path.append(MovedFinder())
