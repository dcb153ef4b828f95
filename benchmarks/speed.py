"""Per-frame speed of the transition engine on this machine.

    .venv/bin/python benchmarks/speed.py --config small --json speed-small.json

Measures the engine's ``step()`` (one frame for every character of a batch: sampler + manifold decoder + conversion
to world coordinates) at batch 1 (median and p95 latency) and the throughput in character-frames per second at
batches 1, 16 and 128, for PyTorch eager and for the PyTorch options that help on a CPU (inference mode, thread
count, bf16 autocast); and the floors of the batch-1 step: bytes of weights read per step ÷ measured memory
bandwidth, and multiply-adds ÷ measured matrix-multiply rate. ``small`` uses the bundled checkpoint; ``paper`` the
same architecture at the paper's sizes with random weights (speed does not depend on the weights).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
import torch

from rsmt.inference.transition import Transition, bundled_sampler_dir
from rsmt.models.manifold import ManifoldConfig, PhaseManifold
from rsmt.models.sampler import SamplerConfig, StyleSampler


def engine_for(config: str, checkpoint: str | None) -> Transition:
    e = Transition(checkpoint or bundled_sampler_dir())
    if config == "paper":
        m_cfg = ManifoldConfig.preset("paper", **{k: v for k, v in e.model.manifold.cfg.to_json().items()
                                                  if k not in ("size", "expert_hidden")})
        s_cfg = SamplerConfig.preset("paper", **{k: v for k, v in e.model.cfg.to_json().items()
                                                 if k in ("num_joints", "num_position_joints", "style_features", "latent",
                                                          "fps", "phase_channels")})
        e.model = StyleSampler(s_cfg, PhaseManifold(m_cfg)).eval()
    return e


def inputs(e: Transition, batch: int, rng: np.random.Generator):
    from rsmt.motion.bvh import read_bvh
    from rsmt.inference.demo import samples_dir

    clip = read_bvh(samples_dir() / "dataset-2_walk_normal_023.bvh").to_motion(root=e.spec.spec.root)
    g_rot, g_pos = clip.fk()
    style = e.style_features(clip)
    starts = rng.integers(0, 60, batch)
    ctx_p = np.stack([g_pos[s:s + 10] for s in starts])
    ctx_r = np.stack([g_rot[s:s + 10] for s in starts])
    tgt_p = np.stack([g_pos[s + 48:s + 50] for s in starts])
    tgt_r = np.stack([g_rot[s + 48:s + 50] for s in starts])
    phase = rng.normal(size=(batch, 10, 20)).astype(np.float32)
    return ctx_p, ctx_r, phase, tgt_p, tgt_r, np.repeat(style[None], batch, 0)


def time_steps(e: Transition, args, frames: int, autocast: bool, inference_mode: bool) -> np.ndarray:
    ctx = torch.inference_mode() if inference_mode else torch.no_grad()
    times = []
    with ctx, torch.autocast("cpu", dtype=torch.bfloat16, enabled=autocast):
        e.start(*args[:5], frames, args[5])
        for _ in range(frames):
            t0 = time.perf_counter()
            e.step()
            times.append(time.perf_counter() - t0)
    return np.array(times)


def measure(e: Transition, variant: dict, rng) -> dict:
    torch.set_num_threads(variant["threads"])
    out = {}
    for batch in (1, 16, 128):
        args = inputs(e, batch, rng)
        time_steps(e, args, 10, variant["bf16"], variant["inference_mode"])  # warm-up
        t = np.concatenate([time_steps(e, args, 40, variant["bf16"], variant["inference_mode"]) for _ in range(3)])
        out[str(batch)] = {"median_ms": round(float(np.median(t)) * 1e3, 4), "p95_ms": round(float(np.percentile(t, 95)) * 1e3, 4),
                           "character_frames_per_s": round(batch / float(np.median(t)), 1)}
    return out


def floors(e: Transition) -> dict:
    """Weight bytes and multiply-adds of one batch-1 step; measured bandwidth and matmul rate."""
    m = e.model
    macs = {"n": 0}

    def hook(mod, inp, outp):
        if isinstance(mod, torch.nn.Linear):
            macs["n"] += inp[0].shape[0] * mod.in_features * mod.out_features
        elif isinstance(mod, torch.nn.LSTMCell):
            macs["n"] += inp[0].shape[0] * 4 * mod.hidden_size * (mod.input_size + mod.hidden_size)

    from rsmt.models.manifold import MixtureLinear

    def moe_hook(mod, inp, outp):
        macs["n"] += inp[0].shape[0] * mod.inp * mod.experts * mod.out

    hs = [mod.register_forward_hook(moe_hook if isinstance(mod, MixtureLinear) else hook) for mod in m.modules()
          if isinstance(mod, (torch.nn.Linear, torch.nn.LSTMCell, MixtureLinear))]
    rng = np.random.default_rng(0)
    args = inputs(e, 1, rng)
    with torch.no_grad():
        e.start(*args[:5], 5, args[5])
        macs["n"] = 0
        e.step()
    for h in hs:
        h.remove()
    per_step = {n for n, _ in m.named_parameters() if not n.startswith(("style_encoder", "target_encoder"))}
    weight_bytes = sum(p.numel() * p.element_size() for n, p in m.named_parameters() if n in per_step
                       and "film" not in n and ".key." not in n and ".value." not in n)
    a = torch.randn(2048, 2048)
    b = torch.randn(2048, 2048)
    a @ b
    t0 = time.perf_counter()
    for _ in range(5):
        a @ b
    gflops = 5 * 2 * 2048 ** 3 / (time.perf_counter() - t0) / 1e9
    x = torch.randn(64 * 1024 * 1024 // 4)
    y = torch.empty_like(x)
    y.copy_(x)
    t0 = time.perf_counter()
    for _ in range(10):
        y.copy_(x)
    bw = 10 * 2 * x.numel() * 4 / (time.perf_counter() - t0) / 1e9
    return {"macs_per_step": int(macs["n"]), "weight_bytes_per_step": int(weight_bytes),
            "matmul_gflops": round(gflops, 1), "memory_gb_per_s": round(bw, 1),
            "compute_floor_ms": round(2 * macs["n"] / (gflops * 1e9) * 1e3, 4),
            "bandwidth_floor_ms": round(weight_bytes / (bw * 1e9) * 1e3, 4)}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", choices=["small", "paper"], default="small")
    p.add_argument("--checkpoint", default=None)
    p.add_argument("--json", required=True)
    a = p.parse_args()
    e = engine_for(a.config, a.checkpoint)
    rng = np.random.default_rng(0)
    cores = os.cpu_count() or 1
    variants = {
        "eager": {"threads": torch.get_num_threads(), "bf16": False, "inference_mode": False},
        "inference_mode_1_thread": {"threads": 1, "bf16": False, "inference_mode": True},
        f"inference_mode_{cores}_threads": {"threads": cores, "bf16": False, "inference_mode": True},
        f"bf16_{cores}_threads": {"threads": cores, "bf16": True, "inference_mode": True},
    }
    results = {name: {**v, "batches": measure(e, v, rng)} for name, v in variants.items()}
    best = max(results, key=lambda n: max(b["character_frames_per_s"] for b in results[n]["batches"].values()))
    best_b1 = min(results, key=lambda n: results[n]["batches"]["1"]["median_ms"])
    top = max(results[best]["batches"].values(), key=lambda b: b["character_frames_per_s"])
    out = {
        "config": a.config, "machine": f"{platform.processor() or platform.machine()}, {cores} cores, "
                                        f"torch {torch.__version__}",
        "backends": results, "fastest_batch1": {"backend": best_b1, **results[best_b1]["batches"]["1"]},
        "best_throughput": {"backend": best, **top},
        "realtime_characters_30fps": int(top["character_frames_per_s"] // 30),
        "floors": floors(e),
    }
    text = json.dumps(out, indent=2)
    Path(a.json).write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
