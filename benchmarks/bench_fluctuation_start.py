"""The fluctuation's extra fixed points started from the one at the rate, against a cold start (issue 11).

Run with ``.venv/bin/python benchmarks/bench_fluctuation_start.py [--cases hall4x4-l2:1.35,...]``.

``predict_congestion`` in open mode solves the fixed point at λ and, for the fleet's coherent fluctuation
(loads/congestion/fluctuation.py), again at λ (1 ± 2 %). Those two start from the state of the one at λ
(``_mean_field(start=...)``: q, release rates, refusals, re-meetings, holds). For each case the script solves
the one at λ, then each neighbour cold (from an empty network, as before) and warm, in the same process, and
prints iterates, seconds, the ratio warm / cold (the baseline measured in the same run) and how far the warm
fixed point's trip times are from the cold one's (they agree to the tolerance). Cases: bench_congestion.py's
layout names (``hall4x4-l2``, ``hall3x3-l2``, ``hall4x4``, ``warehouse``, a scenario file) and a rate.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from bench_congestion import EPS, layout, open_mode  # noqa: E402

from robotraffic.loads.congestion import fixed_point as fpm  # noqa: E402
from robotraffic.loads.congestion.fluctuation import DERIVATIVE_STEP  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.sim.routing import SswCache  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cases", default="hall4x4-l2:1.35,hall3x3-l2:1.175,hall4x4:0.6")
    ap.add_argument("--tol", type=float, default=1e-4, help="the fixed point's tolerance (bench_congestion.py's)")
    args = ap.parse_args()
    print(f"# load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; tol {args.tol:g}")
    print(f"{'case':22s} {'rate':>8s} {'cold it':>7s} {'warm it':>7s} {'cold s':>7s} {'warm s':>7s} {'ratio':>6s} "
          f"{'max |dT|/T':>10s}")
    for spec in args.cases.split(","):
        name, rate = spec.rsplit(":", 1)
        sc = open_mode(layout(name), float(rate))
        net = RoadNetwork(sc)
        kw = dict(damping=0.7, tol=args.tol, max_iter=200, eps=EPS, max_states=200_000, samples=20_000,
                  cache=SswCache(net), progress=None)
        base = fpm._mean_field(sc, net, arrival_rate=None, **kw)
        for r in (float(rate) * (1 - DERIVATIVE_STEP), float(rate) * (1 + DERIVATIVE_STEP)):
            t0 = time.perf_counter()
            cold = fpm._mean_field(sc, net, arrival_rate=r, **kw)
            t_cold = time.perf_counter() - t0
            t0 = time.perf_counter()
            warm = fpm._mean_field(sc, net, arrival_rate=r, start=base, **kw)
            t_warm = time.perf_counter() - t0
            dt = float(np.max(np.abs(warm.trip_time - cold.trip_time) / cold.trip_time))
            print(f"{name:22s} {r:8.4f} {cold.iterations:7d} {warm.iterations:7d} {t_cold:7.1f} {t_warm:7.1f} "
                  f"{t_warm / t_cold:6.2f} {dt:10.2e}", flush=True)


if __name__ == "__main__":
    main()
