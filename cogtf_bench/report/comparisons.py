"""Every learned row against TransFuser, paired by training seed × route × repetition: the Δ
of DS, RC and red lights with bootstrap CIs (report/significance.py), which of them the CI
separates from 0, and the design line under the leaderboard (routes, repetitions, seeds, MDE).

Records are paired by their training seed (seed 0 the main results file, seeds ≥ 1 in
``<results>/seeds/``, report/seeds.py), ``route_id`` and ``repetition``; runs that only one of
the two rows has are left out. Red lights are violations per encounter when every Town05
Short record holds ``red_light_encounters`` (how many red lights the route met), else per km
driven (scoring.record_distance_km): :func:`red_light_rate_unit`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cogtf_bench.leaderboard import scoring
from cogtf_bench.report import significance as sig
from cogtf_bench.report.data import (
    BASELINE_KEY,
    LEADERBOARD_SETS,
    LONG,
    SHORT,
    ReportData,
    ReportError,
    load_report_data,
    natural_key,
)
from cogtf_bench.report.seeds import extra_seed_paths, seed_summaries

ENCOUNTERS_FIELD = "red_light_encounters"
PER_ENCOUNTER, PER_KM = "per encounter", "per km"
# Leaderboard column id → (route set, metric); the metric names index METRIC_VALUES.
COLUMN_METRICS = {
    "short_ds": (SHORT, "ds"),
    "short_rc": (SHORT, "rc"),
    "long_ds": (LONG, "ds"),
    "long_rc": (LONG, "rc"),
    "red_lights": (SHORT, "red_lights"),
}
HIGHER_IS_BETTER = {"ds": True, "rc": True, "red_lights": False}
SET_NAMES = {SHORT: "Town05 Short", LONG: "Town05 Long"}

Runs = Mapping[int, Sequence[Mapping[str, Any]]]  # training seed → records


def red_light_rate_unit(records: Sequence[Mapping[str, Any]]) -> str:
    """:data:`PER_ENCOUNTER` if every record counts its red-light encounters, else
    :data:`PER_KM` (the switch between the two rates)."""
    counted = bool(records) and all(
        isinstance(r.get(ENCOUNTERS_FIELD), int | float)
        and not isinstance(r.get(ENCOUNTERS_FIELD), bool)
        for r in records
    )
    return PER_ENCOUNTER if counted else PER_KM


def _value(record: Mapping[str, Any], metric: str, unit: str) -> tuple[float, float]:
    """(numerator, denominator) of one run: DS or RC over 1, or red lights over km/encounters."""
    if metric == "ds":
        return float(record["scores"]["score_composed"]), 1.0
    if metric == "rc":
        return float(record["scores"]["score_route"]), 1.0
    violations = float(len(record["infractions"]["red_light"]))
    if unit == PER_ENCOUNTER:
        return violations, float(record[ENCOUNTERS_FIELD])
    return violations, scoring.record_distance_km(record)


def paired_arrays(
    row: Runs, baseline: Runs, metric: str, unit: str = PER_KM
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(row, row_den, baseline, baseline_den), each (seeds, routes, reps), NaN where a run is
    missing, over the seeds both rows have and the union of their routes and repetitions."""
    seeds = sorted(set(row) & set(baseline))
    routes = sorted({str(r["route_id"]) for s in seeds for runs in (row[s], baseline[s]) for r in runs},
                    key=natural_key)  # fmt: skip
    reps = sorted({int(r.get("repetition", 0)) for s in seeds for runs in (row[s], baseline[s])
                   for r in runs})  # fmt: skip
    shape = (len(seeds), len(routes), len(reps))
    route_at, rep_at = {r: i for i, r in enumerate(routes)}, {k: i for i, k in enumerate(reps)}
    out = []
    for runs in (row, baseline):
        num, den = np.full(shape, np.nan), np.full(shape, np.nan)
        for s_index, seed in enumerate(seeds):
            for record in runs[seed]:
                at = (
                    s_index,
                    route_at[str(record["route_id"])],
                    rep_at[int(record.get("repetition", 0))],
                )
                num[at], den[at] = _value(record, metric, unit)
        out += [num, den]
    return out[0], out[1], out[2], out[3]


@dataclass(frozen=True)
class Comparison:
    """One row − baseline on one route set and metric."""

    agent_key: str
    route_set: str
    metric: str
    estimate: sig.PairedEstimate
    components: sig.VarianceComponents | None  # None: fewer than 2 routes paired per seed
    unit: str = ""

    @property
    def better(self) -> bool:
        """The CI lies wholly on the better side of 0 (higher DS/RC, fewer red lights)."""
        e = self.estimate
        if not e.separated or e.low is None or e.high is None:
            return False
        return e.low > 0 if HIGHER_IS_BETTER[self.metric] else e.high < 0


def compare_runs(
    agent_key: str,
    route_set: str,
    metric: str,
    row: Runs,
    baseline: Runs,
    unit: str = PER_KM,
    baseline_key: str = BASELINE_KEY,
) -> Comparison | None:
    """The paired comparison, or None when no run is paired."""
    x, xd, b, bd = paired_arrays(row, baseline, metric, unit)
    if x.size == 0:
        return None
    ratio = metric == "red_lights"
    try:
        estimate = sig.paired_bootstrap_ci(x, b, row_den=xd if ratio else None,
                                           baseline_den=bd if ratio else None)  # fmt: skip
    except ValueError:  # nothing paired
        return None
    components = None
    if not ratio:
        try:
            components = sig.estimate_components(x - b, source=f"{agent_key} − {baseline_key}")
        except ValueError:
            components = None
    return Comparison(agent_key, route_set, metric, estimate, components, unit if ratio else "")


def _runs(data: ReportData, agent_key: str, route_set: str, extra: dict) -> dict[int, tuple]:
    return {
        seed: s.records for seed, s in seed_summaries(data, agent_key, route_set, extra).items()
    }


@dataclass(frozen=True)
class DesignLine:
    """The design of one route set's comparisons and its DS MDE from the run's own components."""

    route_set: str
    design: sig.Design
    components: sig.VarianceComponents
    mde: float
    mde_with_seed_default: float | None  # one seed: the MDE had retraining the default spread
    rows: int

    def text(self) -> str:
        c = self.components
        name = SET_NAMES.get(self.route_set, self.route_set)
        parts = [f"route std of the paired DS differences {c.sd_route:.1f}"]
        if "seed" in c.measured:
            parts.append(f"seed std {c.sd_seed:.1f}")
        if "rep" in c.measured:
            parts.append(f"repetition std {c.sd_rep:.1f}")
        spread = ", ".join(parts) + f", pooled over {self.rows} row(s)"
        line = (
            f"Design, {name}: {self.design.text()}; detectable Δ DS at 80 % power (two-sided "
            f"α = 0.05): {self.mde:.1f} ({spread})"
        )
        if self.design.n_routes < sig.MIN_ROUTES:
            line += f"; fewer than {sig.MIN_ROUTES} routes give no CI, so nothing here is marked"
        if self.mde_with_seed_default is not None:
            line += (
                f"; one training seed, so retraining is not in the CIs: with the quick "
                f"TransFuser's seed spread (std {sig.DEFAULT_COMPONENTS.sd_seed / math.sqrt(2):.2f} "
                f"per row) the detectable Δ is {self.mde_with_seed_default:.1f}"
            )
        return line + "."


@dataclass
class Comparisons:
    """All comparisons of a report: ``cells[(agent_key, column_id)]`` and a design line per
    leaderboard route set that has any."""

    cells: dict[tuple[str, str], Comparison] = field(default_factory=dict)
    designs: list[DesignLine] = field(default_factory=list)
    red_light_unit: str = PER_KM

    def get(self, agent_key: str, column_id: str) -> Comparison | None:
        return self.cells.get((agent_key, column_id))


def build_comparisons(data: ReportData) -> Comparisons:
    """Every non-privileged row (TransFuser itself excepted) against TransFuser."""
    extra = extra_seed_paths(data, note=False)
    short_records = [r for (_, s), summary in data.summaries.items() if s == SHORT
                     for r in summary.records]  # fmt: skip
    out = Comparisons(red_light_unit=red_light_rate_unit(short_records))
    baselines = {s: _runs(data, BASELINE_KEY, s, extra) for s in LEADERBOARD_SETS}
    for agent in data.agents:
        if agent.privileged or agent.key == BASELINE_KEY:
            continue
        rows = {s: _runs(data, agent.key, s, extra) for s in LEADERBOARD_SETS}  # read once
        for column_id, (route_set, metric) in COLUMN_METRICS.items():
            row = rows[route_set]
            if not row or not baselines[route_set]:
                continue
            comparison = compare_runs(agent.key, route_set, metric, row, baselines[route_set],
                                      out.red_light_unit)  # fmt: skip
            if comparison is not None:
                out.cells[(agent.key, column_id)] = comparison
    for route_set in LEADERBOARD_SETS:
        line = design_line(route_set, [c for c in out.cells.values()
                                       if c.route_set == route_set and c.metric == "ds"])  # fmt: skip
        if line is not None:
            out.designs.append(line)
    return out


def design_line(route_set: str, comparisons: Sequence[Comparison]) -> DesignLine | None:
    """The design (the largest paired one among the rows) and the MDE from the pooled
    components; None without a comparison that has components."""
    with_components = [c for c in comparisons if c.components is not None]
    if not with_components:
        return None
    pooled = sig.pool_components([c.components for c in with_components if c.components],
                                 source="this run")  # fmt: skip
    widest = max(
        with_components, key=lambda c: (c.estimate.n_seeds, c.estimate.n_routes, c.estimate.n_reps)
    )
    e = widest.estimate
    design = sig.Design(e.n_seeds, e.n_routes, max(1, round(e.n_reps)))
    mde = sig.planned_mde(design.n_routes, design.n_reps, design.n_seeds, pooled)
    with_seed = None
    if design.n_seeds == 1:
        assumed = sig.VarianceComponents(pooled.sd_route, sig.DEFAULT_COMPONENTS.sd_seed,
                                         pooled.sd_interaction, pooled.sd_rep)  # fmt: skip
        with_seed = sig.planned_mde(design.n_routes, design.n_reps, 1, assumed)
    return DesignLine(route_set, design, pooled, mde, with_seed, len(with_components))


def components_from_results(
    results_dir: str | Path, route_set: str = SHORT, baseline: str = BASELINE_KEY
) -> sig.VarianceComponents:
    """DS variance components of a results folder's rows against ``baseline`` on
    ``route_set``, pooled over the learned rows (the input of a `--plan` from a finished run).

    Raises :class:`ValueError` when the folder holds no paired comparison on that set.
    """
    data = load_report_data(results_dir)
    extra = extra_seed_paths(data, note=False)
    base = _runs(data, baseline, route_set, extra)
    found = []
    for agent in data.agents:
        if agent.privileged or agent.key == baseline or not base:
            continue
        row = _runs(data, agent.key, route_set, extra)
        comparison = (
            compare_runs(agent.key, route_set, "ds", row, base, baseline_key=baseline)
            if row
            else None
        )
        if comparison is not None and comparison.components is not None:
            found.append(comparison.components)
    if not found:
        raise ValueError(f"{results_dir}: no learned row paired with {baseline} on {route_set}")
    return sig.pool_components(found, source=f"{results_dir} ({route_set}, {len(found)} rows)")


def paper_plan(
    results_dir: str | Path | None = None, design: Mapping[str, sig.Design] | None = None
) -> list[str]:
    """The lines `cogtf-bench benchmark --profile paper --plan` prints: per Town05 set, the
    design (default :data:`significance.PAPER_DESIGN`) and its expected detectable Δ DS, from
    ``results_dir``'s own variance components where it holds paired rows on that set, else
    from the documented defaults (:data:`significance.DEFAULT_COMPONENTS`)."""
    design = dict(design or sig.PAPER_DESIGN)
    lines = []
    for route_set, d in design.items():
        components = sig.DEFAULT_COMPONENTS
        if results_dir is not None and Path(results_dir).is_dir():
            try:
                components = components_from_results(results_dir, route_set)
            except (ValueError, ReportError):
                components = sig.DEFAULT_COMPONENTS
        if "seed" not in components.measured and components is not sig.DEFAULT_COMPONENTS:
            components = dataclasses.replace(components, sd_seed=sig.DEFAULT_COMPONENTS.sd_seed)
        if d.n_routes < 2:  # one route: no spread over routes to test a difference against
            lines.append(
                f"{SET_NAMES.get(route_set, route_set)}: {d.text()}; no paired test (a design "
                "needs ≥ 2 routes): its cells are descriptive"
            )
            continue
        mde = sig.planned_mde(d.n_routes, d.n_reps, d.n_seeds, components)
        lines.append(
            f"{SET_NAMES.get(route_set, route_set)}: {d.text()}; expected detectable Δ DS at 80 % "
            f"power (two-sided α = 0.05): {mde:.1f} (variance: {components.source})"
        )
    return lines
