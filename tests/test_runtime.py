"""rsmt.runtime, the exported graphs without torch: the same transition as `rsmt transition` (the model's skeleton,
and a Mixamo and a CMU character through `rsmt export-onnx --character`), run in a process where torch (and scipy)
cannot be imported, and one-line errors for bad input."""

import argparse
import json
import subprocess
import sys

import numpy as np
import pytest

from rsmt.cli import main
from rsmt.errors import DataError, RsmtError
from rsmt.motion.bvh import motion_into_template, read_bvh, write_bvh

from conftest import DATA

BANDAI = DATA / "bandai"
WALK, RUN, ACTIVE = (BANDAI / f"dataset-2_{n}_001.bvh" for n in ("walk_normal", "run_normal", "walk_active"))
MIXAMO, CMU = DATA / "mixamo" / "idle.bvh", DATA / "cmu" / "01_01.bvh"
# (character, context frame, target frame, style clip): frames of the files; Mixamo's 69-frame idle is too short to
# be a style clip (4 s), so its style is a Bandai clip (of the model's skeleton)
CHARACTERS = {"mixamo": (MIXAMO, 40, 68, ACTIVE), "cmu": (CMU, 200, 400, CMU)}
WORLD_CM = 0.1  # tests/test_onnx.py's bound of the folded step's world pose on the float64 sampler


@pytest.fixture(scope="module")
def exports(tmp_path_factory):
    """The bundled model exported by the command for the Mixamo character (its graphs also serve the model's
    skeleton); for CMU the same graphs beside the character file the command writes for it (character_entry)."""
    import shutil

    from rsmt.export.onnx import character_entry
    from rsmt.inference.transition import Transition
    from rsmt.io import atomic_write_json

    path = tmp_path_factory.mktemp("mixamo") / "m.onnx"
    assert main(["export-onnx", "--out", str(path), "--character", str(MIXAMO)]) == 0
    cmu = tmp_path_factory.mktemp("cmu") / "m.onnx"
    for f in path.parent.iterdir():
        if f.name != "m.character.json":
            shutil.copy(f, cmu.parent / f.name)
    e = Transition()
    entry = character_entry(CMU, e.skeleton, e.spec.spec)
    atomic_write_json(cmu.with_suffix(".character.json"), entry)
    sc = json.loads(cmu.with_suffix(".json").read_text())
    sc.update(character_joints=entry["joints"], character_units=entry["units"])
    atomic_write_json(cmu.with_suffix(".json"), sc)
    return {"mixamo": path, "cmu": cmu}


def _cli(tmp_path, context, target, frames, style, name="ref.bvh"):
    from rsmt.commands.transition import run_transition

    out = tmp_path / name
    run_transition(argparse.Namespace(context=context, target=target, frames=frames, style=str(style), out=str(out),
                                      preview=None, offset=None, attention=None, seed=0, checkpoint=None,
                                      style_strength=None, map=None))
    return out


def _positions(path, root):
    return read_bvh(path).to_motion(root=root).positions()


def test_the_runtime_steps_as_the_engine_and_labels_the_phase_as_it_does(exports):
    """Phase labels from the exported phase model, the style features and 30 steps of the graphs (the same world
    inputs) give what Transition gives, within the ONNX tests' bounds."""
    from rsmt.inference.transition import Transition
    from rsmt.runtime import Runtime

    rt, e = Runtime(exports["mixamo"], threads=1), Transition()
    clip = read_bvh(WALK).to_motion(root="Hips").resample(30)
    p_rt, p_e = rt.phase_of(clip), e.phase_of(clip)
    assert p_rt.shape == p_e.shape and np.abs(p_rt - p_e).max() < 1e-4 * np.abs(p_e).max()  # measured 1e-5
    style = e.style_features(clip)
    assert np.array_equal(rt.style_features(clip), style)
    g_rot, g_pos = clip.fk()
    args = (g_pos[None, 20:30], g_rot[None, 20:30], p_e[None, 20:30], g_pos[None, 68:70], g_rot[None, 68:70], 30,
            style[None])
    rt.start(*args)
    e.start(*args)
    while not rt.done:
        a, b = rt.step(), e.step()
        assert np.abs(a.positions - b.positions.numpy()).max() < 1e-3  # cm, world (measured 6e-5)
        assert np.abs(a.rotations - b.rotations.numpy()).max() < 1e-4
    assert np.abs(rt.generated()[0] - e.generated().positions.numpy()).max() < 1e-3


def test_a_runtime_transition_on_the_models_skeleton_is_rsmt_transitions(exports, tmp_path):
    """BVH in, BVH out: Runtime.transition writes what `rsmt transition` writes on the same clips, every joint of
    every frame within the folded step's world bound (measured 0.015 cm: a knee in the leg's solve near full
    extension, float64 here against the engine's float32)."""
    from rsmt.runtime import Runtime

    ref = _cli(tmp_path, f"{WALK}:40", f"{RUN}:60", 30, ACTIVE)
    bvh, motion = Runtime(exports["mixamo"], threads=1).transition(WALK, 40, RUN, 60, 30, ACTIVE)
    write_bvh(tmp_path / "rt.bvh", bvh)
    a, b = _positions(tmp_path / "rt.bvh", "Hips"), _positions(ref, "Hips")
    assert a.shape == b.shape == (40, 21, 3) and motion.num_frames == 40
    assert np.abs(a - b).max() < WORLD_CM


@pytest.mark.parametrize("name", sorted(CHARACTERS))
def test_a_character_transition_from_arrays_is_rsmt_transition_on_its_clip(exports, tmp_path, name):
    """export-onnx --character: the character's own local rotations and root positions in, the character's out, the
    retargeting onto the model and back in numpy; the same as `rsmt transition` on that clip, within 1e-3 cm of
    world positions on every joint and frame (measured 9e-5)."""
    from rsmt.runtime import Runtime

    clip, cf, tf, style = CHARACTERS[name]
    rt = Runtime(exports[name], threads=1)
    sc, ch = rt.sidecar, rt.character
    assert sc["character_joints"] == ch.skeleton.names and sc["character_units"] == {"mixamo": "cm",
                                                                                    "cmu": "units"}[name]
    entry = json.loads(exports[name].with_suffix(".character.json").read_text())
    assert entry["joints"][0] == ch.skeleton.names[0] and len(entry["joints"]) == {"mixamo": 55, "cmu": 31}[name]
    if name == "mixamo":
        assert any("Index" in j for j in entry["unmapped_joints"])  # fingers: placed as the retargeter places them
    bvh = read_bvh(clip)
    m = bvh.to_motion(root=ch.skeleton.names[0])
    arrays = (m.rotations, m.root_positions)
    sty = arrays if style == clip else rt.load_clip(style)[1]
    out = rt.character_transition(arrays, cf, arrays, tf, 30, sty)
    assert out.skeleton.names == ch.skeleton.names and out.fps == bvh.fps
    assert out.rotations.shape[1:] == (len(ch.skeleton.names), 4) and out.root_positions.shape[1] == 3
    ref = _cli(tmp_path, f"{clip}:{cf}", f"{clip}:{tf}", 30, style)
    write_bvh(tmp_path / "rt.bvh", motion_into_template(bvh, out))
    cm = ch.into.scale  # the model's cm per character unit
    a, b = _positions(tmp_path / "rt.bvh", ch.skeleton.names[0]), _positions(ref, ch.skeleton.names[0])
    assert a.shape == b.shape
    assert np.abs(a - b).max() * cm < 1e-3
    target = m.positions()[tf, 0]
    # the last frame lands on the target: 0.0 cm on the model's skeleton; back on the character the retargeter puts
    # the root where the character's hip joints sit at the model's (measured 1.3 cm Mixamo, 1.7 cm CMU)
    assert np.linalg.norm(out.positions()[-1, 0] - target) * cm < 2.5


RUN_WITHOUT_TORCH = """
import sys
sys.modules["torch"] = None  # import torch (or scipy) fails: the runtime's install has neither
sys.modules["scipy"] = None
import numpy as np
from rsmt.motion.bvh import read_bvh
from rsmt.runtime import Runtime
export, walk, run, active, mixamo, out = sys.argv[1:]
rt = Runtime(export, threads=1)
bvh, _ = rt.transition(walk, 40, run, 60, 30, active)
m = read_bvh(mixamo).to_motion(root=rt.character.skeleton.names[0])
arrays = (m.rotations, m.root_positions)
char = rt.character_transition(arrays, 40, arrays, 68, 30, rt.load_clip(active)[1])
np.savez(out, model=bvh.to_motion(root="Hips").positions(), character=char.positions())
assert not any(k == "torch" or k.startswith("torch.") for k, v in sys.modules.items() if v is not None)
print("ok")
"""


def _in_process(exports):
    """(model-skeleton BVH, character Motion) of RUN_WITHOUT_TORCH's two transitions, run here, with torch at hand."""
    from rsmt.runtime import Runtime

    rt = Runtime(exports["mixamo"], threads=1)
    bvh, _ = rt.transition(WALK, 40, RUN, 60, 30, ACTIVE)
    m = read_bvh(MIXAMO).to_motion(root=rt.character.skeleton.names[0])
    arrays = (m.rotations, m.root_positions)
    return bvh, rt.character_transition(arrays, 40, arrays, 68, 30, rt.load_clip(ACTIVE)[1])


def test_the_runtime_runs_where_torch_and_scipy_cannot_be_imported(exports, tmp_path):
    """Both transitions (BVH files of the model's skeleton, the Mixamo character's arrays) in a subprocess without
    torch and scipy give the in-process results (the character's exactly)."""
    npz = tmp_path / "out.npz"
    done = subprocess.run([sys.executable, "-c", RUN_WITHOUT_TORCH, str(exports["mixamo"]), str(WALK), str(RUN),
                           str(ACTIVE), str(MIXAMO), str(npz)], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr[-3000:]
    bvh, char = _in_process(exports)
    got = np.load(npz)
    assert np.array_equal(got["character"], char.positions())
    # the BVH's Euler angles come from numpy there (rsmt.motion.quat.to_euler_numpy), from scipy here: 2e-13 cm
    assert np.abs(got["model"] - bvh.to_motion(root="Hips").positions()).max() < 1e-9


def test_bad_input_is_one_line(exports, tmp_path, capsys):
    from rsmt.runtime import Runtime

    with pytest.raises(RsmtError, match="no exported graphs"):
        Runtime(tmp_path)
    rt = Runtime(exports["cmu"], threads=1)
    m = read_bvh(CMU).to_motion(root="Hips")
    good = (m.rotations, m.root_positions)
    with pytest.raises(DataError, match=r"rotations must be \(T, 31, 4\)"):
        rt.character_transition((m.rotations[:, :5], m.root_positions), 200, good, 400, 30, good)
    with pytest.raises(DataError, match="outside the clip"):
        rt.character_transition(good, 200, good, 900, 30, good)
    with pytest.raises(DataError, match="frames must be between"):
        rt.character_transition(good, 200, good, 400, 0, good)
    # the model's own skeleton is no character; a missing file: exit 2, one line, nothing written
    for clip, says in ((WALK, "model's own skeleton"), (tmp_path / "none.bvh", "none.bvh")):
        out = tmp_path / "x" / "m.onnx"
        out.parent.mkdir(exist_ok=True)
        assert main(["export-onnx", "--out", str(out), "--character", str(clip)]) == 2
        err = capsys.readouterr().err.strip()
        assert says in err and len(err.splitlines()) == 1 and not list(out.parent.iterdir())
    assert main(["export-onnx", "--out", str(out), "--map", str(tmp_path / "map.json")]) == 2
    assert "--map gives the joint roles of --character" in capsys.readouterr().err


@pytest.mark.slow
def test_the_runtime_runs_in_a_venv_without_torch(exports, tmp_path):
    """A fresh venv with rsmt (no dependencies), numpy and onnxruntime alone, pinned by constraints.txt (pip's own
    configuration finds them): the BVH transition and the character's give what they give here."""
    from pathlib import Path

    ROOT = Path(__file__).resolve().parents[1]
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    pip = [str(py), "-m", "pip", "install", "-q", "-c", str(ROOT / "constraints.txt")]
    subprocess.run([*pip, "--no-deps", str(ROOT)], check=True, capture_output=True)
    subprocess.run([*pip, "numpy>=2.0,<3", "onnxruntime>=1.18,<2"], check=True, capture_output=True)
    assert subprocess.run([str(py), "-c", "import torch"], capture_output=True).returncode != 0
    assert subprocess.run([str(py), "-c", "import scipy"], capture_output=True).returncode != 0
    npz = tmp_path / "out.npz"
    done = subprocess.run([str(py), "-c", RUN_WITHOUT_TORCH, str(exports["mixamo"]), str(WALK), str(RUN),
                           str(ACTIVE), str(MIXAMO), str(npz)], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr[-3000:]
    bvh, char = _in_process(exports)
    got = np.load(npz)
    assert np.abs(got["character"] - char.positions()).max() < 1e-9
    assert np.abs(got["model"] - bvh.to_motion(root="Hips").positions()).max() < 1e-9
