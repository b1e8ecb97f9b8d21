"""Reading a results folder into per-(agent, route set) summaries (docs/report_format.md).

Layout of a results folder::

    <results>/<agent_key>__<route_set>.json              leaderboard 1.0 results (one per pair)
    <results>/aux_metrics/ss.json, tl.json               optional auxiliary-network metrics
    <results>/aux_metrics/tl_head.json                   optional TL heads' validation accuracy
    <results>/videos/<agent_key>__<route_set>__<route_id>.mp4   optional per-route videos

``agent_key`` is the stem of the agent's config in agents/ (its ``name`` is the row label).
Every number is recomputed from the records with :func:`cogtf_bench.leaderboard.scoring.global_record`
(the same maths that wrote the file's ``global_record``), so a file written by another
leaderboard version, whose per-km rates were sums of per-route rates, is still summarised by
this project's definition.
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cogtf_bench.leaderboard import scoring
from cogtf_bench.leaderboard.infractions import COLLISION_KEYS

# The leaderboard route sets; every other route set goes to the "transfer" table.
SHORT = "town05_short"
LONG = "town05_long"
LEADERBOARD_SETS = (SHORT, LONG)

# Agent keys (agents/*.yaml stems) in the paper's Table 1 order; other agents follow, sorted.
PAPER_ORDER = (
    "expert",
    "cilrs",
    "aim",
    "transfuser",
    "early_fusion_tl",
    "late_fusion_tl",
    "early_fusion_ss",
    "all_fusion_ss",
    "aux_head_tl",
    "aux_head_ss",
    "aux_head_tl_ss",
    "cogtf",
)
BASELINE_KEY = "transfuser"  # the row the inference-time delta is measured against

# Drivers that see privileged ground truth: shown, but never ranked best/second.
PRIVILEGED_KEYS = frozenset({"expert", "pure_pursuit"})

SEPARATOR = "__"
AUX_DIR = "aux_metrics"
VIDEO_DIR = "videos"
AUX_KINDS = ("ss", "tl")
TL_HEAD_FILE = "tl_head.json"  # the TL heads' stop/proceed accuracy per row and seed


class ReportError(ValueError):
    """A file of the results folder is unreadable or malformed; the message names it."""


@dataclass(frozen=True)
class AgentInfo:
    """One leaderboard row: the agent's key, its label and whether it is privileged."""

    key: str
    label: str
    privileged: bool


@dataclass(frozen=True)
class Summary:
    """One results file (an agent on a route set), summarised over routes × repetitions."""

    agent_key: str
    route_set: str
    path: Path
    records: tuple[dict, ...]
    planned: int  # route runs planned (the checkpoint's progress[1])
    entry_status: str
    global_record: dict  # scoring.global_record over the records (empty without records)
    inference_ms: tuple[float, ...]  # per-record mean run_step time, crashed runs left out

    @property
    def runs(self) -> int:
        return len(self.records)

    @property
    def complete(self) -> bool:
        return self.runs > 0 and self.runs >= self.planned and self.entry_status != "Crashed"

    def score(self, key: str) -> tuple[float, float] | None:
        """(mean, sample std) of a score key (score_composed, score_route, score_penalty)."""
        if not self.records:
            return None
        g = self.global_record
        return float(g["scores"][key]), float(g["scores_std_dev"][key])

    @property
    def ds(self) -> tuple[float, float] | None:
        return self.score("score_composed")

    @property
    def rc(self) -> tuple[float, float] | None:
        return self.score("score_route")

    def per_km(self, key: str) -> float | None:
        """Total count of an infraction key over total km driven."""
        return float(self.global_record["infractions_per_km_driven"][key]) if self.records else None

    def per_route(self, key: str) -> float | None:
        """Mean count of an infraction key per route run (the paper's red-light column)."""
        return float(self.global_record["infractions_per_route"][key]) if self.records else None

    def red_lights_per_encounter(self) -> float | None:
        """Red lights run per red-light encounter (``meta.red_light_encounters``, summed over
        the records that carry it); None without such records or without an encounter."""
        counted = [r for r in self.records if "red_light_encounters" in r.get("meta", {})]
        encounters = sum(int(r["meta"]["red_light_encounters"]) for r in counted)
        if not encounters:
            return None
        return sum(len(r["infractions"]["red_light"]) for r in counted) / encounters

    def encounters_per_route(self) -> float | None:
        """Mean ``meta.red_light_encounters`` over the records that carry it."""
        counts = [
            int(r["meta"]["red_light_encounters"])
            for r in self.records
            if "red_light_encounters" in r.get("meta", {})
        ]
        return sum(counts) / len(counts) if counts else None

    @property
    def collisions_per_km(self) -> float | None:
        if not self.records:
            return None
        return sum(self.per_km(k) or 0.0 for k in COLLISION_KEYS)

    def route_ds(self) -> dict[str, float]:
        """Mean DS per route id over its repetitions."""
        values: dict[str, list[float]] = {}
        for record in self.records:
            values.setdefault(str(record["route_id"]), []).append(
                float(record["scores"]["score_composed"])
            )
        return {route: sum(v) / len(v) for route, v in values.items()}


@dataclass(frozen=True)
class Video:
    agent_key: str
    route_set: str
    route_id: str
    path: Path


@dataclass
class ReportData:
    """Everything a report shows, read from one results folder."""

    results_dir: Path
    agents: list[AgentInfo]
    summaries: dict[tuple[str, str], Summary]
    aux: dict[str, dict[str, Any]] = field(default_factory=dict)
    videos: list[Video] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)  # skipped files, incomplete runs

    def get(self, agent_key: str, route_set: str) -> Summary | None:
        return self.summaries.get((agent_key, route_set))

    @property
    def route_sets(self) -> list[str]:
        return sorted({route_set for _, route_set in self.summaries})

    @property
    def transfer_sets(self) -> list[str]:
        return [s for s in self.route_sets if s not in LEADERBOARD_SETS]

    def inference_ms(self, agent_key: str) -> float | None:
        """Mean of the records' inference_ms on the leaderboard route sets (Town05)."""
        values = [
            ms
            for route_set in LEADERBOARD_SETS
            if (summary := self.get(agent_key, route_set)) is not None
            for ms in summary.inference_ms
        ]
        return sum(values) / len(values) if values else None


def natural_key(text: str) -> list:
    """Sort key that orders "route_2" before "route_10"."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text)]


def _agent_label(key: str, records: Sequence[Mapping[str, Any]]) -> str:
    """The row label: ``name`` of agents/<key>.yaml, else the records' ``agent``, else the key."""
    from cogtf_bench.configuration import ConfigError
    from cogtf_bench.driving.config import load_agent_spec

    try:
        return load_agent_spec(key).name
    except (ConfigError, FileNotFoundError, OSError, ValueError):
        pass
    for record in records:
        name = record.get("agent")
        # The runner writes a config *path* for runs that crashed before the config was read.
        if isinstance(name, str) and name and not name.endswith((".yaml", ".yml")):
            return name
    return key


def _is_privileged(key: str, label: str) -> bool:
    return key in PRIVILEGED_KEYS or "privileged" in label.lower()


def summarise(path: Path, agent_key: str, route_set: str) -> Summary:
    """Load and validate one results file (scoring.load_results) and summarise it."""
    try:
        data = scoring.load_results(path)
    except scoring.ResultsError as error:
        raise ReportError(f"corrupt results file: {error}") from None
    checkpoint = data["_checkpoint"]
    records = tuple(dict(r) for r in checkpoint["records"])
    # A crashed run's inference_ms is 0 or a fragment: it would bias the model's timing.
    inference = tuple(
        float(r["inference_ms"])
        for r in records
        if r.get("status") not in scoring.CRASH_STATUSES
        and isinstance(r.get("inference_ms"), int | float)
        and math.isfinite(r["inference_ms"])
    )
    return Summary(
        agent_key=agent_key,
        route_set=route_set,
        path=path,
        records=records,
        planned=int(checkpoint["progress"][1]),
        entry_status=str(data["entry_status"]),
        global_record=scoring.global_record(records) if records else {},
        inference_ms=inference,
    )


def _load_aux(path: Path, kind: str) -> dict[str, Any]:
    """Validate an auxiliary-metrics file; errors name the file and the field."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ReportError(f"{path}: unreadable auxiliary metrics ({error})") from None

    def fail(problem: str) -> None:
        raise ReportError(f"{path}: {problem}")

    if not isinstance(data, dict):
        fail("must be a JSON object")
    if data.get("kind", kind) != kind:
        fail(f"kind is {data.get('kind')!r}, expected {kind!r}")
    metric = "miou" if kind == "ss" else "map50"
    value = data.get(metric)
    if not isinstance(value, int | float) or isinstance(value, bool) or not 0 <= value <= 1:
        fail(f"{metric} must be a number in [0, 1], got {value!r}")
    fps = data.get("fps")
    if fps is not None and (not isinstance(fps, int | float) or isinstance(fps, bool) or fps < 0):
        fail(f"fps must be a number >= 0, got {fps!r}")
    state = data.get("state_accuracy")  # the TL detector's per-frame state probe (optional)
    if state is not None and (
        not _fraction(state) or not isinstance(data.get("state_frames"), int)
    ):
        fail(
            f"state_accuracy must be a number in [0, 1] with an integer state_frames, got {state!r}"
        )
    per_class = data.get("per_class_iou", {})
    # null: a class absent from the validation frames (its IoU is undefined, not zero).
    if not isinstance(per_class, dict) or not all(
        v is None or (isinstance(v, int | float) and not isinstance(v, bool))
        for v in per_class.values()
    ):
        fail("per_class_iou must map class names to numbers (or null for classes never seen)")
    return {"kind": kind, **data}


def _fraction(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and 0 <= value <= 1


def _load_tl_heads(path: Path) -> dict[str, Any]:
    """Validate ``aux_metrics/tl_head.json`` (``{"kind": "tl_head", "rows": {row: {"seeds":
    {seed: accuracy}, "frames": n}}}``, benchmarks/study.py); errors name the file and field."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ReportError(f"{path}: unreadable TL head metrics ({error})") from None
    rows = data.get("rows") if isinstance(data, dict) else None
    if not isinstance(rows, dict):
        raise ReportError(f"{path}: must be a JSON object with a rows object")
    for row, entry in rows.items():
        seeds = entry.get("seeds") if isinstance(entry, dict) else None
        if not isinstance(seeds, dict) or not seeds or not all(map(_fraction, seeds.values())):
            raise ReportError(f"{path}: rows.{row}.seeds must map seeds to accuracies in [0, 1]")
    return {"kind": "tl_head", "rows": rows}


def _order(keys: Sequence[str]) -> list[str]:
    paper = [k for k in PAPER_ORDER if k in keys]
    return paper + sorted((k for k in keys if k not in PAPER_ORDER), key=natural_key)


def load_report_data(results_dir: str | os.PathLike, show_missing_rows: bool = False) -> ReportData:
    """Read every results file of ``results_dir`` (see the module docstring).

    Raises :class:`ReportError` naming the file when one is corrupt. Files whose name does not
    follow ``<agent_key>__<route_set>.json`` are skipped with a note. ``show_missing_rows``
    lists every paper row even when it has no results file (all cells "–").
    """
    results_dir = Path(results_dir)
    if not results_dir.is_dir():
        raise ReportError(f"{results_dir}: results folder does not exist")
    notes: list[str] = []
    summaries: dict[tuple[str, str], Summary] = {}
    for path in sorted(results_dir.glob("*.json")):
        parts = path.stem.split(SEPARATOR)
        if len(parts) != 2 or not all(parts):
            notes.append(f"skipped {path.name}: not named <agent_key>__<route_set>.json")
            continue
        agent_key, route_set = parts
        summary = summarise(path, agent_key, route_set)
        summaries[(agent_key, route_set)] = summary
        if not summary.records:
            notes.append(f"{path.name}: no route runs recorded yet")
        elif not summary.complete:
            notes.append(
                f"{path.name}: incomplete, {summary.runs} of {summary.planned} route runs "
                f"(entry_status {summary.entry_status})"
            )

    if not summaries:
        notes.append(f"no results files (<agent_key>__<route_set>.json) in {results_dir}")
    keys = {agent_key for agent_key, _ in summaries}
    if show_missing_rows:
        keys |= set(PAPER_ORDER)
    agents = []
    for key in _order(sorted(keys)):
        records = [r for (k, _), s in summaries.items() if k == key for r in s.records]
        label = _agent_label(key, records)
        agents.append(AgentInfo(key, label, _is_privileged(key, label)))

    aux = {}
    for kind in AUX_KINDS:
        path = results_dir / AUX_DIR / f"{kind}.json"
        if path.is_file():
            aux[kind] = _load_aux(path, kind)
    if (results_dir / AUX_DIR / TL_HEAD_FILE).is_file():
        aux["tl_head"] = _load_tl_heads(results_dir / AUX_DIR / TL_HEAD_FILE)

    videos = []
    for path in sorted((results_dir / VIDEO_DIR).glob("*.mp4")):
        parts = path.stem.split(SEPARATOR)
        if len(parts) != 3 or not all(parts):
            notes.append(f"skipped video {path.name}: not <agent_key>__<route_set>__<route_id>.mp4")
            continue
        videos.append(Video(parts[0], parts[1], parts[2], path))
    videos.sort(key=lambda v: (v.agent_key, v.route_set, natural_key(v.route_id)))
    return ReportData(results_dir, agents, summaries, aux, videos, notes)
