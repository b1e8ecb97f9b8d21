"""Gymnasium registration of the environments listed in envs/presets.yaml.

Gymnasium 1.x no longer loads entry points, so ``import cogtf_bench`` registers them; that also
makes ``gymnasium.make("cogtf_bench:CogTF-Town05Short-v0")`` work (Gymnasium imports the module
named before the colon).
"""

from __future__ import annotations

import gymnasium

ENV_ENTRY_POINT = "cogtf_bench.environments.sumo:CogTFEnv"
VECTOR_ENTRY_POINT = "cogtf_bench.environments.vector:make_vector_env"


def env_id(preset: str) -> str:
    """The Gymnasium id of a preset: ``Town05Short`` -> ``CogTF-Town05Short-v0``."""
    return f"CogTF-{preset}-v0"


def register_environments() -> list[str]:
    """Register every preset (idempotent); returns the ids."""
    from cogtf_bench.environments.config import load_presets

    ids = []
    for preset in load_presets():
        name = env_id(preset)
        if name not in gymnasium.registry:
            gymnasium.register(
                id=name,
                entry_point=ENV_ENTRY_POINT,
                vector_entry_point=VECTOR_ENTRY_POINT,  # one process per SUMO (vector.py)
                kwargs={"preset": preset},
                disable_env_checker=False,
            )
        ids.append(name)
    # The highway-env ids are registered too but not returned (register_highway_environments
    # returns them): tools that read every id in ENV_IDS as a SUMO preset keep working.
    register_highway_environments()
    register_carla_environments()
    return ids


# --------------------------------------------------------------------------- CARLA towns
CARLA_ENTRY_POINT = "cogtf_bench.environments.carla_towns:CarlaTownEnv"


def register_carla_environments() -> list[str]:
    """Register CARLA's real towns (``CogTF-CarlaTown05Long-v0``, ...; cogtf_bench/environments/carla_towns.py);
    idempotent. They need the user's CARLA data folder only when made."""
    ids = []
    for preset, (town, kind) in {"CarlaTown05Long": ("Town05", "long"),
                                 "CarlaTown05Short": ("Town05", "short")}.items():  # fmt: skip
        name = env_id(preset)
        if name not in gymnasium.registry:
            gymnasium.register(id=name, entry_point=CARLA_ENTRY_POINT, vector_entry_point=None,
                               kwargs={"town": town, "kind": kind}, disable_env_checker=False)  # fmt: skip
        ids.append(name)
    return ids


# --------------------------------------------------------------------------- highway-env
HIGHWAY_ENTRY_POINT = "cogtf_bench.highway.env:HighwayCogTFEnv"


def register_highway_environments() -> list[str]:
    """Register the highway-env environments (``CogTF-HighwayIntersection-v0``, ...); idempotent.

    Cheap: highway-env itself is imported only when one of them is made.
    """
    from cogtf_bench.highway.presets import HIGHWAY_PRESETS

    ids = []
    for preset in HIGHWAY_PRESETS:
        name = env_id(preset)
        if name not in gymnasium.registry:
            gymnasium.register(id=name, entry_point=HIGHWAY_ENTRY_POINT, kwargs={"preset": preset},
                               disable_env_checker=False)  # fmt: skip
        ids.append(name)
    return ids
