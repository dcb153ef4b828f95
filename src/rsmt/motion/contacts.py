"""Feet on the floor: the one definition of each contact concept, for numpy arrays and torch tensors alike
(docs/design.md §1.5, §5.2).

- :func:`speed_contacts`: the dataset's contact labels, soft weights from each foot joint's speed (cm/frame).
- :func:`contact_height`: each foot joint's floor, the median height of its frames in contact.
- :func:`skate_weight`: how much a foot joint at height h above its contact height counts as planted (foot skate,
  the training's skate, ground and height-contact terms).
- :func:`planted`: the retargeter's frames with a foot down, in units of the leg (any skeleton, any units).
"""

from __future__ import annotations

import numpy as np

from rsmt.motion import quat

CONTACT_LOW, CONTACT_HIGH = 0.5, 1.0  # cm/frame: weight 1 below, 0 above, a smoothstep between
SKATE_HEIGHT = 2.5  # cm: the skate weight falls from 1 at the contact height to 0 at 2.5 cm above it


def speed_contacts(positions, feet):
    """(T, J, 3) global positions -> (T, len(feet)) contact weights of the joints ``feet``.

    Foot speed v (cm/frame, forward difference, last frame repeated): weight 1 below 0.5, 2x³ − 3x² + 1 with
    x = (v − 0.5)/0.5 on [0.5, 1), 0 above.
    """
    xp = quat._xp(positions)
    p = positions[..., list(feet), :]
    d = p[1:] - p[:-1]
    speed = xp.sqrt((d * d).sum(-1))
    speed = quat._cat([speed, speed[-1:]], axis=0)
    x = xp.clip((speed - CONTACT_LOW) / (CONTACT_HIGH - CONTACT_LOW), 0.0, 1.0)
    return 2 * x ** 3 - 3 * x ** 2 + 1


def skate_weight(h):
    """clamp(2 − 2^{h/2.5}, 0, 1) of heights ``h`` (cm) above the contact height: 1 at or under it, 0 from 2.5 cm
    above."""
    if quat._is_torch(h):
        return (2.0 - (h.clamp_min(0.0) / SKATE_HEIGHT).exp2()).clamp(0.0, 1.0)
    return np.clip(2.0 - np.power(2.0, np.maximum(h, 0.0) / SKATE_HEIGHT), 0.0, 1.0)


def contact_height(heights, contacts):
    """(..., F) heights of F foot joints and their contact weights -> (F,) each joint's contact height: the median
    height over the frames where its weight is over 0.5, its lowest height where there is none."""
    heights, contacts = heights.reshape(-1, heights.shape[-1]), contacts.reshape(-1, contacts.shape[-1])
    torch_in = quat._is_torch(heights)
    out = []
    for k in range(heights.shape[-1]):
        h = heights[:, k][contacts[:, k] > 0.5]
        if len(h) == 0:
            out.append(heights[:, k].min())
        else:
            out.append(h.quantile(0.5) if torch_in else np.median(h))
    return quat._stack(out) if torch_in else np.array(out)


def planted(positions: np.ndarray, joints: list[int], leg: float, fps: float) -> np.ndarray:
    """(F,) bool: frames where any of ``joints`` is near its lowest height (within 5% of the leg length) and slow
    (under 35% of the leg length per second). ``positions`` (F, J, 3), Y up."""
    F = positions.shape[0]
    out = np.zeros(F, dtype=bool)
    for j in joints:
        y = positions[:, j, 1]
        vel = np.zeros(F)
        if F > 1:
            step = np.linalg.norm(np.diff(positions[:, j], axis=0), axis=-1) * fps
            vel = np.concatenate([step[:1], np.maximum(step[1:], step[:-1]), step[-1:]]) if F > 2 else \
                np.concatenate([step, step])
        out |= (y < np.percentile(y, 5) + 0.05 * leg) & (vel < 0.35 * leg)
    return out
