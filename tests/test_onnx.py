"""The exported ONNX graphs run in onnxruntime and match PyTorch over 40 autoregressive frames; the folded step they
are exported from computes the sampler's step and world pose."""

import copy

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from rsmt.export.fused import fused, pose_vector, window_inputs
from rsmt.export.onnx import example_inputs, export


def _frame(batch):
    theta = np.linspace(-2.0, 2.5, batch)
    origin = np.stack([np.linspace(-50, 80, batch), np.zeros(batch), np.linspace(30, -10, batch)], 1)
    return theta, origin


def test_onnx_graphs_match_the_folded_step_in_pytorch_over_40_frames(engine, tmp_path):
    import onnxruntime as ort

    sidecar = export(engine.model, tmp_path / "m.onnx", engine.config)
    prepare, step = fused(engine.model, engine.config)
    STATE = list(step.state_names)  # pose, phase, the LSTM's h, c
    prep_sess = ort.InferenceSession(str(tmp_path / "m.prepare.onnx"))
    step_sess = ort.InferenceSession(str(tmp_path / "m.onnx"))
    prep_in, (pos, vel, rot6d, phase), recurrent = example_inputs(engine.model, 3)
    onnx_consts = prep_sess.run(None, {n: t.numpy() for n, t in zip(sidecar["prepare_inputs"], prep_in)})
    with torch.no_grad():
        consts = prepare(*prep_in)
    assert [tuple(t.shape) for t in consts] == [x.shape for x in onnx_consts]
    for t, x in zip(consts, onnx_consts):
        assert np.abs(t.numpy() - x).max() < 1e-4
    frame = window_inputs(*_frame(3))
    ts = [pose_vector(pos, vel, rot6d), phase / torch.tensor(step.phase_scale), *recurrent]
    xs = [t.numpy() for t in ts]
    worst = pose = 0.0
    for i in range(40):
        tta = torch.full((3,), 39 - i, dtype=torch.long)
        with torch.no_grad():
            out = step(*ts, tta, *map(torch.from_numpy, frame), *consts)
        ts = list(out[:len(STATE)])
        feeds = {**dict(zip(sidecar["prepare_outputs"], onnx_consts)), **dict(zip(STATE, xs)), "tta": tta.numpy(),
                 **dict(zip(["window_to_world", "window_quat", "window_origin"], frame))}
        res = step_sess.run(None, feeds)
        xs = res[:len(STATE)]
        worst = max(worst, max(float(np.abs(t.numpy() - x).max()) for t, x in zip(out[:len(STATE)], res)))
        pose = max(pose, max(float(np.abs(t.numpy() - x).max()) for t, x in zip(out[len(STATE):], res[len(STATE):])))
    # the state to float rounding; the world pose through the legs' two-bone IK (design §3.3), which near full
    # extension turns the rounding of an ankle into up to several times that of its knee
    assert worst < 1e-4 and pose < 1e-3, (worst, pose)
    assert sidecar["feedback"]["next_h"] == "h" and (tmp_path / "m.json").exists()
    assert STATE == ["pose", "phase", "h", "c"] and sidecar["recurrent_state"]["core"] == "lstm"
    assert [n for n in sidecar["step_outputs"] if n.startswith("next_")] == [f"next_{n}" for n in STATE]


def degrees_between(a: torch.Tensor, b: torch.Tensor) -> float:
    """The largest rotation angle (degrees) between the unit quaternions ``a`` and ``b``, from their chord (exact near
    zero, where acos of the dot product is float rounding)."""
    a = F.normalize(a.double(), dim=-1)
    b = F.normalize(b.double(), dim=-1)
    chord = torch.minimum((a - b).norm(dim=-1), (a + b).norm(dim=-1)).clamp(max=2)
    return float(torch.rad2deg(4 * torch.asin(chord / 2)).max())


# What a user could see, over a whole 40-frame transition against the float64 model: world positions in cm, joint
# rotations in degrees. Measured on AMD EPYC with AVX2 and no AVX-512 (2 cores), for the folded step and the eager
# float32 step alike, under ATEN_CPU_CAPABILITY=avx2 and =default (PyTorch's vectorised and scalar kernels): at most
# 0.0155 cm and 0.065 degrees (the bundled models and both ablations; the untrained one 4e-4 cm, 1e-3 degrees).
# On AMD EPYC with AVX-512 (VNNI, BF16) the state drifted about 3x the AVX2 kernels' (0.0032 against 0.0012), so the
# bounds leave 6-8x: still far under the millimetre and the degree where a user starts to see a difference.
WORLD_CM, WORLD_DEG = 0.1, 0.5


@pytest.mark.parametrize("which", ["untrained", "gru", "bundled", "no-phase", "no-atn"])
def test_the_folded_step_is_the_samplers_step_and_world_pose(which, request):
    """Over 40 frames, the folded step (each frame from its own state, as an engine runs it) puts every joint within
    WORLD_CM centimetres and WORLD_DEG degrees of the float64 sampler's step + WorldPose (from the float64 state), as
    the eager float32 step does; and from its own state its attention weights are the float64 step's within 1e-3.
    For the test's untrained sampler (and its GRU-core twin), the bundled one and both bundled ablations (no phase;
    no attention)."""
    from rsmt.assets import bundled
    from rsmt.inference.transition import Transition

    if which in ("untrained", "gru"):
        engine = request.getfixturevalue("engine" if which == "untrained" else "gru_engine")
    else:
        folder = bundled("sampler" if which == "bundled" else f"sampler-{which}")
        if not (folder / "model.safetensors").exists():
            pytest.skip(f"no bundled {which} sampler")
        engine = Transition(folder)
    m = engine.model.eval()
    prepare, step = fused(m, engine.config)
    ref64 = copy.deepcopy(m).double()
    world = engine.world
    world64 = copy.deepcopy(world).double()
    prep_in, state, recurrent = example_inputs(m, 3)
    theta, origin = _frame(3)
    frame = [torch.from_numpy(x) for x in window_inputs(theta, origin)]
    yaw = world.frame(torch.tensor(theta, dtype=torch.float32), torch.tensor(origin, dtype=torch.float32))
    yaw64 = [y.double() for y in yaw]
    with torch.no_grad():
        p32, p64, consts = m.prepare(*prep_in), ref64.prepare(*[x.double() for x in prep_in]), prepare(*prep_in)
        s32 = [*state, recurrent]
        s64 = [*(x.double() for x in state), type(recurrent)(*(x.double() for x in recurrent))]
        scale = torch.tensor(step.phase_scale)
        sf = [pose_vector(*state[:3]), state[3] / scale, *recurrent]
        n = len(sf)
        P, J = state[0].shape[1], state[2].shape[1]

        def unfolded(sf):  # the folded state as the sampler's step takes it, in float64
            v = sf[0].double()
            return (v[:, :3 * P].reshape(-1, P, 3), v[:, 3 * P + 6 * J:].reshape(-1, P, 3),
                    v[:, 3 * P:3 * P + 6 * J].reshape(-1, J, 6), sf[1].double() * scale,
                    type(recurrent)(*(x.double() for x in sf[2:])))

        cm = deg = cm32 = deg32 = attention = 0.0
        for i in range(40):
            tta = torch.full((3,), 39 - i, dtype=torch.long)
            o32, o64 = m.step(p32, *s32, tta), ref64.step(p64, *s64, tta)
            s32 = [o32.pos, o32.vel, o32.rot6d, o32.phase, o32.state]
            s64 = [o64.pos, o64.vel, o64.rot6d, o64.phase, o64.state]
            same = ref64.step(p64, *unfolded(sf), tta)  # the float64 step from the folded step's own state
            out = step(*sf, tta, *frame, *consts)
            sf = list(out[:n])
            wp64, wq64 = world64(o64.pos, o64.rot6d, *yaw64)
            wp32, wq32 = world(o32.pos, o32.rot6d, *yaw)
            cm = max(cm, float((out[n].double() - wp64).abs().max()))
            deg = max(deg, degrees_between(out[n + 1], wq64))
            cm32 = max(cm32, float((wp32.double() - wp64).abs().max()))
            deg32 = max(deg32, degrees_between(wq32, wq64))
            if same.attention is not None:
                attention = max(attention, float((out[n + 2][:, 0].double() - same.attention).abs().max()))
    measured = dict(folded_cm=cm, folded_deg=deg, eager32_cm=cm32, eager32_deg=deg32, attention=attention)
    assert cm < WORLD_CM and deg < WORLD_DEG, measured
    assert cm32 < WORLD_CM and deg32 < WORLD_DEG, measured
    assert attention < 1e-3, measured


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
    """The game loop over the exported prepare and step graphs gives the engine's world poses."""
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


def test_fused_runner_in_pytorch_gives_the_engines_world_poses(engine):
    """The folded step without onnxruntime (FusedRunner, eager) gives the engine's world poses and attention."""
    from rsmt.export.fused import FusedRunner

    args = _transitions(engine, 3)
    ref_p, ref_q = _rollout(engine, args, 30)
    runner = FusedRunner(engine.model, engine.config)
    p, q = _rollout(runner, args, 30)
    assert np.abs(p - ref_p).max() < 1e-3 and np.abs(q - ref_q).max() < 1e-4
    assert (runner.attention.permute(1, 0, 2) - engine.attention).abs().max() < 1e-4


@pytest.mark.parametrize("which", ["no-phase", "no-atn"])
def test_onnx_runner_runs_the_bundled_ablations(which, tmp_path):
    """The export covers the ablations' graphs (no phase input or update; no attention output)."""
    from rsmt.assets import bundled
    from rsmt.export.onnx import OnnxRunner
    from rsmt.inference.transition import Transition

    if not (bundled(f"sampler-{which}") / "model.safetensors").exists():
        pytest.skip(f"no bundled {which} sampler")
    engine = Transition(bundled(f"sampler-{which}"))
    sidecar = export(engine.model, tmp_path / "m.onnx", engine.config)
    assert ("attention" in sidecar["step_outputs"]) == (which != "no-atn")
    args = _transitions(engine, 2)
    ref_p, ref_q = _rollout(engine, args, 20)
    p, q = _rollout(OnnxRunner(tmp_path / "m.onnx", threads=1), args, 20)
    assert np.abs(p - ref_p).max() < 1e-3 and np.abs(q - ref_q).max() < 1e-4


def test_int8_step_graph_stays_within_a_centimetre_and_a_half(tmp_path):
    """The int8 step graph of the bundled sampler moves joints by < 0.2 cm on average and no joint by 1.5 cm or more
    over 40-frame transitions (measured: 0.10 cm on average, at most 0.56 cm), on every x86-64 CPU: its 7-bit weights
    keep every u8 x s8 pair sum within int16, so CPUs without VNNI (vpmaddubsw, saturating) compute what VNNI CPUs do
    (checked on the graph's weights, whatever this CPU is)."""
    from rsmt.assets import bundled
    from rsmt.export.onnx import INT8_WEIGHT_MAX, INT16_MAX, OnnxRunner, cpu_flags, u8s8_pair_sum_bound
    from rsmt.inference.transition import Transition

    if not (bundled("sampler") / "model.safetensors").exists():
        pytest.skip("no bundled sampler checkpoint")
    engine = Transition()
    export(engine.model, tmp_path / "m.onnx", engine.config, int8=True)
    import onnx
    from onnx import numpy_helper

    graph = onnx.load(str(tmp_path / "m.int8.onnx")).graph
    inits = {i.name: numpy_helper.to_array(i) for i in graph.initializer}
    weights = [inits[n.input[1]] for n in graph.node if n.op_type == "MatMulInteger"]
    assert len(weights) >= 10 and all(w.dtype == np.int8 for w in weights), [w.dtype for w in weights]
    # no uint8 activation (0..255) times two weights of one column can pass int16: no CPU saturates
    assert max(int(np.abs(w.astype(np.int32)).max()) for w in weights) <= INT8_WEIGHT_MAX
    assert 2 * 255 * INT8_WEIGHT_MAX <= INT16_MAX and 0 < u8s8_pair_sum_bound(tmp_path / "m.int8.onnx") <= INT16_MAX
    args = _transitions(engine, 4)
    ref = _rollout(engine, args, 40)[0]
    err = np.linalg.norm(_rollout(OnnxRunner(tmp_path / "m.onnx", threads=1, int8=True), args, 40)[0] - ref, axis=-1)
    assert 1e-3 < err.max() < 1.5 and err.mean() < 0.2, (err.max(), err.mean(), "cpu flags:", cpu_flags())
    with pytest.raises(Exception, match="int8"):
        export(engine.model, tmp_path / "f.onnx", engine.config)
        OnnxRunner(tmp_path / "f.onnx", int8=True)


def test_export_command_writes_the_graphs_and_rejects_a_bad_path(engine, capsys, tmp_path):
    from rsmt.cli import main
    from rsmt.export.onnx import OnnxRunner

    out = tmp_path / "m.onnx"
    assert main(["export-onnx", "--checkpoint", str(engine.folder), "--out", str(out)]) == 0
    assert "m.prepare.onnx (once per transition)" in capsys.readouterr().out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.json", "m.onnx", "m.phase.onnx", "m.prepare.onnx"]
    args = _transitions(engine, 1)
    assert _rollout(OnnxRunner(out, threads=1), args, 5)[0].shape == (5, 1, engine.skeleton.num_joints, 3)
    assert main(["export-onnx", "--checkpoint", str(engine.folder), "--out", str(tmp_path / "m.txt")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("rsmt: error:") and "must end in .onnx" in err and "\n" not in err
    assert not (tmp_path / "m.txt").exists()
