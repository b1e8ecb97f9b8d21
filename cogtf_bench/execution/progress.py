"""Progress lines' shared pieces: durations and the ETA of a stage (``eta 3m10s``)."""

from __future__ import annotations

import math


def duration(seconds: float) -> str:
    """``42s``, ``3m10s`` or ``2h05m`` (wall seconds, rounded down)."""
    if not math.isfinite(seconds):
        return "?"
    seconds = int(max(seconds, 0))
    if seconds < 60:
        return f"{seconds}s"
    if seconds < 3600:
        return f"{seconds // 60}m{seconds % 60:02d}s"
    return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m"


def eta(done: int, total: int, elapsed: float) -> str:
    """``eta 3m10s`` for ``total`` items of which ``done`` took ``elapsed`` seconds (their mean
    rate carried forward); ``eta ?`` before the first item."""
    if done <= 0:
        return "eta ?"
    return f"eta {duration(elapsed / done * max(total - done, 0))}"
