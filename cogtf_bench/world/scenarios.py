"""Leaderboard 1.0 scenarios played out in SUMO when the ego reaches their trigger.

Definitions come from ``routes/<route_set>_scenarios.json`` (schema: docs/routes_format.md). A
scenario starts when the ego's route progress passes its ``trigger_index`` on the dense route:

- S1 control loss: Gaussian noise on the ego's steering for ``duration_s``.
- S3 a pedestrian crossing from behind a parked vehicle, S4 a pedestrian or cyclist crossing after
  a turn: scripted actors, moved along their path every step with ``moveToXY`` so that SUMO
  traffic and the sensors see them like any other actor.
- S7 a vehicle running its red light, S8 oncoming traffic at an unprotected left turn, S9 crossing
  traffic at a right turn, S10 crossing traffic at an unsignalised junction: SUMO vehicles inserted
  on the given edges (S7's ignoring its signal).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cogtf_bench.world.actors import KIND_STATIC, ActorSnapshot
from cogtf_bench.world.road_network import RoadNetwork
from cogtf_bench.world.simulation import HIDDEN_PREFIX, SumoSimulation

# SUMO speed mode 7 + 32: keep safe gaps and physical limits but ignore right of way and red
# lights, also inside the junction (without bit 32 an S7 runner turning into the ego's exit
# yielded there to the ego behind it, which waited for it: Town05 Short 24 timed out).
SPEED_MODE_IGNORE_SIGNALS = 39


class ScenarioFileError(ValueError):
    """A scenario file is malformed; the message names the file and the entry."""


@dataclass(frozen=True)
class ScenarioDefinition:
    """One scenario on one route: type, the dense-route index that triggers it, its parameters."""

    type: str
    trigger_index: int
    trigger: tuple[float, float]
    params: dict[str, Any] = field(default_factory=dict)


def scenario_definitions(
    raw: Mapping[str, list[dict[str, Any]]], where: str = "scenarios"
) -> dict[str, list[ScenarioDefinition]]:
    """Typed scenario definitions per route id, from the entries of a route set's scenario file
    as :func:`cogtf_bench.planning.route_files.load_scenarios` reads them (reading and format
    checks are that function's; the world layer does not read route files). ``where`` names the
    route set in errors.
    """
    result: dict[str, list[ScenarioDefinition]] = {}
    for route_id, entries in raw.items():
        parsed = []
        for i, entry in enumerate(entries):
            try:
                parsed.append(
                    ScenarioDefinition(
                        type=entry["type"],
                        trigger_index=int(entry["trigger_index"]),
                        trigger=(float(entry["trigger"][0]), float(entry["trigger"][1])),
                        params=dict(entry.get("params", {})),
                    )
                )
            except (KeyError, TypeError, ValueError, IndexError) as error:
                raise ScenarioFileError(
                    f"scenarios of {where}: route {route_id} scenario {i} is malformed ({error!r})"
                ) from error
        result[str(route_id)] = sorted(parsed, key=lambda d: d.trigger_index)
    return result


@dataclass
class _ScriptedActor:
    """An actor moved by us along a polyline at constant speed (pedestrians, cyclists, parked cars)."""

    actor_id: str
    is_person: bool
    path: np.ndarray  # (M, 2) world points
    speed: float
    start_time: float
    cumulative: np.ndarray = field(init=False)
    paused: bool = False  # hit by the ego: stands still (its script's clock stops)

    def __post_init__(self) -> None:
        steps = np.hypot(*np.diff(self.path, axis=0).T) if len(self.path) > 1 else np.zeros(0)
        self.cumulative = np.concatenate([[0.0], np.cumsum(steps)])

    def pose(self, time: float) -> tuple[float, float, float] | None:
        """Position and yaw at ``time``; None once it has walked off the end of its path."""
        travelled = max(0.0, time - self.start_time) * self.speed
        total = self.cumulative[-1]
        if len(self.path) == 1 or self.speed == 0.0:
            p = self.path[0]
            yaw = float(self.path_yaw(0))
            return float(p[0]), float(p[1]), yaw
        if travelled > total:
            return None
        i = int(np.searchsorted(self.cumulative, travelled, side="right") - 1)
        i = min(i, len(self.path) - 2)
        t = (travelled - self.cumulative[i]) / max(
            self.cumulative[i + 1] - self.cumulative[i], 1e-9
        )
        p = self.path[i] + t * (self.path[i + 1] - self.path[i])
        return float(p[0]), float(p[1]), float(self.path_yaw(i))

    def path_yaw(self, i: int) -> float:
        if len(self.path) < 2:
            return 0.0
        d = self.path[min(i + 1, len(self.path) - 1)] - self.path[min(i, len(self.path) - 2)]
        return math.atan2(d[1], d[0])


class ScenarioPlayer:
    """Triggers and plays the scenarios of one route; call :meth:`step` once per simulation step."""

    def __init__(
        self,
        sim: SumoSimulation,
        definitions: list[ScenarioDefinition],
        rng: np.random.Generator,
        network: RoadNetwork | None = None,
        sidewalk_edge: str | None = None,
    ) -> None:
        self.sim = sim
        self.network = network
        self.pending = list(definitions)
        self.rng = rng
        self.active: list[str] = []
        self.started: list[ScenarioDefinition] = []
        self.failed: list[str] = []  # scenarios SUMO could not set up, with its reason
        self._scripted: list[_ScriptedActor] = []
        # Parked scenario cars are props (not SUMO vehicles): rows of an ActorSnapshot.
        self._props: list[tuple[str, tuple[float, ...]]] = []
        self._steer_noise_until = -1.0
        self._steer_noise_std = 0.0
        self._count = 0
        self._sidewalk_edge = sidewalk_edge

    def steer_noise(self) -> float:
        """Extra steering (S1 control loss) to add to the agent's command this step."""
        if self.sim.time <= self._steer_noise_until:
            return float(self.rng.normal(0.0, self._steer_noise_std))
        return 0.0

    def step(self, progress_index: int) -> list[ScenarioDefinition]:
        """Start scenarios whose trigger was passed, move scripted actors; returns those started."""
        started = []
        while self.pending and self.pending[0].trigger_index <= progress_index:
            definition = self.pending.pop(0)
            try:
                self._start(definition)
            except Exception as error:  # SUMO refused an actor (e.g. no room): skip, keep driving
                if not self.sim.running:
                    raise
                self.failed.append(
                    f"{definition.type} at index {definition.trigger_index}: {error}"
                )
                continue
            started.append(definition)
            self.started.append(definition)
        if self._scripted:
            self._move_scripted()
        return started

    # ------------------------------------------------------------------------------ internals
    def _new_id(self, prefix: str) -> str:
        self._count += 1
        return f"scenario_{prefix}{self._count}"

    def _start(self, definition: ScenarioDefinition) -> None:
        params = definition.params
        kind = definition.type
        if kind == "S1":
            self._steer_noise_until = self.sim.time + float(params.get("duration_s", 1.5))
            self._steer_noise_std = float(params.get("steer_noise_std", 0.15))
        elif kind == "S3":
            parked = params["parked_vehicle"]
            self._add_parked(parked)
            self._add_scripted(True, params["walker_path"], float(params.get("walker_speed", 1.8)),
                               float(params.get("start_delay_s", 0.0)))  # fmt: skip
        elif kind == "S4":
            is_person = params.get("actor", "pedestrian") == "pedestrian"
            self._add_scripted(is_person, params["path"], float(params.get("speed", 2.0)),
                               float(params.get("start_delay_s", 0.0)))  # fmt: skip
        else:  # S7, S8, S9, S10: SUMO-driven vehicles
            for vehicle in params.get("vehicles", []):
                self._add_vehicle(vehicle)

    def _add_vehicle(self, vehicle: dict[str, Any]) -> None:
        api = self.sim.api
        vid = self._new_id("veh")
        api.route.add(f"route_{vid}", list(vehicle["edges"]))
        api.vehicle.add(vid, f"route_{vid}", typeID=vehicle.get("type", "car_sedan"),
                        departLane=str(vehicle.get("lane", "best")),
                        departPos=str(float(vehicle.get("depart_pos", 0.0))),
                        departSpeed=str(float(vehicle.get("speed", 8.0))))  # fmt: skip
        if vehicle.get("ignore_red_light", False):
            api.vehicle.setSpeedMode(vid, SPEED_MODE_IGNORE_SIGNALS)
            api.vehicle.setSpeed(vid, float(vehicle.get("speed", 8.0)))
        self.active.append(vid)

    def _add_parked(self, parked: dict[str, Any]) -> None:
        """A parked car as a static prop (``KIND_STATIC``: hitting it is a layout collision, as
        CARLA's S3 blocker is a static prop, ``static.prop.vendingmachine``). SUMO does not get a moved vehicle for it: a
        remote-controlled vehicle on the same lane as the (remote-controlled) ego corrupts
        SUMO's vehicle order on that lane, and followers then stop seeing the ego. Where the car
        stands on a lane, a SUMO vehicle halted at that spot keeps traffic from driving through
        it; that one is hidden from the sensors and criteria (the prop stands for it)."""
        x, y, yaw = float(parked["x"]), float(parked["y"]), float(parked["yaw"])
        length, width = float(parked.get("length", 4.6)), float(parked.get("width", 1.9))
        prop_id = self._new_id("parked")
        row = (x, y, yaw, 0.5 * length, 0.5 * width, 0.0, 1.5, KIND_STATIC)
        self._props.append((prop_id, row))
        self.active.append(prop_id)
        if self.network is None:
            return
        lane_index = self.network.lane_at(x, y)
        if lane_index < 0:
            return  # on the verge: traffic passes it anyway
        lane = self.network.lanes[lane_index]
        api = self.sim.api
        _, position, _ = self.network.nearest_lane(x, y, yaw)
        stop_pos = min(max(position + 0.5 * length, length), lane.length - 0.1)
        blocker = f"{HIDDEN_PREFIX}{prop_id}"
        api.route.add(f"route_{blocker}", [lane.edge_id])
        api.vehicle.add(blocker, f"route_{blocker}", typeID="car_sedan", departLane=str(lane.lane_index),
                        departPos=str(stop_pos - 0.1), departSpeed="0")  # fmt: skip
        api.vehicle.setStop(blocker, lane.edge_id, stop_pos, lane.lane_index, duration=1.0e6)

    def props(self) -> ActorSnapshot:
        """The scenario's static props (parked cars) as actors, world frame."""
        if not self._props:
            return ActorSnapshot.empty()
        table = np.asarray([row for _, row in self._props], dtype=np.float64)
        return ActorSnapshot(
            ids=[prop_id for prop_id, _ in self._props],
            types=["car_sedan"] * len(self._props),
            kinds=table[:, 7].astype(np.int8),
            boxes=table[:, :5],
            speeds=np.zeros(len(table)),
            heights=table[:, 6],
        )

    def _add_scripted(self, is_person: bool, path: list, speed: float, delay: float) -> None:
        api = self.sim.api
        points = np.asarray(path, dtype=np.float64).reshape(-1, 2)
        actor_id = self._new_id("walker" if is_person else "bike")
        x, y = points[0]
        if is_person:
            edge = self._sidewalk_edge or api.simulation.convertRoad(x, y, True, "pedestrian")[0]
            api.person.add(actor_id, edge, 0.0)
            api.person.appendWaitingStage(actor_id, 10_000.0)
        else:
            edge = api.simulation.convertRoad(x, y, False, "bicycle")[0]
            api.route.add(f"route_{actor_id}", [edge])
            api.vehicle.add(actor_id, f"route_{actor_id}", typeID="bicycle", departSpeed="0")
            api.vehicle.setSpeedMode(actor_id, 0)
        self._scripted.append(
            _ScriptedActor(actor_id, is_person, points, speed, self.sim.time + delay)
        )
        self.active.append(actor_id)

    def is_prop(self, actor_id: str) -> bool:
        """Whether ``actor_id`` is a static prop of this player (not a SUMO actor)."""
        return any(prop_id == actor_id for prop_id, _ in self._props)

    def set_paused(self, actor_id: str, paused: bool) -> bool:
        """Stop (or restart) a scripted actor where it is; False if it is not scripted."""
        for actor in self._scripted:
            if actor.actor_id == actor_id:
                actor.paused = paused
                return True
        return False

    def _move_scripted(self) -> None:
        remaining = []
        for actor in self._scripted:
            if actor.paused:  # its clock stops: it resumes from here when released
                actor.start_time += self.sim.step_length
            pose = actor.pose(self.sim.time)
            if pose is None:  # finished its crossing: leave it standing at the far end
                pose = (
                    float(actor.path[-1][0]),
                    float(actor.path[-1][1]),
                    actor.path_yaw(len(actor.path) - 2),
                )
                actor.speed = 0.0
                actor.path = actor.path[-1:]
                actor.cumulative = np.zeros(1)
            x, y, yaw = pose
            if actor.is_person:
                self.sim.place_person(actor.actor_id, x, y, yaw)
            else:
                self.sim.place_vehicle(actor.actor_id, x, y, yaw)
            remaining.append(actor)
        self._scripted = remaining
