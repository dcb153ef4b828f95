"""Runners of the folded step (:mod:`rsmt.export.fused`): what they share (:class:`FoldedRunner`, also under
:class:`rsmt.export.onnx.OnnxRunner`) and the folded step in PyTorch (:class:`FusedRunner`), driven like
:class:`rsmt.inference.transition.Transition`.
"""

from __future__ import annotations

import numpy as np
import torch

from rsmt.data.runner import Pose, Runner, Window, recorded_style_strength
from rsmt.export.fused import fused
from rsmt.export.packing import TransitionInputs, folded_inputs
from rsmt.models.sampler import StyleSampler


class FoldedRunner(Runner):
    """What the runners of the folded step share (:class:`FusedRunner` here, :class:`rsmt.export.onnx.OnnxRunner`):
    the inputs in float64 numpy (as the exported graphs' users build them), then :func:`folded_inputs`. The recurrent
    state is the step's tensors after ``pose`` and ``phase``, in the order of ``state_names``. A subclass runs the
    prepare graph in ``_transition`` and one step in ``_warm_up``, ``_ready`` and ``_advance``."""

    def __init__(self, spec, num_joints: int, phase_scale):
        super().__init__(spec, num_joints)
        self.phase_scale = np.asarray(phase_scale, dtype=np.float32)
        self.positions = self.rotations = self.attention = None  # (frames, B, J, ·) world history of the transition

    def _array(self, x) -> np.ndarray:
        return np.asarray(x, dtype=np.float64)

    def _begin(self, window: Window, phase, style_clip, frames: int, style_strength=None):
        x = folded_inputs(window, phase, style_clip, self.phase_scale)
        return x, self._transition(x, frames, style_strength)

    def _transition(self, x: TransitionInputs, frames: int, style_strength=None):
        """The per-transition constants of the inputs ``x`` and the style strength (None: 1, or (B,) float32, checked)
        (stored); returns the initial recurrent state."""
        raise NotImplementedError


class FusedRunner(FoldedRunner):
    """The folded step in PyTorch, driven like :class:`rsmt.inference.transition.Transition` (``start(...)`` once per
    transition, ``step()`` per frame for the batch, world poses out): what the exported graphs compute, without
    onnxruntime. ``compile=True`` compiles the step with ``torch.compile`` (frozen weights; each new batch size
    compiles first unless ``dynamic=True``). Like the exported step: no target noise, no ``height_pull``."""

    def __init__(self, sampler: StyleSampler, config: dict, compile: bool = False, dynamic: bool = False):
        from rsmt.motion.skeleton import Skeleton
        from rsmt.motion.spec import SkeletonSpec

        skeleton = Skeleton.from_json(config["skeleton"])
        self.sampler = sampler
        self.null_style = sampler.has_null_style
        self.style_strength = recorded_style_strength(config)  # as Transition's default
        self.phase_dim = 2 * sampler.cfg.phase_channels
        self.prepare_module, self.step_module = fused(sampler, config)
        super().__init__(SkeletonSpec.from_json(config["spec"]).bind(skeleton), skeleton.num_joints,
                         self.step_module.phase_scale)
        self._step = self.step_module
        if compile:
            self._step = torch.compile(self.step_module, dynamic=dynamic,
                                       options={"freezing": True, "cpp_wrapper": True})
        self._n_state = len(self.step_module.state_names)
        self._consts, self._window, self._tta, self.state = (), (), (), ()

    @torch.no_grad()
    def start(self, context_positions, context_rotations, context_phase, target_positions, target_rotations,
              frames: int, style_clip, style_strength=None) -> None:
        """As :meth:`rsmt.export.onnx.OnnxRunner.start`."""
        super().start(context_positions, context_rotations, context_phase, target_positions, target_rotations, frames,
                      style_clip, style_strength=style_strength)

    def _transition(self, x: TransitionInputs, frames: int, style_strength=None):
        t = torch.from_numpy
        strength = () if style_strength is None else (t(style_strength),)
        self._consts = self.prepare_module(*map(t, x.prepare), *strength)
        self._window = tuple(map(t, x.window))
        B = x.pose.shape[0]
        self._tta = (frames - 1 - torch.arange(frames))[:, None].expand(-1, B).contiguous().unbind(0)
        return tuple(self.sampler.initial_state(B))

    def _warm_up(self, x: TransitionInputs, k: int, tta: int, state):  # eager: its outputs are not used
        t = torch.from_numpy
        remaining = torch.full((x.pose.shape[0],), tta, dtype=torch.long)
        out = self.step_module(t(x.pose[:, k]), t(x.phase[:, k]), *state, remaining, *self._window, *self._consts)
        return out[2:self._n_state]

    def _ready(self, x: TransitionInputs, k: int, state, frames: int) -> None:
        t = torch.from_numpy
        self.state = (t(x.pose[:, k]).contiguous(), t(x.phase[:, k]).contiguous(), *state)
        B, J = x.pose.shape[0], self.num_joints
        self.positions = torch.zeros(frames, B, J, 3)  # world
        self.rotations = torch.zeros(frames, B, J, 4)
        T = self._consts[2].shape[-1] if self.step_module.use_attention else 0  # s_keys (B, C, T')
        self.attention = torch.zeros(frames, B, T) if self.step_module.use_attention else None

    @torch.no_grad()
    def _advance(self, i: int):
        """The next frame of every transition in the batch: a ``Pose`` of (B, J, 3) and (B, J, 4) world tensors."""
        out = self._step(*self.state, self._tta[i], *self._window, *self._consts)
        n = self._n_state
        self.state = out[:n]
        self.positions[i], self.rotations[i] = out[n], out[n + 1]
        if self.attention is not None:
            self.attention[i] = out[n + 2][:, 0]
        return Pose(self.positions[i], self.rotations[i])
