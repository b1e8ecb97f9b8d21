"""The on-disk format of collected imitation data (documented in docs/data_format.md).

A dataset root holds one folder per route run and a manifest::

    <root>/manifest.json
    <root>/<Town>/<route_set>__<route_id>__<weather>__s<seed>/
        run.json               what was run, the route record, frame count, a checksum per file
        measurements.json      one record per frame (2 Hz), docs/design.md §6 fields
        rgb/0000.png           front camera (RGB, as observed)
        semantic/0000.png      Cityscapes train ids aligned with rgb (single channel)
        lidar/0000.npz         the BEV histogram as raw counts uint8 (2, 256, 256): obs = counts / 5
        points/0000.npz        raw LiDAR points (optional)

A run folder is written under ``<name>.tmp-<pid>`` and renamed when complete, so a folder with a
plain name is always a complete run; the manifest is rewritten atomically after every run.
:func:`verify_dataset` recomputes every checksum and names each missing, truncated or corrupted
file.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from cogtf_bench.atomic_files import write_json_atomic

FORMAT_VERSION = "cogtf-data/1"
MANIFEST = "manifest.json"
RUN_FILE = "run.json"
MEASUREMENTS_FILE = "measurements.json"
FRAME_FOLDERS = ("rgb", "semantic", "lidar", "points")
TMP_MARKER = ".tmp-"


class DatasetError(ValueError):
    """A dataset folder is missing, incomplete or corrupted; the message names the file."""


@dataclass(frozen=True)
class RunKey:
    """What identifies one route run of a dataset."""

    town: str
    route_set: str
    route_id: str
    weather: str
    seed: int

    @property
    def folder(self) -> str:
        """The run's folder, relative to the dataset root."""
        return f"{self.town}/{self.route_set}__{self.route_id}__{self.weather}__s{self.seed}"


def sha256_of(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def file_entries(run_dir: Path) -> dict[str, dict[str, Any]]:
    """Checksum and size of every file of a run folder (except run.json), keyed by relative path."""
    entries = {}
    for path in sorted(run_dir.rglob("*")):
        if path.is_file() and path.name != RUN_FILE:
            relative = path.relative_to(run_dir).as_posix()
            entries[relative] = {"sha256": sha256_of(path), "bytes": path.stat().st_size}
    return entries


def temporary_run_dir(root: Path, key: RunKey) -> Path:
    """A fresh temporary folder for a run being written (removed first if left over)."""
    final = root / key.folder
    tmp = final.with_name(f"{final.name}{TMP_MARKER}{os.getpid()}")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    for folder in FRAME_FOLDERS:
        (tmp / folder).mkdir()
    return tmp


def finish_run(tmp: Path, root: Path, key: RunKey, run_info: dict[str, Any]) -> Path:
    """Write run.json with checksums into ``tmp`` and rename it to the run's final folder."""
    final = root / key.folder
    payload = {"format": FORMAT_VERSION, "key": asdict(key), **run_info, "files": file_entries(tmp)}
    write_json_atomic(tmp / RUN_FILE, payload)
    if final.exists():
        shutil.rmtree(final)
    os.replace(tmp, final)
    return final


def is_complete(root: Path, key: RunKey) -> bool:
    """Whether a run folder exists with a readable run.json (its checksums: verify_dataset)."""
    run_file = root / key.folder / RUN_FILE
    if not run_file.is_file():
        return False
    try:
        return json.loads(run_file.read_text(encoding="utf-8")).get("format") == FORMAT_VERSION
    except (OSError, json.JSONDecodeError):
        return False


def remove_leftovers(root: Path) -> list[Path]:
    """Delete temporary folders of interrupted runs; returns what was removed."""
    removed = []
    if root.is_dir():
        for path in root.glob(f"*/*{TMP_MARKER}*"):
            if path.is_dir():
                shutil.rmtree(path)
                removed.append(path)
    return removed


def read_run(run_dir: Path) -> dict[str, Any]:
    """run.json of a run folder, with errors that name the file."""
    path = run_dir / RUN_FILE
    try:
        payload = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DatasetError(
            f"{path} is missing: the run is incomplete; rerun `cogtf-bench collect`"
        ) from None
    except (OSError, json.JSONDecodeError) as error:
        raise DatasetError(
            f"{path} is unreadable ({error}); delete the folder and rerun collect"
        ) from None
    if payload.get("format") != FORMAT_VERSION:
        raise DatasetError(f"{path}: format {payload.get('format')!r}, expected {FORMAT_VERSION!r}")
    return payload


def write_manifest(root: Path, profile: str | None = None) -> dict[str, Any]:
    """Rebuild ``manifest.json`` from the complete run folders under ``root`` (atomically)."""
    runs = []
    for run_file in sorted(root.glob(f"*/*/{RUN_FILE}")):
        if TMP_MARKER in run_file.parent.name:
            continue
        run = read_run(run_file.parent)
        runs.append(
            {
                "folder": run_file.parent.relative_to(root).as_posix(),
                **run["key"],
                "frames": run["frames"],
                "status": run.get("status", ""),
                "run_sha256": sha256_of(run_file),
            }
        )
    manifest = {
        "format": FORMAT_VERSION,
        "profile": profile,
        "runs": runs,
        "frames": sum(r["frames"] for r in runs),
        "towns": sorted({r["town"] for r in runs}),
        "weathers": sorted({r["weather"] for r in runs}),
        "seeds": sorted({r["seed"] for r in runs}),
    }
    write_json_atomic(root / MANIFEST, manifest)
    return manifest


def read_manifest(root: Path) -> dict[str, Any]:
    """The dataset's manifest, with errors that name the problem and the fix."""
    path = Path(root) / MANIFEST
    try:
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DatasetError(
            f"{path} does not exist: collect data first (`cogtf-bench collect --out {root}`)"
        ) from None
    except (OSError, json.JSONDecodeError) as error:
        raise DatasetError(
            f"{path} is unreadable ({error}); rebuild it with `cogtf-bench collect --out {root}`"
        ) from None
    if manifest.get("format") != FORMAT_VERSION:
        raise DatasetError(
            f"{path}: format {manifest.get('format')!r}, expected {FORMAT_VERSION!r}"
        )
    return manifest


def verify_dataset(root: Path) -> list[str]:
    """Every problem of a dataset: missing runs, missing/truncated/corrupted files (by name)."""
    root = Path(root)
    problems = []
    manifest = read_manifest(root)
    for entry in manifest["runs"]:
        run_dir = root / entry["folder"]
        try:
            run = read_run(run_dir)
        except DatasetError as error:
            problems.append(str(error))
            continue
        if sha256_of(run_dir / RUN_FILE) != entry["run_sha256"]:
            problems.append(
                f"{run_dir / RUN_FILE}: does not match the manifest (changed after collection)"
            )
        for relative, expected in run["files"].items():
            path = run_dir / relative
            if not path.is_file():
                problems.append(f"{path}: missing")
            elif path.stat().st_size != expected["bytes"]:
                problems.append(
                    f"{path}: truncated or grown ({path.stat().st_size} bytes, expected {expected['bytes']})"
                )
            elif sha256_of(path) != expected["sha256"]:
                problems.append(f"{path}: corrupted (checksum mismatch)")
    return problems
