"""A motion clip: skeleton + per-frame local rotations + root positions, and the operations on whole clips."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from rsmt.errors import DataError
from rsmt.motion import quat
from rsmt.motion.skeleton import Skeleton, fk


@dataclass
class Motion:
    skeleton: Skeleton
    rotations: np.ndarray  # (F, J, 4) local quaternions (w, x, y, z)
    root_positions: np.ndarray  # (F, 3) cm, Y up
    fps: float
    meta: dict = field(default_factory=dict)  # name, style, content, source, ...

    def __post_init__(self):
        F, J = self.rotations.shape[:2]
        if self.rotations.shape != (F, self.skeleton.num_joints, 4) or self.root_positions.shape != (F, 3):
            raise DataError(f"motion arrays do not match the skeleton: rotations {self.rotations.shape}, "
                            f"root {self.root_positions.shape}, {self.skeleton.num_joints} joints")

    @property
    def num_frames(self) -> int:
        return int(self.rotations.shape[0])

    @property
    def duration(self) -> float:
        return self.num_frames / self.fps

    def fk(self):
        """Global rotations (F, J, 4) and positions (F, J, 3)."""
        return fk(self.rotations, self.root_positions, self.skeleton)

    def positions(self) -> np.ndarray:
        return self.fk()[1]

    def slice(self, start: int, stop: int | None = None) -> "Motion":
        return replace(self, rotations=self.rotations[start:stop].copy(),
                       root_positions=self.root_positions[start:stop].copy(), meta=dict(self.meta))

    def resample(self, fps: float) -> "Motion":
        """Resample to ``fps``; an integer ratio (60 → 30) takes every n-th frame, others slerp/lerp."""
        if abs(fps - self.fps) < 1e-6:
            return self
        ratio = self.fps / fps
        if abs(ratio - round(ratio)) < 1e-6 and ratio >= 1:
            step = int(round(ratio))
            return replace(self, rotations=self.rotations[::step].copy(),
                           root_positions=self.root_positions[::step].copy(), fps=fps, meta=dict(self.meta))
        n = max(1, int(np.floor((self.num_frames - 1) / ratio)) + 1)
        return self.sample_at(np.arange(n) * ratio, fps)

    def sample_at(self, t: np.ndarray, fps: float) -> "Motion":
        """The motion at fractional frame indices ``t`` (slerp rotations, lerp root), as a clip at ``fps``."""
        t = np.clip(np.asarray(t, dtype=np.float64), 0, self.num_frames - 1)
        i0 = np.floor(t).astype(int)
        i1 = np.minimum(i0 + 1, self.num_frames - 1)
        a = (t - i0)[:, None]
        rot = quat.slerp(self.rotations[i0], self.rotations[i1], np.broadcast_to(a[:, None, :], (len(t), self.skeleton.num_joints, 1)))
        root = self.root_positions[i0] * (1 - a) + self.root_positions[i1] * a
        return replace(self, rotations=rot, root_positions=root, fps=fps, meta=dict(self.meta))

    def with_meta(self, **kw) -> "Motion":
        return replace(self, meta={**self.meta, **kw})


def frame_range(text: str | None, n: int) -> slice:
    """Parse a user's ``A:B`` frame range (end exclusive, negatives from the end) against an ``n``-frame clip."""
    if text is None:
        return slice(0, n)
    try:
        a, b = (text.split(":") + [""])[:2]
        s = slice(int(a) if a else 0, int(b) if b else n)
    except ValueError:
        raise DataError(f"frame range {text!r}: expected A:B with integers") from None
    start, stop, _ = s.indices(n)
    if stop - start < 1:
        raise DataError(f"frame range {text!r} selects no frames of a {n}-frame clip")
    return slice(start, stop)
