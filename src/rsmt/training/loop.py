"""The training loop every model shares (:class:`Trainer`, :func:`run`): progress bar, loss log, checkpoints and
``--resume``, a clean stop on SIGTERM, validation means. The settings are :mod:`rsmt.training.config`'s, the schedules
:mod:`rsmt.training.schedules`', the run folder's files :mod:`rsmt.training.run_folder`'s; model files and
checkpoints are :mod:`rsmt.checkpoint`'s.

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

import torch
from tqdm import tqdm

import rsmt.cpu
from rsmt import checkpoint as ckpt
from rsmt.errors import RsmtError
from rsmt.io import atomic_write_json, atomic_write_text
from rsmt.training.distributed import DistContext, all_reduce_mean, barrier, broadcast_flag
from rsmt.training.run_folder import LOSS_LOG, _tensorboard, options_predating, read_loss_log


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


def validation_means(batches, device, losses) -> dict:
    """Window-weighted means of ``losses(batch)`` (a dict of scalars) over validation batches, keys ``val_*``."""
    sums, n = {}, 0
    for b in batches:
        for k, v in losses(b.to(device)).items():
            sums[k] = sums.get(k, 0.0) + float(v) * len(b.style)
        n += len(b.style)
    return {f"val_{k}": round(v / n, 6) for k, v in sums.items()}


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
