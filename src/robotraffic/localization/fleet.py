"""Every robot's position-error state in the fleet simulation.

The simulation logs each section traversal (robot, arc, start, end) — one tuple, no SimPy
event per sample. Afterwards every robot's passes become one time-ordered list of events, and
each event is one call of :func:`event_step` — compiled by numba and run robot by robot, or
run by NumPy on arrays over all robots at once, one event index at a time (:func:`kernel_name`
chooses; the two give the same numbers bit for bit):

* at a node, the turn onto the new section adds heading variance (each wheel travels
  |Δθ|·d/2), and while standing the robot keeps measuring (at most two fixes are applied:
  repeated fixes at one place converge);
* along a straight section the covariance follows the closed form of
  :func:`~robotraffic.localization.odometry.straight_covariance` between the sensor instants
  (every ``period`` seconds of the robot's own clock, carried from section to section), and at
  each instant the robot fuses two ranges (EKF or reset);
* each robot also carries a sampled estimation error e (wheel noise, range noise), propagated
  by the same linearised filter, from which the normalised estimation error squared
  NEES = eᵀ P⁻¹ e is taken at the end of every pass: a consistent filter gives a mean of 3.

Landmark pairs: at every place the pair is chosen whose fix alone gives the smallest σ across
the section, σ²(HᵀH)⁻¹ projected on the normal — independent of the robot's prior, so it is
tabulated per section every ``resolution`` metres. (The path studies choose with the prior.)

``error_model: paper`` replaces the straight propagation by the shape-kept growth from the last
fix (σ_fix + γ s, :func:`~robotraffic.localization.odometry.paper_growth`). Systematic errors
(E_d, E_b) bias the estimate deterministically: the bias μ is propagated by the same linear filter
(F, then I − KH at fixes) and added to the sampled error.

Per node and section the report gives mean and max σ across over passes, ``p_violation`` (the
definition of :mod:`~robotraffic.localization.violation`: P(|N(μ, σ²)| > w/2) at the worst point
of a pass, averaged over passes), and the mean NEES.
"""

from __future__ import annotations

import importlib.util
import math
import os
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..network import RoadNetwork
from ..scenario import RobotConfig, Scenario
from .elementwise import select
from .fixes import ekf_two_ranges, reset_two_ranges
from .landmarks import Visibility
from .odometry import paper_step, straight_step, wheel_diameters
from .violation import half_width, violation_probability

__all__ = ["FleetErrorLog", "fleet_position_errors", "ErrorStats", "POSITION_ERROR_COLUMNS"]

POSITION_ERROR_COLUMNS = [
    "element_type", "element", "passes", "sigma_across_mean", "sigma_across_max", "p_violation", "nees_mean",
]


class FleetErrorLog:
    """Compact traversal log filled by the simulation's ``on_traverse`` hook."""

    def __init__(self):
        self.robot: list[int] = []
        self.arc: list[int] = []
        self.t0: list[float] = []
        self.t1: list[float] = []

    def __call__(self, robot_id: int, arc: int, t_start: float, t_end: float) -> None:
        self.robot.append(robot_id)
        self.arc.append(arc)
        self.t0.append(t_start)
        self.t1.append(t_end)


@dataclass
class ErrorStats:
    rows: list[tuple]
    passes: int
    nees_mean: float
    nees_last: np.ndarray  # NEES of each robot at the end of its last pass


class _FixTable:
    """Per arc, every ``resolution`` metres: rows of H (2, 3) of the chosen landmark pair."""

    def __init__(self, net: RoadNetwork, vis: Visibility, sigma: float, resolution: float):
        self.net, self.vis, self.sigma, self.res = net, vis, sigma, resolution
        self.offset = np.full(net.n_arcs, -1, dtype=np.int64)
        self.count = np.zeros(net.n_arcs, dtype=np.int64)
        self.h_parts: list[np.ndarray] = []
        self.size = 0

    def ensure(self, arcs: np.ndarray, block: int = 2048) -> None:
        """Tabulate the arcs not yet in the table (vectorised over places, arcs and landmark pairs)."""
        pts_parts, nrm_parts = [], []
        for a in np.unique(arcs):
            if self.offset[a] >= 0:
                continue
            u, v = self.net.tail[a], self.net.head[a]
            p0, p1 = self.net.xy[u], self.net.xy[v]
            length = float(np.linalg.norm(p1 - p0))
            n = int(math.floor(length / self.res)) + 1
            heading = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
            frac = np.minimum(np.arange(n) * self.res / max(length, 1e-12), 1.0)
            pts_parts.append(p0[None, :] + (p1 - p0)[None, :] * frac[:, None])
            nrm_parts.append(np.repeat([[-math.sin(heading), math.cos(heading)]], n, axis=0))
            self.offset[a] = self.size
            self.count[a] = n
            self.size += n
        if pts_parts:  # the places of all new arcs at once, in blocks (each place is scored on its own)
            pts, nrm = np.concatenate(pts_parts), np.concatenate(nrm_parts)
            for i in range(0, len(pts), block):
                self.h_parts.append(self._best_pairs(pts[i : i + block], nrm[i : i + block]))
        self.h = np.concatenate(self.h_parts) if self.h_parts else np.zeros((0, 2, 3))

    def _best_pairs(self, pts: np.ndarray, normal: np.ndarray) -> np.ndarray:
        """H rows (n, 2, 3) of the pair with the smallest fix σ across, per place (``normal``: (n, 2))."""
        n = len(pts)
        out = np.zeros((n, 2, 3))
        lms = self.vis.landmarks
        if len(lms) == 0:
            return out
        vis = self.vis.visible_matrix(pts)  # (n, m)
        diff = pts[:, None, :] - lms[None, :, :]
        dist = np.linalg.norm(diff, axis=2)
        units = diff / np.where(dist > 0, dist, 1.0)[..., None]
        m = len(lms)
        has = np.zeros(n, dtype=bool)
        if m >= 2:
            i, j = np.triu_indices(m, 1)
            pt, pr = np.nonzero(vis[:, i] & vis[:, j])  # the pairs visible together (few of all), by place
            ui, uj = units[pt, i[pr]], units[pt, j[pr]]  # (k, 2)
            a = ui[:, 0] ** 2 + uj[:, 0] ** 2
            b = ui[:, 0] * ui[:, 1] + uj[:, 0] * uj[:, 1]
            c = ui[:, 1] ** 2 + uj[:, 1] ** 2
            det = a * c - b * b  # sin²γ of the pair
            good = det > 1e-12
            pt, pr, a, b, c, det = pt[good], pr[good], a[good], b[good], c[good], det[good]
            nx, ny = normal[pt, 0], normal[pt, 1]
            score = (c * nx * nx - 2 * b * nx * ny + a * ny * ny) / det  # nᵀ (HᵀH)⁻¹ n
            # per place the smallest score, the first pair on ties (as argmin over all pairs)
            order = np.lexsort((pr, score, pt))
            lead = order[np.r_[True, pt[order][1:] != pt[order][:-1]]] if len(order) else order
            rows, best = pt[lead], pr[lead]
            has[rows] = True
            out[rows, 0, :2] = units[rows, i[best]]
            out[rows, 1, :2] = units[rows, j[best]]
        single = ~has & vis.any(axis=1)  # one usable landmark: a single-range update, the nearest
        if single.any():
            rows = np.flatnonzero(single)
            near = np.argmin(np.where(vis[rows], dist[rows], np.inf), axis=1)
            out[rows, 0, :2] = units[rows, near]
        return out


def _events(robot, arc, t0, t1, arc_len, period):
    """Flatten every robot's passes into its time-ordered list of error-state events.

    Per pass: up to two fixes while standing at its start node (sensor instants strictly
    between the previous pass's end and this start), one event per sensor instant while on
    the section (at s = (t − t0)·speed), and an end event at s = length that records the pass.
    Returns per-event arrays (pass index, s, kind: 0 stand, 1 move, 2 end) in robot and time order.
    """
    n = len(robot)
    first = np.r_[True, robot[1:] != robot[:-1]]
    start_idx = np.maximum.accumulate(np.where(first, np.arange(n), 0))
    tf = t0[start_idx]  # each robot's sensor clock starts at its first departure
    eps = 1e-9
    m_lo = np.ceil((t0 - tf) / period - eps).astype(np.int64)
    m_hi = np.floor((t1 - tf) / period + eps).astype(np.int64)
    n_move = np.maximum(m_hi - m_lo + 1, 0)
    prev_end = np.where(first, -np.inf, np.r_[-np.inf, t1[:-1]])
    prev_hi = np.where(first, -1, np.floor((np.where(first, tf, prev_end) - tf) / period + eps)).astype(np.int64)
    n_stand = np.where(first, 0, np.clip(m_lo - prev_hi - 1, 0, 2))
    per = n_stand + n_move + 1
    ev_pass = np.repeat(np.arange(n), per)
    offset = np.r_[0, np.cumsum(per)[:-1]]
    ends = offset + per - 1
    kind = np.ones(len(ev_pass), dtype=np.int8)
    kind[offset[n_stand >= 1]] = 0
    kind[offset[n_stand >= 2] + 1] = 0
    kind[ends] = 2
    s = np.zeros(len(ev_pass))
    mv = np.flatnonzero(kind == 1)
    pm = ev_pass[mv]
    m = m_lo[pm] + (mv - offset[pm] - n_stand[pm])  # the sensor instant of each move event
    speed = arc_len[arc] / np.maximum(t1 - t0, 1e-12)
    s[mv] = np.clip((tf[pm] + m * period - t0[pm]) * speed[pm], 0.0, arc_len[arc][pm])
    s[ends] = arc_len[arc]
    return ev_pass, s, kind


NUMBA_MIN_STEPS = 4000
"""Events per robot from which the compiled kernel is used by default: below, NumPy's batched loop
(about 0.25 ms an event index) costs less than importing numba and loading the cached kernel
(about 0.5 s once per process)."""


def kernel_name(requested: str | None = None, steps: int | None = None) -> str:
    """Which error-state kernel runs: ``"numba"`` (compiled) or ``"numpy"`` (batched over robots).

    ``requested`` wins when given; otherwise the environment variable ``ROBOTRAFFIC_NUMBA``:
    ``0`` NumPy, ``1`` numba, unset (or anything else) numba when ``steps`` (the largest number
    of events of one robot) is at least :data:`NUMBA_MIN_STEPS` or unknown. NumPy is used
    whenever numba cannot be imported. The two give the same numbers bit for bit.
    """
    if requested is not None:
        if requested not in ("numba", "numpy"):
            raise ValueError(f"unknown error-state kernel {requested!r}")
        return requested
    env = os.environ.get("ROBOTRAFFIC_NUMBA", "").strip().lower()
    if env in ("0", "false", "no", "off") or importlib.util.find_spec("numba") is None:
        return "numpy"
    if env in ("1", "true", "yes", "on"):
        return "numba"
    return "numba" if steps is None or steps >= NUMBA_MIN_STEPS else "numpy"


STATE_FIELDS = ("xx", "xy", "xf", "yy", "yf", "ff", "ex", "ey", "ef", "mx", "my", "mf",
                "fxx", "fxy", "fxf", "fyy", "fyf", "s_fix", "worst")
"""The per-robot state, in order: covariance entries, sampled error e, systematic bias μ, the
covariance at the last fix and the distance since it (error_model paper), σ across max of the pass."""

REC_FIELDS = STATE_FIELDS[:9] + ("worst", "across")
"""What is recorded at the end of every pass: P and e there, σ across max of the pass and at its end."""


def event_step(st, ds, c, sn, tv, first, tf, tbx, tby, a, b, cx, dx, r1, r2, v1, v2, z0, z1, z2, z3, z4, z5, k):
    """One error-state event of one robot (floats) or of many at once (arrays over robots).

    In order: the turn at the node (var Φ += ``tv``), the motion over ``ds`` metres on heading
    (c, sn) = (cos Φ, sin Φ) by :func:`~.odometry.straight_step` (or :func:`~.odometry.paper_step`),
    the systematic drift (turn bias ``tf``, ``tbx``, ``tby``; curvature κ), the sampled error e with
    wheel noise z0..z3, σ across, then the fix with the range rows (a, b), (cx, dx) and variances
    r1, r2 (a row with ``v`` = 0 is not measured) by :func:`~.fixes.ekf_two_ranges` or, for
    ``fix: reset``, :func:`~.fixes.reset_two_ranges`, with range noise z4, z5. ``first``: the
    first event of a pass (σ across max restarts). ``k``: the constants of :func:`_constants`.

    The one source of both kernels: NumPy runs it on arrays, numba compiles it for scalars.

    Returns
    -------
    (state, across, mu)
        The new state (:data:`STATE_FIELDS`), σ across before the fix and the bias across μ.
    """
    xx, xy, xf, yy, yf, ff, ex, ey, ef, mx, my, mf, fxx, fxy, fxf, fyy, fyf, s_fix, worst = st
    a_c, b_c, q_c, beta, sq_q, sq_q12, sq_u, sigma, s2, gamma, kappa, paper, biased, reset = k
    worst = select(first, 0.0, worst)
    # the turn at the node
    ff = ff + tv
    ef = ef + np.sqrt(tv) * z3
    fx, fy = -ds * sn, ds * c
    ds2 = ds * ds
    cc, ss, cs = c * c, sn * sn, c * sn
    if paper:  # §3.1: the ellipse of the last fix kept, σ = σ_fix + γ s; heading variance q s
        s_fix = s_fix + ds
        xx, xy, xf, yy, yf = paper_step(fxx, fxy, fxf, fyy, fyf, s_fix, gamma)
        ff = ff + q_c * ds
    else:  # straight: P' = F P F' + R Q R'
        xx, xy, xf, yy, yf, ff = straight_step(xx, xy, xf, yy, yf, ff, ds, c, sn, a_c, b_c, q_c)
    if biased:
        # e = estimate − truth gains the true robot's deterministic drift: at the turn, then on the
        # straight (the truth bends left by κ s²/2 and turns by κ s)
        bx = tbx + sn * kappa * ds2 / 2
        by = tby - c * kappa * ds2 / 2
        mf = mf + tf
        ef = ef + tf
        mx, my = mx + fx * mf + bx, my + fy * mf + by
        ex, ey = ex + bx, ey + by  # (the F part of e is added below)
        mf = mf - kappa * ds  # (e's heading drifts likewise, after its F part below)
    rds = np.sqrt(ds)
    wphi = sq_q * rds * z1
    wv = ds / 2 * wphi + sq_q12 * rds * ds * z2
    wu = beta * wphi + sq_u * rds * z0
    ex = ex + fx * ef + c * wu - sn * wv
    ey = ey + fy * ef + sn * wu + c * wv
    ef = ef + wphi
    if biased:
        ef = ef - kappa * ds
    across = np.sqrt(np.maximum(ss * xx - 2 * cs * xy + cc * yy, 0.0))
    worst = np.maximum(worst, across)
    mu = -sn * mx + c * my
    # the fix (a null row gives K = 0: an exact no-op)
    kx1, kx2, ky1, ky2, kf1, kf2, nxx, nxy, nxf, nyy, nyf, nff = ekf_two_ranges(xx, xy, xf, yy, yf, ff,
                                                                               a, b, cx, dx, r1, r2)
    n1 = z4 * (sigma * v1)
    n2 = z5 * (sigma * v2)
    in1 = n1 - (a * ex + b * ey)
    in2 = n2 - (cx * ex + dx * ey)
    nmx, nmy, nmf = mx, my, mf
    if biased:  # the mean innovation is −H m
        bi1, bi2 = -(a * mx + b * my), -(cx * mx + dx * my)
        nmx, nmy = mx + kx1 * bi1 + kx2 * bi2, my + ky1 * bi1 + ky2 * bi2
        nmf = mf + kf1 * bi1 + kf2 * bi2
    nex = ex + kx1 * in1 + kx2 * in2
    ney = ey + ky1 * in1 + ky2 * in2
    nef = ef + kf1 * in1 + kf2 * in2
    if reset:  # replace the position by the fix where both ranges exist
        both = (v1 > 0) & (v2 > 0)
        g00, g01, g10, g11, rxx, ryy, rxy = reset_two_ranges(a, b, cx, dx, s2)
        nxx, nyy, nxy = select(both, rxx, nxx), select(both, ryy, nyy), select(both, rxy, nxy)
        nxf, nyf, nff = select(both, 0.0, nxf), select(both, 0.0, nyf), select(both, ff, nff)
        nex = select(both, g00 * n1 + g01 * n2, nex)
        ney = select(both, g10 * n1 + g11 * n2, ney)
        nef = select(both, ef, nef)
        if biased:
            nmx, nmy, nmf = select(both, 0.0, nmx), select(both, 0.0, nmy), select(both, mf, nmf)
    xx, yy, xy, xf, yf, ff, ex, ey, ef = nxx, nyy, nxy, nxf, nyf, nff, nex, ney, nef
    mx, my, mf = nmx, nmy, nmf
    if paper:  # a fix restarts the growth from its ellipse
        used = (v1 > 0) | (v2 > 0)
        fxx, fyy, fxy = select(used, xx, fxx), select(used, yy, fyy), select(used, xy, fxy)
        fxf, fyf = select(used, xf, fxf), select(used, yf, fyf)
        s_fix = select(used, 0.0, s_fix)
    return ((xx, xy, xf, yy, yf, ff, ex, ey, ef, mx, my, mf, fxx, fxy, fxf, fyy, fyf, s_fix, worst),
            across, mu)


def _constants(rb: RobotConfig) -> tuple:
    """The constants of :func:`event_step` for a robot configuration, and the turn rate."""
    sigma = rb.range_sensor.sigma
    k_l, k_r, d = rb.odometry_noise.k_left, rb.odometry_noise.k_right, rb.wheel_base
    a_c, b_c, q_c = (k_l + k_r) / 4, (k_r - k_l) / (2 * d), (k_l + k_r) / d**2
    beta = b_c / q_c if q_c > 0 else 0.0
    u_rate = max(a_c - beta * beta * q_c, 0.0)
    gamma = math.sqrt((k_l + k_r) / 4.0)  # paper model: σ(s) = σ_fix + γ s (odometry.paper_growth)
    # systematic errors (Borenstein): the true robot turns κ rad per metre of a nominal straight run
    d_lr, d_rr = wheel_diameters(1.0, rb.systematic.diameter_ratio)
    kappa = (d_rr - d_lr) / (rb.systematic.wheel_base_ratio * d)
    biased = kappa != 0.0 or rb.systematic.wheel_base_ratio != 1.0
    return (a_c, b_c, q_c, beta, math.sqrt(q_c), math.sqrt(q_c / 12), math.sqrt(u_rate), sigma, sigma**2, gamma,
            kappa, rb.error_model == "paper", bool(biased), rb.fix == "reset")


class EventArrays(NamedTuple):
    """Flat per-event parameters of every robot (robot-major, time order), one null event last.

    Robot i's events are ``r_first[i] : r_first[i] + r_count[i]``. ``h`` indexes the range rows
    (h1x, h1y, h2x, h2y, r1, r2, v1, v2), whose last entry is the null row (no fix).
    """

    ds: np.ndarray
    c: np.ndarray
    s: np.ndarray
    tv: np.ndarray
    first: np.ndarray
    tf: np.ndarray
    tbx: np.ndarray
    tby: np.ndarray
    h: np.ndarray
    end: np.ndarray
    pass_: np.ndarray
    h1x: np.ndarray
    h1y: np.ndarray
    h2x: np.ndarray
    h2y: np.ndarray
    r1: np.ndarray
    r2: np.ndarray
    v1: np.ndarray
    v2: np.ndarray
    r_first: np.ndarray
    r_count: np.ndarray


def initial_state(n_rob: int, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """State (:data:`STATE_FIELDS`, n_rob) at the first departure: a fix-sized covariance σ² I in
    position, (0.5°)² in heading, and a sampled error e from it."""
    st = np.zeros((len(STATE_FIELDS), n_rob))
    st[0] = st[3] = sigma**2
    st[5] = math.radians(0.5) ** 2
    st[6], st[7] = rng.standard_normal(n_rob) * sigma, rng.standard_normal(n_rob) * sigma
    st[8] = rng.standard_normal(n_rob) * math.radians(0.5)
    st[12:17] = st[[0, 1, 2, 3, 4]]
    return st


CHUNK = 2048  # events per robot drawn and advanced at a time (the noise is drawn per chunk, so this fixes the stream)


def advance(ev: EventArrays, state: np.ndarray, consts: tuple, rng: np.random.Generator, n_pass: int, *,
            kernel: str | None = None, keep_events: bool = False):
    """Advance every robot's state over all its events; returns (records, ev_across, ev_mu).

    ``records`` (n_pass, :data:`REC_FIELDS`) holds each pass's end state; with ``keep_events`` the
    σ across and bias μ at every event (flat, null last) are returned too, else None. The wheel and
    range noise is drawn as standard normals of shape (events, 6, robots), CHUNK events at a time:
    both kernels consume the same draws. ``state`` is advanced in place.
    """
    n_rob = state.shape[1]
    n_ev = len(ev.ds) - 1
    rec = np.zeros((n_pass, len(REC_FIELDS)))
    ev_across = np.zeros(n_ev + 1) if keep_events else np.zeros(0)
    ev_mu = np.zeros(n_ev + 1) if keep_events else np.zeros(0)
    n_iter = int(ev.r_count.max()) if n_rob else 0
    name = kernel_name(kernel, n_iter)
    if name == "numba":
        try:
            from ._fleet_numba import advance_chunk
        except ImportError:  # numba present but unusable (e.g. built for another NumPy): the same numbers
            name = "numpy"
    for j0 in range(0, n_iter, CHUNK):
        j1 = min(j0 + CHUNK, n_iter)
        noise = rng.standard_normal((j1 - j0, 6, n_rob))
        if name == "numba":
            advance_chunk(ev, j0, j1, noise, state, consts, rec, ev_across, ev_mu, keep_events)
        else:
            _advance_chunk_numpy(ev, j0, j1, noise, state, consts, rec, ev_across, ev_mu, keep_events)
    return rec, (ev_across if keep_events else None), (ev_mu if keep_events else None)


def _advance_chunk_numpy(ev, j0, j1, noise, state, consts, rec, ev_across, ev_mu, keep_events):
    """Events j0..j1 of every robot, each event one call of :func:`event_step` on arrays over robots."""
    n_ev = len(ev.ds) - 1
    jj = np.arange(j0, j1)
    grid = np.where(jj[:, None] < ev.r_count[None, :], ev.r_first[None, :] + jj[:, None], n_ev)  # (J, robots)
    g = [arr[grid] for arr in (ev.ds, ev.c, ev.s, ev.tv, ev.first, ev.tf, ev.tbx, ev.tby)]
    g_h, g_end = ev.h[grid], ev.end[grid]
    g += [col[g_h] for col in (ev.h1x, ev.h1y, ev.h2x, ev.h2y, ev.r1, ev.r2, ev.v1, ev.v2)]
    st = tuple(state)
    for k in range(len(jj)):
        z = noise[k]
        st, across, mu = event_step(st, *(col[k] for col in g), z[0], z[1], z[2], z[3], z[4], z[5], consts)
        if keep_events:
            ev_across[grid[k]] = across
            ev_mu[grid[k]] = mu
        end = g_end[k]
        if end.any():
            r = np.flatnonzero(end)
            rec[ev.pass_[grid[k, r]]] = np.vstack(st[:9] + (st[18], across))[:, r].T
    state[:] = np.array(st)


def fleet_position_errors(scenario: Scenario, net: RoadNetwork, log: FleetErrorLog, rng: np.random.Generator,
                          *, resolution: float = 0.5, kernel: str | None = None) -> ErrorStats:
    """Advance every robot's error state along its logged traversals; per-element statistics.

    Every robot's passes become one flat list of events (:func:`_events`); :func:`advance` runs
    them through :func:`event_step`, compiled (numba) or batched over robots (NumPy), selected by
    :func:`kernel_name`. The covariance is kept as its six distinct entries (xx, xy, xφ, yy, yφ, φφ).
    """
    rb = scenario.robot or RobotConfig()
    sens = rb.range_sensor
    period, sigma = sens.period, sens.sigma
    k_l, k_r, d = rb.odometry_noise.k_left, rb.odometry_noise.k_right, rb.wheel_base
    turn_rate = (k_l + k_r) / (2 * d)
    consts = _constants(rb)
    biased = consts[12]
    # systematic errors: a nominal turn Δθ turns Δθ/E_b and moves the centre by (D_R − D_L)/D · d/4 per radian
    d_lr, d_rr = wheel_diameters(1.0, rb.systematic.diameter_ratio)
    e_b = rb.systematic.wheel_base_ratio
    spin_shift = (d_rr - d_lr) * d / 4.0
    tol = scenario.localization.tolerance.across if scenario.localization else None
    lms = np.array([[m.x, m.y] for m in scenario.network.landmarks], dtype=float).reshape(-1, 2)
    vis = Visibility(lms, scenario.network.obstacles, sens.max_range)
    table = _FixTable(net, vis, sigma, resolution)
    robot = np.array(log.robot, dtype=np.int64)
    arc = np.array(log.arc, dtype=np.int64)
    t0 = np.array(log.t0, dtype=float)
    t1 = np.array(log.t1, dtype=float)
    n_pass = len(robot)
    if n_pass == 0:
        return _stats(net, np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0))
    table.ensure(arc)
    order = np.lexsort((t0, robot))
    robot, arc, t0, t1 = robot[order], arc[order], t0[order], t1[order]
    dxy = net.xy[net.head] - net.xy[net.tail]
    arc_heading = np.arctan2(dxy[:, 1], dxy[:, 0])
    arc_len = np.hypot(dxy[:, 0], dxy[:, 1])
    ev_pass, ev_s, ev_kind = _events(robot, arc, t0, t1, arc_len, period)
    ev_arc = arc[ev_pass]
    n_ev = len(ev_pass)
    ev_first = np.r_[True, ev_pass[1:] != ev_pass[:-1]]
    fi = np.flatnonzero(ev_first)  # pass p starts at fi[p]
    ends = np.flatnonzero(ev_kind == 2)  # and ends at ends[p]
    # turn at the first event of a pass: the heading change from the robot's previous pass
    first_pass = np.r_[True, robot[1:] != robot[:-1]]
    prev_heading = np.r_[0.0, arc_heading[arc][:-1]]
    sturn = np.where(first_pass, 0.0, np.angle(np.exp(1j * (arc_heading[arc] - prev_heading))))
    hrows = np.concatenate([table.h.reshape(-1, 6)[:, [0, 1, 3, 4]], np.zeros((1, 4))])  # h1x h1y h2x h2y
    null_h = len(hrows) - 1
    h1x, h1y, h2x, h2y = (hrows[:, i].copy() for i in range(4))
    v1_tab, v2_tab = (h1x != 0) | (h1y != 0), (h2x != 0) | (h2y != 0)
    ev_robot = robot[ev_pass]
    r_first = np.flatnonzero(np.r_[True, ev_robot[1:] != ev_robot[:-1]])
    r_count = np.diff(np.r_[r_first, n_ev])
    # the records in the order the passes end (event rank, then robot), as the statistics sum them
    pass_robot = np.searchsorted(r_first, ends, side="right") - 1
    passes = np.lexsort((pass_robot, ends - r_first[pass_robot]))
    slot = np.empty(n_pass, dtype=np.int64)
    slot[passes] = np.arange(n_pass)

    def per_event(values, null, dtype=float):  # flat per-event values, and the null event (no motion, no fix) last
        out = np.empty(n_ev + 1, dtype=dtype)
        out[:-1] = values
        out[-1] = null
        return out

    def at_first(per_pass):  # a per-pass value at the first event of each pass, 0 elsewhere
        out = np.zeros(n_ev + 1)
        out[fi] = per_pass
        return out

    ds = np.empty(n_ev + 1)
    ds[0], ds[-1] = ev_s[0], 0.0
    np.subtract(ev_s[1:], ev_s[:-1], out=ds[1:-1])
    ds[fi] = ev_s[fi]
    ev_h = table.offset[ev_arc] + np.clip(np.round(ev_s / resolution).astype(np.int64), 0, table.count[ev_arc] - 1)
    ev_h[ends] = null_h
    pass_slot = np.full(n_ev + 1, -1, dtype=np.int64)
    pass_slot[ends] = slot
    # systematic bias of the turn: heading Δθ (1 − 1/E_b), position −spin_shift ∫(cos θ, sin θ) dθ
    sturn_ev = at_first(sturn)
    ev = EventArrays(
        ds=ds, c=per_event(np.cos(arc_heading)[ev_arc], 1.0), s=per_event(np.sin(arc_heading)[ev_arc], 0.0),
        tv=at_first(np.abs(sturn) * turn_rate), first=per_event(ev_first, False, bool),
        tf=sturn_ev * (1.0 - 1.0 / e_b),
        tbx=at_first(-spin_shift * (np.sin(prev_heading + sturn) - np.sin(prev_heading))),
        tby=at_first(-spin_shift * (np.cos(prev_heading) - np.cos(prev_heading + sturn))),
        h=per_event(ev_h, null_h, np.int64), end=per_event(ev_kind == 2, False, bool), pass_=pass_slot,
        h1x=h1x, h1y=h1y, h2x=h2x, h2y=h2y,
        r1=np.where(v1_tab, sigma**2, 1e12), r2=np.where(v2_tab, sigma**2, 1e12),
        v1=v1_tab.astype(float), v2=v2_tab.astype(float), r_first=r_first, r_count=r_count,
    )
    state = initial_state(len(r_first), sigma, rng)
    rec, ev_across, ev_mu = advance(ev, state, consts, rng, n_pass, kernel=kernel, keep_events=biased)
    sec_hw = np.array([half_width(sec.width, tol) for sec in net.sections])
    pm = rec[:, [0, 1, 2, 1, 3, 4, 2, 4, 5]].reshape(-1, 3, 3)
    e = rec[:, 6:9]
    nees = np.einsum("ni,ni->n", e, np.linalg.solve(pm, e[:, :, None])[..., 0])
    worst = rec[:, 9]
    if biased:  # the probability at the worst point of a pass: the largest over its events
        p_ev = violation_probability(ev_across[:-1], sec_hw[net.arc_section[ev_arc]], ev_mu[:-1])
        p_pass = np.maximum.reduceat(p_ev, fi)[passes]
    else:
        p_pass = violation_probability(worst, sec_hw[net.arc_section[arc[passes]]])
    stats = _stats(net, arc[passes], worst, rec[:, 10], nees, p_pass)
    nees_by_pass = np.empty(n_pass)
    nees_by_pass[passes] = nees
    stats.nees_last = nees_by_pass[np.flatnonzero(np.r_[robot[1:] != robot[:-1], True])]  # by robot id
    return stats


def _stats(net: RoadNetwork, arcs, worst, end_sigma, nees, p_pass) -> ErrorStats:
    """Per node and section: passes, mean and max σ across, p_violation (mean of the passes'; sections
    only), mean NEES (node rows: of the passes that end there, the NEES being taken at a pass's end)."""
    secs = net.arc_section[arcs]
    heads = net.head[arcs]
    sec_n = np.bincount(secs, minlength=net.n_sections).astype(float)
    sec_sum = np.bincount(secs, worst, minlength=net.n_sections)
    sec_max = np.zeros(net.n_sections)
    np.maximum.at(sec_max, secs, worst)
    sec_viol = np.bincount(secs, p_pass, minlength=net.n_sections)
    sec_nees = np.bincount(secs, nees, minlength=net.n_sections)
    node_n = np.bincount(heads, minlength=net.n_nodes).astype(float)
    node_sum = np.bincount(heads, end_sigma, minlength=net.n_nodes)
    node_max = np.zeros(net.n_nodes)
    np.maximum.at(node_max, heads, end_sigma)
    node_nees = np.bincount(heads, nees, minlength=net.n_nodes)  # a pass's NEES is taken at its end: the node
    rows = []
    for i, nid in enumerate(net.node_ids):
        n = node_n[i]
        # p_violation stays empty: a node has no width (the violation is of a section's corridor)
        rows.append(("node", nid, int(n), node_sum[i] / n if n else math.nan, node_max[i] if n else math.nan,
                     math.nan, node_nees[i] / n if n else math.nan))
    for sec in net.sections:
        n = sec_n[sec.index]
        pv = sec_viol[sec.index] / n if n else math.nan
        rows.append(("section", sec.id, int(n), sec_sum[sec.index] / n if n else math.nan,
                     sec_max[sec.index] if n else math.nan, pv, sec_nees[sec.index] / n if n else math.nan))
    total = sec_n.sum()
    return ErrorStats(rows=rows, passes=int(total), nees_mean=float(sec_nees.sum() / total) if total else math.nan,
                      nees_last=np.zeros(0))


