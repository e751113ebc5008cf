"""Where the waits of heavy traffic go: the simulated wait per trip split by where it is spent, against
the congestion fixed point's terms (issue 11).

Run with ``PYTHONPATH=src .venv/bin/python benchmarks/diag_waits.py --layout hall3x3-l2 --rates 1,1.1,1.2
[--trips 20000] [--cache DIR]``.

The simulation is run with a read-only wrapper of ``FleetSimulation._wait`` (it calls the original and adds
a callback to the wait's event that notes when it fires: the trips are checked to be those of the cached
run). Every wait segment is classed by its context:

* ``origin``     — the first section out of the origin (a dock: no node slot);
* ``node queue`` — at a section's end, queued for the crossing ahead (its slot occupied), until the
  crossing's gate first refuses the robot for want of an exit (``AvoidDeadlocks._gate``, wrapped too);
* ``exit``       — at a section's end, the crossing free but no exit free and admitted (avoid-deadlocks
  takes the exit with the node: the decision is made there);
* ``decision``   — for an exit at a node without a slot.

The fixed point's terms per trip (demand-weighted): the node waits Σ_a traversals · (W_a − overlap), the
all-occupied decision waits at the origins (b = −1) and after an arc b (at crossings: spent at b's end).
Then the holds of the busiest section directions: simulated busy fraction × lanes / throughput against
``hold``.

What it showed (2026-12-23, main 84b093c, hall3x3-l2, 20,000 trips, seed 0; seconds per trip, sim / fp):

======  ============  ===========================  ======================  ==============
rate    wait          origin (dock spur queue)     crossing queue          exit after it
======  ============  ===========================  ======================  ==============
1.0     5.44 / 4.26   1.66 / 1.47                  1.76 / 1.88             2.02 / 1.93
1.1     9.72 / 5.82   3.79 / 2.18                  2.56 / 2.52             3.37 / 2.66
1.2     39.98 / 8.44  29.00 / 3.67                 4.10 / 3.39             6.88 / 3.65
======  ============  ===========================  ======================  ==============

(the fixed point takes −1.03 / −1.54 / −2.27 s of spill-back overlap off its sum). The crossing queues
are right to 1.1 trips/s (the crossings' utilisations within 0.02–0.04); what is short first is the
probability of an all-not-free wait at the crossings (0.271 of the approaches simulated against 0.218
at 1.1; its length 2.74 s against 2.64 s), i.e. q: a* not free after an aisle 0.197 / 0.196 at 0.75,
0.329 / 0.299 at 1.0, 0.423 / 0.346 at 1.1, 0.567 / 0.395 at 1.2 — at 1.0 at equal utilisation of the
aisles. It lengthens the holds (busiest aisle directions 8.17 / 7.25 s at 1.1), hence the holds of the
one-lane dock spurs (5.73 / 3.95 s at 1.2: utilisation 0.86 / 0.59), whose M/G/1 queue at the origin
is then most of the wait at 1.2.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import EPS, FP_BUDGET, layout, open_mode, sim_busiest  # noqa: E402
from diag_heavy import simulated  # noqa: E402

from robotraffic.loads.congestion import predict_congestion  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.sim import engine  # noqa: E402
from robotraffic.sim import simulate  # noqa: E402
from robotraffic.sim.routing import SswCache  # noqa: E402


def observed_waits(sc, net):
    """A run with every wait segment noted: (trip, class, seconds). A wait at a section's end that began
    queued for the crossing is split at the first refusal of the control's gate (the crossing was granted
    but no exit was free and admitted): ``node queue`` before it, ``exit`` after."""
    from robotraffic.sim import control as ctl

    segs: list = []
    cur: dict = {}  # robot -> [start, first gate refusal]
    wait0 = engine.FleetSimulation._wait
    gate0 = ctl.AvoidDeadlocks._gate

    def wait(self, robot, queue, watch, ctx, since=None):
        ev = wait0(self, robot, queue, watch, ctx, since)
        trip = robot.trip
        if trip is None:
            return ev
        t0 = self.env.now
        rec = [t0, None]
        if ctx[0] == "node":
            _, x, _t, used = ctx
            kind = "origin node" if used == 0 else ("node" if any(s.kind == "node" for s, *_ in queue) else "exit")
            cur[robot] = rec
        else:
            u, _t, used, cands = ctx
            kind = "origin" if used == 0 and u == trip.origin else "decision"
        env = self.env

        def done(_e):
            if kind == "node":
                tn = rec[1] if rec[1] is not None else env.now
                segs.append((trip.trip, "node queue", tn - t0))
                segs.append((trip.trip, "exit", env.now - tn))
            else:
                segs.append((trip.trip, kind, env.now - t0))
            if cur.get(robot) is rec:
                del cur[robot]

        ev.callbacks.append(done)
        return ev

    def gate(self, robot, slot, direction, payload):
        ok = gate0(self, robot, slot, direction, payload)
        rec = cur.get(robot)
        if not ok and slot.kind == "node" and rec is not None and rec[1] is None:
            rec[1] = self.sim.env.now
        return ok

    engine.FleetSimulation._wait = wait
    ctl.AvoidDeadlocks._gate = gate
    try:
        res = simulate(sc, net)
    finally:
        engine.FleetSimulation._wait = wait0
        ctl.AvoidDeadlocks._gate = gate0
    return res, segs


def q_by_arrival(net, res, fp) -> None:
    """q(a*) and the other candidates' occupied share, measured against predicted, by where the robot
    came from (the origin, a dock's spur, an aisle), weighted by the simulation's decisions per target."""
    m = net.n_arcs
    q, ref = fp.q, fp.terms.get("refusal_first")
    from_crossing = [net.kind[int(net.tail[a])] == "crossing" for a in range(m)]
    for label, sel in (("at the origin", lambda b: b < 0), ("after a dock's spur", lambda b: b >= 0 and not from_crossing[b]),
                       ("after an aisle", lambda b: b >= 0 and from_crossing[b])):
        w = sp = sm = 0.0
        for r in res:
            for (b, a, t), (n_, k_) in r.target_decisions.items():
                if t < 0 or not sel(b):
                    continue
                r_t = ref[t][b + 1, a] if ref is not None and t in ref else 0.0
                w += n_
                sm += k_
                sp += n_ * (1 - (1 - q[b + 1, a]) * (1 - r_t))
        wa = sa = pa = 0.0
        for r in res:
            for (b, c, t), (n_, k_, _tried, refused) in r.target_alt_checks.items():
                if t < 0 or not sel(b):
                    continue
                wa += n_
                sa += k_ - refused
                pa += n_ * q[b + 1, c]
        if w:
            alt = f"; other candidates occupied {sa / wa:.3f} / {pa / wa:.3f}" if wa else ""
            print(f"    {label:20s} a* not free sim {sm / w:.3f} / fp {sp / w:.3f} ({w:.0f} decisions){alt}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--layout", default="hall3x3-l2")
    ap.add_argument("--rates", default="1,1.1,1.2")
    ap.add_argument("--trips", type=int, default=20_000)
    ap.add_argument("--cache", default="")
    args = ap.parse_args()
    sc0 = layout(args.layout)
    net = RoadNetwork(sc0)
    m = net.n_arcs
    head = [int(x) for x in net.head]
    limited = [c is not None for c in net.capacity]
    for rate in [float(x) for x in args.rates.split(",")]:
        sc = open_mode(sc0, rate, duration=300.0 + args.trips / rate)
        res = simulated(sc, net, args.cache or None, f"{args.layout}_{rate:g}_{args.trips}_{sc.seed}")
        res2, segs = observed_waits(sc, net)
        same = [(r.depart, r.arrive, tuple(r.path)) for r in res[0].completed()] == \
            [(r.depart, r.arrive, tuple(r.path)) for r in res2[0].completed()]
        comp = [r for r in res[0].completed() if r.depart >= sc.simulation.warmup]
        ids = {r.trip for r in comp}
        tot: dict = {}
        for trip, kind, w in segs:
            if trip in ids:
                tot[kind] = tot.get(kind, 0.0) + w
        n = len(comp)
        w_sim = float(np.mean([r.wait for r in comp]))
        fp = predict_congestion(sc, net, cache=SswCache(net), tol=1e-4, eps=EPS, **FP_BUDGET)
        shares = [od.share for od in fp.per_od]
        node_part = 0.0
        dec_origin = dec_cross = dec_other = 0.0
        # node waits net of the spill-back overlap: the trip wait's first term
        for od, s in zip(fp.per_od, shares):
            tw = float(np.dot(od.arc_traversals, fp.node_wait))
            node_part += s * tw
            for b, (_cnt, w) in od.waits.items():
                if b < 0:
                    dec_origin += s * w
                elif limited[head[b]]:
                    dec_cross += s * w
                else:
                    dec_other += s * w
        w_fp = float(sum(s * w for s, w in zip(shares, fp.trip_wait)))
        overlap = node_part + dec_origin + dec_cross + dec_other - w_fp
        print(f"# {args.layout} {rate:g}/s: {n} trips after the warm-up ({'the same trips' if same else 'NOT THE SAME'}),"
              f" busiest sim {sim_busiest(res, net):.2f} / fp {fp.max_utilisation:.2f} ({fp.status})")
        print(f"  wait per trip: simulated {w_sim:.2f} s (segments {sum(tot.values()) / n:.2f}), fixed point {w_fp:.2f} s")
        for kind in ("origin", "origin node", "node queue", "exit", "decision"):
            print(f"    sim {kind:12s} {tot.get(kind, 0.0) / n:7.2f} s")
        print(f"    fp  node waits (node queue) {node_part:7.2f} s; decision waits: origin {dec_origin:.2f}, at crossings "
              f"(exit) {dec_cross:.2f}, elsewhere {dec_other:.2f}; spill-back overlap −{overlap:.2f}")
        q_by_arrival(net, res, fp)
        # holds of the busiest section directions
        occ = {row[1]: row for row in res[0].occupancy if row[0] == "section_direction"}
        rows = []
        for a in range(m):
            sec = net.sections[int(net.arc_section[a])]
            if sec.single_lane:
                continue
            fwd = bool(net.arc_forward[a])
            name = f"{sec.id}:{'forward' if fwd else 'backward'}"
            if name not in occ:
                continue
            _, _, u, per_h, _ = occ[name]
            h_sim = u * sec.lanes / (per_h / 3600.0) if per_h > 0 else 0.0
            rows.append((u, name, h_sim, fp.hold[a], fp.arc_utilisation[a], a))
        rows.sort(reverse=True)
        print("    busiest section directions: utilisation sim / fp, hold sim / fp (s), end wait part fp")
        for u, name, h_sim, h_fp, u_fp, a in rows[:6]:
            print(f"      {name:22s} {u:.3f} / {u_fp:.3f}   {h_sim:6.2f} / {h_fp:6.2f}   {fp.terms['wpart'][a]:.2f}")
        print(flush=True)


if __name__ == "__main__":
    main()
