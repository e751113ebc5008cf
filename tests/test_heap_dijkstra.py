"""The heap Dijkstra of small networks (heap_dijkstra.py) against scipy's csgraph, the path it replaces.

Both must give the same arrays bit for bit, the predecessors too: which of several equally short
ways a target's tree takes decides which cached answer a shortest-way query gets, so a different
tie order could move a load in its last bits. Graphs full of ties (small integer weights, grids of
equal sections, weights whose float sums differ by order) are the hard cases.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from robotraffic.generators import grid_document
from robotraffic.heap_dijkstra import HEAP_MAX_ARCS, tree_to, use_heap_dijkstra
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario, parse_scenario

sp = pytest.importorskip("scipy.sparse")
csgraph = pytest.importorskip("scipy.sparse.csgraph")

SCENARIOS = sorted((Path(__file__).resolve().parents[1] / "scenarios").glob("*.yaml"))


def _scipy_tree(tail, head, weight, n, target):
    """What RoadNetwork.distances_to(target, predecessors=True) computes: csgraph on the reversed graph."""
    mat = sp.csr_matrix((weight, (head, tail)), shape=(n, n))
    dist, pred = csgraph.dijkstra(mat, directed=True, indices=target, return_predecessors=True)
    return dist, np.where(pred < 0, -1, pred).astype(np.int64)


def _random_arcs(rng):
    """A random digraph without self-loops or repeated arcs; weights from a small set (many ties)."""
    n = int(rng.integers(2, 30))
    pairs = {(int(a), int(b)) for a, b in rng.integers(0, n, (int(rng.integers(1, 4 * n + 1)), 2)) if a != b}
    tail = np.array([p[0] for p in sorted(pairs)], dtype=np.int64)
    head = np.array([p[1] for p in sorted(pairs)], dtype=np.int64)
    palette = ([1.0, 2.0, 3.0], [0.1, 0.2, 0.3, 0.7], [1.0])[int(rng.integers(0, 3))]
    weight = rng.choice(palette, len(tail)).astype(float)
    return tail, head, weight, n


def test_random_digraphs_full_of_ties_give_scipys_arrays_bit_for_bit():
    rng = np.random.default_rng(20261216)
    ties = 0
    for trial in range(2000):
        tail, head, weight, n = _random_arcs(rng)
        target = int(rng.integers(0, n))
        d_ref, p_ref = _scipy_tree(tail, head, weight, n, target)
        d, p = tree_to(tail, head, weight, n, target)
        assert d.dtype == d_ref.dtype and p.dtype == p_ref.dtype
        assert d.tobytes() == d_ref.tobytes(), trial  # bit for bit, inf included
        assert np.array_equal(p, p_ref), trial
        ties += int(len(set(d[np.isfinite(d)].tolist())) < int(np.isfinite(d).sum()))
    assert ties > 1000  # the cases that test the tie order are most of them


def test_grids_of_equal_sections_give_the_same_trees():
    # every corner-to-corner way of a grid is equally short: the tree is decided by the tie order alone
    for rows, cols in ((2, 2), (3, 4), (5, 5), (7, 3), (12, 12)):
        net = RoadNetwork(parse_scenario(grid_document(rows, cols)))
        for target in range(net.n_nodes):
            d_ref, p_ref = _scipy_tree(net.tail, net.head, net.weight, net.n_nodes, target)
            d, p = tree_to(net.tail, net.head, net.weight, net.n_nodes, target)
            assert d.tobytes() == d_ref.tobytes() and np.array_equal(p, p_ref), (rows, cols, target)


def test_float_sums_that_depend_on_the_order_of_addition():
    # 0.1 + 0.2 + 0.3 differs from 0.3 + 0.2 + 0.1 in the last bit: two ways of "equal" length whose
    # float sums differ must be decided like scipy decides them (the smaller right-to-left sum wins)
    rng = np.random.default_rng(7)
    vals = np.array([0.1, 0.2, 0.3, 0.7, 1 / 3, math.pi / 10])
    for trial in range(300):
        rows, cols = int(rng.integers(2, 7)), int(rng.integers(2, 7))
        d = grid_document(rows, cols)
        for e in d["network"]["edges"]:
            e["weight"] = {"forward": float(rng.choice(vals)), "backward": float(rng.choice(vals))}
        net = RoadNetwork(parse_scenario(d))
        target = int(rng.integers(0, net.n_nodes))
        d_ref, p_ref = _scipy_tree(net.tail, net.head, net.weight, net.n_nodes, target)
        dd, p = tree_to(net.tail, net.head, net.weight, net.n_nodes, target)
        assert dd.tobytes() == d_ref.tobytes() and np.array_equal(p, p_ref), trial


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_bundled_scenarios_every_target(path):
    net = RoadNetwork(load_scenario(path))
    for target in range(net.n_nodes):
        d_ref, p_ref = net.distances_to(target, predecessors=True)
        d, p = tree_to(net.tail, net.head, net.weight, net.n_nodes, target)
        assert d.tobytes() == d_ref.tobytes() and np.array_equal(p, p_ref), (path.stem, target)


def test_unreachable_nodes_and_oneway_sections():
    # a -> b -> c oneway, d isolated: to c, a and b have ways, d none; to a, nobody
    tail, head, weight = np.array([0, 1]), np.array([1, 2]), np.array([2.0, 3.0])
    d, p = tree_to(tail, head, weight, 4, 2)
    assert d.tolist() == [5.0, 3.0, 0.0, math.inf] and p.tolist() == [1, 2, -1, -1]
    d, p = tree_to(tail, head, weight, 4, 0)
    assert d.tolist() == [0.0, math.inf, math.inf, math.inf] and p.tolist() == [-1, -1, -1, -1]


def test_the_choice_of_engine_depends_on_size_and_on_what_is_loaded():
    assert use_heap_dijkstra(HEAP_MAX_ARCS) == ("scipy.sparse.csgraph" not in sys.modules)
    assert not use_heap_dijkstra(HEAP_MAX_ARCS + 1)
    code = ("import sys; from robotraffic.heap_dijkstra import use_heap_dijkstra; a = use_heap_dijkstra(80); "
            "import scipy.sparse.csgraph; print(a, use_heap_dijkstra(80))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["True", "False"]


def test_loads_command_on_the_5x5_grid_imports_no_scipy(tmp_path):
    d = grid_document(5, 5)
    d["loads"] = {"rule": "edge-simple", "method": "exact"}
    f = tmp_path / "g.yaml"
    f.write_text(yaml.safe_dump(d))
    code = (f"import sys; from robotraffic.cli import main; rc = main(['loads', {str(f)!r}, '--out', "
            f"{str(tmp_path / 'r')!r}, '--no-figures']); "
            "print(rc, sorted(m for m in sys.modules if m.startswith('scipy')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split("\n")[-2] == "0 []", out  # the rule comparison's chains included
