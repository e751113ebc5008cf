"""The study pipeline (compute once, render after): each (rule, pair) computed once, report/ only renders,
the report unchanged against an independent recomputation, and the vectorised validation statistics."""

from __future__ import annotations

import ast
import importlib
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import yaml

import robotraffic
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "scenarios" / "paper-two-docks.yaml"
REPORT = ROOT / "src" / "robotraffic" / "report"

study_mod = importlib.import_module("robotraffic.study")  # the module (robotraffic.study is the function)


def _fleet_two_docks(duration: float = 2400.0):
    """Paper Fig. 3 network in fleet mode: loaded trips A→C and empty trips C→A (a pair the demand lacks)."""
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"mode": "fleet", "duration": duration, "fleet": {"robots": 3, "backlog": True}, "dwell": 5.0}
    return parse_scenario(d)


@pytest.fixture
def counted(monkeypatch):
    """Count every pair computation: od_loads is the one entry to the engines (analytic_loads calls it too)."""
    import robotraffic.loads as loads

    calls: Counter = Counter()
    real = loads.od_loads

    def counting(net, origin, destination, *, rule, **kw):
        calls[(rule, origin, destination)] += 1
        return real(net, origin, destination, rule=rule, **kw)

    monkeypatch.setattr(loads, "od_loads", counting)
    return calls


def test_each_rule_and_pair_is_computed_once(counted, tmp_path):
    sc = _fleet_two_docks()
    cache = study_mod.LoadsCache()
    st = robotraffic.study(sc, cache=cache)
    # the scenario's rule for the demand pair, the empty-trip pair for validation, three more rules for the
    # summary's rule comparison: each exactly once
    assert st.validation.pairs == 2, "both pairs must have enough trips for the test to mean something"
    assert counted[("edge-simple", "C", "A")] == 1
    assert set(counted) == {("edge-simple", "A", "C"), ("edge-simple", "C", "A"),
                            ("node-simple", "A", "C"), ("no-backtrack", "A", "C"), ("unrestricted", "A", "C")}
    assert all(v == 1 for v in counted.values()), counted
    assert cache.computed == 5 and len(cache) == 5
    before = dict(counted)
    robotraffic.write_report(tmp_path / "r", st, figures=False)  # renders: computes no load
    assert dict(counted) == before
    # a second study of the same network and parameters is answered from the cache
    st2 = robotraffic.study(sc, RoadNetwork(sc), simulation=False, cache=cache)
    assert dict(counted) == before and cache.hits >= 4
    assert np.array_equal(st2.loads.node_xi, st.loads.node_xi)


def test_cache_key_separates_networks_rules_and_random_streams():
    sc = _fleet_two_docks()
    net = RoadNetwork(sc)
    d = yaml.safe_load(PAPER.read_text())
    d["network"]["edges"][0]["weight"] = 99.0  # another network: another hash
    other = RoadNetwork(parse_scenario(d))
    assert study_mod.network_key(net) == study_mod.network_key(RoadNetwork(sc))
    assert study_mod.network_key(net) != study_mod.network_key(other)
    p = study_mod.LoadsParams.of(sc)
    key = study_mod.LoadsCache.key
    ss = np.random.SeedSequence(1).spawn(2)
    assert key(net, "edge-simple", p, "A", "C", ss[0]) == key(net, "edge-simple", p, "A", "C", ss[1])  # exact
    mc = study_mod.LoadsParams(method="monte-carlo")
    assert key(net, "edge-simple", mc, "A", "C", ss[0]) != key(net, "edge-simple", mc, "A", "C", ss[1])
    assert key(net, "edge-simple", p, "A", "C", 0) != key(net, "node-simple", p, "A", "C", 0)
    auto = study_mod.LoadsParams(method="auto")  # auto may fall back to Monte Carlo under a simple rule ...
    assert key(net, "edge-simple", auto, "A", "C", ss[0]) != key(net, "edge-simple", auto, "A", "C", ss[1])
    # ... never under a memoryless one
    assert key(net, "no-backtrack", auto, "A", "C", ss[0]) == key(net, "no-backtrack", auto, "A", "C", ss[1])


def test_report_equals_an_independent_recomputation(tmp_path):
    """The pipeline's report against one built from the engines called directly: analytic_loads per rule
    (its own loop over the pairs), validate with its own od_loads for the empty trips, planning's
    critical_points; rendered by the same writer, every CSV and the summary byte for byte."""
    from robotraffic.loads import analytic_loads
    from robotraffic.planning import critical_points
    from robotraffic.sim import simulate
    from robotraffic.validation import validate

    sc = _fleet_two_docks(1200.0)
    st = robotraffic.study(sc, cache=study_mod.LoadsCache())
    net = RoadNetwork(sc)
    loads = analytic_loads(sc, net)
    runs = simulate(sc, net)
    # the congestion models of validation.csv and congestion.csv, each from its own module
    from robotraffic.loads.congestion import congestion_loads, measured_q, predict_congestion, shortest_way_loads

    pred = predict_congestion(sc, net)
    first = "plan" if sc.simulation.traffic_control == "avoid-deadlocks" else "shortest"
    mq = measured_q(net, runs)
    by_pair = {}
    for od in pred.per_od:
        by_pair.setdefault((od.origin, od.destination), od)
    models = {
        "shortest": lambda o, d: shortest_way_loads(net, o, d, first=first),
        "congestion": lambda o, d: by_pair.get((o, d)) if pred.status == "converged" else None,
        "congestion (measured q)": lambda o, d: congestion_loads(net, o, d, mq.q, q_alt=mq.q_alt,
                                                                 wait_weights=mq.wait_weights, first=first,
                                                                 seed=sc.seed),
    }
    sw = [shortest_way_loads(net, o, d, first=first) for o, d, _ in sc.od_pairs()]
    shortest_totals = (sum(s * od.node_xi for (_, _, s), od in zip(sc.od_pairs(), sw)),
                       sum(s * od.arc_traversals for (_, _, s), od in zip(sc.od_pairs(), sw)))
    ref = study_mod.Study(
        sc, net, loads, runs=runs, validation=validate(sc, net, runs, loads, models=models),
        critical=critical_points(sc, net, loads),
        rule_loads={r: loads if r == loads.rule else analytic_loads(sc, net, rule=r) for r in study_mod.RULES},
        congestion=pred, congestion_shortest=shortest_totals,
    )
    a = robotraffic.write_report(tmp_path / "pipeline", st, figures=False)
    b = robotraffic.write_report(tmp_path / "reference", ref, figures=False)
    names = sorted(p.name for p in a.iterdir() if p.suffix in (".csv", ".md", ".graphml", ".yaml"))
    assert "validation.csv" in names and "critical_points.csv" in names and "summary.md" in names
    assert names == sorted(p.name for p in b.iterdir() if p.suffix in (".csv", ".md", ".graphml", ".yaml"))
    for n in names:
        assert (a / n).read_bytes() == (b / n).read_bytes(), n
    assert "## Where the load concentrates, rule by rule" in (a / "summary.md").read_text()


# names whose use means computing loads, runs, validation, studies or plans (report/ must only render)
_ENGINES = {
    "analytic_loads", "od_loads", "exact_simple_loads", "markov_loads", "monte_carlo_loads", "scenario_loads",
    "rule_loads", "validate", "critical_points", "section_risks", "plan_landmarks", "binding_speed_limits",
    "fleet_objective", "simulate", "run_replications", "FleetSimulation", "run_studies", "PathStudy",
    "speed_limit", "map_matrix", "study", "LoadsCache",
}
_ENGINE_MODULES = ("loads.exact", "loads.markov", "loads.montecarlo", "loads.kernel", "sim.engine", "study")


@pytest.mark.parametrize("path", sorted(REPORT.glob("*.py")), ids=lambda p: p.name)
def test_report_modules_compute_nothing(path):
    """AST check: no module under report/ imports an engine, calls one or builds a network; only records,
    constants and pure renderers are imported (``section_loads`` sums arc traversals per section,
    ``speed_overlay`` reads the rows' text)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    bad = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            if any(mod == m or mod.startswith(m + ".") for m in _ENGINE_MODULES):
                bad.append(f"from {'.' * node.level}{mod} import ...")
            bad += [f"from {mod} import {a.name}" for a in node.names if a.name in _ENGINES]
        elif isinstance(node, ast.Import):
            bad += [a.name for a in node.names if a.name.startswith("robotraffic")]
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
            if name in _ENGINES or name == "RoadNetwork":
                bad.append(f"call {name}() at line {node.lineno}")
    assert not bad, f"{path.name} computes instead of rendering: {bad}"


def test_the_ast_check_catches_what_it_forbids(tmp_path):
    """The check above can fail: the code the report had before the pipeline is caught."""
    old = ("def rule_comparison(scenario, net):\n    from ..loads import analytic_loads\n"
           "    return analytic_loads(scenario, net, rule='node-simple')\n")
    f = tmp_path / "old.py"
    f.write_text(old)
    with pytest.raises(AssertionError, match="analytic_loads"):
        test_report_modules_compute_nothing(f)


def test_study_stays_the_function_after_importing_the_module():
    importlib.import_module("robotraffic.study")
    assert callable(robotraffic.study) and robotraffic.study is study_mod.study
    from robotraffic import api

    assert api.study is study_mod.study and api.Study is study_mod.Study


# ----------------------------------------------------------------------------- validation, vectorised


def test_binomial_p_values_equal_binomtest_row_by_row():
    """Bit for bit the numbers of scipy.stats.binomtest (the scalar reference), both tails, the mode,
    the degenerate p = 0 and p = 1, k = np exactly, and large n."""
    from robotraffic.validation import binomial_p_value, binomial_p_values

    rng = np.random.default_rng(5)
    m = 1500
    n = rng.integers(1, 4000, m)
    p = rng.random(m) ** 2
    p[:40], p[40:80] = 0.0, 1.0
    p[80:200] = rng.integers(1, 4, 120) / 4
    k = rng.binomial(n, np.clip(p * rng.uniform(0.6, 1.4, m), 0, 1))
    k[200:260] = np.round(p[200:260] * n[200:260])  # at the mean
    k[260:300] = n[260:300]
    k[300:340] = 0
    got = binomial_p_values(k, n, p)
    want = np.array([binomial_p_value(int(a), int(b), float(c)) for a, b, c in zip(k, n, p)])
    assert np.array_equal(got, want)
    assert got.min() < 1e-6 and (got == 1.0).any()  # both ends exercised


def test_wilson_intervals_equal_the_scalar_form():
    from robotraffic.validation import wilson_interval, wilson_intervals

    rng = np.random.default_rng(6)
    n = rng.integers(1, 5000, 500)
    k = rng.integers(0, n + 1)
    lo, hi = wilson_intervals(k, n)
    ref = np.array([wilson_interval(int(a), int(b)) for a, b in zip(k, n)])
    assert np.array_equal(lo, ref[:, 0]) and np.array_equal(hi, ref[:, 1])


def test_validation_table_has_one_array_per_column():
    from robotraffic.validation import VALIDATION_COLUMNS, validation_table

    t = validation_table([("A", "C")] * 3, ["node"] * 3, ["x", "y", "z"], np.array([0.5, 0.2, 0.0]),
                         np.array([15, 7, 0]), np.array([30, 30, 30]))
    assert list(t) == VALIDATION_COLUMNS
    assert all(len(v) == 3 for v in t.values())
    assert t["p_value"][0] == 1.0 and t["agree"].tolist() == [True, True, True]


def test_csv_writer_formats_every_cell_as_fmt(tmp_path):
    """write_csv's per-type fast path against fmt itself, cell by cell (NaN, ±0, ±inf, numpy scalars, bools)."""
    import csv
    import math

    from robotraffic.report.csvio import fmt, write_csv

    cells = [0.0, -0.0, 5e-324, -1e-5, math.nan, math.inf, -math.inf, np.float64(-0.0), np.float64(1 / 3),
             np.float32(0.1), np.float16(0.5), 7, np.int64(-3), np.int32(2), True, False, np.bool_(False), None,
             "a, b", 123456789012.5, np.nan]
    write_csv(tmp_path / "t.csv", [f"c{i}" for i in range(len(cells))], [cells, cells[::-1]])
    rows = list(csv.reader((tmp_path / "t.csv").open(newline="")))
    assert rows[1] == [fmt(v) for v in cells] and rows[2] == [fmt(v) for v in cells[::-1]]
    assert rows[1][1] == "0" and rows[1][4] == "" and rows[1][5] == "inf" and rows[1][14] == "true"


def test_overlapped_stages_give_the_same_report(tmp_path, counted):
    """Loads, rule comparison and critical points computed in a helper process during the simulation: the
    same report byte for byte as in sequence; the parent computes only the empty-trip pair (validation)."""
    sc = _fleet_two_docks(900.0)
    serial = robotraffic.study(sc, cache=study_mod.LoadsCache(), overlap=False)
    counted.clear()
    cache = study_mod.LoadsCache()
    both = robotraffic.study(sc, cache=cache, overlap=True)
    assert set(counted) <= {("edge-simple", "C", "A")}  # the helper's pairs are not computed here again
    assert "waiting for the analytic stages" in both.timings and "planning" in both.timings
    a = robotraffic.write_report(tmp_path / "serial", serial, figures=False)
    b = robotraffic.write_report(tmp_path / "overlap", both, figures=False)
    names = sorted(p.name for p in a.iterdir() if p.suffix in (".csv", ".md", ".graphml", ".yaml"))
    assert names == sorted(p.name for p in b.iterdir() if p.suffix in (".csv", ".md", ".graphml", ".yaml"))
    for n in names:
        assert (a / n).read_bytes() == (b / n).read_bytes(), n
    # the helper's pairs are in the parent's cache: asking again computes nothing
    robotraffic.study(sc, simulation=False, cache=cache)
    assert set(counted) <= {("edge-simple", "C", "A")}


def test_a_budget_exceeded_beside_the_simulation_names_loads():
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": 600}
    d["limits"] = {"max_states": 3}
    with pytest.raises(robotraffic.BudgetExceeded) as info:
        robotraffic.study(parse_scenario(d), cache=study_mod.LoadsCache(), overlap=True)
    assert info.value.field == "loads"


def test_overlap_with_a_process_pool_for_the_replications(tmp_path):
    """The helper beside two replication workers: the same CSVs as everything in sequence in one process."""
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"mode": "fleet", "duration": 600.0, "fleet": {"robots": 3, "backlog": True}, "replications": 2}
    sc = parse_scenario(d)
    a = robotraffic.write_report(tmp_path / "a", robotraffic.study(sc, overlap=False), figures=False)
    b = robotraffic.write_report(tmp_path / "b", robotraffic.study(sc, workers=2, overlap=True), figures=False)
    names = sorted(p.name for p in a.glob("*.csv"))
    assert "trips.csv" in names and names == sorted(p.name for p in b.glob("*.csv"))
    for n in names:
        assert (a / n).read_bytes() == (b / n).read_bytes(), n


def test_cache_stays_bounded_and_recomputes_what_it_dropped(counted):
    sc = _fleet_two_docks()
    net = RoadNetwork(sc)
    cache = study_mod.LoadsCache(max_entries=2)
    p = study_mod.LoadsParams.of(sc)
    for rule in ("edge-simple", "node-simple", "no-backtrack"):
        cache.pair(net, rule, p, "A", "C")
    assert len(cache) == 2 and cache.computed == 3
    cache.pair(net, "no-backtrack", p, "A", "C")  # kept: a hit
    cache.pair(net, "edge-simple", p, "A", "C")  # dropped first: computed again
    assert cache.hits == 1 and counted[("edge-simple", "A", "C")] == 2
