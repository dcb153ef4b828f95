"""A dataset source is one registry entry: registering a toy source reaches the CLI's choices and help, the benchmark's
layout guess, the skeleton guess, the clip loader, `rsmt prepare` and the error messages that list the known ones."""

import json
from importlib import resources
from pathlib import Path

import pytest

from rsmt.cli import _parser, main
from rsmt.data import registry
from rsmt.data.clips import load_clip
from rsmt.data.prepare import prepare
from rsmt.data.sources import ClipSource
from rsmt.errors import DataError, SkeletonError
from rsmt.evaluation.benchmark import _guess_layout
from rsmt.motion.bvh import read_bvh
from rsmt.motion.spec import guess_spec

DATA = Path(__file__).parent / "data"
ANGRY = DATA / "100style" / "Angry_FW.bvh"


def _renamed(text: str) -> str:
    """100STYLE joint names that no bundled description knows (LeftHip -> LftHip, ...)."""
    return text.replace("Left", "Lft").replace("Right", "Rgt")


@pytest.fixture
def toy(tmp_path, monkeypatch):
    """A toy source: folders with a TOY marker file and *.bvh clips on a renamed 100STYLE skeleton."""
    monkeypatch.setattr(registry, "_REGISTRY", dict(registry._REGISTRY))  # registered for this test only
    desc = json.loads(resources.files("rsmt.data").joinpath("skeletons", "100style.json").read_text())
    desc = json.loads(_renamed(json.dumps(desc)))
    desc["name"] = "toy"
    desc["pairs"] = [[a, a.replace("Lft", "Rgt")] for a in sorted(set(_renamed(ANGRY.read_text()).split()))
                     if a.startswith("Lft")]
    (tmp_path / "toy.json").write_text(json.dumps(desc))
    root = tmp_path / "toy-data"
    root.mkdir()
    (root / "TOY").write_text("")
    (root / "walk.bvh").write_text(_renamed(ANGRY.read_text()))

    def scan(root, contents=None):
        root = Path(root)
        if not (root / "TOY").exists():
            raise DataError(f"{root}: not a toy folder")
        return [ClipSource(p, p.stem, "angry", "walk") for p in sorted(root.glob("*.bvh"))]

    source = registry.register(registry.Source("toy", scan, lambda r: (r / "TOY").exists(), described="a toy folder",
                                             skeleton=str(tmp_path / "toy.json"), default_contents="every clip"))
    return source, root


def test_a_registered_source_is_known_everywhere(toy, tmp_path, capsys):
    source, root = toy
    assert registry.names() == ["bandai", "100style", "folder", "toy"]
    with pytest.raises(ValueError, match="already registered"):
        registry.register(source)
    # the CLI: --dataset choices of prepare and benchmark, the skeleton and content help
    for command in (["prepare", "--root", str(root), "--out", str(tmp_path / "c")], ["benchmark", "--data", str(root),
                                                                                   "--json", str(tmp_path / "b.json")]):
        assert main([*command, "--dataset", "nope"]) == 2
        assert "'toy'" in capsys.readouterr().err
    help_text = _parser()._subparsers._group_actions[0].choices["render"].format_help()
    assert "bandai, 100style, toy" in " ".join(help_text.split())
    help_text = " ".join(_parser()._subparsers._group_actions[0].choices["prepare"].format_help().split())
    assert "toy: every clip" in help_text
    # the benchmark's layout guess, and its message when nothing fits
    assert _guess_layout(root) == "toy"
    assert _guess_layout(DATA / "bandai") == "bandai"
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(DataError, match="neither a cache, a Bandai-Namco folder, a 100STYLE release, a BVH folder "
                                        "with style subfolders or a labels.csv nor a toy folder"):
        _guess_layout(empty)
    # scanning by name; an unknown name lists the registered ones
    assert [c.name for c in registry.scan("toy", root)] == ["walk"]
    with pytest.raises(DataError, match=r"known: bandai, 100style, folder, toy\)"):
        registry.scan("nope", root)


def test_a_registered_skeleton_is_guessed_and_loaded(toy, tmp_path, capsys):
    _, root = toy
    clip = root / "walk.bvh"
    assert guess_spec(read_bvh(clip), registry.skeletons()).name == "toy"
    assert guess_spec(read_bvh(ANGRY), registry.skeletons()).name == "100style"  # the bundled ones still fit their own clips
    motion, spec = load_clip(clip, fps=30)
    assert spec.spec.name == "toy" and motion.fps == 30 and motion.meta["name"] == "walk"
    assert load_clip(clip, "toy")[1].spec.name == "toy"
    assert main(["info", str(clip), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["skeleton"] == "toy"
    # a skeleton nothing fits: the message lists every registered description
    unknown = tmp_path / "unknown.bvh"
    unknown.write_text(clip.read_text().replace("Hips", "Pelvis"))
    with pytest.raises(SkeletonError, match=r"none of the bundled descriptions \(bandai, 100style, toy\)"):
        load_clip(unknown)
    motion, spec = load_clip(unknown, generic=True)  # the renderer's fallback: the file's root, no pairs by name
    assert motion.skeleton.names[0] == "Pelvis" and spec is None


def test_prepare_builds_a_cache_of_a_registered_source(toy, tmp_path):
    _, root = toy
    summary = prepare("toy", root, tmp_path / "cache", augment=False, workers=1)
    assert summary.startswith("toy: 1 clips (1 source clips)")
    meta = json.loads((tmp_path / "cache" / "meta.json").read_text())
    assert meta["dataset"] == "toy" and meta["spec"]["name"] == "toy" and meta["skeleton"]["names"][0] == "Hips"
