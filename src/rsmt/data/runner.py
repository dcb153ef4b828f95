"""The per-frame engine's contract, :class:`Runner`: ``start(...)`` once per transition, ``step()`` per frame, ``done``.

Three runners implement it: the engine (:class:`rsmt.inference.transition.Transition`, the sampler in PyTorch), the
folded step in PyTorch (:class:`rsmt.export.runners.FusedRunner`) and the exported graphs in onnxruntime
(:class:`rsmt.export.onnx.OnnxRunner`). What they share is here, once: the argument checks, the window frame of a
transition (facing +Z at the last context frame, origin under its root; see ``docs/conventions.md``), the warm-up of
the recurrent state on the context, and the frame bookkeeping. A runner supplies its array type and four steps
(:meth:`Runner._begin`, :meth:`Runner._warm_up`, :meth:`Runner._ready`, :meth:`Runner._advance`); the recurrent state
passes through them as an opaque value (:mod:`rsmt.models.cores`).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, NamedTuple

import numpy as np

from rsmt.data import features
from rsmt.data.constants import CONTEXT_FRAMES, STYLE_FRAMES
from rsmt.errors import DataError
from rsmt.motion import quat

MAX_FRAMES = 1000  # one transition; longer motions chain segments
UNIT_TOLERANCE = 1e-3  # how far a rotation's norm may be from 1 (float32 data is some 1e-7 off)
MAX_MAGNITUDE = 1e6  # the largest value an input array may hold (positions in cm: 10 km), well within float32


class Pose(NamedTuple):
    """One frame of a batch, world coordinates (torch tensors, or numpy arrays from :class:`OnnxRunner
    <rsmt.export.onnx.OnnxRunner>`)."""

    positions: Any  # (B, J, 3) world
    rotations: Any  # (B, J, 4) world (w, x, y, z)


class Window(NamedTuple):
    """A batch of transitions in their window frames (numpy or torch, as the runner's arrays). Frames: the
    ``CONTEXT_FRAMES`` context frames, then the frame before the target, then the target."""

    theta: Any  # (B,) yaw of the window frame (radians about +Y)
    origin: Any  # (B, 3) its origin (world, on the ground under the last context frame's root)
    pos: Any  # (B, C + 2, P, 3) positions of the spec's position joints
    vel: Any  # (B, C + 2, P, 3) their per-frame displacement (0 at the first frame and at the frame before the target)
    rot6d: Any  # (B, C + 2, J, 6) rotations of all joints


def window_frames(spec, context_positions, context_rotations, target_positions, target_rotations) -> Window:
    """The window frame of each transition and its frames in it, from world joint positions (B, ·, J, 3) and rotations
    (B, ·, J, 4) of the context and the target's two frames (numpy or torch, computed in the arrays' precision)."""
    cp, cr, tp, tr = context_positions, context_rotations, target_positions, target_rotations
    ground = cp.new_tensor([1.0, 0.0, 1.0]) if quat._is_torch(cp) else np.array([1.0, 0.0, 1.0])
    theta = features.heading_angle(spec.facing(cp[:, -1]))
    origin = cp[:, -1, 0] * ground
    wp, wr = features.to_window(quat._cat([cp, tp], 1), quat._cat([cr, tr], 1), theta, origin)
    P = spec.position_joints
    pos = wp[:, :, P]
    vel = quat._cat([pos[:, :1] * 0, pos[:, 1:] - pos[:, :-1]], 1)
    vel[:, CONTEXT_FRAMES] = 0.0  # the context's end and the target are not neighbours
    vel[:, -1] = pos[:, -1] - pos[:, -2]
    return Window(theta, origin, pos, vel, quat.to_6d(wr))


def check_transition(num_joints: int, context_positions, context_rotations, context_phase, target_positions,
                     target_rotations, frames, style_clip, phase_dim: int | None = None) -> int:
    """The one check of every runner's :meth:`Runner.start` arguments: a one-line DataError naming the argument for a
    wrong shape or batch, an array that is not of real numbers (strings, objects, complex, bool; a ragged list), a
    NaN or infinite value or one beyond :data:`MAX_MAGNITUDE`, or a rotation that is not a unit quaternion (within
    :data:`UNIT_TOLERANCE`); ``phase_dim``: the runner's phase vector size (2M; None: not checked). The style clip is
    :data:`STYLE_FRAMES` frames of 12·J features. Returns ``frames``."""
    try:
        n = int(frames)
    except (TypeError, ValueError, OverflowError):
        n = 0
    if isinstance(frames, (bool, np.bool_)) or n != frames or not 1 <= n <= MAX_FRAMES:
        raise DataError(f"transition length must be 1..{MAX_FRAMES} frames, got {frames}")
    J = num_joints
    expect = [("context positions", context_positions, (CONTEXT_FRAMES, J, 3)),
              ("context rotations", context_rotations, (CONTEXT_FRAMES, J, 4)),
              ("context phase", context_phase, (CONTEXT_FRAMES, phase_dim)),
              ("target positions", target_positions, (2, J, 3)), ("target rotations", target_rotations, (2, J, 4)),
              ("style clip", style_clip, (STYLE_FRAMES, 12 * J))]
    batch = None
    for what, x, want in expect:
        a = _numbers(what, x)
        shape = a.shape
        ok = len(shape) == len(want) + 1 and all(w is None or s == w for s, w in zip(shape[1:], want))
        if not ok:
            dims = ", ".join("·" if w is None else str(w) for w in want)
            raise DataError(f"the {what} must be (batch, {dims}), got {shape}")
        if batch is not None and shape[0] != batch:
            raise DataError(f"the {what} have batch {shape[0]}, the context positions {batch}")
        batch = shape[0]
        if batch == 0:
            raise DataError(f"the {what} hold no transition (batch 0)")
        _check_values(what, a)
    return n


def _numbers(what: str, x) -> np.ndarray:
    """``x`` as a numpy array of real numbers (no copy where it is one), or a one-line DataError naming ``what``."""
    try:
        a = np.asarray(x)
    except (TypeError, ValueError, RuntimeError) as e:  # ragged lists, a CUDA or grad-tracking tensor, bfloat16
        msg = " ".join(str(e).split())[:200]
        raise DataError(f"the {what} must be an array of numbers ({type(e).__name__}: {msg})") from None
    if a.dtype.kind not in "fiu":
        raise DataError(f"the {what} must be real numbers (a float or int array), got dtype {a.dtype}")
    return a


def _check_values(what: str, a: np.ndarray) -> None:
    """No NaN, infinity or value beyond MAX_MAGNITUDE; rotations unit quaternions. The first bad one is named by its
    (transition, frame, joint) index."""
    def where(bad) -> str:
        return ", ".join(map(str, np.argwhere(bad)[0]))

    lo, hi = a.min(), a.max()  # two passes without a temporary (a NaN propagates); the bad value found after
    if not (np.isfinite(lo) and np.isfinite(hi)):
        raise DataError(f"the {what} hold NaN or infinite values (first at [{where(~np.isfinite(a))}])")
    if max(-float(lo), float(hi)) > MAX_MAGNITUDE:
        big = np.abs(a) > MAX_MAGNITUDE
        raise DataError(f"the {what} hold {a[tuple(np.argwhere(big)[0])]:g} at [{where(big)}]; values must be within "
                        f"{MAX_MAGNITUDE:g}")
    if what.endswith("rotations"):
        off = np.abs(np.linalg.norm(a.astype(np.float64), axis=-1) - 1.0) > UNIT_TOLERANCE
        if off.any():
            k = tuple(np.argwhere(off)[0])
            raise DataError(f"the {what} must be unit quaternions (w, x, y, z): the one at [{where(off)}] has norm "
                            f"{np.linalg.norm(a[k].astype(np.float64)):.6g}")


def recorded_style_strength(config: dict) -> float | None:
    """The default style strength a sampler checkpoint's config records (its ``"inference"`` entry, written by
    ``tools/bundle_run.py --style-strength``), or None (1, as trained)."""
    return (config.get("inference") or {}).get("style_strength")


def check_style_strength(strength, null_style, batch: int):
    """The style strength of a batch of ``batch`` transitions for the sampler's prepare step: None (1 everywhere, the
    conditioning as trained) or a float32 numpy array (B,). ``strength``: None, a number or one per transition, each
    finite and >= 0; ``null_style``: whether the sampler has a learned null style (a bool, or the sampler: trained with
    style dropout), without which only 1 is possible (:meth:`rsmt.models.sampler.StyleSampler.prepare`). A one-line
    DataError otherwise."""
    if strength is None:
        return None
    shown = strength if np.ndim(strength) == 0 else np.asarray(strength).tolist()  # one line
    try:
        w = np.asarray(strength, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        w = np.array([np.nan])
    if w.size not in (1, batch) or not np.isfinite(w).all() or (w < 0).any():
        raise DataError(f"style strength must be a finite number >= 0 (or one per transition), got {shown}")
    if not isinstance(null_style, (bool, np.bool_)):
        null_style = null_style.has_null_style
    if (w != 1).any() and not null_style:
        raise DataError("this sampler was trained without style dropout (it has no null style), so its style "
                        "strength is fixed at 1")
    return None if (w == 1).all() else np.ascontiguousarray(np.broadcast_to(w, (batch,)), dtype=np.float32)


def land(positions: np.ndarray, target_root: np.ndarray) -> np.ndarray:
    """Landing correction for a transition on retargeted clips: the generated frames (frames, J, 3) moved, whole body,
    by ``(i + 1) / frames`` of the last frame's horizontal root miss at frame ``i``, so that the last frame's root
    is over ``target_root``. On retargeted input the model misses the target's ground position by more than on its
    own data (up to 5 cm, against 0.4-0.8 cm); spread over the transition the correction is a constant drift of
    miss / frames per frame (0.1-0.3 cm), and it starts where the context ends. The root height is the height
    pull's (step()); the correction leaves it as it is."""
    miss = target_root - positions[-1, 0]
    miss[1] = 0.0
    ramp = np.arange(1, len(positions) + 1, dtype=np.float64) / len(positions)
    return positions + ramp[:, None, None] * miss



class Runner(ABC):
    """The per-frame engine: ``start(...)`` once per transition, ``step()`` per frame for the whole batch (a world
    ``Pose``), ``done`` once the transition's frames are out (and before the first ``start``).

    ``start(context_positions, context_rotations, context_phase, target_positions, target_rotations, frames,
    style_clip)``: world positions (B, 10, J, 3) and rotations (B, 10, J, 4) of the last 10 frames, their phase vectors
    (B, 10, 2M), the target and the frame before it (B, 2, J, ·), the frames to generate (the last one lands on the
    target) and the style clip's features (B, 120, 12J); ``style_strength=`` (a number or one per transition): how much
    of the style clip's style, 1 as trained, 0 none, above 1 more (default: :attr:`style_strength`; other than 1 only
    for a sampler with a null style, :attr:`null_style`, see :func:`check_style_strength`).
    """

    style_strength = None  # start()'s default style strength (None: 1); a runner may take its checkpoint's
    null_style = False  # whether the sampler has a learned null style (trained with style dropout)
    phase_dim = None  # the phase vectors' size (2M), checked by start() where a runner sets it

    def __init__(self, spec, num_joints: int):
        self.spec = spec  # the checkpoint's skeleton spec, bound to its skeleton
        self.num_joints = num_joints
        self.frames = 0  # frames of the transition in progress
        self.i = 0  # frames generated so far
        self.started = False

    @property
    def done(self) -> bool:
        """No frame left to step: True before the first ``start`` and once ``frames`` frames are out."""
        return self.i >= self.frames

    def start(self, context_positions, context_rotations, context_phase, target_positions, target_rotations,
              frames: int, style_clip, **options) -> None:
        """Begin a batch of B transitions (see the class docstring); ``options`` go to the runner's ``_begin``, with
        ``style_strength`` checked (None or (B,) float32, :func:`check_style_strength`)."""
        self.frames = self.i = 0  # a start that fails leaves no transition to step
        frames = check_transition(self.num_joints, context_positions, context_rotations, context_phase,
                                  target_positions, target_rotations, frames, style_clip, self.phase_dim)
        strength = options.get("style_strength")
        options["style_strength"] = check_style_strength(self.style_strength if strength is None else strength,
                                                         self.null_style, int(np.shape(context_positions)[0]))
        cp, cr, ph, tp, tr, sc = map(self._array, (context_positions, context_rotations, context_phase,
                                                   target_positions, target_rotations, style_clip))
        context, state = self._begin(window_frames(self.spec, cp, cr, tp, tr), ph, sc, frames, **options)
        for k in range(CONTEXT_FRAMES - 1):  # the recurrent state's warm-up on the context (its outputs are not used)
            state = self._warm_up(context, k, frames + CONTEXT_FRAMES - 2 - k, state)
        self._ready(context, CONTEXT_FRAMES - 1, state, frames)
        self.frames, self.started = frames, True

    def step(self):
        """The next frame of every transition in the batch, in world coordinates (a ``Pose``)."""
        i = self.i
        if i >= self.frames:
            if not self.started:
                raise DataError("no transition started: call start() first")
            raise DataError(f"the transition is complete ({self.frames} frames); call start() again")
        pose = self._advance(i)
        self.i = i + 1
        return pose

    def _require_started(self) -> None:
        if not self.started:
            raise DataError("no transition started: call start() first")

    # --- what a runner supplies ----------------------------------------------------------------------------------
    @abstractmethod
    def _array(self, x):
        """An argument of ``start`` as the runner's array (type and precision of its window-frame computation)."""

    @abstractmethod
    def _begin(self, window: Window, phase, style_clip, frames: int, **options) -> tuple[Any, Any]:
        """The per-transition constants (stored on the runner); returns (whatever ``_warm_up`` and ``_ready`` read
        of the context, the recurrent state before the first frame). ``options``: ``start``'s, ``style_strength``
        checked (None: 1, or (B,) float32 numpy)."""

    @abstractmethod
    def _warm_up(self, context, k: int, tta: int, state):
        """One step from context frame ``k`` with ``tta`` frames remaining; returns the next recurrent state."""

    @abstractmethod
    def _ready(self, context, k: int, state, frames: int) -> None:
        """The per-frame state from context frame ``k`` and the warmed-up recurrent state; the per-frame buffers."""

    @abstractmethod
    def _advance(self, i: int):
        """Frame ``i`` (``frames - 1 - i`` remaining after it): the next state, the world ``Pose``."""
