"""Exact loads of the memoryless rules as absorbing Markov chains (scipy.sparse).

``unrestricted``: nothing is excluded, so the choice at node u does not depend on the past:
a chain on nodes. ``no-backtrack``: only the section just used is excluded (U = {last
section}): a chain on arcs (the arc a robot arrived by), plus one start state at the origin.
In both, arc e = (u, x) gets d = l(e) + ssw(x, t) on the network without U ∪ {e} and
p ∝ 1/d (§2). The destination absorbs.

With Q the transitions between states and N = (I - Q)⁻¹ the fundamental matrix,

* expected visits of state j from the start s: ``N[s, j]`` (one sparse solve, Nᵀ e_s);
* expected traversals of arc e: the visits of the state that leaves by e (node chain:
  ``N[s, u] · p(u, x)``) or the visits of the arc state itself (arc chain);
* visit probability of node v, whose states form the set B: the first-entry
  probabilities f satisfy ``N[s, B] = fᵀ N[B, B]``, and ξ_v = Σ f. For the node chain
  B = {v} and this is the classical ξ_v = N[s, v] / N[v, v].

The blocks N[B, B] are diagonal blocks of an inverse. Ordered by the breadth-first level of
their node, the states make I - Q block tridiagonal, and a forward-backward recursion (the
"recursive Green's function" method) gives every diagonal block in Σ b³ operations for level
sizes b: about a second for a 100 × 100 grid. Where levels are too wide, columns of N are
solved with the LU factors instead (see :func:`diagonal_blocks`).
"""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING

import numpy as np

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..shortest_ways import SswCache, choice_probabilities
from .result import ODLoads

if TYPE_CHECKING:
    import scipy.sparse as sp

# scipy.sparse and its linalg (≈ 0.25 s to import) load with the first chain too large for the
# dense solve of dense_chain.py

__all__ = ["markov_loads", "ChainModel", "chain_model"]


class ChainModel:
    """An absorbing chain of one memoryless rule towards one destination.

    Attributes
    ----------
    n_states : int
    state_node : ndarray (n_states,)
        Node a state stands at (node chain: itself; arc chain: the arc's head; start: origin).
    rows, cols, probs : ndarrays
        Transitions state -> state with their probabilities; ``arc`` the arc each one takes.
    start : int
        Start state.
    """

    def __init__(self, n_states, state_node, rows, cols, probs, arc, start, absorbing):
        self.n_states = n_states
        self.state_node = state_node
        self.rows, self.cols, self.probs, self.arc = rows, cols, probs, arc
        self.start = start
        self.absorbing = absorbing


def _choices(cache: SswCache, net: RoadNetwork, target: int, u: int, exclude: int | None,
             arcs_out: list[int], d_out: list[float]) -> int:
    """Append the arcs out of u (not of section ``exclude``) with a way on, and their
    distances d = l(e) + ssw(x, t) without {e, exclude}; return how many."""
    k = 0
    base = 0 if exclude is None else 1 << exclude
    for a in net.out_arcs[u]:
        sec = int(net.arc_section[a])
        if sec == exclude:
            continue
        d = float(net.weight[a]) + cache.ssw(int(net.head[a]), target, base | (1 << sec))
        if math.isfinite(d):
            arcs_out.append(int(a))
            d_out.append(d)
            k += 1
    return k


def chain_model(net: RoadNetwork, origin: int, target: int, rule: str, cache: SswCache | None = None) -> ChainModel:
    """Transition structure of ``unrestricted`` (states = nodes) or ``no-backtrack`` (states = arcs + start).

    Each transition's probability is the choice rule
    (:func:`~robotraffic.shortest_ways.choice_probabilities`) over the candidates of its state,
    with ssw from :class:`~robotraffic.shortest_ways.SswCache`.
    """
    cache = cache or SswCache(net)
    rows: list[int] = []
    cols: list[int] = []
    dists: list[float] = []
    arcs_taken: list[int] = []
    n, m = net.n_nodes, net.n_arcs
    if rule == "unrestricted":
        for u in range(n):
            if u == target:
                continue
            k = _choices(cache, net, target, u, None, arcs_taken, dists)
            for a in arcs_taken[len(arcs_taken) - k:]:
                rows.append(u); cols.append(int(net.head[a]))
        state_node = np.arange(n)
        start = origin
        absorbing = np.zeros(n, dtype=bool)
        absorbing[target] = True
        n_states = n
    elif rule == "no-backtrack":
        start = m
        n_states = m + 1
        state_node = np.append(net.head, origin)
        absorbing = np.append(net.head == target, False)
        # reachable arc states only: breadth-first from the start
        seen = np.zeros(n_states, dtype=bool)
        seen[start] = True
        frontier = [start]
        while frontier:
            nxt_frontier = []
            for st in frontier:
                if st == start:
                    u, excl = origin, None
                else:
                    u, excl = int(net.head[st]), int(net.arc_section[st])
                    if u == target:
                        continue
                k = _choices(cache, net, target, u, excl, arcs_taken, dists)
                for a in arcs_taken[len(arcs_taken) - k:]:
                    rows.append(st); cols.append(a)
                    if not seen[a]:
                        seen[a] = True
                        nxt_frontier.append(a)
            frontier = nxt_frontier
    else:  # pragma: no cover
        raise ValueError(rule)
    rows_a = np.array(rows, dtype=np.int64)
    # rows are grouped by state (each state's candidates appended together), so a running
    # decision number is the group of the choice rule
    decision = np.cumsum(np.r_[True, rows_a[1:] != rows_a[:-1]]) - 1 if len(rows_a) else rows_a
    probs = choice_probabilities(np.array(dists), decision, int(decision[-1]) + 1 if len(rows_a) else 0)
    return ChainModel(
        n_states, np.asarray(state_node, dtype=np.int64), rows_a,
        np.array(cols, dtype=np.int64), probs, np.array(arcs_taken, dtype=np.int64), start, absorbing,
    )


def markov_loads(
    net: RoadNetwork,
    origin: str,
    destination: str,
    rule: str,
    *,
    share: float = 1.0,
    block: int = 256,
    deadline: float | None = None,
    blocks_method: str | None = None,
) -> ODLoads:
    """ξ, expected visits and expected traversals of a memoryless rule, exactly.

    Parameters
    ----------
    rule : {"unrestricted", "no-backtrack"}
    block : int
        Columns of N solved at once when computing visit probabilities by column solves.
    blocks_method : {None, "levels", "columns"}
        Force one of the two methods of :func:`diagonal_blocks` (default: the cheaper).

    Returns
    -------
    ODLoads
        ``states`` is the number of chain states; ``bound`` is 0 (nothing is pruned).
    """
    s, t = net.index[origin], net.index[destination]
    chain = chain_model(net, s, t, rule)
    k = chain.n_states
    from .dense_chain import DENSE_MAX_STATES, fundamental_matrix, reachable_states

    dense = None  # small chains: one dense inverse N, no scipy import (dense_chain.py)
    if blocks_method is None and k <= DENSE_MAX_STATES:
        dense = fundamental_matrix(k, chain.rows, chain.cols, chain.probs)
        y = np.where(reachable_states(k, chain.rows, chain.cols, chain.start), dense[chain.start], 0.0)
    else:
        import scipy.sparse as sp
        import scipy.sparse.linalg as spla

        q = sp.csr_matrix((chain.probs, (chain.rows, chain.cols)), shape=(k, k))
        a_mat = (sp.identity(k, format="csc") - q.tocsc()).tocsc()
        lu = spla.splu(a_mat, permc_spec="MMD_ATA")
        e = np.zeros(k)
        e[chain.start] = 1.0
        y = lu.solve(e, trans="T")  # y[j] = N[start, j], expected visits of state j
    y[np.abs(y) < 1e-300] = 0.0
    n, m = net.n_nodes, net.n_arcs
    trav = np.bincount(chain.arc, y[chain.rows] * chain.probs, minlength=m)
    visits = np.zeros(n)
    np.add.at(visits, chain.state_node, y)
    # visit probabilities: states grouped by node, N[B, B] per group
    groups: dict[int, list[int]] = {}
    for st in np.flatnonzero(y > 0):
        v = int(chain.state_node[st])
        if v in (s, t) or st == chain.start:
            continue
        groups.setdefault(v, []).append(int(st))
    if dense is not None:
        blocks = {v: dense[np.ix_(g, g)] for v, g in groups.items()}
    else:
        blocks = diagonal_blocks(
            net, chain, a_mat, lu, groups, s, block=block, deadline=deadline,
            what=f"{rule}, {origin}->{destination}", force=blocks_method,
        )
    xi = np.zeros(n)
    for v, g in groups.items():
        f = np.linalg.solve(blocks[v].T, y[g])  # N[s, B] = f^T N[B, B]
        xi[v] = float(f.sum())
    xi[s] = 1.0
    xi[t] = 1.0
    visits[t] = 1.0
    np.clip(xi, 0.0, 1.0, out=xi)
    return ODLoads(
        origin=origin, destination=destination, share=share, rule=rule, method="exact",
        node_xi=xi, node_visits=visits, arc_traversals=trav, trips_enumerated=None,
        states=int(k), bound=0.0,
        note="absorbing Markov chain (dense inverse)" if dense is not None else "absorbing Markov chain (sparse LU)",
    )


def _levels(net: RoadNetwork, origin: int) -> np.ndarray:
    """Breadth-first level of every node from ``origin`` over sections in either direction (-1: unreachable)."""
    level = np.full(net.n_nodes, -1, dtype=np.int64)
    level[origin] = 0
    adj: list[list[int]] = [[] for _ in range(net.n_nodes)]
    for sec in net.sections:
        adj[sec.u].append(sec.v)
        adj[sec.v].append(sec.u)
    frontier = [origin]
    while frontier:
        nxt = []
        for u in frontier:
            for x in adj[u]:
                if level[x] < 0:
                    level[x] = level[u] + 1
                    nxt.append(x)
        frontier = nxt
    return level


def diagonal_blocks(
    net: RoadNetwork,
    chain: ChainModel,
    a_mat: sp.csc_matrix,
    lu,
    groups: dict[int, list[int]],
    origin: int,
    *,
    block: int = 256,
    deadline: float | None = None,
    what: str = "",
    force: str | None = None,
) -> dict[int, np.ndarray]:
    """N[B, B] for each group B of states (the states standing at one node).

    Two exact methods, the cheaper one chosen by an operation count:

    * **block-tridiagonal recursion** (recursive Green's functions): ordering the states by
      the breadth-first level of their node makes I - Q block tridiagonal, because a move
      changes the level by at most one, and every group lies inside one level. With
      g_1 = A_11⁻¹, g_i = (A_ii - A_{i,i-1} g_{i-1} A_{i-1,i})⁻¹ forwards and
      G_LL = g_L, G_ii = g_i + g_i A_{i,i+1} G_{i+1,i+1} A_{i+1,i} g_i backwards, the
      diagonal blocks G_ii of N = A⁻¹ cost Σ b_i³ for level sizes b_i.
    * **column solves** with the LU factors, one per state in a group, for networks whose
      levels are too wide (a star, a dense hall).
    """
    k = chain.n_states
    level = _levels(net, origin)[chain.state_node]
    need = sorted(st for g in groups.values() for st in g)
    sizes = np.bincount(level[level >= 0]) if (level >= 0).any() else np.zeros(0, dtype=np.int64)
    rgf_cost = float((sizes.astype(float) ** 3).sum()) * 4
    col_cost = float(len(need)) * 2.0 * (lu.L.nnz + lu.U.nnz)
    out: dict[int, np.ndarray] = {}
    use_levels = rgf_cost < col_cost and sizes.max(initial=0) <= 4000
    if force is not None:
        use_levels = force == "levels"
    if need and use_levels:
        keep = np.flatnonzero(level >= 0)
        order = keep[np.lexsort((keep, level[keep]))]
        lv = level[order]
        bounds = np.searchsorted(lv, np.arange(lv.max() + 2))
        ap = a_mat.tocsr()[order][:, order].tocsr()
        pos = np.empty(k, dtype=np.int64)
        pos[order] = np.arange(len(order))
        n_lv = len(bounds) - 1

        def blk(i, j):  # sparse block of the level ordering
            return ap[bounds[i]:bounds[i + 1], bounds[j]:bounds[j + 1]]

        g: list[np.ndarray] = []
        for i in range(n_lv):
            if deadline is not None and time.monotonic() > deadline:
                raise BudgetExceeded(f"exact loads ({what}) ran past limits.loads_seconds; use loads.method: monte-carlo")
            a_ii = blk(i, i).toarray()
            if i > 0:
                a_ii -= blk(i, i - 1) @ (blk(i - 1, i).T @ g[i - 1].T).T
            g.append(np.linalg.inv(a_ii))
        by_level: dict[int, list[int]] = {}
        for v, grp in groups.items():
            by_level.setdefault(int(level[grp[0]]), []).append(v)
        big_g = g[n_lv - 1]
        for i in range(n_lv - 1, -1, -1):
            if i < n_lv - 1:
                gi = g[i]
                left = (blk(i, i + 1).T @ gi.T).T  # g_i A_{i,i+1}
                right = blk(i + 1, i) @ gi  # A_{i+1,i} g_i
                big_g = gi + left @ (big_g @ right)
            for v in by_level.get(i, ()):
                loc = pos[np.array(groups[v])] - bounds[i]
                out[v] = big_g[np.ix_(loc, loc)]
            g[i] = None  # type: ignore[call-overload]  # free as we go
        return out
    group_rows = {v: np.array(grp) for v, grp in groups.items()}
    entries: dict[int, np.ndarray] = {}
    for b0 in range(0, len(need), block):
        if deadline is not None and time.monotonic() > deadline:
            raise BudgetExceeded(f"exact loads ({what}) ran past limits.loads_seconds; use loads.method: monte-carlo")
        cols = need[b0 : b0 + block]
        rhs = np.zeros((k, len(cols)))
        rhs[cols, np.arange(len(cols))] = 1.0
        sol = lu.solve(rhs)  # columns of N
        for j, st in enumerate(cols):
            entries[st] = sol[group_rows[int(chain.state_node[st])], j]
    for v, grp in groups.items():
        out[v] = np.column_stack([entries[st] for st in grp])  # column j = N[B, grp[j]]
    return out
