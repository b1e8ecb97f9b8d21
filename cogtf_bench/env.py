"""The Gymnasium environments: a route of a town, driven with steer/throttle/brake at 20 Hz.

``gymnasium.make("CogTF-Town05Short-v0")`` (ids in envs/presets.yaml). Each episode is one route
of the preset's route set, with seeded background traffic and the route's scenarios, scored by
the CARLA leaderboard 1.0 criteria (:mod:`cogtf_bench.criteria`).

Observation (what a learned agent may see, DESIGN.md §3): ``rgb`` (256, 256, 3) uint8 front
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
:class:`~cogtf_bench.world.simulation.ActorSnapshot`, world frame), route progress. When the episode ends ``info``
holds ``route_record``: the leaderboard 1.0 route record with its three scores.

Episodes terminate when the route is completed and truncate on the leaderboard's early ends
(deviation ≥ 30 m, blocked 180 s, timeout 0.8 s/m + 5 s) or a simulator error (``info["error"]``;
the next ``reset`` starts a fresh simulation).

Reward (for RL users; the benchmark itself only uses the leaderboard scores): metres of route
progress this step, minus 10 per infraction event at this step and minus 50 on an early end.
"""

from __future__ import annotations

import math
import time
from typing import Any

import cv2
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cogtf_bench import criteria as crit
from cogtf_bench.env_config import EnvConfig, make_env_config
from cogtf_bench.geometry import boxes_overlap, point_to_ego, segments_intersect
from cogtf_bench.planning.dense_route import DenseRoute, plan_route
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.planning.route_files import RouteDefinition, load_route_set
from cogtf_bench.sensors.scene import StaticScene
from cogtf_bench.sensors.suite import SensorSuite, choose_weather
from cogtf_bench.world.body import SumoEgoBody
from cogtf_bench.world.ego import EgoState, KinematicBicycle
from cogtf_bench.world.layout import StaticLayout
from cogtf_bench.world.road_network import JUNCTION, OFF_ROAD, RoadNetwork
from cogtf_bench.world.scenarios import ScenarioPlayer, scenario_definitions
from cogtf_bench.world.simulation import (
    KIND_PEDESTRIAN,
    ActorSnapshot,
    SimulationError,
    SumoSimulation,
)
from cogtf_bench.world.top_down import render_top_down
from cogtf_bench.world.town_spec import load_town_spec
from cogtf_bench.world.traffic import BackgroundTraffic, TrafficConfig

# Traffic-light state for the expert and the TL label: stop on red or yellow (and SUMO's
# red-yellow), as TransFuser's expert brakes on non-green, within this distance of the stop line.
TRAFFIC_LIGHT_RANGE = 30.0
STOP_SIGNALS = frozenset("ryuY")
CONTACT_RANGE = 12.0  # m: actors farther than this cannot touch the ego (longest bus + ego)
INFRACTION_REWARD = -10.0
EARLY_END_REWARD = -50.0


class CogTFEnv(gym.Env):
    """One town and route set of cogtf-bench as a Gymnasium environment.

    Args:
        preset: a name from envs/presets.yaml (e.g. ``"Town05Short"``), or None for defaults.
        config: EnvConfig field overrides (a dict, merged into the preset) or a full EnvConfig.
        render_mode: ``"rgb_array"`` for a top-down view of the route, ego and actors.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        preset: str | None = None,
        config: dict[str, Any] | EnvConfig | None = None,
        render_mode: str | None = None,
    ) -> None:
        super().__init__()
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode {render_mode!r} is not supported; use one of {self.metadata['render_modes']}"
            )
        self.render_mode = render_mode
        self.config = make_env_config(preset, config)
        cfg = self.config
        if not cfg.net_path.is_file():
            raise FileNotFoundError(f"{cfg.net_path} is missing; run `cogtf-bench build-towns`")
        self.network = RoadNetwork.load(cfg.net_path)
        self.layout = StaticLayout.load(cfg.layout_path)
        self.routes: list[RouteDefinition] = load_route_set(cfg.route_set)
        self._route_by_id = {route.id: route for route in self.routes}
        self._scenarios = scenario_definitions(cfg.route_set) if cfg.scenarios else {}
        spec = load_town_spec(cfg.town_dir / "town.yaml")
        self._traffic_config = TrafficConfig(
            **{**vars(cfg.traffic),
               "vehicles": spec.traffic.vehicles if cfg.traffic.vehicles is None else cfg.traffic.vehicles,
               "pedestrians": spec.traffic.pedestrians if cfg.traffic.pedestrians is None else cfg.traffic.pedestrians}
        )  # fmt: skip
        self.bicycle = KinematicBicycle(cfg.ego)
        self.sim = SumoSimulation(cfg.net_path, cfg.step_length, cfg.backend, cfg.context_radius,
                                  tuple(cfg.sumo_args))  # fmt: skip
        self._dense_routes: dict[str, DenseRoute] = {}
        self._next_route = 0

        self.action_space = spaces.Box(
            low=np.array([-1.0, 0.0, 0.0], dtype=np.float32),
            high=np.array([1.0, 1.0, 1.0], dtype=np.float32),
            dtype=np.float32,
        )
        sensors = cfg.sensors
        observation = {}
        if "rgb" in sensors.observations:
            observation["rgb"] = spaces.Box(0, 255, shape=(*sensors.camera.size, 3), dtype=np.uint8)
        if "lidar" in sensors.observations:
            observation["lidar"] = spaces.Box(
                0.0, 1.0, shape=sensors.lidar.bev_shape, dtype=np.float32
            )
        observation.update(
            speed=spaces.Box(0.0, 100.0, shape=(1,), dtype=np.float32),
            target_point=spaces.Box(-1000.0, 1000.0, shape=(2,), dtype=np.float32),
            command=spaces.Discrete(len(RoadOption)),
        )
        self.observation_space = spaces.Dict(observation)
        self._suite: SensorSuite | None = None
        self._step_count = 0
        self.weather = cfg.sensors.weather
        self._episode_active = False
        self._scene: StaticScene | None = None
        self.ego: EgoState | None = None
        self.route: DenseRoute | None = None
        self.route_id = ""

    # ------------------------------------------------------------------------------- routes
    @property
    def route_ids(self) -> list[str]:
        """Route ids of the route set, in file order."""
        return [route.id for route in self.routes]

    def dense_route(self, route_id: str) -> DenseRoute:
        """The 1 m dense route of ``route_id`` (planned by A* once, then cached)."""
        route = self._dense_routes.get(route_id)
        if route is None:
            definition = self._route_by_id[route_id]
            route = plan_route(self.network, definition.keypoints)
            self._dense_routes[route_id] = route
        return route

    def _choose_route(self, options: dict[str, Any] | None) -> str:
        requested = (options or {}).get("route")
        if requested is None:
            if self.config.route_order == "random":
                return self.routes[int(self.np_random.integers(len(self.routes)))].id
            route_id = self.routes[self._next_route % len(self.routes)].id
            self._next_route += 1
            return route_id
        if isinstance(requested, int | np.integer) and not isinstance(requested, bool):
            if not 0 <= int(requested) < len(self.routes):
                raise ValueError(
                    f"route index {requested} is out of range for {self.config.route_set} "
                    f"({len(self.routes)} routes: 0..{len(self.routes) - 1})"
                )
            return self.routes[int(requested)].id
        if str(requested) not in self._route_by_id:
            raise ValueError(
                f"route {requested!r} is not in route set {self.config.route_set}; "
                f"valid ids: {', '.join(self.route_ids)}"
            )
        return str(requested)

    # ------------------------------------------------------------------------------- reset
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Start an episode: ``options["route"]`` (id or index) or the next route in order.

        Passing ``seed`` re-seeds the environment and restarts the route order at the first
        route, so a seed alone determines the whole sequence of episodes that follows.
        """
        super().reset(seed=seed)
        if seed is not None:
            self._next_route = 0
        route_id = self._choose_route(options)
        self.route_id = route_id
        self.route = route = self.dense_route(route_id)
        sumo_seed = int(self.np_random.integers(0, 2**31 - 1))
        world_rng = np.random.default_rng(sumo_seed)
        cfg = self.config
        self.weather = choose_weather(cfg.sensors, self.np_random, (options or {}).get("weather"))
        if self._suite is not None:
            self._suite.start_episode(self.weather)
        self._step_count = 0

        start_x, start_y = float(route.points[0, 0]), float(route.points[0, 1])
        start_yaw = float(route.yaw[0])
        self.ego = EgoState(start_x, start_y, start_yaw)
        try:
            self.sim.start(sumo_seed)
            ego_cfg = cfg.ego
            self.sim.add_ego(route.edges[0], ego_cfg.length, ego_cfg.width, ego_cfg.height)
            self.sim.move_ego(start_x, start_y, start_yaw)
            self.traffic = BackgroundTraffic(
                self.sim, self.network, self._traffic_config, world_rng
            )
            self.traffic.populate((start_x, start_y))
            for _ in range(int(round(cfg.warmup / cfg.step_length))):
                self.sim.move_ego(start_x, start_y, start_yaw)
                self.sim.step()
                self.traffic.maintain((start_x, start_y))
        except SimulationError:
            self.sim.close()
            raise
        self._time_offset = self.sim.time
        self.criteria = crit.RouteCriteria(route.points, route.cumulative, config=cfg.criteria)
        self.scenarios = ScenarioPlayer(
            self.sim, self._scenarios.get(route_id, []), world_rng, self.network
        )
        self.body = SumoEgoBody(self.sim, self.network, self.layout, cfg.ego, self.scenarios)
        self._route_link = {lane_id: link for _, _, link, lane_id in route.stop_lines}
        self._front = self._front_of(self.ego)
        self._actors = self.sim.nearby_actors()
        self._wall_start = time.perf_counter()
        self._episode_active = True
        self._last_record: dict[str, Any] | None = None
        return self._observation(), self._info([], crit.STATUS_FAILED)

    # ------------------------------------------------------------------------------- step
    def step(self, action):
        if not self._episode_active:
            raise RuntimeError(
                "the episode has ended (or never started): call reset() before step()"
            )
        steer, throttle, brake = self._validate_action(action)
        self._step_count += 1
        cfg = self.config
        ego = self.ego
        steer += self.scenarios.steer_noise()
        before = (ego.x, ego.y, ego.yaw)
        before_x, before_y = ego.x, ego.y
        progress_before = self.criteria.progress.progress_m
        self.bicycle.step(ego, steer, throttle, brake, cfg.step_length)
        self.body.resolve(ego, before, self._actors, cfg.step_length)  # rigid contact
        try:
            self.sim.move_ego(ego.x, ego.y, ego.yaw)
            self.body.occupy(ego)
            self.sim.step()
            actors = self.sim.nearby_actors().extended(self.scenarios.props())
            self._actors = actors
            self.body.hold(ego, actors, self.sim.time)
            crossings = self._stop_line_crossings()
            self.scenarios.step(self.criteria.route_index)
            self.traffic.maintain((ego.x, ego.y))
        except SimulationError as error:
            return self._crash(str(error))

        t = self.sim.time - self._time_offset
        distance = math.hypot(ego.x - before_x, ego.y - before_y)
        events = self.criteria.step(
            t, ego.x, ego.y, ego.speed, distance,
            outside_lanes=self._outside_route_lanes(),
            contacts=self._contacts(actors),
            red_light_crossings=crossings,
        )  # fmt: skip
        terminated = self.criteria.completed
        truncated = self.criteria.ended_early
        reward = self.criteria.progress.progress_m - progress_before
        for event in events:
            if event.kind in crit.END_STATUS:
                reward += EARLY_END_REWARD
            elif event.kind != crit.ROUTE_COMPLETED:
                reward += INFRACTION_REWARD
        info = self._info(events, self.criteria.status)
        if terminated or truncated:
            self._episode_active = False
            info["route_record"] = self._record()
        return self._observation(), float(reward), terminated, truncated, info

    def _validate_action(self, action) -> tuple[float, float, float]:
        array = np.asarray(action, dtype=np.float64)
        if array.shape != (3,):
            raise ValueError(
                f"action must have shape (3,) = (steer, throttle, brake), got shape {array.shape}"
            )
        if not np.isfinite(array).all():
            names = [
                n
                for n, v in zip(("steer", "throttle", "brake"), array, strict=True)
                if not math.isfinite(v)
            ]
            raise ValueError(f"action has non-finite {', '.join(names)}: {array.tolist()}")
        # Out-of-range values are clipped, as CARLA's VehicleControl clips them.
        steer = min(1.0, max(-1.0, float(array[0])))
        throttle = min(1.0, max(0.0, float(array[1])))
        brake = min(1.0, max(0.0, float(array[2])))
        return steer, throttle, brake

    def _crash(self, message: str):
        self._episode_active = False
        self.sim.close()  # a crashed SUMO is not reused: the next reset starts a fresh one
        info = self._info([], crit.STATUS_SIMULATION_CRASHED)
        info["error"] = message
        info["route_record"] = self._record(status_override=crit.STATUS_SIMULATION_CRASHED)
        # SUMO is gone: the last observation stands (nothing new can be rendered).
        return self._last_observation, 0.0, False, True, info

    def _record(self, status_override: str | None = None) -> dict[str, Any]:
        record = self.criteria.record(
            route_id=self.route_id,
            index=self.route_ids.index(self.route_id),
            duration_game=self.criteria.time,
            duration_system=time.perf_counter() - self._wall_start,
            status_override=status_override,
        )
        if self.scenarios.failed:
            record["scenario_failures"] = list(self.scenarios.failed)
        self._last_record = record
        return record

    def current_record(self, status_override: str | None = None) -> dict[str, Any]:
        """The route record of the episode so far (for runs stopped before the route ended).

        With ``status_override`` (e.g. "Failed - Agent crashed") the episode is ended with it.
        """
        if status_override is not None and self._episode_active:
            self._episode_active = False
            return self._record(status_override=status_override)
        if not self._episode_active and self._last_record:
            return self._last_record
        return self._record()

    # ------------------------------------------------------------------------------- facts
    def _front_of(self, ego: EgoState) -> tuple[float, float]:
        half = 0.5 * self.config.ego.length
        return ego.x + half * math.cos(ego.yaw), ego.y + half * math.sin(ego.yaw)

    def _contacts(self, actors: ActorSnapshot) -> list[crit.Contact]:
        box = self.bicycle.box(self.ego)
        ex, ey = box[0], box[1]
        contacts: list[crit.Contact] = []
        if len(actors):
            boxes = actors.boxes
            near = np.flatnonzero(
                (np.abs(boxes[:, 0] - ex) < CONTACT_RANGE)
                & (np.abs(boxes[:, 1] - ey) < CONTACT_RANGE)
            )
            for i in near:
                other = tuple(boxes[i])
                if boxes_overlap(box, other):
                    kind = "pedestrian" if actors.kinds[i] == KIND_PEDESTRIAN else "vehicle"
                    contacts.append((actors.ids[i], kind, float(other[0]), float(other[1])))
        for index in self.layout.overlapping(box):
            x, y = self.layout.boxes[index, 0], self.layout.boxes[index, 1]
            contacts.append((self.layout.ids[index], "layout", float(x), float(y)))
        return contacts

    def _outside_route_lanes(self) -> bool:
        lane = self.network.lane_at(self.ego.x, self.ego.y)
        if lane == OFF_ROAD:
            return True
        if lane == JUNCTION:
            return False
        return self.network.lanes[lane].id not in self.route.route_lane_ids

    def _stop_line_crossings(self) -> list[crit.Crossing]:
        front = self._front_of(self.ego)
        previous, self._front = self._front, front
        if previous == front:
            return []
        crossings: list[crit.Crossing] = []
        heading_x, heading_y = math.cos(self.ego.yaw), math.sin(self.ego.yaw)
        for line in self.network.stop_lines_near(front[0], front[1], 10.0):
            if heading_x * math.cos(line.yaw) + heading_y * math.sin(line.yaw) <= 0.0:
                continue  # crossing it backwards or from the side is not a passage
            if not segments_intersect(previous, front, line.p0, line.p1):
                continue
            state = self.sim.traffic_light_state(line.tls_id)
            link = self._route_link.get(line.lane_id)
            if link is not None:
                signal = state[link]
            else:
                # Off its route the ego may take any of the lane's links: red only if all are.
                signals = [state[i] for i in line.link_indices]
                signal = next((s for s in signals if s not in crit.RED_STATES), signals[0])
            cx, cy = line.centre
            crossings.append((line.tls_id, line.lane_id, signal, cx, cy))
        return crossings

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
            }
        return {
            "state": "proceed",
            "signal": "",
            "distance": math.inf,
            "tls_id": "",
            "lane_id": "",
            "link_index": -1,
        }

    # ------------------------------------------------------------------------------- outputs
    def _target(self) -> tuple[int, float, float]:
        route = self.route
        point_index = route.target_point_index(self.criteria.route_index)
        tx, ty = point_to_ego(float(route.points[point_index, 0]), float(route.points[point_index, 1]),
                              self.ego.x, self.ego.y, self.ego.yaw)  # fmt: skip
        return point_index, tx, ty

    def _observation(self) -> dict[str, Any]:
        point_index, tx, ty = self._target()
        observation = (
            self.render_sensors(self.config.sensors.observations)
            if self.config.sensors.observations
            else {}
        )
        observation.update(
            speed=np.array([self.ego.speed], dtype=np.float32),
            target_point=np.array([tx, ty], dtype=np.float32),
            command=int(self.route.command_at(point_index)),
        )
        self._last_observation = observation
        return observation

    def _info(self, events: list[crit.CriteriaEvent], status: str) -> dict[str, Any]:
        ego = self.ego
        actors = self._actors
        sensors = self.config.sensors
        labels = self.render_sensors(sensors.labels) if sensors.labels and self.sim.running else {}
        info = {
            "events": [event.to_dict() for event in events],
            "time": self.sim.time - getattr(self, "_time_offset", 0.0),
            "route_id": self.route_id,
            "route_completion": self.criteria.route_completion,
            "status": status,
            "weather": self.weather,
            "privileged": {
                **labels,
                "ego": {"x": ego.x, "y": ego.y, "yaw": ego.yaw, "speed": ego.speed,
                        "steer_angle": ego.steer_angle, "acceleration": ego.acceleration},
                "traffic_light": self._traffic_light_ahead(),
                "actors": actors,
                "route": {"progress_index": self.criteria.route_index,
                          "progress_m": self.criteria.progress.progress_m,
                          "length_m": float(self.route.length)},
            },
        }  # fmt: skip
        if sensors.lidar_points and self.sim.running:
            info["lidar_points"] = self.render_sensors(("lidar_points",))["lidar_points"]
        return info

    @property
    def scene(self) -> StaticScene:
        """The town's sensor scene (built on first use: sensors and rendering need it)."""
        if self._scene is None:
            self._scene = StaticScene.for_town(self.config.net_path, self.config.layout_path)
        return self._scene

    @property
    def sensors(self) -> SensorSuite:
        """The camera and LiDAR of this environment (built on first use)."""
        if self._suite is None:
            self._suite = SensorSuite(self.config.sensors, self.scene)
            self._suite.start_episode(self.weather)
        return self._suite

    def render_sensors(self, which) -> dict[str, Any]:
        """Sensor outputs for the current step, rendered now (each at most once per step).

        ``which``: names from :data:`cogtf_bench.sensors.suite.SENSOR_OUTPUTS` — ``rgb``,
        ``lidar``, ``semantic``, ``depth``, ``traffic_light_boxes``, ``lidar_points``.
        """
        if self.ego is None:
            raise RuntimeError("call reset() before render_sensors()")
        return self.sensors.render(
            tuple(which), self._step_count, self.ego, self._actors, self.sim.traffic_light_state
        )

    def render(self):
        """``rgb_array``: camera | LiDAR BEV | top-down map, side by side (256 px high)."""
        if self.render_mode != "rgb_array" or self.ego is None:
            return None
        outputs = self.render_sensors(("rgb", "lidar"))
        camera = outputs["rgb"]
        if camera.shape[0] != 256:
            camera = cv2.resize(camera, (int(round(camera.shape[1] * 256 / camera.shape[0])), 256))
        lidar = outputs["lidar"]
        bev = np.zeros((*lidar.shape[1:], 3), dtype=np.uint8)
        bev[..., 1] = (255 * lidar[0]).astype(np.uint8)  # ground returns green
        bev[..., 0] = (255 * lidar[1]).astype(np.uint8)  # above 0.5 m red
        bev = cv2.resize(bev, (256, 256), interpolation=cv2.INTER_NEAREST)
        top = render_top_down(self.scene, self.route, self.ego, self._actors, self.config.ego)
        return np.concatenate([camera, bev, top], axis=1)

    def close(self) -> None:
        self.sim.close()
        self._episode_active = False
