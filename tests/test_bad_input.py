"""Every user mistake ends with exit 2, a one-line message naming the problem, no traceback, no partial output."""

import numpy as np
import pytest

from rsmt.cli import main

from conftest import DATA

GOOD = DATA / "bandai" / "dataset-2_walk_normal_001.bvh"
STYLE = DATA / "bandai" / "dataset-2_walk_elderly_001.bvh"
OTHER = DATA / "100style" / "Angry_FW.bvh"


def bad_files(tmp):
    text = GOOD.read_text()
    head, _, motion = text.partition("MOTION")
    lines = motion.strip().splitlines()
    rows = lines[2:]
    cases = {
        "truncated-hierarchy": head[: len(head) // 2],
        "truncated-motion": text[: int(len(text) * 0.7)],
        "non-numeric": head + "MOTION\n" + "\n".join(lines[:2] + [rows[0].replace(rows[0].split()[3], "abc", 1)] + rows[1:]),
        "fewer-values": head + "MOTION\n" + "\n".join(lines[:2] + [" ".join(rows[0].split()[:-1])] + rows[1:]),
        "more-values": head + "MOTION\n" + "\n".join(lines[:2] + [rows[0] + " 1.0"] + rows[1:]),
        "no-motion": head,
        "zero-frames": head + "MOTION\nFrames: 0\nFrame Time: 0.0333333\n",
        "nan": head + "MOTION\n" + "\n".join(lines[:2] + [rows[0].replace(rows[0].split()[7], "nan", 1)] + rows[1:]),
        "inf": head + "MOTION\n" + "\n".join(lines[:2] + rows[:-1] + [rows[-1].replace(rows[-1].split()[8], "inf", 1)]),
        "empty": "",
    }
    paths = {}
    for name, content in cases.items():
        p = tmp / f"{name}.bvh"
        p.write_text(content)
        paths[name] = p
    binary = tmp / "binary.bvh"
    binary.write_bytes(bytes(range(256)) * 40)
    paths["binary"] = binary
    folder = tmp / "folder.bvh"
    folder.mkdir()
    paths["directory"] = folder
    paths["missing"] = tmp / "missing.bvh"
    return paths


def run(capsys, argv):
    rc = main([str(a) for a in argv])
    err = capsys.readouterr().err
    return rc, err


def assert_user_error(rc, err, *needles):
    assert rc == 2, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert "Traceback" not in err and lines[0].startswith("rsmt")
    for n in needles:
        assert n in lines[0], lines[0]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    return bad_files(tmp_path_factory.mktemp("bad"))


@pytest.mark.parametrize("case", ["truncated-hierarchy", "truncated-motion", "non-numeric", "fewer-values",
                                  "more-values", "no-motion", "zero-frames", "nan", "inf", "empty", "binary",
                                  "directory", "missing"])
def test_info_and_render_reject_bad_files(files, case, capsys, tmp_path):
    path = files[case]
    rc, err = run(capsys, ["info", path])
    assert_user_error(rc, err, path.name)
    out = tmp_path / "out.gif"
    rc, err = run(capsys, ["render", path, "--out", out])
    assert_user_error(rc, err, path.name)
    assert not out.exists() and not list(tmp_path.iterdir())


def test_render_bad_arguments(capsys, tmp_path):
    for argv, needle in [
        (["render", GOOD, "--out", tmp_path / "nofolder" / "x.gif"], "does not exist"),
        (["render", GOOD, "--out", tmp_path / "x.txt"], ".txt"),
        (["render", GOOD, "--out", tmp_path / "x.gif", "--frames", "500:600"], "500:600"),
        (["render", GOOD, "--out", tmp_path / "x.gif", "--frames", "a:b"], "a:b"),
    ]:
        rc, err = run(capsys, argv)
        assert_user_error(rc, err, needle)
    assert not list(tmp_path.iterdir())


def test_prepare_bad_inputs(files, capsys, tmp_path):
    rc, err = run(capsys, ["prepare", "--dataset", "bandai", "--root", tmp_path / "none", "--out", tmp_path / "c"])
    assert_user_error(rc, err, "does not exist")
    rc, err = run(capsys, ["prepare", "--dataset", "nope", "--root", DATA / "bandai", "--out", tmp_path / "c"])
    assert_user_error(rc, err, "nope")
    rc, err = run(capsys, ["prepare", "--dataset", "100style", "--root", DATA / "bandai", "--out", tmp_path / "c"])
    assert_user_error(rc, err, "Frame_Cuts.csv")
    # a broken clip inside a dataset folder is named
    root = tmp_path / "ds"
    root.mkdir()
    (root / "dataset-2_walk_normal_001.bvh").write_text(GOOD.read_text())
    (root / "dataset-2_walk_normal_002.bvh").write_text(files["truncated-motion"].read_text())
    rc, err = run(capsys, ["prepare", "--dataset", "bandai", "--root", root, "--out", tmp_path / "c2"])
    assert_user_error(rc, err, "dataset-2_walk_normal_002.bvh")
    assert not (tmp_path / "c2" / "meta.json").exists()


def _snake(folder):
    """A two-joint chain, 100 frames: no humanoid."""
    path = folder / "snake.bvh"
    path.write_text("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
                    "Xrotation Yrotation\n JOINT b\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
                    "  End Site\n  {\n   OFFSET 0 10 0\n  }\n }\n}\nMOTION\nFrames: 100\nFrame Time: 0.033333\n"
                    + "0 0 0 0 0 0 0 0 0\n" * 100)
    return path


def test_transition_bad_inputs(engine, files, capsys, tmp_path):
    ck = engine.folder
    out = tmp_path / "o.bvh"
    base = ["transition", "--checkpoint", ck, "--style", STYLE, "--out", out]
    cases = [
        (["--context", f"{GOOD}:60", "--target", f"{GOOD}:90", "--frames", "0"], "--frames"),
        (["--context", f"{GOOD}:60", "--target", f"{GOOD}:90", "--frames", "100000"], "--frames"),
        (["--context", f"{GOOD}:60", "--target", f"{GOOD}:90", "--frames", "-5"], "--frames"),
        (["--context", f"{GOOD}:5000", "--target", f"{GOOD}:90", "--frames", "30"], "5000"),
        (["--context", f"{GOOD}:3", "--target", f"{GOOD}:90", "--frames", "30"], "context"),
        (["--context", f"{GOOD}:60", "--target", f"{GOOD}:-1", "--frames", "30"], "-1"),
        (["--context", f"{GOOD}", "--target", f"{GOOD}:90", "--frames", "30"], "CLIP.bvh:FRAME"),
        (["--context", f"{GOOD}:x", "--target", f"{GOOD}:90", "--frames", "30"], "integer"),
        # a clip of another humanoid skeleton (OTHER, 100STYLE) is retargeted (tests/test_foreign.py); a skeleton
        # that is not a humanoid is a one-line error naming what it could not place and the --map option
        (["--context", f"{_snake(tmp_path)}:60", "--target", f"{GOOD}:90", "--frames", "30"], "not a humanoid"),
        (["--context", f"{files['nan']}:60", "--target", f"{GOOD}:90", "--frames", "30"], "nan.bvh"),
        (["--context", f"{files['missing']}:60", "--target", f"{GOOD}:90", "--frames", "30"], "missing.bvh"),
    ]
    for extra, needle in cases:
        rc, err = run(capsys, base + extra)
        assert_user_error(rc, err, needle)
        assert not out.exists()
    short_style = tmp_path / "short.bvh"
    text = GOOD.read_text()
    head, _, motion = text.partition("MOTION")
    rows = motion.strip().splitlines()
    short_style.write_text(head + "MOTION\nFrames: 50\nFrame Time: 0.0333333\n" + "\n".join(rows[2:52]) + "\n")
    rc, err = run(capsys, ["transition", "--checkpoint", ck, "--style", short_style, "--out", out,
                           "--context", f"{GOOD}:60", "--target", f"{GOOD}:90", "--frames", "30"])
    assert_user_error(rc, err, "120")
    rc, err = run(capsys, ["transition", "--checkpoint", tmp_path, "--style", STYLE, "--out", out,
                           "--context", f"{GOOD}:60", "--target", f"{GOOD}:90", "--frames", "30"])
    assert_user_error(rc, err)
    rc, err = run(capsys, base[:-1] + [tmp_path / "missing" / "o.bvh", "--context", f"{GOOD}:60",
                                       "--target", f"{GOOD}:90", "--frames", "30"])
    assert_user_error(rc, err, "does not exist")
    assert not out.exists()


def test_transition_writes_a_valid_bvh(engine, capsys, tmp_path):
    out = tmp_path / "o.bvh"
    rc = main(["transition", "--checkpoint", str(engine.folder), "--style", str(STYLE), "--out", str(out),
               "--context", f"{GOOD}:60", "--target", f"{GOOD}:90", "--frames", "30"])
    assert rc == 0
    from rsmt.motion.bvh import read_bvh

    b = read_bvh(out)
    src = read_bvh(GOOD)
    assert b.names == src.names and b.channels == src.channels and b.num_frames == 40
    assert np.isfinite(b.motion).all()
