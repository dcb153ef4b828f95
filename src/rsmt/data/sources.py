"""Dataset sources: find the clips of a dataset folder, label them (style, content) and split them.

Each scanner here is registered as one :class:`~rsmt.data.registry.Source` entry in :mod:`rsmt.data.registry`
(with :mod:`rsmt.data.folder`'s any-folder layout):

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

