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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.stats import binomtest

from .loads import LoadsResult, od_loads, section_loads
from .loads.result import ODLoads
from .network import RoadNetwork
from .scenario import Scenario
from .sim.engine import SimResult

__all__ = ["wilson_interval", "binomial_p_value", "holm_adjust", "validate", "Validation", "VALIDATION_COLUMNS"]

VALIDATION_COLUMNS = [
    "origin", "destination", "element_type", "element", "xi_analytic", "xi_empirical", "trips",
    "ci_low", "ci_high", "p_value", "agree",
]


def wilson_interval(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion k/n."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return max(0.0, centre - half), min(1.0, centre + half)


def binomial_p_value(k: int, n: int, p: float) -> float:
    """Exact two-sided binomial test of k successes in n trials with success probability p."""
    p = min(max(p, 0.0), 1.0)
    if p <= 0.0:
        return 1.0 if k == 0 else 0.0
    if p >= 1.0:
        return 1.0 if k == n else 0.0
    return float(binomtest(int(k), int(n), p).pvalue)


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


@dataclass
class Validation:
    rows: list[tuple]
    verdict: str  # "agrees", "departs" or "not enough trips"
    pairs: int
    disagreeing: int
    min_trips: int


def validate(
    scenario: Scenario,
    net: RoadNetwork,
    results: list[SimResult],
    loads: LoadsResult,
    *,
    min_trips: int = 30,
) -> Validation:
    """Compare the pooled empirical loads of all replications with the analytic ξ."""
    pooled: dict[tuple[str, str], dict] = {}
    for res in results:
        for key, emp in res.empirical.items():
            acc = pooled.setdefault(key, {"trips": 0, "nodes": np.zeros(net.n_nodes), "sections": np.zeros(net.n_sections)})
            acc["trips"] += emp["trips"]
            acc["nodes"] += emp["nodes"]
            acc["sections"] += emp["sections"]
    known: dict[tuple[str, str], ODLoads] = {(od.origin, od.destination): od for od in loads.per_od}
    cfg = scenario.loads
    lim = scenario.limits
    rows: list[list] = []
    pairs = 0
    for key in sorted(pooled):
        emp = pooled[key]
        n = int(emp["trips"])
        if n < min_trips:
            continue
        pairs += 1
        od = known.get(key)
        if od is None:  # an empty-trip pair of fleet mode
            od = od_loads(
                net, key[0], key[1], rule=loads.rule, method=cfg.method, eps=cfg.eps, samples=cfg.samples,
                seed=scenario.seed, max_states=lim.max_states, auto_exact_states=lim.auto_exact_states,
                max_samples=lim.max_samples, max_steps=lim.max_steps,
            )
            known[key] = od
        fwd, bwd = section_loads(net, od.arc_traversals)
        s, t = net.index[key[0]], net.index[key[1]]
        elements = [("node", net.node_ids[i], float(od.node_xi[i]), int(emp["nodes"][i]))
                    for i in range(net.n_nodes) if i not in (s, t)]
        elements += [("section", sec.id, float(fwd[sec.index] + bwd[sec.index]), int(emp["sections"][sec.index]))
                     for sec in net.sections]
        for etype, name, xi, k in elements:
            lo, hi = wilson_interval(k, n)
            rows.append([key[0], key[1], etype, name, xi, k / n, n, lo, hi, binomial_p_value(k, n, xi)])
    pv = np.array([r[9] for r in rows])
    adj = holm_adjust(pv)
    out = []
    for r, a in zip(rows, adj):
        out.append((*r, bool(a >= 0.05)))
    bad = sum(1 for r in out if not r[-1])
    verdict = "not enough trips" if pairs == 0 else ("agrees" if bad == 0 else "departs")
    return Validation(rows=out, verdict=verdict, pairs=pairs, disagreeing=bad, min_trips=min_trips)
