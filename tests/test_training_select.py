"""The training loop's best-checkpoint selection and reproducibility, on a tiny real model and
tensors (no simulator): best.pt follows Task.select, and two runs from one seed are identical."""

from __future__ import annotations

import pytest
import torch
import torch.nn as nn

from cogtf_bench.configuration import ConfigError
from cogtf_bench.training import TrainingConfig
from cogtf_bench.training.checkpoint import load_training_checkpoint, seed_everything
from cogtf_bench.training.loop import Task, fit

QUIET = {"log": lambda *_: None}
CONFIG = TrainingConfig(epochs=3, batch_size=4, workers=0, threads=1, lr=1e-2, log_every=1)


def _samples(n: int, seed: int) -> list[dict[str, torch.Tensor]]:
    g = torch.Generator().manual_seed(seed)
    rgb = torch.randint(0, 256, (n, 3, 8, 8), dtype=torch.uint8, generator=g)
    target = torch.randn(n, 2, generator=g)
    return [{"rgb": rgb[i], "target": target[i]} for i in range(n)]


class Net(nn.Module):
    def __init__(self) -> None:
        super().__init__()
        self.body = nn.Sequential(nn.Flatten(), nn.Linear(192, 16), nn.Dropout(0.2), nn.ReLU(),
                                  nn.Linear(16, 2))  # fmt: skip

    def forward(self, rgb: torch.Tensor) -> torch.Tensor:
        return self.body(rgb.float() / 255.0)


def _task(seed: int = 0, anti_aux: bool = False, select: str = "wp") -> Task:
    """A regression task whose ``loss`` = wp + an auxiliary term; with ``anti_aux`` the
    validation auxiliary term is -3 × wp, so the total loss ranks the epochs in the reverse order
    of the waypoint L1 whatever the training trajectory (the two criteria always disagree)."""
    seed_everything(seed)
    model = Net()

    def step(net, batch):
        pred = net(batch["rgb"])
        wp = (pred - batch["target"]).abs().mean()
        aux = torch.zeros(())
        if not net.training and anti_aux:
            aux = -3.0 * wp.detach()
        return {"pred": pred}, {"loss": wp + aux, "wp": wp, "aux": aux}

    return Task("toy", model, _samples(24, 1), _samples(8, 2), step, select=select)


def test_best_checkpoint_follows_the_waypoint_l1_not_the_total_loss(tmp_path):
    # The aux term makes the total validation loss rank the epochs against the waypoint L1:
    # best.pt must be the epoch of the lowest wp, not of the lowest total loss.
    task = _task(anti_aux=True)
    result = fit(task, CONFIG, tmp_path, device="cpu", seed=0, **QUIET)
    history = result.history
    wps = [row["val_wp"] for row in history]
    losses = [row["val_loss"] for row in history]
    assert losses.index(min(losses)) != wps.index(min(wps))  # the two criteria disagree
    best = load_training_checkpoint(tmp_path / "best.pt")
    assert best["selection"] == "wp" and result.selection == "wp"
    assert best["epoch"] == wps.index(min(wps)) + 1
    assert best["best_val_loss"] == min(wps)


def test_unknown_selection_term_fails_clearly(tmp_path):
    with pytest.raises(ConfigError, match="no validation term 'miou'"):
        fit(_task(select="miou"), CONFIG, tmp_path, device="cpu", **QUIET)


def test_two_trainings_from_one_seed_are_identical(tmp_path):
    a = fit(_task(seed=3), CONFIG, tmp_path / "a", device="cpu", seed=3, **QUIET)
    b = fit(_task(seed=3), CONFIG, tmp_path / "b", device="cpu", seed=3, **QUIET)
    c = fit(_task(seed=4), CONFIG, tmp_path / "c", device="cpu", seed=4, **QUIET)
    assert [r["val_loss"] for r in a.history] == [r["val_loss"] for r in b.history]
    state_a, state_b = a.model.state_dict(), b.model.state_dict()
    assert all(torch.equal(state_a[k], state_b[k]) for k in state_a)
    assert any(not torch.equal(state_a[k], c.model.state_dict()[k]) for k in state_a)
