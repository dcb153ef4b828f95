"""``rsmt export-onnx``: the sampler as ONNX graphs for a game engine, and :class:`OnnxRunner`, the game loop over them
in Python (onnxruntime).

- ``prepare``: once per transition — style clip (B, 120, 12J) and target pose (window frame) in; the FiLM vectors,
  attention keys/values of both style embeddings and the target code out.
- ``step``: once per frame — those tensors plus the state (pose, phase, LSTM h and c) and the frames remaining
  (``tta``, int64) in; the next state (and the attention weights) out. Feed the outputs back as the next inputs.
- ``world``: once per frame — the state's pose (``pos``, ``rot6d``) and the window frame (``theta``, ``origin``) in;
  world joint positions (B, J, 3) and rotations (B, J, 4) out (forward kinematics of the rotation-represented joints,
  then the window frame's yaw and shift; :class:`rsmt.inference.world.WorldPose`).
- ``step`` in int8 (``export(..., int8=True)``): the step graph with its weight matrices quantized to int8
  (onnxruntime dynamic quantization, per output channel; activations quantized per frame), except the two layers that
  carry most of the quantization error (see :data:`INT8_KEEP_FLOAT`). Faster, less exact: ``benchmarks/speed.py``
  reports its error.

Everything is in the transition's window frame (see ``docs`` in the README: facing +Z at the last context frame,
origin under its root) until the ``world`` graph. A JSON sidecar lists the inputs and outputs with their shapes, the
skeleton, and the normalisation-free conventions needed to build the inputs.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import torch
from torch import nn

from rsmt.errors import DataError, RsmtError
from rsmt.inference.world import WorldPose
from rsmt.io import atomic_path, atomic_write_json
from rsmt.models.sampler import CONTEXT_FRAMES, Prepared, StyleContext, StyleSampler

STYLE_FRAMES = 120


class PrepareGraph(nn.Module):
    def __init__(self, sampler: StyleSampler):
        super().__init__()
        self.sampler = sampler

    def forward(self, style_clip, target_pos, target_vel, target_rot6d):
        p = self.sampler.prepare(style_clip, target_pos, target_vel, target_rot6d)
        outs = [p.state_style.gamma, p.state_style.beta, p.decoder_style.gamma, p.decoder_style.beta, p.target_code]
        if self.sampler.cfg.use_attention:
            outs += [p.state_style.keys, p.state_style.values, p.decoder_style.keys, p.decoder_style.values]
        return tuple(outs)


class StepGraph(nn.Module):
    def __init__(self, sampler: StyleSampler):
        super().__init__()
        self.sampler = sampler

    def forward(self, s_gamma, s_beta, d_gamma, d_beta, target_code, target_pos, target_rot6d, pos, vel, rot6d, phase,
                h, c, tta, s_keys=None, s_values=None, d_keys=None, d_values=None):
        empty = s_gamma[:, None, :0]
        s_ctx = StyleContext(s_gamma, s_beta, s_keys if s_keys is not None else empty, s_values if s_values is not None else empty)
        d_ctx = StyleContext(d_gamma, d_beta, d_keys if d_keys is not None else empty, d_values if d_values is not None else empty)
        o = self.sampler.step(Prepared(s_ctx, d_ctx, target_code, target_pos, target_rot6d), pos, vel, rot6d, phase,
                              h, c, tta)
        outs = (o.pos, o.vel, o.rot6d, o.phase, o.h, o.c)
        return outs + ((o.attention,) if o.attention is not None else ())


class WorldGraph(nn.Module):
    def __init__(self, world: WorldPose):
        super().__init__()
        self.world = world

    def forward(self, pos, rot6d, theta, origin):
        return self.world(pos, rot6d, *WorldPose.frame(theta, origin))


PREPARE_IN = ["style_clip", "target_pos", "target_vel", "target_rot6d"]
PREPARE_OUT = ["s_gamma", "s_beta", "d_gamma", "d_beta", "target_code"]
ATTN = ["s_keys", "s_values", "d_keys", "d_values"]
STEP_IN = ["s_gamma", "s_beta", "d_gamma", "d_beta", "target_code", "target_pos", "target_rot6d", "pos", "vel",
           "rot6d", "phase", "h", "c", "tta"]
STEP_OUT = ["next_pos", "next_vel", "next_rot6d", "next_phase", "next_h", "next_c"]
STATE = ["pos", "vel", "rot6d", "phase", "h", "c"]
WORLD_IN = ["pos", "rot6d", "theta", "origin"]
WORLD_OUT = ["positions", "rotations"]
# Layers left in float32 by the int8 export: on the bundled sampler, quantizing either of them alone moves the joints
# by ~0.75 cm over 40 frames, any other layer alone by < 0.2 cm (one feeds a LayerNorm, the other reads the attention
# output). With them in float32 the int8 step moves joints by 0.05–0.08 cm on average, at most ~0.5–0.9 cm.
INT8_KEEP_FLOAT = ("decoder_style.proj", "dec3")


def example_inputs(sampler: StyleSampler, batch: int = 1):
    cfg = sampler.cfg
    P, J, M = cfg.num_position_joints, cfg.num_joints, cfg.phase_channels
    g = torch.Generator().manual_seed(0)
    style = torch.randn(batch, STYLE_FRAMES, cfg.style_features, generator=g)
    tp, tv = torch.randn(batch, P, 3, generator=g) * 20, torch.randn(batch, P, 3, generator=g)
    tr = torch.randn(batch, J, 6, generator=g)
    state = (torch.randn(batch, P, 3, generator=g) * 20, torch.randn(batch, P, 3, generator=g),
             torch.randn(batch, J, 6, generator=g), torch.randn(batch, 2 * M, generator=g) * 10)
    h = torch.zeros(batch, cfg.lstm)
    return (style, tp, tv, tr), state, (h, h.clone())


def world_pose(config: dict) -> WorldPose:
    """The :class:`WorldPose` of a checkpoint's skeleton and spec (``config`` as saved beside the weights)."""
    from rsmt.motion.skeleton import Skeleton
    from rsmt.motion.spec import SkeletonSpec

    skeleton = Skeleton.from_json(config["skeleton"])
    spec = SkeletonSpec.from_json(config["spec"]).bind(skeleton)
    return WorldPose(skeleton.parents, skeleton.offsets, spec.position_joints)


def export(sampler: StyleSampler, out: str | Path, config: dict, int8: bool = False) -> dict:
    """Write ``out`` (the step graph), ``out``.prepare.onnx, ``out``.world.onnx, with ``int8`` also ``out``.int8.onnx
    (the quantized step graph), and ``out``.json; returns the sidecar."""
    out = Path(out)
    if out.suffix != ".onnx":
        raise RsmtError(f"{out}: the output must end in .onnx")
    sampler = sampler.eval()
    attn = sampler.cfg.use_attention
    prep_in, state, (h, c) = example_inputs(sampler, 2)
    with torch.no_grad():
        prepared = PrepareGraph(sampler)(*prep_in)
    tta = torch.tensor([20, 20], dtype=torch.long)
    base = list(prepared[:5]) + [prep_in[1], prep_in[3], *state, h, c, tta]
    step_inputs = tuple(base + (list(prepared[5:]) if attn else []))
    step_in_names = STEP_IN + (ATTN if attn else [])
    prep_out_names = PREPARE_OUT + (ATTN if attn else [])
    step_out_names = STEP_OUT + (["attention"] if attn else [])
    dyn = {n: {0: "batch"} for n in step_in_names + step_out_names}
    prep_path, world_path = out.with_suffix(".prepare.onnx"), out.with_suffix(".world.onnx")
    int8_path = out.with_suffix(".int8.onnx")
    with atomic_path(prep_path) as tmp:
        torch.onnx.export(PrepareGraph(sampler), prep_in, str(tmp), input_names=PREPARE_IN, output_names=prep_out_names,
                          dynamic_axes={n: {0: "batch"} for n in PREPARE_IN + prep_out_names},
                          opset_version=17, dynamo=False)
    with atomic_path(out) as tmp:
        torch.onnx.export(StepGraph(sampler), step_inputs, str(tmp), input_names=step_in_names,
                          output_names=step_out_names, dynamic_axes=dyn, opset_version=17, dynamo=False)
    world_inputs = (state[0], state[2], torch.tensor([0.3, -2.0]), torch.tensor([[10.0, 0.0, -5.0], [0.0, 0.0, 0.0]]))
    with atomic_path(world_path) as tmp:
        torch.onnx.export(WorldGraph(world_pose(config)), world_inputs, str(tmp), input_names=WORLD_IN,
                          output_names=WORLD_OUT, dynamic_axes={n: {0: "batch"} for n in WORLD_IN + WORLD_OUT},
                          opset_version=17, dynamo=False)
    if int8:
        with atomic_path(int8_path) as tmp:
            quantize_step(out, tmp)
    shapes = {n: list(t.shape[1:]) for n, t in zip(step_in_names, step_inputs)}
    sidecar = {"step": out.name, "prepare": prep_path.name, "world": world_path.name,
               "step_int8": int8_path.name if int8 else None,
               "step_inputs": step_in_names, "step_outputs": step_out_names,
               "prepare_inputs": PREPARE_IN, "prepare_outputs": prep_out_names,
               "world_inputs": WORLD_IN, "world_outputs": WORLD_OUT, "shapes_without_batch": shapes,
               "feedback": {"next_pos": "pos", "next_vel": "vel", "next_rot6d": "rot6d", "next_phase": "phase",
                            "next_h": "h", "next_c": "c"},
               "fps": sampler.cfg.fps, "skeleton": config.get("skeleton"), "spec": config.get("spec"),
               "position_joints_first": "pos/vel rows follow spec position joints; rot6d rows all joints",
               "world_frame": "theta: yaw (radians about +Y) of the window frame, origin: its origin (world cm); "
                              "world rotations are (w, x, y, z)"}
    atomic_write_json(out.with_suffix(".json"), sidecar)
    return sidecar


# --- int8 ------------------------------------------------------------------------------------------------------------

def _gemm_to_matmul(model):
    """Rewrite every Gemm with a constant weight as MatMul (+ Add of the bias): onnxruntime's dynamic quantization
    quantizes MatMul only. Returns the rewritten model (onnxruntime fuses MatMul + Add back where they stay float)."""
    from onnx import helper, numpy_helper

    inits = {i.name: i for i in model.graph.initializer}
    nodes = []
    for n in model.graph.node:
        if n.op_type != "Gemm" or n.input[1] not in inits:
            nodes.append(n)
            continue
        at = {a.name: helper.get_attribute_value(a) for a in n.attribute}
        if at.get("transA", 0) or at.get("alpha", 1.0) != 1.0 or at.get("beta", 1.0) != 1.0:
            nodes.append(n)
            continue
        w = numpy_helper.to_array(inits[n.input[1]])
        w = w.T if at.get("transB", 0) else w
        w_name = n.input[1] + "_kn"
        model.graph.initializer.append(numpy_helper.from_array(np.ascontiguousarray(w), w_name))
        has_bias = len(n.input) > 2 and n.input[2]
        mm_out = n.output[0] + "_matmul" if has_bias else n.output[0]
        nodes.append(helper.make_node("MatMul", [n.input[0], w_name], [mm_out], name=n.name + "_matmul"))
        if has_bias:
            nodes.append(helper.make_node("Add", [mm_out, n.input[2]], [n.output[0]], name=n.name + "_bias"))
    del model.graph.node[:]
    model.graph.node.extend(nodes)
    used = {i for n in model.graph.node for i in n.input}
    keep = [i for i in model.graph.initializer if i.name in used]
    del model.graph.initializer[:]
    model.graph.initializer.extend(keep)
    return model


def quantize_step(src: str | Path, dst: str | Path) -> None:
    """The float32 step graph ``src`` with int8 weights (per output channel) and per-frame int8 activations
    (onnxruntime ``quantize_dynamic``), except the layers of :data:`INT8_KEEP_FLOAT`, written to ``dst``."""
    import logging
    import tempfile

    import onnx
    from onnxruntime.quantization import QuantType, quantize_dynamic

    model = _gemm_to_matmul(onnx.load(str(src)))
    # node names carry the module path: "/decoder_style/proj/Gemm_matmul", "/experts.0/Gemm_matmul"
    keep = [n.name for n in model.graph.node if n.op_type == "MatMul"
            and any(f"/{m}/" in n.name or f"/{m.replace('.', '/')}/" in n.name for m in INT8_KEEP_FLOAT)]
    if len(keep) != len(INT8_KEEP_FLOAT):
        raise RsmtError(f"int8 export: expected one layer each for {', '.join(INT8_KEEP_FLOAT)}, found {keep}")
    with tempfile.TemporaryDirectory() as d:
        mm = Path(d) / "step.matmul.onnx"
        onnx.save(model, str(mm))
        level = logging.getLogger().level
        logging.getLogger().setLevel(logging.ERROR)  # the quantizer logs every node it skips
        try:
            quantize_dynamic(str(mm), str(dst), weight_type=QuantType.QInt8, per_channel=True,
                             op_types_to_quantize=["MatMul"], nodes_to_exclude=keep)
        finally:
            logging.getLogger().setLevel(level)


# --- the game loop in Python -----------------------------------------------------------------------------------------

class OnnxRunner:
    """The exported graphs in onnxruntime, driven like :class:`rsmt.inference.transition.Transition`: ``start(...)``
    once per transition (the same arguments, numpy arrays), ``step()`` per frame for the whole batch, world poses out.

    Per frame it runs the step graph and the world graph through I/O bindings set up in ``start``: the state lives in
    two preallocated buffer sets that the two graphs read and write in turn, so a frame allocates nothing and copies
    only the world pose into the transition's history (:attr:`positions`, :attr:`rotations`, :attr:`attention`).
    ``int8=True`` runs the quantized step graph (exported with ``int8=True``). Like the exported step, it generates
    without target noise and without ``height_pull``.
    """

    def __init__(self, path: str | Path, threads: int | None = None, int8: bool = False):
        import onnxruntime as ort

        path = Path(path)
        self.sidecar = sc = json.loads(path.with_suffix(".json").read_text())
        if int8 and not sc.get("step_int8"):
            raise RsmtError(f"{path}: exported without the int8 step graph (export it with int8=True)")
        if not sc.get("world"):
            raise RsmtError(f"{path}: exported without the world graph; export it again")
        self.threads = threads or os.cpu_count() or 1

        def session(name, threads):
            opts = ort.SessionOptions()
            opts.intra_op_num_threads, opts.inter_op_num_threads = threads, 1
            opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
            return ort.InferenceSession(str(path.parent / name), opts, providers=["CPUExecutionProvider"])

        self._ort = ort
        self.prepare_session = session(sc["prepare"], self.threads)
        self.step_session = session(sc["step_int8"] if int8 else sc["step"], self.threads)
        self.world_session = session(sc["world"], 1)  # a few hundred flops: one thread
        from rsmt.motion.skeleton import Skeleton
        from rsmt.motion.spec import SkeletonSpec

        self.skeleton = Skeleton.from_json(sc["skeleton"])
        self.spec = SkeletonSpec.from_json(sc["spec"]).bind(self.skeleton)
        self.fps = sc["fps"]
        self.frames = self.i = 0

    def start(self, context_positions, context_rotations, context_phase, target_positions, target_rotations,
              frames: int, style_clip) -> None:
        """As :meth:`Transition.start` (no target noise): world context (B, 10, J, ·), phase (B, 10, 2M), target and
        the frame before it (B, 2, J, ·), ``frames`` to generate, style-clip features (B, 120, 12J)."""
        from rsmt.data import features
        from rsmt.inference.transition import MAX_FRAMES
        from rsmt.motion import quat

        if not 1 <= int(frames) <= MAX_FRAMES:
            raise DataError(f"transition length must be 1..{MAX_FRAMES} frames, got {frames}")
        f64 = lambda x: np.asarray(x, dtype=np.float64)  # noqa: E731  (window conversion in float64, fed as float32)
        cp, cr, tp, tr = map(f64, (context_positions, context_rotations, target_positions, target_rotations))
        ph = np.asarray(context_phase, dtype=np.float32)
        if cp.shape[1] != CONTEXT_FRAMES:
            raise DataError(f"the context must be {CONTEXT_FRAMES} frames, got {cp.shape[1]}")
        B, P = cp.shape[0], self.spec.position_joints
        f32 = lambda x: np.ascontiguousarray(x, dtype=np.float32)  # noqa: E731
        theta = features.heading_angle(self.spec.facing(cp[:, -1]))
        origin = cp[:, -1, 0] * np.array([1.0, 0.0, 1.0])
        wp, wr = features.to_window(np.concatenate([cp, tp], 1), np.concatenate([cr, tr], 1), theta, origin)
        vel = np.concatenate([wp[:, :1, P] * 0, wp[:, 1:, P] - wp[:, :-1, P]], axis=1)
        vel[:, CONTEXT_FRAMES] = 0.0  # the context's end and the target are not neighbours
        vel[:, -1] = wp[:, -1, P] - wp[:, -2, P]
        pos, r6 = wp[:, :, P], quat.to_6d(wr)
        sc = self.sidecar
        prep = self.prepare_session.run(None, {"style_clip": f32(style_clip), "target_pos": f32(pos[:, -1]),
                                               "target_vel": f32(vel[:, -1]), "target_rot6d": f32(r6[:, -1])})
        consts = {**dict(zip(sc["prepare_outputs"], prep)), "target_pos": f32(pos[:, -1]),
                  "target_rot6d": f32(r6[:, -1])}
        lstm = sc["shapes_without_batch"]["h"][0]
        h = c = np.zeros((B, lstm), np.float32)
        for k in range(CONTEXT_FRAMES - 1):  # LSTM warm-up on the context (its outputs are not used)
            warm = np.full(B, int(frames) + CONTEXT_FRAMES - 2 - k, np.int64)
            res = self.step_session.run(["next_h", "next_c"], {**consts, "pos": f32(pos[:, k]), "vel": f32(vel[:, k]),
                                                               "rot6d": f32(r6[:, k]), "phase": ph[:, k], "h": h,
                                                               "c": c, "tta": warm})
            h, c = res
        last = CONTEXT_FRAMES - 1
        first = dict(zip(STATE, [f32(pos[:, last]), f32(vel[:, last]), f32(r6[:, last]), f32(ph[:, last]), h, c]))
        # two state buffer sets: frame i reads set i % 2 and writes the other
        self._state = [{k: v.copy() for k, v in first.items()}, {k: np.empty_like(v) for k, v in first.items()}]
        self._tta = np.zeros(B, np.int64)
        T = consts["s_keys"].shape[1] if "s_keys" in consts else 0
        self._attention = np.zeros((B, T), np.float32) if "attention" in sc["step_outputs"] else None
        self._world = (np.zeros((B, self.skeleton.num_joints, 3), np.float32),
                       np.zeros((B, self.skeleton.num_joints, 4), np.float32))
        ov = self._ort.OrtValue.ortvalue_from_numpy
        self._keep = [consts, theta.astype(np.float32), f32(origin)]  # the bound buffers must stay alive
        self._step_bind, self._world_bind = [], []
        for k in (0, 1):
            src, dst = self._state[k], self._state[1 - k]
            b = self.step_session.io_binding()
            for name, arr in consts.items():
                b.bind_ortvalue_input(name, ov(arr))
            for name in STATE:
                b.bind_ortvalue_input(name, ov(src[name]))
                b.bind_ortvalue_output("next_" + name, ov(dst[name]))
            b.bind_ortvalue_input("tta", ov(self._tta))
            if self._attention is not None:
                b.bind_ortvalue_output("attention", ov(self._attention))
            self._step_bind.append(b)
            w = self.world_session.io_binding()
            w.bind_ortvalue_input("pos", ov(dst["pos"]))
            w.bind_ortvalue_input("rot6d", ov(dst["rot6d"]))
            w.bind_ortvalue_input("theta", ov(self._keep[1]))
            w.bind_ortvalue_input("origin", ov(self._keep[2]))
            w.bind_ortvalue_output("positions", ov(self._world[0]))
            w.bind_ortvalue_output("rotations", ov(self._world[1]))
            self._world_bind.append(w)
        self.frames, self.i = int(frames), 0
        self.positions = np.zeros((self.frames, *self._world[0].shape), np.float32)  # (frames, B, J, 3) world
        self.rotations = np.zeros((self.frames, *self._world[1].shape), np.float32)
        self.attention = np.zeros((self.frames, B, T), np.float32) if self._attention is not None else None

    @property
    def done(self) -> bool:
        return self.i >= self.frames

    def step(self):
        """The next frame of every transition in the batch: a ``Pose`` of numpy arrays (B, J, 3) and (B, J, 4),
        world (views of :attr:`positions` / :attr:`rotations`)."""
        from rsmt.inference.transition import Pose

        if self.done:
            raise DataError(f"the transition is complete ({self.frames} frames); call start() again")
        i, k = self.i, self.i % 2
        self._tta[:] = self.frames - 1 - i
        self.step_session.run_with_iobinding(self._step_bind[k])
        self.world_session.run_with_iobinding(self._world_bind[k])
        self.positions[i], self.rotations[i] = self._world
        if self.attention is not None:
            self.attention[i] = self._attention
        self.i += 1
        return Pose(self.positions[i], self.rotations[i])


def export_checkpoint(checkpoint: str | None, out: str, int8: bool = False) -> str:
    from rsmt.inference.transition import Transition

    e = Transition(checkpoint)
    s = export(e.model, out, e.config, int8=int8)
    extra = f", {Path(out).with_suffix('.int8.onnx')} (per-frame step, int8)" if int8 else ""
    return f"wrote {out} (per-frame step), {Path(out).with_suffix('.prepare.onnx')} (once per transition), " \
           f"{Path(out).with_suffix('.world.onnx')} (world pose per frame){extra} and " \
           f"{Path(out).with_suffix('.json')}; inputs: {', '.join(s['step_inputs'])}"
