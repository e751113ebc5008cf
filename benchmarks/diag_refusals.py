"""Diagnostic of the fixed point's refusal model (``_Refusals``) against avoid-deadlocks (issue 11).

Run with ``PYTHONPATH=src .venv/bin/python benchmarks/diag_refusals.py [--layout hall3x3-l2]
[--rates 0.75,1,1.2] [--trips 20000]``.

For every rate one replication is simulated (as ``bench_congestion.py``: open mode, 300 s warm-up,
``--trips`` trips) with counters wrapped around :class:`robotraffic.sim.control.AvoidDeadlocks`
(read only: no random draw, no state change, so the trips are those of a plain run):

* per (arrival arc b, first section a*, target t) the decisions (their first evaluation after the
  warm-up), those that found a* occupied, those where a* was free and the control was asked about
  it, and those it refused;
* per (b, other candidate c, t) the asks and refusals (as ``SimResult.target_alt_checks``);
* for every refusal the number of robots on the shortest circular wait the move would close in
  the escape graph (h → v when h holds a slot of v's plan): 2, 3, 4, ≥ 5, or 0 when none is found
  (a refusal by the repair's budget or a plan without a sink);
* the time-averaged number of robots per (section direction, target) from the hop records: a
  hold starts at the entry into the node before the section (avoid-deadlocks takes the exit with
  the node) and ends at the entry into the node after it.

Then the fixed point (``predict_congestion``) is run and its refusal probabilities r_t(b, c) — for
a* and for the other candidates — are compared with the measured shares, weighted by the asks, at
its final iterate and also recomputed by the same ``_Refusals`` with the *simulated* robots per
(section direction, target) substituted for the predicted ones (errors of the formula apart from
errors of the flows); each also with two-robot cycles only (``REFUSAL_CYCLES = 2``).
"""

from __future__ import annotations

import argparse
import os
import pickle
import sys
import tempfile
from collections import defaultdict
from contextlib import contextmanager

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import EPS, layout, open_mode  # noqa: E402

from robotraffic.loads import congestion as cg  # noqa: E402
from robotraffic.loads.congestion import refusals as cg_refusals  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.shortest_ways import SswCache  # noqa: E402
from robotraffic.sim import control as ctl  # noqa: E402
from robotraffic.sim import simulate  # noqa: E402

CACHE = os.path.join(tempfile.gettempdir(), "robotraffic-diag-refusals")  # the counted runs, per (layout, rate, trips)


def _cycle_length(self: ctl.AvoidDeadlocks, mover, slot, need, i0: int) -> int:
    """Robots on the shortest escape-graph cycle through ``mover`` after it moved into ``slot``
    with plan ``need[i0:]`` (0: no cycle found)."""
    preds = set()
    for s, _ in need[i0:]:
        if s is None:
            return 0
        for h in s.holders:
            if h is not mover:
                preds.add(h)
    if not preds:
        return 0
    after = self._after(mover, slot)
    frontier = []
    seen = set()
    for s in after:
        for w in s.needers:
            if w is not mover and self._holds(w) and w not in seen:
                seen.add(w)
                frontier.append(w)
    dist = 1
    while frontier:
        if any(w in preds for w in frontier):
            return dist + 1
        nxt = []
        for v in frontier:
            for s in self._held(v):
                for y in s.needers:
                    if y is not mover and y not in seen and self._holds(y):
                        seen.add(y)
                        nxt.append(y)
        frontier = nxt
        dist += 1
    return 0


@contextmanager
def counting():
    """Wrap AvoidDeadlocks' _pick / _try_arc / _note_decision with read-only counters."""
    first = defaultdict(lambda: [0, 0, 0, 0])  # (b, a*, t) -> [decisions, occupied, asked, refused]
    alt = defaultdict(lambda: [0, 0])  # (b, c, t) -> [asked, refused]
    kinds = defaultdict(lambda: defaultdict(int))  # ("first"|"other", b, c, t) -> {cycle length: refusals}
    orig_pick, orig_try, orig_note = ctl.AvoidDeadlocks._pick, ctl.AvoidDeadlocks._try_arc, \
        ctl.AvoidDeadlocks._note_decision

    def pick(self, robot, u, t, used, queue_full):
        self.__dict__.setdefault("_dg", {})[robot.id] = {}
        self._dg_on = True
        try:
            return orig_pick(self, robot, u, t, used, queue_full)
        finally:
            self._dg_on = False

    def try_arc(self, robot, a, u, t, used):
        out = orig_try(self, robot, a, u, t, used)
        if getattr(self, "_dg_on", False):
            ok, route, need, i, _ = out
            self._dg[robot.id][a] = (ok, 0 if ok else _cycle_length(self, robot, self.sim.arc_slot[a], need, i + 1))
        return out

    def note(self, robot, u, used, pref, blocked, alts):
        key = (robot.trip.trip if robot.trip is not None else -1, u, used)
        if robot.decided != key and self.sim.env.now >= self.sim._warm:
            b = robot.came_by
            t = robot.trip.destination if robot.trip is not None else -1
            dg = self.__dict__.get("_dg", {}).get(robot.id, {})
            f = first[(b, pref, t)]
            f[0] += 1
            if pref in dg:
                f[2] += 1
                if not dg[pref][0]:
                    f[3] += 1
                    kinds[("first", b, pref, t)][dg[pref][1]] += 1
            elif blocked:
                f[1] += 1
            if blocked:
                for a, _free, *how in alts:
                    if how and how[0]:
                        x = alt[(b, a, t)]
                        x[0] += 1
                        if how[1]:
                            x[1] += 1
                            kinds[("other", b, a, t)][dg[a][1] if a in dg else -1] += 1
        return orig_note(self, robot, u, used, pref, blocked, alts)

    ctl.AvoidDeadlocks._pick, ctl.AvoidDeadlocks._try_arc, ctl.AvoidDeadlocks._note_decision = pick, try_arc, note
    try:
        yield first, alt, kinds
    finally:
        ctl.AvoidDeadlocks._pick, ctl.AvoidDeadlocks._try_arc, ctl.AvoidDeadlocks._note_decision = \
            orig_pick, orig_try, orig_note


def sim_occupancy(net: RoadNetwork, sc, res, targets: list[int]) -> np.ndarray:
    """Time-averaged robots per (section direction, target) after the warm-up, from the hops."""
    m = net.n_arcs
    arc_of = {(int(net.tail[a]), int(net.head[a])): a for a in range(m)}
    col = {t: k for k, t in enumerate(targets)}
    dest = {r.trip: r.destination for r in res.trips}
    cross = sc.simulation.crossing_time
    limited = [c is not None for c in net.capacity]
    warm, end = res.warmup, res.end_time
    occ = np.zeros((m, len(targets)))
    for h in res.hop_records:
        if h.trip is None or h.t_end is None:
            continue
        a = arc_of[(h[3], h[4])]
        t0 = h.t_start - (cross if limited[int(net.tail[a])] else 0.0)
        t0, t1 = max(t0, warm), min(h.t_end, end)
        if t1 > t0:
            occ[a, col[dest[h.trip]]] += t1 - t0
    return occ / (end - warm)


def run_sim(name: str, rate: float, trips: int):
    os.makedirs(CACHE, exist_ok=True)
    path = os.path.join(CACHE, f"{name}-{rate:g}-{trips}.pkl")
    if os.path.exists(path):
        with open(path, "rb") as f:
            return pickle.load(f)
    sc0 = layout(name)
    net = RoadNetwork(sc0)
    sc = open_mode(sc0, rate, duration=300.0 + trips / rate)
    sc_rec = sc.model_copy(update={"simulation": sc.simulation.model_copy(update={"record": ["hops"]})})
    with counting() as (first, alt, kinds):
        res = simulate(sc_rec, net)[0]
    targets = sorted({net.index[b] for _, b, _ in sc.od_pairs()})
    occ = sim_occupancy(net, sc, res, targets)
    # the wrapped counters reproduce the simulation's own (the same decisions, looks and refusals)
    for (b, c, t), (asked, refused) in alt.items():
        own = res.target_alt_checks[(b, c, t)]
        assert own[2] == asked and own[3] == refused, ((b, c, t), own, asked, refused)
    for (b, a, t), f in first.items():
        own = res.target_decisions[(b, a, t)]
        assert own[0] == f[0] and own[1] == f[1] + f[3], ((b, a, t), own, f)
    out = {"first": dict(first), "alt": dict(alt), "kinds": {k: dict(v) for k, v in kinds.items()}, "occ": occ,
           "targets": targets, "trav": float(np.mean([len(r.path) - 1 for r in res.completed()]))}
    with open(path, "wb") as f:
        pickle.dump(out, f)
    return out


def fp_refusals(sc, net: RoadNetwork):
    """The fixed point, its final refusal tables, its occupancy per (s, target) and a _Refusals to recompute."""
    fp = cg.predict_congestion(sc, net, tol=1e-4, eps=EPS)
    m = net.n_arcs
    secs = [net.sections[int(s)] for s in net.arc_section]
    slot_of = np.zeros(m, dtype=int)
    slot_key: dict = {}
    for a in range(m):
        key = ("sec", secs[a].index) if secs[a].single_lane else ("arc", a)
        slot_of[a] = slot_key.setdefault(key, len(slot_key))
    limited = [c is not None for c in net.capacity]
    head = [int(x) for x in net.head]
    entries = sc.od_pairs()
    refusals = cg_refusals._Refusals(net, SswCache(net), slot_of, limited, [net.index[b] for _, b, _ in entries])
    turns: list = []
    for o_ in sorted({net.index[a] for a, _, _ in entries}):
        turns += [(-1, int(a)) for a in net.out_arcs[o_]]
    for b in range(m):
        turns += [(b, int(a)) for a in net.out_arcs[head[b]] if int(net.arc_section[a]) != int(net.arc_section[b])]
    col = {t: k for k, t in enumerate(refusals.targets)}
    occ = np.zeros((m, len(refusals.targets)))
    for od, r in zip(fp.per_od, fp.rates):
        occ[:, col[net.index[od.destination]]] += r * od.arc_traversals * fp.hold
    trav = float(sum(s * od.arc_traversals.sum() for od, (_, _, s) in zip(fp.per_od, entries)))
    return fp, refusals, turns, occ, trav


def recompute(refusals, occ, turns, cycles: int, lanes=None, phi=None):
    old = cg_refusals.REFUSAL_CYCLES
    cg_refusals.REFUSAL_CYCLES = cycles
    try:
        if lanes is None:
            return refusals.probabilities(occ, turns)
        return refusals.probabilities(occ, turns, lanes, phi)
    finally:
        cg_refusals.REFUSAL_CYCLES = old


def compare(meas: dict, pred: tuple, which: str) -> tuple[float, float, float, float, float]:
    """(asks, measured refused share, predicted share, mean |predicted − measured| per (b, c, t), the
    MAE binomial sampling alone gives, mean √(r(1−r)/n)·√(2/π)) — all weighted by the asks — of a* or
    the other candidates."""
    first_p, other_p = pred[0], pred[1]  # (the third: the other candidates' refusals given a* held)
    tab = first_p if which == "first" else other_p
    n = k = p = e = z = 0.0
    for key, cnt in (meas["first"] if which == "first" else meas["alt"]).items():
        b, c, t = key
        asked, refused = (cnt[2], cnt[3]) if which == "first" else (cnt[0], cnt[1])
        if asked == 0 or t < 0:
            continue
        r = tab.get(t, {}).get((b, c), 0.0)
        n += asked
        k += refused
        p += asked * r
        e += asked * abs(r - refused / asked)
        z += asked * (r * (1 - r) / asked) ** 0.5 * (2 / np.pi) ** 0.5
    n1 = max(n, 1)
    return n, k / n1, p / n1, e / n1, z / n1


def table_of(tab: dict, m: int) -> dict:
    """fp.terms' per-target (m + 1, m) arrays as t -> {(b, c): r}."""
    out = {}
    for t, arr in tab.items():
        nz = np.argwhere(arr > 0)
        out[t] = {(int(i) - 1, int(j)): float(arr[i, j]) for i, j in nz}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--layout", default="hall3x3-l2")
    ap.add_argument("--rates", default="0.75,1,1.2")
    ap.add_argument("--trips", type=int, default=20_000)
    ap.add_argument("--top", type=int, default=12, help="(b, c, t) rows with the largest weighted error to list")
    args = ap.parse_args()
    sc0 = layout(args.layout)
    net = RoadNetwork(sc0)
    name = lambda a: f"{net.node_ids[int(net.tail[a])]}->{net.node_ids[int(net.head[a])]}" if a >= 0 else "origin"  # noqa: E731
    for rate in (float(x) for x in args.rates.split(",")):
        meas = run_sim(args.layout, rate, args.trips)
        sc = open_mode(sc0, rate, duration=300.0 + args.trips / rate)
        fp, refusals, turns, occ_fp, trav_fp = fp_refusals(sc, net)
        assert refusals.targets == meas["targets"]
        occ_sim = meas["occ"]
        m = net.n_arcs
        final = (table_of(fp.terms["refusal_first"], m), table_of(fp.terms["refusal"], m))
        lanes = np.array([net.sections[int(x)].lanes for x in net.arc_section], dtype=float)
        phi = fp.terms.get("phi")
        preds = {
            "fp final": final,
            "fp flows, 2-cycles": recompute(refusals, occ_fp, turns, 2, lanes, phi),
            "fp flows, 3-cycles": recompute(refusals, occ_fp, turns, 3, lanes, phi),
            "sim flows, 2-cycles": recompute(refusals, occ_sim, turns, 2, lanes, phi),
            "sim flows, 3-cycles": recompute(refusals, occ_sim, turns, 3, lanes, phi),
            "sim flows, 3-cycles, Poisson": recompute(refusals, occ_sim, turns, 3),
        }
        print(f"## {args.layout} at {rate:g} trips/s ({args.trips} trips): fixed point {fp.status}, {fp.iterations} it; "
              f"robots on sections sim {occ_sim.sum():.3f} / fp {occ_fp.sum():.3f}; sections per trip sim "
              f"{meas['trav']:.3f} / fp {trav_fp:.3f}")
        nd = sum(f[0] for k, f in meas["first"].items() if k[2] >= 0)
        nocc = sum(f[1] for k, f in meas["first"].items() if k[2] >= 0)
        print(f"   a*: {nd} decisions, occupied {nocc / nd:.4f}, refused when free {compare(meas, final, 'first')[1]:.4f}; "
              f"predicted q (occupied) weighted by the decisions "
              f"{sum(f[0] * fp.q[k[0] + 1, k[1]] for k, f in meas['first'].items() if k[2] >= 0) / nd:.4f}")
        print("   | model | a* asked | a* refused meas | a* pred | a* MAE (noise) | others asked | others refused meas "
              "| others pred | others MAE (noise) |")
        for label, pr in preds.items():
            n1, m1, p1, e1, z1 = compare(meas, pr, "first")
            n2, m2, p2, e2, z2 = compare(meas, pr, "other")
            print(f"   | {label} | {n1:.0f} | {m1:.4f} | {p1:.4f} | {e1:.4f} ({z1:.4f}) | {n2:.0f} | {m2:.4f} | {p2:.4f} "
                  f"| {e2:.4f} ({z2:.4f}) |")
        # cycle kinds of the refusals, simulated
        for which in ("first", "other"):
            tot = defaultdict(int)
            for key, d in meas["kinds"].items():
                if key[0] == which:
                    for L, c in d.items():
                        tot[L] += c
            s = sum(tot.values())
            print(f"   simulated refusals of {which}: {s}; by robots on the shortest cycle: " +
                  ", ".join(f"{L if L else 'none'}: {c / max(s, 1):.3f}"
                            for L, c in sorted(tot.items())))
        # the largest weighted errors
        for which in ("first", "other"):
            tab = (preds["sim flows, 3-cycles"][0] if which == "first" else preds["sim flows, 3-cycles"][1])
            rows = []
            for (b, c, t), cnt in (meas["first"] if which == "first" else meas["alt"]).items():
                asked, refused = (cnt[2], cnt[3]) if which == "first" else (cnt[0], cnt[1])
                if asked == 0 or t < 0:
                    continue
                r = tab.get(t, {}).get((b, c), 0.0)
                rf = (final[0] if which == "first" else final[1]).get(t, {}).get((b, c), 0.0)
                kd = meas["kinds"].get((which, b, c, t), {})
                rows.append((asked * r - refused, b, c, t, asked, refused, r, rf, kd))
            rows.sort(key=lambda x: -abs(x[0]))
            print(f"   largest errors, {which} (sim flows, 3-cycles): excess | b | c | t | asked | refused | meas | pred(sim flows) | pred(fp) | kinds")
            for ex, b, c, t, asked, refused, r, rf, kd in rows[:args.top]:
                print(f"   {ex:+8.1f} | {name(b)} | {name(c)} | {net.node_ids[t]} | {asked} | {refused} | "
                      f"{refused / asked:.3f} | {r:.3f} | {rf:.3f} | {dict(sorted(kd.items()))}")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
