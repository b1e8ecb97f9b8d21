"""`cogtf-bench bench gpu` on a machine without a GPU: the CPU fallback at quick size."""

from __future__ import annotations

import math

import pytest
import torch

from cogtf_bench.benchmarks.gpu_bench import PAPER_FRAMES, projection, run_gpu_bench


@pytest.mark.slow
def test_gpu_bench_falls_back_to_the_cpu_and_measures_everything():
    if torch.cuda.is_available():
        pytest.skip("a GPU is present: the fallback is not taken")
    result = run_gpu_bench(steps=1, iters=1, rows=["transfuser", "aim"], log=lambda *_: None)
    assert result.device.startswith("CPU") and result.profile == "quick"
    assert set(result.train_samples_per_s) == {"transfuser", "cogtf"}
    assert all(v > 0 for v in result.train_samples_per_s.values())
    assert set(result.fps) == {"transfuser", "aim"} and all(v > 0 for v in result.fps.values())
    assert result.ddp["ok"] and result.ddp["backend"] == "gloo" and result.ddp["world"] == 1
    assert math.isfinite(result.ddp["loss"])
    assert all(v > 0 for v in result.hours.values())
    lines = result.lines()
    assert any("torchrun DDP step: ok (gloo" in line for line in lines)


def test_projection_follows_the_rates():
    hours = projection({"transfuser": 100.0, "cogtf": 50.0}, {"transfuser": 100.0, "cogtf": 50.0},
                       seeds=1)  # fmt: skip
    # 125k frames × 30 epochs at 100 samples/s, then at 50 (twice the time)
    assert hours["training TransFuser"] == pytest.approx(PAPER_FRAMES * 30 / 100 / 3600)
    assert hours["training (all rows)"] == pytest.approx(3 * hours["training TransFuser"])
    assert projection({"transfuser": 200.0}, {"transfuser": 100.0})["training TransFuser"] == (
        pytest.approx(hours["training TransFuser"] / 2)
    )
