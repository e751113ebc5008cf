"""Multi-robot discrete-event simulation (SimPy): trips, capacities, routing, traffic control, deadlocks."""

from __future__ import annotations

from collections.abc import Callable

from ..network import RoadNetwork
from ..scenario import Scenario
from .control import CONTROLS
from .engine import FleetSimulation, simulation_seeds
from .records import DEADLOCK_COLUMNS, TRIP_COLUMNS, DeadlockRecord, SimResult, TripRecord
from .routing import POLICIES, SswCache

__all__ = [
    "simulate", "run_replications", "FleetSimulation", "SimResult", "TripRecord", "DeadlockRecord", "TRIP_COLUMNS",
    "DEADLOCK_COLUMNS", "POLICIES", "CONTROLS", "simulation_seeds",
]


def simulate(
    scenario: Scenario,
    net: RoadNetwork | None = None,
    *,
    replications: int | None = None,
    progress: Callable[[int, float], None] | None = None,
) -> list[SimResult]:
    """Run every replication of the scenario's simulation; one :class:`SimResult` each.

    Replication r draws its random streams (arrivals, routing, sensor) from
    ``SeedSequence(seed)``, so its results do not depend on how many are run or where.
    ``progress(r, simulated_time)`` is called as the run advances.
    """
    from ..scenario import as_scenario

    scenario = as_scenario(scenario, "simulate")
    if net is not None:
        from ..network import check_network

        check_network(net, scenario, "simulate(scenario, net)")
    if replications is not None and (isinstance(replications, bool) or not isinstance(replications, int)
                                     or replications < 1):
        raise ValueError(f"simulate: replications must be a whole number of at least 1 (or None: the scenario's), "
                         f"not {replications!r}")
    net = net or RoadNetwork(scenario)
    n = replications or scenario.simulation.replications
    cache = SswCache(net)
    out = []
    for r in range(n):
        out.append(_run_one(scenario, net, r, cache, None if progress is None else (lambda t, r=r: progress(r, t))))
    return out


def _run_one(scenario: Scenario, net: RoadNetwork, r: int, cache=None, progress=None) -> SimResult:
    """One replication; with a ``robot:`` section every robot carries a position-error state."""
    log = None
    if scenario.robot is not None:
        from ..localization.fleet import FleetErrorLog

        log = FleetErrorLog()
    sim = FleetSimulation(scenario, net, replication=r, cache=cache, on_traverse=log)
    res = sim.run(progress=progress)
    if log is not None:
        import time

        from ..localization.fleet import fleet_position_errors

        t0 = time.perf_counter()
        res.position_errors = fleet_position_errors(scenario, net, log, sim.rng_sensor)
        res.error_seconds = time.perf_counter() - t0
    return res


def _one(args) -> SimResult:
    scenario, r = args
    return _run_one(scenario, RoadNetwork(scenario), r)


def run_replications(
    scenario: Scenario,
    net: RoadNetwork,
    *,
    workers: int = 1,
    progress: Callable[[int, float], None] | None = None,
) -> list[SimResult]:
    """All replications, in ``workers`` processes when more than one (same results either way)."""
    n = scenario.simulation.replications
    if workers <= 1 or n <= 1:
        return simulate(scenario, net, progress=progress)
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=min(workers, n)) as pool:
        results = []
        for r, res in enumerate(pool.map(_one, [(scenario, r) for r in range(n)])):
            results.append(res)
            if progress is not None:
                progress(r, scenario.simulation.effective_duration or 1.0)
    return results
