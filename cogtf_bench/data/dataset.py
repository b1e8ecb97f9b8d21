"""The torch Dataset over collected route runs (format: cogtf_bench/data/format.py).

One sample per recorded frame that has four future frames in its run. A sample is a dict:

- ``rgb`` (3, H, W) uint8 — the camera image (resized to ``image_size`` if given; models
  normalise it themselves, (x / 255 − mean) / std);
- ``lidar`` (2, S, S) float32 — the BEV histogram (counts / 5; resized for smaller ``lidar_size``);
- ``speed`` (1,) m/s, ``target_point`` (2,) m and ``command`` () int64 — the observation;
- ``waypoints`` (4, 2) float32 — ego positions 0.5, 1.0, 1.5, 2.0 s ahead in the current ego
  frame (the next four 2 Hz frames), metres;
- ``tl_state`` () int64 — 0 stop, 1 proceed (``labels.TL_STATES``; the privileged
  light state at that frame);
- ``semantics`` (H, W) int64 Cityscapes train ids (255 ignore), resized with nearest neighbour;
- ``control`` (3,) float32 — the expert's steer, throttle, brake (for CILRS);
- with ``with_tl_visibility``: ``tl_in_view`` () float32 — 1.0 where the image supports the
  ``tl_state`` label (the governing head is in view, or no light governs the route within
  30 m), 0.0 where a light governs it but none of its heads is in view (the measurement
  ``traffic_light_in_view`` is false; the TL loss mask of ``tl_label_frames: head_in_view``);
- with ``with_tl_boxes``: ``tl_boxes`` (N, 4) float32 x1, y1, x2, y2 in the (resized) image's
  pixels and ``tl_labels`` (N,) int64 indices into ``tl_classes`` — the recorded traffic-light
  boxes whose state is one of the classes (``off`` lights are dropped). N varies per frame, so
  batch such samples with :func:`collate`; and ``tl_view_state`` () int64 — the governing
  light's state where its head is in view within 30 m (``traffic_light_in_view`` true): 0
  stop (red / yellow), 1 proceed (green); -1 on every other frame (and in collections made
  before the flag). The TL detector's per-frame state probe (training/aux_training.py);
- with ``with_tl_view``: ``tl_view`` (3, h, w) uint8 — the recorded TL view (sensors/tl_view.py,
  never resized: its own pixels), and ``tl_boxes`` are then the heads' boxes in its pixels (the
  recorded ``tl_view_boxes``). Needs data collected with the collection profile's ``tl_view``.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch
from torch.utils.data import Dataset, default_collate

from cogtf_bench.atomic_files import write_stream_atomic
from cogtf_bench.data.collection import frame_targets, read_measurements, red_visible
from cogtf_bench.data.format import MANIFEST, DatasetError, read_manifest, read_run
from cogtf_bench.labels import TL_STATES

HORIZON = 4
DECODED_DIR = ".decoded"  # <dataset>/.decoded/<key>.pt: decoded splits (see decoded_dataset)
DECODED_VERSION = 1  # bump when a sample's decoding changes: old files are then not reused


@dataclass(frozen=True)
class _Sample:
    run: int
    frame: int


IDLE_SPEED = 0.1  # m/s: below it at a frame and over its horizon, the frame is idle
# m/s²: a frame whose speed falls by at least this much per second over its waypoint horizon
# (2 s at 2 Hz) decelerates (the expert braking for a light, a queue or a turn).
DECELERATION = 1.0


def _kept_frames(records: list[dict[str, Any]], keep_every: int) -> list[int]:
    """Indices of the frames with a full horizon, keeping one in ``keep_every`` idle ones."""
    kept, idle = [], 0
    for i in range(len(records) - HORIZON):
        if all(r["speed"] < IDLE_SPEED for r in records[i : i + HORIZON + 1]):
            idle += 1
            if (idle - 1) % keep_every:
                continue
        kept.append(i)
    return kept


class DrivingDataset(Dataset):
    """Frames of a collected dataset.

    Args:
        root: the dataset folder (with manifest.json).
        split: ``"train"`` (training towns) or ``"val"`` (Town05).
        image_size: resize rgb/semantic to this square size (None: as recorded, 256).
        lidar_size: resize the BEV to this square size (None: 256).
        with_semantic: load semantic labels (only auxiliary SS heads need them).
        with_lidar: load the BEV (image-only networks skip it: it is a third of the load time).
        with_tl_boxes: add ``tl_boxes`` / ``tl_labels`` (the TL detector's targets).
        tl_classes: detector class names, matched against the recorded light states.
        with_tl_visibility: add ``tl_in_view`` (needs data collected with the measurement
            ``traffic_light_in_view``; older collections are refused with how to fix it).
        with_tl_view: add ``tl_view`` and take ``tl_boxes`` in its pixels (needs data collected
            with the TL view; others are refused with how to fix it).
        idle_keep_every: of the idle frames (speed below ``IDLE_SPEED`` at the frame and at its
            ``HORIZON`` future frames: all-zero waypoints), keep one in this many per run
            (1: every frame).
    """

    def __init__(
        self,
        root: str | Path,
        split: str = "train",
        image_size: int | None = None,
        lidar_size: int | None = None,
        with_semantic: bool = True,
        with_lidar: bool = True,
        with_tl_boxes: bool = False,
        tl_classes: tuple[str, ...] = ("red", "yellow", "green"),
        idle_keep_every: int = 1,
        with_tl_visibility: bool = False,
        with_tl_view: bool = False,
    ) -> None:
        if idle_keep_every < 1:
            raise DatasetError(f"idle_keep_every must be >= 1, got {idle_keep_every}")
        self.root = Path(root)
        manifest = read_manifest(self.root)
        self.manifest_sha256 = hashlib.sha256((self.root / MANIFEST).read_bytes()).hexdigest()
        self.split = split
        self.image_size = image_size
        self.lidar_size = lidar_size
        self.with_semantic = with_semantic
        self.with_lidar = with_lidar
        self.with_tl_boxes = with_tl_boxes
        self.tl_classes = tuple(tl_classes)
        self.idle_keep_every = idle_keep_every
        self.with_tl_visibility = with_tl_visibility
        self.with_tl_view = with_tl_view
        self.runs: list[Path] = []
        self.measurements: list[list[dict[str, Any]]] = []
        self.samples: list[_Sample] = []
        for entry in manifest["runs"]:
            run_dir = self.root / entry["folder"]
            run_split = "val" if entry["town"] == "Town05" else "train"
            if run_split != split:
                continue
            records = read_measurements(run_dir)
            if with_tl_visibility and records and "traffic_light_in_view" not in records[0]:
                raise DatasetError(
                    f"{run_dir} was collected without traffic_light_in_view (needed by "
                    "tl_label_frames: head_in_view); collect the data again with this version"
                )
            if with_tl_view and records and "tl_view_boxes" not in records[0]:
                raise DatasetError(
                    f"{run_dir} was collected without the TL view (needed by tl_input: tl_view, "
                    "the TL detector's and the TL-feature rows'); collect it again with it: "
                    f"`cogtf-bench collect --profile <profile> --tl-view quick --out {self.root}`"
                )
            index = len(self.runs)
            self.runs.append(run_dir)
            self.measurements.append(records)
            self.samples.extend(_Sample(index, i) for i in _kept_frames(records, idle_keep_every))
        if not self.samples:
            raise DatasetError(
                f"{self.root} has no {split} frames with {HORIZON} future frames; collect more data"
            )

    def __len__(self) -> int:
        return len(self.samples)

    def recorded_tl_view(self) -> dict[str, Any] | None:
        """The ``sensors.tl_view`` (:class:`~cogtf_bench.sensors.tl_view.TLViewConfig` mapping)
        this split's TL view was rendered with, from its runs' run.json; None where the runs
        hold no TL view or were collected before run.json recorded it. DatasetError where the
        runs disagree."""
        views = {json.dumps((read_run(run).get("tl_view") or {}).get("view")) for run in self.runs}
        if len(views) > 1:
            raise DatasetError(f"{self.root}: the {self.split} runs' TL views differ ({views})")
        return json.loads(views.pop()) if views else None

    def frame_classes(self) -> tuple[np.ndarray, np.ndarray]:
        """Per sample, two bool arrays: red-visible (:func:`~cogtf_bench.data.collection.red_visible`;
        False in data collected before ``traffic_light_in_view``) and decelerating (the speed
        falls by at least :data:`DECELERATION` m/s² over the sample's :data:`HORIZON` frames)."""
        red = np.zeros(len(self.samples), dtype=bool)
        slowing = np.zeros(len(self.samples), dtype=bool)
        for k, sample in enumerate(self.samples):
            records = self.measurements[sample.run]
            now, later = records[sample.frame], records[sample.frame + HORIZON]
            red[k] = red_visible(now) is True
            seconds = max(later["time"] - now["time"], 1e-6)
            slowing[k] = now["speed"] - later["speed"] >= DECELERATION * seconds
        return red, slowing

    def decode_key(self) -> str:
        """A name for this split as decoded: the manifest's sha256 (as read when the dataset
        was built) and every decoding option."""
        digest = hashlib.sha256(self.manifest_sha256.encode())
        options = (DECODED_VERSION, self.split, self.image_size, self.lidar_size, self.with_semantic,
                   self.with_lidar, self.with_tl_boxes, self.tl_classes, self.idle_keep_every)  # fmt: skip
        if self.with_tl_visibility:  # appended only when on: existing decoded files stay valid
            options += ("tl_visibility",)
        if self.with_tl_view:
            options += ("tl_view",)
        digest.update(repr(options).encode())
        return f"{self.split}-{digest.hexdigest()[:20]}"

    def _image(self, path: Path, flags: int) -> np.ndarray:
        image = cv2.imread(str(path), flags)
        if image is None:
            raise DatasetError(
                f"{path} is missing or not a readable PNG; run `cogtf-bench verify-data {self.root}`"
            )
        return image

    def __getitem__(self, item: int) -> dict[str, torch.Tensor]:
        sample = self.samples[item]
        run_dir = self.runs[sample.run]
        records = self.measurements[sample.run]
        frame = records[sample.frame]
        name = f"{sample.frame:04d}"
        rgb = cv2.cvtColor(
            self._image(run_dir / "rgb" / f"{name}.png", cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB
        )
        if self.with_lidar:
            try:
                with np.load(run_dir / "lidar" / f"{name}.npz") as archive:
                    lidar = archive["counts"].astype(np.float32) / 5.0
            except (OSError, ValueError, KeyError) as error:
                raise DatasetError(
                    f"{run_dir / 'lidar' / (name + '.npz')} is unreadable ({error})"
                ) from None
            if self.lidar_size is not None and lidar.shape[1] != self.lidar_size:
                lidar = np.stack(
                    [
                        cv2.resize(
                            c, (self.lidar_size, self.lidar_size), interpolation=cv2.INTER_AREA
                        )
                        for c in lidar
                    ]
                )
        recorded_size = rgb.shape[0]
        if self.image_size is not None and rgb.shape[0] != self.image_size:
            rgb = cv2.resize(rgb, (self.image_size, self.image_size), interpolation=cv2.INTER_AREA)
        out = {
            "rgb": torch.from_numpy(np.ascontiguousarray(rgb.transpose(2, 0, 1))),
            "speed": torch.tensor([frame["speed"]], dtype=torch.float32),
            "target_point": torch.tensor(frame["target_point"], dtype=torch.float32),
            "command": torch.tensor(frame["command"], dtype=torch.int64),
            "waypoints": torch.from_numpy(frame_targets(records, sample.frame, HORIZON)),
            "tl_state": torch.tensor(
                TL_STATES.index(frame["traffic_light_state"]), dtype=torch.int64
            ),
            "control": torch.tensor(
                [frame["steer"], frame["throttle"], frame["brake"]], dtype=torch.float32
            ),
        }
        if self.with_lidar:
            out["lidar"] = torch.from_numpy(np.ascontiguousarray(lidar))
        if self.with_tl_visibility:
            supported = frame["traffic_light_in_view"] is not False
            out["tl_in_view"] = torch.tensor(float(supported), dtype=torch.float32)
        if self.with_tl_view:
            view = self._image(run_dir / "tl_view" / f"{name}.png", cv2.IMREAD_COLOR)
            view = cv2.cvtColor(view, cv2.COLOR_BGR2RGB)
            out["tl_view"] = torch.from_numpy(np.ascontiguousarray(view.transpose(2, 0, 1)))
        if self.with_tl_boxes:
            # Boxes in the pixels of the image the detector reads: the TL view's own, or the
            # recorded crop's scaled to the (resized) model image.
            scale = 1.0 if self.with_tl_view else rgb.shape[0] / recorded_size
            key = "tl_view_boxes" if self.with_tl_view else "traffic_light_boxes"
            boxes, labels = [], []
            for light in frame.get(key) or []:
                if light["state"] in self.tl_classes:
                    boxes.append([float(v) * scale for v in light["box"]])
                    labels.append(self.tl_classes.index(light["state"]))
            out["tl_boxes"] = torch.tensor(boxes, dtype=torch.float32).reshape(-1, 4)
            out["tl_labels"] = torch.tensor(labels, dtype=torch.int64)
            in_view = frame.get("traffic_light_in_view") is True
            view_state = TL_STATES.index(frame["traffic_light_state"]) if in_view else -1
            out["tl_view_state"] = torch.tensor(view_state, dtype=torch.int64)
        if self.with_semantic:
            semantic = self._image(run_dir / "semantic" / f"{name}.png", cv2.IMREAD_UNCHANGED)
            if self.image_size is not None and semantic.shape[0] != self.image_size:
                semantic = cv2.resize(
                    semantic, (self.image_size, self.image_size), interpolation=cv2.INTER_NEAREST
                )
            out["semantics"] = torch.from_numpy(semantic.astype(np.int64))
        return out


# Per-sample keys whose length varies (kept as lists of tensors by :func:`collate`).
VARIABLE_LENGTH_KEYS = ("tl_boxes", "tl_labels")


def collate(samples: list[dict[str, torch.Tensor]]) -> dict[str, Any]:
    """``default_collate`` for the fixed-size keys; ``tl_boxes`` / ``tl_labels`` stay lists."""
    fixed = [{k: v for k, v in s.items() if k not in VARIABLE_LENGTH_KEYS} for s in samples]
    batch = default_collate(fixed)
    for key in VARIABLE_LENGTH_KEYS:
        if key in samples[0]:
            batch[key] = [s[key] for s in samples]
    return batch


class InMemoryDataset(Dataset):
    """Every sample of a dataset decoded once and held in memory (``rgb`` and ``semantics`` as
    uint8, ``lidar`` as its uint8 counts where every frame's histogram is exactly
    :func:`lidar_from_counts` of them — the recorded 256² BEV, not a resized one — the rest as
    the source gives them), so a training step no longer decodes PNGs and resizes. Samples are
    identical to the source's (``semantics`` comes back as int64, ``lidar`` as float32).

    Memory at quick size (128 px, LiDAR 128² float32, with semantics): ≈ 200 kB per frame, ≈ 1 GB
    for the quick collection's 4.8k frames; at paper size (256 px, LiDAR counts 2 × 256² uint8):
    ≈ 330 kB per frame (≈ 390 kB with semantics). ``max_bytes`` refuses a dataset that would not
    fit (``memory_gib`` in agents/shared/training.yaml).
    """

    def __init__(self, source: Dataset, max_bytes: int = 8 * 2**30) -> None:
        first = source[0]
        self.variable = {k: [] for k in first if k in VARIABLE_LENGTH_KEYS}
        self.lidar_counts = "lidar" in first and _counts_of(first["lidar"]) is not None
        per_frame = sum(v.numel() * self._dtype(k, v).itemsize for k, v in first.items()
                        if k not in self.variable)  # fmt: skip
        if per_frame * len(source) > max_bytes:
            raise DatasetError(
                f"holding {len(source)} frames in memory needs ≈ {per_frame * len(source) / 2**30:.1f}"
                f" GiB (limit {max_bytes / 2**30:.1f} GiB); raise memory_gib or set in_memory: false"
                " in agents/shared/training.yaml"
            )
        self.fixed = {k: torch.empty((len(source), *v.shape), dtype=self._dtype(k, v))
                      for k, v in first.items() if k not in self.variable}  # fmt: skip
        for i in range(len(source)):
            sample = first if i == 0 else source[i]
            for key, value in sample.items():
                if key in self.variable:
                    self.variable[key].append(value)
                elif key == "lidar" and self.lidar_counts:
                    self._store_lidar(i, value)
                else:
                    self.fixed[key][i] = value
        self.length = len(source)

    def _store_lidar(self, i: int, value: torch.Tensor) -> None:
        counts = _counts_of(value)
        if counts is None:  # not counts after all (a resized BEV): float32 from here on
            self.fixed["lidar"] = lidar_from_counts(self.fixed["lidar"])
            self.lidar_counts = False
            self.fixed["lidar"][i] = value
        else:
            self.fixed["lidar"][i] = counts

    def _dtype(self, key: str, value: torch.Tensor) -> torch.dtype:
        # Class ids (0-18, 255 ignore) and LiDAR counts (0-255) fit a byte.
        if key == "semantics" or (key == "lidar" and self.lidar_counts):
            return torch.uint8
        return value.dtype

    def __len__(self) -> int:
        return self.length

    def save(self, path: Path) -> Path:
        """Write the decoded tensors to ``path`` atomically (a ``torch.save`` dict)."""
        payload = {"fixed": self.fixed, "variable": self.variable, "length": self.length,
                   "lidar_counts": self.lidar_counts}  # fmt: skip
        # Streamed to the file: a paper-size split (tens of GiB) is not held twice in memory.
        return write_stream_atomic(path, lambda handle: torch.save(payload, handle))

    @classmethod
    def load(cls, path: Path) -> InMemoryDataset:
        """A dataset written by :meth:`save`, memory-mapped (pages load as they are read)."""
        payload = torch.load(path, mmap=True, weights_only=True)
        data = cls.__new__(cls)
        data.fixed, data.variable, data.length = (
            payload["fixed"], payload["variable"], int(payload["length"]))  # fmt: skip
        data.lidar_counts = bool(payload.get("lidar_counts", False))  # older files: float32
        return data

    def __getitem__(self, item: int) -> dict[str, torch.Tensor]:
        out = {k: v[item] for k, v in self.fixed.items()}
        if "semantics" in out:
            out["semantics"] = out["semantics"].long()
        if self.lidar_counts and "lidar" in out:
            out["lidar"] = lidar_from_counts(out["lidar"])
        out.update({k: v[item] for k, v in self.variable.items()})
        return out


def lidar_from_counts(counts: torch.Tensor) -> torch.Tensor:
    """The BEV histogram of recorded uint8 counts: counts / 5 as float32, as
    :class:`DrivingDataset` reads it from the ``.npz``."""
    return torch.from_numpy(counts.numpy().astype(np.float32) / 5.0)


def _counts_of(lidar: torch.Tensor) -> torch.Tensor | None:
    """The uint8 counts ``lidar`` is exactly :func:`lidar_from_counts` of, or None."""
    counts = torch.round(lidar * 5.0)
    if counts.min() < 0 or counts.max() > 255:
        return None
    counts = counts.to(torch.uint8)
    return counts if torch.equal(lidar_from_counts(counts), lidar) else None


class KeySubset(Dataset):
    """The samples of ``source`` with only ``keys``: a row's view of a dataset decoded with every
    key (``decode_all``), identical to the row's own dataset since each key is decoded on its
    own (:meth:`DrivingDataset.__getitem__`)."""

    def __init__(self, source: Dataset, keys: tuple[str, ...]) -> None:
        self.source, self.keys = source, keys

    def __len__(self) -> int:
        return len(self.source)

    def __getitem__(self, item: int) -> dict[str, torch.Tensor]:
        sample = self.source[item]
        return {k: sample[k] for k in self.keys if k in sample}


def decoded_dataset(
    source: DrivingDataset, log=print, max_bytes: int = 8 * 2**30, folder: Path | None = None
) -> InMemoryDataset:
    """``source`` decoded into memory once per collection and decoding options: the first call
    writes ``<folder>/<key>.pt`` (default folder ``<root>/.decoded``; e.g. ``/dev/shm/...``: RAM
    that every concurrent training maps, no disk), later calls (the study's other rows, a
    resumed run) load it memory-mapped in seconds instead of decoding every PNG again. A new or
    re-collected manifest changes the key; an unreadable cache file is decoded anew and
    replaced."""
    path = Path(folder or source.root / DECODED_DIR) / f"{source.decode_key()}.pt"
    # One decoder at a time per file: concurrent trainings (training/concurrent.py) wait for the
    # first one's copy and map it, instead of each holding its own tens of GiB while decoding.
    with _exclusive(path.with_name(f"{path.name}.lock"), log):
        if path.is_file():
            try:
                data = InMemoryDataset.load(path)
                if data.length == len(source):
                    return data
            except (OSError, RuntimeError, KeyError, EOFError, ValueError):
                pass
            log(f"{path} does not match the dataset: decoding it again")
        data = InMemoryDataset(source, max_bytes)
        try:
            data.save(path)
        except OSError as error:  # a read-only or full disk: train anyway, without the cache
            log(f"could not keep the decoded data at {path} ({error}); continuing without it")
            return data
        # In a folder of its own (decoded_dir: /dev/shm) the decoder maps the saved copy too,
        # holding no second one beside the shared tmpfs pages.
        return InMemoryDataset.load(path) if folder is not None else data


@contextlib.contextmanager
def _exclusive(lock: Path, log):
    """An exclusive ``flock`` on ``lock`` (created) for the block; none where the folder cannot
    hold it or the platform has no ``fcntl`` (the block then runs unguarded, as before)."""
    try:
        import fcntl

        lock.parent.mkdir(parents=True, exist_ok=True)
        handle = open(lock, "a")  # noqa: SIM115 - closed in the finally below
    except (ImportError, OSError) as error:
        log(f"no lock for {lock} ({error}): decoding without one")
        yield
        return
    try:
        fcntl.flock(handle, fcntl.LOCK_EX)
        yield
    finally:
        handle.close()  # releases the lock
