"""Congestion loads (shortest-unless-occupied) against closed forms, shortest ways and the simulation."""

import math

import numpy as np
import pytest

from conftest import SCENARIOS
from helpers import arc_dict, doc, node_dict
from robotraffic.generators import hall_document
from robotraffic.loads.congestion import (
    choice_probabilities,
    congestion_loads,
    measured_q,
    node_visit_mae,
    predict_congestion,
    q_array,
    shortest_way_loads,
)
from robotraffic.loads.congestion.blocking import _end_wait_variance, _residual_hold, _spill_back
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario, parse_scenario
from robotraffic.sim import simulate

# s -> t by a (shorter) or b; a-b a cross link. Lengths from the coordinates.
CROSS = doc(
    [("s", 0, 0, "dock"), ("a", 10, 4), ("b", 10, -6), ("t", 20, 0, "dock")],
    [{"from": "s", "to": "a"}, {"from": "a", "to": "t"}, {"from": "s", "to": "b"}, {"from": "b", "to": "t"},
     {"from": "a", "to": "b"}],
    demand=[{"from": "s", "to": "t"}],
)
DIAMOND = doc(
    [("s", 0, 0, "dock"), ("a", 10, 4), ("b", 10, -6), ("t", 20, 0, "dock")],
    [{"from": "s", "to": "a"}, {"from": "a", "to": "t"}, {"from": "s", "to": "b"}, {"from": "b", "to": "t"}],
    demand=[{"from": "s", "to": "t"}],
)
# one decision node s, three exits through m1 (shortest), m2, m3
THREE = doc(
    [("s", 0, 0, "dock"), ("m1", 10, 2), ("m2", 10, 6), ("m3", 10, -9), ("t", 20, 0, "dock")],
    [{"from": "s", "to": "m1"}, {"from": "m1", "to": "t"}, {"from": "s", "to": "m2"}, {"from": "m2", "to": "t"},
     {"from": "s", "to": "m3"}, {"from": "m3", "to": "t"}],
    demand=[{"from": "s", "to": "t"}],
)


def _net(document):
    return RoadNetwork(parse_scenario(document))


def _arc(net, a, b):
    return net.arc_of[(net.index[a], net.index[b])]


def _length(net, a, b):
    return float(net.length[_arc(net, a, b)])


def test_choice_probabilities_two_candidates_by_hand():
    # a* occupied with 0.3; the other free with 0.6; both occupied: rates 2 : 1
    p = choice_probabilities([10.0, 12.0], 0, 0.3, [0.0, 0.4], [2.0, 1.0])
    assert p[1] == pytest.approx(0.3 * 0.6 + 0.3 * 0.4 / 3, abs=1e-15)
    assert p.sum() == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize("name", ["paper-four-docks.yaml", "paper-production.yaml"])
def test_q_zero_is_the_shortest_way(name):
    sc = load_scenario(SCENARIOS / name)
    net = RoadNetwork(sc)
    for o, d, _ in sc.od_pairs():
        _, path = net.shortest_way(o, d)  # networkx Dijkstra: an independent code path
        want_nodes = np.zeros(net.n_nodes)
        want_nodes[[net.index[x] for x in path]] = 1.0
        want_arcs = np.zeros(net.n_arcs)
        want_arcs[net.arc_path(path)] = 1.0
        for first in ("shortest", "plan"):
            r = shortest_way_loads(net, o, d, first=first)
            assert np.array_equal(r.node_xi, want_nodes), (o, d, first)
            assert np.array_equal(r.arc_traversals, want_arcs), (o, d, first)
            assert r.trips_enumerated == 1 and r.bound == 0
        # q = 0 given explicitly, and q > 0 everywhere except the shortest way's arcs at their decisions
        r0 = congestion_loads(net, o, d, q_array(net), method="exact")
        assert np.array_equal(r0.node_xi, want_nodes)


def test_diamond_closed_form():
    net = _net(DIAMOND)
    sa, sb = _arc(net, "s", "a"), _arc(net, "s", "b")
    q1, q2 = 0.35, 0.55
    q = q_array(net, {(-1, sa): q1, (-1, sb): q2})
    r = congestion_loads(net, "s", "t", q, method="exact")
    # all occupied: the one that frees first, rate 1/length (hold time = length at 1 m/s)
    ra, rb = 1 / _length(net, "s", "a"), 1 / _length(net, "s", "b")
    p_b = q1 * (1 - q2) + q1 * q2 * rb / (ra + rb)
    xi = node_dict(net, r.node_xi)
    assert xi["b"] == pytest.approx(p_b, abs=1e-12)
    assert xi["a"] == pytest.approx(1 - p_b, abs=1e-12)
    # one decision at s, one (a single candidate) at a or at b
    assert r.decisions == pytest.approx({(-1, sa): 1.0, (sa, _arc(net, "a", "t")): 1 - p_b,
                                         (sb, _arc(net, "b", "t")): p_b}, abs=1e-12)
    assert r.all_busy == pytest.approx(q1 * q2, abs=1e-15)


def test_cross_link_closed_form_conditioned_on_the_arrival_arc():
    net = _net(CROSS)
    sa, sb, at, ab, bt, ba = (_arc(net, *p) for p in [("s", "a"), ("s", "b"), ("a", "t"), ("a", "b"), ("b", "t"),
                                                       ("b", "a")])
    L = {k: float(net.length[k]) for k in (sa, sb, at, ab, bt, ba)}
    q1, q2 = 0.3, 0.45  # at s
    qa, qa2 = 0.25, 0.6  # at a, arrived by s->a: a->t occupied, a->b occupied
    qb, qb2 = 0.4, 0.15  # at b, arrived by s->b: b->t occupied, b->a occupied
    pairs = {(-1, sa): q1, (-1, sb): q2, (sa, at): qa, (sa, ab): qa2, (sb, bt): qb, (sb, ba): qb2,
             # decisions that never happen with these arrival arcs must not matter
             (-1, at): 0.99, (ab, bt): 0.9, (ba, at): 0.9}
    r = congestion_loads(net, "s", "t", q_array(net, pairs), method="exact")
    A = 1 - q1 + q1 * q2 * (1 / L[sa]) / (1 / L[sa] + 1 / L[sb])  # s -> a
    Pab = qa * (1 - qa2) + qa * qa2 * (1 / L[ab]) / (1 / L[at] + 1 / L[ab])
    Pba = qb * (1 - qb2) + qb * qb2 * (1 / L[ba]) / (1 / L[bt] + 1 / L[ba])
    xi = node_dict(net, r.node_xi)
    assert xi["a"] == pytest.approx(A + (1 - A) * Pba, abs=1e-12)
    assert xi["b"] == pytest.approx((1 - A) + A * Pab, abs=1e-12)
    arcs = arc_dict(net, r.arc_traversals)
    assert arcs[("a", "b")] == pytest.approx(A * Pab, abs=1e-12)
    assert arcs[("b", "a")] == pytest.approx((1 - A) * Pba, abs=1e-12)
    assert arcs[("a", "t")] == pytest.approx(A * (1 - Pab) + (1 - A) * Pba, abs=1e-12)
    assert r.turns[(sa, ab)] == pytest.approx(A * Pab, abs=1e-12)
    assert r.trips_enumerated == 4


def test_three_exits_closed_form_with_separate_alternative_q():
    net = _net(THREE)
    a1, a2, a3 = (_arc(net, "s", m) for m in ("m1", "m2", "m3"))
    d = [_length(net, "s", m) + _length(net, m, "t") for m in ("m1", "m2", "m3")]
    assert d[0] < d[1] < d[2]
    q1, q2, q3 = 0.4, 0.3, 0.7  # q(a*), q'(m2), q'(m3)
    q = q_array(net, {(-1, a1): q1, (-1, a2): 0.9, (-1, a3): 0.9})  # q of m2, m3 as first sections: unused
    q_alt = q_array(net, {(-1, a2): q2, (-1, a3): q3})
    hold = np.array([5.0] * net.n_arcs)
    hold[a2] = 2.5  # releases twice as fast
    r = congestion_loads(net, "s", "t", q, q_alt=q_alt, hold_time=hold, method="exact")
    w = np.array([1 / 5.0, 1 / 2.5, 1 / 5.0])
    both = (1 / d[1]) / (1 / d[1] + 1 / d[2])
    p2 = q1 * ((1 - q2) * q3 + (1 - q2) * (1 - q3) * both + q2 * q3 * w[1] / w.sum())
    p3 = q1 * (q2 * (1 - q3) + (1 - q2) * (1 - q3) * (1 - both) + q2 * q3 * w[2] / w.sum())
    p1 = 1 - q1 + q1 * q2 * q3 * w[0] / w.sum()
    xi = node_dict(net, r.node_xi)
    assert xi["m1"] == pytest.approx(p1, abs=1e-12)
    assert xi["m2"] == pytest.approx(p2, abs=1e-12)
    assert xi["m3"] == pytest.approx(p3, abs=1e-12)
    assert p1 + p2 + p3 == pytest.approx(1.0, abs=1e-12)
    # measured outcomes of the all-occupied waits replace the rates
    r2 = congestion_loads(net, "s", "t", q, q_alt=q_alt, wait_weights={(-1, a1): {a1: 1, a3: 3}}, method="exact")
    assert node_dict(net, r2.node_xi)["m3"] == pytest.approx(
        q1 * (q2 * (1 - q3) + (1 - q2) * (1 - q3) * (1 - both) + q2 * q3 * 0.75), abs=1e-12)


def test_monte_carlo_agrees_with_exact():
    net = _net(CROSS)
    rng = np.random.default_rng(3)
    q = rng.uniform(0.1, 0.6, size=(net.n_arcs + 1, net.n_arcs))
    ex = congestion_loads(net, "s", "t", q, method="exact")
    n = 40_000
    mc = congestion_loads(net, "s", "t", q, method="monte-carlo", samples=n, seed=11)
    se = np.sqrt(ex.node_xi * (1 - ex.node_xi) / n)  # binomial σ of each ξ
    assert np.all(np.abs(mc.node_xi - ex.node_xi) <= 4 * se + 1e-12)
    assert mc.method == "monte-carlo" and ex.method == "exact"


@pytest.mark.parametrize("control", ["hold-and-wait", "avoid-deadlocks"])
@pytest.mark.parametrize("document", [DIAMOND, THREE], ids=["diamond", "three-exits"])
def test_measured_q_explains_the_simulated_fractions_at_one_decision_node(control, document):
    d = dict(document)
    d["seed"] = 5
    d["simulation"] = {"mode": "open", "duration": 60_000, "warmup": 500, "arrival_rate": 0.045,
                       "routing": "shortest-unless-occupied", "traffic_control": control, "crossing_time": 1.0}
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    res = simulate(sc, net)
    mq = measured_q(net, res)
    first = "plan" if control == "avoid-deadlocks" else "shortest"
    r = congestion_loads(net, "s", "t", mq.q, q_alt=mq.q_alt, wait_weights=mq.wait_weights, first=first,
                         method="exact")
    emp = res[0].empirical[("s", "t")]
    n = emp["trips"]
    assert n > 2000
    frac = emp["nodes"] / n
    dec = mq.n[0].sum()
    assert abs(dec - n) <= 0.01 * n  # one decision per trip, at the origin
    assert 0.1 < mq.q[0].max() < 0.9  # traffic enough that the alternatives are taken
    inner = [net.index[x] for x in net.node_ids if x not in ("s", "t")]
    sigma = np.sqrt(r.node_xi * (1 - r.node_xi) / n)  # binomial σ of a visit fraction of n trips
    assert np.all(np.abs(frac[inner] - r.node_xi[inner]) <= 3 * sigma[inner] + 1e-9), (frac, r.node_xi, sigma)
    # and the shortest way alone does not explain them
    sw = shortest_way_loads(net, "s", "t", first=first)
    assert np.max(np.abs(frac[inner] - sw.node_xi[inner])) > 10 * np.max(sigma[inner])


def test_counters_are_empty_without_shortest_unless_occupied():
    d = dict(DIAMOND)
    d["simulation"] = {"mode": "open", "duration": 2000, "arrival_rate": 0.05, "routing": "statistical"}
    sc = parse_scenario(d)
    res = simulate(sc, RoadNetwork(sc))
    assert res[0].decisions == {} and res[0].alt_checks == {}
    assert math.isfinite(res[0].end_time)


# --------------------------------------------------------------------------- the fixed point

ONE_SECTION = doc([("s", 0, 0, "dock"), ("t", 10, 0, "dock")], [{"from": "s", "to": "t"}],
                  demand=[{"from": "s", "to": "t"}])


def _open(document, rate, **sim):
    d = dict(document)
    d["simulation"] = {"mode": "open", "arrival_rate": rate, **sim}
    return parse_scenario(d)


@pytest.mark.parametrize("rho", [0.2, 0.5, 0.8])
def test_fixed_point_on_one_section_is_the_md1_queue(rho):
    # robots wait at the dock for the one section: M/D/1 with D = 10 s, W = ρ D / (2 (1 − ρ))
    sc = _open(ONE_SECTION, rho / 10.0)
    fp = predict_congestion(sc, tol=1e-9)
    assert fp.status == "converged"
    want = rho * 10.0 / (2 * (1 - rho))
    assert fp.trip_wait[0] == pytest.approx(want, rel=1e-6)
    assert fp.trip_time[0] == pytest.approx(10.0 + want, rel=1e-6)
    assert fp.q[0].max() == pytest.approx(rho, rel=1e-6)  # Poisson arrivals see the busy fraction
    assert fp.max_utilisation == pytest.approx(rho, rel=1e-9)


def test_fixed_point_reports_saturation_past_rho_one():
    fp = predict_congestion(_open(ONE_SECTION, 0.12))  # ρ = 1.2
    assert fp.status == "saturated"
    assert fp.saturated == ["section direction s->t"]
    assert fp.max_utilisation >= 1
    # the same layout below 1 converges
    assert predict_congestion(_open(ONE_SECTION, 0.09)).status == "converged"


def test_fixed_point_converges_and_tends_to_the_shortest_way_at_light_traffic():
    # the mean field's iteration: the fleet's fluctuation (tested apart) would only add two fixed points a call
    sc = parse_scenario(hall_document(3, 3))
    net = RoadNetwork(sc)
    light = predict_congestion(sc.model_copy(update={"simulation": sc.simulation.model_copy(
        update={"mode": "open", "arrival_rate": 1e-6})}), net, fluctuation=False)
    assert light.status == "converged"
    for od in light.per_od:
        sw = shortest_way_loads(net, od.origin, od.destination, first="plan")
        assert np.max(np.abs(od.node_xi - sw.node_xi)) < 1e-4
    fp = predict_congestion(sc.model_copy(update={"simulation": sc.simulation.model_copy(
        update={"mode": "open", "arrival_rate": 0.2})}), net, tol=1e-6, fluctuation=False)
    assert fp.status == "converged" and fp.iterations < 100
    assert fp.history[-1][1] < 1e-6
    assert 0.1 < fp.max_utilisation < 0.5
    again = predict_congestion(sc.model_copy(update={"simulation": sc.simulation.model_copy(
        update={"mode": "open", "arrival_rate": 0.2})}), net, tol=1e-6, fluctuation=False)
    assert np.array_equal(again.q, fp.q)  # deterministic


def test_fixed_point_matches_the_simulation_on_a_hall():
    # open mode, 3 x 3 hall, 20,000 trips: node-visit MAE within 0.02 and mean trip time within 5 %
    sc = parse_scenario(hall_document(3, 3, seed=3))
    sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={
        "mode": "open", "arrival_rate": 0.2, "duration": 300 + 20_000 / 0.2, "warmup": 300})})
    net = RoadNetwork(sc)
    res = simulate(sc, net)
    fp = predict_congestion(sc, net)
    mae, rows, noise = node_visit_mae(net, fp.node_xi(), res)
    assert rows > 100 and mae < 0.02
    shares = {(a, b): s for a, b, s in sc.od_pairs()}
    t_fp = sum(shares[(od.origin, od.destination)] * t for od, t in zip(fp.per_od, fp.trip_time))
    t_sim = np.mean([r.arrive - r.depart for r in res[0].completed()])
    assert abs(t_fp / t_sim - 1) < 0.05


def test_fixed_point_with_lanes_is_erlangs_delay_law_where_every_robot_queues():
    # one section, c lanes, robots wait at the dock: P(wait) is Erlang C(c, A), A = λ D
    def erlang_c(c, a):
        b = 1.0
        for k in range(1, c + 1):
            b = a * b / (k + a * b)
        return b / (1 - a / c * (1 - b))

    for lanes, lam in [(2, 0.1), (3, 0.2)]:
        d = dict(ONE_SECTION)
        d["network"] = {"nodes": ONE_SECTION["network"]["nodes"], "edges": [{"from": "s", "to": "t", "lanes": lanes}]}
        sc = _open(d, lam, duration=100_000, warmup=100)
        fp = predict_congestion(sc, tol=1e-10)
        assert fp.status == "converged"
        assert fp.q[0].max() == pytest.approx(erlang_c(lanes, lam * 10.0), rel=1e-6)
        # against the simulation (an M/D/c queue): Erlang C over-states the deterministic queue a
        # little and the wait uses 2R/(c + 1) for the first lane to free; 20 % covers both
        res = simulate(sc)
        wait = np.mean([r.wait for r in res[0].completed()])
        assert fp.trip_wait[0] == pytest.approx(wait, rel=0.2)


def test_first_release_of_several_lanes_is_the_least_remaining_hold():
    # Monte Carlo of what _first_release models: remaining holds of robots found on c lanes uniform on
    # [0, H] (H = 2R, fixed holds); the robot ahead on the same arc exponential with mean d
    from robotraffic.loads.congestion.blocking import _first_release

    rng = np.random.default_rng(7)
    n = 200_000
    for c, d, resid in [(2, 1.5, 3.0), (3, 2.0, 4.0), (4, 0.7, 2.5)]:
        h = 2 * resid
        all_others = rng.uniform(0, h, size=(n, c)).min(axis=1)
        with_own = np.minimum(rng.exponential(d, n), rng.uniform(0, h, size=(n, c - 1)).min(axis=1))
        for p_o, p_w in [(1.0, 0.0), (0.0, 1.0), (0.3, 0.2)]:
            got = _first_release(c, p_o, p_w, d, resid)
            want = (p_o * all_others.mean() + p_w * with_own.mean()) / (p_o + p_w)
            se = math.sqrt(p_o**2 * all_others.var() + p_w**2 * with_own.var()) / (p_o + p_w) / math.sqrt(n)
            assert abs(got - want) < 4 * se, (c, p_o, p_w, got, want, se)
        assert _first_release(c, 1.0, 0.0, d, resid) == pytest.approx(h / (c + 1), rel=1e-12)  # closed form


@pytest.mark.parametrize("c, frac, g, lam, pi0, tau, qw, mean_w", [
    (2, 0.6, 1.5, 0.3, 0.3, 6.0, 0.4, 1.2),  # the robots ahead spaced by a crossing, often queued
    (3, 0.9, 0.0, 0.5, 0.0, 7.0, 0.7, 2.5),  # no spacing, long waits at the far end
    (2, 0.4, 2.0, 0.2, 0.8, 3.0, 0.0, 0.0),  # no wait at the far end: a hold of τ exactly
])
def test_own_law_counts_every_robot_ahead_that_still_holds_the_section(c, frac, g, lam, pi0, tau, qw, mean_w,
                                                                       monkeypatch):
    # Monte Carlo of what _own_law models: the k-th robot ahead on the arrival arc (k = 1 … c + OWN_AHEAD)
    # entered it G_k = Σ_{i ≤ k} (g + e_i) earlier (e_i = 0 with probability π0, else Exp(λ)), took the
    # section with probability frac and holds it for τ + W_k (W_k = 0 with probability 1 − qw, else
    # Exp(mean_w / qw)), choices and waits independent, the gaps summed (so the robots' chances are not
    # independent: P(M = 0) 0.324 in the first case, 0.275 if they were); M the number still holding it, the
    # law of min(M, c). Each probability within 4 binomial σ
    from robotraffic.loads.congestion import blocking
    from robotraffic.loads.congestion.blocking import OWN_AHEAD, _own_law, _p_within

    rng = np.random.default_rng(11)
    n, kmax = 400_000, c + OWN_AHEAD
    e = np.where(rng.uniform(size=(n, kmax)) < pi0, 0.0, rng.exponential(1 / lam, (n, kmax)))
    gap = np.cumsum(g + e, axis=1)
    w = np.where(rng.uniform(size=(n, kmax)) < qw, rng.exponential(mean_w / qw if qw > 0 else 1.0, (n, kmax)), 0.0)
    took = rng.uniform(size=(n, kmax)) < frac
    m = np.minimum((took & (gap < tau + w)).sum(axis=1), c)
    got = _own_law(c, frac, g, lam, pi0, tau, qw, mean_w)
    assert sum(got) == pytest.approx(1.0, abs=1e-12)
    for j in range(c + 1):
        p = float(np.mean(m == j))
        se = math.sqrt(max(p * (1 - p), 1e-12) / n)
        assert abs(got[j] - p) < 4 * se, (j, got[j], p, se)
    # one robot ahead (OWN_AHEAD = 0, one lane): the closed form of _p_within, to the grid's resolution
    monkeypatch.setattr(blocking, "OWN_AHEAD", 0)
    one = frac * _p_within(g, lam, pi0, tau, qw, mean_w)
    assert _own_law(1, frac, g, lam, pi0, tau, qw, mean_w) == pytest.approx([1 - one, one], abs=2e-4)


def test_own_law_is_continuous_in_the_hold_and_the_fixed_point_converges_with_it():
    # A grid point switching sides of the step at τ made the law jump by a point's mass (~1e-4): the fixed
    # point on tests/data/dc_capacity.yaml (two-lane sections) then cycled at that size and never converged
    # (200 iterates). The law averages h over each point's cell; the atom G = k g is exact
    import os

    from robotraffic.loads.congestion.blocking import _own_law
    from robotraffic.scenario import load_scenario
    from robotraffic.shortest_ways import SswCache

    args = (2, 0.5, 1.0, 0.15, 0.0, 6.0, 0.7, 1.8)
    base = np.array(_own_law(*args))
    for d in (1e-7, 1e-5, 1e-3):
        moved = np.array(_own_law(*args[:5], 6.0 + d, *args[6:]))
        assert np.max(np.abs(moved - base)) < 0.1 * d + 1e-12, d  # |∂law/∂τ| well below 0.1 per second here
    sc = load_scenario(os.path.join(os.path.dirname(__file__), "data", "dc_capacity.yaml"))
    net = RoadNetwork(sc)
    fp = predict_congestion(sc, net, cache=SswCache(net), max_states=5_000_000)
    assert fp.status == "converged" and fp.iterations < 40, (fp.status, fp.iterations)


def _toy_open(document: dict, lam: float, duration: float = 100_000.0):
    """:func:`_open` for the queueing toys: seed 3, 500 s warm-up, crossing 1 s, shortest-unless-occupied;
    (scenario, network)."""
    sc = _open({**document, "seed": 3}, lam, duration=duration, warmup=500, crossing_time=1.0,
               routing="shortest-unless-occupied")
    return sc, RoadNetwork(sc)


# s -> x on a two-lane section, x (capacity 1) -> t on one lane: robots reach x as a Poisson stream
# (two lanes do not space them) and queue for x -> t, an M/D/1 server with D = crossing 1 s + 4 s
CHAIN2 = doc([("s", 0, 0, "dock"), ("x", 10, 0, "crossing"), ("t", 14, 0, "dock")],
             [{"from": "s", "to": "x", "lanes": 2}, {"from": "x", "to": "t"}], demand=[{"from": "s", "to": "t"}])
CHAIN2["network"]["nodes"][1]["capacity"] = 1


@pytest.mark.parametrize("lam", [0.05, 0.08])
def test_fixed_point_behind_a_two_lane_section_sees_the_busy_fraction(lam):
    # a Poisson arrival finds the M/D/1 server busy with probability ρ = λ D (PASTA); the robot
    # ahead on the two-lane section may be right in front (no lane spacing), or still waiting
    # for x -> t: q(s->x, x->t) = P(G < W + H) ≈ ρ. (Spacing it by the section, as one lane
    # would, gave q = 0 here.) The simulation measures the same q.
    sc, net = _toy_open(CHAIN2, lam)
    fp = predict_congestion(sc, net, tol=1e-10)
    assert fp.status == "converged"
    b, a = _arc(net, "s", "x"), _arc(net, "x", "t")
    rho = lam * 5.0
    assert fp.q[b + 1, a] == pytest.approx(rho, abs=0.03)
    res = simulate(sc, net)
    mq = measured_q(net, res)
    n = mq.n[b + 1, a]
    sigma = math.sqrt(rho * (1 - rho) / n)  # binomial σ of the measured share (decisions are correlated: 4σ)
    assert abs(mq.q[b + 1, a] - rho) < 4 * sigma
    # (the waits: test_spill_back_through_a_two_lane_section_is_the_md1_wait)


def _tandem(lam, tau, c, d, n, seed):
    """Poisson arrivals, a section of c lanes and travel τ, then one FIFO server of service d; a lane
    frees when its robot starts service. Returns per robot (entry wait X, end wait Y had it entered
    at once, total wait, the wait of the same arrivals without the lane limit)."""
    a = np.cumsum(np.random.default_rng(seed).exponential(1 / lam, n))
    s = np.empty(n)
    s_inf = np.empty(n)
    x = np.zeros(n)
    y = np.zeros(n)
    for i in range(n):
        free = s[i - c] if i >= c else -np.inf
        x[i] = max(free - a[i], 0.0)
        prev = s[i - 1] + d if i else -np.inf
        y[i] = max(prev - a[i] - tau, 0.0)
        s[i] = max(a[i] + x[i] + tau, prev)
        s_inf[i] = max(a[i] + tau, s_inf[i - 1] + d if i else -np.inf)
    return x, y, s - a - tau, s_inf - a - tau


@pytest.mark.parametrize("tau, c, d", [(10.0, 2, 5.0), (6.0, 3, 2.5), (10.0, 2, 3.0)])
def test_spill_back_total_wait_is_the_larger_of_the_two_waits(tau, c, d):
    # the recursion behind _spill_back, by brute force on one path: total = max(X, Y) always (not X + Y),
    # and when τ ≤ c d the lane limit changes nothing: X ≤ Y on every robot, the M/D/1 wait of
    # unlimited lanes. (10, 2, 3): τ > c d, the lanes bind and X > Y for some robots.
    x, y, total, unlimited = _tandem(0.8 / d, tau, c, d, 20_000, seed=5)
    assert np.allclose(total, np.maximum(x, y), rtol=0, atol=1e-9)
    if tau <= c * d:
        assert np.all(x <= y + 1e-9) and np.allclose(total, unlimited, rtol=0, atol=1e-9)
    else:
        assert np.any(x > y + 1e-6) and total.mean() > unlimited.mean()


@pytest.mark.parametrize("lam", [0.08, 0.15])
def test_spill_back_through_a_two_lane_section_is_the_md1_wait(lam):
    # CHAIN2: travel τ = 10 s on two lanes, then x -> t held D = 1 + 4 = 5 s (avoid-deadlocks takes the exit
    # with the node): τ ≤ 2D, so a robot's total wait is that of M/D/1, W = ρD / (2(1 − ρ)) (the tandem
    # identity above), whatever it waited at s. The simulation, by batch means (20 batches, 4σ):
    sc, net = _toy_open(CHAIN2, lam, duration=200_000.0)
    rho = lam * 5.0
    md1 = rho * 5.0 / (2 * (1 - rho))
    trips = sorted(simulate(sc, net)[0].completed(), key=lambda r: r.depart)
    batches = np.array_split(np.array([r.wait for r in trips]), 20)
    means = np.array([b.mean() for b in batches])
    se = means.std(ddof=1) / math.sqrt(len(means))
    assert abs(means.mean() - md1) < 4 * se, (means.mean(), md1, se)
    # The fixed point waits max(E X, E Y): the entry wait at s (decision row 0) and the one at the end of
    # s -> x overlap instead of adding (before: 3.08 s at ρ = 0.4 against 1.67, saturated at ρ = 0.75).
    # What is left is the end wait's own approximation (1.44 s at ρ = 0.4, 6.0 s at 0.75): within 20 %.
    fp = predict_congestion(sc, net, tol=1e-10)
    assert fp.status == "converged"
    b = _arc(net, "s", "x")
    assert fp.trip_wait[0] == pytest.approx(max(fp.decision_wait[0], fp.decision_wait[b + 1]), rel=1e-9)
    assert fp.trip_wait[0] == pytest.approx(md1, rel=0.2)
    assert fp.max_utilisation < 1


def test_residual_hold_of_waits_in_turn_against_monte_carlo():
    # H = F + W_1 + W_2, each W_k 0 with probability 1 − p_k, else exponential of mean w_k / p_k: the remaining
    # hold a Poisson observer finds, E[H²] / 2E[H], by Monte Carlo (400,000 holds; σ of the ratio by the delta
    # method). A short frequent wait (the node ahead) beside a long rare one (an exit) has a larger second
    # moment than one wait of their summed mean with the probability of either (the lumped form): the residual
    # here 3.76 s against 3.26 s.
    rng = np.random.default_rng(2)
    n = 400_000
    fixed, waits = 4.0, [(0.6, 0.5), (0.9, 0.15)]
    h = np.full(n, fixed)
    for w, p in waits:
        h += np.where(rng.random(n) < p, rng.exponential(w / p, n), 0.0)
    m1, m2 = h.mean(), (h**2).mean()
    want = m2 / (2 * m1)
    cov = np.cov(h, h**2)
    grad = np.array([-m2 / (2 * m1**2), 1 / (2 * m1)])
    se = math.sqrt(grad @ cov @ grad / n)
    got = float(_residual_hold(np.array([fixed]), [(np.array([w]), np.array([p])) for w, p in waits])[0])
    assert abs(got - want) < 4 * se, (got, want, se)
    p_any = 1 - (1 - 0.5) * (1 - 0.15)
    lumped = float(_residual_hold(np.array([fixed]), [(np.array([1.5]), np.array([p_any]))])[0])
    assert want - lumped > 0.25 and abs(lumped - want) > 40 * se
    # no waits: a fixed hold's residual is half of it; an empty section none
    assert _residual_hold(np.array([4.0, 0.0]), [(np.zeros(2), np.zeros(2))]) == pytest.approx([2.0, 0.0])


def test_end_wait_variance_of_waits_in_turn_against_monte_carlo():
    # The spread of the wait at a section's end that the meeting term (remeet.meet_spread) takes for the ways'
    # holds, Σ_k w_k² (2 / p_k − 1), is that of the same two waits in turn as the residual holds' (one law in
    # one home): by Monte Carlo (400,000 draws; σ of a sample variance, √((μ4 − σ⁴) / n)). The lumped form the
    # meeting term used before, one wait of the summed mean with the probability of either, is off by > 20 σ.
    rng = np.random.default_rng(4)
    n = 400_000
    waits = [(0.6, 0.5), (0.9, 0.15)]
    y = np.zeros(n)
    for w, p in waits:
        y += np.where(rng.random(n) < p, rng.exponential(w / p, n), 0.0)
    want = y.var()
    se = math.sqrt((np.mean((y - y.mean()) ** 4) - want**2) / n)
    got = float(_end_wait_variance([(np.array([w]), np.array([p])) for w, p in waits])[0])
    assert abs(got - want) < 4 * se, (got, want, se)
    p_any = 1 - (1 - 0.5) * (1 - 0.15)
    lumped = 1.5**2 * (2 / p_any - 1)
    assert abs(lumped - want) > 20 * se, (lumped, want, se)
    # a part that never happens adds nothing; no parts, no spread
    assert _end_wait_variance([(np.array([0.0, 2.0]), np.array([0.0, 0.0]))]) == pytest.approx([0.0, 0.0])


def _tandem_with_others(lam, tau, c, d, lam_o, d_o, n, seed):
    """`_tandem` with a second Poisson stream (rate λ_o, service d_o) reaching the FIFO server directly.
    Per robot of the lane stream: entry wait X, end wait Y had it entered at once (the server's workload
    then, or its predecessor's start + d, whichever is later: it cannot pass it on the section), total."""
    import bisect

    rng = np.random.default_rng(seed)
    a = np.cumsum(rng.exponential(1 / lam, n))
    o = np.cumsum(rng.exponential(1 / lam_o, int(lam_o * a[-1] * 1.1) + 10))
    s, x, y, tot = np.empty(n), np.zeros(n), np.zeros(n), np.zeros(n)
    times, frees = [-np.inf], [-np.inf]  # arrivals at the server in order, its free time after each
    k = 0

    def arrive(t, service):
        start = max(t, frees[-1])
        times.append(t)
        frees.append(start + service)
        return start

    for i in range(n):
        x[i] = max((s[i - c] if i >= c else -np.inf) - a[i], 0.0)
        end = a[i] + x[i] + tau
        while o[k] < end:
            arrive(o[k], d_o)
            k += 1
        t_h = a[i] + tau
        y[i] = max(max(frees[bisect.bisect_left(times, t_h) - 1], s[i - 1] + d if i else -np.inf) - t_h, 0.0)
        s[i] = arrive(end, d)
        tot[i] = s[i] - a[i] - tau
    return x, y, tot


@pytest.mark.parametrize("lam, tau, d, lam_o", [(0.05, 10.0, 5.0, 0.06), (0.2, 6.0, 2.0, 0.1),
                                                (0.15, 6.0, 2.0, 0.2), (0.1, 6.0, 2.0, 0.15)])
def test_spill_back_overlap_less_the_other_streams_work(lam, tau, d, lam_o):
    # A second stream reaching the server while a robot waits to enter the two-lane section queues ahead
    # of it: the overlap X + Y − total is smaller than the tandem's min(E X, E Y). _spill_back takes
    # (1 − ρ_o) of it; by brute force (100,000 robots, ρ_o = 0.2–0.4, ρ 0.5–0.7) that is closer to the
    # overlap than the tandem's form (it is −17 … +13 % off, the tandem's form +26 … +62 %), by ≥ 4σ
    # (σ of the overlap by 20 batch means, 2–3 % of it). Not on every set: where the lane's own stream
    # carries most of a busy server (λ = 0.1, τ = 10, d = 5, ρ_o = 0.2 of ρ = 0.7) the two are −11 / +11 %.
    x, y, tot = _tandem_with_others(lam, tau, 2, d, lam_o, d, 100_000, seed=5)
    batches = [bx.mean() + by.mean() - bt.mean() for bx, by, bt in
               zip(np.array_split(x, 20), np.array_split(y, 20), np.array_split(tot, 20))]
    overlap, se = float(np.mean(batches)), float(np.std(batches, ddof=1) / math.sqrt(20))
    tandem = float(_spill_back(np.array([x.mean()]), np.array([y.mean()]))[0])
    got = float(_spill_back(np.array([x.mean()]), np.array([y.mean()]), np.array([lam_o * d]))[0])
    assert got == pytest.approx((1 - lam_o * d) * tandem, rel=1e-12)
    assert tandem > overlap + 4 * se  # the tandem's form counts the other streams' work as absorbed
    assert abs(got - overlap) < abs(tandem - overlap) - 4 * se, (got, overlap, tandem, se)


# s -> x on two lanes and s2 -> x on one, into x (capacity 1) -> t: the robots from s that find both lanes
# held wait at s; the ones from s2 queue at s2 for its one lane, far longer
MERGE2 = doc([("s", 0, 0, "dock"), ("x", 10, 0, "crossing"), ("t", 14, 0, "dock"), ("s2", 10, 10, "dock")],
             [{"from": "s", "to": "x", "lanes": 2}, {"from": "x", "to": "t"}, {"from": "s2", "to": "x"}],
             demand=[{"from": "s", "to": "t", "share": 0.6}, {"from": "s2", "to": "t", "share": 0.4}])
MERGE2["network"]["nodes"][1]["capacity"] = 1


def test_spill_back_entry_wait_is_the_one_at_the_robots_own_origin():
    # The entry wait X of s -> x is the waits at s. The fixed point's row of origin decisions pools every
    # origin, and took s2's dock queue (8 s simulated) for s's: the s-trips' predicted wait was 1.57 s against
    # 3.39 s simulated (−54 %); from s's own waits 3.14 s, and 2.88 s with the robot ahead that waits counted as
    # the own stream's share of the holders (which makes q(s -> x, x -> t) right: 0.590 against 0.594 simulated).
    # Simulated by 20 batch means (σ ≈ 0.08 s); the fixed point's approximation is asked to be within 20 % of it.
    sc, net = _toy_open(MERGE2, 0.12, duration=400_000.0)
    s_ = net.index["s"]
    trips = sorted((r for r in simulate(sc, net)[0].completed() if r.origin == s_), key=lambda r: r.depart)
    means = np.array([b.mean() for b in np.array_split(np.array([r.wait for r in trips]), 20)])
    sim, se = means.mean(), means.std(ddof=1) / math.sqrt(len(means))
    fp = predict_congestion(sc, net, tol=1e-10)
    assert fp.status == "converged"
    k = next(i for i, od in enumerate(fp.per_od) if od.origin == "s")
    assert abs(fp.trip_wait[k] - sim) < 0.2 * sim + 4 * se, (fp.trip_wait[k], sim, se)


# s -> x and s2 -> x on two lanes each, into x (capacity 1) -> t: one M/D/1 server (D = crossing 1 s + 4 s)
# fed by two Poisson streams that the two-lane sections do not space
MERGE22 = doc([("s", 0, 0, "dock"), ("x", 10, 0, "crossing"), ("t", 14, 0, "dock"), ("s2", 10, 10, "dock")],
              [{"from": "s", "to": "x", "lanes": 2}, {"from": "x", "to": "t"}, {"from": "s2", "to": "x", "lanes": 2}],
              demand=[{"from": "s", "to": "t", "share": 0.5}, {"from": "s2", "to": "t", "share": 0.5}])
MERGE22["network"]["nodes"][1]["capacity"] = 1


@pytest.mark.parametrize("lam", [0.12, 0.14])
def test_robot_ahead_waiting_is_no_second_holder_of_a_one_lane_section(lam):
    # A robot arriving at the end of s -> x finds x -> t busy with the server's utilisation ρ = λ D (PASTA: the
    # two-lane section does not space the arrivals). q of one lane was the other stream's occupancy plus the
    # chance that the robot ahead had not left x -> t yet — including while it still waited for it, when x -> t
    # is held by another robot already counted: q 0.726 at ρ = 0.6, and at ρ = 0.7 no convergence (a trip wait
    # of 153 s against M/D/1's 5.83 s). The robot ahead that waits counts only as the own stream's share of the
    # holders. Closed forms: q = ρ (to 0.02, the own term's approximation), the wait ρ D / (2 (1 − ρ)) to 10 %;
    # the simulation's q within 4 binomial σ of ρ.
    sc, net = _toy_open(MERGE22, lam)
    rho = lam * 5.0
    fp = predict_congestion(sc, net, tol=1e-10)
    assert fp.status == "converged"
    b, a = _arc(net, "s", "x"), _arc(net, "x", "t")
    assert fp.q[b + 1, a] == pytest.approx(rho, abs=0.02)
    md1 = rho * 5.0 / (2 * (1 - rho))
    assert fp.trip_wait == pytest.approx([md1, md1], rel=0.1)
    mq = measured_q(net, simulate(sc, net))
    sigma = math.sqrt(rho * (1 - rho) / mq.n[b + 1, a])
    assert abs(mq.q[b + 1, a] - rho) < 4 * sigma, (mq.q[b + 1, a], rho, sigma)


def test_measured_q_alt_estimates_refusals_from_the_candidates_asked():
    # The counting of avoid-deadlocks (sim/control.py _pick), replayed with known laws: each other
    # candidate is occupied with probability o_c and, when free, refused with probability r_c, all
    # independent; the free ones are drawn ∝ 1/d and asked in turn until one is admitted. The
    # estimate q' = P(occupied) + (1 − P(occupied)) refused / asked must recover 1 − (1 − o)(1 − r);
    # counting the never-asked free ones as free (the looks alone) would not.
    from types import SimpleNamespace

    rng = np.random.default_rng(11)
    occ = [0.2, 0.5, 0.3]
    ref = [0.4, 0.1, 0.6]
    w = np.array([1 / 10, 1 / 12, 1 / 15])
    n = 60_000
    cnt = {c: [0, 0, 0, 0] for c in range(3)}  # looks, not free, asked, refused
    for _ in range(n):
        free = [c for c in range(3) if rng.random() >= occ[c]]
        refused = set()
        while free:
            p = w[free] / w[free].sum()
            c = free[int(rng.choice(len(free), p=p))]
            if rng.random() < ref[c]:
                refused.add(c)
                free.remove(c)
            else:
                cnt[c][2] += 1
                break
        for c in range(3):
            cnt[c][0] += 1
            occupied = c not in free and c not in refused
            if occupied or c in refused:
                cnt[c][1] += 1
            if c in refused:
                cnt[c][2] += 1
                cnt[c][3] += 1
    net = _net(THREE)
    arcs = [_arc(net, "s", m) for m in ("m1", "m2", "m3")]
    res = SimpleNamespace(decisions={}, wait_choices={}, alt_checks={(-1, arcs[c]): cnt[c] for c in range(3)})
    mq = measured_q(net, [res])
    for c in range(3):
        want = 1 - (1 - occ[c]) * (1 - ref[c])
        se = math.sqrt(want * (1 - want) / n) * 3  # σ of a share of n looks; the ratio estimate is noisier: 3×
        assert abs(mq.q_alt[0, arcs[c]] - want) < 4 * se, (c, mq.q_alt[0, arcs[c]], want)
    naive = [cnt[c][1] / cnt[c][0] for c in range(3)]
    assert max(abs(naive[c] - (1 - (1 - occ[c]) * (1 - ref[c]))) for c in range(3)) > 0.05


def test_fixed_point_with_sampled_pairs_stays_finite():
    # Monte Carlo pairs miss arcs from one iterate to the next while the damped q still blocks
    # them; an all-occupied wait must then use the plain release rate, not 1 / 0
    sc = parse_scenario(hall_document(3, 3, lanes=2))
    sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={"mode": "open", "arrival_rate": 0.6})})
    fp = predict_congestion(sc, max_states=1, samples=300, tol=1e-3, max_iter=40)
    assert fp.status in ("converged", "not converged")
    assert np.all(np.isfinite(fp.trip_time)) and np.all(np.isfinite(fp.hold))
    assert 0.2 < fp.max_utilisation < 0.6


def test_measured_q_per_target_by_hand_and_pooled_unchanged():
    # Two targets at one (arrival arc, candidate): to t1, 100 looks, 30 not free of which 20 refused, 50
    # asked; to t2, 300 looks, 60 not free, none refused, 40 asked. Per target q' = P(occ) + (1 − P(occ))
    # refused / asked: t1 0.1 + 0.9 · 0.4 = 0.46, t2 0.2; pooled (400 looks, 70 occupied, 20 of 90 refused)
    # 0.175 + 0.825 · 2/9. q of the first section: t1 3 of 10, t2 1 of 40; pooled 4 of 50. An entry no
    # trip to t2 looked at keeps the pooled value.
    from types import SimpleNamespace

    net = _net(THREE)
    t1, t2 = net.index["m1"], net.index["t"]
    a, c, e = _arc(net, "s", "m1"), _arc(net, "s", "m2"), _arc(net, "s", "m3")
    res = SimpleNamespace(
        decisions={(-1, a): [50, 4]}, wait_choices={},
        alt_checks={(-1, c): [400, 90, 90, 20], (-1, e): [10, 5, 0, 0]},
        target_decisions={(-1, a, t1): [10, 3], (-1, a, t2): [40, 1]},
        target_alt_checks={(-1, c, t1): [100, 30, 50, 20], (-1, c, t2): [300, 60, 40, 0], (-1, e, t1): [10, 5, 0, 0]})
    plain = measured_q(net, [res])
    mq = measured_q(net, [res], by_target=True)
    assert np.array_equal(mq.q, plain.q) and np.array_equal(mq.q_alt, plain.q_alt)  # the pooled law as before
    assert mq.q[0, a] == pytest.approx(4 / 50, abs=1e-15)
    assert mq.q_alt[0, c] == pytest.approx(0.175 + 0.825 * 2 / 9, abs=1e-15)
    q1, qa1 = mq.for_target(t1)
    q2, qa2 = mq.for_target(t2)
    assert q1[0, a] == pytest.approx(0.3, abs=1e-15) and q2[0, a] == pytest.approx(1 / 40, abs=1e-15)
    assert qa1[0, c] == pytest.approx(0.46, abs=1e-15) and qa2[0, c] == pytest.approx(0.2, abs=1e-15)
    assert qa1[0, e] == pytest.approx(0.5, abs=1e-15) and qa2[0, e] == plain.q_alt[0, e]  # t2 never looked
    q0, qa0 = mq.for_target(net.index["s"])  # no trips to s: pooled
    assert q0 is mq.q and qa0 is mq.q_alt


def test_simulation_counts_per_target_sum_to_the_pooled_counts():
    sc = parse_scenario(hall_document(3, 3, lanes=2))
    sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={
        "mode": "open", "arrival_rate": 0.9, "duration": 2300, "warmup": 300})})
    res = simulate(sc, RoadNetwork(sc))[0]
    assert res.alt_checks and any(v[3] for v in res.alt_checks.values())  # refusals happened
    for per, pooled in ((res.target_decisions, res.decisions), (res.target_alt_checks, res.alt_checks)):
        total: dict = {}
        for (b, a, t), v in per.items():
            acc = total.setdefault((b, a), [0] * len(v))
            for i, x in enumerate(v):
                acc[i] += x
        assert total == {k: list(v) for k, v in pooled.items()}
    dests = {t for (_b, _a, t) in res.target_decisions}
    assert dests <= {r.destination for r in res.trips}


def test_refusal_lasts_a_busy_period_of_its_cycle_makers():
    """`_refusal_busy`: robots closing a cycle arrive as a Poisson stream of rate Λ and stay H (fixed, or
    exponential: the M/G/∞ busy period depends on the mean hold only); the refusal lasts while one is
    there. Monte Carlo of those busy periods against B = H (e^X − 1) / X, X = ΛH = −ln(1 − r), 4 σ."""
    from robotraffic.loads.congestion.refusals import _refusal_busy

    rng = np.random.default_rng(21)
    for lam, h, law in [(0.1, 4.0, "fixed"), (0.3, 4.0, "fixed"), (0.25, 6.0, "exponential")]:
        n_arr = 400_000
        t = np.cumsum(rng.exponential(1 / lam, n_arr))
        hold = np.full(n_arr, h) if law == "fixed" else rng.exponential(h, n_arr)
        end = np.maximum.accumulate(t + hold)  # the system empties when every robot so far has left
        gaps = t[1:] > end[:-1]  # arrival n + 1 finds the system empty: a busy period ended before it
        starts = np.concatenate([[0], np.flatnonzero(gaps) + 1])
        stops = np.concatenate([np.flatnonzero(gaps), [n_arr - 1]])
        busy = (end[stops] - t[starts])[:-1]  # the last one may be cut
        x = lam * h
        r = 1 - math.exp(-x)
        got = float(_refusal_busy(np.array([r]), np.array([h]))[0])
        assert abs(got - h * math.expm1(x) / x) < 1e-9 * got  # the closed form as written
        assert abs(busy.mean() - got) < 4 * busy.std() / math.sqrt(len(busy)), (lam, h, law, busy.mean(), got)
    assert float(_refusal_busy(np.array([0.0]), np.array([3.0]))[0]) == pytest.approx(3.0)  # r → 0: one hold


def test_all_occupied_wait_ends_at_the_first_takeable_candidate():
    """`_admitted_rates`: a robot that found every candidate not free takes the first that is free and
    admitted. Monte Carlo of the mechanism, independent of the formula: candidate c is occupied at the start
    with probability π = q / (1 − (1 − q)(1 − r)), frees after Exp(μ_c), is then refused with probability
    r_c and becomes admissible after the refusal's busy period; else it is free but refused from the start.
    Per state the mean time until c is takeable is the formula's T_occ = 1/μ + r B and T_ref = B (4 σ); the
    decision rule fed the rates takes c with probability ρ_c / Σ ρ and waits 1 / Σ ρ (to 1e-12)."""
    from robotraffic.loads.congestion.decisions import _Decisions
    from robotraffic.loads.congestion.refusals import _admitted_rates, _refusal_busy
    from robotraffic.shortest_ways import SswCache

    net = _net(THREE)
    m = net.n_arcs
    arcs = [_arc(net, "s", x) for x in ("m1", "m2", "m3")]  # m1: a*
    mu = np.array([0.4, 0.9, 0.6])  # releases per second
    r = np.array([0.1, 0.7, 0.35])  # refused: a* by its own law, the others by theirs
    q_occ = np.array([0.5, 0.2, 0.4])
    h = np.array([3.0, 5.0, 4.0])  # mean hold of the cycle makers
    release = np.ones((m + 1, m))
    ref_first, ref_other = np.zeros((m + 1, m)), np.zeros((m + 1, m))
    occupied = np.zeros((m + 1, m))
    hold = np.ones((m + 1, m))
    for a, mu_c, r_c, q_c, h_c in zip(arcs, mu, r, q_occ, h):
        release[0, a], occupied[0, a], hold[0, a] = mu_c, q_c, h_c
        ref_first[0, a] = r_c if a == arcs[0] else 0.9  # entries never read as the other kind: anything
        ref_other[0, a] = r_c if a != arcs[0] else 0.9
    rate_other, rate_first = _admitted_rates(release, ref_first, ref_other, occupied, hold)
    rho = np.array([rate_first[0, arcs[0]], rate_other[0, arcs[1]], rate_other[0, arcs[2]]])
    # the mechanism, per candidate and state
    rng = np.random.default_rng(12)
    n = 200_000
    busy = _refusal_busy(r, h)
    pi = q_occ / (1 - (1 - q_occ) * (1 - r))
    for j in range(3):
        # one law for the refusal's length with mean B: exponential (only its mean enters the formula)
        t_occ = rng.exponential(1 / mu[j], n) + (rng.random(n) < r[j]) * rng.exponential(busy[j], n)
        t_ref = rng.exponential(busy[j], n)
        assert abs(t_occ.mean() - (1 / mu[j] + r[j] * busy[j])) < 4 * t_occ.std() / math.sqrt(n)
        assert abs(t_ref.mean() - busy[j]) < 4 * t_ref.std() / math.sqrt(n)
        assert rho[j] == pytest.approx(pi[j] / (1 / mu[j] + r[j] * busy[j]) + (1 - pi[j]) / busy[j], rel=1e-12)
    # no refusal: the release rates themselves
    plain = _admitted_rates(release, np.zeros((m + 1, m)), np.zeros((m + 1, m)), occupied, hold)
    assert np.array_equal(plain[0], release) and np.array_equal(plain[1], release)
    # the decision rule: every candidate not free, the first takeable one is taken
    q = np.ones((m + 1, m))
    dec = _Decisions(net, SswCache(net), net.index["t"], q, q, rate_other, None, "shortest")
    dec.rate_first = rate_first
    dec.wait_rate, dec.wait_rate_first = rate_other, rate_first
    res = congestion_loads(net, "s", "t", decisions=dec, method="exact")
    got = np.array([res.node_xi[net.index[x]] for x in ("m1", "m2", "m3")])
    assert np.allclose(got, rho / rho.sum(), rtol=0, atol=1e-12)
    assert res.waits[-1][1] / res.waits[-1][0] == pytest.approx(1 / rho.sum(), rel=1e-12)


def test_refusal_hold_is_the_sojourn_on_the_movers_plan():
    """`_refusal_holds`: how long a robot that makes a refusal stays one — its sojourn on the stretch of
    the mover's plan where it stands. Monte Carlo of robots on a stretch of three sections: they join at
    section i at rate e_i, hold H_i there, go on to the next with probability p_i, else leave; the mean
    sojourn of a joining robot against the formula fed the flows λ_i and λ_{i-1,i} those robots make
    (and the other turns' flows that leave the stretch), within 4 σ."""
    from robotraffic.loads.congestion.refusals import _refusal_holds

    e = np.array([0.2, 0.1, 0.05])  # joining per second
    p = np.array([0.6, 0.3])  # going on to the next section of the stretch
    h = np.array([4.0, 2.5, 6.0])  # hold per section, seconds
    lam = np.zeros(3)
    lam[0] = e[0]
    lam[1] = e[1] + p[0] * lam[0]
    lam[2] = e[2] + p[1] * lam[1]
    plan = [3, 4, 5]  # arcs of the stretch (arc 0: c, the mover's candidate; 1, 2: other arcs)
    m = 6
    lam_arc = np.zeros(m)
    hold = np.ones(m)
    lam_arc[plan], hold[plan] = lam, h
    turn = {(3, 4): p[0] * lam[0], (4, 5): p[1] * lam[1], (3, 1): (1 - p[0]) * lam[0], (0, 3): 0.07}

    class Plans:  # the one query of _Refusals the function makes
        targets = [9]

        def mover_plan(self, b, c, t):
            return plan if (b, c) == (-1, 0) else []

    got = _refusal_holds(Plans(), [(-1, 0), (-1, 2)], lam_arc, turn, hold, m)[9]
    assert got[0, 2] == hold[2]  # no plan: the candidate's own hold
    rng = np.random.default_rng(4)
    n = 200_000
    start = rng.choice(3, size=n, p=e / e.sum())
    sojourn = np.zeros(n)
    alive = np.ones(n, dtype=bool)
    for i in range(3):  # a robot that joined at i or came from i - 1 holds section i, then maybe goes on
        here = alive & (start <= i)
        sojourn[here] += h[i]
        if i < 2:
            leave = here & (rng.random(n) >= p[i])
            alive &= ~leave
    assert abs(got[0, 0] - sojourn.mean()) < 4 * sojourn.std() / math.sqrt(n), (got[0, 0], sojourn.mean())
    assert abs(got[0, 0] - float(np.dot(lam, h)) / e.sum()) < 1e-12  # Little, as the formula says


def test_monte_carlo_sigma_of_q_is_the_spread_over_seeds():
    """`_mc_sigma_q` (the binomial standard error of the others' occupancy term of q from a sampled pair)
    against brute force: the spread of that term over 60 independent seeds. The sample SD of 60 draws has
    a relative standard error 1/sqrt(2·59) = 0.092; the pooled ratio over the turns is held to 4 of them."""
    # the mean field's iteration: the fleet's fluctuation (tested apart) would only add two fixed points a call
    from robotraffic.loads.congestion.fixed_point import _mc_sigma_q

    sc = parse_scenario(hall_document(3, 3))
    net = RoadNetwork(sc)
    fp = predict_congestion(sc.model_copy(update={"simulation": sc.simulation.model_copy(
        update={"mode": "open", "arrival_rate": 0.3})}), fluctuation=False)
    o, d, _ = sc.od_pairs()[0]
    hold = np.ones(net.n_arcs)
    runs = [congestion_loads(net, o, d, fp.q, method="monte-carlo", samples=400, seed=k) for k in range(60)]
    keys = sorted({k for r in runs for k in r.turns})
    est = np.array([[r.arc_traversals[a] - r.turns.get((b, a), 0.0) for b, a in keys] for r in runs])
    emp = est.std(axis=0, ddof=1)
    # the formula from each run's own estimates, averaged over the runs (σ² is what it estimates)
    pred = np.sqrt(np.mean([[_mc_sigma_q([r], [1.0], [k], hold, [-1] * net.n_arcs)[k] ** 2 for k in keys]
                            for r in runs], axis=0))
    use = pred > 0
    assert use.sum() >= 5
    ratio = math.sqrt(float(np.sum(emp[use] ** 2) / np.sum(pred[use] ** 2)))
    assert abs(ratio - 1) < 4 / math.sqrt(2 * 59), ratio


def test_fixed_point_with_sampled_pairs_stops_within_their_noise():
    """With every pair sampled the iteration stops once each change of q is within NOISE_Z κ σ (σ the
    sampled pairs' standard error of q): the status says so, and the answer is the exact enumeration's
    within that bound."""
    # the mean field's iteration: the fleet's fluctuation (tested apart) would only add two fixed points a call
    from robotraffic.loads.congestion import fixed_point as C

    sc = parse_scenario(hall_document(3, 3))
    sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={"mode": "open", "arrival_rate": 0.3})})
    exact = predict_congestion(sc, fluctuation=False)
    assert exact.status == "converged" and exact.noise == 0.0 and not exact.within_noise
    fp = predict_congestion(sc, max_states=1, samples=2000, max_iter=60, fluctuation=False)
    assert fp.status == "converged" and fp.within_noise and fp.noise > 0
    assert fp.status_text.startswith("converged within the Monte Carlo noise σ = ")
    assert fp.iterations < 60
    kappa = math.sqrt(1 + 0.7**2 / (1 - 0.3**2))
    assert float(np.max(np.abs(fp.q - exact.q))) < C.NOISE_Z * kappa * fp.noise
    from robotraffic.report.congestion_tables import congestion_markdown

    assert "converged within the Monte Carlo noise σ = " in congestion_markdown(fp, [], [], None)
    assert "within the Monte Carlo noise" not in congestion_markdown(exact, [], [], None)


def _fork(p: float, lam: float) -> dict:
    # CHAIN2 with a second exit: s -> x on two lanes, x (capacity 1) -> t1 or -> t2 (one lane each, held 5 s),
    # a share p of the trips bound for t1
    d = doc([("s", 0, 0, "dock"), ("x", 10, 0, "crossing"), ("t1", 14, 0, "dock"), ("t2", 10, 4, "dock")],
            [{"from": "s", "to": "x", "lanes": 2}, {"from": "x", "to": "t1"}, {"from": "x", "to": "t2"}],
            demand=[{"from": "s", "to": "t1", "share": p}, {"from": "s", "to": "t2", "share": 1 - p}])
    d["network"]["nodes"][1]["capacity"] = 1
    d["seed"] = 3
    d["simulation"] = {"mode": "open", "arrival_rate": lam, "duration": 100_000, "warmup": 500,
                       "crossing_time": 1.0, "routing": "shortest-unless-occupied"}
    return d


@pytest.mark.parametrize("p, lam", [(0.5, 0.1), (0.9, 0.12)])
def test_spill_back_overlap_only_between_robots_bound_for_the_same_exit(p, lam, monkeypatch):
    # The tandem identity (max(X, Y), not X + Y) needs one queue at the section's end. With two exits a robot
    # waiting for its exit does not hold up the one beside it bound for the other, so the overlap is taken with
    # the probability p² + (1 − p)² that two robots there are bound for the same exit (the turn shares are
    # exactly p and 1 − p here: there is no other way). Against the simulation (batch means, 20 batches),
    # this is nearer than the overlap for every robot by more than 2σ, and within 10 % of the simulated wait
    # (measured: 2.23 s against 2.18 ± 0.06 at p = 0.5; 3.50 s against 3.50 ± 0.11 at p = 0.9; the overlap for
    # every robot 1.67 s and 2.73 s).
    import robotraffic.loads.congestion.fixed_point as cong

    sc = parse_scenario(_fork(p, lam))
    net = RoadNetwork(sc)
    b = _arc(net, "s", "x")

    def mean_wait(fp):
        return sum(r * w for r, w in zip(fp.rates, fp.trip_wait)) / sum(fp.rates)

    fp = predict_congestion(sc, net, tol=1e-10)
    assert fp.status == "converged"
    assert fp.terms["same_exit"][b] == pytest.approx(p**2 + (1 - p) ** 2, abs=1e-9)
    assert fp.terms["absorbed"][b] > 0
    monkeypatch.setattr(cong, "SAME_EXIT", False)
    fp_all = predict_congestion(sc, net, tol=1e-10)
    assert fp_all.terms["same_exit"][b] == 1.0
    trips = sorted(simulate(sc, net)[0].completed(), key=lambda r: r.depart)
    means = np.array([x.mean() for x in np.array_split(np.array([r.wait for r in trips]), 20)])
    sim, se = means.mean(), means.std(ddof=1) / math.sqrt(len(means))
    assert abs(mean_wait(fp) - sim) < abs(mean_wait(fp_all) - sim) - 2 * se, (mean_wait(fp), mean_wait(fp_all), sim, se)
    assert abs(mean_wait(fp) - sim) < 0.1 * sim, (mean_wait(fp), sim)
