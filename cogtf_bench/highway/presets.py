"""The highway-env presets and route sets, as plain data (imported on ``import cogtf_bench``, so
nothing heavy here)."""

from __future__ import annotations

from typing import Any, Literal

Scenario = Literal["intersection", "roundabout"]

# Preset name -> HighwayEnvConfig fields; each registers "CogTF-<name>-v0".
HIGHWAY_PRESETS: dict[str, dict[str, Any]] = {
    "HighwayIntersection": {"scenario": "intersection", "route_set": "highway_intersection"},
    "HighwayRoundabout": {"scenario": "roundabout", "route_set": "highway_roundabout"},
}
# Route set name -> scenario (the route sets are defined in code, cogtf_bench/highway/routes.py).
ROUTE_SET_SCENARIO: dict[str, Scenario] = {
    "highway_intersection": "intersection",
    "highway_roundabout": "roundabout",
}


def is_highway_env_id(env_id: str) -> bool:
    """Whether a Gymnasium id is one of the highway-env environments."""
    return env_id.removeprefix("CogTF-").removesuffix("-v0") in HIGHWAY_PRESETS


def default_route_set(env_id: str) -> str:
    """The route set a highway-env id evaluates by default (``highway_intersection``, ...)."""
    return HIGHWAY_PRESETS[env_id.removeprefix("CogTF-").removesuffix("-v0")]["route_set"]
