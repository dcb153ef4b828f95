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


def _transitions(engine, batch):
    """World inputs of ``batch`` transitions from a committed clip, with its phase labels."""
    from rsmt.motion.bvh import read_bvh

    from conftest import DATA

    clip = read_bvh(DATA / "bandai" / "dataset-2_walk_normal_001.bvh").to_motion(root="Hips").resample(30)
    g_rot, g_pos = clip.fk()
    phase = engine.phase_of(clip)
    s = [10 + 7 * k for k in range(batch)]
    pick = lambda a, lo, hi: np.stack([a[k + lo:k + hi] for k in s])  # noqa: E731
    style = engine.style_features(clip)
    return (pick(g_pos, 0, 10), pick(g_rot, 0, 10), pick(phase, 0, 10), pick(g_pos, 48, 50), pick(g_rot, 48, 50),
            np.repeat(style[None], batch, 0))


def _rollout(runner, args, frames):
    runner.start(*args[:5], frames, args[5])
    poses = [runner.step() for _ in range(frames)]
    return (np.stack([np.asarray(p.positions) for p in poses]), np.stack([np.asarray(p.rotations) for p in poses]))


def test_onnx_runner_matches_the_engine_in_world_coordinates(engine, tmp_path):
    """The game loop over the exported prepare, step and world graphs gives the engine's world poses."""
    import pytest

    from rsmt.errors import DataError
    from rsmt.export.onnx import OnnxRunner

    export(engine.model, tmp_path / "m.onnx", engine.config)
    runner = OnnxRunner(tmp_path / "m.onnx", threads=1)
    args = _transitions(engine, 3)
    ref_p, ref_q = _rollout(engine, args, 30)
    p, q = _rollout(runner, args, 30)
    assert np.abs(p - ref_p.astype(np.float32)).max() < 1e-3  # cm, world
    assert np.abs(q - ref_q).max() < 1e-4
    assert np.allclose(runner.positions, p) and runner.attention.shape == (30, 3, engine.attention.shape[-1])
    with pytest.raises(DataError, match="complete"):
        runner.step()
    single = _rollout(runner, [x[1:2] for x in args], 30)[0]  # a batch of 3 = 3 single runs
    assert np.abs(single[:, 0] - p[:, 1]).max() < 1e-3


def test_int8_step_graph_stays_within_a_centimetre_and_a_half(tmp_path):
    """The int8 step graph of the bundled sampler moves joints by < 0.2 cm on average and no joint by 1.5 cm or more
    over 40-frame transitions (measured: 0.05–0.08 cm on average, at most 0.3–0.9 cm, depending on the clip)."""
    import pytest

    from rsmt.export.onnx import OnnxRunner
    from rsmt.inference.transition import Transition, bundled_sampler_dir

    if not (bundled_sampler_dir() / "model.safetensors").exists():
        pytest.skip("no bundled sampler checkpoint")
    engine = Transition()
    export(engine.model, tmp_path / "m.onnx", engine.config, int8=True)
    args = _transitions(engine, 4)
    ref = _rollout(engine, args, 40)[0]
    err = np.linalg.norm(_rollout(OnnxRunner(tmp_path / "m.onnx", threads=1, int8=True), args, 40)[0] - ref, axis=-1)
    assert 1e-3 < err.max() < 1.5 and err.mean() < 0.2, (err.max(), err.mean())  # quantized, and close
    with pytest.raises(Exception, match="int8"):
        export(engine.model, tmp_path / "f.onnx", engine.config)
        OnnxRunner(tmp_path / "f.onnx", int8=True)
