"""The benchmark harness: baselines, the model method, JSON layout and report, on committed clips."""

import json

import numpy as np
import pytest

from rsmt.data.cache import load_cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.evaluation import metrics as M
from rsmt.evaluation.baselines import ModelMethod, interpolation, zero_velocity
from rsmt.evaluation.benchmark import run_benchmark
from rsmt.evaluation.judge import SECOND_JUDGE
from rsmt.evaluation.report import attention_figure, plot, report
from rsmt.evaluation.scoring import Scorer, evaluate
from rsmt.evaluation.windows import build_windows, moved_target, replayed, select_windows, swap_styles, trained_takes
from rsmt.motion import quat
from rsmt.motion.turn import turned


@pytest.fixture(scope="module")
def windows(phased_cache, engine):
    return build_windows(load_cache(phased_cache), engine, all_clips=True)


def test_windows_are_in_their_window_frame(windows, phased_cache):
    spec = load_cache(phased_cache).spec
    f = spec.facing(windows.positions[:, CONTEXT - 1])
    assert np.allclose(f, [0, 0, 1], atol=1e-6)
    assert np.allclose(windows.positions[:, CONTEXT - 1, 0, [0, 2]], 0, atol=1e-6)
    assert windows.style_clip.shape[1:] == (120, 12 * spec.skeleton.num_joints)


def test_captured_feet_held_up_skate_less_but_not_on_the_matched_floor(windows, phased_cache):
    """The floor-matched skate is the guard inside the measure: the captured frames lifted 1 cm slide the same but
    skate far less on the contact heights, while on each window's own floor they skate as before."""
    sc = Scorer(windows, load_cache(phased_cache).spec)
    gt = windows.positions[:, CONTEXT - 1:CONTEXT + 40]
    up = gt + np.array([0.0, 1.0, 0.0])
    assert sc.skate(up) < 0.8 * sc.skate(gt)
    assert sc.lowest_foot(up) == pytest.approx(sc.lowest_foot(gt) + 1.0)
    assert M.matched_skate(up, sc.feet, sc.floor) == pytest.approx(M.matched_skate(gt, sc.feet, sc.floor))


def test_baselines(windows, phased_cache):
    sk = load_cache(phased_cache).skeleton
    p, q = interpolation(windows, 20, sk)
    gt = windows.positions[:, CONTEXT + 19]
    assert np.abs(p[:, -1] - gt).max() < 1e-3  # interpolation lands exactly on the target
    assert quat.angle_between(q[:, -1], windows.rotations[:, CONTEXT + 19]).max() < 1e-4
    z, _ = zero_velocity(windows, 10, sk)
    assert np.allclose(z, windows.positions[:, CONTEXT - 1:CONTEXT]) and z.shape[1] == 10


def test_evaluate_layout_and_report(windows, phased_cache, engine, tmp_path):
    cache = load_cache(phased_cache)
    methods = {"rsmt": ModelMethod(engine), "interpolation": interpolation, "zero_velocity": zero_velocity}
    res = evaluate(methods, windows, cache.skeleton, cache.spec, lengths=(10, 20), seeds=2, progress=False)
    assert set(res["methods"]) == {"rsmt", "interpolation", "zero_velocity"}
    for name in res["methods"]:
        for L in ("10", "20"):
            assert {"l2p", "l2q", "npss", "foot_skate", "diversity"} <= set(res["methods"][name][L])
    assert res["methods"]["interpolation"]["20"]["last_l2p"] < 1e-3
    gt10 = windows.positions[:, CONTEXT:CONTEXT + 10]
    assert res["ground_truth"]["10"]["lowest_foot"] == pytest.approx(Scorer(windows, cache.spec).lowest_foot(gt10),
                                                                     abs=1e-5)
    assert abs(res["ground_truth"]["10"]["lowest_foot"]) < 1.0  # captured feet come down to their contact height
    assert res["methods"]["zero_velocity"]["10"]["lowest_foot"] == pytest.approx(  # the last context pose, held
        Scorer(windows, cache.spec).lowest_foot(windows.positions[:, CONTEXT - 1:CONTEXT]), abs=1e-5)
    assert res["methods"]["rsmt"]["10"]["diversity"] > 0  # target noise changes the samples
    assert res["methods"]["zero_velocity"]["10"]["diversity"] == 0
    assert set(res["ground_truth"]) == {"10", "20"} and res["windows"] == len(windows.positions)
    json.dumps(res)
    md = report(res, "test")
    assert "| L2P | interpolation |" in md and "ground truth" in md and "| Lowest foot (cm above its contact" in md
    plot(res, tmp_path / "bench.png")
    assert (tmp_path / "bench.png").stat().st_size > 1000


class ConstantClassifier:
    """Calls every motion its first style: accuracy = the share of windows of that style, agreement = 1."""

    def __init__(self, styles):
        self.styles = styles

    def predict(self, positions, rotations):
        return np.zeros(len(positions), dtype=int)


def test_a_turned_target_is_turned_about_the_last_context_root(windows):
    """moved_target(turn=θ): the target's offset from the last context root (the window's origin) turned by θ on the
    ground, its height and the pose's shape kept; its rotations turn with it (turned)."""
    from rsmt.motion import quat

    L = 10
    a, b = moved_target(windows, L), moved_target(windows, L, turn=90.0)
    ra, rb = a[:, 1, 0] * [1, 0, 1], b[:, 1, 0] * [1, 0, 1]  # target roots on the ground
    np.testing.assert_allclose(np.linalg.norm(ra, axis=-1), np.linalg.norm(rb, axis=-1), atol=1e-6)
    np.testing.assert_allclose((ra * rb).sum(-1), 0, atol=1e-6)  # a quarter turn
    np.testing.assert_allclose(a[..., 1], b[..., 1], atol=1e-9)  # heights kept
    np.testing.assert_allclose(np.linalg.norm(a - a[:, :, :1], axis=-1), np.linalg.norm(b - b[:, :, :1], axis=-1),
                               atol=1e-6)
    np.testing.assert_allclose(moved_target(windows, L, turn=360.0), a, atol=1e-6)
    assert turned(a, 0.0) is a
    tgt = CONTEXT - 1 + L
    q = turned(windows.rotations[:, tgt], 90.0)
    v = np.broadcast_to(np.array([0.3, -0.5, 0.8]), q.shape[:-1] + (3,))  # each joint's frame turned as positions are
    np.testing.assert_allclose(quat.mul_vec(q, v), turned(quat.mul_vec(windows.rotations[:, tgt], v), 90.0),
                               atol=1e-6)

def test_style_scores_conditions_and_seed_spread(windows, phased_cache, engine, tmp_path):
    cache = load_cache(phased_cache)
    styles = sorted(set(windows.style))
    methods = {"rsmt": ModelMethod(engine), "interpolation": interpolation}
    conditions = {"dt=2, d=1": (2.0, 1.0), "dt=1, d=-1": (1.0, -1.0), "turn=90": (1.0, 1.0, 90.0)}
    from rsmt.assets import bundled
    from rsmt.evaluation.judge import load_style_judge

    judges = {"judge": load_style_judge(), "second_judge": load_style_judge(bundled(SECOND_JUDGE))}
    res = evaluate(methods, windows, cache.skeleton, cache.spec, lengths=(10,), seeds=2, progress=False,
                     classifier=ConstantClassifier(styles + ["not-in-data"]), conditions=conditions, **judges)
    share = np.mean([s == styles[0] for s in windows.style])
    for name in methods:
        assert res["methods"][name]["10"]["style_accuracy"] == pytest.approx(share, abs=1e-6)
        assert res["methods"][name]["10"]["style_agreement"] == 1.0
    assert res["ground_truth"]["10"]["style_accuracy"] == pytest.approx(share, abs=1e-6)
    # Table 3 for the model only; dt scales the generated frames
    assert set(res["conditions"]) == {"rsmt"}
    assert res["conditions"]["rsmt"]["dt=2, d=1"]["frames"] == 20
    assert res["conditions"]["rsmt"]["dt=1, d=-1"]["frames"] == 10
    assert all({"lowest_foot", "foot_skate_matched"} <= set(r) for r in res["conditions"]["rsmt"].values())
    # a turned target is asked for (positions and rotations turned) and scored turned
    asked, start = [], engine.start
    engine.start = lambda *a, **k: (asked.append(a[3:5]), start(*a, **k))[1]
    try:
        p, _ = ModelMethod(engine)(windows, 10, cache.skeleton, turn=90.0)
    finally:
        del engine.start
    tgt = CONTEXT + 9
    np.testing.assert_allclose(np.concatenate([a[0] for a in asked]), moved_target(windows, 10, turn=90.0))
    np.testing.assert_allclose(np.concatenate([a[1] for a in asked]),
                               turned(windows.rotations[:, tgt - 1:tgt + 1], 90.0))
    sc = Scorer(windows, cache.spec)
    want = sc.last_l2p(p, moved_target(windows, 10, turn=90.0)[:, 1:])
    assert res["conditions"]["rsmt"]["turn=90"]["last_l2p"] == pytest.approx(want, rel=1e-5)
    for c in conditions:  # each condition's transitions judged by both judges: its own style, or static
        row = res["conditions"]["rsmt"][c]
        assert all(0 <= row[f"{p}judge_{k}"] <= 1 for p in ("", "second_") for k in ("accuracy", "static"))
    # the reference where one exists: the captured frames replayed at the condition's pace (d = 1 only)
    ref = res["conditions_captured"]
    assert set(ref) == {"dt=2, d=1"} and ref["dt=2, d=1"]["frames"] == 20  # no reference for a turned target
    assert ref["dt=2, d=1"]["foot_skate"] > 0
    assert ref["dt=2, d=1"]["judge_static"] < 0.5  # real motion at half its pace still moves
    spread = res["seed_spread"]["rsmt"]["10"]
    assert spread["l2p"]["std"] > 0 and spread["l2p"]["mean"] > 0  # samples with target noise differ
    st = res["style_transfer"]  # the constant classifier: asked-for = share of windows asked for styles[0]
    _, asked = swap_styles(windows)
    assert st["rsmt"]["asked_style"] == pytest.approx(np.mean([a == styles[0] for a in asked]), abs=1e-6)
    md = report(res, "test")
    assert "Style accuracy" in md and "Table 3" in md and "±" in md and "Style transfer" in md
    assert "| Judged its own style (second judge) | rsmt |" in md and "| Judged static (judge) | rsmt |" in md
    assert "| Judged static (judge) | captured, replayed at that pace | " in md and "| Last-frame L2P | captured" not in md


def test_moved_target_is_where_the_model_is_sent(windows, phased_cache, engine):
    """d = -1 mirrors the target's root offset through the last context root: an interpolation-free check that the
    engine is handed that target (its last frame is measured against it)."""
    L = 10
    m = ModelMethod(engine)
    m(windows, L, None, distance=-1.0)
    tgt = CONTEXT - 1 + L
    sent = engine.prep.target_pos[:, 0].cpu().numpy()  # root of the target, window frame
    expect = windows.root[-len(sent):, tgt] * [-1, 1, -1]
    assert np.allclose(sent[:, [0, 2]], expect[:, [0, 2]], atol=1e-3)


def test_swapped_styles_come_from_another_style(windows):
    swapped, asked = swap_styles(windows)
    assert all(a != s for a, s in zip(asked, windows.style))
    for i, a in enumerate(asked):  # each style clip is one of a window of the asked-for style
        donors = [j for j, s in enumerate(windows.style) if s == a]
        assert any(np.array_equal(swapped.style_clip[i], windows.style_clip[j]) for j in donors)


def test_attention_figure(windows, engine, tmp_path):
    out = tmp_path / "att.png"
    attention_figure(engine, windows, windows.style[0], out, L=10)
    assert out.stat().st_size > 1000
    with pytest.raises(Exception, match="no benchmark window of style"):
        attention_figure(engine, windows, "no-such-style", out)


def _benchmark_script(name: str = "duration_profile"):
    """benchmarks/NAME.py as a module."""
    import importlib.util
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1] / "benchmarks"
    sys.path.insert(0, str(root))
    spec = importlib.util.spec_from_file_location(name, root / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_controls_study_reports_the_lowest_foot_and_earlier_rows_without_it():
    """benchmarks/controls.py: a row's lowest foot at L = 40 and dt = 0.5 (and the captured one's in the target row);
    a row of an earlier run, which has none, reads —."""
    c = _benchmark_script("controls")
    m = {"l2p": 2.0, "npss": 0.18, "foot_skate": 1.1, "last_l2p": 1.0, "lowest_foot": 0.7}
    cond = {"dt=1, d=2": {"last_l2p": 1.5}, "dt=1, d=-1": {"last_l2p": 1.8},
            "dt=0.5, d=1": {"foot_skate": 4.4, "lowest_foot": 1.3}}
    result = {"ground_truth": {"40": {"foot_skate": 1.1, "lowest_foot": 0.05}}, "methods": {"new": {"40": m}},
              "conditions": {"new": cond}}
    rows = c.rows(result)
    assert rows["new"]["lowest_foot"] == 0.7 and rows["new"]["dt05_lowest_foot"] == 1.3
    assert rows["new"]["dt05_skate_x_gt"] == pytest.approx(4.0)
    old = {k: v for k, v in rows["new"].items() if "lowest_foot" not in k}
    md = c.report({"old": old, "new": rows["new"]}, {"windows": 1, "data": "d", "checkpoints": {}, "wall_s": 1.0})
    assert "| 0.70 / 1.30 |" in md and "*captured: 0.05*" in md
    assert next(line for line in md.splitlines() if line.startswith("| old |")).endswith("| — |")
    m["foot_skate_matched"], cond["dt=0.5, d=1"]["foot_skate_matched"] = 1.32, 5.5  # the floor-matched skate
    result["ground_truth"]["40"]["foot_skate_matched"] = 1.1
    rows = c.rows(result)
    assert rows["new"]["skate_matched_x_gt"] == pytest.approx(1.2)
    assert rows["new"]["dt05_skate_matched_x_gt"] == pytest.approx(5.0)
    md = c.report({"old": old, "new": rows["new"]}, {"windows": 1, "data": "d", "checkpoints": {}, "wall_s": 1.0})
    new = next(line for line in md.splitlines() if line.startswith("| new |"))
    assert "| 1.00 (1.20) |" in new and "| 4.00 (5.00) |" in new
    assert "(" not in next(line for line in md.splitlines() if line.startswith("| old |"))


def test_captured_paces_bin_every_stretch_and_score_them_as_the_benchmark(windows, phased_cache):
    """benchmarks/duration_profile.py's captured_paces: every 20-frame stretch of the original takes is in one pace
    bin, the skate of each is the benchmark's, and the ratio at twice the pace is over the windows' own skate."""
    dp = _benchmark_script()
    cache = load_cache(phased_cache)
    sc = Scorer(windows, cache.spec)
    out = dp.captured_paces(cache, windows, sc, step=5)
    assert out["stretches"] > 50 and sum(b["stretches"] for b in out["by_pace"].values()) <= out["stretches"]
    own = windows.positions[:, CONTEXT - 1:CONTEXT + 40]
    gt = sc.skate(own)
    assert out["ground_truth_skate"] == round(gt, 3) and 0 < out["held_out_pace"] < 20
    assert out["ground_truth_skate_matched"] == round(M.matched_skate(own, sc.feet, sc.floor), 3)
    v, h, w = M.skate_terms(own, sc.feet, sc.floor)  # the bins' terms
    assert (v * w).sum() / (w > 0).sum() == pytest.approx(gt, rel=1e-5) and (h <= 0).any() and (w[h <= 0] == 1).all()
    assert all(0 <= b["planted_skate"] <= b["skate"] for b in out["by_pace"].values())
    t = out["twice_the_pace"]
    if t["windows"]:
        assert t["x_ground_truth"] == pytest.approx(t["skate"] / gt, abs=0.01)
        assert 0 <= t["planted_skate"] <= t["skate"]
        assert t["matched_x_ground_truth"] == pytest.approx(t["skate_matched"] / out["ground_truth_skate_matched"],
                                                            abs=0.01)
    held = np.zeros((1, 21, *cache.arrays["positions"].shape[1:]))  # a held pose: no pace
    assert dp.pace(held) == 0


def test_the_halved_duration_split_by_window_pace_covers_every_window_once(windows, phased_cache):
    """benchmarks/duration_profile.py's by_window_pace: walks and runs (by the captured root's pace) partition the
    windows, each part's skates are the benchmark's over its windows, and the captured frames score 1x themselves."""
    dp = _benchmark_script()
    sc = Scorer(windows, load_cache(phased_cache).spec)
    own = windows.positions[:, CONTEXT - 1:CONTEXT + 40]
    fast = windows.positions[:, CONTEXT - 1:CONTEXT + 40:2]
    out = dp.by_window_pace({"own": own, "fast": fast}, windows, sc)
    assert sum(r["windows"] for r in out.values()) == len(own)
    runs = dp.pace(own) >= dp.RUN_PACE
    for part, r in out.items():
        m = runs if part.endswith("and over") else ~runs
        assert r["windows"] == m.sum() and r["captured"]["skate"] == round(sc.skate(own[m]), 3)
        own_x, fast_x = r["at_dt_0.5"]["own"], r["at_dt_0.5"]["fast"]
        assert own_x["x_captured"] == 1 and own_x["matched_x_captured"] == 1
        assert fast_x["skate"] == round(sc.skate(fast[m]), 3)
        assert fast_x["skate_matched"] == round(M.matched_skate(fast[m], sc.feet, sc.floor), 3)


def test_a_replay_in_half_the_frames_is_every_other_frame_and_keeps_both_ends(windows):
    """benchmark.replayed: 41 frames replayed in 20 are frames 0, 2, …, 40 (rotations too); 37 frames in 20 start on
    the first frame, end on the last and step 1.8 frames between (linearly interpolated); in 80, every other frame
    is a captured one and the rotations stay unit quaternions."""
    p = windows.positions[:3, CONTEXT - 1:CONTEXT + 40]
    r = windows.rotations[:3, CONTEXT - 1:CONTEXT + 40]
    np.testing.assert_allclose(replayed(p, 20), p[:, ::2], atol=1e-9)
    p2, r2 = replayed(p, 20, r)
    np.testing.assert_allclose(p2, p[:, ::2], atol=1e-9) and np.testing.assert_allclose(r2, r[:, ::2], atol=1e-9)
    q = replayed(p[:, :37], 20)
    assert q.shape[1] == 21
    np.testing.assert_allclose(q[:, [0, -1]], p[:, [0, 36]], atol=1e-9)
    p8, r8 = replayed(p, 80, r)
    np.testing.assert_allclose(p8[:, ::2], p, atol=1e-9) and np.testing.assert_allclose(r8[:, ::2], r, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(r8, axis=-1), 1.0, atol=1e-6)
    np.testing.assert_allclose(q[:, 1], 0.2 * p[:, 1] + 0.8 * p[:, 2], atol=1e-6)


def test_the_takes_a_sampler_trained_on_are_left_out_of_windows_and_style_clips(windows, phased_cache, engine):
    """A sampler trained with ``--unseen-takes`` records ``fitted_takes``; the benchmark leaves those takes out, as
    windows and as style clips, so every score is on takes no model saw."""
    from types import SimpleNamespace

    from rsmt.data import features

    cache, a = load_cache(phased_cache), load_cache(phased_cache).arrays

    def stretches(name):  # the take's 120-frame style-clip stretches, as the benchmark cuts them
        c = next(i for i, x in enumerate(cache.clips) if x["name"] == name and x["augmentation"] == "none")
        fr = cache.clip_frames(c)
        return [features.style_features(a["positions"][fr.start + s:fr.start + s + 120].astype(np.float64),
                                        a["global_rotations"][fr.start + s:fr.start + s + 120].astype(np.float64),
                                        cache.spec).astype(np.float32)
                for s in range(0, cache.clips[c]["length"] - 120 + 1, 120)]

    def used(w, name):
        return any(np.array_equal(x, t) for x in w.style_clip for t in stretches(name))

    names = sorted({n.rsplit("@", 1)[0] for n in windows.names})
    gone = next(n for n in names if used(windows, n))  # a take that gives a style clip
    fake = [SimpleNamespace(config={"fitted_takes": [gone]}), SimpleNamespace(config={})]
    assert trained_takes(fake) == {gone} and trained_takes([engine]) == set()
    w = build_windows(cache, engine, all_clips=True, leave_out=trained_takes(fake))
    kept = [n for n in windows.names if n.rsplit("@", 1)[0] != gone]
    assert w.names == kept and 0 < len(kept) < len(windows.names)
    assert not used(w, gone)


def test_windows_take_picks_by_index_or_mask(windows):
    idx = np.array([2, 0])
    t = windows.take(idx)
    assert t.names == [windows.names[2], windows.names[0]] and np.array_equal(t.positions, windows.positions[idx])
    mask = np.zeros(len(windows.names), dtype=bool)
    mask[[0, 2]] = True
    assert windows.take(mask).names == [windows.names[0], windows.names[2]]
    assert windows.take(mask).split == [windows.split[0], windows.split[2]]


def test_rsmt_benchmark_leaves_out_and_reports_the_takes_a_sampler_trained_on(phased_cache, tmp_path):
    import torch

    from rsmt import checkpoint as ckpt
    from rsmt.training.manifold import build_model
    from rsmt.training.sampler import SamplerTrainConfig, build_sampler, run_config

    cache = load_cache(phased_cache)
    held = [c for c in cache.clips if c["split"] != "train" and c["augmentation"] == "none" and c["length"] >= 65]
    gone = min(held, key=lambda c: c["length"])["name"]  # the shortest: the others still give a style clip
    torch.manual_seed(0)
    sampler = build_sampler(cache, build_model(cache, "small", True).eval(), "small", True)
    config = run_config(cache, sampler, SamplerTrainConfig(), {"model": sampler.manifold.cfg.to_json(),
                                                               "digest": "test"}, "test")
    (tmp_path / "taught").mkdir()
    ckpt.save_model(tmp_path / "taught", sampler, {**config, "fitted_takes": [gone]})
    out = tmp_path / "bench.json"
    text = run_benchmark(str(phased_cache), {"rsmt": str(tmp_path / "taught")}, str(out), None, lengths=(10,),
                           seeds=1, classifier="none", conditions=False, judge="none")
    r = json.loads(out.read_text())
    every = select_windows(cache)
    assert r["left_out_takes"] == [gone] and r["windows"] == len(every) - sum(cache.clips[c]["name"] == gone
                                                                               for c, _ in every)
    assert "Left out, as windows and as style clips: 1 held-out take that a sampler trained on" in text
