"""Exact loads of the simple rules by enumerating merged partial trips.

Partial trips that reach the same state — same node and same used set (edge-simple:
road sections; node-simple: visited nodes) — have the same future, so their probabilities
are summed and the state is expanded once. Every step adds one bit to the mask, so the
states form layers by trip length and the whole computation is a forward sweep over
layers, each layer one batch of numpy operations.

At a state (u, U) the choice rule of the paper (§2) gives each admissible arc e = (u, x)
the weight 1/d with d = l(e) + ssw(x, t) on the network without U ∪ {e}, and

    p(u, x) = (1/d(u, x)) / Σ_j (1/d(u, j)),   x with ssw = ∞ getting p = 0

(:func:`robotraffic.shortest_ways.choice_probabilities`, for every state of a layer at once).

Pruning: states whose probability is below ``eps`` are dropped; the dropped mass is
``bound``, and since every ξ is a probability that a dropped partial trip could raise by
at most its own mass, ξ_eps ≤ ξ ≤ ξ_eps + bound holds for every node and section.
"""

from __future__ import annotations

import time

import numpy as np

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..shortest_ways import choice_probabilities
from .budget import PROJECTION_MARGIN, StatesProjected, projected_states
from .kernel import batch_ssw, expand, merge_children, rule_arrays, set_bit
from .result import ODLoads

__all__ = ["exact_simple_loads"]


def exact_simple_loads(
    net: RoadNetwork,
    origin: str,
    destination: str,
    rule: str = "edge-simple",
    *,
    eps: float = 0.0,
    max_states: int = 3_000_000,
    deadline: float | None = None,
    share: float = 1.0,
    project_over: int | None = None,
) -> ODLoads:
    """ξ of one origin-destination pair under ``edge-simple`` or ``node-simple``, exactly.

    Parameters
    ----------
    net : RoadNetwork
    origin, destination : str
        Node ids.
    rule : {"edge-simple", "node-simple"}
    eps : float
        Drop merged partial trips whose probability is below ``eps`` (0: exact).
    max_states : int
        Work budget: raise :class:`BudgetExceeded` once more states than this were expanded.
    deadline : float, optional
        ``time.monotonic()`` value after which to raise :class:`BudgetExceeded`.
    project_over : int, optional
        Give up early (:class:`~robotraffic.loads.budget.StatesProjected`) once the projected
        state count (:func:`~robotraffic.loads.budget.projected_states`) exceeds
        ``PROJECTION_MARGIN × project_over`` (``method: auto``'s limit).

    Returns
    -------
    ODLoads
        With ``trips_enumerated`` (distinct complete trips), ``states`` and ``bound``.
    """
    s, t = net.index[origin], net.index[destination]
    ra = rule_arrays(net, rule, t)
    n, m, w_words = net.n_nodes, net.n_arcs, ra.words
    visits = np.zeros(n)
    first = np.zeros(n)
    trav = np.zeros(m)
    masks = np.zeros((1, w_words), dtype=np.uint64)
    if rule == "node-simple":
        masks = set_bit(masks, np.array([s]))
    nodes = np.array([s], dtype=np.int64)
    mass = np.array([1.0])
    count = np.array([1.0])
    visits[s] += 1.0
    first[s] = 1.0
    states = 0
    trips = 0.0
    bound = 0.0
    layers: list[int] = []
    while len(nodes):
        states += len(nodes)
        layers.append(len(nodes))
        if states > max_states:
            exc = BudgetExceeded(
                f"exact loads ({rule}, {origin}->{destination}) are out of reach: more than "
                f"limits.max_states={max_states} partial-trip states (node, used set) to expand; "
                "set loads.eps > 0 to prune, or loads.method: monte-carlo"
            )
            exc.states, exc.projected, exc.layers = states, projected_states(layers), layers
            raise exc
        if project_over is not None:
            projected = projected_states(layers)
            if projected > PROJECTION_MARGIN * project_over:
                raise StatesProjected(
                    f"exact loads ({rule}, {origin}->{destination}): after {states} states the enumeration is "
                    f"projected to need about {projected:,.0f} > {PROJECTION_MARGIN:g} x {project_over}",
                    states=states, projected=projected,
                )
        if deadline is not None and time.monotonic() > deadline:
            raise BudgetExceeded(
                f"exact loads ({rule}, {origin}->{destination}) ran past limits.loads_seconds; "
                "set loads.eps > 0 to prune, or loads.method: monte-carlo"
            )
        # candidate arcs of every state
        par, arc = expand(ra, nodes, masks)
        if len(par) == 0:  # cannot happen with finite ssw, but never loop forever
            break
        x = ra.head[arc]
        cmask = set_bit(masks[par], ra.arc_bit[arc])
        # merge identical children before computing their shortest ways
        nk, first_idx, inv = merge_children(cmask, x)
        h_u = batch_ssw(ra, cmask[first_idx], x[first_idx])
        d = ra.weight[arc] + h_u[inv]
        ok = np.isfinite(d)
        p = choice_probabilities(d, par, len(nodes))
        cmass = mass[par] * p
        trav += np.bincount(arc, cmass, minlength=m)
        visits += np.bincount(x, cmass, minlength=n)
        if rule == "edge-simple":
            seen = (masks[par] & ra.incidence[x]).any(axis=1) | (x == s)
            newly = ~seen
        else:
            newly = np.ones(len(x), dtype=bool)
        first += np.bincount(x[newly], cmass[newly], minlength=n)
        done = ok & (x == t)
        trips += float(count[par[done]].sum())
        # next layer: merged non-target children with a way on
        go = ok & (x != t)
        nmass = np.bincount(inv[go], cmass[go], minlength=nk)
        ncount = np.bincount(inv[go], count[par[go]], minlength=nk)
        alive = np.zeros(nk, dtype=bool)
        alive[inv[go]] = True
        if eps > 0:
            pruned = alive & (nmass < eps)
            bound += float(nmass[pruned].sum())
            alive &= ~pruned
        keep = np.flatnonzero(alive)
        src = first_idx[keep]
        masks = cmask[src]
        nodes = x[src]
        mass = nmass[keep]
        count = ncount[keep]
    node_xi = first.copy()
    node_xi[s] = 1.0
    node_xi[t] = 1.0
    visits[t] = 1.0
    return ODLoads(
        origin=origin, destination=destination, share=share, rule=rule, method="exact",
        node_xi=node_xi, node_visits=visits, arc_traversals=trav,
        trips_enumerated=int(round(trips)), states=states, bound=bound,
    )
