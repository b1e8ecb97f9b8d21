"""The high-level navigation command (docs/design.md §3 ``command``).

Values follow docs/conventions.md "Road options". CARLA's ``agents.navigation.local_planner.RoadOption`` uses the
same names with values one higher (VOID=-1, LEFT=1, ..., CHANGELANERIGHT=6), so
``carla_value = int(option) + 1``; TransFuser's one-hot command is ``one_hot(carla_value - 1)``,
i.e. exactly our value.
"""

from __future__ import annotations

from enum import IntEnum


class RoadOption(IntEnum):
    """What the route asks for at a point: turn at a junction, follow the lane, change lanes."""

    LEFT = 0
    RIGHT = 1
    STRAIGHT = 2
    LANE_FOLLOW = 3
    CHANGE_LANE_LEFT = 4
    CHANGE_LANE_RIGHT = 5

    @property
    def carla_value(self) -> int:
        """The value CARLA's RoadOption enum gives the same command."""
        return int(self) + 1


# SUMO connection direction → the option on that connection's internal lanes. A turnaround ("t")
# counts as a left turn (right-hand traffic), partial turns ("L", "R") as turns.
DIRECTION_TO_OPTION = {
    "s": RoadOption.STRAIGHT,
    "l": RoadOption.LEFT,
    "L": RoadOption.LEFT,
    "t": RoadOption.LEFT,
    "r": RoadOption.RIGHT,
    "R": RoadOption.RIGHT,
}
