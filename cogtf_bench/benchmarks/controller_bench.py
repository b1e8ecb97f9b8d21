"""The learned agent's controller on perfect waypoints: peak cross-track error in junction turns.

``python -m cogtf_bench.benchmarks.controller_bench [--routes 4 8 16 20 28] [--seed 0]`` drives
each Town05 Short route (no traffic, no scenarios) first with the expert, recording its pose at
every 0.05 s step, then with :class:`ReplayAgent`: :class:`ModelAgent`'s own control path
(network every ``inference_every`` steps, the whole action repeated between them or, with
``pid_every_step``, the PID every step on the latest waypoints; TransFuser's PID) whose
"network" answers the expert's recorded positions 0.5, 1.0, 1.5 and 2.0 s after the current
time, in the current ego frame: the waypoints a perfect model would predict. The ego follows a
ghost of the expert, so stops and starts come with the waypoints.

The number compared is the **peak cross-track error** in each junction turn: the largest
distance of the ego's centre from the dense route (world frame, metres) while its nearest route
point lies in a turn (a run of LEFT/RIGHT road options, the junction's internal lanes) or the
``exit_m`` metres after it (where an under-damped controller overshoots). Both drivers are
measured against the same route, the expert with its own PID on the route itself.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from cogtf_bench.control.waypoint_pid import WaypointControllerConfig
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.episode import EpisodeHook, run_episode
from cogtf_bench.evaluation.model_agent import ModelAgent
from cogtf_bench.expert.agent import ExpertAgent
from cogtf_bench.geometry import world_to_ego
from cogtf_bench.planning.dense_route import DenseRoute
from cogtf_bench.planning.road_option import RoadOption

STEP_S = 0.05  # the simulation step
WAYPOINT_STEPS = (10, 20, 30, 40)  # the model's waypoints: 0.5, 1.0, 1.5, 2.0 s ahead, in steps
QUIET_TOWN = {"traffic": {"vehicles": 0, "pedestrians": 0}, "scenarios": False,
              "sensors": {"observations": []}}  # fmt: skip
TURNS = (int(RoadOption.LEFT), int(RoadOption.RIGHT))


class PoseRecorder(EpisodeHook):
    """The ego's (x, y, yaw) before every step (world frame, m / rad): ``poses`` (N, 3)."""

    reads_observations = False

    def __init__(self) -> None:
        self.rows: list[tuple[float, float, float]] = []

    def before_step(self, step: int, observation: dict[str, Any], info: dict[str, Any]) -> None:
        ego = info["privileged"]["ego"]
        self.rows.append((ego["x"], ego["y"], ego["yaw"]))

    @property
    def poses(self) -> np.ndarray:
        return np.asarray(self.rows, dtype=np.float64).reshape(-1, 3)


class ReplayAgent(ModelAgent):
    """:class:`ModelAgent` without a network: at a network step its waypoints are the recorded
    ``poses`` (N, 3) 0.5–2 s after the current step (:func:`extend_poses` past the end), in the
    current ego frame; everything else (schedule, PID, its options) is ModelAgent's. Privileged only to
    read its own pose for that transform."""

    privileged = True

    def __init__(self, poses: np.ndarray, **options: Any) -> None:
        self.poses = extend_poses(poses, WAYPOINT_STEPS[-1])
        self._ego: dict[str, float] = {}
        super().__init__(checkpoint=None, creep=False, **options)

    def _load_model(self, checkpoint, device, threads, bf16) -> None:
        self.architecture = "transfuser"
        self.sensors = ("speed",)

    def run_step(self, observation, privileged=None) -> np.ndarray:
        self._ego = privileged["ego"]
        return super().run_step(observation, privileged)

    def _act(self, observation: dict[str, Any]) -> np.ndarray:
        now = self._step - 1  # run_step has counted this step already
        rows = np.minimum(now + np.asarray(WAYPOINT_STEPS), len(self.poses) - 1)
        ego = self._ego
        waypoints = world_to_ego(self.poses[rows, :2], ego["x"], ego["y"], ego["yaw"])
        self.last_waypoints = waypoints
        return np.array(self.controller.step(waypoints, float(observation["speed"][0])))


def extend_poses(poses: np.ndarray, steps: int) -> np.ndarray:
    """``poses`` (N, 3) and ``steps`` more continuing the last step's displacement: the
    expert's drive ends where the route counts as completed, and a ghost that stopped there
    would hold the follower short of it."""
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    if len(poses) < 2:
        return poses
    step = poses[-1] - poses[-2]
    step[2] = 0.0
    return np.vstack([poses, poses[-1] + np.arange(1, steps + 1)[:, None] * step])


@dataclass(frozen=True)
class TurnError:
    """One junction turn of a route: where it starts (dense index), its length and the peak
    cross-track error there (m)."""

    start: int
    length_m: float
    peak_m: float


def turn_spans(route: DenseRoute) -> list[tuple[int, int]]:
    """(first, last) dense indices of every run of LEFT/RIGHT road options."""
    turning = np.isin(route.road_options, TURNS)
    spans, start = [], None
    for i, flag in enumerate(turning.tolist() + [False]):
        if flag and start is None:
            start = i
        elif not flag and start is not None:
            spans.append((start, i - 1))
            start = None
    return spans


def cross_track(route: DenseRoute, x: float, y: float, index: int) -> float:
    """Distance (m) from (x, y) to the route's segments on either side of dense point ``index``."""
    best = math.inf
    for a in (index - 1, index):
        if a < 0 or a + 1 >= len(route.points):
            continue
        (ax, ay), (bx, by) = route.points[a], route.points[a + 1]
        dx, dy = bx - ax, by - ay
        t = min(max(((x - ax) * dx + (y - ay) * dy) / max(dx * dx + dy * dy, 1e-12), 0.0), 1.0)
        best = min(best, math.hypot(x - ax - t * dx, y - ay - t * dy))
    return best


def path_distance(path: np.ndarray, x: float, y: float) -> float:
    """Distance (m) from (x, y) to the polyline ``path`` (M, 2) (all its segments)."""
    a, b = path[:-1], path[1:]
    d = b - a
    length2 = np.maximum((d * d).sum(axis=1), 1e-12)
    t = np.clip(((x - a[:, 0]) * d[:, 0] + (y - a[:, 1]) * d[:, 1]) / length2, 0.0, 1.0)
    return float(np.min(np.hypot(x - a[:, 0] - t * d[:, 0], y - a[:, 1] - t * d[:, 1])))


def turn_errors(
    route: DenseRoute, poses: np.ndarray, exit_m: float = 10.0, reference: np.ndarray | None = None
) -> list[TurnError]:
    """Peak cross-track error per junction turn of a drive (``poses`` (N, 3), world frame):
    the distance to the dense route, or, with ``reference`` (M, 2), to that path (the
    expert's driven path: the follower's pure tracking error)."""
    spans = turn_spans(route)
    peaks = [0.0] * len(spans)
    ends = [
        int(np.searchsorted(route.cumulative, route.cumulative[last] + exit_m, side="right")) - 1
        for _, last in spans
    ]
    index = 0
    for x, y, _ in poses:
        index = route.locate(float(x), float(y), start=index, window=20.0)
        for k, (first, _) in enumerate(spans):
            if first <= index <= ends[k]:
                error = (
                    cross_track(route, float(x), float(y), index)
                    if reference is None
                    else path_distance(reference, float(x), float(y))
                )
                peaks[k] = max(peaks[k], error)
    return [
        TurnError(first, float(route.cumulative[last] - route.cumulative[first]), peaks[k])
        for k, (first, last) in enumerate(spans)
    ]


def drive_expert(env: CogTFEnv, route: str, seed: int = 0) -> tuple[np.ndarray, dict]:
    """The expert's poses at every step of ``route`` and its route record."""
    recorder = PoseRecorder()
    result = run_episode(env, ExpertAgent(None, env.config.ego), route, seed, hooks=[recorder])
    return recorder.poses, result.record


def drive_replay(
    env: CogTFEnv, route: str, expert_poses: np.ndarray, seed: int = 0, **options: Any
) -> tuple[np.ndarray, dict]:
    """:class:`ReplayAgent` on ``route`` fed ``expert_poses``; its poses and route record."""
    recorder = PoseRecorder()
    agent = ReplayAgent(expert_poses, **options)
    result = run_episode(env, agent, route, seed, hooks=[recorder])
    return recorder.poses, result.record


VARIANTS: dict[str, dict[str, Any]] = {
    "action repeated (before 2026-12-21)": {"pid_every_step": False},
    "PID every step (default)": {"pid_every_step": True},
}


def measure(
    routes: Sequence[str],
    seed: int = 0,
    variants: dict[str, dict[str, Any]] | None = None,
    log=print,
) -> dict[str, dict[str, list[TurnError]]]:
    """Per route: ``{"expert": [...], <variant>: [...], "<variant> vs expert path": [...]}``
    turn errors (see the module docstring); the last is the distance to the expert's path."""
    variants = VARIANTS if variants is None else variants
    env = CogTFEnv("Town05Short", config=QUIET_TOWN)
    results: dict[str, dict[str, list[TurnError]]] = {}
    try:
        for route in routes:
            poses, record = drive_expert(env, route, seed)
            dense = env.route
            out = {"expert": turn_errors(dense, poses)}
            line = [f"route {route}: expert {record['status']}"]
            for name, options in variants.items():
                replay, replay_record = drive_replay(env, route, poses, seed, **options)
                out[name] = turn_errors(dense, replay)
                out[f"{name} vs expert path"] = turn_errors(dense, replay, reference=poses[:, :2])
                line.append(f"{name} {replay_record['status']}")
            results[route] = out
            log("; ".join(line))
            for k, turn in enumerate(out["expert"]):
                cells = "  ".join(f"{name} {out[name][k].peak_m:.2f}" for name in out)
                log(f"  turn at {turn.start} ({turn.length_m:.1f} m): {cells}")
    finally:
        env.close()
    return results


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--routes", nargs="+", default=["4", "8", "16", "20", "28"])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--turn-pid", type=float, nargs=3, metavar=("KP", "KI", "KD"),
                        help="also drive both variants with these turn gains")  # fmt: skip
    args = parser.parse_args(argv)
    variants = dict(VARIANTS)
    if args.turn_pid:
        tuned = WaypointControllerConfig(turn_pid=tuple(args.turn_pid))
        for name, options in VARIANTS.items():
            variants[f"{name}, turn {tuple(args.turn_pid)}"] = {**options, "controller": tuned}
    results = measure(args.routes, args.seed, variants)
    for name in next(iter(results.values())):
        peaks = [t.peak_m for r in results.values() for t in r[name]]
        ratio = [
            t.peak_m / e.peak_m
            for r in results.values()
            for t, e in zip(r[name], r["expert"], strict=True)
            if e.peak_m > 0
        ]
        print(f"{name}: peak {min(peaks):.2f}–{max(peaks):.2f} m, "
              f"× expert {min(ratio):.2f}–{max(ratio):.2f}")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
