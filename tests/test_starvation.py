"""Robots that wait far longer than stall_timeout while the traffic around them moves are reported.

Found by a stranger on a 3 × 4 grid of single-lane aisles at 1 trip/s: a robot sat on a 6 m section
for 1,600 s and others for 700+ s, while avoid-deadlocks kept admitting the moves of the robots around
them — no circular wait, so no gridlock, and the run ended with `stuck_robots 0` and no word. The
guarantee is progress, not bounded waiting (docs/simulation.md); the run now says so. The oracle is the
hop log, an independent record of every robot's moves: a robot under way at the end whose last move
(entering a section or a node) lies stall_timeout or more before the end.
"""

from __future__ import annotations

from robotraffic.scenario import parse_scenario
from robotraffic.sim import simulate


def grid(rate: float, duration: float) -> dict:
    nodes = [{"id": f"n{r}{c}", "x": 6 * c, "y": 6 * r, "kind": "crossing", "capacity": 1}
             for r in range(3) for c in range(4)]
    docks = [("D1", -2, 0, "n00"), ("D2", 20, 12, "n23"), ("D3", 6, -2, "n01"), ("D4", 12, 14, "n22"),
             ("D5", -2, 12, "n20"), ("D6", 20, 0, "n03")]
    nodes += [{"id": d, "x": x, "y": y, "kind": "dock"} for d, x, y, _ in docks]
    edges = [{"from": f"n{r}{c}", "to": f"n{r}{c + 1}", "single_lane": True} for r in range(3) for c in range(3)]
    edges += [{"from": f"n{r}{c}", "to": f"n{r + 1}{c}", "single_lane": True} for r in range(2) for c in range(4)]
    edges += [{"from": d, "to": n, "single_lane": True} for d, _, _, n in docks]
    return {"name": "starve", "seed": 11, "network": {"nodes": nodes, "edges": edges},
            "simulation": {"mode": "open", "duration": duration, "warmup": 300, "arrival_rate": rate,
                           "routing": "shortest-unless-occupied", "record": ["hops"]}}


def _starved_from_hops(res, timeout: float) -> list[float]:
    """Idle times at the end of the robots under way (a move made past their trip's first section)."""
    open_trips = {(t.robot, t.trip) for t in res.trips if t.arrive is None}
    last: dict = {}
    closed: dict = {}
    for h in res.hop_records:
        if (h.robot, h.trip) not in open_trips:
            continue
        key = (h.robot, h.trip)
        last[key] = max(last.get(key, 0.0), h.t_start if h.t_end is None else h.t_end)
        if h.t_end is not None:
            closed[key] = True
    return sorted(res.end_time - t for k, t in last.items() if closed.get(k) and res.end_time - t >= timeout)


def test_robots_starved_past_stall_timeout_are_counted_and_said():
    res = simulate(parse_scenario(grid(1.0, 1800.0)))[0]
    assert not res.halted and res.stuck_robots == 0 and res.gridlocks == 0
    want = _starved_from_hops(res, 600.0)
    assert len(want) >= 3, want  # the stranger's run: robots idle 700-1,600 s
    assert res.starved[0] == len(want)
    assert abs(res.starved[1] - want[-1]) < 1e-6
    line = next(w for w in res.warnings if "had not moved for stall_timeout" in w)
    assert res.starved_warning == line  # the CLI writes it for a frozen run by this field, not by its words
    assert f"{len(want)} robot(s) waiting at the end" in line and f"the longest {want[-1]:.0f} s" in line


def test_light_traffic_starves_nobody():
    res = simulate(parse_scenario(grid(0.05, 1800.0)))[0]
    assert res.starved == (0, 0.0) and _starved_from_hops(res, 600.0) == []
    assert not any("had not moved" in w for w in res.warnings)
