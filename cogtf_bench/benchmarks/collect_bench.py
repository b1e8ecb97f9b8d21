"""`cogtf-bench bench collect`: recorded frames per second per worker, and the paper profile's
projected collection time on this machine.

It records a sample of the paper profile's route runs (spread over its towns) with one worker
into a temporary folder, then projects: paper frames ≈ (frames per metre of route, measured) ×
(metres of route over all paper jobs, from the route keypoints); time = frames / (rate ×
workers).
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cogtf_bench.data.collection import collect_route, load_collection_profile, plan_jobs
from cogtf_bench.execution.workers import release_worker_resource
from cogtf_bench.planning.route_files import load_route_set


@dataclass
class CollectBenchResult:
    """Measured rate and the projection."""

    sampled_runs: int
    frames: int
    seconds: float
    paper_runs: int
    paper_frames: float
    workers: int

    @property
    def frames_per_second(self) -> float:
        return self.frames / self.seconds

    @property
    def projected_hours(self) -> float:
        return self.paper_frames / (self.frames_per_second * self.workers) / 3600.0

    def lines(self) -> list[str]:
        return [
            f"sampled {self.sampled_runs} paper-profile route runs: {self.frames} frames in {self.seconds:.1f} s",
            f"recorded frames/s per worker: {self.frames_per_second:.1f}",
            f"paper profile: {self.paper_runs} route runs, about {self.paper_frames:,.0f} frames",
            f"projected paper-profile collection with {self.workers} workers: {self.projected_hours:.1f} h "
            f"(target < 8 h)",
        ]


def _keypoint_length(route) -> float:
    points = np.asarray([k[:2] for k in route.keypoints])
    return float(np.hypot(*np.diff(points, axis=0).T).sum()) if len(points) > 1 else 0.0


def run_collect_bench(
    sample_runs: int = 6, workers: int = 2, profile: str = "paper"
) -> CollectBenchResult:
    """Record ``sample_runs`` jobs of ``profile`` (one per town in turn) and project its time."""
    config = load_collection_profile(profile)
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        jobs = plan_jobs(config, root)
        by_town: dict[str, list] = {}
        for job in jobs:
            by_town.setdefault(job.key.town, []).append(job)
        sample = []
        towns = sorted(by_town)
        while len(sample) < sample_runs and any(by_town.values()):
            for town in towns:
                if by_town[town] and len(sample) < sample_runs:
                    # Spread the sample over each town's list (tiny and short routes alike).
                    pick = by_town[town].pop(len(by_town[town]) // 2)
                    sample.append(pick)
        lengths = {}
        for job in jobs:
            key = (job.key.route_set, job.key.route_id)
            if key not in lengths:
                route = next(
                    r for r in load_route_set(job.key.route_set) if r.id == job.key.route_id
                )
                lengths[key] = _keypoint_length(route)
        frames = 0
        metres = 0.0
        start = time.perf_counter()
        try:
            for job in sample:
                summary = collect_route(job)
                frames += summary["frames"]
                metres += lengths[(job.key.route_set, job.key.route_id)]
        finally:
            release_worker_resource()
        seconds = time.perf_counter() - start
    total_metres = sum(lengths[(j.key.route_set, j.key.route_id)] for j in jobs)
    paper_frames = frames / max(metres, 1e-9) * total_metres
    return CollectBenchResult(len(sample), frames, seconds, len(jobs), paper_frames, workers)
