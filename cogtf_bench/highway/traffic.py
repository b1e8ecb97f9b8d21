"""highway-env's side of the environment: the scenario's road and traffic, and the mirrored ego.

This module imports highway-env (only :mod:`cogtf_bench.highway.env` imports it, when an
environment is built). The background vehicles are highway-env's own (``IDMVehicle`` by default,
``other_vehicles_type``), created and spawned by highway-env's scenario code; the ego is OUR
kinematic bicycle, mirrored into the road as :class:`MirroredEgo` whose pose the environment sets
every step, so the IDM/MOBIL vehicles see it, follow it, yield to it and can hit it.
"""

from __future__ import annotations

import math
import weakref
from typing import Any

import numpy as np
from highway_env import utils as he_utils
from highway_env.envs.intersection_env import ContinuousIntersectionEnv
from highway_env.envs.roundabout_env import RoundaboutEnv
from highway_env.vehicle.behavior import IDMVehicle
from highway_env.vehicle.kinematics import Vehicle

from cogtf_bench.highway.frames import heading_to_yaw, to_highway, to_world, yaw_to_heading
from cogtf_bench.highway.roundabout import RoundaboutRules
from cogtf_bench.highway.routes import ROUNDABOUT_ARMS
from cogtf_bench.world.actors import KIND_VEHICLE, VEHICLE_TYPE_BY_NAME, ActorSnapshot
from cogtf_bench.world.contact import EgoContact
from cogtf_bench.world.ego import EgoState

SCENARIO_CLASSES = {"intersection": ContinuousIntersectionEnv, "roundabout": RoundaboutEnv}
# highway-env vehicles have no height: they are cars, rendered as our "car_sedan" type (its
# class and height; the box keeps highway-env's 5.0 × 2.0 m).
ACTOR_TYPE = "car_sedan"
ACTOR_HEIGHT = VEHICLE_TYPE_BY_NAME[ACTOR_TYPE].height
CLEAR_DISTANCE = 15.0  # m: background vehicles this close to the ego's start are removed
ROUNDABOUT_CLEAR_RADIUS = 200.0  # m from the centre: vehicles beyond have left the map
REGULATION_FREQUENCY = 5  # Hz: right-of-way checks at the intersection
# highway-env's intersection sets these IDM parameters on the vehicle CLASS at every reset
# (jam distance 7 m, accelerations 6 / -3 m/s²), for the whole process: a roundabout episode
# after an intersection one drove with them. Its own values, taken before any reset, are
# restored at each roundabout start.
_IDM_NAMES = ("DISTANCE_WANTED", "COMFORT_ACC_MAX", "COMFORT_ACC_MIN")
_IDM_DEFAULTS: dict[type, dict[str, float]] = {}


def highway_keys(scenario: str) -> set[str]:
    """The config keys of highway-env's scenario class (its ``default_config()``)."""
    return set(SCENARIO_CLASSES[scenario].default_config())


def _idm_defaults(vehicle_type: type) -> dict[str, float]:
    if vehicle_type not in _IDM_DEFAULTS:
        _IDM_DEFAULTS[vehicle_type] = {n: getattr(vehicle_type, n) for n in _IDM_NAMES}
    return _IDM_DEFAULTS[vehicle_type]


def _restore_idm_defaults(vehicle_type: type) -> None:
    for name, value in _idm_defaults(vehicle_type).items():
        setattr(vehicle_type, name, value)


_idm_defaults(IDMVehicle)  # before any intersection reset changes them


class MirroredEgo(Vehicle):
    """The ego inside highway-env: a vehicle without dynamics of its own.

    ``set_pose`` places it (highway-env frame) and updates its lane, so IDM vehicles find it as
    their leader and the intersection's priority rules see it. Its trajectory prediction (used by
    highway-env's ``RegulatedRoad`` to detect conflicts) is a straight line at constant speed.
    """

    def __init__(self, road: Any, length: float, width: float) -> None:
        super().__init__(road, np.zeros(2), 0.0, 0.0)
        self.LENGTH = length
        self.WIDTH = width
        self.diagonal = math.hypot(length, width)

    def set_pose(self, x: float, y: float, yaw: float, speed: float) -> None:
        """Place the ego at world pose (x, y m, yaw rad CCW) moving at ``speed`` m/s."""
        self.position = to_highway(x, y)
        self.heading = yaw_to_heading(yaw)
        self.speed = speed
        self.impact = None
        self.on_state_update()

    def act(self, action: Any = None) -> None:
        """The ego's actions come from the agent, through our bicycle model."""

    def step(self, dt: float) -> None:
        """The environment moves the ego; highway-env must not integrate it."""

    def predict_trajectory_constant_speed(self, times: np.ndarray):
        direction = np.array([math.cos(self.heading), math.sin(self.heading)])
        positions = [self.position + direction * self.speed * float(t) for t in times]
        return positions, [self.heading] * len(positions)


class HighwayEgoBody:
    """The ego as a rigid body in highway-env (:mod:`cogtf_bench.world.contact`): roadside
    objects and vehicles stop it. highway-env stops the vehicles that touch it by itself (they
    are marked crashed and brake to a standstill)."""

    def __init__(self, scene: Any, half_length: float, half_width: float) -> None:
        self.contact = EgoContact(
            half_length, half_width, scene.layout.overlapping, scene.layout.boxes
        )

    def resolve(
        self, ego: EgoState, before: tuple[float, float, float], actors: ActorSnapshot, dt: float
    ) -> bool:
        """Cut the ego's last move at what it hit; True if it was stopped."""
        return self.contact.resolve(ego, before, actors, dt)


class HighwayWorld:
    """One highway-env scenario: its road network and traffic, with the ego mirrored in.

    Args:
        scenario: ``intersection`` or ``roundabout``.
        highway_config: highway-env config keys (passed to its ``configure``).
        ego_length, ego_width: the mirrored ego's box, m.
    """

    def __init__(self, scenario: str, highway_config: dict[str, Any], ego_length: float,
                 ego_width: float) -> None:  # fmt: skip
        self.scenario = scenario
        config = dict(highway_config)
        if "vehicles_count" in config:  # alias (highway-env's highway scenarios' name)
            count = config.pop("vehicles_count")
            if count is not None:
                config.setdefault("initial_vehicle_count", count)
        config.pop("spawn_probability", None) if scenario == "roundabout" else None
        self.env = SCENARIO_CLASSES[scenario](config=config)
        self.config = self.env.config
        self.ego_length, self.ego_width = ego_length, ego_width
        self.ego: MirroredEgo | None = None
        self._ids: weakref.WeakKeyDictionary[Any, str] = weakref.WeakKeyDictionary()
        self._next_id = 0
        self.time = 0.0
        self._next_spawn = 0.0
        # The road network does not depend on the seed: build it once for the scene and routes.
        self.env._make_road()
        self.network = self.env.road.network
        # Entering vehicles yield to the ring (highway-env's roundabout has no such rule).
        self.rules = RoundaboutRules(self.network) if scenario == "roundabout" else None

    # ------------------------------------------------------------------------- episode
    def start(self, seed: int, x: float, y: float, yaw: float) -> None:
        """Build the scenario's traffic with ``seed`` and put the ego at world pose (x, y, yaw)."""
        self.env.reset(seed=seed)
        if self.scenario == "intersection":
            # Right of way checked 5 times a second (highway-env: 2): at 2 Hz a crossing car
            # notices the ego it must yield to too late to stop (east_straight).
            self.env.road.REGULATION_FREQUENCY = REGULATION_FREQUENCY
        road = self.env.road
        self.network = road.network
        if self.rules is not None:
            self.rules = RoundaboutRules(self.network)
            _restore_idm_defaults(he_utils.class_from_path(self.config["other_vehicles_type"]))
        # highway-env placed its own controlled vehicle: ours replaces it.
        for vehicle in self.env.controlled_vehicles:
            if vehicle in road.vehicles:
                road.vehicles.remove(vehicle)
        self.ego = MirroredEgo(road, self.ego_length, self.ego_width)
        self.ego.set_pose(x, y, yaw, 0.0)
        road.vehicles.append(self.ego)
        self.env.controlled_vehicles = [self.ego]
        start = self.ego.position
        road.vehicles = [
            v for v in road.vehicles
            if v is self.ego or np.linalg.norm(v.position - start) >= CLEAR_DISTANCE
        ]  # fmt: skip
        self._ids = weakref.WeakKeyDictionary()
        self._next_id = 0
        self.time = 0.0
        self._next_spawn = 1.0 / float(self.config["policy_frequency"])

    def step(self, dt: float, spawn_probability: float) -> None:
        """Advance the traffic by ``dt`` s (sub-stepped at ``simulation_frequency`` when it is
        faster than the environment) and spawn/clear vehicles once per policy period."""
        road = self.env.road
        substeps = max(1, int(math.ceil(dt * float(self.config["simulation_frequency"]) - 1e-9)))
        for _ in range(substeps):
            road.act()
            if self.rules is not None:
                self.rules.regulate(road.vehicles, dt / substeps)
            road.step(dt / substeps)
        self.time += dt
        if self.time + 1e-9 >= self._next_spawn:
            self._next_spawn += 1.0 / float(self.config["policy_frequency"])
            if self.scenario == "intersection":
                self.env._clear_vehicles()
                self.env._spawn_vehicle(spawn_probability=spawn_probability)
            else:
                self._clear_roundabout()
                self._spawn_roundabout(spawn_probability)

    def _clear_roundabout(self) -> None:
        road = self.env.road
        road.vehicles = [
            v for v in road.vehicles
            if v is self.ego or np.linalg.norm(v.position) < ROUNDABOUT_CLEAR_RADIUS
        ]  # fmt: skip

    def _spawn_roundabout(self, probability: float) -> None:
        """A vehicle at the start of a random entry road heading to a random exit, as highway-env
        spawns at the intersection (not too close to any other vehicle)."""
        rng = self.env.np_random
        if probability <= 0 or rng.uniform() > probability:
            return
        entry = ROUNDABOUT_ARMS[int(rng.integers(4))][0]
        goal = ROUNDABOUT_ARMS[int(rng.integers(4))][0]
        vehicle_type = he_utils.class_from_path(self.config["other_vehicles_type"])
        road = self.env.road
        vehicle = vehicle_type.make_on_lane(
            road, (f"{entry}er", f"{entry}es", 0), longitudinal=5.0 + 5.0 * rng.uniform(),
            speed=12.0 + 2.0 * rng.normal(),
        )  # fmt: skip
        if any(
            np.linalg.norm(v.position - vehicle.position) < CLEAR_DISTANCE for v in road.vehicles
        ):
            return
        vehicle.plan_route_to(f"{goal}xr")
        vehicle.randomize_behavior()
        road.vehicles.append(vehicle)

    # ------------------------------------------------------------------------- reading
    def actor_id(self, vehicle: Any) -> str:
        """A stable id per highway-env vehicle (``hw_<n>`` in order of first sight)."""
        name = self._ids.get(vehicle)
        if name is None:
            name = f"hw_{self._next_id}"
            self._next_id += 1
            self._ids[vehicle] = name
        return name

    def actors(self, x: float, y: float, radius: float) -> ActorSnapshot:
        """Background vehicles within ``radius`` m of world point (x, y), world frame."""
        rows = []
        for vehicle in self.env.road.vehicles:
            if vehicle is self.ego:
                continue
            vx, vy = to_world(*vehicle.position)
            if math.hypot(vx - x, vy - y) > radius:
                continue
            rows.append((vehicle, vx, vy))
        return snapshot_of(self, rows)

    def close(self) -> None:
        self.env.close()


def snapshot_of(world: HighwayWorld, rows: list[tuple[Any, float, float]]) -> ActorSnapshot:
    """An ActorSnapshot of highway-env vehicles given with their world positions."""
    if not rows:
        return ActorSnapshot.empty()
    boxes = np.array(
        [(vx, vy, heading_to_yaw(v.heading), 0.5 * v.LENGTH, 0.5 * v.WIDTH) for v, vx, vy in rows]
    )
    return ActorSnapshot(
        ids=[world.actor_id(v) for v, _, _ in rows],
        types=[ACTOR_TYPE] * len(rows),
        kinds=np.full(len(rows), KIND_VEHICLE, dtype=np.int8),
        boxes=boxes,
        speeds=np.array([abs(float(v.speed)) for v, _, _ in rows]),
        heights=np.full(len(rows), ACTOR_HEIGHT),
    )
