"""RoadNetwork: lane raster, stop lines, connections, loading speed."""

from __future__ import annotations

import math

import numpy as np
import pytest
from small_net import ORIGIN, SPACING, build_small_net

from cogtf_bench.resources import envs_dir
from cogtf_bench.world import road_network
from cogtf_bench.world.road_network import JUNCTION, OFF_ROAD, RoadNetwork


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> RoadNetwork:
    return RoadNetwork.load(build_small_net(tmp_path_factory.mktemp("grid")))


def _lane_middle(lane) -> np.ndarray:
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(lane.shape, axis=0).T))])
    s = cum[-1] / 2
    return np.array([np.interp(s, cum, lane.shape[:, 0]), np.interp(s, cum, lane.shape[:, 1])])


def test_lanes_and_edges(small: RoadNetwork) -> None:
    assert len(small.drivable_edges) == 24
    lane = small.lane("e00_01_1")
    assert lane.allows_passenger and not lane.is_internal and lane.edge_id == "e00_01"
    assert small.lane("e00_01_0").is_sidewalk
    assert small.lanes[small.lane_index_of["e00_01_1"]] is lane
    assert small.crossings and small.sidewalk_lanes
    x0, y0, x1, y1 = small.bounds
    assert x0 < 1000 < x1 and y0 < 2000 < y1  # world coordinates, not normalised
    tls = {j.id: j.tls_id for j in small.junctions}
    assert tls["n11"] == "n11" and tls["n00"] is None


def test_lane_at_centres_and_off_road(small: RoadNetwork) -> None:
    for lane in small.lanes:
        if lane.function == "" and lane.allows_passenger:
            assert small.lane_at(*_lane_middle(lane)) == lane.index, lane.id
    assert small.lane_at(1075.0, 2075.0) == OFF_ROAD  # middle of a block
    assert small.lane_at(-1e6, 5.0) == OFF_ROAD
    assert small.lane_at(1150.0, 2150.0) == JUNCTION  # centre of the signalised junction
    sidewalk = small.lane("e00_01_0")
    assert small.is_sidewalk_at(*_lane_middle(sidewalk))
    assert not small.is_sidewalk_at(*_lane_middle(small.lane("e00_01_1")))


def test_stop_lines_at_ends_of_signalised_lanes(small: RoadNetwork) -> None:
    assert small.stop_lines
    for line in small.stop_lines:
        lane = small.lane(line.lane_id)
        assert any(c.tls_id == line.tls_id for c in small.connections_from(lane.id))
        cx, cy = line.centre
        assert math.hypot(cx - lane.shape[-1, 0], cy - lane.shape[-1, 1]) < 1e-6
        width = math.hypot(line.p1[0] - line.p0[0], line.p1[1] - line.p0[1])
        assert width == pytest.approx(lane.width)
        assert line in small.stop_lines_near(cx + 3.0, cy - 2.0, 10.0)
    # Every signalised incoming passenger lane has one; unsignalised ones have none.
    lanes = {line.lane_id for line in small.stop_lines}
    assert "e01_11_1" in lanes and "e01_00_1" not in lanes


def test_connections(small: RoadNetwork) -> None:
    conns = small.connections_from("e01_11_2")  # eastbound into n11, left lane
    assert conns
    for to_lane, via, direction, tls_id, link_index in conns:
        assert small.lane(via).is_internal
        assert direction in road_network.DIRECTIONS
        assert tls_id == "n11" and link_index >= 0
        assert small.lane(to_lane).edge_id.startswith("e11_")


def test_load_is_cached(small: RoadNetwork) -> None:
    assert RoadNetwork.load(small.path) is small


@pytest.mark.skipif(not (envs_dir() / "Town05" / "Town05.net.xml").is_file(), reason="no Town05")
def test_town05_stop_lines_lie_at_their_lane_ends() -> None:
    # Load time is not asserted (docs/benchmarks.md: no timed tests); the parse from scratch is.
    network = road_network._build((envs_dir() / "Town05" / "Town05.net.xml").resolve())
    assert len(network.stop_lines) > 20
    for line in network.stop_lines[:20]:
        lane = network.lane(line.lane_id)
        inside = np.array(lane.shape[-1]) - 1.0 * np.array([math.cos(line.yaw), math.sin(line.yaw)])
        assert network.lane_at(*inside) == lane.index


def test_zero_length_lanes_load(tmp_path) -> None:
    # CARLA's nets (netconvert of OpenDRIVE) hold zero-length internal lanes at the joints of
    # OpenDRIVE roads (Town05: 65): both shape points equal. Their outline is empty; loading must
    # skip it when rasterising (cv2.fillPoly failed on it before).
    source = build_small_net(tmp_path / "grid").read_text()
    start = source.index('<lane id=":n11_')
    end = source.index("/>", start)
    lane = source[start:end]
    shape = lane.split('shape="')[1].split('"')[0]
    point = shape.split()[0]
    (tmp_path / "zero.net.xml").write_text(
        source[:start] + lane.replace(f'shape="{shape}"', f'shape="{point} {point}"') + source[end:]
    )
    network = RoadNetwork.load(tmp_path / "zero.net.xml")
    lane_id = lane.split('"')[1]
    assert np.ptp(network.lane(lane_id).shape, axis=0).max() == 0.0
    # The rest of the junction is still rasterised as junction.
    n11 = next(junction for junction in network.junctions if junction.id == "n11")
    assert network.lane_at(n11.x, n11.y) == JUNCTION


def test_a_corner_node_joins_two_roads_and_its_lanes_carry_one_direction_on(small):
    from cogtf_bench.world.sumo_route_map import SumoRouteMap

    grid = SumoRouteMap(small)
    # The grid's corners join two roads (CARLA: a plain road change); n11 is a junction.
    corner = grid.lane_position(ORIGIN[0], ORIGIN[1])
    assert corner.is_junction and corner.joins_roads
    centre = grid.lane_position(ORIGIN[0] + SPACING, ORIGIN[1] + SPACING)
    assert centre.is_junction and not centre.joins_roads
    # At n00: westbound e10_00 turns into northbound e00_01; e01_00 into e00_10.
    assert grid.lanes_continue("e10_00_0", "e00_01_1")
    assert grid.lanes_continue("e00_01_0", "e10_00_0")  # either way round
    assert not grid.lanes_continue("e10_00_0", "e01_00_0")  # the other direction's lanes
