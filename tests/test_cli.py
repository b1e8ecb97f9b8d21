"""The command line is built from tables (cogtf_bench/cli.py COMMANDS, BENCHES): one entry adds
a command or a benchmark with its flags, help and exit code."""

from __future__ import annotations

import pytest

from cogtf_bench import cli


def test_a_benchmark_entry_is_a_choice_with_its_own_flags(monkeypatch, capsys):
    def toy(args):
        print(f"toy {args.toy_size} steps={args.steps}")
        return 3

    def toy_flags(p):
        p.add_argument("--toy-size", type=int, default=7)

    monkeypatch.setattr(cli, "BENCHES", cli.BENCHES + (cli.Bench("toy", toy, toy_flags),))
    assert cli.main(["bench", "toy", "--toy-size", "5", "--steps", "9"]) == 3
    assert capsys.readouterr().out == "toy 5 steps=9\n"
    with pytest.raises(SystemExit) as usage:  # the shared choices still reject unknown names
        cli.main(["bench", "nope"])
    assert usage.value.code == 2
    assert "toy" in capsys.readouterr().err


def test_a_command_entry_is_a_subcommand_with_its_help(monkeypatch, capsys):
    def add(p):
        p.add_argument("word")

    command = cli.Command("echo-word", "print a word", add, lambda args: print(args.word) or 0)
    monkeypatch.setattr(cli, "COMMANDS", cli.COMMANDS + (command,))
    assert cli.main(["echo-word", "hello"]) == 0
    assert capsys.readouterr().out == "hello\n"
    with pytest.raises(SystemExit):
        cli.main(["--help"])
    assert (
        "echo-word" in capsys.readouterr().out
        and "print a word" in cli.build_parser().format_help()
    )


def test_every_command_and_benchmark_is_listed_once():
    names = [command.name for command in cli.COMMANDS]
    assert len(names) == len(set(names))
    assert {"evaluate", "collect", "video", "bench", "benchmark", "train"} <= set(names)
    assert [bench.name for bench in cli.BENCHES] == [
        "env",
        "sensors",
        "tl-view",
        "collect",
        "models",
        "evaluate",
        "throughput",
        "gpu",
        "learning",
    ]


def _results_pair(tmp_path, shift: float):
    """Two results files on 10 Town05 Short routes: the row `shift` DS above the baseline."""
    import numpy as np
    from test_report_paired import BASE_RC, WOBBLE, _write

    row, base = tmp_path / "cogtf__town05_short.json", tmp_path / "transfuser__town05_short.json"
    _write(row, BASE_RC + shift + WOBBLE)
    _write(base, np.asarray(BASE_RC))
    return row, base


def test_compare_two_results_files_prints_the_estimate_ci_and_what_more_buys(tmp_path, capsys):
    row, base = _results_pair(tmp_path, 12.0)
    argv = ["compare", "--row", "cogtf", "--row-results", str(row), "--baseline-results", str(base)]
    assert cli.main(argv) == 0
    out = capsys.readouterr().out
    assert "cogtf − transfuser on Town05 Short, paired over 10 routes" in out
    ds = next(line for line in out.splitlines() if line.strip().startswith("Δ DS"))
    assert "+12.00 [" in ds and "separated from 0" in ds and "not separated" not in ds
    assert "what more would buy" in out and "all 32 routes" in out and "3 training seeds" in out
    assert cli.main(["compare", "--row", "cogtf", "--results", str(tmp_path)]) == 0  # the folder
    assert "+12.00 [" in capsys.readouterr().out


def test_compare_plans_the_cheapest_design_meeting_the_target(capsys):
    from cogtf_bench.report import significance as sig

    argv = ["compare", "--row", "cogtf", "--target", "30", "--seconds-per-route", "13",
            "--train-minutes", "10"]  # fmt: skip
    assert cli.main(argv) == 0
    out = capsys.readouterr().out
    design, mde = sig.choose_design(sig.DEFAULT_COMPONENTS, target=30.0, seconds_per_route=13.0,
                                    max_routes=32, workers=2, train_seconds=600.0)  # fmt: skip
    assert f"design for a detectable Δ DS ≤ 30: {design.text()}, detectable Δ DS {mde:.1f}" in out
    assert "routes: 0, " in out


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--row", "no_such_row", "--target", "30"], "unknown agent 'no_such_row'"),
        (["--row", "cogtf", "--route-set", "town99", "--target", "30"], "unknown route set"),
        (
            ["--row", "cogtf", "--row-results", "missing.json", "--baseline-results", "b.json"],
            "missing.json does not exist",
        ),  # fmt: skip
        (["--row", "aim", "--results", "RESULTS"], "no results of row 'aim'"),
        (["--row", "cogtf", "--target", "3"], "no design within"),
        (["--row", "cogtf"], "nothing to do"),
    ],
)
def test_compare_bad_input_is_one_line_and_exit_2(tmp_path, capsys, argv, message):
    _results_pair(tmp_path, 0.0)
    argv = [str(tmp_path) if a == "RESULTS" else a for a in argv]
    assert cli.main(["compare", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("cogtf-bench compare: ") and message in err and "\n" not in err


def test_compare_drives_the_planned_design_then_compares(tmp_path, capsys):
    # Two drivers without checkpoints on real SUMO: 6 Town01 tiny routes each (the smallest
    # design with a CI), chosen for a loose target, written as a results folder, compared.
    out = tmp_path / "drive"
    argv = ["compare", "--row", "pure_pursuit", "--baseline", "expert", "--route-set",
            "town01_tiny", "--target", "60", "--max-seeds", "1", "--max-reps", "1",
            "--workers", "1", "--drive", "--out", str(out)]  # fmt: skip
    assert cli.main(argv) == 0
    text = capsys.readouterr().out
    assert "driving 6 routes × 1 repetition(s) × 1 training seed(s)" in text
    assert "pure_pursuit − expert on town01_tiny, paired over 6 routes" in text
    for key in ("pure_pursuit", "expert"):
        assert (out / f"{key}__town01_tiny.json").is_file()
    assert cli.main(argv[:-2]) == 2  # --drive without --out
    assert "--drive needs --out" in capsys.readouterr().err
