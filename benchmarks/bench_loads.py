"""Loads benchmark: the engine against naive references, run in the same process.

Run with ``make bench`` (or ``.venv/bin/python benchmarks/bench_loads.py [--quick]``).
Every case prints the engine's time, the reference's time on the same input and their
ratio, and checks that both give the same ξ. Machines here are noisy: read the ratios,
not the absolute seconds.

Targets (issue 2, issue 13):
  * 5x5 grid corner to corner, edge-simple, exact (323,632 trips): under 4 s
  * Monte Carlo, 100,000 trips on the 6x6 grid: under 30 s
  * Monte Carlo, edge-simple, 20x20 grid corner to corner, 100,000 trips: under 60 s (0.6 ms a
    trip), against the Python per-trip sampler it replaced (SswCache + draw, ~11 ms a trip),
    timed on a few hundred trips and scaled per trip
  * memoryless rules on a 100x100 grid: under 10 s
  * exact enumeration of the 6x6 grid: the budget message points to monte-carlo

The naive references are those of the test suite (``tests/oracles.py``): plain DFS over
trips with a networkx Dijkstra per candidate per step, a per-trip sampler using the same
per-step Dijkstra, and dense linear algebra with one absorbing solve per node.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from oracles import brute_force_simple, build_graph, choice, dense_chain  # noqa: E402

from robotraffic.errors import BudgetExceeded  # noqa: E402
from robotraffic.generators import grid_document, grid_node_id  # noqa: E402
from robotraffic.loads import od_loads  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.scenario import parse_scenario  # noqa: E402


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def grid(k):
    d = grid_document(k, k)
    return d, RoadNetwork(parse_scenario(d)), grid_node_id(0, 0), grid_node_id(k - 1, k - 1)


def line(name, engine_s, ref_s, note=""):
    ratio = ref_s / engine_s if engine_s > 0 else math.inf
    print(f"{name:<46} engine {engine_s:8.3f} s   reference {ref_s:9.3f} s   speed-up x{ratio:8.1f}  {note}")


def exact_case(k):
    d, net, s, t = grid(k)
    res, te = timed(lambda: od_loads(net, s, t, rule="edge-simple", method="exact"))
    (xi, _v, _tr, trips), tr = timed(lambda: brute_force_simple(d, s, t, "edge-simple"))
    err = max(abs(res.node_xi[net.index[n]] - xi[n]) for n in xi)
    same = "identical" if err < 1e-10 and trips == res.trips_enumerated else f"DIFFER (max {err:.2g})"
    line(f"{k}x{k} edge-simple exact ({res.trips_enumerated} trips)", te, tr, f"results {same}")
    return te


def naive_sample(g, s, t, rng):
    u, used, path = s, set(), [s]
    while u != t:
        opts = choice(g, u, t, used, set(), "edge-simple")
        r, acc = rng.random(), 0.0
        for x, sec, p in opts:
            acc += p
            if r < acc:
                break
        used.add(sec)
        u = x
        path.append(u)
    return path


def monte_carlo_case(samples):
    d, net, s, t = grid(6)
    res, te = timed(lambda: od_loads(net, s, t, rule="edge-simple", method="monte-carlo", samples=samples, seed=1))
    g = build_graph(d)
    rng = np.random.default_rng(1)
    n_ref = 300
    _, tr = timed(lambda: [naive_sample(g, s, t, rng) for _ in range(n_ref)])
    tr_scaled = tr * samples / n_ref
    line(f"6x6 edge-simple monte-carlo ({samples} trips)", te, tr_scaled,
         f"reference timed on {n_ref} trips, scaled; max se {res.node_xi_se.max():.1e}")
    return te


def monte_carlo_20x20_case(samples, n_ref):
    """The compiled trip sampler against the per-trip Python sampler it replaced, same run."""
    import os

    from robotraffic.loads.montecarlo import per_trip_reference_loads
    from robotraffic.loads.trips import use_numba

    _, net, s, t = grid(20)
    path = "numba" if use_numba() else "fallback (ROBOTRAFFIC_NUMBA=0 or no numba)"
    # first use: compile, or load numba's on-disk cache; timed apart from the sampling
    _, t_first = timed(lambda: od_loads(net, s, t, rule="edge-simple", method="monte-carlo", samples=1, seed=0))
    res, te = timed(lambda: od_loads(net, s, t, rule="edge-simple", method="monte-carlo", samples=samples, seed=1))
    ref, tr = timed(lambda: per_trip_reference_loads(net, s, t, samples=n_ref, seed=1))
    per_new, per_ref = te / samples, tr / n_ref
    line(f"20x20 edge-simple monte-carlo ({samples} trips)", te, per_ref * samples,
         f"old per-trip sampler timed on {n_ref} trips, scaled")
    print(f"{'':<4}{path}: {per_new * 1e3:.3f} ms a trip ({res.states / samples:.0f} steps a trip) vs "
          f"{per_ref * 1e3:.2f} ms ({ref.states / n_ref:.0f} steps); first call {t_first:.1f} s "
          f"(compile or cache load); max se of xi {res.node_xi_se.max():.1e}; load average {os.getloadavg()[0]:.1f}")
    return te


def memoryless_case(k, k_ref):
    out = {}
    for rule in ("unrestricted", "no-backtrack"):
        _, net, s, t = grid(k)
        res, te = timed(lambda: od_loads(net, s, t, rule=rule, method="exact"))
        dref, netref, sr, trr = grid(k_ref)
        eng_small, te_small = timed(lambda: od_loads(netref, sr, trr, rule=rule, method="exact"))
        (xi, _v, _tr), tr = timed(lambda: dense_chain(dref, sr, trr, rule))
        err = max(abs(eng_small.node_xi[netref.index[n]] - xi[n]) for n in xi)
        line(f"{k_ref}x{k_ref} {rule} exact (vs dense)", te_small, tr, f"max |Δξ| {err:.1e}")
        print(f"{'':<4}{k}x{k} {rule}: {te:.2f} s ({res.states} chain states)")
        out[rule] = te
    return out


def budget_case():
    _, net, s, t = grid(6)
    t0 = time.perf_counter()
    try:
        od_loads(net, s, t, rule="edge-simple", method="exact")
        msg = "no budget error (unexpected)"
    except BudgetExceeded as exc:
        msg = str(exc)
    print(f"6x6 edge-simple exact: after {time.perf_counter() - t0:.1f} s: {msg}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="small cases only (4x4 exact, 30x30 memoryless)")
    args = ap.parse_args()
    print("robotraffic loads benchmark (ratios = reference time / engine time, same process)")
    te5 = exact_case(4 if args.quick else 5)
    te_mc20 = monte_carlo_20x20_case(10_000 if args.quick else 100_000, 100 if args.quick else 300)
    te_mc = monte_carlo_case(10_000 if args.quick else 100_000)
    times = memoryless_case(30 if args.quick else 100, 8)
    if not args.quick:
        budget_case()
        print()
        print(f"targets: 5x5 exact {te5:.2f} s (< 4 s), monte-carlo {te_mc:.2f} s (< 30 s), "
              f"20x20 monte-carlo 1e5 trips {te_mc20:.1f} s (< 60 s), "
              f"100x100 unrestricted {times['unrestricted']:.2f} s / no-backtrack {times['no-backtrack']:.2f} s (< 10 s)")


if __name__ == "__main__":
    main()
