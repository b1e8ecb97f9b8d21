"""The TL view (issue 21 item 1): its geometry and size on the real Town05 scene, the sensor suite
and the collection with the option on and off, the TL detector trained on it, and the TL-feature
rows reading it (their detector's input, the dataset, the mismatches refused, the ModelAgent and
the evaluation rendering it on Town05)."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest

from cogtf_bench.configuration import ConfigError, from_mapping
from cogtf_bench.data.collection import CollectionProfile, RouteSetSelection, collect
from cogtf_bench.data.dataset import DrivingDataset
from cogtf_bench.data.format import DatasetError
from cogtf_bench.sensors.camera import Camera, CameraConfig
from cogtf_bench.sensors.scene import LAMP_RED, TRAFFIC_LIGHT, StaticScene
from cogtf_bench.sensors.suite import SensorsConfig, SensorSuite
from cogtf_bench.sensors.tl_view import TL_VIEW_SIZES, TLViewConfig, head_rows, tl_view_camera
from cogtf_bench.world.actors import ActorSnapshot
from cogtf_bench.world.ego import EgoState

TOWN = str(Path(__file__).resolve().parents[1] / "envs" / "Town05")
QUICK, PAPER = TL_VIEW_SIZES["quick"], TL_VIEW_SIZES["paper"]


@pytest.fixture(scope="module")
def scene() -> StaticScene:
    return StaticScene.for_town(f"{TOWN}/Town05.net.xml", f"{TOWN}/layout.json")


def facing(scene: StaticScene, camera: Camera, index: int, ahead: float, left: float):
    """The ego pose whose camera sees head ``index``'s box centre ``ahead`` m forward and
    ``left`` m to the left, looking against the head's facing (its lamps towards the camera)."""
    g = camera._head_box[index]
    yaw = scene.heads[index].yaw + math.pi
    c, s = math.cos(yaw), math.sin(yaw)
    cam_x, cam_y = g[0] - (c * ahead - s * left), g[1] - (s * ahead + c * left)
    mount = camera.config.mount_x
    return cam_x - c * mount, cam_y - s * mount, yaw


def test_the_views_sizes_and_intrinsics():
    quick, paper = tl_view_camera(CameraConfig(), QUICK), tl_view_camera(CameraConfig(), PAPER)
    assert quick.size == (160, 400) and paper.size == (170, 426)
    k = quick.intrinsics()  # the full frame's own: native pixels, rows 0-159
    assert k[0, 0] == pytest.approx(200.0 / math.tan(math.radians(50.0)))
    assert (k[0, 2], k[1, 2]) == (199.5, 149.5)
    kp = paper.intrinsics()
    assert kp[0, 0] == pytest.approx(213.0 / math.tan(math.radians(50.0)))  # 426 px over 100°
    assert (kp[0, 2], kp[1, 2]) == (212.5, 159.5)
    # Every head (4.5-5.5 m up) is above the horizon from 3.6 m ahead on: rows 0-149.5.
    rows = head_rows(CameraConfig(), np.array([3.6, 10.0, 30.0, 120.0]))
    assert rows.min() >= 0.0 and rows.max() < 149.5
    with pytest.raises(ConfigError, match="rows 400 exceeds"):
        tl_view_camera(CameraConfig(), TLViewConfig(rows=400))
    with pytest.raises(ConfigError, match="not inside"):
        CameraConfig(window=(0, 0, 401, 10)).validate()
    assert (
        CameraConfig().intrinsics().tolist()
        == replace(CameraConfig(), window=None).intrinsics().tolist()
    )


def test_the_quick_view_is_the_top_of_the_full_resolution_frame(scene):
    full = Camera(CameraConfig(crop=None), scene)
    view = Camera(tl_view_camera(CameraConfig(), QUICK), scene)
    pose = facing(scene, full, 3, 25.0, -2.0)
    lamps = np.full(len(scene.heads), LAMP_RED, np.uint8)
    big, small = full.render(*pose, lamps=lamps), view.render(*pose, lamps=lamps)
    assert small.rgb.shape == (160, 400, 3)
    assert (small.rgb == big.rgb[:160]).all(axis=-1).mean() > 0.995
    assert [t["box"] for t in small.traffic_lights] == [t["box"] for t in big.traffic_lights]


@pytest.mark.parametrize("distance", [10.0, 20.0, 30.0])
def test_a_head_lands_at_its_pixels_and_is_bigger_than_in_the_model_image(scene, distance):
    crop = Camera(CameraConfig(), scene)  # the model's 256 px image (quick models: 128 px)
    view = Camera(tl_view_camera(CameraConfig(), QUICK), scene)
    index = 0
    pose = facing(scene, crop, index, distance, -2.0)
    lamps = np.full(len(scene.heads), LAMP_RED, np.uint8)
    a, b = crop.render(*pose, lamps=lamps), view.render(*pose, lamps=lamps)
    (in_crop,) = [t for t in a.traffic_lights if t["index"] == index]
    (in_view,) = [t for t in b.traffic_lights if t["index"] == index]
    assert in_view["state"] == "red"
    # The box corners projected with the view's intrinsics (camera 2.3 m up; head 0.3 × 0.4 ×
    # 1.0 m, its centre `distance` ahead and 2 m right, 5 m up).
    k = view.config.intrinsics()
    u = [
        k[0, 2] + k[0, 0] * (2.0 + dy) / (distance + dx)
        for dx in (-0.15, 0.15)
        for dy in (-0.2, 0.2)
    ]
    v = [
        k[1, 2] - k[1, 1] * (z - 2.3) / (distance + dx) for dx in (-0.15, 0.15) for z in (4.5, 5.5)
    ]
    x0, y0, x1, y1 = in_view["box"]
    assert (x0, x1) == (pytest.approx(min(u), abs=1.0), pytest.approx(max(u), abs=1.0))
    assert (y0, y1) == (pytest.approx(min(v), abs=1.0), pytest.approx(max(v), abs=1.0))
    # The same pixels of the frame as the crop's box (crop offset 72, 22).
    assert in_view["box"] == [c + o for c, o in zip(in_crop["box"], (72, 22, 72, 22), strict=True)]
    # Its rendered pixels: the TL view's against the 128 px model image's (area downsampling).
    semantic = Camera(view.config, scene).render(*pose, lamps=lamps).semantic
    tl_pixels = _head_pixels(semantic, in_view["box"])
    mask = np.zeros(a.semantic.shape, np.float32)
    x0, y0, x1, y1 = in_crop["box"]
    mask[y0 : y1 + 1, x0 : x1 + 1] = a.semantic[y0 : y1 + 1, x0 : x1 + 1] == TRAFFIC_LIGHT
    model_pixels = float(cv2.resize(mask, (128, 128), interpolation=cv2.INTER_AREA).sum())
    assert tl_pixels >= 3.0 * model_pixels > 0


def _head_pixels(semantic: np.ndarray, box: list[int]) -> float:
    x0, y0, x1, y1 = box
    return float((semantic[y0 : y1 + 1, x0 : x1 + 1] == TRAFFIC_LIGHT).sum())


def test_the_view_keeps_a_head_the_crop_has_lost(scene):
    crop = Camera(CameraConfig(), scene)
    view = Camera(tl_view_camera(CameraConfig(), QUICK), scene)
    pose = facing(scene, crop, 0, 5.0, -5.0)  # 45° right, 5 m ahead: beside a car at its line
    lamps = np.full(len(scene.heads), LAMP_RED, np.uint8)
    assert all(t["index"] != 0 for t in crop.render(*pose, lamps=lamps).traffic_lights)
    assert any(t["index"] == 0 for t in view.render(*pose, lamps=lamps).traffic_lights)


def test_the_suite_renders_it_on_request_and_leaves_the_camera_as_it_was(scene):
    off = SensorSuite(SensorsConfig(), scene)
    on = SensorSuite(
        from_mapping(SensorsConfig, {"tl_view": {"width": 426}}, where="sensors"), scene
    )
    head = scene.heads[3]
    x, y, yaw = facing(scene, on.camera, 3, 15.0, -2.0)
    ego, actors = EgoState(x, y, yaw), ActorSnapshot.empty()
    which = ("rgb", "semantic", "traffic_light_boxes")
    for suite in (on, off):
        suite.start_episode("ClearNoon")

    def red(_tls):
        return "r" * 32

    before = off.render(which, 0, ego, actors, red)
    after = on.render((*which, "tl_view", "tl_view_boxes"), 0, ego, actors, red)
    for name in ("rgb", "semantic"):
        assert np.array_equal(before[name], after[name])
    assert before["traffic_light_boxes"] == after["traffic_light_boxes"]
    assert after["tl_view"].shape == (170, 426, 3)
    assert any(t["index"] == head.index and t["state"] == "red" for t in after["tl_view_boxes"])
    with pytest.raises(ValueError, match="sensors.tl_view"):
        off.render(("tl_view",), 1, ego, actors, red)
    assert SensorsConfig().tl_view is None


MINI = CollectionProfile(
    route_sets=[
        RouteSetSelection(town="Town01", route_set="town01_tiny", routes=1),
        RouteSetSelection(town="Town05", route_set="town05_short", routes=1, split="val"),
    ],
    weathers=["ClearNoon"],
    traffic={"vehicles": 5, "pedestrians": 0},
)


@pytest.fixture(scope="module")
def collections(tmp_path_factory) -> tuple[Path, Path]:
    """The same two runs collected without and with the TL view."""
    off, on = tmp_path_factory.mktemp("tl_off"), tmp_path_factory.mktemp("tl_on")
    collect(MINI, off, workers=1, log=lambda *_: None)
    collect(replace(MINI, tl_view=QUICK), on, workers=1, log=lambda *_: None)
    return off, on


def test_the_option_off_collects_what_it_did_and_on_adds_the_view(collections):
    off, on = collections
    total = seen_more = 0
    for run in json.loads((off / "manifest.json").read_text())["runs"]:
        a, b = off / run["folder"], on / run["folder"]
        assert not (a / "tl_view").exists()
        for folder in ("rgb", "semantic", "lidar"):
            names = sorted(p.name for p in (a / folder).iterdir())
            assert names == sorted(p.name for p in (b / folder).iterdir())
            assert all(
                (a / folder / n).read_bytes() == (b / folder / n).read_bytes() for n in names
            )
        records_off = json.loads((a / "measurements.json").read_text())
        records_on = json.loads((b / "measurements.json").read_text())
        assert all("tl_view_boxes" not in r for r in records_off)
        assert [
            {k: v for k, v in r.items() if k != "tl_view_boxes"} for r in records_on
        ] == records_off
        assert len(list((b / "tl_view").iterdir())) == len(records_on)
        assert "tl_view" not in json.loads((a / "run.json").read_text())
        geometry = json.loads((b / "run.json").read_text())["tl_view"]
        assert geometry["size"] == [160, 400] and geometry["window"] == [0, 0, 400, 160]
        # Every recorded head in the crop is in the view, at the crop's pixels + (72, 22).
        matched = 0
        for r in records_on:
            view = {t["index"]: t["box"] for t in r["tl_view_boxes"]}
            for t in r["traffic_light_boxes"]:
                x0, y0, x1, y1 = t["box"]
                if x0 > 0 and x1 < 255 and y0 > 0 and y1 < 255:  # not cut by the crop's edge
                    assert view[t["index"]] == [x0 + 72, y0 + 22, x1 + 72, y1 + 22]
                    matched += 1
        seen_more += sum(
            len(r["tl_view_boxes"]) > len(r["traffic_light_boxes"]) for r in records_on
        )
        assert matched or not any(r["traffic_light_boxes"] for r in records_on)
        total += matched
    assert total > 0 and seen_more > 0  # and frames where the view shows heads the crop does not


def test_the_dataset_reads_the_view_and_its_boxes(collections):
    off, on = collections
    data = DrivingDataset(on, "val", image_size=128, with_semantic=False, with_lidar=False,
                          with_tl_boxes=True, with_tl_view=True)  # fmt: skip
    plain = DrivingDataset(on, "val", image_size=128, with_semantic=False, with_lidar=False,
                           with_tl_boxes=True)  # fmt: skip
    assert data.decode_key() != plain.decode_key()
    with_boxes = [i for i in range(len(data)) if len(data[i]["tl_boxes"])]
    assert with_boxes, "the Town05 route passes lights"
    sample = data[with_boxes[0]]
    assert sample["tl_view"].shape == (3, 160, 400) and sample["rgb"].shape == (3, 128, 128)
    boxes = sample["tl_boxes"]
    assert (boxes[:, 2] < 400).all() and (boxes[:, 3] < 160).all()
    # Bigger than the same heads' boxes in the 128 px model image.
    small = plain[with_boxes[0]]["tl_boxes"]
    assert (boxes[:, 2] - boxes[:, 0] + 1).sum() > 1.5 * (small[:, 2] - small[:, 0] + 1).sum()
    with pytest.raises(DatasetError, match="without the TL view"):
        DrivingDataset(off, "val", with_tl_boxes=True, with_tl_view=True)


QUIET = {"log": lambda *_: None}
TINY = {"max_steps_per_epoch": 2, "max_val_batches": 1, "amp": False}


@pytest.fixture(scope="module")
def view_detector(collections, tmp_path_factory) -> Path:
    """The quick TL detector trained on the TL view (two steps): ``<aux>/tl/tl_net.pt``."""
    from cogtf_bench.training import train_aux

    _, on = collections
    aux = tmp_path_factory.mktemp("aux_view")
    train_aux("tl", on, aux / "tl", profile="quick", device="cpu", epochs=1, batch_size=2,
              overrides={"tl_input": "tl_view", **TINY}, **QUIET)  # fmt: skip
    return aux


def test_the_detector_trains_on_the_tl_view(collections, view_detector):
    import torch

    from cogtf_bench.data.dataset import collate
    from cogtf_bench.models.tl_detector import TL_SIZES
    from cogtf_bench.training.aux_training import _network
    from cogtf_bench.training.config import TrainingConfig

    _, on = collections
    # One step on TL-view inputs alone: the heatmap is the view's (160 × 400) / 4.
    data = DrivingDataset(on, "train", with_semantic=False, with_lidar=False, with_tl_boxes=True,
                          with_tl_view=True)  # fmt: skip
    batch = collate([data[0], data[1]])
    batch.pop("rgb")
    net, step, _ = _network("tl", TL_SIZES["quick"], TrainingConfig(tl_input="tl_view"))
    outputs, losses = step(net, batch)
    assert outputs["heatmap"].shape == (2, 3, 40, 100)
    losses["loss"].backward()
    assert math.isfinite(losses["loss"].item())
    assert all(p.grad is not None for p in net.heatmap.parameters())
    saved = torch.load(view_detector / "tl" / "tl_net.pt", map_location="cpu", weights_only=True)
    assert saved["input"] == "tl_view" and saved["tl_view_size"] == [160, 400]
    assert saved["image_size"] is None
    # The sensors.tl_view that rendered it, from the collection's run.json (what the
    # evaluation of a row fusing it renders).
    assert saved["tl_view"] == {"rows": 160, "width": None} == data.recorded_tl_view()
    metrics = json.loads((view_detector / "tl" / "metrics.json").read_text())
    assert metrics["input"] == "tl_view" and math.isfinite(metrics["val_loss"])
    assert metrics["gt_boxes"] > 0 and metrics["tl_view"] == saved["tl_view"]


# --- The TL-feature rows reading the TL view (issue 21 item 1: "both ... use it") -----------------


def _view_row(tl_input="tl_view", fusion="early"):
    from cogtf_bench.models.registry import load_model_config

    config = load_model_config(f"{fusion}_fusion_tl", "quick")
    return replace(config, tl_input=tl_input)


def test_the_rows_detector_reads_the_view_and_not_the_image():
    import torch

    from cogtf_bench.models.latency import example_inputs
    from cogtf_bench.models.transfuser import TransFuser

    torch.manual_seed(0)
    reads_view = TransFuser(_view_row()).eval()
    reads_image = TransFuser(_view_row(None)).eval()
    reads_image.load_state_dict(reads_view.state_dict())  # the same weights, fusion blocks too
    inputs = example_inputs(reads_view.config, batch=2)
    view, image = inputs["tl_view"], inputs["image"]
    assert view.shape == (2, 3, 160, 400)
    other_view = torch.flip(view, dims=(-1,))  # the same pixels, mirrored: another scene
    top_changed = image.clone()
    top_changed[:, :, :48] = 255.0 - top_changed[:, :, :48]  # the image's sky, where heads are
    with torch.no_grad():
        tl = reads_view.auxiliary_features(image, view)["tl"]
        assert torch.equal(tl, reads_view.tl_net.net.features(view))  # the map of the view
        assert tl.shape[-2:] == (40, 100)  # the view's 160 × 400 at stride 4
        assert torch.equal(reads_view.auxiliary_features(top_changed, view)["tl"], tl)
        assert not torch.allclose(reads_view.auxiliary_features(image, other_view)["tl"], tl)
        # Pooled to the anchors grid as the image's map is: the fusion blocks are the same.
        a = reads_view.config.anchors
        assert reads_view._pool_aux("tl", tl).shape == (2, tl.shape[1], a, a)
        # The view reaches the waypoints (the same inputs give bit-equal outputs; another view
        # moves them, a little at random init: the tokens' projections are N(0, 0.02)).
        out = reads_view(**inputs)["waypoints"]
        assert torch.equal(reads_view(**inputs)["waypoints"], out)
        assert not torch.equal(reads_view(**{**inputs, "tl_view": other_view})["waypoints"], out)
        # The image row reads the image's map and ignores a view.
        plain = reads_image.auxiliary_features(image, view)["tl"]
        assert torch.equal(plain, reads_image.tl_net.net.features(image))
        assert torch.equal(reads_image.auxiliary_features(image, other_view)["tl"], plain)
        assert not torch.allclose(reads_image.auxiliary_features(top_changed)["tl"], plain)
    with pytest.raises(ValueError, match="pass tl_view"):
        reads_view(**{k: v for k, v in inputs.items() if k != "tl_view"})
    with pytest.raises(ConfigError, match="tl_fusion is 'none'"):
        replace(_view_row(), tl_fusion="none").validate()


def _detector_file(view_detector: Path, folder: Path, **changes) -> Path:
    """A copy of the TL-view detector's tl_net.pt with keys replaced (None: removed): without
    ``input`` and ``tl_view`` it is a file as train-aux writes it for the model image."""
    import torch

    saved = torch.load(view_detector / "tl" / "tl_net.pt", map_location="cpu", weights_only=True)
    for key, value in changes.items():
        saved.pop(key) if value is None else saved.__setitem__(key, value)
    (folder / "tl").mkdir(parents=True)
    torch.save(saved, folder / "tl" / "tl_net.pt")
    return folder


def test_a_row_follows_its_detector_and_mismatches_name_the_fix(
    collections, view_detector, tmp_path
):
    from cogtf_bench.training.trainer import config_identity, resolve_aux_weights

    _, on = collections
    config, used = resolve_aux_weights(
        _view_row(None), "early_fusion_tl", view_detector, on, "quick"
    )
    assert config.tl_input == "tl_view" and config.reads_tl_view
    assert used["tl"]["tl_view"] == {"rows": 160, "width": None}
    assert used["tl"]["tl_view_size"] == [160, 400] and used["tl"]["input"] == "tl_view"
    assert config_identity(config)["tl_input"] == "tl_view"  # a run of its own
    image = _detector_file(view_detector, tmp_path / "image", input=None, tl_view=None,
                           tl_view_size=None)  # fmt: skip
    config, used = resolve_aux_weights(_view_row(None), "early_fusion_tl", image, on, "quick")
    assert config.tl_input is None and "tl_view" not in used["tl"]
    assert "tl_input" not in config_identity(config)  # the image rows' identity as before
    with pytest.raises(ConfigError, match="trained on the model image.*--tl-input tl_view"):
        resolve_aux_weights(_view_row("tl_view"), "early_fusion_tl", image, on, "quick")
    with pytest.raises(ConfigError, match="tl_input: image.*trained on the TL view"):
        resolve_aux_weights(_view_row("image"), "early_fusion_tl", view_detector, on, "quick")
    unrecorded = _detector_file(view_detector, tmp_path / "old", tl_view=None)
    with pytest.raises(ConfigError, match="does not record its view"):
        resolve_aux_weights(_view_row(None), "early_fusion_tl", unrecorded, on, "quick")


@pytest.fixture(scope="module")
def view_row(collections, view_detector, tmp_path_factory):
    """early_fusion_tl (quick) trained two steps on the TL view, following its detector."""
    from cogtf_bench.training import train
    from cogtf_bench.training.config import TrainingConfig

    _, on = collections
    config = TrainingConfig(epochs=1, batch_size=2, max_steps_per_epoch=2, max_val_batches=1,
                            amp=False)  # fmt: skip
    return train("early_fusion_tl", on, tmp_path_factory.mktemp("row") / "early_fusion_tl",
                 aux_dir=view_detector, device="cpu", training_config=config, **QUIET)  # fmt: skip


def test_the_row_trains_on_the_view_and_a_collection_without_it_is_refused(
    collections, view_detector, view_row, tmp_path
):
    import torch

    from cogtf_bench.models.registry import model_config_from_mapping
    from cogtf_bench.training import train
    from cogtf_bench.training.config import TrainingConfig
    from cogtf_bench.training.trainer import _dataset

    off, on = collections
    state = torch.load(view_row.best, map_location="cpu", weights_only=False)
    assert state["model_config"]["tl_input"] == "tl_view"
    assert state["metadata"]["auxiliary_networks"]["tl"]["tl_view"] == {"rows": 160, "width": None}
    config = model_config_from_mapping(state["model_config"])
    sample = _dataset(on, "train", config, TrainingConfig())[0]
    assert sample["tl_view"].shape == (3, 160, 400) and sample["rgb"].shape == (3, 128, 128)
    with pytest.raises(DatasetError, match=r"without the TL view.*cogtf-bench collect .*--tl-view"):
        train("early_fusion_tl", off, tmp_path / "run", aux_dir=view_detector, device="cpu",
              training_config=TrainingConfig(max_steps_per_epoch=1), **QUIET)  # fmt: skip


def test_the_model_agent_asks_for_the_view_and_drives_on_it(view_row, tmp_path):
    import torch

    from cogtf_bench.driving.agent import sensor_icons, sensors_section
    from cogtf_bench.environments.sumo import CogTFEnv
    from cogtf_bench.episode import EpisodeHook, run_episode
    from cogtf_bench.evaluation.model_agent import ModelAgent
    from cogtf_bench.evaluation.runner import EvaluationTask, evaluate_many
    from cogtf_bench.leaderboard.scoring import CRASH_STATUSES

    agent = ModelAgent(checkpoint=view_row.best, optimize=False, device="cpu")
    assert agent.tl_view == {"rows": 160, "width": None} and agent.tl_view_size == (160, 400)
    assert sensors_section(agent) == {"observations": ["rgb", "lidar", "tl_view"],
                                      "tl_view": {"rows": 160, "width": None}}  # fmt: skip
    seen: list[np.ndarray] = []
    fed: list[torch.Tensor] = []

    class Views(EpisodeHook):
        def before_step(self, step, observation, info):
            seen.append(observation["tl_view"].copy())

    forward = agent._forward
    agent._forward = lambda inputs: fed.append(inputs["tl_view"]) or forward(inputs)
    env = CogTFEnv("Town05Short", config={"sensors": sensors_section(agent), "backend": "traci"})
    try:
        run_episode(env, agent, "0", seed=0, max_steps=4, hooks=(Views(),))
    finally:
        env.close()
    assert len(fed) == 2 and seen[0].shape == (160, 400, 3)  # network steps 0 and 2
    assert torch.equal(fed[0][0], torch.from_numpy(seen[0]).permute(2, 0, 1).float())
    assert torch.equal(fed[1][0], torch.from_numpy(seen[2]).permute(2, 0, 1).float())
    with pytest.raises(ValueError, match="trained on 160x400"):
        agent._act({**random_observation(), "tl_view": np.zeros((170, 426, 3), np.uint8)})
    # The evaluation's own path: the environment it builds renders the checkpoint's view.
    out = tmp_path / "results.json"
    task = EvaluationTask("early_fusion_tl", out, checkpoint=str(view_row.best), routes=["0"],
                          env_overrides={"backend": "traci"}, max_seconds=1.0)  # fmt: skip
    (results,) = evaluate_many([task], "quick", 1, log=lambda *_: None)
    (record,) = results["_checkpoint"]["records"]
    assert record["status"] not in CRASH_STATUSES and "error" not in record, record.get("error")
    assert record["meta"]["duration_game"] >= 0.9  # it drove the second, on the view
    assert (
        results["sensors"] == sensor_icons(agent) and results["sensors"].count("carla_camera") == 2
    )


def random_observation() -> dict:
    g = np.random.default_rng(0)
    return {"rgb": g.integers(0, 255, (256, 256, 3), dtype=np.uint8),
            "lidar": g.random((2, 256, 256), dtype=np.float32),
            "speed": np.array([2.0], np.float32), "target_point": np.array([10.0, 0.0], np.float32),
            "command": 3}  # fmt: skip


def test_every_other_checkpoint_asks_for_no_view(tmp_path):
    import torch

    from cogtf_bench.configuration import to_mapping
    from cogtf_bench.driving.agent import sensors_section
    from cogtf_bench.evaluation.model_agent import ModelAgent
    from cogtf_bench.models.registry import build_model, load_model_config

    for row in ("early_fusion_tl", "transfuser", "aim"):
        config = load_model_config(row, "quick")
        path = tmp_path / f"{row}.pt"
        torch.save({"model": build_model(config).state_dict(), "model_config": to_mapping(config)},
                   path)  # fmt: skip
        agent = ModelAgent(checkpoint=path, optimize=False, device="cpu")
        assert agent.tl_view is None and "tl_view" not in agent.sensors
        assert "tl_view" not in sensors_section(agent)
        agent.setup(None)
        assert agent.run_step(random_observation()).shape == (3,)
    # A view row's checkpoint that does not say which view: refused, naming the fix.
    config = _view_row()
    torch.save({"model": build_model(config).state_dict(), "model_config": to_mapping(config)},
               tmp_path / "view.pt")  # fmt: skip
    with pytest.raises(ConfigError, match="does not record which"):
        ModelAgent(checkpoint=tmp_path / "view.pt", optimize=False, device="cpu")


def test_the_bench_measures_cost_and_sizes():
    import re

    from cogtf_bench.benchmarks import tl_view_bench as bench

    lines = bench.render_cost(steps=5)
    ratios = [float(m) for line in lines for m in re.findall(r"with / without (\d+\.\d+)", line)]
    assert len(ratios) == 4 and all(r > 1.0 for r in ratios)  # wall and CPU, quick and paper
    detector = bench.detector_cost(batch=2, iters=1)
    assert len(detector) == 4 and "TL view quick 400x160" in detector[2]
    row = bench.row_cost(batch=2, iters=1)
    assert len(row) == 4 and "early_fusion_tl, detector on TL view quick 400x160" in row[2]
    costs = [float(line.split()[-6]) for line in row[1:]]  # ms per sample, wall
    assert all(c > 0 for c in costs)
    (line,) = bench.head_sizes((20.0,), heads=6)[1:]
    pixels = {name: float(p) for name, p in re.findall(r"(model image 128 px|TL view quick) "
                                                       r"\S+ \((\d+\.\d) px", line)}  # fmt: skip
    assert pixels["TL view quick"] >= 3.0 * pixels["model image 128 px"] > 0
