"""Turning a pose about the vertical axis: the turned target of the benchmark's Table 3 rows, the demo and the studio
(whose page turns its preview the same way, ``studio/src``; tested against this)."""

from __future__ import annotations

import numpy as np

from rsmt.motion import quat

UP = np.array([0.0, 1.0, 0.0])


def turned(x: np.ndarray, turn: float, pivot: np.ndarray | None = None) -> np.ndarray:
    """Positions (..., 3) or rotations (..., 4) turned by ``turn`` degrees about the vertical axis through ``pivot``
    (positions; its height is ignored) or through the origin (a window frame's origin is the last context root).
    ``turn`` 0 returns ``x`` itself."""
    if turn == 0.0:
        return x
    q = np.broadcast_to(quat.from_axis_angle(UP, np.array(np.deg2rad(turn))), x.shape[:-1] + (4,))
    if x.shape[-1] == 4:
        return quat.mul(q, x)
    if pivot is None:
        return quat.mul_vec(q, x)
    pivot = np.asarray(pivot) * np.array([1.0, 0.0, 1.0])
    return quat.mul_vec(q, x - pivot) + pivot
