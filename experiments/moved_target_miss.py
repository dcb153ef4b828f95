"""What a moved target's last-frame miss is made of: at the benchmark's L = 40 with the target's root offset scaled by
d (Table 3: 1, 2, −1), the generated last frame against the target pose, split into the root's miss on the ground,
the facing's miss and the posture's (joints relative to the root), how far the root went along the asked offset, and
the root's last step along the target's facing against the target's own (its frame before to it).

    .venv/bin/python experiments/moved_target_miss.py --data cache/bandai [--checkpoint RUN] [--every 2] [--json OUT]

The windows, the moved targets and the runner are the benchmark's (:mod:`rsmt.evaluation.benchmark`): the whole
target pose and the frame before it move together, so a moved target keeps the captured velocity it had.
"""

from __future__ import annotations

import numpy as np

from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.evaluation.baselines import ModelMethod
from rsmt.evaluation.studies import probe_arguments, probe_windows
from rsmt.evaluation.windows import moved_target
from rsmt.io import atomic_write_json

L = 40
DISTANCES = (1.0, 2.0, -1.0)


def split_miss(p: np.ndarray, before: np.ndarray, target: np.ndarray, target_before: np.ndarray, start: np.ndarray,
               spec) -> dict:
    """Last generated frames p (N, J, 3) (``before``: the frame before them) against target poses (N, J, 3) (and their
    frames before); start (N, 3) the last context root."""
    root = np.linalg.norm((p[:, 0] - target[:, 0])[:, [0, 2]], axis=-1)
    posture = np.linalg.norm((p - p[:, :1]) - (target - target[:, :1]), axis=-1).mean(-1)
    cos = (spec.facing(p) * spec.facing(target)).sum(-1)
    facing = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    want, got = (target[:, 0] - start)[:, [0, 2]], (p[:, 0] - start)[:, [0, 2]]
    progress = (got * want).sum(-1) / np.maximum((want * want).sum(-1), 1e-6)
    ahead = spec.facing(target)
    step = ((p[:, 0] - before[:, 0]) * ahead).sum(-1)
    target_step = ((target[:, 0] - target_before[:, 0]) * ahead).sum(-1)
    r = lambda x: round(float(x), 2)  # noqa: E731
    return {"root_cm": {"median": r(np.median(root)), "mean": r(root.mean())},
            "facing_deg": {"median": r(np.median(facing)), "mean": r(facing.mean())},
            "posture_cm_per_joint": r(posture.mean()), "progress_median": r(np.median(progress)),
            "last_step_ahead_cm": {"median": r(np.median(step)), "target_median": r(np.median(target_step))}}


def main() -> None:
    a = probe_arguments(__doc__, every=2)
    engine, cache, w = probe_windows(a)
    method = ModelMethod(engine, batch=len(w.positions))
    out = {"windows": int(len(w.positions)), "checkpoint": a.checkpoint or "bundled", "length": L, "by_distance": {}}
    for d in DISTANCES:
        p, _ = method(w, L, cache.skeleton, distance=d)
        target = moved_target(w, L, d)
        row = split_miss(p[:, -1], p[:, -2], target[:, 1], target[:, 0], w.positions[:, CONTEXT - 1, 0], cache.spec)
        out["by_distance"][f"d={d:g}"] = row
        print(f"d = {d:+g}: root {row['root_cm']['median']:5.2f} cm (median; mean {row['root_cm']['mean']:5.2f}), "
              f"facing {row['facing_deg']['median']:4.1f}° (median; mean {row['facing_deg']['mean']:4.1f}), "
              f"posture {row['posture_cm_per_joint']:5.2f} cm/joint, along the offset {row['progress_median']:.2f}, "
              f"last step {row['last_step_ahead_cm']['median']:+.2f} cm ahead (the target's "
              f"{row['last_step_ahead_cm']['target_median']:+.2f})")
    if a.json:
        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
