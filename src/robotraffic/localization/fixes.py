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

from .elementwise import select

__all__ = [
    "FixResult", "circle_intersections", "two_range_fix", "range_jacobian", "ekf_gain", "ekf_range_step",
    "ekf_range_covariances", "ekf_range_update", "reset_fix", "ekf_two_ranges", "reset_two_ranges",
]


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


def range_jacobian(p, landmarks, ranges=None) -> np.ndarray:
    """Rows of H for ranges to k landmarks: the unit vectors (p − L_i)/‖p − L_i‖, shape (k, 2).

    ``ranges`` (k,): the ‖p − L_i‖ when already known (the same numbers, not recomputed).
    With the heading as a third state, H = [these rows, 0]. ``landmarks`` may carry leading
    axes, (..., k, 2) with ``ranges`` (..., k): a stack of Jacobians (..., k, 2), each the same
    numbers as its own call.
    """
    diff = np.asarray(p, dtype=float)[None, :2] - np.atleast_2d(np.asarray(landmarks, dtype=float))
    if ranges is None:
        ranges = np.linalg.norm(diff, axis=-1)
    return diff / np.asarray(ranges, dtype=float)[..., None]


def ekf_gain(cov: np.ndarray, h: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Kalman gain K = P Hᵀ (H P Hᵀ + R)⁻¹ (the one matrix form; solved, not inverted).

    Parameters
    ----------
    cov : (n, n)
        Prior covariance P.
    h : (k, n) or (m, k, n)
        Measurement Jacobian H, or a stack of m of them (m gains for the one prior, each the
        same numbers as its own call: numpy applies the same matrix product and LAPACK solve to
        every slice).
    r : (k, k)
        Measurement noise covariance R.

    Returns
    -------
    ndarray (n, k) or (m, n, k)
    """
    ht = np.swapaxes(h, -1, -2)
    s = h @ cov @ ht + r
    return np.swapaxes(np.linalg.solve(s, h @ cov), -1, -2)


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
    h = range_jacobian(p, lms)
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


def ekf_range_step(pose, cov, landmarks, ranges, sigma: float):
    """EKF update with ranges to k landmarks, returning the gain and Jacobian as well.

    h_i(x) = ‖p − L_i‖, H_i = [(x − L_ix)/h_i, (y − L_iy)/h_i, 0], R = σ² I;
    K = P Hᵀ (H P Hᵀ + R)⁻¹ (:func:`ekf_gain`), pose⁺ = pose + K (r − h),
    P⁺ = (I − KH) P (I − KH)ᵀ + K R Kᵀ (Joseph form, symmetric and positive for any gain).

    Parameters
    ----------
    pose : (3,)
    cov : (3, 3)
    landmarks : (k, 2)
    ranges : (k,)
    sigma : float
        Range standard deviation, metres.

    Returns
    -------
    (pose⁺ (3,), P⁺ (3, 3), K (3, k), H (k, 3))
    """
    pose = np.asarray(pose, dtype=float)
    cov = np.asarray(cov, dtype=float)
    lms = np.atleast_2d(np.asarray(landmarks, dtype=float))
    z = np.atleast_1d(np.asarray(ranges, dtype=float))
    pred = np.linalg.norm(pose[None, :2] - lms, axis=1)
    h = np.zeros((len(lms), 3))
    h[:, :2] = range_jacobian(pose, lms, pred)
    r = sigma**2 * np.eye(len(lms))
    gain = ekf_gain(cov, h, r)
    new_pose = pose + gain @ (z - pred)
    ikh = np.eye(3) - gain @ h
    new_cov = ikh @ cov @ ikh.T + gain @ r @ gain.T
    return new_pose, (new_cov + new_cov.T) / 2.0, gain, h


def ekf_range_covariances(pose, cov, landmarks, sigma: float):
    """:func:`ekf_range_step` for m alternative landmark sets at once: P⁺, K and H of each.

    The update the robot would make with landmarks[j] (k landmarks each), for every j: the same
    operations as :func:`ekf_range_step` in the same order, applied to stacks of matrices, so
    every slice is bit for bit the covariance, gain and Jacobian of its own call (tested). The
    pose update is left out (choosing the landmarks needs only the covariance).

    Parameters
    ----------
    pose : (3,)
    cov : (3, 3)
    landmarks : (m, k, 2)
    sigma : float
        Range standard deviation, metres.

    Returns
    -------
    (P⁺ (m, 3, 3), K (m, 3, k), H (m, k, 3))
    """
    pose = np.asarray(pose, dtype=float)
    cov = np.asarray(cov, dtype=float)
    lms = np.asarray(landmarks, dtype=float)
    m, k = lms.shape[:2]
    pred = np.linalg.norm(pose[None, None, :2] - lms, axis=-1)
    h = np.zeros((m, k, 3))
    h[..., :2] = range_jacobian(pose, lms, pred)
    r = sigma**2 * np.eye(k)
    gain = ekf_gain(cov, h, r)
    ikh = np.eye(3) - gain @ h
    new_cov = ikh @ cov @ np.swapaxes(ikh, -1, -2) + gain @ r @ np.swapaxes(gain, -1, -2)
    return (new_cov + np.swapaxes(new_cov, -1, -2)) / 2.0, gain, h


def ekf_range_update(pose, cov, landmarks, ranges, sigma: float) -> tuple[np.ndarray, np.ndarray]:
    """EKF update of pose (x, y, Φ) and covariance with ranges to k landmarks: (pose⁺, P⁺).

    See :func:`ekf_range_step` (the same update, which also returns K and H).
    """
    new_pose, new_cov, _, _ = ekf_range_step(pose, cov, landmarks, ranges, sigma)
    return new_pose, new_cov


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


# ---- the same two updates written entry by entry (the fleet's batched and compiled kernels) -------------------

def ekf_two_ranges(xx, xy, xf, yy, yf, ff, a, b, cx, dx, r1, r2):
    """The EKF update of :func:`ekf_gain` for two range rows, written out entry by entry.

    State (x, y, Φ) with covariance entries P = [[xx, xy, xf], [xy, yy, yf], [xf, yf, ff]];
    rows H = [[a, b, 0], [cx, dx, 0]], R = diag(r1, r2). With A = P Hᵀ (columns a1, a2),
    S = H A + R, K = A S⁻¹ (the 2 × 2 inverse in closed form), P⁺ = P − K Aᵀ (equal to the
    Joseph form for this optimal gain). A row that is not measured is (0, 0) with r = 1e12,
    which gives K = 0 for it; both rows so gives P⁺ = P exactly.

    Every argument may be a float or an array (elementwise, e.g. over robots); the same
    source is compiled by numba for the scalar kernel.

    Returns
    -------
    (kx1, kx2, ky1, ky2, kf1, kf2, xx⁺, xy⁺, xf⁺, yy⁺, yf⁺, ff⁺)
        The gain K = [[kx1, kx2], [ky1, ky2], [kf1, kf2]] and the posterior entries.
    """
    a1x, a1y, a1f = a * xx + b * xy, a * xy + b * yy, a * xf + b * yf
    a2x, a2y, a2f = cx * xx + dx * xy, cx * xy + dx * yy, cx * xf + dx * yf
    s00 = a1x * a + a1y * b + r1
    s11 = a2x * cx + a2y * dx + r2
    s01 = a1x * cx + a1y * dx
    inv_det = 1.0 / (s00 * s11 - s01 * s01)
    i00, i11, i01 = s11 * inv_det, s00 * inv_det, -s01 * inv_det
    kx1, kx2 = a1x * i00 + a2x * i01, a1x * i01 + a2x * i11
    ky1, ky2 = a1y * i00 + a2y * i01, a1y * i01 + a2y * i11
    kf1, kf2 = a1f * i00 + a2f * i01, a1f * i01 + a2f * i11
    nxx = xx - (kx1 * a1x + kx2 * a2x)
    nyy = yy - (ky1 * a1y + ky2 * a2y)
    nxy = xy - (kx1 * a1y + kx2 * a2y)
    nxf = xf - (kx1 * a1f + kx2 * a2f)
    nyf = yf - (ky1 * a1f + ky2 * a2f)
    nff = ff - (kf1 * a1f + kf2 * a2f)
    return kx1, kx2, ky1, ky2, kf1, kf2, nxx, nxy, nxf, nyy, nyf, nff


def reset_two_ranges(a, b, cx, dx, s2):
    """``fix: reset`` from two ranges, entry by entry: G = H⁻¹ and the fix covariance σ² G Gᵀ.

    H = [[a, b], [cx, dx]] (rows: unit vectors from the landmarks), s2 = σ². This is
    σ² (HᵀH)⁻¹ of :func:`two_range_fix`; the position error of the fix is G (n1, n2) for range
    errors n1, n2. Where det H = 0 the caller must not use the result (the divisor is then 1).

    Returns
    -------
    (g00, g01, g10, g11, xx, yy, xy)
    """
    dt = a * dx - b * cx
    safe = select(dt != 0.0, dt, 1.0)
    g00, g01, g10, g11 = dx / safe, -b / safe, -cx / safe, a / safe
    return (g00, g01, g10, g11, s2 * (g00 * g00 + g01 * g01), s2 * (g10 * g10 + g11 * g11),
            s2 * (g00 * g10 + g01 * g11))
