"""The studio's state behind its HTTP server (:mod:`rsmt.studio.server`): the engine (checkpoint), its ONNX export,
the clips (the bundled samples, a ``--clips`` folder's, the page's uploads) and what a transition request needs of
them. Uploads are bounded (:data:`MAX_UPLOADS` clips, :data:`MAX_UPLOAD_BYTES` of BVH text): past either bound the
least recently used uploads are dropped, and the upload's answer names them. Every input mistake is a one-line
:class:`rsmt.errors.RsmtError`."""

from __future__ import annotations

import hashlib
import json
import os
import threading
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import rsmt
from rsmt.errors import DataError, RsmtError
from rsmt.studio.inputs import bvh_text, encode, interpolation, moved_target, place_crowd, step_inputs, upload_name

SAMPLES = Path(__file__).parent.parent / "assets" / "samples"
MAX_CROWD = 1024
MAX_UPLOADS = 32  # uploaded clips kept (least recently used dropped past it)
MAX_UPLOAD_BYTES = 128 * 2**20  # their BVH text in all (their arrays take some 2.3x that)
MAX_DISTANCE = 1e6  # cm: a target offset or crowd spacing beyond 10 km is no transition


@dataclass
class Clip:
    id: str
    name: str
    source: str  # "sample", "folder" or "upload"
    bvh: object  # BvhFile
    motion: object  # Motion at the model's fps, the checkpoint's skeleton
    foreign: object = None  # rsmt.data.foreign.Foreign: the way back onto the clip's own skeleton, or None

    def info(self) -> dict:
        return {"id": self.id, "name": self.name, "source": self.source, "frames": self.motion.num_frames,
                "joints": len(self.bvh.names), "retargeted": self.foreign is not None}


class Studio:
    """The state behind the server: the engine (checkpoint), its ONNX export and the clips."""

    def __init__(self, checkpoint: str | None = None, clips_dir: str | None = None, cache_dir: str | None = None):
        from rsmt.inference.transition import Transition

        if clips_dir and not Path(clips_dir).is_dir():
            raise RsmtError(f"--clips {clips_dir}: no such folder")
        self.engine = Transition(checkpoint)
        self.fps = float(self.engine.model.cfg.fps)
        self.lock = threading.Lock()  # torch and the clip table are shared between request threads
        self.clips: dict[str, Clip] = {}
        self.uploads: OrderedDict[str, int] = OrderedDict()  # uploaded clip ids, least recently used first: bytes
        self._phase: dict[str, np.ndarray] = {}
        self._style: dict[str, np.ndarray] = {}
        self.skipped: list[str] = []  # --clips files that could not be used, with the reason
        self._judges: list | None = None  # the bundled style judges of this skeleton (loaded when first asked)
        self.model_dir = self._export(cache_dir)
        for p in sorted(SAMPLES.glob("*.bvh")):
            self._add_path(p, "sample")
        if clips_dir:
            folder = Path(clips_dir)
            for p in sorted(folder.glob("*.bvh")):
                try:
                    self._add_path(p, "folder")
                except RsmtError as e:  # a clip that is no humanoid (or malformed): listed as skipped, the others load
                    self.skipped.append(str(e))

    # --- setup -------------------------------------------------------------------------------------------------------
    def _export(self, cache_dir: str | None) -> Path:
        from rsmt.export.onnx import export

        root = Path(cache_dir or os.environ.get("RSMT_STUDIO_CACHE") or
                    Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "rsmt" / "studio")
        # keyed by the weights and by the code that builds the graphs (an edited export must not serve a stale graph)
        code = hashlib.sha256()
        pkg = Path(rsmt.__file__).parent
        for f in sorted([*(pkg / "export").glob("*.py"), *(pkg / "models").glob("*.py"),
                         pkg / "inference" / "world.py"]):
            code.update(f.read_bytes())
        d = root / f"{rsmt.__version__}-{self.engine.digest[:16]}-{code.hexdigest()[:12]}"
        if not (d / "rsmt.json").exists():
            d.mkdir(parents=True, exist_ok=True)
            export(self.engine.model, d / "rsmt.onnx", self.engine.config)
        return d

    def int8_step(self) -> Path:
        """The int8 step graph (:func:`rsmt.export.onnx.quantize_step` of the float32 one), made on first request and
        named in the sidecar (as ``export(..., int8=True)`` does)."""
        from rsmt.export.onnx import quantize_step
        from rsmt.io import atomic_path, atomic_write_json

        path = self.model_dir / "rsmt.int8.onnx"
        with self.lock:
            if not path.exists():
                with atomic_path(path) as tmp:
                    quantize_step(self.model_dir / "rsmt.onnx", tmp)
                sc = json.loads((self.model_dir / "rsmt.json").read_text())
                atomic_write_json(self.model_dir / "rsmt.json", {**sc, "step_int8": path.name})
        return path

    def _unique_id(self, stem: str) -> str:
        cid, k = stem, 2
        while cid in self.clips:
            cid, k = f"{stem}-{k}", k + 1
        return cid

    def _add(self, bvh, name: str, source: str) -> Clip:
        # the commands' loader: a clip of the checkpoint's skeleton as it is, one of another humanoid retargeted
        _, motion, foreign = self.engine.load_clip(bvh, "clip")
        motion = motion.resample(self.fps).with_meta(name=name)
        if motion.num_frames < 2:
            raise DataError(f"{name}: {motion.num_frames} frame at {self.fps:g} fps; a clip needs at least 2")
        clip = Clip(self._unique_id(Path(name).stem), name, source, bvh, motion, foreign)
        self.clips[clip.id] = clip
        return clip

    def _add_path(self, path: Path, source: str) -> Clip:
        from rsmt.motion.bvh import read_bvh

        return self._add(read_bvh(path), path.name, source)

    def upload(self, body: bytes, name: str) -> dict:
        """Add an uploaded BVH file (its bytes): the clip's info, with ``dropped``: the ids of the least recently used
        uploads dropped to keep within :data:`MAX_UPLOADS` and :data:`MAX_UPLOAD_BYTES`."""
        from rsmt.motion.bvh import parse_bvh

        name = upload_name(name)
        text = bvh_text(body, name)
        with self.lock:  # one parse at a time: the memory of one upload's parse at most
            clip = self._add(parse_bvh(text, name), name, "upload")
            self.uploads[clip.id] = len(body)
            dropped = []
            while len(self.uploads) > MAX_UPLOADS or sum(self.uploads.values()) > MAX_UPLOAD_BYTES:
                old = next(iter(self.uploads))
                del self.uploads[old], self.clips[old]
                self._phase.pop(old, None)
                self._style.pop(old, None)
                dropped.append(old)
            return {**clip.info(), "dropped": dropped}

    def clip_list(self) -> list[dict]:
        with self.lock:
            return [c.info() for c in self.clips.values()]

    # --- queries -----------------------------------------------------------------------------------------------------
    def info(self) -> dict:
        from rsmt.data.constants import CONTEXT_FRAMES, STYLE_FRAMES
        from rsmt.data.runner import MAX_FRAMES

        sk, sc = self.engine.skeleton, self.sidecar()
        return {"fps": self.fps, "names": list(sk.names), "parents": [int(p) for p in sk.parents],
                "context_frames": CONTEXT_FRAMES, "style_frames": STYLE_FRAMES, "max_frames": MAX_FRAMES,
                "max_crowd": MAX_CROWD, "dataset": self.engine.config.get("dataset"),
                "null_style": bool(sc.get("null_style")),  # the prepare graph takes style_strength (0..2 in the page)
                "style_strength": 1.0 if sc.get("style_strength_default") is None else sc["style_strength_default"],
                # the frames the style judges need (/api/judge); 0: no bundled judge reads this skeleton
                "judge_frames": max((j.min_frames for _, j in self.judges), default=0),
                "model": {"step": "/model/step.onnx", "prepare": "/model/prepare.onnx",
                          "step_int8": "/model/step.int8.onnx", "sidecar": "/model/sidecar.json"}}

    def sidecar(self) -> dict:
        return json.loads((self.model_dir / "rsmt.json").read_text())

    def clip(self, cid: str) -> Clip:
        """The clip ``cid`` (an upload's use makes it the most recently used); call with the lock held."""
        try:
            clip = self.clips[cid]
        except KeyError:
            shown = cid if len(cid) <= 80 else cid[:80] + "..."
            raise DataError(f"no clip {shown!r} (known: {', '.join(self.clips)})") from None
        if cid in self.uploads:
            self.uploads.move_to_end(cid)
        return clip

    def clip_positions(self, cid: str) -> dict:
        from rsmt.data.features import heading_angle

        with self.lock:
            c = self.clip(cid)
        pos = c.motion.positions()
        heading = heading_angle(self.engine.spec.facing(pos))  # yaw of the facing direction, per frame
        return {**c.info(), "positions": np.round(pos, 3).ravel().tolist(),
                "heading": np.round(heading, 5).tolist()}

    def phase(self, cid: str) -> np.ndarray:
        if cid not in self._phase:
            self._phase[cid] = self.engine.phase_of(self.clip(cid).motion)
        return self._phase[cid]

    def style(self, cid: str) -> np.ndarray:
        if cid not in self._style:
            try:
                self._style[cid] = self.engine.style_features(self.clip(cid).motion)
            except DataError as e:
                raise DataError(f"{cid}: {e}") from None
        return self._style[cid]

    # --- one transition's inputs -------------------------------------------------------------------------------------
    def arrays(self, req: dict):
        """The arguments of ``Transition.start`` / ``OnnxRunner.start`` (world, float64; batch B) for a request
        ``{"context": {"clip", "frame"}, "target": {"clip", "frame", "offset": [dx, dz], "turn": degrees},
        "style": clip or [clips], "frames": N, "crowd": B (optional)}``; frames are model-fps frame indices.
        Returns (context_positions, context_rotations, context_phase, target_positions, target_rotations, frames,
        style_clip)."""
        from rsmt.data.constants import CONTEXT_FRAMES
        from rsmt.data.runner import MAX_FRAMES

        try:
            ctx, tgt = req["context"], req["target"]
            cclip, ci = self.clip(str(ctx["clip"])), int(ctx["frame"])
            tclip, ti = self.clip(str(tgt["clip"])), int(tgt["frame"])
            frames = int(req["frames"])
            offset = [float(v) for v in (tgt.get("offset") or [0.0, 0.0])][:2]
            turn = float(tgt.get("turn") or 0.0)
            styles = req["style"] if isinstance(req["style"], list) else [req["style"]]
            crowd = int(req.get("crowd", 1))
            seed, spacing = int(req.get("seed", 0)), float(req.get("spacing", 120.0))
            if not styles:
                raise ValueError("no style clip")
        except (KeyError, TypeError, ValueError, OverflowError) as e:
            raise DataError(f"a transition request needs context {{clip, frame}}, target {{clip, frame}}, style and "
                            f"frames ({type(e).__name__}: {e})") from None
        if not 1 <= frames <= MAX_FRAMES:
            raise DataError(f"transition length must be 1..{MAX_FRAMES} frames, got {frames}")
        if not 1 <= crowd <= MAX_CROWD:
            raise DataError(f"crowd must be 1..{MAX_CROWD} characters, got {crowd}")
        if not CONTEXT_FRAMES - 1 <= ci < cclip.motion.num_frames:
            raise DataError(f"context frame {ci}: it must be {CONTEXT_FRAMES - 1}..{cclip.motion.num_frames - 1} "
                            f"(the context needs {CONTEXT_FRAMES} frames up to it; {cclip.id} has "
                            f"{cclip.motion.num_frames} frames at {self.fps:g} fps)")
        if not 1 <= ti < tclip.motion.num_frames:
            raise DataError(f"target frame {ti}: it must be 1..{tclip.motion.num_frames - 1} (the target needs the "
                            f"frame before it; {tclip.id} has {tclip.motion.num_frames} frames)")
        if not all(np.isfinite(offset + [turn, spacing])):
            raise DataError("target offset, turn and crowd spacing must be finite numbers")
        if max(map(abs, offset + [spacing])) > MAX_DISTANCE:
            raise DataError(f"target offset and crowd spacing must be within {MAX_DISTANCE:g} cm")
        if not 0 <= seed < 2**63:
            raise DataError(f"seed must be 0..2^63-1, got {seed}")
        c_rot, c_pos = cclip.motion.slice(ci + 1 - CONTEXT_FRAMES, ci + 1).fk()
        t_rot, t_pos = tclip.motion.slice(ti - 1, ti + 1).fk()
        phase = self.phase(cclip.id)[ci + 1 - CONTEXT_FRAMES:ci + 1]
        t_pos, t_rot = moved_target(t_pos, t_rot, offset, turn)
        style = np.stack([self.style(str(styles[k % len(styles)])) for k in range(crowd)])
        B = crowd
        cp, cr = np.repeat(c_pos[None], B, 0), np.repeat(c_rot[None], B, 0)
        tp, tr = np.repeat(t_pos[None], B, 0), np.repeat(t_rot[None], B, 0)
        if B > 1:  # a crowd: each character on its own spot of a grid, its target turned and moved a little
            place_crowd(cp, tp, tr, seed, spacing)
        return cp, cr, np.repeat(phase[None], B, 0), tp, tr, frames, style

    def transition(self, req: dict) -> dict:
        from rsmt.data.runner import check_style_strength
        from rsmt.export.onnx import STYLE_STRENGTH

        with self.lock:
            cp, cr, ph, tp, tr, frames, style = self.arrays(req)
            sc = self.sidecar()
            B = cp.shape[0]
            strength = req.get("style_strength")
            strength = check_style_strength(sc.get("style_strength_default") if strength is None else strength,
                                            bool(sc.get("null_style")), B)
            x = step_inputs(self.engine.spec, sc["phase_scale"], cp, cr, ph, tp, tr, style)
            # the style clips once each (a crowd shares a few): "styles" (S, 120, F) and "style_index" (B,)
            names = req["style"] if isinstance(req["style"], list) else [req["style"]]
            per = [str(names[k % len(names)]) for k in range(cp.shape[0])]
            unique = list(dict.fromkeys(per))
            first = [per.index(u) for u in unique]
            out = {"batch": int(cp.shape[0]), "frames": frames, "styles": unique,
                   "style_index": [unique.index(p) for p in per],
                   "inputs": {"pose": encode(x.pose), "phase": encode(x.phase), "styles": encode(x.prepare[0][first]),
                              **{n: encode(a) for n, a in zip(sc["prepare_inputs"][1:], x.prepare[1:])},
                              **{n: encode(a) for n, a in zip(["window_to_world", "window_quat", "window_origin"],
                                                                x.window)}},
                   "context_positions": encode(cp), "target_positions": encode(tp[:, -1])}
            if STYLE_STRENGTH in sc["prepare_inputs"]:  # the prepare graph's input, fed as the other inputs are
                out["inputs"][STYLE_STRENGTH] = encode(np.ones(B) if strength is None else strength)
            if req.get("baseline"):
                out["baseline_positions"] = encode(interpolation(self.engine.skeleton, cp[0], cr[0], tp[0], tr[0], frames))
            return out

    def _generated(self, req: dict, what: str):
        """The request's context (10, J, ·) and the page's generated world poses (frames, J, ·) of its first
        character, the bones set to the skeleton's lengths and the quaternions normalised, as the engine's
        ``generated()`` gives them: the step graph has solved the legs (docs/design.md §3.3), so the bones are set
        parents first, which leaves those legs as they are (solving them again would move the knees near full
        extension); call with the lock held."""
        import torch

        from rsmt.motion import quat

        cp, cr, *_, frames, _ = self.arrays({**req, "crowd": 1})
        J = self.engine.skeleton.num_joints
        try:
            pos = np.asarray(req["positions"], dtype=np.float64).reshape(frames, J, 3)
            rot = np.asarray(req["rotations"], dtype=np.float64).reshape(frames, J, 4)
        except (KeyError, TypeError, ValueError, OverflowError) as e:
            raise DataError(f"the {what} request needs the generated positions ({frames}×{J}×3) and rotations "
                            f"({frames}×{J}×4): {e}") from None
        if not (np.isfinite(pos).all() and np.isfinite(rot).all()):
            raise DataError("the generated poses hold non-finite numbers")
        with torch.no_grad():
            pos = self.engine.ops.project_bones(torch.from_numpy(pos).to(self.engine.ops.lengths),
                                                keep_ankles=False).double().numpy()
        return cp[0], cr[0], pos, quat.normalize(rot)

    @property
    def judges(self) -> list:
        """The bundled style judges that read this checkpoint's skeleton: (name, scorer), the style judge first and
        the benchmark's second judge (docs/design.md §5.6); none for a checkpoint of another skeleton."""
        if self._judges is None:
            from rsmt.evaluation.judge import bundled_judges

            self._judges = [(n, j) for n, j in bundled_judges() if j.skeleton_names == self.engine.skeleton.names]
        return self._judges

    def judge(self, req: dict) -> dict:
        """What the bundled style judges call the page's generated frames (first character): per judge its most
        likely class and the probabilities of all of them (``classes``: the styles and ``static``)."""
        with self.lock:
            _, _, pos, rot = self._generated(req, "judge")
            out = []
            for name, j in self.judges:
                if len(pos) < j.min_frames:
                    raise DataError(f"the style judges need at least {j.min_frames} generated frames, got {len(pos)}")
                ranked = {c: round(p, 4) for c, p in j.ranked(pos, rot).items()}
                style = next(iter(ranked))
                out.append({"judge": name, "architecture": j.architecture, "style": style,
                            "probability": ranked[style], "probabilities": ranked})
            return {"verdicts": out}

    def bvh(self, req: dict) -> tuple[str, str]:
        """(file name, BVH text) of the context's 10 frames and the page's generated frames (first character)."""
        name, out = self._clip_out(req, "BVH")
        from rsmt.motion.bvh import format_bvh

        return f"{name}.bvh", format_bvh(out)

    def glb(self, req: dict) -> tuple[str, bytes]:
        """(file name, binary glTF 2.0) of what :meth:`bvh` writes, as ``rsmt transition --out OUT.glb`` does
        (:mod:`rsmt.export.gltf`: a skin and a skeleton animation in metres)."""
        from rsmt.export.gltf import build_gltf

        name, out = self._clip_out(req, "glTF")
        gltf, _ = build_gltf(out)
        data = gltf.save_to_bytes()
        return f"{name}.glb", b"".join(data) if isinstance(data, list) else bytes(data)

    def _clip_out(self, req: dict, what: str):
        """(file stem, BvhFile in the context clip's own layout) of the context and the page's generated frames."""
        from rsmt.motion import quat
        from rsmt.motion.bvh import motion_into_template
        from rsmt.motion.motion import Motion
        from rsmt.motion.skeleton import ik

        with self.lock:
            cp, cr, pos, rot = self._generated(req, what)
            positions = np.concatenate([cp, pos])
            rotations = np.concatenate([cr, rot])
            local, root = ik(positions, rotations, self.engine.skeleton)
            cclip = self.clip(str(req["context"]["clip"]))
            m = Motion(cclip.motion.skeleton, quat.unroll(local, 0), root, self.fps, {"name": "studio"})
            out = motion_into_template(cclip.bvh, m) if cclip.foreign is None else cclip.foreign.to_file(m)
            return f"{cclip.id}-transition", out



