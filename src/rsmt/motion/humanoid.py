"""Humanoid joint roles (docs/retarget.md): every skeleton gets a map from anatomical roles (``hips``, ``neck``,
``head``, ``left_hip`` … ``left_toe``, ``left_clavicle`` … ``left_wrist``) to joints, found from the names (word
tokens, :mod:`rsmt.motion.names`) *along the hierarchy's chains* (two leg chains from the pelvis, the spine chain to the
head, two arm chains off the spine), so the same word may mean different joints in different conventions (100STYLE's
``LeftShoulder`` is the upper arm, Mixamo's and CMU's the clavicle). Where names fail, positions along the chains
decide; left and right come from the names or from the pose. A JSON map gives any role by hand.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rsmt.errors import SkeletonError
from rsmt.motion import names as joint_names
from rsmt.motion import quat
from rsmt.motion.motion import Motion
from rsmt.motion.skeleton import Skeleton

SIDES = ("left", "right")
LIMB_ROLES = ("hip", "knee", "ankle", "toe", "clavicle", "shoulder", "elbow", "wrist")
ROLES = ("hips", "neck", "head") + tuple(f"{s}_{r}" for s in SIDES for r in LIMB_ROLES)
OPTIONAL = {"neck"} | {f"{s}_{r}" for s in SIDES for r in ("toe", "clavicle")}
_EPS = 1e-6
MAP_HINT = ("give the joints by hand with --map MAP.json, e.g. {\"source\": {\"left_knee\": \"LKnee\", ...}}; "
            f"roles: {', '.join(ROLES)}")


class RetargetError(SkeletonError):
    """A skeleton that is not a humanoid, or whose joints cannot all be placed in a role."""


_END = ("end", "nub", "site", "top", "tip")


def _is_end(name: str) -> bool:
    return any(t in _END for t in joint_names.tokens(name))


@dataclass
class HumanoidMap:
    """Role → joint index on one skeleton, plus the spine path (pelvis to head)."""

    skeleton: Skeleton
    joints: dict[str, int]
    spine: list[int] = field(default_factory=list)

    def name(self, role: str) -> str:
        return self.skeleton.names[self.joints[role]]

    def names(self) -> dict[str, str]:
        return {r: self.name(r) for r in ROLES if r in self.joints}

    def leg_length(self) -> float:
        """Mean hip–knee–ankle length of the two legs (the skeleton's units)."""
        return float(np.mean([_path_length(self.skeleton, self.joints[f"{s}_hip"], self.joints[f"{s}_ankle"])
                              for s in SIDES]))

    def to_json(self) -> dict:
        return {"skeleton": self.skeleton.to_json(), "joints": {r: int(j) for r, j in self.joints.items()},
                "spine": [int(j) for j in self.spine]}

    @classmethod
    def from_json(cls, d: dict) -> "HumanoidMap":
        return cls(Skeleton.from_json(d["skeleton"]), {r: int(j) for r, j in d["joints"].items()},
                   [int(j) for j in d.get("spine", [])])


def _path(sk: Skeleton, a: int, b: int) -> list[int] | None:
    """Joints from ``a`` down to ``b`` (inclusive), or None if ``a`` is not an ancestor of ``b``."""
    out = [b]
    while out[-1] != a:
        p = int(sk.parents[out[-1]])
        if p < 0:
            return None
        out.append(p)
    return out[::-1]


def _path_length(sk: Skeleton, a: int, b: int) -> float:
    path = _path(sk, a, b)
    return float(sum(np.linalg.norm(sk.offsets[j]) for j in path[1:])) if path else 0.0


def _subtree(sk: Skeleton, j: int) -> list[int]:
    out, stack = [], [j]
    while stack:
        k = stack.pop()
        out.append(k)
        stack.extend(sk.children(k))
    return out


def _subtree_sizes(sk: Skeleton) -> list[int]:
    """The number of joints in each joint's subtree (itself included), in one pass (a 1000-joint chain's subtrees
    one by one take seconds)."""
    kids: list[list[int]] = [[] for _ in range(sk.num_joints)]
    for j, p in enumerate(sk.parents):
        if p >= 0:
            kids[int(p)].append(j)
    order, stack = [], [j for j, p in enumerate(sk.parents) if p < 0]
    while stack:
        k = stack.pop()
        order.append(k)
        stack.extend(kids[k])
    size = [1] * sk.num_joints
    for k in reversed(order):  # children before their parent
        size[k] += sum(size[c] for c in kids[k])
    return size


def _deepest(sk: Skeleton, j: int) -> list[int]:
    """The path from ``j`` to its descendant farthest along the bones."""
    best, best_len = [j], 0.0
    stack = [(j, [j], 0.0)]
    while stack:
        k, path, length = stack.pop()
        kids = sk.children(k)
        if not kids and length > best_len:
            best, best_len = path, length
        for c in kids:
            stack.append((c, path + [c], length + float(np.linalg.norm(sk.offsets[c]))))
    return best


def _distinct(sk: Skeleton, chain: list[int]) -> list[int]:
    """Chain joints at distinct positions; of joints sharing one place (zero-length bones) the deepest, whose
    rotation orients the bone that leaves it."""
    out = []
    for j in chain:
        if out and np.linalg.norm(sk.offsets[j]) < _EPS:
            out[-1] = j
        else:
            out.append(j)
    return out


def load_map(path: str | Path) -> tuple[dict[str, str], dict[str, str]]:
    """A joint map file: ``{"source": {role: joint}, "target": {role: joint}}`` (either part optional), or a flat
    ``{role: joint}`` for the source. Returns (source roles, target roles)."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise RetargetError(f"{path}: no such joint map file") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise RetargetError(f"{path}: not valid JSON ({e})") from None
    if not isinstance(data, dict):
        raise RetargetError(f"{path}: a joint map is a JSON object of role: joint name")
    parts = (data.get("source", {}), data.get("target", {})) if {"source", "target"} & set(data) else (data, {})
    for part in parts:
        if not isinstance(part, dict) or not all(isinstance(v, str) for v in part.values()):
            raise RetargetError(f"{path}: a joint map is a JSON object of role: joint name")
        bad = [r for r in part if r not in ROLES]
        if bad:
            raise RetargetError(f"{path}: unknown role {bad[0]!r} (roles: {', '.join(ROLES)})")
    return dict(parts[0]), dict(parts[1])


def find_roles(skeleton: Skeleton, pose: np.ndarray | None = None, given: dict[str, str] | None = None,
               what: str = "skeleton") -> HumanoidMap:
    """The humanoid roles of ``skeleton``'s joints. ``pose`` (J, 3): joint positions of one upright frame (for the
    geometric fallbacks: the head when no joint is named so, left and right when names say nothing); ``given``:
    roles assigned by hand (role → joint name). Raises :class:`RetargetError` naming what it could not place."""
    sk = skeleton
    given = dict(given or {})
    for role, name in given.items():
        if name not in sk.names:
            raise RetargetError(f"{what}: the joint map gives {role} = {name!r}, which is not a joint of it")
    fixed = {r: sk.index(n) for r, n in given.items()}
    words = [joint_names.word(n) for n in sk.names]

    # pelvis: named hips/pelvis (no side), else the first joint where three or more chains branch
    hips = fixed.get("hips")
    if hips is None:
        named = [j for j, w in enumerate(words) if w in ("hips", "pelvis", "hip", "hipsjoint", "root hips")
                 and joint_names.side(sk.names[j]) is None]
        size = _subtree_sizes(sk)
        branching = [j for j in range(sk.num_joints) if sum(size[c] >= 3 for c in sk.children(j)) >= 3]
        hips = named[0] if named else (branching[0] if branching else None)
    if hips is None:
        raise RetargetError(f"{what} is not a humanoid: no pelvis (a joint named Hips/Pelvis, or one where legs and "
                            f"spine branch); {MAP_HINT}")
    below = set(_subtree(sk, hips))

    # head: named, else the highest joint of the non-leg branches
    head = fixed.get("head")
    if head is None:
        named = [j for j in sorted(below)
                 if "head" in words[j] and not _is_end(sk.names[j]) and joint_names.side(sk.names[j]) is None]
        if named:
            head = named[0]
        elif pose is not None:
            cand = [j for j in below if j != hips]
            head = max(cand, key=lambda j: pose[j, 1]) if cand else None
    if head is None or head == hips:
        raise RetargetError(f"{what} is not a humanoid: no head joint; {MAP_HINT}")
    spine = _path(sk, hips, head)
    if spine is None:
        raise RetargetError(f"{what}: the head {sk.names[head]!r} is not below the pelvis {sk.names[hips]!r}; "
                            f"{MAP_HINT}")
    on_spine = set(spine)
    roles = {"hips": hips, "head": head}

    # legs: the pelvis's other branches with at least three joints at distinct places
    legs = []
    for c in sk.children(hips):
        if c in on_spine:
            continue
        chain = _distinct(sk, [hips] + _deepest(sk, c))[1:]
        chain = [j for j in chain if not (_is_end(sk.names[j]) and not sk.children(j))] or chain
        if len(chain) >= 3:
            legs.append(chain)
    # arms: branches off the spine (below the head) with at least three joints at distinct places
    arms = []
    for s in spine[1:-1]:
        for c in sk.children(s):
            if c in on_spine:
                continue
            chain = _arm_chain(sk, s, c, words)
            if chain is not None:
                arms.append(chain)
    arms = sorted(arms, key=lambda ch: -_path_length(sk, ch[0], ch[-1]))

    for side, leg in _assign_sides(sk, legs, pose, roles, "leg"):
        roles.update({f"{side}_{r}": j for r, j in _leg_roles(sk, leg, words).items()})
    if "left_hip" in roles and "right_hip" in roles:
        for side, arm in _assign_sides(sk, arms, pose, roles, "arm"):
            roles.update({f"{side}_{r}": j for r, j in _arm_roles(sk, arm, words, on_spine).items()})

    neck = [j for j in spine[1:-1] if "neck" in words[j]]
    if neck:
        roles["neck"] = neck[0]
    else:  # the spine joint after the one the arms leave from
        branch = [int(sk.parents[roles[f"{s}_clavicle"] if f"{s}_clavicle" in roles else roles[f"{s}_shoulder"]])
                  for s in SIDES if f"{s}_shoulder" in roles]
        if branch and max(branch) in spine and spine.index(max(branch)) + 1 < len(spine) - 1:
            roles["neck"] = spine[spine.index(max(branch)) + 1]
    roles.update(fixed)
    missing = [r for r in ROLES if r not in roles and r not in OPTIONAL]
    if missing:
        human = "is not a humanoid" if len(missing) > 4 else "is not a complete humanoid"
        raise RetargetError(f"{what} {human}: could not place {', '.join(missing)}; {MAP_HINT}")
    _check_roles(sk, roles, what)
    return HumanoidMap(sk, roles, _path(sk, roles["hips"], roles["head"]))


def _arm_chain(sk: Skeleton, spine_joint: int, c: int, words: list[str]) -> list[int] | None:
    """The joints from ``c`` to the hand (the wrist and what leads to it), or None for a small branch (eyes...)."""
    sub = _subtree(sk, c)
    hands = [j for j in sub if words[j] in ("hand", "wrist") or words[j].endswith("wrist")]
    if hands:
        hand = min(hands, key=lambda j: len(_path(sk, c, j)))
        wrists = [j for j in _path(sk, c, hand) if "wrist" in words[j]]
        chain = _path(sk, c, wrists[0] if wrists else hand)
    else:  # geometric: the first joint where the branch forks (fingers), else the branch's end
        chain = _deepest(sk, c)
        forks = [k for k, j in enumerate(chain) if len(sk.children(j)) >= 2]
        chain = chain[:forks[0] + 1] if forks else [j for j in chain if not _is_end(sk.names[j])] or chain
    chain = _distinct(sk, [spine_joint] + chain)[1:]
    return chain if len(chain) >= 3 else None


def _leg_roles(sk: Skeleton, chain: list[int], words: list[str]) -> dict[str, int]:
    knee_words = ("knee", "calf", "shin", "lowerleg", "leg")
    knees = [k for k, j in enumerate(chain) if words[j] in knee_words or "knee" in words[j] or "calf" in words[j]
             or "shin" in words[j] or "lowerleg" in words[j]]
    k = knees[0] if knees and knees[0] >= 1 and knees[0] + 1 < len(chain) else 1  # else: positions along the chain
    out = {"hip": chain[k - 1], "knee": chain[k], "ankle": chain[k + 1]}
    if k + 2 < len(chain):
        out["toe"] = chain[k + 2]
    return out


def _arm_roles(sk: Skeleton, chain: list[int], words: list[str], on_spine: set[int]) -> dict[str, int]:
    wrist = chain[-1]
    elbows = [k for k, j in enumerate(chain[:-1]) if any(w in words[j] for w in ("forearm", "elbow", "lowerarm"))]
    e = elbows[0] if elbows and elbows[0] >= 1 else len(chain) - 2
    out = {"wrist": wrist, "elbow": chain[e], "shoulder": chain[e - 1]}
    if e >= 2:
        out["clavicle"] = chain[e - 2]
    elif int(sk.parents[chain[0]]) not in on_spine:
        out["clavicle"] = int(sk.parents[chain[0]])
    return out


def _assign_sides(sk: Skeleton, chains: list[list[int]], pose, roles, kind: str):
    """(side, chain) for the two chains of one kind: by their names, else by the pose."""
    named = {}
    for ch in chains:
        sides = [joint_names.side(sk.names[j]) for j in ch]
        sides = [s for s in sides if s]
        if sides:
            s = max(set(sides), key=sides.count)
            named.setdefault(s, ch)
    if len(named) == 2:
        return list(named.items())
    if len(chains) < 2:
        return list(named.items())
    if pose is None:
        return list(named.items())
    a, b = chains[0], chains[1]
    lateral = pose[a[0]] - pose[b[0]]
    if kind == "leg":  # feet point forward: the chains' last joints ahead of the joints before them
        up = pose[roles["head"]] - pose[roles["hips"]]
        left_dir = quat.cross(up, sum(pose[ch[-1]] - pose[ch[-2]] for ch in chains[:2]))
    else:  # arms: on the side of the leg of the same side
        left_dir = pose[roles["left_hip"]] - pose[roles["right_hip"]]
    return [("left", a), ("right", b)] if float(np.dot(lateral, left_dir)) > 0 else [("left", b), ("right", a)]


def _check_roles(sk: Skeleton, roles: dict[str, int], what: str) -> None:
    chains = [("hips", "head")] + [(f"{s}_{a}", f"{s}_{b}") for s in SIDES
                                   for a, b in (("hip", "knee"), ("knee", "ankle"), ("ankle", "toe"),
                                                ("clavicle", "shoulder"), ("shoulder", "elbow"), ("elbow", "wrist"))]
    for a, b in chains:
        if a in roles and b in roles and (roles[a] == roles[b] or _path(sk, roles[a], roles[b]) is None):
            raise RetargetError(f"{what}: the {b} joint {sk.names[roles[b]]!r} is not below the {a} joint "
                                f"{sk.names[roles[a]]!r}; {MAP_HINT}")
    for s in SIDES:
        other = "right" if s == "left" else "left"
        if roles[f"{s}_ankle"] == roles[f"{other}_ankle"] or roles[f"{s}_wrist"] == roles[f"{other}_wrist"]:
            raise RetargetError(f"{what}: left and right limbs are the same joints (ambiguous map); {MAP_HINT}")


def humanoid_of(bvh, given: dict[str, str] | None = None, what: str | None = None):
    """(HumanoidMap on the clip re-rooted at its pelvis, Motion re-rooted there) of a :class:`BvhFile`."""
    what = what or (bvh.path or "clip")
    full = bvh.to_motion()
    pose = full.slice(0, 1).positions()[0]
    roles = find_roles(full.skeleton, pose, given, what)
    motion = bvh.to_motion(root=roles.name("hips"))
    pose = motion.slice(0, 1).positions()[0]
    names = roles.names()
    given2 = {r: n for r, n in names.items()}
    return find_roles(motion.skeleton, pose, given2, what), motion


def skeleton_roles(skeleton: Skeleton, given: dict[str, str] | None = None, what: str = "skeleton") -> HumanoidMap:
    """Roles of a skeleton without a clip (names only; e.g. a checkpoint's skeleton)."""
    return find_roles(skeleton, None, given, what)


def body_height(roles: HumanoidMap, motion: Motion | None = None) -> float:
    """Standing height estimate in the skeleton's units: the longest leg-to-head chain plus the foot drop."""
    sk = roles.skeleton
    leg = roles.leg_length()
    torso = _path_length(sk, roles.joints["hips"], roles.joints["head"])
    return float(leg * 1.1 + torso * 1.3)


def guess_units(height: float) -> str:
    """cm, m or inches from a standing height; 'units' when none fits (e.g. CMU's 1/0.45-inch units)."""
    for unit, lo, hi in (("cm", 100.0, 250.0), ("m", 1.0, 2.5), ("inches", 40.0, 98.0), ("mm", 1000.0, 2500.0)):
        if lo <= height <= hi:
            return unit
    return "units"
