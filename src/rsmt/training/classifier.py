"""``rsmt train classifier``: a style classifier on real clips, to score generated motion (docs/design.md §5.5).

Classes: the styles of the cache's train split (the split's unseen style is not a class), in ``meta.json`` order,
recorded as ``config.json``'s ``"styles"``. The style features of every frame of every clip are computed once
(per clip, :func:`rsmt.data.features.style_features`); a training batch is ``batch_size`` crops of one length
T ~ U{10..40} (with probability ``long_fraction`` T ~ U{41..120} instead) from the train split's clips (all
augmentations), each sample's style drawn uniformly over the classes and its crop uniformly over that style's
crops of T frames, all from (seed, step, rank) alone, so a resumed run sees the same batches. Loss: cross-entropy.
AdamW, lr 1e-3 constant then a linear decay over the last half. Validation: every crop of 10, 20 and 40 frames tiling
the ``test`` split's (non-augmented) clips: ``val_acc_<L>``, ``val_loss_<L>`` and their mean ``val_loss``.

The first frame of a crop gets the velocity of its second frame, as :func:`~rsmt.data.features.style_features` gives
a clip that starts there, so the classifier sees crops exactly as it sees a clip at inference.

``rsmt train judge`` trains the style judge (:mod:`rsmt.models.judge`) with the same schedule and crops
(:class:`JudgeCrops`, :class:`JudgeTrainConfig`): motion features instead of style features, and about
``static_share`` of each batch replaced by held poses and interpolations labelled ``static``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
import torch
from torch.nn import functional as F

from rsmt.data import features
from rsmt.data.cache import load_cache
from rsmt.errors import DataError
from rsmt.models.classifier import ClassifierConfig, StyleClassifier
from rsmt.models.judge import STATIC, JudgeConfig, StyleJudge, motion_features
from rsmt.motion import quat
from rsmt.motion.skeleton import fk
from rsmt.training.config import RolloutTrainConfig, option
from rsmt.training.distributed import cleanup, init_distributed, wrap_model
from rsmt.training.loop import Trainer, run, validation_means
from rsmt.training.schedules import rollout_lr, step_seed


@dataclass
class ClassifierTrainConfig(RolloutTrainConfig):
    steps: int = option(1000, "planned updates (sets the LR schedule)", "steps")
    batch_size: int = 64
    weight_decay: float = 1e-4
    checkpoint_every: int = option(250, "updates between checkpoints and validation", "steps")
    min_length: int = 10
    max_length: int = 40
    long_fraction: float = 0.2  # batches of long crops, max_length+1 .. long_length frames
    long_length: int = 120
    label_smoothing: float = 0.1  # bounded logits: calibrated probabilities, and no denormal-slow gradients on CPU
    val_lengths: list[int] = field(default_factory=lambda: [10, 20, 40])
    val_batch: int = 256


def velocity_channels(num_joints: int) -> np.ndarray:
    """Indices of the velocity features in a (12·J) style-feature frame (per joint: velocity 3, position 3, 6D)."""
    return (np.arange(num_joints)[:, None] * 12 + np.arange(3)).reshape(-1)


@dataclass
class CropBatch:
    features: torch.Tensor  # (B, T, 12J) raw style features
    labels: torch.Tensor  # (B,) class indices
    style: list[str]
    step: int = 0

    def to(self, device) -> "CropBatch":
        if torch.device(device).type == "cpu":
            return self
        return CropBatch(self.features.to(device), self.labels.to(device), self.style, self.step)


class StyleCrops:
    """The clips of one split whose style is a class, their per-frame style features, and crops of them."""

    def __init__(self, cache, split: str, classes: list[str], augmented: bool = True, clips: list[int] | None = None):
        """Crops of the ``split`` clips of the styles ``classes`` (``clips``: these clip indices instead)."""
        self.classes, self.spec = list(classes), cache.spec
        a = cache.arrays
        clips = self.select(cache, split, augmented, clips)
        feats, starts, lengths, labels, offset = [], [], [], [], 0
        for i in clips:
            s = cache.clip_frames(i)
            f = features.style_features(a["positions"][s].astype(np.float64),
                                        a["global_rotations"][s].astype(np.float64), self.spec)
            feats.append(f.astype(np.float32))
            starts.append(offset), lengths.append(len(f)), labels.append(self.classes.index(cache.clips[i]["style"]))
            offset += len(f)
        self.features = np.concatenate(feats)  # (frames, 12J)
        self.start, self.length, self.label = np.array(starts), np.array(lengths), np.array(labels)
        self.names = [cache.clips[i]["name"] for i in clips]
        self.vel = velocity_channels(cache.spec.skeleton.num_joints)
        self.by_class = {c: np.flatnonzero(self.label == c) for c in range(len(self.classes))}
        self.present = [c for c, v in self.by_class.items() if len(v)]
        # the longest crop every present class has a clip for
        self.longest = int(min(self.length[v].max() for c, v in self.by_class.items() if len(v)))

    def select(self, cache, split: str, augmented: bool, clips: list[int] | None) -> list[int]:
        """The clip indices to crop: those of ``split`` (or ``clips``) whose style is a class; none is an error."""
        clips = [i for i in (cache.clip_indices(split, augmented) if clips is None else clips)
                 if cache.clips[i]["style"] in self.classes]
        if not clips:
            raise DataError(f"{cache.root}: no {split} clips of the styles {', '.join(self.classes)}")
        return clips

    def __len__(self) -> int:
        return len(self.start)

    def gather(self, clips: np.ndarray, offsets: np.ndarray, length: int, step: int = 0) -> CropBatch:
        idx = (self.start[clips] + offsets)[:, None] + np.arange(length)
        x = self.features[idx]
        x[:, 0, self.vel] = x[:, 1, self.vel]  # as style_features gives a clip that starts at the crop
        return CropBatch(torch.from_numpy(x), torch.as_tensor(self.label[clips], dtype=torch.long),
                         [self.classes[c] for c in self.label[clips]], step)

    def crop_length(self, rng: np.random.Generator, t: ClassifierTrainConfig) -> int:
        if rng.random() < t.long_fraction and self.longest > t.max_length:
            length = int(rng.integers(t.max_length + 1, t.long_length + 1))
        else:
            length = int(rng.integers(t.min_length, t.max_length + 1))
        return min(length, self.longest)

    def train_batch(self, step: int, t: ClassifierTrainConfig, rank: int = 0) -> CropBatch:
        """Crops of one length, styles uniform over the classes, crops uniform within a style (seed, step, rank)."""
        rng = np.random.default_rng([t.seed, step, rank])
        length = self.crop_length(rng, t)
        cls = np.array(self.present)[rng.integers(0, len(self.present), t.batch_size)]
        clips = np.empty(t.batch_size, dtype=np.int64)
        for c in np.unique(cls):
            pool = self.by_class[int(c)]
            pool = pool[self.length[pool] >= length]
            w = (self.length[pool] - length + 1).astype(np.float64)
            where = np.flatnonzero(cls == c)
            clips[where] = pool[rng.choice(len(pool), size=len(where), p=w / w.sum())]
        offsets = rng.integers(0, self.length[clips] - length + 1)
        return self.gather(clips, offsets, length, step)

    def fixed_batches(self, length: int, batch_size: int = 256):
        """Every crop of ``length`` frames tiling each clip from its first frame (clips shorter than that: none)."""
        clips, offsets = [], []
        for c, n in enumerate(self.length):
            o = np.arange(0, n - length + 1, length)
            clips.append(np.full(len(o), c)), offsets.append(o)
        clips, offsets = np.concatenate(clips), np.concatenate(offsets)
        for s in range(0, len(clips), batch_size):
            yield self.gather(clips[s:s + batch_size], offsets[s:s + batch_size], length)


@dataclass
class JudgeTrainConfig(ClassifierTrainConfig):
    """``rsmt train judge``: the classifier's schedule and crops, plus ``static`` crops (held poses, interpolations)."""

    steps: int = option(2000, "planned updates (sets the LR schedule)", "steps")
    static_share: float = 0.15  # expected share of each batch that is a held pose or an interpolation ("static")
    jitter_cm: float = 0.5  # held poses get per-frame position noise of std U(0, jitter_cm)


class JudgeCrops(StyleCrops):
    """Crops of real clips as motion features (:func:`rsmt.models.judge.motion_features`), and ``static`` crops:
    a real pose held (with jitter) or the interpolation between two real poses (lerp root, slerp local rotations),
    as the ``zero_velocity`` and ``interpolation`` baselines make them."""

    def __init__(self, cache, split: str, classes: list[str], augmented: bool = True, clips: list[int] | None = None):
        """Crops of the ``split`` clips of the styles ``classes`` (``clips``: these clip indices instead)."""
        self.classes, self.spec, self.cache = list(classes), cache.spec, cache
        a = cache.arrays
        clips = self.select(cache, split, augmented, clips)
        feats, starts, lengths, labels, frames, offset = [], [], [], [], [], 0
        for i in clips:
            s = cache.clip_frames(i)
            if s.stop - s.start < 3:
                continue
            f = motion_features(a["positions"][s], a["global_rotations"][s], self.spec)
            feats.append(f.astype(np.float32)), frames.append(s.start)
            starts.append(offset), lengths.append(len(f)), labels.append(self.classes.index(cache.clips[i]["style"]))
            offset += len(f)
        self.features = np.concatenate(feats)
        self.start, self.length, self.label = np.array(starts), np.array(lengths), np.array(labels)
        self.frame = np.array(frames)  # each clip's first frame in the cache arrays
        self.names = [cache.clips[i]["name"] for i in clips]
        J = cache.spec.skeleton.num_joints
        self.first = np.r_[np.arange(3 * J), np.arange(6 * J, 12 * J), [12 * J]]  # velocity, rotation change, turn
        self.acc = np.arange(3 * J, 6 * J)
        self.by_class = {c: np.flatnonzero(self.label == c) for c in range(len(self.classes))}
        self.present = [c for c, v in self.by_class.items() if len(v)]
        self.longest = int(min(self.length[v].max() for c, v in self.by_class.items() if len(v)))

    def stats(self) -> dict:
        return {"mean": self.features.mean(0), "std": self.features.std(0)}

    def gather(self, clips: np.ndarray, offsets: np.ndarray, length: int, step: int = 0) -> CropBatch:
        idx = (self.start[clips] + offsets)[:, None] + np.arange(length)
        x = self.features[idx]
        x[:, 0, self.first] = x[:, 1, self.first]  # as motion_features gives a sequence that starts at the crop
        x[:, :2, self.acc] = x[:, 2:3, self.acc]
        return CropBatch(torch.from_numpy(x), torch.as_tensor(self.label[clips], dtype=torch.long),
                         [self.classes[c] for c in self.label[clips]], step)

    def static_features(self, rng: np.random.Generator, n: int, length: int, t: JudgeTrainConfig) -> np.ndarray:
        """``n`` static crops of ``length`` frames: the first half held poses, the rest interpolations."""
        a = self.cache.arrays
        pool = np.flatnonzero(self.length > length)
        clips = pool[rng.integers(0, len(pool), n)]
        at = self.frame[clips] + rng.integers(0, self.length[clips] - length)
        held = n // 2
        pos = np.repeat(a["positions"][at[:held], None].astype(np.float64), length, 1)
        pos = pos + rng.normal(size=pos.shape) * rng.uniform(0, t.jitter_cm, (held, 1, 1, 1))
        rot = np.repeat(a["global_rotations"][at[:held], None].astype(np.float64), length, 1)
        out = [motion_features(pos, rot, self.spec)] if held else []
        if n > held:
            b, e = at[held:], at[held:] + length
            w = (np.arange(1, length + 1) / length)[None, :, None]
            root = a["root_positions"][b][:, None] * (1 - w) + a["root_positions"][e][:, None] * w
            J = self.spec.skeleton.num_joints
            lr = quat.slerp(np.repeat(a["rotations"][b, None].astype(np.float64), length, 1),
                            np.repeat(a["rotations"][e, None].astype(np.float64), length, 1),
                            np.broadcast_to(w[..., None], (n - held, length, J, 1)))
            g_rot, g_pos = fk(lr, root, self.cache.skeleton)
            out.append(motion_features(g_pos, g_rot, self.spec))
        return np.concatenate(out).astype(np.float32)

    def train_batch(self, step: int, t: ClassifierTrainConfig, rank: int = 0) -> CropBatch:
        b = super().train_batch(step, t, rank)
        rng = np.random.default_rng([t.seed, step, rank, 1])
        static = np.flatnonzero(rng.random(t.batch_size) < getattr(t, "static_share", 0.0))
        if len(static):
            length = b.features.shape[1]
            b.features[static] = torch.from_numpy(self.static_features(rng, len(static), length, t))
            b.labels[static] = len(self.classes)
            for i in static:
                b.style[i] = STATIC
        return b


class ClassifierObjective:
    def __init__(self, t: ClassifierTrainConfig):
        self.t = t

    def metrics(self, model, b: CropBatch) -> dict[str, torch.Tensor]:
        logits = model(b.features)
        return {"loss": F.cross_entropy(logits, b.labels), "acc": (logits.argmax(-1) == b.labels).float().mean()}

    def __call__(self, model, b: CropBatch) -> torch.Tensor:
        return F.cross_entropy(model(b.features), b.labels, label_smoothing=self.t.label_smoothing)


def train_styles(cache) -> list[str]:
    """The classes: styles with train clips, in the cache's style order."""
    present = {c["style"] for c in cache.clips if c["split"] == "train"}
    return [s for s in cache.meta["styles"] if s in present]


def fitting_clips(cache, known: list[str]) -> tuple[list[str], list[int]]:
    """A judge or classifier that also knows the styles of the unseen split: its styles (``known``, then the unseen
    split's other styles) and the clips it is fitted on: every training clip, and every other original take of each
    unseen style (:meth:`~rsmt.data.cache.Cache.unseen_takes`)."""
    takes = [i for i in cache.unseen_takes() if cache.clips[i]["style"] not in known]
    extra = sorted({cache.clips[i]["style"] for i in takes})
    return list(known) + extra, cache.clip_indices("train") + takes


def build_classifier(cache, classes: list[str]) -> StyleClassifier:
    cfg = ClassifierConfig(features=int(cache.stats["style_mean"].shape[0]), num_styles=len(classes),
                           num_joints=cache.spec.skeleton.num_joints)
    return StyleClassifier(cfg, {k: cache.stats[k] for k in ("style_mean", "style_std")})


def build_judge(cache, classes: list[str], train: "JudgeCrops", architecture: str = "conv"):
    cfg = JudgeConfig(features=int(train.features.shape[1]), num_styles=len(classes),
                      num_joints=cache.spec.skeleton.num_joints, architecture=architecture)
    return StyleJudge(cfg, train.stats())


def run_config(cache, model, t: ClassifierTrainConfig, classes: list[str], kind: str = "style-classifier",
               extra: dict | None = None) -> dict:
    return {"kind": kind, "model": model.cfg.to_json(), "train": asdict(t), "styles": list(classes), **(extra or {}),
            "not_classes": [s for s in cache.meta["styles"] if s not in classes],
            "skeleton": cache.meta["skeleton"], "spec": cache.meta["spec"], "dataset": cache.meta["dataset"],
            "data_version": cache.meta["version"], "fps": cache.fps}


def train_classifier(data: str, out: str, steps: int | None = None, resume: bool = False,
                     max_steps: int | None = None, seed: int = 0, device: str | None = None,
                     checkpoint_every: int | None = None, judge: bool = False,
                     sessions: list[list[str]] | None = None, unseen_takes: bool = False,
                     architecture: str = "conv") -> dict | None:
    """Train (or resume) a style classifier in run folder ``out``; rank 0 returns the step, loss, wall time,
    parameter count and the last validation row. ``judge``: the style judge instead (:mod:`rsmt.models.judge`:
    motion features, a ``static`` class; ``sessions``, the capture sessions as groups of styles, is recorded in its
    config for the benchmark's confusion report; ``architecture``, its network, one of
    :data:`rsmt.models.judge.ARCHITECTURES`).
    ``unseen_takes``: the model (judge or classifier) also knows the styles of the unseen split, fitted on every other
    one of their takes (:func:`fitting_clips`), whose names its config records as ``fitted_takes``: the benchmark
    scores a judge's accuracy on the others, and a sampler's style term can then tell those styles apart (``rsmt
    train sampler --style-model``)."""
    ctx = init_distributed(device)
    try:
        torch.manual_seed(seed)
        cache = load_cache(data)
        classes = train_styles(cache)
        if len(classes) < 2:
            raise DataError(f"{cache.root}: a style classifier needs at least 2 styles in the train split, "
                            f"found {len(classes)}")
        t = (JudgeTrainConfig if judge else ClassifierTrainConfig)(seed=seed, **({"steps": steps} if steps else {}),
                                  **({"checkpoint_every": checkpoint_every} if checkpoint_every else {}))
        crops = JudgeCrops if judge else StyleCrops
        fitted = []
        if unseen_takes:
            classes, clips = fitting_clips(cache, classes)
            fitted = cache.take_names(clips)
            if not fitted:
                raise DataError(f"{cache.root}: --unseen-takes, but the cache has no unseen-split takes")
            train = crops(cache, "train", classes, clips=clips)
        else:
            train = crops(cache, "train", classes)
        if train.longest < t.min_length:
            raise DataError(f"{cache.root}: train clips are too short for {t.min_length}-frame crops")
        try:
            val = crops(cache, "test", classes, augmented=False)
        except DataError:  # a tiny dataset may hold out nothing: train without validation
            val = None
        if judge:
            model = build_judge(cache, classes, train, architecture)
            config = run_config(cache, model, t, classes, "style-judge",
                                {"static": STATIC, "sessions": [list(g) for g in sessions or []],
                                 "fitted_takes": fitted})
        else:
            model = build_classifier(cache, classes)
            config = run_config(cache, model, t, classes, extra={"fitted_takes": fitted} if fitted else None)
        ddp = wrap_model(model, ctx)
        opt = torch.optim.AdamW(ddp.parameters(), lr=t.lr, weight_decay=t.weight_decay)
        objective = ClassifierObjective(t)

        def batch_at(step):
            torch.manual_seed(step_seed(t.seed, step, ctx.rank))  # dropout resumes exactly
            return train.train_batch(step, t, ctx.rank).to(ctx.device)

        def evaluate(module):
            row, losses = {}, []
            for L in t.val_lengths:
                if not (val.length >= L).any():  # no clip that long
                    continue
                m = validation_means(val.fixed_batches(L, t.val_batch), ctx.device,
                                     lambda b: objective.metrics(module, b))
                row[f"val_acc_{L}"], row[f"val_loss_{L}"] = m["val_acc"], m["val_loss"]
                losses.append(m["val_loss"])
            return {"val_loss": round(float(np.mean(losses)), 6), **row} if losses else {}

        trainer = Trainer(out, ddp, opt, config=config, lr_at=lambda s: rollout_lr(s, t), ctx=ctx,
                          checkpoint_every=t.checkpoint_every, grad_clip=t.grad_clip,
                          evaluate=evaluate if val is not None else None, desc=f"style {'judge' if judge else 'classifier'}[{len(classes)}]")
        result = run(trainer, batch_at, objective, resume, t.steps if max_steps is None else max_steps, out)
        if result is not None:
            result["parameters"] = sum(p.numel() for p in model.parameters())
        return result
    finally:
        cleanup()
