"""`make benchmark` / `cogtf-bench benchmark`: the whole study, stage by stage.

Stages (each skips what is complete in its output folder and resumes what was interrupted):

1. towns and route sets — checked, rebuilt if missing;
2. data — the expert drives the collection profile (``cogtf-bench collect``);
3. auxiliary networks — the segmentation net and the traffic-light detector are pre-trained on
   that data (``cogtf-bench train-aux``);
4. agents — every model row is trained (``cogtf-bench train``);
5. evaluation — every agent (the expert included) on Town05 Short and Long
   (``cogtf-bench evaluate``), plus the transfer sets;
6. report — the paper's table with mean ± std, as Markdown, CSV, LaTeX and HTML
   (``cogtf-bench report``).

Profiles live in envs/benchmark.yaml: ``quick`` (a 2-core laptop in under an hour, every agent on
a documented subset of the routes) and ``paper`` (all routes, 3 repetitions).
"""

from __future__ import annotations

import platform
import time
from dataclasses import dataclass, field
from datetime import date
from pathlib import Path

from cogtf_bench.atomic_files import write_text_atomic
from cogtf_bench.configuration import ConfigError, from_mapping, load_yaml, profile_section
from cogtf_bench.executor import threads_per_worker
from cogtf_bench.progress import eta
from cogtf_bench.resources import envs_dir, routes_dir

BENCHMARK_FILE = "benchmark.yaml"


@dataclass(frozen=True)
class EvaluationSpec:
    """One route set the agents are evaluated on; ``routes`` None means all of them."""

    route_set: str
    env: str
    routes: list[str] | None = None
    repetitions: int = 1


@dataclass(frozen=True)
class StudyProfile:
    """What ``make benchmark`` runs (envs/benchmark.yaml).

    collection: data-collection profile (envs/collection.yaml). model_profile: model and training
    sizes (``quick`` or ``paper``). data, runs, results: output folders (relative to the
    working directory). workers: parallel processes for collection and evaluation. agents: rows
    (agents/ file stems; model rows are trained, others only evaluated). evaluations: route
    sets on Town05; transfer: route sets of other simulators (their own table), driven by
    ``transfer_agents``.
    """

    collection: str
    model_profile: str
    data: str
    runs: str
    results: str
    workers: int = 2
    agents: list[str] = field(default_factory=list)
    evaluations: list[EvaluationSpec] = field(default_factory=list)
    transfer: list[EvaluationSpec] = field(default_factory=list)
    transfer_agents: list[str] = field(default_factory=lambda: ["expert", "transfuser", "cogtf"])

    def validate(self) -> None:
        if self.model_profile not in ("quick", "paper"):
            raise ConfigError(f"model_profile must be quick or paper, got {self.model_profile!r}")
        if self.workers < 1:
            raise ConfigError("workers must be >= 1")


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


def run_study(
    profile_name: str,
    executor: str = "local",
    address: str | None = None,
    workers: int | None = None,
) -> int:
    """Run the study at ``profile_name``; returns a process exit code. ``executor``,
    ``address``: where collection and evaluation route runs go (cogtf_bench/executor.py);
    ``workers``: instead of the profile's (on Ray, 0 is one per cluster CPU)."""
    from cogtf_bench.agent_config import load_agent_spec

    profile = load_study_profile(profile_name)
    workers = profile.workers if workers is None else workers
    data, runs, results = Path(profile.data), Path(profile.runs), Path(profile.results)
    started = time.perf_counter()
    print(
        f"cogtf-bench benchmark --profile {profile_name}: data {data}, runs {runs}, results {results}"
    )
    specs = {
        name: load_agent_spec(name)
        for name in dict.fromkeys([*profile.agents, *profile.transfer_agents])
    }
    model_rows = [name for name, spec in specs.items() if spec.is_model]
    total = 6

    stage = _Stage(1, total, "towns and route sets")
    missing = [p.name for p in sorted(envs_dir().iterdir()) if (p / "town.yaml").is_file()
               and not (p / f"{p.name}.net.xml").is_file()]  # fmt: skip
    if missing:
        from cogtf_bench.world.network_builder import build_towns_command

        build_towns_command(missing, None)
    if not (routes_dir() / "town05_short.xml").is_file():
        from cogtf_bench.planning.route_generation import build_routes

        build_routes(envs_dir(), routes_dir())
    stage.done()

    stage = _Stage(2, total, f"data: expert collection, profile {profile.collection}")
    from cogtf_bench.data.collection import collect

    manifest = collect(profile.collection, data, workers=workers, executor=executor,
                       address=address)  # fmt: skip
    stage.done(f"({manifest['frames']} frames)")

    stage = _Stage(3, total, "auxiliary networks: segmentation and traffic-light detector")
    from cogtf_bench.training import train, train_aux

    aux_dir = runs / "aux"
    (results / "aux_metrics").mkdir(parents=True, exist_ok=True)
    for kind in ("ss", "tl"):
        result = train_aux(kind, data, aux_dir / kind, profile=profile.model_profile)
        metrics = Path(result.out_dir) / "metrics.json"
        if metrics.is_file():  # the report's auxiliary-network table reads these
            write_text_atomic(
                results / "aux_metrics" / f"{kind}.json", metrics.read_text(encoding="utf-8")
            )
    stage.done()

    stage = _Stage(4, total, f"agents: training {len(model_rows)} model rows")
    checkpoints = {}
    for number, name in enumerate(model_rows, start=1):
        done_so_far = eta(number - 1, len(model_rows), time.perf_counter() - stage.start)
        print(
            f"   ({number}/{len(model_rows)}) {specs[name].name} (stage {done_so_far})", flush=True
        )
        result = train(name, data, runs / name, profile=profile.model_profile, aux_dir=aux_dir)
        checkpoints[name] = str(result.best)
    stage.done()

    stage = _Stage(
        5, total, "evaluation: every agent on the leaderboard route sets, one pool of workers"
    )
    from cogtf_bench.evaluation.runner import EvaluationTask, evaluate_many

    tasks = [
        EvaluationTask(name, results / f"{name}__{evaluation.route_set}.json", evaluation.env,
                       evaluation.route_set, evaluation.repetitions, checkpoint=checkpoints.get(name),
                       routes=evaluation.routes)
        for evaluation, agents in [*((e, profile.agents) for e in profile.evaluations),
                                   *((e, profile.transfer_agents) for e in profile.transfer)]
        for name in agents
    ]  # fmt: skip
    evaluate_many(
        tasks,
        profile.model_profile,
        workers,
        log=lambda line: print(f"   {line}", flush=True),
        executor=executor,
        address=address,
    )
    stage.done()

    stage = _Stage(6, total, "report")
    from cogtf_bench.report import build_report, format_console_table

    cores = threads_per_worker(1)
    machine = f"{platform.machine()} {platform.processor() or ''} ({cores} cores), {platform.system()}".strip()
    paths = build_report(results, results / "report", title=f"cogtf-bench, {profile_name} profile",
                         machine=machine, date=date.today().isoformat())  # fmt: skip
    print(format_console_table(results))
    for path in paths:
        print(f"   wrote {path}")
    stage.done()
    print(f"\nbenchmark {profile_name} finished in {(time.perf_counter() - started) / 60:.1f} min")
    return 0
