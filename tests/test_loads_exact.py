"""Analytic loads against hand-computed values and an independent brute-force enumerator."""

from fractions import Fraction as F

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from helpers import arc_dict, assert_close_dicts, doc, engine, node_dict
from oracles import brute_force_simple, dense_chain
from robotraffic.generators import grid_document

ALL_RULES = ["edge-simple", "node-simple", "no-backtrack", "unrestricted"]

TRIANGLE = doc(
    [("s", 0, 0, "dock"), ("a", 1, 0), ("t", 2, 0, "dock")],
    [{"from": "s", "to": "t", "length": 2}, {"from": "s", "to": "a", "length": 1}, {"from": "a", "to": "t", "length": 1.5}],
    demand=[{"from": "s", "to": "t"}],
)
DIAMOND = doc(
    [("s", 0, 0, "dock"), ("a", 1, 1), ("b", 1, -1), ("t", 2, 0, "dock")],
    [
        {"from": "s", "to": "a", "length": 1}, {"from": "a", "to": "t", "length": 2},
        {"from": "s", "to": "b", "length": 2}, {"from": "b", "to": "t", "length": 2},
        {"from": "a", "to": "b", "length": 1},
    ],
    demand=[{"from": "s", "to": "t"}],
)
DIRECTED = doc(
    [("s", 0, 0, "dock"), ("a", 1, 1, "dock"), ("t", 2, 0, "dock")],
    [
        {"from": "s", "to": "a", "weight": {"forward": 1, "backward": 5}},
        {"from": "a", "to": "t", "weight": 1, "oneway": True},
        {"from": "s", "to": "t", "weight": {"forward": 3, "backward": 1}},
    ],
)


def test_triangle_edge_simple_by_hand():
    # at s: d(s,t)=2, d(s,a)=1+1.5 -> p = (1/2, 1/2.5)/0.9 = 5/9, 4/9; at a only a-t is left
    net, r = engine(TRIANGLE, "s", "t", "edge-simple")
    xi = node_dict(net, r.node_xi)
    assert xi["a"] == pytest.approx(4 / 9, abs=1e-12)
    arcs = arc_dict(net, r.arc_traversals)
    assert arcs[("s", "t")] == pytest.approx(5 / 9, abs=1e-12)
    assert arcs[("a", "t")] == pytest.approx(4 / 9, abs=1e-12)
    assert r.trips_enumerated == 2 and r.bound == 0


def test_triangle_unrestricted_by_hand():
    # from a: d(a,t)=1.5, d(a,s)=1+2=3 -> 2/3, 1/3. N_s = 1/(1-4/27) = 27/23, N_a = 12/23
    net, r = engine(TRIANGLE, "s", "t", "unrestricted")
    v = node_dict(net, r.node_visits)
    assert v["s"] == pytest.approx(27 / 23, abs=1e-12)
    assert v["a"] == pytest.approx(12 / 23, abs=1e-12)
    assert node_dict(net, r.node_xi)["a"] == pytest.approx(4 / 9, abs=1e-12)
    arcs = arc_dict(net, r.arc_traversals)
    assert arcs[("s", "t")] == pytest.approx(15 / 23, abs=1e-12)
    assert arcs[("a", "s")] == pytest.approx(4 / 23, abs=1e-12)
    assert arcs[("a", "t")] == pytest.approx(8 / 23, abs=1e-12)


def test_diamond_edge_simple_by_hand():
    p_a, p_b = F(4, 7), F(3, 7)  # d = 3 and 4 at s
    ab, at = F(2, 5), F(3, 5)  # at a: d(a,t)=2, d(a,b)=1+2=3
    net, r = engine(DIAMOND, "s", "t", "edge-simple")
    xi = node_dict(net, r.node_xi)
    assert xi["a"] == pytest.approx(float(p_a + p_b * ab), abs=1e-12)
    assert xi["b"] == pytest.approx(float(p_b + p_a * ab), abs=1e-12)
    arcs = arc_dict(net, r.arc_traversals)
    assert arcs[("a", "b")] == pytest.approx(float(p_a * ab), abs=1e-12)
    assert arcs[("b", "a")] == pytest.approx(float(p_b * ab), abs=1e-12)
    assert arcs[("a", "t")] == pytest.approx(float(p_a * at + p_b * ab), abs=1e-12)


def test_directed_asymmetric_weights_by_hand():
    # s->a costs 1 (a->s costs 5); a->t oneway 1; s->t costs 3 (t->s costs 1)
    net, r = engine(DIRECTED, "s", "t", "edge-simple")
    assert node_dict(net, r.node_xi)["a"] == pytest.approx(3 / 5, abs=1e-12)
    net, r = engine(DIRECTED, "a", "s", "edge-simple")
    # at a: d(a,s)=5, d(a,t)=1+1=2 -> 2/7, 5/7
    assert node_dict(net, r.node_xi)["t"] == pytest.approx(5 / 7, abs=1e-12)
    net, r = engine(DIRECTED, "t", "s", "edge-simple")
    assert node_dict(net, r.node_xi)["a"] == 0.0  # a-t is oneway into t


@pytest.mark.parametrize("rule", ["edge-simple", "node-simple"])
@pytest.mark.parametrize("case", ["triangle", "diamond", "directed", "grid3", "paper"])
def test_simple_rules_match_brute_force(rule, case, paper_doc):
    document, s, t = {
        "triangle": (TRIANGLE, "s", "t"),
        "diamond": (DIAMOND, "s", "t"),
        "directed": (DIRECTED, "a", "s"),
        "grid3": (grid_document(3, 3), "r0c0", "r2c2"),
        "paper": (paper_doc, "A", "C"),
    }[case]
    net, r = engine(document, s, t, rule)
    xi, visits, trav, trips = brute_force_simple(document, s, t, rule)
    assert_close_dicts(node_dict(net, r.node_xi), xi, 1e-12)
    assert_close_dicts(node_dict(net, r.node_visits), visits, 1e-12)
    assert_close_dicts(arc_dict(net, r.arc_traversals), trav, 1e-12)
    assert r.trips_enumerated == trips


@pytest.mark.parametrize("rule", ["no-backtrack", "unrestricted"])
@pytest.mark.parametrize("case", ["triangle", "diamond", "directed", "grid3", "paper"])
def test_memoryless_rules_match_dense_chain(rule, case, paper_doc):
    document, s, t = {
        "triangle": (TRIANGLE, "s", "t"),
        "diamond": (DIAMOND, "s", "t"),
        "directed": (DIRECTED, "a", "s"),
        "grid3": (grid_document(3, 3), "r0c0", "r2c2"),
        "paper": (paper_doc, "B", "D"),
    }[case]
    net, r = engine(document, s, t, rule)
    xi, visits, trav = dense_chain(document, s, t, rule)
    assert_close_dicts(node_dict(net, r.node_xi), xi, 1e-10)
    assert_close_dicts(node_dict(net, r.node_visits), visits, 1e-10)
    assert_close_dicts(arc_dict(net, r.arc_traversals), trav, 1e-10)


def test_grid4_edge_simple_matches_brute_force():
    document = grid_document(4, 4)
    net, r = engine(document, "r0c0", "r3c3", "edge-simple")
    xi, visits, trav, trips = brute_force_simple(document, "r0c0", "r3c3")
    assert trips == 800 == r.trips_enumerated
    assert_close_dicts(node_dict(net, r.node_xi), xi, 2e-12)
    assert_close_dicts(arc_dict(net, r.arc_traversals), trav, 2e-12)


def test_grid5_corner_to_corner_trip_count():
    # the 5x5 grid has 323,632 edge-simple trips corner to corner (the benchmark's case)
    _, r = engine(grid_document(5, 5), "r0c0", "r4c4", "edge-simple")
    assert r.trips_enumerated == 323_632
    assert r.node_xi[0] == 1.0 and r.arc_traversals.sum() > 8  # at least 8 sections a trip


@pytest.mark.parametrize("eps", [1e-3, 1e-2, 5e-2])
def test_eps_bound_is_certified(eps):
    document = grid_document(4, 4)
    net, exact = engine(document, "r0c0", "r3c3", "edge-simple")
    _, pruned = engine(document, "r0c0", "r3c3", "edge-simple", eps=eps)
    assert pruned.bound > 0
    assert pruned.states < exact.states
    inner = slice(1, net.n_nodes - 1)  # origin and destination are 1 by definition
    assert (pruned.node_xi[inner] <= exact.node_xi[inner] + 1e-12).all()
    assert (exact.node_xi[inner] <= pruned.node_xi[inner] + pruned.bound + 1e-12).all()
    assert (pruned.arc_traversals <= exact.arc_traversals + 1e-12).all()
    assert (exact.arc_traversals <= pruned.arc_traversals + pruned.bound + 1e-12).all()


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    seed=st.integers(0, 10_000),
    rule=st.sampled_from(ALL_RULES),
)
def test_random_small_graphs_match_oracles(seed, rule):
    """Random connected graphs with random, partly direction-dependent weights."""
    import numpy as np

    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 7))
    nodes = [(f"v{i}", float(rng.uniform(0, 10)), float(rng.uniform(0, 10))) for i in range(n)]
    nodes[0] = (*nodes[0], "dock")
    nodes[-1] = (*nodes[-1], "dock")
    pairs = {(i, i + 1) for i in range(n - 1)}  # a spanning path keeps it connected
    for _ in range(int(rng.integers(0, n + 2))):
        a, b = sorted(rng.choice(n, 2, replace=False))
        pairs.add((int(a), int(b)))
    edges = []
    for a, b in sorted(pairs):
        e = {"from": f"v{a}", "to": f"v{b}"}
        if rng.random() < 0.4:
            e["weight"] = {"forward": float(rng.uniform(1, 9)), "backward": float(rng.uniform(1, 9))}
        else:
            e["length"] = float(rng.integers(1, 6))  # integer lengths make ties common
        edges.append(e)
    document = doc(nodes, edges, demand=[{"from": "v0", "to": f"v{n - 1}"}])
    net, r = engine(document, "v0", f"v{n - 1}", rule)
    if rule in ("edge-simple", "node-simple"):
        xi, visits, trav, _ = brute_force_simple(document, "v0", f"v{n - 1}", rule)
    else:
        xi, visits, trav = dense_chain(document, "v0", f"v{n - 1}", rule)
    assert_close_dicts(node_dict(net, r.node_xi), xi, 1e-9)
    assert_close_dicts(node_dict(net, r.node_visits), visits, 1e-9)
    assert_close_dicts(arc_dict(net, r.arc_traversals), trav, 1e-9)


@pytest.mark.parametrize("rule", ["no-backtrack", "unrestricted"])
def test_both_block_methods_agree_with_the_dense_oracle(rule):
    from robotraffic.loads.markov import markov_loads

    document = grid_document(6, 5, docks=[(0, 1), (5, 3)])
    net, _ = engine(document, "r0c1", "r5c3", rule)
    xi, visits, trav = dense_chain(document, "r0c1", "r5c3", rule)
    for method in ("levels", "columns"):
        r = markov_loads(net, "r0c1", "r5c3", rule, blocks_method=method, block=7)
        assert_close_dicts(node_dict(net, r.node_xi), xi, 1e-10)
        assert_close_dicts(node_dict(net, r.node_visits), visits, 1e-10)
        assert_close_dicts(arc_dict(net, r.arc_traversals), trav, 1e-10)


def test_two_oneway_sections_in_opposite_directions_are_a_directed_pair():
    # A->B and B->A as separate oneway sections with their own weights: a directed graph
    document = doc(
        [("s", 0, 0, "dock"), ("a", 1, 1), ("t", 2, 0, "dock")],
        [
            {"from": "s", "to": "a", "weight": 1, "oneway": True},
            {"from": "a", "to": "s", "weight": 5, "oneway": True},
            {"from": "a", "to": "t", "weight": 1, "oneway": True},
            {"from": "s", "to": "t", "weight": 3, "oneway": True},
            {"from": "t", "to": "s", "weight": 1, "oneway": True},
        ],
    )
    for rule in ALL_RULES:
        net, r = engine(document, "a", "s", rule)
        if rule in ("edge-simple", "node-simple"):
            xi, visits, trav, _ = brute_force_simple(document, "a", "s", rule)
        else:
            xi, visits, trav = dense_chain(document, "a", "s", rule)
        assert_close_dicts(node_dict(net, r.node_xi), xi, 1e-12)
        assert_close_dicts(arc_dict(net, r.arc_traversals), trav, 1e-12)
    net, r = engine(document, "a", "s", "edge-simple")
    assert node_dict(net, r.node_xi)["t"] == pytest.approx(5 / 7, abs=1e-12)  # as the two-way version
