"""Skeletons (topology + rest offsets, read from data) and forward / inverse kinematics.

Forward kinematics convention: joint j's global rotation is ``G_j = G_parent ⊗ L_j`` and its global position is
``p_j = p_parent + G_parent · offset_j``; the root's position is the per-frame root translation. Arrays are
``(..., J, 4)`` local quaternions and ``(..., 3)`` root positions; numpy or torch.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rsmt.errors import SkeletonError
from rsmt.motion import quat


@dataclass
class Skeleton:
    names: list[str]
    parents: np.ndarray  # (J,) int, parents[j] < j, -1 for the root (joint 0)
    offsets: np.ndarray  # (J, 3) rest-pose bone vectors in the parent's frame
    end_sites: dict[int, np.ndarray] = field(default_factory=dict)

    def __post_init__(self):
        self.parents = np.asarray(self.parents, dtype=int)
        self.offsets = np.asarray(self.offsets, dtype=np.float64)
        if self.parents[0] != -1 or any(p >= j or p < 0 for j, p in enumerate(self.parents) if j > 0):
            raise SkeletonError("joints must be listed parents-first with a single root at index 0")

    @property
    def num_joints(self) -> int:
        return len(self.names)

    def index(self, name: str) -> int:
        try:
            return self.names.index(name)
        except ValueError:
            raise SkeletonError(f"skeleton has no joint {name!r}") from None

    def indices(self, names) -> list[int]:
        return [self.index(n) for n in names]

    def children(self, j: int) -> list[int]:
        return [int(c) for c in np.flatnonzero(self.parents == j)]

    def bone_lengths(self) -> np.ndarray:
        """(J,) length of each joint's offset (0 for the root)."""
        lengths = np.linalg.norm(self.offsets, axis=-1)
        lengths[0] = 0.0
        return lengths

    def same_topology(self, other: "Skeleton") -> bool:
        return self.names == other.names and np.array_equal(self.parents, other.parents)

    def to_json(self) -> dict:
        return {"names": self.names, "parents": self.parents.tolist(), "offsets": self.offsets.tolist(),
                "end_sites": {str(k): np.asarray(v).tolist() for k, v in self.end_sites.items()}}

    @classmethod
    def from_json(cls, d: dict) -> "Skeleton":
        return cls(list(d["names"]), np.array(d["parents"]), np.array(d["offsets"]),
                   {int(k): np.array(v) for k, v in d.get("end_sites", {}).items()})

    def subset(self, keep: list[int]) -> "Skeleton":
        """The skeleton restricted to ``keep`` (parents-first, includes the new root); offsets of kept joints whose
        parent is dropped are composed with the dropped chain's offsets (valid for rest pose only)."""
        remap = {old: new for new, old in enumerate(keep)}
        parents, offsets = [], []
        for old in keep:
            p, off = int(self.parents[old]), self.offsets[old].copy()
            while p >= 0 and p not in remap:
                off = off + self.offsets[p]
                p = int(self.parents[p])
            parents.append(remap.get(p, -1))
            offsets.append(off if p >= 0 else np.zeros(3))
        ends = {remap[j]: v for j, v in self.end_sites.items() if j in remap}
        return Skeleton([self.names[j] for j in keep], np.array(parents), np.array(offsets), ends)


def fk_levels(parents, position_joints) -> list[list[int]]:
    """The joints outside ``position_joints``, grouped by their depth below the nearest position joint (parents
    first): the order in which :func:`fk_positions` places them, one batched operation per group."""
    parents = [int(p) for p in parents]
    known = set(int(j) for j in position_joints)
    levels: list[list[int]] = []
    depth: dict[int, int] = {}
    for j in range(len(parents)):
        if j in known:
            continue
        p = parents[j]
        if p < 0:
            raise ValueError("the root must be a position-represented joint")
        depth[j] = depth[p] + 1 if p in depth else 0
        while len(levels) <= depth[j]:
            levels.append([])
        levels[depth[j]].append(j)
    return levels


def fk_positions(known, bone, parents, position_joints, levels=None):
    """Forward kinematics of positions, the one of the package: ``p_j = p_parent + bone_j`` for every joint outside
    ``position_joints``, parents first, where ``bone(joints, their parents)`` returns (..., n, ·) the bone vectors
    ``G_parent · offset_j`` of those joints and ``known`` (..., P, ·) the positions of ``position_joints``. numpy or
    torch; the last axis is 3 for positions (any size: a linear map's rows, see ``WorldPose``). Returns (..., J, ·).
    ``levels``: :func:`fk_levels` of the same joints, when the caller has it already."""
    parents = [int(p) for p in parents]
    levels = fk_levels(parents, position_joints) if levels is None else levels
    shape = (*known.shape[:-2], len(parents), known.shape[-1])
    out = known.new_zeros(shape) if quat._is_torch(known) else np.zeros(shape, dtype=known.dtype)
    out[..., list(position_joints), :] = known
    for level in levels:
        par = [parents[j] for j in level]
        out[..., level, :] = out[..., par, :] + bone(level, par)
    return out


def fk(local_rot, root_pos, skeleton: Skeleton):
    """Forward kinematics. local_rot (..., J, 4), root_pos (..., 3) -> global rotations (..., J, 4), positions (..., J, 3)."""
    offsets = skeleton.offsets
    if quat._is_torch(local_rot):
        import torch

        offsets = torch.as_tensor(offsets, dtype=local_rot.dtype, device=local_rot.device)
        root = root_pos.to(torch.promote_types(root_pos.dtype, local_rot.dtype))
    else:
        root = np.asarray(root_pos).astype(np.result_type(root_pos, local_rot, offsets))
    g_rot = [local_rot[..., 0, :]]
    for j in range(1, skeleton.num_joints):
        g_rot.append(quat.mul(g_rot[skeleton.parents[j]], local_rot[..., j, :]))
    g_rot = quat._stack(g_rot, axis=-2)
    zero = root[..., None, :] * 0  # the offsets broadcast to the frames

    def bone(joints, par):
        return quat.mul_vec(g_rot[..., par, :], offsets[joints] + zero)

    return g_rot, fk_positions(root[..., None, :], bone, skeleton.parents, [0])


def global_to_local(global_rot, skeleton: Skeleton):
    """Inverse of the rotation half of FK: (..., J, 4) global -> (..., J, 4) local."""
    parent_rot = global_rot[..., np.maximum(skeleton.parents, 0), :]
    local = quat.inv_mul(parent_rot, global_rot)
    root = global_rot[..., :1, :]
    return quat._cat([root, local[..., 1:, :]], axis=-2)


def ik(positions, global_rot_hint, skeleton: Skeleton):
    """Inverse kinematics from global joint positions: local rotations that reproduce ``positions`` by FK.

    positions (..., J, 3), global_rot_hint (..., J, 4) (e.g. predicted rotations) -> local rotations (..., J, 4),
    root positions (..., 3). A joint with one child is rotated by the shortest arc from the hint so that its bone points
    at the child (the hint keeps the twist); a joint with several children gets the least-squares (Kabsch) rotation
    over all its child bones, or the one-child rule when their offsets are collinear; a leaf keeps the hint. Bone
    lengths come from the skeleton, so only directions matter.
    """
    J = skeleton.num_joints
    offsets = skeleton.offsets
    if quat._is_torch(positions):
        import torch

        offsets = torch.as_tensor(offsets, dtype=positions.dtype, device=positions.device)
    g_rot = [None] * J
    for j in range(J):
        kids = skeleton.children(j)
        kids = [c for c in kids if np.linalg.norm(skeleton.offsets[c]) > 1e-6]
        hint = global_rot_hint[..., j, :]
        if not kids:
            g_rot[j] = hint
            continue
        # shortest arc from the hint aiming the (longest) child bone: exact for one child or collinear children
        c = max(kids, key=lambda k: np.linalg.norm(skeleton.offsets[k]))
        cur = quat.mul_vec(hint, offsets[c] + positions[..., j, :] * 0)
        aimed = quat.normalize(quat.mul(quat.between(cur, positions[..., c, :] - positions[..., j, :]), hint))
        rest_dirs = skeleton.offsets[kids] / np.linalg.norm(skeleton.offsets[kids], axis=-1, keepdims=True)
        if np.linalg.matrix_rank(rest_dirs, tol=1e-6) < 2:  # one child, or collinear ones: the one-bone rule,
            g_rot[j] = aimed  # decided from the skeleton, so no degenerate SVD enters the graph (finite gradients)
        else:
            rest = quat._stack([offsets[c] + positions[..., j, :] * 0 for c in kids], axis=-2)  # (..., K, 3)
            want = quat._stack([positions[..., c, :] - positions[..., j, :] for c in kids], axis=-2)
            g_rot[j] = _kabsch(rest, want, aimed)
    g = quat._stack(g_rot, axis=-2)
    return global_to_local(g, skeleton), positions[..., 0, :]


def _kabsch(a, b, hint):
    """Rotation R (as a quaternion) minimising Σ |R a_k − b_k|², (..., K, 3) each; falls back to the hint if degenerate."""
    xp = quat._xp(a)
    h = xp.swapaxes(a, -1, -2) @ b if not quat._is_torch(a) else a.transpose(-1, -2) @ b  # (..., 3, 3) = Σ a bᵀ
    u, s, vt = xp.linalg.svd(h)
    v = xp.swapaxes(vt, -1, -2) if not quat._is_torch(a) else vt.transpose(-1, -2)
    ut = xp.swapaxes(u, -1, -2) if not quat._is_torch(a) else u.transpose(-1, -2)
    d = xp.linalg.det(v @ ut)
    if quat._is_torch(a):
        import torch

        diag = torch.ones(*d.shape, 3, dtype=a.dtype, device=a.device)
        diag[..., 2] = torch.sign(d)
        r = v @ torch.diag_embed(diag) @ ut
    else:
        diag = np.ones((*d.shape, 3))
        diag[..., 2] = np.sign(d)
        r = v @ (diag[..., :, None] * np.eye(3)) @ ut
    q = quat.from_matrix(r)
    ok = (s[..., 1] > 1e-9 * (s[..., 0] + 1e-12))[..., None]
    return xp.where(ok, q, hint)
