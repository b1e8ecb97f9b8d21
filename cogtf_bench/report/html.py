"""The self-contained HTML report: inline CSS, figures as base64 PNG, no external requests.

Videos are the one thing not copied in by default (an MP4 per route would make the page
hundreds of MB): they are referenced by a *relative* path from the page to the results folder,
which a browser opens from disk; ``embed_videos`` inlines them as data URIs instead.
"""

from __future__ import annotations

import base64
import os
from collections.abc import Sequence
from html import escape
from pathlib import Path
from urllib.parse import quote

from cogtf_bench.report import tables
from cogtf_bench.report.comparisons import Comparisons, build_comparisons
from cogtf_bench.report.data import ReportData
from cogtf_bench.report.paper import PAPER_AUX
from cogtf_bench.report.plots import SET_TITLES, heat_colour, route_ids

CSS = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 2em auto;
       max-width: 1400px; padding: 0 1em; color: #222; }
h1 { margin-bottom: 0.2em; } .meta { color: #666; margin-top: 0; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.6em; text-align: center; white-space: nowrap; }
th { background: #f3f3f3; } td.label { text-align: left; }
tr.privileged td { color: #666; font-style: italic; }
.note { color: #555; font-size: 0.9em; max-width: 70em; }
.heat td { padding: 0.2em 0.35em; font-size: 0.8em; min-width: 2.4em; }
img { max-width: 100%; } video { max-width: 360px; }
.videos td { vertical-align: top; }
"""


def _table(header: Sequence[str], body: Sequence[Sequence[str]], cls: str = "") -> str:
    """A table from already-escaped HTML cells; the first column is a left-aligned label."""
    head = "".join(f"<th>{h}</th>" for h in header)
    rows = []
    for row in body:
        cells = [f'<td class="label">{row[0]}</td>'] + [f"<td>{c}</td>" for c in row[1:]]
        rows.append("<tr>" + "".join(cells) + "</tr>")
    attr = f' class="{cls}"' if cls else ""
    return f"<table{attr}><thead><tr>{head}</tr></thead><tbody>{''.join(rows)}</tbody></table>"


def _cell(cell: tables.Cell) -> str:
    text = escape(cell.text)
    if cell.mark == tables.BEST:
        return f"<b>{text}</b>"
    if cell.mark == tables.SECOND:
        return f"<u>{text}</u>"
    return text


def _leaderboard(rows: Sequence[tables.Row]) -> str:
    head = "".join(f"<th>{escape(h)}</th>" for h in ["Agent"] + [c.header for c in tables.COLUMNS])
    body = []
    for row in rows:
        cls = ' class="privileged"' if row.agent.privileged else ""
        cells = [f'<td class="label">{escape(row.agent.label)}</td>']
        cells += [f"<td>{_cell(row.cells[c.id])}</td>" for c in tables.COLUMNS]
        body.append(f"<tr{cls}>{''.join(cells)}</tr>")
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def _heat_map(data: ReportData, route_set: str) -> str:
    """Agents × routes, DS averaged over repetitions, cells coloured red (0) → green (100)."""
    routes = route_ids(data, route_set)
    header = "".join(f"<th>{escape(h)}</th>" for h in ["Agent", *routes])
    rows = []
    for agent in data.agents:
        summary = data.get(agent.key, route_set)
        if summary is None:
            continue
        per_route = summary.route_ds()
        cells = [f'<td class="label">{escape(agent.label)}</td>']
        for route in routes:
            if route in per_route:
                value = per_route[route]
                cells.append(f'<td style="background:{heat_colour(value)}">{value:.0f}</td>')
            else:
                cells.append(f"<td>{tables.DASH}</td>")
        rows.append("<tr>" + "".join(cells) + "</tr>")
    body = "".join(rows)
    return f'<table class="heat"><thead><tr>{header}</tr></thead><tbody>{body}</tbody></table>'


def _video_src(path: Path, out_dir: Path, embed: bool) -> str:
    if embed:
        return "data:video/mp4;base64," + base64.b64encode(path.read_bytes()).decode("ascii")
    relative = Path(os.path.relpath(path.resolve(), out_dir.resolve())).as_posix()
    return quote(relative)


def _videos(data: ReportData, out_dir: Path, embed: bool) -> str:
    labels = {a.key: a.label for a in data.agents}
    body = []
    for video in data.videos:
        src = _video_src(video.path, out_dir, embed)
        link = "" if embed else f'<br><a href="{src}">{escape(video.path.name)}</a>'
        body.append(
            [
                escape(labels.get(video.agent_key, video.agent_key)),
                escape(video.route_set),
                escape(video.route_id),
                f'<video controls preload="none" src="{src}"></video>{link}',
            ]
        )
    return _table(["Agent", "Route set", "Route", "Video"], body, "videos")


def _plain_rows(body: Sequence[Sequence[str]]) -> list[list[str]]:
    return [[escape(c) for c in row] for row in body]


def render_html(
    data: ReportData,
    rows: Sequence[tables.Row],
    plots: dict[str, str | None],
    out_dir: Path,
    title: str,
    machine: str,
    date: str,
    embed_videos: bool = False,
    comparisons: Comparisons | None = None,
) -> str:
    """The whole page as one string."""
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>{escape(title)}</title><style>{CSS}</style></head><body>",
        f"<h1>{escape(title)}</h1>",
        f'<p class="meta">{escape(date)} · {escape(machine)} · results: '
        f"{escape(str(data.results_dir))}</p>",
        "<h2>Leaderboard</h2>",
        _leaderboard(rows),
        f'<p class="note">{escape(tables.footnote("bold", "underlined"))}</p>',
    ]
    comparisons = build_comparisons(data) if comparisons is None else comparisons
    parts += [f'<p class="note">{escape(line)}</p>' for line in tables.design_lines(comparisons)]
    deltas = tables.delta_rows(rows, comparisons)
    if deltas:
        parts.append("<h2>Paired differences vs TransFuser</h2>")
        parts.append(_table([escape(h) for h in tables.delta_header(comparisons)],
                            _plain_rows(deltas)))  # fmt: skip
        parts.append(f'<p class="note">{escape(tables.delta_note(comparisons))}</p>')
    if data.notes:
        items = "".join(f"<li>{escape(n)}</li>" for n in data.notes)
        parts.append(f'<ul class="note">{items}</ul>')

    parts.append("<h2>Driving score and route completion</h2>")
    if not plots:
        parts.append('<p class="note">Figures need matplotlib (pip install matplotlib).</p>')
    for key, alt in (("scores", "DS and RC per agent"), ("infractions", "infractions per km")):
        if plots.get(key):
            if key == "infractions":
                parts.append("<h2>Infractions per km</h2>")
            parts.append(f'<img alt="{alt}" src="data:image/png;base64,{plots[key]}">')

    if data.route_sets:
        parts.append("<h2>Driving score per route</h2>")
        parts.append('<p class="note">Mean DS over repetitions; red 0 → green 100.</p>')
        for route_set in data.route_sets:
            parts.append(f"<h3>{escape(SET_TITLES.get(route_set, route_set))}</h3>")
            parts.append(_heat_map(data, route_set))

    transfer = tables.transfer_rows(data)
    if transfer:
        parts.append("<h2>Transfer route sets</h2>")
        parts.append(_table(tables.TRANSFER_HEADER, _plain_rows([t.cells() for t in transfer])))
        parts.append(
            '<p class="note">Red lights: n/a (the paper\'s column is a Town05 Short figure).</p>'
        )

    aux = tables.aux_table(data)
    if aux:
        parts.append("<h2>Auxiliary networks</h2>")
        parts.append(_table(tables.AUX_HEADER, _plain_rows(aux)))
        refs = [PAPER_AUX[k] for k in ("ss", "tl") if k in data.aux]
        if refs:
            parts.append(f'<p class="note">Paper: {escape("; ".join(refs))}.</p>')
        per_class = data.aux.get("ss", {}).get("per_class_iou") or {}
        if per_class:
            body = [
                [name, "–" if v is None else f"{100 * float(v):.1f}"]
                for name, v in per_class.items()
            ]
            parts.append(_table(["Class", "IoU"], _plain_rows(body)))

    parts.append("<h2>The paper's Table 1 (CARLA), for comparison</h2>")
    parts.append(_table(tables.PAPER_HEADER, _plain_rows(tables.paper_table())))

    if data.videos:
        parts.append("<h2>Videos</h2>")
        parts.append(_videos(data, out_dir, embed_videos))
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"
