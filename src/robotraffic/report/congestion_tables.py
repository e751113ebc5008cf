"""congestion.csv and congestion_pairs.csv (DESIGN §5): the congestion fixed point rendered.

The numbers come from :func:`robotraffic.loads.congestion.predict_congestion` (computed by the
study, before any simulation); this module only arranges them:

* ``xi_paper``: the paper's ξ of ``node_loads.csv`` (demand-weighted); sections: expected passes
  per trip, both directions, as ``edge_loads.csv``'s ``xi``;
* ``xi_shortest``: the shortest way taken when nothing is occupied (q = 0);
* ``xi_congestion``: the fixed point's congestion ξ of the loaded pairs, demand-weighted;
* ``utilisation``: busy fraction per lane/place (sections: the busier direction; nodes without a
  capacity limit: empty);
* ``blocked_probability``: probability that a robot about to enter finds it not free, weighted by
  the turns (arrival arc → section direction) that lead there; nodes: finding the node occupied;
* ``mean_wait``: seconds a robot waits per pass at the end of the section for the place ahead
  (sections, flow-weighted over both directions) or to enter the node (nodes).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..loads.congestion.fluctuation import DERIVATIVE_STEP, FOLD, NEAR_CAPACITY, NO_CAPACITY_ABOVE, SENSITIVITY_STEP
from ..loads.result import section_loads
from ..network import RoadNetwork
from .csvio import write_csv
from .markdown import table

VALIDATED_UTILISATION = 0.5
"""The busiest predicted utilisation up to which docs/loads.md ("Measured") found the fixed point
within its targets (node-visit error ≤ 0.02 and ≤ the paper's / 3, trip time within 5 %): they held
up to a predicted 0.52 on every layout measured and fail beyond on some: a stranger's two-level layout
(a 16 m single-lane bottleneck) at a predicted 0.57 (trip time +19.0 %, node error 0.0134 — 0.032 over
the report's rows), the two-lane halls at 0.71–0.77 (trip time 7–10 % low; −2 % since the eighth
session's coherent fluctuation, docs/loads.md), the warehouse at 0.70 (−7.3 %), a one-lane hall at 0.61
(+12.5 % with the fluctuation, the mean field's fold). Since the sixth session's correlations most layouts hold
to 0.6 (the warehouse at 0.60: 0.012, −4.2 %, where it missed by 7 % before), but not all, so the line stays. Above it a
converged fixed point is outside the validated range and the summary and the terminal say so."""

CONGESTION_COLUMNS = ["element_type", "element", "xi_paper", "xi_shortest", "xi_congestion", "utilisation",
                      "blocked_probability", "mean_wait"]
PAIR_COLUMNS = ["origin", "destination", "kind", "predicted_trip_time", "predicted_wait", "status"]
"""``kind``: ``trip`` (open mode), ``loaded`` or ``empty`` (fleet mode), as in trips.csv; a pair is one row per kind."""


def _weighted(values: np.ndarray, weights: np.ndarray) -> float:
    tot = float(np.sum(weights))
    return float(np.sum(values * weights) / tot) if tot > 0 else math.nan


def congestion_rows(net: RoadNetwork, loads, pred, shortest: tuple) -> list[tuple]:
    """Rows of congestion.csv: nodes, then sections, in network order."""
    share = {(a, b): od.share for od in loads.per_od for a, b in [(od.origin, od.destination)]}
    node_c = np.zeros(net.n_nodes)
    arc_c = np.zeros(net.n_arcs)
    seen = set()
    for od, kind in zip(pred.per_od, pred.kinds):
        key = (od.origin, od.destination)
        if kind == "empty" or key in seen or key not in share:
            continue
        seen.add(key)
        node_c += share[key] * od.node_xi
        arc_c += share[key] * od.arc_traversals
    lam = np.asarray(pred.terms.get("lam_arc", np.zeros(net.n_arcs)), dtype=float)
    qx = np.asarray(pred.terms.get("qx", np.full(net.n_arcs, np.nan)), dtype=float)
    turn = pred.terms.get("turn", {})
    into_q = np.zeros(net.n_arcs)
    into_w = np.zeros(net.n_arcs)
    for (b, a), flow in turn.items():
        into_q[a] += flow * pred.q[b + 1, a]
        into_w[a] += flow
    rows = []
    head = np.asarray(net.head)
    for i, nid in enumerate(net.node_ids):
        inc = np.flatnonzero(head == i)
        util = pred.node_utilisation[i]
        rows.append(("node", nid, float(loads.node_xi[i]), float(shortest[0][i]), float(node_c[i]),
                     float(util) if np.isfinite(util) else math.nan,
                     _weighted(qx[inc], lam[inc]) if np.isfinite(util) else math.nan,
                     _weighted(pred.node_wait[inc], lam[inc])))
    pf, pb = section_loads(net, loads.arc_traversals)
    sf, sb = section_loads(net, shortest[1])
    cf, cb = section_loads(net, arc_c)
    for k, sec in enumerate(net.sections):
        arcs = np.flatnonzero(np.asarray(net.arc_section) == k)
        rows.append(("section", sec.id, float(pf[k] + pb[k]), float(sf[k] + sb[k]), float(cf[k] + cb[k]),
                     float(np.nanmax(pred.arc_utilisation[arcs])) if len(arcs) else math.nan,
                     float(into_q[arcs].sum() / into_w[arcs].sum()) if into_w[arcs].sum() > 0 else math.nan,
                     _weighted(pred.node_wait[arcs], lam[arcs])))
    return rows


def pair_rows(pred) -> list[tuple]:
    """Rows of congestion_pairs.csv (:data:`PAIR_COLUMNS`): the loaded pairs (fleet mode: then the empty
    trips' pairs), one row per (origin, destination, kind); ``status`` is the fixed point's status."""
    out, seen = [], set()
    for i, (od, kind) in enumerate(zip(pred.per_od, pred.kinds)):
        key = (od.origin, od.destination, kind)
        if key in seen:
            continue
        seen.add(key)
        out.append((od.origin, od.destination, kind, float(pred.trip_time[i]), float(pred.trip_wait[i]), pred.status))
    return out


def rate_unit(pred) -> str:
    """The unit of ``pred.arrival_rate``: ``tasks/s`` in fleet mode (its pairs are ``loaded`` and ``empty``),
    ``trips/s`` in open mode; singular at a rate of exactly 1."""
    unit = "tasks/s" if "loaded" in pred.kinds else "trips/s"
    return unit.replace("s/s", "/s") if getattr(pred, "arrival_rate", None) == 1 else unit


OPEN_SATURATED = ("the fixed point's utilisations in heavy traffic are off by a fifth or more either way "
                  "(docs/loads.md, \"Where it breaks\"), so this says the traffic is heavy for this layout as "
                  "routed, not for certain that the network cannot carry it: simulate it (`robotraffic run`) to know")
"""What a saturated fixed point means in open mode (and in fleet mode without a backlog) before a simulation."""

SIM_CARRIED = ("the simulation of this run delivered the traffic offered after its warm-up and its queues did not "
               "grow steadily, so the model failed first, not the network: the simulation is the reference (its "
               "waits and queues say how close to its limit the network runs)")
"""What a saturated fixed point means when the run's own simulation delivered the traffic offered."""


def write_congestion_csvs(folder: Path, rows: list[tuple], pairs: list[tuple]) -> None:
    """congestion.csv (:func:`congestion_rows`) and congestion_pairs.csv (:func:`pair_rows`)."""
    write_csv(folder / "congestion.csv", CONGESTION_COLUMNS, rows)
    write_csv(folder / "congestion_pairs.csv", PAIR_COLUMNS, pairs)


CONGESTION_ROUTING = "shortest-unless-occupied"
"""The routing the congestion model describes."""


def utilisation_text(u: float) -> str:
    """A busiest utilisation in two decimals, or as many more as it takes not to round it onto the other side of
    :data:`VALIDATED_UTILISATION` or of 1 (0.5004 read "0.50 … That is above 0.5")."""
    for d in range(2, 7):
        text = f"{u:.{d}f}"
        r = float(text)
        if (u > VALIDATED_UTILISATION) == (r > VALIDATED_UTILISATION) and (u >= 1) == (r >= 1):
            return text
    return f"{u:.6g}"


def outside_validated(pred) -> bool:
    """A converged fixed point whose busiest utilisation exceeds :data:`VALIDATED_UTILISATION`."""
    return pred is not None and pred.status == "converged" and pred.max_utilisation > VALIDATED_UTILISATION


BACKLOG_SATURATED = ("with a backlog the robots set the traffic themselves (the rate is the fleet size over the "
                     "predicted task cycle), so this says the model's waits diverged there, not that the fleet "
                     "cannot work: the simulation is the reference")
"""What a saturated fixed point means in fleet mode with a backlog."""


SIM_FROZE = ("the simulation of this run was halted by a freeze (see the warnings), so it cannot tell whether the "
             "network carries this traffic")
"""What a saturated fixed point means when the run's own simulation froze."""

SIM_STARVED = ("the simulation of this run delivered most of the traffic offered, but robots waited a stall_timeout "
               "or longer while the traffic around them moved (see the warnings): the network serves it unevenly, "
               "near its limit there, so neither the model nor the simulation's means tell the whole story")
"""What a saturated fixed point means when the run's own simulation delivered the traffic but starved robots."""


FLEET_MODEL = (" In fleet mode the fixed point adds the empty trips (the idle robot nearest the task's origin, or the "
               "one that frees first, as the simulation dispatches) and the dwell to the tasks; docs/loads.md's "
               "tables measure it in open mode, so read its fleet-mode figures as less certain.")
"""What the fleet-mode fixed point is and is not validated for."""

FLEET_SHORT = (" — with this fleet: the shortfall may be the robots, not the network (`fleet-size` tells whether "
               "more robots carry the rate)")
"""Fleet mode: a simulation that served too few tasks may lack robots, which the fixed point does not model."""


def _rate_words(pred) -> str:
    """The rate a fixed point was computed at, in words: the rate; in fleet mode with a fleet too small for the
    tasks offered, the rate it serves of those offered — unless the fixed point saturated, when no served rate
    is known and the offered one is said."""
    terms = getattr(pred, "terms", {}) or {}
    if terms.get("fleet_capped"):
        if pred.status == "saturated":
            return f"the {terms['offered_rate']:.3g} {rate_unit(pred)} offered"
        return f"{pred.arrival_rate:.3g} {rate_unit(pred)} (what the fleet serves of the {terms['offered_rate']:.3g} offered)"
    return f"{pred.arrival_rate:.3g} {rate_unit(pred)}"


def _after_saturation(carried: bool | str | None, fleet: bool) -> str:
    """What a saturated fixed point means: before a simulation (``carried`` None) and beside the run's own
    simulation — which delivered the traffic (True), froze ("froze"), delivered it with robots starved
    ("starved") or saturated too (False)."""
    if carried is None:
        return OPEN_SATURATED
    if carried == "froze":
        return SIM_FROZE
    if carried == "starved":
        return SIM_STARVED
    return SIM_CARRIED if carried else "the simulation saturates as well" + (FLEET_SHORT if fleet else "")


def congestion_warning(pred, routing: str | None = None, backlog: bool = False,
                       carried: bool | str | None = None, fleet: bool = False) -> str | None:
    """One sentence when the fixed point cannot be read as a steady state — saturated (with the
    places), not converged, or converged outside the validated range — else None. ``routing``: the
    scenario's; another than shortest-unless-occupied is named (the model does not describe it).
    ``backlog``: fleet mode with a backlog, where a saturated fixed point is the model's failure
    (:data:`BACKLOG_SATURATED`), not an offered rate the fleet cannot serve. ``carried``: whether the run's
    own simulation delivered what was offered (None: no simulation, as in ``loads``; ``"froze"``: a freeze
    halted it, :data:`SIM_FROZE`); a saturated fixed point then says the model failed (:data:`SIM_CARRIED`)
    or, without a simulation, what it may mean (:data:`OPEN_SATURATED`)."""
    if pred is None:
        return None
    other = (f" (for {CONGESTION_ROUTING} routing, which this scenario's `{routing}` routing is not)"
             if routing is not None and routing != CONGESTION_ROUTING else "")
    if pred.status == "saturated":
        places = ", ".join(pred.saturated[:5]) + (", ..." if len(pred.saturated) > 5 else "")
        if backlog:
            return (f"the congestion fixed point found no steady state{other}: at the fleet's own task rate "
                    f"({pred.arrival_rate:.3g} {rate_unit(pred)}) a utilisation reached 1 "
                    f"({places or 'see congestion.csv'}); {BACKLOG_SATURATED}")
        return (f"the congestion fixed point is saturated at {_rate_words(pred)}{other}: a utilisation "
                f"reached 1 in its iterates ({places or 'see congestion.csv'}); " + _after_saturation(carried, fleet))
    if pred.status != "converged":
        return f"the congestion fixed point is {pred.status}{other}: read its figures as rough"
    if outside_validated(pred):
        return (f"the congestion fixed point converged{other} at a busiest utilisation of "
                f"{utilisation_text(pred.max_utilisation)}, "
                f"outside the range docs/loads.md validates (up to {VALIDATED_UTILISATION:g}): beyond it the fixed "
                "point's trip times have come out 10 % or more off either way on some layouts — several times too "
                "short where the fleet saturates at a lower rate than the model does — and its utilisations off by "
                "a fifth or more, so read its loads and trip times as rough and simulate to know")
    return None


def trip_weights(pred) -> tuple[list[int], np.ndarray]:
    """The entries of ``pred`` the summary's per-trip means are over (every pair but fleet mode's empty trips) and
    their weights, the pairs' rates over their sum (trips/s or tasks/s): a mean over them is the mean per trip the
    traffic offered drives, as the simulation's mean trip time is (an unweighted mean over the pairs is not, where
    the demand's shares differ)."""
    keep = [i for i, k in enumerate(pred.kinds) if k != "empty"]
    rates = getattr(pred, "rates", None)
    w = np.asarray([float(rates[i]) for i in keep] if rates is not None else np.ones(len(keep)), dtype=float)
    if not len(w) or w.sum() <= 0:
        w = np.ones(len(keep))
    return keep, w / max(w.sum(), 1e-300)


def per_trip(pred, values) -> float:
    """The per-trip mean of per-entry ``values`` (seconds) over :func:`trip_weights`."""
    keep, w = trip_weights(pred)
    return float(np.dot(w, np.asarray(values, dtype=float)[keep])) if keep else 0.0


def fluctuation_text(pred) -> str:
    """A sentence on the trip times' average over the fleet's coherent fluctuation (``pred.fluctuation``,
    :mod:`robotraffic.loads.congestion.fluctuation`), or "" when it was not looked at or is negligible."""
    info = getattr(pred, "fluctuation", None) or {}
    mean_field = getattr(pred, "fluctuation_mean_field", None)
    if info.get("applied") and mean_field is not None:
        # the same mean per trip as the sentence before it
        mf = per_trip(pred, mean_field[0])
        more = per_trip(pred, pred.trip_time) / mf - 1
        text = (f" They are averaged over the slow swings of the number of robots under way (the fleet as a whole "
                f"speeding up and slowing down, σ {math.sqrt(info['variance']):.1f} robots around "
                f"{info['mean_n']:.1f}, a spread no single queue's formula contains; docs/loads.md, \"The fleet's "
                f"size fluctuates coherently\"): the fixed point at the mean load alone gives "
                f"{mf:.1f} s (these are {abs(more):.1%} "
                f"{'longer' if more >= 0 else 'shorter'}).")
        if info.get("beyond", 0.0) >= 0.01:
            lo, hi = info.get("sensitivity") or (None, None)
            step = f"{SENSITIVITY_STEP:.0%}"
            around = ""
            if lo is not None:
                around = (f": at {step} less traffic the same model gives {per_trip(pred, lo):.1f} s, at {step} more "
                          + (f"{per_trip(pred, hi):.1f} s" if hi is not None else "no steady state (past the capacity)"))
            text += (f" For {info['beyond']:.0%} of the time the fleet is then at the network's capacity as the fixed "
                     f"point's expansion around this rate puts it ({info['capacity']:.3g} {rate_unit(pred)}, "
                     f"{info['capacity'] / pred.arrival_rate - 1:.1%} above this rate), robots queueing beyond it, so "
                     "the trip times hang on that margin, and the fixed point's capacity can be off either way, by a "
                     "few per cent on two-lane layouts and far more on single-lane ones" + around + ".")
        return text
    if info.get("reason") == NEAR_CAPACITY:
        where = " and ".join(info.get("failed") or ["more"])
        return (f" The fixed point stops converging at {DERIVATIVE_STEP:.0%} {where} traffic than this: the network is "
                "close to its capacity as the model finds it (the fleet's may be lower), the slow swings of the "
                "number of robots under way cannot be averaged over, and these trip times, the mean load's alone, "
                "can be far too short — simulate to know.")
    if info.get("reason") == FOLD:
        return (f" The fixed point's response to {DERIVATIVE_STEP:.0%} more or less traffic puts the network's capacity "
                f"at {info['capacity']:.3g} {rate_unit(pred)}, {info['capacity'] / pred.arrival_rate - 1:.1%} above this "
                f"rate, although no place would be busier than {info['utilisation_at_capacity']:.2f} there: a fold of "
                "the model, not a place filling up (at a capacity some place is full), so these trip times are the "
                "mean load's, not averaged over the slow swings of the number of robots under way: averaged, they "
                "would hang on a capacity that is not there.")
    if info.get("reason") == NO_CAPACITY_ABOVE:
        return (f" The fixed point's response to {DERIVATIVE_STEP:.0%} more or less traffic puts the network's capacity "
                f"at {info['capacity']:.3g} {rate_unit(pred)}, not above this rate: the slow swings of the number of "
                "robots under way cannot be averaged over, and these trip times, the mean load's alone, can be far "
                "too short — simulate to know.")
    return ""


def wait_parts(pred) -> dict:
    """Where a trip's predicted wait is spent, seconds, the mean per trip (:func:`trip_weights`: the pairs weighted
    by their rates; fleet mode's empty trips left out), as the summary's mean trip time: ``origin`` at the origin until the first section is
    free (the all-occupied wait there), ``ahead`` at sections' ends for the crossing ahead (Σ traversals × node
    wait), ``way_on`` at decisions where every way on was not free (occupied or refused), ``overlap`` the part of
    those two that overlaps on sections of several lanes (Σ traversals × the spill-back overlap: a robot waiting to
    enter while the queue ahead moves on), ``fleet`` what the fleet's coherent fluctuation adds (the averaged trip
    times less the mean field's; 0 without it) and ``total``, the mean of ``trip_wait`` = origin + ahead + way_on
    − overlap + fleet."""
    keep, weights = trip_weights(pred)
    absorbed = (getattr(pred, "terms", None) or {}).get("absorbed")
    absorbed = np.zeros(len(pred.node_wait)) if absorbed is None else np.asarray(absorbed, dtype=float)
    origin = ahead = way_on = overlap = 0.0
    for i, share in zip(keep, weights):
        od = pred.per_od[i]
        origin += share * float(od.waits.get(-1, (0.0, 0.0))[1])
        way_on += share * float(sum(w for b, (_c, w) in od.waits.items() if b >= 0))
        ahead += share * float(np.dot(od.arc_traversals, pred.node_wait))
        overlap += share * float(np.dot(od.arc_traversals, absorbed))
    total = per_trip(pred, pred.trip_wait)
    parts = {"origin": origin, "ahead": ahead, "way_on": way_on, "overlap": overlap}
    own = parts["origin"] + parts["ahead"] + parts["way_on"] - parts["overlap"]
    parts["fleet"] = total - own if getattr(pred, "fluctuation_mean_field", None) is not None else 0.0
    parts["total"] = total
    return parts


def wait_text(pred, noun: str = "trip") -> str:
    """The summary's sentence on where the predicted wait of a trip is spent (:func:`wait_parts`; two decimals
    below one second, so that small parts still add up to the total as printed, near enough)."""
    w = wait_parts(pred)
    if w["total"] <= 0:
        return ""
    d = 2 if w["total"] < 1 else 1

    def s(x: float) -> str:
        return f"{x:.{d}f} s"

    overlap = (f", less {s(w['overlap'])} where the two overlap (a robot waiting to enter a section of several "
               "lanes while the queue ahead of it moves on)") if w["overlap"] >= 0.05 else ""
    fleet = f"; the fleet's fluctuation adds {s(w['fleet'])}" if w["fleet"] else ""
    return (f" Of a {noun}'s time, {s(w['total'])} on average is waiting: {s(w['origin'])} at its origin for the "
            f"first section, {s(w['ahead'])} at sections' ends for the crossing ahead and {s(w['way_on'])} at "
            "crossings where no next section was free ("
            + ("occupied, or refused by the deadlock avoidance" if "refusal" in (getattr(pred, "terms", None) or {})
               else "all occupied") + f"), waiting for one{overlap}{fleet} (waits per trip; the table's are per pass "
            "of a section).")


def simulated_pair_times(net: RoadNetwork, runs) -> dict:
    """(origin id, destination id, kind) → (mean trip time, mean wait, trips), seconds, over the completed trips
    of the runs that appeared after their warm-up (fleet mode's empty trips left out)."""
    acc: dict = {}
    for res in runs:
        for r in res.completed():
            if r.depart < res.warmup or r.kind == "empty":
                continue
            a = acc.setdefault((net.node_ids[r.origin], net.node_ids[r.destination], r.kind), [0.0, 0.0, 0])
            a[0] += r.arrive - r.depart
            a[1] += r.wait
            a[2] += 1
    return {k: (t / n, w / n, n) for k, (t, w, n) in acc.items()}


def simulated_text(pairs: list[tuple], simulated: dict | None) -> str:
    """The summary's sentence setting the predicted trip time and wait beside the run's own simulation, both per
    trip over the trips the simulation completed after its warm-up: the simulated mean Σ n_p t_p / Σ n_p and the
    prediction's for the same trips Σ n_p T_p / Σ n_p (n_p the pair's completed trips, t_p their mean, T_p its
    predicted trip time), so that the demand the run happened to draw weighs both alike."""
    if not simulated:
        return ""
    both = [(p[3], p[4], simulated[(p[0], p[1], p[2])]) for p in pairs if (p[0], p[1], p[2]) in simulated]
    if not both:
        return ""
    n = np.asarray([b[2][2] for b in both], dtype=float)
    t_fp, w_fp = (float(np.dot(n, [b[k] for b in both]) / n.sum()) for k in (0, 1))
    t_sim, w_sim = (float(np.dot(n, [b[2][k] for b in both]) / n.sum()) for k in (0, 1))
    trips = int(n.sum())
    return (f" This run's simulation, over the {len(both)} pairs it completed trips of ({trips} trips after the "
            f"warm-up): {t_sim:.1f} s a trip, {w_sim:.1f} s of it waiting, against {t_fp:.1f} s and {w_fp:.1f} s "
            f"predicted for the same trips (the prediction {t_fp / t_sim - 1:+.1%}).")


def congestion_markdown(pred, rows: list[tuple], pairs: list[tuple], note: str | None,
                        routing: str | None = None, backlog: bool = False,
                        carried: bool | str | None = None, simulated: dict | None = None) -> str:
    """The summary's "Loads under congestion" part, from the rows of the two CSVs (``routing``: the
    scenario's simulation routing; under another than shortest-unless-occupied the part says so;
    ``carried``: as :func:`congestion_warning`'s, None without a simulation; ``simulated``: the run's own trip
    times per pair, :func:`simulated_pair_times`, set beside the predicted ones)."""
    lines = ["## Loads under congestion (predicted, before any simulation)", ""]
    if pred is None:
        lines += [f"The congestion fixed point was {note or 'not computed'}.", ""]
        return "\n".join(lines)
    it = f"after {pred.iterations} iterations"
    sat_places = ", ".join(pred.saturated[:5]) or "see congestion.csv"
    verdict = {"converged": f"{getattr(pred, 'status_text', 'converged')} {it}",
               "saturated": f"is **saturated** {it}: a utilisation reached 1 ({sat_places}); the figures below "
               "are the last iterate, not a steady state — " + (BACKLOG_SATURATED if backlog else
                                                                 _after_saturation(carried, "loaded" in pred.kinds)),
               "not converged": f"did **not converge** within its {pred.iterations} iterations: read the figures "
               "as rough"}
    status = verdict.get(pred.status, f"{pred.status} {it}")
    if outside_validated(pred):
        status = f"converged {it}, but **outside the validated range**"
    if routing is not None and routing != CONGESTION_ROUTING:
        lines += [f"The congestion model predicts **{CONGESTION_ROUTING}** routing, which this scenario does not use "
                  f"(its routing is `{routing}`): the figures below say what that routing would give at "
                  f"{_rate_words(pred)}, for comparison, not what this fleet does. The fixed point "
                  f"(docs/loads.md, \"Congestion loads\") {status}; busiest "
                  f"utilisation {utilisation_text(pred.max_utilisation)}.", ""]
    else:
        lines += [f"Shortest-unless-occupied routing at {_rate_words(pred)}: the fixed point "
                  f"(docs/loads.md, \"Congestion loads\") {status}; busiest utilisation "
                  + ("in its last iterate " if pred.status == "saturated" else "") + f"{utilisation_text(pred.max_utilisation)}.",
                  ""]
    if any(k != "trip" for k in getattr(pred, "kinds", [])):  # fleet mode: loaded and empty trips
        lines[-2] += FLEET_MODEL
        terms = getattr(pred, "terms", {}) or {}
        if not backlog and terms.get("fleet_capped") and pred.status == "saturated":
            lines[-2] += (f" The fleet cannot serve all of the {terms['offered_rate']:.3g} tasks/s offered by the "
                          "fixed point's account, and with no steady state it cannot say how many it serves.")
        elif not backlog and terms.get("fleet_capped"):
            lines[-2] += (f" The fleet is too small for the {terms['offered_rate']:.3g} tasks/s offered: it serves about "
                          f"{pred.arrival_rate:.3g} of them (robots over the mean task cycle, back to back — the "
                          "others queue), and the figures are those of the tasks served.")
    if outside_validated(pred):
        lines[-2] += (f" That is above {VALIDATED_UTILISATION:g}, the busiest utilisation up to which docs/loads.md "
                      "(\"Measured\") found the fixed point within its targets on every layout measured; beyond it "
                      "its trip times have come out within 3 % on some layouts and 10 % or more off either way on "
                      "others — several times too short where the fleet saturates at a lower rate than the model "
                      "does — and its utilisations off by a fifth or more either way, so read the figures below as "
                      "rough and simulate to know.")
    busiest = sorted((r for r in rows if r[0] == "section" and np.isfinite(r[5])), key=lambda r: -r[5])[:5]
    lines += table("| section | ξ paper | ξ shortest | ξ congestion | utilisation | P(found occupied) | wait [s] |",
                   "|---|---:|---:|---:|---:|---:|---:|",
                   [f"| {r[1]} | {r[2]:.3f} | {r[3]:.3f} | {r[4]:.3f} | {r[5]:.2f} | {r[6]:.3f} | {r[7]:.2f} |"
                    for r in busiest], "No section carries traffic.")
    if busiest:
        lines += ["", "Utilisation: robots per lane in the busier direction (on a single-lane section both directions "
                  "together; the simulation's \"Busiest places\" "
                  "divides a section's robots by its lanes summed over both directions, so there a two-way section "
                  "of several lanes reads lower" + ("; in a saturated fixed point's last iterate above 1: more is "
                                                    "offered than the section can carry" if pred.status == "saturated"
                                                    else "") + "); P(found occupied): the chance that a robot bound for "
                  "the section finds it not free; wait: seconds per pass a robot waits at the section's end for the "
                  "crossing ahead. A robot that finds its next section not free takes another free one or waits, at "
                  "the end of the section it is on, for one of them to free — that wait is not in this column (the "
                  "wait per trip below gives it)."]
    if pairs and pred.status == "converged":
        tt = np.array([p[3] for p in pairs if p[2] != "empty"])
        which = "loaded trips" if any(p[2] == "loaded" for p in pairs) else "trips"
        lines += ["", f"Predicted mean trip time of the {which}: {per_trip(pred, pred.trip_time):.1f} s (per trip, "
                  f"the pairs weighted by their demand; by pair from {tt.min():.1f} to "
                  f"{tt.max():.1f} s)." if len(tt) else ""]
        if len(tt):
            lines[-1] += (fluctuation_text(pred) + wait_text(pred, "loaded trip" if which == "loaded trips" else "trip")
                          + simulated_text([p for p in pairs if p[2] != "empty"], simulated))
    elif pairs:
        lines += ["", f"No trip time is predicted: the fixed point {pred.status} (`congestion_pairs.csv` keeps the "
                  "last iterate's, with that status in every row; `congestion.csv` holds the last iterate too)."]
    lines += ["", "Files: `congestion.csv` (every node and section), `congestion_pairs.csv` (predicted trip time "
              "and wait per pair)."]
    return "\n".join(lines)
