"""The leaderboard report (`cogtf-bench report`): a folder of results files → Markdown, CSV,
LaTeX and a self-contained HTML page. Input and output conventions: docs/report_format.md."""

from cogtf_bench.report.build import build_report, format_console_table, report_command
from cogtf_bench.report.data import ReportData, ReportError, load_report_data

__all__ = [
    "ReportData",
    "ReportError",
    "build_report",
    "format_console_table",
    "load_report_data",
    "report_command",
]
