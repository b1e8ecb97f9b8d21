"""The Gymnasium environments: a route of a town, driven with steer/throttle/brake at 20 Hz.

``gymnasium.make("CogTF-Town05Short-v0")`` (ids in envs/presets.yaml). Each episode is one route
of the preset's route set, with seeded background traffic and the route's scenarios, scored by
the CARLA leaderboard 1.0 criteria (:mod:`cogtf_bench.leaderboard.criteria`).

Observation (what a learned agent may see, docs/design.md §3): ``rgb`` (256, 256, 3) uint8 front
camera, ``lidar`` (2, 256, 256) float32 BEV histogram, ``speed`` (1,) m/s, ``target_point`` (2,)
m in the ego frame (x forward, y left, origin at the ego's box centre), ``command`` the road
option of that target point (:class:`~cogtf_bench.planning.road_option.RoadOption`, 0..5).
``config={"sensors": {"observations": []}}`` drops the sensor observations (see
:mod:`cogtf_bench.sensors.suite`); :meth:`CogTFEnv.render_sensors` renders any sensor output on
demand.

``info`` at every step: ``events`` (the leaderboard events of this step, as dicts), ``time`` (s),
``route_id``, ``route_completion`` (%), and ``privileged`` — ground truth that the expert, data
collection and scoring may use and a learned agent never may: ego pose, the traffic light
governing the ego's lane ahead, nearby actors (an
:class:`~cogtf_bench.world.actors.ActorSnapshot`, world frame), route progress. When the episode ends ``info``
holds ``route_record``: the leaderboard 1.0 route record with its three scores.

Episodes terminate when the route is completed and truncate on the leaderboard's early ends
(deviation ≥ 30 m, blocked 180 s, timeout 0.8 s/m + 5 s) or a simulator error (``info["error"]``;
the next ``reset`` starts a fresh simulation).

Reward (for RL users; the benchmark itself only uses the leaderboard scores): metres of route
progress this step, minus 10 per infraction event at this step and minus 50 on an early end.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from cogtf_bench.environments.config import EnvConfig, make_env_config
from cogtf_bench.environments.core import (
    CONTACT_RANGE,
    EARLY_END_REWARD,
    INFRACTION_REWARD,
    NO_TRAFFIC_LIGHT,
    RouteDrivingEnv,
    check_render_mode,
)
from cogtf_bench.leaderboard import criteria as crit
from cogtf_bench.planning.dense_route import DenseRoute, plan_route
from cogtf_bench.planning.route_files import load_route_set, load_scenarios
from cogtf_bench.sensors.scene import StaticScene
from cogtf_bench.world.actors import ActorSnapshot, SimulationError
from cogtf_bench.world.body import SumoEgoBody
from cogtf_bench.world.layout import StaticLayout
from cogtf_bench.world.light_phases import apply_carla_cycle, apply_program_offsets
from cogtf_bench.world.road_network import RoadNetwork
from cogtf_bench.world.scenarios import ScenarioPlayer, scenario_definitions
from cogtf_bench.world.simulation import SumoSimulation
from cogtf_bench.world.sumo_route_map import SumoRouteMap
from cogtf_bench.world.town_spec import load_town_spec
from cogtf_bench.world.traffic import BackgroundTraffic, TrafficConfig

__all__ = ["CONTACT_RANGE", "EARLY_END_REWARD", "INFRACTION_REWARD", "STOP_SIGNALS",
           "TRAFFIC_LIGHT_RANGE", "CogTFEnv"]  # fmt: skip

# Traffic-light state for the expert and the TL label: stop on red or yellow (and SUMO's
# red-yellow), as TransFuser's expert brakes on non-green, within this distance of the stop line.
TRAFFIC_LIGHT_RANGE = 30.0
STOP_SIGNALS = frozenset("ryuY")


class CogTFEnv(RouteDrivingEnv):
    """One town and route set of cogtf-bench as a Gymnasium environment (SUMO backend).

    Args:
        preset: a name from envs/presets.yaml (e.g. ``"Town05Short"``), or None for defaults.
        config: EnvConfig field overrides (a dict, merged into the preset) or a full EnvConfig.
        render_mode: ``"rgb_array"`` for camera | LiDAR BEV | top-down map.
    """

    config: EnvConfig

    def __init__(
        self,
        preset: str | None = None,
        config: dict[str, Any] | EnvConfig | None = None,
        render_mode: str | None = None,
    ) -> None:
        super().__init__()
        check_render_mode(render_mode, self.metadata["render_modes"])
        cfg = make_env_config(preset, config)
        if not cfg.net_path.is_file():
            raise FileNotFoundError(f"{cfg.net_path} is missing; run `cogtf-bench build-towns`")
        self._init_core(cfg, load_route_set(cfg.route_set), render_mode)
        self.network = RoadNetwork.load(cfg.net_path)
        self.layout = StaticLayout.load(cfg.layout_path)
        self._scenarios = (
            scenario_definitions(load_scenarios(cfg.route_set), where=cfg.route_set)
            if cfg.scenarios
            else {}
        )
        counts = cfg.traffic.vehicles, cfg.traffic.pedestrians
        if None in counts:  # the town spec's counts (a CARLA town passes both)
            spec = load_town_spec(cfg.town_dir / "town.yaml")
            counts = (spec.traffic.vehicles if counts[0] is None else counts[0],
                      spec.traffic.pedestrians if counts[1] is None else counts[1])  # fmt: skip
        self._traffic_config = TrafficConfig(
            **{**vars(cfg.traffic), "vehicles": counts[0], "pedestrians": counts[1]}
        )
        self.sim = SumoSimulation(cfg.net_path, cfg.step_length, cfg.backend, cfg.context_radius,
                                  tuple(cfg.sumo_args))  # fmt: skip
        self._time_offset = 0.0
        self.route_map = SumoRouteMap(self.network, cfg.criteria.red_light_distance_m)

    # ------------------------------------------------------------------------------- world
    def _plan_route(self, route_id: str) -> DenseRoute:
        return plan_route(self.network, self._route_by_id[route_id].keypoints)

    def _start_world(self, seed: int) -> ActorSnapshot:
        """A fresh SUMO run: the ego inserted and held at the start, background traffic populated
        and warmed up, the route's scenarios armed (traffic and scenarios share one seeded rng)."""
        cfg = self.config
        route, ego = self.route, self.ego
        world_rng = np.random.default_rng(seed)
        start_x, start_y, start_yaw = ego.x, ego.y, ego.yaw
        try:
            self.sim.start(seed)
            if cfg.light_cycle == "carla":  # before the warm-up: the traffic meets it too
                apply_carla_cycle(self.sim.api)
            self.sim.add_ego(route.edges[0], cfg.ego.length, cfg.ego.width, cfg.ego.height)
            self.sim.move_ego(start_x, start_y, start_yaw)
            self.traffic = BackgroundTraffic(
                self.sim, self.network, self._traffic_config, world_rng
            )
            self.traffic.populate((start_x, start_y))
            for _ in range(int(round(cfg.warmup / cfg.step_length))):
                self.sim.move_ego(start_x, start_y, start_yaw)
                self.sim.step()
                self.traffic.maintain((start_x, start_y))
            if cfg.light_offsets == "seeded":  # after the warm-up, as the CARLA towns
                apply_program_offsets(self.sim.api, seed, self.sim.time)
        except SimulationError:
            self.sim.close()
            raise
        self._time_offset = self.sim.time
        self.scenarios = ScenarioPlayer(
            self.sim, self._scenarios.get(self.route_id, []), world_rng, self.network
        )
        self.body = SumoEgoBody(self.sim, self.network, self.layout, cfg.ego, self.scenarios)
        self._route_link = {lane_id: link for _, _, link, lane_id in route.stop_lines}
        return self.sim.nearby_actors()

    def _advance_world(self) -> tuple[ActorSnapshot, list[crit.Crossing]]:
        ego = self.ego
        self.sim.move_ego(ego.x, ego.y, ego.yaw)
        self.body.occupy(ego)  # traffic sees the ego on every lane its footprint covers
        self.sim.step()
        actors = self.sim.nearby_actors().extended(self.scenarios.props())
        self._actors = actors  # already now: a crash in the calls below reports these actors
        self.body.hold(ego, actors, self.sim.time)  # what the ego hit stays stopped
        crossings = self._stop_line_crossings()
        self.scenarios.step(self.criteria.route_index)
        self.traffic.maintain((ego.x, ego.y))
        return actors, crossings

    def _steer_noise(self) -> float:
        return self.scenarios.steer_noise()

    def _world_time(self) -> float:
        return self.sim.time - self._time_offset

    def _world_running(self) -> bool:
        return self.sim.running

    def _close_world(self) -> None:
        self.sim.close()

    def _annotate_record(self, record: dict[str, Any]) -> None:
        if self.scenarios.failed:
            record["scenario_failures"] = list(self.scenarios.failed)

    # ------------------------------------------------------------------------------- facts
    def _static_objects(self) -> StaticLayout:
        return self.layout

    def _outside_route_lanes(self) -> crit.LanePosition:
        ego = self.ego
        return self.route_map.lane_position(ego.x, ego.y, self.config.criteria.outside_allowed_m)

    def _stop_line_crossings(self) -> list[crit.Crossing]:
        ego = self.ego
        return self.route_map.stop_line_crossings(ego.x, ego.y, ego.yaw, 0.5 * self.config.ego.length,
                                                  self.sim.traffic_light_state, self._route_link)  # fmt: skip

    def _make_criteria(self, route: DenseRoute) -> crit.RouteCriteria:
        # The leaderboard's route length is the keypoint polyline (compute_route_length).
        keypoints = self._route_by_id[self.route_id].keypoints
        return crit.RouteCriteria(route.points, route.cumulative, config=self.config.criteria,
                                  route_length=crit.keypoint_route_length(keypoints),
                                  route_map=self.route_map)  # fmt: skip

    def _traffic_light_ahead(self) -> dict[str, Any]:
        route = self.route
        index = self.criteria.route_index
        here = route.cumulative[index]
        for stop_index, tls_id, link, lane_id in route.stop_lines:
            if stop_index < index:
                continue
            distance = float(route.cumulative[stop_index] - here)
            if distance > TRAFFIC_LIGHT_RANGE:
                break
            if not self.sim.running:
                break
            signal = self.sim.traffic_light_state(tls_id)[link]
            return {
                "state": "stop" if signal in STOP_SIGNALS else "proceed",
                "signal": signal,
                "distance": distance,
                "tls_id": tls_id,
                "lane_id": lane_id,
                "link_index": link,
                "switch_in": self.sim.traffic_light_switch_in(tls_id),  # s to the next phase
            }
        return dict(NO_TRAFFIC_LIGHT)

    # ------------------------------------------------------------------------------- sensors
    def _traffic_light_states(self) -> Callable[[str], str]:
        return self.sim.traffic_light_state

    def _build_scene(self) -> StaticScene:
        return StaticScene.for_town(self.config.net_path, self.config.layout_path)
