"""CARLA's own towns as environments: ``CogTF-CarlaTown05Long-v0`` / ``CogTF-CarlaTown05Short-v0``.

The road network is CARLA's (from the user's data folder, docs/carla_towns.md), built into a town
folder by :func:`cogtf_bench.world.carla_town.build_carla_town` (sidewalks, layout and CARLA's
light cycle generated around it, cached outside the repository). The routes are the
leaderboard's, converted by ``cogtf-bench convert-carla-routes ... --out <data>/converted``.
Every junction's light offset is drawn from the route run's seed
(:func:`cogtf_bench.world.carla_lights.junction_cycles`).

The data folder: ``carla_data=`` (``gymnasium.make(..., carla_data=DIR)``) or
``$COGTF_CARLA_DATA``; without either, or with a file missing, construction raises
:class:`~cogtf_bench.world.carla_assets.AssetError` (one line; the CLI exits 2). Nothing of the
default study uses these environments.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from cogtf_bench.configuration import deep_merge
from cogtf_bench.environments.config import EnvConfig
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.planning.route_files import load_scenarios
from cogtf_bench.world.carla_assets import AssetError, carla_data_dir
from cogtf_bench.world.carla_town import (
    CARLA_TRAFFIC,
    TOWN_PREFIX,
    apply_seeded_offsets,
    build_carla_town,
    load_controllers,
)
from cogtf_bench.world.road_network import RoadNetwork
from cogtf_bench.world.scenarios import scenario_definitions
from cogtf_bench.world.simulation import ActorSnapshot

ROUTES_FOLDER = "converted"  # in the data folder: convert-carla-routes --out <data>/converted
LAYOUT_SEED = 5  # the layout's seed (Town05's spec seed in the generated towns)
# Preset -> (town, route kind); kind picks carla_<town>_<kind>.xml and its conversion command.
CARLA_PRESETS = {"CarlaTown05Long": ("Town05", "long"), "CarlaTown05Short": ("Town05", "short")}
SOURCES = {
    "long": "evaluation_routes/routes_{town}_long.xml --rule leaderboard",
    "short": "validation_routes/routes_{town}_short.xml --rule leaderboard --max-offset 60",
}


def is_carla_env_id(env_id: str) -> bool:
    return env_id.removeprefix("CogTF-").removesuffix("-v0") in CARLA_PRESETS


def carla_route_set(
    town: str, kind: str, data: str | os.PathLike | None = None,
    routes_dir: str | os.PathLike | None = None,
) -> Path:  # fmt: skip
    """The converted route file ``carla_<town>_<kind>.xml`` (AssetError with the command that
    writes it when absent)."""
    folder = Path(routes_dir) if routes_dir is not None else carla_data_dir(data) / ROUTES_FOLDER
    path = folder / f"carla_{town.lower()}_{kind}.xml"
    if not path.is_file():
        source = SOURCES[kind].format(town=town.lower())
        raise AssetError(
            f"{path} is missing; write it with `cogtf-bench convert-carla-routes "
            f"<data>/transfuser_cvpr2021/leaderboard/data/{source} --out {folder}` "
            "(docs/carla_towns.md, 'Routes')"
        )
    return path


def carla_preset_route_set(env_id: str) -> str:
    """The default route set (a path) of a CARLA env id, for the evaluation runner."""
    town, kind = CARLA_PRESETS[env_id.removeprefix("CogTF-").removesuffix("-v0")]
    return str(carla_route_set(town, kind))


def shift_scenario_lanes(raw: Any, network: RoadNetwork) -> Any:
    """Scenario entries converted on CARLA's source net (driving lanes only, index 0 the
    rightmost) with every ``{"edges": [...], "lane": k}`` moved to the k-th driving lane of its
    first edge in the built net (where a guessed sidewalk is lane 0). Other values unchanged."""
    driving: dict[str, list[int]] = {}
    for lane in network.lanes:
        if lane.allows_passenger and not lane.is_internal:
            driving.setdefault(lane.edge_id, []).append(lane.lane_index)
    if isinstance(raw, list):
        return [shift_scenario_lanes(item, network) for item in raw]
    if not isinstance(raw, dict):
        return raw
    moved = {key: shift_scenario_lanes(value, network) for key, value in raw.items()}
    edges, lane = moved.get("edges"), moved.get("lane")
    if isinstance(lane, int) and isinstance(edges, list) and edges:
        indices = sorted(driving.get(edges[0], []))
        if lane < len(indices):
            moved["lane"] = indices[lane]
    return moved


class CarlaTownEnv(CogTFEnv):
    """A CARLA town with the leaderboard's routes (see the module docstring).

    Args:
        town, kind: ``Town05`` and ``long`` / ``short`` (what the registered ids pass).
        config: EnvConfig overrides as for :class:`~cogtf_bench.environments.sumo.CogTFEnv`; ``route_set``
            (a path) replaces the converted set, ``None`` keeps it.
        carla_data: the data folder (else ``$COGTF_CARLA_DATA``).
        routes_dir: folder of the converted route sets (default ``<data>/converted``).
        layout_seed: seed of the generated layout (the built town is cached per seed).
    """

    def __init__(
        self,
        town: str = "Town05",
        kind: str = "long",
        config: dict[str, Any] | EnvConfig | None = None,
        render_mode: str | None = None,
        carla_data: str | os.PathLike | None = None,
        routes_dir: str | os.PathLike | None = None,
        layout_seed: int = LAYOUT_SEED,
    ) -> None:
        data = carla_data_dir(carla_data)
        given = dict(vars(config) if isinstance(config, EnvConfig) else config or {})
        if given.get("route_set") is None:
            given["route_set"] = str(carla_route_set(town, kind, data, routes_dir))
        root = build_carla_town(town, data, layout_seed)
        name = TOWN_PREFIX + town  # the converted routes drive in CarlaTown05
        base = {
            "town": name,
            "towns_dir": str(root),
            "traffic": {"vehicles": CARLA_TRAFFIC.vehicles,
                        "pedestrians": CARLA_TRAFFIC.pedestrians},
        }  # fmt: skip
        self._controllers = load_controllers(root / name)
        super().__init__(None, deep_merge(base, given), render_mode)
        if self.config.scenarios:  # converted on the source net: lane indices of the built one
            raw = shift_scenario_lanes(load_scenarios(self.config.route_set), self.network)
            self._scenarios = scenario_definitions(raw, where=self.config.route_set)

    def _start_world(self, seed: int) -> ActorSnapshot:
        super()._start_world(seed)
        # After the warm-up: each light jumps to where its seeded cycle is now.
        apply_seeded_offsets(self.sim.api, self._controllers, seed, self.sim.time)
        return self.sim.nearby_actors()
