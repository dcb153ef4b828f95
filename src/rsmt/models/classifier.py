"""A small style classifier on real clips, to score the style of generated motion (docs/design.md §5.5:
the style accuracy of generated motion, a number the paper leaves out).

Input: per-frame style features (:func:`rsmt.data.features.style_features`: root-local joint velocities, positions
relative to the root and 6D rotations, 12·J per frame), z-scored with the cache's ``style_mean`` / ``style_std``
(buffers, std clamped at 0.05 as in the sampler). A stack of "same"-padded Conv1d layers, temporal mean pooling and a
linear layer over the styles: any crop of at least ``min_frames`` frames gets one set of logits.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

STD_FLOOR = 0.05  # as StyleSampler: features that hardly vary in the train split are not blown up


@dataclass
class ClassifierConfig:
    features: int = 0  # per-frame style features (12·J), from the data
    num_styles: int = 0  # classes: the styles of the train split, in ``config.json``'s "styles" order
    num_joints: int = 0
    channels: int = 128
    kernels: list[int] = field(default_factory=lambda: [5, 5, 3, 3])  # "same" padding: output length = input length
    dropout: float = 0.1
    min_frames: int = 10  # shortest crop the classifier is trained and meant for

    def to_json(self) -> dict:
        return asdict(self)

    @classmethod
    def from_json(cls, d: dict) -> "ClassifierConfig":
        return cls(**d)


class StyleClassifier(nn.Module):
    """(B, T, features) raw style features -> (B, num_styles) logits, for any T (trained on 10..120 frames)."""

    def __init__(self, cfg: ClassifierConfig, stats: dict | None = None):
        super().__init__()
        if cfg.features <= 0 or cfg.num_styles < 2:
            raise ValueError(f"a style classifier needs features and at least 2 styles (got {cfg.features}, "
                             f"{cfg.num_styles})")
        if any(k % 2 == 0 for k in cfg.kernels):
            raise ValueError(f"conv kernels must be odd for 'same' padding, got {cfg.kernels}")
        self.cfg = cfg
        s = stats or {}
        mean = s.get("style_mean", np.zeros(cfg.features))
        std = np.maximum(np.asarray(s.get("style_std", np.ones(cfg.features))), STD_FLOOR)
        self.register_buffer("style_mean", torch.as_tensor(np.asarray(mean, dtype=np.float32)))
        self.register_buffer("style_std", torch.as_tensor(np.asarray(std, dtype=np.float32)))
        C = cfg.channels
        self.convs = nn.ModuleList([nn.Conv1d(cfg.features if i == 0 else C, C, k, padding=k // 2)
                                    for i, k in enumerate(cfg.kernels)])
        self.dropout = nn.Dropout(cfg.dropout)
        self.head = nn.Linear(C, cfg.num_styles)

    def layers(self, x: torch.Tensor) -> list[torch.Tensor]:
        """(B, T, features) -> each conv layer's activations (B, channels, T), input layer first."""
        h = ((x - self.style_mean) / self.style_std).transpose(1, 2)
        out = []
        for i, conv in enumerate(self.convs):
            y = F.relu(conv(h))
            h = y if i == 0 else h + y  # residual after the input layer (same shape: "same" padding)
            out.append(h)
        return out

    def embed(self, x: torch.Tensor) -> torch.Tensor:
        """(B, T, features) -> (B, channels): the temporal mean of the last conv layer's activations."""
        return self.dropout(self.layers(x)[-1].mean(dim=2))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.head(self.embed(x))


def from_config(config: dict) -> StyleClassifier:
    """The (untrained) classifier a saved ``kind: style-classifier`` config describes (:func:`rsmt.checkpoint.load`)."""
    return StyleClassifier(ClassifierConfig.from_json(config["model"]))
