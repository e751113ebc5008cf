"""Traffic-control benchmark: tasks served per hour against fleet size, and the control's cost per hop.

Run with ``.venv/bin/python benchmarks/bench_control.py [--quick]`` (``make bench`` runs it).

1. The 20 x 20 hall (5 m aisles, 8 docks on 3 m dead-end spurs, fleet mode with a backlog,
   shortest-unless-occupied), 4 simulated hours, 100 / 140 / 170 / 200 robots, under both
   controls. Targets (issue: traffic control that keeps a large fleet moving): under
   avoid-deadlocks tasks/h does not fall from 100 to 200 robots, and at 200 it is at least
   hold-and-wait's at 140; no run ends in an unreported stall.
2. Cost of the control per hop: the same 20 x 20 grid fleet (bench_sim's, 200 robots, 1 h)
   under both controls, µs per section traversal, ratio avoid-deadlocks / hold-and-wait
   (target <= 1.5), measured in the same process.
"""

from __future__ import annotations

import argparse
import time

from bench_sim import grid_fleet

from robotraffic.generators import hall_document
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.sim import FleetSimulation


def run(doc: dict) -> tuple[float, object]:
    sc = parse_scenario(doc)
    sim = FleetSimulation(sc, RoadNetwork(sc))
    t0 = time.perf_counter()
    res = sim.run()
    return time.perf_counter() - t0, res


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--seed", type=int, default=9)
    args = ap.parse_args()
    duration = 3600.0 if args.quick else 4 * 3600.0
    print(f"robotraffic traffic-control benchmark (20 x 20 hall, {duration / 3600:g} h, seed {args.seed})")
    print(f"{'control':16s} {'robots':>6s} {'tasks/h':>8s} {'trips/h':>8s} {'deadlocks':>9s} {'gridlocks':>9s} "
          f"{'halted':>8s} {'stuck':>5s} {'wall s':>7s} {'us/hop':>7s}")
    table: dict[tuple[str, int], float] = {}
    for control in ("hold-and-wait", "avoid-deadlocks"):
        for robots in (100, 140, 170, 200):
            d = hall_document(20, 20, robots=robots, duration=duration, seed=args.seed)
            d["simulation"]["traffic_control"] = control
            wall, res = run(d)
            hours = res.end_time / 3600.0
            tph = res.tasks_served / hours if hours else 0.0
            table[(control, robots)] = tph
            print(f"{control:16s} {robots:6d} {tph:8.0f} {res.trips_completed / hours if hours else 0:8.0f} "
                  f"{sum(1 for x in res.deadlocks if x.kind == 'deadlock'):9d} {res.gridlocks:9d} "
                  f"{res.halt_reason or '-':>8s} {res.stuck_robots:5d} {wall:7.1f} {wall / max(res.hops, 1) * 1e6:7.1f}",
                  flush=True)
    ad = [table[("avoid-deadlocks", n)] for n in (100, 140, 170, 200)]
    plateau = all(b >= 0.95 * a for a, b in zip(ad, ad[1:]))
    print(f"avoid-deadlocks tasks/h from 100 to 200 robots: {' -> '.join(f'{x:.0f}' for x in ad)} "
          f"({'no fall' if plateau else 'FALLS'}; target: no fall)")
    hw140 = table[("hold-and-wait", 140)]
    print(f"avoid-deadlocks at 200 / hold-and-wait at 140: {ad[-1]:.0f} / {hw140:.0f} = x{ad[-1] / hw140:.2f} "
          "(target >= 1)")
    # cost per hop, same grid fleet under both controls
    per = {}
    for control in ("hold-and-wait", "avoid-deadlocks"):
        d = grid_fleet(20, 200, 3600.0).model_dump(by_alias=True, exclude_none=True)
        d["simulation"]["traffic_control"] = control
        wall, res = run(d)
        per[control] = wall / max(res.hops, 1) * 1e6
    print(f"hop cost, 20 x 20 grid, 200 robots, 1 h: hold-and-wait {per['hold-and-wait']:.1f} us, avoid-deadlocks "
          f"{per['avoid-deadlocks']:.1f} us: ratio x{per['avoid-deadlocks'] / per['hold-and-wait']:.2f} (target <= 1.5)")


if __name__ == "__main__":
    main()
