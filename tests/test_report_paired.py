"""The report's paired comparisons against TransFuser: Δ and CI in every output, marks only
where the CI separates a row, the design line, training seeds and the red-light rate switch."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
from test_report import LABELS, make_record

from cogtf_bench.leaderboard import scoring as S
from cogtf_bench.report import build_report, format_console_table, load_report_data
from cogtf_bench.report.comparisons import (
    PER_ENCOUNTER,
    PER_KM,
    build_comparisons,
    components_from_results,
    red_light_rate_unit,
)
from cogtf_bench.report.seeds import seed_results_path

ROUTES = 10
BASE_RC = np.linspace(20.0, 60.0, ROUTES)  # TransFuser's RC (= DS: no infractions) per route
WOBBLE = np.array([1.5, -2.0, 0.5, 2.5, -1.0, -2.5, 1.0, 0.0, 2.0, -2.0])  # ± 2.5 DS per route
# Row → its shift against TransFuser on every route (plus the wobble): cogtf and aux_head_tl_ss
# tie at +30 (the same records), early_fusion_tl is +15, early_fusion_ss equals TransFuser,
# aim is 15 below it (separated, on the worse side).
SHIFTS = {"cogtf": 30.0, "aux_head_tl_ss": 30.0, "early_fusion_tl": 15.0, "early_fusion_ss": 0.0,
          "aim": -15.0}  # fmt: skip


def _write(path: Path, rcs, reds=None, encounters=None) -> None:
    records = []
    for i, rc in enumerate(rcs):
        record = make_record(str(i), i, float(rc), 500.0, red=0 if reds is None else int(reds[i]))
        if encounters is not None:
            record["red_light_encounters"] = int(encounters[i])
        records.append(record)
    path.parent.mkdir(parents=True, exist_ok=True)
    S.save_results(path, S.build_results(records, len(records)))


@pytest.fixture()
def results(tmp_path: Path) -> Path:
    folder = tmp_path / "results"
    _write(folder / "transfuser__town05_short.json", BASE_RC)
    _write(folder / "expert__town05_short.json", np.full(ROUTES, 100.0))
    for key, shift in SHIFTS.items():
        _write(folder / f"{key}__town05_short.json", BASE_RC + shift + WOBBLE)
    return folder


def _board(md: str) -> dict[str, list[str]]:
    table = md.split("## Leaderboard")[1].split("\n\n")[1]
    return {line.split(" | ")[0].lstrip("| "): line.split(" | ") for line in table.splitlines()[2:]}


def test_only_what_the_ci_separates_is_marked(results: Path, tmp_path: Path):
    md = build_report(results, tmp_path / "out", machine="m", date="d")["md"].read_text()
    board = _board(md)
    short_ds = {label: cells[1] for label, cells in board.items()}
    for tied in (LABELS["cogtf"], LABELS["aux_head_tl_ss"]):
        assert short_ds[tied].startswith("**"), tied
    assert short_ds["Early fusion (TL)"].startswith("<u>")  # separated, next distinct value
    for label in ("Early fusion (SS)", "AIM", LABELS["transfuser"], LABELS["expert"]):
        assert "**" not in short_ds[label] and "<u>" not in short_ds[label], label
    # No red lights anywhere: nothing is separated in that column, nothing marked.
    assert all("**" not in cells[5] and "<u>" not in cells[5] for cells in board.values())
    assert all("**" not in cells[6] for cells in board.values())  # inference: never marked


def test_every_output_holds_the_delta_and_its_ci(results: Path, tmp_path: Path):
    paths = build_report(results, tmp_path / "out", machine="m", date="d")
    md, tex, html = (paths[k].read_text() for k in ("md", "tex", "html"))
    paired = md.split("## Paired differences vs TransFuser")[1].split("\n## ")[0]
    ours = next(line for line in paired.splitlines() if line.startswith(f"| {LABELS['cogtf']}"))
    expected = float(np.mean(WOBBLE)) + 30.0
    assert ours.split(" | ")[1].startswith(f"{expected:+.2f} [")
    board = md.split("## Leaderboard")[1].split("\n## ")[0]  # the design line, under the table
    assert "Design, Town05 Short: 10 routes × 1 repetition(s) × 1 training seed(s)" in board
    assert f"route std of the paired DS differences {np.std(WOBBLE, ddof=1):.1f}" in board
    assert "Δ Town05 Short DS" in html and "Design, Town05 Short" in html
    assert r"$\Delta$ Town05 Short DS" in tex and "Design, Town05 Short" in tex
    with open(paths["csv"], newline="") as handle:
        rows = {row["agent_key"]: row for row in csv.DictReader(handle)}
    cogtf, same = rows["cogtf"], rows["early_fusion_ss"]
    assert float(cogtf["short_ds_delta"]) == pytest.approx(expected)
    assert 0 < float(cogtf["short_ds_delta_low"]) < expected < float(cogtf["short_ds_delta_high"])
    assert float(same["short_ds_delta_low"]) < 0 < float(same["short_ds_delta_high"])
    assert rows["transfuser"]["short_ds_delta"] == "" and rows["expert"]["short_ds_delta"] == ""
    assert cogtf["long_ds_delta"] == ""  # no Long files
    console = format_console_table(results)
    assert "Design, Town05 Short" in console and "*" in console


def test_training_seeds_are_paired_and_resampled(results: Path, tmp_path: Path):
    for seed, offset in ((1, -6.0), (2, 4.0)):
        _write(seed_results_path(results, "transfuser", "town05_short", seed), BASE_RC + offset)
        _write(seed_results_path(results, "cogtf", "town05_short", seed),
               BASE_RC + 30.0 + WOBBLE + offset / 2)  # fmt: skip
    comparisons = build_comparisons(load_report_data(results))
    cogtf = comparisons.get("cogtf", "short_ds")
    assert cogtf is not None and cogtf.estimate.n_seeds == 3
    # Seeds 1, 2 move cogtf − TransFuser by +3 and −2: mean over the 3 × 10 pairs.
    assert cogtf.estimate.estimate == pytest.approx(30.0 + float(np.mean(WOBBLE)) + (3 - 2) / 3)
    assert cogtf.components is not None and "seed" in cogtf.components.measured
    assert comparisons.get("aim", "short_ds").estimate.n_seeds == 1  # aim has seed 0 only
    line = next(d for d in comparisons.designs if d.route_set == "town05_short")
    assert line.design.n_seeds == 3 and "× 3 training seed(s)" in line.text()
    pooled = components_from_results(results)
    assert pooled.sd_route > 0 and "rows" in pooled.source


def test_red_lights_per_encounter_when_counted_else_per_km(tmp_path: Path):
    folder = tmp_path / "results"
    reds_tf = [2, 1, 2, 1, 2, 1, 2, 1]
    _write(folder / "transfuser__town05_short.json", [50.0] * 8, reds_tf, [4] * 8)
    _write(folder / "cogtf__town05_short.json", [50.0] * 8, [0] * 8, [4] * 8)
    data = load_report_data(folder)
    comparisons = build_comparisons(data)
    assert comparisons.red_light_unit == PER_ENCOUNTER
    red = comparisons.get("cogtf", "red_lights")
    assert red.estimate.estimate == pytest.approx(-sum(reds_tf) / 32.0)  # 12 of 32 encounters
    assert red.better  # fewer violations on every route: separated, the better side
    md = build_report(folder, tmp_path / "out", machine="m", date="d")["md"].read_text()
    assert "Δ red lights per encounter, Town05 Short" in md
    assert _board(md)[LABELS["cogtf"]][5].startswith("**")
    # One record without the count: per km for all (250 m driven per route run).
    _write(folder / "cogtf__town05_short.json", [50.0] * 8, [0] * 8, None)
    comparisons = build_comparisons(load_report_data(folder))
    assert comparisons.red_light_unit == PER_KM
    assert comparisons.get("cogtf", "red_lights").estimate.estimate == pytest.approx(-12 / 2.0)
    assert red_light_rate_unit([]) == PER_KM


def test_the_latex_is_ascii(results: Path, tmp_path: Path):
    tex = build_report(results, tmp_path / "out", machine="m", date="d")["tex"].read_text()
    assert tex.isascii() and r"two-sided $\alpha$ = 0.05" in tex and r"row $-$ TransFuser" in tex


def test_the_paper_plan_uses_a_folder_s_components_else_the_defaults(results: Path, tmp_path: Path):
    from cogtf_bench.report import significance as sig
    from cogtf_bench.report.comparisons import paper_plan

    default = paper_plan(None)
    short = sig.planned_mde(32, 3, 3, sig.DEFAULT_COMPONENTS)
    assert default[0].startswith("Town05 Short: 32 routes × 3 repetition(s) × 3 training seed(s)")
    assert f": {short:.1f} (variance: defaults" in default[0] and default[1].startswith(
        "Town05 Long"
    )
    measured = paper_plan(results)  # route std of the Δ ≈ 1.8 here, seed std: the default's
    assert "variance: " + str(results) in measured[0] and measured[1] == default[1]
    assert float(measured[0].split(": ")[2].split(" ")[0]) < short
    assert paper_plan(tmp_path / "nowhere") == default
