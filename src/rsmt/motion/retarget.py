"""Retargeting motion between humanoid skeletons (any joint count, naming, rest pose, units and frame rate).

Method (pure numpy; the library options we evaluated are listed in ``docs/retarget.md``):

1. **Joint roles** (:func:`find_roles`): every skeleton gets a map from anatomical roles (``hips``, ``neck``,
   ``head``, ``left_hip`` … ``left_toe``, ``left_clavicle`` … ``left_wrist``) to joints, found from the names
   (normalised tokens: side words and ``l``/``r`` prefixes or suffixes, ``upleg``/``thigh``, ``knee``/``leg``/``calf``,
   ``ankle``/``foot``, ``toe``/``ball``, ``forearm``/``elbow``/``lowerarm``, ``hand``/``wrist``…) *along the
   hierarchy's chains* (two leg chains from the pelvis, the spine chain to the head, two arm chains off the spine), so
   the same word may mean different joints in different conventions (100STYLE's ``LeftShoulder`` is the upper arm,
   Mixamo's and CMU's the clavicle). Where names fail, positions along the chains decide; left and right come from
   the names or from the pose (the side the character's left points to). A JSON map gives any role by hand.
2. **Chain correspondence**: joints that both skeletons have in a role correspond; a joint between two such roles
   (extra spine or neck joints, CMU's zero-length ``LHipJoint``) corresponds to the point at the same fraction of
   the other skeleton's chain between them (by bone length), so 1, 3 or 4 spine joints map onto each other.
3. **Rest-pose alignment**: the rest poses differ (Bandai-Namco's bones all point along local ±X; CMU's is a
   T-pose), so for each destination joint a constant rotation ``Q_j`` takes the destination's rest bone directions to
   the source's (shortest arc for one bone, best fit (Kabsch) over a joint's bones where they span a plane, the
   twist handed down the chain from the pelvis).
4. **Per-bone world-rotation transfer**: per frame, the destination joint's world rotation is the source joint's
   world rotation times ``Q_j``, turned (shortest arc or best fit) so that each destination bone points exactly where
   the corresponding source bone (or chain part) points. Bone lengths stay the destination's own (FK).
5. **Root and feet**: the root moves like the source's scaled by the ratio of leg lengths (which also converts
   units: cm, m, inches, CMU's); on the source's foot-contact frames the ankles are pinned (two-bone IK) to the
   scaled source ankle's height and track, so the feet stay on the floor and slide no more than the source's.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rsmt.errors import SkeletonError
from rsmt.motion import quat
from rsmt.motion.motion import Motion
from rsmt.motion.skeleton import Skeleton, _kabsch, fk, global_to_local

SIDES = ("left", "right")
LIMB_ROLES = ("hip", "knee", "ankle", "toe", "clavicle", "shoulder", "elbow", "wrist")
ROLES = ("hips", "neck", "head") + tuple(f"{s}_{r}" for s in SIDES for r in LIMB_ROLES)
OPTIONAL = {"neck"} | {f"{s}_{r}" for s in SIDES for r in ("toe", "clavicle")}
MAP_HINT = ("give the joints by hand with --map MAP.json, e.g. {\"source\": {\"left_knee\": \"LKnee\", ...}}; "
            f"roles: {', '.join(ROLES)}")
_EPS = 1e-6


class RetargetError(SkeletonError):
    """A skeleton that is not a humanoid, or whose joints cannot all be placed in a role."""


# --- names ------------------------------------------------------------------------------------------------------------

def _tokens(name: str) -> list[str]:
    """Lower-case word tokens of a joint name: namespace prefixes (``mixamorig:``) dropped, camelCase and
    separators split (``LHipJoint`` → l hip joint, ``Shoulder_L`` → shoulder l)."""
    name = name.rsplit(":", 1)[-1].rsplit("|", 1)[-1]
    name = re.sub(r"([a-z0-9])([A-Z])", r"\1 \2", name)
    name = re.sub(r"([A-Z]+)([A-Z][a-z])", r"\1 \2", name)
    name = re.sub(r"(?<=[a-zA-Z])(?=\d)|(?<=\d)(?=[a-zA-Z])", " ", name)
    return [t for t in re.split(r"[^a-zA-Z0-9]+", name.lower()) if t]


def _side(name: str) -> str | None:
    toks = _tokens(name)
    if "left" in toks or "l" in toks:
        return "left"
    if "right" in toks or "r" in toks:
        return "right"
    return None


def _word(name: str) -> str:
    """The name without side tokens or digits, joined: ``mixamorig:LeftForeArm`` → ``forearm``."""
    return "".join(t for t in _tokens(name) if t not in ("left", "right", "l", "r") and not t.isdigit())


_END = ("end", "nub", "site", "top", "tip")


def _is_end(name: str) -> bool:
    return any(t in _END for t in _tokens(name))


# --- roles ------------------------------------------------------------------------------------------------------------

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
    words = [_word(n) for n in sk.names]

    # pelvis: named hips/pelvis (no side), else the first joint where three or more chains branch
    hips = fixed.get("hips")
    if hips is None:
        named = [j for j, w in enumerate(words) if w in ("hips", "pelvis", "hip", "hipsjoint", "root hips")
                 and _side(sk.names[j]) is None]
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
                 if "head" in words[j] and not _is_end(sk.names[j]) and _side(sk.names[j]) is None]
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
        sides = [_side(sk.names[j]) for j in ch]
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


# --- the retargeter ---------------------------------------------------------------------------------------------------

_CHAINS = [("hips", "neck", "head")] + [(("hips", f"{s}_hip", f"{s}_knee", f"{s}_ankle", f"{s}_toe")) for s in SIDES] \
          + [((f"{s}_clavicle", f"{s}_shoulder", f"{s}_elbow", f"{s}_wrist")) for s in SIDES]


@dataclass
class Retargeter:
    """Motion of the ``src`` skeleton onto the ``dst`` skeleton (both re-rooted at their pelvis). Build with
    :meth:`between`; call :meth:`apply` on a :class:`Motion` of the source skeleton."""

    src: HumanoidMap
    dst: HumanoidMap
    weights: np.ndarray  # (Jd, Js): each destination joint's point as a mix of source joints (0 rows: unmapped)
    anchor: np.ndarray  # (Jd,) the source joint whose rotation drives it, -1 for unmapped
    aims: list  # per destination joint: [(target joint, rest vector (3,))]
    fit: np.ndarray  # (Jd,) bool: best-fit over several bones (else shortest arc on the longest)
    align: np.ndarray  # (Jd, 4) rest alignment Q_j
    scale: float  # destination units per source unit (leg length ratio)
    same_name: np.ndarray  # (Jd,) source joint of the same name for unmapped joints, -1 where none
    feet: bool = True
    floor_offset: float = 0.0  # destination units added to heights: its ankle-over-floor minus the scaled source's
    toe_lift: float = 0.0  # and its toe-over-floor minus the scaled source's, beyond floor_offset
    floor_levels: tuple | None = None  # (ankle, toe) heights of the destination's feet down, from its clip
    keep_above_floor: bool = False  # lift a leg whose ankle or toe would go below those (see lift_feet)

    @classmethod
    def between(cls, src: HumanoidMap, dst: HumanoidMap, feet: bool = True, src_ref: Motion | None = None,
                dst_ref: Motion | None = None) -> "Retargeter":
        """``src_ref``, ``dst_ref``: clips of each skeleton (upright humanoid motion). With both, each joint's
        rest alignment (and so its twist about its bone) is taken from a frame of each where the limbs hang
        straightest, the destination's turned to face the source's way; without, from the skeletons' rest poses
        (exact for rest poses that agree, e.g. two T-poses)."""
        ss, ds = src.skeleton, dst.skeleton
        if ss.names[0] != src.name("hips") or ds.names[0] != dst.name("hips"):
            raise RetargetError("retargeting needs both skeletons rooted at their pelvis (BvhFile.to_motion(root=...))")
        Jd, Js = ds.num_joints, ss.num_joints
        weights, anchor = np.zeros((Jd, Js)), np.full(Jd, -1)
        common = [r for r in ROLES if r in src.joints and r in dst.joints]
        for r in common:
            weights[dst.joints[r], src.joints[r]] = 1.0
            anchor[dst.joints[r]] = src.joints[r]
        for chain in _CHAINS:
            keys = [r for r in chain if r in src.joints and r in dst.joints]
            for a, b in zip(keys, keys[1:]):
                if b.endswith("_hip"):  # pelvis to hip joint: a fixed offset of each skeleton (CMU's LHipJoint)
                    continue
                dpath = _path(ds, dst.joints[a], dst.joints[b])
                spath = _path(ss, src.joints[a], src.joints[b])
                _interpolate(ds, ss, dpath, spath, weights, anchor)
        # aim targets: the nearest mapped descendants along each child branch (through zero-length joints)
        mapped = anchor >= 0
        aims, loose = [], []
        for j in range(Jd):
            found, through = [], set()
            if mapped[j]:
                stack = [(c, False) for c in ds.children(j)]
                while stack:
                    c, via = stack.pop()
                    if np.linalg.norm(ds.offsets[c]) > _EPS:
                        if mapped[c]:
                            found.append((c, ds.offsets[c].copy()))
                            if via:  # behind a zero-length joint that turns on its own (CMU's LowerBack)
                                through.add(c)
                    else:
                        stack.extend((k, via or bool(mapped[c])) for k in ds.children(c))
            loose.append(through)
            found = [(c, j, r) for c, r in found]  # target: point c minus point j, rest vector r
            found += _lateral(src, dst, found, weights)
            aims.append(found)
        # rest alignment: the same aiming on the source's rest pose (all world rotations identity)
        s_rest = fk(quat.identity((Js,)), np.zeros(3), ss)[1]
        d_rest = weights @ s_rest  # (Jd, 3) points of the destination joints in the source rest pose
        fit = np.zeros(Jd, dtype=bool)
        align = quat.identity((Jd,))
        for j in range(Jd):
            p = int(ds.parents[j])
            hint = align[p] if p >= 0 else quat.identity(())
            if not mapped[j]:
                align[j] = hint
                continue
            targets = [(r, d_rest[a] - d_rest[b]) for a, b, r in aims[j]]
            fit[j] = _spans(targets)
            align[j] = _aim(hint[None], [(r, d[None]) for r, d in targets], fit[j])[0]
        scale = dst.leg_length() / src.leg_length()
        floor = lift = 0.0
        if src_ref is not None and dst_ref is not None:
            # with reference frames a joint with a left/right pair of bones (pelvis, chest) fits the axis between
            # them and its other bones (spine, neck), not the pair's own directions: where the hip joints or the
            # clavicles sit differs between skeletons (CMU's hips are 10 cm below its pelvis joint, Bandai's 2 cm)
            role = {j: r for r, j in dst.joints.items()}
            for j, found in enumerate(aims):
                lateral = [t for t in found if t[0] not in (j,) and t[1] != j]
                if not lateral:
                    continue
                pairs = {c for c, _, _ in found if role.get(c, "").startswith(("left_", "right_"))}
                aims[j] = [t for t in found if (t[0] not in pairs and t[0] not in loose[j]) or t[1] != j]
            align, fit = _reference_alignment(src, dst, weights, anchor, aims, src_ref, dst_ref)
            floor = ankle_height(dst_ref, dst) - scale * ankle_height(src_ref, src)
            if "left_toe" in src.joints and "left_toe" in dst.joints:
                lift = ankle_height(dst_ref, dst, "toe") - scale * ankle_height(src_ref, src, "toe") - floor
        same = np.array([ss.names.index(n) if anchor[j] < 0 and n in ss.names else -1 for j, n in enumerate(ds.names)])
        levels = None
        if dst_ref is not None:
            toe = ankle_height(dst_ref, dst, "toe") if "left_toe" in dst.joints else None
            levels = (ankle_height(dst_ref, dst), toe)
        return cls(src, dst, weights, anchor, aims, fit, align, scale, same, feet, floor, lift, levels)

    def apply(self, motion: Motion) -> Motion:
        """The motion on the destination skeleton, same frames and frame rate; root scaled by :attr:`scale`."""
        ss, ds = self.src.skeleton, self.dst.skeleton
        if motion.skeleton.names != ss.names:
            raise RetargetError(f"the motion's skeleton ({motion.skeleton.num_joints} joints) is not this "
                                f"retargeter's source ({ss.num_joints} joints)")
        s_rot, s_pos = motion.fk()
        s_pos = s_pos * self.scale + np.array([0.0, self.floor_offset, 0.0])
        points = np.einsum("dj,fjc->fdc", self.weights, s_pos)  # (F, Jd, 3)
        F, Jd = motion.num_frames, ds.num_joints
        g_rot = np.zeros((F, Jd, 4))
        for j in range(Jd):
            p = int(ds.parents[j])
            if self.anchor[j] < 0:  # unmapped (fingers, twist bones): the source's same-named joint's local rotation
                same = self.same_name[j]
                g_rot[:, j] = g_rot[:, p] if same < 0 else quat.mul(g_rot[:, p], motion.rotations[:, same])
                continue
            hint = quat.mul(s_rot[:, self.anchor[j]], np.broadcast_to(self.align[j], (F, 4)))
            targets = [(r, points[:, a] - points[:, b]) for a, b, r in self.aims[j]]
            g_rot[:, j] = _aim(hint, targets, self.fit[j])
        local = quat.unroll(quat.normalize(global_to_local(g_rot, ds)))
        # the root where the destination's hip joints sit at the scaled source's (legs are scaled from there)
        root = s_pos[:, 0].copy()
        hips = [(self.dst.joints[f"{s}_hip"], self.src.joints[f"{s}_hip"]) for s in SIDES]
        d_pos = fk(local, root, ds)[1]
        root += np.mean([s_pos[:, b] - d_pos[:, a] for a, b in hips], axis=0)
        out = Motion(ds, local, root, motion.fps, dict(motion.meta))
        if self.feet:
            out = self._pin_feet(out, s_pos, motion.fps)
        if self.keep_above_floor and self.floor_levels is not None:
            out = lift_feet(out, self.dst, *self.floor_levels)
        return out

    # --- feet ---------------------------------------------------------------------------------------------------------
    def _pin_feet(self, out: Motion, s_pos: np.ndarray, fps: float) -> Motion:
        """Two-bone IK on each leg so that, on the source's contact frames, the ankle is at the scaled source
        ankle's height and moves as it does (a constant horizontal offset per contact); corrections are blended
        linearly between contacts."""
        ds = self.dst.skeleton
        g_rot, pos = out.fk()
        F = out.num_frames
        t = np.arange(F)
        legs, contacts = [], {}
        for side in SIDES:
            sa = self.src.joints[f"{side}_ankle"]
            st = self.src.joints.get(f"{side}_toe")
            contact = foot_contacts(s_pos, [sa] + ([st] if st is not None else []), self.dst.leg_length(), fps)
            contacts[side] = contact
            if not contact.any():
                continue
            h, k, a = (self.dst.joints[f"{side}_{r}"] for r in ("hip", "knee", "ankle"))
            want = s_pos[:, sa].copy()
            delta = np.zeros_like(want)
            for lo, hi in _runs(contact):
                off = (pos[lo:hi, a] - want[lo:hi]).mean(0)
                off[1] = 0.0
                delta[lo:hi] = want[lo:hi] + off - pos[lo:hi, a]
            idx = np.flatnonzero(contact)
            delta = np.stack([np.interp(t, idx, delta[idx, c]) for c in range(3)], -1)
            if np.abs(delta).max() < 1e-9:
                continue
            legs.append((h, k, a, pos[:, a] + delta, ds.children(a)))
        if not legs:
            return self._pitch_feet(out, s_pos, fps, contacts)
        # lower the root where a pinned ankle would be out of the leg's reach (proportions differ)
        drop = np.zeros(F)
        for h, k, a, target, _ in legs:
            reach = 0.995 * (np.linalg.norm(pos[:, k] - pos[:, h], axis=-1)
                             + np.linalg.norm(pos[:, a] - pos[:, k], axis=-1))
            dv = target - pos[:, h]
            flat = np.minimum(np.linalg.norm(dv[:, [0, 2]], axis=-1), reach)
            drop = np.maximum(drop, -np.sqrt(reach ** 2 - flat ** 2) - dv[:, 1])
        if drop.max() > 0:
            drop = _smooth_max(drop, max(1, int(round(fps / 6))))
            root = out.root_positions - drop[:, None] * np.array([0.0, 1.0, 0.0])
            pos = pos - drop[:, None, None] * np.array([0.0, 1.0, 0.0])
            out = Motion(ds, out.rotations, root, out.fps, dict(out.meta))
        for h, k, a, target, kids in legs:
            toe = kids[0] if kids else None
            fwd = (pos[:, toe] - pos[:, a]) if toe is not None else None
            _two_bone_ik(ds, g_rot, pos, h, k, a, target, fwd)
        local = quat.unroll(quat.normalize(global_to_local(g_rot, ds)))
        out = Motion(ds, local, out.root_positions, out.fps, dict(out.meta))
        return self._pitch_feet(out, s_pos, fps, contacts)

    def _pitch_feet(self, out: Motion, s_pos: np.ndarray, fps: float, contacts: dict) -> Motion:
        """Turn each foot (the ankle's world rotation, about its horizontal axis) so that the toe joint's height
        over the floor follows the scaled source toe's: feet of other lengths and ankle heights stay on the floor
        (with a copied pitch a longer foot would dig its toes in)."""
        if "left_toe" not in self.src.joints or "left_toe" not in self.dst.joints:
            return out
        ds = self.dst.skeleton
        g_rot, pos = out.fk()
        lateral = pos[:, self.dst.joints["left_hip"]] - pos[:, self.dst.joints["right_hip"]]
        forward = quat.normalize(np.cross(lateral, [0.0, 1.0, 0.0]) * np.array([1.0, 0.0, 1.0]))
        for side in SIDES:
            a, t = self.dst.joints[f"{side}_ankle"], self.dst.joints[f"{side}_toe"]
            want = s_pos[:, self.src.joints[f"{side}_toe"], 1] + self.toe_lift
            v = pos[:, t] - pos[:, a]
            length = np.linalg.norm(v, axis=-1)
            raw = want - pos[:, a, 1]
            # pitch change (about the body's left-right axis) that puts the toe at its height; full while the toes
            # point forward, none as the foot passes vertical or points back (a longer foot would have to flip its
            # heading there), smoothed over a tenth of a second
            elevation = np.arcsin(np.clip(v[:, 1] / length, -0.99, 0.99))
            goal = np.arcsin(np.clip(raw / length, -0.99, 0.99))
            w = np.clip((v * forward).sum(-1) / (0.3 * length), 0.0, 1.0)
            delta = np.clip(goal - elevation, -0.6, 0.6) * w
            delta = _smooth(delta, max(1, int(round(fps / 10))))
            if np.abs(delta).max() < 1e-12:
                continue
            turn = quat.from_axis_angle(quat.normalize(lateral), -delta)
            g_rot[:, a] = quat.normalize(quat.mul(turn, g_rot[:, a]))
        local = quat.unroll(quat.normalize(global_to_local(g_rot, ds)))
        out = Motion(ds, local, out.root_positions, out.fps, dict(out.meta))
        # off the contacts, a toe still lower than the source's (a foot pointing straight down, longer than the
        # source's) lifts its leg by the difference
        g_rot, pos = out.fk()
        lifted = False
        for side in SIDES:
            h, k, a, t = (self.dst.joints[f"{side}_{r}"] for r in ("hip", "knee", "ankle", "toe"))
            want = s_pos[:, self.src.joints[f"{side}_toe"], 1] + self.toe_lift
            deficit = np.maximum(want - pos[:, t, 1] - 0.005 * self.dst.leg_length(), 0.0)
            down = contacts.get(side, np.zeros(len(deficit), dtype=bool))
            deficit[down] = 0.0
            if deficit.max() <= 0:
                continue
            deficit = _smooth_max(deficit, max(1, int(round(fps / 15))))
            deficit[down] = 0.0
            _two_bone_ik(ds, g_rot, pos, h, k, a, pos[:, a] + deficit[:, None] * np.array([0.0, 1.0, 0.0]))
            lifted = True
        if not lifted:
            return out
        local = quat.unroll(quat.normalize(global_to_local(g_rot, ds)))
        return Motion(ds, local, out.root_positions, out.fps, dict(out.meta))


def lift_feet(motion: Motion, roles: HumanoidMap, ankle_floor: float, toe_floor: float | None,
              tolerance: float = 0.01) -> Motion:
    """Each leg lifted (two-bone IK, the foot's rotation kept) on the frames where its ankle or toe would be lower
    than ``ankle_floor`` / ``toe_floor`` by more than ``tolerance`` × leg length: generated motion whose feet dig
    into the floor (a model's, not a capture's) keeps them on it."""
    sk = motion.skeleton
    g_rot, pos = motion.fk()
    tol = tolerance * roles.leg_length()
    lifted = False
    for side in SIDES:
        h, k, a = (roles.joints[f"{side}_{r}"] for r in ("hip", "knee", "ankle"))
        deficit = ankle_floor - pos[:, a, 1]
        t = roles.joints.get(f"{side}_toe")
        if t is not None and toe_floor is not None:
            deficit = np.maximum(deficit, toe_floor - pos[:, t, 1])
        deficit = np.maximum(deficit - tol, 0.0)
        if deficit.max() <= 0:
            continue
        deficit = _smooth_max(deficit, 2)
        _two_bone_ik(sk, g_rot, pos, h, k, a, pos[:, a] + deficit[:, None] * np.array([0.0, 1.0, 0.0]))
        lifted = True
    if not lifted:
        return motion
    local = quat.unroll(quat.normalize(global_to_local(g_rot, sk)))
    return Motion(sk, local, motion.root_positions, motion.fps, dict(motion.meta))


def ankle_height(motion: Motion, roles: HumanoidMap, joint: str = "ankle") -> float:
    """The ankles' (or toes') height over the floor when the feet are down (5th percentile over the clip, mean of
    both sides)."""
    pos = motion.positions()
    return float(np.mean([np.percentile(pos[:, roles.joints[f"{s}_{joint}"], 1], 5) for s in SIDES]))


def _reference_frame(motion: Motion, roles: HumanoidMap) -> int:
    """The frame whose legs and arms hang most nearly straight down (ankles under hips, wrists under shoulders)."""
    pos = motion.positions()
    cost = np.zeros(motion.num_frames)
    for s in SIDES:
        for a, b in (("hip", "ankle"), ("shoulder", "wrist")):
            d = pos[:, roles.joints[f"{s}_{b}"]] - pos[:, roles.joints[f"{s}_{a}"]]
            cost += np.linalg.norm(d[:, [0, 2]], axis=-1) / (np.linalg.norm(d, axis=-1) + 1e-9)
    return int(np.argmin(cost))


def _facing(pos: np.ndarray, roles: HumanoidMap) -> float:
    """Heading angle (about +Y) of a pose (J, 3): the way the hips' left-to-right axis faces."""
    lat = pos[roles.joints["left_hip"]] - pos[roles.joints["right_hip"]]
    f = np.cross(lat, [0.0, 1.0, 0.0])
    return float(np.arctan2(f[0], f[2]))


def _reference_alignment(src: HumanoidMap, dst: HumanoidMap, weights, anchor, aims, src_ref: Motion,
                         dst_ref: Motion):
    """Per destination joint the rotation Q_j with dst world = src anchor world · Q_j, from one reference frame of
    each clip: the destination's pose there, turned to the source's heading and aimed (as at run time) along the
    source's bones in its frame."""
    fs, fd = _reference_frame(src_ref, src), _reference_frame(dst_ref, dst)
    sg, sp = (x[0] for x in src_ref.slice(fs, fs + 1).fk())
    dg, dp = (x[0] for x in dst_ref.slice(fd, fd + 1).fk())
    yaw = quat.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.array(_facing(sp, src) - _facing(dp, dst)))
    dg = quat.mul(np.broadcast_to(yaw, dg.shape), dg)
    pts = weights @ sp
    Jd = dst.skeleton.num_joints
    align, fit = quat.identity((Jd,)), np.zeros(Jd, dtype=bool)
    for j in range(Jd):
        if anchor[j] < 0:
            continue
        targets = [(r, pts[a] - pts[b]) for a, b, r in aims[j]]
        fit[j] = _spans(targets)
        c = _aim(dg[j][None], [(r, d[None]) for r, d in targets], fit[j])[0]
        align[j] = quat.normalize(quat.mul(quat.inv(sg[anchor[j]]), c))
    return align, fit


def _interpolate(ds: Skeleton, ss: Skeleton, dpath, spath, weights, anchor) -> None:
    """Destination joints strictly inside ``dpath`` get the point at the same length fraction of ``spath``."""
    if not dpath or not spath or len(dpath) < 3:
        return
    dl = np.cumsum([0.0] + [np.linalg.norm(ds.offsets[j]) for j in dpath[1:]])
    sl = np.cumsum([0.0] + [np.linalg.norm(ss.offsets[j]) for j in spath[1:]])
    for j, length in zip(dpath[1:-1], dl[1:-1]):
        f = length / dl[-1] * sl[-1] if dl[-1] > 0 else 0.0
        k = int(np.clip(np.searchsorted(sl, f, side="right") - 1, 0, len(spath) - 2))
        seg = sl[k + 1] - sl[k]
        w = (f - sl[k]) / seg if seg > 0 else 0.0
        weights[j] = 0.0
        if w > 1 - 1e-9:  # on a source joint: that joint's own rotation drives it
            weights[j, spath[k + 1]] = 1.0
            anchor[j] = spath[k + 1]
            continue
        weights[j, spath[k]] += 1.0 - w
        weights[j, spath[k + 1]] += w
        anchor[j] = spath[k]
        if ds.names[j] in ss.names and ss.names.index(ds.names[j]) in spath:  # a same-named joint of the chain
            anchor[j] = ss.names.index(ds.names[j])


def _lateral(src: HumanoidMap, dst: HumanoidMap, found, weights) -> list:
    """The left–right axis as one more target where a joint's bones include a left/right pair (pelvis → hips, chest
    → clavicles): destination rest ``r_left − r_right`` onto the source's left point minus right point. Where the
    source's pair sits at one place (CMU's clavicles start at the neck), its shoulders give the axis."""
    role = {j: r for r, j in dst.joints.items()}
    out = []
    for c1, _, r1 in found:
        name = role.get(c1, "")
        if not name.startswith("left_"):
            continue
        part = name[len("left_"):]
        for c2, _, r2 in found:
            if role.get(c2) != f"right_{part}":
                continue
            a, b = c1, c2
            if part == "clavicle" and "left_shoulder" in dst.joints:
                s_rest = fk(quat.identity((src.skeleton.num_joints,)), np.zeros(3), src.skeleton)[1]
                pts = weights @ s_rest
                if np.linalg.norm(pts[c1] - pts[c2]) < 1e-3 * src.leg_length():  # one place
                    a, b = dst.joints["left_shoulder"], dst.joints["right_shoulder"]
            out.append((a, b, r1 - r2))
    return out


def _spans(targets) -> bool:
    """Whether the (rest, target) pairs fix a full rotation: two or more bones not on one line, on both skeletons."""
    if len(targets) < 2:
        return False
    for k in (0, 1):
        v = [quat.normalize(np.asarray(t[k], dtype=np.float64)) for t in targets if np.linalg.norm(t[k]) > _EPS]
        if len(v) < 2 or max(np.linalg.norm(np.cross(a, b)) for i, a in enumerate(v) for b in v[i + 1:]) < 0.2:
            return False
    return True


def _aim(hint, targets, fit: bool):
    """World rotation (F, 4) from ``hint`` turned so that the rest vectors point along the targets (F, 3) each."""
    targets = [(r, d) for r, d in targets if np.linalg.norm(r) > _EPS]
    if not targets:
        return hint
    F = hint.shape[0]
    if fit:
        a = np.broadcast_to(np.stack([quat.normalize(r) for r, _ in targets]), (F, len(targets), 3))
        b = quat.normalize(np.stack([d for _, d in targets], axis=1))
        return quat.normalize(_kabsch(np.ascontiguousarray(a), b, hint))
    r, d = max(targets, key=lambda t: np.linalg.norm(t[0]))
    cur = quat.mul_vec(hint, np.broadcast_to(r, (F, 3)))
    ok = (np.linalg.norm(d, axis=-1) > _EPS)[:, None]
    turned = quat.normalize(quat.mul(quat.between(cur, np.where(ok, d, cur)), hint))
    return np.where(ok, turned, hint)


def foot_contacts(positions: np.ndarray, joints: list[int], leg: float, fps: float) -> np.ndarray:
    """(F,) bool: frames where any of ``joints`` is near its lowest height (within 5% of the leg length) and slow
    (under 35% of the leg length per second). ``positions`` (F, J, 3), Y up."""
    F = positions.shape[0]
    out = np.zeros(F, dtype=bool)
    for j in joints:
        y = positions[:, j, 1]
        vel = np.zeros(F)
        if F > 1:
            step = np.linalg.norm(np.diff(positions[:, j], axis=0), axis=-1) * fps
            vel = np.concatenate([step[:1], np.maximum(step[1:], step[:-1]), step[-1:]]) if F > 2 else \
                np.concatenate([step, step])
        out |= (y < np.percentile(y, 5) + 0.05 * leg) & (vel < 0.35 * leg)
    return out


def _runs(mask: np.ndarray):
    idx = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    return list(zip(idx[::2], idx[1::2]))


def _smooth(x: np.ndarray, r: int) -> np.ndarray:
    """A ±r-frame moving average (edges held)."""
    pad = np.pad(x, r, mode="edge")
    return np.convolve(pad, np.ones(2 * r + 1) / (2 * r + 1), mode="valid")


def _smooth_max(x: np.ndarray, r: int) -> np.ndarray:
    """A running maximum over ±r frames, then a ±r moving average (no steps where a correction starts)."""
    pad = np.pad(x, r, mode="edge")
    m = np.max(np.stack([pad[i:i + len(x)] for i in range(2 * r + 1)]), axis=0)
    pad = np.pad(m, r, mode="edge")
    return np.convolve(pad, np.ones(2 * r + 1) / (2 * r + 1), mode="valid")


def _two_bone_ik(sk: Skeleton, g_rot, pos, h: int, k: int, a: int, target, forward=None) -> None:
    """Turn the hip–knee and knee–ankle parts of the leg (world rotations, in place) so that the ankle reaches
    ``target`` (F, 3) where it can; the ankle keeps its world rotation, the knee its bend plane (nudged towards
    ``forward``, the foot's direction, so that a straight leg bends the way the toes point)."""
    H, K, A = pos[:, h], pos[:, k], pos[:, a]
    l1, l2 = np.linalg.norm(K - H, axis=-1), np.linalg.norm(A - K, axis=-1)
    to = target - H
    d = np.clip(np.linalg.norm(to, axis=-1), np.abs(l1 - l2) + 1e-6, (l1 + l2) * (1 - 1e-6))
    u = quat.normalize(to)
    kh = K - H

    def perp(x):
        return x - (x * u).sum(-1, keepdims=True) * u

    v = perp(kh)
    if forward is not None:
        v = v + 0.05 * l1[:, None] * quat.normalize(perp(forward))
    v = quat.normalize(v)
    along = (l1 ** 2 - l2 ** 2 + d ** 2) / (2 * d)
    up = np.sqrt(np.maximum(l1 ** 2 - along ** 2, 0.0))
    K2 = H + along[:, None] * u + up[:, None] * v
    A2 = H + d[:, None] * u
    r1 = quat.between(kh, K2 - H)
    upper = _path(sk, h, k)[:-1]
    lower = _path(sk, k, a)[:-1]
    for j in upper:
        g_rot[:, j] = quat.normalize(quat.mul(r1, g_rot[:, j]))
    r2 = quat.between(quat.mul_vec(r1, A - K), A2 - K2)
    for j in lower:
        g_rot[:, j] = quat.normalize(quat.mul(r2, quat.mul(r1, g_rot[:, j])))


# --- files ------------------------------------------------------------------------------------------------------------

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


def retarget_files(source, template, src_map: dict | None = None, dst_map: dict | None = None,
                   fps: float | None = None, feet: bool = True):
    """``source`` (BvhFile) retargeted onto ``template``'s skeleton (BvhFile): returns (BvhFile in the template's
    hierarchy and channel layout, Retargeter). ``fps``: output rate (default: the template's)."""
    from rsmt.motion.bvh import motion_into_template

    src_roles, src_motion = humanoid_of(source, src_map, source.path or "source clip")
    dst_roles, _ = humanoid_of(template, dst_map, template.path or "template")
    rt = Retargeter.between(src_roles, dst_roles, feet=feet, src_ref=src_motion,
                            dst_ref=template.to_motion(root=dst_roles.name("hips")))
    rate = float(fps or template.fps)
    out = rt.apply(src_motion.resample(rate))
    return motion_into_template(template, out), rt


def run_retarget(args) -> str:
    """``rsmt retarget SRC --to TEMPLATE --out OUT [--map MAP.json] [--fps N] [--no-feet]``."""
    from rsmt.io import check_output_path
    from rsmt.motion.bvh import read_bvh, write_bvh

    check_output_path(args.out)
    if args.fps is not None and not 0 < args.fps <= 1000:
        raise RetargetError(f"--fps must be between 0 and 1000, got {args.fps:g}")
    src_map, dst_map = load_map(args.map) if args.map else ({}, {})
    source, template = read_bvh(args.clip), read_bvh(args.to)
    out, rt = retarget_files(source, template, src_map, dst_map, fps=args.fps, feet=not args.no_feet)
    write_bvh(args.out, out)
    hs, hd = body_height(rt.src), body_height(rt.dst)
    return (f"wrote {args.out}: {out.num_frames} frames at {out.fps:g} fps on {len(template.names)} joints "
            f"(source {len(source.names)} joints at {source.fps:g} fps); body height {hs:.3g} {guess_units(hs)} -> "
            f"{hd:.3g} {guess_units(hd)} (scale {rt.scale:.4g})")
