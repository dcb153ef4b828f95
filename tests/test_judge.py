"""The style judge (docs/design.md §5): motion features that a held pose cannot fake, its trainer (the classifier's,
with a ``static`` class), the bundled judge's verdict on real and frozen motion, and the benchmark's style-control
study (transfer S2, switch S3, effect size) on the committed clips."""

from __future__ import annotations

import json

import numpy as np
import pytest

from rsmt.assets import bundled
from rsmt.cli import main
from rsmt.data.cache import load_cache
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.evaluation.baselines import interpolation, zero_velocity
from rsmt.evaluation.benchmark import run_benchmark
from rsmt.evaluation.judge import SECOND_JUDGE, load_style_judge
from rsmt.evaluation.report import _controls_report, _second_report
from rsmt.evaluation.style_controls import effect_size, judge_real, judge_scores, style_controls, unfitted_windows
from rsmt.evaluation.windows import build_windows, style_donors, switch_windows
from rsmt.models.judge import STATIC, motion_features
from rsmt.training.classifier import JudgeCrops, JudgeTrainConfig, fitting_clips, train_classifier

HAS_JUDGE = (bundled("style-judge") / "model.safetensors").exists()
HAS_SECOND = (bundled(SECOND_JUDGE) / "model.safetensors").exists()
needs_judge = pytest.mark.skipif(not HAS_JUDGE, reason="no bundled style judge")
needs_second = pytest.mark.skipif(not HAS_SECOND, reason="no bundled second judge")


def _crops(cache, L=40, step=20):
    p, q, styles = [], [], []
    for i in cache.clip_indices(augmented=False):
        s = cache.clip_frames(i)
        for a in range(s.start, s.stop - L + 1, step):
            p.append(cache.arrays["positions"][a:a + L]), q.append(cache.arrays["global_rotations"][a:a + L])
            styles.append(cache.clips[i]["style"])
    return np.stack(p).astype(np.float64), np.stack(q).astype(np.float64), styles


def test_motion_features_of_a_held_pose_are_zero_and_crops_match_their_clip(bandai_cache):
    cache = load_cache(bandai_cache)
    p, q, _ = _crops(cache, L=12)
    held = motion_features(np.repeat(p[:, :1], 12, 1), np.repeat(q[:, :1], 12, 1), cache.spec)
    assert held.shape == (len(p), 12, 12 * cache.spec.skeleton.num_joints + 1) and np.abs(held).max() < 1e-9
    moving = motion_features(p, q, cache.spec)
    assert np.abs(moving).mean() > 1e-2
    crops = JudgeCrops(cache, "train", sorted({c["style"] for c in cache.clips}), augmented=False)
    clip, off, L = 0, 7, 15  # a crop of the per-clip features, fixed up, is what the crop alone gives
    got = crops.gather(np.array([clip]), np.array([off]), L).features[0].numpy()
    f0 = cache.clip_frames(cache.clip_indices("train", False)[0]).start + off
    alone = motion_features(cache.arrays["positions"][f0:f0 + L], cache.arrays["global_rotations"][f0:f0 + L],
                            cache.spec)
    assert np.allclose(got, alone, atol=1e-4)
    t = JudgeTrainConfig(static_share=0.5, batch_size=16)
    b = crops.train_batch(0, t)
    static = b.labels == len(crops.classes)
    assert 0 < int(static.sum()) < 16 and all(b.style[i] == STATIC for i in np.flatnonzero(static.numpy()))
    assert b.features.shape[0] == 16 and np.isfinite(b.features.numpy()).all()


def test_train_judge_writes_a_loadable_judge_with_a_static_class(bandai_cache, tmp_path, capsys):
    out = tmp_path / "judge"
    res = train_classifier(str(bandai_cache), str(out), steps=4, seed=1, device="cpu", checkpoint_every=4,
                           judge=True, sessions=[["active", "elderly"], ["normal"]])
    assert res["step"] == 4
    config = json.loads((out / "config.json").read_text())
    assert config["kind"] == "style-judge" and config["static"] == STATIC
    j = load_style_judge(out)
    assert j.classes == j.styles + [STATIC] and j.session_of("elderly") == 0 and j.session_of("nope") == -1
    cache = load_cache(bandai_cache)
    p, q, _ = _crops(cache)
    assert j.logits(p[:3], q[:3]).shape == (3, len(j.styles) + 1)
    assert main(["train", "judge", "--data", str(bandai_cache), "--out", str(tmp_path / "cli"), "--steps", "2",
                 "--device", "cpu", "--sessions", "active,elderly", "normal"]) == 0
    assert json.loads((tmp_path / "cli" / "config.json").read_text())["sessions"] == [["active", "elderly"], ["normal"]]
    assert j.architecture == "conv"
    # the second judge's network: a GRU on the same inputs, classes and training
    assert main(["train", "judge", "--data", str(bandai_cache), "--out", str(tmp_path / "gru"), "--steps", "2",
                 "--device", "cpu", "--architecture", "recurrent"]) == 0
    g = load_style_judge(tmp_path / "gru")
    assert g.architecture == "recurrent" and g.classes == j.classes and hasattr(g.model, "gru")
    assert not hasattr(g.model, "convs") and not hasattr(j.model, "gru")
    for L in (10, 40):
        assert g.logits(p[:3, :L], q[:3, :L]).shape == (3, len(g.styles) + 1)
    capsys.readouterr()
    assert main(["train", "judge", "--data", str(bandai_cache), "--out", str(tmp_path / "bad"), "--steps", "1",
                 "--architecture", "transformer"]) == 2
    assert "--architecture: invalid choice" in capsys.readouterr().err


def test_a_judge_fitted_on_the_unseen_takes_knows_their_style_and_is_scored_on_the_others(bandai_cache, windows,
                                                                                           tmp_path, capsys):
    """``rsmt train judge --unseen-takes``: the unseen split's style is a class, fitted on every other one of its
    takes (recorded as ``fitted_takes``), and the benchmark scores the judge's real accuracy without those takes."""
    from rsmt.training.classifier import train_styles

    cache = load_cache(bandai_cache)
    assert main(["train", "judge", "--data", str(bandai_cache), "--out", str(tmp_path / "seven"), "--steps", "2",
                 "--device", "cpu", "--unseen-takes"]) == 0
    capsys.readouterr()
    j = load_style_judge(tmp_path / "seven")
    styles, clips = fitting_clips(cache, train_styles(cache))
    unseen = {c["name"] for c in cache.clips if c["split"] == "unseen"}
    assert j.styles == styles and len(styles) > len(train_styles(cache))
    assert j.fitted_takes == {cache.clips[i]["name"] for i in clips} & unseen and 0 < len(j.fitted_takes) < len(unseen)
    keep = unfitted_windows(j, windows)
    names = [n.rsplit("@", 1)[0] for n in windows.names]
    assert not keep.all() and all((n not in j.fitted_takes) == k for n, k in zip(names, keep))
    if HAS_JUDGE:  # the bundled judge was fitted on no unseen take
        assert unfitted_windows(load_style_judge(), windows).all()



def test_unseen_takes_without_an_unseen_split_is_a_one_line_error(bandai_cache, tmp_path, capsys):
    import shutil

    data = tmp_path / "cache"
    shutil.copytree(bandai_cache, data)
    meta = json.loads((data / "meta.json").read_text())
    meta["clips"] = [dict(c, split="test") if c["split"] == "unseen" else c for c in meta["clips"]]
    (data / "meta.json").write_text(json.dumps(meta))
    code = main(["train", "judge", "--data", str(data), "--out", str(tmp_path / "j"), "--steps", "1",
                 "--device", "cpu", "--unseen-takes"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[-1].startswith("rsmt: error:") and "no unseen-split takes" in err[-1], err
    assert not (tmp_path / "j" / "model.safetensors").exists()


@pytest.mark.parametrize("name", [pytest.param("style-judge", marks=needs_judge),
                                  pytest.param(SECOND_JUDGE, marks=needs_second)])
def test_bundled_judges_reject_a_frozen_pose(bandai_cache, name):
    """Real motion of the committed clips is judged its style by both bundled judges; the same crops with their
    first pose held still get little of the style's probability, and are judged static."""
    j = load_style_judge(bundled(name))
    cache = load_cache(bandai_cache)
    p, q, styles = _crops(cache)
    want = np.array([j.styles.index(s) for s in styles])
    real = j.probabilities(p, q)
    assert (real.argmax(-1) == want).mean() > 0.8
    frozen = j.probabilities(np.repeat(p[:, :1], 40, 1), np.repeat(q[:, :1], 40, 1))
    rows = np.arange(len(want))
    assert frozen[rows, want].mean() < 0.2 < real[rows, want].mean()
    assert (frozen.argmax(-1) == j.static).all()


@needs_judge
@needs_second
def test_rsmt_benchmark_reads_the_study_by_a_second_judge(tmp_path, capsys):
    """`rsmt benchmark` on the committed Bandai clips (a BVH folder: every clip; the baselines alone, no sampler)
    reads the style-control study by both bundled judges: the second one's real-window accuracy and its shares are
    reported beside the first's, the trivial methods static by both; ``--second-judge none`` leaves it out, and a
    folder that is not a judge is a one-line error."""
    from conftest import DATA

    data = str(DATA / "bandai")
    out, md = tmp_path / "b.json", tmp_path / "b.md"
    run_benchmark(data, {}, str(out), str(md), lengths=(40,), seeds=1, classifier="none", conditions=False)
    r = json.loads(out.read_text())
    assert r["second_judge"]["architecture"] == "recurrent" and r["style_judge"]["architecture"] == "conv"
    assert r["second_judge_real"]["40"]["accuracy"] > 0.8 and r["second_judge_real"]["40"]["windows"] > 0
    sec = r["style_controls"]["second"]
    assert set(sec["methods"]) == {"interpolation", "zero_velocity"}
    assert all(m["transfer"]["static"] > 0.9 and m["switch"]["asked"] < 0.1 for m in sec["methods"].values())
    text = md.read_text()
    assert "#### The same motion by a second judge (recurrent network" in text
    assert "| zero_velocity | 0.0% / 0.0% | 100.0% | +0.0 |" in text
    run_benchmark(data, {}, str(out), None, lengths=(40,), seeds=1, classifier="none", conditions=False,
                    second_judge="none")
    r = json.loads(out.read_text())
    assert "second" not in r["style_controls"] and "second_judge" not in r and "second_judge_real" not in r
    code = main(["benchmark", "--data", data, "--lengths", "40", "--seeds", "1", "--no-conditions",
                 "--classifier", "none", "--second-judge", str(bundled("manifold")), "--json", str(tmp_path / "x.json")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[-1].startswith("rsmt: error:") and "manifold" in err[-1], err
    assert not (tmp_path / "x.json").exists()


@needs_judge
@needs_second
def test_rsmt_judge_reads_a_clip_or_a_transition_of_any_skeleton(tmp_path, capsys):
    """`rsmt judge CLIP [--frames A:B]`: both bundled judges on a committed elderly walk say elderly; on the generated
    frames of `rsmt transition` (its first 10 frames the context) they name a class each; a 100STYLE clip (another
    skeleton, 60 fps) is retargeted and resampled first; too few frames, a malformed file and a bad range are
    one-line errors."""
    from conftest import DATA

    walk = DATA / "bandai" / "dataset-2_walk_elderly_001.bvh"
    assert main(["judge", str(walk)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[1].split()[:3] == ["style", "judge", "elderly"] and lines[2].split()[:3] == ["second", "judge", "elderly"]
    assert main(["judge", str(walk), "--frames", "30:90", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["frames"] == [30, 90] and out["judged_frames"] == 60 and len(out["judges"]) == 2
    for j in out["judges"]:
        p = list(j["classes"].values())
        assert p == sorted(p, reverse=True) and abs(sum(p) - 1) < 1e-3 and next(iter(j["classes"])) == "elderly"
    other = DATA / "bandai" / "dataset-2_walk_normal_001.bvh"
    assert main(["transition", "--context", f"{other}:60", "--target", f"{other}:100", "--frames", "40", "--style",
                 str(walk), "--out", str(tmp_path / "t.bvh")]) == 0
    capsys.readouterr()
    assert main(["judge", str(tmp_path / "t.bvh"), "--frames", "10:", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["judged_frames"] == 40 and all(len(j["classes"]) == 7 for j in out["judges"])
    assert main(["judge", str(DATA / "100style" / "Angry_FW.bvh"), "--frames", "0:120", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["judged_frames"] == 60  # 120 frames at 60 fps, judged at 30
    (tmp_path / "bad.bvh").write_text("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 abc\n")
    for args, words in ((["--frames", "0:5"], "needs at least 10"), (["--frames", "x:y"], "frame range 'x:y'"),
                        ([str(tmp_path / "bad.bvh")], "bad.bvh")):
        clip = [] if args[0].endswith(".bvh") else [str(walk)]
        assert main(["judge", *clip, *args]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("rsmt: error:") and words in err[0], err


def test_effect_size_on_a_toy_case(bandai_cache):
    """Non-root joints moved up by 2 cm under another style clip and by 1 cm under another seed: 2 : 1."""
    spec = load_cache(bandai_cache).spec
    p, _, _ = _crops(load_cache(bandai_cache), L=10)
    up = np.zeros_like(p)
    up[..., 1:, 1] = 1.0
    e = effect_size(p, p + 2 * up, p + up, spec)
    J = p.shape[2]
    assert e["style_cm"] == pytest.approx(2 * (J - 1) / J, abs=1e-6)
    assert e["noise_cm"] == pytest.approx((J - 1) / J, abs=1e-6) and e["ratio"] == pytest.approx(2.0, abs=1e-6)
    moved = p + np.array([30.0, 0.0, -12.0])  # the root's path is not pose: moving everything changes nothing
    assert effect_size(p, moved, p, spec)["style_cm"] < 1e-6
    assert np.isnan(effect_size(p, p, p, spec)["ratio"])


@pytest.fixture(scope="module")
def windows(phased_cache, engine):
    return build_windows(load_cache(phased_cache), engine, all_clips=True)


def test_switch_windows_take_the_target_from_the_donor(windows):
    asked, donors = style_donors(windows)
    sw, asked2 = switch_windows(windows, True)
    own, _ = switch_windows(windows, False)
    assert asked == asked2 and all(a != s for a, s in zip(asked, windows.style))
    C = CONTEXT
    assert np.array_equal(sw.positions[:, :C], windows.positions[:, :C])
    assert np.array_equal(sw.positions[:, C:], windows.positions[donors, C:])
    assert np.array_equal(sw.style_clip, windows.style_clip[donors])
    assert np.array_equal(own.style_clip, windows.style_clip) and np.array_equal(own.root, sw.root)


@needs_judge
def test_style_controls_score_an_oracle_high_and_zero_velocity_low(windows, phased_cache):
    """An oracle that copies real motion of its style clip's style scores high transfer; one that copies the target
    window's motion scores high switch; zero velocity scores nothing and is judged static."""
    cache = load_cache(phased_cache)
    j = load_style_judge()
    L, C = 40, CONTEXT

    def oracle(w, L_, skeleton, **_):  # the real motion of the window whose style clip this is
        idx = [next(k for k in range(len(windows.style_clip)) if np.array_equal(c, windows.style_clip[k]))
               for c in w.style_clip]
        return w.positions[:, C:C + L_] * 0 + windows.positions[idx, C:C + L_], windows.rotations[idx, C:C + L_]

    def target_follower(w, L_, skeleton, **_):  # the frames after the context, as given (the donor's in S3)
        return w.positions[:, C:C + L_], w.rotations[:, C:C + L_]

    second = load_style_judge(bundled(SECOND_JUDGE)) if HAS_SECOND else None
    res = style_controls({"oracle": oracle, "follower": target_follower, "zero_velocity": zero_velocity},
                           windows, j, L, cache.skeleton, cache.spec, second=second)
    m = res["methods"]
    assert res["asked_known"] == len(windows.style)
    assert m["oracle"]["transfer"]["asked"] > 0.8 > m["oracle"]["transfer"]["own"]
    assert m["follower"]["switch"]["asked"] > 0.8 and m["follower"]["transfer"]["own"] > 0.8
    assert m["follower"]["switch_own_clip"]["asked"] == m["follower"]["switch"]["asked"]  # it ignores the clip
    z = m["zero_velocity"]
    assert z["transfer"]["asked"] == 0 and z["transfer"]["own"] == 0 and z["transfer"]["static"] == 1
    assert z["switch"]["asked"] == 0 and z["effect"]["style_cm"] == 0 and np.isnan(z["effect"]["ratio"])
    assert m["oracle"]["effect"]["style_cm"] > 1 and np.isnan(m["oracle"]["effect"]["ratio"])  # no noise: no ratio
    asked = style_donors(windows)[0]  # per asked-for style: every style asked for, averaging to the overall share
    per, n = m["oracle"]["transfer_by_style"], {s: asked.count(s) for s in set(asked)}
    assert set(per) == set(n) and set(z["switch_by_style"].values()) == {0.0}
    assert np.isclose(sum(per[s] * n[s] for s in per) / len(asked), m["oracle"]["transfer"]["asked"])
    judged = m["oracle"]["transfer_judged"]  # what each asked style was judged: every window once, the share agrees
    assert {s: sum(c.values()) for s, c in judged.items()} == n
    assert all(np.isclose(judged[s].get(s, 0) / n[s], per[s]) for s in per)
    assert m["zero_velocity"]["transfer_judged"] == {s: {"static": k} for s, k in n.items()}
    real = judge_real(j, windows.positions[:, C:C + L], windows.rotations[:, C:C + L], windows.style)
    assert real["accuracy"] > 0.8 and np.array(real["confusion"]).sum() == len(windows.style)
    res["judge_real"] = {"40": real}
    md = "\n".join(_controls_report(res, {"40": real}, {"styles": j.styles, "sessions": j.sessions}))
    assert "| oracle |" in md and "| zero_velocity | 0.0% / 0.0% | 100.0% |" in md and "Confusion at L = 40" in md
    assert "Per asked-for style Y" in md and "| zero_velocity | " + " | ".join(["0 / 0%"] * len(per)) + " |" in md
    json.dumps(res)
    if second is None:
        return
    # the second judge reads the same motion: the oracle high, the follower's switch high, zero velocity static
    s2 = res["second"]["methods"]
    assert set(s2) == set(m) and "effect" not in s2["oracle"]
    assert s2["oracle"]["transfer"]["asked"] > 0.8 and s2["follower"]["switch"]["asked"] > 0.8
    assert s2["zero_velocity"]["transfer"]["static"] == 1 and s2["zero_velocity"]["switch"]["asked"] == 0
    assert res["second"]["real"]["own"]["own"] > 0.8
    real2 = judge_real(second, windows.positions[:, C:C + L], windows.rotations[:, C:C + L], windows.style)
    md = "\n".join(_second_report(res, {"40": real2}, {"architecture": second.architecture}))
    assert "by a second judge (recurrent network" in md and "| zero_velocity | 0.0% / 0.0% | 100.0% | +0.0 |" in md
    assert "| 40 | " in md


def _script(name):
    """A benchmark script (benchmarks/NAME.py) as a module."""
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parents[1] / "benchmarks" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# the recurrent family (the library's recurrent judge, fitted by Adam: 25 s) in the full tier; the other two here
@pytest.mark.parametrize("family", ["regression", "neighbours", pytest.param("recurrent", marks=pytest.mark.slow)])
def test_second_judge_reads_real_styles_and_calls_trivial_methods_static(windows, phased_cache, family):
    """benchmarks/second_judge.py's judges (the regression, the nearest crops' vote, the GRU), fitted on the committed
    clips: the benchmark's style study through each scores an oracle of the style clip's style high and zero velocity
    and interpolation static."""
    from rsmt.training.classifier import train_styles

    cache = load_cache(phased_cache)
    sj = _script("second_judge")
    styles, clips = sj.fitting_clips(cache, train_styles(cache))
    j, info = sj.fit(cache, styles, [], seed=0, batches=8 if family == "recurrent" else 4, l2=1e-3, clips=clips,
                     family=family)
    crops = 1024 * (16 if family == "recurrent" else 1)  # the GRU: 8 fresh batches of 256 per --batches, 8 here
    assert info["family"] == family and info["crops"] == crops and 0 < info["static_crops"] < crops
    per_frame = 12 * cache.spec.skeleton.num_joints + 1
    assert info["features"] == (per_frame if family == "recurrent" else 3 * per_frame)
    L, C = 40, CONTEXT

    def oracle(w, L_, skeleton, **_):
        idx = [next(k for k in range(len(windows.style_clip)) if np.array_equal(c, windows.style_clip[k]))
               for c in w.style_clip]
        return windows.positions[idx, C:C + L_], windows.rotations[idx, C:C + L_]

    methods = {"oracle": oracle, "zero_velocity": zero_velocity, "interpolation": interpolation}
    res = style_controls(methods, windows, j, L, cache.skeleton, cache.spec)
    m = res["methods"]
    assert res["asked_known"] > 0 and m["oracle"]["transfer"]["asked"] > 0.8
    same = {n: {"40": judge_scores(j, *fn(windows, L, cache.skeleton), windows.style)} for n, fn in methods.items()}
    g = sj.by_group({"style_controls": res, "methods": same}, j, windows, styles)  # all trained: the overall shares
    assert sum(same["zero_velocity"]["40"]["judged"][s]["static"] for s in set(windows.style)) == len(windows.style)
    assert np.isclose(g["oracle"]["transfer_trained"], m["oracle"]["transfer"]["asked"])
    assert g["zero_velocity"]["same_trained"] == 0 and np.isnan(g["zero_velocity"]["same_unseen"])
    for trivial in ("zero_velocity", "interpolation"):
        assert m[trivial]["transfer"]["static"] == 1 and m[trivial]["transfer"]["asked"] == 0
    real = judge_real(j, windows.positions[:, C:C + L], windows.rotations[:, C:C + L], windows.style)
    assert real["accuracy"] > 0.8


def test_second_judge_fits_an_unseen_style_on_every_other_take(phased_cache):
    """A style no sampler trained on (the unseen split) is a class of the second judge, fitted on every other one of
    its original takes, so that the windows of the others stay unseen by the judge too."""
    from dataclasses import replace

    cache = load_cache(phased_cache)
    clips = [dict(c, style="youthful", split="unseen") if c["style"] == "normal" else c for c in cache.clips]
    cache = replace(cache, meta={**cache.meta, "clips": clips})
    sj = _script("second_judge")
    styles, fit = fitting_clips(cache, ["active", "elderly"])
    takes = cache.clip_indices("unseen", augmented=False)
    assert styles == ["active", "elderly", "youthful"] and len(takes) >= 2
    assert [i for i in fit if i in takes] == takes[::2] and set(cache.clip_indices("train")) <= set(fit)
    j, info = sj.fit(cache, styles, [], seed=0, batches=2, l2=1e-3, clips=fit)
    assert j.classes == styles + ["static"] and info["train_accuracy"] > 0.8



@pytest.mark.slow  # trains a judge for 200 updates (43 s): the full tier
def test_unseen_style_study_leaves_out_fitted_takes_and_calls_trivial_methods_static(phased_cache, windows, tmp_path,
                                                                                    capsys, monkeypatch):
    """benchmarks/unseen_style.py: the unseen style asked of the training styles' windows and its own windows, on
    takes neither the judge nor a taught sampler was fitted on, by a trained judge or by another family fitted in
    the run; the trivial methods are judged static."""
    import argparse

    import torch

    from rsmt import checkpoint as ckpt
    from rsmt.training.manifold import build_model
    from rsmt.training.sampler import SamplerTrainConfig, build_sampler, run_config

    assert main(["train", "judge", "--data", str(phased_cache), "--out", str(tmp_path / "seven"), "--steps", "200",
                 "--device", "cpu", "--unseen-takes"]) == 0
    cache = load_cache(phased_cache)
    # the committed clips have three takes of their unseen style; fitted on two, the third is too short for a style
    # clip: record the short one as fitted instead (as a judge with another take order would be)
    net, cfg = ckpt.load(tmp_path / "seven", "style-judge")
    short = min((c for c in cache.clips if c["split"] == "unseen" and c["length"] >= 65), key=lambda c: c["length"])
    ckpt.save_model(tmp_path / "seven", net, {**cfg, "fitted_takes": [short["name"]]})
    judge = load_style_judge(tmp_path / "seven")
    (style,) = [s for s in judge.styles if not any(c["style"] == s for c in cache.clips if c["split"] == "train")]
    torch.manual_seed(0)
    sampler = build_sampler(cache, build_model(cache, "small", True).eval(), "small", True)
    config = run_config(cache, sampler, SamplerTrainConfig(), {"model": sampler.manifold.cfg.to_json(),
                                                               "digest": "test"}, "test")
    (tmp_path / "taught").mkdir()
    ckpt.save_model(tmp_path / "taught", sampler, {**config, "fitted_takes": sorted(judge.fitted_takes)})
    us = _script("unseen_style")
    a = argparse.Namespace(data=str(phased_cache), judge=str(tmp_path / "seven"),
                           checkpoint=[f"taught={tmp_path / 'taught'}"], json=str(tmp_path / "u.json"),
                           report=str(tmp_path / "u.md"))
    us.run(a)
    r = json.loads((tmp_path / "u.json").read_text())
    assert set(r["left_out"]) == judge.fitted_takes and r["windows"] > 0
    same = r["same_style"][style]
    assert same["windows"] == r["windows"]  # the committed clips hold no held-out take of a training style
    for base in ("interpolation", "zero_velocity"):
        assert same["methods"][base]["right"] == 0
    assert 0 <= same["methods"]["taught"]["right"] <= 1 and same["methods"]["taught"]["l2p"] > 0
    assert "| taught |" in (tmp_path / "u.md").read_text()
    # the asked part, on windows of the training styles (all the committed clips' windows, the trained ones as `test`)
    w = windows.take(np.arange(len(windows.names)))
    w.split = ["test" if s != style else "unseen" for s in w.style]
    got = us.asked_unseen({"interpolation": interpolation, "zero_velocity": zero_velocity}, w, judge, style,
                          cache.skeleton)
    assert got["windows"] == w.split.count("test") > 0
    assert all(m["share"] == 0 and m["judged"] == {"static": got["windows"]} for m in got["methods"].values())
    capsys.readouterr()
    # --judge neighbours: second_judge.py's family, fitted in the run on the training takes and the unseen take that
    # the trained judge above records (here too the short one, so that a window is left)
    train, unseen_index = cache.clip_indices("train"), [i for i, c in enumerate(cache.clips) if c is short]
    monkeypatch.setattr(us, "fitting_clips", lambda c, known: (list(known) + [style], train + unseen_index))
    us.run(argparse.Namespace(**{**vars(a), "judge": "neighbours", "json": str(tmp_path / "n.json"),
                                 "report": None}))
    n = json.loads((tmp_path / "n.json").read_text())
    assert n["judge_styles"][-1] == style and set(n["left_out"]) == judge.fitted_takes and n["windows"] > 0
    assert all(n["same_style"][style]["methods"][b]["right"] == 0 for b in ("interpolation", "zero_velocity"))
    assert 0 <= n["same_style"][style]["methods"]["taught"]["right"] <= 1
    capsys.readouterr()
    # a judge of the training styles alone cannot judge the unseen one: a one-line error, no output
    from rsmt.errors import RsmtError

    assert main(["train", "judge", "--data", str(phased_cache), "--out", str(tmp_path / "six"), "--steps", "2",
                 "--device", "cpu"]) == 0
    capsys.readouterr()
    with pytest.raises(RsmtError, match="knows no style the cache does not train on"):
        us.run(argparse.Namespace(**{**vars(a), "judge": str(tmp_path / "six"), "json": str(tmp_path / "no.json")}))
    assert not (tmp_path / "no.json").exists()


@needs_judge
@needs_second
def test_judges_by_content_read_a_forward_walk_and_call_a_backward_one_static(tmp_path, capsys, monkeypatch):
    """benchmarks/judges_by_content.py on the committed dataset-1 clips (another dataset than the judges', style names
    mapped onto theirs): the `old` forward walk is judged `elderly`, the `old` backward walk, moving, `static`."""
    import sys

    jc = _script("judges_by_content")
    monkeypatch.setattr(sys, "argv", ["judges_by_content.py", "--root", "tests/data/bandai-ds1", "--map", "old=elderly",
                                      "--contents", "walk", "walk-back", "walk-left",
                                      "--json", str(tmp_path / "c.json"), "--report", str(tmp_path / "c.md")])
    jc.main()
    r = json.loads((tmp_path / "c.json").read_text())["contents"]
    assert r["walk"]["clips"] == 1 and r["walk-back"]["clips"] == 1 and r["walk-left"]["clips"] == 0
    for name in ("style judge", "second judge"):
        fwd, back = r["walk"]["judges"][name], r["walk-back"]["judges"][name]
        assert fwd["crops"] == (150 - 40) // 10 + 1 and back["crops"] == (120 - 40) // 10 + 1
        assert fwd["mapped_style"] > 0.8 and fwd["static"] == 0
        assert r["walk-back"]["root_speed"]["min"] > 1.0  # a moving crop, every one
        assert r["walk-left"]["judges"][name]["crops"] == 0 and r["walk-left"]["judges"][name]["mapped_style"] is None
    assert r["walk-back"]["judges"]["style judge"]["static"] == 1
    md = (tmp_path / "c.md").read_text()
    assert "| walk-back | 1 |" in md and "| walk-left | 0 | — |" in md and "- walk-left" not in md
    assert md.strip() in capsys.readouterr().out
