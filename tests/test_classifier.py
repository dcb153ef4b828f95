"""The style classifier (docs/design.md §5.5): trained on real crops of the committed clips it learns their styles; a
saved run loads through ``rsmt.evaluation.style`` and scores sequences of 10 to 120 frames; bad input gives one-line
errors; ``rsmt train classifier`` writes a run folder and resumes it exactly."""

import json

import numpy as np
import pytest
import torch

import rsmt.cpu
from rsmt.assets import bundled
from rsmt.checkpoint import CheckpointError
from rsmt.cli import main
from rsmt.data.cache import load_cache
from rsmt.errors import DataError, SkeletonError
from rsmt.evaluation.style import load_style_classifier
from rsmt.models.classifier import ClassifierConfig, StyleClassifier
from rsmt.training.classifier import ClassifierTrainConfig, StyleCrops, train_classifier
from rsmt.training.run_folder import read_loss_log

STEPS = 40


@pytest.fixture(scope="module")
def trained(bandai_cache, tmp_path_factory):
    """A short training on the committed clips (train split: active, elderly; normal is the split's unseen style)."""
    torch.set_num_threads(1)
    out = tmp_path_factory.mktemp("classifier") / "run"
    result = train_classifier(str(bandai_cache), str(out), steps=STEPS, seed=0, device="cpu", checkpoint_every=STEPS)
    return out, result


def _crops(cache, length, stride):
    """Ground-truth crops of ``length`` frames of the non-augmented train clips: positions, rotations, styles."""
    p, q, styles = [], [], []
    for i in cache.clip_indices("train", augmented=False):
        s = cache.clip_frames(i)
        for a in range(s.start, s.stop - length + 1, stride):
            p.append(cache.arrays["positions"][a:a + length]), q.append(cache.arrays["global_rotations"][a:a + length])
            styles.append(cache.clips[i]["style"])
    return np.stack(p), np.stack(q), styles


def test_training_lowers_the_loss_and_learns_the_training_styles(trained, bandai_cache):
    out, result = trained
    config = json.loads((out / "config.json").read_text())
    assert config["kind"] == "style-classifier"
    assert config["styles"] == ["active", "elderly"] and config["not_classes"] == ["normal"]
    assert result["step"] == STEPS and 1e5 < result["parameters"] < 1e6
    losses = [r["loss"] for r in read_loss_log(out / "loss.jsonl") if "loss" in r]
    assert len(losses) == STEPS
    assert losses[0] > 0.5 and np.mean(losses[-10:]) < 0.5 * losses[0]  # untrained: about ln 2
    clf = load_style_classifier(out)
    p, q, styles = _crops(load_cache(bandai_cache), 20, 10)
    assert len(styles) > 30 and set(styles) == {"active", "elderly"}
    assert clf.accuracy(p, q, styles) > 0.8  # chance: 0.5


def test_crop_features_match_the_features_of_the_crop_itself(bandai_cache):
    """Training precomputes features per clip; a crop of them equals the features computed on the crop alone."""
    from rsmt.data import features

    cache = load_cache(bandai_cache)
    data = StyleCrops(cache, "train", ["active", "elderly"], augmented=False)
    b = data.gather(np.array([0, 1]), np.array([0, 37]), 15)
    for k, (c, o) in enumerate([(0, 0), (1, 37)]):
        i = cache.clip_indices("train", augmented=False)[c]
        a = cache.clip_frames(i).start + o
        f = features.style_features(cache.arrays["positions"][a:a + 15].astype(np.float64),
                                    cache.arrays["global_rotations"][a:a + 15].astype(np.float64), cache.spec)
        assert b.labels[k] == c
        assert np.allclose(b.features[k].numpy()[1:], f[1:], atol=1e-4)
        assert np.allclose(b.features[k].numpy()[0], f[0], atol=0.1)  # first velocity: in the next frame's heading


def test_training_batches_follow_the_crop_lengths_and_are_reproducible(bandai_cache):
    cache = load_cache(bandai_cache)
    data = StyleCrops(cache, "train", ["active", "elderly"])
    t = ClassifierTrainConfig(batch_size=16, seed=3)
    lengths = [data.train_batch(s, t).features.shape[1] for s in range(60)]
    assert min(lengths) >= 10 and max(lengths) <= 120 and max(lengths) > 40
    a, b = data.train_batch(7, t), data.train_batch(7, t)
    assert torch.equal(a.features, b.features) and torch.equal(a.labels, b.labels)
    assert not torch.equal(a.labels, data.train_batch(7, t, rank=1).labels) or \
        not torch.equal(a.features, data.train_batch(7, t, rank=1).features)


def test_saved_run_predicts_one_index_per_sequence_for_10_and_120_frames(trained, bandai_cache):
    out, _ = trained
    clf = load_style_classifier(out)
    assert clf.styles == ["active", "elderly"]
    cache = load_cache(bandai_cache)
    for length in (10, 120):
        p, q, _ = _crops(cache, length, 60)
        p, q = p[:5], q[:5]
        idx = clf.predict(p, q)
        assert idx.shape == (5,) and idx.dtype == np.int64 and set(idx) <= {0, 1}
        prob = clf.probabilities(p, q)
        assert prob.shape == (5, 2) and np.allclose(prob.sum(-1), 1.0, atol=1e-5)
        assert np.array_equal(prob.argmax(-1), idx)
        assert np.array_equal(clf.predict(torch.as_tensor(p), torch.as_tensor(q), batch_size=2), idx)  # batching


def test_classifier_takes_any_length_and_stays_small():
    model = StyleClassifier(ClassifierConfig(features=12 * 21, num_styles=6, num_joints=21)).eval()
    assert 1e5 < sum(p.numel() for p in model.parameters()) < 1e6
    for T in (10, 33, 120):
        assert model(torch.randn(3, T, 12 * 21)).shape == (3, 6)


def test_wrong_skeleton_or_input_gives_one_line_errors(trained, bandai_cache):
    out, _ = trained
    clf = load_style_classifier(out)
    p, q, _ = _crops(load_cache(bandai_cache), 20, 60)
    with pytest.raises(SkeletonError, match="21 joints") as e:
        clf.predict(p[:2, :, :-1], q[:2, :, :-1])
    assert "\n" not in str(e.value)
    with pytest.raises(DataError, match="at least 10 frames"):
        clf.predict(p[:2, :9], q[:2, :9])
    with pytest.raises(DataError, match="shape"):
        clf.predict(p[0], q[0])
    with pytest.raises(DataError, match="not a class"):
        clf.accuracy(p[:1], q[:1], ["normal"])


def test_loading_refuses_other_model_kinds(tmp_path):
    with pytest.raises(CheckpointError, match="not a style classifier"):
        load_style_classifier(bundled("sampler"))
    with pytest.raises(CheckpointError):
        load_style_classifier(tmp_path / "nothing-here")


def test_cli_trains_writes_the_run_and_resumes(bandai_cache, tmp_path, capsys):
    out = tmp_path / "cli-run"
    common = ["train", "classifier", "--data", str(bandai_cache), "--out", str(out), "--steps", "6",
              "--checkpoint-every", "2", "--device", "cpu"]
    assert main(common + ["--max-steps", "4"]) == 0
    assert (out / "config.json").exists() and (out / "model.safetensors").exists()
    # the loop flushes denormals to zero while it trains, and gives the caller's setting back (numpy, hypothesis
    # and any code after an in-process run see the thread's floating-point state)
    assert not rsmt.cpu.denormals_flushed()
    assert json.loads(capsys.readouterr().out.strip().splitlines()[-1])["step"] == 4
    assert main(common) == 2  # already a run there
    assert "already holds a run" in capsys.readouterr().err
    assert main(common + ["--resume"]) == 0
    resumed = [r["loss"] for r in read_loss_log(out / "loss.jsonl") if "loss" in r]
    straight = tmp_path / "straight"
    assert main(common[:5] + [str(straight)] + common[6:]) == 0
    reference = [r["loss"] for r in read_loss_log(straight / "loss.jsonl") if "loss" in r]
    assert len(resumed) == 6 and np.allclose(resumed, reference, rtol=1e-5, atol=1e-7)
    capsys.readouterr()
    assert main(["train", "classifier", "--data", str(bandai_cache), "--out", str(tmp_path / "x"), "--steps", "0"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("rsmt: error: --steps") and err.count("\n") == 1


@pytest.mark.skipif(not (bundled("style-classifier") / "model.safetensors").exists(), reason="no bundled classifier")
def test_bundled_classifier_recognises_the_committed_clips(bandai_cache):
    """The shipped classifier (Bandai dataset 2, 6 styles) names the style of 40-frame crops of the committed clips
    (these clips were in its training split: a sanity check of the asset, not a held-out score)."""
    clf = load_style_classifier()
    assert "youthful" not in clf.styles and {"active", "elderly", "normal"} <= set(clf.styles)
    cache = load_cache(bandai_cache)
    p, q, styles = [], [], []
    for i in cache.clip_indices(augmented=False):
        s = cache.clip_frames(i)
        for a in range(s.start, s.stop - 40 + 1, 20):
            p.append(cache.arrays["positions"][a:a + 40]), q.append(cache.arrays["global_rotations"][a:a + 40])
            styles.append(cache.clips[i]["style"])
    assert clf.accuracy(np.stack(p), np.stack(q), styles) > 0.8
