"""Simulation CSVs of DESIGN §5 (trips, occupancy, deadlocks, validation) and their summary."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..localization.violation import DEFINITION
from ..network import RoadNetwork
from ..sim.records import DEADLOCK_COLUMNS, TRIP_COLUMNS, SimResult, dock_backlogs, halted_by
from ..validation import ROUTING_MODEL, VALIDATION_COLUMNS, Validation
from .markdown import table
from .csvio import write_csv

__all__ = [
    "write_sim_csvs", "pooled_occupancy", "unmeasured_line", "frozen_halts", "sim_markdown", "sim_meta_rows", "frozen_line", "frozen_markdown",
    "OCCUPANCY_COLUMNS", "DEADLOCK_COLUMNS", "SIM_META_COLUMNS", "offered_served", "SERVED_SHARE", "saturation_line",
    "MODEL_WORDS", "verdict_line",
]

SERVED_SHARE = 0.9
"""Open mode: fewer trips completed than this share of the trips offered after the warm-up says the
network is saturated at this arrival rate (the summary, the terminal and the sweep's ``saturated`` mark)."""


def pct(share: float) -> str:
    """A served / offered share as a percentage: whole per cent, but with one decimal where whole per cent
    would round it across ``SERVED_SHARE`` (89.5 % flagged "below 90 %" read "90 %")."""
    whole = f"{100 * share:.0f}"
    if (share < SERVED_SHARE) != (float(whole) < 100 * SERVED_SHARE):
        return f"{100 * share:.1f} %"
    return f"{whole} %"

MODEL_WORDS = {"paper": "the paper's ξ", "shortest": "shortest-way loads", "congestion": "congestion ξ (fixed point)",
               "congestion (measured q)": "congestion ξ (measured q)"}
"""The load models of :data:`robotraffic.validation.MODEL_COLUMNS` in words."""

ROUTING_TRAFFIC = {"shortest": "traffic on the shortest ways",
                   "shortest-unless-occupied": "congestion-driven traffic (shortest way unless occupied)"}
"""What the simulated traffic is under each routing other than ``statistical``, in words."""


def offered_served(scenario, results: list[SimResult]) -> tuple[int, int, int, int]:
    """Open mode: (trips offered after the warm-up, trips delivered after it — that reached their
    destination after it, whenever they appeared: :meth:`SimResult.delivered` —, trips still waiting at
    their origin at the end, trips unfinished at the end, whenever they appeared), summed over the
    replications."""
    cfg = scenario.simulation
    trips = [r for res in results for r in res.trips]
    offered = sum(1 for res in results for a in res.arrivals if a[0] >= cfg.warmup)
    delivered = sum(len(res.delivered()) for res in results)
    queued = sum(1 for r in trips if r.arrive is None and len(r.path) == 1)
    unfinished = sum(1 for r in trips if r[7] is None)
    return offered, delivered, queued, unfinished


def saturation_line(scenario, results: list[SimResult], capped: int = 0) -> str | None:
    """One sentence when the simulated network is saturated (open mode: trips completed < :data:`SERVED_SHARE`
    × offered after the warm-up, or the trips in the system growing steadily, :meth:`SimResult.growth`, or one
    origin's trips delivered below that share, :func:`dock_backlog_line`; fleet mode without a backlog: tasks
    served < that share of the tasks that arrived after the warm-up), else None. ``capped``: the sections a
    speed-limit overlay capped (``run --overlay``), named as a cause the fleet's sentence must not leave out."""
    cfg = scenario.simulation
    froze = frozen_halts(results)
    if cfg.mode == "fleet":
        if cfg.fleet.backlog:
            return None  # with a backlog the tasks are drawn as robots free up: nothing is offered in excess
        offered = sum(1 for res in results for a in res.arrivals if a[0] >= cfg.warmup)
        served = sum(res.tasks_served for res in results)
        if not offered or served >= SERVED_SHARE * offered:
            return None
        if froze:
            return (f"{offered} tasks arrived after the warm-up, {served} were delivered in that time "
                    f"({pct(served / offered)}) — because {froze}, not for want of robots or capacity")
        return (f"the fleet is saturated: {offered} tasks arrived after the warm-up, {served} were delivered in that time "
                f"({pct(served / offered)}); the {cfg.fleet.robots} robots cannot keep up with this "
                "arrival rate" + (f" on the network as the speed-limit overlay caps it (on {capped} section(s)): "
                                  "a run without `--overlay` shows what the caps cost" if capped else ""))
    offered, done, queued, unfinished = offered_served(scenario, results)
    growth = [(res.replication, *res.growth()) for res in results]
    grown = [g[:4] for g in growth if g[4]]
    if offered and done >= SERVED_SHARE * offered and grown and not froze:
        counts = "; ".join(f"replication {r}: {a} → {b} → {c}" for r, a, b, c in sorted(grown)[:3])
        return (f"the simulation is saturated: the trips in the system grew steadily (at the warm-up's end, midway, "
                f"at the end — {counts}), although {done} of the {offered} trips offered after the warm-up were "
                f"delivered ({pct(done / offered)}): the queues have no steady state, a longer run delivers "
                "a smaller share and the waits keep growing")
    if (not offered or done >= SERVED_SHARE * offered) and not froze:
        return dock_backlog_line(scenario, results)
    if not offered or done >= SERVED_SHARE * offered:
        return None
    if froze:
        return (f"{offered} trips offered after the warm-up, {done} delivered in that time "
                f"({pct(done / offered)}) — because {froze}, not for want of capacity")
    docks = dock_backlogs(pooled_origin_counts(results), SERVED_SHARE)
    ids = [n.id for n in scenario.network.nodes]
    where = ("; the origins that did not send out their trips: " + ", ".join(
        f"{ids[o]} ({pct(d / n)} of its {n}, {q} waiting there)" for o, n, d, q in docks[:5])
        + (f" and {len(docks) - 5} more" if len(docks) > 5 else "")) if docks else ""
    return (f"the simulation is saturated: {offered} trips offered after the warm-up, {done} delivered in that time "
            f"({pct(done / offered)}); {unfinished} unfinished at the end (those of the warm-up included), "
            f"{queued} of them still waiting at their origin" + where)


def pooled_origin_counts(results: list[SimResult]) -> dict[int, tuple[int, int, int]]:
    """:meth:`SimResult.origin_counts` summed over the replications."""
    pooled: dict[int, list[int]] = {}
    for res in results:
        for o, c in res.origin_counts().items():
            acc = pooled.setdefault(o, [0, 0, 0])
            for i in range(3):
                acc[i] += c[i]
    return {o: (c[0], c[1], c[2]) for o, c in pooled.items()}


def dock_backlog_line(scenario, results: list[SimResult], most: int = 3) -> str | None:
    """Open mode: one sentence naming the origins whose trips were not sent out (``records.dock_backlogs`` of
    the replications' counts pooled, :data:`SERVED_SHARE` per origin) while the network as a whole delivered
    the traffic offered, else None."""
    if scenario.simulation.mode != "open":
        return None
    counts = pooled_origin_counts(results)
    backlogs = dock_backlogs(counts, SERVED_SHARE)
    if not backlogs:
        return None
    ids = [n.id for n in scenario.network.nodes]
    named = "; ".join(f"{ids[o]}: {d} of its {n} trips offered after the warm-up delivered ({pct(d / n)}), {q} "
                      "still waiting there at the end" for o, n, d, q in backlogs[:most])
    more = f" and {len(backlogs) - most} more" if len(backlogs) > most else ""
    flagged = {o for o, *_ in backlogs}
    rest = [d / n for o, (n, d, _) in counts.items() if o not in flagged and n]
    others = (f"; the other origins delivered {pct(min(rest))} or more of theirs" if rest else "")
    return (f"the simulation is saturated at {'a dock' if len(backlogs) == 1 else 'docks'} — {named}{more}"
            f"{others}: a queue at {'the origin' if len(backlogs) == 1 else 'each'} with no steady state at this rate "
            "(its trips wait there for their first section), which the network-wide count of trips delivered hides; "
            "a longer run shows it there too")


def empty_passes(net: RoadNetwork, results: list[SimResult]) -> tuple[int, int, dict[str, tuple[int, int]]]:
    """Fleet mode: section passes of the trips that appeared after the warm-up — (passes of empty trips, all
    passes, per section id (empty, all)) — summed over the replications. A trip's path gives its passes (a
    section driven twice counts twice)."""
    per: dict[int, list[int]] = {}
    empty = total = 0
    for res in results:
        for r in res.trips:
            if r.depart < res.warmup:
                continue
            for u, v in zip(r.path, r.path[1:]):
                a = net.arc_of.get((int(u), int(v)))
                if a is None:
                    continue
                acc = per.setdefault(int(net.arc_section[a]), [0, 0])
                acc[1] += 1
                total += 1
                if r.kind == "empty":
                    acc[0] += 1
                    empty += 1
    return empty, total, {net.sections[k].id: (e, n) for k, (e, n) in per.items()}


def empty_trips_line(scenario, net: RoadNetwork, results: list[SimResult] | None) -> str:
    """Fleet mode with a simulation: the sentence saying that ξ (and what ranks by it) counts the loaded trips
    only, with the share of the simulated passes the empty trips drove and the section they drove most; '' else."""
    if not results or scenario.simulation.mode != "fleet":
        return ""
    empty, total, per = empty_passes(net, results)
    if not total or not empty:
        return ""
    sec, (e, n) = max(per.items(), key=lambda kv: (kv[1][0], kv[1][1], kv[0]))
    return (f"In fleet mode ξ counts the loaded trips (the demand) only: the robots' empty trips to each task's "
            f"origin drove {pct(empty / total)} of the section passes of the trips that appeared after the warm-up "
            f"— {e} of the {n} on {sec}, the section they drove most — and are not in ξ nor in the score below; the "
            "fleet's columns (`position_error.csv`, per pass the robots drove) count them.")


DETOUR_RATIO = 1.5
"""A trip that drove more than this times the shortest way between its origin and destination (metres) made a
detour (:func:`detour_line`)."""


def shortest_lengths(net: RoadNetwork, origins: set[int]) -> dict[int, np.ndarray]:
    """Per origin (node index): the length in metres of the shortest way to every node, by section lengths
    (not the routing weights), one-way sections in their direction."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import dijkstra

    n = net.n_nodes
    # parallel sections between the same nodes: the shorter counts (a sparse matrix would sum them)
    best: dict[tuple[int, int], float] = {}
    for a in range(net.n_arcs):
        key = (int(net.tail[a]), int(net.head[a]))
        best[key] = min(best.get(key, math.inf), float(net.length[a]))
    rows, cols = zip(*best) if best else ((), ())
    mat = sp.csr_matrix((list(best.values()), (rows, cols)), shape=(n, n))
    return {o: dijkstra(mat, directed=True, indices=o) for o in origins}


def detour_line(scenario, net: RoadNetwork, results: list[SimResult]) -> str:
    """The trips that appeared after the warm-up, completed and drove more than :data:`DETOUR_RATIO` × the
    shortest way between their docks (metres): how many, more than 3 ×, the longest, and why a routing does that.
    One paragraph, or '' when none did."""
    done = [r for res in results for r in res.trips if r.arrive is not None and r.depart >= res.warmup
            and r.origin != r.destination]
    if not done:
        return ""
    dist = shortest_lengths(net, {r.origin for r in done})
    ratios = []
    for r in done:
        d = float(dist[r.origin][r.destination])
        if d > 0 and math.isfinite(d):
            ratios.append((r.length / d, r))
    long_ = [x for x in ratios if x[0] > DETOUR_RATIO + 1e-9]
    if not long_:
        return ""
    worst, r = max(long_, key=lambda x: (x[0], -x[1].trip))
    ids = net.node_ids
    very = sum(1 for x in long_ if x[0] > 3.0)
    return (f"**Detours:** {len(long_)} of the {len(ratios)} trips that appeared after the warm-up and completed "
            f"({pct(len(long_) / len(ratios))}) drove more than {DETOUR_RATIO:g} × the shortest way between their "
            f"origin and destination" + (f", {very} more than 3 ×" if very else "") + f"; the longest {ids[r.origin]} → "
            f"{ids[r.destination]}, {r.length:.0f} m against {float(dist[r.origin][r.destination]):.0f} m "
            f"({worst:.{1 if worst >= 2 else 2}f} ×, trip {r.trip} of replication {r.replication} in `trips.csv`). A way is longer than the "
            "shortest where the routing sends a robot round an occupied section (shortest-unless-occupied: it takes "
            "another free section and goes on from where that leads), chooses at random "
            "(statistical), or re-routes it out of a deadlock; a long way round is more driving and, without fixes "
            "on it, more position error.")


def frozen_halts(results: list[SimResult]) -> str:
    """Which replications a freeze (deadlock or gridlock) halted, in words ("" when none): a halted run
    says nothing about the traffic the network or the fleet can carry."""
    halted = sorted((r for r in results if r.halted and r.halt_reason in ("deadlock", "gridlock")),
                    key=lambda r: r.replication)
    if not halted:
        return ""
    which = ", ".join(f"{r.replication}" for r in halted)
    return (f"replication{'s' if len(halted) > 1 else ''} {which} "
            f"{'were' if len(halted) > 1 else 'was'} halted by a {halted[0].halt_reason} (the warnings above)")


BUFFER_ROBOTS = 1.0
"""A node other than a dock, without a capacity, where robots are present on average at least this many is
named: the model lets any number of robots wait there (they leave the section before it)."""


def buffer_line(scenario, net: RoadNetwork, occupancy: list[tuple]) -> str | None:
    """Waypoints and crossings without a capacity where robots piled up (mean present ≥
    :data:`BUFFER_ROBOTS`): such a node is an unlimited buffer in the model, which a real aisle is not.
    One sentence (no final stop), or None."""
    kind = dict(zip(net.node_ids, net.kind))
    unlimited = {nid for nid, cap in zip(net.node_ids, net.capacity) if cap is None and kind[nid] != "dock"}
    piled = sorted(((r[1], r[2]) for r in occupancy if r[0] == "node" and r[1] in unlimited
                    and math.isfinite(r[2]) and r[2] >= BUFFER_ROBOTS), key=lambda x: (-x[1], x[0]))
    if not piled:
        return None
    where = ", ".join(f"{nid} ({kind[nid]}) {v:.1f}" for nid, v in piled[:5]) + (", ..." if len(piled) > 5 else "")
    return (f"robots queued at places without a capacity (mean robots present: {where}): a node without "
            "`capacity` holds any number of robots in the model (they leave the section before it and wait "
            "there for the next); give it `capacity: 1` (or what fits) where robots cannot queue")


def _num(x: float, fmt: str, none: str = "—") -> str:
    """``x`` formatted, or ``none`` when it is NaN (no trip to measure)."""
    return none if x is None or not math.isfinite(x) else format(x, fmt)


def _true(v) -> bool:
    return str(v).strip().lower() == "true"  # numpy bools and the CSV's "true" alike


def verdict_line(validation: Validation | None, routing: str) -> str:
    """The terminal's validation verdict: the routing's own model (``validation.judged``) by the
    tolerance test, and the paper's ξ by the exact test beside it."""
    if validation is None:
        return "validation not made"
    if validation.pairs == 0:
        return (f"validation ({routing} routing): not enough trips (no pair with {validation.min_trips} trips): "
                "simulate longer or more replications")
    exact = f"the paper's ξ {validation.verdict} (exact test)"
    if validation.rows and all(min(abs(float(r[4])), abs(1 - float(r[4]))) < 1e-12 for r in validation.rows):
        exact += " — every compared ξ is 0 or 1 (each pair compared has one way), so it tests little"
    table = validation.table or {}
    keep = validation.compared_nodes() if table else []  # node rows without the structural zeros
    col = [v for v, k in zip(table.get("within_tolerance", []), keep) if k]
    if not col or validation.judged is None:
        return f"validation: {exact}"
    ok = sum(1 for v in col if _true(v))
    undecided = sum(1 for v in col if str(v).strip().lower() == "undecided")
    model = MODEL_WORDS.get(validation.judged, validation.judged)
    err = next((e for e in validation.model_errors() if e[0] == validation.judged), None)
    zero = " (every compared fraction is 0 or 1)" if err is not None and err[3] == 0 else ""
    n = len(col)
    if undecided == n:  # "within on 0 %" read as a failure where nothing could be told
        told = (f"the ±{validation.tolerance:g} test cannot tell on any of the {n} compared node row"
                f"{'s' if n != 1 else ''} (too few trips)")
    else:
        told = (f"within ±{validation.tolerance:g} on {ok} of the {n} compared node rows ({100 * ok / n:.0f} %)"
                + (f", outside on {n - ok - undecided}" if n - ok - undecided else "")
                + (f", {undecided} undecided (too few trips)" if undecided else ""))
    within = (f"{model} mean error {err[1]:.4f} against binomial noise {err[3]:.4f}{zero}, " if err is not None
              else f"{model} ") + told
    if validation.judged == "paper":
        return f"validation: {exact}; {within}"
    return f"validation ({routing} routing): {within}; {exact}"

OCCUPANCY_COLUMNS = ["element_type", "element", "busy_fraction", "throughput_per_hour", "mean_wait"]
SIM_META_COLUMNS = [
    "replication", "end_time", "halted", "halt_reason", "gridlock_time", "trips_completed", "tasks_served",
    "deadlocks_resolved", "stuck_robots",
]


def sim_meta_rows(results: list[SimResult]) -> list[tuple]:
    """One row per replication: how it ended (``halted`` 0/1, ``gridlock_time`` NaN when none) and its counts."""
    return [
        (r.replication, r.end_time, int(r.halted), r.halt_reason, r.gridlock_time, r.trips_completed, r.tasks_served,
         r.deadlocks_resolved, r.stuck_robots)
        for r in sorted(results, key=lambda r: r.replication)
    ]


def frozen_line(res: SimResult) -> str:
    """One line on a replication whose figures need a caveat: halted, gridlocked, cleared by
    operator moves, or with robots blocked at the end; what happened, when, who was stuck."""
    parts = []
    if res.halted:
        parts.append(f"{halted_by(res.halt_reason)} at t={res.end_time:.1f} s "
                     "(its figures cover the run up to there)")
    if res.gridlocks:
        parts.append(f"{res.gridlocks} freeze(s) (gridlocks, or deadlocks no re-routing resolved), "
                     f"the first from t={res.gridlock_time:.1f} s")
    if res.operator_moves:
        parts.append(f"{res.operator_moves} operator move(s) cleared deadlocks or gridlocks "
                     "(its throughput includes robots moved by hand)")
    if res.stuck_robots:
        parts.append(f"{res.stuck_robots} robot(s) blocked at the end (in a circular wait or queued behind one)")
    return f"replication {res.replication}: " + "; ".join(parts)


def frozen_markdown(results: list[SimResult]) -> list[str]:
    """The bold warnings that open a summary whose simulation froze (empty when none did)."""
    return [f"**Warning: {frozen_line(r)}.**" for r in sorted(results, key=lambda r: r.replication) if r.frozen]


def _trip_rows(net: RoadNetwork, results: list[SimResult]):
    recs = sorted((r for res in results for r in res.trips), key=lambda r: (r[1], r[0]))
    ids = net.node_ids
    name = ids.__getitem__
    return [(*r[:4], ids[r[4]], ids[r[5]], r[6], r[7], r[8], r[9], r[10], " ".join(map(name, r[11]))) for r in recs]


def pooled_occupancy(results: list[SimResult]) -> list[tuple]:
    """Occupancy rows averaged over replications (waits weighted by entries). A replication that ended
    before its warm-up measured no place (its rows are NaN) and is left out; a place no replication
    measured gets NaN (empty cells in occupancy.csv)."""
    acc: dict[tuple[str, str], list[float]] = {}
    order: list[tuple[str, str]] = []
    for res in results:
        for etype, name, busy, thr, wait in res.occupancy:
            key = (etype, name)
            if key not in acc:
                acc[key] = [0.0, 0.0, 0.0, 0]
                order.append(key)
            if math.isnan(thr):  # not measured
                continue
            a = acc[key]
            a[0] += busy
            a[1] += thr
            a[2] += wait * thr
            a[3] += 1
    rows = []
    for key in order:
        busy, thr, wsum, k = acc[key]
        if not k:
            rows.append((key[0], key[1], math.nan, math.nan, math.nan))
            continue
        rows.append((key[0], key[1], busy / k, thr / k, wsum / thr if thr > 0 else 0.0))
    return rows


def unmeasured_line(scenario, results: list[SimResult]) -> str | None:
    """Why the place statistics are missing when no replication ran past the warm-up (None when one did):
    one sentence, no final stop."""
    if not results or any(res.end_time > scenario.simulation.warmup for res in results):
        return None
    ends = ", ".join(f"{res.end_time:.1f} s" for res in sorted(results, key=lambda r: r.replication))
    return (f"every replication ended before the warm-up did (at t = {ends}, warm-up "
            f"{scenario.simulation.warmup:g} s), so no place was measured — see the warnings for why it ended")


def fleet_over_tolerance(scenario, pe: list[tuple] | None, most: int = 5) -> str:
    """The sentence naming the sections where a robot's σ across exceeded ``localization.tolerance.across`` (1σ,
    metres) during a pass (``pe``: :func:`pooled_position_errors`' rows, column 4 the largest σ across), or "".

    The section studies of the speed limits start each pass from a fix-sized covariance; a robot of the fleet
    arrives with the error of its way there, so it can run over the tolerance where every study meets it."""
    loc = getattr(scenario, "localization", None)
    if loc is None or pe is None:
        return ""
    tol = float(loc.tolerance.across)
    over = sorted((r for r in pe if r[0] == "section" and r[2] and not math.isnan(r[4]) and r[4] > tol),
                  key=lambda r: (-r[4], r[1]))
    if not over:
        return ""
    named = ", ".join(f"{r[1]} ({r[4]:.4f} m)" for r in over[:most]) + (
        f" and {len(over) - most} more (`position_error.csv`)" if len(over) > most else "")
    return (f"**Over the tolerance:** a robot's σ across exceeded `localization.tolerance.across` ({tol:g} m, 1σ) "
            f"during a pass on {len(over)} section(s): {named}. The speed limits' section studies start each pass "
            "from a fix-sized error, so they can miss it: the robots arrive with the error of their way there — a "
            "landmark in view of these sections helps (`robotraffic plan-landmarks`).")


def pooled_position_errors(results: list[SimResult]) -> list[tuple] | None:
    """Per-element error statistics pooled over replications (weighted by passes)."""
    stats = [r.position_errors for r in results if r.position_errors is not None]
    if not stats:
        return None
    out = []
    for rows in zip(*(s.rows for s in stats)):
        etype, name = rows[0][0], rows[0][1]
        n = sum(r[2] for r in rows)

        def wmean(col):
            vals = [(r[col], r[2]) for r in rows if r[2] and not math.isnan(r[col])]
            w = sum(k for _, k in vals)
            return sum(v * k for v, k in vals) / w if w else math.nan

        mx = max((r[4] for r in rows if r[2]), default=math.nan)
        out.append((etype, name, n, wmean(3), mx, wmean(5), wmean(6)))
    return out


def write_sim_csvs(folder: Path, net: RoadNetwork, results: list[SimResult], validation: Validation, *,
                   occupancy: list[tuple] | None = None, position_errors: list[tuple] | None = None) -> None:
    """trips, occupancy, deadlocks, validation, sim_meta and position_error CSVs (``occupancy`` and
    ``position_errors``: the pooled rows when already at hand)."""
    write_csv(folder / "trips.csv", TRIP_COLUMNS, _trip_rows(net, results))
    write_csv(folder / "occupancy.csv", OCCUPANCY_COLUMNS, occupancy if occupancy is not None else pooled_occupancy(results))
    write_csv(folder / "deadlocks.csv", DEADLOCK_COLUMNS,
              sorted((d for res in results for d in res.deadlocks), key=lambda d: (d[1], d[0])))
    write_csv(folder / "validation.csv", VALIDATION_COLUMNS, validation.rows)
    write_csv(folder / "sim_meta.csv", SIM_META_COLUMNS, sim_meta_rows(results))
    pe = position_errors if position_errors is not None else pooled_position_errors(results)
    if pe is not None:
        from ..localization.fleet import POSITION_ERROR_COLUMNS

        write_csv(folder / "position_error.csv", POSITION_ERROR_COLUMNS, pe)


def _control_sentence(scenario) -> str:
    cfg = scenario.simulation
    if cfg.traffic_control == "avoid-deadlocks":
        from ..sim.control import guarantee_problems, guarantee_remedy

        problems = guarantee_problems(scenario)
        where = ("inside its guarantee: no circular wait can form" if not problems
                 else "outside its guarantee (" + "; ".join(problems) + f"; {guarantee_remedy(cfg.on_gridlock)})")
        text = f"Traffic control **avoid-deadlocks**, {where}"
    else:
        text = "Traffic control **hold-and-wait** (deadlocks detected when they close, then resolved)"
    return (f"{text}; gridlock watchdog: stall_timeout {cfg.stall_timeout:g} s, on_gridlock **{cfg.on_gridlock}** "
            "(docs/simulation.md).")


def in_system_trend(results: list[SimResult], most: int = 3) -> str:
    """``18 → 35 → 60; 20 → 31 → 47``: the trips in the system at the warm-up's end, midway and at the end of
    the first ``most`` replications (:meth:`SimResult.growth`) — a count that keeps rising is a queue near or
    past its limit even where the run still delivered what was offered."""
    parts = [" → ".join(str(n) for n in res.growth()[:3]) for res in results[:most]]
    return "; ".join(parts) + ("; …" if len(results) > most else "")


def sim_markdown(scenario, net: RoadNetwork, results: list[SimResult], validation: Validation,
                 figures: dict[str, str], *, occupancy: list[tuple] | None = None,
                 position_errors: list[tuple] | None = None) -> str:
    cfg = scenario.simulation
    trips = [r for res in results for r in res.trips]
    done = [r for r in trips if r[7] is not None and r[6] >= cfg.warmup]
    _, delivered, waiting, unfinished = offered_served(scenario, results)  # waiting: not yet out of their origin
    dur = [r[7] - r[6] for r in done]
    loaded = [r[7] - r[6] for r in done if r[3] != "empty"]
    waits = [r[9] for r in done]
    spans = [res.shift_span(cfg.warmup, cfg.effective_duration) for res in results]  # a freeze: the whole shift
    span = sum(spans)
    per_shift = "a run halted by a freeze counts its whole shift: nothing is delivered after it" if any(
        s > max(res.end_time - cfg.warmup, 0.0) for s, res in zip(spans, results)) else ""
    tasks = sum(res.tasks_served for res in results)
    task_word = "loaded trips" if cfg.mode == "fleet" else "trips"
    lines = [
        "## Simulation",
        "",
        f"{cfg.mode} mode ({cfg.traffic_words}), routing **{cfg.routing}**, {len(results)} replication(s), "
        f"{'%g s simulated each' % cfg.effective_duration if cfg.effective_duration else '%d trips' % (cfg.trips or 0)}"
        f" (warm-up {cfg.warmup:g} s excluded), speed {cfg.speed:g} m/s, crossing time {cfg.crossing_time:g} s.",
        "",
        _control_sentence(scenario),
        "",
        "| measure | value |",
        "|---|---:|",
        f"| trips that appeared after the warm-up and completed (the trip times and waits below) | {len(done)} |",
        f"| trips unfinished at the end{' (all replications)' if len(results) > 1 else ''} | {unfinished}"
        + (f" ({waiting} of them still waiting at their origin)" if waiting else "") + " |",
        *([f"| trips in the system (under way or waiting at their origin) at the warm-up's end → midway → at the end "
           f"| {in_system_trend(results)} |"] if cfg.mode == "open" else []),
        f"| trips delivered after the warm-up (reached their destination then, whenever they appeared) | {delivered} |",
        f"| throughput (trips delivered per hour after the warm-up{'; ' + per_shift if per_shift else ''}) | {3600 * delivered / span if span > 0 else 0:.1f} trips/h |",
        f"| tasks served ({task_word} delivered) after warm-up | {tasks} |",
        f"| tasks/h{' (' + per_shift + ')' if per_shift else ''} | {3600 * tasks / span if span > 0 else 0:.1f} tasks/h |",
        f"| mean trip time{' (loaded and empty trips)' if cfg.mode == 'fleet' else ''} | "
        f"{_num(np.mean(dur) if dur else math.nan, '.1f')} s |",
        *([f"| mean trip time of the loaded trips (the tasks; what the congestion model predicts) | "
           f"{_num(np.mean(loaded) if loaded else math.nan, '.1f')} s |"] if cfg.mode == "fleet" else []),
        f"| mean wait per trip | {_num(np.mean(waits) if waits else math.nan, '.2f')} s |",
        f"| 95th percentile wait | {_num(np.percentile(waits, 95) if waits else math.nan, '.2f')} s |",
        f"| longest wait of a completed trip | {_num(max(waits) if waits else math.nan, '.1f')} s |",
        f"| hops (section traversals) | {sum(res.hops for res in results)} |",
        f"| deadlocks (found when a wait closed a circle) | {sum(1 for res in results for d in res.deadlocks if d.kind == 'deadlock')} |",
        f"| gridlocks (found by the watchdog: a waiting set with no move for stall_timeout) | "
        f"{sum(1 for res in results for d in res.deadlocks if d.kind == 'gridlock')} |",
        f"| freezes (gridlocks, and deadlocks no re-routing resolved; `gridlocks` in sweep.csv) | "
        f"{sum(res.gridlocks for res in results)} |",
        f"| operator moves (on_gridlock: clear) | {sum(res.operator_moves for res in results)} |",
        "",
    ]
    if not done:
        lines += ["No trip that appeared after the warm-up completed, so there is no trip time or wait to give "
                  "(—).", ""]
    if cfg.mode == "open":
        offered, _, queued, _ = offered_served(scenario, results)  # `delivered`: counted above
        if offered and delivered < SERVED_SHARE * offered:
            lines += [f"**Offered more than served:** {offered} trips appeared after the warm-up, {delivered} were "
                      f"delivered in that time, {len(done)} of the trips that appeared after it completed; {queued} "
                      "trips were still waiting at their origin at the end (the network is saturated at this "
                      "arrival rate; its origins serve the oldest trips first).", ""]
    if cfg.mode == "fleet":
        lines += ["Tasks are the loaded trips; the empty trips that bring a robot to a task's origin count among "
                  "the trips completed but not among the tasks served.", ""]
    detours = detour_line(scenario, net, results)
    if detours:
        lines += [detours, ""]
    warnings = [w for res in results for w in res.warnings]
    if warnings:
        lines += ["**Warning:** " + "; ".join(warnings), ""]
    pooled = occupancy if occupancy is not None else pooled_occupancy(results)
    unmeasured = unmeasured_line(scenario, results)
    occ = [r for r in pooled if r[0] in ("node", "section") and not math.isnan(r[2])]
    unlimited = {nid for nid, cap in zip(net.node_ids, net.capacity) if cap is None}
    limited = sorted((r for r in occ if not (r[0] == "node" and r[1] in unlimited)), key=lambda r: (-r[2], r[0], r[1]))
    # ties as shown (3 decimals: an origin's robots present are often 0.000) go to the busier by passes/h — an
    # unused waypoint was listed where the busiest origin was left out
    docks = sorted((r for r in occ if r[0] == "node" and r[1] in unlimited),
                   key=lambda r: (-round(r[2], 3), -r[3], r[1]))
    kind = dict(zip(net.node_ids, net.kind))
    lines += ["### Busiest places", ""]
    lines += table("| type | element | utilisation (busy fraction) | passes/h | mean wait [s] |",
                   "|---|---|---:|---:|---:|",
                   [f"| {'crossing' if r[0] == 'node' and kind.get(r[1]) == 'crossing' else r[0]} | {r[1]} | "
                    f"{r[2]:.3f} | {r[3]:.1f} | {r[4]:.2f} |" for r in limited[:8]],
                   f"Not measured: {unmeasured}." if unmeasured else "No capacity-limited place was occupied: no robot drove.")
    lines += [
        "",
        "Capacity-limited places (crossings, nodes with a capacity, road sections) ranked by utilisation: the "
        "mean number of robots present divided by the capacity (a section's: its lanes, summed over its directions), so 1 "
        "means always full."
        + (" Mean wait: to enter the place; under avoid-deadlocks a robot takes a section together with the crossing "
           "before it, so the wait for a section shows on that crossing (\"Where robots wait\" below; the `approach` "
           "rows of `occupancy.csv`) and a section's own is 0 except for robots queued at a dock for it." if cfg.traffic_control == "avoid-deadlocks"
           else ""),
        "",
    ]
    cap_docks = sorted(nid for nid, cap, k in zip(net.node_ids, net.capacity, net.kind) if cap is not None and k == "dock")
    if cap_docks and cfg.traffic_control == "avoid-deadlocks":
        lines += [f"A trip waiting at its origin holds no place until it can leave: at a dock with a capacity "
                  f"({', '.join(cap_docks)}) it takes the dock together with its first section, so its wait is the "
                  "dock's mean wait and it is not among the robots present there (a busy fraction near 0 with a long "
                  "wait is a queue of trips, not an idle dock); at a dock without one it counts among the robots "
                  "present and its wait shows on its first section.", ""]
    if docks:
        lines += ["Docks and other places without a capacity, by the mean number of robots present "
                  "(not a utilisation: they have no capacity to fill):", ""]
        lines += table("| node | kind | mean robots present | passes/h | mean wait [s] |", "|---|---|---:|---:|---:|",
                       [f"| {r[1]} | {kind.get(r[1], '')} | {r[2]:.3f} | {r[3]:.1f} | {r[4]:.2f} |"
                        for r in docks[:8]], "")
        lines += [""]
    single = {sec.id for sec in net.sections if sec.single_lane}
    queues = [r for r in pooled
              if (r[0] in ("node", "section_direction") or (r[0] == "section" and r[1] in single)) and r[3] > 0
              and r[4] > 0]
    queues.sort(key=lambda r: (-r[3] * r[4], r[1]))
    lines += ["### Where robots wait", ""]
    lines += table("| type | element | waiting [robot-s per hour] | passes/h | mean wait per pass [s] |",
                   "|---|---|---:|---:|---:|",
                   [f"| {r[0].replace('_', ' ')} | {r[1]} | {r[3] * r[4]:.0f} | {r[3]:.1f} | {r[4]:.2f} |"
                    for r in queues[:8]],
                   f"Not measured: {unmeasured}." if unmeasured else "No robot waited for a place.")
    lines += ["", "Ranked by the time robots spend waiting to enter the place per simulated hour (passes/h × mean "
              "wait): the bottlenecks, which need not be the fullest places above. A section direction is a "
              "section travelled one way (all its lanes that way; the two directions of a single-lane two-way "
              "section share its one lane); `occupancy.csv` lists every place and every approach to a crossing.", ""]
    if "occupancy" in figures:
        lines += [f"![Occupancy]({figures['occupancy']})", "",
                  "*Occupancy map: colour (dark purple at 0, idle, to yellow at 1, always full: a fixed scale) and "
                  "thickness both show the busy fraction of each crossing and section (a two-way section: its busier "
                  "direction) and of a dock or waypoint with a capacity; one without a capacity has no fraction and is drawn "
                  "white. Queues form first where it is "
                  "yellow and thick.*", ""]
    pe = position_errors if position_errors is not None else pooled_position_errors(results)
    if pe is not None:
        nees = [r.position_errors.nees_mean for r in results if r.position_errors is not None]
        secs = sorted((r for r in pe if r[0] == "section" and r[2]), key=lambda r: (-r[4], r[1]))
        lines += [
            "### Position error of the robots",
            "",
            f"Every robot carries its dead-reckoning plus landmark-fix error state (`position_error.csv`). "
            f"Mean NEES over all passes: {np.mean(nees):.2f} (a consistent filter gives 3).",
            "",
            f"Definition (the same under critical points): {DEFINITION}.",
            "",
        ]
        lines += table("| section | passes | mean σ across [m] | max σ across [m] | p_violation |",
                       "|---|---:|---:|---:|---:|",
                       [f"| {r[1]} | {r[2]} | {r[3]:.4f} | {r[4]:.4f} | {'—' if math.isnan(r[5]) else f'{r[5]:.3f}'} |"
                        for r in secs[:8]],
                       "No section was driven, so there is no position error to report.")
        over = fleet_over_tolerance(scenario, pe)
        if over:
            lines += ["", over]
        lines.append("")
    lines += [
        "## Validation: simulated against analytic loads",
        "",
    ]
    if validation.pairs == 0:
        lines.append(f"No origin-destination pair completed {validation.min_trips} trips; nothing to compare.")
    else:
        lines.append(
            f"{validation.pairs} pair(s) with at least {validation.min_trips} trips; "
            f"{len(validation.rows)} node and section loads compared (exact binomial tests, Holm-corrected, 5 %). "
            f"Verdict: **{validation.verdict}** ({validation.disagreeing} disagreeing)."
        )
        if cfg.routing == "statistical":
            lines.append("Under `statistical` routing the robots follow the paper's rule, so the loads must agree.")
        else:
            lines.append(
                f"Under `{cfg.routing}` routing the exact test measures how far "
                f"{ROUTING_TRAFFIC.get(cfg.routing, 'the simulated traffic')} departs from the paper's statistical "
                "model: a result, not an error"
                + (f"; the routing's own model, {MODEL_WORDS.get(validation.judged, validation.judged)}, is judged "
                   "by the tolerance test below." if validation.model_errors() and validation.judged is not None else ".")
            )
        errs = validation.model_errors()
        if errs:
            nodes = sum(1 for r in validation.rows if r[2] == "node")
            tol = f"{validation.tolerance:g}"
            own = ROUTING_MODEL.get(cfg.routing, "paper")
            if validation.judged is None:
                judged = (f"`within_tolerance` in validation.csv is empty: **{own}**, the model of `{cfg.routing}` "
                          "routing, was not computed on this network (see \"Loads under congestion\")")
            elif validation.judged != own:
                judged = (f"`within_tolerance` in validation.csv judges **{validation.judged}**: {own}, the model "
                          f"of `{cfg.routing}` routing, has no values (its fixed point found no steady state — saturated or not converged: see "
                          "\"Loads under congestion\"), so the measured-q congestion ξ is judged instead")
            else:
                judged = (f"`within_tolerance` in validation.csv judges **{validation.judged}**, the model of "
                          f"`{cfg.routing}` routing")
            zeros = nodes - errs[0].rows
            left = (f"; {zeros} node row(s) where the simulation counted no visit and every model gives ξ = 0 "
                    "(nodes no trip can pass) are left out" if zeros else "")
            lines += ["", "Node visits against each load model (docs/loads.md, \"Congestion loads\"): mean and "
                      "largest absolute error, the binomial noise of the simulated fractions (mean √(p̂(1−p̂)/n)) "
                      f"beside it, over {errs[0].rows} node row(s){left}. Per row the 95 % interval lies within "
                      f"±{tol} of the model (`validation.tolerance`), wholly outside it (the model is off by more "
                      f"than {tol}) or neither (undecided: too few trips to tell); {judged}.", ""]
            lines += table("| model | mean abs. error | max abs. error | binomial noise | within | outside | undecided |",
                           "|---|---:|---:|---:|---:|---:|---:|",
                           [f"| {e.name} | {e.mae:.4f} | {e.max_error:.4f} | {e.noise:.4f} | {e.within} | "
                            f"{e.outside} | {e.undecided} |" for e in errs], "")
            if any(e.name == "congestion (measured q)" for e in errs):
                lines += ["", "Congestion ξ (measured q) takes its blocking probabilities q from this same run's "
                          "counts (fitted on the simulation it is compared with): it checks the decision rule, it "
                          "does not predict. The prediction made before any simulation is the fixed point "
                          "(`congestion.csv` of `robotraffic loads`)."]
            lines += ["", f"An interval wider than 2 × {validation.tolerance:g} cannot pass the tolerance test: near "
                      f"ξ = 0.5 that takes about {int(round((1.959963984540054 / validation.tolerance) ** 2 * 0.25, -2)):,} "
                      "trips per pair; with fewer, judge the models by their mean error against the noise."]
    if "validation" in figures:
        lines += ["", f"![Validation]({figures['validation']})", "",
                  "*Empirical visit fractions against analytic ξ, 95 % Wilson intervals; points off the "
                  "diagonal are where the simulated traffic departs from the model.*"]
    lines += ["", "Files: `trips.csv`, `occupancy.csv`, `deadlocks.csv`, `validation.csv`, `sim_meta.csv` "
              "(how each replication ended)."]
    return "\n".join(lines)
