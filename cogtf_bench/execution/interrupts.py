"""Interrupts that end a run: SIGINT (Ctrl-C) and SIGTERM stop every worker and exit non-zero.

The command line (cogtf_bench/cli.py) runs each command inside :func:`interrupts_raise`: both
signals raise :class:`Interrupted` in the main thread, wherever it is waiting. Workers ignore
SIGINT (:func:`ignore_in_worker`): a terminal's Ctrl-C reaches the whole process group, and only the
parent decides how the run ends — it terminates its workers (executor ``close()`` after an
unfinished map), removes what they left half-written, and names what it kept
(:func:`keep_on_interrupt`). The exit status is 128 + the signal number (130 for SIGINT, 143 for
SIGTERM), as a shell reports a process killed by that signal.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Callable, Iterator

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """Raised by SIGINT or SIGTERM inside :func:`interrupts_raise`; ``kept`` says what remains."""

    def __init__(self, signum: int = signal.SIGINT, kept: str = "") -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)
        self.kept = kept

    @property
    def exit_code(self) -> int:
        return 128 + self.signum

    @property
    def signal_name(self) -> str:
        return signal.Signals(self.signum).name


_STOPPING = False
_RECEIVED: int | None = None  # the signal that started the stop


def _raise(signum: int, frame) -> None:
    global _STOPPING, _RECEIVED
    if _STOPPING:  # a second Ctrl-C while the first one's cleanup runs must not break it
        return
    _STOPPING, _RECEIVED = True, signum
    raise Interrupted(signum)


def _as_interrupted(error: KeyboardInterrupt) -> Interrupted:
    # Library code (Ray's waits, for one) may re-raise a plain KeyboardInterrupt in place of ours:
    # the signal received still decides the exit status.
    if isinstance(error, Interrupted):
        return error
    return Interrupted(_RECEIVED or signal.SIGINT)


@contextlib.contextmanager
def interrupts_raise() -> Iterator[None]:
    """While inside, SIGINT and SIGTERM raise :class:`Interrupted` (main thread only)."""
    global _STOPPING, _RECEIVED
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _raise) for s in SIGNALS}
    _STOPPING, _RECEIVED = False, None
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        _STOPPING = False


def ignore_in_worker() -> None:
    """For worker processes: ignore SIGINT (the parent ends the run), die on SIGTERM."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


@contextlib.contextmanager
def keep_on_interrupt(kept: Callable[[], str]) -> Iterator[None]:
    """On an interrupt inside, attach ``kept()`` (what the stage kept) unless an inner stage
    already did, and re-raise as :class:`Interrupted`."""
    try:
        yield
    except KeyboardInterrupt as error:
        interrupted = _as_interrupted(error)
        if not interrupted.kept:
            interrupted.kept = kept()
        if interrupted is error:
            raise
        raise interrupted from None


def interrupted_line(error: KeyboardInterrupt) -> tuple[str, int]:
    """The one line the command line prints for an interrupt, and the exit status."""
    error = _as_interrupted(error)
    kept = error.kept or "nothing half-written"
    return f"interrupted by {error.signal_name}: {kept}; rerun the same command to resume", (
        error.exit_code
    )
