"""Quaternion / 6D helpers: conventions pinned, numpy and torch give the same float64 results, batched, differentiable."""

import math

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from rsmt.motion import quat

BACKENDS = ["numpy", "torch"]
ORDERS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
X, Y, Z = np.eye(3)


def to(backend, x):
    x = np.asarray(x, dtype=np.float64)
    return torch.tensor(x, dtype=torch.float64) if backend == "torch" else x


def np_(x):
    if isinstance(x, torch.Tensor):
        assert x.dtype == torch.float64
        return x.detach().numpy()
    assert isinstance(x, np.ndarray)
    return x


def rand_quat(rng, shape):
    q = rng.normal(size=(*shape, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def canon(q):
    """Sign-canonical form (w >= 0) for comparing quaternions that are equal up to sign."""
    q = np.asarray(q)
    return q * np.where(q[..., :1] < 0, -1.0, 1.0)


def assert_same_rotation(a, b, atol=1e-9):
    a, b = np.asarray(a), np.asarray(b)
    d = np.abs((a * b).sum(-1))
    np.testing.assert_allclose(d, 1.0, atol=atol)


def axis_angle(axis, deg):
    return quat.from_axis_angle(np.asarray(axis, dtype=np.float64), np.asarray(np.deg2rad(deg)))


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


# --- conventions -------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
def test_layout_is_wxyz_and_rotation_is_active(backend):
    q = quat.from_axis_angle(to(backend, Y), to(backend, math.pi / 2))
    # (w, x, y, z): a 90 degree turn about +Y has w = y = cos 45
    np.testing.assert_allclose(np_(q), [math.sqrt(0.5), 0, math.sqrt(0.5), 0], atol=1e-12)
    np.testing.assert_allclose(np_(quat.mul_vec(q, to(backend, Z))), X, atol=1e-12)  # +Z -> +X
    np.testing.assert_allclose(np_(quat.mul_vec(q, to(backend, X))), -Z, atol=1e-12)  # +X -> -Z
    qz = quat.from_axis_angle(to(backend, Z), to(backend, math.pi / 2))
    np.testing.assert_allclose(np_(quat.mul_vec(qz, to(backend, X))), Y, atol=1e-12)  # right-handed
    qx = quat.from_axis_angle(to(backend, X), to(backend, math.pi / 2))
    np.testing.assert_allclose(np_(quat.mul_vec(qx, to(backend, Y))), Z, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_mul_applies_right_operand_first(backend):
    a = quat.from_axis_angle(to(backend, Y), to(backend, math.pi / 2))
    b = quat.from_axis_angle(to(backend, X), to(backend, math.pi / 2))
    v = to(backend, Y)
    # b first: +Y -> +Z, then a: +Z -> +X
    np.testing.assert_allclose(np_(quat.mul_vec(quat.mul(a, b), v)), X, atol=1e-12)
    # the other way round: a leaves +Y alone, b takes it to +Z
    np.testing.assert_allclose(np_(quat.mul_vec(quat.mul(b, a), v)), Z, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_mul_composes_like_matrices(backend, rng):
    a, b = rand_quat(rng, (2, 3)), rand_quat(rng, (2, 3))
    v = rng.normal(size=(2, 3, 3))
    ab = quat.mul(to(backend, a), to(backend, b))
    assert tuple(ab.shape) == (2, 3, 4)
    lhs = np_(quat.mul_vec(ab, to(backend, v)))
    rhs = np_(quat.mul_vec(to(backend, a), quat.mul_vec(to(backend, b), to(backend, v))))
    np.testing.assert_allclose(lhs, rhs, atol=1e-12)
    np.testing.assert_allclose(np_(quat.to_matrix(ab)), np_(quat.to_matrix(to(backend, a)) @ quat.to_matrix(to(backend, b))),
                               atol=1e-12)


def test_identity():
    q = quat.identity((2, 3))
    assert q.shape == (2, 3, 4)
    np.testing.assert_array_equal(q[..., 0], 1.0)
    np.testing.assert_array_equal(q[..., 1:], 0.0)
    t = quat.identity((2,), like=torch.zeros(1, dtype=torch.float64))
    assert isinstance(t, torch.Tensor) and t.dtype == torch.float64 and t.shape == (2, 4)


# --- matrices ----------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
def test_matrix_acts_like_mul_vec(backend, rng):
    q = rand_quat(rng, (2, 3))
    v = rng.normal(size=(2, 3, 3))
    m = np_(quat.to_matrix(to(backend, q)))
    assert m.shape == (2, 3, 3, 3)
    np.testing.assert_allclose(np.einsum("...ij,...j->...i", m, v), np_(quat.mul_vec(to(backend, q), to(backend, v))),
                               atol=1e-12)
    np.testing.assert_allclose(m @ np.swapaxes(m, -1, -2), np.broadcast_to(np.eye(3), m.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(m), 1.0, atol=1e-12)
    # agrees with scipy (which lays quaternions out x, y, z, w)
    ref = Rotation.from_quat(q.reshape(-1, 4)[:, [1, 2, 3, 0]]).as_matrix().reshape(m.shape)
    np.testing.assert_allclose(m, ref, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_from_matrix_round_trip_sign_canonical(backend, rng):
    q = rand_quat(rng, (2, 3, 50))
    back = np_(quat.from_matrix(quat.to_matrix(to(backend, q))))
    assert back.shape == q.shape
    assert (back[..., 0] >= 0).all()
    np.testing.assert_allclose(back, canon(q), atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_from_matrix_half_turns_and_identity(backend):
    # w = 0 (every branch of Shepperd's method other than the first is needed) and the identity
    qs = np.array([[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, *(np.ones(3) / np.sqrt(3))], [1, 0, 0, 0],
                   [0.01, 0.99995, 0, 0]])
    qs /= np.linalg.norm(qs, axis=-1, keepdims=True)
    back = np_(quat.from_matrix(quat.to_matrix(to(backend, qs))))
    assert_same_rotation(back, qs, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(back, axis=-1), 1.0, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_inverse(backend, rng):
    q = rand_quat(rng, (2, 3))
    v = rng.normal(size=(2, 3, 3))
    qi = quat.inv(to(backend, q))
    np.testing.assert_allclose(canon(np_(quat.mul(to(backend, q), qi))), quat.identity((2, 3)), atol=1e-12)
    np.testing.assert_allclose(canon(np_(quat.mul(qi, to(backend, q)))), quat.identity((2, 3)), atol=1e-12)
    np.testing.assert_allclose(np_(quat.inv_mul_vec(to(backend, q), quat.mul_vec(to(backend, q), to(backend, v)))), v,
                               atol=1e-12)
    np.testing.assert_allclose(np_(quat.inv_mul(to(backend, q), to(backend, q))), quat.identity((2, 3)), atol=1e-12)
    np.testing.assert_allclose(np_(quat.to_matrix(qi)), np.swapaxes(np_(quat.to_matrix(to(backend, q))), -1, -2),
                               atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_axis_angle_round_trip(backend, rng):
    axis = rng.normal(size=(2, 3, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    angle = rng.uniform(0.01, math.pi - 0.01, size=(2, 3))
    q = quat.from_axis_angle(to(backend, axis), to(backend, angle))
    a2, ang2 = quat.to_axis_angle(q)
    np.testing.assert_allclose(np_(ang2), angle, atol=1e-12)
    np.testing.assert_allclose(np_(a2), axis, atol=1e-10)
    # -q is the same rotation: same axis and angle
    a3, ang3 = quat.to_axis_angle(-q)
    np.testing.assert_allclose(np_(ang3), angle, atol=1e-12)
    np.testing.assert_allclose(np_(a3), axis, atol=1e-10)


# --- Euler ---------------------------------------------------------------------------------------------------------

def _single_axis_matrix(ax, a):
    c, s = np.cos(a), np.sin(a)
    one, zero = np.ones_like(a), np.zeros_like(a)
    m = {"X": [[one, zero, zero], [zero, c, -s], [zero, s, c]],
         "Y": [[c, zero, s], [zero, one, zero], [-s, zero, c]],
         "Z": [[c, -s, zero], [s, c, zero], [zero, zero, one]]}[ax]
    return np.moveaxis(np.array(m), (0, 1), (-2, -1))


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("order", ORDERS)
def test_from_euler_is_intrinsic_composition(backend, order, rng):
    ang = rng.uniform(-math.pi, math.pi, size=(2, 3, 3))
    q = quat.from_euler(to(backend, ang), order)
    assert tuple(q.shape) == (2, 3, 4)
    m = np_(quat.to_matrix(q))
    # channel order "ZXY" means R = Rz @ Rx @ Ry: the first listed channel is the outermost matrix
    ref = _single_axis_matrix(order[0], ang[..., 0]) @ _single_axis_matrix(order[1], ang[..., 1]) @ \
        _single_axis_matrix(order[2], ang[..., 2])
    np.testing.assert_allclose(m, ref, atol=1e-12)
    # the same as composing single-axis quaternions, first channel on the left
    axes = {"X": X, "Y": Y, "Z": Z}
    qs = [quat.from_axis_angle(to(backend, axes[a]), to(backend, ang[..., i])) for i, a in enumerate(order)]
    np.testing.assert_allclose(canon(np_(q)), canon(np_(quat.mul(quat.mul(qs[0], qs[1]), qs[2]))), atol=1e-12)
    # and scipy's uppercase (intrinsic) convention
    sc = Rotation.from_euler(order, ang.reshape(-1, 3)).as_matrix().reshape(m.shape)
    np.testing.assert_allclose(m, sc, atol=1e-12)


@pytest.mark.parametrize("order", ORDERS)
def test_to_euler_round_trip(order, rng):
    q = rand_quat(rng, (2, 3, 20))
    e = quat.to_euler(q, order)
    assert e.shape == (2, 3, 20, 3)
    assert_same_rotation(quat.from_euler(e, order), q, atol=1e-12)
    # the angles it returns are the ones that built the rotation (middle angle within scipy's principal range)
    ang = rng.uniform(-1.2, 1.2, size=(30, 3))
    np.testing.assert_allclose(quat.to_euler(quat.from_euler(ang, order), order), ang, atol=1e-10)
    # accepts a torch tensor too (returns numpy)
    np.testing.assert_allclose(quat.to_euler(torch.tensor(q), order), e, atol=1e-12)


@pytest.mark.parametrize("order", ORDERS)
def test_to_euler_without_scipy_gives_scipys_angles(order, rng):
    """The torch-free runtime's install has no scipy: quat.to_euler_numpy gives scipy's angles, at gimbal lock too
    (the middle angle at ±90°, the third set to 0 as scipy sets it)."""
    q = rand_quat(rng, (200,))
    np.testing.assert_allclose(quat.to_euler_numpy(q, order), quat.to_euler(q, order), atol=1e-9)
    lock = quat.from_euler(np.array([[0.4, np.pi / 2, 0.0], [-1.1, -np.pi / 2, 0.0]]), order)
    e = quat.to_euler_numpy(lock, order)
    assert_same_rotation(quat.from_euler(e, order), lock, atol=1e-9)
    np.testing.assert_allclose(np.abs(e[:, 1]), np.pi / 2, atol=1e-9)


def test_to_euler_known_value():
    q = axis_angle(Y, 30.0)
    np.testing.assert_allclose(np.rad2deg(quat.to_euler(q, "ZXY")), [0, 0, 30], atol=1e-10)
    np.testing.assert_allclose(np.rad2deg(quat.to_euler(q, "YXZ")), [30, 0, 0], atol=1e-10)


# --- 6D ------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
def test_6d_is_first_two_columns(backend, rng):
    qz = quat.from_axis_angle(to(backend, Z), to(backend, math.pi / 2))  # R = [[0,-1,0],[1,0,0],[0,0,1]]
    np.testing.assert_allclose(np_(quat.to_6d(qz)), [0, 1, 0, -1, 0, 0], atol=1e-12)
    q = rand_quat(rng, (2, 3))
    d = np_(quat.to_6d(to(backend, q)))
    m = np_(quat.to_matrix(to(backend, q)))
    assert d.shape == (2, 3, 6)
    np.testing.assert_allclose(d[..., :3], m[..., :, 0], atol=1e-12)
    np.testing.assert_allclose(d[..., 3:], m[..., :, 1], atol=1e-12)
    np.testing.assert_allclose(np_(quat.matrix_from_6d(to(backend, d))), m, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_from_6d_round_trip(backend, rng):
    q = rand_quat(rng, (2, 3, 10))
    back = np_(quat.from_6d(quat.to_6d(to(backend, q))))
    np.testing.assert_allclose(back, canon(q), atol=1e-10)


@pytest.mark.parametrize("backend", BACKENDS)
def test_orthonormalize_6d(backend, rng):
    q = rand_quat(rng, (2, 3, 10))
    d = np_(quat.to_6d(to(backend, q)))
    noisy = d + rng.normal(scale=0.2, size=d.shape)
    noisy[..., :3] *= 1.7  # wrong lengths too
    o = np_(quat.orthonormalize_6d(to(backend, noisy)))
    a, b = o[..., :3], o[..., 3:]
    np.testing.assert_allclose(np.linalg.norm(a, axis=-1), 1, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(b, axis=-1), 1, atol=1e-12)
    np.testing.assert_allclose((a * b).sum(-1), 0, atol=1e-12)
    m = np_(quat.matrix_from_6d(to(backend, o)))
    np.testing.assert_allclose(np.linalg.det(m), 1, atol=1e-12)
    np.testing.assert_allclose(m @ np.swapaxes(m, -1, -2), np.broadcast_to(np.eye(3), m.shape), atol=1e-12)
    # Gram-Schmidt keeps the first column's direction
    np.testing.assert_allclose(a, noisy[..., :3] / np.linalg.norm(noisy[..., :3], axis=-1, keepdims=True), atol=1e-12)
    # projecting a valid 6D changes nothing; projecting twice is projecting once
    np.testing.assert_allclose(np_(quat.orthonormalize_6d(to(backend, d))), d, atol=1e-12)
    np.testing.assert_allclose(np_(quat.orthonormalize_6d(to(backend, o))), o, atol=1e-12)
    # from_6d of the noisy input is the unit quaternion of the projected matrix
    qn = np_(quat.from_6d(to(backend, noisy)))
    np.testing.assert_allclose(np.linalg.norm(qn, axis=-1), 1, atol=1e-12)
    np.testing.assert_allclose(quat.to_matrix(qn), m, atol=1e-10)


# --- interpolation, between, unroll, angles --------------------------------------------------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
def test_slerp(backend, rng):
    a, b = rand_quat(rng, (2, 3)), rand_quat(rng, (2, 3))
    A, B = to(backend, a), to(backend, b)
    assert_same_rotation(np_(quat.slerp(A, B, 0.0)), a, atol=1e-12)
    assert_same_rotation(np_(quat.slerp(A, B, 1.0)), b, atol=1e-12)
    total = quat.angle_between(a, b)
    for t in (0.25, 0.5, 0.9):
        m = np_(quat.slerp(A, B, t))
        assert m.shape == (2, 3, 4)
        np.testing.assert_allclose(np.linalg.norm(m, axis=-1), 1, atol=1e-12)
        np.testing.assert_allclose(quat.angle_between(a, m), t * total, atol=1e-7)
        np.testing.assert_allclose(quat.angle_between(m, b), (1 - t) * total, atol=1e-7)
    # shortest arc: -b is the same rotation, the path must not change
    assert_same_rotation(np_(quat.slerp(A, -B, 0.5)), np_(quat.slerp(A, B, 0.5)), atol=1e-12)
    # known midpoint: halfway from identity to 120 deg about Y is 60 deg about Y
    mid = quat.slerp(to(backend, quat.identity()), to(backend, axis_angle(Y, 120)), 0.5)
    assert_same_rotation(np_(mid), axis_angle(Y, 60), atol=1e-12)
    mid = quat.slerp(to(backend, quat.identity()), -to(backend, axis_angle(Y, 120)), 0.5)
    assert_same_rotation(np_(mid), axis_angle(Y, 60), atol=1e-12)
    # per-element t of shape (...,) and (..., 1), and nearly equal inputs (the lerp branch)
    t = rng.uniform(size=(2, 3))
    s1 = np_(quat.slerp(A, B, to(backend, t)))
    s2 = np_(quat.slerp(A, B, to(backend, t[..., None])))
    np.testing.assert_allclose(s1, s2, atol=1e-12)
    np.testing.assert_allclose(quat.angle_between(a, s1), t * total, atol=1e-7)
    assert_same_rotation(np_(quat.slerp(A, A, 0.3)), a, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_between(backend, rng):
    a = rng.normal(size=(2, 3, 3))
    b = rng.normal(size=(2, 3, 3)) * 3.0
    q = quat.between(to(backend, a), to(backend, b))
    assert tuple(q.shape) == (2, 3, 4)
    got = np_(quat.mul_vec(q, to(backend, a / np.linalg.norm(a, axis=-1, keepdims=True))))
    np.testing.assert_allclose(got, b / np.linalg.norm(b, axis=-1, keepdims=True), atol=1e-10)
    # shortest arc: the angle is the angle between the directions
    cos = (a * b).sum(-1) / np.linalg.norm(a, axis=-1) / np.linalg.norm(b, axis=-1)
    np.testing.assert_allclose(np_(quat.angle_between(q, to(backend, quat.identity((2, 3))))), np.arccos(cos), atol=1e-7)
    # parallel, antiparallel (incl. along x, where the helper axis must switch) in one batch
    dirs = np.array([X, Y, Z, [1, 2, 3], [-0.3, 0.1, 0.9]], dtype=np.float64)
    for sign in (1.0, -1.0):
        qb = quat.between(to(backend, dirs), to(backend, sign * dirs * 2))
        got = np_(quat.mul_vec(qb, to(backend, dirs)))
        np.testing.assert_allclose(got, sign * dirs, atol=1e-10)
        np.testing.assert_allclose(np.linalg.norm(np_(qb), axis=-1), 1, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("axis", [0, 1])
def test_unroll_removes_sign_flips(backend, axis, rng):
    # a smooth rotation sequence along `axis`, then random sign flips
    t = np.linspace(0, 3, 40)
    ax = rng.normal(size=(3, 3))
    ax /= np.linalg.norm(ax, axis=-1, keepdims=True)
    smooth = quat.from_axis_angle(ax[:, None, :], t[None, :] * np.array([1.0, 2.0, 0.5])[:, None])  # (3, 40, 4)
    smooth = quat.mul(rand_quat(rng, (3, 1)), smooth)
    flips = rng.choice([-1.0, 1.0], size=(3, 40, 1))
    noisy = smooth * flips
    if axis == 0:
        smooth, noisy = np.swapaxes(smooth, 0, 1), np.swapaxes(noisy, 0, 1)
    out = np_(quat.unroll(to(backend, noisy), axis=axis))
    assert out.shape == noisy.shape
    out_m = np.moveaxis(out, axis, 0)
    sm_m = np.moveaxis(smooth, axis, 0)
    nz_m = np.moveaxis(noisy, axis, 0)
    assert ((out_m[1:] * out_m[:-1]).sum(-1) > 0).all()
    np.testing.assert_array_equal(out_m[0], nz_m[0])  # the first frame keeps its sign
    sign = np.sign((out_m * sm_m).sum(-1, keepdims=True))
    assert (sign == sign[:1]).all()  # one global sign per sequence
    np.testing.assert_allclose(out_m, sm_m * sign, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_angle_between(backend, rng):
    a = rand_quat(rng, (2, 3))
    axis = rng.normal(size=(2, 3, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    ang = rng.uniform(0, math.pi, size=(2, 3))
    b = quat.mul(a, quat.from_axis_angle(axis, ang))
    A, B = to(backend, a), to(backend, b)
    np.testing.assert_allclose(np_(quat.angle_between(A, B)), ang, atol=1e-7)
    np.testing.assert_allclose(np_(quat.angle_between(B, A)), ang, atol=1e-7)
    np.testing.assert_allclose(np_(quat.angle_between(A, -B)), ang, atol=1e-7)  # q and -q: same rotation
    np.testing.assert_allclose(np_(quat.angle_between(A, A)), 0, atol=1e-7)
    np.testing.assert_allclose(quat.angle_between(axis_angle(X, 0), axis_angle(X, 270)), math.pi / 2, atol=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_yaw_keeps_heading(backend, rng):
    heading = rng.uniform(-3, 3, size=(2, 3))
    pitch = rng.uniform(-0.5, 0.5, size=(2, 3))
    q = quat.mul(quat.from_axis_angle(Y, heading), quat.from_axis_angle(X, pitch))
    y = np_(quat.yaw(to(backend, q)))
    assert_same_rotation(y, quat.from_axis_angle(Y, heading), atol=1e-12)


# --- numpy and torch agree; gradients ----------------------------------------------------------------------------

def test_numpy_and_torch_agree(rng):
    q, r = rand_quat(rng, (2, 3)), rand_quat(rng, (2, 3))
    v = rng.normal(size=(2, 3, 3))
    d = rng.normal(size=(2, 3, 6))
    e = rng.uniform(-3, 3, size=(2, 3, 3))
    T = lambda x: torch.tensor(x, dtype=torch.float64)  # noqa: E731
    cases = [
        (quat.mul, (q, r)), (quat.inv, (q,)), (quat.mul_vec, (q, v)), (quat.to_matrix, (q,)),
        (quat.from_matrix, (quat.to_matrix(q),)), (quat.to_6d, (q,)), (quat.from_6d, (d,)),
        (quat.orthonormalize_6d, (d,)), (quat.matrix_from_6d, (d,)), (quat.between, (v, d[..., :3])),
        (quat.angle_between, (q, r)), (quat.normalize, (v,)), (quat.cross, (v, d[..., 3:])), (quat.yaw, (q,)),
        (lambda a: quat.from_euler(a, "ZXY"), (e,)), (lambda a: quat.from_euler(a, "YXZ"), (e,)),
        (lambda a, b: quat.slerp(a, b, 0.3), (q, r)), (lambda a: quat.unroll(a, 1), (q,)),
    ]
    for fn, args in cases:
        out_np = fn(*args)
        out_t = fn(*[T(a) for a in args])
        assert isinstance(out_np, np.ndarray) and isinstance(out_t, torch.Tensor), fn
        assert out_t.dtype == torch.float64, fn
        np.testing.assert_allclose(out_t.numpy(), out_np, atol=1e-12, err_msg=str(fn))


def test_torch_gradients_flow(rng):
    d = torch.tensor(rng.normal(size=(2, 3, 6)), dtype=torch.float64, requires_grad=True)
    v = torch.tensor(rng.normal(size=(2, 3, 3)), dtype=torch.float64, requires_grad=True)
    out = quat.mul_vec(quat.from_6d(d), v)
    (out ** 2).sum().backward()
    for t in (d, v):
        assert t.grad is not None and torch.isfinite(t.grad).all() and t.grad.abs().sum() > 0
    # a loss through from_6d is differentiable w.r.t. the 6D: check it numerically
    target = torch.tensor(rng.normal(size=(2, 3, 3)), dtype=torch.float64)

    def loss(x):
        return ((quat.mul_vec(quat.from_6d(x), v.detach()) - target) ** 2).sum()

    assert torch.autograd.gradcheck(loss, (d.detach().clone().requires_grad_(True),), eps=1e-6, atol=1e-5)


def test_torch_gradients_at_identity_and_exact_6d():
    # the exact 6D of the identity (the point a network is often initialised at) must give finite gradients
    d = torch.tensor([[1.0, 0, 0, 0, 1, 0]], dtype=torch.float64, requires_grad=True)
    v = torch.tensor([[0.3, -1.0, 2.0]], dtype=torch.float64)
    quat.mul_vec(quat.from_6d(d), v).sum().backward()
    assert torch.isfinite(d.grad).all()
    q = torch.tensor(quat.identity((1,)), requires_grad=True)
    quat.to_6d(q).sum().backward()
    assert torch.isfinite(q.grad).all()


def test_torch_gradients_finite_at_equal_rotations(rng):
    """slerp and angle_between of equal (or sign-flipped) rotations: the value is exact, the gradient finite."""
    q = torch.tensor(rand_quat(rng, (5,)), requires_grad=True)
    target = q.detach().clone()
    for b in (target, -target):
        quat.angle_between(q, b).sum().backward()
        assert torch.isfinite(q.grad).all()
        q.grad = None
        quat.slerp(q, b, 0.3).sum().backward()
        assert torch.isfinite(q.grad).all()
        q.grad = None
    assert quat.angle_between(q, target).max() < 1e-12
    # and angle_between as a loss pulls towards the target from nearby
    p = torch.tensor(quat.mul(rand_quat(rng, (5,)) * 0 + axis_angle(X, 10.0), target.numpy()), requires_grad=True)
    quat.angle_between(p, target).sum().backward()
    assert torch.isfinite(p.grad).all() and p.grad.abs().sum() > 0


def test_angle_between_resolves_small_angles():
    q = rand_quat(np.random.default_rng(0), (4,))
    for ang in (1e-9, 1e-7, 1e-4):
        b = quat.mul(q, axis_angle(Y, np.rad2deg(ang)))
        np.testing.assert_allclose(quat.angle_between(q, b), ang, rtol=1e-6)


@pytest.mark.parametrize("backend", BACKENDS)
def test_unroll_of_a_single_frame_is_that_frame(backend, rng):
    q = rand_quat(rng, (1, 5))
    np.testing.assert_array_equal(np_(quat.unroll(to(backend, q), axis=0)), q)
