"""The style motion sampler (docs/design.md §4, supplemental §1.2): per frame, from the current pose, the target,
the time to arrival and a style clip, predict the next phase, root motion and manifold latent z; the frozen manifold
decoder turns them into the next pose.

The model is split into what runs once per transition (:meth:`StyleSampler.prepare`: style tokens, FiLM vectors,
attention keys/values, target code) and what runs per frame (:meth:`StyleSampler.step`), so that training, the
real-time engine and the ONNX export share one code path.

Phase vectors are (..., 2M) interleaved ``[A/0.1·cos 2πS, A/0.1·sin 2πS]`` per channel (as in the cache).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import NamedTuple

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from rsmt.data.constants import CONTEXT_FRAMES
from rsmt.models.cores import DEFAULT_CORE, RecurrentState, core_spec
from rsmt.models.manifold import ManifoldConfig, PhaseManifold
from rsmt.motion import quat


@dataclass
class SamplerConfig:
    size: str = "small"
    style_channels: int = 256  # style tokens and style-embedding width (paper 512)
    encoder_hidden: int = 256  # state/target/offset encoders' hidden layer (paper 512)
    code: int = 128  # their output (paper 256)
    lstm: int = 512  # the recurrent core's width (paper 1024)
    core: str = DEFAULT_CORE  # the recurrent core: "lstm" (the paper's) or "gru" (rsmt.models.cores.CORES)
    decoder: list[int] = field(default_factory=lambda: [512, 256, 256])  # (paper 1024, 512, 512)
    use_attention: bool = True  # False: the "w/o ATN" ablation (FiLM only)
    use_phase: bool = True  # False: the "w/o phase" ablation (on a phase-free manifold: no phase in, none predicted)
    tta_max: int = 45  # time-to-arrival embedding clamps here
    style_dropout: float = 0.0  # training: share of style clips replaced by a learned null style (> 0: the model has
    # one, and ``style_strength`` can extrapolate the style conditioning away from it; docs/design.md §4.6)
    noise_std: float = 0.5  # target noise (training only)
    offset_scale: float = 0.02  # offset positions (cm) are multiplied by this before the encoder
    phase_channels: int = 10
    fps: float = 30.0
    num_joints: int = 0  # from the data
    num_position_joints: int = 0
    style_features: int = 0  # per-frame style-clip features (12·J)
    latent: int = 32  # the manifold's

    @classmethod
    def preset(cls, size: str, **kw) -> "SamplerConfig":
        sizes = {
            "paper": dict(style_channels=512, encoder_hidden=512, code=256, lstm=1024, decoder=[1024, 512, 512]),
            "small": dict(style_channels=256, encoder_hidden=256, code=128, lstm=512, decoder=[512, 256, 256]),
        }
        if size not in sizes:
            raise ValueError(f"unknown sampler config {size!r} (known: {', '.join(sizes)})")
        return cls(size=size, **{**sizes[size], **kw})

    def to_json(self) -> dict:
        """The config as saved; the default core is left out, so that an LSTM sampler's config is the one written
        before the core was a choice (and a config without ``core`` reads as the LSTM)."""
        out = asdict(self)
        if out["core"] == DEFAULT_CORE:
            del out["core"]
        return out


def plu(x: torch.Tensor, alpha: float = 0.1, c: float = 1.0) -> torch.Tensor:
    """Piecewise linear unit: max(α(x+c)−c, min(α(x−c)+c, x)), computed as
    clamp(x, −c, c) + α(x − clamp(x, −c, c)) (the same values in fewer operations)."""
    inner = x.clamp(-c, c)
    return inner + alpha * (x - inner)


class PLU(nn.Module):
    def forward(self, x):
        return plu(x)


def plu_encoder(inp: int, hidden: int, out: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(inp, hidden), PLU(), nn.Linear(hidden, out), PLU())


def tta_table(tta_max: int, dim: int) -> torch.Tensor:
    """Sinusoidal embedding of the remaining frames 0..tta_max, (tta_max + 1, dim)."""
    t = torch.arange(tta_max + 1, dtype=torch.float32)[:, None]
    i = torch.arange(0, dim, 2, dtype=torch.float32)
    freq = torch.exp(-math.log(10000.0) * i / dim)
    table = torch.zeros(tta_max + 1, dim)
    table[:, 0::2] = torch.sin(t * freq)
    table[:, 1::2] = torch.cos(t * freq)
    return table


def noise_scale(tta: torch.Tensor) -> torch.Tensor:
    """λ(tta): 0 below 5 frames, linear to 1 at 30, 1 beyond."""
    return ((tta.float() - 5.0) / 25.0).clamp(0.0, 1.0)


class StyleEncoder(nn.Module):
    """(B, T, features) normalised style clip -> (B, T', C) style tokens (4 Conv1d, kernels 1/3/3/5, no padding)."""

    def __init__(self, features: int, channels: int):
        super().__init__()
        ks = [1, 3, 3, 5]
        self.convs = nn.ModuleList([nn.Conv1d(features if i == 0 else channels, channels, k) for i, k in enumerate(ks)])

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        h = x.transpose(1, 2)
        for conv in self.convs:
            h = F.relu(conv(h))
        return h.transpose(1, 2)


class StyleContext(NamedTuple):
    """What a style embedding needs from the style tokens, computed once per transition."""

    gamma: torch.Tensor  # (B, C) FiLM scale Φσ(pool(k))
    beta: torch.Tensor  # (B, C) FiLM shift Φμ(pool(k))
    keys: torch.Tensor  # (B, T', C) Φo(k)
    values: torch.Tensor  # (B, T', C) Φs(k)


class StyleEmbedding(nn.Module):
    """Linear to C, then FiLM(x) = LN(x)·Φσ(pool k) + Φμ(pool k), ELU, then (optionally)
    ATN(x) = x + Φs(k)·softmax(Φ(x)ᵀ Φo(k) / √C)ᵀ, ELU (supplemental eq. 1–2)."""

    def __init__(self, inp: int, channels: int, use_attention: bool):
        super().__init__()
        self.channels, self.use_attention = channels, use_attention
        self.proj = nn.Linear(inp, channels)
        self.norm = nn.LayerNorm(channels, elementwise_affine=False)
        self.film_sigma, self.film_mu = nn.Linear(channels, channels), nn.Linear(channels, channels)
        if use_attention:
            self.query, self.key, self.value = (nn.Linear(channels, channels) for _ in range(3))

    def prepare(self, tokens: torch.Tensor) -> StyleContext:
        pooled = tokens.mean(dim=1)
        if self.use_attention:
            keys, values = self.key(tokens), self.value(tokens)
        else:
            keys = values = tokens[:, :0]
        return StyleContext(self.film_sigma(pooled), self.film_mu(pooled), keys, values)

    @staticmethod
    def guide(ctx: StyleContext, null: StyleContext, strength: torch.Tensor) -> StyleContext:
        """The style conditioning extrapolated from the null style's by ``strength`` (S,): FiLM scale and shift and
        the attention values (so the read-out, a convex mix of the values, is extrapolated the same way); the keys,
        which only decide where the attention looks, are the clip's."""
        w = strength.to(ctx.gamma.dtype)
        lerp = lambda a, n, w: n + w * (a - n)  # noqa: E731
        return StyleContext(lerp(ctx.gamma, null.gamma, w[:, None]), lerp(ctx.beta, null.beta, w[:, None]), ctx.keys,
                            lerp(ctx.values, null.values, w[:, None, None]) if ctx.values.shape[1] else ctx.values)

    def film(self, x: torch.Tensor, ctx: StyleContext) -> torch.Tensor:
        """x (B, C); the context holds S = B style clips, or S < B clips each shared by B / S consecutive rows."""
        S = ctx.gamma.shape[0]
        if S == x.shape[0]:
            return self.norm(x) * ctx.gamma + ctx.beta
        return (self.norm(x).view(S, -1, x.shape[1]) * ctx.gamma[:, None] + ctx.beta[:, None]).view_as(x)

    def attend(self, x: torch.Tensor, ctx: StyleContext) -> tuple[torch.Tensor, torch.Tensor]:
        """x (B, C) -> (x + attention read-out (B, C), attention weights (B, T'))."""
        # batched (G × C) @ (C × T') and (G × T') @ (T' × C) products, G = B / S rows per style clip (the keys'
        # transpose is a view); with one clip per row (G = 1, inference) they are vector products
        S, B = ctx.keys.shape[0], x.shape[0]
        q = self.query(x).view(S, B // S, -1)
        scores = (q @ ctx.keys.transpose(1, 2)) / math.sqrt(self.channels)
        weights = torch.softmax(scores, dim=-1)
        return x + (weights @ ctx.values).view_as(x), weights.view(B, -1)

    def forward(self, x: torch.Tensor, ctx: StyleContext) -> tuple[torch.Tensor, torch.Tensor | None]:
        h = F.elu(self.film(self.proj(x), ctx))
        if not self.use_attention:
            return h, None
        h, weights = self.attend(h, ctx)
        return F.elu(h), weights


class Prepared(NamedTuple):
    """Per-transition constants (from :meth:`StyleSampler.prepare`)."""

    state_style: StyleContext
    decoder_style: StyleContext
    target_code: torch.Tensor  # (B, code)
    target_pos: torch.Tensor  # (B, P, 3) window frame
    target_rot6d: torch.Tensor  # (B, J, 6)


class StepOut(NamedTuple):
    pos: torch.Tensor  # (B, P, 3) next pose
    vel: torch.Tensor
    rot6d: torch.Tensor  # (B, J, 6)
    phase: torch.Tensor  # (B, 2M) updated phase
    state: RecurrentState  # the recurrent core's next state
    phase_hat: torch.Tensor  # (B, 2M) predicted phase P̂
    amplitude: torch.Tensor  # (B, M) Â
    frequency: torch.Tensor  # (B, M) F̂ (Hz)
    attention: torch.Tensor | None  # (B, T') weights of the state embedding's attention


def phase_update(prev: torch.Tensor, phase_hat: torch.Tensor, amplitude: torch.Tensor, frequency: torch.Tensor,
                 dt: float) -> torch.Tensor:
    """Rotate the normalised previous phase by 2π·F̂·dt per channel and scale it by Â (P_rot); the new phase is the
    halfway blend of P_rot and P̂: directions averaged and renormalised, amplitudes averaged. (..., 2M) interleaved."""
    shape = prev.shape
    p = prev.reshape(*shape[:-1], -1, 2)
    ph = phase_hat.reshape(*shape[:-1], -1, 2)
    d = p / p.norm(dim=-1, keepdim=True).clamp_min(1e-6)
    ang = (2 * math.pi * frequency * dt)[..., None]
    # (d0 cos − d1 sin, d1 cos + d0 sin) = d·cos + (−d1, d0)·sin
    d_rot = d * torch.cos(ang) + d.flip(-1) * d.new_tensor([-1.0, 1.0]) * torch.sin(ang)
    amp_hat = ph.norm(dim=-1)
    d_hat = ph / amp_hat[..., None].clamp_min(1e-6)
    d_new = d_rot + d_hat
    d_new = d_new / d_new.norm(dim=-1, keepdim=True).clamp_min(1e-6)
    return (d_new * (0.5 * (amplitude + amp_hat))[..., None]).reshape(shape)


class StyleSampler(nn.Module):
    def __init__(self, cfg: SamplerConfig, manifold: PhaseManifold, style_stats: dict | None = None):
        super().__init__()
        if min(cfg.num_joints, cfg.num_position_joints, cfg.style_features) <= 0:
            raise ValueError("SamplerConfig needs num_joints, num_position_joints and style_features from the data")
        self.cfg = cfg
        self.manifold = manifold  # frozen: its weights are not trained here
        for p in self.manifold.parameters():
            p.requires_grad_(False)
        J, P, M, C, K = cfg.num_joints, cfg.num_position_joints, cfg.phase_channels, cfg.style_channels, cfg.code
        pose_dim = manifold.pose_dim
        self.style_encoder = StyleEncoder(cfg.style_features, C)
        self.state_encoder = plu_encoder(pose_dim, cfg.encoder_hidden, K)
        self.target_encoder = plu_encoder(pose_dim, cfg.encoder_hidden, K)
        self.offset_encoder = plu_encoder(P * 3 + J * 6, cfg.encoder_hidden, K)
        self.state_style = StyleEmbedding(K, C, cfg.use_attention)
        # the recurrent core (rsmt.models.cores; its weights are "lstm.*" in checkpoints whatever the core)
        self.lstm = core_spec(cfg.core).build(C + 2 * K, cfg.lstm)
        d1, d2, d3 = cfg.decoder
        if cfg.use_phase != manifold.cfg.use_phase:
            raise ValueError(f"sampler use_phase={cfg.use_phase} does not fit a manifold with "
                             f"use_phase={manifold.cfg.use_phase}")
        self.dec1 = nn.Linear(cfg.lstm + (2 * M if cfg.use_phase else 0) + K, d1)
        self.dec2 = nn.Linear(d1, d2)
        self.decoder_style = StyleEmbedding(d2, C, cfg.use_attention)
        self.dec3 = nn.Linear(C, d3)
        # P̂, Â, F̂ (with phase), root velocity, root 6D delta, z
        self.out_sizes = ([2 * M, M, M] if cfg.use_phase else []) + [3, 6, cfg.latent]
        self.out = nn.Linear(d3, sum(self.out_sizes))
        self.register_buffer("tta_embedding", tta_table(cfg.tta_max, K))
        if cfg.style_dropout > 0:  # the learned null style token (every position of a null style clip's tokens)
            self.null_style = nn.Parameter(torch.zeros(1, 1, C))
        s = style_stats or {}
        mean = s.get("style_mean", np.zeros(cfg.style_features))
        std = np.maximum(np.asarray(s.get("style_std", np.ones(cfg.style_features))), 0.05)
        self.register_buffer("style_mean", torch.as_tensor(np.asarray(mean, dtype=np.float32)))
        self.register_buffer("style_std", torch.as_tensor(np.asarray(std, dtype=np.float32)))

    @property
    def has_null_style(self) -> bool:
        """Whether the sampler has a learned null style (trained with style dropout), so that a style strength other
        than 1 can be asked of :meth:`prepare`."""
        return self.cfg.style_dropout > 0

    def trainable_parameters(self):
        return [p for n, p in self.named_parameters() if not n.startswith("manifold.")]

    def train(self, mode: bool = True):
        super().train(mode)
        self.manifold.eval()  # frozen: no dropout in its gating
        return self

    # --- once per transition -----------------------------------------------------------------------------------------
    def prepare(self, style_clip: torch.Tensor, target_pos: torch.Tensor, target_vel: torch.Tensor,
                target_rot6d: torch.Tensor, style_strength: torch.Tensor | float | None = None) -> Prepared:
        """style_clip (B, T, 12J) raw style features; target pose (window frame): pos/vel (B, P, 3), rot6d (B, J, 6).

        ``style_strength`` (a number or (B,)): how far the style conditioning is taken from the learned null style's
        (1 or None: the clip's own; 0: no style; above 1: more of the clip's style); only a sampler trained with
        ``style_dropout`` has a null style. In training, ``style_dropout`` of the clips get the null style."""
        tokens = self.style_encoder((style_clip - self.style_mean) / self.style_std)
        if self.training and self.cfg.style_dropout > 0:
            drop = torch.rand(tokens.shape[0], device=tokens.device) < self.cfg.style_dropout
            tokens = torch.where(drop[:, None, None], self.null_style.to(tokens.dtype).expand_as(tokens), tokens)
        code = self.target_encoder(self.manifold.pose_input(target_pos, target_vel, target_rot6d))
        state, decoder = self.state_style.prepare(tokens), self.decoder_style.prepare(tokens)
        if style_strength is not None:
            w = torch.as_tensor(style_strength, dtype=tokens.dtype, device=tokens.device).reshape(-1)
            w = w.expand(tokens.shape[0]) if w.numel() == 1 else w
            if not bool((w == 1).all()):
                if not self.has_null_style:
                    raise ValueError("this sampler was trained without style dropout, so it has no null style: "
                                     "style_strength other than 1 needs one trained with --style-dropout")
                null = self.null_style.to(tokens.dtype).expand_as(tokens)
                state = StyleEmbedding.guide(state, self.state_style.prepare(null), w)
                decoder = StyleEmbedding.guide(decoder, self.decoder_style.prepare(null), w)
        return Prepared(state, decoder, code, target_pos, target_rot6d)

    def initial_state(self, batch: int, device=None) -> RecurrentState:
        """The recurrent core's state before the first frame (:mod:`rsmt.models.cores`)."""
        return self.lstm.initial_state(batch, device)

    # --- per frame ---------------------------------------------------------------------------------------------------
    def _recur(self, prep: Prepared, pos, vel, rot6d, state: RecurrentState, tta: torch.Tensor, noise):
        """The frame's encoders, style embedding and recurrent core: (core output, next state, the manifold's pose
        input, target code, attention weights)."""
        cfg = self.cfg
        K = cfg.code
        emb = self.tta_embedding[tta.clamp(0, cfg.tta_max)]
        pose_in = self.manifold.pose_input(pos, vel, rot6d)  # the manifold's condition reuses it
        state_code = self.state_encoder(pose_in) + emb
        offset = torch.cat([((prep.target_pos - pos) * cfg.offset_scale).flatten(1),
                            (prep.target_rot6d - rot6d).flatten(1)], dim=1)
        off_code = self.offset_encoder(offset) + emb
        tgt_code = prep.target_code + emb
        if noise is not None:
            lam = noise_scale(tta)[:, None]
            tgt_code, off_code = tgt_code + lam * noise[:, :K], off_code + lam * noise[:, K:]
        styled, attention = self.state_style(state_code, prep.state_style)
        core_out, state = self.lstm(torch.cat([styled, tgt_code, off_code], dim=1), state)
        return core_out, state, pose_in, tgt_code, attention

    def warm_up(self, prep: Prepared, pos, vel, rot6d, state: RecurrentState, tta: torch.Tensor,
                noise: torch.Tensor | None = None) -> RecurrentState:
        """``step(...).state`` without the decoder and the manifold, whose outputs a context frame does not use (the
        next input is the next context frame): the same state for about half the work."""
        return self._recur(prep, pos, vel, rot6d, state, tta, noise)[1]

    def step(self, prep: Prepared, pos, vel, rot6d, phase, state: RecurrentState, tta: torch.Tensor,
             noise: torch.Tensor | None = None) -> StepOut:
        """One frame. pos/vel (B, P, 3), rot6d (B, J, 6) current pose, phase (B, 2M) its phase, state the recurrent
        core's (:meth:`initial_state`, then the previous step's ``StepOut.state``), tta (B,) frames remaining to the
        target *after* this step, noise (B, 2·code) per-sequence target noise."""
        cfg = self.cfg
        core_out, state, pose_in, tgt_code, attention = self._recur(prep, pos, vel, rot6d, state, tta, noise)
        mf = self.manifold
        phase_in = [mf.scale_phase(phase)] if cfg.use_phase else []
        d = F.elu(self.dec1(torch.cat([core_out, *phase_in, tgt_code], dim=1)))
        d = F.elu(self.dec2(d))
        d, _ = self.decoder_style(d, prep.decoder_style)
        d = F.elu(self.dec3(d))
        if cfg.use_phase:
            phase_hat, amp, freq, root_vel, root_d6, z = torch.split(self.out(d), self.out_sizes, dim=1)
            phase_hat = phase_hat * mf.phase_scale.repeat_interleave(2)  # predictions in the data's units
            amp = F.softplus(amp) * mf.phase_scale
            new_phase = phase_update(phase, phase_hat, amp, freq, 1.0 / cfg.fps)
        else:  # w/o phase: the phase is carried through unchanged and never read
            root_vel, root_d6, z = torch.split(self.out(d), self.out_sizes, dim=1)
            new_phase = phase_hat = phase
            amp = freq = phase[:, :cfg.phase_channels] * 0
        root_vel = root_vel * mf.velocity_std[0] + mf.velocity_mean[0]
        root_rot = quat.orthonormalize_6d(rot6d[:, 0] + root_d6)
        npos, nvel, nrot = mf.step(pos, vel, rot6d, z, new_phase, root_vel, root_rot, pose_in=pose_in)
        return StepOut(npos, nvel, nrot, new_phase, state, phase_hat, amp, freq, attention)

    def forward(self, style_clip, pos, vel, rot6d, phase, length: int, noise: bool = True,
                keep_attention: bool = False) -> dict[str, torch.Tensor]:
        """The training rollout over a window: frames 0..9 context (the LSTM is warmed up on ground truth), then
        ``length`` frames generated autoregressively; the last one is the target (frame 9 + length).

        pos/vel (B, T, P, 3), rot6d (B, T, J, 6), phase (B, T, 2M) ground truth; style_clip (B, 120, 12J).
        Returns (B, length, ...) tensors: pos, vel, rot6d, phase, phase_hat, amplitude, frequency (and attention).
        """
        B = pos.shape[0]
        tgt = CONTEXT_FRAMES + length - 1
        prep = self.prepare(style_clip, pos[:, tgt], vel[:, tgt], rot6d[:, tgt])
        state = self.initial_state(B, pos.device)
        z = torch.randn(B, 2 * self.cfg.code, device=pos.device) * self.cfg.noise_std if noise else None
        cur, ph = (pos[:, 0], vel[:, 0], rot6d[:, 0]), phase[:, 0]
        outs = []
        for t in range(tgt):  # the step from frame t produces frame t + 1
            tta = torch.full((B,), tgt - (t + 1), dtype=torch.long, device=pos.device)
            if t + 1 < CONTEXT_FRAMES:  # warm-up: the ground truth is the next input
                state = self.warm_up(prep, *cur, state, tta, z)
                cur, ph = (pos[:, t + 1], vel[:, t + 1], rot6d[:, t + 1]), phase[:, t + 1]
            else:
                o = self.step(prep, *cur, ph, state, tta, z)
                state = o.state
                cur, ph = (o.pos, o.vel, o.rot6d), o.phase
                outs.append(o)
        keys = ["pos", "vel", "rot6d", "phase", "phase_hat", "amplitude", "frequency"]
        res = {k: torch.stack([getattr(o, k) for o in outs], dim=1) for k in keys}
        if keep_attention and outs[0].attention is not None:
            res["attention"] = torch.stack([o.attention for o in outs], dim=1)
        return res


def from_config(config: dict) -> StyleSampler:
    """The (untrained) sampler and its manifold a saved ``kind: sampler`` config describes
    (:func:`rsmt.checkpoint.load`)."""
    return StyleSampler(SamplerConfig(**config["model"]), PhaseManifold(ManifoldConfig(**config["manifold"]["model"])))
