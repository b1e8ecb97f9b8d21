"""A Stable-Baselines3 policy as a leaderboard agent (``cogtf-bench evaluate --agent
examples/sb3_ppo_agent.yaml --checkpoint ppo.zip``).

The saved model's observation space names what the agent reads: its keys become the agent's
``sensors``, so the runner renders and hands over exactly those (a policy trained on the
low-dimensional configuration reads speed, target point and command only). Actions are the
policy's deterministic ones, clipped to the action space as SB3's ``predict`` clips them.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from cogtf_bench.driving.agent import OBSERVATION_KEYS, Agent

ALGORITHMS = ("PPO", "A2C", "SAC", "TD3", "DDPG")


class SB3Agent(Agent):
    """Drives with a saved SB3 model (``checkpoint``: its .zip; ``algorithm``: its class)."""

    def __init__(
        self, checkpoint: str | None = None, algorithm: str = "PPO", deterministic: bool = True
    ) -> None:
        if checkpoint is None:
            raise ValueError("SB3Agent needs --checkpoint: the .zip that model.save() wrote")
        if algorithm not in ALGORITHMS:
            raise ValueError(f"algorithm {algorithm!r} is not one of {', '.join(ALGORITHMS)}")
        try:
            import stable_baselines3
        except ImportError:
            raise ImportError(
                "SB3Agent needs Stable-Baselines3: pip install 'cogtf-bench[rl]'"
            ) from None

        self.model = getattr(stable_baselines3, algorithm).load(checkpoint, device="cpu")
        keys = tuple(getattr(self.model.observation_space, "spaces", {}))
        unknown = [k for k in keys if k not in OBSERVATION_KEYS]
        if not keys or unknown:
            raise ValueError(f"{checkpoint}: the policy's observation keys {keys} are not a subset "
                             f"of {OBSERVATION_KEYS}")  # fmt: skip
        self.sensors = keys
        self.deterministic = deterministic

    def run_step(self, observation: dict[str, Any], privileged=None) -> np.ndarray:
        action, _ = self.model.predict(observation, deterministic=self.deterministic)
        return np.asarray(action, dtype=np.float64).reshape(3)
