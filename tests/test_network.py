"""Shortest ways: Dijkstra (networkx) and the paper's Ford algorithm must agree."""

import math

import networkx as nx
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from helpers import doc
from robotraffic.network import RoadNetwork, dijkstra_distances
from robotraffic.scenario import parse_scenario


@st.composite
def random_network(draw):
    n = draw(st.integers(2, 9))
    nodes = [(f"n{i}", float(i), float(draw(st.integers(0, 5)))) for i in range(n)]
    pairs = draw(st.sets(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)).filter(lambda p: p[0] < p[1]), min_size=1, max_size=20))
    edges = []
    for a, b in sorted(pairs):
        e = {"from": f"n{a}", "to": f"n{b}", "weight": {"forward": draw(st.integers(1, 9)), "backward": draw(st.integers(1, 9))}}
        if draw(st.booleans()) and draw(st.booleans()):
            e = {"from": f"n{a}", "to": f"n{b}", "weight": draw(st.integers(1, 9)), "oneway": True}
        edges.append(e)
    return doc(nodes, edges, demand=None)


@settings(max_examples=60, deadline=None)
@given(random_network(), st.data())
def test_dijkstra_and_ford_agree(document, data):
    document["network"]["nodes"][0] = {**document["network"]["nodes"][0], "kind": "dock"}
    document["network"]["nodes"][1] = {**document["network"]["nodes"][1], "kind": "dock"}
    document["demand"] = []
    sc = parse_scenario(document) if _reach(document) else None
    if sc is None:
        return
    net = RoadNetwork(sc)
    s = data.draw(st.sampled_from(net.node_ids))
    t = data.draw(st.sampled_from(net.node_ids))
    avoid = data.draw(st.sets(st.sampled_from([x.id for x in net.sections]), max_size=3))
    d1, p1 = net.shortest_way(s, t, method="dijkstra", avoid_sections=avoid)
    d2, p2 = net.shortest_way(s, t, method="ford", avoid_sections=avoid)
    assert (math.isinf(d1) and math.isinf(d2)) or math.isclose(d1, d2, rel_tol=1e-12)
    if p2:
        w = sum(net.graph[a][b]["weight"] for a, b in zip(p2, p2[1:]))
        assert math.isclose(w, d2, rel_tol=1e-12) and p2[0] == s and p2[-1] == t
    # the vectorised distances-to-target agree with a plain heap Dijkstra on the reversed arcs
    rev = [np.flatnonzero(net.head == u) for u in range(net.n_nodes)]
    ref = dijkstra_distances(rev, net.tail, net.weight, net.index[t])
    assert np.allclose(net.distances_to(net.index[t]), ref, rtol=1e-12, equal_nan=False)


def _reach(document):
    g = nx.DiGraph()
    for e in document["network"]["edges"]:
        g.add_edge(e["from"], e["to"])
        if not e.get("oneway"):
            g.add_edge(e["to"], e["from"])
    return "n0" in g and "n1" in g and nx.has_path(g, "n0", "n1") and nx.has_path(g, "n1", "n0")


def test_direction_dependent_weights_and_oneway():
    sc = parse_scenario(doc(
        [("a", 0, 0, "dock"), ("b", 3, 0, "dock"), ("c", 1, 1)],
        [
            {"from": "a", "to": "b", "weight": {"forward": 10, "backward": 2}},
            {"from": "a", "to": "c", "oneway": True, "weight": 1},
            {"from": "c", "to": "b", "weight": 1},
        ],
    ))
    net = RoadNetwork(sc)
    assert net.shortest_way("a", "b") == (2.0, ["a", "c", "b"])
    assert net.shortest_way("b", "a") == (2.0, ["b", "a"])
    assert net.shortest_way("a", "b", avoid_sections={"a-c"}) == (10.0, ["a", "b"])
    assert net.shortest_way("a", "b", avoid_nodes={"c"}) == (10.0, ["a", "b"])
    assert net.n_arcs == 5  # the oneway section has one arc
    assert math.isclose(net.sections[0].length, 3.0)
