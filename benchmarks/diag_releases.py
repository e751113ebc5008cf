"""How an all-not-free wait ends: the releases of its candidates and who takes them (issue 11, heavy traffic).

Run with ``PYTHONPATH=src .venv/bin/python benchmarks/diag_releases.py --layout hall4x4-l2 --rate 1.35
[--trips 20000]``.

A robot that finds every candidate section not free waits for all of them and takes the first that is
free and admitted. The fixed point gives each candidate a clock — its first release (the residual hold of
whoever holds it, `_first_release`), stretched for the robots queued for it and thinned by avoid-deadlocks'
refusals (`_admitted_rates`) — and the wait ends at the first clock. This script simulates the layout in
open mode (bench_congestion.py's layouts) with read-only wrappers of ``Slot.release``, ``Slot._take`` and
the control's decision counters (they call the originals: the run is the plain run's), and for every
all-not-free wait after the warm-up notes which candidates were occupied when it began, then prints, per
kind of first section (aisle, spur into a dock, spur out of a dock) and per candidate set:

* ``wait``            — its mean length, seconds;
* ``first release``   — the mean time until the first release of a candidate occupied at its start;
* ``releases``        — the releases of the occupied candidates during the wait (1 if the robot took the
  first one that freed);
* ``watchers``        — (single candidate) other robots already waiting for that section when it began;

and, over all waits with several candidates, who took the releases during them: the waiting robot itself,
another robot in an all-not-free wait, or a robot that was not waiting (it arrived and found the lane free).

What it showed (2026-12-24, main 50f4aee, hall4x4-l2 at 1.35 trips/s, 20,000 trips, seed 0; a wait ends when
the robot is granted the crossing with its section — it enters the section one crossing time later): the first
release comes when the fixed point's residual says (single-candidate aisle waits: 2.69 s simulated, 2.52 s
from the release rates alone), but the waiting robot needs 1.29 releases (0.42 robots were already waiting for
the section) and waits 4.16 s; of the releases during multi-candidate waits 53 % went to the waiting robot,
27 % to another waiting robot, 20 % to one not waiting (it reached the crossing and found the lane free while
the waiting robot still queued for the crossing). After an arc there were 1.888 such waits per trip of 3.75 s
(the fixed point: 1.247 of 3.01 s; at 0.9 trips/s 0.432 of 2.39 s against 0.425 of 2.37 s).
"""

from __future__ import annotations

import argparse
import os
import sys
from collections import Counter

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import layout, open_mode  # noqa: E402
from diag_heavy import all_not_free_waits  # noqa: E402

from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.sim import resources as rs  # noqa: E402
from robotraffic.sim import simulate  # noqa: E402


def observe(sc, net):
    """Run the simulation with the wrappers; return (waits, releases, takes).

    waits: (robot id, start, a*, arrival arc, [(candidate, slot name, occupied)], a*'s slot name, a* occupied,
    watchers of a*), arc taken, length; releases / takes: slot name -> times (takes with (robot id, waiting))."""
    waiting: set = set()
    waits: list = []
    rel: dict = {}
    takes: dict = {}
    rel0, take0 = rs.Slot.release, rs.Slot._take

    def release(self, robot):
        rel.setdefault(self.name, []).append(self.env.now)
        rel0(self, robot)

    def take(self, robot, direction, since):
        takes.setdefault(self.name, []).append((self.env.now, id(robot), id(robot) in waiting))
        take0(self, robot, direction, since)

    def begin(sim, robot, u, pref, alts):
        sl = sim.arc_slot[pref]
        watchers = sum(1 for r, tok in sl.watchers if r.token == tok)
        others = [(a, sim.arc_slot[a].name, not sim.arc_slot[a].is_free(sim.arc_dir[a])) for a, *_ in alts]
        waiting.add(id(robot))
        return (id(robot), sim.env.now, pref, robot.came_by, others, sl.name, not sl.is_free(sim.arc_dir[pref]),
                watchers)

    def end(record, arc, seconds):
        waiting.discard(record[0])
        waits.append((record, arc, seconds))

    rs.Slot.release, rs.Slot._take = release, take
    try:
        with all_not_free_waits(sc, begin, end):
            simulate(sc, net)
    finally:
        rs.Slot.release, rs.Slot._take = rel0, take0
    return waits, {k: np.array(v) for k, v in rel.items()}, takes


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--layout", default="hall4x4-l2")
    ap.add_argument("--rate", type=float, default=1.35)
    ap.add_argument("--trips", type=int, default=20_000)
    args = ap.parse_args()
    sc0 = layout(args.layout)
    net = RoadNetwork(sc0)
    sc = open_mode(sc0, args.rate, duration=300.0 + args.trips / args.rate)
    waits, rel, takes = observe(sc, net)
    empty = np.array([])

    def kind(a: int) -> str:
        if net.kind[net.head[a]] == "dock":
            return "into a dock"
        return "out of a dock" if net.kind[net.tail[a]] == "dock" else "aisle"

    def releases_in(name: str, t0: float, t1: float) -> tuple[float, int]:
        ts = rel.get(name, empty)
        j0 = int(np.searchsorted(ts, t0, side="right"))
        j1 = int(np.searchsorted(ts, t1 + 1e-9, side="right"))
        return (ts[j0] - t0 if j0 < len(ts) else np.nan), j1 - j0

    groups: dict = {}
    who: Counter = Counter()
    take_t = {k: np.array([x[0] for x in v]) for k, v in takes.items()}
    for (rid, t0, a, _b, others, name, occ, watchers), _arc, w in waits:
        occupied = [name] * occ + [nm for _c, nm, o in others if o]
        key = (kind(a), "a* occupied" if occ else "a* refused", len(others),
               sum(1 for *_, o in others if o))
        g = groups.setdefault(key, {"n": 0, "wait": 0.0, "first": [], "releases": 0, "watchers": 0})
        g["n"] += 1
        g["wait"] += w
        g["watchers"] += watchers
        firsts = []
        for nm in occupied:
            f, k = releases_in(nm, t0, t0 + w)
            if not np.isnan(f):
                firsts.append(f)
            g["releases"] += k
            if others:
                ts = rel.get(nm, empty)
                for tr in ts[np.searchsorted(ts, t0, side="right"):np.searchsorted(ts, t0 + w + 1e-9, side="right")]:
                    i = int(np.searchsorted(take_t[nm], tr, side="left"))
                    if i >= len(take_t[nm]):
                        who["never taken"] += 1
                        continue
                    _tt, taker, waiting = takes[nm][i]
                    who["the waiting robot" if taker == rid else
                        ("another waiting robot" if waiting else "a robot not waiting")] += 1
        if firsts:
            g["first"].append(min(firsts))
    print(f"# {args.layout} at {args.rate:g} trips/s: {len(waits)} all-not-free waits")
    print(f"  {'first section':14s} {'a*':12s} {'others':>6s} {'occ.':>5s} {'waits':>6s} {'wait s':>7s} "
          f"{'first release s':>16s} {'releases':>9s} {'watchers':>9s}")
    for key in sorted(groups):
        g = groups[key]
        if g["n"] < 100:
            continue
        n = g["n"]
        first = float(np.mean(g["first"])) if g["first"] else float("nan")
        print(f"  {key[0]:14s} {key[1][3:]:12s} {key[2]:6d} {key[3]:5d} {n:6d} {g['wait'] / n:7.2f} {first:16.2f} "
              f"{g['releases'] / n:9.2f} {g['watchers'] / n:9.2f}")
    after = [w for d, _arc, w in waits if d[3] >= 0]
    trips = args.trips
    print(f"  after an arc (not at the origin): {len(after) / trips:.3f} waits per trip (of {trips} trips offered), "
          f"mean {np.mean(after):.2f} s")
    tot = sum(who.values())
    if tot:
        print("  releases during the waits with several candidates taken by: "
              + ", ".join(f"{k} {v / tot:.2f}" for k, v in who.most_common()))


if __name__ == "__main__":
    main()
