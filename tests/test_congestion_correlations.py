"""Correlations the congestion fixed point counts beyond independent streams (issue 11): a diverted robot
meeting its blocker again, the own stream behind a single-lane section and behind a one-lane feeder, and the
refusals given that a* is held. Each against the fleet simulation where the model is exact in the limit of
light traffic (tolerance: 4 binomial σ of the simulated share), or against a closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

from helpers import doc
from robotraffic.loads.congestion import fixed_point, measured_q, predict_congestion
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.shortest_ways import SswCache
from robotraffic.sim import simulate


def _arc(net, a, b):
    return net.arc_of[(net.index[a], net.index[b])]


def _open(nodes, edges, demand, rate, trips, seed=5, **sim):
    d = doc(nodes, edges, demand=demand,
            simulation={"mode": "open", "duration": 300 + trips / rate, "warmup": 300, "arrival_rate": rate,
                        "speed": 1.0, "routing": "shortest-unless-occupied", **sim}, seed=seed)
    sc = parse_scenario(d)
    return sc, RoadNetwork(sc)


def _sigma(p: float, n: float) -> float:
    return math.sqrt(max(p * (1 - p), 1e-12) / n)


# --------------------------------------------------------------------------- the blocker met again

# Dock y, two ways of 20 m to x (y→m1→x, y→m2→x, one lane each, one way), x→T 5 m to dock T; no crossing
# time. The plan takes one way; a robot that finds its first section held (10 m: 10 s) by the robot ahead
# takes the other and reaches x exactly when the one ahead would have, plus the age e of that robot on the
# section, uniform on [0, 10 s) for a Poisson arrival (the section holds one robot, for a fixed time). It finds
# x→T (5 s) still held by it when e < 5 s: with probability 1/2 in the limit of light traffic, where no other
# robot can be there (the one behind on the first way left y at least 10 s later).
MERGE_NODES = [("y", 0, 0, "dock"), ("m1", 6, 8), ("m2", 6, -8), ("x", 12, 0), ("T", 17, 0, "dock")]
MERGE_EDGES = [{"from": "y", "to": "m1", "oneway": True}, {"from": "m1", "to": "x", "oneway": True},
               {"from": "y", "to": "m2", "oneway": True}, {"from": "m2", "to": "x", "oneway": True},
               {"from": "x", "to": "T", "oneway": True}]


def test_a_diverted_robot_meets_its_blocker_where_their_ways_merge(monkeypatch):
    from robotraffic.loads.congestion import remeet

    sc, net = _open(MERGE_NODES, MERGE_EDGES, [{"from": "y", "to": "T", "share": 1.0}], 0.01, 20_000,
                    crossing_time=0.0)
    fp = predict_congestion(sc, net, cache=SswCache(net))
    assert fp.status == "converged"
    mq = measured_q(net, simulate(sc, net))
    t = net.index["T"]
    q_first = fixed_point.decision_inputs(t, fp.q, fp.terms["wait_rate"], fp.terms["meet"], None, {}, {}, {},
                                          {})[0]
    a = _arc(net, "x", "T")
    merges = [_arc(net, "m1", "x"), _arc(net, "m2", "x")]
    diverted = min(merges, key=lambda b: mq.n[b + 1, a])  # the way the plan does not take
    straight = max(merges, key=lambda b: mq.n[b + 1, a])
    for b in (diverted, straight):
        n, sim_q = mq.n[b + 1, a], mq.q[b + 1, a]
        assert n > 1000
        assert abs(q_first[b + 1, a] - sim_q) <= 4 * _sigma(sim_q, n), (b, q_first[b + 1, a], sim_q, n)
    # the independent streams alone (the others' time average) miss it by far
    n, sim_q = mq.n[diverted + 1, a], mq.q[diverted + 1, a]
    assert sim_q - fp.q[diverted + 1, a] > 20 * _sigma(sim_q, n)
    # the closed form with the ways' times fixed (the waits' spread left out): H(x→T) / H(first section), to the
    # damped iteration's convergence
    monkeypatch.setattr(remeet, "MEET_SPREAD", False)
    fixed_times = predict_congestion(sc, net, cache=SswCache(net))
    assert fixed_times.terms["meet"][t][diverted + 1, a] == pytest.approx(0.5, abs=1e-4)


def test_meet_probability_is_the_overlap_of_the_age_with_the_hold():
    from robotraffic.loads.congestion.remeet import meet_probability, meet_spread

    rng = np.random.default_rng(3)
    for d0, age, hold in [(0.0, 10.0, 5.0), (-3.0, 10.0, 5.0), (4.0, 6.0, 5.0), (12.0, 10.0, 5.0), (-20.0, 10.0, 5.0)]:
        e = rng.uniform(0.0, age, 200_000)
        mc = float(np.mean((d0 + e >= 0) & (d0 + e < hold)))
        assert abs(meet_probability(d0, age, hold) - mc) <= 4 * _sigma(mc, e.size) + 1e-12, (d0, age, hold)
        # with Δ0 normal around its mean (the waits of the two ways): 16-point quadrature of a piecewise-linear
        # function, exact to far below the Monte Carlo's σ here
        for sd in (1.0, 4.0):
            d = d0 + sd * rng.standard_normal(e.size)
            mc = float(np.mean((d + e >= 0) & (d + e < hold)))
            assert abs(meet_spread(d0, sd, age, hold) - mc) <= 4 * _sigma(mc, e.size) + 2e-3, (d0, sd, age, hold)


# --------------------------------------------------------------------------- the own stream behind a single lane

# Dock D, a single-lane spur D–x (8 m) that robots from E use inbound to D, then x→T (12 m). A robot from D
# that waited for the spur behind a robot of its own direction reaches x 8 s (+ the crossing) after it and
# finds it still on x→T; one that waited behind a robot coming in left the one ahead of it at least that
# robot's traversal earlier, and does not. Half the trips D→T, half E→D.
SPUR_NODES = [("D", 0, 0, "dock"), ("x", 8, 0), ("T", 20, 0, "dock"), ("E", 8, 12, "dock")]
SPUR_EDGES = [{"from": "D", "to": "x", "single_lane": True}, {"from": "x", "to": "T"}, {"from": "E", "to": "x"}]


@pytest.mark.parametrize("rate", [0.01, pytest.param(0.02, marks=pytest.mark.slow)])
def test_the_own_stream_behind_a_single_lane_spur_counts_only_waits_in_its_own_direction(rate, monkeypatch):
    sc, net = _open(SPUR_NODES, SPUR_EDGES, [{"from": "D", "to": "T", "share": 0.5},
                                             {"from": "E", "to": "D", "share": 0.5}], rate, 10_000, seed=3,
                    crossing_time=1.0)
    mq = measured_q(net, simulate(sc, net))
    b, a = _arc(net, "D", "x"), _arc(net, "x", "T")
    n, sim_q = mq.n[b + 1, a], mq.q[b + 1, a]
    fp = predict_congestion(sc, net, cache=SswCache(net))
    assert abs(fp.q[b + 1, a] - sim_q) <= 4 * _sigma(sim_q, n), (fp.q[b + 1, a], sim_q, n)
    # counting every wait for the spur as one behind the robot ahead: far above (0.110 against 0.062 at 0.01)
    monkeypatch.setattr(fixed_point, "OWN_DIRECTION_WAITS", False)
    old = predict_congestion(sc, net, cache=SswCache(net))
    assert old.q[b + 1, a] - sim_q > 10 * _sigma(sim_q, n)


# --------------------------------------------------------------------------- spaced by a one-lane feeder

# Dock S, a one-lane section f = S→u (12 m), a two-lane b = u→v (10 m), a one-lane a = v→T (7 m) to dock T;
# no crossing time. The robot behind enters f only when the one ahead has left it, so it reaches v at least
# 12 s after it, when the one ahead (7 s on a) is gone: a is never found held. Without the spacing, b's two
# lanes would let the robots follow at once (an exponential gap): q = 1 − e^{−λ·7} or so.
FEED_NODES = [("S", 0, 0, "dock"), ("u", 12, 0), ("v", 22, 0), ("T", 29, 0, "dock")]
FEED_EDGES = [{"from": "S", "to": "u", "oneway": True}, {"from": "u", "to": "v", "oneway": True, "lanes": 2},
              {"from": "v", "to": "T", "oneway": True}]


@pytest.mark.parametrize("lanes_a", [1, 2])
def test_robots_from_a_one_lane_feeder_stay_spaced_on_a_section_of_two_lanes(lanes_a, monkeypatch):
    # with a of two lanes the robot ahead would have to share it with another: q = 0 with or without spacing,
    # but the feeder's law must still say "nobody else" (b has no other feeder: a sub-stream of rate 0 — a
    # stranger's layout once got q = 0.91 there, the fixed point swinging with period two)
    edges = [dict(e) for e in FEED_EDGES]
    edges[-1]["lanes"] = lanes_a
    sc, net = _open(FEED_NODES, edges, [{"from": "S", "to": "T", "share": 1.0}], 0.05, 4_000, crossing_time=0.0)
    _never_held(sc, net, _arc(net, "u", "v"), _arc(net, "v", "T"), 3000,
                "FEEDER_SPACING" if lanes_a == 1 else None, monkeypatch)


def _never_held(sc, net, b: int, a: int, min_decisions: int, term: str | None, monkeypatch) -> None:
    """The simulation finds a never held at the decisions after b (more than ``min_decisions`` of them); the fixed
    point converges and expects fewer than a tenth of one to; with its ``term`` (a flag of fixed_point) off, ten or
    more (the simulation's none would then have probability e^{-10})."""
    mq = measured_q(net, simulate(sc, net))
    n, k = mq.n[b + 1, a], mq.q[b + 1, a] * mq.n[b + 1, a]
    assert n > min_decisions and k == 0
    fp = predict_congestion(sc, net, cache=SswCache(net))
    assert fp.status == "converged"
    assert fp.q[b + 1, a] * n < 0.1
    if term is not None:
        monkeypatch.setattr(fixed_point, term, False)
        old = predict_congestion(sc, net, cache=SswCache(net))
        assert old.q[b + 1, a] * n > 10


def test_a_sub_stream_without_robots_puts_nobody_ahead():
    from robotraffic.loads.congestion.blocking import _own_law, _own_mix, _p_within

    assert _own_law(2, 1.0, 1.0, 0.0, 0.0, 13.0, 0.2, 2.8) == [1.0, 0.0, 0.0]
    one = _own_mix([(1.0, [(6.0, 0.01, 0.0)])], 2, 0.7, 13.0, 0.2, 2.8, 14.0)
    with_empty = _own_mix([(1.0, [(6.0, 0.01, 0.0), (1.0, 0.0, 0.0)])], 2, 0.7, 13.0, 0.2, 2.8, 14.0)
    assert with_empty[0] == pytest.approx(one[0], abs=1e-15)
    assert with_empty[2] == pytest.approx(one[2], abs=1e-12)
    assert one[0] == pytest.approx(0.7 * _p_within(6.0, 0.01, 0.0, 13.0, 0.2, 2.8), abs=1e-15)


# --------------------------------------------------------------------------- refusals given a* held


def _loop_refusals():
    # The mover comes by b = x→y bound for dock P, below y on a single-lane spur (its first section a*). The
    # other candidate c = y→z leads round the loop z→w→y and down the spur: a robot coming up the spur (P→y)
    # bound for dock R (off z) holds a slot of the mover's new plan and its own plan passes c — a cycle of two.
    from robotraffic.loads.congestion.refusals import _Refusals

    nodes = [("Q", -10, 0, "dock"), ("x", 0, 0), ("y", 10, 0), ("z", 20, 0), ("w", 15, 8), ("P", 10, -6, "dock"),
             ("R", 30, 0, "dock")]
    d = doc(nodes, [{"from": "Q", "to": "x"}, {"from": "x", "to": "y"}, {"from": "y", "to": "z", "oneway": True},
                    {"from": "z", "to": "w", "oneway": True}, {"from": "w", "to": "y", "oneway": True},
                    {"from": "y", "to": "P", "single_lane": True}, {"from": "z", "to": "R"}])
    for nd in d["network"]["nodes"]:  # crossings of capacity 1, so that the plans reach past them
        if nd["id"] in ("x", "y", "z", "w"):
            nd["capacity"] = 1
    net = RoadNetwork(parse_scenario(d))
    secs = [net.sections[int(s)] for s in net.arc_section]
    key: dict = {}
    slot_of = np.array([key.setdefault(("sec", secs[a].index) if secs[a].single_lane else ("arc", a), len(key))
                        for a in range(net.n_arcs)])
    limited = [c is not None for c in net.capacity]
    targets = sorted(net.index[v] for v in ("P", "Q", "R"))
    return net, _Refusals(net, SswCache(net), slot_of, limited, targets), targets


def test_refusal_given_a_held_counts_the_robot_on_the_spur_coming_the_other_way(monkeypatch):
    from robotraffic.loads.congestion import refusals

    net, rf, targets = _loop_refusals()
    b, c, t = _arc(net, "x", "y"), _arc(net, "y", "z"), net.index["P"]
    assert rf.first_arc(b, t) == _arc(net, "y", "P")
    occ = np.zeros((net.n_arcs, len(targets)))
    col = {v: targets.index(net.index[v]) for v in ("P", "Q", "R")}
    occ[_arc(net, "P", "y"), col["R"]] = 0.3  # up the spur, then through c: closes a cycle of two
    occ[_arc(net, "P", "y"), col["Q"]] = 0.2  # up the spur, then back west: does not
    occ[_arc(net, "y", "P"), col["P"]] = 0.5  # down the spur to its end: waits for nothing
    _first, other, held = rf.probabilities(occ, [(b, c)])
    # Poisson robots: refused unless no robot bound for R is on the spur
    assert other[t][(b, c)] == pytest.approx(1 - math.exp(-0.3), abs=1e-12)
    # given that the spur (a*) is held: by one robot, bound for R with probability 0.3 / (0.3 + 0.2 + 0.5)
    assert held[t][(b, c)] == pytest.approx(0.3, abs=1e-12)
    # the robots coming the other way hold the same slot: without them nothing is refused
    monkeypatch.setattr(refusals, "SHARED_SLOT_HOLDERS", False)
    _net, rf2, _ = _loop_refusals()
    _f, other2, held2 = rf2.probabilities(occ, [(b, c)])
    assert other2[t].get((b, c), 0.0) == 0.0 and held2[t].get((b, c), 0.0) == 0.0


def test_the_other_candidates_see_the_refusal_given_a_held_as_often_as_a_was_held():
    # decision_inputs: not free for a* = 1 − (1 − q)(1 − r_t); looked at c, a* was held with π = q / that;
    # c refused with π r_held + (1 − π) r_plain, not free with 1 − (1 − q_c)(1 − that)
    m = 3
    q = np.zeros((m + 1, m))
    q[1, 0], q[1, 2] = 0.2, 0.1
    ref = {7: np.zeros((m + 1, m))}
    ref[7][1, 0] = 0.25
    alt, held = {7: np.zeros((m + 1, m))}, {7: np.zeros((m + 1, m))}
    alt[7][1, 2], held[7][1, 2] = 0.05, 0.6
    star = {7: np.array([-1, 0, -1, -1])}
    rate = np.ones((m + 1, m))
    q_first, q_alt, _r, _rf = fixed_point.decision_inputs(7, q, rate, {}, ref, alt, held, star,
                                                           {7: np.ones((m + 1, m))})
    nf = 1 - 0.8 * 0.75
    pi = 0.2 / nf
    assert q_first[1, 0] == pytest.approx(nf, abs=1e-15)
    assert q_alt[1, 2] == pytest.approx(1 - 0.9 * (1 - (pi * 0.6 + (1 - pi) * 0.05)), abs=1e-15)


# --------------------------------------------------------------------------- head-on on a single-lane corridor

# Docks W and E joined by a corridor of two single-lane sections W–m (20 m) and m–E (8 m) through the crossing m
# (capacity 1); half the trips W → E, half E → W. Avoid-deadlocks never lets two robots face each other on the
# corridor (each would hold the slot the other needs next), so a robot reaching m from W never finds m–E held by
# one coming the other way (those all go on into W–m); and the robot ahead of its own direction entered m–E at
# least 21 s earlier and held it 9 s. So m–E is never found held; a Poisson observer would find the robots coming
# the other way there 9 % of the time.
CORRIDOR_NODES = [("W", 0, 0, "dock"), ("m", 20, 0), ("E", 28, 0, "dock")]
CORRIDOR_EDGES = [{"from": "W", "to": "m", "single_lane": True}, {"from": "m", "to": "E", "single_lane": True}]


def test_robots_coming_the_other_way_on_a_single_lane_corridor_are_not_met_head_on(monkeypatch):
    sc, net = _open(CORRIDOR_NODES, CORRIDOR_EDGES, [{"from": "W", "to": "E", "share": 0.5},
                                                     {"from": "E", "to": "W", "share": 0.5}], 0.02, 6_000,
                    crossing_time=1.0)
    assert net.capacity[net.index["m"]] == 1 and sc.simulation.traffic_control == "avoid-deadlocks"
    _never_held(sc, net, _arc(net, "W", "m"), _arc(net, "m", "E"), 2500, "HEAD_ON", monkeypatch)
