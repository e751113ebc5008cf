"""The batched absorbing-chain construction and block solves of ``loads/markov.py`` against the
one-at-a-time formulas they replace, bit for bit, on random networks.

References (written out here as they were before the batching):

* the chain: one :meth:`SswCache.ssw` query per candidate arc, states breadth-first, each
  state's candidates in ``net.out_arcs`` order;
* the products of the block-tridiagonal recursion: scipy's sparse × dense products of sliced
  blocks;
* ξ_v: one ``numpy.linalg.solve`` per node block.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.sparse as sp

from robotraffic.loads import markov
from robotraffic.loads.markov import chain_model, diagonal_blocks, markov_loads
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.shortest_ways import SswCache, choice_probabilities


# ------------------------------------------------------------------ the old construction
def _choices(cache, net, target, u, exclude, arcs_out, d_out):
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


def reference_chain(net, origin, target, rule):
    cache = SswCache(net)
    rows, cols, dists, arcs_taken = [], [], [], []
    m = net.n_arcs
    if rule == "unrestricted":
        for u in range(net.n_nodes):
            if u == target:
                continue
            k = _choices(cache, net, target, u, None, arcs_taken, dists)
            for a in arcs_taken[len(arcs_taken) - k:]:
                rows.append(u)
                cols.append(int(net.head[a]))
    else:
        start = m
        seen = np.zeros(m + 1, dtype=bool)
        seen[start] = True
        frontier = [start]
        while frontier:
            nxt = []
            for st in frontier:
                if st == start:
                    u, excl = origin, None
                else:
                    u, excl = int(net.head[st]), int(net.arc_section[st])
                    if u == target:
                        continue
                k = _choices(cache, net, target, u, excl, arcs_taken, dists)
                for a in arcs_taken[len(arcs_taken) - k:]:
                    rows.append(st)
                    cols.append(a)
                    if not seen[a]:
                        seen[a] = True
                        nxt.append(a)
            frontier = nxt
    rows_a = np.array(rows, dtype=np.int64)
    decision = np.cumsum(np.r_[True, rows_a[1:] != rows_a[:-1]]) - 1
    probs = choice_probabilities(np.array(dists), decision, int(decision[-1]) + 1)
    return rows_a, np.array(cols), probs, np.array(arcs_taken)


def random_network(seed: int, k: int = 6) -> RoadNetwork:
    """A k × k grid with jittered crossings (lengths not exact in binary), some sections
    missing, some one-way, some with direction-dependent weights, a few long diagonals."""
    rng = np.random.default_rng(seed)
    nodes = [{"id": f"n{i}_{j}", "x": float(i * 5 + rng.uniform(-1.5, 1.5)), "y": float(j * 5 + rng.uniform(-1.5, 1.5))}
             for i in range(k) for j in range(k)]
    nodes[0]["kind"] = nodes[-1]["kind"] = "dock"
    edges = []
    for i in range(k):
        for j in range(k):
            for di, dj in ((1, 0), (0, 1), (1, 1)):
                if i + di >= k or j + dj >= k:
                    continue
                if (di, dj) == (1, 1) and rng.random() > 0.15:
                    continue
                ring = ((di, dj) == (1, 0) and j in (0, k - 1)) or ((di, dj) == (0, 1) and i in (0, k - 1))
                if rng.random() < 0.1 and not ring:  # the outer ring stays, two-way: docks reach each other
                    continue
                e = {"from": f"n{i}_{j}", "to": f"n{i + di}_{j + dj}"}
                r = rng.random()
                if ring and r < 0.1:
                    r = 0.5
                if r < 0.1:
                    e["oneway"] = True
                elif r < 0.25:
                    e["weight"] = {"forward": float(rng.uniform(2, 9)), "backward": float(rng.uniform(2, 9))}
                elif r < 0.35:
                    e["weight"] = float(rng.uniform(2, 9))
                edges.append(e)
    return RoadNetwork(parse_scenario({"name": "r", "network": {"nodes": nodes, "edges": edges}}))


def grid_network(k: int) -> RoadNetwork:
    from robotraffic.generators import grid_document

    return RoadNetwork(parse_scenario(grid_document(k, k, spacing=6.0)))


def _pairs(net, rng, count):
    n = net.n_nodes
    out = []
    while len(out) < count:
        s, t = (int(v) for v in rng.choice(n, 2, replace=False))
        h0 = net.distances_to(t)
        if math.isfinite(h0[s]):
            out.append((s, t))
    return out


@pytest.mark.parametrize("rule", ["no-backtrack", "unrestricted"])
@pytest.mark.parametrize("seed", range(8))
def test_chain_equals_one_query_at_a_time(rule, seed):
    net = random_network(seed)
    rng = np.random.default_rng(100 + seed)
    asked = 0
    for s, t in _pairs(net, rng, 6):
        ch = chain_model(net, s, t, rule)
        rows, cols, probs, arcs = reference_chain(net, s, t, rule)
        assert np.array_equal(ch.rows, rows)
        assert np.array_equal(ch.cols, cols)
        assert np.array_equal(ch.arc, arcs)
        assert np.array_equal(ch.probs, probs, equal_nan=True)  # bit for bit (no tolerance)
        asked += len(rows)
    assert asked > 0


def test_chain_equals_reference_on_a_grid_with_searches():
    """A regular grid (many ties, the cache's searches and remembered ways are used)."""
    net = grid_network(7)
    cache = SswCache(net)
    for s, t in [(0, 48), (48, 0), (3, 45), (24, 6), (10, 38)]:
        ch = chain_model(net, s, t, "no-backtrack", cache=cache.fork())
        rows, cols, probs, arcs = reference_chain(net, s, t, "no-backtrack")
        assert np.array_equal(ch.rows, rows) and np.array_equal(ch.cols, cols)
        assert np.array_equal(ch.probs, probs)


def test_tree_fast_path_matches_the_cache():
    """The per-target table's distances equal SswCache's answers wherever it gives one,
    and it leaves something to the cache (so the slow path is exercised too)."""
    net = random_network(3)
    left = 0
    for t in range(0, net.n_nodes, 5):
        tab = markov._TargetTable(net, t)
        cache = SswCache(net)
        for i in range(len(tab.arc)):
            a = int(tab.arc[i])
            st = int(np.searchsorted(tab.ptr, i, side="right") - 1)
            want = float(net.weight[a]) + cache.ssw(
                int(net.head[a]), t, (1 << int(net.arc_section[st])) | (1 << int(net.arc_section[a])))
            if np.isnan(tab.fast[i]):
                left += 1
            else:
                assert tab.fast[i] == want or (math.isinf(want) and math.isinf(tab.fast[i]))
        for a in range(net.n_arcs):  # one removed section: the start state's candidates
            want = float(net.weight[a]) + cache.ssw(int(net.head[a]), t, 1 << int(net.arc_section[a]))
            if not np.isnan(tab.fast1[a]):
                assert tab.fast1[a] == want or (math.isinf(want) and math.isinf(tab.fast1[a]))
    assert left > 0


def test_fork_answers_as_a_fresh_cache():
    net = random_network(5)
    base = SswCache(net)
    rng = np.random.default_rng(7)
    for t in (0, 7, 20):
        base.ssw(1, t, 0)
    queries = [(int(rng.integers(net.n_nodes)), int(rng.integers(net.n_nodes)),
                int(sum(1 << int(s) for s in rng.choice(net.n_sections, 3, replace=False)))) for _ in range(400)]
    fresh, fork = SswCache(net), base.fork()
    for x, t, r in queries:
        assert fork.ssw(x, t, r) == fresh.ssw(x, t, r)
    assert fork.searches == fresh.searches > 0
    # forks sharing their search results: each answers as a fresh cache, the second searches less
    found: dict = {}
    first, second = base.fork(found), base.fork(found)
    for x, t, r in queries:
        assert first.ssw(x, t, r) == second.ssw(x, t, r) == SswCache(net).ssw(x, t, r)
    assert first.searches == fresh.searches and second.searches == 0
    assert not any(tg.memo for tg in base._targets.values())  # the base remembers nothing


# ------------------------------------------------------------------ sparse products
def _random_csr(rng, r, c, density):
    a = sp.random(r, c, density=density, random_state=rng, format="csr")
    a.data = rng.normal(size=a.nnz)
    if a.nnz:  # stored zeros of both signs, as I - Q may hold
        a.data[rng.random(a.nnz) < 0.1] = 0.0
        a.data[rng.random(a.nnz) < 0.1] = -0.0
    # entries of a row not in column order, as after a column permutation
    perm = rng.permutation(c)
    return a[:, perm].tocsr() if rng.random() < 0.5 else a


@pytest.mark.parametrize("seed", range(20))
def test_block_products_equal_scipy(seed):
    rng = np.random.default_rng(seed)
    r, c = int(rng.integers(1, 40)), int(rng.integers(1, 40))
    a = _random_csr(rng, r, c, float(rng.uniform(0.02, 0.5)))
    rows = np.repeat(np.arange(r), np.diff(a.indptr))
    blk = markov._Block.from_entries(rows, a.indices.astype(np.int64), a.data, (r, c))
    x = _with_zeros(rng, rng.normal(size=(c, int(rng.integers(1, 30)))))
    _same_bits(blk.matmul(x), a @ x)
    xt = _with_zeros(rng, rng.normal(size=(r, int(rng.integers(1, 30)))))
    _same_bits(blk.rmatmul_t(xt), a.T @ xt)
    _same_bits(blk.dense(), a.toarray())


def _with_zeros(rng, x):
    x[rng.random(x.shape) < 0.1] = 0.0
    x[rng.random(x.shape) < 0.1] = -0.0
    return x


def _same_bits(a, b):
    """Equal as IEEE bit patterns (so +0 and -0 differ)."""
    assert a.shape == b.shape
    assert np.array_equal(np.ascontiguousarray(a).view(np.int64), np.ascontiguousarray(b).view(np.int64))


# ------------------------------------------------------------------ stacked solves, whole chain
@pytest.mark.parametrize("seed", range(5))
def test_stacked_solves_equal_one_at_a_time(seed):
    rng = np.random.default_rng(seed)
    for b in (1, 2, 3, 4, 5, 9):
        g = int(rng.integers(1, 30))
        a = rng.normal(size=(g, b, b)) + 3 * np.eye(b)
        y = rng.normal(size=(g, b))
        got = markov._solve_sums(a, y)
        want = np.array([float(np.linalg.solve(a[i].T, y[i]).sum()) for i in range(g)])
        assert np.array_equal(got, want)


def reference_xi(net, s, t, rule):
    """ξ by the old route: the old chain, one solve per block (blocks by column solves, an
    independent method)."""
    import scipy.sparse.linalg as spla

    rows, cols, probs, arcs = reference_chain(net, s, t, rule)
    ch = chain_model(net, s, t, rule)
    k = ch.n_states
    q = sp.csr_matrix((probs, (rows, cols)), shape=(k, k))
    a_mat = (sp.identity(k, format="csc") - q.tocsc()).tocsc()
    lu = spla.splu(a_mat, permc_spec="MMD_ATA")
    e = np.zeros(k)
    e[ch.start] = 1.0
    y = lu.solve(e, trans="T")
    y[np.abs(y) < 1e-300] = 0.0
    xi = np.zeros(net.n_nodes)
    groups: dict[int, list[int]] = {}
    for st in np.flatnonzero(y > 0):
        v = int(ch.state_node[st])
        if v in (s, t) or st == ch.start:
            continue
        groups.setdefault(v, []).append(int(st))
    for v, g in groups.items():
        nb = np.column_stack([lu.solve(np.eye(k)[:, j])[g] for j in g])
        xi[v] = float(np.linalg.solve(nb.T, y[g]).sum())
    xi[s] = xi[t] = 1.0
    return np.clip(xi, 0, 1)


@pytest.mark.parametrize("rule", ["no-backtrack", "unrestricted"])
def test_xi_against_the_unbatched_route(rule):
    net = random_network(11, k=5)
    rng = np.random.default_rng(3)
    for s, t in _pairs(net, rng, 3):
        want = reference_xi(net, s, t, rule)
        for method in ("levels", "columns"):
            got = markov_loads(net, net.node_ids[s], net.node_ids[t], rule, blocks_method=method)
            np.testing.assert_allclose(got.node_xi, want, rtol=0, atol=1e-12)


def test_levels_blocks_equal_the_sliced_recursion():
    """diagonal_blocks' level recursion equals the recursion written with scipy slices."""
    net = grid_network(6)
    import scipy.sparse.linalg as spla

    for s, t in [(0, 35), (5, 30), (14, 3)]:
        ch = chain_model(net, s, t, "no-backtrack")
        k = ch.n_states
        q = sp.csr_matrix((ch.probs, (ch.rows, ch.cols)), shape=(k, k))
        a_mat = (sp.identity(k, format="csc") - q.tocsc()).tocsc()
        lu = spla.splu(a_mat, permc_spec="MMD_ATA")
        groups: dict[int, list[int]] = {}
        for st in range(k - 1):
            v = int(ch.state_node[st])
            if v not in (s, t):
                groups.setdefault(v, []).append(st)
        got = {v: nbb for vs, stack in diagonal_blocks(net, ch, a_mat, lu, groups, s, force="levels")
               for v, nbb in zip(vs.tolist(), stack)}
        want = _sliced_recursion(net, ch, a_mat, groups, s)
        assert got.keys() == want.keys()
        for v in want:
            _same_bits(got[v], want[v])


def _sliced_recursion(net, chain, a_mat, groups, origin):
    k = chain.n_states
    level = markov._levels(net, origin)[chain.state_node]
    keep = np.flatnonzero(level >= 0)
    order = keep[np.lexsort((keep, level[keep]))]
    lv = level[order]
    bounds = np.searchsorted(lv, np.arange(lv.max() + 2))
    ap = a_mat.tocsr()[order][:, order].tocsr()
    pos = np.empty(k, dtype=np.int64)
    pos[order] = np.arange(len(order))
    n_lv = len(bounds) - 1

    def blk(i, j):
        return ap[bounds[i]:bounds[i + 1], bounds[j]:bounds[j + 1]]

    g = []
    for i in range(n_lv):
        a_ii = blk(i, i).toarray()
        if i > 0:
            a_ii -= blk(i, i - 1) @ (blk(i - 1, i).T @ g[i - 1].T).T
        g.append(np.linalg.inv(a_ii))
    by_level: dict[int, list[int]] = {}
    for v, grp in groups.items():
        by_level.setdefault(int(level[grp[0]]), []).append(v)
    out = {}
    big_g = g[n_lv - 1]
    for i in range(n_lv - 1, -1, -1):
        if i < n_lv - 1:
            gi = g[i]
            left = (blk(i, i + 1).T @ gi.T).T
            right = blk(i + 1, i) @ gi
            big_g = gi + left @ (big_g @ right)
        for v in by_level.get(i, ()):
            loc = pos[np.array(groups[v])] - bounds[i]
            out[v] = big_g[np.ix_(loc, loc)]
    return out


@pytest.mark.parametrize("mode", ["fresh", "replaced", "kept"])
def test_bounded_caches_give_the_same_chain(monkeypatch, mode):
    """Whether the per-network caches keep everything, are replaced every few targets with their
    search results forgotten, or are not kept at all (a new SswCache per chain), the chain is
    the same."""
    monkeypatch.setattr(markov, "_ssw_cache_bytes", lambda net, targets: float(targets))
    monkeypatch.setattr(markov, "KEEP_BYTES", {"fresh": 4, "replaced": 8, "kept": 10**9}[mode])
    monkeypatch.setattr(markov, "MAX_FOUND", 0 if mode == "replaced" else 50_000)
    net = random_network(21)
    rng = np.random.default_rng(5)
    for s, t in _pairs(net, rng, 8) * 2:
        ch = chain_model(net, s, t, "no-backtrack")
        rows, cols, probs, arcs = reference_chain(net, s, t, "no-backtrack")
        assert np.array_equal(ch.rows, rows) and np.array_equal(ch.cols, cols)
        assert np.array_equal(ch.probs, probs)
    held = markov._BASE_CACHES.get(net)
    if mode == "fresh":
        assert held is None
    else:
        assert len(held[1]) <= (4 if mode == "replaced" else 8)


@pytest.mark.parametrize("rule", ["no-backtrack", "unrestricted"])
@pytest.mark.parametrize("method", [None, "levels", "columns"])
def test_a_dead_end_pair_has_no_node_between(rule, method):
    """A dock F on a dead-end section E–F, trips E → F and F → E: from F the only section leads to E, where the
    trip ends, so no node lies between origin and destination: ξ = 1 at F and E, 0 elsewhere. The chain's node groups
    were empty here and the batched grouping indexed an empty list (found by test_issue12b's slowing
    study with an added dead-end dock)."""
    doc = {"name": "dead-end", "network": {
        "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "E", "x": 10, "y": 0},
                  {"id": "B", "x": 10, "y": 10, "kind": "dock"}, {"id": "F", "x": 20, "y": 0, "kind": "dock"}],
        "edges": [{"from": "A", "to": "E"}, {"from": "E", "to": "B"}, {"from": "B", "to": "A"},
                  {"from": "E", "to": "F"}]}}
    net = RoadNetwork(parse_scenario(doc))
    kw = {} if method is None else {"blocks_method": method}
    got = markov_loads(net, "F", "E", rule, **kw)
    i = net.index
    assert got.node_xi[i["F"]] == 1.0 and got.node_xi[i["E"]] == 1.0
    assert got.node_xi[i["A"]] == 0.0 and got.node_xi[i["B"]] == 0.0  # the trip ends at its first node
    got = markov_loads(net, "E", "F", rule, **kw)  # may loop E→A→B→E first: only the ends are certain
    assert got.node_xi[i["E"]] == 1.0 and got.node_xi[i["F"]] == 1.0
