"""How full a section is, over time and as an arriving robot sees it, against the fixed point's occupancy law
(issue 11, heavy traffic).

``PYTHONPATH=src .venv/bin/python benchmarks/diag_dispersion.py LAYOUT RATE [TRIPS]`` simulates a
bench_congestion.py layout in open mode with the hops recorded (kept in ``/tmp/rt-dispersion``) and, per
kind of section direction (aisle of c lanes, dock spur), prints

* ``time P(N ≥ c)``: the share of time all its c places are held (a hold starts when the robot enters the
  node before the section — avoid-deadlocks takes the exit with the node — and ends when it enters the
  node after it; robots entering a section from a dock hold it from the hop's start), beside the
  birth-death law of the fixed point's q model with the same time-average mean (``_occupancy_law`` with
  φ = 0, Erlang's loss law, and φ = 1, his delay law): over-dispersion shows as time ≫ law;
* ``seen P(N ≥ c)``: the share of the arrivals at the end of an arc b (the hop's start plus its travel
  time, before any wait: where the decision is first made when the node ahead is free) that find all c
  places of an exit a held by others, weighted as the arrivals are, beside the time average of the same
  exits: a robot's own stream arriving with or behind others shows as seen ≫ time.
"""

from __future__ import annotations

import collections
import os
import pickle
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import layout, open_mode  # noqa: E402

from robotraffic.loads.congestion.blocking import _occupancy_law  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.sim import simulate  # noqa: E402

CACHE = "/tmp/rt-dispersion"


def hop_run(argv: list[str]):
    """``LAYOUT RATE [TRIPS]`` → (name, rate, open-mode scenario, network, result of replication 0 with the
    hops recorded), the result kept in :data:`CACHE` (also used by ``diag_origin_queue.py``)."""
    name, rate = argv[1], float(argv[2])
    trips = int(argv[3]) if len(argv) > 3 else 20_000
    sc0 = layout(name)
    net = RoadNetwork(sc0)
    sc = open_mode(sc0, rate, duration=300.0 + trips / rate)
    sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={"record": ["hops"]})})
    os.makedirs(CACHE, exist_ok=True)
    path = os.path.join(CACHE, f"{name}-{rate:g}-{trips}.pkl")
    if os.path.exists(path):
        with open(path, "rb") as f:
            res = pickle.load(f)
    else:
        res = simulate(sc, net)[0]
        with open(path, "wb") as f:
            pickle.dump(res, f)
    return name, rate, sc, net, res


def main() -> None:
    name, rate, sc, net, res = hop_run(sys.argv)
    m = net.n_arcs
    tail, head = [int(x) for x in net.tail], [int(x) for x in net.head]
    arc_of = {(tail[a], head[a]): a for a in range(m)}
    lanes = [int(net.sections[int(s)].lanes) if not net.sections[int(s)].single_lane else 1 for s in net.arc_section]
    speed = sc.simulation.speed
    travel = [net.sections[int(net.arc_section[a])].length
              / min(speed, net.sections[int(net.arc_section[a])].speed_limit or speed) for a in range(m)]
    t0, t1 = sc.simulation.warmup, res.end_time
    hops = sorted((h for h in res.hop_records if h.t_end is not None), key=lambda h: (h.robot, h.t_start))
    # holds per arc: (start, end, robot)
    holds: list[list[tuple[float, float, int]]] = [[] for _ in range(m)]
    arrivals = []  # (time at the end of b, b, robot)
    prev_end: dict = {}
    for h in hops:
        a = arc_of.get((h.origin, h.target))
        if a is None:
            continue
        key = (h.robot, h.trip)
        start = prev_end.get(key, h.t_start)
        holds[a].append((start, h.t_end, h.robot))
        prev_end[key] = h.t_end
        if net.kind[h.target] != "dock":
            arrivals.append((h.t_start + travel[a], a, h.robot))
    # time-average law of N per arc over [t0, t1]
    events = [sorted([(s, 1) for s, e, _ in hl] + [(e, -1) for s, e, _ in hl]) for hl in holds]

    def time_law(a: int) -> np.ndarray:
        c = lanes[a]
        out = np.zeros(c + 1)
        n, last = 0, t0
        for t, d in events[a]:
            if t > t0:
                tt = min(t, t1)
                out[min(n, c)] += max(tt - last, 0.0)
                last = max(last, tt)
            n += d
        out[min(n, c)] += max(t1 - last, 0.0)
        return out / out.sum()

    laws = [time_law(a) for a in range(m)]
    starts = [np.array([s for s, _e, _r in hl]) for hl in holds]
    ends = [np.array([e for _s, e, _r in hl]) for hl in holds]
    robots = [np.array([r for _s, _e, r in hl]) for hl in holds]

    def held_by_others(a: int, t: float, robot: int) -> int:
        sel = (starts[a] <= t) & (ends[a] > t) & (robots[a] != robot)
        return int(sel.sum())

    def kind(a: int) -> str:
        if net.kind[tail[a]] == "dock":
            return "out of a dock"
        if net.kind[head[a]] == "dock":
            return "into a dock"
        return f"aisle, {lanes[a]} lane(s)"

    seen = collections.defaultdict(lambda: [0, 0, 0.0])  # kind -> [looks, full, time-average full]
    pairs = [0, 0, 0, 0]  # ordered pairs of exits at one arrival: looks, first full, second full, both full
    for t, b, robot in arrivals:
        if t < t0:
            continue
        x = head[b]
        full = []
        for a in net.out_arcs[x]:
            a = int(a)
            if int(net.arc_section[a]) == int(net.arc_section[b]):
                continue
            c = lanes[a]
            k = seen[kind(a)]
            k[0] += 1
            f = held_by_others(a, t, robot) >= c
            k[1] += f
            k[2] += laws[a][c]
            full.append(f)
        for i, fa in enumerate(full):
            for j, fc in enumerate(full):
                if i != j:
                    pairs[0] += 1
                    pairs[1] += fa
                    pairs[2] += fc
                    pairs[3] += fa and fc
    by = collections.defaultdict(list)
    for a in range(m):
        if holds[a]:
            by[kind(a)].append(a)
    print(f"# {name} at {rate:g} trips/s: {len(hops)} hops, {t1 - t0:.0f} s measured")
    print("kind                 arcs  mean N  time P(N>=c)  Erlang loss  Erlang delay   seen P(full)  time avg (same looks)")
    for k in sorted(by):
        arcs = by[k]
        mean_n = np.mean([float(np.dot(np.arange(lanes[a] + 1), laws[a])) for a in arcs])
        p_full = np.mean([laws[a][lanes[a]] for a in arcs])
        loss = np.mean([_occupancy_law(lanes[a], float(np.dot(np.arange(lanes[a] + 1), laws[a])), 0.0)[lanes[a]]
                        for a in arcs])
        delay = np.mean([_occupancy_law(lanes[a], float(np.dot(np.arange(lanes[a] + 1), laws[a])), 1.0)[lanes[a]]
                         for a in arcs])
        s = seen.get(k)
        sv = f"{s[1] / s[0]:.4f}        {s[2] / s[0]:.4f}  ({s[0]} looks)" if s and s[0] else "—"
        print(f"{k:20s} {len(arcs):4d}  {mean_n:6.3f}  {p_full:12.4f}  {loss:11.4f}  {delay:12.4f}   {sv}")
    if pairs[1]:
        n_, fa, fc, both = pairs
        print(f"two exits of one arrival: P(second full | first full) {both / fa:.4f} against P(second full) "
              f"{fc / n_:.4f} (x{both / fa / (fc / n_):.2f}; independence: x1)")


if __name__ == "__main__":
    main()
