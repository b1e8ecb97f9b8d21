"""CARLA leaderboard 1.0 route criteria as plain Python, fed once per simulation step.

The environment computes the raw facts of each 0.05 s step (ego position and speed, the actors
overlapping the ego, stop lines crossed, whether the ego is outside its route lanes) and passes
them to :meth:`RouteCriteria.step`, which returns the events that happened at that step. At the
end :meth:`RouteCriteria.record` gives the leaderboard 1.0 route record (see
:mod:`cogtf_bench.leaderboard.scoring`).

The monitors mirror scenario_runner's ``atomic_criteria`` as used by leaderboard 1.0:

=========================  ==========================================  =======================
monitor                    scenario_runner criterion                   ends the route
=========================  ==========================================  =======================
:class:`CollisionMonitor`  ``CollisionTest``                           no
:class:`RedLightMonitor`   ``RunningRedLightTest``                     no
:class:`StopSignMonitor`   ``RunningStopTest`` (the env decides)       no
:class:`OutsideLanesMonitor` ``OutsideRouteLanesTest``                 no
:class:`RouteProgress`     ``RouteCompletionTest``                     yes, when completed
:class:`InRouteMonitor`    ``InRouteTest``                             yes (route_dev)
:class:`BlockedMonitor`    ``ActorSpeedAboveThresholdTest``            yes (vehicle_blocked)
:class:`TimeoutMonitor`    the route's ``TimeOut`` behaviour           yes (route_timeout)
=========================  ==========================================  =======================

Frames and units: world frame x/y in metres (docs/conventions.md), time in simulated seconds since
the route started, speed in m/s. Messages use the leaderboard's wording, coordinates rounded to
3 decimals, z always 0.0 (the stand-in towns are flat).

The rules are pure: no simulator and no road network is read here. The facts CARLA's map queries
give those criteria (where the ego is on the road network, which stop lines its tail crosses,
whether two lanes carry one direction on) come through the small
:class:`~cogtf_bench.world.route_map.RouteMap` interface, answered for the SUMO towns by
:class:`~cogtf_bench.world.sumo_route_map.SumoRouteMap` and in the tests by fake maps. The
infraction keys are declared in :mod:`cogtf_bench.leaderboard.infractions`. Where this file departs from
scenario_runner the docstring says so; docs/conventions.md lists every departure with its
reason. The monitors' per-step path uses plain floats and lists (no numpy).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from cogtf_bench.configuration import ConfigError
from cogtf_bench.leaderboard import scoring
from cogtf_bench.leaderboard.infractions import (
    COLLISIONS_LAYOUT,
    COLLISIONS_PEDESTRIAN,
    COLLISIONS_VEHICLE,
    OUTSIDE_ROUTE_LANES,
    RED_LIGHT,
    ROUTE_COMPLETED,
    ROUTE_DEV,
    ROUTE_TIMEOUT,
    STOP_INFRACTION,
    VEHICLE_BLOCKED,
)
from cogtf_bench.world.route_map import RED_STATES, Crossing, LanePosition, RouteMap

__all__ = [  # the names the environments use (the keys re-exported from infractions)
    "COLLISIONS_LAYOUT", "COLLISIONS_PEDESTRIAN", "COLLISIONS_VEHICLE", "OUTSIDE_ROUTE_LANES",
    "RED_LIGHT", "ROUTE_COMPLETED", "ROUTE_DEV", "ROUTE_TIMEOUT", "STOP_INFRACTION",
    "VEHICLE_BLOCKED", "RED_STATES", "Crossing", "LanePosition", "RouteMap", "RouteCriteria",
    "CriteriaConfig", "CriteriaEvent",
]  # fmt: skip

# Contact kinds the env reports -> infraction key. "vehicle" covers cars, trucks, bicycles and
# motorcycles (CARLA's "vehicle.*" blueprints); "layout" covers buildings, poles, props and parked
# cars that are part of the static layout (CARLA's map objects, "static.*"/"traffic.*", id 0);
# "static" a scenario's prop actor (S3's blocker: CARLA spawns a "static.prop.*" actor, with an
# id of its own, so it is remembered like a vehicle).
COLLISION_KINDS = {
    "vehicle": COLLISIONS_VEHICLE,
    "pedestrian": COLLISIONS_PEDESTRIAN,
    "layout": COLLISIONS_LAYOUT,
    "static": COLLISIONS_LAYOUT,
}

# A red-light *encounter* (not a leaderboard criterion, docs/conventions.md): the governing link
# shows red, red-yellow or yellow ('y', 'Y') while the ego is near its stop line.
ENCOUNTER_STATES = frozenset("ruyY")
UNREMEMBERED_KINDS = frozenset({"layout"})  # CARLA's id 0: CollisionTest never keeps it

# The status strings live in scoring (the record format); re-exported for the environment.
STATUS_COMPLETED = scoring.STATUS_COMPLETED
STATUS_FAILED = scoring.STATUS_FAILED
STATUS_DEVIATED = scoring.STATUS_DEVIATED
STATUS_BLOCKED = scoring.STATUS_BLOCKED
STATUS_TIMED_OUT = scoring.STATUS_TIMED_OUT
STATUS_SIMULATION_CRASHED = scoring.STATUS_SIMULATION_CRASHED
STATUS_AGENT_CRASHED = scoring.STATUS_AGENT_CRASHED

keypoint_route_length = scoring.keypoint_route_length  # the record's meta.route_length

# Route end reason -> the leaderboard's status string ("Failed - " + failure).
END_STATUS = {
    ROUTE_DEV: STATUS_DEVIATED,
    VEHICLE_BLOCKED: STATUS_BLOCKED,
    ROUTE_TIMEOUT: STATUS_TIMED_OUT,
}

Contact = tuple[str, str, float, float]  # (other_id, kind, x, y): an actor overlapping the ego
StopViolation = tuple[str, float, float]  # (stop_id, x, y): the env decided the ego ran it


@dataclass(frozen=True, slots=True)
class CriteriaEvent:
    """One leaderboard traffic event.

    ``kind`` is an infraction key of the route record or ``"route_completed"``; ``message`` is the
    leaderboard's wording (what goes into the record's infraction list); ``time`` the simulated
    time in s; ``x``, ``y`` the world position the leaderboard reports (ego position for
    collisions, deviation and blocking; the light/stop position the env gave for red lights and
    stops). ``other_id``/``other_kind`` name the other actor, light or stop sign; ``other_x``,
    ``other_y`` the contact point the env reported for collisions. ``value`` carries the
    outside-lanes percentage (0 otherwise).
    """

    kind: str
    message: str
    time: float
    x: float
    y: float
    other_id: str = ""
    other_kind: str = ""
    other_x: float | None = None
    other_y: float | None = None
    value: float = 0.0

    def to_dict(self) -> dict:
        """Plain dict for ``info`` or JSON."""
        return {
            "kind": self.kind,
            "message": self.message,
            "time": self.time,
            "x": self.x,
            "y": self.y,
            "other_id": self.other_id,
            "other_kind": self.other_kind,
            "other_x": self.other_x,
            "other_y": self.other_y,
            "value": self.value,
        }


def _at(x: float, y: float) -> str:
    """The leaderboard's "(x=.., y=.., z=..)" with 3-decimal rounding (z is 0 here)."""
    return f"(x={round(x, 3)}, y={round(y, 3)}, z=0.0)"


@dataclass
class CriteriaConfig:
    """Thresholds of the leaderboard 1.0 criteria; the defaults are the leaderboard's values.

    Timeout: ``int(seconds_per_metre * dense route length + timeout_offset_s)`` seconds of
    elapsed time (``_estimate_route_timeout``; 0.8 s/m + 5 s, docs/design.md §5).
    """

    seconds_per_metre: float = 0.8
    timeout_offset_s: float = 5.0
    # RouteCompletionTest: window of route points examined after the current one (WINDOWS_SIZE;
    # 2 points of 1 m per 0.05 s tick keep track up to 40 m/s, above the ego's top speed).
    completion_window: int = 2
    completion_percentage: float = 99.0  # completed when RC > this ...
    completion_distance_m: float = 10.0  # ... and the ego is closer than this to the route end
    # InRouteTest: nearest point among the current one and the next ``deviation_window``.
    deviation_window: int = 5
    deviation_distance_m: float = 30.0  # ends the route when the nearest point is >= this far
    # InRouteTest's second rule: progress made while >= safe distance (offroad_min, half of
    # offroad_max) from the route, above this share of the route length, is a deviation too.
    deviation_safe_distance_m: float = 15.0
    deviation_max_percentage: float = 30.0
    blocked_speed_mps: float = 0.1
    blocked_time_s: float = 180.0
    collision_min_area_m: float = 3.0  # a new collision this close to a registered one: ignored
    collision_max_area_m: float = 5.0  # a registered location farther than this: forgotten
    collision_max_id_time_s: float = 5.0  # the last actor id is ignored for this long
    # RunningRedLightTest: lights whose trigger (stop-line centre) is farther are not checked.
    red_light_distance_m: float = 15.0
    # Red-light encounters (our count, not the leaderboard's): the ego within this route
    # distance before the stop line of the light its route takes while that light is not green.
    encounter_distance_m: float = 10.0
    # OutsideRouteLanesTest: allowance beyond half the lane width, and its route-point window.
    outside_allowed_m: float = 1.3
    outside_window: int = 3

    def validate(self) -> None:
        """Raise :class:`ConfigError` on values that make no sense."""
        positive = (
            "seconds_per_metre",
            "completion_distance_m",
            "deviation_distance_m",
            "deviation_safe_distance_m",
            "blocked_time_s",
            "collision_max_area_m",
        )
        for name in positive:
            if not getattr(self, name) > 0:
                raise ConfigError(f"{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("completion_window", "deviation_window", "outside_window"):
            if getattr(self, name) < 1:
                raise ConfigError(f"{name} must be >= 1, got {getattr(self, name)!r}")
        if not 0 <= self.completion_percentage <= 100:
            raise ConfigError(
                f"completion_percentage must be in [0, 100], got {self.completion_percentage!r}"
            )
        for name in (
            "timeout_offset_s",
            "blocked_speed_mps",
            "collision_min_area_m",
            "collision_max_id_time_s",
            "red_light_distance_m",
            "encounter_distance_m",
            "outside_allowed_m",
            "deviation_max_percentage",
        ):
            if getattr(self, name) < 0:
                raise ConfigError(f"{name} must be >= 0, got {getattr(self, name)!r}")


# --------------------------------------------------------------------------------------------
# Individual monitors. Each ``step`` appends its new events to ``events`` and returns it.
# --------------------------------------------------------------------------------------------


class CollisionMonitor:
    """scenario_runner ``CollisionTest`` with its de-duplication, for all collision kinds.

    Per step, in the leaderboard's order (the tree's ``update`` runs before the collision
    sensor's callbacks of the next world tick):

    1. registered collision locations farther than ``max_area`` (5 m) from the ego are forgotten;
    2. the last collided actor id is forgotten once more than ``max_id_time`` (5 s) has passed
       since the last registered collision (of any kind: a layout hit restarts that clock);
    3. each contact, in the order given: ignored if its actor id equals the last remembered id,
       or if the ego is within ``min_area`` (3 m, inclusive) of a registered location; otherwise
       it is a collision and the ego location is registered. Its id is remembered except for
       "layout" (map objects): CARLA's map objects all have id 0, which ``CollisionTest``
       never remembers, so layout hits are de-duplicated by the distance rule alone and do not
       displace the vehicle or pedestrian met before; a scenario's "static" prop is an actor
       with an id, remembered as a vehicle's (its collision is still a layout one).

    As in CARLA, the *ego* location is registered and compared, not the contact point, so two
    contacts in the same step count once (the second is within 0 m of the first's location).
    An unknown ``kind`` raises ``ValueError`` (CARLA silently ignores unknown types; here it is an
    environment bug).
    """

    def __init__(
        self, min_area_m: float = 3.0, max_area_m: float = 5.0, max_id_time_s: float = 5.0
    ):
        self._min_area2 = min_area_m * min_area_m
        self._max_area2 = max_area_m * max_area_m
        self._max_id_time = max_id_time_s
        self.registered: list[tuple[float, float]] = []
        self.last_id: str | None = None
        self.last_time = 0.0
        self.count = 0

    def step(
        self,
        t: float,
        x: float,
        y: float,
        contacts: Sequence[Contact],
        events: list[CriteriaEvent] | None = None,
    ) -> list[CriteriaEvent]:
        if events is None:
            events = []
        if self.registered:
            max2 = self._max_area2
            self.registered = [
                p for p in self.registered if (p[0] - x) ** 2 + (p[1] - y) ** 2 <= max2
            ]
        if self.last_id is not None and t - self.last_time > self._max_id_time:
            self.last_id = None
        if not contacts:
            return events
        for other_id, kind, cx, cy in contacts:
            key = COLLISION_KINDS.get(kind)
            if key is None:
                raise ValueError(
                    f"unknown collision kind {kind!r} for actor {other_id!r}; "
                    f"expected one of {sorted(COLLISION_KINDS)}"
                )
            if other_id == self.last_id:
                continue
            min2 = self._min_area2
            if any((p[0] - x) ** 2 + (p[1] - y) ** 2 <= min2 for p in self.registered):
                continue
            self.registered.append((x, y))
            self.last_time = t
            if kind not in UNREMEMBERED_KINDS:
                self.last_id = other_id
            self.count += 1
            message = (
                f"Agent collided against object with type={kind} and id={other_id} at {_at(x, y)}"
            )
            events.append(CriteriaEvent(key, message, t, x, y, other_id, kind, cx, cy))
        return events


class RedLightMonitor:
    """scenario_runner ``RunningRedLightTest``'s counting, fed the crossings of
    the map (:meth:`RouteMap.stop_line_crossings`, which does its geometry).

    A crossing counts when the signal of the lane the ego's tail is in is red: SUMO's ``'r'``,
    or ``'u'`` (red-yellow, SUMO's last red second before green; CARLA's cycle has no such state
    and shows red then). Yellow is not an infraction (CARLA counts ``TrafficLightState.Red``
    only). A light equal to the last one counted is skipped, as the leaderboard skips
    ``_last_red_light_id``: one count per light until another light is run. A light is one
    approach of a SUMO traffic-light junction (the lanes of one incoming edge), as each CARLA
    traffic-light actor governs one approach.
    """

    def __init__(self):
        self.last_id: str | None = None
        self.count = 0

    def step(
        self,
        t: float,
        crossings: Sequence[Crossing],
        events: list[CriteriaEvent] | None = None,
    ) -> list[CriteriaEvent]:
        if events is None:
            events = []
        for light_id, _lane_id, state, x, y in crossings:
            if light_id == self.last_id or state not in RED_STATES:
                continue
            self.last_id = light_id
            self.count += 1
            events.append(
                CriteriaEvent(
                    RED_LIGHT,
                    f"Agent ran a red light {light_id} at {_at(x, y)}",
                    t,
                    x,
                    y,
                    light_id,
                    "traffic_light",
                )
            )
        return events


class RedLightEncounterMonitor:
    """Counts red-light encounters: approaches the ego reached while their light said stop.

    Fed once per step with the light the route takes next (:meth:`step`): an approach is
    encountered when, at least once while it is the next light on the route, the ego is within
    ``distance_m`` of route length before its stop line and the route's link shows one of
    :data:`ENCOUNTER_STATES` (red, red-yellow, yellow). Each approach counts once per passage:
    a new passage starts whenever the next light's id changes (the ego passed a stop line, or a
    route with no light ahead). Not a leaderboard criterion: the denominator of violations per
    encounter (docs/conventions.md).
    """

    def __init__(self, distance_m: float = 10.0):
        self.distance_m = distance_m
        self.count = 0
        self._current: str | None = None  # the approach ahead now
        self._counted = False  # whether it has been counted in this passage

    def step(self, approach_id: str, distance_m: float, signal: str) -> bool:
        """Feed the next light on the route: its approach id (empty: none ahead), the route
        distance from the ego to its stop line (m) and its link's SUMO signal char. True when
        this step made a new encounter."""
        if approach_id != self._current:
            self._current, self._counted = approach_id, False
        if (
            not approach_id
            or self._counted
            or distance_m > self.distance_m
            or signal not in ENCOUNTER_STATES
        ):
            return False
        self._counted = True
        self.count += 1
        return True


class StopSignMonitor:
    """Stop-sign infractions: the category is kept for the record format.

    The stand-in towns have no stop-sign logic of their own yet; an environment that decides the
    ego ran a stop (entered its area and left without going below 0.1 m/s, as ``RunningStopTest``)
    passes ``(stop_id, x, y)`` and it is counted as given.
    """

    def __init__(self):
        self.count = 0

    def step(
        self,
        t: float,
        violations: Sequence[StopViolation],
        events: list[CriteriaEvent] | None = None,
    ) -> list[CriteriaEvent]:
        if events is None:
            events = []
        for stop_id, x, y in violations:
            self.count += 1
            events.append(
                CriteriaEvent(
                    STOP_INFRACTION,
                    f"Agent ran a stop with id={stop_id} at {_at(x, y)}",
                    t,
                    x,
                    y,
                    stop_id,
                    "stop",
                )
            )
        return events


class RouteProgress:
    """scenario_runner ``RouteCompletionTest``: progress along the dense route.

    For each route point from the current index to ``window`` points beyond it, if
    ``dot(ego - point, direction at point) > 0`` the current index becomes that point; route
    completion is ``cumulative[index] / cumulative[-1] * 100``. The direction at point i is the
    route's direction to point i + 1 (the last point uses the last segment), standing in for
    CARLA's lane waypoint direction at the point. Completed when the percentage exceeds
    ``completion_percentage`` (99) and the ego is closer than ``completion_distance_m`` (10 m) to
    the last point; completion then reads 100.

    ``points``: (N, 2) world metres; ``cumulative``: (N,) metres along the route, from 0.
    """

    def __init__(
        self,
        points: np.ndarray,
        cumulative: np.ndarray,
        window: int = 4,
        completion_percentage: float = 99.0,
        completion_distance_m: float = 10.0,
    ):
        points = np.asarray(points, dtype=np.float64)
        cumulative = np.asarray(cumulative, dtype=np.float64)
        if points.ndim != 2 or points.shape[1] != 2 or len(points) < 2:
            raise ValueError(f"route points must be (N >= 2, 2), got shape {points.shape}")
        if cumulative.shape != (len(points),):
            raise ValueError(f"cumulative must be ({len(points)},), got {cumulative.shape}")
        if not cumulative[-1] > 0:
            raise ValueError("route has zero length")
        seg = np.diff(points, axis=0)
        seg = np.vstack([seg, seg[-1:]])
        norm = np.hypot(seg[:, 0], seg[:, 1])
        # Repeated points have no direction of their own: reuse the previous one.
        for i in range(len(norm)):
            if norm[i] == 0:
                seg[i] = seg[i - 1] if i else (1.0, 0.0)
                norm[i] = max(np.hypot(*seg[i]), 1e-12)
        self.px = points[:, 0].tolist()
        self.py = points[:, 1].tolist()
        self.dx = (seg[:, 0] / norm).tolist()
        self.dy = (seg[:, 1] / norm).tolist()
        self.cumulative = cumulative.tolist()
        self.total = float(cumulative[-1])
        self.n = len(points)
        self._window = window
        self._threshold = completion_percentage
        self._end_distance2 = completion_distance_m * completion_distance_m
        self.index = 0
        self.completed = False

    @property
    def percentage(self) -> float:
        """Route completion in percent (100 once completed)."""
        if self.completed:
            return 100.0
        return 100.0 * self.cumulative[self.index] / self.total

    @property
    def progress_m(self) -> float:
        """Metres of route passed (cumulative length at the current index)."""
        return self.cumulative[self.index]

    def step(self, x: float, y: float) -> float:
        """Advance with the ego position; returns the metres of route passed at this step."""
        if self.completed:
            return 0.0
        start = self.index
        px, py, dx, dy = self.px, self.py, self.dx, self.dy
        index = start
        for k in range(start, min(start + self._window + 1, self.n)):
            if (x - px[k]) * dx[k] + (y - py[k]) * dy[k] > 0:
                index = k
        self.index = index
        if 100.0 * self.cumulative[index] / self.total > self._threshold:
            ex, ey = x - px[-1], y - py[-1]
            if ex * ex + ey * ey < self._end_distance2:
                self.completed = True
        return self.cumulative[index] - self.cumulative[start]


class OutsideLanesMonitor:
    """scenario_runner ``OutsideRouteLanesTest``: share of the completed route driven outside.

    Per step the ego is *outside* when its centre is farther than ``lane_width / 2 + 1.3 m``
    from the nearest driving lane (``LanePosition.outside``; the towns have no parking lanes),
    and on a *wrong lane* by the leaderboard's toggle (:meth:`_wrong_lane`): entering a lane
    from a junction against its direction (more than 120° off), or a lane change whose lane
    direction jumps by 150°-210° (toggles: going onto the opposite lane and coming back).
    Junction interiors are never wrong. A SUMO node that only joins two roads
    (``LanePosition.joins_roads``) is CARLA's plain road change, not a junction: the state
    stands inside it, and the lane after it is judged against the lane before it: carrying the
    same direction on (``continues``) resets the state, coming out on the other direction's
    lanes toggles it. Either makes the step's route progress count as outside.

    The distances are the leaderboard's: an own index over the dense route, advanced over the
    next ``window`` (3) points whose ``dot(ego - point, direction) > 0``, adding the straight
    distance between the points passed; the percentage is ``outside / completed * 100`` and the
    penalty factor ``1 - percentage / 100``. The single event is issued when the route ends
    (``finish``). A plain bool instead of a :class:`LanePosition` is taken as the step's
    outside-or-wrong flag (environments without a lane graph). ``outside_odometer_m`` keeps the
    odometer metres outside, for diagnostics.
    """

    MAX_VEHICLE_ANGLE = 120.0  # degrees between the ego's yaw and the lane entered from a junction
    MAX_WAYPOINT_ANGLE = 150.0  # degrees of lane-direction change that toggles "wrong lane"

    def __init__(
        self,
        route: RouteProgress,
        window: int = 3,
        continues: Callable[[str, str], bool] | None = None,
    ):
        self._route = route  # shares the point and direction lists
        self._window = window
        # Whether two lanes carry one direction on across a node that joins two roads (the map's
        # answer); None: such nodes are judged by the lane directions' angle alone.
        self._continues = continues
        self.index = 0
        self.total_m = 0.0
        self.outside_m = 0.0
        self.outside_odometer_m = 0.0
        self.outside_active = False
        self.wrong_lane_active = False
        self._last_lane: str | None = None
        self._previous: LanePosition | None = None
        self._through_join = False

    @property
    def percentage(self) -> float:
        return 100.0 * self.outside_m / self.total_m if self.total_m > 0 else 0.0

    def _wrong_lane(self, position: LanePosition, yaw: float) -> None:
        previous = self._previous or position  # the leaderboard starts from the ego's waypoint
        if position.is_junction and position.joins_roads:
            # CARLA's map has no junction at a mere change of road: the state stands, and the
            # lane after the node is judged against the lane before it.
            self._through_join = self._previous is not None and not previous.is_junction
            return
        if position.is_junction:
            self.wrong_lane_active = False
        elif position.lane_id != self._last_lane:
            if previous.is_junction:
                angle = math.degrees(position.lane_yaw - yaw) % 360.0
                limit = self.MAX_VEHICLE_ANGLE
                self.wrong_lane_active = not (angle < limit or angle > 360.0 - limit)
            elif self._through_join and self._continues is not None:
                # A road change: the lane directions are continuous unless the ego came out on
                # the other direction's lanes (CARLA: a 150-210 degree jump, which toggles).
                if self._continues(previous.lane_id, position.lane_id):
                    self.wrong_lane_active = False
                else:
                    self.wrong_lane_active = not self.wrong_lane_active
            else:
                angle = math.degrees(previous.lane_yaw - position.lane_yaw) % 360.0
                limit = self.MAX_WAYPOINT_ANGLE
                if limit <= angle <= 360.0 - limit:
                    self.wrong_lane_active = not self.wrong_lane_active
                else:
                    self.wrong_lane_active = False
        self._through_join = False
        self._last_lane = position.lane_id
        self._previous = position

    def step(
        self, x: float, y: float, yaw: float, position: LanePosition | bool, distance_m: float
    ) -> None:
        """One step: ego centre (m) and yaw (rad) in the world frame, where it is on the
        network, and the odometer metres of the step."""
        if isinstance(position, LanePosition):
            self.outside_active = position.outside
            self._wrong_lane(position, yaw)
            active = self.outside_active or self.wrong_lane_active
        else:
            active = bool(position)
        r = self._route
        px, py, dx, dy = r.px, r.py, r.dx, r.dy
        start = self.index
        for k in range(start + 1, min(start + self._window + 1, r.n)):
            if (x - px[k]) * dx[k] + (y - py[k]) * dy[k] > 0:
                cur = self.index
                passed = math.hypot(px[k] - px[cur], py[k] - py[cur])
                self.index = k
                self.total_m += passed
                if active:
                    self.outside_m += passed
        if active:
            self.outside_odometer_m += distance_m

    def finish(
        self, t: float, x: float, y: float, events: list[CriteriaEvent] | None = None
    ) -> list[CriteriaEvent]:
        if events is None:
            events = []
        if self.outside_m > 0:
            pct = self.percentage
            message = (
                f"Agent went outside its route lanes for about {round(self.outside_m, 3)} "
                f"meters ({round(pct, 2)}% of the completed route)"
            )
            events.append(CriteriaEvent(OUTSIDE_ROUTE_LANES, message, t, x, y, value=pct))
        return events


class InRouteMonitor:
    """scenario_runner ``InRouteTest``: route deviation.

    The nearest route point is searched among the current one and the next ``window`` (5);
    ties go to the farther point. The route ends when that distance is >= ``max_distance_m``
    (30 m), or when the route progress made while >= ``safe_distance_m`` (15 m) away exceeds
    ``max_percentage`` (30 %) of the route length (the leaderboard's second rule).
    """

    def __init__(
        self,
        progress: RouteProgress,
        window: int = 5,
        max_distance_m: float = 30.0,
        safe_distance_m: float = 15.0,
        max_percentage: float = 30.0,
    ):
        self._route = progress  # shares the point lists
        self._window = window
        self._max2 = max_distance_m * max_distance_m
        self._safe2 = safe_distance_m * safe_distance_m
        self._max_pct = max_percentage
        self.index = 0
        self.in_safe_route = True
        self.out_route_m = 0.0

    def step(self, x: float, y: float) -> bool:
        """True when the ego has deviated at this step."""
        r = self._route
        px, py = r.px, r.py
        start = self.index
        best = math.inf
        closest = start
        for k in range(start, min(start + self._window + 1, r.n)):
            d2 = (x - px[k]) ** 2 + (y - py[k]) ** 2
            if d2 <= best:
                best = d2
                closest = k
        deviated = best >= self._max2
        if not deviated:
            self.in_safe_route = best < self._safe2
        if closest != start:
            if not self.in_safe_route:
                self.out_route_m += r.cumulative[closest] - r.cumulative[start]
                if 100.0 * self.out_route_m / r.total > self._max_pct:
                    deviated = True
            self.index = closest
        return deviated


class BlockedMonitor:
    """scenario_runner ``ActorSpeedAboveThresholdTest``: blocked when slower than 0.1 m/s for
    more than 180 s since the last step at or above it (or since the first step)."""

    def __init__(self, speed_mps: float = 0.1, max_time_s: float = 180.0):
        self._speed = speed_mps
        self._max_time = max_time_s
        self.last_valid_time: float | None = None

    def step(self, t: float, speed: float) -> bool:
        if speed < self._speed and self.last_valid_time is not None:
            return t - self.last_valid_time > self._max_time
        self.last_valid_time = t
        return False


class TimeoutMonitor:
    """The route's ``TimeOut`` behaviour: times out when the elapsed time exceeds ``timeout_s``.

    Elapsed time is 0 at the first step (``SimulationTimeCondition`` takes its start time on
    the tree's first tick), so a route of timeout T ends at the first step more than T after
    the first one.
    """

    def __init__(self, timeout_s: float):
        self.timeout_s = timeout_s
        self.start_time: float | None = None

    def step(self, t: float) -> bool:
        if self.start_time is None:
            self.start_time = t
        return t - self.start_time > self.timeout_s


def route_timeout_s(dense_length_m: float, config: CriteriaConfig) -> int:
    """``_estimate_route_timeout``: ``int(0.8 s/m * dense length + 5 s)`` (int truncates)."""
    return int(config.seconds_per_metre * dense_length_m + config.timeout_offset_s)


# --------------------------------------------------------------------------------------------
# The composite the environment uses.
# --------------------------------------------------------------------------------------------


class RouteCriteria:
    """All leaderboard 1.0 criteria of one route run.

    ``points`` (N, 2) and ``cumulative`` (N,) are the dense (1 m) route in world metres.
    ``route_length`` is the record's ``meta.route_length`` (the leaderboard computes it along the
    route's keypoints, :func:`scoring.keypoint_route_length`; default the dense length). The
    timeout uses the dense length: :func:`route_timeout_s`.

    ``route_map``: the map the wrong-lane rule asks whether two lanes carry one direction on
    across a node that only joins two roads (:meth:`RouteMap.lanes_continue`; None: judged by
    the lane directions' angle, :class:`OutsideLanesMonitor`).

    Call :meth:`step` once per simulation step; when the env stops a route that no criterion
    ended, call :meth:`finish` for the end-of-route event; :meth:`record` gives the record.
    """

    def __init__(
        self,
        points: np.ndarray,
        cumulative: np.ndarray,
        route_length: float | None = None,
        config: CriteriaConfig | None = None,
        route_map: RouteMap | None = None,
    ):
        self.config = config = config or CriteriaConfig()
        config.validate()
        self.progress = RouteProgress(
            points,
            cumulative,
            config.completion_window,
            config.completion_percentage,
            config.completion_distance_m,
        )
        self.route_length = float(self.progress.total if route_length is None else route_length)
        self.collisions = CollisionMonitor(
            config.collision_min_area_m, config.collision_max_area_m, config.collision_max_id_time_s
        )
        self.red_lights = RedLightMonitor()
        self.encounters = RedLightEncounterMonitor(config.encounter_distance_m)
        self.stop_signs = StopSignMonitor()
        continues = route_map.lanes_continue if route_map is not None else None
        self.outside_lanes = OutsideLanesMonitor(self.progress, config.outside_window, continues)
        self.in_route = InRouteMonitor(
            self.progress,
            config.deviation_window,
            config.deviation_distance_m,
            config.deviation_safe_distance_m,
            config.deviation_max_percentage,
        )
        self.blocked = BlockedMonitor(config.blocked_speed_mps, config.blocked_time_s)
        self.timeout = TimeoutMonitor(route_timeout_s(self.progress.total, config))
        self.events: list[CriteriaEvent] = []
        self.done = False
        self.reason = ""  # "route_completed", "route_dev", "vehicle_blocked" or "route_timeout"
        self.reasons: list[str] = []  # every route-ending criterion of the last step
        self.distance_driven_m = 0.0
        self.time = 0.0
        self._x = float(self.progress.px[0])
        self._y = float(self.progress.py[0])
        self._finished = False

    # -- per step ------------------------------------------------------------------------------

    def step(
        self,
        t: float,
        x: float,
        y: float,
        speed: float,
        distance: float = 0.0,
        outside_lanes: LanePosition | bool = False,
        contacts: Sequence[Contact] = (),
        red_light_crossings: Sequence[Crossing] = (),
        stop_violations: Sequence[StopViolation] = (),
        yaw: float = 0.0,
    ) -> list[CriteriaEvent]:
        """Feed one simulation step; returns the events new at this step (usually empty).

        Args:
            t: simulated seconds since the route started (the first step is typically 0.05).
            x, y: ego position in the world frame, metres (the bounding-box centre).
            speed: ego speed, m/s (>= 0).
            distance: metres the ego travelled during this step (odometer; used for
                ``distance_driven_m`` and the per-km-driven rates).
            outside_lanes: the ego centre's :class:`LanePosition` (:func:`lane_position`), or
                a bool saying whether it is outside its route lanes at this step.
            contacts: ``(other_id, kind, x, y)`` for every actor overlapping the ego at this step,
                kind in ``"vehicle" | "pedestrian" | "layout" | "static"``, x/y the contact
                point.
            red_light_crossings: ``(light_id, lane_id, state_char, x, y)`` for each light whose
                stop line the ego's tail crosses at this step (:meth:`RouteMap.stop_line_crossings`).
            stop_violations: ``(stop_id, x, y)`` for each stop sign the env decided was run.
            yaw: ego heading, radians CCW from +x (for the wrong-lane rule).

        Every criterion is updated at every step, in the leaderboard's order; when several
        route-ending ones fire at the same step, all their events are recorded, and the status
        follows ``compute_route_statistics``: completed if the route was completed, else the
        last failure in the order timeout, deviation, blocked. After the route has ended
        (``done``) further calls do nothing and return ``[]``.
        """
        if self.done:
            return []
        events: list[CriteriaEvent] = []
        self.time = t
        self._x = x
        self._y = y
        self.distance_driven_m += distance
        progress = self.progress
        progress.step(x, y)
        self.outside_lanes.step(x, y, yaw, outside_lanes, distance)
        self.collisions.step(t, x, y, contacts, events)
        if red_light_crossings:
            self.red_lights.step(t, red_light_crossings, events)
        if stop_violations:
            self.stop_signs.step(t, stop_violations, events)
        deviated = self.in_route.step(x, y)
        blocked = self.blocked.step(t, speed)
        timed_out = self.timeout.step(t)
        ends = []
        if progress.completed:
            ends.append((ROUTE_COMPLETED, "Destination was successfully reached"))
        if timed_out:
            ends.append((ROUTE_TIMEOUT, "Route timeout."))
        if deviated:
            ends.append((ROUTE_DEV, f"Agent deviated from the route at {_at(x, y)}"))
        if blocked:
            ends.append((VEHICLE_BLOCKED, f"Agent got blocked at {_at(x, y)}"))
        if ends:
            self._end(ends, events)
        if events:
            self.events.extend(events)
        return events

    def light_ahead(self, approach_id: str, distance_m: float, signal: str) -> None:
        """Feed the next light on the route, once per step after :meth:`step`
        (:class:`RedLightEncounterMonitor`; the env's ``info["privileged"]["traffic_light"]``)."""
        self.encounters.step(approach_id, distance_m, signal)

    def _end(self, ends: list[tuple[str, str]], events: list[CriteriaEvent]) -> None:
        self.done = True
        self.reasons = [reason for reason, _ in ends]
        self.reason = ROUTE_COMPLETED if self.progress.completed else self.reasons[-1]
        for reason, message in ends:
            events.append(CriteriaEvent(reason, message, self.time, self._x, self._y))
        self._finish_into(events)

    def finish(self) -> list[CriteriaEvent]:
        """End-of-route events (the outside-lanes one), once. Call it when the env stops the
        route for its own reasons; :meth:`step` calls it when a criterion ends the route."""
        events: list[CriteriaEvent] = []
        self._finish_into(events)
        self.events.extend(events)
        return events

    def _finish_into(self, events: list[CriteriaEvent]) -> None:
        if not self._finished:
            self._finished = True
            self.outside_lanes.finish(self.time, self._x, self._y, events)

    # -- state ---------------------------------------------------------------------------------

    @property
    def route_completion(self) -> float:
        """Route completion R in percent (100 once completed)."""
        return self.progress.percentage

    @property
    def route_index(self) -> int:
        """Index of the last dense route point passed."""
        return self.progress.index

    @property
    def completed(self) -> bool:
        return self.progress.completed

    @property
    def ended_early(self) -> bool:
        """The route ended by deviation, blocking or timeout."""
        return self.done and self.reason != ROUTE_COMPLETED

    @property
    def timeout_s(self) -> float:
        return self.timeout.timeout_s

    @property
    def status(self) -> str:
        """The leaderboard status the route would be recorded with now."""
        if self.progress.completed:
            return STATUS_COMPLETED
        return END_STATUS.get(self.reason, STATUS_FAILED)

    def infractions(self) -> dict[str, list[str]]:
        """Messages per leaderboard infraction key, in event order."""
        events = self.events
        if not self._finished:  # a snapshot: include the outside-lanes share so far
            events = events + self.outside_lanes.finish(self.time, self._x, self._y)
        out: dict[str, list[str]] = {key: [] for key in scoring.INFRACTION_KEYS}
        for event in events:
            if event.kind in out:
                out[event.kind].append(event.message)
        return out

    def record(
        self,
        route_id: str,
        index: int,
        duration_game: float,
        duration_system: float,
        status_override: str | None = None,
    ) -> dict:
        """The leaderboard 1.0 route record of this run (see :func:`scoring.route_record`).

        ``status_override`` replaces the status, e.g. ``"Failed - Agent crashed"`` or
        ``"Failed - Simulation crashed"`` (the route keeps the R and P it reached, as in the
        leaderboard).
        It may be called before the route ends (a snapshot of the run so far); it does not end
        the route or issue the outside-lanes event.
        """
        return scoring.route_record(
            route_id=route_id,
            index=index,
            status=status_override or self.status,
            infractions=self.infractions(),
            route_completion=self.route_completion,
            outside_lanes_percentage=self.outside_lanes.percentage,
            route_length=self.route_length,
            duration_game=duration_game,
            duration_system=duration_system,
            distance_driven_m=self.distance_driven_m,
            red_light_encounters=self.encounters.count,
        )
