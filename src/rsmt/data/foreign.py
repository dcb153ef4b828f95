"""Clips of any humanoid skeleton for the engine: retargeted onto the model's skeleton on the way in, and the result
retargeted back onto the clip's own skeleton on the way out (``docs/retarget.md``).

:func:`load_clip_for` is what the commands call for every context, target and style clip; :func:`to_model` and
:class:`Foreign` are the same for :class:`~rsmt.motion.Motion` objects (``Transition.generate`` with a context of
another skeleton). A clip already on the model's skeleton passes through untouched.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from rsmt.data.clips import load_clip
from rsmt.motion.bvh import BvhFile, motion_into_template, read_bvh
from rsmt.motion.humanoid import HumanoidMap, find_roles, humanoid_of
from rsmt.motion.motion import Motion
from rsmt.motion.retarget import Retargeter
from rsmt.motion.skeleton import Skeleton
from rsmt.motion.spec import SkeletonSpec


@dataclass
class Foreign:
    """How one clip's skeleton maps to the model's: ``into`` (clip → model) and ``back`` (model → clip)."""

    into: Retargeter
    back: Retargeter
    bvh: BvhFile | None = None  # the clip's file, whose hierarchy, channels and units the output takes

    def to_clip(self, motion: Motion, fps: float | None = None) -> Motion:
        """A motion of the model's skeleton on the clip's skeleton (re-rooted at its pelvis), at ``fps`` (default:
        the clip file's rate, else the motion's)."""
        rate = fps or (self.bvh.fps if self.bvh is not None else motion.fps)
        return self.back.apply(motion.resample(rate))

    def to_file(self, motion: Motion) -> BvhFile:
        """A motion of the model's skeleton as a file in the clip's hierarchy, channel layout, units and rate."""
        return motion_into_template(self.bvh, self.to_clip(motion))


def model_roles(skeleton: Skeleton) -> HumanoidMap:
    return find_roles(skeleton, None, None, "the model's skeleton")


_REFERENCES: dict[tuple, Motion | None] = {}


def model_reference(skeleton: Skeleton) -> Motion | None:
    """A clip of the model's skeleton (the first bundled sample clip that has it), whose upright frames give the
    retargeting its twist per joint; None when no bundled clip has this skeleton (the rest poses are used then)."""
    key = tuple(skeleton.names)
    if key not in _REFERENCES:
        from rsmt.assets import samples_dir

        _REFERENCES[key] = None
        for path in sorted(samples_dir().glob("*.bvh")):
            bvh = read_bvh(path)
            if skeleton.names[0] in bvh.names:
                motion = bvh.to_motion(root=skeleton.names[0])
                if motion.skeleton.names == skeleton.names:
                    _REFERENCES[key] = motion
                    break
    return _REFERENCES[key]


def between_model(roles: HumanoidMap, clip: Motion, skeleton: Skeleton) -> tuple[Retargeter, Retargeter]:
    """(clip → model, model → clip) retargeters for a clip's skeleton."""
    model = model_roles(skeleton)
    ref = model_reference(skeleton)
    back = Retargeter.between(model, roles, src_ref=ref, dst_ref=clip)
    back.keep_above_floor = True  # generated feet that dig into the floor stay on the clip's
    return Retargeter.between(roles, model, src_ref=clip, dst_ref=ref), back


def _fits(motion_names: list[str], skeleton: Skeleton) -> bool:
    return motion_names == skeleton.names


def to_model(motion: Motion, skeleton: Skeleton, given: dict[str, str] | None = None,
             what: str = "clip") -> tuple[Motion, Foreign | None]:
    """``motion`` on the model's ``skeleton`` (same frames and rate), and the way back (None when it already is
    on that skeleton). The motion must be rooted at its pelvis (``BvhFile.to_motion(root=...)``)."""
    if _fits(motion.skeleton.names, skeleton):
        return motion, None
    pose = motion.slice(0, 1).positions()[0]
    roles = find_roles(motion.skeleton, pose, given, what)
    if roles.joints["hips"] != 0:
        from rsmt.motion.humanoid import RetargetError

        raise RetargetError(f"{what}: its root {motion.skeleton.names[0]!r} is not its pelvis "
                            f"{roles.name('hips')!r}: load it with to_motion(root={roles.name('hips')!r})")
    foreign = Foreign(*between_model(roles, motion, skeleton))
    return foreign.into.apply(motion).with_meta(**motion.meta, retargeted_from=motion.meta.get("name", what)), foreign


def load_clip_for(skeleton: Skeleton, spec: SkeletonSpec, path: str | Path | BvhFile, what: str,
                  given: dict[str, str] | None = None) -> tuple[BvhFile, Motion, Foreign | None]:
    """(file, motion on the model's skeleton at the file's rate, way back or None) of a clip of any humanoid
    skeleton (a path, or a file already read, e.g. an upload): the one clip loader of the commands, the studio and
    the judges. ``skeleton`` / ``spec``: the model's skeleton and description; a file of the model's own skeleton is
    re-rooted at the description's root and loaded by :func:`rsmt.data.clips.load_clip`, any other humanoid skeleton
    is retargeted (``given``: joint roles by hand, ``--map``), and the way back writes a result in its own skeleton."""
    bvh = path if isinstance(path, BvhFile) else read_bvh(path)
    path = Path(bvh.path or what)
    if spec.root in bvh.names:
        motion = bvh.to_motion(root=spec.root)
        if _fits(motion.skeleton.names, skeleton):
            motion, _ = load_clip(bvh, spec=spec)
            return bvh, motion.with_meta(name=path.stem), None
    roles, motion = humanoid_of(bvh, given, f"{path}: {what}")
    foreign = Foreign(*between_model(roles, motion, skeleton), bvh)
    return bvh, foreign.into.apply(motion).with_meta(name=path.stem, retargeted_from=str(path)), foreign
