"""Data collection end to end with real SUMO, the expert and every sensor, at a tiny size:
the on-disk format, resuming after an interruption, corruption detection, the torch dataset."""

import json
import shutil

import numpy as np
import pytest

from cogtf_bench.data.collection import CollectionProfile, RouteSetSelection, collect, plan_jobs
from cogtf_bench.data.dataset import DrivingDataset
from cogtf_bench.data.format import DatasetError, read_manifest, verify_dataset
from cogtf_bench.geometry import point_to_ego


@pytest.fixture(scope="module")
def dataset_root(tiny_data):
    return tiny_data  # collected once per session (conftest.py), shared with the training tests


def test_collection_writes_complete_runs_and_a_manifest(dataset_root):
    manifest = read_manifest(dataset_root)
    assert len(manifest["runs"]) == 3
    assert manifest["towns"] == ["Town01", "Town05"]
    assert set(manifest["weathers"]) == {"ClearNoon", "WetSunset"}
    for entry in manifest["runs"]:
        run_dir = dataset_root / entry["folder"]
        frames = entry["frames"]
        assert frames > 4
        for folder, suffix in (("rgb", "png"), ("semantic", "png"), ("lidar", "npz")):
            assert len(list((run_dir / folder).glob(f"*.{suffix}"))) == frames
        measurements = json.loads((run_dir / "measurements.json").read_text())
        assert len(measurements) == frames
        first = measurements[0]
        for key in ("x", "y", "theta", "speed", "target_speed", "target_point", "command", "steer",
                    "throttle", "brake", "weather", "is_red_light_present", "is_vehicle_present",
                    "is_pedestrian_present"):  # fmt: skip
            assert key in first
        times = [m["time"] for m in measurements]
        assert np.allclose(np.diff(times), 0.5, atol=1e-6)  # 2 Hz
    assert verify_dataset(dataset_root) == []


def test_dataset_targets_are_the_recorded_future_poses(dataset_root):
    dataset = DrivingDataset(dataset_root, "train", image_size=128, lidar_size=128)
    sample = dataset[3]
    assert sample["rgb"].shape == (3, 128, 128) and sample["lidar"].shape == (2, 128, 128)
    assert sample["semantics"].shape == (128, 128) and sample["waypoints"].shape == (4, 2)
    run = dataset.measurements[dataset.samples[3].run]
    here = run[dataset.samples[3].frame]
    for k in range(4):
        future = run[dataset.samples[3].frame + k + 1]
        expected = point_to_ego(future["x"], future["y"], here["x"], here["y"], here["theta"])
        assert np.allclose(sample["waypoints"][k].numpy(), expected, atol=1e-4)
    # Moving forward at speed v for 0.5 s lands about v/2 metres ahead.
    moving = [i for i in range(len(dataset)) if dataset[i]["speed"].item() > 3.0]
    assert moving
    s = dataset[moving[0]]
    assert s["waypoints"][0, 0].item() == pytest.approx(0.5 * s["speed"].item(), abs=1.5)
    val = DrivingDataset(dataset_root, "val", with_semantic=False)
    assert len(val) > 0 and "semantics" not in val[0]


def test_interrupted_collection_resumes(dataset_root, tiny_profile, tmp_path):
    root = tmp_path / "copy"
    shutil.copytree(dataset_root, root)
    manifest = read_manifest(root)
    removed = root / manifest["runs"][0]["folder"]
    shutil.rmtree(removed)
    leftover = removed.with_name(removed.name + ".tmp-99999")
    (leftover / "rgb").mkdir(parents=True)  # what a killed worker leaves behind
    untouched = root / manifest["runs"][1]["folder"] / "run.json"
    before = untouched.stat().st_mtime_ns
    logs = []
    collect(tiny_profile, root, workers=1, log=logs.append)
    assert not leftover.exists()
    assert (removed / "run.json").is_file()
    assert untouched.stat().st_mtime_ns == before
    assert any("2 already complete, 1 to go" in line for line in logs)
    from cogtf_bench.data.collection import light_counts, read_measurements

    counts = light_counts(
        [read_measurements(root / r["folder"]) for r in read_manifest(root)["runs"]]
    )
    assert logs[-1].endswith(
        f"{counts['red_approaches']} red/yellow approaches of {counts['approaches']} signalised "
        f"approaches; red-visible moving frames: {counts['red_visible_frames']} "
        f"({100 * counts['red_visible_frames'] / counts['frames']:.1f} % of frames)"
    )
    assert verify_dataset(root) == []


def test_corrupted_and_missing_files_are_named(dataset_root, tmp_path):
    root = tmp_path / "copy"
    shutil.copytree(dataset_root, root)
    run_dir = root / read_manifest(root)["runs"][0]["folder"]
    png = run_dir / "rgb" / "0002.png"
    png.write_bytes(png.read_bytes()[:100])
    npz = run_dir / "lidar" / "0001.npz"
    data = bytearray(npz.read_bytes())
    data[-10] ^= 0xFF
    npz.write_bytes(bytes(data))
    (run_dir / "semantic" / "0003.png").unlink()
    problems = "\n".join(verify_dataset(root))
    assert "0002.png: truncated" in problems
    assert "0001.npz: corrupted" in problems
    assert "0003.png: missing" in problems


def test_missing_manifest_says_how_to_fix(tmp_path):
    with pytest.raises(DatasetError, match="collect"):
        DrivingDataset(tmp_path)


def test_plan_rotates_weathers_and_rejects_town05_training(tiny_profile):
    jobs = plan_jobs(tiny_profile, root=None)
    assert [j.key.weather for j in jobs[:2]] == ["ClearNoon", "WetSunset"]
    with pytest.raises(ValueError, match="Town05"):
        CollectionProfile(
            route_sets=[RouteSetSelection("Town05", "town05_short")], weathers=["ClearNoon"]
        ).validate()


def test_the_tl_label_records_whether_the_governing_head_is_in_view(tmp_path):
    # Eastbound through Town05's signalised junction g2_2 (stop line at x = 229): its head is in
    # the camera ~20 m before the line and out of the crop a few metres before it.
    from cogtf_bench.data.collection import governing_head_in_view
    from cogtf_bench.environments.sumo import CogTFEnv
    from cogtf_bench.planning.route_files import RouteDefinition, write_routes

    route_file = tmp_path / "straight.xml"
    write_routes(route_file, [RouteDefinition("east", "Town05",
                                              [(150.0, 214.75, 0.0), (300.0, 214.75, 0.0)])])  # fmt: skip
    env = CogTFEnv("Town05Short", config={"traffic": {"vehicles": 0, "pedestrians": 0},
                                          "scenarios": False, "warmup": 0.0,
                                          "route_set": str(route_file)})  # fmt: skip
    try:
        _, info = env.reset(seed=0)
        flags = {}
        for x_at in (150.0, 209.0, 225.0):
            while env.ego.x < x_at:
                _, _, _, _, info = env.step(np.array([0.0, 0.5, 0.0], np.float32))
            light = info["privileged"]["traffic_light"]
            boxes = env.render_sensors(("traffic_light_boxes",))["traffic_light_boxes"]
            flags[x_at] = governing_head_in_view(light, boxes, env.scene.heads)
            if x_at == 209.0:
                assert light["tls_id"] == "g2_2" and boxes  # the head at the junction's far side
                # Another link of the same junction (not a link this head shows): not in view.
                other = {**light, "link_index": 0}
                assert not governing_head_in_view(other, boxes, env.scene.heads)
    finally:
        env.close()
    assert flags == {150.0: None, 209.0: True, 225.0: False}


def test_tl_visibility_mask_from_the_recorded_flag(dataset_root, tmp_path):
    data = DrivingDataset(dataset_root, "val", with_semantic=False, with_lidar=False,
                          with_tl_visibility=True)  # fmt: skip
    records = [m for run in data.measurements for m in run]
    assert all("traffic_light_in_view" in m for m in records)
    for m in records:  # None exactly where no light governs the route within 30 m
        assert (m["traffic_light_in_view"] is None) == (m["traffic_light_distance"] is None)
    for i in range(len(data)):
        sample = data.samples[i]
        flag = data.measurements[sample.run][sample.frame]["traffic_light_in_view"]
        assert data[i]["tl_in_view"].item() == (0.0 if flag is False else 1.0)
    assert "tl_in_view" not in DrivingDataset(dataset_root, "val", with_semantic=False)[0]
    # A collection from before the flag is refused, naming the fix.
    root = tmp_path / "old"
    shutil.copytree(dataset_root, root)
    for path in root.glob("*/*/measurements.json"):
        frames = json.loads(path.read_text())
        path.write_text(json.dumps([{k: v for k, v in m.items() if k != "traffic_light_in_view"}
                                    for m in frames]))  # fmt: skip
    with pytest.raises(DatasetError, match="collect the data again"):
        DrivingDataset(root, "val", with_tl_visibility=True)


def _frame(distance, state="proceed", in_view=None, speed=5.0):
    return {"traffic_light_distance": distance, "traffic_light_state": state,
            "traffic_light_in_view": in_view, "speed": speed}  # fmt: skip


def test_light_counts_count_red_approaches_and_red_visible_moving_frames():
    from cogtf_bench.data.collection import light_counts

    run = [
        _frame(None),
        _frame(28.0, "stop", False),  # approach 1, red, head not in view
        _frame(20.0, "stop", True),  # red-visible, moving
        _frame(12.0, "stop", True, speed=0.0),  # visible but standing: not counted
        _frame(12.0, "proceed", True),  # turned green: still approach 1
        _frame(29.0, "proceed", True),  # distance jumps up: line passed, approach 2 (green)
        _frame(21.0, "proceed", True),
        _frame(None),
        _frame(25.0, "stop", True),  # approach 3, red, visible and moving
    ]
    other = [_frame(30.0, "proceed", None), _frame(22.0, "stop", False)]  # approach 4, red
    counts = light_counts([run, other])
    assert counts == {"frames": 11, "approaches": 4, "red_approaches": 3, "red_visible_frames": 2}
    old = [{k: v for k, v in f.items() if k != "traffic_light_in_view"} for f in run]
    assert light_counts([old])["red_visible_frames"] is None  # collected before the flag
