"""Dataset sources: find the clips of a dataset folder, label them (style, content) and split them.

Every source is one :class:`Source` entry in a registry (:func:`register`): its name (``--dataset``), how to scan a
root folder into :class:`ClipSource` items, how to recognise such a folder, and its skeleton description
(``rsmt/data/skeletons/<name>.json``). The CLI's ``--dataset`` choices, the benchmark's layout guess, the skeleton
guess of :func:`rsmt.motion.spec.guess_spec` and the error messages listing the known datasets all read it, so adding
a dataset is adding one entry.

Two layouts are registered here:

- ``bandai``: Bandai-Namco-Research-Motiondataset 1 and 2, ``dataset-N_{content}_{style}_{take}.bvh`` with a ``.json``
  label beside each and the label lists ``content_label.txt`` / ``style_label.txt`` (in ``cfg/`` for dataset 2, at the
  archive root for dataset 1). The static ``joint_Root`` is dropped; ``Hips`` is the root (21 joints).
- ``100style``: the 100STYLE release, ``<Style>/<Style>_<Content>.bvh`` plus ``Frame_Cuts.csv``
  (``STYLE_NAME, <Content>_START, <Content>_STOP, ...``; ``NA`` where a take is missing), 60 fps.

Splits (deterministic, from names only):

- 100STYLE, as the authors: the first 90 styles (``Frame_Cuts.csv`` row order) train, the last 10 are unseen;
  a train-style clip longer than 2000 frames at 30 fps gives its last 10% to ``test``.
- Bandai, in the same spirit: the last style of the dataset's ``style_label.txt`` order is ``unseen`` (dataset 2:
  ``youthful``; dataset 1: ``chimpira``); of the other styles, each (content, style) group with at least two takes
  holds out its last 10% of takes (highest take numbers, at least one) to ``test``.
"""

from __future__ import annotations

import csv
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from rsmt.errors import DataError

BANDAI_LOCOMOTION = ("walk", "walk-turn-left", "walk-turn-right", "run", "dash", "walk-back", "walk-left", "walk-right")
STYLE100_CONTENTS = ("BR", "BW", "FR", "FW", "ID", "SR", "SW", "TR1", "TR2", "TR3")
_BANDAI_NAME = re.compile(r"^dataset-(\d+)_(.+)_([^_]+)_(\d+)$")


@dataclass
class ClipSource:
    """One clip to load: a BVH file, an optional frame range in the file's own frames, and its labels."""

    path: Path
    name: str
    style: str
    content: str
    split: str = "train"  # train | test | unseen
    frames: tuple[int, int] | None = None  # [start, stop) in file frames
    extra: dict = field(default_factory=dict)


def _read_labels(path: Path, prefix: str) -> list[str]:
    names = [ln.strip() for ln in path.read_text().splitlines() if ln.strip()]
    return [n[len(prefix):] if n.startswith(prefix) else n for n in names]


def scan_bandai(root: str | Path, contents: list[str] | None = None) -> list[ClipSource]:
    """All Bandai-Namco clips under ``root`` with the given contents (default: locomotion), split as documented."""
    root = Path(root)
    if not root.is_dir():
        raise DataError(f"{root}: dataset folder does not exist")
    files = sorted(p for p in root.rglob("dataset-*_*.bvh") if _BANDAI_NAME.match(p.stem))
    if not files:
        raise DataError(f"{root}: no Bandai-Namco clips (dataset-N_content_style_take.bvh) found")
    wanted = set(contents) if contents else set(BANDAI_LOCOMOTION)
    clips, style_orders = [], {}
    for p in files:
        ds, content, style, take = _BANDAI_NAME.match(p.stem).groups()
        if ds not in style_orders:
            style_orders[ds] = _bandai_label_lists(root, ds)
        styles, cont_names = style_orders[ds]
        label = p.with_suffix(".json")
        if label.exists() and styles and cont_names:
            try:
                lab = json.loads(label.read_text())
                if cont_names[lab["content"]] != content or styles[lab["style"]] != style:
                    raise DataError(f"{label}: labels ({cont_names[lab['content']]}, {styles[lab['style']]}) "
                                    f"disagree with the file name ({content}, {style})")
            except (KeyError, IndexError, TypeError, json.JSONDecodeError):
                raise DataError(f"{label}: not a Bandai-Namco label file") from None
        if content not in wanted:
            continue
        clips.append(ClipSource(p, p.stem, style, content, extra={"dataset": f"bandai-{ds}", "take": int(take)}))
    if not clips:
        raise DataError(f"{root}: no clips with content {sorted(wanted)}")
    _split_bandai(clips, style_orders)
    return clips


def _bandai_label_lists(root: Path, ds: str) -> tuple[list[str], list[str]]:
    for folder in [root / "cfg", root, root.parent / "cfg", root.parent]:
        s, c = folder / "style_label.txt", folder / "content_label.txt"
        if s.exists() and c.exists():
            prefix = f"dataset-{ds}_"
            return _read_labels(s, prefix), _read_labels(c, prefix)
    return [], []


def _split_bandai(clips: list[ClipSource], style_orders: dict) -> None:
    for ds, (styles, _) in style_orders.items():
        present = sorted({c.style for c in clips if c.extra["dataset"] == f"bandai-{ds}"},
                         key=lambda s: (styles.index(s) if s in styles else len(styles), s))
        if len(present) < 2:
            continue
        unseen = present[-1]
        for c in clips:
            if c.extra["dataset"] == f"bandai-{ds}" and c.style == unseen:
                c.split = "unseen"
    groups: dict[tuple, list[ClipSource]] = {}
    for c in clips:
        if c.split != "unseen":
            groups.setdefault((c.extra["dataset"], c.content, c.style), []).append(c)
    for group in groups.values():
        if len(group) >= 2:
            for c in sorted(group, key=lambda c: c.extra["take"])[-max(1, round(0.1 * len(group))):]:
                c.split = "test"


def read_frame_cuts(path: Path) -> dict[str, dict[str, tuple[int, int] | None]]:
    """``Frame_Cuts.csv`` -> {style: {content: (start, stop) or None}} in the file's row order."""
    try:
        rows = list(csv.DictReader(path.read_text().splitlines()))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise DataError(f"{path}: cannot read frame cuts ({e})") from None
    if not rows or "STYLE_NAME" not in rows[0]:
        raise DataError(f"{path}: not a 100STYLE Frame_Cuts.csv (no STYLE_NAME column)")
    cuts = {}
    for row in rows:
        per = {}
        for content in STYLE100_CONTENTS:
            a, b = row.get(f"{content}_START", "NA"), row.get(f"{content}_STOP", "NA")
            if a in (None, "", "NA") or b in (None, "", "NA"):
                per[content] = None
                continue
            try:
                per[content] = (int(float(a)), int(float(b)))
            except ValueError:
                raise DataError(f"{path}: bad frame cut {a!r}:{b!r} for {row['STYLE_NAME']} {content}") from None
        cuts[row["STYLE_NAME"].strip()] = per
    return cuts


def scan_100style(root: str | Path, contents: list[str] | None = None, unseen_styles: int = 10,
                  test_min_frames_30fps: int = 2000, test_fraction: float = 0.1) -> list[ClipSource]:
    """All 100STYLE clips under ``root`` (trimmed by Frame_Cuts.csv), split as the authors did."""
    root = Path(root)
    if not root.is_dir():
        raise DataError(f"{root}: dataset folder does not exist")
    cuts_path = root / "Frame_Cuts.csv"
    if not cuts_path.exists():
        raise DataError(f"{root}: no Frame_Cuts.csv (not a 100STYLE release folder)")
    cuts = read_frame_cuts(cuts_path)
    styles = list(cuts)
    unseen = set(styles[-unseen_styles:]) if len(styles) > unseen_styles else set()
    wanted = set(contents) if contents else set(STYLE100_CONTENTS)
    clips = []
    for style in styles:
        for content in STYLE100_CONTENTS:
            cut = cuts[style][content]
            path = root / style / f"{style}_{content}.bvh"
            if content not in wanted or cut is None:
                continue
            if not path.exists():
                raise DataError(f"{path}: listed in Frame_Cuts.csv but missing")
            start, stop = cut
            n30 = (stop - start) // 2
            base = dict(path=path, style=style, content=content, extra={"dataset": "100style"})
            if style in unseen:
                clips.append(ClipSource(name=f"{style}_{content}", split="unseen", frames=cut, **base))
            elif n30 > test_min_frames_30fps:
                cut_at = start + 2 * int(round(n30 * (1 - test_fraction)))
                clips.append(ClipSource(name=f"{style}_{content}", frames=(start, cut_at), **base))
                clips.append(ClipSource(name=f"{style}_{content}_test", split="test", frames=(cut_at, stop), **base))
            else:
                clips.append(ClipSource(name=f"{style}_{content}", frames=cut, **base))
    if not clips:
        raise DataError(f"{root}: Frame_Cuts.csv lists no clips with content {sorted(wanted)}")
    return clips


# --- the registry -----------------------------------------------------------------------------------------------------

def _no_label_files(root: Path, clips: list[ClipSource]) -> list[Path]:
    return []


@dataclass(frozen=True)
class Source:
    """One dataset source: everything the package knows about a dataset layout.

    - ``scan(root, contents)``: the clips of a root folder, labelled and split (raises DataError for a folder that is
      not of this layout); ``contents`` None means the source's default contents (``default_contents`` says which,
      for the help).
    - ``detect(root)``: whether a folder looks like this layout (the benchmark's guess for a folder of BVH files).
      Detection tries the entries in registration order, those with ``catch_all`` (e.g. "any folder of BVH files")
      after all others.
    - ``skeleton``: the name of the bundled description ``rsmt/data/skeletons/<skeleton>.json`` (or the path of a
      ``.json`` file), also a candidate of the skeleton guess. A source whose skeleton is not known in advance (a
      folder of any BVH files) leaves it None and gives ``find_spec(clips)``, which describes the scanned clips.
    - ``label_files(root, clips)``: the files other than the BVH files that the scan reads (label files, frame cuts):
      ``rsmt prepare`` hashes them to notice a changed source.
    - ``described``: how the error messages name such a folder ("a Bandai-Namco folder").
    """

    name: str
    scan: Callable[[Path, list[str] | None], list[ClipSource]]
    detect: Callable[[Path], bool]
    described: str
    skeleton: str | None = None
    default_contents: str = "all"
    label_files: Callable[[Path, list[ClipSource]], list[Path]] = _no_label_files
    find_spec: Callable[[list[ClipSource]], object] | None = None
    catch_all: bool = False

    def spec(self, clips: list[ClipSource] | None = None):
        """The :class:`~rsmt.motion.spec.SkeletonSpec` of this source's clips (``clips``: the scanned ones, for a
        source without a bundled description)."""
        from rsmt.motion.spec import SkeletonSpec

        if self.skeleton is not None:
            return SkeletonSpec.load(self.skeleton)
        if self.find_spec is None or clips is None:
            raise DataError(f"dataset {self.name!r} has no skeleton description")
        return self.find_spec(clips)


_REGISTRY: dict[str, Source] = {}


def register(source: Source, replace: bool = False) -> Source:
    """Add a dataset source (``replace``: overwrite an entry of the same name); returns it."""
    if source.name in _REGISTRY and not replace:
        raise ValueError(f"dataset {source.name!r} is already registered")
    _REGISTRY[source.name] = source
    return source


def unregister(name: str) -> None:
    _REGISTRY.pop(name, None)


def names() -> list[str]:
    """The registered dataset names, in registration order (the CLI's ``--dataset`` choices)."""
    return list(_REGISTRY)


def sources() -> list[Source]:
    return list(_REGISTRY.values())


def skeleton_names() -> list[str]:
    """The registered sources that have a skeleton description: the names ``--dataset`` takes for a clip's skeleton
    (``rsmt render``, ``rsmt phase``), in registration order."""
    return [s.name for s in _REGISTRY.values() if s.skeleton is not None]


def skeletons() -> list[str]:
    """The skeleton descriptions of the registered sources (bundled names or .json paths), in registration order,
    without repeats: the candidates of the skeleton guess."""
    return list(dict.fromkeys(s.skeleton for s in _REGISTRY.values() if s.skeleton is not None))


def get(dataset: str) -> Source:
    try:
        return _REGISTRY[dataset]
    except KeyError:
        raise DataError(f"unknown dataset layout {dataset!r} (known: {', '.join(_REGISTRY)})") from None


def detect(root: str | Path) -> Source | None:
    """The registered source whose layout ``root`` has (catch-all sources last), or None."""
    root = Path(root)
    for source in sorted(_REGISTRY.values(), key=lambda s: s.catch_all):  # stable: registration order otherwise
        if source.detect(root):
            return source
    return None


def scan(dataset: str, root, contents=None) -> list[ClipSource]:
    return get(dataset).scan(root, contents)


register(Source(
    "bandai", scan_bandai, lambda root: next(root.rglob("dataset-*_*.bvh"), None) is not None,
    described="a Bandai-Namco folder", skeleton="bandai", default_contents="the locomotion contents",
    label_files=lambda root, clips: [p.with_suffix(".json") for p in sorted({c.path for c in clips})
                                     if p.with_suffix(".json").exists()]))
register(Source(
    "100style", scan_100style, lambda root: (root / "Frame_Cuts.csv").exists(),
    described="a 100STYLE release", skeleton="100style",
    label_files=lambda root, clips: [p for p in [root / "Frame_Cuts.csv"] if p.exists()]))


def _folder():
    from rsmt.data import folder

    return folder


register(Source(  # rsmt.data.folder: any humanoid skeleton, styles from subfolders or labels.csv
    "folder", lambda root, contents: _folder().scan_folder(root, contents), lambda root: _folder().detect_folder(root),
    described="a BVH folder with style subfolders or a labels.csv",
    find_spec=lambda clips: _folder().folder_spec(clips),
    label_files=lambda root, clips: _folder().label_files(root, clips), catch_all=True))
