"""The creep rule of the released TransFuser agent: a car that has stood still for a long time is
pushed forward for a moment, unless the LiDAR sees something just ahead (docs/design.md §7).

Why: speed-conditioned imitation has inertia — a model that sees its own speed 0 learns that a
car at rest stays at rest (docs/benchmarks.md, "The quick profile: what drives, what was tried"),
so it may never leave a green light or a cleared queue. The later TransFuser release
(autonomousvision/transfuser, 2022, ``team_code_transfuser/submission_agent.py`` and
``config.py``) has this unblocking rule; the CVPR 2021 agent this study otherwise follows does
not. It is a departure, the same for every learned row, and can be turned off
(``params: {creep: false}`` in an agent config).

The released numbers, at 20 Hz: stood still (below 0.1 m/s) for more than 1100 steps (55 s,
"larger than the wait time at a red light") → 20 steps (1 s) with throttle at least 0.4 and no
brake, the steer as the controller gave it. While creeping, LiDAR points 0.5–1.5 m above the
ground in a box from the front bumper to 2.5 m ahead, ±0.8 × the ego's half width, stop it: brake,
and the creep stays pending. Ours reads that box from the BEV histogram's obstacle channel (points
above ``bev_split_m`` = 0.5 m; the histogram keeps no upper bound, so an overhang above 1.5 m
stops the creep too). Rows without LiDAR (AIM, CILRS) creep without the box, as the release's
AIM did.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cogtf_bench.sensors.lidar import LidarConfig


@dataclass(frozen=True)
class CreepConfig:
    """The rule's thresholds (simulation steps of 0.05 s, m/s, metres in the ego frame).

    stuck_steps: steps below ``stopped_speed`` before creeping. creep_steps: how long a creep
    lasts. throttle: the least throttle while creeping. box_ahead_m: (start, end) of the safety
    box ahead of the ego origin (the bounding-box centre): TransFuser's ego half length 2.45 m to
    2.5 m beyond it. box_half_width_m: 0.8 × TransFuser's ego half width (1.064 m).
    """

    stuck_steps: int = 1100
    creep_steps: int = 20
    throttle: float = 0.4
    stopped_speed: float = 0.1
    box_ahead_m: tuple[float, float] = (2.45, 4.95)
    box_half_width_m: float = 0.85


def obstacle_ahead(
    histogram: np.ndarray, box_ahead_m: tuple[float, float], half_width_m: float,
    lidar: LidarConfig | None = None,
) -> bool:  # fmt: skip
    """Whether the BEV histogram (2, rows, cols) has obstacle points (channel 1) in the box
    ``box_ahead_m`` (x from, to; m ahead of the ego origin) × ±``half_width_m`` (m)."""
    c = lidar or LidarConfig()
    _, rows, cols = histogram.shape
    ppm = c.bev_pixels_per_m
    # Row r covers x in [(rows-1-r)/ppm, (rows-r)/ppm); column k covers y in
    # [half-(k+1)/ppm, half-k/ppm) (cogtf_bench/sensors/lidar.py, bev_histogram).
    row_from = max(0, rows - math.ceil(box_ahead_m[1] * ppm))
    row_to = min(rows, rows - math.floor(box_ahead_m[0] * ppm))
    col_from = max(0, math.floor((c.bev_half_width_m - half_width_m) * ppm))
    col_to = min(cols, math.ceil((c.bev_half_width_m + half_width_m) * ppm))
    return bool(np.any(histogram[1, row_from:row_to, col_from:col_to] > 0))


class CreepRule:
    """Overrides a stuck car's control for a moment (module docstring). One per agent; ``reset``
    at the start of a route, ``apply`` on every simulation step's control."""

    def __init__(self, config: CreepConfig | None = None) -> None:
        self.config = config or CreepConfig()
        self.reset()

    def reset(self) -> None:
        self.stopped_steps = 0
        self.creep_left = 0
        self.creeps = 0  # creeps started this route (for the run's record)

    def apply(
        self, control: np.ndarray, speed: float, lidar: np.ndarray | None = None
    ) -> np.ndarray:
        """(steer, throttle, brake) after the rule, for ``speed`` in m/s and the BEV histogram
        ``lidar`` (None: no safety box). ``control`` is not modified."""
        cfg = self.config
        self.stopped_steps = self.stopped_steps + 1 if speed < cfg.stopped_speed else 0
        if self.stopped_steps > cfg.stuck_steps:  # as released: re-armed while still stopped
            self.creeps += self.creep_left == 0
            self.creep_left = cfg.creep_steps
        if self.creep_left == 0:
            return control
        out = np.array(control, dtype=np.float64)
        if lidar is not None and obstacle_ahead(lidar, cfg.box_ahead_m, cfg.box_half_width_m):
            out[1], out[2] = 0.0, 1.0  # something just ahead: wait, the creep stays pending
            return out
        out[1], out[2] = max(cfg.throttle, float(out[1])), 0.0
        self.creep_left -= 1
        return out
