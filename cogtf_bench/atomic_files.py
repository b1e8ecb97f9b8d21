"""Writing files so that a reader never sees a half-written one: write a temporary name, rename."""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any


def write_bytes_atomic(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` via ``<path>.tmp-<pid>`` and an atomic rename."""
    return write_stream_atomic(path, lambda handle: handle.write(data))


def write_stream_atomic(path: str | os.PathLike, write: Callable[[IO[bytes]], object]) -> Path:
    """``write(handle)`` into ``<path>.tmp-<pid>``, then an atomic rename: for payloads too big
    to hold a second time in memory as bytes (a decoded dataset of tens of GiB)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.name}.tmp-{os.getpid()}")
    try:
        with open(tmp, "wb") as handle:
            write(handle)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:  # an interrupt or a full disk: leave no temporary file behind
        tmp.unlink(missing_ok=True)
        raise
    return path


def write_text_atomic(path: str | os.PathLike, text: str) -> Path:
    """Write UTF-8 ``text`` atomically (LF line endings, as given)."""
    return write_bytes_atomic(path, text.encode("utf-8"))


def write_json_atomic(path: str | os.PathLike, payload: Any, indent: int | None = 2) -> Path:
    """Write ``payload`` as JSON atomically, keys in insertion order, trailing newline."""
    return write_text_atomic(path, json.dumps(payload, indent=indent) + "\n")
