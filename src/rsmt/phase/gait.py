"""The gait cycle measured from foot contacts: a reference the phase channels' frequencies are checked against.

Contacts come from foot speed (:func:`rsmt.motion.contacts.speed_contacts`, docs/design.md §1.5); a foot is down while
the larger of its ankle and toe weights is above 0.5. A cycle runs from one touch-down of the left foot to its next, so
a walk is about 1 Hz (two steps per cycle).
"""

from __future__ import annotations

import numpy as np

from rsmt.motion.contacts import speed_contacts
from rsmt.motion.spec import BoundSpec

MIN_CYCLE_S = 0.4  # touch-downs closer than this are one contact flickering


def touchdowns(positions: np.ndarray, spec: BoundSpec, fps: float, side: str = "left") -> np.ndarray:
    """Frames where the ``side`` foot comes down: rising edges of its contact (max over ankle and toe > 0.5)."""
    w = speed_contacts(np.asarray(positions, dtype=np.float64), spec.feet)  # (T, 4): L ankle, L toe, R ankle, R toe
    down = (w[:, :2] if side == "left" else w[:, 2:]).max(axis=1) > 0.5
    rising = np.flatnonzero(down[1:] & ~down[:-1]) + 1
    kept: list[int] = []
    for f in rising:
        if not kept or f - kept[-1] >= MIN_CYCLE_S * fps:
            kept.append(int(f))
    return np.array(kept, dtype=np.int64)


def gait_frequency(positions: np.ndarray, spec: BoundSpec, fps: float, side: str = "left") -> float | None:
    """Cycles per second from the median touch-down-to-touch-down period of one foot (None: fewer than 2 cycles)."""
    t = touchdowns(positions, spec, fps, side)
    if len(t) < 3:
        return None
    return float(fps / np.median(np.diff(t)))


def gait_agreement(model, positions: np.ndarray, spec: BoundSpec, fps: float, k: int = 3) -> dict:
    """How well the ``k`` strongest phase channels of a clip match its gait cycle: the gait frequency from left-foot
    touch-downs, each channel's median FFT frequency and phase velocity over the labelled frames, and the smallest
    relative error among the ``k`` (``None`` where the clip has fewer than two cycles or no labelled frame)."""
    from rsmt.data.phase_features import root_local_velocities
    from rsmt.phase.label import label_velocities, strongest_channels

    gait = gait_frequency(positions, spec, fps)
    lab = label_velocities(model, root_local_velocities(positions, spec))
    if not lab.valid.any():
        return {"gait_hz": gait, "channels": [], "fft_hz": [], "velocity_hz": [], "fft_error": None,
                "velocity_error": None}
    top = strongest_channels(lab, k)
    fft = np.median(lab.frequency[lab.valid][:, top], axis=0)
    vel = np.median(lab.velocity[lab.valid][:, top], axis=0)

    def err(f):
        return None if gait is None else float(np.min(np.abs(f - gait)) / gait)

    return {"gait_hz": gait, "channels": top, "fft_hz": [round(float(x), 4) for x in fft],
            "velocity_hz": [round(float(x), 4) for x in vel], "fft_error": err(fft), "velocity_error": err(vel)}


def gait_check(model, cache=None, files=(), source: str = "files") -> dict:
    """:func:`gait_agreement` over clips a model never saw, grouped by (set, content): the cache's held-out source
    clips (test and unseen splits) and BVH ``files`` (Bandai names ``dataset-N_{content}_{style}_{take}.bvh``).
    Returns ``{"groups": [...], "clips": [...]}``; a group counts the clips whose best channel is within 25%."""
    from pathlib import Path

    from rsmt.data.clips import load_clip

    rows = []
    if cache is not None:
        spec = cache.spec
        for i, c in enumerate(cache.clips):
            if c["split"] != "train" and c["augmentation"] == "none":
                pos = cache.arrays["positions"][cache.clip_frames(i)].astype(np.float64)
                rows.append({"set": f"cache-{c['split']}", "content": c["content"], "name": c["name"],
                             **gait_agreement(model, pos, spec, cache.fps)})
    for p in files:
        motion, spec = load_clip(p, fps=model.config.fps)
        parts = Path(p).stem.split("_")
        rows.append({"set": source, "content": parts[1] if len(parts) >= 3 else "clip", "name": Path(p).stem,
                     **gait_agreement(model, motion.positions(), spec, motion.fps)})
    groups: dict[tuple, list] = {}
    for r in rows:
        if r["gait_hz"] is not None and r["fft_error"] is not None:
            groups.setdefault((r["set"], r["content"]), []).append(r)
    table = []
    for (s, c), rs in sorted(groups.items()):
        fe, ve = np.array([r["fft_error"] for r in rs]), np.array([r["velocity_error"] for r in rs])
        table.append({"set": s, "content": c, "clips": len(rs),
                      "median_gait_hz": round(float(np.median([r["gait_hz"] for r in rs])), 3),
                      "fft_within_25pct": int((fe < 0.25).sum()), "velocity_within_25pct": int((ve < 0.25).sum()),
                      "median_fft_error": round(float(np.median(fe)), 4),
                      "median_velocity_error": round(float(np.median(ve)), 4)})
    return {"groups": table, "clips": rows, "not_measured": [r["name"] for r in rows if r["gait_hz"] is None]}
