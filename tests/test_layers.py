"""The import graph keeps its layers, with no cycle: base (errors, file writing, CPU flags, bundled asset paths) <
motion < data (with the engine's per-frame contract and the clip loaders) < models (with the checkpoint loader and the
phase labelling) < training | inference (with the ONNX export) | runtime (torch-free: on base, motion and data alone)
< evaluation (with the renderer) < commands (the CLI, the demo, the studio server, the package's facade).
A module imports its own layer or lower ones, every import counted (those inside functions too); inference,
evaluation, the model files and the checkpoint layer never import the trainers (``rsmt.training``), which sit beside
inference: they load model folders through :mod:`rsmt.checkpoint`."""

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


# (layer, rank, top-level names under rsmt): a module imports modules of a lower rank or of its own layer
LAYERS = [
    ("base", 0, ["errors", "io", "cpu", "assets"]),
    ("motion", 1, ["motion"]),
    ("data", 2, ["data"]),
    ("models", 3, ["models", "checkpoint", "phase"]),
    ("training", 4, ["training"]),
    ("inference", 4, ["inference", "export"]),
    ("runtime", 4, ["runtime"]),  # torch-free: it may import base, motion and data only (test below)
    ("evaluation", 5, ["evaluation", "viz"]),
    ("commands", 6, ["commands", "cli", "studio", "__init__", "__main__"]),
]


def module_of(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def graph() -> dict[str, set[str]]:
    """Every module of the package and the package modules it imports (an import of a package's submodule counts as
    the submodule; a module's own ancestor packages, which Python loads first anyway, are left out)."""
    paths = {module_of(p): p for p in PACKAGE.rglob("*.py")}
    out = {}
    for m, p in paths.items():
        found = set()
        for _, name in imports_in(p.read_text(), p.relative_to(PACKAGE)):
            while name and name not in paths:
                name = name.rpartition(".")[0]
            if name and name != m and not m.startswith(name + "."):
                found.add(name)
        # ``from a import b`` gives both a and a.b: keep the submodule alone where b is one
        out[m] = {n for n in found if not any(o.startswith(n + ".") for o in found) or n == "rsmt"} - {"rsmt"}
    return out


def layer_of(module: str) -> tuple[str, int]:
    top = module.split(".")[1] if "." in module else "__init__"
    if module == "rsmt.__main__":
        top = "__main__"
    for name, rank, tops in LAYERS:
        if top in tops:
            return name, rank
    raise AssertionError(f"{module} is in no layer: add it to LAYERS")


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def test_every_module_is_in_a_layer():
    for m in graph():
        layer_of(m)


def test_the_import_graph_has_no_cycle():
    found = cycles(graph())
    assert not found, "import cycles: " + "; ".join(" -> ".join(c) for c in found)


def test_no_import_goes_up_or_across_the_layers():
    bad = []
    for m, deps in graph().items():
        mine, rank = layer_of(m)
        for d in sorted(deps):
            theirs, r = layer_of(d)
            if r > rank or (r == rank and theirs != mine):
                bad.append(f"{m} ({mine}) imports {d} ({theirs})")
    assert not bad, "\n".join(bad)


def test_the_checks_see_cycles_and_upward_imports():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []
    assert layer_of("rsmt.motion.quat") == ("motion", 1)
    assert layer_of("rsmt.cli") == ("commands", 6)
    assert layer_of("rsmt") == ("commands", 6)
    edges = graph()
    assert "rsmt.motion.quat" in edges["rsmt.motion.skeleton"]  # ``from rsmt.motion import quat``
    assert "rsmt.motion" not in edges["rsmt.motion.skeleton"]  # its own package is not an import arrow


TORCH_FREE_LAYERS = {"base", "motion", "data"}


def test_the_runtime_imports_only_the_torch_free_layers():
    """rsmt.runtime (numpy + onnxruntime) builds on base, motion and data alone, never on the torch layers."""
    bad = [f"{m} imports {d} ({layer_of(d)[0]})" for m, deps in graph().items() if m.startswith("rsmt.runtime")
           for d in sorted(deps) if not d.startswith("rsmt.runtime") and layer_of(d)[0] not in TORCH_FREE_LAYERS]
    assert not bad, "\n".join(bad)
    assert "rsmt.data.runner" in graph()["rsmt.runtime.graphs"]


def test_the_torch_free_modules_import_without_torch():
    """The asset paths, the motion core, the clip loaders and the torch-free runtime load in a process where torch
    cannot be imported."""
    import subprocess
    import sys

    code = ("import sys; sys.modules['torch'] = None\n"
            "import rsmt, rsmt.assets, rsmt.motion, rsmt.motion.turn, rsmt.data.registry, rsmt.data.clips\n"
            "import rsmt.data.runner, rsmt.data.foreign, rsmt.data.phase_features, rsmt.runtime, rsmt.runtime.graphs\n"
            "print(rsmt.assets.samples_dir().is_dir())")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == "True", done.stderr[-2000:]
