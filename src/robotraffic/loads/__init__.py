"""Analytic traffic loads ξ (§2 of the paper; DESIGN §3 "Choice rule").

:func:`analytic_loads` computes, for every origin-destination pair of a scenario, the
probability ξ that a trip visits each node, the expected visits, and the expected
traversals of each section direction, and weights them by the demand shares into totals.

Methods: ``exact`` (merged enumeration for the simple rules, absorbing Markov chains for the
memoryless ones), ``monte-carlo`` (any rule) and ``auto`` (exact unless the enumeration
needs more than ``limits.auto_exact_states`` states — or is projected from its first layers
to need more than twice that, :func:`~robotraffic.loads.budget.projected_states` — then Monte
Carlo until the largest standard error of node ξ is at most ``loads.se_target``, at most
``loads.samples`` trips; the memoryless rules are always solved exactly).
"""

from __future__ import annotations

import time

import numpy as np

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..scenario import Scenario
from .budget import StatesProjected
from .exact import exact_simple_loads
from .markov import markov_loads
from .montecarlo import monte_carlo_loads
from .result import LoadsResult, ODLoads, section_loads

__all__ = [
    "analytic_loads",
    "od_loads",
    "exact_simple_loads",
    "markov_loads",
    "monte_carlo_loads",
    "LoadsResult",
    "ODLoads",
    "section_loads",
    "SIMPLE_RULES",
    "MEMORYLESS_RULES",
    "loads_seed",
    "exact_note",
]

SIMPLE_RULES = ("edge-simple", "node-simple")
MEMORYLESS_RULES = ("no-backtrack", "unrestricted")

# fixed positions of the random streams spawned from the scenario seed
STREAM_LOADS = 0


def loads_seed(seed: int, n_pairs: int) -> list[np.random.SeedSequence]:
    """One Monte Carlo stream per OD pair, spawned from the scenario seed."""
    return np.random.SeedSequence(seed).spawn(STREAM_LOADS + 1)[STREAM_LOADS].spawn(n_pairs)


def exact_note(res: ODLoads, method: str, auto_exact_states: int) -> str:
    """The ``note`` of an exact result of :func:`od_loads`."""
    if method == "auto":
        return f"auto: {res.states} states <= limits.auto_exact_states={auto_exact_states}, exact"
    return "exact enumeration of merged partial trips"


def od_loads(
    net: RoadNetwork,
    origin: str,
    destination: str,
    *,
    rule: str,
    method: str = "auto",
    eps: float = 0.0,
    samples: int = 100_000,
    seed: np.random.SeedSequence | int = 0,
    share: float = 1.0,
    max_states: int = 3_000_000,
    auto_exact_states: int = 400_000,
    max_samples: int = 20_000_000,
    max_steps: int = 100_000,
    deadline: float | None = None,
    se_target: float = 0.0,
    probe_states: int | None = None,
) -> ODLoads:
    """Loads of one pair; see :func:`analytic_loads` for the methods.

    ``se_target`` applies to ``method: auto`` only (its Monte Carlo stops once the largest
    standard error of node ξ is at most the target; ``samples`` is the cap); ``monte-carlo``
    always samples ``samples`` trips.

    ``probe_states`` (the up-front estimate, :mod:`robotraffic.loads.budget`): a simple rule's
    exact enumeration (methods exact and auto) runs up to this many states only and raises
    :class:`BudgetExceeded` (with ``states`` and ``projected`` attributes;
    :class:`~robotraffic.loads.budget.StatesProjected` where auto gives up by projection) instead
    of going on; a pair that finishes within it is exactly the pair's result."""
    if method in ("exact", "auto"):
        if rule in MEMORYLESS_RULES:
            res = markov_loads(net, origin, destination, rule, share=share, deadline=deadline)
            if method == "auto":
                res.note = "auto: memoryless rule, solved exactly as an absorbing Markov chain"
            return res
        limit = max_states if method == "exact" else min(auto_exact_states, max_states)
        try:
            res = exact_simple_loads(
                net, origin, destination, rule, eps=eps, max_states=limit if probe_states is None else
                min(probe_states, limit), deadline=deadline, share=share,
                project_over=limit if method == "auto" else None,
            )
            res.note = exact_note(res, method, auto_exact_states)
            return res
        except StatesProjected as exc:
            if probe_states is not None:
                raise
            note = (
                f"auto: exact enumeration projected after {exc.states} states to need about {exc.projected:,.0f} "
                f"(> 2 x limits.auto_exact_states={auto_exact_states}); monte-carlo"
            )
        except BudgetExceeded as exc:
            if method == "exact" or "loads_seconds" in str(exc) or probe_states is not None:
                raise
            note = (
                f"auto: exact enumeration needs more than limits.auto_exact_states={auto_exact_states} "
                "states; monte-carlo"
            )
    else:
        note = f"monte-carlo with {samples} sampled trips"
    target = se_target if method == "auto" else 0.0
    if samples > max_samples:
        raise BudgetExceeded(
            f"loads.samples={samples} exceeds limits.max_samples={max_samples}; lower loads.samples"
        )
    res = monte_carlo_loads(
        net, origin, destination, rule, samples=samples, seed=seed, share=share,
        max_steps=max_steps, deadline=deadline, se_target=target,
    )
    if method == "auto":
        se = float(np.max(res.node_xi_se)) if res.node_xi_se is not None and len(res.node_xi_se) else 0.0
        if target > 0 and res.trips_enumerated < samples:
            note += (f" with {res.trips_enumerated} trips, stopped when the largest standard error of node xi was "
                     f"{se:.3g} <= loads.se_target={target:g}")
        elif target > 0:
            note += (f" with {res.trips_enumerated} trips (the cap loads.samples); largest standard error of node xi "
                     f"{se:.3g}" + (f" > loads.se_target={target:g}" if se > target else ""))
        else:
            note += f" with {res.trips_enumerated} trips; largest standard error of node xi {se:.3g}"
    res.note = note
    return res


def analytic_loads(
    scenario: Scenario,
    net: RoadNetwork | None = None,
    *,
    rule: str | None = None,
    method: str | None = None,
    progress=None,
) -> LoadsResult:
    """ξ for every origin-destination pair of ``scenario`` and the demand-weighted totals.

    Parameters
    ----------
    scenario : Scenario
    net : RoadNetwork, optional
        Built from the scenario when not given.
    rule, method : str, optional
        Override ``scenario.loads.rule`` / ``scenario.loads.method``.
    progress : callable, optional
        Called as ``progress(done, total, pair)`` after each pair.

    Returns
    -------
    LoadsResult
        ``node_xi = Σ_k share_k ξ_k`` and likewise for visits and traversals.

    Examples
    --------
    >>> from robotraffic.generators import grid_document
    >>> from robotraffic.scenario import parse_scenario
    >>> res = analytic_loads(parse_scenario(grid_document(2, 2)))
    >>> [round(x, 3) for x in res.node_xi]
    [1.0, 0.5, 0.5, 1.0]
    """
    from ..scenario import as_scenario

    scenario = as_scenario(scenario, "analytic_loads")
    if net is not None:
        from ..network import check_network

        check_network(net, scenario, "analytic_loads(scenario, net)")
    net = net or RoadNetwork(scenario)
    cfg, lim = scenario.loads, scenario.limits
    rule = rule or cfg.rule
    method = method or cfg.method
    pairs = scenario.od_pairs()
    seeds = loads_seed(scenario.seed, len(pairs))
    t0 = time.monotonic()
    deadline = t0 + lim.loads_seconds
    per_od: list[ODLoads] = []
    for i, (a, b, share) in enumerate(pairs):
        per_od.append(
            od_loads(
                net, a, b, rule=rule, method=method, eps=cfg.eps, samples=cfg.samples, seed=seeds[i],
                share=share, max_states=lim.max_states, auto_exact_states=lim.auto_exact_states,
                max_samples=lim.max_samples, max_steps=lim.max_steps, deadline=deadline,
                se_target=cfg.se_target,
            )
        )
        if progress is not None:
            progress(i + 1, len(pairs), (a, b))
    return demand_weighted(net, rule, per_od, seconds=time.monotonic() - t0)


def demand_weighted(net: RoadNetwork, rule: str, per_od: list[ODLoads], *, seconds: float) -> LoadsResult:
    """The demand-weighted totals of the pairs' loads: ξ = Σ_k share_k ξ_k, summed in the order of
    the pairs (likewise visits and arc traversals)."""
    node_xi = np.zeros(net.n_nodes)
    visits = np.zeros(net.n_nodes)
    trav = np.zeros(net.n_arcs)
    for od in per_od:
        node_xi += od.share * od.node_xi
        visits += od.share * od.node_visits
        trav += od.share * od.arc_traversals
    return LoadsResult(
        rule=rule, per_od=per_od, node_xi=node_xi, node_visits=visits, arc_traversals=trav, seconds=seconds,
    )
