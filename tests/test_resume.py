"""Interrupted training: kill -9 at a random moment, then --resume continues with the same step counter, optimizer
state and data order; the loss curve equals an uninterrupted run's. Checkpoints are never half-written."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from rsmt.training.run_folder import read_loss_log


def _train(args, env):
    return [sys.executable, "-m", "rsmt", "train", "manifold", *args]


# (steps, checkpoint every, kill once this many steps are logged: at least kill_from, fewer than kill_before): the
# fast tier kills a 12-step run after one of its first two checkpoints (the uninterrupted 12-step run is test_stop.py's
# too), the slow tier a 24-step run after one of its first four; both with steps left to run
@pytest.mark.parametrize("steps, every, kill_from, kill_before", [(12, 2, 3, 6),
                                                                   pytest.param(24, 4, 5, 17, marks=pytest.mark.slow)],
                         ids=["12-steps", "24-steps"])
def test_kill_minus_9_then_resume_matches_the_uninterrupted_run(phased_cache, manifold_reference, tmp_path, steps,
                                                                 every, kill_from, kill_before):
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    common = ["--data", str(phased_cache), "--steps", str(steps), "--checkpoint-every", str(every), "--device", "cpu"]
    reference = manifold_reference(steps)

    run = tmp_path / "killed"
    p = subprocess.Popen(_train(common + ["--out", str(run)], env), env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    deadline = time.time() + 240
    rng = np.random.default_rng()
    wait_for = int(rng.integers(kill_from, kill_before))  # a random moment after the first checkpoint
    while time.time() < deadline:
        rows = read_loss_log(run / "loss.jsonl") if (run / "loss.jsonl").exists() else []
        if len(rows) >= wait_for:
            break
        time.sleep(0.05)
    os.kill(p.pid, signal.SIGKILL)
    assert p.wait() == -signal.SIGKILL  # killed mid-run, not finished
    assert (run / "checkpoint.safetensors").exists()
    (run / ".checkpoint.safetensors.x1y2.tmp.safetensors").write_bytes(b"half a file")  # as if killed mid-write
    r = subprocess.run(_train(common + ["--out", str(run), "--resume"], env), env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-1500:]
    resumed = {row["step"]: row["loss"] for row in read_loss_log(run / "loss.jsonl") if "loss" in row}
    assert sorted(resumed) == list(range(1, steps + 1))  # one row per step, none lost or doubled
    for step, loss in reference.items():
        assert abs(resumed[step] - loss) < 1e-5 * max(1.0, abs(loss)), (step, resumed[step], loss)
    assert not [f for f in os.listdir(run) if f.endswith(".tmp") or ".tmp." in f]
