"""The controls recipe's training pieces (rsmt.training.controls) and warm starts (`rsmt train sampler --init`): style
swaps change only the chosen groups' clips, a moved target moves the root path smoothly and leaves the context alone,
the style term tells styles apart, and a warm-started run starts from its source's weights and counts its windows."""

import json

import numpy as np
import pytest
import torch

from rsmt import checkpoint as ckpt
from rsmt.assets import bundled
from rsmt.cli import main
from rsmt.data.cache import load_cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.training.controls import load_style_model, move_targets, style_distance, turn_targets
from rsmt.training.sampler import SamplerData, SamplerTrainConfig, sampler_session

from conftest import PLAIN_SAMPLER

MANIFOLD = bundled("manifold")


def _train(cache, out, *extra):
    return main(["train", "sampler", "--data", str(cache), "--manifold", str(MANIFOLD), "--out", str(out),
                 "--batch-size", "4", "--style-clips", "2", "--device", "cpu", *extra])


def test_style_swap_replaces_only_the_chosen_groups(phased_cache):
    data = SamplerData(load_cache(phased_cache), "train", SamplerTrainConfig())
    plain = data.train_batch(5, 8, 0, 0, style_clips=4)
    swapped = data.train_batch(5, 8, 0, 0, style_clips=4, style_swap=0.5)
    assert swapped.swap.sum() == 4 and plain.swap is None
    groups = swapped.swap.view(4, 2)
    assert (groups.all(1) | ~groups.any(1)).all()  # whole groups
    for g in range(4):
        same = torch.equal(plain.style_clip[g], swapped.style_clip[g])
        assert same != bool(groups[g, 0]), g
        style = swapped.clip_style[2 * g]
        assert (style != swapped.style[0]) == bool(groups[g, 0])
    assert torch.equal(plain.pos, swapped.pos)  # the windows themselves are the same


def test_a_moved_target_moves_the_root_path_smoothly_and_not_the_context(phased_cache):
    data = SamplerData(load_cache(phased_cache), "train", SamplerTrainConfig())
    b = data.train_batch(2, 4, 0, 0)
    L = 30
    moved = torch.tensor([True, False, True, False])
    d = torch.tensor([2.0, 2.0, -1.0, 0.5])
    pos, vel, positions = move_targets(b, L, moved, d)
    tgt = CONTEXT + L - 1
    assert torch.equal(pos[:, :CONTEXT], b.pos[:, :CONTEXT]) and torch.equal(pos[~moved], b.pos[~moved])
    want = (b.pos[:, tgt, 0] - b.pos[:, CONTEXT - 1, 0]) * (d - 1)[:, None]
    got = pos[:, tgt, 0] - b.pos[:, tgt, 0]
    assert torch.allclose(got[moved][:, [0, 2]], want[moved][:, [0, 2]], atol=1e-4)
    assert got[:, 1].abs().max() < 1e-6  # on the ground
    shift = pos - b.pos
    assert torch.allclose(vel - b.vel, torch.diff(shift, dim=1, prepend=shift[:, :1]), atol=1e-3)  # consistent
    assert torch.allclose(positions - b.positions, shift[:, :, :1].expand_as(positions - b.positions), atol=1e-3)



def test_a_turned_target_turns_the_frames_after_the_context_about_its_last_root(phased_cache):
    """turn_targets: the context untouched, the target frame turned by θ about the last context root (positions and
    rotations together, so the skeleton's FK of the turned rotations gives the turned positions), the turn ramped."""
    from rsmt.motion import quat
    from rsmt.training.manifold import skeleton_ops

    cache = load_cache(phased_cache)
    data = SamplerData(cache, "train", SamplerTrainConfig())
    b = data.train_batch(2, 4, 0, 0)
    L = 30
    turned = torch.tensor([True, False, True, True])
    theta = torch.tensor([np.pi / 2, 1.0, -np.pi, 0.3])
    t = turn_targets(b, L, turned, theta)
    tgt = CONTEXT + L - 1
    for k in ("pos", "vel", "rot6d", "positions"):
        x, y = getattr(t, k), getattr(b, k)
        assert torch.equal(x[:, :CONTEXT], y[:, :CONTEXT]) and torch.equal(x[1], y[1]), k
    pivot = b.pos[:, CONTEXT - 1, 0] * torch.tensor([1.0, 0.0, 1.0])
    for i in (0, 2, 3):
        q = quat.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.array(float(theta[i])))
        want = quat.mul_vec(np.broadcast_to(q, (b.positions.shape[2], 4)),
                            (b.positions[i, tgt] - pivot[i]).double().numpy()) + pivot[i].double().numpy()
        np.testing.assert_allclose(t.positions[i, tgt].double().numpy(), want, atol=1e-3)
        # facing turned by θ at the target, half-way (smoothstep) at the middle of the transition
        f0, f1 = (cache.spec.facing(x.double().numpy()) for x in (b.positions[i, tgt], t.positions[i, tgt]))
        turn = np.arctan2(np.cross(f0, f1)[1], (f0 * f1).sum())
        assert abs(np.angle(np.exp(1j * (turn - float(theta[i]))))) < 1e-3
    ops = skeleton_ops(cache)
    np.testing.assert_allclose(ops.full_positions(t.pos, t.rot6d).numpy(), t.positions.numpy(), atol=1e-2)
    step = lambda p: torch.diff(p, dim=1, prepend=p[:, :1])  # noqa: E731
    assert torch.allclose(t.vel - b.vel, step(t.pos) - step(b.pos), atol=1e-4)


def test_the_sampler_trains_with_turned_targets(phased_cache, tmp_path, capsys):
    """--turn-fraction / --turn-max reach the config and a few updates run; bad values are one-line errors."""
    out = tmp_path / "turned"
    assert _train(phased_cache, out, "--steps", "2", "--move-fraction", "0.9", "--turn-fraction", "0.9",
                  "--turn-max", "120", "--config", "small") == 0
    train = json.loads((out / "config.json").read_text())["train"]
    assert (train["turn_fraction"], train["turn_max"]) == (0.9, 120.0)
    for bad, msg in ((["--turn-fraction", "1.5"], "--turn-fraction is a share"), (["--turn-max", "200"], "at most 180"),
                     (["--turn-max", "-1"], "non-negative")):
        capsys.readouterr()
        assert _train(phased_cache, tmp_path / "bad", "--steps", "1", *bad) != 0
        err = capsys.readouterr().err.strip()
        assert msg in err and "Traceback" not in err, err


def test_the_style_term_tells_styles_apart(phased_cache):
    cache = load_cache(phased_cache)
    data = SamplerData(cache, "train", SamplerTrainConfig())
    model = load_style_model("", cache.meta["skeleton"]["names"], "cpu")
    styles = [s for s in data.style_names if len(data.style_starts.get(s, [])) >= 2][:2]
    assert len(styles) == 2
    a, a2, b = (data.style_clips(np.array([data.style_starts[s][i]])) for s, i in
                ((styles[0], 0), (styles[0], 1), (styles[1], 0)))
    assert float(style_distance(model, a, a)) < 1e-5
    assert float(style_distance(model, a, b)) > float(style_distance(model, a, a2))
    assert all(not p.requires_grad for p in model.parameters())


def test_the_skate_term_is_the_benchmarks_foot_skate(phased_cache):
    """On captured feet the training term equals the benchmark's metric (same floor), and it grows when the feet
    slide: the whole window dragged along the ground."""
    from rsmt.evaluation.metrics import foot_skate as metric
    from rsmt.motion.contacts import contact_height
    from rsmt.training.controls import foot_skate

    cache = load_cache(phased_cache)
    data = SamplerData(cache, "train", SamplerTrainConfig())
    b = data.train_batch(3, 8, 0, 0)
    feet, L = list(cache.spec.feet), 20
    gt = b.positions[:, :, feet]
    gen = gt[:, CONTEXT:CONTEXT + L]
    c = b.contacts[:, CONTEXT:CONTEXT + L]
    floor = contact_height(gen[..., 1].numpy(), c.numpy())  # the benchmark's floor: median height on contact frames
    want = metric(gt[:, CONTEXT - 1:CONTEXT + L].numpy(), list(range(len(feet))), floor)
    got = float(foot_skate(gen, gt, b.contacts, L))
    assert got == pytest.approx(want, rel=1e-4)
    drag = gen + torch.linspace(0, 40, L)[None, :, None, None] * torch.tensor([1.0, 0.0, 0.0])
    assert float(foot_skate(drag, gt, b.contacts, L)) > got + 1.0
    # --skate-lift: the same value; the gradient also lifts the dragged feet (and only pushes them up)
    drag.requires_grad_(True)
    plain, lifted = foot_skate(drag, gt, b.contacts, L), foot_skate(drag, gt, b.contacts, L, lift=1.0)
    assert lifted.item() == pytest.approx(plain.item(), rel=1e-6)
    g0, g1 = (torch.autograd.grad(x, drag)[0][..., 1] for x in (plain, lifted))
    assert float((g1 - g0).max()) <= 0 and float((g1 - g0).min()) < -1e-4


def test_the_ground_term_is_the_lowest_foots_distance_from_its_contact_height(phased_cache):
    """Captured feet come down to their contact height (the ground term near 0); lifted 3 cm, all of them, it is 3."""
    from rsmt.training.controls import ground

    cache = load_cache(phased_cache)
    b = SamplerData(cache, "train", SamplerTrainConfig()).train_batch(3, 8, 0, 0)
    feet, L = list(cache.spec.feet), 20
    gt = b.positions[:, :, feet]
    gen = gt[:, CONTEXT:CONTEXT + L]
    assert float(ground(gen, gt, b.contacts, L)) < 1.0
    up = gen + torch.tensor([0.0, 3.0, 0.0])
    assert float(ground(up, gt, b.contacts, L)) == pytest.approx(3.0, abs=float(ground(gen, gt, b.contacts, L)) + 1e-4)


def test_controls_options_train_and_are_recorded(phased_cache, tmp_path, capsys):
    out = tmp_path / "run"
    assert _train(phased_cache, out, "--max-steps", "2", "--checkpoint-every", "2", "--style-swap", "0.5",
                  "--move-fraction", "0.5", "--style-weight", "0.2", "--skate-weight", "0.3", "--move-range", "-1.5",
                  "2.5", "--warp-fraction", "0.5", "--warp-top", "0.5", "--warp-ease", "--short-fraction", "0.5",
                  "--pace-switch", "0.25", "--skate-lift", "0.5", "--ground-weight", "2") == 0
    train = json.loads((out / "config.json").read_text())["train"]
    assert (train["style_swap"], train["move_fraction"], train["style_weight"], train["skate_weight"]) == \
        (0.5, 0.5, 0.2, 0.3)
    assert (train["move_min"], train["move_max"], train["warp_fraction"], train["warp_top"]) == (-1.5, 2.5, 0.5, 0.5)
    assert (train["warp_ease"], train["short_fraction"], train["pace_switch"]) == (True, 0.5, 0.25)
    assert (train["skate_lift"], train["skate_lift_band"], train["ground_weight"]) == (0.5, False, 2.0)
    trainer, batch_at, objective, _ = sampler_session(str(phased_cache), str(MANIFOLD), str(tmp_path / "s"),
                                                      device="cpu", overrides=train, validate=False)
    b = batch_at(0)
    parts = objective.losses(trainer.model, b, 20)
    assert b.swap.sum() == 2 and {"style", "style_swapped", "skate", "ground"} <= set(parts)
    assert all(torch.isfinite(v) for v in parts.values())
    assert parts["style_swapped"] > 0


@pytest.mark.parametrize("args, message", [
    (["--style-swap", "1.5"], "--style-swap is a share, between 0 and 1"),
    (["--decay-start", "2"], "--decay-start is a share, between 0 and 1"),
    (["--move-fraction", "-0.1"], "--move-fraction must be non-negative"),
    (["--pace-switch", "-0.5"], "--pace-switch must be non-negative"),
    (["--ground-weight", "-1"], "--ground-weight must be non-negative"),
    (["--move-range", "2", "-1"], "--move-range needs LO < HI"),
    (["--warp-top", "1.5"], "--warp-top is a share"),
    (["--init", "MANIFOLD"], "not a sampler"),
    (["--init", "missing-run"], "no such model folder"),
])
def test_bad_controls_and_init_are_one_line_errors(phased_cache, tmp_path, capsys, args, message):
    args = [str(MANIFOLD) if a == "MANIFOLD" else str(tmp_path / a) if a == "missing-run" else a for a in args]
    code = _train(phased_cache, tmp_path / "run", "--max-steps", "1", *args)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[-1].startswith("rsmt: error:") and message in err[-1], err


def test_init_starts_from_the_source_weights_and_counts_its_windows(phased_cache, tmp_path, capsys):
    first, second = tmp_path / "first", tmp_path / "second"
    assert _train(phased_cache, first, "--max-steps", "3", "--checkpoint-every", "3") == 0
    # --steps 1 --max-steps 0 is refused, so check the start through a 1-step run at a vanishing learning rate
    assert _train(phased_cache, second, "--max-steps", "1", "--checkpoint-every", "1", "--init", str(first),
                  "--lr", "1e-12") == 0
    _, a, _ = ckpt.load_model_files(first)
    config, b, _ = ckpt.load_model_files(second)
    assert all(torch.allclose(a[k], b[k], atol=1e-6) for k in a)
    assert config["init"]["windows"] == 3 * 4 and config["init"]["run"] == str(first)
    # resuming the warm-started run needs no --init again and keeps the record
    assert _train(phased_cache, second, "--max-steps", "2", "--checkpoint-every", "1", "--lr", "1e-12",
                  "--resume") == 0
    assert json.loads((second / "config.json").read_text())["init"] == config["init"]


def test_a_continued_manifold_counts_its_windows_and_its_samplers_can_follow(phased_cache, tmp_path):
    """`rsmt train manifold --init` starts from the manifold's weights and counts its windows; a sampler trained on
    the first manifold may --init a sampler on the continued one, not on a manifold of another chain."""
    manifold = tmp_path / "manifold"
    args = ["train", "manifold", "--data", str(phased_cache), "--batch-size", "4", "--device", "cpu",
            "--checkpoint-every", "1"]
    assert main([*args, "--out", str(manifold), "--max-steps", "1", "--init", str(MANIFOLD), "--lr", "1e-12"]) == 0
    _, a, _ = ckpt.load_model_files(MANIFOLD)
    config, b, _ = ckpt.load_model_files(manifold)
    assert all(torch.allclose(a[k].float(), b[k], atol=1e-6) for k in a)
    summary = json.loads((MANIFOLD / "summary.json").read_text())
    assert config["init"]["windows"] == summary["training_windows"]  # the bundled manifold's chain
    assert config["init"]["source_digest"] == summary["source_weights_sha256"]  # its weights before float16
    assert main([*args, "--out", str(manifold), "--max-steps", "2", "--lr", "1e-12", "--resume"]) == 0
    assert json.loads((manifold / "config.json").read_text())["init"] == config["init"]
    first = tmp_path / "first"
    assert _train(phased_cache, first, "--max-steps", "1", "--checkpoint-every", "1") == 0
    follow = ["train", "sampler", "--data", str(phased_cache), "--batch-size", "4", "--style-clips", "2",
              "--device", "cpu", "--max-steps", "1", "--init", str(first)]
    assert main([*follow, "--manifold", str(manifold), "--out", str(tmp_path / "second")]) == 0
    other = tmp_path / "other"  # a manifold trained from scratch: not of the first sampler's chain
    assert main([*args, "--out", str(other), "--max-steps", "1"]) == 0
    with pytest.raises(ckpt.CheckpointError, match="another manifold"):
        from rsmt.training.sampler import train_sampler
        train_sampler(str(phased_cache), str(other), str(tmp_path / "third"), device="cpu", init=str(first),
                      overrides={"batch_size": 4, "style_clips": 2}, max_steps=1)


def _dropout_sampler(phased_cache):
    from rsmt.training.sampler import build_sampler, load_manifold

    cache = load_cache(phased_cache)
    manifold, _ = load_manifold(MANIFOLD, cache)
    torch.manual_seed(0)
    model = build_sampler(cache, manifold, "small", True, style_dropout=0.2).eval()
    with torch.no_grad():
        model.null_style.normal_()
    data = SamplerData(cache, "train", SamplerTrainConfig())
    return model, data.train_batch(1, 4, 0, 0)


def test_style_strength_extrapolates_from_the_null_style(phased_cache):
    model, b = _dropout_sampler(phased_cache)
    target = (b.pos[:, 20], b.vel[:, 20], b.rot6d[:, 20])
    with torch.no_grad():
        plain = model.prepare(b.style_clip, *target)
        one = model.prepare(b.style_clip, *target, style_strength=1.0)
        zero = model.prepare(b.style_clip, *target, style_strength=0.0)
        two = model.prepare(b.style_clip, *target, style_strength=torch.tensor([2.0, 2.0, 2.0, 2.0]))
        null = model.state_style.prepare(model.null_style.expand(4, plain.state_style.keys.shape[1], -1))
    assert torch.equal(plain.state_style.gamma, one.state_style.gamma)  # 1: exactly as trained
    assert torch.allclose(zero.state_style.gamma, null.gamma, atol=1e-6)  # 0: the null style's conditioning
    assert torch.allclose(zero.state_style.values, null.values, atol=1e-6)
    want = 2 * plain.decoder_style.beta - zero.decoder_style.beta  # 2: as far again from the null style
    assert torch.allclose(two.decoder_style.beta, want, atol=1e-5)
    assert torch.equal(two.state_style.keys, plain.state_style.keys)


def test_style_dropout_replaces_clips_by_the_null_style_in_training_only(phased_cache):
    model, b = _dropout_sampler(phased_cache)
    model.cfg.style_dropout = 1.0
    target = (b.pos[:, 20], b.vel[:, 20], b.rot6d[:, 20])
    with torch.no_grad():
        model.train()
        dropped = model.prepare(b.style_clip, *target)
        model.eval()
        kept = model.prepare(b.style_clip, *target)
        zero = model.prepare(b.style_clip, *target, style_strength=0.0)
    assert torch.allclose(dropped.state_style.gamma, zero.state_style.gamma, atol=1e-6)
    assert not torch.allclose(kept.state_style.gamma, zero.state_style.gamma, atol=1e-3)


def test_a_sampler_without_null_style_refuses_another_strength(capsys):
    from rsmt.errors import DataError
    from rsmt.inference.transition import Transition, check_style_strength

    e = Transition(PLAIN_SAMPLER)  # trained before style dropout existed
    assert check_style_strength(1.0, e.model, 1) is None
    with pytest.raises(DataError, match="trained without style dropout"):
        check_style_strength(2.0, e.model, 1)
    with pytest.raises(DataError, match="finite number >= 0"):
        check_style_strength(float("nan"), e.model, 1)


def test_a_time_warp_replays_the_captured_frames_faster_and_leaves_speed_1_exact(phased_cache):
    from rsmt.training.controls import time_warp

    data = SamplerData(load_cache(phased_cache), "train", SamplerTrainConfig())
    b = data.train_batch(4, 3, 0, 0)
    w = time_warp(b, torch.tensor([1.0, 2.0, 0.5]))
    for k in ("pos", "vel", "rot6d", "positions", "phase", "contacts", "frequency"):
        assert torch.equal(getattr(w, k)[0], getattr(b, k)[0]), k  # speed 1: the batch as it was
        assert torch.equal(getattr(w, k)[:, :CONTEXT], getattr(b, k)[:, :CONTEXT]), k  # the context as captured
    j = torch.arange(5)
    assert torch.allclose(w.positions[1, CONTEXT + j], b.positions[1, CONTEXT + 1 + 2 * j], atol=1e-4)  # 2x
    half = 0.5 * (b.positions[2, CONTEXT - 1] + b.positions[2, CONTEXT])
    assert torch.allclose(w.positions[2, CONTEXT], half, atol=1e-4)  # 0.5x: halfway to the next captured frame
    assert torch.allclose(w.vel[1, CONTEXT:], w.pos[1, CONTEXT:] - w.pos[1, CONTEXT - 1:-1], atol=1e-4)
    assert torch.allclose(w.frequency[1, CONTEXT:], 2 * b.frequency[1, CONTEXT:], atol=1e-5)
    r = w.rot6d[1].reshape(-1, 6)
    assert torch.allclose(r[:, :3].norm(dim=-1), torch.ones(len(r)), atol=1e-4)  # still rotations


def test_warp_top_puts_the_whole_crop_into_the_generated_frames(phased_cache):
    """--warp-top 1: every sped-up row's target frame is the crop's last captured frame (at L = 20, speed 2)."""
    from rsmt.training.manifold import skeleton_ops
    from rsmt.training.sampler import SamplerObjective

    cache = load_cache(phased_cache)
    t = SamplerTrainConfig(warp_fraction=1.0, warp_top=1.0)
    data = SamplerData(cache, "train", t)
    b = data.train_batch(2, 32, 0, 0)
    objective = SamplerObjective(skeleton_ops(cache), cache.spec, t, 1.0 / cache.fps)
    torch.manual_seed(0)
    w, *_ = objective.augment(b, 20)
    gap = lambda frame: (w.positions[:, CONTEXT + 19] - b.positions[:, frame]).abs().flatten(1).amax(1)  # noqa: E731
    top = gap(-1) < 1e-3  # the crop's last captured frame: 40 frames in 20
    assert 14 <= int(top.sum()) <= 30  # the sped-up rows (70% of the warped ones) ...
    assert torch.all(gap(CONTEXT + 19)[~top] > 1e-3)  # ... and the others slowed down (not left at speed 1)


def test_an_eased_warp_keeps_the_target_and_its_captured_velocity(phased_cache):
    """An eased time warp reaches the same captured frame at the target as a constant one, but leaves the context and
    arrives at the captured speed (frequencies scaled frame by frame), faster between; speed 1 changes nothing."""
    from rsmt.training.controls import time_warp

    b = SamplerData(load_cache(phased_cache), "train", SamplerTrainConfig()).train_batch(2, 8, 0, 0)
    L, two = 20, torch.full((8,), 2.0)
    const, eased = time_warp(b, two), time_warp(b, two, L)
    assert torch.equal(eased.positions[:, CONTEXT + L - 1], const.positions[:, CONTEXT + L - 1])
    step = lambda x: (x.pos[:, 1:, 0] - x.pos[:, :-1, 0]).norm(dim=-1).mean(0)  # noqa: E731  root speed per frame
    captured, s = step(b), step(eased)
    for k in (CONTEXT - 1, CONTEXT + L - 2):  # into the first generated frame, into the target
        assert s[k] == pytest.approx(float(captured[k]), rel=0.25)
    assert s[CONTEXT - 1:CONTEXT + L - 1].mean() == pytest.approx(2 * float(captured[CONTEXT - 1:CONTEXT + L - 1].mean()),
                                                                  rel=0.1)
    assert s[CONTEXT + L // 2] > 2 * captured[CONTEXT + L // 2]
    ratio = eased.frequency[:, CONTEXT:CONTEXT + L].mean((0, 2)) / b.frequency[:, CONTEXT:CONTEXT + L].mean((0, 2))
    assert ratio[0] < 1.2 and ratio[-1] < 1.2 and ratio[L // 2] > 2.2
    same = time_warp(b, torch.ones(8), L)
    assert torch.equal(same.pos, b.pos) and torch.equal(same.frequency, b.frequency)


def test_short_fraction_puts_that_share_of_the_updates_at_the_shortest_length(phased_cache):
    """--short-fraction: that share of the updates at min_length (where the top speed-up is 2); 0 leaves every
    update's length as it was."""
    from rsmt.training.manifold import skeleton_ops
    from rsmt.training.sampler import SamplerObjective

    cache = load_cache(phased_cache)
    ops = skeleton_ops(cache)

    def lengths(**kw):
        objective = SamplerObjective(ops, cache.spec, SamplerTrainConfig(steps=100, **kw), 1.0 / cache.fps)
        return np.array([objective.length_at(s) for s in range(40, 2040)])

    plain, short = lengths(), lengths(short_fraction=0.5)
    rng = lambda s: np.random.default_rng([0, s, 11])  # noqa: E731  the schedule's own draws, ramp done
    assert np.array_equal(plain, [int(rng(s).integers(20, 41)) for s in range(40, 2040)])
    assert 0.45 < (short == 20).mean() < 0.6 and (plain == 20).mean() < 0.1
    assert short.max() == 40 and set(np.unique(short)) <= set(range(20, 41))


def test_a_style_switch_cross_fades_into_a_placed_window_of_the_clip_style(phased_cache):
    data = SamplerData(load_cache(phased_cache), "train", SamplerTrainConfig())
    plain = data.train_batch(7, 8, 0, 0, style_clips=4, style_swap=0.5)
    b = data.train_batch(7, 8, 0, 0, style_clips=4, style_swap=0.5, style_switch=1.0)
    switched = plain.swap & ~b.swap
    assert switched.sum() == 4 and not b.swap.any()  # every swapped row switched, none left without a truth
    assert torch.equal(b.pos[:, :CONTEXT], plain.pos[:, :CONTEXT])
    assert torch.equal(b.rot6d[:, :CONTEXT], plain.rot6d[:, :CONTEXT])
    assert torch.equal(b.pos[~switched], plain.pos[~switched])
    assert not torch.allclose(b.pos[switched, -1], plain.pos[switched, -1])  # the target is the other style's
    step = (b.pos[switched, 1:, 0] - b.pos[switched, :-1, 0])[..., [0, 2]].norm(dim=-1)
    assert step.max() < 15.0, step.max()  # placed where the context ends: no jump of the root
    r = b.rot6d[switched].reshape(-1, 6)
    assert torch.allclose(r[:, :3].norm(dim=-1), torch.ones(len(r)), atol=1e-4)
    assert torch.allclose(b.vel[switched, CONTEXT:], b.pos[switched, CONTEXT:] - b.pos[switched, CONTEXT - 1:-1],
                          atol=1e-3)


def test_a_pace_switch_cross_fades_into_a_faster_window_of_the_same_style(phased_cache):
    """--pace-switch: a row whose style has a window walking 1.8-2.6x its context's ground speed gets that window,
    cross-faded in after the context, as its truth; a row without one stays as it was. The committed unseen-split
    normal clips have no window twice as fast as another, so first nothing switches; then one window's pace is
    declared twice the others' and the rows switch into it."""
    from rsmt.training.controls import window_paces

    data = SamplerData(load_cache(phased_cache), "unseen", SamplerTrainConfig())
    plain = data.train_batch(0, 16, 0, 0)
    b = data.train_batch(0, 16, 0, 0, pace_switch=1.0)
    ground = lambda x: (x[:, 1:, 0, ::2] - x[:, :-1, 0, ::2]).norm(dim=-1).mean(1)  # noqa: E731  root speed
    assert np.allclose(data.paces, window_paces(data)) and len(data.paces) == len(data.window_start)
    for w in range(len(data.paces)):  # each window's pace is its captured root's mean ground speed
        g, lo, hi = data.window_start[w], data.crop_lo[w], data.crop_hi[w] + data.crop
        root = torch.as_tensor(data.cache.arrays["positions"][g + lo:g + hi][None])
        assert data.paces[w] == pytest.approx(float(ground(root)[0]), rel=1e-5)
    assert torch.equal(b.positions, plain.positions)  # no window here is twice as fast as a context
    context = float(ground(plain.positions[:, :CONTEXT]).mean())
    data.paces = np.full(len(data.paces), context)
    data.paces[0] = 2 * context
    b = data.train_batch(0, 16, 0, 0, pace_switch=1.0)
    switched = (b.positions - plain.positions).flatten(1).abs().amax(1) > 1e-4
    assert switched.sum() >= 8 and torch.equal(b.positions[:, :CONTEXT], plain.positions[:, :CONTEXT])
    assert torch.allclose(b.positions[~switched], plain.positions[~switched], atol=1e-4)  # (a row of window 0 may
    # switch into its own frames: placed where it already is)


def test_unseen_takes_train_on_every_other_unseen_take_at_their_share_of_the_batches(phased_cache, tmp_path, capsys):
    """``--unseen-takes SHARE``: every other take of the unseen split's style joins the training windows and style
    clips, its batches drawn SHARE of the updates; the config records the takes as ``fitted_takes``."""
    cache = load_cache(phased_cache)
    takes = cache.unseen_takes()
    unseen = {c["name"] for c in cache.clips if c["split"] == "unseen"}
    style = {cache.clips[i]["style"] for i in takes}
    assert len(style) == 1 and 0 < len(cache.take_names(takes)) < len(unseen)
    (style,) = style
    plain = SamplerData(cache, "train", SamplerTrainConfig())
    assert style not in plain.style_names
    data = SamplerData(cache, "train", SamplerTrainConfig(unseen_takes=0.5), extra=takes)
    odds = dict(zip(data.style_names, data.style_odds))
    assert odds[style] == pytest.approx(0.5) and sum(odds.values()) == pytest.approx(1.0)
    assert {k: v / (1 - odds[style]) for k, v in odds.items() if k != style} == \
        pytest.approx(dict(zip(plain.style_names, plain.style_odds)))  # the others keep their proportions
    assert len(data.style_starts[style]) > 0
    drawn = [data.train_batch(s, 2, 0, 0).style[0] for s in range(60)]
    assert 0.3 < drawn.count(style) / len(drawn) < 0.7
    assert _train(phased_cache, tmp_path / "run", "--max-steps", "1", "--checkpoint-every", "1",
                  "--unseen-takes", "0.5") == 0
    config = json.loads((tmp_path / "run" / "config.json").read_text())
    assert config["train"]["unseen_takes"] == 0.5 and config["fitted_takes"] == cache.take_names(takes)
    capsys.readouterr()


def test_unseen_takes_without_an_unseen_split_or_out_of_range_are_one_line_errors(phased_cache, tmp_path, capsys):
    import shutil

    code = _train(phased_cache, tmp_path / "a", "--max-steps", "1", "--unseen-takes", "1.5")
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and "--unseen-takes is a share" in err[-1], err
    data = tmp_path / "cache"
    shutil.copytree(phased_cache, data)
    meta = json.loads((data / "meta.json").read_text())
    meta["clips"] = [dict(c, split="test") if c["split"] == "unseen" else c for c in meta["clips"]]
    (data / "meta.json").write_text(json.dumps(meta))
    code = _train(data, tmp_path / "b", "--max-steps", "1", "--unseen-takes", "0.5")
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[-1].startswith("rsmt: error:") and "no unseen-split takes" in err[-1], err
    assert not (tmp_path / "b" / "model.safetensors").exists()


def test_a_classifier_that_knows_the_unseen_takes_drives_a_taught_samplers_style_term(phased_cache, tmp_path,
                                                                                        capsys):
    """``rsmt train classifier --unseen-takes``: the unseen split's style becomes a class, fitted on the takes that
    ``rsmt train sampler --unseen-takes`` teaches (recorded as ``fitted_takes``); its layers give the style term of
    such a sampler (``--style-model``), which the bundled six-style classifier cannot tell that style by."""
    from rsmt.training.classifier import fitting_clips, train_styles

    cache = load_cache(phased_cache)
    out = tmp_path / "classifier"
    assert main(["train", "classifier", "--data", str(phased_cache), "--out", str(out), "--steps", "2",
                 "--device", "cpu", "--unseen-takes"]) == 0
    capsys.readouterr()
    config = json.loads((out / "config.json").read_text())
    styles, clips = fitting_clips(cache, train_styles(cache))
    assert config["styles"] == styles and len(styles) == len(train_styles(cache)) + 1 and config["not_classes"] == []
    assert config["fitted_takes"] == cache.take_names(cache.unseen_takes())
    model = load_style_model(str(out), cache.meta["skeleton"]["names"], "cpu")
    assert model.head.out_features == len(styles) and all(not p.requires_grad for p in model.parameters())
    assert _train(phased_cache, tmp_path / "sampler", "--max-steps", "1", "--checkpoint-every", "1",
                  "--unseen-takes", "0.5", "--style-weight", "0.35", "--style-model", str(out)) == 0
    sampler = json.loads((tmp_path / "sampler" / "config.json").read_text())
    assert sampler["train"]["style_model"] == str(out) and sampler["fitted_takes"] == config["fitted_takes"]
    capsys.readouterr()
    plain = tmp_path / "plain"  # without the option: the classes and config as before
    assert main(["train", "classifier", "--data", str(phased_cache), "--out", str(plain), "--steps", "1",
                 "--device", "cpu"]) == 0
    capsys.readouterr()
    config = json.loads((plain / "config.json").read_text())
    assert config["styles"] == train_styles(cache) and "fitted_takes" not in config
