"""`cogtf-bench train --nproc 2` (torchrun, gloo on the CPU) against one process at the same
global batch, on a tiny real collection; and the TensorBoard event files of a training run."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from cogtf_bench.data.collection import CollectionProfile, RouteSetSelection, collect
from cogtf_bench.models.registry import build_model, load_model_config
from cogtf_bench.training import train
from cogtf_bench.training.checkpoint import seed_everything

REPO = Path(__file__).resolve().parents[1]
PROFILE = CollectionProfile(
    route_sets=[
        RouteSetSelection(town="Town01", route_set="town01_tiny", routes=2),
        RouteSetSelection(town="Town05", route_set="town05_short", routes=1, split="val"),
    ],
    weathers=["ClearNoon"],
    traffic={"vehicles": 10, "pedestrians": 5},
)
# Three Adam steps of AIM (quick size); every validation frame (max_val_batches 0).
TRAINING = """
quick:
  model: {epochs: 1, batch_size: 4, workers: 0, max_steps_per_epoch: 3, max_val_batches: 0,
          log_every: 1, threads: 1, lr: 1.0e-3}
"""


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    root = tmp_path_factory.mktemp("ddp")
    collect(PROFILE, root / "data", workers=1, log=lambda *_: None)
    (root / "training.yaml").write_text(TRAINING)
    return root


@pytest.fixture(scope="module")
def one_process(setup):
    """One process at batch 4 (the global batch of 2 processes at batch 2)."""
    return train("aim", setup / "data", setup / "one", device="cpu", batch_size=4,
                 training_config=setup / "training.yaml", log=lambda *_: None)  # fmt: skip


def _state(path: Path) -> dict:
    return torch.load(path, map_location="cpu", weights_only=False)


def _flat(state: dict[str, torch.Tensor]) -> torch.Tensor:
    return torch.cat([v.flatten().double() for v in state.values() if v.dtype.is_floating_point])


@pytest.mark.slow
def test_two_gloo_processes_train_what_one_process_trains(setup, one_process):
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    done = subprocess.run(
        [sys.executable, "-m", "cogtf_bench.cli", "train", "aim", "--nproc", "2", "--data",
         str(setup / "data"), "--out", str(setup / "two"), "--device", "cpu", "--batch-size", "2",
         "--training-config", str(setup / "training.yaml")],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.count("best checkpoint:") == 1  # rank 0 speaks, rank 1 does not
    one, two = _state(one_process.last), _state(setup / "two" / "last.pt")
    assert two["metadata"]["environment"]["world_size"] == 2
    assert two["global_step"] == one["global_step"] == 3
    # The same batches, normalised by the same global statistics: the training loss (the mean
    # over every rank's samples) agrees to float precision; plain per-rank BatchNorm is 1 % off.
    (h1,), (h2,) = one["history"], two["history"]
    assert h2["train_loss"] == pytest.approx(h1["train_loss"], rel=1e-4)
    # Adam's first steps are nearly sign(gradient): gradients that are ~0 flip with rounding, so
    # the weights agree to a fraction of the update, not to float precision.
    seed_everything(0)
    initial = _flat(build_model(load_model_config("aim", "quick")).state_dict())
    update = (_flat(one["model"]) - initial).norm()
    assert (_flat(two["model"]) - _flat(one["model"])).norm() < 0.5 * update
    assert two["val_loss"] == pytest.approx(one["val_loss"], rel=0.05)


@pytest.mark.slow
def test_tensorboard_event_files_hold_the_epoch_scalars(one_process):
    accumulator = pytest.importorskip(
        "tensorboard.backend.event_processing.event_accumulator", reason="the dev extra"
    )
    folder = Path(one_process.out_dir) / "tensorboard"
    assert list(folder.glob("events.out.tfevents.*"))
    events = accumulator.EventAccumulator(str(folder))
    events.Reload()
    tags = events.Tags()["scalars"]
    assert {"train/loss", "epoch/train_loss", "epoch/val_loss"} <= set(tags)
    (val,) = events.Scalars("epoch/val_loss")
    assert val.step == 3
    assert val.value == pytest.approx(one_process.history[0]["val_loss"], rel=1e-6)
    assert len(events.Scalars("train/loss")) == 3  # log_every 1: one point per step


@pytest.mark.slow
@pytest.mark.parametrize(
    "nproc, signum", [(1, signal.SIGTERM), (2, signal.SIGINT)], ids=["1-SIGTERM", "2-SIGINT"]
)
def test_an_interrupt_ends_training_keeping_the_last_epoch_and_the_rerun_resumes(
    setup, nproc, signum
):
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    out = setup / f"stopped-{nproc}"
    command = [sys.executable, "-m", "cogtf_bench.cli", "train", "aim", "--data", str(setup / "data"),
               "--out", str(out), "--device", "cpu", "--training-config", str(setup / "training.yaml"),
               "--nproc", str(nproc), "--batch-size", str(4 // nproc)]  # fmt: skip
    # SIGTERM to the command alone (`kill PID`); SIGINT to its process group (a terminal's Ctrl-C).
    process = subprocess.Popen([*command, "--epochs", "500"], cwd=REPO, env=env, text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True)  # fmt: skip
    seen = []
    for line in process.stdout:
        seen.append(line)
        if "epoch 2/500 done" in line:
            break
    if signum == signal.SIGINT:
        os.killpg(process.pid, signum)
    else:
        process.send_signal(signum)
    rest, _ = process.communicate(timeout=20)
    assert process.returncode == 128 + signum, "".join(seen) + rest
    assert "Traceback" not in rest, rest
    name = signal.Signals(signum).name
    (said,) = [line for line in rest.splitlines() if line.startswith(f"interrupted by {name}")]
    epochs = len(_state(out / "last.pt")["history"])
    assert f"kept {out / 'last.pt'} after {epochs} complete epoch(s)" in said and epochs >= 2
    assert not [p.name for p in out.iterdir() if ".tmp-" in p.name]  # nothing half-written
    again = subprocess.run([*command, "--epochs", str(epochs + 1)], cwd=REPO, env=env,
                           capture_output=True, text=True, timeout=180)  # fmt: skip
    assert again.returncode == 0, again.stdout + again.stderr
    assert f"resumed {out / 'last.pt'}: {epochs} epoch(s) done" in again.stdout
    assert len(_state(out / "last.pt")["history"]) == epochs + 1
