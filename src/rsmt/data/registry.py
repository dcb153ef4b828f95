"""The dataset source registry: every dataset layout the package knows is one :class:`Source` entry
(:func:`register`): its name (``--dataset``), how to scan a root folder into :class:`~rsmt.data.sources.ClipSource`
items, how to recognise such a folder, and its skeleton description (``rsmt/data/skeletons/<name>.json``). The CLI's
``--dataset`` choices, the benchmark's layout guess, the skeleton guess of :func:`rsmt.data.clips.load_clip` (its
candidates: :func:`skeletons`) and the error messages listing the known datasets all read it, so adding a dataset is
adding one entry. The scanners themselves are in :mod:`rsmt.data.sources` (Bandai-Namco, 100STYLE) and
:mod:`rsmt.data.folder` (any folder of humanoid BVH files)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from rsmt.data import folder
from rsmt.data.sources import ClipSource, scan_100style, scan_bandai
from rsmt.errors import DataError
from rsmt.motion.spec import SkeletonSpec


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


register(Source(  # rsmt.data.folder: any humanoid skeleton, styles from subfolders or labels.csv
    "folder", folder.scan_folder, folder.detect_folder, described="a BVH folder with style subfolders or a labels.csv",
    find_spec=folder.folder_spec, label_files=folder.label_files, catch_all=True))
