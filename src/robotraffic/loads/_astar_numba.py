"""Shortest ways avoiding a set of sections, on arrays: the binary heap, A* and ssw of the kernels.

One home for the search used by both compiled kernels — the trip sampler of the simple rules
(:mod:`.trips`) and the congestion enumeration (:mod:`._congestion_numba`). It answers
ssw(x, t) — the weight of a shortest way from x to the target t using no arc whose bit is in
the mask ``rem`` — in the order of :meth:`robotraffic.shortest_ways.SswCache.ssw`:

1. 0 at t; h0[x] when x's tree way (towards t) avoids ``rem``;
2. l(x, y) + h0[y] for the first tight arc (x, y) (l(x, y) + h0[y] = h0[x]) outside ``rem``
   whose head's tree way avoids ``rem`` (:func:`ssw_fast`, which returns -1.0 when neither
   applies);
3. a remembered way of x found with a subset r0 ⊆ rem removed that uses no bit of ``rem``
   (at most K per node, newest first);
4. else an A* search (:func:`astar`, heuristic h0, consistent), whose result is remembered
   (:func:`ssw_slow`).

The heap holds entries (f, g, node) with f = g + h0(node), ordered by f, then larger g first,
then lower node: the order of SswCache's ``(f, -g, node)`` tuples under :mod:`heapq`
(:func:`heap_push`, :func:`heap_pop`). :func:`astar` has two stopping rules:

* ``early=False``: at the first pop of t (SswCache._astar's rule; the congestion kernel, which
  must give the Python reference's floats);
* ``early=True``: at the first node v popped whose tree way avoids ``rem`` (or t), answering
  g(v) + h0(v): h0 is consistent, so f(v) is a lower bound of every way still open and the
  way to v followed by v's tree way has exactly that length (the trip sampler).

Masks are int64 words (63 bits used, no sign bit), so the same source runs on Python lists of
ints (the fallback, ``ROBOTRAFFIC_NUMBA=0``) and on int64 arrays compiled by numba (after
:func:`register`) with the same IEEE operations in the same order: the same numbers. ``stats``
is (A* searches, ssw queries, search stamp); ``g``/``gst``/``closed`` are stamped with the
search stamp, so nothing is cleared between searches.

Note on numba's disk cache: a kernel's cache entry is checked against its own source file's
time stamp only, not against the files of the functions it inlines or calls (this one,
:mod:`robotraffic.shortest_ways`); after editing this file, touch ``trips.py`` and
``_congestion_numba.py`` (or delete their ``__pycache__/*.nbi``) so that they recompile.
"""

from __future__ import annotations

import math

__all__ = ["heap_push", "heap_pop", "astar", "ssw_fast", "ssw_slow", "ssw", "register", "BITS", "graph_arrays"]

BITS = 63
"""Bits used per int64 word of a mask (no sign bit)."""


def graph_arrays(net) -> dict:
    """The network as the kernels' arrays: ``W`` mask words; per arc its section's word and bit
    (``arc_word``, ``arc_mask``), ``tail``, ``head``, ``weight``; the arcs out of each node
    ``out_arc[out_start[v]:out_start[v + 1]]``, sorted by tail then arc index (the order of
    SswCache.out, so the searches relax arcs in the same order)."""
    import numpy as np

    m = net.n_arcs
    sec = np.asarray(net.arc_section, dtype=np.int64)
    tail = np.asarray(net.tail, dtype=np.int64)
    order = np.lexsort((np.arange(m), tail))
    return {
        "W": max(1, (net.n_sections + BITS - 1) // BITS),
        "arc_word": sec // BITS, "arc_mask": np.left_shift(np.int64(1), sec % BITS),
        "out_arc": order.astype(np.int64),
        "out_start": np.searchsorted(tail[order], np.arange(net.n_nodes + 1)).astype(np.int64),
        "tail": tail, "head": np.asarray(net.head, dtype=np.int64),
        "weight": np.asarray(net.weight, dtype=np.float64),
    }


def heap_push(hf, hg, hv, size, f, g, v):
    """Push (f, g, v) on the heap of ``size`` entries (sift up); returns the new size, size + 1.

    Parent of entry i: (i - 1) // 2; an entry moves above its parent when it comes first:
    smaller f, or equal f and larger g, or equal f and g and lower node.
    """
    i = size
    while i > 0:
        p = (i - 1) >> 1
        if f < hf[p] or (f == hf[p] and (g > hg[p] or (g == hg[p] and v < hv[p]))):
            hf[i] = hf[p]
            hg[i] = hg[p]
            hv[i] = hv[p]
            i = p
        else:
            break
    hf[i] = f
    hg[i] = g
    hv[i] = v
    return size + 1


def heap_pop(hf, hg, hv, size):
    """Remove the top entry (index 0; read it before) of a heap of ``size`` ≥ 1 entries: the last
    entry moves down from the root to where it belongs (sift down); returns size - 1."""
    size -= 1
    if size > 0:
        lf, lg, lv = hf[size], hg[size], hv[size]
        i = 0
        while True:
            c = 2 * i + 1
            if c >= size:
                break
            if c + 1 < size and (hf[c + 1] < hf[c] or (hf[c + 1] == hf[c] and (
                    hg[c + 1] > hg[c] or (hg[c + 1] == hg[c] and hv[c + 1] < hv[c])))):
                c += 1
            if hf[c] < lf or (hf[c] == lf and (hg[c] > lg or (hg[c] == lg and hv[c] < lv))):
                hf[i] = hf[c]
                hg[i] = hg[c]
                hv[i] = hv[c]
                i = c
            else:
                break
        hf[i] = lf
        hg[i] = lg
        hv[i] = lv
    return size


def astar(x, t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0, tree, early, g, gst, closed,
          via, hf, hg, hv, stats, used):
    """ssw(x, t) avoiding the bits in ``rem`` by A* with heuristic h0 (metres).

    Parameters
    ----------
    x, t : int
        Start node and target (the target of ``h0`` and ``tree``).
    rem : sequence of int (W,)
        Mask of removed bits (section indices under edge-simple, node indices under node-simple).
    out_start, out_arc : int arrays
        Arcs out of node v: ``out_arc[out_start[v]:out_start[v + 1]]``.
    h0, tree : arrays
        Distance to t (∞ where t cannot be reached) and the bits of each node's tree way (n·W words).
    early : bool
        Stop at the first popped node whose tree way avoids ``rem`` (else only at t).
    g, gst, closed, via, hf, hg, hv : scratch arrays
        Best g, its stamp, closed stamp, arc of arrival (n); the heap (m + 2).
    stats : int array (3,)
        (A* searches, ssw queries, search stamp): searches and stamp are counted here.
    used : int array (W,)
        Out: the bits of the way found (0 when there is none).

    Returns
    -------
    (value, first) : (float, int)
        The way's weight and its first arc; (∞, -1) when t cannot be reached without ``rem``.
        With ``early`` the way is the searched part followed by the tree way, and ``first`` is
        the first arc of the searched part: -1 when that part is empty (x's own tree way avoids
        ``rem``).
    """
    stats[0] += 1
    for w in range(W):
        used[w] = 0
    if not h0[x] < math.inf:
        return math.inf, -1
    stats[2] += 1
    stamp = stats[2]
    g[x] = 0.0
    gst[x] = stamp
    hf[0] = h0[x]
    hg[0] = 0.0
    hv[0] = x
    size = 1
    while size > 0:
        gv = hg[0]
        v = hv[0]
        size = heap_pop(hf, hg, hv, size)
        if closed[v] == stamp:
            continue
        done = v == t
        if early and not done:
            done = True
            for w in range(W):
                if tree[v * W + w] & rem[w]:
                    done = False
                    break
        if done:
            res = gv
            if v != t:
                res = gv + h0[v]
                for w in range(W):
                    used[w] = tree[v * W + w]
            first = -1
            while v != x:
                a = via[v]
                used[arc_word[a]] |= arc_mask[a]
                first = a
                v = tail[a]
            return res, first
        closed[v] = stamp
        for k in range(out_start[v], out_start[v + 1]):
            a = out_arc[k]
            if rem[arc_word[a]] & arc_mask[a]:
                continue
            y = head[a]
            if closed[y] == stamp:
                continue
            hy = h0[y]
            if not hy < math.inf:
                continue
            ng = gv + weight[a]
            if gst[y] != stamp or ng < g[y]:
                g[y] = ng
                gst[y] = stamp
                via[y] = a
                size = heap_push(hf, hg, hv, size, ng + hy, ng, y)
    return math.inf, -1


def ssw_fast(x, t, rem, W, head, weight, arc_word, arc_mask, h0, tree, tight_start, tight_arc, stats):
    """The cheap answers of ssw(x, t) without the bits in ``rem`` (steps 1 and 2 of the module
    text; counts the query in ``stats[1]``); -1.0 when none applies (then :func:`ssw_slow`)."""
    stats[1] += 1
    if x == t:
        return 0.0
    free = True
    base = x * W
    for w in range(W):
        if tree[base + w] & rem[w]:
            free = False
            break
    if free:
        return h0[x]
    for k in range(tight_start[x], tight_start[x + 1]):
        a = tight_arc[k]
        if rem[arc_word[a]] & arc_mask[a]:
            continue
        y = head[a]
        free = True
        for w in range(W):
            if tree[y * W + w] & rem[w]:
                free = False
                break
        if free:
            return weight[a] + h0[y]
    return -1.0


def ssw_slow(x, t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0, tree, early,
             memo_n, memo_r, memo_u, memo_v, K, g, gst, closed, via, hf, hg, hv, stats, used):
    """ssw(x, t) when :func:`ssw_fast` has no answer: a remembered way of x, else :func:`astar`,
    whose (rem, used, value) is remembered first among x's at most K (``memo_*``: n·K entries of
    W words; ``memo_n[x]`` of them in use, newest first)."""
    for j in range(memo_n[x]):  # found with r0 ⊆ rem removed, using no bit of rem
        e = (x * K + j) * W
        ok = True
        for w in range(W):
            if memo_r[e + w] & ~rem[w] or memo_u[e + w] & rem[w]:
                ok = False
                break
        if ok:
            return memo_v[x * K + j]
    v, _first = astar(x, t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0, tree, early, g,
                      gst, closed, via, hf, hg, hv, stats, used)
    if K > 0:
        nk = memo_n[x] + 1 if memo_n[x] < K else K
        for j in range(nk - 1, 0, -1):
            memo_v[x * K + j] = memo_v[x * K + j - 1]
            e1, e0 = (x * K + j) * W, (x * K + j - 1) * W
            for w in range(W):
                memo_r[e1 + w] = memo_r[e0 + w]
                memo_u[e1 + w] = memo_u[e0 + w]
        memo_v[x * K] = v
        e = x * K * W
        for w in range(W):
            memo_r[e + w] = rem[w]
            memo_u[e + w] = used[w]
        memo_n[x] = nk
    return v


def ssw(x, t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0, tree, tight_start, tight_arc,
        early, memo_n, memo_r, memo_u, memo_v, K, g, gst, closed, via, hf, hg, hv, stats, used):
    """ssw(x, t) without the bits in ``rem``: :func:`ssw_fast`, else :func:`ssw_slow`."""
    h = ssw_fast(x, t, rem, W, head, weight, arc_word, arc_mask, h0, tree, tight_start, tight_arc, stats)
    if h < 0.0:
        h = ssw_slow(x, t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0, tree, early,
                     memo_n, memo_r, memo_u, memo_v, K, g, gst, closed, via, hf, hg, hv, stats, used)
    return h


_INLINED = (heap_push, heap_pop, ssw_fast)  # small, called in the innermost loops
_CALLED = (astar, ssw_slow, ssw)
_registered = False


_njit: dict = {}


def compiled(name: str):
    """The numba-compiled function ``name`` of this module, callable from Python (compiled on first
    use, cached on disk): used by :class:`robotraffic.shortest_ways.SswCache` for long runs."""
    f = _njit.get(name)
    if f is None:
        import numba

        register()
        f = _njit[name] = numba.njit(cache=True)(globals()[name])
    return f


def register() -> None:
    """Make these functions callable from numba-compiled code (once per process; imports numba)."""
    global _registered
    if not _registered:
        from numba.extending import register_jitable

        for f in _INLINED:
            register_jitable(inline="always")(f)
        for f in _CALLED:
            register_jitable(f)
        _registered = True
