"""The recurrent core is a config choice (``SamplerConfig.core``, ``rsmt train sampler --core``) through one registry
(rsmt.models.cores): a GRU sampler trains, saves, loads, exports, and runs the same transition in every runner; a
config without ``core`` is the LSTM sampler it always was."""

import json

import numpy as np
import pytest

from rsmt.assets import bundled
from rsmt.cli import main

from test_onnx import _rollout, _transitions


@pytest.fixture(scope="module")
def gru_run(phased_cache, tmp_path_factory):
    """A GRU sampler after 2 updates of ``rsmt train sampler --core gru`` (batch 4, on the bundled manifold), and its
    ONNX export."""
    from rsmt.export.onnx import export
    from rsmt.inference.transition import Transition

    out = tmp_path_factory.mktemp("gru") / "run"
    code = main(["train", "sampler", "--core", "gru", "--data", str(phased_cache), "--manifold",
                 str(bundled("manifold")), "--out", str(out), "--batch-size", "4", "--style-clips", "2",
                 "--max-steps", "2", "--checkpoint-every", "2", "--device", "cpu"])
    assert code == 0
    engine = Transition(out)
    onnx = out / "onnx" / "m.onnx"
    onnx.parent.mkdir()
    sidecar = export(engine.model, onnx, engine.config)
    return out, engine, onnx, sidecar


def test_a_gru_sampler_trains_saves_and_loads(gru_run):
    from rsmt.models.cores import GRUCore, GRUState
    from rsmt.training.run_folder import read_loss_log

    out, engine, _, _ = gru_run
    config = json.loads((out / "config.json").read_text())
    assert config["model"]["core"] == "gru"
    rows = [r for r in read_loss_log(out / "loss.jsonl") if "loss" in r]
    assert [r["step"] for r in rows] == [1, 2] and all(np.isfinite(r["loss"]) for r in rows)
    model = engine.model
    assert type(model.lstm) is GRUCore and model.lstm.hidden_size == model.cfg.lstm
    assert isinstance(model.initial_state(2), GRUState)


def test_the_export_names_the_grus_one_state_tensor(gru_run):
    _, engine, onnx, sidecar = gru_run
    H = engine.model.cfg.lstm
    assert sidecar["feedback"] == {"next_pose": "pose", "next_phase": "phase", "next_h": "h"}
    assert sidecar["recurrent_state"] == {"core": "gru", "inputs": ["h"], "initial": "zeros",
                                          "shapes_without_batch": {"h": [H]}}
    assert sidecar["shapes_without_batch"]["h"] == [H] and "c" not in sidecar["step_inputs"]
    assert json.loads(onnx.with_suffix(".json").read_text()) == sidecar


def test_every_runner_runs_the_same_gru_transition(gru_run):
    """The eager engine, the folded step in PyTorch and the exported graphs in onnxruntime (float32) give the same
    world poses, within the LSTM runners' bounds (tests/test_runner.py)."""
    from rsmt.export.onnx import OnnxRunner
    from rsmt.export.runners import FusedRunner
    from rsmt.models.cores import GRUState

    _, engine, onnx, _ = gru_run
    args = _transitions(engine, 2)
    ref_p, ref_q = _rollout(engine, args, 12)
    assert isinstance(engine.state[-1], GRUState) and np.isfinite(ref_p).all()
    folded = FusedRunner(engine.model, engine.config)
    assert folded.step_module.state_names == ("pose", "phase", "h") and folded.step_module.core == "gru"
    for name, runner in (("folded", folded), ("onnx", OnnxRunner(onnx, threads=1))):
        p, q = _rollout(runner, args, 12)
        assert np.abs(p - ref_p).max() < 1e-3 and np.abs(q - ref_q).max() < 1e-4, name  # cm; quaternions


def test_a_config_without_core_is_the_lstm():
    """Every sampler trained before the choice (the bundled ones) reads as the LSTM, and an LSTM sampler's config is
    saved as before (no ``core`` key); a GRU's records its core."""
    from rsmt import checkpoint as ckpt
    from rsmt.models.cores import LSTMCore
    from rsmt.models.sampler import SamplerConfig

    saved = json.loads((bundled("sampler") / "config.json").read_text())
    assert "core" not in saved["model"]
    model, config = ckpt.load(bundled("sampler"), "sampler")
    assert model.cfg.core == "lstm" and type(model.lstm) is LSTMCore
    assert model.cfg.to_json() == saved["model"]
    assert SamplerConfig.preset("small", core="gru").to_json()["core"] == "gru"


def test_an_unknown_core_is_one_line(tmp_path, capsys):
    from rsmt.models.cores import core_spec

    code = main(["train", "sampler", "--core", "rnn", "--data", str(tmp_path), "--manifold", str(tmp_path), "--out",
                 str(tmp_path / "run"), "--device", "cpu"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and err.endswith("unknown recurrent core 'rnn' (known: lstm, gru)") and "\n" not in err
    assert not (tmp_path / "run").exists()
    with pytest.raises(ValueError, match="unknown recurrent core 'rnn'"):  # what StyleSampler(cfg) raises
        core_spec("rnn")
