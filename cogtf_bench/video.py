"""`cogtf-bench video`: an MP4 of one episode (camera | LiDAR BEV | top-down map, 20 fps).

Frames are the environment's ``rgb_array`` render. The driver is any agent config of agents/
(default: the expert); the file is written under a temporary name and renamed when complete.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np

from cogtf_bench.agent_api import validate_sensors
from cogtf_bench.agent_config import build_agent, load_agent_spec
from cogtf_bench.env import CogTFEnv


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
    try:
        driver = build_agent(spec, checkpoint=checkpoint, ego=env.config.ego)
        keys = validate_sensors(driver)
        options = {"route": route, **({"weather": weather} if weather else {})}
        observation, info = env.reset(seed=seed, options=options)
        driver.setup(env.route)
        frame = env.render()
        out = Path(out)
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(f"{out.stem}.tmp-{os.getpid()}{out.suffix}")
        fps = 20.0 / every
        writer = cv2.VideoWriter(
            str(tmp), cv2.VideoWriter_fourcc(*"mp4v"), fps, (frame.shape[1], frame.shape[0])
        )
        if not writer.isOpened():
            raise RuntimeError(f"OpenCV cannot write MP4 to {tmp}")
        step = 0
        try:
            while True:
                if step % every == 0:
                    writer.write(cv2.cvtColor(env.render(), cv2.COLOR_RGB2BGR))
                seen = {k: observation[k] for k in keys}
                action = driver.run_step(seen, info["privileged"] if driver.privileged else None)
                observation, _, terminated, truncated, info = env.step(
                    np.asarray(action, dtype=np.float64)
                )
                step += 1
                if terminated or truncated:
                    record = info["route_record"]
                    break
                if max_seconds is not None and info["time"] >= max_seconds:
                    record = env.current_record()
                    break
        finally:
            writer.release()
        os.replace(tmp, out)
        return record
    finally:
        env.close()
