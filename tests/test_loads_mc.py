"""Monte Carlo loads against the exact values, within 4 standard errors (σ/√N per value)."""

import numpy as np
import pytest

from helpers import engine
from robotraffic.generators import grid_document
from robotraffic.loads import od_loads


@pytest.mark.parametrize("rule", ["edge-simple", "node-simple", "no-backtrack", "unrestricted"])
def test_monte_carlo_within_4_sigma(rule, paper_doc):
    net, exact = engine(paper_doc, "A", "C", rule)
    mc = od_loads(net, "A", "C", rule=rule, method="monte-carlo", samples=20_000, seed=11)
    assert mc.method == "monte-carlo" and mc.trips_enumerated == 20_000
    for est, se, truth in (
        (mc.node_xi, mc.node_xi_se, exact.node_xi),
        (mc.node_visits, mc.node_visits_se, exact.node_visits),
        (mc.arc_traversals, mc.arc_traversals_se, exact.arc_traversals),
    ):
        # values that are 0 or 1 exactly have se 0 and must then match exactly
        tol = 4 * se + 1e-12
        assert (np.abs(est - truth) <= tol).all(), np.max(np.abs(est - truth) - tol)


def test_monte_carlo_is_reproducible_and_seed_dependent():
    net, _ = engine(grid_document(3, 3), "r0c0", "r2c2", "edge-simple")
    a = od_loads(net, "r0c0", "r2c2", rule="edge-simple", method="monte-carlo", samples=2000, seed=5)
    b = od_loads(net, "r0c0", "r2c2", rule="edge-simple", method="monte-carlo", samples=2000, seed=5)
    c = od_loads(net, "r0c0", "r2c2", rule="edge-simple", method="monte-carlo", samples=2000, seed=6)
    assert np.array_equal(a.node_xi, b.node_xi) and np.array_equal(a.arc_traversals, b.arc_traversals)
    assert not np.array_equal(a.node_xi, c.node_xi)


def test_auto_switches_to_monte_carlo_above_the_state_limit():
    net, _ = engine(grid_document(4, 4), "r0c0", "r3c3", "edge-simple")
    r = od_loads(net, "r0c0", "r3c3", rule="edge-simple", method="auto", auto_exact_states=100, samples=500, seed=1)
    assert r.method == "monte-carlo" and "auto_exact_states=100" in r.note
    r = od_loads(net, "r0c0", "r3c3", rule="edge-simple", method="auto", samples=500, seed=1)
    assert r.method == "exact" and r.note.startswith("auto:")


def test_node_simple_masks_on_a_graph_with_more_sections_than_node_bits():
    # 81 nodes fit 2 words, 144 sections need 3: the node-simple layout must not use section bits
    net, _ = engine(grid_document(3, 3), "r0c0", "r2c2", "node-simple")
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario

    big = RoadNetwork(parse_scenario(grid_document(9, 9)))
    r = od_loads(big, "r0c0", "r8c8", rule="node-simple", method="monte-carlo", samples=200, seed=1)
    assert r.node_xi[0] == 1.0 and 0 < r.node_xi[1] < 1
    r = od_loads(big, "r0c0", "r8c8", rule="edge-simple", method="monte-carlo", samples=200, seed=1)
    assert r.arc_traversals.sum() >= 16  # at least the 16 sections of a shortest way


def test_python_per_trip_reference_sampler_agrees_with_exact():
    """The one-trip-at-a-time Python sampler (SswCache + draw; the benchmark's baseline), on a
    small graph where the exact answer is known: within 4 standard errors."""
    from robotraffic.loads.montecarlo import per_trip_reference_loads

    net, exact = engine(grid_document(4, 4), "r0c0", "r3c3", "edge-simple")
    r = per_trip_reference_loads(net, "r0c0", "r3c3", samples=4000, seed=3)
    for est, se, truth in ((r.node_xi, r.node_xi_se, exact.node_xi), (r.arc_traversals, r.arc_traversals_se,
                                                                      exact.arc_traversals)):
        assert (np.abs(est - truth) <= 4 * se + 1e-12).all()
