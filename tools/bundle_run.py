"""Ship a finished run as a bundled model: float16 weights (``--float32``: as trained), its config, and a summary.json.

    .venv/bin/python tools/bundle_run.py runs/sampler-no-phase src/rsmt/assets/sampler-no-phase \
        --what "w/o phase ablation ..." --command "OMP_NUM_THREADS=1 rsmt train sampler ..."

The summary holds what the run's own files say (loss.jsonl, config.json): the steps, the wall time, the mean training
loss over the last 100 updates, every validation row, the trainable parameters and the weights' hash. A run
warm-started from another (``--init``) also gets the chain: each earlier run's folder, steps, batch, wall time and
windows, and the totals (``training_windows``, ``wall_time_total_s``).
"""

from __future__ import annotations

import argparse
import json
import platform
from pathlib import Path

import numpy as np
import torch

from rsmt.checkpoint import bundle_model, load, load_meta
from rsmt.training.run_folder import read_loss_log, training_windows

LICENCE = "trained on the Bandai-Namco-Research-Motiondataset (CC BY-NC 4.0): non-commercial use only"


def summary(run: Path, what: str, command: str, machine: str) -> dict:
    rows = read_loss_log(run / "loss.jsonl")
    losses = [r["loss"] for r in rows if "loss" in r and "validation" not in r]
    vals = [r for r in rows if any(k.startswith("val_") for k in r) and "validation" not in r]
    meta = load_meta(run / "checkpoint.safetensors")  # the trainer keeps its wall time there
    kind = json.loads((run / "config.json").read_text())["kind"]
    model, config = load(run, kind)
    params = model.trainable_parameters() if kind == "sampler" else model.parameters()  # a sampler's manifold is frozen
    return {"what": what, "command": command, "steps": max(r["step"] for r in rows),
            "wall_time_s": round(meta["extra"]["wall_time_s"], 1),
            "final_loss_mean_last_100": round(float(np.mean(losses[-100:])), 6),
            "validation": vals[-1] if vals else None, "validation_curve": vals,
            "parameters": sum(p.numel() for p in params),
            **({"manifold": config["manifold"]["run"]} if kind == "sampler" else {}),
            "machine": machine, "torch": torch.__version__, "platform": platform.machine(), "licence": LICENCE,
            **chain(run, config, meta)}


def chain(run: Path, config: dict, meta: dict) -> dict:
    """This run and the runs it was warm-started from (``config["init"]``), newest first, with the totals."""
    runs, folder, cfg, extra = [], run, config, meta["extra"]
    while True:
        rows = [r for r in read_loss_log(folder / "loss.jsonl") if "loss" in r]
        t = cfg["train"]
        runs.append({"run": str(folder), "steps": rows[-1]["step"] if rows else t["steps"], "batch_size": t["batch_size"],
                     "processes": extra.get("world_size", 1), "lr": t["lr"], "wall_time_s": round(extra["wall_time_s"], 1),
                     "windows": training_windows(folder, cfg) - (cfg.get("init") or {}).get("windows", 0),
                     **({"controls": {k: t[k] for k in ("style_swap", "switch_fraction", "move_fraction",
                                                        "warp_fraction", "style_weight", "skate_weight") if t.get(k)},
                         "style_dropout": cfg["model"].get("style_dropout", 0.0)} if cfg["kind"] == "sampler" else {})})
        init = cfg.get("init")
        if not init or not (Path(init["run"]) / "checkpoint.safetensors").exists():
            if init:  # a bundled model (no checkpoint): its summary.json says how, if it is still that model's
                s = Path(init["run"]) / "summary.json"
                prior = json.loads(s.read_text()) if s.exists() else {}
                if prior.get("source_weights_sha256") != init.get("source_digest"):
                    prior = {}  # the folder now holds another model (re-bundled since)
                if prior.get("runs"):  # its own chain, run by run (its first entry is its last run)
                    runs += [{**r, **({"bundled_as": init["run"]} if i == 0 else {})}
                             for i, r in enumerate(prior["runs"])]
                else:
                    runs.append({"run": init["run"], "windows": init["windows"],
                                 **{k: prior[k] for k in ("command", "steps", "wall_time_s") if k in prior}})
            break
        folder = Path(init["run"])
        cfg = json.loads((folder / "config.json").read_text())
        extra = load_meta(folder / "checkpoint.safetensors")["extra"]
    return {"training_windows": training_windows(run, config), "wall_time_total_s": round(sum(r.get("wall_time_s", 0) for r in runs), 1),
            "runs": runs}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run")
    ap.add_argument("dest")
    ap.add_argument("--what", required=True)
    ap.add_argument("--command", required=True)
    ap.add_argument("--machine", default="2 CPU cores shared with other training jobs (OMP_NUM_THREADS=1 per run)")
    ap.add_argument("--style-strength", type=float, default=None,
                    help="the engine's default style strength for this model (the one the controls study chose)")
    ap.add_argument("--float32", action="store_true", help="keep the weights in float32 (small models: the judges)")
    args = ap.parse_args()
    extra = summary(Path(args.run), args.what, args.command, args.machine)
    inference = {"style_strength": args.style_strength} if args.style_strength is not None else None
    digest = bundle_model(args.run, args.dest, half=not args.float32, extra=extra, inference=inference)
    print(f"{args.dest}: {extra['steps']} steps, {extra['wall_time_s']} s, validation {extra['validation']}, "
          f"weights {digest[:12]}")


if __name__ == "__main__":
    main()
