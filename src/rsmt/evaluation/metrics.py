"""Transition metrics (docs/design.md §5.2), numpy, on batches of windows.

Shapes: positions (N, T, J, 3) and quaternions (N, T, J, 4) of the *generated* frames in the window frame, ground truth
alike. Statistics for the z-scoring (``mean``, ``std``: (J, 3) or (J, 4)) come from the benchmark's ground truth.
"""

from __future__ import annotations

import numpy as np

from rsmt.motion.contacts import SKATE_HEIGHT, skate_weight  # noqa: F401 (SKATE_HEIGHT: the metric's constant)


def l2_zscored(pred: np.ndarray, gt: np.ndarray, mean: np.ndarray, std: np.ndarray) -> float:
    """L2 norm per frame over all joints and axes of z-scored values, averaged over frames and windows
    (the L2P / L2Q of the in-betweening literature)."""
    d = (pred - mean) / std - (gt - mean) / std
    return float(np.sqrt((d ** 2).sum(axis=(-1, -2))).mean())


def l2p(pred_pos, gt_pos, mean, std) -> float:
    return l2_zscored(pred_pos, gt_pos, mean, std)


def l2q(pred_q, gt_q, mean, std) -> float:
    """Global quaternions; each sequence is made sign-continuous and on the ground truth's hemisphere first."""
    return l2_zscored(align_quaternions(pred_q, gt_q), gt_q, mean, std)


def align_quaternions(q: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Flip q per element so that it lies on the same hemisphere as ref (q and −q are the same rotation)."""
    sign = np.where((q * ref).sum(-1, keepdims=True) < 0, -1.0, 1.0)
    return q * sign


def npss_parts(pred: np.ndarray, gt: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per window and dimension (N, D): the EMD between normalised power spectra, and the ground truth's total power.

    pred, gt: (N, T, D). Power = square of the real part of the FFT over time, normalised per dimension; cumulative
    sums; L1 distance (Gopalakrishnan et al. 2019, as in the LaFAN1 benchmark code).
    """
    gp = np.real(np.fft.fft(gt, axis=1)) ** 2
    pp = np.real(np.fft.fft(pred, axis=1)) ** 2
    g_tot, p_tot = gp.sum(axis=1), pp.sum(axis=1)
    gn = gp / np.maximum(g_tot[:, None], 1e-12)
    pn = pp / np.maximum(p_tot[:, None], 1e-12)
    emd = np.abs(np.cumsum(pn, axis=1) - np.cumsum(gn, axis=1)).sum(axis=1)
    return emd, g_tot


def npss(pred: np.ndarray, gt: np.ndarray) -> float:
    """Power-weighted NPSS over the whole set (N, T, D)."""
    emd, power = npss_parts(pred, gt)
    return float(np.average(emd, weights=power)) if power.sum() > 0 else 0.0


def npss_batch_mean(pred: np.ndarray, gt: np.ndarray, batch: int = 32) -> float:
    """The authors' variant: NPSS per batch of ``batch`` windows, then the mean of the batch values."""
    vals = [npss(pred[i:i + batch], gt[i:i + batch]) for i in range(0, len(pred), batch)]
    return float(np.mean(vals))


def skate_terms(positions: np.ndarray, feet: list[int], floor: np.ndarray | float = 0.0):
    """Foot skate's terms (N, T − 1, feet): speeds v = ‖p_{t+1} − p_t‖ (cm/frame), heights h of the foot joints at
    t+1 above ``floor`` (per foot joint: its contact height) and weights w = clamp(2 − 2^{h/2.5}, 0, 1)."""
    p = positions[..., feet, :]
    h = p[:, 1:, :, 1] - np.asarray(floor)
    return (np.linalg.norm(p[:, 1:] - p[:, :-1], axis=-1), h,
            skate_weight(h))


def foot_skate(positions: np.ndarray, feet: list[int], floor: np.ndarray | float = 0.0) -> float:
    """Σ v·w / #(w > 0) over feet and frames (:func:`skate_terms`)."""
    v, _, w = skate_terms(positions, feet, floor)
    n = (w > 0).sum()
    return float((v * w).sum() / n) if n else 0.0


def lowest_foot(positions: np.ndarray, feet: list[int], floor: np.ndarray | float = 0.0) -> float:
    """The lowest foot joint's height above ``floor`` (per foot joint: its contact height), averaged over windows and
    frames (cm). Foot skate's guard: feet held off the floor slide without counting, so a skate that falls while this
    rises is hovering, not stepping (captured walks: about 0)."""
    return float((positions[..., feet, 1] - np.asarray(floor)).min(-1).mean())


def matched_floor(positions: np.ndarray, feet: list[int], floor: np.ndarray | float = 0.0) -> np.ndarray:
    """Each window's floor (N, 1, feet): ``floor`` (per foot joint: its contact height) moved by the window's own
    median lowest foot, up or down. Foot skate scored on it (:func:`matched_skate`) is the same for a window lifted
    or lowered as a whole, so it cannot fall by hovering; the median, not the mean, so that the flight frames of a run
    (both feet up) do not raise it. The offset itself is the lowest foot's to report (:func:`lowest_foot`)."""
    floor = np.broadcast_to(np.asarray(floor, dtype=float), (len(feet),))
    offset = np.median((positions[..., feet, 1] - floor).min(-1), axis=-1)  # (N,)
    return floor + offset[:, None, None]


def matched_skate(positions: np.ndarray, feet: list[int], floor: np.ndarray | float = 0.0) -> float:
    """:func:`foot_skate` with each window's floor at its own median lowest foot (:func:`matched_floor`)."""
    return foot_skate(positions, feet, matched_floor(positions, feet, floor))


def diversity(samples: np.ndarray) -> dict[str, float]:
    """samples (S, N, T, J, 3): S generations of the same windows. ``rsmt``: mean pairwise MSE of global positions
    (RSMT's definition); ``apd``: mean pairwise Euclidean distance of the whole sequences (the usual APD)."""
    S = samples.shape[0]
    mse, apd = [], []
    for a in range(S):
        for b in range(a + 1, S):
            d = samples[a] - samples[b]
            mse.append((d ** 2).mean())
            apd.append(np.sqrt((d ** 2).reshape(d.shape[0], -1).sum(-1)).mean())
    if not mse:
        return {"rsmt": 0.0, "apd": 0.0}
    return {"rsmt": float(np.mean(mse)), "apd": float(np.mean(apd))}
