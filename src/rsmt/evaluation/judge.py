"""The style judge (``rsmt train judge``, :mod:`rsmt.models.judge`) applied to sequences of global joint positions and
rotations: it reads motion, and calls a held pose or an interpolation ``static`` (docs/design.md §5).

>>> judge = load_style_judge()                       # the bundled one (Bandai-Namco skeleton, 6 styles + static)
>>> judge.predict(positions, rotations)              # (N,) indices into judge.classes (styles, then "static")
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from rsmt import checkpoint as ckpt
from rsmt.errors import DataError, SkeletonError
from rsmt.evaluation.style import StyleScorer, _array
from rsmt.models.judge import STATIC, motion_features

KIND = "style-judge"


class StyleJudgeScorer(StyleScorer):
    """A trained style judge with its skeleton; ``classes[i]`` names output ``i``: ``styles`` then ``static``."""

    def __init__(self, model, config: dict, folder: Path, digest: str, device: str = "cpu"):
        super().__init__(model, config, folder, digest, device)
        self.classes: list[str] = self.styles + [STATIC]
        self.static = len(self.styles)
        self.sessions: list[list[str]] = [list(g) for g in config.get("sessions") or []]

    def style_features(self, positions, rotations) -> np.ndarray:
        """(N, T, J, 3) positions, (N, T, J, 4) rotations -> (N, T, 12·J + 1) motion features (checked shapes)."""
        p, q = _array(positions, "positions", 3), _array(rotations, "rotations", 4)
        J = self.skeleton.num_joints
        if p.shape[2] != J or q.shape[2] != J:
            raise SkeletonError(f"the style judge {self.folder} wants the {J} joints of its {self.spec.spec.name} "
                                f"skeleton, got {p.shape[2]}")
        if p.shape[:2] != q.shape[:2]:
            raise DataError(f"positions {p.shape} and rotations {q.shape} disagree in sequences or frames")
        if p.shape[1] < self.min_frames:
            raise DataError(f"the style judge needs at least {self.min_frames} frames, got {p.shape[1]}")
        return motion_features(p, q, self.spec)

    def logits(self, positions, rotations, batch_size: int = 256) -> np.ndarray:
        f = self.style_features(positions, rotations)
        out = [np.zeros((0, len(self.classes)), dtype=np.float32)]
        with torch.no_grad():
            for s in range(0, len(f), batch_size):
                x = torch.as_tensor(f[s:s + batch_size], dtype=torch.float32, device=self.device)
                out.append(self.model(x).cpu().numpy())
        return np.concatenate(out)

    def session_of(self, style: str) -> int:
        """Index of the capture session holding ``style`` (-1: none recorded)."""
        return next((i for i, g in enumerate(self.sessions) if style in g), -1)


def load_style_judge(folder: str | Path | None = None, device: str = "cpu") -> StyleJudgeScorer:
    """The style judge in a run or model folder (config.json + model.safetensors); default: the bundled one."""
    folder = Path(folder) if folder else ckpt.bundled(KIND)
    model, config = ckpt.load(folder, KIND)
    try:
        return StyleJudgeScorer(model, config, folder, model.weights_digest, device)
    except (KeyError, TypeError, ValueError) as e:
        raise ckpt.CheckpointError(f"{folder}: style judge config is incomplete ({e})") from None
