"""`rsmt render`: GIFs of the committed clips through the CLI, output errors, and the library functions under it."""

import builtins
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from rsmt.cli import main
from rsmt.data.registry import skeletons
from rsmt.motion import read_bvh
from rsmt.motion.spec import guess_spec
from rsmt.viz import render

DATA = Path(__file__).parent / "data"
RUN = DATA / "bandai" / "dataset-2_run_normal_001.bvh"
ANGRY = DATA / "100style" / "Angry_FW.bvh"
TURN = DATA / "bandai" / "dataset-2_walk-turn-left_normal_001.bvh"


def _gif(path: Path) -> tuple[tuple[int, int], int]:
    with Image.open(path) as im:
        assert im.format == "GIF"
        return im.size, im.n_frames


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_render_bandai_gif(tmp_path, capsys):
    out = tmp_path / "run.gif"
    assert main(["render", str(RUN), "--out", str(out), "--frames", "0:12"]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    size, n = _gif(out)
    assert n == 12  # 30 fps clip: every frame
    assert size[0] > 100 and size[1] > 100
    assert _leftovers(tmp_path) == ["run.gif"]


def test_render_100style_gif_is_subsampled_to_30fps(tmp_path):
    out = tmp_path / "angry.gif"
    assert main(["render", str(ANGRY), "--out", str(out), "--frames", "0:40"]) == 0
    _, n = _gif(out)
    assert n == 20  # 40 frames at 60 fps shown at 30 fps


def test_render_mirror_beside(tmp_path):
    single, double = tmp_path / "one.gif", tmp_path / "two.gif"
    assert main(["render", str(TURN), "--out", str(single), "--frames", "0:3"]) == 0
    assert main(["render", str(TURN), "--out", str(double), "--frames", "0:3", "--mirror-beside"]) == 0
    (w1, h1), n1 = _gif(single)
    (w2, h2), n2 = _gif(double)
    assert n1 == n2 == 3 and h1 == h2 and w2 == 2 * w1


@pytest.mark.parametrize("name", ["clip.avi", "clip", "clip.GIFF"])
def test_render_bad_extension(tmp_path, capsys, name):
    out = tmp_path / name
    assert main(["render", str(RUN), "--out", str(out), "--frames", "0:3"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("rsmt: error:") and ".gif" in err and err.count("\n") == 1
    assert _leftovers(tmp_path) == []


def test_render_missing_output_folder(tmp_path, capsys):
    out = tmp_path / "no" / "such" / "clip.gif"
    assert main(["render", str(RUN), "--out", str(out), "--frames", "0:3"]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert _leftovers(tmp_path) == []


def test_render_bad_frames_and_missing_clip(tmp_path, capsys):
    out = tmp_path / "clip.gif"
    assert main(["render", str(RUN), "--out", str(out), "--frames", "50:10"]) == 2
    assert main(["render", str(tmp_path / "nope.bvh"), "--out", str(out)]) == 2
    assert main(["render", str(RUN), "--out", str(out), "--dataset", "100style"]) == 2
    assert _leftovers(tmp_path) == []


def test_render_mp4_without_ffmpeg(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(render.shutil, "which", lambda name: None)
    real_import = builtins.__import__

    def no_imageio_ffmpeg(name, *args, **kwargs):
        if name == "imageio_ffmpeg":
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_imageio_ffmpeg)
    out = tmp_path / "clip.mp4"
    assert main(["render", str(RUN), "--out", str(out), "--frames", "0:3"]) == 2
    err = capsys.readouterr().err
    assert "ffmpeg" in err and ".gif" in err and err.count("\n") == 1
    assert _leftovers(tmp_path) == []


def test_failed_render_leaves_no_file(tmp_path, monkeypatch):
    def boom(self, k):
        raise RuntimeError("drawing failed")

    monkeypatch.setattr(render._Scene, "show", boom)
    motion, spec = render.load_clip(RUN)
    with pytest.raises(RuntimeError):
        render.render_motions([motion.slice(0, 3)], tmp_path / "x.gif")
    assert _leftovers(tmp_path) == []


def test_guess_spec():
    assert guess_spec(read_bvh(RUN), skeletons()).name == "bandai"
    assert guess_spec(read_bvh(ANGRY), skeletons()).name == "100style"
    motion, spec = render.load_clip(RUN)
    assert motion.skeleton.names[0] == "Hips" and motion.skeleton.num_joints == 21  # joint_Root dropped
    assert spec.spec.name == "bandai"


def test_joint_sides_and_generic_spec():
    motion, spec = render.load_clip(ANGRY)
    names = motion.skeleton.names
    sides = render.joint_sides(names, spec)
    assert sides[names.index("LeftWrist")] == -1 and sides[names.index("RightWrist")] == 1
    assert sides[names.index("Head")] == 0
    generic = render.generic_spec(["pelvis", "spine", "l_leg", "r_leg"])
    assert generic.root == "pelvis" and generic.pairs == [("l_leg", "r_leg")]
    assert render.generic_spec(["a", "b"]) is None


def test_render_motions_side_by_side_with_different_lengths(tmp_path):
    walk, spec = render.load_clip(TURN)
    run, _ = render.load_clip(RUN)
    out = render.render_motions([walk.slice(0, 4), run.slice(0, 6)], tmp_path / "cmp.gif", titles=["walk", "run"],
                                specs=[spec, None])
    (w, h), n = _gif(out)
    assert n == 6 and w > h  # the longer clip sets the length; the shorter holds its last pose
    with pytest.raises(Exception, match="titles"):
        render.render_motions([walk.slice(0, 2)], tmp_path / "bad.gif", titles=["a", "b"])


def test_mirrored_view_is_the_picture_flipped(tmp_path):
    """With the mirrored camera, the mirrored clip's still is the original's still flipped left-right."""
    motions, titles, specs, views = render.clip_panels(TURN, frames="40:41", mirror_beside=True)
    a = render.render_frame_png(motions[:1], tmp_path / "a.png", titles=[""], specs=specs[:1], views=views[:1])
    b = render.render_frame_png(motions[1:], tmp_path / "b.png", titles=[""], specs=specs[1:], views=views[1:])
    from scipy.ndimage import binary_dilation

    body = slice(0, int(0.9 * Image.open(a).size[1]))  # leave out the legend and frame counter along the bottom
    ink_a = np.asarray(Image.open(a).convert("L"))[body] < 200
    ink_b = binary_dilation(np.asarray(Image.open(b).convert("L"))[body, ::-1] < 200)
    # matplotlib projects the view box's centre a few pixels right of the panel's centre, so the flip shifts it
    overlap = max((ink_a & np.roll(ink_b, s, axis=1)).sum() for s in range(-15, 16)) / ink_a.sum()
    assert ink_a.sum() > 500 and overlap > 0.9


def test_generic_skeleton_renders(tmp_path):
    from test_info import _five_joint_bvh

    clip = tmp_path / "five.bvh"
    clip.write_text(_five_joint_bvh(12))
    out = tmp_path / "five.gif"
    assert main(["render", str(clip), "--out", str(out), "--mirror-beside"]) == 0
    assert _gif(out)[1] == 3  # frames 0, 4 and 8 of 12 at 120 fps, shown at 30 fps
