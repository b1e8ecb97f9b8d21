"""CARLA's default light cycle in the stand-in towns (``light_cycle: carla``, docs/conventions.md,
"Traffic lights"): every light's program replaced at the start, one approach green at a time,
each junction at the CARLA towns' seeded phase. Real SUMO (Town01, no traffic)."""

from __future__ import annotations

import json
import shutil
from dataclasses import replace

import gymnasium as gym
import pytest
import yaml

from cogtf_bench import cli
from cogtf_bench.configuration import ConfigError, to_mapping
from cogtf_bench.data.collection import check_lights, load_collection_profile
from cogtf_bench.data.format import RUN_FILE
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.world.carla_lights import GREEN_S, JunctionCycle, junction_offset
from cogtf_bench.world.carla_town import phase_at
from cogtf_bench.world.light_phases import CARLA_PROGRAM_ID, active_logic

QUIET_ENV = {"traffic": {"vehicles": 0, "pedestrians": 0}, "scenarios": False,
             "sensors": {"observations": []}, "route_set": "town01_tiny"}  # fmt: skip


class _SeedRecordingEnv(CogTFEnv):
    """Keeps the world seed its episode drew (the seed the lights' offsets are drawn from)."""

    def _start_world(self, seed: int):
        self.world_seed = seed
        return super()._start_world(seed)


@pytest.fixture(scope="module")
def carla_lights_env():
    config = {**QUIET_ENV, "light_cycle": "carla", "light_offsets": "seeded", "backend": "traci"}
    env = _SeedRecordingEnv(config=config)  # traci: libsumo stays free for the other tests
    env.reset(seed=4)
    yield env
    env.close()


def _approach_links(api, tls_id: str) -> dict[str, set[int]]:
    """Vehicle link indices per incoming normal edge (crossings excluded)."""
    by_edge: dict[str, set[int]] = {}
    for index, connections in enumerate(api.trafficlight.getControlledLinks(tls_id)):
        for in_lane, _, _ in connections:
            edge = api.lane.getEdgeID(in_lane)
            if not edge.startswith(":"):
                by_edge.setdefault(edge, set()).add(index)
    return by_edge


def test_every_light_runs_one_approach_at_a_time_for_carlas_stage_times(carla_lights_env):
    api = carla_lights_env.sim.api
    ids = api.trafficlight.getIDList()
    assert len(ids) == 5  # Town01's traffic lights
    for tls_id in ids:
        assert api.trafficlight.getProgram(tls_id) == CARLA_PROGRAM_ID
        logic = active_logic(api, tls_id)
        approaches = _approach_links(api, tls_id)
        vehicle_links = set().union(*approaches.values())
        assert len(logic.phases) == 3 * len(approaches) and len(approaches) >= 3
        assert [p.duration for p in logic.phases[:3]] == [10.0, 3.0, 2.0]
        green_time = {k: 0.0 for k in vehicle_links}
        for phase in logic.phases:
            moving = {k for k, c in enumerate(phase.state) if c != "r"}
            # at most one approach (incoming edge) is not red; crossings never leave red
            assert moving <= vehicle_links
            assert sum(bool(moving & links) for links in approaches.values()) <= 1
            for k in moving:
                green_time[k] += phase.duration if phase.state[k] == "G" else 0.0
        assert set(green_time.values()) == {GREEN_S}  # each vehicle link green 10 s a cycle


def test_each_junction_starts_at_the_carla_towns_seeded_phase(carla_lights_env):
    env = carla_lights_env
    api = env.sim.api
    for tls_id in api.trafficlight.getIDList():
        count = len(_approach_links(api, tls_id))
        cycle = JunctionCycle(count, junction_offset(env.world_seed, tls_id, 15.0 * count))
        # The offsets were applied after the warm-up; the world clock has not moved since.
        index, _ = phase_at(cycle, env.sim.time)
        assert api.trafficlight.getPhase(tls_id) == index


def test_the_cycle_advances_to_the_next_approach(carla_lights_env):
    env = carla_lights_env
    api = env.sim.api
    tls_id = api.trafficlight.getIDList()[0]
    before = api.trafficlight.getPhase(tls_id)
    for _ in range(int(round(15.0 / env.config.step_length))):
        env.sim.step()
    assert api.trafficlight.getPhase(tls_id) == (before + 3) % (
        3 * len(_approach_links(api, tls_id))
    )


def test_the_default_keeps_the_nets_programs():
    env = CogTFEnv(config={**QUIET_ENV, "backend": "traci"})
    try:
        env.reset(seed=4)
        api = env.sim.api
        assert all(api.trafficlight.getProgram(t) != CARLA_PROGRAM_ID
                   for t in api.trafficlight.getIDList())  # fmt: skip
    finally:
        env.close()


def test_the_study_runs_carlas_cycle_in_every_preset_and_collection():
    for env_id in ("CogTF-Town05Short-v0", "CogTF-Town05Long-v0", "CogTF-Town01-v0"):
        env = gym.make(env_id, config={"sensors": {"observations": []}})
        try:
            config = env.unwrapped.config
            assert (config.light_cycle, config.light_offsets) == ("carla", "seeded")
        finally:
            env.close()
    for name in ("quick", "paper", "paper-smoke", "quick-lights"):
        profile = load_collection_profile(name)
        assert (profile.light_cycle, profile.light_offsets) == ("carla", "seeded"), name


def _profiles_file(path, profile) -> str:
    """A profiles YAML holding ``profile`` as ``tiny``, for the CLI's ``--profiles``."""
    path.write_text(yaml.safe_dump({"tiny": to_mapping(profile)}), encoding="utf-8")
    return str(path)


def test_a_data_folder_recorded_under_other_lights_is_refused(
    tiny_data, tiny_profile, tmp_path, capsys
):
    run_files = sorted(tiny_data.glob(f"*/*/{RUN_FILE}"))
    assert len(run_files) == 3  # two Town01 tiny routes, one Town05 Short route
    assert all(json.loads(f.read_text())["lights"] == {"cycle": "program", "offsets": "program"}
               for f in run_files)  # fmt: skip  # the tiny profile keeps the defaults
    root = tmp_path / "data"
    shutil.copytree(tiny_data, root)
    old = next(iter(sorted(root.glob(f"*/*/{RUN_FILE}"))))
    payload = json.loads(old.read_text())
    del payload["lights"]  # a run recorded before `lights` existed: the nets' programs
    old.write_text(json.dumps(payload))
    before = {p: p.stat().st_mtime_ns for p in root.rglob("*")}
    carla = replace(tiny_profile, light_cycle="carla", light_offsets="seeded")
    argv = ["collect", "--profile", "tiny", "--profiles", _profiles_file(tmp_path / "p.yaml", carla),
            "--out", str(root)]  # fmt: skip
    assert cli.main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "light_cycle program, light_offsets program" in err[0]
    assert "runs light_cycle carla, light_offsets seeded" in err[0] and "delete" in err[0]
    assert {p: p.stat().st_mtime_ns for p in root.rglob("*")} == before  # nothing touched
    with pytest.raises(ConfigError):
        check_lights(root, carla, "tiny")
    check_lights(root, tiny_profile, "tiny")  # the same world: accepted
