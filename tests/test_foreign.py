"""The engine on clips of other skeletons (rsmt.data.foreign): a 100STYLE and a CMU clip retargeted onto the
model's skeleton, a transition generated there, the result written back in the clip's own hierarchy, channel
layout, units and frame rate; measured: re-reads, upright, feet at the floor, lands on the target."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from rsmt.data.foreign import load_clip_for, to_model
from rsmt.motion.bvh import format_bvh, parse_bvh, read_bvh
from rsmt.motion.humanoid import humanoid_of

DATA = Path(__file__).parent / "data"
CLIPS = {  # clip, context frames to try (in the file's own frames), lengths
    "100style": (DATA / "100style" / "Angry_FW.bvh", [80, 160, 240, 320], [20, 40]),
    "cmu": (DATA / "cmu" / "01_01.bvh", [80, 160], [20, 40]),
}


@pytest.fixture(scope="module")
def engine():
    from rsmt.inference.transition import Transition

    return Transition()


def _height(motion, roles) -> float:
    """Standing height: the head joint's highest point over the lowest foot joint (the clip's own units)."""
    p = motion.positions()
    feet = [roles.joints[f"{s}_{j}"] for s in ("left", "right") for j in ("ankle", "toe") if f"{s}_{j}" in roles.joints]
    return float(p[:, roles.joints["head"], 1].max() - p[:, feet, 1].min())


@pytest.mark.parametrize("name", list(CLIPS))
def test_transition_on_another_skeleton(engine, name):
    path, frames, lengths = CLIPS[name]
    torch.manual_seed(0)
    fps = engine.model.cfg.fps
    bvh, motion, foreign = load_clip_for(engine.skeleton, engine.spec.spec, path, "context clip")
    assert foreign is not None and motion.skeleton.names == engine.skeleton.names
    roles, clip = humanoid_of(bvh)
    height = _height(clip, roles)
    upright = float((clip.positions()[:, roles.joints["head"], 1] - clip.positions()[:, 0, 1]).min())
    model = motion.resample(fps)
    phase = engine.phase_of(model)
    feet = [roles.joints[f"{s}_{j}"] for s in ("left", "right") for j in ("ankle", "toe")]
    floor = np.percentile(clip.positions()[:, feet, 1].min(1), 5)  # the clip's own lowest foot with the feet down
    errors = []
    for frame in frames:
        for length in lengths:
            ci = int(round(frame * fps / bvh.fps))
            ti = ci + length
            out = engine.generate(model.slice(0, ci + 1), model.slice(0, ti + 1), length, model,
                                  context_phase=phase[:ci + 1])
            written = foreign.to_file(out)
            back = parse_bvh(format_bvh(written))
            assert back.names == bvh.names and back.channels == bvh.channels and back.fps == bvh.fps
            assert np.allclose(back.offsets, bvh.offsets)
            m = back.to_motion(root=roles.name("hips"))
            p = m.positions()
            # the generated part starts where the clip's context ends: the file's frames line up with the clip's
            t_clip = clip.positions()[int(round(ti * bvh.fps / fps)), 0]
            errors.append(np.linalg.norm(p[-1, 0] - t_clip) / height)
            # upright: the head well above the hips in every frame, by at least 3/4 of the clip's own least (CMU 01_01
            # crouches to 0.19 of body height itself; a fixed 0.2 would fail the captured clip)
            assert (p[:, roles.joints["head"], 1] - p[:, 0, 1]).min() > 0.75 * upright
            # feet at the floor: the lowest foot joint never far below the clip's floor, and down on the floor often
            lowest = p[:, feet, 1].min(1)
            assert lowest.min() > floor - 0.03 * height
            assert np.abs(np.median(lowest) - floor) < 0.03 * height
    errors = np.array(errors)
    print(f"{name}: last root / body height: median {np.median(errors):.4f}, max {errors.max():.4f}")
    assert errors.max() <= 0.03  # every transition lands within 3% of body height (issue 16)


def test_own_skeleton_passes_through(engine):
    bvh, motion, foreign = load_clip_for(engine.skeleton, engine.spec.spec,
                                         DATA / "bandai" / "dataset-2_walk_normal_001.bvh", "context clip")
    assert foreign is None and "retargeted_from" not in motion.meta  # no height pull, no landing correction
    assert np.array_equal(motion.rotations, bvh.to_motion(root="Hips").rotations)


def test_motion_of_another_skeleton(engine):
    """Motion objects (the Python API): to_model retargets, Foreign.to_clip brings a model motion back."""
    roles, clip = humanoid_of(read_bvh(DATA / "100style" / "Elated_FW.bvh"))
    model, foreign = to_model(clip, engine.skeleton)
    assert model.skeleton.names == engine.skeleton.names and model.num_frames == clip.num_frames
    back = foreign.to_clip(model, clip.fps)
    assert back.skeleton.names == clip.skeleton.names
    drift = np.linalg.norm(back.positions()[:, 0] - clip.positions()[:, 0], axis=-1)
    assert np.median(drift) < 2.0  # cm: the round trip keeps the root where it was


def test_cli_transition_on_a_cmu_clip(tmp_path, capsys):
    """``rsmt transition`` with a CMU context and target (31 joints, 120 fps, CMU units) and a Bandai style clip:
    the file is the CMU clip's hierarchy, channels and rate, re-reads, and ends near the target."""
    from rsmt.cli import main

    clip = DATA / "cmu" / "01_01.bvh"
    out = tmp_path / "t.bvh"
    style = DATA / "bandai" / "dataset-2_walk_elderly_001.bvh"
    assert main(["transition", "--context", f"{clip}:160", "--target", f"{clip}:320", "--frames", "40",
                 "--style", str(style), "--out", str(out)]) == 0
    msg = capsys.readouterr().out
    assert "31-joint skeleton" in msg and "120 fps" in msg
    src, back = read_bvh(clip), read_bvh(out)
    assert back.names == src.names and back.channels == src.channels and back.fps == 120
    assert back.num_frames == 197  # 10 + 40 frames at 30 fps, written at 120
    roles, clip_motion = humanoid_of(src)
    p = back.to_motion(root="Hips").positions()
    height = _height(clip_motion, roles)
    miss = p[-1, 0] - clip_motion.positions()[320, 0]
    # on retargeted input the root height is pulled onto the target's and the ground position corrected over the
    # transition (Transition.sequence), so it lands within 3% of body height like every case above
    assert np.linalg.norm(miss) < 0.03 * height
    assert (p[:, roles.joints["head"], 1] - p[:, 0, 1]).min() > 0.2 * height


def test_generate_takes_motions_of_other_skeletons(engine):
    """Transition.generate with a 100STYLE context and target and a CMU style clip (Motion objects): the result is
    on the context's skeleton at its rate."""
    torch.manual_seed(0)
    _, ctx = humanoid_of(read_bvh(DATA / "100style" / "Elated_FW.bvh"))
    _, style = humanoid_of(read_bvh(DATA / "cmu" / "01_01.bvh"))
    out = engine.generate(ctx.slice(0, 241), ctx.slice(0, 321), 40, style)
    assert out.skeleton.names == ctx.skeleton.names and out.fps == 60
    assert out.num_frames == 99
    assert np.linalg.norm(out.positions()[-1, 0] - ctx.positions()[320, 0]) < 0.03 * 165


def test_demo_and_sequence_with_clips_of_other_skeletons(tmp_path, capsys):
    """``rsmt demo --context`` on a 100STYLE clip and ``rsmt sequence`` with a CMU context and a 100STYLE target:
    files in the context clip's skeleton and rate."""
    from rsmt.cli import main

    angry, cmu = DATA / "100style" / "Angry_FW.bvh", DATA / "cmu" / "01_01.bvh"
    assert main(["demo", "--context", f"{angry}:120", "--out", str(tmp_path / "demo"), "--no-preview"]) == 0
    assert "23-joint skeleton" in capsys.readouterr().out
    for path in sorted((tmp_path / "demo").glob("transition_*.bvh")):
        written = read_bvh(path)
        assert written.names == read_bvh(angry).names and written.fps == 60
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"context": f"{cmu}:160", "segments": [
        {"target": f"{angry}:300", "frames": 30, "style": str(DATA / "bandai" / "dataset-2_walk_elderly_001.bvh")},
        {"target": f"{cmu}:400", "frames": 20, "style": str(angry)}]}))
    assert main(["sequence", "--plan", str(plan), "--out", str(tmp_path / "seq.bvh")]) == 0
    written = read_bvh(tmp_path / "seq.bvh")
    assert written.names == read_bvh(cmu).names and written.fps == 120 and written.num_frames == 4 * 59 + 1
    assert main(["demo", "--context", f"{angry}:470", "--out", str(tmp_path / "d2"), "--no-preview"]) == 2
    assert "40 after it" in capsys.readouterr().err
