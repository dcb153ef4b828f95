"""The style judge (``rsmt train judge``, :mod:`rsmt.models.judge`) applied to sequences of global joint positions and
rotations: it reads motion, and calls a held pose or an interpolation ``static`` (docs/design.md §5).

>>> judge = load_style_judge()                       # the bundled one (Bandai-Namco skeleton, 6 styles + static)
>>> judge.predict(positions, rotations)              # (N,) indices into judge.classes (styles, then "static")
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rsmt.evaluation.style import StyleScorer, load_scorer
from rsmt.models.judge import STATIC, motion_features

KIND = "style-judge"


class StyleJudgeScorer(StyleScorer):
    """A trained style judge with its skeleton; ``classes[i]`` names output ``i``: ``styles`` then ``static``."""

    what = "style judge"

    def __init__(self, model, config: dict, folder: Path, digest: str, device: str = "cpu"):
        super().__init__(model, config, folder, digest, device)
        self.classes: list[str] = self.styles + [STATIC]
        self.static = len(self.styles)
        self.sessions: list[list[str]] = [list(g) for g in config.get("sessions") or []]
        self.fitted_takes: set[str] = set(config.get("fitted_takes") or [])  # unseen-split takes it was fitted on
        self.architecture: str = model.cfg.architecture  # "conv" or "recurrent" (rsmt.models.judge.ARCHITECTURES)

    def _features(self, p: np.ndarray, q: np.ndarray) -> np.ndarray:
        return motion_features(p, q, self.spec)

    def session_of(self, style: str) -> int:
        """Index of the capture session holding ``style`` (-1: none recorded)."""
        return next((i for i, g in enumerate(self.sessions) if style in g), -1)


def load_style_judge(folder: str | Path | None = None, device: str = "cpu") -> StyleJudgeScorer:
    """The style judge in a run or model folder; default: the bundled one."""
    return load_scorer(StyleJudgeScorer, KIND, folder, device)
