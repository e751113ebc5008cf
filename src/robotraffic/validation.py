"""Empirical loads of the simulation against the analytic ξ (DESIGN §5 ``validation.csv``).

For every origin-destination pair with at least ``min_trips`` completed trips after the
warm-up (in fleet mode the empty trips' pairs too, each with its own analytic ξ), and for
every node (origin and destination excepted: they are visited by definition) and road
section, the empirical fraction k/n of trips that visited it is compared with the analytic
ξ of the scenario's rule:

* a 95 % Wilson score interval for the fraction,
    (p̂ + z²/2n ± z √(p̂(1-p̂)/n + z²/4n²)) / (1 + z²/n),  z = 1.96;
* an exact two-sided binomial p-value of k successes in n trials with probability ξ;
* ``agree``: the Holm-adjusted p-value over all rows is at least 0.05, so the overall
  verdict "agrees" (every row agrees) has family-wise error 5 %.

A section's analytic ξ is its expected passes per trip, which is the probability of use under
the simple rules; under the memoryless rules it can exceed the probability.

The table is built column by column (:func:`validation_table`): one array per column over all
rows, so a model's column (another analytic ξ, its interval or verdict) is one more array. The
p-values are computed for all rows at once (:func:`binomial_p_values`), the same numbers as
``scipy.stats.binomtest`` row by row.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .loads.congestion.measured import structural_zeros
from .loads.result import LoadsResult, ODLoads, section_loads
from .network import RoadNetwork
from .scenario import Scenario
from .sim.engine import SimResult

__all__ = ["within_tolerance", "judged_model", "ModelError", "TOLERANCE_VERDICTS", "wilson_interval",
           "wilson_intervals", "binomial_p_value", "binomial_p_values", "holm_adjust", "validate",
           "validation_table", "Validation", "VALIDATION_COLUMNS"]

VALIDATION_COLUMNS = [
    "origin", "destination", "element_type", "element", "xi_analytic", "xi_empirical", "trips",
    "ci_low", "ci_high", "p_value", "agree",
    "xi_shortest", "xi_congestion", "xi_congestion_measured", "within_tolerance",
]
MODEL_COLUMNS = {"paper": "xi_analytic", "shortest": "xi_shortest", "congestion": "xi_congestion",
                 "congestion (measured q)": "xi_congestion_measured"}
"""The load models compared with the simulation, by name, and their validation.csv column."""
ROUTING_MODEL = {"statistical": "paper", "shortest": "shortest", "shortest-unless-occupied": "congestion"}
"""The model whose ξ describes each routing; ``within_tolerance`` judges it (:func:`judged_model`)."""


TOLERANCE_VERDICTS = ("true", "false", "undecided")
"""The values of ``within_tolerance`` (empty where the judged model has no ξ)."""


def within_tolerance(ci_low: np.ndarray, ci_high: np.ndarray, xi: np.ndarray, tol: float) -> np.ndarray:
    """Equivalence verdict per row, three-valued, from the 95 % interval [lo, hi] of the simulated fraction:

    * ``"true"``: [lo, hi] ⊆ [ξ − tol, ξ + tol] — the model is within the tolerance (the two one-sided
      tests at 2.5 % each, in interval form);
    * ``"false"``: hi < ξ − tol or lo > ξ + tol — the interval lies wholly outside the margin, the model
      is off by more than the tolerance;
    * ``"undecided"``: neither (the interval overlaps the margin's edge: too few trips to tell);
    * ``""`` where ξ is NaN (no value to judge against).

    Returns an object array of these strings.
    """
    xi = np.asarray(xi, dtype=float)
    lo, hi = np.asarray(ci_low, dtype=float), np.asarray(ci_high, dtype=float)
    out = np.full(len(xi), "undecided", dtype=object)
    with np.errstate(invalid="ignore"):
        out[(lo >= xi - tol) & (hi <= xi + tol)] = "true"
        out[(hi < xi - tol) | (lo > xi + tol)] = "false"
    out[~np.isfinite(xi)] = ""
    return out


def wilson_interval(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion k/n."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return max(0.0, centre - half), min(1.0, centre + half)


def wilson_intervals(k: np.ndarray, n: np.ndarray, z: float = 1.959963984540054) -> tuple[np.ndarray, np.ndarray]:
    """:func:`wilson_interval` for arrays (the same operations, so the same numbers); n > 0."""
    k = np.asarray(k, dtype=float)
    n = np.asarray(n, dtype=float)
    p = k / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return np.maximum(0.0, centre - half), np.minimum(1.0, centre + half)


def binomial_p_value(k: int, n: int, p: float) -> float:
    """Exact two-sided binomial test of k successes in n trials with success probability p
    (``scipy.stats.binomtest``; :func:`binomial_p_values` is the vectorised form)."""
    from scipy.stats import binomtest

    p = min(max(p, 0.0), 1.0)
    if p <= 0.0:
        return 1.0 if k == 0 else 0.0
    if p >= 1.0:
        return 1.0 if k == n else 0.0
    return float(binomtest(int(k), int(n), p).pvalue)


def _search(sign: float, n: np.ndarray, p: np.ndarray, d: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Vectorised ``_binary_search_for_binom_tst`` of scipy: per row the i in [lo, hi] with
    a(i) <= d < a(i+1), a(x) = sign · pmf(x; n, p) ascending on the searched side of the mode."""
    from scipy.stats import binom

    lo, hi = lo.astype(float), hi.astype(float)
    found = np.full(len(d), np.nan)
    active = lo < hi
    while active.any():
        i = np.flatnonzero(active)
        mid = lo[i] + (hi[i] - lo[i]) // 2
        val = sign * binom.pmf(mid, n[i], p[i])
        below, above = val < d[i], val > d[i]
        lo[i[below]] = mid[below] + 1
        hi[i[above]] = mid[above] - 1
        hit = ~below & ~above
        found[i[hit]] = mid[hit]
        active[i[hit]] = False
        active[i] &= lo[i] < hi[i]
    rest = np.isnan(found)
    if rest.any():
        j = np.flatnonzero(rest)
        ok = sign * binom.pmf(lo[j], n[j], p[j]) <= d[j]
        found[j] = np.where(ok, lo[j], lo[j] - 1)
    return found


def binomial_p_values(k, n, p) -> np.ndarray:
    """Exact two-sided binomial p-values of k successes in n trials, probability p, for arrays.

    The algorithm of ``scipy.stats.binomtest`` (two-sided: the probability of every outcome at
    most as likely as k, with relative tolerance 1e-7), run on all rows at once: with
    d = pmf(k), for k < np the tail beyond the mode is found by binary search on pmf and
    p = cdf(k) + sf(n − y); for k > np, p = cdf(y − 1) + sf(k − 1); p = 1 for k = np; capped at 1.
    p ≤ 0 or ≥ 1 gives 1 where k is the only possible outcome (0 or n), else 0.

    >>> from scipy.stats import binomtest
    >>> float(binomial_p_values([3], [40], [0.2])[0]) == binomtest(3, 40, 0.2).pvalue
    True
    """
    from scipy.stats import binom

    k = np.asarray(k, dtype=np.int64)
    n = np.asarray(n, dtype=np.int64)
    p = np.clip(np.asarray(p, dtype=float), 0.0, 1.0)
    out = np.empty(len(k))
    zero, one = p <= 0.0, p >= 1.0
    out[zero] = np.where(k[zero] == 0, 1.0, 0.0)
    out[one] = np.where(k[one] == n[one], 1.0, 0.0)
    inner = ~zero & ~one
    out[inner & (n == 0)] = 1.0  # no trial: no evidence
    inner &= n > 0
    rerr = 1 + 1e-7
    kf, nf = k.astype(float), n.astype(float)
    mean = p * nf
    out[inner & (kf == mean)] = 1.0
    low = np.flatnonzero(inner & (kf < mean))
    if len(low):
        kk, nn, pp = kf[low], nf[low], p[low]
        d = binom.pmf(kk, nn, pp)
        ix = _search(-1.0, nn, pp, -d * rerr, np.ceil(pp * nn), nn)
        y = nn - ix + (d * rerr == binom.pmf(ix, nn, pp)).astype(float)
        out[low] = np.minimum(1.0, binom.cdf(kk, nn, pp) + binom.sf(nn - y, nn, pp))
    high = np.flatnonzero(inner & (kf > mean))
    if len(high):
        kk, nn, pp = kf[high], nf[high], p[high]
        d = binom.pmf(kk, nn, pp)
        ix = _search(1.0, nn, pp, d * rerr, np.zeros(len(high)), np.floor(pp * nn))
        y = ix + 1
        out[high] = np.minimum(1.0, binom.cdf(y - 1, nn, pp) + binom.sf(kk - 1, nn, pp))
    return out


def holm_adjust(p: np.ndarray) -> np.ndarray:
    """Holm step-down adjusted p-values."""
    m = len(p)
    if m == 0:
        return p
    order = np.argsort(p, kind="stable")
    adj = np.empty(m)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p[i]))
        adj[i] = running
    return adj


class ModelError(NamedTuple):
    """One load model against the simulation over the compared node rows (:meth:`Validation.model_errors`)."""

    name: str
    mae: float  # mean |ξ − k/n|
    max_error: float  # largest |ξ − k/n|
    noise: float  # mean binomial standard error √(p̂(1−p̂)/n) of the rows
    rows: int  # node rows compared (structural zeros left out)
    within: int  # rows within_tolerance "true"
    outside: int  # "false": the interval wholly outside [ξ − tol, ξ + tol]
    undecided: int  # neither


@dataclass
class Validation:
    """``rows``: the rows of ``validation.csv`` (tuples in :data:`VALIDATION_COLUMNS` order); ``table``: the
    same as one array per column (:func:`validation_table`), where a model adds its column."""

    rows: list[tuple]
    verdict: str  # "agrees", "departs" or "not enough trips"
    pairs: int
    disagreeing: int
    min_trips: int
    table: dict | None = None
    tolerance: float = 0.02
    judged: str | None = "paper"  # the model within_tolerance judges (ROUTING_MODEL); None: no model had values

    def frame(self):
        """``validation.csv`` as a pandas DataFrame, one row per pair and element, columns
        :data:`VALIDATION_COLUMNS` (the models not computed empty: NaN).

        Examples
        --------
        >>> from robotraffic import RoadNetwork, analytic_loads, load_scenario, simulate, validate
        >>> sc = load_scenario("scenarios/paper-four-docks.yaml")                       # doctest: +SKIP
        >>> net = RoadNetwork(sc)                                                         # doctest: +SKIP
        >>> v = validate(sc, net, simulate(sc, net), analytic_loads(sc, net))            # doctest: +SKIP
        >>> v.frame().query("element_type == 'node'")                                   # doctest: +SKIP
        """
        import pandas as pd

        return pd.DataFrame([list(r) + [None] * (len(VALIDATION_COLUMNS) - len(r)) for r in self.rows],
                            columns=VALIDATION_COLUMNS)

    def compared_nodes(self) -> np.ndarray:
        """Mask over the table's rows: the node rows the per-model errors average over — every node row
        except the structural zeros, where the simulated count is 0 and every model present (a value in
        every node row) has ξ = 0 (nodes no trip can pass, e.g. an unused spur; the same rule as
        ``figures/congestion_nodes.png``). The rule does not depend on which model is judged, so every
        model is averaged over the same rows."""
        t = self.table
        if t is None or not len(t["trips"]):
            return np.zeros(0, dtype=bool)
        node = np.array([e == "node" for e in t["element_type"]], dtype=bool)
        present = [np.asarray(t[col], dtype=float) for col in MODEL_COLUMNS.values()]
        present = [xi for xi in present if node.any() and np.isfinite(xi[node]).all()]
        return node & ~structural_zeros(np.asarray(t["xi_empirical"], dtype=float), present)

    def model_errors(self) -> list[ModelError]:
        """Per model with a value in every compared row: mean and max |ξ − simulated|, the mean binomial
        noise √(p̂(1−p̂)/n), the rows compared (:meth:`compared_nodes`: node rows without the structural
        zeros) and how many of them are within / outside the tolerance or undecided
        (:func:`within_tolerance`)."""
        t = self.table
        if t is None or not len(t["trips"]):
            return []
        keep = self.compared_nodes()
        emp = np.asarray(t["xi_empirical"], dtype=float)[keep]
        n = np.asarray(t["trips"], dtype=float)[keep]
        noise = float(np.mean(np.sqrt(emp * (1 - emp) / n))) if len(n) else math.nan
        lo, hi = np.asarray(t["ci_low"])[keep], np.asarray(t["ci_high"])[keep]
        out = []
        for name, col in MODEL_COLUMNS.items():
            xi = np.asarray(t[col], dtype=float)[keep]
            if not len(xi) or not np.isfinite(xi).all():
                continue
            err = np.abs(xi - emp)
            verdict = within_tolerance(lo, hi, xi, self.tolerance)
            out.append(ModelError(name, float(err.mean()), float(err.max()), noise, len(xi),
                                  *(int(np.count_nonzero(verdict == v)) for v in TOLERANCE_VERDICTS)))
        return out


def judged_model(routing: str, table: dict) -> str | None:
    """The model ``within_tolerance`` judges: the routing's model (:data:`ROUTING_MODEL`) when its column
    has a value in every row; under ``shortest-unless-occupied`` the measured-q model when the fixed
    point has none (not converged); None when the model has no values (the congestion models are not
    computed on large networks): then ``within_tolerance`` stays empty rather than judge against
    empty ξ."""
    n = len(table["trips"])
    order = [ROUTING_MODEL.get(routing, "paper")]
    if order[0] == "congestion":
        order.append("congestion (measured q)")
    for name in order:
        if n and np.isfinite(np.asarray(table[MODEL_COLUMNS[name]], dtype=float)).all():
            return name
    return None


def validation_table(keys: list[tuple[str, str]], element_type: list[str], element: list[str],
                     xi: np.ndarray, k: np.ndarray, n: np.ndarray) -> dict[str, np.ndarray | list]:
    """The columns of ``validation.csv`` for rows (pair, element) with k of n trips visiting and
    analytic ξ: one entry per column of :data:`VALIDATION_COLUMNS`, each as long as the rows.

    ``agree``: Holm-adjusted p-value (over all rows) at least 0.05."""
    k = np.asarray(k, dtype=np.int64)
    n = np.asarray(n, dtype=np.int64)
    xi = np.asarray(xi, dtype=float)
    lo, hi = wilson_intervals(k, n) if len(k) else (np.zeros(0), np.zeros(0))
    pv = binomial_p_values(k, n, xi)
    nan = np.full(len(k), np.nan)
    return {
        "origin": [a for a, _ in keys], "destination": [b for _, b in keys],
        "element_type": element_type, "element": element, "xi_analytic": xi,
        "xi_empirical": k / np.maximum(n, 1), "trips": n, "ci_low": lo, "ci_high": hi, "p_value": pv,
        "agree": holm_adjust(pv) >= 0.05,
        "xi_shortest": nan, "xi_congestion": nan.copy(), "xi_congestion_measured": nan.copy(),
        "within_tolerance": np.full(len(k), "", dtype=object),
    }


def _rows(table: dict, columns: list[str]) -> list[tuple]:
    """Row tuples of a column table, as Python scalars (str, int, float, bool)."""
    cols = [c.tolist() if isinstance(c, np.ndarray) else list(c) for c in (table[name] for name in columns)]
    return list(zip(*cols))


def validate(
    scenario: Scenario,
    net: RoadNetwork,
    results: list[SimResult],
    loads: LoadsResult,
    *,
    min_trips: int = 30,
    pair_loads: Callable[[str, str], ODLoads] | None = None,
    models: dict[str, Callable[[str, str], ODLoads | None]] | None = None,
) -> Validation:
    """Compare the pooled empirical loads of all replications with the analytic ξ.

    Parameters
    ----------
    pair_loads : callable, optional
        ``pair_loads(origin, destination)`` → :class:`ODLoads` of a pair that ``loads`` lacks (the
        empty trips of fleet mode) under ``loads.rule``; default
        :func:`robotraffic.loads.od_loads` with the scenario's method (the study pipeline passes
        its loads cache).
    models : dict, optional
        ``{"shortest" | "congestion" | "congestion (measured q)": f}`` with ``f(origin,
        destination)`` → the pair's loads under that model (None: not available; the column
        stays NaN). Their ξ fill ``xi_shortest``, ``xi_congestion``, ``xi_congestion_measured``;
        ``within_tolerance`` judges the routing's model (:data:`ROUTING_MODEL`) with
        ``validation.tolerance`` (:func:`within_tolerance`).
    """
    from .loads.result import LoadsResult as _Loads
    from .scenario import as_scenario
    from .sim.records import SimResult as _Sim

    scenario = as_scenario(scenario, "validate")
    from .network import check_network

    check_network(net, scenario, "validate(scenario, net, results, loads)")
    if isinstance(results, _Sim):
        raise TypeError("validate(scenario, net, results, loads): results is the list simulate returns (one "
                        "SimResult per replication), not one SimResult: pass [result]")
    if not isinstance(loads, _Loads):
        raise TypeError(f"validate(scenario, net, results, loads): loads must be analytic_loads' LoadsResult, not "
                        f"{type(loads).__name__}")
    ids = set(net.node_ids)
    if len(loads.node_xi) != net.n_nodes or any(od.origin not in ids or od.destination not in ids for od in loads.per_od):
        raise ValueError("validate(scenario, net, results, loads): loads are of another network: pass "
                         "analytic_loads(scenario, net)")
    for r in results:
        trips = getattr(r, "trips", None)  # SimResults (or what carries their counts: congestion_error's)
        if trips and max(max(t.origin, t.destination) for t in trips) >= net.n_nodes:
            raise ValueError("validate(scenario, net, results, loads): results are of another network: pass the "
                             "simulate(scenario, net) of this scenario")
    if pair_loads is None:
        def pair_loads(origin: str, destination: str) -> ODLoads:
            from .loads import od_loads

            cfg, lim = scenario.loads, scenario.limits
            return od_loads(
                net, origin, destination, rule=loads.rule, method=cfg.method, eps=cfg.eps, samples=cfg.samples,
                seed=scenario.seed, max_states=lim.max_states, auto_exact_states=lim.auto_exact_states,
                max_samples=lim.max_samples, max_steps=lim.max_steps,
            )

    pooled: dict[tuple[str, str], dict] = {}
    for res in results:
        for key, emp in res.empirical.items():
            acc = pooled.setdefault(key, {"trips": 0, "nodes": np.zeros(net.n_nodes), "sections": np.zeros(net.n_sections)})
            acc["trips"] += emp["trips"]
            acc["nodes"] += emp["nodes"]
            acc["sections"] += emp["sections"]
    known: dict[tuple[str, str], ODLoads] = {(od.origin, od.destination): od for od in loads.per_od}
    keys: list[tuple[str, str]] = []
    etypes: list[str] = []
    names: list[str] = []
    xis: list[np.ndarray] = []
    ks: list[np.ndarray] = []
    ns: list[np.ndarray] = []
    node_ids = np.array(net.node_ids, dtype=object)
    sec_ids = [sec.id for sec in net.sections]
    pairs = 0
    extra: dict[str, list[np.ndarray]] = {}
    for key in sorted(pooled):
        emp = pooled[key]
        n = int(emp["trips"])
        if n < min_trips:
            continue
        pairs += 1
        od = known.get(key)
        if od is None:  # an empty-trip pair of fleet mode
            od = pair_loads(key[0], key[1])
            known[key] = od
        fwd, bwd = section_loads(net, od.arc_traversals)
        s, t = net.index[key[0]], net.index[key[1]]
        inner = np.array([i for i in range(net.n_nodes) if i not in (s, t)], dtype=np.int64)
        m = len(inner) + net.n_sections
        keys += [key] * m
        etypes += ["node"] * len(inner) + ["section"] * net.n_sections
        names += node_ids[inner].tolist() + sec_ids
        xis += [np.asarray(od.node_xi, dtype=float)[inner], fwd + bwd]
        ks += [emp["nodes"][inner], emp["sections"]]
        ns.append(np.full(m, n))
        for name, f in (models or {}).items():
            mod = f(key[0], key[1])
            if mod is None:
                extra.setdefault(name, []).append(np.full(m, np.nan))
            else:
                mf, mb = section_loads(net, mod.arc_traversals)
                extra.setdefault(name, []).append(np.concatenate([np.asarray(mod.node_xi, dtype=float)[inner], mf + mb]))
    cat = (lambda parts, dtype: np.concatenate(parts).astype(dtype) if parts else np.zeros(0, dtype=dtype))
    table = validation_table(keys, etypes, names, cat(xis, float), cat(ks, np.int64), cat(ns, np.int64))
    for name, parts in extra.items():
        table[MODEL_COLUMNS[name]] = cat(parts, float)
    tol = scenario.validation.tolerance
    judged = judged_model(scenario.simulation.routing, table)
    if judged is not None:
        ref = np.asarray(table[MODEL_COLUMNS[judged]], dtype=float)
        table["within_tolerance"] = within_tolerance(table["ci_low"], table["ci_high"], ref, tol)
    out = _rows(table, VALIDATION_COLUMNS)
    bad = int(np.count_nonzero(~table["agree"]))
    verdict = "not enough trips" if pairs == 0 else ("agrees" if bad == 0 else "departs")
    return Validation(rows=out, verdict=verdict, pairs=pairs, disagreeing=bad, min_trips=min_trips, table=table,
                      tolerance=tol, judged=judged)
