"""CARLA leaderboard 1.0 route criteria as plain Python, fed once per simulation step.

The environment computes the raw facts of each 0.05 s step (ego position and speed, the actors
overlapping the ego, stop lines crossed, whether the ego is outside its route lanes) and passes
them to :meth:`RouteCriteria.step`, which returns the events that happened at that step. At the
end :meth:`RouteCriteria.record` gives the leaderboard 1.0 route record (see
:mod:`cogtf_bench.scoring`).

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
:class:`TimeoutMonitor`    the route's ``Timeout`` behaviour           yes (route_timeout)
=========================  ==========================================  =======================

Frames and units: world frame x/y in metres (DESIGN.md §3), time in simulated seconds since
the route started, speed in m/s. Messages use the leaderboard's wording, coordinates rounded to
3 decimals, z always 0.0 (the stand-in towns are flat).

Where this file departs from scenario_runner, or where its behaviour was ambiguous, the docstring
of the monitor says so. The per-step path uses plain floats and lists (no numpy): about
7 µs per step when nothing happens, 11 µs with a contact (measured on the dev machine).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cogtf_bench import scoring
from cogtf_bench.configuration import ConfigError

# Leaderboard infraction keys (the record's "infractions" dict), plus the completion event.
COLLISIONS_LAYOUT = "collisions_layout"
COLLISIONS_PEDESTRIAN = "collisions_pedestrian"
COLLISIONS_VEHICLE = "collisions_vehicle"
RED_LIGHT = "red_light"
STOP_INFRACTION = "stop_infraction"
OUTSIDE_ROUTE_LANES = "outside_route_lanes"
ROUTE_DEV = "route_dev"
ROUTE_TIMEOUT = "route_timeout"
VEHICLE_BLOCKED = "vehicle_blocked"
ROUTE_COMPLETED = "route_completed"

# Contact kinds the env reports -> infraction key. "vehicle" covers cars, trucks, bicycles and
# motorcycles (CARLA's "vehicle.*" blueprints); "layout" covers buildings, poles, props and parked
# cars that are part of the static layout (CARLA's "static.*"/"traffic.*").
COLLISION_KINDS = {
    "vehicle": COLLISIONS_VEHICLE,
    "pedestrian": COLLISIONS_PEDESTRIAN,
    "layout": COLLISIONS_LAYOUT,
}

# SUMO link states that mean "red" for the ego: 'r' red and 'u' red-yellow (SUMO's "about to
# turn green": vehicles must still stop). 'y'/'Y' yellow is not an infraction (CARLA only
# penalises TrafficLightState.Red); 'G'/'g' green, 's' green-with-stop, 'o'/'O' off are not red.
RED_STATES = frozenset("ru")

# The status strings live in scoring (the record format); re-exported for the environment.
STATUS_COMPLETED = scoring.STATUS_COMPLETED
STATUS_FAILED = scoring.STATUS_FAILED
STATUS_DEVIATED = scoring.STATUS_DEVIATED
STATUS_BLOCKED = scoring.STATUS_BLOCKED
STATUS_TIMED_OUT = scoring.STATUS_TIMED_OUT
STATUS_SIMULATION_CRASHED = scoring.STATUS_SIMULATION_CRASHED
STATUS_AGENT_CRASHED = scoring.STATUS_AGENT_CRASHED

# Route end reason -> the leaderboard's status string ("Failed - " + failure).
END_STATUS = {
    ROUTE_DEV: STATUS_DEVIATED,
    VEHICLE_BLOCKED: STATUS_BLOCKED,
    ROUTE_TIMEOUT: STATUS_TIMED_OUT,
}

Contact = tuple[str, str, float, float]  # (other_id, kind, x, y): an actor overlapping the ego
Crossing = tuple[str, str, str, float, float]  # (tls_id, lane_id, state_char, x, y)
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

    Timeout: ``seconds_per_metre * dense route length + timeout_offset_s`` (0.8 s/m + 5 s is
    TransFuser's evaluation setting, DESIGN.md §5).
    """

    seconds_per_metre: float = 0.8
    timeout_offset_s: float = 5.0
    # RouteCompletionTest: window of route points examined after the current one. The
    # leaderboard uses 2; 4 keeps track up to 80 m/s at 20 Hz with 1 m spacing and catches up
    # quickly after a lag on curves.
    completion_window: int = 4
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
    # A red crossing of the light counted last is ignored until the ego has progressed this far
    # along the route (one count per passage; see RedLightMonitor).
    red_light_passage_m: float = 50.0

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
        for name in ("completion_window", "deviation_window"):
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
            "red_light_passage_m",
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
       since that collision was registered;
    3. each contact, in the order given: ignored if its actor id equals the last registered id,
       or if the ego is within ``min_area`` (3 m, inclusive) of a registered location; otherwise
       it is a collision, the ego location is registered and the id remembered.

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
            self.last_id = other_id
            self.last_time = t
            self.count += 1
            message = (
                f"Agent collided against object with type={kind} and id={other_id} at {_at(x, y)}"
            )
            events.append(CriteriaEvent(key, message, t, x, y, other_id, kind, cx, cy))
        return events


class RedLightMonitor:
    """Red-light infractions from the stop-line crossings the environment detects.

    A crossing counts when the SUMO state of the link the ego takes is red (``'r'``) or
    red-yellow (``'u'``); yellow is not an infraction, as in CARLA. The leaderboard ignores a
    red light whose id equals the last one run, forever; that merges a genuine second passage on
    a route that loops back through a junction. Here a crossing of the same ``tls_id`` as the
    last counted one is ignored only until the ego has progressed ``passage_m`` metres along the
    route since it was counted; that still counts one per passage when the ego crosses two stop
    lines of one light (e.g. changing lanes at the line).
    """

    def __init__(self, passage_m: float = 50.0):
        self._passage_m = passage_m
        self.last_id: str | None = None
        self._last_progress = 0.0
        self.count = 0

    def step(
        self,
        t: float,
        progress_m: float,
        crossings: Sequence[Crossing],
        events: list[CriteriaEvent] | None = None,
    ) -> list[CriteriaEvent]:
        """``progress_m``: metres of route passed so far (for the passage rule)."""
        if events is None:
            events = []
        for tls_id, _lane_id, state, x, y in crossings:
            if state not in RED_STATES:
                continue
            if tls_id == self.last_id and progress_m - self._last_progress < self._passage_m:
                continue
            self.last_id = tls_id
            self._last_progress = progress_m
            self.count += 1
            events.append(
                CriteriaEvent(
                    RED_LIGHT,
                    f"Agent ran a red light {tls_id} at {_at(x, y)}",
                    t,
                    x,
                    y,
                    tls_id,
                    "traffic_light",
                )
            )
        return events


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

    The environment says each step whether the ego is outside its route lanes (off the drivable
    area, or on a lane that is not the route's / drives the wrong way). As in scenario_runner
    the distances are *route progress*, not odometer distance: the metres of route passed at a
    step count as "outside" when the ego is outside at that step, and the percentage is
    ``outside / route distance completed * 100`` (the leaderboard's denominator is the completed
    route, not the whole route length; its message says "% of the completed route"). The single
    event is issued when the route ends (``finish``), and the penalty factor is
    ``1 - percentage / 100``. The odometer distance outside is kept too (``outside_odometer_m``)
    for diagnostics.
    """

    def __init__(self):
        self.total_m = 0.0
        self.outside_m = 0.0
        self.outside_odometer_m = 0.0

    @property
    def percentage(self) -> float:
        return 100.0 * self.outside_m / self.total_m if self.total_m > 0 else 0.0

    def step(self, progress_delta_m: float, distance_m: float, outside: bool) -> None:
        self.total_m += progress_delta_m
        if outside:
            self.outside_m += progress_delta_m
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
    """The route's ``Timeout`` behaviour: times out when ``t > timeout_s``."""

    def __init__(self, timeout_s: float):
        self.timeout_s = timeout_s

    def step(self, t: float) -> bool:
        return t > self.timeout_s


# --------------------------------------------------------------------------------------------
# The composite the environment uses.
# --------------------------------------------------------------------------------------------


class RouteCriteria:
    """All leaderboard 1.0 criteria of one route run.

    ``points`` (N, 2) and ``cumulative`` (N,) are the dense (1 m) route in world metres.
    ``route_length`` is the record's ``meta.route_length`` (the leaderboard computes it along the
    route's keypoints; pass the value to report, default the dense length). The timeout uses the
    dense length: ``config.seconds_per_metre * cumulative[-1] + config.timeout_offset_s``.

    Call :meth:`step` once per simulation step; when the env stops a route that no criterion
    ended, call :meth:`finish` for the end-of-route event; :meth:`record` gives the record.
    """

    def __init__(
        self,
        points: np.ndarray,
        cumulative: np.ndarray,
        route_length: float | None = None,
        config: CriteriaConfig | None = None,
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
        self.red_lights = RedLightMonitor(config.red_light_passage_m)
        self.stop_signs = StopSignMonitor()
        self.outside_lanes = OutsideLanesMonitor()
        self.in_route = InRouteMonitor(
            self.progress,
            config.deviation_window,
            config.deviation_distance_m,
            config.deviation_safe_distance_m,
            config.deviation_max_percentage,
        )
        self.blocked = BlockedMonitor(config.blocked_speed_mps, config.blocked_time_s)
        self.timeout = TimeoutMonitor(
            config.seconds_per_metre * self.progress.total + config.timeout_offset_s
        )
        self.events: list[CriteriaEvent] = []
        self.done = False
        self.reason = ""  # "route_completed", "route_dev", "vehicle_blocked" or "route_timeout"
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
        outside_lanes: bool = False,
        contacts: Sequence[Contact] = (),
        red_light_crossings: Sequence[Crossing] = (),
        stop_violations: Sequence[StopViolation] = (),
    ) -> list[CriteriaEvent]:
        """Feed one simulation step; returns the events new at this step (usually empty).

        Args:
            t: simulated seconds since the route started (the first step is typically 0.05).
            x, y: ego position in the world frame, metres (the bounding-box centre).
            speed: ego speed, m/s (>= 0).
            distance: metres the ego travelled during this step (odometer; used for
                ``distance_driven_m`` and the per-km rates).
            outside_lanes: whether the ego is outside its route lanes at this step.
            contacts: ``(other_id, kind, x, y)`` for every actor overlapping the ego at this step,
                kind in ``"vehicle" | "pedestrian" | "layout"``, x/y the contact point.
            red_light_crossings: ``(tls_id, lane_id, state_char, x, y)`` for each stop line the
                ego crossed at this step, state_char the SUMO state of the link it takes and x/y
                the position to report (stop line or signal).
            stop_violations: ``(stop_id, x, y)`` for each stop sign the env decided was run.

        After the route has ended (``done``) further calls do nothing and return ``[]``.
        """
        if self.done:
            return []
        events: list[CriteriaEvent] = []
        self.time = t
        self._x = x
        self._y = y
        self.distance_driven_m += distance
        self.collisions.step(t, x, y, contacts, events)
        progress = self.progress
        delta = progress.step(x, y)
        self.outside_lanes.step(delta, distance, outside_lanes)
        if red_light_crossings:
            self.red_lights.step(
                t, progress.cumulative[progress.index], red_light_crossings, events
            )
        if stop_violations:
            self.stop_signs.step(t, stop_violations, events)
        # The in-route tracker follows the ego even after completion is decided, but a completed
        # route ends as completed (the leaderboard's status says "Completed" when the target was
        # reached, whatever else happened at that tick).
        deviated = self.in_route.step(x, y)
        if progress.completed:
            self._end(ROUTE_COMPLETED, "Destination was successfully reached", events)
        elif deviated:
            self._end(ROUTE_DEV, f"Agent deviated from the route at {_at(x, y)}", events)
        elif self.blocked.step(t, speed):
            self._end(VEHICLE_BLOCKED, f"Agent got blocked at {_at(x, y)}", events)
        elif self.timeout.step(t):
            self._end(ROUTE_TIMEOUT, "Route timeout.", events)
        if events:
            self.events.extend(events)
        return events

    def _end(self, reason: str, message: str, events: list[CriteriaEvent]) -> None:
        self.done = True
        self.reason = reason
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
        ``"Failed - Simulation crashed"`` (crashed routes score 0, see :mod:`scoring`).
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
        )
