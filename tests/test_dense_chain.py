"""The dense solve of small absorbing chains (loads/dense_chain.py) against the sparse LU path it
replaces below DENSE_MAX_STATES states, and against closed forms.

The two paths eliminate in different orders, so they agree to rounding, not bit for bit: the
tolerance is 1e-12 relative (I - Q is well conditioned here, κ ≈ 30-40 on the 5 × 5 grid's chains,
so either path is within ~1e-14 of the truth), and zeros must be zeros in both (a state the start
cannot reach, a node no trip visits).
"""

from __future__ import annotations

import numpy as np
import pytest

from robotraffic.generators import grid_document
from robotraffic.loads.dense_chain import DENSE_MAX_STATES, fundamental_matrix, reachable_states
from robotraffic.loads.markov import markov_loads
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario

from helpers import doc

RULES = ("unrestricted", "no-backtrack")


def _same(dense, sparse, rtol=1e-12):
    assert np.array_equal(dense == 0, sparse == 0)  # the same zeros, exactly
    assert np.allclose(dense, sparse, rtol=rtol, atol=1e-15), np.max(np.abs(dense - sparse))


def _compare(net, origin, destination, rule):
    d = markov_loads(net, origin, destination, rule)
    assert d.note == "absorbing Markov chain (dense inverse)" and d.states <= DENSE_MAX_STATES
    for method in ("levels", "columns"):  # a forced block method takes the sparse path
        s = markov_loads(net, origin, destination, rule, blocks_method=method)
        assert s.note == "absorbing Markov chain (sparse LU)" and s.states == d.states
        _same(d.node_xi, s.node_xi)
        _same(d.node_visits, s.node_visits)
        _same(d.arc_traversals, s.arc_traversals)


def test_two_state_chain_closed_form():
    # Q = [[0, p], [q, 0]]: N = (I - Q)^-1 = [[1, p], [q, 1]] / (1 - pq)
    p, q = 0.3, 0.6
    n = fundamental_matrix(2, np.array([0, 1]), np.array([1, 0]), np.array([p, q]))
    assert np.allclose(n, np.array([[1, p], [q, 1]]) / (1 - p * q), rtol=1e-15, atol=0)


def test_symmetric_walk_on_a_path_closed_form():
    # unbiased walk on 0..L absorbed at 0 and L: expected visits to j from i is 2 min(i,j)(L-max(i,j))/L
    L = 12
    rows, cols, probs = [], [], []
    for i in range(1, L):
        for j in (i - 1, i + 1):
            rows.append(i); cols.append(j); probs.append(0.5)
    n = fundamental_matrix(L + 1, np.array(rows), np.array(cols), np.array(probs))
    for i in range(1, L):
        for j in range(1, L):
            want = 2 * min(i, j) * (L - max(i, j)) / L
            assert n[i, j] == pytest.approx(want, rel=1e-13)
    assert reachable_states(L + 1, np.array(rows), np.array(cols), 0).tolist() == [True] + [False] * L
    assert reachable_states(L + 1, np.array(rows), np.array(cols), 3).all()


@pytest.mark.parametrize("rule", RULES)
def test_grids_every_pair_of_docks(rule):
    d = grid_document(5, 5, docks=[(0, 0), (4, 4), (0, 4), (2, 1)])
    net = RoadNetwork(parse_scenario(d))
    docks = [n for n, k in zip(net.node_ids, net.kind) if k == "dock"]
    for a in docks:
        for b in docks:
            if a != b:
                _compare(net, a, b, rule)


@pytest.mark.parametrize("rule", RULES)
def test_random_networks_with_oneway_sections_and_directed_weights(rule):
    rng = np.random.default_rng(11)
    for trial in range(40):
        n = int(rng.integers(3, 16))
        nodes = [(f"v{i}", float(rng.uniform(0, 30)), float(rng.uniform(0, 30))) for i in range(n)]
        nodes[0] = (*nodes[0], "dock")
        nodes[-1] = (*nodes[-1], "dock")
        pairs = {(i, i + 1) for i in range(n - 1)}
        for _ in range(int(rng.integers(0, 2 * n))):
            a, b = sorted(rng.choice(n, 2, replace=False))
            pairs.add((int(a), int(b)))
        edges = []
        for a, b in sorted(pairs):
            e = {"from": f"v{a}", "to": f"v{b}"}
            r = rng.random()
            if r < 0.3:
                e["weight"] = {"forward": float(rng.uniform(1, 9)), "backward": float(rng.uniform(1, 9))}
            elif r < 0.4 and (a, b) not in {(i, i + 1) for i in range(n - 1)}:
                e["oneway"] = True  # off the spanning path, so every node still reaches the destination
            else:
                e["length"] = float(rng.integers(1, 6))  # ties
            edges.append(e)
        net = RoadNetwork(parse_scenario(doc(nodes, edges, demand=[{"from": "v0", "to": f"v{n - 1}"}])))
        _compare(net, "v0", f"v{n - 1}", rule)
        _compare(net, f"v{n - 1}", "v0", rule)


def test_chains_above_the_limit_take_the_sparse_path():
    net = RoadNetwork(parse_scenario(grid_document(10, 10)))  # no-backtrack: 360 arc states + the start
    r = markov_loads(net, "r0c0", "r9c9", "no-backtrack")
    assert r.states > DENSE_MAX_STATES and r.note == "absorbing Markov chain (sparse LU)"
    small = markov_loads(net, "r0c0", "r9c9", "unrestricted")  # 100 node states
    assert small.states <= DENSE_MAX_STATES and small.note == "absorbing Markov chain (dense inverse)"
