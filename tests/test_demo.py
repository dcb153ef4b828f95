"""``rsmt demo`` on the bundled sampler: the style judge's verdict on every style's transition, a style switch and a
moved target (d = 2, d = -1), each written as a BVH that reads back; the previews carry the verdicts (slow tier: the
whole demo with its GIFs; fast tier: the files without previews, and a marked render)."""

import re

import numpy as np
import pytest

from rsmt.assets import bundled
from rsmt.commands.demo import (
    CONTEXT_CLIP,
    CONTEXT_FRAME,
    DISTANCES,
    FRAMES,
    STYLES,
    SWITCH_STYLE,
    TARGET_FRAME,
    TURN,
    compact_gif,
    samples_dir,
)
from rsmt.data.constants import CONTEXT_FRAMES
from rsmt.errors import RsmtError
from rsmt.motion.bvh import read_bvh

pytestmark = pytest.mark.skipif(not (bundled("sampler") / "model.safetensors").exists(),
                                reason="no bundled sampler checkpoint")
VERDICT = re.compile(r"judged (\w+) (\d+)%")


def _demo(tmp_path, capsys, preview: bool):
    from rsmt.cli import main

    out = tmp_path / "demo"
    assert main(["demo", "--out", str(out)] + ([] if preview else ["--no-preview"])) == 0
    return out, capsys.readouterr().out.splitlines()


def _check_files_and_lines(out, lines):
    from rsmt.evaluation.judge import load_style_judge

    classes = load_style_judge().classes
    sample = read_bvh(samples_dir() / f"{CONTEXT_CLIP}.bvh")
    names = sample.names

    def line_of(file):
        hit = [x for x in lines if f"{out / file}" in x]
        assert len(hit) == 1, (file, lines)
        return hit[0]

    def read(file):  # re-readable, in the sample's hierarchy, context + generated frames
        b = read_bvh(out / file)
        assert b.names == names and b.num_frames == CONTEXT_FRAMES + FRAMES
        return b.to_motion(root="Hips")

    assert "verdicts by the bundled style judge" in lines[0]
    real = [x for x in lines if x.strip().startswith("real")]
    assert len(real) == 1 and VERDICT.search(real[0]).group(1) in classes
    for style in STYLES:  # every style's transition judged, with the asked style's share where it is not the verdict
        line = line_of(f"transition_{style}.bvh")
        got, share = VERDICT.search(line).groups()
        assert got in classes and 0 <= int(share) <= 100
        if style in classes and got != style:
            assert f"({style} " in line
        read(f"transition_{style}.bvh")
    # the style switch: the elderly target pose and clip, against the same target with the context's own clip
    for file in (f"switch_{SWITCH_STYLE}.bvh", f"switch_{SWITCH_STYLE}_own_clip.bvh"):
        assert VERDICT.search(line_of(file)).group(1) in classes
        read(file)
    assert any(x.startswith("style switch:") for x in lines)
    # the moved targets: the printed miss is the written file's last root against the moved target
    pos = sample.to_motion(root="Hips").positions()  # 30 fps, the model's rate
    target, context = pos[TARGET_FRAME, 0], pos[CONTEXT_FRAME, 0]
    for d in DISTANCES:
        file = f"moved_d{d:g}.bvh"
        line = line_of(file)
        assert ("moved target" in line) == (d != 1.0)
        printed = float(re.search(r"last root\s+([\d.]+) cm", line).group(1))
        goal = target + (d - 1.0) * (target - context) * [1.0, 0.0, 1.0]
        assert abs(np.linalg.norm(read(file).positions()[-1, 0] - goal) - printed) < 0.1
    assert any(x.startswith("moved target:") for x in lines)
    # the turned target: its root turned TURN degrees about the last context root's, as far from it
    file = f"turned_{TURN:g}.bvh"
    printed = float(re.search(r"last root\s+([\d.]+) cm from the turned target", line_of(file)).group(1))
    a = np.deg2rad(TURN)
    off = (target - context) * [1.0, 0.0, 1.0]
    goal = context * [1.0, 0.0, 1.0] + [np.cos(a) * off[0] + np.sin(a) * off[2], target[1],
                                         -np.sin(a) * off[0] + np.cos(a) * off[2]]
    assert abs(np.linalg.norm(read(file).positions()[-1, 0] - goal) - printed) < 0.1


def test_demo_judges_styles_and_writes_switch_and_moved_targets(tmp_path, capsys):
    out, lines = _demo(tmp_path, capsys, preview=False)
    _check_files_and_lines(out, lines)
    assert not list(out.glob("*.gif"))


@pytest.mark.slow
def test_demo_with_previews(tmp_path, capsys):
    from PIL import Image

    out, lines = _demo(tmp_path, capsys, preview=True)
    _check_files_and_lines(out, lines)
    gifs = [f"transition_{s}.gif" for s in STYLES] + ["styles_side_by_side.gif", f"switch_{SWITCH_STYLE}.gif",
                                                      "moved_target.gif"]
    for name in gifs:
        with Image.open(out / name) as im:
            assert im.n_frames == CONTEXT_FRAMES + FRAMES
    small = compact_gif(out / "styles_side_by_side.gif", tmp_path / "small.gif")
    with Image.open(small) as im:
        assert im.n_frames == (CONTEXT_FRAMES + FRAMES + 1) // 2
    assert small.stat().st_size < 0.5 * (out / "styles_side_by_side.gif").stat().st_size


def test_render_marks_a_target_and_compacts(tmp_path):
    """Panels with a floor mark (the demo's targets) render; the compact copy keeps every other frame."""
    from PIL import Image

    from rsmt.viz.render import render_motions

    walk = read_bvh(samples_dir() / f"{CONTEXT_CLIP}.bvh").to_motion(root="Hips").slice(0, 12)
    target = walk.positions()[-1, 0]
    path = render_motions([walk, walk], tmp_path / "m.gif", titles=["a: judged x 50%", "b"], marks=[target, None],
                          progress=False)
    small = compact_gif(path, tmp_path / "s.gif")
    with Image.open(path) as a, Image.open(small) as b:
        assert a.n_frames == 12 and b.n_frames == 6  # every other frame
        assert b.info["duration"] == 2 * a.info["duration"]
    with pytest.raises(RsmtError, match="marks"):
        render_motions([walk], tmp_path / "x.gif", marks=[target, target], progress=False)
