"""What a robot finds on its first section a* when a* has several lanes, by the state of the crossing it
decides at (issue 11, heavy traffic).

``PYTHONPATH=src .venv/bin/python benchmarks/diag_multilane_decisions.py LAYOUT RATE [TRIPS]`` simulates a
bench_congestion.py layout in open mode (the control's counter hooks wrapped as in
``diag_first_section.py``: the simulation is unchanged) and, at every counted decision after an arc whose
a* has more than one lane, notes whether a* was full, whether the robot first waited for the crossing x
ahead (then the decision is made when x is granted), and who stood on a*: the robot that held x when the
robot arrived, robots of its own stream (they came by the same arc b), others. Printed per kind of
decision: the share that found a* full beside the fixed point's q(b, a*) for the same decisions, the mean
numbers on a*, the laws of the own stream's and the others' numbers (0, 1, ≥ 2) and the P(full) those two
laws would give if they were independent (the robot that held x left out).
"""

from __future__ import annotations

import collections
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import EPS, FP_BUDGET, open_mode  # noqa: E402
from diag_first_section import arrival_hooks, command_line, counted_first, simulate_wrapped, waited_for_node  # noqa: E402,E501

from robotraffic.loads.congestion import predict_congestion  # noqa: E402
from robotraffic.sim import control as C  # noqa: E402
from robotraffic.sim.routing import SswCache  # noqa: E402


def main() -> None:
    name, rate, trips, sc0, net, _ids, _tail, _head = command_line(sys.argv)
    lanes = [1 if net.sections[int(s)].single_lane else int(net.sections[int(s)].lanes) for s in net.arc_section]
    note_taken, may_enter_node, prev_arc, arrival = arrival_hooks()
    rows: list = []
    note0 = C.AvoidDeadlocks._note_decision

    def note(self, robot, u, used, pref, blocked, alts):
        sim = self.sim
        b = robot.came_by
        if lanes[pref] > 1 and b >= 0 and counted_first(sim, robot, u, used):
            hs = [h for h in sim.arc_slot[pref].holders if h.arc == pref or h.arc < 0]
            waited, held = waited_for_node(arrival, robot, b, sim.env.now)
            by_x = sum(1 for h in hs if h.id in held)
            own = sum(1 for h in hs if prev_arc.get(h.id) == b and h.id not in held)
            full = not sim.arc_slot[pref].is_free(sim.arc_dir[pref])
            rows.append((b, pref, waited, full, by_x, own, len(hs) - by_x - own))
        return note0(self, robot, u, used, pref, blocked, alts)

    simulate_wrapped(sc0, net, rate, trips, note_taken, may_enter_node, note)
    sc = open_mode(sc0, rate, duration=300.0 + trips / rate)
    fp = predict_congestion(sc, net, cache=SswCache(net), tol=1e-4, eps=EPS, **FP_BUDGET)
    groups = collections.defaultdict(list)
    for r in rows:
        groups["all"].append(r)
        groups["waited for x (decided at its grant)" if r[2] else "x free (decided on arrival)"].append(r)
    print(f"# {name} at {rate:g} trips/s: {len(rows)} decisions after an arc into sections of several lanes")
    print(f"{'which':38s} {'n':>7s}  full   q fp   on a*: x's holder  own  others   own 0/1/≥2      others 0/1/≥2"
          "    independent")
    for k in ("all", "x free (decided on arrival)", "waited for x (decided at its grant)"):
        g = groups[k]
        if not g:
            continue
        own = np.array([r[5] for r in g])
        oth = np.array([r[6] for r in g])
        lo = [np.mean(np.minimum(own, 2) == i) for i in range(3)]
        lt = [np.mean(np.minimum(oth, 2) == i) for i in range(3)]
        ind = sum(lo[i] * lt[j] for i in range(3) for j in range(3) if i + j >= 2)
        print(f"{k:38s} {len(g):7d}  {np.mean([r[3] for r in g]):.3f}  {np.mean([fp.q[r[0] + 1, r[1]] for r in g]):.3f}"
              f"          {np.mean([r[4] for r in g]):.3f}  {own.mean():.3f}  {oth.mean():.3f}   "
              f"{lo[0]:.2f} {lo[1]:.2f} {lo[2]:.2f}   {lt[0]:.2f} {lt[1]:.2f} {lt[2]:.2f}    {ind:.3f}")


if __name__ == "__main__":
    main()
