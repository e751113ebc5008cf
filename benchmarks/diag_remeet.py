"""How often a robot finds its first section held by the robot that blocked it earlier in its trip (issue 11).

``PYTHONPATH=src .venv/bin/python benchmarks/diag_remeet.py LAYOUT RATE [TRIPS]`` simulates LAYOUT (a
bench_congestion.py layout name or scenario file) in open mode at RATE trips/s and notes, at every counted
shortest-unless-occupied decision, whether a* was not free and held by a robot that had held the first
section of one of this robot's earlier decisions when that one was not free (its blocker: the robot turned
off, or waited, because of it), other than the robot ahead on the same arrival arc (the own stream's term).
Per turn (b, a*) it prints that share beside the fixed point's term for it
(:mod:`robotraffic.loads.congestion.remeet`, weighted over the targets by the fixed point's decisions), the
turns where they differ most first, and the totals over all decisions.

The counts come from wrapping the traffic control's decision counter; the simulation is unchanged.
"""

from __future__ import annotations

import collections
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import EPS, FP_BUDGET, open_mode  # noqa: E402
from diag_first_section import arrival_hooks, command_line, decision_hook, simulate_wrapped  # noqa: E402

from robotraffic.loads.congestion import predict_congestion  # noqa: E402
from robotraffic.sim.routing import SswCache  # noqa: E402


def main() -> None:
    name, rate, trips, sc0, net, ids, tail, head = command_line(sys.argv)
    note_taken, may_enter_node, prev_arc, _arrival = arrival_hooks()
    blockers: dict = collections.defaultdict(set)  # robot id -> ids that held its first sections when not free
    seen: dict = collections.defaultdict(lambda: [0, 0, 0])  # (b, a*) -> [decisions, not free, held by a blocker]

    def on_decision(sim, robot, b, pref):
        slot = sim.arc_slot[pref]
        holders = {h.id for h in slot.holders if h is not robot}
        if b < 0:
            blockers[robot.id] = set()
        row = seen[(b, pref)]
        row[0] += 1
        if not slot.is_free(sim.arc_dir[pref]):
            row[1] += 1
            # the robot ahead on the same arc is the own stream's term, not a meeting
            met = {h.id for h in slot.holders if h.id in blockers[robot.id] and not (
                h.arc == pref and prev_arc.get(h.id) == b)}
            row[2] += bool(met)
            blockers[robot.id] |= holders

    note = decision_hook(on_decision)
    simulate_wrapped(sc0, net, rate, trips, note_taken, may_enter_node, note)
    sc = open_mode(sc0, rate, duration=300.0 + trips / rate)
    fp = predict_congestion(sc, net, cache=SswCache(net), tol=1e-4, eps=EPS, **FP_BUDGET)
    m = net.n_arcs
    num, den = np.zeros((m + 1, m)), np.zeros((m + 1, m))
    meet = fp.terms.get("meet", {})
    for od, r in zip(fp.per_od, fp.rates):
        t = net.index[od.destination]
        for (b, a), v in od.decisions.items():
            num[b + 1, a] += r * v * (meet[t][b + 1, a] if t in meet else 0.0)
            den[b + 1, a] += r * v
    pred = np.divide(num, den, out=np.zeros_like(num), where=den > 0)

    def arc(a: int) -> str:
        return f"{ids[tail[a]]}->{ids[head[a]]}" if a >= 0 else "origin"

    n_all = sum(v[0] for v in seen.values())
    sim_all = sum(v[2] for v in seen.values())
    fp_all = sum(v[0] * pred[b + 1, a] for (b, a), v in seen.items())
    print(f"# {name} at {rate:g} trips/s: {n_all} decisions; a* held by an earlier blocker: simulated "
          f"{sim_all / n_all:.4f}, fixed point {fp_all / n_all:.4f} (its remeet term, fixed point {fp.status})")
    print(f"{'arrival arc':14s} {'first section':14s} {'n':>6s} {'not free':>8s} {'blocker sim':>11s} {'fp':>7s}")
    rows = sorted(seen.items(), key=lambda kv: -abs(kv[1][0] * pred[kv[0][0] + 1, kv[0][1]] - kv[1][2]))
    for (b, a), (n, k, h) in rows[:int(os.environ.get("ROWS", "15"))]:
        print(f"{arc(b):14s} {arc(a):14s} {n:6d} {k / n:8.3f} {h / n:11.3f} {pred[b + 1, a]:7.3f}")


if __name__ == "__main__":
    main()
