"""Scoring the benchmark's methods (docs/design.md §5.2): the metrics of a run against its ground truth
(:class:`Scorer`), every method at every length and seed (:func:`evaluate`), Table 3's captured conditions and the
style transfer rows.
"""

from __future__ import annotations

import numpy as np
from tqdm import tqdm

from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.evaluation import metrics as M
from rsmt.evaluation.baselines import ModelMethod
from rsmt.evaluation.style_controls import judge_real, judge_scores, style_controls, unfitted_windows
from rsmt.evaluation.windows import Windows, moved_target, replayed, swap_styles
from rsmt.motion import quat
from rsmt.motion.contacts import contact_height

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
        self.floor = contact_height(P[:, self.feet, 1], w.contacts.reshape(-1, len(self.feet)))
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
