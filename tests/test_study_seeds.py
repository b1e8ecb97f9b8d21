"""The study's training seeds: profile settings, run folders and the extra evaluation files."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from cogtf_bench.benchmarks.study import load_study_profile, seed_run_dir, seed_tasks
from cogtf_bench.configuration import ConfigError


def test_profiles_train_one_seed_quick_and_three_paper():
    assert load_study_profile("quick").seeds == 1
    assert load_study_profile("paper").seeds == 3
    with pytest.raises(ConfigError, match="seeds must be >= 1"):
        replace(load_study_profile("quick"), seeds=0).validate()


def test_extra_seeds_get_their_own_runs_and_results(tmp_path: Path):
    profile = load_study_profile("paper")
    assert seed_run_dir(tmp_path, "cogtf", 0) == tmp_path / "cogtf"
    assert seed_run_dir(tmp_path, "cogtf", 2) == tmp_path / "cogtf__seed2"
    checkpoints = {(row, s): f"{row}-{s}.pt" for row in ("transfuser", "cogtf") for s in range(3)}
    tasks = seed_tasks(profile, checkpoints, tmp_path)
    # seeds 1 and 2 of both rows on both leaderboard sets; seed 0 is the main table's
    assert len(tasks) == 2 * 2 * len(profile.evaluations)
    outs = {t.out.relative_to(tmp_path).as_posix() for t in tasks}
    assert "seeds/cogtf__town05_long__seed2.json" in outs
    assert all(t.checkpoint.endswith(("-1.pt", "-2.pt")) for t in tasks)


def test_the_evaluation_hands_out_the_longest_routes_first():
    # Longest-processing-time first: the quick Long run (485 m) starts before the 72-100 m Short
    # runs, so no long run finishes alone on one worker at the end; agents keep their order.
    from cogtf_bench.benchmarks.study import longest_routes_first
    from cogtf_bench.evaluation.runner import EvaluationTask

    profile = load_study_profile("quick")
    tasks = [
        EvaluationTask(
            agent, f"{agent}__{e.route_set}.json", e.env, e.route_set, 1, routes=e.routes
        )
        for e in profile.evaluations
        for agent in ("transfuser", "cogtf")
    ]
    assert [t.route_set for t in tasks][:2] == ["town05_short", "town05_short"]
    ordered = longest_routes_first(tasks)
    assert [(t.agent, t.route_set) for t in ordered] == [
        ("transfuser", "town05_long"), ("cogtf", "town05_long"),
        ("transfuser", "town05_short"), ("cogtf", "town05_short"),
    ]  # fmt: skip
    assert sorted(map(id, ordered)) == sorted(map(id, tasks))
