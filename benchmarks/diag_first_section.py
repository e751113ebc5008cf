"""What a robot finds on its first section a*, against the time average the fixed point uses (issue 11).

``PYTHONPATH=src .venv/bin/python benchmarks/diag_first_section.py LAYOUT RATE [TRIPS]`` simulates LAYOUT (a
bench_congestion.py layout name or scenario file) in open mode at RATE trips/s and, at every counted
shortest-unless-occupied decision (arrival arc b, first section a*), notes whether a* was held by a robot
other than the one ahead on b ("others"). It prints, per kind of turn (straight on, turn, into a dock,
out of a dock), the share found held by others beside the others' time-average occupancy
(λ_a − λ_{b,a}) H_a that the fixed point's q uses (λ from the simulated paths, H the simulated holds:
busy time / entries per section direction), split by

* whether the robot first waited for the capacity-limited node x = head(b) (avoid-deadlocks takes the
  exit with the node, so the decision is made when the node is granted), and whether the robot that
  held x then is the one found on a*, beside the share of x's other crossings that leave by a*
  (what a Poisson observer of x would see);
* whether the previous decision of the same (b, a*) found a* held by others (the correlation between
  consecutive decisions the fixed point's independent q leaves out), and the gap to it.

The counts are taken by wrapping the traffic control's counter hooks; the simulation itself is
unchanged (its decisions, trips and counters are those of an unwrapped run).
"""

from __future__ import annotations

import collections
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import layout, open_mode  # noqa: E402

from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.sim import control as C  # noqa: E402
from robotraffic.sim import simulate  # noqa: E402


def turn_kind(ids: list[str], tail: list[int], head: list[int], b: int, a: int) -> str:
    """straight / turn / to dock / from dock / origin (grid node ids r{row}c{col}, docks W*/E*)."""
    if b < 0:
        return "origin"
    if not ids[head[a]].startswith("r"):
        return "to dock"
    if not ids[tail[b]].startswith("r"):
        return "from dock"
    rc = [tuple(int(v) for v in ids[n][1:].split("c")) for n in (tail[b], head[b], head[a])]
    same = (rc[1][0] - rc[0][0], rc[1][1] - rc[0][1]) == (rc[2][0] - rc[1][0], rc[2][1] - rc[1][1])
    return "straight" if same else "turn"


def simulated_flows(res, net) -> tuple[list, float, collections.Counter, np.ndarray, np.ndarray]:
    """From one replication's completed trips after the warm-up: (trips, span s, turn counts (b, a) → n,
    flows λ per section direction /s, holds H per section direction s = busy time / entries)."""
    tail, head, m = [int(x) for x in net.tail], [int(x) for x in net.head], net.n_arcs
    comp = [r for r in res.completed() if r.depart >= res.warmup]
    span = max(r.arrive for r in comp) - min(r.depart for r in comp)
    arc_of = {(tail[a], head[a]): a for a in range(m)}
    turn: collections.Counter = collections.Counter()
    lam = np.zeros(m)
    for r in comp:
        b = -1
        for i in range(len(r.path) - 1):
            a = arc_of[(r.path[i], r.path[i + 1])]
            turn[(b, a)] += 1
            lam[a] += 1
            b = a
    lam /= span
    occ = {r[1]: r for r in res.occupancy if r[0] == "section_direction"}
    hold = np.zeros(m)
    for a in range(m):
        sec = net.sections[int(net.arc_section[a])]
        r = occ.get(f"{sec.id}:{'forward' if net.arc_forward[a] else 'backward'}")
        hold[a] = r[2] * 3600.0 / r[3] if r is not None and r[3] > 0 else 0.0
    return comp, span, turn, lam, hold


def command_line(argv: list[str]):
    """``LAYOUT RATE [TRIPS]`` → (name, rate, trips, scenario, network, node ids, arc tails, arc heads)."""
    name, rate = argv[1], float(argv[2])
    trips = int(argv[3]) if len(argv) > 3 else 10_000
    sc0 = layout(name)
    net = RoadNetwork(sc0)
    return (name, rate, trips, sc0, net, list(net.node_ids), [int(x) for x in net.tail], [int(x) for x in net.head])


def simulate_wrapped(sc0, net, rate: float, trips: int, note_taken, may_enter_node, note):
    """Simulate ``sc0`` in open mode at ``rate`` for ``trips`` trips after a 300 s warm-up with the control's
    counter hooks (``_note_taken``, ``may_enter_node``, ``_note_decision``) replaced by the given wrappers,
    then put the originals back. The wrappers must call the originals: the simulation is unchanged."""
    saved = C.TrafficControl._note_taken, C.AvoidDeadlocks.may_enter_node, C.AvoidDeadlocks._note_decision
    C.TrafficControl._note_taken, C.AvoidDeadlocks.may_enter_node, C.AvoidDeadlocks._note_decision = \
        note_taken, may_enter_node, note
    try:
        return simulate(open_mode(sc0, rate, duration=300.0 + trips / rate), net)
    finally:
        C.TrafficControl._note_taken, C.AvoidDeadlocks.may_enter_node, C.AvoidDeadlocks._note_decision = saved


def arrival_hooks():
    """Wrappers of the control's ``_note_taken`` and ``may_enter_node`` that remember, per robot id, the arc it
    arrived by at the node before its current arc (``prev_arc``) and, per approach, (arc, the time it reached
    the end of arc, the ids holding the node ahead then) (``arrival``); they call the originals.
    Returns (note_taken, may_enter_node, prev_arc, arrival)."""
    prev_arc: dict = {}
    arrival: dict = {}
    taken0, enter0 = C.TrafficControl._note_taken, C.AvoidDeadlocks.may_enter_node

    def note_taken(self, robot, arc):
        prev_arc[robot.id] = robot.came_by
        return taken0(self, robot, arc)

    def may_enter_node(self, robot, x, arc, t, used):
        if arrival.get(robot.id, (None,))[0] != arc:
            arrival[robot.id] = (arc, self.sim.env.now, {h.id for h in self.sim.node_slot[x].holders})
        return enter0(self, robot, x, arc, t, used)

    return note_taken, may_enter_node, prev_arc, arrival


def counted_first(sim, robot, u: int, used: int) -> bool:
    """Whether this evaluation of a decision is the one the simulation counts (its first, after the warm-up)."""
    key = (robot.trip.trip if robot.trip is not None else -1, u, used)
    return robot.decided != key and sim.env.now >= sim._warm


def waited_for_node(arrival: dict, robot, b: int, now: float) -> tuple[bool, set]:
    """(whether the robot reached the end of b before now — it queued for the node ahead and decides at its
    grant —, the ids that held that node when it arrived)."""
    arr = arrival.get(robot.id)
    waited = bool(arr and arr[0] == b and now > arr[1])
    return waited, (arr[2] if waited else set())


def decision_hook(on_decision):
    """A wrapper of the control's ``_note_decision`` that calls ``on_decision(sim, robot, b, pref)`` (b the
    arrival arc, pref the first section a*) at every decision the simulation counts, then the original."""
    note0 = C.AvoidDeadlocks._note_decision

    def note(self, robot, u, used, pref, blocked, alts):
        if counted_first(self.sim, robot, u, used):
            on_decision(self.sim, robot, robot.came_by, pref)
        return note0(self, robot, u, used, pref, blocked, alts)

    return note


def main() -> None:
    name, rate, trips, sc0, net, ids, tail, head = command_line(sys.argv)
    note_taken, may_enter_node, prev_arc, arrival = arrival_hooks()
    rows: list = []

    def on_decision(sim, robot, b, pref):
        slot = sim.arc_slot[pref]
        own = any((h.arc == pref and prev_arc.get(h.id) == b) or (h.arc < 0 and h.came_by == b)
                  for h in slot.holders)
        others = (not slot.is_free(sim.arc_dir[pref])) and not own
        waited, held = waited_for_node(arrival, robot, b, sim.env.now)
        by_x = waited and any(h.id in held for h in slot.holders)
        rows.append((b, pref, others, waited, by_x, sim.env.now))

    note = decision_hook(on_decision)
    res = simulate_wrapped(sc0, net, rate, trips, note_taken, may_enter_node, note)
    comp, span, turn, lam, hold = simulated_flows(res[0], net)
    into = np.bincount(head, lam, minlength=net.n_nodes)
    print(f"# {name} at {rate:g} trips/s: {len(comp)} trips, {len(rows)} decisions counted; 'found': share of the "
          "decisions that found a* held by others; 'model': the others' time-average occupancy (λ_a − λ_ba) H_a "
          "(for 'held by the node's holder': the share of x's other crossings that leave by a*)")
    g: dict = collections.defaultdict(lambda: np.zeros(4))
    last: dict = {}
    for b, a, others, waited, by_x, now in rows:
        k = turn_kind(ids, tail, head, b, a)
        if k == "origin":
            continue
        avg = (lam[a] - turn.get((b, a), 0) / span) * hold[a]
        share = (lam[a] - turn.get((b, a), 0) / span) / max(into[head[b]] - lam[b], 1e-12)
        for sub in ("all", "waited for the node" if waited else "node free"):
            g[(k, sub)] += [1, others, avg, 0]
        if waited:
            g[(k, "waited: held by the node's holder")] += [1, by_x, share, 0]
        p = last.get((b, a))
        if p is not None:
            sub = "previous found others" if p[0] else "previous did not"
            g[(k, sub + (", gap < 12 s" if now - p[1] < 12 else ", gap >= 12 s"))] += [1, others, avg, 0]
        last[(b, a)] = (others, now)
    print(f"{'kind':10s} {'which decisions':38s} {'n':>7s} {'found':>7s} {'model':>7s}")
    for (k, sub), v in sorted(g.items()):
        print(f"{k:10s} {sub:38s} {v[0]:7.0f} {v[1] / v[0]:7.4f} {v[2] / v[0]:7.4f}")


if __name__ == "__main__":
    main()
