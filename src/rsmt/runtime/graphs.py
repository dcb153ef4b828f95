"""The exported graphs in onnxruntime, numpy only: :class:`GraphRunner` (the engine's per-frame contract,
:class:`rsmt.data.runner.Runner`) and :class:`PhaseGraph` (the phase model's labels).

What :class:`rsmt.export.onnx.OnnxRunner` does, without PyTorch: the window inputs (:func:`window_inputs`, as
:func:`rsmt.export.packing.window_inputs` builds them), the pose vectors (:func:`pose_vector`), then the prepare graph once
per transition and the step graph once per frame, the ``next_*`` outputs fed back (``sidecar["feedback"]``).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from rsmt.data.runner import Pose, Runner, Window
from rsmt.errors import DataError, RsmtError

STYLE_STRENGTH = "style_strength"  # rsmt.export.onnx.STYLE_STRENGTH
PREPARE_IN = ["style_clip", "target_pos", "target_vel", "target_rot6d"]  # rsmt.export.onnx.PREPARE_IN
WINDOW_IN = ["window_to_world", "window_quat", "window_origin"]


def read_sidecar(path: str | os.PathLike) -> tuple[Path, dict]:
    """(step graph path, sidecar) of an ``rsmt export-onnx`` output: the step graph's path or its folder."""
    p = Path(path)
    if p.is_dir():
        found = sorted(j for j in p.glob("*.json") if (p / (j.stem + ".onnx")).exists())
        if not found:
            raise RsmtError(f"{p}: no exported graphs (a .onnx with its .json sidecar) in this folder")
        p = p / (found[0].stem + ".onnx")
    side = p.with_suffix(".json")
    if not p.exists() or not side.exists():
        raise RsmtError(f"{p}: no such exported step graph (with its {side.name} sidecar); run rsmt export-onnx")
    try:
        sc = json.loads(side.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise RsmtError(f"{side}: not a valid sidecar ({e})") from None
    if "pose" not in sc.get("step_inputs", []):
        raise RsmtError(f"{p}: exported by an older rsmt (a separate world graph); export it again")
    return p, sc


def session(path: Path, threads: int):
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.intra_op_num_threads, opts.inter_op_num_threads = threads, 1
    opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    return ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])


def window_inputs(theta, origin):
    """Window frame (yaw θ (B,), origin (B, 3)) -> the step's ``window_to_world`` (B, 3, 3), ``window_quat`` (B, 4, 4)
    (the yaw as matrices applied to row vectors: ``world = v @ window_to_world + window_origin``, ``q_world = q @
    window_quat``) and ``window_origin`` (B, 1, 3), float32."""
    theta = np.asarray(theta, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    c, s = np.cos(theta), np.sin(theta)
    z, o = np.zeros_like(c), np.ones_like(c)
    yaw = np.stack([c, z, s, z, o, z, -s, z, c], -1).reshape(-1, 3, 3)
    hc, hs = np.cos(theta / 2), np.sin(theta / 2)  # q_yaw = (hc, 0, hs, 0); q_yaw ⊗ q = Q · q
    q = np.stack([hc, z, -hs, z, z, hc, z, hs, hs, z, hc, z, z, -hs, z, hc], -1).reshape(-1, 4, 4)
    f32 = lambda x: np.ascontiguousarray(x, dtype=np.float32)  # noqa: E731
    return f32(yaw.transpose(0, 2, 1)), f32(q.transpose(0, 2, 1)), f32(origin[:, None])


def pose_vector(pos, vel, rot6d) -> np.ndarray:
    """(n, P, 3), (n, P, 3), (n, J, 6) -> the step's pose (n, 3P + 6J + 3P): positions, 6D rotations, velocities."""
    n = pos.shape[0]
    return np.concatenate([pos.reshape(n, -1), rot6d.reshape(n, -1), vel.reshape(n, -1)], 1)


class GraphRunner(Runner):
    """The prepare and step graphs driven like the engine: ``start(...)`` once per transition (the engine's arguments,
    numpy), ``step()`` per frame (a world :class:`Pose` of numpy arrays). Keeps the transition's history:
    :attr:`positions` / :attr:`rotations` (frames, B, J, ·) world, :attr:`states` (frames, B, D) the window-frame
    pose vectors, :attr:`phases` (frames, B, 2M) the phase in the data's units. No target noise (as the exported step).
    :attr:`height_pull` (off by default, as in ``Transition``): the root's height error closed over the frames left,
    in numpy between the steps, as ``Transition`` does for a transition on retargeted clips. ``int8``: the quantized
    step graph, where the export has one."""

    def __init__(self, path: str | os.PathLike, spec, threads: int | None = None, int8: bool = False):
        step_path, sc = read_sidecar(path)
        if int8 and not sc.get("step_int8"):
            raise RsmtError(f"{step_path}: exported without the int8 step graph (export it with --int8)")
        self.sidecar = sc
        self.threads = threads or os.cpu_count() or 1
        self.prepare_session = session(step_path.parent / sc["prepare"], self.threads)
        self.step_session = session(step_path.parent / (sc["step_int8"] if int8 else sc["step"]), self.threads)
        super().__init__(spec, len(sc["skeleton"]["names"]))
        self.phase_scale = np.asarray(sc["phase_scale"], dtype=np.float32)
        self.null_style = bool(sc.get("null_style")) and STYLE_STRENGTH in sc["prepare_inputs"]
        self.style_strength = sc.get("style_strength_default") if self.null_style else None
        self.phase_dim = sc["shapes_without_batch"]["phase"][-1]  # checked by Runner.start
        self.state_names = list(sc["feedback"].values())  # pose, phase, then the recurrent core's
        self._recurrent = self.state_names[2:]
        self._consts: dict = {}
        self._state: dict = {}
        self.positions = self.rotations = self.states = self.phases = None
        self.theta = self.origin = None
        self.height_pull = False
        self._target_height = None

    def _array(self, x) -> np.ndarray:
        return np.asarray(x, dtype=np.float64)

    def _begin(self, window: Window, phase, style_clip, frames: int, style_strength=None, noise_seed=None):
        if noise_seed is not None:
            raise DataError("the exported step graph generates without target noise (noise_seed)")
        self.theta, self.origin = window.theta, window.origin  # the window frame (float64)
        self._target_height = np.asarray(window.pos[:, -1, 0, 1], dtype=np.float32)  # the target root's, window frame
        f32 = lambda x: np.ascontiguousarray(x, dtype=np.float32)  # noqa: E731
        B, T, P = window.pos.shape[:3]
        pose = pose_vector(window.pos.reshape(B * T, P, 3), window.vel.reshape(B * T, P, 3),
                           window.rot6d.reshape(B * T, -1, 6)).reshape(B, T, -1)
        feeds = dict(zip(PREPARE_IN, (f32(style_clip), f32(window.pos[:, -1]), f32(window.vel[:, -1]),
                                      f32(window.rot6d[:, -1]))))
        if self.null_style:
            feeds[STYLE_STRENGTH] = np.ones(B, np.float32) if style_strength is None else style_strength
        consts = self.prepare_session.run(None, feeds)
        self._consts = dict(zip(self.sidecar["prepare_outputs"], consts))
        self._consts.update(zip(WINDOW_IN, window_inputs(window.theta, window.origin)))
        shapes = self.sidecar["shapes_without_batch"]
        context = (f32(pose), f32(np.asarray(phase) / self.phase_scale))
        return context, [np.zeros((B, *shapes[n]), np.float32) for n in self._recurrent]

    def _run(self, pose, phase, recurrent, tta: int, outputs=None):
        feeds = {**self._consts, "pose": pose, "phase": phase, **dict(zip(self._recurrent, recurrent)),
                 "tta": np.full(pose.shape[0], tta, np.int64)}
        return self.step_session.run(outputs, feeds)

    def _warm_up(self, context, k: int, tta: int, state):
        pose, phase = context
        return self._run(pose[:, k], phase[:, k], state, tta, [f"next_{n}" for n in self._recurrent])

    def _ready(self, context, k: int, state, frames: int) -> None:
        pose, phase = context
        self._state = dict(zip(self.state_names, [pose[:, k], phase[:, k], *state]))
        B, J = pose.shape[0], self.num_joints
        self.positions = np.zeros((frames, B, J, 3), np.float32)
        self.rotations = np.zeros((frames, B, J, 4), np.float32)
        self.states = np.zeros((frames, B, pose.shape[-1]), np.float32)
        self.phases = np.zeros((frames, B, phase.shape[-1]), np.float32)

    def _advance(self, i: int) -> Pose:
        s = self._state
        names = self.sidecar["step_outputs"]
        tta = self.frames - 1 - i
        out = dict(zip(names, self._run(s["pose"], s["phase"], [s[n] for n in self._recurrent], tta)))
        if self.height_pull:  # Transition._frame_step's: the root's height error closed in equal parts over the rest
            pose, P = out["next_pose"].copy(), len(self.spec.position_joints)
            dy = (self._target_height - pose[:, 1]) / np.float32(tta + 1)
            pose[:, 1:3 * P:3] += dy[:, None]
            pose[:, pose.shape[1] - 3 * P + 1::3] += dy[:, None]
            out["next_pose"] = pose
            out["positions"] = out["positions"].copy()
            out["positions"][..., 1] += dy[:, None]
        self._state = {n: out[f"next_{n}"] for n in self.state_names}
        self.positions[i], self.rotations[i] = out["positions"], out["rotations"]
        self.states[i] = self._state["pose"]
        self.phases[i] = self._state["phase"] * self.phase_scale
        return Pose(self.positions[i], self.rotations[i])


class PhaseGraph:
    """The phase model's encoder graph (``export-onnx``'s ``.phase.onnx``, the sidecar's ``phase_model``): per-frame
    labels of a clip's root-local velocities, as :func:`rsmt.phase.label.label_velocities` gives them."""

    BATCH = 1024

    def __init__(self, folder: Path, entry: dict, threads: int):
        self.entry = entry
        self.joints, self.channels = list(entry["joints"]), int(entry["channels"])
        self.window, self.fps = int(entry["window"]), float(entry["fps"])
        self.session = session(folder / entry["graph"], threads)

    def label(self, velocities: np.ndarray):
        """(T−1, 3J) root-local velocities of a T-frame clip -> (shift, amplitude, velocity (Hz), valid) per frame,
        (T, M) each and (T,) bool (zero where no centred window fits)."""
        from rsmt.data.phase_features import window_starts, windows

        N, M, T = self.window, self.channels, len(velocities) + 1
        starts = window_starts(len(velocities), N, 1)
        S, A = np.zeros((T, M), np.float32), np.zeros((T, M), np.float32)
        valid = np.zeros(T, dtype=bool)
        if len(starts):
            parts = []
            for i in range(0, len(starts), self.BATCH):
                y, xy = self.session.run(None, {"windows": windows(velocities, starts[i:i + self.BATCH], N)})
                s = np.arctan2(xy[..., 1], xy[..., 0]) / (2 * np.pi)
                c = np.fft.rfft(y, axis=-1)  # rsmt.models.phase.fft_parameters' amplitude (its frequency unused)
                total = (c.real ** 2 + c.imag ** 2)[..., 1:].sum(-1)
                parts.append(np.stack([s, 2 * np.sqrt(total + 1e-12) / N]))
            s, a = np.concatenate(parts, axis=1)
            frames = starts + N // 2
            S[frames], A[frames], valid[frames] = s % 1.0, a, True
        vel = np.zeros((T, M), np.float32)
        f = np.flatnonzero(valid)
        if len(f) > 1:
            vel[f[1:]] = ((S[f[1:]] - S[f[:-1]] + 0.5) % 1.0 - 0.5) * self.fps  # rsmt.phase.label.wrap
            vel[f[0]] = vel[f[1]]
        return S, A, vel, valid

