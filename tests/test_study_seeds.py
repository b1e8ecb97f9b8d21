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
