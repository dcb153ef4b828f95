"""The style judge (``rsmt train judge``, :mod:`rsmt.models.judge`) applied to sequences of global joint positions and
rotations: it reads motion, and calls a held pose or an interpolation ``static`` (docs/design.md §5).

>>> judge = load_style_judge()                       # the bundled one (Bandai-Namco skeleton, 6 styles + static)
>>> judge.predict(positions, rotations)              # (N,) indices into judge.classes (styles, then "static")
>>> judge_clip("transition.bvh", "10:")              # `rsmt judge`: both bundled judges on a clip's frames
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rsmt.evaluation.style import StyleScorer, load_scorer
from rsmt.models.judge import STATIC, motion_features

KIND = "style-judge"
SECOND_JUDGE = "style-judge-recurrent"  # the bundled second judge (rsmt.models.judge, architecture="recurrent")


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

    def ranked(self, positions, rotations) -> dict[str, float]:
        """One sequence (T, J, 3) / (T, J, 4): every class's probability, most likely first."""
        prob = self.probabilities(np.asarray(positions)[None], np.asarray(rotations)[None])[0]
        return {self.classes[k]: float(prob[k]) for k in np.argsort(-prob, kind="stable")}

    def session_of(self, style: str) -> int:
        """Index of the capture session holding ``style`` (-1: none recorded)."""
        return next((i for i, g in enumerate(self.sessions) if style in g), -1)


def load_style_judge(folder: str | Path | None = None, device: str = "cpu") -> StyleJudgeScorer:
    """The style judge in a run or model folder; default: the bundled one."""
    return load_scorer(StyleJudgeScorer, KIND, folder, device)


def bundled_judges() -> list[tuple[str, StyleJudgeScorer]]:
    """The bundled judges by name: the style judge, then the benchmark's second judge (docs/design.md §5.6)."""
    from rsmt.assets import bundled

    return [(name, load_style_judge(bundled(folder))) for name, folder in (("style judge", KIND),
                                                                           ("second judge", SECOND_JUDGE))
            if (bundled(folder) / "model.safetensors").exists()]


def judge_clip(path: str | Path, frames: str | None = None, judges=None, given: dict | None = None) -> dict:
    """``rsmt judge``: what each judge (name, scorer; default :func:`bundled_judges`) calls the frames ``frames``
    (``A:B`` in the file's own frames, end exclusive; default all) of a BVH clip of any humanoid skeleton
    (retargeted onto the judges' as the commands load clips; ``given``: joint roles by hand). Per judge: the classes
    by probability, most likely first."""
    from rsmt.data.foreign import load_clip_for
    from rsmt.errors import DataError
    from rsmt.motion.motion import frame_range

    judges = bundled_judges() if judges is None else judges
    if not judges:
        raise DataError("no style judge is bundled")
    first = judges[0][1]
    _, motion, _ = load_clip_for(first.skeleton, first.spec.spec, path, "clip", given)
    sl = frame_range(frames, motion.num_frames)
    fps = float(first.config.get("fps", 30.0))
    motion = motion.slice(sl.start, sl.stop).resample(fps)
    rot, pos = motion.fk()
    out = {"clip": str(path), "frames": [sl.start, sl.stop], "judged_frames": int(motion.num_frames), "judges": []}
    for name, j in judges:
        if j.skeleton_names != first.skeleton_names:
            raise DataError(f"the {name} reads another skeleton than the {judges[0][0]}")
        if motion.num_frames < j.min_frames:
            raise DataError(f"{path}: frames {sl.start}:{sl.stop} give {motion.num_frames} frames at {fps:g} fps; the "
                            f"{name} needs at least {j.min_frames}")
        out["judges"].append({"judge": name, "architecture": j.architecture, "folder": str(j.folder),
                              "classes": {c: round(p, 4) for c, p in j.ranked(pos, rot).items()}})
    return out
