"""`cogtf-bench benchmark --profile P --plan`: each stage's projected time and disk on this
machine, from a 1–2 minute calibration, before a day-long run; nothing is trained, and nothing is
written into the study's folders (calibration runs go to a temporary folder).

Calibration (on this machine):

- collection: recorded frames/s of one worker on a route run of the profile's collection (the
  second of two in one town: a worker opens its town once);
- training: on the CPU, samples/s of every learned row at its model size, batch and training
  settings (channels_last, autocast where they apply), synthetic batches, one step after a
  warm-up (the rows differ: quick CILRS trains ≈ 2× TransFuser's rate, the fusion rows ≈ 0.8×);
  on CUDA, TransFuser's through ``cogtf-bench bench gpu`` (gpu_bench.run_gpu_bench) at batch 10;
- evaluation: simulated seconds per wall second of the expert and of a (random-weight) learned
  row on a Town05 Long route, each process with the threads an evaluation worker gets.

Projection: collection = frames / (frames/s × workers); auxiliary networks and every training =
epochs × training frames / samples/s (each row at its own rate where it was measured, else and for
the auxiliary networks at TransFuser's; concurrent trainings are counted with no speed-up unless
one is given); evaluation = simulated seconds of every (agent, route set, repetition) (the
expert: route metres / its 6 m/s; a learned row: ``LEARNED_TIMEOUT_SHARE`` of the route's
timeout) / (rate × workers). Disk: study_budget.estimate_needs.

The one-H100-box figure (:func:`h100_box_lines`) is a projection from stated assumptions, not a
measurement: no GPU was measured for it.
"""

from __future__ import annotations

import math
import os
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import torch

from cogtf_bench.benchmarks.study_budget import GB, Need, collection_frames, disk_lines

EXPERT_MEAN_SPEED = 6.0  # m/s over Town05 Long (benchmarks/evaluate_bench.py, docs/benchmarks.md)
# A learned row's evaluation run, as a share of its route's timeout (0.8 s/m x keypoint length +
# 5 s): 13,156 simulated s over 13,665 s of timeouts in the quick rows' 143 Town05 runs of the
# Zen 2 run (docs/benchmarks.md, "The quick profile on a Zen 2"): the quick rows stall, wait
# and time out (the dense route is longer than the keypoints' polyline). At the expert's speed
# instead the plan put the learned rows' evaluation at a fifth of what it took.
LEARNED_TIMEOUT_SHARE = 0.96
TRAIN_SHARE = 0.9  # of the recorded frames, those of the training towns (quick: 15.75k of 17.1k)

# One H100 box (16 cores, 128 GB RAM, 64 GB disk): ASSUMPTIONS, none measured here (no GPU was
# lent; no published H100 figure for these models is available offline):
H100_TRAIN_SAMPLES_PER_S = 500.0  # one paper-size training, batch 10, bf16: issue 23's 400–650
H100_CONCURRENT_GAIN = 2.5  # 4 trainings at once vs one: a launch-bound run leaves most idle
H100_INFER_FPS = 400.0  # batch-1 bf16 paper-size forwards/s, all workers' together on one GPU
H100_CORES = 16  # collection and evaluation workers; each core as fast as the calibrated one


@dataclass
class Calibration:
    """Rates measured on this machine (per worker process where it says so)."""

    device: str
    frames_per_s: float  # collection, one worker
    bytes_per_frame: float  # collection, on disk
    train_samples_per_s: float  # one TransFuser training at the profile's model size and batch
    train_batch: int
    expert_rate: float  # simulated s per wall s, one evaluation worker
    model_rate: float  # the same for a learned row (network every 2nd step)
    seconds: float = 0.0
    notes: list[str] = field(default_factory=list)
    row_rates: dict[str, float] = field(default_factory=dict)  # training samples/s per row

    def rate_of(self, row: str) -> float:
        """Training samples/s of ``row``: its own where measured, else TransFuser's."""
        return self.row_rates.get(row, self.train_samples_per_s)


def _calibrate_collection(collection: str) -> tuple[float, float]:
    """(frames/s, bytes/frame) of one worker on a route run of ``collection``, in a temporary
    folder. A worker keeps its town's simulation from run to run (collection._worker_env), so
    the first of two runs in one town opens it untimed and the second is timed: timing the
    first alone put the Zen 2's quick collection at 3.6× what it took (docs/benchmarks.md)."""
    from cogtf_bench.benchmarks.study_budget import _folder_bytes
    from cogtf_bench.data.collection import collect_route, load_collection_profile, plan_jobs
    from cogtf_bench.execution.workers import release_worker_resource

    with tempfile.TemporaryDirectory() as folder:
        jobs = plan_jobs(load_collection_profile(collection), Path(folder))
        first = next((j for j in jobs if "short" in j.key.route_set), jobs[0])
        same_town = [j for j in jobs if j is not first and j.key.town == first.key.town]
        try:
            if same_town:
                collect_route(first)  # opens the town's simulation, as a worker's first run does
            timed = same_town[0] if same_town else first
            before = _folder_bytes(Path(folder))
            start = time.perf_counter()
            summary = collect_route(timed)
            seconds = time.perf_counter() - start
        finally:
            release_worker_resource()
        frames = max(int(summary["frames"]), 1)
        return frames / seconds, (_folder_bytes(Path(folder)) - before) / frames


def _training_settings(profile, job: str = "model"):
    """The TrainingConfig the study gives ``job``: the profile's ``training`` section, else
    the model profile's own (agents/shared/training.yaml)."""
    from cogtf_bench.benchmarks.study import training_configs
    from cogtf_bench.training.config import load_training_config

    return training_configs(profile).get(job) or load_training_config(profile.model_profile, job)


def measure_training(row: str, profile, steps: int, batch: int) -> float:
    """Samples/s of ``row``'s training step at the study's model size and training settings
    (channels_last, autocast as the loop applies it), synthetic batches, on this machine's CPU."""
    from cogtf_bench.models.latency import example_inputs, example_targets
    from cogtf_bench.models.registry import build_model, load_model_config
    from cogtf_bench.training.loop import autocast_settings

    settings = _training_settings(profile)
    config = load_model_config(row, profile.model_profile)
    device = torch.device("cpu")
    model = build_model(config).train()
    memory = torch.channels_last if settings.channels_last else torch.contiguous_format
    model = model.to(memory_format=memory)
    optimizer = torch.optim.Adam([p for p in model.parameters() if p.requires_grad], lr=1e-4)
    inputs = example_inputs(config, batch, device)
    inputs = {
        k: v.contiguous(memory_format=memory) if v.dim() == 4 else v for k, v in inputs.items()
    }
    inputs["with_heads"] = True
    targets = example_targets(config, batch, device)
    dtype, enabled = autocast_settings(settings, device)
    elapsed = 0.0
    for i in range(steps + 1):  # one warm-up step
        start = time.perf_counter()
        with torch.autocast("cpu", dtype=dtype, enabled=enabled):
            loss = model.loss(model(**inputs), targets)["loss"]
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        if i:
            elapsed += time.perf_counter() - start
    return batch * steps / elapsed


def _calibrate_evaluation(model_profile: str, threads: int, seconds: float) -> tuple[float, float]:
    """(expert, learned row) simulated s per wall s on Town05 Long route 0, ``threads`` threads."""
    from cogtf_bench.benchmarks.evaluate_bench import _random_checkpoint, drive_timed

    before = torch.get_num_threads()
    torch.set_num_threads(threads)
    try:
        simulated, wall = drive_timed("expert", None, 3 * seconds, "0")
        expert = simulated / wall
        with tempfile.TemporaryDirectory() as folder:
            checkpoint = _random_checkpoint("transfuser", model_profile, Path(folder))
            simulated, wall = drive_timed("transfuser", checkpoint, seconds, "0", threads=threads)
        return expert, simulated / wall
    finally:
        torch.set_num_threads(before)


def calibrate(profile, workers: int, learned: list[str], log=print,
              eval_seconds: float = 8.0) -> Calibration:  # fmt: skip
    """The measurements of the module docstring for the ``learned`` rows (≈ 1–3 min on a
    2-core CPU)."""
    from cogtf_bench.execution.executor import threads_per_worker

    started = time.perf_counter()
    log("calibrating: collection (one route run) ...")
    fps, per_frame = _calibrate_collection(profile.collection)
    cuda = torch.cuda.is_available()
    notes = []
    row_rates: dict[str, float] = {}
    if cuda:  # `cogtf-bench bench gpu` at the profile's model size
        from cogtf_bench.benchmarks.gpu_bench import run_gpu_bench

        log("calibrating: training and inference with `bench gpu` ...")
        result = run_gpu_bench(profile.model_profile, batch=10, steps=10, iters=10,
                               with_ddp=False, rows=["transfuser"], log=log)  # fmt: skip
        train_rate, batch, device = result.train_samples_per_s["transfuser"], 10, result.device
        notes.append(f"bench gpu: {result.fps['transfuser']:.0f} FPS batch 1 (transfuser)")
    else:
        batch = _training_settings(profile).batch_size
        log(f"calibrating: training ({len(learned)} rows at {profile.model_profile} size, "
            f"batch {batch}) ...")  # fmt: skip
        row_rates = {row: measure_training(row, profile, steps=1, batch=batch) for row in learned}
        train_rate = row_rates.get("transfuser") or measure_training(
            "transfuser", profile, 1, batch
        )
        device = f"CPU ({os.cpu_count()} cores, {torch.get_num_threads()} threads)"
    log("calibrating: evaluation (expert and a learned row, Town05 Long) ...")
    expert, model = _calibrate_evaluation(profile.model_profile, threads_per_worker(workers),
                                          eval_seconds)  # fmt: skip
    return Calibration(device, fps, per_frame, train_rate, batch, expert, model,
                       time.perf_counter() - started, notes, row_rates)  # fmt: skip


def route_metres(route_set: str, routes: list[str] | None) -> float:
    """Summed keypoint-polyline length of ``routes`` of ``route_set`` (None: all), metres."""
    from cogtf_bench.benchmarks.collect_bench import _keypoint_length
    from cogtf_bench.planning.route_files import load_route_set

    return sum(_keypoint_length(r) for r in load_route_set(route_set)
               if routes is None or r.id in routes)  # fmt: skip


def simulated_seconds(profile, learned: list[str]) -> tuple[float, float]:
    """(expert's, learned rows') simulated seconds of the whole evaluation stage, extra seeds
    included: the expert drives each route at its mean speed; a learned row's run lasts
    :data:`LEARNED_TIMEOUT_SHARE` of the route's leaderboard timeout (quick rows stall, wait and
    time out), never less than the expert's; truncated runs end at their ``max_seconds``."""
    from cogtf_bench.leaderboard.criteria import CriteriaConfig, route_timeout_s
    from cogtf_bench.planning.route_files import load_route_set

    limits = CriteriaConfig()
    expert = model = 0.0
    sets = [(e, profile.agents) for e in profile.evaluations]
    sets += [(e, profile.transfer_agents) for e in profile.transfer]
    for spec, agents in sets:
        cap = spec.max_seconds or math.inf
        expert_route = learned_route = 0.0
        for route in load_route_set(spec.route_set):
            if spec.routes is None or route.id in spec.routes:
                metres = route_metres(spec.route_set, [route.id])
                driven = metres / EXPERT_MEAN_SPEED
                timeout = route_timeout_s(metres, limits)
                expert_route += min(driven, cap)
                learned_route += min(max(driven, LEARNED_TIMEOUT_SHARE * timeout), cap)
        rows = [a for a in agents if a in learned]
        seeds = profile.seeds if spec in profile.evaluations else 1
        expert += expert_route * spec.repetitions * (len(agents) - len(rows))
        model += learned_route * spec.repetitions * len(rows) * seeds
    return expert, model


@dataclass
class StagePlan:
    stage: str
    hours: float
    disk_gb: float
    basis: str


def project(profile, calibration: Calibration, needs: list[Need], learned: list[str],
            workers: int, frames: float, concurrent_gain: float = 1.0) -> list[StagePlan]:  # fmt: skip
    """Each stage's hours and disk from ``calibration`` (module docstring)."""

    def samples(job: str) -> float:
        config = _training_settings(profile, job)
        samples = frames * TRAIN_SHARE * config.epochs
        if config.max_steps_per_epoch:
            samples = min(samples, config.epochs * config.max_steps_per_epoch * config.batch_size)
        return samples

    rate = calibration.train_samples_per_s
    disk = {n.part: n.bytes / GB for n in needs}
    decoded = [n for n in needs if n.part == "decoded copies"]
    aux = sum(samples(job) for job in ("ss", "tl", "encoder")) / rate / 3600
    runs = len(learned) * profile.seeds
    row_seconds = sum(samples("model") / calibration.rate_of(row) for row in learned)
    train = row_seconds * profile.seeds / concurrent_gain / 3600
    train_basis = f"{runs} runs × {samples('model'):,.0f} samples at {rate:.1f} samples/s"
    if calibration.row_rates and learned:
        rates = sorted((calibration.rate_of(row), row) for row in learned)
        train_basis = (f"{runs} runs × {samples('model'):,.0f} samples at {rates[0][0]:.1f} "
                       f"({rates[0][1]}) to {rates[-1][0]:.1f} ({rates[-1][1]}) samples/s")  # fmt: skip
    if concurrent_gain != 1:
        train_basis += f" × {concurrent_gain:g} (concurrent)"
    expert_s, model_s = simulated_seconds(profile, learned)
    evaluation = (expert_s / calibration.expert_rate + model_s / calibration.model_rate) / workers
    collect = frames / (calibration.frames_per_s * workers) / 3600
    return [
        StagePlan("2 data", collect, disk.get("data", 0.0),
                  f"{frames:,.0f} frames at {calibration.frames_per_s:.1f} frames/s × {workers} workers"),
        StagePlan("3 auxiliary networks", aux, 0.0,
                  f"SS + TL + encoder samples at {rate:.1f} samples/s (the row's rate: an upper bound)"),
        StagePlan("4 training", train, disk.get("checkpoints", 0.0),
                  train_basis),
        StagePlan("  decoded copies", 0.0, disk.get("decoded copies", 0.0),
                  f"in {decoded[0].where if decoded else '-'} (/dev/shm: RAM, not disk)"),
        StagePlan("5 evaluation", evaluation / 3600, 0.0,
                  f"{expert_s / 3600:.1f} h simulated expert at {calibration.expert_rate:.2f}×, "
                  f"{model_s / 3600:.1f} h learned at {calibration.model_rate:.2f}×, {workers} workers"),
    ]  # fmt: skip


def plan_lines(plans: list[StagePlan], needs: list[Need], title: str,
               goal_hours: float = 24.0) -> list[str]:  # fmt: skip
    """The table ``--plan`` prints, then the total against ``goal_hours`` (the profile's
    ``goal_hours``) and the disk estimate."""
    lines = [title, f"{'stage':24s} {'hours':>8s} {'disk GB':>8s}  basis"]
    lines += [f"{p.stage:24s} {p.hours:8.2f} {p.disk_gb:8.1f}  {p.basis}" for p in plans]
    total = sum(p.hours for p in plans)
    lines.append(f"{'total':24s} {total:8.2f} {sum(n.bytes for n in needs) / GB:8.1f}  "
                 f"(goal ≤ {goal_hours:g} h: {'met' if total <= goal_hours else 'not met'})")  # fmt: skip
    return lines + disk_lines(needs)


def design_lines(profile) -> list[str]:
    """The design of the profile's Town05 evaluations (training seeds × routes × repetitions,
    both rows driving all of them) and its expected minimum detectable Δ DS against TransFuser
    at 80 % power (cogtf_bench/report/significance.py), from the variance components of the
    profile's results folder where it holds paired rows, else from the documented defaults."""
    from cogtf_bench.planning.route_files import load_route_set
    from cogtf_bench.report.comparisons import paper_plan
    from cogtf_bench.report.significance import Design

    design = {}
    for spec in profile.evaluations:
        if spec.route_set in ("town05_short", "town05_long"):
            n_routes = len(spec.routes) if spec.routes else len(load_route_set(spec.route_set))
            design[spec.route_set] = Design(profile.seeds, n_routes, spec.repetitions)
    if not design:
        return []
    return ["", "design (paired vs TransFuser):", *paper_plan(profile.results, design)]


def h100_box_lines(profile, calibration: Calibration, needs, learned, frames) -> list[str]:
    """The same projection for one H100 box, from the ``H100_*`` ASSUMPTIONS (not measured)."""
    per_core_expert = calibration.expert_rate
    # A learned row's worker: the simulator step as the expert's, plus its network every 2nd
    # 0.05 s step on the shared GPU (all workers' forwards together at H100_INFER_FPS).
    step_s = 0.05 / per_core_expert
    network_s = H100_CORES / H100_INFER_FPS / 2
    model_rate = 0.05 / (step_s + network_s)
    box = Calibration("one H100 box (assumed)", calibration.frames_per_s, calibration.bytes_per_frame,
                      H100_TRAIN_SAMPLES_PER_S, 10, per_core_expert, model_rate)  # fmt: skip
    plans = project(profile, box, needs, learned, H100_CORES, frames, H100_CONCURRENT_GAIN)
    lines = plan_lines(plans, needs, "PROJECTION, not a measurement: one H100 box, 16 cores "
                                     "(assumptions below)")  # fmt: skip
    return lines + [
        "assumptions (none measured; no GPU was lent and no published H100 figure for these "
        "models is available offline):",
        f"  training {H100_TRAIN_SAMPLES_PER_S:.0f} samples/s per paper-size run at batch 10 in "
        "bf16 (issue 23's own 400–650 estimate)",
        f"  {profile.train_concurrent} concurrent trainings give {H100_CONCURRENT_GAIN:g}× one run's "
        "throughput (one batch-10 run is launch-bound)",
        f"  batch-1 inference {H100_INFER_FPS:.0f} forwards/s over all workers together on the GPU",
        f"  each of the {H100_CORES} cores collects and simulates as fast as one core of this "
        "machine (measured above)",
    ]


def run_plan(profile_name: str, workers: int | None = None, log=print) -> int:
    """Print the plan of the study ``profile_name``; returns the exit code (0)."""
    from cogtf_bench.benchmarks.study import load_study_profile, resolve_workers
    from cogtf_bench.benchmarks.study_budget import estimate_needs
    from cogtf_bench.driving.config import load_agent_spec

    profile = load_study_profile(profile_name)
    workers = resolve_workers(profile.workers if workers is None else workers)
    names = dict.fromkeys([*profile.agents, *profile.transfer_agents])
    learned = [n for n in names if load_agent_spec(n).is_model]
    frames = collection_frames(profile.collection)
    needs = estimate_needs(profile, learned, frames)
    calibration = calibrate(profile, workers, learned, log)
    log(f"calibration on {calibration.device} in {calibration.seconds:.0f} s: collection "
        f"{calibration.frames_per_s:.2f} frames/s per worker ({calibration.bytes_per_frame / 1e3:.1f} kB "
        f"a frame), training {calibration.train_samples_per_s:.2f} samples/s (batch "
        f"{calibration.train_batch}), evaluation {calibration.expert_rate:.2f}× (expert) / "
        f"{calibration.model_rate:.2f}× (learned) real time per worker"
        f"{'; ' + '; '.join(calibration.notes) if calibration.notes else ''}")  # fmt: skip
    plans = project(profile, calibration, needs, learned, workers, frames)
    title = f"plan of `cogtf-bench benchmark --profile {profile_name}` on this machine ({workers} workers)"
    for line in [*plan_lines(plans, needs, title, profile.goal_hours), *design_lines(profile), "",
                 *h100_box_lines(profile, calibration, needs, learned, frames)]:  # fmt: skip
        log(line)
    return 0
