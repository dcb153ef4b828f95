"""glTF 2.0 out: a clip (a :class:`~rsmt.motion.bvh.BvhFile` or a :class:`~rsmt.motion.motion.Motion`) as a skeleton
animation that three.js, Blender and the game engines import, written with ``pygltflib``.

What the file holds:

- one node per joint, named as the clip names it, with the clip's hierarchy; each node's translation is the joint's
  rest offset (its BVH position channels where it has constant ones), rotation identity: the rest pose is the clip's
  rest pose (its T-pose or whatever its OFFSETs describe);
- a skin over those nodes (no mesh: a skeleton-only skin is valid glTF) with ``inverseBindMatrices`` (the inverse of
  each joint's world transform in the rest pose) and ``skeleton`` the root, so that importers build an armature;
- one animation: a rotation channel per joint (every joint with rotation channels) and a translation channel per
  joint whose translation moves (the root; any joint whose position channels change), sampled at the clip's frame
  times (``i / fps``), LINEAR interpolation; quaternions are kept in one hemisphere from frame to frame;
- units: glTF is metres, so every translation is converted from the clip's units. ``units=None`` guesses them from
  the body's standing height (:func:`rsmt.motion.retarget.guess_units`: Bandai-Namco's and 100STYLE's clips are
  centimetres; CMU's are its 1/0.45-inch units); the factor is recorded in ``asset.extras``.

``.glb`` writes one binary file, ``.gltf`` one JSON file with the buffer embedded as a data URI. Written atomically
(:func:`rsmt.io.atomic_path`): the file appears complete or not at all.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rsmt.errors import RsmtError
from rsmt.motion import quat

SUFFIXES = (".glb", ".gltf")
# metres per unit of each unit name rsmt.motion.retarget.guess_units gives; "units" is CMU's 1/0.45 inch, the one
# common motion-capture convention it cannot name (the ASF skeletons' ":units length 0.45")
METRES_PER = {"m": 1.0, "cm": 0.01, "mm": 0.001, "inches": 0.0254, "cmu": 0.0254 / 0.45}
# CMU-unit bodies stand about 30 units tall (1.7 m at 5.64 cm a unit); the range guess_units leaves unnamed
CMU_HEIGHT = (17.0, 45.0)


@dataclass
class Animation:
    """A clip as the writer reads it: per-joint local rotations (F, J, 4) (w, x, y, z) and translations (F, J, 3) in
    the clip's units, with the hierarchy."""

    names: list[str]
    parents: np.ndarray
    rotations: np.ndarray
    translations: np.ndarray
    fps: float


def is_gltf(path: str | os.PathLike) -> bool:
    """Whether an output path asks for glTF (``.glb`` or ``.gltf``)."""
    return Path(path).suffix.lower() in SUFFIXES


def animation_of(clip) -> Animation:
    """The :class:`Animation` of a BvhFile (position channels honoured on every joint that has them, as BVH means
    them) or of a Motion (the root's positions, the other joints at their offsets)."""
    from rsmt.motion.bvh import BvhFile

    if isinstance(clip, BvhFile):
        full = clip.to_motion()  # every joint below the file's root, in file order: their local rotations
        trans = np.stack([clip._translation(j) for j in range(len(clip.names))], axis=1)
        return Animation(list(clip.names), clip.parents.copy(), full.rotations, trans, clip.fps)
    sk = clip.skeleton
    trans = np.broadcast_to(sk.offsets, (clip.num_frames, sk.num_joints, 3)).copy()
    trans[:, 0] = clip.root_positions
    return Animation(list(sk.names), sk.parents.copy(), np.asarray(clip.rotations, np.float64), trans, clip.fps)


def metres_per_unit(clip, units: str | float | None = None) -> tuple[float, str]:
    """(metres per clip unit, how it was found) for ``units`` (a name of :data:`METRES_PER`, metres per unit as a
    number, or None: guessed from the body's standing height). A one-line RsmtError when it cannot be told."""
    if isinstance(units, (int, float)) and not isinstance(units, bool):
        if not np.isfinite(units) or units <= 0:
            raise RsmtError(f"glTF units: metres per unit must be a positive number, got {units}")
        return float(units), f"{units:g} m per unit"
    if units is not None:
        if units not in METRES_PER:
            raise RsmtError(f"glTF units {units!r}: expected one of {', '.join(METRES_PER)} or metres per unit")
        return METRES_PER[units], units
    from rsmt.motion.bvh import BvhFile
    from rsmt.motion.humanoid import body_height, find_roles, guess_units

    motion = clip.to_motion() if isinstance(clip, BvhFile) else clip
    try:
        roles = find_roles(motion.skeleton, motion.slice(0, 1).positions()[0], None, "clip")
        height = body_height(roles)
    except RsmtError as e:
        raise RsmtError(f"glTF out: cannot tell the clip's units from its skeleton ({e}); give them (units=)") from None
    name = guess_units(height)
    if name == "units" and CMU_HEIGHT[0] <= height <= CMU_HEIGHT[1]:
        name = "cmu"
    if name not in METRES_PER:
        raise RsmtError(f"glTF out: a body {height:.3g} units tall fits no known unit (cm, m, mm, inches, CMU's); "
                        f"give them (units=)")
    return METRES_PER[name], f"{name}, guessed from the body's height ({height:.3g} {name})"


def _continuous(q: np.ndarray) -> np.ndarray:
    """(F, 4) quaternions with each frame in the previous one's hemisphere (interpolation takes the short way)."""
    q = q.copy()
    for i in range(1, len(q)):
        if np.dot(q[i], q[i - 1]) < 0:
            q[i] = -q[i]
    return q


def _world_rest(parents, rest: np.ndarray) -> np.ndarray:
    """(J, 3) world positions of the rest pose (identity rotations): the sums of the offsets up the chain."""
    world = np.zeros_like(rest)
    for j, p in enumerate(parents):
        world[j] = rest[j] + (world[p] if p >= 0 else 0.0)
    return world


def build_gltf(clip, units: str | float | None = None, moving_eps: float = 1e-9):
    """The :class:`pygltflib.GLTF2` of ``clip`` (its buffer as a binary blob) and the units note."""
    import pygltflib as g

    anim = animation_of(clip)
    scale, how = metres_per_unit(clip, units)
    names, parents = anim.names, [int(p) for p in anim.parents]
    J, F = len(names), anim.rotations.shape[0]
    if parents[0] != -1 or any(p < 0 for p in parents[1:]):
        raise RsmtError("glTF out: joint 0 must be the only root")
    if F < 1:
        raise RsmtError("glTF out: the clip has no frames")
    trans = anim.translations * scale
    rest = trans[0].copy()
    moving = [j for j in range(J) if np.abs(trans[:, j] - rest[j]).max() > moving_eps * max(1.0, np.abs(rest[j]).max())]
    if 0 not in moving:
        moving.insert(0, 0)  # the root always gets a translation channel (its track, even when it stands still)
    rotated = list(range(J))

    blob = bytearray()
    views, accessors = [], []

    def add(array: np.ndarray, kind: str, minmax: bool = False, target: int | None = None) -> int:
        data = np.ascontiguousarray(array, dtype=np.float32)
        while len(blob) % 4:
            blob.append(0)
        views.append(g.BufferView(buffer=0, byteOffset=len(blob), byteLength=data.nbytes, target=target))
        blob.extend(data.tobytes())
        count = data.shape[0]
        acc = g.Accessor(bufferView=len(views) - 1, componentType=g.FLOAT, count=count, type=kind)
        if minmax:
            flat = data.reshape(count, -1)
            acc.min, acc.max = flat.min(0).tolist(), flat.max(0).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    times = add(np.arange(F, dtype=np.float64) / anim.fps, g.SCALAR, minmax=True)
    world = _world_rest(parents, rest)
    ibm = np.tile(np.eye(4), (J, 1, 1))
    ibm[:, :3, 3] = -world  # rest world transforms are pure translations
    ibm_acc = add(ibm.transpose(0, 2, 1).reshape(J, 16), g.MAT4)  # glTF matrices are column-major

    children = [[c for c in range(J) if parents[c] == j] for j in range(J)]
    nodes = [g.Node(name=names[j], translation=[float(v) for v in rest[j]], children=children[j] or None)
             for j in range(J)]
    samplers, channels = [], []
    for j in moving:
        samplers.append(g.AnimationSampler(input=times, output=add(trans[:, j], g.VEC3), interpolation=g.LINEAR))
        channels.append(g.AnimationChannel(sampler=len(samplers) - 1,
                                           target=g.AnimationChannelTarget(node=j, path=g.TRANSLATION)))
    for j in rotated:
        q = _continuous(quat.normalize(anim.rotations[:, j]))
        samplers.append(g.AnimationSampler(input=times, output=add(q[:, [1, 2, 3, 0]], g.VEC4),
                                           interpolation=g.LINEAR))
        channels.append(g.AnimationChannel(sampler=len(samplers) - 1,
                                           target=g.AnimationChannelTarget(node=j, path=g.ROTATION)))
    note = f"translations in metres, converted from the clip's units ({how}; x{scale:g})"
    gltf = g.GLTF2(
        asset=g.Asset(version="2.0", generator="rsmt", extras={"units": note, "fps": anim.fps, "frames": F}),
        scene=0, scenes=[g.Scene(nodes=[0])], nodes=nodes,
        skins=[g.Skin(name="skeleton", joints=list(range(J)), skeleton=0, inverseBindMatrices=ibm_acc)],
        animations=[g.Animation(name="transition", samplers=samplers, channels=channels)],
        accessors=accessors, bufferViews=views, buffers=[g.Buffer(byteLength=len(blob))])
    gltf.set_binary_blob(bytes(blob))
    return gltf, note


def write_gltf(path: str | os.PathLike, clip, units: str | float | None = None) -> str:
    """Write ``clip`` (a BvhFile or a Motion) as glTF 2.0 to ``path`` (``.glb`` binary, ``.gltf`` JSON with the
    buffer embedded), atomically; returns the units note (for a command's message)."""
    import pygltflib as g

    from rsmt.io import atomic_path

    p = Path(path)
    if p.suffix.lower() not in SUFFIXES:
        raise RsmtError(f"{p}: a glTF output must end in .glb or .gltf")
    gltf, note = build_gltf(clip, units)
    with atomic_path(p) as tmp:
        if p.suffix.lower() == ".glb":
            gltf.save_binary(str(tmp))
        else:
            gltf.convert_buffers(g.BufferFormat.DATAURI)
            gltf.save_json(str(tmp))
    return note
