"""rsmt.checkpoint.load: one loader for every model kind, keyed by the config's ``kind``; bundled(name) for the
shipped models."""

from __future__ import annotations

import json

import pytest
import torch

from rsmt import checkpoint as ckpt
from rsmt.assets import bundled
from rsmt.models.classifier import StyleClassifier
from rsmt.models.judge import StyleJudge
from rsmt.models.manifold import PhaseManifold
from rsmt.models.phase import PhaseAutoencoder, PhaseConfig
from rsmt.models.sampler import StyleSampler

BUNDLED = {"sampler": StyleSampler, "sampler-no-phase": StyleSampler, "sampler-no-atn": StyleSampler,
           "manifold": PhaseManifold, "manifold-no-phase": PhaseManifold, "phase": PhaseAutoencoder,
           "style-classifier": StyleClassifier, "style-judge": StyleJudge}
WRONG = {"sampler": "not a sampler checkpoint (kind 'phase')", "manifold": "not a manifold model (kind 'phase')",
         "style-classifier": "not a style classifier (kind 'phase')", "style-judge": "not a style judge (kind 'phase')"}


def _phase_folder(tmp_path, config=None):
    tmp_path.mkdir(parents=True, exist_ok=True)
    model = PhaseAutoencoder(PhaseConfig(["a", "b", "c"], channels=2, window=5))
    ckpt.save_model(tmp_path, model, config or {"kind": "phase", "model": model.config.to_json()})
    return model


def test_every_kind_has_an_importable_builder():
    for kind, entry in ckpt.KINDS.items():
        module, function = entry.builder.split(":")
        assert callable(getattr(__import__(module, fromlist=[function]), function)), kind


@pytest.mark.parametrize("name", sorted(BUNDLED))
def test_bundled_models_load_by_their_kind(name):
    folder = bundled(name)
    if not (folder / ckpt.MODEL_FILE).exists():
        pytest.skip(f"no bundled {name}")
    module, config = ckpt.load(folder)
    assert type(module) is BUNDLED[name] and not module.training
    assert config == json.loads((folder / ckpt.CONFIG_FILE).read_text())
    assert module.weights_digest == ckpt.load_model_files(folder)[2]
    assert ckpt.load(folder, config["kind"])[0].weights_digest == module.weights_digest


def test_a_folder_of_another_kind_is_refused_in_one_line(tmp_path):
    _phase_folder(tmp_path)
    for kind, message in WRONG.items():
        with pytest.raises(ckpt.CheckpointError) as e:
            ckpt.load(tmp_path, kind)
        assert str(e.value) == f"{tmp_path}: {message}"
    module, _ = ckpt.load(tmp_path, "phase")
    assert isinstance(module, PhaseAutoencoder)


def test_loaded_weights_equal_the_saved_ones(tmp_path):
    model = _phase_folder(tmp_path)
    module, _ = ckpt.load(tmp_path)
    assert all(torch.equal(a, b) for a, b in zip(model.state_dict().values(), module.state_dict().values()))


def test_unknown_kind_and_incomplete_config_raise_checkpoint_errors(tmp_path):
    _phase_folder(tmp_path / "tiny", {"kind": "tiny"})
    with pytest.raises(ckpt.CheckpointError, match="unknown model kind 'tiny'"):
        ckpt.load(tmp_path / "tiny")
    _phase_folder(tmp_path / "cut", {"kind": "phase", "model": {"joints": ["a", "b", "c"]}})
    with pytest.raises(ckpt.CheckpointError, match="phase model config is incomplete"):
        ckpt.load(tmp_path / "cut")
    with pytest.raises(ckpt.CheckpointError, match="no such model folder"):
        ckpt.load(tmp_path / "nothing-here", "sampler")


def build_tiny(config: dict) -> torch.nn.Module:
    return torch.nn.Linear(config["width"], 1)


def test_a_new_kind_is_one_registry_entry(tmp_path, monkeypatch):
    monkeypatch.setitem(ckpt.KINDS, "tiny", ckpt.Kind(f"{__name__}:build_tiny", "a tiny model", "tiny"))
    saved = torch.nn.Linear(3, 1)
    ckpt.save_model(tmp_path, saved, {"kind": "tiny", "width": 3})
    module, config = ckpt.load(tmp_path, "tiny")
    assert config["width"] == 3 and torch.equal(module.weight, saved.weight)
