"""``rsmt prepare --dataset folder``: a folder of BVH files of any humanoid skeleton, styles from subfolders or a
labels.csv, the skeleton description found from the hierarchy; then the same training commands."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from rsmt.cli import main
from rsmt.data import registry
from rsmt.data.folder import scan_folder, spec_from_clip
from rsmt.motion.bvh import format_bvh, read_bvh
from rsmt.motion.spec import SkeletonSpec

DATA = Path(__file__).parent / "data"


def _cut(src: Path, out: Path, start: int, count: int) -> None:
    bvh = read_bvh(src)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(format_bvh(replace(bvh, motion=bvh.motion[start:start + count])))


@pytest.fixture
def style_folder(tmp_path):
    """DIR/<style>/*.bvh: two 100STYLE takes cut in two, a style each."""
    root = tmp_path / "mine"
    for style, take in (("angry", "Angry_FW"), ("elated", "Elated_FW")):
        for k in range(2):
            _cut(DATA / "100style" / f"{take}.bvh", root / style / f"{take}_{k}.bvh", 240 * k, 240)
    return root


@pytest.mark.parametrize("name,bundled", [("100style", "100style"), ("bandai", "bandai")])
def test_spec_from_the_hierarchy_matches_the_bundled_descriptions(name, bundled):
    """The description found from a clip's joints is the one written by hand for the two bundled datasets."""
    path = {"100style": DATA / "100style" / "Angry_FW.bvh", "bandai": DATA / "bandai" / "dataset-2_walk_normal_001.bvh"}
    found, known = spec_from_clip(path[name]), SkeletonSpec.load(bundled)
    assert found.root == known.root and tuple(found.hips) == tuple(known.hips) and found.feet == known.feet
    assert set(found.rotation_represented) == set(known.rotation_represented)
    assert found.joints == known.joints


def test_cmu_and_mixamo_descriptions_bind_and_mirror():
    from rsmt.motion.spec import mirror

    for path in (DATA / "cmu" / "01_01.bvh", DATA / "mixamo" / "idle.bvh"):
        spec = spec_from_clip(path)
        motion = read_bvh(path).to_motion(root=spec.root)
        bound = spec.bind(motion.skeleton)
        twice = mirror(mirror(motion, bound), bound)
        assert abs(twice.positions() - motion.positions()).max() < 1e-6
    assert ("LHipJoint", "RHipJoint") in spec_from_clip(DATA / "cmu" / "01_01.bvh").pairs


def test_styles_from_subfolders_and_labels(style_folder, tmp_path):
    clips = scan_folder(style_folder)
    assert sorted({c.style for c in clips}) == ["angry", "elated"]
    assert [c.split for c in clips if c.style == "angry"] == ["train", "test"]
    assert registry.detect(style_folder).name == "folder"
    # labels.csv: a CMU clip (31 joints, 120 fps), its own styles, contents and splits
    root = tmp_path / "cmu"
    for k in range(3):  # the whole 4 s clip each time (120 frames at 30 fps)
        _cut(DATA / "cmu" / "01_01.bvh", root / "takes" / f"t{k}.bvh", 0, 480)
    (root / "labels.csv").write_text("file,style,content,split\ntakes/t0.bvh,playful,jump,train\n"
                                     "takes/t1.bvh,calm,walk,train\ntakes/t2.bvh,calm,walk,test\n")
    clips = scan_folder(root)
    assert [(c.style, c.content, c.split) for c in clips] == [("playful", "jump", "train"), ("calm", "walk", "train"),
                                                              ("calm", "walk", "test")]
    assert [c.name for c in scan_folder(root, ["walk"])] == ["takes_t1", "takes_t2"]
    out = tmp_path / "cache"
    assert main(["prepare", "--dataset", "folder", "--root", str(root), "--out", str(out)]) == 0
    meta = json.loads((out / "meta.json").read_text())
    assert meta["spec"]["root"] == "Hips" and len(meta["skeleton"]["names"]) == 31


def test_bad_folders_are_one_line_errors(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    empty = ["prepare", "--dataset", "folder", "--root", str(tmp_path / "empty"), "--out", str(tmp_path / "c")]
    assert main(empty) == 2
    assert "no BVH files" in capsys.readouterr().err
    root = tmp_path / "bad"
    root.mkdir()
    (root / "labels.csv").write_text("file,style\nmissing.bvh,calm\n")
    assert main(["prepare", "--dataset", "folder", "--root", str(root), "--out", str(tmp_path / "c")]) == 2
    err = capsys.readouterr().err
    assert "missing.bvh does not exist" in err and err.count("\n") == 1


def test_folder_to_trained_models(style_folder, tmp_path, monkeypatch):
    """The guide's commands on a tiny folder: prepare, train the phase model, label, train the manifold and the
    sampler (a step or two each), benchmark."""
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    cache, runs = tmp_path / "cache", tmp_path / "runs"
    assert main(["prepare", "--dataset", "folder", "--root", str(style_folder), "--out", str(cache)]) == 0
    assert main(["train", "phase", "--data", str(cache), "--out", str(runs / "phase"), "--max-steps", "2",
                 "--batch-size", "4", "--device", "cpu"]) == 0
    assert main(["label-phase", "--data", str(cache), "--phase", str(runs / "phase")]) == 0
    assert main(["train", "manifold", "--config", "small", "--data", str(cache), "--out", str(runs / "manifold"),
                 "--max-steps", "1", "--device", "cpu"]) == 0
    assert main(["train", "sampler", "--config", "small", "--manifold", str(runs / "manifold"), "--data", str(cache),
                 "--out", str(runs / "sampler"), "--max-steps", "1", "--device", "cpu"]) == 0
    config = json.loads((runs / "sampler" / "config.json").read_text())
    assert config["spec"]["root"] == "Hips" and len(config["skeleton"]["names"]) == 23
    assert config["phase_model"] == str((runs / "phase").resolve())  # the engine labels its clips with it
    assert main(["benchmark", "--data", str(cache), "--checkpoint", str(runs / "sampler"), "--classifier", "none",
                 "--lengths", "10", "--seeds", "1", "--no-conditions", "--json", str(tmp_path / "bench.json")]) == 0
    assert "rsmt" in json.loads((tmp_path / "bench.json").read_text())["methods"]
