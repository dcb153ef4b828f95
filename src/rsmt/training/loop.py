"""The training loop every model shares: reproducible data order, LR schedule as a function of the step, loss log,
progress bar, checkpoints and ``--resume``; and what several trainers share on top of it (:class:`TrainConfig` and
:func:`cosine_restarts` for the phase model, :class:`RolloutTrainConfig` and :func:`rollout_lr` for the manifold,
sampler and classifier, :func:`step_seed`, :func:`validation_means`, :func:`run`). Model files and checkpoints are
:mod:`rsmt.checkpoint`'s.

Reproducibility: the data order of epoch ``e`` is a permutation drawn from ``(seed, e)`` alone and the learning rate is
a pure function of the step, so a run resumed from its checkpoint at step ``s`` sees exactly the batches, learning
rates, weights and optimizer state the uninterrupted run saw: the loss curves are identical.

Run folder (``RUN``): ``config.json`` + ``model.safetensors`` (the latest weights, loadable for inference; with
weight averaging, ``ema``, the averaged ones), ``checkpoint.safetensors`` (weights, their average, optimizer state and
step, for ``--resume``; written whole or not at all, a full disk leaving the last one intact), ``checkpoint.prev.safetensors``
(the one before it, a hard link: a damaged latest is refused naming it), ``loss.jsonl`` (one JSON object per
step: ``step``, ``loss``, ``lr``; and ``val_*`` rows at checkpoints when the trainer evaluates), and the same scalars as
TensorBoard events in ``RUN/tensorboard`` (``tensorboard --logdir RUN``).
"""

from __future__ import annotations

import copy
import json
import math
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Any, Callable

import numpy as np
import torch
from tqdm import tqdm

import rsmt.cpu
from rsmt import checkpoint as ckpt
from rsmt.errors import RsmtError
from rsmt.io import atomic_write_json, atomic_write_text
from rsmt.training.config import RolloutTrainConfig
from rsmt.training.distributed import DistContext, all_reduce_mean, barrier, broadcast_flag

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


def cosine_restarts(step: int, base: float, period: int, mult: int = 2, floor: float = 0.0) -> float:
    """SGDR learning rate at ``step``: cosine from ``base`` to ``floor`` over cycles of ``period``, ``period·mult``, ...
    (the same curve as ``torch.optim.lr_scheduler.CosineAnnealingWarmRestarts``, but stateless)."""
    t, T = step, period
    if mult == 1:
        t = step % period
    else:
        while t >= T:
            t -= T
            T *= mult
    return floor + (base - floor) * (1 + math.cos(math.pi * t / T)) / 2


def bf16_on(asked: bool, ctx: DistContext) -> bool:
    """Whether to train with bf16 autocast: when asked and the device has bf16 matrix units (CUDA with bf16; a CPU with
    AMX or AVX-512 BF16, see :mod:`rsmt.cpu`). Elsewhere bf16 is emulated and slower: float32, with a note."""
    if not asked:
        return False
    ok = torch.cuda.is_bf16_supported() if ctx.device.type == "cuda" else rsmt.cpu.has_bf16_units()
    if not ok and ctx.is_main:
        print(f"note: --bf16: {ctx.device.type} has no bf16 matrix units (AMX, AVX-512 BF16): training in float32",
              file=sys.stderr)
    return ok


def step_seed(seed: int, step: int, rank: int) -> int:
    """The torch seed of one update: a pure function of (seed, step, rank), so a resumed run draws the same noise."""
    return (seed * 1_000_003 + step * 7919 + rank * 104_729) % (2 ** 63)


def rollout_lr(step: int, t: RolloutTrainConfig) -> float:
    """The learning rate of :class:`RolloutTrainConfig` at ``step``: ``lr`` up to ``decay_start·steps``, then linear to
    ``final_lr`` at ``steps``."""
    start = int(t.decay_start * t.steps)
    if step < start:
        return t.lr
    frac = min(1.0, (step - start) / max(1, t.steps - start))
    return t.lr + (t.final_lr - t.lr) * frac


class EpochSampler:
    """Batches of item indices for each step, DistributedSampler-style.

    Epoch ``e`` is a permutation of the ``n`` items drawn from ``(seed, e)``; it is padded (wrapping around) to a
    multiple of the world size and rank ``r`` takes every ``world``-th item from ``r``; its shard is cut into
    ``batch_size`` batches (the short tail is dropped). ``batch(step)`` depends on nothing but these numbers.
    """

    def __init__(self, n: int, batch_size: int, seed: int, rank: int = 0, world_size: int = 1):
        per_rank = math.ceil(n / world_size)
        if n == 0 or per_rank < batch_size:
            raise RsmtError(f"{n} training items are too few for batches of {batch_size} on {world_size} process(es)")
        self.n, self.batch_size, self.seed, self.rank, self.world = n, batch_size, seed, rank, world_size
        self.steps_per_epoch = per_rank // batch_size
        self._epoch, self._shard = -1, None

    def shard(self, epoch: int) -> np.ndarray:
        if epoch != self._epoch:
            perm = np.random.default_rng([self.seed, epoch]).permutation(self.n)
            total = math.ceil(self.n / self.world) * self.world
            perm = np.concatenate([perm, perm[: total - self.n]])
            self._epoch, self._shard = epoch, perm[self.rank::self.world]
        return self._shard

    def batch(self, step: int) -> np.ndarray:
        epoch, i = divmod(step, self.steps_per_epoch)
        return self.shard(epoch)[i * self.batch_size:(i + 1) * self.batch_size]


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


class TrainingStopped(RsmtError):
    """A run asked to stop (SIGTERM, SIGINT) that saved its checkpoint at the step it reached."""


class _StopRequest:
    """Catches SIGTERM and SIGINT while a run trains, so that it stops between two updates with its checkpoint saved
    (``asked``: the signal's name, or None) instead of losing the updates since the last checkpoint."""

    SIGNALS = (signal.SIGTERM, signal.SIGINT)

    def __init__(self):
        self.asked, self._previous = None, {}
        if threading.current_thread() is threading.main_thread():
            for sig in self.SIGNALS:
                self._previous[sig] = signal.signal(sig, self._ask)

    def _ask(self, signum, frame) -> None:
        if self.asked is not None:  # asked twice: stop at once (the last checkpoint stays valid)
            raise KeyboardInterrupt
        self.asked = signal.Signals(signum).name

    def restore(self) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


class Trainer:
    """Runs ``loss_fn(model, batch_at(step))`` updates from the run's current step up to ``until``.

    Rank 0 alone writes the run folder (config, loss log, checkpoints) and shows the progress bar; every rank computes
    its shard's loss and DDP averages the gradients. ``lr_at(step)`` sets every param group's learning rate (times the
    group's ``lr_scale`` if it has one) before each update.

    ``ema`` (0 < ema < 1) keeps an exponential moving average of the weights, ``a ← ema·a + (1 − ema)·w`` after every
    update, starting from the weights the run starts with (random, or ``--init``'s): validation scores the average (and
    the raw weights, logged as ``raw_val_*``) and the model file holds it, while the updates go on from the raw
    weights. It smooths the step-to-step noise of the
    weights, which a small batch and Adam's low momentum make large.
    """

    def __init__(self, run_dir: str | Path, model: torch.nn.Module, optimizer: torch.optim.Optimizer, *,
                 config: dict, lr_at: Callable[[int], float], ctx: DistContext, checkpoint_every: int = 500,
                 grad_clip: float | None = None, evaluate: Callable[[torch.nn.Module], dict] | None = None,
                 desc: str = "train", bf16: bool = False, ema: float = 0.0):
        if not 0.0 <= ema < 1.0:
            raise RsmtError(f"--ema is a decay per update, at least 0 and below 1, got {ema}")
        self.run_dir, self.model, self.optimizer, self.config = Path(run_dir), model, optimizer, config
        self.lr_at, self.ctx, self.checkpoint_every = lr_at, ctx, max(1, checkpoint_every)
        self.grad_clip, self.evaluate, self.desc, self.bf16 = grad_clip, evaluate, desc, bf16
        self.step, self.wall_time, self.last_loss = 0, 0.0, float("nan")
        self.tb = None
        self.ema = ema
        self.average = copy.deepcopy(ckpt.unwrap(model)).requires_grad_(False).eval() if ema else None

    @property
    def checkpoint_path(self) -> Path:
        return self.run_dir / ckpt.CHECKPOINT_FILE

    def start(self, resume: bool) -> int:
        """Prepare the run folder (fresh run) or restore the checkpoint (``resume``); returns the starting step."""
        error = None
        if self.ctx.is_main:
            try:
                self._check_folder(resume)
            except RsmtError as e:
                error = e
        if broadcast_flag(error is not None, self.ctx):
            raise error or RsmtError(f"{self.run_dir}: rank 0 could not use the run folder")
        if resume:
            try:
                self.config = options_predating(ckpt.load_meta(self.checkpoint_path).get("config", {}), self.config)
                meta = ckpt.load_checkpoint(self.checkpoint_path, model=self.model, config=self.config,
                                            optimizer=self.optimizer, average=self.average)
            except ckpt.CheckpointError as e:
                raise ckpt.CheckpointError(f"{e}{self._previous_hint()}") from None
            self.step, self.wall_time = int(meta["step"]), float(meta["extra"].get("wall_time_s", 0.0))
            world = meta["extra"].get("world_size", self.ctx.world_size)
            if world != self.ctx.world_size and self.ctx.is_main:
                print(f"note: {self.run_dir} was trained on {world} process(es), resuming on {self.ctx.world_size}: "
                      "the data order and effective batch change", file=sys.stderr)
            if self.ctx.is_main:  # drop log rows written after the checkpoint (a crash between checkpoints)
                rows = [r for r in read_loss_log(self.run_dir / LOSS_LOG) if r["step"] <= self.step]
                atomic_write_text(self.run_dir / LOSS_LOG, "".join(json.dumps(r) + "\n" for r in rows))
        else:
            if self.average is not None:  # the weights the run starts from (a warm start's, loaded after __init__)
                self.average.load_state_dict(ckpt.unwrap(self.model).state_dict())
            if self.ctx.is_main:
                atomic_write_json(self.run_dir / ckpt.CONFIG_FILE, self.config)
                atomic_write_text(self.run_dir / LOSS_LOG, "")
        barrier(self.ctx)
        return self.step

    def _previous_hint(self) -> str:
        """Where the checkpoint before the last is, for the message refusing a damaged one ("" where there is none)."""
        prev = self.run_dir / ckpt.PREVIOUS_FILE
        try:
            step = ckpt.load_meta(prev).get("step")
        except ckpt.CheckpointError:
            return ""
        return (f"; the checkpoint before it (step {step}) is kept in {prev}: move it onto "
                f"{ckpt.CHECKPOINT_FILE} to resume from there")

    def _check_folder(self, resume: bool) -> None:
        if self.run_dir.is_dir():  # temporary files of a write that a crash (kill -9) interrupted: never the checkpoint
            for debris in self.run_dir.glob(".*.tmp*"):
                debris.unlink(missing_ok=True)
        if resume:
            if not self.checkpoint_path.exists():
                raise ckpt.CheckpointError(f"{self.run_dir}: nothing to resume (no {ckpt.CHECKPOINT_FILE})")
            return
        if self.checkpoint_path.exists():
            raise RsmtError(f"{self.run_dir} already holds a run: pass --resume to continue it, or choose another --out")
        if self.run_dir.exists() and not self.run_dir.is_dir():
            raise RsmtError(f"{self.run_dir}: exists and is not a folder")
        self.run_dir.mkdir(parents=True, exist_ok=True)

    def save(self) -> None:
        """Checkpoint + model file at the current step (rank 0 writes; all ranks wait for it)."""
        error = None
        if self.ctx.is_main:
            extra = {"wall_time_s": self.wall_time, "loss": self.last_loss, "world_size": self.ctx.world_size}
            try:
                ckpt.save_checkpoint(self.checkpoint_path, model=self.model, step=self.step, config=self.config,
                                     optimizer=self.optimizer, extra=extra, average=self.average,
                                     keep=self.run_dir / ckpt.PREVIOUS_FILE)
                ckpt.save_model(self.run_dir, self.model if self.average is None else self.average, self.config)
            except RsmtError as e:  # a full disk: the last good checkpoint is intact, --resume continues from it
                error = ckpt.CheckpointError(f"saving step {self.step}: {e}; --resume continues from the last "
                                             "checkpoint saved")
        if broadcast_flag(error is not None, self.ctx):  # every rank stops, none waits for rank 0 forever
            raise error or ckpt.CheckpointError(f"{self.run_dir}: rank 0 could not save step {self.step}")
        barrier(self.ctx)

    def fit(self, batch_at: Callable[[int], Any], loss_fn: Callable[[torch.nn.Module, Any], torch.Tensor],
            until: int) -> dict:
        """Update until ``until`` updates have been done in total; returns the step, last loss and wall time."""
        log = open(self.run_dir / LOSS_LOG, "a", buffering=1) if self.ctx.is_main else None  # a row per line
        self.tb = _tensorboard(self.run_dir) if self.ctx.is_main else None
        bar = tqdm(total=until, initial=self.step, desc=self.desc, unit="step", dynamic_ncols=True,
                   disable=not self.ctx.is_main, mininterval=1.0 if sys.stderr.isatty() else 30.0)  # a log file too
        self.model.train()
        # Gradients through the attention's softmax reach denormal floats, which x86 cores compute up to ~100x slower;
        # flushing them to zero changes the loss by far less than float32 rounding does. The setting is the thread's,
        # so the caller's comes back after the loop (code after an in-process run may need denormals).
        flushed_before = rsmt.cpu.denormals_flushed()
        if self.ctx.device.type == "cpu":
            torch.set_flush_denormal(True)
        t0, ema = time.perf_counter(), None
        stop = _StopRequest()
        try:
            while self.step < until:
                lr = self.lr_at(self.step)
                for g in self.optimizer.param_groups:
                    g["lr"] = lr * g.get("lr_scale", 1.0)
                batch = batch_at(self.step)
                self.optimizer.zero_grad(set_to_none=True)
                with torch.autocast(self.ctx.device.type, dtype=torch.bfloat16, enabled=self.bf16):
                    loss = loss_fn(self.model, batch)
                loss.backward()
                if self.grad_clip is not None:
                    torch.nn.utils.clip_grad_norm_(self.model.parameters(), self.grad_clip)
                self.optimizer.step()
                if self.average is not None:
                    self._update_average()
                self.step += 1
                self.last_loss = float(all_reduce_mean(loss.detach(), self.ctx))
                if not math.isfinite(self.last_loss):
                    raise RsmtError(f"training diverged: loss is {self.last_loss} at step {self.step}")
                ema = self.last_loss if ema is None else 0.98 * ema + 0.02 * self.last_loss
                if log:
                    log.write(json.dumps({"step": self.step, "loss": self.last_loss, "lr": lr}) + "\n")
                if self.tb:
                    self.tb.add_scalar("train/loss", self.last_loss, self.step)
                    self.tb.add_scalar("train/lr", lr, self.step)
                bar.update(1)
                bar.set_postfix(loss=f"{ema:.4g}", lr=f"{lr:.2e}", refresh=False)
                if broadcast_flag(stop.asked, self.ctx):  # SIGTERM/SIGINT (e.g. `timeout`): save, then stop
                    self.wall_time += time.perf_counter() - t0
                    if log:
                        log.flush()
                    self.save()
                    raise TrainingStopped(f"{self.run_dir}: stopped by {stop.asked or 'a signal to rank 0'} at step {self.step}; the "
                                          "checkpoint is saved, --resume continues")
                if self.step % self.checkpoint_every == 0 or self.step == until:
                    self.wall_time += time.perf_counter() - t0
                    t0 = time.perf_counter()
                    if log:
                        self._evaluate(log)
                        log.flush()
                    self.save()
        finally:
            torch.set_flush_denormal(flushed_before)
            stop.restore()
            bar.close()
            if log:
                log.close()
            if self.tb:
                self.tb.close()
        return {"step": self.step, "loss": self.last_loss, "wall_time_s": round(self.wall_time, 3)}

    @torch.no_grad()
    def _update_average(self) -> None:
        module = ckpt.unwrap(self.model)
        for a, w in zip(self.average.parameters(), module.parameters()):
            a.lerp_(w, 1.0 - self.ema)
        for a, w in zip(self.average.buffers(), module.buffers()):
            a.copy_(w)

    def _evaluate(self, log) -> None:
        if self.evaluate is None:
            return
        module = ckpt.unwrap(self.model)
        module.eval()
        with torch.no_grad():
            row = self.evaluate(module)
            if self.average is not None:  # the average is what the run delivers; the raw weights' row beside it
                row = {**self.evaluate(self.average), **{f"raw_{k}": v for k, v in row.items()}}
        module.train()
        log.write(json.dumps({"step": self.step, **row}) + "\n")
        if self.tb:
            for k, v in row.items():
                if isinstance(v, (int, float)):
                    self.tb.add_scalar(f"val/{k}", v, self.step)


def options_predating(saved: dict, config: dict) -> dict:
    """``config`` for resuming a checkpoint saved with config ``saved``: a training option that the checkpoint's config
    lacks (the run predates it) and that is asked at its off value (0, False, "") is left out, so that the config check
    passes; any other difference still fails it."""
    old, new = saved.get("train"), config.get("train")
    if not isinstance(old, dict) or not isinstance(new, dict):
        return config
    return {**config, "train": {k: v for k, v in new.items() if k in old or v not in (0, 0.0, False, "")}}


def validation_means(batches, device, losses) -> dict:
    """Window-weighted means of ``losses(batch)`` (a dict of scalars) over validation batches, keys ``val_*``."""
    sums, n = {}, 0
    for b in batches:
        for k, v in losses(b.to(device)).items():
            sums[k] = sums.get(k, 0.0) + float(v) * len(b.style)
        n += len(b.style)
    return {f"val_{k}": round(v / n, 6) for k, v in sums.items()}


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


def run(trainer: Trainer, batch_at, objective, resume: bool, until: int, out) -> dict | None:
    """Start or resume, train to ``until`` updates; rank 0 returns the result with the last validation row."""
    trainer.start(resume)
    if trainer.step >= until:
        raise RsmtError(f"{out}: already trained for {trainer.step} steps (asked for {until})")
    result = trainer.fit(batch_at, objective, until)
    if not trainer.ctx.is_main:
        return None
    rows = [r for r in read_loss_log(Path(out) / LOSS_LOG) if any(k.startswith("val_") for k in r)]
    result["validation"] = rows[-1] if rows else None
    return result
