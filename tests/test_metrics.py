"""Metrics on cases with known answers."""

import numpy as np
import pytest

from rsmt.evaluation import metrics as M

rng = np.random.default_rng(0)


def test_identical_motion_scores_zero():
    pos = rng.normal(size=(4, 20, 5, 3))
    q = rng.normal(size=(4, 20, 5, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    mean, std = np.zeros((5, 3)), np.ones((5, 3))
    assert M.l2p(pos, pos, mean, std) == 0
    assert M.l2q(-q, q, np.zeros((5, 4)), np.ones((5, 4))) == pytest.approx(0, abs=1e-12)  # q and -q: same rotation
    assert M.npss(q.reshape(4, 20, -1), q.reshape(4, 20, -1)) == pytest.approx(0, abs=1e-12)


def test_constant_offset_gives_its_exact_l2p():
    gt = rng.normal(size=(3, 10, 4, 3))
    std = rng.uniform(0.5, 2.0, size=(4, 3))
    offset = np.array([1.0, -2.0, 0.5])
    expect = np.sqrt(((offset / std) ** 2).sum())
    assert M.l2p(gt + offset, gt, rng.normal(size=(4, 3)), std) == pytest.approx(expect)


def test_npss_of_time_shift_and_frequency_change():
    T = 40
    t = np.arange(T)
    base = np.cos(2 * np.pi * 4 * t / T)[None, :, None]  # 4 cycles in the window
    half_period = np.roll(base, 5, axis=1)  # cos -> -cos: same power spectrum
    assert M.npss(half_period, base) == pytest.approx(0, abs=1e-9)
    assert np.abs(half_period - base).max() > 1.9  # while the frames are far apart
    faster = np.cos(2 * np.pi * 8 * t / T)[None, :, None]
    assert M.npss(faster, base) > 0.1
    # power weighting: a window with no ground-truth power does not count
    flat = np.zeros_like(base)
    both = M.npss(np.concatenate([faster, flat + 1e-9]), np.concatenate([base, flat]))
    assert both == pytest.approx(M.npss(faster, base))
    assert M.npss_batch_mean(np.concatenate([faster, half_period]), np.concatenate([base, base]), batch=1) == \
        pytest.approx(M.npss(faster, base) / 2)


def test_lowest_foot_is_the_lower_foot_above_its_own_contact_height():
    pos = np.zeros((2, 5, 3, 3))
    pos[..., 1, 1], pos[..., 2, 1] = 4.0, 7.0  # two feet, 4 and 7 cm up
    assert M.lowest_foot(pos, [1, 2]) == pytest.approx(4.0)
    assert M.lowest_foot(pos, [1, 2], floor=np.array([3.0, 5.0])) == pytest.approx(1.0)  # each above its own
    pos[0, :, 2, 1] = -1.0  # a foot through the floor in one window
    assert M.lowest_foot(pos, [1, 2]) == pytest.approx((-1.0 + 4.0) / 2)


def test_the_floor_matched_skate_ignores_how_high_a_window_is_held():
    T = 11
    pos = np.zeros((2, T, 2, 3))
    pos[:, :, 0, 0] = np.arange(T)  # one foot slides 1 cm/frame; the other stays put, higher
    pos[:, :, 0, 1], pos[:, :, 1, 1] = 2.0, 6.0
    pos[1, :, 0, 1] = -0.5  # in the second window the sliding foot is under its contact height
    w = 2.0 - 2.0 ** (2.0 / M.SKATE_HEIGHT)
    assert M.foot_skate(pos, [0, 1]) == pytest.approx((10 * w + 10) / 20)  # 2 cm up, the slide barely counts
    floor = M.matched_floor(pos, [0, 1])
    assert floor.shape == (2, 1, 2) and floor[0].tolist() == [[2.0, 2.0]] and floor[1].tolist() == [[-0.5, -0.5]]
    assert M.matched_skate(pos, [0, 1]) == pytest.approx(1.0)  # on its own floor: a planted foot that slides
    for lift in (-3.0, 0.7, 5.0):  # a window lifted or sunk as a whole skates the same
        assert M.matched_skate(pos + [0.0, lift, 0.0], [0, 1]) == pytest.approx(1.0)
    f = np.array([0.5, 1.0])  # moved from each joint's own contact height
    assert M.matched_floor(pos, [0, 1], f)[0].tolist() == [[2.0, 2.5]]
    pos[0, :4, 0, 1] = 20.0  # a few frames with both feet up (a run's flight) do not move the median
    assert M.matched_floor(pos, [0, 1])[0].tolist() == [[2.0, 2.0]]


def test_foot_skate_of_a_sliding_foot():
    T, J = 11, 3
    pos = np.zeros((1, T, J, 3))
    pos[0, :, 1, 0] = np.arange(T)  # joint 1 slides 1 cm/frame on the floor
    assert M.foot_skate(pos, [1]) == pytest.approx(1.0)
    pos[0, :, 1, 1] = 1.25  # half-way up the fade: w = 2 − √2
    assert M.foot_skate(pos, [1]) == pytest.approx(2 - np.sqrt(2))
    assert M.foot_skate(pos, [1], floor=1.25) == pytest.approx(1.0)  # its own contact height
    pos[0, :, 1, 1] = 3.0  # lifted: no contact, no skate
    assert M.foot_skate(pos, [1]) == 0.0
    still = np.zeros((1, T, J, 3))
    assert M.foot_skate(still, [0, 1, 2]) == 0.0


def test_diversity_of_shifted_samples():
    a = rng.normal(size=(2, 6, 4, 3))
    samples = np.stack([a, a + 0.5, a])
    d = M.diversity(samples)
    assert d["rsmt"] == pytest.approx((0.25 + 0.25 + 0) / 3)
    assert d["apd"] == pytest.approx((2 * np.sqrt(6 * 4 * 3 * 0.25)) / 3)


def test_contact_height_and_skate_weight_are_one_definition_for_numpy_and_torch():
    """The benchmark's floor and the training's (rsmt.motion.contacts): the same numbers from arrays and tensors."""
    import torch

    from rsmt.motion.contacts import contact_height, skate_weight

    rng = np.random.default_rng(0)
    h = rng.normal(5.0, 2.0, (3, 40, 4))
    c = (rng.random((3, 40, 4)) > 0.4).astype(float)
    c[..., 3] = 0.0  # a joint never in contact: its lowest height
    want = [np.median(h[..., k][c[..., k] > 0.5]) for k in range(3)] + [h[..., 3].min()]
    assert np.allclose(contact_height(h, c), want)
    assert np.allclose(contact_height(torch.tensor(h), torch.tensor(c)).numpy(), want)
    x = np.array([-1.0, 0.0, 1.0, 2.5, 4.0])
    assert np.allclose(skate_weight(x), [1.0, 1.0, 2 - 2 ** 0.4, 0.0, 0.0])
    assert np.allclose(skate_weight(torch.tensor(x)).numpy(), skate_weight(x))
