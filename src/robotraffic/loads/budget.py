"""The time budget of ``method: auto``: projected state counts and the up-front estimate.

Two things keep ``robotraffic loads`` on a warehouse-scale layout within
``limits.loads_seconds`` (docs/loads.md, "Auto's time budget"):

* :func:`projected_states`, a cheap early projection of the merged state count of the exact
  enumeration from the growth of its first layers, so that ``auto`` does not spend seconds per
  pair enumerating towards ``limits.auto_exact_states`` when the count is predictably far above
  it. The projection is a decision rule only (exact or Monte Carlo); it depends on the layer
  sizes, never on the clock, so the same scenario always takes the same path.
* :func:`estimate_loads`, the up-front estimate of the wall-clock seconds a scenario's loads
  need: probes of the exact enumeration (the same projection), pilot Monte Carlo trips for the
  per-trip cost and the trips the precision target needs. ``study`` refuses a scenario whose
  estimate exceeds ``limits.loads_seconds`` before any expensive work, and ``robotraffic check``
  prints it. The estimate is timed, so it decides only whether to start, never what is computed.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import BudgetExceeded

__all__ = [
    "projected_states", "extrapolated_states", "PROJECTION_LAYERS", "PROJECTION_MIN_GROWTH", "PROJECTION_MIN_STATES", "PROJECTION_MARGIN",
    "StatesProjected", "trips_for_target", "CHECK_EVERY", "PairEstimate", "LoadsEstimate", "estimate_loads",
    "PROBE_STATES", "PROBE_PAIRS", "PILOT_TRIPS", "PILOT_SECONDS",
]

PROJECTION_LAYERS = 6
"""Layers ahead that :func:`projected_states` extrapolates."""
PROJECTION_MIN_GROWTH = 1.8
"""Smoothed growth per layer from which the projection extrapolates (below it: the layers are
near their peak and no projection is made)."""
PROJECTION_MIN_STATES = 1_000
"""States expanded before any projection (early layers are too small to measure growth)."""
PROJECTION_MARGIN = 2.0
"""``auto`` gives up the exact enumeration when the projection exceeds this many times
``limits.auto_exact_states``."""

CHECK_EVERY = 1_000
"""Monte Carlo under ``auto`` checks its precision target after every this many trips."""

PROBE_STATES = 20_000
"""States the estimate's probe of one pair's exact enumeration expands at most."""
PROBE_PAIRS = 12
"""Pairs probed by the estimate at most (evenly spread over the pairs; the rest extrapolated)."""
PILOT_TRIPS = 200
"""Monte Carlo trips the estimate samples per probed pair to time a trip and guess the spread
(a tenth of them first; when those take more than :data:`PILOT_SECONDS`, they are the pilot)."""
PILOT_SECONDS = 0.25


class StatesProjected(BudgetExceeded):
    """The exact enumeration gave up early: its projected state count is far above the limit."""

    def __init__(self, message: str, *, states: int, projected: float):
        super().__init__(message)
        self.states = states
        self.projected = projected


def projected_states(layers: list[int]) -> float:
    """Projected merged state count of an exact enumeration from its first layers.

    With C the states expanded so far (the sum of ``layers``), L the last layer and the
    smoothed growth g = √(L_k / L_{k-2}) (two layers, which evens out the odd-even rhythm of
    grids), the projection is

        P = C + L (g + g² + … + g^J),   J = :data:`PROJECTION_LAYERS`,

    made only while g ≥ :data:`PROJECTION_MIN_GROWTH` and C ≥ :data:`PROJECTION_MIN_STATES`
    (else P = C). Layer sizes rise and fall (a bell: trips run out of unused sections), and the
    growth falls as they near their peak, so while g is large P is below the final count. Measured
    on every pair of 3 × 3 to 5 × 6 grids, 3 × 3 to 4 × 5 halls and the bundled scenarios, both
    simple rules (totals up to 200,191 states): P never exceeded the final count; on the 296-node
    LIF hall (tests/data/lif-hall.json) P passes 800,000 after about 7,000-15,000 states
    (the enumeration would need millions).

    Parameters
    ----------
    layers : list of int
        Merged states per layer, in order (layer 0: the origin).

    Returns
    -------
    float
        Projected states (at least the states so far).
    """
    c = float(sum(layers))
    if len(layers) < 3 or c < PROJECTION_MIN_STATES or layers[-3] <= 0:
        return c
    last = float(layers[-1])
    g = math.sqrt(last / layers[-3])
    if g < PROJECTION_MIN_GROWTH:
        return c
    return c + last * sum(g ** j for j in range(1, PROJECTION_LAYERS + 1))


def extrapolated_states(layers: list[int]) -> float:
    """Estimated final state count of an enumeration stopped after ``layers`` (the estimate only).

    The smoothed growth g = √(L_k / L_{k-2}) falls about linearly once the layers near their
    peak; with δ its mean fall per layer over the last five layers the next layers are taken as
    L_{k+j} = L_{k+j-1} (g − jδ) until the factor reaches 0 or a layer falls below one state.
    Returns ``inf`` when g does not fall (no end in sight) and the states so far when there are
    fewer than seven layers. On the 5 × 5 grid and the 4 × 5 hall, from 10,000-30,000 states,
    it is within a factor 2.1 of the final count (docs/loads.md).
    """
    c = float(sum(layers))
    if len(layers) < 7:
        return c
    g = [math.sqrt(layers[i] / layers[i - 2]) for i in range(len(layers) - 5, len(layers)) if layers[i - 2] > 0]
    if len(g) < 5:
        return c
    delta = (g[0] - g[-1]) / 4
    if delta <= 1e-3:
        return math.inf
    last, r, total = float(layers[-1]), g[-1], c
    for _ in range(100_000):
        r -= delta
        if r <= 0 or last < 1:
            break
        last *= r
        total += last
    return total


def trips_for_target(spread: float, se_target: float, cap: int, check_every: int = CHECK_EVERY) -> int:
    """Trips until the largest standard error of node ξ is at most ``se_target``.

    ``spread`` is max_u ξ_u (1 − ξ_u) (at most 1/4); the standard error after N trips is
    √(ξ(1 − ξ)/N), so N = spread / se_target², rounded up to the next check (``check_every``),
    at most ``cap``.
    """
    if se_target <= 0:
        return cap
    n = math.ceil(max(spread, 0.0) / se_target ** 2)
    n = max(check_every, check_every * math.ceil(n / check_every))
    return min(cap, n)


@dataclass
class PairEstimate:
    """The estimate of one probed pair."""

    origin: str
    destination: str
    plan: str  # "exact", "markov", "monte-carlo", "exact, then monte-carlo"
    seconds: float
    states: float = 0.0  # exact: states (projected where the probe did not finish)
    given_up_after: int = 0  # auto: states after which the projection gives up the exact attempt
    trips: int = 0  # monte-carlo: trips expected
    trip_seconds: float = 0.0
    steps_per_trip: float = 0.0


@dataclass
class LoadsEstimate:
    """The up-front estimate of a scenario's loads (see :func:`estimate_loads`).

    Attributes
    ----------
    seconds : float
        Estimated wall-clock seconds of the whole loads computation (probes included).
    limit : float
        ``limits.loads_seconds``.
    pairs : int
        Origin-destination pairs; ``probed`` of them were measured, the rest extrapolated.
    known : dict
        Pair index → :class:`~robotraffic.loads.ODLoads` for pairs the probe computed completely
        (exactly what :func:`~robotraffic.loads.od_loads` returns), to be reused.
    """

    seconds: float
    limit: float
    pairs: int
    probed: int
    rule: str
    method: str
    items: list[PairEstimate] = field(default_factory=list)
    known: dict = field(default_factory=dict)
    probe_seconds: float = 0.0

    @property
    def exceeds(self) -> bool:
        return self.seconds > self.limit

    def counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for it in self.items:
            out[it.plan] = out.get(it.plan, 0) + 1
        return out

    def describe(self) -> str:
        """One line: the estimate, how it was reckoned, and the limit."""
        plans = ", ".join(f"{k} {v}" for k, v in sorted(self.counts().items()))
        mc = [it for it in self.items if it.trips]
        parts = [f"about {_secs(self.seconds)} for {self.pairs} pair{'s' if self.pairs != 1 else ''}"]
        if self.probed < self.pairs:
            parts.append(f"{self.probed} probed ({plans}), the rest extrapolated")
        else:
            parts.append(plans)
        if mc:
            trips = np.mean([it.trips for it in mc])
            ms = 1e3 * np.mean([it.trip_seconds for it in mc])
            steps = np.mean([it.steps_per_trip for it in mc])
            parts.append(f"the monte-carlo ones about {trips:,.0f} trips a pair of {steps:.0f} steps at {ms:.2f} ms a trip")
        ex = [it for it in self.items if it.states and it.plan == "exact"]
        if ex:
            parts.append(f"the exact ones up to about {max(it.states for it in ex):,.0f} states a pair")
        gave_up = [it.given_up_after for it in self.items if it.given_up_after]
        if gave_up:
            span = f"{min(gave_up):,}" + (f"-{max(gave_up):,}" if max(gave_up) > min(gave_up) else "")
            parts.append(f"exact attempts given up by projection after {span} states")
        return "; ".join(parts)

    def advice(self) -> str:
        """What to change so that the loads fit the limit."""
        mc = any(it.trips for it in self.items)
        if self.method == "monte-carlo":
            return "lower loads.samples, use loads.method: auto with a larger loads.se_target, or raise limits.loads_seconds"
        if mc and self.method == "auto":
            return "raise loads.se_target (fewer trips), lower loads.samples (the trip cap), or raise limits.loads_seconds"
        if self.method == "auto":  # every pair exact under auto
            return "set loads.eps > 0 to prune, use loads.method: monte-carlo, or raise limits.loads_seconds"
        return "set loads.eps > 0 to prune, use loads.method: auto or monte-carlo, or raise limits.loads_seconds"

    def error(self, where: str = "") -> BudgetExceeded:
        exc = BudgetExceeded(f"{where}the loads need {self.describe()}; that is more than "
                             f"limits.loads_seconds={self.limit:g}; {self.advice()}")
        exc.field = "limits.loads_seconds"
        return exc


def _secs(x: float) -> str:
    return f"{x:,.0f} s" if x >= 10 else f"{x:.2g} s"


def _probe_indices(n: int, k: int) -> list[int]:
    if n <= k:
        return list(range(n))
    return sorted({int(round(i * (n - 1) / (k - 1))) for i in range(k)})


def estimate_loads(scenario, net, *, rule: str | None = None, method: str | None = None,
                   probe_pairs: int = PROBE_PAIRS, progress=None, cached=None) -> LoadsEstimate:
    """Estimate the seconds :func:`~robotraffic.loads.analytic_loads` needs for ``scenario``.

    Up to ``probe_pairs`` pairs (evenly spread) are probed:

    * memoryless rule, method exact or auto: the pair is solved (it is the computation; kept in
      ``known``), its seconds measured;
    * simple rule, exact or auto: the enumeration runs up to :data:`PROBE_STATES` states with
      the projection of :func:`projected_states`. Finished: kept in ``known``. Given up by the
      projection (auto): the exact attempt costs what the probe cost, then Monte Carlo. Else the
      cost per state of the probe times the projected states (at most the limit);
    * Monte Carlo (method monte-carlo, or auto past the exact limit): :data:`PILOT_TRIPS` pilot
      trips (after one warm-up trip, so a first compile is not counted; 20 where those take more
      than :data:`PILOT_SECONDS`) give the seconds per trip and the spread max ξ(1 − ξ); the
      trips are ``loads.samples`` (monte-carlo) or :func:`trips_for_target` (auto with
      ``loads.se_target``).

    The estimate is the probed pairs' seconds scaled to all pairs, plus the probes' own time
    where their work is not reused. ``progress(done, total)`` is called after each probed pair;
    ``cached(i)`` gives pair i's loads where they are known already (then it costs nothing), else None.
    """
    from . import MEMORYLESS_RULES, loads_seed, od_loads
    from .montecarlo import monte_carlo_loads

    cfg, lim = scenario.loads, scenario.limits
    rule = rule or cfg.rule
    method = method or cfg.method
    pairs = scenario.od_pairs()
    seeds = loads_seed(scenario.seed, len(pairs))
    idx = _probe_indices(len(pairs), probe_pairs)
    se_target = getattr(cfg, "se_target", 0.0) if method == "auto" else 0.0
    est = LoadsEstimate(seconds=0.0, limit=lim.loads_seconds, pairs=len(pairs), probed=len(idx), rule=rule,
                        method=method)
    t_all = time.monotonic()
    kw = dict(rule=rule, method=method, eps=cfg.eps, samples=cfg.samples, max_states=lim.max_states,
              auto_exact_states=lim.auto_exact_states, max_samples=lim.max_samples, max_steps=lim.max_steps,
              se_target=se_target)
    warmed = False
    wasted = 0.0
    per_pair = 0.0
    for i in idx:
        a, b, share = pairs[i]
        if cached is not None and cached(i) is not None:
            est.items.append(PairEstimate(a, b, "known", 0.0))
            continue
        if method in ("exact", "auto") and rule in MEMORYLESS_RULES:
            t0 = time.monotonic()
            est.known[i] = od_loads(net, a, b, seed=seeds[i], share=share, **kw)
            sec = time.monotonic() - t0
            est.items.append(PairEstimate(a, b, "markov", sec, states=est.known[i].states))
            per_pair += sec
            if progress is not None:
                progress(len(est.items), len(idx))
            continue
        item = PairEstimate(a, b, "exact", 0.0)
        need_mc = method == "monte-carlo"
        if method in ("exact", "auto"):
            limit = lim.max_states if method == "exact" else min(lim.auto_exact_states, lim.max_states)
            t0 = time.monotonic()
            try:
                res = od_loads(net, a, b, seed=seeds[i], share=share, probe_states=PROBE_STATES, **kw)
            except StatesProjected as exc:  # auto gives up here in the real run too
                sec = time.monotonic() - t0
                item.plan, item.states, item.seconds = "exact, then monte-carlo", exc.projected, sec
                item.given_up_after = exc.states
                wasted += sec  # the real run repeats the attempt
                need_mc = True
            except BudgetExceeded as exc:  # the probe's budget: extrapolate
                sec = time.monotonic() - t0
                states = getattr(exc, "states", PROBE_STATES) or PROBE_STATES
                projected = max(getattr(exc, "projected", states), extrapolated_states(getattr(exc, "layers", [])),
                                states)
                wasted += sec
                item.states = projected
                item.seconds = sec / states * min(projected, limit)
                if projected > limit:
                    if method == "exact":  # the real run stops at max_states with an error
                        item.seconds = sec / states * limit
                    else:
                        item.plan = "exact, then monte-carlo"
                        need_mc = True
            else:
                sec = time.monotonic() - t0
                est.known[i] = res
                item.states, item.seconds = res.states, sec
        if need_mc:
            if not warmed:
                monte_carlo_loads(net, a, b, rule, samples=1, seed=0, max_steps=lim.max_steps)
                warmed = True
            t0 = time.monotonic()
            n_pilot = PILOT_TRIPS // 10  # a slow sampler (the uncompiled fallback on a large layout) stops here
            pilot = monte_carlo_loads(net, a, b, rule, samples=n_pilot, seed=seeds[i], max_steps=lim.max_steps)
            if time.monotonic() - t0 < PILOT_SECONDS:
                t0 = time.monotonic()
                n_pilot = PILOT_TRIPS
                pilot = monte_carlo_loads(net, a, b, rule, samples=n_pilot, seed=seeds[i], max_steps=lim.max_steps)
            sec = time.monotonic() - t0
            wasted += sec
            xi = np.asarray(pilot.node_xi)
            spread = float(np.max(xi * (1 - xi))) if len(xi) else 0.25
            trips = cfg.samples if method == "monte-carlo" else trips_for_target(spread, se_target, cfg.samples)
            item.trips = trips
            item.trip_seconds = sec / n_pilot
            item.steps_per_trip = pilot.states / n_pilot
            item.seconds += item.trip_seconds * trips
            if method == "monte-carlo":
                item.plan = "monte-carlo"
        est.items.append(item)
        per_pair += item.seconds
        if progress is not None:
            progress(len(est.items), len(idx))
    est.probe_seconds = time.monotonic() - t_all
    scale = len(pairs) / max(1, len(idx))
    est.seconds = per_pair * scale + wasted
    return est
