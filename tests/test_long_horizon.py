"""The bundled checkpoint over long horizons: chained transitions for 10,000 frames stay finite, on the ground and on
the skeleton; the same inputs give the same motion."""

import numpy as np
import pytest

from rsmt.inference.demo import samples_dir
from rsmt.inference.transition import Transition, bundled_sampler_dir
from rsmt.motion import quat
from rsmt.motion.bvh import read_bvh
from rsmt.motion.motion import Motion

pytestmark = pytest.mark.skipif(not (bundled_sampler_dir() / "model.safetensors").exists(),
                                reason="no bundled sampler checkpoint")


def _sample(name):
    return read_bvh(samples_dir() / f"dataset-2_walk_{name}.bvh").to_motion(root="Hips")


def _placed(clip: Motion, frame: int, spec, to_xz: np.ndarray, heading: float) -> Motion:
    """Frames frame-1..frame of ``clip``, turned about +Y so that the last one faces ``heading`` and moved so that its
    root is above ``to_xz``."""
    part = clip.slice(frame - 1, frame + 1)
    f = spec.facing(part.positions()[-1])
    turn = heading - np.arctan2(f[0], f[2])
    q = np.array([np.cos(turn / 2), 0.0, np.sin(turn / 2), 0.0])
    root = quat.mul_vec(q, part.root_positions - part.root_positions[-1] * [1, 0, 1]) + [to_xz[0], 0, to_xz[1]]
    rot = part.rotations.copy()
    rot[:, 0] = quat.mul(q, rot[:, 0])
    return Motion(part.skeleton, rot, root, part.fps)


def test_ten_thousand_frames_stay_finite_grounded_and_rigid():
    engine = Transition()
    walk = _sample("normal_023")
    styles = [_sample(s) for s in ("elderly_017", "active_031", "exhausted_023", "feminine_027")]
    lengths = engine.skeleton.bone_lengths()
    heights = walk.positions()[:, 0, 1]
    lo, hi = heights.min() - 15, heights.max() + 15
    context, phase = walk.slice(0, 70), None  # 70 frames: enough for phase labels
    total, k = 0, 0
    feet_min = []
    rng = np.random.default_rng(0)
    while total < 10_000:
        pos = context.positions()
        facing = engine.spec.facing(pos[-1])
        heading = np.arctan2(facing[0], facing[2]) + rng.uniform(-0.6, 0.6)
        ahead = pos[-1, 0, [0, 2]] + 110 * np.array([np.sin(heading), np.cos(heading)])
        target = _placed(walk, int(rng.integers(40, 149)), engine.spec, ahead, heading)
        out = engine.generate(context, target, 40, styles[k % len(styles)], context_phase=phase)
        g = engine.generated()
        gp = g.positions[0].numpy()
        assert np.isfinite(gp).all() and np.isfinite(out.rotations).all()
        bones = np.linalg.norm(gp[:, 1:] - gp[:, engine.skeleton.parents[1:]], axis=-1)
        assert np.abs(bones - lengths[1:]).max() < 1e-2  # no drift of bone lengths
        root_y = gp[:, 0, 1]
        assert lo < root_y.min() and root_y.max() < hi, (k, root_y.min(), root_y.max())
        feet_min.append(gp[:, engine.spec.feet, 1].min())
        total += 40
        k += 1
        context, phase = out.slice(out.num_frames - 10), engine.last_phase[-10:]
    assert total >= 10_000
    feet_min = np.array(feet_min)
    assert np.all(feet_min > -10) and np.median(feet_min) < 15  # the feet keep touching the ground


def test_same_inputs_give_the_same_motion():
    engine = Transition()
    walk, style = _sample("normal_023"), _sample("elderly_017")
    a = engine.generate(walk.slice(0, 70), walk.slice(0, 110), 40, style)
    b = Transition().generate(walk.slice(0, 70), walk.slice(0, 110), 40, style)
    assert np.array_equal(a.rotations, b.rotations) and np.array_equal(a.root_positions, b.root_positions)
