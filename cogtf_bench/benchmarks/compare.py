"""`cogtf-bench compare`: a user's row against a baseline row on one route set, paired by
training seed × route × repetition (report/significance.py, report/comparisons.py).

Three uses (docs/compare.md):

- **compare results** already driven: ``--results DIR`` (``<DIR>/<row>__<set>.json`` and its
  ``seeds/`` files, the layout of ``cogtf-bench benchmark``) or ``--row-results`` /
  ``--baseline-results`` (one file per training seed, in seed order): prints Δ DS, Δ RC, Δ red
  lights with their 95 % CIs, the design's detectable difference, and what more seeds, routes
  or repetitions would buy;
- **plan** a design (``--target`` DS points, or ``--budget-min``): the cheapest design whose
  detectable difference meets the target (or the most sensitive one within the budget), from
  the variance components of the results given, else the documented defaults;
- **drive** the planned design (``--drive --out DIR`` with a checkpoint per training seed of
  each model row), then compare.

Bad input (an unknown row or route set, a missing results file, a target no design reaches)
raises ``ValueError``/``ConfigError`` with one line naming the fix: the CLI exits 2.
"""

from __future__ import annotations

import dataclasses
import math
import statistics
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from cogtf_bench.report import significance as sig
from cogtf_bench.report.comparisons import (
    SET_NAMES,
    Comparison,
    compare_runs,
    red_light_rate_unit,
)
from cogtf_bench.report.data import SEPARATOR, ReportError, summarise
from cogtf_bench.report.seeds import seed_results_path

# Worker seconds per route run when nothing is calibrated: the quick study on a 2-core Zen 4
# EPYC (docs/benchmarks.md, fresh clone K): 3656 worker-seconds over 126 runs, 64 % of it in
# the 24 Town05 Long runs (97.5 s each), 12.9 s for the others.
DEFAULT_SECONDS_PER_ROUTE = {"town05_short": 12.9, "town05_long": 97.5}
FALLBACK_SECONDS_PER_ROUTE = 12.9
METRICS = (("ds", "Δ DS", 2), ("rc", "Δ RC", 2), ("red_lights", "Δ red lights", 3))


@dataclass(frozen=True)
class RouteSet:
    """A route set, its route ids (file order) and the environment that drives it."""

    name: str
    route_ids: tuple[str, ...]
    env_id: str


def resolve_route_set(name: str) -> RouteSet:
    """The route set ``name`` of routes/ (or highway-env's), with its environment id."""
    from cogtf_bench import ENV_IDS
    from cogtf_bench.environments.config import make_env_config
    from cogtf_bench.highway import default_route_set
    from cogtf_bench.highway.presets import HIGHWAY_PRESETS
    from cogtf_bench.planning.route_files import available_route_sets, load_route_set

    for preset in HIGHWAY_PRESETS:
        env_id = f"CogTF-{preset}-v0"
        if default_route_set(env_id) == name:
            from cogtf_bench.highway.routes import highway_routes

            return RouteSet(name, tuple(str(r.id) for r in highway_routes(name)), env_id)
    if name not in available_route_sets():
        highway = (p["route_set"] for p in HIGHWAY_PRESETS.values())
        known = ", ".join(sorted({*available_route_sets(), *highway}))
        raise ValueError(f"unknown route set {name!r}; use one of {known}")
    routes = load_route_set(name)
    presets = {e: make_env_config(e.removeprefix("CogTF-").removesuffix("-v0")) for e in ENV_IDS}
    env_id = next((e for e, c in presets.items() if c.route_set == name), None)
    env_id = env_id or next((e for e, c in presets.items() if c.town == routes[0].town), None)
    if env_id is None:
        raise ValueError(f"no environment drives route set {name!r} (town {routes[0].town})")
    return RouteSet(name, tuple(r.id for r in routes), env_id)


def spread_routes(route_ids: Sequence[str], n: int) -> list[str]:
    """``n`` routes spread evenly over the set (32 Short routes, n = 8: 0, 4, …, 28, the
    quick profile's choice)."""
    return [route_ids[(i * len(route_ids)) // n] for i in range(n)]


def _load_runs(paths: Sequence[Path], key: str, route_set: str) -> dict[int, tuple]:
    """Training seed (position) → the records of its results file."""
    runs = {}
    for seed, path in enumerate(paths):
        if not Path(path).is_file():
            raise FileNotFoundError(f"results file {path} does not exist; give the files "
                                    "`cogtf-bench evaluate --out` wrote")  # fmt: skip
        try:
            summary = summarise(Path(path), key, route_set)
        except ReportError as error:
            raise ValueError(str(error)) from None
        if not summary.records:
            raise ValueError(f"{path} holds no route runs yet")
        runs[seed] = summary.records
    return runs


def results_paths(results_dir: Path, key: str, route_set: str) -> list[Path]:
    """The main results file and the extra training seeds' files of a row, seed order."""
    main = results_dir / f"{key}{SEPARATOR}{route_set}.json"
    if not main.is_file():
        have = sorted(
            p.stem.split(SEPARATOR)[0] for p in results_dir.glob(f"*{SEPARATOR}{route_set}.json")
        )
        raise FileNotFoundError(
            f"no results of row {key!r} on {route_set} in {results_dir} ({main.name} is missing; "
            f"rows there: {', '.join(have) or 'none'})"
        )
    paths, seed = [main], 1
    while (path := seed_results_path(results_dir, key, route_set, seed)).is_file():
        paths.append(path)
        seed += 1
    return paths


def seconds_per_route(runs: Sequence[dict[int, tuple]]) -> float | None:
    """Calibration: the mean wall time (``meta.duration_system``) of the runs given."""
    times = [float(r["meta"]["duration_system"]) for rows in runs for records in rows.values()
             for r in records if "duration_system" in r.get("meta", {})]  # fmt: skip
    return statistics.fmean(times) if times else None


@dataclass(frozen=True)
class CompareRequest:
    """What `cogtf-bench compare` was asked (cli.py fills it from the flags)."""

    row: str
    baseline: str
    route_set: str
    results: Path | None = None
    row_results: tuple[Path, ...] = ()
    baseline_results: tuple[Path, ...] = ()
    target: float | None = None
    budget_min: float | None = None
    seconds_per_route: float | None = None
    workers: int = 2
    train_minutes: float = 0.0
    max_seeds: int = 3
    max_reps: int = 3
    sd_route: float | None = None
    sd_seed: float | None = None
    drive_out: Path | None = None  # --drive: evaluate the planned design into this folder
    checkpoints: tuple[str, ...] = ()  # the row's, one per training seed
    baseline_checkpoints: tuple[str, ...] = ()
    profile: str = "quick"


def run_compare(request: CompareRequest, log: Callable[[str], None] = print) -> int:
    """Compare the results given (if any), then plan the design asked for (if any); with
    ``drive_out``, plan, drive the plan, then compare what was driven."""
    route_set = resolve_route_set(request.route_set)
    if request.drive_out is not None:
        return drive_and_compare(request, route_set, log)
    check_rows(request)
    runs = _request_runs(request)
    if runs is None and request.target is None and request.budget_min is None:
        raise ValueError("nothing to do: give results (--results or --row-results and "
                         "--baseline-results), a --target or a --budget-min")  # fmt: skip
    components = sig.DEFAULT_COMPONENTS
    design = None
    if runs is not None:
        comparisons = compare_rows(request.row, route_set.name, *runs, request.baseline)
        ds = comparisons[0]
        log(comparison_text(request.row, request.baseline, route_set.name, comparisons))
        if ds.components is not None:
            components = ds.components
        e = ds.estimate
        design = sig.Design(e.n_seeds, e.n_routes, max(1, round(e.n_reps)))
    components = _override(with_seed_default(components), request)
    per_route = _seconds_per_route(request, route_set, runs)
    limits = {"seconds_per_route": per_route, "max_routes": len(route_set.route_ids),
              "max_reps": request.max_reps, "max_seeds": request.max_seeds,
              "workers": request.workers, "train_seconds": 60.0 * request.train_minutes}  # fmt: skip
    if request.target is not None or request.budget_min is not None:
        budget = None if request.budget_min is None else 60.0 * request.budget_min
        design, mde = sig.choose_design(
            components, target=request.target, budget_s=budget, **limits
        )
        goal = (f"a detectable Δ DS ≤ {request.target:g}" if request.target is not None
                else f"a budget of {request.budget_min:g} min")  # fmt: skip
        log(f"design for {goal}: {design.text()}, detectable Δ DS {mde:.1f}; "
            f"{design.runs} route runs, {_minutes(design, limits):.0f} min "
            f"({per_route:.1f} s a run, {request.workers} worker(s))")  # fmt: skip
        log(f"  routes: {', '.join(spread_routes(route_set.route_ids, design.n_routes))}")
    assert design is not None
    log(f"variance components ({components.source}): {components_text(components)}")
    log(buys_text(design, components, limits))
    return 0


def _request_runs(request: CompareRequest) -> tuple[dict, dict] | None:
    if request.results is not None and (request.row_results or request.baseline_results):
        raise ValueError("give either --results or --row-results/--baseline-results, not both")
    if request.results is not None:
        if not request.results.is_dir():
            raise FileNotFoundError(f"results folder {request.results} does not exist")
        row = results_paths(request.results, request.row, request.route_set)
        base = results_paths(request.results, request.baseline, request.route_set)
    elif request.row_results or request.baseline_results:
        if not (request.row_results and request.baseline_results):
            raise ValueError("--row-results and --baseline-results go together (one file per "
                             "training seed each)")  # fmt: skip
        row, base = list(request.row_results), list(request.baseline_results)
    else:
        return None
    return (_load_runs(row, request.row, request.route_set),
            _load_runs(base, request.baseline, request.route_set))  # fmt: skip


def compare_rows(
    row_key: str, route_set: str, row: dict, baseline: dict, baseline_key: str
) -> list[Comparison]:
    """The DS, RC and red-light comparisons (in :data:`METRICS` order)."""
    records = [r for runs in (row, baseline) for rs in runs.values() for r in rs]
    unit = red_light_rate_unit(records)
    out = []
    for metric, _, _ in METRICS:
        comparison = compare_runs(row_key, route_set, metric, row, baseline, unit, baseline_key)
        if comparison is None:
            raise ValueError(f"no run of {row_key} is paired with the baseline on {route_set}: "
                             "the files share no training seed, route and repetition")  # fmt: skip
        out.append(comparison)
    return out


def comparison_text(
    row: str, baseline: str, route_set: str, comparisons: Sequence[Comparison]
) -> str:
    e = comparisons[0].estimate
    design = sig.Design(e.n_seeds, e.n_routes, max(1, round(e.n_reps)))
    lines = [f"{row} − {baseline} on {SET_NAMES.get(route_set, route_set)}, paired over "
             f"{design.text()}:"]  # fmt: skip
    for comparison, (_, label, decimals) in zip(comparisons, METRICS, strict=True):
        unit = f" {comparison.unit}" if comparison.unit else ""
        c = comparison.estimate
        verdict = ("n/a: too few routes for a CI" if c.low is None
                   else "separated from 0" if c.separated else "not separated from 0")  # fmt: skip
        lines.append(f"  {label + unit:28s} {c.text(decimals):32s} 95 % CI, {verdict}")
    if comparisons[0].components is not None:
        mde = sig.planned_mde(
            design.n_routes, design.n_reps, design.n_seeds, comparisons[0].components
        )
        lines.append(
            f"  detectable Δ DS at 80 % power (two-sided α = 0.05) with this design: {mde:.1f}"
        )
    return "\n".join(lines)


def with_seed_default(components: sig.VarianceComponents) -> sig.VarianceComponents:
    """Components for planning: a seed std that one training seed could not measure is the
    documented default's (retraining moves a row; leaving it out would promise too much)."""
    if "seed" in components.measured or components is sig.DEFAULT_COMPONENTS:
        return components
    return dataclasses.replace(
        components,
        sd_seed=sig.DEFAULT_COMPONENTS.sd_seed,
        source=f"{components.source}; seed std not measured (one seed): the default "
        f"{sig.DEFAULT_COMPONENTS.sd_seed:.2f}",
    )


def components_text(c: sig.VarianceComponents) -> str:
    return (f"route std {c.sd_route:.1f}, seed std {c.sd_seed:.1f}, route × seed std "
            f"{c.sd_interaction:.1f}, repetition std {c.sd_rep:.1f} DS")  # fmt: skip


def _minutes(design: sig.Design, limits: dict) -> float:
    return (
        design.seconds(limits["seconds_per_route"], limits["workers"], limits["train_seconds"]) / 60
    )


def buys_text(design: sig.Design, components: sig.VarianceComponents, limits: dict) -> str:
    lines = ["what more would buy (detectable Δ DS at 80 % power, retraining included; minutes "
             "of driving + training):"]  # fmt: skip
    for what, d, mde in sig.what_more_buys(design, components, limits["max_routes"]):
        lines.append(f"  {what:18s} {d.text():48s} {mde:6.1f}   {_minutes(d, limits):6.0f} min")
    return "\n".join(lines)


def _override(
    components: sig.VarianceComponents, request: CompareRequest
) -> sig.VarianceComponents:
    if request.sd_route is None and request.sd_seed is None:
        return components
    for name, value in (("--sd-route", request.sd_route), ("--sd-seed", request.sd_seed)):
        if value is not None and (not math.isfinite(value) or value < 0):
            raise ValueError(f"{name} must be a number ≥ 0, got {value}")
    return sig.VarianceComponents(
        components.sd_route if request.sd_route is None else request.sd_route,
        components.sd_seed if request.sd_seed is None else request.sd_seed,
        components.sd_interaction, components.sd_rep, components.measured,
        f"{components.source}, overridden by --sd-route/--sd-seed",
    )  # fmt: skip


def _seconds_per_route(request: CompareRequest, route_set: RouteSet, runs) -> float:
    if request.seconds_per_route is not None:
        if request.seconds_per_route <= 0:
            raise ValueError(f"--seconds-per-route must be > 0, got {request.seconds_per_route}")
        return request.seconds_per_route
    calibrated = seconds_per_route(runs) if runs is not None else None
    return calibrated or DEFAULT_SECONDS_PER_ROUTE.get(route_set.name, FALLBACK_SECONDS_PER_ROUTE)


def check_rows(request: CompareRequest) -> None:
    """Without results files, the rows must be agents/ configs (errors list them)."""
    if request.results is None and not request.row_results:
        from cogtf_bench.driving.config import load_agent_spec

        load_agent_spec(request.row)
        load_agent_spec(request.baseline)


def drive_and_compare(
    request: CompareRequest, route_set: RouteSet, log: Callable[[str], None]
) -> int:
    """Choose the design (``target`` or ``budget_min``; the seeds are capped by the
    checkpoints given), evaluate both rows on it into ``drive_out`` (the results-folder
    layout, resumable), then compare the files written."""
    from cogtf_bench.driving.config import load_agent_spec
    from cogtf_bench.evaluation.runner import EvaluationTask, evaluate_many

    if request.target is None and request.budget_min is None:
        raise ValueError("--drive needs a --target or a --budget-min to choose the design")
    if request.results is not None or request.row_results or request.baseline_results:
        raise ValueError("--drive writes its own results into --out; drop --results/--row-results")
    assert request.drive_out is not None
    specs = [load_agent_spec(request.row), load_agent_spec(request.baseline)]
    given = [request.checkpoints, request.baseline_checkpoints]
    seeds = []
    for spec, checkpoints in zip(specs, given, strict=True):
        if spec.is_model and not checkpoints:
            raise ValueError(f"{spec.key} is a model row: give its checkpoint(s), one per training "
                             "seed (--checkpoint / --baseline-checkpoint)")  # fmt: skip
        seeds.append(len(checkpoints) if spec.is_model else request.max_seeds)
    max_seeds = min([request.max_seeds, *seeds])
    components = _override(sig.DEFAULT_COMPONENTS, request)
    per_route = _seconds_per_route(request, route_set, None)
    budget = None if request.budget_min is None else 60.0 * request.budget_min
    design, mde = sig.choose_design(
        components, target=request.target, budget_s=budget, seconds_per_route=per_route,
        max_routes=len(route_set.route_ids), max_reps=request.max_reps, max_seeds=max_seeds,
        workers=request.workers, train_seconds=0.0,
    )  # fmt: skip
    routes = spread_routes(route_set.route_ids, design.n_routes)
    log(f"driving {design.text()} (detectable Δ DS {mde:.1f} planned) into {request.drive_out}")
    out = request.drive_out
    tasks = [
        EvaluationTask(spec.path, seed_results_path(out, spec.key, route_set.name, seed),
                       route_set.env_id, route_set.name, design.n_reps,
                       checkpoint=checkpoints[seed] if spec.is_model else None, routes=routes)
        for seed in range(design.n_seeds)
        for spec, checkpoints in zip(specs, given, strict=True)
    ]  # fmt: skip
    evaluate_many(tasks, request.profile, request.workers, log=lambda line: log(f"  {line}"))
    keys = dict(row=specs[0].key, baseline=specs[1].key)
    compared = CompareRequest(keys["row"], keys["baseline"], route_set.name, results=out,
                              workers=request.workers, max_seeds=request.max_seeds,
                              max_reps=request.max_reps, train_minutes=request.train_minutes)  # fmt: skip
    return run_compare(compared, log)
