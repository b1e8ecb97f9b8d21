"""The leaderboard report from synthetic results files (no simulation)."""

from __future__ import annotations

import csv
import json
import math
import re
from pathlib import Path

import pytest

from cogtf_bench.leaderboard import scoring as S
from cogtf_bench.report import ReportError, build_report, format_console_table, load_report_data

LABELS = {
    "expert": "Expert (privileged autopilot)",
    "transfuser": "TransFuser (baseline)",
    "cogtf": "Ours: Early fusion (SS) + Aux. head (TL)",
    "aux_head_tl_ss": "Aux. head (TL & SS)",
    "my_agent": "my_agent",
}


def make_record(
    route_id: str,
    index: int,
    rc: float,
    length: float = 100.0,
    red: int = 0,
    vehicle: int = 0,
    ms: float = 10.0,
    status: str = S.STATUS_COMPLETED,
    repetition: int = 0,
) -> dict:
    infractions = {"red_light": [f"red {i}" for i in range(red)]}
    infractions["collisions_vehicle"] = [f"veh {i}" for i in range(vehicle)]
    record = S.route_record(
        route_id, index, status, infractions, rc, length, 30.0, 3.0, 0.0, length * rc / 100.0
    )
    record.update(repetition=repetition, seed=repetition, weather="ClearNoon", inference_ms=ms)
    return record


def write(folder: Path, agent: str, route_set: str, records: list[dict], total: int | None = None):
    results = S.build_results(records, len(records) if total is None else total)
    S.save_results(folder / f"{agent}__{route_set}.json", results)


# Per (agent, route set): (rc, red lights, vehicle collisions, inference ms) per route run.
RUNS = {
    ("expert", "town05_short"): [(100, 0, 0, 1.0), (100, 0, 0, 1.0), (100, 0, 0, 1.0)],
    ("expert", "town05_long"): [(100, 0, 0, 1.0), (100, 0, 0, 1.0)],
    ("transfuser", "town05_short"): [(80, 1, 0, 16.0), (60, 2, 1, 17.0), (100, 0, 0, 16.5)],
    ("transfuser", "town05_long"): [(50, 3, 1, 16.0), (40, 1, 0, 17.0)],
    ("cogtf", "town05_short"): [(100, 0, 0, 22.0), (90, 1, 0, 23.0), (95, 0, 0, 22.6)],
    ("cogtf", "town05_long"): [(70, 0, 1, 22.0), (80, 1, 0, 23.0)],
    # aux_head_tl_ss has no town05_long file: its long cells must read "–".
    ("aux_head_tl_ss", "town05_short"): [(100, 0, 0, 16.0), (90, 1, 0, 17.0), (95, 0, 0, 16.0)],
    ("transfuser", "highway_intersection"): [(70, 0, 2, 16.0), (90, 0, 0, 16.0)],
}


@pytest.fixture()
def results_dir(tmp_path: Path) -> Path:
    folder = tmp_path / "results"
    folder.mkdir()
    for (agent, route_set), runs in RUNS.items():
        records = [
            make_record(str(i), i, rc, 500.0, red, veh, ms)
            for i, (rc, red, veh, ms) in enumerate(runs)
        ]
        write(folder, agent, route_set, records)
    (folder / "aux_metrics").mkdir()
    (folder / "aux_metrics" / "ss.json").write_text(
        json.dumps({"kind": "ss", "miou": 0.62, "per_class_iou": {"road": 0.9}, "fps": 120.0})
    )
    (folder / "videos").mkdir()
    (folder / "videos" / "cogtf__town05_short__0.mp4").write_bytes(b"\x00\x00\x00\x18ftypmp42")
    return folder


def expected_penalty(red: int, veh: int) -> float:
    return 0.7**red * 0.6**veh


def mean(values: list[float]) -> float:
    return sum(values) / len(values)


def sample_std(values: list[float]) -> float:
    m = mean(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def read_csv(path: Path) -> dict[str, dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as handle:
        return {row["agent_key"]: row for row in csv.DictReader(handle)}


def test_csv_numbers_equal_independent_recomputation(results_dir: Path, tmp_path: Path):
    paths = build_report(results_dir, tmp_path / "out", machine="test box", date="2026-01-01")
    assert set(paths) == {"md", "csv", "tex", "html"} and all(p.is_file() for p in paths.values())
    rows = read_csv(paths["csv"])
    # Paper order, then other agents; transfer-only agents still get a row.
    assert list(rows) == ["expert", "transfuser", "aux_head_tl_ss", "cogtf"]
    for (agent, route_set), runs in RUNS.items():
        if not route_set.startswith("town05_"):
            continue
        prefix = "short" if route_set == "town05_short" else "long"
        ds = [rc * expected_penalty(red, veh) for rc, red, veh, _ in runs]
        rc = [float(r[0]) for r in runs]
        row = rows[agent]
        assert float(row[f"{prefix}_ds_mean"]) == pytest.approx(mean(ds), abs=1e-9)
        assert float(row[f"{prefix}_ds_std"]) == pytest.approx(sample_std(ds), abs=1e-9)
        assert float(row[f"{prefix}_rc_mean"]) == pytest.approx(mean(rc), abs=1e-9)
        assert float(row[f"{prefix}_rc_std"]) == pytest.approx(sample_std(rc), abs=1e-9)
        assert int(row[f"{prefix}_runs"]) == len(runs)
        if prefix == "short":
            reds = [r[1] for r in runs]
            km = sum(500.0 * r[0] / 100.0 for r in runs) / 1000.0
            assert float(row["red_lights_mean"]) == pytest.approx(mean(reds))
            assert float(row["red_lights_per_km"]) == pytest.approx(sum(reds) / km)
    # The missing combination is empty, not zero.
    assert rows["aux_head_tl_ss"]["long_ds_mean"] == ""
    # Inference: the mean of the records' inference_ms over both Town05 sets; delta vs TransFuser.
    tf_ms = mean(
        [r[3] for k, v in RUNS.items() if k[0] == "transfuser" and "town05" in k[1] for r in v]
    )
    ours_ms = mean(
        [r[3] for k, v in RUNS.items() if k[0] == "cogtf" and "town05" in k[1] for r in v]
    )
    assert float(rows["transfuser"]["inference_ms"]) == pytest.approx(tf_ms)
    assert float(rows["cogtf"]["inference_delta_ms"]) == pytest.approx(ours_ms - tf_ms)
    assert float(rows["cogtf"]["fps"]) == pytest.approx(1000.0 / ours_ms)
    assert rows["expert"]["privileged"] == "1" and rows["cogtf"]["privileged"] == "0"


def test_nothing_is_marked_that_the_ci_does_not_separate(results_dir: Path, tmp_path: Path):
    # Three Short routes (cogtf − TransFuser: +44, +45.36, −5 DS, mean +28.12) and two Long
    # ones (+31.71, +28.00): too few routes for a CI, so no cell is bold or underlined (the old
    # rule marked cogtf's 86.00 and its Long DS).
    paths = build_report(results_dir, tmp_path / "out", machine="m", date="d")
    md = paths["md"].read_text(encoding="utf-8")
    board = md.split("## Leaderboard")[1].split("\n## ")[0]
    table = board.split("\n\n")[1]
    assert table.startswith("| Agent") and "**" not in table and "<u>" not in table
    lines = {
        line.split(" | ")[0].lstrip("| "): line
        for line in board.splitlines()
        if line.startswith("| ")
    }
    assert "(+" in lines[LABELS["cogtf"]].split(" | ")[6]  # +Δ ms vs TransFuser still shown
    paired = md.split("## Paired differences vs TransFuser")[1].split("\n## ")[0]
    ours = next(line for line in paired.splitlines() if line.startswith(f"| {LABELS['cogtf']}"))
    cells = ours.split(" | ")
    assert cells[1] == "+28.12 [n/a]"  # 3 routes: too few for a 95 % bootstrap interval
    assert LABELS["expert"] not in paired and LABELS["transfuser"] not in paired
    assert "Design, Town05 Short: 3 routes × 1 repetition(s) × 1 training seed(s)" in board
    assert "fewer than 6 routes give no CI, so nothing here is marked" in board


def test_html_is_self_contained(results_dir: Path, tmp_path: Path):
    html = build_report(results_dir, tmp_path / "out", machine="m", date="d")["html"]
    text = html.read_text(encoding="utf-8")
    assert not re.search(r"""(?:src|href)\s*=\s*["']?\s*(?:https?:)?//""", text, re.IGNORECASE)
    assert "<link" not in text and "<script" not in text and "@import" not in text
    assert "data:image/png;base64," in text  # the figures are inline
    assert "<video" in text and "../results/videos/cogtf__town05_short__0.mp4" in text
    assert "Driving score per route" in text and "Auxiliary networks" in text
    assert "highway_intersection" in text and "n/a" in text
    assert "Roach" in text and "80.67" in text  # the paper's table alongside
    embedded = build_report(
        results_dir, tmp_path / "out2", machine="m", date="d", embed_videos=True
    )
    assert "data:video/mp4;base64," in embedded["html"].read_text(encoding="utf-8")


def test_latex_and_markdown_hold_every_row(results_dir: Path, tmp_path: Path):
    paths = build_report(results_dir, tmp_path / "out", machine="m", date="d")
    tex = paths["tex"].read_text(encoding="utf-8")
    md = paths["md"].read_text(encoding="utf-8")
    assert r"\toprule" in tex and r"\bottomrule" in tex and r"Aux. head (TL \& SS)" in tex
    assert r"\textbf{" not in tex and r"\underline{" not in tex  # nothing separated here
    assert r"$\Delta$ Town05 Short DS" in tex and "tab:cogtf-bench-paired" in tex
    assert tex.count(r"\begin{tabular}") == 4  # ours, paired differences, the paper's, transfer
    for label in LABELS.values():
        if label != "my_agent":
            assert label in md
            assert label.replace("&", r"\&") in tex
    assert "## Transfer route sets" in md and "| n/a |" in md
    assert "## Auxiliary networks" in md and "62.0" in md
    console = format_console_table(results_dir)
    # header, rule, four agents, legend, the design lines of Short and Long
    assert len(console.splitlines()) == 2 + 4 + 1 + 2


def test_user_agent_and_incomplete_files_are_listed(results_dir: Path, tmp_path: Path):
    write(results_dir, "my_agent", "town05_short", [make_record("0", 0, 50.0)], total=3)
    (results_dir / "notes.json").write_text("{}")  # not a results file name: skipped, noted
    data = load_report_data(results_dir)
    assert [a.key for a in data.agents][-1] == "my_agent"
    assert any("my_agent__town05_short.json: incomplete, 1 of 3" in n for n in data.notes)
    assert any("skipped notes.json" in n for n in data.notes)
    full = load_report_data(results_dir, show_missing_rows=True)
    assert len(full.agents) == 13  # all twelve paper rows + the user's agent


def test_corrupt_results_file_is_named(results_dir: Path, tmp_path: Path):
    bad = results_dir / "cogtf__town05_long.json"
    bad.write_text('{"_checkpoint": {"records": [')
    with pytest.raises(ReportError, match=re.escape(str(bad))):
        build_report(results_dir, tmp_path / "out")
    bad.write_text(json.dumps({"_checkpoint": {"records": [{"index": 0}], "progress": [1, 1]}}))
    with pytest.raises(ReportError, match="cogtf__town05_long.json"):
        build_report(results_dir, tmp_path / "out")
    assert not (tmp_path / "out" / "report.html").exists()


def test_corrupt_aux_metrics_are_named(results_dir: Path, tmp_path: Path):
    bad = results_dir / "aux_metrics" / "tl.json"
    bad.write_text(json.dumps({"kind": "tl", "map50": 91.9}))  # a percentage, not in [0, 1]
    with pytest.raises(ReportError, match=r"tl\.json: map50"):
        build_report(results_dir, tmp_path / "out")


def test_report_command_exit_status(results_dir: Path, tmp_path: Path, capsys):
    from cogtf_bench.report import report_command

    lines: list[str] = []
    assert (
        report_command(results_dir, tmp_path / "out", machine="m", date="d", log=lines.append) == 0
    )
    assert any(line.startswith("wrote html") for line in lines)
    (results_dir / "cogtf__town05_short.json").write_text("")
    assert report_command(results_dir, tmp_path / "out", log=lines.append) == 2
    assert "cogtf__town05_short.json" in capsys.readouterr().err


def test_red_lights_per_encounter_beside_the_per_km_rate(tmp_path: Path):
    folder = tmp_path / "results"
    folder.mkdir()
    # (red lights run, encounters) per route: 3 runs over 8 encounters.
    runs = [(1, 3), (2, 4), (0, 1), (0, 0)]
    records = []
    for i, (red, met) in enumerate(runs):
        record = make_record(str(i), i, 100.0, 500.0, red)
        record["meta"]["red_light_encounters"] = met
        records.append(record)
    write(folder, "transfuser", "town05_short", records)
    # Records written before encounters were counted: no per-encounter value.
    write(folder, "cogtf", "town05_short", [make_record("0", 0, 100.0, 500.0, 1)])
    paths = build_report(folder, tmp_path / "out", machine="test box", date="2026-01-01")
    rows = read_csv(paths["csv"])
    assert float(rows["transfuser"]["red_lights_per_encounter"]) == pytest.approx(3 / 8)
    assert rows["cogtf"]["red_lights_per_encounter"] == ""
    markdown = paths["md"].read_text(encoding="utf-8")
    assert "0.75 (1.500) [0.38/enc]" in markdown
    assert "/enc" not in markdown.split("Ours")[1].split("\n")[0]
    summary = load_report_data(folder).get("transfuser", "town05_short")
    assert summary.encounters_per_route() == pytest.approx(2.0)


def test_aux_section_shows_the_tl_state_probe_and_the_tl_heads_accuracy(
    results_dir: Path, tmp_path: Path
):
    aux = results_dir / "aux_metrics"
    (aux / "tl.json").write_text(json.dumps({"kind": "tl", "map50": 0.045, "fps": 80.0,
                                             "state_accuracy": 0.8125, "state_frames": 48}))  # fmt: skip
    seeds = {"0": 0.70, "1": 0.80, "2": 0.93}  # mean 0.81
    (aux / "tl_head.json").write_text(json.dumps({"kind": "tl_head", "rows": {
        "aux_head_tl_ss": {"seeds": seeds, "frames": 120}}}))  # fmt: skip
    paths = build_report(results_dir, tmp_path / "out", machine="m", date="d")
    md = paths["md"].read_text(encoding="utf-8")
    html = paths["html"].read_text(encoding="utf-8")
    state = (
        "| Traffic-light detector (TL) | state accuracy, head in view ≤ 30 m (48 frames) | 81.2 |"
    )
    head = (f"| TL head of {LABELS['aux_head_tl_ss']} | stop/proceed accuracy (120 val frames, "
            "3 seeds) | 81.0 |")  # fmt: skip
    assert state in md and head in md
    assert "81.2" in html and "81.0" in html and "stop/proceed accuracy" in html
    (aux / "tl_head.json").write_text(json.dumps({"kind": "tl_head", "rows": {
        "aux_head_tl_ss": {"seeds": {"0": 81.0}, "frames": 120}}}))  # a percentage  # fmt: skip
    with pytest.raises(ReportError, match=r"tl_head\.json: rows\.aux_head_tl_ss\.seeds"):
        build_report(results_dir, tmp_path / "out2")
