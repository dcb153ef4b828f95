"""A transition without PyTorch: the graphs ``rsmt export-onnx`` writes, run with numpy and onnxruntime only
(``pip install "rsmt[runtime]"``; importing this package imports neither torch nor anything that does).

:class:`Runtime` is :class:`rsmt.inference.transition.Transition`'s ``generate`` on the exported graphs, for clips of
the model's skeleton (the export's sidecar names it): the context's phase from the exported phase model
(:meth:`Runtime.phase_of`), the style clip's features in numpy (:meth:`Runtime.style_features`), the prepare graph
once, the step graph per frame (:class:`rsmt.runtime.graphs.GraphRunner`, the engine's ``start`` / ``step``
contract), then the engine's output stage in numpy: every bone given the skeleton's length with each leg solved onto
its predicted ankle (:func:`project_bones`), inverse kinematics to local rotations. From arrays
(:meth:`Runtime.start` / :meth:`Runtime.step`, a game loop's per-frame call), from :class:`~rsmt.motion.motion.Motion`
clips (:meth:`Runtime.generate`) or from BVH files (:meth:`Runtime.transition`, as ``rsmt transition`` on the model's
skeleton). ``docs/engines.md``: the game loop and what it costs per character.

Differences from the PyTorch engine: no target noise, no height pull (a transition from captured motion on the
model's skeleton uses neither); clips of other skeletons are not retargeted here (``rsmt retarget`` them first).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from rsmt.data import features
from rsmt.data.constants import CONTEXT_FRAMES, STYLE_FRAMES
from rsmt.errors import DataError, SkeletonError
from rsmt.motion import quat
from rsmt.motion.bvh import BvhFile, motion_into_template, read_bvh
from rsmt.motion.motion import Motion
from rsmt.motion.skeleton import Skeleton, fk_levels, fk_positions, ik
from rsmt.motion.spec import SkeletonSpec
from rsmt.runtime.graphs import GraphRunner, PhaseGraph, read_sidecar

__all__ = ["Runtime", "project_bones", "two_bone"]

SOFT_ZONE = 0.01  # rsmt.models.manifold.SOFT_ZONE: the share of a leg's length over which its IK eases (soft IK)


def leg_chains(parents, feet) -> list[tuple[int, int, int]]:
    """(hip, knee, ankle) of each leg (:func:`rsmt.models.manifold.leg_chains`)."""
    out = []
    for a in feet:
        k = parents[a]
        if k in feet or k <= 0:
            continue
        out.append((parents[k], k, a))
    return out


def _norm(x):
    return np.sqrt((x * x).sum(-1, keepdims=True))


def two_bone(hip, knee, ankle, l1: float, l2: float):
    """Two-bone IK in numpy, :func:`rsmt.models.manifold.two_bone`: (knee, ankle) of a leg of thigh l1 and shin l2 from
    ``hip`` towards ``ankle`` (soft near full extension), the knee in the plane of hip, ankle and ``knee``."""
    v = ankle - hip
    d = np.maximum(_norm(v), 1e-6)
    u = v / d
    soft = SOFT_ZONE * (l1 + l2)
    start = l1 + l2 - soft
    d = np.maximum(d, abs(l1 - l2) + 1e-3)
    d = np.where(d > start, start + soft * (1 - np.exp(-(d - start) / soft)), d)
    x = (l1 * l1 - l2 * l2 + d * d) / (2 * d)
    y = np.sqrt(np.maximum(l1 * l1 - x * x, 1e-8))
    side = knee - hip
    side = side - (side * u).sum(-1, keepdims=True) * u
    n = _norm(side)
    fallback = np.where(np.abs(u[..., 2:3]) < 0.9, np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0]))
    fallback = fallback - (fallback * u).sum(-1, keepdims=True) * u
    side = np.where(n > 1e-4, side, fallback)
    side = side / np.maximum(_norm(side), 1e-8)
    return hip + u * x + side * y, hip + u * d


def project_bones(positions, parents, lengths, legs) -> np.ndarray:
    """Every bone given the skeleton's length, parents first, each leg's knee and ankle by :func:`two_bone` so that the
    ankle stays where it was predicted (``SkeletonOps.project_bones(keep_ankles=True)``, docs/design.md §3.3)."""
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


class Runtime:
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

    # --- inputs ------------------------------------------------------------------------------------------------------
    def check(self, motion: Motion, what: str) -> None:
        if motion.skeleton.names != self.skeleton.names:
            raise SkeletonError(f"{what}: its skeleton ({motion.skeleton.num_joints} joints, root "
                                f"{motion.skeleton.names[0]!r}) is not the exported model's ({self.skeleton.num_joints} "
                                f"joints); rsmt.runtime takes clips of the model's skeleton (rsmt retarget others)")

    def load(self, path: str | os.PathLike | BvhFile, what: str = "clip") -> Motion:
        """A BVH clip of the model's skeleton as a Motion (on the skeleton's root, at the file's rate)."""
        bvh = path if isinstance(path, BvhFile) else read_bvh(path)
        root = self.spec.spec.root
        if root not in bvh.names:
            raise SkeletonError(f"{bvh.path or what}: no joint {root!r}: not the exported model's skeleton "
                                f"(rsmt.runtime takes clips of the model's skeleton; rsmt retarget others)")
        motion = bvh.to_motion(root=root)
        motion.meta.setdefault("name", Path(bvh.path or what).stem)
        self.check(motion, f"{bvh.path or what}: {what}")
        return motion

    def phase_of(self, motion: Motion) -> np.ndarray:
        """(T, 2M) phase vectors of every frame of a clip, from the exported phase model (``Transition.phase_of``):
        frames too close to the ends take the nearest labelled frame's phase advanced by its phase velocity."""
        from rsmt.data.phase_features import root_local_velocities

        if self.phase_graph is None:
            raise DataError("this export has no phase model (export it again with rsmt export-onnx), so the context's "
                            "phase must be given")
        self.check(motion, "clip")
        if list(self.phase_graph.joints) != list(motion.skeleton.names):
            raise SkeletonError("the exported phase model reads another skeleton than this clip's")
        motion = motion.resample(self.phase_graph.fps)
        shift_l, amp_l, vel_l, valid_l = self.phase_graph.label(root_local_velocities(motion.positions(), self.spec))
        valid = np.flatnonzero(valid_l)
        if len(valid) == 0:
            raise DataError(f"clip {motion.meta.get('name', '')!r} has {motion.num_frames} frames; phase labels need "
                            f"at least {self.phase_graph.window + 1} ({self.phase_graph.window + 1} frames at "
                            f"{self.phase_graph.fps:g} fps)")
        t = np.arange(motion.num_frames)
        after = np.clip(np.searchsorted(valid, t), 0, len(valid) - 1)
        before = np.clip(after - 1, 0, len(valid) - 1)
        near = np.where(np.abs(valid[before] - t) < np.abs(valid[after] - t), valid[before], valid[after])
        shift = shift_l[near] + vel_l[near] * ((t - near) / motion.fps)[:, None]
        a = amp_l[near] / 0.1  # rsmt.phase.label.phase_vector: (A/0.1 cos 2πS, A/0.1 sin 2πS) interleaved
        angle = 2 * np.pi * shift
        vec = np.stack([a * np.cos(angle), a * np.sin(angle)], axis=-1).reshape(len(t), -1)
        return vec.astype(np.float32)

    def style_features(self, style: Motion) -> np.ndarray:
        """(120, 12J) style-clip features from the first 120 frames of ``style`` at the model's fps."""
        self.check(style, "style clip")
        style = style.resample(self.fps)
        if style.num_frames < STYLE_FRAMES:
            raise DataError(f"style clip has {style.num_frames} frames at {self.fps:g} fps; it needs at least "
                            f"{STYLE_FRAMES}")
        g_rot, g_pos = style.slice(0, STYLE_FRAMES).fk()
        return features.style_features(g_pos, g_rot, self.spec).astype(np.float32)

    def _globals(self, motion: Motion, frames: int, what: str, offset=None):
        self.check(motion, what)
        motion = motion.resample(self.fps)
        if motion.num_frames < frames:
            raise DataError(f"{what} has {motion.num_frames} frames; it needs at least {frames}")
        g_rot, g_pos = motion.slice(motion.num_frames - frames).fk()
        if offset is not None:
            g_pos = g_pos + np.array([offset[0], 0.0, offset[1]])
        return g_rot, g_pos

    # --- the per-frame loop (arrays) ---------------------------------------------------------------------------------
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

    def generated(self):
        """All frames generated so far as the engine hands them out (``Transition.generated()``): world positions
        (B, i, J, 3) with the bones projected to the skeleton's lengths, each leg onto its predicted ankle, and world
        rotations (B, i, J, 4)."""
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
        pos = project_bones(pos, self._parents, self._lengths, self._legs)
        return features.from_window(pos, quat.from_6d(rot6d), r.theta, r.origin)

    # --- whole transitions -------------------------------------------------------------------------------------------
    def generate(self, context: Motion, target: Motion, frames: int, style: Motion, offset=None,
                 context_phase: np.ndarray | None = None, style_strength=None) -> Motion:
        """``Transition.generate`` on the graphs: the context's last 10 frames, then ``frames`` generated frames
        ending on ``target``'s last frame, as a Motion of the model's skeleton at its fps (local rotations by IK).
        The context's phase comes from the exported phase model unless given (T, 2M)."""
        self.check(context, "context clip")
        context = context.resample(self.fps)
        phase = self.phase_of(context) if context_phase is None else np.asarray(context_phase, dtype=np.float32)
        c_rot, c_pos = self._globals(context, CONTEXT_FRAMES, "context clip")
        t_rot, t_pos = self._globals(target, 2, "target clip", offset)
        sf = self.style_features(style)
        self.start(c_pos[None], c_rot[None], phase[-CONTEXT_FRAMES:][None], t_pos[None], t_rot[None], frames,
                   sf[None], style_strength)
        while not self.done:
            self.step()
        g_pos, g_rot = self.generated()
        positions = np.concatenate([c_pos, g_pos[0]])
        rotations = np.concatenate([c_rot, g_rot[0]])
        local, root = ik(positions, rotations, context.skeleton)
        return Motion(context.skeleton, quat.unroll(local, 0), root, self.fps,
                      {**context.meta, "generated_from": CONTEXT_FRAMES, "segments": [frames]})

    def transition(self, context: str | os.PathLike, context_frame: int, target: str | os.PathLike,
                   target_frame: int, frames: int, style: str | os.PathLike, offset=None) -> tuple[BvhFile, Motion]:
        """``rsmt transition`` on BVH files of the model's skeleton: from ``context_frame`` of the context clip to
        ``target_frame`` of the target clip (frames of the files), in the style of ``style``; the phase labelled on the
        whole context clip. Returns (the result in the context file's hierarchy, to write with
        :func:`rsmt.motion.bvh.write_bvh` or :func:`rsmt.export.gltf.write_gltf`, and the Motion)."""
        ctx_bvh = read_bvh(context)
        ctx, tgt = self.load(ctx_bvh, "context clip"), self.load(target, "target clip")
        sty = self.load(style, "style clip")
        ci, ti = (self._frame_at(m, f, what) for m, f, what in ((ctx, context_frame, "context"),
                                                                 (tgt, target_frame, "target")))
        ctx, tgt = ctx.resample(self.fps), tgt.resample(self.fps)
        if ci + 1 < CONTEXT_FRAMES:
            raise DataError(f"context frame {context_frame}: the context needs {CONTEXT_FRAMES} frames up to it")
        if ti < 1:
            raise DataError(f"target frame {target_frame}: the target needs the frame before it")
        phase = self.phase_of(ctx)
        out = self.generate(ctx.slice(0, ci + 1), tgt.slice(0, ti + 1), frames, sty, offset=offset,
                            context_phase=phase[:ci + 1])
        return motion_into_template(ctx_bvh, out), out

    def _frame_at(self, motion: Motion, frame: int, what: str) -> int:
        if not 0 <= frame < motion.num_frames:
            raise DataError(f"{what} frame {frame} is outside the clip's {motion.num_frames} frames")
        return int(round(frame * self.fps / motion.fps))
