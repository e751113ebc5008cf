"""The congestion fixed point: loads, utilisations, blocking and waits of a fleet without simulating it.

:func:`predict_congestion` iterates, damped: congestion ξ of every pair for the current q
(:mod:`.decisions`), the flows, the holds (hold-and-wait, spill-back), q per (arrival arc, section)
from the occupancy laws (:mod:`.blocking`), diverted robots meeting their blocker again (:mod:`.remeet`),
avoid-deadlocks' refusals (:mod:`.refusals`), fleet mode's empty trips (:mod:`.dispatch`), until q settles
or a utilisation reaches 1 (docs/loads.md, "Predicted q").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...network import RoadNetwork
from ...shortest_ways import SswCache
from . import blocking as _blocking_mod
from . import refusals as _refusals_mod
from . import fluctuation as _fluctuation_mod
from . import remeet as _remeet_mod
from .blocking import (
    _end_wait_variance,
    _first_release,
    _occupancy_law,
    _occupancy_tail,
    _own_mix,
    _p_within,
    _residual_hold,
    _spill_back,
)
from .decisions import StateBudgetExceeded, _Decisions, congestion_loads, shortest_way_loads
from .dispatch import empty_trip_shares
from .refusals import _admitted_rates, _refusal_holds, _Refusals
from .remeet import _Remeet


@dataclass
class CongestionPrediction:
    """The fixed point of :func:`predict_congestion`: loads, utilisations, blocking, waits.

    Attributes
    ----------
    status : str
        ``converged``; ``saturated`` (a utilisation reached 1: the figures are those of the
        last iterate and must not be read as a steady state); ``not converged`` (the damped
        iteration ran out of ``max_iter``).
    per_od : list of CongestionLoads
        The pairs (fleet mode: the loaded pairs, then the empty trips ``kind="empty"``).
    rates : list of float
        Trips per second of each entry of ``per_od``.
    q : ndarray (n_arcs + 1, n_arcs)
        Predicted q(b, a) (row b + 1).
    hold : ndarray (n_arcs,)
        Mean seconds a robot holds each section direction (travel, crossing before it under
        avoid-deadlocks, and the waits at its end while it keeps it).
    arc_utilisation, node_utilisation : ndarray
        Busy fraction per section direction's slot (single-lane sections: the shared slot) and
        per capacity-limited node (NaN elsewhere), per lane/place.
    node_wait : ndarray (n_arcs,)
        Mean seconds waited at the end of each arc to enter the node ahead.
    decision_wait : ndarray (n_arcs + 1,)
        Mean seconds waited per decision after arriving by b (row b + 1) for a section.
    trip_time, trip_wait : ndarray
        Predicted mean trip time and mean wait per entry of ``per_od``, seconds.
    iterations : int
    saturated : list of str
        Names of the places whose utilisation reached 1.
    """

    status: str
    per_od: list
    rates: list
    kinds: list
    q: np.ndarray
    hold: np.ndarray
    arc_utilisation: np.ndarray
    node_utilisation: np.ndarray
    node_wait: np.ndarray
    decision_wait: np.ndarray
    trip_time: np.ndarray
    trip_wait: np.ndarray
    iterations: int
    arrival_rate: float
    saturated: list = field(default_factory=list)
    history: list = field(default_factory=list)
    terms: dict = field(default_factory=dict)  # intermediate arrays of the last iterate (diagnostics)
    noise: float = 0.0  # largest Monte Carlo standard error σ of q over the turns (0: every pair enumerated)
    within_noise: bool = False  # converged: the last change of q within the sampled pairs' noise, not below tol
    fluctuation: dict = field(default_factory=dict)  # the coherent fluctuation's average (:mod:`.fluctuation`)
    fluctuation_mean_field: tuple | None = None  # (trip_time, trip_wait) of the mean field, when averaged

    @property
    def status_text(self) -> str:
        """``status``, saying when convergence is within the Monte Carlo noise of the sampled pairs."""
        if self.status == "converged" and self.within_noise:
            return f"converged within the Monte Carlo noise σ = {self.noise:.1e}"
        return self.status

    @property
    def max_utilisation(self) -> float:
        vals = [float(np.nanmax(self.arc_utilisation))]
        if np.isfinite(self.node_utilisation).any():
            vals.append(float(np.nanmax(self.node_utilisation)))
        return max(vals)

    def node_xi(self, kind: str | None = None) -> dict:
        """(origin, destination) -> node ξ of the entries of ``per_od`` (of one kind)."""
        return {(od.origin, od.destination): od.node_xi for od, k in zip(self.per_od, self.kinds)
                if kind is None or k == kind}


NOISE_Z = 4.0
"""With sampled pairs, the iteration stops once every change of q is within NOISE_Z noise standard deviations."""


OWN_DIRECTION_WAITS = True
"""Whether the own stream's π0 on a single-lane arrival arc b counts only the waits behind a robot of b's own
direction (share λ_b H_b / (λ_b H_b + λ_o H_o) of the slot's occupancy): a robot that waited for a robot coming
the other way is not right behind the robot ahead of it. On a toy spur (tests/test_congestion_correlations.py)
q 0.110 → 0.065 against 0.062 ± 0.002 simulated at 0.01 trips/s; on a stranger's ladder the node error 0.0147 →
0.0058 (docs/loads.md)."""

FEEDER_SPACING = True
"""Whether the robots entering an arrival arc b of several lanes from a one-lane section f count as spaced by f
(:func:`.blocking._own_mix`): the robot behind entered f only after the one ahead left it. Only the gap's lower
bound is kept (G ≥ the time to cross f, plus an exponential part): the atom of robots that queued for f right
behind the one ahead (G exactly that time) over-predicted q on the two-lane halls (4 × 4 at 0.9 trips/s: node
error 0.0108 without feeders, 0.0137 with the atom, 0.0101 without it), which is not understood (docs/loads.md)."""

HEAD_ON = True
"""Whether, under avoid-deadlocks, q of a single-lane section a seen from a single-lane arrival arc b leaves out
the robots coming the other way on a that go on into b (the control never lets two robots face each other so)."""

HELD_FIRST = True
"""Whether the other candidates' refusals are taken given a* held (:meth:`.refusals._Refusals.probabilities`'
third table) with the probability that a* was held rather than refused."""


def decision_inputs(t: int, q: np.ndarray, wait_rate: np.ndarray, meet: dict, ref: dict | None, ref_alt: dict,
                    ref_held: dict, star: dict, ref_hold: dict) -> tuple:
    """What the decisions of the trips to t see in an iterate of the fixed point: (not-free probability of
    the first section a*, of the other candidates, release rates as another candidate, as a* (None: the same)),
    arrays (n_arcs + 1, n_arcs).

    * a*: occupied (q), or held by the robot that blocked this one earlier where their ways merge again
      (``meet[t]``, :mod:`.remeet`), or (avoid-deadlocks) free and refused (``ref[t]``):
      1 − (1 − q)(1 − p_t)(1 − r_t);
    * the others: occupied or refused; looked at because a* was not free, which
      was held by a robot with probability π = q / P(a* not free), and then the refusal given a* held
      (``ref_held[t]``: its holders are there, not a Poisson number of them), else the plain one.
    """
    q_met = 1 - (1 - q) * (1 - meet[t]) if t in meet else q
    if ref is None or t not in ref:
        return q_met, q, wait_rate, None
    q_first = 1 - (1 - q_met) * (1 - ref[t])
    alt_ref = ref_alt[t]
    if HELD_FIRST and t in star:
        rows = np.flatnonzero(star[t] >= 0)
        pi_held = np.zeros(q.shape[0])
        qa_, qf_ = q[rows, star[t][rows]], q_first[rows, star[t][rows]]
        pi_held[rows] = np.divide(qa_, qf_, out=np.zeros_like(qa_), where=qf_ > 0)
        alt_ref = pi_held[:, None] * ref_held[t] + (1 - pi_held[:, None]) * ref_alt[t]
    return (q_first, 1 - (1 - q) * (1 - alt_ref), *_admitted_rates(wait_rate, ref[t], alt_ref, q, ref_hold[t]))


def _mc_sigma_q(per_od: list, rates: list, turn_keys, hold: np.ndarray, opposite: list) -> dict:
    """Monte Carlo standard error of the others' occupancy term of q(b, a) from the sampled pairs.

    A trip traverses a section direction at most once (its sections are used once), so the indicator
    X_k = 1[the trip takes a, not from b] of pair k is Bernoulli with mean p_k = T_k(a) − T_k(b, a) and
    the estimate of the others' occupancy (λ_a − λ_{b,a}) H_a = H_a Σ_k r_k p_k from N_k sampled trips
    has variance H_a² Σ_k r_k² p_k (1 − p_k) / (N_k − 1) (enumerated pairs: 0). A single-lane section
    adds the opposite direction's H_o² Σ_k r_k² T_k(o) (1 − T_k(o)) / (N_k − 1). Returns (b, a) → σ.
    """
    var: dict = {}
    sampled = [(od, r) for od, r in zip(per_od, rates) if od.method == "monte-carlo" and od.trips_enumerated > 1]
    if not sampled:
        return var
    for b, a in turn_keys:
        v = 0.0
        for od, r in sampled:
            n = od.trips_enumerated - 1
            p_k = min(max(float(od.arc_traversals[a]) - od.turns.get((b, a), 0.0), 0.0), 1.0)
            v += r * r * hold[a] ** 2 * p_k * (1 - p_k) / n
            o = opposite[a]
            if o >= 0:
                t_o = min(max(float(od.arc_traversals[o]), 0.0), 1.0)
                v += r * r * hold[o] ** 2 * t_o * (1 - t_o) / n
        var[(b, a)] = math.sqrt(v)
    return var


RHO_CAP = 0.99
"""Utilisations above this are capped inside the wait formulas (the iterate is then flagged)."""
# fleet mode without a backlog: empty trips by the simulation's dispatch (`empty_trip_shares`); False: the plain
# destination-to-origin mixture, as before 2026-12-24 (kept for tests/test_stranger7.py's comparison)
EMPTY_BY_DISPATCH = True
# the spill-back overlap only between robots bound for the same exit (`_spill_back`); False: for every robot, as
# before 2026-12-24 (kept for tests/test_congestion.py's comparison on a fork)
SAME_EXIT = True
# the overlap less the other streams' work arriving at the node ahead during the entry wait (`_spill_back`'s
# others_busy); False: the overlap of the tandem, as before 2026-12-24 (seventh session)
OTHERS_ARRIVE = True
# the remaining hold of an occupied section from its end wait as two waits in turn, for the node ahead and then for
# an exit (`_residual_hold`); False: one wait with the probability of either, as before 2026-12-24 (seventh session)
END_WAIT_PARTS = True
# behind a section b of several lanes, q of a one-lane a counts the robot ahead still waiting at b's end for an exit
# only as the own stream's share of a's holders (a is then held by another, already among the others); False: in full,
# as before 2026-12-24 (seventh session) — that made a merge of two two-lane feeders fold at ρ = 0.65
AHEAD_WAITING = True
SATURATED_ITERATIONS = 3
"""A utilisation at or above 1 in this many consecutive iterates ends the iteration: ``saturated``."""

KEEP_STATES = 1_000_000
"""Stored states (and candidate sets) the pairs' decisions keep between iterates, summed over the pairs: about
1 kB each, so about 1 GB. Past it a pair's are freed after its enumeration and rebuilt the next iterate (time,
not memory; the same numbers). Kept without a bound they reached 24 GB on a stranger's four grids joined by
single-lane bridges (260 sections, 240 pairs plus their empty trips) by the third iterate."""


def predict_congestion(
    scenario,
    net: RoadNetwork | None = None,
    *,
    arrival_rate: float | None = None,
    damping: float = 0.7,
    tol: float = 1e-5,
    max_iter: int = 200,
    eps: float = 1e-9,
    max_states: int = 200_000,
    samples: int = 20_000,
    cache: SswCache | None = None,
    progress=None,
    fluctuation: bool = True,
) -> CongestionPrediction:
    """Congestion ξ, blocking and waits of a scenario's fleet without simulating it.

    The fixed point below (its mean field), then in open mode, when it converged, the pairs' trip
    times and waits averaged over the coherent fluctuation of the fleet's size (``fluctuation``;
    :mod:`.fluctuation`: the fixed point solved at a few more rates, the law of the number of robots
    under way from their populations; ``prediction.fluctuation`` says what was done). The loads, q,
    holds, utilisations and waits per section are the mean field's.

    ``progress(done, max_iter)``, optional, is called after every pair of every iterate with the
    iterates done so far (fractional within an iterate); ``max_iter`` bounds the iterates (the
    fluctuation's fixed points report no progress of their own).
    """
    net = net or RoadNetwork(scenario)
    cache = cache or SswCache(net)
    kw = dict(damping=damping, tol=tol, max_iter=max_iter, eps=eps, max_states=max_states, samples=samples,
              cache=cache)
    fp = _mean_field(scenario, net, arrival_rate=arrival_rate, progress=progress, **kw)
    if not (fluctuation and _fluctuation_mod.COHERENT_FLUCTUATION and scenario.simulation.mode == "open"
            and fp.status == "converged"):
        return fp
    try:
        info = _fluctuation_mod.coherent_average(
            fp, net, lambda rate: _mean_field(scenario, net, arrival_rate=rate, progress=None, start=fp, **kw))
    except StateBudgetExceeded as exc:
        info = {"applied": False, "reason": _fluctuation_mod.STATE_BUDGET,
                "note": f"the fluctuation's fixed points not computed: {exc}"}
    if info.get("applied"):
        fp.fluctuation_mean_field = (fp.trip_time, fp.trip_wait)
        fp.trip_time, fp.trip_wait = info.pop("trip_time"), info.pop("trip_wait")
    fp.fluctuation = info
    return fp


def _mean_field(
    scenario,
    net: RoadNetwork,
    *,
    arrival_rate: float | None,
    damping: float,
    tol: float,
    max_iter: int,
    eps: float,
    max_states: int,
    samples: int,
    cache: SswCache,
    progress,
    start: CongestionPrediction | None = None,
) -> CongestionPrediction:
    """The fixed point of :func:`predict_congestion` at one rate (its mean field).

    ``start``: a converged fixed point of the same scenario at a nearby rate whose damped state (q, the
    release rates, the refusals and re-meetings, the holds) the iteration starts from instead of an empty
    network — the fluctuation's fixed points at λ (1 ± 2 %) start from the one at λ and need fewer iterates
    to the same tolerance (open mode only: fleet mode's dispatch state is not carried).

    The fixed point (docs/loads.md, "Congestion loads") iterates, damped:

    1. congestion ξ of every pair for the current q (exact merged states; Monte Carlo when
       a pair needs more than ``max_states``), giving per trip the traversals of every turn
       (b → a), the decisions and the expected all-occupied waits;
    2. flows λ_{b,a} = Σ_k λ_k turns_k(b, a), λ_a = Σ_b λ_{b,a}; node flows λ_x;
    3. holding times, inner-iterated: a capacity-limited node x is held for its crossing time
       (hold-and-wait: plus the wait for an exit, spent in x); a section direction a for
       its travel time l_a / v (avoid-deadlocks: plus the crossing before it, the exit being
       taken with the node) plus the waits at its end while the robot keeps it — for the
       node ahead, and (avoid-deadlocks) for an exit of it: *hold-and-wait*, so waits
       propagate upstream. Utilisation ρ = λ H / lanes.
    4. q(b, a) = P(a is not free for a robot arriving by b) for lanes = 1:
       ρ_a − λ_{b,a} H_a + P_own(b, a): the other streams as seen by a Poisson observer,
       plus the robot before it on b, which went to a with probability λ_{b,a} / λ_b and is
       still there when G = e + pre_b + l_b / v < H_a (e the idle time of b after it left: 0 when
       a robot was waiting for b, else Exp(λ_b); pre_b the crossing before b under
       avoid-deadlocks). Lanes c > 1: q = P(N ≥ c) + P(N = c − 1) P_own, N the others'
       occupancy in c places whose blocked arrivals queue with probability φ (the share of
       the robots that found a occupied and queued for it): π_n ∝ A^n/n! up to c, then
       geometric with ratio φA/c — Erlang's loss law at φ = 0, his delay law at φ = 1, A set
       by the carried load. Single-lane sections add the probability that the opposite direction holds
       the lock, and on a single-lane b π0 counts only the waits behind b's own direction
       (:data:`OWN_DIRECTION_WAITS`); robots entering b of several lanes from a one-lane section are
       spaced by it (:data:`FEEDER_SPACING`). A robot that turned off at an earlier decision finds its
       blocker again where their ways merge (:mod:`.remeet`). Origins (Poisson appearances): q = ρ_a.
    5. waits: entering node x from a, W = q_x(a) R_x / (1 − ρ_x) (Pollaczek–Khinchine with
       the arrival's own probability of finding x busy, R_x the residual holding time);
       all candidates occupied, 1 / Σ_c (1 − ρ_c) / R_c (the first of them to free). On a
       section of several lanes the wait to enter it and the wait at its end overlap
       (:func:`_spill_back`: max(X, Y) in all, not X + Y); the overlap is neither held nor counted twice.
    6. avoid-deadlocks: a free section is refused when the move closes a cycle of two or three
       robots in the escape graph (:class:`_Refusals`, per target from the flows per target and
       the shortest-way plans); the decisions of the trips to t see 1 − (1 − q)(1 − r_t) (the other
       candidates the refusal given a* held, as often as it was: :func:`decision_inputs`), and an
       all-occupied wait ends on the first candidate that is free *and admitted*: an occupied one
       after its release and, if then refused, the refusal's end; a refused one at the refusal's end
       (:func:`_admitted_rates`, :func:`_refusal_busy`).

    Open mode: λ_k = share_k · arrival_rate. Fleet mode: the loaded pairs at the task rate
    (with a backlog: fleet size / mean cycle time, iterated) plus empty trips from each
    destination to each origin in proportion to their shares (independence of consecutive
    tasks; the nearest-robot assignment is not modelled); dwell is spent at docks, which
    never block. Stops with ``saturated`` as soon as a utilisation reaches 1.
    """
    cfg = scenario.simulation
    m, n = net.n_arcs, net.n_nodes
    ad = cfg.traffic_control == "avoid-deadlocks"
    first = "plan" if ad else "shortest"
    lam_total = float(arrival_rate if arrival_rate is not None else cfg.arrival_rate)
    tail = [int(x) for x in net.tail]
    head = [int(x) for x in net.head]
    secs = [net.sections[int(s)] for s in net.arc_section]
    travel = np.array([float(net.length[a]) / min(cfg.speed, secs[a].speed_limit or math.inf) for a in range(m)])
    lanes = np.array([s.lanes for s in secs], dtype=float)
    limited = [c is not None for c in net.capacity]
    node_cap = np.array([c if c is not None else np.inf for c in net.capacity], dtype=float)
    cross = np.array([cfg.crossing_time if k == "crossing" else 0.0 for k in net.kind])
    # slots: single-lane sections share one slot between both directions
    slot_of = np.zeros(m, dtype=int)
    slot_key: dict = {}
    for a in range(m):
        key = ("sec", secs[a].index) if secs[a].single_lane else ("arc", a)
        slot_of[a] = slot_key.setdefault(key, len(slot_key))
    opposite = [-1] * m
    for a in range(m):
        if secs[a].single_lane:
            for o in range(m):
                if o != a and int(net.arc_section[o]) == secs[a].index:
                    opposite[a] = o
    # the pairs
    pairs = scenario.od_pairs()
    entries: list[tuple[str, str, float, str]] = [(a, b, s, "loaded" if cfg.mode == "fleet" else "trip")
                                                  for a, b, s in pairs]
    if cfg.mode == "fleet":
        orig: dict = {}
        dest: dict = {}
        for a, b, s in pairs:
            orig[a] = orig.get(a, 0.0) + s
            dest[b] = dest.get(b, 0.0) + s
        for d_, pd in dest.items():
            for o_, po in orig.items():
                if d_ != o_:
                    entries.append((d_, o_, pd * po, "empty"))  # with a backlog; else `empty_trip_shares`
    dispatch = cfg.mode == "fleet" and not cfg.fleet.backlog and EMPTY_BY_DISPATCH
    decs = []
    for o_, d_, _, _ in entries:
        t = net.index[d_]
        dec = _Decisions(net, cache, t, np.zeros((m + 1, m)), np.zeros((m + 1, m)), lanes / travel, None, first)
        decs.append(dec)
    q = np.zeros((m + 1, m))
    hold = travel + np.array([cross[tail[a]] if ad and limited[tail[a]] else 0.0 for a in range(m)])
    node_wait = np.zeros(m)
    dec_wait = np.zeros(m + 1)
    node_hold = cross.copy()
    wait_rate = np.tile(lanes / np.maximum(hold / 2, 1e-9), (m + 1, 1))
    status = "not converged"
    it = 0
    noise_sd, within = 0.0, False
    saturated: list[str] = []
    history: list = []
    terms: dict = {}
    sat_run = 0
    lam_tasks = lam_total
    backlog = cfg.mode == "fleet" and cfg.fleet.backlog
    per_od: list = []
    rates: list = []
    arc_u = np.zeros(m)
    node_u = np.full(n, np.nan)
    trip_time = np.zeros(len(entries))
    trip_wait = np.zeros(len(entries))
    # avoid-deadlocks' refusals of free sections (two-robot cycles, `_Refusals`), per target, damped as q
    # (its own shortest-way cache: the queries must not change the remembered ways of the shared one, whose
    # floats the enumeration's ssw depend on — a run and a sweep's worker must give the same numbers)
    refusals = _Refusals(net, SswCache(net), slot_of, limited, [net.index[e[1]] for e in entries]) \
        if ad and _refusals_mod.REFUSAL_CYCLES > 0 else None
    ref_turns: list = []
    if refusals is not None:
        for o_ in sorted({net.index[e[0]] for e in entries}):
            ref_turns += [(-1, int(a)) for a in net.out_arcs[o_]]
        for b in range(m):
            ref_turns += [(b, int(a)) for a in net.out_arcs[head[b]] if int(net.arc_section[a]) != int(net.arc_section[b])]
    ref = {t: np.zeros((m + 1, m)) for t in (refusals.targets if refusals is not None else [])}  # as a*
    ref_hold = {t: np.tile(hold, (m + 1, 1)) for t in ref}  # mean hold of the robots making a refusal
    ref_alt = {t: np.zeros((m + 1, m)) for t in ref}  # as another candidate
    ref_held = {t: np.zeros((m + 1, m)) for t in ref}  # ... given that a robot holds the first section a*
    star = {}  # t -> a* per arrival arc (row b + 1; -1: none), the first section of the robot's plan
    if refusals is not None:
        for t in ref:
            star[t] = np.array([-1] + [refusals.first_arc(b, t) for b in range(m)])
    remeet = _Remeet(net, SswCache(net)) if _remeet_mod.REMEET else None  # its own cache: see _Refusals
    meet: dict = {}  # t -> p_t(b, a), damped as q
    if start is not None and cfg.mode == "open":  # warm start (copies: the loop replaces their entries)
        st = start.terms
        q = start.q.copy()
        hold = start.hold.copy()
        if st.get("wait_rate") is not None:
            wait_rate = st["wait_rate"].copy()
        meet = {t: v.copy() for t, v in st.get("meet", {}).items()}
        for tab, key in ((ref, "refusal_first"), (ref_alt, "refusal"), (ref_held, "refusal_held"),
                         (ref_hold, "refusal_hold")):
            for t, v in st.get(key, {}).items():
                if t in tab:
                    tab[t] = v.copy()
    cycle = None  # fleet mode without a backlog: the mean task cycle of the last iterate (dispatch of empty trips)
    fleet_capped = False  # ... and whether the fleet serves fewer tasks than are offered
    placement: dict = {}  # the idle robots' placement weights, carried from iterate to iterate
    kept, kept_total = [0] * len(entries), 0  # states each pair's decisions keep, and their sum
    for it in range(1, max_iter + 1):
        if dispatch:
            if cycle is None:  # first iterate: the loaded trips' free-flow travel (its own cache: see _Refusals)
                own = SswCache(net)
                cycle = cfg.dwell + sum(s_ * float(np.dot(shortest_way_loads(net, a_, b_, first=first,
                                                                             cache=own).arc_traversals, travel))
                                        for a_, b_, s_ in pairs)
            got = empty_trip_shares(net, pairs, cfg.fleet.robots, lam_tasks * cycle, state=placement)
            entries = [(o_, d_, got.get((o_, d_), 0.0) if k_ == "empty" else sh, k_) for o_, d_, sh, k_ in entries]
        per_od = []
        q_t: dict = {}
        for k_pair, ((o_, d_, share, kind), dec) in enumerate(zip(entries, decs)):
            # who frees first: the one whose remaining hold, as seen from b, is shortest — under avoid-deadlocks
            # the first to be free and admitted (`_admitted_rates`: refused candidates wait for the refusal's end)
            t_ = net.index[d_]
            if t_ not in q_t:
                q_t[t_] = decision_inputs(t_, q, wait_rate, meet, ref if refusals is not None else None, ref_alt,
                                          ref_held, star, ref_hold)
            dec.q, dec.q_alt, dec.rate, dec.rate_first = q_t[t_]
            dec.wait_rate, dec.wait_rate_first = dec.rate, dec.rate_first
            dec.reset()
            per_od.append(congestion_loads(net, o_, d_, decisions=dec, method="auto", eps=eps, max_states=max_states,
                                           samples=samples, seed=k_pair, share=share))  # same draws every iterate
            # the pairs' stored states are kept from iterate to iterate (only q changes) while they fit in
            # KEEP_STATES; past it a pair's are freed after its enumeration and built again the next time
            now = dec.kept_states()
            if kept_total - kept[k_pair] + now > KEEP_STATES:
                dec.forget()
                now = 0
            kept_total += now - kept[k_pair]
            kept[k_pair] = now
            if progress is not None:
                progress(it - 1 + (k_pair + 1) / len(entries), max_iter)
        rates = [lam_tasks * share for (_, _, share, _) in entries]
        # flows
        turn: dict = {}
        lam_arc = np.zeros(m)
        waited = np.zeros(m)
        ab = np.zeros(m + 1)  # all-occupied decisions per second after arriving by b
        abw = np.zeros(m + 1)  # seconds waited per second at them
        blocked_first = np.zeros(m)  # robots per second that found their first section occupied
        at_origin = np.zeros((n, 3))  # per origin: trips per second, all-occupied waits there per second, seconds
        for od, r in zip(per_od, rates):
            for k, v in od.turns.items():
                turn[k] = turn.get(k, 0.0) + r * v
            for (b, a), v in od.decisions.items():
                blocked_first[a] += r * v * q[b + 1, a]
            lam_arc += r * od.arc_traversals
            waited += r * od.waited
            for b, (cnt, w) in od.waits.items():
                ab[b + 1] += r * cnt
                abw[b + 1] += r * w
            o_node = net.index[od.origin]
            cnt, w = od.waits.get(-1, (0.0, 0.0))
            at_origin[o_node] += np.array([r, r * cnt, r * w])
        lam_node = np.zeros(n)
        for a in range(m):
            lam_node[head[a]] += lam_arc[a]
        lam_dec = np.zeros(m + 1)  # decisions per second after arriving by b
        for (b, _a), v in turn.items():
            lam_dec[b + 1] += v
        dec_wait = np.divide(abw, lam_dec, out=np.zeros(m + 1), where=lam_dec > 0)
        p_dec_wait = np.divide(ab, lam_dec, out=np.zeros(m + 1), where=lam_dec > 0)
        # the wait for an exit at a's end, spent holding a (avoid-deadlocks takes the exit with the node ahead):
        # mean per traversal and probability
        exit_wait = np.array([dec_wait[a + 1] if ad and limited[head[a]] else 0.0 for a in range(m)])
        p_exit_wait = np.array([p_dec_wait[a + 1] if ad and limited[head[a]] else 0.0 for a in range(m)])
        # holding times (inner iteration: the node waits and the holds depend on each other)
        pre = np.array([cross[tail[a]] if ad and limited[tail[a]] else 0.0 for a in range(m)])
        # least time between two robots' arrivals at the end of a section of several lanes: they pass the
        # node before it one at a time (its crossing time); the hold of the next section starts at once
        # under avoid-deadlocks, after crossing the node ahead under hold-and-wait
        spacing = np.array([max((cross[tail[a]] if limited[tail[a]] else 0.0) - (0.0 if ad else cross[head[a]]), 0.0)
                            for a in range(m)])
        # Spill-back through sections of several lanes: a robot that waits X to enter a (all its lanes held)
        # and would wait Y at its end had it entered at once waits max(X, Y) in all, not X + Y — the queue
        # ahead of it moves on while it waits (`_spill_back`). X̄_a: the mean all-occupied wait at the
        # decisions a is entered from; π_a: the share of a's entries that followed such a wait.
        multi = lanes > 1
        entry_wait = np.zeros(m)  # E[X] per traversal of a
        if multi.any():
            w_num = np.zeros(m)
            w_den = np.zeros(m)
            for (b, a), v in turn.items():
                if b < 0:  # row 0 pools every origin: take the waits at a's own origin
                    dec_o, cnt_o, w_o = at_origin[tail[a]]
                    if dec_o > 0:
                        w_num[a] += v * w_o / dec_o
                        w_den[a] += v * cnt_o / dec_o
                    continue
                w_num[a] += v * dec_wait[b + 1]
                w_den[a] += v * p_dec_wait[b + 1]
            x_bar = np.divide(w_num, w_den, out=np.zeros(m), where=w_den > 0)
            pi_w = np.minimum(1.0, np.divide(waited, lam_arc, out=np.zeros(m), where=lam_arc > 0))
            entry_wait = np.where(multi, pi_w * x_bar, 0.0)
        # the tandem's overlap needs the robots at a's end to leave in order: the robot ahead, which the one
        # that waited to enter queues behind, must be bound for the same exit — Σ_c (λ_{a,c} / λ_a)², 1 with
        # one exit (`_spill_back`)
        same_exit = np.ones(m)
        if multi.any() and SAME_EXIT:
            sq = np.zeros(m)
            for (b_, c_), v in turn.items():
                if b_ >= 0 and multi[b_] and lam_arc[b_] > 0:
                    sq[b_] += (v / lam_arc[b_]) ** 2
            same_exit = np.where(sq > 0, np.minimum(sq, 1.0), 1.0)
        absorbed = np.zeros(m)
        saturated = []
        for _inner in range(50):
            # node holds: crossing, plus (hold-and-wait) the exit wait spent inside
            node_hold = cross.copy()
            if not ad:
                for a in range(m):
                    x = head[a]
                    if limited[x] and lam_node[x] > 0:
                        node_hold[x] += lam_dec[a + 1] * dec_wait[a + 1] / lam_node[x]
            node_rho = np.where(np.array(limited), lam_node * node_hold / node_cap, np.nan)
            new_wait = np.zeros(m)
            qx = np.zeros(m)
            for a in range(m):
                x = head[a]
                if not limited[x] or lam_arc[a] <= 0 or node_hold[x] <= 0:
                    continue
                rho = min(node_rho[x], RHO_CAP)  # past 1 the iterate is flagged saturated; keep it finite
                own = 0.0
                if node_cap[x] == 1:
                    own = _p_within(travel[a], lam_arc[a], 0.0, node_hold[x], 0.0, 0.0)
                    qx[a] = min(1.0, max(0.0, rho - lam_arc[a] * node_hold[x] + own))
                else:
                    # every robot queues for the node ahead: Erlang's delay law (φ = 1)
                    tail_c, below = _occupancy_tail(int(node_cap[x]), (lam_node[x] - lam_arc[a]) * node_hold[x], 1.0)
                    qx[a] = min(1.0, tail_c + below * own)
                c_part = cross[x]
                w_part = node_hold[x] - c_part
                resid = (c_part**2 + 2 * c_part * w_part + 2 * w_part**2) / (2 * node_hold[x])
                new_wait[a] = qx[a] * resid / (1 - rho)
            node_wait = new_wait
            end_wait = node_wait + exit_wait
            # the other streams' robots reaching the node ahead while a robot waits to enter a queue ahead of it
            others_busy = np.zeros(m)
            if OTHERS_ARRIVE:
                for a in np.flatnonzero(multi):
                    x = head[a]
                    if limited[x] and node_cap[x] == 1:
                        others_busy[a] = node_rho[x] - lam_arc[a] * node_hold[x]
            absorbed = same_exit * _spill_back(entry_wait, end_wait, others_busy)  # made up at a's end: not held on a
            new_hold = pre + travel + end_wait - absorbed
            done = np.allclose(new_hold, hold, rtol=1e-9, atol=1e-9)
            hold = new_hold
            if done:
                break
        slot_load = np.bincount(slot_of, lam_arc * hold, minlength=len(slot_key))
        slot_lanes = np.bincount(slot_of, lanes, minlength=len(slot_key)) / np.maximum(
            np.bincount(slot_of, minlength=len(slot_key)), 1)
        arc_u = (slot_load / slot_lanes)[slot_of]
        node_u = node_rho
        for a in np.flatnonzero(arc_u >= 1):
            saturated.append(f"section direction {net.node_ids[tail[a]]}->{net.node_ids[head[a]]}")
        for x in range(n):
            if limited[x] and node_rho[x] >= 1:
                saturated.append(f"node {net.node_ids[x]}")
        if saturated:
            sat_run += 1
        else:
            sat_run = 0
        # residual times until an occupied section frees (release rates of "who frees first")
        wpart = hold - pre - travel
        wpart_y = wpart + absorbed  # the wait at the end as if the robot had entered at once (Y, `_spill_back`)
        qwait = np.minimum(1.0, qx + p_exit_wait)
        if END_WAIT_PARTS:
            # the wait at a's end is two waits in turn: for the node ahead (probability qx, mean node_wait) and
            # then (avoid-deadlocks) for an exit of it (p_dec_wait, dec_wait), the overlap taken off both in
            # proportion (`_residual_hold`)
            scale = np.divide(wpart, end_wait, out=np.zeros(m), where=end_wait > 0)
            parts = [(node_wait * scale, qx), (exit_wait * scale, p_exit_wait)]
        else:
            parts = [(wpart, qwait)]
        resid = _residual_hold(hold - wpart, parts)
        # robots that found every candidate occupied queue for it: a robot that finds a busy waits
        # R + E[N_q | busy] H, E[N_q | busy] = λ_q E[w | busy] / P(busy) (Little), so
        # E[w | busy] = R / (1 − λ_q H / P(busy)) — Pollaczek–Khinchine when everyone queues
        # (a single-lane section is one queue: the robots waiting at either end for its slot count)
        queued = np.bincount(slot_of, waited * hold / lanes, minlength=len(slot_key))[slot_of]
        rho_wait = np.minimum(np.divide(queued, arc_u, out=np.zeros(m), where=arc_u > 0), RHO_CAP)
        # φ_a: of the robots whose first section a was occupied, the share that queued (lanes > 1)
        phi = np.minimum(1.0, np.divide(waited, blocked_first, out=np.zeros(m), where=blocked_first > 0))
        # q for every turn a decision may look at, and the mean time until the section frees
        q_new = np.zeros((m + 1, m))
        # turns without flow in this iterate (a Monte Carlo pair may miss an arc that q, damped, still
        # blocks) keep the plain release rate, lanes / (H / 2), so an all-occupied wait stays finite
        wait_rate = np.tile(lanes / np.maximum(hold / 2, 1e-9), (m + 1, 1))
        pi0 = np.minimum(1.0, np.divide(waited, lam_arc, out=np.zeros(m), where=lam_arc > 0))
        terms = {"pi0": pi0, "qwait": qwait, "wpart": wpart, "lam_arc": lam_arc, "turn": turn, "resid": resid,
                 "qx": qx, "lam_dec": lam_dec, "p_dec_wait": p_dec_wait, "wait_rate": None,
                 "absorbed": absorbed, "same_exit": same_exit, "fleet_capped": fleet_capped, "offered_rate": lam_total}
        # a single-lane section's share of its slot's occupancy in each direction
        own_dir = np.ones(m)
        for b in range(m):
            if opposite[b] >= 0:
                mine, theirs = lam_arc[b] * hold[b], lam_arc[opposite[b]] * hold[opposite[b]]
                own_dir[b] = mine / (mine + theirs) if mine + theirs > 0 else 1.0
        # the robots entering an arc b of several lanes from a one-lane section f are spaced by f
        feeder_streams: dict = {}
        if FEEDER_SPACING:
            for (f, b), v in turn.items():
                if f >= 0 and lanes[b] > 1 and lanes[f] == 1 and v > 0 and lam_arc[b] > 0 and lam_arc[f] > 0:
                    g_f = max(pre[f] + travel[f], spacing[b])  # no atom at g_f (FEEDER_SPACING)
                    rest = max(lam_arc[b] - v, 0.0)
                    feeder_streams.setdefault(b, []).append(
                        (v / lam_arc[b], [(g_f, v, 0.0), (spacing[b], rest, 0.0)]))
            for b, kinds in feeder_streams.items():
                w_rest = 1.0 - sum(w for w, _ in kinds)
                if w_rest > 1e-12:
                    kinds.append((w_rest, [(spacing[b], lam_arc[b], 0.0)]))
        for b in range(-1, m):
            node = head[b] if b >= 0 else None
            outs = range(m) if b < 0 else net.out_arcs[node]
            for a in outs:
                a = int(a)
                if b >= 0 and int(net.arc_section[a]) == int(net.arc_section[b]):
                    continue
                if lam_arc[a] <= 0 and (b < 0 or lam_dec[b + 1] <= 0):
                    continue
                lba = turn.get((b, a), 0.0)
                own_res = 0.0
                own_waiting = 0.0
                if b < 0:
                    own = 0.0
                    lba_use = 0.0
                else:
                    lam_b = lam_arc[b]
                    frac = lba / lam_b if lam_b > 0 else 0.0
                    # one lane: the robot behind enters b only when the one ahead has left it (and taken
                    # a), so it reaches the decision at least pre_b + l_b / v later (avoid-deadlocks: it takes
                    # b with the node before it and crosses that first). Several lanes: it may follow at
                    # once, spaced only by the node before b (`spacing`)
                    if lanes[b] == 1:
                        g = pre[b] + travel[b]
                        p0 = pi0[b]
                        if opposite[b] >= 0 and OWN_DIRECTION_WAITS:
                            # a robot that waited for a single-lane b waited behind the robot ahead only when the
                            # slot was held in its own direction: share λ_b H_b / (λ_b H_b + λ_o H_o)
                            p0 *= own_dir[b]
                        q_end, w_end = qwait[a], wpart[a]
                        streams = [(1.0, [(g, lam_b, p0)])]
                    else:
                        # ... and the one ahead may still wait at the end of b (for a: the robot behind finds
                        # a not free) or have entered a later by its wait W_b: P(G < W_b + H_a), G the gap
                        # between their entries into b (no lane spacing: e ~ Exp(λ_b)) — unless both came
                        # through the same one-lane section f before b, which spaces them (`_own_mix`)
                        g, p0 = spacing[b], 0.0
                        # (the waits at the ends as if both had entered at once: arrivals at b's end unspaced)
                        q_end, w_end = 1 - (1 - qwait[b]) * (1 - qwait[a]), wpart_y[a] + wpart_y[b]
                        streams = feeder_streams.get(b) or [(1.0, [(g, lam_b, p0)])]
                    own, own_res, mlaw = _own_mix(streams, int(lanes[a]), frac, hold[a] - wpart[a], q_end, w_end,
                                                  hold[a])
                    if lanes[b] > 1 and lanes[a] == 1 and AHEAD_WAITING:
                        # of it, the robot ahead still waiting at b's end for an exit (G < W, W the wait for an exit
                        # there: every candidate not free, a among them): a is then held by another robot — counted
                        # in `others` unless it is one of b's own robots further ahead. (Waiting for the crossing
                        # before it, the robot ahead takes a before this one decides: it counts in full.)
                        own_waiting = _own_mix(streams, 1, frac, 0.0, p_exit_wait[b], exit_wait[b], hold[a])[0]
                    lba_use = lba
                c = int(lanes[a])
                opp_load = 0.0
                if opposite[a] >= 0:
                    o_ = opposite[a]
                    opp_load = lam_arc[o_] * hold[o_]
                    if ad and HEAD_ON and b >= 0 and opposite[b] >= 0 and lam_arc[o_] > 0:
                        # avoid-deadlocks never lets two robots face each other on consecutive single-lane sections
                        # (each would hold the slot the other needs next): the robots coming the other way on a that
                        # go on into b are not there while this one holds b
                        opp_load *= max(0.0, 1.0 - turn.get((o_, opposite[b]), 0.0) / lam_arc[o_])
                if c == 1:
                    others = slot_load[slot_of[a]] - lba_use * hold[a]
                    if opposite[a] >= 0:
                        others = lam_arc[a] * hold[a] - lba_use * hold[a] + opp_load
                    if own_waiting > 0:
                        # a robot ahead waiting for a finds it held by another: by one of b's own robots with their
                        # share of a's occupancy (PASTA on one server: the own and the other holders add to ρ)
                        mine = lba_use * hold[a]
                        s_own = mine / (mine + max(others, 0.0)) if mine + others > 0 else 1.0
                        own = own - min(own_waiting, own) * (1.0 - s_own)
                    val = others + own
                else:
                    oth = _occupancy_law(c, max(lam_arc[a] - lba_use, 0.0) * hold[a], float(phi[a]))
                    tail_c = oth[c]
                    if b >= 0 and _blocking_mod.OWN_AHEAD > 0:
                        # every robot ahead on b that took a and still holds it, not only the first
                        geq = np.cumsum(oth[::-1])[::-1]  # P(N_oth >= n), n = 0 ... c
                        val = sum(mlaw[j] * geq[c - j] for j in range(c)) + mlaw[c]
                        below = (val - mlaw[0] * tail_c) / own if own > 0 else 0.0
                        tail_c = mlaw[0] * tail_c
                    else:
                        below = oth[c - 1]
                        val = tail_c + below * own
                    if opposite[a] >= 0:
                        p_opp = 1 - math.exp(-opp_load)
                        val = 1 - (1 - p_opp) * (1 - val)
                q_new[b + 1, a] = min(1.0, max(0.0, val))
                # found occupied: by the robot ahead on b (its remaining hold) or by another (the residual)
                # c occupied lanes: the first of them frees after 2 R / (c + 1) (exact for equal fixed holds)
                r_first = resid[a] * 2.0 / (lanes[a] + 1.0)
                if c == 1:
                    other_p = max(val - own, 0.0)
                    res_t = (other_p * r_first + own_res) / val if val > 0 else r_first
                else:
                    res_t = _first_release(c, tail_c, below * own, own_res / own if own > 0 else 0.0, resid[a])
                res_t /= 1 - rho_wait[a]
                wait_rate[b + 1, a] = 1.0 / max(res_t, 1e-9)
        terms["wait_rate"] = wait_rate
        # trip times
        for i, (od, (o_, _d, _s, _k)) in enumerate(zip(per_od, entries)):
            s_ = net.index[o_]
            w = (float(np.dot(od.arc_traversals, node_wait - absorbed)) + sum(v[1] for v in od.waits.values()))
            tt = float(np.dot(od.arc_traversals, travel))
            visits = od.node_visits.copy()
            visits[s_] -= 1.0
            tt += float(np.dot(visits, cross)) + w
            trip_time[i] = tt
            trip_wait[i] = w
        if dispatch or backlog:
            # the mean task cycle: its loaded and empty trips (shares per task) and the dwell. With a backlog the
            # robots work back to back: N / cycle tasks per second; without one a fleet too small for the tasks
            # offered serves that many too (the rest queue): the traffic is that of the tasks served
            loaded = sum(e[2] * trip_time[i] for i, e in enumerate(entries) if e[3] == "loaded")
            empty = sum(e[2] * trip_time[i] for i, e in enumerate(entries) if e[3] == "empty")
            cycle = loaded + empty + cfg.dwell
            most = cfg.fleet.robots / max(cycle, 1e-9)
            target = most if backlog else min(lam_total, most)
            lam_tasks = (1 - damping) * lam_tasks + damping * target if it > 1 else target
            fleet_capped = dispatch and lam_total > most
        delta = float(np.max(np.abs(q_new - q))) if q.size else 0.0
        delta_ref = 0.0
        if refusals is not None:
            occ = np.zeros((m, len(refusals.targets)))
            col = {t: k for k, t in enumerate(refusals.targets)}
            for od, r in zip(per_od, rates):
                occ[:, col[net.index[od.destination]]] += r * od.arc_traversals * hold
            for which, (tab, got) in enumerate(zip((ref, ref_alt, ref_held),
                                                   refusals.probabilities(occ, ref_turns, lanes, phi))):
                for t, rt in got.items():
                    new_r = np.zeros((m + 1, m))
                    for (b, c), v in rt.items():
                        new_r[b + 1, c] = v
                    delta = max(delta, float(np.max(np.abs(new_r - tab[t]))))
                    delta_ref = max(delta_ref, float(np.max(np.abs(new_r - tab[t]))))
                    tab[t] = (1 - damping) * tab[t] + damping * new_r
            terms["refusal"] = ref_alt
            terms["refusal_held"] = ref_held
            terms["star"] = star
            terms["refusal_first"] = ref
            terms["phi"] = phi
            ref_hold = _refusal_holds(refusals, ref_turns, lam_arc, turn, hold, m)  # how long refusals last
            terms["refusal_hold"] = ref_hold
        if remeet is not None:
            node_time = np.array([max(cross[tail[a]] - pre[a], 0.0) for a in range(m)])
            room = np.ones(m)
            for a in np.flatnonzero(lanes > 1):
                law = _occupancy_law(int(lanes[a]), lam_arc[a] * hold[a], float(phi[a]))
                room[a] = float(np.sum(law[int(lanes[a]) - 1:]))
            in_hold = exit_wait
            got = remeet.probabilities(per_od, rates, {t: v[0] for t, v in q_t.items()}, q, lanes, hold, pre, travel,
                                       node_time, lam_arc, own_dir, room, node_wait, in_hold,
                                       _end_wait_variance(parts))
            for t, new_p in got.items():
                old_p = meet.get(t, np.zeros((m + 1, m)))
                # in the exact test of convergence; with sampled pairs the noise test is on q and the refusals,
                # which the meetings follow (they are made from the same sampled flows, divided by small ones)
                delta = max(delta, float(np.max(np.abs(new_p - old_p))))
                meet[t] = (1 - damping) * old_p + damping * new_p
            terms["meet"] = meet
        history.append((it, delta, float(np.nanmax(arc_u)) if m else 0.0))
        # Sampled pairs: the draws are the same every iterate (seed per pair) but a trip whose path changes
        # shifts the uniforms of all the trips after it, so the iterates' noise does not die out. With σ the
        # standard error of a q_new (`_mc_sigma_q`) and q_new's noise independent between iterates, the damped
        # q (weights d (1 − d)^j) has variance σ² d² / (1 − (1 − d)²), so q_new − q has standard deviation
        # κσ, κ² = 1 + d² / (1 − (1 − d)²): stop when every change of q is within max(tol, NOISE_Z κ σ), and
        # the refusals' changes within max(tol, NOISE_Z κ σ_max) (they are made from the same sampled flows).
        sig = _mc_sigma_q(per_od, rates, [(b_ - 1, a_) for b_, a_ in zip(*np.nonzero(q_new + q))], hold, opposite)
        noise_sd = max(sig.values(), default=0.0)
        within = False
        if sig and delta >= tol:
            kappa = math.sqrt(1 + damping**2 / (1 - (1 - damping) ** 2))
            bound = np.full((m + 1, m), tol)
            for (b_, a_), sd in sig.items():
                bound[b_ + 1, a_] = max(tol, NOISE_Z * kappa * sd)
            ref_ok = delta_ref < max(tol, NOISE_Z * kappa * noise_sd)
            within = bool(np.all(np.abs(q_new - q) <= bound)) and ref_ok
        q = (1 - damping) * q + damping * q_new
        if sat_run >= SATURATED_ITERATIONS:
            status = "saturated"
            break
        if (delta < tol or within) and it > 1:
            status = "saturated" if saturated else "converged"
            break
    return CongestionPrediction(
        status=status, per_od=per_od, rates=rates, kinds=[e[3] for e in entries], q=q, hold=hold,
        arc_utilisation=arc_u, node_utilisation=node_u, node_wait=node_wait, decision_wait=dec_wait,
        trip_time=trip_time, trip_wait=trip_wait, iterations=it, arrival_rate=lam_tasks, saturated=saturated,
        history=history, terms=terms, noise=noise_sd if it else 0.0, within_noise=within if it else False,
    )
