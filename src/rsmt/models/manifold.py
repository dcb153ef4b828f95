"""The motion manifold (docs/design.md §3, supplemental §1.1): a conditional VAE whose decoder is a phase-gated
mixture of experts. Given the current pose, a latent z, the next phase and the next root motion, it produces the next
pose.

Pose state per frame (window frame, see :mod:`rsmt.data.features`): ``pos`` (B, P, 3) global positions of the
position-represented joints (index 0 = root), ``vel`` (B, P, 3) their last per-frame displacement, ``rot6d`` (B, J, 6)
global rotations of all joints. Network inputs are z-scored with the cache's statistics (buffers of the module, so they
travel with the checkpoint).

Sizes: ``paper`` = supplemental §1.1 (encoder 3 × 256 ELU → 32-d latent; gating 3 × 128, dropout 0.3, on [next phase,
z]; 8 experts of 3 linear layers, hidden 512, ELU, z concatenated before every layer). ``small`` = the same code with
smaller experts. ``use_phase=False`` is the ablation "w/o phase" (the authors' CVAE): the gating sees z only.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from rsmt.motion import quat
from rsmt.motion.ik import SOFT_ZONE, leg_chains, two_bone  # noqa: F401 (SOFT_ZONE: the projection's zone)
from rsmt.motion.skeleton import fk_levels, fk_positions

PHASE_DIM = 20  # 10 channels × (A·cos, A·sin)
STD_FLOOR = {"rel_pos": 1.0, "velocity": 0.1, "rot6d": 0.05}  # cm, cm/frame, unitless


@dataclass
class ManifoldConfig:
    size: str = "small"
    latent: int = 32
    encoder_hidden: int = 256
    gating_hidden: int = 128
    gating_dropout: float = 0.3
    experts: int = 8
    expert_hidden: int = 256
    use_phase: bool = True
    phase_dim: int = PHASE_DIM
    num_joints: int = 0  # J, filled from the data
    num_position_joints: int = 0  # P, filled from the data

    @classmethod
    def preset(cls, size: str, **kw) -> "ManifoldConfig":
        sizes = {"paper": dict(expert_hidden=512), "small": dict(expert_hidden=256)}
        if size not in sizes:
            raise ValueError(f"unknown manifold config {size!r} (known: {', '.join(sizes)})")
        return cls(size=size, **{**sizes[size], **kw})

    def to_json(self) -> dict:
        return asdict(self)


class MixtureLinear(nn.Module):
    """A linear layer whose weights are a per-sample blend of ``experts`` weight sets: y = x (Σ c_k W_k) + Σ c_k b_k.

    Computed as one matrix product of x with all experts' weights (biases added in the same GEMM) followed by the
    weighted sum over experts as a batched (1 × E) @ (E × out) product. That equals the blend and is cheaper at every
    batch size: at batch 1 both read all E weight sets (the blend also writes and re-reads one), and at large batches
    the blend would build a per-sample (in × out) matrix (``benchmarks/speed.py`` measures both).
    """

    def __init__(self, experts: int, inp: int, out: int):
        super().__init__()
        self.experts, self.inp, self.out = experts, inp, out
        bound = 1.0 / np.sqrt(inp)
        self.weight = nn.Parameter(torch.empty(inp, experts * out).uniform_(-bound, bound))  # [W_1 | ... | W_E]
        self.bias = nn.Parameter(torch.zeros(experts, out))

    def forward(self, x: torch.Tensor, coeff: torch.Tensor) -> torch.Tensor:
        """x (B, in), coeff (B, E) -> (B, out)."""
        y = torch.addmm(self.bias.view(-1), x, self.weight).view(x.shape[0], self.experts, self.out)
        return (coeff[:, None] @ y)[:, 0]

    def blended(self, x: torch.Tensor, coeff: torch.Tensor) -> torch.Tensor:
        """The same output by building each sample's blended weights W = Σ c_k W_k explicitly (for comparison)."""
        w = torch.einsum("be,ieo->bio", coeff, self.weight.view(self.inp, self.experts, self.out))
        return (x[:, None] @ w)[:, 0] + coeff @ self.bias

    def expert(self, k: int) -> tuple[torch.Tensor, torch.Tensor]:
        """Weights (in, out) and bias (out,) of expert k."""
        return self.weight.view(self.inp, self.experts, self.out)[:, k], self.bias[k]


def mlp(sizes: list[int], act=nn.ELU, dropout: float = 0.0, last_act: bool = False) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
        if dropout > 0:
            layers.append(nn.Dropout(dropout))
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2 or last_act:
            layers.append(act())
    return nn.Sequential(*layers)


class PhaseManifold(nn.Module):
    def __init__(self, cfg: ManifoldConfig, stats: dict[str, np.ndarray] | None = None):
        super().__init__()
        if cfg.num_joints <= 0 or cfg.num_position_joints <= 0:
            raise ValueError("ManifoldConfig needs num_joints and num_position_joints from the data")
        self.cfg = cfg
        J, P, L = cfg.num_joints, cfg.num_position_joints, cfg.latent
        self.pose_dim = P * 6 + J * 6
        cond_dim = self.pose_dim + 9  # + next root velocity (3) and next root 6D rotation (6)
        out_dim = P * 3 + J * 6
        H = cfg.encoder_hidden
        self.encoder = mlp([2 * self.pose_dim, H, H, 2 * L])
        gate_in = L + (cfg.phase_dim if cfg.use_phase else 0)
        G = cfg.gating_hidden
        self.gating = nn.Sequential(
            nn.Linear(gate_in, G), nn.ELU(), nn.Dropout(cfg.gating_dropout),
            nn.Linear(G, G), nn.ELU(), nn.Dropout(cfg.gating_dropout),
            nn.Linear(G, cfg.experts))
        E, D = cfg.experts, cfg.expert_hidden
        self.experts = nn.ModuleList([MixtureLinear(E, cond_dim + L, D), MixtureLinear(E, D + L, D),
                                      MixtureLinear(E, D + L, out_dim)])
        with torch.no_grad():  # start near "keep the current velocity and rotation": a stable initial rollout
            self.experts[-1].weight.mul_(0.1)
        # normalisation statistics (z-scoring of inputs, de-normalisation of predicted velocities)
        s = stats or {}

        def buf(name, shape, default, floor=0.0):
            v = s.get(name)
            t = torch.as_tensor(np.asarray(v, dtype=np.float32)) if v is not None else torch.full(shape, default)
            self.register_buffer(name, t.reshape(shape).clone().clamp_min(floor))

        # std floors: nearly constant components (a joint's fixed axis) must not amplify small drifts by 1e6
        buf("rel_pos_mean", (P, 3), 0.0, -1e9), buf("rel_pos_std", (P, 3), 1.0, STD_FLOOR["rel_pos"])
        buf("velocity_mean", (P, 3), 0.0, -1e9), buf("velocity_std", (P, 3), 1.0, STD_FLOOR["velocity"])
        buf("rot6d_mean", (J, 6), 0.0, -1e9), buf("rot6d_std", (J, 6), 1.0, STD_FLOOR["rot6d"])
        # mean amplitude of each phase channel's vector: phases enter the networks divided by it
        buf("phase_scale", (cfg.phase_dim // 2,), 1.0, 1e-3)

    # --- features ----------------------------------------------------------------------------------------------------
    def pose_input(self, pos, vel, rot6d):
        """(B, P, 3), (B, P, 3), (B, J, 6) -> normalised (B, pose_dim)."""
        rel = pos - pos[:, :1]
        parts = [(rel - self.rel_pos_mean) / self.rel_pos_std, (vel - self.velocity_mean) / self.velocity_std,
                 (rot6d - self.rot6d_mean) / self.rot6d_std]
        return torch.cat([p.flatten(1) for p in parts], dim=1)

    def root_input(self, root_vel, root_rot6d):
        return torch.cat([(root_vel - self.velocity_mean[0]) / self.velocity_std[0],
                          (root_rot6d - self.rot6d_mean[0]) / self.rot6d_std[0]], dim=1)

    def scale_phase(self, phase: torch.Tensor) -> torch.Tensor:
        """(..., 2M) interleaved phase vectors -> divided by each channel's mean amplitude (≈ unit size)."""
        return phase / self.phase_scale.repeat_interleave(2)

    # --- networks ----------------------------------------------------------------------------------------------------
    def encode(self, cur: torch.Tensor, nxt: torch.Tensor):
        """Normalised pose inputs of frames t and t+1 -> (μ, log σ²), each (B, latent)."""
        mu, logvar = self.encoder(torch.cat([cur, nxt], dim=1)).chunk(2, dim=1)
        return mu, logvar

    def gate(self, z: torch.Tensor, next_phase: torch.Tensor | None) -> torch.Tensor:
        x = torch.cat([self.scale_phase(next_phase), z], dim=1) if self.cfg.use_phase else z
        return torch.softmax(self.gating(x), dim=1)

    def decode(self, cond: torch.Tensor, z: torch.Tensor, coeff: torch.Tensor) -> torch.Tensor:
        h = cond
        for i, layer in enumerate(self.experts):
            h = layer(torch.cat([h, z], dim=1), coeff)
            if i < len(self.experts) - 1:
                h = F.elu(h)
        return h

    def step(self, pos, vel, rot6d, z, next_phase, next_root_vel, next_root_rot6d, pose_in=None):
        """One frame: current state + z + next phase + next root motion -> next (pos, vel, rot6d).

        The root's velocity and rotation are the given root motion; the other joints integrate the predicted
        velocities (pos += v) and 6D deltas (rot6d += Δ). ``pose_in``: :meth:`pose_input` of the current state, when
        the caller has it already."""
        B, P, J = pos.shape[0], self.cfg.num_position_joints, self.cfg.num_joints
        pose_in = self.pose_input(pos, vel, rot6d) if pose_in is None else pose_in
        cond = torch.cat([pose_in, self.root_input(next_root_vel, next_root_rot6d)], dim=1)
        out = self.decode(cond, z, self.gate(z, next_phase))
        v = out[:, :P * 3].view(B, P, 3) * self.velocity_std + self.velocity_mean
        d6 = out[:, P * 3:].view(B, J, 6)
        v = torch.cat([next_root_vel[:, None], v[:, 1:]], dim=1)
        new_rot = torch.cat([next_root_rot6d[:, None], rot6d[:, 1:] + d6[:, 1:]], dim=1)
        return pos + v, v, new_rot

    def forward(self, pos, vel, rot6d, phase, noise: torch.Tensor | None = None, sample: bool = True):
        """Autoregressive reconstruction of a sequence (the training rollout).

        pos (B, T, P, 3), vel (B, T, P, 3), rot6d (B, T, J, 6), phase (B, T, 20): ground truth; frames 0 and 1 seed
        the rollout, frames 2..T−1 are predicted from the model's own previous outputs, with z from the encoder on
        (predicted frame t, true frame t+1). Returns predicted (pos, vel, rot6d) for frames 2..T−1 and the KL term.
        """
        T = pos.shape[1]
        cur = (pos[:, 1], vel[:, 1], rot6d[:, 1])
        outs, kl = [], 0.0
        for t in range(1, T - 1):
            cur_in = self.pose_input(*cur)
            mu, logvar = self.encode(cur_in, self.pose_input(pos[:, t + 1], vel[:, t + 1], rot6d[:, t + 1]))
            if sample:
                eps = torch.randn_like(mu) if noise is None else noise[:, t]
                z = mu + torch.exp(0.5 * logvar) * eps
            else:
                z = mu
            kl = kl + (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp()).sum(1)).mean()
            cur = self.step(*cur, z, phase[:, t + 1], vel[:, t + 1, 0], rot6d[:, t + 1, 0], pose_in=cur_in)
            outs.append(cur)
        stacked = [torch.stack(x, dim=1) for x in zip(*outs)]
        return stacked[0], stacked[1], stacked[2], kl / (T - 2)


def from_config(config: dict) -> PhaseManifold:
    """The (untrained) manifold a saved ``kind: manifold`` config describes (:func:`rsmt.checkpoint.load`)."""
    return PhaseManifold(ManifoldConfig(**config["model"]))


# --- skeleton-side post-processing shared by training and inference ------------------------------------------------



class SkeletonOps(nn.Module):
    """FK for rotation-represented joints and bone-length projection, on (..., J, ·) window-frame tensors. ``feet``
    (the spec's foot joints): the projection keeps each leg's ankle where it was predicted (:meth:`project_bones`)."""

    def __init__(self, parents: np.ndarray, offsets: np.ndarray, position_joints: list[int], feet=()):
        super().__init__()
        self.parents = [int(p) for p in parents]
        self.legs = leg_chains(self.parents, list(feet))
        self._knee_of = {k: (h, a) for h, k, a in self.legs}
        self.position_joints = list(position_joints)
        self.rotation_joints = [j for j in range(len(self.parents)) if j not in set(position_joints)]
        self.register_buffer("offsets", torch.as_tensor(np.asarray(offsets, dtype=np.float32)))
        lengths = np.linalg.norm(offsets, axis=-1)
        self.register_buffer("lengths", torch.as_tensor(lengths.astype(np.float32)))
        self.mean_bone_length = float(lengths[1:].mean())
        # rotation-represented joints grouped by depth among themselves: one batched FK op per level
        self.levels = fk_levels(self.parents, self.position_joints)

    def full_positions(self, pos_p: torch.Tensor, rot6d: torch.Tensor) -> torch.Tensor:
        """(..., P, 3) predicted positions + (..., J, 6) rotations -> (..., J, 3): rotation-represented joints from FK
        (:func:`rsmt.motion.skeleton.fk_positions`: p_j = p_parent + R_parent · offset_j, parents first)."""
        mats = quat.matrix_from_6d(rot6d)

        def bone(joints, par):
            return (mats[..., par, :, :] @ self.offsets[joints][..., None])[..., 0]

        return fk_positions(pos_p, bone, self.parents, self.position_joints, self.levels)

    def project_bones(self, positions: torch.Tensor, keep_ankles: bool = True) -> torch.Tensor:
        """Give every bone the skeleton's length (docs/design.md §3.3). Parents first, each joint is moved along its
        predicted bone, except, with ``keep_ankles``, the legs of :attr:`legs`: their knee and ankle come from
        two-bone IK, so that the ankle stays where it was predicted (a planted foot stays planted) as far as the leg
        reaches short of its last :data:`rsmt.motion.ik.SOFT_ZONE` (soft IK), and the knee bends in the plane of the hip, the ankle
        and the predicted knee. The ankle's own children then follow it as the other joints follow theirs."""
        out: list[torch.Tensor | None] = [positions[..., 0, :]] + [None] * (len(self.parents) - 1)
        for j in range(1, len(self.parents)):
            if out[j] is not None:  # an ankle, placed with its knee
                continue
            p = self.parents[j]
            if keep_ankles and j in self._knee_of:
                h, a = self._knee_of[j]
                out[j], out[a] = two_bone(out[h], positions[..., j, :], positions[..., a, :], self.lengths[j],
                                          self.lengths[a])
                continue
            d = positions[..., j, :] - positions[..., p, :]
            d = d / d.norm(dim=-1, keepdim=True).clamp_min(1e-8) * self.lengths[j]
            out[j] = out[p] + d
        return torch.stack(out, dim=-2)
