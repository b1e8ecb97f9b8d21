"""`cogtf-bench collect`: the expert drives route runs and records imitation data at 2 Hz.

Jobs (one route run each: town, route set, route, weather, seed) go through an executor (a local
process pool by default, one SUMO per worker); each drives its route through the episode runner
(cogtf_bench/episode.py) with two hooks: the frame recorder, then the steer noise. Sensors are
rendered only on recorded ticks: the environment runs without per-step sensors and
:meth:`CogTFEnv.render_sensors` is called every ``1 / record_hz`` seconds. An interrupted
collection resumes: complete runs are skipped, temporary folders of interrupted ones are removed
and their runs redone.

Profiles (``envs/collection.yaml``): ``quick`` (a few thousand frames, minutes on a laptop) and
``paper`` (≈150k frames over the seven training towns and 14 weathers, as TransFuser's dataset),
each with a Town05 validation split.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import cv2
import numpy as np

from cogtf_bench.atomic_files import write_json_atomic
from cogtf_bench.configuration import ConfigError, from_mapping, load_yaml, to_mapping
from cogtf_bench.data.format import (
    MEASUREMENTS_FILE,
    RUN_FILE,
    TMP_MARKER,
    RunKey,
    finish_run,
    is_complete,
    read_run,
    remove_leftovers,
    temporary_run_dir,
    write_manifest,
)
from cogtf_bench.episode import EpisodeHook, SteerNoise, run_episode
from cogtf_bench.execution.executor import make_executor
from cogtf_bench.execution.interrupts import keep_on_interrupt
from cogtf_bench.execution.progress import eta
from cogtf_bench.execution.workers import release_worker_resource, worker_resource
from cogtf_bench.geometry import point_to_ego
from cogtf_bench.planning.route_files import RouteDefinition, load_route_set
from cogtf_bench.resources import envs_dir
from cogtf_bench.sensors.tl_view import TLViewConfig

if TYPE_CHECKING:
    from cogtf_bench.planning.dense_route import DenseRoute
    from cogtf_bench.world.road_network import RoadNetwork

COLLECTION_FILE = "collection.yaml"
EVALUATION_TOWN = "Town05"


@dataclass(frozen=True)
class RouteSetSelection:
    """Which routes of one route set a profile drives. ``routes``: how many (None: all).
    ``order``: which ones: ``file`` the first ``routes`` of the file; ``signalised`` the
    ``routes`` that pass the most signalised junctions (crossings of a junction with a traffic
    light on the route's approach, :func:`signalised_crossings`), ties in file order; either way
    they are driven in file order."""

    town: str
    route_set: str
    routes: int | None = None
    split: str = "train"  # "train" or "val"
    order: Literal["file", "signalised"] = "file"


@dataclass(frozen=True)
class CollectionProfile:
    """A data-collection profile (envs/collection.yaml).

    route_sets: what to drive. weathers: the weather presets used (names, see
    cogtf_bench/sensors/weather.py); each route run takes ``weathers_per_route`` of them, rotating
    with the route index so the set is covered evenly. seeds: repetitions with different traffic
    seeds. record_hz: frames per simulated second (TransFuser: 2). steer_noise_std: Gaussian noise
    added to the expert's steering for recovery data (0: none); applied in bursts of
    ``noise_duration`` s every ``noise_period`` s. raw_points: also store raw LiDAR points.
    traffic: overrides of the environment's traffic section (e.g. fewer vehicles).
    seconds_per_metre: the route timeout while collecting (the leaderboard's 0.8 s/m + 5 s ends
    tiny routes that start at a red light before the expert has crossed the junction; data runs
    are not scored, so they get more time).
    light_offsets: the environment's ``light_offsets`` (``program``: the nets' programs from time
    0, as before; ``seeded``: each junction's phase offset drawn from the run's seed,
    cogtf_bench/environments/config.py).
    light_cycle: the environment's ``light_cycle`` (``program``: the nets' own programs;
        ``carla``: CARLA's default cycle, one approach green at a time, as the evaluation).
    tl_view: also record the TL view (sensors/tl_view.py; ``{}`` native pixels, the quick
        profile's, ``{width: 426}`` the paper's): ``tl_view/0000.png`` and the heads' boxes in
        its pixels, ``tl_view_boxes`` (docs/data_format.md). None (the default): not recorded,
        the data as before.
    """

    route_sets: list[RouteSetSelection]
    weathers: list[str]
    weathers_per_route: int = 1
    seeds: list[int] = field(default_factory=lambda: [0])
    record_hz: float = 2.0
    steer_noise_std: float = 0.0
    noise_period: float = 10.0
    noise_duration: float = 1.0
    raw_points: bool = False
    traffic: dict[str, Any] = field(default_factory=dict)
    seconds_per_metre: float = 2.5
    light_offsets: Literal["program", "seeded"] = "program"
    light_cycle: Literal["program", "carla"] = "program"
    tl_view: TLViewConfig | None = None

    def validate(self) -> None:
        if not self.route_sets:
            raise ConfigError("route_sets must not be empty")
        if not 1 <= self.weathers_per_route <= len(self.weathers):
            raise ConfigError(f"weathers_per_route must be 1..{len(self.weathers)}")
        if self.record_hz <= 0 or self.record_hz > 20:
            raise ConfigError("record_hz must be in (0, 20]")
        for selection in self.route_sets:
            if selection.split not in ("train", "val"):
                raise ConfigError(f"route_sets: split {selection.split!r} must be 'train' or 'val'")
            if selection.split == "train" and selection.town == EVALUATION_TOWN:
                raise ConfigError("Town05 is the evaluation town: use it only with split: val")


def load_collection_profile(name: str, path: Path | None = None) -> CollectionProfile:
    """A named profile from envs/collection.yaml (errors name the bad key)."""
    path = path or envs_dir() / COLLECTION_FILE
    data = load_yaml(path) or {}
    if name not in data:
        raise ConfigError(
            f"{path}: no collection profile {name!r}; available: {', '.join(sorted(data))}"
        )
    return from_mapping(CollectionProfile, data[name], where=f"{path}:{name}")


@dataclass(frozen=True)
class CollectionJob:
    """One route run to record."""

    key: RunKey
    split: str
    root: str
    profile: CollectionProfile


def plan_jobs(profile: CollectionProfile, root: Path) -> list[CollectionJob]:
    """Every route run of a profile, in a deterministic order (grouped by town)."""
    from cogtf_bench.sensors.weather import weather_preset

    for name in profile.weathers:
        weather_preset(name)  # fails early, naming a bad weather
    jobs = []
    for selection in profile.route_sets:
        for route_number, route in enumerate(selected_routes(selection)):
            for k in range(profile.weathers_per_route):
                weather = profile.weathers[
                    (route_number * profile.weathers_per_route + k) % len(profile.weathers)
                ]
                for seed in profile.seeds:
                    key = RunKey(selection.town, selection.route_set, route.id, weather, seed)
                    jobs.append(CollectionJob(key, selection.split, str(root), profile))
    return jobs


def selected_routes(selection: RouteSetSelection) -> list[RouteDefinition]:
    """The routes of ``selection`` (its ``routes`` and ``order``), in file order."""
    routes = load_route_set(selection.route_set)
    count = len(routes) if selection.routes is None else selection.routes
    if selection.order == "file":
        return routes[:count]
    from cogtf_bench.environments.config import make_env_config
    from cogtf_bench.planning.dense_route import plan_route
    from cogtf_bench.world.road_network import RoadNetwork

    network = RoadNetwork.load(make_env_config(None, {"route_set": selection.route_set}).net_path)
    crossings = [signalised_crossings(network, plan_route(network, r.keypoints)) for r in routes]
    ranked = sorted(range(len(routes)), key=lambda k: (-crossings[k], k))[:count]
    return [routes[k] for k in sorted(ranked)]


def signalised_crossings(network: RoadNetwork, route: DenseRoute) -> int:
    """How many junction crossings of a dense route have a traffic light on their approach."""
    from cogtf_bench.planning.route_generation import junction_crossings

    return sum(crossing.signalised for crossing in junction_crossings(network, route))


def _worker_env(town: str, route_set: str, profile: CollectionProfile):
    """The worker's environment, kept between jobs of the same town, route set, lights and TL
    view."""
    from cogtf_bench.environments.sumo import CogTFEnv

    sensors: dict[str, Any] = {"observations": []}
    key: tuple = ("collect", town, route_set, profile.light_offsets, profile.light_cycle)
    if profile.tl_view is not None:
        sensors["tl_view"] = to_mapping(profile.tl_view)
        key += (profile.tl_view,)
    config = {
        "town": town,
        "route_set": route_set,
        "sensors": sensors,
        "traffic": dict(profile.traffic),
        "criteria": {"seconds_per_metre": profile.seconds_per_metre},
        "light_offsets": profile.light_offsets,
        "light_cycle": profile.light_cycle,
    }
    return worker_resource(key, lambda: CogTFEnv(config=config), lambda env: env.close())


class FrameRecorder(EpisodeHook):
    """Writes a frame (sensors and measurements) every ``every`` steps, with the expert's action
    before any steer noise; ``seconds``: wall time spent rendering and writing."""

    def __init__(self, env, run_dir: Path, expert, key: RunKey, profile: CollectionProfile):
        self.env, self.run_dir, self.expert = env, run_dir, expert
        self.key, self.profile = key, profile
        self.every = max(1, int(round(1.0 / (profile.record_hz * env.config.step_length))))
        self.records: list[dict[str, Any]] = []
        self.seconds = 0.0

    def on_action(self, step, observation, info, action):
        if step % self.every == 0:
            start = time.perf_counter()
            self.records.append(_record_frame(self.env, self.run_dir, len(self.records), info,
                                              observation, action, self.expert, self.key, self.profile))  # fmt: skip
            self.seconds += time.perf_counter() - start
        return action


def collect_route(job: CollectionJob) -> dict[str, Any]:
    """Drive one route run with the expert and write its folder; returns its summary."""
    from cogtf_bench.driving.config import build_agent, load_agent_spec

    key, profile, root = job.key, job.profile, Path(job.root)
    if is_complete(root, key):
        return {"folder": key.folder, "skipped": True}
    env = _worker_env(key.town, key.route_set, profile)
    tmp = temporary_run_dir(root, key)
    wall = time.perf_counter()
    expert = build_agent(load_agent_spec("expert"), ego=env.config.ego)
    recorder = FrameRecorder(env, tmp, expert, key, profile)
    noise = SteerNoise(
        profile.steer_noise_std, profile.noise_period, profile.noise_duration, key.seed
    )
    result = run_episode(env, expert, key.route_id, key.seed, weather=key.weather,
                         hooks=(recorder, noise))  # fmt: skip
    write_json_atomic(tmp / MEASUREMENTS_FILE, recorder.records, indent=None)
    record = result.record
    run_info = {
        "split": job.split,
        "frames": len(recorder.records),
        "steps": result.steps,
        "record_hz": profile.record_hz,
        "status": record["status"],
        "route_record": record,
        "wall_seconds": time.perf_counter() - wall,
        "render_seconds": recorder.seconds,
        "lights": run_lights(profile),
    }
    if profile.tl_view is not None:  # the view's geometry (docs/conventions.md "The TL view")
        run_info["tl_view"] = tl_view_record(env.sensors.tl_camera, profile.tl_view)
    finish_run(tmp, root, key, run_info)
    return {"folder": key.folder, "skipped": False, "frames": len(recorder.records),
            "status": record["status"], "wall_seconds": run_info["wall_seconds"]}  # fmt: skip


def governing_head_in_view(
    light: Mapping[str, Any], boxes: Sequence[Mapping[str, Any]], heads: Sequence[Any]
) -> bool | None:
    """Whether the camera shows a head of the light that governs the ego's route.

    ``light`` is ``info["privileged"]["traffic_light"]`` (the next stop line within 30 m:
    ``tls_id``, ``link_index``; ``tls_id`` empty when there is none), ``boxes`` the camera's
    ``traffic_light_boxes`` of the same frame (heads facing the camera with at least one visible
    pixel, ``index`` into ``heads``), ``heads`` the scene's :class:`TrafficLightHead` list. True
    when a box shows a head of that junction whose links include the route's link; False when
    none does; None when no light governs the route within 30 m (the TL label is "proceed"
    whatever the image shows)."""
    if not light.get("tls_id"):
        return None
    link = light["link_index"]
    return any(
        box["tls_id"] == light["tls_id"] and link in heads[box["index"]].link_indices
        for box in boxes
    )


MOVING_SPEED = 0.1  # m/s: at or above it a frame "moves" (the dataset's idle threshold)
APPROACH_RESET_M = 5.0  # m: the next light's distance jumps up by more than this (line passed)


def red_visible(frame: Mapping[str, Any]) -> bool | None:
    """Whether a recorded frame is red-visible: its label says ``stop`` (a red, yellow or
    red-yellow light governs the route within 30 m), the governing head is in the camera image
    (``traffic_light_in_view`` true) and the ego moves (speed >= :data:`MOVING_SPEED`). None for
    data collected before ``traffic_light_in_view``."""
    if "traffic_light_in_view" not in frame:
        return None
    return (frame["traffic_light_state"] == "stop" and frame["traffic_light_in_view"] is True
            and frame["speed"] >= MOVING_SPEED)  # fmt: skip


def light_counts(runs: Sequence[Sequence[Mapping[str, Any]]]) -> dict[str, int | None]:
    """Red/yellow approaches and red-visible frames of recorded runs (lists of measurements).

    An approach is a maximal stretch of consecutive frames with a governing light within 30 m
    (``traffic_light_distance`` not null) whose distance does not jump up by more than
    :data:`APPROACH_RESET_M` (a jump: the ego passed a stop line and the next light governs); a
    red/yellow approach is one with at least one ``stop`` frame (red, yellow or red-yellow on
    the route's link). Red-visible frames: :func:`red_visible`. Returns
    ``{"frames", "approaches", "red_approaches", "red_visible_frames"}``; the last is None for
    data collected before ``traffic_light_in_view``.
    """
    counts: dict[str, int | None] = {"frames": 0, "approaches": 0, "red_approaches": 0}
    visible: int | None = 0
    for records in runs:
        previous, red = None, False
        for frame in records:
            distance = frame.get("traffic_light_distance")
            stop = frame["traffic_light_state"] == "stop"
            new = distance is not None and (
                previous is None or distance > previous + APPROACH_RESET_M
            )
            if new or distance is None:
                counts["red_approaches"] += red
                red = False
            counts["approaches"] += new
            red = red or (distance is not None and stop)
            previous = distance
            seen = red_visible(frame)
            visible = None if seen is None or visible is None else visible + seen
        counts["red_approaches"] += red
        counts["frames"] += len(records)
    return {**counts, "red_visible_frames": visible}


def light_summary(root: Path, manifest: Mapping[str, Any]) -> str:
    """One line of :func:`light_counts` over the manifest's runs (the collection summary)."""
    counts = light_counts([read_measurements(root / run["folder"]) for run in manifest["runs"]])
    frames, visible = max(counts["frames"], 1), counts["red_visible_frames"]
    seen = (
        "n/a (collected before traffic_light_in_view)"
        if visible is None
        else f"{visible} ({100 * visible / frames:.1f} % of frames)"
    )
    return (f"{counts['red_approaches']} red/yellow approaches of {counts['approaches']} "
            f"signalised approaches; red-visible moving frames: {seen}")  # fmt: skip


def tl_view_record(camera, view: TLViewConfig | None = None) -> dict[str, Any]:
    """What run.json says of the TL view: its size (px) and intrinsics ``K`` (3 × 3, the
    camera's ``intrinsics()``: pixel centres at integer coordinates) — the frame it covers —
    and ``view``, the ``sensors.tl_view`` that rendered it (what an evaluation of a model whose
    TL detector reads the view asks the environment for)."""
    record = {"size": list(camera.shape), "K": camera.config.intrinsics().tolist(),
              "window": list(camera.config.window), "frame": [camera.config.width, camera.config.height]}  # fmt: skip
    if view is not None:
        record["view"] = to_mapping(view)
    return record


def _record_frame(
    env, run_dir: Path, index: int, info, observation, action, expert, key: RunKey, profile
) -> dict:
    tl_view = profile.tl_view is not None
    sensors = env.render_sensors(
        ("rgb", "semantic", "lidar", "traffic_light_boxes")
        + (("lidar_points",) if profile.raw_points else ())
        + (("tl_view", "tl_view_boxes") if tl_view else ())
    )
    name = f"{index:04d}"
    cv2.imwrite(
        str(run_dir / "rgb" / f"{name}.png"), cv2.cvtColor(sensors["rgb"], cv2.COLOR_RGB2BGR)
    )
    cv2.imwrite(str(run_dir / "semantic" / f"{name}.png"), sensors["semantic"])
    counts = np.round(sensors["lidar"] * 5.0).astype(np.uint8)
    np.savez_compressed(run_dir / "lidar" / f"{name}.npz", counts=counts)
    if profile.raw_points:
        np.savez_compressed(
            run_dir / "points" / f"{name}.npz", points=sensors["lidar_points"].astype(np.float32)
        )
    if tl_view:
        (run_dir / "tl_view").mkdir(exist_ok=True)
        image = cv2.cvtColor(sensors["tl_view"], cv2.COLOR_RGB2BGR)
        cv2.imwrite(str(run_dir / "tl_view" / f"{name}.png"), image)
    privileged = info["privileged"]
    ego = privileged["ego"]
    decision = expert.last_decision
    light = privileged["traffic_light"]
    target = observation["target_point"]
    record = {
        "frame": index,
        "time": info["time"],
        "x": ego["x"],
        "y": ego["y"],
        "theta": ego["yaw"],
        "speed": ego["speed"],
        "target_speed": decision.get("target_speed", 0.0),
        "target_point": [float(target[0]), float(target[1])],
        "command": int(observation["command"]),
        "steer": float(action[0]),
        "throttle": float(action[1]),
        "brake": float(action[2]),
        "weather": key.weather,
        "is_red_light_present": bool(decision.get("is_red_light_present", False)),
        "is_vehicle_present": bool(decision.get("is_vehicle_present", False)),
        "is_pedestrian_present": bool(decision.get("is_pedestrian_present", False)),
        "traffic_light_state": light["state"],
        "traffic_light_distance": light["distance"] if math.isfinite(light["distance"]) else None,
        "traffic_light_boxes": sensors["traffic_light_boxes"],
        "traffic_light_in_view": governing_head_in_view(
            light, sensors["traffic_light_boxes"], env.scene.heads
        ),
        "route_progress_m": privileged["route"]["progress_m"],
    }
    if tl_view:
        record["tl_view_boxes"] = sensors["tl_view_boxes"]
    return record


def run_lights(profile: CollectionProfile) -> dict[str, str]:
    """The light world a run is recorded in (run.json ``lights``; absent in runs recorded
    before ``light_cycle`` existed, which ran the nets' programs from time 0)."""
    return {"cycle": profile.light_cycle, "offsets": profile.light_offsets}


OLD_LIGHTS = {"cycle": "program", "offsets": "program"}  # what a run.json without ``lights`` ran


def check_lights(root: Path, profile: CollectionProfile, profile_name: str) -> None:
    """Refuse to add to (or reuse) a data folder whose complete runs were recorded under other
    lights than the profile's: a study would train on one world and score in another."""
    wanted = run_lights(profile)
    for run_file in sorted(root.glob(f"*/*/{RUN_FILE}")):
        if TMP_MARKER in run_file.parent.name:
            continue
        got = read_run(run_file.parent).get("lights", OLD_LIGHTS)
        if got != wanted:
            raise ConfigError(
                f"{root} holds runs recorded with light_cycle {got['cycle']}, light_offsets "
                f"{got['offsets']} ({run_file.parent.relative_to(root)}); profile {profile_name} "
                f"runs light_cycle {wanted['cycle']}, light_offsets {wanted['offsets']} "
                f'(docs/conventions.md, "Traffic lights"): delete {root} and what was trained '
                "and scored on it (a study's runs/ and results/ folders), or collect into another "
                "--out"
            )


def collect(
    profile: str | CollectionProfile,
    root: Path,
    workers: int = 2,
    log=print,
    executor: str = "local",
    address: str | None = None,
    name: str | None = None,
) -> dict[str, Any]:
    """Collect a whole profile (a name in envs/collection.yaml, or a profile) into ``root``,
    resuming what an earlier run left; returns the manifest. ``executor``, ``address``: where
    the route runs go (cogtf_bench/execution/executor.py, make_executor). ``name``: the
    profile's name in the log (default: ``profile`` where it is a name, else "custom")."""
    profile_name = name or (profile if isinstance(profile, str) else "custom")
    if isinstance(profile, str):
        profile = load_collection_profile(profile)
    root.mkdir(parents=True, exist_ok=True)
    for path in remove_leftovers(root):
        log(f"removed the interrupted run {path}")
    check_lights(root, profile, profile_name)
    jobs = plan_jobs(profile, root)
    pending = [job for job in jobs if not is_complete(root, job.key)]
    log(f"collect {profile_name}: {len(jobs)} route runs, {len(jobs) - len(pending)} already complete, "
        f"{len(pending)} to go, {workers} worker(s)")  # fmt: skip
    pool = make_executor(min(workers, max(1, len(pending))), executor, address)
    start = time.perf_counter()
    frames = 0
    with keep_on_interrupt(lambda: _kept(root, profile_name)):
        try:
            for done, (job, summary) in enumerate(
                pool.map_unordered(collect_route, pending, on_lost=_lost_run), start=1
            ):
                frames += summary.get("frames", 0)
                elapsed = time.perf_counter() - start
                log(f"[{done}/{len(pending)}] {job.key.folder}: {summary.get('frames', 0)} frames, "
                    f"{summary.get('status', 'skipped')} ({frames / max(elapsed, 1e-9):.1f} frames/s "
                    f"overall, {eta(done, len(pending), elapsed)})")  # fmt: skip
                write_manifest(root, profile_name)
        finally:
            pool.close()  # after an interrupt: terminates the workers first
            release_worker_resource()
    manifest = write_manifest(root, profile_name)
    log(
        f"collect {profile_name}: {manifest['frames']} frames in {len(manifest['runs'])} runs at {root}"
    )
    log(f"collect {profile_name}: {light_summary(root, manifest)}")
    return manifest


def _lost_run(job: CollectionJob, message: str) -> dict[str, Any]:
    # Its temporary folder (if any) is removed by the next run, which redoes the run.
    return {"folder": job.key.folder, "skipped": False, "frames": 0, "status": f"not recorded ({message})"}  # fmt: skip


def _kept(root: Path, profile_name: str) -> str:
    """After an interrupt (workers stopped): drop the unfinished runs, say what is complete."""
    removed = remove_leftovers(root)
    manifest = write_manifest(root, profile_name)
    return (f"kept {len(manifest['runs'])} complete route runs ({manifest['frames']} frames) in "
            f"{root}, removed {len(removed)} unfinished")  # fmt: skip


def frame_targets(measurements: list[dict[str, Any]], index: int, horizon: int = 4) -> np.ndarray:
    """The ``horizon`` future ego positions after frame ``index`` in that frame's ego frame (m).

    At 2 Hz the next four frames are the poses 0.5, 1.0, 1.5 and 2.0 s ahead (docs/design.md §3).
    """
    here = measurements[index]
    points = []
    for k in range(1, horizon + 1):
        future = measurements[index + k]
        points.append(point_to_ego(future["x"], future["y"], here["x"], here["y"], here["theta"]))
    return np.asarray(points, dtype=np.float32)


def read_measurements(run_dir: Path) -> list[dict[str, Any]]:
    """The per-frame records of a run folder."""
    return json.loads((run_dir / MEASUREMENTS_FILE).read_text(encoding="utf-8"))
