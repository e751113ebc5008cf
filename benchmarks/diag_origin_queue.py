"""Why the robots' queues at their docks are longer than the fixed point says (issue 11, heavy traffic).

``PYTHONPATH=src .venv/bin/python benchmarks/diag_origin_queue.py LAYOUT RATE [TRIPS]`` simulates a
bench_congestion.py layout in open mode with the hops recorded (the cache of ``diag_dispersion.py``,
``/tmp/rt-dispersion``) and, per dock, compares the simulated mean wait at the origin (the first hop's start
less the trip's appearance) with the M/G/1 queue of the dock's spur, whose service is the spur's hold (from
the hop's start to the robot's entry into the crossing at its end):

* ``P-K``: Pollaczek–Khinchine, λ E[S²] / (2 (1 − ρ)), with the simulated moments of the hold;
* ``iid``: a Lindley recursion on Poisson arrivals and independent draws of the simulated holds (the same
  queue: a check of the arithmetic);
* ``Welch``: the same with robots that queued drawing from the holds of robots that queued, the others from
  those of robots that found the spur free (the M/G/1 queue with exceptional first service);

beside the fixed point's hold and residual for the spur. What is left between ``Welch`` and the simulation is
the serial correlation of consecutive robots' holds (they meet the same busy episode at the crossing).
"""

from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import EPS, FP_BUDGET  # noqa: E402
from diag_dispersion import hop_run  # noqa: E402

from robotraffic.loads.congestion import predict_congestion  # noqa: E402
from robotraffic.sim.routing import SswCache  # noqa: E402


def lindley(lam: float, queued: np.ndarray, free: np.ndarray, n: int = 200_000, seed: int = 0) -> float:
    """Mean wait of n Poisson(λ) arrivals at one FIFO server; a robot that finds it busy is served for a
    draw from ``queued``, one that finds it free for a draw from ``free`` (seconds)."""
    rng = np.random.default_rng(seed)
    gaps = rng.exponential(1.0 / lam, n)
    sq, sf = rng.choice(queued, n), rng.choice(free, n)
    w = tot = 0.0
    for i in range(n):
        tot += w
        w = max(0.0, w + (sq[i] if w > 0 else sf[i]) - gaps[i])
    return tot / n


def main() -> None:
    name, rate, sc, net, res = hop_run(sys.argv)
    t0, span = sc.simulation.warmup, res.end_time - sc.simulation.warmup
    arc_of = {(int(net.tail[a]), int(net.head[a])): a for a in range(net.n_arcs)}
    trip_of = {r.trip: r for r in res.completed() if r.depart >= t0}
    first: dict = {}  # trip -> (spur arc, wait at the origin, hold of the spur)
    for h in sorted((h for h in res.hop_records if h.t_end is not None), key=lambda h: h.t_start):
        a = arc_of.get((h.origin, h.target))
        if a is None or h.trip not in trip_of or h.trip in first:
            continue
        first[h.trip] = (a, h.t_start - trip_of[h.trip].depart, h.t_end - h.t_start)
    fp = predict_congestion(sc, net, cache=SswCache(net), tol=1e-4, eps=EPS, **FP_BUDGET)
    print(f"# {name} at {rate:g} trips/s: {len(first)} trips after the warm-up; seconds")
    print("spur            trips  rho    hold sim / fp (sd)     resid sim / fp   wait: sim   P-K    iid  Welch")
    rows = []
    for a in sorted({v[0] for v in first.values()}):
        got = [(w, s) for a_, w, s in first.values() if a_ == a]
        wait = np.array([w for w, _ in got])
        hold = np.array([s for _, s in got])
        lam = len(hold) / span
        rho = lam * hold.mean()
        resid = float(np.mean(hold**2) / (2 * hold.mean()))
        pk = rho * resid / (1 - rho) if rho < 1 else float("inf")
        queued, free = hold[wait > 1e-6], hold[wait <= 1e-6]
        iid = lindley(lam, hold, hold)
        welch = lindley(lam, queued, free) if len(queued) and len(free) else iid
        rows.append((wait.mean(), pk, iid, welch))
        spur = f"{net.node_ids[int(net.tail[a])]}->{net.node_ids[int(net.head[a])]}"
        print(f"{spur:14s} {len(hold):6d}  {rho:.3f}  {hold.mean():5.2f} / {fp.hold[a]:5.2f} ({hold.std():4.2f})"
              f"    {resid:5.2f} / {fp.terms['resid'][a]:5.2f}    {wait.mean():6.2f} {pk:6.2f} {iid:6.2f} {welch:6.2f}")
    mean = np.mean(rows, axis=0)
    print(f"{'mean':14s} {'':6s}  {'':5s}  {'':24s}{'':17s}{mean[0]:6.2f} {mean[1]:6.2f} {mean[2]:6.2f} {mean[3]:6.2f}")


if __name__ == "__main__":
    main()
