"""Figures of the HTML report, as base64 PNG data (matplotlib's Agg canvas, no display).

matplotlib arrives with highway-env; when it cannot be imported the report still gets written,
with a note instead of the figures. The object-oriented API (Figure + FigureCanvasAgg) is used
instead of pyplot so that no global backend or figure state is touched.
"""

from __future__ import annotations

import base64
import io
from collections.abc import Sequence

from cogtf_bench.leaderboard.infractions import INFRACTIONS
from cogtf_bench.report.data import LEADERBOARD_SETS, ReportData

# (infraction key, legend label) stacked in the breakdown: the infractions with a legend.
BREAKDOWN = tuple((i.key, i.legend) for i in INFRACTIONS if i.legend is not None)
SET_TITLES = {"town05_short": "Town05 Short", "town05_long": "Town05 Long"}


def matplotlib_available() -> bool:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def _figure(width: float, height: float):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=(width, height), dpi=100, layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def _png_base64(figure) -> str:
    buffer = io.BytesIO()
    # metadata={"Software": None}: no version string, so identical data gives identical bytes.
    figure.savefig(buffer, format="png", metadata={"Software": None})
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def _sets_present(data: ReportData) -> list[str]:
    return [s for s in LEADERBOARD_SETS if any(k[1] == s for k in data.summaries)]


def scores_plot(data: ReportData) -> str | None:
    """DS and RC (mean ± sample std) per agent, one panel per Town05 route set."""
    sets = _sets_present(data)
    if not sets or not data.agents:
        return None
    labels = [a.label for a in data.agents]
    height = 1.2 + 0.42 * len(labels)
    figure = _figure(6.0 * len(sets), height)
    axes = figure.subplots(1, len(sets), squeeze=False, sharey=True)[0]
    positions = list(range(len(labels)))
    bar = 0.38
    for ax, route_set in zip(axes, sets, strict=True):
        for offset, attr, name, colour in (
            (-bar / 2, "ds", "DS", "#1f77b4"),
            (bar / 2, "rc", "RC", "#ff7f0e"),
        ):
            means, stds, ys = [], [], []
            for y, agent in zip(positions, data.agents, strict=True):
                summary = data.get(agent.key, route_set)
                pair = getattr(summary, attr) if summary else None
                if pair is not None:
                    means.append(pair[0])
                    stds.append(pair[1])
                    ys.append(y + offset)
                elif offset < 0:  # once per missing agent: an empty slot would read as DS 0
                    ax.text(1, y, "not evaluated", va="center", fontsize="x-small", color="#888")
            ax.barh(ys, means, height=bar, xerr=stds, color=colour, label=name, capsize=2)
        ax.set_title(SET_TITLES.get(route_set, route_set))
        ax.set_xlim(0, 110)
        ax.set_xlabel("score (mean ± std over routes × repetitions)")
        ax.grid(axis="x", alpha=0.3)
    axes[0].set_yticks(positions, labels, fontsize="small")
    axes[0].invert_yaxis()  # paper order top to bottom
    # One legend above the panels: inside a panel it would cover the bottom rows' bars.
    figure.legend(*axes[0].get_legend_handles_labels(), loc="outside upper center", ncols=2)
    return _png_base64(figure)


def infractions_plot(data: ReportData) -> str | None:
    """Stacked infractions per km per agent (total count / total km), per Town05 route set."""
    sets = _sets_present(data)
    if not sets or not data.agents:
        return None
    labels = [a.label for a in data.agents]
    figure = _figure(6.0 * len(sets), 1.6 + 0.42 * len(labels))
    axes = figure.subplots(1, len(sets), squeeze=False, sharey=True)[0]
    colours = ("#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")
    for ax, route_set in zip(axes, sets, strict=True):
        left = [0.0] * len(labels)
        for (key, name), colour in zip(BREAKDOWN, colours, strict=True):
            values = []
            for agent in data.agents:
                summary = data.get(agent.key, route_set)
                values.append((summary.per_km(key) or 0.0) if summary else 0.0)
            ax.barh(range(len(labels)), values, left=left, color=colour, label=name)
            left = [a + b for a, b in zip(left, values, strict=True)]
        for y, agent in enumerate(data.agents):
            if data.get(agent.key, route_set) is None:  # else it would read as "no infractions"
                ax.text(0, y, " not evaluated", va="center", fontsize="x-small", color="#888")
        ax.set_title(SET_TITLES.get(route_set, route_set))
        ax.set_xlabel("infractions per km driven")
        ax.grid(axis="x", alpha=0.3)
    axes[0].set_yticks(range(len(labels)), labels, fontsize="small")
    axes[0].invert_yaxis()
    figure.legend(
        *axes[0].get_legend_handles_labels(), loc="outside upper center", ncols=len(BREAKDOWN)
    )
    return _png_base64(figure)


def all_plots(data: ReportData) -> dict[str, str | None]:
    """{"scores": png_b64 | None, "infractions": ...}; empty when matplotlib is missing."""
    if not matplotlib_available():
        return {}
    return {"scores": scores_plot(data), "infractions": infractions_plot(data)}


def heat_colour(value: float, low: float = 0.0, high: float = 100.0) -> str:
    """Red (low DS) → yellow → green (high DS) as a CSS hsl() colour, for the heat-map table."""
    t = 0.0 if high <= low else min(max((value - low) / (high - low), 0.0), 1.0)
    return f"hsl({120 * t:.0f}, 70%, {78 - 10 * abs(t - 0.5):.0f}%)"


def route_ids(data: ReportData, route_set: str) -> Sequence[str]:
    from cogtf_bench.report.data import natural_key

    ids = {
        str(r["route_id"])
        for (_, s), summary in data.summaries.items()
        if s == route_set
        for r in summary.records
    }
    return sorted(ids, key=natural_key)
