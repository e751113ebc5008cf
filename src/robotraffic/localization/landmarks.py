"""Landmark visibility and selection (§3.2, §3.3).

A landmark is visible from a position when it is within ``max_range`` and the line of sight
does not pass through the interior of an obstacle polygon (touching a polygon, as a landmark
on an obstacle's corner does, is allowed). Of the visible landmarks the robot measures the
*pair* whose fix leaves the smallest across-track standard deviation; with one visible it
makes a single-range update; with none it keeps dead reckoning.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import shapely
from shapely import prepared
from shapely.geometry import LineString, Polygon

from .fixes import ekf_range_covariances, ekf_range_step, range_jacobian, reset_fix, two_range_fix

__all__ = ["Visibility", "across_sigma", "across_sigmas", "best_update"]


class Visibility:
    """Line-of-sight tests against obstacle polygons, with prepared geometries."""

    def __init__(self, landmarks: np.ndarray, obstacles: list, max_range: float):
        self.landmarks = np.asarray(landmarks, dtype=float).reshape(-1, 2)
        self.max_range = max_range
        self.polys = [Polygon(p) for p in obstacles]
        self._prep = [prepared.prep(p) for p in self.polys]

    def visible(self, p) -> np.ndarray:
        """Indices of the landmarks visible from position p, nearest first."""
        p = np.asarray(p, dtype=float)
        if len(self.landmarks) == 0:
            return np.zeros(0, dtype=np.int64)
        dist = np.linalg.norm(self.landmarks - p, axis=1)
        out = []
        for i in np.argsort(dist, kind="stable"):
            if dist[i] > self.max_range or dist[i] < 1e-9:
                continue
            if self.polys:
                line = LineString([tuple(p), tuple(self.landmarks[i])])
                blocked = False
                for poly, prep in zip(self.polys, self._prep):
                    if prep.intersects(line) and not line.touches(poly):
                        blocked = True
                        break
                if blocked:
                    continue
            out.append(int(i))
        return np.array(out, dtype=np.int64)

    def visible_matrix(self, pts: np.ndarray) -> np.ndarray:
        """Boolean (n, m): landmark j visible from point i (vectorised with shapely 2)."""
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        lms = self.landmarks
        dist = np.linalg.norm(pts[:, None, :] - lms[None, :, :], axis=2)
        vis = (dist <= self.max_range) & (dist > 1e-9)
        if self.polys and vis.any():
            ii, jj = np.nonzero(vis)
            coords = np.stack([pts[ii], lms[jj]], axis=1)
            lines = shapely.linestrings(coords)
            blocked = np.zeros(len(ii), dtype=bool)
            for poly in self.polys:
                blocked |= shapely.intersects(lines, poly) & ~shapely.touches(lines, poly)
            vis[ii[blocked], jj[blocked]] = False
        return vis


def across_sigma(cov: np.ndarray, heading: float) -> float:
    """σ perpendicular to the course: √(nᵀ P_xy n), n = (−sin Φ, cos Φ)."""
    n = np.array([-math.sin(heading), math.cos(heading)])
    return math.sqrt(max(float(n @ cov[:2, :2] @ n), 0.0))


def across_sigmas(covs: np.ndarray, heading: float) -> np.ndarray:
    """:func:`across_sigma` of a stack of covariances (m, n, n) → (m,), bit for bit each one's.

    The same products in the same order: nᵀ P_xy per slice, then that row times n.
    """
    n = np.array([-math.sin(heading), math.cos(heading)])
    q = n @ np.asarray(covs)[:, :2, :2]
    return np.sqrt(np.maximum((q[:, None, :] @ n)[:, 0], 0.0))


def along_sigma(cov: np.ndarray, heading: float) -> float:
    """σ along the course: √(tᵀ P_xy t), t = (cos Φ, sin Φ)."""
    t = np.array([math.cos(heading), math.sin(heading)])
    return math.sqrt(max(float(t @ cov[:2, :2] @ t), 0.0))


def best_update(pose: np.ndarray, cov: np.ndarray, heading: float, vis: Visibility, sigma: float,
                fix: str = "ekf", max_pairs: int = 45):
    """The measurement the robot makes: the visible pair with the smallest across σ after it.

    Of the visible landmarks (nearest first) the pairs of the ten nearest are scored, at most
    ``max_pairs``, in ``itertools.combinations`` order; the first pair whose σ across is more
    than 1e-15 m below the best before it wins. With ``fix="ekf"`` all pairs are updated at
    once (:func:`~robotraffic.localization.fixes.ekf_range_covariances`, each the numbers of
    its own EKF step); ``fix="reset"`` solves pair by pair and skips degenerate pairs.

    Returns
    -------
    (cov_after, landmarks_used, jacobian)
        ``landmarks_used`` is a tuple of landmark indices (empty: no fix). ``jacobian`` is the
        pair (K, H) of the update for error propagation, or ("reset", H⁻¹) for a reset, or None.
    """
    idx = vis.visible(pose[:2])
    if len(idx) == 0:
        return cov, (), None
    best = None
    pairs = list(itertools.combinations(idx[:10], 2))[:max_pairs] if len(idx) >= 2 else [(idx[0],)]
    if fix != "reset" or len(pairs[0]) == 1:
        # every pair's EKF update at once (the same numbers as one ekf_range_step each), then the
        # first pair in order whose σ across is more than 1e-15 below the best so far
        covs, gains, hs = ekf_range_covariances(pose, cov, vis.landmarks[np.array(pairs)], sigma)
        scores = across_sigmas(covs, heading).tolist()
        k = 0
        for j in range(1, len(scores)):
            if scores[j] < scores[k] - 1e-15:
                k = j
        return covs[k], tuple(int(i) for i in pairs[k]), (gains[k], hs[k])
    for pair in pairs:  # fix: reset, one pair at a time (degenerate pairs give no fix)
        lms = vis.landmarks[list(pair)]
        ranges = np.linalg.norm(lms - pose[:2], axis=1)
        res = two_range_fix(lms[0], lms[1], ranges[0], ranges[1], sigma, near=pose[:2])
        if not res.ok:
            continue
        _, new = reset_fix(pose, cov, res)
        jac = ("reset", np.linalg.inv(range_jacobian(pose, lms, ranges)))
        score = across_sigma(new, heading)
        if best is None or score < best[0] - 1e-15:
            best = (score, new, tuple(int(i) for i in pair), jac)
    if best is None:  # only degenerate pairs: fall back to the nearest landmark alone
        lm = vis.landmarks[[idx[0]]]
        rng = np.linalg.norm(lm - pose[:2], axis=1)
        _, new, gain, h = ekf_range_step(pose, cov, lm, rng, sigma)
        return new, (int(idx[0]),), (gain, h)
    return best[1], best[2], best[3]
