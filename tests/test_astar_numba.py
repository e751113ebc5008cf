"""The shared heap and A* of the compiled kernels (loads/_astar_numba.py), against heapq and SswCache.

* the heap pops in the order of heapq on (f, -g, node) tuples, ties in f and g included, in
  Python and compiled;
* A*, both stopping rules, gives SswCache's ssw on an integer-weight grid (every sum exact in
  floating point, so equal values are equal floats) with random removed sections; its ``used``
  bits avoid the removed sections and its first arc starts a way of that length;
* the two kernels import these functions rather than keeping copies.
"""

from __future__ import annotations

import heapq
import math
import random
from pathlib import Path

import numpy as np
import pytest

from robotraffic.generators import grid_document
from robotraffic.loads._astar_numba import astar, heap_pop, heap_push, ssw
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.shortest_ways import SswCache, target_tree, tight_arcs

SRC = Path(__file__).resolve().parents[1] / "src" / "robotraffic"


def _heap_order(ops, hf, hg, hv):
    """Run push (f, g, v) / pop (None) operations; the popped (f, g, v) in order."""
    size = 0
    out = []
    for op in ops:
        if op is None:
            if size:
                out.append((hf[0], hg[0], hv[0]))
                size = heap_pop(hf, hg, hv, size)
        else:
            size = heap_push(hf, hg, hv, size, op[0], op[1], op[2])
    while size:
        out.append((hf[0], hg[0], hv[0]))
        size = heap_pop(hf, hg, hv, size)
    return out


def _random_ops(seed, n=400):
    r = random.Random(seed)
    ops = []
    for _ in range(n):  # few distinct values: many ties in f, then in g
        ops.append((float(r.randint(0, 6)), float(r.randint(0, 3)), r.randint(0, 9)) if r.random() < 0.6 else None)
    return ops


def _heapq_order(ops):
    h, out = [], []
    for op in ops:
        if op is None:
            if h:
                f, ng, v = heapq.heappop(h)
                out.append((f, -ng, v))
        else:
            heapq.heappush(h, (op[0], -op[1], op[2]))
    while h:
        f, ng, v = heapq.heappop(h)
        out.append((f, -ng, v))
    return out


@pytest.mark.parametrize("seed", range(20))
def test_heap_pops_in_heapq_order(seed):
    ops = _random_ops(seed)
    n = len(ops)
    assert _heap_order(ops, [0.0] * n, [0.0] * n, [0] * n) == _heapq_order(ops)


@pytest.mark.filterwarnings("ignore::numba.core.errors.NumbaIRAssumptionWarning")  # numba's pedantic SSA check on
def test_compiled_heap_pops_in_heapq_order():  # this small driver with the heap inlined (not seen in the kernels)
    numba = pytest.importorskip("numba")
    from robotraffic.loads import _astar_numba

    _astar_numba.register()

    @numba.njit
    def run(kind, f, g, v, hf, hg, hv, out):
        size = 0
        k = 0
        for i in range(len(kind)):
            if kind[i] == 0:
                if size > 0:
                    out[k, 0], out[k, 1], out[k, 2] = hf[0], hg[0], hv[0]
                    k += 1
                    size = heap_pop(hf, hg, hv, size)
            else:
                size = heap_push(hf, hg, hv, size, f[i], g[i], v[i])
        while size > 0:
            out[k, 0], out[k, 1], out[k, 2] = hf[0], hg[0], hv[0]
            k += 1
            size = heap_pop(hf, hg, hv, size)
        return k

    for seed in range(5):
        ops = _random_ops(100 + seed)
        n = len(ops)
        kind = np.array([0 if op is None else 1 for op in ops])
        f = np.array([op[0] if op else 0.0 for op in ops])
        g = np.array([op[1] if op else 0.0 for op in ops])
        v = np.array([op[2] if op else 0 for op in ops], dtype=np.int64)
        out = np.zeros((n, 3))
        k = run(kind, f, g, v, np.zeros(n), np.zeros(n), np.zeros(n, np.int64), out)
        assert [(a, b, int(c)) for a, b, c in out[:k].tolist()] == _heapq_order(ops)


def _arrays(net, t):
    n, m = net.n_nodes, net.n_arcs
    sec = np.asarray(net.arc_section, dtype=np.int64)
    tt = target_tree(net, t)
    tree = [0] * n
    for x in tt.order:
        a = int(tt.next_arc[x])
        if a >= 0:
            tree[x] = tree[int(net.head[a])] | (1 << int(sec[a]))
    tight = tight_arcs(net, tt)
    order = np.lexsort((np.arange(m), net.tail))
    return dict(
        out_start=np.searchsorted(np.asarray(net.tail)[order], np.arange(n + 1)).tolist(), out_arc=order.tolist(),
        tail=[int(v) for v in net.tail], head=[int(v) for v in net.head], weight=[float(v) for v in net.weight],
        arc_word=[0] * m, arc_mask=[1 << int(s) for s in sec], h0=[float(v) for v in tt.h0], tree=tree,
        tight_start=np.r_[0, np.cumsum([len(x) for x in tight])].astype(int).tolist(),
        tight_arc=[int(a) for x in tight for a in x],
    )


@pytest.mark.parametrize("early", [False, True])
def test_astar_is_sswcache_on_an_integer_grid(early):
    net = RoadNetwork(parse_scenario(grid_document(5, 5)))  # 40 sections: one 63-bit word
    assert net.n_sections <= 63
    n, m = net.n_nodes, net.n_arcs
    r = random.Random(7)
    cache = SswCache(net)
    checked = unreachable = 0
    for t in (0, 12, 24):
        A = _arrays(net, t)
        g, gst, closed, via = [0.0] * n, [0] * n, [0] * n, [-1] * n
        hf, hg, hv, stats, used = [0.0] * (m + 2), [0.0] * (m + 2), [0] * (m + 2), [0, 0, 0], [0]
        for _ in range(150):
            x = r.randrange(n)
            removed = 0
            for s_ in r.sample(range(net.n_sections), r.randint(1, 12)):
                removed |= 1 << s_
            want = cache.ssw(x, t, removed)
            v, first = astar(x, t, [removed], 1, A["out_start"], A["out_arc"], A["tail"], A["head"], A["weight"],
                             A["arc_word"], A["arc_mask"], A["h0"], A["tree"], early, g, gst, closed, via, hf, hg,
                             hv, stats, used)
            if x == t:
                continue
            assert v == want
            if math.isinf(want):
                assert first == -1 and used[0] == 0
                unreachable += 1
                continue
            checked += 1
            assert not used[0] & removed  # the way found avoids the removed sections
            if first == -1:  # early stop at x itself: the way is x's tree way
                assert early and not A["tree"][x] & removed and used[0] == A["tree"][x]
                continue
            # its first arc starts a shortest way: l(first) + ssw(head, t) without removed ∪ {first}
            assert A["tail"][first] == x
            rest = cache.ssw(A["head"][first], t, removed | A["arc_mask"][first])
            assert A["weight"][first] + rest == want
            # and ssw() (fast answers, remembered ways, then this search) answers the same
            memo = dict(memo_n=[0] * n, memo_r=[0] * (n * 6), memo_u=[0] * (n * 6), memo_v=[0.0] * (n * 6))
            assert ssw(x, t, [removed], 1, A["out_start"], A["out_arc"], A["tail"], A["head"], A["weight"],
                       A["arc_word"], A["arc_mask"], A["h0"], A["tree"], A["tight_start"], A["tight_arc"], early,
                       memo["memo_n"], memo["memo_r"], memo["memo_u"], memo["memo_v"], 6, g, gst, closed, via,
                       hf, hg, hv, stats, used) == want
    assert checked > 100


def test_the_kernels_use_the_shared_search():
    """No private copy of the heap or A* in the kernels: they import them from _astar_numba."""
    for rel in ("loads/trips.py", "loads/_congestion_numba.py"):
        text = (SRC / rel).read_text()
        assert "from ._astar_numba import" in text, rel
        assert "def _astar" not in text and "hf[i] = hf[" not in text, rel  # no heap of its own
