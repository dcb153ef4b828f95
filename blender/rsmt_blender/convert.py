"""Blender pose bones <-> rsmt clips, in numpy (no bpy here: the operator reads and writes Blender's data).

Blender keeps, per bone, its rest matrix in armature space (``bone.matrix_local``, 4x4: the head and the bone's
axes) and, per frame, the pose relative to that rest (``pose_bone.matrix_basis``: location, rotation). A BVH joint
has an identity rest orientation and a local rotation relative to its parent. With ``R_j`` the rest rotation and
``M_j`` the posed armature-space matrix (``M_j = M_parent @ rest_parent^-1 @ rest_j @ basis_j``), the joint's
global rotation in the BVH's sense is ``G_j = A @ M_j.rot @ R_j^-1 @ A^-1`` and its position ``A @ M_j.translation``,
where ``A`` turns the armature's space into a Y-up one: ``A = C @ object_rotation`` with ``C`` Blender's Z-up to
Y-up (x, y, z) -> (x, z, -y). Blender's BVH importer puts the inverse of ``C`` on the armature object, so for an
imported BVH ``A`` is the identity and the numbers are the file's own (its units times the importer's scale).
"""

from __future__ import annotations

import numpy as np

# Blender's world (Z up, -Y forward) to a Y-up frame (the BVH importer's default axes, -Z forward): (x, z, -y)
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def topological(parents: list[int]) -> list[int]:
    """Bone indices ordered parents first."""
    order, seen = [], set()

    def visit(j):
        if j in seen:
            return
        if parents[j] >= 0:
            visit(parents[j])
        seen.add(j)
        order.append(j)

    for j in range(len(parents)):
        visit(j)
    return order


def axes_of(object_rotation) -> np.ndarray:
    """A: the armature's space to the Y-up space the model reads (3x3)."""
    r = np.asarray(object_rotation, dtype=np.float64)
    u, _, vt = np.linalg.svd(r)  # drop the object's scale and shear: the nearest rotation
    return Z_UP_TO_Y_UP @ (u @ vt)


def basis_matrices(locations, rotations_wxyz) -> np.ndarray:
    """(F, J, 4, 4) pose-bone basis matrices from locations (F, J, 3) and rotations (F, J, 4) as (w, x, y, z)."""
    from rsmt.motion import quat

    F, J = np.shape(locations)[:2]
    m = np.zeros((F, J, 4, 4))
    m[..., :3, :3] = quat.to_matrix(quat.normalize(np.asarray(rotations_wxyz, dtype=np.float64)))
    m[..., :3, 3] = locations
    m[..., 3, 3] = 1.0
    return m


def pose_matrices(rest, parents, basis) -> np.ndarray:
    """(F, J, 4, 4) armature-space pose matrices (``pose_bone.matrix``) by forward kinematics from the rest matrices
    (J, 4, 4), parents and basis matrices (F, J, 4, 4); constraints and drivers are not evaluated."""
    rest = np.asarray(rest, dtype=np.float64)
    inv_rest = np.linalg.inv(rest)
    out = np.zeros_like(basis)
    for j in topological(list(parents)):
        p = parents[j]
        if p < 0:
            out[:, j] = rest[j] @ basis[:, j]
        else:
            out[:, j] = out[:, p] @ (inv_rest[p] @ rest[j]) @ basis[:, j]
    return out


CHANNELS = ["Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"]


def to_bvh(names, parents, rest, tails, pose, axes, fps, name="armature"):
    """The armature as an rsmt BvhFile (every bone a joint, parents first, rest offsets from the bones' heads, every
    joint with position and rotation channels: a bone that moves, such as a pelvis below a static root bone, keeps
    its motion) from its armature-space pose matrices (F, J, 4, 4), in the Y-up space ``axes`` maps to."""
    from rsmt.motion import quat
    from rsmt.motion.bvh import BvhFile

    order = topological(list(parents))
    index = {j: k for k, j in enumerate(order)}
    rest = np.asarray(rest, dtype=np.float64)
    A = np.asarray(axes, dtype=np.float64)
    heads, R = rest[:, :3, 3], rest[:, :3, :3]
    g = A @ pose[..., :3, :3] @ np.swapaxes(R, -1, -2) @ A.T  # (F, J, 3, 3) global rotations, BVH sense
    g_q = quat.normalize(quat.from_matrix(g))
    pos = pose[..., :3, 3] @ A.T
    children = {p for p in parents if p >= 0}
    new_parents, offsets, end_sites, columns = [], [], {}, []
    for k, j in enumerate(order):
        p = parents[j]
        new_parents.append(index[p] if p >= 0 else -1)
        offsets.append(A @ (heads[j] - (heads[p] if p >= 0 else 0.0)))
        if p < 0:
            local, move = g_q[:, j], pos[:, j]
        else:
            local = quat.mul(quat.inv(g_q[:, p]), g_q[:, j])
            move = quat.mul_vec(quat.inv(g_q[:, p]), pos[:, j] - pos[:, p])
        euler = np.rad2deg(quat.to_euler(quat.normalize(local), "ZXY"))
        columns += [move, euler]
        if j not in children:
            end_sites[k] = A @ (np.asarray(tails[j], dtype=np.float64) - heads[j])
    return BvhFile([names[j] for j in order], np.array(new_parents), np.array(offsets),
                   [list(CHANNELS) for _ in order], end_sites, 1.0 / float(fps), np.concatenate(columns, axis=1),
                   name)


def to_basis(motion, names, parents, rest, pose, axes):
    """The pose-bone basis matrices (F, K, 4, 4) that put the bones ``motion`` names (a Motion of a part of the
    armature's joints in its Y-up space, root position global) where ``motion`` has them, with the bones above its
    root where ``pose`` (F, J, 4, 4: the armature's pose matrices at the same frames) has them. Returns (bone
    indices (K,), basis (F, K, 4, 4))."""
    from rsmt.motion import quat

    rest = np.asarray(rest, dtype=np.float64)
    A = np.asarray(axes, dtype=np.float64)
    g_rot, g_pos = motion.fk()
    F = motion.num_frames
    bones = [names.index(n) for n in motion.skeleton.names]
    desired = np.array(pose[:F], dtype=np.float64, copy=True)
    for k, j in enumerate(bones):
        m = np.zeros((F, 4, 4))
        m[:, :3, :3] = A.T @ quat.to_matrix(g_rot[:, k]) @ A @ rest[j, :3, :3]
        m[:, :3, 3] = g_pos[:, k] @ A  # A^-1 = A^T
        m[:, 3, 3] = 1.0
        desired[:, j] = m
    inv_rest = np.linalg.inv(rest)
    basis = np.zeros((F, len(bones), 4, 4))
    for k, j in enumerate(bones):
        p = parents[j]
        frame = rest[j] if p < 0 else desired[:, p] @ (inv_rest[p] @ rest[j])
        basis[:, k] = np.linalg.inv(frame) @ desired[:, j]
    return np.array(bones), basis


def basis_parts(basis):
    """(locations (..., 3), rotations (..., 4) as (w, x, y, z), sign-continuous along the first axis)."""
    from rsmt.motion import quat

    q = quat.normalize(quat.from_matrix(basis[..., :3, :3]))
    return basis[..., :3, 3], quat.unroll(q, 0)
