"""The one place where highway-env's frame is converted to ours (docs/design.md §3).

highway-env draws on a screen: x east, y SOUTH, and headings grow clockwise as seen from above
(it is a right-handed frame viewed with y pointing down). cogtf-bench's world frame is x east,
y north, yaw counter-clockwise from +x. Mirroring y maps one onto the other and keeps the picture:
a point (x, y_he) is (x, -y_he) here and a heading h_he is the yaw -h_he. Lateral lane offsets
flip too: highway-env's positive lateral coordinate is to the driver's RIGHT.

Vehicle positions in highway-env are box centres already, as ours are.
"""

from __future__ import annotations

import math

import numpy as np


def wrap_angle(angle: float) -> float:
    """An angle wrapped to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def to_world(x_he: float, y_he: float) -> tuple[float, float]:
    """A highway-env position (m, y south) in the world frame (m, y north)."""
    return float(x_he), -float(y_he)


def to_highway(x: float, y: float) -> np.ndarray:
    """A world position (m, y north) as a highway-env position array (m, y south)."""
    return np.array([x, -y], dtype=np.float64)


def heading_to_yaw(heading: float) -> float:
    """A highway-env heading (rad, clockwise on the map) as a yaw (rad, counter-clockwise)."""
    return wrap_angle(-float(heading))


def yaw_to_heading(yaw: float) -> float:
    """A yaw (rad, counter-clockwise) as a highway-env heading (rad, clockwise on the map)."""
    return wrap_angle(-float(yaw))


def points_to_world(points_he: np.ndarray) -> np.ndarray:
    """(N, 2) highway-env positions as (N, 2) world positions."""
    points = np.array(points_he, dtype=np.float64).reshape(-1, 2)
    points[:, 1] *= -1.0
    return points
