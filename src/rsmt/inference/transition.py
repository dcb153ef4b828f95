"""The real-time transition engine: :class:`Transition`.

``start(...)`` once per transition (style tokens, FiLM vectors, attention keys/values, target code, LSTM warm-up on
the context, every per-frame buffer preallocated), then ``step()`` per frame — one model call plus a few tensor ops —
for a batch of characters at once. Frames are produced in each transition's *window frame* (facing +Z at the last
context frame, origin under its root) and handed out in world coordinates.

Motion-level helpers on top: :meth:`Transition.generate` (one transition from clips, output a :class:`Motion` with IK
back to local rotations on the input skeleton) and :meth:`Transition.sequence` (chained key targets with per-segment
durations and styles; the last generated frames become the next context).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from rsmt import checkpoint as ckpt
from rsmt.assets import bundled
from rsmt.data import features
from rsmt.data.clip_inputs import ClipInputs, filled_phase
from rsmt.data.constants import CONTEXT_FRAMES, STYLE_FRAMES
from rsmt.data.runner import MAX_FRAMES, Pose, Runner, Window, check_style_strength, land, recorded_style_strength
from rsmt.errors import DataError
from rsmt.inference.world import WorldPose
from rsmt.models.manifold import SkeletonOps
from rsmt.motion import quat
from rsmt.motion.motion import Motion
from rsmt.motion.skeleton import Skeleton, ik
from rsmt.motion.spec import SkeletonSpec

__all__ = ["CONTEXT_FRAMES", "MAX_FRAMES", "STYLE_FRAMES", "Pose", "Segment", "Transition", "check_style_strength"]


@dataclass
class Segment:
    """One leg of a chained motion: reach ``target`` (a clip whose last frame is the key pose; the frame before it
    gives the target's velocity) in ``frames`` frames, in the style of ``style`` (≥ 120 frames)."""

    target: Motion
    frames: int
    style: Motion
    offset: tuple[float, float] | None = None  # move the target's root by (dx, dz) cm in world XZ


class Transition(ClipInputs, Runner):
    """The engine (:class:`rsmt.data.runner.Runner`'s contract) over the sampler in PyTorch, with the motion-level
    helpers :meth:`generate` and :meth:`sequence` on top (the clip-level inputs: :class:`ClipInputs`)."""

    def __init__(self, checkpoint: str | Path | None = None, phase: str | Path | None = None, device: str = "cpu",
                 height_pull: bool = False, style_strength: float | None = None):
        folder = Path(checkpoint) if checkpoint else bundled("sampler")
        self.model, config = ckpt.load(folder, "sampler")
        self.digest = self.model.weights_digest
        self.device = torch.device(device)
        self.model.to(self.device).eval()
        self.config, self.folder = config, folder
        self.skeleton = Skeleton.from_json(config["skeleton"])
        self.spec = SkeletonSpec.from_json(config["spec"]).bind(self.skeleton)
        self.fps = float(self.model.cfg.fps)
        self.ops = SkeletonOps(self.skeleton.parents, self.skeleton.offsets, self.spec.position_joints,
                               self.spec.feet).to(self.device)
        self.world = WorldPose(self.skeleton.parents, self.skeleton.offsets, self.spec.position_joints,
                               self.spec.feet).to(self.device)
        recorded = config.get("phase_model")  # the phase model its cache was labelled with, when not the bundled one
        self._phase_dir = phase if phase is not None else (recorded if recorded and Path(recorded).is_dir() else None)
        # see step(): close the root-height error over the frames left. Off for a transition from captured motion (the
        # raw model, as benchmarked); sequence() turns it on for segments that start from generated frames.
        self.height_pull = height_pull
        # start()'s default: the one the benchmark chose for this checkpoint (its config's "inference" entry), else 1
        self.style_strength = style_strength if style_strength is not None else recorded_style_strength(config)
        self.phase_dim = 2 * self.model.cfg.phase_channels
        self._phase_model = None
        self._compiled = None  # compile(): the compiled _frame_step
        super().__init__(self.spec, self.skeleton.num_joints)
        # the transition in progress (start()): window frame, per-transition constants, per-frame state and outputs
        self.theta = self.origin = self.prep = self.noise = self.tta = self.state = None
        self._tta, self._frame = (), None
        self.out_pos = self.out_rot6d = self.out_phase = self.attention = None
        self.attention_maps, self.last_phase = [], None  # sequence()'s
        self.landing = []  # sequence()'s: per segment on retargeted clips, the ground miss (cm) that land corrected

    # --- inputs ------------------------------------------------------------------------------------------------------
    @property
    def null_style(self) -> bool:
        """Whether the sampler has a learned null style (trained with style dropout): style strengths other than 1."""
        return self.model.has_null_style

    @property
    def phase_model(self):
        if self._phase_model is None:
            from rsmt.models.phase import load_phase_model

            self._phase_model = load_phase_model(self._phase_dir)[0]
        return self._phase_model

    def phase_of(self, motion: Motion) -> np.ndarray:
        """(T, 2M) phase vectors of every frame of a clip: the phase model's labels; frames too close to the ends
        take the nearest labelled frame's phase advanced by its frequency (phases rotate at F Hz)."""
        from rsmt.phase.label import label_motion

        motion = self.on_model(motion)[0]
        lab = label_motion(self.phase_model, motion, self.spec)
        vec = filled_phase(lab.valid, lab.shift, lab.velocity, lab.amplitude, motion.fps)
        if vec is None:
            raise DataError(f"clip {motion.meta.get('name', '')!r} has {motion.num_frames} frames; phase labels need "
                            f"at least 62 (2 s at 30 fps)")
        return vec

    # --- the engine: start once, step per frame ----------------------------------------------------------------------
    @torch.no_grad()
    def start(self, context_positions, context_rotations, context_phase, target_positions, target_rotations,
              frames: int, style_clip, noise_seed: int | None = None,
              style_strength: float | None = None) -> None:
        """Begin a batch of B transitions.

        context_positions (B, 10, J, 3) and context_rotations (B, 10, J, 4): global joint positions and rotations of
        the last 10 frames (world); context_phase (B, 10, 2M); target_positions / target_rotations (B, 2, J, ·): the
        frame before the target and the target (world); frames: frames to generate, the last one lands on the
        target; style_clip (B, 120, 12J) style-clip features (:meth:`style_features`); noise_seed: draw the
        target noise N(0, 0.5²) of training (for diverse samples) instead of none; style_strength (a number or (B,)):
        how much of the style clip's style, 1 as trained, 0 none, above 1 more (default: the engine's
        ``style_strength``; a sampler trained with style dropout only, see :meth:`StyleSampler.prepare`).
        """
        super().start(context_positions, context_rotations, context_phase, target_positions, target_rotations, frames,
                      style_clip, noise_seed=noise_seed, style_strength=style_strength)

    def _array(self, x) -> torch.Tensor:
        return torch.as_tensor(np.asarray(x), dtype=torch.float32, device=self.device)

    def _begin(self, window: Window, phase, style_clip, frames: int, noise_seed: int | None = None,
               style_strength: float | None = None):
        m, B = self.model, phase.shape[0]
        self.theta, self.origin = window.theta, window.origin
        strength = None if style_strength is None else self._array(style_strength)  # checked by Runner.start
        self.prep = m.prepare(style_clip, window.pos[:, -1], window.vel[:, -1], window.rot6d[:, -1], strength)
        self.noise = None
        if noise_seed is not None:
            g = torch.Generator().manual_seed(int(noise_seed))
            self.noise = (torch.randn(B, 2 * m.cfg.code, generator=g) * m.cfg.noise_std).to(self.device)
        self.tta = (frames - 1 - torch.arange(frames, device=self.device))[:, None].expand(-1, B)
        self._tta = self.tta.unbind(0)  # one (B,) view per frame
        self._frame = self.world.frame(self.theta, self.origin)  # yaw matrices and origin, for step()
        return (window, phase), m.initial_state(B, self.device)

    def _warm_up(self, context, k: int, tta: int, state):
        w, phase = context
        remaining = torch.full((phase.shape[0],), tta, dtype=torch.long, device=self.device)
        return self.model.warm_up(self.prep, w.pos[:, k], w.vel[:, k], w.rot6d[:, k], state, remaining, self.noise)

    def _ready(self, context, k: int, state, frames: int) -> None:
        w, phase = context
        self.state = (*(x.contiguous() for x in (w.pos[:, k], w.vel[:, k], w.rot6d[:, k], phase[:, k])), state)
        # preallocated outputs (window frame)
        B, P = phase.shape[0], w.pos.shape[2]
        self.out_pos = torch.zeros(B, frames, P, 3, device=self.device)
        self.out_rot6d = torch.zeros(B, frames, self.num_joints, 6, device=self.device)
        self.out_phase = torch.zeros(B, frames, phase.shape[-1], device=self.device)
        T = self.prep.state_style.keys.shape[1]
        self.attention = torch.zeros(B, frames, T, device=self.device) if self.model.cfg.use_attention else None

    @torch.no_grad()
    def _advance(self, i: int) -> Pose:
        advance = self._compiled or self._frame_step
        self.state, attention, pose = advance(self.prep, self.noise, self.state, self._tta[i], self._frame)
        self.out_pos[:, i], self.out_rot6d[:, i], self.out_phase[:, i] = self.state[0], self.state[2], self.state[3]
        if self.attention is not None:
            self.attention[:, i] = attention
        return pose

    def _frame_step(self, prep, noise, state, tta, frame):
        """The per-frame computation of :meth:`step` (what :meth:`compile` compiles): the model's step, the height
        pull, the world pose. Returns the next state, the attention weights and the world Pose."""
        pos, vel, rot6d, phase, recurrent = state
        o = self.model.step(prep, pos, vel, rot6d, phase, recurrent, tta, noise)
        new_pos, new_vel = o.pos, o.vel
        if self.height_pull:
            # The model lands on the target's XZ but lets the root height drift (its training contexts always start
            # at true heights), so chained transitions would sink: close the remaining height error in equal parts
            # over the frames left, moving the whole body; the last frame has the target's root height.
            dy = (prep.target_pos[:, 0, 1] - o.pos[:, 0, 1]) / (tta.to(o.pos.dtype) + 1)
            shift = torch.zeros_like(o.pos[:, :1])
            shift[..., 1] = dy[:, None]
            new_pos, new_vel = o.pos + shift, o.vel + shift
        pose = Pose(*self.world(new_pos, o.rot6d, *frame))
        return (new_pos, new_vel, o.rot6d, o.phase, o.state), o.attention, pose

    def compile(self, **options) -> "Transition":
        """Compile the per-frame step with ``torch.compile`` (inductor; the weights are frozen into the compiled code,
        so they must not change afterwards). The first ``step()`` of each new batch size compiles (tens of seconds
        on a small CPU); then a batch-1 step takes about 0.6× the eager time (``benchmarks/speed.py``). ``options``
        go to ``torch.compile`` (default: ``dynamic=False``, inductor options ``freezing`` and ``cpp_wrapper``, which
        measured fastest). Needs a C++ compiler. Returns self."""
        kw = {"dynamic": False, "options": {"freezing": True, "cpp_wrapper": True}, **options}
        self._compiled = torch.compile(self._frame_step, **kw)
        return self

    def generated(self, keep_ankles: bool = True) -> Pose:
        """All frames generated so far, (B, i, J, ·) world, with bones projected to the skeleton's lengths, each leg
        onto its predicted ankle (:meth:`SkeletonOps.project_bones`; ``keep_ankles=False``: parents first)."""
        self._require_started()
        pos = self.ops.full_positions(self.out_pos[:, :self.i], self.out_rot6d[:, :self.i])
        pos = self.ops.project_bones(pos, keep_ankles)
        rot = quat.from_6d(self.out_rot6d[:, :self.i])
        wp, wr = features.from_window(pos, rot, self.theta, self.origin)
        return Pose(wp, wr)

    # --- motion-level helpers (the clip-level ones: rsmt.data.clip_inputs.ClipInputs) -------------------------------
    @staticmethod
    def _retargeted(motion: Motion, skeleton: Skeleton) -> bool:
        """Whether a clip is of another skeleton than the model's or came through retargeting onto it
        (:mod:`rsmt.data.foreign` marks those with ``meta["retargeted_from"]``)."""
        return motion.skeleton.names != skeleton.names or "retargeted_from" in motion.meta

    def generate(self, context: Motion, target: Motion, frames: int, style: Motion, offset=None,
                 context_phase: np.ndarray | None = None) -> Motion:
        """One transition: the context's last 10 frames, then ``frames`` generated frames ending on ``target``'s last
        frame. ``context`` must be at the model's fps; its phase comes from the phase model unless given (T, 2M).
        Clips of another humanoid skeleton (each may differ) are retargeted onto the model's; the result then comes
        back on the context's skeleton, at its frame rate and in its world coordinates."""
        return self.sequence(context, [Segment(target, frames, style, offset)], context_phase)

    def sequence(self, context: Motion, segments: list[Segment], context_phase: np.ndarray | None = None) -> Motion:
        """Chain transitions: each segment starts from the last 10 frames so far (a style may change mid-motion).
        Returns the context's last 10 frames followed by every generated frame, IK'd onto the context's skeleton
        (retargeted back onto it, at its rate, when it is not the model's)."""
        fps = self.model.cfg.fps
        rate = context.fps
        foreign_context = self._retargeted(context, self.skeleton)
        context, back = self.on_model(context, "context clip")
        context = context.resample(fps)
        phase = self.phase_of(context) if context_phase is None else np.asarray(context_phase, dtype=np.float32)
        c_rot, c_pos = self._globals(context, CONTEXT_FRAMES, "context clip")
        pos_hist, rot_hist, phase_hist = [c_pos], [c_rot], [phase[-CONTEXT_FRAMES:]]
        self.attention_maps, self.landing = [], []
        chained = self.height_pull
        try:
            for k, seg in enumerate(segments):
                # a segment from or to a retargeted clip (docs/retarget.md) lands as one from generated frames does,
                # its root height pulled onto the target's, and with the landing correction below
                foreign = foreign_context or self._retargeted(seg.target, self.skeleton)
                self.height_pull = chained or k > 0 or foreign
                t_rot, t_pos = self._globals(seg.target, 2, "target clip", seg.offset)
                style = self.style_features(seg.style)
                ctx_pos = np.concatenate(pos_hist)[-CONTEXT_FRAMES:]
                ctx_rot = np.concatenate(rot_hist)[-CONTEXT_FRAMES:]
                ctx_phase = np.concatenate(phase_hist)[-CONTEXT_FRAMES:]
                self.start(ctx_pos[None], ctx_rot[None], ctx_phase[None], t_pos[None], t_rot[None], seg.frames,
                           style[None])
                while not self.done:
                    self.step()
                # on retargeted clips the predicted ankles are less sure (in the tests' eight transitions of a 100STYLE
                # clip they float up to 3 cm above where their legs' bones put them): parents first there (design §3.3)
                g = self.generated(keep_ankles=not foreign)
                g_pos = g.positions[0].cpu().numpy().astype(np.float64)
                if foreign:
                    self.landing.append(float(np.linalg.norm((t_pos[-1, 0] - g_pos[-1, 0])[[0, 2]])))
                    g_pos = land(g_pos, t_pos[-1, 0])
                pos_hist.append(g_pos)
                rot_hist.append(g.rotations[0].cpu().numpy().astype(np.float64))
                phase_hist.append(self.out_phase[0].cpu().numpy())
                if self.attention is not None:
                    self.attention_maps.append(self.attention[0].cpu().numpy())
        finally:
            self.height_pull = chained
        positions, rotations = np.concatenate(pos_hist), np.concatenate(rot_hist)
        local, root = ik(positions, rotations, context.skeleton)
        out = Motion(context.skeleton, quat.unroll(local, 0), root, fps,
                     {**context.meta, "generated_from": CONTEXT_FRAMES,
                      "segments": [s.frames for s in segments]})
        self.last_phase = np.concatenate(phase_hist)
        return out if back is None else back.to_clip(out, rate).with_meta(**out.meta)
