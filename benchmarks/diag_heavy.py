"""Which predicted input of the congestion fixed point sends too many detours (issue 11, heavy traffic).

Run with ``PYTHONPATH=src .venv/bin/python benchmarks/diag_heavy.py --layout hall3x3-l2 --rates 1,1.2
[--trips 20000] [--cache DIR]``.

Per rate: one simulation (bench_congestion.py's layout and open mode) and the fixed point
(:func:`predict_congestion`), then congestion ξ of every pair with *hybrid* inputs — the fixed
point's final arrays with one component replaced by the simulation's measurement, per target
as the fixed point is:

* ``all predicted``  — q(a*) = 1 − (1 − q)(1 − r_t), q′ = 1 − (1 − q)(1 − r′_t), who-frees-first
  rates of the fixed point, for the refusals (``_admitted_rates``) — it must reproduce the
  fixed point's own error: that checks the harness;
* ``q(a*) measured`` — the first section's "not free" from ``measured_q(by_target=True)``;
* ``q' measured``    — the other candidates' "not free" (conditional on a* not free);
* ``w measured``     — the outcomes of all-occupied waits (``wait_weights``);
* ``all measured``   — the three (reproduces bench_congestion's ``meas/t`` up to the release rates
  used where no wait outcome was measured).

For each: node-visit MAE against the simulation and sections per trip. Then, flow-weighted over the
decisions (weights: the simulation's own decision and look counts per target), predicted against
measured q(a*), q′ and P(all occupied | a* not free).

``--cache DIR`` keeps each simulation's result (pickle), so the analysis can be repeated on the same trips.
``--waits`` observes the all-not-free waits in a second run of the same simulation (the control's counters
wrapped, the trips checked to be the same): how often they end on a* and how long they take, against the
fixed point for the same candidate sets.
"""

from __future__ import annotations

import argparse
import os
import pickle
import sys
import time
from contextlib import contextmanager

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_congestion import EPS, FP_BUDGET, layout, open_mode, sim_busiest  # noqa: E402

from robotraffic.loads.congestion import (  # noqa: E402
    congestion_loads,
    measured_q,
    node_visit_mae,
    predict_congestion,
)
from robotraffic.loads.congestion.decisions import _Decisions  # noqa: E402
from robotraffic.loads.congestion.fixed_point import decision_inputs  # noqa: E402
from robotraffic.loads.congestion.refusals import _refusal_busy  # noqa: E402
from robotraffic.network import RoadNetwork  # noqa: E402
from robotraffic.sim import simulate  # noqa: E402
from robotraffic.sim.routing import SswCache  # noqa: E402


def simulated(sc, net, cache_dir: str | None, key: str):
    """The simulation's result, from ``cache_dir`` when it holds it."""
    path = os.path.join(cache_dir, f"{key}.pkl") if cache_dir else None
    if path and os.path.exists(path):
        with open(path, "rb") as f:
            return pickle.load(f)
    res = simulate(sc, net)
    if path:
        os.makedirs(cache_dir, exist_ok=True)
        with open(path, "wb") as f:
            pickle.dump(res, f)
    return res


def fixed_point_inputs(fp, t: int) -> tuple:
    """(q of a*, q′, release rates, as a*) the fixed point's final iterate gave the trips to t
    (:func:`decision_inputs`, from its terms)."""
    tm = fp.terms
    ref = tm.get("refusal_first")
    return decision_inputs(t, fp.q, tm["wait_rate"], tm.get("meet", {}), ref, tm.get("refusal"), tm.get("refusal_held"),
                           tm.get("star", {}), tm.get("refusal_hold"))


def hybrid_loads(net, cache, fp, entries, mq, use: set[str], first: str) -> list:
    """Congestion loads of every pair of ``entries`` with the fixed point's final inputs, the
    components named in ``use`` ({"first", "alt", "wait"}) replaced by the measured ones (per target)."""
    m = net.n_arcs
    out, decs = [], []
    for k_pair, (o_, d_, share) in enumerate(entries):
        t = net.index[d_]
        q_first, q_alt, rate, rate_first = fixed_point_inputs(fp, t)
        qt, qat = mq.for_target(t)
        dec = _Decisions(net, cache, t, qt if "first" in use else q_first, qat if "alt" in use else q_alt,
                         rate, mq.wait_weights if "wait" in use else None, first)
        dec.rate_first = rate_first
        dec.wait_rate, dec.wait_rate_first = rate, rate_first
        decs.append(dec)
        out.append(congestion_loads(net, o_, d_, decisions=dec, method="auto", eps=EPS,
                                    max_states=FP_BUDGET["max_states"], samples=FP_BUDGET["samples"], seed=k_pair,
                                    share=share))
    assert all(od.arc_traversals.shape == (m,) for od in out)
    return out, decs


def sim_counts(res, m: int):
    """Per target t: decisions [n, not free] per (b, a*), looks [n, not free, tried, refused] per (b, c),
    and all-occupied waits per (b, a*) (wait_choices are not per target: pooled)."""
    dec_t: dict = {}
    alt_t: dict = {}
    for r in res:
        for key, c in r.target_decisions.items():
            acc = dec_t.setdefault(key, [0, 0])
            acc[0] += c[0]
            acc[1] += c[1]
        for key, c in r.target_alt_checks.items():
            acc = alt_t.setdefault(key, [0, 0, 0, 0])
            for i, v in enumerate(c):
                acc[i] += v
    allb: dict = {}
    for r in res:
        for (b, a, _c), cnt in r.wait_choices.items():
            allb[(b, a)] = allb.get((b, a), 0) + cnt
    return dec_t, alt_t, allb


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--layout", default="hall3x3-l2")
    ap.add_argument("--rates", default="1,1.2")
    ap.add_argument("--trips", type=int, default=20_000)
    ap.add_argument("--cache", default="", help="directory keeping the simulations' results")
    ap.add_argument("--waits", action="store_true", help="also observe the all-not-free waits (a second run)")
    args = ap.parse_args()
    sc0 = layout(args.layout)
    net = RoadNetwork(sc0)
    m = net.n_arcs
    first = "plan" if sc0.simulation.traffic_control == "avoid-deadlocks" else "shortest"
    for rate in [float(x) for x in args.rates.split(",")]:
        sc = open_mode(sc0, rate, duration=300.0 + args.trips / rate)
        cache = SswCache(net)
        t0 = time.perf_counter()
        res = simulated(sc, net, args.cache or None, f"{args.layout}_{rate:g}_{args.trips}_{sc.seed}")
        t_sim = time.perf_counter() - t0
        mq = measured_q(net, res, by_target=True)
        t0 = time.perf_counter()
        fp = predict_congestion(sc, net, cache=cache, tol=1e-4, eps=EPS, **FP_BUDGET)
        t_fp = time.perf_counter() - t0
        entries = [(a, b, s) for a, b, s in sc.od_pairs()]
        comp = res[0].completed()
        print(f"# {args.layout} {rate:g}/s: {len(comp)} trips, busiest sim {sim_busiest(res, net):.2f} / "
              f"fp {fp.max_utilisation:.2f}, fixed point {fp.status} in {fp.iterations} iterates "
              f"(sim {t_sim:.0f} s, fp {t_fp:.0f} s)", flush=True)
        sec_sim = float(np.mean([len(r.path) - 1 for r in comp]))
        m_fp = node_visit_mae(net, fp.node_xi(), res)[0]
        sec_fp = float(sum(od.share * od.arc_traversals.sum() for od in fp.per_od))
        print(f"  {'inputs':24s} {'MAE':>7s} {'sections':>9s}   (simulated sections per trip {sec_sim:.3f})")
        print(f"  {'fixed point itself':24s} {m_fp:7.4f} {sec_fp:9.3f}")
        runs = {}
        for label, use in (("all predicted", set()), ("q(a*) measured", {"first"}), ("q' measured", {"alt"}),
                           ("w measured", {"wait"}), ("q(a*), q' measured", {"first", "alt"}),
                           ("all measured", {"first", "alt", "wait"})):
            per, decs = hybrid_loads(net, cache, fp, entries, mq, use, first)
            runs[label] = per, decs
            mae = node_visit_mae(net, {(od.origin, od.destination): od.node_xi for od in per}, res)[0]
            sec = float(sum(od.share * od.arc_traversals.sum() for od in per))
            print(f"  {label:24s} {mae:7.4f} {sec:9.3f}", flush=True)
        # predicted against measured inputs, weighted by the simulation's counts per target
        dec_t, alt_t, allb = sim_counts(res, m)
        q = fp.q

        def pred(t):
            q_first, q_alt, _r, _rf = fixed_point_inputs(fp, t)
            return q_first, q_alt, q

        w = sp = sm = so = 0.0
        for (b, a, t), (n_, k_) in dec_t.items():
            if t < 0:
                continue
            qf, _, qo = pred(t)
            w += n_
            sp += n_ * qf[b + 1, a]
            so += n_ * qo[b + 1, a]
            sm += k_
        print(f"  q(a*) over the simulated decisions ({w:.0f}): predicted {sp / w:.4f} (occupied {so / w:.4f}, "
              f"refusal part {(sp - so) / w:.4f}), measured {sm / w:.4f}")
        w = sp = sm = so = 0.0
        for (b, c, t), (n_, k_, tried, refused) in alt_t.items():
            if t < 0:
                continue
            _, qa, qo = pred(t)
            occ = (k_ - refused) / n_ if n_ else 0.0
            p_ref = refused / tried if tried else 0.0
            w += n_
            sp += n_ * qa[b + 1, c]
            so += n_ * qo[b + 1, c]
            sm += n_ * (occ + (1 - occ) * p_ref)
        print(f"  q' over the simulated looks ({w:.0f}): predicted {sp / w:.4f} (occupied {so / w:.4f}), "
              f"measured {sm / w:.4f}")
        # P(all occupied | a* not free): simulated waits over not-free decisions; the models' own ratio
        n_blk = sum(k_ for (b, a, t), (n_, k_) in dec_t.items() if t >= 0)
        n_all = sum(allb.values())
        print(f"  P(all occupied | a* not free): simulated {n_all / max(n_blk, 1):.4f} ({n_all} of {n_blk})", end="")
        for label in ("all predicted", "all measured"):
            per, decs = runs[label]
            blk = sum(od.share * sum(v * dec.q[b + 1, a] for (b, a), v in od.decisions.items())
                      for od, dec in zip(per, decs))
            num = sum(od.share * od.all_busy for od in per)
            print(f"; {label} {num / max(blk, 1e-12):.4f}", end="")
        print()
        if args.waits:
            all_occupied_waits(sc, net, res, fp)


@contextmanager
def all_not_free_waits(sc, begin, end):
    """Wrap the traffic control's decision counters (they call the originals and only read the state: the
    run is the plain run's) so that ``begin(sim, robot, u, pref, alts)`` is called when a robot starts an
    all-not-free wait (its first evaluation of a state, after an arc or at its origin) and ``end(record, arc,
    seconds)`` when the wait ends on ``arc`` — ``record`` what ``begin`` returned, ``seconds`` up to the grant
    (the section is taken with the crossing, but entered, ``_note_taken``, one crossing time later; before
    2026-12-24 the printed waits included that second)."""
    from robotraffic.sim import control as ctl

    started: dict = {}
    note0, taken0 = ctl.TrafficControl._note_decision, ctl.TrafficControl._note_taken

    def note(self, robot, u, used, pref, blocked, alts):
        key = (robot.trip.trip if robot.trip is not None else -1, u, used)
        new = robot.decided != key
        note0(self, robot, u, used, pref, blocked, alts)
        if new and robot.all_busy is not None and robot.trip is not None:
            sim = self.sim
            passing = sc.simulation.crossing_time if sim.is_crossing[u] else 0.0
            started[robot] = (sim.env.now + passing, begin(sim, robot, u, pref, alts))

    def taken(self, robot, arc):
        d = started.pop(robot, None)
        if d is not None and robot.all_busy is not None:
            end(d[1], arc, self.sim.env.now - d[0])
        taken0(self, robot, arc)

    ctl.TrafficControl._note_decision, ctl.TrafficControl._note_taken = note, taken
    try:
        yield
    finally:
        ctl.TrafficControl._note_decision, ctl.TrafficControl._note_taken = note0, taken0


def all_occupied_waits(sc, net, res, fp) -> None:
    """The all-not-free waits of a second run of the same simulation, observed through wrappers of the
    control's counters (:func:`all_not_free_waits`; the run is the same, checked by its trips): per wait the
    first section a*, the other candidates and whether each was occupied or refused (free, not admitted) when
    it began, the arc it ended on and how long it took — against the fixed point's prediction for the same
    candidate sets (the release rates alone, and its `_admitted_rates`)."""
    log: list = []

    def begin(sim, robot, u, pref, alts):
        state = [(a, not sim.arc_slot[a].is_free(sim.arc_dir[a])) for a, *_ in alts]  # (arc, occupied)
        return (sim.env.now, pref, robot.came_by, robot.trip.destination, state)

    with all_not_free_waits(sc, begin, lambda d, arc, w: log.append((d, arc, w))):
        res2 = simulate(sc, net)
    same = [(r.depart, r.arrive, tuple(r.path)) for r in res[0].completed()] == \
        [(r.depart, r.arrive, tuple(r.path)) for r in res2[0].completed()]
    multi = [x for x in log if x[0][4]]
    single = [x for x in log if not x[0][4]]
    wr = fp.terms["wait_rate"]
    ref, ref_alt = fp.terms.get("refusal_first"), fp.terms.get("refusal")
    on = sum(1 for d, arc, _ in multi if arc == d[1])
    p_plain = p_thin = w_plain = w_thin = 0.0
    for (_, a, b, t, state), _arc, _w in multi:
        arcs = [a] + [c for c, _ in state]
        mu = np.array([wr[b + 1, c] for c in arcs])
        if ref is not None and t in ref:
            _qf, _qa, ra, rf = fixed_point_inputs(fp, t)
            th = np.array([rf[b + 1, a]] + [ra[b + 1, c] for c in arcs[1:]])
        else:
            th = mu
        p_plain += mu[0] / mu.sum()
        p_thin += th[0] / th.sum()
        w_plain += 1 / mu.sum()
        w_thin += 1 / th.sum()
    n = max(len(multi), 1)
    print(f"  all-not-free waits (a second run, {'the same trips' if same else 'NOT the same trips'}): {len(log)}, "
          f"{len(multi)} with other candidates")
    print(f"    ending on a*: simulated {on / n:.3f}; release rates alone {p_plain / n:.3f}, the fixed point's "
          f"(`_admitted_rates`) {p_thin / n:.3f}")
    print(f"    mean wait: simulated {np.mean([w for *_, w in multi]):.2f} s; release rates alone {w_plain / n:.2f} s, "
          f"the fixed point's {w_thin / n:.2f} s (one candidate: simulated {np.mean([w for *_, w in single]):.2f} s)")
    # per state: the fixed point's two clocks (`_admitted_rates`) given the state each candidate was in —
    # occupied: 1 / (1/μ + r B), refused: 1 / B — the race on the states the simulation saw (a* as occupied)
    pred = {True: [0, 0.0], False: [0, 0.0]}
    if ref is not None:
        hbar = fp.terms["refusal_hold"]
        for (_, a, b, t, state), _arc, _w in multi:
            if t not in ref:
                continue
            clocks = []
            for c, occ_ in [(a, True)] + state:
                r = (ref[t] if c == a else ref_alt[t])[b + 1, c]
                busy = float(_refusal_busy(np.array([r]), np.array([hbar[t][b + 1, c]]))[0])
                clocks.append(1.0 / (1.0 / wr[b + 1, c] + r * busy) if occ_ else 1.0 / busy)
            tot = sum(clocks)
            for (c, occ_), rate in zip(state, clocks[1:]):
                pred[occ_][0] += 1
                pred[occ_][1] += rate / tot
    for occupied in (True, False):
        k = sum(1 for d, arc, _ in multi for c, o in d[4] if o == occupied and arc == c)
        m_ = sum(1 for d, _, _ in multi for c, o in d[4] if o == occupied)
        kind = "occupied" if occupied else "refused "
        extra = f", the fixed point's clocks for that state {pred[occupied][1] / pred[occupied][0]:.3f}" \
            if pred[occupied][0] else ""
        print(f"    other candidates {kind} at the start: {m_}, taken {k / max(m_, 1):.3f}{extra}")


if __name__ == "__main__":
    main()
