"""A small synthetic CARLA data folder in CARLA's own formats, for tests that must run (and be able
to fail) where the real CARLA data is absent.

- the net: tests/small_net.py's grid netconverted with a non-zero ``netOffset`` (as CARLA's
  nets are: netconvert shifts OpenDRIVE's coordinates by it), saved where Scenic's Town05 net
  lies in a data folder (``scenic/assets/maps/CARLA/Town05.net.xml``);
- a leaderboard-format route file whose keypoints are computed from that net's lanes and written
  in CARLA's frame (x − ox, −(y − oy), yaw mirrored, degrees clockwise), each moved 0.4 m
  sideways and turned 4° so that matching has something to do;
- an ``all_scenarios``-format scenario file with triggers on the route's own points;
- a provenance manifest over these temp files (``cogtf-carla-assets/2``).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from small_net import build_small_net

from cogtf_bench.planning.dense_route import DenseRoute, plan_route
from cogtf_bench.world.carla_assets import DATA_ENV, MANIFEST_FORMAT, git_blob_id
from cogtf_bench.world.road_network import RoadNetwork

# Tests on the real CARLA data run only where a user names the folder (it is not in the
# repository: docs/carla_towns.md, "Getting the data").
REAL_DATA = os.environ.get(DATA_ENV) or None
needs_real_data = pytest.mark.skipif(
    REAL_DATA is None,
    reason=f"the CARLA data is not in the repository; set {DATA_ENV}=DIR to run these "
    "(docs/carla_towns.md, 'Getting the data')",
)
OFFSET = (270.79, 200.31)  # the fixture net's netOffset (Town05's, as it happens)
# East along the bottom row, left at the signalised n10, north through the signalised n11.
ROUTE_LANES = ("e00_10_1", "e10_11_1", "e11_12_1")
SIDEWAYS_M = 0.4  # each keypoint is moved this far to the left of its lane's centre line
TURN_DEG = 4.0  # ... and its yaw turned this much counter-clockwise
NET = "scenic/assets/maps/CARLA/Town05.net.xml"
ROUTES = "transfuser_cvpr2021/leaderboard/data/evaluation_routes/routes_town05_long.xml"
SCENARIOS = "transfuser_cvpr2021/leaderboard/data/scenarios/town05_all_scenarios.json"
SOURCES = {
    name: {
        "repository": f"https://example.invalid/{name}",
        "ref": "main",
        "commit": "0" * 40,
        "licence": "test fixture",
    }
    for name in ("scenic", "transfuser_cvpr2021")
}


def to_carla(x: float, y: float, yaw: float) -> tuple[float, float, float]:
    """SUMO net (x, y m, yaw radians CCW) → CARLA (x, y m, yaw degrees clockwise)."""
    return x - OFFSET[0], -(y - OFFSET[1]), -math.degrees(yaw)


def lane_point(network: RoadNetwork, lane_id: str, fraction: float = 0.5):
    """(x, y, heading radians CCW) at ``fraction`` of a lane's length (SUMO frame)."""
    shape = network.lane(lane_id).shape
    steps = np.diff(shape, axis=0)
    cumulative = np.concatenate([[0.0], np.cumsum(np.hypot(*steps.T))])
    s = fraction * cumulative[-1]
    k = min(int(np.searchsorted(cumulative, s, side="right")) - 1, len(steps) - 1)
    t = (s - cumulative[k]) / max(cumulative[k + 1] - cumulative[k], 1e-9)
    x, y = shape[k] + t * steps[k]
    return float(x), float(y), float(math.atan2(steps[k][1], steps[k][0]))


def route_keypoints(network: RoadNetwork) -> list[tuple[float, float, float]]:
    """The route's keypoints on its lanes' centre lines (SUMO frame, yaw radians CCW)."""
    return [lane_point(network, lane) for lane in ROUTE_LANES]


def _waypoint(x: float, y: float, yaw_deg: float) -> str:
    return (
        f'    <waypoint pitch="0.0" roll="0.0" x="{x:.3f}" y="{y:.3f}" yaw="{yaw_deg:.3f}" '
        'z="0.0"/>'
    )


def route_file_text(network: RoadNetwork, off_lane: tuple[int, float] | None = None) -> str:
    """Leaderboard route XML (route id 3) in CARLA's frame; ``off_lane=(k, d)`` moves keypoint k
    ``d`` metres to the left of its lane instead of SIDEWAYS_M."""
    lines = ["<?xml version='1.0' encoding='utf-8'?>", "<routes>", '  <route id="3" town="Town05">']
    for k, (x, y, yaw) in enumerate(route_keypoints(network)):
        side = off_lane[1] if off_lane and off_lane[0] == k else SIDEWAYS_M
        x, y = x - side * math.sin(yaw), y + side * math.cos(yaw)
        lines.append(_waypoint(*to_carla(x, y, yaw + math.radians(TURN_DEG))))
    return "\n".join([*lines, "  </route>", "</routes>", ""])


def trigger_event(route: DenseRoute, index: int, turn_deg: float = 0.0) -> dict:
    """An ``available_event_configurations`` entry at dense point ``index`` (CARLA frame; the
    leaderboard's files give the numbers as strings)."""
    x, y = route.points[index]
    cx, cy, cyaw = to_carla(float(x), float(y), float(route.yaw[index]) + math.radians(turn_deg))
    transform = {"pitch": "0", "x": f"{cx:.3f}", "y": f"{cy:.3f}", "yaw": f"{cyaw:.3f}", "z": "0"}
    return {"transform": transform}


def scenario_document(route: DenseRoute) -> dict:
    """Triggers in the leaderboard's ``all_scenarios`` format: S3 on the plain stretch of
    e10_11 (and one there facing the other way), S7 25 m before the signalised n11 the route
    crosses straight, and S2 (not modelled: skipped). Indices are dense points (1 m apart)."""
    e10_11 = next(i for i, lane in enumerate(route.lane_ids) if lane.startswith("e10_11"))
    n11 = next(i for i, lane in enumerate(route.lane_ids) if lane.startswith(":n11"))
    entries = [
        ("Scenario3", [trigger_event(route, e10_11 + 24), trigger_event(route, e10_11 + 44, 180)]),
        ("Scenario7", [trigger_event(route, n11 - 25)]),
        ("Scenario2", [trigger_event(route, 40)]),
    ]
    return {
        "available_scenarios": [
            {
                "Town05": [
                    {"available_event_configurations": events, "scenario_type": kind}
                    for kind, events in entries
                ]
            }
        ]
    }


def write_manifest(root: Path, paths: list[str], target: Path) -> Path:
    """A ``cogtf-carla-assets/2`` manifest over ``root/<path>`` files (path = source/upstream)."""
    files = []
    for path in paths:
        data = (root / path).read_bytes()
        source, upstream = path.split("/", 1)
        files.append(
            {
                "source": source,
                "upstream_path": upstream,
                "upstream_blob": git_blob_id(data),
                "bytes": len(data),
                "sha256": hashlib.sha256(data).hexdigest(),
            }
        )
    payload = {"format": MANIFEST_FORMAT, "sources": SOURCES, "files": files}
    target.write_text(json.dumps(payload, indent=2) + "\n")
    return target


@dataclass(frozen=True)
class CarlaFixture:
    """The synthetic data folder, its manifest (outside it) and the net loaded."""

    data: Path
    manifest: Path
    network: RoadNetwork

    @property
    def routes(self) -> Path:
        return self.data / ROUTES

    @property
    def scenarios(self) -> Path:
        return self.data / SCENARIOS


def build_carla_data(folder: Path) -> CarlaFixture:
    """Write the synthetic CARLA data folder under ``folder/data`` and its manifest."""
    built = build_small_net(
        folder / "build", ("--offset.x", str(OFFSET[0]), "--offset.y", str(OFFSET[1]))
    )
    data = folder / "data"
    (data / NET).parent.mkdir(parents=True)
    shutil.copyfile(built, data / NET)
    network = RoadNetwork.load(data / NET)
    (data / ROUTES).parent.mkdir(parents=True)
    (data / ROUTES).write_text(route_file_text(network))
    dense = plan_route(network, route_keypoints(network))
    (data / SCENARIOS).parent.mkdir(parents=True)
    (data / SCENARIOS).write_text(json.dumps(scenario_document(dense), indent=2))
    manifest = write_manifest(data, [NET, ROUTES, SCENARIOS], folder / "provenance.json")
    return CarlaFixture(data, manifest, network)
