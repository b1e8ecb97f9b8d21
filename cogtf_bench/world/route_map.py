"""The map queries the leaderboard criteria need, as a small interface (no simulator here).

CARLA's criteria ask its map where the ego is (``map.get_waypoint``) and which traffic-light
stop lines its tail crosses; :mod:`cogtf_bench.leaderboard.criteria` takes those answers as facts and never
reads a road network itself. A backend answers them through a :class:`RouteMap`: the SUMO towns
with :class:`cogtf_bench.world.sumo_route_map.SumoRouteMap`; a test with a fake one. Frames and
units: world frame x/y in metres, yaw in radians CCW from +x (docs/conventions.md).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Protocol

# SUMO link states that mean "red" for the ego: 'r' red and 'u' red-yellow (SUMO's "about to
# turn green": vehicles must still stop). 'y'/'Y' yellow is not an infraction (CARLA only
# penalises TrafficLightState.Red); 'G'/'g' green, 's' green-with-stop, 'o'/'O' off are not red.
RED_STATES = frozenset("ru")

# (light_id, lane_id, state_char, x, y): a light whose stop line the ego's tail crossed at this
# step, the signal its lane shows the ego, and the point the red-light message reports.
Crossing = tuple[str, str, str, float, float]


@dataclass(frozen=True, slots=True)
class LanePosition:
    """Where the ego's centre is on the road network, as ``OutsideRouteLanesTest`` reads it from
    ``map.get_waypoint(location, project_to_road=True)``.

    ``lane_id`` is the nearest driving lane ("" inside a junction), ``lane_yaw`` its direction
    at the projection (radians CCW from +x), ``outside`` whether the centre is farther than
    ``lane_width / 2 + allowance`` from that lane's centre line. ``joins_roads``: the junction
    is a node that only joins two roads (a bend or a change of road, where CARLA's map has a
    plain road change, no junction).
    """

    lane_id: str
    is_junction: bool
    lane_yaw: float
    outside: bool
    joins_roads: bool = False


class RouteMap(Protocol):
    """The map answers the criteria's facts come from (see the module docstring)."""

    def lane_position(self, x: float, y: float, allowed_m: float = 1.3) -> LanePosition:
        """The :class:`LanePosition` of the point (x, y); ``allowed_m`` beyond half the lane
        width still counts as on the lane."""
        ...

    def lanes_continue(self, lane_a: str, lane_b: str) -> bool:
        """Whether the two lanes carry one direction of traffic on from one road to the next
        (across a node that only joins two roads)."""
        ...

    def stop_line_crossings(
        self,
        x: float,
        y: float,
        yaw: float,
        half_length: float,
        signals: Callable[[str], str],
        route_links: Mapping[str, int],
    ) -> list[Crossing]:
        """The lights whose stop line the ego's tail (the segment ``0.8 * half_length`` to
        ``half_length + 1 m`` behind the centre at (x, y), heading ``yaw``) crosses now, with the
        signal its lane shows: ``signals(tls_id)`` is a signal's state string, ``route_links``
        the link the route takes from each lane it enters a signal on."""
        ...
