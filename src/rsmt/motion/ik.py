"""Two-bone IK, the one solve that the model's bone projection, the world-pose step (both traced into the exported
graphs) and the retargeter's foot pinning share; numpy arrays and torch tensors alike, branch-free."""

from __future__ import annotations

import numpy as np

from rsmt.motion import quat
from rsmt.motion.quat import torch

SOFT_ZONE = 0.01  # the share of a leg's length over which its IK eases into full extension (soft IK)


def _norm(x):
    return x.norm(dim=-1, keepdim=True) if quat._is_torch(x) else np.linalg.norm(x, axis=-1, keepdims=True)


def _max(a, b):
    """Elementwise maximum of ``a`` and ``b`` (a number or an array/tensor broadcast against ``a``)."""
    if quat._is_torch(a):
        return torch.maximum(a, torch.as_tensor(b, dtype=a.dtype, device=a.device))
    return np.maximum(a, b)


def _min(a, b):
    if quat._is_torch(a):
        return torch.minimum(a, torch.as_tensor(b, dtype=a.dtype, device=a.device))
    return np.minimum(a, b)


def _perp(x, u):
    return x - quat._dot(x, u) * u


def two_bone(hip, knee, ankle, l1, l2, soft: float = SOFT_ZONE, bend=None):
    """(knee, ankle) positions (..., 3) of a leg with thigh ``l1`` and shin ``l2`` (scalars or (..., 1)) from ``hip``:
    the ankle at ``ankle`` where the leg reaches it, the knee in the plane of hip, ankle and ``knee``, on its side.

    ``soft``: within that share of full extension the reach eases towards the leg's length instead of meeting it,
    so that the knee does not snap straight (the ankle falls short by at most the zone); 0: the reach is clamped just
    short of full extension. ``bend`` (..., 3): a direction the knee is nudged towards by 5% of the thigh (the foot's
    forward, so that a straight leg bends the way the toes point). A knee on the hip-ankle line bends towards +z (the
    window frame's forward), or +x where the leg points along z."""
    xp = quat._xp(hip)
    v = ankle - hip
    d = _max(_norm(v), 1e-6)
    u = v / d
    d = _max(d, abs(l1 - l2) + 1e-3)
    if soft:
        zone = soft * (l1 + l2)
        start = l1 + l2 - zone
        d = xp.where(d > start, start + zone * (1 - xp.exp(-(d - start) / zone)), d)
    else:
        d = _min(d, (l1 + l2) * (1 - 1e-6))
    x = (l1 * l1 - l2 * l2 + d * d) / (2 * d)  # the knee's distance along u, then its distance off the line
    y = xp.sqrt(_max(l1 * l1 - x * x, 1e-8))
    side = _perp(knee - hip, u)
    if bend is not None:
        side = side + 0.05 * l1 * quat.normalize(_perp(bend, u))
    z, x1 = quat._unit_z(u), quat._unit_x(u)
    fallback = xp.where(xp.abs(u[..., 2:3]) < 0.9, z, x1)
    side = xp.where(_norm(side) > 1e-4, side, _perp(fallback, u))
    side = side / _max(_norm(side), 1e-8)
    return hip + u * x + side * y, hip + u * d


def leg_chains(parents: list[int], feet: list[int]) -> list[tuple[int, int, int]]:
    """(hip, knee, ankle) joint indices of each leg: the foot joints whose parent is not a foot joint are ankles, their
    parent the knee, its parent the hip (a leg whose knee would be the root is left out)."""
    out = []
    for a in feet:
        k = parents[a]
        if k in feet or k <= 0:
            continue
        out.append((parents[k], k, a))
    return out
