"""Phase: the periodic autoencoder's FFT layer and conventions, the root-local input, per-frame labels, and the bundled
model on synthetic oscillations and on a real walk (docs/design.md §2; issue 3's checks)."""

import json
import math

import numpy as np
import pytest
import torch

from rsmt import checkpoint as ckpt
from rsmt.cli import main
from rsmt.data.clips import load_clip
from rsmt.data.phase_features import from_phase_vector, phase_vector, root_local_velocities, window_starts, windows
from rsmt.errors import RsmtError, SkeletonError
from rsmt.models.phase import PhaseAutoencoder, PhaseConfig, fft_parameters, load_phase_model
from rsmt.motion import quat
from rsmt.motion.bvh import motion_to_bvh, write_bvh
from rsmt.motion.motion import Motion
from rsmt.phase.gait import gait_check, gait_frequency
from rsmt.phase.label import label_motion, label_velocities, strongest_channels, wrap

WALK = "tests/data/bandai/dataset-2_walk_normal_001.bvh"
DS1_WALK = "tests/data/bandai-ds1/dataset-1_walk_old_001.bvh"


@pytest.fixture(scope="module")
def walk():
    return load_clip(WALK, fps=30)


@pytest.fixture(scope="module")
def bundled():
    return load_phase_model()


def synthetic(base: Motion, f: float, frames: int = 150, seed: int = 0) -> Motion:
    """Every joint of ``base``'s first pose rocking about its own random axis at ``f`` Hz (5–20°, random phases),
    the root standing still."""
    rng = np.random.default_rng(seed)
    J = base.skeleton.num_joints
    t = np.arange(frames) / base.fps
    axes = rng.normal(size=(J, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    amp, ph = np.radians(rng.uniform(5, 20, J)), rng.uniform(0, 2 * np.pi, J)
    rock = quat.from_axis_angle(np.broadcast_to(axes, (frames, J, 3)), amp * np.sin(2 * np.pi * f * t[:, None] + ph))
    rot = quat.mul(np.broadcast_to(base.rotations[0], (frames, J, 4)), rock)
    return Motion(base.skeleton, rot, np.repeat(base.root_positions[:1], frames, axis=0), base.fps)


# --- model and FFT layer --------------------------------------------------------------------------------------------

def test_model_size_and_shapes(walk):
    motion, _ = walk
    cfg = PhaseConfig(motion.skeleton.names)
    net = PhaseAutoencoder(cfg)
    n = sum(p.numel() for p in net.parameters())
    assert 150_000 < n < 250_000  # ≈0.2M, the paper's size
    x = torch.randn(4, 3 * 21, 61)
    recon, p = net(x)
    assert recon.shape == x.shape and p.latent.shape == (4, 10, 61)
    assert all(t.shape == (4, 10) for t in (p.shift, p.frequency, p.amplitude, p.offset))


def test_fft_parameters_recover_known_curves():
    N, dt = 61, 1 / 30
    t = (torch.arange(N) - 30) * dt
    rng = np.random.default_rng(0)
    for k in (1, 2, 3, 5, 9):  # on the FFT's grid, the estimate is exact
        f, a, b, ph = k / (N * dt), rng.uniform(0.5, 2), rng.uniform(-1, 1), rng.uniform(0, 1)
        y = a * torch.sin(2 * math.pi * (f * t + ph)) + b
        F, A, B = fft_parameters(y.double(), dt)
        assert F.item() == pytest.approx(f, rel=1e-6) and A.item() == pytest.approx(a, rel=1e-6)
        assert B.item() == pytest.approx(b, abs=1e-6)
    # two channels at once, and the power-weighted mean of a two-tone curve
    y = torch.stack([torch.sin(2 * math.pi * (2 / (N * dt)) * t), torch.sin(2 * math.pi * (4 / (N * dt)) * t)
                     + torch.sin(2 * math.pi * (6 / (N * dt)) * t)])
    F, A, _ = fft_parameters(y.double(), dt)
    assert F.tolist() == pytest.approx([2 / (N * dt), 5 / (N * dt)], rel=1e-6)
    assert A.tolist() == pytest.approx([1.0, math.sqrt(2)], rel=1e-6)


def test_decoder_curve_convention():
    """Signal = A·sin(2π(F·t + S)) + B on a centred time axis: at the centre frame it is A·sin 2πS + B, and the phase
    advances with time."""
    torch.manual_seed(0)
    net = PhaseAutoencoder(PhaseConfig([f"j{i}" for i in range(4)], channels=3))
    p = net.encode(torch.randn(2, 12, 61))
    centre = p.signal[..., 30]
    assert torch.allclose(centre, p.amplitude * torch.sin(2 * math.pi * p.shift) + p.offset, atol=1e-5)
    nxt = p.amplitude * torch.sin(2 * math.pi * (p.frequency / 30 + p.shift)) + p.offset
    assert torch.allclose(p.signal[..., 31], nxt, atol=1e-5)


# --- input features -------------------------------------------------------------------------------------------------

def test_root_local_velocities_ignore_heading_and_position(walk):
    motion, spec = walk
    pos = motion.positions()
    v = root_local_velocities(pos, spec)
    assert v.shape == (motion.num_frames - 1, 63)
    root = v.reshape(len(v), -1, 3)[:, 0]
    assert root[:, 2].mean() > 2.5 and abs(root[:, 0].mean()) < 0.5  # walking forward = +Z in the facing frame
    turn = quat.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.radians(73.0))
    moved = quat.mul_vec(turn, pos) + np.array([120.0, 0.0, -40.0])
    assert np.allclose(root_local_velocities(moved, spec), v, atol=1e-3)


def test_windows_are_centred_per_channel():
    v = np.random.default_rng(0).normal(size=(200, 6)).astype(np.float32) + 5
    starts = window_starts(len(v), 61, 60)
    assert starts.tolist() == [0, 60, 120]
    w = windows(v, starts, 61)
    assert w.shape == (3, 6, 61)
    assert np.abs(w.mean(-1)).max() < 1e-5
    assert np.allclose(w[1, 2] + v[60:121, 2].mean(), v[60:121, 2], atol=1e-5)


# --- labels ---------------------------------------------------------------------------------------------------------

def test_labels_go_to_window_centres_and_ends_are_cropped(bundled):
    model = bundled[0]
    T = 100
    lab = label_velocities(model, np.random.default_rng(0).normal(size=(T - 1, 63)).astype(np.float32))
    assert lab.shift.shape == (T, 10) and lab.vector.shape == (T, 20)
    assert lab.frames.tolist() == list(range(30, T - 31))  # T − 61 full windows, window s labels frame s + 30
    assert not lab.vector[~lab.valid].any() and ((lab.shift >= 0) & (lab.shift < 1)).all()
    # window s is labelled at s + 30: the labels of a clip's frames do not depend on where the clip was cut
    v = np.random.default_rng(1).normal(size=(150, 63)).astype(np.float32)
    a, b = label_velocities(model, v), label_velocities(model, v[10:])
    assert np.allclose(a.shift[50:100], b.shift[40:90], atol=1e-5)
    short = label_velocities(model, v[:60])
    assert not short.valid.any()


def test_phase_vector_layout_is_interleaved():
    S = np.array([[0.0, 0.25, 0.5]])
    A = np.array([[0.1, 0.2, 0.3]])
    v = phase_vector(S, A)
    assert v.shape == (1, 6)
    assert np.allclose(v, [[1.0, 0.0, 0.0, 2.0, -3.0, 0.0]], atol=1e-12)  # (A/0.1·cos 2πS, A/0.1·sin 2πS) per channel
    s2, a2 = from_phase_vector(v)
    assert np.allclose(s2, S) and np.allclose(a2, A)
    assert wrap(np.array([0.9, -0.7, 0.2])).tolist() == pytest.approx([-0.1, 0.3, 0.2])


# --- the bundled model: synthetic oscillations, a real walk, smooth advance -----------------------------------------

@pytest.mark.parametrize("f", [0.9, 1.3, 2.2])
def test_synthetic_oscillation_frequency_within_5_percent(tmp_path, walk, f):
    """Joints rocking at f Hz, through `rsmt phase` (BVH file → 30 fps → root-local input → bundled model → JSON)."""
    clip = tmp_path / "rock.bvh"
    write_bvh(clip, motion_to_bvh(synthetic(walk[0], f)))
    assert main(["phase", str(clip), "--json", str(tmp_path / "rock.json")]) == 0
    rep = json.loads((tmp_path / "rock.json").read_text())
    main_channel = rep["strongest_channels"][0]
    velocity = np.median(np.asarray(rep["phase_velocity"])[:, main_channel])
    assert velocity == pytest.approx(f, rel=0.05)
    fft = np.median(np.asarray(rep["frequency"])[:, rep["strongest_channels"][:3]], axis=0)
    assert np.min(np.abs(fft - f)) < 0.15 * f  # the FFT estimate is coarser (bins 0.49 Hz apart)


def _gait_check(path, model):
    motion, spec = load_clip(path, fps=30)
    gait = gait_frequency(motion.positions(), spec, motion.fps)
    lab = label_motion(model, motion, spec)
    top = strongest_channels(lab, 3)
    fft = np.median(lab.frequency[lab.valid][:, top], axis=0)
    vel = np.median(lab.velocity[lab.valid][:, top], axis=0)
    return gait, fft, vel, lab, top


def test_walk_has_a_strong_channel_at_the_gait_frequency(bundled):
    gait, fft, vel, _, _ = _gait_check(WALK, bundled[0])
    assert gait == pytest.approx(0.91, abs=0.05)  # left touch-down to left touch-down
    assert np.min(np.abs(fft - gait)) < 0.25 * gait
    assert np.min(np.abs(vel - gait)) < 0.25 * gait


def test_walk_from_another_dataset(bundled):
    """Bandai dataset 1 (another capture session, never seen in training): the same check. (The committed dataset-2
    walk above is a training clip; the summary beside the bundled model has the held-out numbers.)"""
    gait, fft, vel, _, _ = _gait_check(DS1_WALK, bundled[0])
    assert gait is not None
    assert np.min(np.abs(fft - gait)) < 0.25 * gait
    assert np.min(np.abs(vel - gait)) < 0.25 * gait


def test_gait_check_groups_clips_by_content(bundled):
    res = gait_check(bundled[0], files=[WALK, DS1_WALK, "tests/data/bandai/dataset-2_run_normal_001.bvh"])
    groups = {g["content"]: g for g in res["groups"]}
    assert groups["walk"]["clips"] == 2 and groups["walk"]["fft_within_25pct"] == 2
    assert groups["walk"]["velocity_within_25pct"] == 2 and groups["run"]["median_gait_hz"] > 1.1


def test_phase_advances_smoothly_at_its_frequency(bundled):
    _, _, _, lab, top = _gait_check(WALK, bundled[0])
    f = lab.frames
    for m in top:
        dS = wrap(np.diff(lab.shift[f, m]))
        expected = lab.frequency[f[1:], m] / 30.0  # F·dt
        assert (dS > 0).mean() > 0.95  # it moves forwards
        assert np.median(np.abs(dS - expected) / expected) < 0.25  # at the rate the FFT frequency says
        assert np.abs(np.diff(dS)).max() < 0.1  # no jumps


# --- command line ---------------------------------------------------------------------------------------------------

def test_rsmt_phase_writes_json_and_figure(tmp_path, capsys):
    out_json, out_png = tmp_path / "walk.json", tmp_path / "walk.png"
    assert main(["phase", WALK, "--json", str(out_json), "--plot", str(out_png)]) == 0
    rep = json.loads(out_json.read_text())
    n = 273 - 61
    assert len(rep["frames"]) == n and rep["frames"][0] == 30 and rep["channels"] == 10
    for key in ("phase", "amplitude", "frequency"):
        assert np.asarray(rep[key]).shape == (n, 10), key
    assert out_png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out_png.stat().st_size > 20_000
    assert "labelled" in capsys.readouterr().out


def test_rsmt_phase_bad_inputs_exit_2(tmp_path, capsys):
    assert main(["phase", str(tmp_path / "none.bvh")]) == 2
    assert main(["phase", WALK, "--phase", str(tmp_path / "no-run")]) == 2
    assert "no such model folder" in capsys.readouterr().err
    # a model for another skeleton
    other = PhaseAutoencoder(PhaseConfig([f"j{i}" for i in range(21)]))
    ckpt.save_model(tmp_path, other, {"kind": "phase", "model": other.config.to_json()})
    assert main(["phase", WALK, "--phase", str(tmp_path)]) == 2
    assert "skeleton" in capsys.readouterr().err
    with pytest.raises(SkeletonError):
        label_motion(other, *load_clip(WALK, fps=30))
    # tampered weights
    data = bytearray((tmp_path / "model.safetensors").read_bytes())
    data[-5] ^= 0x55
    (tmp_path / "model.safetensors").write_bytes(bytes(data))
    with pytest.raises(RsmtError, match="checksum"):
        load_phase_model(tmp_path)


def test_rsmt_phase_on_a_clip_too_short_for_a_window(tmp_path, walk, capsys):
    clip = tmp_path / "short.bvh"
    write_bvh(clip, motion_to_bvh(walk[0].slice(0, 50)))
    assert main(["phase", str(clip), "--json", str(tmp_path / "s.json")]) == 0
    assert json.loads((tmp_path / "s.json").read_text())["frames"] == []
    assert "too few" in capsys.readouterr().out
    assert main(["phase", str(clip), "--plot", str(tmp_path / "s.png")]) == 2
    assert "no phase labels to plot" in capsys.readouterr().err
