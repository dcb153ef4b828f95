"""``rsmt train sampler``: the style motion sampler on a frozen manifold (docs/design.md §4.5).

Each update: a single-style batch of 61-frame windows with a style clip (120 frames, same style, another window) per
sample; frames 0–9 are context (the LSTM is warmed up on them with ground truth), then L ~ U{20..L_max} frames are
generated fully autoregressively, L_max ramping from 20 to 40 over the first ``ramp_fraction`` of the updates; the
last generated frame is the target. Losses: L1 on positions (/ mean bone length) and 6D over the generated frames, extra L1 on the target
frame, MSE on P̂, Â, F̂ and on the updated phase (0.5 each), foot contact 0.01. Adam (amsgrad, betas 0.5/0.9), lr 1e-3
with a linear decay over the last half; the manifold is frozen. The controls options (style swaps and switches,
moved targets, time warps, the style term, style dropout; all off by default) change some rows of each batch
(:mod:`rsmt.training.controls`, docs/design.md §4.6); ``--init`` starts from a trained sampler's weights.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch

from rsmt import checkpoint as ckpt
from rsmt.data.cache import load_cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.data.constants import STYLE_FRAMES
from rsmt.errors import DataError
from rsmt.models.cores import DEFAULT_CORE, core_spec
from rsmt.models.manifold import PhaseManifold
from rsmt.models.sampler import SamplerConfig, StyleSampler
from rsmt.training.config import RolloutTrainConfig, option
from rsmt.training.controls import (
    foot_skate,
    generated_style_features,
    ground,
    height_contacts,
    load_style_model,
    move_targets,
    pace_switches,
    style_distance,
    swap_style_clips,
    time_warp,
    turn_targets,
    window_paces,
)
from rsmt.training.distributed import cleanup, init_distributed, wrap_model
from rsmt.training.loop import Trainer, bf16_on, run, validation_means
from rsmt.training.manifold import skeleton_ops
from rsmt.training.manifold_data import Batch, WindowData
from rsmt.training.run_folder import init_record, warm_start_files
from rsmt.training.schedules import rollout_lr, step_seed

PHASE_TERMS = ("phase_hat", "amplitude", "frequency", "phase")
SPEED_UP = 0.7  # share of the time-warped rows that are sped up (the rest slowed down)


@dataclass
class SamplerTrainConfig(RolloutTrainConfig):
    min_length: int = 20
    max_length: int = 40
    ramp_fraction: float = 0.4  # L_max goes from min_length to max_length over this part of the updates
    target_weight: float = 1.0
    phase_weight: float = 0.5
    contact_weight: float = 0.01
    val_windows: int = 128
    val_length: int = 30
    # the batch has one style, so style_clips only thins the clips' variety
    style_clips: int = option(0, "distinct style clips per batch, each shared by batch-size / N windows of the batch's "
                              "style (0: one per window; fewer is faster, see benchmarks/train_speed.py)", "non-negative")
    # the controls (rsmt.training.controls, docs/design.md §4.6); all off by default
    style_swap: float = option(0.0, "share of each batch's style clips replaced by a clip of another style (scored by "
                               "target, contact and the style term)", "share", "SHARE")
    switch_fraction: float = option(0.0, "share of the swapped windows that switch into the clip's style: frames after "
                                    "the context from a phase-matched window of that style, cross-faded in", "share",
                                    "SHARE")
    move_fraction: float = option(0.0, "share of the other windows whose target's offset from the context is scaled by "
                                  "d in --move-range (d = 1: unmoved)", "share", "SHARE")
    move_min: float = -1.0  # the target's offset from the last context root is scaled by d ~ U(move_min, move_max)
    move_max: float = 2.0  # (d = 1: unmoved; the benchmark's Table 3 asks d = 2 and d = -1); both: --move-range
    move_target_weight: float = option(1.0, "the target-frame loss of a moved window, times this", "non-negative")
    turn_fraction: float = option(0.0, "share of the moved windows also turned: the frames after the context turned "
                                  "about the last context root by up to --turn-max degrees (the target lies and faces "
                                  "further round)", "share", "SHARE")
    turn_max: float = option(180.0, "the largest turn of a turned window, degrees", "degrees", "DEG")
    warp_fraction: float = option(0.0, "share of the other windows replayed faster or slower (speed 0.5 to 2), for "
                                  "durations", "share", "SHARE")
    warp_top: float = option(0.0, "share of the sped-up rows at the top speed: all the crop's captured frames (40 after "
                             "the context) in the L generated ones, as the benchmark's dt = L/40 asks", "share", "SHARE")
    warp_ease: bool = option(False, "eased time warps (rsmt.training.controls.time_warp): from the context's speed up "
                             "and back down to the target's captured speed (the target keeps its velocity, as at "
                             "inference), instead of one speed throughout")
    pace_switch: float = option(0.0, "share of the other windows switched, after the context, into a window of their "
                                "style that walks about twice as fast (cross-faded truth): a faster gait for shorter "
                                "durations", "share", "SHARE")
    short_fraction: float = option(0.0, "share of the updates at the shortest length (20 frames), the only one where "
                                   "the top speed is 2, as the benchmark's dt = 0.5 asks (the others' lengths are "
                                   "uniform up to the ramped maximum)", "share", "SHARE")
    style_weight: float = option(0.0, "weight of the style term (a frozen style classifier's statistics)",
                                 "non-negative")
    skate_weight: float = option(0.0, "weight of the foot-skate term (generated feet's speed where their own height "
                                 "says contact)", "non-negative")
    skate_lift: float = option(0.0, "the skate term also lifts a foot that moves near the floor (a gradient to its "
                               "height, times W), so that it steps rather than slides", "non-negative", "W")
    skate_lift_band: bool = option(False, "lift only a foot in the band above its contact height, not one at or "
                                   "under it")
    ground_weight: float = option(0.0, "weight of the ground term (the lowest generated foot's distance from its "
                                  "contact height)", "non-negative")
    style_model: str = option("", "the frozen style classifier of the style term (default: the bundled one; never "
                              "the judge)", None, "RUN")
    unseen_takes: float = option(0.0, "also train on every other take of the unseen split's styles (recorded as "
                                 "fitted_takes; the benchmark leaves their windows out), drawing this share of the "
                                 "batches from them", "share", "SHARE")


def load_manifold(folder: str | Path, cache=None) -> tuple[PhaseManifold, dict]:
    """A trained manifold from its run/model folder (config.json + model.safetensors)."""
    model, config = ckpt.load(folder, "manifold")
    if cache is not None and config["skeleton"]["names"] != cache.meta["skeleton"]["names"]:
        raise ckpt.CheckpointError(f"{folder}: manifold was trained on another skeleton than the cache {cache.root}")
    return model, {**config, "digest": model.weights_digest}


class SamplerObjective:
    """The sampler's losses; with the controls fields of :class:`SamplerTrainConfig` set, also style-swap rows, moved
    targets and the style term (:mod:`rsmt.training.controls`)."""

    def __init__(self, ops, spec, t: SamplerTrainConfig, dt: float, style_model=None):
        self.ops, self.spec, self.t, self.dt, self.style_model = ops, spec, t, dt, style_model
        P = spec.position_joints
        self.feet = [P.index(j) for j in spec.feet]
        self.feet_all = list(spec.feet)

    def length_at(self, step: int) -> int:
        t = self.t
        hi = t.min_length + (t.max_length - t.min_length) * min(1.0, step / max(1.0, t.ramp_fraction * t.steps))
        rng = np.random.default_rng([t.seed, step, 11])
        if t.short_fraction > 0 and rng.random() < t.short_fraction:
            return t.min_length
        return int(rng.integers(t.min_length, int(round(hi)) + 1))

    def rollout(self, model, b: Batch, length: int, noise: bool = True, keep_attention: bool = False, pos=None,
                vel=None):
        """Context warm-up then ``length`` generated frames (through the module's forward, so DDP syncs)."""
        r = model(b.style_clip, b.pos if pos is None else pos, b.vel if vel is None else vel, b.rot6d, b.phase,
                  length, noise, keep_attention)
        r["positions"] = self.ops.full_positions(r["pos"], r["rot6d"])
        return r

    def augment(self, b: Batch, length: int):
        """The controls' rows of a training batch (:mod:`rsmt.training.controls`): (the batch with its time-warped
        rows, pos / vel / positions with the moved rows' targets, the swapped rows (B,), the moved rows (B,))."""
        B, dev, t = b.pos.shape[0], b.pos.device, self.t
        swap = torch.zeros(B, dtype=torch.bool, device=dev) if b.swap is None else b.swap.to(dev)
        warped = moved = torch.zeros_like(swap)
        if t.warp_fraction > 0:  # before the moves: a moved row is never warped
            warped = (torch.rand(B, device=dev) < t.warp_fraction) & ~swap
            top = min(2.0, (b.pos.shape[1] - CONTEXT) / length)
            # speed-ups (shorter durations) in SPEED_UP of the warped rows, slow-downs in the rest
            u, up = torch.rand(B, device=dev), torch.rand(B, device=dev) < SPEED_UP
            u = torch.where(up & (torch.rand(B, device=dev) < t.warp_top), torch.ones_like(u), u)  # sped-up rows only
            speed = torch.where(up, 1.0 + (top - 1.0) * u, 0.5 + 0.5 * u)
            b = time_warp(b, torch.where(warped, speed, torch.ones_like(speed)), length if t.warp_ease else None)
        pos, vel, positions = b.pos, b.vel, b.positions
        if t.move_fraction > 0:
            moved = (torch.rand(B, device=dev) < t.move_fraction) & ~swap & ~warped
            d = t.move_min + (t.move_max - t.move_min) * torch.rand(B, device=dev)
            if t.turn_fraction > 0:  # turned before the move, so that the move scales the turned offset
                turned = moved & (torch.rand(B, device=dev) < t.turn_fraction)
                theta = torch.deg2rad(t.turn_max * (2 * torch.rand(B, device=dev) - 1))
                b = turn_targets(b, length, turned, theta)
            pos, vel, positions = move_targets(b, length, moved, d)
        return b, pos, vel, positions, swap, moved

    def losses(self, model, b: Batch, length: int, noise: bool = True) -> dict[str, torch.Tensor]:
        B = b.pos.shape[0]
        if model.training:
            b, pos, vel, positions, swap, moved = self.augment(b, length)
        else:  # validation: plain windows
            pos, vel, positions = b.pos, b.vel, b.positions
            swap = moved = torch.zeros(B, dtype=torch.bool, device=b.pos.device)
        plain = (~swap & ~moved).to(b.pos.dtype)
        moved_f, swap_f = moved.to(b.pos.dtype), swap.to(b.pos.dtype)
        r = self.rollout(model, b, length, noise, pos=pos, vel=vel)
        sl = slice(CONTEXT, CONTEXT + length)
        L = self.ops.mean_bone_length
        gt_pos, gt_rot, gt_phase = positions[:, sl], b.rot6d[:, sl], b.phase[:, sl]
        row = lambda x: x.flatten(1).mean(1)  # noqa: E731  per-row means
        per = lambda x, w: (x * w).sum() / B  # noqa: E731  a row term counted on the rows w, over the whole batch
        pos_err = (r["positions"] - gt_pos).abs() / L
        rel_err = ((r["positions"] - r["positions"][:, :, :1]) - (gt_pos - gt_pos[:, :, :1])).abs() / L
        rot_err = (r["rot6d"] - gt_rot).abs()
        speed2 = (r["vel"][:, :, self.feet] ** 2).sum(-1)
        contacts = b.contacts[:, sl]
        if swap.any():  # no captured motion for these rows: contacts from the generated feet's heights
            own = height_contacts(r["positions"][:, :, self.feet_all], positions[:, sl][:, :, self.feet_all],
                                  contacts).detach()
            contacts = torch.where(swap[:, None, None], own, contacts)
        parts = {
            "pos": per(row(pos_err), plain) + per(row(rel_err), moved_f), "rot": per(row(rot_err), 1 - swap_f),
            "target": ((row(pos_err[:, -1]) + row(rot_err[:, -1])) *
                       (1 + (self.t.move_target_weight - 1) * moved_f)).mean(),
            "contact": row(contacts * speed2).mean() / L ** 2,
            "pos_cm": per(row((r["positions"] - gt_pos).norm(dim=-1)), plain) / plain.mean().clamp_min(1e-6),
            "last_cm": (r["positions"][:, -1] - gt_pos[:, -1]).norm(dim=-1).mean(),
        }
        sampler = ckpt.unwrap(model)
        if sampler.cfg.use_phase:  # the w/o-phase ablation predicts no phase and has no phase losses
            scale = sampler.manifold.phase_scale  # phase errors in units of each channel's mean amplitude
            sv = scale.repeat_interleave(2)
            gt_amp = gt_phase.reshape(*gt_phase.shape[:-1], -1, 2).norm(dim=-1)
            parts.update({
                "phase_hat": per(row(((r["phase_hat"] - gt_phase) / sv).pow(2)), plain),
                "amplitude": per(row(((r["amplitude"] - gt_amp) / scale).pow(2)), plain),
                "frequency": per(row((r["frequency"] - b.frequency[:, sl]).pow(2)), plain),
                "phase": per(row(((r["phase"] - gt_phase) / sv).pow(2)), plain),
            })
        if self.t.skate_weight > 0:
            parts["skate"] = foot_skate(r["positions"][:, :, self.feet_all], positions[:, :, self.feet_all],
                                        b.contacts, length, self.t.skate_lift, self.t.skate_lift_band) / L
        if self.t.ground_weight > 0:
            parts["ground"] = ground(r["positions"][:, :, self.feet_all], positions[:, :, self.feet_all],
                                     b.contacts, length) / L
        if self.style_model is not None and self.t.style_weight > 0:
            gen = generated_style_features(r["positions"], r["rot6d"], positions[:, CONTEXT - 1],
                                           b.rot6d[:, CONTEXT - 1], self.spec)
            start = int(np.random.default_rng([self.t.seed, b.step, 13]).integers(0, b.style_clip.shape[1] - length + 1))
            dist = style_distance(self.style_model, gen, b.style_clip[:, start:start + length])
            parts["style"] = dist.mean()
            if swap.any():
                parts["style_swapped"] = (dist * swap_f).sum() / swap_f.sum()
        return parts

    def total(self, parts: dict) -> torch.Tensor:
        t = self.t
        phase = sum(parts[k] for k in PHASE_TERMS if k in parts)
        style = t.style_weight * parts["style"] if "style" in parts else 0.0
        skate = t.skate_weight * parts["skate"] if "skate" in parts else 0.0
        ground_ = t.ground_weight * parts["ground"] if "ground" in parts else 0.0
        return parts["pos"] + parts["rot"] + t.target_weight * parts["target"] + t.phase_weight * phase + \
            t.contact_weight * parts["contact"] + style + skate + ground_

    def __call__(self, model, b: Batch) -> torch.Tensor:
        return self.total(self.losses(model, b, self.length_at(b.step)))


class SamplerData(WindowData):
    """Windows of ``CONTEXT + max_length`` frames plus a same-style style clip per sample."""

    def __init__(self, cache, split: str, t: SamplerTrainConfig, style_split: str | None = None, extra=()):
        super().__init__(cache, split, CONTEXT + t.max_length, extra=extra, extra_share=t.unseen_takes)
        if "phase_velocity" not in cache.arrays:
            raise DataError(f"{cache.root}: cache has no phase frequencies; rerun `rsmt label-phase`")
        styles = self.style_windows(style_split or split)
        fallback = self.style_windows("train")
        self.style_starts = {s: styles.get(s, fallback.get(s)) for s in self.style_names}
        self.paces = None  # each window's root ground speed, for pace switches (computed when first asked)
        missing = [s for s, v in self.style_starts.items() if v is None or len(v) == 0]
        if missing:
            raise DataError(f"{cache.root}: no {STYLE_FRAMES}-frame style clip for style {missing[0]!r}")

    def with_style(self, b: Batch, rng: np.random.Generator | None, clips: int = 0) -> Batch:
        """A style clip of each window's style (the first of the style when ``rng`` is None); with ``clips`` > 0 (a
        single-style batch) ``clips`` clips, window i reading clip i // (B / clips) (:meth:`StyleSampler.prepare`)."""
        styles = b.style if not clips else b.style[:clips]
        starts = np.array([self.style_starts[s][0 if rng is None else rng.integers(len(self.style_starts[s]))]
                           for s in styles])
        b.style_clip = self.style_clips(starts)
        return b

    def gather(self, windows, crop_starts, step: int = 0) -> Batch:
        b = super().gather(windows, crop_starts, step)
        frames = (self.window_start[windows] + crop_starts)[:, None] + np.arange(self.crop)
        b.frequency = torch.as_tensor(self.cache.arrays["phase_velocity"][frames], dtype=torch.float32)
        return b

    def train_batch(self, step, batch_size, seed, rank=0, style_clips: int = 0, style_swap: float = 0.0,
                    style_switch: float = 0.0, pace_switch: float = 0.0):
        b = super().train_batch(step, batch_size, seed, rank)
        if style_clips and batch_size % style_clips:
            raise DataError(f"batch size {batch_size} is not a multiple of style_clips={style_clips}")
        b = self.with_style(b, np.random.default_rng([seed, step, rank, 3]), style_clips)
        if style_swap > 0:
            swap_style_clips(self, b, np.random.default_rng([seed, step, rank, 5]), style_clips, style_swap,
                             style_switch)
        if pace_switch > 0:
            if self.paces is None:
                self.paces = window_paces(self)
            pace_switches(self, b, np.random.default_rng([seed, step, rank, 7]), pace_switch)
        return b

    def fixed_batches(self, batch_size, limit=None):
        for b in super().fixed_batches(batch_size, limit):
            yield self.with_style(b, None)


def run_config(cache, model: StyleSampler, t: SamplerTrainConfig, manifold_cfg: dict, manifold_run: str) -> dict:
    return {"kind": "sampler", "model": model.cfg.to_json(), "train": asdict(t),
            "manifold": {"model": manifold_cfg["model"], "digest": manifold_cfg["digest"], "run": str(manifold_run)},
            "skeleton": cache.meta["skeleton"], "spec": cache.meta["spec"], "dataset": cache.meta["dataset"],
            "styles": cache.meta["styles"], "phase_model": _phase_source(cache)}


def _phase_source(cache) -> str | None:
    """The phase model folder the cache was labelled with (``rsmt label-phase --phase``); None for the bundled one.
    The transition engine labels its clips with the same model."""
    source = cache.meta.get("phase_model") or cache.meta.get("phase", {}).get("source")
    return None if source in (None, "bundled") else str(source)


def build_sampler(cache, manifold: PhaseManifold, size: str, use_attention: bool,
                  style_dropout: float = 0.0, core: str = DEFAULT_CORE) -> StyleSampler:
    spec = cache.spec
    cfg = SamplerConfig.preset(size, use_attention=use_attention, use_phase=manifold.cfg.use_phase,
                               style_dropout=style_dropout, core=core,
                               num_joints=spec.skeleton.num_joints,
                               num_position_joints=len(spec.position_joints),
                               style_features=int(cache.stats["style_mean"].shape[0]), latent=manifold.cfg.latent,
                               fps=cache.fps)
    return StyleSampler(cfg, manifold, {k: cache.stats[k] for k in ("style_mean", "style_std")})


def warm_start(model: StyleSampler, init: str | Path, config: dict, manifold_chain: list[str]) -> dict:
    """Load a trained sampler's weights (``init``: its run or model folder) into ``model`` before the first update
    (:func:`~rsmt.training.run_folder.warm_start_files`). Its manifold must be this run's or one this run's manifold was
    continued from (``manifold_chain``: the digests of the manifold's ``--init`` chain), so a sampler can follow its
    manifold's longer training. Returns the record for ``config["init"]``."""
    free = ("style_dropout",)  # a run may add style dropout to a sampler trained without: its null style starts at 0
    icfg, state, record = warm_start_files(init, config, free, SamplerConfig)
    if icfg["manifold"]["digest"] not in [config["manifold"]["digest"], *manifold_chain]:
        raise ckpt.CheckpointError(f"{init}: trained on another manifold than --manifold (nor one it was continued "
                                   "from)")
    if model.has_null_style and "null_style" not in state:
        state = {**state, "null_style": model.null_style.detach().clone()}
    elif not model.has_null_style:
        state = {k: v for k, v in state.items() if k != "null_style"}
    ckpt.load_weights(model, state, str(init))
    return record


def init_chain(config: dict) -> list[str]:
    """The weight digests of a run's ``--init`` chain, nearest first (as far as its records go; a bundled model's
    with its source run's)."""
    out, rec = [], config.get("init")
    while isinstance(rec, dict):
        out += [rec["digest"], *([rec["source_digest"]] if "source_digest" in rec else [])]
        rec = rec.get("init")
    return out


def sampler_session(data: str, manifold_run: str, out: str, size: str = "small", use_attention: bool = True,
                    device: str | None = None, overrides: dict | None = None, ctx=None, validate: bool = True,
                    init: str | dict | None = None, style_dropout: float = 0.0, core: str = DEFAULT_CORE):
    """Everything one sampler training run needs: (trainer, batch_at, objective, config). ``overrides``: fields of
    :class:`SamplerTrainConfig` (steps, batch_size, lr, seed, checkpoint_every, style_clips, ...); ``init``: a trained
    sampler to start from (:func:`warm_start`); ``core``: the recurrent core (:data:`rsmt.models.cores.CORES`)."""
    core_spec(core)  # an unknown core fails before the data loads
    ctx = ctx or init_distributed(device)
    t = SamplerTrainConfig(**(overrides or {}))
    t.bf16 = bf16_on(t.bf16, ctx)  # the config records what ran
    torch.manual_seed(t.seed)
    cache = load_cache(data)
    manifold, mcfg = load_manifold(manifold_run, cache)
    extra = cache.unseen_takes() if t.unseen_takes > 0 else []
    if t.unseen_takes > 0 and not extra:
        raise DataError(f"{cache.root}: --unseen-takes, but the cache has no unseen-split takes of a style it does "
                        "not train on")
    train = SamplerData(cache, "train", t, extra=extra)
    val = None
    if validate:
        try:
            val = SamplerData(cache, "test", t)
        except DataError:
            pass
    model = build_sampler(cache, manifold, size, use_attention, style_dropout, core)
    config = run_config(cache, model, t, mcfg, manifold_run)
    if extra:
        config["fitted_takes"] = cache.take_names(extra)
    if isinstance(init, dict):  # a resumed warm-started run: the checkpoint holds the weights, keep the record
        config["init"] = init
    elif init is not None:
        config["init"] = warm_start(model, init, config, init_chain(mcfg))
    ops = skeleton_ops(cache).to(ctx.device)
    ddp = wrap_model(model, ctx)
    opt = torch.optim.Adam(model.trainable_parameters(), lr=t.lr, betas=(0.5, 0.9), amsgrad=True)
    style_model = load_style_model(t.style_model, cache.meta["skeleton"]["names"], ctx.device) \
        if t.style_weight > 0 else None
    objective = SamplerObjective(ops, cache.spec, t, 1.0 / cache.fps, style_model)
    steps_per_epoch = max(1, len(train) // (t.batch_size * ctx.world_size))

    def batch_at(step):
        torch.manual_seed(step_seed(t.seed, step, ctx.rank))  # dropout and sampling noise resume exactly
        return train.train_batch(step, t.batch_size, t.seed, ctx.rank, t.style_clips, t.style_swap,
                                 t.switch_fraction, t.pace_switch).to(ctx.device)

    def evaluate(module):
        return validation_means(val.fixed_batches(32, t.val_windows), ctx.device,
                                lambda b: objective.losses(module, b, t.val_length, noise=False))

    trainer = Trainer(out, ddp, opt, config=config, lr_at=lambda s: rollout_lr(s, t), ctx=ctx,
                      checkpoint_every=t.checkpoint_every or steps_per_epoch, grad_clip=t.grad_clip,
                      evaluate=evaluate if val is not None else None, bf16=t.bf16, ema=t.ema,
                      desc=f"sampler[{size}{'' if core == DEFAULT_CORE else ', ' + core}"
                           f"{'' if use_attention else ', no ATN'}"
                           f"{'' if model.cfg.use_phase else ', no phase'}]")
    return trainer, batch_at, objective, t


def train_sampler(data: str, manifold_run: str, out: str, size: str = "small", use_attention: bool = True,
                  resume: bool = False, max_steps: int | None = None, device: str | None = None,
                  overrides: dict | None = None, init: str | None = None,
                  style_dropout: float = 0.0, core: str = DEFAULT_CORE) -> dict | None:
    ctx = init_distributed(device)
    init = init_record(out, init, resume)
    try:
        trainer, batch_at, objective, t = sampler_session(data, manifold_run, out, size, use_attention, device,
                                                          overrides, ctx, init=init,
                                                          style_dropout=style_dropout, core=core)
        return run(trainer, batch_at, objective, resume, t.steps if max_steps is None else max_steps, out)
    finally:
        cleanup()
