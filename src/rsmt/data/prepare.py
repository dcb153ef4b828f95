"""``rsmt prepare``: dataset folder -> versioned training cache (see :mod:`rsmt.data.cache` for the layout).

Steps: scan and split the clips (:mod:`rsmt.data.sources`), load each at 30 fps on the dataset's skeleton, augment the
train split (a mirrored copy; a time-rescaled copy), forward kinematics and foot contacts, windows of every kind,
and normalisation statistics over the train split. Re-running on an unchanged source with the same options reuses
the cache (sources are compared by sha256).
"""

from __future__ import annotations

import os
import zlib
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from tqdm import tqdm

from rsmt.data import features, registry
from rsmt.data.cache import CACHE_VERSION, SPLITS, WINDOWS, file_digest, files_intact, read_meta, record, save_npz
from rsmt.data.clips import load_clip
from rsmt.data.sources import ClipSource
from rsmt.errors import DataError, RsmtError
from rsmt.io import atomic_write_json
from rsmt.motion import quat
from rsmt.motion.contacts import speed_contacts
from rsmt.motion.motion import Motion
from rsmt.motion.spec import BoundSpec, SkeletonSpec, mirror, mirror_frames

FPS = 30.0
RESCALE_SHORT = 122  # clips shorter than two 61-frame windows are lengthened (factor 1..2), others shortened (0.5..1)


def time_rescale(motion: Motion, rng: np.random.Generator) -> Motion:
    """A random sub-clip of length T/2..T resampled by a length factor in [1, 2] (short clips) or [0.5, 1]."""
    T = motion.num_frames
    length = int(rng.integers(T // 2, T + 1))
    start = int(rng.integers(0, T - length + 1))
    factor = rng.uniform(1.0, 2.0) if T < RESCALE_SHORT else rng.uniform(0.5, 1.0)
    n = max(2, int(round((length - 1) * factor)) + 1)
    t = start + np.arange(n) * (length - 1) / (n - 1)
    out = motion.sample_at(t, FPS)
    return out.with_meta(augmentation="rescale", rescale_factor=round(float((n - 1) / max(length - 1, 1)), 4))


def _clip_seed(seed: int, name: str) -> int:
    return zlib.crc32(f"{seed}:{name}".encode())


def _process(args) -> list[dict]:
    """Worker: one source clip -> its arrays, plus augmented copies for the train split."""
    src, spec_json, mirror_axes, augment, seed, skeleton_names = args
    spec = SkeletonSpec.from_json(spec_json)
    try:
        m, bound = load_clip(src, spec=spec, fps=FPS, check=_same_skeleton(src, skeleton_names))
    except RsmtError as e:
        return [{"error": str(e)}]
    motions = [m]
    if augment and src.split == "train":
        mm = mirror(m, bound, mirror_axes).with_meta(augmentation="mirror")
        motions += [mm, time_rescale(m, np.random.default_rng(_clip_seed(seed, src.name)))]
    out = []
    for mo in motions:
        g_rot, g_pos = mo.fk()
        out.append({
            "meta": {**{k: v for k, v in mo.meta.items() if k != "mirrored"}, "source": str(src.path),
                     "frames": list(src.frames) if src.frames else None},
            "rotations": mo.rotations.astype(np.float32), "root_positions": mo.root_positions.astype(np.float32),
            "positions": g_pos.astype(np.float32), "global_rotations": quat.unroll(g_rot, 0).astype(np.float32),
            "contacts": speed_contacts(g_pos, bound.feet).astype(np.float32),
        })
    return out


def _same_skeleton(src: ClipSource, names: list[str]):
    def check(motion: Motion) -> None:
        if motion.skeleton.names != names:
            raise DataError(f"{src.path}: skeleton differs from the dataset's first clip")
    return check


def _source_files(source: registry.Source, root: Path, clips: list[ClipSource]) -> list[Path]:
    """The BVH files and the label files that the scan read (hashed to notice a changed source)."""
    return sorted({c.path for c in clips}) + sorted(source.label_files(root, clips))


def _windows(lengths: np.ndarray, eligible: np.ndarray, length: int, step: int):
    clip, start = [], []
    for c, n in enumerate(lengths):
        if eligible[c]:
            s = np.arange(0, n - length + 1, step)
            clip.append(np.full(len(s), c))
            start.append(s)
    if not clip:
        return np.zeros(0, int), np.zeros(0, int)
    return np.concatenate(clip), np.concatenate(start)


def _feature_stats(frames: dict, windows: dict, clips: list[dict], spec: BoundSpec) -> dict:
    """Mean and std of the manifold pose features (window frame) and style-clip features over the train split."""
    stats = {}
    train = np.array([clips[c]["split"] == "train" for c in windows["manifold_clip"]], dtype=bool)
    if not train.any():
        raise DataError("no train-split windows: the dataset is too small for a cache")
    idx = (frames["clip_start"][windows["manifold_clip"][train]] + windows["manifold_start"][train])[:, None] + \
        np.arange(WINDOWS["manifold"][0])
    theta, origin = windows["manifold_theta"][train], windows["manifold_origin"][train]
    acc: dict[str, list] = {}
    for chunk in np.array_split(np.arange(len(idx)), max(1, len(idx) // 512)):
        pos, rot = features.to_window(frames["positions"][idx[chunk]].astype(np.float64),
                                      frames["global_rotations"][idx[chunk]].astype(np.float64),
                                      theta[chunk], origin[chunk])
        for k, v in features.pose_features(pos, rot, spec).items():
            acc.setdefault(k, []).append(v.reshape(-1, *v.shape[-2:]))
    for k, vs in acc.items():
        v = np.concatenate(vs)
        stats[f"{k}_mean"], stats[f"{k}_std"] = v.mean(0), v.std(0) + 1e-6
    style_train = [c for c in range(len(clips)) if clips[c]["split"] == "train"]
    sf = []
    for c in style_train:
        s = slice(frames["clip_start"][c], frames["clip_start"][c] + frames["clip_length"][c])
        sf.append(features.style_features(frames["positions"][s].astype(np.float64),
                                          frames["global_rotations"][s].astype(np.float64), spec))
    sf = np.concatenate(sf)
    stats["style_mean"], stats["style_std"] = sf.mean(0), sf.std(0) + 1e-6
    return {k: v.astype(np.float32) for k, v in stats.items()}


def prepare(dataset: str, root: str | os.PathLike, out: str | os.PathLike, contents: list[str] | None = None,
            augment: bool = True, force: bool = False, seed: int = 0, workers: int | None = None) -> str:
    """Build (or reuse) the cache; returns a printable summary with clip/window counts per split."""
    root, out = Path(root).expanduser(), Path(out).expanduser()
    source = registry.get(dataset)
    sources = source.scan(root, contents)
    spec = source.spec(sources)
    files = _source_files(source, root, sources)
    hashes = {str(p.relative_to(root)): file_digest(p) for p in tqdm(files, desc="hashing sources", unit="file",
                                                                    leave=False, disable=None)}
    options = {"dataset": dataset, "contents": sorted(contents) if contents else None, "augment": augment,
               "seed": seed, "fps": FPS}
    if out.exists() and not out.is_dir():
        raise DataError(f"{out}: cache path exists and is not a folder")
    old = read_meta(out) if out.is_dir() else None
    if old and not force and old.get("options") == options and old.get("sources") == hashes \
            and old.get("files") and files_intact(out, old, deep=True) is None:
        return "cache is up to date (sources unchanged): " + old["summary"]
    out.mkdir(parents=True, exist_ok=True)
    (out / "meta.json").unlink(missing_ok=True)  # the folder is not a valid cache until the new meta is written

    first, bound = load_clip(sources[0], spec=spec, fps=FPS)
    ref = next((s for s in sources if s.split == "train"), sources[0])
    ref_motion, _ = load_clip(ref, spec=spec, fps=FPS, check=_same_skeleton(ref, first.skeleton.names))
    axes = mirror_frames(ref_motion, bound)  # one reflection per joint for the whole dataset
    jobs = [(s, spec.to_json(), axes, augment, seed, first.skeleton.names) for s in sources]
    results = []
    workers = workers or min(2, os.cpu_count() or 1)
    with ProcessPoolExecutor(workers) if workers > 1 else _Inline() as pool:
        for r in tqdm(pool.map(_process, jobs, chunksize=8), total=len(jobs), desc=f"preparing {dataset}",
                      unit="clip", disable=None):
            results.extend(r)
    errors = [r["error"] for r in results if "error" in r]
    if errors:
        raise DataError(errors[0] + (f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""))

    clips = [r["meta"] for r in results]
    lengths = np.array([len(r["positions"]) for r in results])
    frames = {k: np.concatenate([r[k] for r in results]) for k in
              ("rotations", "root_positions", "positions", "global_rotations", "contacts")}
    frames["clip_start"] = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
    frames["clip_length"] = lengths.astype(np.int64)
    for c, s, n in zip(clips, frames["clip_start"], lengths):
        c["start"], c["length"] = int(s), int(n)

    windows = {}
    is_original_heldout = np.array([c["split"] != "train" and c["augmentation"] == "none" for c in clips])
    for kind, (length, step) in WINDOWS.items():
        eligible = is_original_heldout if kind == "benchmark" else np.ones(len(clips), dtype=bool)
        windows[f"{kind}_clip"], windows[f"{kind}_start"] = _windows(lengths, eligible, length, step)
    idx = (frames["clip_start"][windows["manifold_clip"]] + windows["manifold_start"])[:, None] + np.arange(61)
    theta, origin = features.window_frame(frames["positions"][idx].astype(np.float64), bound)
    windows["manifold_theta"], windows["manifold_origin"] = theta.astype(np.float32), origin.astype(np.float32)
    stats = _feature_stats(frames, windows, clips, bound)

    counts = {}
    for split in SPLITS:
        sel = [i for i, c in enumerate(clips) if c["split"] == split]
        counts[split] = {"clips": len(sel), "originals": sum(clips[i]["augmentation"] == "none" for i in sel),
                         "frames": int(lengths[sel].sum()) if sel else 0}
        selset = set(sel)
        for kind in WINDOWS:
            counts[split][f"{kind}_windows"] = int(sum(int(c) in selset for c in windows[f"{kind}_clip"]))
    summary = _format_summary(dataset, counts, clips)

    save_npz(out / "frames.npz", frames)
    save_npz(out / "windows.npz", windows)
    save_npz(out / "stats.npz", stats)
    meta = {"version": CACHE_VERSION, "dataset": dataset, "fps": FPS, "options": options, "sources": hashes,
            "source_root": str(root), "skeleton": first.skeleton.to_json(), "spec": spec.to_json(),
            "mirror_axes": axes.tolist(), "windows": {k: list(v) for k, v in WINDOWS.items()}, "counts": counts,
            "styles": sorted({c["style"] for c in clips}), "clips": clips, "summary": summary}
    meta["files"] = {n: record(out / n) for n in ("frames.npz", "windows.npz", "stats.npz")}
    atomic_write_json(out / "meta.json", meta)
    return summary


def _format_summary(dataset: str, counts: dict, clips: list[dict]) -> str:
    lines = [f"{dataset}: {len(clips)} clips ({sum(c['augmentation'] == 'none' for c in clips)} source clips)",
             f"{'split':<8}{'clips':>7}{'source':>8}{'frames':>9}{'pae':>7}{'manifold':>10}{'style':>7}{'benchmark':>11}"]
    for split, c in counts.items():
        lines.append(f"{split:<8}{c['clips']:>7}{c['originals']:>8}{c['frames']:>9}{c['pae_windows']:>7}"
                     f"{c['manifold_windows']:>10}{c['style_windows']:>7}{c['benchmark_windows']:>11}")
    unseen = sorted({c["style"] for c in clips if c["split"] == "unseen"})
    lines.append(f"unseen styles: {', '.join(unseen) if unseen else 'none'}")
    return "\n".join(lines)


class _Inline:
    """A stand-in for a process pool that maps in this process (workers=1)."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def map(self, fn, items, chunksize=1):
        return map(fn, items)



