"""Training end to end on a tiny real collection (SUMO, the expert, every sensor): checkpoints and
logs, round trip, exact resume, frozen auxiliary networks, train-aux metrics, failure messages,
and a trained checkpoint driving through the ModelAgent. Quick sizes, a few steps each."""

from __future__ import annotations

import csv
import dataclasses
import json
from dataclasses import replace

import numpy as np
import pytest
import torch

from cogtf_bench.configuration import ConfigError
from cogtf_bench.data.dataset import DrivingDataset, collate
from cogtf_bench.data.format import DatasetError
from cogtf_bench.evaluation.model_agent import ModelAgent, load_checkpoint
from cogtf_bench.models.registry import build_model, model_config_from_mapping
from cogtf_bench.training import TrainingConfig, load_training_config, train, train_aux
from cogtf_bench.training.trainer import model_inputs

# A few optimiser steps per epoch, one validation batch: enough to exercise every code path.
TINY = TrainingConfig(
    epochs=1, batch_size=4, workers=0, max_steps_per_epoch=2, max_val_batches=2, log_every=1
)
QUIET = {"log": lambda *_: None}


@pytest.fixture(autouse=True, scope="module")
def one_thread():
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


@pytest.fixture(scope="module")
def data_root(tiny_data):
    return tiny_data  # collected once per session (conftest.py), shared with the collection tests


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    return tmp_path_factory.mktemp("runs")


@pytest.fixture(scope="module")
def transfuser_run(data_root, runs):
    config = replace(TINY, epochs=2)
    return train("transfuser", data_root, runs / "transfuser", device="cpu",
                 training_config=config, **QUIET)  # fmt: skip


@pytest.fixture(scope="module")
def ss_aux(data_root, runs):
    out = runs / "aux" / "ss"
    train_aux("ss", data_root, out, device="cpu", training_config=replace(TINY, image_size=128),
              **QUIET)  # fmt: skip
    return out


def _state(path):
    return torch.load(path, map_location="cpu", weights_only=False)


def test_training_writes_checkpoints_and_log(transfuser_run):
    out = transfuser_run.out_dir
    assert (out / "last.pt").is_file() and (out / "best.pt").is_file()
    rows = list(csv.DictReader((out / "metrics.csv").read_text().splitlines()))
    assert [int(r["epoch"]) for r in rows] == [1, 2]
    assert {"train_loss", "val_loss", "val_wp", "lr", "samples_per_second"} <= set(rows[0])
    assert "val_tl_accuracy" not in rows[0]  # no TL head, no TL head accuracy
    assert all(np.isfinite(float(r["val_loss"])) for r in rows)
    ckpt = _state(out / "last.pt")
    for key in ("model", "optimizer", "scheduler", "scaler", "epoch", "global_step", "rng",
                "model_config", "profile", "agent", "metadata", "training_config"):  # fmt: skip
        assert key in ckpt, key
    assert ckpt["epoch"] == 2 and ckpt["global_step"] == 4
    assert set(ckpt["rng"]) == {"python", "numpy", "torch", "cuda"}
    meta = ckpt["metadata"]
    assert meta["weights"]["image_encoder"].startswith("random init")
    assert meta["data"]["train_frames"] > 0 and len(meta["data"]["manifest_sha256"]) == 64
    assert meta["environment"]["torch"] == torch.__version__
    best = _state(out / "best.pt")
    assert best["selection"] == "wp"  # the waypoint L1 picks best.pt (TransFuser: = the loss)
    assert best["best_val_loss"] == min(float(r["val_wp"]) for r in rows)


def test_aux_head_rows_pick_best_by_the_waypoint_l1(data_root, tmp_path):
    result = train("aux_head_tl", data_root, tmp_path / "run", device="cpu",
                   training_config=replace(TINY, epochs=2), **QUIET)  # fmt: skip
    best = _state(result.best)
    wps = [row["val_wp"] for row in result.history]
    assert best["selection"] == "wp" and "val_tl" in result.history[0]
    assert best["best_val_loss"] == min(wps) and best["epoch"] == wps.index(min(wps)) + 1
    # The TL head's stop/proceed accuracy is a validation metric, the study's tl_head.json row.
    from cogtf_bench.training.trainer import tl_head_accuracies

    accuracy = best["metadata"]["val"]["tl_accuracy"]
    assert 0.0 <= accuracy <= 1.0 and best["metadata"]["val"]["tl_frames"] == 8  # 2 val batches
    assert "val_tl_accuracy" in result.history[0]
    assert tl_head_accuracies({("aux_head_tl", 0): result.best}) == {
        "kind": "tl_head",
        "rows": {"aux_head_tl": {"seeds": {"0": accuracy}, "frames": 8}},
    }


def test_checkpoint_round_trip_gives_the_same_outputs(transfuser_run, data_root):
    ckpt = load_checkpoint(transfuser_run.last)
    model = build_model(model_config_from_mapping(ckpt["model_config"]))
    model.load_state_dict(ckpt["model"])
    model.eval()
    trained = transfuser_run.model.eval()
    dataset = DrivingDataset(data_root, "val", 128, 128, with_semantic=False)
    batch = collate([dataset[0], dataset[1]])
    with torch.no_grad():
        a = model(**model_inputs("transfuser", batch))
        b = trained(**model_inputs("transfuser", batch))
    assert torch.equal(a["waypoints"], b["waypoints"])


@pytest.mark.slow
def test_resume_takes_exactly_the_uninterrupted_steps(data_root, tmp_path):
    # Uninterrupted: 2 epochs. Interrupted: 1 epoch, then resumed to 2 from last.pt.
    # TransFuser has dropout, so the RNG restore matters as much as the data order.
    config = replace(TINY, epochs=2)
    train("transfuser", data_root, tmp_path / "a", device="cpu", training_config=config, **QUIET)
    train("transfuser", data_root, tmp_path / "b", device="cpu", training_config=config,
          epochs=1, **QUIET)  # fmt: skip
    resumed = train("transfuser", data_root, tmp_path / "b", device="cpu",
                    training_config=config, **QUIET)  # fmt: skip
    assert resumed.global_step == 4
    a, b = _state(tmp_path / "a" / "last.pt"), _state(tmp_path / "b" / "last.pt")
    assert a["global_step"] == b["global_step"] == 4
    for key, value in a["model"].items():
        assert torch.equal(value, b["model"][key]), key
    for key, value in a["optimizer"]["state"].items():
        assert torch.equal(value["exp_avg"], b["optimizer"]["state"][key]["exp_avg"])
    assert torch.equal(a["rng"]["torch"], b["rng"]["torch"])
    assert [r["val_loss"] for r in a["history"]] == [r["val_loss"] for r in b["history"]]


def test_resume_refuses_a_different_run(transfuser_run, data_root):
    with pytest.raises(ConfigError, match="different run"):
        train("aim", data_root, transfuser_run.out_dir, device="cpu", training_config=TINY,
              **QUIET)  # fmt: skip


def test_ss_fusion_trains_with_the_frozen_aux_network(data_root, runs, ss_aux):
    # The winner (early SS fusion + TL head) with the SS network train-aux just made.
    result = train("cogtf", data_root, runs / "cogtf", device="cpu", training_config=TINY,
                   aux_dir=runs / "aux", **QUIET)  # fmt: skip
    saved = torch.load(ss_aux / "ss_net.pt", weights_only=True)["state_dict"]
    ckpt = _state(result.last)
    for key, value in saved.items():
        assert torch.equal(ckpt["model"][f"ss_net.net.{key}"], value), key
    assert ckpt["metadata"]["auxiliary_networks"]["ss"]["path"].endswith("ss_net.pt")
    model = result.model
    model.train()
    assert all(not m.training for m in model.ss_net.net.modules())
    assert all(not p.requires_grad and p.grad is None for p in model.ss_net.parameters())
    # One more step by hand: gradients reach the trainable parameters, never the frozen ones.
    dataset = DrivingDataset(data_root, "train", 128, 128, with_semantic=False)
    batch = collate([dataset[i] for i in range(4)])
    before = {k: v.clone() for k, v in model.ss_net.state_dict().items()}
    optimizer = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], 1e-3)
    loss = model.loss(model(**model_inputs("transfuser", batch)), batch)["loss"]
    loss.backward()
    optimizer.step()
    assert all(p.grad is None for p in model.ss_net.parameters())
    assert all(p.grad is not None for p in model.image_encoder.parameters())
    for key, value in model.ss_net.state_dict().items():
        assert torch.equal(value, before[key]), key


def test_train_aux_reports_miou_and_map(data_root, runs, ss_aux):
    ss = json.loads((ss_aux / "metrics.json").read_text())
    assert 0.0 <= ss["miou"] <= 1.0 and ss["fps"] > 0
    assert len(ss["per_class_iou"]) == 19
    assert all(v is None or 0.0 <= v <= 1.0 for v in ss["per_class_iou"].values())
    assert _state(ss_aux / "best.pt")["metadata"]["metrics"]["miou"] == ss["miou"]

    out = runs / "aux" / "tl"
    train_aux("tl", data_root, out, device="cpu", training_config=replace(TINY, image_size=128),
              **QUIET)  # fmt: skip
    tl = json.loads((out / "metrics.json").read_text())
    assert tl["gt_boxes"] > 0  # the Town05 route passes signals
    assert 0.0 <= tl["map50"] <= 1.0 and tl["fps"] > 0
    assert set(tl["per_class_ap50"]) == {"red", "yellow", "green"}
    # The state probe counts the val frames (2 batches of 4) whose governing head is in view.
    val = DrivingDataset(data_root, "val", image_size=128, with_lidar=False, with_tl_boxes=True)
    in_view = sum(int(val[i]["tl_view_state"]) >= 0 for i in range(8))
    assert tl["state_frames"] == in_view
    assert (tl["state_accuracy"] is None) == (in_view == 0)
    assert (out / "tl_net.pt").is_file()


def test_missing_aux_checkpoint_names_the_command(data_root, tmp_path):
    with pytest.raises(
        FileNotFoundError, match=r"tl_net\.pt does not exist.*cogtf-bench train-aux tl"
    ):
        train("early_fusion_tl", data_root, tmp_path / "run", device="cpu", training_config=TINY,
              aux_dir=tmp_path / "aux", **QUIET)  # fmt: skip


def test_bad_data_root_names_the_fix(tmp_path):
    with pytest.raises(DatasetError, match="cogtf-bench collect"):
        train("transfuser", tmp_path / "nothing", tmp_path / "run", device="cpu",
              training_config=TINY, **QUIET)  # fmt: skip


def test_training_config_errors_name_the_key(tmp_path):
    bad = tmp_path / "training.yaml"
    bad.write_text("quick:\n  model: {epochs: 1, learning_rate: 0.1}\n")
    with pytest.raises(ConfigError, match="learning_rate"):
        load_training_config("quick", "model", bad)
    with pytest.raises(ConfigError, match="batch_size"):
        load_training_config("quick", "model", batch_size=0)
    assert load_training_config("paper").batch_size == 10
    assert load_training_config("paper").lr == 1e-4
    if not torch.cuda.is_available():
        with pytest.raises(ConfigError, match="--device cpu"):
            train("transfuser", tmp_path, tmp_path / "run", device="cuda", training_config=TINY)


def _scene(rng, obstacle: bool) -> np.ndarray:
    """A 256 x 256 camera frame: grey road under a sky with noise; with ``obstacle`` a red box
    (a car's back) of random size on the road ahead."""
    rgb = np.empty((256, 256, 3), np.uint8)
    rgb[:128] = (150, 180, 220)
    rgb[128:] = (90, 90, 90)
    rgb = np.clip(rgb + rng.normal(0, 12, rgb.shape), 0, 255).astype(np.uint8)
    if obstacle:
        half = int(rng.integers(28, 56))
        cx, cy = 128 + int(rng.integers(-20, 21)), 150 + int(rng.integers(-10, 11))
        rgb[cy - half : cy + half // 2, cx - half : cx + half] = (200, 30, 30)
    return rgb


GO = np.array([[2.0, 0.0], [4.0, 0.0], [6.0, 0.0], [8.0, 0.0]], np.float32)  # 4 m/s ahead
STOP = np.zeros((4, 2), np.float32)  # standing where it is


def _stop_or_go_checkpoint(path, steps=150):
    """A tiny AIM trained by its own loss on constructed frames: a red box ahead -> standing
    waypoints, a clear road -> 4 m/s straight on; written as a trainer checkpoint."""
    import cv2

    from cogtf_bench.models.aim import AIMConfig

    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    config = AIMConfig(image_size=64, image_backbone="resnet18", width_mult=0.25, gru_hidden=32)
    model = build_model(config)
    optimiser = torch.optim.Adam(model.parameters(), lr=2e-3)
    for _ in range(steps):
        blocked = rng.random(16) < 0.5
        frames = [
            cv2.resize(_scene(rng, b), (64, 64), interpolation=cv2.INTER_AREA) for b in blocked
        ]
        image = torch.from_numpy(np.stack(frames).transpose(0, 3, 1, 2).copy()).float()
        target_point = torch.tensor([[20.0, 0.0]]).repeat(16, 1) + torch.randn(16, 2)
        waypoints = torch.from_numpy(np.stack([STOP if b else GO for b in blocked]))
        loss = model.loss(model(image=image, target_point=target_point), {"waypoints": waypoints})
        optimiser.zero_grad()
        loss["loss"].backward()
        optimiser.step()
    torch.save({"model": model.state_dict(), "model_config": dataclasses.asdict(config)}, path)
    return path


def _drive(agent, rng, obstacle: bool, speed: float, steps: int = 40):
    """Closed loop on the ego's kinematic bicycle: the agent's controls over ``steps`` steps of
    0.05 s from ``speed`` m/s, the frame showing (or not) the obstacle; (metres, final speed)."""
    from cogtf_bench.world.ego import EgoState, KinematicBicycle

    bicycle, ego = KinematicBicycle(), EgoState(0.0, 0.0, 0.0)
    ego.speed = speed
    agent.setup(None)
    controls = []
    for _ in range(steps):
        observation = {"rgb": _scene(rng, obstacle), "speed": np.array([ego.speed], np.float32),
                       "target_point": np.array([20.0, 0.0], np.float32), "command": 3}  # fmt: skip
        controls.append(agent.run_step(observation))
        bicycle.step(ego, *controls[-1], 0.05)
    return ego.x, ego.speed, np.array(controls)


def test_a_checkpoint_trained_to_stop_for_an_obstacle_brakes_and_on_a_clear_road_drives(tmp_path):
    path = _stop_or_go_checkpoint(tmp_path / "stop_or_go.pt")
    agent = ModelAgent(checkpoint=path)
    rng = np.random.default_rng(1)  # frames the model was not trained on
    # A red box ahead at 5 m/s: it brakes from the first step and comes to a standstill.
    metres, speed, controls = _drive(agent, rng, obstacle=True, speed=5.0)
    assert controls[0][2] == 1.0 and controls[0][1] == 0.0
    assert speed < 0.5 and metres < 5.0
    # The clear road from a standstill: throttle, no brake, and it drives off at about 4 m/s.
    metres, speed, controls = _drive(agent, rng, obstacle=False, speed=0.0)
    assert controls[0][1] > 0.0 and controls[0][2] == 0.0
    assert 2.0 < speed < 6.0 and metres > 2.0
    # The checkpoint alone determines the action: a second agent loaded from it acts the same.
    observation = {"rgb": _scene(rng, True), "speed": np.array([3.0], np.float32),
                   "target_point": np.array([20.0, 0.0], np.float32), "command": 3}  # fmt: skip
    again = ModelAgent(checkpoint=path)
    agent.setup(None)
    np.testing.assert_array_equal(again.run_step(observation), agent.run_step(observation))


@pytest.mark.slow
@pytest.mark.parametrize("run", ["cogtf", "cilrs"])
def test_model_agent_loads_a_trained_checkpoint_of_each_architecture(run, runs, data_root, ss_aux):
    # Loading only (the fused auxiliary networks, CILRS's direct control): what a checkpoint
    # makes the agent do is the stop-or-go test's above.
    path = runs / run / "last.pt"
    if not path.is_file():  # cogtf comes from the fusion test
        train(run, data_root, runs / run, device="cpu", training_config=TINY,
              aux_dir=runs / "aux", **QUIET)  # fmt: skip
    agent = ModelAgent(checkpoint=path)
    rng = np.random.default_rng(0)
    observation = {
        "rgb": rng.integers(0, 256, (256, 256, 3), dtype=np.uint8),
        "lidar": rng.random((2, 256, 256), dtype=np.float32),
        "speed": np.array([3.0], dtype=np.float32),
        "target_point": np.array([12.0, -1.5], dtype=np.float32),
        "command": 3,
    }
    action = agent.run_step(observation)
    assert action.shape == (3,)
    assert -1 <= action[0] <= 1 and 0 <= action[1] <= 1 and 0 <= action[2] <= 1
    np.testing.assert_array_equal(ModelAgent(checkpoint=path).run_step(observation), action)


def test_in_memory_dataset_gives_the_same_samples(data_root):
    from cogtf_bench.data.dataset import InMemoryDataset

    disk = DrivingDataset(data_root, "train", 128, 128, with_semantic=True, with_tl_boxes=True)
    memory = InMemoryDataset(disk)
    assert len(memory) == len(disk)
    assert (
        memory.fixed["rgb"].dtype == torch.uint8 and memory.fixed["semantics"].dtype == torch.uint8
    )
    for i in (0, len(disk) // 2, len(disk) - 1):
        a, b = disk[i], memory[i]
        assert set(a) == set(b)
        for key, value in a.items():
            assert value.dtype == b[key].dtype and torch.equal(value, b[key]), key
    with pytest.raises(DatasetError, match="in_memory: false"):
        InMemoryDataset(disk, max_bytes=1000)


def test_training_from_memory_matches_training_from_disk(data_root, tmp_path):
    # The in-memory path changes speed, not the run: same seed, same weights.
    runs = [train("transfuser", data_root, tmp_path / str(flag), device="cpu",
                  training_config=replace(TINY, in_memory=flag), **QUIET) for flag in (False, True)]  # fmt: skip
    a, b = (r.model.state_dict() for r in runs)
    assert all(torch.equal(a[k], b[k]) for k in a)


def test_throughput_bench_runs_every_candidate(data_root):
    from cogtf_bench.benchmarks.throughput_bench import (
        candidates,
        report_lines,
        run_train_throughput,
    )

    rows, cache_s = run_train_throughput(data_root, samples=8, rounds=1, threads=1,
                                         log=lambda *_: None)  # fmt: skip
    names = [r.candidate.name for r in rows]
    assert names == ["baseline", "memory", "batch64", "channels_last", "bf16"]
    assert all(r.rate > 0 and len(r.rates) == 1 for r in rows) and cache_s > 0
    lines = report_lines(rows)
    assert lines[0].split()[0] == "baseline" and "×" in lines[1]
    # torch.compile is measured on the float32 step the profiles train, not on bf16's.
    compiled = candidates(with_compile=True)[-1]
    assert (compiled.name, compiled.channels_last, compiled.bf16) == ("compile", True, False)


def random_observations(seed: int):
    """A function of the speed giving a random camera/LiDAR observation (a 256 px frame)."""
    rng = np.random.default_rng(seed)

    def observation(speed):
        return {"rgb": rng.integers(0, 256, (256, 256, 3), dtype=np.uint8),
                "lidar": rng.random((2, 256, 256), dtype=np.float32),
                "speed": np.array([speed], dtype=np.float32),
                "target_point": np.array([12.0, -1.5], dtype=np.float32), "command": 3}  # fmt: skip

    return observation


def test_model_agent_repeats_its_control_between_network_steps_when_asked(runs, transfuser_run):
    observation = random_observations(1)

    every2 = ModelAgent(checkpoint=transfuser_run.last, inference_every=2, pid_every_step=False)
    every2.setup(None)
    first = every2.run_step(observation(3.0))
    calls = []
    every2._act = lambda obs: calls.append(obs) or np.zeros(3)
    assert np.array_equal(every2.run_step(observation(5.0)), first) and not calls
    every2.run_step(observation(5.0))
    assert len(calls) == 1  # step 3: the network again
    with pytest.raises(ConfigError, match="inference_every"):
        ModelAgent(checkpoint=transfuser_run.last, inference_every=0)
    bf16 = ModelAgent(checkpoint=transfuser_run.last, bf16=True, optimize=False)
    action = bf16.run_step(observation(3.0))
    assert action.shape == (3,) and np.all(np.isfinite(action))


def test_model_agent_creeps_after_standing_still_and_not_with_the_rule_off(transfuser_run):
    from cogtf_bench.control.creep import CreepConfig, CreepRule

    observation = {"rgb": np.zeros((256, 256, 3), dtype=np.uint8),
                   "lidar": np.zeros((2, 256, 256), dtype=np.float32),  # nothing ahead
                   "speed": np.array([0.0], dtype=np.float32),
                   "target_point": np.array([12.0, 0.0], dtype=np.float32), "command": 3}  # fmt: skip
    on, off = (
        ModelAgent(checkpoint=transfuser_run.last, optimize=False, creep=c) for c in (True, False)
    )
    on.creep = CreepRule(CreepConfig(stuck_steps=6))  # the released 1100 steps, shortened
    for agent in (on, off):
        agent.setup(None)
        agent._act = lambda obs: np.array([0.0, 0.0, 1.0])  # a model that never starts
    actions = [on.run_step(observation) for _ in range(8)]
    assert [a[1] for a in actions] == [0.0] * 6 + [0.4, 0.4] and on.creeps == 1
    assert all(off.run_step(observation)[1] == 0.0 for _ in range(8)) and off.creeps == 0
    on.setup(None)
    assert on.creeps == 0


@pytest.mark.slow
def test_learning_curve_checkpoints_evaluates_and_plots(data_root, tmp_path):
    from cogtf_bench.benchmarks.learning_curve import run_learning_curve

    # Episodes cut short by the route timeout (0.005 s/m + 1 s) and an empty town: this tests the
    # bookkeeping, not the driving.
    env = {"criteria": {"seconds_per_metre": 0.005, "timeout_offset_s": 1.0},
           "traffic": {"vehicles": 0, "pedestrians": 0}, "scenarios": False}  # fmt: skip
    routes = {"town05_short": ["0"], "town05_long": ["0"]}
    kwargs = dict(chunk_samples=8, routes=routes, workers=1, env_overrides=env,
                  overrides={"batch_size": 4, "max_val_batches": 1, "threads": 1}, log=lambda *_: None)  # fmt: skip
    rows = run_learning_curve(data_root, tmp_path / "curve", [8, 16], plot=tmp_path / "c.png",
                              **kwargs)  # fmt: skip
    assert [r["samples"] for r in rows] == [8, 16]
    assert 0 < rows[0]["train_minutes"] < rows[1]["train_minutes"]
    for row in rows:
        assert _state(row["checkpoint"])["global_step"] == row["samples"] // 4
        assert all(0 <= row[k] <= 100 for k in ("short_ds", "short_rc", "long_ds", "long_rc"))
        assert row["val_wp"] > 0 and row["short_red_per_km"] >= 0
        assert row["short_completed"] in (0, 1) and row["long_creeps"] >= 0
    table = list(csv.DictReader((tmp_path / "curve" / "learning_curve.csv").open()))
    assert [int(r["samples"]) for r in table] == [8, 16]
    assert (tmp_path / "c.png").read_bytes()[:4] == b"\x89PNG"
    stamp = (tmp_path / "curve" / "checkpoints" / "16.pt").stat().st_mtime_ns
    again = run_learning_curve(data_root, tmp_path / "curve", [8, 16], **kwargs)  # resumes
    assert [r["short_ds"] for r in again] == [r["short_ds"] for r in rows]
    assert (tmp_path / "curve" / "checkpoints" / "16.pt").stat().st_mtime_ns == stamp
    with pytest.raises(ConfigError, match="multiple of the chunk"):
        run_learning_curve(data_root, tmp_path / "bad", [10], **kwargs)


def test_pretrained_encoder_initialises_a_trained_row(data_root, tmp_path, capsys):
    from cogtf_bench.training.pretrain import pretrain_image_encoder

    path, result = pretrain_image_encoder(data_root, tmp_path / "enc", training_config=replace(
        TINY, in_memory=True, lr=1e-3), device="cpu", **QUIET)  # fmt: skip
    saved = torch.load(path, weights_only=True)
    assert np.isfinite(saved["val_loss"]) and saved["encoder"]["image_size"] == 128
    assert any(k.startswith("layer4.") for k in saved["state_dict"])  # torchvision key names
    run = train("aim", data_root, tmp_path / "aim", device="cpu", training_config=TINY,
                image_init=path, **QUIET)  # fmt: skip
    described = _state(run.last)["metadata"]["weights"]["image_encoder"]
    assert (
        described.startswith("pre-trained on collected semantic labels") and str(path) in described
    )
    # The command line passes it on, and a missing file is one line and exit 2 before training.
    from cogtf_bench import cli

    config = tmp_path / "tiny.yaml"
    config.write_text("quick:\n  model: {epochs: 1, batch_size: 4, max_steps_per_epoch: 2, "
                      "max_val_batches: 2}\n")  # fmt: skip
    argv = ["train", "aim", "--data", str(data_root), "--device", "cpu", "--training-config",
            str(config)]  # fmt: skip
    assert cli.main([*argv, "--out", str(tmp_path / "cli"), "--image-init", str(path)]) == 0
    assert str(path) in _state(tmp_path / "cli" / "last.pt")["metadata"]["weights"]["image_encoder"]
    missing = tmp_path / "no_encoder.pt"
    capsys.readouterr()
    assert cli.main([*argv, "--out", str(tmp_path / "bad"), "--image-init", str(missing)]) == 2
    error = capsys.readouterr().err
    assert f"pre-trained image encoder file {missing} does not exist" in error, error
    assert "ImageNet" not in error, error
    assert not (tmp_path / "bad" / "last.pt").exists()


def test_decoded_dataset_is_kept_and_reused_until_the_collection_changes(data_root, tmp_path):
    import shutil

    from cogtf_bench.data.dataset import DECODED_DIR, decoded_dataset

    root = tmp_path / "data"
    # Without the cache other tests' in-memory trainings may have left in the shared data.
    shutil.copytree(data_root, root, ignore=shutil.ignore_patterns(DECODED_DIR))
    disk = DrivingDataset(root, "train", 128, 128, with_semantic=True, with_tl_boxes=True)
    first = decoded_dataset(disk, log=lambda *a: None)
    files = list((root / DECODED_DIR).glob("*.pt"))
    assert len(files) == 1 and not list((root / DECODED_DIR).glob("*.tmp-*"))
    stamp = files[0].stat().st_mtime_ns
    again = decoded_dataset(disk, log=lambda *a: None)  # loaded from the file, not decoded
    assert files[0].stat().st_mtime_ns == stamp
    for i in (0, len(disk) - 1):
        a, b = first[i], again[i]
        assert set(a) == set(b) and all(torch.equal(a[k], b[k]) for k in a)
    # Other decoding options are another file; so is a changed collection (manifest).
    decoded_dataset(DrivingDataset(root, "train", 64, 64, with_semantic=False), log=lambda *a: None)
    assert len(list((root / DECODED_DIR).glob("*.pt"))) == 2
    manifest = root / "manifest.json"
    manifest.write_text(manifest.read_text() + "\n")
    assert DrivingDataset(root, "train", 128, 128, with_semantic=True,
                          with_tl_boxes=True).decode_key() != disk.decode_key()  # fmt: skip
    # A damaged file is decoded anew and replaced.
    files[0].write_bytes(b"not a torch file")
    messages = []
    repaired = decoded_dataset(disk, log=messages.append)
    assert messages and torch.equal(repaired[0]["rgb"], first[0]["rgb"])


def test_idle_frames_are_thinned_and_moving_ones_all_kept(data_root):
    from cogtf_bench.data.dataset import HORIZON, _kept_frames

    # 3 moving frames, 12 standing (at a light), then moving again: the frames whose own speed
    # and every horizon frame's are below 0.1 m/s are idle (indices 3..10 here).
    speeds = [5.0, 4.0, 2.0] + [0.0] * 12 + [1.0, 3.0, 5.0, 6.0, 6.0]
    records = [{"speed": v} for v in speeds]
    every = list(range(len(records) - HORIZON))
    assert _kept_frames(records, 1) == every
    idle = [i for i in every if all(v < 0.1 for v in speeds[i : i + HORIZON + 1])]
    assert idle == list(range(3, 11))
    kept = _kept_frames(records, 4)
    assert [i for i in kept if i in idle] == [3, 7]  # one in four idle frames
    assert [i for i in kept if i not in idle] == [i for i in every if i not in idle]
    # The frames about to start moving again (11..14: the horizon sees the start) all stay.
    assert {11, 12, 13, 14} <= set(kept)
    full = DrivingDataset(data_root, "train", 64, 64, with_semantic=False)
    thinned = DrivingDataset(data_root, "train", 64, 64, with_semantic=False, idle_keep_every=3)
    assert len(thinned) <= len(full) and thinned.decode_key() != full.decode_key()
    with pytest.raises(DatasetError, match="idle_keep_every"):
        DrivingDataset(data_root, "train", idle_keep_every=0)


def test_a_bf16_run_says_so_and_a_float32_one_does_not(data_root, tmp_path):
    # The precision changes the numbers a run gives, so the log and best.pt name it.
    for bf16 in (True, False):
        lines = []
        result = train("transfuser", data_root, tmp_path / str(bf16), device="cpu",
                       training_config=replace(TINY, bf16=bf16, channels_last=bf16),
                       log=lines.append)  # fmt: skip
        assert ("[transfuser] bfloat16 autocast on cpu" in lines) is bf16
        assert np.isfinite(result.best_val_loss)
        environment = torch.load(result.best, weights_only=False)["metadata"]["environment"]
        assert environment["autocast"] == ("bfloat16" if bf16 else "off")


def test_bf16_auto_follows_the_cpus_native_bfloat16(monkeypatch):
    # quick's driving rows: bf16 where the CPU has it (AVX512-BF16 / AMX), float32 where oneDNN
    # would emulate it (a Zen 2: 10x slower); the auxiliary networks stay float32.
    from cogtf_bench.training import loop

    quick = load_training_config("quick")
    assert quick.bf16 == "auto" and quick.channels_last
    assert load_training_config("quick", "ss").bf16 is False
    cpu = torch.device("cpu")
    for flags, expected in ((set(), False), ({"avx512f", "avx2"}, False),
                            ({"avx512f", "avx512_bf16"}, True), ({"amx_bf16"}, True)):  # fmt: skip
        monkeypatch.setattr(loop, "_cpu_flags", lambda flags=flags: frozenset(flags))
        assert loop.cpu_has_native_bfloat16() is expected
        assert loop.autocast_settings(quick, cpu) == (torch.bfloat16, expected)
        assert loop.autocast_settings(replace(quick, bf16=False), cpu)[1] is False
        assert loop.autocast_settings(replace(quick, bf16=True), cpu)[1] is True
    # The real machine's answer is its /proc/cpuinfo's
    monkeypatch.undo()
    flags = loop._cpu_flags()
    assert loop.cpu_has_native_bfloat16() is bool(flags & {"avx512_bf16", "amx_bf16"})


def test_tl_label_frames_head_in_view_masks_the_tl_loss_of_rows_with_a_tl_head(data_root, tmp_path):
    from cogtf_bench.models.registry import load_model_config
    from cogtf_bench.training.trainer import _dataset

    masked = replace(TINY, tl_label_frames="head_in_view")
    tl_row = load_model_config("aux_head_tl", "quick")
    assert "tl_in_view" in _dataset(data_root, "val", tl_row, masked)[0]
    assert "tl_in_view" not in _dataset(data_root, "val", tl_row, TINY)[0]  # the paper: all frames
    no_tl = load_model_config("transfuser", "quick")  # no TL head: the option does not apply
    assert "tl_in_view" not in _dataset(data_root, "val", no_tl, masked)[0]
    # A masked row trains end to end (the loss's masking itself: tests/test_models.py).
    history = train("aux_head_tl", data_root, tmp_path / "run", device="cpu",
                    training_config=masked, **QUIET).history  # fmt: skip
    assert np.isfinite(history[0]["val_tl"]) and history[0]["val_wp"] > 0
    with pytest.raises(ConfigError, match="tl_label_frames"):
        load_training_config("quick", "model", tl_label_frames="visible")


def test_tl_pooling_at_its_default_keeps_the_run_identity_of_older_trainings():
    from cogtf_bench.configuration import to_mapping
    from cogtf_bench.models.registry import load_model_config
    from cogtf_bench.training.trainer import config_identity

    row = load_model_config("early_fusion_tl", "quick")
    older = {k: v for k, v in to_mapping(row).items() if k not in ("tl_pooling", "tl_input")}
    assert config_identity(row) == older  # an earlier checkpoint's model_config resumes
    assert config_identity(replace(row, tl_pooling="max"))["tl_pooling"] == "max"
    assert config_identity(replace(row, tl_input="tl_view"))["tl_input"] == "tl_view"
    assert model_config_from_mapping(older).tl_pooling == "avg"
    assert model_config_from_mapping(older).tl_input is None  # the model image, as before


def test_model_agent_runs_its_pid_every_step_on_the_latest_waypoints_by_default(transfuser_run):
    from cogtf_bench.control.waypoint_pid import WaypointController

    observation = random_observations(2)
    agent = ModelAgent(
        checkpoint=transfuser_run.last,
        optimize=False,
        creep=False,
        controller={"turn_pid": [2.0, 0.75, 0.3]},
    )  # fmt: skip (PID every step: default)
    assert agent.controller.config.turn_pid == (2.0, 0.75, 0.3)
    agent.setup(None)
    first = agent.run_step(observation(3.0))
    waypoints = agent.last_waypoints.copy()
    reference = WaypointController(agent.controller.config)
    assert np.allclose(first, reference.step(waypoints, 3.0))
    calls = []
    network = agent._forward
    agent._forward = lambda inputs: calls.append(1) or network(inputs)
    second = agent.run_step(observation(0.5))  # between network steps: the PID, new speed
    assert not calls and agent.last_step_inferred is False
    assert np.allclose(second, reference.step(waypoints, 0.5))
    agent.run_step(observation(0.5))
    assert len(calls) == 1  # step 3: the network again
    with pytest.raises(ConfigError, match="turn_gain"):
        ModelAgent(checkpoint=transfuser_run.last, controller={"turn_gain": 1.0})


def _peaks(frames: list[list[tuple[int, float]]], side: int = 8) -> dict[str, torch.Tensor]:
    """CenterNet outputs with one heatmap peak per (class, logit) of each frame, else -10."""
    heat = torch.full((len(frames), 3, side, side), -10.0)
    for i, peaks in enumerate(frames):
        for k, (cls, logit) in enumerate(peaks):
            heat[i, cls, 2, 2 + 3 * k] = logit  # cells 3 apart: each a local maximum
    zeros = torch.zeros(len(frames), 2, side, side)
    return {"heatmap": heat, "size": zeros + 1.0, "offset": zeros}


def test_tl_detector_state_accuracy_takes_the_best_box_on_frames_with_the_head_in_view():
    from cogtf_bench.training.aux_training import DetectionMeter

    # classes red 0, yellow 1, green 2; truth 0 stop (red/yellow), 1 proceed, -1 out of scope.
    frames = [
        [(0, 5.0)],  # red → stop; truth stop: right
        [(1, 4.0)],  # yellow → stop; truth proceed: wrong
        [(2, 5.0)],  # green → proceed; truth stop: wrong
        [(0, 1.0), (2, 3.0)],  # green scores higher than red → proceed; truth proceed: right
        [(0, -1.5)],  # sigmoid 0.18: decoded (> 0.1) but below the state threshold → none: wrong
        [],  # no box → none; truth proceed: wrong (the head is in view)
        [(0, 5.0)],  # out of scope (no head in view within 30 m): not counted
    ]
    truth = torch.tensor([0, 1, 0, 1, 0, 1, -1])
    meter = DetectionMeter(("red", "yellow", "green"))
    empty = [torch.zeros(0, 4)] * len(frames)
    meter.update(_peaks(frames), {"tl_boxes": empty, "tl_labels": [torch.zeros(0)] * len(frames),
                                  "tl_view_state": truth})  # fmt: skip
    metrics = meter.compute()
    assert metrics["state_frames"] == 6
    assert metrics["state_accuracy"] == pytest.approx(2 / 6)


def test_tl_head_accuracy_is_the_argmax_against_the_stop_proceed_label():
    from cogtf_bench.training.trainer import TLHeadMeter

    meter = TLHeadMeter()
    logits = torch.tensor([[2.0, 1.0], [0.0, 3.0], [1.0, 0.0]])  # stop, proceed, stop
    meter.update({"tl_logits": logits}, {"tl_state": torch.tensor([0, 1, 1])})
    meter.update({"tl_logits": torch.tensor([[0.0, 1.0]])}, {"tl_state": torch.tensor([1])})
    assert meter.compute() == {"tl_accuracy": 0.75, "tl_frames": 4}


def test_self_supervised_encoder_learns_without_labels_and_reproduces(data_root, tmp_path):
    """The masked-patch pre-training on the tiny collection with its semantic labels removed:
    the validation loss falls, a rerun at the seed is bit-identical, another seed is not, and
    the file initialises a row (its metadata names the objective)."""
    import shutil

    from cogtf_bench.training.pretrain import pretrain_image_encoder

    unlabelled = tmp_path / "data"
    shutil.copytree(data_root, unlabelled)
    removed = [p for p in unlabelled.rglob("semantic") if p.is_dir()]
    assert removed
    for folder in removed:
        shutil.rmtree(folder)
    config = replace(TINY, epochs=3, max_steps_per_epoch=4, lr=1e-3)

    def pretrain(out, seed=0):
        path, result = pretrain_image_encoder(unlabelled, tmp_path / out, training_config=config,
                                              device="cpu", seed=seed, objective="masked", **QUIET)  # fmt: skip
        return torch.load(path, weights_only=True), result

    first, result = pretrain("a")
    losses = [row["val_loss"] for row in result.history]
    assert len(losses) == 3 and losses[-1] < 0.9 * losses[0], losses
    assert first["objective"] == "masked" and first["encoder"]["image_size"] == 128
    again, _ = pretrain("b")
    assert first["state_dict"].keys() == again["state_dict"].keys()
    assert all(torch.equal(v, again["state_dict"][k]) for k, v in first["state_dict"].items())
    other, _ = pretrain("c", seed=1)
    assert not torch.equal(first["state_dict"]["conv1.weight"], other["state_dict"]["conv1.weight"])
    run = train("transfuser", data_root, tmp_path / "tf", device="cpu", training_config=TINY,
                image_init=tmp_path / "a" / "image_encoder.pt", **QUIET)  # fmt: skip
    described = _state(run.last)["metadata"]["weights"]["image_encoder"]
    assert described.startswith("self-supervised (masked-patch reconstruction, no labels)")
