"""CARLA's scenario trigger points placed on converted routes, as leaderboard 1.0 places them.

Input: an ``available_scenarios`` file (``townXX_all_scenarios.json`` of the leaderboard, or
TransFuser's per-type ``TownXX_ScenarioN.json``): per town, entries of ``scenario_type``
(``Scenario1`` … ``Scenario10``) with ``available_event_configurations``, each a trigger
``transform`` (CARLA frame: x, y metres, yaw degrees clockwise).

Placement, following leaderboard 1.0 (``RouteParser.scan_route_for_scenarios`` and
``RouteScenario._scenario_sampling``):

1. a trigger matches a route at the first dense route point within ``TRIGGER_THRESHOLD`` (2 m;
   the leaderboard measures in 3-D, here in the plane) whose heading is within
   ``TRIGGER_ANGLE_THRESHOLD`` (10°) of the trigger's yaw;
2. triggers within 2 m and 10° of an earlier one share its position;
3. per position one scenario is drawn with ``numpy.random.RandomState(seed)`` (the leaderboard's
   seed 0), in order of first appearance. (The leaderboard redraws when a drawn scenario's other
   actors stand where an earlier one's do; the files used here give no other actors' positions,
   so that redraw is not reproduced.)

The drawn scenario's parameters come from
:func:`cogtf_bench.planning.route_generation.scenario_at`, which also says whether the route can
play that type there (e.g. S8 needs the next junction to be a signalised left turn, as the
leaderboard's ``get_scenario_type`` does). The leaderboard's subtype check runs before the draw
(step 3) so candidates it rejects are never drawn; ``scenario_at``'s stricter checks (signalised
or not, a plain stretch for S3) run after it, and a drawn scenario that fails them is dropped and
counted. Types the project does not model (S2, S5, S6) are skipped and counted; any other type is
bad input (:class:`CarlaScenarioError`, one line).
"""

from __future__ import annotations

import json
import math
import os
import random
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cogtf_bench.planning.carla_routes import carla_to_sumo
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.planning.route_files import SCENARIO_TYPES
from cogtf_bench.planning.route_generation import scenario_at
from cogtf_bench.world.road_network import RoadNetwork

TRIGGER_THRESHOLD = 2.0  # metres (leaderboard 1.0 route_parser.py)
TRIGGER_ANGLE_THRESHOLD = 10.0  # degrees (leaderboard 1.0 route_parser.py)
LEADERBOARD_TYPES = tuple(f"Scenario{n}" for n in range(1, 11))
_DECISIONS = (RoadOption.LEFT, RoadOption.RIGHT, RoadOption.STRAIGHT)


class CarlaScenarioError(ValueError):
    """A scenario file cannot be read or names a scenario type leaderboard 1.0 does not have."""


@dataclass(frozen=True)
class Trigger:
    """One trigger point: our type name (``S7``), SUMO x, y (m) and yaw (radians CCW)."""

    kind: str
    x: float
    y: float
    yaw: float


def read_triggers(
    paths: list[str | os.PathLike], town: str, offset: tuple[float, float]
) -> tuple[list[Trigger], dict[str, int]]:
    """The modelled triggers of ``town`` in ``paths`` (SUMO frame) and the count skipped per
    unmodelled type; CarlaScenarioError names a file and an unknown type."""
    triggers, skipped = [], {}
    for path in map(Path, paths):
        try:
            payload = json.loads(path.read_text(encoding="utf-8"))
            towns = payload["available_scenarios"]
        except (OSError, ValueError, KeyError, TypeError) as error:
            raise CarlaScenarioError(f"{path.name}: not a CARLA scenario file ({error})") from None
        for per_town in towns:
            for entry in per_town.get(town, []):
                name = entry.get("scenario_type")
                if name not in LEADERBOARD_TYPES:
                    raise CarlaScenarioError(
                        f"{path.name}: unknown scenario type {name!r} in {town}; leaderboard 1.0 "
                        f"has {LEADERBOARD_TYPES[0]} … {LEADERBOARD_TYPES[-1]}"
                    )
                kind = "S" + name.removeprefix("Scenario")
                events = entry.get("available_event_configurations", [])
                if kind not in SCENARIO_TYPES:
                    skipped[kind] = skipped.get(kind, 0) + len(events)
                    continue
                for event in events:
                    t = event["transform"]
                    x, y, yaw = carla_to_sumo(float(t["x"]), float(t["y"]), float(t["yaw"]), offset)
                    triggers.append(Trigger(kind, x, y, yaw))
    return triggers, skipped


def match_position(route: DenseRoute, trigger: Trigger) -> int | None:
    """The first dense index within 2 m and 10° of the trigger, or None."""
    distance = np.hypot(route.points[:, 0] - trigger.x, route.points[:, 1] - trigger.y)
    error = np.degrees(np.abs((route.yaw - trigger.yaw + math.pi) % (2 * math.pi) - math.pi))
    hits = np.flatnonzero((distance < TRIGGER_THRESHOLD) & (error < TRIGGER_ANGLE_THRESHOLD))
    return int(hits[0]) if len(hits) else None


def leaderboard_subtype_ok(route: DenseRoute, kind: str, index: int) -> bool:
    """Leaderboard 1.0's ``get_scenario_type``: S4 needs the route's next decision to be a turn,
    S7 any decision, S8 a left and S9 a right turn; other types always pass."""
    options = route.road_options[index:]
    decisions = [RoadOption(int(o)) for o in options if RoadOption(int(o)) in _DECISIONS]
    following = decisions[0] if decisions else None
    return {
        "S4": following in (RoadOption.LEFT, RoadOption.RIGHT),
        "S7": following is not None,
        "S8": following == RoadOption.LEFT,
        "S9": following == RoadOption.RIGHT,
    }.get(kind, True)


def _same_position(a: Trigger, b: Trigger) -> bool:
    yaw = abs(math.degrees((a.yaw - b.yaw + math.pi) % (2 * math.pi) - math.pi))
    return math.hypot(a.x - b.x, a.y - b.y) < TRIGGER_THRESHOLD and yaw < TRIGGER_ANGLE_THRESHOLD


def place_scenarios(
    network: RoadNetwork, route: DenseRoute, triggers: list[Trigger], seed: int = 0
) -> tuple[list[dict], int]:
    """(scenarios in the project's format sorted by trigger index, number drawn but unplayable)."""
    groups: list[tuple[Trigger, list[tuple[Trigger, int]]]] = []
    for trigger in triggers:
        index = match_position(route, trigger)
        if index is None or not leaderboard_subtype_ok(route, trigger.kind, index):
            continue
        for anchor, members in groups:
            if _same_position(anchor, trigger):
                members.append((trigger, index))
                break
        else:
            groups.append((trigger, [(trigger, index)]))
    sampler = np.random.RandomState(seed)
    rng = random.Random(seed)
    placed, dropped = [], 0
    for _, members in groups:
        trigger, index = members[int(sampler.choice(len(members)))]
        scenario = scenario_at(network, route, trigger.kind, index, rng)
        if scenario is None:
            dropped += 1
        else:
            placed.append(scenario)
    placed.sort(key=lambda s: s["trigger_index"])
    return placed, dropped
