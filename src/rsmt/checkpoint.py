"""Checkpoints as safetensors + JSON, never pickle: weights, optimizer state, config and step, written atomically.

Two files formats, both plain safetensors whose header metadata carries JSON:

- a **model file** (``model.safetensors`` beside ``config.json``): the module's ``state_dict`` only; what inference and
  the bundled assets load (:func:`save_model`, :func:`load_model_files`).
- a **training checkpoint** (``checkpoint.safetensors``): tensors ``model/<name>`` and ``optim/<param>/<key>``; the
  metadata holds the step, the config, the optimizer's non-tensor state (param groups, scalars) and any ``extra``
  JSON the trainer wants back on resume (:func:`save_checkpoint`, :func:`load_checkpoint`).

Every file records a sha256 over its tensors (names, dtypes, shapes, bytes), checked on load, so a truncated or tampered
file raises :class:`CheckpointError` instead of loading garbage. Loading goes through ``safetensors.safe_open`` only:
nothing is ever unpickled.

Every model folder is loaded through :func:`load`, which reads the config's ``kind`` and builds the module with that
kind's builder in :data:`KINDS` (one entry per kind; each model module provides its ``from_config``); the models
shipped with the package live in ``rsmt/assets/<name>`` (:func:`rsmt.assets.bundled`).
"""

from __future__ import annotations

import hashlib
import importlib
import json
import os
from dataclasses import dataclass
from pathlib import Path

import torch
from safetensors import SafetensorError, safe_open
from safetensors.torch import save_file

from rsmt.errors import RsmtError
from rsmt.io import atomic_path, atomic_write_json

FORMAT = "rsmt"
FORMAT_VERSION = 1
MODEL_FILE = "model.safetensors"
CONFIG_FILE = "config.json"
CHECKPOINT_FILE = "checkpoint.safetensors"
PREVIOUS_FILE = "checkpoint.prev.safetensors"  # the checkpoint before the last, kept by save_checkpoint(keep=...)
# optimizer options bound to the device it runs on (a CUDA run's capturable or fused step): on load, the optimizer's
# own (built for this machine), not the file's; the rest of a param group (lr, betas, ...) comes from the file
DEVICE_OPTIONS = ("capturable", "fused", "foreach")


class CheckpointError(RsmtError):
    """A checkpoint or model file that is missing, truncated, tampered with, or does not fit the model or config."""


@dataclass(frozen=True)
class Kind:
    """How :func:`load` builds one kind of model: ``builder`` is ``"module:function"``, a function of the saved config
    returning the (untrained) module, imported on first use; ``what`` and ``name`` word the errors ("not a sampler
    checkpoint", "sampler config is incomplete")."""

    builder: str
    what: str
    name: str

    def build(self, config: dict) -> torch.nn.Module:
        module, function = self.builder.split(":")
        return getattr(importlib.import_module(module), function)(config)


KINDS: dict[str, Kind] = {
    "sampler": Kind("rsmt.models.sampler:from_config", "a sampler checkpoint", "sampler"),
    "manifold": Kind("rsmt.models.manifold:from_config", "a manifold model", "manifold"),
    "phase": Kind("rsmt.models.phase:from_config", "a phase model", "phase model"),
    "style-classifier": Kind("rsmt.models.classifier:from_config", "a style classifier", "style classifier"),
    "style-judge": Kind("rsmt.models.judge:from_config", "a style judge", "style judge"),
}


def tensor_digest(tensors: dict[str, torch.Tensor]) -> str:
    """sha256 over names, dtypes, shapes and raw bytes of ``tensors`` in sorted name order."""
    h = hashlib.sha256()
    for name in sorted(tensors):
        t = tensors[name].detach().to("cpu").contiguous()
        h.update(f"{name}|{t.dtype}|{tuple(t.shape)}|".encode())
        h.update(t.reshape(-1).view(torch.uint8).numpy().tobytes())
    return h.hexdigest()


def save_tensors(path: str | os.PathLike, tensors: dict[str, torch.Tensor], meta: dict,
                 keep: str | os.PathLike | None = None) -> str:
    """Write ``tensors`` (moved to the CPU: the file holds no device) with ``meta`` (JSON) as one safetensors file,
    atomically; returns the tensor digest. ``keep``: where the file ``path`` held before goes (a hard link, made only
    once the new file is written in full). A failed write (a full disk) is a CheckpointError, and ``path`` and
    ``keep`` stay as they were."""
    tensors = {k: v.detach().to("cpu").contiguous() for k, v in tensors.items()}
    digest = tensor_digest(tensors)
    header = {"format": FORMAT, "format_version": str(FORMAT_VERSION), "sha256": digest, "meta": json.dumps(meta)}
    p = Path(path)
    try:
        with atomic_path(p) as tmp:
            save_file(tensors, str(tmp), metadata=header)
            if keep is not None and p.is_file():
                _keep(p, Path(keep))
    except OSError as e:
        kept = "; the file there before is intact" if p.exists() else ""
        raise CheckpointError(f"{p}: could not be written ({e.strerror or e}){kept}") from None
    return digest


def _keep(path: Path, keep: Path) -> None:
    """``keep`` made the file ``path`` is now (a hard link: no copy, no space), replacing what ``keep`` was."""
    tmp = keep.with_name(f".{keep.name}.link.tmp")
    tmp.unlink(missing_ok=True)
    try:
        os.link(path, tmp)
    except OSError:  # a file system without hard links: the previous checkpoint is not kept
        return
    os.replace(tmp, keep)


def load_tensors(path: str | os.PathLike) -> tuple[dict[str, torch.Tensor], dict, str]:
    """(tensors, meta, digest) of a file written by :func:`save_tensors`; CheckpointError if it is not intact."""
    p = Path(path)
    if not p.is_file():
        raise CheckpointError(f"{p}: no such checkpoint file")
    try:
        with safe_open(str(p), framework="pt", device="cpu") as f:  # moved to the model's device when loaded into it
            header = f.metadata() or {}
            tensors = {k: f.get_tensor(k) for k in f.keys()}
    except (SafetensorError, OSError, ValueError, RuntimeError) as e:
        reason = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise CheckpointError(f"{p}: not a readable safetensors file ({reason}); it may be truncated") from None
    if header.get("format") != FORMAT:
        raise CheckpointError(f"{p}: not an rsmt checkpoint (no rsmt metadata)")
    if header.get("format_version") != str(FORMAT_VERSION):
        raise CheckpointError(f"{p}: checkpoint format version {header.get('format_version')} is not supported")
    digest = tensor_digest(tensors)
    if digest != header.get("sha256"):
        raise CheckpointError(f"{p}: tensor checksum mismatch: the file is damaged or was modified")
    try:
        meta = json.loads(header.get("meta", "{}"))
    except json.JSONDecodeError:
        raise CheckpointError(f"{p}: checkpoint metadata is not valid JSON") from None
    return tensors, meta, digest


def _header(p: Path) -> dict:
    """The rsmt header of a file written by :func:`save_tensors`, no tensor read."""
    try:
        with safe_open(str(p), framework="pt") as f:
            header = f.metadata() or {}
    except (SafetensorError, OSError, ValueError, RuntimeError) as e:
        reason = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise CheckpointError(f"{p}: not a readable safetensors file ({reason})") from None
    if header.get("format") != FORMAT:
        raise CheckpointError(f"{p}: not an rsmt checkpoint (no rsmt metadata)")
    return header


def stored_digest(path: str | os.PathLike) -> str:
    """The tensor digest a file written by :func:`save_tensors` records, from its header alone (not recomputed)."""
    return _header(Path(path)).get("sha256", "")


def load_meta(path: str | os.PathLike) -> dict:
    """The metadata of a file written by :func:`save_tensors` (a checkpoint's step, config and extra), from its header
    alone: no tensor is read, so the checksum is not checked (:func:`load_tensors` checks it)."""
    p = Path(path)
    header = _header(p)
    try:
        return json.loads(header.get("meta", "{}"))
    except json.JSONDecodeError:
        raise CheckpointError(f"{p}: checkpoint metadata is not valid JSON") from None


def unwrap(model: torch.nn.Module) -> torch.nn.Module:
    """The module inside a DistributedDataParallel (or the module itself)."""
    return getattr(model, "module", model)


def _load_state(module: torch.nn.Module, state: dict[str, torch.Tensor], where: str) -> None:
    own = module.state_dict()
    missing, unexpected = sorted(set(own) - set(state)), sorted(set(state) - set(own))
    if missing or unexpected:
        what = f"missing {missing[0]!r}" if missing else f"unexpected {unexpected[0]!r}"
        raise CheckpointError(f"{where}: weights do not fit the model ({what})")
    for k, v in state.items():
        if own[k].shape != v.shape:
            raise CheckpointError(f"{where}: weight {k!r} has shape {tuple(v.shape)}, the model wants {tuple(own[k].shape)}")
    module.load_state_dict(state)


def config_difference(a: dict, b: dict, names: tuple[str, str] = ("", "vs"), prefix: str = "") -> str | None:
    """The first key path where two JSON configs differ, as ``"key: <a> vs <b>"`` (``None`` if equal); ``names``
    label the two sides (e.g. ``("checkpoint", "asked")``)."""
    for k in sorted(set(a) | set(b)):
        va, vb = a.get(k, "<absent>"), b.get(k, "<absent>")
        if isinstance(va, dict) and isinstance(vb, dict):
            d = config_difference(va, vb, names, f"{prefix}{k}.")
            if d:
                return d
        elif va != vb:
            left = f"{names[0]} " if names[0] else ""
            return f"{prefix}{k}: {left}{_short(va)} {names[1]} {_short(vb)}"
    return None


def _short(v) -> str:
    s = json.dumps(v)
    return s if len(s) <= 60 else s[:57] + "..."


# --- model files: model.safetensors + config.json --------------------------------------------------------------------

def save_model(folder: str | os.PathLike, model: torch.nn.Module, config: dict) -> str:
    """Write ``model.safetensors`` (weights, config in its metadata) and ``config.json`` into ``folder``; returns the
    weights' digest."""
    folder = Path(folder)
    digest = save_tensors(folder / MODEL_FILE, unwrap(model).state_dict(), {"config": config})
    atomic_write_json(folder / CONFIG_FILE, config)
    return digest


def load_model_files(folder: str | os.PathLike) -> tuple[dict, dict[str, torch.Tensor], str]:
    """(config, state_dict, digest) of a model folder; the JSON config must match the one inside the weights file."""
    folder = Path(folder)
    if not folder.is_dir():
        raise CheckpointError(f"{folder}: no such model folder")
    try:
        config = json.loads((folder / CONFIG_FILE).read_text())
    except FileNotFoundError:
        raise CheckpointError(f"{folder}: no {CONFIG_FILE} (not a model folder)") from None
    except json.JSONDecodeError as e:
        raise CheckpointError(f"{folder / CONFIG_FILE}: not valid JSON ({e.msg}, line {e.lineno})") from None
    state, meta, digest = load_tensors(folder / MODEL_FILE)
    diff = config_difference(config, meta.get("config", {}), (CONFIG_FILE, MODEL_FILE))
    if diff:
        raise CheckpointError(f"{folder}: {CONFIG_FILE} does not match {MODEL_FILE} ({diff})")
    return config, state, digest


def load_weights(module: torch.nn.Module, state: dict[str, torch.Tensor], where: str = "model") -> None:
    """Load ``state`` into ``module`` strictly; CheckpointError naming the first mismatch."""
    _load_state(module, state, where)


def load(folder: str | os.PathLike, kind: str | None = None) -> tuple[torch.nn.Module, dict]:
    """(module in eval mode on the CPU, its config) of a model or run folder, built by the config's ``kind``'s
    builder (:data:`KINDS`) and loaded strictly; with ``kind`` given the folder must hold that kind. The weights'
    sha256 is the module's ``weights_digest``."""
    folder = Path(folder)
    config, state, digest = load_model_files(folder)
    found = config.get("kind")
    if kind is not None and found != kind:
        raise CheckpointError(f"{folder}: not {KINDS[kind].what} (kind {found!r})")
    if found not in KINDS:
        raise CheckpointError(f"{folder}: unknown model kind {found!r} (known: {', '.join(KINDS)})")
    entry = KINDS[found]
    try:
        module = entry.build(config)
    except (KeyError, TypeError, ValueError) as e:
        raise CheckpointError(f"{folder}: {entry.name} config is incomplete ({e})") from None
    _load_state(module, state, str(folder))
    module.eval()
    module.weights_digest = digest
    return module, config


# --- training checkpoints ----------------------------------------------------------------------------------------------

def _optimizer_parts(optimizer: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor], dict]:
    sd = optimizer.state_dict()
    tensors, scalars = {}, {}
    for pid, st in sd["state"].items():
        for k, v in st.items():
            if isinstance(v, torch.Tensor):
                tensors[f"optim/{pid}/{k}"] = v
            else:
                scalars.setdefault(str(pid), {})[k] = v
    return tensors, {"param_groups": sd["param_groups"], "scalars": scalars}


def _optimizer_state(optimizer: torch.optim.Optimizer, tensors: dict[str, torch.Tensor], info: dict, where: str) -> dict:
    current = optimizer.state_dict()["param_groups"]
    groups = info.get("param_groups", [])
    if len(groups) != len(current) or any(len(g["params"]) != len(c["params"]) for g, c in zip(groups, current)):
        raise CheckpointError(f"{where}: optimizer state does not fit the model's parameters")
    for g, c in zip(groups, current):  # JSON turned tuples (betas) into lists
        for k, v in c.items():
            if isinstance(v, tuple) and isinstance(g.get(k), list):
                g[k] = tuple(g[k])
        for k in DEVICE_OPTIONS:  # a GPU run's capturable step resumes on a CPU, a CPU run's on a GPU
            if k in c:
                g[k] = c[k]
    state: dict[int, dict] = {}
    for name, t in tensors.items():
        _, pid, key = name.split("/", 2)
        state.setdefault(int(pid), {})[key] = t
    for pid, sc in info.get("scalars", {}).items():
        state.setdefault(int(pid), {}).update(sc)
    return {"state": state, "param_groups": groups}


def save_checkpoint(path: str | os.PathLike, *, model: torch.nn.Module, step: int, config: dict,
                    optimizer: torch.optim.Optimizer | None = None, extra: dict | None = None,
                    average: torch.nn.Module | None = None, keep: str | os.PathLike | None = None) -> str:
    """Write a training checkpoint atomically (one file: a crash or a full disk leaves the previous one intact);
    ``average``: the weights' moving average (:class:`rsmt.training.loop.Trainer`'s ``ema``); ``keep``: where the
    checkpoint it replaces is kept (:func:`save_tensors`)."""
    tensors = {f"model/{k}": v for k, v in unwrap(model).state_dict().items()}
    if average is not None:
        tensors.update({f"ema/{k}": v for k, v in average.state_dict().items()})
    meta = {"kind": "training-checkpoint", "step": int(step), "config": config, "extra": extra or {}}
    if optimizer is not None:
        opt_tensors, meta["optimizer"] = _optimizer_parts(optimizer)
        tensors.update(opt_tensors)
    return save_tensors(path, tensors, meta, keep=keep)


def load_checkpoint(path: str | os.PathLike, *, model: torch.nn.Module, config: dict | None = None,
                    optimizer: torch.optim.Optimizer | None = None, average: torch.nn.Module | None = None) -> dict:
    """Restore ``model`` (and ``optimizer``, ``average``) from :func:`save_checkpoint`'s file; returns its metadata
    (step, config, extra). With ``config`` given, the checkpoint's config must equal it."""
    tensors, meta, _ = load_tensors(path)
    if meta.get("kind") != "training-checkpoint":
        raise CheckpointError(f"{path}: not a training checkpoint")
    if config is not None:
        diff = config_difference(meta.get("config", {}), config, ("checkpoint", "but asked for"))
        if diff:
            raise CheckpointError(f"{path}: checkpoint was made with another config ({diff})")
    model_state = {k[len("model/"):]: v for k, v in tensors.items() if k.startswith("model/")}
    _load_state(unwrap(model), model_state, str(path))
    if average is not None:
        avg = {k[len("ema/"):]: v for k, v in tensors.items() if k.startswith("ema/")}
        if not avg:
            raise CheckpointError(f"{path}: checkpoint holds no weight average (--ema)")
        _load_state(average, avg, str(path))
    if optimizer is not None:
        if "optimizer" not in meta:
            raise CheckpointError(f"{path}: checkpoint holds no optimizer state")
        opt = {k: v for k, v in tensors.items() if k.startswith("optim/")}
        optimizer.load_state_dict(_optimizer_state(optimizer, opt, meta["optimizer"], str(path)))
    return meta


def bundle_model(run: str | os.PathLike, dest: str | os.PathLike, half: bool = True, extra: dict | None = None,
                 inference: dict | None = None) -> str:
    """Copy a run's model files into ``dest`` (e.g. ``src/rsmt/assets/NAME``) for shipping: floating-point tensors in
    float16 when ``half`` (half the size; loading casts them back to the module's float32), the config unchanged but for
    ``inference`` (defaults for the engine, its ``"inference"`` entry), plus ``extra`` (e.g. the training summary) in
    ``summary.json``. Returns the new weights' digest."""
    config, state, digest = load_model_files(run)
    if inference:  # defaults the engine reads (e.g. the style strength the benchmark chose), in the config
        config = {**config, "inference": {**config.get("inference", {}), **inference}}
    if half:
        state = {k: (v.half() if v.is_floating_point() else v) for k, v in state.items()}
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    new = save_tensors(dest / MODEL_FILE, state, {"config": config})
    atomic_write_json(dest / CONFIG_FILE, config)
    if extra is not None:
        atomic_write_json(dest / "summary.json", {**extra, "source_weights_sha256": digest, "stored_as":
                                                  "float16" if half else "float32"})
    return new
