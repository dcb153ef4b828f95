"""A run asked to stop (SIGTERM, as `timeout` and job schedulers send it) saves its checkpoint at the step it reached
and exits with one line; --resume then continues the same loss curve. No update is lost between checkpoints."""

import os
import signal
import subprocess
import sys
import time

from rsmt.checkpoint import load_tensors
from rsmt.training.run_folder import read_loss_log


def _train(args):
    return [sys.executable, "-m", "rsmt", "train", "manifold", *args]


def test_sigterm_saves_the_step_reached_and_resume_matches_the_uninterrupted_run(phased_cache, manifold_reference,
                                                                                  tmp_path):
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    # one checkpoint at the end only: without the stop handler every update before it would be lost
    common = ["--data", str(phased_cache), "--steps", "12", "--checkpoint-every", "100", "--device", "cpu"]
    reference = manifold_reference(12)

    run = tmp_path / "stopped"
    p = subprocess.Popen(_train(common + ["--out", str(run)]), env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 240
    while time.time() < deadline and len(read_loss_log(run / "loss.jsonl")) < 3:
        time.sleep(0.05)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 2, err[-1500:]
    last = err.strip().splitlines()[-1]
    assert last.startswith("rsmt: error:") and "stopped by SIGTERM at step" in last, last
    logged = max(row["step"] for row in read_loss_log(run / "loss.jsonl"))
    saved = int(load_tensors(run / "checkpoint.safetensors")[1]["step"])
    assert 3 <= saved == logged < 12  # the checkpoint holds every logged update

    r = subprocess.run(_train(common + ["--out", str(run), "--resume"]), env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-1500:]
    resumed = {row["step"]: row["loss"] for row in read_loss_log(run / "loss.jsonl") if "loss" in row}
    assert sorted(resumed) == list(range(1, 13))
    for step, loss in reference.items():
        assert abs(resumed[step] - loss) < 1e-5 * max(1.0, abs(loss)), (step, resumed[step], loss)
