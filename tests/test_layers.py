"""The import graph keeps its layers: inference, evaluation, the model files and the checkpoint layer never import
the trainers (``rsmt.training``); they load model folders through :mod:`rsmt.checkpoint`."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "rsmt"
NO_TRAINING = ["inference/*.py", "evaluation/*.py", "models/*.py", "checkpoint.py"]


def imports_in(source: str, relative: Path) -> list[tuple[int, str]]:
    """(line, module) of every import in the source of package file ``relative`` (e.g. ``models/phase.py``), those
    inside functions included; relative imports resolved; ``from a import b`` gives both ``a`` and ``a.b``."""
    package = ["rsmt", *relative.parent.parts]
    out = []
    for node in ast.walk(ast.parse(source, str(relative))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = ".".join(package[:len(package) - node.level + 1]) if node.level else ""
            module = ".".join(p for p in (base, node.module or "") if p)
            out += [(node.lineno, module)] + [(node.lineno, f"{module}.{a.name}") for a in node.names]
    return out


def training_imports(source: str, relative: Path) -> list[str]:
    return [f"{relative}:{line} imports {m}" for line, m in imports_in(source, relative)
            if m == "rsmt.training" or m.startswith("rsmt.training.")]


def files() -> list[Path]:
    return sorted(p for pattern in NO_TRAINING for p in PACKAGE.glob(pattern))


def test_the_layers_hold_the_expected_files():
    names = {p.relative_to(PACKAGE).as_posix() for p in files()}
    assert {"inference/transition.py", "evaluation/style.py", "models/phase.py", "models/sampler.py",
            "models/manifold.py", "models/classifier.py", "checkpoint.py"} <= names


@pytest.mark.parametrize("path", files(), ids=lambda p: p.relative_to(PACKAGE).as_posix())
def test_no_import_arrow_into_training(path):
    bad = training_imports(path.read_text(), path.relative_to(PACKAGE))
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("line", ["import rsmt.training.loop", "from rsmt import training",
                                  "from rsmt.training.loop import run", "from ..training import loop",
                                  "def f():\n    from rsmt.training import checkpoint"])
def test_every_import_form_is_seen(line):
    assert training_imports(line + "\n", Path("models/probe.py"))
    assert not training_imports("from .manifold import PhaseManifold\nimport rsmt.checkpoint\n",
                                Path("models/probe.py"))
