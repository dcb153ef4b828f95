"""``rsmt train manifold``: autoregressive training of the phase manifold (docs/design.md §3.4).

Each update: a single-style batch of random 25-frame crops of 61-frame windows; frames 0–1 seed a fully autoregressive
rollout; positions of rotation-represented joints are recomputed by FK; with probability 0.1 (always at validation)
bones are projected back to their lengths and the 6D re-orthonormalised. Loss = MSE(positions / mean bone length)
+ MSE(6D) + 0.001·KL + 0.1·foot contact (predicted foot speed where the ground truth is in contact; on after the first
epoch). Adam (amsgrad, betas 0.5/0.9), lr 1e-3 constant then linear decay to 1e-5, gradient clip 1.0.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import torch

from rsmt import checkpoint as ckpt
from rsmt.data.cache import load_cache
from rsmt.errors import DataError
from rsmt.models.manifold import ManifoldConfig, PhaseManifold, SkeletonOps
from rsmt.motion import quat
from rsmt.training.config import RolloutTrainConfig
from rsmt.training.distributed import cleanup, init_distributed, wrap_model
from rsmt.training.loop import Trainer, bf16_on, run, validation_means
from rsmt.training.manifold_data import Batch, WindowData
from rsmt.training.run_folder import init_record, warm_start_files
from rsmt.training.schedules import rollout_lr, step_seed


@dataclass
class ManifoldTrainConfig(RolloutTrainConfig):
    crop: int = 25
    kl_weight: float = 0.001
    contact_weight: float = 0.1
    bone_projection_prob: float = 0.1
    val_windows: int = 256


class ManifoldObjective:
    """The rollout losses; ``ops`` does FK for rotation-represented joints and the bone projection."""

    def __init__(self, ops: SkeletonOps, spec, t: ManifoldTrainConfig, steps_per_epoch: int):
        self.ops, self.t, self.steps_per_epoch = ops, t, steps_per_epoch
        P = spec.position_joints
        self.feet = [P.index(j) for j in spec.feet]  # feet are position-represented

    def rollout(self, model, b: Batch, project: bool, sample: bool = True):
        pos, vel, rot6d, kl = model(b.pos, b.vel, b.rot6d, b.phase, sample=sample)
        positions = self.ops.full_positions(pos, rot6d)
        if project:
            positions = self.ops.project_bones(positions)
            rot6d = quat.orthonormalize_6d(rot6d)
        return positions, vel, rot6d, kl

    def losses(self, model, b: Batch, project: bool, sample: bool = True) -> dict[str, torch.Tensor]:
        positions, vel, rot6d, kl = self.rollout(model, b, project, sample)
        L = self.ops.mean_bone_length
        gt_pos, gt_rot = b.positions[:, 2:], b.rot6d[:, 2:]
        contact = b.contacts[:, 2:]
        foot_speed2 = (vel[:, :, self.feet] ** 2).sum(-1)  # (B, T, 4)
        return {"pos": ((positions - gt_pos) / L).pow(2).mean(), "rot": (rot6d - gt_rot).pow(2).mean(),
                "kl": kl, "contact": (contact * foot_speed2).mean() / L ** 2,
                "pos_cm": (positions - gt_pos).norm(dim=-1).mean()}

    def __call__(self, model, b: Batch) -> torch.Tensor:
        rng = np.random.default_rng([self.t.seed, b.step, 7])
        parts = self.losses(model, b, project=bool(rng.random() < self.t.bone_projection_prob))
        contact_on = b.step >= self.steps_per_epoch
        return parts["pos"] + parts["rot"] + self.t.kl_weight * parts["kl"] + \
            (self.t.contact_weight * parts["contact"] if contact_on else 0.0)


def build_model(cache, size: str, use_phase: bool) -> PhaseManifold:
    spec = cache.spec
    cfg = ManifoldConfig.preset(size, use_phase=use_phase, num_joints=spec.skeleton.num_joints,
                                num_position_joints=len(spec.position_joints))
    stats = {"phase_scale": phase_scale(cache)}
    stats |= {k: cache.stats[k] for k in ("rel_pos_mean", "rel_pos_std", "velocity_mean", "velocity_std", "rot6d_mean", "rot6d_std")}
    return PhaseManifold(cfg, stats)


def phase_scale(cache) -> np.ndarray:
    """(M,) mean amplitude of each phase channel's vector over the labelled train frames."""
    train = np.zeros(len(cache.arrays["phase_valid"]), dtype=bool)
    for i in cache.clip_indices("train"):
        train[cache.clip_frames(i)] = True
    v = cache.arrays["phase_vector"][train & cache.arrays["phase_valid"].astype(bool)]
    return np.linalg.norm(v.reshape(len(v), -1, 2), axis=-1).mean(0)


def skeleton_ops(cache) -> SkeletonOps:
    sk = cache.skeleton
    return SkeletonOps(sk.parents, sk.offsets, cache.spec.position_joints)


def run_config(cache, model: PhaseManifold, t: ManifoldTrainConfig) -> dict:
    """Everything needed to rebuild the model and use it: saved as config.json beside the weights."""
    return {"kind": "manifold", "model": model.cfg.to_json(), "train": asdict(t), "skeleton": cache.meta["skeleton"],
            "spec": cache.meta["spec"], "dataset": cache.meta["dataset"], "data_version": cache.meta["version"],
            "phase_model": cache.meta.get("phase_model")}


def manifold_session(data: str, out: str, size: str = "small", use_phase: bool = True, device: str | None = None,
                     overrides: dict | None = None, ctx=None, validate: bool = True, init: str | dict | None = None):
    """Everything one manifold training run needs: (trainer, batch_at, objective, config). ``overrides``: fields of
    :class:`ManifoldTrainConfig` (steps, batch_size, lr, seed, checkpoint_every, ...); ``init``: a trained manifold
    to start from (its weights; a fresh optimizer and schedule), or on resume the record its config kept."""
    ctx = ctx or init_distributed(device)
    t = ManifoldTrainConfig(**(overrides or {}))
    t.bf16 = bf16_on(t.bf16, ctx)  # the config records what ran
    torch.manual_seed(t.seed)
    cache = load_cache(data)
    train = WindowData(cache, "train", t.crop)
    val = None
    if validate:
        try:
            val = WindowData(cache, "test", t.crop)
        except DataError:  # a tiny dataset may hold out nothing: train without validation
            pass
    model = build_model(cache, size, use_phase)
    config = run_config(cache, model, t)
    if isinstance(init, dict):  # a resumed warm-started run: the checkpoint holds the weights, keep the record
        config["init"] = init
    elif init is not None:
        _, state, config["init"] = warm_start_files(init, config, model_config=ManifoldConfig)
        ckpt.load_weights(model, state, str(init))
    ops = skeleton_ops(cache).to(ctx.device)
    ddp = wrap_model(model, ctx)
    opt = torch.optim.Adam(ddp.parameters(), lr=t.lr, betas=(0.5, 0.9), amsgrad=True)
    steps_per_epoch = max(1, len(train) // (t.batch_size * ctx.world_size))
    objective = ManifoldObjective(ops, cache.spec, t, steps_per_epoch)

    def batch_at(step):
        torch.manual_seed(step_seed(t.seed, step, ctx.rank))  # dropout and sampling noise resume exactly
        return train.train_batch(step, t.batch_size, t.seed, ctx.rank).to(ctx.device)

    def evaluate(module):
        return validation_means(val.fixed_batches(64, t.val_windows), ctx.device,
                                lambda b: objective.losses(module, b, project=True, sample=False))

    trainer = Trainer(out, ddp, opt, config=config, lr_at=lambda s: rollout_lr(s, t), ctx=ctx,
                      checkpoint_every=t.checkpoint_every or steps_per_epoch, grad_clip=t.grad_clip,
                      evaluate=evaluate if val is not None else None, bf16=t.bf16, ema=t.ema,
                      desc=f"manifold[{size}{'' if use_phase else ', no phase'}]")
    return trainer, batch_at, objective, t


def train_manifold(data: str, out: str, size: str = "small", use_phase: bool = True, resume: bool = False,
                   max_steps: int | None = None, device: str | None = None, overrides: dict | None = None,
                   init: str | None = None) -> dict:
    ctx = init_distributed(device)
    init = init_record(out, init, resume)
    try:
        trainer, batch_at, objective, t = manifold_session(data, out, size, use_phase, device, overrides, ctx,
                                                           init=init)
        return run(trainer, batch_at, objective, resume, t.steps if max_steps is None else max_steps, out)
    finally:
        cleanup()