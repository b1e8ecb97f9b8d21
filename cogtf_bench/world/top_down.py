"""A top-down map of the ego's surroundings for people (``render_mode="rgb_array"``).

North-up, centred on the ego: lanes grey, junctions darker, sidewalks light, the dense route blue,
buildings and props brown, vehicles red, pedestrians yellow, the ego green.
"""

from __future__ import annotations

import cv2
import numpy as np

from cogtf_bench.geometry import box_corners
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.world.ego import EgoState, EgoVehicleConfig
from cogtf_bench.world.layout import StaticLayout
from cogtf_bench.world.road_network import JUNCTION, OFF_ROAD, RoadNetwork
from cogtf_bench.world.simulation import KIND_PEDESTRIAN, ActorSnapshot

_COLOURS = {
    "off_road": (70, 90, 60),
    "lane": (110, 110, 110),
    "junction": (90, 90, 95),
    "sidewalk": (170, 165, 160),
    "route": (60, 120, 230),
    "layout": (140, 100, 70),
    "vehicle": (220, 50, 50),
    "pedestrian": (240, 220, 40),
    "ego": (40, 200, 60),
}


def render_top_down(
    network: RoadNetwork,
    layout: StaticLayout,
    route: DenseRoute,
    ego: EgoState,
    actors: ActorSnapshot,
    ego_config: EgoVehicleConfig,
    size: int = 320,
    metres: float = 80.0,
) -> np.ndarray:
    """An RGB uint8 image (size, size, 3) covering ``metres`` × ``metres`` around the ego."""
    scale = size / metres
    cols = np.arange(size)
    xs = ego.x + (cols + 0.5 - size / 2) / scale
    ys = ego.y - (cols + 0.5 - size / 2) / scale
    image = np.empty((size, size, 3), np.uint8)
    image[:] = _COLOURS["off_road"]
    # Sample the lane raster on a coarse grid (cheap enough for a human-facing view).
    for row, y in enumerate(ys):
        for col in range(0, size, 1):
            lane = network.lane_at(float(xs[col]), float(y))
            if lane == JUNCTION:
                image[row, col] = _COLOURS["junction"]
            elif lane != OFF_ROAD:
                image[row, col] = _COLOURS["lane"]
            elif network.is_sidewalk_at(float(xs[col]), float(y)):
                image[row, col] = _COLOURS["sidewalk"]

    def to_pixels(points: np.ndarray) -> np.ndarray:
        px = (points[:, 0] - ego.x) * scale + size / 2
        py = size / 2 - (points[:, 1] - ego.y) * scale
        return np.round(np.stack([px, py], 1) * 8).astype(np.int32)

    cv2.polylines(
        image, [to_pixels(route.points)], False, _COLOURS["route"], 2, cv2.LINE_AA, shift=3
    )
    for index in layout.within(ego.x, ego.y, metres):
        corners = box_corners(tuple(layout.boxes[index]))
        cv2.fillConvexPoly(image, to_pixels(corners), _COLOURS["layout"], cv2.LINE_AA, shift=3)
    for i in range(len(actors)):
        colour = (
            _COLOURS["pedestrian"] if actors.kinds[i] == KIND_PEDESTRIAN else _COLOURS["vehicle"]
        )
        cv2.fillConvexPoly(
            image, to_pixels(box_corners(tuple(actors.boxes[i]))), colour, cv2.LINE_AA, shift=3
        )
    ego_box = (ego.x, ego.y, ego.yaw, 0.5 * ego_config.length, 0.5 * ego_config.width)
    cv2.fillConvexPoly(
        image, to_pixels(box_corners(ego_box)), _COLOURS["ego"], cv2.LINE_AA, shift=3
    )
    return image
