"""Quaternion and 6D rotation helpers, batched over leading dimensions, for numpy arrays and torch tensors alike.

Conventions (one source of truth, pinned by ``tests/test_quat.py``):

- A quaternion is ``(..., 4)`` laid out **(w, x, y, z)**, Hamilton product, unit norm, acting on column vectors:
  ``mul_vec(q, v)`` rotates ``v`` actively (``q v q*``). ``mul(a, b)`` applies ``b`` first, then ``a``.
- A rotation matrix is ``(..., 3, 3)`` acting on column vectors: ``to_matrix(q) @ v == mul_vec(q, v)``.
- The **6D** representation is ``(..., 6)``: the first two *columns* of the rotation matrix, concatenated
  (``[R[:, 0], R[:, 1]]``). The authors' library used rows; we use columns.
- Euler angles follow BVH: channel order ``"ZXY"`` means ``R = Rz @ Rx @ Ry`` (intrinsic rotations in the order the
  channels are listed), angles in degrees at the file boundary, radians here.

Every function takes numpy arrays or torch tensors and returns the same kind; torch functions are differentiable.
"""

from __future__ import annotations

import numpy as np

try:  # torch is a dependency, but keep the numpy half importable without it
    import torch
except ImportError:  # pragma: no cover
    torch = None


def _is_torch(x) -> bool:
    return torch is not None and isinstance(x, torch.Tensor)


def _xp(x):
    return torch if _is_torch(x) else np


def _stack(xs, axis=-1):
    return torch.stack(xs, dim=axis) if _is_torch(xs[0]) else np.stack(xs, axis=axis)


def _cat(xs, axis=-1):
    return torch.cat(xs, dim=axis) if _is_torch(xs[0]) else np.concatenate(xs, axis=axis)


def _dot(a, b):
    """(..., n), (..., n) -> (..., 1)"""
    return (a * b).sum(-1, keepdim=True) if _is_torch(a) else (a * b).sum(-1)[..., None]


def cross(a, b):
    """Cross product over the last axis, (..., 3) x (..., 3) -> (..., 3)."""
    if _is_torch(a) and _is_torch(b) and a.dtype == b.dtype:
        return torch.linalg.cross(*torch.broadcast_tensors(a, b), dim=-1)  # the same products in one kernel
    ax, ay, az = a[..., 0], a[..., 1], a[..., 2]
    bx, by, bz = b[..., 0], b[..., 1], b[..., 2]
    return _stack([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx])


def normalize(x, eps: float = 1e-8):
    """Unit length over the last axis."""
    return x / _xp(x).sqrt(_dot(x, x) + eps * eps)


def identity(shape=(), like=None):
    """Identity quaternions of the given leading shape (numpy unless ``like`` is a tensor)."""
    if _is_torch(like):
        q = torch.zeros(*shape, 4, dtype=like.dtype, device=like.device)
    else:
        q = np.zeros((*shape, 4))
    q[..., 0] = 1.0
    return q


def mul(a, b):
    """Hamilton product a ⊗ b: rotate by b, then by a."""
    aw, ax, ay, az = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bw, bx, by, bz = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return _stack([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ])


def inv(q):
    """Inverse (conjugate) of a unit quaternion."""
    return q * (q.new_tensor([1.0, -1.0, -1.0, -1.0]) if _is_torch(q) else np.array([1.0, -1.0, -1.0, -1.0]))


def inv_mul(a, b):
    """a⁻¹ ⊗ b."""
    return mul(inv(a), b)


def mul_vec(q, v):
    """Rotate vectors (..., 3) by unit quaternions (..., 4)."""
    w = q[..., :1]
    u = q[..., 1:]
    t = 2.0 * cross(u, v)
    return v + w * t + cross(u, t)


def inv_mul_vec(q, v):
    return mul_vec(inv(q), v)


def from_axis_angle(axis, angle):
    """axis (..., 3) unit, angle (...) radians -> (..., 4)."""
    xp = _xp(angle)
    half = angle[..., None] * 0.5
    return _cat([xp.cos(half), xp.sin(half) * axis])


def to_axis_angle(q):
    """(..., 4) -> axis (..., 3), angle (...) in [0, π]."""
    xp = _xp(q)
    q = q * xp.where(q[..., :1] < 0, -1.0, 1.0)  # shortest arc
    s = xp.sqrt(_dot(q[..., 1:], q[..., 1:]))[..., 0]
    angle = 2.0 * xp.arctan2(s, q[..., 0])
    axis = q[..., 1:] / (s[..., None] + 1e-12)
    return axis, angle


def angle_between(a, b):
    """Rotation angle (radians) of a⁻¹ ⊗ b: the geodesic distance between two rotations.

    Computed as 2·atan2(|vector part|, |w|) of a⁻¹ ⊗ b rather than 2·arccos(|a·b|): accurate near 0 (arccos cannot
    resolve angles below ~1e-8) and with finite torch gradients when a == b (arccos' is infinite at 1).
    """
    xp = _xp(a)
    r = inv_mul(a, b)
    s = xp.sqrt(_dot(r[..., 1:], r[..., 1:])[..., 0] + 1e-30)
    return 2.0 * xp.arctan2(s, xp.abs(r[..., 0]))


def to_matrix(q):
    """(..., 4) -> (..., 3, 3)."""
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    rows = [
        _stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)]),
        _stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)]),
        _stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]),
    ]
    return _stack(rows, axis=-2)


def from_matrix(m):
    """(..., 3, 3) rotation matrices -> (..., 4) unit quaternions with w >= 0 (Shepperd's method, branch-free)."""
    xp = _xp(m)
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    # Four candidate solutions; keep the numerically safest (largest denominator) per element.
    cands = _stack([
        _stack([1 + m00 + m11 + m22, m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]]),
        _stack([m[..., 2, 1] - m[..., 1, 2], 1 + m00 - m11 - m22, m[..., 1, 0] + m[..., 0, 1], m[..., 0, 2] + m[..., 2, 0]]),
        _stack([m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] + m[..., 0, 1], 1 - m00 + m11 - m22, m[..., 2, 1] + m[..., 1, 2]]),
        _stack([m[..., 1, 0] - m[..., 0, 1], m[..., 0, 2] + m[..., 2, 0], m[..., 2, 1] + m[..., 1, 2], 1 - m00 - m11 + m22]),
    ], axis=-2)  # (..., 4 candidates, 4)
    diag = _stack([1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22])
    best = diag.argmax(-1)
    if _is_torch(m):
        q = torch.gather(cands, -2, best[..., None, None].expand(*best.shape, 1, 4))[..., 0, :]
    else:
        q = np.take_along_axis(cands, best[..., None, None], axis=-2)[..., 0, :]
    q = normalize(q)
    return q * xp.where(q[..., :1] < 0, -1.0, 1.0)


def to_6d(q):
    """(..., 4) -> (..., 6): first two columns of the rotation matrix."""
    m = to_matrix(q)
    return _cat([m[..., :, 0], m[..., :, 1]])


def gram_schmidt(a, b, unit=normalize):
    """The 6D representation's two columns a, b (..., 3) -> orthonormal a', b': a' = a / |a|, b' the unit part of b
    orthogonal to a'. The one Gram-Schmidt of the package (rotation matrices, 6D projection, the engine's world
    pose, the exported graph); ``unit`` makes a vector unit length (:func:`normalize`; the exported graph passes a
    form with fewer graph operations)."""
    a = unit(a)
    return a, unit(b - _dot(a, b) * a)


def matrix_from_6d(d):
    """(..., 6) -> (..., 3, 3) by Gram-Schmidt on the two columns (the 6D need not be orthonormal)."""
    a, b = gram_schmidt(d[..., :3], d[..., 3:])
    return _stack([a, b, cross(a, b)], axis=-1)


def from_6d(d):
    """(..., 6) -> (..., 4)."""
    return from_matrix(matrix_from_6d(d))


def orthonormalize_6d(d):
    """Project an arbitrary 6D vector back onto a valid rotation's 6D (the first two columns of
    :func:`matrix_from_6d`, without building the third)."""
    return _cat(list(gram_schmidt(d[..., :3], d[..., 3:])))


_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}


def from_euler(angles, order: str):
    """Euler angles (..., 3) in radians, listed in ``order`` (e.g. "ZXY"), -> (..., 4) with R = R_0 R_1 R_2."""
    q = None
    for i, ax in enumerate(order.upper()):
        axis = angles.new_tensor(_AXES[ax]) if _is_torch(angles) else np.array(_AXES[ax])
        qi = from_axis_angle(axis, angles[..., i])
        q = qi if q is None else mul(q, qi)
    return q


def to_euler(q, order: str):
    """(..., 4) -> Euler angles (..., 3) in radians, listed in ``order`` (numpy; uses scipy's intrinsic convention;
    without scipy, as in the torch-free runtime's install, :func:`to_euler_numpy`)."""
    try:
        from scipy.spatial.transform import Rotation
    except ImportError:
        return to_euler_numpy(q, order)

    qn = np.asarray(q, dtype=np.float64)
    shape = qn.shape[:-1]
    r = Rotation.from_quat(qn.reshape(-1, 4)[:, [1, 2, 3, 0]])
    return r.as_euler(order.upper()).reshape(*shape, 3)


def to_euler_numpy(q, order: str):
    """:func:`to_euler` in numpy alone: intrinsic Tait-Bryan angles (a, b, c) with R = R_A(a) R_B(b) R_C(c) for
    ``order`` = "ABC", b in [-π/2, π/2]; at gimbal lock (|sin b| = 1) c = 0, as scipy sets it."""
    qn = np.asarray(q, dtype=np.float64)
    shape = qn.shape[:-1]
    m = to_matrix(normalize(qn.reshape(-1, 4)))
    i, j, k = ("XYZ".index(a) for a in order.upper())
    s = 1.0 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1.0  # the axes' parity
    sb = np.clip(s * m[:, i, k], -1.0, 1.0)
    lock = np.abs(sb) > 1 - 1e-12
    a = np.where(lock, np.arctan2(np.sign(sb) * m[:, j, i], m[:, j, j]), np.arctan2(-s * m[:, j, k], m[:, k, k]))
    c = np.where(lock, 0.0, np.arctan2(-s * m[:, i, j], m[:, i, i]))
    return np.stack([a, np.arcsin(sb), c], -1).reshape(*shape, 3)


def between(a, b):
    """Shortest-arc rotation taking direction a (..., 3) onto direction b (..., 3)."""
    xp = _xp(a)
    a = normalize(a)
    b = normalize(b)
    w = 1.0 + _dot(a, b)
    axis = cross(a, b)
    # Antiparallel vectors: any axis orthogonal to a works; pick one that is not parallel to a.
    anti = w[..., 0] < 1e-6
    if bool(anti.any()):
        ref = xp.where(xp.abs(a[..., :1]) < 0.9, a * 0 + _unit_x(a), a * 0 + _unit_y(a))
        axis = xp.where(anti[..., None], normalize(cross(a, ref)), axis)
        w = xp.where(anti[..., None], w * 0, w)
    return normalize(_cat([w, axis]))


def _unit_x(like):
    return like.new_tensor([1.0, 0.0, 0.0]) if _is_torch(like) else np.array([1.0, 0.0, 0.0])


def _unit_y(like):
    return like.new_tensor([0.0, 1.0, 0.0]) if _is_torch(like) else np.array([0.0, 1.0, 0.0])


def slerp(a, b, t):
    """Spherical interpolation from a (t=0) to b (t=1) along the shortest arc; t broadcasts as (...,) or (..., 1)."""
    xp = _xp(a)
    if not hasattr(t, "shape") or t.ndim < a.ndim:
        t = (t if hasattr(t, "shape") else (a.new_tensor(t) if _is_torch(a) else np.asarray(t, dtype=np.float64)))[..., None]
    d = _dot(a, b)
    b = xp.where(d < 0, -b, b)
    d = xp.abs(d)
    # nearly equal: lerp; keep arccos away from 1 there, or torch's gradient is NaN (arccos' is infinite at 1)
    near = d > 1.0 - 1e-9
    theta = xp.arccos(xp.where(near, d * 0 + 0.5, xp.clip(d, -1.0, 1.0)))
    sin_t = xp.sin(theta)
    wa = xp.where(near, 1.0 - t, xp.sin((1.0 - t) * theta) / sin_t)
    wb = xp.where(near, t, xp.sin(t * theta) / sin_t)
    return normalize(wa * a + wb * b)


def unroll(q, axis: int = 0):
    """Make a quaternion sequence sign-continuous along ``axis`` (no q → −q flips between neighbours)."""
    xp = _xp(q)
    q = xp.moveaxis(q, axis, 0)
    d = (q[1:] * q[:-1]).sum(-1)
    flips = (d < 0)
    first = q[:1, ..., 0] * 0 + 1  # the first frame keeps its sign (also when it is the only one)
    if _is_torch(q):
        sign = torch.cat([first, 1 - 2 * (torch.cumsum(flips.long(), 0) % 2).to(q.dtype)])
    else:
        sign = np.concatenate([first, 1 - 2 * (np.cumsum(flips, 0) % 2).astype(q.dtype)])
    return xp.moveaxis(q * sign[..., None], 0, axis)


def yaw(q):
    """Rotation about +Y only (the heading) closest to q's forward (+Z) direction, (..., 4)."""
    xp = _xp(q)
    fwd = mul_vec(q, _unit_z(q) + q[..., 1:] * 0)
    ang = xp.arctan2(fwd[..., 0], fwd[..., 2])
    return from_axis_angle(_unit_y(q) + q[..., 1:] * 0, ang)


def _unit_z(like):
    return like.new_tensor([0.0, 0.0, 1.0]) if _is_torch(like) else np.array([0.0, 0.0, 1.0])
