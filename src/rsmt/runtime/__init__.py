"""A transition without PyTorch: the graphs ``rsmt export-onnx`` writes, run with numpy and onnxruntime only
(the ``runtime`` extra's packages; importing this package imports neither torch nor anything that does).

:class:`Runtime` is :class:`rsmt.inference.transition.Transition` on the exported graphs: the context's phase from
the exported phase model (:meth:`Runtime.phase_of`), the style clip's features in numpy
(:meth:`Runtime.style_features`), the prepare graph once, the step graph per frame
(:class:`rsmt.runtime.graphs.GraphRunner`, the engine's ``start`` / ``step`` contract), then the engine's output
stage in numpy: every bone given the skeleton's length with each leg solved onto its predicted ankle
(:func:`project_bones`), inverse kinematics to local rotations. From arrays of the model's skeleton
(:meth:`Runtime.start` / :meth:`Runtime.step`, a game loop's per-frame call), from
:class:`~rsmt.motion.motion.Motion` clips (:meth:`Runtime.generate`), from BVH files of any humanoid skeleton
(:meth:`Runtime.transition`, what ``rsmt transition`` does, retargeting included) or from arrays in the joints of
the character an export was made for (``rsmt export-onnx --character``: :meth:`Runtime.character_transition`).
``docs/engines.md``: the game loop and what it costs per character.

The retargeting onto and back from the model's skeleton (:mod:`rsmt.motion.retarget`, numpy) runs here, on the
graphs' inputs and outputs, not inside the graphs: it works on whole clips (the feet are pinned on the contact frames
the source clip has), which a per-frame graph cannot see. Differences from the PyTorch engine: no target noise.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from rsmt.data import features
from rsmt.data.clip_inputs import ClipInputs, filled_phase
from rsmt.data.constants import CONTEXT_FRAMES
from rsmt.data.foreign import Foreign
from rsmt.data.runner import MAX_FRAMES, land
from rsmt.errors import DataError, SkeletonError
from rsmt.motion import quat
from rsmt.motion.bvh import BvhFile, motion_into_template
from rsmt.motion.ik import leg_chains, two_bone
from rsmt.motion.motion import Motion
from rsmt.motion.retarget import Retargeter
from rsmt.motion.skeleton import Skeleton, fk_levels, fk_positions, ik
from rsmt.motion.spec import SkeletonSpec
from rsmt.runtime.graphs import GraphRunner, PhaseGraph, read_sidecar

__all__ = ["Character", "Runtime", "project_bones"]

def _norm(x):
    return np.sqrt((x * x).sum(-1, keepdims=True))


def project_bones(positions, parents, lengths, legs) -> np.ndarray:
    """Every bone given the skeleton's length, parents first, each leg's knee and ankle by
    :func:`rsmt.motion.ik.two_bone` so that the ankle stays where it was predicted
    (``SkeletonOps.project_bones(keep_ankles=True)``, docs/design.md §3.3)."""
    knee_of = {k: (h, a) for h, k, a in legs}
    out = [None] * len(parents)
    out[0] = positions[..., 0, :]
    for j in range(1, len(parents)):
        if out[j] is not None:
            continue
        p = parents[j]
        if j in knee_of:
            h, a = knee_of[j]
            out[j], out[a] = two_bone(out[h], positions[..., j, :], positions[..., a, :], lengths[j], lengths[a])
            continue
        d = positions[..., j, :] - positions[..., p, :]
        out[j] = out[p] + d / np.maximum(_norm(d), 1e-8) * lengths[j]
    return np.stack(out, axis=-2)


class Runtime(ClipInputs):
    """The transition engine on the exported graphs. ``path``: the step graph ``rsmt export-onnx`` wrote (or its
    folder); ``threads``: onnxruntime's threads per graph; ``int8``: run the quantized step graph."""

    def __init__(self, path: str | os.PathLike, threads: int | None = None, int8: bool = False):
        step_path, sc = read_sidecar(path)
        self.sidecar = sc
        self.skeleton = Skeleton.from_json(sc["skeleton"])
        self.spec = SkeletonSpec.from_json(sc["spec"]).bind(self.skeleton)
        self.fps = float(sc["fps"])
        self.runner = GraphRunner(step_path, self.spec, threads, int8)
        entry = sc.get("phase_model")
        self.phase_graph = PhaseGraph(step_path.parent, entry, self.runner.threads) if entry else None
        parents = [int(p) for p in self.skeleton.parents]
        self._parents, self._lengths = parents, np.linalg.norm(self.skeleton.offsets, axis=-1)
        self._legs = leg_chains(parents, list(self.spec.feet))
        self._position_joints = list(self.spec.position_joints)
        self._levels = fk_levels(parents, self._position_joints)
        self.landing: list[float] = []  # generate()'s on retargeted clips: the ground miss (cm) that land() corrected
        self.character = None  # export-onnx --character: the character's way onto the model's skeleton and back
        if sc.get("character"):
            self.character = Character.read(step_path.parent / sc["character"])

    # --- inputs ------------------------------------------------------------------------------------------------------
    def phase_of(self, motion: Motion) -> np.ndarray:
        """(T, 2M) phase vectors of every frame of a clip, from the exported phase model (``Transition.phase_of``):
        frames too close to the ends take the nearest labelled frame's phase advanced by its phase velocity."""
        from rsmt.data.phase_features import root_local_velocities

        if self.phase_graph is None:
            raise DataError("this export has no phase model (export it again with rsmt export-onnx), so the context's "
                            "phase must be given")
        motion = self.on_model(motion)[0]
        if list(self.phase_graph.joints) != list(motion.skeleton.names):
            raise SkeletonError("the exported phase model reads another skeleton than this clip's")
        motion = motion.resample(self.phase_graph.fps)
        shift, amplitude, velocity, valid = self.phase_graph.label(root_local_velocities(motion.positions(), self.spec))
        vec = filled_phase(valid, shift, velocity, amplitude, motion.fps)
        if vec is None:
            raise DataError(f"clip {motion.meta.get('name', '')!r} has {motion.num_frames} frames; phase labels need "
                            f"at least {self.phase_graph.window + 1} ({self.phase_graph.window + 1} frames at "
                            f"{self.phase_graph.fps:g} fps)")
        return vec

    # --- the per-frame loop (arrays of the model's skeleton) --------------------------------------------------------
    def start(self, context_positions, context_rotations, context_phase, target_positions, target_rotations,
              frames: int, style_clip, style_strength=None) -> None:
        """Begin a batch of B transitions, as ``Transition.start``: world positions (B, 10, J, 3) and rotations
        (B, 10, J, 4) of the context's last 10 frames, their phase (B, 10, 2M), the target and the frame before it
        (B, 2, J, ·), the frames to generate and the style clip's features (B, 120, 12J)."""
        self.runner.start(context_positions, context_rotations, context_phase, target_positions, target_rotations,
                          frames, style_clip, style_strength=style_strength)

    def step(self):
        """The next frame of every transition (a Pose of (B, J, 3) positions and (B, J, 4) rotations, world)."""
        return self.runner.step()

    @property
    def done(self) -> bool:
        return self.runner.done

    @property
    def height_pull(self) -> bool:
        """Close the root's height error over the frames left (``Transition.height_pull``; generate() sets it for
        transitions on retargeted clips)."""
        return self.runner.height_pull

    @height_pull.setter
    def height_pull(self, on: bool) -> None:
        self.runner.height_pull = bool(on)

    def generated(self, keep_ankles: bool = True):
        """All frames generated so far as the engine hands them out (``Transition.generated()``): world positions
        (B, i, J, 3) with the bones projected to the skeleton's lengths, each leg onto its predicted ankle
        (``keep_ankles=False``: parents first), and world rotations (B, i, J, 4)."""
        r = self.runner
        i, P, J = r.i, len(self._position_joints), self.skeleton.num_joints
        s = np.moveaxis(r.states[:i], 0, 1).astype(np.float64)  # (B, i, D)
        pos_p = s[..., :3 * P].reshape(*s.shape[:2], P, 3)
        rot6d = s[..., 3 * P:3 * P + 6 * J].reshape(*s.shape[:2], J, 6)
        mats = quat.matrix_from_6d(rot6d)
        offsets = self.skeleton.offsets

        def bone(joints, par):
            return (mats[..., par, :, :] @ offsets[joints][..., None])[..., 0]

        pos = fk_positions(pos_p, bone, self._parents, self._position_joints, self._levels)
        pos = project_bones(pos, self._parents, self._lengths, self._legs if keep_ankles else [])
        return features.from_window(pos, quat.from_6d(rot6d), r.theta, r.origin)

    # --- whole transitions -------------------------------------------------------------------------------------------
    @staticmethod
    def _retargeted(motion: Motion, skeleton: Skeleton) -> bool:
        return motion.skeleton.names != skeleton.names or "retargeted_from" in motion.meta

    def generate(self, context: Motion, target: Motion, frames: int, style: Motion, offset=None,
                 context_phase: np.ndarray | None = None, style_strength=None) -> Motion:
        """``Transition.generate`` on the graphs: the context's last 10 frames, then ``frames`` generated frames
        ending on ``target``'s last frame. The context's phase comes from the exported phase model unless given
        (T, 2M). Clips of another humanoid skeleton are retargeted onto the model's, and the transition is then made
        as ``Transition`` makes one on retargeted clips (the root's height pulled onto the target's, the legs
        parents first, the landing corrected); the result comes back on the context's skeleton at its rate."""
        if not 1 <= int(frames) <= MAX_FRAMES:
            raise DataError(f"transition length must be 1..{MAX_FRAMES} frames, got {frames}")
        rate = context.fps
        foreign = self._retargeted(context, self.skeleton) or self._retargeted(target, self.skeleton)
        context, back = self.on_model(context, "context clip")
        context = context.resample(self.fps)
        phase = self.phase_of(context) if context_phase is None else np.asarray(context_phase, dtype=np.float32)
        c_rot, c_pos = self._globals(context, CONTEXT_FRAMES, "context clip")
        t_rot, t_pos = self._globals(target, 2, "target clip", offset)
        sf = self.style_features(style)
        self.landing = []
        self.height_pull = foreign
        try:
            self.start(c_pos[None], c_rot[None], phase[-CONTEXT_FRAMES:][None], t_pos[None], t_rot[None], frames,
                       sf[None], style_strength)
            while not self.done:
                self.step()
        finally:
            self.height_pull = False
        g_pos, g_rot = self.generated(keep_ankles=not foreign)
        g_pos = g_pos[0]
        if foreign:
            self.landing.append(float(np.linalg.norm((t_pos[-1, 0] - g_pos[-1, 0])[[0, 2]])))
            g_pos = land(g_pos, t_pos[-1, 0])
        positions = np.concatenate([c_pos, g_pos])
        rotations = np.concatenate([c_rot, g_rot[0]])
        local, root = ik(positions, rotations, context.skeleton)
        out = Motion(context.skeleton, quat.unroll(local, 0), root, self.fps,
                     {**context.meta, "generated_from": CONTEXT_FRAMES, "segments": [int(frames)]})
        return out if back is None else back.to_clip(out, rate).with_meta(**out.meta)

    def _transition(self, ctx: Motion, context_frame: int, tgt: Motion, target_frame: int, frames: int,
                    sty: Motion, offset=None) -> Motion:
        """``rsmt transition``'s steps on clips already on the model's skeleton (at their files' rates)."""
        if not 1 <= int(frames) <= MAX_FRAMES:
            raise DataError(f"frames must be between 1 and {MAX_FRAMES}, got {frames}")
        ci, ti = (self._frame_at(m, f, what) for m, f, what in ((ctx, context_frame, "context"),
                                                                 (tgt, target_frame, "target")))
        ctx, tgt = ctx.resample(self.fps), tgt.resample(self.fps)
        if ci + 1 < CONTEXT_FRAMES:
            raise DataError(f"context frame {context_frame}: the context needs {CONTEXT_FRAMES} frames up to it")
        if ti < 1:
            raise DataError(f"target frame {target_frame}: the target needs the frame before it")
        phase = self.phase_of(ctx)  # labelled on the whole context clip, then cut at the context frame
        return self.generate(ctx.slice(0, ci + 1), tgt.slice(0, ti + 1), frames, sty, offset=offset,
                             context_phase=phase[:ci + 1])

    def transition(self, context: str | os.PathLike | BvhFile, context_frame: int, target: str | os.PathLike,
                   target_frame: int, frames: int, style: str | os.PathLike, offset=None,
                   given: dict | None = None) -> tuple[BvhFile, Motion]:
        """``rsmt transition`` on BVH files of the model's or any other humanoid skeleton (``given``: joint roles by
        hand, as ``--map``): from ``context_frame`` of the context clip to ``target_frame`` of the target clip
        (frames of the files), in the style of ``style``. Returns (the result in the context file's hierarchy, units
        and rate, to write with :func:`rsmt.motion.bvh.write_bvh` or :func:`rsmt.export.gltf.write_gltf`, and the
        Motion on the model's skeleton at its fps)."""
        ctx_bvh, ctx, back = self.load_clip(context, "context clip", given)
        _, tgt, _ = self.load_clip(target, "target clip", given)
        _, sty, _ = self.load_clip(style, "style clip", given)
        out = self._transition(ctx, context_frame, tgt, target_frame, frames, sty, offset)
        return (motion_into_template(ctx_bvh, out) if back is None else back.to_file(out)), out

    def character_transition(self, context, context_frame: int, target, target_frame: int, frames: int, style,
                             offset=None) -> Motion:
        """A transition in the joints of the character this export was made for (``rsmt export-onnx --character``):
        ``context``, ``target`` and ``style`` are each (local rotations (T, J, 4), w first, in the order of the
        sidecar's ``character.joints``; root positions (T, 3) in the character's units), at the character's frame
        rate (``character.fps``); the frames are indices into them, as ``rsmt transition``'s. Any of them may instead
        be a :class:`~rsmt.motion.motion.Motion` of the character's, the model's or another humanoid skeleton (e.g.
        a style clip of the model's skeleton, ``Runtime.load_clip``'s). Returns the context's
        last 10 frames and the generated ones on the character's skeleton, at its rate: ``.rotations`` (local) and
        ``.root_positions`` (its units). Joints the model lacks (fingers, twist bones, extra spine bones) are
        placed as the retargeter places them: those between two mapped joints share their chain's turn, the others
        follow their mapped parent in their rest pose."""
        ch = self._require_character()
        on_model = [ch.on_model(c, what) for c, what in ((context, "context"), (target, "target"), (style, "style"))]
        out = self._transition(on_model[0], context_frame, on_model[1], target_frame, frames, on_model[2], offset)
        return ch.way.to_clip(out, ch.fps).with_meta(**out.meta)

    def _require_character(self) -> "Character":
        if self.character is None:
            raise DataError("this export was made without a character (rsmt export-onnx --character CHAR.bvh)")
        return self.character

    def _frame_at(self, motion: Motion, frame: int, what: str) -> int:
        if not 0 <= frame < motion.num_frames:
            raise DataError(f"{what} frame {frame} is outside the clip's {motion.num_frames} frames")
        return int(round(frame * self.fps / motion.fps))


class Character:
    """The character an export was made for (``rsmt export-onnx --character``; ``OUT.character.json``): its
    skeleton (re-rooted at its pelvis), units and frame rate, and the retargeters onto the model's skeleton and back
    (:class:`rsmt.motion.retarget.Retargeter`, built on the character's clip as ``rsmt transition`` builds them)."""

    def __init__(self, entry: dict):
        self.entry = entry
        self.into = Retargeter.from_json(entry["into"])
        self.back = Retargeter.from_json(entry["back"])
        self.skeleton = self.into.src.skeleton
        self.fps = float(entry["fps"])
        self.units = entry.get("units", "units")
        self.way = Foreign(self.into, self.back)

    @classmethod
    def read(cls, path: Path) -> "Character":
        import json

        try:
            return cls(json.loads(Path(path).read_text()))
        except FileNotFoundError:
            raise DataError(f"{path}: the export's character file is missing; export it again") from None
        except (json.JSONDecodeError, UnicodeDecodeError, KeyError, TypeError, ValueError) as e:
            raise DataError(f"{path}: not a valid character file ({type(e).__name__}: {e})") from None

    def on_model(self, clip, what: str) -> Motion:
        """A clip of the character on the model's skeleton (:meth:`motion`, then :attr:`into`, whole); a Motion of
        another skeleton passes through (``Runtime.generate`` retargets it as ``Transition`` would)."""
        if isinstance(clip, Motion) and clip.skeleton.names != self.skeleton.names:
            return clip
        m = self.motion(clip, what)
        return self.into.apply(m).with_meta(name=what, retargeted_from="character")

    def motion(self, clip, what: str) -> Motion:
        """A (local rotations, root positions) pair of the character as a Motion at its rate (a Motion as it is)."""
        if isinstance(clip, Motion):
            return clip
        try:
            rot, root = clip
        except (TypeError, ValueError):
            raise DataError(f"{what} clip: give (local rotations (T, J, 4), root positions (T, 3))") from None
        rot, root = np.asarray(rot, dtype=np.float64), np.asarray(root, dtype=np.float64)
        J = self.skeleton.num_joints
        if rot.ndim != 3 or rot.shape[1:] != (J, 4) or root.shape != (len(rot), 3):
            raise DataError(f"{what} clip: rotations must be (T, {J}, 4) and root positions (T, 3), got "
                            f"{rot.shape} and {root.shape}")
        if not (np.isfinite(rot).all() and np.isfinite(root).all()):
            raise DataError(f"{what} clip: its rotations or root positions are not finite")
        return Motion(self.skeleton, quat.normalize(rot), root, self.fps, {"name": what})
