"""What rsmt.runtime (the exported graphs, numpy + onnxruntime, no torch) costs an engine per character.

    .venv/bin/rsmt export-onnx --int8 --character tests/data/mixamo/idle.bvh --out /tmp/rt/m.onnx
    .venv/bin/python benchmarks/runtime.py --export /tmp/rt/m.onnx --json benchmarks/results/runtime.json [--sizes]
        [--clip tests/data/mixamo/idle.bvh]

Runs with torch and scipy blocked (``sys.modules[...] = None``), as in the runtime's own install. Measures, on one
onnxruntime thread:

- ``step``: one frame of the step graph for every character of a batch (float32 and int8; batches 1 and 16):
  median and p95 of the steps of ``ROUNDS`` 40-frame transitions, per step and per character;
- ``per_transition``: what each transition costs once: ``start`` (the prepare graph and the 9-frame warm-up of the
  recurrent state), ``phase_of`` the context clip (the phase graph), the style clip's features, ``generated`` + IK
  (the frames as local rotations), and for a character (``export-onnx --character``) the retargeting of its
  context, target and style clips onto the model's skeleton and of the result back;
- ``character_transition``: a whole 30-frame transition from the character's arrays, end to end;
- with ``--sizes``: the installed size (MB on disk) of the runtime's install (rsmt without its dependencies, then
  numpy and onnxruntime, ``pip install --target``) beside the full one (rsmt and its dependencies), from this
  machine's pip configuration and ``constraints.txt``.
"""

from __future__ import annotations

import sys

sys.modules["torch"] = None  # the runtime's install has neither
sys.modules["scipy"] = None

import argparse  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from rsmt.data.constants import CONTEXT_FRAMES  # noqa: E402
from rsmt.motion.bvh import read_bvh  # noqa: E402
from rsmt.motion.skeleton import ik  # noqa: E402
from rsmt.runtime import Runtime  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "tests" / "data"
WALK = DATA / "bandai" / "dataset-2_walk_normal_001.bvh"
STYLE = DATA / "bandai" / "dataset-2_walk_active_001.bvh"
FRAMES, ROUNDS = 40, 5


def _ms(xs) -> dict:
    xs = np.asarray(xs) * 1e3
    return {"median_ms": round(float(np.median(xs)), 4), "p95_ms": round(float(np.percentile(xs, 95)), 4)}


def _timed(f, n: int = 5):
    out, ts = None, []
    for _ in range(n):
        t = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t)
    return out, _ms(ts)


def step_costs(path: Path, int8: bool, batch: int) -> dict:
    rt = Runtime(path, threads=1, int8=int8)
    clip = read_bvh(WALK).to_motion(root=rt.spec.spec.root).resample(rt.fps)
    g_rot, g_pos = clip.fk()
    phase, style = rt.phase_of(clip), rt.style_features(clip)
    s = [10 + 3 * (k % 8) for k in range(batch)]
    pick = lambda a, lo, hi: np.stack([a[k + lo:k + hi] for k in s])  # noqa: E731
    args = (pick(g_pos, 0, 10), pick(g_rot, 0, 10), pick(phase, 0, 10), pick(g_pos, 48, 50), pick(g_rot, 48, 50),
            FRAMES, np.repeat(style[None], batch, 0))
    steps, starts = [], []
    for _ in range(ROUNDS + 1):  # the first round warms onnxruntime up
        t = time.perf_counter()
        rt.start(*args)
        starts.append(time.perf_counter() - t)
        for _ in range(FRAMES):
            t = time.perf_counter()
            rt.step()
            steps.append(time.perf_counter() - t)
    steps, starts = steps[FRAMES:], starts[1:]
    per = _ms(steps)
    return {"batch": batch, "int8": int8, **per, "per_character_median_ms": round(per["median_ms"] / batch, 4),
            "start": _ms(starts)}


def transition_costs(path: Path, clip: Path) -> dict:
    rt = Runtime(path, threads=1)
    out = {}
    ctx = read_bvh(WALK).to_motion(root=rt.spec.spec.root).resample(rt.fps)
    _, out["phase_of_context"] = _timed(lambda: rt.phase_of(ctx))
    out["phase_of_context"]["frames"] = ctx.num_frames
    _, out["style_features"] = _timed(lambda: rt.style_features(ctx))
    g_rot, g_pos = ctx.fk()
    phase, style = rt.phase_of(ctx), rt.style_features(ctx)
    rt.start(g_pos[None, 20:30], g_rot[None, 20:30], phase[None, 20:30], g_pos[None, 68:70], g_rot[None, 68:70], 30,
             style[None])
    while not rt.done:
        rt.step()

    def generated_ik():
        p, q = rt.generated()
        return ik(np.concatenate([g_pos[20:30], p[0]]), np.concatenate([g_rot[20:30], q[0]]), ctx.skeleton)

    _, out["generated_and_ik"] = _timed(generated_ik)
    if rt.character is not None:
        ch = rt.character
        bvh = read_bvh(clip)
        if bvh.to_motion(root=ch.skeleton.names[0]).skeleton.names == ch.skeleton.names:
            m = bvh.to_motion(root=ch.skeleton.names[0])
            arrays = (m.rotations, m.root_positions)
            on_model, out["character_into_model"] = _timed(lambda: ch.on_model(arrays, "context"))
            out["character_into_model"]["frames"] = m.num_frames
            sty = rt.load_clip(STYLE)[1]
            res, out["character_transition_30_frames"] = _timed(
                lambda: rt.character_transition(arrays, 40, arrays, 68, 30, sty), 3)
            model_out = rt._transition(on_model, 40, ch.on_model(arrays, "target"), 68, 30, sty)
            _, out["character_back"] = _timed(lambda: ch.way.to_clip(model_out, ch.fps))
            out["character_back"]["frames"] = model_out.num_frames
            out["character"] = {"file": ch.entry["file"], "joints": len(ch.skeleton.names), "units": ch.units,
                                "context_frames": CONTEXT_FRAMES, "generated": 30}
    return out


def _du_mb(folder: Path) -> dict:
    sizes = {}
    for p in sorted(folder.iterdir()):
        if p.name.endswith((".dist-info", ".data")) or p.name == "bin":
            continue
        n = sum(f.stat().st_size for f in p.rglob("*") if f.is_file()) if p.is_dir() else p.stat().st_size
        sizes[p.name] = n
    total = sum(f.stat().st_size for f in folder.rglob("*") if f.is_file())
    top = dict(sorted(((k, round(v / 2 ** 20, 1)) for k, v in sizes.items() if v > 2 ** 20), key=lambda kv: -kv[1]))
    return {"total_mb": round(total / 2 ** 20, 1), "largest_mb": top}


def install_sizes() -> dict:
    pip = [sys.executable, "-m", "pip", "install", "-q", "-c", str(REPO / "constraints.txt"), "--target"]
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        rt, full = Path(tmp) / "runtime", Path(tmp) / "full"
        subprocess.run([*pip, str(rt), "--no-deps", str(REPO)], check=True)
        subprocess.run([*pip, str(rt), "numpy>=2.0,<3", "onnxruntime>=1.18,<2"], check=True)
        subprocess.run([*pip, str(full), str(REPO)], check=True)
        out["runtime"], out["full"] = _du_mb(rt), _du_mb(full)
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--export", required=True, help="an rsmt export-onnx --int8 [--character] step graph")
    p.add_argument("--json", required=True)
    p.add_argument("--clip", default=str(DATA / "mixamo" / "idle.bvh"),
                   help="a clip of the export's character (context frame 40, target frame 68)")
    p.add_argument("--sizes", action="store_true", help="also measure the install sizes (pip install --target)")
    a = p.parse_args()
    path = Path(a.export)
    sc = json.loads(path.with_suffix(".json").read_text())
    res = {"machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(),
                       "python": platform.python_version()},
           "load_average_1min": {"start": round(os.getloadavg()[0], 2)},
           "onnxruntime_threads": 1, "frames": FRAMES, "rounds": ROUNDS, "step": []}
    import onnxruntime

    res["onnxruntime"] = onnxruntime.__version__
    for int8 in ([False, True] if sc.get("step_int8") else [False]):
        for batch in (1, 16):
            res["step"].append(step_costs(path, int8, batch))
            print(json.dumps(res["step"][-1]))
    res["per_transition"] = transition_costs(path, Path(a.clip))
    print(json.dumps(res["per_transition"], indent=1))
    if a.sizes:
        res["install"] = install_sizes()
        print(json.dumps(res["install"], indent=1))
    res["load_average_1min"]["end"] = round(os.getloadavg()[0], 2)
    res["torch_loaded"] = any(k == "torch" for k, v in sys.modules.items() if v is not None)
    Path(a.json).parent.mkdir(parents=True, exist_ok=True)
    Path(a.json).write_text(json.dumps(res, indent=1) + "\n")


if __name__ == "__main__":
    main()
