"""BVH reading/writing: every committed clip, exact round trips, Motion round trips, re-rooting, malformed input."""

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rsmt.errors import BvhError
from rsmt.motion import quat
from rsmt.motion.bvh import BvhFile, format_bvh, motion_to_bvh, parse_bvh, read_bvh, snap_fps, write_bvh

DATA = Path(__file__).parent / "data"
CLIPS = sorted(DATA.glob("*/*.bvh"))
STYLE = DATA / "100style" / "Angry_FW.bvh"
BANDAI = DATA / "bandai" / "dataset-2_walk_normal_001.bvh"
BANDAI_DS1 = DATA / "bandai-ds1" / "dataset-1_walk_old_001.bvh"

SYNTHETIC = """HIERARCHY
ROOT root
{
\tOFFSET 1.0 2.0 3.0
\tCHANNELS 6 Zposition Xposition Yposition Zrotation Yrotation Xrotation
\tJOINT spine
\t{
\t\tOFFSET 0.0 10.0 0.5
\t\tCHANNELS 3 Xrotation Yrotation Zrotation
\t\tJOINT fixed
\t\t{
\t\t\tOFFSET 0.0 0.0 5.0
\t\t\tCHANNELS 0
\t\t\tJOINT head
\t\t\t{
\t\t\t\tOFFSET 3.0 0.0 0.0
\t\t\t\tCHANNELS 3 Zrotation Yrotation Xrotation
\t\t\t\tEnd Site
\t\t\t\t{
\t\t\t\t\tOFFSET 1.0 0.0 0.0
\t\t\t\t}
\t\t\t}
\t\t}
\t}
\tJOINT nochannels
\t{
\t\tOFFSET -4.0 0.0 0.0
\t\tEnd Site
\t\t{
\t\t\tOFFSET 0.0 -1.0 0.0
\t\t}
\t}
\tJOINT leg
\t{
\t\tOFFSET 0.0 -3.0 0.0
\t\tCHANNELS 6 Xrotation Yrotation Zrotation Xposition Yposition Zposition
\t\tEnd Site
\t\t{
\t\t\tOFFSET 0.0 -7.5 0.25
\t\t}
\t}
}
MOTION
Frames: {frames}
Frame Time: 0.0083333
{motion}
"""
SYNTH_CHANNELS = 6 + 3 + 0 + 3 + 0 + 6


def synthetic_text(frames=7, seed=0):
    rng = np.random.default_rng(seed)
    rows = []
    for _ in range(frames):
        root = [*rng.uniform(-100, 100, 3), *rng.uniform(-179, 179, 3)]
        spine = rng.uniform(-179, 179, 3)
        head = rng.uniform(-179, 179, 3)
        leg = [*rng.uniform(-179, 179, 3), 0.0, -3.0, 0.0]  # position channels repeat the offset, as Bandai's do
        rows.append(" ".join(f"{v:.6f}" for v in [*root, *spine, *head, *leg]))
    return SYNTHETIC.replace("{frames}", str(frames)).replace("{motion}", "\n".join(rows))


@pytest.fixture(scope="module")
def synthetic():
    return parse_bvh(synthetic_text(), "synthetic.bvh")


def assert_same_file(a: BvhFile, b: BvhFile, atol=1e-6):
    assert a.names == b.names
    np.testing.assert_array_equal(a.parents, b.parents)
    np.testing.assert_allclose(a.offsets, b.offsets, atol=atol)
    assert a.channels == b.channels
    assert sorted(a.end_sites) == sorted(b.end_sites)
    for j in a.end_sites:
        np.testing.assert_allclose(a.end_sites[j], b.end_sites[j], atol=atol)
    assert a.frame_time == pytest.approx(b.frame_time, rel=1e-9)
    assert a.fps == b.fps
    assert a.motion.shape == b.motion.shape
    np.testing.assert_allclose(a.motion, b.motion, atol=atol)


# --- reading -------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("path", CLIPS, ids=lambda p: p.name)
def test_read_every_committed_clip(path):
    b = read_bvh(path)
    assert b.path == str(path)
    J = len(b.names)
    assert b.parents[0] == -1 and (b.parents[1:] >= 0).all() and (b.parents[1:] < np.arange(1, J)).all()
    assert b.offsets.shape == (J, 3)
    assert b.motion.shape == (b.num_frames, sum(len(c) for c in b.channels))
    assert b.num_frames > 0 and np.isfinite(b.motion).all()
    text = path.read_text()
    assert f"Frames: {b.num_frames}" in text
    source = path.parent.name
    zyx = ["Zrotation", "Yrotation", "Xrotation"]
    if source == "100style":
        assert b.names[0] == "Hips" and J == 23 and b.fps == 60.0 and b.num_frames == 480
        assert b.channels[0] == ["Xposition", "Yposition", "Zposition", "Yrotation", "Xrotation", "Zrotation"]
        assert all(c == ["Yrotation", "Xrotation", "Zrotation"] for c in b.channels[1:])
        root, joints = "Hips", 23
    elif source in ("cmu", "mixamo"):  # CMU's 31 joints at 120 fps; Mixamo's 55 (prefixed, fingers) at 30 fps
        prefix = "mixamorig:" if source == "mixamo" else ""
        assert b.names[:2] == [prefix + "Hips", {"cmu": "LHipJoint", "mixamo": prefix + "Spine"}[source]]
        assert (J, b.fps, len(b.end_sites)) == {"cmu": (31, 120.0, 7), "mixamo": (55, 30.0, 15)}[source]
        assert b.channels[0] == ["Xposition", "Yposition", "Zposition", *zyx]
        assert all(c == zyx for c in b.channels[1:])
        root, joints = prefix + "Hips", J
    else:
        assert b.names[:2] == ["joint_Root", "Hips"] and J == 22 and b.fps == 30.0
        assert all(c == ["Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"] for c in b.channels)
        assert len(b.end_sites) == 5
        root, joints = "Hips", 21
    m = b.to_motion(root=root)
    assert m.rotations.shape == (b.num_frames, joints, 4)
    np.testing.assert_allclose(np.linalg.norm(m.rotations, axis=-1), 1.0, atol=1e-12)


def test_first_values_match_the_text():
    b = read_bvh(STYLE)
    first = STYLE.read_text().split("Frame Time: 0.016667\n", 1)[1].splitlines()[0].split()
    np.testing.assert_array_equal(b.motion[0], np.array(first, dtype=np.float64))
    assert b.offsets[b.names.index("Chest")] == pytest.approx([0.0, 12.953391, -0.028419])
    assert b.end_sites[b.names.index("Head")] == pytest.approx([0.0, 17.121337, 0.039303])


def test_to_motion_euler_convention_matches_scipy():
    """Channel order ``Y X Z`` means R = Ry Rx Rz (scipy's intrinsic 'YXZ'), and the root translation is read."""
    b = read_bvh(STYLE)
    m = b.to_motion()
    start = b.column_offsets()
    for j in range(len(b.names)):
        s = start[j] + (3 if j == 0 else 0)
        ref = Rotation.from_euler("YXZ", b.motion[:, s:s + 3], degrees=True).as_matrix()
        np.testing.assert_allclose(quat.to_matrix(m.rotations[:, j]), ref, atol=1e-12)
    np.testing.assert_allclose(m.root_positions, b.motion[:, :3])
    bb = read_bvh(BANDAI).to_motion(root=None)
    ref = Rotation.from_euler("ZXY", read_bvh(BANDAI).motion[:, 9:12], degrees=True).as_matrix()
    np.testing.assert_allclose(quat.to_matrix(bb.rotations[:, 1]), ref, atol=1e-12)


def test_synthetic_channels_and_partial_rotations(synthetic):
    b = synthetic
    assert b.names == ["root", "spine", "fixed", "head", "nochannels", "leg"]
    np.testing.assert_array_equal(b.parents, [-1, 0, 1, 2, 0, 0])
    assert b.channels[2] == [] and b.channels[4] == []
    assert sorted(b.end_sites) == [3, 4, 5]
    assert b.motion.shape == (7, SYNTH_CHANNELS)
    assert b.fps == 120.0
    m = b.to_motion()
    # root: positions Z X Y in the file, rotations Z Y X
    np.testing.assert_allclose(m.root_positions, b.motion[:, [1, 2, 0]])
    ref = Rotation.from_euler("ZYX", b.motion[:, 3:6], degrees=True).as_matrix()
    np.testing.assert_allclose(quat.to_matrix(m.rotations[:, 0]), ref, atol=1e-12)
    ref = Rotation.from_euler("XYZ", b.motion[:, 6:9], degrees=True).as_matrix()
    np.testing.assert_allclose(quat.to_matrix(m.rotations[:, 1]), ref, atol=1e-12)
    np.testing.assert_allclose(m.rotations[:, [2, 4]], quat.identity((7, 2)))
    ref = Rotation.from_euler("XYZ", b.motion[:, 12:15], degrees=True).as_matrix()  # rotations listed before positions
    np.testing.assert_allclose(quat.to_matrix(m.rotations[:, 5]), ref, atol=1e-12)


def test_fewer_than_three_rotation_channels():
    text = ("HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 4 Xposition Yposition Zposition Zrotation\n"
            "JOINT a\n{\nOFFSET 0 1 0\nCHANNELS 2 Xrotation Yrotation\n}\n}\n"
            "MOTION\nFrames: 2\nFrame Time: 0.04\n1 2 3 90 30 40\n0 0 0 -45 0 10\n")
    b = parse_bvh(text)
    assert b.fps == 25.0
    m = b.to_motion()
    np.testing.assert_allclose(quat.to_matrix(m.rotations[:, 0]),
                               Rotation.from_euler("Z", [[90], [-45]], degrees=True).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(quat.to_matrix(m.rotations[:, 1]),
                               Rotation.from_euler("XY", [[30, 40], [0, 10]], degrees=True).as_matrix(), atol=1e-12)


# --- exact file round trip -----------------------------------------------------------------------------------------

@pytest.mark.parametrize("path", CLIPS, ids=lambda p: p.name)
def test_write_then_read_is_identical(path, tmp_path):
    b = read_bvh(path)
    out = tmp_path / "out.bvh"
    write_bvh(out, b)
    assert_same_file(read_bvh(out), b)
    assert_same_file(parse_bvh(format_bvh(b)), b)
    assert not [p for p in tmp_path.iterdir() if p.name != "out.bvh"]  # no temporary file left behind


def test_synthetic_write_then_read(synthetic, tmp_path):
    write_bvh(tmp_path / "s.bvh", synthetic)
    back = read_bvh(tmp_path / "s.bvh")
    assert_same_file(back, synthetic)
    assert back.fps == 120.0


def test_write_refuses_a_second_root(synthetic, tmp_path):
    bad = BvhFile(synthetic.names, np.array([-1, 0, 1, 2, -1, 0]), synthetic.offsets, synthetic.channels,
                  synthetic.end_sites, synthetic.frame_time, synthetic.motion)
    with pytest.raises(BvhError):
        write_bvh(tmp_path / "bad.bvh", bad)
    assert not list(tmp_path.iterdir())


# --- Motion round trip -----------------------------------------------------------------------------------------------

def _motion_round_trip(bvh, root, channels, tmp_path):
    m = bvh.to_motion(root=root)
    out = tmp_path / "rt.bvh"
    write_bvh(out, motion_to_bvh(m, channels=channels))
    back = read_bvh(out)
    assert back.channels == channels
    m2 = back.to_motion()
    assert m2.skeleton.names == m.skeleton.names
    np.testing.assert_array_equal(m2.skeleton.parents, m.skeleton.parents)
    np.testing.assert_allclose(m2.skeleton.offsets, m.skeleton.offsets, atol=1e-6)
    assert m2.fps == m.fps
    err = np.rad2deg(quat.angle_between(m2.rotations, m.rotations))
    assert err.max() < 1e-4, err.max()
    np.testing.assert_allclose(m2.root_positions, m.root_positions, atol=1e-5)
    np.testing.assert_allclose(m2.positions(), m.positions(), atol=1e-4)
    return m, m2


def test_motion_round_trip_100style(tmp_path):
    b = read_bvh(STYLE)
    _motion_round_trip(b, None, b.channels, tmp_path)


@pytest.mark.parametrize("path", [BANDAI, BANDAI_DS1], ids=lambda p: p.name)
def test_motion_round_trip_bandai(path, tmp_path):
    b = read_bvh(path)
    m, _ = _motion_round_trip(b, None, b.channels, tmp_path)  # root=None keeps joint_Root: layouts match
    assert m.skeleton.names[0] == "joint_Root" and m.skeleton.num_joints == 22


def test_motion_round_trip_bandai_rerooted(tmp_path):
    """Re-rooted at Hips the clip (with its travel) survives motion_to_bvh with Bandai's 6-channel layout."""
    b = read_bvh(BANDAI)
    m, m2 = _motion_round_trip(b, "Hips", b.channels[1:], tmp_path)
    assert m2.skeleton.names[0] == "Hips"
    assert np.ptp(m2.root_positions[:, 2]) > 100  # the walk travels


def test_motion_round_trip_synthetic(synthetic, tmp_path):
    _motion_round_trip(synthetic, None, synthetic.channels, tmp_path)


def test_motion_round_trip_other_layouts(tmp_path):
    b = read_bvh(STYLE)
    m = b.to_motion()
    for order in ("XYZ", "ZYX", "ZXY"):
        rot = [f"{a}rotation" for a in order]
        chans = [["Xposition", "Yposition", "Zposition", *rot]] + [list(rot) for _ in range(len(b.names) - 1)]
        back = read_bvh(_write(tmp_path / f"{order}.bvh", motion_to_bvh(m, channels=chans))).to_motion()
        assert np.rad2deg(quat.angle_between(back.rotations, m.rotations)).max() < 1e-4
        np.testing.assert_allclose(back.root_positions, m.root_positions, atol=1e-5)
    # the default layout: root 6 channels Z X Y, others 3
    d = motion_to_bvh(m)
    assert d.channels[0] == ["Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"]
    assert all(c == ["Zrotation", "Xrotation", "Yrotation"] for c in d.channels[1:])
    back = read_bvh(_write(tmp_path / "default.bvh", d)).to_motion()
    assert np.rad2deg(quat.angle_between(back.rotations, m.rotations)).max() < 1e-4
    with pytest.raises(BvhError):
        motion_to_bvh(m, channels=chans[:-1])
    with pytest.raises(BvhError):
        motion_to_bvh(m, channels=[["Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation"]] + chans[1:])


def _write(path, bvh):
    write_bvh(path, bvh)
    return path


# --- frame time ------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("frame_time, fps", [(0.016667, 60.0), (0.0166667, 60.0), (0.0333333, 30.0), (0.033333, 30.0),
                                             (0.0083333, 120.0), (0.04, 25.0), (1 / 23.976, 23.976),
                                             (1 / 29.97, 29.97)])
def test_fps_snap(frame_time, fps):
    assert snap_fps(1.0 / frame_time) == pytest.approx(fps, rel=1e-9)
    text = ("HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\n"
            f"Frame Time: {frame_time:.10g}\n5\n")
    assert parse_bvh(text).fps == pytest.approx(fps, rel=1e-9)


def test_fps_of_written_motion(tmp_path):
    m = read_bvh(STYLE).to_motion()
    for fps in (60.0, 30.0, 23.976, 120.0):
        m.fps = fps
        back = read_bvh(_write(tmp_path / "f.bvh", motion_to_bvh(m)))
        assert back.fps == pytest.approx(fps, rel=1e-9)
        assert back.to_motion().fps == pytest.approx(fps, rel=1e-9)


# --- re-rooting -------------------------------------------------------------------------------------------------------

def _reference_fk(b: BvhFile, honour_positions):
    """Plain BVH forward kinematics with scipy matrices over the whole file; a joint's translation is its position
    channels for joints in ``honour_positions`` (all of them if None), its OFFSET otherwise."""
    F, J = b.num_frames, len(b.names)
    start = b.column_offsets()
    rot, pos = [None] * J, [None] * J
    for j in range(J):
        chans = b.channels[j]
        t = np.broadcast_to(b.offsets[j], (F, 3)).copy()
        if honour_positions is None or j in honour_positions:
            for i, c in enumerate(chans):
                if c.endswith("position"):
                    t[:, "XYZ".index(c[0])] = b.motion[:, start[j] + i]
        rc = [(i, c[0]) for i, c in enumerate(chans) if c.endswith("rotation")]
        local = Rotation.from_euler("".join(a for _, a in rc), b.motion[:, [start[j] + i for i, _ in rc]],
                                    degrees=True).as_matrix()
        p = b.parents[j]
        if p < 0:
            rot[j], pos[j] = local, t
        else:
            rot[j] = rot[p] @ local
            pos[j] = pos[p] + np.einsum("fij,fj->fi", rot[p], t)
    return np.stack(rot, 1), np.stack(pos, 1)


@pytest.mark.parametrize("path", [BANDAI, BANDAI_DS1], ids=lambda p: p.name)
def test_reroot_bandai_at_hips(path):
    b = read_bvh(path)
    m = b.to_motion(root="Hips")
    assert m.skeleton.num_joints == 21 and m.skeleton.names == b.names[1:]
    np.testing.assert_array_equal(m.skeleton.parents, np.maximum(b.parents[1:] - 1, -1))
    g_rot, g_pos = m.fk()
    # the static joint_Root and Hips' own translation are folded into the new root
    ref_rot, ref_pos = _reference_fk(b, honour_positions={0, 1})
    np.testing.assert_allclose(g_pos, ref_pos[:, 1:], atol=1e-6)
    np.testing.assert_allclose(quat.to_matrix(g_rot), ref_rot[:, 1:], atol=1e-9)
    # Bandai repeats every other joint's OFFSET in its position channels: honouring all of them changes little
    _, full_pos = _reference_fk(b, honour_positions=None)
    np.testing.assert_allclose(g_pos, full_pos[:, 1:], atol=1e-3)
    # the re-rooted clip travels (Hips' translation channels), the joint_Root-rooted one is static
    assert np.ptp(m.root_positions[:, 2]) > 50
    np.testing.assert_allclose(m.root_positions, ref_pos[:, 1], atol=1e-9)


def test_reroot_keeps_fk_of_kept_joints():
    b = read_bvh(STYLE)
    full = b.to_motion()
    _, ref_pos = _reference_fk(b, honour_positions={0})
    np.testing.assert_allclose(full.positions(), ref_pos, atol=1e-6)
    for root in ("Chest", "LeftHip", "Neck"):
        sub = b.to_motion(root=root)
        r = b.names.index(root)
        keep = [j for j in range(len(b.names)) if j == r or b._is_below(j, r)]
        assert sub.skeleton.names == [b.names[j] for j in keep]
        g_rot, g_pos = sub.fk()
        f_rot, f_pos = full.fk()
        np.testing.assert_allclose(g_pos, f_pos[:, keep], atol=1e-6)
        assert quat.angle_between(g_rot, f_rot[:, keep]).max() < 1e-6
    with pytest.raises(BvhError, match="no joint named"):
        b.to_motion(root="Tail")


# --- malformed input -------------------------------------------------------------------------------------------------

def _lines():
    text = STYLE.read_text()
    lines = text.splitlines()
    return text, lines, lines.index("MOTION")


def _replace_value(line, k, new):
    vals = line.split()
    vals[k] = new
    return " ".join(vals)


def _malformed():
    text, lines, mi = _lines()
    first = mi + 3
    j = lambda ls: "\n".join(ls) + "\n"  # noqa: E731
    return {
        "truncated in hierarchy": (text[:text.index("JOINT LeftElbow") + 9], "MOTION"),
        "truncated in hierarchy, with MOTION": (text[:text.index("JOINT LeftElbow") + 9] + "\nMOTION\nFrames: 1\n",
                                                r"truncated|unclosed|middle"),
        "truncated in motion": (text[:len(text) - 1000], r"values|truncated"),
        "truncated at a line end": (j(lines[:-10]), r"480 frames but holds 470"),
        "truncated after MOTION": (j(lines[:mi + 1]), "Frames"),
        "truncated after Frames": (j(lines[:mi + 2]), "Frame Time"),
        "non-numeric value": (j(lines[:first + 2] + [_replace_value(lines[first + 2], 5, "1.2.3")] + lines[first + 3:]),
                              "non-numeric"),
        "non-numeric word": (j(lines[:first] + [_replace_value(lines[first], 0, "abc")] + lines[first + 1:]),
                             "non-numeric"),
        "fewer values": (j(lines[:first + 4] + [" ".join(lines[first + 4].split()[:-1])] + lines[first + 5:]),
                         r"line 5 has 71 values.*72 channels"),
        "more values": (j(lines[:first + 4] + [lines[first + 4] + " 0.5"] + lines[first + 5:]),
                        r"line 5 has 73 values.*72 channels"),
        "missing MOTION": (j(lines[:mi]), "MOTION"),
        "zero frames": (j(lines[:mi] + ["MOTION", "Frames: 0", lines[mi + 2]]), "0 frames"),
        "negative frames": (j(lines[:mi] + ["MOTION", "Frames: -3", lines[mi + 2]] + lines[first:]), "frames"),
        "bad frame count": (j(lines[:mi] + ["MOTION", "Frames: many", lines[mi + 2]] + lines[first:]), "frame count"),
        "bad frame time": (j(lines[:mi + 2] + ["Frame Time: fast"] + lines[first:]), "frame time"),
        "zero frame time": (j(lines[:mi + 2] + ["Frame Time: 0"] + lines[first:]), "frame time"),
        "nan value": (j(lines[:first + 1] + [_replace_value(lines[first + 1], 7, "nan")] + lines[first + 2:]),
                      r"line 2 holds NaN"),
        "inf value": (j(lines[:first + 1] + [_replace_value(lines[first + 1], 7, "-inf")] + lines[first + 2:]),
                      r"line 2 holds NaN or infinite"),
        "overflowing value": (j(lines[:first] + [_replace_value(lines[first], 3, "1e999")] + lines[first + 1:]),
                              r"NaN or infinite"),
        "nan offset": (text.replace("OFFSET 0.000000 12.953391 -0.028419", "OFFSET 0.000000 nan -0.028419"),
                       "non-finite OFFSET"),
        "frame count larger than lines": (j(lines[:mi] + ["MOTION", "Frames: 481"] + lines[mi + 2:]),
                                          r"481 frames but holds 480"),
        "frame count much larger": (j(lines[:mi] + ["MOTION", "Frames: 999999999999"] + lines[mi + 2:]),
                                    r"frames but holds 480"),
        "frame count smaller than lines": (j(lines[:mi] + ["MOTION", "Frames: 479"] + lines[mi + 2:]),
                                           r"479 frames but holds 480"),
        "empty": ("", "HIERARCHY"),
        "not a bvh": ("hello world\n", "HIERARCHY"),
        "no root": ("HIERARCHY\nMOTION\nFrames: 1\nFrame Time: 0.1\n\n", "ROOT"),
        "unknown channel": (text.replace("Yrotation Xrotation Zrotation", "Yrotation Xrotation Wrotation", 1),
                            "unknown channel 'Wrotation'"),
        "repeated channel": (text.replace("Yrotation Xrotation Zrotation", "Yrotation Xrotation Xrotation", 1),
                             "repeated channel"),
        "too many channels": (text.replace("CHANNELS 3 Yrotation", "CHANNELS 7 Yrotation", 1), "7 channels"),
        "bad channel count": (text.replace("CHANNELS 3 Yrotation", "CHANNELS three Yrotation", 1), "channel count"),
        "duplicate joint": (text.replace("JOINT Chest2", "JOINT Chest", 1), "duplicate joint name 'Chest'"),
        "two roots": (text.replace("JOINT Chest2", "ROOT Chest2", 1), "ROOT"),
        "unbalanced brace": (text.replace("MOTION", "}\nMOTION", 1), r"unbalanced"),
        "unclosed brace": (text.replace("}\nMOTION", "MOTION", 1), "unclosed"),
        "missing offset": (text.replace("OFFSET 0.000000 12.953391 -0.028419", "", 1), "no OFFSET"),
        "stray token": (text.replace("JOINT Chest2", "BONE Chest2", 1), "unexpected token 'BONE'"),
        "End without Site": (text.replace("End Site", "End Point", 1), "End Site"),
        "joint in End Site": (text.replace("End Site\n\t\t\t\t\t\t\t{", "End Site\n\t\t\t\t\t\t\t{\nJOINT x\n{\nOFFSET 0 0 0\n}",
                                           1), "End Site"),
    }


MALFORMED = _malformed()


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_raises_bvh_error_naming_the_file(case, tmp_path):
    text, pattern = MALFORMED[case]
    p = tmp_path / "broken clip.bvh"
    p.write_text(text)
    with pytest.raises(BvhError, match=pattern) as err:
        read_bvh(p)
    assert str(p) in str(err.value)
    with pytest.raises(BvhError, match=pattern) as err:
        parse_bvh(text, "named.bvh")
    assert str(err.value).startswith("named.bvh: ")


def test_binary_file(tmp_path):
    p = tmp_path / "clip.bvh"
    p.write_bytes(b"HIERARCHY\nROOT \x00\x01\x02\xff" + bytes(range(256)) * 10)
    with pytest.raises(BvhError, match="binary") as err:
        read_bvh(p)
    assert str(p) in str(err.value)
    p.write_bytes(np.random.default_rng(0).integers(0, 256, 4096, dtype=np.uint8).tobytes())
    with pytest.raises(BvhError, match=str(p)):
        read_bvh(p)


def test_latin1_file_is_read(tmp_path):
    b = read_bvh(STYLE)
    raw = format_bvh(b).replace("Chest2", "Ch\u00e9st2").encode("latin-1")  # not valid UTF-8
    p = tmp_path / "latin.bvh"
    p.write_bytes(raw)
    back = read_bvh(p)
    assert back.names[2] == "Ch\u00e9st2"
    np.testing.assert_allclose(back.motion, b.motion, atol=1e-6)


def test_directory_and_missing_file(tmp_path):
    with pytest.raises(BvhError, match="directory") as err:
        read_bvh(tmp_path)
    assert str(tmp_path) in str(err.value)
    missing = tmp_path / "nope.bvh"
    with pytest.raises(BvhError, match="no such file") as err:
        read_bvh(missing)
    assert str(missing) in str(err.value)


def test_crlf_and_extra_whitespace_are_accepted():
    text, lines, mi = _lines()
    b = parse_bvh(text)
    crlf = parse_bvh(text.replace("\n", "\r\n"))
    np.testing.assert_array_equal(crlf.motion, b.motion)
    spaced = parse_bvh("\n\n" + text.replace("\n", "  \n").replace("MOTION", "MOTION\n") + "\n\n")
    np.testing.assert_array_equal(spaced.motion, b.motion)
    assert spaced.names == b.names
    assert math.isclose(spaced.frame_time, 0.016667)


def test_utf8_byte_order_mark_is_accepted(tmp_path):
    p = tmp_path / "bom.bvh"
    p.write_bytes(b"\xef\xbb\xbf" + STYLE.read_bytes())
    assert_same_file(read_bvh(p), read_bvh(STYLE))


def test_write_a_skeleton_that_is_parents_first_but_not_depth_first(tmp_path):
    """Joint 3 is a child of 1 but listed after 2: the file must list it under 1 *and* move its motion columns."""
    from rsmt.motion.motion import Motion
    from rsmt.motion.skeleton import Skeleton

    sk = Skeleton(["r", "a", "b", "a2"], [-1, 0, 0, 1], [[0, 0, 0], [0, 1, 0], [1, 0, 0], [0, 2, 0]], {3: np.ones(3)})
    rng = np.random.default_rng(0)
    m = Motion(sk, quat.normalize(rng.normal(size=(5, 4, 4))), rng.normal(size=(5, 3)), 30.0)
    back = read_bvh(_write(tmp_path / "bfs.bvh", motion_to_bvh(m))).to_motion()
    assert back.skeleton.names == ["r", "a", "a2", "b"]
    idx = back.skeleton.indices(sk.names)
    assert quat.angle_between(back.rotations[:, idx], m.rotations).max() < 1e-6
    np.testing.assert_allclose(back.positions()[:, idx], m.positions(), atol=1e-5)
    np.testing.assert_allclose(back.skeleton.end_sites[2], np.ones(3))


def test_unreadable_paths_raise_bvh_error(tmp_path):
    import os

    long_name = tmp_path / ("a" * 5000 + ".bvh")
    with pytest.raises(BvhError, match="cannot read|no such file"):
        read_bvh(long_name)
    not_dir = tmp_path / "file.bvh"
    not_dir.write_text("x")
    with pytest.raises(BvhError, match="no such file"):
        read_bvh(not_dir / "inner.bvh")
    if os.geteuid() != 0:  # root reads anything
        locked = tmp_path / "locked.bvh"
        locked.write_text(STYLE.read_text())
        locked.chmod(0)
        with pytest.raises(BvhError, match="cannot read") as err:
            read_bvh(locked)
        assert str(locked) in str(err.value)


def test_file_without_any_channels_round_trips(tmp_path):
    """A static skeleton (every joint CHANNELS 0): its motion lines are empty, as format_bvh writes them."""
    text = ("HIERARCHY\nROOT r\n{\n\tOFFSET 0 0 0\n\tCHANNELS 0\n\tJOINT a\n\t{\n\t\tOFFSET 0 1 0\n\t\tEnd Site\n\t\t{\n"
            "\t\t\tOFFSET 0 1 0\n\t\t}\n\t}\n}\nMOTION\nFrames: 3\nFrame Time: 0.0333333\n\n\n\n")
    b = parse_bvh(text)
    assert b.motion.shape == (3, 0) and b.fps == 30.0
    assert_same_file(read_bvh(_write(tmp_path / "static.bvh", b)), b)
    m = b.to_motion()
    np.testing.assert_allclose(m.positions()[:, 1], np.broadcast_to([0, 1, 0], (3, 3)))
    with pytest.raises(BvhError, match="holds 1"):
        parse_bvh(text.replace("\n\n\n\n", "\n\n1\n\n"))
