"""The style sampler's building blocks against their equations, and the transition engine's batching and chaining."""

import math

import numpy as np
import pytest
import torch

from rsmt.inference.transition import Segment
from rsmt.models.sampler import StyleEmbedding, phase_update, plu
from rsmt.motion.bvh import read_bvh

from conftest import DATA


def _set(linear, w, b):
    with torch.no_grad():
        linear.weight.copy_(torch.tensor(w, dtype=torch.float32))
        linear.bias.copy_(torch.tensor(b, dtype=torch.float32))


def test_film_and_attention_match_the_equations():
    C = 2
    emb = StyleEmbedding(2, C, use_attention=True)
    _set(emb.proj, [[1.0, 0.0], [0.0, 2.0]], [0.0, 1.0])
    _set(emb.film_sigma, [[1.0, 0.0], [0.0, 1.0]], [1.0, 0.0])
    _set(emb.film_mu, [[0.0, 1.0], [1.0, 0.0]], [0.0, 0.5])
    _set(emb.query, [[1.0, 0.0], [0.0, 1.0]], [0.0, 0.0])
    _set(emb.key, [[2.0, 0.0], [0.0, 2.0]], [0.0, 0.0])
    _set(emb.value, [[1.0, 1.0], [0.0, 1.0]], [0.0, 0.0])
    tokens = torch.tensor([[[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]])  # k: (B=1, T'=3, C)
    x = torch.tensor([[3.0, -1.0]])
    ctx = emb.prepare(tokens)
    out, weights = emb(x, ctx)
    # by hand
    pooled = np.array([2 / 3, 2 / 3])
    gamma, beta = pooled + [1.0, 0.0], np.array([pooled[1], pooled[0] + 0.5])
    px = np.array([3.0, -2.0 + 1.0])  # proj(x) = (3, -1)
    ln = (px - px.mean()) / np.sqrt(px.var() + 1e-5)
    film = ln * gamma + beta
    h = np.where(film > 0, film, np.exp(film) - 1)  # ELU
    k = tokens[0].numpy()
    keys, values = 2 * k, k @ np.array([[1.0, 1.0], [0.0, 1.0]]).T
    scores = keys @ h / math.sqrt(C)
    a = np.exp(scores - scores.max())
    a /= a.sum()
    att = h + a @ values
    expect = np.where(att > 0, att, np.exp(att) - 1)
    assert np.allclose(weights[0].detach().numpy(), a, atol=1e-5)
    assert np.allclose(out[0].detach().numpy(), expect, atol=1e-5)
    film_only = StyleEmbedding(2, C, use_attention=False)
    film_only.load_state_dict({k: v for k, v in emb.state_dict().items() if not k.startswith(("query", "key", "value"))})
    y, none = film_only(x, film_only.prepare(tokens))
    assert none is None and np.allclose(y[0].detach().numpy(), h, atol=1e-5)


def test_plu():
    x = torch.tensor([-3.0, -1.0, 0.0, 0.5, 1.0, 4.0])
    assert torch.allclose(plu(x), torch.tensor([-1.2, -1.0, 0.0, 0.5, 1.0, 1.3]))


def test_phase_update_keeps_amplitude_and_advances_by_f_dt():
    M, dt = 10, 1 / 30
    S = torch.rand(1, M)
    A = torch.rand(1, M) + 0.5
    Fh = torch.rand(1, M) * 3
    prev = torch.stack([A * torch.cos(2 * math.pi * S), A * torch.sin(2 * math.pi * S)], -1).reshape(1, 2 * M)
    S1 = S + Fh * dt
    agree = torch.stack([A * torch.cos(2 * math.pi * S1), A * torch.sin(2 * math.pi * S1)], -1).reshape(1, 2 * M)
    new = phase_update(prev * 3.0, agree, A, Fh, dt)  # the previous amplitude does not matter, only its direction
    assert torch.allclose(new, agree, atol=1e-5)
    v = new.reshape(M, 2)
    assert torch.allclose(v.norm(dim=-1), A[0], atol=1e-5)
    # a disagreeing prediction: the halfway blend of directions, amplitudes averaged
    other = torch.zeros(1, 2 * M)
    other[0, 0::2] = 2.0
    blend = phase_update(prev, other, A, Fh, dt).reshape(M, 2)
    assert torch.allclose(blend.norm(dim=-1), (A[0] + 2.0) / 2, atol=1e-5)
    mid = torch.atan2(blend[:, 1], blend[:, 0])
    d = torch.remainder(2 * math.pi * S1[0] + math.pi, 2 * math.pi) - math.pi  # angle of P_rot
    expect = torch.atan2(torch.sin(d) / 2, (torch.cos(d) + 1) / 2)  # bisector of P_rot and +x
    assert torch.allclose(mid, expect, atol=1e-4)


def _clip(name):
    return read_bvh(DATA / "bandai" / f"{name}.bvh").to_motion(root="Hips")


def test_batch_of_four_equals_four_single_runs(engine):
    clips = [_clip(n) for n in ["dataset-2_walk_normal_001", "dataset-2_walk_elderly_001",
                                "dataset-2_walk_active_001", "dataset-2_walk-turn-left_normal_001"]]
    style = engine.style_features(clips[1])
    inputs = []
    for k, c in enumerate(clips):
        g_rot, g_pos = c.slice(20 + k, 30 + k).fk()
        t_rot, t_pos = c.slice(58 + k, 60 + k).fk()
        phase = np.random.default_rng(k).normal(size=(10, 20)).astype(np.float32)
        inputs.append((g_pos, g_rot, phase, t_pos, t_rot, style))
    batched = [np.stack(x) for x in zip(*inputs)]
    engine.start(*batched[:5], 25, batched[5])
    poses = [engine.step() for _ in range(25)]
    together = torch.stack([p.positions for p in poses], 1)
    for k, inp in enumerate(inputs):
        engine.start(*[x[None] for x in inp[:5]], 25, inp[5][None])
        single = torch.stack([engine.step().positions for _ in range(25)], 1)
        assert torch.allclose(together[k], single[0], atol=1e-4)
    assert engine.done
    with pytest.raises(Exception, match="complete"):
        engine.step()
    assert engine.attention.shape[:2] == (1, 25) and torch.allclose(engine.attention.sum(-1), torch.ones(1, 25))


def test_chaining_five_segments_is_continuous(engine):
    walk, elderly, active = _clip("dataset-2_walk_normal_001"), _clip("dataset-2_walk_elderly_001"), \
        _clip("dataset-2_walk_active_001")
    phase = np.zeros((walk.num_frames, 20), np.float32)
    phase[:, 0::2] = 1.0
    segs = [Segment(walk.slice(0, 80 + 30 * k), 20 + 5 * k, [elderly, active][k % 2]) for k in range(5)]
    out = engine.sequence(walk.slice(0, 60), segs, context_phase=phase[:60])
    assert out.num_frames == 10 + sum(s.frames for s in segs)
    root = out.positions()[:, 0]
    steps = np.linalg.norm(np.diff(root, axis=0), axis=1)
    joins = np.cumsum([10] + [s.frames for s in segs])[:-1] - 1  # last frame before each segment
    inside = np.delete(steps, joins)
    assert steps[joins].max() <= inside.max() + 1e-6
    assert np.isfinite(out.rotations).all()


def test_no_phase_sampler_reads_no_phase(phased_cache):
    """The w/o-phase ablation (docs/design.md §4.5): on a phase-free manifold the sampler takes no phase input,
    predicts none and has no phase loss; its output is the same whatever phase it is handed."""
    from rsmt.data.cache import load_cache
    from rsmt.training.manifold import build_model, skeleton_ops
    from rsmt.training.sampler import SamplerData, SamplerObjective, SamplerTrainConfig, build_sampler

    torch.manual_seed(0)
    cache = load_cache(phased_cache)
    manifold = build_model(cache, "small", False).eval()
    sampler = build_sampler(cache, manifold, "small", True).eval()
    assert not sampler.cfg.use_phase and sampler.out.out_features == 3 + 6 + sampler.cfg.latent
    t = SamplerTrainConfig(max_length=20)
    b = next(iter(SamplerData(cache, "train", t).fixed_batches(2)))
    with torch.no_grad():
        a = sampler(b.style_clip, b.pos, b.vel, b.rot6d, b.phase, 20, noise=False)
        other = sampler(b.style_clip, b.pos, b.vel, b.rot6d, torch.randn_like(b.phase) * 5, 20, noise=False)
    assert torch.equal(a["pos"], other["pos"]) and torch.equal(a["rot6d"], other["rot6d"])
    parts = SamplerObjective(skeleton_ops(cache), cache.spec, t, 1 / 30).losses(sampler, b, 20, noise=False)
    assert not {"phase_hat", "amplitude", "frequency", "phase"} & set(parts)
    with pytest.raises(ValueError, match="use_phase"):
        from rsmt.models.sampler import StyleSampler

        StyleSampler(sampler.cfg, build_model(cache, "small", True))


def test_world_pose_equals_fk_then_window_frame(engine):
    """The step's world conversion (one FK matrix, yaw as matrices) equals SkeletonOps FK + from_6d + from_window,
    quaternion signs included."""
    from rsmt.data import features
    from rsmt.inference.world import WorldPose
    from rsmt.motion import quat

    torch.manual_seed(0)
    B, P, J = 5, len(engine.spec.position_joints), engine.skeleton.num_joints
    pos, r6 = torch.randn(B, P, 3) * 30, torch.randn(B, J, 6)
    theta, origin = torch.rand(B) * 6 - 3, torch.randn(B, 3) * 100
    ref_p, ref_q = features.from_window(engine.ops.full_positions(pos, r6)[:, None], quat.from_6d(r6)[:, None],
                                        theta, origin)
    plain = WorldPose(engine.skeleton.parents, engine.skeleton.offsets, engine.spec.position_joints)
    p, q = plain(pos, r6, *WorldPose.frame(theta, origin))
    assert torch.allclose(p, ref_p[:, 0], atol=1e-4) and torch.allclose(q, ref_q[:, 0], atol=1e-5)
    # the engine's has the legs solved onto their predicted ankles (test_leg_solve_...), in the window frame
    yaw, yaw_q, _ = WorldPose.frame(theta, origin)
    lp, lq = engine.world.legs(*plain(pos, r6, *WorldPose.frame(torch.zeros(B), torch.zeros(B, 3))))
    solved = engine.world(pos, r6, *WorldPose.frame(theta, origin))
    assert torch.allclose(solved[0], lp @ yaw.transpose(1, 2) + origin[:, None], atol=1e-3)
    assert torch.allclose(solved[1], lq @ yaw_q.transpose(1, 2), atol=1e-5)


def test_leg_solve_keeps_the_ankles_and_drives_them_by_rotations(engine):
    """The per-frame pose's legs (rsmt.inference.world.LegSolve, docs/design.md §3.3): the leg joints are where the
    transitions' bone projection puts them (each ankle kept where its leg reaches it), and the solved rotations put
    them there by forward kinematics from the hip, so that an engine driving its skeleton by the rotations gets those
    feet; the other joints are as before."""
    from rsmt.inference.world import WorldPose
    from rsmt.motion import quat

    torch.manual_seed(1)
    sk, spec = engine.skeleton, engine.spec
    B, P, J = 64, len(spec.position_joints), sk.num_joints
    pos, r6 = torch.randn(B, P, 3) * 15, torch.randn(B, J, 6)
    plain = WorldPose(sk.parents, sk.offsets, spec.position_joints)
    frame = WorldPose.frame(torch.zeros(B), torch.zeros(B, 3))  # the window frame, where the legs are solved
    p0, q0 = plain(pos, r6, *frame)
    p, q = engine.world.legs(p0, q0)
    solve = engine.world.legs
    legs = [j for i in (solve.hips, solve.knees, solve.ankles) for j in i.tolist()]
    below = [j for j in solve.joints() if j not in legs]  # the joints under the ankles
    rest = [j for j in range(J) if j not in solve.joints()]
    assert torch.equal(p[:, rest], p0[:, rest]) and torch.equal(q[:, rest], q0[:, rest])
    projected = engine.ops.project_bones(p0)
    off = torch.as_tensor(sk.offsets, dtype=torch.float32)
    assert len(solve.hips) and below
    for h, k, a in zip(solve.hips.tolist(), solve.knees.tolist(), solve.ankles.tolist()):
        for j in (k, a, *below):
            assert torch.allclose(p[:, j], projected[:, j], atol=1e-3)
        for j in (k, a, *below):  # forward kinematics by the solved rotations
            par = sk.parents[j]
            assert torch.allclose(p[:, par] + quat.mul_vec(q[:, par], off[j].expand(B, 3)), p[:, j], atol=1e-3)
        l1, l2 = float(engine.ops.lengths[k]), float(engine.ops.lengths[a])
        d = (p0[:, a] - p0[:, h]).norm(dim=-1)
        reach = (d < l1 + l2 - 0.01) & (d > abs(l1 - l2) + 0.01)
        assert reach.any() and torch.allclose(p[reach][:, a], p0[reach][:, a], atol=1e-3)
    assert torch.allclose(q.norm(dim=-1), torch.ones(B, J), atol=1e-5)


@pytest.mark.parametrize("toe_ends", [False, True])
def test_leg_solve_on_another_skeleton(toe_ends):
    """The per-frame legs' solve on the Mixamo test clip's skeleton (55 joints, fingers, prefixed names): the legs come
    from the feet given, not from one dataset's joints; with the toes' end sites as joints two generations hang under
    each ankle. Each solved leg keeps its reachable ankle, its rotations put its joints where they are by forward
    kinematics, the other joints are untouched, and the positions are the bone projection's."""
    from rsmt.inference.world import LegSolve
    from rsmt.models.manifold import SkeletonOps
    from rsmt.motion import quat

    bvh = read_bvh(DATA / "mixamo" / "idle.bvh")
    names, parents, offsets = list(bvh.names), [int(p) for p in bvh.parents], np.asarray(bvh.offsets)
    feet = [names.index(f"mixamorig:{side}{j}") for side in ("Left", "Right") for j in ("Foot", "ToeBase")]
    if toe_ends:
        toes = [f for f in feet if names[f].endswith("ToeBase")]
        parents += toes
        offsets = np.concatenate([offsets, [bvh.end_sites[t] for t in toes]])
        names += [names[t] + "_End" for t in toes]
    bvh_offsets, offsets = offsets, torch.as_tensor(offsets, dtype=torch.float32)
    solve = LegSolve(parents, bvh_offsets, feet)
    J, B = len(names), 128
    torch.manual_seed(2)
    # a pose by forward kinematics, the joints from the knees down then moved by up to ±10 cm, as predicted ones are
    q0 = torch.nn.functional.normalize(torch.randn(B, J, 4), dim=-1)
    p0 = torch.zeros(B, J, 3)
    for j in range(1, J):
        p0[:, j] = p0[:, parents[j]] + quat.mul_vec(q0[:, parents[j]], offsets[j].expand(B, 3))
    changed = solve.joints()
    lower = [j for j in changed if j not in solve.hips.tolist()]
    p0[:, lower] += (torch.rand(B, len(lower), 3) - 0.5) * 20
    p, q = solve(p0, q0)
    assert len(solve.hips) == 2 and len(changed) == 2 * (4 + toe_ends)
    rest = [j for j in range(J) if j not in changed]
    assert torch.equal(p[:, rest], p0[:, rest]) and torch.equal(q[:, rest], q0[:, rest])
    projected = SkeletonOps(parents, bvh_offsets, list(range(J)), feet).project_bones(p0, keep_ankles=True)
    assert torch.allclose(p[:, changed], projected[:, changed], atol=1e-3)
    for j in changed:
        if j not in solve.hips.tolist():
            par = parents[j]
            assert torch.allclose(p[:, par] + quat.mul_vec(q[:, par], offsets[j].expand(B, 3)), p[:, j], atol=1e-3)
    for h, k, a in zip(solve.hips.tolist(), solve.knees.tolist(), solve.ankles.tolist()):
        l1, l2 = float(offsets[k].norm()), float(offsets[a].norm())
        d = (p0[:, a] - p0[:, h]).norm(dim=-1)
        reach = (d < 0.98 * (l1 + l2)) & (d > abs(l1 - l2) + 0.01)
        assert reach.sum() > B // 4 and torch.allclose(p[reach][:, a], p0[reach][:, a], atol=1e-3)
    # feet read one joint higher put both legs' hips on the root, which cannot turn onto two thighs: no leg solved
    higher = [names.index(f"mixamorig:{side}{j}") for side in ("Left", "Right") for j in ("Leg", "Foot", "ToeBase")]
    assert len(LegSolve(parents, bvh_offsets, higher).hips) == 0


@pytest.mark.parametrize("backend", ["eager", pytest.param("inductor", marks=pytest.mark.slow)])
def test_compiled_step_equals_eager(engine, backend):
    """Transition.compile()'s step gives the eager positions over 12 frames: with inductor (its default, generated C++,
    slow tier), and in the fast tier with dynamo's eager backend (the same graph capture and guards, no code
    generation)."""
    import copy

    clip = _clip("dataset-2_walk_normal_001")
    g_rot, g_pos = clip.slice(20, 30).fk()
    t_rot, t_pos = clip.slice(58, 60).fk()
    phase = np.random.default_rng(0).normal(size=(10, 20)).astype(np.float32)
    args = [np.stack([x, x]) for x in (g_pos, g_rot, phase, t_pos, t_rot, engine.style_features(clip))]
    engine.start(*args[:5], 12, args[5])
    eager = torch.stack([engine.step().positions for _ in range(12)])
    torch._dynamo.reset()  # compile afresh for this backend
    compiled = copy.copy(engine).compile(**({} if backend == "inductor" else {"backend": backend, "options": {}}))
    compiled.start(*args[:5], 12, args[5])
    assert torch.allclose(torch.stack([compiled.step().positions for _ in range(12)]), eager, atol=1e-3)
