"""The queueing formulas of the congestion fixed point: occupancy laws, the own stream's spacing, residuals.

Plain functions of numbers (seconds, robots per second, probabilities), used by
:func:`robotraffic.loads.congestion.fixed_point.predict_congestion` (docs/loads.md, "Predicted q").
"""

from __future__ import annotations

import math

import numpy as np


def _occupancy_tail(c: int, carried: float, phi: float = 0.0) -> tuple[float, float]:
    """P(N ≥ c), P(N = c − 1) of c places carrying ``carried`` robots on average (< c), when a
    fraction ``phi`` of the arrivals that find all places taken queue (the rest go elsewhere).

    Birth-death law with offered load A: π_n ∝ A^n / n! for n ≤ c, then π_{c+k} = π_c (φA/c)^k,
    so P(N ≥ c) = π_c / (1 − φA/c) — Erlang's loss law for φ = 0, Erlang's delay law (C) for
    φ = 1. A solves A (1 − (1 − φ) P(N ≥ c)) = carried (every queued robot is served).
    """
    law = _occupancy_law(c, carried, phi)
    return law[c], law[c - 1]


def _occupancy_law(c: int, carried: float, phi: float = 0.0) -> list[float]:
    """[P(N = 0), ..., P(N = c − 1), P(N ≥ c)] of the birth-death law of :func:`_occupancy_tail`:
    min(N, c) is the number of the c places taken (robots beyond c wait elsewhere), its mean
    ``carried``."""
    if carried <= 0:
        return [1.0] + [0.0] * c
    if carried >= c:
        return [0.0] * c + [1.0]

    def law(a: float) -> list[float]:
        terms = [1.0]
        for n in range(1, c + 1):
            terms.append(terms[-1] * a / n)
        r = phi * a / c
        tail = terms[c] / (1.0 - r) if r < 1 else math.inf
        tot = sum(terms[:c]) + tail
        return [x / tot for x in terms[:c]] + [tail / tot]

    a = carried
    for _ in range(200):
        p_c = law(a)[c]
        nxt = carried / max(1.0 - (1.0 - phi) * p_c, 1e-12)
        if phi > 0:
            nxt = min(nxt, c * (1 - 1e-9) / phi)  # the queue must stay finite
        if abs(nxt - a) < 1e-12 * max(1.0, a):
            a = nxt
            break
        a = nxt
    return law(a)


def _p_within(g: float, lam: float, pi0: float, tau: float, qw: float, mean_w: float) -> float:
    """P(G < τ + W): G = g + e, e = 0 with probability π0 else Exp(λ); W = 0 with probability
    1 - qw else Exp(mean_w / qw) (a wait at the far end that keeps the section)."""

    def f_det(y: float) -> float:  # P(G < y)
        if y <= g:
            return 0.0
        return pi0 + (1 - pi0) * (1 - math.exp(-lam * (y - g)))

    out = (1 - qw) * f_det(tau)
    if qw > 0 and mean_w > 0:
        m = mean_w / qw
        if tau >= g:
            val = pi0 + (1 - pi0) * (1 - math.exp(-lam * (tau - g)) / (1 + lam * m))
        else:
            val = math.exp(-(g - tau) / m) * (pi0 + (1 - pi0) * (1 - 1 / (1 + lam * m)))
        out += qw * val
    elif qw > 0:
        out += qw * f_det(tau)
    return min(max(out, 0.0), 1.0)


OWN_AHEAD = 2
"""Robots ahead on the arrival arc counted beyond the lanes of a section of several lanes (:func:`_own_law`;
0: only the first robot ahead, :func:`_p_within`). On the two-lane 4 × 4 hall at 1.35 trips/s the simulation's
decisions after an arc of several lanes find 0 / 1 / ≥ 2 robots of their own stream on a* in 56 / 38 / 6 %
(``benchmarks/diag_multilane_decisions.py``): the first robot alone gives no ≥ 2."""

OWN_GRID = 2048  # points of the grid on which :func:`_own_law` follows the robots' summed gaps


def _own_law(c: int, frac: float, g: float, lam: float, pi0: float, tau: float, qw: float,
             mean_w: float) -> list[float]:
    """[P(M = 0), ..., P(M = c − 1), P(M ≥ c)] for M the robots of the own stream — ahead on the same arc
    and gone on to the section — that still hold it, k = 1 … c + :data:`OWN_AHEAD` robots ahead.

    The k-th robot ahead entered the arc G_k = k g + S_k earlier, S_k = e_1 + … + e_k the sum of the
    exponential parts of the gaps (e = 0 with probability π0, else Exp(λ)), took the section with
    probability ``frac`` and still holds it when G_k < τ + W_k (W_k = 0 with probability 1 − qw, else
    Exp(M), M = mean_w / qw: a wait at the far end), each robot's choice and wait independent:

        P(robot k holds | S_k = s) = frac · h(k g + s),   h(x) = 1 for x < τ, qw e^{−(x − τ)/M} beyond.

    The gaps are summed, so the robots' chances are not independent (one long gap sends all the robots
    ahead of it out): the law of M follows S_k and the count together on a grid of :data:`OWN_GRID`
    points over [0, τ + 25 M] (past it no robot holds the section), each e added as its exact masses on
    the grid's cells (Exp(λ) rounded to the nearest point: a recursive filter), h averaged over each point's
    cell (so that the law is continuous in τ); the mass with S = 0 exactly (every gap without its exponential
    part, probability π0^k) is kept apart, at G = k g.
    With k = 1 only it is :func:`_p_within`.
    """
    from scipy.signal import lfilter

    k_max = c + OWN_AHEAD
    if lam <= 0 and pi0 <= 0:  # no robots on the arc: none ahead (not: every gap without its exponential part)
        return [1.0] + [0.0] * c
    big = mean_w / qw if qw > 0 and mean_w > 0 else 0.0
    s_cut = max(tau, 0.0) + 25.0 * big
    law = np.zeros(c + 1)
    if s_cut <= 0 or frac <= 0:
        law[0] = 1.0
        return [float(x) for x in law]
    n = OWN_GRID
    step = s_cut / (n - 1)
    s = step * np.arange(n)
    atom = np.zeros(c + 1)  # mass with S = 0 exactly (every gap so far without its exponential part)
    atom[0] = 1.0
    dens = np.zeros((c + 1, n))  # the rest: mass at (robots counted, S on the grid)
    gone = np.zeros(c + 1)  # mass whose S left the grid: no robot further ahead holds the section
    a = math.exp(-lam * step) if lam > 0 else 1.0
    at0 = 1.0 - math.exp(-0.5 * lam * step) if lam > 0 else 1.0  # Exp(λ) rounded to 0
    w1 = (math.exp(0.5 * lam * step) - math.exp(-0.5 * lam * step)) * a if lam > 0 else 0.0  # ... to j = 1
    for k in range(1, k_max + 1):
        if pi0 < 1 and lam > 0:
            src = dens.copy()
            src[:, 0] += atom
            cont = at0 * src + lfilter([0.0, w1], [1.0, -a], src, axis=1)  # masses a^{j-1} w1 at j ≥ 1
            moved = pi0 * dens + (1 - pi0) * cont
            gone += (1 - pi0) * (src.sum(axis=1) - cont.sum(axis=1))
            dens = moved
            atom = pi0 * atom
        # the atom: G = k g exactly; the grid: h averaged over each point's cell [x − Δ/2, x + Δ/2], so that
        # the law is continuous in τ (a point switching sides of the step would make it, and the fixed
        # point's iterates, jump)
        x0 = k * g
        p_atom = frac * (1.0 if x0 < tau else (qw * math.exp(-(x0 - tau) / big) if big > 0 else 0.0))
        lo = x0 + s - 0.5 * step
        below = np.clip((tau - lo) / step, 0.0, 1.0)
        if big > 0:
            start = np.maximum(lo, tau) - tau
            end = np.maximum(lo + step, tau) - tau
            beyond = qw * big * (np.exp(-start / big) - np.exp(-end / big)) / step
        else:
            beyond = 0.0
        p = frac * (below + beyond)
        for arr, pk in ((dens, p), (atom, p_atom)):
            nxt = arr * (1 - pk)
            nxt[1:] += arr[:-1] * pk
            nxt[c] += arr[c] * pk
            arr[...] = nxt
    law = dens.sum(axis=1) + atom + gone
    law = np.clip(law, 0.0, None)
    return [float(x) for x in law / law.sum()]


def _own_mix(streams: list, c: int, frac: float, tau: float, qw: float, mean_w: float,
             hold_a: float) -> tuple[float, float, list[float] | None]:
    """The own stream's terms when the robots on the arrival arc b come in parts with gaps of their own.

    ``streams`` is [(weight, [(g, λ, π0), …]), …]: a robot of the weight's kind finds ahead of it the
    robots of each listed sub-stream, independently, with gaps G = g + e as in :func:`_p_within` (e = 0
    with probability π0, else Exp(λ)). On an arc of several lanes fed by a one-lane section f the robots
    that came through f are spaced by f (g the time to cross f, π0 the chance of having waited behind the
    robot ahead), the others not (g the spacing of b's node, λ the rest of b's flow) — issue 11's
    stranger ladder: robots from a one-lane rail onto a two-lane rung found their own stream on the
    single-lane spur ahead 0.002 of the time, the unspaced model said 0.066.

    Returns (P(some robot of the own stream holds a), Σ frac · E[(τ − G)^+] (for the release rate),
    and for c > 1 lanes the law [P(M = 0), …, P(M ≥ c)] of their number, the sub-streams' laws
    (:func:`_own_law`) convolved) — a weighted mean over the kinds. One kind with one sub-stream is
    :func:`_p_within` / :func:`_own_law` itself.
    """
    if len(streams) == 1 and len(streams[0][1]) == 1:  # one kind, one sub-stream: the plain terms
        g, lam, pi0 = streams[0][1][0]
        return (frac * _p_within(g, lam, pi0, tau, qw, mean_w), frac * _own_residual(g, lam, pi0, hold_a),
                _own_law(c, frac, g, lam, pi0, tau, qw, mean_w) if c > 1 else None)
    own, res = 0.0, 0.0
    law = np.zeros(c + 1) if c > 1 else None
    for w, parts in streams:
        if w <= 0:
            continue
        none = 1.0
        kind_law = None
        for g, lam, pi0 in parts:
            if lam <= 0 and pi0 <= 0:  # a sub-stream without robots: nobody ahead
                continue
            none *= 1.0 - frac * _p_within(g, lam, pi0, tau, qw, mean_w)
            res += w * frac * _own_residual(g, lam, pi0, hold_a)
            if law is not None:
                part = np.array(_own_law(c, frac, g, lam, pi0, tau, qw, mean_w))
                if kind_law is None:
                    kind_law = part
                else:
                    conv = np.convolve(kind_law, part)
                    kind_law = np.concatenate([conv[:c], [conv[c:].sum()]])
        own += w * (1.0 - none)
        if law is not None:
            law += w * (kind_law if kind_law is not None else np.eye(c + 1)[0])
    if law is not None:
        tot = law.sum()
        law = [float(x) for x in (law / tot if tot > 0 else np.eye(c + 1)[0])]
    return own, res, law


_GL_X, _GL_W = np.polynomial.legendre.leggauss(32)


def _first_release(c: int, p_others: float, p_own: float, d_own: float, resid: float) -> float:
    """Mean time until the first of c > 1 occupied lanes frees, seen by a robot that found them all taken.

    The holds are treated as fixed, H = 2R (R the residual hold E[H²]/2E[H]), so the remaining
    holds of robots found on the section are independent and uniform on [0, H]. Either the
    other streams hold all c lanes (probability ``p_others``): the first of c frees after
    H/(c + 1) = 2R/(c + 1); or they hold c − 1 and the robot ahead on the same arc the last
    (``p_own``), its remaining hold D exponential with mean ``d_own``:

        E[min(D, U_(1))] = ∫_0^H e^{−x/d_own} (1 − x/H)^{c−1} dx,

    U_(1) the least of c − 1 uniform remaining holds (Gauss–Legendre, 32 points). The result is
    (p_others · 2R/(c + 1) + p_own · E[min(D, U_(1))]) / (p_others + p_own), seconds.
    """
    h = 2.0 * resid
    first_all = h / (c + 1.0)
    tot = p_others + p_own
    if tot <= 0 or h <= 0:
        return first_all
    if d_own > 0:
        x = 0.5 * h * (_GL_X + 1.0)
        both = 0.5 * h * float(np.dot(_GL_W, np.exp(-x / d_own) * (1.0 - x / h) ** (c - 1)))
    else:
        both = 0.0
    return (p_others * first_all + p_own * both) / tot


def _own_residual(g: float, lam: float, pi0: float, tau: float) -> float:
    """E[(τ − G)^+] with G = g + e, e = 0 with probability π0 else Exp(λ): the expected time the
    robot ahead on the same arc still holds the section, times the probability it does."""
    x = tau - g
    if x <= 0:
        return 0.0
    tail = x - (1 - math.exp(-lam * x)) / lam if lam > 0 else 0.0
    return pi0 * x + (1 - pi0) * tail


def _end_wait_variance(waits: list) -> np.ndarray:
    """Variance of the waits at a section's end, seconds²: Σ_k w_k² (2 / p_k − 1).

    ``waits`` is a list of (w_k, p_k), arrays over arcs: waits in turn, independent, each 0 with
    probability 1 − p_k and else exponential of mean w_k / p_k (so E[W_k] = w_k, E[W_k²] = 2 w_k² / p_k).
    A part with p_k = 0 adds nothing. The one law of the end wait's spread: :func:`_residual_hold` takes its
    second moment from it and the meeting term (:mod:`.remeet`) the spread of the ways' holds.
    """
    var = 0.0
    for w, p in waits:
        w = np.maximum(np.asarray(w, dtype=float), 0.0)
        p = np.asarray(p, dtype=float)
        var = var + np.divide(w**2 * (2 - p), p, out=np.zeros_like(w), where=p > 0)
    return np.asarray(var, dtype=float)


def _residual_hold(fixed: np.ndarray, waits: list) -> np.ndarray:
    """Mean remaining hold of a section found occupied by a Poisson observer, E[H²] / (2 E[H]), seconds.

    H = F + Σ_k W_k: a fixed part F (crossing and travel) and waits in turn at the section's end (``waits``:
    a list of (w_k, p_k) as :func:`_end_wait_variance` takes them), so E[H²] = (F + Σ_k w_k)² + Σ_k w_k²
    (2 / p_k − 1); H = 0 gives 0. One part with p = P(any wait) is the lumped form the fixed point used
    before 2026-12-24 (seventh session); two parts — the node ahead, then an exit of it — have the larger
    second moment of a short frequent wait beside a long rare one.
    """
    fixed = np.asarray(fixed, dtype=float)
    mean = fixed + sum((np.maximum(np.asarray(w, dtype=float), 0.0) for w, _ in waits), np.zeros_like(fixed))
    second = mean**2 + _end_wait_variance(waits)
    return np.divide(second, 2 * mean, out=np.zeros_like(mean), where=mean > 0)


def _spill_back(entry_wait: np.ndarray, end_wait: np.ndarray, others_busy: np.ndarray | float = 0.0) -> np.ndarray:
    """Seconds per traversal of a section of several lanes by which the wait X to enter it and the
    wait Y at its end overlap: E[X] + E[Y] − E[max(X, Y)] = E[min(X, Y)], taken as min(E[X], E[Y]),
    times 1 − ρ_o when other streams share the node ahead (ρ_o = ``others_busy``, their utilisation of it).

    A robot that waits X to enter section a (all c lanes held) and would wait Y at a's end had it
    entered at once waits max(X, Y) in all: the robots it waits behind move on meanwhile. For one
    server behind a (service D, travel τ on a, FIFO), server starts are S_n = max(A_n + τ,
    S_{n−c} + τ, S_{n−1} + D), so the wait W_n = S_n − A_n − τ = max(0, X_n, Y_n) with X_n =
    S_{n−c} − A_n (the lane frees when robot n − c leaves a) and Y_n = S_{n−1} + D − A_n − τ.
    When τ ≤ cD, S_{n−c} + τ ≤ S_{n−1} + D, so X ≤ Y on every path and the total is the wait
    of the M/D/1 queue as if a had unlimited lanes — min(E[X], E[Y]) = E[X] is then exact, as
    it is when either wait is 0. Elsewhere it is the approximation E[min] ≈ min of the means.
    The identity needs one queue at a's end; where its robots leave by several exits, a robot
    waiting for its exit does not hold up the one beside it bound elsewhere, so the fixed point
    takes the overlap only with the probability Σ_c s_c² that two robots at a's end are bound for
    the same exit (s_c the shares of a's flow by exit; 1 with one exit, the tandem).
    The entry wait X stays where it is spent (holding the section before a, hold-and-wait); the
    overlap is taken off the wait at a's end, so it is not held on a nor counted twice in the trip.
    *Other streams* (ρ_o > 0: robots from other sections reach the node ahead, a single server, at rate
    λ_o with service D_o, ρ_o = λ_o D_o). While the robot waits X to enter a, the node's workload V goes
    down by X less the work that arrives meanwhile: the wait at a's end after the entry wait is
    Y′ = V(t + X) = Y − X + W_o + I (t = the time it would have reached a's end, W_o the other streams'
    work arriving in (t, t + X), I the node's idle time then), so the overlap Y − Y′ = X − W_o − I, and
    E[W_o] = ρ_o E[X] (Poisson arrivals after X is fixed). The tandem's min(E[X], E[Y]) is E[X] − E[I];
    the other streams also fill a share ρ_o of the idle time, which gives (1 − ρ_o) min(E[X], E[Y]).
    Robots of a's own stream that reach the end inside the window are in Y already (their starts are
    the ones X waits for), and so are the others that arrive before them: this takes off a little too
    much — on a brute-force tandem with a second Poisson stream at the server (ρ_o 0.2–0.4, ρ 0.5–0.7,
    ``test_spill_back_overlap_less_the_other_streams_work``) it is −17 … +13 % off the overlap where the
    tandem's form is +26 … +62 % off; where the lane's own stream carries most of the server (ρ_o 0.2 of 0.7)
    both are 11 % off.
    Arrays over arcs, seconds (``entry_wait`` 0 on sections of one lane: there the robot behind is
    spaced by the section, and q's own-stream term carries it).
    """
    share = 1.0 - np.clip(others_busy, 0.0, 1.0)
    return share * np.minimum(np.maximum(entry_wait, 0.0), np.maximum(end_wait, 0.0))
