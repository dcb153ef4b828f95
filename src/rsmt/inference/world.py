"""The per-frame conversion of the engine's window-frame state to a world pose, as a few matrix products.

The state holds the positions of the position-represented joints and the 6D rotations of all joints in the
transition's window frame. :class:`WorldPose` turns it into world joint positions and rotations:

- forward kinematics of the rotation-represented joints, ``p_j = p_parent + R_parent · offset_j``, unrolled once (at
  construction) into one constant matrix: every joint is a position joint plus the bone vectors ``u_k = R_parent(k) ·
  offset_k`` on its way up to it, so ``p = FK · [p_P; u]`` for all joints at once (``FK`` is what the package's one
  forward kinematics, :func:`rsmt.motion.skeleton.fk_positions`, does to the unit vectors);
- the window frame's yaw and origin as a (3 × 3) rotation and a shift, and as the (4 × 4) matrix of the quaternion
  product ``q_yaw ⊗ q`` (both built once per transition by :meth:`WorldPose.frame`);
- 6D → matrix → quaternion with Shepperd's method, its four candidate quaternions as one (16 × 9) linear map.

It computes what ``SkeletonOps.full_positions``, ``quat.from_6d`` and ``features.from_window`` compute together (the
same values within float rounding, the same quaternion signs) in about a sixth of the tensor operations. The engine
(:class:`rsmt.inference.transition.Transition`) uses it in ``step()``; the exported step
(:class:`rsmt.export.fused.FusedStep`) folds the same conversion into constant maps built from it.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from rsmt.motion import quat
from rsmt.motion.skeleton import fk_positions


def _shepperd_map() -> tuple[np.ndarray, np.ndarray]:
    """(20, 9) matrix L and (20,) constant with ``L · vec(M) + const`` = Shepperd's four candidate quaternions
    (row-major (4, 4); candidate k's entry k is its pivot ``1 ± m00 ± m11 ± m22``, as in :func:`quat.from_matrix`)
    followed by the four pivots."""
    idx = {(i, j): 3 * i + j for i in range(3) for j in range(3)}
    rows = [  # candidate k, component c: {matrix entry: sign}
        [{(0, 0): 1, (1, 1): 1, (2, 2): 1}, {(2, 1): 1, (1, 2): -1}, {(0, 2): 1, (2, 0): -1}, {(1, 0): 1, (0, 1): -1}],
        [{(2, 1): 1, (1, 2): -1}, {(0, 0): 1, (1, 1): -1, (2, 2): -1}, {(1, 0): 1, (0, 1): 1}, {(0, 2): 1, (2, 0): 1}],
        [{(0, 2): 1, (2, 0): -1}, {(1, 0): 1, (0, 1): 1}, {(0, 0): -1, (1, 1): 1, (2, 2): -1}, {(2, 1): 1, (1, 2): 1}],
        [{(1, 0): 1, (0, 1): -1}, {(0, 2): 1, (2, 0): 1}, {(2, 1): 1, (1, 2): 1}, {(0, 0): -1, (1, 1): -1, (2, 2): 1}],
    ]
    L = np.zeros((20, 9), dtype=np.float32)
    for k, cand in enumerate(rows):
        for c, terms in enumerate(cand):
            for entry, sign in terms.items():
                L[4 * k + c, idx[entry]] = sign
    L[16:] = L[[0, 5, 10, 15]]  # the pivots again, contiguous (an argmax over a strided diagonal is slow)
    const = np.concatenate([np.eye(4).reshape(16), np.ones(4)]).astype(np.float32)
    return L, const


class WorldPose(nn.Module):
    def __init__(self, parents, offsets, position_joints):
        super().__init__()
        parents = [int(p) for p in parents]
        J = len(parents)
        pos_joints = [int(j) for j in position_joints]
        rot_joints = [j for j in range(J) if j not in set(pos_joints)]
        P, R = len(pos_joints), len(rot_joints)
        col = {j: P + i for i, j in enumerate(rot_joints)}
        # FK's rows: the forward kinematics of the unit vectors (position joint i = e_i, joint j's bone = e_col(j))
        unit = np.eye(P + R, dtype=np.float32)
        fk = fk_positions(unit[:P], lambda joints, par: unit[[col[j] for j in joints]], parents, pos_joints)
        offsets = np.asarray(offsets, dtype=np.float32)
        self.register_buffer("fk_t", torch.from_numpy(fk.T.copy()))  # (P + R, J)
        self.register_buffer("bone_parents", torch.tensor([parents[j] for j in rot_joints], dtype=torch.long))
        self.register_buffer("bone_offsets", torch.from_numpy(offsets[rot_joints][:, :, None].copy()))  # (R, 3, 1)
        L, const = _shepperd_map()
        self.register_buffer("shepperd", torch.from_numpy(L.T.copy()))  # (9, 20)
        self.register_buffer("shepperd_const", torch.from_numpy(const))

    @staticmethod
    def frame(theta: torch.Tensor, origin: torch.Tensor):
        """Window frame (θ (B,), origin (B, 3)) -> (yaw (B, 3, 3), yaw as a quaternion product (B, 4, 4), origin)."""
        c, s = torch.cos(theta), torch.sin(theta)
        z, o = torch.zeros_like(c), torch.ones_like(c)
        yaw = torch.stack([c, z, s, z, o, z, -s, z, c], dim=-1).view(-1, 3, 3)
        hc, hs = torch.cos(theta / 2), torch.sin(theta / 2)  # q_yaw = (hc, 0, hs, 0); q_yaw ⊗ q = Q · q
        quat = torch.stack([hc, z, -hs, z, z, hc, z, hs, hs, z, hc, z, z, -hs, z, hc], dim=-1).view(-1, 4, 4)
        return yaw, quat, origin

    def quaternions(self, mats: torch.Tensor) -> torch.Tensor:
        """(..., 3, 3) rotation matrices -> (..., 4) unit quaternions, w ≥ 0 (Shepperd, as ``quat.from_matrix``)."""
        lin = mats.flatten(-2) @ self.shepperd + self.shepperd_const
        best = lin[..., 16:].argmax(-1, keepdim=True)  # the candidate with the largest pivot is the safest
        q = torch.gather(lin[..., :16].unflatten(-1, (4, 4)), -2, best[..., None].expand(*best.shape, 4))[..., 0, :]
        q = F.normalize(q, dim=-1, eps=1e-8)
        return torch.where(q[..., :1] < 0, -q, q)

    def local_positions(self, pos: torch.Tensor, mats: torch.Tensor) -> torch.Tensor:
        """Window-frame positions (B, P, 3) of the position joints and rotation matrices (B, J, 3, 3) of all joints ->
        window-frame positions of all joints (B, J, 3): ``FK · [p_P; u]``."""
        bones = (mats[:, self.bone_parents] @ self.bone_offsets)[..., 0]  # (B, R, 3)
        # (B, 3, P + R) @ (P + R, J) runs as one (3B × (P + R)) @ ((P + R) × J) product; (J × ·) @ (B × · × 3) is slow
        return (torch.cat([pos, bones], dim=1).transpose(1, 2) @ self.fk_t).transpose(1, 2)

    def forward(self, pos: torch.Tensor, rot6d: torch.Tensor, yaw: torch.Tensor, yaw_quat: torch.Tensor,
                origin: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """pos (B, P, 3), rot6d (B, J, 6) window frame; the frame from :meth:`frame` -> world positions (B, J, 3) and
        rotations (B, J, 4) (w, x, y, z)."""
        mats = quat.matrix_from_6d(rot6d)  # (B, J, 3, 3)
        positions = torch.baddbmm(origin[:, None], self.local_positions(pos, mats), yaw.transpose(1, 2))
        rotations = self.quaternions(mats) @ yaw_quat.transpose(1, 2)
        return positions, rotations
