"""DeepPhase periodic autoencoder (Starke et al. 2022) in RSMT's variant (docs/design.md §2.2).

Input ``x`` (B, 3J, N): root-local joint velocities ×dt over an N = 61 frame window (2 s at 30 fps), mean-removed per
channel (:func:`rsmt.data.phase_features.windows`). Encoder Conv1d(3J→H, kernel N, same padding) → BatchNorm → tanh →
Conv1d(H→M) gives M latent curves y (B, M, N); per curve, from the real FFT with the DC bin dropped (bins k = 1..N/2 at
f_k = k/(N·dt) Hz, power p_k = |c_k|²):

- frequency ``F = Σ f_k p_k / Σ p_k`` (Hz), amplitude ``A = 2·sqrt(Σ p_k)/N``, offset ``B = c_0/N``;
- phase shift ``S = atan2(s_y, s_x)/2π`` (cycles) with (s_x, s_y) = a per-channel Linear(N→2) of the curve.

The decoder rebuilds each curve as ``A·sin(2π(F·t + S)) + B`` on the window's time axis ``t = (n − (N−1)/2)·dt``
(centred: ``S`` is the phase of the centre frame), then Conv1d(M→H) → BatchNorm → tanh → Conv1d(H→3J); the loss is the
MSE to the input. Sign convention: with ``+S`` the phase *advances* with time (the next window's phase is
``S + F·dt``), which is what per-frame labels and their phase velocity need; DeepPhase's own code uses ``+S`` too (the
``F·t − S`` form would make labels run backwards).

H defaults to J (≈0.19M parameters on a 21-joint skeleton with M = 10: the paper's size, small enough for CPUs).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import NamedTuple

import torch
from torch import nn

from rsmt import checkpoint as ckpt
from rsmt.assets import bundled

BUNDLED = "phase"  # the default model: rsmt/assets/phase


@dataclass
class PhaseConfig:
    joints: list[str]  # joint names of the skeleton the model reads, in input order
    channels: int = 10  # M
    window: int = 61  # N frames
    fps: float = 30.0
    hidden: int = 0  # H; 0 = number of joints

    @property
    def num_joints(self) -> int:
        return len(self.joints)

    @property
    def input_channels(self) -> int:
        return 3 * self.num_joints

    @property
    def hidden_channels(self) -> int:
        return self.hidden or self.num_joints

    @property
    def dt(self) -> float:
        return 1.0 / self.fps

    def to_json(self) -> dict:
        return asdict(self)

    @classmethod
    def from_json(cls, d: dict) -> "PhaseConfig":
        return cls(list(d["joints"]), int(d["channels"]), int(d["window"]), float(d["fps"]), int(d.get("hidden", 0)))


class PhaseParams(NamedTuple):
    """Per-window, per-channel parameters, each (B, M) except the curves (B, M, N)."""

    shift: torch.Tensor  # S, cycles in (−0.5, 0.5]
    frequency: torch.Tensor  # F, Hz
    amplitude: torch.Tensor  # A
    offset: torch.Tensor  # B
    latent: torch.Tensor  # y, the encoder's curves
    signal: torch.Tensor  # A·sin(2π(F·t + S)) + B, the decoder's input


def fft_parameters(y: torch.Tensor, dt: float) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """(..., N) curves -> frequency F (Hz), amplitude A, offset B, each (...,), from the real FFT (DC dropped)."""
    N = y.shape[-1]
    c = torch.fft.rfft(y, dim=-1)
    power = (c.real ** 2 + c.imag ** 2)[..., 1:]
    freqs = torch.arange(1, power.shape[-1] + 1, dtype=y.dtype, device=y.device) / (N * dt)
    total = power.sum(-1)
    frequency = (power * freqs).sum(-1) / total.clamp_min(1e-12)
    amplitude = 2 * torch.sqrt(total + 1e-12) / N
    offset = c.real[..., 0] / N
    return frequency, amplitude, offset


class PhaseAutoencoder(nn.Module):
    def __init__(self, config: PhaseConfig):
        super().__init__()
        self.config = config
        C, H, M, N = config.input_channels, config.hidden_channels, config.channels, config.window
        if N % 2 != 1:
            raise ValueError(f"window must be odd (a centre frame), got {N}")
        pad = N // 2
        self.encoder = nn.Sequential(nn.Conv1d(C, H, N, padding=pad), nn.BatchNorm1d(H), nn.Tanh(),
                                     nn.Conv1d(H, M, N, padding=pad))
        # per-channel Linear(N -> 2), initialised like nn.Linear
        bound = 1 / math.sqrt(N)
        self.phase_weight = nn.Parameter(torch.empty(M, 2, N).uniform_(-bound, bound))
        self.phase_bias = nn.Parameter(torch.empty(M, 2).uniform_(-bound, bound))
        self.decoder = nn.Sequential(nn.Conv1d(M, H, N, padding=pad), nn.BatchNorm1d(H), nn.Tanh(),
                                     nn.Conv1d(H, C, N, padding=pad))
        t = (torch.arange(N, dtype=torch.float32) - (N - 1) / 2) * config.dt
        self.register_buffer("time", t, persistent=False)

    def encode(self, x: torch.Tensor) -> PhaseParams:
        """x (B, 3J, N) centred windows -> phase parameters of their centre frames."""
        y = self.encoder(x)
        F, A, B = fft_parameters(y, self.config.dt)
        v = torch.einsum("bmn,mkn->bmk", y, self.phase_weight) + self.phase_bias
        S = torch.atan2(v[..., 1], v[..., 0]) / (2 * math.pi)
        signal = A[..., None] * torch.sin(2 * math.pi * (F[..., None] * self.time + S[..., None])) + B[..., None]
        return PhaseParams(S, F, A, B, y, signal)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, PhaseParams]:
        params = self.encode(x)
        return self.decoder(params.signal), params


def from_config(config: dict) -> PhaseAutoencoder:
    """The (untrained) autoencoder a saved ``kind: phase`` config describes (:func:`rsmt.checkpoint.load`)."""
    return PhaseAutoencoder(PhaseConfig.from_json(config["model"]))


def load_phase_model(folder: str | Path | None = None, device: str | torch.device = "cpu"
                     ) -> tuple[PhaseAutoencoder, dict, str]:
    """(model in eval mode, full config, weights sha256) from a run or model folder; ``None`` = the bundled model."""
    if folder is None:
        folder = bundled(BUNDLED)
        if not (folder / ckpt.MODEL_FILE).exists():
            raise ckpt.CheckpointError(f"the bundled phase model is missing ({folder}); pass --phase RUN")
    model, config = ckpt.load(folder, "phase")
    return model.to(device), config, model.weights_digest
