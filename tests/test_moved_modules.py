"""The old import paths of the moved modules (cogtf_bench/moved.py): each warns and gives the same
objects; nothing inside the package uses them; the registered ids name the new paths."""

from __future__ import annotations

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

# Imports every module of the package but the aliases in a fresh interpreter (an earlier import in
# this process would hide a warning) and prints the FutureWarnings that name cogtf_bench.
_IMPORT_ALL = """
import importlib, json, pkgutil, sys, warnings
import cogtf_bench
aliases = set(sys.argv[1:])
names = [m.name for m in pkgutil.walk_packages(cogtf_bench.__path__, "cogtf_bench.")]
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    for name in names:
        if name not in aliases:
            importlib.import_module(name)
print(json.dumps({"modules": len(names), "warnings": [
    f"{w.category.__name__}: {w.message}" for w in caught
    if issubclass(w.category, FutureWarning) and "cogtf_bench" in str(w.message)]}))
"""


def _import_all(*aliases: str) -> dict:
    """Run :data:`_IMPORT_ALL` on this checkout's package (aliases: the modules it skips)."""
    env = {**os.environ, "PYTHONPATH": str(PACKAGE.parent)}
    command = [sys.executable, "-c", _IMPORT_ALL, *aliases]
    done = subprocess.run(command, capture_output=True, text=True, check=True, timeout=240, env=env)
    return json.loads(done.stdout.splitlines()[-1])


def test_no_module_of_the_package_imports_an_old_path() -> None:
    result = _import_all(*ALIASES)
    assert result["modules"] > 100  # the walk found the package's modules
    assert result["warnings"] == []


def test_the_import_walk_sees_an_alias_imported_inside_the_package() -> None:
    # The check above can fail: the same walk, told that no module is an alias, meets them all.
    found = _import_all()["warnings"]
    assert len(found) == len(MOVED), found
    assert all(w.startswith("MovedModuleWarning: cogtf_bench.") for w in found), found


@pytest.mark.parametrize("old", sorted(MOVED))
def test_each_old_path_warns_and_gives_the_same_objects(old: str) -> None:
    new = importlib.import_module(f"cogtf_bench.{MOVED[old]}")
    sys.modules.pop(f"cogtf_bench.{old}", None)  # re-run the alias, as a first import would
    with pytest.warns(MovedModuleWarning, match=rf"cogtf_bench\.{old} moved to {new.__name__}"):
        alias = importlib.import_module(f"cogtf_bench.{old}")
    assert issubclass(MovedModuleWarning, FutureWarning)
    public = [name for name in vars(new) if not name.startswith("_")]
    assert public, new
    assert all(getattr(alias, name) is getattr(new, name) for name in public), old
    assert getattr(alias, "__all__", None) == getattr(new, "__all__", None)
    assert Path(alias.__file__) == PACKAGE / f"{old}.py" != Path(new.__file__)


def test_old_entry_point_and_registered_ids() -> None:
    from gymnasium.envs.registration import load_env_creator

    from cogtf_bench.environments.carla_towns import CarlaTownEnv
    from cogtf_bench.environments.sumo import CogTFEnv

    sys.modules.pop("cogtf_bench.env", None)
    with pytest.warns(MovedModuleWarning):
        assert load_env_creator("cogtf_bench.env:CogTFEnv") is CogTFEnv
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
