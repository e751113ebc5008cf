"""The compiled Monte Carlo trip sampler (loads/trips.py), numba and fallback paths.

* distribution: ξ, visits and traversals on the 5 × 5 grid corner to corner against the exact
  enumeration, every node and arc within 4 standard errors (σ̂/√N per value; values that are
  exactly 0 or 1 have σ̂ = 0 and must match exactly), under edge-simple and node-simple, on
  both paths;
* the two paths give identical numbers for one seed (also with non-integer weights);
* an independent code path: on an integer-weight grid all distances are exact in floating
  point, so the trips must be those of the Python per-trip sampler (SswCache + draw) fed the
  same uniforms;
* the trips depend on the seed only, not on how the uniforms are drawn in blocks.
"""

from __future__ import annotations

import random
import subprocess
import sys

import numpy as np
import pytest

from helpers import engine
from robotraffic.errors import BudgetExceeded
from robotraffic.generators import grid_document, grid_node_id
from robotraffic.loads import od_loads
from robotraffic.loads.montecarlo import monte_carlo_loads, per_trip_reference_loads
from robotraffic.loads.trips import TripSampler, use_numba
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario

numba = pytest.importorskip("numba")

PATHS = [pytest.param(True, id="numba"), pytest.param(False, id="fallback")]


@pytest.fixture
def path(request, monkeypatch):
    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", "1" if request.param else "0")
    assert use_numba() is request.param
    return request.param


def _within_4_se(mc, exact):
    for est, se, truth in ((mc.node_xi, mc.node_xi_se, exact.node_xi),
                           (mc.node_visits, mc.node_visits_se, exact.node_visits),
                           (mc.arc_traversals, mc.arc_traversals_se, exact.arc_traversals)):
        excess = np.abs(est - truth) - (4 * se + 1e-12)
        assert (excess <= 0).all(), float(excess.max())


@pytest.mark.parametrize("path", PATHS, indirect=True)
@pytest.mark.parametrize("rule", ["edge-simple", "node-simple"])
def test_distribution_matches_exact_xi_on_the_5x5_grid(path, rule):
    s, t = grid_node_id(0, 0), grid_node_id(4, 4)
    net, exact = engine(grid_document(5, 5), s, t, rule)
    n = 20_000 if path else 6_000
    mc = od_loads(net, s, t, rule=rule, method="monte-carlo", samples=n, seed=17)
    assert mc.trips_enumerated == n and mc.method == "monte-carlo"
    assert 0 < mc.node_xi_se.max() < 0.01  # σ̂/√N of a probability: at most 0.5/√N
    _within_4_se(mc, exact)


def _random_weights(k, seed):
    d = grid_document(k, k)
    r = random.Random(seed)
    for e in d["network"]["edges"]:
        e["weight"] = {"forward": r.uniform(5, 15), "backward": r.uniform(5, 15)}
    return RoadNetwork(parse_scenario(d))


@pytest.mark.parametrize("rule", ["edge-simple", "node-simple"])
def test_numba_and_fallback_give_identical_numbers_for_one_seed(rule):
    net = _random_weights(5, 1)
    s, t = 0, net.n_nodes - 1
    out = []
    for compiled in (True, False):
        sampler = TripSampler(net, rule, t, compiled=compiled)
        sums, steps = sampler.sample(s, 1500, np.random.default_rng(123))
        out.append((sums, steps, sampler.searches, sampler.queries))
    (a, sa, qa, na), (b, sb, qb, nb) = out
    assert sa == sb and qa == qb and na == nb and qa > 0  # the same work, A* searches included
    for x, y in zip(a, b):
        assert np.array_equal(x, y)


@pytest.mark.parametrize("compiled", [True, False])
def test_trips_are_those_of_the_python_per_trip_sampler(compiled):
    """Integer weights: every distance is exact, so the kernel (whatever order it adds
    lengths in) must draw the same trips as SswCache + draw from the same uniforms."""
    k = 6
    s, t = grid_node_id(0, 0), grid_node_id(k - 1, k - 1)
    net = RoadNetwork(parse_scenario(grid_document(k, k)))
    assert (net.weight == np.round(net.weight)).all()
    ref = per_trip_reference_loads(net, s, t, samples=800, seed=5)
    sampler = TripSampler(net, "edge-simple", net.index[t], compiled=compiled)
    (vis_ind, vis, _v2, arc1, _a2), steps = sampler.sample(net.index[s], 800, np.random.default_rng(5))
    assert steps == ref.states
    assert np.array_equal(arc1 / 800, ref.arc_traversals) and np.array_equal(vis / 800, ref.node_visits)


@pytest.mark.parametrize("compiled", [True, False])
def test_uniform_blocks_do_not_change_the_trips(compiled):
    net = RoadNetwork(parse_scenario(grid_document(5, 5)))
    res = []
    for block, chunk in ((4096, 200), (7, 3), (50, 1000)):
        sampler = TripSampler(net, "edge-simple", net.n_nodes - 1, compiled=compiled)
        res.append(sampler.sample(0, 500, np.random.default_rng(8), block=block, chunk_trips=chunk))
    for sums, steps in res[1:]:
        assert steps == res[0][1] and all(np.array_equal(x, y) for x, y in zip(sums, res[0][0]))


@pytest.mark.parametrize("path", PATHS, indirect=True)
def test_a_trip_longer_than_max_steps_is_a_budget_error(path):
    net = RoadNetwork(parse_scenario(grid_document(4, 4)))
    with pytest.raises(BudgetExceeded, match="max_steps=3"):
        monte_carlo_loads(net, grid_node_id(0, 0), grid_node_id(3, 3), "edge-simple", samples=10, seed=1,
                          max_steps=3)
    # the shortest trips have 6 steps, so 5 is always exceeded; an edge-simple trip uses each of
    # the 24 sections at most once, so 24 never is
    with pytest.raises(BudgetExceeded):
        monte_carlo_loads(net, grid_node_id(0, 0), grid_node_id(3, 3), "edge-simple", samples=1, seed=1,
                          max_steps=5)
    assert net.n_sections == 24
    r = monte_carlo_loads(net, grid_node_id(0, 0), grid_node_id(3, 3), "edge-simple", samples=300, seed=1,
                          max_steps=24)
    assert r.trips_enumerated == 300


def test_the_package_does_not_import_numba_until_a_trip_is_sampled():
    code = ("import sys, robotraffic, robotraffic.cli, robotraffic.loads, robotraffic.loads.montecarlo, "
            "robotraffic.loads.trips, robotraffic.sim; assert 'numba' not in sys.modules, 'numba imported'")
    subprocess.run([sys.executable, "-c", code], check=True)
