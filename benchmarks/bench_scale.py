"""Scale benchmark (issue 7): a 50 x 50 grid (2,500 crossings), 500 robots, fleet mode for one
simulated hour: analytic loads (memoryless rule), simulation, validation, report.
Targets: within 10 minutes and 4 GiB. Run: .venv/bin/python benchmarks/bench_scale.py
"""

from __future__ import annotations

import resource
import tempfile
import time

from robotraffic.generators import grid_document
from robotraffic.loads import analytic_loads
from robotraffic.network import RoadNetwork
from robotraffic.report import write_report
from robotraffic.scenario import parse_scenario
from robotraffic.sim import simulate
from robotraffic.study import Study
from robotraffic.validation import validate


def main() -> None:
    k = 50
    docks = [(0, c) for c in range(0, k, 7)] + [(k - 1, c) for c in range(3, k, 7)]
    d = grid_document(k, k, spacing=5.0, docks=docks, demand=[(docks[i], docks[(i + len(docks) // 2) % len(docks)], 1.0) for i in range(len(docks))])
    d["loads"] = {"rule": "no-backtrack"}
    d["simulation"] = {"mode": "fleet", "duration": 3600.0, "fleet": {"robots": 500, "backlog": True}, "dwell": 10}
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    t = {}
    t0 = time.perf_counter()
    loads = analytic_loads(sc, net)
    t["loads"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    results = simulate(sc, net)
    t["simulation"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    val = validate(sc, net, results, loads)
    t["validation"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        write_report(f"{tmp}/r", Study(sc, net, loads, runs=results, validation=val), scenario_file=None, argv=[])
    t["report"] = time.perf_counter() - t0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    r = results[0]
    print(f"50x50 grid ({net.n_nodes} nodes, {net.n_sections} sections), {len(sc.od_pairs())} OD pairs, 500 robots, 1 h:")
    print("  " + ", ".join(f"{k} {v:.1f} s" for k, v in t.items()) + f"; total {sum(t.values()):.1f} s (target < 600 s)")
    print(f"  {r.hops} hops, {len(r.trips)} trips, {len(r.deadlocks)} deadlocks, halted={r.halted}; "
          f"validation {val.verdict}; peak RSS {rss:.0f} MB (target < 4096 MB)")


if __name__ == "__main__":
    main()
