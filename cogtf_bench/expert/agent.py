"""The privileged expert: TransFuser's autopilot rebuilt on cogtf-bench's ground truth.

It drives the dense route it is set up with (world frame, 1 m points) and reads
``info["privileged"]`` every step (docs/design.md §6):

- **Lateral**: a PID on the angle (rad, positive = to the right, the sign of CARLA's steer) from
  the ego's heading to the route point ``aim_distance`` (4 m) ahead of the ego's box centre.
- **Longitudinal**: a speed PID towards a desired speed: ``target_speed`` (7 m/s),
  ``turn_speed`` (4 m/s) near a LEFT/RIGHT road option or a sharp bend ahead, and a stop where
  a hazard is: a non-green light governing the route lane, a vehicle in the path within
  ``max(10, 3·v)`` m, or a pedestrian on or about to enter the path. Stops follow a constant
  deceleration profile ``v = sqrt(2·a·d)`` to a point ``d`` metres ahead of the front bumper, so
  the ego stops smoothly before the stop line or the obstacle instead of slamming the brake.
- **Path corridor**: the dense route over the hazard range, widened by the ego's half width plus
  a margin. Actors' boxes are tested against it now and at predicted positions 0.5–1.5 s
  (vehicles) or 0.5–2 s (pedestrians) ahead, extrapolated along their velocity with their
  measured acceleration, which catches vehicles crossing the path at junctions (as TransFuser's
  expert does) without stopping for every car braking towards its own red light.
- **Deadlock**: after ``deadlock_time`` seconds stopped for a *stationary* vehicle, the path is
  re-checked with a tighter corridor and no prediction; if that is clear the ego creeps on at
  ``creep_speed``. Red lights are never crept through.

Every step the decision is kept in :attr:`ExpertAgent.last_decision` (hazard flags and target
speed, for data collection, docs/design.md §6).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from cogtf_bench.configuration import ConfigError, from_mapping
from cogtf_bench.control.waypoint_pid import WindowPID
from cogtf_bench.driving.agent import Agent
from cogtf_bench.driving.agent_files import read_agent_file
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.world.actors import KIND_PEDESTRIAN, ActorSnapshot
from cogtf_bench.world.ego import EgoVehicleConfig

DT = 0.05  # s per simulation step (20 Hz, docs/design.md §3)
YELLOW_SIGNALS = frozenset("yY")
TURN_OPTIONS = (int(RoadOption.LEFT), int(RoadOption.RIGHT))
CHANGE_OPTIONS = (int(RoadOption.CHANGE_LANE_LEFT), int(RoadOption.CHANGE_LANE_RIGHT))


@dataclass(frozen=True)
class ExpertConfig:
    """Parameters of :class:`ExpertAgent` (SI units: m, s, m/s, m/s², rad).

    Speeds: ``target_speed`` on ordinary road; ``turn_speed`` when a LEFT/RIGHT road option lies
    within ``turn_lookahead`` m ahead (or ``turn_behind`` m behind) of the ego, or the route's
    heading changes by more than ``turn_angle`` rad within that lookahead.

    Control: ``aim_distance`` m to the aim point; ``steer_pid`` (kp, ki, kd) on the aim angle
    (rad) → steer; ``speed_pid`` (kp, ki, kd) on the speed error (m/s, clipped to
    [0, ``max_speed_error``] as TransFuser does) → throttle, capped at ``max_throttle``; both
    integrate over the last ``pid_window`` steps (integral = window mean). ``brake_gain``: brake
    per m/s above the desired speed.

    Stops: ``comfort_deceleration`` shapes the stop profile; ``stop_line_margin`` m between the
    front bumper and a stop line, ``vehicle_gap`` / ``pedestrian_gap`` m to an obstacle.
    ``yellow_max_deceleration``: on yellow, proceed if stopping would need more than this and
    the tail clears the stop line before the light switches (``switch_in``); on yellow or red
    also if even full braking cannot stop before the line (or, with the front already over it,
    before the tail reaches it). The leaderboard counts a red by the tail, so a front over the
    line still holds on red until the tail has crossed.

    Hazards: range ``max(min_hazard_range, hazard_time · v)`` m along the route (pedestrians
    get ``pedestrian_extra_range`` m more); corridor half width = ego half width + actor extent
    + ``vehicle_margin`` / ``pedestrian_margin`` m; predictions every ``prediction_step`` s up
    to ``vehicle_horizon`` / ``pedestrian_horizon`` s.

    Deadlock: after ``deadlock_time`` s standing for a stationary vehicle, re-check with
    ``deadlock_margin`` (tighter) and no prediction; creep at ``creep_speed`` if clear, for the
    next ``creep_distance`` m of route.

    Lane changes: a stop that would leave the ego standing across two lanes (its centre between
    a change's start and ``lane_change_margin`` m plus half a car past its end) waits before the
    change instead (:meth:`ExpertAgent._whole_lane_change`). Crossings: waiting for a
    pedestrian, the ego stops short of the pedestrian crossings at a junction's entry and exit
    (the first and last ``crossing_depth`` m of the route's junction-internal lanes), where its
    front has not reached them yet (:meth:`ExpertAgent._off_crossings`). Unsignalised
    junctions: the vehicle hazard range reaches ``junction_margin`` m past a junction that
    begins within it (:meth:`ExpertAgent._junction_reach`).
    """

    target_speed: float = 7.0
    turn_speed: float = 4.0
    turn_lookahead: float = 12.0
    turn_behind: float = 2.0
    turn_angle: float = 0.35
    aim_distance: float = 4.0
    steer_pid: tuple[float, float, float] = (2.0, 0.4, 0.2)
    speed_pid: tuple[float, float, float] = (5.0, 0.5, 1.0)
    pid_window: int = 40
    max_speed_error: float = 0.25
    max_throttle: float = 0.75
    brake_gain: float = 0.5
    comfort_deceleration: float = 2.5
    stop_line_margin: float = 1.5
    vehicle_gap: float = 3.0
    pedestrian_gap: float = 3.0
    yellow_max_deceleration: float = 4.5
    min_hazard_range: float = 10.0
    hazard_time: float = 3.0
    pedestrian_extra_range: float = 5.0
    vehicle_margin: float = 0.3
    pedestrian_margin: float = 0.6
    prediction_step: float = 0.5
    vehicle_horizon: float = 2.0
    pedestrian_horizon: float = 3.0
    deadlock_time: float = 20.0
    deadlock_margin: float = -0.2
    creep_speed: float = 2.0
    creep_distance: float = 10.0
    lane_change_margin: float = 2.0
    crossing_depth: float = 5.0
    junction_margin: float = 5.0

    def validate(self) -> None:
        for name in ("target_speed", "turn_speed", "aim_distance", "comfort_deceleration",
                     "min_hazard_range", "prediction_step", "pid_window", "max_throttle"):  # fmt: skip
            if getattr(self, name) <= 0:
                raise ConfigError(f"{name} must be positive, got {getattr(self, name)}")
        if self.turn_speed > self.target_speed:
            raise ConfigError("turn_speed must not exceed target_speed")


def load_expert_config(path: str | Path) -> ExpertConfig:
    """The :class:`ExpertConfig` of an agent file (agents/expert.yaml: its ``params`` mapping)."""
    file = read_agent_file(Path(path))
    return from_mapping(ExpertConfig, file.params, where=f"{file.path}.params")


@dataclass
class _Hazard:
    """The nearest hazard of one kind: free distance (m, front bumper to where to stop) and who."""

    distance: float
    actor_id: str
    actor_speed: float


def _internal_runs(route: DenseRoute) -> list[tuple[int, int]]:
    """(first, last) dense indices of each run of SUMO-internal lanes (ids starting with ':')."""
    internal = [lane.startswith(":") for lane in route.lane_ids]
    runs, i = [], 0
    while i < len(internal):
        if internal[i]:
            j = i
            while j + 1 < len(internal) and internal[j + 1]:
                j += 1
            runs.append((i, j))
            i = j + 1
        else:
            i += 1
    return runs


def _unsignalised_junctions(route: DenseRoute) -> list[tuple[int, int]]:
    """The route's junction runs (as :func:`_internal_runs`) with no traffic light at entry."""
    lit = [index for index, _, _, _ in route.stop_lines]
    return [(a, b) for a, b in _internal_runs(route) if not any(abs(a - k) <= 3 for k in lit)]


def _followers(boxes: np.ndarray, x: float, y: float, yaw: float, half_size) -> np.ndarray:
    """(M,) bool: the boxes (world frame: cx, cy, yaw, half length, half width) of vehicles that
    follow the ego in its lane: centre behind its rear bumper, less than its half width to the
    side, heading within 45° of its own; ``half_size`` the ego's (half length, half width), m.
    SUMO's traffic sees the ego and brakes for it; extrapolated through the ego, a closing
    follower looked like a hazard ahead (Town05 Long 9, seed 1: veh303 braked the ego on its
    yellow passage, and it stood with its tail on the line at red). A car behind in the next
    lane is not one: it matters for a lane change (Long 6, seed 1: veh8 overtaking)."""
    dx, dy = boxes[:, 0] - x, boxes[:, 1] - y
    c, s = math.cos(yaw), math.sin(yaw)
    behind = dx * c + dy * s < -half_size[0]
    beside = np.abs(-dx * s + dy * c) < half_size[1]
    return behind & beside & (np.cos(boxes[:, 2] - yaw) > math.cos(math.pi / 4))


def _crossing_zones(route: DenseRoute, depth: float) -> np.ndarray:
    """(N,) bool: the route points within ``depth`` m of the start or end of a junction (a run
    of SUMO-internal lanes, ids starting with ':'), where SUMO puts its pedestrian crossings."""
    zone = np.zeros(len(route.lane_ids), dtype=bool)
    for start, end in _internal_runs(route):
        s0, s1 = route.cumulative[start], route.cumulative[end]
        run = slice(start, end + 1)
        metres = route.cumulative[run]
        zone[run] = (metres <= s0 + depth) | (metres >= s1 - depth)
    return zone


def _right_of_way_hazard(privileged: dict[str, Any]) -> _Hazard | None:
    """A stop at a yield line where the environment says the ego must give way (highway-env's
    roundabout entries: ``privileged["right_of_way"]``, the rule its traffic follows, see
    cogtf_bench/highway/roundabout.py); None where the key is absent (the SUMO towns)."""
    duty = privileged.get("right_of_way")
    if not duty or not duty["yield"]:
        return None
    return _Hazard(float(duty["distance"]), duty["actor_id"], 0.0)


class ExpertAgent(Agent):
    """The privileged autopilot (see the module docstring); ``config`` an :class:`ExpertConfig`
    (or a mapping of its fields), ``ego`` the ego's dimensions (defaults: the env's)."""

    sensors = ("speed",)
    privileged = True

    def __init__(
        self,
        config: ExpertConfig | dict[str, Any] | None = None,
        ego: EgoVehicleConfig | None = None,
        **params: Any,
    ) -> None:
        if config is None:
            config = ExpertConfig()
        if isinstance(config, dict) or params:
            base = {} if isinstance(config, ExpertConfig) else dict(config)
            config = from_mapping(ExpertConfig, {**base, **params}, where="ExpertAgent")
        self.config: ExpertConfig = config
        self.ego = ego or EgoVehicleConfig()
        self.route: DenseRoute | None = None
        self.last_decision: dict[str, Any] = {}

    # ------------------------------------------------------------------------------ episode
    def setup(self, route: DenseRoute) -> None:
        cfg = self.config
        self.route = route
        self._index = 0
        self._changing = np.isin(route.road_options, CHANGE_OPTIONS)
        self._crossing_zone = _crossing_zones(route, cfg.crossing_depth)
        self._junctions = _unsignalised_junctions(route)
        self._turn_pid = WindowPID(cfg.steer_pid, cfg.pid_window)
        self._speed_pid = WindowPID(cfg.speed_pid, cfg.pid_window)
        self._time = 0.0
        self._history: dict[str, deque[tuple[float, float, float, float]]] = {}
        self._stopped_for_vehicle = 0.0  # s standing for a stationary vehicle
        self._creep_until = -math.inf  # route station (m) where creeping ends
        self._committed_light = ""  # tls id we decided to pass on yellow
        self._braking = False  # following a stop profile (hysteresis of _speed_control)
        self.last_decision = {}

    def run_step(self, observation, privileged=None) -> np.ndarray:
        if privileged is None or self.route is None:
            raise RuntimeError("ExpertAgent is privileged: it needs setup() and privileged info")
        cfg = self.config
        ego = privileged["ego"]
        x, y, yaw, speed = ego["x"], ego["y"], ego["yaw"], ego["speed"]
        route = self.route
        self._time += DT
        self._index = route.locate(x, y, start=self._index)
        actors: ActorSnapshot = privileged["actors"]
        velocities = self._track(actors)

        # Cruise speed: slower in turns.
        cruise = cfg.turn_speed if self._in_turn() else cfg.target_speed

        # Hazards, each as the free distance from the front bumper to where the ego must stop.
        half_length = 0.5 * self.ego.length
        hazard_range = max(cfg.min_hazard_range, cfg.hazard_time * speed)
        light_info = self._light_info(privileged, x, y)
        light = self._light_hazard(light_info, speed, half_length)
        station = self._station(x, y)
        if self._stopped_for_vehicle > cfg.deadlock_time:
            # Deadlocked: creep past the stationary blocker's stretch with the tight corridor.
            self._stopped_for_vehicle = 0.0
            self._creep_until = station + cfg.creep_distance
        creeping = station < self._creep_until
        vehicle_range = self._junction_reach(self._lane_change_reach(hazard_range, station),
                                             station)  # fmt: skip
        vehicle = self._actor_hazard(actors, velocities, (x, y, yaw), vehicle_range,
                                     pedestrians=False,
                                     relaxed=creeping)  # fmt: skip
        pedestrian = self._actor_hazard(actors, velocities, (x, y, yaw),
                                        hazard_range + cfg.pedestrian_extra_range,
                                        pedestrians=True)  # fmt: skip
        if creeping and vehicle is None:
            cruise = min(cruise, cfg.creep_speed)
        entry = _right_of_way_hazard(privileged)

        stops = [h.distance for h in (light, vehicle, pedestrian, entry) if h is not None]
        free = min(stops) if stops else math.inf
        if stops:
            free = self._whole_lane_change(free, station, speed)
            if pedestrian is not None and pedestrian.distance <= free:
                free = self._off_crossings(free, station)
            # Never stop just past a signalised stop line, for a pedestrian or a vehicle (Town05
            # Long 9: a braking crossing car held the ego 1.5 m over the line, on the crossing).
            free = self._behind_stop_line(free, light_info["distance"] - half_length, speed)
        desired = cruise
        if stops:
            desired = min(cruise, math.sqrt(2.0 * cfg.comfort_deceleration * max(free, 0.0)))
            if desired < 0.5:
                desired = 0.0

        self._count_deadlock(light, vehicle, speed, creeping)
        steer, aim = self._steer(x, y, yaw)
        throttle, brake = self._speed_control(speed, desired, free)
        self.last_decision = {
            "is_red_light_present": light is not None,
            "is_vehicle_present": vehicle is not None,
            "is_pedestrian_present": pedestrian is not None,
            "target_speed": 0.0 if stops else cruise,
            "desired_speed": desired,
            "hazard_distance": free,
            "vehicle_id": vehicle.actor_id if vehicle else "",
            "pedestrian_id": pedestrian.actor_id if pedestrian else "",
            "creeping": creeping,
            "progress_index": self._index,
            "aim_point": aim,
            "steer": steer,
            "throttle": throttle,
            "brake": brake,
        }
        return np.array([steer, throttle, brake], dtype=np.float64)

    def _light_info(self, privileged: dict, x: float, y: float) -> dict:
        """The privileged light ahead, its distance re-measured from the ego's continuous station
        (the env counts it from the route's progress point, in 1 m steps) so that the stop
        profile is smooth."""
        light_info = dict(privileged["traffic_light"])
        if math.isfinite(light_info["distance"]):
            stop_station = (
                self.route.cumulative[privileged["route"]["progress_index"]]
                + light_info["distance"]
            )
            light_info["distance"] = stop_station - self._station(x, y)
        return light_info

    def _count_deadlock(self, light, vehicle, speed: float, creeping: bool) -> None:
        """Deadlock bookkeeping: time standing still for a stationary vehicle on a green (or no)
        light. A pedestrian seen meanwhile does not restart the count (Town05 Long 7: people
        squeezing past the ego, stopped in a junction before a car waiting for it, reset it every
        few seconds for 200 s); the pedestrian hazard still stops the ego when it creeps."""
        blocked_by_vehicle = vehicle is not None and light is None and speed < 0.1
        if blocked_by_vehicle and vehicle.actor_speed < 0.1 and not creeping:
            self._stopped_for_vehicle += DT
        elif not blocked_by_vehicle:
            self._stopped_for_vehicle = 0.0

    # ------------------------------------------------------------------------------ control
    def _steer(self, x: float, y: float, yaw: float) -> tuple[float, tuple[float, float]]:
        """Steer towards the first route point ≥ aim_distance from the ego centre."""
        route = self.route
        points = route.points
        end = min(len(points), self._index + int(4 * self.config.aim_distance) + 2)
        chunk = points[self._index : end]
        far = np.flatnonzero(np.hypot(chunk[:, 0] - x, chunk[:, 1] - y) >= self.config.aim_distance)
        tx, ty = chunk[far[0]] if len(far) else points[-1]
        if not len(far) and math.hypot(tx - x, ty - y) < 1.0:
            # At the very end: extend the last segment so the aim never sits under the ego.
            tx = tx + self.config.aim_distance * math.cos(route.yaw[-1])
            ty = ty + self.config.aim_distance * math.sin(route.yaw[-1])
        angle = math.atan2(ty - y, tx - x) - yaw
        angle = (angle + math.pi) % (2.0 * math.pi) - math.pi
        # CARLA steer is positive to the right, our angles counter-clockwise: negate.
        steer = self._turn_pid.step(-angle)
        return max(-1.0, min(1.0, steer)), (float(tx), float(ty))

    def _speed_control(self, speed: float, desired: float, free: float) -> tuple[float, float]:
        """(throttle, brake) to track ``desired`` m/s, and to stop within ``free`` m of a hazard.

        Braking at the constant deceleration ``v² / (2·free)`` stops exactly at the stop point
        (it stays constant while applied), so once the stop profile asks for at least half the
        comfortable deceleration that is what the brake gets: tracking the profile's speed with
        a feedback loop alone lags and overshoots stop lines.
        """
        cfg = self.config
        if math.isfinite(free):
            if free <= 0.0 or (desired <= 0.0 and speed < 0.5):
                self._speed_pid.step(0.0)
                return 0.0, 1.0  # at (or past) the stop point: stand on the brake
            need = speed * speed / (2.0 * free)
            # Hysteresis: start braking at half the comfortable deceleration, release at a
            # quarter, so that 1 m steps of the hazard distance do not toggle throttle and brake.
            threshold = 0.25 if self._braking else 0.5
            self._braking = need >= threshold * cfg.comfort_deceleration or desired <= 0.0
            if self._braking:
                self._speed_pid.step(0.0)
                return 0.0, float(min(1.0, 1.1 * need / self.ego.max_deceleration))
        self._braking = False
        error = desired - speed
        if error < -0.3:
            self._speed_pid.step(0.0)
            return 0.0, float(min(1.0, cfg.brake_gain * -error))
        throttle = self._speed_pid.step(min(max(error, 0.0), cfg.max_speed_error))
        return float(min(max(throttle, 0.0), cfg.max_throttle)), 0.0

    def _station(self, x: float, y: float) -> float:
        """The ego's arc length along the route (m): its located point plus the projection."""
        route = self.route
        i = self._index
        j = min(i + 1, len(route) - 1)
        if j == i:
            return float(route.cumulative[i])
        tangent = route.points[j] - route.points[i]
        offset = (
            (x - route.points[i, 0]) * tangent[0] + (y - route.points[i, 1]) * tangent[1]
        ) / max(float(np.hypot(*tangent)), 1e-6)
        return float(route.cumulative[i] + offset)

    def _off_crossings(self, free: float, station: float) -> float:
        """The stop distance (m, from the front bumper) for a pedestrian, moved back to where
        the next pedestrian crossing begins when the ego would stand on it while it waits
        (people cross round a car standing on their crossing, and SUMO's walk into it)."""
        route = self.route
        half = 0.5 * self.ego.length
        front_now = station + half
        front_stop = station + half + free
        lo = int(np.searchsorted(route.cumulative, front_stop - self.ego.length))
        hi = int(np.searchsorted(route.cumulative, front_stop, side="right"))
        zone = np.flatnonzero(self._crossing_zone[lo:hi])
        if not len(zone):
            return free
        first = lo + int(zone[0])
        while first > 0 and self._crossing_zone[first - 1]:
            first -= 1
        start_m = float(route.cumulative[first]) - self.config.stop_line_margin
        if start_m < front_now - 0.5:
            return free  # already on it: stopping short of it is not possible
        return min(free, max(start_m - front_now, 0.0))

    def _behind_stop_line(self, free: float, to_line: float, speed: float) -> float:
        """The stop distance (m, from the front bumper) moved back behind a signalised stop line
        ``to_line`` m ahead when the ego would otherwise wait with its front up to
        ``crossing_depth`` m past it: on the crossing there, and, if the light turns red, with
        the tail still to cross the line (a red under the leaderboard's tail rule)."""
        cfg = self.config
        back = to_line - cfg.stop_line_margin
        if not (to_line > 0.0 and back < free < to_line + cfg.crossing_depth):
            return free
        if speed * speed > 2.0 * self.ego.max_deceleration * 0.8 * to_line:
            return free  # too late to stop before the line
        return max(back, 0.0)

    def _junction_reach(self, hazard_range: float, station: float) -> float:
        """The vehicle hazard range (m), stretched over the whole of an unsignalised junction
        that begins within it (plus ``junction_margin`` m), so that cross traffic with the right
        of way is seen before the ego enters (at low speed the range would end mid-junction)."""
        route = self.route
        for start, end in self._junctions:
            start_m, end_m = float(route.cumulative[start]), float(route.cumulative[end])
            if end_m < station:
                continue
            if start_m > station + hazard_range:
                break
            return max(hazard_range, end_m - station + self.config.junction_margin)
        return hazard_range

    def _lane_change_reach(self, hazard_range: float, station: float) -> float:
        """The vehicle hazard range (m), stretched over a lane change that begins within it, so
        that a queue just past the change is seen while the ego can still wait before it."""
        route = self.route
        hi = int(np.searchsorted(route.cumulative, station + hazard_range, side="right"))
        ahead = np.flatnonzero(self._changing[self._index : hi])
        if not len(ahead):
            return hazard_range
        end = self._index + int(ahead[-1])
        while end + 1 < len(route) and self._changing[end + 1]:
            end += 1
        reach = float(route.cumulative[end]) - station + self.ego.length
        return max(hazard_range, reach + self.config.lane_change_margin + self.config.vehicle_gap)

    def _whole_lane_change(self, free: float, station: float, speed: float) -> float:
        """The stop distance (m, from the front bumper), moved back to where the next lane
        change begins when stopping there would leave the ego standing across two lanes.

        A stop whose centre falls between a lane change's start and its end (plus half a car and
        ``lane_change_margin`` m for the body to straighten) waits before the change instead,
        unless the ego has already begun it or cannot stop comfortably before it.
        """
        route = self.route
        centre_stop = station + free
        changing = self._changing
        lo = max(0, self._index - 1)
        hi = int(np.searchsorted(route.cumulative, centre_stop, side="right"))
        ahead = np.flatnonzero(changing[lo:hi])
        if not len(ahead):
            return free
        start = lo + int(ahead[0])
        end = start
        while end + 1 < len(route) and changing[end + 1]:
            end += 1
        start_m = float(route.cumulative[start])
        end_m = (
            float(route.cumulative[end]) + 0.5 * self.ego.length + self.config.lane_change_margin
        )
        if station > start_m + 0.5 or centre_stop >= end_m:
            return free  # already changing (finish it), or the stop lies beyond the change
        before = start_m - station
        if speed * speed > 2.0 * self.ego.max_deceleration * max(before, 0.0) * 0.8:
            return free  # too late to wait before it
        return min(free, before)

    def _in_turn(self) -> bool:
        """Whether a LEFT/RIGHT option or a sharp bend lies near the ego on the route."""
        cfg = self.config
        route = self.route
        here = route.cumulative[self._index]
        lo = int(np.searchsorted(route.cumulative, here - cfg.turn_behind))
        hi = int(np.searchsorted(route.cumulative, here + cfg.turn_lookahead, side="right"))
        if np.isin(route.road_options[lo:hi], TURN_OPTIONS).any():
            return True
        turn = np.angle(np.exp(1j * (route.yaw[self._index : hi] - route.yaw[self._index])))
        return bool(len(turn) and np.abs(turn).max() > cfg.turn_angle)

    # ------------------------------------------------------------------------------ hazards
    def _light_hazard(
        self, light: dict[str, Any], speed: float, half_length: float
    ) -> _Hazard | None:
        """A stop before the stop line for a non-green light, unless it is too late to stop."""
        cfg = self.config
        if light["state"] != "stop":
            self._committed_light = ""
            return None
        to_line = light["distance"] - half_length  # front bumper to the stop line, m
        # The leaderboard counts a red when the tail segment (0.8 to 1 + 1 half lengths behind
        # the centre) crosses the line (docs/conventions.md): the passage is over only once its
        # near end is past the line; until then, with the front over the line, the ego still
        # has to hold (e.g. it stopped there for a pedestrian on green and the light turned).
        tail_to_line = light["distance"] + 0.8 * half_length
        if tail_to_line < 0.0:
            return None
        if light["tls_id"] == self._committed_light:
            return None
        free = to_line - cfg.stop_line_margin
        room = to_line if to_line > 0.0 else tail_to_line  # to stop before the line or tail
        need = speed * speed / (2.0 * max(room, 0.05))
        # Not even full braking stops in time: the infraction cannot be avoided any more, and
        # standing in the junction is worse than finishing the passage.
        too_late = need > self.ego.max_deceleration and speed > 1.0
        if light["signal"] in YELLOW_SIGNALS:
            # Pass a yellow only if the far tail point, ego length + 1 m behind the front
            # bumper, clears the line at the present speed before the light switches.
            tail_clear = (to_line + self.ego.length + 1.0) / max(speed, 0.1)
            in_time = tail_clear < light.get("switch_in", math.inf)
            if in_time and (need > cfg.yellow_max_deceleration or to_line <= 0.0) or too_late:
                self._committed_light = light["tls_id"]
                return None
        elif too_late:
            self._committed_light = light["tls_id"]
            return None
        return _Hazard(free, light["tls_id"], 0.0)

    def _track(self, actors: ActorSnapshot) -> dict[str, tuple[float, float, float]]:
        """Per actor (vx, vy, acceleration along its velocity) in world m/s and m/s².

        SUMO's own speed and heading are used for the vehicles it drives; actors moved by
        scripts (scenario walkers and cyclists) may report no speed, so a velocity measured from
        their last 0.5 s of positions takes over when it is clearly larger.
        """
        t = self._time
        result: dict[str, tuple[float, float, float]] = {}
        seen = set()
        for i, actor_id in enumerate(actors.ids):
            cx, cy, yaw = actors.boxes[i, 0], actors.boxes[i, 1], actors.boxes[i, 2]
            v = float(actors.speeds[i])
            history = self._history.get(actor_id)
            if history is None:
                history = self._history[actor_id] = deque(maxlen=11)
            history.append((t, float(cx), float(cy), v))
            seen.add(actor_id)
            vx, vy, accel = v * math.cos(yaw), v * math.sin(yaw), 0.0
            if len(history) >= 3:
                t0, x0, y0, v0 = history[0]
                span = t - t0
                mx, my = (cx - x0) / span, (cy - y0) / span
                if math.hypot(mx, my) > v + 0.5:
                    vx, vy = mx, my
                else:
                    accel = max(-8.0, min(3.0, (v - v0) / span))
            result[actor_id] = (vx, vy, accel)
        for stale in set(self._history) - seen:
            del self._history[stale]
        return result

    def _actor_hazard(
        self,
        actors: ActorSnapshot,
        velocities: dict[str, tuple[float, float, float]],
        pose: tuple[float, float, float],
        hazard_range: float,
        pedestrians: bool,
        relaxed: bool = False,
    ) -> _Hazard | None:
        """The nearest actor of the kind whose box (now or predicted) enters the path corridor;
        ``pose`` the ego's (x, y, yaw) in the world frame (m, rad). Vehicles following the ego
        are left to brake for it (:func:`_followers`)."""
        cfg = self.config
        if not len(actors):
            return None
        x, y, yaw = pose
        is_pedestrian = actors.kinds == KIND_PEDESTRIAN
        mask = is_pedestrian if pedestrians else ~is_pedestrian
        if not pedestrians:
            half_size = (0.5 * self.ego.length, 0.5 * self.ego.width)
            mask &= ~_followers(actors.boxes, x, y, yaw, half_size)
        centres = actors.boxes[:, :2]
        mask &= np.hypot(centres[:, 0] - x, centres[:, 1] - y) < hazard_range + 25.0
        candidates = np.flatnonzero(mask)
        if not len(candidates):
            return None
        route = self.route
        here = route.cumulative[self._index]
        lo = self._index + 1
        hi = int(np.searchsorted(route.cumulative, here + hazard_range, side="right"))
        if hi <= lo:
            return None
        path = route.points[lo:hi]
        along = route.cumulative[lo:hi] - self._station(
            x, y
        )  # m from the ego centre, along the route

        if pedestrians:
            margin, horizon, gap = cfg.pedestrian_margin, cfg.pedestrian_horizon, cfg.pedestrian_gap
        else:
            margin, horizon, gap = cfg.vehicle_margin, cfg.vehicle_horizon, cfg.vehicle_gap
        if relaxed:
            margin, horizon = cfg.deadlock_margin, 0.0
        times = np.arange(0.0, horizon + 1e-9, cfg.prediction_step)
        boxes = actors.boxes[candidates]
        motion = np.array([velocities[actors.ids[i]] for i in candidates])  # (M, 3)
        speed = np.hypot(motion[:, 0], motion[:, 1])
        direction = motion[:, :2] / np.maximum(speed, 1e-6)[:, None]
        # Distance travelled by time t at constant acceleration, never reversing.
        accel = motion[:, 2][:, None]
        travel = speed[:, None] * times[None, :] + 0.5 * accel * times[None, :] ** 2
        stop_at = np.where(
            accel < -1e-3, speed[:, None] ** 2 / (2 * np.maximum(-accel, 1e-3)), np.inf
        )
        travel = np.clip(np.minimum(travel, stop_at), 0.0, None)  # (M, T)
        px = boxes[:, 0, None] + direction[:, 0, None] * travel  # (M, T)
        py = boxes[:, 1, None] + direction[:, 1, None] * travel
        cos, sin = np.cos(boxes[:, 2]), np.sin(boxes[:, 2])
        # Route points in each predicted actor frame: (M, T, P).
        dx = path[None, None, :, 0] - px[:, :, None]
        dy = path[None, None, :, 1] - py[:, :, None]
        lx = dx * cos[:, None, None] + dy * sin[:, None, None]
        ly = -dx * sin[:, None, None] + dy * cos[:, None, None]
        expand = 0.5 * self.ego.width + margin
        inside = (np.abs(lx) <= boxes[:, 3, None, None] + expand) & (
            np.abs(ly) <= boxes[:, 4, None, None] + expand
        )
        hit = inside.any(axis=1)  # (M, P): route points the actor occupies now or soon
        if not hit.any():
            return None
        first = np.where(hit.any(axis=1), hit.argmax(axis=1), len(along))
        best = int(np.argmin(first))
        s = float(along[first[best]])
        actor = candidates[best]
        free = s - 0.5 * self.ego.length - gap
        return _Hazard(free, actors.ids[actor], float(speed[best]))
