"""`make benchmark` / `cogtf-bench benchmark`: the whole study, stage by stage.

Stages (each skips what is complete in its output folder and resumes what was interrupted):

1. towns and route sets — checked, rebuilt if missing;
2. data — the expert drives the collection profile (``cogtf-bench collect``);
3. auxiliary networks — the segmentation net and the traffic-light detector are pre-trained on
   that data (``cogtf-bench train-aux``), and so is the image encoder every row starts from (the
   ImageNet stand-in, cogtf_bench/training/pretrain.py);
4. agents — every model row is trained (``cogtf-bench train``);
5. evaluation — every agent (the expert included) on Town05 Short and Long
   (``cogtf-bench evaluate``), plus the transfer sets;
6. report — the paper's table with mean ± std, as Markdown, CSV, LaTeX and HTML
   (``cogtf-bench report``).

Profiles live in envs/benchmark.yaml: ``quick`` (a 2-core laptop in under an hour, every agent on
a documented subset of the routes), ``paper`` (all routes, 3 repetitions; one GPU box) and
``paper-smoke`` (every stage of paper at paper sizes, a few steps each: tests/test_paper_smoke.py).
Before stage 1 the disk estimate is printed and the study refuses to start where it does not fit
(study_budget.py); ``--plan`` prints the projected time and disk per stage instead of running
(study_plan.py).
"""

from __future__ import annotations

import os
import platform
import time
from dataclasses import dataclass, field
from datetime import date
from pathlib import Path
from typing import Literal

from cogtf_bench.atomic_files import write_text_atomic
from cogtf_bench.configuration import ConfigError, from_mapping, load_yaml, profile_section
from cogtf_bench.execution.executor import threads_per_worker
from cogtf_bench.execution.progress import eta
from cogtf_bench.resources import envs_dir, routes_dir

BENCHMARK_FILE = "benchmark.yaml"


@dataclass(frozen=True)
class EvaluationSpec:
    """One route set the agents are evaluated on; ``routes`` None means all of them;
    ``max_seconds``: end each route after this much simulated time (None: drive it whole; the
    paper-smoke profile's truncated routes)."""

    route_set: str
    env: str
    routes: list[str] | None = None
    repetitions: int = 1
    max_seconds: float | None = None


@dataclass(frozen=True)
class StudyProfile:
    """What ``make benchmark`` runs (envs/benchmark.yaml).

    collection: data-collection profile (envs/collection.yaml). model_profile: model and training
    sizes (``quick`` or ``paper``). training: the agents/shared/training.yaml profile (None: the
    model profile's; ``paper-smoke``: a few steps at paper sizes). data, runs, results: output
    folders (relative to the working directory). workers: parallel processes for collection and
    evaluation (``auto``: one per CPU core of this machine). train_concurrent: trainings run at
    once on the one device, each in its own process with the cores shared
    (training/concurrent.py; 1: one after another in this process). agents: rows
    (agents/ file stems; model rows are trained, others only evaluated). evaluations: route
    sets on Town05; transfer: route sets of other simulators (their own table), driven by
    ``transfer_agents``. seeds: training seeds per learned row (quick 1, paper 3): seed 0 trains
    into ``<runs>/<row>`` and writes the main results files, seed s ≥ 1 into
    ``<runs>/<row>__seed<s>`` and ``<results>/seeds/`` (the report's training-seed table,
    cogtf_bench/report/seeds.py); the transfer sets use seed 0 only. encoder_objective: what
    the image encoder every row starts from is pre-trained on in stage 3 (training/pretrain.py):
    ``semantic`` (the collection's semantic labels) or ``masked`` (self-supervised, the images
    alone), into ``<runs>/aux/image_encoder`` or ``<runs>/aux/image_encoder_masked``; None: the
    training settings' ``encoder`` ``objective`` (agents/shared/training.yaml: semantic).
    goal_hours: the wall clock the profile is sized for, which ``--plan`` compares its
    projection with: quick 1 h (a 2-core CPU with native bfloat16, README), paper 24 h (one GPU
    box).
    """

    collection: str
    model_profile: str
    data: str
    runs: str
    results: str
    workers: int | Literal["auto"] = 2
    training: str | None = None
    train_concurrent: int = 1
    agents: list[str] = field(default_factory=list)
    evaluations: list[EvaluationSpec] = field(default_factory=list)
    transfer: list[EvaluationSpec] = field(default_factory=list)
    transfer_agents: list[str] = field(default_factory=lambda: ["expert", "transfuser", "cogtf"])
    seeds: int = 1
    encoder_objective: Literal["semantic", "masked"] | None = None
    goal_hours: float = 24.0

    def validate(self) -> None:
        if self.model_profile not in ("quick", "paper"):
            raise ConfigError(f"model_profile must be quick or paper, got {self.model_profile!r}")
        if self.workers != "auto" and self.workers < 1:
            raise ConfigError("workers must be >= 1 or auto")
        if self.train_concurrent < 1:
            raise ConfigError(f"train_concurrent must be >= 1, got {self.train_concurrent}")
        if self.seeds < 1:
            raise ConfigError(f"seeds must be >= 1, got {self.seeds}")
        if self.goal_hours <= 0:
            raise ConfigError(f"goal_hours must be > 0, got {self.goal_hours}")


def resolve_workers(workers: int | str) -> int:
    """``auto`` → this machine's CPU cores; a number stays."""
    return (os.cpu_count() or 1) if workers == "auto" else int(workers)


def training_configs(profile: StudyProfile) -> dict[str, object]:
    """``{job: TrainingConfig}`` of the profile's ``training`` section, or ``{}`` (each job then
    reads the model profile's own section, as before ``training`` existed)."""
    from cogtf_bench.training.config import JOBS, load_training_config

    if profile.training is None:
        return {}
    return {job: load_training_config(profile.training, job) for job in JOBS}


def load_study_profile(name: str) -> StudyProfile:
    """The profile ``name`` of envs/benchmark.yaml (errors list the profiles there are)."""
    path = envs_dir() / BENCHMARK_FILE
    section = profile_section(load_yaml(path), name, str(path), "benchmark profile")
    return from_mapping(StudyProfile, section, where=f"{path}:{name}")


class _Stage:
    """Prints a stage header and its duration."""

    def __init__(self, number: int, total: int, title: str) -> None:
        self.title = title
        print(f"\n== [{number}/{total}] {title}", flush=True)
        self.start = time.perf_counter()

    def done(self, note: str = "") -> None:
        print(
            f"   {self.title}: done in {time.perf_counter() - self.start:.0f} s {note}".rstrip(),
            flush=True,
        )


def seed_run_dir(runs: Path, row: str, seed: int) -> Path:
    """The training folder of ``row`` at training seed ``seed`` (seed 0: ``<runs>/<row>``)."""
    return runs / row if seed == 0 else runs / f"{row}__seed{seed}"


def seed_tasks(profile: StudyProfile, checkpoints: dict[tuple[str, int], str], results: Path):
    """Evaluation tasks of the extra training seeds (s ≥ 1) on the leaderboard route sets."""
    from cogtf_bench.evaluation.runner import EvaluationTask
    from cogtf_bench.report.seeds import seed_results_path

    return [
        EvaluationTask(name, seed_results_path(results, name, e.route_set, seed), e.env,
                       e.route_set, e.repetitions, checkpoint=path, routes=e.routes,
                       max_seconds=e.max_seconds)
        for (name, seed), path in sorted(checkpoints.items()) if seed > 0
        for e in profile.evaluations
    ]  # fmt: skip


def run_study(
    profile_name: str,
    executor: str = "local",
    address: str | None = None,
    workers: int | None = None,
) -> int:
    """Run the study at ``profile_name``; returns a process exit code. ``executor``,
    ``address``: where collection and evaluation route runs go (cogtf_bench/execution/executor.py);
    ``workers``: instead of the profile's (on Ray, 0 is one per cluster CPU)."""
    from cogtf_bench.driving.config import load_agent_spec

    profile = load_study_profile(profile_name)
    workers = resolve_workers(profile.workers if workers is None else workers)
    data, runs, results = Path(profile.data), Path(profile.runs), Path(profile.results)
    started = time.perf_counter()
    print(
        f"cogtf-bench benchmark --profile {profile_name}: data {data}, runs {runs}, results {results}"
    )
    specs = {
        name: load_agent_spec(name)
        for name in dict.fromkeys([*profile.agents, *profile.transfer_agents])
    }
    _check_disk(profile, [name for name, spec in specs.items() if spec.is_model])
    _stage_towns()
    _stage_data(profile, data, workers, executor, address)
    image_init = _stage_aux(profile, data, runs, results)
    checkpoints = _stage_train(profile, specs, data, runs, image_init)
    _write_tl_head_metrics(checkpoints, results)
    _stage_evaluate(profile, checkpoints, results, workers, executor, address)
    _stage_report(profile_name, results)
    print(f"\nbenchmark {profile_name} finished in {(time.perf_counter() - started) / 60:.1f} min")
    return 0


_STAGES = 6


def _check_disk(profile: StudyProfile, model_rows: list[str]) -> None:
    """Print the disk estimate; refuse (ConfigError: exit 2) where it exceeds the free space."""
    from cogtf_bench.benchmarks.study_budget import check_free_space, disk_lines, estimate_needs

    needs = estimate_needs(profile, model_rows)
    for line in disk_lines(needs):
        print(line, flush=True)
    check_free_space(needs)


def _stage_towns() -> None:
    """Stage 1: build the towns and route sets that are missing."""
    stage = _Stage(1, _STAGES, "towns and route sets")
    missing = [p.name for p in sorted(envs_dir().iterdir()) if (p / "town.yaml").is_file()
               and not (p / f"{p.name}.net.xml").is_file()]  # fmt: skip
    if missing:
        from cogtf_bench.world.network_builder import build_towns_command

        build_towns_command(missing, None)
    if not (routes_dir() / "town05_short.xml").is_file():
        from cogtf_bench.planning.route_generation import build_routes

        build_routes(envs_dir(), routes_dir())
    stage.done()


def _stage_data(profile, data: Path, workers: int, executor: str, address: str | None) -> None:
    """Stage 2: the expert's data collection (resumed when partial)."""
    stage = _Stage(2, _STAGES, f"data: expert collection, profile {profile.collection}")
    from cogtf_bench.data.collection import collect

    manifest = collect(profile.collection, data, workers=workers, executor=executor,
                       address=address)  # fmt: skip
    stage.done(f"({manifest['frames']} frames)")


def _stage_aux(profile, data: Path, runs: Path, results: Path) -> Path:
    """Stage 3: the SS net and TL detector (their metrics copied for the report) and the
    pre-trained image encoder; returns the encoder file every model row starts from."""
    stage = _Stage(
        3, _STAGES, "auxiliary networks (segmentation, traffic-light detector) and image encoder"
    )
    from cogtf_bench.training import train_aux
    from cogtf_bench.training.pretrain import encoder_dir_name, pretrain_image_encoder

    aux_dir = runs / "aux"
    (results / "aux_metrics").mkdir(parents=True, exist_ok=True)
    configs = training_configs(profile)
    for kind in ("ss", "tl"):
        result = train_aux(kind, data, aux_dir / kind, profile=profile.model_profile,
                           training_config=configs.get(kind))  # fmt: skip
        metrics = Path(result.out_dir) / "metrics.json"
        if metrics.is_file():  # the report's auxiliary-network table reads these
            write_text_atomic(
                results / "aux_metrics" / f"{kind}.json", metrics.read_text(encoding="utf-8")
            )
    objective = encoder_objective(profile)
    image_init, _ = pretrain_image_encoder(
        data,
        aux_dir / encoder_dir_name(objective),
        profile=profile.model_profile,
        training_config=configs.get("encoder"),
        objective=objective,
    )
    stage.done(f"(image encoder: {objective})")
    return image_init


def encoder_objective(profile: StudyProfile) -> str:
    """The image encoder's pre-training objective: the profile's ``encoder_objective``, else
    the ``objective`` of its training settings' ``encoder`` job."""
    from cogtf_bench.training.config import load_training_config

    if profile.encoder_objective is not None:
        return profile.encoder_objective
    config = training_configs(profile).get("encoder")
    return (config or load_training_config(profile.model_profile, "encoder")).objective


def _stage_train(profile, specs, data: Path, runs: Path, image_init) -> dict[tuple[str, int], str]:
    """Stage 4: every model row at every seed; returns ``(row, seed) → best.pt``."""
    from cogtf_bench.training.concurrent import (
        TrainJob,
        threads_for,
        train_concurrently,
        with_threads,
    )

    model_rows = [name for name, spec in specs.items() if spec.is_model]
    stage = _Stage(
        4, _STAGES, f"agents: training {len(model_rows)} model rows × {profile.seeds} seed(s)"
    )
    config = training_configs(profile).get("model")
    keys = [(name, seed) for seed in range(profile.seeds) for name in model_rows]
    jobs = [TrainJob(name, str(data), str(seed_run_dir(runs, name, seed)),
                     {"profile": profile.model_profile, "aux_dir": runs / "aux", "seed": seed,
                      "image_init": image_init, "training_config": config})
            for name, seed in keys]  # fmt: skip
    if profile.train_concurrent > 1:
        threads = threads_for(profile.train_concurrent)
        print(f"   {profile.train_concurrent} trainings at once, {threads} CPU thread(s) each",
              flush=True)  # fmt: skip
        best = train_concurrently(
            [with_threads(j, threads) for j in jobs], profile.train_concurrent
        )
        stage.done()
        return dict(zip(keys, best, strict=True))
    checkpoints = _train_one_by_one(jobs, keys, specs, stage.start)
    stage.done()
    return checkpoints


def _write_tl_head_metrics(checkpoints: dict[tuple[str, int], str], results: Path) -> None:
    """The TL heads' validation accuracies to ``aux_metrics/tl_head.json`` (the report's
    auxiliary table reads it); nothing where no trained row has a TL head."""
    import json

    from cogtf_bench.training.trainer import tl_head_accuracies

    trained = {key: path for key, path in checkpoints.items() if path and Path(path).is_file()}
    metrics = tl_head_accuracies(trained)
    if metrics["rows"]:
        (results / "aux_metrics").mkdir(parents=True, exist_ok=True)
        write_text_atomic(results / "aux_metrics" / "tl_head.json", json.dumps(metrics, indent=1))


def _train_one_by_one(jobs, keys, specs, start: float) -> dict[tuple[str, int], str]:
    """The trainings one after another in this process (``train_concurrent: 1``)."""
    from cogtf_bench.training import train

    checkpoints: dict[tuple[str, int], str] = {}
    for number, (job, (name, seed)) in enumerate(zip(jobs, keys, strict=True), start=1):
        done_so_far = eta(number - 1, len(jobs), time.perf_counter() - start)
        print(f"   ({number}/{len(jobs)}) {specs[name].name}, seed {seed} (stage {done_so_far})",
              flush=True)  # fmt: skip
        result = train(job.agent, data_root=job.data_root, out_dir=job.out_dir, **job.options)
        checkpoints[(name, seed)] = str(result.best)
    return checkpoints


def _stage_evaluate(profile, checkpoints, results: Path, workers: int, executor: str,
                    address: str | None) -> None:  # fmt: skip
    """Stage 5: every agent on its route sets (seed 0's checkpoint; the other seeds' rows)."""
    stage = _Stage(
        5, _STAGES, "evaluation: every agent on the leaderboard route sets, one pool of workers"
    )
    from cogtf_bench.evaluation.runner import EvaluationTask, evaluate_many

    tasks = [
        EvaluationTask(name, results / f"{name}__{evaluation.route_set}.json", evaluation.env,
                       evaluation.route_set, evaluation.repetitions,
                       checkpoint=checkpoints.get((name, 0)), routes=evaluation.routes,
                       max_seconds=evaluation.max_seconds)
        for evaluation, agents in [*((e, profile.agents) for e in profile.evaluations),
                                   *((e, profile.transfer_agents) for e in profile.transfer)]
        for name in agents
    ] + seed_tasks(profile, checkpoints, results)  # fmt: skip
    evaluate_many(
        longest_routes_first(tasks),
        profile.model_profile,
        workers,
        log=lambda line: print(f"   {line}", flush=True),
        executor=executor,
        address=address,
    )
    stage.done()


def longest_routes_first(tasks: list) -> list:
    """``tasks`` with the longest mean route first (stable: an agent's tasks of one set stay in
    order). The pool hands out route runs in this order, so the long runs (a Long route costs a
    worker ≈ 8× a Short one) start first and the short ones fill the workers' ends, instead
    of a few long runs finishing alone on one worker (longest-processing-time first). Each run
    is seeded on its own, so the order changes no record."""
    from cogtf_bench.benchmarks.study_plan import route_metres
    from cogtf_bench.planning.route_files import load_route_set

    def mean_metres(task) -> float:
        if task.route_set is None:  # the env's own set: unknown here, so last
            return 0.0
        ids = task.routes or [route.id for route in load_route_set(task.route_set)]
        return route_metres(task.route_set, ids) / max(len(ids), 1)

    lengths: dict[str | None, float] = {}
    for task in tasks:  # one length per route set: its file is read once
        if task.route_set not in lengths:
            lengths[task.route_set] = mean_metres(task)
    return sorted(tasks, key=lambda task: -lengths[task.route_set])


def _stage_report(profile_name: str, results: Path) -> None:
    """Stage 6: the report files and the console table."""
    stage = _Stage(6, _STAGES, "report")
    from cogtf_bench.report import build_report, format_console_table

    cores = threads_per_worker(1)
    machine = f"{platform.machine()} {platform.processor() or ''} ({cores} cores), {platform.system()}".strip()
    paths = build_report(results, results / "report", title=f"cogtf-bench, {profile_name} profile",
                         machine=machine, date=date.today().isoformat())  # fmt: skip
    print(format_console_table(results))
    for path in paths:
        print(f"   wrote {path}")
    stage.done()
