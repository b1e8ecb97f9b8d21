"""The TL view (issue 21 item 1): its geometry and size on the real Town05 scene, the sensor suite
and the collection with the option on and off, and the TL detector trained on it."""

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


def test_the_detector_trains_on_the_tl_view(collections, tmp_path):
    import torch

    from cogtf_bench.data.dataset import collate
    from cogtf_bench.models.tl_detector import TL_SIZES
    from cogtf_bench.training import train_aux
    from cogtf_bench.training.aux_training import _network
    from cogtf_bench.training.config import TrainingConfig
    from cogtf_bench.training.trainer import resolve_aux_weights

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
    overrides = {
        "tl_input": "tl_view",
        "max_steps_per_epoch": 2,
        "max_val_batches": 1,
        "amp": False,
    }
    result = train_aux("tl", on, tmp_path / "tl", profile="quick", device="cpu", epochs=1,
                       batch_size=2, overrides=overrides, log=lambda *_: None)  # fmt: skip
    saved = torch.load(tmp_path / "tl" / "tl_net.pt", map_location="cpu", weights_only=True)
    assert saved["input"] == "tl_view" and saved["tl_view_size"] == [160, 400]
    assert saved["image_size"] is None
    metrics = json.loads((result.out_dir / "metrics.json").read_text())
    assert metrics["input"] == "tl_view" and math.isfinite(metrics["val_loss"])
    assert metrics["gt_boxes"] > 0
    # A TL-feature row refuses it (it fuses the detector's features of the model image).
    from cogtf_bench.models.registry import load_model_config

    config = load_model_config("early_fusion_tl", "quick")
    with pytest.raises(ConfigError, match="trained on the TL view"):
        resolve_aux_weights(config, "early_fusion_tl", tmp_path, on, "quick")


def test_the_bench_measures_cost_and_sizes():
    import re

    from cogtf_bench.benchmarks import tl_view_bench as bench

    lines = bench.render_cost(steps=5)
    ratios = [float(m) for line in lines for m in re.findall(r"with / without (\d+\.\d+)", line)]
    assert len(ratios) == 4 and all(r > 1.0 for r in ratios)  # wall and CPU, quick and paper
    detector = bench.detector_cost(batch=2, iters=1)
    assert len(detector) == 4 and "TL view quick 400x160" in detector[2]
    (line,) = bench.head_sizes((20.0,), heads=6)[1:]
    pixels = {name: float(p) for name, p in re.findall(r"(model image 128 px|TL view quick) "
                                                       r"\S+ \((\d+\.\d) px", line)}  # fmt: skip
    assert pixels["TL view quick"] >= 3.0 * pixels["model image 128 px"] > 0
