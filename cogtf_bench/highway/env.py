"""The highway-env Gymnasium environments: highway-env's roads and traffic, cogtf-bench's car,
sensors and leaderboard criteria.

``gymnasium.make("CogTF-HighwayIntersection-v0")`` / ``"CogTF-HighwayRoundabout-v0"``. Both
this environment and :class:`cogtf_bench.environments.sumo.CogTFEnv` are backends of one core,
:class:`cogtf_bench.environments.core.RouteDrivingEnv`, so the interface is the same, key for key: the
same action (steer, throttle, brake; CARLA conventions, positive steer turns right), the same
observation Dict (``rgb``, ``lidar``, ``speed``, ``target_point``, ``command``) rendered by the
same camera and LiDAR, the same ``info`` (``events``, ``time``, ``route_id``,
``route_completion``, ``status``, ``weather``, ``privileged`` with ``ego``, ``traffic_light``,
``actors``, ``route``), the same reward, and the same leaderboard route record at the end
(:class:`cogtf_bench.leaderboard.criteria.RouteCriteria`, unchanged).

Differences, all due to the simulator (docs/highway.md): no traffic lights (the traffic-light
state is always "proceed" and the record carries ``"red_light_applicable": false``), no
pedestrians, no scenarios; the background vehicles are highway-env's IDM/MOBIL vehicles, which see
the ego as a mirrored vehicle whose pose is set every step.

Frames: world x east, y north, yaw counter-clockwise (highway-env's y-south frame is converted in
:mod:`cogtf_bench.highway.frames` only). Time: 20 Hz steps; highway-env's road is stepped at the
same rate (sub-stepped if its ``simulation_frequency`` is higher).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

from cogtf_bench.configuration import profile_section
from cogtf_bench.environments.core import RouteDrivingEnv, check_render_mode
from cogtf_bench.highway.config import HighwayEnvConfig, make_highway_config
from cogtf_bench.highway.frames import to_highway
from cogtf_bench.highway.presets import HIGHWAY_PRESETS
from cogtf_bench.highway.routes import (
    build_dense_route,
    is_junction_edge,
    lane_id,
    load_highway_routes,
)
from cogtf_bench.highway.scene import HighwayScene, RoadsideObjects
from cogtf_bench.highway.traffic import HighwayEgoBody, HighwayWorld, highway_keys
from cogtf_bench.leaderboard import criteria as crit
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.world.actors import ActorSnapshot

SIMULATOR = "highway-env"

_SCENES: dict[tuple[str, bool], HighwayScene] = {}


def highway_scene(scenario: str, network: Any, roadside_objects: bool) -> HighwayScene:
    """The scene of a scenario, built once per process (the camera caches faces per scene)."""
    key = (scenario, roadside_objects)
    if key not in _SCENES:
        _SCENES[key] = HighwayScene(network, roadside_objects)
    return _SCENES[key]


class HighwayCogTFEnv(RouteDrivingEnv):
    """A highway-env scenario as a cogtf-bench environment (module docstring).

    Args:
        preset: ``"HighwayIntersection"`` or ``"HighwayRoundabout"`` (or None: intersection).
        config: HighwayEnvConfig fields and/or highway-env keys (a dict), or a HighwayEnvConfig.
        render_mode: ``"rgb_array"``: camera | LiDAR BEV | top-down map, as CogTFEnv.
    """

    config: HighwayEnvConfig

    def __init__(
        self,
        preset: str | None = None,
        config: dict[str, Any] | HighwayEnvConfig | None = None,
        render_mode: str | None = None,
    ) -> None:
        super().__init__()
        check_render_mode(render_mode, self.metadata["render_modes"])
        scenario = _scenario_of(preset, config)
        cfg = make_highway_config(preset, config, highway_keys(scenario))
        self.world = HighwayWorld(cfg.scenario, cfg.highway, cfg.ego.length, cfg.ego.width)
        self._init_core(cfg, load_highway_routes(cfg.route_set), render_mode)
        self._duration = cfg.highway.get("duration")  # only a duration the user gave caps episodes
        self._spawn_probability = float(
            cfg.highway_value("spawn_probability", self.world.config.get("spawn_probability", 0.0))
        )
        self._time = 0.0

    # ------------------------------------------------------------------------------- world
    def _plan_route(self, route_id: str) -> DenseRoute:
        return build_dense_route(self.world.network, self._route_by_id[route_id])

    def _start_world(self, seed: int) -> ActorSnapshot:
        """highway-env's traffic seeded with ``seed`` and warmed up with the ego held at the start."""
        cfg = self.config
        ego = self.ego
        start_x, start_y, start_yaw = ego.x, ego.y, ego.yaw
        self.world.start(seed, start_x, start_y, start_yaw)
        self.body = HighwayEgoBody(self.scene, 0.5 * cfg.ego.length, 0.5 * cfg.ego.width)
        for _ in range(int(round(cfg.warmup / cfg.step_length))):
            self.world.ego.set_pose(start_x, start_y, start_yaw, 0.0)
            self.world.step(cfg.step_length, self._spawn_probability)
        self._time = 0.0
        return self.world.actors(start_x, start_y, cfg.context_radius)

    def _make_criteria(self, route: DenseRoute) -> crit.RouteCriteria:
        criteria = super()._make_criteria(route)
        if self._duration is not None:
            # highway-env's "duration" (s), when given, caps the episode as a route timeout.
            criteria.timeout.timeout_s = min(criteria.timeout.timeout_s, float(self._duration))
        return criteria

    def _advance_world(self) -> tuple[ActorSnapshot, None]:
        cfg, ego = self.config, self.ego
        self.world.ego.set_pose(ego.x, ego.y, ego.yaw, ego.speed)
        self.world.step(cfg.step_length, self._spawn_probability)
        self._time += cfg.step_length
        return self.world.actors(ego.x, ego.y, cfg.context_radius), None  # no traffic lights

    def _info(self, events: list[crit.CriteriaEvent], status: str) -> dict[str, Any]:
        info = super()._info(events, status)
        rules = self.world.rules
        if rules is not None and self.world.ego is not None:
            # The right of way at the roundabout's entry, as the traffic yields (privileged: the
            # expert waits at its yield line by the same rule, cogtf_bench/highway/roundabout.py).
            duty = rules.ego_yield(self.world.ego, self.world.env.road.vehicles)
            info["privileged"]["right_of_way"] = (
                {"yield": True, "distance": duty[0], "actor_id": self.world.actor_id(duty[1])}
                if duty
                else {"yield": False, "distance": math.inf, "actor_id": ""}
            )
        return info

    def _world_time(self) -> float:
        return self._time

    def _close_world(self) -> None:
        self.world.close()

    def _annotate_record(self, record: dict[str, Any]) -> None:
        # No traffic lights in highway-env: the red-light column does not apply (the list of
        # red-light infractions stays empty; a report shows it as n/a, not as a perfect 0).
        record["red_light_applicable"] = False
        record["simulator"] = SIMULATOR

    # ------------------------------------------------------------------------------- facts
    def _static_objects(self) -> RoadsideObjects:
        return self.scene.layout

    def _outside_route_lanes(self) -> bool:
        """Off every lane, or on a lane that is neither the route's nor a junction's."""
        position = to_highway(self.ego.x, self.ego.y)
        route_lanes = self.route.route_lane_ids
        for a, targets in self.world.network.graph.items():
            for b, lanes in targets.items():
                junction = is_junction_edge(a, b) and a.startswith("ir")  # intersection interior
                for i, lane in enumerate(lanes):
                    if not (junction or lane_id((a, b, i)) in route_lanes):
                        continue
                    # on_lane allows 5 m beyond either end: that bridges the few metres
                    # highway-env leaves between the roundabout's entry/exit lanes and its ring.
                    if lane.on_lane(position):
                        return False
        return True

    # ------------------------------------------------------------------------------- sensors
    def _traffic_light_states(self) -> Callable[[str], str]:
        return _no_lights

    def _build_scene(self) -> HighwayScene:
        return highway_scene(self.config.scenario, self.world.network, self.config.roadside_objects)


def _no_lights(tls_id: str) -> str:
    raise KeyError(f"highway-env has no traffic light {tls_id!r}")


def _scenario_of(preset: str | None, config: Any) -> str:
    if isinstance(config, HighwayEnvConfig):
        return config.scenario
    if isinstance(config, dict) and "scenario" in config:
        return str(config["scenario"])
    if preset is None:
        return "intersection"
    return profile_section(HIGHWAY_PRESETS, preset, "highway-env presets", "highway-env preset")[
        "scenario"
    ]


def write_route_files(folder: str | Path) -> list[Path]:
    """Write ``highway_intersection.xml`` and ``highway_roundabout.xml`` (leaderboard route XML:
    each route's first and last dense point, world frame) into ``folder``, for tools that read
    route ids and lengths from route files (the evaluation runner's ``load_route_set``)."""
    from cogtf_bench.highway.presets import ROUTE_SET_SCENARIO
    from cogtf_bench.highway.routes import route_definitions
    from cogtf_bench.planning.route_files import write_routes

    paths = []
    for route_set, scenario in ROUTE_SET_SCENARIO.items():
        world = HighwayWorld(scenario, {}, 4.9, 2.12)
        town = next(
            name for name, preset in HIGHWAY_PRESETS.items() if preset["route_set"] == route_set
        )
        paths.append(write_routes(Path(folder) / f"{route_set}.xml",
                                  route_definitions(world.network, route_set, town)))  # fmt: skip
    return paths
