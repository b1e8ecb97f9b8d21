"""The paper profile's machinery at tiny sizes on the CPU (issue 23): ``device: auto``, LiDAR
counts kept as uint8 and one decoded copy every row reads, concurrent trainings equal to
sequential ones bit for bit, best.pt without the optimiser state (and it evaluates), resume from
last.pt with last.pt removed at the end, the disk check's refusal, and the plan's projection."""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from cogtf_bench.benchmarks.study import load_study_profile, resolve_workers
from cogtf_bench.benchmarks.study_budget import Need, check_free_space, estimate_needs
from cogtf_bench.benchmarks.study_plan import (
    Calibration,
    design_lines,
    h100_box_lines,
    plan_lines,
    project,
)
from cogtf_bench.configuration import ConfigError
from cogtf_bench.data.dataset import DrivingDataset, InMemoryDataset, KeySubset, decoded_dataset
from cogtf_bench.driving.config import load_agent_spec
from cogtf_bench.evaluation.model_agent import ModelAgent, resolve_agent_device
from cogtf_bench.evaluation.runner import EvaluationJob, check_checkpoint
from cogtf_bench.training import TrainingConfig, train
from cogtf_bench.training.concurrent import TrainJob, train_concurrently, with_threads
from cogtf_bench.training.loop import FINISHED, RESUME_ONLY_KEYS

TINY = TrainingConfig(epochs=2, batch_size=4, workers=0, max_steps_per_epoch=2,
                      max_val_batches=2, log_every=1, threads=1)  # fmt: skip
QUIET = {"log": lambda *_: None}


def _state(path: Path) -> dict:
    return torch.load(path, map_location="cpu", weights_only=False)


def _same_weights(a: dict, b: dict) -> None:
    assert a.keys() == b.keys()
    for key, value in a.items():
        assert torch.equal(value, b[key]), key


def test_auto_picks_the_cpu_here_for_agents_and_cores_for_workers(tmp_path):
    assert not torch.cuda.is_available()  # this machine: the CPU is what auto must pick
    assert resolve_agent_device("auto") == "cpu"
    with pytest.raises(ConfigError, match="not one of"):
        resolve_agent_device("gpu")
    from cogtf_bench.benchmarks.evaluate_bench import _random_checkpoint

    agent = ModelAgent(checkpoint=_random_checkpoint("aim", "quick", tmp_path), optimize=False)
    assert agent.device == torch.device("cpu")
    assert EvaluationJob("a", None, "quick", "e", "r", "0", 0, 0, 0, "ClearNoon").device == "auto"
    assert resolve_workers("auto") == os.cpu_count() and resolve_workers(3) == 3
    assert load_study_profile("paper").workers == "auto"
    assert load_study_profile("quick").workers == 2  # the quick study is unchanged


def test_lidar_counts_are_kept_as_uint8_and_samples_stay_identical(tiny_data):
    source = DrivingDataset(tiny_data, "val", with_semantic=True)  # the recorded 256² BEV
    memory = InMemoryDataset(source)
    assert memory.lidar_counts and memory.fixed["lidar"].dtype == torch.uint8
    resized = InMemoryDataset(DrivingDataset(tiny_data, "val", 128, 128, with_semantic=False))
    assert not resized.lidar_counts and resized.fixed["lidar"].dtype == torch.float32
    for i in (0, len(source) // 2, len(source) - 1):
        a, b = source[i], memory[i]
        assert a.keys() == b.keys()
        for key in a:
            assert a[key].dtype == b[key].dtype and torch.equal(a[key], b[key]), key


def test_one_decoded_copy_gives_every_row_its_own_samples(tiny_data, tmp_path):
    whole = DrivingDataset(tiny_data, "val", 128, None, with_semantic=True, with_lidar=True)
    copy = decoded_dataset(whole, log=lambda *_: None, folder=tmp_path / "shm")
    assert [p.name for p in (tmp_path / "shm").glob("*.pt")] == [f"{whole.decode_key()}.pt"]
    image_row = DrivingDataset(tiny_data, "val", 128, None, with_semantic=False, with_lidar=False)
    view = KeySubset(copy, tuple(image_row[0]))
    assert len(view) == len(image_row)
    for i in (0, len(view) - 1):
        a, b = image_row[i], view[i]
        assert a.keys() == b.keys() and "lidar" not in b and "semantics" not in b
        assert all(torch.equal(a[k], b[k]) for k in a)


@pytest.mark.slow
def test_concurrent_trainings_equal_sequential_ones_bit_for_bit(tiny_data, tmp_path):
    # Two rows with different seeds at once (two spawned processes sharing this CPU) against
    # the same two trained one after another in this process, one thread each.
    jobs = [("transfuser", 0), ("aim", 1)]
    concurrent = [with_threads(TrainJob(row, str(tiny_data), str(tmp_path / "a" / row),
                                        {"device": "cpu", "seed": seed, "training_config": TINY}), 1)
                  for row, seed in jobs]  # fmt: skip
    best = train_concurrently(concurrent, 2, log=lambda *_: None)
    assert best == [str(tmp_path / "a" / row / "best.pt") for row, _ in jobs]
    for (row, seed), path in zip(jobs, best, strict=True):
        alone = train(row, tiny_data, tmp_path / "b" / row, device="cpu", seed=seed,
                      training_config=TINY, **QUIET)  # fmt: skip
        _same_weights(_state(path)["model"], _state(alone.best)["model"])
        _same_weights(_state(tmp_path / "a" / row / "last.pt")["model"],
                      _state(alone.last)["model"])  # fmt: skip


def test_slim_best_evaluates_and_last_is_removed_when_the_run_finishes(tiny_data, tmp_path):
    config = replace(TINY, slim_best=True, keep_last=False)
    result = train("aim", tiny_data, tmp_path / "run", device="cpu", training_config=config,
                   **QUIET)  # fmt: skip
    best = _state(result.best)
    assert not set(RESUME_ONLY_KEYS) & set(best) and {"model", "model_config"} <= set(best)
    assert not result.last.exists() and (tmp_path / "run" / FINISHED).is_file()
    full = replace(config, slim_best=False)
    other = train("aim", tiny_data, tmp_path / "full", device="cpu", training_config=full,
                  epochs=1, **QUIET)  # fmt: skip
    assert result.best.stat().st_size < other.best.stat().st_size / 2  # no Adam moments
    check_checkpoint(load_agent_spec("aim"), str(result.best))
    agent = ModelAgent(checkpoint=result.best, optimize=False)
    observation = {"rgb": np.zeros((256, 256, 3), np.uint8), "speed": np.array([2.0]),
                   "target_point": np.array([10.0, 0.0]), "command": 3}  # fmt: skip
    action = agent.run_step(observation)
    assert action.shape == (3,) and np.isfinite(action).all()
    said = []
    again = train("aim", tiny_data, tmp_path / "run", device="cpu", training_config=config,
                  log=said.append)  # fmt: skip
    assert any("already trained 2/2" in line for line in said) and not result.last.exists()
    assert again.global_step == result.global_step and again.best == result.best


class _StopAfterFirstEpoch(Exception):
    pass


def test_resume_from_last_gives_the_uninterrupted_weights(tiny_data, tmp_path):
    config = replace(TINY, slim_best=True, keep_last=False)
    whole = train("transfuser", tiny_data, tmp_path / "a", device="cpu", training_config=config,
                  **QUIET)  # fmt: skip

    def stop(line: str) -> None:  # last.pt of epoch 1 is written before this line
        if "epoch 1/2 done" in line:
            raise _StopAfterFirstEpoch

    with pytest.raises(_StopAfterFirstEpoch):
        train("transfuser", tiny_data, tmp_path / "b", device="cpu", training_config=config,
              log=stop)  # fmt: skip
    kept = _state(tmp_path / "b" / "last.pt")
    assert kept["epoch"] == 1 and set(RESUME_ONLY_KEYS) <= set(kept)
    resumed = train("transfuser", tiny_data, tmp_path / "b", device="cpu",
                    training_config=config, **QUIET)  # fmt: skip
    assert resumed.global_step == whole.global_step == 4
    _same_weights(whole.model.state_dict(), resumed.model.state_dict())
    _same_weights(_state(whole.best)["model"], _state(resumed.best)["model"])
    assert not (tmp_path / "b" / "last.pt").exists()


def test_the_disk_check_refuses_naming_needed_and_free_bytes(tmp_path, monkeypatch, capsys):
    needs = [Need("data", 5e9, tmp_path / "data"), Need("checkpoints", 1e9, tmp_path / "runs")]
    check_free_space(needs, free=lambda path: 7e9)  # fits
    with pytest.raises(ConfigError, match=r"needs 6,000,000,000 bytes .* but 1,000 are free"):
        check_free_space(needs, free=lambda path: 1000)
    # Through the command line: one line, exit 2, nothing written.
    import shutil

    from cogtf_bench.benchmarks import study_budget
    from cogtf_bench.cli import main

    monkeypatch.chdir(tmp_path)
    usage = shutil.disk_usage(tmp_path)
    monkeypatch.setattr(study_budget.shutil, "disk_usage", lambda p: usage._replace(free=10**6))
    assert main(["benchmark", "--profile", "paper-smoke"]) == 2
    out, err = capsys.readouterr()
    assert "disk estimate:" in out and len(err.strip().splitlines()) == 1
    assert "bytes" in err and "are free" in err and "larger disk" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_paper_disk_estimate_fits_one_box_with_the_decoded_copy_in_ram():
    profile = load_study_profile("paper")
    rows = [a for a in profile.agents if load_agent_spec(a).is_model]
    needs = {n.part: n for n in estimate_needs(profile, rows, frames=125_000)}
    assert str(needs["decoded copies"].where).startswith("/dev/shm")
    on_disk = needs["data"].bytes + needs["checkpoints"].bytes
    assert on_disk < 0.5 * 64e9 and needs["decoded copies"].bytes < 0.5 * 128e9


def test_the_plan_projects_each_stage_from_its_calibration():
    profile = load_study_profile("paper")
    learned = [a for a in dict.fromkeys([*profile.agents, *profile.transfer_agents])
               if load_agent_spec(a).is_model]  # fmt: skip
    needs = [Need("data", 6e9, Path("data/paper"))]
    slow = Calibration("cpu", 20.0, 5e4, 10.0, 2, 10.0, 1.0)
    fast = replace(slow, train_samples_per_s=20.0)
    a, b = (project(profile, c, needs, learned, 16, 125_000) for c in (slow, fast))
    hours = {p.stage: p.hours for p in a}
    assert (
        hours["4 training"] == pytest.approx(2 * b[2].hours) and b[2].stage == "4 training"
    )  # twice the rate, half the time
    assert hours["2 data"] == pytest.approx(125_000 / (20.0 * 16) / 3600)
    lines = plan_lines(a, needs, "title")
    assert lines[-2].startswith("total") and "goal ≤ 24 h: not met" in lines[-2]
    box = h100_box_lines(profile, slow, needs, learned, 125_000)
    assert box[0].startswith("PROJECTION, not a measurement") and any(
        "assumptions" in x for x in box
    )


def test_the_plan_trains_each_row_at_its_own_rate_against_the_profiles_goal():
    profile = load_study_profile("quick")
    assert profile.goal_hours == 1.0 and load_study_profile("paper").goal_hours == 24.0
    learned = ["cilrs", "transfuser", "cogtf"]
    needs = [Need("data", 1e9, Path("data/quick"))]
    one_rate = Calibration("cpu", 50.0, 5e4, 60.0, 64, 10.0, 2.0)
    per_row = replace(one_rate, row_rates={"cilrs": 120.0, "cogtf": 40.0})  # transfuser: 60
    flat, rows = (
        {p.stage: p for p in project(profile, c, needs, learned, 2, 17_000)}
        for c in (one_rate, per_row)
    )
    samples = 2 * 100 * 64  # the quick rows' 2 epochs x 100 steps x batch 64
    assert flat["4 training"].hours == pytest.approx(3 * samples / 60.0 / 3600)
    assert rows["4 training"].hours == pytest.approx(
        (samples / 120.0 + samples / 60.0 + samples / 40.0) / 3600
    )
    assert "40.0 (cogtf) to 120.0 (cilrs)" in rows["4 training"].basis
    lines = plan_lines(list(rows.values()), needs, "title", profile.goal_hours)
    total = sum(p.hours for p in rows.values())
    assert ("goal ≤ 1 h: met" if total <= 1.0 else "goal ≤ 1 h: not met") in lines[-2]
    with pytest.raises(ConfigError, match="goal_hours"):
        replace(profile, goal_hours=0.0).validate()


def test_the_cpu_calibration_times_every_learned_row_at_the_profiles_batch(monkeypatch):
    from cogtf_bench.benchmarks import study_plan

    calls = []
    monkeypatch.setattr(study_plan, "_calibrate_collection", lambda collection: (50.0, 5e4))
    monkeypatch.setattr(study_plan, "_calibrate_evaluation", lambda *args: (10.0, 2.0))
    monkeypatch.setattr(study_plan.torch.cuda, "is_available", lambda: False)

    def measured(row, profile, steps, batch):
        calls.append((row, batch))
        return {"cilrs": 120.0, "transfuser": 60.0}.get(row, 45.0)

    monkeypatch.setattr(study_plan, "measure_training", measured)
    quick = load_study_profile("quick")
    calibration = study_plan.calibrate(quick, 2, ["cilrs", "transfuser", "cogtf"], lambda *_: None)
    assert calls == [("cilrs", 64), ("transfuser", 64), ("cogtf", 64)]  # quick trains at 64
    assert calibration.train_samples_per_s == 60.0 and calibration.train_batch == 64
    assert calibration.rate_of("cogtf") == 45.0 and calibration.rate_of("aim") == 60.0


def test_the_collection_calibration_times_a_second_run_in_the_first_runs_town(monkeypatch):
    from cogtf_bench.benchmarks import study_plan
    from cogtf_bench.data import collection

    runs = []

    def drive(job):
        runs.append(job.key)
        return {"frames": 40 if len(runs) == 1 else 10}

    monkeypatch.setattr(collection, "collect_route", drive)
    fps, _ = study_plan._calibrate_collection("quick")
    assert len(runs) == 2 and runs[0] != runs[1] and "short" in runs[0].route_set
    assert runs[1].town == runs[0].town  # the town the first run opened
    assert fps > 100  # the second run's 10 frames in no time, not the first's 40


def test_the_plan_states_each_profiles_design_and_its_detectable_difference(tmp_path):
    from cogtf_bench.report.significance import DEFAULT_COMPONENTS, planned_mde

    paper = design_lines(replace(load_study_profile("paper"), results=str(tmp_path)))
    # 3 training seeds x all 32 Short / 10 Long routes x 3 repetitions, defaults (no results)
    assert "32 routes × 3 repetition(s) × 3 training seed(s)" in paper[2]
    assert f"{planned_mde(32, 3, 3, DEFAULT_COMPONENTS):.1f}" in paper[2]
    assert "10 routes × 3 repetition(s) × 3 training seed(s)" in paper[3]
    quick = design_lines(replace(load_study_profile("quick"), results=str(tmp_path)))
    assert "12 routes × 1 repetition(s) × 1 training seed(s)" in quick[2]
    assert f"{planned_mde(12, 1, 1, DEFAULT_COMPONENTS):.1f}" in quick[2]
    # quick drives one Long route: no spread over routes, so no test and no MDE is claimed
    assert "1 routes × 1 repetition(s)" in quick[3] and "no paired test" in quick[3]
    mde = [float(line.split("α = 0.05): ")[1].split()[0]) for line in (quick[2], paper[2])]
    assert mde[0] > mde[1]  # the quick design detects less


def test_concurrent_decoders_of_one_copy_wait_for_the_first(tiny_data, tmp_path):
    import threading

    from cogtf_bench.data.dataset import _exclusive

    source = DrivingDataset(tiny_data, "val", 128, 128, with_semantic=False)
    path = tmp_path / "shm" / f"{source.decode_key()}.pt"
    done = threading.Event()

    def decode() -> None:
        decoded_dataset(source, log=lambda *_: None, folder=tmp_path / "shm")
        done.set()

    with _exclusive(path.with_name(f"{path.name}.lock"), print):  # another training decoding
        worker = threading.Thread(target=decode)
        worker.start()
        assert not done.wait(1.0) and not path.exists()  # it waits, decoding nothing
    worker.join(60)
    assert done.is_set() and path.is_file()
