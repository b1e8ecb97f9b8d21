"""The TL view: the upper band of the front camera's full frame, where light heads appear, for the
traffic-light detector (issue 21 item 1).

The model's image is the 256 px centre crop of the 400 × 300 frame, which the quick models read
at 128 px: a head 20 m ahead is 2 × 4 px there. The TL view renders, beside it, the frame's top
``rows`` rows over its full width (native pixels: the quick profile's view, 400 × 160) or that
region at ``width`` px wide (the paper profile's 426, the detector input the paper used because
"255 px fails": 426 × 170). It is a second pinhole camera at the same mount and field of view
(:func:`tl_view_camera`), so occlusion, lamps and the heads' boxes come out of the renderer in
the view's own pixels; docs/conventions.md "The TL view" gives its intrinsics.

Why this region (:func:`head_rows` measures it): every head of the layouts hangs 4.5–5.5 m
above the ground (cogtf_bench/world/layout.py, ``head_height`` 5.0 m, head 1 m tall), above the
camera's 2.3 m, so at any distance it is above the horizon (native row 149.5): rows 0–149 hold
it, from the distance where its top leaves row 0 (3.6 m ahead) to the horizon. 10 rows below the
horizon keep heads down to 0.6 m under the camera in view at 10 m ahead, and make 160 rows, a
multiple of the detector's stride 32. The full width, because near its stop line the governing
head stands at the roadside, 45° or more off the axis (the 256 px crop's half-angle is 52° wide
but it loses the heads 7.6 m before the line, docs/benchmarks.md "Traffic-light probes").
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from cogtf_bench.configuration import ConfigError
from cogtf_bench.sensors.camera import CameraConfig

HEAD_BOTTOM, HEAD_TOP = 4.5, 5.5  # m above the ground: a head of the layouts (scene.py)


@dataclass(frozen=True)
class TLViewConfig:
    """The TL view of a camera (module docstring).

    rows: the native full frame's rows 0 … rows − 1 it covers (the full width always), px of the
        camera's ``width`` × ``height`` frame.
    width: output width, px (None: the camera's own, native pixels — the quick profile; the
        paper profile: 426). The height scales with it: round(rows · width / camera width).
    """

    rows: int = 160
    width: int | None = None

    def validate(self) -> None:
        if self.rows < 1:
            raise ConfigError(f"sensors.tl_view.rows must be >= 1, got {self.rows}")
        if self.width is not None and self.width < 32:
            raise ConfigError(f"sensors.tl_view.width must be >= 32 px, got {self.width}")


# The profiles' views (the ``tl_view`` of a collection profile names one of these, or sets both).
TL_VIEW_SIZES = {"quick": TLViewConfig(), "paper": TLViewConfig(width=426)}


def tl_view_camera(camera: CameraConfig, view: TLViewConfig) -> CameraConfig:
    """The pinhole camera that renders ``view`` of ``camera``: the same mount and horizontal
    field of view, its full frame scaled to ``view.width`` (focal × width / camera width), and a
    window of the top rows. Raises ConfigError where the rows do not fit the frame."""
    view.validate()
    if view.rows > camera.height:
        raise ConfigError(
            f"sensors.tl_view.rows {view.rows} exceeds the camera's {camera.height} rows; lower it"
        )
    width = view.width or camera.width
    scale = width / camera.width
    height = max(round(camera.height * scale), 1)
    rows = min(max(round(view.rows * scale), 1), height)
    return replace(camera, width=width, height=height, crop=None, window=(0, 0, width, rows))


def head_rows(camera: CameraConfig, distances: np.ndarray) -> np.ndarray:
    """(N, 2) full-frame rows (v, px; fractional) of a head's top and bottom edge straight ahead
    at ``distances`` (m along the optical axis from the camera): ``cy − f · (z − mount_z) / X``
    with the frame's own intrinsics (no crop). Where the TL view's rows come from."""
    full = replace(camera, crop=None, window=None)
    k = full.intrinsics()
    x = np.asarray(distances, np.float64)[:, None]
    z = np.array([HEAD_TOP, HEAD_BOTTOM])[None, :] - camera.mount_z
    return k[1, 2] - k[1, 1] * z / x
