"""The ``balanced`` training sampler: red-visible and decelerating frames drawn more often.

In the quick collection ≈ 2 % of the frames move towards a visible red or yellow head (docs/
benchmarks.md, "Traffic-light probes and the collection's light counts"), so a uniform draw
shows the TL-aware rows few of the frames where the cue matters. ``sampler: balanced``
(:class:`~cogtf_bench.training.config.TrainingConfig`) draws each epoch ``len(dataset)`` samples
with replacement, sample ``i`` with probability ∝ its weight (:func:`balanced_weights`), from a
generator seeded with ``seed + epoch`` alone, as the shuffling sampler: an epoch's draw does
not depend on the global RNG, and a resumed run takes the same batches. Under torchrun rank
``r`` takes every N-th drawn index, as with the DistributedSampler.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import torch
from torch.utils.data import Sampler, WeightedRandomSampler

from cogtf_bench.data.dataset import DrivingDataset
from cogtf_bench.training.config import TrainingConfig


def balanced_weights(dataset: DrivingDataset, config: TrainingConfig) -> torch.Tensor:
    """Per sample of ``dataset`` (float64, shape (len,)): ``config.red_visible_weight`` for a
    red-visible frame, ``config.decelerating_weight`` for a decelerating one, the larger where
    both, 1 otherwise (:meth:`DrivingDataset.frame_classes`)."""
    red, slowing = dataset.frame_classes()
    weights = np.ones(len(red), dtype=np.float64)
    weights = np.maximum(weights, np.where(slowing, config.decelerating_weight, 1.0))
    weights = np.maximum(weights, np.where(red, config.red_visible_weight, 1.0))
    return torch.from_numpy(weights)


class BalancedSampler(Sampler[int]):
    """One epoch's weighted draw with replacement (module docstring); ``world`` processes,
    this one ``rank``: each takes ``len(weights) // world`` indices."""

    def __init__(
        self, weights: torch.Tensor, seed: int, epoch: int, world: int = 1, rank: int = 0
    ) -> None:
        self.weights, self.seed, self.epoch = weights, seed, epoch
        self.world, self.rank = world, rank
        self.per_rank = len(weights) // world

    def __iter__(self) -> Iterator[int]:
        generator = torch.Generator().manual_seed(self.seed + self.epoch)
        drawn = WeightedRandomSampler(
            self.weights, self.per_rank * self.world, replacement=True, generator=generator
        )
        return iter(list(drawn)[self.rank :: self.world])

    def __len__(self) -> int:
        return self.per_rank
