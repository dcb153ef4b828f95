"""`rsmt info`: joints, frame rate, frames and duration, on BVH files written here and on the committed clips."""

import json
from pathlib import Path

import pytest

from rsmt.cli import main

DATA = Path(__file__).parent / "data"


def _info(capsys, path) -> dict:
    assert main(["info", str(path), "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def _five_joint_bvh(frames: int, frame_time: str = "0.008333") -> str:
    """A skeleton unlike ours: 5 joints (root 6 channels, others 3 in Z Y X order), End Sites, metre-ish units."""
    rows = []
    for f in range(frames):
        root = [0.01 * f, 0.9, 0.0, 0.0, 0.5 * f, 0.0]
        rows.append(" ".join(f"{v:.4f}" for v in root + [1.0 * f, 0.0, 0.0] * 4))
    return "\n".join([
        "HIERARCHY",
        "ROOT pelvis",
        "{",
        "  OFFSET 0 0 0",
        "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation",
        "  JOINT spine",
        "  {",
        "    OFFSET 0 0.2 0",
        "    CHANNELS 3 Zrotation Yrotation Xrotation",
        "    JOINT head",
        "    {",
        "      OFFSET 0 0.3 0",
        "      CHANNELS 3 Zrotation Yrotation Xrotation",
        "      End Site",
        "      {",
        "        OFFSET 0 0.1 0",
        "      }",
        "    }",
        "  }",
        "  JOINT l_leg",
        "  {",
        "    OFFSET 0.1 -0.05 0",
        "    CHANNELS 3 Zrotation Yrotation Xrotation",
        "    End Site",
        "    {",
        "      OFFSET 0 -0.8 0",
        "    }",
        "  }",
        "  JOINT r_leg",
        "  {",
        "    OFFSET -0.1 -0.05 0",
        "    CHANNELS 3 Zrotation Yrotation Xrotation",
        "    End Site",
        "    {",
        "      OFFSET 0 -0.8 0",
        "    }",
        "  }",
        "}",
        "MOTION",
        f"Frames: {frames}",
        f"Frame Time: {frame_time}",
        *rows,
    ]) + "\n"


def test_info_other_skeleton_120fps(tmp_path, capsys):
    clip = tmp_path / "five.bvh"
    clip.write_text(_five_joint_bvh(30))
    info = _info(capsys, clip)
    assert info["joints"] == 5
    assert info["joint_names"] == ["pelvis", "spine", "head", "l_leg", "r_leg"]
    assert info["fps"] == 120.0
    assert info["frames"] == 30
    assert info["duration_s"] == pytest.approx(30 / 120, abs=1e-6)
    assert info["channels"] == 6 + 4 * 3
    assert info["end_sites"] == 3
    assert info["skeleton"] == "generic"
    assert info["root_height_range"] == [0.9, 0.9]


def test_info_rate_that_is_not_an_integer(tmp_path, capsys):
    clip = tmp_path / "film.bvh"
    clip.write_text(_five_joint_bvh(48, frame_time=repr(1001 / 24000)))
    info = _info(capsys, clip)
    assert info["fps"] == pytest.approx(23.976, abs=1e-3)
    assert info["duration_s"] == pytest.approx(48 * 1001 / 24000, abs=1e-5)


def test_info_text_output(tmp_path, capsys):
    clip = tmp_path / "five.bvh"
    clip.write_text(_five_joint_bvh(12))
    assert main(["info", str(clip)]) == 0
    out = capsys.readouterr().out
    assert "5 joints, 120 fps, 12 frames (0.10 s)" in out
    assert "pelvis spine head l_leg r_leg" in out


def _declared_frames(path: Path) -> int:
    for line in path.read_text().splitlines():
        if line.startswith("Frames:"):
            return int(line.split(":")[1])
    raise AssertionError(f"{path} has no Frames line")


CLIPS = sorted((DATA / "bandai").glob("*.bvh")) + sorted((DATA / "bandai-ds1").glob("*.bvh")) \
    + sorted((DATA / "100style").glob("*.bvh"))


@pytest.mark.parametrize("clip", CLIPS, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_info_committed_clips(clip, capsys):
    info = _info(capsys, clip)
    frames = _declared_frames(clip)
    assert info["frames"] == frames
    if clip.parent.name.startswith("bandai"):
        assert (info["joints"], info["fps"], info["skeleton"]) == (22, 30.0, "bandai")  # joint_Root + 21
        assert info["root"] == "Hips"
        lo, hi = info["root_height_range"]
        assert 60 < lo <= hi < 110  # the hips' height in cm, not the static joint_Root's 0
    else:
        assert (info["joints"], info["fps"], info["skeleton"]) == (23, 60.0, "100style")
    assert info["duration_s"] == pytest.approx(frames / info["fps"], abs=1e-6)


def test_info_missing_file(tmp_path, capsys):
    assert main(["info", str(tmp_path / "nope.bvh")]) == 2
    assert "no such file" in capsys.readouterr().err
