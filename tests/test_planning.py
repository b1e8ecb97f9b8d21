"""A* against sumolib, dense routes (continuity, connections, road options), target points."""

from __future__ import annotations

import math
import random

import numpy as np
import pytest
from small_net import build_small_net

from cogtf_bench.planning.astar import NoPathError, path_cost, shortest_path
from cogtf_bench.planning.dense_route import plan_route
from cogtf_bench.planning.road_option import RoadOption
from cogtf_bench.resources import envs_dir
from cogtf_bench.world.road_network import RoadNetwork


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> RoadNetwork:
    return RoadNetwork.load(build_small_net(tmp_path_factory.mktemp("grid")))


def _town_nets() -> list:
    folder = envs_dir()
    return sorted(p for p in folder.glob("*/*.net.xml") if p.parent.name == p.name[:-8])


def test_astar_matches_sumolib_on_200_pairs(small: RoadNetwork) -> None:
    networks = [RoadNetwork.load(p) for p in _town_nets()] or [small]
    rng = random.Random(1234)
    for k in range(200):
        network = networks[k % len(networks)]
        edges = sorted(network.drivable_edges)
        a, b = rng.choice(edges), rng.choice(edges)
        net = network.sumo_net
        expected_path, expected = net.getShortestPath(
            net.getEdge(a), net.getEdge(b), vClass="passenger"
        )
        if expected_path is None:
            with pytest.raises(NoPathError):
                shortest_path(network, a, b)
            continue
        path, cost = shortest_path(network, a, b)
        assert cost == pytest.approx(expected, abs=1e-6), (network.path.name, a, b)
        assert path[0] == a and path[-1] == b
        assert path_cost(network, path) == pytest.approx(cost)


def _check_continuous_and_connected(network: RoadNetwork, route) -> None:
    steps = np.hypot(*np.diff(route.points, axis=0).T)
    assert steps.max() <= 1.0 + 1e-6 and steps[:-1].min() > 0.95
    assert np.all(steps < 1.5)
    assert route.cumulative[-1] == pytest.approx(route.length)
    assert len(route.lane_ids) == len(route.points) == len(route.road_options) == len(route.yaw)
    lanes = [route.lane_ids[0]]
    for lane_id in route.lane_ids[1:]:
        if lane_id != lanes[-1]:
            lanes.append(lane_id)
    for a, b in zip(lanes, lanes[1:], strict=False):
        la, lb = network.lane(a), network.lane(b)
        linked = any(b in (c.to_lane_id, c.via_lane_id) for c in network.connections_from(a))
        lane_change = la.edge_id == lb.edge_id and abs(la.lane_index - lb.lane_index) == 1
        assert linked or lane_change, (a, b)
        if lane_change:
            assert not la.is_internal
    for lane_id in set(route.lane_ids):
        assert lane_id in route.route_lane_ids


def test_dense_route_left_turn(small: RoadNetwork) -> None:
    # North on e10_11 (lane 1, the right lane), left at signalised n11 onto e11_01 (westbound).
    route = plan_route(small, [(1155.0, 2030.0, math.pi / 2), (1050.0, 2146.0, math.pi)])
    assert route.edges == ["e10_11", "e11_01"]
    _check_continuous_and_connected(small, route)
    options = set(route.road_options.tolist())
    assert RoadOption.LEFT in options and RoadOption.LANE_FOLLOW in options
    # A left turn leaves from the left lane: the route changes lanes first.
    assert RoadOption.CHANGE_LANE_LEFT in options
    turn = [i for i, o in enumerate(route.road_options) if o == RoadOption.LEFT]
    assert all(small.lane(route.lane_ids[i]).is_internal for i in turn)
    # The stop line sits where the route leaves the signalised lane, before the turn.
    ((index, tls_id, link_index, lane_id),) = route.stop_lines
    assert tls_id == "n11" and lane_id == "e10_11_2" and link_index >= 0
    assert abs(index - turn[0]) <= 1
    # Yaw: heading north at the start and west at the end.
    assert abs(route.yaw[0] - math.pi / 2) < 0.05
    assert abs(abs(route.yaw[-1]) - math.pi) < 0.05


def test_dense_route_right_and_straight(small: RoadNetwork) -> None:
    route = plan_route(
        small,
        [
            (1155.0, 2030.0, math.pi / 2),
            (1250.0, 2154.0, 0.0),
            (1296.0, 2250.0, math.pi / 2),
            (1050.0, 2296.0, math.pi),
        ],
    )
    _check_continuous_and_connected(small, route)
    options = route.road_options.tolist()
    assert (
        RoadOption.RIGHT in options
        and RoadOption.LEFT in options
        and RoadOption.STRAIGHT in options
    )
    assert route.edges == ["e10_11", "e11_21", "e21_22", "e22_12", "e12_02"]
    # The corner n22 is a bend, not a decision: its internal lanes are LANE_FOLLOW.
    corner = [o for o, lane in zip(options, route.lane_ids, strict=True) if lane.startswith(":n22")]
    assert corner and set(corner) == {RoadOption.LANE_FOLLOW}
    assert len(route.keypoint_indices) == 4
    assert route.keypoint_indices == sorted(route.keypoint_indices)


def test_sparse_points_and_target_point_rule(small: RoadNetwork) -> None:
    route = plan_route(small, [(1155.0, 2030.0, math.pi / 2), (1050.0, 2146.0, math.pi)])
    sparse = route.sparse_indices
    assert sparse[0] == 0 and sparse[-1] == len(route) - 1
    assert np.all(np.diff(route.cumulative[sparse]) <= 50.0 + 1.0)
    for i in range(1, len(route)):
        if route.road_options[i] != route.road_options[i - 1]:
            assert i in sparse
    for progress in range(len(route)):
        target = route.target_point_index(progress)
        assert target in sparse
        ahead = route.cumulative[target] - route.cumulative[progress]
        if target != sparse[-1]:
            assert ahead >= 4.0 - 1e-9
            earlier = [s for s in sparse if s < target]
            assert all(route.cumulative[s] - route.cumulative[progress] < 4.0 for s in earlier)
    assert route.target_point_index(len(route) - 1) == len(route) - 1
    assert route.command_at(int(sparse[0])) == RoadOption.LANE_FOLLOW
    assert route.target_point_index(0, min_distance=0.0) == 0
    # Approaching the junction, the command switches to LEFT.
    turn_start = next(i for i in sparse if route.road_options[i] == RoadOption.LEFT)
    assert route.target_point_index(int(turn_start) - 6) == turn_start
    assert route.command_at(route.target_point_index(int(turn_start) - 6)) == RoadOption.LEFT


def test_bad_keypoints(small: RoadNetwork) -> None:
    with pytest.raises(ValueError, match="two keypoints"):
        plan_route(small, [(1155.0, 2030.0, 0.0)])
