"""avoid-deadlocks keeps every state safe: the escape graph, recomputed from scratch, stays acyclic.

The finding (benchmarks/bench_congestion.py, the 4 x 4 hall in open mode at 0.6 trips/s):
a deadlock under avoid-deadlocks after 3,523 trips, an unresolved circular wait of 19
robots. Its escape graph had a cycle (robots 3624 → 3605 → 3622 → 3620 → 3624): admitted
moves had left unsafe states, a bug of the admission, not a layout outside the guarantee
and not starvation. The causes, each seen in a stepped run that checked the graph after
every event:

* two robots with an edge between them got the same rank: ranks set to ``lo + 1``,
  ``hi - 1`` or a midpoint collided with other robots' ranks, and the Pearce-Kelly repair
  then handed a duplicated pooled rank to both ends of an edge;
* a robot at the end of a section took a new preferred plan (a shortest way of equal length
  that starts differently) without a check, and kept it when its move was refused;
* the check placed the mover among the robots needing the section it takes, not among
  those needing the section it still stands on (it keeps it while its process resumes);
* a plan granted from a queue was committed only when the robot's process resumed, and the
  granted section was not counted as held meanwhile.

The smallest layout found that deadlocked with that code: ``hall_document(2, 3,
spur_docks=6, seed=1)`` in open mode at 0.5 trips/s (t = 315 s, 12 robots, unresolved).
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from robotraffic.generators import hall_document
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.sim import FleetSimulation
from robotraffic.sim.control import escape_cycle, guarantee_problems, rank_violations


def _open_hall(rows: int, cols: int, docks: int, rate: float, seed: int, duration: float, **sim) -> dict:
    d = hall_document(rows, cols, spur_docks=docks, seed=seed, duration=duration)
    d["simulation"].update({"mode": "open", "arrival_rate": rate, "warmup": 300.0, **sim})
    d["simulation"].pop("fleet", None)
    return d


def _sim(d: dict) -> FleetSimulation:
    sc = parse_scenario(d)
    assert sc.simulation.traffic_control == "avoid-deadlocks"  # the default
    assert guarantee_problems(sc) == []  # inside the stated guarantee
    return FleetSimulation(sc, RoadNetwork(sc))


def _step_checking(sim: FleetSimulation, until: float) -> int:
    """Run event by event to ``until``; after every event the escape graph is acyclic and the
    robots on a trip have distinct ranks. Returns the number of events."""
    ctl = sim.control
    env = sim.env
    sim.start()
    n = 0
    while env.peek() < until:
        env.step()
        n += 1
        cyc = escape_cycle(ctl)
        assert cyc is None, f"t={env.now:.3f}: escape-graph cycle {[r.id for r in cyc]}"
        bad = rank_violations(ctl)
        assert not bad, f"t={env.now:.3f}: ranks out of order on {[(h.id, v.id, s.name) for h, v, s in bad][:3]}"
        ranks = [r.rank for r in sim.robots() if r.trip is not None]
        assert len(set(ranks)) == len(ranks), f"t={env.now:.3f}: two robots on a trip share a rank"
    return n


def test_open_mode_small_hall_that_deadlocked_runs_to_its_end():
    end = 2300.0
    sim = _sim(_open_hall(2, 3, 6, 0.5, seed=1, duration=end))
    res = sim.run()
    assert not res.deadlocks and not res.halted and res.gridlocks == 0, res.deadlocks[:2]
    assert res.stuck_robots == 0
    assert any(t.arrive is not None and t.arrive >= 0.9 * end for t in res.trips)
    # about 1,180 trips arrive; all but those under way at the end are served (11 are; the old
    # code had 28 robots stuck behind the deadlock when the run ended at 315 s)
    assert len(res.trips) == len(res.arrivals) > 1000
    assert sum(t.arrive is None for t in res.trips) <= 25


@pytest.mark.parametrize("rows, cols, docks, rate, seed, until", [
    # (the code before: first escape-graph cycle at t = 133 s, 554 s and 227 s)
    (2, 3, 6, 0.5, 1, 400.0),  # the layout above, through its old deadlock at 315 s
    (3, 3, 8, 0.5, 0, 1100.0),
    (4, 4, 8, 0.6, 0, 500.0),  # the benchmark's hall and rate
])
def test_every_state_is_safe_in_heavy_open_mode(rows, cols, docks, rate, seed, until):
    sim = _sim(_open_hall(rows, cols, docks, rate, seed, duration=until))
    assert _step_checking(sim, until) > 2000
    assert sim.control.refusals > 0  # the control had to refuse moves: the check was exercised
    assert not sim.result.deadlocks


def test_every_state_is_safe_with_statistical_routing():
    """(No cycle was seen here with the code before either: plans drawn at the start of a leg
    do not change on the way; this guards the other path of the plans.)"""
    d = _open_hall(3, 3, 8, 0.45, seed=2, duration=600.0, routing="statistical")
    sim = _sim(d)
    _step_checking(sim, 600.0)
    assert not sim.result.deadlocks


def test_every_state_is_safe_in_a_saturated_fleet():
    d = hall_document(4, 4, robots=24, duration=300.0, seed=3)
    sim = _sim(d)
    _step_checking(sim, 300.0)  # (the code before: a cycle at t = 19 s)
    res = sim.result
    assert not res.deadlocks and sim.control.refusals > 0
    assert res.tasks_served > 0


def test_every_state_is_safe_with_single_lane_dock_spurs():
    """The layout the property test found (tests/test_traffic_control.py): robots at docks hold
    nothing and keep stale ranks; the repair pooled such a rank (the code before: ranks out of
    order at t = 70 s, a cycle at 79 s, a deadlock at 97 s)."""
    import copy
    from test_traffic_control import _SPUR_TRIANGLE

    d = copy.deepcopy(_SPUR_TRIANGLE)
    d["simulation"].update({"traffic_control": "avoid-deadlocks", "trips": 120})
    sim = _sim(d)
    _step_checking(sim, 10_000.0)  # the run ends when its 120 tasks are served (about 2,500 s)
    res = sim.result
    assert not res.deadlocks and sim.control.refusals > 0 and sim.control.searches > 0
    assert res.tasks_served == 120


def test_escape_cycle_finds_a_cycle_made_by_hand():
    """The checker itself: two robots each holding a section of the other's plan."""
    sim = _sim(_open_hall(2, 3, 6, 0.5, seed=1, duration=400.0))
    sim.start()
    sim.env.run(until=350.0)
    ctl = sim.control
    holders = [r for r in sim.robots() if r.arc >= 0]
    assert len(holders) >= 2
    a, b = holders[:2]
    sa, sb = sim.arc_slot[a.arc], sim.arc_slot[b.arc]
    assert escape_cycle(ctl) is None
    ctl._set_plan(a, [b.arc], [(sb, sim.arc_dir[b.arc])])
    ctl._set_plan(b, [a.arc], [(sa, sim.arc_dir[a.arc])])
    cyc = escape_cycle(ctl)
    assert cyc is not None and set(cyc) >= {a, b} and cyc[0] is cyc[-1]
    assert math.isfinite(a.rank) and math.isfinite(b.rank)


def test_check_names_opentcs_park_positions_as_start_places_outside_the_guarantee(tmp_path, capsys):
    """openTCS PARK_POSITION points become capacity-1 crossings where the fleet starts."""
    from robotraffic.cli import main

    out = tmp_path / "tcs.yaml"
    assert main(["convert", str(Path(__file__).parent / "data" / "opentcs-small.xml"), "--out", str(out)]) == 0
    doc = yaml.safe_load(out.read_text())
    assert doc["simulation"]["fleet"]["start"] == ["P3"]
    assert guarantee_problems(parse_scenario(doc)) == []  # open mode (the default): starts are not used
    doc["simulation"].update({"mode": "fleet", "fleet": {"robots": 1, "start": ["P3"]}})
    problems = guarantee_problems(parse_scenario(doc))
    assert len(problems) == 1 and "'P3' is a crossing with capacity 1" in problems[0]
    assert "first task" in problems[0]
    out.write_text(yaml.safe_dump(doc, sort_keys=False))
    capsys.readouterr()
    assert main(["check", str(out)]) == 0
    text = capsys.readouterr().out
    assert "outside its guarantee" in text and "'P3'" in text


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fleet_started_on_crossings_ends_reported(seed):
    """Robots idle on capacity-1 crossings (park positions) until their first task: every stall
    they cause is recorded — a gridlock within stall_timeout/4 of standing stall_timeout, naming
    the idle robot — or the run keeps moving; no robot is left blocked unreported."""
    d = hall_document(3, 3, robots=9, duration=7200.0, seed=seed, spur_docks=6)
    crossings = [n["id"] for n in d["network"]["nodes"] if n.get("kind") != "dock"]
    d["simulation"]["fleet"] = {"robots": 9, "backlog": False, "start": crossings}
    d["simulation"]["arrival_rate"] = 0.01  # tasks are rare: robots idle where they started
    sc = parse_scenario(d)
    problems = guarantee_problems(sc)  # the nine start places, named in one sentence
    assert len(problems) == 1 and all(f"'{c}'" in problems[0] for c in crossings) and len(crossings) == 9
    sim = FleetSimulation(sc, RoadNetwork(sc))
    res = sim.run()
    timeout = sc.simulation.stall_timeout
    if res.halted:
        assert res.halt_reason in ("gridlock", "deadlock") and res.warnings and "halted by a" in res.warnings[0]
        last = res.deadlocks[-1]
        if last.kind == "gridlock":
            assert timeout <= res.end_time - res.gridlock_time <= 1.25 * timeout + 1e-9
            idle = {r.id for r in sim._parked()}
            assert idle & {int(x) for x in last.robots.split()}  # the idle robot on a crossing is named
    else:
        assert res.stuck_robots == 0 and any(t.arrive is not None and t.arrive >= 0.9 * 7200 for t in res.trips)
