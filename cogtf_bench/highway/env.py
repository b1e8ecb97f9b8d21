"""The highway-env Gymnasium environments: highway-env's roads and traffic, cogtf-bench's car,
sensors and leaderboard criteria.

``gymnasium.make("CogTF-HighwayIntersection-v0")`` / ``"CogTF-HighwayRoundabout-v0"``. The
interface is :class:`cogtf_bench.env.CogTFEnv`'s, key for key: the same action (steer, throttle,
brake; CARLA conventions, positive steer turns right), the same observation Dict (``rgb``,
``lidar``, ``speed``, ``target_point``, ``command``) rendered by the same camera and LiDAR, the
same ``info`` (``events``, ``time``, ``route_id``, ``route_completion``, ``status``, ``weather``,
``privileged`` with ``ego``, ``traffic_light``, ``actors``, ``route``), the same reward, and the
same leaderboard route record at the end (:class:`cogtf_bench.criteria.RouteCriteria`, unchanged).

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
import time
from pathlib import Path
from typing import Any

import cv2
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cogtf_bench import criteria as crit
from cogtf_bench.configuration import ConfigError
from cogtf_bench.geometry import boxes_overlap, point_to_ego
from cogtf_bench.highway.config import HighwayEnvConfig, make_highway_config
from cogtf_bench.highway.frames import to_highway
from cogtf_bench.highway.presets import HIGHWAY_PRESETS
from cogtf_bench.highway.routes import (
    HighwayRoute,
    build_dense_route,
    is_junction_edge,
    lane_id,
    load_highway_routes,
)
from cogtf_bench.highway.scene import HighwayScene
from cogtf_bench.highway.traffic import HighwayEgoBody, HighwayWorld, highway_keys
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.sensors.suite import SensorSuite, choose_weather
from cogtf_bench.world.ego import EgoState, KinematicBicycle
from cogtf_bench.world.simulation import ActorSnapshot
from cogtf_bench.world.top_down import render_top_down

CONTACT_RANGE = 12.0  # m: actors farther than this cannot touch the ego
INFRACTION_REWARD = -10.0
EARLY_END_REWARD = -50.0
NO_TRAFFIC_LIGHT = {"state": "proceed", "signal": "", "distance": math.inf, "tls_id": "",
                    "lane_id": "", "link_index": -1}  # fmt: skip
SIMULATOR = "highway-env"

_SCENES: dict[tuple[str, bool], HighwayScene] = {}


def highway_scene(scenario: str, network: Any, roadside_objects: bool) -> HighwayScene:
    """The scene of a scenario, built once per process (the camera caches faces per scene)."""
    key = (scenario, roadside_objects)
    if key not in _SCENES:
        _SCENES[key] = HighwayScene(network, roadside_objects)
    return _SCENES[key]


class HighwayCogTFEnv(gym.Env):
    """A highway-env scenario as a cogtf-bench environment (module docstring).

    Args:
        preset: ``"HighwayIntersection"`` or ``"HighwayRoundabout"`` (or None: intersection).
        config: HighwayEnvConfig fields and/or highway-env keys (a dict), or a HighwayEnvConfig.
        render_mode: ``"rgb_array"``: camera | LiDAR BEV | top-down map, as CogTFEnv.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        preset: str | None = None,
        config: dict[str, Any] | HighwayEnvConfig | None = None,
        render_mode: str | None = None,
    ) -> None:
        super().__init__()
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode {render_mode!r} is not supported; use one of {self.metadata['render_modes']}"
            )
        self.render_mode = render_mode
        scenario = _scenario_of(preset, config)
        self.config = cfg = make_highway_config(preset, config, highway_keys(scenario))
        self.world = HighwayWorld(cfg.scenario, cfg.highway, cfg.ego.length, cfg.ego.width)
        self.bicycle = KinematicBicycle(cfg.ego)
        self.routes: list[HighwayRoute] = load_highway_routes(cfg.route_set)
        self._route_by_id = {route.id: route for route in self.routes}
        self._dense_routes: dict[str, DenseRoute] = {}
        self._next_route = 0
        self._duration = cfg.highway.get("duration")  # only a duration the user gave caps episodes
        self._spawn_probability = float(
            cfg.highway_value("spawn_probability", self.world.config.get("spawn_probability", 0.0))
        )

        self.action_space = spaces.Box(
            low=np.array([-1.0, 0.0, 0.0], dtype=np.float32),
            high=np.array([1.0, 1.0, 1.0], dtype=np.float32),
            dtype=np.float32,
        )
        sensors = cfg.sensors
        observation: dict[str, spaces.Space] = {}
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
        self._scene: HighwayScene | None = None
        self._step_count = 0
        self.weather = cfg.sensors.weather
        self._episode_active = False
        self._actors = ActorSnapshot.empty()
        self.ego: EgoState | None = None
        self.route: DenseRoute | None = None
        self.route_id = ""
        self._time = 0.0

    # ------------------------------------------------------------------------------- routes
    @property
    def route_ids(self) -> list[str]:
        """Route ids of the route set, in order."""
        return [route.id for route in self.routes]

    def dense_route(self, route_id: str) -> DenseRoute:
        """The 1 m dense route of ``route_id`` (built once, then cached)."""
        route = self._dense_routes.get(route_id)
        if route is None:
            route = build_dense_route(self.world.network, self._route_by_id[route_id])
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
        """Start an episode: ``options["route"]`` (id or index) or the next route in order;
        ``options["weather"]`` a weather preset for this episode. A ``seed`` re-seeds the
        environment (highway-env's traffic included) and restarts the route order."""
        super().reset(seed=seed)
        if seed is not None:
            self._next_route = 0
        cfg = self.config
        self.route_id = self._choose_route(options)
        self.route = route = self.dense_route(self.route_id)
        traffic_seed = int(self.np_random.integers(0, 2**31 - 1))
        self.weather = choose_weather(cfg.sensors, self.np_random, (options or {}).get("weather"))
        if self._suite is not None:
            self._suite.start_episode(self.weather)
        self._step_count = 0
        start_x, start_y, start_yaw = (
            float(route.points[0, 0]),
            float(route.points[0, 1]),
            float(route.yaw[0]),
        )
        self.ego = EgoState(start_x, start_y, start_yaw)
        self.world.start(traffic_seed, start_x, start_y, start_yaw)
        self.body = HighwayEgoBody(self.scene, 0.5 * cfg.ego.length, 0.5 * cfg.ego.width)
        for _ in range(int(round(cfg.warmup / cfg.step_length))):
            self.world.ego.set_pose(start_x, start_y, start_yaw, 0.0)
            self.world.step(cfg.step_length, self._spawn_probability)
        self._time = 0.0
        self.criteria = crit.RouteCriteria(route.points, route.cumulative, config=cfg.criteria)
        if self._duration is not None:
            # highway-env's "duration" (s), when given, caps the episode as a route timeout.
            self.criteria.timeout.timeout_s = min(
                self.criteria.timeout.timeout_s, float(self._duration)
            )
        self._actors = self.world.actors(start_x, start_y, cfg.context_radius)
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
        steer, throttle, brake = _validate_action(action)
        self._step_count += 1
        cfg = self.config
        ego = self.ego
        before = (ego.x, ego.y, ego.yaw)
        before_x, before_y = ego.x, ego.y
        progress_before = self.criteria.progress.progress_m
        self.bicycle.step(ego, steer, throttle, brake, cfg.step_length)
        self.body.resolve(ego, before, self._actors, cfg.step_length)  # rigid contact
        self.world.ego.set_pose(ego.x, ego.y, ego.yaw, ego.speed)
        self.world.step(cfg.step_length, self._spawn_probability)
        self._time += cfg.step_length
        self._actors = actors = self.world.actors(ego.x, ego.y, cfg.context_radius)

        distance = math.hypot(ego.x - before_x, ego.y - before_y)
        events = self.criteria.step(
            self._time, ego.x, ego.y, ego.speed, distance,
            outside_lanes=self._outside_route_lanes(), contacts=self._contacts(actors),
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

    def _record(self, status_override: str | None = None) -> dict[str, Any]:
        record = self.criteria.record(
            route_id=self.route_id,
            index=self.route_ids.index(self.route_id),
            duration_game=self.criteria.time,
            duration_system=time.perf_counter() - self._wall_start,
            status_override=status_override,
        )
        # No traffic lights in highway-env: the red-light column does not apply (the list of
        # red-light infractions stays empty; a report shows it as n/a, not as a perfect 0).
        record["red_light_applicable"] = False
        record["simulator"] = SIMULATOR
        self._last_record = record
        return record

    def current_record(self, status_override: str | None = None) -> dict[str, Any]:
        """The route record of the episode so far (as :meth:`CogTFEnv.current_record`)."""
        if status_override is not None and self._episode_active:
            self._episode_active = False
            return self._record(status_override=status_override)
        if not self._episode_active and self._last_record:
            return self._last_record
        return self._record()

    # ------------------------------------------------------------------------------- facts
    def _contacts(self, actors: ActorSnapshot) -> list[crit.Contact]:
        box = self.bicycle.box(self.ego)
        contacts: list[crit.Contact] = []
        if len(actors):
            boxes = actors.boxes
            near = np.flatnonzero(
                (np.abs(boxes[:, 0] - box[0]) < CONTACT_RANGE)
                & (np.abs(boxes[:, 1] - box[1]) < CONTACT_RANGE)
            )
            for i in near:
                other = tuple(boxes[i])
                if boxes_overlap(box, other):
                    contacts.append((actors.ids[i], "vehicle", float(other[0]), float(other[1])))
        scene = self.scene
        for index in scene.overlapping(box):
            x, y = scene.layout_boxes[index, 0], scene.layout_boxes[index, 1]
            contacts.append((scene.layout_ids[index], "layout", float(x), float(y)))
        return contacts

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

    # ------------------------------------------------------------------------------- outputs
    def _observation(self) -> dict[str, Any]:
        route = self.route
        point_index = route.target_point_index(self.criteria.route_index)
        tx, ty = point_to_ego(float(route.points[point_index, 0]), float(route.points[point_index, 1]),
                              self.ego.x, self.ego.y, self.ego.yaw)  # fmt: skip
        observation = (
            self.render_sensors(self.config.sensors.observations)
            if self.config.sensors.observations
            else {}
        )
        observation.update(
            speed=np.array([self.ego.speed], dtype=np.float32),
            target_point=np.array([tx, ty], dtype=np.float32),
            command=int(route.command_at(point_index)),
        )
        return observation

    def _info(self, events: list[crit.CriteriaEvent], status: str) -> dict[str, Any]:
        ego = self.ego
        sensors = self.config.sensors
        labels = self.render_sensors(sensors.labels) if sensors.labels else {}
        info = {
            "events": [event.to_dict() for event in events],
            "time": self._time,
            "route_id": self.route_id,
            "route_completion": self.criteria.route_completion,
            "status": status,
            "weather": self.weather,
            "privileged": {
                **labels,
                "ego": {"x": ego.x, "y": ego.y, "yaw": ego.yaw, "speed": ego.speed,
                        "steer_angle": ego.steer_angle, "acceleration": ego.acceleration},
                "traffic_light": dict(NO_TRAFFIC_LIGHT),
                "actors": self._actors,
                "route": {"progress_index": self.criteria.route_index,
                          "progress_m": self.criteria.progress.progress_m,
                          "length_m": float(self.route.length)},
            },
        }  # fmt: skip
        if sensors.lidar_points:
            info["lidar_points"] = self.render_sensors(("lidar_points",))["lidar_points"]
        return info

    @property
    def scene(self) -> HighwayScene:
        """The sensor scene of the scenario's road network (built on first use)."""
        if self._scene is None:
            self._scene = highway_scene(
                self.config.scenario, self.world.network, self.config.roadside_objects
            )
        return self._scene

    @property
    def sensors(self) -> SensorSuite:
        """The camera and LiDAR (built on first use), the SUMO towns' own sensor suite."""
        if self._suite is None:
            self._suite = SensorSuite(self.config.sensors, self.scene)
            self._suite.start_episode(self.weather)
        return self._suite

    def render_sensors(self, which) -> dict[str, Any]:
        """Sensor outputs for the current step (names of ``sensors.suite.SENSOR_OUTPUTS``)."""
        if self.ego is None:
            raise RuntimeError("call reset() before render_sensors()")
        return self.sensors.render(
            tuple(which), self._step_count, self.ego, self._actors, _no_lights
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
        bev[..., 1] = (255 * lidar[0]).astype(np.uint8)
        bev[..., 0] = (255 * lidar[1]).astype(np.uint8)
        bev = cv2.resize(bev, (256, 256), interpolation=cv2.INTER_NEAREST)
        top = render_top_down(
            _TopDownScene(self.scene), self.route, self.ego, self._actors, self.config.ego
        )
        return np.concatenate([camera, bev, top], axis=1)

    def close(self) -> None:
        self._episode_active = False
        self.world.close()


class _TopDownScene:
    """What :func:`render_top_down` reads of a scene: ``ground`` and ``layout.within``."""

    def __init__(self, scene: HighwayScene) -> None:
        self.ground = scene.ground
        self.layout = self
        self.boxes = scene.layout_boxes

    def within(self, x: float, y: float, radius: float) -> np.ndarray:
        if not len(self.boxes):
            return np.zeros(0, dtype=np.int64)
        return np.flatnonzero(np.hypot(self.boxes[:, 0] - x, self.boxes[:, 1] - y) <= radius)


def _no_lights(tls_id: str) -> str:
    raise KeyError(f"highway-env has no traffic light {tls_id!r}")


def _scenario_of(preset: str | None, config: Any) -> str:
    if isinstance(config, HighwayEnvConfig):
        return config.scenario
    if isinstance(config, dict) and "scenario" in config:
        return str(config["scenario"])
    if preset is None:
        return "intersection"
    if preset not in HIGHWAY_PRESETS:
        raise ConfigError(
            f"unknown highway-env preset {preset!r}; available: {', '.join(HIGHWAY_PRESETS)}"
        )
    return HIGHWAY_PRESETS[preset]["scenario"]


def _validate_action(action) -> tuple[float, float, float]:
    """(steer, throttle, brake) clipped to their ranges; ValueError on a wrong shape or NaN."""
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
    return (min(1.0, max(-1.0, float(array[0]))), min(1.0, max(0.0, float(array[1]))),
            min(1.0, max(0.0, float(array[2]))))  # fmt: skip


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
