"""The per-frame step folded for deployment: :class:`FusedStep` and :class:`FusedPrepare`.

They compute what ``StyleSampler.step`` followed by ``WorldPose`` computes for one frame (the same function, equal
within float rounding), rearranged so that a graph runtime runs about 180 small operations per frame instead of about
300 in two graphs (counted after onnxruntime's own fusions). At batch 1 the step is a chain of tiny kernels, so every
operation removed is time saved:

- the input normalisations (the manifold's z-scoring and root-relative positions, the offset encoder's scale) are
  folded into the layer that reads them, the output de-normalisations (root velocity, joint velocities, the phase
  head's scales, 2π·dt) into the layer that writes them, and the PLU's slope into the next layer;
- what depends only on the transition is computed once by :class:`FusedPrepare`: the target code's contribution to the
  LSTM and the decoder, the attention query folded into the keys (``score = x · (W_qᵀ k) + b_q · k``), the target
  offset; what depends only on the frames remaining (the time-to-arrival embedding's contribution to three layers) is
  one table row;
- the recurrent core is its folded form (:mod:`rsmt.models.cores`; the LSTM's: its two matrix products one, its
  gates reordered so that one sigmoid covers three of them; the GRU's: its two products, the reset gate's part
  of the new gate kept apart);
- the world pose comes out of the same graph: forward kinematics, the cross product and Shepperd's quaternion
  candidates are constant linear maps of ``[a, b, a bᵀ]`` (a joint's two Gram-Schmidt columns and their outer
  product), then the window frame's yaw is one batched product for the positions and one for the quaternions (as the
  engine computes them, so the quaternion signs match).

Layers that int8 quantizes see inputs of one scale: the phase enters the networks divided by each channel's scale,
so the state carries it so, and the root rotation is z-scored explicitly (its folded weights would amplify the
rounding of an int8 input by up to 1/std).

State: ``pose`` (B, 3P + 6J + 3P) = positions of the position joints, 6D rotations of all joints, the position joints'
velocities, all in the window frame and flattened; ``phase`` (B, 2M), the phase vectors divided by the manifold's
per-channel scale (:attr:`FusedStep.phase_scale`); the recurrent core's state, one tensor per field of its state
(:mod:`rsmt.models.cores`; the LSTM's ``h`` and ``c``, the GRU's ``h``), zeros before the first frame. :attr:`FusedStep.state_names`
names them all. The graph returns the next state, then
world joint positions (B, J, 3) and rotations (B, J, 4, (w, x, y, z)), then (with attention) the state embedding's
attention weights (B, 1, T'). Like the exported step it runs without target noise and without the engine's
``height_pull``.
"""

from __future__ import annotations

import copy
import inspect
import math
from typing import NamedTuple

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from rsmt.data.runner import Pose, Runner, Window, recorded_style_strength
from rsmt.errors import RsmtError
from rsmt.inference.world import WorldPose, _shepperd_map
from rsmt.models.cores import frozen_linear as _linear
from rsmt.models.cores import spec_of
from rsmt.models.sampler import StyleEmbedding, StyleSampler, plu
from rsmt.motion import quat

PLU_ALPHA, PLU_C = (inspect.signature(plu).parameters[n].default for n in ("alpha", "c"))  # the model's PLU
EPS_DIR = 1e-6  # the phase update's clamp


def _affine(f, n: int) -> tuple[torch.Tensor, torch.Tensor]:
    """(W, b) with f(x) = W x + b for an affine f of (1, n) float64 rows: probed on the unit vectors."""
    b = f(torch.zeros(1, n, dtype=torch.float64))[0]
    cols = f(torch.eye(n, dtype=torch.float64)) - b
    return cols.T.contiguous(), b


def _plu_next(weight: torch.Tensor) -> torch.Tensor:
    """The weight of a linear layer reading a PLU, for reading u = clip(y) + β·y instead:
    plu(y) = (1 − α)·clip(y) + α·y = (1 − α)·u with β = α / (1 − α)."""
    return weight * (1 - PLU_ALPHA)


def _plu_u(y: torch.Tensor) -> torch.Tensor:
    return y.clamp(-PLU_C, PLU_C) + (PLU_ALPHA / (1 - PLU_ALPHA)) * y


def _normalize(x: torch.Tensor, eps: float) -> torch.Tensor:
    return x / x.norm(dim=-1, keepdim=True).clamp_min(eps)


def _unit(x: torch.Tensor) -> torch.Tensor:
    """Unit length for :func:`rsmt.motion.quat.gram_schmidt` in the graph: x / max(|x|, 1e-8), three graph operations
    (``quat.normalize``'s x / sqrt(x·x + 1e-16) takes five; the two agree to float rounding)."""
    return _normalize(x, 1e-8)


STEP_STATE = ("pose", "phase")  # the folded step's state before the recurrent core's


class _Style(nn.Module):
    """One style embedding per frame: proj, LayerNorm, FiLM, ELU, then (optionally) attention with the query folded
    into the prepared keys, ELU."""

    def __init__(self, emb: StyleEmbedding, proj_weight: torch.Tensor):
        super().__init__()
        self.use_attention = emb.use_attention
        self.channels = emb.channels
        self.proj = _linear(proj_weight, emb.proj.bias.double())

    def forward(self, x, extra, gamma, beta, keys=None, kbias=None, values=None):
        h = self.proj(x)
        if extra is not None:
            h = h + extra
        h = F.elu(F.layer_norm(h, (self.channels,)) * gamma + beta)
        if not self.use_attention:
            return h, None
        weights = torch.softmax(h.unsqueeze(1) @ keys + kbias, dim=-1)  # (B, 1, T')
        return F.elu(h + (weights @ values).reshape(-1, self.channels)), weights


class FusedStep(nn.Module):
    """One frame, folded (see the module docstring). Build it from an eval-mode sampler and the skeleton's
    :class:`WorldPose`; call it as ``(pose, phase, *recurrent state, tta, window_to_world, window_quat,
    window_origin, *constants)`` (the state in the order of :attr:`state_names`; the LSTM's: pose, phase, h, c) with
    the constants of :class:`FusedPrepare` in the order of :attr:`constant_names`."""

    def __init__(self, sampler: StyleSampler, world: WorldPose):
        super().__init__()
        s = copy.deepcopy(sampler).double().eval()  # fold in float64, store float32
        cfg, mf = s.cfg, s.manifold
        J, P, M, C, K, H = (cfg.num_joints, cfg.num_position_joints, cfg.phase_channels, cfg.style_channels,
                            cfg.code, cfg.lstm)
        self.J, self.P, self.M, self.H = J, P, M, H
        self.use_phase, self.use_attention = cfg.use_phase, cfg.use_attention
        self.tta_max = cfg.tta_max
        style = ["gamma", "beta"] + (["keys", "kbias", "values"] if self.use_attention else [])
        self.constant_names = ([f"s_{n}" for n in style] + [f"d_{n}" for n in style]
                               + ["lstm_bias", "dec1_bias", "target_offset"])
        n_pos, n_rot = 3 * P, 6 * J

        def unpack(pose):  # the state layout -> the manifold's (pos, vel, rot6d)
            pos, rot, vel = pose.split([n_pos, n_rot, n_pos], dim=1)
            return pos.reshape(-1, P, 3), vel.reshape(-1, P, 3), rot.reshape(-1, J, 6)

        with torch.no_grad():
            # z-scored pose input (root-relative positions, velocities, rotations): one affine map of the state
            A, a0 = _affine(lambda x: mf.pose_input(*unpack(x)), 6 * P + 6 * J)
            self.pose_norm = _linear(A, a0)
            se0, se2 = s.state_encoder[0], s.state_encoder[2]
            self.state_enc0 = _linear(se0.weight, se0.bias)
            self.state_enc2 = _linear(_plu_next(se2.weight), se2.bias)
            # the offset input [(target − pos)·scale, target rot − rot] = target_offset − pose·offset_scale; the
            # velocity entries are zero (scale 0, weights 0)
            scale = torch.cat([torch.full((n_pos,), cfg.offset_scale), torch.ones(n_rot), torch.zeros(n_pos)])
            self.register_buffer("offset_scale", scale.float())
            oe0, oe2 = s.offset_encoder[0], s.offset_encoder[2]
            self.offset_enc0 = _linear(torch.cat([oe0.weight, torch.zeros(oe0.weight.shape[0], n_pos).double()], 1),
                                       oe0.bias)
            self.offset_enc2 = _linear(_plu_next(oe2.weight), oe2.bias)
            self.state_style = _Style(s.state_style, _plu_next(s.state_style.proj.weight))
            # the recurrent core on [styled, offset code]; the target code's part and the bias come per transition
            core = spec_of(s.lstm)
            w_sty, w_tgt, w_off = core.folded.folding(s.lstm)[0].split([C, K, K], dim=1)
            self.lstm = core.folded(s.lstm, torch.cat([w_sty, _plu_next(w_off)], 1))
            self.core = core.name  # its CoreSpec's
            self.state_names = STEP_STATE + core.state_names
            # dec1 on [h, phase] (the state's phase is already divided by the channel scale)
            ph_rep = mf.phase_scale.repeat_interleave(2)
            self.phase_scale = ph_rep.float().tolist()
            parts = [H] + ([2 * M] if cfg.use_phase else []) + [K]
            w1 = s.dec1.weight.split(parts, dim=1)
            self.dec1 = _linear(torch.cat(w1[:-1], 1))
            self.dec2 = _linear(s.dec2.weight, s.dec2.bias)
            self.decoder_style = _Style(s.decoder_style, s.decoder_style.proj.weight)
            self.dec3 = _linear(s.dec3.weight, s.dec3.bias)
            # the output head: P̂·½ (in the state's phase units), Â raw (softplus, then ·½), angle 2π·F̂·dt,
            # root velocity normalised (the manifold's input) and in cm (the pose update), root 6D delta, z
            w_out, b_out = s.out.weight, s.out.bias
            sizes = s.out_sizes
            rows_w, rows_b = list(w_out.split(sizes, 0)), list(b_out.split(sizes, 0))
            vs, vm = mf.velocity_std[0], mf.velocity_mean[0]
            if cfg.use_phase:
                rows_w[0], rows_b[0] = rows_w[0] * 0.5, rows_b[0] * 0.5
                ang = 2 * math.pi / cfg.fps
                rows_w[2], rows_b[2] = rows_w[2] * ang, rows_b[2] * ang
            r = len(sizes) - 3  # root velocity's block
            rows_w.insert(r + 1, rows_w[r] * vs[:, None])
            rows_b.insert(r + 1, rows_b[r] * vs + vm)
            self.head_sizes = ([2 * M, M, M] if cfg.use_phase else []) + [3, 3, 6, cfg.latent]
            self.out = _linear(torch.cat(rows_w, 0), torch.cat(rows_b, 0))
            self.register_buffer("rot90", torch.tensor([[0.0, 1.0], [-1.0, 0.0]]))  # (d0, d1) @ R = (−d1, d0)
            self.register_buffer("root_rot_mean", mf.rot6d_mean[0].float())
            self.register_buffer("root_rot_inv_std", (1.0 / mf.rot6d_std[0]).float())
            # gating on [next phase, z]
            g0, g3, g6 = s.manifold.gating[0], s.manifold.gating[3], s.manifold.gating[6]
            self.gate0, self.gate1, self.gate2 = (_linear(g.weight, g.bias) for g in (g0, g3, g6))
            # experts: y = coeff @ (x W_all + b_all); the last one drops the root's rows (the root motion is the
            # head's) and writes velocities in cm/frame
            self.E = mf.cfg.experts
            ex = mf.experts
            self.expert_out = [ex[0].out, ex[1].out]
            self.expert0 = _linear(ex[0].weight.T, ex[0].bias.reshape(-1))
            self.expert1 = _linear(ex[1].weight.T, ex[1].bias.reshape(-1))
            w2 = ex[2].weight.view(ex[2].inp, self.E, ex[2].out)
            b2 = ex[2].bias.clone()
            vstd, vmean = mf.velocity_std.reshape(-1), mf.velocity_mean.reshape(-1)
            w2 = torch.cat([w2[..., :n_pos] * vstd, w2[..., n_pos:]], -1)
            b2 = torch.cat([b2[:, :n_pos] * vstd + vmean, b2[:, n_pos:]], -1)
            keep = [i for i in range(n_pos + n_rot) if not (i < 3 or n_pos <= i < n_pos + 6)]
            self.expert_out.append(len(keep))
            self.expert2 = _linear(w2[..., keep].reshape(ex[2].inp, -1).T, b2[:, keep].reshape(-1))
            # the time-to-arrival embedding's contributions, one row per frames-remaining value
            emb = s.tta_embedding
            e_state = emb @ s.state_style.proj.weight.T
            e_lstm = emb @ (w_tgt + w_off).T
            e_dec1 = emb @ w1[-1].T
            self.register_buffer("tta_table", torch.cat([e_state, e_lstm, e_dec1], 1).float())
            self.tta_sizes = [C, e_lstm.shape[1], e_dec1.shape[1]]
            self._world_maps(world)
        self.legs = copy.deepcopy(world.legs)  # the legs onto their predicted ankles, as in the engine (world.LegSolve)

    def _world_maps(self, world: WorldPose) -> None:
        """Constant maps of the world pose from feat = [a, b, vec(a bᵀ)] (B, J, 1, 15) per joint and the world
        positions of the position joints: Shepperd's candidates and pivots (15 × 20) and all joint positions."""
        J, P = self.J, self.P
        L, const = (torch.from_numpy(x).double() for x in _shepperd_map())  # (20, 9) on row-major vec(M)
        cross = torch.zeros(9, 3, dtype=torch.float64)  # c = a × b from the outer product o[i, j] = a_i b_j
        for i, j, k, sign in [(1, 2, 0, 1), (2, 1, 0, -1), (2, 0, 1, 1), (0, 2, 1, -1), (0, 1, 2, 1), (1, 0, 2, -1)]:
            cross[3 * i + j, k] = sign
        G = torch.zeros(9, 15, dtype=torch.float64)  # vec(M)[3i + j] = column j's entry i; columns a, b, c
        for i in range(3):
            G[3 * i + 0, i] = 1.0
            G[3 * i + 1, 3 + i] = 1.0
            G[3 * i + 2, 6:] = cross[:, i]
        self.register_buffer("shepperd", (L @ G).T.contiguous().float())  # (15, 20)
        self.register_buffer("shepperd_const", const.float())
        self.register_buffer("arange4", torch.arange(4))
        # world positions = [p (3P), feat (15J)] @ FK: position joints as they are, every other joint its nearest
        # position ancestor plus the bone vectors R_parent · offset on the way (R's columns a, b, c = o @ cross)
        world64 = copy.deepcopy(world).double()

        def positions(x):
            n = x.shape[0]
            p = x[:, :3 * P].reshape(n, P, 3)
            feat = x[:, 3 * P:].reshape(n, J, 15)
            a, b, c = feat[..., :3], feat[..., 3:6], feat[..., 6:] @ cross
            return world64.local_positions(p, torch.stack([a, b, c], dim=-1)).reshape(n, 3 * J)  # columns a, b, c

        W, _ = _affine(positions, 3 * P + 15 * J)
        self.register_buffer("fk_map", W.T.contiguous().float())  # (3P + 15J, 3J)

    def world(self, pos: torch.Tensor, rot: torch.Tensor, window_to_world, window_quat, window_origin):
        """Flat window-frame pos (B, 3P) and rot6d (B, 6J) -> world positions (B, J, 3), rotations (B, J, 4)
        (``WorldPose``: the window-frame quaternion times the yaw's, as the engine computes it)."""
        J = self.J
        a, b = quat.gram_schmidt(*rot.reshape(-1, J, 2, 3).split(1, dim=2), unit=_unit)  # (B, J, 1, 3) each
        feat = torch.cat([a, b, (a.transpose(-1, -2) * b).reshape(-1, J, 1, 9)], -1)  # (B, J, 1, 15)
        lin = feat @ self.shepperd + self.shepperd_const
        best = lin[..., 16:].argmax(-1, keepdim=True)  # the largest pivot's candidate is the safest
        q = (best == self.arange4).to(lin.dtype) @ lin[..., :16].reshape(-1, J, 4, 4)  # (B, J, 1, 4)
        q = _normalize(q, 1e-8)
        q = torch.where(q[..., :1] < 0, -q, q).reshape(-1, J, 4)
        local = (torch.cat([pos, feat.reshape(-1, 15 * J)], 1) @ self.fk_map).reshape(-1, J, 3)
        if self.legs is not None:  # the legs onto their predicted ankles, in the window frame (world.LegSolve)
            local, q = self.legs(local, q)
        return local @ window_to_world + window_origin, q @ window_quat

    def forward(self, pose, phase, *inputs):
        n = len(self.state_names) - len(STEP_STATE)
        recurrent, (tta, window_to_world, window_quat, window_origin) = inputs[:n], inputs[n:n + 4]
        k = dict(zip(self.constant_names, inputs[n + 4:]))
        P, J = self.P, self.J
        e_state, e_lstm, e_dec1 = self.tta_table[tta.clamp(0, self.tta_max)].split(self.tta_sizes, dim=1)
        pos, rot_root, rot_rest, _ = pose.split([3 * P, 6, 6 * J - 6, 3 * P], dim=1)
        xn = self.pose_norm(pose)
        state = _plu_u(self.state_enc2(_plu_u(self.state_enc0(xn))))
        off_in = k["target_offset"] - pose * self.offset_scale
        off = _plu_u(self.offset_enc2(_plu_u(self.offset_enc0(off_in))))
        att = [k["s_keys"], k["s_kbias"], k["s_values"]] if self.use_attention else []
        styled, attention = self.state_style(state, e_state, k["s_gamma"], k["s_beta"], *att)
        core_out, recurrent = self.lstm(torch.cat([styled, off], 1), [k["lstm_bias"], e_lstm], *recurrent)
        d = F.elu(self.dec1(torch.cat([core_out, phase], 1) if self.use_phase else core_out) + k["dec1_bias"] + e_dec1)
        d = F.elu(self.dec2(d))
        att = [k["d_keys"], k["d_kbias"], k["d_values"]] if self.use_attention else []
        d, _ = self.decoder_style(d, None, k["d_gamma"], k["d_beta"], *att)
        head = self.out(F.elu(self.dec3(d))).split(self.head_sizes, dim=1)
        if self.use_phase:
            phase_hat, amp, ang, root_vel_n, root_vel, root_d6, z = head
            phase = self._phase(phase, phase_hat, amp, ang)
        else:
            root_vel_n, root_vel, root_d6, z = head
        # the root's rotation: Gram-Schmidt of (current + delta), as quat.orthonormalize_6d
        root_rot = torch.cat(quat.gram_schmidt(*(rot_root + root_d6).split(3, dim=1), unit=_unit), 1)
        # the manifold's decoder: gating, then three mixture layers
        gx = torch.cat([phase, z], 1) if self.use_phase else z
        coeff = torch.softmax(self.gate2(F.elu(self.gate1(F.elu(self.gate0(gx))))), dim=1).unsqueeze(1)
        root_n = (root_rot - self.root_rot_mean) * self.root_rot_inv_std
        y = F.elu(self._mix(self.expert0, torch.cat([xn, root_vel_n, root_n, z], 1), coeff, 0))
        y = F.elu(self._mix(self.expert1, torch.cat([y, z], 1), coeff, 1))
        vel_rest, d6_rest = self._mix(self.expert2, torch.cat([y, z], 1), coeff, 2).split([3 * P - 3, 6 * J - 6], 1)
        vel = torch.cat([root_vel, vel_rest], 1)
        pos = pos + vel
        rot = torch.cat([root_rot, rot_rest + d6_rest], 1)
        positions, rotations = self.world(pos, rot, window_to_world, window_quat, window_origin)
        out = (torch.cat([pos, rot, vel], 1), phase, *recurrent, positions, rotations)
        return out + ((attention,) if attention is not None else ())

    def _mix(self, layer, x, coeff, i):
        return (coeff @ layer(x).reshape(-1, self.E, self.expert_out[i])).reshape(-1, self.expert_out[i])

    def _phase(self, prev, phase_hat, amp, ang):
        """rsmt.models.sampler.phase_update in the state's units (each channel divided by its scale, which leaves
        directions as they are), with the head's P̂ already halved."""
        M = self.M
        d = _normalize(prev.reshape(-1, M, 2), EPS_DIR)
        ang = ang.unsqueeze(-1)
        d_rot = d * torch.cos(ang) + (d @ self.rot90) * torch.sin(ang)
        ph = phase_hat.reshape(-1, M, 2)
        amp_hat = ph.norm(dim=-1, keepdim=True)
        d_new = _normalize(d_rot + ph / amp_hat.clamp_min(0.5 * EPS_DIR), EPS_DIR)
        return (d_new * (0.5 * F.softplus(amp).unsqueeze(-1) + amp_hat)).reshape(-1, 2 * M)


class FusedPrepare(nn.Module):
    """Once per transition: style clip (B, 120, 12J) and target pose (window frame: pos/vel (B, P, 3), rot6d (B, J, 6))
    -> the constants of :class:`FusedStep`, in the order of its ``constant_names``. A sampler with a null style (trained
    with style dropout) also takes ``style_strength`` (B,) (or (1,)): both style embeddings' FiLM vectors and attention
    values extrapolated from the null style's by it, as :meth:`StyleSampler.prepare` does (None: as trained)."""

    def __init__(self, sampler: StyleSampler, step: FusedStep):
        super().__init__()
        self.sampler = sampler
        s, C, K = sampler, sampler.cfg.style_channels, sampler.cfg.code
        with torch.no_grad():
            w_in, bias = spec_of(s.lstm).folded.folding(s.lstm)
            self.lstm_tgt = _linear(w_in.split([C, K, K], dim=1)[1], bias)
            w1 = s.dec1.weight
            self.dec1_tgt = _linear(w1[:, w1.shape[1] - K:].double(), s.dec1.bias.double())
        self.register_buffer("offset_scale", step.offset_scale.clone())

    def _style(self, emb: StyleEmbedding, ctx):
        out = [ctx.gamma, ctx.beta]
        if emb.use_attention:
            # score_t = (W_q x + b_q) · k_t / √C = x · (W_qᵀ k_t) / √C + b_q · k_t / √C
            scale = 1.0 / math.sqrt(emb.channels)
            out += [(ctx.keys @ emb.query.weight).transpose(1, 2) * scale,
                    (ctx.keys @ emb.query.bias)[:, None] * scale, ctx.values]
        return out

    def _guided(self, emb: StyleEmbedding, ctx, strength):
        """``ctx`` extrapolated from the null style's conditioning (one row, broadcast over the batch) by ``strength``
        (:meth:`StyleEmbedding.guide`; the null style's tokens are one learned token, so the row is a constant)."""
        null = self.sampler.null_style.to(ctx.gamma.dtype)
        null = null.expand(1, ctx.keys.shape[1], -1) if emb.use_attention else null
        return StyleEmbedding.guide(ctx, emb.prepare(null), strength)

    def forward(self, style_clip, target_pos, target_vel, target_rot6d, style_strength=None):
        s = self.sampler
        p = s.prepare(style_clip, target_pos, target_vel, target_rot6d)
        state, decoder = p.state_style, p.decoder_style
        if style_strength is not None:
            if not hasattr(s, "null_style"):
                raise RsmtError("this sampler was trained without style dropout (it has no null style), so its style "
                                "strength is fixed at 1")
            state = self._guided(s.state_style, state, style_strength)
            decoder = self._guided(s.decoder_style, decoder, style_strength)
        target = pose_vector(target_pos, torch.zeros_like(target_pos), target_rot6d)
        return tuple(self._style(s.state_style, state) + self._style(s.decoder_style, decoder)
                     + [self.lstm_tgt(p.target_code), self.dec1_tgt(p.target_code), target * self.offset_scale])


def pose_vector(pos, vel, rot6d):
    """(B, P, 3), (B, P, 3), (B, J, 6) -> the fused state's pose (B, 3P + 6J + 3P) (torch or numpy)."""
    n = pos.shape[0]
    parts = [pos.reshape(n, -1), rot6d.reshape(n, -1), vel.reshape(n, -1)]
    return torch.cat(parts, 1) if isinstance(pos, torch.Tensor) else np.concatenate(parts, 1)


def window_inputs(theta, origin):
    """Window frame (yaw θ (B,), origin (B, 3)) -> the step's ``window_to_world`` (B, 3, 3) and ``window_quat``
    (B, 4, 4), the yaw as matrices applied to row vectors (``world = v @ window_to_world + window_origin``,
    ``q_world = q @ window_quat``), and ``window_origin`` (B, 1, 3). numpy float32."""
    yaw, quat, origin = WorldPose.frame(torch.as_tensor(np.asarray(theta, dtype=np.float64)),
                                        torch.as_tensor(np.asarray(origin, dtype=np.float64)))
    f32 = lambda t: np.ascontiguousarray(t.numpy(), dtype=np.float32)  # noqa: E731
    return f32(yaw.transpose(1, 2)), f32(quat.transpose(1, 2)), f32(origin[:, None])


def world_pose(config: dict) -> WorldPose:
    """The :class:`WorldPose` of a checkpoint's skeleton and spec (``config`` as saved beside the weights)."""
    from rsmt.motion.skeleton import Skeleton
    from rsmt.motion.spec import SkeletonSpec

    skeleton = Skeleton.from_json(config["skeleton"])
    spec = SkeletonSpec.from_json(config["spec"]).bind(skeleton)
    return WorldPose(skeleton.parents, skeleton.offsets, spec.position_joints, spec.feet)


def fused(sampler: StyleSampler, config: dict) -> tuple[FusedPrepare, FusedStep]:
    """The once-per-transition and per-frame modules of a sampler (eval mode, float32): what ``rsmt export-onnx``
    writes and :class:`FusedRunner` runs."""
    step = FusedStep(sampler.eval(), world_pose(config)).eval()
    return FusedPrepare(sampler, step).eval(), step


class TransitionInputs(NamedTuple):
    """A batch of transitions as the folded step reads them (numpy float32)."""

    pose: np.ndarray  # (B, 12, D) window-frame poses: the 10 context frames, the frame before the target, the target
    phase: np.ndarray  # (B, 10, 2M) context phases in the state's units
    prepare: tuple  # the prepare inputs: style clip (B, 120, 12J), target pos, vel (B, P, 3), rot6d (B, J, 6)
    window: tuple  # window_to_world, window_quat, window_origin


def folded_inputs(window: Window, context_phase, style_clip, phase_scale) -> TransitionInputs:
    """What :class:`FusedPrepare` and :class:`FusedStep` read of a batch of transitions: their window frame and frames
    (:func:`rsmt.data.runner.window_frames`, computed in float64), the context phase, the style-clip features.
    ``phase_scale`` (2M,): :attr:`FusedStep.phase_scale`."""
    f32 = lambda x: np.ascontiguousarray(x, dtype=np.float32)  # noqa: E731
    B, T, P = window.pos.shape[:3]
    pose = pose_vector(window.pos.reshape(B * T, P, 3), window.vel.reshape(B * T, P, 3),
                       window.rot6d.reshape(B * T, -1, 6)).reshape(B, T, -1)
    phase = np.asarray(context_phase, dtype=np.float32) / np.asarray(phase_scale, dtype=np.float32)
    prepare = (f32(style_clip), f32(window.pos[:, -1]), f32(window.vel[:, -1]), f32(window.rot6d[:, -1]))
    return TransitionInputs(f32(pose), f32(phase), prepare, window_inputs(window.theta, window.origin))


class FoldedRunner(Runner):
    """What the runners of the folded step share (:class:`FusedRunner` here, :class:`rsmt.export.onnx.OnnxRunner`):
    the inputs in float64 numpy (as the exported graphs' users build them), then :func:`folded_inputs`. The recurrent
    state is the step's tensors after ``pose`` and ``phase``, in the order of ``state_names``. A subclass runs the
    prepare graph in ``_transition`` and one step in ``_warm_up``, ``_ready`` and ``_advance``."""

    def __init__(self, spec, num_joints: int, phase_scale):
        super().__init__(spec, num_joints)
        self.phase_scale = np.asarray(phase_scale, dtype=np.float32)
        self.positions = self.rotations = self.attention = None  # (frames, B, J, ·) world history of the transition

    def _array(self, x) -> np.ndarray:
        return np.asarray(x, dtype=np.float64)

    def _begin(self, window: Window, phase, style_clip, frames: int, style_strength=None):
        x = folded_inputs(window, phase, style_clip, self.phase_scale)
        return x, self._transition(x, frames, style_strength)

    def _transition(self, x: TransitionInputs, frames: int, style_strength=None):
        """The per-transition constants of the inputs ``x`` and the style strength (None: 1, or (B,) float32, checked)
        (stored); returns the initial recurrent state."""
        raise NotImplementedError


class FusedRunner(FoldedRunner):
    """The folded step in PyTorch, driven like :class:`rsmt.inference.transition.Transition` (``start(...)`` once per
    transition, ``step()`` per frame for the batch, world poses out): what the exported graphs compute, without
    onnxruntime. ``compile=True`` compiles the step with ``torch.compile`` (frozen weights; each new batch size
    compiles first unless ``dynamic=True``). Like the exported step: no target noise, no ``height_pull``."""

    def __init__(self, sampler: StyleSampler, config: dict, compile: bool = False, dynamic: bool = False):
        from rsmt.motion.skeleton import Skeleton
        from rsmt.motion.spec import SkeletonSpec

        skeleton = Skeleton.from_json(config["skeleton"])
        self.sampler = sampler
        self.null_style = sampler.has_null_style
        self.style_strength = recorded_style_strength(config)  # as Transition's default
        self.phase_dim = 2 * sampler.cfg.phase_channels
        self.prepare_module, self.step_module = fused(sampler, config)
        super().__init__(SkeletonSpec.from_json(config["spec"]).bind(skeleton), skeleton.num_joints,
                         self.step_module.phase_scale)
        self._step = self.step_module
        if compile:
            self._step = torch.compile(self.step_module, dynamic=dynamic,
                                       options={"freezing": True, "cpp_wrapper": True})
        self._n_state = len(self.step_module.state_names)
        self._consts, self._window, self._tta, self.state = (), (), (), ()

    @torch.no_grad()
    def start(self, context_positions, context_rotations, context_phase, target_positions, target_rotations,
              frames: int, style_clip, style_strength=None) -> None:
        """As :meth:`rsmt.export.onnx.OnnxRunner.start`."""
        super().start(context_positions, context_rotations, context_phase, target_positions, target_rotations, frames,
                      style_clip, style_strength=style_strength)

    def _transition(self, x: TransitionInputs, frames: int, style_strength=None):
        t = torch.from_numpy
        strength = () if style_strength is None else (t(style_strength),)
        self._consts = self.prepare_module(*map(t, x.prepare), *strength)
        self._window = tuple(map(t, x.window))
        B = x.pose.shape[0]
        self._tta = (frames - 1 - torch.arange(frames))[:, None].expand(-1, B).contiguous().unbind(0)
        return tuple(self.sampler.initial_state(B))

    def _warm_up(self, x: TransitionInputs, k: int, tta: int, state):  # eager: its outputs are not used
        t = torch.from_numpy
        remaining = torch.full((x.pose.shape[0],), tta, dtype=torch.long)
        out = self.step_module(t(x.pose[:, k]), t(x.phase[:, k]), *state, remaining, *self._window, *self._consts)
        return out[2:self._n_state]

    def _ready(self, x: TransitionInputs, k: int, state, frames: int) -> None:
        t = torch.from_numpy
        self.state = (t(x.pose[:, k]).contiguous(), t(x.phase[:, k]).contiguous(), *state)
        B, J = x.pose.shape[0], self.num_joints
        self.positions = torch.zeros(frames, B, J, 3)  # world
        self.rotations = torch.zeros(frames, B, J, 4)
        T = self._consts[2].shape[-1] if self.step_module.use_attention else 0  # s_keys (B, C, T')
        self.attention = torch.zeros(frames, B, T) if self.step_module.use_attention else None

    @torch.no_grad()
    def _advance(self, i: int):
        """The next frame of every transition in the batch: a ``Pose`` of (B, J, 3) and (B, J, 4) world tensors."""
        out = self._step(*self.state, self._tta[i], *self._window, *self._consts)
        n = self._n_state
        self.state = out[:n]
        self.positions[i], self.rotations[i] = out[n], out[n + 1]
        if self.attention is not None:
            self.attention[i] = out[n + 2][:, 0]
        return Pose(self.positions[i], self.rotations[i])
