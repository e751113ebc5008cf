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

import time
import weakref
from typing import TYPE_CHECKING

import numpy as np

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..shortest_ways import SswCache, choice_probabilities, target_tree, tight_arcs, tree_masks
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


class _TargetTable:
    """The candidates of every arc state towards one target, with the distances that the target
    tree alone decides (independent of the origin; built once per network and target).

    For the state "arrived at u = head(st) by section σ = sec(st)" the candidates are the arcs
    a = (u, x) out of u (in ``net.out_arcs`` order) with sec(a) ≠ σ, and each has
    d = l(a) + ssw(x, t) on the network without R = {σ, sec(a)}. :meth:`SswCache.ssw` answers
    ssw(x, t, R) in five steps, of which the first three need nothing but the target tree:

    1. x = t: 0;
    2. x's tree way avoids R: h0[x];
    3. the first tight arc (x, y) (in arc order) whose section is not in R and behind which
       y's tree way avoids R: l(x, y) + h0[y];
    4. a remembered way; 5. an A* search.

    Steps 1-3 are evaluated here for all candidates at once, on bit masks of the tree ways
    (:func:`~robotraffic.shortest_ways.tree_masks`, the same construction as the cache's), as
    the same IEEE additions. ``fast`` holds d of the arc states' candidates (CSR by state:
    ``ptr``, ``arc``), ``fast1[a]`` d of arc a with R = {sec(a)} alone (the start state's and the
    node chain's candidates); NaN where the query needs steps 4-5, which :func:`chain_model`
    asks of a cache in the chain's order, so the cache sees the same sequence of those queries
    as a one-at-a-time construction.
    """

    def __init__(self, net: RoadNetwork, target: int):
        m = net.n_arcs
        self.out_ptr, self.out_cat = _out_table(net)
        # arc states; the absorbing ones (head = target) have no candidates
        u = np.where(net.head == target, -1, net.head)
        deg = np.where(u >= 0, np.diff(self.out_ptr)[np.maximum(u, 0)], 0)
        st = np.repeat(np.arange(m), deg)
        a = self.out_cat[_ranges(self.out_ptr[np.maximum(u, 0)], deg)]
        ok = net.arc_section[a] != net.arc_section[st]
        st, a = st[ok], a[ok]
        self.ptr = np.zeros(m + 1, dtype=np.int64)
        self.ptr[1:] = np.cumsum(np.bincount(st, minlength=m))
        self.arc = a
        tree = _TreeTest(net, target)
        self.fast = tree.distances(a, net.arc_section[st])
        every = np.arange(m, dtype=np.int64)
        self.fast1 = tree.distances(every, net.arc_section)


class _TreeTest:
    """Steps 1-3 of :meth:`SswCache.ssw` for many queries (see :class:`_TargetTable`)."""

    def __init__(self, net: RoadNetwork, target: int):
        tree = target_tree(net, target)
        self.net, self.target, self.h0 = net, target, tree.h0
        words = max(1, (net.n_sections + 63) // 64)
        self.masks = tree_masks(net, tree, net.arc_section, words)
        tight = tight_arcs(net, tree)
        self.t_ptr = np.zeros(net.n_nodes + 1, dtype=np.int64)
        self.t_ptr[1:] = np.cumsum([len(x) for x in tight])
        t_arc = np.array([a for x in tight for a in x], dtype=np.int64)
        self.t_head, self.t_sec, self.t_w = net.head[t_arc], net.arc_section[t_arc], net.weight[t_arc]

    def _on_tree(self, nodes: np.ndarray, secs: np.ndarray) -> np.ndarray:
        """Whether section secs[i] lies on the tree way of nodes[i]."""
        w = self.masks[nodes, secs >> 6]
        return ((w >> (secs & 63).astype(np.uint64)) & np.uint64(1)).astype(bool)

    def distances(self, arcs: np.ndarray, excl: np.ndarray) -> np.ndarray:
        """d = l(a) + ssw(head a, t) without {excl, sec a} where steps 1-3 decide it, else NaN
        (``excl`` may equal sec(a): one removed section)."""
        net = self.net
        x = net.head[arcs]
        s1, s2 = excl, net.arc_section[arcs]
        val = np.full(len(arcs), np.nan)
        val[x == self.target] = 0.0
        todo = x != self.target
        on = self._on_tree(x, s1) | self._on_tree(x, s2)
        first = todo & ~on
        val[first] = self.h0[x[first]]
        rest = np.flatnonzero(todo & on)
        if len(rest):
            xr = x[rest]
            cnt = self.t_ptr[xr + 1] - self.t_ptr[xr]
            j = _ranges(self.t_ptr[xr], cnt)
            owner = np.repeat(np.arange(len(rest)), cnt)
            y, sec = self.t_head[j], self.t_sec[j]
            r1, r2 = s1[rest][owner], s2[rest][owner]
            ok = (sec != r1) & (sec != r2) & ~self._on_tree(y, r1) & ~self._on_tree(y, r2)
            hit = np.flatnonzero(ok)
            who, at = np.unique(owner[hit], return_index=True)  # first tight arc in arc order
            jj = j[hit[at]]
            val[rest[who]] = self.t_w[jj] + self.h0[self.t_head[jj]]
        return net.weight[arcs] + val


_TABLES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
_BASE_CACHES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _ranges(starts: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """Concatenation of arange(starts[i], starts[i] + counts[i]) over i."""
    counts = np.asarray(counts, dtype=np.int64)
    total = int(counts.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64)
    off = np.cumsum(counts) - counts
    return np.repeat(np.asarray(starts, dtype=np.int64) - off, counts) + np.arange(total)


def _out_table(net: RoadNetwork) -> tuple[np.ndarray, np.ndarray]:
    """``net.out_arcs`` as (pointer, concatenated arcs)."""
    deg = np.array([len(x) for x in net.out_arcs], dtype=np.int64)
    ptr = np.zeros(net.n_nodes + 1, dtype=np.int64)
    ptr[1:] = np.cumsum(deg)
    cat = np.concatenate(net.out_arcs).astype(np.int64) if net.n_arcs else np.zeros(0, dtype=np.int64)
    return ptr, cat


KEEP_BYTES = 64 * 2**20
"""Memory the per-network caches of this module may keep (estimated): the per-target candidate
tables (half of it), and one shared :class:`SswCache` with its target trees and search results
(the other half). Beyond it the oldest are dropped; they are rebuilt when asked again."""

MAX_FOUND = 50_000
"""Search results kept per network (each key holds a mask of n_sections bits)."""


def _table(net: RoadNetwork, target: int) -> _TargetTable:
    per = _TABLES.setdefault(net, {})
    tab = per.get(target)
    if tab is None:
        keep = max(1, KEEP_BYTES // 2 // (64 * max(net.n_arcs, 1)))  # ≈ 3 candidates per arc state
        while len(per) >= keep:
            per.pop(next(iter(per)))  # the oldest
        tab = per[target] = _TargetTable(net, target)
    return tab


def _ssw_cache_bytes(net: RoadNetwork, targets: int) -> float:
    """Estimated size of an :class:`SswCache` holding ``targets`` targets: Python tuples and int
    masks (a section bit: n_sections / 16 bytes on average) per arc, and per node and target."""
    per = net.n_sections / 16 + 120
    return net.n_arcs * per + targets * 3 * net.n_nodes * per


def _fresh_cache(net: RoadNetwork, target: int) -> SswCache:
    """An :class:`SswCache` answering as a new one would (no remembered ways).

    Where a cache is small (:func:`_ssw_cache_bytes`), it is a fork of one per-network cache
    (which never answers a query itself), sharing its network tables, target trees and search
    results; that cache is replaced by a new one when its trees would pass half of
    :data:`KEEP_BYTES`, its search results forgotten past :data:`MAX_FOUND`. A large network's
    (100 × 100 grid: ≈ 100 MB) is a new cache, dropped after the chain is built."""
    if _ssw_cache_bytes(net, 1) > KEEP_BYTES / 8:
        return SswCache(net)
    held = _BASE_CACHES.get(net)
    if held is None or (target not in held[1] and _ssw_cache_bytes(net, len(held[1]) + 1) > KEEP_BYTES / 2):
        base = SswCache(net)
        base.found = {}
        held = _BASE_CACHES[net] = (base, set())
    base, targets = held
    if len(base.found) > MAX_FOUND:
        base.found.clear()
    base.target(target)  # built once, shared by the forks
    targets.add(target)
    return base.fork(base.found)  # searches shared too (a pure function of the query)


def _resolve(d: np.ndarray, arcs: np.ndarray, removed_other: np.ndarray | None, cache: SswCache,
             net: RoadNetwork, target: int) -> None:
    """Fill the NaN entries of ``d`` (in order) by the cache: d = l(a) + ssw(head a, t, R)."""
    for i in np.flatnonzero(np.isnan(d)):
        a = int(arcs[i])
        bit = 1 << int(net.arc_section[a])
        base = 0 if removed_other is None else 1 << int(removed_other[i])
        d[i] = float(net.weight[a]) + cache.ssw(int(net.head[a]), target, base | bit)


def chain_model(net: RoadNetwork, origin: int, target: int, rule: str, cache: SswCache | None = None) -> ChainModel:
    """Transition structure of ``unrestricted`` (states = nodes) or ``no-backtrack`` (states = arcs + start).

    Each transition's probability is the choice rule
    (:func:`~robotraffic.shortest_ways.choice_probabilities`) over the candidates of its state,
    with ssw as :class:`~robotraffic.shortest_ways.SswCache` answers it (a fresh one unless
    ``cache`` is given). The distances the target tree decides come from a per-target table
    (:class:`_TargetTable`); the others are asked of the cache one by one in the order of a
    breadth-first construction (states level by level, each state's candidates in
    ``net.out_arcs`` order), so the chain is the same float for float as asking every
    candidate in that order.
    """
    cache = cache or _fresh_cache(net, target)
    n, m = net.n_nodes, net.n_arcs
    tab = _table(net, target)
    if rule == "unrestricted":
        ptr, cat = tab.out_ptr, tab.out_cat
        deg = np.diff(ptr)
        deg[target] = 0
        rows_all = np.repeat(np.arange(n), deg)
        arcs = cat[_ranges(ptr[:-1], deg)]
        d = tab.fast1[arcs]  # a copy (fancy indexing)
        _resolve(d, arcs, None, cache, net, target)
        keep = np.isfinite(d)
        rows_a, arcs_taken, dists = rows_all[keep], arcs[keep], d[keep]
        cols_a = net.head[arcs_taken]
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
        # reachable arc states only: breadth-first from the start, level by level
        seen = np.zeros(n_states, dtype=bool)
        seen[start] = True
        a0 = tab.out_cat[tab.out_ptr[origin]:tab.out_ptr[origin + 1]]
        d0 = tab.fast1[a0]
        _resolve(d0, a0, None, cache, net, target)
        keep = np.isfinite(d0)
        r_parts, c_parts, d_parts = [np.full(int(keep.sum()), start, dtype=np.int64)], [a0[keep]], [d0[keep]]
        frontier = a0[keep]
        seen[frontier] = True  # out arcs of one node are distinct
        while len(frontier):
            cnt = tab.ptr[frontier + 1] - tab.ptr[frontier]
            idx = _ranges(tab.ptr[frontier], cnt)
            st = np.repeat(frontier, cnt)
            arcs = tab.arc[idx]
            d = tab.fast[idx]  # a copy (fancy indexing)
            _resolve(d, arcs, net.arc_section[st], cache, net, target)
            keep = np.isfinite(d)
            st, arcs, d = st[keep], arcs[keep], d[keep]
            r_parts.append(st); c_parts.append(arcs); d_parts.append(d)
            fresh = ~seen[arcs]
            new, first = np.unique(arcs[fresh], return_index=True)
            frontier = new[np.argsort(first, kind="stable")]
            seen[frontier] = True
        rows_a = np.concatenate(r_parts)
        cols_a = arcs_taken = np.concatenate(c_parts)
        dists = np.concatenate(d_parts)
    else:  # pragma: no cover
        raise ValueError(rule)
    # rows are grouped by state (each state's candidates together), so a running decision
    # number is the group of the choice rule
    decision = np.cumsum(np.r_[True, rows_a[1:] != rows_a[:-1]]) - 1 if len(rows_a) else rows_a
    probs = choice_probabilities(dists, decision, int(decision[-1]) + 1 if len(rows_a) else 0)
    return ChainModel(
        n_states, np.asarray(state_node, dtype=np.int64), rows_a.astype(np.int64),
        np.asarray(cols_a, dtype=np.int64), probs, np.asarray(arcs_taken, dtype=np.int64), start, absorbing,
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
    groups = _node_groups(chain, y, s, t)
    if dense is not None:
        stacks = _gather(dense, list(groups), groups, lambda grp: grp)  # dense[ix_(B, B)] stacked by size
    else:
        stacks = diagonal_blocks(
            net, chain, a_mat, lu, groups, s, block=block, deadline=deadline,
            what=f"{rule}, {origin}->{destination}", force=blocks_method,
        )
    xi = np.zeros(n)
    by_size: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {}
    for vs, nbb in stacks:
        by_size.setdefault(nbb.shape[1], []).append((vs, nbb))
    for parts in by_size.values():
        vs = np.concatenate([p[0] for p in parts])
        nbb = np.concatenate([p[1] for p in parts]) if len(parts) > 1 else parts[0][1]
        g = np.array([groups[v] for v in vs.tolist()])
        xi[vs] = _solve_sums(nbb, y[g])  # N[s, B] = f^T N[B, B], ξ_v = Σ f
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


_LEVELS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _levels(net: RoadNetwork, origin: int) -> np.ndarray:
    """Breadth-first level of every node from ``origin`` over sections in either direction
    (-1: unreachable); computed once per network and origin (read-only)."""
    per = _LEVELS.setdefault(net, {})
    level = per.get(origin)
    if level is not None:
        return level
    level = np.full(net.n_nodes, -1, dtype=np.int64)
    level[origin] = 0
    lv = level.tolist()
    adj: list[list[int]] = [[] for _ in range(net.n_nodes)]
    for sec in net.sections:
        adj[sec.u].append(sec.v)
        adj[sec.v].append(sec.u)
    frontier = [origin]
    while frontier:
        nxt = []
        for u in frontier:
            for x in adj[u]:
                if lv[x] < 0:
                    lv[x] = lv[u] + 1
                    nxt.append(x)
        frontier = nxt
    level = np.array(lv, dtype=np.int64)
    level.setflags(write=False)
    per[origin] = level
    return level


def _node_groups(chain: ChainModel, y: np.ndarray, s: int, t: int) -> dict[int, list[int]]:
    """The visited states (y > 0) of each node other than the origin and destination, ascending,
    nodes in the order of their first state."""
    st = np.flatnonzero(y > 0)
    st = st[st != chain.start]
    v = chain.state_node[st]
    keep = (v != s) & (v != t)
    st, v = st[keep], v[keep]
    order = np.argsort(v, kind="stable")
    st_sorted, v_sorted = st[order].tolist(), v[order]
    if not st_sorted:  # no node between origin and destination (a trip of one section)
        return {}
    cut = np.flatnonzero(np.r_[True, v_sorted[1:] != v_sorted[:-1]]).tolist()
    ends = cut[1:] + [len(st_sorted)]
    first = [st_sorted[c] for c in cut]  # each node's first state (ascending within a node)
    nodes = v_sorted[cut].tolist() if cut else []
    return {nodes[i]: st_sorted[cut[i]:ends[i]] for i in sorted(range(len(cut)), key=first.__getitem__)}


def _solve_sums(nbb: np.ndarray, yb: np.ndarray) -> np.ndarray:
    """Σ_j f_j with f solving N[B, B]ᵀ f = N[s, B] for a stack of equal-sized blocks.

    One stacked :func:`numpy.linalg.solve` (LAPACK ``gesv`` per matrix, as one call per block
    makes it) and one row sum: the same floats as ``np.linalg.solve(N_BB.T, y_B).sum()`` per block.

    Parameters
    ----------
    nbb : ndarray (G, b, b)
        The blocks N[B, B].
    yb : ndarray (G, b)
        The expected visits N[s, B] of their states.
    """
    f = np.linalg.solve(nbb.transpose(0, 2, 1), yb[:, :, None])[:, :, 0]
    return f.sum(axis=1)


class _Block:
    """A sparse block with the two products of the level recursion computed as scipy's
    compressed-sparse kernels compute them (``csr_matvecs`` / ``csc_matvecs``: y starts at +0
    and each stored entry adds ``a * x`` to its output row, in storage order), so the floats
    are scipy's bit for bit.

    ``rows, cols, vals`` are the stored entries (local indices) in CSR storage order;
    ``rank_r`` / ``rank_c`` the occurrence number of each entry within its row / column in that
    order. Round k of a product holds the entries of rank k, at most one per output row; the
    rounds are stored padded, (K, rows) indices into x with an appended zero row and (K, rows, 1)
    values with +0 for the pads, so a product is one gather, one multiply and K additions in
    round order. A pad adds +0 · 0 = +0, which leaves every sum unchanged: y starts at +0 and
    a sum of +0 and anything is never -0, and x + (+0) = x for every other x.
    """

    __slots__ = ("shape", "rows", "cols", "vals", "rank_r", "rank_c", "_by_row", "_by_col")

    def __init__(self, shape, rows, cols, vals, rank_r, rank_c):
        self.shape = shape
        self.rows, self.cols, self.vals, self.rank_r, self.rank_c = rows, cols, vals, rank_r, rank_c
        self._by_row = self._by_col = None

    @classmethod
    def from_entries(cls, rows: np.ndarray, cols: np.ndarray, vals: np.ndarray, shape: tuple[int, int]) -> _Block:
        """A block from its entries (local row, local column, value) in CSR storage order."""
        return cls(shape, rows, cols, vals, _rank_within(rows), _rank_within(cols))

    @staticmethod
    def _padded(rank, out_idx, in_idx, vals, n_out: int, pad: int):
        k = int(rank.max()) + 1 if len(rank) else 0
        idx = np.full((k, n_out), pad, dtype=np.int64)
        val = np.zeros((k, n_out, 1))
        idx[rank, out_idx] = in_idx
        val[rank, out_idx, 0] = vals
        return idx, val

    @staticmethod
    def _apply(padded, x: np.ndarray, n_out: int) -> np.ndarray:
        idx, val = padded
        if len(idx) == 0:
            return np.zeros((n_out, x.shape[1]))
        xp = np.concatenate([x, np.zeros((1, x.shape[1]))])
        p = val * xp[idx]
        y = p[0] + 0.0  # = +0 + p[0]
        for q in range(1, len(p)):
            y += p[q]
        return y

    def matmul(self, x: np.ndarray) -> np.ndarray:
        """self @ x, as scipy's CSR × dense product."""
        if self._by_row is None:
            self._by_row = self._padded(self.rank_r, self.rows, self.cols, self.vals, self.shape[0], self.shape[1])
        return self._apply(self._by_row, x, self.shape[0])

    def rmatmul_t(self, x: np.ndarray) -> np.ndarray:
        """selfᵀ @ x, as scipy's product of the transposed (CSC) block and a dense matrix."""
        if self._by_col is None:
            self._by_col = self._padded(self.rank_c, self.cols, self.rows, self.vals, self.shape[1], self.shape[0])
        return self._apply(self._by_col, x, self.shape[1])

    def dense(self) -> np.ndarray:
        """The block as a dense array (scipy's ``toarray``: stored entries added to zeros)."""
        out = np.zeros(self.shape)
        np.add.at(out, (self.rows, self.cols), self.vals)
        return out


def _rank_within(*keys: np.ndarray) -> np.ndarray:
    """Occurrence number of each element among the elements with the same keys (in the given order)."""
    n = len(keys[0])
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    order = np.lexsort(keys[::-1])  # stable: equal keys keep their order
    change = np.zeros(n, dtype=bool)
    change[0] = True
    for k in keys:
        ks = k[order]
        change[1:] |= ks[1:] != ks[:-1]
    start = np.flatnonzero(change)
    rank = np.empty(n, dtype=np.int64)
    rank[order] = np.arange(n) - np.repeat(start, np.diff(np.r_[start, n]))
    return rank


def _level_blocks(ap: sp.csr_matrix, lv: np.ndarray, bounds: np.ndarray):
    """The blocks (i, i-1), (i, i), (i, i+1) of a matrix in level order, read from its CSR arrays
    once (instead of one sparse slice per block); returns ``blk(i, j)`` -> :class:`_Block`."""
    rows = np.repeat(np.arange(ap.shape[0]), np.diff(ap.indptr))
    cols = ap.indices.astype(np.int64)
    vals = ap.data
    li, lj = lv[rows], lv[cols]
    near = np.flatnonzero(np.abs(lj - li) <= 1)  # a slice of the three diagonals holds nothing else
    rows, cols, vals, li, lj = rows[near], cols[near], vals[near], li[near], lj[near]
    key = li * 3 + (lj - li + 1)  # the block of each entry
    rows, cols = rows - bounds[li], cols - bounds[lj]  # local indices in the block
    rank_r = _rank_within(key, rows)  # within its block's row, in storage order
    rank_c = _rank_within(key, cols)
    order = np.argsort(key, kind="stable")  # by block, storage order within
    edges = np.searchsorted(key[order], np.arange(3 * (len(bounds) - 1) + 1)).tolist()
    rows, cols, vals, rank_r, rank_c = rows[order], cols[order], vals[order], rank_r[order], rank_c[order]
    memo: dict[tuple[int, int], _Block] = {}

    def blk(i: int, j: int) -> _Block:
        b = memo.get((i, j))
        if b is None:
            k = i * 3 + (j - i + 1)
            lo, hi = edges[k], edges[k + 1]
            b = memo[(i, j)] = _Block(
                (int(bounds[i + 1] - bounds[i]), int(bounds[j + 1] - bounds[j])),
                rows[lo:hi], cols[lo:hi], vals[lo:hi], rank_r[lo:hi], rank_c[lo:hi],
            )
        return b

    return blk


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
) -> list[tuple[np.ndarray, np.ndarray]]:
    """N[B, B] for each group B of states (the states standing at one node), stacked: a list of
    (nodes (G,), blocks (G, b, b)), one entry per level and group size b (levels) or per group
    size (column solves).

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
    out: list[tuple[np.ndarray, np.ndarray]] = []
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
        blk = _level_blocks(ap, lv, bounds)

        g: list[np.ndarray] = []
        g_up: list[np.ndarray | None] = []  # g_{i-1} A_{i-1,i}, used again backwards
        for i in range(n_lv):
            if deadline is not None and time.monotonic() > deadline:
                raise BudgetExceeded(f"exact loads ({what}) ran past limits.loads_seconds; use loads.method: monte-carlo")
            a_ii = blk(i, i).dense()
            if i > 0:
                g_up.append(blk(i - 1, i).rmatmul_t(g[i - 1].T).T)  # g_{i-1} A_{i-1,i}
                a_ii -= blk(i, i - 1).matmul(g_up[-1])
            g.append(np.linalg.inv(a_ii))
        by_level: dict[int, list[int]] = {}
        for v, grp in groups.items():
            by_level.setdefault(int(level[grp[0]]), []).append(v)
        big_g = g[n_lv - 1]
        for i in range(n_lv - 1, -1, -1):
            if i < n_lv - 1:
                gi = g[i]
                left = g_up[i]  # g_i A_{i,i+1}, as the forward pass computed it
                right = blk(i + 1, i).matmul(gi)  # A_{i+1,i} g_i
                big_g = gi + left @ (big_g @ right)
                g_up[i] = None  # type: ignore[call-overload]
            out.extend(_gather(big_g, by_level.get(i, ()), groups, lambda grp: pos[grp] - bounds[i]))
            g[i] = None  # type: ignore[call-overload]  # free as we go
        return out
    state_node = chain.state_node
    entries: dict[int, np.ndarray] = {}
    for b0 in range(0, len(need), block):
        if deadline is not None and time.monotonic() > deadline:
            raise BudgetExceeded(f"exact loads ({what}) ran past limits.loads_seconds; use loads.method: monte-carlo")
        cols = need[b0 : b0 + block]
        rhs = np.zeros((k, len(cols)))
        rhs[cols, np.arange(len(cols))] = 1.0
        sol = lu.solve(rhs)  # columns of N
        for j, st in enumerate(cols):
            entries[st] = sol[groups[int(state_node[st])], j]
    by_size: dict[int, list[int]] = {}
    for v, grp in groups.items():
        by_size.setdefault(len(grp), []).append(v)
    for vs in by_size.values():
        # block[i, j] = N[B_i, grp[j]]: entries[st] is the column N[B, st]
        stack = np.stack([np.column_stack([entries[st] for st in groups[v]]) for v in vs])
        out.append((np.array(vs, dtype=np.int64), stack))
    return out


def _gather(big_g: np.ndarray, vs, groups: dict[int, list[int]], local) -> list[tuple[np.ndarray, np.ndarray]]:
    """The blocks big_g[loc, loc] of the groups ``vs`` of one level, stacked by group size."""
    by_size: dict[int, list[int]] = {}
    for v in vs:
        by_size.setdefault(len(groups[v]), []).append(v)
    out = []
    for vv in by_size.values():
        loc = local(np.array([groups[v] for v in vv], dtype=np.int64))  # (G, b)
        out.append((np.array(vv, dtype=np.int64), big_g[loc[:, :, None], loc[:, None, :]]))
    return out
