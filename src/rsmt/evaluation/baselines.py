"""The methods the benchmark runs on its windows: the baselines ``zero_velocity`` (hold the last context pose) and
``interpolation`` (lerp root, slerp local rotations), and a trained model (:class:`ModelMethod`: RSMT and its ablations).
"""

from __future__ import annotations

import numpy as np

from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.evaluation.windows import Windows, moved_target
from rsmt.motion.interpolate import interpolated
from rsmt.motion.turn import turned


def zero_velocity(w: Windows, L: int, skeleton) -> tuple[np.ndarray, np.ndarray]:
    last = CONTEXT - 1
    return np.repeat(w.positions[:, last:last + 1], L, 1), np.repeat(w.rotations[:, last:last + 1], L, 1)


def interpolation(w: Windows, L: int, skeleton) -> tuple[np.ndarray, np.ndarray]:
    """:func:`rsmt.motion.interpolate.interpolated` from each window's last context frame to its target frame."""
    a, b = CONTEXT - 1, CONTEXT - 1 + L
    return interpolated(w.root[:, a], w.local[:, a], w.root[:, b], w.local[:, b], L, skeleton)


class ModelMethod:
    """A sampler checkpoint run through the transition engine, in batches."""

    def __init__(self, engine, batch: int = 64):
        self.engine, self.batch = engine, batch

    def __call__(self, w: Windows, L: int, skeleton, noise_seed: int | None = None, frames: int | None = None,
                 distance: float = 1.0, turn: float = 0.0):
        """Transitions to the target at frame 9 + L. ``frames`` (default L) changes the duration (Table 3's dt·L);
        ``distance`` scales the target's root offset from the last context frame (Table 3's d), moving the whole
        target pose (and the frame before it) in XZ; ``turn`` turns it (degrees) about the last context root."""
        e = self.engine
        tgt = CONTEXT - 1 + L
        target = moved_target(w, L, distance, turn)
        target_rot = turned(w.rotations[:, tgt - 1:tgt + 1], turn)
        pos_out, rot_out = [], []
        for s in range(0, len(w.positions), self.batch):
            sl = slice(s, s + self.batch)
            e.start(w.positions[sl, :CONTEXT], w.rotations[sl, :CONTEXT], w.phase[sl, :CONTEXT], target[sl],
                    target_rot[sl], frames or L, w.style_clip[sl], noise_seed=noise_seed)
            while not e.done:
                e.step()
            g = e.generated()  # world == this window's frame (the context was given in it)
            pos_out.append(g.positions.cpu().numpy())
            rot_out.append(g.rotations.cpu().numpy())
        return np.concatenate(pos_out).astype(np.float64), np.concatenate(rot_out).astype(np.float64)
