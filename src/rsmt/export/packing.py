"""The folded step's inputs packed from a batch of transitions (numpy float32, as a graph runtime's user builds
them): the pose vector of the step's state, the window frame as matrices, the context phase in the state's units,
the prepare graph's inputs.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import torch

from rsmt.data.runner import Window
from rsmt.inference.world import WorldPose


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
