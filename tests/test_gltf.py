"""glTF out (rsmt.export.gltf, `rsmt transition --out OUT.glb`): the file read back with pygltflib has the clip's joints,
hierarchy and frames, and its rotations and translations put every joint where the BVH does."""

import json
import struct

import numpy as np
import pytest

from rsmt.errors import RsmtError
from rsmt.motion import quat
from rsmt.motion.bvh import read_bvh

from conftest import DATA

pygltflib = pytest.importorskip("pygltflib")

CLIP = DATA / "bandai" / "dataset-2_walk_normal_001.bvh"
STYLE = DATA / "bandai" / "dataset-2_walk_elderly_001.bvh"


def _accessor(gltf, i: int) -> np.ndarray:
    acc = gltf.accessors[i]
    view = gltf.bufferViews[acc.bufferView]
    blob = gltf.binary_blob()
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[acc.type]
    start = view.byteOffset + (acc.byteOffset or 0)
    data = np.frombuffer(blob[start:start + 4 * width * acc.count], dtype="<f4")
    return data.reshape(acc.count, width).astype(np.float64)


def read_back(path):
    """(names, parents, times, world positions (F, J, 3) in metres) of a glTF file: FK of its nodes' animated
    rotations and translations (static values where a node has no channel)."""
    gltf = pygltflib.GLTF2().load(str(path))
    if str(path).endswith(".gltf"):
        gltf.convert_buffers(pygltflib.BufferFormat.BINARYBLOB)
    skin = gltf.skins[0]
    joints = skin.joints
    names = [gltf.nodes[n].name for n in joints]
    parent_of = {c: p for p, node in enumerate(gltf.nodes) for c in (node.children or [])}
    parents = [joints.index(parent_of[n]) if n in parent_of else -1 for n in joints]
    anim = gltf.animations[0]
    times = None
    tracks = {}
    for ch in anim.channels:
        s = anim.samplers[ch.sampler]
        t = _accessor(gltf, s.input)[:, 0]
        times = t if times is None else times
        assert np.array_equal(t, times)
        tracks[(ch.target.node, ch.target.path)] = _accessor(gltf, s.output)
    F, J = len(times), len(joints)
    rot, trans = np.zeros((F, J, 4)), np.zeros((F, J, 3))
    for k, n in enumerate(joints):
        node = gltf.nodes[n]
        xyzw = tracks.get((n, "rotation"), np.array([node.rotation or [0, 0, 0, 1]]))
        rot[:, k] = xyzw[:, [3, 0, 1, 2]]
        trans[:, k] = tracks.get((n, "translation"), np.array([node.translation or [0, 0, 0]]))
    g_rot, g_pos = np.zeros_like(rot), np.zeros_like(trans)
    for k in range(J):  # joints are listed parents first
        p = parents[k]
        if p < 0:
            g_rot[:, k], g_pos[:, k] = rot[:, k], trans[:, k]
        else:
            g_pos[:, k] = g_pos[:, p] + quat.mul_vec(g_rot[:, p], trans[:, k])
            g_rot[:, k] = quat.mul(g_rot[:, p], rot[:, k])
    return gltf, names, parents, times, g_pos


def bvh_world(bvh):
    """World positions (cm) by joint name: the motion below the pelvis as the library reads it, and the joints above
    it (Bandai-Namco's static joint_Root) from the whole file."""
    out = {}
    full = bvh.to_motion()
    for n, p in zip(full.skeleton.names, np.moveaxis(full.positions(), 1, 0)):
        out[n] = p
    hips = bvh.to_motion(root="Hips")
    for n, p in zip(hips.skeleton.names, np.moveaxis(hips.positions(), 1, 0)):
        out[n] = p
    return out


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_a_clip_read_back_from_gltf_is_the_bvh(tmp_path, suffix):
    """Joint names, hierarchy, frame times and every joint's world position (FK of the read-back channels, metres ->
    cm) within 1e-3 cm of the BVH's; a skin with the rest pose's inverse bind matrices."""
    from rsmt.export.gltf import write_gltf

    bvh = read_bvh(CLIP)
    out = tmp_path / f"clip{suffix}"
    note = write_gltf(out, bvh)
    assert "cm" in note and "metres" in note
    gltf, names, parents, times, g_pos = read_back(out)
    assert names == bvh.names and parents == [int(p) for p in bvh.parents]
    assert len(times) == bvh.num_frames and np.allclose(np.diff(times), bvh.frame_time, atol=1e-6)
    world = bvh_world(bvh)
    err = max(np.abs(g_pos[:, k] * 100 - world[n]).max() for k, n in enumerate(names))
    assert err < 1e-3, err
    # the bind pose: each inverse bind matrix undoes its joint's rest world translation
    ibm = _accessor(gltf, gltf.skins[0].inverseBindMatrices).reshape(-1, 4, 4).transpose(0, 2, 1)
    rest = np.array([gltf.nodes[n].translation for n in gltf.skins[0].joints])
    rest_world = np.zeros_like(rest)
    for k, p in enumerate(parents):
        rest_world[k] = rest[k] + (rest_world[p] if p >= 0 else 0)
    assert np.allclose(ibm[:, :3, 3], -rest_world, atol=1e-6) and np.allclose(ibm[:, :3, :3], np.eye(3))
    assert gltf.asset.version == "2.0" and gltf.scenes[gltf.scene].nodes == [0]
    if suffix == ".glb":
        assert out.read_bytes()[:4] == b"glTF" and struct.unpack("<I", out.read_bytes()[4:8])[0] == 2
    else:
        assert json.loads(out.read_text())["buffers"][0]["uri"].startswith("data:")


def test_other_skeletons_and_units(tmp_path):
    """A Mixamo clip (cm, 55 joints, names as the file spells them) and CMU's (its 1/0.45-inch units) come out in
    metres; a Motion is written as its skeleton; units can be given."""
    from rsmt.export.gltf import write_gltf

    for clip, scale in ((DATA / "mixamo" / "idle.bvh", 0.01), (DATA / "cmu" / "01_01.bvh", 0.0254 / 0.45)):
        bvh = read_bvh(clip)
        write_gltf(tmp_path / "c.glb", bvh)
        _, names, _, times, g_pos = read_back(tmp_path / "c.glb")
        motion = bvh.to_motion()
        assert names == bvh.names and len(times) == bvh.num_frames
        assert np.abs(g_pos / scale - motion.positions()).max() < 1e-3
    motion = read_bvh(CLIP).to_motion(root="Hips")
    write_gltf(tmp_path / "m.glb", motion, units="cm")
    _, names, _, _, g_pos = read_back(tmp_path / "m.glb")
    assert names == motion.skeleton.names and np.abs(g_pos * 100 - motion.positions()).max() < 1e-3
    write_gltf(tmp_path / "m.glb", motion, units=1.0)  # metres per unit, as given
    assert np.abs(read_back(tmp_path / "m.glb")[4] - motion.positions()).max() < 1e-3


def test_bad_outputs_are_one_line_errors_and_leave_no_file(tmp_path):
    from rsmt.export.gltf import write_gltf

    bvh = read_bvh(CLIP)
    with pytest.raises(RsmtError, match="must end in .glb or .gltf"):
        write_gltf(tmp_path / "x.obj", bvh)
    with pytest.raises(RsmtError, match="does not exist"):
        write_gltf(tmp_path / "no" / "x.glb", bvh)
    with pytest.raises(RsmtError, match="expected one of"):
        write_gltf(tmp_path / "x.glb", bvh, units="furlongs")
    assert list(tmp_path.iterdir()) == []


def test_transition_command_writes_gltf(tmp_path, capsys):
    """`rsmt transition --out OUT.glb` writes what `--out OUT.bvh` writes (same seed), as glTF in metres."""
    from rsmt.cli import main

    args = ["transition", "--context", f"{CLIP}:60", "--target", f"{CLIP}:90", "--frames", "20", "--style", str(STYLE)]
    assert main(args + ["--out", str(tmp_path / "t.bvh")]) == 0
    assert main(args + ["--out", str(tmp_path / "t.glb")]) == 0
    msg = capsys.readouterr().out
    assert "glTF translations in metres, converted from the clip's units (cm" in msg
    bvh = read_bvh(tmp_path / "t.bvh")
    _, names, _, times, g_pos = read_back(tmp_path / "t.glb")
    assert names == bvh.names and len(times) == bvh.num_frames == 30
    world = bvh_world(bvh)
    # the BVH text holds 6 decimals of degrees: its own rounding is the bound here
    assert max(np.abs(g_pos[:, k] * 100 - world[n]).max() for k, n in enumerate(names)) < 1e-3
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.bvh", "t.glb"]
