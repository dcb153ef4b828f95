"""Mirroring (left/right swap reflected across the world YZ plane) and the facing direction, on both datasets."""

from pathlib import Path

import numpy as np
import pytest

from rsmt.errors import SkeletonError
from rsmt.motion import quat
from rsmt.motion.bvh import read_bvh
from rsmt.motion.names import side_pairs
from rsmt.motion.spec import WORLD_MIRROR, SkeletonSpec, mirror, mirror_frames

DATA = Path(__file__).parent / "data"
# the clips of the datasets with a bundled skeleton description (the CMU and Mixamo clips are for retargeting:
# tests/test_retarget.py)
CLIPS = sorted(p for p in DATA.glob("*/*.bvh") if p.parent.name in ("bandai", "bandai-ds1", "100style"))
TURN_LEFT = DATA / "bandai" / "dataset-2_walk-turn-left_normal_001.bvh"
REFLECT = np.array([-1.0, 1.0, 1.0])

_CACHE = {}


def load(path):
    if path not in _CACHE:
        spec = SkeletonSpec.load("100style" if "100style" in str(path) else "bandai")
        m = read_bvh(path).to_motion(root=spec.root)
        bs = spec.bind(m.skeleton)
        mm = mirror(m, bs)
        _CACHE[path] = (m, bs, mm)
    return _CACHE[path]


def tolerance(path):
    return 1e-6 if "100style" in str(path) else 0.5  # cm; Bandai's rest offsets are slightly asymmetric


def yaw_angles(facing):
    """Unwrapped heading angle (radians) of horizontal directions, positive from +z towards +x (about +y)."""
    return np.unwrap(np.arctan2(facing[:, 0], facing[:, 2]))


@pytest.mark.parametrize("path", CLIPS, ids=lambda p: p.name)
def test_mirror_twice_is_the_identity(path):
    m, bs, mm = load(path)
    assert mm.meta["mirrored"] is True and "mirrored" not in m.meta
    back = mirror(mm, bs)
    assert back.meta["mirrored"] is False
    assert quat.angle_between(back.rotations, m.rotations).max() < 1e-6
    np.testing.assert_allclose(back.root_positions, m.root_positions, atol=1e-6)
    np.testing.assert_allclose(back.positions(), m.positions(), atol=1e-6)
    # with the original clip's frames reused, too
    frames = mirror_frames(m, bs)
    again = mirror(mirror(m, bs, frames), bs, frames)
    assert quat.angle_between(again.rotations, m.rotations).max() < 1e-6


@pytest.mark.parametrize("path", CLIPS, ids=lambda p: p.name)
def test_mirrored_joints_trace_their_partners_reflected(path):
    m, bs, mm = load(path)
    pos, pm = m.positions(), mm.positions()
    tol = tolerance(path)
    # the mirrored left foot follows the original right foot with x negated, and vice versa
    for a, b in ((bs.left_feet, bs.right_feet), (bs.right_feet, bs.left_feet)):
        err = np.linalg.norm(pm[:, a] - pos[:, b] * REFLECT, axis=-1).max()
        assert err < tol, err
    # every joint, incl. centre joints (which map onto themselves)
    err = np.linalg.norm(pm[:, bs.mirror] - pos * REFLECT, axis=-1).max()
    assert err < tol, err
    np.testing.assert_allclose(mm.root_positions, m.root_positions * REFLECT, atol=1e-9)
    # the feet really swap: the clip's asymmetry (left and right feet not at the same place) makes this meaningful
    assert np.linalg.norm(pm[:, bs.left_feet] - pos[:, bs.left_feet] * REFLECT, axis=-1).max() > 5


@pytest.mark.parametrize("path", CLIPS, ids=lambda p: p.name)
def test_mirrored_clip_is_a_valid_motion(path):
    m, bs, mm = load(path)
    assert mm.skeleton is m.skeleton and mm.fps == m.fps and mm.rotations.shape == m.rotations.shape
    np.testing.assert_allclose(np.linalg.norm(mm.rotations, axis=-1), 1, atol=1e-9)
    # sign-continuous over time
    assert ((mm.rotations[1:] * mm.rotations[:-1]).sum(-1) > 0).all()
    # a proper rotation (no reflection sneaks into the rotations): heights unchanged, body still upright
    y, ym = m.positions()[..., 1], mm.positions()[..., 1]
    np.testing.assert_allclose(ym[:, bs.mirror], y, atol=tolerance(path))
    # the global rotations are the partner's, conjugated by the world reflection and the joint's local frame
    frames = mirror_frames(m, bs)
    G = quat.to_matrix(m.fk()[0])
    Gm = quat.to_matrix(mm.fk()[0])
    np.testing.assert_allclose(Gm, WORLD_MIRROR @ G[:, bs.mirror] @ frames[None], atol=1e-9)


@pytest.mark.parametrize("path", CLIPS, ids=lambda p: p.name)
def test_mirror_frames_are_consistent(path):
    m, bs, _ = load(path)
    A = mirror_frames(m, bs)
    sk = m.skeleton
    assert A.shape == (sk.num_joints, 3, 3)
    np.testing.assert_allclose(np.linalg.det(A), -1)  # reflections
    assert set(np.unique(np.abs(A))) <= {0.0, 1.0}  # signed permutations
    np.testing.assert_allclose(A[bs.mirror], np.swapaxes(A, -1, -2))  # A_partner = A_j^T
    centre = np.flatnonzero(bs.mirror == np.arange(sk.num_joints))
    np.testing.assert_allclose(A[centre] @ A[centre], np.broadcast_to(np.eye(3), (len(centre), 3, 3)))
    # A_j maps each child's offset onto its partner child's offset (up to the rig's asymmetry)
    for j in range(sk.num_joints):
        for c in sk.children(j):
            oc, om = sk.offsets[c], sk.offsets[bs.mirror[c]]
            assert np.linalg.norm(A[j] @ oc - om) < 0.1 * np.linalg.norm(oc) + 1e-6, (sk.names[j], sk.names[c])


def test_pairs_are_found_from_names():
    for path in (DATA / "bandai" / "dataset-2_walk_normal_001.bvh", CLIPS[0]):
        m, bs, _ = load(path)
        names = m.skeleton.names
        pairs = side_pairs(names)
        sides = {n for p in pairs for n in p}
        assert all(("L" in n or "Left" in n) for n, _ in pairs)
        assert len(pairs) == 8  # shoulder/collar, upper arm, forearm, hand, thigh, shin, foot, toe
        assert {"Hips", "Head", "Neck"} & sides == set()
        assert (bs.mirror[bs.mirror] == np.arange(len(names))).all()
        assert [names[j] for j in bs.mirror[bs.left_feet]] == [names[j] for j in bs.right_feet]


def test_turn_left_becomes_turn_right():
    m, bs, mm = load(TURN_LEFT)
    turn = np.rad2deg(np.diff(yaw_angles(bs.facing(m.positions()))).sum())
    turn_m = np.rad2deg(np.diff(yaw_angles(bs.facing(mm.positions()))).sum())
    assert turn > 60, turn  # a left turn is a positive rotation about +y (facing +z turns towards +x)
    assert turn_m < -60, turn_m
    assert turn_m == pytest.approx(-turn, abs=1.0)
    # the root's path bends the same way as the facing
    v = np.diff(m.root_positions[:, [0, 2]], axis=0)
    heading = np.unwrap(np.arctan2(v[:, 0], v[:, 1]))
    assert np.rad2deg(heading[-10:].mean() - heading[:10].mean()) > 45


@pytest.mark.parametrize("path", CLIPS, ids=lambda p: p.name)
def test_facing_points_along_the_walk(path):
    """The facing points where the root goes (against it on a backward walk)."""
    back = -1.0 if "_walk-back_" in path.name else 1.0
    m, bs, mm = load(path)
    for clip in (m, mm):
        pos = clip.positions()
        f = bs.facing(pos)
        np.testing.assert_allclose(np.linalg.norm(f, axis=-1), 1, atol=1e-6)
        np.testing.assert_allclose(f[:, 1], 0, atol=1e-12)
        v = np.diff(pos[:, 0], axis=0) * np.array([1, 0, 1])
        v /= np.linalg.norm(v, axis=-1, keepdims=True)
        cos = back * (0.5 * (f[1:] + f[:-1]) * v).sum(-1).mean()
        assert cos > 0.8, (path.name, cos)
    # mirrored facing is the original facing reflected
    np.testing.assert_allclose(bs.facing(mm.positions()), bs.facing(m.positions()) * REFLECT, atol=0.02)


def test_facing_torch_matches_numpy():
    import torch

    m, bs, _ = load(CLIPS[0])
    pos = m.positions()
    np.testing.assert_allclose(bs.facing(torch.tensor(pos)).numpy(), bs.facing(pos), atol=1e-12)


def test_bind_checks_the_skeleton():
    m, bs, _ = load(DATA / "bandai" / "dataset-2_walk_normal_001.bvh")
    wrong = read_bvh(DATA / "bandai" / "dataset-2_walk_normal_001.bvh").to_motion()  # still rooted at joint_Root
    with pytest.raises(SkeletonError):
        SkeletonSpec.load("bandai").bind(wrong.skeleton)
    with pytest.raises(SkeletonError):
        SkeletonSpec.load("100style").bind(m.skeleton)
    with pytest.raises(SkeletonError):
        SkeletonSpec.load("no-such-dataset")
    spec = SkeletonSpec.load("bandai")
    assert SkeletonSpec.from_json(spec.to_json()) == spec
