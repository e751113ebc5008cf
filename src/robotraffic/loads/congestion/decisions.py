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

import contextvars
import math
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

from ...errors import BudgetExceeded
from ...network import RoadNetwork
from ...shortest_ways import SswCache, candidates, choice_weight, shortest
from .. import _congestion_kernel as _kernel
from .. import _congestion_numba as _numba
from ..result import ODLoads
from ..trips import use_numba

__all__ = [
    "CongestionLoads",
    "choice_probabilities",
    "congestion_loads",
    "shortest_way_loads",
    "q_array",
    "state_budget",
    "StateBudgetExceeded",
]


class StateBudgetExceeded(BudgetExceeded):
    """The congestion loads computed within :func:`state_budget` went past its number of states."""


_BUDGET: contextvars.ContextVar = contextvars.ContextVar("congestion_state_budget", default=None)


@contextmanager
def state_budget(max_states: int) -> Iterator[list]:
    """Within the block, :func:`congestion_loads` raises :class:`StateBudgetExceeded` as soon
    as all its calls together have enumerated more than ``max_states`` merged states (sampled
    steps count as states) — a budget that, unlike seconds, gives the same answer on every
    machine. Yields ``[states so far, max_states]``.
    """
    used = [0, int(max_states)]
    token = _BUDGET.set(used)
    try:
        yield used
    finally:
        _BUDGET.reset(token)


def _charge(res: "CongestionLoads") -> None:
    used = _BUDGET.get()
    if used is not None:
        used[0] += int(res.states or 0)
        if used[0] > used[1]:
            raise StateBudgetExceeded(f"the congestion loads needed more than {used[1]:,} merged states "
                                      f"({res.origin}->{res.destination} went past it)")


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
    waits : dict
        b -> [expected all-occupied decisions per trip after arriving by b, expected seconds
        waited at them per trip] (the seconds need the release rates of the fixed point; 0 otherwise).
    waited : ndarray (n_arcs,)
        Expected traversals per trip of each arc entered after a wait in which all candidates were occupied.
    """

    turns: dict = field(default_factory=dict)
    decisions: dict = field(default_factory=dict)
    alt_looks: dict = field(default_factory=dict)
    all_busy: float = 0.0
    waits: dict = field(default_factory=dict)
    waited: np.ndarray | None = None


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
        self.wait_rate: np.ndarray | None = None  # (b + 1, a): 1 / (mean time until a frees, found occupied from b)
        # the same two for a as the first section a* of the state (None: as any candidate). The fixed point
        # gives a* and the other candidates their own refusal laws, which differ (`_admitted_rates`)
        self.rate_first: np.ndarray | None = None
        self.wait_rate_first: np.ndarray | None = None
        self.cands: dict[tuple[int, int], tuple[list[int], list[float], int]] = {}
        self.probs: dict[tuple[int, int, int], tuple] = {}
        self.waited: dict[tuple[int, int, int], list[float]] = {}  # state -> P(taken after an all-occupied wait)
        self.sets = _kernel.CandidateSets()  # the candidates in flat arrays, for the engine
        self._tables: dict[int, _kernel.StateTable] = {}  # origin -> its stored states
        self._ctables: dict[int, _numba.Table] = {}  # the same for the compiled engine

    def kept_states(self) -> int:
        """States and candidate sets the stored tables hold (what :meth:`forget` frees; about 1 kB each)."""
        n = sum(int(t.tc[0]) + int(t.tc[1]) for t in self._ctables.values())
        return n + sum(len(t.used) for t in self._tables.values()) + len(self.probs) + len(self.cands)

    def forget(self) -> None:
        """Free the stored states and memos; the next enumeration builds them again (the same numbers: they
        are a memo of the rule, which depends only on q and the rates set before each enumeration)."""
        self.cands.clear()
        self.probs.clear()
        self.waited.clear()
        self.sets = _kernel.CandidateSets()
        self._tables.clear()
        self._ctables.clear()

    def table(self, s: int) -> _kernel.StateTable:
        """The stored states of the trips from origin ``s`` (kept across iterates: only q changes)."""
        tab = self._tables.get(s)
        if tab is None:
            tab = self._tables[s] = _kernel.StateTable(self.net, s, self.t)
        return tab

    def compiled_table(self, s: int, words: int) -> _numba.Table:
        """The compiled engine's stored states of the trips from origin ``s``."""
        tab = self._ctables.get(s)
        if tab is None:
            tab = self._ctables[s] = _numba.Table(self.net, s, self.t, words)
        return tab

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
            rate_k = rate[arcs[k]]
            if self.rate_first is not None:
                rate_k = self.rate_first[row, arcs[k]] if self.rate_first.ndim == 2 else self.rate_first[arcs[k]]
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
    res = None
    if method in ("exact", "auto"):
        try:
            res = _exact(net, s, t, decisions, eps=eps, max_states=max_states, share=share,
                         origin=origin, destination=destination)
        except BudgetExceeded:
            if method == "exact":
                raise
    if res is None:
        res = _monte_carlo(net, s, t, decisions, samples=samples, seed=seed, share=share, origin=origin,
                           destination=destination, max_steps=max_steps,
                           note=f"auto: more than {max_states} states; monte-carlo with {samples} trips"
                           if method == "auto" else f"monte-carlo with {samples} sampled trips")
    _charge(res)
    return res


def _add(dct: dict, key, v: float) -> None:
    dct[key] = dct.get(key, 0.0) + v


def _exact(net, s, t, dec: _Decisions, *, eps, max_states, share, origin, destination) -> CongestionLoads:
    """Merged states (u, U, b) layer by layer over the pair's stored state table: compiled
    (:func:`._congestion_numba.exact`: states, candidates and ssw in numba), or numpy per layer without numba
    (:func:`._congestion_kernel.exact`, ``ROBOTRAFFIC_NUMBA=0``) — the same numbers."""
    engine = _numba.exact if use_numba() else _kernel.exact
    out = engine(net, s, t, dec, eps=eps, max_states=max_states)
    return CongestionLoads(
        origin=origin, destination=destination, share=share, rule="shortest-unless-occupied", method="exact",
        note="exact enumeration of merged states (node, used set, arrival arc)", **out,
    )


def _monte_carlo(net, s, t, dec: _Decisions, *, samples, seed, share, origin, destination, max_steps,
                 note) -> CongestionLoads:
    """Sampled trips, one uniform per step: compiled over the stored state table
    (:func:`._congestion_numba.monte_carlo`), or the Python loop :func:`_sample_trips` without
    numba — the same trips for the same seed."""
    sampler = _numba.monte_carlo if use_numba() else _sample_trips
    out = sampler(net, s, t, dec, samples=samples, seed=seed, max_steps=max_steps)
    N = float(samples)
    xi = out["vis_ind"] / N
    xi_se = np.sqrt(np.maximum(xi * (1 - xi), 0.0) / max(N - 1, 1))
    visits = out["vis"] / N
    v_se = np.sqrt(np.maximum(out["vis2"] / N - visits**2, 0.0) / max(N - 1, 1))
    trav = out["arc1"] / N
    xi[s] = xi[t] = 1.0
    xi_se[s] = xi_se[t] = 0.0
    scale = 1.0 / N
    return CongestionLoads(
        origin=origin, destination=destination, share=share, rule="shortest-unless-occupied", method="monte-carlo",
        node_xi=xi, node_visits=visits, arc_traversals=trav, trips_enumerated=samples, states=out["steps"],
        bound=None, node_xi_se=xi_se, node_visits_se=v_se, note=note,
        turns={k: v * scale for k, v in out["turns"].items()},
        decisions={k: v * scale for k, v in out["decisions"].items()},
        alt_looks={k: v * scale for k, v in out["alt_looks"].items()}, all_busy=out["all_busy"] * scale,
        waits={k: [v[0] * scale, v[1] * scale] for k, v in out["waits"].items()}, waited=out["waited"] * scale,
    )


def _sample_trips(net, s, t, dec: _Decisions, *, samples, seed, max_steps) -> dict:
    """The sums of ``samples`` trips in plain Python (the fallback of the compiled sampler)."""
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
                raise BudgetExceeded(f"congestion loads ({net.node_ids[s]}->{net.node_ids[t]}): a sampled trip is "
                                     "too long")
        for v, c in count.items():
            vis_ind[v] += 1
            vis[v] += c
            vis2[v] += c * c
        for a in arcs_taken:
            arc1[a] += 1
    return dict(vis_ind=vis_ind, vis=vis, vis2=vis2, arc1=arc1, waited=waited, steps=steps, turns=turns,
                decisions=decs, alt_looks=looks, all_busy=all_busy, waits=waits)


def shortest_way_loads(net: RoadNetwork, origin: str, destination: str, *, first: str = "shortest",
                       cache: SswCache | None = None, share: float = 1.0) -> CongestionLoads:
    """Loads of the shortest way the simulation's routing takes when nothing is occupied (q = 0)."""
    return congestion_loads(net, origin, destination, None, first=first, cache=cache, method="exact", share=share)
