"""Where the targets of a cache's windows lie, seen from the last context frame: the angle between the character's
facing there and the root's offset to the target frame (L = 40 frames on), and the offset's length, for every
training window and for the benchmark's held-out windows with their targets as asked (d = 1) and moved (d = 2,
d = −1: the offset scaled by d, as in Table 3).

    .venv/bin/python experiments/target_directions.py --data cache/bandai [--stride 5] [--json OUT]

It tells which moved targets have any captured motion to learn from: a target behind the character (d = −1) is one
the training windows would have to show as a turn-around or a backward walk.
"""

from __future__ import annotations

import argparse

import numpy as np

from rsmt.data.cache import load_cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.evaluation.windows import select_windows
from rsmt.io import atomic_write_json

L = 40
BINS = (0, 30, 90, 150, 180)  # degrees between the facing and the target offset


def offsets(cache, starts: list[tuple[int, int]]) -> np.ndarray:
    """(N, 2) ground offsets (along the facing, to its left) from the last context root to the target root."""
    a, spec = cache.arrays, cache.spec
    g = np.array([cache.clip_frames(c).start + s for c, s in starts])
    last, tgt = a["positions"][g + CONTEXT - 1].astype(np.float64), a["positions"][g + CONTEXT + L - 1].astype(np.float64)
    f = spec.facing(last)
    d = (tgt[:, 0] - last[:, 0]) * np.array([1.0, 0.0, 1.0])
    ahead = (d * f).sum(-1)
    side = d[:, 0] * f[:, 2] - d[:, 2] * f[:, 0]
    return np.stack([ahead, side], -1)


def describe(off: np.ndarray) -> dict:
    angle = np.degrees(np.arctan2(np.abs(off[:, 1]), off[:, 0]))
    dist = np.linalg.norm(off, axis=-1)
    hist = np.histogram(angle, bins=BINS)[0] / max(len(off), 1)
    return {"windows": len(off),
            "angle_share": {f"{lo}-{hi}": round(float(h), 4) for lo, hi, h in zip(BINS[:-1], BINS[1:], hist)},
            "behind": round(float((off[:, 0] < 0).mean()), 4) if len(off) else 0.0,
            "distance_cm": {q: round(float(np.percentile(dist, p)), 1) for q, p in (("p10", 10), ("median", 50),
                                                                                   ("p90", 90), ("max", 100))}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True, help="cache from `rsmt prepare`")
    ap.add_argument("--stride", type=int, default=5, help="frames between training windows' starts")
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    cache = load_cache(args.data)
    out: dict = {"data": str(args.data), "length": L, "training": {}}
    train = [(c, s) for c, clip in enumerate(cache.clips) if clip["split"] == "train"
             for s in range(0, cache.clip_frames(c).stop - cache.clip_frames(c).start - CONTEXT - L + 1, args.stride)]
    off = offsets(cache, train)
    content = np.array([cache.clips[c].get("content") or "-" for c, _ in train])
    out["training"]["all"] = describe(off)
    for k in sorted(set(content)):
        out["training"][k] = describe(off[content == k])
    held = offsets(cache, select_windows(cache))
    out["held_out"] = {f"d={d:g}": describe(held * d) for d in (1, 2, -1)}
    print(f"{'windows':<28}{'n':>7}  " + "  ".join(f"{k + '°':>8}" for k in out["training"]["all"]["angle_share"]) +
          f"  {'behind':>7}  {'median cm':>9}")
    for name, r in [(f"training {k}", v) for k, v in out["training"].items()] + \
                   [(f"held-out {k}", v) for k, v in out["held_out"].items()]:
        print(f"{name:<28}{r['windows']:>7}  " + "  ".join(f"{100 * s:>7.2f}%" for s in r["angle_share"].values()) +
              f"  {100 * r['behind']:>6.2f}%  {r['distance_cm']['median']:>9.1f}")
    if args.json:
        atomic_write_json(args.json, out)
        print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
