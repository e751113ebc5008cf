"""Congestion loads: ξ of shortest-unless-occupied routing (DESIGN §3 "Congestion loads").

A trip from s to t is in the state (node u, used sections U, arrival arc b) — b = -1 at the
origin. Its candidates are those of the simulation (:func:`robotraffic.sim.routing.candidates`:
arcs e = (u, x) with e's section ∉ U and d(u, x) = l(e) + ssw(x, t) finite on the network
without U ∪ {e}). The first section a* of the shortest way is taken unless it is occupied,
which happens with probability q(b, a*). Then every other candidate c is free with
probability 1 − q'(b, c), independently, and the robot draws ∝ 1/d among the free ones, so

    P(c) = q(b, a*) Σ_{S ∋ c} Π_{j∈S} (1 − q'_j) Π_{j∉S} q'_j · (1/d_c) / Σ_{j∈S} 1/d_j,

the sum over the subsets S of the other candidates (exactly; there are rarely more than four).
When every candidate is occupied (S = ∅, probability q(b, a*) Π_j q'_j) the robot waits for
all of them and takes the one that frees first: candidate c with probability w_c / Σ w, where
w are the measured shares of that outcome when given (``wait_weights``), else the release
rates ``lanes / hold time`` (the approximation: residual holding times exponential and
independent, so the first release is at c with probability proportional to its rate).

    P(a*) = 1 − q(b, a*) + q(b, a*) Π_j q'_j · w_{a*} / Σ w.

With q = 0 the trip follows the shortest way the simulation's ``shortest`` rule follows.

``q'`` (``q_alt``) defaults to q: independence. The simulation measures both — q(b, a) over
the decisions whose shortest way starts with a, q'(b, c) over the looks at c made when the
first section was occupied — so measured-q congestion ξ carries the correlation between
exits into q' (:func:`measured_q`).

Methods: ``exact`` — merged states (u, U, b) layer by layer (every step adds a section to U),
states of zero probability never created, probabilities below ``eps`` pruned with the dropped
mass as ``bound`` (ξ_eps ≤ ξ ≤ ξ_eps + bound); ``monte-carlo`` — sampled trips; ``auto`` —
exact unless it needs more than ``max_states`` states.

Which section counts as "the first of the shortest way" follows the traffic control: under
``hold-and-wait`` the lowest-numbered arc of least d (the policy's ``shortest``); under
``avoid-deadlocks`` the first arc of the robot's plan, the cached shortest-way tree
(``first="plan"``). They differ only between ways of exactly equal length.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..sim.routing import SswCache, candidates, shortest
from .result import ODLoads

__all__ = [
    "CongestionLoads",
    "choice_probabilities",
    "congestion_loads",
    "shortest_way_loads",
    "measured_q",
    "MeasuredQ",
    "q_array",
    "node_visit_mae",
]


@dataclass
class CongestionLoads(ODLoads):
    """Loads of one pair under shortest-unless-occupied routing.

    Attributes (besides :class:`ODLoads`)
    ----------
    turns : dict
        (b, a) -> expected traversals per trip of arc a entered right after arriving by b
        (b = -1: from the origin).
    decisions : dict
        (b, a*) -> expected decisions per trip at which the robot arrived by b and the shortest
        way starts with a*.
    alt_looks : dict
        (b, c) -> expected looks per trip at the other candidate c after a* was found occupied.
    all_busy : float
        Expected decisions per trip at which every candidate was occupied.
    """

    turns: dict = field(default_factory=dict)
    decisions: dict = field(default_factory=dict)
    alt_looks: dict = field(default_factory=dict)
    all_busy: float = 0.0


def choice_probabilities(
    d: Sequence[float],
    k: int,
    q_first: float,
    q_other: Sequence[float],
    wait_weight: Sequence[float],
) -> np.ndarray:
    """Probability of taking each candidate at one decision (formulas in the module text).

    Parameters
    ----------
    d : sequence of float
        d(u, x) of every candidate, metres (routing weight).
    k : int
        Index of the first section of the shortest way a* among the candidates.
    q_first : float
        q(b, a*), probability that a* is occupied.
    q_other : sequence of float
        q'(b, c) of every candidate (the entry at ``k`` is ignored).
    wait_weight : sequence of float
        Relative chance that candidate c is the first to free when all are occupied.

    Returns
    -------
    ndarray
        Probabilities summing to 1.

    Examples
    --------
    >>> choice_probabilities([10.0, 20.0], 0, 0.5, [0.0, 0.0], [1.0, 1.0]).tolist()
    [0.5, 0.5]
    >>> choice_probabilities([10.0, 20.0, 20.0], 0, 1.0, [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]).tolist()
    [0.0, 1.0, 0.0]
    """
    n = len(d)
    p = np.zeros(n)
    if n == 1:
        p[0] = 1.0
        return p
    p[k] = 1.0 - q_first
    if q_first <= 0.0:
        return p
    others = [i for i in range(n) if i != k]
    inv = [1.0 / d[i] for i in others]
    qo = [float(q_other[i]) for i in others]
    n_o = len(others)
    all_busy = 1.0
    for j in range(n_o):
        all_busy *= qo[j]
    for mask in range(1, 1 << n_o):
        pr = 1.0
        tot = 0.0
        for j in range(n_o):
            if mask >> j & 1:
                pr *= 1.0 - qo[j]
                tot += inv[j]
            else:
                pr *= qo[j]
        if pr == 0.0:
            continue
        f = q_first * pr / tot
        for j in range(n_o):
            if mask >> j & 1:
                p[others[j]] += f * inv[j]
    if all_busy > 0.0:
        w = np.asarray(wait_weight, dtype=float)
        tot = float(w.sum())
        if tot > 0:
            p += q_first * all_busy * w / tot
        else:
            p[k] += q_first * all_busy
    return p


def q_array(net: RoadNetwork, pairs: dict | None = None, default: float = 0.0) -> np.ndarray:
    """q as an array of shape (n_arcs + 1, n_arcs): row b + 1 (row 0: the origin), column a.

    ``pairs`` maps (b, a) to a probability; the rest is ``default``.
    """
    q = np.full((net.n_arcs + 1, net.n_arcs), float(default))
    for (b, a), v in (pairs or {}).items():
        q[b + 1, a] = v
    return q


class _Decisions:
    """Candidates, first section and choice probabilities of the states of one target, memoised."""

    def __init__(self, net: RoadNetwork, cache: SswCache, t: int, q: np.ndarray, q_alt: np.ndarray,
                 rate: np.ndarray, wait_weights: dict | None, first: str):
        self.net, self.cache, self.t = net, cache, t
        self.q, self.q_alt, self.rate = q, q_alt, rate
        self.wait_weights = wait_weights or {}
        self.first = first
        self.cands: dict[tuple[int, int], tuple[list[int], list[float], int]] = {}
        self.probs: dict[tuple[int, int, int], np.ndarray] = {}

    def candidates(self, u: int, used: int) -> tuple[list[int], list[float], int]:
        key = (u, used)
        hit = self.cands.get(key)
        if hit is None:
            cs = candidates(self.cache, u, self.t, used)
            arcs = [a for a, _ in cs]
            ds = [d for _, d in cs]
            if not cs:
                k = -1
            elif self.first == "plan":
                route = self.cache.route(u, self.t, used)
                k = arcs.index(route[0]) if route and route[0] in arcs else arcs.index(shortest(cs))
            else:
                k = arcs.index(shortest(cs))
            hit = self.cands[key] = (arcs, ds, k)
        return hit

    def probabilities(self, u: int, used: int, b: int) -> tuple[list[int], np.ndarray, int]:
        arcs, ds, k = self.candidates(u, used)
        key = (u, used, b)
        p = self.probs.get(key)
        if p is None and arcs:
            row = b + 1
            ww = self.wait_weights.get((b, arcs[k]))
            if ww:
                w = [float(ww.get(a, 0.0)) for a in arcs]
                if sum(w) <= 0:
                    w = [float(self.rate[a]) for a in arcs]
            else:
                w = [float(self.rate[a]) for a in arcs]
            p = choice_probabilities(ds, k, float(self.q[row, arcs[k]]), [float(self.q_alt[row, a]) for a in arcs], w)
            self.probs[key] = p
        return arcs, p, k


def _release_rates(net: RoadNetwork, hold_time: np.ndarray | None) -> np.ndarray:
    lanes = np.array([net.sections[int(s)].lanes for s in net.arc_section], dtype=float)
    hold = np.asarray(hold_time, dtype=float) if hold_time is not None else np.asarray(net.length, dtype=float)
    return lanes / np.maximum(hold, 1e-12)


def congestion_loads(
    net: RoadNetwork,
    origin: str,
    destination: str,
    q: np.ndarray | None = None,
    *,
    q_alt: np.ndarray | None = None,
    wait_weights: dict | None = None,
    hold_time: np.ndarray | None = None,
    first: str = "shortest",
    cache: SswCache | None = None,
    method: str = "auto",
    eps: float = 0.0,
    max_states: int = 200_000,
    samples: int = 20_000,
    seed: np.random.SeedSequence | int = 0,
    share: float = 1.0,
    max_steps: int = 100_000,
    decisions: _Decisions | None = None,
) -> CongestionLoads:
    """Congestion ξ of one origin-destination pair for given blocking probabilities.

    Parameters
    ----------
    net : RoadNetwork
    origin, destination : str
        Node ids.
    q : ndarray (n_arcs + 1, n_arcs), optional
        q(b, a) at row b + 1 (row 0: decisions at the origin), see :func:`q_array`; default 0.
    q_alt : ndarray, optional
        q'(b, c) of the other candidates once a* is occupied; default ``q``.
    wait_weights : dict, optional
        (b, a*) -> {arc: weight}: who frees first when all are occupied (measured); default
        the release rates ``lanes / hold_time``.
    hold_time : ndarray (n_arcs,), optional
        Mean seconds a robot holds each section direction; default its length (speed 1 m/s).
    first : {"shortest", "plan"}
        Which arc is the shortest way's first section on ties (see the module text).
    cache : SswCache, optional
        Shortest-way cache of the network (shared with a simulation or other pairs).
    method : {"auto", "exact", "monte-carlo"}
    eps : float
        Exact: prune merged states of probability below ``eps``.
    max_states : int
        Exact: at most this many states (auto: then Monte Carlo; exact: BudgetExceeded).
    samples : int
        Monte Carlo trips.
    seed : SeedSequence or int
        Monte Carlo stream.

    Returns
    -------
    CongestionLoads
        ``rule="shortest-unless-occupied"``; node ξ, visits, arc traversals, turn flows and
        decision counts per trip.
    """
    if first not in ("shortest", "plan"):
        raise ValueError(f"first must be 'shortest' or 'plan', got {first!r}")
    s, t = net.index[origin], net.index[destination]
    if decisions is None:
        cache = cache or SswCache(net)
        qq = q if q is not None else np.zeros((net.n_arcs + 1, net.n_arcs))
        qa = q_alt if q_alt is not None else qq
        decisions = _Decisions(net, cache, t, qq, qa, _release_rates(net, hold_time), wait_weights, first)
    if method in ("exact", "auto"):
        try:
            return _exact(net, s, t, decisions, eps=eps, max_states=max_states, share=share,
                          origin=origin, destination=destination)
        except BudgetExceeded:
            if method == "exact":
                raise
    return _monte_carlo(net, s, t, decisions, samples=samples, seed=seed, share=share, origin=origin,
                        destination=destination, max_steps=max_steps,
                        note=f"auto: more than {max_states} states; monte-carlo with {samples} trips"
                        if method == "auto" else f"monte-carlo with {samples} sampled trips")


def _incidence(net: RoadNetwork) -> list[int]:
    inc = [0] * net.n_nodes
    for sec in net.sections:
        inc[sec.u] |= 1 << sec.index
        inc[sec.v] |= 1 << sec.index
    return inc


def _add(dct: dict, key, v: float) -> None:
    dct[key] = dct.get(key, 0.0) + v


def _exact(net, s, t, dec: _Decisions, *, eps, max_states, share, origin, destination) -> CongestionLoads:
    n, m = net.n_nodes, net.n_arcs
    head = [int(h) for h in net.head]
    bit = [1 << int(x) for x in net.arc_section]
    inc = _incidence(net)
    visits = np.zeros(n)
    first = np.zeros(n)
    trav = np.zeros(m)
    turns: dict = {}
    decs: dict = {}
    looks: dict = {}
    all_busy = 0.0
    visits[s] = 1.0
    layer = {(s, 0, -1): 1.0}
    states = 0
    bound = 0.0
    trips = 0
    while layer:
        states += len(layer)
        if states > max_states:
            raise BudgetExceeded(
                f"congestion loads ({origin}->{destination}): more than {max_states} states (node, used set, "
                "arrival arc); use method monte-carlo or eps > 0"
            )
        nxt: dict = {}
        for (u, used, b), mass in layer.items():
            arcs, p, k = dec.probabilities(u, used, b)
            if not arcs:
                bound += mass  # no way on: the trip stops (cannot happen with finite ssw)
                continue
            row = b + 1
            a_star = arcs[k]
            _add(decs, (b, a_star), mass)
            qf = float(dec.q[row, a_star])
            if qf > 0 and len(arcs) > 1:
                prod = qf
                for a in arcs:
                    if a != a_star:
                        _add(looks, (b, a), mass * qf)
                        prod *= float(dec.q_alt[row, a])
                all_busy += mass * prod
            elif len(arcs) == 1:
                all_busy += mass * qf
            for a, pa in zip(arcs, p):
                if pa <= 0.0:
                    continue
                cm = mass * float(pa)
                trav[a] += cm
                _add(turns, (b, a), cm)
                x = head[a]
                visits[x] += cm
                if not (used & inc[x]) and x != s:
                    first[x] += cm
                if x == t:
                    trips += 1
                    continue
                key = (x, used | bit[a], a)
                nxt[key] = nxt.get(key, 0.0) + cm
        if eps > 0:
            keep = {}
            for key, v in nxt.items():
                if v < eps:
                    bound += v
                else:
                    keep[key] = v
            nxt = keep
        layer = nxt
    xi = first.copy()
    xi[s] = xi[t] = 1.0
    visits[t] = 1.0
    return CongestionLoads(
        origin=origin, destination=destination, share=share, rule="shortest-unless-occupied", method="exact",
        node_xi=xi, node_visits=visits, arc_traversals=trav, trips_enumerated=trips, states=states, bound=bound,
        note="exact enumeration of merged states (node, used set, arrival arc)",
        turns=turns, decisions=decs, alt_looks=looks, all_busy=all_busy,
    )


def _monte_carlo(net, s, t, dec: _Decisions, *, samples, seed, share, origin, destination, max_steps,
                 note) -> CongestionLoads:
    n, m = net.n_nodes, net.n_arcs
    rng = np.random.default_rng(seed)
    head = [int(h) for h in net.head]
    bit = [1 << int(x) for x in net.arc_section]
    vis_ind = np.zeros(n)
    vis = np.zeros(n)
    vis2 = np.zeros(n)
    arc1 = np.zeros(m)
    turns: dict = {}
    decs: dict = {}
    looks: dict = {}
    all_busy = 0.0
    steps = 0
    cum_cache: dict = {}
    for _ in range(samples):
        u, used, b = s, 0, -1
        count: dict[int, int] = {s: 1}
        arcs_taken: list[int] = []
        while u != t:
            key = (u, used, b)
            hit = cum_cache.get(key)
            if hit is None:
                arcs, p, k = dec.probabilities(u, used, b)
                if not arcs:
                    break
                hit = cum_cache[key] = (arcs, np.cumsum(p), k)
            arcs, cum, k = hit
            row = b + 1
            a_star = arcs[k]
            _add(decs, (b, a_star), 1.0)
            qf = float(dec.q[row, a_star])
            if qf > 0:
                prod = qf
                for a in arcs:
                    if a != a_star:
                        _add(looks, (b, a), qf)
                        prod *= float(dec.q_alt[row, a])
                all_busy += prod
            j = int(np.searchsorted(cum, rng.random() * cum[-1], side="right"))
            a = arcs[min(j, len(arcs) - 1)]
            _add(turns, (b, a), 1.0)
            arcs_taken.append(a)
            used |= bit[a]
            b = a
            u = head[a]
            count[u] = count.get(u, 0) + 1
            steps += 1
            if steps > max_steps * samples:
                raise BudgetExceeded(f"congestion loads ({origin}->{destination}): a sampled trip is too long")
        for v, c in count.items():
            vis_ind[v] += 1
            vis[v] += c
            vis2[v] += c * c
        for a in arcs_taken:
            arc1[a] += 1
    N = float(samples)
    xi = vis_ind / N
    xi_se = np.sqrt(np.maximum(xi * (1 - xi), 0.0) / max(N - 1, 1))
    visits = vis / N
    v_se = np.sqrt(np.maximum(vis2 / N - visits**2, 0.0) / max(N - 1, 1))
    trav = arc1 / N
    xi[s] = xi[t] = 1.0
    xi_se[s] = xi_se[t] = 0.0
    scale = 1.0 / N
    return CongestionLoads(
        origin=origin, destination=destination, share=share, rule="shortest-unless-occupied", method="monte-carlo",
        node_xi=xi, node_visits=visits, arc_traversals=trav, trips_enumerated=samples, states=steps, bound=None,
        node_xi_se=xi_se, node_visits_se=v_se, note=note,
        turns={k: v * scale for k, v in turns.items()}, decisions={k: v * scale for k, v in decs.items()},
        alt_looks={k: v * scale for k, v in looks.items()}, all_busy=all_busy * scale,
    )


def shortest_way_loads(net: RoadNetwork, origin: str, destination: str, *, first: str = "shortest",
                       cache: SswCache | None = None, share: float = 1.0) -> CongestionLoads:
    """Loads of the shortest way the simulation's routing takes when nothing is occupied (q = 0)."""
    return congestion_loads(net, origin, destination, None, first=first, cache=cache, method="exact", share=share)


@dataclass
class MeasuredQ:
    """Blocking probabilities measured by simulations (:func:`measured_q`).

    ``q``/``q_alt`` as :func:`q_array`; ``n``/``n_alt`` the decisions (looks) behind each entry;
    ``wait_weights`` (b, a*) -> {arc: times it was the one taken after an all-occupied wait}.
    """

    q: np.ndarray
    q_alt: np.ndarray
    n: np.ndarray
    n_alt: np.ndarray
    wait_weights: dict


def measured_q(net: RoadNetwork, results) -> MeasuredQ:
    """q(b, a) = not-free decisions / decisions, pooled over replications (SimResult.decisions).

    q'(b, c) is the share of looks at c that found it not free, made when the first section
    was not free; where c was never looked at, q'(b, c) = q(b, c) (or 0 without data).
    """
    shape = (net.n_arcs + 1, net.n_arcs)
    n = np.zeros(shape)
    k = np.zeros(shape)
    na = np.zeros(shape)
    ka = np.zeros(shape)
    ww: dict = {}
    for res in results:
        for (b, a), (c, busy) in res.decisions.items():
            n[b + 1, a] += c
            k[b + 1, a] += busy
        for (b, a), (c, busy) in res.alt_checks.items():
            na[b + 1, a] += c
            ka[b + 1, a] += busy
        for (b, a, c), cnt in res.wait_choices.items():
            d = ww.setdefault((b, a), {})
            d[c] = d.get(c, 0) + cnt
    q = np.divide(k, n, out=np.zeros(shape), where=n > 0)
    q_alt = np.where(na > 0, np.divide(ka, na, out=np.zeros(shape), where=na > 0), q)
    return MeasuredQ(q=q, q_alt=q_alt, n=n, n_alt=na, wait_weights=ww)


def node_visit_mae(net: RoadNetwork, per_od: dict, results, min_trips: int = 30) -> tuple[float, int, float]:
    """Mean absolute error of node ξ against the simulated visit fractions.

    Over the pairs with at least ``min_trips`` trips after the warm-up (all replications
    pooled) and their nodes other than origin and destination; ``per_od`` maps (origin,
    destination) ids to node ξ arrays. Returns (MAE, rows, binomial noise level), the noise
    level being the mean of sqrt(ξ(1 − ξ)/n) · sqrt(2/π), the MAE that sampling alone gives.
    """
    emp: dict = {}
    for res in results:
        for key, e in res.empirical.items():
            acc = emp.setdefault(key, [0, np.zeros(net.n_nodes)])
            acc[0] += e["trips"]
            acc[1] += e["nodes"]
    errs = []
    noise = []
    for key, (trips, nodes) in sorted(emp.items()):
        if trips < min_trips or key not in per_od:
            continue
        xi = np.asarray(per_od[key])
        s, t = net.index[key[0]], net.index[key[1]]
        for v in range(net.n_nodes):
            if v in (s, t):
                continue
            errs.append(abs(xi[v] - nodes[v] / trips))
            noise.append(math.sqrt(max(xi[v] * (1 - xi[v]), 0.0) / trips) * math.sqrt(2 / math.pi))
    if not errs:
        return math.nan, 0, math.nan
    return float(np.mean(errs)), len(errs), float(np.mean(noise))
