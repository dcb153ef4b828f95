"""Supplemental Table 1: manifold and sampler trained on different datasets, each pair tested on each dataset.

    .venv/bin/python benchmarks/cross_dataset.py \
        --row AA=src/rsmt/assets/sampler --row BA=benchmarks/models/sampler-ba \
        --test A=cache/bandai --test B=cache/bandai-ds1 \
        --json benchmarks/results/cross-dataset.json --report benchmarks/results/cross-dataset.md

A row "XY" is a sampler trained on dataset Y on top of a manifold trained on dataset X (the paper's naming: "BA on A"
= manifold on B, sampler on A, tested on A). Each test set is a cache's held-out windows (test takes and unseen
styles), benchmarked exactly as ``rsmt benchmark`` does (65-frame windows, zero target noise); the interpolation
baseline is run on the same windows so that NPSS can be read as a ratio, and ground truth's foot skate is given.
"""

from __future__ import annotations

import argparse
import sys

from rsmt.data.cache import load_cache
from rsmt.errors import RsmtError
from rsmt.evaluation.baselines import ModelMethod, interpolation
from rsmt.evaluation.report import _fmt
from rsmt.evaluation.scoring import evaluate
from rsmt.evaluation.windows import build_windows
from rsmt.inference.transition import Transition
from rsmt.io import atomic_write_json, atomic_write_text, check_output_path

KEYS = [("L2P", "l2p"), ("NPSS (power-weighted)", "npss"), ("Foot skate (cm/frame)", "foot_skate")]


def pairs(items: list[str], what: str) -> dict[str, str]:
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name or not value:
            raise RsmtError(f"{what} {item!r}: expected NAME=PATH")
        out[name] = value
    return out


def run(rows: dict[str, str], tests: dict[str, str], lengths: tuple[int, ...]) -> dict:
    engines = {name: Transition(folder) for name, folder in rows.items()}
    result = {"lengths": list(lengths), "rows": rows, "tests": {}}
    for test, data in tests.items():
        cache = load_cache(data)
        w = build_windows(cache, next(iter(engines.values())))
        methods = {name: ModelMethod(e) for name, e in engines.items()}
        methods["interpolation"] = interpolation
        r = evaluate(methods, w, cache.skeleton, cache.spec, lengths, seeds=1, desc=f"on {test}")
        result["tests"][test] = {"data": data, "windows": r["windows"], "methods": r["methods"],
                                 "ground_truth": r["ground_truth"]}
    return result


def report(result: dict) -> str:
    lengths = [str(L) for L in result["lengths"]]
    rows = list(result["rows"])
    out = ["## Cross-dataset (supplemental Table 1)", "",
           "Row XY on T: manifold trained on X, sampler on Y, tested on T's held-out windows. "
           + "; ".join(f"{t}: {v['data']} ({v['windows']} windows)" for t, v in result["tests"].items()) + ".", "",
           "| metric | model | " + " | ".join(f"L = {L}" for L in lengths) + " |", "|---|---|" + "---|" * len(lengths)]
    for title, key in KEYS:
        for test, part in result["tests"].items():
            for name in rows + ["interpolation"]:
                vals = [part["methods"][name][L][key] for L in lengths]
                out.append(f"| {title} | {name} on {test} | " + " | ".join(_fmt(v, key) for v in vals) + " |")
            if key == "foot_skate":
                vals = [part["ground_truth"][L]["foot_skate"] for L in lengths]
                out.append(f"| {title} | ground truth on {test} | " + " | ".join(_fmt(v, key) for v in vals) + " |")
    out += ["", "NPSS ratio to interpolation on the same windows:", ""]
    for test, part in result["tests"].items():
        m = part["methods"]
        for name in rows:
            r = [m[name][L]["npss"] / max(m["interpolation"][L]["npss"], 1e-12) for L in lengths]
            out.append(f"- {name} on {test}: " + " / ".join(f"{x:.2f}" for x in r))
    return "\n".join(out) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--row", action="append", required=True, help="NAME=SAMPLER_FOLDER, e.g. BA=runs/sampler-ba")
    ap.add_argument("--test", action="append", required=True, help="NAME=CACHE, e.g. B=cache/bandai-ds1")
    ap.add_argument("--lengths", nargs="+", type=int, default=[10, 20, 40])
    ap.add_argument("--json", required=True)
    ap.add_argument("--report", default=None)
    args = ap.parse_args(argv)
    try:
        check_output_path(args.json)
        result = run(pairs(args.row, "--row"), pairs(args.test, "--test"), tuple(args.lengths))
    except RsmtError as e:
        print(f"cross_dataset: error: {e}", file=sys.stderr)
        return 2
    atomic_write_json(args.json, result)
    text = report(result)
    if args.report:
        atomic_write_text(args.report, text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
