"""A second opinion on the style controls: another style judge, of another model family, trained here on the same
training takes with another seed, and the style-control study (transfer S2, switch S3) run again by it.

    .venv/bin/python benchmarks/second_judge.py --data cache/bandai [--checkpoint NAME=FOLDER ...] \
        --json benchmarks/results/second-judge.json --report benchmarks/results/second-judge.md

The bundled style judge (:mod:`rsmt.models.judge`) is a dilated convolution network over per-frame motion features.
This one is a multinomial logistic regression on each crop's *summary statistics* of those features (mean, standard
deviation and mean absolute value of every feature over the crop's frames): no temporal model, no network, so it
cannot share the bundled judge's learnt blind spots, only the features' (which are motion, not pose: a held pose has
all zeros). Like the bundled judge it has a ``static`` class, fitted on held poses and interpolations, so the trivial
methods must be judged static before its verdict on a sampler means anything. It judges 40-frame crops (the study's
L = 40), is fitted once per run (seconds) and never saved, and no training loss uses it. With ``--family neighbours``
a third family judges instead: the same summaries with no fitted weights, each crop given the vote of its
:data:`NEIGHBOURS` nearest training crops (which real crops the motion is nearest, where a regression may
extrapolate). With ``--family recurrent`` a fourth: a GRU over the per-frame features themselves, fitted here by Adam
(:func:`fit_recurrent`), a model of the frames' time course as the bundled judge is, of another architecture.

It knows every style of the cache, the bundled judge's and those no sampler trained on (the ``unseen`` split, e.g.
Bandai-Namco's youthful): an unseen style's crops come from every other one of its takes (sorted by clip, the first,
third, ...), so the benchmark can ask for that style too, and its accuracy on real frames is counted on the windows
of the takes it was not fitted on. With ``--trained-only`` it knows the bundled judge's styles alone, fitted on the
training takes alone: where the two judges then agree, their difference is the unseen style's.

Reported, through :func:`rsmt.evaluation.benchmark.evaluate`: its accuracy on the held-out windows' real frames, and
for each method the shares it judges the asked-for style Y and the context's X under S2 and S3 (the bundled judge's
numbers for the same samplers are in ``results/controls.md``).
"""

from __future__ import annotations

import argparse
import time
from collections import Counter

import numpy as np
import torch

from rsmt.data.cache import load_cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.evaluation.baselines import ModelMethod, interpolation, zero_velocity
from rsmt.evaluation.judge import load_style_judge
from rsmt.evaluation.report import by_style_table
from rsmt.evaluation.scoring import evaluate
from rsmt.evaluation.studies import footer, load_engines, publish
from rsmt.evaluation.style_controls import judged_as
from rsmt.evaluation.windows import build_windows, style_donors, trained_takes
from rsmt.models.judge import STATIC, JudgeConfig, StyleJudge, motion_features
from rsmt.training.classifier import JudgeCrops, JudgeTrainConfig, fitting_clips

L = 40


def summary(x: np.ndarray) -> np.ndarray:
    """(N, T, F) per-frame features -> (N, 3F): mean, standard deviation and mean absolute value over the frames."""
    return np.concatenate([x.mean(1), x.std(1), np.abs(x).mean(1)], axis=-1)


class StatsJudge:
    """The duck type of :class:`rsmt.evaluation.judge.StyleJudgeScorer` that the benchmark's style code reads
    (``styles``, ``classes``, ``static``, ``logits``, ``predict``, ``probabilities``, ``session_of``)."""

    def __init__(self, spec, styles: list[str], mean, std, weight, bias, sessions):
        self.spec, self.styles, self.classes = spec, list(styles), list(styles) + [STATIC]
        self.static = len(self.styles)
        self.mean, self.std, self.weight, self.bias, self.sessions = mean, std, weight, bias, sessions
        self.fitted_takes: set[str] = set()  # held-out takes it was fitted on (the benchmark scores it on the others)

    def logits(self, positions, rotations) -> np.ndarray:
        p, q = np.asarray(positions, np.float64), np.asarray(rotations, np.float64)
        x = summary(motion_features(p, q, self.spec))
        return ((x - self.mean) / self.std) @ self.weight + self.bias

    def probabilities(self, positions, rotations) -> np.ndarray:
        z = self.logits(positions, rotations)
        e = np.exp(z - z.max(-1, keepdims=True))
        return e / e.sum(-1, keepdims=True)

    def predict(self, positions, rotations) -> np.ndarray:
        return self.logits(positions, rotations).argmax(-1)

    def session_of(self, style: str) -> int:
        return next((i for i, g in enumerate(self.sessions) if style in g), -1)


NEIGHBOURS = 15  # the neighbour judge's vote: this many nearest training crops
FAMILIES = ("regression", "neighbours", "recurrent")  # --family


class NeighbourJudge(StatsJudge):
    """The same standardised summaries, judged by their :data:`NEIGHBOURS` nearest training crops (Euclidean): the
    logits are the log of each class's share of the votes. No fitted weights at all: it says which real crops a
    motion is nearest, where the regression may extrapolate."""

    def __init__(self, spec, styles, mean, std, crops, labels, sessions):
        super().__init__(spec, styles, mean, std, None, None, sessions)
        self.crops, self.labels = crops, labels

    def logits(self, positions, rotations) -> np.ndarray:
        p, q = np.asarray(positions, np.float64), np.asarray(rotations, np.float64)
        x = (summary(motion_features(p, q, self.spec)) - self.mean) / self.std
        d = (x ** 2).sum(1)[:, None] - 2 * x @ self.crops.T + (self.crops ** 2).sum(1)[None]
        near = self.labels[np.argpartition(d, NEIGHBOURS, axis=1)[:, :NEIGHBOURS]]
        votes = np.stack([(near == c).sum(1) for c in range(len(self.classes))], axis=1) / NEIGHBOURS
        return np.log(votes + 1e-6)


class RecurrentJudge(StatsJudge):
    """A recurrent network over the per-frame motion features, fitted here: a temporal model, as the bundled judge
    is, of another architecture: the library's recurrent style judge (:class:`rsmt.models.judge.StyleJudge`,
    ``architecture="recurrent"``: a GRU, no convolution, no pooling over a dilated stack; it standardises its
    inputs), trained by this script on another seed and schedule."""

    def __init__(self, spec, styles, net: StyleJudge, sessions):
        super().__init__(spec, styles, None, None, None, None, sessions)
        self.net = net.eval()

    def logits(self, positions, rotations) -> np.ndarray:
        p, q = np.asarray(positions, np.float64), np.asarray(rotations, np.float64)
        with torch.no_grad():
            return self.net(torch.from_numpy(motion_features(p, q, self.spec)).float()).double().numpy()


def fit_recurrent(crops, t, styles, sessions, batches: int, seed: int) -> tuple[RecurrentJudge, dict]:
    """The GRU, by Adam (lr 2e-3, then 2e-4 for the last fifth) on ``batches`` × 8 fresh batches of 256 crops, the
    features standardised by the first 8 batches' mean and std."""
    first = np.concatenate([crops.train_batch(s, t).features.numpy() for s in range(8)])
    mean, std = first.mean((0, 1)), np.maximum(first.std((0, 1)), 1e-6)
    torch.manual_seed(seed)
    cfg = JudgeConfig(features=int(first.shape[-1]), num_styles=len(styles),
                      channels=96, dropout=0.0, architecture="recurrent")
    net = StyleJudge(cfg, {"mean": mean, "std": std})
    opt = torch.optim.Adam(net.parameters(), lr=2e-3)
    updates, right, seen, static = batches * 8, 0, 0, 0
    for step in range(updates):
        if step == updates * 4 // 5:
            for g in opt.param_groups:
                g["lr"] = 2e-4
        b = crops.train_batch(step, t)
        static += int((b.labels == len(styles)).sum())
        z = net(b.features.float())
        loss = torch.nn.functional.cross_entropy(z, b.labels)
        opt.zero_grad()
        loss.backward()
        opt.step()
        if step >= updates - 40:  # the training accuracy of the last 40 batches
            right, seen = right + int((z.argmax(-1) == b.labels).sum()), seen + len(b.labels)
    judge = RecurrentJudge(crops.spec, styles, net.eval(), sessions)
    return judge, {"crops": updates * t.batch_size, "static_crops": static, "train_accuracy": right / seen,
                   "updates": updates, "hidden": cfg.channels, "features": int(first.shape[-1])}


def fit(cache, styles: list[str], sessions, seed: int, batches: int, l2: float,
        clips: list[int], family: str = "regression") -> tuple[StatsJudge, dict]:
    """Fit the regression (by L-BFGS), or keep the crops of the neighbour judge, on ``batches`` × 256 crops of L
    frames (15% static) of the cache's ``clips``; or fit the recurrent judge (:func:`fit_recurrent`) on 8 times as
    many, drawn fresh each update."""
    crops = JudgeCrops(cache, "train", styles, clips=clips)
    t = JudgeTrainConfig(seed=seed, batch_size=256, min_length=L, max_length=L, long_fraction=0.0)
    if family == "recurrent":
        judge, info = fit_recurrent(crops, t, styles, sessions, batches, seed)
        judge.fitted_takes = set(cache.take_names(clips))
        return judge, {"family": family, "seed": seed, "styles": styles, **info}
    xs, ys = [], []
    for step in range(batches):
        b = crops.train_batch(step, t)
        xs.append(summary(b.features.numpy().astype(np.float64))), ys.append(b.labels.numpy())
    x, y = np.concatenate(xs), np.concatenate(ys)
    mean, std = x.mean(0), np.maximum(x.std(0), 1e-6)
    fitted = set(cache.take_names(clips))
    info = {"family": family, "crops": int(len(y)), "static_crops": int((y == len(styles)).sum()),
            "features": int(x.shape[1]), "seed": seed, "styles": styles}
    if family == "neighbours":
        judge = NeighbourJudge(cache.spec, styles, mean, std, (x - mean) / std, y, sessions)
        judge.fitted_takes = fitted
        return judge, {**info, "neighbours": NEIGHBOURS}
    X, Y = torch.from_numpy((x - mean) / std), torch.from_numpy(y)
    W = torch.zeros(X.shape[1], len(styles) + 1, dtype=torch.float64, requires_grad=True)
    c = torch.zeros(len(styles) + 1, dtype=torch.float64, requires_grad=True)
    opt = torch.optim.LBFGS([W, c], lr=1.0, max_iter=500, history_size=20, line_search_fn="strong_wolfe")

    def closure():
        opt.zero_grad()
        loss = torch.nn.functional.cross_entropy(X @ W + c, Y) + l2 * (W ** 2).sum()
        loss.backward()
        return loss

    opt.step(closure)
    with torch.no_grad():
        train_acc = float(((X @ W + c).argmax(-1) == Y).double().mean())
    judge = StatsJudge(cache.spec, styles, mean, std, W.detach().numpy(), c.detach().numpy(), sessions)
    judge.fitted_takes = fitted
    return judge, {**info, "train_accuracy": train_acc, "l2": l2}


def weighted(share: dict, counts: Counter, styles) -> float:
    """The share over the windows of ``styles`` from per-style shares and per-style window counts (NaN: none)."""
    n = sum(counts[s] for s in styles if s in share)
    return sum(share[s] * counts[s] for s in styles if s in share) / n if n else float("nan")


def by_group(result: dict, judge, w, trained: list[str]) -> dict:
    """Per method of :func:`evaluate`'s ``result``: S2 and S3 (clip Y) over the windows asking for a trained style,
    the same-style share judged the window's style over the windows of trained and of unseen styles, and what the
    unseen styles' same-style transitions were judged (class → windows)."""
    asked, own = Counter(style_donors(w)[0]), Counter(w.style)
    unseen = [s for s in judge.styles if s not in trained]
    out = {}
    for name, r in result["style_controls"]["methods"].items():
        judged = result["methods"][name][str(L)]["judged"]
        same = {s: c.get(s, 0) / sum(c.values()) for s, c in judged.items() if s in judge.styles}
        as_unseen = sum((Counter(judged[s]) for s in unseen if s in judged), Counter())
        out[name] = {"transfer_trained": weighted(r["transfer_by_style"], asked, trained),
                     "switch_trained": weighted(r["switch_by_style"], asked, trained),
                     "same_trained": weighted(same, own, trained), "same_unseen": weighted(same, own, unseen),
                     "same_by_style": same, "unseen_judged_as": dict(as_unseen.most_common())}
    return out


def describe(info: dict, pct) -> str:
    """The report's sentence on the judge that judged."""
    if info["family"] == "recurrent":
        return (f"A GRU ({info['hidden']} units) over each 40-frame crop's standardised motion features "
                f"({info['features']} per frame), its last and mean state into a linear head; {info['updates']} Adam "
                f"updates on {info['crops']} fresh training crops, {info['static_crops']} of them static; seed "
                f"{info['seed']}; training accuracy {pct(info['train_accuracy'])} (last 40 batches). ")
    return ((f"The {info['neighbours']} nearest training crops (votes)" if info["family"] == "neighbours" else
             "A multinomial logistic regression") + " on each 40-frame crop's mean, std and mean |x| of the motion "
            f"features ({info['features']} inputs; {info['crops']} training crops, {info['static_crops']} of them "
            f"static; seed {info['seed']}" +
            (f"; training accuracy {pct(info['train_accuracy'])}). " if "train_accuracy" in info else "). "))


def report(result: dict, info: dict, meta: dict) -> str:
    pct = lambda x: "—" if x != x else f"{100 * x:.1f}%"  # noqa: E731
    st, real = result["style_controls"], result["judge_real"][str(L)]  # on the takes it was not fitted on
    lines = [f"## The style controls by a second judge (L = {L}, {meta['windows']} held-out windows of {meta['data']})",
             "", describe(info, pct) +
             f"Styles: {', '.join(info['styles'])}. On the real frames of the {real['windows']} held-out windows of "
             f"takes it was not fitted on: **{pct(real['accuracy'])}** right.", "",
             f"Trained styles: the {len(info['trained'])} the samplers trained on ({', '.join(info['trained'])}); "
             "the S2 and S3 columns for them count the windows asking for one of them, the same-style column the "
             "windows of one of them (and of the other styles: unseen).", "",
             "| method | S2: Y / X | S2 static | S3 clip Y: Y / X | S3 clip X: Y / X | same-style: right / static | "
             "S2 Y, trained styles | S3 Y, trained styles | same-style right: trained / unseen |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, r in st["methods"].items():
        t, s3, s3x = r["transfer"], r["switch"], r["switch_own_clip"]
        m, g = result["methods"][name][str(L)], result["by_group"][name]
        lines.append(f"| {name} | {pct(t['asked'])} / {pct(t['own'])} | {pct(t['static'])} | {pct(s3['asked'])} / "
                     f"{pct(s3['own'])} | {pct(s3x['asked'])} / {pct(s3x['own'])} | {pct(m['judge_accuracy'])} / "
                     f"{pct(m['judge_static'])} | {pct(g['transfer_trained'])} | {pct(g['switch_trained'])} | "
                     f"{pct(g['same_trained'])} / {pct(g['same_unseen'])} |")
    judged = {n: g["unseen_judged_as"] for n, g in result["by_group"].items() if g["unseen_judged_as"]}
    if judged:
        lines += ["", "Same-style windows of the unseen styles (context, target and style clip of one), judged:", ""]
        lines += [f"- {n}: " + ", ".join(f"{k} {v}" for k, v in c.items()) for n, c in judged.items()]
    for y, c in result.get("real_unknown_judged", {}).items():
        lines += ["", f"The real frames of the {sum(c.values())} windows of `{y}`, a style it does not know, judged: " +
                  ", ".join(f"{k} {v}" for k, v in c.items())]
    lines += by_style_table(st)
    first = next(iter(st["methods"]))  # the first sampler: what its transfers were judged where they missed
    missed = {y: {k: v for k, v in c.items() if k != y} for y, c in st["methods"][first]["transfer_judged"].items()}
    lines += ["", f"{first}'s S2 windows asking for each style, judged otherwise (class: windows):", ""]
    lines += [f"- {y} ({sum(st['methods'][first]['transfer_judged'][y].values())}): " +
              (", ".join(f"{k} {v}" for k, v in c.items()) or "none") for y, c in missed.items()]
    lines += ["", footer(meta)]
    return "\n".join(lines) + "\n"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", required=True, help="cache from `rsmt prepare` (training takes and held-out windows)")
    p.add_argument("--checkpoint", action="append", default=[], metavar="NAME=FOLDER[@W]",
                   help="a sampler to judge (FOLDER 'bundled': the bundled one; @W: at style strength W); default: "
                        "rsmt=bundled")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--batches", type=int, default=80,
                   help="training crops, in batches of 256 (the GRU: 8 times as many)")
    p.add_argument("--l2", type=float, default=1e-3, help="weight decay of the regression")
    p.add_argument("--family", choices=FAMILIES, default="regression",
                   help="the judge: the regression, the nearest training crops' vote on the same summaries, or a GRU "
                        "over the frames")
    p.add_argument("--trained-only", action="store_true",
                   help="know only the samplers' training styles (the bundled judge's), as the bundled judge does")
    p.add_argument("--json", required=True)
    p.add_argument("--report", default=None)
    a = p.parse_args()
    torch.set_num_threads(1)
    t0 = time.perf_counter()
    checkpoints = dict(c.split("=", 1) for c in a.checkpoint) or {"rsmt": "bundled"}
    engines = load_engines(checkpoints)
    cache = load_cache(a.data)
    bundled = load_style_judge()  # only for its class list and capture sessions: the same styles, the same order
    styles, clips = ((list(bundled.styles), cache.clip_indices("train")) if a.trained_only
                     else fitting_clips(cache, bundled.styles))
    judge, info = fit(cache, styles, bundled.sessions, a.seed, a.batches, a.l2, clips, a.family)
    torch.manual_seed(0)
    w = build_windows(cache, next(iter(engines.values())), leave_out=trained_takes(engines.values()))
    methods = {**{n: ModelMethod(e) for n, e in engines.items()}, "interpolation": interpolation,
               "zero_velocity": zero_velocity}
    result = evaluate(methods, w, cache.skeleton, cache.spec, (L,), seeds=1, judge=judge)
    result["by_group"] = by_group(result, judge, w, bundled.styles)
    info["trained"] = list(bundled.styles)
    sl = slice(CONTEXT, CONTEXT + L)
    unknown = np.array([s not in judge.styles for s in w.style])  # windows of a style this judge does not know
    if unknown.any():  # what their real frames are judged (with --trained-only: the unseen style's)
        result["real_unknown_judged"] = judged_as(judge.predict(w.positions[unknown, sl], w.rotations[unknown, sl]),
                                                  judge, [s for s, u in zip(w.style, unknown) if u])
    meta = {"data": a.data, "windows": int(len(w.positions)), "checkpoints": checkpoints,
            "wall_s": round(time.perf_counter() - t0, 1)}
    out = {**meta, "judge": info, "judge_real_unfitted": result["judge_real"][str(L)],
           "style_controls": result["style_controls"],
           "real_unknown_judged": result.get("real_unknown_judged", {}),
           "by_group": result["by_group"],
           "same_style": {n: {k: m[str(L)][k] for k in ("judge_accuracy", "judge_static")}
                          for n, m in result["methods"].items()}}
    publish(a, out, report(result, info, meta))


if __name__ == "__main__":
    main()
