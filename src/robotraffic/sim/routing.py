"""Routing for the fleet simulation: the choice rule per hop, and the three policies.

A robot at node u on a trip to t, having used the road sections U (the edge-simple
restriction of the trip), has the candidates e = (u, x) with e ∉ U and
d(u, x) = l(e) + ssw(x, t) on the network without U ∪ {e} finite (DESIGN §3).

ssw values are never computed by a Dijkstra per hop when it can be avoided
(:class:`SswCache`): for each target the whole-network distances h0 and one shortest-way
tree are computed once; a query (x, removed sections R) is answered by h0[x] when the tree
way of x, or the tree way behind one of x's tight arcs, avoids R; otherwise by remembered
ways of x (value, sections used, sections removed when found) that avoid R and were found
with a subset of R removed; only then by an A* search (heuristic h0, which removal can only
raise, so it stays admissible) whose result is remembered.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable

import numpy as np

from ..network import RoadNetwork

__all__ = ["SswCache", "Candidate", "candidates", "POLICIES", "make_policy"]

Candidate = tuple[int, float]  # (arc, d)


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
    """ssw(x, t) on the network without a set of sections (a Python int bit mask)."""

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
        self._targets: dict[int, _Target] = {}
        self.searches = 0
        self.queries = 0

    def target(self, t: int) -> _Target:
        tg = self._targets.get(t)
        if tg is None:
            net = self.net
            h0_arr, nxt = net.distances_to(t, predecessors=True)
            h0 = [float(v) for v in h0_arr]
            tree = [0] * net.n_nodes
            next_arc = [-1] * net.n_nodes
            for x in np.argsort(h0_arr, kind="stable"):
                x = int(x)
                y = int(nxt[x])
                if x == t or y < 0:
                    continue
                a = net.arc_of[(x, y)]
                next_arc[x] = a
                tree[x] = tree[y] | (1 << int(net.arc_section[a]))
            tight: list[list[tuple[int, int, float]]] = [[] for _ in range(net.n_nodes)]
            for x in range(net.n_nodes):
                for _a, y, bit, w in self.out[x]:
                    if math.isfinite(h0[y]) and w + h0[y] <= h0[x] * (1 + 1e-12) + 1e-12:
                        tight[x].append((y, bit, w))
            tg = _Target(h0, tree, tight, next_arc)
            self._targets[t] = tg
        return tg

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
        v, used = self._astar(x, t, removed, tg.h0)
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
        head = self.net.head
        if not tg.tree[x] & removed:
            out = []
            v = x
            while v != t:
                a = tg.next_arc[v]
                out.append(a)
                v = int(head[a])
            return out
        v, _used, arcs = self._astar(x, t, removed, tg.h0, want_path=True)
        return arcs if v < math.inf else None

    def _astar(self, x: int, t: int, removed: int, h0: list[float], want_path: bool = False):
        self.searches += 1
        if not math.isfinite(h0[x]):
            return (math.inf, 0, None) if want_path else (math.inf, 0)
        g = {x: 0.0}
        via: dict[int, tuple[int, int, int]] = {}
        heap = [(h0[x], 0.0, x)]
        closed = set()
        out = self.out
        while heap:
            f, neg_g, v = heapq.heappop(heap)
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
                if bit & removed or y in closed:
                    continue
                hy = h0[y]
                if not math.isfinite(hy):
                    continue
                ng = gv + w
                if ng < g.get(y, math.inf):
                    g[y] = ng
                    via[y] = (v, bit, a)
                    heapq.heappush(heap, (ng + hy, -ng, y))  # ties: deeper first
        return (math.inf, 0, None) if want_path else (math.inf, 0)


def candidates(cache: SswCache, u: int, t: int, used: int) -> list[Candidate]:
    """Admissible arcs out of u towards t with their distances d, in arc order."""
    out = []
    for a, x, bit, w in cache.out[u]:
        if bit & used:
            continue
        d = w + cache.ssw(x, t, used | bit)
        if d < math.inf:
            out.append((a, d))
    return out


def draw(cands: list[Candidate], rng: np.random.Generator) -> int:
    """Arc drawn with probability ∝ 1/d (the paper's rule)."""
    if len(cands) == 1:
        return cands[0][0]
    inv = [1.0 / d for _, d in cands]
    r = rng.random() * sum(inv)
    acc = 0.0
    for (a, _), w in zip(cands, inv):
        acc += w
        if r < acc:
            return a
    return cands[-1][0]


def shortest(cands: list[Candidate]) -> int:
    """First section of the shortest way; ties to the lower arc index."""
    best = cands[0]
    for c in cands[1:]:
        if c[1] < best[1]:
            best = c
    return best[0]


class Policy:
    """Routing policy: one hook, :meth:`choose`.

    ``choose(cands, is_free, rng)`` returns ``(arc, None)`` to take a free arc now, or
    ``(None, arcs)`` to wait until the first of ``arcs`` has a free slot.
    """

    name = "policy"

    def choose(self, cands: list[Candidate], is_free: Callable[[int], bool], rng: np.random.Generator):
        raise NotImplementedError


class ShortestPolicy(Policy):
    """Always the shortest way; wait for it when it is occupied."""

    name = "shortest"

    def choose(self, cands, is_free, rng):
        a = shortest(cands)
        return (a, None) if is_free(a) else (None, [a])


class StatisticalPolicy(Policy):
    """Always draw from the full inverse-distance distribution, then wait if needed."""

    name = "statistical"

    def choose(self, cands, is_free, rng):
        a = draw(cands, rng)
        return (a, None) if is_free(a) else (None, [a])


class ShortestUnlessOccupiedPolicy(Policy):
    """The shortest way's first section if free; else a free other candidate ∝ 1/d; else wait for any."""

    name = "shortest-unless-occupied"

    def choose(self, cands, is_free, rng):
        a = shortest(cands)
        if is_free(a):
            return a, None
        free = [c for c in cands if c[0] != a and is_free(c[0])]
        if free:
            return draw(free, rng), None
        return None, [c[0] for c in cands]


POLICIES: dict[str, type[Policy]] = {
    p.name: p for p in (ShortestPolicy, StatisticalPolicy, ShortestUnlessOccupiedPolicy)
}


def make_policy(name: str) -> Policy:
    return POLICIES[name]()
