"""Path studies (§3.3): uncertainty along a planned spline path, map matrix, speed limits.

The planned path is an interpolating spline through its control points (chord-length
parameter, cubic where there are four or more points), resampled by arc length. The robot
drives it at constant speed v and measures two ranges every ``period`` seconds, so fixes
fall every v·T metres (with ``trigger`` a fix is taken as soon as σ across reaches the
tolerance instead). Between fixes the covariance grows by the robot's error model; at a fix
the best visible landmark pair is fused (EKF) or replaces the position (reset).

The map matrix is the Monte Carlo frequency with which realised trajectories cross each
cell: the robot steers its *estimate* along the plan, so the realised position is
plan − e with e the estimation error, propagated by the same linearised filter with sampled
wheel noise, systematic wheel errors and range noise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import make_interp_spline

from ..scenario import RobotConfig
from .fixes import reset_fix  # noqa: F401  (re-exported for users of this module)
from .landmarks import Visibility, across_sigma, along_sigma, best_update
from .odometry import paper_growth, propagate_covariance, straight_covariance, wheel_diameters

__all__ = ["PlannedPath", "PathStudy", "StudyResult", "speed_limit", "map_matrix"]


class PlannedPath:
    """A spline through control points, sampled by arc length.

    Parameters
    ----------
    control_points : (n, 2)
        Metres; n ≥ 2 (two points give a straight line).
    """

    def __init__(self, control_points, resolution: int = 4000):
        pts = np.asarray(control_points, dtype=float)
        chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
        keep = np.concatenate([[True], np.diff(chord) > 1e-12])
        pts, chord = pts[keep], chord[keep]
        k = min(3, len(pts) - 1)
        self._spline = make_interp_spline(chord, pts, k=k)
        u = np.linspace(0.0, chord[-1], resolution)
        xy = self._spline(u)
        seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
        self._s = np.concatenate([[0.0], np.cumsum(seg)])
        self._u = u
        self.length = float(self._s[-1])

    def at(self, s) -> tuple[np.ndarray, np.ndarray]:
        """Positions (m, 2) and headings (m,) at arc lengths s (metres)."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length)
        u = np.interp(s, self._s, self._u)
        xy = self._spline(u)
        d = self._spline.derivative()(u)
        return xy, np.arctan2(d[..., 1], d[..., 0])


@dataclass
class StudyResult:
    """Dense covariance rows of a path study and its fix points."""

    path: str
    speed: float
    period: float
    rows: list[tuple] = field(default_factory=list)  # (t, s, x, y, sx, sy, cxy, s_along, s_across, event)
    fixes: list[tuple[float, float, float]] = field(default_factory=list)  # (s, x, y)
    max_across: float = 0.0
    steps: list = field(default_factory=list)  # per step: (F, Gq noise, update or None) for Monte Carlo


class PathStudy:
    """Uncertainty of a robot driving a planned path with periodic two-range fixes.

    Parameters
    ----------
    path : PlannedPath
    robot : RobotConfig
    landmarks : (k, 2)
    obstacles : list of polygons
    step : float
        Metres between covariance samples (the model is exact between them on straight runs
        and first order on curves).
    cov0 : (3, 3), optional
        Covariance at the start. Default zero: dead reckoning "assumes that the initial point
        of the navigation is definite" (§3); road-section studies start from a fix-sized one.
    """

    def __init__(self, path: PlannedPath, robot: RobotConfig, landmarks, obstacles, *, step: float = 0.05,
                 name: str = "path", cov0=None):
        self.path = path
        self.robot = robot
        self.name = name
        self.vis = Visibility(np.asarray(landmarks, dtype=float).reshape(-1, 2), obstacles, robot.range_sensor.max_range)
        self.step = step
        self.cov0 = np.zeros((3, 3)) if cov0 is None else np.asarray(cov0, dtype=float)

    def run(self, speed: float, period: float | None = None, *, tolerance: float | None = None,
            trigger: bool = False, record: bool = True, keep_steps: bool = False) -> StudyResult:
        """Drive the path at ``speed`` m/s; returns the dense rows (when ``record``)."""
        rb = self.robot
        period = period or rb.range_sensor.period
        fix_every = speed * period
        n_steps = max(1, int(math.ceil(self.path.length / min(self.step, fix_every / 4))))
        s_grid = np.linspace(0.0, self.path.length, n_steps + 1)
        if not trigger:  # put the fix points on the grid exactly
            fixes = np.arange(fix_every, self.path.length + 1e-9, fix_every)
            s_grid = np.unique(np.concatenate([s_grid, fixes, [0.0]]))
        xy, hd = self.path.at(s_grid)
        poses = np.column_stack([xy, np.unwrap(hd)])
        k_l, k_r = rb.odometry_noise.k_left, rb.odometry_noise.k_right
        res = StudyResult(self.name, speed, period)
        cov = self.cov0.copy()
        cov_fix, s_fix = cov.copy(), 0.0
        next_fix = 0.0
        sigma = rb.range_sensor.sigma
        for i in range(len(s_grid)):
            s = s_grid[i]
            if i > 0:
                if rb.error_model == "odometry" and abs(poses[i, 2] - poses[i - 1, 2]) < 1e-12:
                    # straight: the closed form composes exactly, so straight runs carry no step error
                    ds = float(np.hypot(*(poses[i, :2] - poses[i - 1, :2])))
                    cov = straight_covariance(cov, float(poses[i, 2]), ds, wheel_base=rb.wheel_base,
                                              k_left=k_l, k_right=k_r)
                elif rb.error_model == "odometry":
                    cov = propagate_covariance(cov, poses[i - 1 : i + 1], wheel_base=rb.wheel_base, k_left=k_l, k_right=k_r)[1]
                else:
                    cov = paper_growth(cov_fix, s - s_fix, k_left=k_l, k_right=k_r, wheel_base=rb.wheel_base)
            if keep_steps:
                res.steps.append([i, None])
            take = (s >= next_fix - 1e-9) if not trigger else (
                tolerance is not None and across_sigma(cov, poses[i, 2]) >= tolerance or i == 0)
            if record:
                res.rows.append(self._row(s / speed, s, poses[i], cov, "predict"))
            res.max_across = max(res.max_across, across_sigma(cov, poses[i, 2]))
            if take:
                new, used, jac = best_update(poses[i], cov, poses[i, 2], self.vis, sigma, rb.fix)
                if used:
                    cov = new
                    cov_fix, s_fix = cov.copy(), s
                    res.fixes.append((float(s), float(poses[i, 0]), float(poses[i, 1])))
                    if keep_steps:
                        res.steps[-1][1] = jac
                if record:
                    res.rows.append(self._row(s / speed, s, poses[i], cov, "fix" if used else "no-fix"))
                if not trigger:
                    next_fix += fix_every
        self._poses = poses
        self._s = s_grid
        return res

    @staticmethod
    def _row(t, s, pose, cov, event):
        sx = math.sqrt(max(cov[0, 0], 0.0))
        sy = math.sqrt(max(cov[1, 1], 0.0))
        return (t, s, pose[0], pose[1], sx, sy, cov[0, 1], along_sigma(cov, pose[2]), across_sigma(cov, pose[2]), event)


def speed_limit(study: PathStudy, tolerance: float, period: float | None = None, *,
                v_low: float = 0.05, v_high: float = 10.0, iterations: int = 20) -> float:
    """Largest speed whose σ across stays below ``tolerance`` along the path (bisection).

    The error grows with distance and fixes fall every v·T metres, so σ across grows with v
    and the set of admissible speeds is an interval [0, v_max]. Returns ``v_high`` when even
    that is admissible, and 0 when even ``v_low`` is not.
    """
    def ok(v: float) -> bool:
        return study.run(v, period, record=False).max_across <= tolerance

    if ok(v_high):
        return v_high
    if not ok(v_low):
        return 0.0
    lo, hi = v_low, v_high
    for _ in range(iterations):
        if hi - lo < 1e-3 * hi:
            break
        mid = math.sqrt(lo * hi) if hi / lo > 4 else (lo + hi) / 2
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return lo


def map_matrix(study: PathStudy, speed: float, period: float | None, *, cell: float, samples: int,
               rng: np.random.Generator) -> tuple[np.ndarray, tuple[float, float, float, float]]:
    """Frequency with which realised trajectories cross each cell (Monte Carlo).

    Returns
    -------
    (freq, extent)
        freq[row, col] in [0, 1], rows along y; extent = (x0, x1, y0, y1) metres.
    """
    res = study.run(speed, period, record=False, keep_steps=True)
    rb = study.robot
    poses = study._poses
    n = len(poses)
    k_l, k_r = rb.odometry_noise.k_left, rb.odometry_noise.k_right
    d = rb.wheel_base
    d_l, d_r = wheel_diameters(1.0, rb.systematic.diameter_ratio)
    # start: error drawn from the initial covariance
    e = rng.multivariate_normal(np.zeros(3), study.cov0, size=samples)
    track = np.empty((n, samples, 2))
    sigma = rb.range_sensor.sigma
    for i in range(n):
        if i > 0:
            p0, p1 = poses[i - 1], poses[i]
            phi = p1[2]
            dphi = p1[2] - p0[2]
            dr = (p1[0] - p0[0]) * math.cos(phi) + (p1[1] - p0[1]) * math.sin(phi)
            dwr, dwl = dr + dphi * d / 2, dr - dphi * d / 2
            c, s = math.cos(phi), math.sin(phi)
            f = np.array([[1, 0, -dr * s], [0, 1, dr * c], [0, 0, 1.0]])
            g = np.array([[c / 2 - dr * s / d, c / 2 + dr * s / d], [s / 2 + dr * c / d, s / 2 - dr * c / d], [1 / d, -1 / d]])
            w = rng.standard_normal((samples, 2)) * np.sqrt([k_r * abs(dwr), k_l * abs(dwl)])
            # systematic: the true wheels travel D_R/D and D_L/D of the nominal, the true base is E_b d
            sys_w = np.array([dwr * (d_r - 1.0), dwl * (d_l - 1.0)])
            sys_phi = (dwr * d_r - dwl * d_l) * (1.0 / (rb.systematic.wheel_base_ratio * d) - 1.0 / d)
            # e = estimate - true: the estimate misses the true extra motion
            e = e @ f.T - (w + sys_w) @ g.T
            e[:, 2] -= sys_phi
        jac = res.steps[i][1]
        if jac is not None:
            is_reset = isinstance(jac[0], str)
            v = rng.standard_normal((samples, 2 if is_reset else jac[1].shape[0])) * sigma
            if is_reset:  # reset: position error = H⁻¹ v
                e[:, :2] = v @ jac[1].T
            else:
                gain, h = jac
                e = e - (e @ h.T) @ gain.T + v @ gain.T
        track[i] = poses[i, :2] - e[:, :2]
    margin = 4 * cell
    x0, y0 = track[..., 0].min() - margin, track[..., 1].min() - margin
    x1, y1 = track[..., 0].max() + margin, track[..., 1].max() + margin
    nx = max(1, int(math.ceil((x1 - x0) / cell)))
    ny = max(1, int(math.ceil((y1 - y0) / cell)))
    # densify so that consecutive points are at most half a cell apart, then count each
    # (trajectory, cell) pair once, a batch of trajectories at a time (a bitmap per batch)
    n_cells = ny * nx
    if n > 1:
        gaps = np.linalg.norm(np.diff(track, axis=0), axis=2).max(axis=1)
        ms = np.maximum(1, np.ceil(gaps / (cell / 2)).astype(np.int64))
        pieces = []
        for m in np.unique(ms):  # steps that need the same number of in-between points
            idx = np.flatnonzero(ms == m)
            a = (np.arange(m) / m)[None, :, None, None]
            pieces.append((track[idx][:, None] * (1 - a) + track[idx + 1][:, None] * a).reshape(-1, samples, 2))
        dense = np.concatenate([*pieces, track[-1:]], axis=0)  # order is irrelevant for counting
    else:
        dense = track
    counts = np.zeros(n_cells)
    batch = max(1, min(samples, 20_000_000 // max(n_cells, 1)))
    for b0 in range(0, samples, batch):
        pts = dense[:, b0 : b0 + batch]
        cx = np.clip(((pts[..., 0] - x0) / cell).astype(np.int64), 0, nx - 1)
        cy = np.clip(((pts[..., 1] - y0) / cell).astype(np.int64), 0, ny - 1)
        hit = np.zeros((pts.shape[1], n_cells), dtype=bool)
        hit[np.broadcast_to(np.arange(pts.shape[1]), cx.shape), cy * nx + cx] = True
        counts += hit.sum(axis=0)
    return (counts / samples).reshape(ny, nx), (x0, x0 + nx * cell, y0, y0 + ny * cell)
