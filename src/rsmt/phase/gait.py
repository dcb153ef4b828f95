"""The gait cycle measured from foot contacts: a reference the phase channels' frequencies are checked against.

Contacts come from foot speed (:func:`rsmt.data.features.foot_contacts`, DESIGN §1); a foot is down while the larger of
its ankle and toe weights is above 0.5. A cycle runs from one touch-down of the left foot to its next, so a walk is
about 1 Hz (two steps per cycle).
"""

from __future__ import annotations

import numpy as np

from rsmt.data.features import foot_contacts
from rsmt.motion.spec import BoundSpec

MIN_CYCLE_S = 0.4  # touch-downs closer than this are one contact flickering


def touchdowns(positions: np.ndarray, spec: BoundSpec, fps: float, side: str = "left") -> np.ndarray:
    """Frames where the ``side`` foot comes down: rising edges of its contact (max over ankle and toe > 0.5)."""
    w = foot_contacts(np.asarray(positions, dtype=np.float64), spec)  # (T, 4): L ankle, L toe, R ankle, R toe
    down = (w[:, :2] if side == "left" else w[:, 2:]).max(axis=1) > 0.5
    rising = np.flatnonzero(down[1:] & ~down[:-1]) + 1
    kept: list[int] = []
    for f in rising:
        if not kept or f - kept[-1] >= MIN_CYCLE_S * fps:
            kept.append(int(f))
    return np.array(kept, dtype=np.int64)


def gait_frequency(positions: np.ndarray, spec: BoundSpec, fps: float, side: str = "left") -> float | None:
    """Cycles per second from the median touch-down-to-touch-down period of one foot (None: fewer than 2 cycles)."""
    t = touchdowns(positions, spec, fps, side)
    if len(t) < 3:
        return None
    return float(fps / np.median(np.diff(t)))
