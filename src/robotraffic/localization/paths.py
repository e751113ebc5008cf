"""Path studies (§3.3): uncertainty along a planned spline path, map matrix, speed limits.

The planned path is an interpolating spline through its control points (chord-length
parameter, cubic where there are four or more points), resampled by arc length. The robot
drives it at constant speed v and measures two ranges every ``period`` seconds, so fixes
fall every v·T metres (with ``trigger`` a fix is taken as soon as σ across reaches the
tolerance instead, at most once per period: when a fix leaves σ above it, the next waits v·T metres). Between fixes the covariance grows by the robot's error model; at a fix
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
from .odometry import odometry_jacobians, paper_growth, propagate_covariance, straight_terms, wheel_diameters

__all__ = ["PlannedPath", "RoadPath", "PathStudy", "StudyResult", "speed_limit", "map_matrix", "road_departure"]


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


class RoadPath:
    """The road a robot drives through a list of node positions, with rounded corners.

    Straight runs lie exactly on the centre lines between consecutive nodes; at every
    interior node that turns, a circular arc of radius ``corner_radius`` joins the two
    straight runs tangentially (it starts ``r·tan(θ/2)`` before the node and ends as far
    after it, θ the turn angle). Positions and headings are evaluated in closed form.

    Parameters
    ----------
    points : (n, 2)
        Node positions in metres, n ≥ 2; consecutive points distinct, no reversal (θ < π).
    corner_radius : float
        Metres. Each arc must fit: ``r·tan(θ/2)`` at most half of the shorter adjacent run
        (checked by the scenario's cross-checks; here a ``ValueError``).

    Examples
    --------
    >>> p = RoadPath([[0, 0], [10, 0], [10, 10]], corner_radius=2.0)
    >>> round(p.length, 4) == round(20 - 4 + 3.141592653589793, 4)
    True
    >>> xy, heading = p.at([5.0])
    >>> xy.round(6).tolist(), heading.round(6).tolist()
    ([[5.0, 0.0]], [0.0])
    """

    def __init__(self, points, corner_radius: float = 1.0):
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        if len(pts) < 2:
            raise ValueError("a road path needs at least two points")
        r = float(corner_radius)
        d = np.diff(pts, axis=0)
        lengths = np.linalg.norm(d, axis=1)
        if np.any(lengths <= 0):
            raise ValueError("consecutive points of a road path coincide")
        u = d / lengths[:, None]
        self.points = pts
        self.corner_radius = r
        # per interior vertex: signed turn angle and tangent length
        turn = np.zeros(len(pts))
        tang = np.zeros(len(pts))
        for i in range(1, len(pts) - 1):
            a, b = u[i - 1], u[i]
            th = math.atan2(a[0] * b[1] - a[1] * b[0], float(a @ b))
            if abs(abs(th) - math.pi) < 1e-9:
                raise ValueError(f"the path turns back at point {i}")
            turn[i] = th if abs(th) > 1e-12 else 0.0
            tang[i] = r * math.tan(abs(turn[i]) / 2)
            if tang[i] > min(lengths[i - 1], lengths[i]) / 2 + 1e-9:
                raise ValueError(f"the corner arc at point {i} does not fit")
        # segments: (kind, s0, length, start xy, heading0, centre, sign)
        segs = []
        s = 0.0
        for i in range(len(pts) - 1):
            start = pts[i] + tang[i] * u[i]
            end = pts[i + 1] - tang[i + 1] * u[i]
            ln = float(np.linalg.norm(end - start))
            h = math.atan2(u[i][1], u[i][0])
            if ln > 0:
                segs.append(("line", s, ln, start, h, None, 0.0))
                s += ln
            th = turn[i + 1] if i + 1 < len(pts) - 1 else 0.0
            if th != 0.0:
                sign = 1.0 if th > 0 else -1.0
                normal = np.array([-u[i][1], u[i][0]]) * sign
                centre = end + r * normal
                ln = r * abs(th)
                segs.append(("arc", s, ln, end, h, centre, sign))
                s += ln
        self._segs = segs
        self._s0 = np.array([g[1] for g in segs])
        self.length = float(s)

    def at(self, s) -> tuple[np.ndarray, np.ndarray]:
        """Positions (m, 2) and headings (m,) at arc lengths s (metres)."""
        s = np.clip(np.atleast_1d(np.asarray(s, dtype=float)), 0.0, self.length)
        k = np.clip(np.searchsorted(self._s0, s, side="right") - 1, 0, len(self._segs) - 1)
        xy = np.empty((len(s), 2))
        hd = np.empty(len(s))
        for j, (kind, s0, _, p0, h0, centre, sign) in enumerate(self._segs):
            m = k == j
            if not m.any():
                continue
            ds = s[m] - s0
            if kind == "line":
                xy[m] = p0 + ds[:, None] * np.array([math.cos(h0), math.sin(h0)])
                hd[m] = h0
            else:
                r = self.corner_radius
                a0 = math.atan2(p0[1] - centre[1], p0[0] - centre[0])
                a = a0 + sign * ds / r
                xy[m] = centre + r * np.column_stack([np.cos(a), np.sin(a)])
                hd[m] = h0 + sign * ds / r
        return xy, hd

    def arcs(self) -> list[tuple[np.ndarray, float, float, float]]:
        """The corner arcs: (centre, radius, s_start, s_end) each."""
        return [(g[5], self.corner_radius, g[1], g[1] + g[2]) for g in self._segs if g[0] == "arc"]


def road_departure(xy: np.ndarray, segments: np.ndarray, half_widths: np.ndarray) -> tuple[float, int, int, float]:
    """How far points leave a set of road sections (centre-line segments with half widths).

    A point is on the road when it lies within the half width of at least one section's
    centre line. Returns ``(excess, point, section, distance)`` for the worst point: by how
    many metres it lies beyond the half width of the section nearest in that sense (≤ 0: on
    the road), its index, that section's index and its distance from that centre line.

    Examples
    --------
    >>> segs = np.array([[[0, 0], [10, 0]], [[10, 0], [10, 10]]], dtype=float)
    >>> excess, i, k, dist = road_departure(np.array([[5, 0.2], [8, 2.0]]), segs, np.array([0.5, 0.5]))
    >>> round(excess, 6), i, k, round(dist, 6)
    (1.5, 1, 0, 2.0)
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    a = segments[:, 0][None]
    ab = (segments[:, 1] - segments[:, 0])[None]
    best = (-math.inf, 0, 0, 0.0)
    for c0 in range(0, len(xy), 2048):
        p = xy[c0 : c0 + 2048, None, :]
        t = np.clip(np.sum((p - a) * ab, axis=2) / np.maximum(np.sum(ab * ab, axis=2), 1e-300), 0.0, 1.0)
        dist = np.linalg.norm(p - (a + t[..., None] * ab), axis=2)
        over = dist - half_widths[None, :]
        k = np.argmin(over, axis=1)
        point_over = over[np.arange(len(k)), k]
        i = int(np.argmax(point_over))
        if point_over[i] > best[0]:
            best = (float(point_over[i]), c0 + i, int(k[i]), float(dist[i, k[i]]))
    return best


@dataclass
class StudyResult:
    """Dense covariance rows of a path study and its fix points."""

    path: str
    speed: float
    period: float
    rows: list[tuple] = field(default_factory=list)  # (t, s, x, y, sx, sy, cxy, s_along, s_across, event)
    # (s, x, y, landmarks used — indices —, σ across before and after the fix in metres)
    fixes: list[tuple[float, float, float, tuple[int, ...], float, float]] = field(default_factory=list)
    # indices into ``rows`` of the "fix" rows made with one landmark in view: a single range, which
    # shrinks the ellipse along the line of sight only (not a two-landmark position fix)
    single_range: set[int] = field(default_factory=set)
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
        last_take = -math.inf  # trigger: the sensor measures at most once per period (every v·T metres)
        sigma = rb.range_sensor.sigma
        straight: dict[tuple[float, float], tuple[np.ndarray, np.ndarray]] = {}
        for i in range(len(s_grid)):
            s = s_grid[i]
            if i > 0:
                if rb.error_model == "odometry" and abs(poses[i, 2] - poses[i - 1, 2]) < 1e-12:
                    # straight: the closed form composes exactly, so straight runs carry no step error
                    ds = float(np.hypot(*(poses[i, :2] - poses[i - 1, :2])))
                    key = (float(poses[i, 2]), ds)
                    terms = straight.get(key)
                    if terms is None:  # equal steps on one heading: F and the added noise once
                        terms = straight[key] = straight_terms(key[0], ds, wheel_base=rb.wheel_base,
                                                               k_left=k_l, k_right=k_r)
                    f, added = terms  # = straight_covariance(cov, heading, ds)
                    cov = (f @ cov @ f.transpose(0, 2, 1) + added)[0]
                elif rb.error_model == "odometry":
                    cov = propagate_covariance(cov, poses[i - 1 : i + 1], wheel_base=rb.wheel_base, k_left=k_l, k_right=k_r)[1]
                else:
                    cov = paper_growth(cov_fix, s - s_fix, k_left=k_l, k_right=k_r, wheel_base=rb.wheel_base)
            if keep_steps:
                res.steps.append([i, None])
            take = (s >= next_fix - 1e-9) if not trigger else (
                i == 0 or (tolerance is not None and across_sigma(cov, poses[i, 2]) >= tolerance
                           and s - last_take >= fix_every - 1e-9))
            if take and not cov.any():
                # an exact start (dead reckoning from a definite point): a measurement changes nothing, so none is
                # recorded (it was a "fix" at s = 0 with σ 0 before and after)
                take = False
                if not trigger:
                    next_fix += fix_every
            if take:
                last_take = s
            across = across_sigma(cov, poses[i, 2])
            if record:
                res.rows.append(self._row(s / speed, s, poses[i], cov, "predict", across))
            res.max_across = max(res.max_across, across)
            if take:
                new, used, jac = best_update(poses[i], cov, poses[i, 2], self.vis, sigma, rb.fix)
                if used:
                    cov = new
                    cov_fix, s_fix = cov.copy(), s
                    res.fixes.append((float(s), float(poses[i, 0]), float(poses[i, 1]), tuple(used), float(across),
                                      float(across_sigma(cov, poses[i, 2]))))
                    if keep_steps:
                        res.steps[-1][1] = jac
                if record:
                    if len(used) == 1:
                        res.single_range.add(len(res.rows))
                    res.rows.append(self._row(s / speed, s, poses[i], cov, "fix" if used else "no-fix"))
                if not trigger:
                    next_fix += fix_every
        self._poses = poses
        self._s = s_grid
        return res

    @staticmethod
    def _row(t, s, pose, cov, event, across=None):
        sx = math.sqrt(max(cov[0, 0], 0.0))
        sy = math.sqrt(max(cov[1, 1], 0.0))
        across = across_sigma(cov, pose[2]) if across is None else across
        return (t, s, pose[0], pose[1], sx, sy, cov[0, 1], along_sigma(cov, pose[2]), across, event)


def speed_limit(study: PathStudy, tolerance: float, period: float | None = None, *,
                v_low: float = 0.05, v_high: float = 10.0, iterations: int = 20) -> float:
    """Largest speed whose σ across stays below ``tolerance`` along the path (bisection, checked below).

    The error grows with distance and fixes fall every v·T metres, so σ across grows with v
    and the admissible speeds are about an interval [0, v_max] — not exactly: where the last fix
    before the path's end (or before a stretch without landmarks) falls depends on v, so a
    slightly slower robot can end its last unfixed run a little longer (a stranger's 40 m path:
    0.0498 m at 0.5099 m/s, 0.0503 m at 0.50 m/s against a 0.05 m tolerance). So the bisection's
    answer is checked at :data:`CHECK_STEPS` speeds 1 % apart below it and at the cap an overlay
    writes (rounded down to 0.01 m/s), and where one fails the bisection is repeated below that speed
    (at most :data:`CHECK_ROUNDS` times): the speed returned keeps the tolerance at those speeds. Returns ``v_high`` when even
    that is admissible, and 0 when even ``v_low`` is not.
    """
    def ok(v: float) -> bool:
        return study.run(v, period, record=False).max_across <= tolerance

    if ok(v_high):
        return v_high
    if not ok(v_low):
        return 0.0

    def bisect(lo: float, hi: float) -> float:
        for _ in range(iterations):
            if hi - lo < 1e-3 * hi:
                break
            mid = math.sqrt(lo * hi) if hi / lo > 4 else (lo + hi) / 2
            if ok(mid):
                lo = mid
            else:
                hi = mid
        return lo

    v = bisect(v_low, v_high)
    for _ in range(CHECK_ROUNDS):
        # 1 % steps below v and the cap an overlay writes (v rounded down to 0.01 m/s, `binding_speed_limits`)
        checks = sorted({*(v * (1 - 0.01 * j) for j in range(1, CHECK_STEPS + 1)), math.floor(v * 100) / 100},
                        reverse=True)
        failed = next((u for u in checks if v_low < u < v and not ok(u)), None)
        if failed is None:
            return v
        v = bisect(v_low, failed)
    return v


CHECK_STEPS = 5
"""Speeds checked below the bisection's v_max (1 % apart: down to 95 %) by :func:`speed_limit`."""

CHECK_ROUNDS = 3
"""Bisections at most after a checked speed failed (:func:`speed_limit`)."""


def map_matrix(study: PathStudy, speed: float, period: float | None, *, cell: float, samples: int,
               rng: np.random.Generator, along: bool = False):
    """Frequency with which realised trajectories cross each cell (Monte Carlo).

    With ``along`` the same trajectories are also counted on cells of the same size in path
    coordinates — distance s along the planned path and offset d across it (left positive),
    rows centred on the path (row k covers d ∈ [(k − ½)·cell, (k + ½)·cell)) and columns from
    s = 0. A realised point of step i, planned pose (x_i, y_i, θ_i) at s_i with position error
    (e_x, e_y) = estimate − true, is at s = s_i − (e_x cos θ_i + e_y sin θ_i) and
    d = e_x sin θ_i − e_y cos θ_i (the error turned into the path's frame at the planned point:
    exact on straight runs, first order in the error on curves). Rebinning the hall's cells into
    path coordinates instead would stripe (cell centres fall at offsets whose phase drifts along
    a slanted or curved path).

    Returns
    -------
    (freq, extent) or, with ``along``, (freq, extent, path_freq, path_extent)
        freq[row, col] in [0, 1], rows along y; extent = (x0, x1, y0, y1) metres;
        path_freq[row, col], rows along d; path_extent = (s0, s1, d0, d1) metres.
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
    frame = np.empty((n, samples, 2)) if along else None  # (s, d) of the same points
    sigma = rb.range_sensor.sigma
    jf, jg, jwr, jwl = odometry_jacobians(poses, wheel_base=d)
    for i in range(n):
        if i > 0:
            f, g, dwr, dwl = jf[i - 1], jg[i - 1], jwr[i - 1], jwl[i - 1]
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
        if along:
            c, sn = math.cos(poses[i, 2]), math.sin(poses[i, 2])
            frame[i, :, 0] = study._s[i] - (e[:, 0] * c + e[:, 1] * sn)
            frame[i, :, 1] = e[:, 0] * sn - e[:, 1] * c
    margin = 4 * cell
    x0, y0 = track[..., 0].min() - margin, track[..., 1].min() - margin
    x1, y1 = track[..., 0].max() + margin, track[..., 1].max() + margin
    nx = max(1, int(math.ceil((x1 - x0) / cell)))
    ny = max(1, int(math.ceil((y1 - y0) / cell)))
    ms = None
    if n > 1:  # in-between points per step so that consecutive points are at most half a cell apart
        gaps = np.linalg.norm(np.diff(track, axis=0), axis=2).max(axis=1)
        ms = np.maximum(1, np.ceil(gaps / (cell / 2)).astype(np.int64))
    freq = _crossed_cells(_densify(track, ms), x0, y0, nx, ny, cell)
    extent = (x0, x0 + nx * cell, y0, y0 + ny * cell)
    if not along:
        return freq, extent
    if n > 1:  # the same bound in path coordinates (distances there differ from the hall's on curves)
        gaps = np.linalg.norm(np.diff(frame, axis=0), axis=2).max(axis=1)
        ms = np.maximum(1, np.ceil(gaps / (cell / 2)).astype(np.int64))
    half = float(np.abs(frame[..., 1]).max()) + margin
    rows = int(math.ceil(half / cell - 0.5))
    d0 = -(rows + 0.5) * cell
    s0 = min(0.0, math.floor(float(frame[..., 0].min()) / cell) * cell)
    ns = max(1, int(math.ceil((float(frame[..., 0].max()) - s0) / cell)) + 1)
    pfreq = _crossed_cells(_densify(frame, ms), s0, d0, ns, 2 * rows + 1, cell)
    return freq, extent, pfreq, (s0, s0 + ns * cell, d0, -d0)


def _densify(track: np.ndarray, ms: np.ndarray | None) -> np.ndarray:
    """Points (steps, samples, 2) with ``ms[i]`` evenly spaced points from step i to step i + 1 (its start
    included), and the last step; the order of the points is irrelevant for counting."""
    if ms is None:
        return track
    samples = track.shape[1]
    pieces = []
    for m in np.unique(ms):  # steps that need the same number of in-between points
        idx = np.flatnonzero(ms == m)
        a = (np.arange(m) / m)[None, :, None, None]
        pieces.append((track[idx][:, None] * (1 - a) + track[idx + 1][:, None] * a).reshape(-1, samples, 2))
    return np.concatenate([*pieces, track[-1:]], axis=0)


def _crossed_cells(dense: np.ndarray, x0: float, y0: float, nx: int, ny: int, cell: float) -> np.ndarray:
    """Share of the trajectories (axis 1 of ``dense``) with a point in each cell of the grid of
    ``nx`` × ``ny`` cells of side ``cell`` from (x0, y0): each (trajectory, cell) pair counted once,
    a batch of trajectories at a time (a bitmap per batch). Returns (ny, nx)."""
    samples = dense.shape[1]
    n_cells = ny * nx
    counts = np.zeros(n_cells)
    batch = max(1, min(samples, 20_000_000 // max(n_cells, 1)))
    for b0 in range(0, samples, batch):
        pts = dense[:, b0 : b0 + batch]
        cx = np.clip(((pts[..., 0] - x0) / cell).astype(np.int64), 0, nx - 1)
        cy = np.clip(((pts[..., 1] - y0) / cell).astype(np.int64), 0, ny - 1)
        hit = np.zeros((pts.shape[1], n_cells), dtype=bool)
        hit[np.broadcast_to(np.arange(pts.shape[1]), cx.shape), cy * nx + cx] = True
        counts += hit.sum(axis=0)
    return (counts / samples).reshape(ny, nx)
