"""The SUMO boundary: starting a simulation, stepping it, mirroring the ego, reading actors.

This is the only module that talks to SUMO through TraCI/libsumo and the only place where SUMO's
angle convention (degrees, clockwise from north) is converted to ours (radians, counter-clockwise
from +x; see docs/design.md §3). SUMO reports a vehicle's position at the middle of its front bumper;
everything this module returns is converted to the centre of the actor's bounding box.

libsumo runs one simulation per process (parallelism means processes). The ``traci`` backend is
kept for users who need several simulations in one process or want to watch in sumo-gui; it is
slower (a socket round trip per call).
"""

from __future__ import annotations

import contextlib
import math
import os
from pathlib import Path
from typing import Any, Literal

import numpy as np
from traci import constants as tc

from cogtf_bench.world.actors import (  # noqa: F401  (their old home: still importable here)
    KIND_BICYCLE,
    KIND_PEDESTRIAN,
    KIND_STATIC,
    KIND_VEHICLE,
    PEDESTRIAN_HEIGHT,
    PEDESTRIAN_LENGTH,
    PEDESTRIAN_WIDTH,
    VEHICLE_TYPE_BY_NAME,
    VEHICLE_TYPES,
    ActorSnapshot,
    SimulationError,
    VehicleTypeSpec,
)
from cogtf_bench.world.sumo_install import INSTALL_HINT, SumoNotFoundError, sumo_binary, sumo_home

Backend = Literal["libsumo", "traci"]

_VAR_POSITION = tc.VAR_POSITION
_VAR_ANGLE = tc.VAR_ANGLE
_VAR_SPEED = tc.VAR_SPEED
_VAR_TYPE = tc.VAR_TYPE
_CMD_GET_VEHICLE_VARIABLE = tc.CMD_GET_VEHICLE_VARIABLE
_CMD_GET_PERSON_VARIABLE = tc.CMD_GET_PERSON_VARIABLE

EGO_ID = "ego"
# SUMO vehicles standing in for scenario props: the props themselves are what sensors and
# criteria see (cogtf_bench/world/scenarios.py).
HIDDEN_PREFIX = "hidden_"
EGO_TYPE = "ego_type"
SHADOW_TYPE = "ego_shadow_type"  # the ego's shadows on further lanes (world/occupancy.py)
# SUMO's default speed mode (all checks on): restored when a held vehicle is released.
DEFAULT_SPEED_MODE = 31


def sumo_angle_to_yaw(angle_deg: float) -> float:
    """SUMO angle (degrees, clockwise from north) to yaw (radians, counter-clockwise from +x)."""
    return math.radians(90.0 - angle_deg)


def yaw_to_sumo_angle(yaw: float) -> float:
    """Yaw (radians, counter-clockwise from +x) to SUMO angle (degrees, clockwise from north)."""
    return (90.0 - math.degrees(yaw)) % 360.0


class SumoSimulation:
    """One SUMO simulation with the ego vehicle mirrored into it.

    Args:
        net_path: the town's ``.net.xml``.
        step_length: seconds per step (0.05 s = 20 Hz, as the CARLA leaderboard).
        backend: ``"libsumo"`` (fast, one per process) or ``"traci"`` (socket, several per process).
        context_radius: actors within this distance (m) of the ego are read every step.
        extra_args: further SUMO command-line arguments.
    """

    _libsumo_owner: SumoSimulation | None = None

    def __init__(
        self,
        net_path: str | os.PathLike,
        step_length: float = 0.05,
        backend: Backend = "libsumo",
        context_radius: float = 100.0,
        extra_args: tuple[str, ...] = (),
    ) -> None:
        self.net_path = Path(net_path)
        if not self.net_path.is_file():
            raise FileNotFoundError(
                f"SUMO network {self.net_path} does not exist; run `cogtf-bench build-towns`"
            )
        self.step_length = step_length
        self.backend = backend
        self.context_radius = context_radius
        self.extra_args = tuple(extra_args)
        self._api: Any = None
        self._connection_label = f"cogtf-{id(self)}"
        self._type_dims: dict[str, tuple[float, float, float, int]] = {}
        self._held: dict[str, float] = {}  # held actor -> speed mode (vehicle) or speed (person)
        self._stepped = False  # whether this simulation has stepped since it started
        self.time = 0.0

    # ----------------------------------------------------------------------------- lifecycle
    def _load_api(self) -> Any:
        if self.backend == "libsumo":
            try:
                import libsumo
            except ImportError as error:
                raise SumoNotFoundError(f"libsumo is not installed: {INSTALL_HINT}") from error
            return libsumo
        if self.backend == "traci":
            try:
                import traci
            except ImportError as error:
                raise SumoNotFoundError(f"traci is not installed: {INSTALL_HINT}") from error
            return traci
        raise ValueError(f"unknown SUMO backend {self.backend!r}; use 'libsumo' or 'traci'")

    def _command_line(self, seed: int) -> list[str]:
        # SUMO refuses an option given twice: a user's extra argument replaces our default.
        lateral = () if "--lateral-resolution" in self.extra_args else ("--lateral-resolution", "0")
        return [
            sumo_binary("sumo"),
            "--net-file", str(self.net_path),
            "--step-length", f"{self.step_length}",
            "--seed", str(seed),
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--duration-log.disable", "true",
            # Teleports would make actors vanish in front of the ego; traffic.py clears far jams.
            "--time-to-teleport", "-1",
            # The ego is moved by us, not SUMO: SUMO must not remove or stop anyone on contact.
            "--collision.action", "none",
            "--collision.check-junctions", "false",
            "--pedestrian.model", "striping",
            # SUMO's pedestrians do not walk through a vehicle standing in their way (the ego
            # waiting on a crossing); after 20 s they squeeze past, as people do, instead of
            # standing there for SUMO's default 300 s while the ego waits for them.
            "--pedestrian.striping.jamtime", "20",
            "--default.speeddev", "0.1",
            *lateral,
            *self.extra_args,
        ]  # fmt: skip

    def start(self, seed: int) -> None:
        """Start (or restart, with a new seed) the simulation; an empty world at time 0."""
        os.environ.setdefault("SUMO_HOME", str(sumo_home()))
        command = self._command_line(seed)
        try:
            if self.backend == "libsumo":
                owner = SumoSimulation._libsumo_owner
                if owner is not None and owner is not self and owner._api is not None:
                    raise SimulationError(
                        "libsumo runs one simulation per process and another environment holds it; "
                        "close() that one, use separate processes (AsyncVectorEnv), or pass "
                        "backend='traci'"
                    )
                api = self._api or self._load_api()
                if self._api is not None:
                    api.load(command[1:])
                else:
                    api.start(command)
                SumoSimulation._libsumo_owner = self
            else:
                api = self._api or self._load_api()
                if self._api is not None:
                    api.load(command[1:])
                else:
                    api.start(command, label=self._connection_label)
                    api = api.getConnection(self._connection_label)
            self._api = api
        except SimulationError:
            raise
        except Exception as error:  # SUMO raises its own exception types from C++
            self._api = None
            raise SimulationError(f"SUMO failed to start on {self.net_path}: {error}") from error
        self.time = 0.0
        self._stepped = False
        self._type_dims = {}
        self._held = {}
        self._define_vehicle_types()

    def close(self) -> None:
        """Close the simulation (safe to call twice)."""
        if self._api is None:
            return
        with contextlib.suppress(Exception):  # already dead: nothing left to release
            self._api.close()
        self._api = None
        if SumoSimulation._libsumo_owner is self:
            SumoSimulation._libsumo_owner = None

    @property
    def running(self) -> bool:
        """Whether a simulation is started (and has not crashed or been closed)."""
        return self._api is not None

    @property
    def api(self) -> Any:
        """The raw libsumo/traci module for world components (traffic, scenarios)."""
        if self._api is None:
            raise SimulationError("the SUMO simulation is not running; call reset() first")
        return self._api

    def _define_vehicle_types(self) -> None:
        api = self._api
        for spec in VEHICLE_TYPES:
            api.vehicletype.copy("DEFAULT_VEHTYPE", spec.name)
            api.vehicletype.setVehicleClass(spec.name, spec.vclass)
            api.vehicletype.setShapeClass(
                spec.name, spec.vclass if spec.vclass != "passenger" else "passenger"
            )
            api.vehicletype.setLength(spec.name, spec.length)
            api.vehicletype.setWidth(spec.name, spec.width)
            api.vehicletype.setHeight(spec.name, spec.height)
            api.vehicletype.setMaxSpeed(spec.name, spec.max_speed)
            api.vehicletype.setMinGap(spec.name, 2.0)
        api.vehicletype.copy("DEFAULT_VEHTYPE", EGO_TYPE)

    # ------------------------------------------------------------------------------- the ego
    def add_ego(self, edge_id: str, length: float, width: float, height: float) -> None:
        """Insert the ego's SUMO twin (moved by :meth:`move_ego`, never driven by SUMO)."""
        api = self.api
        api.vehicletype.setLength(EGO_TYPE, length)
        api.vehicletype.setWidth(EGO_TYPE, width)
        api.vehicletype.setHeight(EGO_TYPE, height)
        api.vehicletype.copy(EGO_TYPE, SHADOW_TYPE)
        api.route.add("ego_route", [edge_id])
        api.vehicle.add(EGO_ID, "ego_route", typeID=EGO_TYPE, depart="now")
        api.vehicle.setSpeedMode(EGO_ID, 0)
        api.vehicle.subscribeContext(
            EGO_ID, _CMD_GET_VEHICLE_VARIABLE, self.context_radius,
            [_VAR_POSITION, _VAR_ANGLE, _VAR_SPEED, _VAR_TYPE],
        )  # fmt: skip
        api.vehicle.subscribeContext(
            EGO_ID,
            _CMD_GET_PERSON_VARIABLE,
            self.context_radius,
            [_VAR_POSITION, _VAR_ANGLE, _VAR_SPEED],
        )
        self._ego_length = length

    @property
    def shadow_type(self) -> str:
        """The vehicle type of the ego's shadows (the ego's dimensions)."""
        return SHADOW_TYPE

    def move_ego(self, x: float, y: float, yaw: float) -> None:
        """Place the ego's twin with its bounding-box centre at (x, y) m and heading ``yaw`` rad."""
        half = 0.5 * self._ego_length
        front_x = x + half * math.cos(yaw)
        front_y = y + half * math.sin(yaw)
        try:
            # keepRoute=2: anywhere, mapped to the nearest lane so SUMO traffic reacts to it.
            self._api.vehicle.moveToXY(EGO_ID, "", 0, front_x, front_y, yaw_to_sumo_angle(yaw), 2)
        except Exception as error:
            raise SimulationError(
                f"SUMO could not move the ego to ({x:.1f}, {y:.1f}): {error}"
            ) from error

    def place_vehicle(self, vehicle_id: str, x: float, y: float, yaw: float) -> None:
        """Move a (scripted) vehicle so its bounding-box centre is at (x, y) m with heading ``yaw``."""
        api = self.api
        length = self._dims(api.vehicle.getTypeID(vehicle_id), False)[0]
        front_x = x + 0.5 * length * math.cos(yaw)
        front_y = y + 0.5 * length * math.sin(yaw)
        api.vehicle.moveToXY(vehicle_id, "", 0, front_x, front_y, yaw_to_sumo_angle(yaw), 2)

    def place_front(
        self, vehicle_id: str, edge_id: str, lane_index: int, x: float, y: float, yaw: float
    ) -> None:
        """Move a vehicle's front bumper to (x, y) m heading ``yaw``, on the hinted lane."""
        try:
            self.api.vehicle.moveToXY(
                vehicle_id, edge_id, lane_index, x, y, yaw_to_sumo_angle(yaw), 2
            )
        except Exception as error:
            raise SimulationError(f"SUMO could not move {vehicle_id}: {error}") from error

    def hold_vehicle(self, vehicle_id: str) -> None:
        """Stop a SUMO-driven vehicle at once and keep it standing (it was hit: a rigid body
        does not drive on through the ego) until :meth:`release_vehicle`."""
        api = self.api
        if vehicle_id not in self._held:
            self._held[vehicle_id] = api.vehicle.getSpeedMode(vehicle_id)
            api.vehicle.setSpeedMode(vehicle_id, 0)  # no deceleration bound: stop this step
        api.vehicle.setSpeed(vehicle_id, 0.0)

    def release_vehicle(self, vehicle_id: str) -> None:
        """Give a held vehicle back to SUMO's driver model (no-op if it has left)."""
        mode = self._held.pop(vehicle_id, None)
        api = self.api
        if mode is None or vehicle_id not in api.vehicle.getIDList():
            return
        api.vehicle.setSpeedMode(vehicle_id, int(mode))
        api.vehicle.setSpeed(vehicle_id, -1.0)

    def hold_person(self, person_id: str) -> None:
        """Stop a SUMO pedestrian where it stands (it was hit) until :meth:`release_person`."""
        api = self.api
        if person_id not in self._held:
            self._held[person_id] = api.person.getMaxSpeed(person_id)
            api.person.setSpeed(person_id, 0.0)

    def release_person(self, person_id: str) -> None:
        """Let a held pedestrian walk on at its own speed (no-op if it has left)."""
        speed = self._held.pop(person_id, None)
        if speed is not None and person_id in self.api.person.getIDList():
            self.api.person.setSpeed(person_id, speed)

    def place_person(self, person_id: str, x: float, y: float, yaw: float) -> None:
        """Move a (scripted) pedestrian to (x, y) m facing ``yaw``, anywhere (keepRoute=2)."""
        self.api.person.moveToXY(person_id, "", x, y, yaw_to_sumo_angle(yaw), 2)

    # ------------------------------------------------------------------------------- stepping
    def step(self) -> None:
        """Advance SUMO by one step."""
        try:
            self._api.simulationStep()
        except Exception as error:
            raise SimulationError(f"SUMO failed at t={self.time:.2f} s: {error}") from error
        self.time += self.step_length
        self._stepped = True

    def _dims(self, type_id: str, is_person: bool) -> tuple[float, float, float, int]:
        dims = self._type_dims.get(type_id)
        if dims is None:
            if is_person:
                dims = (PEDESTRIAN_LENGTH, PEDESTRIAN_WIDTH, PEDESTRIAN_HEIGHT, KIND_PEDESTRIAN)
            else:
                api = self._api
                vclass = api.vehicletype.getVehicleClass(type_id)
                kind = KIND_BICYCLE if vclass == "bicycle" else KIND_VEHICLE
                dims = (
                    api.vehicletype.getLength(type_id),
                    api.vehicletype.getWidth(type_id),
                    api.vehicletype.getHeight(type_id),
                    kind,
                )
            self._type_dims[type_id] = dims
        return dims

    def nearby_actors(self) -> ActorSnapshot:
        """Vehicles and pedestrians within ``context_radius`` of the ego (the ego excluded)."""
        if not self._stepped:
            # Before the first step libsumo still holds the previous simulation's results.
            return ActorSnapshot.empty()
        try:
            results = self._api.vehicle.getContextSubscriptionResults(EGO_ID)
        except Exception as error:
            raise SimulationError(f"SUMO lost the ego's context subscription: {error}") from error
        if not results:
            return ActorSnapshot.empty()
        ids: list[str] = []
        types: list[str] = []
        rows: list[tuple[float, ...]] = []
        for actor_id, values in results.items():
            if actor_id == EGO_ID or actor_id.startswith(HIDDEN_PREFIX):
                continue
            type_id = values.get(_VAR_TYPE)
            is_person = type_id is None
            if is_person:
                type_id = "pedestrian"
            length, width, height, kind = self._dims(type_id, is_person)
            fx, fy = values[_VAR_POSITION]
            yaw = math.radians(90.0 - values[_VAR_ANGLE])
            half = 0.5 * length
            rows.append(
                (fx - half * math.cos(yaw), fy - half * math.sin(yaw), yaw, half, 0.5 * width,
                 values[_VAR_SPEED], height, kind)
            )  # fmt: skip
            ids.append(actor_id)
            types.append(type_id)
        if not rows:
            return ActorSnapshot.empty()
        table = np.asarray(rows, dtype=np.float64)
        return ActorSnapshot(
            ids=ids,
            types=types,
            kinds=table[:, 7].astype(np.int8),
            boxes=table[:, :5],
            speeds=table[:, 5],
            heights=table[:, 6],
        )

    def traffic_light_state(self, tls_id: str) -> str:
        """The SUMO signal string of a traffic light (one char per link: r, y, g, G, ...)."""
        return self._api.trafficlight.getRedYellowGreenState(tls_id)

    def traffic_light_switch_in(self, tls_id: str) -> float:
        """Seconds until a traffic light's next phase switch (SUMO's ``getNextSwitch``)."""
        return self._api.trafficlight.getNextSwitch(tls_id) - self._api.simulation.getTime()

    def vehicle_count(self) -> int:
        """Number of vehicles in the simulation, the ego included."""
        return self._api.vehicle.getIDCount()

    def person_count(self) -> int:
        """Number of pedestrians in the simulation."""
        return self._api.person.getIDCount()
