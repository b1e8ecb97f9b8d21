"""The front camera: RGB, aligned semantic labels, optional depth, traffic-light boxes.

A pinhole camera rigidly mounted on the ego (docs/design.md §3): ``mount_x`` m ahead of the ego's
box centre, ``mount_z`` m above the ground, level and looking along the ego's heading. Intrinsics
for a ``width`` × ``height`` image with horizontal field of view ``fov``::

    fx = fy = (width / 2) / tan(fov / 2)          # 167.8 px for 400 px and 100°
    cx = (width - 1) / 2,  cy = (height - 1) / 2  # pixel centres at integer coordinates

A point (X forward, Y left, Z up) in the camera frame (origin at the mount) lands at
``u = cx - fx·Y/X``, ``v = cy - fy·Z/X``; pixel (row r, col c) covers ``|u - c| ≤ ½, |v - r| ≤ ½``.
The centre crop keeps columns ``(width - crop) // 2 …`` and rows ``(height - crop) // 2 …`` and is
rendered directly (the rest of the frame is never computed); a ``window`` (column, row, width,
height) renders any other rectangle of the frame the same way (the TL view, sensors/tl_view.py).

How a frame is made (docs/sensors.md "How it is rendered"):

* Every pixel gets an int32 *code*; one ``take`` of a colour table by the code image gives the RGB
  image and one take of a label table the semantic image.
* Ground and sky: the world is flat and the camera rigid, so each pixel below the horizon always
  sees the ground at the same ego-frame point and depth (precomputed). A frame moves those points
  into the world (one affine map, in a compiled kernel) and reads the town's material raster and a
  tiling asphalt-noise texture; code = row band × material × noise, so lighting, wetness and fog
  by depth live in the colour table (cached per weather). Sky pixels have fixed codes.
* Boxes: per-pixel depth, a z-buffer (cogtf_bench/sensors/raster.py): every box in view is
  rasterised column by column and the nearest fragment of each pixel wins, so occlusion is exact
  whatever the boxes' sizes and angles. A box's code is its slot in the frame × 10 faces (four
  sides, top, bottom, glass on each side); the colour table gets the frame's boxes, shaded per
  face, hazed by distance (fog and night headlights per pixel by depth).
* Traffic-light heads get three lamp discs on their front face (red top, yellow middle, green
  bottom; the lit one bright), drawn only where that face is the visible surface.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import lru_cache

import cv2
import numpy as np

from cogtf_bench.configuration import ConfigError
from cogtf_bench.sensors.compiled import kernel
from cogtf_bench.sensors.raster import FACE_CODES, GLASS, ColumnRaster, key_depths
from cogtf_bench.sensors.scene import (
    BUS,
    CAR,
    CROSSWALK,
    LAMP_GREEN,
    LAMP_OFF,
    LAMP_RED,
    LAMP_YELLOW,
    MARKING_WHITE,
    MARKING_YELLOW,
    MATERIAL_SEMANTIC,
    ROAD_MATERIAL,
    SIDEWALK_MATERIAL,
    SKY,
    STOP_LINE,
    TERRAIN_MATERIAL,
    TRAFFIC_LIGHT,
    TRUCK,
    SceneBoxes,
    StaticScene,
)
from cogtf_bench.sensors.weather import (
    Weather,
    fog_colour,
    fog_factor,
    light_colour,
    rain_layers,
    sky_image,
    weather_preset,
)

LAMP_NAMES = {LAMP_RED: "red", LAMP_YELLOW: "yellow", LAMP_GREEN: "green", LAMP_OFF: "off"}

# Ground colours (RGB) per material, before light; noise modulates them.
MATERIAL_COLOUR = np.zeros((7, 3))
MATERIAL_COLOUR[TERRAIN_MATERIAL] = (92, 110, 62)
MATERIAL_COLOUR[ROAD_MATERIAL] = (88, 88, 92)
MATERIAL_COLOUR[SIDEWALK_MATERIAL] = (158, 152, 145)
MATERIAL_COLOUR[MARKING_WHITE] = (225, 225, 220)
MATERIAL_COLOUR[MARKING_YELLOW] = (225, 185, 40)
MATERIAL_COLOUR[CROSSWALK] = (225, 225, 220)
MATERIAL_COLOUR[STOP_LINE] = (230, 230, 225)
MATERIAL_NOISE = np.array([0.35, 0.16, 0.12, 0.08, 0.08, 0.08, 0.08])  # ± relative brightness
ROAD_LIKE = np.array([m in (1, 3, 4, 5, 6) for m in range(7)])
NOISE_LEVELS = 16
GROUND_CODES = 7 * NOISE_LEVELS  # codes per ground row band

MAX_BOXES = 4000  # boxes per frame (the nearest are kept beyond this)
LAMP_RADIUS = 0.11  # m
LAMP_OFFSETS = (0.3, 0.0, -0.3)  # m above the head centre: red, yellow, green
LAMP_COLOURS = np.array(
    [[[70, 12, 10], [255, 40, 30]], [[70, 55, 10], [255, 200, 30]], [[10, 60, 25], [40, 255, 110]]],
    dtype=np.float64,
)  # (lamp, lit) RGB
GLASS_COLOUR = np.array([45.0, 55.0, 68.0])
VEHICLE_CLASSES = (CAR, TRUCK, BUS)
# Outward normal angle of side j relative to the box yaw (sides +y, −x, −y, +x).
SIDE_ANGLES = np.array([math.pi / 2, math.pi, -math.pi / 2, 0.0])


@dataclass(frozen=True)
class CameraConfig:
    """Front camera (docs/design.md §3). Lengths in m, angles in degrees, sizes in px."""

    width: int = 400
    height: int = 300
    fov: float = 100.0  # horizontal
    mount_x: float = 1.3  # ahead of the ego's box centre
    mount_y: float = 0.0  # left of it
    mount_z: float = 2.3  # above the ground
    pitch: float = 0.0  # deg; only a level camera (0) is supported
    crop: int | None = 256  # centre crop (square); None = the full frame
    # (column, row, width, height) of the rendered rectangle in the full frame, px; overrides
    # crop (None: the crop). The TL view's (sensors/tl_view.py).
    window: tuple[int, int, int, int] | None = None
    max_distance: float = 120.0  # boxes farther than this are not drawn (fog/haze hides them)
    near: float = 0.15  # near clipping plane, m along the optical axis
    traffic_light_range: float = 60.0  # heads reported within this distance
    traffic_light_facing: float = 60.0  # deg: heads facing the camera within this angle
    seed: int = 0  # textures, clouds and rain

    def validate(self) -> None:
        """Raise ConfigError for what the renderer cannot draw (read by config loading and by
        ``Camera``)."""
        if self.pitch != 0.0:
            raise ConfigError(
                f"pitch {self.pitch} is not supported: the renderer draws a level camera "
                "(docs/sensors.md); set it to 0"
            )
        if self.window is not None:
            col, row, w, h = self.window
            inside = col >= 0 and row >= 0 and col + w <= self.width and row + h <= self.height
            if not inside or w < 1 or h < 1:
                raise ConfigError(
                    f"camera window {self.window} (column, row, width, height) is not inside the "
                    f"{self.width}×{self.height} frame; shrink it"
                )

    @property
    def focal(self) -> float:
        return (self.width / 2.0) / math.tan(math.radians(self.fov) / 2.0)

    @property
    def offset(self) -> tuple[int, int]:
        """(column, row) of the crop's (or window's) top-left pixel in the full frame."""
        if self.window is not None:
            return self.window[0], self.window[1]
        if self.crop is None:
            return 0, 0
        return (self.width - self.crop) // 2, (self.height - self.crop) // 2

    @property
    def size(self) -> tuple[int, int]:
        """(height, width) of the rendered image."""
        if self.window is not None:
            return self.window[3], self.window[2]
        if self.crop is None:
            return self.height, self.width
        return self.crop, self.crop

    def intrinsics(self) -> np.ndarray:
        """3×3 K of the rendered (cropped) image, pixel centres at integer coordinates."""
        ox, oy = self.offset
        f = self.focal
        return np.array(
            [[f, 0, (self.width - 1) / 2 - ox], [0, f, (self.height - 1) / 2 - oy], [0, 0, 1.0]]
        )


@dataclass
class CameraFrame:
    """One rendering. ``rgb`` (H, W, 3) uint8; ``semantic`` (H, W) uint8 Cityscapes train ids
    (or None); ``depth`` (H, W) float32 m along the optical axis, inf for sky (or None);
    ``traffic_lights``: dicts ``{index, tls_id, box [x0, y0, x1, y1] px, state, visible_fraction,
    distance}`` for every head in view that faces the camera; ``timings`` s per part."""

    rgb: np.ndarray
    semantic: np.ndarray | None
    depth: np.ndarray | None
    traffic_lights: list[dict]
    timings: dict[str, float] = field(default_factory=dict)


def glass_bands(boxes: SceneBoxes) -> np.ndarray:
    """(N, 3) glass of each box: band bottom and top heights (m above the ground) and the inset
    fraction left opaque at each end of a side; NaN rows for boxes without glass. Car cabins
    (vehicle boxes lifted above 0.5 m) are glazed from 12 % to 88 % of their height, buses and
    trucks (from the ground, taller than 2.2 m) along their upper band, 55–85 %."""
    g = boxes.geometry
    z0, z1 = g[:, 5], g[:, 6]
    is_vehicle = _IS_VEHICLE[boxes.semantic]
    cabin = is_vehicle & (z0 > 0.5)
    bus_like = is_vehicle & (z0 <= 0.5) & (z1 > 2.2)
    lo = np.where(cabin, 0.12, np.where(bus_like, 0.55, np.nan))
    hi = np.where(cabin, 0.88, 0.85)
    out = np.empty((len(g), 3))
    out[:, 0] = z0 + (z1 - z0) * lo
    out[:, 1] = z0 + (z1 - z0) * hi
    out[:, 2] = np.where(cabin, 0.1, np.where(bus_like, 0.06, np.nan))
    return out


_IS_VEHICLE = np.isin(np.arange(256), VEHICLE_CLASSES)


@dataclass
class _BoxTable:
    """Boxes as the camera reads them: geometry (N, 7), semantic, colour (float), instance,
    glass (N, 3), bounding radius."""

    geometry: np.ndarray
    semantic: np.ndarray
    colour: np.ndarray
    instance: np.ndarray
    glass: np.ndarray
    radius: np.ndarray

    @classmethod
    def of(cls, boxes: SceneBoxes) -> _BoxTable:
        g = np.asarray(boxes.geometry, np.float64).reshape(-1, 7)
        return cls(g, boxes.semantic, boxes.colour.astype(np.float64), boxes.instance,
                   glass_bands(boxes), np.hypot(g[:, 3], g[:, 4]))  # fmt: skip


@lru_cache(maxsize=4)
def _static_table(scene_id: int, scene: StaticScene) -> _BoxTable:
    return _BoxTable.of(scene.boxes)


TILE_SHIFT = 3  # material tiles of 8 × 8 cells
MIXED = 255  # a tile whose cells differ


@lru_cache(maxsize=4)
def _ground_tiles(scene_id: int, scene: StaticScene) -> np.ndarray:
    return material_tiles(scene.ground.material)


def material_tiles(material: np.ndarray) -> np.ndarray:
    """(ceil(rows / 8), ceil(cols / 8)) uint8: the material of each 8 × 8 tile of cells where
    all its cells have it, else ``MIXED`` (also the partial tiles at the map's edges). The
    ground kernel reads this small table first: most of a town is uniform at 0.8 m, and the
    full raster (≈ 86 MB for Town05) misses the cache at almost every far ground pixel."""
    t = 1 << TILE_SHIFT
    rows, cols = material.shape
    out = np.full((-(-rows // t), -(-cols // t)), MIXED, np.uint8)
    _tile_kernel(material, rows // t, cols // t, t, out)
    return out


@kernel
def _tile_kernel(material, full_rows, full_cols, t, out):
    for tr in range(full_rows):
        for tc in range(full_cols):
            m = material[tr * t, tc * t]
            for r in range(tr * t, tr * t + t):
                for c in range(tc * t, tc * t + t):
                    if material[r, c] != m:
                        m = 255
            out[tr, tc] = m


# ------------------------------------------------------------------------------ the camera
class Camera:
    """Renders the front camera of one town (see the module docstring for the method)."""

    def __init__(self, config: CameraConfig | None = None, scene: StaticScene | None = None):
        if scene is None:
            raise ValueError("Camera needs the town's StaticScene")
        self.config = cfg = config or CameraConfig()
        cfg.validate()
        self.scene = scene
        self._static = _static_table(id(scene), scene)
        h, w = cfg.size
        self.shape = (h, w)
        k = cfg.intrinsics()
        self.fx, self.fy, self.cx, self.cy = k[0, 0], k[1, 1], k[0, 2], k[1, 2]
        self.raster = ColumnRaster(w, h, self.fx, self.fy, self.cx, self.cy, cfg.near, cfg.mount_z)
        # Boxes whose bounding circle meets the view cone |Y| <= tan · X (plus its radius).
        self._cone = float(np.abs(self.raster.column_slope).max())
        self._cone_pad = math.hypot(1.0, self._cone)
        self._abs_slope = np.abs(self.raster.column_slope).astype(np.float32)  # |Y| / X per column

        # Pixel rays in the ego-aligned frame (x forward, y left, z up).
        u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        ray = np.stack([np.ones_like(u), -(u - self.cx) / self.fx, -(v - self.cy) / self.fy], -1)
        # Horizon: rows whose rays point down (no roll, so each row is all ground or all sky).
        row_down = ray[:, w // 2, 2] < -1e-9
        self.horizon_row = int(np.argmax(row_down)) if row_down.any() else h  # first ground row
        hz = self.horizon_row
        self._ground_rows = h - hz
        t = cfg.mount_z / -ray[hz:, :, 2]  # ray parameter = depth along the optical axis
        gx = cfg.mount_x + t * ray[hz:, :, 0]  # ego frame ground hit
        gy = cfg.mount_y + t * ray[hz:, :, 1]
        res = scene.ground.resolution
        self._tiles = _ground_tiles(id(scene), scene)
        self._gx = (gx / res).astype(np.float32)  # in ground cells, for one affine per frame
        self._gy = (gy / res).astype(np.float32)
        self.ground_depth = t[:, 0].astype(np.float32)  # per ground row (constant along a row)
        self._sky_dirs = ray[:hz]

        # Code layout: 0 unused | boxes (slot × faces) | lamps | sky pixels | ground
        # (row band × material × noise).
        self._lamp_base = 1 + MAX_BOXES * FACE_CODES
        self._sky_base = self._lamp_base + 8
        self._ground_base = self._sky_base + hz * w
        n_codes = self._ground_base + self._ground_rows * GROUND_CODES
        self._code_base = np.empty((h, w), np.int32)
        self._code_base[:hz] = (self._sky_base + np.arange(hz * w)).reshape(hz, w)
        band = np.arange(self._ground_rows, dtype=np.int32)[:, None] * GROUND_CODES
        self._code_base[hz:] = self._ground_base + band
        self._lut4 = np.zeros((n_codes, 4), np.uint8)  # RGBA rows (A unused)
        self._lut = self._lut4[:, :3]
        self._sem_lut = np.zeros(n_codes, np.uint8)
        self._sem_lut[self._lamp_base : self._sky_base] = TRAFFIC_LIGHT
        self._sem_lut[self._sky_base : self._ground_base] = SKY
        ground_sem = np.repeat(MATERIAL_SEMANTIC, NOISE_LEVELS)
        self._sem_lut[self._ground_base :] = np.tile(ground_sem, self._ground_rows)
        self._base_lut4 = np.zeros((n_codes, 4), np.uint8)  # unlit box faces (RGBA rows)
        self._base_lut32 = self._base_lut4.view(np.uint32).reshape(n_codes)
        self._weather_key: tuple | None = None

        # Tiling asphalt texture, 25.6 m at the ground resolution: fine grain + soft patches.
        rng = np.random.default_rng(cfg.seed)
        fine = rng.random((256, 256))
        tiled = np.tile(rng.random((256, 256)), (3, 3))  # blur a 3×3 tiling: seamless wrap
        coarse = cv2.GaussianBlur(tiled, (0, 0), 6)[256:512, 256:512]
        coarse = (coarse - coarse.mean()) / (coarse.std() + 1e-9)
        tex = 0.55 * fine + 0.45 * np.clip(0.5 + 0.18 * coarse, 0, 1)
        self._noise_flat = np.clip(tex * NOISE_LEVELS, 0, NOISE_LEVELS - 1).astype(np.uint8).ravel()
        self._frame = 0
        self._ground_out = self._code_base.copy()  # the sky rows stay; the ground is per frame
        self._band_base = self._code_base[hz:, 0].copy()  # the ground code base of each row
        self._no_sem = np.empty((0, 0), np.uint8)
        self._cell_scratch, self._tex_scratch = np.empty((2, w), np.int32), np.empty(w, np.int32)
        self._init_lamps()

    def _init_lamps(self) -> None:
        """Lamp centres of every head, world (heads, 3, 3): on the head's front face."""
        scene = self.scene
        self._lamps_world = np.zeros((len(scene.heads), 3, 3))
        self._head_box = np.zeros((len(scene.heads), 7))
        for r in np.flatnonzero(scene.boxes.instance >= 0):
            hx, hy, hyaw, hhl, _, hz0, hz1 = scene.boxes.geometry[r]
            head = int(scene.boxes.instance[r])
            self._head_box[head] = scene.boxes.geometry[r]
            zc = 0.5 * (hz0 + hz1)
            fxp, fyp = hx + (hhl + 0.01) * math.cos(hyaw), hy + (hhl + 0.01) * math.sin(hyaw)
            for k, dz in enumerate(LAMP_OFFSETS):
                self._lamps_world[head, k] = (fxp, fyp, zc + dz)

    # --------------------------------------------------------------------------- weather
    def _prepare_weather(self, weather: Weather) -> None:
        key = weather.key()
        if key == self._weather_key:
            return
        self._weather_key = key
        self._light = light_colour(weather)
        self._fog_rgb = fog_colour(weather)
        self._weather = weather
        h, w = self.shape
        hz = self.horizon_row
        # Sky pixels (fogged towards the fog colour at a far depth).
        sky = sky_image(weather, self._sky_dirs, self.config.seed).reshape(-1, 3)
        f_sky = float(fog_factor(weather, np.array([2000.0]))[0]) if weather.fog_density else 0.0
        sky = sky * (1 - f_sky) + self._fog_rgb * f_sky
        self._lut[self._sky_base : self._ground_base] = np.clip(sky, 0, 255).astype(np.uint8)
        # Ground: band (row) × material × noise.
        depth = self.ground_depth.astype(np.float64)
        noise = (np.arange(NOISE_LEVELS) + 0.5) / NOISE_LEVELS * 2 - 1  # −1 … 1
        # Far rows average many cells: fade the texture with distance (cheap anti-aliasing).
        fade = np.clip(12.0 / np.maximum(depth, 1.0), 0.15, 1.0)
        base = MATERIAL_COLOUR[None, :, None, :] * (
            1
            + MATERIAL_NOISE[None, :, None, None]
            * noise[None, None, :, None]
            * fade[:, None, None, None]
        )  # fmt: skip  (rows, 7, noise, 3)
        wet = weather.road_wetness
        if wet > 0:
            base[:, ROAD_LIKE] *= 1 - 0.45 * wet
            base[:, SIDEWALK_MATERIAL] *= 1 - 0.2 * wet
        light = self._light
        if weather.is_night:
            # The ego's headlights light the road up to ~40 m ahead.
            beam = np.clip(1.2 * np.exp(-depth / 18.0) * (depth > 2.0), 0, 1.2)
            light = light[None, :] + beam[:, None] * np.array([0.9, 0.88, 0.8])
            colour = base * light[:, None, None, :]
        else:
            colour = base * light
        if wet > 0:
            # Wet asphalt mirrors the sky, more at grazing angles (rows near the horizon).
            grazing = np.arctan2(self.config.mount_z, depth)
            fresnel = wet * 0.75 * (1 - np.sin(grazing)) ** 4
            sky_mean = sky.reshape(hz, w, 3)[-max(1, hz // 4) :].mean(axis=(0, 1)) if hz else 0
            refl = fresnel[:, None, None, None] * ROAD_LIKE[None, :, None, None]
            colour = colour * (1 - refl) + sky_mean * refl
        f = fog_factor(weather, depth)[:, None, None, None]
        colour = colour * (1 - f) + self._fog_rgb * f
        self._lut[self._ground_base :] = np.clip(colour, 0, 255).astype(np.uint8).reshape(-1, 3)
        # Lamps: unlit dark glass, lit emissive (not dimmed by the night).
        lamps = np.zeros((8, 3))
        lamps[:6] = LAMP_COLOURS.reshape(6, 3)
        lamps[0::2][:3] *= max(0.3, float(light.mean()) if np.ndim(light) == 1 else 0.5)
        self._lut[self._lamp_base : self._sky_base] = np.clip(lamps, 0, 255).astype(np.uint8)
        self._rain = (
            rain_layers(h, w, weather.precipitation, self.config.seed)
            if weather.precipitation > 0
            else None
        )
        # Face shading: sun direction, ambient by cloudiness.
        self._sun = weather.sun_direction()
        cloud = weather.cloudiness / 100.0
        self._ambient = 0.55 + 0.25 * cloud
        self._diffuse = (0.0 if weather.is_night else 0.55) * (1 - 0.7 * cloud)
        # Headlights and fog vary along a facade: those weathers light box pixels by depth.
        self._per_pixel = weather.is_night or weather.fog_density > 0

    # --------------------------------------------------------------------------- render
    def start_episode(self) -> None:
        """Start the rain's layer cycle afresh (frame 0), as a new camera would."""
        self._frame = 0

    def render(
        self,
        ego_x: float,
        ego_y: float,
        ego_yaw: float,
        dynamic: SceneBoxes | None = None,
        lamps: np.ndarray | None = None,
        weather: Weather | None = None,
        semantic: bool = True,
        depth: bool = False,
    ) -> CameraFrame:
        """Render the camera of an ego at (ego_x, ego_y) m facing ``ego_yaw`` rad (world frame).

        ``dynamic``: boxes of the actors (``scene.dynamic_boxes(actors)``); ``lamps``: the lamp
        state of every head (``scene.head_lamps(tls_states)``; None = all off); ``weather``:
        default ClearNoon.
        """
        cfg = self.config
        t0 = time.perf_counter()
        self._prepare_weather(weather or weather_preset("ClearNoon"))
        c, s = math.cos(ego_yaw), math.sin(ego_yaw)
        cam_x = ego_x + c * cfg.mount_x - s * cfg.mount_y
        cam_y = ego_y + s * cfg.mount_x + c * cfg.mount_y
        h, w = self.shape
        code = self._ground_codes(ego_x, ego_y, c, s)
        t1 = time.perf_counter()

        view = self._in_view(cam_x, cam_y, ego_yaw, dynamic)
        t2 = time.perf_counter()
        keys = self.raster.render(view.boxes, view.glass, code)
        code = self.raster.codes
        self._box_colours(view, c, s)
        self._draw_lamps(code, view, cam_x, cam_y, c, s, lamps)
        t3 = time.perf_counter()

        rgb = np.empty((h, w, 3), np.uint8)
        sem = np.empty((h, w), np.uint8) if semantic else None
        _colour_kernel(code, self._lut, self._sem_lut, rgb, self._no_sem if sem is None else sem)
        t4 = time.perf_counter()
        box_depth = key_depths(keys) if depth or self._per_pixel else None
        if self._per_pixel:
            self._light_by_depth(rgb, code, box_depth)
        if self._rain is not None:
            layer = self._rain[self._frame % len(self._rain)]
            flat = rgb.reshape(-1, 3)
            flat[layer] = (flat[layer] * 0.55 + self._fog_rgb * 0.45 + 20).clip(0, 255)
        self._frame += 1
        t5 = time.perf_counter()
        dep = self._depth(box_depth) if depth else None
        lights = self._traffic_lights(code, view, cam_x, cam_y, c, s, lamps)
        t6 = time.perf_counter()
        timings = {"ground": t1 - t0, "cull": t2 - t1, "boxes": t3 - t2, "colour": t4 - t3,
                   "weather": t5 - t4, "lights": t6 - t5, "total": t6 - t0,
                   "fragments": float(self.raster.fragments), "boxes_in_view": float(len(view))}  # fmt: skip
        return CameraFrame(rgb, sem, dep, lights, timings)

    def project(self, ego_x, ego_y, ego_yaw, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates (N, 2) = (u, v) of world points (N, 3) in the rendered image, and
        their depth (N,) along the optical axis (≤ 0: behind the camera)."""
        cfg = self.config
        c, s = math.cos(ego_yaw), math.sin(ego_yaw)
        cam_x = ego_x + c * cfg.mount_x - s * cfg.mount_y
        cam_y = ego_y + s * cfg.mount_x + c * cfg.mount_y
        xc, yc, zc = self._to_camera(np.asarray(points, np.float64), cam_x, cam_y, c, s)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = self.cx - self.fx * yc / xc
            v = self.cy - self.fy * zc / xc
        return np.stack([u, v], -1), xc

    def _to_camera(self, p: np.ndarray, cam_x, cam_y, c, s):
        dx, dy = p[..., 0] - cam_x, p[..., 1] - cam_y
        return c * dx + s * dy, -s * dx + c * dy, p[..., 2] - self.config.mount_z

    # --------------------------------------------------------------------------- parts
    def _ground_codes(self, ego_x: float, ego_y: float, c: float, s: float) -> np.ndarray:
        """The code image of ground and sky alone: ego-frame ground points → world cells
        (one affine map) → material and noise codes per pixel (compiled: ``_ground_kernel``)."""
        ground = self.scene.ground
        inv = 1.0 / ground.resolution
        # Nearest-cell lookup as cv2.remap did it (it rounds: half a cell less makes it the floor).
        ox = np.float32((ego_x - ground.x0) * inv - 0.5)
        oy = np.float32((ego_y - ground.y0) * inv - 0.5)
        code = self._ground_out
        _ground_kernel(self._gx, self._gy, np.float32(c), np.float32(s), ox, oy, ground.material,
                       self._tiles, self._noise_flat, self._band_base, self.horizon_row,
                       code, self._cell_scratch, self._tex_scratch)  # fmt: skip
        return code

    def _in_view(self, cam_x: float, cam_y: float, ego_yaw: float, dynamic) -> _View:
        """The boxes whose bounding circle meets the view cone within ``max_distance``, static
        ones first, as the rasteriser's camera-frame rows."""
        cfg = self.config
        c, s = math.cos(ego_yaw), math.sin(ego_yaw)
        tables = [self._static]
        if dynamic is not None and len(dynamic):
            tables.append(_BoxTable.of(dynamic))
        picks = []
        for t in tables:
            idx, xy = np.empty(len(t.geometry), np.int64), np.empty((len(t.geometry), 2))
            n = _cone_cull(t.geometry, t.radius, cam_x, cam_y, c, s, cfg.max_distance,
                           self._cone, self._cone_pad, idx, xy)  # fmt: skip
            picks.append((t, idx[:n], xy[:n, 0], xy[:n, 1]))
        x = np.concatenate([p[2] for p in picks])
        order = np.argsort(x)[:MAX_BOXES] if len(x) > MAX_BOXES else slice(None)

        def gather(name: str) -> np.ndarray:
            return np.concatenate([getattr(t, name)[idx] for t, idx, _, _ in picks])[order]

        g = gather("geometry")
        rows = np.empty((len(g), 8))
        rows[:, 0] = x[order]
        rows[:, 1] = np.concatenate([p[3] for p in picks])[order]
        rows[:, 2], rows[:, 3] = np.cos(g[:, 2] - ego_yaw), np.sin(g[:, 2] - ego_yaw)
        rows[:, 4:6] = g[:, 3:5]
        rows[:, 6:8] = g[:, 5:7] - cfg.mount_z
        glass = gather("glass")
        glass[:, :2] -= cfg.mount_z
        has_glass = not np.isnan(glass[:, 2]).all()
        return _View(rows, glass if has_glass else None, g[:, 2], gather("semantic"),
                     gather("colour"), gather("instance"))  # fmt: skip

    def _box_colours(self, view: _View, c: float, s: float) -> None:
        """Colour and label table entries of the frame's boxes: base colour × shading per face
        (ambient + sun, faces seen edge-on a little darker), glass, light and distance haze."""
        n = len(view)
        if n == 0:
            return
        angle = view.yaw[:, None] + SIDE_ANGLES  # (n, 4) world normal angles of the sides
        normal = np.zeros((n, 6, 3))
        normal[:, :4, 0], normal[:, :4, 1] = np.cos(angle), np.sin(angle)
        normal[:, 4, 2], normal[:, 5, 2] = 1.0, -1.0
        lam = self._ambient + self._diffuse * np.maximum(normal @ self._sun, 0.0)
        lam += 0.12 * normal[..., 2] - 0.06 * np.abs(normal[..., 0] * s - normal[..., 1] * c)
        base = np.empty((n, FACE_CODES, 3))
        base[:, :GLASS] = view.colour[:, None, :] * lam[..., None]
        base[:, GLASS:] = GLASS_COLOUR * (0.8 + 0.5 * lam[:, :4, None])
        end = 1 + n * FACE_CODES
        if self._per_pixel:  # light and fog per pixel (_light_by_depth)
            self._base_lut4[1:end, :3] = np.clip(base, 0, 255).astype(np.uint8).reshape(-1, 3)
            colour = base * self._light
        else:
            haze = fog_factor(self._weather, np.maximum(view.boxes[:, 0], 0.0))[:, None, None]
            colour = base * self._light * (1 - haze) + self._fog_rgb * haze
        self._lut[1:end] = np.clip(colour, 0, 255).astype(np.uint8).reshape(-1, 3)
        self._sem_lut[1:end] = np.repeat(view.semantic, FACE_CODES)

    def _light_by_depth(self, rgb: np.ndarray, code: np.ndarray, depth: np.ndarray) -> None:
        """Night headlights and fog on box pixels, per pixel by depth (the ground has both in
        its table already), channel by channel over the whole image (2-D float32 passes)."""
        h, w = self.shape
        box = code < self._lamp_base
        d = np.where(box, depth, np.float32(0.0))
        night = self._weather.is_night
        if night:
            base = self._base_lut32.take(code).view(np.uint8).reshape(h, w, 4)
            beam = np.exp(d * np.float32(-1.0 / 18.0)) * np.float32(1.1 * 0.85)
            beam *= self._abs_slope * d < 0.5 * d + 2  # inside the beam's cone
        f = fog_factor(self._weather, d)
        keep = 1.0 - f
        for ch in range(3):
            if night:
                colour = base[..., ch] * (beam + np.float32(self._light[ch]))
            else:
                colour = rgb[..., ch].astype(np.float32)
            colour *= keep
            colour += np.float32(self._fog_rgb[ch]) * f
            np.clip(colour, 0, 255, out=colour)
            np.copyto(rgb[..., ch], colour, casting="unsafe", where=box)

    def _draw_lamps(self, code, view: _View, cam_x, cam_y, c, s, lamps) -> None:
        """Three discs per head in view, drawn only where its front face is what the pixel
        sees (so whatever hides the face hides its lamps)."""
        h, w = self.shape
        slots = np.flatnonzero(view.instance >= 0)
        heads = view.instance[slots]
        # A head's lamps face along its yaw: those turned away from the camera show none.
        lamp = self._lamps_world[heads, 1]
        toward = (cam_x - lamp[:, 0]) * np.cos(view.yaw[slots]) + (cam_y - lamp[:, 1]) * np.sin(
            view.yaw[slots]
        )
        for slot in slots[toward > 0].tolist():
            head = int(view.instance[slot])
            xc, yc, zc = self._to_camera(self._lamps_world[head], cam_x, cam_y, c, s)
            if (xc < self.config.near).any():
                continue
            u = self.cx - self.fx * yc / xc
            v = self.cy - self.fy * zc / xc
            radius = np.maximum(LAMP_RADIUS * self.fx / xc, 0.5)
            x0, x1 = (
                max(int(np.floor((u - radius).min())), 0),
                min(int(np.ceil((u + radius).max())) + 1, w),
            )
            y0, y1 = (
                max(int(np.floor((v - radius).min())), 0),
                min(int(np.ceil((v + radius).max())) + 1, h),
            )
            if x1 <= x0 or y1 <= y0:
                continue
            window = code[y0:y1, x0:x1]
            face = window == 1 + slot * FACE_CODES + 3  # side 3: the +x end, where the head faces
            if not face.any():
                continue
            state = LAMP_OFF if lamps is None else int(lamps[head])
            lit = {LAMP_RED: 0, LAMP_YELLOW: 1, LAMP_GREEN: 2}.get(state, -1)
            discs = np.zeros(window.shape, np.int32)
            for k in range(3):
                centre = (int(round((u[k] - x0) * 16)), int(round((v[k] - y0) * 16)))
                value = self._lamp_base + 2 * k + (1 if k == lit else 0)
                cv2.circle(discs, centre, int(round(radius[k] * 16)), value, -1, cv2.LINE_8, 4)
            put = face & (discs > 0)
            window[put] = discs[put]

    def _traffic_lights(self, code, view: _View, cam_x, cam_y, c, s, lamps) -> list[dict]:
        cfg = self.config
        h, w = self.shape
        slots = np.flatnonzero(view.instance >= 0)
        slots = slots[np.argsort(view.instance[slots], kind="stable")]
        # Heads beyond the range are never reported (the exact tests follow per head).
        near = np.hypot(view.boxes[slots, 0], view.boxes[slots, 1]) < cfg.traffic_light_range + 2
        result = []
        for slot in slots[near].tolist():
            index = int(view.instance[slot])
            info = self.scene.heads[index]
            dx, dy = cam_x - info.x, cam_y - info.y
            dist = math.hypot(dx, dy)
            if dist > cfg.traffic_light_range or dist < 1e-6:
                continue
            facing = (dx * math.cos(info.yaw) + dy * math.sin(info.yaw)) / dist
            if facing < math.cos(math.radians(cfg.traffic_light_facing)):
                continue
            corners = _box_corners(self._head_box[index])
            xc, yc, zc = self._to_camera(corners, cam_x, cam_y, c, s)
            if (xc < cfg.near).any():
                continue
            u = self.cx - self.fx * yc / xc
            v = self.cy - self.fy * zc / xc
            x0 = max(int(math.floor(u.min() + 0.5)), 0)
            x1 = min(int(math.floor(u.max() + 0.5)), w - 1)
            y0 = max(int(math.floor(v.min() + 0.5)), 0)
            y1 = min(int(math.floor(v.max() + 0.5)), h - 1)
            if x1 < x0 or y1 < y0:
                continue
            window = code[y0 : y1 + 1, x0 : x1 + 1]
            first = 1 + slot * FACE_CODES
            mine = ((window >= first) & (window < first + FACE_CODES)) | (
                (window >= self._lamp_base) & (window < self._sky_base)
            )
            visible = int(mine.sum())
            if visible == 0:
                continue
            hull = cv2.convexHull(np.stack([u, v], 1).astype(np.float32))
            area = max(float(cv2.contourArea(hull)), 1.0)
            state = LAMP_OFF if lamps is None else int(lamps[index])
            result.append(
                {
                    "index": index,
                    "tls_id": info.tls_id,
                    "box": [x0, y0, x1, y1],
                    "state": LAMP_NAMES[state],
                    "visible_fraction": min(1.0, visible / area),
                    "distance": dist,
                }
            )
        return result

    def _depth(self, box_depth: np.ndarray) -> np.ndarray:
        """Per-pixel depth along the optical axis: the boxes' from the z-buffer (exact per
        pixel), the ground's precomputed, inf for the sky. Lamps carry their face's depth."""
        h, w = self.shape
        hz = self.horizon_row
        depth = np.empty((h, w), np.float32)
        depth[:hz] = np.inf
        depth[hz:] = self.ground_depth[:, None]
        np.copyto(depth, box_depth, where=box_depth < np.inf)  # the background is at inf
        return depth


@dataclass
class _View:
    """The boxes of one frame, by slot: rasteriser rows (B, 8) and glass (B, 3) in the camera
    frame (heights relative to the camera), world yaw, semantic, colour and instance."""

    boxes: np.ndarray
    glass: np.ndarray | None
    yaw: np.ndarray
    semantic: np.ndarray
    colour: np.ndarray
    instance: np.ndarray

    def __len__(self) -> int:
        return len(self.boxes)


@kernel
def _cone_cull(geometry, radius, cam_x, cam_y, c, s, max_distance, cone, cone_pad, idx, xy):
    """The boxes (rows of ``geometry``) whose bounding circle (``radius`` m) meets the view cone
    |Y| <= ``cone`` · X within ``max_distance``: their indices and camera-frame centres (X, Y) m
    in ``idx`` and ``xy``; returns how many."""
    n = 0
    for i in range(geometry.shape[0]):
        dx, dy = geometry[i, 0] - cam_x, geometry[i, 1] - cam_y
        x, y, r = c * dx + s * dy, c * dy - s * dx, radius[i]
        if x > -r and x < max_distance + r and abs(y) - cone * x <= r * cone_pad:
            idx[n], xy[n, 0], xy[n, 1] = i, x, y
            n += 1
    return n


@kernel
def _ground_kernel(gx, gy, c, s, ox, oy, material, tiles, noise, band_base, horizon_row, out,
                   cell, tex):  # fmt: skip
    """Below the horizon, ``out`` = the row's ``band_base`` + material × 16 + noise of the world
    cell under each pixel's ground point (``gx``, ``gy``: ego frame, in cells; ``c``, ``s``: the
    ego's yaw; ``ox``, ``oy``: its cell minus ½), all float32 as the NumPy + cv2.remap code was:
    the cell is the rounded coordinate (half to even) clamped to the map, the texture cell the
    truncated coordinate + ½ modulo 256 (``tiles``: :func:`material_tiles`, read first). The
    sky rows are left as they are. ``cell`` (2, W) and ``tex`` (W,) int32 are scratch: a row's
    arithmetic first (a loop the compiler vectorises), then its table reads."""
    rows, cols = material.shape
    height, width = out.shape
    half = np.float32(0.5)
    # Adding and subtracting 1.5 · 2^23 rounds a float32 to an integer, half to even (as
    # cv2.remap and np.rint do), exactly for |x| < 2^22 cells: far faster than a rint call.
    magic = np.float32(12582912.0)
    zero, last_col, last_row = np.int32(0), np.int32(cols - 1), np.int32(rows - 1)
    for r in range(horizon_row, height):
        gx_row, gy_row = gx[r - horizon_row], gy[r - horizon_row]
        for j in range(width):
            x, y = gx_row[j], gy_row[j]
            map_x = c * x - s * y + ox
            map_y = s * x + c * y + oy
            cell[0, j] = min(max(np.int32((map_y + magic) - magic), zero), last_row)
            cell[1, j] = min(max(np.int32((map_x + magic) - magic), zero), last_col)
            tex[j] = ((np.int32(map_y + half) & 255) << 8) | (np.int32(map_x + half) & 255)
        base, out_row = band_base[r - horizon_row], out[r]
        for j in range(width):
            row, col = cell[0, j], cell[1, j]
            m = tiles[row >> 3, col >> 3]
            if m == 255:
                m = material[row, col]
            out_row[j] = base + ((np.int32(m) << 4) + np.int32(noise[tex[j]]))


@kernel
def _colour_kernel(code, lut, sem_lut, rgb, sem):
    """``rgb`` (H, W, 3) = ``lut[code]``; ``sem`` (H, W) = ``sem_lut[code]`` (a 0 × 0 ``sem``:
    no semantic image)."""
    height, width = code.shape
    labels = sem.size > 0
    for r in range(height):
        for j in range(width):
            k = code[r, j]
            rgb[r, j, 0], rgb[r, j, 1], rgb[r, j, 2] = lut[k, 0], lut[k, 1], lut[k, 2]
            if labels:
                sem[r, j] = sem_lut[k]


def semantic_palette() -> np.ndarray:
    """(256, 3) uint8 RGB: Cityscapes' colours for the 19 train ids, black for ignore."""
    palette = np.zeros((256, 3), np.uint8)
    palette[:19] = [
        (128, 64, 128), (244, 35, 232), (70, 70, 70), (102, 102, 156), (190, 153, 153),
        (153, 153, 153), (250, 170, 30), (220, 220, 0), (107, 142, 35), (152, 251, 152),
        (70, 130, 180), (220, 20, 60), (255, 0, 0), (0, 0, 142), (0, 0, 70), (0, 60, 100),
        (0, 80, 100), (0, 0, 230), (119, 11, 32),
    ]  # fmt: skip
    return palette


def _box_corners(g: np.ndarray) -> np.ndarray:
    cx, cy, yaw, hl, hw, z0, z1 = g
    c, s = math.cos(yaw), math.sin(yaw)
    out = []
    for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
        x = cx + c * sx * hl - s * sy * hw
        y = cy + s * sx * hl + c * sy * hw
        out.append((x, y, z0))
        out.append((x, y, z1))
    return np.array(out)
