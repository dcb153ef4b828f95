"""Does a style's clip act once the sampler has trained on some takes of that style? The unseen split's style (e.g.
Bandai-Namco's `youthful`) asked of samplers that never saw it and of samplers taught it from every other one of its
takes (`rsmt train sampler --unseen-takes SHARE`), judged on the other takes by a judge that knows it.

    .venv/bin/python benchmarks/unseen_style.py --data cache/bandai --judge runs/style-judge-seven \
        --checkpoint "rsmt=bundled" --checkpoint "taught=runs/sampler-taught@1.25" \
        --json benchmarks/results/unseen-style.json --report benchmarks/results/unseen-style.md

The judge must know the unseen style (`rsmt train judge --unseen-takes`, fitted on the same every-other takes as
`--unseen-takes` samplers are); the bundled judge does not. `--judge regression`, `neighbours` or `recurrent` judges
with second_judge.py's other families instead, fitted in the run on the training takes and those same unseen takes. The
windows and style clips are those of the benchmark less every take a sampler or the judge was fitted on, so each
number is on takes none of the models saw. Reported per sampler, at L = 40:

- **asked**: every window of a training style (the `test` takes) given the style clip of an unseen-style window (in
  turn): the share judged that style, and what the rest were judged;
- **same style**: the unseen style's own windows (context, target and style clip of it): the share judged right, and
  L2P and foot skate against their ground truth's;
- the training styles' windows: L2P and the share judged right, so that teaching a style is seen to cost them nothing
  (or what it costs), and S2 / S3 of the benchmark's style study over every asked-for style.

The trivial methods come first: a held pose and an interpolation must be judged `static`.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import torch

from rsmt.data.cache import load_cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.errors import RsmtError
from rsmt.evaluation.baselines import ModelMethod, interpolation, zero_velocity
from rsmt.evaluation.judge import load_style_judge
from rsmt.evaluation.scoring import Scorer
from rsmt.evaluation.studies import footer, load_engines, publish
from rsmt.evaluation.style_controls import judge_real, judge_scores, judged_as, style_controls, unfitted_windows
from rsmt.evaluation.windows import build_windows, trained_takes
from rsmt.training.classifier import fitting_clips, train_styles

sys.path.insert(0, str(Path(__file__).resolve().parent))
from second_judge import FAMILIES, fit  # noqa: E402

L = 40


def asked_unseen(methods: dict, w, judge, style: str, skeleton) -> dict:
    """Every `test` window given, in turn, the style clip of a window of ``style``: what each method's transitions
    are judged (the share judged ``style``, and class → windows)."""
    own = np.flatnonzero([s == style for s in w.style])
    test = w.take(np.array([s == "test" for s in w.split]))
    out = {"windows": int(len(test.positions)), "methods": {}}
    if not len(test.positions):
        return out
    test.style_clip = w.style_clip[own[np.arange(len(test.positions)) % len(own)]]
    for name, fn in methods.items():
        got = judge.predict(*fn(test, L, skeleton))
        out["methods"][name] = {"share": round(float((got == judge.styles.index(style)).mean()), 6),
                                "judged": judged_as(got, judge, [style] * len(got))[style]}
    return out


def report(result: dict, meta: dict) -> str:
    out = [f"## A style taught from some of its takes (L = {L}, {meta['windows']} held-out windows of {meta['data']})",
           "", f"Judge: `{meta['judge']}` ({', '.join(result['judge_styles'])}); left out: the "
           f"{len(meta['left_out'])} takes it or a sampler was fitted on. On the real frames of the remaining "
           f"windows it is **{100 * result['judge_real']['accuracy']:.1f}%** right.", ""]
    for style, a in result["asked"].items():
        same = result["same_style"][style]
        out += [f"Unseen style **`{style}`**: asked of the {a['windows']} windows of training styles (style clip of "
                f"a `{style}` window); same style: its {same['windows']} windows (real frames judged right "
                f"{100 * same['real_right']:.1f}%, foot skate {same['gt_skate']:.3f} cm/frame).", "",
                f"| method | asked: judged `{style}` | asked: judged otherwise (most) | same style: judged right | "
                f"same style: L2P | same style: foot skate | training styles: L2P | training styles: judged right | "
                "S2 / S3 (all asked styles) |", "|---|---|---|---|---|---|---|---|---|"]
        pct = lambda x: "—" if x is None or x != x else f"{100 * x:.1f}%"  # noqa: E731
        num = lambda x: "—" if x != x else f"{x:.3f}"  # noqa: E731
        for n, s in same["methods"].items():
            row = a["methods"].get(n, {"share": None, "judged": {}})
            other = ", ".join(f"{k} {v}" for k, v in list(row["judged"].items())[:3] if k != style) or "—"
            t, c = result["trained"][n], result["controls"][n]
            out.append(f"| {n} | {pct(row['share'])} | {other} | {pct(s['right'])} | {num(s['l2p'])} | "
                       f"{num(s['foot_skate'])} | {num(t['l2p'])} | {pct(t['right'])} | "
                       f"{pct(c['s2'])} / {pct(c['s3'])} |")
        out.append("")
    return "\n".join(out + [footer(meta)]) + "\n"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", required=True, help="cache from `rsmt prepare` (held-out windows)")
    p.add_argument("--judge", required=True,
                   help="a style judge that knows the unseen style (--unseen-takes), or 'regression' / 'neighbours' / "
                        "'recurrent': "
                        "second_judge.py's families, fitted here on the same takes (seed 7)")
    p.add_argument("--checkpoint", action="append", default=[], metavar="NAME=FOLDER[@W]",
                   help="a sampler (FOLDER 'bundled': the bundled one; @W: at style strength W); repeat")
    p.add_argument("--json", required=True)
    p.add_argument("--report", default=None)
    a = p.parse_args()
    try:
        run(a)
    except RsmtError as e:
        sys.exit(f"unseen_style.py: error: {e}")


def run(a) -> None:
    torch.set_num_threads(1)
    t0 = time.perf_counter()
    checkpoints = dict(c.split("=", 1) for c in a.checkpoint) or {"rsmt": "bundled"}
    engines = load_engines(checkpoints)
    cache = load_cache(a.data)
    if a.judge in FAMILIES:  # fitted on the training takes and every other unseen take, as second_judge.py does
        styles, clips = fitting_clips(cache, train_styles(cache))
        judge, _ = fit(cache, styles, load_style_judge().sessions, seed=7, batches=80, l2=1e-3, clips=clips,
                       family=a.judge)
    else:
        judge = load_style_judge(a.judge)
    trained = {c["style"] for c in cache.clips if c["split"] == "train"}
    unseen = [s for s in judge.styles if s not in trained]
    if not unseen:
        raise RsmtError(f"{a.judge}: the judge knows no style the cache does not train on (train it with "
                        "`rsmt train judge --unseen-takes`)")
    left_out = trained_takes(engines.values()) | set(judge.fitted_takes)
    torch.manual_seed(0)
    w = build_windows(cache, next(iter(engines.values())), leave_out=left_out)
    missing = [s for s in unseen if s not in w.style]
    if missing:
        raise RsmtError(f"{a.data}: no held-out window of {missing[0]!r} on a take no model was fitted on")
    methods = {"interpolation": interpolation, "zero_velocity": zero_velocity,
               **{n: ModelMethod(e) for n, e in engines.items()}}
    sl, nan = slice(CONTEXT, CONTEXT + L), float("nan")
    gt_p, gt_q = w.positions[:, sl], w.rotations[:, sl]
    sc = Scorer(w, cache.spec)  # the study's statistics and foot floor
    masks = {s: np.array([x == s for x in w.style]) for s in unseen}
    known = np.array([x in trained for x in w.style])
    k = unfitted_windows(judge, w)
    study = style_controls(methods, w, judge, L, cache.skeleton, cache.spec)["methods"] if len(set(w.style)) > 1 \
        else {}
    result = {"judge_styles": list(judge.styles),
              "judge_real": judge_real(judge, gt_p[k], gt_q[k], [s for s, x in zip(w.style, k) if x]), "asked": {},
              "same_style": {s: {"windows": int(k.sum()), "gt_skate": sc.skate(gt_p[k]),
                                 "real_right": float((judge.predict(gt_p[k], gt_q[k]) == judge.styles.index(s)).mean()),
                                 "methods": {}} for s, k in masks.items()},
              "trained": {}, "controls": {}}
    for name, fn in methods.items():
        pred_p, pred_q = fn(w, L, cache.skeleton)
        judged = judge_scores(judge, pred_p, pred_q, w.style)["judged"]
        result["trained"][name] = {
            "l2p": sc.motion(pred_p[known], pred_q[known], gt_p[known], gt_q[known])["l2p"] if known.any() else nan,
            "right": sum(judged.get(s, {}).get(s, 0) for s in trained) / known.sum() if known.any() else nan}
        st = study.get(name)  # none with a single style
        result["controls"][name] = {"s2": st["transfer"]["asked"] if st else nan,
                                    "s3": st["switch"]["asked"] if st else nan}
        for s, k in masks.items():
            m = sc.motion(pred_p[k], pred_q[k], gt_p[k], gt_q[k])
            result["same_style"][s]["methods"][name] = {"right": judged[s].get(s, 0) / int(k.sum()),
                                                        "l2p": m["l2p"], "foot_skate": m["foot_skate"]}
    for s in unseen:
        result["asked"][s] = asked_unseen(methods, w, judge, s, cache.skeleton)
    meta = {"data": a.data, "judge": a.judge, "windows": int(len(w.positions)), "left_out": sorted(left_out),
            "checkpoints": checkpoints, "wall_s": round(time.perf_counter() - t0, 1)}
    publish(a, {**meta, **result}, report(result, meta))


if __name__ == "__main__":
    main()
