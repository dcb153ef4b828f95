"""What this CPU can do, from ``/proc/cpuinfo``: the instruction-set flags that decide which kernels run (int8 dot
products in onnxruntime, bf16 matrix units in PyTorch). Empty where the file does not exist (not Linux)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

# flags of CPUs with bf16 matrix units (Intel AMX, AVX-512 BF16): where bf16 autocast speeds up training
BF16_FLAGS = ("amx_bf16", "avx512_bf16")


@lru_cache(maxsize=1)
def all_flags() -> frozenset[str]:
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return frozenset()
    for line in text.splitlines():
        if line.startswith("flags"):
            return frozenset(line.split(":", 1)[1].split())
    return frozenset()


def cpu_flags(names=(), prefixes=()) -> list[str]:
    """The flags of this CPU among ``names`` or starting with one of ``prefixes``, sorted."""
    return sorted(f for f in all_flags() if f in names or f.startswith(tuple(prefixes)))


def has_bf16_units() -> bool:
    return bool(cpu_flags(BF16_FLAGS))


def denormals_flushed() -> bool:
    """Whether this thread's floating-point unit flushes denormal floats to zero now (``torch.set_flush_denormal``
    sets it; numpy and everything else in the thread then see it too). No framework has a getter: a float32
    multiplication whose exact result is denormal tells."""
    import numpy as np

    tiny = np.array([2.0 ** -140], dtype=np.float32)  # a float32 denormal (the smallest normal is 2**-126)
    return bool((tiny * np.float32(1.0))[0] == 0.0)
