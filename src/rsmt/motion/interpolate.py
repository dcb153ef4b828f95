"""The interpolation baseline, defined once: the root lerped and every joint's local rotation slerped from the last
context frame to the target over the transition (the benchmark's baseline and the studio's, on request)."""

from __future__ import annotations

import numpy as np

from rsmt.motion import quat
from rsmt.motion.skeleton import Skeleton, fk


def interpolated(root_a: np.ndarray, local_a: np.ndarray, root_b: np.ndarray, local_b: np.ndarray, frames: int,
                 skeleton: Skeleton) -> tuple[np.ndarray, np.ndarray]:
    """From the last context frame (root (..., 3), local rotations (..., J, 4)) to the target frame (alike), the
    ``frames`` frames after the context, the last one the target: world positions (..., frames, J, 3) and rotations
    (..., frames, J, 4)."""
    t = np.arange(1, frames + 1) / frames
    root = root_a[..., None, :] * (1 - t[:, None]) + root_b[..., None, :] * t[:, None]
    shape = local_a.shape[:-2] + (frames,) + local_a.shape[-2:]
    a = np.broadcast_to(local_a[..., None, :, :], shape)
    b = np.broadcast_to(local_b[..., None, :, :], shape)
    local = quat.slerp(a, b, np.broadcast_to(t[:, None, None], shape[:-1] + (1,)))
    g_rot, g_pos = fk(local, root, skeleton)
    return g_pos, g_rot
