"""Node-visit error of the load models per sweep point (``congestion_error.csv``, issue 11).

A sweep over ``simulation.arrival_rate`` (networks up to :data:`robotraffic.study.CONGESTION_MAX_SECTIONS`
road sections, within the congestion state budget :data:`robotraffic.study.CONGESTION_MAX_STATES`) compares, at every point, the simulated node visits with the four load models of
validation.csv — the paper's ξ, the shortest-way loads, congestion ξ by the fixed point and
congestion ξ with q measured in the point's runs — exactly as ``robotraffic run`` of the point's
scenario with the same replications would (:func:`robotraffic.validation.validate`, then
:meth:`~robotraffic.validation.Validation.model_errors`):

* the run of each replication returns only its counts (:func:`run_counts`: visits per pair, the
  decisions behind the measured q), so no simulation result travels back to the sweep;
* the task of replication 0 also computes the point's fixed point (:func:`point_prediction`, the
  expensive part, so it runs in parallel across points);
* the sweep pools the counts of a point's replications and compares (:func:`point_errors`): the
  paper's ξ through the loads cache (once for all points when only the rate changes), the
  shortest ways and the measured-q model from the pooled counts.

Per point and model: ``mae`` and ``max_error`` of |ξ − simulated fraction| over the node rows
(pairs with at least 30 trips, nodes other than origin and destination, structural zeros left out), ``noise`` the mean
binomial standard error √(p̂(1 − p̂)/n) of those rows (the summary's "binomial noise"; a correct
model's expected MAE is about √(2/π) ≈ 0.8 times it), ``rows`` the node rows compared. The structural
zeros are left out as in the summary (:meth:`~robotraffic.validation.Validation.compared_nodes`): rows
where the simulated count is 0 and every model's ξ is 0 (nodes no trip can pass), so an unused spur
does not dilute the error. A model
without a value for every pair (the fixed point when it did not converge) has no row.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import pandas as pd

from .errors import BudgetExceeded
from .network import RoadNetwork
from .scenario import Scenario, parse_scenario

__all__ = ["ERROR_COLUMNS", "RATE_KEY", "wanted", "run_counts", "point_prediction", "point_errors", "error_table"]

RATE_KEY = "simulation.arrival_rate"
ERROR_COLUMNS = ["model", "mae", "max_error", "noise", "rows"]
"""Columns of congestion_error.csv after ``point`` and the swept keys."""


def wanted(scenario: Scenario, grid: dict[str, list[Any]]) -> bool:
    """Whether a sweep compares the load models: the arrival rate is swept on a network of at most
    :data:`robotraffic.study.CONGESTION_MAX_SECTIONS` road sections (a point whose fixed point needs
    more than :data:`robotraffic.study.CONGESTION_MAX_STATES` merged states is not compared, and the
    summary says so)."""
    from .study import CONGESTION_MAX_SECTIONS

    return RATE_KEY in grid and len(scenario.network.edges) <= CONGESTION_MAX_SECTIONS


def run_counts(res) -> dict[str, Any]:
    """What the comparison needs of one replication's :class:`~robotraffic.sim.engine.SimResult`:
    the visits per pair after the warm-up and the decision counters of the measured q."""
    return {"empirical": res.empirical, "decisions": res.decisions, "alt_checks": res.alt_checks,
            "wait_choices": res.wait_choices}


def point_prediction(scenario: Scenario, net: RoadNetwork):
    """The congestion fixed point of a point's scenario, as ``run`` computes it (default settings,
    within :data:`robotraffic.study.CONGESTION_MAX_STATES`; past it
    :class:`~robotraffic.loads.congestion.StateBudgetExceeded`, a ``BudgetExceeded``)."""
    from .loads.congestion import predict_congestion, state_budget
    from .study import CONGESTION_MAX_STATES

    with state_budget(CONGESTION_MAX_STATES):
        return predict_congestion(scenario, net)


def point_errors(doc: dict, counts: list[dict], prediction=None) -> tuple[list[tuple], str]:
    """Per model (name, mae, max_error, noise, rows) of one point, its replications' ``counts`` pooled.

    ``prediction``: the point's fixed point (computed here when None). Returns the rows and the fixed
    point's status (``converged``, ``saturated``, ``not converged``; a converged one past
    ``VALIDATED_UTILISATION`` says so: ``converged, outside the validated range (busiest …)``).
    """
    from .study import LOADS_CACHE, Study, _validate, scenario_loads

    sc = parse_scenario(doc)
    net = RoadNetwork(sc)
    if prediction is None:
        prediction = point_prediction(sc, net)
    st = Study(sc, net, runs=[SimpleNamespace(**c) for c in counts], congestion=prediction)
    st.loads = scenario_loads(sc, net, cache=LOADS_CACHE)
    _validate(st, LOADS_CACHE)
    from .report.congestion_tables import VALIDATED_UTILISATION, outside_validated, utilisation_text

    status = prediction.status
    if outside_validated(prediction):  # as run's warning: a converged fixed point past the validated range
        status = (f"converged, outside the validated range (busiest {utilisation_text(prediction.max_utilisation)} > "
                  f"{VALIDATED_UTILISATION:g})")
    return [(e.name, e.mae, e.max_error, e.noise, e.rows) for e in st.validation.model_errors()], status


def error_table(points: list[tuple[dict, dict]], keys: list[str], payloads: dict[tuple[int, int], dict]
                ) -> tuple[pd.DataFrame, dict[int, str]]:
    """congestion_error.csv as a DataFrame (``point``, the swept keys, :data:`ERROR_COLUMNS`) from the
    payloads of the runs ``{(point, replication): {"counts": ..., "prediction": ... or None}}``, and the
    fixed point's status per point (or the reason it was not compared)."""
    rows: list[dict] = []
    status: dict[int, str] = {}
    for p in sorted({p for p, _ in payloads}):
        reps = sorted(r for q, r in payloads if q == p)
        counts = [payloads[(p, r)]["counts"] for r in reps]
        pred = next((payloads[(p, r)]["prediction"] for r in reps if payloads[(p, r)].get("prediction") is not None),
                    None)
        params, doc = points[p]
        if isinstance(pred, str):  # the worker could not compute the fixed point
            status[p] = f"not compared: {pred}"
            continue
        try:
            errs, status[p] = point_errors(doc, counts, pred)
        except BudgetExceeded as exc:
            status[p] = f"not compared: {exc}"
            continue
        for name, mae, mx, noise, n in errs:
            rows.append({"point": p, **params, "model": name, "mae": mae, "max_error": mx, "noise": noise,
                         "rows": n})
    return pd.DataFrame(rows, columns=["point", *keys, *ERROR_COLUMNS]), status
