"""Shortest-way trees towards one target without scipy: a heap Dijkstra in plain Python.

:meth:`robotraffic.network.RoadNetwork.distances_to` runs
:func:`scipy.sparse.csgraph.dijkstra` on the reversed graph. Importing scipy.sparse and its
csgraph costs ≈ 0.2-0.3 s of start-up (its array-API layer touches every lazy submodule of
numpy), which a small network does not repay: the 5 × 5 grid's tree takes ≈ 0.1 ms here.
:func:`tree_to` returns the very same arrays, bit for bit, predecessors included:

* the distances: Dijkstra settles nodes by increasing distance and a node's distance is
  ``min`` over its settled successors y of ``l(x, y) + h(y)`` (one IEEE addition each, the
  same one scipy makes). Rounding is monotone, so this is the smallest right-to-left float
  sum over all ways, whatever the order of equal keys: the same number in any correct
  Dijkstra;
* the predecessors (which of several equally short ways the tree takes) depend on the order
  in which nodes of *equal* distance leave the heap and on "replace only when strictly
  shorter". scipy 1.17's csgraph takes, of equal distances, the node of the *largest*
  index first (its C++ priority queue of (-distance, node)); the heap here is keyed
  ``(distance, -node)``, which pops in the same order, and replaces a predecessor only
  on a strictly shorter way, as scipy does.

``tests/test_heap_dijkstra.py`` compares both on thousands of random graphs full of ties
(integer weights, grids) and on the bundled scenarios; a scipy whose tie order changed
would fail there, not silently change a report.
"""

from __future__ import annotations

import heapq
import math
import sys

import numpy as np

__all__ = ["tree_to", "use_heap_dijkstra", "HEAP_MAX_ARCS"]

HEAP_MAX_ARCS = 2_000
"""Networks with more arcs use scipy's csgraph: the heap takes ≈ 1 µs an arc and a command builds
one tree per destination, so from a few thousand arcs and many docks the compiled search repays
its import (the 20 × 20 grid's 1,520 arcs: a few ms a tree here)."""


def use_heap_dijkstra(n_arcs: int) -> bool:
    """Whether :func:`tree_to` should replace scipy's Dijkstra: a network of at most
    :data:`HEAP_MAX_ARCS` arcs, in a process that has not imported csgraph anyway (then the
    compiled one is free). Both give the same arrays, so the choice is one of speed only."""
    return n_arcs <= HEAP_MAX_ARCS and "scipy.sparse.csgraph" not in sys.modules


def tree_to(tail: np.ndarray, head: np.ndarray, weight: np.ndarray, n_nodes: int,
            target: int) -> tuple[np.ndarray, np.ndarray]:
    """Distances to ``target`` and each node's next node on one shortest way there.

    Dijkstra from ``target`` over the reversed arcs: arc a = (tail → head) with weight
    l(a) > 0 lets the search go from ``head[a]`` to ``tail[a]``,
    h(tail) = min(h(tail), h(head) + l(a)).

    Parameters
    ----------
    tail, head : ndarray (m,) of int
        Arc end nodes (no two arcs with the same tail and head: the scenario forbids them).
    weight : ndarray (m,) of float
        Arc weights l(a) > 0 (``inf``: absent).
    n_nodes : int
    target : int

    Returns
    -------
    dist : ndarray (n_nodes,) of float
        h(x) = ssw(x, target); ``inf`` where no way exists.
    next_node : ndarray (n_nodes,) of int64
        The node after x on its tree way (-1 at the target and where no way exists): what
        ``RoadNetwork.distances_to(target, predecessors=True)`` returns.
    """
    into: list[list[tuple[int, float]]] = [[] for _ in range(n_nodes)]  # head -> (tail, l)
    for t, h, w in zip(tail.tolist(), head.tolist(), weight.tolist()):
        into[h].append((t, w))
    inf = math.inf
    dist = [inf] * n_nodes
    nxt = [-1] * n_nodes
    done = [False] * n_nodes
    dist[target] = 0.0
    heap = [(0.0, -target)]
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        d, neg = pop(heap)
        v = -neg
        if done[v]:
            continue
        done[v] = True
        for u, w in into[v]:
            if done[u]:
                continue
            nd = d + w
            if nd < dist[u]:
                dist[u] = nd
                nxt[u] = v
                push(heap, (nd, -u))
    return np.array(dist, dtype=float), np.array(nxt, dtype=np.int64)
