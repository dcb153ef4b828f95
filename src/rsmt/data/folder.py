"""``--dataset folder``: a folder of BVH files of any humanoid skeleton, for training on your own data.

Styles come from ``DIR/labels.csv`` when there is one (columns ``file``, ``style`` and optionally ``content`` and
``split``; ``file`` relative to ``DIR``), else from the subfolder names (``DIR/<style>/*.bvh``). Contents are the
labels' (default ``motion``). Splits: the labels' ``split`` column where given; otherwise, per style with at least
two clips, the last 10% of its files (sorted names, at least one) are ``test``, the rest ``train``.

The skeleton description (root, hips, feet, rotation-represented joints) is ``DIR/skeleton.json`` when there is
one (the format of ``rsmt/data/skeletons/*.json``), else found from the first clip's hierarchy by the humanoid
joint roles of :mod:`rsmt.motion.retarget`: the pelvis is the root, the hip joints the hips, ankle and toe the feet,
and the joints that the bundled descriptions represent by rotation (hip joints, spine and neck joints, clavicles)
likewise. Every clip of a folder has to share one skeleton (``rsmt retarget`` puts clips of other skeletons onto
it first).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

from rsmt.data.sources import ClipSource
from rsmt.errors import DataError
from rsmt.motion.bvh import read_bvh
from rsmt.motion.humanoid import SIDES, humanoid_of
from rsmt.motion.names import side_pairs
from rsmt.motion.spec import SkeletonSpec

LABELS = "labels.csv"
SPEC = "skeleton.json"


def scan_folder(root: str | Path, contents: list[str] | None = None) -> list[ClipSource]:
    root = Path(root)
    if not root.is_dir():
        raise DataError(f"{root}: dataset folder does not exist")
    if (root / LABELS).exists():
        clips = _from_labels(root)
    else:
        files = sorted(p for p in root.glob("*/*.bvh") if p.is_file())
        if not files:
            raise DataError(f"{root}: no BVH files in style subfolders (DIR/<style>/*.bvh) and no {LABELS}")
        clips = [ClipSource(p, _name(root, p), p.parent.name, "motion", extra={"dataset": "folder", "root": str(root)})
                 for p in files]
        _split(clips)
    if contents:
        clips = [c for c in clips if c.content in set(contents)]
        if not clips:
            raise DataError(f"{root}: no clips with content {sorted(contents)}")
    if len({c.style for c in clips}) < 1:
        raise DataError(f"{root}: no styles found")
    return clips


def _name(root: Path, path: Path) -> str:
    return str(path.relative_to(root).with_suffix("")).replace("/", "_").replace("\\", "_")


def _from_labels(root: Path) -> list[ClipSource]:
    path = root / LABELS
    try:
        rows = list(csv.DictReader(path.read_text().splitlines()))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise DataError(f"{path}: cannot read ({e})") from None
    if not rows or not {"file", "style"} <= set(rows[0]):
        raise DataError(f"{path}: needs the columns file and style (and optionally content, split)")
    clips, explicit = [], False
    for k, row in enumerate(rows):
        file, style = (row.get("file") or "").strip(), (row.get("style") or "").strip()
        if not file or not style:
            raise DataError(f"{path}: row {k + 2} has no file or no style")
        p = root / file
        if not p.is_file():
            raise DataError(f"{path}: row {k + 2}: {file} does not exist")
        split = (row.get("split") or "").strip()
        if split and split not in ("train", "test", "unseen"):
            raise DataError(f"{path}: row {k + 2}: split must be train, test or unseen, got {split!r}")
        explicit |= bool(split)
        clips.append(ClipSource(p, _name(root, p), style, (row.get("content") or "").strip() or "motion",
                                split or "train", extra={"dataset": "folder", "root": str(root)}))
    if not explicit:
        _split(clips)
    return clips


def _split(clips: list[ClipSource]) -> None:
    by_style: dict[str, list[ClipSource]] = {}
    for c in clips:
        by_style.setdefault(c.style, []).append(c)
    for group in by_style.values():
        if len(group) >= 2:
            for c in sorted(group, key=lambda c: c.name)[-max(1, round(0.1 * len(group))):]:
                c.split = "test"


def detect_folder(root: Path) -> bool:
    root = Path(root)
    return (root / LABELS).exists() or next(root.glob("*/*.bvh"), None) is not None


def label_files(root: Path, clips: list[ClipSource]) -> list[Path]:
    return [p for p in (Path(root) / LABELS, Path(root) / SPEC) if p.exists()]


def folder_spec(clips: list[ClipSource]):
    """The skeleton description of a folder's clips: ``skeleton.json`` beside them, else from the first clip."""
    root = Path(clips[0].extra.get("root", clips[0].path.parent))
    if (root / SPEC).exists():
        try:
            return SkeletonSpec.from_json(json.loads((root / SPEC).read_text()))
        except (json.JSONDecodeError, UnicodeDecodeError, KeyError, TypeError) as e:
            raise DataError(f"{root / SPEC}: not a skeleton description ({e})") from None
    return spec_from_clip(clips[0].path)


def spec_from_clip(path: str | Path, name: str = "folder"):
    """A :class:`~rsmt.motion.spec.SkeletonSpec` found from a clip's hierarchy (humanoid joint roles)."""

    roles, motion = humanoid_of(read_bvh(path))
    sk, j = roles.skeleton, roles.joints
    feet = {s: [sk.names[j[f"{s}_ankle"]]] + ([sk.names[j[f"{s}_toe"]]] if f"{s}_toe" in j else []) for s in SIDES}
    rotation = [roles.name("left_hip"), roles.name("right_hip")]
    neck = j.get("neck", roles.spine[-1])
    rotation += [sk.names[k] for k in roles.spine[1:roles.spine.index(neck) + 1]]
    rotation += [roles.name(f"{s}_clavicle") for s in SIDES if f"{s}_clavicle" in j]
    return SkeletonSpec(name, roles.name("hips"), (roles.name("left_hip"), roles.name("right_hip")), feet,
                        list(dict.fromkeys(rotation)), side_pairs(sk.names), sk.num_joints)
