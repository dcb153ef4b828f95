"""The controls study: one row per sampler (the recipe's ablations), on the benchmark's held-out windows at L = 40.

    .venv/bin/python benchmarks/controls.py --data cache/bandai --checkpoint bundled=bundled \
        --checkpoint recipe=runs/sampler-ctl --json benchmarks/results/controls.json \
        --report benchmarks/results/controls.md

For each sampler, through the same code as ``rsmt benchmark`` (:func:`rsmt.evaluation.benchmark.evaluate`, the style
judge, Table 3's conditions) and against the issue's targets: same-style quality (L2P, NPSS, foot skate over ground
truth's), the style controls (transfer S2, switch S3: share judged the asked-for style Y and the context's X; effect
size), the moved target (last-frame L2P at d = 2 and d = −1 over the unmoved one) and the halved duration (foot skate at
dt = 0.5 over ground truth's). ``--every K`` keeps every K-th window (a quicker, noisier look while training);
``--with EARLIER.json`` adds the rows of earlier runs on the same windows to the report (with no ``--checkpoint``:
only merges them); ``--rename OLD=NEW`` relabels a row (e.g. the sampler that was bundled before).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import torch

from rsmt.data.cache import load_cache
from rsmt.evaluation.baselines import ModelMethod, interpolation, zero_velocity
from rsmt.evaluation.benchmark import _classifier
from rsmt.evaluation.scoring import CONDITIONS, evaluate
from rsmt.evaluation.studies import footer, load_engines, publish, subset
from rsmt.evaluation.windows import build_windows, trained_takes

L = 40
TARGETS = {"s2": 0.50, "s3": 0.75, "effect": 3.0, "moved": 2.0, "dt_skate": 2.0, "skate": 1.2}


def rows(result: dict) -> dict:
    """The study's numbers per method from :func:`evaluate`'s result."""
    gt_skate = result["ground_truth"][str(L)]["foot_skate"]
    out = {}
    for name, by_len in result["methods"].items():
        m = by_len[str(L)]
        r = {"l2p": m["l2p"], "npss": m["npss"], "foot_skate": m["foot_skate"], "skate_x_gt": m["foot_skate"] / gt_skate,
             "last_l2p": m["last_l2p"]}
        if "lowest_foot" in m:  # skate's guard (runs before session 20 have none)
            r.update({"lowest_foot": m["lowest_foot"], "lowest_foot_gt": result["ground_truth"][str(L)]["lowest_foot"]})
        gt_matched = result["ground_truth"][str(L)].get("foot_skate_matched")
        if "foot_skate_matched" in m:  # the floor-matched skate (runs before session 21 have none)
            r["skate_matched_x_gt"] = m["foot_skate_matched"] / gt_matched
        st = result.get("style_controls", {}).get("methods", {}).get(name)
        if st:
            r.update({"s2_asked": st["transfer"]["asked"], "s2_own": st["transfer"]["own"],
                      "s3_asked": st["switch"]["asked"], "s3_own": st["switch"]["own"],
                      "s3_own_clip_asked": st["switch_own_clip"]["asked"], "effect": st["effect"]["ratio"]})
        cond = result.get("conditions", {}).get(name)
        if cond:
            r.update({"d2_last_l2p": cond["dt=1, d=2"]["last_l2p"], "dm1_last_l2p": cond["dt=1, d=-1"]["last_l2p"],
                      "d2_x_unmoved": cond["dt=1, d=2"]["last_l2p"] / m["last_l2p"],
                      "dm1_x_unmoved": cond["dt=1, d=-1"]["last_l2p"] / m["last_l2p"],
                      "dt05_skate": cond["dt=0.5, d=1"]["foot_skate"],
                      "dt05_skate_x_gt": cond["dt=0.5, d=1"]["foot_skate"] / gt_skate})
            if "lowest_foot" in cond["dt=0.5, d=1"]:
                r["dt05_lowest_foot"] = cond["dt=0.5, d=1"]["lowest_foot"]
            if "foot_skate_matched" in cond["dt=0.5, d=1"]:
                r["dt05_skate_matched_x_gt"] = cond["dt=0.5, d=1"]["foot_skate_matched"] / gt_matched
            for k in ("90", "180"):  # turned targets (runs before session 19 have none)
                if f"turn={k}" in cond:
                    r[f"turn{k}_x_unmoved"] = cond[f"turn={k}"]["last_l2p"] / m["last_l2p"]
        out[name] = {k: round(float(v), 6) for k, v in r.items()}
    return out


def report(study: dict, meta: dict) -> str:
    pct = lambda x: f"{100 * x:.1f}%"  # noqa: E731
    t = TARGETS
    lines = [f"## Controls study (L = {L}, {meta['windows']} held-out windows of {meta['data']})", "",
             "Same-style: L2P, NPSS, foot skate (× ground truth's). Style (by the style judge): S2 and S3 as share "
             "judged the asked-for style Y / the context's X; effect size = distance between outputs under different "
             "style clips ÷ under different noise seeds. Moved target: last-frame L2P at d = 2 and d = −1 ÷ the "
             "unmoved one. dt = 0.5: foot skate ÷ ground truth's. Turned target: the same, with the target's offset "
             "and facing turned by 90° / 180° about the last context root (not an issue target). Lowest foot: the "
             "lowest foot joint's height above its contact height, cm, at L = 40 and at dt = 0.5 (skate's guard: feet "
             "held off the floor slide without counting). In brackets: the skate with each window's floor at its own "
             "median lowest foot, ÷ ground truth's scored so (the guard inside the measure; — for earlier rows).",
             "", "| method | L2P | NPSS | skate ×GT (floor-matched) | S2 Y / X | S3 Y / X | effect | d=2 ×unmoved | "
             "d=−1 ×unmoved | dt=0.5 skate ×GT (floor-matched) | turned 90° / 180° ×unmoved | "
             "lowest foot L=40 / dt=0.5 (cm) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, r in study.items():
        style = (f"{pct(r['s2_asked'])} / {pct(r['s2_own'])} | {pct(r['s3_asked'])} / {pct(r['s3_own'])} | "
                 f"{r['effect']:.2f}" if "s2_asked" in r else "— | — | —")
        matched = lambda k: f" ({r[k]:.2f})" if k in r else ""  # noqa: E731
        cond = (f"{r['d2_x_unmoved']:.2f} | {r['dm1_x_unmoved']:.2f} | {r['dt05_skate_x_gt']:.2f}"
                f"{matched('dt05_skate_matched_x_gt')}" if "d2_x_unmoved" in r else "— | — | —")
        turn = (f"{r['turn90_x_unmoved']:.2f} / {r['turn180_x_unmoved']:.2f}" if "turn90_x_unmoved" in r else "—")
        cm = lambda k: f"{r[k]:.2f}".replace("-0.00", "0.00") if k in r else "—"  # noqa: E731
        low = f"{cm('lowest_foot')} / {cm('dt05_lowest_foot')}" if "lowest_foot" in r else "—"
        lines.append(f"| {name} | {r['l2p']:.3f} | {r['npss']:.4f} | {r['skate_x_gt']:.2f}"
                     f"{matched('skate_matched_x_gt')} | {style} | {cond} | "
                     f"{turn} | {low} |")
    gt = next((r["lowest_foot_gt"] for r in study.values() if "lowest_foot_gt" in r), None)
    lines.append(f"| *target* | *within 10%* | *within 10%* | *≤ {t['skate']}* | *≥ {pct(t['s2'])} Y* | "
                 f"*≥ {pct(t['s3'])} Y* | *≥ {t['effect']:g}* | *≤ {t['moved']:g}* | *≤ {t['moved']:g}* | "
                 f"*≤ {t['dt_skate']:g}* | — | {'—' if gt is None else f'*captured: {gt:.2f}*'} |")
    lines += ["", footer(meta)]
    return "\n".join(lines) + "\n"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", required=True, help="cache from `rsmt prepare` (held-out windows)")
    p.add_argument("--checkpoint", action="append", default=[], metavar="NAME=FOLDER[@W]",
                   help="a sampler to study (FOLDER 'bundled' for the bundled one; @W: at style strength W); repeat "
                        "for each row (none, with --with: only merge earlier runs' rows)")
    p.add_argument("--baselines", action="store_true", help="also interpolation and zero velocity")
    p.add_argument("--every", type=int, default=1, help="keep every K-th window")
    p.add_argument("--with", dest="previous", action="append", default=[], metavar="JSON",
                   help="also report the rows of an earlier run of this script (same data and windows)")
    p.add_argument("--rename", action="append", default=[], metavar="OLD=NEW",
                   help="relabel a row of the report (an earlier run's too)")
    p.add_argument("--json", required=True)
    p.add_argument("--report", default=None)
    a = p.parse_args()
    if not a.checkpoint and not a.previous:
        p.error("give --checkpoint (a sampler to study) or --with (earlier runs to merge)")
    torch.set_num_threads(1)
    checkpoints = dict(c.split("=", 1) for c in a.checkpoint)
    if not checkpoints:  # merge only: the earlier runs' rows, on their windows
        first = json.loads(Path(a.previous[0]).read_text())
        meta = {k: first[k] for k in ("data", "windows", "every")} | {"checkpoints": {}, "wall_s": 0.0}
        return write(a, meta, {}, None)
    t0 = time.perf_counter()
    engines = load_engines(checkpoints)
    first = next(iter(engines.values()))
    cache = load_cache(a.data)
    torch.manual_seed(0)
    w = subset(build_windows(cache, first, leave_out=trained_takes(engines.values())), a.every)
    methods = {n: ModelMethod(e) for n, e in engines.items()}
    if a.baselines:
        methods.update(interpolation=interpolation, zero_velocity=zero_velocity)
    judge = _classifier(None, first, judge=True)
    result = evaluate(methods, w, cache.skeleton, cache.spec, (L,), seeds=1, conditions=CONDITIONS, judge=judge)
    meta = {"data": a.data, "windows": int(len(w.positions)), "every": a.every, "checkpoints": checkpoints,
            "wall_s": round(time.perf_counter() - t0, 1)}
    write(a, meta, rows(result), result)


def write(a, meta: dict, study: dict, result) -> None:
    """This run's rows after the earlier runs' (``--with``), to ``--json`` and ``--report``."""
    earlier, checkpoints = {}, {}
    for path in a.previous:  # earlier rows first, in the order given
        old = json.loads(Path(path).read_text())
        if (old["data"], old["windows"], old["every"]) != (meta["data"], meta["windows"], meta["every"]):
            raise SystemExit(f"{path}: another data set or windows than this run's")
        earlier.update(old["study"])
        checkpoints.update(old["checkpoints"])
        meta["wall_s"] = round(meta["wall_s"] + old["wall_s"], 1)
    study, meta["checkpoints"] = {**earlier, **study}, {**checkpoints, **meta["checkpoints"]}
    for old, _, new in (r.partition("=") for r in a.rename):
        if old not in study:
            raise SystemExit(f"--rename {old}={new}: no row {old!r}")
        study = {new if k == old else k: v for k, v in study.items()}
        meta["checkpoints"] = {new if k == old else k: v for k, v in meta["checkpoints"].items()}
    # every row; "evaluate" holds this run's full results (the earlier ones are in their own JSON files)
    publish(a, {**meta, "with": a.previous, "targets": TARGETS, "study": study,
                **({"evaluate": result} if result is not None else {})}, report(study, meta))


if __name__ == "__main__":
    main()
