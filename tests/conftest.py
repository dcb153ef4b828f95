"""Shared fixtures: a small cache built from the committed clips by the real `rsmt prepare`.

The tests run torch on one thread (OMP_NUM_THREADS, default 1, as the subprocess tests and the training runs do): the
models are small, so a second thread gains little on free cores, and on busy ones its spin-waiting slows steps by
10x or more (400 chained frames: 1.6 s on one thread, 18.8 s on two, at a load average of 1-2 on 2 cores).
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")  # before numpy and torch load their thread pools

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import torch  # noqa: E402

torch.set_num_threads(int(os.environ["OMP_NUM_THREADS"]))

# tests/blender is its own tier (make test-blender: bpy in .venv-blender, where this conftest is not loaded)
collect_ignore = ["blender"]

DATA = Path(__file__).parent / "data"
# a sampler trained without style dropout (no null style): the cross-dataset research sampler BA
PLAIN_SAMPLER = Path(__file__).resolve().parents[1] / "benchmarks" / "models" / "sampler-ba"


@pytest.fixture(scope="session")
def bandai_cache(tmp_path_factory):
    """A cache of the committed Bandai clips (prepare), without phase labels."""
    from rsmt.data.prepare import prepare

    out = tmp_path_factory.mktemp("cache") / "bandai"
    prepare("bandai", DATA / "bandai", out, workers=1)
    return out


@pytest.fixture(scope="session")
def phased_cache(bandai_cache, tmp_path_factory):
    """The committed-clip cache with per-frame phase labels.

    Uses a synthetic phase (a 1 Hz rotation per channel, valid away from clip ends) so that model tests do not
    depend on the phase model; the phase tests exercise the real labelling.
    """
    import shutil

    from rsmt.data.cache import load_cache

    out = tmp_path_factory.mktemp("cache") / "phased"
    shutil.copytree(bandai_cache, out)
    cache = load_cache(out)
    N = cache.arrays["positions"].shape[0]
    valid = np.zeros(N, dtype=bool)
    for i in range(len(cache.clips)):
        s = cache.clip_frames(i)
        valid[s.start + 30:s.stop - 30] = True
    t = np.arange(N) / 30.0
    ang = 2 * np.pi * t[:, None] * (1 + 0.1 * np.arange(10))
    amp = np.full((N, 10), 0.5)
    vec = np.stack([amp * np.cos(ang), amp * np.sin(ang)], axis=-1).reshape(N, 20).astype(np.float32)  # interleaved
    freq = np.broadcast_to(1 + 0.1 * np.arange(10), (N, 10)).astype(np.float32)
    cache.write_arrays("phase.npz", {"phase_vector": vec, "phase_valid": valid, "phase_amplitude": (amp * 0.1).astype(np.float32),
                                     "phase_frequency": freq, "phase_velocity": freq},
                       {"phase_model": "synthetic-test"})
    return out


@pytest.fixture(scope="session")
def engine(phased_cache, tmp_path_factory):
    """A Transition on an untrained small sampler (structure, not quality)."""
    import torch

    from rsmt import checkpoint as ckpt
    from rsmt.data.cache import load_cache
    from rsmt.inference.transition import Transition
    from rsmt.training.manifold import build_model
    from rsmt.training.sampler import SamplerTrainConfig, build_sampler, run_config

    torch.manual_seed(0)
    cache = load_cache(phased_cache)
    manifold = build_model(cache, "small", True).eval()
    sampler = build_sampler(cache, manifold, "small", True)
    folder = tmp_path_factory.mktemp("sampler")
    mcfg = {"model": manifold.cfg.to_json(), "digest": "test"}
    ckpt.save_model(folder, sampler, run_config(cache, sampler, SamplerTrainConfig(), mcfg, "test"))
    return Transition(folder)


@pytest.fixture(scope="session")
def gru_engine(phased_cache, tmp_path_factory):
    """A Transition on an untrained small sampler whose recurrent core is a GRU (``core="gru"``)."""
    import torch

    from rsmt import checkpoint as ckpt
    from rsmt.data.cache import load_cache
    from rsmt.inference.transition import Transition
    from rsmt.training.manifold import build_model
    from rsmt.training.sampler import SamplerTrainConfig, build_sampler, run_config

    torch.manual_seed(0)
    cache = load_cache(phased_cache)
    manifold = build_model(cache, "small", True).eval()
    sampler = build_sampler(cache, manifold, "small", True, core="gru")
    folder = tmp_path_factory.mktemp("gru-sampler")
    mcfg = {"model": manifold.cfg.to_json(), "digest": "test"}
    ckpt.save_model(folder, sampler, run_config(cache, sampler, SamplerTrainConfig(), mcfg, "test"))
    return Transition(folder)


@pytest.fixture(scope="session")
def dropout_engine(phased_cache, tmp_path_factory):
    """A Transition on an untrained small sampler with a null style (style dropout), its null token drawn at random."""
    import torch

    from rsmt import checkpoint as ckpt
    from rsmt.data.cache import load_cache
    from rsmt.inference.transition import Transition
    from rsmt.training.manifold import build_model
    from rsmt.training.sampler import SamplerTrainConfig, build_sampler, run_config

    torch.manual_seed(0)
    cache = load_cache(phased_cache)
    manifold = build_model(cache, "small", True).eval()
    sampler = build_sampler(cache, manifold, "small", True, style_dropout=0.2)
    with torch.no_grad():
        sampler.null_style.normal_()
    folder = tmp_path_factory.mktemp("dropout-sampler")
    mcfg = {"model": manifold.cfg.to_json(), "digest": "test"}
    ckpt.save_model(folder, sampler, run_config(cache, sampler, SamplerTrainConfig(), mcfg, "test"))
    return Transition(folder)


@pytest.fixture(scope="session")
def manifold_reference(phased_cache, tmp_path_factory):
    """losses(steps): step -> training loss of an uninterrupted `rsmt train manifold` run of that many updates, in a
    subprocess on one thread: what the stopped and killed runs of test_stop.py and test_resume.py must reproduce.
    Each length trains once per session (the curve does not depend on --checkpoint-every: batches and noise are
    functions of the step)."""
    import subprocess
    import sys

    from rsmt.training.run_folder import read_loss_log

    done = {}

    def losses(steps: int) -> dict:
        if steps not in done:
            out = tmp_path_factory.mktemp("reference") / "run"
            cmd = [sys.executable, "-m", "rsmt", "train", "manifold", "--data", str(phased_cache), "--steps",
                   str(steps), "--checkpoint-every", "100", "--device", "cpu", "--out", str(out)]
            r = subprocess.run(cmd, env={**os.environ, "OMP_NUM_THREADS": "1"}, capture_output=True, text=True,
                               timeout=300)
            assert r.returncode == 0, r.stderr[-1500:]
            done[steps] = {row["step"]: row["loss"] for row in read_loss_log(out / "loss.jsonl") if "loss" in row}
            assert sorted(done[steps]) == list(range(1, steps + 1))
        return done[steps]

    return losses
