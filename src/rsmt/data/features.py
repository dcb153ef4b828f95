"""Per-frame and per-window features (docs/design.md §1.6), for numpy arrays and torch tensors alike.

Window frame (pinned by tests): the whole window is rotated about +Y so that the facing direction
(:meth:`BoundSpec.facing`) at the reference frame ``WINDOW_REF_FRAME`` points along **+Z**, and shifted so that the mean
root XZ over the window is the origin (heights are kept). ``p_w = R_y(−θ) (p − o)``, ``q_w = R_y(−θ) ⊗ q`` with
``θ = atan2(f_x, f_z)``.

Pose features per frame (window frame): positions of the position-represented joints relative to the root, their
velocities (p_t − p_{t−1}, cm/frame), and the global 6D rotations of all joints.
"""

from __future__ import annotations

import numpy as np

from rsmt.motion import quat
from rsmt.motion.spec import BoundSpec

WINDOW_REF_FRAME = 9  # frame 10: the last context frame


def yaw_quat(theta):
    """Rotations about +Y by ``theta`` (...,) radians -> (..., 4)."""
    xp = quat._xp(theta)
    z = theta * 0
    return quat._stack([xp.cos(theta / 2), z, xp.sin(theta / 2), z])


def heading_angle(direction):
    """(..., 3) horizontal direction -> angle θ about +Y from +Z (θ = atan2(x, z))."""
    return quat._xp(direction).arctan2(direction[..., 0], direction[..., 2])


def window_frame(positions, spec: BoundSpec, ref: int = WINDOW_REF_FRAME):
    """(..., T, J, 3) global positions of windows -> (θ (...,), origin (..., 3)) of each window's frame."""
    theta = heading_angle(spec.facing(positions[..., ref, :, :]))
    root_xz = positions[..., :, 0, :].mean(-2)
    origin = root_xz * (positions.new_tensor([1.0, 0.0, 1.0]) if quat._is_torch(positions) else np.array([1.0, 0.0, 1.0]))
    return theta, origin


def to_window(positions, rotations, theta, origin):
    """Express global (..., T, J, 3) positions and (..., T, J, 4) rotations in the window frame (θ, origin)."""
    inv = yaw_quat(-theta)[..., None, None, :]
    p = quat.mul_vec(inv, positions - origin[..., None, None, :])
    q = quat.mul(inv + rotations * 0, rotations)
    return p, q


def from_window(positions, rotations, theta, origin):
    """Inverse of :func:`to_window`."""
    fwd = yaw_quat(theta)[..., None, None, :]
    p = quat.mul_vec(fwd, positions) + origin[..., None, None, :]
    return p, quat.mul(fwd + rotations * 0, rotations)


def pose_features(positions, rotations, spec: BoundSpec):
    """Window-frame positions (..., T, J, 3) and rotations (..., T, J, 4) -> dict of per-frame features:
    ``rel_pos`` (..., T, P, 3), ``velocity`` (..., T, P, 3) (first frame: 0), ``rot6d`` (..., T, J, 6)."""
    P = spec.position_joints
    pos = positions[..., P, :]
    rel = pos - positions[..., :, :1, :]
    vel = pos[..., 1:, :, :] - pos[..., :-1, :, :]
    vel = quat._cat([vel[..., :1, :, :] * 0, vel], axis=-3)
    return {"rel_pos": rel, "velocity": vel, "rot6d": quat.to_6d(rotations)}


def style_features(positions, rotations, spec: BoundSpec):
    """Style-clip features per frame, root-local (each frame in its own facing frame): joint velocities (J, 3),
    positions relative to the root (J, 3) and rotations in 6D (J, 6), flattened to (..., T, 12·J)."""
    theta = heading_angle(spec.facing(positions))  # (..., T)
    inv = yaw_quat(-theta)[..., None, :]
    vel = positions[..., 1:, :, :] - positions[..., :-1, :, :]
    vel = quat._cat([vel[..., :1, :, :], vel], axis=-3)
    root = positions[..., :, :1, :]
    feats = [quat.mul_vec(inv, vel), quat.mul_vec(inv, positions - root), quat.to_6d(quat.mul(inv + rotations * 0, rotations))]
    out = quat._cat(feats, axis=-1)
    return out.reshape(*out.shape[:-2], -1)
