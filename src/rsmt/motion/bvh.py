"""BVH reading and writing for any joint layout.

We evaluated the maintained ``pybvh`` (0.9.0) first: it refuses position channels on non-root joints
("pybvh does not model position channels"), and every joint of the Bandai-Namco files has six channels, so it cannot
read our main dataset. This module is a small vectorised reader/writer instead: the hierarchy is tokenised in Python,
the motion block is parsed with one numpy conversion, and every malformed input raises :class:`rsmt.BvhError` with
the file and the problem named.

:class:`BvhFile` keeps the file's exact content (names, offsets, per-joint channel lists, End Sites, raw channel
values), so writing a read file reproduces it. :meth:`BvhFile.to_motion` turns it into a :class:`~rsmt.motion.Motion`
(quaternions and root positions); :func:`motion_to_bvh` goes back, with any channel layout.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rsmt.errors import BvhError
from rsmt.motion import quat
from rsmt.motion.skeleton import Skeleton

_ROT = {"Xrotation": "X", "Yrotation": "Y", "Zrotation": "Z"}
_POS = {"Xposition": 0, "Yposition": 1, "Zposition": 2}
_VALID_CHANNELS = set(_ROT) | set(_POS)
MAX_BYTES = 2 << 30  # a BVH over 2 GiB is not something we are meant to read


@dataclass
class BvhFile:
    """A BVH file as written: hierarchy plus raw channel values ``motion`` (F, C) in file order (degrees, file units)."""

    names: list[str]
    parents: np.ndarray  # (J,) int, -1 for the root
    offsets: np.ndarray  # (J, 3)
    channels: list[list[str]]  # per joint, e.g. ["Xposition", ..., "Zrotation", "Xrotation", "Yrotation"]
    end_sites: dict[int, np.ndarray]  # joint index -> End Site offset (3,)
    frame_time: float
    motion: np.ndarray  # (F, C)
    path: str = ""

    @property
    def num_frames(self) -> int:
        return int(self.motion.shape[0])

    @property
    def fps(self) -> float:
        """Frames per second; snapped to the nearest integer when the file's frame time is a rounded 1/N."""
        return snap_fps(1.0 / self.frame_time)

    def column_offsets(self) -> np.ndarray:
        """Index of each joint's first channel in a motion row, (J,)."""
        counts = np.array([len(c) for c in self.channels])
        return np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(int)

    def skeleton(self) -> Skeleton:
        return Skeleton(list(self.names), self.parents.copy(), self.offsets.copy(), dict(self.end_sites))

    def to_motion(self, root: str | None = None):
        """The file as a :class:`Motion`: local rotations (F, J, 4) and root positions (F, 3).

        ``root`` names the joint to use as root (default: the file's root); the joints above it are folded into its
        global transform and dropped, and so is everything that is not below it (e.g. Bandai-Namco's static
        ``joint_Root``). Position channels are honoured for the root and the folded joints; other joints keep their
        OFFSET as bone vector (files such as Bandai-Namco's only repeat it in their position channels).
        """
        from rsmt.motion.motion import Motion

        F, J = self.num_frames, len(self.names)
        r = 0 if root is None else self._index(root)
        rotations = quat.identity((F, J))
        start = self.column_offsets()
        by_order: dict[str, list[tuple[int, list[int]]]] = {}
        for j, chans in enumerate(self.channels):
            rot_cols = [start[j] + i for i, c in enumerate(chans) if c in _ROT]
            if rot_cols:
                order = "".join(_ROT[c] for c in chans if c in _ROT)
                by_order.setdefault(order, []).append((j, rot_cols))
        for order, items in by_order.items():  # one vectorised conversion per Euler order
            joints = [j for j, _ in items]
            cols = np.array([c for _, c in items])  # (n, k)
            angles = np.deg2rad(self.motion[:, cols])  # (F, n, k)
            if len(order) < 3:  # fewer than three rotation channels: pad with zero rotations
                order = order + "".join(a for a in "XYZ" if a not in order)[: 3 - len(order)]
                angles = np.concatenate([angles, np.zeros((F, len(joints), 3 - angles.shape[-1]))], axis=-1)
            rotations[:, joints] = quat.from_euler(angles, order)
        chain = [r]
        while self.parents[chain[-1]] >= 0:
            chain.append(int(self.parents[chain[-1]]))
        g_rot, g_pos = quat.identity((F,)), np.zeros((F, 3))
        for j in reversed(chain):  # compose root-most first
            g_pos = g_pos + quat.mul_vec(g_rot, self._translation(j))
            g_rot = quat.mul(g_rot, rotations[:, j])
        keep = [j for j in range(J) if j == r or self._is_below(j, r)]
        rotations = rotations[:, keep]
        rotations[:, 0] = g_rot
        return Motion(self.skeleton().subset(keep), rotations, g_pos, self.fps)

    def _index(self, name: str) -> int:
        if name not in self.names:
            raise BvhError(f"{self.path}: no joint named {name!r}")
        return self.names.index(name)

    def _is_below(self, j: int, r: int) -> bool:
        while j >= 0:
            j = int(self.parents[j])
            if j == r:
                return True
        return False

    def _translation(self, j: int) -> np.ndarray:
        """(F, 3) joint translation from its position channels, the OFFSET where it has none."""
        t = np.broadcast_to(self.offsets[j], (self.num_frames, 3)).copy()
        s = self.column_offsets()[j]
        for i, c in enumerate(self.channels[j]):
            if c in _POS:
                t[:, _POS[c]] = self.motion[:, s + i]
        return t


def snap_fps(fps: float) -> float:
    """0.016667 s per frame means 60 fps: snap to an integer rate within 0.01%, keep others (23.976) as they are."""
    r = round(fps)
    return float(r) if r > 0 and abs(fps - r) / fps < 1e-4 else fps


def _fail(path, msg) -> BvhError:
    return BvhError(f"{path}: {msg}")


def read_bvh(path: str | os.PathLike) -> BvhFile:
    """Read a BVH file. Raises :class:`BvhError` naming the file and the problem for any malformed input."""
    path = str(path)
    p = Path(path)
    try:
        if p.is_dir():
            raise _fail(path, "is a directory, not a BVH file")
        if not p.exists():
            raise _fail(path, "no such file")
        if p.stat().st_size > MAX_BYTES:
            raise _fail(path, "file is larger than 2 GiB")
        raw = p.read_bytes()
    except OSError as e:  # permission denied, name too long, I/O error...
        raise _fail(path, f"cannot read: {e.strerror or e}") from None
    if raw.startswith(b"\xef\xbb\xbf"):  # UTF-8 byte order mark, as Windows tools write it
        raw = raw[3:]
    if b"\x00" in raw[:65536]:
        raise _fail(path, "binary data, not a BVH text file")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        text = raw.decode("latin-1")
    return parse_bvh(text, path)


def parse_bvh(text: str, path: str = "<string>") -> BvhFile:
    head, sep, body = text.partition("MOTION")
    if not head.lstrip().upper().startswith("HIERARCHY"):
        raise _fail(path, "does not start with HIERARCHY (not a BVH file)")
    if not sep:
        raise _fail(path, "missing MOTION section")
    names, parents, offsets, channels, end_sites = _parse_hierarchy(head.lstrip()[len("HIERARCHY"):], path)
    frame_time, motion = _parse_motion(body, sum(len(c) for c in channels), path)
    return BvhFile(names, np.array(parents, dtype=int), np.array(offsets, dtype=np.float64).reshape(-1, 3),
                   channels, end_sites, frame_time, motion, path)


def _number(tok: str, path: str, what: str) -> float:
    try:
        v = float(tok)
    except ValueError:
        raise _fail(path, f"non-numeric {what} {tok!r}") from None
    if not math.isfinite(v):
        raise _fail(path, f"non-finite {what} {tok!r}")
    return v


def _parse_hierarchy(text: str, path: str):
    toks = text.split()
    names: list[str] = []
    parents: list[int] = []
    offsets: list[list[float]] = []
    channels: list[list[str]] = []
    end_sites: dict[int, np.ndarray] = {}
    stack: list[int] = []  # open joint blocks; -2 marks an End Site block
    pending: int | None = None  # joint (or -2) declared, waiting for "{"
    i, n = 0, len(toks)

    def need(k: int):
        if i + k > n:
            raise _fail(path, "hierarchy ends in the middle of a joint definition (truncated file?)")

    while i < n:
        t = toks[i]
        if pending is not None and t != "{":
            what = "End Site" if pending == -2 else f"joint {names[pending]!r}"
            raise _fail(path, f"expected '{{' after {what}, got {t!r}")
        if t in ("ROOT", "JOINT"):
            need(2)
            if t == "ROOT" and (names or stack):
                raise _fail(path, "more than one ROOT (only single-root files are supported)")
            if t == "JOINT" and not stack:
                raise _fail(path, "JOINT outside of any ROOT block")
            if stack and stack[-1] == -2:
                raise _fail(path, "JOINT inside an End Site")
            name = toks[i + 1]
            if name in names:
                raise _fail(path, f"duplicate joint name {name!r}")
            names.append(name)
            parents.append(stack[-1] if stack else -1)
            offsets.append([math.nan] * 3)
            channels.append([])
            pending = len(names) - 1
            i += 2
        elif t == "End":
            need(2)
            if toks[i + 1] != "Site":
                raise _fail(path, f"expected 'End Site', got 'End {toks[i + 1]}'")
            if not stack or stack[-1] == -2:
                raise _fail(path, "End Site outside of a joint")
            pending = -2
            i += 2
        elif t == "{":
            if pending is None:
                raise _fail(path, "unexpected '{' in hierarchy")
            stack.append(pending)
            pending = None
            i += 1
        elif t == "}":
            if not stack:
                raise _fail(path, "unbalanced '}' in hierarchy")
            stack.pop()
            i += 1
        elif t == "OFFSET":
            need(4)
            if not stack:
                raise _fail(path, "OFFSET outside of a joint")
            off = [_number(x, path, "OFFSET value") for x in toks[i + 1:i + 4]]
            if stack[-1] == -2:
                end_sites[stack[-2]] = np.array(off)
            else:
                offsets[stack[-1]] = off
            i += 4
        elif t == "CHANNELS":
            need(2)
            if not stack or stack[-1] == -2:
                raise _fail(path, "CHANNELS outside of a joint")
            try:
                k = int(toks[i + 1])
            except ValueError:
                raise _fail(path, f"bad channel count {toks[i + 1]!r}") from None
            if not 0 <= k <= 6:
                raise _fail(path, f"joint {names[stack[-1]]!r} declares {k} channels (0 to 6 allowed)")
            need(2 + k)
            chans = toks[i + 2:i + 2 + k]
            bad = [c for c in chans if c not in _VALID_CHANNELS]
            if bad:
                raise _fail(path, f"unknown channel {bad[0]!r} on joint {names[stack[-1]]!r}")
            if len(set(chans)) != len(chans):
                raise _fail(path, f"repeated channel on joint {names[stack[-1]]!r}")
            channels[stack[-1]] = chans
            i += 2 + k
        else:
            raise _fail(path, f"unexpected token {t!r} in hierarchy")
    if stack or pending is not None:
        raise _fail(path, "hierarchy has an unclosed '{' (truncated file?)")
    if not names:
        raise _fail(path, "hierarchy has no ROOT joint")
    for j, off in enumerate(offsets):
        if any(math.isnan(v) for v in off):
            raise _fail(path, f"joint {names[j]!r} has no OFFSET")
    return names, parents, offsets, channels, end_sites


_FRAMES = re.compile(r"\A\s*Frames\s*:\s*(\S+)\s*\n?", re.IGNORECASE)
_FRAME_TIME = re.compile(r"\A\s*Frame\s+Time\s*:\s*(\S+)[ \t]*", re.IGNORECASE)


def _parse_motion(body: str, num_channels: int, path: str):
    m = _FRAMES.match(body)
    if not m:
        raise _fail(path, "MOTION section has no 'Frames:' line")
    try:
        frames = int(m.group(1))
    except ValueError:
        raise _fail(path, f"bad frame count {m.group(1)!r}") from None
    body = body[m.end():]
    m = _FRAME_TIME.match(body)
    if not m:
        raise _fail(path, "MOTION section has no 'Frame Time:' line")
    frame_time = _number(m.group(1), path, "frame time")
    if not 1e-5 < frame_time < 10.0:
        raise _fail(path, f"frame time {frame_time} s is not a usable rate")
    if frames <= 0:
        raise _fail(path, f"file declares {frames} frames (need at least one)")
    lines = [ln for ln in body[m.end():].splitlines() if ln.strip()]
    if num_channels == 0 and not lines:  # no channels at all: every motion line is empty (as format_bvh writes it)
        return frame_time, np.zeros((frames, 0))
    if len(lines) < frames:
        raise _fail(path, f"file declares {frames} frames but holds {len(lines)} (truncated file?)")
    if len(lines) > frames:
        raise _fail(path, f"file declares {frames} frames but holds {len(lines)} motion lines")
    tokens = " ".join(lines).split()
    if len(tokens) != frames * num_channels:
        counts = np.array([len(ln.split()) for ln in lines])
        bad = int(np.flatnonzero(counts != num_channels)[0])
        raise _fail(path, f"motion line {bad + 1} has {counts[bad]} values, the hierarchy declares {num_channels} channels")
    try:
        motion = np.array(tokens, dtype=np.float64).reshape(frames, num_channels)
    except ValueError:
        bad = next(t for t in tokens if not _is_float(t))
        raise _fail(path, f"non-numeric motion value {bad!r}") from None
    if not np.isfinite(motion).all():
        row = int(np.flatnonzero(~np.isfinite(motion).all(axis=1))[0])
        raise _fail(path, f"motion line {row + 1} holds NaN or infinite values")
    return frame_time, motion


def _is_float(t: str) -> bool:
    try:
        float(t)
        return True
    except ValueError:
        return False


def format_bvh(bvh: BvhFile, precision: int = 6) -> str:
    """The BVH text of ``bvh`` (tab-indented hierarchy, one motion line per frame)."""
    children: dict[int, list[int]] = {j: [] for j in range(len(bvh.names))}
    for j, p in enumerate(bvh.parents):
        if p >= 0:
            children[int(p)].append(j)
    out = ["HIERARCHY"]
    fmt = f"{{:.{precision}f}}"

    def off(v):
        return " ".join(fmt.format(float(x)) for x in v)

    order: list[int] = []  # joints in the order the hierarchy lists them (depth-first)

    def emit(j: int, depth: int):
        order.append(j)
        ind = "\t" * depth
        out.append(f"{ind}{'ROOT' if bvh.parents[j] < 0 else 'JOINT'} {bvh.names[j]}")
        out.append(f"{ind}{{")
        out.append(f"{ind}\tOFFSET {off(bvh.offsets[j])}")
        if bvh.channels[j]:
            out.append(f"{ind}\tCHANNELS {len(bvh.channels[j])} {' '.join(bvh.channels[j])}")
        for c in children[j]:
            emit(c, depth + 1)
        if j in bvh.end_sites:
            out.append(f"{ind}\tEnd Site")
            out.append(f"{ind}\t{{")
            out.append(f"{ind}\t\tOFFSET {off(bvh.end_sites[j])}")
            out.append(f"{ind}\t}}")
        out.append(f"{ind}}}")

    emit(0, 0)
    out.append("MOTION")
    out.append(f"Frames: {bvh.num_frames}")
    out.append(f"Frame Time: {bvh.frame_time:.10g}")
    # motion columns follow the hierarchy's joint order, which differs from the index order when the joints are
    # listed parents-first but not depth-first
    start = bvh.column_offsets()
    cols = np.concatenate([start[j] + np.arange(len(bvh.channels[j])) for j in order]).astype(int)
    body = np.char.mod(f"%.{precision}f", bvh.motion[:, cols])
    out.extend(" ".join(row) for row in body)
    return "\n".join(out) + "\n"


def write_bvh(path: str | os.PathLike, bvh: BvhFile, precision: int = 6) -> None:
    """Write atomically: the file appears complete or not at all."""
    from rsmt.io import atomic_write_text

    if bvh.parents[0] != -1 or (bvh.parents[1:] < 0).any():
        raise BvhError(f"{path}: joint 0 must be the only root")
    atomic_write_text(path, format_bvh(bvh, precision))


def _encode(names, channels, rotations, translations) -> np.ndarray:
    """Channel values (F, C) for local rotations (F, J, 4) and translations (F, J, 3) in the given layout."""
    F = rotations.shape[0]
    cols = []
    for j, chans in enumerate(channels):
        order = "".join(_ROT[c] for c in chans if c in _ROT)
        if order and len(order) != 3:
            raise BvhError(f"joint {names[j]!r}: writing needs 0 or 3 rotation channels, got {len(order)}")
        euler = np.rad2deg(quat.to_euler(rotations[:, j], order)) if order else None
        r = 0
        for c in chans:
            if c in _POS:
                cols.append(translations[:, j, _POS[c]])
            else:
                cols.append(euler[:, r])
                r += 1
    return np.stack(cols, axis=1) if cols else np.zeros((F, 0))


def motion_to_bvh(motion, channels: list[list[str]] | None = None, end_sites: dict | None = None) -> BvhFile:
    """A BvhFile for ``motion``. ``channels`` gives the per-joint layout (default: root 6 ``X/Y/Z position, Z X Y
    rotation``, others 3 ``Z X Y``). Non-root position channels are written as the joint's offset."""
    sk = motion.skeleton
    J, F = sk.num_joints, motion.num_frames
    if channels is None:
        channels = [["Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"]] + \
                   [["Zrotation", "Xrotation", "Yrotation"] for _ in range(J - 1)]
    if len(channels) != J:
        raise BvhError(f"channel layout has {len(channels)} joints, motion has {J}")
    trans = np.broadcast_to(sk.offsets, (F, J, 3)).copy()
    trans[:, 0] = motion.root_positions
    data = _encode(sk.names, channels, motion.rotations, trans)
    return BvhFile(list(sk.names), sk.parents.copy(), sk.offsets.copy(), [list(c) for c in channels],
                   dict(sk.end_sites if end_sites is None else end_sites), 1.0 / motion.fps, data)


def motion_into_template(template: BvhFile, motion) -> BvhFile:
    """``motion`` written in ``template``'s hierarchy and channel layout (e.g. the input clip of a transition).

    The motion's skeleton may be a re-rooted part of the template's (Bandai-Namco's files without their static
    ``joint_Root``): joints above the motion's root keep the template's first-frame values, and the root's channels
    are expressed relative to them. Joints outside the motion keep their first-frame values too.
    """
    names = motion.skeleton.names
    missing = [n for n in names if n not in template.names]
    if missing:
        raise BvhError(f"{template.path}: no joint {missing[0]!r}: the motion does not fit this file's skeleton")
    first = BvhFile(template.names, template.parents, template.offsets, template.channels, template.end_sites,
                    template.frame_time, template.motion[:1], template.path)
    F, J = motion.num_frames, len(template.names)
    full = first.to_motion()  # local rotations of the template's first frame
    rotations = np.broadcast_to(full.rotations, (F, J, 4)).copy()
    trans = np.stack([first._translation(j)[0] for j in range(J)])
    trans = np.broadcast_to(trans, (F, J, 3)).copy()
    r = template.names.index(names[0])
    g_rot, g_pos = quat.identity(()), np.zeros(3)
    j = int(template.parents[r])
    chain = []
    while j >= 0:
        chain.append(j)
        j = int(template.parents[j])
    for a in reversed(chain):  # the template's (static) transform above the motion's root
        g_pos = g_pos + quat.mul_vec(g_rot, trans[0, a])
        g_rot = quat.mul(g_rot, rotations[0, a])
    for k, name in enumerate(names):
        rotations[:, template.names.index(name)] = motion.rotations[:, k]
    rotations[:, r] = quat.mul(quat.inv(g_rot), motion.rotations[:, 0])
    trans[:, r] = quat.mul_vec(quat.inv(g_rot) + np.zeros((F, 4)), motion.root_positions - g_pos)
    data = _encode(template.names, template.channels, rotations, trans)
    return BvhFile(list(template.names), template.parents.copy(), template.offsets.copy(),
                   [list(c) for c in template.channels], dict(template.end_sites), 1.0 / motion.fps, data)
