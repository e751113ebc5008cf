"""Monte Carlo loads: sampled trips under any rule, with standard errors.

Under the simple rules (edge-simple, node-simple) trips are sampled one at a time by the
compiled trip sampler (:mod:`robotraffic.loads.trips`: the paper's rule evaluated on the
trip's own used set, ssw from the shared target tree with remembered detours and A*;
numba-compiled, or the same code uncompiled with ``ROBOTRAFFIC_NUMBA=0``). Under the
memoryless rules the transition table of the chain is built once and sampled in batches,
all trips of a batch advancing one step at a time (lock-step).

Estimates per node and arc: mean over trips of the visit indicator (ξ), of the visit count
and of the traversal count, each with standard error σ̂/√N.
"""

from __future__ import annotations

import math
import time

import numpy as np

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..shortest_ways import SswCache, candidates, draw
from .markov import chain_model
from .result import ODLoads

__all__ = ["monte_carlo_loads", "per_trip_reference_loads", "node_xi_max_se"]


class _Acc:
    """Sums and sums of squares of per-trip counts."""

    def __init__(self, n: int, m: int):
        self.vis_ind = np.zeros(n)
        self.vis = np.zeros(n)
        self.vis2 = np.zeros(n)
        self.arc = np.zeros(m)
        self.arc2 = np.zeros(m)
        self.trips = 0

    def add(self, visits: np.ndarray, arcs: np.ndarray) -> None:
        v = visits.astype(float)
        a = arcs.astype(float)
        self.vis_ind += (v > 0).sum(axis=0)
        self.vis += v.sum(axis=0)
        self.vis2 += (v * v).sum(axis=0)
        self.arc += a.sum(axis=0)
        self.arc2 += (a * a).sum(axis=0)
        self.trips += len(v)

    def add_sums(self, vis_ind, vis, vis2, arc, arc2, trips: int) -> None:
        """Add sums over ``trips`` trips computed elsewhere (the trip sampler)."""
        self.vis_ind += vis_ind
        self.vis += vis
        self.vis2 += vis2
        self.arc += arc
        self.arc2 += arc2
        self.trips += trips

    def result(self):
        n = self.trips

        def mean_se(s1, s2):
            mean = s1 / n
            var = np.maximum(s2 / n - mean * mean, 0.0) * n / max(n - 1, 1)
            return mean, np.sqrt(var / n)

        xi, xi_se = mean_se(self.vis_ind, self.vis_ind)
        visits, visits_se = mean_se(self.vis, self.vis2)
        arcs, arcs_se = mean_se(self.arc, self.arc2)
        return xi, xi_se, visits, visits_se, arcs, arcs_se

    def to_loads(self, origin: str, destination: str, s: int, t: int, *, share: float, rule: str,
                 steps: int) -> ODLoads:
        """The estimates as ODLoads; origin and destination are visited by definition (ξ = 1, se 0)."""
        xi, xi_se, vis, vis_se, trav, trav_se = self.result()
        xi[s] = xi[t] = 1.0
        xi_se[s] = xi_se[t] = 0.0
        return ODLoads(
            origin=origin, destination=destination, share=share, rule=rule, method="monte-carlo",
            node_xi=xi, node_visits=vis, arc_traversals=trav, trips_enumerated=int(self.trips),
            states=int(steps), bound=None, node_xi_se=xi_se, node_visits_se=vis_se,
            arc_traversals_se=trav_se,
        )


def node_xi_max_se(visited: np.ndarray, trips: int, s: int, t: int) -> float:
    """Largest standard error of the node ξ estimates after ``trips`` trips.

    ``visited[u]``: trips that visited u. ξ̂ = visited / N and se = √(ξ̂ (1 − ξ̂) / (N − 1)) (the
    unbiased variance of the indicator over N, as :class:`_Acc`); origin ``s`` and destination
    ``t`` are visited by definition (se 0) and left out.
    """
    if trips < 2:
        return math.inf
    p = np.asarray(visited, dtype=float) / trips
    var = np.maximum(p - p * p, 0.0) * trips / (trips - 1)
    se = np.sqrt(var / trips)
    se[[s, t]] = 0.0
    return float(se.max()) if len(se) else 0.0


def _too_long(rule: str, origin: str, destination: str, max_steps: int) -> BudgetExceeded:
    return BudgetExceeded(
        f"a sampled trip ({rule}, {origin}->{destination}) exceeded limits.max_steps={max_steps} steps"
    )


def _too_slow(rule: str, origin: str, destination: str) -> BudgetExceeded:
    return BudgetExceeded(
        f"monte-carlo loads ({rule}, {origin}->{destination}) ran past limits.loads_seconds; lower loads.samples"
    )




def monte_carlo_loads(
    net: RoadNetwork,
    origin: str,
    destination: str,
    rule: str,
    *,
    samples: int,
    seed: np.random.SeedSequence | int,
    share: float = 1.0,
    max_steps: int = 100_000,
    deadline: float | None = None,
    batch: int | None = None,
    se_target: float = 0.0,
    check_every: int = 1_000,
) -> ODLoads:
    """ξ by sampling ``samples`` trips from ``origin`` to ``destination``.

    Parameters
    ----------
    seed : SeedSequence or int
        The random stream; the same seed gives the same estimates.
    max_steps : int
        A trip longer than this raises :class:`BudgetExceeded` (memoryless rules can wander).
    se_target : float
        Precision target (0: none, always ``samples`` trips). After every ``check_every`` trips
        (simple rules; memoryless rules: after every lock-step batch) the largest standard
        error of node ξ, max_u √(ξ̂_u (1 − ξ̂_u) / (N − 1)), is compared with it and sampling
        stops once it is at most the target. The checks fall on fixed trip counts and the
        trips are those of the stream, so the same seed gives the same trips and the same
        numbers; a pair stopped at N trips has exactly the estimates of ``samples=N``.
        ``samples`` stays the cap.

    Returns
    -------
    ODLoads
        ``method == "monte-carlo"``, with ``*_se`` standard errors, ``trips_enumerated`` the
        number of sampled trips and ``states`` the number of sampled steps.
    """
    rng = np.random.default_rng(seed)
    s, t = net.index[origin], net.index[destination]
    n, m = net.n_nodes, net.n_arcs
    acc = _Acc(n, m)
    if rule in ("edge-simple", "node-simple"):
        from .trips import TOO_LONG, TripSampler

        def error(status):
            if status == TOO_LONG:
                return _too_long(rule, origin, destination, max_steps)
            if status == "slow":
                return _too_slow(rule, origin, destination)
            return RuntimeError(f"a sampled trip ({rule}, {origin}->{destination}) found no candidate")

        sampler = TripSampler(net, rule, t)
        taken = [samples]

        def precise(sums, trips: int) -> bool:
            if node_xi_max_se(np.asarray(sums[0], dtype=float), trips, s, t) <= se_target:
                taken[0] = trips
                return True
            return False

        sums, steps = sampler.sample(s, samples, rng, max_steps=max_steps, deadline=deadline, on_error=error,
                                     stop_every=check_every if se_target > 0 else 0,
                                     stop=precise if se_target > 0 else None)
        acc.add_sums(*sums, trips=taken[0])
        return acc.to_loads(origin, destination, s, t, share=share, rule=rule, steps=steps)
    if batch is None:
        batch = int(max(256, min(20_000, 4_000_000 // (n + m))))
    steps_total = 0
    chain = chain_model(net, s, t, rule)
    order = np.lexsort((chain.cols, chain.rows))
    c_rows, c_cols, c_p, c_arc = chain.rows[order], chain.cols[order], chain.probs[order], chain.arc[order]
    cum = np.cumsum(c_p)
    row_start = np.searchsorted(c_rows, np.arange(chain.n_states))
    row_end = np.searchsorted(c_rows, np.arange(chain.n_states), side="right")
    base = np.where(row_start > 0, cum[np.maximum(row_start - 1, 0)], 0.0)
    within = cum - base[c_rows]
    last = row_end - 1
    has_rows = row_end > row_start
    within[last[has_rows]] = 1.0
    keyed = c_rows + within  # strictly increasing within a row, row r spans (r, r+1]
    done_trips = 0
    while done_trips < samples:
        b = min(batch, samples - done_trips)
        visits = np.zeros((b, n), dtype=np.int32)
        arcs = np.zeros((b, m), dtype=np.int32)
        visits[:, s] = 1
        node = np.full(b, s, dtype=np.int64)
        alive = np.arange(b)
        state = np.full(b, chain.start, dtype=np.int64)
        steps = 0
        while len(alive):
            steps += 1
            if steps > max_steps:
                raise _too_long(rule, origin, destination, max_steps)
            if deadline is not None and time.monotonic() > deadline:
                raise _too_slow(rule, origin, destination)
            u = rng.random(len(alive))
            st = state[alive]
            j = np.searchsorted(keyed, st + u, side="right")
            chosen_arc = c_arc[j]
            state[alive] = c_cols[j]
            x = net.head[chosen_arc]
            visits[alive, x] += 1
            arcs[alive, chosen_arc] += 1
            node[alive] = x
            steps_total += len(alive)
            alive = alive[x != t]
        acc.add(visits, arcs)
        done_trips += b
        if se_target > 0 and done_trips < samples and node_xi_max_se(acc.vis_ind, acc.trips, s, t) <= se_target:
            break
    return acc.to_loads(origin, destination, s, t, share=share, rule=rule, steps=steps_total)


def per_trip_reference_loads(net: RoadNetwork, origin: str, destination: str, *, samples: int,
                             seed: np.random.SeedSequence | int, share: float = 1.0, max_steps: int = 100_000,
                             deadline: float | None = None) -> ODLoads:
    """Edge-simple trips sampled one at a time in Python: the choice rule evaluated with
    :class:`~robotraffic.shortest_ways.SswCache` and :func:`~robotraffic.shortest_ways.draw`.

    The sampler used before the compiled one (about 10 ms a trip on a 20 × 20 grid), kept as
    the benchmark's baseline and as an independent code path for the tests: it draws the same
    uniforms in the same order as :class:`~robotraffic.loads.trips.TripSampler`.
    """
    rng = np.random.default_rng(seed)
    cache = SswCache(net)
    s, t = net.index[origin], net.index[destination]
    n, m = net.n_nodes, net.n_arcs
    acc = _Acc(n, m)
    steps_total = 0
    batch = 200
    done = 0
    while done < samples:
        b = min(batch, samples - done)
        visits = np.zeros((b, n), dtype=np.int32)
        arcs = np.zeros((b, m), dtype=np.int32)
        for i in range(b):
            u, used = s, 0
            visits[i, s] = 1
            steps = 0
            while u != t:
                steps += 1
                if steps > max_steps:
                    raise _too_long("edge-simple", origin, destination, max_steps)
                a = draw(candidates(cache, u, t, used), rng)
                used |= 1 << int(net.arc_section[a])
                u = int(net.head[a])
                visits[i, u] += 1
                arcs[i, a] += 1
            steps_total += steps
        if deadline is not None and time.monotonic() > deadline:
            raise _too_slow("edge-simple", origin, destination)
        acc.add(visits, arcs)
        done += b
    return acc.to_loads(origin, destination, s, t, share=share, rule="edge-simple", steps=steps_total)
