"""Skeleton spec: what a skeleton's joints *mean* (root, hips, feet, left/right pairs, rotation- vs position-represented),
from the file's skeleton plus a small per-dataset description (``rsmt/data/skeletons/*.json``). Also mirroring and the
facing direction, which need that meaning.

Facing convention (pinned by tests): ``facing = normalize(cross(p[left hip] − p[right hip], up))`` projected on the
ground, Y up. On both of our datasets this points along the direction of walking (the design text we
started from wrote ``cross(p[right] − p[left], up)``, which points backwards on them: cos = −0.96 / −0.97 with the
root velocity; docs/design.md §1.6).
"""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from rsmt.errors import SkeletonError
from rsmt.motion import quat
from rsmt.motion.names import side_pairs
from rsmt.motion.skeleton import Skeleton, global_to_local

UP = np.array([0.0, 1.0, 0.0])


@dataclass
class SkeletonSpec:
    name: str
    root: str
    hips: tuple[str, str]  # (left, right)
    feet: dict[str, list[str]]  # {"left": [ankle, toe], "right": [ankle, toe]}
    rotation_represented: list[str]
    pairs: list[tuple[str, str]] = field(default_factory=list)  # (left, right); found from names when empty
    joints: int | None = None  # expected joint count after re-rooting, checked against the data

    @classmethod
    def load(cls, dataset: str) -> "SkeletonSpec":
        """The bundled description ``rsmt/data/skeletons/<dataset>.json`` (the registered sources' descriptions are
        listed by :func:`rsmt.data.registry.skeleton_names`), or the description in a ``.json`` file."""
        try:
            if str(dataset).endswith(".json"):
                text = Path(dataset).read_text()
            else:
                text = resources.files("rsmt.data").joinpath("skeletons", f"{dataset}.json").read_text()
        except FileNotFoundError:
            raise SkeletonError(f"no skeleton description for dataset {dataset!r}") from None
        try:
            return cls.from_json(json.loads(text))
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise SkeletonError(f"{dataset}: not a skeleton description ({type(e).__name__}: {e})") from None

    @classmethod
    def from_json(cls, d: dict) -> "SkeletonSpec":
        return cls(d["name"], d["root"], tuple(d["hips"]), {k: list(v) for k, v in d["feet"].items()},
                   list(d["rotation_represented"]), [tuple(p) for p in d.get("pairs", [])], d.get("joints"))

    def to_json(self) -> dict:
        return {"name": self.name, "root": self.root, "hips": list(self.hips), "feet": self.feet,
                "rotation_represented": self.rotation_represented, "pairs": [list(p) for p in self.pairs],
                "joints": self.joints}

    def bind(self, skeleton: Skeleton) -> "BoundSpec":
        """Resolve names to indices on ``skeleton``; raises SkeletonError if the skeleton does not fit."""
        missing = [n for n in [self.root, *self.hips, *self.feet["left"], *self.feet["right"], *self.rotation_represented]
                   if n not in skeleton.names]
        if missing:
            raise SkeletonError(f"skeleton does not match the {self.name!r} description: no joint {missing[0]!r}")
        if self.joints is not None and skeleton.num_joints != self.joints:
            raise SkeletonError(f"the {self.name!r} skeleton has {self.joints} joints, this one has {skeleton.num_joints}")
        if skeleton.names[0] != self.root:
            raise SkeletonError(f"skeleton root is {skeleton.names[0]!r}, the {self.name!r} description wants {self.root!r}")
        pairs = self.pairs or side_pairs(skeleton.names)
        mirror = np.arange(skeleton.num_joints)
        for a, b in pairs:
            ia, ib = skeleton.index(a), skeleton.index(b)
            mirror[ia], mirror[ib] = ib, ia
        rot = skeleton.indices(self.rotation_represented)
        return BoundSpec(
            spec=self, skeleton=skeleton,
            hips=(skeleton.index(self.hips[0]), skeleton.index(self.hips[1])),
            feet=skeleton.indices(self.feet["left"] + self.feet["right"]),
            left_feet=skeleton.indices(self.feet["left"]), right_feet=skeleton.indices(self.feet["right"]),
            mirror=mirror, rotation_joints=sorted(rot),
            position_joints=[j for j in range(skeleton.num_joints) if j not in rot],
        )


@dataclass
class BoundSpec:
    """A spec resolved against one skeleton: everything as joint indices."""

    spec: SkeletonSpec
    skeleton: Skeleton
    hips: tuple[int, int]
    feet: list[int]  # left ankle, left toe, right ankle, right toe
    left_feet: list[int]
    right_feet: list[int]
    mirror: np.ndarray  # (J,) index of each joint's mirror partner (itself for centre joints)
    rotation_joints: list[int]  # positions always from FK
    position_joints: list[int]  # positions predicted (includes the root)

    def facing(self, positions):
        """(..., J, 3) global positions -> (..., 3) unit horizontal facing directions."""
        left, right = positions[..., self.hips[0], :], positions[..., self.hips[1], :]
        up = UP if not quat._is_torch(positions) else positions.new_tensor(UP)
        f = quat.cross(left - right, up + left * 0)
        f = f * (1 - up)  # drop any vertical part
        return quat.normalize(f)


# --- mirroring -------------------------------------------------------------------------------------------------------

def _improper_signed_permutations() -> np.ndarray:
    mats = []
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product([1.0, -1.0], repeat=3):
            m = np.zeros((3, 3))
            m[range(3), perm] = signs
            if np.linalg.det(m) < 0:
                mats.append(m)
    return np.array(mats)  # (24, 3, 3)


_CANDIDATES = _improper_signed_permutations()
WORLD_MIRROR = np.diag([-1.0, 1.0, 1.0])  # mirror clips across the world's YZ plane (x -> -x)


def mirror_frames(motion, spec: BoundSpec) -> np.ndarray:
    """Per-joint local reflections A_j (J, 3, 3) with A_j · offset(child) = offset(mirror(child)).

    Rigs differ in how the left and right joints' local frames relate (Bandai-Namco's bones all point along local ±X,
    so a single reflection axis does not exist). A_j is the improper signed permutation that maps the joint's child
    offsets onto its partner's, ties broken by the clip itself: with the per-frame sagittal reflection S_t,
    mean_t(G_partnerᵀ S_t G_j) ≈ A_j for a motion that is symmetric on average. A_partner = A_jᵀ, so mirroring twice
    is the identity exactly.
    """
    sk = spec.skeleton
    g_rot, g_pos = motion.fk()
    side = quat.normalize((g_pos[:, spec.hips[1]] - g_pos[:, spec.hips[0]]) * (1 - UP))  # (F, 3)
    S = np.eye(3) - 2 * side[:, :, None] * side[:, None, :]  # (F, 3, 3)
    G = quat.to_matrix(g_rot)  # (F, J, 3, 3)
    out = np.zeros((sk.num_joints, 3, 3))
    done = set()
    for j in range(sk.num_joints):
        if j in done:
            continue
        m = int(spec.mirror[j])
        est = np.einsum("fba,fbc,fcd->ad", G[:, m], S, G[:, j]) / motion.num_frames
        kids = sk.children(j)
        err = np.zeros(len(_CANDIDATES))
        for c in kids:
            oc, om = sk.offsets[c], sk.offsets[int(spec.mirror[c])]
            err += np.linalg.norm(_CANDIDATES @ oc - om, axis=-1) / (np.linalg.norm(oc) + 1e-6)
        ok = err < 0.2 * max(1, len(kids))
        if m == j:  # centre joint: A must be an involution (A² = I) for mirroring twice to be exact
            ok &= np.abs(_CANDIDATES @ _CANDIDATES - np.eye(3)).max(axis=(1, 2)) < 1e-9
        if not ok.any():
            raise SkeletonError(f"cannot mirror: joint {sk.names[j]!r} and {sk.names[m]!r} have no matching rest offsets")
        score = np.einsum("kab,ab->k", _CANDIDATES, est) - 1e3 * (~ok)
        a = _CANDIDATES[int(score.argmax())]
        out[j], out[m] = a, a.T
        done |= {j, m}
    return out


def mirror(motion, spec: BoundSpec, frames: np.ndarray | None = None):
    """The motion reflected across the world YZ plane with left and right swapped, on the same skeleton."""
    frames = mirror_frames(motion, spec) if frames is None else frames
    g_rot, _ = motion.fk()
    G = quat.to_matrix(g_rot)[:, spec.mirror]  # partner's global rotation
    new_g = WORLD_MIRROR @ G @ frames[None]  # (F, J, 3, 3), proper rotations
    local = global_to_local(quat.from_matrix(new_g), spec.skeleton)
    root = motion.root_positions @ WORLD_MIRROR.T
    out = type(motion)(motion.skeleton, quat.unroll(local, 0), root, motion.fps, dict(motion.meta))
    out.meta["mirrored"] = not motion.meta.get("mirrored", False)
    return out


# --- guessing a clip's description -----------------------------------------------------------------------------------

def guess_spec(bvh, datasets) -> SkeletonSpec | None:
    """The first description of ``datasets`` (bundled description names or ``.json`` paths, in order; the registered
    sources' are :func:`rsmt.data.registry.skeletons`) that fits ``bvh``'s skeleton once re-rooted at the
    description's root, or None.

    ``bvh`` is a :class:`~rsmt.motion.BvhFile` or a :class:`Skeleton`. Load the clip with
    ``bvh.to_motion(root=spec.root)`` (Bandai-Namco files have a static ``joint_Root`` above ``Hips``), or use
    :func:`rsmt.data.clips.load_clip`, which does both."""
    sk = bvh if isinstance(bvh, Skeleton) else bvh.skeleton()
    for dataset in datasets:
        spec = SkeletonSpec.load(dataset)
        if spec.root not in sk.names:
            continue
        r = sk.index(spec.root)
        below = np.zeros(sk.num_joints, dtype=bool)
        below[r] = True
        for j in range(r + 1, sk.num_joints):  # parents-first order: one pass finds every descendant
            below[j] = below[sk.parents[j]]
        try:
            spec.bind(sk.subset([int(j) for j in np.flatnonzero(below)]))
        except SkeletonError:
            continue
        return spec
    return None


def generic_spec(names: list[str]) -> SkeletonSpec | None:
    """A minimal description for an unknown skeleton: its root and the left/right pairs found from the names (the pair
    nearest the root stands in for the hips, which mirroring uses for the side axis). None without any pair."""
    pairs = side_pairs(names)
    if not pairs:
        return None
    return SkeletonSpec(name="generic", root=names[0], hips=pairs[0], feet={"left": [pairs[0][0]], "right": [pairs[0][1]]},
                        rotation_represented=[], pairs=pairs)
