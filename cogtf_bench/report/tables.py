"""The leaderboard table (the paper's Table 1 columns), its best/second marks and its formats.

Columns: Town05 Short DS / RC, Town05 Long DS / RC (mean ± sample std over routes ×
repetitions), the average red-light violations per route run on Town05 Short with the count per
km in brackets, and the mean inference time in ms (+Δ vs TransFuser) [FPS].

Marks (report/comparisons.py): a cell is ranked only when its row's paired 95 % bootstrap CI
against TransFuser lies wholly on the better side of 0 in that column; among those, per column,
the best paired Δ *as printed* is bold and the next distinct one underlined (dense ranking, ties
share the mark). TransFuser itself, privileged drivers, rows the CI does not separate and the
inference column (timings are not resampled) are never marked. Below the leaderboard, the table
of paired differences (Δ vs TransFuser with the CI) and one design line per route set.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from cogtf_bench.leaderboard.infractions import RED_LIGHT
from cogtf_bench.report.comparisons import Comparisons, build_comparisons
from cogtf_bench.report.data import (
    BASELINE_KEY,
    LONG,
    SHORT,
    AgentInfo,
    ReportData,
    Summary,
)
from cogtf_bench.report.paper import PAPER_ROWS, PaperRow
from cogtf_bench.report.significance import BOOTSTRAP_SEED, MIN_ROUTES

DASH = "–"  # not evaluated
NOT_APPLICABLE = "n/a"
BEST, SECOND = "best", "second"


@dataclass(frozen=True)
class Column:
    """A leaderboard column: how to read its number from the data and how to show it."""

    id: str
    header: str
    higher_is_better: bool
    decimals: int


COLUMNS = (
    Column("short_ds", "Town05 Short DS", True, 2),
    Column("short_rc", "Town05 Short RC", True, 2),
    Column("long_ds", "Town05 Long DS", True, 2),
    Column("long_rc", "Town05 Long RC", True, 2),
    Column("red_lights", "Red lights, Town05 Short (per km)", False, 2),
    Column("inference", "Inference ms (+Δ vs TransFuser) [FPS]", False, 1),
)


@dataclass
class Cell:
    text: str  # plain text as shown, e.g. "54.52 ± 3.10"
    value: float | None = None  # the ranked number (None: not evaluated, never marked)
    mark: str | None = None  # BEST, SECOND or None


@dataclass
class Row:
    agent: AgentInfo
    cells: dict[str, Cell]
    numbers: dict[str, float | None] = field(default_factory=dict)  # for the CSV


def _mean_std(pair: tuple[float, float] | None, decimals: int) -> tuple[str, float | None]:
    if pair is None:
        return DASH, None
    mean, std = pair
    return f"{mean:.{decimals}f} ± {std:.{decimals}f}", round(mean, decimals)


def _inference_text(ms: float | None, baseline: float | None, is_baseline: bool) -> str:
    if ms is None:
        return DASH
    text = f"{ms:.1f}"
    if baseline is not None and not is_baseline:
        text += f" ({ms - baseline:+.1f})"
    if ms > 0:
        text += f" [{1000.0 / ms:.1f}]"
    return text


def _per_encounter_text(short: Summary) -> str:
    """ " [v/enc]": red lights run per red-light encounter, when the records count encounters."""
    rate = short.red_lights_per_encounter()
    return "" if rate is None else f" [{rate:.2f}/enc]"


def leaderboard_rows(data: ReportData, comparisons: Comparisons | None = None) -> list[Row]:
    """One row per agent (paper order), cells marked by :func:`mark_separated` (the
    comparisons are built from ``data`` unless given)."""
    comparisons = build_comparisons(data) if comparisons is None else comparisons
    baseline_ms = data.inference_ms(BASELINE_KEY)
    rows = []
    for agent in data.agents:
        short, long = data.get(agent.key, SHORT), data.get(agent.key, LONG)
        cells: dict[str, Cell] = {}
        numbers: dict[str, float | None] = {}
        for prefix, summary in (("short", short), ("long", long)):
            for name, pair in (
                ("ds", summary.ds if summary else None),
                ("rc", summary.rc if summary else None),
            ):
                text, value = _mean_std(pair, 2)
                cells[f"{prefix}_{name}"] = Cell(text, value)
                numbers[f"{prefix}_{name}_mean"] = pair[0] if pair else None
                numbers[f"{prefix}_{name}_std"] = pair[1] if pair else None
            numbers[f"{prefix}_runs"] = float(summary.runs) if summary else None
        red = short.per_route(RED_LIGHT) if short else None
        red_km = short.per_km(RED_LIGHT) if short else None
        cells["red_lights"] = (
            Cell(f"{red:.2f} ({red_km:.3f}){_per_encounter_text(short)}", round(red, 2))
            if red is not None
            else Cell(DASH)
        )
        numbers["red_lights_mean"] = red
        numbers["red_lights_per_km"] = red_km
        numbers["red_lights_per_encounter"] = short.red_lights_per_encounter() if short else None
        ms = data.inference_ms(agent.key)
        is_baseline = agent.key == BASELINE_KEY
        cells["inference"] = Cell(
            _inference_text(ms, baseline_ms, is_baseline), round(ms, 1) if ms is not None else None
        )
        numbers["inference_ms"] = ms
        numbers["inference_delta_ms"] = (
            ms - baseline_ms if ms is not None and baseline_ms is not None else None
        )
        numbers["fps"] = 1000.0 / ms if ms else None
        _delta_numbers(numbers, agent.key, comparisons)
        rows.append(Row(agent, cells, numbers))
    mark_separated(rows, comparisons)
    return rows


def _delta_numbers(numbers: dict[str, float | None], key: str, comparisons: Comparisons) -> None:
    """The CSV's Δ columns of one row: ``<column>_delta``, ``_delta_low``, ``_delta_high``."""
    for column_id in DELTA_COLUMNS:
        comparison = comparisons.get(key, column_id)
        e = comparison.estimate if comparison is not None else None
        numbers[f"{column_id}_delta"] = e.estimate if e is not None else None
        numbers[f"{column_id}_delta_low"] = e.low if e is not None else None
        numbers[f"{column_id}_delta_high"] = e.high if e is not None else None


def mark_separated(
    rows: Sequence[Row], comparisons: Comparisons, columns: Sequence[Column] = COLUMNS
) -> None:
    """Per column, best (bold) and second (underlined) among the non-privileged rows whose
    paired CI against TransFuser lies wholly on the better side of 0, ranked by the paired Δ
    as printed in the table of differences (dense ranking: equal Δs share a mark; the Δ, not
    the cell, because with several training seeds the cell shows seed 0 and the Δ all of
    them); every other cell, and every column without comparisons, unmarked."""
    for column in columns:
        eligible: list[tuple[Cell, float]] = []
        for row in rows:
            cell = row.cells[column.id]
            cell.mark = None
            comparison = comparisons.get(row.agent.key, column.id)
            if (not row.agent.privileged and cell.value is not None and comparison is not None
                    and comparison.better):  # fmt: skip
                eligible.append(
                    (cell, round(comparison.estimate.estimate, delta_decimals(column.id)))
                )
        distinct = sorted({delta for _, delta in eligible}, reverse=column.higher_is_better)
        for mark, value in zip((BEST, SECOND), distinct, strict=False):
            for cell, delta in eligible:
                if delta == value:
                    cell.mark = mark


def delta_decimals(column_id: str) -> int:
    """Decimals of a Δ as printed: red-light rates 3, DS and RC 2."""
    return 3 if column_id == "red_lights" else 2


def footnote(bold: str = "**bold**", underline: str = "<u>underlined</u>") -> str:
    """The table's footnote; ``bold``/``underline`` are the words in the output's own markup."""
    return (
        f"Mean ± sample std over routes × repetitions. {bold.capitalize()} (best) and "
        f"{underline} (second) mark only cells whose row the paired 95 % bootstrap CI separates "
        "from TransFuser on the better side (table of paired differences below); unmarked: "
        "not separated, TransFuser itself, the inference column, and the privileged drivers "
        "(the expert, pure pursuit), shown for reference only. Red lights: average violations "
        "per route run on Town05 Short, violations per km driven in brackets. Inference: mean "
        "agent step time over the Town05 route runs, the difference to TransFuser in "
        f"parentheses, frames per second in brackets. {DASH}: not evaluated."
    )


# Columns with a paired Δ vs TransFuser (report/comparisons.py COLUMN_METRICS), in table order.
DELTA_COLUMNS = ("short_ds", "short_rc", "long_ds", "long_rc", "red_lights")


def delta_header(comparisons: Comparisons) -> list[str]:
    unit = comparisons.red_light_unit
    return ["Agent", "Δ Town05 Short DS", "Δ Town05 Short RC", "Δ Town05 Long DS",
            "Δ Town05 Long RC", f"Δ red lights {unit}, Town05 Short"]  # fmt: skip


def delta_rows(rows: Sequence[Row], comparisons: Comparisons) -> list[list[str]]:
    """[label, "Δ [low, high]" per DELTA_COLUMNS] for rows with any comparison."""
    body = []
    for row in rows:
        found = [comparisons.get(row.agent.key, c) for c in DELTA_COLUMNS]
        if not any(found):
            continue
        cells = [row.agent.label]
        for column_id, comparison in zip(DELTA_COLUMNS, found, strict=True):
            text = (
                DASH if comparison is None else comparison.estimate.text(delta_decimals(column_id))
            )
            cells.append(text)
        body.append(cells)
    return body


def design_lines(comparisons: Comparisons) -> list[str]:
    """One line per Town05 set, printed under the leaderboard: the paired design (routes,
    repetitions, training seeds) and its minimum detectable Δ DS."""
    return [line.text() for line in comparisons.designs]


def delta_note(comparisons: Comparisons) -> str:
    """What the table of paired differences holds."""
    return (
        "Δ = row − TransFuser, paired by training seed × route × repetition, with its 95 % "
        "bootstrap CI in brackets (routes resampled, and training seeds where there are "
        f"several; expanded percentile interval, seed {BOOTSTRAP_SEED}). Red lights: violations "
        f"{comparisons.red_light_unit} (ratio of totals). n/a: fewer than {MIN_ROUTES} paired "
        "routes, too few for a 95 % bootstrap interval."
    )


# --------------------------------------------------------------------------------------------
# Formats
# --------------------------------------------------------------------------------------------


def md_escape(text: str) -> str:
    return text.replace("|", "\\|")


def _md_cell(cell: Cell) -> str:
    text = md_escape(cell.text)
    if cell.mark == BEST:
        return f"**{text}**"
    if cell.mark == SECOND:
        return f"<u>{text}</u>"
    return text


def md_table(header: Sequence[str], body: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(md_escape(h) for h in header) + " |"]
    lines.append("|" + "|".join("---" for _ in header) + "|")
    lines += ["| " + " | ".join(row) + " |" for row in body]
    return "\n".join(lines)


def leaderboard_markdown(rows: Sequence[Row]) -> str:
    header = ["Agent"] + [c.header for c in COLUMNS]
    body = [[md_escape(r.agent.label)] + [_md_cell(r.cells[c.id]) for c in COLUMNS] for r in rows]
    return md_table(header, body)


CSV_FIELDS = (
    "agent_key",
    "agent",
    "privileged",
    "short_ds_mean",
    "short_ds_std",
    "short_rc_mean",
    "short_rc_std",
    "short_runs",
    "long_ds_mean",
    "long_ds_std",
    "long_rc_mean",
    "long_rc_std",
    "long_runs",
    "red_lights_mean",
    "red_lights_per_km",
    "red_lights_per_encounter",
    "inference_ms",
    "inference_delta_ms",
    "fps",
    *(f"{c}_delta{end}" for c in DELTA_COLUMNS for end in ("", "_low", "_high")),
)


def _csv_number(value: float | None) -> str:
    # repr-precision floats, so a reader recomputing from the records can compare exactly.
    if value is None:
        return ""
    return str(int(value)) if float(value).is_integer() and abs(value) < 1e15 else repr(value)


def leaderboard_csv(rows: Sequence[Row]) -> str:
    """Plain numbers, one row per agent; empty cells where not evaluated."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_FIELDS)
    for row in rows:
        fixed = [row.agent.key, row.agent.label, "1" if row.agent.privileged else "0"]
        writer.writerow(fixed + [_csv_number(row.numbers.get(f)) for f in CSV_FIELDS[3:]])
    return buffer.getvalue()


_LATEX_SPECIAL = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
}


def latex_escape(text: str) -> str:
    """Escape LaTeX specials; ±, Δ, ×, α and − become math, – an en dash (ASCII-safe output)."""
    out = "".join(_LATEX_SPECIAL.get(ch, ch) for ch in text)
    return (
        out.replace("±", r"$\pm$")
        .replace("Δ", r"$\Delta$")
        .replace("–", "--")
        .replace("×", r"$\times$")
        .replace("α", r"$\alpha$")
        .replace("−", r"$-$")
    )


def _latex_cell(cell: Cell) -> str:
    text = latex_escape(cell.text)
    if cell.mark == BEST:
        return rf"\textbf{{{text}}}"
    if cell.mark == SECOND:
        return rf"\underline{{{text}}}"
    return text


def latex_tabular(
    header: Sequence[str], body: Sequence[Sequence[str]], caption: str, label: str
) -> str:
    lines = [
        r"\begin{table}[t]",
        r"\centering",
        r"\small",
        rf"\caption{{{caption}}}",
        rf"\label{{{label}}}",
        r"\begin{tabular}{l" + "c" * (len(header) - 1) + "}",
        r"\toprule",
        " & ".join(header) + r" \\",
        r"\midrule",
    ]
    lines += [" & ".join(row) + r" \\" for row in body]
    lines += [r"\bottomrule", r"\end{tabular}", r"\end{table}"]
    return "\n".join(lines)


def leaderboard_latex(rows: Sequence[Row], caption: str) -> str:
    header = ["Agent"] + [latex_escape(c.header) for c in COLUMNS]
    body = [
        [latex_escape(r.agent.label)] + [_latex_cell(r.cells[c.id]) for c in COLUMNS] for r in rows
    ]
    return latex_tabular(header, body, latex_escape(caption), "tab:cogtf-bench-leaderboard")


# --------------------------------------------------------------------------------------------
# The paper's Table 1, the transfer table, the auxiliary networks
# --------------------------------------------------------------------------------------------

PAPER_HEADER = (
    "Method (paper, CARLA)",
    "Town05 Short DS",
    "Town05 Short RC",
    "Town05 Long DS",
    "Town05 Long RC",
    "Red lights (per km)",
    "Inference ms [FPS]",
)


def paper_table(rows: Sequence[PaperRow] = PAPER_ROWS) -> list[list[str]]:
    """The paper's Table 1 as text cells (– where the paper has no number)."""

    def number(value: float | None) -> str:
        return DASH if value is None else f"{value:.2f}"

    return [
        [
            r.label,
            number(r.short_ds),
            number(r.short_rc),
            number(r.long_ds),
            number(r.long_rc),
            r.red_lights or DASH,
            r.inference or DASH,
        ]
        for r in rows
    ]


TRANSFER_HEADER = ("Agent", "Route set", "DS", "RC", "Collisions per km", "Red lights")


@dataclass(frozen=True)
class TransferRow:
    agent: AgentInfo
    summary: Summary

    def cells(self) -> list[str]:
        ds, _ = _mean_std(self.summary.ds, 2)
        rc, _ = _mean_std(self.summary.rc, 2)
        coll = self.summary.collisions_per_km
        return [
            self.agent.label,
            self.summary.route_set,
            ds,
            rc,
            DASH if coll is None else f"{coll:.3f}",
            NOT_APPLICABLE,  # the paper's red-light column is a Town05 Short figure
        ]


def transfer_rows(data: ReportData) -> list[TransferRow]:
    """(agent, route set) pairs on route sets other than Town05 Short/Long."""
    return [
        TransferRow(agent, summary)
        for route_set in data.transfer_sets
        for agent in data.agents
        if (summary := data.get(agent.key, route_set)) is not None
    ]


def aux_table(data: ReportData) -> list[list[str]]:
    """[network, metric, value, FPS] for the auxiliary-metrics files present."""
    rows = []
    if "ss" in data.aux:
        ss = data.aux["ss"]
        fps = ss.get("fps")
        rows.append(
            [
                "Semantic segmentation (SS)",
                "mIoU",
                f"{100 * ss['miou']:.1f}",
                DASH if fps is None else f"{fps:.1f}",
            ]
        )
    if "tl" in data.aux:
        tl = data.aux["tl"]
        fps = tl.get("fps")
        rows.append(
            [
                "Traffic-light detector (TL)",
                "mAP@0.5",
                f"{tl['map50']:.3f}",
                DASH if fps is None else f"{fps:.1f}",
            ]
        )
        if tl.get("state_accuracy") is not None:
            rows.append(
                [
                    "Traffic-light detector (TL)",
                    f"state accuracy, head in view ≤ 30 m ({tl['state_frames']} frames)",
                    f"{100 * tl['state_accuracy']:.1f}",
                    DASH,
                ]
            )
    rows += _tl_head_rows(data)
    return rows


def _tl_head_rows(data: ReportData) -> list[list[str]]:
    """One row per model row with a TL head: its stop/proceed validation accuracy (%), the mean
    over its training seeds."""
    rows = []
    for row, entry in data.aux.get("tl_head", {}).get("rows", {}).items():
        label = next((a.label for a in data.agents if a.key == row), row)
        seeds = list(entry["seeds"].values())
        count = f"{len(seeds)} seed{'s' if len(seeds) > 1 else ''}"
        rows.append(
            [
                f"TL head of {label}",
                f"stop/proceed accuracy ({entry.get('frames', DASH)} val frames, {count})",
                f"{100 * sum(seeds) / len(seeds):.1f}",
                DASH,
            ]
        )
    return rows


AUX_HEADER = ("Network", "Metric", "Value", "FPS")


def text_table(header: Sequence[str], body: Sequence[Sequence[str]]) -> str:
    """Space-aligned plain-text table, one line per row (for the console)."""
    widths = [max(len(str(x)) for x in column) for column in zip(header, *body, strict=True)]

    def line(cells: Sequence[str]) -> str:
        return "  ".join(str(c).ljust(w) for c, w in zip(cells, widths, strict=True)).rstrip()

    rule = "  ".join("-" * w for w in widths)
    return "\n".join([line(header), rule] + [line(r) for r in body])


def console_table(rows: Sequence[Row], marker: Callable[[Cell], str] | None = None) -> str:
    """The leaderboard as aligned text; best marked "*", second "+" (no styling on a console)."""

    def default(cell: Cell) -> str:
        return cell.text + {BEST: " *", SECOND: " +"}.get(cell.mark or "", "")

    show = marker or default
    header = ["Agent"] + [c.header for c in COLUMNS]
    body = [[r.agent.label] + [show(r.cells[c.id]) for c in COLUMNS] for r in rows]
    return text_table(header, body)
