"""Ship a finished sampler run as a bundled model: float16 weights, its config, and a summary.json of the run.

    .venv/bin/python tools/bundle_run.py runs/sampler-no-phase src/rsmt/assets/sampler-no-phase \
        --what "w/o phase ablation ..." --command "OMP_NUM_THREADS=1 rsmt train sampler ..."

The summary holds what the run's own files say (loss.jsonl, config.json): the steps, the wall time, the mean training
loss over the last 100 updates, every validation row, the trainable parameters and the weights' hash.
"""

from __future__ import annotations

import argparse
import platform
from pathlib import Path

import numpy as np
import torch

from rsmt.checkpoint import bundle_model, load, load_tensors
from rsmt.training.loop import read_loss_log

LICENCE = "trained on the Bandai-Namco-Research-Motiondataset (CC BY-NC 4.0): non-commercial use only"


def summary(run: Path, what: str, command: str, machine: str) -> dict:
    rows = read_loss_log(run / "loss.jsonl")
    losses = [r["loss"] for r in rows if "loss" in r and "validation" not in r]
    vals = [r for r in rows if any(k.startswith("val_") for k in r) and "validation" not in r]
    meta = load_tensors(run / "checkpoint.safetensors")[1]  # the trainer keeps its wall time there
    model, config = load(run, "sampler")
    return {"what": what, "command": command, "steps": max(r["step"] for r in rows),
            "wall_time_s": round(meta["extra"]["wall_time_s"], 1),
            "final_loss_mean_last_100": round(float(np.mean(losses[-100:])), 6),
            "validation": vals[-1] if vals else None, "validation_curve": vals,
            "parameters": sum(p.numel() for p in model.trainable_parameters()),
            "manifold": config["manifold"]["run"],
            "machine": machine, "torch": torch.__version__, "platform": platform.machine(), "licence": LICENCE}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run")
    ap.add_argument("dest")
    ap.add_argument("--what", required=True)
    ap.add_argument("--command", required=True)
    ap.add_argument("--machine", default="2 CPU cores shared with other training jobs (OMP_NUM_THREADS=1 per run)")
    args = ap.parse_args()
    extra = summary(Path(args.run), args.what, args.command, args.machine)
    digest = bundle_model(args.run, args.dest, half=True, extra=extra)
    print(f"{args.dest}: {extra['steps']} steps, {extra['wall_time_s']} s, validation {extra['validation']}, "
          f"weights {digest[:12]}")


if __name__ == "__main__":
    main()
