"""Variance over training seeds: the study trains a learned row once per seed (``seeds`` in
envs/benchmark.yaml) and evaluates each; this table shows the mean ± sample std of the per-seed
scores beside the route std of the main table, so a reader sees which row differences are
larger than what retraining alone moves.

Layout: seed 0 is the main results file ``<results>/<agent_key>__<route_set>.json``; seeds ≥ 1
are ``<results>/seeds/<agent_key>__<route_set>__seed<N>.json`` (:func:`seed_results_path`).
"""

from __future__ import annotations

import re
import statistics
from dataclasses import dataclass
from pathlib import Path

from cogtf_bench.report.data import LEADERBOARD_SETS, SEPARATOR, ReportData, Summary, summarise

SEEDS_DIR = "seeds"
_SEED_FILE = re.compile(r"^(?P<agent>[^_].*?)__(?P<set>.+?)__seed(?P<seed>\d+)$")
SEED_HEADER = ("Agent", "Route set", "Seeds", "DS mean ± std over seeds", "DS route std (seed 0)",
               "RC mean ± std over seeds")  # fmt: skip


def seed_results_path(results_dir: str | Path, agent_key: str, route_set: str, seed: int) -> Path:
    """Where the evaluation of training seed ``seed`` of a row goes (seed 0: the main file)."""
    results_dir = Path(results_dir)
    if seed == 0:
        return results_dir / f"{agent_key}{SEPARATOR}{route_set}.json"
    return results_dir / SEEDS_DIR / f"{agent_key}{SEPARATOR}{route_set}{SEPARATOR}seed{seed}.json"


@dataclass(frozen=True)
class SeedRow:
    """One (agent, route set) over its training seeds; ds/rc: per-seed means (seed order)."""

    agent_key: str
    label: str
    route_set: str
    seeds: tuple[int, ...]
    ds: tuple[float, ...]
    rc: tuple[float, ...]
    route_std_ds: float | None

    def cells(self) -> list[str]:
        def mean_std(values: tuple[float, ...]) -> str:
            std = statistics.stdev(values) if len(values) > 1 else 0.0
            return f"{statistics.fmean(values):.2f} ± {std:.2f}"

        route = "–" if self.route_std_ds is None else f"{self.route_std_ds:.2f}"
        return [self.label, self.route_set, str(len(self.seeds)), mean_std(self.ds), route,
                mean_std(self.rc)]  # fmt: skip


def extra_seed_paths(data: ReportData, note: bool = True) -> dict[tuple[str, str], dict[int, Path]]:
    """(agent, route set) → {seed ≥ 1: results path} of ``<results>/seeds/``; files not named
    ``<agent>__<set>__seed<N>.json`` are skipped, with a note in ``data.notes`` if ``note``."""
    extra: dict[tuple[str, str], dict[int, Path]] = {}
    for path in sorted((data.results_dir / SEEDS_DIR).glob("*.json")):
        match = _SEED_FILE.match(path.stem)
        if match is None:
            if note:
                data.notes.append(
                    f"skipped {SEEDS_DIR}/{path.name}: not <agent>__<set>__seed<N>.json"
                )
            continue
        extra.setdefault((match["agent"], match["set"]), {})[int(match["seed"])] = path
    return extra


def seed_summaries(
    data: ReportData, agent_key: str, route_set: str, extra: dict | None = None
) -> dict[int, Summary]:
    """Training seed → its summary with records, seed 0 the main file (seeds without records
    left out). ``extra``: :func:`extra_seed_paths` when the caller already has it."""
    extra = extra_seed_paths(data, note=False) if extra is None else extra
    main = data.get(agent_key, route_set)
    summaries = {0: main} if main is not None and main.records else {}
    for seed, path in sorted(extra.get((agent_key, route_set), {}).items()):
        summary = summarise(path, agent_key, route_set)
        if summary.records:
            summaries[seed] = summary
    return summaries


def seed_rows(data: ReportData) -> list[SeedRow]:
    """Rows for every (agent, leaderboard set) with at least one extra training seed."""
    extra = extra_seed_paths(data)
    labels = {a.key: a.label for a in data.agents}
    rows = []
    for agent in data.agents:
        for route_set in LEADERBOARD_SETS:
            if not extra.get((agent.key, route_set)):
                continue
            main = data.get(agent.key, route_set)
            summaries = seed_summaries(data, agent.key, route_set, extra)
            ordered = sorted(summaries)
            rows.append(SeedRow(
                agent.key, labels.get(agent.key, agent.key), route_set, tuple(ordered),
                tuple(summaries[s].ds[0] for s in ordered), tuple(summaries[s].rc[0] for s in ordered),
                main.ds[1] if main is not None and main.records else None,
            ))  # fmt: skip
    return rows
