"""What the study scripts under ``benchmarks/`` share: their command lines, their engines and windows, and how they
write their results.

A study script (``benchmarks/controls.py``, ``second_judge.py``, ``unseen_style.py``, ``duration_profile.py``) names
its samplers ``NAME=FOLDER[@W]`` (:func:`load_engines`), or, as a one-sampler probe, takes the command line of
:func:`probe_arguments` and the benchmark's held-out windows from :func:`probe_windows`; it writes its JSON and
Markdown with :func:`publish`, the report ending in :func:`footer`.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from rsmt.data.cache import load_cache
from rsmt.evaluation.windows import Windows, build_windows
from rsmt.inference.transition import Transition
from rsmt.io import atomic_write_json, atomic_write_text


def subset(w: Windows, every: int) -> Windows:
    """Every ``every``-th window (a quicker, noisier look)."""
    return w.take(np.arange(0, len(w.positions), every))


def publish(a, data: dict, text: str) -> None:
    """A study script's outputs: the JSON (``a.json``), the Markdown (``a.report``, if given) and the Markdown printed."""
    atomic_write_json(a.json, data)
    if a.report:
        atomic_write_text(a.report, text)
    print(text)


def footer(meta: dict) -> str:
    """A report's last line: each row name's checkpoint, and the wall time."""
    return "Checkpoints: " + ", ".join(f"`{k}` = {v}" for k, v in meta["checkpoints"].items()) + \
        f". {meta['wall_s']:.0f} s."


def load_engines(checkpoints: dict[str, str]) -> dict[str, Transition]:
    """``--checkpoint NAME=FOLDER[@W]`` values (name -> FOLDER[@W]) as engines: FOLDER ``bundled`` for the bundled
    sampler, ``@W`` at style strength W."""
    engines = {}
    for n, f in checkpoints.items():
        folder, _, w = f.partition("@")
        engines[n] = Transition(None if folder == "bundled" else folder, style_strength=float(w) if w else None)
    return engines


def probe_arguments(doc: str, every: int) -> argparse.Namespace:
    """The command line of a one-sampler probe script (``--data``, ``--checkpoint``, ``--style-strength``, ``--every``,
    ``--json``)."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--data", required=True, help="cache from `rsmt prepare` (held-out windows)")
    ap.add_argument("--checkpoint", default=None, help="sampler run or model folder (default: the bundled one)")
    ap.add_argument("--style-strength", type=float, default=None,
                    help="the sampler's style strength (default: its checkpoint's, 1 for a training run)")
    ap.add_argument("--every", type=int, default=every, help="keep every K-th window")
    ap.add_argument("--json", default=None)
    return ap.parse_args()


def probe_windows(a: argparse.Namespace):
    """(engine, cache, every ``a.every``-th benchmark window) for a probe script, on one thread, seeded as the study."""
    torch.set_num_threads(1)
    engine = Transition(a.checkpoint, style_strength=a.style_strength)
    cache = load_cache(a.data)
    torch.manual_seed(0)
    return engine, cache, subset(build_windows(cache, engine), a.every)
