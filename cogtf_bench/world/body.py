"""The ego's physical presence in the SUMO world: contact and lane occupancy, one step at a time.

:class:`SumoEgoBody` ties :mod:`cogtf_bench.world.contact` (what the ego hits stops it, and what
it hits stops) and :mod:`cogtf_bench.world.occupancy` (SUMO's traffic sees it on every lane it
covers) to one simulation, so that an environment calls three methods per step::

    body.resolve(ego, before, actors, dt)  # after the bicycle step, before moving the twin
    body.occupy(ego)                       # after SUMO's ego twin is moved, before sim.step()
    body.hold(ego, actors, time)           # after sim.step() with the new actors
"""

from __future__ import annotations

from cogtf_bench.world.actors import KIND_PEDESTRIAN, ActorSnapshot, SimulationError
from cogtf_bench.world.contact import ContactHolds, EgoContact
from cogtf_bench.world.ego import EgoState, EgoVehicleConfig
from cogtf_bench.world.layout import StaticLayout
from cogtf_bench.world.occupancy import LaneOccupancy
from cogtf_bench.world.road_network import RoadNetwork
from cogtf_bench.world.scenarios import ScenarioPlayer
from cogtf_bench.world.simulation import SumoSimulation


class SumoEgoBody:
    """The ego as a rigid body in one SUMO episode (build it after the ego and the scenario
    player are in the simulation)."""

    def __init__(
        self,
        sim: SumoSimulation,
        network: RoadNetwork,
        layout: StaticLayout,
        ego: EgoVehicleConfig,
        scenarios: ScenarioPlayer,
    ) -> None:
        self.sim = sim
        self.scenarios = scenarios
        self.contact = EgoContact(0.5 * ego.length, 0.5 * ego.width, layout.overlapping,
                                  layout.boxes)  # fmt: skip
        self.occupancy = LaneOccupancy(sim, network, 0.5 * ego.length, 0.5 * ego.width)
        self.holds = ContactHolds(self._stop, self._release)

    def resolve(
        self, ego: EgoState, before: tuple[float, float, float], actors: ActorSnapshot, dt: float
    ) -> bool:
        """Cut the ego's last move at what it hit; True if it was stopped. A vehicle it ran
        into is stopped now, before SUMO's step, so that it stays where the ego touches it."""
        stopped = self.contact.resolve(ego, before, actors, dt)
        if stopped:
            self.hold(ego, actors, self.sim.time)
        return stopped

    def occupy(self, ego: EgoState) -> None:
        """Shadows on the further lanes under the ego's footprint."""
        try:
            self.occupancy.update(ego.x, ego.y, ego.yaw)
        except SimulationError:
            raise
        except Exception as error:  # SUMO's own exception types
            raise SimulationError(f"SUMO refused the ego's lane shadows: {error}") from error

    def hold(self, ego: EgoState, actors: ActorSnapshot, time: float) -> None:
        """Stop the actors the ego touches now; let go of those untouched for a while."""
        touched = self.contact.touching(ego, actors)
        try:
            self.holds.update([actors.ids[i] for i in touched],
                              [int(actors.kinds[i]) for i in touched], time)  # fmt: skip
        except Exception as error:  # SUMO's own exception types
            raise SimulationError(f"SUMO could not stop an actor the ego hit: {error}") from error

    def _stop(self, actor_id: str, kind: int) -> None:
        if self.scenarios.is_prop(actor_id) or self.scenarios.set_paused(actor_id, True):
            return
        if kind == KIND_PEDESTRIAN:
            self.sim.hold_person(actor_id)
        else:
            self.sim.hold_vehicle(actor_id)

    def _release(self, actor_id: str, kind: int) -> None:
        if self.scenarios.is_prop(actor_id) or self.scenarios.set_paused(actor_id, False):
            return
        if kind == KIND_PEDESTRIAN:
            self.sim.release_person(actor_id)
        else:
            self.sim.release_vehicle(actor_id)
