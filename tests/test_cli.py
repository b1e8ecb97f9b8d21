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
        "collect",
        "models",
        "evaluate",
        "throughput",
        "gpu",
        "learning",
    ]
