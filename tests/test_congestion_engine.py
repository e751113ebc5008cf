"""The congestion enumeration engine (loads/_congestion_kernel.py) against the plain-Python
reference it replaced (tests/congestion_reference.py, the code before the engine): the same ξ,
visits, traversals, turns, decisions, looks, waits and state counts on random small networks
with random q — exact path to 1e-12 (in fact bit for bit, which is asserted separately), Monte
Carlo the same draws for a seed — and the fixed point with either engine."""

from __future__ import annotations


import numpy as np
import pytest

import congestion_reference as ref
from helpers import doc
from robotraffic.errors import BudgetExceeded
from robotraffic.generators import hall_document
from robotraffic.loads import _congestion_kernel as kernel
from robotraffic.loads import congestion as cg
from robotraffic.loads.congestion import fixed_point as cg_fixed_point
from robotraffic.loads.congestion import decisions as cg_decisions
from robotraffic.loads.congestion.decisions import _Decisions
from robotraffic.loads.congestion import choice_probabilities, congestion_loads
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.shortest_ways import SswCache


FIELDS_ARRAYS = ("node_xi", "node_visits", "arc_traversals", "waited")
FIELDS_DICTS = ("turns", "decisions", "alt_looks")


def random_network(rng: np.random.Generator, n: int, extra: int) -> dict:
    """n nodes at random positions (irrational lengths), a random spanning tree plus ``extra``
    chords, some single-lane and two-lane sections; demand between two random docks."""
    pos = rng.uniform(0, 40, size=(n, 2))
    nodes = [(f"n{i}", float(pos[i, 0]), float(pos[i, 1])) + (("dock",) if i < 2 else ()) for i in range(n)]
    edges = set()
    for i in range(1, n):
        j = int(rng.integers(0, i))
        edges.add((min(i, j), max(i, j)))
    tries = 0
    while len(edges) < n - 1 + extra and tries < 1000:
        i, j = (int(v) for v in rng.choice(n, 2, replace=False))
        edges.add((min(i, j), max(i, j)))
        tries += 1
    es = []
    for i, j in sorted(edges):
        e = {"from": f"n{i}", "to": f"n{j}"}
        r = rng.random()
        if r < 0.15:
            e["lanes"] = 2
        es.append(e)
    return doc(nodes, es)


def random_q(rng: np.random.Generator, net: RoadNetwork, density: float) -> np.ndarray:
    q = rng.uniform(0, 1, size=(net.n_arcs + 1, net.n_arcs))
    q[rng.random(q.shape) > density] = 0.0
    q[rng.random(q.shape) < 0.02] = 1.0
    return q


def assert_same(new, old, tol: float = 1e-12, bits: bool = True):
    """Every field of two CongestionLoads equal (to ``tol``; ``bits``: identically)."""
    assert new.method == old.method
    assert new.states == old.states and new.trips_enumerated == old.trips_enumerated
    if old.bound is None:
        assert new.bound is None
    else:
        assert abs(new.bound - old.bound) <= tol
    for f in FIELDS_ARRAYS:
        a, b = getattr(new, f), getattr(old, f)
        assert np.allclose(a, b, rtol=0, atol=tol), f
        if bits:
            assert np.array_equal(a, b), f
    for f in FIELDS_DICTS:
        a, b = getattr(new, f), getattr(old, f)
        assert list(a) == list(b), f  # the same keys in the same order
        assert all(abs(a[k] - b[k]) <= tol for k in a), f
        if bits:
            assert a == b, f
    assert list(new.waits) == list(old.waits)
    for key, (c, w) in old.waits.items():
        c2, w2 = new.waits[key]
        assert abs(c - c2) <= tol and (abs(w - w2) <= tol or w == w2), key
        if bits:
            assert (c, w) == (c2, w2)
    assert abs(new.all_busy - old.all_busy) <= tol
    if bits:
        assert new.all_busy == old.all_busy
    for f in ("node_xi_se", "node_visits_se"):
        a, b = getattr(new, f), getattr(old, f)
        assert (a is None) == (b is None)
        if a is not None:
            assert np.array_equal(a, b), f


def _pair(rng, net):
    s, t = (int(v) for v in rng.choice(net.n_nodes, 2, replace=False))
    return net.node_ids[s], net.node_ids[t]


@pytest.mark.parametrize("seed", range(12))
def test_exact_engine_is_the_reference_on_random_networks(seed):
    rng = np.random.default_rng(1000 + seed)
    net = RoadNetwork(parse_scenario(random_network(rng, int(rng.integers(5, 10)), int(rng.integers(2, 7)))))
    for trial in range(4):
        o, d = _pair(rng, net)
        q = random_q(rng, net, density=float(rng.uniform(0.2, 1.0)))
        q_alt = random_q(rng, net, density=0.7) if trial % 2 else None
        hold = rng.uniform(1, 20, size=net.n_arcs) if trial % 3 == 1 else None
        ww = None
        if trial == 3:  # measured outcomes of all-occupied waits for a few (b, a*)
            ww = {(int(b), int(a)): {int(c): float(rng.integers(0, 4)) for c in range(net.n_arcs)}
                  for b, a in zip(rng.integers(-1, net.n_arcs, 20), rng.integers(0, net.n_arcs, 20))}
        kw = dict(q_alt=q_alt, hold_time=hold, wait_weights=ww, first=("shortest", "plan")[trial % 2],
                  eps=(0.0, 1e-4)[seed % 2], method="exact")
        new = congestion_loads(net, o, d, q, cache=SswCache(net), **kw)
        old = ref.reference_congestion_loads(net, o, d, q, cache=SswCache(net), **kw)
        assert_same(new, old)


@pytest.mark.parametrize("numba", ["1", "0"])
def test_exact_engine_is_the_reference_on_a_hall_with_shared_decisions_and_wait_rates(monkeypatch, numba):
    """The fixed point's use: one decisions object per pair kept across q, with wait rates; the
    shortest-way cache sees the same queries."""
    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", numba)
    net = RoadNetwork(parse_scenario(hall_document(3, 3)))
    rng = np.random.default_rng(5)
    m = net.n_arcs
    pairs = [("dock0", "dock5"), ("dock3", "dock1"), ("dock7", "dock2")]
    cache_new, cache_old = SswCache(net), SswCache(net)
    decs_new = [_Decisions(net, cache_new, net.index[d], None, None, np.ones(m), None, "plan") for _, d in pairs]
    decs_old = [ref._Decisions(net, cache_old, net.index[d], None, None, np.ones(m), None, "plan") for _, d in pairs]
    for it in range(4):  # q grows: new states appear in later iterates
        q = random_q(rng, net, density=0.3 * (it + 1)) * 0.25 * (it + 1)
        wr = rng.uniform(0.05, 1.0, size=(m + 1, m))
        for (o, d), dn, do in zip(pairs, decs_new, decs_old):
            for dec in (dn, do):
                dec.q = dec.q_alt = q
                dec.rate = dec.wait_rate = wr
                dec.reset()
            new = congestion_loads(net, o, d, decisions=dn, method="exact", eps=1e-9)
            old = ref.reference_congestion_loads(net, o, d, decisions=do, method="exact", eps=1e-9)
            assert_same(new, old)
    assert cache_new.queries == cache_old.queries  # the same ssw queries (the plan's clear-cut routes are not searched)
    assert cache_new.searches <= cache_old.searches


@pytest.mark.parametrize("numba", ["1", "0"])
def test_engines_take_the_first_sections_own_release_rates(monkeypatch, numba):
    """rate_first / wait_rate_first (the rates of a* as the first section, `_admitted_rates`): both
    engines are the reference, exact and sampled, and without them nothing changes."""
    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", numba)
    net = RoadNetwork(parse_scenario(hall_document(3, 3)))
    rng = np.random.default_rng(8)
    m = net.n_arcs
    pairs = [("dock0", "dock5"), ("dock3", "dock1")]
    q = random_q(rng, net, density=0.8) * 0.9
    wr = rng.uniform(0.05, 1.0, size=(m + 1, m))
    wrf = rng.uniform(0.05, 1.0, size=(m + 1, m))
    for o, d in pairs:
        got = {}
        for label, mod, fn in (("new", cg_decisions, congestion_loads), ("old", ref, ref.reference_congestion_loads)):
            for method in ("exact", "monte-carlo"):
                dec = mod._Decisions(net, SswCache(net), net.index[d], q, q, wr, None, "plan")
                dec.wait_rate = wr
                dec.rate_first = dec.wait_rate_first = wrf
                got[label, method] = fn(net, o, d, decisions=dec, method=method, eps=1e-9, samples=3000, seed=2)
        for method in ("exact", "monte-carlo"):
            assert_same(got["new", method], got["old", method])
        plain = congestion_loads(net, o, d, decisions=_Decisions(net, SswCache(net), net.index[d], q, q, wr, None,
                                                                  "plan"), method="exact", eps=1e-9)
        assert not np.array_equal(plain.node_xi, got["new", "exact"].node_xi)  # the rates of a* do enter


def test_fixed_point_is_the_reference_fixed_point():
    """predict_congestion with the engine and with the reference swapped in: the same iterates (the mean field's:
    the fleet's fluctuation repeats them at two more rates, through the same engine)."""
    sc = parse_scenario(hall_document(3, 3))
    sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={"mode": "open", "arrival_rate": 0.3})})
    net = RoadNetwork(sc)
    new = cg.predict_congestion(sc, net, fluctuation=False)
    saved = cg_fixed_point._Decisions, cg_fixed_point.congestion_loads
    cg_fixed_point._Decisions, cg_fixed_point.congestion_loads = ref._Decisions, ref.reference_congestion_loads
    try:
        old = cg.predict_congestion(sc, net, fluctuation=False)
    finally:
        cg_fixed_point._Decisions, cg_fixed_point.congestion_loads = saved
    assert new.status == old.status == "converged" and new.iterations == old.iterations
    for f in ("q", "hold", "arc_utilisation", "trip_time", "trip_wait", "decision_wait"):
        assert np.array_equal(getattr(new, f), getattr(old, f)), f
    for a, b in zip(new.per_od, old.per_od):
        assert_same(a, b)


def test_state_budget_stops_the_fixed_point_the_same_everywhere():
    net = RoadNetwork(parse_scenario(hall_document(3, 3)))
    q = np.full((net.n_arcs + 1, net.n_arcs), 0.2)
    one = congestion_loads(net, "dock0", "dock5", q, method="exact")
    with cg.state_budget(one.states) as used:
        congestion_loads(net, "dock0", "dock5", q, method="exact")
        assert used[0] == one.states
        with pytest.raises(cg.StateBudgetExceeded):
            congestion_loads(net, "dock0", "dock5", q, method="exact")
    congestion_loads(net, "dock0", "dock5", q, method="exact")  # no budget outside the block


def test_budget_is_the_reference_budget():
    net = RoadNetwork(parse_scenario(hall_document(3, 3)))
    q = np.full((net.n_arcs + 1, net.n_arcs), 0.5)
    old = ref.reference_congestion_loads(net, "dock0", "dock5", q, method="exact")
    budget = old.states - 1
    with pytest.raises(BudgetExceeded):
        ref.reference_congestion_loads(net, "dock0", "dock5", q, method="exact", max_states=budget)
    with pytest.raises(BudgetExceeded):
        congestion_loads(net, "dock0", "dock5", q, method="exact", max_states=budget)
    assert congestion_loads(net, "dock0", "dock5", q, method="exact", max_states=old.states).states == old.states


@pytest.mark.parametrize("n", [2, 3, 4, 5, 7])
def test_vectorised_choice_rule_is_the_scalar_rule_bit_for_bit(n):
    rng = np.random.default_rng(n)
    S = 400
    d = rng.uniform(1, 100, size=(S, n))
    k = rng.integers(0, n, S)
    qf = rng.uniform(0, 1, S)
    qf[rng.random(S) < 0.2] = 0.0
    qo = rng.uniform(0, 1, size=(S, n))
    qo[rng.random((S, n)) < 0.2] = 0.0
    qo[rng.random((S, n)) < 0.1] = 1.0
    w = rng.uniform(0, 3, size=(S, n))
    w[rng.random(S) < 0.1] = 0.0
    p = kernel.decision_probabilities(d, k, qf, qo, w)
    for i in range(S):
        assert np.array_equal(p[i], choice_probabilities(d[i].tolist(), int(k[i]), qf[i], qo[i].tolist(), w[i]))


@pytest.mark.parametrize("n", range(1, 21))
def test_compiled_sum_is_numpys_sum(n):
    rng = np.random.default_rng(50 + n)
    for _ in range(200):
        w = rng.uniform(0, 1, n) * 10.0 ** rng.integers(-4, 4, n)
        assert kernel._np_sum(w, n) == w.sum()


@pytest.mark.parametrize("numba", ["1", "0"])
def test_both_engines_are_the_reference(monkeypatch, numba):
    """ROBOTRAFFIC_NUMBA=0 (numpy per layer) and the compiled kernel give the reference's numbers."""
    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", numba)
    rng = np.random.default_rng(77)
    for _ in range(6):
        net = RoadNetwork(parse_scenario(random_network(rng, int(rng.integers(6, 10)), int(rng.integers(3, 8)))))
        o, d = _pair(rng, net)
        q = random_q(rng, net, density=0.8)
        ww = {(int(b), int(a)): {int(c): float(rng.integers(0, 4)) for c in range(net.n_arcs)}
              for b, a in zip(rng.integers(-1, net.n_arcs, 30), rng.integers(0, net.n_arcs, 30))}
        for kw in (dict(), dict(q_alt=random_q(rng, net, 0.5), wait_weights=ww, first="plan", eps=1e-5)):
            new = congestion_loads(net, o, d, q, method="exact", **kw)
            old = ref.reference_congestion_loads(net, o, d, q, method="exact", **kw)
            assert_same(new, old)


@pytest.mark.parametrize("numba", ["1", "0"])
def test_monte_carlo_draws_the_reference_trips(monkeypatch, numba):
    """The same seed gives the same sampled trips: every count and sum equal to the reference's."""
    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", numba)
    rng = np.random.default_rng(3)
    for trial in range(5):
        net = RoadNetwork(parse_scenario(random_network(rng, int(rng.integers(6, 10)), int(rng.integers(3, 8)))))
        o, d = _pair(rng, net)
        q = random_q(rng, net, density=0.8)
        kw = dict(method="monte-carlo", samples=3000, seed=int(rng.integers(0, 1000)),
                  first=("shortest", "plan")[trial % 2])
        if trial % 2:
            kw.update(q_alt=random_q(rng, net, 0.5), hold_time=rng.uniform(1, 9, net.n_arcs))
        new = congestion_loads(net, o, d, q, **kw)
        old = ref.reference_congestion_loads(net, o, d, q, **kw)
        assert_same(new, old)


def test_auto_switches_to_the_same_monte_carlo_past_the_budget():
    net = RoadNetwork(parse_scenario(hall_document(3, 3)))
    q = np.full((net.n_arcs + 1, net.n_arcs), 0.3)
    kw = dict(method="auto", max_states=40, samples=2000, seed=4)
    new = congestion_loads(net, "dock0", "dock5", q, **kw)
    old = ref.reference_congestion_loads(net, "dock0", "dock5", q, **kw)
    assert new.method == "monte-carlo" and new.note == old.note
    assert_same(new, old)


def test_study_past_the_state_budget_says_so_and_writes_no_congestion_files(tmp_path, capsys, monkeypatch):
    from helpers import run_cli, write_yaml
    from test_congestion_report import ladder

    import importlib

    study_mod = importlib.import_module("robotraffic.study")  # the module (robotraffic.study is the function)
    monkeypatch.setattr(study_mod, "CONGESTION_MAX_STATES", 5)
    code, _, err = run_cli(capsys, "loads", write_yaml(tmp_path, ladder(True)), "--out", tmp_path / "a", "--no-figures")
    assert code == 0, err
    assert not (tmp_path / "a" / "congestion.csv").exists()
    summary = (tmp_path / "a" / "summary.md").read_text()
    assert "not computed: the congestion loads needed more than 5 merged states" in summary
    assert "CONGESTION_MAX_STATES" in summary


def test_a_network_past_the_section_limit_is_not_tried(tmp_path, capsys, monkeypatch):
    """Past study.CONGESTION_MAX_SECTIONS (patched to the ladder's size − 1) neither the fixed point nor
    the measured-q loads are computed — not even started (congestion_loads is never called), so a
    large fleet's report does not pay for them — and the summary says why."""
    import importlib

    from helpers import run_cli, write_yaml
    from test_congestion_report import ladder

    import robotraffic.loads.congestion as cong

    study_mod = importlib.import_module("robotraffic.study")
    doc = ladder(True, duration=3000.0)
    doc["simulation"]["routing"] = "shortest-unless-occupied"
    monkeypatch.setattr(study_mod, "CONGESTION_MAX_SECTIONS", len(doc["network"]["edges"]) - 1)
    calls = []
    real = cong.congestion_loads
    monkeypatch.setattr(cong, "congestion_loads", lambda *a, **k: calls.append(a) or real(*a, **k))
    code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, doc), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    assert [a for a in calls if a[3] is not None or len(a) < 4] == []  # q = None: the shortest-way loads (q = 0)
    assert not (tmp_path / "r" / "congestion.csv").exists()
    assert f"road sections > study.CONGESTION_MAX_SECTIONS={len(doc['network']['edges']) - 1}" in (
        tmp_path / "r" / "summary.md").read_text()
    rows = (tmp_path / "r" / "validation.csv").read_text().splitlines()[1:]
    assert rows and all(r.split(",")[13] == "" for r in rows)  # xi_congestion_measured empty
