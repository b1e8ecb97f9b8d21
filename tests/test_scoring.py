"""Leaderboard 1.0 maths and the checkpoint file, against hand-computed numbers."""

from __future__ import annotations

import json
import math

import pytest

from cogtf_bench.leaderboard import scoring as S


def infr(**counts: int) -> dict[str, list[str]]:
    return {key: [f"{key} #{i}" for i in range(n)] for key, n in counts.items()}


def record(
    index: int,
    rc: float,
    route_length: float = 100.0,
    status: str = "Failed",
    distance: float | None = None,
    outside: float = 0.0,
    **counts: int,
) -> dict:
    return S.route_record(
        f"RouteScenario_{index}",
        index,
        status,
        infr(**counts),
        rc,
        route_length,
        10.0,
        1.0,
        outside,
        distance,
    )


def test_penalty_products():
    assert S.infraction_penalty(
        {"collisions_vehicle": 2, "collisions_pedestrian": 1, "red_light": 1}
    ) == pytest.approx(0.6**2 * 0.5 * 0.7)  # 0.126
    # 1 layout + 1 stop sign + 10 % outside route lanes: 0.65 * 0.8 * 0.9 = 0.468
    assert S.infraction_penalty(
        {"collisions_layout": 1, "stop_infraction": 1}, 10.0
    ) == pytest.approx(0.468)
    # route_dev / timeout / blocked carry no penalty
    assert S.infraction_penalty({"route_dev": 1, "route_timeout": 1, "vehicle_blocked": 1}) == 1.0


def test_route_record_format_and_scores():
    r = record(0, 80.0, collisions_vehicle=2, collisions_pedestrian=1, red_light=1)
    assert set(r) >= {"index", "route_id", "status", "infractions", "scores", "meta"}
    assert list(r["infractions"]) == list(S.INFRACTION_KEYS)
    assert r["scores"]["score_penalty"] == pytest.approx(0.126)
    assert r["scores"]["score_composed"] == pytest.approx(80 * 0.126)  # 10.08
    assert r["meta"] == {
        "route_length": 100.0,
        "duration_game": 10.0,
        "duration_system": 1.0,
        "outside_route_lanes_percentage": 0.0,
    }
    assert r["num_infractions"] == 4
    with pytest.raises(ValueError, match="unknown route status"):
        S.route_record("r", 0, "Finished", {}, 10.0, 100.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="unknown infraction key"):
        S.route_record("r", 0, "Failed", {"collisions_car": []}, 10.0, 100.0, 0.0, 0.0)


def test_a_run_that_never_started_scores_zero_and_a_crash_mid_run_keeps_its_rc():
    r = S.crashed_record("RouteScenario_4", 4, 321.0)
    assert r["status"] == "Failed - Simulation crashed"
    assert r["scores"] == {"score_route": 0.0, "score_penalty": 1.0, "score_composed": 0.0}
    assert r["meta"]["route_length"] == 321.0
    setup = S.crashed_record("r", 5, 10.0, status="Failed - Agent couldn't be set up")
    assert setup["scores"]["score_composed"] == 0.0
    r = S.route_record("r", 1, "Failed - Agent crashed", infr(red_light=1), 60.0, 100, 5, 5)
    assert r["scores"] == pytest.approx(
        {"score_route": 60.0, "score_penalty": 0.7, "score_composed": 42.0}
    )
    with pytest.raises(ValueError):
        S.crashed_record("r", 0, 10.0, status="Failed")


def test_global_means_and_sample_std():
    # RC 100, 80, 60; IP 1, 0.6, 0.5 * 0.7 = 0.35; DS 100, 48, 21.
    records = [
        record(0, 100.0, status="Completed"),
        record(1, 80.0, collisions_vehicle=1),
        record(2, 60.0, collisions_pedestrian=1, red_light=1),
    ]
    g = S.global_record(records)
    assert g["scores"]["score_route"] == pytest.approx(80.0)
    assert g["scores"]["score_penalty"] == pytest.approx(0.65)
    assert g["scores"]["score_composed"] == pytest.approx(169 / 3)  # 56.33, not 80 * 0.65 = 52
    assert g["scores_std_dev"]["score_route"] == pytest.approx(20.0)  # sqrt((400+0+400)/2)
    assert g["scores_std_dev"]["score_penalty"] == pytest.approx(
        math.sqrt((0.35**2 + 0.05**2 + 0.3**2) / 2)
    )
    ds_mean = 169 / 3
    assert g["scores_std_dev"]["score_composed"] == pytest.approx(
        math.sqrt(((100 - ds_mean) ** 2 + (48 - ds_mean) ** 2 + (21 - ds_mean) ** 2) / 2)
    )
    assert (g["route_id"], g["index"], g["status"]) == (-1, -1, "Failed")
    assert g["meta"]["exceptions"] == [
        ["RouteScenario_1", 1, "Failed"],
        ["RouteScenario_2", 2, "Failed"],
    ]
    one = S.global_record(records[:1])
    assert one["scores_std_dev"] == {
        "score_route": 0.0,
        "score_penalty": 0.0,
        "score_composed": 0.0,
    }
    assert one["status"] == "Completed"


def test_infractions_per_completed_km_summed_over_routes_and_per_km_driven():
    # Route A: 1000 m, RC 100 (1.0 km completed; odometer 1.0 km), 2 vehicle collisions, 1 red
    # light. Route B: 500 m, RC 60 (0.3 km completed; no odometer: the same 0.3 km),
    # 1 vehicle collision, 1 red light. Route C: RC 0 with a collision: skipped by the
    # leaderboard ("the vehicle hasn't moved"), counted in the totals.
    a = record(
        0,
        100.0,
        route_length=1000.0,
        status="Completed",
        distance=1000.0,
        collisions_vehicle=2,
        red_light=1,
    )
    b = record(1, 60.0, route_length=500.0, collisions_vehicle=1, red_light=1)
    c = record(2, 0.0, route_length=400.0, distance=0.0, collisions_vehicle=1)
    g = S.global_record([a, b, c])
    # Leaderboard 1.0: sum over routes of count / completed km: 2/1 + 1/0.3.
    assert g["infractions"]["collisions_vehicle"] == pytest.approx(2 + 1 / 0.3)  # 5.333
    assert g["infractions"]["red_light"] == pytest.approx(1 + 1 / 0.3)
    assert g["infractions"]["collisions_layout"] == 0.0
    # The report's rate: total counts over total km driven.
    assert g["meta"]["distance_driven_km"] == pytest.approx(1.3)
    assert g["infractions_per_km_driven"]["collisions_vehicle"] == pytest.approx(4 / 1.3)
    assert g["infractions_per_km_driven"]["red_light"] == pytest.approx(2 / 1.3)
    assert g["infractions_total"]["collisions_vehicle"] == 4
    # The paper's red-light column: mean count per route.
    assert g["infractions_per_route"]["red_light"] == pytest.approx(2 / 3)
    # The checkpoint's values are the leaderboard's figures, "%.3f".
    values = S.build_results([a, b, c], total=3)["values"]
    assert values[4] == "5.333" and values[6] == "4.333"
    assert g["meta"]["total_length"] == pytest.approx(1900.0)
    assert g["meta"]["duration_game"] == pytest.approx(30.0)
    assert g["meta"]["duration_system"] == pytest.approx(3.0)


def test_exceptions_are_listed_only_when_a_route_failed():
    g = S.global_record([record(0, 100.0, status="Completed")])
    assert "exceptions" not in g["meta"] and g["status"] == "Completed"
    g = S.global_record([record(0, 100.0, status="Completed"), record(1, 5.0)])
    assert g["meta"]["exceptions"] == [["RouteScenario_1", 1, "Failed"]]


def test_completed_routes_counts_only_the_completed_status():
    records = [record(0, 100.0, status="Completed"), record(1, 100.0, status="Failed - Agent timed out"),
               record(2, 40.0), record(3, 100.0, status="Completed")]  # fmt: skip
    assert S.completed_routes(records) == 2
    assert S.completed_routes([]) == 0


def test_keypoint_route_length():
    assert S.keypoint_route_length([(0, 0, 0.0), (3, 4, 1.0), (3, 10, 0.0)]) == pytest.approx(11)


def test_zero_distance_does_not_divide_by_zero():
    g = S.global_record([S.crashed_record("r", 0, 100.0)])
    assert g["infractions"]["red_light"] == 0.0


def test_checkpoint_layout_progress_and_entry_status():
    records = [record(1, 50.0, collisions_vehicle=1), record(0, 100.0, status="Completed")]
    partial = S.build_results(records, total=3, sensors=[{"id": "rgb"}])
    assert set(partial) == {
        "_checkpoint",
        "entry_status",
        "eligible",
        "sensors",
        "values",
        "labels",
    }
    assert partial["_checkpoint"]["progress"] == [2, 3]
    assert [r["index"] for r in partial["_checkpoint"]["records"]] == [0, 1]  # sorted by index
    assert partial["entry_status"] == "Started" and partial["eligible"] is False
    assert partial["labels"] == S.LABELS and len(partial["values"]) == 12
    # DS (100 + 50 * 0.6) / 2 = 65, RC (100 + 50) / 2 = 75, IP (1 + 0.6) / 2 = 0.8
    assert partial["values"][:3] == ["65.000", "75.000", "0.800"]
    done = S.build_results(records + [record(2, 10.0)], total=3)
    assert done["entry_status"] == "Finished" and done["eligible"] is True
    # save_global_record: a route status naming the agent -> "Finished with agent errors".
    timed_out = record(2, 10.0, status="Failed - Agent timed out")
    errors = S.build_results(records + [timed_out], total=3)
    assert errors["entry_status"] == "Finished with agent errors" and errors["eligible"] is True
    crashed = S.build_results(records, total=3, entry_status="Crashed")
    assert crashed["entry_status"] == "Crashed" and crashed["eligible"] is False
    with pytest.raises(ValueError):
        S.build_results(records, total=3, entry_status="Done")


def test_a_route_whose_simulation_crashed_is_missing_data_until_it_is_run_again():
    # save_global_record: the RouteIndexer's progress does not pass a simulation crash, so the
    # finished entry is "Finished with missing data" (not eligible) until a resume reruns it.
    records = [record(0, 100.0, status="Completed"), record(1, 30.0, status="Completed")]
    crashed = record(2, 40.0, status="Failed - Simulation crashed")
    results = S.build_results(records + [crashed], total=3)
    assert results["_checkpoint"]["progress"] == [2, 3]
    assert results["entry_status"] == "Finished with missing data"
    assert results["eligible"] is False
    S.merge_record(results, record(2, 100.0, status="Completed"))  # the rerun replaces it
    assert results["_checkpoint"]["progress"] == [3, 3]
    assert results["entry_status"] == "Finished" and results["eligible"] is True


def test_merge_record_replaces_same_route_and_index():
    results = S.build_results([record(0, 20.0), record(1, 40.0)], total=3)
    S.merge_record(results, record(0, 100.0, status="Completed"))
    scores = [r["scores"]["score_route"] for r in results["_checkpoint"]["records"]]
    assert scores == [100.0, 40.0]
    assert results["_checkpoint"]["progress"] == [2, 3]
    S.merge_record(results, record(2, 60.0))
    assert results["_checkpoint"]["progress"] == [3, 3]
    assert results["entry_status"] == "Finished"
    assert results["_checkpoint"]["global_record"]["scores"]["score_route"] == pytest.approx(
        (100 + 40 + 60) / 3
    )


def test_checkpoint_round_trip(tmp_path):
    path = tmp_path / "results" / "town05_short.json"
    results = S.build_results(
        [
            record(0, 100.0, status="Completed", distance=101.0),
            S.crashed_record("RouteScenario_1", 1, 90.0),
        ],
        total=2,
    )
    S.save_results(path, results)
    assert S.load_results(path) == json.loads(json.dumps(results))
    assert not list(path.parent.glob("*.tmp-*"))  # written through a temporary file


def test_corrupt_results_files_are_named(tmp_path):
    path = tmp_path / "res.json"
    results = S.build_results([record(0, 100.0), record(1, 50.0)], total=2)
    S.save_results(path, results)
    text = path.read_text()

    path.write_text(text[: len(text) // 2])  # a truncated file
    with pytest.raises(S.ResultsError, match=r"res\.json: not valid JSON at line \d+"):
        S.load_results(path)

    path.write_text("")
    with pytest.raises(S.ResultsError, match="empty"):
        S.load_results(path)

    broken = json.loads(text)
    del broken["_checkpoint"]["records"][1]["scores"]["score_route"]
    path.write_text(json.dumps(broken))
    with pytest.raises(S.ResultsError, match=r"_checkpoint\.records\[1\]\.scores\.score_route"):
        S.load_results(path)

    broken = json.loads(text)
    broken["_checkpoint"]["records"][0]["infractions"]["red_light"] = "oops"
    path.write_text(json.dumps(broken))
    with pytest.raises(S.ResultsError, match=r"records\[0\]\.infractions\.red_light"):
        S.load_results(path)

    broken = json.loads(text)
    broken["_checkpoint"]["records"][1]["index"] = 0
    broken["_checkpoint"]["records"][1]["route_id"] = "RouteScenario_0"
    path.write_text(json.dumps(broken))
    with pytest.raises(S.ResultsError, match="duplicate"):
        S.load_results(path)

    with pytest.raises(S.ResultsError, match="does not exist"):
        S.load_results(tmp_path / "missing.json")
