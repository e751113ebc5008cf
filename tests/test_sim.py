"""Fleet simulation against independent truth: queueing theory, Lindley, ξ, deadlocks, invariants."""

import math

import numpy as np
import pytest
import yaml

from conftest import SCENARIOS
from helpers import doc
from robotraffic.cli import main
from robotraffic.loads import analytic_loads
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.sim import FleetSimulation, simulate
from robotraffic.validation import validate


def md1_doc(lam, length=10.0, duration=200_000.0, **sim):
    return doc(
        [("A", 0, 0, "dock"), ("B", length, 0, "dock")],
        [{"from": "A", "to": "B"}],
        demand=[{"from": "A", "to": "B"}],
        simulation={"mode": "open", "duration": duration, "arrival_rate": lam, "speed": 1.0, **sim},
    )


def test_md1_waits_equal_a_lindley_recursion_on_the_same_arrivals():
    sc = parse_scenario(md1_doc(0.06, duration=20_000))
    res = simulate(sc)[0]
    trips = sorted(res.trips, key=lambda r: r[6])
    depart = np.array([r[6] for r in trips])
    waits = np.array([r[9] for r in trips])
    service = 10.0  # length / speed, deterministic
    lindley = np.zeros(len(depart))
    for i in range(1, len(depart)):  # W_{n+1} = max(0, W_n + D - A_{n+1})
        lindley[i] = max(0.0, lindley[i - 1] + service - (depart[i] - depart[i - 1]))
    assert len(trips) > 1000
    assert np.allclose(waits, lindley, atol=1e-9)


def test_md1_mean_wait_matches_pollaczek_khinchine():
    lam, service = 0.05, 10.0
    rho = lam * service
    wq = rho * service / (2 * (1 - rho))  # P-K for M/D/1: 5 s here
    sc = parse_scenario(md1_doc(lam, duration=400_000))
    res = simulate(sc)[0]
    waits = np.array([r[9] for r in sorted(res.trips, key=lambda r: r[6])])
    batches = np.array_split(waits, 20)  # batch means absorb the autocorrelation of waits
    means = np.array([b.mean() for b in batches])
    se = means.std(ddof=1) / math.sqrt(len(means))
    assert abs(waits.mean() - wq) < 4 * se, (waits.mean(), wq, se)
    occ = {(r[0], r[1]): r for r in res.occupancy}
    busy = occ[("section_direction", "A-B:forward")][2]
    # utilisation ρ: binomial-like error of a time average, generous 4σ with σ ≈ sqrt(ρ(1-ρ)/n_trips)
    assert abs(busy - rho) < 4 * math.sqrt(rho * (1 - rho) / len(waits)) + 0.01


def test_statistical_routing_reproduces_xi():
    d = yaml.safe_load((SCENARIOS / "paper-production.yaml").read_text())
    d["simulation"] = {"mode": "open", "duration": 150_000, "arrival_rate": 0.02, "routing": "statistical"}
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    loads = analytic_loads(sc, net)
    results = simulate(sc, net)
    val = validate(sc, net, results, loads)
    assert val.pairs >= 4
    assert val.verdict == "agrees", [r for r in val.rows if not r[-1]][:5]
    # and every row within 4 binomial standard errors sqrt(ξ(1-ξ)/n)
    for r in val.rows:
        xi, emp, n = r[4], r[5], r[6]
        assert abs(emp - xi) <= 4 * math.sqrt(max(xi * (1 - xi), 0.0) / n) + 1e-9, r


def test_shortest_routing_departs_from_xi():
    d = yaml.safe_load((SCENARIOS / "paper-two-docks.yaml").read_text())
    d["simulation"] = {"mode": "open", "duration": 20_000, "arrival_rate": 0.01, "routing": "shortest"}
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    results = simulate(sc, net)
    val = validate(sc, net, results, analytic_loads(sc, net))
    assert val.verdict == "departs"  # every trip takes A-l-C: ξ of the detours is not 0


RING = doc(
    [("c0", 0, 0), ("c1", 10, 0), ("c2", 10, 10), ("c3", 0, 10),
     ("d0", -5, -5, "dock"), ("d1", 15, -5, "dock"), ("d2", 15, 15, "dock"), ("d3", -5, 15, "dock")],
    [
        {"from": "c0", "to": "c1", "oneway": True}, {"from": "c1", "to": "c2", "oneway": True},
        {"from": "c2", "to": "c3", "oneway": True}, {"from": "c3", "to": "c0", "oneway": True},
        {"from": "d0", "to": "c0"}, {"from": "d1", "to": "c1"}, {"from": "d2", "to": "c2"}, {"from": "d3", "to": "c3"},
    ],
    demand=[{"from": f"d{i}", "to": f"d{(i + 3) % 4}"} for i in range(4)],
    simulation={"mode": "open", "duration": 5000, "arrival_rate": 2.0, "crossing_time": 2.0,
                "traffic_control": "hold-and-wait"},
)


def test_ring_deadlock_is_detected_and_ends_the_run_cleanly(tmp_path, capsys):
    sc = parse_scenario(RING)
    res = simulate(sc)[0]
    assert res.halted and len(res.deadlocks) == 1
    time_, rep, kind, robots, resources, resolution = res.deadlocks[0]
    assert kind == "deadlock" and res.halt_reason == "deadlock"
    assert resolution.startswith("unresolved") and time_ < 5000, res.deadlocks
    assert len(robots.split()) >= 4 and "c0-c1" in resources
    # the command still writes the report, warns, and exits 0
    p = tmp_path / "ring.yaml"
    p.write_text(yaml.safe_dump(RING))
    code = main(["run", str(p), "--out", str(tmp_path / "r"), "--no-figures"])
    err = capsys.readouterr().err
    assert code == 0 and "deadlock" in err
    rows = (tmp_path / "r" / "deadlocks.csv").read_text().splitlines()
    assert rows[0] == "time,replication,kind,robots,resources,resolution" and len(rows) == 2
    trips = (tmp_path / "r" / "trips.csv").read_text().splitlines()
    assert any(line.split(",")[7] == "" for line in trips[1:])  # stuck trips are listed without arrival


HEAD_ON = doc(
    [("A", -10, 0, "dock"), ("p", 0, 0), ("q", 10, 0), ("B", 20, 0, "dock"), ("r", 5, 8)],
    [
        {"from": "A", "to": "p"}, {"from": "p", "to": "q", "single_lane": True},
        {"from": "q", "to": "B"}, {"from": "p", "to": "r"}, {"from": "r", "to": "q"},
    ],
    demand=[{"from": "A", "to": "B"}, {"from": "B", "to": "A"}],
    simulation={"mode": "open", "duration": 20_000, "arrival_rate": 0.03, "routing": "shortest",
                "traffic_control": "hold-and-wait"},
)


def test_head_on_meeting_on_a_single_lane_section_is_resolved():
    sc = parse_scenario(HEAD_ON)
    sim = FleetSimulation(sc, RoadNetwork(sc))
    sim.start()
    steps = 0
    while sim.env.peek() < 20_000:
        sim.env.step()
        steps += 1
        bad = sim.check_invariants()
        assert not bad, (sim.env.now, bad)
    assert not sim.result.halted
    resolved = [d for d in sim.result.deadlocks if d.resolution.startswith("rerouted")]
    assert resolved, "expected at least one head-on meeting"
    assert all("p-q" in d.resources for d in resolved)


def test_capacity_is_never_exceeded_under_congestion():
    d = yaml.safe_load((SCENARIOS / "paper-four-docks.yaml").read_text())
    d["simulation"] = {"mode": "fleet", "duration": 3000, "fleet": {"robots": 14, "backlog": True}, "dwell": 2}
    for e in d["network"]["edges"][:4]:
        e["lanes"] = 2
    sc = parse_scenario(d)
    sim = FleetSimulation(sc, RoadNetwork(sc))
    sim.start()
    max_seen = 0
    while sim.env.peek() < 3000:  # avoid-deadlocks, every dock unlimited: no halt may end this run
        sim.env.step()
        assert not sim.check_invariants(), sim.check_invariants()
        max_seen = max(max_seen, max(len(s.holders) for s in sim.arc_slot))
    assert max_seen == 2  # two-lane sections were used to capacity
    assert sim.result.hops > 500 and not sim.result.halted and not sim.result.deadlocks


@pytest.mark.parametrize("mode", ["open", "fleet"])
def test_same_seed_same_bytes(tmp_path, capsys, mode):
    d = yaml.safe_load((SCENARIOS / "paper-four-docks.yaml").read_text())
    d["simulation"] = {"mode": mode, "duration": 4000, "arrival_rate": 0.05, "fleet": {"robots": 5}, "replications": 2}
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(d))
    for out in ("a", "b"):
        assert main(["run", str(p), "--out", str(tmp_path / out), "--no-figures"]) == 0
    for name in ("trips.csv", "occupancy.csv", "deadlocks.csv", "validation.csv", "node_loads.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    assert main(["run", str(p), "--out", str(tmp_path / "c"), "--no-figures", "--seed", "8"]) == 0
    assert (tmp_path / "a" / "trips.csv").read_bytes() != (tmp_path / "c" / "trips.csv").read_bytes()
    capsys.readouterr()


def test_fleet_mode_trip_kinds_and_arrival_sequence_independent_of_fleet_size():
    d = yaml.safe_load((SCENARIOS / "paper-production.yaml").read_text())
    d["simulation"] = {"mode": "fleet", "duration": 5000, "arrival_rate": 0.01, "fleet": {"robots": 3}, "dwell": 5}
    res3 = simulate(parse_scenario(d))[0]
    kinds = {r[3] for r in res3.trips}
    assert kinds <= {"empty", "loaded"} and "loaded" in kinds
    # each loaded trip starts where the robot's empty trip (if any) ended
    by_robot = {}
    for r in sorted(res3.trips, key=lambda r: r[6]):
        by_robot.setdefault(r[2], []).append(r)
    for trips in by_robot.values():
        for a, b in zip(trips, trips[1:]):
            assert a[5] == b[4] and b[6] >= a[7]
    d["simulation"]["fleet"]["robots"] = 6
    res6 = simulate(parse_scenario(d))[0]
    # tasks come from their own random stream: the same times and pairs whatever the fleet size
    assert len(res3.arrivals) > 30
    assert res3.arrivals == res6.arrivals
    assert res3.trips != res6.trips  # while the fleet itself behaves differently


def test_crossing_serves_the_higher_priority_approach_first():
    d = doc(
        [("M", -20, 0, "dock"), ("S", 0, -20, "dock"), ("x", 0, 0), ("T", 20, 0, "dock")],
        [
            {"from": "M", "to": "x", "priority": 1, "lanes": 9},
            {"from": "S", "to": "x", "lanes": 9},
            {"from": "x", "to": "T", "lanes": 9},
        ],
        demand=[{"from": "M", "to": "T"}, {"from": "S", "to": "T"}],
        simulation={"mode": "open", "duration": 40_000, "arrival_rate": 0.12, "crossing_time": 5.0},
    )
    res = simulate(parse_scenario(d))[0]
    assert not res.deadlocks
    occ = {(r[0], r[1]): r for r in res.occupancy}
    main_wait = occ[("approach", "M-x>x")][4]
    side_wait = occ[("approach", "S-x>x")][4]
    assert occ[("node", "x")][2] == pytest.approx(0.12 * 5.0, abs=0.05)  # utilisation of the crossing
    assert main_wait < 0.6 * side_wait, (main_wait, side_wait)
    # non-preemptive priority M/D/1 (Cobham): W_k = W0 / ((1 - σ_{k-1})(1 - σ_k)), W0 = Σ λ_i E[S²]/2
    lam, s = 0.06, 5.0
    w0 = 2 * lam * s * s / 2
    w_main = w0 / (1 - lam * s)
    w_side = w0 / ((1 - lam * s) * (1 - 2 * lam * s))
    # every wait of a trip here is at crossing x (sections have spare lanes): batch means, 4σ
    net = RoadNetwork(parse_scenario(d))
    for origin, expected in (("M", w_main), ("S", w_side)):
        waits = np.array([r[9] for r in sorted(res.trips, key=lambda r: r[6])
                          if r[4] == net.index[origin] and r[7] is not None])
        means = np.array([b.mean() for b in np.array_split(waits, 20)])
        se = means.std(ddof=1) / math.sqrt(len(means))
        assert abs(waits.mean() - expected) < 4 * se, (origin, waits.mean(), expected, se)


def test_task_draw_is_numpys_choice():
    """_draw_pair draws what Generator.choice(n, p=shares) draws from the same stream (it does
    choice's arithmetic without its per-call checks)."""
    d = doc([("A", 0, 0, "dock"), ("B", 10, 0, "dock"), ("C", 20, 0, "dock")],
            [{"from": "A", "to": "B"}, {"from": "B", "to": "C"}],
            demand=[{"from": a, "to": b, "share": s} for a, b, s in
                    (("A", "B", 0.7), ("B", "A", 3.1), ("A", "C", 1e-3), ("C", "A", 2.0), ("B", "C", 0.25))],
            simulation={"mode": "open", "duration": 10.0, "arrival_rate": 0.1})
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    sim = FleetSimulation(sc, net)
    ref = np.random.default_rng(7)
    sim.rng_arrivals = np.random.default_rng(7)
    pairs = sc.od_pairs()
    p = np.array([s for _, _, s in pairs])
    got = [sim._draw_pair() for _ in range(5000)]
    want = [(net.index[pairs[k][0]], net.index[pairs[k][1]]) for k in (int(ref.choice(len(p), p=p)) for _ in range(5000))]
    assert got == want
    assert len(set(got)) == 5
