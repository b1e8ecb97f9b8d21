"""Weather and time of day: CARLA's presets, and what they do to the camera.

A :class:`Weather` holds CARLA's ``WeatherParameters`` fields (0–100 scales as CARLA). The 14
presets are CARLA 0.9.10's list (``carla.WeatherParameters.ClearNoon`` … ``SoftRainSunset``, with
0.9.10's values: noon = sun altitude 75°, sunset = 15°). TransFuser trains on these 14 and the
paper tests on ClearNoon, which is one of them. Three night presets (sun altitude −90°, named as
CARLA ≥ 0.9.12 names them) are available by name but are not in ``TRAINING_WEATHERS``.

Effects (camera only; the LiDAR is unaffected): the sun altitude sets the light level and its
colour temperature (warm and low at sunset, dark blue at night); cloudiness greys the sky and
flattens the shading; fog blends every pixel towards the fog colour by its depth; wetness (CARLA's
``wetness`` or ``precipitation_deposits``, whichever is larger) darkens the road and adds a sky
reflection that grows towards the horizon; rain draws seeded streaks over the image.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np


@dataclass(frozen=True)
class Weather:
    """CARLA-style weather. Angles in degrees, fog distance in metres, the rest 0–100."""

    cloudiness: float = 15.0
    precipitation: float = 0.0  # rain intensity
    precipitation_deposits: float = 0.0  # puddles: counts as wetness for the road
    wind_intensity: float = 0.35
    sun_azimuth_angle: float = 0.0  # deg, CARLA's: 0 = the sun in the world's +x direction
    sun_altitude_angle: float = 75.0  # deg above the horizon; negative = night
    fog_density: float = 0.0  # 0–100: how much the fog hides at and beyond fog_distance
    fog_distance: float = 0.0  # m: fog starts here
    wetness: float = 0.0

    @property
    def road_wetness(self) -> float:
        """0–1: how wet the road looks."""
        return min(1.0, max(self.wetness, self.precipitation_deposits) / 100.0)

    @property
    def daylight(self) -> float:
        """0 (night) … 1 (sun high): the global light level before clouds."""
        altitude = self.sun_altitude_angle
        if altitude >= 0.0:
            return 0.25 + 0.75 * math.sin(math.radians(altitude)) ** 0.5
        return max(0.0, 0.25 * (altitude + 10.0) / 10.0)

    @property
    def is_night(self) -> bool:
        return self.sun_altitude_angle < -5.0

    def sun_direction(self) -> np.ndarray:
        """Unit vector towards the sun in the world frame (x east, y north, z up)."""
        alt = math.radians(max(self.sun_altitude_angle, 0.0))
        az = math.radians(self.sun_azimuth_angle)
        return np.array([math.cos(alt) * math.cos(az), math.cos(alt) * math.sin(az), math.sin(alt)])

    def key(self) -> tuple:
        """Hashable identity (for caches of per-weather lookup tables)."""
        return (self.cloudiness, self.precipitation, self.precipitation_deposits,
                self.sun_azimuth_angle, self.sun_altitude_angle, self.fog_density,
                self.fog_distance, self.wetness)  # fmt: skip


def _w(cloud, rain, deposits, wind, azimuth, altitude) -> Weather:
    return Weather(cloud, rain, deposits, wind, azimuth, altitude)


# CARLA 0.9.10 LibCarla/source/carla/rpc/WeatherParameters.cpp: cloudiness, precipitation,
# precipitation_deposits, wind_intensity, sun_azimuth_angle, sun_altitude_angle (fog and wetness 0).
WEATHER_PRESETS: dict[str, Weather] = {
    "ClearNoon": _w(15, 0, 0, 0.35, 0, 75),
    "CloudyNoon": _w(80, 0, 0, 0.35, 0, 75),
    "WetNoon": _w(20, 0, 50, 0.35, 0, 75),
    "WetCloudyNoon": _w(80, 0, 50, 0.35, 0, 75),
    "MidRainyNoon": _w(80, 30, 50, 0.40, 0, 75),
    "HardRainNoon": _w(90, 60, 100, 1.00, 0, 75),
    "SoftRainNoon": _w(70, 15, 50, 0.35, 0, 75),
    "ClearSunset": _w(15, 0, 0, 0.35, 0, 15),
    "CloudySunset": _w(80, 0, 0, 0.35, 0, 15),
    "WetSunset": _w(20, 0, 50, 0.35, 0, 15),
    "WetCloudySunset": _w(90, 0, 50, 0.35, 0, 15),
    "MidRainSunset": _w(80, 30, 50, 0.40, 0, 15),
    "HardRainSunset": _w(80, 60, 100, 1.00, 0, 15),
    "SoftRainSunset": _w(90, 15, 50, 0.35, 0, 15),
}
TRAINING_WEATHERS: tuple[str, ...] = tuple(WEATHER_PRESETS)
EVALUATION_WEATHER = "ClearNoon"

# Extras, not in TRAINING_WEATHERS: night (CARLA ≥ 0.9.12 names) and a foggy noon of our own.
WEATHER_PRESETS.update(
    {
        "ClearNight": _w(15, 0, 0, 0.35, 0, -90),
        "CloudyNight": _w(80, 0, 0, 0.35, 0, -90),
        "WetNight": _w(20, 0, 50, 0.35, 0, -90),
        "FoggyNoon": replace(_w(60, 0, 0, 0.35, 0, 75), fog_density=60.0, fog_distance=5.0),
    }
)


def weather_preset(name: str) -> Weather:
    """The preset called ``name`` (a key of ``WEATHER_PRESETS``)."""
    try:
        return WEATHER_PRESETS[name]
    except KeyError:
        raise ValueError(
            f"unknown weather {name!r}; presets: {', '.join(WEATHER_PRESETS)}"
        ) from None


def random_training_weather(rng: np.random.Generator) -> tuple[str, Weather]:
    """A uniformly drawn training preset (name, weather) from a seeded generator."""
    name = TRAINING_WEATHERS[int(rng.integers(len(TRAINING_WEATHERS)))]
    return name, WEATHER_PRESETS[name]


def fog_factor(weather: Weather, depth: np.ndarray) -> np.ndarray:
    """0–1 blend towards the fog colour at ``depth`` m (exponential beyond ``fog_distance``).

    Also a faint aerial haze in every weather so the far city fades instead of ending sharply.
    """
    depth = np.asarray(depth, dtype=np.float32)
    haze = 1.0 - np.exp(-np.maximum(depth, 0.0) / 600.0)
    if weather.fog_density <= 0:
        return (0.6 * haze).astype(np.float32)
    density = weather.fog_density / 100.0
    beyond = np.maximum(depth - weather.fog_distance, 0.0)
    fog = 1.0 - np.exp(-beyond * density * 0.06)
    return np.maximum(fog, 0.6 * haze).astype(np.float32)


def light_colour(weather: Weather) -> np.ndarray:
    """RGB multiplier (3,) of the scene light: level by sun altitude, warm at sunset, blue at night,
    dimmer under clouds and rain."""
    day = weather.daylight
    altitude = weather.sun_altitude_angle
    warm = float(np.clip((30.0 - altitude) / 25.0, 0.0, 1.0)) if altitude > -5 else 0.0
    colour = np.array([1.0, 1.0, 1.0]) * (1 - warm) + np.array([1.12, 0.88, 0.68]) * warm
    overcast = 1.0 - 0.3 * weather.cloudiness / 100.0 - 0.15 * weather.precipitation / 100.0
    level = day * overcast
    if weather.is_night:
        return np.array([0.16, 0.18, 0.26])  # moonlight and street lights
    return colour * max(level, 0.16)


def fog_colour(weather: Weather) -> np.ndarray:
    """RGB (3,) float 0–255 of fog and haze."""
    grey = 200.0 * (1.0 - 0.25 * weather.cloudiness / 100.0)
    return (
        np.array([grey * 0.95, grey * 0.97, grey])
        * light_colour(weather)
        / max(light_colour(weather).max(), 1e-3)
        * min(1.0, weather.daylight + 0.1)
    )


def sky_image(weather: Weather, directions: np.ndarray, seed: int = 0) -> np.ndarray:
    """Sky colour (…, 3) float 0–255 for view directions (…, 3) in the camera-aligned ego frame
    (x forward, y left, z up). Gradient by elevation, a sun glow, clouds by cloudiness.

    Clouds are fixed to the view direction (the camera's rotation is not fed in), which is fine
    for a 20 Hz training camera: the sky carries no information about the ego's heading.
    """
    d = directions / np.linalg.norm(directions, axis=-1, keepdims=True)
    elevation = np.clip(d[..., 2], 0.0, 1.0)
    day = weather.daylight
    altitude = weather.sun_altitude_angle
    zenith = np.array([60.0, 110.0, 200.0])
    horizon = np.array([185.0, 205.0, 230.0])
    if altitude < 30 and not weather.is_night:
        t = float(np.clip((30.0 - altitude) / 25.0, 0.0, 1.0))
        zenith = zenith * (1 - t) + np.array([70.0, 90.0, 150.0]) * t
        horizon = horizon * (1 - t) + np.array([250.0, 170.0, 110.0]) * t
    if weather.is_night:
        zenith, horizon = np.array([5.0, 8.0, 20.0]), np.array([25.0, 28.0, 45.0])
    mix = elevation[..., None] ** 0.6
    sky = horizon * (1 - mix) + zenith * mix
    if not weather.is_night:
        sky = sky * (0.35 + 0.65 * day)
    cloud = weather.cloudiness / 100.0
    if cloud > 0:
        grey = np.array([175.0, 178.0, 185.0]) * (0.3 if weather.is_night else 0.4 + 0.6 * day)
        grey = grey * (1.0 - 0.35 * weather.precipitation / 100.0)
        rng = np.random.default_rng(seed)
        # Cloud cover: smoothed noise in (azimuth, elevation), thresholded by cloudiness.
        noise = rng.random((24, 64)).astype(np.float32)
        noise = cv2_resize(noise, (d.shape[1], d.shape[0])) if d.ndim == 3 else noise.mean()
        cover = np.clip((noise - (1.0 - cloud)) * 2.5 + cloud * 0.6, 0.0, 1.0)
        sky = sky * (1 - cover[..., None]) + grey * cover[..., None]
    return np.clip(sky, 0, 255)


def cv2_resize(image: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    import cv2

    small = cv2.GaussianBlur(image, (0, 0), 1.2)
    return cv2.resize(small, size, interpolation=cv2.INTER_CUBIC)


def rain_layers(height: int, width: int, intensity: float, seed: int, count: int = 4) -> list:
    """``count`` seeded rain-streak layers: each a flat index array of streak pixels.

    Slanted 1-px lines 8–20 px long; their number grows with ``intensity`` (0–100). The camera
    cycles through the layers frame by frame so the rain moves.
    """
    import cv2

    rng = np.random.default_rng(seed)
    layers = []
    n = int(intensity / 100.0 * 0.012 * height * width / 10)
    for _ in range(count):
        mask = np.zeros((height, width), np.uint8)
        x = rng.integers(0, width, n)
        y = rng.integers(0, height, n)
        length = rng.integers(8, 20, n)
        for i in range(n):
            cv2.line(mask, (int(x[i]), int(y[i])),
                     (int(x[i] - length[i] * 0.15), int(y[i] + length[i])), 1, 1)  # fmt: skip
        layers.append(np.flatnonzero(mask.ravel()))
    return layers
