"""Stable-Baselines3 on cogtf-bench: PPO with ``MultiInputPolicy`` on a SubprocVecEnv of 2, then
the leaderboard evaluation of the trained policy with ``cogtf-bench evaluate``.

    python examples/sb3_ppo.py                       # 8192 steps, then 2 Town05 Short routes
    python examples/sb3_ppo.py --timesteps 20000 --routes 0,1,2,3

Needs ``pip install "cogtf-bench[rl]"`` (Stable-Baselines3; ``make test`` installs it). The environment runs in its
low-dimensional configuration (no camera or LiDAR: speed, target point and command) with light
traffic, so a few thousand steps take a minute or two on two cores; the reward is the route
progress in metres per step (cogtf_bench/environments/sumo.py). The policy is saved as ``<out>/ppo.zip`` and
driven through the agent interface by ``examples/sb3_ppo_agent.yaml``
(cogtf_bench/driving/sb3.py); the results file is the leaderboard 1.0 JSON that ``cogtf-bench
report`` reads.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

# "module:id": Gymnasium imports cogtf_bench (which registers the ids) in every spawned worker.
ENV_ID = "cogtf_bench:CogTF-Town05Short-v0"
# Low-dimensional observations and light traffic (any EnvConfig field can be overridden).
CONFIG = {"sensors": {"observations": []}, "traffic": {"vehicles": 20, "pedestrians": 10}}
AGENT = Path(__file__).with_name("sb3_ppo_agent.yaml")


def train(timesteps: int, out: Path, seed: int) -> Path:
    """PPO on two environments, each in its own process (one SUMO each); returns the .zip."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    venv = make_vec_env(ENV_ID, n_envs=2, seed=seed, vec_env_cls=SubprocVecEnv,
                        vec_env_kwargs={"start_method": "spawn"}, env_kwargs={"config": CONFIG})  # fmt: skip
    try:
        model = PPO("MultiInputPolicy", venv, n_steps=256, batch_size=128, n_epochs=4,
                    seed=seed, device="cpu", verbose=1)  # fmt: skip
        model.learn(total_timesteps=timesteps, progress_bar=False)
    finally:
        venv.close()
    out.mkdir(parents=True, exist_ok=True)
    model.save(out / "ppo.zip")
    return out / "ppo.zip"


def evaluate(checkpoint: Path, out: Path, routes: str, seed: int) -> int:
    """`cogtf-bench evaluate` of the saved policy; returns its exit status."""
    command = [sys.executable, "-m", "cogtf_bench.cli", "evaluate", "--agent", str(AGENT),
               "--checkpoint", str(checkpoint), "--routes", routes, "--seed", str(seed),
               "--config", json.dumps(CONFIG), "--out", str(out / "ppo__town05_short.json")]  # fmt: skip
    print("$", " ".join(command[1:3]).replace("-m cogtf_bench.cli", "cogtf-bench"), *command[3:])
    return subprocess.call(command)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timesteps", type=int, default=8192, help="PPO environment steps")
    parser.add_argument("--routes", default="0,1", help="Town05 Short route ids to evaluate")
    parser.add_argument("--out", default="runs/sb3", help="folder for ppo.zip and the results")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    out = Path(args.out)
    checkpoint = train(args.timesteps, out, args.seed)
    print(f"saved {checkpoint}")
    return evaluate(checkpoint, out, args.routes, args.seed)


if __name__ == "__main__":
    sys.exit(main())
