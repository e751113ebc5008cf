"""The congestion fixed point's fleet-mode and single-lane parts (predict_congestion, issue 11) against
hand-derived flows, cycle times and light-traffic closed forms that any correct model satisfies."""

from __future__ import annotations

import math

import numpy as np
import pytest

from helpers import doc
from robotraffic.loads.congestion import measured_q, predict_congestion
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.sim import simulate

# A T: docks A, B, C around the crossing x; every way is unique (a tree), 10 m per section, so every
# trip is 20 m at 1 m/s plus 1 s to pass x: 21 s without waits.
T_NODES = [("A", 0, 0, "dock"), ("x", 10, 0), ("B", 20, 0, "dock"), ("C", 10, 10, "dock")]
T_EDGES = [{"from": "A", "to": "x"}, {"from": "x", "to": "B"}, {"from": "x", "to": "C"}]
T_TRIP = 21.0


def _t_layout(demand, **sim):
    d = doc(T_NODES, T_EDGES, demand=demand)
    d["simulation"] = {"mode": "fleet", **sim}
    return parse_scenario(d)


def _arc(net, a, b):
    return net.arc_of[(net.index[a], net.index[b])]


# --------------------------------------------------------------------------- fleet mode


def test_fleet_mode_adds_empty_trips_from_each_destination_to_each_origin_by_the_shares(monkeypatch):
    # demand A->B 2, B->C 1: origins A 2/3, B 1/3; destinations B 2/3, C 1/3. An empty trip goes
    # from the last destination d to the next origin o with probability p_dest(d) p_orig(o), none
    # when d = o (B->B): B->A 4/9, C->A 2/9, C->B 1/9, in all λ (1 - 2/3 * 1/3) = 7/9 λ. That is the robot
    # that frees first taking the next task (a backlog, or every robot busy); without a backlog the fixed
    # point follows the simulation's nearest-idle-robot dispatch (tests/test_stranger7.py), switched off here
    import robotraffic.loads.congestion.fixed_point as cong

    monkeypatch.setattr(cong, "EMPTY_BY_DISPATCH", False)
    lam = 0.01
    sc = _t_layout([{"from": "A", "to": "B", "share": 2}, {"from": "B", "to": "C", "share": 1}],
                   arrival_rate=lam, fleet={"robots": 3})
    net = RoadNetwork(sc)
    fp = predict_congestion(sc, net, tol=1e-12)
    assert fp.status == "converged"
    got = {(od.origin, od.destination, kind): r for od, kind, r in zip(fp.per_od, fp.kinds, fp.rates)}
    want = {("A", "B", "loaded"): 2 / 3, ("B", "C", "loaded"): 1 / 3,
            ("B", "A", "empty"): 4 / 9, ("C", "A", "empty"): 2 / 9, ("C", "B", "empty"): 1 / 9}
    assert got.keys() == want.keys()
    for k, v in want.items():
        assert got[k] == pytest.approx(lam * v, rel=1e-12), k
    # the flows per section direction, by hand from the unique ways
    flows = {("A", "x"): 2 / 3, ("x", "A"): 4 / 9 + 2 / 9, ("x", "B"): 2 / 3 + 1 / 9, ("B", "x"): 1 / 3 + 4 / 9,
             ("x", "C"): 1 / 3, ("C", "x"): 2 / 9 + 1 / 9}
    lam_arc = fp.terms["lam_arc"]
    for (a, b), v in flows.items():
        assert lam_arc[_arc(net, a, b)] == pytest.approx(lam * v, rel=1e-12), (a, b)
    # congestion_pairs.csv's rows: the predicted trip time is the 21 s drive plus the predicted wait
    assert np.allclose(fp.trip_time - fp.trip_wait, T_TRIP, rtol=0, atol=1e-9)


@pytest.mark.parametrize("robots", [1, 2])
def test_backlog_task_rate_is_the_fleet_over_the_cycle_time(robots):
    # demand A->B 2, C->B 1, a task always waiting: a robot's cycle is a loaded trip, an empty trip
    # B->A (2/3) or B->C (1/3) and the dwell, so λ = N / (Σ share T_loaded + Σ w T_empty + dwell)
    dwell = 100.0
    sc = _t_layout([{"from": "A", "to": "B", "share": 2}, {"from": "C", "to": "B", "share": 1}],
                   dwell=dwell, fleet={"robots": robots, "backlog": True})
    fp = predict_congestion(sc, tol=1e-12)
    assert fp.status == "converged"
    share = {("A", "B", "loaded"): 2 / 3, ("C", "B", "loaded"): 1 / 3, ("B", "A", "empty"): 2 / 3,
             ("B", "C", "empty"): 1 / 3}
    keys = [(od.origin, od.destination, kind) for od, kind in zip(fp.per_od, fp.kinds)]
    assert sorted(keys) == sorted(share)
    cycle = sum(share[k] * t for k, t in zip(keys, fp.trip_time)) + dwell
    assert fp.arrival_rate == pytest.approx(robots / cycle, rel=1e-9)
    assert np.allclose(fp.trip_time - fp.trip_wait, T_TRIP, rtol=0, atol=1e-9)
    for k, r in zip(keys, fp.rates):  # each pair at the task rate times its weight
        assert r == pytest.approx(fp.arrival_rate * share[k], rel=1e-6)


def test_backlog_at_light_load_is_the_hand_computed_cycle():
    # one robot, a long dwell: waits vanish and the cycle is 21 + 21 + dwell seconds. The predicted
    # waits are of order ρ R ≈ (λ · 21 s) · 10 s ≈ 0.02 s per trip against a 10^4 s cycle: rel 1e-5.
    dwell = 10_000.0
    sc = _t_layout([{"from": "A", "to": "B", "share": 2}, {"from": "C", "to": "B", "share": 1}],
                   dwell=dwell, fleet={"robots": 1, "backlog": True})
    fp = predict_congestion(sc, tol=1e-12)
    assert fp.status == "converged"
    assert fp.arrival_rate == pytest.approx(1 / (2 * T_TRIP + dwell), rel=1e-5)


def test_backlog_cycle_matches_a_one_robot_simulation():
    # one robot never waits, so the simulated cycle is exactly 21 + 21 + dwell; 1,000 tasks counted to
    # ±1 (the first empty trip from the start): 0.1 %; the model's Poisson waits add ≈ ρR/cycle ≈ 5e-5
    dwell = 1000.0
    cycle = 2 * T_TRIP + dwell
    sc = _t_layout([{"from": "A", "to": "B", "share": 2}, {"from": "C", "to": "B", "share": 1}],
                   dwell=dwell, duration=1000 * cycle, warmup=0, fleet={"robots": 1, "backlog": True})
    net = RoadNetwork(sc)
    fp = predict_congestion(sc, net, tol=1e-12)
    res = simulate(sc, net)[0]
    loaded = [t for t in res.completed() if t.kind == "loaded"]
    assert abs(len(loaded) - 1000) <= 1
    assert max(t.wait for t in res.completed()) == 0.0
    assert fp.arrival_rate == pytest.approx(len(loaded) / res.end_time, rel=2e-3)


# --------------------------------------------------------------------------- single-lane sections


def _one_section(rate, single=True, **sim):
    d = doc([("s", 0, 0, "dock"), ("t", 10, 0, "dock")], [{"from": "s", "to": "t", "single_lane": single}],
            demand=[{"from": "s", "to": "t"}, {"from": "t", "to": "s"}])
    d["simulation"] = {"mode": "open", "arrival_rate": rate, **sim}
    return parse_scenario(d)


@pytest.mark.parametrize("rate", [0.001, 0.02, 0.05])
def test_single_lane_slot_utilisation_is_the_sum_over_both_directions(rate):
    # both directions share one slot held 10 s per pass (docks at both ends: no wait at the end):
    # ρ = λ/2 · 10 + λ/2 · 10 = 10 λ for each direction; an appearing robot (Poisson) finds it busy with ρ
    fp = predict_congestion(_one_section(rate), tol=1e-12)
    assert fp.status == "converged"
    assert np.allclose(fp.hold, 10.0, rtol=0, atol=1e-12)
    assert np.allclose(fp.arc_utilisation, 10 * rate, rtol=1e-12, atol=0)
    assert np.allclose(fp.q[0], 10 * rate, rtol=1e-9, atol=0)
    # two lanes of their own: each direction alone, ρ = 5 λ
    two = predict_congestion(_one_section(rate, single=False), tol=1e-12)
    assert np.allclose(two.arc_utilisation, 5 * rate, rtol=1e-12, atol=0)


def test_single_lane_wait_at_light_traffic():
    # the slot is one M/D/1 server for both directions (λ, D = 10 s): W = ρ D / (2 (1 − ρ)) = ρ D/2 + O(ρ²);
    # at ρ = 0.01 the second-order term is ρ ≈ 1 % of W: tolerance 1 %
    rate = 0.001
    fp = predict_congestion(_one_section(rate), tol=1e-12)
    rho = 10 * rate
    assert fp.trip_wait == pytest.approx(np.full(2, rho * 10 / (2 * (1 - rho))), rel=1e-2)


def test_single_lane_wait_is_one_md1_queue_for_both_directions():
    """Trips both ways over one single-lane section: one M/D/1 queue for its slot, W = ρD / (2(1 − ρ))
    (the queue stretch counts the robots waiting at either end; counting one direction's only gave
    3.33 s at ρ = 0.5 where M/D/1 and the simulation give 5.0 s)."""
    rate = 0.05
    fp = predict_congestion(_one_section(rate), tol=1e-12)
    rho = 10 * rate
    assert fp.trip_wait == pytest.approx(np.full(2, rho * 10 / (2 * (1 - rho))), rel=0.05)


def _line(rate, single=True, control="avoid-deadlocks", **sim):
    # s --20 m-- u --10 m-- t, u a crossing; trips s->t and t->s, half the rate each
    d = doc([("s", 0, 0, "dock"), ("u", 20, 0), ("t", 30, 0, "dock")],
            [{"from": "s", "to": "u"}, {"from": "u", "to": "t", "single_lane": single}],
            demand=[{"from": "s", "to": "t"}, {"from": "t", "to": "s"}])
    d["simulation"] = {"mode": "open", "arrival_rate": rate, "traffic_control": control, **sim}
    return parse_scenario(d)


@pytest.mark.parametrize("control", ["avoid-deadlocks", "hold-and-wait"])
def test_single_lane_blocking_is_the_opposite_directions_occupancy_at_light_traffic(control):
    # A robot arriving at u from s finds the single lane u-t taken by the opposite stream (t->s,
    # λ/2, holding it l/v = 10 s) with probability λ/2 · 10 s to first order (its arrival is
    # independent of that stream); its own stream cannot block it: the robot ahead drove the same
    # 20 m feeder, which takes longer than the 10 (+1) s it holds u-t. So q(s->u, u->t) → 5 λ as λ → 0.
    # At λ = 1e-4 the waits lengthen the opposite hold by O(ρ) ≈ 1e-3: tolerance 1 %.
    rate = 1e-4
    sc = _line(rate, control=control)
    net = RoadNetwork(sc)
    fp = predict_congestion(sc, net, tol=1e-14)
    b, a, o = _arc(net, "s", "u"), _arc(net, "u", "t"), _arc(net, "t", "u")
    assert fp.q[b + 1, a] == pytest.approx(rate / 2 * 10.0, rel=1e-2)
    # the model's own identity: exactly the opposite direction's occupancy λ_o H_o
    assert fp.q[b + 1, a] == pytest.approx(fp.terms["lam_arc"][o] * fp.hold[o], rel=1e-9)
    # the one slot carries both directions: ρ = λ_a H_a + λ_o H_o for each
    slot = fp.terms["lam_arc"][a] * fp.hold[a] + fp.terms["lam_arc"][o] * fp.hold[o]
    assert fp.arc_utilisation[a] == pytest.approx(slot, rel=1e-12)
    assert fp.arc_utilisation[o] == pytest.approx(slot, rel=1e-12)
    crossing_before = 1.0 if control == "avoid-deadlocks" else 0.0  # the exit is taken with the node
    assert slot == pytest.approx(rate / 2 * (10.0 + crossing_before + 10.0), rel=1e-2)
    # with a lane per direction nothing blocks that robot
    two = predict_congestion(_line(rate, single=False, control=control), tol=1e-14)
    assert two.q[b + 1, a] < 1e-9


def test_single_lane_blocking_light_traffic_form_against_the_simulation():
    # avoid-deadlocks (hold-and-wait deadlocks at once on this line: two robots meet in the lane).
    # λ = 0.01: q ≈ λ/2 · 10 s = 0.05 to first order; ~1,900 decisions give σ ≈ 0.005; allow 3σ plus
    # 20 % of q for the second-order terms (ρ of the slot ≈ 0.1)
    sc = _line(0.01, duration=400_000, warmup=100)
    net = RoadNetwork(sc)
    res = simulate(sc, net)
    mq = measured_q(net, res)
    b, a = _arc(net, "s", "u"), _arc(net, "u", "t")
    n, q = mq.n[b + 1, a], mq.q[b + 1, a]
    assert n > 1500
    sigma = math.sqrt(0.05 * 0.95 / n)
    assert abs(q - 0.05) <= 3 * sigma + 0.2 * 0.05
    fp = predict_congestion(sc, net)
    assert abs(fp.q[b + 1, a] - q) <= 3 * sigma + 0.2 * 0.05


# --------------------------------------------------------------------------- refusals of avoid-deadlocks

# A ring of four crossings (capacity 1) x (0, 0), y (10, 0), z (10, 10), w (0, 12), docks S west of x, T east
# of z, W north of w. A robot at x, arrived from S, bound for T, whose shortest way goes by y, turns off to w:
# its plan beyond x -> w is w -> z, z -> T (T is a sink).
RING_NODES = [("S", -10, 0, "dock"), ("x", 0, 0), ("y", 10, 0), ("z", 10, 10), ("w", 0, 12), ("T", 20, 10, "dock"),
              ("W", 0, 22, "dock")]
RING_EDGES = [{"from": "S", "to": "x"}, {"from": "x", "to": "y"}, {"from": "y", "to": "z"}, {"from": "z", "to": "w"},
              {"from": "w", "to": "x"}, {"from": "z", "to": "T"}, {"from": "w", "to": "W"}]


def test_refusal_probability_of_a_detour_by_hand():
    # Two-robot cycles: a robot on w -> z bound for W goes on z -> y -> x -> w -> W (w -> z is behind it), so
    # its plan passes x -> w, the slot the mover takes: N1 robots of them. Three-robot cycles: a robot on
    # w -> z bound for S (z -> y -> x -> S, passing neither x -> w nor S -> x) waits for the robots on its way
    # whose plans pass them — those on y -> x bound for W (x -> w -> W): N2 of the first, N3 of the second.
    # Poisson numbers: r = 1 − exp(−(N1 + N2 (1 − e^{−N3}))). Robots on z -> T (T a sink: nothing left to
    # plan) never count, nor robots on w -> z bound for T (z -> T).
    from robotraffic.loads.congestion.refusals import REFUSAL_CYCLES, _Refusals

    d = doc(RING_NODES, RING_EDGES, demand=[{"from": "S", "to": "T"}])
    for n in d["network"]["nodes"]:
        if n["id"] in "xyzw":
            n["capacity"] = 1
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    from robotraffic.shortest_ways import SswCache

    slot_of = np.arange(net.n_arcs)  # two-way sections of one lane a direction: a slot per arc
    limited = [c is not None for c in net.capacity]
    targets = sorted(net.index[v] for v in ("T", "W", "S"))
    rf = _Refusals(net, SswCache(net), slot_of, limited, targets)
    b, c = _arc(net, "S", "x"), _arc(net, "x", "w")
    t = net.index["T"]
    assert rf.mover_plan(b, c, t) == [_arc(net, "w", "z"), _arc(net, "z", "T")]
    col = {v: targets.index(net.index[v]) for v in ("T", "W", "S")}
    n1, n2, n3 = 0.3, 0.5, 0.7
    occ = np.zeros((net.n_arcs, len(targets)))
    occ[_arc(net, "w", "z"), col["W"]] = n1
    occ[_arc(net, "w", "z"), col["S"]] = n2
    occ[_arc(net, "y", "x"), col["W"]] = n3
    occ[_arc(net, "w", "z"), col["T"]] = 0.9  # bound for T by z -> T: no cycle
    occ[_arc(net, "z", "T"), col["W"]] = 0.9  # at the sink: no plan left
    x = n1 + (n2 * (1 - math.exp(-n3)) if REFUSAL_CYCLES >= 3 else 0.0)
    first, other, _held = rf.probabilities(occ, [(b, c)])
    assert other[t][(b, c)] == pytest.approx(1 - math.exp(-x), rel=1e-12)
    assert first[t][(b, c)] == pytest.approx(1 - math.exp(-x), rel=1e-12)  # nobody here needs S -> x
    # Arrived from y instead, x -> w is the plan's own first section (y -> x is cut off: the plan it had at
    # the end of y -> x is x -> w -> z -> T). The state before the move was safe, and the robot holds
    # b = y -> x: a robot on w -> z (a section of that plan: it waits for it) whose plan passes b would
    # have closed a cycle of two before the move — the robots on w -> z bound for W (z -> y -> x -> w -> W)
    # and for S (z -> y -> x -> S) both do, so neither is there, and the robots on y -> x bound for W only
    # reach the robot through them: nothing can refuse the move, as first section or (the same plan) as
    # another candidate
    b2 = _arc(net, "y", "x")
    assert rf.mover_plan(b2, c, t) == [_arc(net, "w", "z"), _arc(net, "z", "T")]
    first, other, _held = rf.probabilities(occ, [(b2, c)])
    assert (b2, c) not in first[t] and (b2, c) not in other[t]
    occ[_arc(net, "w", "z"), col["W"]] = 0.0
    occ[_arc(net, "w", "z"), col["S"]] = 0.0
    first, other, _held = rf.probabilities(occ, [(b, c)])
    assert (b, c) not in first[t] and (b, c) not in other[t]  # nobody on the plan waits for the mover


def _escape_cycle(robots: list, mover_holds: set, mover_plan: set, longest: int) -> bool:
    """Whether the mover is on a cycle of at most ``longest`` robots (itself included) of the escape graph
    (h → v when h holds a slot of v's plan; ``robots`` (held slot, plan slots)): a walk mover → r_1 → … →
    r_k → mover, k < longest, by a depth-first search over the robots (each robot used once on a walk)."""

    def walk(r, depth: int, used: frozenset) -> bool:
        if r[0] in mover_plan:
            return True  # r holds a slot of the mover's plan: r → mover closes the cycle
        if depth == longest - 1:
            return False
        return any(walk(w, depth + 1, used | {j}) for j, w in enumerate(robots)
                   if j not in used and r[0] in w[1])  # r holds a slot of w's plan: r → w

    return any(walk(r, 1, frozenset([j])) for j, r in enumerate(robots) if r[1] & mover_holds)


# (b's tail, the node, c's head, target, c is the first section). The first: a robot that found dock1's spur
# occupied at r0c1 and goes round the block r0c0 -> r1c0 -> r1c1 -> r0c1: every robot that could refuse it
# would have closed a cycle with b before, so nothing does (the simulation at 1 trip/s: 0 of 161 asks;
# the formula without the condition gave 0.35). The last: robots on its way that need b are common (the factor
# e^{−Σ Mb} of the robots on the old plan matters)
REFUSAL_CASES = [("r0c1", "r0c0", "r1c0", "dock1", True), ("r0c2", "r1c2", "r1c1", "dock3", False),
                 ("r1c0", "r1c1", "r1c2", "dock4", False), ("r2c1", "r1c1", "r1c0", "dock5", True),
                 ("dock0", "r0c0", "r1c0", "dock4", True), ("r1c1", "r2c1", "r2c2", "dock2", True)]


@pytest.mark.parametrize("law", ["poisson", "lanes"])
@pytest.mark.parametrize("case", [REFUSAL_CASES[0]] + [pytest.param(c, marks=pytest.mark.slow) for c in REFUSAL_CASES[1:]])
def test_refusal_probability_against_the_escape_graph_monte_carlo(case, law, monkeypatch):
    # cycles of two and three robots (REFUSAL_DEPTH 0): exact to first order in the robots h
    from robotraffic.loads.congestion import refusals

    monkeypatch.setattr(refusals, "REFUSAL_DEPTH", 0)
    coef, mc, se = _refusal_against_monte_carlo(case, law, longest=3)
    if case is REFUSAL_CASES[0]:
        assert mc == 0.0 and coef == 0.0
    else:
        assert mc > 0.05  # the case has refusals to predict
    assert abs(coef - mc) <= 4 * se + 1e-9, (coef, mc, se)  # 4 σ of the Monte Carlo


@pytest.mark.slow
@pytest.mark.parametrize("law", ["poisson", "lanes"])
@pytest.mark.parametrize("case", [c for c in REFUSAL_CASES if not c[4]])
def test_refusal_deeper_level_against_cycles_of_four(case, law, monkeypatch):
    # Another candidate (a new plan) with REFUSAL_DEPTH 1: a robot w on h's way counts when a robot on w's
    # own way waits for b or c. Against the Monte Carlo with cycles of up to four robots the level adds what
    # the fourth brings (without it the formula is below by 0.30–0.36 robots h per ε on these cases, 0.93–0.96
    # with lanes), up to the robots two chains share, which it counts for each (it is above by 0.02–0.07:
    # 2–17 % of the fourth level's part). The test: above the Monte Carlo (−4 σ) and by at most a fifth of
    # the fourth level's part (+4 σ); without the level the first fails (it is far below).
    from robotraffic.loads.congestion import refusals

    monkeypatch.setattr(refusals, "REFUSAL_DEPTH", 0)
    three, _, _ = _refusal_against_monte_carlo(case, law, longest=3)
    monkeypatch.setattr(refusals, "REFUSAL_DEPTH", 1)
    coef, mc, se = _refusal_against_monte_carlo(case, law, longest=4)
    assert mc - three > 10 * se  # the case has cycles of four
    assert coef >= mc - 4 * se, (coef, mc, se)
    assert coef <= mc + 0.2 * (mc - three) + 4 * se, (coef, mc, three, se)


def _refusal_against_monte_carlo(case, law: str, longest: int) -> tuple[float, float, float]:
    """(formula's r / ε, Monte Carlo's, its standard error) for a REFUSAL_CASES case: the Monte Carlo counts
    cycles of at most ``longest`` robots."""
    # the first case in the quick suite, all six under `make test-slow` (≈ 15 s each with lanes)
    # The refusal probability r_t(b, c) against a Monte Carlo of the escape graph on the two-lane 3 × 3 hall:
    # robots on each (section direction s, target t') present independently (Poisson numbers N(s, t'); with
    # one robot or more the edges are the same), each with the plan of _Refusals.own_slots; the mover holds b,
    # its plan before the move is the one it had at the end of b (the first section c is on it) and after it
    # holds b and c with its plan beyond c. Refused: the move closes a cycle of two or three robots through the
    # mover, among the states where there was none before (they are safe). The formula is exact to first order
    # in the robots that hold a section of the mover's plans (an h): they are made rare (N = ε u), the others
    # not (N ~ 0.5 u); with the robots on the old plan and on c rare too, the rest of the field cannot make the
    # state unsafe without an h, so r / ε → Σ_h u_h P(refused ∧ safe | that h alone). ``lanes``: at most as
    # many robots on a section as it has lanes, their number by _occupancy_law (φ = 0.5), their targets drawn
    # in proportion to N(s, t') (the generating-function form of the formula).
    from robotraffic.generators import hall_document
    from robotraffic.loads.congestion.blocking import _occupancy_law
    from robotraffic.loads.congestion.refusals import _Refusals
    from robotraffic.shortest_ways import SswCache

    bu, u, cv, tname, is_first = case
    net = RoadNetwork(parse_scenario(hall_document(3, 3, lanes=2)))
    slot_of = np.arange(net.n_arcs)  # no single-lane sections: a slot per section direction
    limited = [cap is not None for cap in net.capacity]
    targets = sorted(net.index[v] for v in net.node_ids if v.startswith("dock"))
    rf = _Refusals(net, SswCache(net), slot_of, limited, targets)
    b, c, t = _arc(net, bu, u), _arc(net, u, cv), net.index[tname]
    plan = set(rf.mover_plan(b, c, t))
    old = {int(x) for x in rf.old_slots(b, t)} | ({c} if is_first else set())
    if is_first:
        assert old == plan | {c}  # c is the first section of the plan it had
    rare = plan | old | {c}
    rng = np.random.default_rng(7)
    eps = 1e-6
    scale = 0.5 if law == "poisson" else 1.2  # with lanes: sections near their lanes, where the laws differ most
    u_occ = rng.uniform(0.0, 1.0, (net.n_arcs, len(targets)))
    u_occ[rng.uniform(size=u_occ.shape) < 0.6] = 0.0  # a sparse field: most (s, t') empty
    occ = np.where(np.isin(np.arange(net.n_arcs), sorted(rare))[:, None], eps * u_occ, scale * u_occ)
    lanes = np.array([net.sections[int(x)].lanes for x in net.arc_section], dtype=float)
    phi = np.full(net.n_arcs, 0.5)
    if law == "poisson":
        first, other, _held = rf.probabilities(occ, [(b, c)])
    else:
        first, other, _held = rf.probabilities(occ, [(b, c)], lanes, phi)
    r = (first if is_first else other)[t].get((b, c), 0.0)
    coef = -math.log1p(-r) / eps  # x / ε: first order in the rare robots
    # the Monte Carlo: the field of the common robots, then each rare robot alone on it
    kinds = [(s, k) for s in range(net.n_arcs) for k in range(len(targets)) if occ[s, k] > 0]
    plans = {(s, k): {int(x) for x in rf.own_slots(s, targets[k])} for s, k in kinds}
    common = [(s, k) for s, k in kinds if s not in rare]
    p_common = np.array([1 - math.exp(-occ[s, k]) for s, k in common])
    sections = sorted({s for s, _ in common})
    n_law = {s: np.array(_occupancy_law(int(lanes[s]), float(occ[s].sum()), 0.5)) for s in sections}

    def field() -> list:
        if law == "poisson":
            return [(s, plans[(s, k)]) for (s, k), z in zip(common, rng.uniform(size=len(common)) < p_common) if z]
        out = []
        for s in sections:
            n_s = rng.choice(len(n_law[s]), p=n_law[s])
            for k in set(rng.choice(len(targets), size=n_s, p=occ[s] / occ[s].sum()).tolist()):
                out.append((s, plans[(s, k)]))
        return out

    hs = [(s, k) for s, k in kinds if s in plan]
    before_holds, after_holds = {b}, {b, c}
    before_plan = old  # the plan at the end of b (c on it when it is the first section)
    n = 4000
    vals = np.zeros(n)
    for i in range(n):
        present = field()
        assert not _escape_cycle(present, before_holds, before_plan, longest)  # only rare robots can make it unsafe
        tot = 0.0
        for s, k in hs:
            robots = present + [(s, plans[(s, k)])]
            if not _escape_cycle(robots, before_holds, before_plan, longest) and \
                    _escape_cycle(robots, after_holds, plan, longest):
                tot += u_occ[s, k]
        vals[i] = tot
    return coef, float(vals.mean()), float(vals.std(ddof=1) / math.sqrt(n))
