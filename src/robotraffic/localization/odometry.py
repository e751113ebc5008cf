"""Dead reckoning of a differential-drive robot (paper §3.1) and its error covariance.

Encoder pulses N_L, N_R give wheel travel ΔW = c·N with the conversion factor
c = π D / (g · pulses) [m/pulse]; the centre moves ΔR = (ΔW_L + ΔW_R)/2 and turns
ΔΦ = (ΔW_R − ΔW_L)/d (d: wheel base, m). The pose update of the paper uses the *new*
heading::

    Φ_i = Φ_{i-1} + ΔΦ_i,   x_i = x_{i-1} + ΔR_i cos Φ_i,   y_i = y_{i-1} + ΔR_i sin Φ_i.

Errors (Borenstein; Chong & Kleeman): systematic — the wheel-diameter ratio E_d = D_R/D_L
(with mean diameter D kept: D_L = 2D/(E_d + 1), D_R = 2D/(1/E_d + 1)) and the wheel-base
ratio E_b = d_actual/d_nominal — act on the *true* motion while the robot integrates with
nominal values; non-systematic — each wheel's travel has variance k·|ΔW| (k in m²/m).

Covariance propagation (``error_model: odometry``): with F = ∂pose'/∂pose and
G = ∂pose'/∂(ΔW_R, ΔW_L) of the update above, P' = F P Fᵀ + G diag(k_R|ΔW_R|, k_L|ΔW_L|) Gᵀ.
On a straight run of length s this gives, to first order, with q = (k_L + k_R)/d²::

    var(across) = q s³/3,  cov(across, Φ) = q s²/2,  var Φ = q s,  var(along) = (k_L + k_R) s/4.

Limits of the model: it is first order. Along a long run the heading error makes the true
along-track error smaller than the straight-line value by a term of order s·varΦ, and the
across-track error larger; a Monte Carlo of 10 m with k = 1e-4 m, d = 0.5 m shows the
first-order along-track variance off by a factor of about 2 (see docs/localization.md).
"""

from __future__ import annotations

import math

import numpy as np

from .elementwise import select

__all__ = [
    "conversion_factor",
    "integrate_odometry",
    "wheel_diameters",
    "odometry_jacobians",
    "propagate_covariance",
    "straight_covariance",
    "straight_terms",
    "turn_covariance",
    "paper_growth",
    "straight_step",
    "paper_step",
]


def conversion_factor(wheel_diameter: float, gear_ratio: float, encoder_pulses: int) -> float:
    """c = π D / (g · pulses): metres of wheel travel per encoder pulse."""
    return math.pi * wheel_diameter / (gear_ratio * encoder_pulses)


def wheel_diameters(wheel_diameter: float, diameter_ratio: float) -> tuple[float, float]:
    """(D_L, D_R) with E_d = D_R/D_L and the mean (D_L + D_R)/2 = D (Borenstein's UMBmark)."""
    d_l = 2.0 * wheel_diameter / (diameter_ratio + 1.0)
    d_r = 2.0 * wheel_diameter / (1.0 / diameter_ratio + 1.0)
    return d_l, d_r


def integrate_odometry(
    pose0,
    n_left,
    n_right,
    *,
    wheel_diameter: float,
    gear_ratio: float,
    encoder_pulses: int,
    wheel_base: float,
    diameter_ratio: float = 1.0,
    wheel_base_ratio: float = 1.0,
) -> np.ndarray:
    """Poses (x, y, Φ) from encoder pulse counts per step, by the paper's update.

    Parameters
    ----------
    pose0 : array (3,)
        Start pose: metres, metres, radians.
    n_left, n_right : array (N,)
        Pulses counted per step by the left and right encoders.
    diameter_ratio, wheel_base_ratio : float
        Borenstein's E_d and E_b of the *actual* robot; 1 means the nominal geometry (the
        robot's own estimate). Use them to get the true path of a robot with systematic errors.

    Returns
    -------
    ndarray (N + 1, 3)
        Poses after 0..N steps.

    Examples
    --------
    >>> p = integrate_odometry([0, 0, 0], [2048] * 4, [2048] * 4, wheel_diameter=0.15,
    ...                        gear_ratio=1.0, encoder_pulses=2048, wheel_base=0.5)
    >>> round(float(p[-1, 0]), 6)   # four wheel turns: 4 π D
    1.884956
    """
    n_left = np.asarray(n_left, dtype=float)
    n_right = np.asarray(n_right, dtype=float)
    c = conversion_factor(1.0, gear_ratio, encoder_pulses)  # per metre of diameter
    d_l, d_r = wheel_diameters(wheel_diameter, diameter_ratio)
    dwl = c * d_l * n_left
    dwr = c * d_r * n_right
    dr = (dwl + dwr) / 2.0
    dphi = (dwr - dwl) / (wheel_base * wheel_base_ratio)
    out = np.empty((len(n_left) + 1, 3))
    out[0] = pose0
    phi = float(pose0[2]) + np.cumsum(dphi)
    out[1:, 2] = phi
    out[1:, 0] = float(pose0[0]) + np.cumsum(dr * np.cos(phi))
    out[1:, 1] = float(pose0[1]) + np.cumsum(dr * np.sin(phi))
    return out


def odometry_jacobians(poses: np.ndarray, *, wheel_base: float):
    """Jacobians of the paper's pose update for each step between consecutive poses.

    With ΔR = (ΔW_R + ΔW_L)/2, ΔΦ = (ΔW_R − ΔW_L)/d and the new heading Φ (c = cos Φ, s = sin Φ)::

        F = ∂pose'/∂pose = [[1, 0, −ΔR s], [0, 1, ΔR c], [0, 0, 1]],
        G = ∂pose'/∂(ΔW_R, ΔW_L) = [[c/2 − ΔR s/d, c/2 + ΔR s/d], [s/2 + ΔR c/d, s/2 − ΔR c/d], [1/d, −1/d]].

    The wheel travels are recovered from the poses: ΔR = Δxy · (c, s), ΔW_R,L = ΔR ± ΔΦ d/2.

    Parameters
    ----------
    poses : (N + 1, 3)
        Poses (x, y, Φ), metres and radians.

    Returns
    -------
    (F (N, 3, 3), G (N, 3, 2), ΔW_R (N,), ΔW_L (N,))
    """
    poses = np.asarray(poses, dtype=float)
    d = wheel_base
    dphi = np.diff(poses[:, 2])
    dxy = np.diff(poses[:, :2], axis=0)
    phi = poses[1:, 2]
    dr = dxy[:, 0] * np.cos(phi) + dxy[:, 1] * np.sin(phi)
    dwr = dr + dphi * d / 2.0
    dwl = dr - dphi * d / 2.0
    c, s = np.cos(phi), np.sin(phi)
    n = len(dr)
    f = np.zeros((n, 3, 3))
    f[:, 0, 0] = f[:, 1, 1] = f[:, 2, 2] = 1.0
    f[:, 0, 2] = -dr * s
    f[:, 1, 2] = dr * c
    g = np.empty((n, 3, 2))
    g[:, 0, 0] = c / 2 - dr * s / d
    g[:, 0, 1] = c / 2 + dr * s / d
    g[:, 1, 0] = s / 2 + dr * c / d
    g[:, 1, 1] = s / 2 - dr * c / d
    g[:, 2, 0] = 1.0 / d
    g[:, 2, 1] = -1.0 / d
    return f, g, dwr, dwl


def propagate_covariance(
    cov0: np.ndarray,
    poses: np.ndarray,
    *,
    wheel_base: float,
    k_left: float,
    k_right: float,
) -> np.ndarray:
    """Covariances along a dead-reckoned run, P_i = F P_{i-1} Fᵀ + G Q Gᵀ (first order).

    Parameters
    ----------
    cov0 : (3, 3)
        Covariance at ``poses[0]``.
    poses : (N + 1, 3)
        Estimated poses (x, y, Φ); wheel travels are recovered from consecutive poses.

    Returns
    -------
    ndarray (N + 1, 3, 3)
    """
    f, g, dwr, dwl = odometry_jacobians(poses, wheel_base=wheel_base)
    n = len(dwr)
    qn = np.zeros((n, 2, 2))
    qn[:, 0, 0] = k_right * np.abs(dwr)
    qn[:, 1, 1] = k_left * np.abs(dwl)
    noise = g @ qn @ g.transpose(0, 2, 1)
    out = np.empty((n + 1, 3, 3))
    out[0] = cov0
    p = np.array(cov0, dtype=float)
    for i in range(n):
        fi = f[i]
        p = fi @ p @ fi.T + noise[i]
        out[i + 1] = p
    return out


def straight_covariance(cov0: np.ndarray, heading: float, length, *, wheel_base: float,
                        k_left: float, k_right: float) -> np.ndarray:
    """Closed-form covariance after driving ``length`` metres straight on ``heading``.

    The continuum limit of :func:`propagate_covariance` on a straight run: P = F P0 Fᵀ + R Q Rᵀ
    with F = [[1, 0, −s sinΦ], [0, 1, s cosΦ], [0, 0, 1]], R the rotation by Φ and, in the
    robot frame (along u, across v, heading Φ), with a = (k_L + k_R)/4, b = (k_R − k_L)/(2d),
    q = (k_L + k_R)/d²::

        var u = a s, cov(u, v) = b s²/2, cov(u, Φ) = b s,
        var v = q s³/3, cov(v, Φ) = q s²/2, var Φ = q s.

    ``length`` may be an array; the result then has shape (len, 3, 3).
    """
    f, added = straight_terms(heading, length, wheel_base=wheel_base, k_left=k_left, k_right=k_right)
    out = f @ np.asarray(cov0, dtype=float) @ f.transpose(0, 2, 1) + added
    return out if np.ndim(length) else out[0]


def straight_terms(heading: float, length, *, wheel_base: float, k_left: float,
                   k_right: float) -> tuple[np.ndarray, np.ndarray]:
    """The two parts of :func:`straight_covariance`: F (m, 3, 3) and the added noise R Q Rᵀ (m, 3, 3).

    P = F P0 Fᵀ + R Q Rᵀ, m = the number of lengths (1 for a scalar). A path study that drives
    many equal steps on one heading computes them once (the same numbers as each call).
    """
    s = np.atleast_1d(np.asarray(length, dtype=float))
    d = wheel_base
    a = (k_left + k_right) / 4.0
    b = (k_right - k_left) / (2.0 * d)
    q = (k_left + k_right) / d**2
    qr = np.zeros((len(s), 3, 3))
    qr[:, 0, 0] = a * s
    qr[:, 0, 1] = qr[:, 1, 0] = b * s**2 / 2
    qr[:, 0, 2] = qr[:, 2, 0] = b * s
    qr[:, 1, 1] = q * s**3 / 3
    qr[:, 1, 2] = qr[:, 2, 1] = q * s**2 / 2
    qr[:, 2, 2] = q * s
    c, sn = math.cos(heading), math.sin(heading)
    rot = np.array([[c, -sn, 0.0], [sn, c, 0.0], [0.0, 0.0, 1.0]])
    f = np.zeros((len(s), 3, 3))
    f[:, 0, 0] = f[:, 1, 1] = f[:, 2, 2] = 1.0
    f[:, 0, 2] = -s * sn
    f[:, 1, 2] = s * c
    return f, rot @ qr @ rot.T


def turn_covariance(cov: np.ndarray, angle: float, *, wheel_base: float, k_left: float, k_right: float) -> np.ndarray:
    """Turning on the spot by ``angle`` radians: each wheel travels |angle|·d/2, so var Φ
    grows by (k_L + k_R)|angle|/(2d)."""
    out = np.array(cov, dtype=float)
    out[2, 2] += (k_left + k_right) * abs(angle) / (2.0 * wheel_base)
    return out


def paper_growth(cov_fix: np.ndarray, distance, *, k_left: float, k_right: float, wheel_base: float) -> np.ndarray:
    """The paper's model (§3.1): the ellipse shape of the last fix is kept and its standard
    deviation grows in proportion to the distance travelled.

    σ(s) = σ_fix + γ s with γ = √((k_L + k_R)/4 / 1 m) (the along-track σ of one metre, per
    metre), applied as a scale of the position block: P_xy(s) = P_xy,fix · (σ(s)/σ_fix)², with
    σ_fix = √(trace P_xy,fix / 2); the heading variance grows as in odometry, q s. A fix-free
    start (σ_fix = 0) grows isotropically, σ = γ s.
    """
    s = np.atleast_1d(np.asarray(distance, dtype=float))
    gamma = math.sqrt((k_left + k_right) / 4.0)
    p0 = np.asarray(cov_fix, dtype=float)
    sig0 = math.sqrt(max(np.trace(p0[:2, :2]) / 2.0, 0.0))
    out = np.repeat(p0[None], len(s), axis=0)
    if sig0 > 0:
        scale = ((sig0 + gamma * s) / sig0) ** 2
        out[:, :2, :2] = p0[:2, :2] * scale[:, None, None]
        out[:, :2, 2] = p0[:2, 2] * np.sqrt(scale)[:, None]
        out[:, 2, :2] = out[:, :2, 2]
    else:
        out[:, 0, 0] = out[:, 1, 1] = (gamma * s) ** 2
    out[:, 2, 2] = p0[2, 2] + (k_left + k_right) / wheel_base**2 * s
    return out if np.ndim(distance) else out[0]


# ---- the same growth written entry by entry (the fleet's batched and compiled kernels) ----------------------------

def straight_step(xx, xy, xf, yy, yf, ff, ds, c, sn, a_c, b_c, q_c):
    """:func:`straight_covariance` over ``ds`` metres on heading Φ, entry by entry.

    P' = F P Fᵀ + R Q Rᵀ with F = I + f e₃ᵀ, f = (−ds sin Φ, ds cos Φ, 0), R the rotation by Φ
    (c = cos Φ, sn = sin Φ) and, in the robot frame, Q = [[a ds, b ds²/2, b ds],
    [b ds²/2, q ds³/3, q ds²/2], [b ds, q ds²/2, q ds]] with a = (k_L + k_R)/4,
    b = (k_R − k_L)/(2d), q = (k_L + k_R)/d² (``a_c``, ``b_c``, ``q_c``). Affine in P; every
    argument may be a float or an array (elementwise); the same source is compiled by numba.

    Returns
    -------
    (xx', xy', xf', yy', yf', ff')
    """
    fx, fy = -ds * sn, ds * c
    ds2 = ds * ds
    cc, ss, cs = c * c, sn * sn, c * sn
    qu, quv, quf = a_c * ds, b_c * ds2 / 2, b_c * ds
    qv, qvf, qf = q_c * ds2 * ds / 3, q_c * ds2 / 2, q_c * ds
    nxx = xx + 2 * fx * xf + fx * fx * ff + cc * qu - 2 * cs * quv + ss * qv
    nyy = yy + 2 * fy * yf + fy * fy * ff + ss * qu + 2 * cs * quv + cc * qv
    nxy = xy + fx * yf + fy * xf + fx * fy * ff + cs * (qu - qv) + (cc - ss) * quv
    nxf = xf + fx * ff + c * quf - sn * qvf
    nyf = yf + fy * ff + sn * quf + c * qvf
    return nxx, nxy, nxf, nyy, nyf, ff + qf


def paper_step(fxx, fxy, fxf, fyy, fyf, s_fix, gamma):
    """:func:`paper_growth`'s position block, entry by entry: the last fix's ellipse scaled.

    σ_fix = √((P_xx + P_yy)/2) of the covariance at the fix (entries ``f..``),
    scale = ((σ_fix + γ s)/σ_fix)² with s = ``s_fix`` metres since the fix; P_xy = scale · P_xy,fix,
    P_xyΦ = √scale · P_xyΦ,fix; a fix-free start (σ_fix = 0) grows isotropically, (γ s)². The
    heading variance (q s, as odometry) is the caller's. Floats or arrays; compiled by numba too.

    Returns
    -------
    (xx, xy, xf, yy, yf)
    """
    sig0 = np.sqrt(np.maximum((fxx + fyy) / 2, 0.0))
    pos = sig0 > 0
    ratio = (sig0 + gamma * s_fix) / select(pos, sig0, 1.0)
    scale = select(pos, ratio * ratio, 0.0)
    grown = gamma * s_fix
    iso = select(pos, 0.0, grown * grown)
    return fxx * scale + iso, fxy * scale, fxf * np.sqrt(scale), fyy * scale + iso, fyf * np.sqrt(scale)
