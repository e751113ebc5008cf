"""Sweep benchmark: a 2-parameter x 3-value x 10-replication sweep of the paper workspace,
with 1 and with 2 local worker processes (same process, same machine). Target: speed-up >= 1.6x.

Run: .venv/bin/python benchmarks/bench_sweep.py [--quick]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import yaml

from robotraffic.scenario import parse_scenario
from robotraffic.sweep import sweep

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    d = yaml.safe_load((ROOT / "scenarios" / "paper-four-docks.yaml").read_text())
    d["simulation"] = {"mode": "fleet", "duration": 2 * 3600.0 if args.quick else 8 * 3600.0,
                       "fleet": {"robots": 4}, "arrival_rate": 0.02, "dwell": 10}
    sc = parse_scenario(d)
    grid = {"simulation.fleet.robots": [2, 4, 6], "simulation.arrival_rate": [0.01, 0.02, 0.03]}
    reps = 10
    times = {}
    results = {}
    for workers in (1, 2):
        t0 = time.perf_counter()
        results[workers] = sweep(sc, grid, reps, workers=workers)
        times[workers] = time.perf_counter() - t0
        print(f"{workers} worker(s): {times[workers]:.1f} s for {len(results[workers].runs)} runs")
    same = results[1].runs.equals(results[2].runs)
    print(f"speed-up with 2 workers: x{times[1] / times[2]:.2f} (target >= 1.6); identical results: {same}")


if __name__ == "__main__":
    main()
