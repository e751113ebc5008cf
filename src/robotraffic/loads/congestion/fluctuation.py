"""The fleet's size fluctuates coherently: the fixed point averaged over its slow mode (issue 11).

The fixed point (:mod:`.fixed_point`) is a mean-field model: every queue sees its mean arrival rate, and
its own randomness (a Poisson stream into a queue) is in its formulas. In heavy traffic on a network with
hold-and-wait the number N of robots under way also drifts slowly *as a whole*: more robots make every
section's hold longer (spill-back), so robots stay longer and more accumulate — a feedback that no queue's
formula sees. On the two-lane 4 × 4 hall at 1.35 trips/s the simulated N has mean 76 and variance 295
(M/G/∞ of independent trips: 76), its autocorrelation falls to 1/2 only after about 300 s (holds are
4–8 s), and the trips that start with 55 / 75 / 95 robots under way take 45 / 54 / 68 s.

**The slow mode.** With N robots under way the network is taken to be in the fixed point's state at the
rate λ'(N) whose mean population is N (N*(λ') = Σ_p λ'_p T_p(λ'), Little), so robots leave at d(N) = λ'(N)
= N / T(N) and a trip that starts then takes T_p(λ'(N)) (on that hall the fixed point's T at N* = 55 / 66 /
73 / 84 is 46.2 / 50.6 / 54.0 / 60.3 s against the simulated 44.9 / 49.3 / 54.2 / 60.3 s of the trips that
start with that many robots under way). Births at λ, deaths at d(N): in the diffusion approximation the law
of N is

    p(N) ∝ exp( ∫^N 2 (λ − d(u)) / (κ (λ + d(u))) du ),

whose variance near N* is κ λ / d'(N*) = κ V_resp, V_resp = λ dN*/dλ. With κ = 1 this would be the whole
fluctuation of N; but the part of it that each queue's own formula already contains must not be counted
twice. That part is the *response with every hold fixed*: a queue k with L_k robots waiting, Pollaczek–
Khinchine in its own utilisation ρ_k, responds to scaling its arrivals with λ ∂L_k/∂λ = L_k (2 − ρ_k) /
(1 − ρ_k), and robots travelling or holding a section with fixed holds as M/G/∞ (λ ∂N/∂λ = N), so

    V_local = N* + Σ_k L_k / (1 − ρ_k),       κ = max(0, 1 − V_local / V_resp)

(fluctuation–response: λ dE[N]/dλ = Var N is exact for M/G/∞, for M/M/1 and for product-form networks, in
which the queues are independent and κ = 0). On one queue — a dock feeding one section, the M/D/1 queue
of ``test_fixed_point_on_one_section_is_the_md1_queue`` — V_local = V_resp to the finite difference's
error and nothing changes. What is left, κ V_resp, is the coherent part: the holds' response to the load.

**Where it is evaluated.** The fixed point is solved at λ (1 ± :data:`DERIVATIVE_STEP`) besides λ (each
starting from the state of the one at λ: on the two-lane 4 × 4 hall at 1.35 trips/s 14 and 17 iterates
instead of 19 and 22, the same fixed points to the tolerance): V_resp from the centred difference, and each
pair's T_p(N) as the quadratic through its three (N*, T_p) — the mean field's second-order expansion at the
operating point (the mean trip time T(N) is the share-weighted sum). d(N) = N / T(N) up to its maximum, the network's capacity in that expansion; past it the network
serves at most that rate and a trip takes T_p(N_c) N / N_c (the robots beyond it queue: Little at the
capacity). A prediction is the mean over p (Poisson arrivals see its time law): the pairs' trip times and
waits (the wait takes the trip time's change; the travel and crossings are the mean field's). The loads,
q, holds and waits per section stay those of the mean field (averaging the loads too changed the two-lane
4 × 4 hall's node error at 1.35 trips/s from 0.01523 to 0.01520). The whole curve was tried first (the
fixed point at rates from −3 to +6 σ of the coherent mode, 9 fixed points): on the two-lane hall the same
trip times to 0.3 %, but on single-lane layouts it reaches into the rates where the mean field folds
before the fleet saturates (one-lane 3 × 3 hall: 76.9 s at 0.5 trips/s against 33.6 s simulated) and took
the fold for the fluctuation (+6.0 % at 0.45 trips/s where the simulation's trip time is 1.3 % below the
mean field's); the expansion at the operating point does not look there.

Open mode only: in fleet mode the robots are a fixed number (with a backlog) or a task queue with idle
robots, not this birth–death (not modelled; the mean field is returned).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ...network import RoadNetwork

COHERENT_FLUCTUATION = True  # False: the mean field alone (as before 2026-12-24, eighth session)
DERIVATIVE_STEP = 0.02  # relative step of the rate for V_resp = λ dN*/dλ (a centred difference)
MIN_EXCESS_VARIANCE = 1.0  # robots²: a coherent mode of less than one robot's spread is left out
LAW_STEP = 0.05  # robots: the grid of the law p(N)
SENSITIVITY_STEP = 0.02  # relative change of the rate for the averaged trip times' sensitivity (``sensitivity``)
# why :func:`coherent_average` did not average (its ``reason``)
NEAR_CAPACITY = "near capacity"  # the fixed point stops converging within DERIVATIVE_STEP of the rate
NO_CAPACITY_ABOVE = "no capacity above"  # the mean field's expansion has no capacity above the rate
NEGLIGIBLE = "negligible"  # the coherent part's variance below MIN_EXCESS_VARIANCE
STATE_BUDGET = "state budget"  # its fixed points past the reports' state budget (set by predict_congestion)
FOLD = "fold"  # the expansion's capacity is near, but no place would be busy there: the mean field folds
FOLD_UTILISATION = 0.65
"""Busiest utilisation that the fixed points' quadratic through λ (1 ± DERIVATIVE_STEP) must at least reach at the
expansion's capacity for it to be a place filling up. At a network's capacity some place is full; below this the
capacity is the mean field's fold (its iteration's feedback, not a bottleneck), and the law is not averaged over
when more than 1 % of it lies past that capacity (:data:`FOLD`). Measured (the fixed points at the rate): 0.81-0.90
on the two-lane halls and 0.98 on a stranger's two-lane ring, where averaging brought the trip time within 1-3 %
of the simulated one; 0.75-0.79 on the one-lane halls (it overshoots there by 2-11 %, not guarded); 0.52 on a
stranger's cross-dock at light traffic (busiest 0.49, the capacity found 4.7 % above the rate): averaged +89 %,
the mean field -3 %."""


def local_variance(n_star: float, queues: list[tuple[float, float]]) -> float:
    """V_local = N* + Σ_k L_k / (1 − ρ_k), robots²: the response of the mean population to the arrival
    rate with every hold fixed, λ ∂N*/∂λ (module text). ``queues``: (L_k robots waiting, ρ_k the
    utilisation of what they wait for); ρ_k is capped at 0.99."""
    extra = 0.0
    for waiting, rho in queues:
        if waiting > 0:
            extra += waiting / (1.0 - min(max(rho, 0.0), 0.99))
    return float(n_star + extra)


def population_law(rate: float, n_grid: np.ndarray, departures: np.ndarray, kappa: float) -> np.ndarray:
    """The law of the number of robots under way on a grid: p(N) ∝ exp(∫ 2 (λ − d) / (κ (λ + d)) dN).

    ``n_grid`` equally spaced (robots), ``departures`` d(N) on it (robots per second). Returns p over the grid,
    summing to 1 (the grid must reach far enough into the tail: :func:`law_grid`)."""
    if kappa <= 0:
        raise ValueError(f"kappa {kappa} <= 0: no coherent mode")
    step = float(n_grid[1] - n_grid[0])
    f = 2 * (rate - departures) / (kappa * (rate + departures))
    logp = np.cumsum(f) * step
    p = np.exp(logp - logp.max())
    return p / p.sum()


def law_grid(n_star: float, n_cap: float, rate: float, capacity: float, kappa: float,
             step: float = LAW_STEP) -> np.ndarray:
    """A grid of N for :func:`population_law` from 0 past the capacity ``n_cap`` far enough that the geometric
    tail beyond it, of log-slope 2 (λ − d_c) / (κ (λ + d_c)) per robot, has fallen by e^-28 (about 7 · 10⁻¹³)."""
    slope_tail = 2 * (rate - capacity) / (kappa * (rate + capacity))
    n_end = max(n_cap, n_star) + 28.0 / max(-slope_tail, 1e-9)
    return np.arange(step / 2, n_end, step)


def quadratic_through(n3: np.ndarray, y3: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The quadratic through three points (n3[i], y3[..., i]) evaluated at ``x`` (Lagrange; y3 may carry a
    leading axis: one quadratic per row)."""
    y3 = np.asarray(y3, dtype=float)
    out = 0.0
    for i in range(3):
        j, k = [t for t in range(3) if t != i]
        basis = (x - n3[j]) * (x - n3[k]) / ((n3[i] - n3[j]) * (n3[i] - n3[k]))
        out = out + np.multiply.outer(y3[..., i], basis)
    return np.asarray(out)


def waiting_queues(fp, net: RoadNetwork) -> list[tuple[float, float]]:
    """The queues of a fixed point's mean field, (robots waiting L_k, utilisation ρ_k of what they wait for):
    at each section's end for the node ahead (its utilisation), and after each arrival arc (the origins:
    b = −1) for every candidate (the turn-flow-weighted utilisation of the sections they then take)."""
    t = fp.terms
    lam_arc, absorbed, turn, lam_dec = t["lam_arc"], t["absorbed"], t["turn"], t["lam_dec"]
    node_u = np.nan_to_num(np.asarray(fp.node_utilisation, dtype=float))
    out = []
    for a in range(net.n_arcs):
        waiting = float(lam_arc[a] * max(fp.node_wait[a] - absorbed[a], 0.0))
        if waiting > 0:
            out.append((waiting, float(node_u[int(net.head[a])])))
    flow: dict = {}
    busy: dict = {}
    for (b, a), v in turn.items():
        flow[b] = flow.get(b, 0.0) + v
        busy[b] = busy.get(b, 0.0) + v * float(fp.arc_utilisation[a])
    for b in range(-1, net.n_arcs):
        waiting = float(fp.decision_wait[b + 1] * lam_dec[b + 1])
        if waiting > 0 and flow.get(b, 0.0) > 0:
            out.append((waiting, busy[b] / flow[b]))
    return out


def _population(fp) -> float:
    """N* = Σ_p λ_p T_p: the mean number of robots under way in a fixed point (Little)."""
    return float(np.dot(fp.rates, fp.trip_time))


def coherent_average(base, net: RoadNetwork, solve: Callable[[float], object]) -> dict:
    """The pairs' trip times and waits averaged over the coherent fluctuation of the fleet's size (module
    text), from the converged fixed point ``base`` at its rate and ``solve(rate)`` — the fixed point at
    another rate. Returns a dict: ``applied`` (bool), ``note`` (why not, or what), ``reason`` when not applied
    (:data:`NEAR_CAPACITY` — with ``failed``, ["more"] and/or ["less"]: at which of the two rates the fixed point
    did not converge —, :data:`NO_CAPACITY_ABOVE`, :data:`NEGLIGIBLE`, :data:`FOLD`; :data:`STATE_BUDGET`
    from :func:`~.fixed_point.predict_congestion`), ``n_star``, ``v_local``,
    ``v_resp``, ``kappa``, ``capacity`` (trips per second, the expansion's; also with
    :data:`NO_CAPACITY_ABOVE` and :data:`FOLD`), ``utilisation_at_capacity`` (the busiest utilisation's quadratic
    through the three fixed points at the capacity, :data:`FOLD_UTILISATION`), and when applied ``variance`` and ``mean_n`` (of the law p, robots),
    ``beyond`` (the mass of p past it), ``trip_time`` and ``trip_wait`` (arrays per pair, seconds) and
    ``sensitivity``: the pairs' averaged trip times from the same expansion at :data:`SENSITIVITY_STEP` less
    and more traffic (each an array, or None where that rate reaches the capacity) — near the capacity the law's
    tail past it scales as κ (λ + c) / (2 (c − λ)), so they say how much the prediction hangs on the margin."""
    lam = float(base.arrival_rate)
    n0 = _population(base)
    info: dict = {"applied": False, "n_star": n0}
    lo, hi = solve(lam * (1 - DERIVATIVE_STEP)), solve(lam * (1 + DERIVATIVE_STEP))
    if hi.status != "converged" or lo.status != "converged":
        info["reason"] = NEAR_CAPACITY
        info["failed"] = [w for w, f in (("less", lo), ("more", hi)) if f.status != "converged"]
        info["note"] = (f"within {DERIVATIVE_STEP:.0%} of the rate at which the fixed point stops converging: "
                        "no steady law of the fleet's fluctuation (the mean field's trip times, likely short)")
        return info
    pts = (lo, base, hi)
    n3 = np.array([_population(f) for f in pts])
    v_resp = lam * (n3[2] - n3[0]) / (hi.arrival_rate - lo.arrival_rate)
    v_local = local_variance(n0, waiting_queues(base, net))
    kappa = max(0.0, 1.0 - v_local / v_resp) if v_resp > 0 else 0.0
    info.update(v_local=float(v_local), v_resp=float(v_resp), kappa=float(kappa))
    if kappa * v_resp < MIN_EXCESS_VARIANCE:
        info["reason"] = NEGLIGIBLE
        info["note"] = f"coherent fluctuation negligible (variance {kappa * v_resp:.2f} robots²)"
        return info
    t3 = n3 / np.array([f.arrival_rate for f in pts])  # the mean trip time, T = N* / λ
    # the expansion: the quadratic through the three points, monotone — a convex one is not followed below its
    # vertex (towards N = 0 it would rise again: the vertex's value there), a concave one (a sampled fixed
    # point's noise can bend three close points so) not above its vertex (the value there beyond) — and never
    # below the trip's travel and crossings (the mean field's trip time less its waits)
    a, b = np.polyfit(n3 - n0, t3, 2)[:2]
    vertex = n0 - b / (2 * a) if a != 0 else math.inf
    lo_n, hi_n = (vertex, math.inf) if a > 0 else (-math.inf, vertex)
    free = float(np.dot(base.rates, base.trip_time - base.trip_wait)) / lam
    free_pairs = (base.trip_time - base.trip_wait)[:, None]

    def mean_time(xs: np.ndarray) -> np.ndarray:
        return np.maximum(quadratic_through(n3, t3, np.clip(xs, lo_n, hi_n)), free)

    # d(N) = N / T(N) on a first grid to find the expansion's capacity (the maximum of d)
    coarse = np.arange(LAW_STEP / 2, 20 * n0 + 200, LAW_STEP)
    d_coarse = coarse / mean_time(coarse)
    i_cap = int(np.argmax(d_coarse))
    n_cap, capacity = float(coarse[i_cap]), float(d_coarse[i_cap])
    if not lam < capacity or n_cap <= n0:
        info["reason"] = NO_CAPACITY_ABOVE
        info["capacity"] = capacity
        info["note"] = (f"the mean field's expansion puts the capacity at {capacity:.4g}/s, not above the rate: "
                        "no steady law of the fleet's fluctuation (the mean field's trip times, likely short)")
        return info
    tp3 = np.stack([f.trip_time for f in pts], axis=-1)  # (pairs, 3)

    def averaged(rate: float):
        """The pairs' trip times averaged over the law at ``rate`` (below the capacity), the grid, the law and
        which of its points lie inside the capacity."""
        x = law_grid(n0, n_cap, rate, capacity, kappa)
        inside = x <= n_cap
        xi = np.minimum(x, n_cap)  # past the capacity the robots queue
        d = np.where(inside, x / mean_time(xi), capacity)
        p = population_law(rate, x, d, kappa)
        t_pairs = np.maximum(quadratic_through(n3, tp3, np.clip(xi, lo_n, hi_n)), free_pairs)
        t_pairs = t_pairs * np.where(inside, 1.0, x / n_cap)  # (pairs, grid)
        return np.asarray(t_pairs @ p, dtype=float), x, p, inside

    t_avg, x, p, inside = averaged(lam)
    beyond = float(p[~inside].sum())
    rates3 = np.array([f.arrival_rate for f in pts])
    u_cap = float(np.polyval(np.polyfit(rates3, [f.max_utilisation for f in pts], 2), capacity))
    info["utilisation_at_capacity"] = u_cap
    if beyond >= 0.01 and u_cap < FOLD_UTILISATION:
        info["reason"] = FOLD
        info["capacity"] = capacity
        info["note"] = (f"the mean field's expansion puts the capacity at {capacity:.4g}/s with no place busier than "
                        f"{u_cap:.2f} there: a fold of the mean field, not a bottleneck (the mean field's trip times)")
        return info
    w_avg = base.trip_wait + (t_avg - base.trip_time)
    mean_n = float((x * p).sum())
    info_var = float(((x - mean_n) ** 2 * p).sum())
    # how much they hang on the margin to the capacity: the same expansion at SENSITIVITY_STEP less and more
    # traffic (None where that reaches the capacity: no steady law)
    sensitivity = tuple(averaged(r)[0] if r < capacity else None
                        for r in (lam * (1 - SENSITIVITY_STEP), lam * (1 + SENSITIVITY_STEP)))
    info.update(applied=True, variance=info_var, mean_n=mean_n, capacity=capacity,
                beyond=beyond, trip_time=t_avg, trip_wait=np.asarray(w_avg, dtype=float),
                sensitivity=sensitivity,
                note=f"trip times averaged over the fleet's coherent fluctuation (σ {math.sqrt(info_var):.1f} robots)")
    return info
