"""Training throughput: today's path against the fast path, measured in one run, interleaved.

    .venv/bin/python benchmarks/train_speed.py --trainer sampler --data cache/bandai --json sampler-speed.json

Each measurement is one real ``rsmt train {manifold,sampler}`` run in a fresh process (the command a user runs, with
``--max-steps N`` into a temporary folder), timed by the trainer itself (``wall_time_s``: the updates only, not the
start-up, the final validation or the checkpoint). Rounds alternate the paths (today, fast, today, fast, ...) so that
a change of the machine's load hits both; the ratio is of the medians. The machine's load average is recorded at the
start and before every run.

- **today**: batch 32, one process, one thread (``OMP_NUM_THREADS=1``), eager, one style clip per window: the
  bundled models' recipe. ``--baseline-src DIR`` runs it from another source tree (e.g. a ``git worktree`` of an
  older commit), so that code-level changes count too.
- **fast**: ``--batch`` windows per process, ``--procs`` DistributedDataParallel processes (``torchrun``, gloo) with
  ``--threads`` threads each, for the sampler ``--style-clips`` distinct style clips per batch, and with ``--bf16``
  bf16 autocast (on a CPU with AMX or AVX-512 BF16; float32 elsewhere).

Both paths use ``--steps 1`` (the schedule's ramp of the rollout length is over at once, so both roll out
L ~ U{20..40} frames, the same lengths at the same step), and the same seed.
Windows per second = updates × batch × processes ÷ wall time.

Without ``--data`` the benchmark prepares a small cache from the committed test clips (``tests/data/bandai``), so it
runs on a fresh clone; its numbers are then for a tiny dataset (the per-update cost does not depend on the size).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TEST_CLIPS = ROOT / "tests" / "data" / "bandai"
BUNDLED_MANIFOLD = ROOT / "src" / "rsmt" / "assets" / "manifold"


def loadavg() -> float:
    return round(os.getloadavg()[0], 2)


def small_cache(folder: Path) -> Path:
    """A cache of the committed Bandai test clips, with phase labels (seconds)."""
    cache = folder / "cache"
    rsmt = [sys.executable, "-m", "rsmt"]
    subprocess.run(rsmt + ["prepare", "--dataset", "bandai", "--root", str(TEST_CLIPS), "--out", str(cache)],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run(rsmt + ["label-phase", "--data", str(cache)], check=True, stdout=subprocess.DEVNULL)
    return cache


def command(trainer: str, path: dict, data: Path, out: Path, updates: int) -> list[str]:
    args = ["train", trainer, "--data", str(data), "--out", str(out), "--steps", "1", "--max-steps", str(updates),
            "--checkpoint-every", str(10 * updates), "--device", "cpu"]
    if trainer == "sampler":
        args += ["--manifold", str(BUNDLED_MANIFOLD)]
    if path["batch"] != 32:
        args += ["--batch-size", str(path["batch"])]
    if path.get("lr") is not None:
        args += ["--lr", str(path["lr"])]
    if path.get("bf16"):
        args += ["--bf16"]
    if path.get("style_clips"):
        args += ["--style-clips", str(path["style_clips"])]
    if path["procs"] > 1:
        return [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node",
                str(path["procs"]), "-m", "rsmt"] + args
    return [sys.executable, "-m", "rsmt"] + args


def measure(trainer: str, path: dict, data: Path, updates: int, src: str | None) -> dict:
    """One training run of ``updates`` updates; its throughput."""
    env = {**os.environ, "OMP_NUM_THREADS": str(path["threads"]), "MKL_NUM_THREADS": str(path["threads"])}
    if src:
        env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    with tempfile.TemporaryDirectory() as d:
        load = loadavg()
        cmd = command(trainer, path, data, Path(d) / "run", updates)
        r = subprocess.run(cmd, env=env, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"train_speed: {' '.join(cmd)} failed:\n{r.stderr[-2000:]}")
        result = json.loads([line for line in r.stdout.splitlines() if line.startswith("{")][-1])
    wall = result["wall_time_s"]
    windows = updates * path["batch"] * path["procs"]
    return {"load_before": load, "wall_time_s": wall, "updates_per_s": round(updates / wall, 4),
            "windows_per_s": round(windows / wall, 2)}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--trainer", choices=["manifold", "sampler"], required=True)
    p.add_argument("--data", default=None, help="training cache (default: one made from tests/data/bandai)")
    p.add_argument("--json", default=None, help="write the results here")
    p.add_argument("--rounds", type=int, default=3, help="measurements of each path, interleaved")
    p.add_argument("--updates", type=int, default=12, help="updates per measurement of today's path")
    p.add_argument("--batch", type=int, default=256, help="fast path: windows per process and update")
    p.add_argument("--procs", type=int, default=2, help="fast path: DDP processes")
    p.add_argument("--threads", type=int, default=1, help="fast path: threads per process")
    p.add_argument("--style-clips", type=int, default=8, help="fast path (sampler): distinct style clips per batch")
    p.add_argument("--lr", type=float, default=None, help="fast path: learning rate (speed does not depend on it)")
    p.add_argument("--bf16", action="store_true", help="fast path: bf16 autocast (where the CPU has AMX / AVX-512 BF16)")
    p.add_argument("--baseline-src", default=None, help="run today's path from this source tree (its src/ folder)")
    a = p.parse_args()

    today = {"batch": 32, "procs": 1, "threads": 1}
    fast = {"batch": a.batch, "procs": a.procs, "threads": a.threads, "lr": a.lr, "bf16": a.bf16}
    if a.trainer == "sampler":
        fast["style_clips"] = a.style_clips
    # the fast path's updates cover about as many windows per process as today's, at least 3 updates
    fast_updates = max(3, round(a.updates * 32 / a.batch))
    from rsmt.cpu import cpu_flags

    report = {"trainer": a.trainer, "machine": platform.processor() or platform.machine(), "cpus": os.cpu_count(),
              "cpu_flags": cpu_flags(("avx2", "avx512f", "avx512_bf16"), prefixes=("amx_",)),
              "load_at_start": loadavg(), "python": platform.python_version(), "today": today, "fast": fast,
              "updates": {"today": a.updates, "fast": fast_updates}, "baseline_src": a.baseline_src,
              "runs": {"today": [], "fast": []}}
    with tempfile.TemporaryDirectory() as d:
        data = Path(a.data) if a.data else small_cache(Path(d))
        report["data"] = str(a.data or "tests/data/bandai (small cache)")
        for r in range(a.rounds):
            for name, path, n, src in (("today", today, a.updates, a.baseline_src), ("fast", fast, fast_updates, None)):
                m = measure(a.trainer, path, data, n, src)
                report["runs"][name].append(m)
                print(f"round {r + 1}/{a.rounds} {name:5s} {m['windows_per_s']:8.1f} windows/s "
                      f"{m['updates_per_s']:7.3f} updates/s  (load {m['load_before']})", flush=True)
    med = {k: statistics.median(m["windows_per_s"] for m in v) for k, v in report["runs"].items()}
    report["windows_per_s"] = med
    report["updates_per_s"] = {k: statistics.median(m["updates_per_s"] for m in v) for k, v in report["runs"].items()}
    report["ratio"] = round(med["fast"] / med["today"], 2)
    print(f"{a.trainer}: today {med['today']:.1f} windows/s, fast {med['fast']:.1f} windows/s: "
          f"ratio {report['ratio']:.2f}")
    if a.json:
        Path(a.json).write_text(json.dumps(report, indent=1) + "\n")


if __name__ == "__main__":
    main()
