"""How far before its stop line a car loses its own traffic-light head from the camera crop.

For every ``traffic_light`` head of a town's layout, the ego drives along the centre line of the
head's rightmost controlled lane towards the stop line (the lane's end); at each distance ``d``
(m, ego's front bumper to the stop line) the head's centre (``x, y`` of the layout object at
``head_height``) is projected with the front camera (:meth:`cogtf_bench.sensors.camera.Camera.
project`, the 256 px crop, or another camera such as the TL view's). The answer per head is the distance below which the head is out of
the crop (the smallest ``d`` such that it is inside for every ``d' ≥ d`` up to ``far``): a car
waiting at the line (``d`` ≈ 0–2 m) sees its light only when that distance is below that.
Pure geometry: occlusion by other objects is not considered.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from cogtf_bench.sensors.camera import Camera, CameraConfig
from cogtf_bench.sensors.scene import StaticScene
from cogtf_bench.world.ego import EgoVehicleConfig
from cogtf_bench.world.road_network import RoadNetwork


def _pose_before_end(shape: np.ndarray, back: float) -> tuple[float, float, float]:
    """(x, y, heading) ``back`` metres before the end of a polyline (clamped at its start)."""
    steps = np.diff(shape, axis=0)
    lengths = np.hypot(*steps.T)
    cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
    s = max(cumulative[-1] - back, 0.0)
    k = min(int(np.searchsorted(cumulative, s, side="right")) - 1, len(steps) - 1)
    t = (s - cumulative[k]) / max(lengths[k], 1e-9)
    x, y = shape[k] + t * steps[k]
    return float(x), float(y), math.atan2(steps[k][1], steps[k][0])


def head_leave_distances(
    net_path: str | Path,
    layout_path: str | Path,
    far: float = 30.0,
    step: float = 0.1,
    camera: CameraConfig | None = None,
) -> list[float]:
    """Per head (layout order): the distance (m) before the stop line at which it leaves the
    image of ``camera`` (default: the 256 px crop; 0.0 when it stays in view up to the line)."""
    network = RoadNetwork.load(net_path)
    objects = json.loads(Path(layout_path).read_text(encoding="utf-8"))["objects"]
    camera = Camera(camera or CameraConfig(), StaticScene.for_town(net_path, layout_path))
    h, w = camera.config.size
    half = EgoVehicleConfig().length / 2
    result = []
    for head in (o for o in objects if o["kind"] == "traffic_light"):
        shape = network.lane(head["lanes"][0]).shape
        point = np.array([[head["x"], head["y"], head["head_height"]]])
        leave = 0.0
        for d in np.arange(far, -1e-9, -step):
            x, y, yaw = _pose_before_end(shape, float(d) + half)
            pixels, depths = camera.project(x, y, yaw, point)
            (u, v), depth = pixels[0], depths[0]
            if not (depth > camera.config.near and 0 <= u < w and 0 <= v < h):
                leave = float(d)
                break
        result.append(round(leave, 1))
    return result


def summary(distances: list[float]) -> str:
    """One line: count, median, min, max, and how many stay visible down to 2 m."""
    a = np.asarray(distances)
    return (f"{len(a)} heads: leaves the crop at median {np.median(a):.1f} m before the stop line "
            f"(min {a.min():.1f}, max {a.max():.1f}); visible at 2 m: {int((a < 2.0).sum())}")  # fmt: skip


if __name__ == "__main__":  # python -m cogtf_bench.benchmarks.head_visibility NET LAYOUT
    import sys

    print(summary(head_leave_distances(sys.argv[1], sys.argv[2])))
