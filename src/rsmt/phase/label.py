"""Per-frame phase labels: the periodic autoencoder on every stride-1 window, each result given to its centre frame.

A clip of T frames has T − 1 velocity frames and T − N full windows (N = 61); window s labels frame ``s + N//2``, so
frames ``N//2 .. T − N//2 − 2`` get labels and the others (30 at the start, 31 at the end) are cropped: ``valid`` is
False there and every array holds 0.

Per frame and channel: ``shift`` S in [0, 1) cycles, ``amplitude`` A, ``frequency`` F (the FFT's, Hz) and
``velocity`` = wrap(S_t − S_{t−1}) / dt (Hz, wrap to [−0.5, 0.5); backward difference, so it is the phase advance that
*reached* frame t; the first labelled frame copies the second's). ``vector`` (T, 2M) is the phase vector, **interleaved**
per channel: ``vector[:, 2m] = A_m/0.1·cos 2πS_m``, ``vector[:, 2m+1] = A_m/0.1·sin 2πS_m`` (``reshape(T, M, 2)``
gives the (cos, sin) pairs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from tqdm import tqdm

from rsmt.data.phase_features import phase_vector, root_local_velocities, window_starts, windows
from rsmt.errors import DataError, SkeletonError
from rsmt.models.phase import PhaseAutoencoder

BATCH = 1024


@dataclass
class ClipPhase:
    shift: np.ndarray  # (T, M) cycles in [0, 1)
    amplitude: np.ndarray  # (T, M)
    frequency: np.ndarray  # (T, M) Hz, power-weighted FFT frequency
    velocity: np.ndarray  # (T, M) Hz, wrapped ΔS / dt
    vector: np.ndarray  # (T, 2M) interleaved (A/0.1·cos 2πS, A/0.1·sin 2πS)
    valid: np.ndarray  # (T,) bool: a full centred window exists

    @property
    def frames(self) -> np.ndarray:
        return np.flatnonzero(self.valid)


def wrap(cycles):
    """Wrap phase differences (cycles) to [−0.5, 0.5)."""
    return (cycles + 0.5) % 1.0 - 0.5


@torch.no_grad()
def label_velocities(model: PhaseAutoencoder, velocities: np.ndarray) -> ClipPhase:
    """(T−1, 3J) root-local velocities of a T-frame clip -> its per-frame labels."""
    cfg = model.config
    N, M, T = cfg.window, cfg.channels, len(velocities) + 1
    if velocities.ndim != 2 or velocities.shape[1] != cfg.input_channels:
        raise DataError(f"phase input has shape {velocities.shape}, the model reads (frames, {cfg.input_channels})")
    starts = window_starts(len(velocities), N, 1)
    S, A, F = (np.zeros((T, M), dtype=np.float32) for _ in range(3))
    valid = np.zeros(T, dtype=bool)
    if len(starts):
        device = next(model.parameters()).device
        parts = []
        for i in range(0, len(starts), BATCH):
            x = torch.from_numpy(windows(velocities, starts[i:i + BATCH], N)).to(device)
            p = model.encode(x)
            parts.append(torch.stack([p.shift, p.amplitude, p.frequency]).cpu().numpy())
        s, a, f = np.concatenate(parts, axis=1)
        frames = starts + N // 2
        S[frames], A[frames], F[frames], valid[frames] = s % 1.0, a, f, True
    vel = np.zeros((T, M), dtype=np.float32)
    f = np.flatnonzero(valid)
    if len(f) > 1:
        vel[f[1:]] = wrap(S[f[1:]] - S[f[:-1]]) * cfg.fps
        vel[f[0]] = vel[f[1]]
    vec = phase_vector(S.astype(np.float64), A.astype(np.float64)).astype(np.float32)
    vec[~valid] = 0
    return ClipPhase(S, A, F, vel, vec, valid)


def check_skeleton(model: PhaseAutoencoder, names: list[str], what: str) -> None:
    joints = model.config.joints
    if list(names) != joints:
        diff = next((f"joint {i}: {a!r} vs {b!r}" for i, (a, b) in enumerate(zip(names, joints)) if a != b),
                    f"{len(names)} joints vs {len(joints)}")
        raise SkeletonError(f"{what} does not have the phase model's skeleton ({diff})")


def label_motion(model: PhaseAutoencoder, motion, spec) -> ClipPhase:
    """Labels of a :class:`Motion` on ``spec`` (resampled to the model's fps here if needed)."""
    check_skeleton(model, motion.skeleton.names, "this clip")
    motion = motion.resample(model.config.fps)
    return label_velocities(model, root_local_velocities(motion.positions(), spec))


def label_cache(cache, model: PhaseAutoencoder, config: dict, digest: str, source: str) -> dict:
    """Label every frame of every clip and store ``phase.npz`` in the cache; returns the record put in meta.json."""
    check_skeleton(model, cache.skeleton.names, f"cache {cache.root}")
    if abs(cache.fps - model.config.fps) > 1e-6:
        raise DataError(f"cache {cache.root} is at {cache.fps:g} fps, the phase model at {model.config.fps:g}")
    spec = cache.spec
    n, M = len(cache.arrays["positions"]), model.config.channels
    out = {"phase_shift": np.zeros((n, M), np.float32), "phase_amplitude": np.zeros((n, M), np.float32),
           "phase_frequency": np.zeros((n, M), np.float32), "phase_velocity": np.zeros((n, M), np.float32),
           "phase_vector": np.zeros((n, 2 * M), np.float32), "phase_valid": np.zeros(n, bool)}
    for i in tqdm(range(len(cache.clips)), desc="label phase", unit="clip", disable=None):
        sl = cache.clip_frames(i)
        lab = label_velocities(model, root_local_velocities(cache.arrays["positions"][sl], spec))
        for key, arr in (("phase_shift", lab.shift), ("phase_amplitude", lab.amplitude),
                         ("phase_frequency", lab.frequency), ("phase_velocity", lab.velocity),
                         ("phase_vector", lab.vector), ("phase_valid", lab.valid)):
            out[key][sl] = arr
    record = {"model": config, "weights_sha256": digest, "source": source, "channels": M,
              "window": model.config.window, "labelled_frames": int(out["phase_valid"].sum()), "frames": int(n),
              "vector_layout": "interleaved: [2m] = A_m/0.1*cos(2*pi*S_m), [2m+1] = A_m/0.1*sin(2*pi*S_m)",
              "velocity": "wrap(S_t - S_{t-1}) * fps (Hz), backward difference"}
    cache.write_arrays("phase.npz", out, {"phase": record})
    return record


def strongest_channels(labels: ClipPhase, k: int = 3) -> list[int]:
    """The ``k`` channels of highest mean amplitude over the labelled frames, strongest first."""
    return [int(m) for m in np.argsort(-labels.amplitude[labels.valid].mean(0))[:k]]


def phase_report(labels: ClipPhase, fps: float, **info) -> dict:
    """JSON-ready per-frame lists (labelled frames only, each frames × M): ``phase`` (S, cycles in [0, 1)),
    ``amplitude``, ``frequency`` (FFT, Hz), ``phase_velocity`` (Hz); ``frames`` gives their frame indices."""
    f = labels.frames

    def rows(a):
        return np.round(a[f].astype(np.float64), 6).tolist()

    return {**info, "fps": fps, "channels": int(labels.shift.shape[1]), "num_frames": int(len(labels.valid)),
            "frames": f.tolist(), "phase": rows(labels.shift), "amplitude": rows(labels.amplitude),
            "frequency": rows(labels.frequency), "phase_velocity": rows(labels.velocity),
            "strongest_channels": strongest_channels(labels) if len(f) else []}


def describe(report: dict) -> list[str]:
    """A few printable lines: what was labelled and the strongest channels' amplitude and frequencies."""
    f = report["frames"]
    if not f:
        return [f"{report.get('clip', 'clip')}: {report['num_frames']} frames at {report['fps']:g} fps are too few "
                f"for a phase label (a full centred window needs more than 61)"]
    lines = [f"{report.get('clip', 'clip')}: frames {f[0]}..{f[-1]} of {report['num_frames']} labelled "
             f"({report['channels']} channels, model: {report.get('model', '?')})",
             "channel  amplitude  frequency (FFT, Hz)  phase velocity (Hz)"]
    A, F, V = (np.asarray(report[k]) for k in ("amplitude", "frequency", "phase_velocity"))
    for m in report["strongest_channels"]:
        lines.append(f"{m:>7}  {A[:, m].mean():>9.3f}  {np.median(F[:, m]):>19.3f}  {np.median(V[:, m]):>19.3f}")
    return lines
