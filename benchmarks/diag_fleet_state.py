"""The fleet's trip time given the number of robots under way, simulated against the fixed point's expansion
(issue 11, heavy traffic; docs/loads.md, "Issue 11's targets, judged over six seeds pooled").

``.venv/bin/python benchmarks/diag_fleet_state.py LAYOUT RATE [--seeds 0,1,...] [--trips N] [--cache DIR]
[--rates 0.95,1.03,...]`` takes a bench_congestion.py layout in open mode at RATE (its simulations from
``--cache``, bench_congestion.py's folder, else simulated), and prints

* the mean field at λ (1 ± 2 %) — N* (Little) and T = N* / λ — and at the ``--rates`` multiples of RATE, beside
  the quadratic expansion through the three (fluctuation.py's T(N)) at their N*;
* the expansion's T(N) on a grid of N;
* over every seed's trips pooled, binned by the number N of robots under way when the trip started: the share of
  trips, their mean trip time T and N / T, the rate at which the hall delivers with N robots under way — where it
  levels off is the fleet's capacity, to compare with the expansion's (the maximum of N / T(N)).
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import bench_congestion as bc  # noqa: E402

from robotraffic.loads.congestion import fixed_point as fpm  # noqa: E402
from robotraffic.loads.congestion import fluctuation as fl  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.sim.routing import SswCache  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("layout")
    ap.add_argument("rate", type=float)
    ap.add_argument("--seeds", default="0")
    ap.add_argument("--trips", type=int, default=20_000)
    ap.add_argument("--cache", default="", help="bench_congestion.py's --cache folder (its simulations reused)")
    ap.add_argument("--rates", default="0.95,1.05", help="more multiples of RATE at which to solve the mean field")
    args = ap.parse_args()
    bc.SIM_CACHE = args.cache
    sc = bc.open_mode(bc.bench_scenario(args.layout), args.rate, duration=300.0 + args.trips / args.rate)
    net = RoadNetwork(sc)
    kw = dict(damping=0.7, tol=1e-4, max_iter=200, eps=bc.EPS, max_states=200_000, samples=20_000,
              cache=SswCache(net), progress=None)
    base = fpm._mean_field(sc, net, arrival_rate=None, **kw)
    pts = [fpm._mean_field(sc, net, arrival_rate=args.rate * (1 - fl.DERIVATIVE_STEP), start=base, **kw), base,
           fpm._mean_field(sc, net, arrival_rate=args.rate * (1 + fl.DERIVATIVE_STEP), start=base, **kw)]
    n3 = np.array([fl._population(f) for f in pts])
    t3 = n3 / np.array([f.arrival_rate for f in pts])
    print(f"mean field at {', '.join(f'{f.arrival_rate:.4f}' for f in pts)}/s: N* {n3.round(2)}, T {t3.round(2)} s")
    for mult in [float(x) for x in args.rates.split(",") if x]:
        f = fpm._mean_field(sc, net, arrival_rate=args.rate * mult, start=base, **kw)
        n = fl._population(f)
        print(f"  at {args.rate * mult:.4f}/s: {f.status}, N* {n:.1f}, T {n / f.arrival_rate:.1f} s; the expansion "
              f"there {fl.quadratic_through(n3, t3, np.array([n]))[0]:.1f} s")
    grid = np.array([0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0]) * n3[1]
    t_grid = fl.quadratic_through(n3, t3, grid)
    print("expansion T(N): " + ", ".join(f"{n:.0f}: {t:.1f} s" for n, t in zip(grid, t_grid)))
    times, counts = [], []
    for seed in [int(s) for s in args.seeds.split(",")]:
        res = bc._simulated(sc.model_copy(update={"seed": seed}), net, args.layout, args.trips)[0]
        trips = [r for r in res.completed() if r.depart >= res.warmup]
        dep = np.array([r.depart for r in res.completed()])
        arr = np.array([r.arrive for r in res.completed()])
        d0 = np.array([r.depart for r in trips])
        under_way = np.searchsorted(np.sort(dep), d0, side="right") - np.searchsorted(np.sort(arr), d0, side="right")
        times.append(np.array([r.arrive - r.depart for r in trips]))
        counts.append(under_way)
    t_all, n_all = np.concatenate(times), np.concatenate(counts)
    edges = np.unique(np.round(np.array([0, 0.6, 0.8, 1.0, 1.2, 1.4, 1.7, 2.0, 2.5, 3.0, 100]) * n3[1]))
    print(f"simulated, {len(t_all)} trips of seeds {args.seeds}, by the robots under way at the start:")
    for lo, hi in zip(edges, edges[1:]):
        m = (n_all >= lo) & (n_all < hi)
        if m.sum() >= 50:
            print(f"  N {lo:4.0f}-{hi:4.0f}: {m.mean():6.1%} of the trips, T {t_all[m].mean():6.1f} s, "
                  f"N / T {n_all[m].mean() / t_all[m].mean():.3f}/s")


if __name__ == "__main__":
    main()
