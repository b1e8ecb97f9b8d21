"""Leaderboard route files converted onto CARLA's SUMO nets (carla_routes, convert-carla-routes).

The synthetic data folder (tests/carla_fixtures.py: a net with a non-zero netOffset and a route
file computed from its lanes in CARLA's frame) runs everywhere; the Town05 files only where
``COGTF_CARLA_DATA`` names the real data (it is not in the repository).
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest
from carla_fixtures import (
    OFFSET,
    REAL_DATA,
    ROUTE_LANES,
    SIDEWAYS_M,
    TURN_DEG,
    lane_point,
    needs_real_data,
    route_file_text,
)

from cogtf_bench import cli
from cogtf_bench.planning.carla_routes import (
    CarlaRouteError,
    carla_to_sumo,
    convert_routes,
    net_offset,
    write_converted,
)
from cogtf_bench.planning.dense_route import plan_route
from cogtf_bench.planning.route_files import read_routes
from cogtf_bench.world.carla_assets import carla_net_path
from cogtf_bench.world.road_network import RoadNetwork

LEADERBOARD = {"rule": "leaderboard", "max_offset_m": 1.0, "max_yaw_deg": 10.0}


def _one_error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


def test_frame_conversion_mirrors_y_and_yaw() -> None:
    x, y, yaw = carla_to_sumo(10.0, -20.0, 90.0, (270.79, 200.31))
    assert (x, y) == pytest.approx((280.79, 220.31))
    assert yaw == pytest.approx(-math.pi / 2)  # CARLA's 90° (towards +y, south) is SUMO's south


def test_keypoints_land_on_the_lanes_they_were_taken_from(synthetic_carla, tmp_path, capsys):
    network = synthetic_carla.network
    assert net_offset(network.path) == OFFSET  # non-zero: a frame error cannot hide
    out = tmp_path / "out"
    args = ["convert-carla-routes", str(synthetic_carla.routes), "--carla-data",
            str(synthetic_carla.data), "--out", str(out)]  # fmt: skip
    assert cli.main(args) == 0
    assert capsys.readouterr().out.split() == [
        "wrote",
        str(out / "carla_town05_long.xml"),
        "wrote",
        str(out / "carla_town05_long.json"),
    ]
    (route,) = read_routes(out / "carla_town05_long.xml")
    report = json.loads((out / "carla_town05_long.json").read_text())["routes"]["3"]
    assert route.town == "CarlaTown05" and len(route.keypoints) == len(ROUTE_LANES)
    for (x, y, yaw), match, lane in zip(
        route.keypoints, report["keypoints"], ROUTE_LANES, strict=True
    ):
        lx, ly, lyaw = lane_point(network, lane)
        # Each keypoint (0.4 m and 4° off in the file) goes back onto its own lane.
        assert match["lane_id"] == lane
        assert match["offset"] == pytest.approx(SIDEWAYS_M, abs=0.01) and match["offset"] <= 1.0
        assert match["yaw_error"] == pytest.approx(TURN_DEG, abs=0.01) and match["yaw_error"] <= 10
        assert math.hypot(x - lx, y - ly) < 0.01 and yaw == pytest.approx(lyaw)
    assert route.length == pytest.approx(plan_route(network, route.keypoints).length, abs=0.05)
    assert report["length_m"] == route.length


def test_a_keypoint_off_every_lane_is_one_line_and_writes_nothing(
    synthetic_carla, tmp_path, capsys
):
    network = synthetic_carla.network
    source = tmp_path / "routes_town05_bad.xml"
    source.write_text(route_file_text(network, off_lane=(1, 30.0)))  # keypoint 1: 30 m left
    out = tmp_path / "out"
    args = ["convert-carla-routes", str(source), "--carla-data", str(synthetic_carla.data),
            "--out", str(out)]  # fmt: skip
    assert cli.main(args) == 2
    line = _one_error_line(capsys)
    assert line.startswith(
        "cogtf-bench convert-carla-routes: routes_town05_bad.xml: route 3 keypoint 1"
    )
    # The nearest lane heading the keypoint's way is the route lane's left neighbour.
    x, _, yaw = lane_point(network, ROUTE_LANES[1])
    left = network.lane(ROUTE_LANES[1][:-1] + "2")
    expected = abs(x - 30.0 * math.sin(yaw) - float(left.shape[0][0]))  # the lane runs north
    found = re.search(r"\((\S+)\) is (\d+\.\d\d) m away \(limit 1 m\)", line)
    assert found and found.group(1) == left.id
    assert float(found.group(2)) == pytest.approx(expected, abs=0.01) and expected > 20
    assert not out.exists()
    with pytest.raises(CarlaRouteError, match="route 3 keypoint 1"):
        convert_routes(source, network, use_yaw=False)


# ------------------------------------------------------------------- the real data (optional)
@pytest.fixture(scope="module")
def town05() -> RoadNetwork:
    return RoadNetwork.load(carla_net_path("Town05", REAL_DATA))


def _source(name: str) -> Path:
    folder = "evaluation_routes" if name.endswith("long.xml") else "validation_routes"
    return Path(REAL_DATA) / "transfuser_cvpr2021/leaderboard/data" / folder / name


# A* lengths of Town05 Long on CARLA's net, as measured in docs/benchmarks.md.
LONG_LENGTHS = [1129.3, 853.5, 1031.0, 1655.1, 1290.6, 557.1, 1042.8, 1322.7, 2217.4, 1632.6]


@needs_real_data
def test_town05_long_keypoints_lie_on_their_lanes(town05, tmp_path) -> None:
    assert net_offset(town05.path) == (270.79, 200.31)
    converted = convert_routes(_source("routes_town05_long.xml"), town05, use_yaw=False)
    assert len(converted) == 10
    off = [
        (c.route.id, k, round(m.yaw_error))
        for c in converted
        for k, m in enumerate(c.matches)
        if m.offset > 1.0 or m.yaw_error > 10.0
    ]
    # The one exception (docs/carla_towns.md): route 24's keypoint 52 lies 0.13 m from the centre
    # of the westbound lane -39_1 but its yaw points east, 180° off every lane there.
    assert off == [("24", 52, 180)]
    assert max(m.offset for c in converted for m in c.matches) < 0.2
    assert all(c.route.town == "CarlaTown05" for c in converted)
    assert [c.route.length for c in converted] == LONG_LENGTHS
    written = write_converted(tmp_path, "carla_town05_long", "routes_town05_long.xml", converted,
                              **LEADERBOARD)  # fmt: skip
    assert [r.length for r in read_routes(written[0])] == LONG_LENGTHS


@needs_real_data
def test_the_yaw_rule_rejects_the_long_files_misoriented_keypoint(town05, tmp_path, capsys) -> None:
    with pytest.raises(CarlaRouteError, match=r"route 24 keypoint 52 .* \(39_1\) is 3\.63 m away"):
        convert_routes(_source("routes_town05_long.xml"), town05)
    args = ["convert-carla-routes", str(_source("routes_town05_long.xml")), "--carla-data",
            REAL_DATA, "--out", str(tmp_path / "out")]  # fmt: skip
    assert cli.main(args) == 2
    line = _one_error_line(capsys)
    assert "route 24 keypoint 52" in line and "any heading: -39_1 at 0.13 m" in line
    assert not (tmp_path / "out").exists()  # nothing written


@needs_real_data
def test_town05_short_keypoints_are_off_their_lanes(town05) -> None:
    # Under the rule (1 m, 10°) the cvpr2021 Short file fails at its first keypoint.
    with pytest.raises(CarlaRouteError, match=r"route 0 keypoint 0 .* 51\.23 m away"):
        convert_routes(_source("routes_town05_short.xml"), town05)
    converted = convert_routes(
        _source("routes_town05_short.xml"), town05, max_offset=60.0, use_yaw=False
    )
    assert len(converted) == 32
    matches = [m for c in converted for m in c.matches]
    on_lane = [m for m in matches if m.offset <= 1.0 and m.yaw_error <= 10.0]
    assert len(matches) == 64 and len(on_lane) == 1  # route 21's first keypoint only
    assert max(m.offset for m in matches) == pytest.approx(57.6, abs=0.05)  # routes 4 and 29
