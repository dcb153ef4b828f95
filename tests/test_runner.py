"""The three ways of running the per-frame engine (the sampler in PyTorch, the folded step in PyTorch, the exported
graphs in onnxruntime) keep one contract: ``start / step / done``, clean before ``start``, one-line errors, and the
same world poses for the same inputs."""

import numpy as np
import pytest

from rsmt.data.runner import Runner
from rsmt.errors import DataError

from test_onnx import _rollout, _transitions


@pytest.fixture(scope="module")
def runners(engine, tmp_path_factory):
    from rsmt.export.onnx import OnnxRunner, export
    from rsmt.export.runners import FusedRunner
    from rsmt.inference.transition import Transition

    out = tmp_path_factory.mktemp("runner") / "m.onnx"
    export(engine.model, out, engine.config)
    from rsmt.runtime.graphs import GraphRunner

    e = Transition(engine.folder)
    return {"engine": e, "folded": FusedRunner(engine.model, engine.config), "onnx": OnnxRunner(out, threads=1),
            "graphs": GraphRunner(out, e.spec, threads=1)}


@pytest.mark.parametrize("which", ["engine", "folded", "onnx"])
def test_every_runner_keeps_the_contract(which, runners, engine):
    runner = runners[which]
    assert isinstance(runner, Runner)
    assert runner.done is True  # nothing to step before start()
    with pytest.raises(DataError, match=r"call start\(\) first"):
        runner.step()
    args = _transitions(engine, 2)
    with pytest.raises(DataError, match="context positions must be"):  # the shared checks, before any work
        runner.start(args[0][:, 1:], *args[1:5], 5, args[5])
    with pytest.raises(DataError, match="transition length"):
        runner.start(*args[:5], 0, args[5])
    with pytest.raises(DataError, match="have batch 1"):
        runner.start(*args[:2], args[2][:1], *args[3:5], 5, args[5])
    assert runner.done and runner.frames == 0  # a failed start leaves nothing to step
    runner.start(*args[:5], 3, args[5])
    runner.step()
    with pytest.raises(DataError, match="transition length"):
        runner.start(*args[:5], 1001, args[5])
    assert runner.done  # not even the transition before it
    runner.start(*args[:5], 3, args[5])
    assert not runner.done and runner.i == 0
    for _ in range(3):
        pose = runner.step()
        assert tuple(pose.positions.shape) == (2, engine.skeleton.num_joints, 3)
    assert runner.done
    with pytest.raises(DataError, match="complete"):
        runner.step()


def _spoil(args, k: int, how: str):
    """The start() arguments with argument ``k`` (0 context positions .. 4 target rotations, 5 the style clip)
    spoiled: a NaN, an infinity, a huge value, a quaternion scaled, the wrong dtype or shape."""
    args = [np.array(a, dtype=np.float64) for a in args]
    a = args[k]
    if how == "nan":
        a[1, 1, 0] = np.nan  # the second transition: every transition checked
    elif how == "inf":
        a[0, -1, -1] = -np.inf
    elif how == "huge":
        a[0, 0, 0] = 1e30
    elif how == "scaled":
        a[1, 0, 2] *= 1.1
    elif how == "zero":
        a[0, 1, 0] = 0.0
    elif how == "strings":
        a = a.astype(str)
    elif how == "complex":
        a = a.astype(np.complex128)
    elif how == "objects":
        a = a.astype(object)
    elif how == "ragged":
        a = [a[0], a[1][:-1]]
    elif how == "short":
        a = a[:, :-1]
    elif how == "wide":
        a = np.concatenate([a, a[..., :1]], -1)
    elif how == "empty":
        a = a[:0]
    args[k] = a
    return args


NAMES = ["context positions", "context rotations", "context phase", "target positions", "target rotations",
         "style clip"]
BAD = [(k, how, words) for k in range(6) for how, words in [
    ("nan", "NaN or infinite values (first at [1, 1, 0"), ("inf", "NaN or infinite values"),
    ("huge", "values must be within 1e+06"), ("strings", "must be real numbers"), ("complex", "must be real numbers"),
    ("objects", "must be real numbers"), ("ragged", "must be an array of numbers"), ("short", "must be (batch, "),
    ("wide", "must be (batch, ")]] + [
    (k, how, "must be unit quaternions") for k in (1, 4) for how in ("scaled", "zero")] + [(0, "empty", "batch 0")]


@pytest.mark.parametrize("which", ["engine", "folded", "onnx", "graphs"])
def test_every_runner_refuses_bad_arrays_naming_the_argument(which, runners, engine):
    """Every bad input through every runner (the torch-free runtime's GraphRunner too): a one-line DataError naming
    the argument (one check, Runner.start's), no pose (a NaN pose never comes out), and the runner still runs a good
    transition after."""
    runner = runners[which]
    args = _transitions(engine, 2)
    for k, how, words in BAD:
        with pytest.raises(DataError) as e:
            runner.start(*_spoil(args, k, how)[:5], 3, _spoil(args, k, how)[5])
        msg = str(e.value)
        assert f"the {NAMES[k]} " in msg and words in msg and "\n" not in msg, (k, how, msg)
        assert runner.done and runner.frames == 0
    with pytest.raises(DataError, match="transition length"):
        runner.start(*args[:5], True, args[5])
    runner.start(*args[:5], 3, args[5])
    out = [np.asarray(runner.step().positions) for _ in range(3)]
    assert np.isfinite(out).all()


def test_every_runner_gives_the_same_world_poses(runners, engine):
    args = _transitions(engine, 2)
    ref_p, ref_q = _rollout(runners["engine"], args, 12)
    for which in ("folded", "onnx"):
        p, q = _rollout(runners[which], args, 12)
        assert np.abs(p - ref_p).max() < 1e-3 and np.abs(q - ref_q).max() < 1e-4, which  # cm; quaternions


def test_the_engine_reports_no_transition_before_start(engine):
    from rsmt.inference.transition import Transition

    fresh = Transition(engine.folder)
    assert fresh.done and fresh.attention is None and fresh.prep is None  # every attribute exists from __init__
    with pytest.raises(DataError, match=r"call start\(\) first"):
        fresh.generated()


def test_the_recurrent_state_is_one_object_through_step(engine):
    """initial_state returns the core's state and step takes and returns one of the same kind."""
    import torch

    from rsmt.export.fused import fused
    from rsmt.models.cores import CORES, LSTMState

    m = engine.model
    state = m.initial_state(2)
    assert isinstance(state, LSTMState) and "core" not in engine.config["model"]  # the default core: the LSTM
    args = _transitions(engine, 2)
    engine.start(*args[:5], 2, args[5])
    pos, vel, rot6d, phase, recurrent = engine.state
    assert isinstance(recurrent, LSTMState)
    with torch.no_grad():
        o = m.step(engine.prep, pos, vel, rot6d, phase, recurrent, engine.tta[0])
    assert isinstance(o.state, LSTMState)
    step = fused(m, engine.config)[1]
    assert step.state_names[2:] == CORES["lstm"].state_names == ("h", "c")  # the exported graph names its fields


def test_another_recurrent_core_runs_in_the_engine_unchanged(engine):
    """The runners carry the recurrent state without looking inside it: a core with a one-field state that is not in
    the registry (an Elman RNN) runs in the engine as it is; the folded export asks for its folded form."""
    import copy
    from typing import NamedTuple

    import torch

    from rsmt.errors import RsmtError
    from rsmt.export.runners import FusedRunner
    from rsmt.inference.transition import Transition

    class RNNState(NamedTuple):
        h: torch.Tensor

    class RNNCore(torch.nn.RNNCell):
        State = RNNState

        def initial_state(self, batch, device=None):
            return RNNState(torch.zeros(batch, self.hidden_size, device=device))

        def forward(self, x, state):
            h = super().forward(x, state.h)
            return h, RNNState(h)

    runner = Transition(engine.folder)
    runner.model = copy.deepcopy(runner.model)
    old = runner.model.lstm
    runner.model.lstm = RNNCore(old.input_size, old.hidden_size).eval()
    args = _transitions(engine, 2)
    poses = _rollout(runner, args, 4)[0]
    assert poses.shape == (4, 2, engine.skeleton.num_joints, 3) and np.isfinite(poses).all()
    assert isinstance(runner.state[-1], RNNState)
    with pytest.raises(RsmtError, match="no folded form of the recurrent core RNNCore: not a core of "
                                        r"rsmt.models.cores \(known: lstm, gru\)"):
        FusedRunner(runner.model, engine.config)


def _strength_rollout(runner, args, frames, strength):
    runner.start(*args[:5], frames, args[5], style_strength=strength)
    poses = [runner.step() for _ in range(frames)]
    return (np.stack([np.asarray(p.positions) for p in poses]), np.stack([np.asarray(p.rotations) for p in poses]))


def test_every_runner_takes_the_style_strength_of_a_sampler_with_a_null_style(dropout_engine, tmp_path):
    """Strength 0, 1 and 2 (and one per transition) give the engine's world poses in the folded step and in the
    exported graphs (the prepare graph's style_strength input, (B,))."""
    import onnxruntime as ort

    from rsmt.export.onnx import PREPARE_IN, OnnxRunner, export
    from rsmt.export.runners import FusedRunner

    e = dropout_engine
    sidecar = export(e.model, tmp_path / "m.onnx", e.config)
    assert sidecar["null_style"] is True and sidecar["style_strength_default"] == 1.0
    assert sidecar["prepare_inputs"] == PREPARE_IN + ["style_strength"]
    others = {"folded": FusedRunner(e.model, e.config), "onnx": OnnxRunner(tmp_path / "m.onnx", threads=1)}
    assert all(r.null_style for r in (e, *others.values()))
    args = _transitions(e, 2)
    refs = {}
    for w in (0.0, 1.0, 2.0, [0.0, 2.0]):
        ref_p, ref_q = refs[str(w)] = _strength_rollout(e, args, 12, w)
        for which, runner in others.items():
            p, q = _strength_rollout(runner, args, 12, w)
            assert np.abs(p - ref_p).max() < 1e-3 and np.abs(q - ref_q).max() < 1e-4, (which, w)
    assert np.array_equal(refs["1.0"][0], _rollout(e, args, 12)[0])  # 1: as trained, exactly
    assert np.abs(refs["0.0"][0] - refs["2.0"][0]).max() > 1e-2  # the strength moves the joints
    mixed = refs[str([0.0, 2.0])][0]
    assert np.abs(mixed[:, 0] - refs["0.0"][0][:, 0]).max() < 1e-3  # one strength per transition
    assert np.abs(mixed[:, 1] - refs["2.0"][0][:, 1]).max() < 1e-3
    session = ort.InferenceSession(str(tmp_path / "m.prepare.onnx"))
    assert [i.name for i in session.get_inputs()] == sidecar["prepare_inputs"]
    assert session.get_inputs()[-1].shape == ["batch"]


def test_a_sampler_without_null_style_takes_strength_1_only_in_every_runner(runners, engine, tmp_path):
    from rsmt.export.onnx import export

    assert export(engine.model, tmp_path / "m.onnx", engine.config)["null_style"] is False
    args = _transitions(engine, 2)
    for which, runner in runners.items():
        assert not runner.null_style, which
        for bad, words in ((2.0, "trained without style dropout"), (float("nan"), "finite number >= 0"),
                           ([1.0, 1.0, 1.0], "one per transition"), ("strong", "finite number")):
            with pytest.raises(DataError, match=words) as err:
                runner.start(*args[:5], 3, args[5], style_strength=bad)
            assert "\n" not in str(err.value) and runner.done, which
        p = _strength_rollout(runner, args, 3, 1.0)[0]
        assert np.array_equal(p, _rollout(runner, args, 3)[0]), which  # 1: exactly as without
