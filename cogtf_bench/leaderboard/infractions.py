"""The leaderboard 1.0 infractions, declared once: key, penalty, checkpoint label, report legend.

Every other place derives from :data:`INFRACTIONS`: the route record's ``infractions`` keys and
their order (``RouteRecord``), the penalty factors (``PENALTY_*``), the checkpoint's ``labels``
(:mod:`cogtf_bench.leaderboard.scoring`), the criteria's event kinds (:mod:`cogtf_bench.leaderboard.criteria`), the
expert's summary and the report's breakdown. A new infraction criterion is one entry here and
its monitor in criteria.py.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Infraction:
    """One infraction key of the route record.

    ``penalty``: the factor per occurrence (``PENALTY_*``), None where none applies
    (outside route lanes is applied as ``1 - percentage / 100``; a deviation, timeout or block
    ends the route, which lowers R). ``label``: the checkpoint's ``labels`` entry. ``legend``:
    the report's breakdown label, None where the breakdown leaves it out.
    """

    key: str
    label: str
    penalty: float | None = None
    legend: str | None = None


COLLISIONS_PEDESTRIAN = "collisions_pedestrian"
COLLISIONS_VEHICLE = "collisions_vehicle"
COLLISIONS_LAYOUT = "collisions_layout"
RED_LIGHT = "red_light"
STOP_INFRACTION = "stop_infraction"
OUTSIDE_ROUTE_LANES = "outside_route_lanes"
ROUTE_DEV = "route_dev"
ROUTE_TIMEOUT = "route_timeout"
VEHICLE_BLOCKED = "vehicle_blocked"

# In the leaderboard's RouteRecord order (the record's keys, the checkpoint's values).
INFRACTIONS = (
    Infraction(COLLISIONS_PEDESTRIAN, "Collisions with pedestrians", 0.50, "collision: pedestrian"),
    Infraction(COLLISIONS_VEHICLE, "Collisions with vehicles", 0.60, "collision: vehicle"),
    Infraction(COLLISIONS_LAYOUT, "Collisions with layout", 0.65, "collision: layout"),
    Infraction(RED_LIGHT, "Red lights infractions", 0.70, "red light"),
    Infraction(STOP_INFRACTION, "Stop sign infractions", 0.80),
    Infraction(OUTSIDE_ROUTE_LANES, "Off-road infractions"),
    Infraction(ROUTE_DEV, "Route deviations", None, "off-route"),
    Infraction(ROUTE_TIMEOUT, "Route timeouts", None, "timeout"),
    Infraction(VEHICLE_BLOCKED, "Agent blocked", None, "blocked"),
)

INFRACTION_KEYS = tuple(infraction.key for infraction in INFRACTIONS)
PENALTIES = {i.key: i.penalty for i in INFRACTIONS if i.penalty is not None}
COLLISION_KEYS = (COLLISIONS_PEDESTRIAN, COLLISIONS_VEHICLE, COLLISIONS_LAYOUT)

# The criteria's event for a completed route (not an infraction: no list in the record).
ROUTE_COMPLETED = "route_completed"
