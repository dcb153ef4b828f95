"""The DeepPhase figure for one clip: per-channel phase over time, amplitude, frequency, and a PCA of the phase
manifold (the phase vectors of all labelled frames projected on their two principal components)."""

from __future__ import annotations

import numpy as np

from rsmt.errors import DataError
from rsmt.phase.label import ClipPhase


def phase_pca(vectors: np.ndarray, k: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """(T, D) phase vectors -> (T, k) projections on the first k principal components, and their variance ratios."""
    x = vectors - vectors.mean(0)
    _, s, vt = np.linalg.svd(x, full_matrices=False)
    var = s ** 2 / max((s ** 2).sum(), 1e-12)
    return x @ vt[:k].T, var[:k]


def plot_phase(labels: ClipPhase, fps: float, path, title: str = "") -> None:
    """Write the figure to ``path`` (PNG/PDF/SVG by extension), atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.gridspec import GridSpec

    from rsmt.io import atomic_path

    f = labels.frames
    if len(f) < 2:
        raise DataError("the clip has no phase labels to plot: it needs more than 61 frames at 30 fps")
    t = f / fps
    S, A, F = labels.shift[f], labels.amplitude[f], labels.frequency[f]
    M = S.shape[1]
    colors = plt.get_cmap("tab10")(np.arange(M) % 10)
    a_max = max(float(A.max()), 1e-9)

    fig = plt.figure(figsize=(15, 9), constrained_layout=True)
    gs = GridSpec(M, 2, figure=fig, width_ratios=[1.35, 1])
    for m in range(M):
        ax = fig.add_subplot(gs[m, 0])
        # sawtooth of the phase, faded where the channel is weak; break the line at each wrap
        pts = np.stack([t, S[:, m]], axis=1)
        segs = np.stack([pts[:-1], pts[1:]], axis=1)
        keep = np.abs(np.diff(S[:, m])) < 0.5
        alpha = np.clip(0.15 + 0.85 * A[:-1, m] / a_max, 0, 1)
        rgba = np.tile(colors[m], (len(segs), 1))
        rgba[:, 3] = alpha
        ax.add_collection(LineCollection(segs[keep], colors=rgba[keep], linewidths=1.6))
        ax.set_xlim(t[0], t[-1])
        ax.set_ylim(-0.05, 1.05)
        ax.set_yticks([])
        ax.set_ylabel(f"{m}", rotation=0, labelpad=10, va="center", fontsize=10, color=colors[m], weight="bold")
        ax.text(1.005, 0.5, f"A {A[:, m].mean():.2f}\nF {np.median(F[:, m]):.2f} Hz", transform=ax.transAxes,
                fontsize=7, va="center")
        if m == 0:
            ax.set_title("phase per channel (cycles, 0–1; faded = low amplitude)", fontsize=10)
        if m < M - 1:
            ax.set_xticklabels([])
        else:
            ax.set_xlabel("time (s)")

    sub = gs[:, 1].subgridspec(3, 1, height_ratios=[1, 1, 1.4])
    ax = fig.add_subplot(sub[0])
    for m in range(M):
        ax.plot(t, A[:, m], color=colors[m], lw=1.2, label=str(m))
    ax.set_title("amplitude", fontsize=10)
    ax.set_xlim(t[0], t[-1])
    ax.legend(fontsize=7, title="channel", title_fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax = fig.add_subplot(sub[1])
    for m in range(M):
        ax.plot(t, F[:, m], color=colors[m], lw=1.2)
    ax.set_title("frequency (Hz, FFT)", fontsize=10)
    ax.set_xlim(t[0], t[-1])
    ax.set_xlabel("time (s)")
    ax = fig.add_subplot(sub[2])
    proj, var = phase_pca(labels.vector[f].astype(np.float64))
    ax.plot(proj[:, 0], proj[:, 1], color="0.8", lw=0.8, zorder=1)
    sc = ax.scatter(proj[:, 0], proj[:, 1], c=t, cmap="viridis", s=10, zorder=2)
    fig.colorbar(sc, ax=ax, label="time (s)")
    ax.set_title(f"phase manifold, PCA of the {labels.vector.shape[1]}-d phase vectors", fontsize=10)
    ax.set_xlabel(f"PC 1 ({100 * var[0]:.0f}%)")
    ax.set_ylabel(f"PC 2 ({100 * var[1]:.0f}%)" if len(var) > 1 else "PC 2")
    ax.set_aspect("equal", adjustable="datalim")
    if title:
        fig.suptitle(title, fontsize=12)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format=str(path).rsplit(".", 1)[-1].lower() if "." in str(path) else "png")
    plt.close(fig)
