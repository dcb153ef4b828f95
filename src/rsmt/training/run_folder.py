"""A training run's folder: its loss log (``loss.jsonl``) and TensorBoard events, the loss curve of a summary,
the options a saved config predates, and warm starts from another run (``--init``).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from rsmt import checkpoint as ckpt

LOSS_LOG = "loss.jsonl"


TENSORBOARD_DIR = "tensorboard"


def _tensorboard(run_dir: Path):
    """A SummaryWriter for the run, or None (and a one-line note naming the ``train`` extra) where tensorboard is not
    installed: the loss log is written either way."""
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        print(f"rsmt: no TensorBoard events (tensorboard is not installed: pip install 'rsmt[train]'); "
              f"the loss log is {run_dir / LOSS_LOG}", file=sys.stderr)
        return None
    return SummaryWriter(str(run_dir / TENSORBOARD_DIR))


def read_loss_log(path: str | Path) -> list[dict]:
    p = Path(path)
    if not p.exists():
        return []
    return [json.loads(line) for line in p.read_text().splitlines() if line.strip()]


def loss_curve(rows: list[dict], block: int = 1000) -> dict:
    """A loss log in brief: mean training loss per ``block`` steps and every validation loss, to see it flatten."""
    train = [(r["step"], r["loss"]) for r in rows if "loss" in r]
    blocks = {}
    for step, loss in train:
        blocks.setdefault((step - 1) // block, []).append(loss)
    return {"block": block,
            "train_mean": [[(b + 1) * block, round(float(np.mean(v)), 5)] for b, v in sorted(blocks.items())],
            "validation": [[r["step"], round(r["val_loss"], 5)] for r in rows if "val_loss" in r]}


def options_predating(saved: dict, config: dict) -> dict:
    """``config`` for resuming a checkpoint saved with config ``saved``: a training option that the checkpoint's config
    lacks (the run predates it) and that is asked at its off value (0, False, "") is left out, so that the config check
    passes; any other difference still fails it."""
    old, new = saved.get("train"), config.get("train")
    if not isinstance(old, dict) or not isinstance(new, dict):
        return config
    return {**config, "train": {k: v for k, v in new.items() if k in old or v not in (0, 0.0, False, "")}}


def training_windows(folder: str | Path, config: dict) -> int:
    """Training windows a rollout run saw: updates (from its loss log, else the planned steps) × batch × processes,
    plus those of the run it was initialised from (``config["init"]``); for a bundled model, what its summary.json
    counted."""
    folder = Path(folder)
    rows = [r for r in read_loss_log(folder / LOSS_LOG) if "loss" in r]
    summary = folder / "summary.json"
    if not rows and summary.exists():  # a bundled model: its summary counted its run's processes and chain
        counted = json.loads(summary.read_text()).get("training_windows")
        if counted:
            return int(counted)
    t = config["train"]
    updates = rows[-1]["step"] if rows else t["steps"]
    world = 1
    if (folder / ckpt.CHECKPOINT_FILE).exists():
        world = ckpt.load_meta(folder / ckpt.CHECKPOINT_FILE).get("extra", {}).get("world_size", 1)
    return int(updates * t["batch_size"] * world + (config.get("init") or {}).get("windows", 0))


def warm_start_files(init: str | Path, config: dict, free: tuple[str, ...] = (),
                     model_config=None) -> tuple[dict, dict, dict]:
    """A trained model's files (``init``: its run or model folder) for a run that starts from its weights under a new
    schedule or objective (``--init``; the optimizer starts fresh), checked against this run's ``config``: same kind,
    network (but for the ``free`` fields) and skeleton joints. Returns (its config, its weights, the record for
    ``config["init"]``: the source, its weights' digest (and, for a bundled model, its source run's), and the training
    windows behind it, its own and its chain's). ``model_config``: the model's config dataclass, so that fields an
    older config lacks count at their defaults."""
    icfg, state, digest = ckpt.load_model_files(init)
    kind = config["kind"]
    if icfg.get("kind") != kind:
        raise ckpt.CheckpointError(f"{init}: not a {kind} (kind {icfg.get('kind')!r}), cannot --init from it")
    for key, name, keep in (("model", "network", None), ("skeleton", "skeleton", ("names", "parents"))):
        # the skeleton's joints must agree; its offsets are measured from the data, and may differ a little
        theirs = icfg.get(key, {})
        if key == "model" and model_config is not None:
            theirs = model_config(**theirs).to_json()
        mine, theirs = ({k: v for k, v in c.items() if (k in keep if keep else k not in free)}
                        for c in (config[key], theirs))
        diff = ckpt.config_difference(mine, theirs, ("this run", "--init"))
        if diff:
            raise ckpt.CheckpointError(f"{init}: another {kind} {name} than this run's ({diff})")
    record = {"run": str(init), "digest": digest, "windows": training_windows(init, icfg)}
    summary = Path(init) / "summary.json"
    if summary.exists():  # a bundled model: its weights are its source run's in float16
        source = json.loads(summary.read_text()).get("source_weights_sha256")
        if source:
            record["source_digest"] = source
    if icfg.get("init"):  # the chain behind it, so a sampler can follow a manifold continued more than once
        record["init"] = icfg["init"]
    return icfg, state, record


def init_record(out: str | Path, init, resume: bool):
    """What ``--init`` means for a run: on ``--resume`` without it, the record its config.json kept (the checkpoint
    holds the weights); else the folder given."""
    if resume and init is None and (Path(out) / ckpt.CONFIG_FILE).exists():
        return json.loads((Path(out) / ckpt.CONFIG_FILE).read_text()).get("init")
    return init
