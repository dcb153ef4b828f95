"""Distributed training helpers: one code path for a plain process and for ``torchrun --nproc_per_node N``.

``torchrun`` sets ``RANK``, ``WORLD_SIZE`` and ``LOCAL_RANK``; with ``WORLD_SIZE > 1`` :func:`init_distributed` joins
the process group (NCCL when the ranks train on CUDA, gloo on CPU) and every rank trains a replica wrapped in torch's
own DistributedDataParallel. Without those variables (``python -m rsmt train ...``) it is a world of one and nothing
is wrapped.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import torch
import torch.distributed as dist
from torch.nn.parallel import DistributedDataParallel

from rsmt.errors import RsmtError


@dataclass(frozen=True)
class DistContext:
    rank: int = 0
    world_size: int = 1
    local_rank: int = 0
    device: torch.device = torch.device("cpu")

    @property
    def is_main(self) -> bool:
        return self.rank == 0

    @property
    def distributed(self) -> bool:
        return self.world_size > 1


def _env_int(name: str, default: int) -> int:
    try:
        return int(os.environ.get(name, default))
    except ValueError:
        raise RsmtError(f"environment variable {name}={os.environ[name]!r} is not an integer") from None


def pick_device(device: str | None = None, local_rank: int = 0) -> torch.device:
    """``device`` ('cpu', 'cuda', 'cuda:1'); default CUDA when available. Under torchrun, 'cuda' means this rank's GPU."""
    if device is None:
        device = "cuda" if torch.cuda.is_available() else "cpu"
    d = torch.device(device)
    if d.type == "cuda":
        if not torch.cuda.is_available():
            raise RsmtError("--device cuda was asked for, but torch sees no CUDA device")
        if d.index is None:
            d = torch.device("cuda", local_rank % torch.cuda.device_count())
        torch.cuda.set_device(d)
    return d


def init_distributed(device: str | None = None) -> DistContext:
    """Read torchrun's environment, join the process group when there are several ranks, pick this rank's device."""
    world = _env_int("WORLD_SIZE", 1)
    rank, local_rank = _env_int("RANK", 0), _env_int("LOCAL_RANK", 0)
    dev = pick_device(device, local_rank)
    if world > 1 and not dist.is_initialized():
        dist.init_process_group("nccl" if dev.type == "cuda" else "gloo")
    return DistContext(rank, world, local_rank, dev)


def cleanup() -> None:
    if dist.is_available() and dist.is_initialized():
        dist.destroy_process_group()


def wrap_model(model: torch.nn.Module, ctx: DistContext) -> torch.nn.Module:
    """The model on this rank's device, in DistributedDataParallel when there are several ranks (DDP broadcasts
    rank 0's parameters and buffers, so every replica starts equal)."""
    model = model.to(ctx.device)
    if not ctx.distributed:
        return model
    ids = [ctx.device.index] if ctx.device.type == "cuda" else None
    return DistributedDataParallel(model, device_ids=ids)


def all_reduce_mean(x: torch.Tensor, ctx: DistContext) -> torch.Tensor:
    """Mean of ``x`` over the ranks (``x`` itself in a world of one)."""
    if not ctx.distributed:
        return x
    y = x.detach().clone()
    dist.all_reduce(y, op=dist.ReduceOp.SUM)
    return y / ctx.world_size


def barrier(ctx: DistContext) -> None:
    if ctx.distributed:
        dist.barrier()


def broadcast_flag(flag: bool, ctx: DistContext) -> bool:
    """Rank 0's ``flag`` on every rank (e.g. an error found while rank 0 alone checked the run folder)."""
    if not ctx.distributed:
        return flag
    t = torch.tensor([1 if flag else 0], device=ctx.device)
    dist.broadcast(t, 0)
    return bool(t.item())
