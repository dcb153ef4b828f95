"""Shared training infrastructure: checkpoints (safetensors + JSON, tamper-evident), LR schedule, data order, and the
Trainer's resume contract (an interrupted run continues the same loss curve)."""

import json

import numpy as np
import pytest
import torch

from rsmt import checkpoint as ckpt
from rsmt.errors import RsmtError
from rsmt.training.distributed import DistContext
from rsmt.training.loop import Trainer
from rsmt.training.run_folder import LOSS_LOG, read_loss_log
from rsmt.training.schedules import EpochSampler, cosine_restarts


class Tiny(torch.nn.Module):
    def __init__(self, width=4):
        super().__init__()
        self.lin = torch.nn.Linear(3, width)
        self.bn = torch.nn.BatchNorm1d(width)
        self.out = torch.nn.Linear(width, 1)

    def forward(self, x):
        return self.out(torch.tanh(self.bn(self.lin(x))))


def _trained(steps=3, seed=0):
    torch.manual_seed(seed)
    model = Tiny()
    opt = torch.optim.AdamW(model.parameters(), lr=1e-2, weight_decay=1e-4)
    for _ in range(steps):
        x = torch.randn(8, 3)
        opt.zero_grad()
        model(x).pow(2).mean().backward()
        opt.step()
    return model, opt


def test_checkpoint_round_trip_restores_model_and_optimizer(tmp_path):
    model, opt = _trained()
    path = tmp_path / "checkpoint.safetensors"
    ckpt.save_checkpoint(path, model=model, optimizer=opt, step=3, config={"a": 1}, extra={"note": "x"})
    m2 = Tiny()
    o2 = torch.optim.AdamW(m2.parameters(), lr=1e-2, weight_decay=1e-4)
    meta = ckpt.load_checkpoint(path, model=m2, optimizer=o2, config={"a": 1})
    assert meta["step"] == 3 and meta["extra"] == {"note": "x"}
    for (k, a), b in zip(model.state_dict().items(), m2.state_dict().values()):
        assert torch.equal(a, b), k
    s1, s2 = opt.state_dict(), o2.state_dict()
    assert s1["param_groups"] == s2["param_groups"]  # betas come back as a tuple
    for pid in s1["state"]:
        for k in s1["state"][pid]:
            assert torch.equal(torch.as_tensor(s1["state"][pid][k]), torch.as_tensor(s2["state"][pid][k]))
    # one more identical update on both gives identical weights
    x = torch.randn(8, 3)
    for m, o in ((model, opt), (m2, o2)):
        o.zero_grad()
        m(x).pow(2).mean().backward()
        o.step()
    assert all(torch.equal(a, b) for a, b in zip(model.parameters(), m2.parameters()))


def test_checkpoint_never_unpickles(tmp_path, monkeypatch):
    model, opt = _trained()
    path = tmp_path / "c.safetensors"
    ckpt.save_checkpoint(path, model=model, optimizer=opt, step=1, config={})

    def boom(*a, **k):
        raise AssertionError("torch.load must not be used")

    monkeypatch.setattr(torch, "load", boom)
    ckpt.load_checkpoint(path, model=Tiny(), optimizer=torch.optim.AdamW(Tiny().parameters()), config={})


def test_truncated_or_tampered_files_raise_rsmt_error(tmp_path):
    model, opt = _trained()
    path = tmp_path / "c.safetensors"
    ckpt.save_checkpoint(path, model=model, optimizer=opt, step=1, config={})
    data = path.read_bytes()
    cases = {"truncated": data[: len(data) // 2], "header-cut": data[:20], "empty": b"",
             "tampered": data[:-10] + bytes([data[-10] ^ 0xFF]) + data[-9:], "garbage": b"\x00" * 64}
    for name, blob in cases.items():
        bad = tmp_path / f"{name}.safetensors"
        bad.write_bytes(blob)
        with pytest.raises(ckpt.CheckpointError) as e:
            ckpt.load_checkpoint(bad, model=Tiny())
        assert isinstance(e.value, RsmtError) and "\n" not in str(e.value), name
    with pytest.raises(ckpt.CheckpointError):
        ckpt.load_checkpoint(tmp_path / "missing.safetensors", model=Tiny())


def test_mismatched_config_or_model_raise(tmp_path):
    model, opt = _trained()
    path = tmp_path / "c.safetensors"
    ckpt.save_checkpoint(path, model=model, optimizer=opt, step=1, config={"model": {"width": 4}})
    with pytest.raises(ckpt.CheckpointError, match="model.width: checkpoint 4 but asked for 5"):
        ckpt.load_checkpoint(path, model=Tiny(), config={"model": {"width": 5}})
    with pytest.raises(ckpt.CheckpointError, match="shape"):
        ckpt.load_checkpoint(path, model=Tiny(width=5))


def test_model_folder_round_trip_and_config_check(tmp_path):
    model, _ = _trained()
    digest = ckpt.save_model(tmp_path, model, {"kind": "tiny", "width": 4})
    config, state, d2 = ckpt.load_model_files(tmp_path)
    assert config == {"kind": "tiny", "width": 4} and d2 == digest
    m2 = Tiny()
    ckpt.load_weights(m2, state)
    assert all(torch.equal(a, b) for a, b in zip(model.state_dict().values(), m2.state_dict().values()))
    (tmp_path / "config.json").write_text(json.dumps({"kind": "tiny", "width": 8}))
    with pytest.raises(ckpt.CheckpointError, match="does not match"):
        ckpt.load_model_files(tmp_path)
    with pytest.raises(ckpt.CheckpointError, match="no such model folder"):
        ckpt.load_model_files(tmp_path / "nope")


def test_cosine_restarts_matches_torch_scheduler():
    p = torch.nn.Parameter(torch.zeros(1))
    opt = torch.optim.SGD([p], lr=1e-3)
    sched = torch.optim.lr_scheduler.CosineAnnealingWarmRestarts(opt, T_0=10, T_mult=2, eta_min=1e-5)
    for step in range(80):
        assert cosine_restarts(step, 1e-3, 10, 2, 1e-5) == pytest.approx(opt.param_groups[0]["lr"], rel=1e-9, abs=1e-12)
        opt.step()
        sched.step()
    assert cosine_restarts(30, 1.0, 10, 1) == cosine_restarts(0, 1.0, 10, 1) == 1.0


def test_epoch_sampler_is_reproducible_and_shards_disjointly():
    a, b = EpochSampler(103, 8, seed=3), EpochSampler(103, 8, seed=3)
    assert a.steps_per_epoch == 12
    assert all(np.array_equal(a.batch(s), b.batch(s)) for s in (0, 5, 11, 12, 40, 7))  # any order of access
    assert not np.array_equal(a.batch(0), a.batch(12))  # a new permutation each epoch
    assert not np.array_equal(a.batch(0), EpochSampler(103, 8, seed=4).batch(0))
    r0, r1 = EpochSampler(10, 2, 0, rank=0, world_size=2), EpochSampler(10, 2, 0, rank=1, world_size=2)
    s0, s1 = r0.shard(0), r1.shard(0)
    assert set(s0).isdisjoint(s1) and set(s0) | set(s1) == set(range(10))
    with pytest.raises(RsmtError, match="too few"):
        EpochSampler(5, 8, 0)


def _tiny_run(run_dir, until, resume, data, ema=0.0, config=None, trace=None):
    torch.manual_seed(0)
    model = Tiny()
    opt = torch.optim.AdamW(model.parameters(), lr=1e-2)
    sampler = EpochSampler(len(data), 4, seed=1)
    trainer = Trainer(run_dir, model, opt, config=config or {"kind": "tiny"}, ctx=DistContext(), checkpoint_every=3,
                      lr_at=lambda s: cosine_restarts(s, 1e-2, 4, 2), desc="tiny", ema=ema,
                      evaluate=lambda m: {"val_loss": float(m(data).pow(2).mean())})
    trainer.start(resume)

    def loss(m, x):
        if trace is not None:  # the weights each update starts from
            trace.append({k: v.detach().clone() for k, v in m.state_dict().items()})
        return m(x).pow(2).mean()

    return trainer.fit(lambda s: data[torch.from_numpy(sampler.batch(s))], loss, until)


def test_trainer_resume_reproduces_the_uninterrupted_loss_curve(tmp_path):
    data = torch.randn(20, 3, generator=torch.Generator().manual_seed(0))
    _tiny_run(tmp_path / "full", 10, False, data)
    _tiny_run(tmp_path / "split", 5, False, data)  # checkpoint at 3 and at 5
    with (tmp_path / "split" / LOSS_LOG).open("a") as f:  # a crash after step 5 left rows past the checkpoint
        f.write(json.dumps({"step": 6, "loss": 123.0, "lr": 0.0}) + "\n")
    with pytest.raises(RsmtError, match="already holds a run"):
        _tiny_run(tmp_path / "split", 10, False, data)
    _tiny_run(tmp_path / "split", 10, True, data)
    full = [r for r in read_loss_log(tmp_path / "full" / LOSS_LOG) if "loss" in r]
    split = [r for r in read_loss_log(tmp_path / "split" / LOSS_LOG) if "loss" in r]
    assert [r["step"] for r in split] == list(range(1, 11))
    assert [r["loss"] for r in split] == [r["loss"] for r in full]
    assert [r["lr"] for r in split] == [r["lr"] for r in full]
    with pytest.raises(ckpt.CheckpointError, match="nothing to resume"):
        _tiny_run(tmp_path / "fresh", 4, True, data)


def test_weight_average_is_the_ema_of_the_updates_and_resumes_exactly(tmp_path):
    data = torch.randn(20, 3, generator=torch.Generator().manual_seed(0))
    trace = []
    _tiny_run(tmp_path / "full", 7, False, data, ema=0.8, trace=trace)
    # what the model file holds: a ← 0.8 a + 0.2 w after each update, from the starting weights
    raw, _, _ = ckpt.load_tensors(tmp_path / "full" / ckpt.CHECKPOINT_FILE)
    final = {k[len("model/"):]: v for k, v in raw.items() if k.startswith("model/")}
    weights = trace[1:] + [final]  # after updates 1..7
    expected = {k: v.clone() for k, v in trace[0].items()}
    for w in weights:
        for k, v in expected.items():
            if v.is_floating_point() and k in dict(Tiny().named_parameters()):
                v.lerp_(w[k], 0.2)
            else:  # buffers (BatchNorm statistics) are the current model's
                expected[k] = w[k].clone()
    _, saved, _ = ckpt.load_model_files(tmp_path / "full")
    for k, v in expected.items():
        assert torch.allclose(saved[k], v, atol=1e-6), k
        assert torch.equal(raw[f"ema/{k}"], saved[k])
    assert not torch.allclose(saved["lin.weight"], final["lin.weight"])  # the average, not the last weights
    val = [r for r in read_loss_log(tmp_path / "full" / LOSS_LOG) if "val_loss" in r]
    avg, last = Tiny(), Tiny()
    avg.load_state_dict(saved)
    last.load_state_dict(final)
    with torch.no_grad():  # validation scores the average, and the raw weights beside it
        assert val[-1]["val_loss"] == pytest.approx(float(avg.eval()(data).pow(2).mean()))
        assert val[-1]["raw_val_loss"] == pytest.approx(float(last.eval()(data).pow(2).mean()))

    _tiny_run(tmp_path / "split", 4, False, data, ema=0.8)  # checkpoints at 3 and 4, then resumed
    _tiny_run(tmp_path / "split", 7, True, data, ema=0.8)
    _, resumed, _ = ckpt.load_model_files(tmp_path / "split")
    assert all(torch.equal(resumed[k], saved[k]) for k in saved)


def test_a_run_from_before_an_option_resumes_and_asking_for_an_average_it_lacks_fails(tmp_path):
    data = torch.randn(20, 3, generator=torch.Generator().manual_seed(0))
    _tiny_run(tmp_path / "old", 3, False, data, config={"kind": "tiny", "train": {"lr": 1e-2}})
    # today's config has the option, off: the checkpoint predates it and resumes
    _tiny_run(tmp_path / "old", 4, True, data, config={"kind": "tiny", "train": {"lr": 1e-2, "ema": 0.0}})
    with pytest.raises(ckpt.CheckpointError, match="ema"):  # on, it is another config
        _tiny_run(tmp_path / "old", 5, True, data, ema=0.5, config={"kind": "tiny", "train": {"lr": 1e-2, "ema": 0.5}})
    with pytest.raises(ckpt.CheckpointError, match="lr"):  # any other difference still fails
        _tiny_run(tmp_path / "old", 5, True, data, config={"kind": "tiny", "train": {"lr": 2e-2, "ema": 0.0}})
    with pytest.raises(RsmtError, match="--ema"):
        _tiny_run(tmp_path / "bad", 2, False, data, ema=1.0)


# --- training survives its own faults --------------------------------------------------------------------------------

def _rewrite_meta(path, change):
    """The checkpoint at ``path`` with its JSON metadata changed by ``change(meta)`` (the tensors, and so their
    digest, as they were): what another machine's run would have written."""
    from safetensors import safe_open
    from safetensors.torch import save_file

    with safe_open(str(path), framework="pt") as f:
        header, tensors = f.metadata(), {k: f.get_tensor(k) for k in f.keys()}
    meta = json.loads(header["meta"])
    change(meta)
    save_file(tensors, str(path), metadata={**header, "meta": json.dumps(meta)})


def _one_update(model, opt, x):
    opt.zero_grad()
    model(x).pow(2).mean().backward()
    opt.step()


def test_a_checkpoint_of_a_gpu_run_resumes_on_the_cpu(tmp_path):
    """A CUDA run's optimizer groups say capturable (and fused) steps, which torch refuses on CPU tensors: the groups'
    device options are the resuming optimizer's, the rest the file's, and the update after is the uninterrupted
    run's. (The file itself holds no device: tensors are saved from, and loaded to, the CPU.)"""
    model, opt = _trained()
    path = tmp_path / "gpu.safetensors"
    ckpt.save_checkpoint(path, model=model, optimizer=opt, step=3, config={})

    def as_on_cuda(meta):
        for g in meta["optimizer"]["param_groups"]:
            g.update(capturable=True, fused=True, foreach=None)

    _rewrite_meta(path, as_on_cuda)
    m2 = Tiny()
    o2 = torch.optim.AdamW(m2.parameters(), lr=1e-2, weight_decay=1e-4)
    ckpt.load_checkpoint(path, model=m2, optimizer=o2, config={})
    assert all(g["capturable"] is False and g["fused"] is None for g in o2.param_groups)
    assert o2.param_groups[0]["betas"] == opt.param_groups[0]["betas"]
    assert all(t.device.type == "cpu" for st in o2.state.values() for t in st.values() if torch.is_tensor(t))
    x = torch.randn(8, 3)
    _one_update(model, opt, x)
    _one_update(m2, o2, x)  # raised "If capturable=True, params and state_steps must be on supported devices"
    assert all(torch.equal(a, b) for a, b in zip(model.parameters(), m2.parameters()))


def test_a_checkpoint_of_a_cpu_run_resumes_with_the_resuming_optimizers_device_options(tmp_path):
    """The reverse: a CPU run's file (no fused step) into an optimizer built with the options of another device
    (here the fused step, which CPUs have too): its options kept, the update the same within float32 rounding."""
    model, opt = _trained()
    path = tmp_path / "cpu.safetensors"
    ckpt.save_checkpoint(path, model=model, optimizer=opt, step=3, config={})
    m2 = Tiny()
    o2 = torch.optim.AdamW(m2.parameters(), lr=1e-2, weight_decay=1e-4, fused=True)
    ckpt.load_checkpoint(path, model=m2, optimizer=o2, config={})
    assert all(g["fused"] is True for g in o2.param_groups)
    x = torch.randn(8, 3)
    _one_update(model, opt, x)
    _one_update(m2, o2, x)
    assert all(torch.allclose(a, b, atol=1e-6) for a, b in zip(model.parameters(), m2.parameters()))


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device here (the CPU tests above simulate it)")
def test_a_checkpoint_moves_between_cpu_and_cuda(tmp_path):
    """Where there is a GPU: a run saved on CUDA (capturable AdamW) resumes on the CPU, and a CPU run on CUDA."""
    for src, dst in (("cuda", "cpu"), ("cpu", "cuda")):
        torch.manual_seed(0)
        model = Tiny().to(src)
        opt = torch.optim.AdamW(model.parameters(), lr=1e-2, capturable=src == "cuda")
        _one_update(model, opt, torch.randn(8, 3, device=src))
        path = tmp_path / f"{src}.safetensors"
        ckpt.save_checkpoint(path, model=model, optimizer=opt, step=1, config={})
        m2 = Tiny().to(dst)
        o2 = torch.optim.AdamW(m2.parameters(), lr=1e-2, capturable=dst == "cuda")
        ckpt.load_checkpoint(path, model=m2, optimizer=o2, config={})
        x = torch.randn(8, 3)
        _one_update(model, opt, x.to(src))
        _one_update(m2, o2, x.to(dst))
        assert all(torch.allclose(a.cpu(), b.cpu(), atol=1e-5) for a, b in zip(model.parameters(), m2.parameters()))


@pytest.mark.parametrize("damage", ["truncated", "tampered", "emptied"])
def test_a_damaged_checkpoint_is_refused_and_the_one_before_is_kept(tmp_path, damage):
    """A run checkpointed at steps 3 and 5 keeps the step-3 one beside the latest (a hard link); the latest damaged,
    --resume refuses it naming the one before, which resumes the same loss curve as an uninterrupted run."""
    data = torch.randn(20, 3, generator=torch.Generator().manual_seed(0))
    _tiny_run(tmp_path / "full", 10, False, data)
    run = tmp_path / "split"
    _tiny_run(run, 5, False, data)
    latest, prev = run / ckpt.CHECKPOINT_FILE, run / ckpt.PREVIOUS_FILE
    assert ckpt.load_meta(latest)["step"] == 5 and ckpt.load_meta(prev)["step"] == 3
    kept = prev.read_bytes()
    blob = latest.read_bytes()
    latest.write_bytes({"truncated": blob[: len(blob) * 2 // 3], "emptied": b"",
                        "tampered": blob[:-100] + bytes([blob[-100] ^ 0x55]) + blob[-99:]}[damage])
    with pytest.raises(ckpt.CheckpointError) as e:
        _tiny_run(run, 10, True, data)
    msg = str(e.value)
    assert "\n" not in msg and str(latest) in msg and f"(step 3) is kept in {prev}" in msg, msg
    assert ("checksum mismatch" if damage == "tampered" else "not a readable safetensors file") in msg
    assert prev.read_bytes() == kept
    prev.replace(latest)  # as the message says
    _tiny_run(run, 10, True, data)
    full = [r["loss"] for r in read_loss_log(tmp_path / "full" / LOSS_LOG) if "loss" in r]
    split = [r["loss"] for r in read_loss_log(run / LOSS_LOG) if "loss" in r]
    assert split == full


def test_a_full_disk_during_a_save_leaves_the_last_checkpoint_intact(tmp_path, monkeypatch):
    """The checkpoint write fails half way with ENOSPC (simulated): a one-line CheckpointError naming the step, the
    step-3 checkpoint byte for byte as it was, no temporary file left; --resume later continues the same curve."""
    import errno

    data = torch.randn(20, 3, generator=torch.Generator().manual_seed(0))
    _tiny_run(tmp_path / "full", 10, False, data)
    run = tmp_path / "split"
    _tiny_run(run, 3, False, data)
    latest = run / ckpt.CHECKPOINT_FILE
    good, model_file = latest.read_bytes(), (run / ckpt.MODEL_FILE).read_bytes()
    real = ckpt.save_file

    def full_disk(tensors, filename, metadata=None):
        real(tensors, filename, metadata=metadata)
        with open(filename, "r+b") as f:  # what reached the disk before it filled
            f.truncate(1000)
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(ckpt, "save_file", full_disk)
    with pytest.raises(ckpt.CheckpointError) as e:
        _tiny_run(run, 10, True, data)
    msg = str(e.value)
    assert "\n" not in msg and "saving step 6" in msg and "No space left on device" in msg, msg
    assert "the file there before is intact" in msg and "--resume continues" in msg
    assert latest.read_bytes() == good and (run / ckpt.MODEL_FILE).read_bytes() == model_file
    assert not list(run.glob(".*.tmp*"))
    assert not (run / ckpt.PREVIOUS_FILE).exists()  # nothing kept from a save that did not happen
    monkeypatch.setattr(ckpt, "save_file", real)
    _tiny_run(run, 10, True, data)
    full = [r["loss"] for r in read_loss_log(tmp_path / "full" / LOSS_LOG) if "loss" in r]
    split = [r["loss"] for r in read_loss_log(run / LOSS_LOG) if "loss" in r]
    assert split == full
