"""The style judge on the benchmark's windows: its reading of real windows, and the style controls (transfer S2,
switch S3, effect size; docs/design.md §5.6).
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from tqdm import tqdm

from rsmt.data import features
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.evaluation.baselines import ModelMethod
from rsmt.evaluation.windows import Windows, style_donors, swap_styles, switch_windows
from rsmt.motion import quat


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
