"""Retargeting between humanoid skeletons (rsmt.motion.retarget, ``rsmt retarget``): measured on the committed clips
of four conventions (Bandai-Namco, 100STYLE, CMU, Mixamo) and a reduced skeleton built from one of them."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from rsmt.cli import main
from rsmt.motion.bvh import format_bvh, motion_to_bvh, parse_bvh, read_bvh
from rsmt.motion.contacts import planted
from rsmt.motion.humanoid import ROLES, RetargetError, find_roles, humanoid_of
from rsmt.motion.retarget import Retargeter, retarget_files
from rsmt.motion.skeleton import global_to_local

DATA = Path(__file__).parent / "data"
CLIPS = {
    "bandai": DATA / "bandai" / "dataset-2_walk_normal_001.bvh",
    "100style": DATA / "100style" / "Angry_FW.bvh",
    "cmu": DATA / "cmu" / "01_01.bvh",
    "mixamo": DATA / "mixamo" / "idle.bvh",
}
CM = {"bandai": 1.0, "100style": 1.0, "mixamo": 1.0, "cmu": 1 / 0.45 * 2.54}  # cm per file unit (CMU: 1/0.45 inch)
EXPECTED = {  # a few roles per convention (the rest is checked by the measured tests)
    "bandai": {"hips": "Hips", "left_hip": "UpperLeg_L", "left_clavicle": "Shoulder_L", "left_shoulder": "UpperArm_L",
               "right_wrist": "Hand_R", "left_toe": "Toes_L", "neck": "Neck"},
    "100style": {"left_hip": "LeftHip", "left_clavicle": "LeftCollar", "left_shoulder": "LeftShoulder",
                 "right_elbow": "RightElbow", "right_wrist": "RightWrist", "left_toe": "LeftToe"},
    "cmu": {"left_hip": "LeftUpLeg", "left_knee": "LeftLeg", "left_ankle": "LeftFoot", "left_toe": "LeftToeBase",
            "left_clavicle": "LeftShoulder", "left_shoulder": "LeftArm", "left_elbow": "LeftForeArm",
            "left_wrist": "LeftHand", "neck": "Neck", "head": "Head"},
    "mixamo": {"hips": "mixamorig:Hips", "left_shoulder": "mixamorig:LeftArm", "right_wrist": "mixamorig:RightHand",
               "head": "mixamorig:Head", "left_toe": "mixamorig:LeftToeBase"},
}
PAIRS = [(s, d) for s in CLIPS for d in CLIPS if s != d]


@pytest.fixture(scope="module")
def clips():
    return {k: read_bvh(p) for k, p in CLIPS.items()}


@pytest.fixture(scope="module")
def humanoids(clips):
    return {k: humanoid_of(b) for k, b in clips.items()}


def reduced(bvh):
    """The 100STYLE clip on a smaller skeleton: no toes, the four chest joints merged into one (world rotations kept
    where joints remain)."""
    m = bvh.to_motion()
    names = m.skeleton.names
    drop = {"LeftToe", "RightToe", "Chest2", "Chest3", "Chest4"}
    keep = [j for j, n in enumerate(names) if n not in drop]
    sub = m.skeleton.subset(keep)
    g_rot, g_pos = m.fk()
    local = global_to_local(g_rot[:, keep], sub)
    small = replace(m, skeleton=sub, rotations=local, root_positions=g_pos[:, 0])
    return parse_bvh(format_bvh(motion_to_bvh(small)), "reduced.bvh")


# --- roles ------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(CLIPS))
def test_roles_found_from_names_and_hierarchy(humanoids, name):
    roles, _ = humanoids[name]
    assert set(roles.joints) == set(ROLES)  # every convention has all roles, toes and clavicles included
    got = roles.names()
    assert {r: got[r] for r in EXPECTED[name]} == EXPECTED[name]


def test_roles_from_hierarchy_when_names_say_nothing(clips):
    """Joint names replaced by meaningless ones: the chains and the pose still place every role, left and right
    included (the pose's left side, not a name, decides)."""
    bvh = clips["100style"]
    renamed = replace(bvh, names=[f"j{k}" for k in range(len(bvh.names))])
    named, _ = humanoid_of(bvh)
    blind, _ = humanoid_of(renamed)
    want = {r: named.name(r) for r in ROLES if r != "neck"}
    got = {r: bvh.names[int(blind.name(r)[1:])] for r in want}
    assert got == want


def test_non_humanoid_is_one_line_error(tmp_path, capsys):
    chain = "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation " \
            "Yrotation\n JOINT b\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n" \
            "   OFFSET 0 10 0\n  }\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.033333\n" + "0 0 0 0 0 0 0 0 0\n" * 2
    (tmp_path / "snake.bvh").write_text(chain)
    code = main(["retarget", str(tmp_path / "snake.bvh"), "--to", str(CLIPS["bandai"]),
                 "--out", str(tmp_path / "o.bvh")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "not a humanoid" in err and "--map" in err
    assert not (tmp_path / "o.bvh").exists()


def test_missing_arms_names_the_joints_and_the_map(clips, tmp_path, capsys):
    """A skeleton without arms: the error names the roles it could not place; a map cannot invent joints, but one
    that names a wrong joint says so."""
    bvh = clips["bandai"]
    m = bvh.to_motion(root="Hips")
    keep = [j for j, n in enumerate(m.skeleton.names) if "Arm" not in n and "Hand" not in n and "Shoulder" not in n]
    sub = m.skeleton.subset(keep)
    g_rot, g_pos = m.fk()
    armless = replace(m, skeleton=sub, rotations=global_to_local(g_rot[:, keep], sub), root_positions=g_pos[:, 0])
    (tmp_path / "armless.bvh").write_text(format_bvh(motion_to_bvh(armless)))
    code = main(["retarget", str(tmp_path / "armless.bvh"), "--to", str(CLIPS["cmu"]),
                 "--out", str(tmp_path / "o.bvh")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1
    assert "left_shoulder" in err and "right_wrist" in err and "--map" in err
    (tmp_path / "map.json").write_text(json.dumps({"source": {"left_wrist": "NoSuchJoint"}}))
    code = main(["retarget", str(CLIPS["bandai"]), "--to", str(CLIPS["cmu"]), "--out", str(tmp_path / "o.bvh"),
                 "--map", str(tmp_path / "map.json")])
    err = capsys.readouterr().err
    assert code == 2 and "NoSuchJoint" in err and err.count("\n") == 1
    (tmp_path / "bad.json").write_text(json.dumps({"elbow_left": "Hips"}))
    code = main(["retarget", str(CLIPS["bandai"]), "--to", str(CLIPS["cmu"]), "--out", str(tmp_path / "o.bvh"),
                 "--map", str(tmp_path / "bad.json")])
    assert code == 2 and "unknown role 'elbow_left'" in capsys.readouterr().err


def test_map_overrides_a_role(clips):
    """A JSON map's role wins over the automatic one (here a deliberately odd head)."""
    roles, _ = humanoid_of(clips["100style"], {"head": "Neck"})
    assert roles.name("head") == "Neck"


# --- identity ---------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(CLIPS))
def test_onto_itself_is_the_identity(clips, name, tmp_path):
    """Retargeting a clip onto its own skeleton gives back its positions (all four) and its rotations (the model's
    Bandai-Namco skeleton and every skeleton without zero-length bones), through the written file, within 1e-4."""
    bvh = clips[name]
    out, rt = retarget_files(bvh, bvh)
    assert rt.scale == pytest.approx(1.0)
    back = parse_bvh(format_bvh(out))
    a = bvh.to_motion(root=rt.src.name("hips"))
    b = back.to_motion(root=rt.src.name("hips"))
    assert np.abs(a.positions() - b.positions()).max() < 1e-4
    if name != "cmu":  # CMU's zero-length joints (LowerBack, Neck, clavicles) may turn without moving anything
        g_a, g_b = a.fk()[0], b.fk()[0]
        assert np.abs(np.abs((g_a * g_b).sum(-1)) - 1).max() < 1e-4
        assert np.abs(back.motion - bvh.motion).max() < 1e-3  # the channels themselves (degrees), as written


# --- measured on other skeletons --------------------------------------------------------------------------------------

def _steps(q):
    """(F-1, J) degrees between consecutive frames' rotations."""
    return np.degrees(2 * np.arccos(np.clip(np.abs((q[1:] * q[:-1]).sum(-1)), 0, 1)))


@pytest.mark.parametrize("src,dst", PAIRS)
def test_retarget_measured(clips, humanoids, src, dst, tmp_path):
    """Feet on the source's contact frames: ankle height (over each skeleton's own ankle height with the feet
    down) and per-contact sliding within 1 cm of the scaled source's; bone lengths the destination's own; no joint
    flips; upright; the file re-reads."""
    out_bvh, rt = retarget_files(clips[src], clips[dst], fps=clips[src].fps)
    path = tmp_path / "out.bvh"
    path.write_text(format_bvh(out_bvh))
    back = read_bvh(path)
    assert back.names == clips[dst].names and back.channels == clips[dst].channels
    assert np.allclose(back.offsets, clips[dst].offsets)
    sm = humanoids[src][1]
    om = back.to_motion(root=rt.dst.name("hips"))
    assert om.num_frames == sm.num_frames and om.fps == pytest.approx(sm.fps)
    cm = 1.0 / CM[dst]  # 1 cm in destination units
    sp, dp = sm.positions() * rt.scale + np.array([0, rt.floor_offset, 0]), om.positions()
    # bone lengths: the destination's rest offsets, every frame
    sk = om.skeleton
    for j in range(1, sk.num_joints):
        length = np.linalg.norm(dp[:, j] - dp[:, sk.parents[j]], axis=-1)
        assert np.abs(length - np.linalg.norm(sk.offsets[j])).max() < 1e-3 * cm
    # feet
    for side in ("left", "right"):
        sa, st = rt.src.joints[f"{side}_ankle"], rt.src.joints.get(f"{side}_toe")
        da = rt.dst.joints[f"{side}_ankle"]
        contact = planted(sp, [sa] + ([st] if st is not None else []), rt.dst.leg_length(), sm.fps)
        assert contact.mean() > 0.2  # the clips stand or walk: feet are on the floor a good part of the time
        assert np.abs(dp[contact, da, 1] - sp[contact, sa, 1]).max() < 1.0 * cm
        runs = np.flatnonzero(np.diff(np.concatenate([[0], contact.astype(int), [0]])))
        for lo, hi in zip(runs[::2], runs[1::2]):
            slide_d = dp[lo:hi, da][:, [0, 2]] - dp[lo, da][[0, 2]]
            slide_s = sp[lo:hi, sa][:, [0, 2]] - sp[lo, sa][[0, 2]]
            assert np.linalg.norm(slide_d - slide_s, axis=-1).max() < 1.0 * cm
    # no flips: the destination's frame-to-frame world rotations change no faster than the source's
    g_s, g_d = sm.fk()[0], om.fk()[0]
    for role in ("hips", "neck", "head", "left_knee", "right_elbow", "left_ankle", "right_wrist"):
        step_s = _steps(g_s[:, rt.src.joints[role]]).max()
        step_d = _steps(g_d[:, rt.dst.joints[role]]).max()
        assert step_d < step_s * 1.25 + 3.0, role
    assert _steps(om.rotations).max() < 60.0
    # upright: the head well above the hips, the spine (hips to neck) as far from vertical as the source's, ±8°
    def tilt(p, roles):
        spine = p[:, roles.joints["neck"]] - p[:, 0]
        return np.degrees(np.arccos(spine[:, 1] / np.linalg.norm(spine, axis=-1)))

    assert np.abs(tilt(dp, rt.dst) - tilt(sp, rt.src)).max() < 8.0
    assert np.median(tilt(dp, rt.dst)) < 20.0 and tilt(dp, rt.dst).max() < 60.0  # (the CMU clip crouches to jump)
    assert (dp[:, rt.dst.joints["head"], 1] - dp[:, 0, 1]).min() > 0.25 * rt.dst.leg_length()


def test_units_and_frame_rates(clips):
    """CMU (120 fps, 1/0.45-inch units) onto Bandai-Namco (30 fps, cm): the template's rate, cm heights; 60 fps on
    request; and the Bandai clip in metres (the same file scaled) retargets onto itself with the cm template as
    the same motion ×100."""
    out, rt = retarget_files(clips["cmu"], clips["bandai"])
    assert out.fps == 30 and out.num_frames == 120  # 480 frames at 120 fps = 4 s
    hips = out.to_motion(root="Hips").positions()[:, 0, 1]
    src_hips = clips["cmu"].to_motion().positions()[::4, 0, 1] * CM["cmu"]
    assert abs(np.median(hips) - np.median(src_hips)) < 0.15 * np.median(src_hips)  # same height give or take build
    assert 80 < np.median(hips) < 110
    out60, _ = retarget_files(clips["cmu"], clips["bandai"], fps=60)
    assert out60.fps == 60 and out60.num_frames == 240
    b = clips["bandai"]
    metres = replace(b, offsets=b.offsets / 100, motion=b.motion.copy())
    pos_cols = [b.column_offsets()[j] + i for j, ch in enumerate(b.channels)
                for i, c in enumerate(ch) if "position" in c]
    metres.motion[:, pos_cols] /= 100
    back, rt = retarget_files(metres, b)
    assert rt.scale == pytest.approx(100.0)
    a, c = b.to_motion(root="Hips"), back.to_motion(root="Hips")
    assert np.abs(a.positions() - c.positions()).max() < 1e-3


def test_reduced_skeleton_both_ways(clips):
    """A skeleton with no toes and one spine joint: onto the model's skeleton and back, feet pinned, upright."""
    small = reduced(clips["100style"])
    roles, _ = humanoid_of(small)
    assert "left_toe" not in roles.joints and roles.spine == [0, 1, 2, 3]  # Hips, Chest, Neck, Head
    for src, dst in ((small, clips["bandai"]), (clips["bandai"], small)):
        out, rt = retarget_files(src, dst, fps=src.fps)
        m = parse_bvh(format_bvh(out)).to_motion(root=rt.dst.name("hips"))
        p = m.positions()
        sp = humanoid_of(src)[1].positions() * rt.scale + np.array([0, rt.floor_offset, 0])
        for side in ("left", "right"):
            sa, da = rt.src.joints[f"{side}_ankle"], rt.dst.joints[f"{side}_ankle"]
            c = planted(sp, [sa], rt.dst.leg_length(), src.fps)
            assert c.any() and np.abs(p[c, da, 1] - sp[c, sa, 1]).max() < 1.0
        assert (p[:, rt.dst.joints["head"], 1] - p[:, 0, 1]).min() > 30.0


def test_retargeter_rejects_another_skeleton(humanoids):
    rt = Retargeter.between(humanoids["cmu"][0], humanoids["bandai"][0])
    with pytest.raises(RetargetError, match="not this retargeter's source"):
        rt.apply(humanoids["mixamo"][1])


def test_roles_without_a_pose_from_names(humanoids):
    """The model's skeleton (a checkpoint has no clip): names alone place every role."""
    sk = humanoids["bandai"][0].skeleton
    assert find_roles(sk).names() == humanoids["bandai"][0].names()


def test_cli_retarget(tmp_path, capsys):
    out = tmp_path / "cmu_on_bandai.bvh"
    assert main(["retarget", str(CLIPS["cmu"]), "--to", str(CLIPS["bandai"]), "--out", str(out)]) == 0
    msg = capsys.readouterr().out
    assert "120 frames at 30 fps" in msg and "cm" in msg
    assert read_bvh(out).names == read_bvh(CLIPS["bandai"]).names


SMPL = {"Hips": "Pelvis", "Chest": "Spine1", "Chest2": "Spine2", "Chest3": "Spine3", "Chest4": "Chest"} | {
    f"{side}{a}": f"{side[0]}_{b}" for side in ("Left", "Right")
    for a, b in (("Hip", "Hip"), ("Knee", "Knee"), ("Ankle", "Ankle"), ("Toe", "Foot"), ("Collar", "Collar"),
                 ("Shoulder", "Shoulder"), ("Elbow", "Elbow"), ("Wrist", "Wrist"))}
UNREAL = {"Hips": "pelvis", "Chest": "spine_01", "Chest2": "spine_02", "Chest3": "spine_03", "Chest4": "spine_04",
          "Neck": "neck_01", "Head": "head"} | {
    f"{side}{a}": f"{b}_{side[0].lower()}" for side in ("Left", "Right")
    for a, b in (("Hip", "thigh"), ("Knee", "calf"), ("Ankle", "foot"), ("Toe", "ball"), ("Collar", "clavicle"),
                 ("Shoulder", "upperarm"), ("Elbow", "lowerarm"), ("Wrist", "hand"))}


@pytest.mark.parametrize("naming", [SMPL, UNREAL], ids=["smpl", "unreal"])
def test_smpl_and_unreal_namings(clips, naming):
    """The 100STYLE skeleton with SMPL-like (L_Hip, L_Knee, L_Ankle, L_Foot = toe, L_Collar, L_Shoulder = upper arm)
    and Unreal-mannequin-like (pelvis, thigh_l, calf_l, foot_l, ball_l, clavicle_l, upperarm_l, lowerarm_l, hand_l)
    names: every role lands on the renamed joint of the 100STYLE role."""
    bvh = clips["100style"]
    renamed = replace(bvh, names=[naming.get(n, n) for n in bvh.names])
    named, _ = humanoid_of(bvh)
    roles, _ = humanoid_of(renamed)
    assert roles.names() == {r: naming.get(n, n) for r, n in named.names().items()}
