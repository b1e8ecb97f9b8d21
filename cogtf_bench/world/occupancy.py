"""The ego on every lane its footprint covers, as SUMO's vehicles perceive it.

SUMO places the ego's twin on one lane (the lane nearest its front bumper, ``moveToXY``) and,
without the sublane model, its followers and neighbours see it on that lane only. An ego standing
at an angle across two lanes (mid lane change, or a learned agent drifting) is then invisible to
the second lane's traffic, which drives into it. :class:`LaneOccupancy` puts a *shadow vehicle*
on each further lane the footprint touches, its front at the footprint's front-most point on that
lane, so that lane's followers brake for it. Shadows are hidden vehicles
(:data:`~cogtf_bench.world.simulation.HIDDEN_PREFIX`): sensors and criteria see the ego, never
its shadows.

The alternative, SUMO's sublane model (``--lateral-resolution``), lets every vehicle occupy lanes
by its lateral position, but it slows each SUMO step and changes how all traffic changes lanes;
docs/benchmarks.md records what each costs.

World frame, metres and radians (docs/conventions.md).
"""

from __future__ import annotations

import math

import numpy as np

from cogtf_bench.world.road_network import RoadNetwork
from cogtf_bench.world.simulation import SumoSimulation

SHADOW_PREFIX = "hidden_shadow_"
# Footprint points sampled for the lanes it touches (ego frame, as fractions of the half length
# and half width): the corners, the middles of the sides and the centre.
_SAMPLES = np.array(
    [(fx, fy) for fx in (1.0, 0.0, -1.0) for fy in (1.0, 0.0, -1.0)], dtype=np.float64
)


def _project(shape: np.ndarray, x: float, y: float) -> tuple[float, float, float]:
    """The point of polyline ``shape`` (M, 2) nearest to (x, y), and the polyline's yaw there."""
    a = shape[:-1]
    d = shape[1:] - a
    length2 = np.maximum((d * d).sum(axis=1), 1e-12)
    t = np.clip(((x - a[:, 0]) * d[:, 0] + (y - a[:, 1]) * d[:, 1]) / length2, 0.0, 1.0)
    px = a[:, 0] + t * d[:, 0]
    py = a[:, 1] + t * d[:, 1]
    best = int(np.argmin((px - x) ** 2 + (py - y) ** 2))
    return float(px[best]), float(py[best]), math.atan2(d[best, 1], d[best, 0])


class LaneOccupancy:
    """Keeps one shadow vehicle on each further lane under the ego's footprint.

    Args:
        sim: the running simulation (its ego already added).
        network: the town's road network (lane raster and shapes).
        half_length, half_width: the ego's box, m.
    """

    def __init__(
        self, sim: SumoSimulation, network: RoadNetwork, half_length: float, half_width: float
    ) -> None:
        self.sim = sim
        self.network = network
        self._offsets = _SAMPLES * (half_length, half_width)
        self._half_length = half_length
        self._shadows: dict[int, str] = {}  # lane index -> shadow vehicle id
        self._count = 0

    @property
    def shadow_lanes(self) -> list[str]:
        """SUMO ids of the lanes that carry a shadow now."""
        return [self.network.lanes[index].id for index in self._shadows]

    def update(self, x: float, y: float, yaw: float) -> None:
        """Shadows for the ego's box centred at (x, y) m heading ``yaw`` rad (call after
        :meth:`SumoSimulation.move_ego` with the same pose)."""
        c, s = math.cos(yaw), math.sin(yaw)
        network = self.network
        if not self._shadows and self._one_lane(x, y, c, s):
            return  # the usual case: the four corners on one lane (or off the lanes)
        front_most: dict[int, tuple[float, float, float]] = {}  # lane -> (forward, x, y)
        for fx, fy in self._offsets:
            px, py = x + c * fx - s * fy, y + s * fx + c * fy
            lane = network.lane_at(px, py)
            if lane < 0:
                continue  # off road or inside a junction: SUMO's junction logic handles those
            best = front_most.get(lane)
            if best is None or fx > best[0]:
                front_most[lane] = (fx, px, py)
        if len(front_most) > 1:
            # SUMO maps the twin to the lane nearest its front bumper: that lane needs no shadow.
            bumper_x = x + self._half_length * c
            bumper_y = y + self._half_length * s
            try:
                own, _, _ = network.nearest_lane(bumper_x, bumper_y, yaw)
            except ValueError:
                own = -1
            front_most.pop(own, None)
        else:
            front_most.clear()
        for lane in list(self._shadows):
            if lane not in front_most:
                self._remove(lane)
        for lane, (_, px, py) in front_most.items():
            self._place(lane, px, py)

    def _one_lane(self, x: float, y: float, c: float, s: float) -> bool:
        """Whether the footprint's corners all lie on one lane (or none on a lane)."""
        hl, hw = self._offsets[0]
        lane_at = self.network.lane_at
        first = lane_at(x + c * hl - s * hw, y + s * hl + c * hw)
        for fx, fy in ((hl, -hw), (-hl, hw), (-hl, -hw)):
            lane = lane_at(x + c * fx - s * fy, y + s * fx + c * fy)
            if lane != first and (lane >= 0 or first >= 0):
                return False
        return True

    def _place(self, lane_index: int, px: float, py: float) -> None:
        lane = self.network.lanes[lane_index]
        sx, sy, lane_yaw = _project(lane.shape, px, py)
        shadow = self._shadows.get(lane_index)
        api = self.sim.api
        if shadow is None:
            self._count += 1
            shadow = f"{SHADOW_PREFIX}{self._count}"
            api.route.add(f"route_{shadow}", [lane.edge_id])
            api.vehicle.add(shadow, f"route_{shadow}", typeID=self.sim.shadow_type,
                            departLane=str(lane.lane_index), departSpeed="0")  # fmt: skip
            api.vehicle.setSpeedMode(shadow, 0)
            self._shadows[lane_index] = shadow
        self.sim.place_front(shadow, lane.edge_id, lane.lane_index, sx, sy, lane_yaw)

    def _remove(self, lane_index: int) -> None:
        shadow = self._shadows.pop(lane_index)
        self.sim.api.vehicle.remove(shadow)

    def clear(self) -> None:
        """Remove every shadow (the ego left the lanes, or the episode ends)."""
        for lane in list(self._shadows):
            self._remove(lane)
