"""The phase manifold: expert blending, sizes, learning on a real clip, FK replacement, DDP under torchrun."""

import os
import subprocess
import sys

import pytest
import torch

from rsmt.data.cache import load_cache
from rsmt.models.manifold import ManifoldConfig, MixtureLinear, PhaseManifold
from rsmt.motion import quat
from rsmt.training.manifold import ManifoldObjective, ManifoldTrainConfig, build_model, skeleton_ops
from rsmt.training.manifold_data import WindowData


def test_mixture_equals_per_sample_weighted_experts():
    torch.manual_seed(0)
    layer = MixtureLinear(8, 13, 7)
    with torch.no_grad():
        layer.bias.normal_()
    x, c = torch.randn(5, 13), torch.softmax(torch.randn(5, 8), dim=1)
    y = layer(x, c)
    for b in range(5):
        w = sum(c[b, k] * layer.expert(k)[0] for k in range(8))
        bias = sum(c[b, k] * layer.expert(k)[1] for k in range(8))
        assert torch.allclose(y[b], x[b] @ w + bias, atol=1e-5)
    # the explicit per-sample blend (speed.py's comparison) gives the same output
    assert torch.allclose(y, layer.blended(x, c), atol=1e-5)


@pytest.mark.parametrize("size,J,P,expected", [("paper", 23, 14, (3.8e6, 5.5e6)), ("small", 21, 14, (1.0e6, 2.5e6))])
def test_shapes_and_sizes(size, J, P, expected):
    cfg = ManifoldConfig.preset(size, num_joints=J, num_position_joints=P)
    m = PhaseManifold(cfg)
    n = sum(p.numel() for p in m.parameters())
    assert expected[0] < n < expected[1]
    B, T = 3, 6
    pos, vel = torch.randn(B, T, P, 3), torch.randn(B, T, P, 3)
    rot = quat.to_6d(quat.normalize(torch.randn(B, T, J, 4)))
    out_pos, out_vel, out_rot, kl = m(pos, vel, rot, torch.randn(B, T, 20))
    assert out_pos.shape == (B, T - 2, P, 3) and out_vel.shape == (B, T - 2, P, 3) and out_rot.shape == (B, T - 2, J, 6)
    assert kl.ndim == 0 and torch.isfinite(kl)
    # the root follows the given root motion exactly
    assert torch.allclose(out_vel[:, :, 0], vel[:, 2:, 0], atol=1e-6)
    assert torch.allclose(out_rot[:, :, 0], rot[:, 2:, 0], atol=1e-6)
    no_phase = PhaseManifold(ManifoldConfig.preset(size, num_joints=J, num_position_joints=P, use_phase=False))
    assert no_phase.gating[0].in_features == cfg.latent


def test_optimisation_lowers_loss_on_a_real_clip(phased_cache):
    torch.manual_seed(0)
    cache = load_cache(phased_cache)
    t = ManifoldTrainConfig(bone_projection_prob=0.0, crop=10)
    data = WindowData(cache, "train", t.crop)
    model = build_model(cache, "small", True)
    obj = ManifoldObjective(skeleton_ops(cache), cache.spec, t, steps_per_epoch=1)
    batch = data.train_batch(0, 8, seed=0)
    opt = torch.optim.Adam(model.parameters(), lr=1e-3, betas=(0.5, 0.9), amsgrad=True)
    model.eval()  # no dropout: compare the same function before and after
    with torch.no_grad():
        before = float(sum(obj.losses(model, batch, project=False, sample=False)[k] for k in ("pos", "rot")))
    model.train()
    for _ in range(15):
        opt.zero_grad()
        loss = obj(model, batch)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
    model.eval()
    with torch.no_grad():
        after = float(sum(obj.losses(model, batch, project=False, sample=False)[k] for k in ("pos", "rot")))
    assert after < 0.5 * before


def test_fk_replacement_gives_bone_lengths(phased_cache):
    cache = load_cache(phased_cache)
    ops = skeleton_ops(cache)
    spec = cache.spec
    data = WindowData(cache, "train", 25)
    b = data.train_batch(3, 4, seed=1)
    noisy = b.pos + 3.0 * torch.randn_like(b.pos)  # wrong positions for position-represented joints
    full = ops.full_positions(noisy, b.rot6d)
    lengths = torch.as_tensor(cache.skeleton.bone_lengths(), dtype=torch.float32)
    for j in spec.rotation_joints:
        p = cache.skeleton.parents[j]
        d = (full[..., j, :] - full[..., p, :]).norm(dim=-1)
        assert torch.allclose(d, lengths[j].expand_as(d), atol=1e-3)
    # on ground truth the FK positions equal the data's
    exact = ops.full_positions(b.pos, b.rot6d)
    assert (exact - b.positions).abs().max() < 1e-3
    projected = ops.project_bones(full)
    for j in range(1, cache.skeleton.num_joints):
        p = cache.skeleton.parents[j]
        d = (projected[..., j, :] - projected[..., p, :]).norm(dim=-1)
        assert torch.allclose(d, lengths[j].expand_as(d), atol=1e-3)


@pytest.mark.parametrize("steps", [1, pytest.param(3, marks=pytest.mark.slow)])
def test_torchrun_two_gloo_processes(phased_cache, tmp_path, steps):
    """torchrun, two gloo ranks on CPU (DDP, the gradients all-reduced; rank 0 writes): one step in the fast tier,
    three in the slow one (with the phase trainer's torchrun run, tests/test_phase_train.py)."""
    run = tmp_path / "run"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    cmd = [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", "2", "-m", "rsmt",
           "train", "manifold", "--config", "small", "--data", str(phased_cache), "--out", str(run),
           "--max-steps", str(steps), "--device", "cpu"]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert (run / "checkpoint.safetensors").exists() and (run / "model.safetensors").exists()
    assert (run / "config.json").exists()
    with open(run / "model.safetensors", "rb") as f:
        assert f.read(8) != b"\x80\x04\x95" and not f.read(2).startswith(b"PK")  # not pickle / zip
    from rsmt.training.run_folder import read_loss_log

    assert [r["step"] for r in read_loss_log(run / "loss.jsonl") if "loss" in r] == list(range(1, steps + 1))


def test_projection_keeps_each_ankle_where_the_leg_reaches(phased_cache):
    """SkeletonOps.project_bones (docs/design.md §3.3): every bone at the skeleton's length; each leg's ankle stays
    where it was predicted if the leg reaches it short of its soft zone (else it lies on the line from the hip towards
    it, the leg eased short of straight),
    its knee bends in the plane of hip, ankle and predicted knee, on the predicted knee's side; captured poses come
    back as they are. The legs come from the spec's feet, none named here."""
    from rsmt.models.manifold import SkeletonOps, leg_chains
    from rsmt.motion.ik import SOFT_ZONE

    cache = load_cache(phased_cache)
    sk = cache.skeleton
    ops = SkeletonOps(sk.parents, sk.offsets, cache.spec.position_joints, cache.spec.feet)
    assert [a for _, _, a in ops.legs] == [f for f in cache.spec.feet if sk.parents[f] not in cache.spec.feet]
    assert leg_chains(list(sk.parents), []) == []
    b = WindowData(cache, "train", 25).train_batch(3, 8, seed=1)
    moved = (ops.project_bones(b.positions) - b.positions).norm(dim=-1)  # captured poses: only extended legs move,
    leg = sorted({j for h, k, a in ops.legs for j in (k, a)} | {c for c in range(sk.num_joints) if sk.parents[c] in
                                                                  {a for _, _, a in ops.legs}})
    rest = [j for j in range(sk.num_joints) if j not in leg]
    longest = max(float(sk.bone_lengths()[k] + sk.bone_lengths()[a]) for _, k, a in ops.legs)
    assert moved[..., rest].max() < 1e-3 and moved[..., leg].max() < SOFT_ZONE * longest  # within their soft zone
    assert torch.equal(ops.project_bones(b.positions, keep_ankles=False), skeleton_ops(cache).project_bones(b.positions))
    torch.manual_seed(0)
    noisy = b.positions + 3.0 * torch.randn_like(b.positions)
    lengths = torch.as_tensor(sk.bone_lengths(), dtype=torch.float32)
    far = noisy.clone()
    h0, _, a0 = ops.legs[0]
    far[..., a0, :] = far[..., h0, :] + (far[..., a0, :] - far[..., h0, :]) * 3.0  # out of the leg's reach
    for x in (noisy, far):
        out = ops.project_bones(x)
        for j in range(1, sk.num_joints):
            d = (out[..., j, :] - out[..., sk.parents[j], :]).norm(dim=-1)
            assert torch.allclose(d, lengths[j].expand_as(d), atol=2e-3)
        for h, k, a in ops.legs:
            reach = (x[..., a, :] - out[..., h, :]).norm(dim=-1)
            full = lengths[k] + lengths[a]
            ok = (reach < (1 - SOFT_ZONE) * full - 0.01) & (reach > (lengths[k] - lengths[a]).abs() + 0.01)
            assert ((out[..., a, :] - x[..., a, :]).norm(dim=-1)[ok] < 1e-3).all()  # the ankle kept
            assert x is far or ok.float().mean() > 0.5
            line = torch.nn.functional.normalize(x[..., a, :] - out[..., h, :], dim=-1)
            along = torch.nn.functional.normalize(out[..., a, :] - out[..., h, :], dim=-1)
            assert ((line * along).sum(-1)[~ok] > 1 - 1e-4).all()  # out of reach: towards it
            extended = (out[..., a, :] - out[..., h, :]).norm(dim=-1) / full
            assert (extended < 1 + 1e-5).all() and (extended[~ok] > 1 - SOFT_ZONE - 1e-3).all()  # eased, not past
            normal = torch.nn.functional.normalize(
                torch.linalg.cross(out[..., a, :] - out[..., h, :], x[..., k, :] - out[..., h, :]), dim=-1)
            assert ((out[..., k, :] - out[..., h, :]) * normal).sum(-1).abs().max() < 1e-2  # in the plane
            side = lambda p: ((p - out[..., h, :]) * torch.linalg.cross(normal, line)).sum(-1)  # noqa: E731
            assert (side(out[..., k, :]) * side(x[..., k, :]) >= -1e-3).all()  # on the predicted knee's side
            if x is far and k == ops.legs[0][1]:
                assert not ok.any()
