"""``rsmt train phase``: fit the periodic autoencoder on a cache's PAE windows (docs/design.md §1.4, §2.3).

Windows: 61 velocity frames every 60 frames of each train-split clip, every augmentation included. AdamW (lr 1e-3,
weight decay 1e-4), batch 32 per process, SGDR cosine restarts, MSE reconstruction loss; the held-out clips' windows
give a validation loss at each checkpoint. Runs as one process or under ``torchrun`` (DDP); see
:mod:`rsmt.training.loop` for the run folder and how ``--resume`` reproduces the uninterrupted run.
"""

from __future__ import annotations

import json
import platform
import sys
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as Fn

from rsmt import checkpoint as ckpt
from rsmt.data.cache import WINDOWS, load_cache
from rsmt.data.phase_features import root_local_velocities, window_starts, windows
from rsmt.errors import DataError, RsmtError
from rsmt.io import atomic_write_json
from rsmt.models.phase import PhaseAutoencoder, PhaseConfig
from rsmt.training.config import TrainConfig
from rsmt.training.distributed import cleanup, init_distributed, wrap_model
from rsmt.training.loop import Trainer
from rsmt.training.run_folder import LOSS_LOG, loss_curve, read_loss_log
from rsmt.training.schedules import EpochSampler, cosine_restarts

PAE_WINDOW, PAE_STEP = WINDOWS["pae"]
MAX_VALIDATION_WINDOWS = 2048
SUMMARY_FILE = "summary.json"


def cache_windows(cache, splits: tuple[str, ...], window: int = PAE_WINDOW, step: int = PAE_STEP) -> np.ndarray:
    """(W, 3J, window) centred velocity windows of every clip (all augmentations) in ``splits``."""
    spec = cache.spec
    out = []
    for i in (i for i, c in enumerate(cache.clips) if c["split"] in splits):
        v = root_local_velocities(cache.arrays["positions"][cache.clip_frames(i)], spec)
        starts = window_starts(len(v), window, step)
        if len(starts):
            out.append(windows(v, starts, window))
    if not out:
        return np.zeros((0, 3 * cache.skeleton.num_joints, window), dtype=np.float32)
    return np.concatenate(out)


def resolve_config(cache, run_dir: Path, resume: bool, overrides: dict) -> dict:
    """The run's full config: a fresh one from the defaults + ``overrides``, or (``resume``) the saved one, which
    explicitly given ``overrides`` must agree with."""
    if resume:
        path = run_dir / ckpt.CONFIG_FILE
        try:
            config = json.loads(path.read_text())
        except FileNotFoundError:
            raise ckpt.CheckpointError(f"{run_dir}: nothing to resume (no {ckpt.CONFIG_FILE})") from None
        except json.JSONDecodeError:
            raise ckpt.CheckpointError(f"{path}: not valid JSON") from None
        if config.get("kind") != "phase":
            raise ckpt.CheckpointError(f"{run_dir}: not a phase run (kind={config.get('kind')!r})")
        for k, v in overrides.items():
            if config["train"].get(k) != v:
                raise RsmtError(f"{run_dir} was started with {k}={config['train'].get(k)}; "
                                f"resume it without that option or with the same value")
        if config["model"]["joints"] != cache.skeleton.names:
            raise DataError(f"{run_dir} was trained on another skeleton than this cache's")
        return config
    train = TrainConfig(**overrides)
    return {"kind": "phase", "model": PhaseConfig(list(cache.skeleton.names)).to_json(), "train": train.to_json(),
            "data": {"dataset": cache.meta.get("dataset"), "splits": ["train"], "window": PAE_WINDOW,
                     "step": PAE_STEP}}


def train_phase(data: str | Path, out: str | Path, *, resume: bool = False, max_steps: int | None = None,
                overrides: dict | None = None, device: str | None = None, command: str | None = None) -> dict:
    """Train (or resume) a phase model in run folder ``out``; returns the summary written to ``summary.json``."""
    cache = load_cache(data)
    run_dir = Path(out)
    config = resolve_config(cache, run_dir, resume, overrides or {})
    train = TrainConfig.from_json(config["train"])
    cfg = PhaseConfig.from_json(config["model"])
    if cfg.window != PAE_WINDOW:
        raise RsmtError(f"phase window {cfg.window} is not the cache's PAE window {PAE_WINDOW}")
    x_train = cache_windows(cache, ("train",))
    if len(x_train) == 0:
        raise DataError(f"{data}: no train-split clip is long enough for a {PAE_WINDOW + 1}-frame phase window")
    n_seen = config["data"].setdefault("windows", int(len(x_train)))
    if n_seen != len(x_train):
        raise DataError(f"{run_dir} was trained on {n_seen} windows, this cache gives {len(x_train)}")
    x_val = cache_windows(cache, ("test", "unseen"))[:MAX_VALIDATION_WINDOWS]

    ctx = init_distributed(device)
    try:
        torch.manual_seed(train.seed)
        model = wrap_model(PhaseAutoencoder(cfg), ctx)
        optimizer = torch.optim.AdamW(model.parameters(), lr=train.lr, weight_decay=train.weight_decay)
        sampler = EpochSampler(len(x_train), train.batch_size, train.seed, ctx.rank, ctx.world_size)
        X = torch.from_numpy(x_train).to(ctx.device)
        V = torch.from_numpy(x_val).to(ctx.device)

        def evaluate(module):
            if len(V) == 0:
                return {}
            recon, _ = module(V)
            return {"val_loss": float(Fn.mse_loss(recon, V))}

        def loss_fn(m, x):
            recon, _ = m(x)
            return Fn.mse_loss(recon, x)

        trainer = Trainer(run_dir, model, optimizer, config=config, ctx=ctx, evaluate=evaluate,
                          lr_at=lambda s: cosine_restarts(s, train.lr, train.restart_period, train.restart_mult,
                                                          train.min_lr),
                          checkpoint_every=train.checkpoint_every, desc="train phase")
        start = trainer.start(resume)
        until = train.steps if max_steps is None else max_steps
        if resume and start >= until:
            raise RsmtError(f"{run_dir}: already trained for {start} steps (asked for {until}); raise --max-steps")
        result = trainer.fit(lambda s: X[torch.from_numpy(sampler.batch(s)).to(ctx.device)], loss_fn, until)
        summary = {}
        if ctx.is_main:
            summary = _summary(run_dir, config, result, start, ctx, command, len(x_train), len(x_val),
                               sum(p.numel() for p in model.parameters()), sampler.steps_per_epoch)
        return summary
    finally:
        cleanup()


def _summary(run_dir, config, result, start, ctx, command, n_train, n_val, n_params, steps_per_epoch) -> dict:
    rows = read_loss_log(run_dir / LOSS_LOG)
    losses = [r["loss"] for r in rows if "loss" in r]
    vals = [r for r in rows if "val_loss" in r]
    summary = {
        "kind": "phase", "command": command or " ".join(sys.argv), "steps": result["step"], "resumed_from": start,
        "wall_time_s": result["wall_time_s"], "final_loss": result["loss"],
        "final_loss_mean_last_100": float(np.mean(losses[-100:])) if losses else None,
        "final_val_loss": vals[-1]["val_loss"] if vals else None,
        "train_windows": n_train, "validation_windows": n_val, "steps_per_epoch": steps_per_epoch,
        "parameters": int(n_params), "world_size": ctx.world_size, "device": str(ctx.device),
        "batch_size_per_process": config["train"]["batch_size"], "torch": torch.__version__,
        "python": platform.python_version(), "dataset": config["data"].get("dataset"),
        "loss_curve": loss_curve(rows, max(1, result["step"] // 15)),
    }
    atomic_write_json(run_dir / SUMMARY_FILE, summary)
    return summary
