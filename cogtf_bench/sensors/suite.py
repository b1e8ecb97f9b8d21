"""The sensor suite of an environment: which sensors render, and rendering them once per step.

``SensorsConfig.observations`` are rendered every step into the observation (``rgb``,
``lidar``); ``labels`` go into ``info["privileged"]`` every step (``semantic``, ``depth``,
``traffic_light_boxes``); ``lidar_points`` puts the raw sweep into ``info["lidar_points"]``.
With ``tl_view`` set, ``tl_view`` (the TL view image, sensors/tl_view.py) and ``tl_view_boxes``
(the heads' boxes in its pixels) can be asked for too. Anything else is rendered only on request
(:meth:`SensorSuite.render`, which data collection calls on recorded ticks only), so sensors
nobody reads cost nothing.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal, get_args

import numpy as np
from gymnasium import spaces

from cogtf_bench.configuration import ConfigError
from cogtf_bench.sensors.camera import Camera, CameraConfig
from cogtf_bench.sensors.lidar import Lidar, LidarConfig
from cogtf_bench.sensors.scene import StaticScene, dynamic_boxes
from cogtf_bench.sensors.tl_view import TLViewConfig, tl_view_camera
from cogtf_bench.sensors.weather import (
    EVALUATION_WEATHER,
    WEATHER_PRESETS,
    Weather,
    random_training_weather,
    weather_preset,
)
from cogtf_bench.world.actors import ActorSnapshot
from cogtf_bench.world.ego import EgoState

# The sensor vocabulary, declared here only (agent_api, env_core, evaluation and the benchmarks
# derive theirs from it). A new sensor: its name in SensorObservation (or LabelOutput), its space
# in sensor_spaces, its rendering in SensorSuite.render, and its CARLA icon in SENSOR_ICONS.
# Rendered into the observation every step where ``SensorsConfig.observations`` names them;
# ``tl_view`` (the TL view image, sensors/tl_view.py) only where ``sensors.tl_view`` is set and
# named (a model agent whose TL detector reads the view asks for it), never by default.
SensorObservation = Literal["rgb", "lidar", "tl_view"]
LabelOutput = Literal["semantic", "depth", "traffic_light_boxes"]  # into info["privileged"]
# Rendered where ``SensorsConfig.tl_view`` is set: the TL view image (H, W, 3) uint8 and its
# heads' boxes (the ``traffic_light_boxes`` dicts, in its pixels; on request only: collection).
TLViewOutput = Literal["tl_view", "tl_view_boxes"]
SENSOR_OBSERVATIONS: tuple[str, ...] = get_args(SensorObservation)
DEFAULT_OBSERVATIONS: tuple[str, ...] = ("rgb", "lidar")  # SensorsConfig.observations' default
LABEL_OUTPUTS: tuple[str, ...] = get_args(LabelOutput)
TL_VIEW_OUTPUTS: tuple[str, ...] = get_args(TLViewOutput)
SENSOR_OUTPUTS = (*DEFAULT_OBSERVATIONS, *LABEL_OUTPUTS, "lidar_points", *TL_VIEW_OUTPUTS)
# Measurements every observation carries after the sensors (env_core.observation_space).
MEASUREMENTS = ("speed", "target_point", "command")
OBSERVATION_KEYS = (*SENSOR_OBSERVATIONS, *MEASUREMENTS)
# The leaderboard's ``sensors_to_icons`` names of the CARLA sensors an observation key stands
# for: the target point is what CARLA agents compute from GNSS and compass (IMU); the command
# comes with the route plan, not from a sensor. Written to the results file's ``sensors``.
SENSOR_ICONS = {
    "rgb": ("carla_camera",),
    "lidar": ("carla_lidar",),
    "tl_view": ("carla_camera",),  # a second camera (CARLA: another sensor.camera.rgb)
    "speed": ("carla_speedometer",),
    "target_point": ("carla_gnss", "carla_imu"),
    "command": (),
}
RANDOM_WEATHER = "random"


@dataclass(frozen=True)
class SensorsConfig:
    """What the environment renders.

    observations: sensor observations emitted every step (``rgb`` (256, 256, 3) uint8 with the
        default crop, ``lidar`` (2, 256, 256) float32 BEV histogram; default both; ``tl_view``
        (h, w, 3) uint8, the TL view, needs ``tl_view`` set).
    labels: privileged ground truth rendered every step into ``info["privileged"]``:
        ``semantic`` (Cityscapes train ids aligned with rgb), ``depth`` (m), and
        ``traffic_light_boxes`` (heads visible in the camera with their state).
    lidar_points: also return the raw sweep, (N, 4) ego-frame x, y, z and semantic id, in
        ``info["lidar_points"]``.
    weather: a preset name (cogtf_bench/sensors/weather.py; ``ClearNoon`` is the evaluation
        weather) or ``random`` (a training preset per episode, drawn with the env's seed);
        ``reset(options={"weather": name})`` overrides it for one episode.
    camera, lidar: the sensors' own parameters (mounts, resolution, crop, ray pattern).
    tl_view: the TL view of the camera (sensors/tl_view.py; None, the default: no TL view, and
        asking for ``tl_view`` / ``tl_view_boxes`` is an error).
    """

    observations: list[SensorObservation] = field(
        default_factory=lambda: list(DEFAULT_OBSERVATIONS)
    )
    labels: list[LabelOutput] = field(default_factory=list)
    lidar_points: bool = False
    weather: str = EVALUATION_WEATHER
    camera: CameraConfig = field(default_factory=CameraConfig)
    lidar: LidarConfig = field(default_factory=LidarConfig)
    tl_view: TLViewConfig | None = None

    def validate(self) -> None:
        if self.weather != RANDOM_WEATHER and self.weather not in WEATHER_PRESETS:
            raise ConfigError(
                f"sensors.weather {self.weather!r} is unknown; use 'random' or one of {', '.join(WEATHER_PRESETS)}"
            )
        if len(set(self.observations)) != len(self.observations):
            raise ConfigError(f"sensors.observations lists a sensor twice: {self.observations}")
        if self.tl_view is not None:
            tl_view_camera(self.camera, self.tl_view)  # raises where it does not fit the frame
        elif "tl_view" in self.observations:
            raise ConfigError(
                "sensors.observations lists tl_view but sensors.tl_view is not set; set it "
                "({} for the native-resolution view, {width: 426} for the paper's)"
            )

    @property
    def per_step(self) -> tuple[str, ...]:
        """Outputs rendered every step."""
        return (
            tuple(self.observations)
            + tuple(self.labels)
            + (("lidar_points",) if self.lidar_points else ())
        )


def sensor_spaces(config: SensorsConfig) -> dict[str, spaces.Box]:
    """The observation spaces of the sensors ``config.observations`` names, in the order of
    :data:`SENSOR_OBSERVATIONS`: ``rgb`` (H, W, 3) uint8, ``lidar`` the BEV histogram in [0, 1],
    ``tl_view`` (h, w, 3) uint8 (the TL view's size, sensors/tl_view.py)."""
    boxes = {
        "rgb": lambda: spaces.Box(0, 255, shape=(*config.camera.size, 3), dtype=np.uint8),
        "lidar": lambda: spaces.Box(0.0, 1.0, shape=config.lidar.bev_shape, dtype=np.float32),
        "tl_view": lambda: spaces.Box(
            0, 255, shape=(*tl_view_camera(config.camera, config.tl_view).size, 3), dtype=np.uint8
        ),
    }
    return {name: boxes[name]() for name in SENSOR_OBSERVATIONS if name in config.observations}


class SensorSuite:
    """Camera and LiDAR over a town's scene; renders each output at most once per step."""

    def __init__(self, config: SensorsConfig, scene: StaticScene) -> None:
        self.config = config
        self.scene = scene
        self._camera: Camera | None = None
        self._lidar: Lidar | None = None
        self._tl_camera: Camera | None = None
        self.tls_ids = sorted({head.tls_id for head in scene.heads})
        self.weather_name = config.weather
        self.weather: Weather = weather_preset(EVALUATION_WEATHER)
        self._cache: dict[str, Any] = {}
        self._cache_step = -1

    @property
    def camera(self) -> Camera:
        if self._camera is None:
            self._camera = Camera(self.config.camera, self.scene)
        return self._camera

    @property
    def tl_camera(self) -> Camera:
        """The TL view's camera (``config.tl_view``; ValueError where it is None)."""
        if self.config.tl_view is None:
            raise ValueError(
                "tl_view / tl_view_boxes need sensors.tl_view (e.g. {}: the native-resolution view)"
            )
        if self._tl_camera is None:
            self._tl_camera = Camera(
                tl_view_camera(self.config.camera, self.config.tl_view), self.scene
            )
        return self._tl_camera

    @property
    def lidar(self) -> Lidar:
        if self._lidar is None:
            self._lidar = Lidar(self.config.lidar, self.scene)
        return self._lidar

    def start_episode(self, weather_name: str) -> None:
        """Use preset ``weather_name`` for the episode and forget the last step's renderings."""
        self.weather = weather_preset(weather_name)
        self.weather_name = weather_name
        self._cache = {}
        self._cache_step = -1
        # An episode's frames must not depend on what this process rendered before (the
        # workers of a pool drive different runs in a different order each time).
        if self._camera is not None:
            self._camera.start_episode()
        if self._lidar is not None:
            self._lidar.start_episode()
        if self._tl_camera is not None:
            self._tl_camera.start_episode()

    def render(
        self, which: tuple[str, ...], step: int, ego: EgoState, actors: ActorSnapshot, tls_state
    ) -> dict[str, Any]:
        """The outputs named in ``which`` for the world at ``step`` (cached within the step).

        ``tls_state``: a function tls id -> SUMO signal string (for the lamps the camera draws).
        """
        unknown = [name for name in which if name not in SENSOR_OUTPUTS]
        if unknown:
            raise ValueError(
                f"unknown sensor output(s) {unknown}; valid: {', '.join(SENSOR_OUTPUTS)}"
            )
        if step != self._cache_step:
            self._cache = {}
            self._cache_step = step
        cache = self._cache
        missing = [name for name in which if name not in cache]
        if not missing:
            return {name: cache[name] for name in which}
        if "dynamic" not in cache:
            cache["dynamic"] = dynamic_boxes(actors)
        dynamic = cache["dynamic"]
        camera_outputs = {"rgb", "semantic", "depth", "traffic_light_boxes"}
        lamps = None
        if (camera_outputs | set(TL_VIEW_OUTPUTS)) & set(missing):
            lamps = self.scene.head_lamps({tls: tls_state(tls) for tls in self.tls_ids})
        if camera_outputs & set(missing):
            frame = self.camera.render(
                ego.x, ego.y, ego.yaw, dynamic, lamps, self.weather,
                semantic=True, depth="depth" in missing or "depth" in cache,
            )  # fmt: skip
            cache.update(
                rgb=frame.rgb, semantic=frame.semantic, traffic_light_boxes=frame.traffic_lights
            )
            if frame.depth is not None:
                cache["depth"] = frame.depth
        if set(TL_VIEW_OUTPUTS) & set(missing):
            view = self.tl_camera.render(
                ego.x, ego.y, ego.yaw, dynamic, lamps, self.weather, semantic=False
            )
            cache.update(tl_view=view.rgb, tl_view_boxes=view.traffic_lights)
        if "lidar_points" in missing:
            cache["lidar_points"] = self.lidar.sweep(ego.x, ego.y, ego.yaw, dynamic, full=True)
        if "lidar" in missing:
            cache["lidar"] = self.lidar.histogram(ego.x, ego.y, ego.yaw, dynamic)
        return {name: cache[name] for name in which}


def choose_weather(
    config: SensorsConfig, rng: np.random.Generator, requested: str | None = None
) -> str:
    """The episode's weather name: ``requested``, else the config's; ``random`` draws a training
    preset with ``rng``. Unknown names raise ValueError listing the presets."""
    name = requested or config.weather
    if name == RANDOM_WEATHER:
        return random_training_weather(rng)[0]
    weather_preset(name)
    return name
