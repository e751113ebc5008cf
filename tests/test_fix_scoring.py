"""The batched landmark-pair scoring against the one-pair-at-a-time EKF steps it replaces.

``best_update`` scores every visible pair with one stacked EKF update
(:func:`ekf_range_covariances`) instead of one :func:`ekf_range_step` per pair. The stacked
form applies the same matrix products and LAPACK solve to every slice, so the tests demand
bit-for-bit equality (``==``, not a tolerance) against an independent loop over pairs.
"""

import itertools
import math

import numpy as np
import pytest

from robotraffic.localization import Visibility, across_sigma, best_update
from robotraffic.localization.fixes import ekf_gain, ekf_range_covariances, ekf_range_step
from robotraffic.localization.landmarks import across_sigmas


def best_update_one_at_a_time(pose, cov, heading, vis, sigma, max_pairs=45):
    """The scoring before batching (fix: ekf): one EKF step and one σ across per pair."""
    idx = vis.visible(pose[:2])
    if len(idx) == 0:
        return cov, (), None
    best = None
    pairs = list(itertools.combinations(idx[:10], 2))[:max_pairs] if len(idx) >= 2 else [(idx[0],)]
    for pair in pairs:
        lms = vis.landmarks[list(pair)]
        ranges = np.linalg.norm(lms - pose[:2], axis=1)
        _, new, gain, h = ekf_range_step(pose, cov, lms, ranges, sigma)
        score = across_sigma(new, heading)
        if best is None or score < best[0] - 1e-15:
            best = (score, new, tuple(int(i) for i in pair), (gain, h))
    return best[1], best[2], best[3]


def random_cov(rng):
    a = rng.standard_normal((3, 3)) * rng.uniform(1e-3, 0.3)
    return a @ a.T + np.diag(rng.uniform(0, 1e-4, 3)) * rng.integers(0, 2)


def test_stacked_gain_and_update_equal_each_pairs_own_step_bit_for_bit():
    rng = np.random.default_rng(5)
    n_slices = 0
    for _ in range(300):
        pose = np.array([*rng.uniform(0, 30, 2), rng.uniform(-4, 4)])
        cov = random_cov(rng)
        k = int(rng.integers(1, 4))
        m = int(rng.integers(1, 46))
        lms = rng.uniform(0, 30, (m, k, 2))
        sigma = float(rng.uniform(0.005, 0.5))
        covs, gains, hs = ekf_range_covariances(pose, cov, lms, sigma)
        assert covs.shape == (m, 3, 3) and gains.shape == (m, 3, k) and hs.shape == (m, k, 3)
        heading = float(rng.uniform(-4, 4))
        scores = across_sigmas(covs, heading)
        for j in range(m):
            ranges = np.linalg.norm(lms[j] - pose[:2], axis=1)
            _, new, gain, h = ekf_range_step(pose, cov, lms[j], ranges, sigma)
            assert np.array_equal(covs[j], new) and np.array_equal(gains[j], gain) and np.array_equal(hs[j], h)
            assert np.array_equal(ekf_gain(cov, hs, sigma**2 * np.eye(k))[j], gain)
            assert scores[j] == across_sigma(new, heading)
            n_slices += 1
    assert n_slices > 3000


@pytest.mark.parametrize("layout", ["random", "grid"])
def test_best_update_equals_the_one_pair_at_a_time_version(layout):
    """Random and grid-regular landmarks (the grid gives exact ties, settled by the 1e-15 rule)."""
    rng = np.random.default_rng(17 if layout == "random" else 18)
    if layout == "random":
        lms = rng.uniform(0, 40, (14, 2))
    else:
        lms = np.array([[x, y] for x in range(0, 41, 8) for y in range(0, 41, 8)], dtype=float)
    obstacles = [[[12, 12], [16, 12], [16, 16], [12, 16]], [[25, 5], [30, 5], [30, 9], [25, 9]]]
    vis = Visibility(lms, obstacles, max_range=18.0)
    seen = {0: 0, 1: 0, 2: 0}
    ties = 0
    for trial in range(400):
        if layout == "grid" and trial % 2:  # on the grid's symmetry lines: mirror pairs tie exactly
            xy = rng.integers(0, 5, 2) * 8.0 + 4.0  # a cell centre: no pair symmetric in both lines is any good
        else:
            xy = rng.uniform(-25, 65, 2)
        heading = float(rng.choice([0.0, math.pi / 2, math.pi, rng.uniform(-4, 4)]))
        pose = np.array([*xy, heading])
        cov = random_cov(rng)
        if layout == "grid" and trial % 2:  # a mirror-symmetric prior: diagonal
            heading = float(rng.choice([0.0, math.pi / 2]))
            pose[2] = heading
            cov = np.diag(rng.uniform(1e-4, 1e-2, 3))
        sigma = float(rng.uniform(0.01, 0.2))
        max_pairs = int(rng.choice([45, 3]))
        got = best_update(pose, cov, heading, vis, sigma, "ekf", max_pairs)
        want = best_update_one_at_a_time(pose, cov, heading, vis, sigma, max_pairs)
        assert got[1] == want[1]
        assert np.array_equal(got[0], want[0])
        if want[2] is None:
            assert got[2] is None
        else:
            assert np.array_equal(got[2][0], want[2][0]) and np.array_equal(got[2][1], want[2][1])
            # the same memory layout too (later products on them then take the same BLAS path)
            assert got[2][0].strides == want[2][0].strides and got[0].strides == want[0].strides
        seen[min(len(got[1]), 2)] += 1
        idx = vis.visible(xy)[:10]
        if len(idx) > 2:
            pairs = list(itertools.combinations(idx, 2))[:max_pairs]
            covs = ekf_range_covariances(pose, cov, lms[np.array(pairs)], sigma)[0]
            s = np.sort(across_sigmas(covs, heading))
            ties += bool(s[1] - s[0] <= 1e-15)
    assert seen[2] > 100 and seen[1] > 5 and seen[0] > 5
    if layout == "grid":
        assert ties > 20  # the tie rule is exercised
