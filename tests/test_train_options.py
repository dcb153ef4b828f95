"""The fast path's training options: batch size, learning rate, shared style clips and bf16 reach the run's config
and train; bad values are one-line errors; shared style clips compute what one clip per window computes."""

import json

import pytest
import torch

import rsmt.cpu
from rsmt.assets import bundled
from rsmt.cli import main
from rsmt.data.cache import load_cache
from rsmt.training.sampler import SamplerData, SamplerTrainConfig, build_sampler, load_manifold

MANIFOLD = bundled("manifold")


def test_sampler_options_reach_the_config_and_train(phased_cache, tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["train", "sampler", "--data", str(phased_cache), "--manifold", str(MANIFOLD), "--out", str(out),
                 "--max-steps", "2", "--batch-size", "4", "--style-clips", "2", "--lr", "3e-3", "--bf16",
                 "--ema", "0.99", "--device", "cpu"]) == 0
    result = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert result["step"] == 2
    train = json.loads((out / "config.json").read_text())["train"]
    assert (train["batch_size"], train["style_clips"], train["lr"], train["ema"]) == (4, 2, 3e-3, 0.99)
    assert train["bf16"] is rsmt.cpu.has_bf16_units()  # the config records what ran


def test_bf16_without_matrix_units_trains_in_float32_with_a_note(phased_cache, tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(rsmt.cpu, "has_bf16_units", lambda: False)
    out = tmp_path / "run"
    assert main(["train", "manifold", "--data", str(phased_cache), "--out", str(out), "--max-steps", "1",
                 "--batch-size", "8", "--bf16", "--device", "cpu"]) == 0
    assert "training in float32" in capsys.readouterr().err
    assert json.loads((out / "config.json").read_text())["train"]["bf16"] is False


@pytest.mark.parametrize("args, message", [
    (["--batch-size", "0"], "--batch-size must be positive"),
    (["--lr", "-1"], "--lr must be positive"),
    (["--style-clips", "-2"], "--style-clips must be non-negative"),
    (["--ema", "1"], "--ema is a decay per update"),
    (["--batch-size", "6", "--style-clips", "4"], "not a multiple of style_clips=4"),
])
def test_bad_values_are_one_line_errors(phased_cache, tmp_path, capsys, args, message):
    code = main(["train", "sampler", "--data", str(phased_cache), "--manifold", str(MANIFOLD),
                 "--out", str(tmp_path / "run"), "--max-steps", "1", "--device", "cpu", *args])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[-1].startswith("rsmt: error:") and message in err[-1], err


def test_shared_style_clips_give_the_same_rollout_as_repeated_clips(phased_cache):
    """S clips shared by B / S windows each: the grouped FiLM and attention equal one (repeated) clip per window."""
    cache = load_cache(phased_cache)
    manifold, _ = load_manifold(MANIFOLD, cache)
    t = SamplerTrainConfig(batch_size=6, style_clips=2)
    data = SamplerData(cache, "train", t)
    torch.manual_seed(0)
    model = build_sampler(cache, manifold, "small", True).eval()
    b = data.train_batch(3, 6, 0, 0, style_clips=2)
    assert b.style_clip.shape[0] == 2
    with torch.no_grad():
        shared = model(b.style_clip, b.pos, b.vel, b.rot6d, b.phase, 20, noise=False, keep_attention=True)
        repeated = model(b.style_clip.repeat_interleave(3, 0), b.pos, b.vel, b.rot6d, b.phase, 20, noise=False,
                         keep_attention=True)
    for k in shared:
        assert (shared[k] - repeated[k]).abs().max() < 1e-3, (k, (shared[k] - repeated[k]).abs().max())


def test_every_config_option_is_one_flag_with_its_check(capsys):
    """The options of `rsmt train sampler` come from SamplerTrainConfig's fields (declared once, with help and check):
    each field is a flag, and each check refuses a bad value with a one-line error naming the flag."""
    from rsmt.training.config import CHECKS, flag, options

    fields = options(SamplerTrainConfig)
    assert main(["train", "sampler", "--help"]) == 0
    text = capsys.readouterr().out
    assert len(fields) >= 25 and all(flag(f.name) in text for f in fields)
    bad = {"positive": "0", "non-negative": "-1", "steps": "0", "share": "1.5", "decay": "1", "degrees": "181"}
    assert set(bad) == set(CHECKS)
    for f in fields:
        check = f.metadata["check"]
        if check is None:
            continue
        code = main(["train", "sampler", "--data", "none", "--manifold", "none", "--out", "none",
                     flag(f.name), bad[check]])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and err[-1].startswith(f"rsmt: error: {flag(f.name)} "), (f.name, err)
