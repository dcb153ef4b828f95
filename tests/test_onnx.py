"""The exported ONNX graphs run in onnxruntime and match PyTorch over 40 autoregressive frames."""

import numpy as np
import torch

from rsmt.export.onnx import PrepareGraph, StepGraph, example_inputs, export

STATE = ["pos", "vel", "rot6d", "phase", "h", "c"]


def test_onnx_step_matches_pytorch_over_40_frames(engine, tmp_path):
    import onnxruntime as ort

    sidecar = export(engine.model, tmp_path / "m.onnx", engine.config)
    prep = ort.InferenceSession(str(tmp_path / "m.prepare.onnx"))
    step = ort.InferenceSession(str(tmp_path / "m.onnx"))
    prep_in, state, (h, c) = example_inputs(engine.model, 3)
    onnx_prep = dict(zip(sidecar["prepare_outputs"],
                         prep.run(None, {n: t.numpy() for n, t in zip(sidecar["prepare_inputs"], prep_in)})))
    with torch.no_grad():
        torch_prep = PrepareGraph(engine.model)(*prep_in)
    for name, t in zip(sidecar["prepare_outputs"], torch_prep):
        assert np.abs(t.numpy() - onnx_prep[name]).max() < 1e-4
    graph = StepGraph(engine.model)
    ts = dict(zip(STATE, [*state, h, c]))
    os_ = {k: v.numpy() for k, v in ts.items()}
    worst = 0.0
    for i in range(40):
        tta = torch.full((3,), 39 - i, dtype=torch.long)
        with torch.no_grad():
            out = graph(*torch_prep[:5], prep_in[1], prep_in[3], *[ts[k] for k in STATE], tta, *torch_prep[5:])
        ts = dict(zip(STATE, out[:6]))
        feeds = {**{n: onnx_prep[n] for n in sidecar["prepare_outputs"]}, "target_pos": prep_in[1].numpy(),
                 "target_rot6d": prep_in[3].numpy(), **os_, "tta": tta.numpy()}
        res = step.run(None, feeds)
        os_ = dict(zip(STATE, res[:6]))
        worst = max(worst, max(float(np.abs(ts[k].numpy() - os_[k]).max()) for k in STATE))
    assert worst < 1e-4
    assert sidecar["feedback"]["next_h"] == "h" and (tmp_path / "m.json").exists()
