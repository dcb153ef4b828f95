"""`rsmt train phase` (single process and torchrun/DDP, resume) and `rsmt label-phase` on a cache built from the
committed test clips."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from rsmt.cli import main
from rsmt.data.cache import load_cache
from rsmt.data.prepare import prepare
from rsmt.models.phase import load_phase_model
from rsmt.training.run_folder import LOSS_LOG, read_loss_log


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("cache") / "bandai"
    prepare("bandai", "tests/data/bandai", out)
    return out


def _train(cache_dir, run, *extra):
    return main(["train", "phase", "--data", str(cache_dir), "--out", str(run), "--batch-size", "4",
                 "--checkpoint-every", "3", *extra])


def _losses(run):
    return [r["loss"] for r in read_loss_log(run / LOSS_LOG) if "loss" in r]


def test_resume_continues_the_same_loss_curve(cache_dir, tmp_path, capsys):
    assert _train(cache_dir, tmp_path / "full", "--max-steps", "10") == 0
    assert _train(cache_dir, tmp_path / "split", "--max-steps", "5") == 0
    assert _train(cache_dir, tmp_path / "split", "--max-steps", "5") == 2  # a fresh run would overwrite it
    assert "already holds a run" in capsys.readouterr().err
    assert _train(cache_dir, tmp_path / "split", "--resume", "--max-steps", "10") == 0
    full, split = _losses(tmp_path / "full"), _losses(tmp_path / "split")
    assert len(full) == 10 and split == full
    summary = json.loads((tmp_path / "split" / "summary.json").read_text())
    assert summary["steps"] == 10 and summary["resumed_from"] == 5 and summary["final_loss"] == full[-1]
    model, config, _ = load_phase_model(tmp_path / "split")
    assert config["train"]["batch_size"] == 4 and model.config.channels == 10
    # the resumed run's options must match the saved ones
    assert _train(cache_dir, tmp_path / "split", "--resume", "--max-steps", "12", "--seed", "3") == 2
    assert "seed=0" in capsys.readouterr().err


def test_train_bad_inputs_exit_2(tmp_path, cache_dir, capsys):
    assert _train(tmp_path / "no-cache", tmp_path / "run") == 2
    assert "no such cache folder" in capsys.readouterr().err
    assert _train(cache_dir, tmp_path / "nothing", "--resume") == 2
    assert "nothing to resume" in capsys.readouterr().err
    assert _train(cache_dir, tmp_path / "neg", "--max-steps", "0") == 2


@pytest.mark.slow  # the fast tier runs torchrun with the manifold trainer (tests/test_manifold.py), the same DDP path
def test_torchrun_two_processes_on_cpu(cache_dir, tmp_path):
    run = tmp_path / "ddp"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    cmd = [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", "2", "-m", "rsmt",
           "train", "phase", "--data", str(cache_dir), "--out", str(run), "--batch-size", "4", "--max-steps", "3",
           "--device", "cpu"]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env)
    assert res.returncode == 0, res.stderr[-2000:]
    assert len(_losses(run)) == 3
    summary = json.loads((run / "summary.json").read_text())
    assert summary["world_size"] == 2 and summary["steps"] == 3
    load_phase_model(run)


def test_label_phase_adds_per_frame_arrays(cache_dir, capsys):
    assert main(["label-phase", "--data", str(cache_dir)]) == 0  # the bundled model
    assert "labelled" in capsys.readouterr().out
    cache = load_cache(cache_dir)
    a = cache.arrays
    n = len(a["positions"])
    for key, width in (("phase_shift", 10), ("phase_amplitude", 10), ("phase_frequency", 10),
                       ("phase_velocity", 10), ("phase_vector", 20)):
        assert a[key].shape == (n, width) and a[key].dtype == np.float32, key
    valid = a["phase_valid"]
    assert valid.dtype == bool
    for i in range(len(cache.clips)):
        v = valid[cache.clip_frames(i)]
        L = len(v)
        assert v.sum() == max(L - 61, 0) and (L <= 61 or (v[30] and not v[29] and v[L - 32] and not v[L - 31]))
    s, amp = a["phase_shift"][valid], a["phase_amplitude"][valid]
    vec = a["phase_vector"][valid].reshape(-1, 10, 2)
    assert np.allclose(vec[..., 0], amp / 0.1 * np.cos(2 * np.pi * s), atol=1e-3)
    assert np.allclose(vec[..., 1], amp / 0.1 * np.sin(2 * np.pi * s), atol=1e-3)
    rec = cache.meta["phase"]
    _, _, digest = load_phase_model()
    assert rec["weights_sha256"] == digest and rec["model"]["kind"] == "phase" and rec["source"] == "bundled"
    assert "phase.npz" in cache.meta["extra_arrays"]
