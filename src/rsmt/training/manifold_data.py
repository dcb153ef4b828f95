"""Batches of manifold / sampler windows from a cache: window-frame pose features, phase, contacts.

A window (61 frames, step 40, cache ``manifold`` windows) is usable where the phase labels are valid; a training
crop is a random run of ``crop`` frames inside the usable part (plus one frame before it for the first velocity).
Each batch holds windows of a single style (docs/design.md §3.4); which style and which windows depend only
on (seed, step, rank), so a resumed run sees the same batches.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from rsmt.data import features
from rsmt.data.cache import Cache
from rsmt.errors import DataError
from rsmt.motion import quat


@dataclass
class Batch:
    pos: torch.Tensor  # (B, T, P, 3) window frame
    vel: torch.Tensor  # (B, T, P, 3)
    rot6d: torch.Tensor  # (B, T, J, 6)
    positions: torch.Tensor  # (B, T, J, 3) all joints (targets after FK)
    phase: torch.Tensor  # (B, T, 20)
    contacts: torch.Tensor  # (B, T, 4)
    style: list[str]
    step: int = 0
    style_clip: torch.Tensor | None = None  # (B, 120, 12J) style-clip features of the same style (sampler)
    frequency: torch.Tensor | None = None  # (B, T, M) phase frequency, wrapped ΔS/dt in Hz (sampler)
    swap: torch.Tensor | None = None  # (B,) bool: rows whose style clip is of another style (sampler controls)
    clip_style: list[str] | None = None  # each row's style-clip style, where ``swap`` is set

    def to(self, device) -> "Batch":
        if torch.device(device).type == "cpu":
            return self
        return Batch(**{k: (v.to(device) if isinstance(v, torch.Tensor) else v) for k, v in self.__dict__.items()})


class WindowData:
    """Manifold windows of one split with a valid phase, and the crops of them."""

    def __init__(self, cache: Cache, split: str, crop: int, window_kind: str = "manifold", extra=(),
                 extra_share: float = 0.0):
        """``extra``: clips of another split to use as well (:meth:`~rsmt.data.cache.Cache.unseen_takes`), their
        styles drawn for ``extra_share`` of the batches (0: by window count, as the others)."""
        if "phase_vector" not in cache.arrays:
            raise DataError(f"{cache.root}: cache has no phase labels; run `rsmt label-phase --data {cache.root}` first")
        self.cache, self.crop, self.spec = cache, crop, cache.spec
        self.extra = set(extra)
        w_all = cache.window_list(window_kind)
        keep = np.array([cache.clips[c]["split"] == split or c in self.extra for c in w_all[:, 0]], dtype=bool)
        length = cache.meta["windows"][window_kind][0]
        valid = cache.arrays["phase_valid"].astype(bool)
        starts, lo, hi, idx = [], [], [], []
        for k in np.flatnonzero(keep):
            c, s = w_all[k]
            g = cache.clip_frames(int(c)).start + int(s)
            v = valid[g:g + length]
            ok = np.flatnonzero(v)
            if len(ok) == 0:
                continue
            a, b = max(int(ok[0]), 1), int(ok[-1]) + 1  # need frame a-1 for the first velocity
            if b - a < crop or not v[a:b].all():
                continue
            starts.append(g), lo.append(a), hi.append(b - crop), idx.append(k)
        if not idx:
            raise DataError(f"{cache.root}: no {split} windows with {crop} frames of valid phase")
        self.window_start = np.array(starts)  # global frame index of each window's first frame
        self.crop_lo, self.crop_hi = np.array(lo), np.array(hi)  # crop start range (inclusive) inside the window
        self.theta = cache.windows[f"{window_kind}_theta"][idx].astype(np.float64)
        self.origin = cache.windows[f"{window_kind}_origin"][idx].astype(np.float64)
        self.styles = [cache.clips[int(w_all[k, 0])]["style"] for k in idx]
        self.style_names = sorted(set(self.styles))
        self.by_style = {s: np.array([i for i, t in enumerate(self.styles) if t == s]) for s in self.style_names}
        self.style_odds = np.array([len(self.by_style[s]) for s in self.style_names], dtype=np.float64)
        extra_styles = {cache.clips[int(w_all[k, 0])]["style"] for k in idx if int(w_all[k, 0]) in self.extra}
        if extra_share > 0 and extra_styles:  # the extra clips' styles get extra_share of the odds, by window count
            e = np.array([s in extra_styles for s in self.style_names])
            self.style_odds = np.where(e, extra_share * self.style_odds / self.style_odds[e].sum(),
                                       (1 - extra_share) * self.style_odds / max(self.style_odds[~e].sum(), 1.0))
        self.style_odds /= self.style_odds.sum()

    def style_windows(self, split: str) -> dict[str, np.ndarray]:
        """Global first-frame indices of the 120-frame style windows of ``split``, by style."""
        w = self.cache.window_list("style", split, self.extra)
        out: dict[str, list[int]] = {}
        for c, s in w:
            out.setdefault(self.cache.clips[int(c)]["style"], []).append(self.cache.clip_frames(int(c)).start + int(s))
        return {k: np.array(v) for k, v in out.items()}

    def style_clips(self, starts: np.ndarray) -> torch.Tensor:
        """(B,) global first frames -> (B, 120, 12J) raw style-clip features (normalised by the model)."""
        a = self.cache.arrays
        idx = starts[:, None] + np.arange(self.cache.meta["windows"]["style"][0])
        f = features.style_features(a["positions"][idx].astype(np.float64), a["global_rotations"][idx].astype(np.float64),
                                    self.spec)
        return torch.as_tensor(f, dtype=torch.float32)

    def __len__(self) -> int:
        return len(self.window_start)

    def gather(self, windows: np.ndarray, crop_starts: np.ndarray, step: int = 0) -> Batch:
        """Features of crops ``[crop_start − 1, crop_start + crop)`` of ``windows`` (the extra frame is dropped after
        giving the first velocity)."""
        a = self.cache.arrays
        frames = (self.window_start[windows] + crop_starts)[:, None] + np.arange(-1, self.crop)
        pos, rot = features.to_window(a["positions"][frames].astype(np.float64),
                                      a["global_rotations"][frames].astype(np.float64),
                                      self.theta[windows], self.origin[windows])
        P = self.spec.position_joints
        vel = pos[:, 1:, P] - pos[:, :-1, P]
        pos, rot = pos[:, 1:], rot[:, 1:]
        f = frames[:, 1:]
        t = lambda x: torch.as_tensor(np.ascontiguousarray(x), dtype=torch.float32)  # noqa: E731
        return Batch(pos=t(pos[:, :, P]), vel=t(vel), rot6d=t(quat.to_6d(rot)), positions=t(pos),
                     phase=t(a["phase_vector"][f]), contacts=t(a["contacts"][f]),
                     style=[self.styles[i] for i in windows], step=step)

    def train_batch(self, step: int, batch_size: int, seed: int, rank: int = 0) -> Batch:
        """A random single-style batch for ``step`` (deterministic in seed, step, rank)."""
        rng = np.random.default_rng([seed, step, rank])
        style = self.style_names[rng.choice(len(self.style_names), p=self.style_odds)]
        pool = self.by_style[style]
        windows = pool[rng.integers(0, len(pool), batch_size)]
        crops = rng.integers(self.crop_lo[windows], self.crop_hi[windows] + 1)
        return self.gather(windows, crops, step)

    def fixed_batches(self, batch_size: int, limit: int | None = None):
        """Deterministic validation batches: every window once, cropped at its first usable frame."""
        n = len(self) if limit is None else min(limit, len(self))
        for s in range(0, n, batch_size):
            w = np.arange(s, min(s + batch_size, n))
            yield self.gather(w, self.crop_lo[w])
