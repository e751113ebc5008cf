"""``method: auto`` within ``limits.loads_seconds``: the early projection of the state count, the
Monte Carlo precision target (``loads.se_target``) and the up-front estimate (docs/loads.md,
"Auto's time budget").

* the projection is the closed form of docs/loads.md on hand-made layers, and never gives up a
  pair that finishes within the limit (the 5 × 5 grid's exact state count, measured by
  ``method: exact``, given as the limit: auto stays exact with the same ξ);
* on a layout far beyond the limit (6 × 6 grid corner to corner, > 3 million states) auto gives
  up after a few thousand states;
* precision stopping: the largest node-ξ standard error is at most the target, the stop falls on
  the first 1000-trip check that meets it (the check before did not), the stopped estimates are
  byte for byte those of a fixed run of that many trips, and they agree with exact ξ on the 5 × 5
  grid within 4 standard errors (σ̂/√N per node; target σ = 0.01, so 4σ ≤ 0.04), on both kernel paths;
* the command line: a tiny ``limits.loads_seconds`` is refused before any work (exit 2, one line
  naming the limit, no report folder), ``check`` prints the estimate, the same seed gives the same bytes.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from helpers import ONE_LINE, run_cli, write_yaml
from robotraffic.generators import grid_document, grid_node_id
from robotraffic.loads import od_loads
from robotraffic.loads.budget import (
    CHECK_EVERY, PROJECTION_LAYERS, PROJECTION_MARGIN, StatesProjected, estimate_loads, extrapolated_states,
    projected_states,
    trips_for_target,
)
from robotraffic.loads.exact import exact_simple_loads
from robotraffic.loads.montecarlo import monte_carlo_loads, node_xi_max_se
from robotraffic.loads.trips import use_numba
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario

CORNER = (grid_node_id(0, 0), grid_node_id(4, 4))


@pytest.fixture(scope="module")
def grid5():
    return RoadNetwork(parse_scenario(grid_document(5, 5)))


@pytest.fixture(scope="module")
def exact5(grid5):
    return od_loads(grid5, *CORNER, rule="edge-simple", method="exact")


# ------------------------------------------------------------------ projection


def test_projection_closed_form_on_hand_made_layers():
    # too few states or layers: no projection, the count so far
    assert projected_states([1, 2, 4]) == 7
    assert projected_states([1, 3, 9, 27, 81, 243]) == 364  # < PROJECTION_MIN_STATES states
    # doubling layers: g = sqrt(L_k / L_{k-2}) = 2, P = C + L (2 + 4 + ... + 2^J)
    layers = [2 ** k for k in range(12)]
    c, last = sum(layers), layers[-1]
    assert projected_states(layers) == pytest.approx(c + last * sum(2 ** j for j in range(1, PROJECTION_LAYERS + 1)))
    # slow growth (near the peak of the bell): no projection
    flat = [1000, 1300, 1600, 1900]
    assert projected_states(flat) == sum(flat)


def test_extrapolation_of_a_stopped_enumeration_is_within_a_factor_of_the_final_count(grid5, exact5):
    """The estimate's extrapolation from the first 20,000 states of the 5 × 5 grid corner to corner
    against the final count measured by method exact (docs/loads.md: within a factor 2.1 there)."""
    from robotraffic.errors import BudgetExceeded

    with pytest.raises(BudgetExceeded) as info:
        exact_simple_loads(grid5, *CORNER, "edge-simple", max_states=20_000)
    assert sum(info.value.layers) == info.value.states > 20_000
    ratio = extrapolated_states(info.value.layers) / exact5.states
    assert 1 / 2.5 < ratio < 2.5, ratio
    assert extrapolated_states([1, 2, 4, 8]) == 15  # fewer than seven layers: the states so far
    assert extrapolated_states([2 ** k for k in range(12)]) == math.inf  # growth does not fall


def test_auto_stays_exact_when_the_states_fit_the_limit(grid5, exact5):
    """The limit set to the pair's own exact state count (measured by method exact): the projection
    must not give up, so auto returns the exact enumeration itself."""
    res = od_loads(grid5, *CORNER, rule="edge-simple", method="auto", auto_exact_states=exact5.states,
                   samples=2000)
    assert res.method == "exact" and res.states == exact5.states
    assert np.array_equal(res.node_xi, exact5.node_xi) and np.array_equal(res.arc_traversals, exact5.arc_traversals)
    # and with a limit below the count auto samples (the limit is respected, by projection or by count)
    res = od_loads(grid5, *CORNER, rule="edge-simple", method="auto", auto_exact_states=exact5.states // 10,
                   samples=2000, se_target=0.0)
    assert res.method == "monte-carlo" and res.trips_enumerated == 2000


def test_auto_gives_up_early_far_above_the_limit():
    """6 × 6 grid corner to corner: more than limits.max_states = 3,000,000 states (docs/loads.md);
    with the default auto limit of 400,000 the projection gives up after a few thousand."""
    net = RoadNetwork(parse_scenario(grid_document(6, 6)))
    a, b = grid_node_id(0, 0), grid_node_id(5, 5)
    with pytest.raises(StatesProjected) as info:
        exact_simple_loads(net, a, b, "edge-simple", max_states=400_000, project_over=400_000)
    assert info.value.states < 40_000 and info.value.projected > PROJECTION_MARGIN * 400_000
    res = od_loads(net, a, b, rule="edge-simple", method="auto", samples=3000, se_target=0.0, seed=1)
    assert res.method == "monte-carlo" and "projected" in res.note and res.trips_enumerated == 3000


def test_the_lif_hall_gives_up_early_and_the_estimate_names_the_plan(tmp_path, capsys):
    """The layout of the finding: tests/data/lif-hall.json (296 nodes, 550 sections, 56 pairs)."""
    import yaml

    from conftest import ROOT

    dest = tmp_path / "hall.yaml"
    code, _, err = run_cli(capsys, "convert", ROOT / "tests" / "data" / "lif-hall.json", "--from", "lif",
                           "--vehicle-type", "acme.tugger", "--out", dest)
    assert code == 0, err
    sc = parse_scenario(yaml.safe_load(dest.read_text()))
    net = RoadNetwork(sc)
    a, b, _ = sc.od_pairs()[0]
    with pytest.raises(StatesProjected) as info:
        exact_simple_loads(net, a, b, "edge-simple", max_states=400_000, project_over=400_000)
    assert info.value.states < 20_000
    est = estimate_loads(sc, net, probe_pairs=2)
    assert est.pairs == 56 and est.probed == 2
    assert [it.plan for it in est.items] == ["exact, then monte-carlo"] * 2
    assert all(0 < it.trips <= trips_for_target(0.25, 0.003, 100_000) for it in est.items)  # ξ(1 − ξ) ≤ 1/4


@pytest.mark.slow
def test_the_6x6_pair_really_is_far_above_the_limit():
    net = RoadNetwork(parse_scenario(grid_document(6, 6)))
    from robotraffic.errors import BudgetExceeded

    with pytest.raises(BudgetExceeded):
        exact_simple_loads(net, grid_node_id(0, 0), grid_node_id(5, 5), "edge-simple",
                           max_states=int(PROJECTION_MARGIN * 400_000))


# ------------------------------------------------------------------ precision stopping


def test_trips_for_target_closed_form():
    # se = sqrt(p(1-p)/N): p(1-p) = 1/4, target 0.005 -> N = 0.25 / 2.5e-5 = 10,000
    assert trips_for_target(0.25, 0.005, 100_000) == 10_000
    assert trips_for_target(0.1, 0.003, 100_000) == CHECK_EVERY * math.ceil(0.1 / 0.003 ** 2 / CHECK_EVERY)
    assert trips_for_target(0.25, 0.001, 100_000) == 100_000  # the cap
    assert trips_for_target(0.25, 0.0, 5000) == 5000  # no target: the cap


@pytest.mark.parametrize("compiled", [pytest.param(True, id="numba"), pytest.param(False, id="fallback")])
def test_precision_stopping_meets_the_target_at_the_first_check(grid5, exact5, compiled, monkeypatch):
    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", "1" if compiled else "0")
    if compiled and not use_numba():
        pytest.skip("numba missing")
    target = 0.01
    s, t = grid5.index[CORNER[0]], grid5.index[CORNER[1]]
    res = monte_carlo_loads(grid5, *CORNER, "edge-simple", samples=100_000, seed=11, se_target=target)
    n = res.trips_enumerated
    assert n < 100_000 and n % CHECK_EVERY == 0
    assert float(res.node_xi_se.max()) <= target
    assert node_xi_max_se(res.node_xi * n, n, s, t) == pytest.approx(float(res.node_xi_se.max()), rel=1e-12)
    # the check before did not meet it (a fixed run of n - 1000 trips of the same stream)
    before = monte_carlo_loads(grid5, *CORNER, "edge-simple", samples=n - CHECK_EVERY, seed=11)
    assert float(before.node_xi_se.max()) > target
    # the stopped run is the fixed run of n trips, bit for bit
    fixed = monte_carlo_loads(grid5, *CORNER, "edge-simple", samples=n, seed=11)
    for a, b in ((res.node_xi, fixed.node_xi), (res.node_visits, fixed.node_visits),
                 (res.arc_traversals, fixed.arc_traversals), (res.node_xi_se, fixed.node_xi_se)):
        assert a.tobytes() == b.tobytes()
    # the distribution: within 4 standard errors of exact ξ, every node
    excess = np.abs(res.node_xi - exact5.node_xi) - (4 * res.node_xi_se + 1e-12)
    assert (excess <= 0).all(), float(excess.max())


def test_auto_reports_the_achieved_sigma(grid5, exact5):
    res = od_loads(grid5, *CORNER, rule="edge-simple", method="auto", auto_exact_states=1000, samples=100_000,
                   se_target=0.02, seed=3)
    se = float(res.node_xi_se.max())
    assert res.method == "monte-carlo" and res.trips_enumerated < 100_000 and se <= 0.02
    assert f"{se:.3g}" in res.note and "loads.se_target=0.02" in res.note
    # monte-carlo (not auto) ignores the target: always loads.samples trips
    mc = od_loads(grid5, *CORNER, rule="edge-simple", method="monte-carlo", samples=1500, se_target=0.5, seed=3)
    assert mc.trips_enumerated == 1500


# ------------------------------------------------------------------ estimate and command line


def _grid_doc(**loads):
    d = grid_document(5, 5)
    d["loads"] = {"rule": "edge-simple", "method": "auto", "samples": 100_000, "se_target": 0.01, **loads}
    d["limits"] = {"auto_exact_states": 1000}
    return d


def test_estimate_plans_monte_carlo_with_the_target_trips():
    sc = parse_scenario(_grid_doc())
    est = estimate_loads(sc, RoadNetwork(sc))
    (item,) = est.items
    assert item.plan == "exact, then monte-carlo"  # 5 × 5 corner to corner needs far more than 1000 states
    # past the exact limit: the trips are those the target needs for the pilot's spread, a multiple of the check
    assert item.trips % CHECK_EVERY == 0 and 0 < item.trips <= trips_for_target(0.25, 0.01, 100_000)
    # the neighbours of the origin have ξ = 1/2 by symmetry, so the spread is ≈ 1/4: 0.25 / 0.01² = 2500 → 3000
    assert est.seconds > 0 and not est.exceeds and "3,000 trips a pair" in est.describe()


def test_tiny_loads_seconds_is_refused_before_any_work(tmp_path, capsys):
    d = _grid_doc()
    d["limits"]["loads_seconds"] = 0.001
    p = write_yaml(tmp_path, d)
    out = tmp_path / "report"
    code, _, err = run_cli(capsys, "loads", p, "--out", out, "--no-figures")
    assert code == 2 and ONE_LINE.match(err), err
    assert f"{p}: limits.loads_seconds: " in err and "more than limits.loads_seconds=0.001" in err
    assert "loads.se_target" in err and "raise limits.loads_seconds" in err
    assert not out.exists() and not any(tmp_path.glob(".*report*"))
    code, text, _ = run_cli(capsys, "check", p)
    assert code == 0 and "loads estimate: about" in text and "refuse" in text


def test_sampled_auto_loads_same_seed_same_bytes(tmp_path, capsys):
    p = write_yaml(tmp_path, _grid_doc())
    a, b = tmp_path / "a", tmp_path / "b"
    from robotraffic.study import LOADS_CACHE

    for dest in (a, b):
        LOADS_CACHE.clear()  # computed twice, not answered from the cache
        assert run_cli(capsys, "loads", p, "--out", dest, "--no-figures")[0] == 0
    for name in ("node_loads.csv", "edge_loads.csv", "loads_meta.csv", "node_loads_by_od.csv"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    meta = pd.read_csv(a / "loads_meta.csv")
    assert meta.method.tolist() == ["monte-carlo"] and 0 < meta.trips_enumerated[0] < 100_000
    assert "stopped when the largest standard error of node xi was" in (a / "summary.md").read_text()


def test_the_estimate_is_said_before_long_loads(monkeypatch):
    """`loads` and `run` say the up-front estimate before the work when it is at least NOTICE_SECONDS
    (a stranger waited 25 s in silence on a 20 x 20 grid); below it they say nothing."""
    import importlib

    from robotraffic.scenario import parse_scenario

    study_mod = importlib.import_module("robotraffic.study")  # (robotraffic.study is also the function)
    sc = parse_scenario(_grid_doc())
    said: list[str] = []
    study_mod.study(sc, simulation=False, localization=False, planning=False, compare_rules=False,
                    notice=said.append, cache=study_mod.LoadsCache())
    assert said == []  # the 5 x 5 grid's loads take well under 10 s
    monkeypatch.setattr(study_mod, "NOTICE_SECONDS", 0.0)
    study_mod.study(sc, simulation=False, localization=False, planning=False, compare_rules=False,
                    notice=said.append, cache=study_mod.LoadsCache())
    assert len(said) == 1 and said[0].startswith("analytic loads: about ") and "limits.loads_seconds" in said[0]
