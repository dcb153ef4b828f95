"""``rsmt export-onnx``: the sampler as two ONNX graphs for a game engine.

- ``prepare``: once per transition — style clip (B, 120, 12J) and target pose (window frame) in; the FiLM vectors,
  attention keys/values of both style embeddings and the target code out.
- ``step``: once per frame — those tensors plus the state (pose, phase, LSTM h and c) and the frames remaining
  (``tta``, int64) in; the next state (and the attention weights) out. Feed the outputs back as the next inputs.

Everything is in the transition's window frame (see ``docs`` in the README: facing +Z at the last context frame,
origin under its root); the caller rotates/translates to world. A JSON sidecar lists the inputs and outputs with their
shapes, the skeleton, and the normalisation-free conventions needed to build the inputs.
"""

from __future__ import annotations

from pathlib import Path

import torch
from torch import nn

from rsmt.errors import RsmtError
from rsmt.io import atomic_path, atomic_write_json
from rsmt.models.sampler import Prepared, StyleContext, StyleSampler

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


PREPARE_OUT = ["s_gamma", "s_beta", "d_gamma", "d_beta", "target_code"]
ATTN = ["s_keys", "s_values", "d_keys", "d_values"]
STEP_IN = ["s_gamma", "s_beta", "d_gamma", "d_beta", "target_code", "target_pos", "target_rot6d", "pos", "vel",
           "rot6d", "phase", "h", "c", "tta"]
STEP_OUT = ["next_pos", "next_vel", "next_rot6d", "next_phase", "next_h", "next_c"]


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


def export(sampler: StyleSampler, out: str | Path, config: dict) -> dict:
    """Write ``out`` (the step graph), ``out``.prepare.onnx and ``out``.json; returns the sidecar."""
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
    prep_path = out.with_suffix(".prepare.onnx")
    with atomic_path(prep_path) as tmp:
        torch.onnx.export(PrepareGraph(sampler), prep_in, str(tmp), input_names=["style_clip", "target_pos",
                          "target_vel", "target_rot6d"], output_names=prep_out_names,
                          dynamic_axes={n: {0: "batch"} for n in ["style_clip", "target_pos", "target_vel",
                                                                  "target_rot6d"] + prep_out_names},
                          opset_version=17, dynamo=False)
    with atomic_path(out) as tmp:
        torch.onnx.export(StepGraph(sampler), step_inputs, str(tmp), input_names=step_in_names,
                          output_names=step_out_names, dynamic_axes=dyn, opset_version=17, dynamo=False)
    shapes = {n: list(t.shape[1:]) for n, t in zip(step_in_names, step_inputs)}
    sidecar = {"step": out.name, "prepare": prep_path.name, "step_inputs": step_in_names, "step_outputs": step_out_names,
               "prepare_inputs": ["style_clip", "target_pos", "target_vel", "target_rot6d"],
               "prepare_outputs": prep_out_names, "shapes_without_batch": shapes,
               "feedback": {"next_pos": "pos", "next_vel": "vel", "next_rot6d": "rot6d", "next_phase": "phase",
                            "next_h": "h", "next_c": "c"},
               "fps": sampler.cfg.fps, "skeleton": config.get("skeleton"), "spec": config.get("spec"),
               "position_joints_first": "pos/vel rows follow spec position joints; rot6d rows all joints"}
    atomic_write_json(out.with_suffix(".json"), sidecar)
    return sidecar


def export_checkpoint(checkpoint: str | None, out: str) -> str:
    from rsmt.inference.transition import Transition

    e = Transition(checkpoint)
    s = export(e.model, out, e.config)
    return f"wrote {out} (per-frame step), {Path(out).with_suffix('.prepare.onnx')} (once per transition) and " \
           f"{Path(out).with_suffix('.json')}; inputs: {', '.join(s['step_inputs'])}"
