"""The three ways of running the per-frame engine (the sampler in PyTorch, the folded step in PyTorch, the exported
graphs in onnxruntime) keep one contract: ``start / step / done``, clean before ``start``, one-line errors, and the
same world poses for the same inputs."""

import numpy as np
import pytest

from rsmt.errors import DataError
from rsmt.inference.runner import Runner

from test_onnx import _rollout, _transitions


@pytest.fixture(scope="module")
def runners(engine, tmp_path_factory):
    from rsmt.export.fused import FusedRunner
    from rsmt.export.onnx import OnnxRunner, export
    from rsmt.inference.transition import Transition

    out = tmp_path_factory.mktemp("runner") / "m.onnx"
    export(engine.model, out, engine.config)
    return {"engine": Transition(engine.folder), "folded": FusedRunner(engine.model, engine.config),
            "onnx": OnnxRunner(out, threads=1)}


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

    from rsmt.export.onnx import STATE
    from rsmt.models.recurrent import RecurrentState

    m = engine.model
    state = m.initial_state(2)
    assert isinstance(state, RecurrentState)
    args = _transitions(engine, 2)
    engine.start(*args[:5], 2, args[5])
    pos, vel, rot6d, phase, recurrent = engine.state
    assert isinstance(recurrent, RecurrentState)
    with torch.no_grad():
        o = m.step(engine.prep, pos, vel, rot6d, phase, recurrent, engine.tta[0])
    assert isinstance(o.state, RecurrentState)
    assert STATE[2:] == list(RecurrentState._fields)  # the exported graph names the state's fields


def test_another_recurrent_core_runs_in_the_engine_unchanged(engine):
    """The runners carry the recurrent state without looking inside it: a core with a one-field state (a GRU) runs in
    the engine as it is; the folded export asks for its folded form."""
    import copy
    from typing import NamedTuple

    import torch

    from rsmt.errors import RsmtError
    from rsmt.export.fused import FusedRunner
    from rsmt.inference.transition import Transition

    class GRUState(NamedTuple):
        h: torch.Tensor

    class GRUCore(torch.nn.GRUCell):
        State = GRUState

        def initial_state(self, batch, device=None):
            return GRUState(torch.zeros(batch, self.hidden_size, device=device))

        def forward(self, x, state):
            h = super().forward(x, state.h)
            return h, GRUState(h)

    runner = Transition(engine.folder)
    runner.model = copy.deepcopy(runner.model)
    old = runner.model.lstm
    runner.model.lstm = GRUCore(old.input_size, old.hidden_size).eval()
    args = _transitions(engine, 2)
    poses = _rollout(runner, args, 4)[0]
    assert poses.shape == (4, 2, engine.skeleton.num_joints, 3) and np.isfinite(poses).all()
    assert isinstance(runner.state[-1], GRUState)
    with pytest.raises(RsmtError, match="no folded form of the recurrent core GRUCore"):
        FusedRunner(runner.model, engine.config)
