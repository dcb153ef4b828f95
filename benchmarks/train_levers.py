"""The sampler trainer's speed levers one at a time, in one process on one thread, interleaved.

    .venv/bin/python benchmarks/train_levers.py --data cache/bandai --json benchmarks/results/train-levers.json

Each configuration builds the real training session (:func:`rsmt.training.sampler.sampler_session`: data, model,
objective, optimizer) and times ``--updates`` updates (batch, loss, backward, clipping, Adam step) at the same steps,
after one untimed update; the configurations take turns for ``--rounds`` rounds and the median per configuration is
reported, in windows per second and against the first. One thread, so the processes lever (two DDP processes on two
cores, ``benchmarks/train_speed.py``) is not in it; the code-level levers (denormals flushed, the warm-up without the
decoder) are on in every row.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import tempfile
import time
from pathlib import Path

import torch

from rsmt.assets import bundled
from rsmt.cpu import has_bf16_units
from rsmt.training.distributed import DistContext
from rsmt.training.sampler import sampler_session

CONFIGS = {  # name: (batch, style clips, bf16)
    "batch 32 (today)": (32, 0, False),
    "batch 256": (256, 0, False),
    "batch 256, 8 style clips": (256, 8, False),
    "batch 256, 8 style clips, bf16": (256, 8, True),
}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", required=True, help="training cache (with phase labels)")
    p.add_argument("--json", default=None)
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--updates", type=int, default=2, help="timed updates per configuration and round")
    a = p.parse_args()
    torch.set_num_threads(1)
    torch.set_flush_denormal(True)
    ctx = DistContext()
    sessions = {}
    with tempfile.TemporaryDirectory() as d:
        for name, (batch, clips, bf16) in CONFIGS.items():
            if bf16 and not has_bf16_units():
                print(f"{name}: skipped (no bf16 matrix units on this CPU)")
                continue
            overrides = {"batch_size": batch, "style_clips": clips, "bf16": bf16, "steps": 1}
            trainer, batch_at, objective, _ = sampler_session(a.data, str(bundled("manifold")), str(Path(d) / "r"),
                                                              ctx=ctx, overrides=overrides, validate=False)
            sessions[name] = (trainer, batch_at, objective, batch)
        times = {name: [] for name in sessions}
        for r in range(a.rounds):
            for name, (trainer, batch_at, objective, batch) in sessions.items():
                model, opt = trainer.model, trainer.optimizer
                model.train()
                spent = 0.0
                for k in range(a.updates + (1 if r == 0 else 0)):  # the first update of all is untimed
                    step = 1 + k
                    t0 = time.perf_counter()
                    b = batch_at(step)
                    opt.zero_grad(set_to_none=True)
                    with torch.autocast("cpu", dtype=torch.bfloat16, enabled=trainer.bf16):
                        loss = objective(model, b)
                    loss.backward()
                    torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
                    opt.step()
                    if r or k:
                        spent += time.perf_counter() - t0
                times[name].append(batch * a.updates / spent)
                print(f"round {r + 1}/{a.rounds} {name:32s} {times[name][-1]:7.1f} windows/s "
                      f"(load {os.getloadavg()[0]:.2f})", flush=True)
    med = {name: round(statistics.median(v), 2) for name, v in times.items()}
    first = next(iter(med.values()))
    report = {"threads": 1, "updates": a.updates, "rounds": a.rounds, "windows_per_s": med,
              "against_first": {k: round(v / first, 2) for k, v in med.items()}, "runs": times}
    for name, v in med.items():
        print(f"{name:32s} {v:7.1f} windows/s  {v / first:5.2f}x")
    if a.json:
        Path(a.json).write_text(json.dumps(report, indent=1) + "\n")


if __name__ == "__main__":
    main()
