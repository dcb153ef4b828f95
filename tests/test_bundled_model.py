"""The bundled checkpoint over long horizons: chained transitions for 400 frames (10,000 in the slow tier) stay
finite, on the ground and on the skeleton; the same inputs give the same motion."""

import numpy as np
import pytest

from rsmt.assets import bundled, samples_dir
from rsmt.inference.transition import Transition
from rsmt.motion import quat
from rsmt.motion.bvh import read_bvh
from rsmt.motion.motion import Motion

pytestmark = pytest.mark.skipif(not (bundled("sampler") / "model.safetensors").exists(),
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


@pytest.mark.parametrize("frames", [400, pytest.param(10_000, marks=pytest.mark.slow)])
def test_chained_frames_stay_finite_grounded_and_rigid(frames):
    """Transitions of 40 frames chained from generated frames, each to a random target 110 cm ahead: every segment
    finite, on the skeleton's bone lengths, its root within the sample walk's heights; the feet keep touching the
    ground. The same checks per segment over 400 frames (fast tier) and 10,000 (slow)."""
    engine = Transition(height_pull=True)  # chaining from generated frames, as Transition.sequence does
    walk = _sample("normal_023")
    styles = [_sample(s) for s in ("elderly_017", "active_031", "exhausted_023", "feminine_027")]
    lengths = engine.skeleton.bone_lengths()
    heights = walk.positions()[:, 0, 1]
    lo, hi = heights.min() - 15, heights.max() + 15
    context, phase = walk.slice(0, 70), None  # 70 frames: enough for phase labels
    total, k = 0, 0
    feet_min = []
    rng = np.random.default_rng(0)
    while total < frames:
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
    assert total >= frames
    feet_min = np.array(feet_min)
    assert np.all(feet_min > -10) and np.median(feet_min) < 15  # the feet keep touching the ground


def test_same_inputs_give_the_same_motion():
    engine = Transition()
    walk, style = _sample("normal_023"), _sample("elderly_017")
    a = engine.generate(walk.slice(0, 70), walk.slice(0, 110), 40, style)
    b = Transition().generate(walk.slice(0, 70), walk.slice(0, 110), 40, style)
    assert np.array_equal(a.rotations, b.rotations) and np.array_equal(a.root_positions, b.root_positions)


def test_last_frame_lands_on_the_target_on_held_out_takes():
    """The sample clips are held-out takes: the generated last frame is far closer to the target than the context's
    last frame was."""
    engine = Transition()
    ratios = []
    for name, style in [("normal_023", "elderly_017"), ("active_031", "exhausted_023"), ("feminine_027", "active_031")]:
        clip = _sample(name)
        for c, L in [(70, 20), (80, 40), (100, 30)]:
            out = engine.generate(clip.slice(0, c + 1), clip.slice(0, c + L + 1), L, _sample(style))
            target = clip.positions()[c + L]
            gen = np.linalg.norm(out.positions()[-1] - target, axis=-1).mean()
            ctx = np.linalg.norm(clip.positions()[c] - target, axis=-1).mean()
            ratios.append(gen / ctx)
    assert np.median(ratios) < 0.25 and max(ratios) < 0.5, ratios


def test_transition_on_a_clip_no_model_saw(tmp_path):
    """Bandai dataset 1 (another capture session), frame 60 to 90 of the same clip, in the elderly style: an upright
    body, no root jump, the last root within 25 cm of the target's."""
    from rsmt.cli import main

    from conftest import DATA

    clip = DATA / "bandai-ds1" / "dataset-1_walk_old_001.bvh"
    out = tmp_path / "t.bvh"
    assert main(["transition", "--context", f"{clip}:60", "--target", f"{clip}:90", "--frames", "30",
                 "--style", str(samples_dir() / "dataset-2_walk_elderly_017.bvh"), "--out", str(out)]) == 0
    m = read_bvh(out).to_motion(root="Hips")
    src = read_bvh(clip).to_motion(root="Hips")
    p = m.positions()
    names = m.skeleton.names
    head, hips = p[:, names.index("Head"), 1], p[:, 0, 1]
    feet = p[:, [names.index(n) for n in ("Foot_L", "Foot_R", "Toes_L", "Toes_R")], 1].max(axis=1)
    assert (head > hips + 30).all() and (hips > feet + 15).all()
    steps = np.linalg.norm(np.diff(p[:, 0], axis=0), axis=-1)
    ctx_steps = np.linalg.norm(np.diff(src.positions()[51:61, 0], axis=0), axis=-1)
    assert steps.max() < 3 * ctx_steps.max() + 1.0  # no root jump, at the join or later
    assert np.linalg.norm(p[-1, 0] - src.positions()[90, 0]) < 25


def test_halved_duration_feet_slide_less_onto_the_predicted_ankles():
    """The output's bone projection (docs/design.md §3.3): on held-out takes, a target 40 frames ahead asked in 20, the
    generated feet skate less with each leg solved onto its predicted ankle than with the bones set parents first
    (which lengthens short shins downwards and pushes moving feet into the floor), and both keep the bone lengths."""
    from rsmt.evaluation.metrics import foot_skate

    engine = Transition()
    feet, sk = list(engine.spec.feet), engine.skeleton
    lengths = np.linalg.norm(sk.offsets, axis=-1)
    ours, first = [], []
    for name, style in [("normal_023", "elderly_017"), ("active_031", "exhausted_023"), ("feminine_027", "active_031")]:
        clip = _sample(name)
        floor = np.percentile(clip.positions()[:, feet, 1], 20, axis=0)  # each foot joint's height when down
        for c in (70, 100, 130):
            engine.generate(clip.slice(0, c + 1), clip.slice(0, c + 41), 20, _sample(style))
            for keep, out in ((True, ours), (False, first)):
                p = engine.generated(keep_ankles=keep).positions.cpu().numpy()[0]
                bones = np.linalg.norm(p[:, 1:] - p[:, sk.parents[1:]], axis=-1)
                assert np.allclose(bones, lengths[1:], atol=1e-3)
                out.append(foot_skate(p[None], feet, floor))
    ours, first = np.array(ours), np.array(first)
    assert np.all(ours <= first * 1.02 + 0.01) and ours.mean() < 0.85 * first.mean(), (ours, first)
