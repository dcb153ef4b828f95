"""The studio's requests as arrays, without state: an upload's checks before it is parsed, the target moved by the
page's handle, a crowd's layout, the interpolation baseline, the graphs' inputs and their encoding in JSON."""

from __future__ import annotations

import base64
import re

import numpy as np

from rsmt.errors import DataError

MAX_BVH_JOINTS = 1000  # an upload declaring more is refused before it is parsed
MAX_BVH_FRAMES = 200_000  # likewise (an hour at 60 fps), declared or as motion lines
MAX_BVH_VALUES = 20_000_000  # frames x channels (160 MB as float64): a clip of 60 joints at 120 fps for 15 min
_JOINT = re.compile(rb"\b(?:ROOT|JOINT)\b")
_CHANNELS = re.compile(rb"\bCHANNELS\s+(\d{1,6})")
_FRAMES = re.compile(rb"MOTION\s+Frames\s*:\s*(\S{1,32})", re.IGNORECASE)
_BREAKS = "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"  # what str.splitlines splits at (the parser's lines)


def step_inputs(spec, phase_scale, cp, cr, ph, tp, tr, style):
    """The inputs of the exported graphs for a batch of transitions (world arrays as ``OnnxRunner.start`` takes them):
    the window frame and its frames in float64, then :func:`rsmt.export.packing.folded_inputs`."""
    from rsmt.data.runner import window_frames
    from rsmt.export.packing import folded_inputs

    f64 = lambda x: np.asarray(x, dtype=np.float64)  # noqa: E731
    return folded_inputs(window_frames(spec, *map(f64, (cp, cr, tp, tr))), f64(ph), f64(style), phase_scale)


def encode(x) -> dict:
    """A float32 array as JSON: its dims and its little-endian bytes in base64 (exact, a third of decimal's size)."""
    x = np.ascontiguousarray(x, dtype="<f4")
    return {"dims": list(x.shape), "b64": base64.b64encode(x.tobytes()).decode("ascii")}


def moved_target(t_pos, t_rot, offset, turn):
    """The target's two frames (world) turned by ``turn`` degrees about +Y around its root
    (:func:`rsmt.motion.turn.turned`) and moved by ``offset`` (dx, dz): the page's ground handle."""
    from rsmt.motion.turn import turned

    t_pos = turned(t_pos, turn, pivot=t_pos[-1, 0]) + np.array([offset[0], 0.0, offset[1]])
    return t_pos, turned(t_rot, turn)


def place_crowd(cp, tp, tr, seed: int, spacing: float) -> None:
    """A crowd (B > 1, in place): each character on its own spot of a grid ``spacing`` cm apart, its target turned
    and moved a little (drawn from ``seed``)."""
    from rsmt.data.features import yaw_quat
    from rsmt.motion import quat

    B = cp.shape[0]
    rng = np.random.default_rng(seed)
    side = int(np.ceil(np.sqrt(B)))
    for k in range(B):
        shift = np.array([(k % side - (side - 1) / 2) * spacing, 0.0, (k // side) * -spacing])
        a = rng.uniform(-0.6, 0.6)
        q = yaw_quat(np.array(a))
        piv = tp[k, -1, 0] * np.array([1.0, 0.0, 1.0])
        jitter = np.array([rng.uniform(-40, 40), 0.0, rng.uniform(-40, 40)])
        tp[k] = quat.mul_vec(np.broadcast_to(q, tp[k].shape[:-1] + (4,)), tp[k] - piv) + piv + jitter + shift
        tr[k] = quat.mul(np.broadcast_to(q, tr[k].shape), tr[k])
        cp[k] = cp[k] + shift


def interpolation(sk, cp, cr, tp, tr, frames: int) -> np.ndarray:
    """The interpolation baseline (:func:`rsmt.motion.interpolate.interpolated`, the benchmark's) from the last
    context frame to the target: world positions (frames, J, 3)."""
    from rsmt.motion.interpolate import interpolated
    from rsmt.motion.skeleton import global_to_local

    return interpolated(cp[-1, 0], global_to_local(cr[-1], sk), tp[-1, 0], global_to_local(tr[-1], sk), frames,
                        sk)[0]


def upload_name(name: str | None) -> str:
    """An uploaded file's name as the clip list shows it: its last path part (either slash), printable, at most 100
    characters."""
    name = re.split(r"[/\\]", name or "")[-1]
    name = "".join(ch if ch.isprintable() else "_" for ch in name).strip()[:100]
    return name if name.strip(".") else "upload.bvh"


def bvh_text(body: bytes, name: str) -> str:
    """An upload's text, refused (a one-line DataError) before any parse where it is binary, or declares more joints
    or frames than the studio takes (counted without allocating)."""
    if b"\x00" in body[:65536]:
        raise DataError(f"{name}: binary data, not a BVH text file")
    head_end = body.find(b"MOTION")
    for k, _ in enumerate(_JOINT.finditer(body, 0, len(body) if head_end < 0 else head_end)):
        if k == MAX_BVH_JOINTS:
            raise DataError(f"{name}: more than {MAX_BVH_JOINTS} joints (the studio takes up to {MAX_BVH_JOINTS})")
    m = _FRAMES.search(body, max(head_end, 0))
    if m and m.group(1).isdigit():
        frames = int(m.group(1))
        if frames > MAX_BVH_FRAMES:
            raise DataError(f"{name}: declares {frames} frames (the studio takes up to {MAX_BVH_FRAMES})")
        channels = sum(int(c) for c in _CHANNELS.findall(body, 0, head_end))
        if frames * channels > MAX_BVH_VALUES:
            raise DataError(f"{name}: {frames} frames of {channels} channels is {frames * channels} values (the "
                            f"studio takes up to {MAX_BVH_VALUES})")
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError:
        text = body.decode("latin-1")
    # the motion lines counted (each break character scanned, nothing allocated): a file holding more lines than it
    # declares is refused before the parser splits them
    start = max(text.find("MOTION"), 0)
    lines = sum(text.count(c, start) for c in _BREAKS) - text.count("\r\n", start)
    if lines > MAX_BVH_FRAMES + 3:
        raise DataError(f"{name}: holds {lines} lines of motion (the studio takes up to {MAX_BVH_FRAMES} frames)")
    return text
