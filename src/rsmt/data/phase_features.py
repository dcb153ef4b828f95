"""The phase model's input (docs/design.md §2.1): per-frame joint displacements in the root-local facing frame, in
windows.

Per frame t: ``v[t] = R_y(−θ_t) (p[t+1] − p[t])`` for every joint (cm/frame, i.e. velocity ×dt), with θ_t the facing
yaw at frame t (:meth:`BoundSpec.facing`, θ = atan2(f_x, f_z)). A clip of T frames has T − 1 velocity frames; the
channels are joint-major, ``[j0.x, j0.y, j0.z, j1.x, ...]`` (3J). A window of N velocity frames starting at s is
mean-removed per channel; it describes the frame ``s + N//2`` (its centre velocity ``p[s+N//2+1] − p[s+N//2]``).
"""

from __future__ import annotations

import numpy as np

from rsmt.data.features import heading_angle, yaw_quat
from rsmt.motion import quat
from rsmt.motion.spec import BoundSpec

AMPLITUDE_SCALE = 0.1  # the phase vector holds A / 0.1 (docs/design.md §2.4)



def root_local_velocities(positions: np.ndarray, spec: BoundSpec) -> np.ndarray:
    """(T, J, 3) global positions -> (T−1, 3J) float32 root-local per-frame displacements."""
    positions = np.asarray(positions, dtype=np.float64)
    theta = heading_angle(spec.facing(positions[:-1]))  # (T-1,)
    d = positions[1:] - positions[:-1]
    local = quat.mul_vec(yaw_quat(-theta)[:, None, :], d)
    return local.reshape(len(d), -1).astype(np.float32)


def window_starts(num_velocity_frames: int, window: int, step: int) -> np.ndarray:
    """Starts of the full windows of ``window`` velocity frames, every ``step`` frames."""
    return np.arange(0, max(num_velocity_frames - window + 1, 0), step, dtype=np.int64)


def windows(velocities: np.ndarray, starts: np.ndarray, window: int) -> np.ndarray:
    """(T, C) velocities, (W,) starts -> (W, C, window) float32 windows, mean-removed per channel and window."""
    idx = np.asarray(starts)[:, None] + np.arange(window)
    w = velocities[idx]  # (W, window, C)
    w = w - w.mean(axis=1, keepdims=True)
    return np.ascontiguousarray(w.transpose(0, 2, 1), dtype=np.float32)


def phase_vector(shift: np.ndarray, amplitude: np.ndarray) -> np.ndarray:
    """(..., M) shift S (cycles) and amplitude A -> (..., 2M) interleaved (A/0.1·cos 2πS, A/0.1·sin 2πS)."""
    a = amplitude / AMPLITUDE_SCALE
    angle = 2 * np.pi * shift
    return np.stack([a * np.cos(angle), a * np.sin(angle)], axis=-1).reshape(*shift.shape[:-1], -1)


def from_phase_vector(vector: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverse of :func:`phase_vector`: (..., 2M) -> shift in [0, 1) and amplitude, each (..., M)."""
    v = vector.reshape(*vector.shape[:-1], -1, 2)
    return (np.arctan2(v[..., 1], v[..., 0]) / (2 * np.pi)) % 1.0, np.hypot(v[..., 0], v[..., 1]) * AMPLITUDE_SCALE
