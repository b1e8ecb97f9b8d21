"""`cogtf-bench bench tl-view`: what the TL view (sensors/tl_view.py, issue 21 item 1) costs and
what it shows.

1. Rendering, per environment step: one environment (the pure-pursuit follower on ``preset``'s
   routes, its traffic), each step rendering what a recorded frame renders — the camera's 256 px
   crop with semantic labels and TL boxes, and the LiDAR BEV — and, timed apart on the same
   inputs, the quick (400 × 160) and paper (426 × 170) TL views with their boxes (no semantic
   labels, as the suite renders them). Ratios against the step without a TL view, same run.
2. The detector per training sample: one optimiser step (forward, CenterNet loss, backward,
   Adam) of the profile's detector on a batch of random images with one box each, on the model
   image (quick 128 px, paper 256 px) and on the TL views; milliseconds per sample.
3. A head's size in pixels at 10, 20 and 30 m (its box centre that far ahead, 3 m right, facing
   the camera; Town05's heads, the median over those drawn): the box w × h the renderer reports
   and the head's rendered pixels in the quick model image (the 256 px crop's, area-downsampled
   to 128 px as the models read it), the 256 px crop, and both TL views.
4. How far before the stop line each Town05 head leaves the crop and the TL view
   (benchmarks/head_visibility.py, pure geometry).
5. A TL-feature row per training sample: one optimiser step (forward with its frozen detector,
   the waypoint loss, backward, Adam) of ``early_fusion_tl`` at the profile's sizes on random
   inputs, its detector reading the model image (the paper's rows) and each TL view (model
   config ``tl_input: tl_view``); milliseconds per sample.
"""

from __future__ import annotations

import math
import time

import cv2
import numpy as np

from cogtf_bench.benchmarks.env_bench import timed_drive
from cogtf_bench.benchmarks.head_visibility import head_leave_distances, summary
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.resources import envs_dir
from cogtf_bench.sensors.camera import Camera, CameraConfig
from cogtf_bench.sensors.scene import LAMP_RED, TRAFFIC_LIGHT, StaticScene, dynamic_boxes
from cogtf_bench.sensors.tl_view import TL_VIEW_SIZES, tl_view_camera

VIEWS = ("quick", "paper")


def facing_pose(
    camera: Camera, index: int, ahead: float, left: float
) -> tuple[float, float, float]:
    """The ego pose (x, y, yaw; world frame) whose camera sees head ``index``'s box centre
    ``ahead`` m forward and ``left`` m to the left, looking against the head's facing."""
    g = camera._head_box[index]
    yaw = camera.scene.heads[index].yaw + math.pi
    c, s = math.cos(yaw), math.sin(yaw)
    cam_x, cam_y = g[0] - (c * ahead - s * left), g[1] - (s * ahead + c * left)
    mount = camera.config.mount_x
    return cam_x - c * mount, cam_y - s * mount, yaw


CROP = "camera crop + semantic + TL boxes"
RENDER_PARTS = (CROP, "lidar BEV", "TL view quick 400x160", "TL view paper 426x170")


def render_cost(
    preset: str = "Town05Short", routes: int = 1, steps: int = 200, seed: int = 0
) -> list[str]:
    """Part 1: ms per step (wall, and CPU of this thread: SUMO runs in it through libsumo, so
    the CPU column holds where other processes share the cores) of the environment, the recorded
    sensors and each TL view."""
    env = CogTFEnv(preset, config={"sensors": {"observations": []}})
    try:
        timer = _RenderTimer(env)
        cpu = time.thread_time()
        wall = sum(timed_drive(env, r, seed, steps, timer.step) for r in env.route_ids[:routes])
        cpu = time.thread_time() - cpu  # resets included (a few ms a route)
    finally:
        env.close()
    count = routes * steps
    ms = {"env.step": (wall - sum(timer.wall.values()), cpu - sum(timer.cpu.values()))}
    ms.update({k: (timer.wall[k], timer.cpu[k]) for k in timer.wall})
    ms = {k: (1000.0 * w / count, 1000.0 * c / count) for k, (w, c) in ms.items()}
    lines = [f"rendering, {preset}: {routes} route(s) x {steps} steps, traffic, one process "
             "(ms per step: wall, CPU)"]  # fmt: skip
    lines += [f"  {name:36s} {w:7.2f} {c:7.2f}" for name, (w, c) in ms.items()]
    for k, clock in enumerate(("wall", "CPU")):
        base = ms["env.step"][k] + ms[CROP][k] + ms["lidar BEV"][k]
        for view, name in zip(VIEWS, RENDER_PARTS[2:], strict=True):
            lines.append(f"  {clock}, {view} TL view: step + recorded sensors with / without "
                         f"{(base + ms[name][k]) / base:.3f}; TL view / camera crop "
                         f"{ms[name][k] / ms[CROP][k]:.2f}")  # fmt: skip
    return lines


class _RenderTimer:
    """Renders, after each step, the recorded sensors and both TL views on the same inputs,
    and PNG-encodes the three images as `collect` writes them; ``wall`` and ``cpu`` (this
    thread's) seconds per part."""

    def __init__(self, env: CogTFEnv) -> None:
        self.env, suite = env, env.sensors
        self.views = [Camera(tl_view_camera(suite.config.camera, TL_VIEW_SIZES[v]), suite.scene)
                      for v in VIEWS]  # fmt: skip
        self.wall = dict.fromkeys((*RENDER_PARTS, "PNG crop", "PNG quick", "PNG paper"), 0.0)
        self.cpu = dict.fromkeys(self.wall, 0.0)
        env.reset(options={"route": env.route_ids[0]})
        pose = (env.ego.x, env.ego.y, env.ego.yaw, dynamic_boxes(env._actors))
        for camera in (suite.camera, *self.views):  # kernels and weather tables, untimed
            camera.render(*pose)
        suite.lidar.histogram(*pose)

    def step(self) -> None:
        env, suite = self.env, self.env.sensors
        t = [(time.perf_counter(), time.thread_time())]
        dynamic = dynamic_boxes(env._actors)
        lamps = suite.scene.head_lamps({i: env.sim.traffic_light_state(i) for i in suite.tls_ids})
        args = (env.ego.x, env.ego.y, env.ego.yaw, dynamic, lamps, suite.weather)
        frames = [suite.camera.render(*args, semantic=True)]
        t.append((time.perf_counter(), time.thread_time()))
        suite.lidar.histogram(env.ego.x, env.ego.y, env.ego.yaw, dynamic)
        t.append((time.perf_counter(), time.thread_time()))
        for view in self.views:
            frames.append(view.render(*args, semantic=False))
            t.append((time.perf_counter(), time.thread_time()))
        for frame in frames:
            cv2.imencode(".png", frame.rgb)
            t.append((time.perf_counter(), time.thread_time()))
        for name, (wall, cpu) in zip(self.wall, np.diff(np.array(t), axis=0), strict=True):
            self.wall[name] += float(wall)
            self.cpu[name] += float(cpu)


def detector_cost(
    profile: str = "quick", batch: int = 16, iters: int = 5, threads: int = 0
) -> list[str]:
    """Part 2: ms per training sample (wall, and the process's CPU over all its threads) of the
    profile's detector on each input, the median of ``iters`` steps after one untimed."""
    import torch

    if threads:
        torch.set_num_threads(threads)
    side = 128 if profile == "quick" else 256
    shapes = {f"model image {side} px": (side, side)}
    for v in VIEWS:
        h, w = tl_view_camera(CameraConfig(), TL_VIEW_SIZES[v]).size
        shapes[f"TL view {v} {w}x{h}"] = (h, w)
    lines = [f"detector training step, {profile} size, batch {batch}, "
             f"{torch.get_num_threads()} thread(s), median of {iters} (ms per sample: wall, CPU)"]  # fmt: skip
    base = None
    for name, shape in shapes.items():
        wall, cpu = _train_steps(profile, batch, shape, iters)
        base = base or wall
        lines.append(
            f"  {name:28s} {wall:8.2f} {cpu:8.2f}  (wall {wall / base:.2f}x the model image)"
        )
    return lines


def _train_steps(
    profile: str, batch: int, shape: tuple[int, int], iters: int
) -> tuple[float, float]:
    """Median ms per sample (wall, process CPU) of optimiser steps on random (h, w) images."""
    import torch

    from cogtf_bench.models.tl_detector import TL_SIZES, TLDetector, detection_loss, encode_targets

    (h, w), times = shape, []
    torch.manual_seed(0)
    net = TLDetector(TL_SIZES[profile]).train()
    optimiser = torch.optim.Adam(net.parameters(), 1e-4)
    images = torch.rand(batch, 3, h, w) * 255.0
    boxes = [torch.tensor([[w * 0.6, h * 0.3, w * 0.6 + 4, h * 0.3 + 10]])] * batch
    labels = [torch.tensor([0])] * batch
    for _ in range(iters + 1):
        start = (time.perf_counter(), time.process_time())
        out = net(images)
        targets = encode_targets(boxes, labels, tuple(out["heatmap"].shape[-2:]), 3)
        loss = detection_loss(out, targets)
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        times.append((time.perf_counter() - start[0], time.process_time() - start[1]))
    wall, cpu = np.median(np.array(times[1:]), axis=0)
    return 1000.0 * float(wall) / batch, 1000.0 * float(cpu) / batch


def row_cost(
    profile: str = "quick",
    rows: tuple[str, ...] = ("early_fusion_tl",),
    batch: int = 16,
    iters: int = 5,
    threads: int = 0,
) -> list[str]:
    """Part 5: ms per training sample (wall, the process's CPU) of each TL-feature row, its
    detector on the model image and on each TL view, the median of ``iters`` steps after one
    untimed."""
    from dataclasses import replace

    import torch

    from cogtf_bench.models.registry import load_model_config

    if threads:
        torch.set_num_threads(threads)
    lines = [f"TL-feature row training step, {profile} size, batch {batch}, "
             f"{torch.get_num_threads()} thread(s), median of {iters} (ms per sample: wall, CPU)"]  # fmt: skip
    for row in rows:
        config = load_model_config(row, profile)
        inputs = {f"{row}, detector on the model image {config.image_size} px": (config, None)}
        for v in VIEWS:
            h, w = tl_view_camera(CameraConfig(), TL_VIEW_SIZES[v]).size
            inputs[f"{row}, detector on TL view {v} {w}x{h}"] = (replace(config, tl_input="tl_view"), (h, w))  # fmt: skip
        base = None
        for name, (cfg, size) in inputs.items():
            wall, cpu = _row_steps(cfg, batch, size, iters)
            base = base or wall
            lines.append(
                f"  {name:48s} {wall:8.2f} {cpu:8.2f}  (wall {wall / base:.2f}x the image's)"
            )
    return lines


def _row_steps(config, batch: int, view: tuple[int, int] | None, iters: int) -> tuple[float, float]:
    """Median ms per sample (wall, process CPU) of a row's optimiser steps on random inputs
    (with a TL view of ``view`` (h, w) px where its detector reads one)."""
    import torch

    from cogtf_bench.models.latency import example_inputs, example_targets
    from cogtf_bench.models.registry import build_model

    torch.manual_seed(0)
    model = build_model(config).train()
    optimiser = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], 1e-4)
    inputs = example_inputs(config, batch, **({"tl_view_size": view} if view else {}))
    targets, times = example_targets(config, batch), []
    for _ in range(iters + 1):
        start = (time.perf_counter(), time.process_time())
        loss = model.loss(model(**inputs), targets)["loss"]
        optimiser.zero_grad(set_to_none=True)
        loss.backward()
        optimiser.step()
        times.append((time.perf_counter() - start[0], time.process_time() - start[1]))
    wall, cpu = np.median(np.array(times[1:]), axis=0)
    return 1000.0 * float(wall) / batch, 1000.0 * float(cpu) / batch


def head_sizes(
    distances=(10.0, 20.0, 30.0), left: float = -3.0, town: str = "Town05", heads: int | None = None
) -> list[str]:
    """Part 3: a head's box and rendered pixels at each distance, in each image (the town's
    first ``heads`` heads; None: all)."""
    folder = envs_dir() / town
    scene = StaticScene.for_town(folder / f"{town}.net.xml", folder / "layout.json")
    cameras = {"crop 256 px": Camera(CameraConfig(), scene)}
    cameras.update({f"TL view {v}": Camera(tl_view_camera(CameraConfig(), TL_VIEW_SIZES[v]), scene)
                    for v in VIEWS})  # fmt: skip
    lamps = np.full(len(scene.heads), LAMP_RED, np.uint8)
    lines = [f"head sizes, {town}: box centre d m ahead, {-left:.0f} m right, facing the camera; "
             "median over heads drawn in every image: box w x h px (rendered head pixels)"]  # fmt: skip
    for d in distances:
        rows: dict[str, list[tuple[float, float, float]]] = {}
        for head in scene.heads[:heads]:
            pose = facing_pose(cameras["crop 256 px"], head.index, d, left)
            seen = {
                name: _head_in(c.render(*pose, lamps=lamps), head.index)
                for name, c in cameras.items()
            }
            if all(seen.values()):  # drawn in every image (not hidden by what stands in front)
                for name, value in _with_model_image(seen).items():
                    rows.setdefault(name, []).append(value)
        if not rows:
            lines.append(f"  {d:4.0f} m: no head drawn in every image")
            continue
        base = float(np.median([r[2] for r in rows["model image 128 px"]]))
        cells = []
        for name, values in rows.items():
            w, h, p = (float(np.median([r[k] for r in values])) for k in range(3))
            cells.append(f"{name} {w:g}x{h:g} ({p:.1f} px, {p / max(base, 1e-9):.1f}x)")
        lines.append(f"  {d:4.0f} m, {len(rows['crop 256 px'])} heads: " + "; ".join(cells))
    return lines


def _head_in(frame, index: int) -> tuple[float, float, float, np.ndarray] | None:
    """Head ``index``'s box w, h (px), its rendered pixels in the box and the (H, W) float mask
    of them, in one rendered frame (None where it is not reported)."""
    boxes = [t["box"] for t in frame.traffic_lights if t["index"] == index]
    if not boxes:
        return None
    x0, y0, x1, y1 = boxes[0]
    mask = np.zeros(frame.semantic.shape, np.float32)
    mask[y0 : y1 + 1, x0 : x1 + 1] = frame.semantic[y0 : y1 + 1, x0 : x1 + 1] == TRAFFIC_LIGHT
    return x1 - x0 + 1, y1 - y0 + 1, float(mask.sum()), mask


def _with_model_image(seen: dict) -> dict[str, tuple[float, float, float]]:
    """(w, h, pixels) per image, the quick model image first: the crop's box halved and its head
    mask area-downsampled to 128 px, as the quick models read the crop."""
    w, h, _, mask = seen["crop 256 px"]
    small = float(cv2.resize(mask, (128, 128), interpolation=cv2.INTER_AREA).sum())
    return {"model image 128 px": (w / 2, h / 2, small),
            **{name: value[:3] for name, value in seen.items()}}  # fmt: skip


def leave_distances(town: str = "Town05") -> list[str]:
    """Part 4: where the heads leave the crop and each TL view before their stop line."""
    folder = envs_dir() / town
    net, layout = folder / f"{town}.net.xml", folder / "layout.json"
    lines = [f"leaving the image before the stop line, {town} (geometry only)"]
    lines.append(f"  crop 256 px: {summary(head_leave_distances(net, layout))}")
    for v in VIEWS:
        camera = tl_view_camera(CameraConfig(), TL_VIEW_SIZES[v])
        lines.append(f"  TL view {v}: {summary(head_leave_distances(net, layout, camera=camera))}")
    return lines
