"""Simulation benchmark: the cost of a robot hop against bare SimPy, and a large fleet.

Run with ``.venv/bin/python benchmarks/bench_sim.py [--quick]`` (``make bench`` runs it).

1. Hop cost. The same pattern — request the next section, travel it, request the next
   crossing, pass it — written in bare SimPy with ``simpy.Resource`` (a baseline with no
   routing, no records, no deadlock detection) and run by the engine with its full routing
   (the paper's choice rule with cached distance tables), deadlock detection and records.
   Target: engine ≤ 3 × bare per hop.
2. 200 robots for 8 simulated hours on a 20 × 20 grid in fleet mode (backlog): target under
   90 s. Memory: resident size at 1/4 and at the end of the run; records are one tuple per
   trip, so it grows with trips, not with events.
3. The same fleet with every robot's position-error state: its cost as a share of that run's
   simulation (target <= 25 %), by the selected kernel (numba unless ROBOTRAFFIC_NUMBA=0) and,
   for comparison, by the NumPy fallback on the same traversal log (the same numbers).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import simpy

from robotraffic.generators import grid_document
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.sim import FleetSimulation


def rss_bytes() -> int:
    """Resident set size of this process (Linux /proc), 0 where unavailable."""
    try:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[1]) * 4096
    except OSError:
        return 0


def grid_fleet(k: int, robots: int, duration: float, docks=None, spacing: float = 6.0, robot: bool = False):
    docks = docks or [(0, 0), (0, k - 1), (k - 1, 0), (k - 1, k - 1), (0, k // 2), (k - 1, k // 2), (k // 2, 0), (k // 2, k - 1)]
    d = grid_document(k, k, spacing=spacing, docks=docks, demand=[(a, b, 1.0) for a in docks for b in docks if a != b],
                      width=1.5)
    d["simulation"] = {
        "mode": "fleet", "duration": duration, "fleet": {"robots": robots, "backlog": True}, "dwell": 10.0,
        "crossing_time": 1.0, "speed": 1.0,
    }
    if robot:  # a landmark every 4 aisles, and every robot carrying its error state
        d["network"]["landmarks"] = [
            {"id": f"L{i}_{j}", "x": i * 4 * spacing + spacing / 2, "y": j * 4 * spacing + spacing / 2}
            for i in range(k // 4 + 1) for j in range(k // 4 + 1)
        ]
        d["robot"] = {}
    return parse_scenario(d)


def bare_simpy_hops(net: RoadNetwork, robots: int, hops_each: int, crossing_time: float, speed: float, seed: int = 1):
    """Bare SimPy: robots walk random arc sequences through Resources; returns (seconds, hops)."""
    env = simpy.Environment()
    arc_res = [simpy.Resource(env, capacity=1) for _ in range(net.n_arcs)]
    node_res = [simpy.Resource(env, capacity=1) for _ in range(net.n_nodes)]
    rng = np.random.default_rng(seed)
    travel = net.length / speed
    count = [0]

    def walk(start):
        u = start
        for _ in range(hops_each):
            outs = net.out_arcs[u]
            a = int(outs[rng.integers(len(outs))])
            with arc_res[a].request() as req:
                yield req
                yield env.timeout(travel[a])
                x = int(net.head[a])
                nreq = node_res[x].request()
                yield nreq
            yield env.timeout(crossing_time)
            node_res[x].release(nreq)
            count[0] += 1
            u = x

    starts = rng.choice(net.n_nodes, size=robots, replace=False)
    for s in starts:
        env.process(walk(int(s)))
    t0 = time.perf_counter()
    env.run()
    return time.perf_counter() - t0, count[0]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    print("robotraffic simulation benchmark")
    # 1. hop cost, light traffic so that both sides do the uncongested pattern
    sc = grid_fleet(10, 20, 4 * 3600.0 if not args.quick else 3600.0, spacing=10.0)
    net = RoadNetwork(sc)
    sim = FleetSimulation(sc, net)
    t0 = time.perf_counter()
    sim.run()
    t_engine = time.perf_counter() - t0
    hops = sim.result.hops
    t_bare, hops_bare = bare_simpy_hops(net, 20, max(hops // 20, 1), 1.0, 1.0)
    per_e, per_b = t_engine / hops * 1e6, t_bare / hops_bare * 1e6
    print(f"hop cost: engine {per_e:6.1f} us/hop ({hops} hops), bare SimPy {per_b:6.1f} us/hop "
          f"({hops_bare} hops): ratio x{per_e / per_b:.2f} (target <= 3)")
    # 2. the large fleet
    duration = 8 * 3600.0 if not args.quick else 1800.0
    sc = grid_fleet(20, 200, duration)
    net = RoadNetwork(sc)
    sim = FleetSimulation(sc, net)
    marks = []

    def progress(now):
        if not marks and now >= duration / 4:
            marks.append(rss_bytes())

    t0 = time.perf_counter()
    res = sim.run(progress=progress)
    wall = time.perf_counter() - t0
    mem_end = rss_bytes()
    print(f"20x20 grid, 200 robots, {duration / 3600:g} h fleet mode: {wall:.1f} s wall, {res.hops} hops "
          f"({wall / max(res.hops, 1) * 1e6:.1f} us/hop), {len(res.trips)} trips, {len(res.deadlocks)} deadlocks "
          f"resolved, halted={res.halted} (target < 90 s for 8 h)")
    # 3. the same fleet with every robot carrying its position-error state (as `simulate` runs it: the
    # simulation logs the traversals, then the error states are advanced), with each kernel on the same log
    from robotraffic.localization.fleet import FleetErrorLog, fleet_position_errors, kernel_name

    sc = grid_fleet(20, 200, duration, robot=True)
    net = RoadNetwork(sc)
    log = FleetErrorLog()
    sim = FleetSimulation(sc, net, on_traverse=log)
    t0, c0 = time.perf_counter(), time.process_time()
    res_e = sim.run()
    t_sim, c_sim = time.perf_counter() - t0, time.process_time() - c0
    sensor = sim.rng_sensor.bit_generator.state
    kernels = [kernel_name()] + (["numpy"] if kernel_name() == "numba" and not args.quick else [])
    t_load, c_load, load_note = 0.0, 0.0, ""
    if kernels[0] == "numba":  # once per process: import numba, load the cached kernel (or compile it)
        tiny = FleetErrorLog()
        for args_ in zip(log.robot[:500], log.arc[:500], log.t0[:500], log.t1[:500]):
            tiny(*args_)
        t0, c0 = time.perf_counter(), time.process_time()
        fleet_position_errors(sc, net, tiny, np.random.default_rng(0), kernel="numba")
        t_load, c_load = time.perf_counter() - t0, time.process_time() - c0
        from robotraffic.localization import _fleet_numba

        missed = _fleet_numba._kernel.stats.cache_misses
        load_note = (f"compiling the kernel (cache miss: its sources changed since the last run) {t_load:.1f} s"
                     if sum(missed.values()) else f"importing numba and loading the cached kernel {t_load:.1f} s")
    stats = {}
    for k in kernels:
        rng = np.random.default_rng()
        rng.bit_generator.state = sensor
        t0, c0 = time.perf_counter(), time.process_time()
        st = fleet_position_errors(sc, net, log, rng, kernel=k)
        stats[k] = (time.perf_counter() - t0, st, time.process_time() - c0)
    t_err, st, c_err = stats[kernels[0]]
    print(f"  with the per-robot error state ({kernels[0]} kernel): {t_sim + t_err + t_load:.1f} s wall, of which error "
          f"states {t_err + t_load:.1f} s = {(t_err + t_load) / t_sim:.0%} of the simulation (target <= 25 %); "
          f"mean NEES {st.nees_mean:.2f} (3 if consistent); in CPU time of this process "
          f"{(c_err + c_load) / c_sim:.0%} ({c_err + c_load:.1f} of {c_sim:.1f} s)")
    if load_note:
        print(f"    once per process: {load_note}; without it {t_err:.1f} s = {t_err / t_sim:.0%}")
    if "numpy" in stats and kernels[0] != "numpy":
        t_np, st_np, c_np = stats["numpy"]
        same = st_np.rows == st.rows or all(
            np.array_equal(np.array(a[2:], float), np.array(b[2:], float), equal_nan=True) for a, b in zip(st.rows, st_np.rows))
        print(f"  numpy fallback (ROBOTRAFFIC_NUMBA=0): {t_np:.1f} s = {t_np / t_sim:.0%} of the simulation "
              f"(CPU time {c_np / c_sim:.0%}); "
              f"identical statistics: {same and np.array_equal(st.nees_last, st_np.nees_last)}")
    per_hop = (t_sim + t_err + t_load) / max(res_e.hops, 1) * 1e6
    print(f"  hop cost with the error state: {per_hop:.1f} us/hop = x{per_hop / per_b:.2f} of bare SimPy (target <= 3)")
    if marks:
        print(f"resident memory: {marks[0] / 1e6:.1f} MB at 1/4 of the run, {mem_end / 1e6:.1f} MB at the end "
              f"({(mem_end - marks[0]) / max(len(res.trips), 1):.0f} bytes per further trip record)")


if __name__ == "__main__":
    main()
