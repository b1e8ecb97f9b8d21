"""Bad input gets one clear line and exit code 2, before any route runs and with nothing written;
real bugs keep their traceback."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
import torch

from cogtf_bench import cli
from cogtf_bench.evaluation import runner
from cogtf_bench.leaderboard import scoring


def run_cli(capsys, *argv: str) -> tuple[int, str]:
    code = cli.main(list(argv))
    return code, capsys.readouterr().err


def one_line(err: str, *words: str) -> None:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("cogtf-bench evaluate: "), err
    for word in words:
        assert word in lines[0], err


def test_a_learned_agent_without_checkpoint_fails_before_any_route(tmp_path, capsys):
    out = tmp_path / "cogtf.json"
    code, err = run_cli(capsys, "evaluate", "--agent", "cogtf", "--out", str(out))
    assert code == 2
    one_line(err, "--checkpoint", "cogtf-bench train cogtf")
    assert not out.exists()


def write_checkpoint(path, model_config) -> bytes:
    buffer = io.BytesIO()
    torch.save({"model": {}, "model_config": model_config}, buffer)
    path.write_bytes(buffer.getvalue())
    return buffer.getvalue()


def test_missing_empty_truncated_and_foreign_checkpoints_are_refused(tmp_path, capsys):
    out = tmp_path / "cogtf.json"
    empty = tmp_path / "empty.pt"
    empty.write_bytes(b"")
    truncated = tmp_path / "truncated.pt"
    data = write_checkpoint(truncated, {"architecture": "transfuser", "ss_fusion": "early"})
    truncated.write_bytes(data[: len(data) // 2])
    aim = tmp_path / "aim.pt"
    write_checkpoint(aim, {"architecture": "aim"})
    transfuser = tmp_path / "transfuser.pt"
    write_checkpoint(transfuser, {"architecture": "transfuser", "ss_fusion": "none"})
    cases = {
        tmp_path / "missing.pt": "does not exist",
        empty: "is empty",
        truncated: "unreadable",
        aim: "architecture is 'aim'",
        transfuser: "ss_fusion is 'none', the row's is 'early'",
    }
    for checkpoint, words in cases.items():
        argv = ("evaluate", "--agent", "cogtf", "--checkpoint", str(checkpoint), "--out", str(out))
        code, err = run_cli(capsys, *argv)
        assert code == 2, (checkpoint, err)
        one_line(err, str(checkpoint), words)
        assert not out.exists()


def test_input_errors_print_one_line_and_debug_shows_the_traceback(tmp_path, capsys):
    out = str(tmp_path / "x.json")
    code, err = run_cli(capsys, "evaluate", "--agent", "no_such_agent", "--out", out)
    assert code == 2
    one_line(err, "unknown agent 'no_such_agent'", "available in agents/")
    code, err = run_cli(
        capsys, "evaluate", "--agent", "pure_pursuit", "--routes", "99", "--out", out
    )
    assert code == 2
    one_line(err, "['99']", "valid ids")
    code, err = run_cli(capsys, "evaluate", "--config", "{bad", "--out", out)
    assert code == 2
    one_line(err, "--config is not valid JSON")
    from cogtf_bench.configuration import ConfigError

    with pytest.raises(ConfigError, match="no_such_agent"):
        cli.main(["--debug", "evaluate", "--agent", "no_such_agent", "--out", out])


def test_a_library_value_error_is_a_bug_not_an_input_error():
    with pytest.raises(ValueError) as caught:
        np.zeros(3).reshape(2)
    assert not cli._is_input_error(caught.value)
    with pytest.raises(ValueError) as caught:
        runner.plan_evaluation(
            runner.load_agent_spec("pure_pursuit"), "CogTF-Town05Short-v0", "town05_short",
            1, 0, "ClearNoon", None, "quick", routes=["nope"],
        )  # fmt: skip
    assert cli._is_input_error(caught.value)


def existing(path, agent: str, route_set: str) -> str:
    record = scoring.route_record("0", 0, "Completed", {}, 100.0, 100.0, 10.0, 1.0)
    record.update(agent=agent, route_set=route_set, repetition=0)
    scoring.save_results(path, scoring.build_results([record], total=32))
    return path.read_text()


def test_an_existing_results_file_that_cannot_be_resumed_is_refused_untouched(tmp_path):
    log = lambda *_: None  # noqa: E731
    empty = tmp_path / "empty.json"
    empty.write_text("")
    with pytest.raises(scoring.ResultsError, match="is empty; pass another --out"):
        runner.evaluate("pure_pursuit", empty, log=log)
    assert empty.read_text() == ""
    other_agent = tmp_path / "other.json"
    text = existing(other_agent, "Expert (privileged autopilot)", "town05_short")
    with pytest.raises(scoring.ResultsError, match="holds runs of 'Expert"):
        runner.evaluate("pure_pursuit", other_agent, log=log)
    assert other_agent.read_text() == text
    other_set = tmp_path / "other_set.json"
    spec = runner.load_agent_spec("pure_pursuit")
    text = existing(other_set, spec.name, "town05_long")
    with pytest.raises(scoring.ResultsError, match="on 'town05_long'"):
        runner.evaluate("pure_pursuit", other_set, log=log)
    assert other_set.read_text() == text
    # A run outside this plan (route 0 when only route 1 is asked for).
    subset = tmp_path / "subset.json"
    text = existing(subset, spec.name, "town05_short")
    with pytest.raises(scoring.ResultsError, match="route 0 repetition 0"):
        runner.evaluate("pure_pursuit", subset, routes=["1"], log=log)
    assert json.loads(subset.read_text()) == json.loads(text)


def test_a_checkpoint_of_the_row_itself_passes_the_check(tmp_path):
    # model_config as the trainer writes it (to_mapping of the row's config at its profile).
    from cogtf_bench.configuration import ConfigError, to_mapping
    from cogtf_bench.models.registry import load_model_config

    for row, other in (("cogtf", "transfuser"), ("aim", "cilrs"), ("transfuser", "cogtf")):
        path = tmp_path / f"{row}.pt"
        write_checkpoint(path, to_mapping(load_model_config(row, "quick")))
        runner.check_checkpoint(runner.load_agent_spec(row), str(path))
        with pytest.raises(ConfigError, match=f"is not a {other} checkpoint"):
            runner.check_checkpoint(runner.load_agent_spec(other), str(path))
