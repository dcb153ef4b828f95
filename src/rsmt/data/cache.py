"""The training cache written by ``rsmt prepare``: a folder of npz arrays plus ``meta.json``.

Layout (``CACHE_VERSION``):

- ``meta.json``: version, dataset, fps, skeleton, spec, options, source files with sha256, the clip list
  (name, style, content, split, augmentation, source, start, length), window counts, extra array files.
- ``frames.npz``: per-frame arrays concatenated over clips — ``rotations`` (N, J, 4) local, ``root_positions``
  (N, 3), ``positions`` (N, J, 3) and ``global_rotations`` (N, J, 4) from FK, ``contacts`` (N, 4);
  ``clip_start`` (C,), ``clip_length`` (C,).
- ``windows.npz``: ``<kind>_clip``, ``<kind>_start`` for kind in pae (61 frames, step 60), manifold (61, step 40),
  style (120, step 120), benchmark (65, step 40, held-out originals); ``manifold_theta``, ``manifold_origin``: the
  window frame of each manifold window.
- ``stats.npz``: normalisation statistics computed from the train split (``<feature>_mean`` / ``<feature>_std``).
- extra files registered by later steps (``rsmt label-phase`` adds ``phase.npz``).

``meta.json`` is written last: a folder without it, or with another version, is not a cache and gets rebuilt.
"""

from __future__ import annotations

import hashlib
import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rsmt.data.constants import STYLE_FRAMES
from rsmt.errors import DataError
from rsmt.io import atomic_path, atomic_write_json
from rsmt.motion.skeleton import Skeleton
from rsmt.motion.spec import BoundSpec, SkeletonSpec

CACHE_VERSION = 1
WINDOWS = {"pae": (61, 60), "manifold": (61, 40), "style": (STYLE_FRAMES, STYLE_FRAMES),
           "benchmark": (65, 40)}  # (length, step)
SPLITS = ("train", "test", "unseen")


def record(path: Path) -> dict:
    return {"size": path.stat().st_size, "sha256": file_digest(path)}


def save_npz(path: Path, arrays: dict) -> None:
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            np.savez(f, **arrays)


def load_npz(path: Path) -> dict:
    try:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as e:
        raise DataError(f"{path}: corrupt cache file ({e}); rebuild it with `rsmt prepare --force`") from None


@dataclass
class Cache:
    root: Path
    meta: dict
    arrays: dict = field(repr=False)  # frames.npz + every registered extra file
    windows: dict = field(repr=False)
    stats: dict = field(repr=False)

    @property
    def skeleton(self) -> Skeleton:
        return Skeleton.from_json(self.meta["skeleton"])

    @property
    def spec(self) -> BoundSpec:
        return SkeletonSpec.from_json(self.meta["spec"]).bind(self.skeleton)

    @property
    def clips(self) -> list[dict]:
        return self.meta["clips"]

    @property
    def fps(self) -> float:
        return float(self.meta["fps"])

    def clip_frames(self, i: int) -> slice:
        s = int(self.arrays["clip_start"][i])
        return slice(s, s + int(self.arrays["clip_length"][i]))

    def clip_indices(self, split: str | None = None, augmented: bool = True) -> list[int]:
        return [i for i, c in enumerate(self.clips)
                if (split is None or c["split"] == split) and (augmented or c["augmentation"] == "none")]

    def window_list(self, kind: str, split: str | None = None, extra=()) -> np.ndarray:
        """(W, 2) [clip, start] of the ``kind`` windows, optionally only those of clips in ``split`` (and of the clips
        ``extra``)."""
        w = np.stack([self.windows[f"{kind}_clip"], self.windows[f"{kind}_start"]], axis=1)
        if split is None:
            return w
        extra = set(extra)
        keep = np.array([self.clips[c]["split"] == split or c in extra for c in w[:, 0]], dtype=bool)
        return w[keep]

    def unseen_takes(self) -> list[int]:
        """Every other original take (the first, third, ...) of each unseen-split style that no train clip has: the
        clips a model that also learns those styles fits on, so that the windows of the other takes stay unseen by it."""
        trained = {c["style"] for c in self.clips if c["split"] == "train"}
        unseen = [i for i in self.clip_indices("unseen", augmented=False) if self.clips[i]["style"] not in trained]
        return [i for s in sorted({self.clips[i]["style"] for i in unseen})
                for i in [j for j in unseen if self.clips[j]["style"] == s][::2]]

    def take_names(self, clips) -> list[str]:
        """The names of the unseen-split takes among ``clips`` (those :meth:`unseen_takes` gives), sorted."""
        return sorted({self.clips[i]["name"] for i in clips if self.clips[i]["split"] == "unseen"})

    def write_arrays(self, filename: str, arrays: dict, meta_update: dict | None = None) -> None:
        """Add (or replace) an extra npz beside frames.npz, record it and ``meta_update`` in meta.json."""
        if "/" in filename or not filename.endswith(".npz") or filename in ("frames.npz", "windows.npz", "stats.npz"):
            raise DataError(f"bad cache file name {filename!r}")
        save_npz(self.root / filename, arrays)
        extra = dict(self.meta.get("extra_arrays", {}))
        extra[filename] = sorted(arrays)
        files = {**self.meta.get("files", {}), filename: record(self.root / filename)}
        self.meta = {**self.meta, **(meta_update or {}), "extra_arrays": extra, "files": files}
        atomic_write_json(self.root / "meta.json", self.meta)
        self.arrays.update(arrays)


def file_digest(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def files_intact(root: Path, meta: dict, deep: bool = False) -> str | None:
    """The first cache file that is missing or differs from what meta.json recorded (size; sha256 if ``deep``)."""
    for name, rec in meta.get("files", {}).items():
        p = root / name
        if not p.exists() or p.stat().st_size != rec["size"] or (deep and file_digest(p) != rec["sha256"]):
            return name
    return None


def read_meta(root: Path) -> dict | None:
    """meta.json of a complete cache of this version, or None."""
    try:
        meta = json.loads((root / "meta.json").read_text())
    except (OSError, json.JSONDecodeError):
        return None
    return meta if isinstance(meta, dict) and meta.get("version") == CACHE_VERSION else None


def load_cache(path: str | Path) -> Cache:
    root = Path(path)
    if not root.is_dir():
        raise DataError(f"{root}: no such cache folder (build one with `rsmt prepare`)")
    if not (root / "meta.json").exists():
        raise DataError(f"{root}: not a cache (no meta.json); build it with `rsmt prepare`")
    meta = read_meta(root)
    if meta is None:
        raise DataError(f"{root}: cache is from another rsmt version or corrupt; rebuild it with `rsmt prepare --force`")
    bad = files_intact(root, meta)
    if bad:
        raise DataError(f"{root}: cache file {bad} is missing or damaged; rebuild it with `rsmt prepare --force`")
    arrays = load_npz(root / "frames.npz")
    for name in meta.get("extra_arrays", {}):
        arrays.update(load_npz(root / name))
    cache = Cache(root, meta, arrays, load_npz(root / "windows.npz"), load_npz(root / "stats.npz"))
    if len(cache.arrays["clip_start"]) != len(meta["clips"]):
        raise DataError(f"{root}: meta.json and frames.npz disagree; rebuild it with `rsmt prepare --force`")
    return cache
