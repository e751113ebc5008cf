"""Every robot's position-error state in the fleet simulation.

The simulation logs each section traversal (robot, arc, start, end) — one tuple, no SimPy
event per sample. Afterwards the error states of all robots are advanced together, one
traversal index at a time, as batched numpy operations over robots:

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

import math
from dataclasses import dataclass

import numpy as np

from ..network import RoadNetwork
from ..scenario import RobotConfig, Scenario
from .landmarks import Visibility
from .odometry import wheel_diameters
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

    def ensure(self, arcs: np.ndarray) -> None:
        """Tabulate the arcs not yet in the table (vectorised over places and landmark pairs)."""
        for a in np.unique(arcs):
            if self.offset[a] >= 0:
                continue
            u, v = self.net.tail[a], self.net.head[a]
            p0, p1 = self.net.xy[u], self.net.xy[v]
            length = float(np.linalg.norm(p1 - p0))
            n = int(math.floor(length / self.res)) + 1
            heading = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
            frac = np.minimum(np.arange(n) * self.res / max(length, 1e-12), 1.0)
            pts = p0[None, :] + (p1 - p0)[None, :] * frac[:, None]
            self.offset[a] = self.size
            self.count[a] = n
            self.h_parts.append(self._best_pairs(pts, np.array([-math.sin(heading), math.cos(heading)])))
            self.size += n
        self.h = np.concatenate(self.h_parts) if self.h_parts else np.zeros((0, 2, 3))

    def _best_pairs(self, pts: np.ndarray, normal: np.ndarray) -> np.ndarray:
        """H rows (n, 2, 3) of the pair with the smallest fix σ across, per place."""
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
        if m >= 2:
            i, j = np.triu_indices(m, 1)
            ui, uj = units[:, i], units[:, j]  # (n, pairs, 2)
            a = ui[..., 0] ** 2 + uj[..., 0] ** 2
            b = ui[..., 0] * ui[..., 1] + uj[..., 0] * uj[..., 1]
            c = ui[..., 1] ** 2 + uj[..., 1] ** 2
            det = a * c - b * b  # sin²γ of the pair
            nx, ny = normal
            ok = (det > 1e-12) & vis[:, i] & vis[:, j]
            with np.errstate(divide="ignore", invalid="ignore"):
                score = np.where(ok, (c * nx * nx - 2 * b * nx * ny + a * ny * ny) / det, np.inf)
            best = np.argmin(score, axis=1)
            has = np.isfinite(score[np.arange(n), best])
            rows = np.flatnonzero(has)
            out[rows, 0, :2] = units[rows, i[best[rows]]]
            out[rows, 1, :2] = units[rows, j[best[rows]]]
        else:
            has = np.zeros(n, dtype=bool)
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
    rank = np.arange(len(ev_pass)) - offset[ev_pass]
    st = n_stand[ev_pass]
    kind = np.where(rank < st, 0, np.where(rank < st + n_move[ev_pass], 1, 2))
    m = m_lo[ev_pass] + (rank - st)
    speed = arc_len[arc] / np.maximum(t1 - t0, 1e-12)
    s = np.where(kind == 1, (tf[ev_pass] + m * period - t0[ev_pass]) * speed[ev_pass], 0.0)
    s = np.where(kind == 2, arc_len[arc][ev_pass], np.clip(s, 0.0, arc_len[arc][ev_pass]))
    return ev_pass, s, kind


def fleet_position_errors(scenario: Scenario, net: RoadNetwork, log: FleetErrorLog, rng: np.random.Generator,
                          *, resolution: float = 0.5) -> ErrorStats:
    """Advance every robot's error state along its logged traversals; per-element statistics.

    All robots advance together one event at a time (event j of every robot), each event a
    fixed sequence of elementwise numpy operations on arrays over robots; the covariance is
    kept as its six distinct entries (xx, xy, xφ, yy, yφ, φφ).
    """
    rb = scenario.robot or RobotConfig()
    sens = rb.range_sensor
    period, sigma = sens.period, sens.sigma
    k_l, k_r, d = rb.odometry_noise.k_left, rb.odometry_noise.k_right, rb.wheel_base
    a_c, b_c, q_c = (k_l + k_r) / 4, (k_r - k_l) / (2 * d), (k_l + k_r) / d**2
    beta = b_c / q_c if q_c > 0 else 0.0
    u_rate = max(a_c - beta * beta * q_c, 0.0)
    turn_rate = (k_l + k_r) / (2 * d)
    reset = rb.fix == "reset"
    paper = rb.error_model == "paper"
    gamma = math.sqrt((k_l + k_r) / 4.0)  # paper model: σ(s) = σ_fix + γ s (odometry.paper_growth)
    # systematic errors (Borenstein): the true robot turns κ rad per metre of a nominal straight run,
    # a nominal turn Δθ turns Δθ/E_b and moves the centre by (D_R − D_L)/D · d/4 per radian
    d_lr, d_rr = wheel_diameters(1.0, rb.systematic.diameter_ratio)
    e_b = rb.systematic.wheel_base_ratio
    kappa = (d_rr - d_lr) / (e_b * d)
    spin_shift = (d_rr - d_lr) * d / 4.0
    biased = kappa != 0.0 or e_b != 1.0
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
    # turn at the first event of a pass: the heading change from the robot's previous pass
    first_pass = np.r_[True, robot[1:] != robot[:-1]]
    prev_heading = np.r_[0.0, arc_heading[arc][:-1]]
    sturn = np.where(first_pass, 0.0, np.angle(np.exp(1j * (arc_heading[arc] - prev_heading))))
    turn = np.abs(sturn)
    ev_first = np.r_[True, ev_pass[1:] != ev_pass[:-1]]
    ev_turnvar = np.where(ev_first, turn[ev_pass] * turn_rate, 0.0)
    # systematic bias of the turn: heading Δθ (1 − 1/E_b), position −spin_shift ∫(cos θ, sin θ) dθ
    ev_sturn = np.where(ev_first, sturn[ev_pass], 0.0)
    ev_prev = np.where(ev_first, prev_heading[ev_pass], 0.0)
    ev_tbx = np.where(ev_first, -spin_shift * (np.sin(ev_prev + ev_sturn) - np.sin(ev_prev)), 0.0)
    ev_tby = np.where(ev_first, -spin_shift * (np.cos(ev_prev) - np.cos(ev_prev + ev_sturn)), 0.0)
    sec_hw = np.array([half_width(sec.width, tol) for sec in net.sections])
    ev_hw = sec_hw[net.arc_section[ev_arc]]
    ev_ds = np.where(ev_first, ev_s, ev_s - np.r_[0.0, ev_s[:-1]])
    ev_hd = arc_heading[ev_arc]
    ev_h = np.where(ev_kind == 2, -1, table.offset[ev_arc] + np.clip(np.round(ev_s / resolution).astype(np.int64),
                                                                       0, table.count[ev_arc] - 1))
    # flat per-event parameters, with one extra "null" event (no motion, no fix) at the end
    n_ev = len(ev_pass)
    hrows = np.concatenate([table.h.reshape(-1, 6)[:, [0, 1, 3, 4]], np.zeros((1, 4))])  # h1x h1y h2x h2y
    null_h = len(hrows) - 1
    ev_h = np.where(ev_h < 0, null_h, ev_h)
    e_ds = np.append(ev_ds, 0.0)
    e_c = np.append(np.cos(ev_hd), 1.0)
    e_s = np.append(np.sin(ev_hd), 0.0)
    e_tv = np.append(ev_turnvar, 0.0)
    e_tf = np.append(ev_sturn * (1.0 - 1.0 / e_b), 0.0)
    e_tbx, e_tby = np.append(ev_tbx, 0.0), np.append(ev_tby, 0.0)
    e_hw = np.append(ev_hw, 1.0)
    e_h = np.append(ev_h, null_h)
    e_end = np.append(ev_kind == 2, False)
    e_first = np.append(ev_first, False)
    e_pass = np.append(ev_pass, -1)
    h1x, h1y, h2x, h2y = (hrows[:, i] for i in range(4))
    v1_tab, v2_tab = (h1x != 0) | (h1y != 0), (h2x != 0) | (h2y != 0)
    r1_tab, r2_tab = np.where(v1_tab, sigma**2, 1e12), np.where(v2_tab, sigma**2, 1e12)
    # per robot: its events are a contiguous range
    ev_robot = robot[ev_pass]
    r_first = np.flatnonzero(np.r_[True, ev_robot[1:] != ev_robot[:-1]])
    r_count = np.diff(np.r_[r_first, len(ev_robot)])
    n_rob = len(r_first)
    s2 = sigma**2
    xx = np.full(n_rob, s2)
    yy = np.full(n_rob, s2)
    ff = np.full(n_rob, math.radians(0.5) ** 2)
    xy = np.zeros(n_rob)
    xf = np.zeros(n_rob)
    yf = np.zeros(n_rob)
    ex, ey = rng.standard_normal(n_rob) * sigma, rng.standard_normal(n_rob) * sigma
    ef = rng.standard_normal(n_rob) * math.radians(0.5)
    worst = np.zeros(n_rob)
    pworst = np.zeros(n_rob)
    mx, my, mf = np.zeros(n_rob), np.zeros(n_rob), np.zeros(n_rob)  # deterministic bias of the estimate
    fxx, fyy, fxy, fxf, fyf = xx.copy(), yy.copy(), xy.copy(), xf.copy(), yf.copy()  # paper: cov at the last fix
    s_fix = np.zeros(n_rob)
    rec_pass, rec_worst, rec_end, rec_nees, rec_p = [], [], [], [], []
    sq_q = math.sqrt(q_c)
    sq_q12 = math.sqrt(q_c / 12)
    sq_u = math.sqrt(u_rate)
    n_iter = int(r_count.max())
    chunk = 2048
    for j0 in range(0, n_iter, chunk):
        jj = np.arange(j0, min(j0 + chunk, n_iter))
        grid = np.where(jj[:, None] < r_count[None, :], r_first[None, :] + jj[:, None], n_ev)  # (J, robots)
        g_ds, g_c, g_s, g_tv = e_ds[grid], e_c[grid], e_s[grid], e_tv[grid]
        g_h, g_end, g_first = e_h[grid], e_end[grid], e_first[grid]
        g_tf, g_tbx, g_tby, g_hw = e_tf[grid], e_tbx[grid], e_tby[grid], e_hw[grid]
        noise = rng.standard_normal((len(jj), 6, n_rob))
        for k in range(len(jj)):
            ds, c, sn, tv, hid = g_ds[k], g_c[k], g_s[k], g_tv[k], g_h[k]
            z = noise[k]
            worst[g_first[k]] = 0.0
            pworst[g_first[k]] = 0.0
            # the turn at the node
            ff = ff + tv
            ef = ef + np.sqrt(tv) * z[3]
            fx, fy = -ds * sn, ds * c
            ds2 = ds * ds
            cc, ss, cs = c * c, sn * sn, c * sn
            if paper:  # §3.1: the ellipse of the last fix kept, σ = σ_fix + γ s; heading variance q s
                s_fix = s_fix + ds
                sig0 = np.sqrt(np.maximum((fxx + fyy) / 2, 0.0))
                pos = sig0 > 0
                scale = np.where(pos, ((sig0 + gamma * s_fix) / np.where(pos, sig0, 1.0)) ** 2, 0.0)
                iso = np.where(pos, 0.0, (gamma * s_fix) ** 2)
                xx, yy, xy = fxx * scale + iso, fyy * scale + iso, fxy * scale
                xf, yf = fxf * np.sqrt(scale), fyf * np.sqrt(scale)
                ff = ff + q_c * ds
            else:  # straight: P' = F P F' + R Q R', F = I + f e3'
                qu, quv, quf = a_c * ds, b_c * ds2 / 2, b_c * ds
                qv, qvf, qf = q_c * ds2 * ds / 3, q_c * ds2 / 2, q_c * ds
                xx = xx + 2 * fx * xf + fx * fx * ff + cc * qu - 2 * cs * quv + ss * qv
                yy = yy + 2 * fy * yf + fy * fy * ff + ss * qu + 2 * cs * quv + cc * qv
                xy = xy + fx * yf + fy * xf + fx * fy * ff + cs * (qu - qv) + (cc - ss) * quv
                xf = xf + fx * ff + c * quf - sn * qvf
                yf = yf + fy * ff + sn * quf + c * qvf
                ff = ff + qf
            if biased:
                # e = estimate − truth gains the true robot's deterministic drift: at the turn, then on the
                # straight (the truth bends left by κ s²/2 and turns by κ s)
                bx = g_tbx[k] + sn * kappa * ds2 / 2
                by = g_tby[k] - c * kappa * ds2 / 2
                mf = mf + g_tf[k]
                ef = ef + g_tf[k]
                mx, my = mx + fx * mf + bx, my + fy * mf + by
                ex, ey = ex + bx, ey + by  # (the F part of e is added below)
                mf = mf - kappa * ds  # (e's heading drifts likewise, after its F part below)
            rds = np.sqrt(ds)
            wphi = sq_q * rds * z[1]
            wv = ds / 2 * wphi + sq_q12 * rds * ds * z[2]
            wu = beta * wphi + sq_u * rds * z[0]
            ex = ex + fx * ef + c * wu - sn * wv
            ey = ey + fy * ef + sn * wu + c * wv
            ef = ef + wphi
            if biased:
                ef = ef - kappa * ds
            across = np.sqrt(np.maximum(ss * xx - 2 * cs * xy + cc * yy, 0.0))
            np.maximum(worst, across, out=worst)
            if biased:  # the probability at the worst point: evaluated at every sensor instant
                np.maximum(pworst, violation_probability(across, g_hw[k], -sn * mx + c * my), out=pworst)
            # the fix (a null row gives K = 0: an exact no-op)
            a, b, cx, dx = h1x[hid], h1y[hid], h2x[hid], h2y[hid]
            a1x, a1y, a1f = a * xx + b * xy, a * xy + b * yy, a * xf + b * yf
            a2x, a2y, a2f = cx * xx + dx * xy, cx * xy + dx * yy, cx * xf + dx * yf
            s00 = a1x * a + a1y * b + r1_tab[hid]
            s11 = a2x * cx + a2y * dx + r2_tab[hid]
            s01 = a1x * cx + a1y * dx
            inv_det = 1.0 / (s00 * s11 - s01 * s01)
            i00, i11, i01 = s11 * inv_det, s00 * inv_det, -s01 * inv_det
            kx1, kx2 = a1x * i00 + a2x * i01, a1x * i01 + a2x * i11
            ky1, ky2 = a1y * i00 + a2y * i01, a1y * i01 + a2y * i11
            kf1, kf2 = a1f * i00 + a2f * i01, a1f * i01 + a2f * i11
            n1 = z[4] * (sigma * v1_tab[hid])
            n2 = z[5] * (sigma * v2_tab[hid])
            in1 = n1 - (a * ex + b * ey)
            in2 = n2 - (cx * ex + dx * ey)
            nxx = xx - (kx1 * a1x + kx2 * a2x)
            nyy = yy - (ky1 * a1y + ky2 * a2y)
            nxy = xy - (kx1 * a1y + kx2 * a2y)
            nxf = xf - (kx1 * a1f + kx2 * a2f)
            nyf = yf - (ky1 * a1f + ky2 * a2f)
            nff = ff - (kf1 * a1f + kf2 * a2f)
            if biased:  # the mean innovation is −H m
                bi1, bi2 = -(a * mx + b * my), -(cx * mx + dx * my)
                nmx, nmy = mx + kx1 * bi1 + kx2 * bi2, my + ky1 * bi1 + ky2 * bi2
                nmf = mf + kf1 * bi1 + kf2 * bi2
            nex = ex + kx1 * in1 + kx2 * in2
            ney = ey + ky1 * in1 + ky2 * in2
            nef = ef + kf1 * in1 + kf2 * in2
            if reset:  # replace the position by the fix where both ranges exist
                both = v1_tab[hid] & v2_tab[hid]
                dt = a * dx - b * cx
                safe = np.where(both, dt, 1.0)
                g00, g01, g10, g11 = dx / safe, -b / safe, -cx / safe, a / safe
                nxx = np.where(both, s2 * (g00 * g00 + g01 * g01), nxx)
                nyy = np.where(both, s2 * (g10 * g10 + g11 * g11), nyy)
                nxy = np.where(both, s2 * (g00 * g10 + g01 * g11), nxy)
                nxf, nyf, nff = np.where(both, 0.0, nxf), np.where(both, 0.0, nyf), np.where(both, ff, nff)
                nex = np.where(both, g00 * n1 + g01 * n2, nex)
                ney = np.where(both, g10 * n1 + g11 * n2, ney)
                nef = np.where(both, ef, nef)
                if biased:
                    nmx, nmy, nmf = np.where(both, 0.0, nmx), np.where(both, 0.0, nmy), np.where(both, mf, nmf)
            xx, yy, xy, xf, yf, ff, ex, ey, ef = nxx, nyy, nxy, nxf, nyf, nff, nex, ney, nef
            if biased:
                mx, my, mf = nmx, nmy, nmf
            if paper:  # a fix restarts the growth from its ellipse
                used = v1_tab[hid] | v2_tab[hid]
                fxx, fyy, fxy = np.where(used, xx, fxx), np.where(used, yy, fyy), np.where(used, xy, fxy)
                fxf, fyf = np.where(used, xf, fxf), np.where(used, yf, fyf)
                s_fix = np.where(used, 0.0, s_fix)
            # pass end: record σ across (max over the pass and at the end) and NEES
            end = g_end[k]
            if end.any():
                r = np.flatnonzero(end)
                pm = np.stack([np.stack([xx[r], xy[r], xf[r]], 1), np.stack([xy[r], yy[r], yf[r]], 1),
                               np.stack([xf[r], yf[r], ff[r]], 1)], 1)
                ev = np.stack([ex[r], ey[r], ef[r]], 1)
                nees = np.einsum("ni,ni->n", ev, np.linalg.solve(pm, ev[:, :, None])[..., 0])
                rec_pass.append(e_pass[grid[k, r]])
                rec_worst.append(worst[r].copy())
                rec_end.append(across[r])
                rec_nees.append(nees)
                rec_p.append(pworst[r].copy() if biased else violation_probability(worst[r], g_hw[k][r]))
    passes = np.concatenate(rec_pass)
    stats = _stats(net, arc[passes], np.concatenate(rec_worst), np.concatenate(rec_end), np.concatenate(rec_nees),
                   np.concatenate(rec_p))
    last = {}
    for pss, nees in zip(robot[passes], np.concatenate(rec_nees)):
        last[int(pss)] = float(nees)
    stats.nees_last = np.array([last[k] for k in sorted(last)])
    return stats


def _stats(net: RoadNetwork, arcs, worst, end_sigma, nees, p_pass) -> ErrorStats:
    """Per node and section: passes, mean and max σ across, p_violation (mean of the passes'), mean NEES."""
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
    rows = []
    for i, nid in enumerate(net.node_ids):
        n = node_n[i]
        rows.append(("node", nid, int(n), node_sum[i] / n if n else math.nan, node_max[i] if n else math.nan,
                     math.nan, math.nan))
    for sec in net.sections:
        n = sec_n[sec.index]
        pv = sec_viol[sec.index] / n if n else math.nan
        rows.append(("section", sec.id, int(n), sec_sum[sec.index] / n if n else math.nan,
                     sec_max[sec.index] if n else math.nan, pv, sec_nees[sec.index] / n if n else math.nan))
    total = sec_n.sum()
    return ErrorStats(rows=rows, passes=int(total), nees_mean=float(sec_nees.sum() / total) if total else math.nan,
                      nees_last=np.zeros(0))


