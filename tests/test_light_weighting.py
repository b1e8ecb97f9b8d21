"""Data where lights matter (issue 21 item 3): seeded light offsets in the SUMO towns, routes
ranked by their signalised crossings, and the balanced training sampler; each off by default.
Real SUMO (Town01, no traffic), the real route files, real datasets and loaders."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch
from torch.utils.data import Dataset

from cogtf_bench.data.collection import (
    RouteSetSelection,
    load_collection_profile,
    plan_jobs,
    red_visible,
    selected_routes,
)
from cogtf_bench.data.dataset import DECELERATION, HORIZON, DrivingDataset
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.planning.dense_route import plan_route
from cogtf_bench.planning.route_files import load_route_set
from cogtf_bench.training import TrainingConfig, train
from cogtf_bench.training.loop import make_loader
from cogtf_bench.training.sampling import BalancedSampler, balanced_weights
from cogtf_bench.world.carla_lights import junction_offset
from cogtf_bench.world.light_phases import apply_program_offsets, program_phase_at
from cogtf_bench.world.road_network import RoadNetwork

QUIET_ENV = {"traffic": {"vehicles": 0, "pedestrians": 0}, "scenarios": False,
             "sensors": {"observations": []}, "route_set": "town01_tiny"}  # fmt: skip


def test_program_phase_at_walks_the_cycle():
    durations = (35.0, 5.0, 3.0, 2.0)
    assert program_phase_at(durations, 0.0) == (0, 35.0)
    assert program_phase_at(durations, 36.0) == (1, 4.0)
    assert program_phase_at(durations, 44.5) == (3, 0.5)
    assert program_phase_at(durations, 45.0 + 41.0) == (2, 2.0)  # the next cycle
    assert program_phase_at(durations, -1.0) == (3, 1.0)  # before 0: the previous cycle


def _light_states(offsets: str, seeds) -> list[dict[str, str]]:
    """Every light's state right after reset (after the warm-up), per reset seed."""
    env = CogTFEnv(config={**QUIET_ENV, "light_offsets": offsets})
    try:
        states = []
        for seed in seeds:
            env.reset(seed=seed)
            api = env.sim.api
            states.append({t: api.trafficlight.getRedYellowGreenState(t)
                           for t in api.trafficlight.getIDList()})  # fmt: skip
        return states
    finally:
        env.close()


def test_seeded_offsets_differ_by_seed_and_repeat_for_one_seed():
    seeds = (0, 1, 2, 0)
    seeded = _light_states("seeded", seeds)
    assert len(seeded[0]) == 5  # Town01's traffic lights
    assert seeded[0] == seeded[3]  # the same seed: the same phases
    assert seeded[0] != seeded[1] and seeded[1] != seeded[2]
    program = _light_states("program", seeds)  # the default: every program from time 0
    assert all(states == program[0] for states in program)
    assert program[0] != seeded[0]


def test_apply_program_offsets_puts_each_light_where_its_program_is_later():
    env = CogTFEnv(config=QUIET_ENV)
    try:
        env.reset(seed=0)
        api = env.sim.api
        offsets = apply_program_offsets(api, 7, env.sim.time)
        for tls_id, offset in offsets.items():
            (logic,) = api.trafficlight.getAllProgramLogics(tls_id)
            durations = [phase.duration for phase in logic.phases]
            assert offset == junction_offset(7, tls_id, sum(durations))
            assert 0.0 <= offset < sum(durations)
            index, _ = program_phase_at(durations, env.sim.time + offset)
            assert api.trafficlight.getPhase(tls_id) == index
        assert len(set(offsets.values())) == len(offsets)  # each junction its own draw
        # The lights then run their programs on from there: the states of one cycle, in order.
        tls_id = sorted(offsets)[0]
        (logic,) = api.trafficlight.getAllProgramLogics(tls_id)
        durations = [phase.duration for phase in logic.phases]
        start = env.sim.time
        index, left = program_phase_at(durations, start + offsets[tls_id])
        seen = [(api.trafficlight.getPhase(tls_id), start)]
        while env.sim.time < start + sum(durations) + 1.0:  # the cycle and back to its phase
            env.sim.step()
            if api.trafficlight.getPhase(tls_id) != seen[-1][0]:
                seen.append((api.trafficlight.getPhase(tls_id), env.sim.time))
        order = [(index + k) % len(durations) for k in range(len(durations))]
        assert [phase for phase, _ in seen] == order + [index]
        assert seen[1][1] - start == pytest.approx(left, abs=0.06)
    finally:
        env.close()


def _signalised_lights(network: RoadNetwork, route) -> int:
    """An independent count: the stop lines of a traffic light on the planned route."""
    return len(plan_route(network, route.keypoints).stop_lines)


def test_signalised_order_picks_the_routes_through_the_most_lights():
    network = RoadNetwork.load(_town01_net())
    routes = load_route_set("town01_tiny")
    counts = {r.id: _signalised_lights(network, r) for r in routes}
    first = selected_routes(RouteSetSelection("Town01", "town01_tiny", routes=10))
    assert [r.id for r in first] == [r.id for r in routes[:10]]  # the default: the file's first
    picked = selected_routes(RouteSetSelection("Town01", "town01_tiny", 10, order="signalised"))
    assert len(picked) == 10 and sum(counts[r.id] for r in first) == 0
    assert min(counts[r.id] for r in picked) >= max(counts[r.id] for r in routes if r not in picked)
    assert sum(counts[r.id] for r in picked) >= 10
    ids = [r.id for r in routes]
    assert [ids.index(r.id) for r in picked] == sorted(ids.index(r.id) for r in picked)


def _town01_net():
    from cogtf_bench.environments.config import make_env_config

    return make_env_config(None, {"route_set": "town01_tiny"}).net_path


def test_quick_plans_the_same_jobs_and_quick_lights_weights_the_lights():
    quick = load_collection_profile("quick")
    assert (quick.light_cycle, quick.light_offsets) == ("carla", "seeded")  # the evaluation's
    assert all(s.order == "file" for s in quick.route_sets)
    jobs = plan_jobs(quick, root=None)
    expected = [(s.route_set, r.id) for s in quick.route_sets
                for r in load_route_set(s.route_set)[: s.routes]]  # fmt: skip
    assert [(j.key.route_set, j.key.route_id) for j in jobs] == expected
    lights = load_collection_profile("quick-lights")
    assert (lights.light_cycle, lights.light_offsets) == ("carla", "seeded")
    train = [s for s in lights.route_sets if s.split == "train"]
    assert train and all(s.order == "signalised" for s in train)
    assert [s for s in lights.route_sets if s.split == "val"] == [
        s for s in quick.route_sets if s.split == "val"
    ]


class _Indices(Dataset):
    def __init__(self, n: int) -> None:
        self.n = n

    def __len__(self) -> int:
        return self.n

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        return {"rgb": torch.zeros(1), "index": torch.tensor(i)}


def _order(loader) -> list[int]:
    return [int(i) for batch in loader for i in batch["index"]]


def test_balanced_sampler_draws_the_rare_frames_more_often_and_repeats_for_a_seed():
    n = 400
    weights = torch.ones(n, dtype=torch.float64)
    rare = torch.arange(n) % 20 == 0  # 5 % of the frames
    weights[rare] = 6.0
    draws = list(BalancedSampler(weights, seed=3, epoch=0))
    assert len(draws) == n
    share = float(rare[torch.tensor(draws)].float().mean())
    assert share > 3 * 0.05  # expected 6 * 0.05 / (6 * 0.05 + 0.95) = 24 %
    assert draws == list(BalancedSampler(weights, seed=3, epoch=0))  # reproducible
    assert draws != list(BalancedSampler(weights, seed=4, epoch=0))
    assert draws != list(BalancedSampler(weights, seed=3, epoch=1))
    # Two ranks take every second index of the one draw, as the shuffling sampler does.
    ranks = [list(BalancedSampler(weights, 3, 0, world=2, rank=r)) for r in (0, 1)]
    assert ranks[0] == draws[0::2] and ranks[1] == draws[1::2]
    config = TrainingConfig(batch_size=8)
    loaded = _order(make_loader(_Indices(n), config, None, torch.device("cpu"), shuffle=True,
                                seed=3, weights=weights))  # fmt: skip
    assert loaded == draws


def test_default_loader_is_the_seeded_permutation_as_before():
    n, config = 50, TrainingConfig(batch_size=5)
    loaded = _order(make_loader(_Indices(n), config, None, torch.device("cpu"), shuffle=True,
                                seed=2, epoch=1))  # fmt: skip
    expected = torch.randperm(n, generator=torch.Generator().manual_seed(3)).tolist()
    assert loaded == expected
    assert TrainingConfig().sampler == "shuffle"


def test_frame_classes_and_weights_of_a_real_collection(tiny_data):
    data = DrivingDataset(tiny_data, "val", with_semantic=False, with_lidar=False)
    red, slowing = data.frame_classes()
    for k, sample in enumerate(data.samples):
        records = data.measurements[sample.run]
        now, later = records[sample.frame], records[sample.frame + HORIZON]
        assert red[k] == (now["traffic_light_state"] == "stop"
                          and now["traffic_light_in_view"] is True and now["speed"] >= 0.1)  # fmt: skip
        assert red[k] == bool(red_visible(now))
        drop = (now["speed"] - later["speed"]) / (later["time"] - now["time"])
        assert slowing[k] == (drop >= DECELERATION - 1e-9)
    assert slowing.any()  # the expert brakes somewhere on a Town05 Short route
    config = TrainingConfig(sampler="balanced", red_visible_weight=7.0, decelerating_weight=3.0)
    weights = balanced_weights(data, config).numpy()
    assert np.array_equal(weights, np.where(red, 7.0, np.where(slowing, 3.0, 1.0)))


def test_training_with_the_balanced_sampler_says_what_it_weights(tiny_data, tmp_path):
    lines: list[str] = []
    tiny = TrainingConfig(epochs=1, batch_size=4, max_steps_per_epoch=1, max_val_batches=1)
    result = train("aim", tiny_data, tmp_path / "run", device="cpu",
                   training_config=replace(tiny, sampler="balanced"), log=lines.append)  # fmt: skip
    assert result.global_step == 1
    assert any("balanced sampler:" in line and "red-visible share" in line for line in lines)
    assert not any("balanced sampler" in line for line in _train_lines(tiny_data, tmp_path, tiny))


def _train_lines(root, tmp_path, config) -> list[str]:
    lines: list[str] = []
    train("aim", root, tmp_path / "plain", device="cpu", training_config=config, log=lines.append)
    return lines


@pytest.mark.parametrize("field", ["red_visible_weight", "decelerating_weight"])
def test_sampler_weights_below_one_are_refused(field):
    from cogtf_bench.configuration import ConfigError, from_mapping

    with pytest.raises(ConfigError, match=field):
        from_mapping(TrainingConfig, {"sampler": "balanced", field: 0.5})
