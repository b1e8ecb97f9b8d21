"""`cogtf-bench bench learning`: TransFuser's learning curve on one fixed collection.

Trains one model row (TransFuser by default) in chunks of ``chunk_samples`` training samples (one
``fit`` epoch per chunk: ``max_steps_per_epoch`` steps of a fresh, seeded data order), copies the
checkpoint at each requested number of samples to ``<out>/checkpoints/<samples>.pt`` with the
training wall-clock minutes spent so far (the epochs' ``epoch_seconds``: training passes, without
validation or checkpoint writing), and evaluates every checkpoint on Town05 Short and Long
(all 32 + 10 routes unless told otherwise) with the leaderboard runner. Writes
``<out>/learning_curve.csv`` and a plot of DS, RC and red lights per km against training minutes
(``docs/images/learning_curve.png`` when asked). Everything resumes: training from ``last.pt``,
evaluations from their results files.
"""

from __future__ import annotations

import csv
import io
import shutil
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from cogtf_bench.atomic_files import write_bytes_atomic, write_text_atomic
from cogtf_bench.configuration import ConfigError
from cogtf_bench.leaderboard.infractions import RED_LIGHT
from cogtf_bench.leaderboard.scoring import completed_routes
from cogtf_bench.training import load_training_config, train
from cogtf_bench.training.checkpoint import load_training_checkpoint

SETS = (("town05_short", "CogTF-Town05Short-v0"), ("town05_long", "CogTF-Town05Long-v0"))
# Per set: DS, RC, red lights per km, routes completed, and creeps per route (how often the
# creep rule, cogtf_bench/control/creep.py, pushed the stuck car on).
SCORE_KEYS = ("ds", "rc", "red_per_km", "completed", "creeps")
COLUMNS = ("samples", "train_minutes", "val_wp") + tuple(
    f"{name.removeprefix('town05_')}_{key}" for name, _ in SETS for key in SCORE_KEYS
)


def train_to_checkpoints(
    agent: str,
    data_root: Path,
    out: Path,
    samples: Sequence[int],
    chunk_samples: int,
    profile: str,
    overrides: dict[str, Any],
    log: Callable[..., None],
    image_init: str | Path | None = None,
) -> list[dict[str, Any]]:
    """Train until every sample count in ``samples`` is reached; one row per checkpoint.

    image_init: the pre-trained image-encoder file the image branch starts from (as the study's
    rows do, training/pretrain.py); None trains it from scratch."""
    base = load_training_config(profile, "model", **overrides)
    steps = max(1, chunk_samples // base.batch_size)
    if any(s % (steps * base.batch_size) for s in samples):
        raise ConfigError(f"every checkpoint's samples must be a multiple of the chunk "
                          f"({steps} steps × batch {base.batch_size} = {steps * base.batch_size})")  # fmt: skip
    rows = []
    run = out / "run"
    for target in sorted(samples):
        epochs = target // (steps * base.batch_size)
        config = replace(base, epochs=epochs, max_steps_per_epoch=steps, scheduler="none")
        path = out / "checkpoints" / f"{target}.pt"
        if not path.is_file():
            result = train(agent, data_root, run, profile=profile, training_config=config,
                           image_init=image_init, log=log)  # fmt: skip
            shutil.copyfile(result.last, path.with_suffix(".tmp"))
            path.with_suffix(".tmp").replace(path)
        history = load_training_checkpoint(path)["history"]
        rows.append({"samples": target, "checkpoint": str(path),
                     "train_minutes": sum(r["epoch_seconds"] for r in history) / 60.0,
                     "val_wp": history[-1].get("val_wp")})  # fmt: skip
    return rows


def evaluate_checkpoints(
    agent: str,
    rows: list[dict[str, Any]],
    out: Path,
    profile: str,
    workers: int,
    routes: dict[str, list[str] | None],
    env_overrides: dict[str, Any] | None,
    log,
) -> None:
    """Evaluate every checkpoint on the two sets; fills the rows' score columns."""
    from cogtf_bench.evaluation.runner import EvaluationTask, evaluate_many
    from cogtf_bench.report.data import summarise

    sets = [(name, env) for name, env in SETS if routes.get(name) != []]  # []: set skipped
    tasks = [EvaluationTask(agent, out / "results" / f"{row['samples']}__{name}.json", env,
                            name, 1, checkpoint=row["checkpoint"], routes=routes.get(name),
                            env_overrides=env_overrides)
             for row in rows for name, env in sets]  # fmt: skip
    evaluate_many(tasks, profile, workers, log)
    for row in rows:
        for name, _ in SETS:
            prefix = name.removeprefix("town05_")
            if (name, dict(SETS)[name]) not in sets:
                row.update({f"{prefix}_{key}": None for key in SCORE_KEYS})
                continue
            summary = summarise(out / "results" / f"{row['samples']}__{name}.json", agent, name)
            row[f"{prefix}_ds"], row[f"{prefix}_rc"] = summary.ds[0], summary.rc[0]
            row[f"{prefix}_red_per_km"] = summary.per_km(RED_LIGHT)
            row[f"{prefix}_completed"] = completed_routes(summary.records)
            row[f"{prefix}_creeps"] = (
                sum(r.get("creeps", 0) for r in summary.records) / summary.runs
            )


def write_curve_csv(path: Path, rows: list[dict[str, Any]]) -> Path:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return write_text_atomic(path, buffer.getvalue())


def plot_curve(path: Path, rows: list[dict[str, Any]], title: str) -> Path:
    """DS and RC (left axis) and red lights per km (right axis) against training minutes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=(7.0, 4.0))
    FigureCanvasAgg(figure)
    axis = figure.add_subplot(1, 1, 1)
    minutes = [r["train_minutes"] for r in rows]
    for key, label, style in (("short_ds", "Town05 Short DS", "o-"), ("short_rc", "Short RC", "o--"),
                              ("long_ds", "Town05 Long DS", "s-"), ("long_rc", "Long RC", "s--")):  # fmt: skip
        if all(r[key] is not None for r in rows):
            axis.plot(minutes, [r[key] for r in rows], style, label=label)
    axis.set_xlabel("training wall-clock minutes (this machine)")
    axis.set_ylabel("score")
    axis.set_ylim(0, 100)
    red = axis.twinx()
    if all(r["short_red_per_km"] is not None for r in rows):
        red.plot(minutes, [r["short_red_per_km"] for r in rows], "x:", color="red",
                 label="red lights / km (Short)")  # fmt: skip
    red.set_ylabel("red lights per km")
    axis.legend(loc="upper left", fontsize=7)
    axis.set_title(title, fontsize=9)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110, bbox_inches="tight")
    return write_bytes_atomic(path, buffer.getvalue())


def run_learning_curve(
    data_root: str | Path,
    out: str | Path,
    samples: Sequence[int],
    chunk_samples: int,
    agent: str = "transfuser",
    profile: str = "quick",
    workers: int = 2,
    routes: dict[str, list[str] | None] | None = None,
    overrides: dict[str, Any] | None = None,
    env_overrides: dict[str, Any] | None = None,
    plot: str | Path | None = None,
    log: Callable[..., None] = print,
    image_init: str | Path | None = None,
) -> list[dict[str, Any]]:
    """Train, checkpoint, evaluate, write the CSV (and the plot); returns the curve's rows.

    routes: per set (``town05_short``, ``town05_long``) the route ids (None: all; an empty list
        skips the set, its columns left empty — for a machine that cannot afford it).
    overrides: TrainingConfig fields over the profile's. env_overrides: EnvConfig overrides
    for the evaluation (tests shorten the episodes with them). image_init: the image encoder's
    pre-trained file (``train_to_checkpoints``).
    """
    out = Path(out)
    (out / "checkpoints").mkdir(parents=True, exist_ok=True)
    rows = train_to_checkpoints(agent, Path(data_root), out, samples, chunk_samples, profile,
                                dict(overrides or {}), log, image_init)  # fmt: skip
    evaluate_checkpoints(agent, rows, out, profile, workers, routes or {}, env_overrides, log)
    write_curve_csv(out / "learning_curve.csv", rows)
    if plot is not None:
        plot_curve(Path(plot), rows, f"{agent} ({profile}) learning curve, {Path(data_root).name}")
    return rows
