"""Measured q: the blocking probabilities a simulation counted, and the node-visit error of a model.

The simulation counts per (arrival arc b, section direction a) the decisions whose first section a* = a
found it not free, and per looked-at other candidate c the looks that found c not free (q′); refusals of
avoid-deadlocks count as not free. Congestion ξ with these q (:func:`robotraffic.loads.congestion.decisions.congestion_loads`)
explains the simulated loads (docs/loads.md, "Measured q").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...network import RoadNetwork

__all__ = ["MeasuredQ", "measured_q", "node_visit_mae"]


@dataclass
class MeasuredQ:
    """Blocking probabilities measured by simulations (:func:`measured_q`).

    ``q``/``q_alt`` as :func:`q_array`; ``n``/``n_alt`` the decisions (looks) behind each entry;
    ``wait_weights`` (b, a*) -> {arc: times it was the one taken after an all-occupied wait};
    ``targets`` (``by_target=True``): destination node index -> (q, q_alt) measured over the
    trips to it alone (entries without such decisions: the pooled value).
    """

    q: np.ndarray
    q_alt: np.ndarray
    n: np.ndarray
    n_alt: np.ndarray
    wait_weights: dict
    targets: dict = field(default_factory=dict)

    def for_target(self, t: int) -> tuple[np.ndarray, np.ndarray]:
        """(q, q_alt) for the trips to node index ``t``: per target when measured so, else pooled."""
        return self.targets.get(t, (self.q, self.q_alt))


def _q_of_counts(n, k, na, ka, tried, refused, pooled=None):
    """q = k / n; q' = P(occupied) + (1 − P(occupied)) · refused / tried (see :func:`measured_q`).
    ``pooled`` (q, q', P(refused | tried)) fills the entries without counts."""
    shape = n.shape
    q0, qa0, pr0 = pooled if pooled is not None else (np.zeros(shape), None, np.zeros(shape))
    q = np.where(n > 0, np.divide(k, n, out=np.zeros(shape), where=n > 0), q0)
    # q' = P(occupied) + P(not occupied) P(refused | tried): the control is asked only about the free
    # candidates drawn before one was admitted, and which are drawn does not depend on their own
    # admissibility, so the refusals among the tried ones estimate those of all the free ones
    occ = np.divide(ka - refused, na, out=np.zeros(shape), where=na > 0)
    p_ref = np.where(tried > 0, np.divide(refused, tried, out=np.zeros(shape), where=tried > 0), pr0)
    q_alt = np.where(na > 0, occ + (1 - occ) * p_ref, q if qa0 is None else qa0)
    return q, q_alt, p_ref


def measured_q(net: RoadNetwork, results, by_target: bool = False) -> MeasuredQ:
    """q(b, a) = not-free decisions / decisions, pooled over replications (SimResult.decisions).

    q'(b, c) is the probability that c was not free at a look, made when the first section was
    not free: occupied, or free and refused by the traffic control — the refusals estimated from
    the free candidates the control was asked about (``alt_checks`` [looks, not free, tried,
    refused]): q' = P(occupied) + (1 − P(occupied)) · refused / tried. Where c was never looked
    at, q'(b, c) = q(b, c) (or 0 without data).

    ``by_target``: also q and q' per destination (``SimResult.target_decisions``,
    ``target_alt_checks``), each entry estimated from the trips to that destination alone
    (pooled where they made no such decision). A refusal of avoid-deadlocks depends on the
    robot's whole plan, hence on its target, so pooling over targets mixes different laws.
    """
    shape = (net.n_arcs + 1, net.n_arcs)

    def counts(dec_items, alt_items):
        n = np.zeros(shape)
        k = np.zeros(shape)
        na = np.zeros(shape)
        ka = np.zeros(shape)
        tried = np.zeros(shape)
        refused = np.zeros(shape)
        for (b, a), (c, busy) in dec_items:
            n[b + 1, a] += c
            k[b + 1, a] += busy
        for (b, a), cnt in alt_items:
            na[b + 1, a] += cnt[0]
            ka[b + 1, a] += cnt[1]
            if len(cnt) > 2:
                tried[b + 1, a] += cnt[2]
                refused[b + 1, a] += cnt[3]
        return n, k, na, ka, tried, refused

    n, k, na, ka, tried, refused = counts([kv for res in results for kv in res.decisions.items()],
                                          [kv for res in results for kv in res.alt_checks.items()])
    ww: dict = {}
    for res in results:
        for (b, a, c), cnt in res.wait_choices.items():
            d = ww.setdefault((b, a), {})
            d[c] = d.get(c, 0) + cnt
    q, q_alt, p_ref = _q_of_counts(n, k, na, ka, tried, refused)
    targets: dict = {}
    if by_target:
        dec_t: dict = {}
        alt_t: dict = {}
        for res in results:
            for (b, a, t), c in getattr(res, "target_decisions", {}).items():
                dec_t.setdefault(t, []).append(((b, a), c))
            for (b, a, t), c in getattr(res, "target_alt_checks", {}).items():
                alt_t.setdefault(t, []).append(((b, a), c))
        for t in sorted(dec_t):
            if t < 0:
                continue
            qt, qat, _ = _q_of_counts(*counts(dec_t[t], alt_t.get(t, [])), pooled=(q, q_alt, p_ref))
            targets[t] = (qt, qat)
    return MeasuredQ(q=q, q_alt=q_alt, n=n, n_alt=na, wait_weights=ww, targets=targets)


def structural_zeros(simulated: np.ndarray, models: list) -> np.ndarray:
    """Mask of the structural zeros among node rows: the simulation counted no visit and every model gives
    ξ = 0 — nodes no trip of the pair can pass, such as the other docks or an unused spur. The one rule of the
    reports' node errors (:meth:`robotraffic.validation.ValidationTable.compared_nodes`) and of
    :func:`node_visit_mae` with ``zero_models``; arrays of one length (visit counts or fractions, node ξ)."""
    zero = np.asarray(simulated, dtype=float) == 0.0
    for xi in models:
        zero &= np.asarray(xi, dtype=float) == 0.0
    return zero


def node_visit_mae(net: RoadNetwork, per_od: dict, results, min_trips: int = 30,
                   zero_models: list[dict] | None = None) -> tuple[float, int, float]:
    """Mean absolute error of node ξ against the simulated visit fractions.

    Over the pairs with at least ``min_trips`` trips after the warm-up (all replications
    pooled) and their nodes other than origin and destination; ``per_od`` maps (origin,
    destination) ids to node ξ arrays. Returns (MAE, rows, binomial noise level), the noise
    level being the mean of sqrt(ξ(1 − ξ)/n) · sqrt(2/π), the MAE that sampling alone gives.
    With ``zero_models`` (more such maps) the structural zeros are left out as the reports do
    (:meth:`robotraffic.validation.ValidationTable.compared_nodes`): rows where the simulation counted
    no visit and ``per_od`` and every one of them give ξ = 0 (nodes no trip can pass, such as the
    other docks). Without, those rows count (issue 11's benchmark tables): fewer rows, larger errors with.
    """
    emp: dict = {}
    for res in results:
        for key, e in res.empirical.items():
            acc = emp.setdefault(key, [0, np.zeros(net.n_nodes)])
            acc[0] += e["trips"]
            acc[1] += e["nodes"]
    errs = []
    noise = []
    for key, (trips, nodes) in sorted(emp.items()):
        if trips < min_trips or key not in per_od:
            continue
        xi = np.asarray(per_od[key])
        s, t = net.index[key[0]], net.index[key[1]]
        skip = np.zeros(net.n_nodes, dtype=bool)
        if zero_models is not None and all(key in z for z in zero_models):
            skip = structural_zeros(nodes, [xi] + [z[key] for z in zero_models])
        for v in range(net.n_nodes):
            if v in (s, t) or skip[v]:
                continue
            errs.append(abs(xi[v] - nodes[v] / trips))
            noise.append(math.sqrt(max(xi[v] * (1 - xi[v]), 0.0) / trips) * math.sqrt(2 / math.pi))
    if not errs:
        return math.nan, 0, math.nan
    return float(np.mean(errs)), len(errs), float(np.mean(noise))
