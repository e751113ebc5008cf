"""Avoid-deadlocks' refusals of free sections in the congestion fixed point (cycles of two and three robots).

A free section is refused when the move closes a cycle of the escape graph (docs/simulation.md); the fixed
point counts the cycles of two and three robots per target from the flows and the shortest-way plans
(:class:`_Refusals`) and how long a refusal lasts (docs/loads.md, "Refusals of avoid-deadlocks").
"""

from __future__ import annotations

import math

import numpy as np

from ...network import RoadNetwork
from ...shortest_ways import SswCache
from .blocking import _occupancy_law


def _refusal_busy(refused: np.ndarray, hold: np.ndarray) -> np.ndarray:
    """Mean time a refusal lasts, seconds: the busy period of the robots that make it.

    ``_Refusals`` takes the robots that close a cycle with the mover as a Poisson number of mean
    X = −ln(1 − r). Seen as an M/G/∞ system — cycle makers arriving at rate Λ = X / H̄ and staying a
    mean H̄ (``hold``: their sojourn on the stretch of the mover's plan where they stand,
    :func:`_refusal_holds`) — the refusal lasts as long as one of them is there, a busy period of
    mean (e^X − 1) / Λ:

        B = H̄ (e^X − 1) / X = H̄ r / ((1 − r) (−ln(1 − r))),    B → H̄ as r → 0.
    """
    r = np.clip(np.asarray(refused, dtype=float), 0.0, 1.0 - 1e-12)
    x = -np.log1p(-r)
    ratio = np.divide(r, (1.0 - r) * x, out=np.ones_like(r), where=x > 1e-12)
    return hold * ratio


def _admitted_rates(release_rate: np.ndarray, refused_first: np.ndarray, refused_other: np.ndarray,
                    occupied: np.ndarray, refusal_hold: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rates at which the candidates of an all-occupied wait become *takeable* under avoid-deadlocks:
    (as another candidate, as the first section a*), arrays (n_arcs + 1, n_arcs), per second.

    A robot that found every candidate not free waits for all of them and takes the first that is
    free and admitted. Candidate c (arrival arc b) was not free for one of two reasons:

    * occupied, with probability π = q / (1 − (1 − q)(1 − r)) (q = ``occupied[b + 1, c]``, r its
      refusal law: ``refused_first`` for a* — cycles through a* only, the robot's own plan —
      ``refused_other`` for the others, a new plan): it frees after 1/μ_c on average (μ =
      ``release_rate[b + 1, c]``, 1 / the expected time until c frees as seen from b), and the
      control then refuses it with probability r, in which case it is free but refused;
    * free but refused: it becomes admissible when the refusal ends, after B (:func:`_refusal_busy`,
      ``refusal_hold`` how long a robot that makes it stays one, :func:`_refusal_holds`).

    So c becomes takeable after T_occ = 1/μ + r B if occupied and T_ref = B if refused. Each
    candidate is taken as an exponential clock of rate

        ρ_c = π / T_occ + (1 − π) / T_ref,

    the mean over its two states of the rates (exact to first order when c's rate is small against
    the others', where P(c first) ≈ ρ_c / Σ is linear in ρ_c); the first of independent clocks is c
    with probability ρ_c / Σ_j ρ_j, after a mean 1 / Σ_j ρ_j seconds. Refusals of 0 give ρ = μ.
    """
    out = []
    for refused in (refused_other, refused_first):
        r = np.clip(refused, 0.0, 1.0)
        busy = _refusal_busy(r, refusal_hold)
        not_free = 1.0 - (1.0 - occupied) * (1.0 - r)
        pi = np.divide(occupied, not_free, out=np.ones_like(not_free), where=not_free > 0)
        t_occ = 1.0 / np.maximum(release_rate, 1e-12) + r * busy
        rate = pi / t_occ + np.divide(1.0 - pi, busy, out=np.zeros_like(busy), where=busy > 0)
        out.append(np.where(r > 0, rate, release_rate))
    return out[0], out[1]


def _refusal_holds(refusals, turns: list, lam_arc: np.ndarray, turn: dict, hold: np.ndarray, m: int) -> dict:
    """t -> (n_arcs + 1, n_arcs): H̄, the mean time a robot that makes a refusal of (b, c) for trips to t
    stays one — its sojourn on the sections of the mover's plan beyond c (``_Refusals.mover_plan``),
    where it stands: robots enter that stretch at rate Σ_i e_i, e_0 = λ_{s_0} and e_i = λ_{s_i} −
    λ_{s_{i−1}, s_i} (those not coming from the plan's previous section), and hold Σ_i λ_{s_i} H_{s_i}
    places on it (Little), so

        H̄ = Σ_i λ_{s_i} H_{s_i} / Σ_i e_i    seconds;

    a robot following the plan stays on it for several sections. Entries without a plan: hold[c]."""
    out = {}
    for t in refusals.targets:
        h = np.tile(hold, (m + 1, 1))
        for b, c in turns:
            plan = refusals.mover_plan(b, c, t)
            if not plan:
                continue
            occupancy = sum(float(lam_arc[s] * hold[s]) for s in plan)
            entries = float(lam_arc[plan[0]]) + sum(max(float(lam_arc[s]) - turn.get((p, s), 0.0), 0.0)
                                                    for p, s in zip(plan, plan[1:]))
            if entries > 0 and occupancy > 0:
                h[b + 1, c] = occupancy / entries
        out[t] = h
    return out


def _plan_arcs(cache: SswCache, head: list, sink: list, a: int, t: int, removed: int) -> list[int]:
    """The avoid-deadlocks plan of a robot that takes arc ``a`` towards ``t``: ``a``, then the
    shortest way on (``cache.route`` avoiding the sections in ``removed``), up to the first node
    without a capacity limit (a sink) or ``t`` — as ``AvoidDeadlocks.route_from``."""
    out = [a]
    v = head[a]
    if v == t or sink[v]:
        return out
    for x in cache.route(v, t, removed) or []:
        out.append(x)
        w = head[x]
        if w == t or sink[w]:
            break
    return out


REFUSAL_CYCLES = 3
"""Longest escape-graph cycle through the mover that :class:`_Refusals` counts (2 or 3; 0: refusals
not modelled). Of the simulated refusals on the two-lane 3 × 3 hall at 1 trip/s the shortest cycle had
two robots in 31 % (first section) / 64 % (other candidates), three in 41 % / 22 %
(``benchmarks/diag_refusals.py``); with three the fixed point predicts 0.029 / 0.371 refused against
0.024 / 0.365 simulated there, and 0.0041 / 0.093 against 0.0046 / 0.115 on the one-lane hall at
0.41 trips/s (docs/loads.md, "Refusals of avoid-deadlocks"). A fourth level of the chain over-counts
with the fixed point's flows and was not kept."""


REFUSAL_DEPTH = 1
"""Levels of robots chained behind a robot on the way of one that would wait for the mover, for the other
candidates (a new plan; 0: cycles of at most three robots). With 1 a robot w on h's way counts when a robot
on w's own way waits for b or c — cycles of four (:meth:`_Refusals._waiters`). On the two-lane 4 × 4 hall at
1.35 trips/s a quarter of the simulated refusals of other candidates have no cycle shorter than four
(``benchmarks/diag_refusals.py``); against a Monte Carlo of the escape graph with cycles up to four the level
brings the formula from 0.30–0.96 below to 0.02–0.07 above (robots two chains share are counted for each:
``test_refusal_deeper_level_against_cycles_of_four``). Not for the first section a*: its plan is the one the
robot had, and the safe state before the move cuts such chains (the level over-counted there, 0.067 against
0.037 refused measured)."""


SHARED_SLOT_HOLDERS = True
"""Whether the robots on the opposite direction of a single-lane section of the mover's plan count as holders
of its slot (they are: the slot is one). Before, only the plan's own direction was counted."""


CHAIN_NEGLIGIBLE = 1e-7
"""Robots a kind of w may add to the numbers of :meth:`_Refusals._waiters` below which it is left out: on the
warehouse 95 % of the million kinds met in three iterates (most targets pass a section with a tiny flow), 1.1 · 10⁻³
robots in all; its report's CSVs move by at most 3 · 10⁻¹⁰ against a cut at 10⁻¹², and its fixed point takes 15 s
instead of 24 s (10 s without the fourth level)."""


class _Refusals:
    """Probability that avoid-deadlocks refuses a free section because of a cycle of two or three robots.

    The control admits a move only into a state whose escape graph (h → v when h holds a slot
    of v's plan) stays acyclic. After robot v at node u, arrived by b, takes c, it holds the slots
    of b and c; the move closes a cycle of two when a robot h holds a slot of v's plan beyond c
    (v must wait for h) and h's own plan passes b or c (h must wait for v). Robots on a section
    direction s heading to t' are N(s, t') = λ(s, t') H_s on average (λ(s, t') the flow on s of
    the trips to t', H_s its hold), their plans the shortest way from s to t' up to the next sink;
    taking the robots on the plan's sections as independent Poisson numbers,

        r_t(b, c) = 1 − exp(− Σ_{s ∈ plan(c, t) beyond c} Σ_{t'} N(s, t') · 1[plan(s, t') ∋ slot b or slot c]).

    Three-robot cycles (:data:`REFUSAL_CYCLES` = 3): h's plan passes a slot held by a robot w
    whose plan passes b or c (h waits for w, w for v). With M(s') = Σ_{t''} N(s', t'') 1[plan(s', t'')
    ∋ slot b or slot c] the robots on s' that wait for v, a robot h on s bound for t' that is not in
    a two-robot cycle closes one of three with probability 1 − exp(−Σ_{s' ∈ plan(s, t')} M(s')), and

        r_t(b, c) = 1 − exp(− Σ_s Σ_{t'} N(s, t') · (1[two] + (1 − 1[two]) (1 − e^{−Σ_{s'} M(s')}))).

    The state before the move was safe (no cycle), and the robot already held b then, with a plan
    P_old (at the end of b: the shortest way from b's head, a* first). So a robot h on a section of
    P_old waited for it then, and neither h nor a robot on h's way can have waited for b: those h
    whose plans pass b are absent, and the others are kept with probability e^{−Σ_{s'} Mb(s')}, Mb the
    robots on h's way whose plans pass b (Poisson thinning: the other robots' law is unchanged);
    robots on P_old that need b are absent. For c the first section P_old is c and the plan beyond
    it, so every h is such a robot; a detour's plan may leave P_old, and there h may wait for b.
    Given no cycle of two, the robots on the plan's own sections are not counted again as the w of
    a cycle of three. With Mc the robots whose plans pass c and not b, for h on s bound for t',

        on P_old:  x_h = N(s, t') 1[¬b] e^{−Σ Mb} (1[c] + (1 − 1[c]) (1 − e^{−Σ Mc})),
        off P_old: x_h = N(s, t') (1[b or c] + (1 − 1[b or c]) (1 − e^{−Σ (Mb + Mc)})),

    and r_t(b, c) = 1 − exp(− Σ_h x_h) (first order in the robots h exact:
    ``test_refusal_probability_against_the_escape_graph_monte_carlo``).

    The robots holding a slot of the plan are those on its arcs and, on a single-lane section, those
    coming the other way (the slot is one; :data:`SHARED_SLOT_HOLDERS`). The other candidates are looked
    at because a* was not free; when it was held (not refused), the robots on a*'s slot are there for
    certain — one on a section of one lane, c on c lanes — so where the new plan passes a*'s slot (a
    detour that comes back to it) the refusal is also given as ``1 − (1 − r_rest) · P(none of a*'s holders
    closes a cycle | a* full)`` (:meth:`_none_given_held`; the fixed point weighs it by the chance that a*
    was held, :func:`.fixed_point.decision_inputs`). On a stranger's ladder the robots that found a dock's
    spur held found the rung beside it not free 0.52 of the time (mostly refused: the robot on the spur,
    coming up, needs the rung), 0.18 predicted before.

    Longer cycles are left out (on the two-lane 3 × 3 hall at 1 trip/s 28 % of the refusals of the
    first section and 12 % of the other candidates' have none shorter: ``benchmarks/diag_refusals.py``);
    the independence of the Poisson numbers along a chain is the approximation. Plans are the
    shortest ways (a robot on a detour has a detour plan); the mover's removes b's and c's sections.
    """

    def __init__(self, net: RoadNetwork, cache: SswCache, slot_of: np.ndarray, limited: list, targets: list[int]):
        self.net, self.cache = net, cache
        self.head = [int(x) for x in net.head]
        self.sink = [not x for x in limited]
        self.bit = [1 << int(x) for x in net.arc_section]
        self.slot_of = [int(x) for x in slot_of]
        self.targets = sorted(set(targets))
        self._own: dict = {}  # (s, t') -> slots of the plan of a robot on s heading to t' (beyond s)
        self._mover: dict = {}  # (b, c, t) -> the plan's arcs beyond c
        self._old: dict = {}  # (b, t) -> slots of the plan a robot at the end of b bound for t had
        self._slot_arcs: dict = {}
        self._first: dict = {}
        self._lanes: list | None = None
        self._pass: dict | None = None  # slot -> (s, k) whose plans pass it
        self._live_passers: dict = {}  # slot -> the (s, k) of _pass_index with robots this iterate
        self._statics: dict = {}
        self._oarcs: dict = {}
        self._law: list | None = None  # per section direction: the law of its robots' number (None: Poisson)
        self._tot: list = []

    def own_slots(self, s: int, t: int) -> frozenset:
        key = (s, t)
        hit = self._own.get(key)
        if hit is None:
            if self.head[s] == t:
                hit = frozenset()
            else:
                arcs = [s] if self.sink[self.head[s]] else _plan_arcs(self.cache, self.head, self.sink, s, t,
                                                                      self.bit[s])
                hit = frozenset(self.slot_of[x] for x in arcs[1:])
            self._own[key] = hit
        return hit

    def mover_plan(self, b: int, c: int, t: int) -> list[int]:
        key = (b, c, t)
        hit = self._mover.get(key)
        if hit is None:
            removed = self.bit[c] | (self.bit[b] if b >= 0 else 0)
            hit = self._mover[key] = _plan_arcs(self.cache, self.head, self.sink, c, t, removed)[1:]
        return hit

    def old_slots(self, b: int, t: int) -> frozenset:
        """Slots of the plan the robot had at the end of b, bound for t: the shortest way from b's head
        with b's section removed (its first section a* included), up to the next sink."""
        key = (b, t)
        hit = self._old.get(key)
        if hit is None:
            v = self.head[b]
            if v == t or self.sink[v]:
                hit = frozenset()
            else:
                arcs = self.cache.route(v, t, self.bit[b]) or []
                out = []
                for x in arcs:
                    out.append(self.slot_of[x])
                    w = self.head[x]
                    if w == t or self.sink[w]:
                        break
                hit = frozenset(out)
            self._old[key] = hit
        return hit

    def probabilities(self, occupancy: np.ndarray, turns: list, lanes: np.ndarray | None = None,
                      phi: np.ndarray | None = None) -> tuple[dict, dict]:
        """(first, other, held): t -> {(b, c): r_t(b, c)} for the (b, c) in ``turns``, c taken as the first
        section of the robot's plan, as another candidate, and as another candidate given that the first
        section a* (:meth:`first_arc`) is held (:meth:`_none_given_held`); ``occupancy[s, k]`` the robots on s
        heading to ``self.targets[k]``. Without ``lanes`` the robots on a section are Poisson; with
        them at most ``lanes[s]`` (the law of :func:`_occupancy_law` with the share ``phi[s]`` that
        queued), their targets drawn in proportion to ``occupancy[s]``.

        The state before the move was safe: no robot holding a section of the plan the robot had at
        the end of b waited, directly or through another, for b (the robot holds b). As the first
        section c is the next of that plan, so every holder on its plan beyond c is such a robot; a
        detour brings a new plan, whose sections outside the old one may hold robots that wait for b.
        """
        first: dict = {t: {} for t in self.targets}
        other: dict = {t: {} for t in self.targets}
        held_other: dict = {t: {} for t in self.targets}
        occ = occupancy.tolist()
        nonzero = [[k for k, v in enumerate(row) if v > 0] for row in occ]  # the targets present on each s
        self._tot = [sum(row) for row in occ]
        if lanes is None:
            self._law = None
        else:
            ph = np.zeros(len(occ)) if phi is None else phi
            self._law = [_occupancy_law(int(lanes[s]), tot, float(ph[s])) if tot > 0 else None
                         for s, tot in enumerate(self._tot)]
        if REFUSAL_DEPTH > 0:
            # the kinds that can be a robot w of a cycle of four (_chain_robots): at least CHAIN_NEGLIGIBLE
            # over all the robots there are (n_w Σ L ≤ n_w · all of them)
            least = CHAIN_NEGLIGIBLE / max(sum(self._tot), 1e-300)
            self._live_passers = {sl: [(s2, k) for s2, k in keys if occ[s2][k] >= least]
                                  for sl, keys in self._pass_index().items()}
        self._lanes = [int(x) for x in lanes] if lanes is not None else None
        for b, c in turns:
            self._add(occ, nonzero, b, c, True, first)
            if b >= 0:
                self._add(occ, nonzero, b, c, False, other, held_other)
            else:
                for t in self.targets:
                    if (b, c) in first[t]:
                        other[t][(b, c)] = first[t][(b, c)]
        return first, other, held_other

    def _slot_mates(self, x: int) -> list[int]:
        """The other arcs of x's slot (the opposite direction of a single-lane section; none otherwise)."""
        return [a for a in self._arcs_of(frozenset((self.slot_of[x],))) if a != x]

    def _pass_index(self) -> dict:
        """slot -> the (s, k) whose plan (a robot on s bound for ``targets[k]``) passes it, in order; the
        arcs of such a plan's slots are the robot's way (:meth:`_own_arcs`)."""
        if self._pass is None:
            self._pass = {}
            for s2 in range(len(self.slot_of)):
                for k, t2 in enumerate(self.targets):
                    for sl in self.own_slots(s2, t2):
                        self._pass.setdefault(sl, []).append((s2, k))
        return self._pass

    def _passers(self, slot: int) -> list:
        """(s, k) whose plan passes ``slot``, in order (:meth:`_pass_index`)."""
        return self._pass_index().get(slot, [])

    def _static(self, b: int, c: int, is_first: bool):
        """What of (b, c, kind) does not change between iterates: per target the plan beyond c, its
        slots and those of them that were on the old plan (``safe``); the (s, k) whose plans pass b
        and those whose plans pass c."""
        key = (b, c, is_first)
        hit = self._statics.get(key)
        if hit is None:
            tg = self.targets
            plans = [self.mover_plan(b, c, t) for t in tg]
            if not any(plans):
                hit = None
            else:
                slots = [frozenset(self.slot_of[x] for x in p) for p in plans]
                if is_first or b < 0:
                    olds = [sl | {self.slot_of[c]} for sl in slots]
                else:
                    olds = [self.old_slots(b, t) for t in tg]
                safe = [sl & old for sl, old in zip(slots, olds)]
                pb = set(self._passers(self.slot_of[b])) if b >= 0 else set()
                pc = set(self._passers(self.slot_of[c]))
                # the robots holding a slot of the plan: on its arcs and, on a single-lane section, on the
                # opposite direction (they hold the same slot)
                holding = [p + [o for x in p if SHARED_SLOT_HOLDERS for o in self._slot_mates(x)] for p in plans]
                hit = plans, slots, safe, olds, pb, pc, holding
            self._statics[key] = hit
        return hit

    def first_arc(self, b: int, t: int) -> int:
        """The first section a* of the plan a robot at the end of b bound for t had (-1: none)."""
        key = (b, t)
        hit = self._first.get(key)
        if hit is None:
            v = self.head[b]
            arcs = self.cache.route(v, t, self.bit[b]) if v != t else None
            hit = self._first[key] = arcs[0] if arcs else -1
        return hit

    def first_slot(self, b: int, t: int) -> int:
        """The slot of :meth:`first_arc` (-1: none)."""
        a = self.first_arc(b, t)
        return self.slot_of[a] if a >= 0 else -1

    def _none_given_held(self, held: list, slot: int) -> float:
        """P(none of the robots holding ``slot`` closes a cycle | the slot is full): its lanes' robots are there
        (one on a section of one lane — of either direction on a single-lane one —, all c on c lanes), each of
        the kinds on arc s with probability N̄_s / N̄_slot; ``held`` [(s, y)] as :meth:`_none_of`."""
        arcs = self._arcs_of(frozenset((slot,)))
        tot = sum(self._tot[a] for a in arcs)
        if tot <= 0:
            return 1.0
        c = self._lanes[arcs[0]] if self._lanes is not None else 1
        return max(0.0, 1.0 - sum(y for _, y in held) / tot) ** c

    def _add(self, occ: list, nonzero: list, b: int, c: int, is_first: bool, out: dict,
             cond: dict | None = None) -> None:
        st = self._static(b, c, is_first)
        if st is None:  # the plan ends with c (a sink or the target ahead): nothing to wait for
            return
        plans, slots, safe, olds, pb, pc, holding = st
        # the robots on s' whose plans pass b (lb) and those whose plans pass c but not b (lc)
        lb = [0.0] * len(occ)
        lc = [0.0] * len(occ)
        any_link = False
        sb = self.slot_of
        for s2, k in pb:
            v = occ[s2][k]
            if v > 0:
                lb[s2] += v
                any_link = True
        for s2, k in pc:
            if (s2, k) not in pb:
                v = occ[s2][k]
                if v > 0:
                    lc[s2] += v
                    any_link = True
        if not any_link:
            return
        three = REFUSAL_CYCLES >= 3
        deeper = three and not is_first and REFUSAL_DEPTH > 0
        none_of = self._none_of
        # s' -> its robots w and the sections of their ways where robots wait for b or c (cycles of four)
        chains = self._chain_robots(occ, pb, pc, lb, lc) if deeper else {}
        for t, plan, pslots, psafe, pold in zip(self.targets, holding, slots, safe, olds):
            ys = []  # (s, expected robots on s that close a cycle with the mover)
            chains_t: dict = {}  # ... for this t: sections off the mover's plan, those on the old plan need no b
            for s in plan:  # h on s, bound for t2: waits for the mover, or for a robot that does
                row = occ[s]
                on_old = sb[s] in psafe
                y = 0.0
                for k in nonzero[s]:
                    nb, nc = (s, k) in pb, (s, k) in pc
                    if nb and on_old:
                        # h held a section of the old plan, so neither h nor a robot it waits for
                        # waited for b (the state was safe): h needs no b, the robots on its way
                        # that need b are absent (thinning: the others are unchanged)
                        continue
                    if not on_old and (nb or nc):
                        y += row[k]
                        continue
                    if not three and not (on_old and nc):
                        continue
                    # the robots on h's way (off the mover's plan: one there would be an h itself) that wait
                    # for b (wb) or for b or c (wbc), directly or (deeper) through a robot on their own way
                    way = [s2 for s2 in self._own_arcs(s, k) if sb[s2] not in pslots]
                    wb, wbc = self._waiters(lb, lc, pold, pslots, way, chains, chains_t)
                    if on_old:
                        keep = none_of(wb) if wb else 1.0
                        y += row[k] * (keep if nc else keep - (none_of(wbc) if wbc else 1.0))
                    elif wbc:
                        y += row[k] * (1.0 - none_of(wbc))
                if y > 0:
                    ys.append((s, y))
            if ys:
                out[t][(b, c)] = 1.0 - none_of(ys)
                if cond is not None:
                    star = self.first_slot(b, t)
                    rest = [(s, y) for s, y in ys if sb[s] != star]
                    held = [(s, y) for s, y in ys if sb[s] == star]
                    cond[t][(b, c)] = 1.0 - none_of(rest) * self._none_given_held(held, star) if held \
                        else out[t][(b, c)]

    def _waiters(self, lb: list, lc: list, pold: frozenset, pslots: frozenset, way: list, chains: dict,
                 chains_t: dict) -> tuple[list, list]:
        """(wb, wbc): [(s', robots on s' that wait for b)], [(s', ... for b or c)] over h's way ``way``, those
        on the old plan that need b absent (the state was safe), directly or — cycles of four
        (:data:`REFUSAL_DEPTH`, ``chains`` not empty) — through a robot z on their own way whose plan passes b
        or c. A w bound for t'' on s' (its plan passes neither) does so with probability 1 − e^{−Σ L(s'')}
        over the sections s'' of its way *off h's way* and off the mover's plan (a z there is counted for h
        directly, or is an h itself; counting it again for w would count one robot twice), L the robots of
        the kind. ``chains`` keeps per s' its robots w for this (b, c) (:meth:`_chain_robots`), ``chains_t``
        the same for this t (their sections on the mover's plan left out, those on the old plan needing no b)."""
        sb = self.slot_of
        on_way = set(way) if chains and not chains.keys().isdisjoint(way) else None
        wb, wbc = [], []
        exp = math.exp
        for s2 in way:
            v = 0.0 if sb[s2] in pold else lb[s2]
            vc = v + lc[s2]
            if on_way is not None and s2 in chains:
                ws = chains_t.get(s2)
                if ws is None:
                    ws = chains_t[s2] = self._chains_for_plan(chains[s2], pold, pslots)
                for n_w, links in ws:
                    tb = tbc = 0.0
                    for s3, v3, v3c in links:
                        if s3 not in on_way:
                            tb += v3
                            tbc += v3c
                    if tbc > 0:
                        v += n_w * (1.0 - exp(-tb))
                        vc += n_w * (1.0 - exp(-tbc))
            if v > 0:
                wb.append((s2, v))
            if vc > 0:
                wbc.append((s2, vc))
        return wb, wbc

    def _chains_for_plan(self, robots: list, pold: frozenset, pslots: frozenset) -> list:
        """:meth:`_chain_robots`' robots w of one section for a mover's target: their links on the mover's
        plan (``pslots``) left out, those on its old plan (``pold``) counting no robot that needs b."""
        sb = self.slot_of
        out = []
        for n_w, links in robots:
            mine = []
            for s3, v3, v3c in links:
                sl = sb[s3]
                if sl in pslots:
                    continue
                mine.append((s3, 0.0, v3c - v3) if sl in pold else (s3, v3, v3c))
            if mine:
                out.append((n_w, mine))
        return out

    def _chain_robots(self, occ: list, pb: set, pc: set, lb: list, lc: list) -> dict:
        """s' -> [(robots of a kind on s' whose plans pass neither b nor c, [(s'', robots there that need b,
        robots that need b or c)])] for :meth:`_waiters`: the sections s'' of their way with such robots (the
        sections of the robots in ``pb`` and ``pc``, whose kinds are looked up by the slots their plans pass,
        :meth:`_pass_index`), the kinds without any left out, and those whose robots w could add at most
        :data:`CHAIN_NEGLIGIBLE` to a number (n_w Σ L ≥ n_w (1 − e^{−Σ L}))."""
        passers = self._live_passers
        links: dict = {}
        for s3 in sorted({s_ for s_, _ in pb} | {s_ for s_, _ in pc}):
            v3, v3c = lb[s3], lb[s3] + lc[s3]
            if v3c <= 0:
                continue
            for key in passers.get(self.slot_of[s3], ()):
                if key in pb or key in pc:
                    continue
                links.setdefault(key, []).append((s3, v3, v3c))
        out: dict = {}
        for (s2, k2), ls in links.items():
            n_w = occ[s2][k2]
            if n_w * sum(x[2] for x in ls) >= CHAIN_NEGLIGIBLE:
                out.setdefault(s2, []).append((n_w, ls))
        return out

    def _none_of(self, pairs: list) -> float:
        """P(no robot of the kinds counted is on any of the sections), ``pairs`` (s, y): y the expected
        robots of those kinds on s. Poisson numbers: e^{−Σ y}; at most c robots on s (``lanes``), each
        of the kinds with probability y / N̄_s: Π_s G_s(1 − y / N̄_s), G_s the generating function of
        their number (:func:`_occupancy_law`)."""
        if self._law is None:
            return math.exp(-sum(y for _, y in pairs))
        p = 1.0
        for s, y in pairs:
            law, tot = self._law[s], self._tot[s]
            z = max(0.0, 1.0 - y / tot)
            g = 0.0
            zn = 1.0
            for pn in law:
                g += pn * zn
                zn *= z
            p *= g
        return p

    def _own_arcs(self, s: int, k: int) -> list[int]:
        key = (s, k)
        hit = self._oarcs.get(key)
        if hit is None:
            hit = self._oarcs[key] = self._arcs_of(self.own_slots(s, self.targets[k]))
        return hit

    def _arcs_of(self, slots: frozenset) -> list[int]:
        hit = self._slot_arcs.get(slots)
        if hit is None:
            hit = self._slot_arcs[slots] = [a for a, s in enumerate(self.slot_of) if s in slots]
        return hit
