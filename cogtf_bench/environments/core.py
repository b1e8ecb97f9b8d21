"""The route-driving environment core shared by every simulator backend.

:class:`RouteDrivingEnv` is a template (as highway-env's ``AbstractEnv``): it owns ``reset`` and
``step`` — the action and observation spaces, route choice, action checking, the ego's bicycle
step, step bookkeeping, the leaderboard criteria, the reward, the route record, ``info`` and
``render`` — and a backend implements only the hooks that differ between simulators:

==========================  =================================================================
``_plan_route``             the 1 m dense route of a route id
``_start_world``            start the simulation for an episode (traffic, warm-up)
``_advance_world``          mirror the ego into the world, advance it one step, read actors
``_world_time``             seconds since the episode started
``_world_running``          whether the world can still be read (False after a crash)
``_outside_route_lanes``    the ego off the drivable area or on a lane that is not the route's
``_traffic_light_ahead``    the privileged traffic-light state on the route ahead
``_traffic_light_states``   signal states by traffic-light id, for the sensors
``_static_objects``         the roadside objects the ego can hit
``_build_scene``            the sensor scene (ground map and static boxes)
``_close_world``            stop the simulation
==========================  =================================================================

and optionally ``_make_criteria``, ``_steer_noise`` and ``_annotate_record``. The backends are
:class:`cogtf_bench.environments.sumo.CogTFEnv` (SUMO towns) and
:class:`cogtf_bench.highway.env.HighwayCogTFEnv` (highway-env). Observation, ``info`` and
reward are documented in :mod:`cogtf_bench.environments.sumo`; frames and units in docs/conventions.md.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from typing import Any, Protocol

import cv2
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cogtf_bench.geometry import boxes_overlap, point_to_ego
from cogtf_bench.leaderboard import criteria as crit
from cogtf_bench.leaderboard.criteria import CriteriaConfig
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.sensors.suite import SensorsConfig, SensorSuite, choose_weather, sensor_spaces
from cogtf_bench.sensors.top_down import StaticObjects, TopDownScene, render_top_down
from cogtf_bench.world.actors import KIND_PEDESTRIAN, KIND_STATIC, ActorSnapshot, SimulationError
from cogtf_bench.world.contact import CONTACT_RANGE
from cogtf_bench.world.ego import EgoState, EgoVehicleConfig, KinematicBicycle

INFRACTION_REWARD = -10.0
EARLY_END_REWARD = -50.0
NO_TRAFFIC_LIGHT: dict[str, Any] = {"state": "proceed", "signal": "", "distance": math.inf,
                                    "tls_id": "", "lane_id": "", "link_index": -1}  # fmt: skip


class DrivingConfig(Protocol):
    """The fields of an environment config the core reads (EnvConfig and HighwayEnvConfig)."""

    route_set: str
    route_order: str
    ego: EgoVehicleConfig
    criteria: CriteriaConfig
    sensors: SensorsConfig
    step_length: float
    warmup: float
    context_radius: float


class EgoBody(Protocol):
    """The ego as a rigid body in a backend's world (cogtf_bench/world/contact.py): a backend's
    ``_start_world`` sets ``self.body`` to one."""

    def resolve(
        self, ego: EgoState, before: tuple[float, float, float], actors: ActorSnapshot, dt: float
    ) -> bool:
        """Cut the ego's move from ``before`` (x, y, yaw) at what it hit; True if stopped."""
        ...


class RouteDefinitionLike(Protocol):
    """A route of a route set: only its id is read by the core."""

    id: str


# An actor's kind -> the contact kind the criteria take (vehicles and bicycles: "vehicle").
_CONTACT_KIND = {KIND_PEDESTRIAN: "pedestrian", KIND_STATIC: "static"}


def validate_action(action: Any) -> tuple[float, float, float]:
    """(steer, throttle, brake) clipped to [-1, 1], [0, 1], [0, 1], as CARLA's VehicleControl
    clips them; ValueError on a shape other than (3,) or a non-finite value."""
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


def check_render_mode(render_mode: str | None, modes: Sequence[str]) -> None:
    """ValueError naming the supported modes if ``render_mode`` is not None or one of them."""
    if render_mode is not None and render_mode not in modes:
        raise ValueError(f"render_mode {render_mode!r} is not supported; use one of {list(modes)}")


def observation_space(sensors: SensorsConfig) -> spaces.Dict:
    """The observation Dict: the sensor outputs ``sensors.observations`` names, then ``speed``
    (1,) m/s, ``target_point`` (2,) m in the ego frame and ``command`` (a RoadOption)."""
    observation: dict[str, spaces.Space] = dict(sensor_spaces(sensors))
    observation.update(
        speed=spaces.Box(0.0, 100.0, shape=(1,), dtype=np.float32),
        target_point=spaces.Box(-1000.0, 1000.0, shape=(2,), dtype=np.float32),
        command=spaces.Discrete(len(RoadOption)),
    )
    return spaces.Dict(observation)


def action_space() -> spaces.Box:
    """``Box([-1, 0, 0], [1, 1, 1])``: steer, throttle, brake (a new space per environment, so
    that seeding one environment's space leaves the others' alone)."""
    return spaces.Box(
        low=np.array([-1.0, 0.0, 0.0], dtype=np.float32),
        high=np.array([1.0, 1.0, 1.0], dtype=np.float32),
        dtype=np.float32,
    )


class RouteDrivingEnv(gym.Env):
    """A route of a route set driven with (steer, throttle, brake) at 20 Hz (module docstring).

    A backend's ``__init__`` builds its config and world, then calls :meth:`_init_core` with the
    route set's routes.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}
    config: DrivingConfig

    def _init_core(
        self, config: DrivingConfig, routes: Sequence[RouteDefinitionLike], render_mode: str | None
    ) -> None:
        self.render_mode = render_mode
        self.config = config
        self.routes = list(routes)
        self._route_by_id = {route.id: route for route in self.routes}
        self._dense_routes: dict[str, DenseRoute] = {}
        self._next_route = 0
        self.bicycle = KinematicBicycle(config.ego)
        self.action_space = action_space()
        self.observation_space = observation_space(config.sensors)
        self._suite: SensorSuite | None = None
        self._scene: TopDownScene | None = None
        self._step_count = 0
        self.weather = config.sensors.weather
        self._episode_active = False
        self._reuse_sensors = False
        self._last_observation: dict[str, Any] = {}
        self._actors = ActorSnapshot.empty()
        self._last_record: dict[str, Any] | None = None
        self.ego: EgoState | None = None
        self.body: EgoBody | None = None  # set by _start_world
        self.route: DenseRoute | None = None
        self.route_id = ""

    # ------------------------------------------------------------------------------- hooks
    def _plan_route(self, route_id: str) -> DenseRoute:
        """The 1 m dense route of ``route_id`` (world frame)."""
        raise NotImplementedError

    def _start_world(self, seed: int) -> ActorSnapshot:
        """Start the world for ``self.route`` with the ego at ``self.ego`` and set ``self.body``
        (the ego's rigid body in that world); the actors around the ego."""
        raise NotImplementedError

    def _advance_world(self) -> tuple[ActorSnapshot, list[crit.Crossing] | None]:
        """Mirror ``self.ego`` into the world and step it once: the actors now around the ego and
        the stop lines the ego crossed (None where the world has no traffic lights). A
        :class:`SimulationError` ends the episode as a simulator crash."""
        raise NotImplementedError

    def _world_time(self) -> float:
        """Simulated seconds since the episode started (after the warm-up)."""
        raise NotImplementedError

    def _world_running(self) -> bool:
        """Whether the world can still be read (False once a crashed simulator is closed)."""
        return True

    def _outside_route_lanes(self) -> bool:
        """The ego's centre off the drivable area or on a lane that is not one of the route's."""
        raise NotImplementedError

    def _traffic_light_ahead(self) -> dict[str, Any]:
        """The privileged light state on the route ahead (``info["privileged"]["traffic_light"]``);
        a world without lights always says proceed."""
        return dict(NO_TRAFFIC_LIGHT)

    def _traffic_light_states(self) -> Callable[[str], str]:
        """A lookup from a traffic-light id to its signal string, for the sensors' lamps."""
        raise NotImplementedError

    def _static_objects(self) -> StaticObjects:
        """The static objects the ego can collide with (``collisions_layout``)."""
        raise NotImplementedError

    def _build_scene(self) -> TopDownScene:
        """The sensor scene (built once, on first use of the sensors or the renderer)."""
        raise NotImplementedError

    def _close_world(self) -> None:
        """Stop the simulator (idempotent)."""
        raise NotImplementedError

    def _make_criteria(self, route: DenseRoute) -> crit.RouteCriteria:
        """The leaderboard criteria of an episode on ``route``."""
        return crit.RouteCriteria(route.points, route.cumulative, config=self.config.criteria)

    def _steer_noise(self) -> float:
        """Steering disturbance added to the agent's steer this step (scenario S1)."""
        return 0.0

    def _annotate_record(self, record: dict[str, Any]) -> None:
        """Backend-specific fields of a route record, added in place."""

    # ------------------------------------------------------------------------------- routes
    @property
    def route_ids(self) -> list[str]:
        """Route ids of the route set, in file order."""
        return [route.id for route in self.routes]

    def dense_route(self, route_id: str) -> DenseRoute:
        """The 1 m dense route of ``route_id`` (planned once, then cached)."""
        route = self._dense_routes.get(route_id)
        if route is None:
            route = self._plan_route(route_id)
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
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, Any], dict[str, Any]]:
        """Start an episode on one route.

        Args:
            seed: re-seeds the environment (the world's traffic included) and restarts the route
                order at the first route, so a seed alone determines the episodes that follow.
            options: ``route`` (an id or an index into :attr:`route_ids`; default: the next route
                in ``route_order``) and ``weather`` (a weather preset name for this episode).

        Returns:
            ``(observation, info)``: the first observation (the ego at the route's first point,
            standing) and ``info`` as at every step (:mod:`cogtf_bench.environments.sumo`).

        Raises:
            ValueError: an unknown route id or an index out of range.
        """
        super().reset(seed=seed)
        if seed is not None:
            self._next_route = 0
        self.route_id = self._choose_route(options)
        self.route = route = self.dense_route(self.route_id)
        world_seed = int(self.np_random.integers(0, 2**31 - 1))
        self.weather = choose_weather(
            self.config.sensors, self.np_random, (options or {}).get("weather")
        )
        if self._suite is not None:
            self._suite.start_episode(self.weather)
        self._step_count = 0
        self._reuse_sensors, self._last_observation = False, {}
        self.ego = EgoState(float(route.points[0, 0]), float(route.points[0, 1]),
                            float(route.yaw[0]))  # fmt: skip
        actors = self._start_world(world_seed)
        self.criteria = self._make_criteria(route)
        self._actors = actors
        self._wall_start = time.perf_counter()
        self._episode_active = True
        self._last_record = None
        return self._observation(), self._info([], crit.STATUS_FAILED)

    # ------------------------------------------------------------------------------- step
    def step(self, action: Any) -> tuple[dict[str, Any], float, bool, bool, dict[str, Any]]:
        """Apply one action for one 0.05 s step.

        Args:
            action: ``(steer, throttle, brake)``; steer in [-1, 1] (positive turns right, as
                CARLA), throttle and brake in [0, 1]. Out-of-range values are clipped.

        Returns:
            ``(observation, reward, terminated, truncated, info)``: ``terminated`` when the route
            is completed, ``truncated`` on a leaderboard early end (deviation, blocked, timeout)
            or a simulator crash (``info["error"]``); at either, ``info["route_record"]`` is the
            leaderboard 1.0 route record. The reward is metres of route progress, minus 10 per
            infraction event and minus 50 on an early end.

        Raises:
            ValueError: an action of the wrong shape or with a non-finite value.
            RuntimeError: the episode has ended (or never started): call :meth:`reset` first.
        """
        if not self._episode_active:
            raise RuntimeError(
                "the episode has ended (or never started): call reset() before step()"
            )
        steer, throttle, brake = validate_action(action)
        self._step_count += 1
        ego = self.ego
        steer += self._steer_noise()
        before_x, before_y, before_yaw = ego.x, ego.y, ego.yaw
        progress_before = self.criteria.progress.progress_m
        self.bicycle.step(ego, steer, throttle, brake, self.config.step_length)
        # Rigid contact: walls, parked cars and vehicles cut the move (docs/conventions.md).
        self.body.resolve(ego, (before_x, before_y, before_yaw), self._actors,
                          self.config.step_length)  # fmt: skip
        try:
            actors, crossings = self._advance_world()
        except SimulationError as error:
            return self._crash(str(error))
        self._actors = actors
        distance = math.hypot(ego.x - before_x, ego.y - before_y)
        facts: dict[str, Any] = {
            "outside_lanes": self._outside_route_lanes(),
            "contacts": self._contacts(actors),
            "yaw": ego.yaw,
        }
        if crossings is not None:
            facts["red_light_crossings"] = crossings
        events = self.criteria.step(self._world_time(), ego.x, ego.y, ego.speed, distance, **facts)
        terminated = self.criteria.completed
        truncated = self.criteria.ended_early
        reward = self.criteria.progress.progress_m - progress_before
        for event in events:
            if event.kind in crit.END_STATUS:
                reward += EARLY_END_REWARD
            elif event.kind != crit.ROUTE_COMPLETED:
                reward += INFRACTION_REWARD
        info = self._info(events, self.criteria.status)
        light = info["privileged"]["traffic_light"]  # the next light on the route
        approach = f"{light['tls_id']}:{light['lane_id']}" if light["tls_id"] else ""
        self.criteria.light_ahead(approach, light["distance"], light["signal"])
        if terminated or truncated:
            self._episode_active = False
            info["route_record"] = self._record()
        return self._observation(), float(reward), terminated, truncated, info

    def reuse_sensors_next_step(self) -> None:
        """Let the next :meth:`step` return this step's camera and LiDAR arrays (the same
        objects) instead of rendering new ones; ``speed``, ``target_point`` and ``command`` stay
        fresh. For agents that will not look at them on that step — a learned agent running its
        network every second step, as the released TransFuser agent does (the episode runner asks
        :meth:`Agent.reads_next_observation`) — so their evaluation does not pay for unused
        frames. The world, the criteria and the info are unaffected; one step only."""
        self._reuse_sensors = True

    def _crash(self, message: str) -> tuple[dict[str, Any], float, bool, bool, dict[str, Any]]:
        self._episode_active = False
        self._close_world()  # a crashed simulator is not reused: the next reset starts afresh
        info = self._info([], crit.STATUS_SIMULATION_CRASHED)
        info["error"] = message
        info["route_record"] = self._record(status_override=crit.STATUS_SIMULATION_CRASHED)
        # The world is gone: the last observation stands (nothing new can be rendered).
        return self._last_observation, 0.0, False, True, info

    def _record(self, status_override: str | None = None) -> dict[str, Any]:
        record = self.criteria.record(
            route_id=self.route_id,
            index=self.route_ids.index(self.route_id),
            duration_game=self.criteria.time,
            duration_system=time.perf_counter() - self._wall_start,
            status_override=status_override,
        )
        self._annotate_record(record)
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
    def _contacts(self, actors: ActorSnapshot) -> list[crit.Contact]:
        """Actors and static objects whose box overlaps the ego's (world frame)."""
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
                    kind = _CONTACT_KIND.get(int(actors.kinds[i]), "vehicle")
                    contacts.append((actors.ids[i], kind, float(other[0]), float(other[1])))
        objects = self._static_objects()
        for index in objects.overlapping(box):
            x, y = objects.boxes[index, 0], objects.boxes[index, 1]
            contacts.append((objects.ids[index], "layout", float(x), float(y)))
        return contacts

    # ------------------------------------------------------------------------------- outputs
    def _observation(self) -> dict[str, Any]:
        route = self.route
        point_index = route.target_point_index(self.criteria.route_index)
        tx, ty = point_to_ego(float(route.points[point_index, 0]), float(route.points[point_index, 1]),
                              self.ego.x, self.ego.y, self.ego.yaw)  # fmt: skip
        observations = self.config.sensors.observations
        if self._reuse_sensors and self._last_observation:
            observation = {key: self._last_observation[key] for key in observations}
        else:
            observation = self.render_sensors(observations) if observations else {}
        self._reuse_sensors = False
        observation.update(
            speed=np.array([self.ego.speed], dtype=np.float32),
            target_point=np.array([tx, ty], dtype=np.float32),
            command=int(route.command_at(point_index)),
        )
        self._last_observation = observation
        return observation

    def _info(self, events: list[crit.CriteriaEvent], status: str) -> dict[str, Any]:
        ego = self.ego
        sensors = self.config.sensors
        running = self._world_running()
        labels = self.render_sensors(sensors.labels) if sensors.labels and running else {}
        info = {
            "events": [event.to_dict() for event in events],
            "time": self._world_time(),
            "route_id": self.route_id,
            "route_completion": self.criteria.route_completion,
            "status": status,
            "weather": self.weather,
            "privileged": {
                **labels,
                "ego": {"x": ego.x, "y": ego.y, "yaw": ego.yaw, "speed": ego.speed,
                        "steer_angle": ego.steer_angle, "acceleration": ego.acceleration},
                "traffic_light": self._traffic_light_ahead(),
                "actors": self._actors,
                "route": {"progress_index": self.criteria.route_index,
                          "progress_m": self.criteria.progress.progress_m,
                          "length_m": float(self.route.length)},
            },
        }  # fmt: skip
        if sensors.lidar_points and running:
            info["lidar_points"] = self.render_sensors(("lidar_points",))["lidar_points"]
        return info

    @property
    def scene(self) -> Any:
        """The sensor scene (ground map, static boxes; built on first use)."""
        if self._scene is None:
            self._scene = self._build_scene()
        return self._scene

    @property
    def sensors(self) -> SensorSuite:
        """The camera and LiDAR of this environment (built on first use)."""
        if self._suite is None:
            self._suite = SensorSuite(self.config.sensors, self.scene)
            self._suite.start_episode(self.weather)
        return self._suite

    def render_sensors(self, which: Sequence[str]) -> dict[str, Any]:
        """Sensor outputs for the current step, rendered now (each at most once per step).

        ``which``: names from :data:`cogtf_bench.sensors.suite.SENSOR_OUTPUTS` — ``rgb``,
        ``lidar``, ``semantic``, ``depth``, ``traffic_light_boxes``, ``lidar_points``.
        """
        if self.ego is None:
            raise RuntimeError("call reset() before render_sensors()")
        return self.sensors.render(
            tuple(which), self._step_count, self.ego, self._actors, self._traffic_light_states()
        )

    def render(self) -> np.ndarray | None:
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
        """Stop the simulation; a later :meth:`reset` starts a fresh one."""
        self._close_world()
        self._episode_active = False
