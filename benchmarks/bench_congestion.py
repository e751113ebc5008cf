"""Congestion loads benchmark: four load models against the fleet simulation (issue 11).

Run with ``.venv/bin/python benchmarks/bench_congestion.py [--trips N] [--layouts a,b] [--quick] [--figure PATH]``
(``--figure``: the table drawn as the sweep's ``congestion_error.png``, one line style per layout;
``--cache DIR``: each simulation kept and reused, so that a change of the model is judged on the same trips;
``--fp-only``: the fixed point alone, without the measured-q loads;
``--holdout``: the measured q of each run also judged on a second, independent run — the next seed —
since a q measured on the very trips it is compared with absorbs part of their sampling noise;
``--seeds 0,1,...``: each rate simulated once per seed, the row the mean — its node errors over all the
seeds' trips pooled, so six seeds of 20,000 trips are judged as issue 11's "about 100,000 simulated trips").

For every layout, open mode (Poisson trips split by the demand shares), the routing and
traffic control of the scenario (shortest-unless-occupied, avoid-deadlocks by default), at
five arrival rates: the rate r1 at which the fixed point predicts a busiest utilisation of
0.8 is found first (bisection on the prediction), the rates are r1 × (0.2, 0.4, 0.6, 0.8, 1) — where
the fixed point saturates below a predicted 0.8, r1 is the highest rate at which it still
converges, and the header line says so.
At each rate one replication simulates ``--trips`` trips after a 300 s warm-up, and the
table prints the node-visit mean absolute error against the simulated visit fractions
(pairs with ≥ 30 trips, nodes other than origin and destination) of

* ``paper``    — the paper's ξ under the scenario's ``loads.rule``;
* ``shortest`` — shortest-way loads (q = 0);
* ``measured`` — congestion ξ with q measured by the same simulation, pooled over targets;
* ``meas/t``   — the same with q and q' measured per target (``measured_q(by_target=True)``: a refusal
  of avoid-deadlocks depends on the robot's whole plan, so on its target);
* ``fixed``    — the fixed point, no simulation;

beside ``noise``, the MAE that binomial sampling alone gives a correct model
(mean of sqrt(ξ(1−ξ)/n)·sqrt(2/π), with ξ of the measured-q model — of the fixed point with ``--fp-only``,
so the two modes differ in its last digit), the simulated and predicted busiest utilisation and the
simulated and predicted mean trip time; a second line per rate gives the simulation's share of
decisions whose first section was not free, the share of the other candidates' admissions that
avoid-deadlocks refused, sections and wait per trip (simulated / predicted). Targets: meas/t ≤ 0.012; fixed ≤ 0.02 and
≤ paper / 3; trip time within 5 %.

Layouts (``--layouts``): ``hall{rows}x{cols}`` is ``hall_document(rows, cols)`` (8 spur docks,
one-lane aisles, crossings of capacity 1) with options ``-l2`` (aisles of two lanes), ``-c2``
(crossing capacity 2), ``-cu`` (crossings without a capacity limit), ``-d6`` (6 docks):
``hall3x3-l2`` is ``hall_document(3, 3, lanes=2)``; ``warehouse`` is scenarios/warehouse.yaml
(10 × 10 grid) in open mode; anything else, a scenario file. Used while developing the fixed
point: the paper's four-dock workspace, ``hall3x3`` and ``hall3x3-l2``; not used:
``hall4x4``, ``hall4x4-l2`` and ``warehouse`` (docs/loads.md says which rates).
``--fp-max-states`` / ``--fp-samples`` bound the fixed point's enumeration per pair (Monte
Carlo beyond; the warehouse past 0.2 trips/s needs it on a shared machine). The fixed point runs with
``tol`` 1e-4 and ``eps`` 1e-7, coarser than the reports' defaults (1e-5, 1e-9) and faster: near the capacity
its trip times can differ from ``robotraffic loads``' by 1–2 % (a stranger's two-lane ring at a busiest 0.82:
72.8 s here, 71.5 s in the report).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np

from robotraffic.generators import hall_document
from robotraffic.loads import analytic_loads
from robotraffic.loads.congestion import (
    congestion_loads,
    measured_q,
    node_visit_mae,
    predict_congestion,
    shortest_way_loads,
)
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario, parse_scenario
from robotraffic.sim import simulate
from robotraffic.sim.routing import SswCache

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FRACTIONS = (0.2, 0.4, 0.6, 0.8, 1.0)
TARGET_U = 0.8
PAPER_SAMPLES = 20_000  # the paper's ξ by Monte Carlo (auto, large pairs): σ ≤ 0.0035 per node
EPS = 1e-7  # merged states below this probability are pruned (their mass bounds the ξ error)
FP_BUDGET = {"max_states": 200_000, "samples": 20_000}  # the fixed point's per-pair budget (--fp-max-states, --fp-samples)


def layout(name: str):
    if name == "warehouse":
        return load_scenario(os.path.join(ROOT, "scenarios", "warehouse.yaml"))
    if name.startswith("hall"):  # hall{rows}x{cols}[-c{crossing capacity, u: none}][-l{aisle lanes}][-d{spur docks}]
        base, *opts = name[4:].split("-")
        r, c = (int(x) for x in base.split("x"))
        kw: dict = {}
        for o in opts:
            key = {"c": "crossing_capacity", "l": "lanes", "d": "spur_docks"}[o[0]]
            kw[key] = None if o[1:] == "u" else int(o[1:])  # -cu: crossings without a capacity limit
        return parse_scenario(hall_document(r, c, **kw))
    return load_scenario(name)


def bench_scenario(name: str):
    """The layout's scenario as the table uses it (the paper's ξ by Monte Carlo with at most PAPER_SAMPLES trips
    where enumeration is out of reach); with :func:`open_mode` the scenario whose digest keys the kept
    simulations (``--cache``)."""
    sc = layout(name)
    if sc.loads.samples > PAPER_SAMPLES:
        sc = sc.model_copy(update={"loads": sc.loads.model_copy(update={"samples": PAPER_SAMPLES})})
    return sc


def open_mode(sc, rate: float, duration: float | None = None):
    upd = {"mode": "open", "arrival_rate": rate, "warmup": 300.0}
    if duration is not None:
        upd["duration"] = duration
    return sc.model_copy(update={"simulation": sc.simulation.model_copy(update=upd)})


def rate_for_utilisation(sc, net, cache, target: float = TARGET_U) -> tuple[float, float, str]:
    """Arrival rate at which the fixed point's busiest utilisation is ``target``, by bisection on
    the rate; where the fixed point saturates before, the highest rate at which it converges.

    Returns (rate, predicted busiest utilisation there, how it was found)."""
    lo, u_lo = 0.0, 0.0
    hi = None
    r = 0.05
    for _ in range(30):  # bracket
        fp = predict_congestion(open_mode(sc, r), net, cache=cache, tol=1e-4, eps=EPS, **FP_BUDGET)
        if fp.status == "converged" and fp.max_utilisation < target:
            lo, u_lo = r, fp.max_utilisation
            r *= min(2.0, max(1.2, target / max(fp.max_utilisation, 1e-9)))
        else:
            hi = r
            break
    for _ in range(5):  # bisect
        r = 0.5 * (lo + hi)
        fp = predict_congestion(open_mode(sc, r), net, cache=cache, tol=1e-4, eps=EPS, **FP_BUDGET)
        if fp.status == "converged" and fp.max_utilisation < target:
            lo, u_lo = r, fp.max_utilisation
        else:
            hi = r
    how = "predicted busiest utilisation" if u_lo > target - 0.03 else "highest rate at which the fixed point converges"
    return lo, u_lo, how


def sim_busiest(res, net) -> float:
    """Largest simulated busy fraction per lane or place of a capacity-limited node, a section
    or a section direction (nodes without a capacity limit report the mean number of robots
    present there, not a utilisation: left out)."""
    limited = {nid for nid, c in zip(net.node_ids, net.capacity) if c is not None}
    return max(r[2] for r in res[0].occupancy if (r[0] in ("section", "section_direction")
               or (r[0] == "node" and r[1] in limited)) and math.isfinite(r[2]))


SIM_CACHE = ""
"""``--cache DIR``: each rate's simulation is kept there (pickle, keyed by layout, rate, trips and seed) and
read back on the next run, so that model variants are judged on the same trips."""
FP_ONLY = False
"""``--fp-only``: the fixed point only (no measured-q loads; their columns are nan)."""


def _simulated(sc, net, name: str, trips: int):
    """The simulation of ``sc`` (its replications), or with ``--cache`` the one kept for it. The file is named by
    layout (a scenario file's name and a digest of its path), rate, trips and seed; beside it a ``.sha`` file holds a digest of the whole scenario, so a layout file
    edited since (or another file of the same name) is simulated again instead of read back. Says on stderr which
    it did (files kept before the digests were written are read back unchecked, and it says that)."""
    if not SIM_CACHE:
        return simulate(sc, net)
    import hashlib
    import pickle

    digest = hashlib.sha256(sc.model_dump_json().encode()).hexdigest()
    key = os.path.basename(name)
    if os.path.isfile(name):  # a scenario file: its folder in the name too, so two files of one name keep their own
        key += "-" + hashlib.sha256(os.path.abspath(name).encode()).hexdigest()[:8]
    path = os.path.join(SIM_CACHE, f"{key}-{sc.simulation.arrival_rate:g}-{trips}-{sc.seed}.pkl")
    if os.path.exists(path):
        kept = open(path + ".sha").read().strip() if os.path.exists(path + ".sha") else None
        if kept in (None, digest):
            print(f"# {os.path.basename(name)} {sc.simulation.arrival_rate:g}: simulation read from {path}"
                  + (" (kept before scenario digests: not checked against the scenario)" if kept is None else ""),
                  file=sys.stderr, flush=True)
            with open(path, "rb") as f:
                return pickle.load(f)
        print(f"# {os.path.basename(name)} {sc.simulation.arrival_rate:g}: the scenario changed since {path} was kept: "
              "simulating again", file=sys.stderr, flush=True)
    res = simulate(sc, net)
    os.makedirs(SIM_CACHE, exist_ok=True)
    with open(path, "wb") as f:
        pickle.dump(res, f)
    with open(path + ".sha", "w") as f:
        f.write(digest + "\n")
    return res


def run(name: str, trips: int, quick: bool, rates: list[float] | None = None, holdout: bool = False,
        seeds: list[int] | None = None) -> list[dict]:
    """The table's rows of one layout; with several ``seeds`` each rate is simulated once per seed (the fixed point
    once) and its row is the mean over them — the node errors of paper, shortest and fixed (and the noise) over
    the seeds' trips pooled, the rest the means — judged on those (the per-seed numbers printed as comments)."""
    sc0 = bench_scenario(name)
    net = RoadNetwork(sc0)
    cache = SswCache(net)
    first = "plan" if sc0.simulation.traffic_control == "avoid-deadlocks" else "shortest"
    t0 = time.perf_counter()
    paper = analytic_loads(sc0, net)
    t_paper = time.perf_counter() - t0
    pp = {(o.origin, o.destination): o.node_xi for o in paper.per_od}
    sw = {(a, b): shortest_way_loads(net, a, b, first=first, cache=cache).node_xi for a, b, _ in sc0.od_pairs()}
    t0 = time.perf_counter()
    if rates:
        todo = rates
        print(f"# {name}: {net.n_nodes} nodes, {net.n_sections} sections, {len(sc0.od_pairs())} pairs; paper's ξ "
              f"({paper.rule}) {t_paper:.1f} s; rates given", flush=True)
    else:
        r1, u1, how = rate_for_utilisation(sc0, net, cache)
        print(f"# {name}: {net.n_nodes} nodes, {net.n_sections} sections, {len(sc0.od_pairs())} pairs; paper's ξ "
              f"({paper.rule}) {t_paper:.1f} s; top rate {r1:.4f}/s ({how}: {u1:.2f}; found in "
              f"{time.perf_counter() - t0:.0f} s)", flush=True)
        todo = [r1 * f for f in (FRACTIONS[1::2] if quick else FRACTIONS)]
    rows = []
    for rate in todo:
        sc = open_mode(sc0, rate, duration=300.0 + trips / rate)
        t0 = time.perf_counter()
        fp = predict_congestion(sc, net, cache=cache, tol=1e-4, eps=EPS, **FP_BUDGET)
        t_fp = time.perf_counter() - t0
        per_seed = [_row(name, sc.model_copy(update={"seed": s}) if s is not None else sc, net, cache, first, fp, t_fp,
                         trips, pp, sw, holdout) for s in (seeds or [None])]
        if len(per_seed) == 1:
            per_seed[0].pop("_res")
            rows.append(per_seed[0])
            _print_row(per_seed[0], fp)
            continue
        for r in per_seed:
            print(f"#   {name} {rate:g} seed {r['seed']}: fixed {r['fixed']:.4f} (noise {r['noise']:.4f}), meas/t "
                  f"{r['measured_t']:.4f}, T sim {r['t_sim']:.1f} s / fp {r['t_fp']:.1f} ({r['t_fp'] / r['t_sim'] - 1:+.1%})",
                  flush=True)
        row = {k: (float(np.mean([r[k] for r in per_seed])) if isinstance(v, float) else v)
               for k, v in per_seed[0].items()}
        row["trips"] = sum(r["trips"] for r in per_seed)
        row["halted"] = ", ".join(sorted({h for r in per_seed for h in r["halted"].split(", ") if h}))
        t_sd = float(np.std([r["t_sim"] for r in per_seed], ddof=1))
        row["seed"] = ",".join(str(r["seed"]) for r in per_seed)
        # the node errors against the visits of all the seeds' trips pooled (issue 11's "about 100,000 simulated
        # trips"): the mean of per-seed errors carries each run's sampling noise, which does not average out of an
        # absolute error and so inflates both the fixed point's error and the paper's
        pooled = [x for r in per_seed for x in r.pop("_res")]
        seeds_fixed, seeds_paper = row["fixed"], row["paper"]
        row["fixed"], _, row["noise"] = node_visit_mae(net, fp.node_xi(), pooled)
        row["paper"] = node_visit_mae(net, pp, pooled)[0]
        row["shortest"] = node_visit_mae(net, sw, pooled)[0]
        models = [pp, sw, fp.node_xi()]  # the report's rows (as _row, --fp-only: no measured-q model)
        row["fixed_r"], row["rows_r"], _ = node_visit_mae(net, fp.node_xi(), pooled, zero_models=models)
        row["paper_r"] = node_visit_mae(net, pp, pooled, zero_models=models)[0]
        row["verdict"] = _verdict(row)
        rows.append(row)
        _print_row(row, fp, f"mean of {len(per_seed)} seeds ({row['seed']}), the node errors (paper, short, fixed, "
                             f"noise, the report's rows) over their {row['trips']} trips pooled (the mean of the seeds' own errors: fixed "
                             f"{seeds_fixed:.4f}, paper {seeds_paper:.4f}); T sim sd between seeds {t_sd:.1f} s, "
                             f"its standard error {t_sd / math.sqrt(len(per_seed)):.1f} s")
    return rows


def _verdict(row: dict) -> str:
    """The targets of issue 11 a row misses (measured q per target ≤ 0.012, the fixed point ≤ 0.02 and ≤ paper / 3,
    the trip time within 5 %), "ok" when none. A fixed point that did not converge misses ("fixed": the report
    gives no trip time for it, and its loads are an iterate, not a prediction)."""
    ok_m = FP_ONLY or row["measured_t"] <= 0.012  # measured q per target (the pooled one is printed beside it)
    ok_f = (row["fixed"] <= 0.02 and row["fixed"] <= row["paper"] / 3
            and str(row.get("status", "converged")).startswith("converged"))
    ok_t = abs(row["t_fp"] / row["t_sim"] - 1) <= 0.05
    out = " ".join(k for k, ok in (("measured", ok_m), ("fixed", ok_f), ("time", ok_t)) if not ok) or "ok"
    return out + (f" (the simulation halted: {row['halted']})" if row["halted"] else "")


def _print_row(row: dict, fp, note: str = "") -> None:
    print(f"{os.path.basename(row['layout']):10s} {row['rate']:7.4f} {row['trips']:7d} {row['u_sim']:5.2f} {row['u_fp']:5.2f} "
          f"{row['paper']:6.3f} {row['shortest']:6.3f} {row['measured']:7.4f} {row['measured_t']:7.4f} {row['fixed']:7.4f} "
          f"{row['noise']:6.4f} {row['t_sim']:7.1f} {row['t_fp']:7.1f} {row['t_fp'] / row['t_sim'] - 1:+6.1%} "
          f"{fp.status:10s} {fp.iterations:3d} {row['sec_sim']:6.0f} {row['sec_fp']:6.0f}  {row['verdict']}", flush=True)
    print(f"#   {os.path.basename(row['layout'])} {row['rate']:g}: not free at a* {row['q_sim']:.4f}; other candidates refused "
          f"{row['refused']:.3f} of {row['tried']} asked; sections per trip {row['trav_sim']:.3f} sim / "
          f"{row['trav_fp']:.3f} fp; wait per trip {row['w_sim']:.2f} / {row['w_fp']:.2f} s; over the report's rows "
          f"(structural zeros left out, {row.get('rows_r', 0)} of {row['rows']}) fixed {row.get('fixed_r', math.nan):.4f}, "
          f"paper {row.get('paper_r', math.nan):.4f} (the verdict judges the table's column); fixed point "
          f"{fp.status_text}; {_fluctuation_words(fp, row)}" + (f"; {note}" if note else ""), flush=True)


def _fluctuation_words(fp, row: dict) -> str:
    """What the fleet's coherent fluctuation did to the fixed point's trip time (``Tfp``): the mean field's
    beside it, or why it was not applied (loads/congestion/fluctuation.py)."""
    info = getattr(fp, "fluctuation", None) or {}
    if not info.get("applied") or fp.fluctuation_mean_field is None:
        return f"trip times of the mean field ({info.get('note', 'fluctuation not looked at')})"
    rates = np.asarray(fp.rates, dtype=float)
    mean_field = float(np.dot(rates, fp.fluctuation_mean_field[0]) / rates.sum())
    lo, hi = info.get("sensitivity") or (None, None)
    at = "/".join(f"{np.dot(rates, t) / rates.sum():.1f}" if t is not None else "none" for t in (lo, hi))
    return (f"Tfp averaged over the fleet's coherent fluctuation (sigma {math.sqrt(info['variance']):.1f} robots, "
            f"kappa {info['kappa']:.2f}, {info['beyond']:.0%} past the expansion's capacity {info['capacity']:.3g}/s; "
            f"at 2 % less / more traffic {at} s" + (" — none: past the capacity" if lo is None or hi is None else "") + "); "
            f"the mean field's {mean_field:.1f} s ({mean_field / row['t_sim'] - 1:+.1%})")


def _row(name: str, sc, net, cache, first: str, fp, t_fp: float, trips: int, pp: dict, sw: dict, holdout: bool) -> dict:
    """One rate and seed: the simulation (cached with ``--cache``), measured q, and every model's errors."""
    rate = sc.simulation.arrival_rate
    t0 = time.perf_counter()
    res = _simulated(sc, net, name, trips)
    t_sim = time.perf_counter() - t0
    mq = measured_q(net, res, by_target=True)
    cg, cgt = {}, {}
    for a, b, _ in ([] if FP_ONLY else sc.od_pairs()):
        kw = dict(wait_weights=mq.wait_weights, first=first, cache=cache, eps=1e-9,
                  max_states=FP_BUDGET["max_states"], samples=max(int(2.5 * FP_BUDGET["samples"]), 20_000), seed=1)
        cg[(a, b)] = congestion_loads(net, a, b, mq.q, q_alt=mq.q_alt, **kw).node_xi
        qt, qat = mq.for_target(net.index[b])  # q and q' measured over the trips to b alone
        cgt[(a, b)] = congestion_loads(net, a, b, qt, q_alt=qat, **kw).node_xi
    shares = {(a, b): s for a, b, s in sc.od_pairs()}
    comp = res[0].completed()
    tt_sim = float(np.mean([r.arrive - r.depart for r in comp]))
    tt_fp = float(sum(shares[(od.origin, od.destination)] * t for od, t in zip(fp.per_od, fp.trip_time)))
    n_dec = sum(c[0] for r in res for c in r.decisions.values())
    n_blk = sum(c[1] for r in res for c in r.decisions.values())
    n_try = sum(c[2] for r in res for c in r.alt_checks.values() if len(c) > 2)
    n_ref = sum(c[3] for r in res for c in r.alt_checks.values() if len(c) > 2)
    m_paper, n_rows, _ = node_visit_mae(net, pp, res)
    m_meas, _, noise = (node_visit_mae(net, cg, res) if cg  # the noise level of a model as good as measured-q
                        else (math.nan, 0, node_visit_mae(net, fp.node_xi(), res)[2]))  # --fp-only
    row = {
        "layout": name, "rate": rate, "seed": sc.seed, "trips": len(comp), "u_sim": sim_busiest(res, net),
        "u_fp": fp.max_utilisation, "paper": m_paper, "shortest": node_visit_mae(net, sw, res)[0], "measured": m_meas,
        "measured_t": node_visit_mae(net, cgt, res)[0] if cgt else math.nan,
        "fixed": node_visit_mae(net, fp.node_xi(), res)[0], "noise": noise, "rows": n_rows,
        "t_sim": tt_sim, "t_fp": tt_fp, "status": fp.status, "it": fp.iterations, "sec_sim": t_sim,
        "sec_fp": t_fp, "halted": ", ".join(sorted({r.halt_reason for r in res if r.halted})),
        "q_sim": n_blk / max(n_dec, 1), "refused": n_ref / max(n_try, 1), "tried": n_try,
        "trav_sim": float(np.mean([len(r.path) - 1 for r in comp])),
        "trav_fp": float(sum(shares[(od.origin, od.destination)] * od.arc_traversals.sum() for od in fp.per_od)),
        "w_sim": float(np.mean([r.wait for r in comp])),
        "w_fp": float(sum(shares[(od.origin, od.destination)] * w for od, w in zip(fp.per_od, fp.trip_wait))),
    }
    # the same error over the rows the reports compare (summary.md's table: structural zeros left out)
    models = [pp, sw, fp.node_xi()] + ([cg] if cg else [])
    row["fixed_r"], row["rows_r"], _ = node_visit_mae(net, fp.node_xi(), res, zero_models=models)
    row["paper_r"] = node_visit_mae(net, pp, res, zero_models=models)[0]
    row["verdict"] = _verdict(row)
    row["_res"] = res  # run() pools several seeds' visits
    if holdout:  # the measured q of this run judged on an independent run (another seed): no in-sample fit
        res2 = simulate(sc.model_copy(update={"seed": sc.seed + 1}), net)
        row["measured_out"] = node_visit_mae(net, cg, res2)[0]
        row["measured_t_out"], _, row["noise_out"] = node_visit_mae(net, cgt, res2)
        row["fixed_out"] = node_visit_mae(net, fp.node_xi(), res2)[0]
        print(f"#   {name} {rate:g} held out (seed {sc.seed + 1}, {len(res2[0].completed())} trips): measured "
              f"{row['measured_out']:.4f}, meas/t {row['measured_t_out']:.4f}, fixed {row['fixed_out']:.4f}, "
              f"noise {row['noise_out']:.4f}", flush=True)
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trips", type=int, default=100_000, help="simulated trips per rate (default 100000)")
    ap.add_argument("--layouts", default="hall3x3,hall4x4,warehouse")
    ap.add_argument("--quick", action="store_true", help="two rates per layout")
    ap.add_argument("--rates", default="", help="comma-separated arrival rates (skips the search)")
    ap.add_argument("--holdout", action="store_true",
                    help="also simulate each rate with the next seed and judge the measured q of the first run on it")
    ap.add_argument("--figure", default="", help="also draw the table as a PNG (the sweep's congestion_error.png)")
    ap.add_argument("--fp-max-states", type=int, default=200_000,
                    help="fixed point and measured q: exact enumeration up to this many states per pair, else Monte Carlo")
    ap.add_argument("--fp-samples", type=int, default=20_000,
                    help="fixed point: Monte Carlo trips per pair (measured q: 2.5 times as many, at least 20000)")
    ap.add_argument("--cache", default="", help="keep each simulation in this folder and reuse it (same trips)")
    ap.add_argument("--fp-only", action="store_true", help="the fixed point only, no measured-q loads")
    ap.add_argument("--seeds", default="", help="comma-separated seeds: each rate simulated with each, rows the means "
                    "(node errors: over the seeds' trips pooled; default: the layout's seed, one run)")
    args = ap.parse_args()
    try:
        rates = [float(x) for x in args.rates.split(",")] if args.rates else None
    except ValueError:
        ap.error(f"--rates {args.rates}: comma-separated numbers (trips per second)")
    if rates is not None and not all(math.isfinite(r) and r > 0 for r in rates):
        ap.error(f"--rates {args.rates}: every arrival rate must be a number greater than 0 (trips per second)")
    global SIM_CACHE, FP_ONLY
    SIM_CACHE, FP_ONLY = args.cache, args.fp_only
    FP_BUDGET.update(max_states=args.fp_max_states, samples=args.fp_samples)
    print(f"# load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; {args.trips} trips per rate")
    print("layout        rate   trips  Usim   Ufp  paper  short measured meas/t   fixed  noise   Tsim    Tfp   dT   "
          "status      it   sim_s   fp_s  misses")
    table = []
    for name in args.layouts.split(","):
        table += run(name, args.trips, args.quick, rates,
                     args.holdout, [int(x) for x in args.seeds.split(",")] if args.seeds else None)
    if args.figure:
        figure(args.figure, table)


MODELS = {"paper": "paper", "shortest": "shortest", "fixed": "congestion", "measured": "congestion (measured q)"}


def figure(path: str, table: list[dict]) -> None:
    """The table as ``congestion_error.png`` (robotraffic.report.congestion_figures.congestion_error)."""
    from robotraffic.report.congestion_figures import congestion_error

    rows = [{"arrival_rate": r["rate"], "model": model, "mae": r[col], "noise": r["noise"], "layout": r["layout"]}
            for r in table for col, model in MODELS.items()]
    congestion_error(path, rows, "Node-visit error of the load models against the arrival rate\n"
                     "(bench_congestion.py, open mode)", group="layout",
                     noise_label="binomial noise: an exact model's expected MAE, mean √(ξ(1−ξ)/n)·√(2/π)")
    print(f"# figure: {path}")


if __name__ == "__main__":
    main()
