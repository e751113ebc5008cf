"""Absolute position fixes from ranges to point landmarks (paper §3.2) and EKF fusion.

Two ranges r1, r2 (Gaussian, distance-independent σ) to landmarks L1, L2 put the robot on
both circles; the two intersections are the candidate positions and the one nearer to the
prior is taken. To first order the fix covariance is σ² (HᵀH)⁻¹, H the rows of unit vectors
from the landmarks to the position, and GDOP = √trace((HᵀH)⁻¹) = √2 / |sin γ| with γ the
angle between the two lines of sight. Tangent or disjoint circles and landmarks on one line
with the robot (sin γ = 0) give no fix.

The paper's own construction ("four intersection points with a given worst-case error",
``method="annulus"``) intersects the circles of radii r ± kσ and fits the covariance to the
four corners: Σ (C − p)(C − p)ᵀ / (4k²), equal to σ²(HᵀH)⁻¹ to first order.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["FixResult", "circle_intersections", "two_range_fix", "ekf_range_update", "reset_fix"]


@dataclass(frozen=True)
class FixResult:
    """Outcome of a two-range fix.

    ``position`` is always shape (2,): the chosen intersection, or NaN when the circles do not
    meet. Where there is no usable fix (``ok`` False, see ``reason``) ``gdop`` is inf and
    ``covariance`` is a 2 × 2 array of inf.
    """

    position: np.ndarray
    solutions: np.ndarray  # (0, 2) or (2, 2)
    covariance: np.ndarray
    gdop: float
    reason: str = ""

    @property
    def ok(self) -> bool:
        return not self.reason


def circle_intersections(c1, r1: float, c2, r2: float, tol: float = 1e-12) -> np.ndarray:
    """Intersection points of two circles, shape (2, 2) (a tangent point twice), or (0, 2)."""
    c1 = np.asarray(c1, dtype=float)
    c2 = np.asarray(c2, dtype=float)
    dv = c2 - c1
    dist = math.hypot(dv[0], dv[1])
    if dist <= tol or dist > r1 + r2 + tol or dist < abs(r1 - r2) - tol:
        return np.zeros((0, 2))
    a = (r1 * r1 - r2 * r2 + dist * dist) / (2 * dist)
    h = math.sqrt(max(r1 * r1 - a * a, 0.0))
    base = c1 + a * dv / dist
    perp = np.array([-dv[1], dv[0]]) / dist
    return np.array([base + h * perp, base - h * perp])


def _geometry(p, landmarks) -> np.ndarray:
    diff = np.asarray(p, dtype=float)[None, :] - np.asarray(landmarks, dtype=float)
    return diff / np.linalg.norm(diff, axis=1)[:, None]


def two_range_fix(landmark1, landmark2, r1: float, r2: float, sigma: float, near=None, *,
                  method: str = "linear", k: float = 3.0, min_sin: float = 1e-6) -> FixResult:
    """Position from two ranges, with its covariance and GDOP.

    Parameters
    ----------
    landmark1, landmark2 : (2,)
        Landmark positions, metres.
    r1, r2 : float
        Measured ranges, metres.
    sigma : float
        Range standard deviation, metres.
    near : (2,), optional
        Prior position; the intersection nearer to it is chosen (default: the first).
    method : {"linear", "annulus"}
        Covariance by σ²(HᵀH)⁻¹, or by the paper's four-corner fit with ranges r ± kσ.

    Returns
    -------
    FixResult
        ``gdop`` is inf and ``position`` None where there is no fix.
    """
    sols = circle_intersections(landmark1, r1, landmark2, r2)
    no_cov = np.full((2, 2), math.inf)
    if len(sols) == 0:
        return FixResult(np.full(2, math.nan), sols, no_cov, math.inf, "circles do not intersect")
    if near is not None:
        near = np.asarray(near, dtype=float)
        sols = sols[np.argsort(np.linalg.norm(sols - near, axis=1), kind="stable")]
    p = sols[0]
    lms = np.array([landmark1, landmark2], dtype=float)
    if np.any(np.linalg.norm(p - lms, axis=1) < 1e-12):
        return FixResult(p, sols, no_cov, math.inf, "robot at a landmark")
    h = _geometry(p, lms)
    sin_g = abs(h[0, 0] * h[1, 1] - h[0, 1] * h[1, 0])
    if sin_g < min_sin:
        reason = "circles are tangent" if np.allclose(sols[0], sols[1]) else "landmarks in line with the robot"
        return FixResult(p, sols, no_cov, math.inf, reason)
    info_inv = np.linalg.inv(h.T @ h)
    gdop = math.sqrt(float(np.trace(info_inv)))
    if method == "linear":
        cov = sigma**2 * info_inv
    elif method == "annulus":
        corners = []
        for da in (-k * sigma, k * sigma):
            for db in (-k * sigma, k * sigma):
                cs = circle_intersections(landmark1, r1 + da, landmark2, r2 + db)
                if len(cs) == 0:
                    return FixResult(p, sols, no_cov, math.inf, "an annulus corner does not exist")
                corners.append(cs[np.argmin(np.linalg.norm(cs - p, axis=1))])
        dev = np.array(corners) - p
        cov = dev.T @ dev / (4.0 * k * k)
    else:
        raise ValueError(f"unknown fix method {method!r}")
    return FixResult(p, sols, cov, gdop)


def ekf_range_update(pose, cov, landmarks, ranges, sigma: float) -> tuple[np.ndarray, np.ndarray]:
    """EKF update of pose (x, y, Φ) and covariance with ranges to k landmarks.

    h_i(x) = ‖p − L_i‖, H_i = [(x − L_ix)/h_i, (y − L_iy)/h_i, 0], R = σ² I;
    K = P Hᵀ (H P Hᵀ + R)⁻¹, pose⁺ = pose + K (r − h), P⁺ = (I − KH) P (I − KH)ᵀ + K R Kᵀ
    (Joseph form, symmetric and positive for any gain).

    Parameters
    ----------
    pose : (3,)
    cov : (3, 3)
    landmarks : (k, 2)
    ranges : (k,)
    sigma : float
        Range standard deviation, metres.
    """
    pose = np.asarray(pose, dtype=float)
    cov = np.asarray(cov, dtype=float)
    lms = np.atleast_2d(np.asarray(landmarks, dtype=float))
    z = np.atleast_1d(np.asarray(ranges, dtype=float))
    diff = pose[None, :2] - lms
    pred = np.linalg.norm(diff, axis=1)
    h = np.zeros((len(lms), 3))
    h[:, :2] = diff / pred[:, None]
    r = sigma**2 * np.eye(len(lms))
    s = h @ cov @ h.T + r
    gain = np.linalg.solve(s, h @ cov).T
    new_pose = pose + gain @ (z - pred)
    ikh = np.eye(3) - gain @ h
    new_cov = ikh @ cov @ ikh.T + gain @ r @ gain.T
    return new_pose, (new_cov + new_cov.T) / 2.0


def reset_fix(pose, cov, fix: FixResult) -> tuple[np.ndarray, np.ndarray]:
    """``fix: reset`` (§3.2): position and its covariance replaced by the fix; heading kept.

    The correlation between position and heading is dropped (the fix is independent of the
    odometry).
    """
    new_pose = np.array(pose, dtype=float)
    new_pose[:2] = fix.position
    new_cov = np.zeros((3, 3))
    new_cov[:2, :2] = fix.covariance
    new_cov[2, 2] = np.asarray(cov)[2, 2]
    return new_pose, new_cov
