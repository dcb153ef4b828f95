"""The numeric equivalence tests hold under PyTorch's other CPU kernels too, on the same machine.

PyTorch picks its vectorised kernels (AVX-512, AVX2, scalar) by the CPU it runs on, and they round differently; the
bounds of the equivalence tests are in what a user could see (centimetres and degrees against float64), so they must
hold under every set. Where this CPU has AVX-512 the equivalence tests are rerun with ``ATEN_CPU_CAPABILITY=avx2``;
where it has AVX2 alone, with ``=default`` (the scalar kernels; in the full tier, ``make test-all``), so that a second
kernel set is checked on every x86-64 machine. onnxruntime picks its kernels by the CPU alone (no such switch): its graphs are compared with
PyTorch's under both runs.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from rsmt.cpu import all_flags

ROOT = Path(__file__).resolve().parents[1]
# the tests that compare two numeric paths of one model (float32 / float64, eager / folded / ONNX / int8 runners)
EQUIVALENCE = ["tests/test_onnx.py::test_the_folded_step_is_the_samplers_step_and_world_pose",
               "tests/test_onnx.py::test_int8_step_graph_stays_within_a_centimetre_and_a_half",
               "tests/test_runner.py::test_every_runner_gives_the_same_world_poses"]


def other_capability(flags) -> str | None:
    """The ATEN_CPU_CAPABILITY that runs kernels other than this CPU's default, or None off x86-64."""
    if any(f.startswith("avx512") for f in flags):
        return "avx2"
    if "avx2" in flags:
        return "default"
    return None


def test_other_capability_is_chosen_by_the_cpu():
    assert other_capability({"avx2", "avx512f", "avx512_vnni"}) == "avx2"
    assert other_capability({"avx2", "fma"}) == "default"
    assert other_capability({"neon"}) is None


def test_the_equivalence_tests_hold_under_the_avx2_kernels_of_an_avx512_cpu():
    """The fast tier's rerun: on a CPU with AVX-512, the equivalence tests under PyTorch's AVX2 kernels."""
    _rerun_under_other_kernels(only="avx2")


@pytest.mark.slow
def test_the_equivalence_tests_hold_under_the_scalar_kernels_of_an_avx2_cpu():
    """The full tier's: on a CPU with AVX2 alone, the equivalence tests under PyTorch's scalar kernels (42 s on 2
    AVX2 cores, beyond the fast tier's budget)."""
    _rerun_under_other_kernels(only="default")


def _rerun_under_other_kernels(only: str) -> None:
    if os.environ.get("ATEN_CPU_CAPABILITY"):
        pytest.skip(f"already under ATEN_CPU_CAPABILITY={os.environ['ATEN_CPU_CAPABILITY']}")
    capability = other_capability(all_flags())
    if capability is None:
        pytest.skip("not an x86-64 CPU with AVX2")
    if capability != only:
        pytest.skip(f"this CPU's other kernels are {capability!r}: see the other test")
    env = {**os.environ, "ATEN_CPU_CAPABILITY": capability, "OMP_NUM_THREADS": "1"}
    used = subprocess.run([sys.executable, "-c", "import torch; print(torch.backends.cpu.get_cpu_capability())"],
                          env=env, capture_output=True, text=True, check=True).stdout.strip()
    assert used.lower() == capability, (used, capability)  # the switch took: these are other kernels
    done = subprocess.run([sys.executable, "-m", "pytest", "-o", "addopts=", "-q", "-p", "no:cacheprovider",
                           "-p", "no:xdist", "-W", "ignore::DeprecationWarning",
                           "-m", "not slow", *EQUIVALENCE], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=600)
    tail = "\n".join((done.stdout + done.stderr).strip().splitlines()[-25:])
    assert done.returncode == 0, f"ATEN_CPU_CAPABILITY={capability}:\n{tail}"
    assert " passed" in tail and " failed" not in tail, tail
