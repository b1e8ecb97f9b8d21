"""The example frames of docs/images/: one Town05 pose under five weathers, and its labels.

    python -m cogtf_bench.sensors.examples docs/images

The pose: the start of the longest straight two-lane road stretch of Town05, in its right lane,
with a bus in the left lane ahead, a car ahead in the ego's lane, a cyclist, pedestrians on the
sidewalk, and every traffic light red. Full 400 × 300 frames (no crop).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import cv2
import numpy as np

from cogtf_bench.atomic_files import write_bytes_atomic
from cogtf_bench.resources import envs_dir
from cogtf_bench.sensors.camera import Camera, CameraConfig, semantic_palette
from cogtf_bench.sensors.scene import LAMP_RED, StaticScene, dynamic_boxes, standing_actors
from cogtf_bench.sensors.weather import weather_preset
from cogtf_bench.world.actors import KIND_BICYCLE, KIND_PEDESTRIAN, KIND_VEHICLE, ActorSnapshot

EXAMPLE_WEATHERS = {
    "camera_day.png": "ClearNoon",
    "camera_sunset.png": "ClearSunset",
    "camera_night.png": "ClearNight",
    "camera_fog.png": "FoggyNoon",
    "camera_rain.png": "HardRainNoon",
}


def example_pose(scene: StaticScene) -> tuple[tuple[float, float, float], ActorSnapshot]:
    """The ego pose (x, y, yaw) and the actors of the example frames."""
    network = scene.network
    best = None
    for lane in network.lanes:
        if lane.function or not lane.allows_passenger:
            continue
        drive = [o.lane_index for o in network.edge_lanes(lane.edge_id) if o.allows_passenger]
        if lane.lane_index != min(drive) or lane.lane_index + 1 not in drive:
            continue  # the rightmost of at least two driving lanes
        shape = np.asarray(lane.shape, np.float64)
        steps = np.hypot(*np.diff(shape, axis=0).T)
        i = int(np.argmax(steps))
        if best is None or steps[i] > best[0]:
            best = (steps[i], shape[i], shape[i + 1], lane.width)
    _, p, q, width = best
    yaw = math.atan2(q[1] - p[1], q[0] - p[0])
    c, s = math.cos(yaw), math.sin(yaw)

    def at(ahead: float, left: float) -> tuple[float, float]:
        return p[0] + c * ahead - s * left, p[1] + s * ahead + c * left

    actors = [  # (id, type, kind, ahead m, left m, yaw offset rad)
        ("bus0", "bus", KIND_VEHICLE, 14.0, width, 0.0),
        ("car0", "car_sedan", KIND_VEHICLE, 24.0, 0.0, 0.0),
        ("bike0", "bicycle", KIND_BICYCLE, 12.0, -0.25 * width, 0.0),
        ("ped0", "pedestrian", KIND_PEDESTRIAN, 10.0, -0.5 * width - 2.5, math.pi / 2),
        ("ped1", "pedestrian", KIND_PEDESTRIAN, 16.0, -0.5 * width - 3.2, 0.0),
    ]
    snapshot = standing_actors(
        [(actor_id, type_name, kind, *at(ahead, left), yaw + turn)
         for actor_id, type_name, kind, ahead, left, turn in actors]
    )  # fmt: skip
    return (*at(-4.0, 0.0), yaw), snapshot


def write_examples(out_dir: Path, town: str = "Town05") -> list[Path]:
    """Render the example frames into ``out_dir``; returns the files written."""
    folder = envs_dir() / town
    scene = StaticScene.for_town(folder / f"{town}.net.xml", folder / "layout.json")
    camera = Camera(CameraConfig(crop=None), scene)
    pose, actors = example_pose(scene)
    dynamic = dynamic_boxes(actors)
    lamps = np.full(len(scene.heads), LAMP_RED, np.uint8)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for name, weather in EXAMPLE_WEATHERS.items():
        frame = camera.render(*pose, dynamic, lamps, weather_preset(weather))
        written.append(_write_png(out_dir / name, frame.rgb))
        if weather == "ClearNoon":
            labels = semantic_palette()[frame.semantic]
    written.append(_write_png(out_dir / "camera_semantic.png", labels))
    return written


def _write_png(path: Path, rgb: np.ndarray) -> Path:
    _, data = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    return write_bytes_atomic(path, data.tobytes())


if __name__ == "__main__":
    for written_path in write_examples(Path(sys.argv[1] if len(sys.argv) > 1 else "docs/images")):
        print(written_path)
