"""``rsmt benchmark``: every method on the same held-out windows, the same metrics (docs/design.md §5).

Windows: 65 frames, step 40, of held-out clips (a cache's test and unseen splits, or every clip of a BVH folder);
frames 0–9 are context, frame 9 + L the target, L ∈ {10, 20, 40}; the style clip is 120 frames of the same style
from another held-out window (the same clip only if the style has no other). Everything is measured in each window's
frame (facing +Z at frame 9, origin under its root). Methods: the RSMT model and its ablations (``rsmt``,
``rsmt_no_phase``, ``rsmt_no_atn``) and the baselines ``interpolation`` (lerp root, slerp local rotations) and
``zero_velocity`` (hold the last context pose).
"""

from __future__ import annotations

import tempfile
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from rsmt.data import features, registry
from rsmt.data.cache import WINDOWS, Cache, load_cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.data.constants import STYLE_FRAMES
from rsmt.errors import DataError, SkeletonError
from rsmt.evaluation import metrics as M
from rsmt.evaluation.judge import SECOND_JUDGE
from rsmt.io import atomic_write_json, atomic_write_text
from rsmt.motion import quat
from rsmt.motion.motion import Motion
from rsmt.motion.skeleton import fk
from rsmt.motion.turn import turned

WINDOW, STEP = WINDOWS["benchmark"]  # (65, 40): the windows the cache marks for the benchmark


@dataclass
class Windows:
    """Benchmark windows, all in their own window frame."""

    positions: np.ndarray  # (N, 65, J, 3) ground truth
    rotations: np.ndarray  # (N, 65, J, 4) global
    local: np.ndarray  # (N, 65, J, 4) local rotations
    root: np.ndarray  # (N, 65, 3) root positions (window frame)
    phase: np.ndarray  # (N, 65, 2M) phase labels (None-free: extrapolated near clip ends)
    contacts: np.ndarray  # (N, 65, 4)
    style: list[str]
    style_clip: np.ndarray  # (N, 120, 12J) style-clip features, same style, another window
    names: list[str]
    split: list[str]  # each window's clip split: "test" (held-out take of a training style), "unseen" (a style never
    # trained on) or "all" (a BVH folder the project never saw)

    def take(self, idx) -> "Windows":
        """The windows ``idx`` (indices, or a boolean mask), in that order."""
        idx = np.asarray(idx)
        idx = np.flatnonzero(idx) if idx.dtype == bool else idx
        pick = lambda x: [x[i] for i in idx] if isinstance(x, list) else x[idx]  # noqa: E731
        return Windows(*(pick(getattr(self, f)) for f in self.__dataclass_fields__))


def select_windows(cache: Cache, all_clips: bool = False, leave_out=()) -> list[tuple[int, int]]:
    out = []
    for i, c in enumerate(cache.clips):
        if c["augmentation"] != "none" or (not all_clips and c["split"] == "train") or c["name"] in leave_out:
            continue
        for s in range(0, c["length"] - WINDOW + 1, STEP):
            out.append((i, s))
    return out


def trained_takes(engines) -> set[str]:
    """The held-out takes any of these samplers trained on (``fitted_takes``, ``rsmt train sampler --unseen-takes``):
    the benchmark leaves them out, windows and style clips."""
    return {n for e in engines for n in e.config.get("fitted_takes") or []}


def build_windows(cache: Cache, engine, all_clips: bool = False, leave_out=()) -> Windows:
    """The benchmark windows of ``cache``, with phases from the engine's phase model (per clip); none of, and no style
    clip from, the takes named in ``leave_out`` (:func:`trained_takes`)."""
    sel = select_windows(cache, all_clips, leave_out)
    if not sel:
        raise DataError(f"{cache.root}: no held-out clip of at least {WINDOW} frames to benchmark on")
    a, spec = cache.arrays, cache.spec
    phases = {}
    for c in sorted({c for c, _ in sel}):
        fr = cache.clip_frames(c)
        m = Motion(cache.skeleton, a["rotations"][fr].astype(np.float64), a["root_positions"][fr].astype(np.float64),
                   cache.fps)
        phases[c] = engine.phase_of(m) if engine is not None else np.zeros((fr.stop - fr.start, 20), np.float32)
    idx = np.array([cache.clip_frames(c).start + s for c, s in sel])[:, None] + np.arange(WINDOW)
    pos, rot = a["positions"][idx].astype(np.float64), a["global_rotations"][idx].astype(np.float64)
    theta = features.heading_angle(spec.facing(pos[:, CONTEXT - 1]))
    origin = pos[:, CONTEXT - 1, 0] * np.array([1.0, 0.0, 1.0])
    wp, wr = features.to_window(pos, rot, theta, origin)
    local = a["rotations"][idx].astype(np.float64)
    local[:, :, 0] = wr[:, :, 0]  # the root's local rotation is its global one
    styles = [cache.clips[c]["style"] for c, _ in sel]
    style_clip = _style_clips(cache, sel, styles, all_clips, leave_out)
    phase = np.stack([phases[c][s:s + WINDOW] for c, s in sel])
    return Windows(wp, quat.unroll(wr, 1), local, wp[:, :, 0].copy(), phase, a["contacts"][idx], styles, style_clip,
                   [f"{cache.clips[c]['name']}@{s}" for c, s in sel],
                   ["all" if all_clips else cache.clips[c]["split"] for c, _ in sel])


def _style_clips(cache, sel, styles, all_clips, leave_out=()) -> np.ndarray:
    """For each window, 120 frames of the same style from another held-out clip where there is one."""
    L = STYLE_FRAMES
    pool: dict[str, list[tuple[int, int]]] = {}
    for i, c in enumerate(cache.clips):
        if c["augmentation"] == "none" and (all_clips or c["split"] != "train") and c["name"] not in leave_out:
            for s in range(0, c["length"] - L + 1, L):
                pool.setdefault(c["style"], []).append((i, s))
    a = cache.arrays
    out = []
    for (clip, _), style in zip(sel, styles):
        cands = pool.get(style) or []
        other = [x for x in cands if x[0] != clip] or cands
        if not other:
            raise DataError(f"{cache.root}: style {style!r} has no held-out clip of {L} frames for a style clip")
        c, s = other[(clip * 7919) % len(other)]
        g = cache.clip_frames(c).start + s
        out.append(features.style_features(a["positions"][g:g + L].astype(np.float64),
                                           a["global_rotations"][g:g + L].astype(np.float64), cache.spec))
    return np.stack(out).astype(np.float32)


# --- methods ---------------------------------------------------------------------------------------------------------

def zero_velocity(w: Windows, L: int, skeleton) -> tuple[np.ndarray, np.ndarray]:
    last = CONTEXT - 1
    return np.repeat(w.positions[:, last:last + 1], L, 1), np.repeat(w.rotations[:, last:last + 1], L, 1)


def interpolation(w: Windows, L: int, skeleton) -> tuple[np.ndarray, np.ndarray]:
    a, b = CONTEXT - 1, CONTEXT - 1 + L
    t = (np.arange(1, L + 1) / L)[None, :, None]
    root = w.root[:, a:a + 1] * (1 - t) + w.root[:, b:b + 1] * t
    local = quat.slerp(np.repeat(w.local[:, a:a + 1], L, 1), np.repeat(w.local[:, b:b + 1], L, 1),
                       np.broadcast_to(t[..., None], (len(w.root), L, skeleton.num_joints, 1)))
    g_rot, g_pos = fk(local, root, skeleton)
    return g_pos, g_rot


def replayed(p: np.ndarray, frames: int, q: np.ndarray | None = None):
    """``p`` (N, T + 1, J, 3; frame 0 the last context frame) replayed at a uniform speed in ``frames`` frames
    (linearly interpolated between its frames), frame 0 kept: (N, frames + 1, J, 3); with ``q`` (N, T + 1, J, 4)
    its rotations too, slerped: (positions, rotations)."""
    tau = np.linspace(0, p.shape[1] - 1, frames + 1)
    i = np.minimum(tau.astype(int), p.shape[1] - 2)
    a = (tau - i)[:, None, None]
    pos = (1 - a) * p[:, i] + a * p[:, i + 1]
    if q is None:
        return pos
    return pos, quat.slerp(q[:, i], q[:, i + 1], np.broadcast_to(a[None], q[:, i].shape[:-1] + (1,)))


def moved_target(w: Windows, L: int, distance: float = 1.0, turn: float = 0.0) -> np.ndarray:
    """The target frame 9 + L and the frame before it (N, 2, J, 3), the target's root offset from the last context
    root scaled by ``distance`` (Table 3's d): the whole pose moved in XZ (the window's origin is under the last
    context root, so that offset is the root's XZ); then turned by ``turn`` degrees about the vertical through the
    last context root (:func:`turned`): the target lies and faces that much further round."""
    tgt = CONTEXT - 1 + L
    target = w.positions[:, tgt - 1:tgt + 1]
    if distance != 1.0:
        target = target + (distance - 1.0) * (w.root[:, tgt] * [1.0, 0.0, 1.0])[:, None, None]
    return turned(target, turn)


class ModelMethod:
    """A sampler checkpoint run through the transition engine, in batches."""

    def __init__(self, engine, batch: int = 64):
        self.engine, self.batch = engine, batch

    def __call__(self, w: Windows, L: int, skeleton, noise_seed: int | None = None, frames: int | None = None,
                 distance: float = 1.0, turn: float = 0.0):
        """Transitions to the target at frame 9 + L. ``frames`` (default L) changes the duration (Table 3's dt·L);
        ``distance`` scales the target's root offset from the last context frame (Table 3's d), moving the whole
        target pose (and the frame before it) in XZ; ``turn`` turns it (degrees) about the last context root."""
        e = self.engine
        tgt = CONTEXT - 1 + L
        target = moved_target(w, L, distance, turn)
        target_rot = turned(w.rotations[:, tgt - 1:tgt + 1], turn)
        pos_out, rot_out = [], []
        for s in range(0, len(w.positions), self.batch):
            sl = slice(s, s + self.batch)
            e.start(w.positions[sl, :CONTEXT], w.rotations[sl, :CONTEXT], w.phase[sl, :CONTEXT], target[sl],
                    target_rot[sl], frames or L, w.style_clip[sl], noise_seed=noise_seed)
            while not e.done:
                e.step()
            g = e.generated()  # world == this window's frame (the context was given in it)
            pos_out.append(g.positions.cpu().numpy())
            rot_out.append(g.rotations.cpu().numpy())
        return np.concatenate(pos_out).astype(np.float64), np.concatenate(rot_out).astype(np.float64)


# Supplemental Table 3: 40-frame transitions with the duration scaled by dt and the target's offset by d; beyond the
# paper's, targets turned (offset and facing) about the last context root by 90 and 180 degrees: (dt, d[, turn]).
CONDITIONS = {"dt=2, d=1": (2.0, 1.0), "dt=0.5, d=1": (0.5, 1.0), "dt=1, d=2": (1.0, 2.0), "dt=1, d=-1": (1.0, -1.0),
              "turn=90": (1.0, 1.0, 90.0), "turn=180": (1.0, 1.0, 180.0)}
SPREAD_KEYS = ("l2p", "l2q", "npss", "foot_skate", "last_l2p")


def condition(spec: tuple) -> tuple[float, float, float]:
    """A Table 3 condition's (dt, d, turn): ``CONDITIONS``' values, the turn 0 where not given."""
    return (*spec, 0.0)[:3]


class Scorer:
    """The metrics of one benchmark run, with z-score statistics and foot contact heights from its ground truth."""

    def __init__(self, w: Windows, spec, classifier=None):
        P = w.positions.reshape(-1, *w.positions.shape[2:])
        Q = w.rotations.reshape(-1, *w.rotations.shape[2:])
        self.p_stats, self.q_stats = (P.mean(0), P.std(0) + 1e-6), (Q.mean(0), Q.std(0) + 1e-6)
        self.feet = spec.feet
        contact = w.contacts.reshape(-1, len(self.feet)) > 0.5
        heights = P[:, self.feet, 1]
        self.floor = np.array([np.median(heights[contact[:, k], k]) if contact[:, k].any() else heights[:, k].min()
                               for k in range(len(self.feet))])
        self.w, self.classifier = w, classifier
        if classifier is not None:  # the class of each window's style (-1: a style the classifier does not know)
            self.style_class = np.array([classifier.styles.index(s) if s in classifier.styles else -1
                                         for s in w.style])

    def motion(self, pred_p, pred_q, gt_p, gt_q) -> dict:
        pred_q = M.align_quaternions(quat.unroll(pred_q, 1), gt_q)
        flat = lambda q: q.reshape(*q.shape[:2], -1)  # noqa: E731
        return {"l2p": M.l2p(pred_p, gt_p, *self.p_stats), "l2q": M.l2q(pred_q, gt_q, *self.q_stats),
                "npss": M.npss(flat(pred_q), flat(gt_q)), "npss_batch_mean": M.npss_batch_mean(flat(pred_q), flat(gt_q)),
                **self.feet_on_floor(pred_p), "last_l2p": self.last_l2p(pred_p, gt_p)}

    def skate(self, pred_p) -> float:
        return M.foot_skate(pred_p, self.feet, self.floor)

    def lowest_foot(self, pred_p) -> float:
        return M.lowest_foot(pred_p, self.feet, self.floor)

    def feet_on_floor(self, pred_p) -> dict:
        """Foot skate, its floor-matched reading and the lowest foot (design §5.2)."""
        return {"foot_skate": self.skate(pred_p), "foot_skate_matched": M.matched_skate(pred_p, self.feet, self.floor),
                "lowest_foot": self.lowest_foot(pred_p)}

    def last_l2p(self, pred_p, gt_p) -> float:
        return M.l2p(pred_p[:, -1:], gt_p[:, -1:], *self.p_stats)

    def styles(self, pred_p, pred_q, reference: np.ndarray | None) -> dict:
        """Style accuracy (windows of a style the classifier knows: the share classified as the window's style) and
        agreement (every window: the share classified as the ground truth of the same frames is)."""
        if self.classifier is None:
            return {}
        got = self.classifier.predict(pred_p, pred_q)
        known = self.style_class >= 0
        out = {"style_accuracy": float((got == self.style_class)[known].mean()) if known.any() else float("nan")}
        if reference is not None:
            out["style_agreement"] = float((got == reference).mean())
        return out


def _subsets(w: Windows) -> dict[str, np.ndarray]:
    split = np.array(w.split)
    return {name: split == name for name in ("test", "unseen") if (split == name).any() and len(set(w.split)) > 1}


def evaluate(methods: dict, w: Windows, skeleton, spec, lengths=(10, 20, 40), seeds: int = 3,
             progress: bool = True, classifier=None, conditions: dict | None = None, desc: str = "",
             judge=None, second_judge=None) -> dict:
    """Every method at every length on the same windows. Model methods (:class:`ModelMethod`) are run once without
    target noise (the scores) and ``seeds`` times with it (diversity and the spread of the scores over samples);
    ``conditions`` (name → (dt, d)) adds Table 3 for the model methods at L = 40 (or the longest length), with the
    judges' share of each condition's transitions judged the window's own style (and static).
    ``judge`` (a style judge, :mod:`rsmt.evaluation.judge`) adds its accuracy and confusions on the real windows of
    each length, its style accuracy and static share per method, and the style-control study
    (:func:`style_controls`) of every method at the longest length; ``second_judge`` (another style judge: the
    benchmark's second reading) its accuracy on the real windows and its reading of the same generated motion in that
    study."""
    sc = Scorer(w, spec, classifier)
    subsets = _subsets(w)
    result = {"methods": {}, "ground_truth": {}, "windows": int(len(w.positions)), "lengths": list(lengths),
              "foot_floor_cm": sc.floor.round(3).tolist()}
    if subsets:
        result["subsets"] = {k: {"windows": int(m.sum()), "methods": {}, "ground_truth": {}} for k, m in subsets.items()}
    models = [n for n, fn in methods.items() if isinstance(fn, ModelMethod)]
    jobs = [(name, L) for name in methods for L in lengths]
    if conditions and models:
        jobs += [(name, c) for name in models for c in conditions]
    bar = tqdm(jobs, desc=f"benchmark {desc}".strip(), unit="run", disable=not progress or None)
    gt_style = {}
    rnd = lambda row: {k: v if isinstance(v, dict) else round(float(v), 6) for k, v in row.items()}  # noqa: E731
    for name, L in bar:
        bar.set_postfix_str(f"{name} {'L=' if isinstance(L, int) else ''}{L}")
        fn = methods[name]
        if not isinstance(L, int):  # a Table 3 condition
            dt, d, turn = condition(conditions[L])
            base = max(lengths)
            pred_p, pred_q = fn(w, base, skeleton, frames=int(round(dt * base)), distance=d, turn=turn)
            target = moved_target(w, base, d, turn)[:, 1:]
            row = {"frames": int(round(dt * base)), "last_l2p": sc.last_l2p(pred_p, target),
                   **sc.feet_on_floor(pred_p), **kept_style(pred_p, pred_q, w.style, judge, second_judge)}
            result.setdefault("conditions", {}).setdefault(name, {})[L] = rnd(row)
            continue
        pred_p, pred_q = fn(w, L, skeleton)
        gt_p, gt_q = w.positions[:, CONTEXT:CONTEXT + L], w.rotations[:, CONTEXT:CONTEXT + L]
        if classifier is not None and L not in gt_style:
            gt_style[L] = classifier.predict(gt_p, gt_q)
            result["ground_truth"].setdefault(str(L), {}).update(rnd(sc.styles(gt_p, gt_q, None)))
        row = {**sc.motion(pred_p, pred_q, gt_p, gt_q), **sc.styles(pred_p, pred_q, gt_style.get(L))}
        if judge is not None:
            if str(L) not in result.setdefault("judge_real", {}):
                k = unfitted_windows(judge, w)  # its accuracy on takes it was not fitted on
                result["judge_real"][str(L)] = judge_real(judge, gt_p[k], gt_q[k], [s for s, x in zip(w.style, k) if x])
                result["ground_truth"].setdefault(str(L), {}).update(
                    rnd(judge_scores(judge, gt_p, gt_q, w.style)))
            row.update(judge_scores(judge, pred_p, pred_q, w.style))
        if second_judge is not None and str(L) not in result.setdefault("second_judge_real", {}):
            k = unfitted_windows(second_judge, w)
            result["second_judge_real"][str(L)] = judge_real(second_judge, gt_p[k], gt_q[k],
                                                             [s for s, x in zip(w.style, k) if x])
        sub_rows = {k: sc.motion(pred_p[m], pred_q[m], gt_p[m], gt_q[m]) for k, m in subsets.items()}
        row["diversity"] = row["apd"] = 0.0
        for k in sub_rows:
            sub_rows[k]["diversity"] = sub_rows[k]["apd"] = 0.0
        if isinstance(fn, ModelMethod) and seeds > 1:
            samples = [fn(w, L, skeleton, noise_seed=s) for s in range(seeds)]
            pos = np.stack([p for p, _ in samples])
            d = M.diversity(pos)
            row["diversity"], row["apd"] = d["rsmt"], d["apd"]
            for k, m in subsets.items():
                d = M.diversity(pos[:, m])
                sub_rows[k]["diversity"], sub_rows[k]["apd"] = d["rsmt"], d["apd"]
            scores = [sc.motion(p, q, gt_p, gt_q) for p, q in samples]
            result.setdefault("seed_spread", {}).setdefault(name, {})[str(L)] = {
                key: {"mean": round(float(np.mean([x[key] for x in scores])), 6),
                      "std": round(float(np.std([x[key] for x in scores])), 6)} for key in SPREAD_KEYS}
        result["methods"].setdefault(name, {})[str(L)] = rnd(row)
        result["ground_truth"].setdefault(str(L), {}).update(rnd(sc.feet_on_floor(gt_p)))
        for k, m in subsets.items():
            result["subsets"][k]["methods"].setdefault(name, {})[str(L)] = rnd(sub_rows[k])
            result["subsets"][k]["ground_truth"][str(L)] = rnd(sc.feet_on_floor(gt_p[m]))
    if result.get("conditions") and (judge is not None or second_judge is not None):
        result["conditions_captured"] = captured_conditions(w, conditions, max(lengths), sc, judge, second_judge)
    if "seed_spread" in result:
        result["seed_spread"]["seeds"] = seeds
    if classifier is not None and models and len(set(w.style)) > 1:
        result["style_transfer"] = style_transfer({n: methods[n] for n in models}, w, sc, max(lengths), skeleton)
    if judge is not None and len(set(w.style)) > 1:
        result["style_controls"] = style_controls(methods, w, judge, max(lengths), skeleton, spec, progress,
                                                  second_judge)
    return result


def captured_conditions(w: Windows, conditions: dict, L: int, sc, judge=None, second_judge=None) -> dict:
    """Table 3's reference where there is one: for each condition that only changes the duration (d = 1), the
    captured L frames after the context replayed at a uniform speed in dt·L frames (:func:`replayed`), with their
    foot skate and the judges' share judged the window's own style (and static): what the measures and the judges
    make of real motion played at that pace."""
    out = {}
    for name, spec in conditions.items():
        dt, d, turn = condition(spec)
        if d != 1.0 or turn:
            continue
        sl = slice(CONTEXT - 1, CONTEXT + L)
        p, q = replayed(w.positions[:, sl], int(round(dt * L)), w.rotations[:, sl])
        p, q = p[:, 1:], q[:, 1:]
        row = {"frames": int(round(dt * L)), **sc.feet_on_floor(p), **kept_style(p, q, w.style, judge, second_judge)}
        out[name] = {k: round(float(v), 6) if k != "frames" else v for k, v in row.items()}
    return out


def kept_style(p, q, styles, judge=None, second_judge=None) -> dict:
    """Does the motion keep each window's own style? Each judge's share judged it (``judge_accuracy``, windows of a
    style the judge knows) and judged ``static`` (``second_judge_…`` for the second one)."""
    row = {}
    for prefix, j in (("", judge), ("second_", second_judge)):
        if j is not None:
            js = judge_scores(j, p, q, styles)
            row[f"{prefix}judge_accuracy"], row[f"{prefix}judge_static"] = js["judge_accuracy"], js["judge_static"]
    return row


def style_donors(w: Windows) -> tuple[list[str], list[int]]:
    """For each window, the asked-for style (the next style in sorted order) and a window of it (the donor)."""
    styles = sorted(set(w.style))
    by_style = {s: [i for i, x in enumerate(w.style) if x == s] for s in styles}
    asked = [styles[(styles.index(s) + 1) % len(styles)] for s in w.style]
    return asked, [by_style[a][i % len(by_style[a])] for i, a in enumerate(asked)]


def swap_styles(w: Windows) -> tuple[Windows, list[str]]:
    """The same windows with the style clip of another style: the next style in sorted order, from a window of it."""
    asked, donors = style_donors(w)
    swapped = Windows(w.positions, w.rotations, w.local, w.root, w.phase, w.contacts, w.style,
                      w.style_clip[donors], w.names, w.split)
    return swapped, asked


def style_transfer(methods: dict, w: Windows, sc: Scorer, L: int, skeleton) -> dict:
    """Does the style clip steer the motion? Each window's transition is generated with the style clip of another
    style; the classifier says how often the result is of the asked-for style, and how often of the window's own."""
    swapped, asked = swap_styles(w)
    names = sc.classifier.styles
    asked_cls = np.array([names.index(a) if a in names else -1 for a in asked])
    out = {"length": L, "windows": int((asked_cls >= 0).sum())}
    for name, fn in methods.items():
        got = sc.classifier.predict(*fn(swapped, L, skeleton))
        k = asked_cls >= 0
        own = (got == sc.style_class)[k & (sc.style_class >= 0)]
        out[name] = {"asked_style": round(float((got == asked_cls)[k].mean()), 6),
                     "own_style": round(float(own.mean()) if own.size else float("nan"), 6)}
    return out


# --- the style judge: real windows, and the style controls (transfer S2, switch S3, effect size) -----------------

def _classes(judge, styles) -> np.ndarray:
    """Each style's index in the judge's classes (-1: a style it does not know)."""
    return np.array([judge.styles.index(s) if s in judge.styles else -1 for s in styles])


def shares(got: np.ndarray, judge, asked, own) -> dict:
    """Of the judged classes ``got``: the share of the asked-for style (windows whose asked style the judge knows),
    of the window's own style (windows whose own style it knows), and the share judged static (all windows)."""
    a, o = _classes(judge, asked), _classes(judge, own)
    mean = lambda x: float(x.mean()) if x.size else float("nan")  # noqa: E731
    return {"asked": mean((got == a)[a >= 0]), "own": mean((got == o)[o >= 0]), "static": mean(got == judge.static)}


def by_style(got: np.ndarray, judge, asked) -> dict:
    """Of the judged classes ``got``: the share judged the asked-for style among the windows asking for each style
    the judge knows (style → share; a style no window asks for is left out)."""
    a = _classes(judge, asked)
    return {s: float((got == a)[a == i].mean()) for i, s in enumerate(judge.styles) if (a == i).any()}


def judged_as(got: np.ndarray, judge, asked) -> dict:
    """What the windows asking for each style were judged: asked style → class → windows (most first)."""
    out: dict[str, Counter] = {}
    for s, g in zip(asked, got):
        out.setdefault(s, Counter())[judge.classes[g]] += 1
    return {s: dict(c.most_common()) for s, c in sorted(out.items())}


def judge_scores(judge, p, q, styles) -> dict:
    """Same-style windows: the share judged the window's style, the share judged static, and what each window style
    was judged (``judged``: style → class → windows)."""
    got = judge.predict(p, q)
    sh = shares(got, judge, styles, styles)
    return {"judge_accuracy": sh["own"], "judge_static": sh["static"], "judged": judged_as(got, judge, styles)}


def unfitted_windows(judge, w: Windows) -> np.ndarray:
    """(N,) bool: the windows not from a take the judge was fitted on (``fitted_takes``: unseen-split takes of a judge
    trained with ``--unseen-takes`` or of a second judge; none otherwise)."""
    fitted = getattr(judge, "fitted_takes", ())
    return np.array([n.rsplit("@", 1)[0] not in fitted for n in w.names], dtype=bool)


def judge_real(judge, p, q, styles) -> dict:
    """The judge on real frames: accuracy (windows of a style it knows), the confusion matrix (rows: true style,
    columns: ``judge.classes``, counts) and where its errors go: into a style of the same capture session, of another
    session, or ``static``."""
    prob = judge.probabilities(p, q)
    got, true = prob.argmax(-1), _classes(judge, styles)
    k = true >= 0
    conf = np.zeros((len(judge.styles), len(judge.classes)), dtype=np.int64)
    np.add.at(conf, (true[k], got[k]), 1)
    wrong = k & (got != true)
    ses = lambda i: judge.session_of(judge.classes[i]) if i < judge.static else -2  # noqa: E731
    same = sum(1 for t, g in zip(true[wrong], got[wrong]) if g != judge.static and ses(t) >= 0 and ses(t) == ses(g))
    static = int((got[wrong] == judge.static).sum())
    n = max(int(k.sum()), 1)
    # soft confusion: the mean probability given to the other styles of the window's session, and to other sessions
    ses_of = np.array([judge.session_of(c) for c in judge.styles])
    within = across = 0.0
    for t_, pr in zip(true[k], prob[k]):
        others = np.arange(len(judge.styles)) != t_
        same_s = others & (ses_of == ses_of[t_]) & (ses_of[t_] >= 0)
        within += float(pr[:judge.static][same_s].sum())
        across += float(pr[:judge.static][others & ~same_s].sum())
    return {"mass_within_session": round(within / n, 6), "mass_across_sessions": round(across / n, 6),"windows": int(k.sum()), "accuracy": round(float((got == true)[k].mean()) if k.any() else float("nan"), 6),
            "errors_within_session": round(same / n, 6),
            "errors_across_sessions": round((int(wrong.sum()) - same - static) / n, 6),
            "errors_static": round(static / n, 6), "confusion": conf.tolist()}


def pose_only(p: np.ndarray, spec) -> np.ndarray:
    """(N, T, J, 3) positions -> the pose alone: joints relative to the root, in each frame's own facing frame."""
    inv = features.yaw_quat(-features.heading_angle(spec.facing(p)))[..., None, :]
    return quat.mul_vec(inv, p - p[..., :1, :])


def effect_size(own: np.ndarray, other: np.ndarray, reseeded: np.ndarray, spec) -> dict:
    """Mean joint distance (cm, pose only) between outputs under two style clips (``own`` and ``other``, the same
    noise seed) and between outputs under two noise seeds (``own`` and ``reseeded``, the same style clip); the
    effect size is their ratio (NaN where the noise moves nothing)."""
    a = pose_only(own, spec)
    style = float(np.linalg.norm(a - pose_only(other, spec), axis=-1).mean())
    noise = float(np.linalg.norm(a - pose_only(reseeded, spec), axis=-1).mean())
    return {"style_cm": style, "noise_cm": noise, "ratio": style / noise if noise > 1e-9 else float("nan")}


def switch_windows(w: Windows, clip_of_target: bool = True) -> tuple[Windows, list[str]]:
    """Switch (S3): each window's context with the frames after it — the target pose among them — from a window of
    the asked-for style Y (its donor, :func:`style_donors`; both in their own window frame, so the target sits
    where Y's motion went), and the style clip of Y (``clip_of_target``) or the window's own."""
    asked, d = style_donors(w)
    cat = lambda x: np.concatenate([x[:, :CONTEXT], x[d, CONTEXT:]], axis=1)  # noqa: E731
    out = Windows(cat(w.positions), cat(w.rotations), cat(w.local), cat(w.root), cat(w.phase), cat(w.contacts),
                  w.style, w.style_clip[d] if clip_of_target else w.style_clip, w.names, w.split)
    return out, asked


def _readings(judge, logits: np.ndarray, switched, switched_own, asked, own) -> dict:
    """One judge's reading of S2 (its ``logits``) and of S3 (the motions ``switched``, ``switched_own``: (p, q))."""
    transferred, s3 = logits.argmax(-1), judge.predict(*switched)
    return {"transfer": shares(transferred, judge, asked, own),
            "transfer_forced": shares(logits[:, :judge.static].argmax(-1), judge, asked, own),
            "switch": shares(s3, judge, asked, own),
            "switch_own_clip": shares(judge.predict(*switched_own), judge, asked, own),
            "transfer_by_style": by_style(transferred, judge, asked),
            "switch_by_style": by_style(s3, judge, asked),
            "transfer_judged": judged_as(transferred, judge, asked)}


def _rounded(row: dict) -> dict:
    return {k: {m: x if isinstance(x, dict) else round(float(x), 6) for m, x in v.items()} for k, v in row.items()}


def style_controls(methods: dict, w: Windows, judge, L: int, skeleton, spec, progress: bool = False,
                   second=None) -> dict:
    """Do the style clip and a target of another style steer the motion, as the style judge sees it (L frames)?

    - transfer (S2): context and target of the window's style X, the style clip of Y: shares judged Y and X;
    - switch (S3): the target pose from a window of Y (:func:`switch_windows`), with the style clip of Y and, against
      it, with the window's own (X): shares judged Y and X under each;
    - ``transfer_forced``: S2 with the judge made to pick a style (``static`` left out): what the motion alone reads as;
    - ``transfer_by_style``, ``switch_by_style``: the share judged Y of S2 and S3 (clip Y) per asked-for style Y;
      ``transfer_judged``: what S2's windows asking for each style were judged (:func:`judged_as`);
    - effect size: pose distance between outputs under the style clips of X and of Y (noise seed 0) over that
      between noise seeds 0 and 1 (style clip X) (:func:`effect_size`); methods without noise have none.
    ``real``: the judge on the ground truth of the windows (own style) and of their donors (Y), and the pose distance
    between the two, for scale. ``second`` (another judge): ``second`` holds its readings of the same motions (the
    study's judge-dependent rows, and its ``real``), generated once for both."""
    swapped, asked = swap_styles(w)
    sw_y, _ = switch_windows(w, True)
    sw_x, _ = switch_windows(w, False)
    _, d = style_donors(w)
    sl = slice(CONTEXT, CONTEXT + L)
    gt = (w.positions[:, sl], w.rotations[:, sl])
    out = {"length": L, "windows": int(len(w.positions)), "asked_known": int((_classes(judge, asked) >= 0).sum()),
           "own_known": int((_classes(judge, w.style) >= 0).sum()),
           "real": {"own": shares(judge.predict(*gt), judge, asked, w.style),
                    "donor": shares(judge.predict(gt[0][d], gt[1][d]), judge, asked, w.style),
                    "pose_distance_cm": float(np.linalg.norm(pose_only(gt[0], spec) - pose_only(gt[0][d], spec),
                                                             axis=-1).mean())},
           "methods": {}}
    bar = tqdm(methods.items(), desc="style controls", unit="method", disable=not progress or None)
    if second is not None:
        out["second"] = {"real": _rounded({"own": shares(second.predict(*gt), second, asked, w.style),
                                           "donor": shares(second.predict(gt[0][d], gt[1][d]), second, asked,
                                                           w.style)}),
                         "asked_known": int((_classes(second, asked) >= 0).sum()), "methods": {}}
    for name, fn in bar:
        transferred, switched, switched_own = (fn(x, L, skeleton) for x in (swapped, sw_y, sw_x))
        row = _readings(judge, judge.logits(*transferred), switched, switched_own, asked, w.style)
        if second is not None:
            out["second"]["methods"][name] = _rounded(_readings(second, second.logits(*transferred), switched,
                                                                switched_own, asked, w.style))
        if isinstance(fn, ModelMethod):
            own, other, reseeded = (fn(x, L, skeleton, noise_seed=s)[0] for x, s in ((w, 0), (swapped, 0), (w, 1)))
        else:
            own, other = fn(w, L, skeleton)[0], fn(swapped, L, skeleton)[0]
            reseeded = own
        row["effect"] = effect_size(own, other, reseeded, spec)
        out["methods"][name] = _rounded(row)
    out["real"] = {k: ({m: round(float(x), 6) for m, x in v.items()} if isinstance(v, dict) else round(v, 6))
                   for k, v in out["real"].items()}
    return out


def by_style_table(st: dict) -> list[str]:
    """Report lines: S2 and S3 (clip Y), share judged Y, per asked-for style Y, for every method that has them."""
    rows = {n: st["methods"][n] for n in _names(st["methods"]) if "transfer_by_style" in st["methods"][n]}
    if not rows:
        return []
    styles = list(next(iter(rows.values()))["transfer_by_style"])
    out = ["", "Per asked-for style Y: S2 / S3 (clip Y), share judged Y.", "",
           "| method | " + " | ".join(styles) + " |", "|---|" + "---|" * len(styles)]
    for n, r in rows.items():
        t, sw = r["transfer_by_style"], r["switch_by_style"]
        out.append(f"| {n} | " + " | ".join(f"{100 * t[s]:.0f} / {100 * sw[s]:.0f}%" for s in styles) + " |")
    return out


def _controls_report(st: dict, jr: dict | None, judge_info: dict | None) -> list[str]:
    pct = lambda x: "—" if x != x else f"{100 * x:.1f}%"  # noqa: E731
    num = lambda x: "—" if x != x else f"{x:.2f}"  # noqa: E731
    out = ["", f"### Style controls, by the style judge (L = {st['length']}; {st['windows']} windows)", "",
           "The style judge reads motion, not posture (docs/design.md §5): a held pose or an interpolation is judged "
           "`static`. Each window of style X is asked for style Y (the next style in sorted order; "
           f"{st['asked_known']} windows ask for a style the judge knows, {st['own_known']} are of one). "
           "**Transfer (S2)**: context and target of X, style clip of Y. **Switch (S3)**: the frames after the "
           "context, the target among them, from a window of Y, with the style clip of Y, and against it the same "
           "with the window's own clip (X). Cells: share judged Y / share judged X. **Effect size**: mean joint "
           "distance (pose only: root and facing removed) between outputs under the style clips of X and Y, over "
           "that between two noise seeds. *Forced*: S2 with `static` left out of the judge's choice.", "",
           "| method | S2: Y / X | S2 static | S2 forced: Y / X | S3 clip Y: Y / X | S3 clip X: Y / X | S3 gain (Y) | style cm | "
           "noise cm | effect size |", "|---|---|---|---|---|---|---|---|---|---|"]
    for n in _names(st["methods"]):
        r = st["methods"][n]
        t, s3, s3x, e, f = r["transfer"], r["switch"], r["switch_own_clip"], r["effect"], r["transfer_forced"]
        out.append(f"| {n} | {pct(t['asked'])} / {pct(t['own'])} | {pct(t['static'])} | {pct(f['asked'])} / "
                   f"{pct(f['own'])} | {pct(s3['asked'])} / "
                   f"{pct(s3['own'])} | {pct(s3x['asked'])} / {pct(s3x['own'])} | "
                   f"{100 * (s3['asked'] - s3x['asked']):+.1f} | {e['style_cm']:.2f} | {e['noise_cm']:.2f} | "
                   f"{num(e['ratio'])} |")
    out += by_style_table(st)
    real = st["real"]
    out += ["", f"Real motion of the same windows: judged X {pct(real['own']['own'])}; the donor windows' own motion "
            f"judged Y {pct(real['donor']['asked'])}; pose distance between a window's and its donor's real motion "
            f"{real['pose_distance_cm']:.2f} cm."]
    if jr:
        styles = (judge_info or {}).get("styles", [])
        classes = styles + ["static"]
        out += ["", "#### The judge on real held-out windows (ground truth frames of each length)", "",
                "Errors: share of windows judged a style of the same capture session, of another session, or static. "
                "Probability: the judge's mean probability on the other styles of the window's session, and on "
                "the styles of other sessions.", "",
                "| L | windows | accuracy | errors: same session | other session | static | probability: same "
                "session | other sessions |", "|---|---|---|---|---|---|---|---|"]
        for L, r in jr.items():
            out.append(f"| {L} | {r['windows']} | {pct(r['accuracy'])} | {pct(r['errors_within_session'])} | "
                       f"{pct(r['errors_across_sessions'])} | {pct(r['errors_static'])} | "
                       f"{100 * r['mass_within_session']:.2f}% | {100 * r['mass_across_sessions']:.2f}% |")
        if styles:
            L = max(jr, key=int)
            out += ["", f"Confusion at L = {L} (rows: true style, columns: judged; counts):", "",
                    "| true \\ judged | " + " | ".join(classes) + " |", "|---|" + "---|" * len(classes)]
            for s_, row in zip(styles, jr[L]["confusion"]):
                out.append(f"| {s_} | " + " | ".join(str(x) for x in row) + " |")
        sessions = (judge_info or {}).get("sessions")
        if sessions:
            out += ["", "Capture sessions: " + "; ".join("{" + ", ".join(g) + "}" for g in sessions) + "."]
    return out


def _second_report(st: dict, jr: dict | None, info: dict | None) -> list[str]:
    """Report lines: the second judge's reading of the same motions beside the judge's, and its real-window accuracy."""
    pct = lambda x: "—" if x != x else f"{100 * x:.1f}%"  # noqa: E731
    pts = lambda a, b: "—" if a != a or b != b else f"{100 * (a - b):+.1f}"  # noqa: E731
    sec, what = st["second"], (info or {}).get("architecture", "another")
    out = ["", f"#### The same motion by a second judge ({what} network; {sec['asked_known']} windows ask for a style "
           "it knows)", "",
           "Another style judge, of another architecture on the same motion features (`rsmt train judge "
           "--architecture`), reads the very transitions the study above generated. Cells: share judged Y / share "
           "judged X, and the difference from the judge's share judged Y, in points. Where the two agree "
           "within a few points, the verdict does not hang on one network.", "",
           "| method | S2: Y / X | S2 static | Δ S2 Y | S3 clip Y: Y / X | Δ S3 Y | S3 clip X: Y / X |",
           "|---|---|---|---|---|---|---|"]
    for n in _names(sec["methods"]):
        r, f = sec["methods"][n], st["methods"][n]
        t, s3, s3x = r["transfer"], r["switch"], r["switch_own_clip"]
        out.append(f"| {n} | {pct(t['asked'])} / {pct(t['own'])} | {pct(t['static'])} | "
                   f"{pts(t['asked'], f['transfer']['asked'])} | {pct(s3['asked'])} / {pct(s3['own'])} | "
                   f"{pts(s3['asked'], f['switch']['asked'])} | {pct(s3x['asked'])} / {pct(s3x['own'])} |")
    out += by_style_table(sec)
    real = sec["real"]
    out += ["", f"Real motion: the windows judged X {pct(real['own']['own'])}, their donors judged Y "
            f"{pct(real['donor']['asked'])} by the second judge."]
    if jr:
        out += ["", "| L | windows | second judge's accuracy on real held-out windows |", "|---|---|---|"]
        out += [f"| {L} | {r['windows']} | {pct(r['accuracy'])} |" for L, r in jr.items()]
    return out


ORDER = ["rsmt", "rsmt_no_phase", "rsmt_no_atn", "interpolation", "zero_velocity"]


BLOCKS = [("L2P", "l2p"), ("L2Q", "l2q"), ("NPSS (power-weighted)", "npss"),
          ("NPSS (authors' mean of batch values, 32 windows)", "npss_batch_mean"),
          ("Foot skate (cm/frame)", "foot_skate"), ("Foot skate, floor matched (cm/frame)", "foot_skate_matched"),
          ("Lowest foot (cm above its contact height)", "lowest_foot"),
          ("Diversity (RSMT: mean pairwise MSE, cm²)", "diversity"),
          ("APD (mean pairwise distance, cm)", "apd"), ("Last-frame L2P", "last_l2p"),
          ("Style accuracy (classifier; windows of a style it knows)", "style_accuracy"),
          ("Style agreement with ground truth (classifier)", "style_agreement"),
          ("Style accuracy (judge; windows of a style it knows)", "judge_accuracy"),
          ("Judged static (judge)", "judge_static")]


def _names(methods: dict) -> list[str]:
    return [n for n in ORDER if n in methods] + [n for n in methods if n not in ORDER]


def _table(part: dict, lengths: list[str]) -> list[str]:
    """Table 2's layout: one block per metric, a row per method, L in columns."""
    names = _names(part["methods"])
    out = ["| metric | method | " + " | ".join(f"L = {L}" for L in lengths) + " |", "|---|---|" + "---|" * len(lengths)]
    for title, key in BLOCKS:
        if key not in part["methods"][names[0]][lengths[0]]:
            continue
        for n in names:
            out.append(f"| {title} | {n} | " + " | ".join(_fmt(part["methods"][n][L][key], key) for L in lengths) + " |")
        gt = part["ground_truth"]
        if key in gt[lengths[0]]:
            out.append(f"| {title} | ground truth | " + " | ".join(_fmt(gt[L][key], key) for L in lengths) + " |")
    return out


def _ratios(part: dict, lengths: list[str]) -> list[str]:
    m = part["methods"]
    if "interpolation" not in m:
        return []
    out = ["", "Ratio to interpolation (NPSS power-weighted; L2P):", ""]
    for n in _names(m):
        if n != "interpolation":
            r = [m[n][L]["npss"] / max(m["interpolation"][L]["npss"], 1e-12) for L in lengths]
            q = [m[n][L]["l2p"] / max(m["interpolation"][L]["l2p"], 1e-12) for L in lengths]
            out.append(f"- {n}: NPSS " + " / ".join(f"{x:.2f}" for x in r) + "; L2P " + " / ".join(f"{x:.2f}" for x in q))
    return out


def report(result: dict, title: str) -> str:
    """Markdown: Table 2 over all windows (and per split), the spread over noise seeds and Table 3."""
    lengths = [str(L) for L in result["lengths"]]
    out = [f"## {title}", "",
           f"{result['windows']} windows of {WINDOW} frames; {CONTEXT} context frames; L = transition length.", ""]
    if result.get("left_out_takes"):
        n = len(result["left_out_takes"])
        out += [f"Left out, as windows and as style clips: {n} held-out take{'s' * (n != 1)} that a sampler trained "
                "on (`--unseen-takes`).", ""]
    out += _table(result, lengths) + _ratios(result, lengths)
    labels = {"test": "held-out takes of the training styles", "unseen": "styles never seen in training"}
    for k, part in result.get("subsets", {}).items():
        out += ["", f"### {k} windows ({labels.get(k, k)}): {part['windows']}", ""]
        out += _table(part, lengths) + _ratios(part, lengths)
    spread = result.get("seed_spread")
    if spread:
        out += ["", f"### Mean ± std over {spread['seeds']} samples with target noise N(0, 0.5²)", "",
                "| method | L | " + " | ".join(SPREAD_KEYS) + " |", "|---|---|" + "---|" * len(SPREAD_KEYS)]
        for n in _names({k: v for k, v in spread.items() if k != "seeds"}):
            for L in lengths:
                cells = [f"{_fmt(spread[n][L][k]['mean'], k)} ± {_fmt(spread[n][L][k]['std'], k)}" for k in SPREAD_KEYS]
                out.append(f"| {n} | {L} | " + " | ".join(cells) + " |")
    cond = result.get("conditions")
    if cond:
        names = _names(cond)
        keys = list(cond[names[0]])
        out += ["", f"### Duration and location (supplemental Table 3; L = {max(result['lengths'])}, duration ×dt, "
                "target offset ×d; turn: the target's offset and facing turned by that many degrees about the last "
                "context root)", "", "| metric | method | " + " | ".join(keys) + " |", "|---|---|" + "---|" * len(keys)]
        for title_, key in [("Last-frame L2P", "last_l2p"), ("Foot skate (cm/frame)", "foot_skate"),
                            ("Foot skate, floor matched (cm/frame)", "foot_skate_matched"),
                            ("Lowest foot (cm above its contact height)", "lowest_foot"),
                            ("Judged its own style (judge)", "judge_accuracy"),
                            ("Judged static (judge)", "judge_static"),
                            ("Judged its own style (second judge)", "second_judge_accuracy"),
                            ("Judged static (second judge)", "second_judge_static")]:
            for n in names:
                if key in cond[n][keys[0]]:
                    out.append(f"| {title_} | {n} | " + " | ".join(_fmt(cond[n][c][key], key) for c in keys) + " |")
            ref = result.get("conditions_captured", {})
            if any(key in r for r in ref.values()):
                out.append(f"| {title_} | captured, replayed at that pace | " + " | ".join(
                    _fmt(ref[c][key], key) if key in ref.get(c, {}) else "—" for c in keys) + " |")
    st = result.get("style_transfer")
    if st:
        out += ["", f"### Style transfer, by the old style classifier (L = {st['length']}; style clip of another style, "
                f"{st['windows']} windows)", "",
                "Share of transitions the style classifier (which reads posture) calls the asked-for style, and the window's own style:", "",
                "| method | asked-for style | own style |", "|---|---|---|"]
        for n in _names({k: v for k, v in st.items() if isinstance(v, dict)}):
            out.append(f"| {n} | {100 * st[n]['asked_style']:.1f}% | {100 * st[n]['own_style']:.1f}% |")
    if result.get("style_controls"):
        out += _controls_report(result["style_controls"], result.get("judge_real"), result.get("style_judge"))
    if result.get("style_controls", {}).get("second"):
        out += _second_report(result["style_controls"], result.get("second_judge_real"), result.get("second_judge"))
    return "\n".join(out) + "\n"


def _fmt(v: float, key: str) -> str:
    if key.startswith(("style", "judge", "second_judge")):
        return f"{100 * v:.1f}%"
    return f"{v:.5f}" if key.startswith("npss") else f"{v:.3f}"


def plot(result: dict, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rsmt.io import atomic_path

    lengths = result["lengths"]
    keys = [("l2p", "L2P"), ("npss", "NPSS"), ("foot_skate", "foot skate (cm/frame)")]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for ax, (k, label) in zip(axes, keys):
        for n, rows in result["methods"].items():
            ax.plot(lengths, [rows[str(L)][k] for L in lengths], marker="o", label=n)
        if k == "foot_skate":
            ax.plot(lengths, [result["ground_truth"][str(L)]["foot_skate"] for L in lengths], "k--", label="ground truth")
        ax.set_xlabel("transition length (frames)")
        ax.set_title(label)
        ax.set_xticks(lengths)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def attention_figure(engine, w: Windows, style: str, path, L: int = 40) -> None:
    """Supplemental Figure 1: the state embedding's attention over the style tokens (rows) for every predicted frame
    (columns), for the first benchmark window of ``style``."""
    from rsmt.viz.render import plot_attention

    if style not in w.style:
        raise DataError(f"no benchmark window of style {style!r} (styles: {', '.join(sorted(set(w.style)))})")
    i = w.style.index(style)
    one = Windows(*(x[i:i + 1] for x in (w.positions, w.rotations, w.local, w.root, w.phase, w.contacts)),
                  w.style[i:i + 1], w.style_clip[i:i + 1], w.names[i:i + 1], w.split[i:i + 1])
    ModelMethod(engine)(one, L, None)
    plot_attention(engine.attention[0].cpu().numpy(), path, f"attention, style {style} ({w.names[i]}), L = {L}")


def run_benchmark(data: str, checkpoints: dict[str, str | None], json_out: str, report_out: str | None,
                  lengths=(10, 20, 40), seeds: int = 3, dataset: str | None = None, title: str | None = None,
                  classifier: str | None = None, conditions: bool = True, attention_style: str | None = None,
                  judge: str | None = None, second_judge: str | None = None) -> str:
    """Evaluate the sampler checkpoints (name → folder, None = bundled) and the baselines on ``data`` (a cache's
    held-out windows, or every clip of a BVH folder); write the JSON, and with ``report_out`` the Markdown, a plot
    (.png beside it) and the attention figure (-attention.png). ``classifier``: a style-classifier folder, None for
    the bundled one, "none" for no style scores; ``judge``: a style-judge folder for the style-control study, None for
    the bundled one, "none" for none; ``second_judge``: the same for the second judge, which reads the study's motion
    again (default: the bundled recurrent judge, :data:`SECOND_JUDGE`)."""
    from rsmt.inference.transition import Transition
    from rsmt.io import check_output_path

    check_output_path(json_out)
    if report_out:
        check_output_path(report_out)
    engines = {name: Transition(ck) for name, ck in checkpoints.items()}
    first = next(iter(engines.values()), None)
    scorer = None if classifier == "none" else _classifier(classifier, first)
    judge_ = None if judge == "none" else _classifier(judge, first, judge=True)
    second = None if second_judge == "none" or judge_ is None else \
        _classifier(second_judge, first, judge=True, default=SECOND_JUDGE)
    path = Path(data)
    with tempfile.TemporaryDirectory(prefix="rsmt-bench-") as tmp:
        if (path / "meta.json").exists():
            cache, all_clips = load_cache(path), False
        else:  # a folder of BVH files of a known layout: evaluate on all of it
            from rsmt.data.prepare import prepare

            prepare(dataset or _guess_layout(path), path, Path(tmp) / "cache", augment=False)
            cache, all_clips = load_cache(Path(tmp) / "cache"), True
        if first is not None and cache.skeleton.names != first.skeleton.names:
            raise SkeletonError(f"{data}: its skeleton ({cache.skeleton.num_joints} joints) does not match the "
                                f"checkpoint's ({first.config['dataset']}, {first.skeleton.num_joints} joints)")
        torch.manual_seed(0)
        left_out = trained_takes(engines.values())
        w = build_windows(cache, first, all_clips, left_out)
        skeleton, spec = cache.skeleton, cache.spec
    methods = {name: ModelMethod(e) for name, e in engines.items()}
    methods["interpolation"] = interpolation
    methods["zero_velocity"] = zero_velocity
    result = evaluate(methods, w, skeleton, spec, lengths, seeds, classifier=scorer,
                      conditions=CONDITIONS if conditions else None, judge=judge_, second_judge=second)
    result["data"] = str(data)
    result["checkpoints"] = {k: str(v) if v else "bundled" for k, v in checkpoints.items()}
    if left_out:
        result["left_out_takes"] = sorted(left_out)
    if scorer is not None:
        result["style_classifier"] = {"folder": str(classifier or "bundled"), "styles": scorer.styles}
    if judge_ is not None:
        result["style_judge"] = {"folder": str(judge or "bundled"), "styles": judge_.styles,
                                 "sessions": judge_.sessions, "architecture": judge_.architecture}
    if second is not None:
        result["second_judge"] = {"folder": str(second_judge or f"bundled {SECOND_JUDGE}"), "styles": second.styles,
                                  "architecture": second.architecture}
    atomic_write_json(json_out, result)
    text = report(result, title or f"Benchmark on {data}")
    if report_out:
        atomic_write_text(report_out, text)
        plot(result, Path(report_out).with_suffix(".png"))
        if first is not None and first.model.cfg.use_attention:
            style = attention_style or sorted(set(w.style))[0]
            attention_figure(first, w, style, Path(report_out).with_name(Path(report_out).stem + "-attention.png"),
                             max(lengths))
    return text


def _classifier(folder: str | None, engine, judge: bool = False, default: str | None = None):
    """The style classifier (``judge``: the style judge; ``default``: the bundled model of that name where ``folder``
    is None), or None where there is none (not bundled) or it was trained on another skeleton."""
    from rsmt.assets import bundled
    from rsmt.evaluation import judge as J
    from rsmt.evaluation import style as S

    kind, load, what = (J.KIND, J.load_style_judge, "style judge") if judge else \
        (S.KIND, S.load_style_classifier, "style classifier")
    if folder is None and not (bundled(default or kind) / "model.safetensors").exists():
        return None
    c = load(folder if folder is not None or default is None else bundled(default))
    if engine is not None and c.skeleton_names != engine.skeleton.names:
        if folder:
            raise DataError(f"{what} {folder} was trained on another skeleton than the checkpoint's")
        return None
    return c


def _guess_layout(path: Path) -> str:
    """The registered dataset source whose layout the folder has."""
    source = registry.detect(path)
    if source is None:
        kinds = ["a cache"] + [s.described for s in registry.sources()]
        raise DataError(f"{path}: unknown dataset layout (neither {', '.join(kinds[:-1])} nor {kinds[-1]})")
    return source.name
