"""tools/train_gpu.sh on the CPU: everything but the device. Its stages train, resume, finish once, record where each
checkpoint came from, and a call whose budget runs out stops with the checkpoint saved and exit 0."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from rsmt.checkpoint import load_tensors

SCRIPT = Path(__file__).resolve().parent.parent / "tools" / "train_gpu.sh"


def _call(out, data, budget, **env):
    env = {**os.environ, "OMP_NUM_THREADS": "1", "RSMT_DEVICE": "cpu", "PYTHON": sys.executable, "BATCH": "4",
           "STYLE_CLIPS": "2", "CHECKPOINT_EVERY": "2", **{k: str(v) for k, v in env.items()}}
    return subprocess.run(["bash", str(SCRIPT), str(out), str(data), str(budget)], env=env, capture_output=True,
                          text=True, timeout=600)


def _calls(out):
    return [json.loads(line) for line in (out / "calls.jsonl").read_text().splitlines()]


@pytest.mark.slow  # two trainings through the script (29 s): the full tier; its bad-data check stays here
def test_stages_run_to_the_end_once_and_record_the_device(phased_cache, tmp_path):
    out = tmp_path / "gpu"
    r = _call(out, phased_cache, 10)  # too little budget to start a stage
    assert r.returncode == 0, r.stderr[-1500:]
    assert "not started" in r.stdout and not (out / "manifold").exists()

    r = _call(out, phased_cache, 600, MANIFOLD_STEPS=3, SAMPLER_STEPS=2)
    assert r.returncode == 0, r.stderr[-1500:]
    assert "all stages done" in r.stdout
    for stage, steps in (("manifold", 3), ("sampler", 2)):
        assert (out / stage / "DONE").exists()
        assert load_tensors(out / stage / "checkpoint.safetensors")[1]["step"] == steps
    config = json.loads((out / "sampler" / "config.json").read_text())
    assert config["train"]["batch_size"] == 4 and config["train"]["style_clips"] == 2
    rows = _calls(out)
    assert [(r["stage"], r["status"], r["device"]) for r in rows[-2:]] == [("manifold", "done", "cpu"),
                                                                           ("sampler", "done", "cpu")]
    r = _call(out, phased_cache, 600, MANIFOLD_STEPS=3, SAMPLER_STEPS=2)  # nothing left: no stage runs again
    assert r.returncode == 0 and "all stages done" in r.stdout and len(_calls(out)) == len(rows)


def test_a_bad_data_folder_fails_with_its_error(tmp_path):
    r = _call(tmp_path / "gpu", tmp_path / "nothing-here", 600)
    assert r.returncode != 0 and "rsmt: error:" in r.stderr


@pytest.mark.slow
def test_a_call_out_of_budget_saves_the_step_reached_and_the_next_call_resumes(phased_cache, tmp_path):
    out = tmp_path / "gpu"
    r = _call(out, phased_cache, 45, MANIFOLD_STEPS=100000, CHECKPOINT_EVERY=100000)
    assert r.returncode == 0, r.stderr[-1500:]
    assert "stopped by the budget" in r.stdout
    step = load_tensors(out / "manifold" / "checkpoint.safetensors")[1]["step"]
    assert step > 0 and not (out / "manifold" / "DONE").exists()
    r = _call(out, phased_cache, 45, MANIFOLD_STEPS=100000, CHECKPOINT_EVERY=100000)
    assert r.returncode == 0, r.stderr[-1500:]
    assert load_tensors(out / "manifold" / "checkpoint.safetensors")[1]["step"] > step
