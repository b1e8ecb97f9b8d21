"""`cogtf-bench bench evaluate`: simulated seconds per wall second of closed-loop evaluation.

For the expert and for TransFuser at both model profiles, drive Town05 Long route(s) for a fixed
amount of simulated time through the evaluation loop (the same environment, sensors and agent
calls as ``cogtf-bench evaluate``, one process) and report the rate. TransFuser's weights do not
change its cost, so a freshly initialised model stands in when no checkpoint is given. The
projection: a full Town05 Long evaluation takes (the set's length / 6 m/s, the expert's mean
speed) simulated seconds; wall time = that / rate.
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from cogtf_bench.configuration import to_mapping
from cogtf_bench.driving.agent import sensors_section
from cogtf_bench.driving.config import load_agent_spec
from cogtf_bench.episode import StartClock, run_episode
from cogtf_bench.evaluation.runner import build_row_agent
from cogtf_bench.planning.route_files import load_route_set

EXPERT_MEAN_SPEED = 6.0  # m/s over Town05 Long, measured (docs/benchmarks.md)


@dataclass
class EvaluateBenchRow:
    agent: str
    profile: str
    simulated_s: float
    wall_s: float
    projected_long_min: float

    @property
    def rate(self) -> float:
        return self.simulated_s / self.wall_s

    def line(self) -> str:
        return (f"{self.agent:12s} {self.profile:6s} {self.rate:6.2f} simulated s per wall s; "
                f"full Town05 Long ≈ {self.projected_long_min:5.1f} min in one process, "
                f"≈ {self.projected_long_min / 2:5.1f} min with `evaluate --workers 2` "
                f"(its routes split over the 2 cores)")  # fmt: skip


def _random_checkpoint(name: str, profile: str, folder: Path) -> Path:
    from cogtf_bench.models.registry import build_model, load_model_config

    config = load_model_config(name, profile)
    model = build_model(config)
    path = folder / f"{name}_{profile}.pt"
    torch.save({"model": model.state_dict(), "model_config": to_mapping(config)}, path)
    return path


def drive_timed(
    agent_name: str, checkpoint: Path | None, seconds: float, route: str, **options
) -> tuple[float, float]:
    """(simulated s, wall s) of ``seconds`` of one Town05 Long route, reset not timed;
    ``options``: the agent's keyword arguments (e.g. ModelAgent's ``inference_every``)."""
    from cogtf_bench.environments.sumo import CogTFEnv
    from cogtf_bench.world.ego import EgoVehicleConfig

    spec = load_agent_spec(agent_name)
    agent = build_row_agent(
        spec, checkpoint=str(checkpoint) if checkpoint else None, ego=EgoVehicleConfig(), **options
    )
    env = CogTFEnv("Town05Long", config={"sensors": sensors_section(agent)})
    clock = StartClock()
    try:
        result = run_episode(env, agent, route, seed=0, max_seconds=seconds, hooks=(clock,))
        return result.last_info["time"], time.perf_counter() - clock.started
    finally:
        env.close()


def run_evaluate_bench(
    seconds: float = 60.0, route: str = "3", threads: int = 2
) -> list[EvaluateBenchRow]:
    """Expert, TransFuser quick and TransFuser paper on ``seconds`` of one Town05 Long route."""
    torch.set_num_threads(threads)
    length = 0.0
    for definition in load_route_set("town05_long"):
        points = np.asarray([k[:2] for k in definition.keypoints])
        length += float(np.hypot(*np.diff(points, axis=0).T).sum())
    full_simulated = length / EXPERT_MEAN_SPEED
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for agent, profile in (("expert", "-"), ("transfuser", "quick"), ("transfuser", "paper")):
            checkpoint = (
                None if agent == "expert" else _random_checkpoint(agent, profile, Path(folder))
            )
            simulated, wall = drive_timed(agent, checkpoint, seconds, route)
            rows.append(
                EvaluateBenchRow(
                    agent, profile, simulated, wall, full_simulated / (simulated / wall) / 60.0
                )
            )
    return rows
