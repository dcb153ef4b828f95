"""Style accuracy of motion: a style classifier trained on real clips (``rsmt train classifier``) applied to sequences
of global joint positions and rotations (docs/design.md §5.5).

>>> clf = load_style_classifier()                    # the bundled one (Bandai-Namco skeleton, 6 styles)
>>> clf.predict(positions, rotations)                # (N, T, J, 3) cm, (N, T, J, 4) wxyz -> (N,) class indices
>>> [clf.styles[i] for i in clf.predict(positions, rotations)]
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from rsmt import checkpoint as ckpt
from rsmt.assets import bundled
from rsmt.data import features
from rsmt.errors import DataError, SkeletonError
from rsmt.models.classifier import StyleClassifier
from rsmt.motion.skeleton import Skeleton
from rsmt.motion.spec import SkeletonSpec

KIND = "style-classifier"


def _array(x, name: str, last: int) -> np.ndarray:
    if isinstance(x, torch.Tensor):
        x = x.detach().cpu().numpy()
    x = np.asarray(x, dtype=np.float64)
    if x.ndim != 4 or x.shape[-1] != last:
        raise DataError(f"{name} must have shape (N, T, J, {last}), got {x.shape}")
    return x


class StyleScorer:
    """A trained style classifier with its skeleton; ``styles[i]`` names class ``i``. A subclass reads other features
    (:meth:`_features`) and may have other outputs (``classes``)."""

    what = "style classifier"  # in messages

    def __init__(self, model: StyleClassifier, config: dict, folder: Path, digest: str, device: str = "cpu"):
        self.model, self.config, self.folder, self.digest = model, config, folder, digest
        self.styles: list[str] = list(config["styles"])
        self.classes: list[str] = self.styles  # the model's outputs
        self.skeleton = Skeleton.from_json(config["skeleton"])
        self.skeleton_names: list[str] = list(self.skeleton.names)
        self.spec = SkeletonSpec.from_json(config["spec"]).bind(self.skeleton)
        self.min_frames = int(model.cfg.min_frames)
        self.device = torch.device(device)
        self.model.to(self.device).eval()

    def _features(self, p: np.ndarray, q: np.ndarray) -> np.ndarray:
        return features.style_features(p, q, self.spec)

    def style_features(self, positions, rotations) -> np.ndarray:
        """(N, T, J, 3) positions, (N, T, J, 4) rotations -> (N, T, F) the model's input features (checked shapes)."""
        p, q = _array(positions, "positions", 3), _array(rotations, "rotations", 4)
        J = self.skeleton.num_joints
        if p.shape[2] != J or q.shape[2] != J:
            raise SkeletonError(f"the {self.what} {self.folder} wants the {J} joints of its "
                                f"{self.spec.spec.name} skeleton, got {p.shape[2]}")
        if p.shape[:2] != q.shape[:2]:
            raise DataError(f"positions {p.shape} and rotations {q.shape} disagree in sequences or frames")
        if p.shape[1] < self.min_frames:
            raise DataError(f"the {self.what} needs at least {self.min_frames} frames, got {p.shape[1]}")
        return self._features(p, q)

    def logits(self, positions, rotations, batch_size: int = 256) -> np.ndarray:
        """(N, len(classes)) logits, ``batch_size`` sequences at a time."""
        f = self.style_features(positions, rotations)
        out = [np.zeros((0, len(self.classes)), dtype=np.float32)]
        with torch.no_grad():
            for s in range(0, len(f), batch_size):
                x = torch.as_tensor(f[s:s + batch_size], dtype=torch.float32, device=self.device)
                out.append(self.model(x).cpu().numpy())
        return np.concatenate(out)

    def probabilities(self, positions, rotations, batch_size: int = 256) -> np.ndarray:
        """(N, num_styles) softmax probabilities over ``styles``."""
        return torch.softmax(torch.from_numpy(self.logits(positions, rotations, batch_size)), dim=-1).numpy()

    def predict(self, positions, rotations, batch_size: int = 256) -> np.ndarray:
        """(N,) int64 index into ``styles`` of each sequence's most likely style."""
        return self.logits(positions, rotations, batch_size).argmax(axis=-1).astype(np.int64)

    def accuracy(self, positions, rotations, styles) -> float:
        """Fraction of sequences classified as their style names ``styles`` (N,); each must be a class."""
        unknown = sorted({s for s in styles if s not in self.styles})
        if unknown:
            raise DataError(f"style {unknown[0]!r} is not a class of the style classifier ({', '.join(self.styles)})")
        want = np.array([self.styles.index(s) for s in styles])
        return float((self.predict(positions, rotations) == want).mean()) if len(want) else float("nan")


def load_scorer(cls: type[StyleScorer], kind: str, folder: str | Path | None = None, device: str = "cpu"):
    """A ``cls`` scorer over the ``kind`` model in a run or model folder (config.json + model.safetensors); default:
    the bundled one."""
    folder = Path(folder) if folder else bundled(kind)
    model, config = ckpt.load(folder, kind)
    try:
        return cls(model, config, folder, model.weights_digest, device)
    except (KeyError, TypeError, ValueError) as e:
        raise ckpt.CheckpointError(f"{folder}: {cls.what} config is incomplete ({e})") from None


def load_style_classifier(folder: str | Path | None = None, device: str = "cpu") -> StyleScorer:
    """The style classifier in a run or model folder; default: the bundled one."""
    return load_scorer(StyleScorer, KIND, folder, device)
