"""Seeded background traffic: SUMO vehicles on the roads and pedestrians on sidewalks/crossings.

The population is kept constant and nobody vanishes in view of the ego: SUMO's teleports are off
(see simulation.py), a vehicle nearing the end of its route is given a new destination before it
arrives, a pedestrian gets a new walk before its last one ends, and only jams far from the ego
(where no sensor sees them) are cleared by moving the stuck vehicle elsewhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cogtf_bench.configuration import ConfigError
from cogtf_bench.geometry import polyline_resample
from cogtf_bench.world.actors import VEHICLE_TYPES
from cogtf_bench.world.road_network import RoadNetwork
from cogtf_bench.world.simulation import SumoSimulation


@dataclass(frozen=True)
class TrafficConfig:
    """Background traffic. Counts of actors; distances in m; times in s.

    vehicles / pedestrians: population kept in the town (CARLA used 120 vehicles in Town05).
    spawn_clearance: no actor is spawned closer than this to the ego's start.
    jam_timeout: a vehicle waiting longer than this far from the ego is moved elsewhere.
    jam_clearance: "far from the ego" for that purpose.
    maintenance_period: how often destinations and jams are checked.
    """

    vehicles: int | None = None
    pedestrians: int | None = None
    spawn_clearance: float = 25.0
    jam_timeout: float = 60.0
    jam_clearance: float = 120.0
    maintenance_period: float = 1.0

    def validate(self) -> None:
        if (self.vehicles or 0) < 0 or (self.pedestrians or 0) < 0:
            raise ConfigError("traffic.vehicles and traffic.pedestrians must be >= 0")
        if self.maintenance_period <= 0:
            raise ConfigError("traffic.maintenance_period must be positive")


class BackgroundTraffic:
    """Spawns and maintains the background population of one episode."""

    def __init__(
        self,
        sim: SumoSimulation,
        network: RoadNetwork,
        config: TrafficConfig,
        rng: np.random.Generator,
    ) -> None:
        self.sim = sim
        self.network = network
        if config.vehicles is None or config.pedestrians is None:
            raise ValueError(
                "BackgroundTraffic needs resolved counts; the env fills them from the town"
            )
        self.config = config
        self.rng = rng
        self._edges = sorted(network.drivable_edges)
        # Edges with a sidewalk: where pedestrians start and end their walks.
        self._walk_edges = sorted({lane.edge_id for lane in network.sidewalk_lanes})
        weights = np.array([t.weight for t in VEHICLE_TYPES])
        self._type_cdf = np.cumsum(weights / weights.sum())
        self._next_vehicle = 0
        self._next_person = 0
        self._next_check = 0.0

    # ---------------------------------------------------------------------------- spawning
    def _random_vehicle_type(self) -> str:
        return VEHICLE_TYPES[int(np.searchsorted(self._type_cdf, self.rng.random()))].name

    def _random_route(self, vclass: str, attempts: int = 8) -> list[str] | None:
        api = self.sim.api
        for _ in range(attempts):
            origin, destination = self.rng.choice(len(self._edges), size=2, replace=False)
            route = api.simulation.findRoute(
                self._edges[origin], self._edges[destination], vType=vclass
            )
            if len(route.edges) >= 2:
                return list(route.edges)
        return None

    def _spawn_vehicle(self, avoid_xy: tuple[float, float] | None) -> bool:
        api = self.sim.api
        type_name = self._random_vehicle_type()
        edges = self._random_route(type_name)
        if edges is None:
            return False
        if avoid_xy is not None and self._edge_near(edges[0], avoid_xy):
            return False
        vid = f"veh{self._next_vehicle}"
        self._next_vehicle += 1
        api.route.add(f"route_{vid}", edges)
        api.vehicle.add(vid, f"route_{vid}", typeID=type_name, departPos="random_free",
                        departLane="best", departSpeed="avg")  # fmt: skip
        return True

    def _edge_near(self, edge_id: str, xy: tuple[float, float]) -> bool:
        # Every metre of the edge, not only its vertices: a straight 98 m edge has two, 38 and 59 m
        # from an ego standing between them (Town05 Short 25, seed 1: a truck spawned on its tail).
        shape = polyline_resample(
            np.asarray(self.network.sumo_net.getEdge(edge_id).getShape()), 1.0
        )
        distances = np.hypot(shape[:, 0] - xy[0], shape[:, 1] - xy[1])
        return bool(distances.min() < self.config.spawn_clearance)

    def _walk(self, person_id: str, origin: str) -> bool:
        api = self.sim.api
        for _ in range(6):
            destination = self._walk_edges[int(self.rng.integers(len(self._walk_edges)))]
            if destination == origin:
                continue
            stages = api.simulation.findIntermodalRoute(origin, destination, modes="")
            if stages and all(len(stage.edges) > 0 for stage in stages):
                for stage in stages:
                    api.person.appendStage(person_id, stage)
                return True
        return False

    def _spawn_person(self, avoid_xy: tuple[float, float] | None) -> bool:
        api = self.sim.api
        origin = self._walk_edges[int(self.rng.integers(len(self._walk_edges)))]
        if avoid_xy is not None and self._edge_near(origin, avoid_xy):
            return False
        pid = f"ped{self._next_person}"
        length = self.network.sumo_net.getEdge(origin).getLength()
        api.person.add(pid, origin, float(self.rng.uniform(0.0, length)))
        if not self._walk(pid, origin):
            api.person.remove(pid)
            return False
        api.person.setSpeed(pid, float(self.rng.uniform(1.0, 1.6)))
        self._next_person += 1
        return True

    def populate(self, ego_xy: tuple[float, float]) -> None:
        """Spawn the whole population (vehicles insert over the next steps where there is room)."""
        cfg = self.config
        spawned = attempts = 0
        while spawned < cfg.vehicles and attempts < cfg.vehicles * 4 and self._edges:
            attempts += 1
            spawned += self._spawn_vehicle(ego_xy)
        spawned = attempts = 0
        while spawned < cfg.pedestrians and attempts < cfg.pedestrians * 4 and self._walk_edges:
            attempts += 1
            spawned += self._spawn_person(ego_xy)

    # ---------------------------------------------------------------------------- upkeep
    def maintain(self, ego_xy: tuple[float, float]) -> None:
        """Called every step; does its work once per ``maintenance_period`` of simulated time."""
        if self.sim.time < self._next_check:
            return
        self._next_check = self.sim.time + self.config.maintenance_period
        api = self.sim.api
        for vid in api.vehicle.getIDList():
            if not vid.startswith("veh"):
                continue  # the ego and scenario actors are not background traffic
            route = api.vehicle.getRoute(vid)
            if api.vehicle.getRouteIndex(vid) >= len(route) - 2:
                self._extend_route(vid, route[-1])
            if api.vehicle.getAccumulatedWaitingTime(vid) > self.config.jam_timeout:
                x, y = api.vehicle.getPosition(vid)
                if math.hypot(x - ego_xy[0], y - ego_xy[1]) > self.config.jam_clearance:
                    api.vehicle.remove(vid)
                    self._spawn_vehicle(ego_xy)
        for pid in api.person.getIDList():
            if not pid.startswith("ped"):
                continue
            if api.person.getRemainingStages(pid) <= 1:
                edge = api.person.getRoadID(pid)
                if edge.startswith(":"):
                    continue  # on a crossing or walking area; extend once back on an edge
                final_edge = api.person.getEdges(pid)[-1]
                self._walk(pid, final_edge)
        missing = self.config.pedestrians - sum(
            1 for p in api.person.getIDList() if p.startswith("ped")
        )
        for _ in range(max(0, missing)):
            self._spawn_person(ego_xy)

    def _extend_route(self, vid: str, last_edge: str) -> None:
        api = self.sim.api
        type_name = api.vehicle.getTypeID(vid)
        for _ in range(6):
            destination = self._edges[int(self.rng.integers(len(self._edges)))]
            if destination == last_edge:
                continue
            tail = api.simulation.findRoute(last_edge, destination, vType=type_name)
            if len(tail.edges) >= 2:
                api.vehicle.changeTarget(vid, destination)
                return
