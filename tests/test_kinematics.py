"""Forward / inverse kinematics on the committed clips: upright bodies, FK/IK inverses, numpy and torch alike."""

from pathlib import Path

import numpy as np
import pytest
import torch

from rsmt.errors import SkeletonError
from rsmt.motion import quat
from rsmt.motion.bvh import read_bvh
from rsmt.motion.skeleton import Skeleton, fk, global_to_local, ik
from rsmt.motion.spec import SkeletonSpec

DATA = Path(__file__).parent / "data"
# the clips of the datasets with a bundled skeleton description (the CMU and Mixamo clips are for retargeting:
# tests/test_retarget.py)
CLIPS = sorted(p for p in DATA.glob("*/*.bvh") if p.parent.name in ("bandai", "bandai-ds1", "100style"))


def dataset(path):
    return "100style" if "100style" in str(path) else "bandai"


_CACHE = {}


def load(path):
    """(motion re-rooted per its spec, bound spec), cached: the clips are read once per session."""
    if path not in _CACHE:
        spec = SkeletonSpec.load(dataset(path))
        m = read_bvh(path).to_motion(root=spec.root)
        _CACHE[path] = (m, spec.bind(m.skeleton))
    return _CACHE[path]


def random_rotations(rng, shape, max_deg):
    axis = rng.normal(size=(*shape, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    return quat.from_axis_angle(axis, np.deg2rad(rng.uniform(0, max_deg, size=shape)))


# --- FK on real clips ----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("path", CLIPS, ids=lambda p: p.name)
def test_fk_gives_an_upright_body_on_every_frame(path):
    m, bs = load(path)
    sk = m.skeleton
    assert sk.num_joints == bs.spec.joints and sk.names[0] == "Hips"
    g_rot, pos = m.fk()
    assert pos.shape == (m.num_frames, sk.num_joints, 3) and g_rot.shape == (m.num_frames, sk.num_joints, 4)
    y = pos[..., 1]
    head, hips = y[:, sk.index("Head")], y[:, 0]
    feet = y[:, bs.feet]
    assert (head - hips > 30).all(), (head - hips).min()  # cm
    assert (hips - feet.max(axis=1) > 15).all(), (hips - feet.max(axis=1)).min()
    assert (head - feet.max(axis=1) > 60).all(), (head - feet.max(axis=1)).min()
    # each foot reaches the floor at some point of the clip: its lowest joint within a few cm of y = 0
    for side in (bs.left_feet, bs.right_feet):
        low = y[:, side].min()
        assert -5 < low < 15, (path.name, low)
    # hips at a human height; the head joint (at the base of the skull) 1.2-1.8 m above the feet
    assert 70 < np.median(hips) < 110
    assert 120 < np.median(head - feet.min(axis=1)) < 180
    # left is left: the left hip is on the body's left (+x of the facing frame, with facing +z and up +y)
    facing = bs.facing(pos)
    left = pos[:, bs.hips[0]] - pos[:, bs.hips[1]]
    assert (np.cross(quat._unit_y(facing) + 0 * facing, facing) * left).sum(-1).mean() > 0
    # rotations stay unit
    np.testing.assert_allclose(np.linalg.norm(g_rot, axis=-1), 1, atol=1e-9)


@pytest.mark.parametrize("path", [CLIPS[0], DATA / "bandai" / "dataset-2_walk_normal_001.bvh"], ids=lambda p: p.name)
def test_fk_bone_lengths_are_the_offsets(path):
    m, _ = load(path)
    pos = m.positions()
    sk = m.skeleton
    bones = np.linalg.norm(pos[:, 1:] - pos[:, sk.parents[1:]], axis=-1)
    np.testing.assert_allclose(bones, np.broadcast_to(sk.bone_lengths()[1:], bones.shape), atol=1e-9)
    np.testing.assert_allclose(pos[:, 0], m.root_positions)


def test_fk_by_hand():
    sk = Skeleton(["a", "b", "c"], [-1, 0, 1], [[0, 0, 0], [0, 10, 0], [5, 0, 0]])
    rot = np.stack([quat.from_axis_angle(np.array([0.0, 0, 1]), np.array(np.pi / 2)),   # root: 90 deg about z
                    quat.from_axis_angle(np.array([0.0, 1, 0]), np.array(np.pi / 2)),   # b: 90 deg about y
                    quat.identity()])[None]
    g, p = fk(rot, np.array([[1.0, 2.0, 3.0]]), sk)
    # b = root + Rz(+y*10) = root + (-10, 0, 0); c = b + Rz Ry (5, 0, 0) = b + Rz (0, 0, -5) = b + (0, 0, -5)
    np.testing.assert_allclose(p[0], [[1, 2, 3], [-9, 2, 3], [-9, 2, -2]], atol=1e-12)
    assert quat.angle_between(g[0, 2], quat.mul(rot[0, 0], rot[0, 1])) < 1e-7


def test_fk_numpy_and_torch_agree():
    m, _ = load(CLIPS[0])
    g, p = m.fk()
    gt, pt = fk(torch.tensor(m.rotations), torch.tensor(m.root_positions), m.skeleton)
    assert gt.dtype == torch.float64
    np.testing.assert_allclose(gt.numpy(), g, atol=1e-12)
    np.testing.assert_allclose(pt.numpy(), p, atol=1e-9)


def test_fk_batched_over_leading_dims():
    m, _ = load(CLIPS[0])
    rot = m.rotations[:12].reshape(3, 4, *m.rotations.shape[1:])
    root = m.root_positions[:12].reshape(3, 4, 3)
    g, p = fk(rot, root, m.skeleton)
    assert p.shape == (3, 4, m.skeleton.num_joints, 3)
    np.testing.assert_allclose(p.reshape(12, -1, 3), m.positions()[:12], atol=1e-12)


def test_skeleton_rejects_bad_topology():
    with pytest.raises(SkeletonError):
        Skeleton(["a", "b"], [0, -1], np.zeros((2, 3)))
    with pytest.raises(SkeletonError):
        Skeleton(["a", "b", "c"], [-1, 2, 0], np.zeros((3, 3)))


# --- global_to_local -----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("path", [CLIPS[0], DATA / "bandai" / "dataset-2_run_normal_001.bvh"], ids=lambda p: p.name)
def test_global_to_local_inverts_fk(path):
    m, _ = load(path)
    g, _ = m.fk()
    local = global_to_local(g, m.skeleton)
    assert quat.angle_between(local, m.rotations).max() < 1e-6
    lt = global_to_local(torch.tensor(g), m.skeleton)
    np.testing.assert_allclose(lt.numpy(), local, atol=1e-12)
    # and FK of arbitrary globals turned local gives those globals back
    rng = np.random.default_rng(3)
    rand = quat.normalize(rng.normal(size=g.shape))
    g2, _ = fk(global_to_local(rand, m.skeleton), m.root_positions, m.skeleton)
    assert quat.angle_between(g2, rand).max() < 1e-6


# --- IK ------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("path", [CLIPS[0], DATA / "bandai" / "dataset-2_walk_normal_001.bvh"], ids=lambda p: p.name)
def test_ik_with_the_true_hint_is_exact(path):
    m, _ = load(path)
    g, pos = m.fk()
    local, root = ik(pos, g, m.skeleton)
    assert quat.angle_between(local, m.rotations).max() < 1e-6
    np.testing.assert_allclose(root, m.root_positions, atol=1e-9)
    np.testing.assert_allclose(fk(local, root, m.skeleton)[1], pos, atol=1e-9)


@pytest.mark.parametrize("backend", ["numpy", "torch"])
@pytest.mark.parametrize("path", [CLIPS[0], DATA / "bandai" / "dataset-2_walk_normal_001.bvh"], ids=lambda p: p.name)
def test_ik_with_a_perturbed_hint_reproduces_positions(path, backend):
    m, _ = load(path)
    m = m.slice(0, 60)
    g, pos = m.fk()
    rng = np.random.default_rng(7)
    hint = quat.mul(random_rotations(rng, g.shape[:-1], 15.0), g)
    if backend == "torch":
        local, root = ik(torch.tensor(pos), torch.tensor(hint), m.skeleton)
        assert isinstance(local, torch.Tensor) and local.dtype == torch.float64
        local_np, root_np = ik(pos, hint, m.skeleton)
        np.testing.assert_allclose(local.numpy() * np.sign((local.numpy() * local_np).sum(-1, keepdims=True)),
                                   local_np, atol=1e-9)
        local, root = local.numpy(), root.numpy()
    else:
        local, root = ik(pos, hint, m.skeleton)
    np.testing.assert_allclose(np.linalg.norm(local, axis=-1), 1, atol=1e-9)
    back = fk(local, root, m.skeleton)[1]
    assert np.abs(back - pos).max() < 1e-3  # cm, every joint
    # leaves keep the hint (nothing below them to fix it)
    g_back = fk(local, root, m.skeleton)[0]
    leaves = [j for j in range(m.skeleton.num_joints) if not m.skeleton.children(j)]
    assert quat.angle_between(g_back[:, leaves], hint[:, leaves]).max() < 1e-6


def _toy_skeleton():
    """Joints with two non-collinear children, two collinear children, a zero-length bone, leaves."""
    names = ["root", "spine", "l", "r", "lend", "rend", "tail", "tail1", "tail2", "tail2_tip", "nub", "nub_child"]
    parents = [-1, 0, 1, 1, 2, 3, 0, 6, 6, 8, 0, 10]
    offsets = [[0, 0, 0], [0, 10, 0], [5, 2, 0], [-5, 2, 0], [0, -8, 1], [0, -8, 1],
               [0, 0, -4], [0, 1, -3], [0, 2, -6], [1, 0, 0], [0, 0, 0], [2, 0, 0]]
    return Skeleton(names, parents, offsets)


def test_ik_on_a_toy_skeleton():
    sk = _toy_skeleton()
    rng = np.random.default_rng(11)
    F = 50
    local = random_rotations(rng, (F, sk.num_joints), 120.0)
    root = rng.normal(size=(F, 3)) * 50
    g, pos = fk(local, root, sk)
    hint = quat.mul(random_rotations(rng, (F, sk.num_joints), 20.0), g)
    l2, r2 = ik(pos, hint, sk)
    assert np.abs(fk(l2, r2, sk)[1] - pos).max() < 1e-6
    l3, _ = ik(pos, g, sk)
    assert quat.angle_between(l3, local).max() < 1e-6


def test_ik_torch_gradients_flow():
    sk = _toy_skeleton()
    rng = np.random.default_rng(5)
    local = random_rotations(rng, (4, sk.num_joints), 90.0)
    g, pos = fk(local, np.zeros((4, 3)), sk)
    for noise in (0.0, 0.1):  # exact positions (collinear children stay collinear) and noisy ones
        p = torch.tensor(pos + rng.normal(scale=noise, size=pos.shape), requires_grad=True)
        h = torch.tensor(quat.mul(random_rotations(rng, (4, sk.num_joints), 10.0), g), requires_grad=True)
        l2, r2 = ik(p, h, sk)
        out = fk(l2, r2, sk)[1]
        out.sum().backward()
        assert torch.isfinite(p.grad).all() and torch.isfinite(h.grad).all()
        assert p.grad.abs().sum() > 0


def test_two_bone_ik_is_one_solve_for_numpy_and_torch():
    """rsmt.motion.ik.two_bone: the same knee and ankle from arrays and tensors; bones keep their lengths; a
    reachable ankle is met (hard reach) or met short of the soft zone, and an unreachable one lies on the line."""
    import torch

    from rsmt.motion.ik import SOFT_ZONE, two_bone

    rng = np.random.default_rng(1)
    hip, knee = rng.normal(size=(64, 3)), rng.normal(size=(64, 3))
    target = hip + rng.normal(size=(64, 3)) * 0.8
    l1, l2 = np.full((64, 1), 0.6), np.full((64, 1), 0.5)
    for soft in (0.0, SOFT_ZONE):
        k, a = two_bone(hip, knee, target, l1, l2, soft=soft)
        kt, at = two_bone(*(torch.tensor(x) for x in (hip, knee, target, l1, l2)), soft=soft)
        assert np.allclose(k, kt.numpy()) and np.allclose(a, at.numpy())
        assert np.allclose(np.linalg.norm(k - hip, axis=-1), 0.6) and np.allclose(np.linalg.norm(a - k, axis=-1), 0.5)
        reach = np.linalg.norm(target - hip, axis=-1)
        ok = (reach < (1 - SOFT_ZONE) * 1.1 - 1e-3) & (reach > 0.1 + 1e-3)
        assert ok.sum() > 10 and np.allclose(a[ok], target[ok], atol=1e-6)
        far = reach > 1.1
        u = (target - hip)[far] / reach[far, None]
        assert far.sum() > 3 and np.allclose(np.cross(a[far] - hip[far], u), 0.0, atol=1e-6)
