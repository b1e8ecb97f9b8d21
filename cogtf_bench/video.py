"""`cogtf-bench video`: an MP4 of one episode (camera | LiDAR BEV | top-down map, 20 fps).

Frames are the environment's ``rgb_array`` render. The driver is any agent config of agents/
(default: the expert); the file is written under a temporary name and renamed when complete.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2

from cogtf_bench.driving.agent import sensors_section
from cogtf_bench.driving.config import load_agent_spec
from cogtf_bench.environments.config import make_env_config
from cogtf_bench.environments.sumo import CogTFEnv
from cogtf_bench.episode import EpisodeHook, run_episode
from cogtf_bench.evaluation.runner import build_row_agent


class _VideoWriter(EpisodeHook):
    """Writes every ``every``-th frame of the ``rgb_array`` render, before the agent acts, to
    ``path`` (opened at the first frame, which gives the size)."""

    def __init__(self, env: CogTFEnv, path: Path, every: int) -> None:
        self.env, self.path, self.every = env, path, every
        self.writer = None

    def before_step(self, step, observation, info) -> None:
        if step % self.every:
            return
        frame = self.env.render()
        if self.writer is None:
            size = (frame.shape[1], frame.shape[0])
            fourcc = cv2.VideoWriter_fourcc(*"mp4v")
            self.writer = cv2.VideoWriter(str(self.path), fourcc, 20.0 / self.every, size)
            if not self.writer.isOpened():
                raise RuntimeError(f"OpenCV cannot write MP4 to {self.path}")
        self.writer.write(cv2.cvtColor(frame, cv2.COLOR_RGB2BGR))

    def release(self) -> None:
        if self.writer is not None:
            self.writer.release()


def record_video(
    out: Path,
    preset: str = "Town05Short",
    route: str | int = 0,
    agent: str = "expert",
    seed: int = 0,
    weather: str | None = None,
    checkpoint: str | None = None,
    max_seconds: float | None = None,
    every: int = 1,
) -> dict:
    """Drive one route and write the episode as MP4 to ``out``; returns the route record."""
    spec = load_agent_spec(agent)
    driver = build_row_agent(spec, checkpoint=checkpoint, ego=make_env_config(preset).ego)
    # A row whose TL detector reads the TL view needs it rendered (its size: the checkpoint's).
    sensors = sensors_section(driver) if getattr(driver, "tl_view", None) else None
    env = CogTFEnv(
        preset, config={"sensors": sensors} if sensors else None, render_mode="rgb_array"
    )
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f"{out.stem}.tmp-{os.getpid()}{out.suffix}")
    writer = _VideoWriter(env, tmp, every)
    try:
        try:
            result = run_episode(env, driver, route, seed, max_seconds=max_seconds, weather=weather,
                                 hooks=(writer,))  # fmt: skip
        finally:
            writer.release()
        os.replace(tmp, out)
        return result.record
    finally:
        env.close()
