"""Shortest ways with removed sections, and the paper's 1/d choice rule.

This module is the one home of two pieces of mathematics that ``loads/`` and ``sim/`` share:

* **the choice rule** (§2): at node u a trip to t gives each admissible arc e = (u, x) the
  distance d(e) = l(e) + ssw(x, t), ssw on the network without the removed sections, and
  takes it with probability

      p(e) = (1/d(e)) / Σ_j (1/d(j)),   an arc with d = ∞ (no way on) getting p = 0

  (:func:`choice_weight`, :func:`choice_weights`, :func:`choice_probabilities`; a draw from
  it is :func:`pick` / :func:`draw`). Weights are positive (the scenario schema), so d > 0.
* **shortest ways towards one target** t: the whole-network distances h0 and one shortest-way
  tree (:func:`target_tree`, computed once per network and target and shared), and ssw(x, t)
  on the network without a set of sections (:class:`SswCache`).

ssw values are never computed by a Dijkstra per hop when it can be avoided
(:class:`SswCache`): for each target the whole-network distances h0 and one shortest-way
tree are computed once; a query (x, removed sections R) is answered by h0[x] when the tree
way of x, or the tree way behind one of x's tight arcs, avoids R; otherwise by remembered
ways of x (value, sections used, sections removed when found) that avoid R and were found
with a subset of R removed; only then by an A* search (heuristic h0, which removal can only
raise, so it stays admissible) whose result is remembered. After :data:`COMPILED_AFTER`
searches a cache runs them compiled (numba, the same values and ways; ``ROBOTRAFFIC_NUMBA=0``
keeps them in Python).
"""

from __future__ import annotations

import heapq
import math
import os
import weakref
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .heap_dijkstra import tree_to, use_heap_dijkstra
from .network import RoadNetwork

__all__ = [
    "choice_weight", "choice_weights", "choice_probabilities", "pick", "TargetTree", "target_tree",
    "tree_masks", "tight_arcs", "SswCache", "Candidate", "candidates", "draw", "shortest",
]

Candidate = tuple[int, float]  # (arc, d)

TIGHT_RTOL = 1e-12
"""An arc (x, y) is *tight* (on a shortest way) when l + h0[y] ≤ h0[x]·(1 + TIGHT_RTOL) + TIGHT_RTOL."""


# ---------------------------------------------------------------------------------- choice rule
def choice_weight(d: float) -> float:
    """Unnormalised weight 1/d of one candidate of distance ``d`` (0 when d = ∞: no way on).

    The scalar form of the rule; :func:`choice_weights` applies it to many candidates and the
    compiled trip sampler (``loads/trips.py``) calls this very function inside its kernel.
    """
    return 1.0 / d if d < math.inf else 0.0


def choice_weights(d):
    """The weights 1/d_i (0 where d_i = ∞) of a sequence or array of distances.

    An ndarray gives an ndarray (vectorised); a Python sequence, the per-hop case of the
    simulation (a handful of candidates), gives a list without numpy overhead. Both are the
    IEEE quotient ``1.0 / d`` element by element, so they agree bit for bit.
    """
    if isinstance(d, np.ndarray):
        ok = np.isfinite(d)
        return np.where(ok, 1.0 / np.where(ok, d, 1.0), 0.0)
    return [choice_weight(x) for x in d]


def choice_probabilities(d: np.ndarray, group: np.ndarray | None = None, n_groups: int | None = None) -> np.ndarray:
    """The paper's rule p_i = (1/d_i) / Σ_{j in i's group} (1/d_j), for many decisions at once.

    Parameters
    ----------
    d : ndarray (C,)
        Candidate distances d = l(e) + ssw(x, t), > 0; ``inf`` for a candidate without a way on.
    group : ndarray (C,) of int, optional
        Decision (state) each candidate belongs to; default: all one decision.
    n_groups : int, optional
        Number of decisions (``minlength`` of the group sums).

    Returns
    -------
    ndarray (C,)
        p_i; 0 where d_i = ∞; ``nan`` for a decision whose candidates are all ∞ (0/0).

    Notes
    -----
    The normaliser is summed with :func:`numpy.bincount`, i.e. left to right in candidate
    order, the same order as a plain Python loop (and Python 3.11's ``sum``).
    """
    w = choice_weights(np.asarray(d, dtype=float))
    if group is None:
        group = np.zeros(len(w), dtype=np.int64)
    tot = np.bincount(group, w, minlength=0 if n_groups is None else n_groups)
    return w / tot[group]


def pick(weights, k: int, r: float) -> int:
    """Index drawn with probability weights[i] / Σ weights[:k], given one uniform r ∈ [0, 1).

    The first i with r·Σw < w_0 + … + w_i (sums left to right); k - 1 if rounding leaves
    none. Works on a list or an array; the compiled trip sampler calls this very function.
    """
    tot = 0.0
    for i in range(k):
        tot += weights[i]
    x = r * tot
    acc = 0.0
    for i in range(k):
        acc += weights[i]
        if x < acc:
            return i
    return k - 1


def draw(cands: list[Candidate], rng: np.random.Generator) -> int:
    """Arc drawn with probability ∝ 1/d (the paper's rule); one uniform from ``rng``, none
    when there is a single candidate."""
    if len(cands) == 1:
        return cands[0][0]
    w = [choice_weight(d) for _, d in cands]
    return cands[pick(w, len(w), rng.random())][0]


def shortest(cands: list[Candidate]) -> int:
    """First section of the shortest way; ties to the lower arc index."""
    best = cands[0]
    for c in cands[1:]:
        if c[1] < best[1]:
            best = c
    return best[0]


# ---------------------------------------------------------------------------------- target trees
@dataclass(frozen=True)
class TargetTree:
    """Whole-network distances to one target and one shortest-way tree towards it.

    Attributes
    ----------
    target : int
    h0 : ndarray (n,)
        ssw(x, t) on the whole network (``inf``: no way).
    next_arc : ndarray (n,) of int
        First arc of x's tree way (-1 at the target and where there is no way).
    order : ndarray (n,) of int
        Nodes by h0 ascending (stable): every node after the head of its tree arc.
    """

    target: int
    h0: np.ndarray
    next_arc: np.ndarray
    order: np.ndarray


_TREES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def target_tree(net: RoadNetwork, target: int) -> TargetTree:
    """h0 and one shortest-way tree towards ``target`` (Dijkstra on the reversed graph),
    computed once per network and target and shared by every user.

    Small networks use the heap Dijkstra of :mod:`robotraffic.heap_dijkstra` (no scipy
    import), large ones scipy's csgraph (``RoadNetwork.distances_to``): the same arrays bit
    for bit, ties between equal ways included (tested)."""
    per_net = _TREES.setdefault(net, {})
    tree = per_net.get(target)
    if tree is None:
        if use_heap_dijkstra(net.n_arcs):
            h0, nxt = tree_to(net.tail, net.head, net.weight, net.n_nodes, target)
        else:
            h0, nxt = net.distances_to(target, predecessors=True)
        next_arc = np.full(net.n_nodes, -1, dtype=np.int64)
        for x in range(net.n_nodes):
            y = int(nxt[x])
            if x != target and y >= 0:
                next_arc[x] = net.arc_of[(x, y)]
        for arr in (h0, next_arc):
            arr.setflags(write=False)
        order = np.argsort(h0, kind="stable")
        order.setflags(write=False)
        tree = per_net[target] = TargetTree(target=target, h0=h0, next_arc=next_arc, order=order)
    return tree


def tree_masks(net: RoadNetwork, tree: TargetTree, arc_bit: np.ndarray, words: int) -> np.ndarray:
    """(n, words) uint64: the bits ``arc_bit`` of the arcs of each node's tree way."""
    out = np.zeros((net.n_nodes, words), dtype=np.uint64)
    for x in tree.order:
        a = int(tree.next_arc[x])
        if a < 0:
            continue
        bit = int(arc_bit[a])
        out[x] = out[int(net.head[a])]
        out[x, bit // 64] |= np.uint64(1) << np.uint64(bit % 64)
    return out


def tight_arcs(net: RoadNetwork, tree: TargetTree) -> list[list[int]]:
    """Arcs out of each node, in arc order, that lie on a shortest way to the target:
    l(x, y) + h0[y] ≤ h0[x]·(1 + 1e-12) + 1e-12."""
    h0 = tree.h0
    out: list[list[int]] = [[] for _ in range(net.n_nodes)]
    for a in range(net.n_arcs):
        x, y = int(net.tail[a]), int(net.head[a])
        if math.isfinite(h0[y]) and net.weight[a] + h0[y] <= h0[x] * (1 + TIGHT_RTOL) + TIGHT_RTOL:
            out[x].append(a)
    return out


# ---------------------------------------------------------------------------------- ssw with removals
COMPILED_AFTER = 6000
"""A* searches a cache runs in Python before it hands them to the compiled search (the same
results: :class:`_CompiledAstar`). Loading the cached kernel costs ≈ 0.2-0.4 s once per process
(≈ 1 s the first time, compiling it), a Python search ≈ 40 µs more than a compiled one: below
some 10,000 searches the load does not pay (the bundled scenarios run 50-100; the 20 × 20 fleet
run of bench_commands ≈ 7,000 an hour)."""


class _CompiledAstar:
    """The A* of :meth:`SswCache._astar` run by numba (``loads/_astar_numba.astar`` with
    ``early=False``, the same algorithm: heap order (f, larger g first, lower node), stopping at
    the target; the pop order of distinct keys does not depend on the heap's layout), so the same
    value and way.

    Masks are int64 words of 63 bits; the way is read back from the kernel's ``via`` array.
    """

    def __init__(self, cache: SswCache):
        from .loads import _astar_numba

        net = cache.net
        n, m = net.n_nodes, net.n_arcs
        ga = _astar_numba.graph_arrays(net)
        self.bits = _astar_numba.BITS
        self.W, self.arc_word, self.arc_mask = ga["W"], ga["arc_word"], ga["arc_mask"]
        self.out_arc, self.out_start = ga["out_arc"], ga["out_start"]
        self.tail, self.head, self.weight = ga["tail"], ga["head"], ga["weight"]
        self.g, self.gst = np.zeros(n), np.zeros(n, np.int64)
        self.closed, self.via = np.zeros(n, np.int64), np.full(n, -1, np.int64)
        self.hf, self.hg, self.hv = np.zeros(m + 2), np.zeros(m + 2), np.zeros(m + 2, np.int64)
        self.ss = np.zeros(3, np.int64)
        self.used = np.zeros(self.W, np.int64)
        self.h0: dict[int, np.ndarray] = {}
        self.tail_list = [int(v) for v in net.tail]
        self.arc_bit = [1 << int(k) for k in net.arc_section]
        self.no_tree = np.zeros(1, np.int64)  # astar reads the tree ways only with early=True
        self.fn = _astar_numba.compiled("astar")

    def search(self, x: int, t: int, removed: int, h0: list[float], want_path: bool):
        h = self.h0.get(t)
        if h is None:
            h = self.h0[t] = np.array(h0, dtype=np.float64)
        mask = (1 << self.bits) - 1
        rem = np.array([(removed >> (self.bits * w)) & mask for w in range(self.W)], dtype=np.int64)
        v, first = self.fn(x, t, rem, self.W, self.out_start, self.out_arc, self.tail, self.head, self.weight,
                           self.arc_word, self.arc_mask, h, self.no_tree, False, self.g, self.gst, self.closed,
                           self.via, self.hf, self.hg, self.hv, self.ss, self.used)
        if not v < math.inf:
            return (math.inf, 0, None) if want_path else (math.inf, 0)
        used = 0
        arcs = []
        via, tail, bit = self.via, self.tail_list, self.arc_bit
        y = t
        while y != x:
            a = int(via[y])
            used |= bit[a]
            arcs.append(a)
            y = tail[a]
        if want_path:
            arcs.reverse()
            return v, used, arcs
        return v, used


def _compiled_astar_wanted() -> bool:
    if os.environ.get("ROBOTRAFFIC_NUMBA", "1").strip().lower() in ("0", "false", "no", "off"):
        return False
    import importlib.util

    return importlib.util.find_spec("numba") is not None


class _Target:
    __slots__ = ("h0", "tree", "tight", "memo", "next_arc")

    def __init__(self, h0: list[float], tree: list[int], tight: list[list[tuple[int, int, float]]],
                 next_arc: list[int]):
        self.h0 = h0
        self.tree = tree
        self.tight = tight
        self.memo: dict[int, list[tuple[int, float, int]]] = {}
        self.next_arc = next_arc  # first arc of x's tree way to the target (-1: none)


class SswCache:
    """ssw(x, t) on the network without a set of sections (a Python int bit mask of section
    indices), for any number of targets."""

    MEMO_PER_NODE = 6

    def __init__(self, net: RoadNetwork):
        self.net = net
        n = net.n_nodes
        self.out: list[list[tuple[int, int, int, float]]] = [[] for _ in range(n)]  # (arc, head, sec bit, w)
        for a in range(net.n_arcs):
            self.out[int(net.tail[a])].append(
                (a, int(net.head[a]), 1 << int(net.arc_section[a]), float(net.weight[a]))
            )
        for lst in self.out:
            lst.sort()
        self.head = [int(h) for h in net.head]
        self._targets: dict[int, _Target] = {}
        self.searches = 0
        self.queries = 0
        self.found: dict | None = None  # search results by (x, t, removed), shared by forks (see fork)
        self._castar: _CompiledAstar | bool | None = None  # None: not decided yet; False: Python only

    def target(self, t: int) -> _Target:
        tg = self._targets.get(t)
        if tg is None:
            net = self.net
            tt = target_tree(net, t)
            h0 = [float(v) for v in tt.h0]
            tree = [0] * net.n_nodes
            for x in tt.order:
                a = int(tt.next_arc[x])
                if a >= 0:
                    tree[x] = tree[int(net.head[a])] | (1 << int(net.arc_section[a]))
            tight = [
                [(int(net.head[a]), 1 << int(net.arc_section[a]), float(net.weight[a])) for a in arcs]
                for arcs in tight_arcs(net, tt)
            ]
            tg = _Target(h0, tree, tight, [int(a) for a in tt.next_arc])
            self._targets[t] = tg
        return tg

    def fork(self, found: dict | None = None) -> SswCache:
        """A cache sharing this one's network tables and target trees, with no remembered ways.

        Answers query for query what a fresh ``SswCache(net)`` answers (the remembered ways
        start empty; they are the only state a query changes), without rebuilding the tables.
        ``found``, a dict shared by several forks, keeps the result of every A* search by
        (x, t, removed): a search is a pure function of those, so a fork asking one already
        searched by another takes the result instead of searching again.
        """
        new = object.__new__(SswCache)
        new.net, new.out, new.head = self.net, self.out, self.head
        new._targets = {t: _Target(tg.h0, tg.tree, tg.tight, tg.next_arc) for t, tg in self._targets.items()}
        new.searches = new.queries = 0
        new.found = found
        new._castar = None
        return new

    def ssw(self, x: int, t: int, removed: int) -> float:
        """Shortest-way weight from x to t avoiding the sections in the mask ``removed``."""
        self.queries += 1
        if x == t:
            return 0.0
        tg = self.target(t)
        if not tg.tree[x] & removed:
            return tg.h0[x]
        for y, bit, w in tg.tight[x]:
            if not bit & removed and not tg.tree[y] & removed:
                return w + tg.h0[y]
        memo = tg.memo.get(x)
        if memo:
            for r0, v, used in memo:
                if not r0 & ~removed and not used & removed:
                    return v
        found = self.found
        if found is None:
            v, used = self._astar(x, t, removed, tg.h0)
        else:
            hit = found.get((x, t, removed))
            if hit is None:
                hit = found[(x, t, removed)] = self._astar(x, t, removed, tg.h0)
            v, used = hit
        if memo is None:
            memo = tg.memo[x] = []
        memo.insert(0, (removed, v, used))
        del memo[self.MEMO_PER_NODE :]
        return v

    def route(self, x: int, t: int, removed: int) -> list[int] | None:
        """Arcs of a shortest way from x to t avoiding the sections in ``removed`` (None: none).

        The target's tree way when it avoids ``removed``, else one A* search.
        """
        if x == t:
            return []
        tg = self.target(t)
        if not math.isfinite(tg.h0[x]):
            return None
        if not tg.tree[x] & removed:
            head = self.head
            nxt = tg.next_arc
            out = []
            v = x
            while v != t:
                a = nxt[v]
                out.append(a)
                v = head[a]
            return out
        v, _used, arcs = self._astar(x, t, removed, tg.h0, want_path=True)
        return arcs if v < math.inf else None

    def _astar(self, x: int, t: int, removed: int, h0: list[float], want_path: bool = False):
        self.searches += 1
        if self.searches > COMPILED_AFTER:
            k = self._castar
            if k is None:
                k = self._castar = _CompiledAstar(self) if _compiled_astar_wanted() else False
            if k:
                return k.search(x, t, removed, h0, want_path)
        return self._astar_py(x, t, removed, h0, want_path)

    def _astar_py(self, x: int, t: int, removed: int, h0: list[float], want_path: bool = False):
        """A* in Python (heuristic h0, heap order (f, larger g first, lower node))."""
        if not math.isfinite(h0[x]):
            return (math.inf, 0, None) if want_path else (math.inf, 0)
        g = {x: 0.0}
        via: dict[int, tuple[int, int, int]] = {}
        heap = [(h0[x], 0.0, x)]
        closed = set()
        out = self.out
        pop, push, inf = heapq.heappop, heapq.heappush, math.inf
        while heap:
            f, neg_g, v = pop(heap)
            if v in closed:
                continue
            if v == t:
                used = 0
                arcs = []
                while v != x:
                    v, bit, a = via[v]
                    used |= bit
                    arcs.append(a)
                if want_path:
                    arcs.reverse()
                    return -neg_g, used, arcs
                return -neg_g, used
            closed.add(v)
            gv = -neg_g
            for a, y, bit, w in out[v]:
                if y in closed or bit & removed:
                    continue
                hy = h0[y]
                if hy == inf:  # h0 is finite or inf (Dijkstra, positive weights)
                    continue
                ng = gv + w
                if ng < g.get(y, inf):
                    g[y] = ng
                    via[y] = (v, bit, a)
                    push(heap, (ng + hy, -ng, y))  # ties: deeper first
        return (math.inf, 0, None) if want_path else (math.inf, 0)


def candidates(cache: SswCache, u: int, t: int, used: int) -> list[Candidate]:
    """Admissible arcs out of u towards t with their distances d, in arc order: arcs whose
    section is not in ``used``, d = l(e) + ssw(x, t) without ``used`` ∪ {e}, d < ∞."""
    out = []
    for a, x, bit, w in cache.out[u]:
        if bit & used:
            continue
        d = w + cache.ssw(x, t, used | bit)
        if d < math.inf:
            out.append((a, d))
    return out


def section_mask(sections: Sequence[int]) -> int:
    """Python int bit mask of section indices (the ``removed`` argument of :class:`SswCache`)."""
    m = 0
    for s in sections:
        m |= 1 << int(s)
    return m
