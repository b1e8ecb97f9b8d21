"""`cogtf-bench video`: an MP4 of one episode (camera | LiDAR BEV | top-down map, 20 fps).

Frames are the environment's ``rgb_array`` render. The driver is any agent config of agents/
(default: the expert); the file is written under a temporary name and renamed when complete.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2

from cogtf_bench.agent_config import build_agent, load_agent_spec
from cogtf_bench.env import CogTFEnv
from cogtf_bench.episode import run_episode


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
    env = CogTFEnv(preset, render_mode="rgb_array")
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f"{out.stem}.tmp-{os.getpid()}{out.suffix}")
    writer = None
    steps = 0

    def grab() -> None:
        nonlocal writer, steps
        if steps % every == 0:
            frame = env.render()
            if writer is None:
                size = (frame.shape[1], frame.shape[0])
                writer = cv2.VideoWriter(
                    str(tmp), cv2.VideoWriter_fourcc(*"mp4v"), 20.0 / every, size
                )
                if not writer.isOpened():
                    raise RuntimeError(f"OpenCV cannot write MP4 to {tmp}")
            writer.write(cv2.cvtColor(frame, cv2.COLOR_RGB2BGR))
        steps += 1

    try:
        driver = build_agent(spec, checkpoint=checkpoint, ego=env.config.ego)
        try:
            result = run_episode(env, driver, route, seed, max_seconds=max_seconds, weather=weather,
                                 before_step=grab)  # fmt: skip
        finally:
            if writer is not None:
                writer.release()
        os.replace(tmp, out)
        return result.record
    finally:
        env.close()
