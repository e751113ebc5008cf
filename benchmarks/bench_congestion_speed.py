"""Congestion enumeration speed: the compiled engine against the plain-Python reference (issue 11).

Run with ``.venv/bin/python benchmarks/bench_congestion_speed.py [--old-limit SECONDS] [--cases a,b]``.

For each case, ``predict_congestion`` (the fixed point: every pair's congestion ξ on every
iterate) is timed with the engine (``loads/_congestion_numba.py``; numpy per layer with
``ROBOTRAFFIC_NUMBA=0``) and with the reference it replaced (tests/congestion_reference.py, the
per-state Python enumeration, swapped in for the run), in the same process; ``same`` says
whether the two fixed points agree bit for bit (q, holding times, trip times, every pair's ξ).
The engine is run once before the timing so numba's cache load is not counted (``first`` is
that first call, import and load included). ``measured`` times the measured-q congestion ξ of
every pair (q, q' and the wait outcomes of a short simulation) the same way.

Cases: ``paper`` (scenarios/paper-four-docks.yaml as it is), ``hall`` (the generator's 3 × 3
hall, open mode 0.3 trips/s), ``wh0.1`` / ``wh0.2`` / ``wh0.3`` (scenarios/warehouse.yaml in
open mode at that rate), ``wh-fleet`` (the warehouse's own fleet mode). The reference is timed
only where it is expected to finish within ``--old-limit`` seconds (it took 77 s on the
warehouse at 0.1 trips/s and more than 20 minutes at 0.3).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import congestion_reference as ref  # noqa: E402

from robotraffic.generators import hall_document  # noqa: E402
from robotraffic.loads import congestion as cg  # noqa: E402
from robotraffic.loads.congestion import fixed_point as cg_fixed_point  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.scenario import load_scenario, parse_scenario  # noqa: E402
from robotraffic.shortest_ways import SswCache  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
# reference seconds measured before the engine (idle machine), to decide whether to run it
OLD_EXPECTED = {"paper": 0.3, "hall": 3.0, "wh0.1": 77.0, "wh0.2": 400.0, "wh0.3": 1200.0, "wh-fleet": 60.0}


def open_mode(sc, rate: float):
    return sc.model_copy(update={"simulation": sc.simulation.model_copy(
        update={"mode": "open", "arrival_rate": rate, "warmup": 300.0})})


def case(name: str):
    if name == "paper":
        return load_scenario(ROOT / "scenarios" / "paper-four-docks.yaml")
    if name == "hall":
        return open_mode(parse_scenario(hall_document(3, 3)), 0.3)
    wh = load_scenario(ROOT / "scenarios" / "warehouse.yaml")
    if name == "wh-fleet":
        return wh
    return open_mode(wh, float(name[2:]))


class reference_engine:
    """Swap the reference enumeration into ``predict_congestion`` for the block."""

    def __enter__(self):
        self.saved = cg_fixed_point._Decisions, cg_fixed_point.congestion_loads
        cg_fixed_point._Decisions, cg_fixed_point.congestion_loads = ref._Decisions, ref.reference_congestion_loads

    def __exit__(self, *exc):
        cg_fixed_point._Decisions, cg_fixed_point.congestion_loads = self.saved


def same(a, b) -> bool:
    if a.status != b.status or a.iterations != b.iterations:
        return False
    if not all(np.array_equal(x, y) for x, y in ((a.q, b.q), (a.hold, b.hold), (a.trip_time, b.trip_time))):
        return False
    return all(np.array_equal(x.node_xi, y.node_xi) and x.turns == y.turns for x, y in zip(a.per_od, b.per_od))


def timed(f):
    t0 = time.perf_counter()
    out = f()
    return out, time.perf_counter() - t0


def measured_q_of(sc, net):
    """q, q' and wait outcomes measured by a 1,800 s simulation (open mode keeps its rate)."""
    from robotraffic.sim import simulate

    short = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={"duration": 1800.0,
                                                                                 "replications": 1})})
    return cg.measured_q(net, simulate(short, net))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cases", default="paper,hall,wh0.1,wh0.2,wh0.3,wh-fleet")
    ap.add_argument("--old-limit", type=float, default=100.0,
                    help="time the reference only where it took at most this many seconds before")
    ap.add_argument("--measured", action="store_true", help="also time measured-q congestion ξ (simulates)")
    args = ap.parse_args()
    print(f"ROBOTRAFFIC_NUMBA={os.environ.get('ROBOTRAFFIC_NUMBA', '1')}; load average {os.getloadavg()[0]:.1f} "
          f"on {os.cpu_count()} cores")
    print("| case | sections | pairs | status | iterations | states / iterate | first s | engine s | "
          "reference s | ratio | same |")
    print("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---|")
    for name in args.cases.split(","):
        sc = case(name)
        net = RoadNetwork(sc)
        first_call = None
        if name == args.cases.split(",")[0]:
            _, first_call = timed(lambda: cg.predict_congestion(sc, net, cache=SswCache(net)))
        new, t_new = timed(lambda: cg.predict_congestion(sc, net, cache=SswCache(net)))
        states = sum(od.states for od in new.per_od)
        row = [name, str(net.n_sections), str(len(new.per_od)), new.status, str(new.iterations), f"{states:,}",
               "—" if first_call is None else f"{first_call:.2f}", f"{t_new:.2f}"]
        if OLD_EXPECTED.get(name, 1e9) <= args.old_limit:
            with reference_engine():
                old, t_old = timed(lambda: cg.predict_congestion(sc, net, cache=SswCache(net)))
            row += [f"{t_old:.2f}", f"{t_old / t_new:.1f}×", "yes" if same(new, old) else "NO"]
        else:
            row += ["not run", "—", "—"]
        print("| " + " | ".join(row) + " |", flush=True)
        if args.measured:
            mq = measured_q_of(sc, net)
            first = "plan" if sc.simulation.traffic_control == "avoid-deadlocks" else "shortest"
            pairs = [(o, d) for o, d, _ in sc.od_pairs()]

            def run(f):
                c = SswCache(net)
                return [f(net, o, d, mq.q, q_alt=mq.q_alt, wait_weights=mq.wait_weights, first=first, cache=c,
                          seed=sc.seed) for o, d in pairs]

            a, ta = timed(lambda: run(cg.congestion_loads))
            b, tb = timed(lambda: run(ref.reference_congestion_loads))
            ok = all(np.array_equal(x.node_xi, y.node_xi) for x, y in zip(a, b))
            print(f"|   measured q, {name} | | {len(pairs)} | | | {sum(x.states for x in a):,} | | {ta:.2f} | "
                  f"{tb:.2f} | {tb / ta:.1f}× | {'yes' if ok else 'NO'} |", flush=True)


if __name__ == "__main__":
    main()
