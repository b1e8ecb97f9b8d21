"""Executors: the Ray executor on a real local Ray (2 CPUs) against the local process pool —
identical results files for a fixed seed, lost workers retried once and then recorded, the job
function's own errors raised as they are."""

import os
import sys
from pathlib import Path

import pytest

from cogtf_bench.data.collection import (
    CollectionProfile,
    RouteSetSelection,
    collect,
    read_measurements,
)
from cogtf_bench.data.format import verify_dataset
from cogtf_bench.evaluation import runner
from cogtf_bench.execution.executor import InlineExecutor, LocalProcessExecutor, make_executor
from cogtf_bench.leaderboard import scoring

QUIET = {"traffic": {"vehicles": 10, "pedestrians": 5}}
TIMINGS = {"duration_system", "inference_ms"}  # wall-clock measurements, not results


# An agent whose process dies mid-route (as when SUMO or the node goes down under it).
DYING_AGENT = """
import os
import numpy as np
from cogtf_bench.driving.agent import Agent


class DyingAgent(Agent):
    sensors = ("speed",)

    def run_step(self, observation, privileged=None):
        os._exit(1)
"""


@pytest.fixture(scope="module")
def dying_agents(tmp_path_factory):
    """A folder with dying_agents.py and its config dying.yaml."""
    agents = tmp_path_factory.mktemp("agents")
    (agents / "dying_agents.py").write_text(DYING_AGENT)
    (agents / "dying.yaml").write_text("name: Dying agent\nclass: dying_agents:DyingAgent\n")
    return agents


@pytest.fixture(scope="module")
def local_ray(dying_agents):
    ray = pytest.importorskip("ray", reason="the cluster extra: pip install 'cogtf-bench[cluster]'")
    # Ray's workers import agent modules by name: the folder goes on their PYTHONPATH.
    path = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (str(dying_agents), path) if p)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    if path is None:
        del os.environ["PYTHONPATH"]
    else:
        os.environ["PYTHONPATH"] = path
    # The helpers below live in this test module, which Ray's workers cannot import by name.
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])
    yield ray
    ray.shutdown()


def _executor(kind: str, request):
    if kind == "local":
        return LocalProcessExecutor(2)
    request.getfixturevalue("local_ray")
    from cogtf_bench.execution.ray_executor import RayExecutor

    return RayExecutor(2)


def _job(job: dict) -> int:
    """Dies (the whole worker process, as a lost node does) as the job says, else returns."""
    marker = Path(job["dir"]) / f"{job['n']}.died"
    if job["die"] == "always" or (job["die"] == "once" and not marker.exists()):
        marker.touch()
        os._exit(1)
    if job["die"] == "raise":
        raise ValueError(f"job {job['n']} is bad")
    return job["n"] * 10


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["local", "ray"])
def test_lost_workers_are_retried_once_then_recorded(kind, request, tmp_path):
    jobs = [{"n": n, "dir": str(tmp_path), "die": die}
            for n, die in enumerate(["no", "once", "no", "always", "no"])]  # fmt: skip
    executor = _executor(kind, request)
    try:
        results = dict(
            (job["n"], result)
            for job, result in executor.map_unordered(
                _job, jobs, on_lost=lambda job, message: ("lost", message)
            )
        )
    finally:
        executor.close()
    assert results[0] == 0 and results[1] == 10 and results[2] == 20 and results[4] == 40
    assert results[3][0] == "lost" and "worker lost twice" in results[3][1]
    assert executor.lost_workers == 3  # job 1 once, job 3 on both attempts
    if kind == "ray":
        assert request.getfixturevalue("local_ray").is_initialized()  # not started here: kept


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["local", "ray"])
def test_the_job_functions_own_error_is_raised(kind, request, tmp_path):
    executor = _executor(kind, request)
    try:
        with pytest.raises(ValueError, match="job 7 is bad"):
            list(executor.map_unordered(_job, [{"n": 7, "dir": str(tmp_path), "die": "raise"}]))
    finally:
        executor.close()


def _without_timings(value):
    if isinstance(value, dict):
        return {k: _without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [_without_timings(v) for v in value]
    return value


@pytest.mark.slow
def test_ray_evaluation_writes_the_local_pools_results_file(local_ray, tmp_path):
    files = {}
    for kind in ("local", "ray"):
        out = tmp_path / f"{kind}.json"
        runner.evaluate("expert", out, routes=["0", "1"], seed=3, workers=2, env_overrides=QUIET,
                        log=lambda *_: None, executor=kind)  # fmt: skip
        files[kind] = scoring.load_results(out)
    local, distributed = (_without_timings(files[k]) for k in ("local", "ray"))
    assert len(local["_checkpoint"]["records"]) == 2
    assert {r["seed"] for r in local["_checkpoint"]["records"]} == {3}
    assert distributed == local


@pytest.mark.slow
def test_ray_collection_records_what_the_local_pool_records(local_ray, tmp_path):
    profile = CollectionProfile(
        route_sets=[RouteSetSelection(town="Town01", route_set="town01_tiny", routes=2)],
        weathers=["ClearNoon"],
        traffic={"vehicles": 5, "pedestrians": 0},
    )
    manifests = {}
    for kind in ("local", "ray"):
        manifests[kind] = collect(profile, tmp_path / kind, workers=2, log=lambda *_: None,
                                  executor=kind)  # fmt: skip
        assert verify_dataset(tmp_path / kind) == []
    folders = [run["folder"] for run in manifests["local"]["runs"]]
    assert len(folders) == 2 and folders == [run["folder"] for run in manifests["ray"]["runs"]]
    for folder in folders:
        local, distributed = (read_measurements(tmp_path / k / folder) for k in ("local", "ray"))
        assert distributed == local
        assert (tmp_path / "ray" / folder / "rgb" / "0003.png").read_bytes() == (
            tmp_path / "local" / folder / "rgb" / "0003.png"
        ).read_bytes()


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["local", "ray"])
def test_a_route_whose_worker_dies_twice_is_a_simulation_crash(
    kind, request, dying_agents, monkeypatch, tmp_path
):
    if kind == "ray":
        request.getfixturevalue("local_ray")
    monkeypatch.syspath_prepend(str(dying_agents))  # spawned local workers get this sys.path
    out = tmp_path / "dying.json"
    # Two routes, two workers: one route alone would run inline, in this very process.
    results = runner.evaluate(dying_agents / "dying.yaml", out, routes=["0", "1"], workers=2,
                              env_overrides=QUIET, log=lambda *_: None, executor=kind)  # fmt: skip
    records = results["_checkpoint"]["records"]
    assert [r["status"] for r in records] == [scoring.STATUS_SIMULATION_CRASHED] * 2
    assert all("worker lost twice" in r["error"] for r in records)
    # Recorded, but as the leaderboard's RouteIndexer not counted: a rerun runs them again.
    assert results["_checkpoint"]["progress"] == [0, 2]
    assert results["entry_status"] == "Finished with missing data"
    assert scoring.load_results(out)["_checkpoint"]["records"] == records


def test_make_executor_names_the_choices():
    assert isinstance(make_executor(1), InlineExecutor)
    pool = make_executor(2)
    try:
        assert isinstance(pool, LocalProcessExecutor)
    finally:
        pool.close()
    with pytest.raises(ValueError, match="local, ray"):
        make_executor(2, "dask")
    with pytest.raises(ValueError, match="--executor ray"):
        make_executor(2, "local", "auto")
