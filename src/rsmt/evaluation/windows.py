"""The benchmark's windows (docs/design.md §5): 65 frames, step 40, of held-out clips (a cache's test and unseen
splits, or every clip of a BVH folder); frames 0–9 are context, frame 9 + L the target, L ∈ {10, 20, 40}; the style
clip is 120 frames of the same style from another held-out window (the same clip only if the style has no other).
Everything is in each window's frame (facing +Z at frame 9, origin under its root). Also the windows' variants: moved
and turned targets, swapped style clips, style switches, replays at another pace.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rsmt.data import features
from rsmt.data.cache import WINDOWS, Cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.data.constants import STYLE_FRAMES
from rsmt.errors import DataError
from rsmt.motion import quat
from rsmt.motion.motion import Motion
from rsmt.motion.turn import turned

WINDOW, STEP = WINDOWS["benchmark"]  # (65, 40): the windows the cache marks for the benchmark


@dataclass
class Windows:
    """Benchmark windows, all in their own window frame."""

    positions: np.ndarray  # (N, 65, J, 3) ground truth
    rotations: np.ndarray  # (N, 65, J, 4) global
    local: np.ndarray  # (N, 65, J, 4) local rotations
    root: np.ndarray  # (N, 65, 3) root positions (window frame)
    phase: np.ndarray  # (N, 65, 2M) phase labels (None-free: extrapolated near clip ends)
    contacts: np.ndarray  # (N, 65, 4)
    style: list[str]
    style_clip: np.ndarray  # (N, 120, 12J) style-clip features, same style, another window
    names: list[str]
    split: list[str]  # each window's clip split: "test" (held-out take of a training style), "unseen" (a style never
    # trained on) or "all" (a BVH folder the project never saw)

    def take(self, idx) -> "Windows":
        """The windows ``idx`` (indices, or a boolean mask), in that order."""
        idx = np.asarray(idx)
        idx = np.flatnonzero(idx) if idx.dtype == bool else idx
        pick = lambda x: [x[i] for i in idx] if isinstance(x, list) else x[idx]  # noqa: E731
        return Windows(*(pick(getattr(self, f)) for f in self.__dataclass_fields__))


def select_windows(cache: Cache, all_clips: bool = False, leave_out=()) -> list[tuple[int, int]]:
    out = []
    for i, c in enumerate(cache.clips):
        if c["augmentation"] != "none" or (not all_clips and c["split"] == "train") or c["name"] in leave_out:
            continue
        for s in range(0, c["length"] - WINDOW + 1, STEP):
            out.append((i, s))
    return out


def trained_takes(engines) -> set[str]:
    """The held-out takes any of these samplers trained on (``fitted_takes``, ``rsmt train sampler --unseen-takes``):
    the benchmark leaves them out, windows and style clips."""
    return {n for e in engines for n in e.config.get("fitted_takes") or []}


def build_windows(cache: Cache, engine, all_clips: bool = False, leave_out=()) -> Windows:
    """The benchmark windows of ``cache``, with phases from the engine's phase model (per clip); none of, and no style
    clip from, the takes named in ``leave_out`` (:func:`trained_takes`)."""
    sel = select_windows(cache, all_clips, leave_out)
    if not sel:
        raise DataError(f"{cache.root}: no held-out clip of at least {WINDOW} frames to benchmark on")
    a, spec = cache.arrays, cache.spec
    phases = {}
    for c in sorted({c for c, _ in sel}):
        fr = cache.clip_frames(c)
        m = Motion(cache.skeleton, a["rotations"][fr].astype(np.float64), a["root_positions"][fr].astype(np.float64),
                   cache.fps)
        phases[c] = engine.phase_of(m) if engine is not None else np.zeros((fr.stop - fr.start, 20), np.float32)
    idx = np.array([cache.clip_frames(c).start + s for c, s in sel])[:, None] + np.arange(WINDOW)
    pos, rot = a["positions"][idx].astype(np.float64), a["global_rotations"][idx].astype(np.float64)
    theta = features.heading_angle(spec.facing(pos[:, CONTEXT - 1]))
    origin = pos[:, CONTEXT - 1, 0] * np.array([1.0, 0.0, 1.0])
    wp, wr = features.to_window(pos, rot, theta, origin)
    local = a["rotations"][idx].astype(np.float64)
    local[:, :, 0] = wr[:, :, 0]  # the root's local rotation is its global one
    styles = [cache.clips[c]["style"] for c, _ in sel]
    style_clip = _style_clips(cache, sel, styles, all_clips, leave_out)
    phase = np.stack([phases[c][s:s + WINDOW] for c, s in sel])
    return Windows(wp, quat.unroll(wr, 1), local, wp[:, :, 0].copy(), phase, a["contacts"][idx], styles, style_clip,
                   [f"{cache.clips[c]['name']}@{s}" for c, s in sel],
                   ["all" if all_clips else cache.clips[c]["split"] for c, _ in sel])


def _style_clips(cache, sel, styles, all_clips, leave_out=()) -> np.ndarray:
    """For each window, 120 frames of the same style from another held-out clip where there is one."""
    L = STYLE_FRAMES
    pool: dict[str, list[tuple[int, int]]] = {}
    for i, c in enumerate(cache.clips):
        if c["augmentation"] == "none" and (all_clips or c["split"] != "train") and c["name"] not in leave_out:
            for s in range(0, c["length"] - L + 1, L):
                pool.setdefault(c["style"], []).append((i, s))
    a = cache.arrays
    out = []
    for (clip, _), style in zip(sel, styles):
        cands = pool.get(style) or []
        other = [x for x in cands if x[0] != clip] or cands
        if not other:
            raise DataError(f"{cache.root}: style {style!r} has no held-out clip of {L} frames for a style clip")
        c, s = other[(clip * 7919) % len(other)]
        g = cache.clip_frames(c).start + s
        out.append(features.style_features(a["positions"][g:g + L].astype(np.float64),
                                           a["global_rotations"][g:g + L].astype(np.float64), cache.spec))
    return np.stack(out).astype(np.float32)


def replayed(p: np.ndarray, frames: int, q: np.ndarray | None = None):
    """``p`` (N, T + 1, J, 3; frame 0 the last context frame) replayed at a uniform speed in ``frames`` frames
    (linearly interpolated between its frames), frame 0 kept: (N, frames + 1, J, 3); with ``q`` (N, T + 1, J, 4)
    its rotations too, slerped: (positions, rotations)."""
    tau = np.linspace(0, p.shape[1] - 1, frames + 1)
    i = np.minimum(tau.astype(int), p.shape[1] - 2)
    a = (tau - i)[:, None, None]
    pos = (1 - a) * p[:, i] + a * p[:, i + 1]
    if q is None:
        return pos
    return pos, quat.slerp(q[:, i], q[:, i + 1], np.broadcast_to(a[None], q[:, i].shape[:-1] + (1,)))


def moved_target(w: Windows, L: int, distance: float = 1.0, turn: float = 0.0) -> np.ndarray:
    """The target frame 9 + L and the frame before it (N, 2, J, 3), the target's root offset from the last context
    root scaled by ``distance`` (Table 3's d): the whole pose moved in XZ (the window's origin is under the last
    context root, so that offset is the root's XZ); then turned by ``turn`` degrees about the vertical through the
    last context root (:func:`turned`): the target lies and faces that much further round."""
    tgt = CONTEXT - 1 + L
    target = w.positions[:, tgt - 1:tgt + 1]
    if distance != 1.0:
        target = target + (distance - 1.0) * (w.root[:, tgt] * [1.0, 0.0, 1.0])[:, None, None]
    return turned(target, turn)


def style_donors(w: Windows) -> tuple[list[str], list[int]]:
    """For each window, the asked-for style (the next style in sorted order) and a window of it (the donor)."""
    styles = sorted(set(w.style))
    by_style = {s: [i for i, x in enumerate(w.style) if x == s] for s in styles}
    asked = [styles[(styles.index(s) + 1) % len(styles)] for s in w.style]
    return asked, [by_style[a][i % len(by_style[a])] for i, a in enumerate(asked)]


def swap_styles(w: Windows) -> tuple[Windows, list[str]]:
    """The same windows with the style clip of another style: the next style in sorted order, from a window of it."""
    asked, donors = style_donors(w)
    swapped = Windows(w.positions, w.rotations, w.local, w.root, w.phase, w.contacts, w.style,
                      w.style_clip[donors], w.names, w.split)
    return swapped, asked


def switch_windows(w: Windows, clip_of_target: bool = True) -> tuple[Windows, list[str]]:
    """Switch (S3): each window's context with the frames after it — the target pose among them — from a window of
    the asked-for style Y (its donor, :func:`style_donors`; both in their own window frame, so the target sits
    where Y's motion went), and the style clip of Y (``clip_of_target``) or the window's own."""
    asked, d = style_donors(w)
    cat = lambda x: np.concatenate([x[:, :CONTEXT], x[d, CONTEXT:]], axis=1)  # noqa: E731
    out = Windows(cat(w.positions), cat(w.rotations), cat(w.local), cat(w.root), cat(w.phase), cat(w.contacts),
                  w.style, w.style_clip[d] if clip_of_target else w.style_clip, w.names, w.split)
    return out, asked
