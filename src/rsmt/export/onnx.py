"""``rsmt export-onnx``: the sampler as ONNX graphs for a game engine, and :class:`OnnxRunner`, the game loop over them
in Python (onnxruntime).

- ``prepare``: once per transition — style clip (B, 120, 12J) and target pose (window frame) in, and for a sampler
  with a null style (trained with style dropout; the sidecar's ``null_style``) the style strength ``style_strength``
  (B,) (1 as trained, 0 no style, above 1 more; the checkpoint's default: the sidecar's ``style_strength_default``);
  the FiLM vectors, attention keys/values of both style embeddings, the target's contributions to the recurrent
  core and the decoder, and the target offset out (:class:`rsmt.export.fused.FusedPrepare`).
- ``step``: once per frame — those tensors, the window frame (``window_to_world``, ``window_quat``,
  ``window_origin``: :func:`rsmt.export.packing.window_inputs`), the state (``pose``, ``phase``, the recurrent core's:
  the LSTM's ``h`` and ``c``, the GRU's ``h``; the sidecar's ``recurrent_state``)
  and the frames remaining (``tta``, int64) in; the next state, the world pose (joint positions (B, J, 3) and
  rotations (B, J, 4), (w, x, y, z)) and the attention weights (B, 1, T') out. Feed ``next_*`` back as the next
  inputs. The graph is :class:`rsmt.export.fused.FusedStep`: the sampler's step and the world conversion with every
  normalisation and per-transition constant folded in (about 180 operations after onnxruntime's own fusions).
- ``step`` in int8 (``export(..., int8=True)``): the step graph with its weight matrices quantized to 7-bit int8
  (onnxruntime dynamic quantization, per output channel; activations quantized per frame to uint8), except the layers
  that carry most of the quantization error (see :data:`INT8_KEEP_FLOAT`). 7-bit weights make the integer sums exact
  on every x86-64 CPU, with or without VNNI (see :data:`INT8_WEIGHT_MAX`). Faster, less exact:
  ``benchmarks/speed.py`` reports its error.

The state is in the transition's window frame (see docs/conventions.md: facing +Z at the last context frame,
origin under its root); only the world pose outputs are in world coordinates. A JSON sidecar lists the inputs and
outputs with their shapes, the skeleton, and the conventions needed to build the inputs.
"""

from __future__ import annotations

import copy
import json
import os
import warnings
from pathlib import Path

import numpy as np
import torch

import rsmt.cpu
from rsmt.data.constants import STYLE_FRAMES
from rsmt.data.runner import Pose, recorded_style_strength
from rsmt.errors import RsmtError
from rsmt.export.fused import STEP_STATE, fused
from rsmt.export.packing import TransitionInputs, pose_vector, window_inputs
from rsmt.export.runners import FoldedRunner
from rsmt.io import atomic_path, atomic_write_json
from rsmt.models.cores import spec_of
from rsmt.models.sampler import StyleSampler

PREPARE_IN = ["style_clip", "target_pos", "target_vel", "target_rot6d"]
# the prepare graph's input after PREPARE_IN for a sampler with a null style: (B,) float32. (No default value: an
# input with an initializer of its name is one onnxruntime-web will not take a feed for.)
STYLE_STRENGTH = "style_strength"
# the step graph's state inputs (its outputs are "next_" + each) are FusedStep.state_names: STEP_STATE, then the
# recurrent core's (rsmt.models.cores: the LSTM's h, c; the GRU's h)
FRAME_IN = ["tta", "window_to_world", "window_quat", "window_origin"]
# Layers left in float32 by the int8 export. pose_norm reads the raw state (centimetres next to unit 6D columns: one
# int8 scale cannot hold both). The other two (one feeds a LayerNorm, the other reads the attention output) carry the
# most quantization error of the rest: over the int8 test's 4 transitions of the bundled sampler (7-bit weights),
# keeping them float gives 0.10 cm mean / 0.56 cm max joint error, quantizing them too 0.12 / 1.02 cm, at no
# measurable speed gain.
INT8_KEEP_FLOAT = ("pose_norm", "decoder_style.proj", "dec3")


def require_onnx():
    """The ``onnx`` package (the ``export`` extra: the graphs are written and rewritten with it), or a one-line
    RsmtError naming the extra where it is not installed."""
    try:
        import onnx
    except ImportError:
        raise RsmtError("ONNX export needs the onnx package: pip install 'rsmt[export]'") from None
    return onnx


def example_inputs(sampler: StyleSampler, batch: int = 1):
    """Random (prepare inputs, (pos, vel, rot6d, phase), initial recurrent state) of the sampler's sizes."""
    cfg = sampler.cfg
    P, J, M = cfg.num_position_joints, cfg.num_joints, cfg.phase_channels
    g = torch.Generator().manual_seed(0)
    style = torch.randn(batch, STYLE_FRAMES, cfg.style_features, generator=g)
    tp, tv = torch.randn(batch, P, 3, generator=g) * 20, torch.randn(batch, P, 3, generator=g)
    tr = torch.randn(batch, J, 6, generator=g)
    state = (torch.randn(batch, P, 3, generator=g) * 20, torch.randn(batch, P, 3, generator=g),
             torch.randn(batch, J, 6, generator=g), torch.randn(batch, 2 * M, generator=g) * 10)
    return (style, tp, tv, tr), state, sampler.initial_state(batch)


class PhaseEncoder(torch.nn.Module):
    """The phase model's encoder as one graph (``out``.phase.onnx): (B, 3J, N) mean-removed root-local velocity
    windows (:func:`rsmt.data.phase_features.windows`) -> its curves ``latent`` (B, M, N) and ``phase_xy`` (B, M, 2), the
    phase layer's output, whose angle atan2(y, x) / 2π is the shift S. The FFT's frequency and amplitude of the curves
    are left to the caller (:mod:`rsmt.runtime` computes them with numpy's real FFT, as
    :func:`rsmt.models.phase.fft_parameters` does)."""

    def __init__(self, model):
        super().__init__()
        self.model = copy.deepcopy(model).eval()  # the caller's model keeps its mode and BatchNorm statistics

    def forward(self, x):
        y = self.model.encoder(x)
        return y, torch.einsum("bmn,mkn->bmk", y, self.model.phase_weight) + self.model.phase_bias


def export_phase(model, out: str | Path) -> dict:
    """Write the phase model's encoder (:class:`PhaseEncoder`) to ``out``; returns its sidecar entry."""
    cfg = model.config
    x = torch.randn(2, cfg.input_channels, cfg.window, generator=torch.Generator().manual_seed(0))
    with atomic_path(out) as tmp:
        torch.onnx.export(PhaseEncoder(model).eval(), (x,), str(tmp), input_names=["windows"],
                          output_names=["latent", "phase_xy"],
                          dynamic_axes={n: {0: "batch"} for n in ("windows", "latent", "phase_xy")},
                          opset_version=17, dynamo=False)
    return {"graph": Path(out).name, "joints": list(cfg.joints), "channels": cfg.channels, "window": cfg.window,
            "fps": cfg.fps, "inputs": ["windows"], "outputs": ["latent", "phase_xy"],
            "windows": "(B, 3J, N): per-frame joint displacements in the root-local facing frame (cm/frame), "
                       "joint-major, each window mean-removed per channel; it labels its centre frame",
            "labels": "S = atan2(phase_xy[..., 1], phase_xy[..., 0]) / 2pi mod 1; F, A from the real FFT of latent "
                      "(DC dropped): F = sum(power * k / (N dt)) / sum(power), A = 2 sqrt(sum(power)) / N"}


def character_entry(path: str | Path, skeleton, spec, given: dict | None = None) -> dict:
    """``export-onnx --character``'s ``OUT.character.json``: a humanoid clip's skeleton (re-rooted at its pelvis),
    units and rate, and the retargeters onto the model's ``skeleton`` and back that ``rsmt transition`` builds for a
    context clip of that file (:func:`rsmt.data.foreign.between_model`), for :class:`rsmt.runtime.Character`."""
    from rsmt.data.foreign import between_model
    from rsmt.motion.bvh import read_bvh
    from rsmt.motion.humanoid import body_height, guess_units, humanoid_of

    bvh = read_bvh(path)
    if spec.root in bvh.names and bvh.to_motion(root=spec.root).skeleton.names == skeleton.names:
        raise RsmtError(f"{path}: --character: this clip is of the model's own skeleton (export without --character)")
    roles, motion = humanoid_of(bvh, given, f"{path}: --character")
    into, back = between_model(roles, motion, skeleton)
    sk = roles.skeleton
    mapped = {int(j) for j in into.weights.nonzero()[1]}
    return {"file": Path(path).name, "fps": float(bvh.fps), "units": guess_units(body_height(roles, motion)),
            "joints": list(sk.names), "parents": [int(p) for p in sk.parents], "roles": roles.names(),
            "unmapped_joints": [n for j, n in enumerate(sk.names) if j not in mapped],
            "inputs": "per clip: local rotations (T, J, 4) (w, x, y, z) in the order of joints, root positions (T, 3) "
                      "in the character's units, at fps; rsmt.runtime.Runtime.character_transition",
            "into": into.to_json(), "back": back.to_json()}


def export(sampler: StyleSampler, out: str | Path, config: dict, int8: bool = False, phase_model=None,
           character: dict | None = None) -> dict:
    """Write ``out`` (the step graph), ``out``.prepare.onnx, with ``int8`` also ``out``.int8.onnx (the quantized step
    graph), with ``phase_model`` also ``out``.phase.onnx (its encoder, :func:`export_phase`: what a torch-free
    runtime labels the context's phase with), with ``character`` (:func:`character_entry`) also
    ``out``.character.json, and ``out``.json; returns the sidecar."""
    out = Path(out)
    if out.suffix != ".onnx":
        raise RsmtError(f"{out}: the output must end in .onnx")
    require_onnx()
    prepare, step = fused(sampler, config)
    prep_in, (pos, vel, rot6d, phase), recurrent = example_inputs(sampler, 2)
    null_style = sampler.has_null_style
    prep_names = PREPARE_IN + ([STYLE_STRENGTH] if null_style else [])
    recorded = recorded_style_strength(config)  # Transition's default, else 1
    default = 1.0 if recorded is None else float(recorded)
    with torch.no_grad():
        constants = prepare(*prep_in)
    if null_style:
        prep_in = (*prep_in, torch.tensor([0.5, 2.0]))
    frame = [torch.from_numpy(x) for x in window_inputs(np.array([0.3, -2.0]), np.array([[10.0, 0, -5], [0, 0, 0]]))]
    step_inputs = (pose_vector(pos, vel, rot6d), phase, *recurrent, torch.tensor([20, 20]), *frame, *constants)
    state = list(step.state_names)
    step_in = state + FRAME_IN + list(step.constant_names)
    step_out = [f"next_{n}" for n in state] + ["positions", "rotations"] + (["attention"] if sampler.cfg.use_attention
                                                                            else [])
    prep_path, int8_path = out.with_suffix(".prepare.onnx"), out.with_suffix(".int8.onnx")
    with atomic_path(prep_path) as tmp, warnings.catch_warnings():
        # StyleEmbedding.guide branches on the number of style tokens, fixed by the graph's style-clip shape
        warnings.filterwarnings("ignore", category=torch.jit.TracerWarning)
        torch.onnx.export(prepare, prep_in, str(tmp), input_names=prep_names, output_names=list(step.constant_names),
                          dynamic_axes={n: {0: "batch"} for n in prep_names + list(step.constant_names)},
                          opset_version=17, dynamo=False)
    with atomic_path(out) as tmp:
        torch.onnx.export(step, step_inputs, str(tmp), input_names=step_in, output_names=step_out,
                          dynamic_axes={n: {0: "batch"} for n in step_in + step_out}, opset_version=17, dynamo=False)
    if int8:
        with atomic_path(int8_path) as tmp:
            quantize_step(out, tmp)
    phase = export_phase(phase_model, out.with_suffix(".phase.onnx")) if phase_model is not None else None
    char_path = out.with_suffix(".character.json")
    if character is not None:
        atomic_write_json(char_path, character)
    P, J = sampler.cfg.num_position_joints, sampler.cfg.num_joints
    sidecar = {"step": out.name, "prepare": prep_path.name, "step_int8": int8_path.name if int8 else None,
               "step_inputs": step_in, "step_outputs": step_out,
               "prepare_inputs": prep_names, "prepare_outputs": list(step.constant_names), "phase_model": phase,
               "character": char_path.name if character is not None else None,
               "character_joints": character["joints"] if character is not None else None,
               "character_units": character["units"] if character is not None else None,
               "null_style": null_style, "style_strength_default": default if null_style else None,
               "shapes_without_batch": {n: list(t.shape[1:]) for n, t in zip(step_in, step_inputs)},
               "feedback": {f"next_{n}": n for n in state},
               "recurrent_state": {"core": step.core, "inputs": state[len(STEP_STATE):], "initial": "zeros",
                                   "shapes_without_batch": spec_of(sampler.lstm).state_shapes(sampler.cfg.lstm)},
               "phase_scale": step.phase_scale,
               "fps": sampler.cfg.fps, "skeleton": config.get("skeleton"), "spec": config.get("spec"),
               "pose_layout": f"window frame, flattened: positions of the {P} spec position joints (3 each), 6D "
                              f"rotations of all {J} joints (6 each), the position joints' velocities (3 each)",
               "phase": "the phase vectors (interleaved A·cos, A·sin per channel) divided by phase_scale",
               "window_frame": "yaw theta (radians about +Y) and origin (world cm) of the last context frame; "
                               "window_to_world, window_quat and window_origin as rsmt.export.packing.window_inputs "
                               "builds them; world rotations are (w, x, y, z)"}
    atomic_write_json(out.with_suffix(".json"), sidecar)
    return sidecar


# --- int8 ------------------------------------------------------------------------------------------------------------

def _gemm_to_matmul(model):
    """Rewrite every Gemm with a constant weight as MatMul (+ Add of the bias): onnxruntime's dynamic quantization
    quantizes MatMul only. Returns the rewritten model (onnxruntime fuses MatMul + Add back where they stay float)."""
    require_onnx()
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


# onnxruntime runs an int8 MatMul as uint8 activations (the full range 0..255, per frame) times int8 weights. CPUs with
# AVX2 or AVX-512 but without VNNI multiply them with vpmaddubsw, which adds each pair of u8 x s8 products into int16
# with saturation: with 8-bit weights (|w| <= 127) a pair can reach 2 * 255 * 127 = 64,770 and is clipped, so the
# graph moves joints by up to 2.4 cm there (0.49 cm on a VNNI CPU, whose vpdpbusd sums into int32). Emulated in numpy on
# the int8 test's activations, 4e-4 of the 8-bit graph's pair sums saturate. Weights of 7 bits (onnxruntime's
# reduce_range: |w| <= 64) keep every pair within 2 * 255 * 64 = 32,640 <= 32,767, so every CPU computes the same
# exact integer sums (:func:`u8s8_pair_sum_bound` checks the written graph). Over the int8 test's transitions: 0.10 cm
# mean / 0.56 cm max joint error (8-bit weights without saturation: 0.06 / 0.49), at the same speed. uint8 weights
# (u8 x u8, which no x86 instruction saturates) measured 0.06 / 0.36 cm but about twice as slow at batch 128.
INT8_WEIGHT_MAX = 64
INT16_MAX = 32767
# the instruction-set flags that decide which int8 kernels onnxruntime runs (and whether u8 x s8 pairs saturate)
INT8_CPU_FLAGS = ("avx2", "avx512f", "avx512bw", "avx512_vnni", "avx_vnni", "avx_vnni_int8")


def cpu_flags() -> list[str]:
    """This CPU's int8-relevant instruction-set flags (:data:`INT8_CPU_FLAGS` and every ``amx_*``) from
    ``/proc/cpuinfo``, sorted; empty where there is none (not Linux) or on a CPU with none of them."""
    return rsmt.cpu.cpu_flags(INT8_CPU_FLAGS, prefixes=("amx_",))


def u8s8_pair_sum_bound(path: str | Path) -> int:
    """The largest ``|u * w + u' * w'|`` over any two int8 weights ``w, w'`` of one output column of an integer MatMul
    of the ONNX graph ``path`` and any uint8 activations ``u, u'``: what vpmaddubsw (AVX2 / AVX-512 without VNNI) must
    hold in int16. At most :data:`INT16_MAX`, no activation can saturate it, on any CPU. 0 if the graph has no int8
    weights."""
    onnx = require_onnx()
    from onnx import numpy_helper

    model = onnx.load(str(path))
    inits = {i.name: i for i in model.graph.initializer}
    bound = 0
    for n in model.graph.node:
        if n.op_type not in ("MatMulInteger", "DynamicQuantizeMatMul") or n.input[1] not in inits:
            continue
        w = numpy_helper.to_array(inits[n.input[1]])
        if w.dtype != np.int8:
            continue
        w = w.reshape(-1, w.shape[-1]).astype(np.int64)  # (K, N): the products of one output column are summed
        if w.shape[0] < 2:
            w = np.concatenate([w, np.zeros_like(w)])
        top2 = lambda a: np.sort(a, axis=0)[-2:].sum(0).max()  # noqa: E731  (largest pair of one column)
        bound = max(bound, 255 * int(max(top2(np.maximum(w, 0)), top2(np.maximum(-w, 0)))))
    return bound


def quantize_step(src: str | Path, dst: str | Path) -> None:
    """The float32 step graph ``src`` with 7-bit int8 weights (per output channel, |w| <= :data:`INT8_WEIGHT_MAX`) and
    per-frame uint8 activations (onnxruntime ``quantize_dynamic``), except the layers of :data:`INT8_KEEP_FLOAT`,
    written to ``dst``. Its u8 x s8 pair sums fit in int16 (:func:`u8s8_pair_sum_bound`), so it computes the same on
    every x86-64 CPU."""
    import logging
    import tempfile

    onnx = require_onnx()
    from onnxruntime.quantization import QuantType, quantize_dynamic

    model = _gemm_to_matmul(onnx.load(str(src)))
    # the layers: MatMuls of a module's constant weight, named by its path ("/decoder_style/proj/Gemm_matmul",
    # "/lstm/MatMul"). The graph's other MatMuls (attention, expert mixing, the constant phase and world-pose maps at
    # the top level: "/MatMul_4", the legs' solve's quaternion maps: "/legs/MatMul") stay float.
    inits = {i.name for i in model.graph.initializer}
    layers = [n.name for n in model.graph.node if n.op_type == "MatMul" and n.input[1] in inits
              and n.name.count("/") >= 2 and not n.name.startswith("/legs/")]
    keep = [n for n in layers if any(f"/{m}/" in n or f"/{m.replace('.', '/')}/" in n for m in INT8_KEEP_FLOAT)]
    if len(keep) != len(INT8_KEEP_FLOAT):
        raise RsmtError(f"int8 export: expected one layer each for {', '.join(INT8_KEEP_FLOAT)}, found {keep}")
    with tempfile.TemporaryDirectory() as d:
        mm = Path(d) / "step.matmul.onnx"
        onnx.save(model, str(mm))
        level = logging.getLogger().level
        logging.getLogger().setLevel(logging.ERROR)  # the quantizer logs every node it skips
        try:
            quantize_dynamic(str(mm), str(dst), weight_type=QuantType.QInt8, per_channel=True, reduce_range=True,
                             op_types_to_quantize=["MatMul"],
                             nodes_to_quantize=[n for n in layers if n not in keep])
        finally:
            logging.getLogger().setLevel(level)
    bound = u8s8_pair_sum_bound(dst)
    if not 0 < bound <= INT16_MAX:
        raise RsmtError(f"int8 export: the u8 x s8 pair sums of {dst} reach {bound} (int16 holds {INT16_MAX}): they "
                        f"would saturate on CPUs without VNNI")


# --- the game loop in Python -----------------------------------------------------------------------------------------

class OnnxRunner(FoldedRunner):
    """The exported graphs in onnxruntime, driven like :class:`rsmt.inference.transition.Transition` (the
    :class:`rsmt.data.runner.Runner` contract): ``start(...)`` once per transition (the same arguments, numpy
    arrays), ``step()`` per frame for the whole batch, world poses out.

    Per frame it runs the step graph once through an I/O binding set up in ``start``: the state lives in two
    preallocated buffer sets that frames read and write in turn, so a frame allocates nothing and copies only the world
    pose into the transition's history (:attr:`positions`, :attr:`rotations`, :attr:`attention`). ``int8=True`` runs
    the quantized step graph (exported with ``int8=True``). Like the exported step, it generates without target noise
    and without ``height_pull``. The state's inputs are the sidecar's ``feedback`` names; the recurrent ones
    (``recurrent_state``) start at zeros.
    """

    def __init__(self, path: str | Path, threads: int | None = None, int8: bool = False):
        import onnxruntime as ort

        path = Path(path)
        self.sidecar = sc = json.loads(path.with_suffix(".json").read_text())
        if int8 and not sc.get("step_int8"):
            raise RsmtError(f"{path}: exported without the int8 step graph (export it with int8=True)")
        if "pose" not in sc.get("step_inputs", []):
            raise RsmtError(f"{path}: exported by an older rsmt (a separate world graph); export it again")
        self.threads = threads or os.cpu_count() or 1

        def session(name):
            opts = ort.SessionOptions()
            opts.intra_op_num_threads, opts.inter_op_num_threads = self.threads, 1
            opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
            return ort.InferenceSession(str(path.parent / name), opts, providers=["CPUExecutionProvider"])

        self._ort = ort
        self.prepare_session = session(sc["prepare"])
        self.step_session = session(sc["step_int8"] if int8 else sc["step"])
        from rsmt.motion.skeleton import Skeleton
        from rsmt.motion.spec import SkeletonSpec

        skeleton = Skeleton.from_json(sc["skeleton"])
        super().__init__(SkeletonSpec.from_json(sc["spec"]).bind(skeleton), skeleton.num_joints, sc["phase_scale"])
        self.skeleton = skeleton
        self.fps = sc["fps"]
        # an older export has no null style and no style_strength input
        self.null_style = bool(sc.get("null_style")) and STYLE_STRENGTH in sc["prepare_inputs"]
        self.style_strength = sc.get("style_strength_default") if self.null_style else None
        self.phase_dim = sc["shapes_without_batch"]["phase"][-1]
        self.state_names = list(sc["feedback"].values())  # pose, phase, then the recurrent core's
        self._recurrent = self.state_names[len(STEP_STATE):]
        self._consts: dict = {}
        self._state: list = []
        self._bind: list = []
        self._tta = np.zeros(0, np.int64)
        self._world = self._attention = None

    def _transition(self, x: TransitionInputs, frames: int, style_strength=None):
        sc = self.sidecar
        feeds = dict(zip(PREPARE_IN, x.prepare))
        if self.null_style:
            B = x.pose.shape[0]
            feeds[STYLE_STRENGTH] = np.ones(B, np.float32) if style_strength is None else style_strength
        prep = self.prepare_session.run(None, feeds)
        self._consts = dict(zip(sc["prepare_outputs"], prep))
        self._consts.update(zip(["window_to_world", "window_quat", "window_origin"], x.window))
        B, shapes = x.pose.shape[0], sc["shapes_without_batch"]
        return [np.zeros((B, *shapes[n]), np.float32) for n in self._recurrent]

    def _warm_up(self, x: TransitionInputs, k: int, tta: int, state):
        feeds = {**self._consts, "pose": x.pose[:, k], "phase": x.phase[:, k], **dict(zip(self._recurrent, state)),
                 "tta": np.full(x.pose.shape[0], tta, np.int64)}
        return self.step_session.run([f"next_{n}" for n in self._recurrent], feeds)

    def _ready(self, x: TransitionInputs, k: int, state, frames: int) -> None:
        consts, names = self._consts, self.state_names
        first = dict(zip(names, [x.pose[:, k].copy(), x.phase[:, k].copy(), *state]))
        # two state buffer sets: frame i reads set i % 2 and writes the other
        self._state = [{n: v.copy() for n, v in first.items()}, {n: np.empty_like(v) for n, v in first.items()}]
        B, J = x.pose.shape[0], self.num_joints
        self._tta = np.zeros(B, np.int64)
        self._world = (np.zeros((B, J, 3), np.float32), np.zeros((B, J, 4), np.float32))
        T = consts["s_keys"].shape[-1] if "s_keys" in consts else 0
        self._attention = np.zeros((B, 1, T), np.float32) if "attention" in self.sidecar["step_outputs"] else None
        ov = self._ort.OrtValue.ortvalue_from_numpy
        self._bind = []
        for s in (0, 1):
            src, dst = self._state[s], self._state[1 - s]
            b = self.step_session.io_binding()
            for name, arr in consts.items():
                b.bind_ortvalue_input(name, ov(arr))
            for name in names:
                b.bind_ortvalue_input(name, ov(src[name]))
                b.bind_ortvalue_output("next_" + name, ov(dst[name]))
            b.bind_ortvalue_input("tta", ov(self._tta))
            b.bind_ortvalue_output("positions", ov(self._world[0]))
            b.bind_ortvalue_output("rotations", ov(self._world[1]))
            if self._attention is not None:
                b.bind_ortvalue_output("attention", ov(self._attention))
            self._bind.append(b)
        self.positions = np.zeros((frames, B, J, 3), np.float32)  # world
        self.rotations = np.zeros((frames, B, J, 4), np.float32)
        self.attention = np.zeros((frames, B, T), np.float32) if self._attention is not None else None

    def _advance(self, i: int):
        """The next frame of every transition in the batch: a ``Pose`` of numpy arrays (B, J, 3) and (B, J, 4),
        world (views of :attr:`positions` / :attr:`rotations`)."""
        self._tta[:] = self.frames - 1 - i
        self.step_session.run_with_iobinding(self._bind[i & 1])
        self.positions[i], self.rotations[i] = self._world
        if self.attention is not None:
            self.attention[i] = self._attention[:, 0]
        return Pose(self.positions[i], self.rotations[i])


def export_checkpoint(checkpoint: str | None, out: str, int8: bool = False, character: str | None = None,
                      given: dict | None = None) -> str:
    """``rsmt export-onnx``: the graphs of a sampler checkpoint (default: the bundled one); with ``character`` (a
    BVH clip of any humanoid skeleton, ``given``: its joint roles by hand) also the character's retargeting for
    :mod:`rsmt.runtime` (checked before anything is written)."""
    from rsmt.inference.transition import Transition

    if Path(out).suffix != ".onnx":
        raise RsmtError(f"{out}: the output must end in .onnx")
    e = Transition(checkpoint)
    entry = character_entry(character, e.skeleton, e.spec.spec, given) if character else None
    s = export(e.model, out, e.config, int8=int8, phase_model=e.phase_model, character=entry)
    extra = f", {Path(out).with_suffix('.int8.onnx')} (per-frame step, int8)" if int8 else ""
    if entry:
        extra += (f", {Path(out).with_suffix('.character.json')} (the {len(entry['joints'])}-joint character "
                  f"{entry['file']}, {entry['units']}, retargeted in rsmt.runtime)")
    return f"wrote {out} (per-frame step), {Path(out).with_suffix('.prepare.onnx')} (once per transition)" \
           f"{extra}, {Path(out).with_suffix('.phase.onnx')} (the phase model, for rsmt.runtime) and " \
           f"{Path(out).with_suffix('.json')}; inputs: {', '.join(s['step_inputs'])}"
