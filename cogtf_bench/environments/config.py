"""Environment configuration: one typed dataclass, presets in envs/presets.yaml.

``gymnasium.make("CogTF-Town05Short-v0", config={...})`` starts from the preset and overrides the
given keys; unknown keys raise :class:`~cogtf_bench.configuration.ConfigError` naming them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from cogtf_bench.configuration import (
    ConfigError,
    deep_merge,
    from_mapping,
    load_yaml,
    profile_section,
)
from cogtf_bench.leaderboard.criteria import CriteriaConfig
from cogtf_bench.planning.route_files import canonical_route_set, route_set_town
from cogtf_bench.resources import envs_dir
from cogtf_bench.sensors.suite import SensorsConfig
from cogtf_bench.world.ego import EgoVehicleConfig
from cogtf_bench.world.traffic import TrafficConfig

PRESETS_FILE = "presets.yaml"


@dataclass(frozen=True)
class EnvConfig:
    """Everything an episode depends on besides the seed and the route.

    town: folder in envs/ (``Town05`` for evaluation, ``Town01``... for training). It follows
        the route set (the ``town`` of its routes) unless given; a town the route set does not
        drive in is an error.
    route_set: name of a route file in routes/ (``town05_short``, ``town01_tiny``, ...; the old
        spellings such as ``Town01_tiny`` still work, with a FutureWarning).
    scenarios: play the route set's scenarios (routes/<route_set>_scenarios.json).
    traffic: background vehicles and pedestrians (counts default to the town spec's).
    ego: the ego's physical parameters.
    criteria: leaderboard criteria thresholds (defaults: leaderboard 1.0 / TransFuser values).
    sensors: which sensors render into the observation and info, their parameters, the weather.
    backend: ``libsumo`` (fast, one simulation per process) or ``traci`` (several per process).
    step_length: simulation step, s; the leaderboard's 0.05 s (20 Hz). Changing it is unsupported
        for benchmark numbers.
    warmup: seconds of background traffic simulated before the ego starts.
    context_radius: actors within this many metres of the ego are read each step.
    route_order: which route ``reset()`` picks without ``options["route"]``: ``sequential``
        cycles through the route set in file order, ``random`` draws one with the env's seed.
    sumo_args: extra SUMO command-line arguments.
    towns_dir: folder holding the town folders instead of envs/ (None: envs/); the CARLA towns
        (cogtf_bench/environments/carla_towns.py) point it at their built cache folder.
    light_offsets: ``program`` (default): every traffic light runs its net's program from time
        0, so every run of a route meets its junctions at the same phases (give or take the
        traffic); ``seeded``: after the warm-up each junction jumps to where its program is
        an offset later, the offset drawn from the episode's world seed per junction, uniform
        over its cycle (cogtf_bench/world/light_phases.py; the CARLA towns always do this).
    light_cycle: ``program`` (default): the nets' own programs (the stand-in towns': 35 + 5 s
        green, 3 s yellow, 2 s all-red per direction pair, a 90 s cycle); ``carla``: at the
        start every light runs CARLA's default cycle instead, one approach green at a time
        (green 10 s, yellow 3 s, all-red 2 s; 15 s x approaches), as the CARLA towns
        (cogtf_bench/world/carla_lights.py, docs/conventions.md). The study's presets and
        collection profiles use ``carla`` with ``seeded`` offsets.
    """

    town: str = "Town05"
    route_set: str = "town05_short"
    scenarios: bool = True
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    ego: EgoVehicleConfig = field(default_factory=EgoVehicleConfig)
    criteria: CriteriaConfig = field(default_factory=CriteriaConfig)
    sensors: SensorsConfig = field(default_factory=SensorsConfig)
    backend: Literal["libsumo", "traci"] = "libsumo"
    step_length: float = 0.05
    warmup: float = 2.0
    context_radius: float = 60.0
    route_order: Literal["sequential", "random"] = "sequential"
    sumo_args: list[str] = field(default_factory=list)
    towns_dir: str | None = None
    light_offsets: Literal["program", "seeded"] = "program"
    light_cycle: Literal["program", "carla"] = "program"

    def validate(self) -> None:
        validate_timing(self.step_length, self.warmup, self.context_radius)
        towns = available_towns(self.towns_dir)
        if self.town not in towns:
            raise ConfigError(f"town {self.town!r} is unknown; available towns: {', '.join(towns)}")
        try:
            route_town = route_set_town(self.route_set)
        except (FileNotFoundError, ValueError) as error:
            raise ConfigError(f"route_set: {error}") from None
        if route_town != self.town:
            raise ConfigError(
                f"route set {self.route_set!r} drives in {route_town}, not in town {self.town!r}; "
                f"leave 'town' out (it follows the route set) or pick a {self.town} route set"
            )

    # Paths of the town's generated files.
    @property
    def town_dir(self) -> Path:
        return (Path(self.towns_dir) if self.towns_dir else envs_dir()) / self.town

    @property
    def net_path(self) -> Path:
        return self.town_dir / f"{self.town}.net.xml"

    @property
    def layout_path(self) -> Path:
        return self.town_dir / "layout.json"


def validate_timing(step_length: float, warmup: float, context_radius: float) -> None:
    """The checks every environment config shares: ``step_length`` in (0, 0.5] s, ``warmup``
    >= 0 s, ``context_radius`` >= 10 m (ConfigError naming the field otherwise)."""
    if step_length <= 0 or step_length > 0.5:
        raise ConfigError(f"step_length must be in (0, 0.5] s, got {step_length}")
    if warmup < 0:
        raise ConfigError(f"warmup must be >= 0 s, got {warmup}")
    if context_radius < 10:
        raise ConfigError(f"context_radius must be >= 10 m, got {context_radius}")


def available_towns(towns_dir: str | Path | None = None) -> list[str]:
    """Town folders in envs/ that have a spec; in ``towns_dir``, those with a net."""
    if towns_dir is not None:
        root = Path(towns_dir)
        folders = root.iterdir() if root.is_dir() else []
        return sorted(p.name for p in folders if (p / f"{p.name}.net.xml").is_file())
    return sorted(p.name for p in envs_dir().iterdir() if (p / "town.yaml").is_file())


def load_presets() -> dict[str, dict[str, Any]]:
    """Preset name -> EnvConfig overrides, from envs/presets.yaml."""
    data = load_yaml(envs_dir() / PRESETS_FILE) or {}
    if not isinstance(data, dict):
        raise ConfigError(f"{envs_dir() / PRESETS_FILE}: expected a mapping of preset names")
    return data


def make_env_config(
    preset: str | None = None, overrides: dict[str, Any] | EnvConfig | None = None
) -> EnvConfig:
    """An EnvConfig from a preset name (see envs/presets.yaml) with ``overrides`` applied on top.

    Nested sections (``traffic``, ``ego``, ``criteria``, ``sensors``) merge key by key
    (:func:`~cogtf_bench.configuration.deep_merge`); ``town`` follows ``route_set`` unless given.
    """
    if isinstance(overrides, EnvConfig):
        return overrides
    base: dict[str, Any] = {}
    if preset is not None:
        base = profile_section(
            load_presets(), preset, str(envs_dir() / PRESETS_FILE), "environment preset"
        )
    merged = deep_merge(base, dict(overrides or {}))
    if isinstance(merged.get("route_set"), str):
        merged["route_set"] = canonical_route_set(merged["route_set"])
        if "town" not in merged:
            try:
                merged["town"] = route_set_town(merged["route_set"])
            except (FileNotFoundError, ValueError) as error:
                raise ConfigError(f"route_set: {error}") from None
    where = f"env preset {preset}" if preset else "env config"
    return from_mapping(EnvConfig, merged, where=where)
