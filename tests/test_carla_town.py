"""CARLA towns as environments (cogtf_bench/world/carla_town.py, cogtf_bench/environments/carla_towns.py), on the
synthetic CARLA data folder (tests/carla_fixtures.py: a netconverted grid with a netOffset and
two signalised junctions) with real SUMO; tests on the real data only under COGTF_CARLA_DATA."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from carla_fixtures import REAL_DATA, build_carla_data, needs_real_data

from cogtf_bench import cli
from cogtf_bench.environments.carla_towns import CarlaTownEnv
from cogtf_bench.planning.carla_routes import convert_routes
from cogtf_bench.planning.route_files import write_routes
from cogtf_bench.world.carla_assets import DATA_ENV, AssetError
from cogtf_bench.world.carla_lights import GREEN_S, RED_S, YELLOW_S
from cogtf_bench.world.carla_town import (
    TOWN_PREFIX,
    apply_seeded_offsets,
    build_carla_town,
    load_controllers,
)
from cogtf_bench.world.layout import StaticLayout
from cogtf_bench.world.road_network import RoadNetwork
from cogtf_bench.world.simulation import SumoSimulation

NAME = TOWN_PREFIX + "Town05"


@pytest.fixture(scope="module")
def carla(tmp_path_factory):
    return build_carla_data(tmp_path_factory.mktemp("carla"))


def _town(carla, cache: Path, seed: int = 5) -> Path:
    return build_carla_town("Town05", carla.data, seed, cache=cache, manifest=carla.manifest) / NAME


def test_built_town_has_sidewalks_layout_and_is_deterministic(carla, tmp_path):
    first = _town(carla, tmp_path / "a")
    again = _town(carla, tmp_path / "b")
    other = _town(carla, tmp_path / "c", seed=6)
    for name in (f"{NAME}.net.xml", "layout.json", "town.json"):
        assert (first / name).read_bytes() == (again / name).read_bytes(), name
    assert (first / f"{NAME}.net.xml").read_bytes() == (other / f"{NAME}.net.xml").read_bytes()
    assert (first / "layout.json").read_bytes() != (other / "layout.json").read_bytes()
    network = RoadNetwork.load(first / f"{NAME}.net.xml")
    assert network.sidewalk_lanes and network.crossings
    edges = [lane.edge_id for lane in network.sidewalk_lanes]
    assert len(edges) == len(set(edges))  # the fixture's own sidewalks are not doubled
    layout = StaticLayout.load(first / "layout.json")
    kinds = set(layout.kinds)
    assert {"building", "pole", "tree", "parked_car", "traffic_light"} <= kinds
    # A second call reuses the folder (no rebuild: same modification time).
    stamp = (first / "layout.json").stat().st_mtime_ns
    assert (
        _town(carla, tmp_path / "a") == first
        and (first / "layout.json").stat().st_mtime_ns == stamp
    )
    assert not [p for p in (tmp_path / "a").iterdir() if p.name.startswith(".")]  # no staging left


def test_light_cycle_runs_in_sumo_one_approach_at_a_time(carla, tmp_path):
    town = _town(carla, tmp_path)
    controllers = load_controllers(town)
    assert set(controllers) == {"n10", "n11", "n21"} and all(n >= 3 for n in controllers.values())
    sim = SumoSimulation(town / f"{NAME}.net.xml", 0.5, "traci")
    sim.start(0)
    try:
        apply_seeded_offsets(sim.api, controllers, 0, sim.time)
        links = {tls: _approach_links(sim, tls) for tls in controllers}
        greens = {tls: set() for tls in controllers}
        runs = {tls: [] for tls in controllers}
        for _ in range(int(2 * 15 * max(controllers.values()) / 0.5)):
            sim.step()
            for tls, approaches in links.items():
                state = sim.traffic_light_state(tls)
                lit = [
                    k
                    for k, members in enumerate(approaches)
                    if any(state[i] != "r" for i in members)
                ]
                assert len(lit) <= 1, (tls, state)  # one approach green or yellow at a time
                letter = state[approaches[lit[0]][0]] if lit else "r"
                greens[tls].update(lit if letter == "G" else [])
                if not runs[tls] or runs[tls][-1][0] != letter:
                    runs[tls].append([letter, 0.0])
                runs[tls][-1][1] += 0.5
        for tls, count in controllers.items():
            assert greens[tls] == set(range(count))  # every approach gets its turn
            inner = runs[tls][1:-1]  # whole stages: green 10, yellow 3, all-red 2 (s)
            assert {letter: t for letter, t in inner} == {"G": GREEN_S, "y": YELLOW_S, "r": RED_S}
            order = "".join(letter for letter, _ in inner)
            assert "Gy" in order and "yr" in order and "Gr" not in order
    finally:
        sim.close()


def _approach_links(sim, tls: str) -> list[list[int]]:
    """Link indices per incoming vehicle edge of a traffic light (from SUMO's own links)."""
    by_edge: dict[str, list[int]] = {}
    for index, group in enumerate(sim.api.trafficlight.getControlledLinks(tls)):
        for incoming, _out, _via in group:
            if not incoming.startswith(":"):
                by_edge.setdefault(incoming.rsplit("_", 1)[0], []).append(index)
    return list(by_edge.values())


def test_seeded_offsets_differ_between_seeds(carla, tmp_path):
    town = _town(carla, tmp_path)
    controllers = load_controllers(town)
    sim = SumoSimulation(town / f"{NAME}.net.xml", 0.5, "traci")
    seen = []
    for seed in (0, 1, 0):
        sim.start(seed)
        apply_seeded_offsets(sim.api, controllers, seed, sim.time)
        trace = []
        for _ in range(20):
            sim.step()
            trace.append(tuple(sim.traffic_light_state(t) for t in sorted(controllers)))
        seen.append(trace)
        sim.close()
    assert seen[0] == seen[2] and seen[0] != seen[1]


def _converted_routes(carla, folder: Path) -> Path:
    converted = convert_routes(carla.routes, carla.network)
    return write_routes(folder / "carla_town05_long.xml", [c.route for c in converted])


def test_town_loads_as_an_environment(carla, tmp_path, monkeypatch):
    routes = _converted_routes(carla, tmp_path / "converted")
    monkeypatch.setattr("cogtf_bench.environments.carla_towns.build_carla_town",
                        lambda town, data, seed: build_carla_town(town, data, seed, tmp_path / "cache", carla.manifest))  # fmt: skip
    env = CarlaTownEnv("Town05", "long", {"sensors": {"observations": []}, "traffic": {"vehicles": 4, "pedestrians": 4}},
                       carla_data=carla.data, routes_dir=routes.parent)  # fmt: skip
    try:
        assert env.config.town == NAME and env.config.route_set == str(routes)
        obs, info = env.reset(seed=0)
        assert env.route_id == "3" and env.route.cumulative[-1] > 100
        assert len(env.layout.kinds) > 0 and env.network.sidewalk_lanes
        for _ in range(40):
            obs, _, terminated, truncated, info = env.step(np.array([0.0, 0.6, 0.0], np.float32))
            assert not truncated and "error" not in info
        assert info["route_completion"] > 0
    finally:
        env.close()


def test_missing_data_is_one_line_and_exit_2(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv(DATA_ENV, raising=False)
    with pytest.raises(AssetError, match="no CARLA data folder"):
        CarlaTownEnv()
    code = cli.main(["evaluate", "--agent", "expert", "--env", "CogTF-CarlaTown05Long-v0",
                     "--out", str(tmp_path / "r.json")])  # fmt: skip
    err = capsys.readouterr().err.strip().splitlines()
    # evaluate takes no --carla-data: the line names what works for it, the variable, first
    assert code == 2 and len(err) == 1 and "no CARLA data folder: set COGTF_CARLA_DATA=" in err[0]
    assert not (tmp_path / "r.json").exists()
    empty = tmp_path / "data"
    empty.mkdir()
    with pytest.raises(AssetError, match="carla_town05_long.xml is missing; write it with"):
        CarlaTownEnv(carla_data=empty)


@needs_real_data
def test_real_town05_long_loads():
    import gymnasium

    import cogtf_bench  # noqa: F401

    env = gymnasium.make("CogTF-CarlaTown05Long-v0", config={"sensors": {"observations": []}},
                         carla_data=REAL_DATA).unwrapped  # fmt: skip
    try:
        env.reset(seed=0)
        assert len(env.routes) == 10 and len(env._controllers) == 15
        assert len(env.layout.kinds) > 100 and env.network.sidewalk_lanes
    finally:
        env.close()


def test_head_visibility_distances_on_the_built_town(carla, tmp_path):
    from cogtf_bench.benchmarks.head_visibility import head_leave_distances

    town = _town(carla, tmp_path)
    distances = head_leave_distances(town / f"{NAME}.net.xml", town / "layout.json")
    heads = [
        o for o in StaticLayout.load(town / "layout.json").objects if o["kind"] == "traffic_light"
    ]
    assert len(distances) == len(heads) > 0
    # Heads stand beside the stop line, 5 m up: a level camera loses them some metres before it.
    assert all(3.0 < d < 15.0 for d in distances), distances


def test_scenario_lanes_move_to_the_built_nets_driving_lanes(carla, tmp_path):
    from cogtf_bench.environments.carla_towns import shift_scenario_lanes

    network = RoadNetwork.load(_town(carla, tmp_path) / f"{NAME}.net.xml")
    raw = {"3": [{"type": "S7", "params": {"vehicles": [{"edges": ["e00_10", "e10_20"], "lane": 0},
                                                        {"edges": ["e00_10"], "lane": "best"}]}}]}  # fmt: skip
    moved = shift_scenario_lanes(raw, network)["3"][0]["params"]["vehicles"]
    assert network.lane("e00_10_0").is_sidewalk and not network.lane("e00_10_1").is_sidewalk
    assert moved == [
        {"edges": ["e00_10", "e10_20"], "lane": 1},
        {"edges": ["e00_10"], "lane": "best"},
    ]
