"""Per-frame speed of the transition engine on this machine, for every backend.

    .venv/bin/python benchmarks/speed.py --config small --json speed-small.json

Measures one frame for every character of a batch (sampler + manifold decoder + conversion to world coordinates) on:

- PyTorch: eager as the engine runs by default, inference mode on 1 and on all cores, bf16 autocast,
  ``Transition.compile()`` (torch.compile, inductor, frozen weights), and the folded step that the ONNX export writes
  (:class:`rsmt.export.fused.FusedRunner`), eager and compiled;
- ONNX Runtime (:class:`rsmt.export.onnx.OnnxRunner` over the exported prepare and step graphs, I/O bound to
  preallocated buffers): float32 and the int8 step graph (dynamic quantization), on 1 and on all cores.

For each: batch-1 latency (median, p95), throughput in character-frames per second at batches 1, 16 and 128 (the
median step of three 40-frame transitions per batch, backends measured in turns), and ``max_error_cm``: the largest
distance of a joint from where PyTorch eager float32 puts it over a 40-frame transition of 8 characters. Then the
largest batch whose median step stays within 1/30 s (searched, for the backend with the best throughput and for the
best float32 one), the floors of a batch-1 step (bytes of weights read per step ÷ measured bandwidth, multiply-adds
÷ measured matrix-multiply rate) and how far the fastest batch-1 step is from them, the mixture-of-experts layer as a
product with all experts vs. blended weights, and the whole ``rsmt transition`` run (a 40-frame transition from BVH
files, end to end, and its parts in one process).

``small`` uses the bundled checkpoint; ``paper`` the same architecture at the paper's sizes with random weights
(speed does not depend on the weights; its errors are those of random weights).
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from rsmt.assets import bundled
from rsmt.data.constants import CONTEXT_FRAMES
from rsmt.export.fused import FusedRunner
from rsmt.export.onnx import OnnxRunner, cpu_flags, export
from rsmt.inference.transition import Transition
from rsmt.models.manifold import ManifoldConfig, MixtureLinear, PhaseManifold
from rsmt.models.sampler import SamplerConfig, StyleSampler

BATCHES = (1, 16, 128)
FRAMES = 40
ROUNDS = 3
ERROR_BATCH = 8
REPO = Path(__file__).resolve().parents[1]
CLI_CLIP = REPO / "tests" / "data" / "bandai-ds1" / "dataset-1_walk_old_001.bvh"  # a clip no model saw


def engine_for(config: str, checkpoint: str | None) -> Transition:
    e = Transition(checkpoint or bundled("sampler"))
    if config == "paper":
        m_cfg = ManifoldConfig.preset("paper", **{k: v for k, v in e.model.manifold.cfg.to_json().items()
                                                  if k not in ("size", "expert_hidden")})
        s_cfg = SamplerConfig.preset("paper", **{k: v for k, v in e.model.cfg.to_json().items()
                                                 if k in ("num_joints", "num_position_joints", "style_features", "latent",
                                                          "fps", "phase_channels", "style_dropout")})
        torch.manual_seed(0)
        e.model = StyleSampler(s_cfg, PhaseManifold(m_cfg)).eval()
    return e


class Clip:
    """The bundled sample walk with its phase labels: the source of every batch of transitions."""

    def __init__(self, e: Transition):
        from rsmt.assets import samples_dir
        from rsmt.data.clips import load_clip

        clip, _ = load_clip(samples_dir() / "dataset-2_walk_normal_023.bvh", spec=e.spec.spec)
        self.rot, self.pos = clip.fk()
        self.phase = e.phase_of(clip)
        self.style = e.style_features(clip)

    def batch(self, batch: int, rng: np.random.Generator):
        """(context pos, rot, phase, target pos, rot, style) of ``batch`` transitions from random starts: 10 context
        frames, the target 40 frames after the context."""
        starts = rng.integers(0, 60, batch)
        pick = lambda a, lo, hi: np.stack([a[s + lo:s + hi] for s in starts])  # noqa: E731
        C, T = CONTEXT_FRAMES, CONTEXT_FRAMES + 40  # the target: the two frames ending 40 after the context
        return (pick(self.pos, 0, C), pick(self.rot, 0, C), pick(self.phase, 0, C), pick(self.pos, T - 2, T),
                pick(self.rot, T - 2, T), np.repeat(self.style[None], batch, 0))


# --- backends --------------------------------------------------------------------------------------------------------

class Backend:
    """One way of running the per-frame step: ``runner`` is a :class:`rsmt.data.runner.Runner` (the engine's
    ``start(...)`` / ``step()``: :class:`Transition`, :class:`FusedRunner` or :class:`OnnxRunner`)."""

    runner = None

    def for_batch_search(self):
        return self

    def start(self, args, frames: int):
        self.runner.start(*args[:5], frames, args[5])

    def step(self):
        return self.runner.step().positions

    @staticmethod
    def numpy(x) -> np.ndarray:
        return x if isinstance(x, np.ndarray) else x.float().numpy()


class TorchBackend(Backend):
    kind = "pytorch"

    def __init__(self, engine: Transition, threads: int, inference_mode: bool = True, bf16: bool = False,
                 compiled: bool = False):
        self.threads, self.inference_mode, self.bf16, self.compiled = threads, inference_mode, bf16, compiled
        self.runner = copy.copy(engine).compile() if compiled else engine
        self.precision = "bf16 autocast" if bf16 else "float32"

    def describe(self) -> dict:
        return {"kind": self.kind, "threads": self.threads, "precision": self.precision,
                "grad_mode": "inference_mode" if self.inference_mode else "no_grad",
                "torch_compile": self.compiled}

    @contextlib.contextmanager
    def active(self):
        torch.set_num_threads(self.threads)
        with torch.inference_mode() if self.inference_mode else torch.no_grad(), \
                torch.autocast("cpu", dtype=torch.bfloat16, enabled=self.bf16):
            yield

    def for_batch_search(self):
        """Itself, or for torch.compile one compile with dynamic shapes (not one compile per batch size tried)."""
        if not self.compiled:
            return self
        b = copy.copy(self)
        b.runner = copy.copy(self.runner).compile(dynamic=True)
        return b


class FusedBackend(Backend):
    """The folded step (the exported graph's computation) in PyTorch: :class:`rsmt.export.fused.FusedRunner`."""

    kind = "pytorch"

    def __init__(self, e: Transition, threads: int, compiled: bool, dynamic: bool = False):
        self.e, self.threads, self.compiled = e, threads, compiled
        self.runner = FusedRunner(e.model, e.config, compile=compiled, dynamic=dynamic)

    def describe(self) -> dict:
        return {"kind": self.kind, "threads": self.threads, "precision": "float32", "grad_mode": "inference_mode",
                "torch_compile": self.compiled, "step": "folded (rsmt.export.fused.FusedStep)"}

    @contextlib.contextmanager
    def active(self):
        torch.set_num_threads(self.threads)
        with torch.inference_mode():
            yield

    def for_batch_search(self):
        return FusedBackend(self.e, self.threads, True, dynamic=True) if self.compiled else self


class OrtBackend(Backend):
    kind = "onnxruntime"

    def __init__(self, path: Path, threads: int, int8: bool):
        import onnxruntime

        self.runner, self.threads, self.int8 = OnnxRunner(path, threads=threads, int8=int8), threads, int8
        self.precision = "int8 weights and activations (dynamic quantization)" if int8 else "float32"
        self.version = onnxruntime.__version__

    def describe(self) -> dict:
        return {"kind": self.kind, "threads": self.threads, "precision": self.precision,
                "onnxruntime": self.version}

    @contextlib.contextmanager
    def active(self):
        torch.set_num_threads(1)
        yield


def backends_for(e: Transition, onnx_path: Path, cores: int) -> dict:
    threads = sorted({1, cores})
    out = {"eager": TorchBackend(e, torch.get_num_threads(), inference_mode=False)}
    for n in threads:
        out[f"inference_mode_{n}_thread{'s' if n > 1 else ''}"] = TorchBackend(e, n)
    out[f"bf16_{cores}_threads"] = TorchBackend(e, cores, bf16=True)
    for n in threads:
        out[f"compiled_{n}_thread{'s' if n > 1 else ''}"] = TorchBackend(e, n, compiled=True)
    for n in threads:
        s = "s" if n > 1 else ""
        out[f"folded_{n}_thread{s}"] = FusedBackend(e, n, compiled=False)
        out[f"folded_compiled_{n}_thread{s}"] = FusedBackend(e, n, compiled=True)
    for n in threads:
        s = "s" if n > 1 else ""
        out[f"onnxruntime_{n}_thread{s}"] = OrtBackend(onnx_path, n, int8=False)
        out[f"onnxruntime_int8_{n}_thread{s}"] = OrtBackend(onnx_path, n, int8=True)
    return out


def time_steps(b, args, frames: int) -> tuple[np.ndarray, np.ndarray]:
    """Per-step seconds of one transition and its world joint positions (frames, B, J, 3)."""
    times, poses = [], []
    with b.active():
        b.start(args, frames)
        for _ in range(frames):
            t0 = time.perf_counter()
            p = b.step()
            times.append(time.perf_counter() - t0)
            poses.append(p)
    return np.array(times), np.stack([b.numpy(p) for p in poses])


def summarize(t: np.ndarray, batch: int) -> dict:
    med = float(np.median(t))
    return {"median_ms": round(med * 1e3, 4), "p95_ms": round(float(np.percentile(t, 95)) * 1e3, 4),
            "character_frames_per_s": round(batch / med, 1)}


def measure(backends: dict, clip: Clip, rng) -> dict:
    res = {name: {**b.describe(), "warmup_s": {}, "batches": {}} for name, b in backends.items()}
    args = {B: clip.batch(B, rng) for B in BATCHES}
    for name, b in backends.items():  # warm-up (torch.compile compiles here, once per batch size)
        for B in BATCHES:
            t0 = time.perf_counter()
            time_steps(b, args[B], 5)
            res[name]["warmup_s"][str(B)] = round(time.perf_counter() - t0, 2)
    times = {(name, B): [] for name in backends for B in BATCHES}
    for _ in range(ROUNDS):  # in turns, so that a change of load on the machine hits every backend alike
        for name, b in backends.items():
            for B in BATCHES:
                times[name, B].append(time_steps(b, args[B], FRAMES)[0])
    for (name, B), ts in times.items():
        res[name]["batches"][str(B)] = summarize(np.concatenate(ts), B)
    err_args = clip.batch(ERROR_BATCH, np.random.default_rng(123))
    ref = time_steps(backends["eager"], err_args, FRAMES)[1]
    for name, b in backends.items():
        d = np.linalg.norm(time_steps(b, err_args, FRAMES)[1] - ref, axis=-1)  # (frames, B, J) cm
        res[name]["max_error_cm"] = round(float(d.max()), 5)
        res[name]["mean_error_cm"] = round(float(d.mean()), 5)
    return res


def realtime_batch(b, clip: Clip, first_guess: int, budget_s: float = 1 / 30) -> dict:
    """The largest batch whose median step (20 frames after a 3-frame warm-up) stays within ``budget_s``."""
    rng = np.random.default_rng(7)
    tried = {}

    def fits(B: int) -> bool:
        args = clip.batch(B, rng)
        time_steps(b, args, 3)
        tried[B] = summarize(time_steps(b, args, 20)[0], B)
        return tried[B]["median_ms"] <= budget_s * 1e3

    lo, hi = 0, None
    B = max(1, first_guess)
    while len(tried) < 10:
        if fits(B):
            lo = B
            B = int(B * 1.25) + 1 if hi is None else (lo + hi) // 2
        else:
            hi = B
            B = (lo + hi) // 2 if lo else max(1, int(B * 0.8))
        if hi is not None and hi - lo <= max(2, lo // 50):
            break
    return {"batch": lo, "budget_ms": round(budget_s * 1e3, 2), "tried": {str(k): v for k, v in sorted(tried.items())}}


# --- floors ----------------------------------------------------------------------------------------------------------

def floors(e: Transition, clip: Clip, onnx_path: Path, cores: int) -> dict:
    """Weight bytes and multiply-adds of one batch-1 step; measured bandwidth and matmul rate."""
    import onnx
    from onnx import numpy_helper

    m = e.model
    macs = {"n": 0}

    def hook(mod, inp, outp):
        if isinstance(mod, torch.nn.Linear):
            macs["n"] += inp[0].shape[0] * mod.in_features * mod.out_features
        elif isinstance(mod, torch.nn.LSTMCell):
            macs["n"] += inp[0].shape[0] * 4 * mod.hidden_size * (mod.input_size + mod.hidden_size)

    def moe_hook(mod, inp, outp):
        macs["n"] += inp[0].shape[0] * mod.inp * mod.experts * mod.out

    hs = [mod.register_forward_hook(moe_hook if isinstance(mod, MixtureLinear) else hook) for mod in m.modules()
          if isinstance(mod, (torch.nn.Linear, torch.nn.LSTMCell, MixtureLinear))]
    args = clip.batch(1, np.random.default_rng(0))
    with torch.no_grad():
        e.start(*args[:5], 5, args[5])
        macs["n"] = 0
        e.step()
    for h in hs:
        h.remove()
    T, C = e.prep.state_style.keys.shape[1:]
    attn_macs = 2 * 2 * T * C if m.cfg.use_attention else 0  # scores and read-out, two style embeddings
    n_macs = macs["n"] + attn_macs

    def graph_bytes(path: Path) -> int:
        """Bytes of the graph's constants that a step reads: all, but one row of the time-to-arrival table."""
        inits = onnx.load(str(path)).graph.initializer
        return sum(numpy_helper.to_array(t).nbytes // (t.dims[0] if t.name == "tta_table" else 1) for t in inits)

    sc = json.loads(onnx_path.with_suffix(".json").read_text())
    fp32_bytes = graph_bytes(onnx_path.parent / sc["step"])
    int8_bytes = graph_bytes(onnx_path.parent / sc["step_int8"])
    kv_bytes = 4 * T * C * 4 if m.cfg.use_attention else 0  # keys and values of both embeddings, float32

    def rate(fn, n: int) -> float:
        fn()
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        return (time.perf_counter() - t0) / n

    out = {"macs_per_step": int(n_macs), "weight_bytes_per_step": int(fp32_bytes),
           "weight_bytes_per_step_int8_graph": int(int8_bytes), "attention_key_value_bytes_per_step": int(kv_bytes),
           "measured": {}}
    for threads in sorted({1, cores}):
        torch.set_num_threads(threads)
        a, b = torch.randn(2048, 2048), torch.randn(2048, 2048)
        gflops = 2 * 2048 ** 3 / rate(lambda: a @ b, 5) / 1e9
        w = torch.randn(fp32_bytes // 4)  # a weights-sized buffer: it stays in the last-level cache, as the weights do
        cache_bw = w.numel() * 4 / rate(w.sum, 50) / 1e9
        v, mat = torch.randn(1, 1024), w[:w.numel() // 1024 * 1024].view(1024, -1)  # the same bytes as one GEMV
        gemv_bw = mat.numel() * 4 / rate(lambda: v @ mat, 50) / 1e9
        x = torch.randn(64 * 1024 * 1024 // 4)  # 256 MB: main memory
        y = torch.empty_like(x)
        dram_bw = 2 * x.numel() * 4 / rate(lambda: y.copy_(x), 10) / 1e9
        out["measured"][f"{threads}_thread{'s' if threads > 1 else ''}"] = {
            "matmul_gflops": round(gflops, 1), "weights_sized_sum_gb_per_s": round(cache_bw, 1),
            "weights_sized_gemv_gb_per_s": round(gemv_bw, 1), "memory_copy_gb_per_s": round(dram_bw, 1)}
    gflops = max(m["matmul_gflops"] for m in out["measured"].values())
    bw = max(max(m["weights_sized_sum_gb_per_s"], m["weights_sized_gemv_gb_per_s"]) for m in out["measured"].values())
    out.update({"matmul_gflops": gflops, "read_gb_per_s": bw,
                "compute_floor_ms": round(2 * n_macs / (gflops * 1e9) * 1e3, 4),
                "bandwidth_floor_ms": round(fp32_bytes / (bw * 1e9) * 1e3, 4),
                "bandwidth_floor_int8_ms": round(int8_bytes / (bw * 1e9) * 1e3, 4),
                "note": "bandwidth floor = weight bytes of the step graph (float32 or int8) ÷ the best read rate "
                        "measured on a buffer of that size (a sum over it, or a (1 × 1024) @ (1024 × ·) product with "
                        "it; it stays in the last-level cache between frames, as the weights do); compute floor = "
                        "2 × multiply-adds ÷ the best rate of a 2048² float32 matrix product; best over 1 thread and "
                        "all cores"})
    return out


def versus_floors(row: dict, fl: dict) -> dict:
    bw = fl["bandwidth_floor_int8_ms"] if "int8" in row["backend"] else fl["bandwidth_floor_ms"]
    return {"backend": row["backend"], "median_ms": row["median_ms"],
            "bandwidth_floor_ms": bw, "times_bandwidth_floor": round(row["median_ms"] / bw, 2),
            "compute_floor_ms": fl["compute_floor_ms"],
            "times_compute_floor": round(row["median_ms"] / fl["compute_floor_ms"], 1)}


# --- the mixture of experts: product with all experts vs. blended weights -------------------------------------------

def moe_blend(e: Transition, cores: int) -> dict:
    out = {}
    layers = e.model.manifold.experts
    for threads in sorted({1, cores}):
        torch.set_num_threads(threads)
        rows = {}
        for B in BATCHES:
            row = {}
            g = torch.Generator().manual_seed(0)
            xs = [torch.randn(B, layer.inp, generator=g) for layer in layers]
            c = torch.softmax(torch.randn(B, layers[0].experts, generator=g), 1)
            with torch.inference_mode():
                for name, fn in (("all_experts_product_ms", MixtureLinear.forward),
                                 ("blended_weights_ms", MixtureLinear.blended)):
                    run = lambda: [fn(layer, x, c) for layer, x in zip(layers, xs)]  # noqa: E731
                    for _ in range(5):
                        run()
                    ts = []
                    for _ in range(50 if B < 128 else 15):
                        t0 = time.perf_counter()
                        run()
                        ts.append(time.perf_counter() - t0)
                    row[name] = round(float(np.median(ts)) * 1e3, 4)
            rows[str(B)] = row
        out[f"{threads}_thread{'s' if threads > 1 else ''}"] = rows
    return {"three_expert_layers": out, "note": "all experts' outputs from one matrix product, then their weighted "
                                                "sum (the model's MixtureLinear) vs. each sample's blended weights"}


# --- the whole command -----------------------------------------------------------------------------------------------

def transition_timing(e: Transition, checkpoint: str | None, cli: bool) -> dict:
    from rsmt.commands.transition import frame_at
    from rsmt.motion.bvh import motion_into_template, write_bvh

    style = REPO / "src" / "rsmt" / "assets" / "samples" / "dataset-2_walk_elderly_017.bvh"
    out: dict = {"clip": str(CLI_CLIP.relative_to(REPO)), "context_frame": 60, "target_frame": 100, "frames": 40}
    torch.set_num_threads(os.cpu_count() or 1)
    with tempfile.TemporaryDirectory() as d:
        if cli:
            cmd = [sys.executable, "-m", "rsmt", "transition", "--context", f"{CLI_CLIP}:60", "--target",
                   f"{CLI_CLIP}:100", "--frames", "40", "--style", str(style), "--out", str(Path(d) / "t.bvh")]
            if checkpoint:
                cmd += ["--checkpoint", checkpoint]
            walls = []
            for _ in range(3):
                t0 = time.perf_counter()
                subprocess.run(cmd, check=True, capture_output=True)
                walls.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-c", "import rsmt.cli, torch"], check=True)
            out["cli_wall_s"] = {"median": round(float(np.median(walls)), 3), "runs": [round(w, 3) for w in walls],
                                 "python_and_imports_s": round(time.perf_counter() - t0, 3)}
        parts = {}
        t0 = time.perf_counter()
        engine = Transition(checkpoint) if cli else e
        parts["load_checkpoint_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        bvh, ctx, _ = engine.load_clip(CLI_CLIP, "context clip")
        _, st, _ = engine.load_clip(style, "style clip")
        fps = engine.model.cfg.fps
        ci, ti = frame_at(ctx, 60, fps, "--context"), frame_at(ctx, 100, fps, "--target")
        ctx = ctx.resample(fps)
        parts["read_bvh_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        phase = engine.phase_of(ctx)
        parts["phase_labels_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        motion = engine.generate(ctx.slice(0, ci + 1), ctx.slice(0, ti + 1), 40, st, context_phase=phase[:ci + 1])
        parts["generate_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        engine.generate(ctx.slice(0, ci + 1), ctx.slice(0, ti + 1), 40, st, context_phase=phase[:ci + 1])
        parts["generate_again_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        write_bvh(Path(d) / "t2.bvh", motion_into_template(bvh, motion))
        parts["write_bvh_s"] = time.perf_counter() - t0
    out["in_process_s"] = {k: round(v, 4) for k, v in parts.items()}
    out["note"] = ("generate = style features, start (prepare + LSTM warm-up), 40 eager steps, bone projection and "
                   "IK back to the input skeleton; generate_again = the same call a second time in the same process "
                   "(no first-call costs); cli_wall_s includes starting Python and the imports")
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", choices=["small", "paper"], default="small")
    p.add_argument("--checkpoint", default=None)
    p.add_argument("--json", required=True)
    a = p.parse_args()
    cores = os.cpu_count() or 1
    # every compiled backend compiles once per batch size and thread count: past dynamo's default of 8 compiles of
    # one function it would fall back to eager silently
    torch._dynamo.config.recompile_limit = 64
    load_before = os.getloadavg()
    t_start = time.perf_counter()
    e = engine_for(a.config, a.checkpoint)
    clip = Clip(e)
    with tempfile.TemporaryDirectory() as d:
        onnx_path = Path(d) / "rsmt.onnx"
        t0 = time.perf_counter()
        export(e.model, onnx_path, e.config, int8=True)
        export_s = time.perf_counter() - t0
        backends = backends_for(e, onnx_path, cores)
        results = measure(backends, clip, np.random.default_rng(0))
        b1 = {n: r["batches"]["1"] for n, r in results.items()}
        thr = {n: max(b["character_frames_per_s"] for b in r["batches"].values()) for n, r in results.items()}
        fp32 = [n for n, r in results.items() if r["precision"] == "float32"]
        pick = lambda names, key, best: best(names, key=key)  # noqa: E731
        fastest = pick(results, lambda n: b1[n]["median_ms"], min)
        fastest32 = pick(fp32, lambda n: b1[n]["median_ms"], min)
        best = pick(results, lambda n: thr[n], max)
        best32 = pick(fp32, lambda n: thr[n], max)
        realtime = {}
        for label, name in (("best", best), ("best_float32", best32)):
            guess = int(results[name]["batches"]["128"]["character_frames_per_s"] / 30)
            realtime[label] = {"backend": name, **realtime_batch(backends[name].for_batch_search(), clip, guess),
                               "throughput_over_30": int(thr[name] // 30)}
        fl = floors(e, clip, onnx_path, cores)

    def row(n):
        return {"backend": n, **b1[n]}

    def top(n):
        return {"backend": n, **max(results[n]["batches"].values(), key=lambda b: b["character_frames_per_s"])}

    out = {
        "config": a.config,
        "machine": f"{platform.processor() or platform.machine()}, {cores} cores, torch {torch.__version__}",
        "cpu_flags": cpu_flags(),  # AVX2 / AVX-512 / VNNI / AMX: which int8 kernels onnxruntime runs
        "load_average_1min": {"start": round(load_before[0], 2), "end": round(os.getloadavg()[0], 2)},
        "frames_per_transition": FRAMES, "rounds": ROUNDS, "onnx_export_s": round(export_s, 2),
        "backends": results,
        "fastest_batch1": row(fastest), "fastest_batch1_float32": row(fastest32),
        "best_throughput": top(best), "best_throughput_float32": top(best32),
        "realtime_characters_30fps": realtime["best"]["batch"],
        "realtime_characters_30fps_float32": realtime["best_float32"]["batch"],
        "realtime": {**realtime, "method": "largest batch whose median step stays within 1/30 s, searched; "
                                           "throughput_over_30 = best character-frames/s of batches 1/16/128 ÷ 30"},
        "floors": fl,
        "fastest_batch1_vs_floors": versus_floors(row(fastest), fl),
        "fastest_batch1_float32_vs_floors": versus_floors(row(fastest32), fl),
        "moe_blend": moe_blend(e, cores),
        "transition": transition_timing(e, a.checkpoint, cli=a.config == "small"),
    }
    out["wall_s"] = round(time.perf_counter() - t_start, 1)
    text = json.dumps(out, indent=2)
    Path(a.json).write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
