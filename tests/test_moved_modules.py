"""The old import paths of the moved modules (cogtf_bench/moved.py): each warns and gives the new
module itself; nothing inside the package uses them; the registered ids name the new paths."""

from __future__ import annotations

import ast
import importlib
import json
import os
import pickle
import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import pytest

import cogtf_bench
from cogtf_bench.moved import MOVED, MovedModuleWarning

PACKAGE = Path(cogtf_bench.__file__).resolve().parent
ALIASES = [f"cogtf_bench.{old}" for old in MOVED]

# Imports every module of the package, then the names given (old paths), in a fresh interpreter (an
# earlier import in this process would hide a warning); prints the FutureWarnings naming cogtf_bench.
_IMPORT_ALL = """
import importlib, json, pkgutil, sys, warnings
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    import cogtf_bench
    names = [m.name for m in pkgutil.walk_packages(cogtf_bench.__path__, "cogtf_bench.")]
    for name in names + sys.argv[1:]:
        importlib.import_module(name)
print(json.dumps({"modules": len(names), "warnings": [
    f"{w.category.__name__}: {w.message}" for w in caught
    if issubclass(w.category, FutureWarning) and "cogtf_bench" in str(w.message)]}))
"""


def _import_all(*old_paths: str) -> dict:
    """Run :data:`_IMPORT_ALL` on this checkout's package (``old_paths``: imported after it)."""
    env = {**os.environ, "PYTHONPATH": str(PACKAGE.parent)}
    command = [sys.executable, "-c", _IMPORT_ALL, *old_paths]
    done = subprocess.run(command, capture_output=True, text=True, check=True, timeout=240, env=env)
    return json.loads(done.stdout.splitlines()[-1])


def test_no_module_of_the_package_imports_an_old_path() -> None:
    result = _import_all()
    assert result["modules"] > 100  # the walk found the package's modules
    assert result["warnings"] == []
    imported = [
        f"{path.relative_to(PACKAGE)}: {name}"
        for path in sorted(PACKAGE.rglob("*.py"))
        for name in _imported_names(path)
        if name in ALIASES
    ]
    assert not imported, imported


def _imported_names(path: Path) -> set[str]:
    """Every module ``path`` imports (``from a import b`` gives ``a`` and ``a.b``)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found |= {node.module} | {f"{node.module}.{a.name}" for a in node.names}
    return found


def test_the_checks_see_an_old_path_imported() -> None:
    # The checks above can fail: the walk records each old path's warning, the scan its import.
    assert "cogtf_bench.env" in _imported_names(Path(__file__))  # the import in the test below
    found = _import_all(*ALIASES)["warnings"]
    assert len(found) == len(MOVED), found
    assert all(w.startswith("MovedModuleWarning: cogtf_bench.") for w in found), found


@pytest.mark.parametrize("old", sorted(MOVED))
def test_each_old_path_warns_and_gives_the_same_objects(old: str) -> None:
    new = importlib.import_module(f"cogtf_bench.{MOVED[old]}")
    sys.modules.pop(f"cogtf_bench.{old}", None)  # re-run the alias, as a first import would
    with pytest.warns(MovedModuleWarning, match=rf"cogtf_bench\.{old} moved to {new.__name__}"):
        alias = importlib.import_module(f"cogtf_bench.{old}")
    assert issubclass(MovedModuleWarning, FutureWarning)
    assert alias is new and new.__name__ == f"cogtf_bench.{MOVED[old]}"  # the same objects
    assert not (PACKAGE / f"{old}.py").exists()  # a rename for git, no file at the old path
    sys.modules.pop(f"cogtf_bench.{old}")
    delattr(cogtf_bench, old)  # the import set it on the package; a first import finds none
    with pytest.warns(MovedModuleWarning):  # the same through `from cogtf_bench import <old>`
        exec(f"from cogtf_bench import {old} as again", namespace := {})
    assert namespace["again"] is new


def test_old_entry_point_and_registered_ids() -> None:
    from gymnasium.envs.registration import load_env_creator

    from cogtf_bench.environments.carla_towns import CarlaTownEnv
    from cogtf_bench.environments.sumo import CogTFEnv

    sys.modules.pop("cogtf_bench.env", None)
    with pytest.warns(MovedModuleWarning):
        assert load_env_creator("cogtf_bench.env:CogTFEnv") is CogTFEnv
    from cogtf_bench.env import CogTFEnv as old  # noqa: F401  (an old path, seen by the scan)

    assert old is CogTFEnv
    with warnings.catch_warnings():
        warnings.simplefilter("error", FutureWarning)
        spec = gymnasium.spec("CogTF-Town05Short-v0")
        assert load_env_creator(spec.entry_point) is CogTFEnv
        assert spec.vector_entry_point == "cogtf_bench.environments.vector:make_vector_env"
        carla = gymnasium.spec("CogTF-CarlaTown05Short-v0")
        assert load_env_creator(carla.entry_point) is CarlaTownEnv


def test_a_pickle_naming_an_old_path_still_loads() -> None:
    from cogtf_bench.leaderboard.criteria import CriteriaConfig

    config = CriteriaConfig()
    fresh = pickle.dumps(config, protocol=0)  # protocol 0 names the class as text
    assert b"cogtf_bench.leaderboard.criteria" in fresh
    old = fresh.replace(b"cogtf_bench.leaderboard.criteria", b"cogtf_bench.criteria")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MovedModuleWarning)
        loaded = pickle.loads(old)
    assert type(loaded) is CriteriaConfig and loaded == config
