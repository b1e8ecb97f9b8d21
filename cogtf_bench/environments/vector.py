"""``gymnasium.make_vec`` for the SUMO environments: one process per environment.

libsumo runs one simulation per process, so Gymnasium's default for an id without a vector entry
point (a SyncVectorEnv: every copy in this process) cannot work. The SUMO ids register
:func:`make_vector_env` as their ``vector_entry_point``, so ``gymnasium.make_vec(id, num_envs=N)``
builds an AsyncVectorEnv of N spawned workers, each holding its own SUMO; ``vectorization_mode=
"async"`` does the same, and ``"sync"`` needs ``config={"backend": "traci"}``.
"""

from __future__ import annotations

import functools
from typing import Any

import gymnasium


def _make_one(env_id: str, kwargs: dict[str, Any]) -> gymnasium.Env:
    import cogtf_bench  # noqa: F401  (registers the ids in a spawned worker)

    return gymnasium.make(env_id, **kwargs)


def make_vector_env(num_envs: int = 1, preset: str = "Town05Short", **kwargs: Any):
    """An AsyncVectorEnv of ``num_envs`` copies of preset ``preset`` (``kwargs``: what
    ``gymnasium.make`` takes, e.g. ``config``), each in a spawned process."""
    from cogtf_bench.environments.registration import env_id

    make = functools.partial(_make_one, env_id(preset), kwargs)
    # Spawned, not forked: a parent holding a SUMO simulation must not leak it into its children.
    return gymnasium.vector.AsyncVectorEnv([make] * num_envs, context="spawn")
