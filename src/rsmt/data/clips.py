"""The clip loader: a BVH clip -> ``(Motion, bound skeleton spec)``, the one way every command and module reads a clip.

The skeleton description decides the root: Bandai-Namco files have a static ``joint_Root`` above ``Hips``, which the
loaded motion drops. It is, in order: the given ``spec``; the named ``dataset``'s (a registered source of
:mod:`rsmt.data.sources`, or a bundled description); the first registered description that fits the file
(:func:`~rsmt.motion.spec.guess_spec`); with ``generic``, a description from the file's own left/right joint names
(:func:`~rsmt.motion.spec.generic_spec`; the spec is None when there are no such names). Otherwise a SkeletonError.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Callable

from rsmt.data import registry
from rsmt.data.sources import ClipSource
from rsmt.errors import DataError, SkeletonError
from rsmt.motion.bvh import BvhFile, read_bvh
from rsmt.motion.motion import Motion
from rsmt.motion.spec import BoundSpec, SkeletonSpec, generic_spec, guess_spec


def dataset_spec(dataset: str) -> SkeletonSpec:
    """The skeleton description of a registered dataset source, or the bundled description of that name."""
    if dataset in registry.names():
        return registry.get(dataset).spec()
    return SkeletonSpec.load(dataset)


def load_clip(clip: str | Path | BvhFile | ClipSource, dataset: str | None = None, *, fps: float | None = None,
              spec: SkeletonSpec | None = None, generic: bool = False,
              check: Callable[[Motion], None] | None = None) -> tuple[Motion, BoundSpec | None]:
    """A BVH clip on its skeleton description's root, and that description bound to the clip's skeleton.

    ``clip``: a path, a BVH file already read, or a dataset's :class:`~rsmt.data.ClipSource` (its frame range
    is cut from the file, its labels go into ``meta`` with ``augmentation="none"``); otherwise ``meta["name"]`` is the
    file's stem. ``dataset`` / ``spec`` / ``generic``: which description (see the module). ``fps``: resample to it
    (default: the file's own rate). ``check``: called with the motion before the description is bound (a caller's own
    skeleton check, e.g. against a checkpoint, with its own message).
    """
    src = clip if isinstance(clip, ClipSource) else None
    if isinstance(clip, BvhFile):
        bvh, path = clip, clip.path
    else:
        path = src.path if src is not None else clip
        bvh = read_bvh(path)
    if src is not None and src.frames is not None:
        a, b = src.frames
        if not 0 <= a < b <= bvh.num_frames:
            raise DataError(f"{src.path}: frame cut {a}:{b} is outside the clip's {bvh.num_frames} frames")
        bvh = dataclasses.replace(bvh, motion=bvh.motion[a:b])
    if spec is None:
        spec = dataset_spec(dataset) if dataset else guess_spec(bvh, registry.skeletons())
    if spec is None:
        if not generic:
            raise SkeletonError(f"{path}: skeleton matches none of the bundled descriptions "
                                f"({', '.join(registry.skeleton_names())})")
        motion = bvh.to_motion()
        spec = generic_spec(motion.skeleton.names)
    else:
        motion = bvh.to_motion(root=spec.root)
    if fps is not None:
        motion = motion.resample(fps)
    if src is not None:
        motion = motion.with_meta(name=src.name, style=src.style, content=src.content, split=src.split,
                                  augmentation="none")
    else:
        motion.meta.setdefault("name", Path(path).stem)
    if check is not None:
        check(motion)
    return motion, (spec.bind(motion.skeleton) if spec is not None else None)
