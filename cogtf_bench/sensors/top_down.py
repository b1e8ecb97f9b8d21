"""A top-down map of the ego's surroundings for people (part of ``render_mode="rgb_array"``).

North-up, centred on the ego: the ground materials of the sensor scene (road, markings,
sidewalks, terrain), the dense route in blue, static objects brown, vehicles red, pedestrians
yellow, the ego green.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import cv2
import numpy as np

from cogtf_bench.geometry import Box, box_corners
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.world.actors import KIND_PEDESTRIAN, ActorSnapshot
from cogtf_bench.world.ego import EgoState, EgoVehicleConfig

# Colours of the ground materials (terrain, road, sidewalk, white, yellow, crosswalk, stop line).
MATERIAL_COLOURS = np.array(
    [[70, 100, 55], [85, 85, 88], [165, 160, 155], [235, 235, 235], [225, 190, 40], [225, 225, 225],
     [245, 245, 245]], dtype=np.uint8,
)  # fmt: skip
ROUTE_COLOUR = (60, 120, 230)
LAYOUT_COLOUR = (140, 100, 70)
VEHICLE_COLOUR = (220, 50, 50)
PEDESTRIAN_COLOUR = (240, 220, 40)
EGO_COLOUR = (40, 200, 60)
_SHIFT = 3


class GroundLookup(Protocol):
    """A raster of ground materials (:class:`cogtf_bench.sensors.scene.GroundMap`)."""

    def lookup(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Material index at world points (m), the shape of ``x``."""
        ...


class StaticObjects(Protocol):
    """Static roadside objects: ``boxes`` (N, 5) ``(cx, cy, yaw, half_length, half_width)`` in
    the world frame and their ``ids`` (:class:`cogtf_bench.world.layout.StaticLayout`, the
    highway scene's roadside objects)."""

    boxes: np.ndarray
    ids: Sequence[str]

    def within(self, x: float, y: float, radius: float) -> np.ndarray:
        """Indices of objects within ``radius`` m of (x, y)."""
        ...

    def overlapping(self, box: Box) -> Sequence[int] | np.ndarray:
        """Indices of objects whose footprint overlaps ``box``."""
        ...


class TopDownScene(Protocol):
    """What the top-down map (and the environment core's contacts) read of a sensor scene."""

    ground: GroundLookup
    layout: StaticObjects


def render_top_down(
    scene: TopDownScene,
    route: DenseRoute,
    ego: EgoState,
    actors: ActorSnapshot,
    ego_config: EgoVehicleConfig,
    size: int = 256,
    metres: float = 64.0,
) -> np.ndarray:
    """An RGB uint8 image (size, size, 3) covering ``metres`` × ``metres`` around the ego."""
    scale = size / metres
    offsets = (np.arange(size) + 0.5 - size / 2) / scale
    xs = ego.x + offsets[None, :]
    ys = ego.y - offsets[:, None]
    image = MATERIAL_COLOURS[
        scene.ground.lookup(np.broadcast_to(xs, (size, size)), np.broadcast_to(ys, (size, size)))
    ]
    image = np.ascontiguousarray(image)

    def to_pixels(points: np.ndarray) -> np.ndarray:
        px = (points[:, 0] - ego.x) * scale + size / 2
        py = size / 2 - (points[:, 1] - ego.y) * scale
        return np.round(np.stack([px, py], 1) * (1 << _SHIFT)).astype(np.int32)

    cv2.polylines(
        image, [to_pixels(route.points)], False, ROUTE_COLOUR, 2, cv2.LINE_AA, shift=_SHIFT
    )
    layout = scene.layout
    for index in layout.within(ego.x, ego.y, metres):
        corners = box_corners(tuple(layout.boxes[index]))
        cv2.fillConvexPoly(image, to_pixels(corners), LAYOUT_COLOUR, cv2.LINE_AA, shift=_SHIFT)
    for i in range(len(actors)):
        colour = PEDESTRIAN_COLOUR if actors.kinds[i] == KIND_PEDESTRIAN else VEHICLE_COLOUR
        corners = box_corners(tuple(actors.boxes[i]))
        cv2.fillConvexPoly(image, to_pixels(corners), colour, cv2.LINE_AA, shift=_SHIFT)
    ego_box = (ego.x, ego.y, ego.yaw, 0.5 * ego_config.length, 0.5 * ego_config.width)
    cv2.fillConvexPoly(
        image, to_pixels(box_corners(ego_box)), EGO_COLOUR, cv2.LINE_AA, shift=_SHIFT
    )
    return image
