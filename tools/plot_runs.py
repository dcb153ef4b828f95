"""Validation curves of sampler or manifold runs against training windows and wall time, warm-start chains joined.

    .venv/bin/python tools/plot_runs.py --run bundled=src/rsmt/assets/sampler \
        --run plain=runs/sampler-cont --run controls=runs/sampler-ctl2 --out benchmarks/results/sampler-curves.png

A run folder (loss.jsonl, config.json, checkpoint.safetensors) or a bundled model folder (its summary.json's
validation curve). A warm-started run's line starts at the last row of the run it started from (give that run too;
it is found by its weights' digest, so a bundled model since replaced in its folder can be given from a copy). The windows of a validation row are its step × batch × processes plus the windows of the runs it
was warm-started from (``config.json``'s ``init``); wall time is spread evenly over a run's steps (the loss log has no
clock), so a row's time is the run's wall time × step / steps plus the earlier runs' wall times.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from rsmt.checkpoint import CHECKPOINT_FILE, MODEL_FILE, load_meta, stored_digest
from rsmt.training.run_folder import read_loss_log

KEYS = ("val_pos_cm", "val_last_cm")  # a manifold's rows have the first only
FOLDERS: dict[str, Path] = {}  # weights digest -> a folder given with --run


def digest(folder: Path) -> str:
    """The weights' digest that ``folder``'s model file records (no tensor read)."""
    return stored_digest(folder / MODEL_FILE)


def source(init: dict) -> Path | None:
    """The folder of the model a run started from: a --run folder with its weights, else its recorded folder if
    that still holds them."""
    if init["digest"] in FOLDERS:
        return FOLDERS[init["digest"]]
    folder = Path(init["run"])
    return folder if folder.exists() and digest(folder) == init["digest"] else None


def curve(folder: Path) -> list[tuple]:
    """(windows, wall s, val_pos_cm[, val_last_cm]) per validation row, the init chain's rows first."""
    config = json.loads((folder / "config.json").read_text())
    summary = folder / "summary.json"
    earlier, before = [], 0
    if not (folder / "loss.jsonl").exists() and summary.exists():  # a bundled model: its recorded curve
        s = json.loads(summary.read_text())
        rows, wall, steps, world = s["validation_curve"], s["wall_time_s"], s["steps"], 1
    else:
        log = read_loss_log(folder / "loss.jsonl")
        rows = [r for r in log if "val_pos_cm" in r]
        steps = max(r["step"] for r in log if "loss" in r)
        extra = load_meta(folder / CHECKPOINT_FILE)["extra"]
        world, wall = extra.get("world_size", 1), extra["wall_time_s"]
        init = config.get("init")
        if init:
            before = init["windows"]
            earlier = curve(source(init)) if source(init) else []
    before_s = earlier[-1][1] if earlier else 0.0
    per = config["train"]["batch_size"] * world
    return earlier + [(before + r["step"] * per, before_s + wall * r["step"] / steps,
                       *[r[k] for k in KEYS if k in r]) for r in rows]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--run", action="append", required=True, metavar="NAME=FOLDER")
    ap.add_argument("--out", required=True, help=".png")
    a = ap.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = [(name, Path(folder)) for name, folder in (spec.split("=", 1) for spec in a.run)]
    FOLDERS.update({digest(folder): folder for _, folder in runs})
    curves = {name: curve(folder) for name, folder in runs}
    ys = range(2, min(len(p) for c in curves.values() for p in c))
    fig, axes = plt.subplots(len(ys), 2, figsize=(11, 3.5 * len(ys)), sharey="row", squeeze=False)
    for name, folder in runs:
        c = curves[name]
        init = json.loads((folder / "config.json").read_text()).get("init")
        if init and source(init):  # the runs it started from are drawn once, by their own rows
            c = c[len(curve(source(init))) - 1:]
        for col, x in enumerate((0, 1)):
            for row, y in enumerate(ys):
                axes[row, col].plot([p[x] / (1000 if x == 0 else 60) for p in c], [p[y] for p in c], label=name,
                                    marker=".")
    for row, what in zip(range(len(ys)), ("over the transition", "at the target frame")):
        axes[row, 0].set_ylabel(f"validation error {what} (cm)" if len(ys) > 1 else "validation joint error (cm)")
        for col in range(2):
            axes[row, col].grid(alpha=0.3)
            axes[row, col].set_ylim(top=min(4.0, axes[row, col].get_ylim()[1]))
    axes[-1, 0].set_xlabel("training windows (thousands)")
    axes[-1, 1].set_xlabel("wall time (minutes, 2 shared CPU cores)")
    axes[0, 0].legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
