"""Traffic control: freezes reproduced and now reported or avoided; gridlocks; the avoid-deadlocks guarantee.

The layouts in tests/data froze silently with the engine before this module existed (robots
stopped for good, ``halted`` stayed 0): tiny-grid at t = 1206 s, hall-small at t = 410 s, and
the 20 x 20 hall with 180 robots (seed 9) at t = 2659 s.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robotraffic.cli import main
from robotraffic.generators import hall_document
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.sim import FleetSimulation, simulate
from robotraffic.sim.control import guarantee_problems
from robotraffic.sim.deadlock import blocked_set, stalled_set

DATA = Path(__file__).parent / "data"


def _doc(name: str, **sim) -> dict:
    d = yaml.safe_load((DATA / name).read_text())
    d["simulation"].update(sim)
    return d


def _run(d: dict):
    sc = parse_scenario(d)
    sim = FleetSimulation(sc, RoadNetwork(sc))
    return sim, sim.run()


def _keeps_moving(res, end: float) -> bool:
    """Trips arrive in the last tenth of the run."""
    return any(t.arrive is not None and t.arrive >= 0.9 * end for t in res.trips)


def _no_unreported_wait_cycle(sim, res) -> None:
    """At the end, a robot in a circular wait (or a stalled set) exists only in a halted run that says so."""
    blocked = [r for r in sim.robots() if r.waiting_on is not None and blocked_set(r) is not None]
    blocked += [r for r in stalled_set(sim.robots(), sim.env.now, 0.0, sim._parked()) if r not in blocked]
    if blocked or res.stuck_robots:
        assert res.halted and res.halt_reason in ("deadlock", "gridlock"), (blocked, res.deadlocks[-3:])
        last = res.deadlocks[-1]
        assert last.resolution.endswith("run ended") or "unresolved" in last.resolution
        listed = set(last.robots.split())  # the robots named are the ones that stopped (others queue behind them)
        assert listed <= {str(r.id) for r in blocked}


@pytest.mark.parametrize("name", ["tiny-grid.yaml", "hall-small.yaml"])
def test_hold_and_wait_freezes_are_now_reported_or_resolved(name):
    d = _doc(name, traffic_control="hold-and-wait")
    end = d["simulation"]["duration"]
    sim, res = _run(d)
    _no_unreported_wait_cycle(sim, res)
    if res.halted:  # reported, with the time, robots and places, as the run's first warning
        assert res.halt_reason in ("deadlock", "gridlock")
        assert res.warnings and "halted by a" in res.warnings[0]
        last = res.deadlocks[-1]
        assert last.robots and last.resources and last.time == res.end_time
        if res.halt_reason == "gridlock":
            assert res.end_time - res.gridlock_time <= 1.25 * sim.cfg.stall_timeout + 1e-9
    else:
        assert _keeps_moving(res, end)


@pytest.mark.parametrize("name", ["tiny-grid.yaml", "hall-small.yaml"])
def test_on_gridlock_clear_keeps_the_fleet_moving(name):
    d = _doc(name, traffic_control="hold-and-wait", on_gridlock="clear")
    end = d["simulation"]["duration"]
    sim, res = _run(d)
    assert not res.halted and res.end_time == end
    assert _keeps_moving(res, end)
    cleared = [x for x in res.deadlocks if "moved by the operator" in x.resolution]
    halted_doc = _doc(name, traffic_control="hold-and-wait")
    if _run(halted_doc)[1].halted:  # what halted the plain run was cleared here, and counted
        assert cleared


@pytest.mark.parametrize("name", ["tiny-grid.yaml", "hall-small.yaml"])
def test_avoid_deadlocks_runs_the_frozen_layouts_to_the_end(name):
    d = _doc(name, traffic_control="avoid-deadlocks")
    end = d["simulation"]["duration"]
    sim, res = _run(d)
    assert not res.halted and not res.deadlocks and res.stuck_robots == 0
    assert _keeps_moving(res, end)
    hw = _run(_doc(name, traffic_control="hold-and-wait", on_gridlock="clear"))[1]
    assert res.tasks_served >= hw.tasks_served  # avoiding beats detecting and clearing


@pytest.mark.slow
def test_large_hall_with_spur_docks():  # ≈ 20 s: a scale check, `make test-slow`
    """The 20 x 20 hall that froze at t = 2659 s with 180 robots under the old engine."""
    for control in ("hold-and-wait", "avoid-deadlocks"):
        d = hall_document(20, 20, robots=180, duration=3000.0, seed=9)
        d["simulation"]["traffic_control"] = control
        sim, res = _run(d)
        _no_unreported_wait_cycle(sim, res)
        if control == "avoid-deadlocks":
            assert not res.halted and not res.deadlocks and res.stuck_robots == 0
            assert _keeps_moving(res, 3000.0)
        elif not res.halted:
            assert _keeps_moving(res, 3000.0)


def test_watchdog_finds_a_stall_that_no_wait_check_sees(monkeypatch):
    """A slot that never serves its queue (a lost wake-up, made by hand) leaves robots stalled: a gridlock."""
    from robotraffic.sim.resources import Slot

    grant = Slot.grant

    def broken(self):
        if self.name != "r0c1":
            grant(self)

    monkeypatch.setattr(Slot, "grant", broken)
    monkeypatch.setattr(FleetSimulation, "_check_deadlock", lambda self, robot: None)  # only the watchdog looks
    d = _doc("tiny-grid.yaml", traffic_control="hold-and-wait", stall_timeout=100.0, duration=5000.0)
    sim, res = _run(d)
    grid = [x for x in res.deadlocks if x.kind == "gridlock"]
    assert res.halted and res.halt_reason == "gridlock" and len(grid) == 1
    g = grid[0]
    # recorded within one check period (stall_timeout / 4) after the set had stood still stall_timeout seconds
    assert res.gridlock_time + 100.0 <= g.time <= res.gridlock_time + 125.0 + 1e-9
    stuck = [r for r in sim.robots() if str(r.id) in g.robots.split()]
    assert stuck and all(r.last_move <= res.gridlock_time for r in stuck)
    assert "r0c1" in g.resources or any(w.name == "r0c1" for r in stuck for w in r.waiting_on)


def test_stalled_set_keeps_partial_stalls_and_drops_robots_waiting_on_movers():
    class R:
        def __init__(self, rid, last):
            self.id, self.last_move, self.waiting_on, self.watching = rid, last, None, []

    class S:
        reserved = None  # not held free for a robot (resources.Slot turn-taking)

        def __init__(self, holders):
            self.holders = dict.fromkeys(holders, -1)

    a, b, c, mover, d = R(1, 0.0), R(2, 0.0), R(3, 0.0), R(4, 0.0), R(5, 0.0)
    a.waiting_on = [S([b])]
    b.waiting_on = [S([a])]  # a and b wait on each other: stalled
    c.waiting_on = [S([mover])]  # c waits on a robot that drives: not stalled
    d.waiting_on = [S([a])]  # d waits on the stalled set: stalled too
    assert stalled_set([a, b, c, mover, d], now=1000.0, timeout=600.0) == {a, b, d}
    assert stalled_set([a, b, c, mover, d], now=500.0, timeout=600.0) == set()


def test_trips_that_never_arrive_keep_what_they_accrued():
    d = _doc("hall-small.yaml", traffic_control="hold-and-wait")
    sim, res = _run(d)
    assert res.halted
    open_trips = [t for t in res.trips if t.arrive is None]
    assert open_trips
    for t in open_trips:  # length is the sum of the sections driven, as for arrived trips
        net = sim.net
        drove = sum(float(net.length[net.arc_of[(x, y)]]) for x, y in zip(t.path, t.path[1:]))
        assert t.length == pytest.approx(drove)
    assert any(t.length > 0 for t in open_trips) and any(t.wait > 0 for t in open_trips)


def test_check_says_when_a_layout_is_outside_the_guarantee(tmp_path, capsys):
    tiny = parse_scenario(_doc("tiny-grid.yaml"))
    problems = guarantee_problems(tiny)
    assert any("r0c0" in p for p in problems) and any("r1c3" in p for p in problems)
    hall = parse_scenario(_doc("hall-small.yaml"))
    assert guarantee_problems(hall) == []
    p = tmp_path / "tiny.yaml"
    p.write_text((DATA / "tiny-grid.yaml").read_text())
    assert main(["check", str(p)]) == 0
    out = capsys.readouterr().out
    assert "avoid-deadlocks, outside its guarantee" in out and "r0c0" in out


# --------------------------------------------------------------------------- random small layouts


@st.composite
def small_layouts(draw, limited_docks: bool):
    n = draw(st.integers(3, 6))
    ring_kind = st.sampled_from(["two-way", "single_lane", "oneway"])
    nodes = [{"id": f"c{i}", "x": 10.0 * math.cos(2 * math.pi * i / n), "y": 10.0 * math.sin(2 * math.pi * i / n)}
             for i in range(n)]
    edges = []
    for i in range(n):  # a ring whose one-way sections all run the same way: strongly connected
        e = {"from": f"c{i}", "to": f"c{(i + 1) % n}"}
        k = draw(ring_kind)
        if k == "single_lane":
            e["single_lane"] = True
        elif k == "oneway":
            e["oneway"] = True
        edges.append(e)
    if n >= 4 and draw(st.booleans()):
        edges.append({"from": "c0", "to": f"c{n // 2}", "single_lane": draw(st.booleans())})
    n_docks = draw(st.integers(2, 4))
    for j in range(n_docks):
        at = draw(st.integers(0, n - 1))
        node = {"id": f"d{j}", "x": 25.0 * math.cos(2 * math.pi * at / n + 0.3 * j),
                "y": 25.0 * math.sin(2 * math.pi * at / n + 0.3 * j), "kind": "dock"}
        if limited_docks and draw(st.booleans()):
            node["capacity"] = 1
        nodes.append(node)
        edges.append({"from": f"d{j}", "to": f"c{at}", "single_lane": draw(st.booleans())})
    places = len(nodes)
    docks = [x for x in nodes if x.get("kind") == "dock"]
    room = places if any("capacity" not in x for x in docks) else len(docks)  # start: spread fills docks only
    robots = draw(st.integers(1, min(places, room)))
    seed = draw(st.integers(0, 10_000))
    return {
        "name": "random", "seed": seed, "network": {"nodes": nodes, "edges": edges},
        "simulation": {"mode": "fleet", "trips": 30, "fleet": {"robots": robots, "backlog": True}, "dwell": 1.0,
                       "crossing_time": 1.0, "stall_timeout": 300.0},
        "limits": {"max_hops": 200_000},
    }


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_layouts(limited_docks=True))
def test_hold_and_wait_leaves_no_unreported_wait_cycle(d):
    d = copy.deepcopy(d)
    d["simulation"]["traffic_control"] = "hold-and-wait"
    sim, res = _run(d)
    _no_unreported_wait_cycle(sim, res)
    if not res.halted:
        assert res.tasks_served == 30 or res.stuck_robots == 0


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_layouts(limited_docks=False))
def test_avoid_deadlocks_never_deadlocks_and_finishes_every_task(d):
    d = copy.deepcopy(d)
    d["simulation"]["traffic_control"] = "avoid-deadlocks"
    sc = parse_scenario(d)
    assert guarantee_problems(sc) == []  # inside the guarantee
    res = simulate(sc)[0]
    assert not res.deadlocks and not res.halted, res.deadlocks[:3]
    assert res.tasks_served == 30


# found by the property test above on a fresh clone (2026-12-16): 7 robots on a triangle of crossings with
# single-lane dock spurs deadlock at t = 97 s. It came with the admission fix a08da1d (629bce0 runs it
# clean): counting the section the mover stands on among the slots it holds (``_after``) — without it
# this case runs clean but the 2 x 3 hall of test_control_safety forms a cycle. Open: strict xfail, so
# the fix turns it into a failure to remove the marker.
_SPUR_TRIANGLE = {'name': 'random',
     'seed': 431,
     'network': {'nodes': [{'id': 'c0', 'x': 10.0, 'y': 0.0},
       {'id': 'c1', 'x': -4.999999999999998, 'y': 8.660254037844387},
       {'id': 'c2', 'x': -5.000000000000004, 'y': -8.660254037844384},
       {'id': 'd0', 'x': 25.0, 'y': 0.0, 'kind': 'dock'},
       {'id': 'd1',
        'x': 23.88341222814015,
        'y': 7.388005166533489,
        'kind': 'dock'},
       {'id': 'd2',
        'x': -22.54156333676547,
        'y': 10.811009311557864,
        'kind': 'dock'},
       {'id': 'd3',
        'x': -24.72964968351725,
        'y': 3.6666642238573224,
        'kind': 'dock'}],
      'edges': [{'from': 'c0', 'to': 'c1'},
       {'from': 'c1', 'to': 'c2'},
       {'from': 'c2', 'to': 'c0'},
       {'from': 'd0', 'to': 'c0', 'single_lane': True},
       {'from': 'd1', 'to': 'c0', 'single_lane': True},
       {'from': 'd2', 'to': 'c1', 'single_lane': True},
       {'from': 'd3', 'to': 'c1', 'single_lane': False}]},
     'simulation': {'mode': 'fleet',
      'trips': 30,
      'fleet': {'robots': 7, 'backlog': True},
      'dwell': 1.0,
      'crossing_time': 1.0,
      'stall_timeout': 300.0},
     'limits': {'max_hops': 200000}}


def test_avoid_deadlocks_on_the_spur_triangle_found_by_the_property_test():
    """Deadlocked at t = 97 s before the fix: a robot at a dock (holding nothing, so with a stale
    rank) was counted as a needer in the rank repair, which then pooled its stale rank and left a
    holder ranked above a robot waiting for it (escape-graph cycle at t = 79 s)."""
    d = copy.deepcopy(_SPUR_TRIANGLE)
    d["simulation"]["traffic_control"] = "avoid-deadlocks"
    sc = parse_scenario(d)
    assert guarantee_problems(sc) == []
    res = simulate(sc)[0]
    assert not res.deadlocks and not res.halted, res.deadlocks[:3]
    assert res.tasks_served == 30


@pytest.mark.parametrize("control", ["avoid-deadlocks", "hold-and-wait"])
def test_operator_moves_end_and_are_counted_and_flagged(control):
    """A cell outside the guarantee, cleared by operator moves: the run ends, the moves are counted,
    they go to places that block nobody, and the replication is flagged (not reported as healthy)."""
    d = _doc("narrow-cell.yaml", traffic_control=control, on_gridlock="clear", duration=600.0)
    sim, res = _run(d)
    cleared = [x for x in res.deadlocks if "moved by the operator" in x.resolution]
    assert res.operator_moves == len(cleared) > 0
    for x in cleared:  # moved to a node without a capacity limit where possible (here: always a buffer dock)
        goal = x.resolution.rsplit(" to ", 1)[1]
        assert sim.node_slot[sim.net.index[goal]] is None
    assert res.frozen and any("operator move" in w for w in res.warnings)
    assert res.gridlocks >= 1 and not math.isnan(res.gridlock_time)
    if not res.halted:
        assert res.end_time == 600.0


def test_stall_timeout_must_be_at_least_a_second(tmp_path, capsys):
    for bad, why in (("1.0e-9", "greater than or equal to 1"), ("true", "not true/false"), ("0", "greater than")):
        d = _doc("tiny-grid.yaml")
        d["simulation"]["stall_timeout"] = yaml.safe_load(bad)
        p = tmp_path / "s.yaml"
        p.write_text(yaml.safe_dump(d))
        assert main(["check", str(p)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "simulation.stall_timeout" in err[0] and why in err[0], err


def test_section_counts_come_from_the_path_driven_even_after_back_outs():
    """Issue 12, item 1: a trip backed out of a deadlock restarts its used set; the sections it drove
    before must still count. Independent count: the scenario's own sections between consecutive nodes."""
    d = _doc("tiny-grid.yaml", traffic_control="hold-and-wait", routing="statistical")
    sim, res = _run(d)
    assert sum(x.resolution.startswith("backed out") for x in res.deadlocks) > 10  # the case the item is about
    assert res.operator_moves == 0  # every node change below is a section driven
    sec_of = {}
    for e in d["network"]["edges"]:
        sid = e.get("id", f"{e['from']}-{e['to']}")
        sec_of[(e["from"], e["to"])] = sid
        if not e.get("oneway"):
            sec_of[(e["to"], e["from"])] = sid
    ids = sim.net.node_ids
    expect: dict[tuple[str, str], dict[str, int]] = {}
    for t in res.trips:
        if t.arrive is None or t.depart < res.warmup:
            continue
        path = [ids[v] for v in t.path]
        used = {sec_of[(a, b)] for a, b in zip(path, path[1:]) if (a, b) in sec_of}
        per = expect.setdefault((ids[t.origin], ids[t.destination]), {})
        for sid in used:
            per[sid] = per.get(sid, 0) + 1
    assert expect and expect.keys() == res.empirical.keys()
    for key, emp in res.empirical.items():
        got = {sim.net.sections[k].id: int(n) for k, n in enumerate(emp["sections"]) if n}
        assert got == expect[key], key
        # a dock's only exit is used by every trip that starts there
        origin = key[0]
        exits = [s for (a, b), s in sec_of.items() if a == origin]
        if len(exits) == 1:
            assert got[exits[0]] == emp["trips"]
