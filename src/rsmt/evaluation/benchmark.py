"""``rsmt benchmark``: every method on the same held-out windows, the same metrics (DESIGN §5).

Windows: 65 frames, step 40, of held-out clips (a cache's test and unseen splits, or every clip of a BVH folder);
frames 0–9 are context, frame 9 + L the target, L ∈ {10, 20, 40}; the style clip is 120 frames of the same style
from another held-out window (the same clip only if the style has no other). Everything is measured in each window's
frame (facing +Z at frame 9, origin under its root). Methods: the RSMT model and its ablations (``rsmt``,
``rsmt_no_phase``, ``rsmt_no_atn``) and the baselines ``interpolation`` (lerp root, slerp local rotations) and
``zero_velocity`` (hold the last context pose).
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from rsmt.data import features
from rsmt.data.cache import Cache, load_cache
from rsmt.errors import DataError
from rsmt.evaluation import metrics as M
from rsmt.io import atomic_write_json, atomic_write_text
from rsmt.motion import quat
from rsmt.motion.skeleton import fk

CONTEXT, WINDOW, STEP = 10, 65, 40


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


def select_windows(cache: Cache, all_clips: bool = False) -> list[tuple[int, int]]:
    out = []
    for i, c in enumerate(cache.clips):
        if c["augmentation"] != "none" or (not all_clips and c["split"] == "train"):
            continue
        for s in range(0, c["length"] - WINDOW + 1, STEP):
            out.append((i, s))
    return out


def build_windows(cache: Cache, engine, all_clips: bool = False) -> Windows:
    """The benchmark windows of ``cache``, with phases from the engine's phase model (per clip)."""
    sel = select_windows(cache, all_clips)
    if not sel:
        raise DataError(f"{cache.root}: no held-out clip of at least {WINDOW} frames to benchmark on")
    a, spec = cache.arrays, cache.spec
    phases = {}
    for c in sorted({c for c, _ in sel}):
        fr = cache.clip_frames(c)
        from rsmt.motion.motion import Motion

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
    style_clip = _style_clips(cache, sel, styles, all_clips)
    phase = np.stack([phases[c][s:s + WINDOW] for c, s in sel])
    return Windows(wp, quat.unroll(wr, 1), local, wp[:, :, 0].copy(), phase, a["contacts"][idx], styles, style_clip,
                   [f"{cache.clips[c]['name']}@{s}" for c, s in sel])


def _style_clips(cache, sel, styles, all_clips) -> np.ndarray:
    """For each window, 120 frames of the same style from another held-out clip where there is one."""
    L = 120
    pool: dict[str, list[tuple[int, int]]] = {}
    for i, c in enumerate(cache.clips):
        if c["augmentation"] == "none" and (all_clips or c["split"] != "train"):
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


# --- methods ---------------------------------------------------------------------------------------------------------

def zero_velocity(w: Windows, L: int, skeleton) -> tuple[np.ndarray, np.ndarray]:
    last = CONTEXT - 1
    return np.repeat(w.positions[:, last:last + 1], L, 1), np.repeat(w.rotations[:, last:last + 1], L, 1)


def interpolation(w: Windows, L: int, skeleton) -> tuple[np.ndarray, np.ndarray]:
    a, b = CONTEXT - 1, CONTEXT - 1 + L
    t = (np.arange(1, L + 1) / L)[None, :, None]
    root = w.root[:, a:a + 1] * (1 - t) + w.root[:, b:b + 1] * t
    local = quat.slerp(np.repeat(w.local[:, a:a + 1], L, 1), np.repeat(w.local[:, b:b + 1], L, 1),
                       np.broadcast_to(t[..., None], (len(w.root), L, skeleton.num_joints, 1)))
    g_rot, g_pos = fk(local, root, skeleton)
    return g_pos, g_rot


class ModelMethod:
    """A sampler checkpoint run through the transition engine, in batches."""

    def __init__(self, engine, batch: int = 64):
        self.engine, self.batch = engine, batch

    def __call__(self, w: Windows, L: int, skeleton, noise_seed: int | None = None):
        e = self.engine
        pos_out, rot_out = [], []
        for s in range(0, len(w.positions), self.batch):
            sl = slice(s, s + self.batch)
            tgt = CONTEXT - 1 + L
            e.start(w.positions[sl, :CONTEXT], w.rotations[sl, :CONTEXT], w.phase[sl, :CONTEXT],
                    w.positions[sl, tgt - 1:tgt + 1], w.rotations[sl, tgt - 1:tgt + 1], L, w.style_clip[sl],
                    noise_seed=noise_seed)
            while not e.done:
                e.step()
            g = e.generated()  # world == this window's frame (the context was given in it)
            pos_out.append(g.positions.cpu().numpy())
            rot_out.append(g.rotations.cpu().numpy())
        return np.concatenate(pos_out).astype(np.float64), np.concatenate(rot_out).astype(np.float64)


def evaluate(methods: dict, w: Windows, skeleton, spec, lengths=(10, 20, 40), seeds: int = 3,
             progress: bool = True) -> dict:
    P = w.positions.reshape(-1, *w.positions.shape[2:])
    Q = w.rotations.reshape(-1, *w.rotations.shape[2:])
    p_mean, p_std = P.mean(0), P.std(0) + 1e-6
    q_mean, q_std = Q.mean(0), Q.std(0) + 1e-6
    feet = spec.feet
    contact = w.contacts.reshape(-1, 4) > 0.5
    heights = P[:, feet, 1]
    floor = np.array([np.median(heights[contact[:, k], k]) if contact[:, k].any() else heights[:, k].min()
                      for k in range(len(feet))])
    result = {"methods": {}, "ground_truth": {}, "windows": int(len(w.positions)), "lengths": list(lengths),
              "foot_floor_cm": floor.round(3).tolist()}
    jobs = [(name, L) for name in methods for L in lengths]
    bar = tqdm(jobs, desc="benchmark", unit="run", disable=not progress or None)
    for name, L in bar:
        bar.set_postfix_str(f"{name} L={L}")
        fn = methods[name]
        pred_p, pred_q = fn(w, L, skeleton)
        gt_p, gt_q = w.positions[:, CONTEXT:CONTEXT + L], w.rotations[:, CONTEXT:CONTEXT + L]
        pred_q = M.align_quaternions(quat.unroll(pred_q, 1), gt_q)
        row = {
            "l2p": M.l2p(pred_p, gt_p, p_mean, p_std), "l2q": M.l2q(pred_q, gt_q, q_mean, q_std),
            "npss": M.npss(pred_q.reshape(*pred_q.shape[:2], -1), gt_q.reshape(*gt_q.shape[:2], -1)),
            "npss_batch_mean": M.npss_batch_mean(pred_q.reshape(*pred_q.shape[:2], -1),
                                                 gt_q.reshape(*gt_q.shape[:2], -1)),
            "foot_skate": M.foot_skate(pred_p, feet, floor),
            "last_l2p": M.l2p(pred_p[:, -1:], gt_p[:, -1:], p_mean, p_std),
        }
        if isinstance(fn, ModelMethod) and seeds > 1:
            samples = np.stack([fn(w, L, skeleton, noise_seed=s)[0] for s in range(seeds)])
            d = M.diversity(samples)
            row["diversity"], row["apd"] = d["rsmt"], d["apd"]
        else:
            row["diversity"], row["apd"] = 0.0, 0.0
        result["methods"].setdefault(name, {})[str(L)] = {k: round(float(v), 6) for k, v in row.items()}
        if str(L) not in result["ground_truth"]:
            result["ground_truth"][str(L)] = {"foot_skate": round(M.foot_skate(gt_p, feet, floor), 6)}
    return result


ORDER = ["rsmt", "rsmt_no_phase", "rsmt_no_atn", "interpolation", "zero_velocity"]


def report(result: dict, title: str) -> str:
    """A Markdown table laid out like the supplemental's Table 2: one block per metric, L in columns."""
    lengths = [str(L) for L in result["lengths"]]
    names = [n for n in ORDER if n in result["methods"]] + [n for n in result["methods"] if n not in ORDER]
    out = [f"## {title}", "", f"{result['windows']} windows of 65 frames; 10 context frames; L = transition length.", ""]
    blocks = [("L2P", "l2p"), ("L2Q", "l2q"), ("NPSS (power-weighted)", "npss"),
              ("NPSS (authors' mean of batch values, 32 windows)", "npss_batch_mean"), ("Foot skate (cm/frame)", "foot_skate"),
              ("Diversity (RSMT: mean pairwise MSE, cm²)", "diversity"), ("APD (mean pairwise distance, cm)", "apd"),
              ("Last-frame L2P", "last_l2p")]
    out.append("| metric | method | " + " | ".join(f"L = {L}" for L in lengths) + " |")
    out.append("|---|---|" + "---|" * len(lengths))
    for title_, key in blocks:
        for n in names:
            vals = [result["methods"][n][L][key] for L in lengths]
            out.append(f"| {title_} | {n} | " + " | ".join(_fmt(v, key) for v in vals) + " |")
        if key == "foot_skate":
            out.append(f"| {title_} | ground truth | " +
                       " | ".join(_fmt(result["ground_truth"][L]["foot_skate"], key) for L in lengths) + " |")
    if "interpolation" in result["methods"]:
        out += ["", "Ratio to interpolation (NPSS, power-weighted):", ""]
        for n in names:
            if n == "interpolation":
                continue
            r = [result["methods"][n][L]["npss"] / max(result["methods"]["interpolation"][L]["npss"], 1e-12)
                 for L in lengths]
            out.append(f"- {n}: " + " / ".join(f"{x:.2f}" for x in r))
    return "\n".join(out) + "\n"


def _fmt(v: float, key: str) -> str:
    return f"{v:.5f}" if key.startswith("npss") else f"{v:.3f}"


def plot(result: dict, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rsmt.io import atomic_path

    lengths = result["lengths"]
    keys = [("l2p", "L2P"), ("npss", "NPSS"), ("foot_skate", "foot skate (cm/frame)")]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for ax, (k, label) in zip(axes, keys):
        for n, rows in result["methods"].items():
            ax.plot(lengths, [rows[str(L)][k] for L in lengths], marker="o", label=n)
        if k == "foot_skate":
            ax.plot(lengths, [result["ground_truth"][str(L)]["foot_skate"] for L in lengths], "k--", label="ground truth")
        ax.set_xlabel("transition length (frames)")
        ax.set_title(label)
        ax.set_xticks(lengths)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def run_benchmark(data: str, checkpoints: dict[str, str | None], json_out: str, report_out: str | None,
                  lengths=(10, 20, 40), seeds: int = 3, dataset: str | None = None, title: str | None = None) -> str:
    from rsmt.inference.transition import Transition

    from rsmt.io import check_output_path

    check_output_path(json_out)
    if report_out:
        check_output_path(report_out)
    engines = {name: Transition(ck) for name, ck in checkpoints.items()}
    first = next(iter(engines.values()), None)
    path = Path(data)
    all_clips = False
    if (path / "meta.json").exists():
        cache = load_cache(path)
    else:  # a folder of BVH files of a known layout: evaluate on all of it
        from rsmt.data.prepare import prepare

        tmp = Path(tempfile.mkdtemp(prefix="rsmt-bench-"))
        prepare(dataset or _guess_layout(path), path, tmp / "cache", augment=False)
        cache, all_clips = load_cache(tmp / "cache"), True
    torch.manual_seed(0)
    w = build_windows(cache, first, all_clips)
    methods = {name: ModelMethod(e) for name, e in engines.items()}
    methods["interpolation"] = interpolation
    methods["zero_velocity"] = zero_velocity
    result = evaluate(methods, w, cache.skeleton, cache.spec, lengths, seeds)
    result["data"] = str(data)
    result["checkpoints"] = {k: str(v) if v else "bundled" for k, v in checkpoints.items()}
    atomic_write_json(json_out, result)
    text = report(result, title or f"Benchmark on {data}")
    if report_out:
        atomic_write_text(report_out, text)
        plot(result, Path(report_out).with_suffix(".png"))
    return text


def _guess_layout(path: Path) -> str:
    if (path / "Frame_Cuts.csv").exists():
        return "100style"
    if next(path.rglob("dataset-*_*.bvh"), None) is not None:
        return "bandai"
    raise DataError(f"{path}: unknown dataset layout (neither a cache, a Bandai-Namco folder nor a 100STYLE release)")
