"""The trainers' schedules: learning rates (cosine restarts for the phase model, constant then linear decay for the
rollout trainers), per-update seeds that a resumed run draws again, and the epoch order of the windows.
"""

from __future__ import annotations

import math

import numpy as np

from rsmt.errors import RsmtError
from rsmt.training.config import RolloutTrainConfig


def cosine_restarts(step: int, base: float, period: int, mult: int = 2, floor: float = 0.0) -> float:
    """SGDR learning rate at ``step``: cosine from ``base`` to ``floor`` over cycles of ``period``, ``period·mult``, ...
    (the same curve as ``torch.optim.lr_scheduler.CosineAnnealingWarmRestarts``, but stateless)."""
    t, T = step, period
    if mult == 1:
        t = step % period
    else:
        while t >= T:
            t -= T
            T *= mult
    return floor + (base - floor) * (1 + math.cos(math.pi * t / T)) / 2


def step_seed(seed: int, step: int, rank: int) -> int:
    """The torch seed of one update: a pure function of (seed, step, rank), so a resumed run draws the same noise."""
    return (seed * 1_000_003 + step * 7919 + rank * 104_729) % (2 ** 63)


def rollout_lr(step: int, t: RolloutTrainConfig) -> float:
    """The learning rate of :class:`RolloutTrainConfig` at ``step``: ``lr`` up to ``decay_start·steps``, then linear to
    ``final_lr`` at ``steps``."""
    start = int(t.decay_start * t.steps)
    if step < start:
        return t.lr
    frac = min(1.0, (step - start) / max(1, t.steps - start))
    return t.lr + (t.final_lr - t.lr) * frac


class EpochSampler:
    """Batches of item indices for each step, DistributedSampler-style.

    Epoch ``e`` is a permutation of the ``n`` items drawn from ``(seed, e)``; it is padded (wrapping around) to a
    multiple of the world size and rank ``r`` takes every ``world``-th item from ``r``; its shard is cut into
    ``batch_size`` batches (the short tail is dropped). ``batch(step)`` depends on nothing but these numbers.
    """

    def __init__(self, n: int, batch_size: int, seed: int, rank: int = 0, world_size: int = 1):
        per_rank = math.ceil(n / world_size)
        if n == 0 or per_rank < batch_size:
            raise RsmtError(f"{n} training items are too few for batches of {batch_size} on {world_size} process(es)")
        self.n, self.batch_size, self.seed, self.rank, self.world = n, batch_size, seed, rank, world_size
        self.steps_per_epoch = per_rank // batch_size
        self._epoch, self._shard = -1, None

    def shard(self, epoch: int) -> np.ndarray:
        if epoch != self._epoch:
            perm = np.random.default_rng([self.seed, epoch]).permutation(self.n)
            total = math.ceil(self.n / self.world) * self.world
            perm = np.concatenate([perm, perm[: total - self.n]])
            self._epoch, self._shard = epoch, perm[self.rank::self.world]
        return self._shard

    def batch(self, step: int) -> np.ndarray:
        epoch, i = divmod(step, self.steps_per_epoch)
        return self.shard(epoch)[i * self.batch_size:(i + 1) * self.batch_size]
