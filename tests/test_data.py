"""Dataset sources, splits, features and the prepare cache, on committed real clips."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from rsmt.cli import main
from rsmt.data import features
from rsmt.data.cache import load_cache
from rsmt.data.clips import load_clip
from rsmt.data.prepare import prepare, time_rescale
from rsmt.data.sources import ClipSource, scan_100style, scan_bandai
from rsmt.errors import DataError
from rsmt.motion.contacts import speed_contacts
from rsmt.motion.spec import SkeletonSpec

DATA = Path(__file__).parent / "data"
CONTENTS = ["BR", "BW", "FR", "FW", "ID", "SR", "SW", "TR1", "TR2", "TR3"]


def make_100style_release(root: Path, styles: list[str], cut=(20, 460)) -> Path:
    """A 100STYLE-layout folder: <Style>/<Style>_FW.bvh from the two real takes, other contents NA."""
    takes = [DATA / "100style" / "Angry_FW.bvh", DATA / "100style" / "Elated_FW.bvh"]
    header = ["STYLE_NAME"] + [f"{c}_{e}" for c in CONTENTS for e in ("START", "STOP")]
    rows = [",".join(header)]
    for i, style in enumerate(styles):
        (root / style).mkdir(parents=True)
        shutil.copy(takes[i % 2], root / style / f"{style}_FW.bvh")
        vals = [str(v) if c == "FW" else "NA" for c in CONTENTS for v in cut]
        rows.append(",".join([style] + vals))
    (root / "Frame_Cuts.csv").write_text("\n".join(rows) + "\n")
    return root


def test_100style_layout_and_split(tmp_path):
    styles = [f"Style{i:02d}" for i in range(12)]
    root = make_100style_release(tmp_path / "100STYLE", styles)
    clips = scan_100style(root)
    assert [c.style for c in clips if c.split == "unseen"] == styles[2:]  # the last 10 styles are unseen
    assert {c.split for c in clips if c.style in styles[:2]} == {"train"}
    assert all(c.frames == (20, 460) and c.content == "FW" for c in clips)
    # long clips give their last 10% to test (threshold lowered: the committed takes are short)
    long = scan_100style(root, test_min_frames_30fps=100)
    train = [c for c in long if c.style == "Style00"]
    assert [c.split for c in train] == ["train", "test"]
    (a, b), (c, d) = train[0].frames, train[1].frames
    assert a == 20 and b == c and d == 460 and (d - c) == 2 * round(220 * 0.1)
    m, _ = load_clip(train[0], spec=SkeletonSpec.load("100style"), fps=30)
    assert m.fps == 30 and m.num_frames == (b - a) // 2 and m.skeleton.num_joints == 23


def test_100style_bad_layouts(tmp_path):
    with pytest.raises(DataError, match="Frame_Cuts.csv"):
        scan_100style(tmp_path)
    root = make_100style_release(tmp_path / "r", ["A", "B"])
    (root / "B" / "B_FW.bvh").unlink()
    with pytest.raises(DataError, match="missing"):
        scan_100style(root)


def test_bandai_split_is_deterministic_with_unseen_style(tmp_path):
    styles = ["active", "elderly", "normal", "youthful"]
    (tmp_path / "cfg").mkdir()
    (tmp_path / "cfg" / "style_label.txt").write_text("\n".join(f"dataset-2_{s}" for s in styles))
    (tmp_path / "cfg" / "content_label.txt").write_text("dataset-2_walk\ndataset-2_run\ndataset-2_wave-both-hands")
    for ci, content in enumerate(["walk", "run", "wave-both-hands"]):
        for si, style in enumerate(styles):
            for take in range(1, 13):
                stem = tmp_path / f"dataset-2_{content}_{style}_{take:03d}"
                stem.with_suffix(".bvh").write_text("")
                stem.with_suffix(".json").write_text(json.dumps({"content": ci, "style": si}))
    clips = scan_bandai(tmp_path)
    assert {c.content for c in clips} == {"walk", "run"}  # locomotion only by default
    assert {c.style for c in clips if c.split == "unseen"} == {"youthful"}
    assert all(c.split == "unseen" for c in clips if c.style == "youthful")
    test = sorted((c.content, c.style, c.extra["take"]) for c in clips if c.split == "test")
    assert test == sorted((c, s, 12) for c in ["walk", "run"] for s in styles[:3])  # last 10% of 12 takes = 1
    assert [c.split for c in scan_bandai(tmp_path)] == [c.split for c in clips]
    assert len(scan_bandai(tmp_path, contents=["wave-both-hands"])) == 48
    (tmp_path / "dataset-2_walk_active_001.json").write_text(json.dumps({"content": 1, "style": 0}))
    with pytest.raises(DataError, match="disagree"):
        scan_bandai(tmp_path)


def test_bandai_real_labels():
    clips = scan_bandai(DATA / "bandai")
    assert {(c.content, c.style) for c in clips} >= {("walk", "normal"), ("run", "normal"), ("walk-turn-left", "normal")}
    m, _ = load_clip(clips[0], spec=SkeletonSpec.load("bandai"), fps=30)
    assert m.skeleton.names[0] == "Hips" and m.skeleton.num_joints == 21 and m.fps == 30


def _walk(name="dataset-2_walk_normal_001"):
    spec = SkeletonSpec.load("bandai")
    return load_clip(ClipSource(DATA / "bandai" / f"{name}.bvh", name, "normal", "walk"), spec=spec, fps=30)


def test_foot_contacts_weights_and_real_gait():
    m, spec = _walk()
    J = m.skeleton.num_joints
    speeds = np.array([0.0, 0.25, 0.5, 0.75, 1.0, 2.0])
    pos = np.zeros((len(speeds) + 1, J, 3))
    pos[1:, :, 0] = np.cumsum(speeds)[:, None]
    w = speed_contacts(pos, spec.feet)
    assert np.allclose(w[:-1, 0], [1, 1, 1, 0.5, 0, 0]) and np.allclose(w[-1], w[-2])
    c = speed_contacts(m.positions(), spec.feet)
    left, right = c[:, :2].max(1) > 0.5, c[:, 2:].max(1) > 0.5  # heel or toe down
    assert 0.2 < left.mean() < 0.8 and 0.2 < right.mean() < 0.8
    assert (left | right).mean() > 0.9  # walking: some foot is (nearly) always on the ground
    assert (left & right).mean() < 0.6 and (~left & right).any() and (left & ~right).any()


def test_window_frame_faces_plus_z_and_centres_root():
    m, spec = _walk("dataset-2_walk-turn-left_normal_001")
    g_rot, g_pos = m.fk()
    win_p, win_q = g_pos[20:81], g_rot[20:81]
    theta, origin = features.window_frame(win_p, spec)
    p, q = features.to_window(win_p, win_q, theta, origin)
    f = spec.facing(p[features.WINDOW_REF_FRAME])
    assert np.allclose(f, [0, 0, 1], atol=1e-9)
    assert np.allclose(p[:, 0, [0, 2]].mean(0), 0, atol=1e-9)
    assert np.allclose(p[:, :, 1], win_p[:, :, 1])  # heights kept
    back_p, back_q = features.from_window(p, q, theta, origin)
    assert np.allclose(back_p, win_p) and np.allclose(np.abs((back_q * win_q).sum(-1)), 1)
    # torch gives the same frame
    import torch
    t_theta, t_origin = features.window_frame(torch.tensor(win_p), spec)
    assert np.allclose(t_theta.numpy(), theta) and np.allclose(t_origin.numpy(), origin)
    feats = features.pose_features(p, q, spec)
    P = len(spec.position_joints)
    assert feats["rel_pos"].shape == (61, P, 3) and feats["rot6d"].shape == (61, 21, 6)
    assert np.allclose(feats["velocity"][1:], p[1:, spec.position_joints] - p[:-1, spec.position_joints])


def test_time_rescale_bounds():
    m, _ = _walk()
    rng = np.random.default_rng(0)
    for _ in range(20):
        r = time_rescale(m, rng)
        factor = r.meta["rescale_factor"]
        assert 0.5 - 1e-3 <= factor <= 1.0 + 1e-3  # a long clip is sped up
        assert r.num_frames >= int(0.5 * (m.num_frames // 2 - 1))
        assert np.allclose(np.linalg.norm(r.rotations, axis=-1), 1)
    short = m.slice(0, 90)
    assert all(1.0 - 1e-3 <= time_rescale(short, rng).meta["rescale_factor"] <= 2.0 + 1e-3 for _ in range(10))


def test_prepare_bandai_cache_and_reuse(tmp_path, capsys):
    out = tmp_path / "cache"
    args = ["prepare", "--dataset", "bandai", "--root", str(DATA / "bandai"), "--out", str(out)]
    assert main(args) == 0
    first = capsys.readouterr().out
    assert "train" in first and "unseen" in first
    cache = load_cache(out)
    assert cache.meta["dataset"] == "bandai" and cache.fps == 30 and cache.skeleton.num_joints == 21
    aug = {c["augmentation"] for c in cache.clips}
    assert aug == {"none", "mirror", "rescale"}
    assert all(c["augmentation"] == "none" for c in cache.clips if c["split"] != "train")
    N = cache.arrays["positions"].shape[0]
    assert cache.arrays["contacts"].shape == (N, 4) and cache.arrays["clip_length"].sum() == N
    # a mirrored clip in the cache traces the original's reflected other foot
    i = next(k for k, c in enumerate(cache.clips) if c["augmentation"] == "mirror")
    j = next(k for k, c in enumerate(cache.clips) if c["name"] == cache.clips[i]["name"] and c["augmentation"] == "none")
    spec = cache.spec
    lf, rf = spec.left_feet[0], spec.right_feet[0]
    pm, po = cache.arrays["positions"][cache.clip_frames(i)], cache.arrays["positions"][cache.clip_frames(j)]
    assert np.abs(pm[:, lf] - po[:, rf] * [-1, 1, 1]).max() < 0.5
    # statistics exist and are finite
    assert all(np.isfinite(v).all() for v in cache.stats.values())
    assert cache.stats["rot6d_mean"].shape == (21, 6)
    # manifold windows: facing +Z at the reference frame
    w = cache.window_list("manifold")
    c, s = w[0]
    idx = cache.clip_frames(c).start + s + np.arange(61)
    p, _ = features.to_window(cache.arrays["positions"][idx].astype(np.float64),
                              cache.arrays["global_rotations"][idx].astype(np.float64),
                              cache.windows["manifold_theta"][0], cache.windows["manifold_origin"][0])
    assert np.allclose(spec.facing(p[features.WINDOW_REF_FRAME]), [0, 0, 1], atol=1e-4)
    # unchanged sources: reused; --force rebuilds
    assert main(args) == 0
    assert "up to date" in capsys.readouterr().out
    assert main(args + ["--force"]) == 0
    assert "up to date" not in capsys.readouterr().out
    # a damaged cache file is not trusted: loading names it, prepare rebuilds
    with open(out / "windows.npz", "r+b") as f:
        f.truncate(100)
    with pytest.raises(DataError, match="windows.npz"):
        load_cache(out)
    assert main(args) == 0
    assert "up to date" not in capsys.readouterr().out
    assert load_cache(out).meta["counts"] == cache.meta["counts"]


def test_prepare_100style_and_bad_roots(tmp_path, capsys):
    root = make_100style_release(tmp_path / "100STYLE", ["Angry", "Elated"])
    summary = prepare("100style", root, tmp_path / "c", workers=1)
    assert "100style" in summary
    cache = load_cache(tmp_path / "c")
    assert cache.skeleton.num_joints == 23 and cache.meta["counts"]["train"]["originals"] == 2
    assert main(["prepare", "--dataset", "100style", "--root", str(tmp_path / "nope"), "--out", str(tmp_path / "x")]) == 2
    assert main(["prepare", "--dataset", "bandai", "--root", str(root), "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 2 and "Traceback" not in err
