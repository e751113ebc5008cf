"""The congestion enumeration as it was before the compiled/vectorised engine (reference only).

A verbatim copy of ``robotraffic.loads.congestion`` (commit 629bce0): ``choice_probabilities``,
``_Decisions``, ``congestion_loads``, ``_exact`` and ``_monte_carlo``, plain Python per state.
tests/test_congestion_engine.py compares the engine with it (ξ, turns, decisions, looks, waits
to 1e-12; the Monte Carlo draws for a seed), and benchmarks/bench_congestion_speed.py times it
against the engine in the same run. Nothing in ``src`` imports it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from robotraffic.errors import BudgetExceeded
from robotraffic.loads.congestion import CongestionLoads
from robotraffic.network import RoadNetwork
from robotraffic.shortest_ways import SswCache, candidates, choice_weight, shortest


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
    inv = [choice_weight(d[i]) for i in others]  # the paper's 1/d (shortest_ways: the one home of the rule)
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



class _Decisions:
    """Candidates, first section and choice probabilities of the states of one target, memoised."""

    def kept_states(self) -> int:  # the fixed point's memory bound (KEEP_STATES): this reference keeps its memos
        return 0

    def forget(self) -> None:
        pass

    def __init__(self, net: RoadNetwork, cache: SswCache, t: int, q: np.ndarray, q_alt: np.ndarray,
                 rate: np.ndarray, wait_weights: dict | None, first: str):
        self.net, self.cache, self.t = net, cache, t
        self.q, self.q_alt, self.rate = q, q_alt, rate
        self.wait_weights = wait_weights or {}
        self.first = first
        self.wait_rate: np.ndarray | None = None  # (b + 1, a): 1 / (mean time until a frees, found occupied from b)
        # the same for a as the state's first section a* (None: as any candidate; the fixed point thins
        # them by the refusal laws of a* and of the other candidates — added with `_admitted_rates`)
        self.rate_first: np.ndarray | None = None
        self.wait_rate_first: np.ndarray | None = None
        self.cands: dict[tuple[int, int], tuple[list[int], list[float], int]] = {}
        self.probs: dict[tuple[int, int, int], tuple] = {}
        self.waited: dict[tuple[int, int, int], list[float]] = {}  # state -> P(taken after an all-occupied wait)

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
        arcs, p, k, _, _ = self.state(u, used, b)
        return arcs, p, k

    def state(self, u: int, used: int, b: int):
        """(arcs, probabilities, index of a*, P(all occupied), E[wait | all occupied]) of a state."""
        arcs, ds, k = self.candidates(u, used)
        key = (u, used, b)
        hit = self.probs.get(key)
        if hit is None:
            if not arcs:
                return arcs, None, k, 0.0, 0.0
            row = b + 1
            ww = self.wait_weights.get((b, arcs[k]))
            rate = self.rate[row] if self.rate.ndim == 2 else self.rate  # per (b, a) in the fixed point
            rf = self.rate_first if self.rate_first is not None else self.rate
            rate_k = rf[row, arcs[k]] if rf.ndim == 2 else rf[arcs[k]]
            from_rate = [float(rate_k) if i == k else float(rate[a]) for i, a in enumerate(arcs)]
            if ww:
                w = [float(ww.get(a, 0.0)) for a in arcs]
                if sum(w) <= 0:
                    w = from_rate
            else:
                w = from_rate
            qf = float(self.q[row, arcs[k]])
            p = choice_probabilities(ds, k, qf, [float(self.q_alt[row, a]) for a in arcs], w)
            pab = qf
            for a in arcs:
                if a != arcs[k]:
                    pab *= float(self.q_alt[row, a])
            wc = 0.0
            if pab > 0 and self.wait_rate is not None:
                wrf = self.wait_rate_first if self.wait_rate_first is not None else self.wait_rate
                tot = sum(float(wrf[row, a]) if i == k else float(self.wait_rate[row, a]) for i, a in enumerate(arcs))
                wc = 1.0 / tot if tot > 0 else math.inf
            hit = self.probs[key] = (arcs, p, k, pab, wc)
            if pab > 0:
                wsum = sum(w)
                self.waited[key] = [pab * wi / wsum for wi in w] if wsum > 0 else [pab if i == k else 0.0
                                                                                    for i in range(len(arcs))]
        return hit

    def reset(self) -> None:
        """Forget the probabilities (after q, the rates or the wait rates changed)."""
        self.probs.clear()
        self.waited.clear()


def _release_rates(net: RoadNetwork, hold_time: np.ndarray | None) -> np.ndarray:
    lanes = np.array([net.sections[int(s)].lanes for s in net.arc_section], dtype=float)
    hold = np.asarray(hold_time, dtype=float) if hold_time is not None else np.asarray(net.length, dtype=float)
    return lanes / np.maximum(hold, 1e-12)


def reference_congestion_loads(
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
    decisions : _Decisions, optional
        Prepared candidates and probabilities of the pair's target (the fixed point keeps one
        per pair across iterations, so candidates are computed once); overrides q, q_alt,
        wait_weights, hold_time, first and cache.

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
    waits: dict = {}
    waited = np.zeros(m)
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
            arcs, p, k, pab, wc = dec.state(u, used, b)
            if not arcs:
                bound += mass  # no way on: the trip stops (cannot happen with finite ssw)
                continue
            row = b + 1
            a_star = arcs[k]
            _add(decs, (b, a_star), mass)
            qf = float(dec.q[row, a_star])
            if qf > 0:
                for a in arcs:
                    if a != a_star:
                        _add(looks, (b, a), mass * qf)
            if pab > 0:
                all_busy += mass * pab
                wb = waits.get(b)
                if wb is None:
                    wb = waits[b] = [0.0, 0.0]
                wb[0] += mass * pab
                wb[1] += mass * pab * wc
                for a, pw in zip(arcs, dec.waited[(u, used, b)]):
                    waited[a] += mass * pw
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
        turns=turns, decisions=decs, alt_looks=looks, all_busy=all_busy, waits=waits, waited=waited,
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
    waits: dict = {}
    waited = np.zeros(m)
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
                arcs, p, k, pab, wc = dec.state(u, used, b)
                if not arcs:
                    break
                hit = cum_cache[key] = (arcs, np.cumsum(p), k, pab, wc)
            arcs, cum, k, pab, wc = hit
            row = b + 1
            a_star = arcs[k]
            _add(decs, (b, a_star), 1.0)
            qf = float(dec.q[row, a_star])
            if qf > 0:
                for a in arcs:
                    if a != a_star:
                        _add(looks, (b, a), qf)
            if pab > 0:
                all_busy += pab
                wb = waits.get(b)
                if wb is None:
                    wb = waits[b] = [0.0, 0.0]
                wb[0] += pab
                wb[1] += pab * wc
                for a, pw in zip(arcs, dec.waited[key]):
                    waited[a] += pw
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
        waits={k: [v[0] * scale, v[1] * scale] for k, v in waits.items()}, waited=waited * scale,
    )

