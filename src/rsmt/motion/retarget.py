"""Retargeting motion between humanoid skeletons (any joint count, naming, rest pose, units and frame rate).

Method (pure numpy; the library options we evaluated are listed in ``docs/retarget.md``):

1. **Joint roles** (:func:`rsmt.motion.humanoid.find_roles`): every skeleton gets a map from anatomical roles (``hips``, ``neck``,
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
   scaled source ankle's height and track, so the feet stay on the floor and slide no more than the source's
   (:mod:`rsmt.motion.feet`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rsmt.motion import contacts as contacts_of
from rsmt.motion import quat
from rsmt.motion.feet import (
    _runs,
    _smooth,
    _smooth_max,
    _two_bone_ik,
    ankle_height,
    lift_feet,
    raise_ankle,
    with_world_rotations,
)
from rsmt.motion.humanoid import (
    _EPS,
    ROLES,
    SIDES,
    HumanoidMap,
    RetargetError,
    _path,
    humanoid_of,
)
from rsmt.motion.motion import Motion
from rsmt.motion.skeleton import Skeleton, _kabsch, fk, global_to_local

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

    def to_json(self) -> dict:
        """Everything :meth:`apply` reads, as JSON (exact: float64 values round-trip through JSON); what
        ``rsmt export-onnx --character`` stores for :mod:`rsmt.runtime`."""
        return {"src": self.src.to_json(), "dst": self.dst.to_json(), "weights": self.weights.tolist(),
                "anchor": self.anchor.tolist(), "fit": self.fit.tolist(), "align": self.align.tolist(),
                "aims": [[[int(a), int(b), np.asarray(r, dtype=np.float64).tolist()] for a, b, r in found]
                         for found in self.aims],
                "scale": float(self.scale), "same_name": self.same_name.tolist(), "feet": bool(self.feet),
                "floor_offset": float(self.floor_offset), "toe_lift": float(self.toe_lift),
                "floor_levels": None if self.floor_levels is None else [None if v is None else float(v)
                                                                         for v in self.floor_levels],
                "keep_above_floor": bool(self.keep_above_floor)}

    @classmethod
    def from_json(cls, d: dict) -> "Retargeter":
        levels = d.get("floor_levels")
        return cls(HumanoidMap.from_json(d["src"]), HumanoidMap.from_json(d["dst"]),
                   np.asarray(d["weights"], dtype=np.float64), np.asarray(d["anchor"], dtype=np.int64),
                   [[(int(a), int(b), np.asarray(r, dtype=np.float64)) for a, b, r in found] for found in d["aims"]],
                   np.asarray(d["fit"], dtype=bool), np.asarray(d["align"], dtype=np.float64), float(d["scale"]),
                   np.asarray(d["same_name"], dtype=np.int64), bool(d["feet"]), float(d["floor_offset"]),
                   float(d["toe_lift"]), None if levels is None else tuple(levels), bool(d["keep_above_floor"]))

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
            contact = contacts_of.planted(s_pos, [sa] + ([st] if st is not None else []), self.dst.leg_length(), fps)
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
        out = with_world_rotations(out, g_rot)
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
        out = with_world_rotations(out, g_rot)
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
            raise_ankle(ds, g_rot, pos, (h, k, a), deficit)
            lifted = True
        if not lifted:
            return out
        return with_world_rotations(out, g_rot)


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


# --- files ------------------------------------------------------------------------------------------------------------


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
