"""The retargeter's feet: ankles pinned by two-bone IK (:mod:`rsmt.motion.ik`) on the source's contact frames
(:func:`rsmt.motion.contacts.planted`), feet lifted onto the floor, and the smoothing of those corrections.
"""

from __future__ import annotations

import numpy as np

from rsmt.motion import quat
from rsmt.motion.humanoid import SIDES, HumanoidMap, _path
from rsmt.motion.ik import two_bone
from rsmt.motion.motion import Motion
from rsmt.motion.skeleton import Skeleton, global_to_local

UP = np.array([0.0, 1.0, 0.0])


def with_world_rotations(motion: Motion, g_rot: np.ndarray) -> Motion:
    """``motion`` with its joints' world rotations set to ``g_rot`` (F, J, 4): the same root path, rate and meta."""
    sk = motion.skeleton
    local = quat.unroll(quat.normalize(global_to_local(g_rot, sk)))
    return Motion(sk, local, motion.root_positions, motion.fps, dict(motion.meta))


def raise_ankle(sk: Skeleton, g_rot, pos, leg: tuple[int, int, int], deficit: np.ndarray) -> None:
    """Raise the ankle of ``leg`` (hip, knee, ankle) by ``deficit`` (F,) by two-bone IK (world rotations, in place)."""
    h, k, a = leg
    _two_bone_ik(sk, g_rot, pos, h, k, a, pos[:, a] + deficit[:, None] * UP)


def lift_feet(motion: Motion, roles: HumanoidMap, ankle_floor: float, toe_floor: float | None,
              tolerance: float = 0.01) -> Motion:
    """Each leg lifted (two-bone IK, the foot's rotation kept) on the frames where its ankle or toe would be lower
    than ``ankle_floor`` / ``toe_floor`` by more than ``tolerance`` × leg length: generated motion whose feet dig
    into the floor (a model's, not a capture's) keeps them on it."""
    sk = motion.skeleton
    g_rot, pos = motion.fk()
    tol = tolerance * roles.leg_length()
    lifted = False
    for side in SIDES:
        h, k, a = (roles.joints[f"{side}_{r}"] for r in ("hip", "knee", "ankle"))
        deficit = ankle_floor - pos[:, a, 1]
        t = roles.joints.get(f"{side}_toe")
        if t is not None and toe_floor is not None:
            deficit = np.maximum(deficit, toe_floor - pos[:, t, 1])
        deficit = np.maximum(deficit - tol, 0.0)
        if deficit.max() <= 0:
            continue
        deficit = _smooth_max(deficit, 2)
        raise_ankle(sk, g_rot, pos, (h, k, a), deficit)
        lifted = True
    if not lifted:
        return motion
    return with_world_rotations(motion, g_rot)


def ankle_height(motion: Motion, roles: HumanoidMap, joint: str = "ankle") -> float:
    """The ankles' (or toes') height over the floor when the feet are down (5th percentile over the clip, mean of
    both sides)."""
    pos = motion.positions()
    return float(np.mean([np.percentile(pos[:, roles.joints[f"{s}_{joint}"], 1], 5) for s in SIDES]))


def _runs(mask: np.ndarray):
    idx = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    return list(zip(idx[::2], idx[1::2]))


def _smooth(x: np.ndarray, r: int) -> np.ndarray:
    """A ±r-frame moving average (edges held)."""
    pad = np.pad(x, r, mode="edge")
    return np.convolve(pad, np.ones(2 * r + 1) / (2 * r + 1), mode="valid")


def _smooth_max(x: np.ndarray, r: int) -> np.ndarray:
    """A running maximum over ±r frames, then a ±r moving average (no steps where a correction starts)."""
    pad = np.pad(x, r, mode="edge")
    m = np.max(np.stack([pad[i:i + len(x)] for i in range(2 * r + 1)]), axis=0)
    pad = np.pad(m, r, mode="edge")
    return np.convolve(pad, np.ones(2 * r + 1) / (2 * r + 1), mode="valid")


def _two_bone_ik(sk: Skeleton, g_rot, pos, h: int, k: int, a: int, target, forward=None) -> None:
    """Turn the hip–knee and knee–ankle parts of the leg (world rotations, in place) so that the ankle reaches
    ``target`` (F, 3) where it can; the ankle keeps its world rotation, the knee its bend plane (nudged towards
    ``forward``, the foot's direction, so that a straight leg bends the way the toes point)."""
    H, K, A = pos[:, h], pos[:, k], pos[:, a]
    l1, l2 = np.linalg.norm(K - H, axis=-1, keepdims=True), np.linalg.norm(A - K, axis=-1, keepdims=True)
    K2, A2 = two_bone(H, K, target, l1, l2, soft=0.0, bend=forward)
    kh = K - H
    r1 = quat.between(kh, K2 - H)
    upper = _path(sk, h, k)[:-1]
    lower = _path(sk, k, a)[:-1]
    for j in upper:
        g_rot[:, j] = quat.normalize(quat.mul(r1, g_rot[:, j]))
    r2 = quat.between(quat.mul_vec(r1, A - K), A2 - K2)
    for j in lower:
        g_rot[:, j] = quat.normalize(quat.mul(r2, quat.mul(r1, g_rot[:, j])))
