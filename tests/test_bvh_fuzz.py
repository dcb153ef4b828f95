"""Fuzzing the BVH parser: any text either parses into a consistent BvhFile or raises BvhError — nothing else."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rsmt.errors import BvhError
from rsmt.motion.bvh import BvhFile, format_bvh, parse_bvh

DATA = Path(__file__).parent / "data"
CHANNELS = ["Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"]
FUZZ = settings(max_examples=200, deadline=2000, suppress_health_check=[HealthCheck.too_slow], derandomize=True)


def check(text: str, write_back: bool = True):
    """The property: a BvhFile that is internally consistent, or BvhError. Returns the file or None."""
    try:
        b = parse_bvh(text, "fuzz.bvh")
    except BvhError as e:
        assert str(e).startswith("fuzz.bvh: ")
        return None
    assert isinstance(b, BvhFile)
    J = len(b.names)
    assert J >= 1 and len(b.channels) == J and b.offsets.shape == (J, 3) and b.parents.shape == (J,)
    assert b.parents[0] == -1 and all(0 <= b.parents[j] < j for j in range(1, J))
    total = sum(len(c) for c in b.channels)
    assert b.motion.shape == (b.num_frames, total) and b.num_frames >= 1
    assert b.motion.dtype == np.float64 and np.isfinite(b.motion).all()
    assert np.isfinite(b.offsets).all() and all(np.isfinite(v).all() for v in b.end_sites.values())
    assert np.isfinite(b.frame_time) and b.frame_time > 0 and b.fps > 0
    if write_back:  # whatever parses can be written and read back, and turned into a Motion
        again = check(format_bvh(b), write_back=False)
        assert again is not None
        assert again.names == b.names and again.channels == b.channels and again.parents.tolist() == b.parents.tolist()
        np.testing.assert_allclose(again.motion, b.motion, rtol=1e-6, atol=1e-5)
        assert np.isfinite(b.to_motion().rotations).all()
    return b


# --- generated files -----------------------------------------------------------------------------------------------

finite = st.floats(-1e4, 1e4, allow_nan=False, allow_infinity=False)
name_chars = st.sampled_from("abcXYZ_019:.-")


@st.composite
def hierarchies(draw):
    n = draw(st.integers(1, 7))
    parents = [-1]
    for j in range(1, n):  # depth-first order, as a file lists them: the parent is j-1 or one of its ancestors
        spine = [j - 1]
        while parents[spine[-1]] >= 0:
            spine.append(parents[spine[-1]])
        parents.append(draw(st.sampled_from(spine)))
    names = [f"j{j}" + draw(st.text(name_chars, max_size=4)) for j in range(n)]
    chans = []
    for _ in range(n):
        k = draw(st.integers(0, 6))
        chans.append(draw(st.permutations(CHANNELS))[:k])
    offsets = [[draw(finite) for _ in range(3)] for _ in range(n)]
    ends = {j: [draw(finite) for _ in range(3)] for j in range(n) if draw(st.booleans())}
    frames = draw(st.integers(1, 4))
    total = sum(len(c) for c in chans)
    motion = [[draw(finite) for _ in range(total)] for _ in range(frames)]
    frame_time = draw(st.sampled_from([0.0333333, 0.016667, 0.0083333, 0.04, 1 / 23.976]))
    return names, parents, chans, offsets, ends, frames, frame_time, motion


def render(names, parents, chans, offsets, ends, frames, frame_time, motion, fmt):
    out = ["HIERARCHY"]

    def emit(j, depth):
        ind = " " * depth
        out.append(f"{ind}{'ROOT' if j == 0 else 'JOINT'} {names[j]}")
        out.append(f"{ind}{{")
        out.append(f"{ind} OFFSET " + " ".join(fmt.format(v) for v in offsets[j]))
        if chans[j] or j % 2:
            out.append(f"{ind} CHANNELS {len(chans[j])} {' '.join(chans[j])}")
        for c in range(len(names)):
            if parents[c] == j:
                emit(c, depth + 1)
        if j in ends:
            out.extend([f"{ind} End Site", f"{ind} {{", f"{ind}  OFFSET " + " ".join(fmt.format(v) for v in ends[j]),
                        f"{ind} }}"])
        out.append(f"{ind}}}")

    emit(0, 0)
    out += ["MOTION", f"Frames: {frames}", f"Frame Time: {frame_time:.7g}"]
    out += [" ".join(fmt.format(v) for v in row) or "" for row in motion]
    return "\n".join(out) + "\n"


@FUZZ
@given(hierarchies(), st.sampled_from(["{:.6f}", "{:.17g}", "{:e}"]))
def test_generated_files_parse_exactly(h, fmt):
    names, parents, chans, offsets, ends, frames, frame_time, motion = h
    text = render(*h, fmt=fmt)
    total = sum(len(c) for c in chans)
    b = check(text)
    assert b is not None, text
    assert b.names == names and b.parents.tolist() == parents and b.channels == [list(c) for c in chans]
    np.testing.assert_allclose(b.offsets, offsets, rtol=1e-6, atol=1e-6)
    assert sorted(b.end_sites) == sorted(ends)
    np.testing.assert_allclose(b.motion, np.array(motion).reshape(frames, total), rtol=1e-6, atol=1e-6)
    # what was read can be written and read back
    again = check(format_bvh(b))
    assert again is not None and again.names == b.names and again.channels == b.channels
    np.testing.assert_allclose(again.motion, b.motion, rtol=1e-6, atol=1e-6)
    m = b.to_motion()
    assert m.rotations.shape == (frames, len(names), 4) and np.isfinite(m.rotations).all()


garbage = st.lists(st.sampled_from(list("{}:.-+eE \t\n\r0123456789abcXYZ") + ["nan", "inf", "ROOT", "JOINT", "End",
                                                                            "Site", "OFFSET", "CHANNELS", "MOTION",
                                                                            "Frames:", "Frame Time:", "\x00", "\u00e9",
                                                                            "\u0663", "\u2028", "\x0c", "Xrotation"]),
                   max_size=12).map("".join)


@st.composite
def corrupted(draw):
    h = draw(hierarchies())
    text = render(*h, fmt=draw(st.sampled_from(["{:.6f}", "{:g}"])))
    toks = text.split(" ")
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["drop", "extra", "garbage", "dup", "truncate", "frames"]))
        if kind == "drop" and len(toks) > 1:
            del toks[draw(st.integers(0, len(toks) - 1))]
        elif kind == "extra":
            toks.insert(draw(st.integers(0, len(toks))), draw(st.sampled_from(["1.0", "{", "}", "0", "x", "\n"])))
        elif kind == "garbage":
            i = draw(st.integers(0, len(toks) - 1))
            toks[i] = draw(garbage)
        elif kind == "dup":
            i = draw(st.integers(0, len(toks) - 1))
            toks.insert(i, toks[i])
        elif kind == "truncate":
            s = " ".join(toks)
            toks = s[:draw(st.integers(0, len(s)))].split(" ")
        elif kind == "frames":
            s = " ".join(toks).replace(f"Frames: {h[5]}", f"Frames: {draw(st.sampled_from(['0', '-1', '99', 'x', '2', '', '1e3']))}")
            toks = s.split(" ")
    return " ".join(toks)


@FUZZ
@given(corrupted())
def test_corrupted_generated_files(text):
    check(text)


@FUZZ
@given(st.text(max_size=300))
def test_arbitrary_text(text):
    check(text)
    check("HIERARCHY\n" + text)
    check("HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\n" + text)


# --- mutations of a real file --------------------------------------------------------------------------------------

def _real_text(path, frames=3):
    """A committed clip cut to its first frames (hierarchy untouched), so mutations hit every part of it."""
    text = path.read_text()
    head, body = text.split("MOTION\n", 1)
    lines = body.splitlines()
    return head + "MOTION\n" + f"Frames: {frames}\n" + "\n".join(lines[1:2 + frames]) + "\n"


REAL = {p.name: _real_text(p) for p in [DATA / "100style" / "Angry_FW.bvh", DATA / "bandai" / "dataset-2_run_normal_001.bvh"]}


def test_real_texts_parse():
    for text in REAL.values():
        assert check(text) is not None


@st.composite
def mutations(draw):
    text = REAL[draw(st.sampled_from(sorted(REAL)))]
    for _ in range(draw(st.integers(1, 5))):
        kind = draw(st.sampled_from(["delete", "insert", "replace", "truncate", "delete-span"]))
        i = draw(st.integers(0, len(text)))
        if kind == "delete":
            text = text[:i] + text[i + 1:]
        elif kind == "insert":
            text = text[:i] + draw(st.one_of(st.characters(), garbage)) + text[i:]
        elif kind == "replace":
            text = text[:i] + draw(st.characters()) + text[i + 1:]
        elif kind == "truncate":
            text = text[:i]
        else:
            text = text[:i] + text[i + draw(st.integers(1, 200)):]
    return text


@FUZZ
@given(mutations())
def test_mutated_real_files(text):
    check(text)


@FUZZ
@given(st.sampled_from(sorted(REAL)), st.data())
def test_truncated_real_files(name, data):
    text = REAL[name]
    cut = data.draw(st.integers(0, len(text) - 2))
    b = check(text[:cut])
    if b is not None:  # only a cut inside the last value of the last line can still parse, to the same shape
        assert b.motion.shape == check(text).motion.shape


@pytest.mark.parametrize("text", [
    "HIERARCHY ROOT a { OFFSET 0 0 0 End Site } { OFFSET 1 2 3 } MOTION Frames: 1\nFrame Time: 0.1\n\n",
    "HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 1 Xrotation JOINT b OFFSET 1 2 3 } MOTION\nFrames: 1\nFrame Time: 0.1\n1\n",
    "HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 1 Xrotation End Site OFFSET 1 2 3 } MOTION\nFrames: 1\nFrame Time: 0.1\n1\n",
    "HIERARCHY ROOT a OFFSET 0 0 0 { CHANNELS 1 Xrotation } MOTION\nFrames: 1\nFrame Time: 0.1\n1\n",
    "HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 1 Xrotation } { } MOTION\nFrames: 1\nFrame Time: 0.1\n1\n",
])
def test_block_without_its_brace(text):
    """A ROOT/JOINT/End Site must be followed by '{' (found by fuzzing: the End Site case raised IndexError)."""
    with pytest.raises(BvhError):
        parse_bvh(text, "x.bvh")
