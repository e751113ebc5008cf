"""Compute once, render after: what a command needs, computed once and handed to ``report/``.

The commands ``run``, ``loads`` and ``uncertainty`` are :func:`study` followed by
:func:`robotraffic.report.write_report`, which only renders what the :class:`Study` holds.
The pipeline computes, each at most once:

* the analytic loads ξ of every origin-destination pair under the scenario's rule, and under the
  other three rules when the report compares them (small networks, see :data:`COMPARE_MAX_NODES`);
* the replications of the simulation;
* the validation of the empirical loads against ξ (the empty trips' pairs of fleet mode come
  from the same loads cache);
* the path studies and the binding speed limits of the road sections;
* the section risks and critical points (planning).

**The loads cache.** Loads of one pair are memoised per process by
(network hash, rule, method parameters, origin, destination, random stream): the network hash is
the sha256 of the arrays the choice rule reads (:func:`network_key`); the random stream counts only
where Monte Carlo may run (``method: monte-carlo``, or ``auto`` under a simple rule). A pair asked
for twice — by the totals, by validation, by the rule comparison — is enumerated once. The cache
lives in memory (:data:`LOADS_CACHE`) and is never written to disk.
"""

from __future__ import annotations

import dataclasses
import hashlib
import time
import weakref
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .errors import BudgetExceeded
from .network import RoadNetwork
from .scenario import Scenario

if TYPE_CHECKING:
    from .loads.result import LoadsResult

__all__ = [
    "Study", "study", "critical_points", "write_report", "LoadsCache", "LOADS_CACHE", "LoadsParams", "network_key",
    "scenario_loads", "rule_loads", "put_loads", "check_loads_budget", "RULES", "COMPARE_MAX_NODES", "OVERLAP_MIN_SECTIONS", "run_one",
]

RULES = ("edge-simple", "node-simple", "no-backtrack", "unrestricted")
COMPARE_MAX_NODES = 60  # the rule comparison of the loads summary is made on networks up to this size

_NET_KEYS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def network_key(net: RoadNetwork) -> str:
    """sha256 of what the choice rule reads: node ids and kinds, arcs (tail, head, section,
    direction), weights and lengths. Computed once per network object."""
    key = _NET_KEYS.get(net)
    if key is None:
        h = hashlib.sha256()
        h.update("\x1f".join(net.node_ids).encode())
        h.update("\x1f".join(net.kind).encode())
        for arr in (net.tail, net.head, net.arc_section, net.arc_forward, net.weight, net.length):
            a = np.ascontiguousarray(arr)
            h.update(str(a.dtype).encode())
            h.update(a.tobytes())
        key = h.hexdigest()
        _NET_KEYS[net] = key
    return key


@dataclass(frozen=True)
class LoadsParams:
    """The method parameters a pair's loads depend on (``loads:`` and ``limits:`` of the scenario)."""

    method: str = "auto"
    eps: float = 0.0
    samples: int = 100_000
    max_states: int = 3_000_000
    auto_exact_states: int = 400_000
    max_samples: int = 20_000_000
    max_steps: int = 100_000
    se_target: float = 0.0

    @classmethod
    def of(cls, scenario: Scenario, method: str | None = None) -> LoadsParams:
        cfg, lim = scenario.loads, scenario.limits
        return cls(method=method or cfg.method, eps=cfg.eps, samples=cfg.samples, max_states=lim.max_states,
                   auto_exact_states=lim.auto_exact_states, max_samples=lim.max_samples, max_steps=lim.max_steps,
                   se_target=cfg.se_target)


def _stream_key(seed) -> Any:
    if isinstance(seed, np.random.SeedSequence):
        return ("ss", repr(seed.entropy), tuple(seed.spawn_key), seed.pool_size)
    return ("int", int(seed))


class LoadsCache:
    """In-memory loads of single origin-destination pairs (see the module text for the key).

    Attributes
    ----------
    computed : int
        Pairs computed (cache misses) since creation or :meth:`clear`.
    hits : int
        Requests answered from the cache.
    """

    def __init__(self, max_entries: int = 4096) -> None:
        self._store: dict[tuple, Any] = {}
        self.max_entries = max_entries  # the oldest entries go first beyond this (a long session stays bounded)
        self.computed = 0
        self.hits = 0

    def _keep(self, key: tuple, rec) -> None:
        self._store[key] = rec
        while len(self._store) > self.max_entries:
            del self._store[next(iter(self._store))]

    def clear(self) -> None:
        self._store.clear()
        self.computed = self.hits = 0

    def __len__(self) -> int:
        return len(self._store)

    def put(self, key: tuple, rec) -> None:
        """Store a record computed elsewhere (another process) under ``key`` (:meth:`key`), unless present."""
        if key not in self._store:
            self._keep(key, rec)

    @staticmethod
    def key(net: RoadNetwork, rule: str, params: LoadsParams, origin: str, destination: str, seed) -> tuple:
        from .loads import MEMORYLESS_RULES

        random = params.method == "monte-carlo" or (params.method == "auto" and rule not in MEMORYLESS_RULES)
        return (network_key(net), rule, params, origin, destination, _stream_key(seed) if random else None)

    def pair(self, net: RoadNetwork, rule: str, params: LoadsParams, origin: str, destination: str, *,
             seed: np.random.SeedSequence | int = 0, share: float = 1.0, deadline: float | None = None):
        """The :class:`~robotraffic.loads.ODLoads` of one pair (``share`` only labels the record)."""
        from . import loads as _loads

        k = self.key(net, rule, params, origin, destination, seed)
        rec = self._store.get(k)
        if rec is None:
            rec = _loads.od_loads(
                net, origin, destination, rule=rule, method=params.method, eps=params.eps, samples=params.samples,
                seed=seed, share=share, max_states=params.max_states, auto_exact_states=params.auto_exact_states,
                max_samples=params.max_samples, max_steps=params.max_steps, deadline=deadline,
                se_target=params.se_target,
            )
            self._keep(k, rec)
            self.computed += 1
        else:
            self.hits += 1
        return rec if rec.share == share else dataclasses.replace(rec, share=share)


LOADS_CACHE = LoadsCache()


def scenario_loads(scenario: Scenario, net: RoadNetwork, *, rule: str | None = None, method: str | None = None,
                   progress: Callable[[int, int, tuple[str, str]], None] | None = None,
                   cache: LoadsCache | None = None):
    """:func:`robotraffic.loads.analytic_loads` through the loads cache: the same pairs, streams,
    time budget and demand-weighted totals (Σ share · ξ in the order of the pairs)."""
    from .loads import demand_weighted, loads_seed

    cache = cache if cache is not None else LOADS_CACHE
    rule = rule or scenario.loads.rule
    params = LoadsParams.of(scenario, method)
    pairs = scenario.od_pairs()
    seeds = loads_seed(scenario.seed, len(pairs))
    t0 = time.monotonic()
    deadline = t0 + scenario.limits.loads_seconds
    per_od = []
    for i, (a, b, share) in enumerate(pairs):
        per_od.append(cache.pair(net, rule, params, a, b, seed=seeds[i], share=share, deadline=deadline))
        if progress is not None:
            progress(i + 1, len(pairs), (a, b))
    return demand_weighted(net, rule, per_od, seconds=time.monotonic() - t0)


NOTICE_SECONDS = 10.0
"""Estimated loads of at least this many seconds are said before the work (``study``'s ``notice``)."""


def check_loads_budget(scenario: Scenario, net: RoadNetwork, *, cache: LoadsCache | None = None,
                       progress: Callable[[int, int], None] | None = None):
    """The up-front estimate of the scenario's loads (:func:`robotraffic.loads.budget.estimate_loads`):
    raises :class:`BudgetExceeded` (``field`` ``limits.loads_seconds``) before the expensive work
    when the estimate exceeds ``limits.loads_seconds``; pairs the estimate computed completely go
    into ``cache`` under the keys :func:`scenario_loads` looks up. Returns the estimate."""
    from .loads import loads_seed
    from .loads.budget import estimate_loads

    cache = cache if cache is not None else LOADS_CACHE
    params = LoadsParams.of(scenario)
    pairs = scenario.od_pairs()
    seeds = loads_seed(scenario.seed, len(pairs))
    rule = scenario.loads.rule

    def cached(i: int):
        return cache._store.get(cache.key(net, rule, params, pairs[i][0], pairs[i][1], seeds[i]))

    est = estimate_loads(scenario, net, progress=progress, cached=cached)
    for i, od in est.known.items():
        key = cache.key(net, est.rule, params, od.origin, od.destination, seeds[i])
        if key not in cache._store:
            cache.put(key, od)
            cache.computed += 1
    if est.exceeds:
        raise est.error()
    return est


def rule_loads(scenario: Scenario, net: RoadNetwork, known=None, *, cache: LoadsCache | None = None,
               max_nodes: int = COMPARE_MAX_NODES) -> dict[str, Any] | None:
    """The loads under every rule for the rule comparison of the summary, or None where it is not made
    (more than ``max_nodes`` nodes, or no crossing). A rule out of reach of the limits maps to None;
    ``known`` (the scenario's own loads) is reused for its rule."""
    if net.n_nodes > max_nodes or not any(k != "dock" for k in net.kind):
        return None
    out: dict[str, Any] = {}
    # the other rules by `auto` when the scenario samples its own: exact where the enumeration
    # fits, so the comparison costs no second 10⁵-trip Monte Carlo run per pair
    method = "auto" if scenario.loads.method == "monte-carlo" else None
    for rule in RULES:
        if known is not None and known.rule == rule:
            out[rule] = known
            continue
        try:
            out[rule] = scenario_loads(scenario, net, rule=rule, method=method, cache=cache)
        except BudgetExceeded:
            out[rule] = None
    return out


def put_loads(cache: LoadsCache, scenario: Scenario, net: RoadNetwork, res) -> None:
    """Enter the pairs of a :class:`LoadsResult` of ``scenario`` (from :func:`scenario_loads`, e.g. computed in
    another process) into ``cache`` under the keys :func:`scenario_loads` would look up."""
    from .loads import loads_seed

    params = LoadsParams.of(scenario)
    seeds = loads_seed(scenario.seed, len(res.per_od))
    for od, seed in zip(res.per_od, seeds):
        cache.put(cache.key(net, res.rule, params, od.origin, od.destination, seed), od)


def _analytic_stages(scenario: Scenario, loads: bool, compare_rules: bool, planning: bool) -> dict[str, Any]:
    """The stages that do not need the simulation, for a helper process: the loads' estimate
    (:func:`check_loads_budget`), loads, rule comparison, critical points, and their timings. Top
    level, so that it pickles."""
    net = RoadNetwork(scenario)
    out: dict[str, Any] = {"timings": {}}
    if loads:
        t0 = time.monotonic()
        check_loads_budget(scenario, net)
        out["loads"] = scenario_loads(scenario, net)
        out["timings"]["loads"] = time.monotonic() - t0
        if compare_rules:
            t0 = time.monotonic()
            out["rule_loads"] = rule_loads(scenario, net, out["loads"])
            if out["rule_loads"] is not None:
                out["timings"]["rule_comparison"] = time.monotonic() - t0
        if planning:
            from .planning import critical_points as _critical

            t0 = time.monotonic()
            out["critical"] = _critical(scenario, net, out["loads"])
            out["timings"]["planning"] = time.monotonic() - t0
    return out


OVERLAP_MIN_SECTIONS = 200  # from this size on the section risks take seconds: worth a helper process


def _overlap_default(scenario: Scenario, net: RoadNetwork, simulation: bool) -> bool:
    from .overlap import free_core, overlap_setting

    forced = overlap_setting()
    if forced is not None:
        return forced
    return simulation and net.n_sections >= OVERLAP_MIN_SECTIONS and free_core()


def run_one(scenario: Scenario, net: RoadNetwork, replication: int, cache=None, progress=None):
    """One replication of the simulation (what a sweep point runs)."""
    from .sim import _run_one

    return _run_one(scenario, net, replication, cache, progress)


@dataclass
class Study:
    """Everything a command computes for one scenario (see :func:`study`); ``report/`` renders it.

    Attributes
    ----------
    scenario : Scenario
    net : RoadNetwork
    loads : LoadsResult or None
        Analytic loads ξ per pair and in total (None for ``robotraffic uncertainty``).
    runs : list of SimResult or None
        One per replication (None with ``simulation=False``).
    validation : Validation or None
        Empirical against analytic loads (None without runs).
    studies : localization.study.Studies or None
        Path studies (None when the scenario has no ``localization``); ``studies.warnings``
        lists paths that leave their road sections.
    critical : list of tuple or None
        Rows of ``critical_points.csv``, most critical first.
    rule_loads : dict or None
        Loads under each rule (None: out of reach) for the summary's rule comparison; None when the
        comparison is not made.
    speed_caps : tuple or None
        ({section: binding cap}, [sections no speed helps]) from the path studies' speed limits.
    congestion : loads.congestion.CongestionPrediction or None
        The congestion fixed point (shortest-unless-occupied loads, utilisations, waits) when
        the scenario has a simulation and it needs at most :data:`CONGESTION_MAX_STATES`
        merged states; ``congestion_note`` says why it is missing.
    timings : dict
        Wall-clock seconds per stage (loads, rule_comparison, simulation, validation, localization,
        planning).
    """

    scenario: Scenario
    net: RoadNetwork
    loads: Any = None
    runs: list | None = None
    validation: Any = None
    studies: Any = None
    critical: list[tuple] | None = None
    rule_loads: dict[str, Any] | None = None
    speed_caps: tuple[dict, list] | None = None
    congestion: Any = None
    congestion_note: str | None = None
    congestion_shortest: tuple | None = None  # (node ξ, arc traversals) of the shortest ways, demand-weighted
    shortest_ways: Callable | None = field(default=None, repr=False, compare=False)  # see _shortest_ways
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def warnings(self) -> list[str]:
        """The simulation's and the path studies' warnings (what the CLI prints on stderr)."""
        out = [w for r in self.runs or [] for w in r.warnings]
        return out + list(getattr(self.studies, "warnings", None) or [])


def _stage(exc: BudgetExceeded, where: str) -> BudgetExceeded:
    if not getattr(exc, "field", None):
        exc.field = where  # the scenario section to name in the one-line error
    return exc


def study(
    scenario: Scenario,
    net: RoadNetwork | None = None,
    *,
    simulation: bool = True,
    workers: int = 1,
    progress: Callable[[str, float, float | None], None] | None = None,
    loads: bool = True,
    localization: bool | None = None,
    planning: bool = True,
    compare_rules: bool = True,
    cache: LoadsCache | None = None,
    overlap: bool | None = None,
    notice: Callable[[str], None] | None = None,
    on_loads: Callable[[LoadsResult], None] | None = None,
    congestion: bool = True,
) -> Study:
    """Compute what ``robotraffic run`` reports: loads, runs, validation, path studies, critical points.

    The command line's ``run`` is this function followed by :func:`write_report`; ``loads`` is
    ``study(sc, simulation=False, localization=False, planning=False)``, ``uncertainty`` is
    ``study(sc, loads=False, simulation=False, planning=False)``.

    Parameters
    ----------
    scenario : Scenario
    net : RoadNetwork, optional
        Built from the scenario when not given.
    simulation : bool
        False: no runs, no validation.
    workers : int
        Processes for the replications (the results do not depend on it).
    progress : callable, optional
        ``progress(stage, done, total)`` as the work advances; stage is ``"analytic loads"``
        (done/total pairs), ``"simulation"`` (simulated seconds over all replications),
        ``"congestion model"`` (iterates of the fixed point done, fractional within an iterate, over
        its bound ``max_iter``), ``"path studies"`` or ``"planning"`` (total None: no measure of the
        work).
    notice : callable, optional
        ``notice(line)``: told the loads' up-front estimate before the work when it is at least
        :data:`NOTICE_SECONDS` (not in the overlapped path, where the loads run beside the simulation).
    loads : bool
        False: no analytic loads (and so no validation, rule comparison or critical points).
    congestion : bool
        False: neither congestion model (the fixed point, the measured-q loads of validation.csv);
        ``congestion_note`` says so (``run --no-congestion``: on a fleet too small for its tasks the
        fixed point can take minutes where the simulation takes seconds).
    localization : bool, optional
        The path studies; default: when the scenario has ``localization``.
    planning : bool
        The critical points (needs the loads).
    compare_rules : bool
        The loads under the other rules for the summary's comparison (small networks only).
    cache : LoadsCache, optional
        Default the process-wide :data:`LOADS_CACHE`.
    overlap : bool, optional
        Compute the stages that do not need the simulation (loads, rule comparison, critical points) in
        one helper process while the simulation runs; the results are the same either way. Default:
        with a simulation, from :data:`OVERLAP_MIN_SECTIONS` road sections on, when a core is free (two
        or more cores and a 1-minute load average at most cores − 1: on a busy machine the helper would
        only slow the simulation down); the environment variable ``ROBOTRAFFIC_OVERLAP=0`` / ``=1``
        overrides the default.
    on_loads : callable, optional
        Called with the loads as soon as they are computed, before the rule comparison (``loads``
        sends them to its figure helper, which draws the load map meanwhile); not called when the
        loads are computed beside the simulation.

    Returns
    -------
    Study

    Raises
    ------
    BudgetExceeded
        A work limit of ``scenario.limits``; its ``field`` attribute names the scenario
        section (``loads``, ``simulation`` or ``localization``).

    Examples
    --------
    >>> import yaml, robotraffic
    >>> doc = yaml.safe_load(open("scenarios/paper-two-docks.yaml"))
    >>> doc["simulation"] = {"duration": 600}
    >>> st = robotraffic.study(robotraffic.parse_scenario(doc))
    >>> st.loads.rule, len(st.runs), st.studies is None
    ('edge-simple', 1, True)
    >>> st.runs[0].trips_frame(st.net)[["origin", "destination"]].drop_duplicates().values.tolist()
    [['A', 'C']]
    >>> sorted({row[0] for row in st.critical})       # critical points: sections and crossings
    ['node', 'section']
    """
    from .scenario import as_scenario

    scenario = as_scenario(scenario, "study")
    if net is not None:
        from .network import check_network

        check_network(net, scenario, "study(scenario, net)")
    net = net if net is not None else RoadNetwork(scenario)
    cache = cache if cache is not None else LOADS_CACHE
    say = progress or (lambda stage, done, total: None)
    timings: dict[str, float] = {}
    out = Study(scenario, net, timings=timings)
    if not congestion:
        out.congestion_note = NO_CONGESTION
    if overlap is None:
        overlap = _overlap_default(scenario, net, simulation)
    if overlap and simulation and loads:  # the helper makes the estimate first; its refusal stops the simulation
        return _study_overlapped(out, cache, say, workers, compare_rules, planning, localization)
    if loads:
        est = check_loads_budget(scenario, net, cache=cache, progress=lambda d, n: say("loads estimate", d, n))
        if notice is not None and est is not None and est.seconds >= NOTICE_SECONDS:
            notice(f"analytic loads: {est.describe()}; limits.loads_seconds {est.limit:g}")
    if loads:
        t0 = time.monotonic()
        say("analytic loads", 0, len(scenario.od_pairs()))
        try:
            out.loads = scenario_loads(scenario, net, cache=cache,
                                       progress=lambda done, total, pair: say("analytic loads", done, total))
        except BudgetExceeded as exc:
            raise _stage(exc, "loads") from None
        timings["loads"] = time.monotonic() - t0
        if on_loads is not None:
            on_loads(out.loads)
        if compare_rules:
            t0 = time.monotonic()
            out.rule_loads = rule_loads(scenario, net, out.loads, cache=cache)
            if out.rule_loads is not None:
                timings["rule_comparison"] = time.monotonic() - t0
    if loads and (simulation or "simulation" in scenario.model_fields_set):
        _congestion(out, say)
    if simulation:
        _simulate(out, workers, say)
        _validate(out, cache)
    _localization_and_planning(out, say, localization, planning)
    return out


CONGESTION_MAX_STATES = 5_000_000
"""The congestion fixed point (and the measured-q model of validation.csv) is computed unless
it needs more than this many merged states, summed over its pairs and iterates (sampled steps
count as states; ``loads.congestion.state_budget``): a budget in work, so every machine gives
the same report. The compiled enumeration does about a million states a second; the paper's
workspace needs about 9,000, scenarios/warehouse.yaml about 3 million (its fleet mode)."""

CONGESTION_MAX_SECTIONS = 300
"""...and only on networks of at most this many road sections: beyond, the fixed point of a fleet
with many pairs costs minutes (the 20 × 20 grid of bench_commands.py, 760 sections, 56 pairs: 57 s
for the fixed point and 69 s for the measured-q loads against a 33 s simulation), so a large
network is not tried at all rather than tried up to the budget; the summary says so and
``robotraffic.loads.congestion.predict_congestion`` computes it on request."""


NO_CONGESTION = "not computed: asked not to (`--no-congestion`; `study(congestion=False)`)"
"""``Study.congestion_note`` when the congestion models were switched off."""


def congestion_skipped(net: RoadNetwork) -> str | None:
    """Why the congestion models are not computed on ``net`` (too many road sections), or None."""
    if net.n_sections > CONGESTION_MAX_SECTIONS:
        return (f"not computed: {net.n_sections} road sections > study.CONGESTION_MAX_SECTIONS="
                f"{CONGESTION_MAX_SECTIONS} (robotraffic.loads.congestion.predict_congestion computes it)")
    return None


def _congestion(out: Study, say=None) -> None:
    """The congestion fixed point of the scenario's fleet (no simulation), into ``out.congestion``;
    past :data:`CONGESTION_MAX_STATES`, ``out.congestion_note`` says so instead.
    ``say("congestion model", iterates done, at most max_iter)`` as it advances."""
    from .loads.congestion import StateBudgetExceeded, predict_congestion, state_budget

    net = out.net
    if out.congestion_note == NO_CONGESTION:
        return
    out.congestion_note = congestion_skipped(net)
    if out.congestion_note:
        return
    t0 = time.monotonic()
    kwargs = {}
    if say is not None:
        kwargs["progress"] = lambda done, total: say("congestion model", done, total)
    shortest = _shortest_ways(out)
    try:
        with state_budget(CONGESTION_MAX_STATES):
            out.congestion = predict_congestion(out.scenario, net, cache=shortest.cache, **kwargs)
    except StateBudgetExceeded as exc:
        out.congestion_note = (f"not computed: {exc} (study.CONGESTION_MAX_STATES; "
                               "robotraffic.loads.congestion.predict_congestion computes it without a budget)")
        out.timings["congestion"] = time.monotonic() - t0
        return
    if say is not None:  # done: the bar ends full at the iterates made (the bound was max_iter)
        say("congestion model", out.congestion.iterations, out.congestion.iterations)
    node = np.zeros(net.n_nodes)
    arcs = np.zeros(net.n_arcs)
    for a, b, share in out.scenario.od_pairs():  # demand-weighted like the paper's ξ of node_loads.csv
        od = shortest(a, b)
        node += share * od.node_xi
        arcs += share * od.arc_traversals
    out.congestion_shortest = (node, arcs)
    out.timings["congestion"] = time.monotonic() - t0


def _simulate(out: Study, workers: int, say, check: Callable[[], None] | None = None) -> None:
    from .sim import run_replications

    scenario = out.scenario
    reps = scenario.simulation.replications
    end = scenario.simulation.effective_duration

    def advance(rep: int, now: float) -> None:
        if check is not None:
            check()
        say("simulation", rep * (end or 1) + (now if end else 1), reps * (end or 1))

    say("simulation", 0, reps * (end or 1))
    t1 = time.monotonic()
    try:
        out.runs = run_replications(scenario, out.net, workers=workers, progress=advance)
    except BudgetExceeded as exc:
        raise _stage(exc, "simulation") from None
    out.timings["simulation"] = time.monotonic() - t1


def _validate(out: Study, cache: LoadsCache) -> None:
    if out.loads is None:
        return
    from .validation import validate

    scenario, net = out.scenario, out.net
    t2 = time.monotonic()
    params = LoadsParams.of(scenario)

    def pair_loads(origin: str, destination: str):
        return cache.pair(net, out.loads.rule, params, origin, destination, seed=scenario.seed)

    models = _congestion_models(out)
    try:
        out.validation = validate(scenario, net, out.runs, out.loads, pair_loads=pair_loads, models=models)
    except BudgetExceeded as exc:
        raise _stage(exc, "loads") from None
    out.timings["validation"] = time.monotonic() - t2


def _shortest_ways(out: Study) -> Callable:
    """``f(origin, destination)`` → the pair's shortest-way loads (q = 0), memoised on the study,
    so congestion.csv's totals and validation's ``xi_shortest`` share one computation per pair;
    ``f.cache`` is the study's one shortest-way cache of the congestion models (the fixed point
    and the measured-q loads use it too)."""
    if out.shortest_ways is None:
        from .loads.congestion import shortest_way_loads
        from .shortest_ways import SswCache

        net = out.net
        first = "plan" if out.scenario.simulation.traffic_control == "avoid-deadlocks" else "shortest"
        ssw = SswCache(net)
        memo: dict = {}

        def shortest(o: str, d: str):
            if (o, d) not in memo:
                memo[(o, d)] = shortest_way_loads(net, o, d, first=first, cache=ssw)
            return memo[(o, d)]

        shortest.cache = ssw
        out.shortest_ways = shortest
    return out.shortest_ways


def _congestion_models(out: Study) -> dict | None:
    """Per-pair loads of the shortest-way, congestion (fixed point) and measured-q models for
    validation.csv (None without a simulation). The measured-q loads share the study's
    shortest-way cache and :data:`CONGESTION_MAX_STATES` (a pair past it gets no value)."""
    scenario, net = out.scenario, out.net
    if not out.runs:
        return None
    from .loads.congestion import StateBudgetExceeded, congestion_loads, measured_q, state_budget

    shortest = _shortest_ways(out)
    if congestion_skipped(net) is not None or out.congestion_note == NO_CONGESTION:  # neither congestion model
        return {"shortest": shortest, "congestion": lambda o, d: None, "congestion (measured q)": lambda o, d: None}
    first = "plan" if scenario.simulation.traffic_control == "avoid-deadlocks" else "shortest"
    mq = measured_q(net, out.runs)
    pred: dict = {}
    if out.congestion is not None and out.congestion.status == "converged":
        for od in out.congestion.per_od:
            pred.setdefault((od.origin, od.destination), od)
    memo: dict = {}
    spent = [0, CONGESTION_MAX_STATES]  # one budget for all the pairs, whenever validation asks for them

    def measured(o: str, d: str):
        if (o, d) not in memo:
            try:
                with state_budget(spent[1] - spent[0]) as now:
                    memo[(o, d)] = congestion_loads(net, o, d, mq.q, q_alt=mq.q_alt, wait_weights=mq.wait_weights,
                                                    first=first, cache=shortest.cache, seed=scenario.seed)
            except StateBudgetExceeded:
                memo[(o, d)] = None
            spent[0] += now[0]
        return memo[(o, d)]

    return {"shortest": shortest, "congestion": lambda o, d: pred.get((o, d)),
            "congestion (measured q)": measured}


def _helper_main(conn, scenario: Scenario, compare_rules: bool, planning: bool) -> None:
    """The helper process: compute the analytic stages and send ("ok", result) or ("error", exception)."""
    try:
        msg = ("ok", _analytic_stages(scenario, True, compare_rules, planning))
    except BaseException as exc:  # noqa: BLE001 - handed to the parent, which raises it
        msg = ("error", exc)
    try:
        conn.send(msg)
    finally:
        conn.close()


def _study_overlapped(out: Study, cache: LoadsCache, say, workers: int, compare_rules: bool, planning: bool,
                      localization: bool | None) -> Study:
    """:func:`study` with loads, rule comparison and critical points in a helper process during the simulation.

    The helper is a plain spawned process with a pipe (no threads in this process, so the replications'
    process pool may still fork)."""
    import multiprocessing

    scenario = out.scenario
    say("analytic loads and planning (beside the simulation)", 0, None)
    ctx = multiprocessing.get_context("spawn")
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_helper_main, args=(send, scenario, compare_rules, planning), daemon=True)
    proc.start()
    send.close()
    got: list = []

    def take(block: bool) -> None:
        if got or not (block or recv.poll()):
            return
        try:
            got.append(recv.recv())
        except EOFError:
            got.append(("error", RuntimeError("the helper process for the analytic stages ended without a result")))

    def check() -> None:  # a budget exceeded in the helper stops the simulation at once
        take(False)
        if got and got[0][0] == "error":
            exc = got[0][1]
            raise (_stage(exc, "loads") if isinstance(exc, BudgetExceeded) else exc)

    try:
        _simulate(out, workers, say, check)
        t0 = time.monotonic()
        take(True)
        check()
        out.timings["waiting for the analytic stages"] = time.monotonic() - t0
    finally:
        if proc.is_alive() and not got:
            proc.terminate()
        proc.join()
        recv.close()
    res = got[0][1]
    out.loads = res["loads"]
    out.rule_loads = res.get("rule_loads")
    out.critical = res.get("critical")
    out.timings.update(res["timings"])
    put_loads(cache, scenario, out.net, out.loads)
    if out.rule_loads:
        for other in out.rule_loads.values():
            if other is not None and other is not out.loads:
                put_loads(cache, scenario, out.net, other)
    _congestion(out, say)
    _validate(out, cache)
    _localization_and_planning(out, say, localization, False)
    return out


def _localization_and_planning(out: Study, say, localization: bool | None, planning: bool) -> None:
    scenario, net = out.scenario, out.net
    timings = out.timings
    if localization is None:
        localization = scenario.localization is not None
    if localization:
        from .localization.study import run_studies

        say("path studies", 0, None)
        t3 = time.monotonic()
        try:
            out.studies = run_studies(scenario, net)
        except BudgetExceeded as exc:
            raise _stage(exc, "localization") from None
        if out.studies.speed_limits:
            from .planning import binding_speed_limits

            out.speed_caps = binding_speed_limits(scenario, net, out.studies.speed_limits)
        timings["localization"] = time.monotonic() - t3
    if planning and out.loads is not None:
        from .planning import critical_points as _critical

        say("planning", 0, None)
        t4 = time.monotonic()
        out.critical = _critical(scenario, net, out.loads)
        timings["planning"] = time.monotonic() - t4


def critical_points(scenario: Scenario, net: RoadNetwork | None = None, loads=None) -> list[tuple]:
    """Critical points: road sections and crossings ranked by load × violation probability.

    The rows of ``critical_points.csv`` (element_type, element, xi, p_violation, score,
    recommendation), most critical first; :func:`robotraffic.planning.critical_points` with
    the analytic loads computed (through the loads cache) when not given.

    Parameters
    ----------
    scenario : Scenario
    net : RoadNetwork, optional
        Built from the scenario when not given.
    loads : LoadsResult, optional
        The analytic loads ξ weighting each element; computed when not given.

    Returns
    -------
    list of tuple
        (element_type, element, xi, p_violation, score, recommendation), highest score first.

    Examples
    --------
    >>> from robotraffic import critical_points, load_scenario
    >>> rows = critical_points(load_scenario("scenarios/paper-two-docks.yaml"))
    >>> len(rows), len(rows[0])                       # 14 sections and 7 crossings, 6 columns
    (21, 6)
    >>> scores = [r[4] for r in rows]
    >>> scores == sorted(scores, reverse=True)
    True
    """
    from .planning import critical_points as _critical

    net = net if net is not None else RoadNetwork(scenario)
    loads = loads if loads is not None else scenario_loads(scenario, net)
    return _critical(scenario, net, loads)


def write_report(
    folder: str | Path,
    result: Study,
    *,
    figures: bool = True,
    scenario_file: str | None = None,
    argv: list[str] | None = None,
    replay: bool = False,
) -> Path:
    """Write the report folder of a :class:`Study` (what ``robotraffic run`` writes), atomically.

    Parameters
    ----------
    folder : path-like
        The report folder; replaced as a whole (written to a temporary folder and renamed).
    result : Study
        From :func:`study`.
    figures : bool
        False: no PNG figures (faster).
    scenario_file : str, optional
        Recorded in ``manifest.json`` with its sha256.
    argv : list of str, optional
        The command line recorded in ``manifest.json`` and in the summary's "Reproduce".
    replay : bool
        Also ``replay.html`` and ``figures/replay.gif`` (``run --replay``); the study's runs
        must have recorded their hops (``simulation.record: [hops]``, docs/replay.md).

    Returns
    -------
    pathlib.Path
        The folder.

    Examples
    --------
    >>> import tempfile, yaml, robotraffic
    >>> doc = yaml.safe_load(open("scenarios/paper-two-docks.yaml"))
    >>> doc["simulation"] = {"duration": 300}
    >>> st = robotraffic.study(robotraffic.parse_scenario(doc))
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     folder = robotraffic.write_report(Path(tmp) / "report", st, figures=False)
    ...     [(folder / f).is_file() for f in ("summary.md", "trips.csv", "edge_loads.csv", "critical_points.csv")]
    [True, True, True, True]
    """
    from .report import write_report as _write

    return _write(folder, result, scenario_file=scenario_file, argv=argv or [], figures=figures, replay=replay)
