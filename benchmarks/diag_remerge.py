"""Who a robot finds on its first section a* at a free crossing: a robot it parted from upstream? (issue 11).

``PYTHONPATH=src .venv/bin/python benchmarks/diag_remerge.py LAYOUT RATE [TRIPS]`` simulates LAYOUT (a
bench_congestion.py layout name or scenario file) in open mode at RATE trips/s. At every counted
shortest-unless-occupied decision made at a crossing x the robot found free (it did not wait for x),
arrival arc b, first section a*, it notes whether a* was held by a robot other than the one ahead on b
(as `diag_first_section.py`), and for each such holder h whether the two robots *parted upstream*: both
passed a node y ≠ x within the last ``WINDOW`` seconds, left it by different sections, and h passed y
before the finder did. On a grid two robots that leave a node close together on two ways of equal length
meet again at the far corner of the block, so the finder's arrival at x is not independent of h's: the
fixed point's q (the others' time-average occupancy of a*, a Poisson observer's view) leaves that out.

It prints, per kind of turn, the share of those decisions that found a* held by others, split into "by a
robot it parted from upstream" and "by any other", beside the others' time-average occupancy
(λ_a − λ_{b,a}) H_a + λ_o H_o (the opposite direction o of a single-lane section included, as the fixed
point has it; λ from the simulated paths, H the simulated holds), and for the parted holders the median
gap between their passages of y and the hops from y to x (finder / holder). The simulation itself is
unchanged (the control's counter hooks are wrapped, nothing they return is altered).
"""

from __future__ import annotations

import collections
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from diag_first_section import command_line, simulate_wrapped, simulated_flows, turn_kind  # noqa: E402

from robotraffic.sim import control as C  # noqa: E402

WINDOW = 40.0  # seconds of a robot's history searched for the node where it parted from the holder


def parted(hist_f: list, hist_h: list, x: int, now: float):
    """(gap at y, hops y→x of the finder, of the holder) for the latest node y ≠ x both left within WINDOW by
    different sections, the holder first; None if there is none. hist: [(node left, arc taken, time)]."""
    h_at = {}
    for k, (y, arc, t) in enumerate(hist_h):
        if now - t <= WINDOW:
            h_at[y] = (arc, t, len(hist_h) - k)
    n_f = len(hist_f)
    for k in range(n_f - 1, -1, -1):
        y, arc, t = hist_f[k]
        if now - t > WINDOW:
            break
        if y == x or y not in h_at:
            continue
        arc_h, t_h, hops_h = h_at[y]
        if arc_h != arc and t_h <= t:
            return t - t_h, n_f - k, hops_h - 1  # the holder's last entry is a* itself
        return None  # they left y the same way: not parted here (the nearest common node decides)
    return None


def main() -> None:
    name, rate, trips, sc0, net, ids, tail, head = command_line(sys.argv)
    m = net.n_arcs
    opposite = [-1] * m
    for a in range(m):
        sec = net.sections[int(net.arc_section[a])]
        if sec.single_lane:
            for o in range(m):
                if o != a and int(net.arc_section[o]) == int(net.arc_section[a]):
                    opposite[a] = o
    prev_arc: dict = {}
    hist: dict = collections.defaultdict(list)
    arrival: dict = {}
    rows: list = []
    taken0, enter0 = C.TrafficControl._note_taken, C.AvoidDeadlocks.may_enter_node
    note0 = C.AvoidDeadlocks._note_decision

    def note_taken(self, robot, arc):
        prev_arc[robot.id] = robot.came_by
        h = hist[robot.id]
        h.append((tail[arc], arc, self.sim.env.now))
        if len(h) > 40:
            del h[:20]
        return taken0(self, robot, arc)

    def may_enter_node(self, robot, x, arc, t, used):
        if arrival.get(robot.id, (None,))[0] != arc:
            arrival[robot.id] = (arc, self.sim.env.now)
        return enter0(self, robot, x, arc, t, used)

    def note(self, robot, u, used, pref, blocked, alts):
        sim = self.sim
        key = (robot.trip.trip if robot.trip is not None else -1, u, used)
        if robot.decided != key and sim.env.now >= sim._warm and robot.came_by >= 0:
            b = robot.came_by
            arr = arrival.get(robot.id)
            waited = bool(arr and arr[0] == b and sim.env.now > arr[1])
            if not waited:
                slot = sim.arc_slot[pref]
                own = any((h.arc == pref and prev_arc.get(h.id) == b) or (h.arc < 0 and h.came_by == b)
                          for h in slot.holders)
                others = (not slot.is_free(sim.arc_dir[pref])) and not own
                info = None
                if others:
                    for h in slot.holders:
                        if h.id != robot.id:
                            info = parted(hist[robot.id], hist[h.id], u, sim.env.now)
                            if info is not None:
                                break
                rows.append((b, pref, others, info))
        return note0(self, robot, u, used, pref, blocked, alts)

    res = simulate_wrapped(sc0, net, rate, trips, note_taken, may_enter_node, note)
    comp, span, turn, lam, hold = simulated_flows(res[0], net)
    print(f"# {name} at {rate:g} trips/s: {len(comp)} trips, {len(rows)} decisions at a crossing found free; "
          "'found': share that found a* held by others, 'parted': by a robot it parted from upstream "
          f"(a common node left by different sections within {WINDOW:g} s, the holder first), 'rest': by any "
          "other; 'model': the others' time-average occupancy (λ_a − λ_ba) H_a + λ_o H_o")
    g: dict = collections.defaultdict(lambda: np.zeros(4))
    gaps: dict = collections.defaultdict(list)
    for b, a, others, info in rows:
        k = turn_kind(ids, tail, head, b, a)
        avg = (lam[a] - turn.get((b, a), 0) / span) * hold[a]
        if opposite[a] >= 0:
            avg += lam[opposite[a]] * hold[opposite[a]]
        for kk in (k, "all"):
            g[kk] += [1, others and info is not None, others and info is None, avg]
            if others and info is not None:
                gaps[kk].append(info)
    print(f"{'kind':10s} {'n':>7s} {'found':>7s} {'parted':>7s} {'rest':>7s} {'model':>7s}  "
          "parted: median gap at y, hops y→x finder / holder")
    for k, v in sorted(g.items()):
        gp = np.array(gaps[k]) if gaps[k] else np.zeros((1, 3))
        print(f"{k:10s} {v[0]:7.0f} {(v[1] + v[2]) / v[0]:7.4f} {v[1] / v[0]:7.4f} {v[2] / v[0]:7.4f} "
              f"{v[3] / v[0]:7.4f}  {np.median(gp[:, 0]):5.1f} s, {np.median(gp[:, 1]):.0f} / {np.median(gp[:, 2]):.0f}")


if __name__ == "__main__":
    main()
