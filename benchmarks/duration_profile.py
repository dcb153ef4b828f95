"""Where the halved duration's foot skate comes from: frame by frame over a transition, at the benchmark's L = 40 and
at dt = 0.5 (the same target in 20 frames), the foot skate, the lowest foot's height, the root's speed and the gait
phase's rate, against the captured frames, the captured frames played twice as fast and the captured frames replayed
by the training's eased time warp (from the context's speed up and back down to the target's, 2.33× between); and
at dt = 0.5 again with the target arriving twice as fast (the frame before it moved back), as a warp at one speed
has it. Then the sampler re-timed rather than asked for speed: its L = 40 transition, and the same target reached
over 36 frames, each replayed at a uniform speed in 20 frames (whether its own gait, played faster, would meet the
2×). The halved duration's skate, the sampler's and the captured frames' played twice as fast, over the walking
windows and over the runs apart (by the captured root's pace over the L frames, under or over ``RUN_PACE``). Last,
what captured motion does at the pace dt = 0.5 asks for: every 20-frame stretch of the cache's original
takes (all splits) binned by the root's pace, the stretches at twice each window's own pace (±10%), and the
stretches that follow 10 frames at under half their pace (a gait that doubles its speed within a transition).

    .venv/bin/python benchmarks/duration_profile.py --data cache/bandai [--checkpoint RUN] [--style-strength W] [--every 4] [--json OUT]

The windows, the contact heights and the skate measure are the benchmark's (:mod:`rsmt.evaluation.benchmark`); the
phase rate is the amplitude-weighted mean of each phase channel's angle step (radians per frame). Each skate is also
split by the foot's height: planted (at or under its contact height) and the 2.5 cm band above, and read on each
window's (each stretch's) own floor too (the benchmark's floor-matched skate).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import torch

from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.data.phase_features import from_phase_vector
from rsmt.evaluation.baselines import ModelMethod
from rsmt.evaluation.metrics import matched_floor, matched_skate, skate_terms
from rsmt.evaluation.scoring import Scorer
from rsmt.evaluation.studies import probe_arguments, probe_windows
from rsmt.evaluation.windows import replayed
from rsmt.io import atomic_write_json
from rsmt.training.controls import resample, warp_time

L = 40


def profile(p: np.ndarray, sc: Scorer) -> dict:
    """Per frame of ``p`` (N, T, J, 3; frame 0 the last context frame): skate contributions (v·w summed over windows and
    feet, over all weighted frames: they sum to the benchmark's skate), lowest foot height above its contact height,
    root speed; and the benchmark's skate over the whole (:meth:`Scorer.skate`, and floor-matched), split by the foot's
    height: at or under its contact height (weight 1: a planted foot that slides) and in the 2.5 cm above (lifting off
    or touching down), with each band's mean foot speed."""
    v, h, w = skate_terms(p, sc.feet, sc.floor)
    n = max(int((w > 0).sum()), 1)
    planted, near = h <= 0, (h > 0) & (w > 0)
    bands = {band: {"skate": round(float((v * w)[m].sum() / n), 3), "foot_speed_cm": round(float(v[m].mean()), 3),
                    "share_of_weighted": round(float(m.sum() / n), 3)}
             for band, m in (("planted", planted), ("near_floor", near))}
    return {"skate": sc.skate(p), "skate_matched": round(matched_skate(p, sc.feet, sc.floor), 3),
            "skate_by_height": bands, "skate_share": ((v * w).sum((0, 2)) / n).round(3).tolist(),
            "lowest_foot_cm": h.min(-1).mean(0).round(2).tolist(),
            "root_speed_cm": np.linalg.norm(np.diff(p[:, :, 0, [0, 2]], axis=1), axis=-1).mean(0).round(2).tolist()}


RUN_PACE = 6.0  # cm/frame: windows whose captured root goes this fast or faster over the L frames are runs (8-12)


def by_window_pace(seqs: dict[str, np.ndarray], wins, sc: Scorer) -> dict:
    """The skate of each sequence in ``seqs`` (name -> (N, T, J, 3), the windows of ``wins`` in order), plain and
    floor-matched, over the windows whose captured root went under ``RUN_PACE`` cm/frame over their L frames (walks
    and turns) and over the rest (runs), each also over the same windows' captured skate at their own pace."""
    own = wins.positions[:, CONTEXT - 1:CONTEXT + L]
    paces = pace(own)
    fast = paces >= RUN_PACE
    out = {}
    for part, m in ((f"under {RUN_PACE:g} cm/frame", ~fast), (f"{RUN_PACE:g} cm/frame and over", fast)):
        if not m.any():
            continue
        gt, gt_m = sc.skate(own[m]), matched_skate(own[m], sc.feet, sc.floor)
        out[part] = {"windows": int(m.sum()), "pace": round(float(paces[m].mean()), 2),
                     "captured": {"skate": round(gt, 3), "skate_matched": round(gt_m, 3)}, "at_dt_0.5": {}}
        for name, p in seqs.items():
            s, s_m = sc.skate(p[m]), matched_skate(p[m], sc.feet, sc.floor)
            out[part]["at_dt_0.5"][name] = {"skate": round(s, 3), "skate_matched": round(s_m, 3),
                                            "x_captured": round(s / gt, 2), "matched_x_captured": round(s_m / gt_m, 2)}
    return out


def phase_rate(phase: np.ndarray) -> list[float]:
    """(N, T, 2M) phase vectors -> (T − 1,) mean amplitude-weighted angle step per frame."""
    shift, amp = from_phase_vector(phase)  # cycles, amplitude: (N, T, M)
    d = np.diff(shift, axis=1)
    step = 2 * np.pi * np.abs(d - np.round(d))  # the shortest way round
    return ((step * amp[:, 1:]).sum(-1) / np.maximum(amp[:, 1:].sum(-1), 1e-9)).mean(0).round(3).tolist()


PACE_BINS = (0, 1, 2, 3, 4, 5, 6, 8, 12)  # cm/frame


def pace(p: np.ndarray) -> np.ndarray:
    """The root's mean speed on the ground (cm/frame) over each stretch p (N, T, J, 3), first frame to last."""
    return np.linalg.norm(p[:, -1, 0, [0, 2]] - p[:, 0, 0, [0, 2]], axis=-1) / (p.shape[1] - 1)


def captured_paces(cache, wins, sc: Scorer, frames: int = L // 2, step: int = 2) -> dict:
    """Foot skate of captured motion at the pace a halved duration asks for. Stretches of ``frames`` frames (plus the
    frame before) every ``step`` frames of every original take in ``cache``, with the 10 frames before each, scored
    with the benchmark's contact heights (``sc``): mean skate per pace bin (and its planted feet's part); for each
    held-out window of ``wins``, the stretches within 10% of twice its pace over its L frames (their mean skate over
    the windows that have 5 or more, against the windows' own captured skate); and the stretches at 1.9× or more the
    pace of the 10 frames before."""
    pos = cache.arrays["positions"]
    stretch, before = [], []
    for i in cache.clip_indices(augmented=False):
        p = pos[cache.clip_frames(i)]
        for a in range(CONTEXT, len(p) - frames, step):
            stretch.append(p[a:a + frames + 1])
            before.append(p[a - CONTEXT:a + 1, :1])
    stretch, before = np.stack(stretch), np.stack(before)
    each = lambda v, w, m=1: (v * w * m).sum((1, 2)) / np.maximum((w > 0).sum((1, 2)), 1)  # noqa: E731
    v, h, w = skate_terms(stretch, sc.feet, sc.floor)
    paces, skates = pace(stretch), each(v, w)  # each stretch's skate, as Scorer.skate scores it alone
    planted = each(v, w, h <= 0)  # the planted feet's part of it
    on_own = each(*skate_terms(stretch, sc.feet, matched_floor(stretch, sc.feet, sc.floor))[::2])  # its own floor
    own = wins.positions[:, CONTEXT - 1:CONTEXT + L]
    gt, gt_matched = sc.skate(own), matched_skate(own, sc.feet, sc.floor)
    bins = {f"{lo}-{hi}": {"stretches": int(m.sum()), "skate": round(float(skates[m].mean()), 3),
                           "planted_skate": round(float(planted[m].mean()), 3)}
            for lo, hi in zip(PACE_BINS[:-1], PACE_BINS[1:]) if (m := (paces >= lo) & (paces < hi)).sum()}
    twice = [m for p2 in 2 * pace(wins.positions[:, CONTEXT - 1:CONTEXT + L])
             if (m := np.abs(paces - p2) <= 0.1 * p2).sum() >= 5]
    matched = [skates[m].mean() for m in twice]
    faster = paces >= 1.9 * pace(before)
    top = round(float(pace(before)[faster].max()), 2) if faster.any() else None
    return {"frames": frames, "stretches": int(len(stretch)), "ground_truth_skate": round(float(gt), 3),
            "ground_truth_skate_matched": round(float(gt_matched), 3),
            "held_out_pace": round(float(pace(wins.positions[:, CONTEXT - 1:CONTEXT + L]).mean()), 2), "by_pace": bins,
            "twice_the_pace": {"windows": len(matched), "skate": round(float(np.mean(matched)), 3),
                               "planted_skate": round(float(np.mean([planted[m].mean() for m in twice])), 3),
                               "x_ground_truth": round(float(np.mean(matched) / gt), 2),
                               "skate_matched": round(float(np.mean([on_own[m].mean() for m in twice])), 3),
                               "matched_x_ground_truth": round(float(np.mean([on_own[m].mean() for m in twice])
                                                                     / gt_matched), 2)},
            "doubling_within": {"stretches": int(faster.sum()), "pace_before_max": top,
                                "skate": round(float(skates[faster].mean()), 3) if faster.any() else None}}


def eased(p: np.ndarray, frames: int) -> np.ndarray:
    """``p`` (N, T, J, 3) with the frames after the context replayed by the training's eased time warp
    (:func:`rsmt.training.controls.warp_time`, :func:`~rsmt.training.controls.resample`) so that the captured frame 9 + L falls at 9 + ``frames``."""
    tau = warp_time(torch.full((len(p),), L / frames), p.shape[1], frames)[0]
    return resample(torch.from_numpy(p).double(), tau).numpy().astype(p.dtype)


RETIMED = 36  # a transition generated over this many frames and replayed in L / 2: the re-timing with least skate


def main() -> None:
    a = probe_arguments(__doc__, every=4)
    engine, cache, w = probe_windows(a)
    sc = Scorer(w, cache.spec)
    method = ModelMethod(engine, batch=len(w.positions))  # one batch: the engine's phases are every window's
    last = w.positions[:, CONTEXT - 1:CONTEXT]
    out = {"windows": int(len(w.positions)), "checkpoint": a.checkpoint or "bundled",
           "captured": profile(w.positions[:, CONTEXT - 1:CONTEXT + L], sc),
           "captured_twice_as_fast": profile(w.positions[:, CONTEXT - 1:CONTEXT + L:2], sc),
           "captured_eased": profile(eased(w.positions, L // 2)[:, CONTEXT - 1:CONTEXT + L // 2], sc)}
    out["captured"]["phase_rate"] = phase_rate(w.phase[:, CONTEXT - 1:CONTEXT + L])
    # the target of a sampler taught by warps at one speed: its frame before moved so that it arrives twice as fast
    fast = w.positions.copy()
    fast[:, CONTEXT + L - 2] = 2 * w.positions[:, CONTEXT + L - 2] - w.positions[:, CONTEXT + L - 1]

    def generated(ww, frames):  # the context's last frame, then the generated ones
        return np.concatenate([last, method(ww, L, cache.skeleton, frames=frames)[0]], 1)

    seqs = {}
    for name, frames, ww in ((f"model_{L}_frames", L, w), (f"model_{L // 2}_frames", L // 2, w),
                             (f"model_{L // 2}_frames_target_twice_as_fast", L // 2, replace(w, positions=fast))):
        seqs[name] = generated(ww, frames)
        row = profile(seqs[name], sc)
        row["phase_rate"] = phase_rate(np.concatenate([w.phase[:, CONTEXT - 1:CONTEXT],
                                                       engine.out_phase.cpu().numpy()], 1))
        out[name] = row
    # the sampler re-timed: its own gait at the captured pace (L frames) and over RETIMED, replayed in L / 2
    for frames, p in ((L, seqs[f"model_{L}_frames"]), (RETIMED, generated(w, RETIMED))):
        out[f"model_{frames}_frames_replayed_in_{L // 2}"] = profile(replayed(p, L // 2), sc)
    out["by_window_pace"] = bw = by_window_pace(
        {"captured_twice_as_fast": w.positions[:, CONTEXT - 1:CONTEXT + L:2],
         f"model_{L // 2}_frames": seqs[f"model_{L // 2}_frames"]}, w, sc)
    out["captured_paces"] = cp = captured_paces(cache, w, sc)
    for k, r in out.items():
        if isinstance(r, dict) and "skate" in r:
            b = r["skate_by_height"]
            print(f"{k}: skate {r['skate']:.2f} cm/frame (floor-matched {r['skate_matched']:.2f}): planted feet "
                  f"{b['planted']['skate']:.2f} (sliding {b['planted']['foot_speed_cm']:.2f} cm/frame), within 2.5 cm "
                  f"above {b['near_floor']['skate']:.2f} ({b['near_floor']['foot_speed_cm']:.2f})")
            for q in ("root_speed_cm", "lowest_foot_cm", "phase_rate"):
                if q in r:
                    print(f"  {q:15s} first 10 frames {np.mean(r[q][:10]):6.3f}, the rest {np.mean(r[q][10:]):6.3f}")
    for part, r in bw.items():
        print(f"windows whose captured root went {part} ({r['windows']}, {r['pace']:.2f} cm/frame): captured skate "
              f"{r['captured']['skate']:.2f} (floor-matched {r['captured']['skate_matched']:.2f}); at dt = 0.5 " +
              ", ".join(f"{k} {x['skate']:.2f}, {x['x_captured']:.2f}x ({x['skate_matched']:.2f}, "
                        f"{x['matched_x_captured']:.2f}x)" for k, x in r["at_dt_0.5"].items()))
    print(f"captured {cp['frames']}-frame stretches ({cp['stretches']}), skate by root pace (cm/frame): " +
          ", ".join(f"{k}: {b['skate']:.2f} (planted {b['planted_skate']:.2f})" for k, b in cp["by_pace"].items()))
    t, d = cp["twice_the_pace"], cp["doubling_within"]
    print(f"  at twice each window's pace ({t['windows']} windows): skate {t['skate']:.2f} cm/frame, "
          f"{t['x_ground_truth']:.2f}x the windows' own {cp['ground_truth_skate']:.2f} "
          f"(planted feet {t['planted_skate']:.2f}); "
          f"floor-matched {t['skate_matched']:.2f}, {t['matched_x_ground_truth']:.2f}x the windows' "
          f"{cp['ground_truth_skate_matched']:.2f}")
    print(f"  doubling the pace of the 10 frames before: {d['stretches']} stretches" +
          (f", from paces up to {d['pace_before_max']:.2f} cm/frame (held-out windows: {cp['held_out_pace']:.2f}), "
           f"skate {d['skate']:.2f}" if d["stretches"] else ""))
    if a.json:
        atomic_write_json(a.json, out)


if __name__ == "__main__":
    main()
