"""Configuration of the highway-env environments: one typed dataclass and two presets.

``gymnasium.make("CogTF-HighwayIntersection-v0", config={...})`` accepts two kinds of keys in one
dict, as highway-env users expect:

* the fields of :class:`HighwayEnvConfig` (``route_set``, ``sensors``, ``ego``, ``criteria``, ...,
  the same meaning as in :class:`cogtf_bench.environments.config.EnvConfig`), and
* highway-env's own documented keys of the scenario (``initial_vehicle_count``,
  ``spawn_probability``, ``duration``, ``other_vehicles_type``, ...), which are collected into
  ``HighwayEnvConfig.highway`` and passed to highway-env. docs/highway.md lists which of them
  take effect; a key that is neither raises :class:`ConfigError` naming both sets.

This module imports nothing heavy: the set of highway-env keys is handed in by the environment,
which reads it from highway-env's ``default_config()``.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field, fields
from typing import Any, Literal

from cogtf_bench.configuration import ConfigError, deep_merge, from_mapping, profile_section
from cogtf_bench.environments.config import validate_timing
from cogtf_bench.highway.presets import HIGHWAY_PRESETS, ROUTE_SET_SCENARIO, Scenario
from cogtf_bench.leaderboard.criteria import CriteriaConfig
from cogtf_bench.sensors.suite import SensorsConfig
from cogtf_bench.world.ego import EgoVehicleConfig

# Keys we add to a scenario's highway-env keys (documented in docs/highway.md).
EXTENSION_KEYS: dict[Scenario, dict[str, Any]] = {
    # The roundabout of highway-env spawns no vehicles after the start; we do, at its entries
    # (probability per policy period, like the intersection's spawn_probability).
    "roundabout": {"spawn_probability": 0.3},
    # highway-env's highway scenarios call it vehicles_count: an alias of initial_vehicle_count.
    "intersection": {"vehicles_count": None},
}


@dataclass(frozen=True)
class HighwayEnvConfig:
    """Everything an episode on highway-env depends on besides the seed and the route.

    scenario: ``intersection`` (highway-env's 4-way priority intersection) or ``roundabout``
        (its two-lane roundabout).
    route_set: ``highway_intersection`` or ``highway_roundabout`` (must fit the scenario).
    highway: highway-env config keys for the scenario (see docs/highway.md for those honoured).
    ego, criteria, sensors: as in :class:`~cogtf_bench.environments.config.EnvConfig`.
    step_length: seconds per step; 0.05 (20 Hz) as every cogtf-bench environment.
    warmup: seconds of background traffic simulated before the ego starts.
    context_radius: actors within this many metres of the ego are reported and rendered.
    route_order: ``sequential`` or ``random`` (as EnvConfig).
    roadside_objects: place trees and low buildings beside the roads (static boxes the camera and
        LiDAR see and the ego can hit, "collisions_layout").
    """

    scenario: Scenario = "intersection"
    route_set: str = "highway_intersection"
    highway: dict[str, Any] = field(default_factory=dict)
    ego: EgoVehicleConfig = field(default_factory=EgoVehicleConfig)
    criteria: CriteriaConfig = field(default_factory=CriteriaConfig)
    sensors: SensorsConfig = field(default_factory=SensorsConfig)
    step_length: float = 0.05
    warmup: float = 1.0
    context_radius: float = 60.0
    route_order: Literal["sequential", "random"] = "sequential"
    roadside_objects: bool = True

    def validate(self) -> None:
        validate_timing(self.step_length, self.warmup, self.context_radius)
        expected = ROUTE_SET_SCENARIO.get(self.route_set)
        if expected is None:
            raise ConfigError(
                f"route_set {self.route_set!r} is not a highway-env route set; use one of "
                f"{', '.join(ROUTE_SET_SCENARIO)}"
            )
        if expected != self.scenario:
            raise ConfigError(
                f"route_set {self.route_set!r} belongs to the {expected} scenario, not to "
                f"{self.scenario!r}"
            )

    def highway_value(self, key: str, default: Any = None) -> Any:
        """A highway-env key as given, or the scenario's extension default, or ``default``."""
        if key in self.highway:
            return self.highway[key]
        return EXTENSION_KEYS[self.scenario].get(key, default)


def make_highway_config(
    preset: str | None,
    overrides: dict[str, Any] | HighwayEnvConfig | None,
    highway_keys: Iterable[str] | None = None,
) -> HighwayEnvConfig:
    """A HighwayEnvConfig from a preset with ``overrides`` on top.

    Top-level override keys that are highway-env keys of the scenario (``highway_keys``, or our
    extension keys) move into ``highway``; ``highway={...}`` may also be given explicitly.
    """
    if isinstance(overrides, HighwayEnvConfig):
        return overrides
    base: dict[str, Any] = {}
    if preset is not None:
        base = profile_section(HIGHWAY_PRESETS, preset, "highway-env presets", "highway-env preset")
    overrides = dict(overrides or {})
    scenario = overrides.get("scenario", base.get("scenario", "intersection"))
    ours = {f.name for f in fields(HighwayEnvConfig)}
    allowed = set(highway_keys or ()) | set(EXTENSION_KEYS.get(scenario, {}))
    highway = dict(base.pop("highway", {}))
    highway.update(overrides.pop("highway", None) or {})
    unknown = []
    own: dict[str, Any] = {}
    for key, value in overrides.items():
        if key in ours:
            own[key] = value
        elif key in allowed:
            highway[key] = value
        else:
            unknown.append(key)
    for key in highway:
        if highway_keys is not None and key not in allowed:
            unknown.append(key)
    if unknown:
        raise ConfigError(
            f"unknown key(s) {', '.join(map(repr, sorted(set(unknown))))} for the {scenario} "
            f"environment; cogtf-bench keys: {', '.join(sorted(ours))}; highway-env keys: "
            f"{', '.join(sorted(allowed))}"
        )
    merged = deep_merge(base, own)
    merged["highway"] = highway
    where = f"highway-env preset {preset}" if preset else "highway-env config"
    return from_mapping(HighwayEnvConfig, merged, where=where)
