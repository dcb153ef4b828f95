"""``rsmt studio``: a local web server for the transition editor in the browser.

The page (``static/``, built from ``studio/`` by ``make studio-build``) runs the exported step graph itself in
onnxruntime-web; this server only does what needs the Python library once per transition:

- ``GET /`` and ``/static/...``: the page; ``GET /model/step.onnx``, ``/model/prepare.onnx``, ``/model/sidecar.json``:
  the checkpoint exported with :func:`rsmt.export.onnx.export` on start (cached by the weights' digest and the export
  code); ``/model/step.int8.onnx``: the int8 step graph, quantized on first request;
- ``GET /api/info``: skeleton, fps, limits; ``GET /api/clips``: the clip list; ``GET /api/clip/ID``: a clip's world
  joint positions per frame (model fps) for drawing;
- ``POST /api/upload`` (body: BVH text, ``X-Name`` header): adds a clip read with the project's BVH reader; a clip of
  another humanoid skeleton is retargeted onto the checkpoint's as the commands do (:meth:`rsmt.Transition.load_clip`,
  ``docs/retarget.md``);
- ``POST /api/transition``: the once-per-transition inputs of :func:`rsmt.export.fused.transition_inputs` for the step
  graph (and, on request, the interpolation baseline), for one character or a crowd; with the request's
  ``style_strength`` (checked as the runners check it) as the prepare graph's ``style_strength`` input where the model
  has a null style (``null_style`` in ``/api/info`` and the sidecar);
- ``POST /api/bvh``: the context and the page's generated world poses written as BVH in the context clip's layout
  (retargeted back onto its own skeleton, at its rate, when it is another one);
- ``POST /api/judge`` (the same body): what the bundled style judges (the benchmark's two, docs/design.md §5.6)
  call the page's generated frames: per judge, its most likely style (or ``static``) and every class's probability.

Every input mistake (a malformed BVH, a skeleton the checkpoint cannot take, impossible frames) is answered with
status 400 and ``{"error": "..."}`` (the :class:`rsmt.errors.RsmtError` message); the server keeps serving. It listens
on 127.0.0.1 only and sends the cross-origin isolation headers, so the page's WASM may use threads.
"""

from __future__ import annotations

import base64
import hashlib
import json
import os
import threading
import traceback
from dataclasses import dataclass
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlparse

import numpy as np

import rsmt
from rsmt.errors import DataError, RsmtError

STATIC = Path(__file__).parent / "static"
SAMPLES = Path(__file__).parent.parent / "assets" / "samples"
MAX_UPLOAD = 64 * 1024 * 1024
MAX_CROWD = 1024
TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript", ".mjs": "text/javascript",
         ".css": "text/css", ".wasm": "application/wasm", ".json": "application/json", ".onnx": "application/octet-stream",
         ".png": "image/png", ".map": "application/json"}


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


def step_inputs(spec, phase_scale, cp, cr, ph, tp, tr, style):
    """The inputs of the exported graphs for a batch of transitions (world arrays as ``OnnxRunner.start`` takes them):
    the window frame and its frames in float64, then :func:`rsmt.export.packing.folded_inputs`."""
    from rsmt.data.runner import window_frames
    from rsmt.export.packing import folded_inputs

    f64 = lambda x: np.asarray(x, dtype=np.float64)  # noqa: E731
    return folded_inputs(window_frames(spec, *map(f64, (cp, cr, tp, tr))), f64(ph), f64(style), phase_scale)


def _array(x) -> dict:
    """A float32 array as JSON: its dims and its little-endian bytes in base64 (exact, a third of decimal's size)."""
    x = np.ascontiguousarray(x, dtype="<f4")
    return {"dims": list(x.shape), "b64": base64.b64encode(x.tobytes()).decode("ascii")}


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

    def upload(self, text: str, name: str) -> Clip:
        from rsmt.motion.bvh import parse_bvh

        name = Path(name or "upload.bvh").name
        with self.lock:
            return self._add(parse_bvh(text, name), name, "upload")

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
        try:
            return self.clips[cid]
        except KeyError:
            raise DataError(f"no clip {cid!r} (known: {', '.join(self.clips)})") from None

    def clip_positions(self, cid: str) -> dict:
        from rsmt.data.features import heading_angle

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
        from rsmt.data.features import yaw_quat
        from rsmt.data.runner import MAX_FRAMES
        from rsmt.motion import quat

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
        except (KeyError, TypeError, ValueError) as e:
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
        c_rot, c_pos = cclip.motion.slice(ci + 1 - CONTEXT_FRAMES, ci + 1).fk()
        t_rot, t_pos = tclip.motion.slice(ti - 1, ti + 1).fk()
        phase = self.phase(cclip.id)[ci + 1 - CONTEXT_FRAMES:ci + 1]
        # the target turned about +Y around its root and moved by the offset (the ground handle)
        pivot = t_pos[-1, 0] * np.array([1.0, 0.0, 1.0])
        yq = yaw_quat(np.array(np.radians(turn)))
        t_pos = quat.mul_vec(np.broadcast_to(yq, t_pos.shape[:-1] + (4,)), t_pos - pivot) + pivot \
            + np.array([offset[0], 0.0, offset[1]])
        t_rot = quat.mul(np.broadcast_to(yq, t_rot.shape), t_rot)
        style = np.stack([self.style(str(styles[k % len(styles)])) for k in range(crowd)])
        B = crowd
        cp, cr = np.repeat(c_pos[None], B, 0), np.repeat(c_rot[None], B, 0)
        tp, tr = np.repeat(t_pos[None], B, 0), np.repeat(t_rot[None], B, 0)
        if B > 1:  # a crowd: each character on its own spot of a grid, its target turned and moved a little
            rng = np.random.default_rng(seed)
            side = int(np.ceil(np.sqrt(B)))
            for k in range(B):
                shift = np.array([(k % side - (side - 1) / 2) * spacing, 0.0, (k // side) * -spacing])
                a = rng.uniform(-0.6, 0.6)
                q = yaw_quat(np.array(a))
                piv = tp[k, -1, 0] * np.array([1.0, 0.0, 1.0])
                jitter = np.array([rng.uniform(-40, 40), 0.0, rng.uniform(-40, 40)])
                tp[k] = quat.mul_vec(np.broadcast_to(q, tp[k].shape[:-1] + (4,)), tp[k] - piv) + piv + jitter + shift
                tr[k] = quat.mul(np.broadcast_to(q, tr[k].shape), tr[k])
                cp[k] = cp[k] + shift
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
                   "inputs": {"pose": _array(x.pose), "phase": _array(x.phase), "styles": _array(x.prepare[0][first]),
                              **{n: _array(a) for n, a in zip(sc["prepare_inputs"][1:], x.prepare[1:])},
                              **{n: _array(a) for n, a in zip(["window_to_world", "window_quat", "window_origin"],
                                                                x.window)}},
                   "context_positions": _array(cp), "target_positions": _array(tp[:, -1])}
            if STYLE_STRENGTH in sc["prepare_inputs"]:  # the prepare graph's input, fed as the other inputs are
                out["inputs"][STYLE_STRENGTH] = _array(np.ones(B) if strength is None else strength)
            if req.get("baseline"):
                out["baseline_positions"] = _array(self.interpolation(cp[0], cr[0], tp[0], tr[0], frames))
            return out

    def interpolation(self, cp, cr, tp, tr, frames: int) -> np.ndarray:
        """The interpolation baseline (lerp root, slerp local rotations from the last context frame to the target,
        as ``rsmt.evaluation.benchmark.interpolation``): world positions (frames, J, 3)."""
        from rsmt.motion import quat
        from rsmt.motion.skeleton import fk

        sk = self.engine.skeleton
        parents = sk.parents

        def local(g_rot):
            loc = g_rot.copy()
            for j in range(1, len(parents)):
                loc[j] = quat.inv_mul(g_rot[parents[j]], g_rot[j])
            return loc

        a, b = local(cr[-1]), local(tr[-1])
        t = (np.arange(1, frames + 1) / frames)[:, None]
        root = cp[-1, 0] * (1 - t) + tp[-1, 0] * t
        rot = quat.slerp(np.repeat(a[None], frames, 0), np.repeat(b[None], frames, 0),
                         np.broadcast_to(t[:, None, :], (frames, len(parents), 1)))
        return fk(rot, root, sk)[1]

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
        except (KeyError, TypeError, ValueError) as e:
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
        from rsmt.motion import quat
        from rsmt.motion.bvh import format_bvh, motion_into_template
        from rsmt.motion.motion import Motion
        from rsmt.motion.skeleton import ik

        with self.lock:
            cp, cr, pos, rot = self._generated(req, "BVH")
            positions = np.concatenate([cp, pos])
            rotations = np.concatenate([cr, rot])
            local, root = ik(positions, rotations, self.engine.skeleton)
            cclip = self.clip(str(req["context"]["clip"]))
            m = Motion(cclip.motion.skeleton, quat.unroll(local, 0), root, self.fps, {"name": "studio"})
            out = motion_into_template(cclip.bvh, m) if cclip.foreign is None else cclip.foreign.to_file(m)
            return f"{cclip.id}-transition.bvh", format_bvh(out)


class Handler(BaseHTTPRequestHandler):
    studio: Studio
    server_version = "rsmt-studio"
    protocol_version = "HTTP/1.1"

    def log_message(self, fmt, *args):  # quiet: errors are answered in JSON
        if os.environ.get("RSMT_STUDIO_LOG"):
            super().log_message(fmt, *args)

    def _send(self, code: int, body: bytes, ctype: str, extra: dict | None = None):
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cross-Origin-Opener-Policy", "same-origin")
        self.send_header("Cross-Origin-Embedder-Policy", "require-corp")
        self.send_header("Cross-Origin-Resource-Policy", "same-origin")
        self.send_header("Cache-Control", "no-cache")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def _json(self, obj, code: int = 200):
        self._send(code, json.dumps(obj, separators=(",", ":")).encode(), "application/json")

    def _file(self, path: Path):
        if not path.is_file():
            return self._json({"error": f"not found: {self.path}"}, 404)
        self._send(200, path.read_bytes(), TYPES.get(path.suffix, "application/octet-stream"))

    def _guard(self, fn):
        try:
            fn()
        except RsmtError as e:
            self._json({"error": str(e)}, 400)
        except Exception as e:  # a bug: answered, logged, and the server keeps serving
            traceback.print_exc()
            self._json({"error": f"internal error: {type(e).__name__}: {e}"}, 500)

    def do_HEAD(self):
        self.do_GET()

    def do_GET(self):
        self._guard(self._get)

    def do_POST(self):
        self._guard(self._post)

    def _get(self):
        st = self.studio
        path = unquote(urlparse(self.path).path)
        if path in ("/", "/index.html"):
            return self._file(STATIC / "index.html")
        if path.startswith("/static/"):
            f = (STATIC / path[len("/static/"):]).resolve()
            if STATIC.resolve() not in f.parents:
                return self._json({"error": "not found"}, 404)
            return self._file(f)
        models = {"/model/step.onnx": "rsmt.onnx", "/model/prepare.onnx": "rsmt.prepare.onnx",
                  "/model/sidecar.json": "rsmt.json"}
        if path in models:
            return self._file(st.model_dir / models[path])
        if path == "/model/step.int8.onnx":
            return self._file(st.int8_step())
        if path == "/api/info":
            return self._json(st.info())
        if path == "/api/clips":
            return self._json({"clips": [c.info() for c in list(st.clips.values())]})
        if path.startswith("/api/clip/"):
            return self._json(st.clip_positions(path[len("/api/clip/"):]))
        return self._json({"error": f"not found: {path}"}, 404)

    def _body(self) -> bytes:
        n = int(self.headers.get("Content-Length") or 0)
        if n > MAX_UPLOAD:
            self.rfile.read(n)
            raise DataError(f"request body of {n} bytes is larger than {MAX_UPLOAD // 2**20} MiB")
        return self.rfile.read(n)

    def _post(self):
        st = self.studio
        path = urlparse(self.path).path
        body = self._body()
        if path == "/api/upload":
            name = unquote(self.headers.get("X-Name") or "upload.bvh")
            if b"\x00" in body[:65536]:
                raise DataError(f"{name}: binary data, not a BVH text file")
            try:
                text = body.decode("utf-8")
            except UnicodeDecodeError:
                text = body.decode("latin-1")
            return self._json(st.upload(text, name).info())
        try:
            req = json.loads(body or b"{}")
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise DataError(f"the request body is not valid JSON ({e})") from None
        if not isinstance(req, dict):
            raise DataError("the request body must be a JSON object")
        if path == "/api/transition":
            return self._json(st.transition(req))
        if path == "/api/judge":
            return self._json(st.judge(req))
        if path == "/api/bvh":
            name, text = st.bvh(req)
            return self._send(200, text.encode(), "text/plain; charset=utf-8",
                              {"Content-Disposition": f'attachment; filename="{name}"'})
        return self._json({"error": f"not found: {path}"}, 404)


def make_server(studio: Studio, port: int = 0) -> ThreadingHTTPServer:
    """The HTTP server on 127.0.0.1:``port`` (0: a free port); ``server.server_address[1]`` is the port."""
    handler = type("StudioHandler", (Handler,), {"studio": studio})
    server = ThreadingHTTPServer(("127.0.0.1", port), handler)
    server.daemon_threads = True
    return server


def run(args) -> int:
    """``rsmt studio``: export, serve, print the URL, open a browser unless ``--no-browser``."""
    if not (STATIC / "index.html").is_file():
        raise RsmtError(f"{STATIC}: the studio page is not built (run `make studio-build`)")
    if not 0 <= args.port <= 65535:
        raise RsmtError(f"--port must be 0..65535, got {args.port}")
    studio = Studio(args.checkpoint, args.clips)
    try:
        server = make_server(studio, args.port)
    except OSError as e:
        raise RsmtError(f"--port {args.port}: cannot listen on 127.0.0.1 ({e.strerror or e})") from None
    url = f"http://127.0.0.1:{server.server_address[1]}/"
    for s in studio.skipped:
        print(f"skipped {s}")
    print(f"rsmt studio: {url} ({len(studio.clips)} clips; Ctrl-C stops)", flush=True)
    if not args.no_browser:
        import webbrowser

        threading.Thread(target=webbrowser.open, args=(url,), daemon=True).start()
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0
