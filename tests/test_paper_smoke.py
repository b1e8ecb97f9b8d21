"""The paper profile's code path end to end on the CPU: `cogtf-bench benchmark --profile
paper-smoke` runs every stage (towns, the paper collection's recording, the auxiliary networks
and image encoder, concurrent trainings of paper-size rows with the paper's training options,
evaluation on one truncated route per set, the report) in a temporary working directory."""

from __future__ import annotations

import json

import pytest
import torch

from cogtf_bench.cli import main
from cogtf_bench.training.loop import FINISHED, RESUME_ONLY_KEYS


@pytest.mark.slow
def test_paper_smoke_runs_every_stage(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["benchmark", "--profile", "paper-smoke"]) == 0
    out = capsys.readouterr().out
    assert "disk estimate:" in out and "2 trainings at once" in out
    assert all(f"== [{n}/6]" in out for n in range(1, 7))
    data, runs, results = (tmp_path / d / "paper-smoke" for d in ("data", "runs", "results"))
    manifest = json.loads((data / "manifest.json").read_text())
    assert len(manifest["runs"]) == 3
    for kind in ("ss/ss_net.pt", "tl/tl_net.pt", "image_encoder/image_encoder.pt"):
        assert (runs / "aux" / kind).is_file(), kind
    for row in ("cilrs", "aim", "cogtf"):
        best = torch.load(runs / row / "best.pt", map_location="cpu", weights_only=False)
        assert best["model_config"]["image_size"] == 256  # paper size
        assert not set(RESUME_ONLY_KEYS) & set(best)  # slim_best
        assert not (runs / row / "last.pt").exists() and (runs / row / FINISHED).is_file()
    for name in ("expert", "cilrs", "aim", "cogtf"):
        for route_set in ("town05_short", "town05_long"):
            record = json.loads((results / f"{name}__{route_set}.json").read_text())
            assert record["_checkpoint"]["progress"][0] == 1, (name, route_set)
    assert (results / "cogtf__highway_intersection.json").is_file()
    assert (results / "report" / "report.md").is_file()
