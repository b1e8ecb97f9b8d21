"""The training-seed table of the report: per-seed scores aggregated beside the route std."""

from __future__ import annotations

import statistics
from pathlib import Path

from test_report import make_record

from cogtf_bench.leaderboard import scoring as S
from cogtf_bench.report import build_report, load_report_data
from cogtf_bench.report.seeds import seed_results_path, seed_rows


def _write(path: Path, rcs: list[float]) -> None:
    records = [make_record(str(i), i, rc) for i, rc in enumerate(rcs)]
    path.parent.mkdir(parents=True, exist_ok=True)
    S.save_results(path, S.build_results(records, len(records)))


def test_seed_table_holds_the_mean_and_std_over_training_seeds(tmp_path: Path):
    results = tmp_path / "results"
    per_seed = {0: [80.0, 60.0, 100.0], 1: [40.0, 50.0, 60.0], 2: [90.0, 90.0, 90.0]}
    for seed, rcs in per_seed.items():
        _write(seed_results_path(results, "transfuser", "town05_short", seed), rcs)
    _write(seed_results_path(results, "cogtf", "town05_short", 0), [100.0, 90.0])  # one seed
    assert seed_results_path(results, "transfuser", "town05_short", 0).parent == results
    data = load_report_data(results)
    rows = seed_rows(data)
    assert [(r.agent_key, r.route_set, r.seeds) for r in rows] == [
        ("transfuser", "town05_short", (0, 1, 2))
    ]
    row = rows[0]
    # No infractions here, so DS = RC: the per-seed DS means are the route means.
    means = [statistics.fmean(v) for v in per_seed.values()]
    assert row.ds == tuple(means)
    assert row.route_std_ds == statistics.stdev(per_seed[0])
    cells = row.cells()
    assert cells[3] == f"{statistics.fmean(means):.2f} ± {statistics.stdev(means):.2f}"
    text = build_report(results, tmp_path / "report")["md"].read_text()
    assert "## Training seeds" in text and cells[3] in text


def test_no_extra_seeds_no_table_and_bad_names_are_noted(tmp_path: Path):
    results = tmp_path / "results"
    _write(seed_results_path(results, "transfuser", "town05_short", 0), [80.0])
    assert "Training seeds" not in build_report(results, tmp_path / "r")["md"].read_text()
    (results / "seeds").mkdir()
    (results / "seeds" / "stray.json").write_text("{}")
    data = load_report_data(results)
    assert seed_rows(data) == []
    assert any("stray.json" in note for note in data.notes)
