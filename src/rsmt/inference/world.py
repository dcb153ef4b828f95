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
from rsmt.motion.ik import leg_chains, two_bone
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


def _bilinear(f, n: int, m: int) -> np.ndarray:
    """The (n·m, k) map M of a bilinear f: f(a, b) = vec(a bᵀ) @ M for a (n,), b (m,)."""
    ea, eb = np.eye(n), np.eye(m)
    return np.stack([np.asarray(f(ea[i], eb[j]), dtype=np.float64) for i in range(n) for j in range(m)])


def _outer(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """vec(a bᵀ) (..., n·m) of a (..., n) and b (..., m): with :func:`_bilinear`'s maps, products as one matmul."""
    return (a[..., :, None] * b[..., None, :]).flatten(-2)


def _rotation_maps(vectors: np.ndarray) -> np.ndarray:
    """(n, 16, 3): ``vec(q qᵀ) @ M[i]`` is the unit quaternion q's rotation of the constant vectors[i] (q v q*)."""
    turn = lambda v: lambda a, b: quat.mul(quat.mul(a, np.r_[0.0, v]), b * [1, -1, -1, -1])[1:]  # noqa: E731
    maps = [_bilinear(turn(v), 4, 4) for v in np.asarray(vectors, dtype=np.float64).reshape(-1, 3)]
    return np.stack(maps) if maps else np.zeros((0, 16, 3))


def _rotate(q: torch.Tensor, maps: torch.Tensor) -> torch.Tensor:
    """q (B, n, 4) rotating the constant vectors of ``maps`` (n, 16, 3) (:func:`_rotation_maps`) -> (B, n, 3)."""
    return (_outer(q, q)[..., None, :] @ maps.to(q.dtype)).squeeze(-2)


class LegSolve(nn.Module):
    """The per-frame world pose with each leg solved onto its predicted ankle, as the engine's transitions are
    (docs/design.md §3.3): knee and ankle by two-bone IK (:func:`rsmt.motion.ik.two_bone`), the hip's and
    knee's rotations turned onto the new bones, the ankle's and those of the joints under it along their predicted
    longest child bones, and the joints under the ankle placed by the skeleton's offsets. Positions (B, J, 3) and
    rotations (B, J, 4), window frame. All legs at once, the quaternion products as constant bilinear maps and the
    writes as one gather per generation, so that the step graph gets the same operations however many legs."""

    def __init__(self, parents, offsets, feet):
        super().__init__()
        parents = [int(p) for p in parents]
        J = len(parents)
        legs = leg_chains(parents, list(feet))
        # a hip joint that two legs share cannot turn onto both thighs: such legs keep their predicted rotations
        legs = [leg for leg in legs if sum(other[0] == leg[0] for other in legs) == 1]
        offsets = np.asarray(offsets, dtype=np.float64)
        lengths = np.linalg.norm(offsets, axis=-1)
        kids = [[c for c in range(J) if parents[c] == j] for j in range(J)]
        hips, knees, ankles = ([leg[i] for leg in legs] for i in range(3))
        below, level = [], [c for a in ankles for c in kids[a]]  # under the ankles, a generation at a time
        while level:
            below.append(level)
            level = [c for j in level for c in kids[j]]
        # the ankles and the joints under them with children, each along its longest child (the ankle's: the toe)
        toed = [j for j in ankles + [j for g in below for j in g] if kids[j]]
        toes = [max(kids[j], key=lambda c: float(lengths[c])) for j in toed]
        self._joints = sorted({*hips, *knees, *ankles, *(j for g in below for j in g)})
        self.levels = len(below)

        def order(replaced):  # gather index of cat([x, new], 1): the k-th replaced joint from J + k
            out = list(range(J))
            for k, j in enumerate(replaced):
                out[j] = J + k
            return torch.tensor(out, dtype=torch.long)

        idx = lambda x: torch.tensor(x, dtype=torch.long)  # noqa: E731
        f32 = lambda x: torch.from_numpy(np.ascontiguousarray(x, dtype=np.float32))  # noqa: E731
        aimed = hips + knees + toed
        buffers = {"hips": idx(hips), "knees": idx(knees), "ankles": idx(ankles), "toes": idx(toes),
                   "toed": idx(toed), "aimed": idx(aimed), "solved_order": order(knees + ankles),
                   "aimed_order": order(aimed),
                   "aim_maps": f32(_rotation_maps(offsets[knees + ankles + toes])),
                   "thigh": f32(lengths[knees])[:, None], "shin": f32(lengths[ankles])[:, None],
                   "cross_map": f32(_bilinear(np.cross, 3, 3)), "mul_map": f32(_bilinear(quat.mul, 4, 4)),
                   "identity": f32([1.0, 0.0, 0.0, 0.0])}
        for g, level in enumerate(below):
            buffers.update({f"below_parents_{g}": idx([parents[j] for j in level]), f"below_order_{g}": order(level),
                            f"below_maps_{g}": f32(_rotation_maps(offsets[level]))})
        for name, value in buffers.items():
            self.register_buffer(name, value)

    def joints(self) -> list[int]:
        """The joints whose position or rotation the solve changes."""
        return list(self._joints)

    def _aim(self, q: torch.Tensor, maps: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        """The rotations q (B, n, 4) turned by the shortest arcs that take their bones (the constant vectors of
        ``maps``, rotated by q) onto the directions of ``target`` (B, n, 3); branch-free, antiparallel bones keep q."""
        a = F.normalize(_rotate(q, maps), dim=-1, eps=1e-8)
        b = F.normalize(target.to(a.dtype), dim=-1, eps=1e-8)
        w = 1.0 + (a * b).sum(-1, keepdim=True)
        arc = F.normalize(torch.cat([w, _outer(a, b) @ self.cross_map.to(a.dtype)], -1), dim=-1, eps=1e-8)
        arc = torch.where(w < 1e-6, self.identity.to(a.dtype), arc)
        return F.normalize(_outer(arc, q) @ self.mul_map.to(a.dtype), dim=-1, eps=1e-8)

    def forward(self, positions: torch.Tensor, rotations: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        p, q = positions, rotations
        pick = lambda x, i: x.index_select(1, i)  # noqa: E731
        put = lambda x, new, order: torch.cat([x, new.to(x.dtype)], 1).index_select(1, order)  # noqa: E731
        hip = pick(p, self.hips)
        knee, ankle = two_bone(hip, pick(p, self.knees), pick(p, self.ankles), self.thigh, self.shin)
        # the hips onto the new thighs, the knees onto the new shins, the ankles and the joints under them along
        # their predicted longest child bones (as the bone projection sets them)
        bones = torch.cat([knee - hip, ankle - knee, pick(p, self.toes) - pick(p, self.toed)], 1)
        q = put(q, self._aim(pick(q, self.aimed), self.aim_maps, bones), self.aimed_order)
        p = put(p, torch.cat([knee, ankle], 1), self.solved_order)
        for g in range(self.levels):
            up = getattr(self, f"below_parents_{g}")
            new = pick(p, up) + _rotate(pick(q, up), getattr(self, f"below_maps_{g}")).to(p.dtype)
            p = put(p, new, getattr(self, f"below_order_{g}"))
        return p, q


class WorldPose(nn.Module):
    def __init__(self, parents, offsets, position_joints, feet=()):
        super().__init__()
        # with the spec's feet: the legs solved onto their predicted ankles (LegSolve), as the transitions are
        legs = LegSolve(parents, offsets, feet) if len(feet) else None
        self.legs = legs if legs is not None and len(legs.hips) else None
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
        local, q = self.local_positions(pos, mats), self.quaternions(mats)
        if self.legs is not None:  # in the window frame, where the coordinates are small
            local, q = self.legs(local, q)
        return torch.baddbmm(origin[:, None], local, yaw.transpose(1, 2)), q @ yaw_quat.transpose(1, 2)
