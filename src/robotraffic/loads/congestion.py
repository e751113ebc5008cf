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

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..shortest_ways import SswCache, candidates, choice_weight, shortest
from . import _congestion_kernel as _kernel
from . import _congestion_numba as _numba
from .result import ODLoads
from .trips import use_numba

__all__ = [
    "CongestionLoads",
    "choice_probabilities",
    "congestion_loads",
    "shortest_way_loads",
    "measured_q",
    "MeasuredQ",
    "q_array",
    "node_visit_mae",
    "predict_congestion",
    "CongestionPrediction",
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


@dataclass
class MeasuredQ:
    """Blocking probabilities measured by simulations (:func:`measured_q`).

    ``q``/``q_alt`` as :func:`q_array`; ``n``/``n_alt`` the decisions (looks) behind each entry;
    ``wait_weights`` (b, a*) -> {arc: times it was the one taken after an all-occupied wait};
    ``targets`` (``by_target=True``): destination node index -> (q, q_alt) measured over the
    trips to it alone (entries without such decisions: the pooled value).
    """

    q: np.ndarray
    q_alt: np.ndarray
    n: np.ndarray
    n_alt: np.ndarray
    wait_weights: dict
    targets: dict = field(default_factory=dict)

    def for_target(self, t: int) -> tuple[np.ndarray, np.ndarray]:
        """(q, q_alt) for the trips to node index ``t``: per target when measured so, else pooled."""
        return self.targets.get(t, (self.q, self.q_alt))


def _q_of_counts(n, k, na, ka, tried, refused, pooled=None):
    """q = k / n; q' = P(occupied) + (1 − P(occupied)) · refused / tried (see :func:`measured_q`).
    ``pooled`` (q, q', P(refused | tried)) fills the entries without counts."""
    shape = n.shape
    q0, qa0, pr0 = pooled if pooled is not None else (np.zeros(shape), None, np.zeros(shape))
    q = np.where(n > 0, np.divide(k, n, out=np.zeros(shape), where=n > 0), q0)
    # q' = P(occupied) + P(not occupied) P(refused | tried): the control is asked only about the free
    # candidates drawn before one was admitted, and which are drawn does not depend on their own
    # admissibility, so the refusals among the tried ones estimate those of all the free ones
    occ = np.divide(ka - refused, na, out=np.zeros(shape), where=na > 0)
    p_ref = np.where(tried > 0, np.divide(refused, tried, out=np.zeros(shape), where=tried > 0), pr0)
    q_alt = np.where(na > 0, occ + (1 - occ) * p_ref, q if qa0 is None else qa0)
    return q, q_alt, p_ref


def measured_q(net: RoadNetwork, results, by_target: bool = False) -> MeasuredQ:
    """q(b, a) = not-free decisions / decisions, pooled over replications (SimResult.decisions).

    q'(b, c) is the probability that c was not free at a look, made when the first section was
    not free: occupied, or free and refused by the traffic control — the refusals estimated from
    the free candidates the control was asked about (``alt_checks`` [looks, not free, tried,
    refused]): q' = P(occupied) + (1 − P(occupied)) · refused / tried. Where c was never looked
    at, q'(b, c) = q(b, c) (or 0 without data).

    ``by_target``: also q and q' per destination (``SimResult.target_decisions``,
    ``target_alt_checks``), each entry estimated from the trips to that destination alone
    (pooled where they made no such decision). A refusal of avoid-deadlocks depends on the
    robot's whole plan, hence on its target, so pooling over targets mixes different laws.
    """
    shape = (net.n_arcs + 1, net.n_arcs)

    def counts(dec_items, alt_items):
        n = np.zeros(shape)
        k = np.zeros(shape)
        na = np.zeros(shape)
        ka = np.zeros(shape)
        tried = np.zeros(shape)
        refused = np.zeros(shape)
        for (b, a), (c, busy) in dec_items:
            n[b + 1, a] += c
            k[b + 1, a] += busy
        for (b, a), cnt in alt_items:
            na[b + 1, a] += cnt[0]
            ka[b + 1, a] += cnt[1]
            if len(cnt) > 2:
                tried[b + 1, a] += cnt[2]
                refused[b + 1, a] += cnt[3]
        return n, k, na, ka, tried, refused

    n, k, na, ka, tried, refused = counts([kv for res in results for kv in res.decisions.items()],
                                          [kv for res in results for kv in res.alt_checks.items()])
    ww: dict = {}
    for res in results:
        for (b, a, c), cnt in res.wait_choices.items():
            d = ww.setdefault((b, a), {})
            d[c] = d.get(c, 0) + cnt
    q, q_alt, p_ref = _q_of_counts(n, k, na, ka, tried, refused)
    targets: dict = {}
    if by_target:
        dec_t: dict = {}
        alt_t: dict = {}
        for res in results:
            for (b, a, t), c in getattr(res, "target_decisions", {}).items():
                dec_t.setdefault(t, []).append(((b, a), c))
            for (b, a, t), c in getattr(res, "target_alt_checks", {}).items():
                alt_t.setdefault(t, []).append(((b, a), c))
        for t in sorted(dec_t):
            if t < 0:
                continue
            qt, qat, _ = _q_of_counts(*counts(dec_t[t], alt_t.get(t, [])), pooled=(q, q_alt, p_ref))
            targets[t] = (qt, qat)
    return MeasuredQ(q=q, q_alt=q_alt, n=n, n_alt=na, wait_weights=ww, targets=targets)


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


# --------------------------------------------------------------------------- the fixed point


@dataclass
class CongestionPrediction:
    """The fixed point of :func:`predict_congestion`: loads, utilisations, blocking, waits.

    Attributes
    ----------
    status : str
        ``converged``; ``saturated`` (a utilisation reached 1: the figures are those of the
        last iterate and must not be read as a steady state); ``not converged`` (the damped
        iteration ran out of ``max_iter``).
    per_od : list of CongestionLoads
        The pairs (fleet mode: the loaded pairs, then the empty trips ``kind="empty"``).
    rates : list of float
        Trips per second of each entry of ``per_od``.
    q : ndarray (n_arcs + 1, n_arcs)
        Predicted q(b, a) (row b + 1).
    hold : ndarray (n_arcs,)
        Mean seconds a robot holds each section direction (travel, crossing before it under
        avoid-deadlocks, and the waits at its end while it keeps it).
    arc_utilisation, node_utilisation : ndarray
        Busy fraction per section direction's slot (single-lane sections: the shared slot) and
        per capacity-limited node (NaN elsewhere), per lane/place.
    node_wait : ndarray (n_arcs,)
        Mean seconds waited at the end of each arc to enter the node ahead.
    decision_wait : ndarray (n_arcs + 1,)
        Mean seconds waited per decision after arriving by b (row b + 1) for a section.
    trip_time, trip_wait : ndarray
        Predicted mean trip time and mean wait per entry of ``per_od``, seconds.
    iterations : int
    saturated : list of str
        Names of the places whose utilisation reached 1.
    """

    status: str
    per_od: list
    rates: list
    kinds: list
    q: np.ndarray
    hold: np.ndarray
    arc_utilisation: np.ndarray
    node_utilisation: np.ndarray
    node_wait: np.ndarray
    decision_wait: np.ndarray
    trip_time: np.ndarray
    trip_wait: np.ndarray
    iterations: int
    arrival_rate: float
    saturated: list = field(default_factory=list)
    history: list = field(default_factory=list)
    terms: dict = field(default_factory=dict)  # intermediate arrays of the last iterate (diagnostics)
    noise: float = 0.0  # largest Monte Carlo standard error σ of q over the turns (0: every pair enumerated)
    within_noise: bool = False  # converged: the last change of q within the sampled pairs' noise, not below tol

    @property
    def status_text(self) -> str:
        """``status``, saying when convergence is within the Monte Carlo noise of the sampled pairs."""
        if self.status == "converged" and self.within_noise:
            return f"converged within the Monte Carlo noise σ = {self.noise:.1e}"
        return self.status

    @property
    def max_utilisation(self) -> float:
        vals = [float(np.nanmax(self.arc_utilisation))]
        if np.isfinite(self.node_utilisation).any():
            vals.append(float(np.nanmax(self.node_utilisation)))
        return max(vals)

    def node_xi(self, kind: str | None = None) -> dict:
        """(origin, destination) -> node ξ of the entries of ``per_od`` (of one kind)."""
        return {(od.origin, od.destination): od.node_xi for od, k in zip(self.per_od, self.kinds)
                if kind is None or k == kind}


NOISE_Z = 4.0
"""With sampled pairs, the iteration stops once every change of q is within NOISE_Z noise standard deviations."""


def _mc_sigma_q(per_od: list, rates: list, turn_keys, hold: np.ndarray, opposite: list) -> dict:
    """Monte Carlo standard error of the others' occupancy term of q(b, a) from the sampled pairs.

    A trip traverses a section direction at most once (its sections are used once), so the indicator
    X_k = 1[the trip takes a, not from b] of pair k is Bernoulli with mean p_k = T_k(a) − T_k(b, a) and
    the estimate of the others' occupancy (λ_a − λ_{b,a}) H_a = H_a Σ_k r_k p_k from N_k sampled trips
    has variance H_a² Σ_k r_k² p_k (1 − p_k) / (N_k − 1) (enumerated pairs: 0). A single-lane section
    adds the opposite direction's H_o² Σ_k r_k² T_k(o) (1 − T_k(o)) / (N_k − 1). Returns (b, a) → σ.
    """
    var: dict = {}
    sampled = [(od, r) for od, r in zip(per_od, rates) if od.method == "monte-carlo" and od.trips_enumerated > 1]
    if not sampled:
        return var
    for b, a in turn_keys:
        v = 0.0
        for od, r in sampled:
            n = od.trips_enumerated - 1
            p_k = min(max(float(od.arc_traversals[a]) - od.turns.get((b, a), 0.0), 0.0), 1.0)
            v += r * r * hold[a] ** 2 * p_k * (1 - p_k) / n
            o = opposite[a]
            if o >= 0:
                t_o = min(max(float(od.arc_traversals[o]), 0.0), 1.0)
                v += r * r * hold[o] ** 2 * t_o * (1 - t_o) / n
        var[(b, a)] = math.sqrt(v)
    return var


RHO_CAP = 0.99
"""Utilisations above this are capped inside the wait formulas (the iterate is then flagged)."""
# fleet mode without a backlog: empty trips by the simulation's dispatch (`empty_trip_shares`); False: the plain
# destination-to-origin mixture, as before 2026-12-24 (kept for tests/test_stranger7.py's comparison)
EMPTY_BY_DISPATCH = True
EMPTY_EPS = 1e-6  # a dock no task starts from: robots pile up there (w = π_d / ε) unless the nearest rule empties it
EMPTY_ITER = 200  # iterations of the idle robots' placement weights (`empty_trip_shares`)
# idle robots placed at most (`empty_trip_shares`): with k idle among M docks a task finds its origin empty
# about (M − 1) / (k + M − 1) of the time (equal shares), so beyond a few hundred the empty trips are few and
# the cost (k² per convolution) is not worth it
EMPTY_KMAX = 300
# the spill-back overlap only between robots bound for the same exit (`_spill_back`); False: for every robot, as
# before 2026-12-24 (kept for tests/test_congestion.py's comparison on a fork)
SAME_EXIT = True
SATURATED_ITERATIONS = 3
"""A utilisation at or above 1 in this many consecutive iterates ends the iteration: ``saturated``."""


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


def _spill_back(entry_wait: np.ndarray, end_wait: np.ndarray) -> np.ndarray:
    """Seconds per traversal of a section of several lanes by which the wait X to enter it and the
    wait Y at its end overlap: E[X] + E[Y] − E[max(X, Y)] = E[min(X, Y)], taken as min(E[X], E[Y]).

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
    Arrays over arcs, seconds (``entry_wait`` 0 on sections of one lane: there the robot behind is
    spaced by the section, and q's own-stream term carries it).
    """
    return np.minimum(np.maximum(entry_wait, 0.0), np.maximum(end_wait, 0.0))


def empty_trip_shares(net: RoadNetwork, pairs: list[tuple[str, str, float]], robots: int,
                      offered_load: float, state: dict | None = None) -> dict[tuple[str, str], float]:
    """Fleet mode without a backlog: per task, the probability of an empty trip d → o (d ≠ o) under the
    simulation's dispatch (`FleetSimulation._fleet_arrivals`): a task that finds robots idle goes to the idle
    robot nearest its origin o (shortest way, ties by robot id); one that finds all busy waits and goes, first
    come first served, to the robot that frees first, which stands at the destination of its last task.

    Where the idle robots stand: every task takes one from a dock (its origin's, when one stands there) and
    leaves it at its destination, so the idle robots' numbers n_x at the docks are a zero-range process; with
    the task's robot taken from its origin it has the product-form law P(n) ∝ Π_x w_x^{n_x} over the ways of
    placing the k idle robots, w_x = π_d(x) / π_o(x) (destination over origin share: where robots are left
    more often than taken they pile up; with equal shares every placement is equally likely — not the
    binomial placement of independent robots, which puts a robot at most docks). The number k idle that a
    task finds follows the M/M/N law of N = ``robots`` with the offered load A = task rate × mean task cycle
    (robot-seconds per second): P(j busy) ∝ A^j / j! for j < N, and k = 0 with the rest (A^N / N! · N / (N − A)).

    With k idle, the chance that every dock of a set S is empty is h_k(w over the docks outside S) / h_k(w)
    (h_k the complete homogeneous symmetric polynomial of degree k); the nearest robot stands at distance
    level D_l from o (the docks at that shortest-way distance) with P(the nearer docks empty) − P(the nearer
    and level l empty), at dock d of the level in proportion to w_d; none is needed at o itself. With k = 0
    it stands at d with probability π_d (the one that frees first). The nearest-robot rule (a task whose origin
    is empty takes a robot from elsewhere) enters the placement by iteration: w_x = (robots left at x per task)
    / (robots taken from x per task given some stand there), the latter from the placement law itself — for a
    dock no task starts from, the rule is its only way out. The approximation: the product form itself
    (exact for the zero-range process without the rule), checked against a Monte Carlo of the dispatch
    (tests/test_stranger7.py). ``state``: a dict that keeps the placement weights from call to call (the
    fixed point's iterates change the offered load a little each time: a warm start).

    Returns ``{(d, o): probability per task}``; the missing mass is the tasks whose robot stood at o.
    """
    from ..shortest_ways import target_tree

    w0 = state.get("w") if state is not None else None  # the placement weights of the last call: a warm start
    orig: dict[str, float] = {}
    dest: dict[str, float] = {}
    for a, b, sh in pairs:
        orig[a] = orig.get(a, 0.0) + sh
        dest[b] = dest.get(b, 0.0) + sh
    n = int(robots)
    if offered_load >= n or n < 1:
        law = {0: 1.0}
    else:
        terms = [1.0]
        for j in range(1, n + 1):
            terms.append(terms[-1] * offered_load / j)
            if j > offered_load and terms[-1] < 1e-300:  # the rest vanish (a fleet far larger than its load)
                break
        busy_all = len(terms) == n + 1
        queued = terms[n] * n / (n - offered_load) if busy_all else 0.0
        tot = sum(terms[:n]) + queued
        law = {n - j: terms[j] / tot for j in range(min(n, len(terms)))}
        law[0] = law.get(0, 0.0) + queued / tot
    if max(law) > EMPTY_KMAX:  # more idle robots than that are placed as EMPTY_KMAX (their empty trips are few)
        capped: dict[int, float] = {}
        for k, pk in law.items():
            capped[min(k, EMPTY_KMAX)] = capped.get(min(k, EMPTY_KMAX), 0.0) + pk
        law = capped
    docks = sorted(dest, key=lambda x: net.index[x])  # idle robots stand where tasks end
    ks = [k for k in law if k > 0]
    kmax = max(ks, default=0)

    powers = np.arange(kmax + 1)

    def h(weights: np.ndarray) -> np.ndarray:
        """h_0 … h_kmax of ``weights`` (h_k = Σ over placements of k robots of Π w^n): the coefficients of
        Π_x 1 / (1 − w_x z), one geometric series x^j at a time."""
        out_ = np.zeros(kmax + 1)
        out_[0] = 1.0
        for x in weights:
            out_ = np.convolve(out_, float(x) ** powers)[: kmax + 1]
        return out_

    geo = {}
    for o_ in orig:
        h0 = target_tree(net, net.index[o_]).h0
        dist = np.array([round(float(h0[net.index[x]]), 9) for x in docks])
        levels = sorted(set(dist.tolist()))
        geo[o_] = (dist, levels, [np.flatnonzero(dist == lv) for lv in levels])

    def serving(w: np.ndarray, h_all: np.ndarray) -> dict:
        """o -> array (docks, k): P(the robot for a task at o is taken from dock x | k idle), k = 0 … kmax."""
        res_: dict = {}
        for o_, (dist, levels, at_level) in geo.items():
            # P(every dock nearer than level l empty) = h_k(docks of level ≥ l) / h_k(all): the farthest first
            far = [np.zeros(kmax + 1) for _ in range(len(levels) + 1)]
            far[-1][0] = 1.0
            for li in range(len(levels) - 1, -1, -1):
                acc = far[li + 1]
                for ix in at_level[li]:
                    acc = np.convolve(acc, float(w[ix]) ** powers)[: kmax + 1]
                far[li] = acc
            take = np.zeros((len(docks), kmax + 1))
            for li, at in enumerate(at_level):
                wl = w[at].sum()
                if wl > 0:
                    nearest = np.divide(far[li] - far[li + 1], h_all, out=np.zeros(kmax + 1), where=h_all > 0)
                    take[at] += np.outer(w[at] / wl, nearest)
            res_[o_] = take
        return res_

    # the weights: w_x = (robots left at x per task) / (robots taken from x per task, when some stand there),
    # the nearest-robot rule included by iterating (a dock no task starts from is emptied by it alone)
    pd_arr = np.array([dest[x] for x in docks])
    if w0 is not None and len(w0) == len(docks):
        w = np.asarray(w0, dtype=float).copy()
    else:
        w = pd_arr / np.maximum(np.array([orig.get(x, 0.0) for x in docks]), EMPTY_EPS)
        w /= w.max()
    if ks:
        p_idle = np.array([law.get(k, 0.0) for k in range(kmax + 1)])  # P(k idle), k ≥ 1
        p_idle[0] = 0.0
        for _ in range(EMPTY_ITER):
            h_all = h(w)
            take = serving(w, h_all)
            taken = sum(po * (take[o_] @ p_idle) for o_, po in orig.items())
            held = np.array([p_idle @ (1.0 - np.divide(h(np.delete(w, ix)), h_all, out=np.ones(kmax + 1),
                                                    where=h_all > 0)) for ix in range(len(docks))])
            mu = np.divide(taken, held, out=np.full(len(docks), EMPTY_EPS), where=held > 0)
            new_w = pd_arr / np.maximum(mu, EMPTY_EPS)
            new_w /= new_w.max()
            done = np.allclose(new_w, w, rtol=1e-6, atol=1e-9)
            w = 0.5 * w + 0.5 * new_w
            if done:
                break
    if state is not None:
        state["w"] = w
    take = serving(w, h(w)) if ks else {}
    out: dict[tuple[str, str], float] = {}
    for o_, po in orig.items():
        for k, pk in law.items():
            if pk <= 0:
                continue
            for ix, d_ in enumerate(docks):
                if d_ == o_:
                    continue  # a robot already at the origin drives no empty trip
                pr = take[o_][ix, k] if k > 0 else dest[d_]
                if pr > 0:
                    out[(d_, o_)] = out.get((d_, o_), 0.0) + po * pk * pr
    return out


def _refusal_busy(refused: np.ndarray, hold: np.ndarray) -> np.ndarray:
    """Mean time a refusal lasts, seconds: the busy period of the robots that make it.

    ``_Refusals`` takes the robots that close a cycle with the mover as a Poisson number of mean
    X = −ln(1 − r). Seen as an M/G/∞ system — cycle makers arriving at rate Λ = X / H̄ and staying a
    mean H̄ (``hold``: their sojourn on the stretch of the mover's plan where they stand,
    :func:`_refusal_holds`) — the refusal lasts as long as one of them is there, a busy period of
    mean (e^X − 1) / Λ:

        B = H̄ (e^X − 1) / X = H̄ r / ((1 − r) (−ln(1 − r))),    B → H̄ as r → 0.
    """
    r = np.clip(np.asarray(refused, dtype=float), 0.0, 1.0 - 1e-12)
    x = -np.log1p(-r)
    ratio = np.divide(r, (1.0 - r) * x, out=np.ones_like(r), where=x > 1e-12)
    return hold * ratio


def _admitted_rates(release_rate: np.ndarray, refused_first: np.ndarray, refused_other: np.ndarray,
                    occupied: np.ndarray, refusal_hold: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rates at which the candidates of an all-occupied wait become *takeable* under avoid-deadlocks:
    (as another candidate, as the first section a*), arrays (n_arcs + 1, n_arcs), per second.

    A robot that found every candidate not free waits for all of them and takes the first that is
    free and admitted. Candidate c (arrival arc b) was not free for one of two reasons:

    * occupied, with probability π = q / (1 − (1 − q)(1 − r)) (q = ``occupied[b + 1, c]``, r its
      refusal law: ``refused_first`` for a* — cycles through a* only, the robot's own plan —
      ``refused_other`` for the others, a new plan): it frees after 1/μ_c on average (μ =
      ``release_rate[b + 1, c]``, 1 / the expected time until c frees as seen from b), and the
      control then refuses it with probability r, in which case it is free but refused;
    * free but refused: it becomes admissible when the refusal ends, after B (:func:`_refusal_busy`,
      ``refusal_hold`` how long a robot that makes it stays one, :func:`_refusal_holds`).

    So c becomes takeable after T_occ = 1/μ + r B if occupied and T_ref = B if refused. Each
    candidate is taken as an exponential clock of rate

        ρ_c = π / T_occ + (1 − π) / T_ref,

    the mean over its two states of the rates (exact to first order when c's rate is small against
    the others', where P(c first) ≈ ρ_c / Σ is linear in ρ_c); the first of independent clocks is c
    with probability ρ_c / Σ_j ρ_j, after a mean 1 / Σ_j ρ_j seconds. Refusals of 0 give ρ = μ.
    """
    out = []
    for refused in (refused_other, refused_first):
        r = np.clip(refused, 0.0, 1.0)
        busy = _refusal_busy(r, refusal_hold)
        not_free = 1.0 - (1.0 - occupied) * (1.0 - r)
        pi = np.divide(occupied, not_free, out=np.ones_like(not_free), where=not_free > 0)
        t_occ = 1.0 / np.maximum(release_rate, 1e-12) + r * busy
        rate = pi / t_occ + np.divide(1.0 - pi, busy, out=np.zeros_like(busy), where=busy > 0)
        out.append(np.where(r > 0, rate, release_rate))
    return out[0], out[1]


def _refusal_holds(refusals, turns: list, lam_arc: np.ndarray, turn: dict, hold: np.ndarray, m: int) -> dict:
    """t -> (n_arcs + 1, n_arcs): H̄, the mean time a robot that makes a refusal of (b, c) for trips to t
    stays one — its sojourn on the sections of the mover's plan beyond c (``_Refusals.mover_plan``),
    where it stands: robots enter that stretch at rate Σ_i e_i, e_0 = λ_{s_0} and e_i = λ_{s_i} −
    λ_{s_{i−1}, s_i} (those not coming from the plan's previous section), and hold Σ_i λ_{s_i} H_{s_i}
    places on it (Little), so

        H̄ = Σ_i λ_{s_i} H_{s_i} / Σ_i e_i    seconds;

    a robot following the plan stays on it for several sections. Entries without a plan: hold[c]."""
    out = {}
    for t in refusals.targets:
        h = np.tile(hold, (m + 1, 1))
        for b, c in turns:
            plan = refusals.mover_plan(b, c, t)
            if not plan:
                continue
            occupancy = sum(float(lam_arc[s] * hold[s]) for s in plan)
            entries = float(lam_arc[plan[0]]) + sum(max(float(lam_arc[s]) - turn.get((p, s), 0.0), 0.0)
                                                    for p, s in zip(plan, plan[1:]))
            if entries > 0 and occupancy > 0:
                h[b + 1, c] = occupancy / entries
        out[t] = h
    return out


def _plan_arcs(cache: SswCache, head: list, sink: list, a: int, t: int, removed: int) -> list[int]:
    """The avoid-deadlocks plan of a robot that takes arc ``a`` towards ``t``: ``a``, then the
    shortest way on (``cache.route`` avoiding the sections in ``removed``), up to the first node
    without a capacity limit (a sink) or ``t`` — as ``AvoidDeadlocks.route_from``."""
    out = [a]
    v = head[a]
    if v == t or sink[v]:
        return out
    for x in cache.route(v, t, removed) or []:
        out.append(x)
        w = head[x]
        if w == t or sink[w]:
            break
    return out


REFUSAL_CYCLES = 3
"""Longest escape-graph cycle through the mover that :class:`_Refusals` counts (2 or 3; 0: refusals
not modelled). Of the simulated refusals on the two-lane 3 × 3 hall at 1 trip/s the shortest cycle had
two robots in 31 % (first section) / 64 % (other candidates), three in 41 % / 22 %
(``benchmarks/diag_refusals.py``); with three the fixed point predicts 0.029 / 0.371 refused against
0.024 / 0.365 simulated there, and 0.0041 / 0.093 against 0.0046 / 0.115 on the one-lane hall at
0.41 trips/s (docs/loads.md, "Refusals of avoid-deadlocks"). A fourth level of the chain over-counts
with the fixed point's flows and was not kept."""


class _Refusals:
    """Probability that avoid-deadlocks refuses a free section because of a cycle of two or three robots.

    The control admits a move only into a state whose escape graph (h → v when h holds a slot
    of v's plan) stays acyclic. After robot v at node u, arrived by b, takes c, it holds the slots
    of b and c; the move closes a cycle of two when a robot h holds a slot of v's plan beyond c
    (v must wait for h) and h's own plan passes b or c (h must wait for v). Robots on a section
    direction s heading to t' are N(s, t') = λ(s, t') H_s on average (λ(s, t') the flow on s of
    the trips to t', H_s its hold), their plans the shortest way from s to t' up to the next sink;
    taking the robots on the plan's sections as independent Poisson numbers,

        r_t(b, c) = 1 − exp(− Σ_{s ∈ plan(c, t) beyond c} Σ_{t'} N(s, t') · 1[plan(s, t') ∋ slot b or slot c]).

    Three-robot cycles (:data:`REFUSAL_CYCLES` = 3): h's plan passes a slot held by a robot w
    whose plan passes b or c (h waits for w, w for v). With M(s') = Σ_{t''} N(s', t'') 1[plan(s', t'')
    ∋ slot b or slot c] the robots on s' that wait for v, a robot h on s bound for t' that is not in
    a two-robot cycle closes one of three with probability 1 − exp(−Σ_{s' ∈ plan(s, t')} M(s')), and

        r_t(b, c) = 1 − exp(− Σ_s Σ_{t'} N(s, t') · (1[two] + (1 − 1[two]) (1 − e^{−Σ_{s'} M(s')}))).

    The state before the move was safe (no cycle), and the robot already held b then, with a plan
    P_old (at the end of b: the shortest way from b's head, a* first). So a robot h on a section of
    P_old waited for it then, and neither h nor a robot on h's way can have waited for b: those h
    whose plans pass b are absent, and the others are kept with probability e^{−Σ_{s'} Mb(s')}, Mb the
    robots on h's way whose plans pass b (Poisson thinning: the other robots' law is unchanged);
    robots on P_old that need b are absent. For c the first section P_old is c and the plan beyond
    it, so every h is such a robot; a detour's plan may leave P_old, and there h may wait for b.
    Given no cycle of two, the robots on the plan's own sections are not counted again as the w of
    a cycle of three. With Mc the robots whose plans pass c and not b, for h on s bound for t',

        on P_old:  x_h = N(s, t') 1[¬b] e^{−Σ Mb} (1[c] + (1 − 1[c]) (1 − e^{−Σ Mc})),
        off P_old: x_h = N(s, t') (1[b or c] + (1 − 1[b or c]) (1 − e^{−Σ (Mb + Mc)})),

    and r_t(b, c) = 1 − exp(− Σ_h x_h) (first order in the robots h exact:
    ``test_refusal_probability_against_the_escape_graph_monte_carlo``).

    Longer cycles are left out (on the two-lane 3 × 3 hall at 1 trip/s 28 % of the refusals of the
    first section and 12 % of the other candidates' have none shorter: ``benchmarks/diag_refusals.py``);
    the independence of the Poisson numbers along a chain is the approximation. Plans are the
    shortest ways (a robot on a detour has a detour plan); the mover's removes b's and c's sections.
    """

    def __init__(self, net: RoadNetwork, cache: SswCache, slot_of: np.ndarray, limited: list, targets: list[int]):
        self.net, self.cache = net, cache
        self.head = [int(x) for x in net.head]
        self.sink = [not x for x in limited]
        self.bit = [1 << int(x) for x in net.arc_section]
        self.slot_of = [int(x) for x in slot_of]
        self.targets = sorted(set(targets))
        self._own: dict = {}  # (s, t') -> slots of the plan of a robot on s heading to t' (beyond s)
        self._mover: dict = {}  # (b, c, t) -> the plan's arcs beyond c
        self._old: dict = {}  # (b, t) -> slots of the plan a robot at the end of b bound for t had
        self._slot_arcs: dict = {}
        self._pass: dict | None = None  # slot -> (s, k) whose plans pass it
        self._statics: dict = {}
        self._oarcs: dict = {}
        self._law: list | None = None  # per section direction: the law of its robots' number (None: Poisson)
        self._tot: list = []

    def own_slots(self, s: int, t: int) -> frozenset:
        key = (s, t)
        hit = self._own.get(key)
        if hit is None:
            if self.head[s] == t:
                hit = frozenset()
            else:
                arcs = [s] if self.sink[self.head[s]] else _plan_arcs(self.cache, self.head, self.sink, s, t,
                                                                      self.bit[s])
                hit = frozenset(self.slot_of[x] for x in arcs[1:])
            self._own[key] = hit
        return hit

    def mover_plan(self, b: int, c: int, t: int) -> list[int]:
        key = (b, c, t)
        hit = self._mover.get(key)
        if hit is None:
            removed = self.bit[c] | (self.bit[b] if b >= 0 else 0)
            hit = self._mover[key] = _plan_arcs(self.cache, self.head, self.sink, c, t, removed)[1:]
        return hit

    def old_slots(self, b: int, t: int) -> frozenset:
        """Slots of the plan the robot had at the end of b, bound for t: the shortest way from b's head
        with b's section removed (its first section a* included), up to the next sink."""
        key = (b, t)
        hit = self._old.get(key)
        if hit is None:
            v = self.head[b]
            if v == t or self.sink[v]:
                hit = frozenset()
            else:
                arcs = self.cache.route(v, t, self.bit[b]) or []
                out = []
                for x in arcs:
                    out.append(self.slot_of[x])
                    w = self.head[x]
                    if w == t or self.sink[w]:
                        break
                hit = frozenset(out)
            self._old[key] = hit
        return hit

    def probabilities(self, occupancy: np.ndarray, turns: list, lanes: np.ndarray | None = None,
                      phi: np.ndarray | None = None) -> tuple[dict, dict]:
        """(first, other): t -> {(b, c): r_t(b, c)} for the (b, c) in ``turns``, c taken as the first
        section of the robot's plan or as another candidate; ``occupancy[s, k]`` the robots on s
        heading to ``self.targets[k]``. Without ``lanes`` the robots on a section are Poisson; with
        them at most ``lanes[s]`` (the law of :func:`_occupancy_law` with the share ``phi[s]`` that
        queued), their targets drawn in proportion to ``occupancy[s]``.

        The state before the move was safe: no robot holding a section of the plan the robot had at
        the end of b waited, directly or through another, for b (the robot holds b). As the first
        section c is the next of that plan, so every holder on its plan beyond c is such a robot; a
        detour brings a new plan, whose sections outside the old one may hold robots that wait for b.
        """
        first: dict = {t: {} for t in self.targets}
        other: dict = {t: {} for t in self.targets}
        occ = occupancy.tolist()
        nonzero = [[k for k, v in enumerate(row) if v > 0] for row in occ]  # the targets present on each s
        self._tot = [sum(row) for row in occ]
        if lanes is None:
            self._law = None
        else:
            ph = np.zeros(len(occ)) if phi is None else phi
            self._law = [_occupancy_law(int(lanes[s]), tot, float(ph[s])) if tot > 0 else None
                         for s, tot in enumerate(self._tot)]
        for b, c in turns:
            self._add(occ, nonzero, b, c, True, first)
            if b >= 0:
                self._add(occ, nonzero, b, c, False, other)
            else:
                for t in self.targets:
                    if (b, c) in first[t]:
                        other[t][(b, c)] = first[t][(b, c)]
        return first, other

    def _passers(self, slot: int) -> list:
        """(s, k) whose plan (a robot on s bound for ``targets[k]``) passes ``slot``, in order."""
        if self._pass is None:
            self._pass = {}
            for s2 in range(len(self.slot_of)):
                for k, t2 in enumerate(self.targets):
                    for sl in self.own_slots(s2, t2):
                        self._pass.setdefault(sl, []).append((s2, k))
        return self._pass.get(slot, [])

    def _static(self, b: int, c: int, is_first: bool):
        """What of (b, c, kind) does not change between iterates: per target the plan beyond c, its
        slots and those of them that were on the old plan (``safe``); the (s, k) whose plans pass b
        and those whose plans pass c."""
        key = (b, c, is_first)
        hit = self._statics.get(key)
        if hit is None:
            tg = self.targets
            plans = [self.mover_plan(b, c, t) for t in tg]
            if not any(plans):
                hit = None
            else:
                slots = [frozenset(self.slot_of[x] for x in p) for p in plans]
                if is_first or b < 0:
                    olds = [sl | {self.slot_of[c]} for sl in slots]
                else:
                    olds = [self.old_slots(b, t) for t in tg]
                safe = [sl & old for sl, old in zip(slots, olds)]
                pb = set(self._passers(self.slot_of[b])) if b >= 0 else set()
                pc = set(self._passers(self.slot_of[c]))
                hit = plans, slots, safe, olds, pb, pc
            self._statics[key] = hit
        return hit

    def _add(self, occ: list, nonzero: list, b: int, c: int, is_first: bool, out: dict) -> None:
        st = self._static(b, c, is_first)
        if st is None:  # the plan ends with c (a sink or the target ahead): nothing to wait for
            return
        plans, slots, safe, olds, pb, pc = st
        # the robots on s' whose plans pass b (lb) and those whose plans pass c but not b (lc)
        lb = [0.0] * len(occ)
        lc = [0.0] * len(occ)
        any_link = False
        sb = self.slot_of
        for s2, k in pb:
            v = occ[s2][k]
            if v > 0:
                lb[s2] += v
                any_link = True
        for s2, k in pc:
            if (s2, k) not in pb:
                v = occ[s2][k]
                if v > 0:
                    lc[s2] += v
                    any_link = True
        if not any_link:
            return
        three = REFUSAL_CYCLES >= 3
        none_of = self._none_of
        for t, plan, pslots, psafe, pold in zip(self.targets, plans, slots, safe, olds):
            ys = []  # (s, expected robots on s that close a cycle with the mover)
            for s in plan:  # h on s, bound for t2: waits for the mover, or for a robot that does
                row = occ[s]
                on_old = sb[s] in psafe
                y = 0.0
                for k in nonzero[s]:
                    nb, nc = (s, k) in pb, (s, k) in pc
                    if on_old:
                        # h held a section of the old plan, so neither h nor a robot it waits for
                        # waited for b (the state was safe): h needs no b, the robots on its way
                        # that need b are absent (thinning: the others are unchanged)
                        if nb:
                            continue
                        if not nc and not three:
                            continue
                        wb, wbc = [], []
                        for s2 in self._own_arcs(s, k):
                            if sb[s2] not in pslots:  # a robot there on the plan would be an h itself
                                vb = 0.0 if sb[s2] in pold else lb[s2]  # one on the old plan that needs b: not safe
                                if vb > 0:
                                    wb.append((s2, vb))
                                if vb + lc[s2] > 0:
                                    wbc.append((s2, vb + lc[s2]))
                        keep = none_of(wb) if wb else 1.0
                        y += row[k] * (keep if nc else keep - (none_of(wbc) if wbc else 1.0))
                    elif nb or nc:
                        y += row[k]
                    elif three:
                        wbc = []
                        for s2 in self._own_arcs(s, k):
                            if sb[s2] not in pslots:
                                v = (0.0 if sb[s2] in pold else lb[s2]) + lc[s2]
                                if v > 0:
                                    wbc.append((s2, v))
                        if wbc:
                            y += row[k] * (1.0 - none_of(wbc))
                if y > 0:
                    ys.append((s, y))
            if ys:
                out[t][(b, c)] = 1.0 - none_of(ys)

    def _none_of(self, pairs: list) -> float:
        """P(no robot of the kinds counted is on any of the sections), ``pairs`` (s, y): y the expected
        robots of those kinds on s. Poisson numbers: e^{−Σ y}; at most c robots on s (``lanes``), each
        of the kinds with probability y / N̄_s: Π_s G_s(1 − y / N̄_s), G_s the generating function of
        their number (:func:`_occupancy_law`)."""
        if self._law is None:
            return math.exp(-sum(y for _, y in pairs))
        p = 1.0
        for s, y in pairs:
            law, tot = self._law[s], self._tot[s]
            z = max(0.0, 1.0 - y / tot)
            g = 0.0
            zn = 1.0
            for pn in law:
                g += pn * zn
                zn *= z
            p *= g
        return p

    def _own_arcs(self, s: int, k: int) -> list[int]:
        key = (s, k)
        hit = self._oarcs.get(key)
        if hit is None:
            hit = self._oarcs[key] = self._arcs_of(self.own_slots(s, self.targets[k]))
        return hit

    def _arcs_of(self, slots: frozenset) -> list[int]:
        hit = self._slot_arcs.get(slots)
        if hit is None:
            hit = self._slot_arcs[slots] = [a for a, s in enumerate(self.slot_of) if s in slots]
        return hit


def predict_congestion(
    scenario,
    net: RoadNetwork | None = None,
    *,
    arrival_rate: float | None = None,
    damping: float = 0.7,
    tol: float = 1e-5,
    max_iter: int = 200,
    eps: float = 1e-9,
    max_states: int = 200_000,
    samples: int = 20_000,
    cache: SswCache | None = None,
    progress=None,
) -> CongestionPrediction:
    """Congestion ξ, blocking and waits of a scenario's fleet without simulating it.

    ``progress(done, max_iter)``, optional, is called after every pair of every iterate with the
    iterates done so far (fractional within an iterate); ``max_iter`` bounds the iterates.

    The fixed point (docs/loads.md, "Congestion loads") iterates, damped:

    1. congestion ξ of every pair for the current q (exact merged states; Monte Carlo when
       a pair needs more than ``max_states``), giving per trip the traversals of every turn
       (b → a), the decisions and the expected all-occupied waits;
    2. flows λ_{b,a} = Σ_k λ_k turns_k(b, a), λ_a = Σ_b λ_{b,a}; node flows λ_x;
    3. holding times, inner-iterated: a capacity-limited node x is held for its crossing time
       (hold-and-wait: plus the wait for an exit, spent in x); a section direction a for
       its travel time l_a / v (avoid-deadlocks: plus the crossing before it, the exit being
       taken with the node) plus the waits at its end while the robot keeps it — for the
       node ahead, and (avoid-deadlocks) for an exit of it: *hold-and-wait*, so waits
       propagate upstream. Utilisation ρ = λ H / lanes.
    4. q(b, a) = P(a is not free for a robot arriving by b) for lanes = 1:
       ρ_a − λ_{b,a} H_a + P_own(b, a): the other streams as seen by a Poisson observer,
       plus the robot before it on b, which went to a with probability λ_{b,a} / λ_b and is
       still there when G = e + pre_b + l_b / v < H_a (e the idle time of b after it left: 0 when
       a robot was waiting for b, else Exp(λ_b); pre_b the crossing before b under
       avoid-deadlocks). Lanes c > 1: q = P(N ≥ c) + P(N = c − 1) P_own, N the others'
       occupancy in c places whose blocked arrivals queue with probability φ (the share of
       the robots that found a occupied and queued for it): π_n ∝ A^n/n! up to c, then
       geometric with ratio φA/c — Erlang's loss law at φ = 0, his delay law at φ = 1, A set
       by the carried load. Single-lane sections add the probability that the opposite direction holds
       the lock. Origins (Poisson appearances): q = ρ_a.
    5. waits: entering node x from a, W = q_x(a) R_x / (1 − ρ_x) (Pollaczek–Khinchine with
       the arrival's own probability of finding x busy, R_x the residual holding time);
       all candidates occupied, 1 / Σ_c (1 − ρ_c) / R_c (the first of them to free). On a
       section of several lanes the wait to enter it and the wait at its end overlap
       (:func:`_spill_back`: max(X, Y) in all, not X + Y); the overlap is neither held nor counted twice.
    6. avoid-deadlocks: a free section is refused when the move closes a cycle of two or three
       robots in the escape graph (:class:`_Refusals`, per target from the flows per target and
       the shortest-way plans); the decisions of the trips to t see 1 − (1 − q)(1 − r_t), and an
       all-occupied wait ends on the first candidate that is free *and admitted*: an occupied one
       after its release and, if then refused, the refusal's end; a refused one at the refusal's end
       (:func:`_admitted_rates`, :func:`_refusal_busy`).

    Open mode: λ_k = share_k · arrival_rate. Fleet mode: the loaded pairs at the task rate
    (with a backlog: fleet size / mean cycle time, iterated) plus empty trips from each
    destination to each origin in proportion to their shares (independence of consecutive
    tasks; the nearest-robot assignment is not modelled); dwell is spent at docks, which
    never block. Stops with ``saturated`` as soon as a utilisation reaches 1.
    """
    net = net or RoadNetwork(scenario)
    cfg = scenario.simulation
    cache = cache or SswCache(net)
    m, n = net.n_arcs, net.n_nodes
    ad = cfg.traffic_control == "avoid-deadlocks"
    first = "plan" if ad else "shortest"
    lam_total = float(arrival_rate if arrival_rate is not None else cfg.arrival_rate)
    tail = [int(x) for x in net.tail]
    head = [int(x) for x in net.head]
    secs = [net.sections[int(s)] for s in net.arc_section]
    travel = np.array([float(net.length[a]) / min(cfg.speed, secs[a].speed_limit or math.inf) for a in range(m)])
    lanes = np.array([s.lanes for s in secs], dtype=float)
    limited = [c is not None for c in net.capacity]
    node_cap = np.array([c if c is not None else np.inf for c in net.capacity], dtype=float)
    cross = np.array([cfg.crossing_time if k == "crossing" else 0.0 for k in net.kind])
    # slots: single-lane sections share one slot between both directions
    slot_of = np.zeros(m, dtype=int)
    slot_key: dict = {}
    for a in range(m):
        key = ("sec", secs[a].index) if secs[a].single_lane else ("arc", a)
        slot_of[a] = slot_key.setdefault(key, len(slot_key))
    opposite = [-1] * m
    for a in range(m):
        if secs[a].single_lane:
            for o in range(m):
                if o != a and int(net.arc_section[o]) == secs[a].index:
                    opposite[a] = o
    # the pairs
    pairs = scenario.od_pairs()
    entries: list[tuple[str, str, float, str]] = [(a, b, s, "loaded" if cfg.mode == "fleet" else "trip")
                                                  for a, b, s in pairs]
    if cfg.mode == "fleet":
        orig: dict = {}
        dest: dict = {}
        for a, b, s in pairs:
            orig[a] = orig.get(a, 0.0) + s
            dest[b] = dest.get(b, 0.0) + s
        for d_, pd in dest.items():
            for o_, po in orig.items():
                if d_ != o_:
                    entries.append((d_, o_, pd * po, "empty"))  # with a backlog; else `empty_trip_shares`
    dispatch = cfg.mode == "fleet" and not cfg.fleet.backlog and EMPTY_BY_DISPATCH
    decs = []
    for o_, d_, _, _ in entries:
        t = net.index[d_]
        dec = _Decisions(net, cache, t, np.zeros((m + 1, m)), np.zeros((m + 1, m)), lanes / travel, None, first)
        decs.append(dec)
    q = np.zeros((m + 1, m))
    hold = travel + np.array([cross[tail[a]] if ad and limited[tail[a]] else 0.0 for a in range(m)])
    node_wait = np.zeros(m)
    dec_wait = np.zeros(m + 1)
    node_hold = cross.copy()
    wait_rate = np.tile(lanes / np.maximum(hold / 2, 1e-9), (m + 1, 1))
    status = "not converged"
    it = 0
    noise_sd, within = 0.0, False
    saturated: list[str] = []
    history: list = []
    terms: dict = {}
    sat_run = 0
    lam_tasks = lam_total
    backlog = cfg.mode == "fleet" and cfg.fleet.backlog
    per_od: list = []
    rates: list = []
    arc_u = np.zeros(m)
    node_u = np.full(n, np.nan)
    trip_time = np.zeros(len(entries))
    trip_wait = np.zeros(len(entries))
    # avoid-deadlocks' refusals of free sections (two-robot cycles, `_Refusals`), per target, damped as q
    # (its own shortest-way cache: the queries must not change the remembered ways of the shared one, whose
    # floats the enumeration's ssw depend on — a run and a sweep's worker must give the same numbers)
    refusals = _Refusals(net, SswCache(net), slot_of, limited, [net.index[e[1]] for e in entries]) \
        if ad and REFUSAL_CYCLES > 0 else None
    ref_turns: list = []
    if refusals is not None:
        for o_ in sorted({net.index[e[0]] for e in entries}):
            ref_turns += [(-1, int(a)) for a in net.out_arcs[o_]]
        for b in range(m):
            ref_turns += [(b, int(a)) for a in net.out_arcs[head[b]] if int(net.arc_section[a]) != int(net.arc_section[b])]
    ref = {t: np.zeros((m + 1, m)) for t in (refusals.targets if refusals is not None else [])}  # as a*
    ref_hold = {t: np.tile(hold, (m + 1, 1)) for t in ref}  # mean hold of the robots making a refusal
    ref_alt = {t: np.zeros((m + 1, m)) for t in ref}  # as another candidate
    cycle = None  # fleet mode without a backlog: the mean task cycle of the last iterate (dispatch of empty trips)
    fleet_capped = False  # ... and whether the fleet serves fewer tasks than are offered
    placement: dict = {}  # the idle robots' placement weights, carried from iterate to iterate
    for it in range(1, max_iter + 1):
        if dispatch:
            if cycle is None:  # first iterate: the loaded trips' free-flow travel (its own cache: see _Refusals)
                own = SswCache(net)
                cycle = cfg.dwell + sum(s_ * float(np.dot(shortest_way_loads(net, a_, b_, first=first,
                                                                             cache=own).arc_traversals, travel))
                                        for a_, b_, s_ in pairs)
            got = empty_trip_shares(net, pairs, cfg.fleet.robots, lam_tasks * cycle, state=placement)
            entries = [(o_, d_, got.get((o_, d_), 0.0) if k_ == "empty" else sh, k_) for o_, d_, sh, k_ in entries]
        per_od = []
        q_t: dict = {}
        for k_pair, ((o_, d_, share, kind), dec) in enumerate(zip(entries, decs)):
            # who frees first: the one whose remaining hold, as seen from b, is shortest — under avoid-deadlocks
            # the first to be free and admitted (`_admitted_rates`: refused candidates wait for the refusal's end)
            if refusals is not None:  # not free: occupied, or free and refused
                t_ = net.index[d_]
                if t_ not in q_t:
                    q_t[t_] = (1 - (1 - q) * (1 - ref[t_]), 1 - (1 - q) * (1 - ref_alt[t_]),
                               *_admitted_rates(wait_rate, ref[t_], ref_alt[t_], q, ref_hold[t_]))
                dec.q, dec.q_alt, dec.rate, dec.rate_first = q_t[t_]
                dec.wait_rate, dec.wait_rate_first = dec.rate, dec.rate_first
            else:
                dec.q = q
                dec.q_alt = q
                dec.rate = wait_rate
                dec.wait_rate = wait_rate
            dec.reset()
            per_od.append(congestion_loads(net, o_, d_, decisions=dec, method="auto", eps=eps, max_states=max_states,
                                           samples=samples, seed=k_pair, share=share))  # same draws every iterate
            if progress is not None:
                progress(it - 1 + (k_pair + 1) / len(entries), max_iter)
        rates = [lam_tasks * share for (_, _, share, _) in entries]
        # flows
        turn: dict = {}
        lam_arc = np.zeros(m)
        waited = np.zeros(m)
        ab = np.zeros(m + 1)  # all-occupied decisions per second after arriving by b
        abw = np.zeros(m + 1)  # seconds waited per second at them
        blocked_first = np.zeros(m)  # robots per second that found their first section occupied
        for od, r in zip(per_od, rates):
            for k, v in od.turns.items():
                turn[k] = turn.get(k, 0.0) + r * v
            for (b, a), v in od.decisions.items():
                blocked_first[a] += r * v * q[b + 1, a]
            lam_arc += r * od.arc_traversals
            waited += r * od.waited
            for b, (cnt, w) in od.waits.items():
                ab[b + 1] += r * cnt
                abw[b + 1] += r * w
        lam_node = np.zeros(n)
        for a in range(m):
            lam_node[head[a]] += lam_arc[a]
        lam_dec = np.zeros(m + 1)  # decisions per second after arriving by b
        for (b, _a), v in turn.items():
            lam_dec[b + 1] += v
        dec_wait = np.divide(abw, lam_dec, out=np.zeros(m + 1), where=lam_dec > 0)
        p_dec_wait = np.divide(ab, lam_dec, out=np.zeros(m + 1), where=lam_dec > 0)
        # holding times (inner iteration: the node waits and the holds depend on each other)
        pre = np.array([cross[tail[a]] if ad and limited[tail[a]] else 0.0 for a in range(m)])
        # least time between two robots' arrivals at the end of a section of several lanes: they pass the
        # node before it one at a time (its crossing time); the hold of the next section starts at once
        # under avoid-deadlocks, after crossing the node ahead under hold-and-wait
        spacing = np.array([max((cross[tail[a]] if limited[tail[a]] else 0.0) - (0.0 if ad else cross[head[a]]), 0.0)
                            for a in range(m)])
        # Spill-back through sections of several lanes: a robot that waits X to enter a (all its lanes held)
        # and would wait Y at its end had it entered at once waits max(X, Y) in all, not X + Y — the queue
        # ahead of it moves on while it waits (`_spill_back`). X̄_a: the mean all-occupied wait at the
        # decisions a is entered from; π_a: the share of a's entries that followed such a wait.
        multi = lanes > 1
        entry_wait = np.zeros(m)  # E[X] per traversal of a
        if multi.any():
            w_num = np.zeros(m)
            w_den = np.zeros(m)
            for (b, a), v in turn.items():
                w_num[a] += v * dec_wait[b + 1]
                w_den[a] += v * p_dec_wait[b + 1]
            x_bar = np.divide(w_num, w_den, out=np.zeros(m), where=w_den > 0)
            pi_w = np.minimum(1.0, np.divide(waited, lam_arc, out=np.zeros(m), where=lam_arc > 0))
            entry_wait = np.where(multi, pi_w * x_bar, 0.0)
        # the tandem's overlap needs the robots at a's end to leave in order: the robot ahead, which the one
        # that waited to enter queues behind, must be bound for the same exit — Σ_c (λ_{a,c} / λ_a)², 1 with
        # one exit (`_spill_back`)
        same_exit = np.ones(m)
        if multi.any() and SAME_EXIT:
            sq = np.zeros(m)
            for (b_, c_), v in turn.items():
                if b_ >= 0 and multi[b_] and lam_arc[b_] > 0:
                    sq[b_] += (v / lam_arc[b_]) ** 2
            same_exit = np.where(sq > 0, np.minimum(sq, 1.0), 1.0)
        absorbed = np.zeros(m)
        saturated = []
        for _inner in range(50):
            # node holds: crossing, plus (hold-and-wait) the exit wait spent inside
            node_hold = cross.copy()
            if not ad:
                for a in range(m):
                    x = head[a]
                    if limited[x] and lam_node[x] > 0:
                        node_hold[x] += lam_dec[a + 1] * dec_wait[a + 1] / lam_node[x]
            node_rho = np.where(np.array(limited), lam_node * node_hold / node_cap, np.nan)
            new_wait = np.zeros(m)
            qx = np.zeros(m)
            for a in range(m):
                x = head[a]
                if not limited[x] or lam_arc[a] <= 0 or node_hold[x] <= 0:
                    continue
                rho = min(node_rho[x], RHO_CAP)  # past 1 the iterate is flagged saturated; keep it finite
                own = 0.0
                if node_cap[x] == 1:
                    own = _p_within(travel[a], lam_arc[a], 0.0, node_hold[x], 0.0, 0.0)
                    qx[a] = min(1.0, max(0.0, rho - lam_arc[a] * node_hold[x] + own))
                else:
                    # every robot queues for the node ahead: Erlang's delay law (φ = 1)
                    tail_c, below = _occupancy_tail(int(node_cap[x]), (lam_node[x] - lam_arc[a]) * node_hold[x], 1.0)
                    qx[a] = min(1.0, tail_c + below * own)
                c_part = cross[x]
                w_part = node_hold[x] - c_part
                resid = (c_part**2 + 2 * c_part * w_part + 2 * w_part**2) / (2 * node_hold[x])
                new_wait[a] = qx[a] * resid / (1 - rho)
            node_wait = new_wait
            end_wait = node_wait + (np.array([dec_wait[a + 1] if ad and limited[head[a]] else 0.0 for a in range(m)]))
            absorbed = same_exit * _spill_back(entry_wait, end_wait)  # made up at a's end: not held on a
            new_hold = pre + travel + end_wait - absorbed
            done = np.allclose(new_hold, hold, rtol=1e-9, atol=1e-9)
            hold = new_hold
            if done:
                break
        slot_load = np.bincount(slot_of, lam_arc * hold, minlength=len(slot_key))
        slot_lanes = np.bincount(slot_of, lanes, minlength=len(slot_key)) / np.maximum(
            np.bincount(slot_of, minlength=len(slot_key)), 1)
        arc_u = (slot_load / slot_lanes)[slot_of]
        node_u = node_rho
        for a in np.flatnonzero(arc_u >= 1):
            saturated.append(f"section direction {net.node_ids[tail[a]]}->{net.node_ids[head[a]]}")
        for x in range(n):
            if limited[x] and node_rho[x] >= 1:
                saturated.append(f"node {net.node_ids[x]}")
        if saturated:
            sat_run += 1
        else:
            sat_run = 0
        # residual times until an occupied section frees (release rates of "who frees first")
        wpart = hold - pre - travel
        wpart_y = wpart + absorbed  # the wait at the end as if the robot had entered at once (Y, `_spill_back`)
        qwait = np.minimum(1.0, qx + np.array([p_dec_wait[a + 1] if ad and limited[head[a]] else 0.0
                                               for a in range(m)]))
        resid = np.where(hold > 0, ((hold - wpart) ** 2 + 2 * (hold - wpart) * wpart
                                    + 2 * np.where(qwait > 0, wpart**2 / np.maximum(qwait, 1e-12), 0.0))
                         / (2 * np.maximum(hold, 1e-12)), 0.0)
        # robots that found every candidate occupied queue for it: a robot that finds a busy waits
        # R + E[N_q | busy] H, E[N_q | busy] = λ_q E[w | busy] / P(busy) (Little), so
        # E[w | busy] = R / (1 − λ_q H / P(busy)) — Pollaczek–Khinchine when everyone queues
        # (a single-lane section is one queue: the robots waiting at either end for its slot count)
        queued = np.bincount(slot_of, waited * hold / lanes, minlength=len(slot_key))[slot_of]
        rho_wait = np.minimum(np.divide(queued, arc_u, out=np.zeros(m), where=arc_u > 0), RHO_CAP)
        # φ_a: of the robots whose first section a was occupied, the share that queued (lanes > 1)
        phi = np.minimum(1.0, np.divide(waited, blocked_first, out=np.zeros(m), where=blocked_first > 0))
        # q for every turn a decision may look at, and the mean time until the section frees
        q_new = np.zeros((m + 1, m))
        # turns without flow in this iterate (a Monte Carlo pair may miss an arc that q, damped, still
        # blocks) keep the plain release rate, lanes / (H / 2), so an all-occupied wait stays finite
        wait_rate = np.tile(lanes / np.maximum(hold / 2, 1e-9), (m + 1, 1))
        pi0 = np.minimum(1.0, np.divide(waited, lam_arc, out=np.zeros(m), where=lam_arc > 0))
        terms = {"pi0": pi0, "qwait": qwait, "wpart": wpart, "lam_arc": lam_arc, "turn": turn, "resid": resid,
                 "qx": qx, "lam_dec": lam_dec, "p_dec_wait": p_dec_wait, "wait_rate": None,
                 "absorbed": absorbed, "same_exit": same_exit, "fleet_capped": fleet_capped, "offered_rate": lam_total}
        for b in range(-1, m):
            node = head[b] if b >= 0 else None
            outs = range(m) if b < 0 else net.out_arcs[node]
            for a in outs:
                a = int(a)
                if b >= 0 and int(net.arc_section[a]) == int(net.arc_section[b]):
                    continue
                if lam_arc[a] <= 0 and (b < 0 or lam_dec[b + 1] <= 0):
                    continue
                lba = turn.get((b, a), 0.0)
                own_res = 0.0
                if b < 0:
                    own = 0.0
                    lba_use = 0.0
                else:
                    lam_b = lam_arc[b]
                    frac = lba / lam_b if lam_b > 0 else 0.0
                    # one lane: the robot behind enters b only when the one ahead has left it (and taken
                    # a), so it reaches the decision at least pre_b + l_b / v later (avoid-deadlocks: it takes
                    # b with the node before it and crosses that first). Several lanes: it may follow at
                    # once, spaced only by the node before b (`spacing`)
                    if lanes[b] == 1:
                        g = pre[b] + travel[b]
                        p0 = pi0[b]
                        own = frac * _p_within(g, lam_b, p0, hold[a] - wpart[a], qwait[a], wpart[a])
                    else:
                        # ... and the one ahead may still wait at the end of b (for a: the robot behind finds
                        # a not free) or have entered a later by its wait W_b: P(G < W_b + H_a), G the gap
                        # between their entries into b (no lane spacing: e ~ Exp(λ_b) always)
                        g, p0 = spacing[b], 0.0
                        q_both = 1 - (1 - qwait[b]) * (1 - qwait[a])
                        # (the waits at the ends as if both had entered at once: arrivals at b's end unspaced)
                        own = frac * _p_within(g, lam_b, p0, hold[a] - wpart[a], q_both, wpart_y[a] + wpart_y[b])
                    own_res = frac * _own_residual(g, lam_b, p0, hold[a])
                    lba_use = lba
                c = int(lanes[a])
                if c == 1:
                    others = slot_load[slot_of[a]] - lba_use * hold[a]
                    if opposite[a] >= 0:
                        others = lam_arc[a] * hold[a] - lba_use * hold[a] + lam_arc[opposite[a]] * hold[opposite[a]]
                    val = others + own
                else:
                    tail_c, below = _occupancy_tail(c, max(lam_arc[a] - lba_use, 0.0) * hold[a], float(phi[a]))
                    val = tail_c + below * own
                    if opposite[a] >= 0:
                        p_opp = 1 - math.exp(-lam_arc[opposite[a]] * hold[opposite[a]])
                        val = 1 - (1 - p_opp) * (1 - val)
                q_new[b + 1, a] = min(1.0, max(0.0, val))
                # found occupied: by the robot ahead on b (its remaining hold) or by another (the residual)
                # c occupied lanes: the first of them frees after 2 R / (c + 1) (exact for equal fixed holds)
                r_first = resid[a] * 2.0 / (lanes[a] + 1.0)
                if c == 1:
                    other_p = max(val - own, 0.0)
                    res_t = (other_p * r_first + own_res) / val if val > 0 else r_first
                else:
                    res_t = _first_release(c, tail_c, below * own, own_res / own if own > 0 else 0.0, resid[a])
                res_t /= 1 - rho_wait[a]
                wait_rate[b + 1, a] = 1.0 / max(res_t, 1e-9)
        terms["wait_rate"] = wait_rate
        # trip times
        for i, (od, (o_, _d, _s, _k)) in enumerate(zip(per_od, entries)):
            s_ = net.index[o_]
            w = (float(np.dot(od.arc_traversals, node_wait - absorbed)) + sum(v[1] for v in od.waits.values()))
            tt = float(np.dot(od.arc_traversals, travel))
            visits = od.node_visits.copy()
            visits[s_] -= 1.0
            tt += float(np.dot(visits, cross)) + w
            trip_time[i] = tt
            trip_wait[i] = w
        if dispatch or backlog:
            # the mean task cycle: its loaded and empty trips (shares per task) and the dwell. With a backlog the
            # robots work back to back: N / cycle tasks per second; without one a fleet too small for the tasks
            # offered serves that many too (the rest queue): the traffic is that of the tasks served
            loaded = sum(e[2] * trip_time[i] for i, e in enumerate(entries) if e[3] == "loaded")
            empty = sum(e[2] * trip_time[i] for i, e in enumerate(entries) if e[3] == "empty")
            cycle = loaded + empty + cfg.dwell
            most = cfg.fleet.robots / max(cycle, 1e-9)
            target = most if backlog else min(lam_total, most)
            lam_tasks = (1 - damping) * lam_tasks + damping * target if it > 1 else target
            fleet_capped = dispatch and lam_total > most
        delta = float(np.max(np.abs(q_new - q))) if q.size else 0.0
        delta_ref = 0.0
        if refusals is not None:
            occ = np.zeros((m, len(refusals.targets)))
            col = {t: k for k, t in enumerate(refusals.targets)}
            for od, r in zip(per_od, rates):
                occ[:, col[net.index[od.destination]]] += r * od.arc_traversals * hold
            for which, (tab, got) in enumerate(zip((ref, ref_alt), refusals.probabilities(occ, ref_turns, lanes, phi))):
                for t, rt in got.items():
                    new_r = np.zeros((m + 1, m))
                    for (b, c), v in rt.items():
                        new_r[b + 1, c] = v
                    delta = max(delta, float(np.max(np.abs(new_r - tab[t]))))
                    delta_ref = max(delta_ref, float(np.max(np.abs(new_r - tab[t]))))
                    tab[t] = (1 - damping) * tab[t] + damping * new_r
            terms["refusal"] = ref_alt
            terms["refusal_first"] = ref
            terms["phi"] = phi
            ref_hold = _refusal_holds(refusals, ref_turns, lam_arc, turn, hold, m)  # how long refusals last
            terms["refusal_hold"] = ref_hold
        history.append((it, delta, float(np.nanmax(arc_u)) if m else 0.0))
        # Sampled pairs: the draws are the same every iterate (seed per pair) but a trip whose path changes
        # shifts the uniforms of all the trips after it, so the iterates' noise does not die out. With σ the
        # standard error of a q_new (`_mc_sigma_q`) and q_new's noise independent between iterates, the damped
        # q (weights d (1 − d)^j) has variance σ² d² / (1 − (1 − d)²), so q_new − q has standard deviation
        # κσ, κ² = 1 + d² / (1 − (1 − d)²): stop when every change of q is within max(tol, NOISE_Z κ σ), and
        # the refusals' changes within max(tol, NOISE_Z κ σ_max) (they are made from the same sampled flows).
        sig = _mc_sigma_q(per_od, rates, [(b_ - 1, a_) for b_, a_ in zip(*np.nonzero(q_new + q))], hold, opposite)
        noise_sd = max(sig.values(), default=0.0)
        within = False
        if sig and delta >= tol:
            kappa = math.sqrt(1 + damping**2 / (1 - (1 - damping) ** 2))
            bound = np.full((m + 1, m), tol)
            for (b_, a_), sd in sig.items():
                bound[b_ + 1, a_] = max(tol, NOISE_Z * kappa * sd)
            ref_ok = delta_ref < max(tol, NOISE_Z * kappa * noise_sd)
            within = bool(np.all(np.abs(q_new - q) <= bound)) and ref_ok
        q = (1 - damping) * q + damping * q_new
        if sat_run >= SATURATED_ITERATIONS:
            status = "saturated"
            break
        if (delta < tol or within) and it > 1:
            status = "saturated" if saturated else "converged"
            break
    return CongestionPrediction(
        status=status, per_od=per_od, rates=rates, kinds=[e[3] for e in entries], q=q, hold=hold,
        arc_utilisation=arc_u, node_utilisation=node_u, node_wait=node_wait, decision_wait=dec_wait,
        trip_time=trip_time, trip_wait=trip_wait, iterations=it, arrival_rate=lam_tasks, saturated=saturated,
        history=history, terms=terms, noise=noise_sd if it else 0.0, within_noise=within if it else False,
    )
