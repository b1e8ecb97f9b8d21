"""Route files (round trip, errors), route generation (determinism) and the committed sets."""

from __future__ import annotations

import math
import os
from pathlib import Path

import pytest

from cogtf_bench.planning.dense_route import plan_route
from cogtf_bench.planning.route_files import (
    SCENARIO_TYPES,
    RouteDefinition,
    load_route_set,
    load_scenarios,
    read_routes,
    route_set_name,
    route_set_town,
    routes_to_xml,
    write_routes,
)
from cogtf_bench.planning.route_generation import TURN_OPTIONS, build_routes, junction_crossings
from cogtf_bench.resources import envs_dir, routes_dir
from cogtf_bench.world.road_network import RoadNetwork

HAVE_TOWN05 = (envs_dir() / "Town05" / "Town05.net.xml").is_file()
needs_town05 = pytest.mark.skipif(not HAVE_TOWN05, reason="Town05 not built")


def _network(town: str) -> RoadNetwork:
    return RoadNetwork.load(envs_dir() / town / f"{town}.net.xml")


def test_route_file_round_trip(tmp_path: Path) -> None:
    routes = [
        RouteDefinition("0", "Town05", [(1.0, 2.0, 0.5), (-3.25, 4.5, -math.pi + 0.01)]),
        RouteDefinition("7", "Town01", [(10.0, 20.0, math.pi / 2), (11.0, 21.0, 3.0)]),
    ]
    path = write_routes(tmp_path / "a.xml", routes)
    text = path.read_text()
    assert 'yaw="28.648"' in text and 'town="Town05"' in text
    back = read_routes(path)
    assert [r.id for r in back] == ["0", "7"]
    for a, b in zip(routes, back, strict=True):
        assert a.town == b.town
        for (x0, y0, t0), (x1, y1, t1) in zip(a.keypoints, b.keypoints, strict=True):
            assert (x0, y0) == pytest.approx((x1, y1), abs=1e-3)
            assert math.cos(t0 - t1) > 1 - 1e-8
    assert routes_to_xml(back) == text  # stable: a second write gives the same bytes


def test_route_file_errors(tmp_path: Path) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text(
        '<routes><route id="0" town="Town05"><waypoint x="1" y="z"/>'
        '<waypoint x="1" y="2"/></route></routes>'
    )
    with pytest.raises(ValueError, match="bad.xml.*waypoint #0"):
        read_routes(bad)
    bad.write_text("<routes><route")
    with pytest.raises(ValueError, match="bad.xml"):
        read_routes(bad)
    with pytest.raises(FileNotFoundError, match="available: .*town05_short"):
        load_route_set("no_such_set")


@needs_town05
def test_generation_is_byte_identical(tmp_path: Path) -> None:
    towns = tmp_path / "towns"
    towns.mkdir()
    os.symlink(envs_dir() / "Town05", towns / "Town05")
    first = build_routes(towns, tmp_path / "a")
    second = build_routes(towns, tmp_path / "b")
    assert [p.name for p in first] == [p.name for p in second]
    for a, b in zip(first, second, strict=True):
        assert a.read_bytes() == b.read_bytes(), a.name
    # The committed Town05 sets are what the generator gives for the committed town.
    for path in first:
        committed = routes_dir() / path.name
        assert committed.read_bytes() == path.read_bytes(), (
            f"{path.name} is stale: make build-routes"
        )


@needs_town05
def test_town05_short() -> None:
    network = _network("Town05")
    routes = load_route_set("town05_short")
    assert len(routes) == 32
    nodes, options = set(), set()
    for definition in routes:
        assert definition.town == "Town05" and len(definition.keypoints) == 2
        route = plan_route(network, definition.keypoints)
        assert 80.0 <= route.length <= 130.0
        (crossing,) = [c for c in junction_crossings(network, route) if c.option in TURN_OPTIONS]
        assert crossing.signalised
        nodes.add(crossing.node_id)
        options.add(crossing.option)
    assert len(nodes) >= 8 and options == set(TURN_OPTIONS)


@needs_town05
def test_town05_long() -> None:
    network = _network("Town05")
    routes = load_route_set("town05_long")
    assert len(routes) == 10
    lengths = []
    for definition in routes:
        route = plan_route(network, definition.keypoints)
        lengths.append(route.length)
        signalised = [
            c
            for c in junction_crossings(network, route)
            if c.signalised and c.option in TURN_OPTIONS
        ]
        assert len(signalised) >= 3
    assert all(500.0 <= length <= 2100.0 for length in lengths)
    assert 1000.0 <= sum(lengths) / len(lengths) <= 1400.0


def _check_scenarios(set_name: str) -> set[str]:
    routes = load_route_set(set_name)
    network = _network(routes[0].town)
    scenarios = load_scenarios(set_name)
    ids = {r.id for r in routes}
    assert set(scenarios) <= ids
    types = set()
    for definition in routes:
        items = scenarios.get(definition.id, [])
        if not items:
            continue
        route = plan_route(network, definition.keypoints)
        crossings = [c for c in junction_crossings(network, route) if c.option in TURN_OPTIONS]
        for item in items:
            assert item["type"] in SCENARIO_TYPES
            types.add(item["type"])
            index = item["trigger_index"]
            assert 0 <= index < len(route)
            assert math.dist(item["trigger"], route.points[index]) < 0.05
            params = item["params"]
            if "vehicles" in params:
                assert params["vehicles"]
                for vehicle in params["vehicles"]:
                    for edge in vehicle["edges"]:
                        assert edge in network.drivable_edges
                    first = network.edge_lanes(vehicle["edges"][0])
                    assert first[vehicle["lane"]].allows_passenger
                    assert vehicle["ignore_red_light"] == (item["type"] == "S7")
            ahead = [c for c in crossings if c.start >= index]
            if item["type"] in ("S7", "S8", "S9"):
                assert ahead and ahead[0].signalised
            if item["type"] == "S8":
                assert ahead[0].option.name == "LEFT"
            if item["type"] == "S9":
                assert ahead[0].option.name == "RIGHT"
            if item["type"] == "S10":
                assert ahead and not ahead[0].signalised
            if item["type"] == "S3":
                car = params["parked_vehicle"]
                assert (
                    network.lane_at(car["x"], car["y"])
                    != network.lane_index_of[route.lane_ids[index]]
                )
    return types


@needs_town05
def test_town05_scenarios_cover_every_type() -> None:
    types = _check_scenarios("town05_short") | _check_scenarios("town05_long")
    assert types == set(SCENARIO_TYPES)


def test_training_sets() -> None:
    towns = [p.parent.name for p in envs_dir().glob("*/*.net.xml") if p.parent.name != "Town05"]
    for town in sorted(towns)[:2]:
        tiny = load_route_set(route_set_name(town, "tiny"))
        short = load_route_set(route_set_name(town, "short"))
        assert len(tiny) >= 32 and len(short) >= 16
        network = _network(town)
        for definition in tiny[:8]:
            assert 35.0 <= plan_route(network, definition.keypoints).length <= 70.0
        for definition in short[:8]:
            assert 90.0 <= plan_route(network, definition.keypoints).length <= 320.0
        assert _check_scenarios(route_set_name(town, "short"))


def test_one_naming_scheme_and_the_old_names() -> None:
    assert route_set_name("Town01", "tiny") == "town01_tiny"
    assert route_set_town("town01_tiny") == "Town01"
    assert route_set_town("town05_long") == "Town05"
    # Every set in routes/ follows the scheme (lower case: <town>_<kind> or highway_<scenario>).
    names = sorted(p.stem for p in routes_dir().glob("*.xml"))
    assert names and all(name == name.lower() for name in names), names
    # An old spelling still loads the same routes, with a warning naming the new one.
    with pytest.warns(FutureWarning, match="'Town01_tiny' is deprecated; use 'town01_tiny'"):
        old = load_route_set("Town01_tiny")
    assert old == load_route_set("town01_tiny")
    with pytest.warns(FutureWarning):
        assert load_scenarios("Town01_short") == load_scenarios("town01_short")
