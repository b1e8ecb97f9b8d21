"""CARLA's scenario trigger points placed on converted routes (carla_scenarios,
convert-carla-scenarios).

The synthetic data folder (tests/carla_fixtures.py: triggers in the leaderboard's all_scenarios
format on the fixture route's own points) runs everywhere; Town05 Long with TransFuser's trigger
files only where ``COGTF_CARLA_DATA`` names the real data (it is not in the repository).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from carla_fixtures import REAL_DATA, needs_real_data

from cogtf_bench import cli
from cogtf_bench.planning.carla_routes import convert_routes, net_offset
from cogtf_bench.planning.carla_scenarios import (
    CarlaScenarioError,
    match_position,
    place_scenarios,
    read_triggers,
)
from cogtf_bench.planning.dense_route import plan_route
from cogtf_bench.planning.route_files import load_scenarios, read_routes
from cogtf_bench.world.carla_assets import carla_net_path
from cogtf_bench.world.road_network import RoadNetwork


def _convert(fixture, out: Path) -> Path:
    """The fixture's route file converted into ``out`` (through the CLI); the set's XML."""
    args = ["convert-carla-routes", str(fixture.routes), "--carla-data", str(fixture.data),
            "--out", str(out)]  # fmt: skip
    assert cli.main(args) == 0
    return out / "carla_town05_long.xml"


def test_triggers_are_placed_where_the_route_meets_them(synthetic_carla, tmp_path, capsys):
    routes = _convert(synthetic_carla, tmp_path / "routes")
    out = tmp_path / "scenarios"
    args = ["convert-carla-scenarios", str(routes), str(synthetic_carla.scenarios),
            "--carla-data", str(synthetic_carla.data), "--out", str(out)]  # fmt: skip
    assert cli.main(args) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[-1] == (
        f"wrote {out / 'carla_town05_long_scenarios.json'}: 2 scenarios {{'S3': 1, 'S7': 1}}; "
        "0 drawn but not playable; skipped types {'S2': 1}"
    )
    network = synthetic_carla.network
    (route,) = read_routes(routes)
    dense = plan_route(network, route.keypoints)
    triggers, _ = read_triggers([synthetic_carla.scenarios], "Town05", net_offset(network.path))
    placed = json.loads((out / "carla_town05_long_scenarios.json").read_text())["routes"]["3"]
    s3, s7 = placed
    assert [s3["type"], s7["type"]] == ["S3", "S7"]
    # Each at the first dense point within 2 m and 10° of its CARLA trigger; the S3 trigger
    # facing the other way meets the route nowhere.
    assert [match_position(dense, t) for t in triggers] == [
        s3["trigger_index"],
        None,
        s7["trigger_index"],
    ]
    for scenario, trigger in ((s3, triggers[0]), (s7, triggers[2])):
        x, y = scenario["trigger"]
        assert math.hypot(x - trigger.x, y - trigger.y) < 2.0
    assert s3["params"]["parked_vehicle"] and s7["params"]["vehicles"]
    # Beside the routes (same folder), the file is the set's scenarios.
    (routes.parent / "carla_town05_long_scenarios.json").write_bytes(
        (out / "carla_town05_long_scenarios.json").read_bytes()
    )
    assert load_scenarios(routes)["3"] == placed


def test_unknown_types_are_one_line_and_unmodelled_ones_are_skipped(
    synthetic_carla, tmp_path, capsys
) -> None:
    event = {"transform": {"x": 0.0, "y": 0.0, "yaw": 0.0, "z": 0.0, "pitch": 0.0}}
    doc = {"available_scenarios": [{"Town05": [
        {"scenario_type": "Scenario2", "available_event_configurations": [event, event]}]}]}  # fmt: skip
    unmodelled = tmp_path / "s2.json"
    unmodelled.write_text(json.dumps(doc))
    triggers, skipped = read_triggers([unmodelled], "Town05", (0.0, 0.0))
    assert triggers == [] and skipped == {"S2": 2}
    doc["available_scenarios"][0]["Town05"][0]["scenario_type"] = "Scenario11"
    bad = tmp_path / "s11.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(CarlaScenarioError, match="unknown scenario type 'Scenario11'"):
        read_triggers([bad], "Town05", (0.0, 0.0))
    routes = _convert(synthetic_carla, tmp_path / "routes")
    capsys.readouterr()
    out = tmp_path / "scenarios"
    args = ["convert-carla-scenarios", str(routes), str(bad), "--carla-data",
            str(synthetic_carla.data), "--out", str(out)]  # fmt: skip
    assert cli.main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "s11.json: unknown scenario type 'Scenario11' in Town05" in err[0]
    assert not out.exists()


def test_frame_of_triggers(tmp_path) -> None:
    event = {"transform": {"x": 1.0, "y": 2.0, "yaw": 30.0}}
    doc = {"available_scenarios": [{"Town05": [
        {"scenario_type": "Scenario1", "available_event_configurations": [event]}]}]}  # fmt: skip
    path = tmp_path / "s1.json"
    path.write_text(json.dumps(doc))
    (trigger,), _ = read_triggers([path], "Town05", (10.0, 20.0))
    assert (trigger.x, trigger.y) == (11.0, 18.0) and trigger.yaw == pytest.approx(-math.pi / 6)


# ------------------------------------------------------------------- the real data (optional)
@pytest.fixture(scope="module")
def placed():
    root = Path(REAL_DATA) / "transfuser_2022/leaderboard/data/training/scenarios"
    files = sorted(root.glob("Scenario*/Town05_Scenario*.json"))
    network = RoadNetwork.load(carla_net_path("Town05", REAL_DATA))
    triggers, skipped = read_triggers(files, "Town05", net_offset(network.path))
    source = Path(REAL_DATA) / "transfuser_cvpr2021/leaderboard/data/evaluation_routes"
    converted = convert_routes(source / "routes_town05_long.xml", network, use_yaw=False)
    dense = {c.route.id: plan_route(network, c.route.keypoints) for c in converted}
    result = {rid: place_scenarios(network, route, triggers) for rid, route in dense.items()}
    return files, triggers, skipped, dense, result


@needs_real_data
def test_every_placed_trigger_is_a_carla_trigger_on_the_route(placed) -> None:
    files, triggers, skipped, dense, result = placed
    assert len(files) == 7 and skipped == {}
    counts: dict[str, int] = {}
    for items, _ in result.values():
        for s in items:
            counts[s["type"]] = counts.get(s["type"], 0) + 1
    # docs/carla_towns.md's measurement.
    assert counts == {"S1": 15, "S10": 24, "S3": 19, "S4": 48, "S7": 54, "S8": 4, "S9": 14}
    assert sum(dropped for _, dropped in result.values()) == 9
    for rid, (items, _) in result.items():
        route = dense[rid]
        for s in items:
            i = s["trigger_index"]
            assert s["trigger"] == pytest.approx(route.points[i].tolist(), abs=0.01)
            if s["type"] == "S1":  # moved to the nearest plain lane point (≤ 15 m)
                continue
            # The trigger index is the first route point within 2 m and 10° of a CARLA trigger
            # of the same type.
            assert any(t.kind == s["type"] and match_position(route, t) == i for t in triggers)
