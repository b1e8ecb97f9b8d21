"""CARLA leaderboard 1.0 scoring: route records, global aggregation and the results file.

Per route (docs/design.md §5)::

    R  = route completion, percent (100 when completed)
    P  = prod_j p_j ** n_j * (1 - outside_route_lanes_percentage / 100)
    DS = R * P                      (so DS is in [0, 100])

with p = 0.50 pedestrian, 0.60 vehicle, 0.65 layout collision, 0.70 red light, 0.80 stop sign.
Over routes x repetitions the global DS, RC and IP are plain means (global DS != RC * IP), with
sample standard deviations; the global ``infractions`` are the leaderboard's (per route, count per
completed km, summed over routes), ``infractions_per_km_driven`` the report's (total counts over
total odometer km). docs/conventions.md lists where this module departs from leaderboard 1.0.

The results file is the leaderboard 1.0 checkpoint JSON (``statistics_manager.py`` /
``checkpoint_tools.py``), so existing leaderboard tools read it::

    {"_checkpoint": {"global_record": {...}, "progress": [done, total], "records": [...]},
     "entry_status": "Started" | "Finished" | "Finished with agent errors" | "Crashed" | ...,
     "eligible": bool,
     "sensors": [...], "values": ["%.3f", ...], "labels": [...]}
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from cogtf_bench.atomic_files import write_json_atomic

# The record's infraction keys (RouteRecord order) and their penalty factors per occurrence
# (leaderboard 1.0 PENALTY_*) are declared once, in cogtf_bench/leaderboard/infractions.py.
from cogtf_bench.leaderboard.infractions import INFRACTION_KEYS, INFRACTIONS, PENALTIES  # noqa: F401

SCORE_KEYS = ("score_route", "score_penalty", "score_composed")

STATUS_COMPLETED = "Completed"
STATUS_FAILED = "Failed"
STATUS_DEVIATED = "Failed - Agent deviated from the route"
STATUS_BLOCKED = "Failed - Agent got blocked"
STATUS_TIMED_OUT = "Failed - Agent timed out"
STATUS_SIMULATION_CRASHED = "Failed - Simulation crashed"
STATUS_AGENT_CRASHED = "Failed - Agent crashed"
STATUS_AGENT_SETUP = "Failed - Agent couldn't be set up"
STATUSES = (
    STATUS_COMPLETED,
    STATUS_FAILED,
    STATUS_DEVIATED,
    STATUS_BLOCKED,
    STATUS_TIMED_OUT,
    STATUS_SIMULATION_CRASHED,
    STATUS_AGENT_CRASHED,
    STATUS_AGENT_SETUP,
)
CRASH_STATUSES = (STATUS_SIMULATION_CRASHED, STATUS_AGENT_CRASHED, STATUS_AGENT_SETUP)

ENTRY_STATUSES = (
    "Started",
    "Finished",
    "Finished with agent errors",
    "Finished with missing data",
    "Crashed",
)
# What leaderboard 1.0 itself may also write; accepted when loading a file.
_KNOWN_ENTRY_STATUSES = ENTRY_STATUSES + ("Rejected", "Invalid")

LABELS = [
    "Avg. driving score",
    "Avg. route completion",
    "Avg. infraction penalty",
    *(infraction.label for infraction in INFRACTIONS),
]

# The per-km-driven rates divide by at least 1 m (a run that never moved has no rate).
_MIN_KM = 0.001


class ResultsError(ValueError):
    """A results file is missing, unreadable or malformed; the message names the file and key."""


# --------------------------------------------------------------------------------------------
# Route records
# --------------------------------------------------------------------------------------------


def infraction_penalty(counts: Mapping[str, int], outside_lanes_percentage: float = 0.0) -> float:
    """P = prod_j p_j ** n_j * (1 - outside% / 100), for counts keyed by infraction key.

    Keys without a penalty (route_dev, ...) are ignored; ``outside_lanes_percentage`` is in
    percent of the completed route (clipped to [0, 100]).
    """
    penalty = 1.0
    for key, factor in PENALTIES.items():
        penalty *= factor ** int(counts.get(key, 0))
    outside = min(max(float(outside_lanes_percentage), 0.0), 100.0)
    return penalty * (1.0 - outside / 100.0)


def driving_score(route_completion: float, penalty: float) -> float:
    """DS = max(R * P, 0), R in percent."""
    return max(route_completion * penalty, 0.0)


def route_record(
    route_id: str,
    index: int,
    status: str,
    infractions: Mapping[str, Sequence[str]] | None,
    route_completion: float,
    route_length: float,
    duration_game: float,
    duration_system: float,
    outside_lanes_percentage: float = 0.0,
    distance_driven_m: float | None = None,
    red_light_encounters: int | None = None,
) -> dict:
    """One route's record in the leaderboard 1.0 format, plus a few extra fields.

    Args:
        route_id: the route's id (the leaderboard writes e.g. ``"RouteScenario_3"``).
        index: position of this run in the route x repetition list (unique per run).
        status: one of :data:`STATUSES`. A route whose agent or simulation crashed mid-run
            keeps the R and P it had reached, as ``compute_route_statistics`` reads the
            criteria then (:func:`crashed_record` is for runs that never started).
        infractions: message lists per infraction key (missing keys are empty).
        route_completion: R in percent.
        route_length: metres, written to ``meta.route_length``.
        duration_game, duration_system: seconds of simulated and wall-clock time.
        outside_lanes_percentage: percent of the completed route driven outside route lanes.
        distance_driven_m: odometer metres, kept in ``meta`` for the per-km rates.
        red_light_encounters: approaches reached while their light said stop
            (``criteria.RedLightEncounterMonitor``), kept in ``meta`` for violations per
            encounter.

    Extra fields: ``num_infractions`` (all infraction messages), ``infraction_counts``,
    ``meta.distance_driven_m``, ``meta.red_light_encounters`` and
    ``meta.outside_route_lanes_percentage``.
    """
    if status not in STATUSES:
        raise ValueError(f"unknown route status {status!r}; expected one of {list(STATUSES)}")
    infractions = infractions or {}
    unknown = sorted(set(infractions) - set(INFRACTION_KEYS))
    if unknown:
        raise ValueError(f"unknown infraction key(s) {unknown}; expected {list(INFRACTION_KEYS)}")
    lists = {key: [str(m) for m in infractions.get(key, ())] for key in INFRACTION_KEYS}
    counts = {key: len(messages) for key, messages in lists.items()}
    penalty = infraction_penalty(counts, outside_lanes_percentage)
    score_route = float(route_completion)
    meta: dict[str, Any] = {
        "route_length": float(route_length),
        "duration_game": float(duration_game),
        "duration_system": float(duration_system),
        "outside_route_lanes_percentage": float(outside_lanes_percentage),
    }
    if distance_driven_m is not None:
        meta["distance_driven_m"] = float(distance_driven_m)
    if red_light_encounters is not None:
        meta["red_light_encounters"] = int(red_light_encounters)
    return {
        "index": int(index),
        "route_id": route_id,
        "status": status,
        "infractions": lists,
        "scores": {
            "score_route": score_route,
            "score_penalty": penalty,
            "score_composed": driving_score(score_route, penalty),
        },
        "meta": meta,
        "num_infractions": sum(counts.values()),
        "infraction_counts": counts,
    }


def crashed_record(
    route_id: str,
    index: int,
    route_length: float,
    status: str = STATUS_SIMULATION_CRASHED,
    duration_game: float = 0.0,
    duration_system: float = 0.0,
    infractions: Mapping[str, Sequence[str]] | None = None,
) -> dict:
    """The record of a route run that never started (the agent could not be set up, the
    simulation could not load the route): R = 0, P = 1, DS = 0, as the leaderboard records it
    when no scenario was running; recorded so that the evaluation goes on and the mean counts
    it. ``route_length`` is the keypoint length (:func:`keypoint_route_length`)."""
    if status not in CRASH_STATUSES:
        raise ValueError(f"crashed_record status must be one of {list(CRASH_STATUSES)}")
    return route_record(
        route_id,
        index,
        status,
        infractions,
        0.0,
        route_length,
        duration_game,
        duration_system,
        0.0,
        0.0,
    )


def keypoint_route_length(keypoints: Sequence[Sequence[float]]) -> float:
    """``compute_route_length``: the polyline length through the route's keypoints, metres
    (world x, y; the towns are flat, so z adds nothing)."""
    total = 0.0
    for (x0, y0, *_), (x1, y1, *_) in zip(keypoints[:-1], keypoints[1:], strict=True):
        total += math.hypot(x1 - x0, y1 - y0)
    return total


def record_distance_km(record: Mapping[str, Any]) -> float:
    """Km driven on a route: ``meta.distance_driven_m`` if present, else
    ``route_length * score_route / 100`` (the leaderboard's estimate)."""
    meta = record.get("meta", {})
    driven = meta.get("distance_driven_m")
    if driven is not None:
        return float(driven) / 1000.0
    return float(meta.get("route_length", 0.0)) * float(record["scores"]["score_route"]) / 1e5


def completed_routes(records: Sequence[Mapping[str, Any]]) -> int:
    """How many route records ended with the leaderboard status ``Completed``."""
    return sum(r["status"] == STATUS_COMPLETED for r in records)


# --------------------------------------------------------------------------------------------
# Global aggregation
# --------------------------------------------------------------------------------------------


def _mean(values: Sequence[float]) -> float:
    return sum(values) / len(values) if values else 0.0


def _sample_std(values: Sequence[float]) -> float:
    """Sample standard deviation (ddof = 1); 0 for fewer than two values (the leaderboard
    writes "NaN" for a single route)."""
    if len(values) < 2:
        return 0.0
    mean = _mean(values)
    return math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def leaderboard_infractions(records: Sequence[Mapping[str, Any]]) -> dict[str, float]:
    """``compute_global_statistics``' infractions: per key, the sum over routes of
    ``count / (score_route / 100 * route_length / 1000)``, routes with R = 0 skipped (the
    leaderboard's "the vehicle hasn't moved" rule)."""
    out = dict.fromkeys(INFRACTION_KEYS, 0.0)
    for r in records:
        completed_km = float(r["scores"]["score_route"]) / 100 * float(r["meta"]["route_length"])
        completed_km /= 1000.0
        if completed_km <= 0:  # R = 0 (or a zero-length route, where the leaderboard divides by 0)
            continue
        for key in INFRACTION_KEYS:
            out[key] += len(r["infractions"][key]) / completed_km
    return out


def global_record(records: Sequence[Mapping[str, Any]]) -> dict:
    """The leaderboard 1.0 ``global_record`` over route records (routes x repetitions).

    - ``scores``: plain means of score_route (RC), score_penalty (IP), score_composed (DS) over
      the records given (so DS != RC * IP); ``scores_std_dev``: their sample standard deviations
      (0.0 for one record, where the leaderboard writes "NaN").
    - ``infractions``: the leaderboard's figures (:func:`leaderboard_infractions`).
    - ``meta``: ``total_length`` (sum of route_length), ``duration_game``, ``duration_system``
      (sums), ``exceptions`` ([route_id, index, status] of every record not completed, present
      only when there is one, as the leaderboard), plus ``distance_driven_km`` and
      ``num_records``.
    - extras: ``infractions_per_km_driven`` (per key, total count over total odometer km from
      :func:`record_distance_km`, floored at 1 m: the report's rate), ``infractions_total``
      (counts) and ``infractions_per_route`` (mean count per record: the paper's red-light
      column is ``infractions_per_route["red_light"]``).
    """
    count = len(records)
    columns = {key: [float(r["scores"][key]) for r in records] for key in SCORE_KEYS}
    totals = {key: sum(len(r["infractions"][key]) for r in records) for key in INFRACTION_KEYS}
    km = sum(record_distance_km(r) for r in records)
    exceptions = [
        [r["route_id"], r["index"], r["status"]] for r in records if r["status"] != STATUS_COMPLETED
    ]
    meta: dict[str, Any] = {
        "total_length": sum(float(r["meta"]["route_length"]) for r in records),
        "duration_game": sum(float(r["meta"].get("duration_game", 0.0)) for r in records),
        "duration_system": sum(float(r["meta"].get("duration_system", 0.0)) for r in records),
        "distance_driven_km": km,
        "num_records": count,
    }
    if exceptions:
        meta["exceptions"] = exceptions
    return {
        "index": -1,
        "route_id": -1,
        "status": STATUS_FAILED if exceptions else STATUS_COMPLETED,
        "infractions": leaderboard_infractions(records),
        "scores": {key: _mean(columns[key]) for key in SCORE_KEYS},
        "scores_std_dev": {key: _sample_std(columns[key]) for key in SCORE_KEYS},
        "meta": meta,
        "infractions_per_km_driven": {
            key: totals[key] / max(km, _MIN_KM) for key in INFRACTION_KEYS
        },
        "infractions_total": totals,
        "infractions_per_route": {
            key: totals[key] / count if count else 0.0 for key in INFRACTION_KEYS
        },
    }


def _values(global_rec: Mapping[str, Any]) -> list[str]:
    """The checkpoint's ``values``: '%.3f' strings in the order of :data:`LABELS`."""
    scores, infractions = global_rec["scores"], global_rec["infractions"]
    numbers = [scores["score_composed"], scores["score_route"], scores["score_penalty"]]
    numbers += [infractions[key] for key in INFRACTION_KEYS]
    return [f"{v:.3f}" for v in numbers]


# --------------------------------------------------------------------------------------------
# The checkpoint (results) file
# --------------------------------------------------------------------------------------------


def empty_results(total: int = 0, sensors: Sequence[Any] = ()) -> dict:
    """A fresh checkpoint, as the leaderboard's ``create_default_json_msg`` (with progress)."""
    return {
        "_checkpoint": {"global_record": {}, "progress": [0, int(total)], "records": []},
        "entry_status": "Started",
        "eligible": False,
        "sensors": list(sensors),
        "values": [],
        "labels": [],
    }


def _sort_key(record: Mapping[str, Any]) -> tuple:
    return (record["index"], str(record["route_id"]))


def counted_records(records: Iterable[Mapping[str, Any]]) -> int:
    """The checkpoint's ``progress[0]``: the records whose simulation did not crash (the
    leaderboard's ``RouteIndexer`` does not move past a route whose simulation crashed, so a
    resumed run runs it again)."""
    return sum(r["status"] != STATUS_SIMULATION_CRASHED for r in records)


def build_results(
    records: Iterable[Mapping[str, Any]],
    total: int,
    sensors: Sequence[Any] = (),
    entry_status: str | None = None,
) -> dict:
    """The full checkpoint JSON for ``records`` out of ``total`` planned route runs.

    Records are sorted by index. ``entry_status`` defaults, once every planned run has a record,
    to ``save_global_record``'s: "Finished with missing data" when a route's simulation crashed
    (``progress[0]`` does not count it: :func:`counted_records`), else "Finished with agent
    errors" when a route status names the agent (any "Failed - Agent ..."), else "Finished";
    before that "Started". Pass "Crashed" when the evaluation itself died. ``eligible`` is true
    for "Finished" and "Finished with agent errors", as there.
    """
    records = sorted((dict(r) for r in records), key=_sort_key)
    counted = counted_records(records)
    if entry_status is None:
        if len(records) < total:
            entry_status = "Started"
        elif counted < total:
            entry_status = "Finished with missing data"
        elif any("Agent" in str(r["status"]) for r in records):
            entry_status = "Finished with agent errors"
        else:
            entry_status = "Finished"
    if entry_status not in ENTRY_STATUSES:
        raise ValueError(
            f"entry_status must be one of {list(ENTRY_STATUSES)}, got {entry_status!r}"
        )
    results = empty_results(total, sensors)
    results["_checkpoint"]["records"] = records
    results["_checkpoint"]["progress"] = [counted, int(total)]
    if records:
        g = global_record(records)
        results["_checkpoint"]["global_record"] = g
        results["values"] = _values(g)
        results["labels"] = list(LABELS)
    results["entry_status"] = entry_status
    results["eligible"] = entry_status in ("Finished", "Finished with agent errors")
    return results


def merge_record(results: dict, record: Mapping[str, Any]) -> dict:
    """Put ``record`` into ``results`` (in place, also returned): it replaces a record with the
    same (route_id, index), else it is added; the global record, values, progress and entry
    status are recomputed (a "Crashed" entry stays crashed until it finishes)."""
    checkpoint = results["_checkpoint"]
    key = (record["route_id"], record["index"])
    kept = [r for r in checkpoint["records"] if (r["route_id"], r["index"]) != key]
    total = max(int(checkpoint.get("progress", [0, 0])[1]), len(kept) + 1)
    previous = results.get("entry_status")
    entry = "Crashed" if previous == "Crashed" and len(kept) + 1 < total else None
    merged = build_results(kept + [dict(record)], total, results.get("sensors", []), entry)
    results.clear()
    results.update(merged)
    return results


def save_results(path: str | os.PathLike, results: Mapping[str, Any]) -> Path:
    """Write the checkpoint atomically (a reader never sees half a file)."""
    return write_json_atomic(path, results)


def _require(condition: bool, path: Path, where: str, problem: str) -> None:
    if not condition:
        raise ResultsError(f"{path}: {where}: {problem}")


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def validate_record(record: Any, path: Path, where: str) -> None:
    """Check one route record's leaderboard fields; raises :class:`ResultsError`."""
    _require(isinstance(record, dict), path, where, "a record must be an object")
    for name in ("index", "route_id", "status", "infractions", "scores", "meta"):
        _require(name in record, path, where, f"missing key {name!r}")
    _require(
        isinstance(record["index"], int)
        and not isinstance(record["index"], bool)
        and record["index"] >= 0,
        path,
        f"{where}.index",
        "must be an integer >= 0",
    )
    _require(isinstance(record["status"], str), path, f"{where}.status", "must be a string")
    infractions = record["infractions"]
    _require(isinstance(infractions, dict), path, f"{where}.infractions", "must be an object")
    for key in INFRACTION_KEYS:
        value = infractions.get(key)
        _require(
            isinstance(value, list) and all(isinstance(m, str) for m in value),
            path,
            f"{where}.infractions.{key}",
            "must be a list of message strings",
        )
    scores = record["scores"]
    _require(isinstance(scores, dict), path, f"{where}.scores", "must be an object")
    for key in SCORE_KEYS:
        _require(_is_number(scores.get(key)), path, f"{where}.scores.{key}", "must be a number")
    meta = record["meta"]
    _require(isinstance(meta, dict), path, f"{where}.meta", "must be an object")
    _require(
        _is_number(meta.get("route_length")), path, f"{where}.meta.route_length", "must be a number"
    )


def load_results(path: str | os.PathLike) -> dict:
    """Read and validate a checkpoint file, for resuming.

    Raises :class:`ResultsError` naming the file and the problem (not JSON, with line and
    column; a missing or malformed key, with its dotted path and record number).
    """
    path = Path(path)
    if not path.is_file():
        raise ResultsError(f"{path}: results file does not exist")
    text = path.read_text(encoding="utf-8")
    if not text.strip():
        raise ResultsError(f"{path}: results file is empty")
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise ResultsError(
            f"{path}: not valid JSON at line {error.lineno} column {error.colno}: {error.msg}"
        ) from None
    _require(isinstance(data, dict), path, "top level", "must be an object")
    _require(
        isinstance(data.get("_checkpoint"), dict), path, "_checkpoint", "missing or not an object"
    )
    checkpoint = data["_checkpoint"]
    records = checkpoint.get("records")
    _require(isinstance(records, list), path, "_checkpoint.records", "missing or not a list")
    progress = checkpoint.get("progress")
    _require(
        isinstance(progress, list)
        and len(progress) == 2
        and all(isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in progress),
        path,
        "_checkpoint.progress",
        "must be [done, total] with integers >= 0",
    )
    _require(
        isinstance(checkpoint.get("global_record", {}), dict),
        path,
        "_checkpoint.global_record",
        "must be an object",
    )
    entry = data.get("entry_status")
    _require(
        entry in _KNOWN_ENTRY_STATUSES,
        path,
        "entry_status",
        f"{entry!r} is not one of {list(_KNOWN_ENTRY_STATUSES)}",
    )
    seen: dict[tuple, int] = {}
    for number, record in enumerate(records):
        where = f"_checkpoint.records[{number}]"
        validate_record(record, path, where)
        key = (record["route_id"], record["index"])
        _require(
            key not in seen,
            path,
            where,
            f"duplicate (route_id, index) {key!r}, also in records[{seen.get(key)}]",
        )
        seen[key] = number
    return data
