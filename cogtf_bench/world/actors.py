"""What every world backend shares, with no simulator behind it: actor kinds, vehicle types,
the snapshot of the actors around the ego, and the error that ends an episode.

The SUMO boundary (:mod:`cogtf_bench.world.simulation`) and the highway-env backend
(:mod:`cogtf_bench.highway`) produce these; the sensors, the contact model, the expert and the
environments read them. World frame, box centres, metres, radians CCW from +x
(docs/conventions.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Actor kinds, as used for collisions (leaderboard categories) and by the sensors.
KIND_VEHICLE = 0
KIND_PEDESTRIAN = 1
KIND_BICYCLE = 2  # a vehicle for the leaderboard's collision categories
# A scenario's static prop (S3's blocker): drawn, hit and avoided as the car it looks like, but a
# collision with it is a layout one, as with CARLA's static.prop.* actors.
KIND_STATIC = 3


class SimulationError(RuntimeError):
    """The simulator reported an error or died; the episode cannot continue (``reset`` starts a new one)."""


@dataclass(frozen=True)
class VehicleTypeSpec:
    """A background vehicle type: dimensions in metres, SUMO vehicle class, max speed in m/s."""

    name: str
    vclass: str
    length: float
    width: float
    height: float
    max_speed: float
    weight: float  # relative frequency in the traffic mix


# A mix in the spirit of CARLA's blueprint library: cars of several sizes, vans, trucks, buses,
# motorbikes and bicycles (bicycles ride on the road, as in CARLA).
VEHICLE_TYPES: tuple[VehicleTypeSpec, ...] = (
    VehicleTypeSpec("car_compact", "passenger", 4.0, 1.7, 1.45, 16.0, 0.25),
    VehicleTypeSpec("car_sedan", "passenger", 4.7, 1.85, 1.45, 16.0, 0.3),
    VehicleTypeSpec("car_suv", "passenger", 4.9, 2.0, 1.75, 16.0, 0.15),
    VehicleTypeSpec("van", "delivery", 5.4, 2.1, 2.3, 14.0, 0.08),
    VehicleTypeSpec("truck", "truck", 8.5, 2.5, 3.4, 12.0, 0.05),
    VehicleTypeSpec("bus", "bus", 12.0, 2.55, 3.2, 12.0, 0.03),
    VehicleTypeSpec("motorcycle", "motorcycle", 2.2, 0.8, 1.5, 16.0, 0.07),
    VehicleTypeSpec("bicycle", "bicycle", 1.8, 0.65, 1.7, 5.5, 0.07),
)
VEHICLE_TYPE_BY_NAME = {t.name: t for t in VEHICLE_TYPES}
PEDESTRIAN_LENGTH = 0.5
PEDESTRIAN_WIDTH = 0.6
PEDESTRIAN_HEIGHT = 1.75


@dataclass(eq=False)
class ActorSnapshot:
    """Actors near the ego at one step, as parallel arrays (world frame, box centres).

    ``boxes`` (N, 5): cx, cy, yaw, half_length, half_width in metres/radians; ``speeds`` (N,) m/s;
    ``heights`` (N,) m; ``kinds`` (N,) int (KIND_*); ``ids`` the SUMO ids; ``types`` type names.
    """

    ids: list[str]
    types: list[str]
    kinds: np.ndarray
    boxes: np.ndarray
    speeds: np.ndarray
    heights: np.ndarray

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ActorSnapshot):
            return NotImplemented
        return (
            self.ids == other.ids
            and self.types == other.types
            and np.array_equal(self.kinds, other.kinds)
            and np.array_equal(self.boxes, other.boxes)
            and np.array_equal(self.speeds, other.speeds)
            and np.array_equal(self.heights, other.heights)
        )

    __hash__ = None  # mutable arrays inside

    @classmethod
    def empty(cls) -> ActorSnapshot:
        return cls([], [], np.zeros(0, np.int8), np.zeros((0, 5)), np.zeros(0), np.zeros(0))

    def __len__(self) -> int:
        return len(self.ids)

    def extended(self, other: ActorSnapshot) -> ActorSnapshot:
        """This snapshot followed by ``other``'s actors."""
        if not len(other):
            return self
        if not len(self):
            return other
        return ActorSnapshot(
            self.ids + other.ids,
            self.types + other.types,
            np.concatenate([self.kinds, other.kinds]),
            np.concatenate([self.boxes, other.boxes]),
            np.concatenate([self.speeds, other.speeds]),
            np.concatenate([self.heights, other.heights]),
        )
