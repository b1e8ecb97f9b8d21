"""Right of way at highway-env's roundabout: entering vehicles yield to the ring.

highway-env's roundabout has no regulation, and its IDM vehicles look for their leader on their
current lane segment only; the ring is cut into eight segments of 15-20 m, so a car just past a
segment boundary (the ego included) is invisible to the one behind it. Traced on the expert's
runs (docs/benchmarks.md, "Transfer track, roundabout yielding"), that gave rear-end collisions
on the ring and at the entries, and entering cars that drove into the ring whoever came.
highway-env's ``RegulatedRoad`` (lane priorities) does not fit a roundabout: vehicles of equal
priority (two on the ring) resolve a predicted conflict by stopping the one behind, a yielding
vehicle gets target speed 0, which IDM reaches by driving backwards into its follower, and the
wrecks stand for ever, so the ring locked up.

:class:`RoundaboutRules` adds three rules to highway-env's own IDM/MOBIL decisions, each as a
bound on the acceleration a vehicle chose (the smallest wins), applied after ``road.act()``:

- **leader along the path**: a vehicle follows (IDM) the nearest vehicle whose centre lies
  within half a lane of its path ahead, along its route across lane segments;
- **yield at the entry**: a vehicle approaching the ring stops at its entry's yield line (IDM
  towards a standing obstacle there) while a vehicle on the ring, the ego included, is in the
  merge zone or would reach it within ``gap_time`` s; once past the line, or unable to stop
  before it, it goes. Ring vehicles never yield to entering ones (they only follow what is in
  their path, as any driver brakes for a car in front of it);
- **no reversing**: no vehicle's speed is driven below 0;
- **no lane changes** (MOBIL off): a car keeps the ring lane it entered on (highway-env's MOBIL
  overtook a slow car on the inner lane and cut back across the outer one to its exit).

Frames: highway-env's (x east, y south), metres, seconds.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from highway_env.vehicle.behavior import IDMVehicle

from cogtf_bench.highway.routes import RING_NODES, ROUNDABOUT_ARMS

GAP_TIME = 4.0  # s: the critical gap of an entering driver (a usual single-lane roundabout value)
MIN_GAP = 8.0  # m: a ring vehicle closer than this to the merge zone always blocks it
YIELD_STATION = 12.0  # m along the sine entry lane: the yield line (the front bumper stops here)
OVERRUN = 2.5  # m past the line a yielding vehicle may still stand, clear of the ring
ZONE_UPSTREAM = 3.0  # m of ring before the end of the entry lane where the merge zone begins
ZONE_DOWNSTREAM = 8.0  # m of ring after the ring node of the entry where it ends
EGO_DECELERATION = 4.0  # m/s²: firm braking the ego can still yield with
PATH_LOOKAHEAD = 40.0  # m of path searched for a leader
PATH_HALF_WIDTH = 2.0  # m: a vehicle whose centre is this close to the path is in it
SAMPLE = 1.0  # m between path samples


class _Entry:
    """One entry: its lanes, its yield line and its merge zone on the ring (arc coordinates)."""

    def __init__(self, network: Any, arm: str) -> None:
        e = arm[0]
        self.node = f"{e}e"
        self.approach = (f"{e}er", f"{e}es")
        self.sine = (f"{e}es", f"{e}e")
        sine = network.get_lane((*self.sine, 0))
        self.sine_length = float(sine.length)
        end = sine.position(sine.length, 0.0)
        ring_start = network.get_lane((self.node, _next_ring_node(network, self.node), 1))
        node = ring_start.position(0.0, 0.0)
        radius = float(np.hypot(*node))
        # Arc coordinate u = -atan2(y, x): it grows in the driving direction on the ring.
        self.zone_in = -math.atan2(end[1], end[0]) - ZONE_UPSTREAM / radius
        self.zone_out = -math.atan2(node[1], node[0]) + ZONE_DOWNSTREAM / radius


def _next_ring_node(network: Any, node: str) -> str:
    return next(b for b in network.graph[node] if b in RING_NODES)


def _arc(position: np.ndarray) -> float:
    return -math.atan2(float(position[1]), float(position[0]))


class RoundaboutRules:
    """The rules of the module docstring for one road network (built once per network)."""

    def __init__(self, network: Any) -> None:
        self.network = network
        self.entries = {f"{arm[0]}e": _Entry(network, arm) for arm in ROUNDABOUT_ARMS}
        self._by_sine = {entry.sine: entry for entry in self.entries.values()}
        self._samples: dict[tuple[str, str, int], np.ndarray] = {}

    # ------------------------------------------------------------------------- public
    def regulate(self, vehicles: list[Any], dt: float) -> None:
        """Bound the acceleration each background IDM vehicle chose in ``road.act()`` for the
        next step of ``dt`` s (call between ``road.act()`` and ``road.step(dt)``)."""
        centres = np.array([v.position for v in vehicles]) if vehicles else np.zeros((0, 2))
        # Who has the right of way: vehicles on the ring and those already merging into it
        # (past their yield line: at 12 m/s one reaches the next entry in about 3 s).
        ring = [v for v in vehicles if _on_ring(v) or self._merging(v)]
        for i, vehicle in enumerate(vehicles):
            if not isinstance(vehicle, IDMVehicle) or vehicle.crashed:
                continue
            action = getattr(vehicle, "action", None)
            if not action or "acceleration" not in action:
                continue
            # No lane changes on the ring: MOBIL overtook the slow ego on the inner lane and cut
            # back across it to its exit (north_third_exit, traced).
            vehicle.enable_lane_change = False
            path, stations, lanes = self.path(vehicle)
            bounds = [float(action["acceleration"])]
            leader = _leader(vehicles, centres, i, path, stations)
            if leader is not None:
                bounds.append(_idm(vehicle, leader[1], leader[0]))
            to_line = self._yield_distance(vehicle, lanes)
            if to_line is not None and self._must_yield(vehicle, to_line, ring):
                bounds.append(_hold(vehicle, to_line))
            # No reversing: highway-env lets IDM drive a car close to its leader backwards.
            action["acceleration"] = max(min(bounds), -max(float(vehicle.speed), 0.0) / dt)

    def ego_yield(self, ego: Any, vehicles: list[Any]) -> tuple[float, Any] | None:
        """The ego's own duty at its entry, by the rule the traffic follows: (metres from its
        front bumper to the yield line, the blocking ring vehicle) while it must wait, None
        when it may go (no entry ahead, a clear gap, past the line or too late to stop; once it
        has gone it is not held again)."""
        if getattr(ego, "_cogtf_committed", False) or not ego.lane_index:
            return None
        lane = self.network.get_lane(ego.lane_index)
        s0 = float(lane.local_coordinates(ego.position)[0])
        if ego.lane_index[:2] in self._by_sine:
            lanes = [(ego.lane_index, -s0)]
        else:
            entry = next((e for e in self.entries.values() if e.approach == ego.lane_index[:2]),
                         None)  # fmt: skip
            if entry is None:
                return None
            lanes = [((*entry.sine, 0), float(lane.length) - s0)]
        to_line = self._yield_distance(ego, lanes)
        if to_line is None:
            return None
        for other in vehicles:
            priority = _on_ring(other) or self._merging(other)
            if other is ego or not priority or not _blocks(ego._cogtf_entry, other):
                continue
            speed = max(float(ego.speed), 0.0)
            if to_line + OVERRUN < speed * speed / (2.0 * EGO_DECELERATION):
                ego._cogtf_committed = True  # too late to stop: finish the entry
                return None
            return to_line, other
        return None

    def path(self, vehicle: Any) -> tuple[np.ndarray, np.ndarray, list[tuple[Any, float]]]:
        """The vehicle's path ahead: points (N, 2), their stations (m from its centre, along the
        path) and the lanes it crosses with the station where each begins."""
        index = vehicle.target_lane_index
        lane = self.network.get_lane(index)
        s0 = float(lane.local_coordinates(vehicle.position)[0])
        remaining = list(getattr(vehicle, "route", None) or [])
        if remaining and remaining[0][:2] == index[:2]:
            remaining.pop(0)
        points, stations, lanes = [], [], []
        offset = -s0
        while True:
            samples = self._lane_samples(index)
            s = np.arange(len(samples)) * SAMPLE + offset
            keep = (s >= 0.0) & (s <= PATH_LOOKAHEAD)
            points.append(samples[keep])
            stations.append(s[keep])
            lanes.append((index, offset))
            offset += float(self.network.get_lane(index).length)
            if offset > PATH_LOOKAHEAD:
                break
            index = self._next(index, remaining)
            if index is None:
                break
        return np.concatenate(points), np.concatenate(stations), lanes

    # ------------------------------------------------------------------------- internals
    def _lane_samples(self, index: tuple[str, str, int]) -> np.ndarray:
        samples = self._samples.get(index)
        if samples is None:
            lane = self.network.get_lane(index)
            stations = np.arange(0.0, float(lane.length) + 1e-9, SAMPLE)
            samples = np.array([lane.position(float(s), 0.0) for s in stations])
            self._samples[index] = samples
        return samples

    def _next(self, index: tuple[str, str, int], remaining: list) -> tuple[str, str, int] | None:
        """The lane after ``index``: the route's next road (highway-env's lane choice), else the
        only road leaving its end node."""
        _from, _to, _id = index
        if remaining and remaining[0][0] == _to:
            next_to = remaining.pop(0)[1]
        else:
            successors = list(self.network.graph.get(_to, {}))
            if len(successors) != 1:
                return None
            next_to = successors[0]
        end = self.network.get_lane(index).position(self.network.get_lane(index).length, 0.0)
        next_id, _ = self.network.next_lane_given_next_road(_from, _to, _id, next_to, None, end)
        return _to, next_to, next_id

    def _yield_distance(self, vehicle: Any, lanes: list) -> float | None:
        """Metres from the vehicle's front bumper to its entry's yield line, or None when no
        entry lies on its path ahead (or it has passed the line, or committed to go)."""
        if getattr(vehicle, "_cogtf_committed", False):
            return None
        for index, offset in lanes:
            entry = self._by_sine.get(index[:2])
            if entry is None:
                continue
            to_line = offset + YIELD_STATION - vehicle.LENGTH / 2
            if to_line < -OVERRUN:
                vehicle._cogtf_committed = True
                return None
            vehicle._cogtf_entry = entry
            return to_line
        return None

    def _merging(self, vehicle: Any) -> bool:
        """Whether a vehicle is on an entry's sine lane with its front past the yield line."""
        lane_index = getattr(vehicle, "lane_index", None)
        if not lane_index or lane_index[:2] not in self._by_sine:
            return False
        if getattr(vehicle, "_cogtf_committed", False):
            return True
        s = float(self.network.get_lane(lane_index).local_coordinates(vehicle.position)[0])
        return s + vehicle.LENGTH / 2 > YIELD_STATION

    def _must_yield(self, vehicle: Any, to_line: float, ring: list[Any]) -> bool:
        """Whether a ring vehicle is in the entry's merge zone or reaches it within the
        critical gap; a vehicle that can no longer stop before the line commits instead."""
        entry: _Entry = vehicle._cogtf_entry
        blocked = any(_blocks(entry, other) for other in ring if other is not vehicle)
        if not blocked:
            return False
        speed = max(float(vehicle.speed), 0.0)
        if to_line + OVERRUN < speed * speed / (2.0 * -IDMVehicle.COMFORT_ACC_MIN):
            vehicle._cogtf_committed = True  # too late to stop: finish the entry
            return False
        return True


def _on_ring(vehicle: Any) -> bool:
    lane_index = getattr(vehicle, "lane_index", None)
    return bool(lane_index) and lane_index[0] in RING_NODES and lane_index[1] in RING_NODES


def _passes(vehicle: Any, node: str) -> bool:
    """Whether a ring vehicle's route still reaches ring node ``node`` (vehicles without a route,
    the ego among them, are assumed to)."""
    route = getattr(vehicle, "route", None)
    if not route:
        return True
    lanes = [vehicle.lane_index, *route]
    return any(a in RING_NODES and b == node for a, b, _ in lanes) or any(
        a == node for a, b, _ in lanes if b in RING_NODES
    )


def _blocks(entry: _Entry, other: Any) -> bool:
    """Whether ring vehicle ``other`` occupies the entry's merge zone or reaches it within the
    critical gap (arc distances on the ring at its radius)."""
    radius = max(float(np.hypot(*other.position)), 1.0)
    half = 0.5 * other.LENGTH / radius
    u = _arc(other.position)
    zone = (entry.zone_out - entry.zone_in) % (2 * math.pi)
    rear = (u - half - entry.zone_in) % (2 * math.pi)
    front = (u + half - entry.zone_in) % (2 * math.pi)
    if rear <= zone or front <= zone:
        return True  # in the zone now
    if not _passes(other, entry.node):
        return False
    before = ((entry.zone_in - (u + half)) % (2 * math.pi)) * radius  # m to the zone
    return before < max(MIN_GAP, GAP_TIME * max(float(other.speed), 0.0))


def _leader(
    vehicles: list[Any], centres: np.ndarray, i: int, path: np.ndarray, stations: np.ndarray
) -> tuple[Any, float] | None:
    """The nearest other vehicle whose centre lies within half a lane of the path ahead, with
    its station (m along the path from the follower's centre)."""
    if len(path) == 0 or len(vehicles) < 2:
        return None
    d = np.hypot(centres[:, None, 0] - path[None, :, 0], centres[:, None, 1] - path[None, :, 1])
    nearest = d.argmin(axis=1)
    close = d[np.arange(len(vehicles)), nearest] <= PATH_HALF_WIDTH
    close[i] = False
    ahead = close & (stations[nearest] > 0.5)
    if not ahead.any():
        return None
    candidates = np.flatnonzero(ahead)
    best = int(candidates[np.argmin(stations[nearest[candidates]])])
    return vehicles[best], float(stations[nearest[best]])


def _idm(vehicle: Any, distance: float, leader: Any) -> float:
    """IDM acceleration (m/s²) behind ``leader`` at ``distance`` m centre to centre."""
    free = float(vehicle.acceleration(vehicle, None, None))
    gap = float(vehicle.desired_gap(vehicle, leader))
    return free - vehicle.COMFORT_ACC_MAX * (gap / max(distance, 0.1)) ** 2


def _hold(vehicle: Any, to_line: float) -> float:
    """Acceleration (m/s²) that stops a yielding vehicle at its line: IDM towards it, and at
    (or just over) it the constant deceleration that stands before ``OVERRUN`` m past it."""
    hold = _idm_to_standstill(vehicle, max(to_line, 0.0))
    if to_line < 0.3:
        speed = max(float(vehicle.speed), 0.0)
        hold = min(hold, -speed * speed / (2.0 * max(to_line + OVERRUN, 0.1)))
    return hold


def _idm_to_standstill(vehicle: Any, to_line: float) -> float:
    """IDM acceleration (m/s²) that stops the vehicle with its front bumper on a line
    ``to_line`` m ahead of it."""
    speed = max(float(vehicle.speed), 0.0)
    ab = -vehicle.COMFORT_ACC_MAX * vehicle.COMFORT_ACC_MIN
    # A standing obstacle IDM's jam distance (centre to centre) past the stop point: IDM's
    # standstill gap then leaves the front bumper on the line.
    s = to_line + vehicle.DISTANCE_WANTED
    gap = (
        vehicle.DISTANCE_WANTED + speed * vehicle.TIME_WANTED + speed * speed / (2 * math.sqrt(ab))
    )
    free = float(vehicle.acceleration(vehicle, None, None))
    return free - vehicle.COMFORT_ACC_MAX * (gap / max(s, 0.1)) ** 2
