"""What ``robotraffic loads`` no longer imports, and that the replacements give the same results.

* network.graphml is written directly (xml.etree) instead of through networkx: the bytes are
  compared with ``networkx.write_graphml`` of the same DiGraph (the independent reference);
* the scenario's reachability checks are a breadth-first search instead of networkx: compared
  with ``networkx.has_path`` / ``descendants`` on random digraphs.
"""

import subprocess
import sys

import numpy as np
import pytest

from robotraffic.interchange.graphml import _write_graphml


def _random_graph(rng):
    n = int(rng.integers(1, 12))
    ids = [f"N{i}" if rng.random() < 0.8 else f"n-{i}" for i in range(n)]
    choices = [lambda: float(rng.normal()), lambda: int(rng.integers(-5, 100)), lambda: bool(rng.random() < 0.5),
               lambda: str(rng.choice(["dock", "crossing", "a b", "x<y&z"])), lambda: float(rng.choice([0.0, 1e-300, 1e17]))]
    names = ["x", "y", "kind", "xi", "capacity", "busy_fraction", "weight"]
    nodes = {}
    for nid in ids:
        attrs = {}
        for k in rng.permutation(names)[: int(rng.integers(0, len(names) + 1))]:
            attrs[str(k)] = choices[int(rng.integers(0, len(choices)))]()
        nodes[nid] = attrs
    edges = []
    for _ in range(int(rng.integers(0, 3 * n + 1))):
        u, v = ids[int(rng.integers(0, n))], ids[int(rng.integers(0, n))]
        attrs = {}
        for k in rng.permutation(names + ["id", "length", "oneway"])[: int(rng.integers(0, 6))]:
            attrs[str(k)] = choices[int(rng.integers(0, len(choices)))]()
        edges.append((u, v, attrs))
    return nodes, edges


def test_direct_graphml_writer_gives_networkx_bytes(tmp_path):
    nx = pytest.importorskip("networkx")
    rng = np.random.default_rng(4)
    for trial in range(150):
        nodes, edges = _random_graph(rng)
        g = nx.DiGraph()
        adj = {}
        for nid, attrs in nodes.items():
            g.add_node(nid, **attrs)
            adj[nid] = {}
        for u, v, attrs in edges:  # repeated (u, v): DiGraph merges, so does the direct writer's caller
            g.add_edge(u, v, **attrs)
            adj[u].setdefault(v, {}).update(attrs)
        graph = {"name": f"hall {trial}"} if trial % 2 else None  # the scenario's name, as export writes it
        if graph:
            g.graph.update(graph)
        nx.write_graphml(g, tmp_path / "nx.graphml")
        _write_graphml(tmp_path / "direct.graphml", nodes, [(u, v, a) for u, nb in adj.items() for v, a in nb.items()],
                       graph)
        assert (tmp_path / "direct.graphml").read_bytes() == (tmp_path / "nx.graphml").read_bytes(), trial


def test_reachability_check_agrees_with_networkx():
    nx = pytest.importorskip("networkx")
    from robotraffic.scenario import _reach

    rng = np.random.default_rng(8)
    for _ in range(200):
        n = int(rng.integers(1, 15))
        g = nx.DiGraph()
        g.add_nodes_from(str(i) for i in range(n))
        succ = {str(i): [] for i in range(n)}
        for _ in range(int(rng.integers(0, 2 * n + 1))):
            a, b = str(rng.integers(0, n)), str(rng.integers(0, n))
            g.add_edge(a, b)
            succ[a].append(b)
        for a in succ:
            assert _reach(succ, a) == nx.descendants(g, a) | {a}


def test_unreachable_demand_is_still_one_line(tmp_path, capsys):
    from helpers import doc

    from robotraffic.errors import ScenarioError
    from robotraffic.scenario import parse_scenario

    d = doc([("A", 0, 0, "dock"), ("B", 10, 0), ("C", 20, 0, "dock")],
            [{"from": "A", "to": "B", "oneway": True}, {"from": "C", "to": "B", "oneway": True}],
            demand=[{"from": "A", "to": "C"}])
    with pytest.raises(ScenarioError, match="'C' cannot be reached from 'A'"):
        parse_scenario(d)


def test_the_loads_command_imports_neither_networkx_nor_matplotlib(tmp_path):
    import yaml

    from robotraffic.generators import grid_document

    d = grid_document(3, 3)
    d["loads"] = {"rule": "edge-simple", "method": "exact"}
    f = tmp_path / "g.yaml"
    f.write_text(yaml.safe_dump(d, sort_keys=False))
    code = ("import sys, runpy; sys.argv = ['robotraffic', 'loads', sys.argv[1], '--out', sys.argv[2], '--no-figures'];"
            "\ntry:\n    runpy.run_module('robotraffic.cli', run_name='__main__')\nexcept SystemExit:\n    pass\n"
            "print('MODULES:' + ' '.join(sorted(m for m in sys.modules if m.split('.')[0] in ('networkx', 'matplotlib', 'pandas'))))")
    out = subprocess.run([sys.executable, "-c", code, str(f), str(tmp_path / "out")], capture_output=True, text=True,
                         check=True)
    assert (tmp_path / "out" / "network.graphml").exists()
    assert out.stdout.splitlines()[-1] == "MODULES:", out.stdout


@pytest.mark.parametrize("rule", ["edge-simple", "node-simple"])
def test_batched_ford_equals_dijkstra_bit_for_bit(rule):
    """batch_ssw (blocked arcs as weight inf, Gauss-Seidel sweeps) against scipy's Dijkstra on the
    network without the blocked sections: the same floats (both are the least fixed point of
    D[v] = l(e) + D[w]), on random weights and random blocked sets."""
    from robotraffic.generators import grid_document
    from robotraffic.loads.kernel import batch_ssw, rule_arrays
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario

    rng = np.random.default_rng(21 if rule == "edge-simple" else 22)
    for trial in range(6):
        d = grid_document(4 + trial % 3, 5)
        for e in d["network"]["edges"]:
            e["weight"] = {"forward": float(rng.uniform(0.3, 3.0)), "backward": float(rng.uniform(0.3, 3.0))}
        net = RoadNetwork(parse_scenario(d))
        target = int(rng.integers(0, net.n_nodes))
        ra = rule_arrays(net, rule, target)
        nbits = net.n_sections if rule == "edge-simple" else net.n_nodes
        c = 400
        masks = np.zeros((c, ra.words), dtype=np.uint64)
        blocked_sets = []
        for i in range(c):
            bits = rng.choice(nbits, size=int(rng.integers(0, max(2, nbits // 3))), replace=False)
            bits = [b for b in bits if rule == "edge-simple" or b != target]
            for b in bits:
                masks[i, b // 64] |= np.uint64(1) << np.uint64(b % 64)
            blocked_sets.append(bits)
        sources = rng.integers(0, net.n_nodes, c)
        got = batch_ssw(ra, masks, sources)
        for i in range(c):
            if rule == "edge-simple":
                want = net.distances_to(target, blocked_sets[i])[sources[i]]
            else:  # arcs into a blocked node are blocked: hide every section at it
                secs = [s.index for s in net.sections if s.u in blocked_sets[i] or s.v in blocked_sets[i]]
                want = net.distances_to(target, secs)[sources[i]] if sources[i] not in blocked_sets[i] else None
                if want is None:
                    continue
            assert got[i] == want, (trial, i)


def test_work_estimate_dijkstra_takes_networkx_ways_ties_included():
    nx = pytest.importorskip("networkx")
    from robotraffic.cli import dijkstra_paths

    rng = np.random.default_rng(31)
    for _ in range(300):
        n = int(rng.integers(2, 14))
        g = nx.DiGraph()
        succ: dict = {}
        for _ in range(int(rng.integers(1, 4 * n))):
            a, b = str(rng.integers(0, n)), str(rng.integers(0, n))
            w = float(rng.integers(1, 4))  # small integers: many equal ways
            g.add_edge(a, b, weight=w)
            succ.setdefault(a, {}).setdefault(b, {}).update(weight=w)
            succ.setdefault(b, {})
        for src in list(g.nodes):
            assert dijkstra_paths(succ, src) == nx.single_source_dijkstra_path(g, src, weight="weight")


def test_the_run_command_estimate_imports_no_networkx():
    code = ("import sys; from robotraffic.generators import grid_document; from robotraffic.scenario import "
            "parse_scenario; from robotraffic.cli import work_estimate; sc = parse_scenario(grid_document(3, 4)); "
            "print(work_estimate(sc)[0] > 0, 'networkx' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["True", "False"]
