"""The one home of the choice rule and of shortest ways with removed sections (shortest_ways.py).

The rule against hand values; ssw with removals (the Python cache and the trip kernel's
functions) against networkx Dijkstra on the network with the sections deleted, on random
graphs; the rule's single definition is what loads/ and sim/ use.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robotraffic.loads.trips import TripSampler
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.shortest_ways import (
    SswCache, candidates, choice_probabilities, choice_weight, choice_weights, draw, pick, shortest, target_tree,
)

SRC = Path(__file__).resolve().parents[1] / "src" / "robotraffic"


# ------------------------------------------------------------------------------ the 1/d rule
def test_choice_rule_against_hand_values():
    # d = 1, 2, 4: weights 1, 1/2, 1/4, sum 7/4: p = 4/7, 2/7, 1/7
    assert np.allclose(choice_probabilities(np.array([1.0, 2.0, 4.0])), [4 / 7, 2 / 7, 1 / 7], rtol=0, atol=1e-15)
    # a candidate without a way on (d = inf) gets 0 and does not count in the sum
    assert choice_probabilities(np.array([2.0, math.inf, 2.0])).tolist() == [0.5, 0.0, 0.5]
    # many decisions at once: group 0 = {1, 1}, group 1 = {3, inf, 2}: 1/3 and 1/2 of 5/6
    p = choice_probabilities(np.array([1.0, 1.0, 3.0, math.inf, 2.0]), np.array([0, 0, 1, 1, 1]), 2)
    assert np.allclose(p, [0.5, 0.5, 0.4, 0.0, 0.6], rtol=0, atol=1e-15)
    assert choice_weight(4.0) == 0.25 and choice_weight(math.inf) == 0.0
    # a decision with no finite candidate has no distribution (0/0), never a silent one
    with np.errstate(invalid="ignore"):
        assert np.isnan(choice_probabilities(np.array([math.inf, math.inf]))).all()


def test_scalar_list_and_array_forms_agree_bit_for_bit():
    d = np.random.default_rng(0).uniform(0.1, 50.0, 200)
    d[::7] = math.inf
    arr = choice_weights(d)
    assert isinstance(arr, np.ndarray) and arr.tolist() == choice_weights(d.tolist())
    assert arr.tolist() == [choice_weight(float(x)) for x in d]


def test_pick_follows_the_weights_and_its_boundaries():
    w = [1.0, 2.0, 1.0]  # cumulative 1, 3, 4 of 4
    assert [pick(w, 3, r) for r in (0.0, 0.2499, 0.25, 0.7499, 0.75, 0.9999)] == [0, 0, 1, 1, 2, 2]
    assert pick(np.array(w), 3, 0.5) == 1 and pick(w, 2, 0.5) == 1  # only the first k count
    # on a fine uniform grid of r the frequencies are the probabilities
    r = (np.arange(40_000) + 0.5) / 40_000
    counts = np.bincount([pick(w, 3, x) for x in r], minlength=3)
    assert counts.tolist() == [10_000, 20_000, 10_000]


def test_draw_uses_no_uniform_for_a_single_candidate_and_one_otherwise():
    rng = np.random.default_rng(1)
    assert draw([(7, 3.0)], rng) == 7
    assert rng.random() == np.random.default_rng(1).random()  # nothing was consumed
    rng, ref = np.random.default_rng(2), np.random.default_rng(2)
    cands = [(4, 1.0), (9, 3.0)]  # p = 3/4, 1/4
    a = draw(cands, rng)
    assert a == (4 if ref.random() < 0.75 else 9)
    assert rng.random() == ref.random()
    assert shortest([(5, 2.0), (3, 1.0), (8, 1.0)]) == 3  # ties: the first in arc order


def test_the_rule_is_written_once():
    """loads/ and sim/ compute 1/d only through shortest_ways (no private copy of the rule)."""
    # code: "1.0 / d", "1.0 / d[i]", "1.0 / dist" (the rule on distances); prose writes 1/d, and other
    # reciprocals (rates 1 / time in the congestion fixed point) are not the rule
    pattern = re.compile(r"(?<![\w.])1(\.0)?\s+/\s+(d|dist|dists|distance|distances)\b")
    for path in [*sorted((SRC / "loads").glob("*.py")), SRC / "sim" / "routing.py"]:
        assert not pattern.search(path.read_text()), path
    users = {"loads/exact.py": "choice_probabilities", "loads/markov.py": "choice_probabilities",
             "loads/trips.py": "choice_weight", "loads/_congestion_numba.py": "choice_weight(",
             "loads/_congestion_kernel.py": "choice_weights(", "shortest_ways.py": "def draw"}
    for rel, name in users.items():
        assert name in (SRC / rel).read_text(), rel


# ------------------------------------------------------------------------------ shortest ways
@st.composite
def networks(draw_):
    n = draw_(st.integers(2, 9))
    nodes = [{"id": f"n{i}", "x": float(i), "y": float(draw_(st.integers(0, 5))), "kind": "dock" if i < 2 else "crossing"}
             for i in range(n)]
    pairs = draw_(st.sets(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)).filter(lambda p: p[0] < p[1]),
                          min_size=1, max_size=20))
    edges = []
    for a, b in sorted(pairs | {(0, 1)}):
        w = {"forward": draw_(st.floats(0.5, 9.0)), "backward": draw_(st.floats(0.5, 9.0))}
        e = {"from": f"n{a}", "to": f"n{b}", "weight": w}
        if draw_(st.integers(0, 4)) == 0 and (a, b) != (0, 1):
            e = {"from": f"n{a}", "to": f"n{b}", "weight": w["forward"], "oneway": True}
        edges.append(e)
    # demand A -> B given explicitly: this is about the network, not whether the docks connect
    return RoadNetwork(parse_scenario({"name": "t", "network": {"nodes": nodes, "edges": edges},
                                       "demand": [{"from": "n0", "to": "n1", "share": 1}]}))


def nx_ssw(net: RoadNetwork, t: int, removed: set[int]) -> np.ndarray:
    """Distances to t on a networkx graph built without the removed sections (both directions)."""
    g = nx.DiGraph()
    g.add_nodes_from(range(net.n_nodes))
    for a in range(net.n_arcs):
        if int(net.arc_section[a]) not in removed:
            g.add_edge(int(net.tail[a]), int(net.head[a]), weight=float(net.weight[a]))
    d = nx.single_source_dijkstra_path_length(g.reverse(copy=True), t)
    return np.array([d.get(x, math.inf) for x in range(net.n_nodes)])


@settings(max_examples=60, deadline=None)
@given(net=networks(), data=st.data())
def test_ssw_with_removed_sections_matches_networkx(net, data):
    t = data.draw(st.integers(0, net.n_nodes - 1))
    cache = SswCache(net)
    kernel = TripSampler(net, "edge-simple", t, compiled=False)
    tt = target_tree(net, t)
    h_nx = nx_ssw(net, t, set())
    assert np.array_equal(np.isinf(tt.h0), np.isinf(h_nx))
    assert np.allclose(tt.h0[np.isfinite(h_nx)], h_nx[np.isfinite(h_nx)], rtol=1e-12, atol=0)
    # several removed sets on the same cache, so remembered ways are reused across queries
    for _ in range(4):
        removed = data.draw(st.sets(st.integers(0, net.n_sections - 1), max_size=4))
        mask = sum(1 << s for s in removed)
        ref = nx_ssw(net, t, removed)
        for x in range(net.n_nodes):
            for got in (cache.ssw(x, t, mask), kernel.ssw(x, removed)):
                if math.isinf(ref[x]):
                    assert math.isinf(got)
                else:
                    assert got == pytest.approx(ref[x], rel=1e-9)
            way = cache.route(x, t, mask)
            if math.isinf(ref[x]):
                assert way is None
            else:  # a real way from x to t, avoiding the removed sections, of the shortest length
                assert all(int(net.arc_section[a]) not in removed for a in way)
                assert [int(net.tail[a]) for a in way[:1]] in ([], [x])
                assert all(net.head[a] == net.tail[b] for a, b in zip(way, way[1:]))
                assert (int(net.head[way[-1]]) if way else x) == t
                assert sum(float(net.weight[a]) for a in way) == pytest.approx(ref[x], rel=1e-9)


@settings(max_examples=30, deadline=None)
@given(net=networks(), data=st.data())
def test_candidates_are_the_rule_of_design_3(net, data):
    """Candidates of (u, used): arcs out of u not in used, d = l + ssw without used ∪ {e}, finite."""
    t = data.draw(st.integers(0, net.n_nodes - 1))
    u = data.draw(st.integers(0, net.n_nodes - 1))
    used = data.draw(st.sets(st.integers(0, net.n_sections - 1), max_size=3))
    cache = SswCache(net)
    want = []
    for a in range(net.n_arcs):
        sec = int(net.arc_section[a])
        if int(net.tail[a]) != u or sec in used:
            continue
        d = float(net.weight[a]) + nx_ssw(net, t, used | {sec})[int(net.head[a])]
        if d < math.inf:
            want.append((a, d))
    got = candidates(cache, u, t, sum(1 << s for s in used))
    assert [a for a, _ in got] == [a for a, _ in want]
    assert [d for _, d in got] == pytest.approx([d for _, d in want], rel=1e-9)


def test_node_simple_kernel_ssw_avoids_visited_nodes():
    """Under node-simple an arc is removed when its head is visited: ssw equals Dijkstra on the
    graph without those nodes (3x3 grid, centre and a corner visited)."""
    from robotraffic.generators import grid_document, grid_node_id

    net = RoadNetwork(parse_scenario(grid_document(3, 3)))
    t = net.index[grid_node_id(2, 2)]
    k = TripSampler(net, "node-simple", t, compiled=False)
    visited = {net.index[grid_node_id(1, 1)], net.index[grid_node_id(0, 2)]}
    g = nx.DiGraph()
    for a in range(net.n_arcs):
        if int(net.head[a]) not in visited:
            g.add_edge(int(net.tail[a]), int(net.head[a]), weight=float(net.weight[a]))
    ref = nx.single_source_dijkstra_path_length(g.reverse(copy=True), t)
    for x in range(net.n_nodes):
        assert k.ssw(x, visited) == pytest.approx(ref.get(x, math.inf), rel=1e-12)


def test_target_trees_are_computed_once_and_shared():
    from robotraffic.generators import grid_document
    from robotraffic.loads.kernel import rule_arrays

    net = RoadNetwork(parse_scenario(grid_document(3, 3)))
    assert target_tree(net, 4) is target_tree(net, 4)
    assert rule_arrays(net, "edge-simple", 4).h0 is target_tree(net, 4).h0
    assert SswCache(net).target(4).h0 == target_tree(net, 4).h0.tolist()


# ------------------------------------------------------------------------------ the compiled A*
def _random_queries(net: RoadNetwork, cache: SswCache, rng: np.random.Generator, n: int):
    """(x, t, removed) with removed sets that often cut x's tree way (where A* is needed)."""
    for _ in range(n):
        t, x = (int(v) for v in rng.integers(net.n_nodes, size=2))
        if x == t:
            continue
        removed = sum(1 << int(s) for s in rng.choice(net.n_sections, size=int(rng.integers(0, 12)), replace=False))
        if rng.random() < 0.7:  # some sections of x's own tree way
            removed |= cache.target(t).tree[x] & int(rng.integers(1 << 62)) << int(rng.integers(0, net.n_sections))
        yield x, t, removed


@pytest.mark.parametrize("k", [3, 9])
def test_compiled_astar_is_the_python_search(k):
    """The numba search the cache hands A* to after COMPILED_AFTER searches gives the very value,
    section bits and way of the Python search (ties between equal ways included)."""
    pytest.importorskip("numba")
    from robotraffic.generators import grid_document
    from robotraffic.shortest_ways import _CompiledAstar

    net = RoadNetwork(parse_scenario(grid_document(k, k)))
    cache = SswCache(net)
    kern = _CompiledAstar(cache)
    rng = np.random.default_rng(k)
    n = 0
    for x, t, removed in _random_queries(net, cache, rng, 400):
        h0 = cache.target(t).h0
        for want_path in (False, True):
            assert kern.search(x, t, removed, h0, want_path) == cache._astar_py(x, t, removed, h0, want_path)
            n += 1
    assert n > 600


def test_cache_switches_to_the_compiled_search_with_the_same_answers(monkeypatch):
    pytest.importorskip("numba")
    import robotraffic.shortest_ways as sw
    from robotraffic.generators import grid_document

    net = RoadNetwork(parse_scenario(grid_document(6, 6)))
    queries = list(_random_queries(net, SswCache(net), np.random.default_rng(1), 300))
    answers = {}
    for after, env in ((10**9, "0"), (0, "1")):  # Python only / compiled from the first search
        monkeypatch.setattr(sw, "COMPILED_AFTER", after)
        monkeypatch.setenv("ROBOTRAFFIC_NUMBA", env)
        cache = SswCache(net)
        answers[env] = [(cache.ssw(x, t, r), cache.route(x, t, r)) for x, t, r in queries]
        assert isinstance(cache._castar, sw._CompiledAstar) == (env == "1") or cache.searches == 0
    assert answers["0"] == answers["1"]
