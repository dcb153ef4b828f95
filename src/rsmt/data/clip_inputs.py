"""What an engine reads of clips, torch-free: one definition for the PyTorch engine
(:class:`rsmt.inference.transition.Transition`) and the exported graphs' runtime (:class:`rsmt.runtime.Runtime`).

A :class:`ClipInputs` has the model's ``skeleton``, its bound ``spec`` and its frame rate ``fps``; clips of other
humanoid skeletons go onto the model's through :mod:`rsmt.data.foreign`. :func:`filled_phase` fills the frames too
close to a clip's ends for the phase model's window from the nearest labelled one.
"""

from __future__ import annotations

import numpy as np

from rsmt.data import features
from rsmt.data.constants import STYLE_FRAMES
from rsmt.data.foreign import load_clip_for, to_model
from rsmt.data.phase_features import phase_vector
from rsmt.errors import DataError, SkeletonError
from rsmt.motion.motion import Motion


def filled_phase(valid: np.ndarray, shift: np.ndarray, velocity: np.ndarray, amplitude: np.ndarray,
                 fps: float) -> np.ndarray:
    """(T, 2M) phase vectors of every frame from the labels of the frames where ``valid`` (T,): a frame without a
    label takes the nearest labelled frame's phase advanced by its phase velocity (Hz) at ``fps``. None when no
    frame is labelled."""
    labelled = np.flatnonzero(valid)
    if len(labelled) == 0:
        return None
    t = np.arange(len(valid))
    after = np.clip(np.searchsorted(labelled, t), 0, len(labelled) - 1)
    before = np.clip(after - 1, 0, len(labelled) - 1)
    near = np.where(np.abs(labelled[before] - t) < np.abs(labelled[after] - t), labelled[before], labelled[after])
    advanced = shift[near] + velocity[near] * ((t - near) / fps)[:, None]
    return phase_vector(advanced, amplitude[near]).astype(np.float32)


class ClipInputs:
    """The clip-level inputs of an engine with ``skeleton``, ``spec`` and ``fps`` (set by the subclass)."""

    skeleton = spec = None
    fps: float = 30.0

    def check(self, motion: Motion, what: str) -> None:
        if motion.skeleton.names != self.skeleton.names:
            raise SkeletonError(f"{what}: its skeleton ({motion.skeleton.num_joints} joints, root "
                                f"{motion.skeleton.names[0]!r}) does not match the model's "
                                f"({self.spec.spec.name}, {self.skeleton.num_joints} joints)")

    def load_clip(self, path, what: str = "clip", given: dict | None = None):
        """(file, motion on the model's skeleton at the file's rate, way back or None) of a BVH clip (a path or a
        file already read) of the model's or any other humanoid skeleton: :func:`rsmt.data.foreign.load_clip_for`
        on the model's skeleton, what the commands and ``rsmt studio`` load every clip with."""
        return load_clip_for(self.skeleton, self.spec.spec, path, what, given)

    def on_model(self, motion: Motion, what: str = "clip"):
        """(``motion`` on the model's skeleton, the way back or None): a clip of another humanoid skeleton is
        retargeted (:mod:`rsmt.data.foreign`, ``docs/retarget.md``); one of the model's passes through."""
        return to_model(motion, self.skeleton, what=what)

    def style_features(self, style: Motion) -> np.ndarray:
        """(120, 12J) style-clip features from the first 120 frames of ``style`` at the model's fps."""
        style = self.on_model(style, "style clip")[0]
        self.check(style, "style clip")
        style = style.resample(self.fps)
        if style.num_frames < STYLE_FRAMES:
            raise DataError(f"style clip has {style.num_frames} frames at {self.fps:g} fps; it needs at least "
                            f"{STYLE_FRAMES}")
        g_rot, g_pos = style.slice(0, STYLE_FRAMES).fk()
        return features.style_features(g_pos, g_rot, self.spec).astype(np.float32)

    def _globals(self, motion: Motion, frames: int, what: str, offset=None):
        """Global rotations and positions (frames, J, ·) of the last ``frames`` frames of ``motion`` (at the model's
        fps), the root moved by ``offset`` (dx, dz)."""
        motion = self.on_model(motion, what)[0]
        self.check(motion, what)
        motion = motion.resample(self.fps)
        if motion.num_frames < frames:
            raise DataError(f"{what} has {motion.num_frames} frames; it needs at least {frames}")
        g_rot, g_pos = motion.slice(motion.num_frames - frames).fk()
        if offset is not None:
            g_pos = g_pos + np.array([offset[0], 0.0, offset[1]])
        return g_rot, g_pos
