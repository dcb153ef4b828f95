"""The style judge: a style classifier that reads motion, not posture, to score the style of generated motion
(docs/design.md §5.6).

Input: per-frame *motion* features (:func:`motion_features`), each frame in its own facing frame: joint velocities
(J, 3), joint accelerations (J, 3), the change of each joint's 6D rotation (J, 6) and the turn rate (1): 12·J + 1
values, none of which is a pose. A pose held still gives all zeros whatever the pose; the judge has one class more
than the styles, ``static``, trained on held poses (with jitter) and on interpolations between two real poses, so a
frozen or interpolated crop is judged "no style" instead of whichever style its pose looks like.

The network differs from the style classifier (:mod:`rsmt.models.classifier`, which a training loss may use): dilated
Conv1d layers with GELU, and mean and max pooling over time concatenated before the linear head. Any crop of at least
``min_frames`` frames gets one set of logits over ``styles + ["static"]``.

``architecture="recurrent"`` (``rsmt train judge --architecture recurrent``) is the benchmark's second judge: the same
inputs, classes and training, another network: a one-layer GRU of ``channels`` units over the frames, its last state
and its mean state over the frames into the linear head. Where the two judges' readings of the style controls agree,
the verdict does not hang on one network (docs/design.md §5.6).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from rsmt.data.features import heading_angle, yaw_quat
from rsmt.motion import quat

STD_FLOOR = 0.005  # motion features are small (6D changes ~0.01 per frame): a lower floor than the classifier's
STATIC = "static"  # the rejection class, last
ARCHITECTURES = ("conv", "recurrent")


def motion_features(positions, rotations, spec) -> np.ndarray:
    """(N, T, J, 3) global positions (cm), (N, T, J, 4) global rotations -> (N, T, 12·J + 1) motion features.

    Frame t uses frames t-1 and t-2 only; the first frames, which have none inside the sequence, repeat the first
    frame that has (velocity and rotation change: frame 1; acceleration: frame 2), so a crop of a clip gets the
    features that the crop alone gives."""
    p, q = np.asarray(positions, np.float64), np.asarray(rotations, np.float64)
    T = p.shape[-3]
    if T < 3:
        raise ValueError(f"motion features need at least 3 frames, got {T}")
    theta = heading_angle(spec.facing(p))  # (N, T)
    inv = yaw_quat(-theta)[..., None, :]
    d = p[..., 1:, :, :] - p[..., :-1, :, :]
    vel = quat.mul_vec(inv[..., 1:, :, :], d)  # frame t's displacement in frame t's facing
    vel = np.concatenate([vel[..., :1, :, :], vel], axis=-3)
    acc = vel[..., 2:, :, :] - vel[..., 1:-1, :, :]
    acc = np.concatenate([acc[..., :1, :, :], acc[..., :1, :, :], acc], axis=-3)
    r6 = quat.to_6d(quat.mul(inv + q * 0, q))
    dr = r6[..., 1:, :, :] - r6[..., :-1, :, :]
    dr = np.concatenate([dr[..., :1, :, :], dr], axis=-3)
    turn = np.angle(np.exp(1j * (theta[..., 1:] - theta[..., :-1])))
    turn = np.concatenate([turn[..., :1], turn], axis=-1)[..., None]
    flat = lambda x: x.reshape(*x.shape[:-2], -1)  # noqa: E731
    return np.concatenate([flat(vel), flat(acc), flat(dr), turn], axis=-1)


@dataclass
class JudgeConfig:
    features: int = 0  # 12·J + 1
    num_styles: int = 0  # styles; the logits have one more, ``static``
    num_joints: int = 0
    channels: int = 96
    kernels: list[int] = field(default_factory=lambda: [3, 3, 3, 3])
    dilations: list[int] = field(default_factory=lambda: [1, 2, 4, 1])
    dropout: float = 0.2
    min_frames: int = 10
    architecture: str = "conv"  # or "recurrent" (ARCHITECTURES)

    def to_json(self) -> dict:
        return asdict(self)

    @classmethod
    def from_json(cls, d: dict) -> "JudgeConfig":
        return cls(**d)


class StyleJudge(nn.Module):
    """(B, T, features) raw motion features -> (B, num_styles + 1) logits (the last: ``static``), for any T."""

    def __init__(self, cfg: JudgeConfig, stats: dict | None = None):
        super().__init__()
        if cfg.features <= 0 or cfg.num_styles < 2:
            raise ValueError(f"a style judge needs features and at least 2 styles (got {cfg.features}, "
                             f"{cfg.num_styles})")
        if cfg.architecture not in ARCHITECTURES:
            raise ValueError(f"judge architecture {cfg.architecture!r}: not one of {', '.join(ARCHITECTURES)}")
        if len(cfg.kernels) != len(cfg.dilations) or any(k % 2 == 0 for k in cfg.kernels):
            raise ValueError(f"judge kernels must be odd and one per dilation, got {cfg.kernels} / {cfg.dilations}")
        self.cfg = cfg
        s = stats or {}
        mean = s.get("mean", np.zeros(cfg.features))
        std = np.maximum(np.asarray(s.get("std", np.ones(cfg.features))), STD_FLOOR)
        self.register_buffer("feature_mean", torch.as_tensor(np.asarray(mean, dtype=np.float32)))
        self.register_buffer("feature_std", torch.as_tensor(np.asarray(std, dtype=np.float32)))
        C = cfg.channels
        if cfg.architecture == "recurrent":
            self.gru = nn.GRU(cfg.features, C, batch_first=True)
        else:
            self.convs = nn.ModuleList([
                nn.Conv1d(cfg.features if i == 0 else C, C, k, padding=d * (k // 2), dilation=d)
                for i, (k, d) in enumerate(zip(cfg.kernels, cfg.dilations))])
        self.dropout = nn.Dropout(cfg.dropout)
        self.head = nn.Linear(2 * C, cfg.num_styles + 1)

    def embed(self, x: torch.Tensor) -> torch.Tensor:
        x = (x - self.feature_mean) / self.feature_std
        if self.cfg.architecture == "recurrent":
            h, last = self.gru(x)
            return self.dropout(torch.cat([last[0], h.mean(dim=1)], dim=1))
        h = x.transpose(1, 2)
        for i, conv in enumerate(self.convs):
            y = F.gelu(conv(h))
            h = y if i == 0 else h + y
        return self.dropout(torch.cat([h.mean(dim=2), h.amax(dim=2)], dim=1))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.head(self.embed(x))


def from_config(config: dict) -> StyleJudge:
    """The (untrained) judge a saved ``kind: style-judge`` config describes (:func:`rsmt.checkpoint.load`)."""
    return StyleJudge(JudgeConfig.from_json(config["model"]))
