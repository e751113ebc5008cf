"""Diverted robots meet the robot that blocked them again where their ways merge (congestion fixed point).

A robot r at node y that finds its first section a1 held by a robot h and turns off onto another
candidate c follows its shortest way from c; h follows its own from a1. Where the two ways join —
the first section a that both take, r entering it from an arc b_r that h does not use — r decides
about a a time Δ after h entered it, and finds a held by h when 0 ≤ Δ < H_a. On layouts with ways of
equal length (grids, ladders, parallel rails) r arrives right behind h: the q of the turn (b_r, a) is
then far above the other streams' time average that the fixed point's q counts. On a stranger's
ladder (two rails, six docks on single-lane spurs, 0.08 trips/s) the robots arriving at a spur's
node from the upper rail found the spur held 0.310 of the time, 0.113 of it by a robot that had
blocked them earlier in their trip (``benchmarks/diag_remeet.py``); the fixed point said 0.180.

With e the age of h on a1 when r found it (uniform on [0, H_a1): h is one of the robots holding a1
as a Poisson observer sees them, H_a1 its hold), T_r the time from r's decision at y to its decision at
the merge node (the wait for y's node, the holds of its way up to b_r, then b_r's crossing and travel;
crossings not in a hold added) and T_h = Σ holds of h's way from a1 up to the arc before a, minus e,
the meeting has probability

    P_meet = P(0 ≤ T_r − T_h < H_a) = |[0, H_a1) ∩ [−Δ0, H_a − Δ0)| / H_a1,   Δ0 = T_r − Σ holds,

(:func:`meet_probability`). Per target t of r: the diverted flow F_t(b1, a1 → c) (the turns onto c
not explained by c being the first section itself, free or after a wait for every candidate), the
robot holding a1 in its direction given r found it not free (a1 of one lane; on a single-lane section
with its direction's share of the slot; under avoid-deadlocks only the part found occupied, not
refused), its target t' in proportion to the time the robots bound for t' hold a1 (λ_t'(a1) H_t', H_t'
with their own all-occupied waits at a1's end), and

    p_t(b_r, a) = Σ F_t · holders · P(t') P_meet P(N_a ≥ c_a − 1) / λ_dec,t(b_r, a),

λ_dec,t the decisions at (b_r, a*) = a of the trips to t, and on a section of c_a lanes the chance that
the other robots hold the other c_a − 1 (their occupancy law, as in q). The decisions there see
1 − (1 − q)(1 − p_t).
Approximations: the diverted robot's way is its shortest way avoiding the sections of b1 and c (it
may be diverted again), h's the shortest way from a1 — on grids the robots take other ways of equal
length too, and there the term is right in total but on the wrong turns (docs/loads.md, sixth
session); blockers on sections of several lanes are left out; the time-average term of q still counts
h's stream (one robot of it).
"""

from __future__ import annotations

import math

import numpy as np

from ...network import RoadNetwork
from ...shortest_ways import SswCache

REMEET = True
"""Whether the fixed point counts diverted robots meeting their blocker again (:class:`_Remeet`)."""

MEET_SPREAD = True
"""Whether Δ0 is taken as uncertain by the waits along the two ways (normal, their variance: :func:`meet_spread`)
rather than fixed at its mean: a mean Δ0 near an edge of the meeting window otherwise counts every meeting as sure
(the one-lane 4 × 4 hall at 0.6 trips/s: node error 0.0172 → 0.0158, trip time +3.2 → +2.1 %)."""

ALL_BUSY_FIRST = True
"""Whether the turns onto the first section a* after a wait for every candidate count as taking a* (not as
diversions from another first section): the one-lane 4 × 4 hall at 0.6 trips/s 0.0185 → 0.0172."""

REMEET_NEGLIGIBLE = 1e-9
"""Diverted robots per second below which a (turn, holder's target) is left out."""


_GH_X, _GH_W = np.polynomial.hermite_e.hermegauss(16)
_GH_W = _GH_W / _GH_W.sum()


def meet_spread(delta0: float, sd: float, age_max: float, hold_a: float) -> float:
    """:func:`meet_probability` with Δ0 itself uncertain, normal with standard deviation ``sd`` (seconds: the
    waits along the two ways, which the means in Δ0 stand for), by Gauss–Hermite quadrature (16 points)."""
    if sd <= 0:
        return meet_probability(delta0, age_max, hold_a)
    return float(sum(w * meet_probability(delta0 + sd * x, age_max, hold_a) for x, w in zip(_GH_X, _GH_W)))


def meet_probability(delta0: float, age_max: float, hold_a: float) -> float:
    """P(0 ≤ Δ0 + e < H_a) for e uniform on [0, ``age_max``) (seconds; a point mass at 0 when
    ``age_max`` ≤ 0): the chance that a robot reaching the merge Δ0 + e after the one ahead entered
    section a (held ``hold_a`` seconds) finds it still there."""
    if age_max <= 0:
        return 1.0 if 0.0 <= delta0 < hold_a else 0.0
    lo = max(0.0, -delta0)
    hi = min(age_max, hold_a - delta0)
    return max(0.0, hi - lo) / age_max


class _Remeet:
    """Where the ways of a diverted robot and its blocker merge, and the q each such merge adds."""

    def __init__(self, net: RoadNetwork, cache: SswCache):
        self.net, self.cache = net, cache
        self.head = [int(x) for x in net.head]
        self.bit = [1 << int(x) for x in net.arc_section]
        self._ways: dict = {}
        self._merges: dict = {}

    def _way(self, x: int, t: int, removed: int) -> list[int] | None:
        key = (x, t, removed)
        if key not in self._ways:
            self._ways[key] = self.cache.route(x, t, removed)
        return self._ways[key]

    def merge(self, b1: int, a1: int, c: int, t: int, t2: int) -> tuple | None:
        """(r's arcs c … b_r, the merge section a, h's arcs a1 … before a) for a robot arrived by ``b1``
        bound for ``t`` that left ``a1`` for ``c`` and a robot on ``a1`` bound for ``t2``, each on its shortest
        way (r's avoiding b1's and c's sections, h's a1's); None when their ways do not join (or r's way comes
        back to a1)."""
        key = (b1, a1, c, t, t2)
        if key in self._merges:
            return self._merges[key]
        out = None
        wr = self._way_on(c, t, self.bit[b1] if b1 >= 0 else 0)
        wh = self._way_on(a1, t2, 0)
        if wh is not None and wr is not None and len(wr) > 1:
            pos = {arc: i for i, arc in enumerate(wh)}
            for j in range(1, len(wr)):
                i = pos.get(wr[j])
                if i is not None:
                    if i > 0:
                        out = (tuple(wr[:j]), wr[j], tuple(wh[:i]))
                    break
        self._merges[key] = out
        return out

    def _way_on(self, first: int, t: int, removed: int) -> list[int] | None:
        """``first``, then the shortest way to t avoiding its section and ``removed`` (None: there is none)."""
        v = self.head[first]
        if v == t:
            return [first]
        rest = self._way(v, t, removed | self.bit[first])
        return None if rest is None else [first] + rest

    def probabilities(self, per_od: list, rates: list, q_first: dict, occupied: np.ndarray, lanes: np.ndarray,
                      hold: np.ndarray, pre: np.ndarray, travel: np.ndarray, node_time: np.ndarray,
                      lam_arc: np.ndarray, own_dir: np.ndarray, room: np.ndarray, start_wait: np.ndarray,
                      wait_in_hold: np.ndarray, wait_var: np.ndarray | None = None) -> dict:
        """t → array (n_arcs + 1, n_arcs) of p_t(b, a): the chance that a robot bound for t deciding at the
        end of b finds its first section a held by a robot that blocked it earlier (module text).

        ``q_first[t]`` the not-free probabilities of a* the trips to t saw (occupied or refused),
        ``occupied`` the occupied part q, ``lam_arc`` the flows per section direction (robots/s), ``own_dir[a]``
        a's direction's share of its slot's occupancy (1 unless single-lane),
        ``node_time[a]`` the time spent crossing a's tail node that is not in a's hold (seconds), ``room[a]``
        the chance that the other robots hold all but one of a's lanes (1 for one lane): meeting h on a makes a
        not free only then, ``start_wait[b]`` the mean wait at b's end for the node ahead (the diverted robot
        leaves the node after it; 0 at the origin), ``wait_in_hold[a]`` the all-occupied waits at a's end that
        a's hold counts (pooled over the robots' targets; per target from the pairs' waits here), ``wait_var[a]``
        the variance of the wait at a's end (s²; the two ways' waits independent, Δ normal: :func:`meet_spread`)."""
        m = self.net.n_arcs
        idx = self.net.index
        lam_t: dict = {}
        dec_t: dict = {}
        div_t: dict = {}
        wait_t: dict = {}  # t -> [seconds waited for every candidate after arriving by a, decisions there] per a
        for od, r in zip(per_od, rates):
            t = idx[od.destination]
            if t not in lam_t:
                lam_t[t] = np.zeros(m)
                dec_t[t] = {}
                div_t[t] = {}
                wait_t[t] = np.zeros((2, m))
            lam_t[t] += r * od.arc_traversals
            for b, (_cnt, sec) in od.waits.items():
                if b >= 0:
                    wait_t[t][0, b] += r * sec
            qt = q_first[t]
            dec = dec_t[t]
            firsts: dict = {}  # b -> [(a*, decisions that found it not free)]
            dec_b: dict = {}  # b -> decisions after arriving by b
            for (b, a), v in od.decisions.items():
                if b >= 0:
                    wait_t[t][1, b] += r * v
                dec[(b, a)] = dec.get((b, a), 0.0) + r * v
                firsts.setdefault(b, []).append((a, v * qt[b + 1, a]))
                dec_b[b] = dec_b.get(b, 0.0) + v
            div = div_t[t]
            for (b, c), v in od.turns.items():
                fs = firsts.get(b)
                if not fs:
                    continue
                d_bc = od.decisions.get((b, c), 0.0)
                free_first = d_bc * (1 - qt[b + 1, c])  # c taken as the free a*
                if ALL_BUSY_FIRST and d_bc > 0 and b in od.waits:
                    # ... or after waiting for every candidate (taken as ending on a*: not a diversion)
                    free_first += od.waits[b][0] * d_bc / dec_b[b]
                extra = v - free_first
                tot = sum(w for a1, w in fs if a1 != c)
                if extra <= 0 or tot <= 0:
                    continue
                for a1, w in fs:
                    if a1 != c and w > 0:
                        key = (b, a1, c)
                        div[key] = div.get(key, 0.0) + r * extra * w / tot
        targets = sorted(lam_t)
        out = {t: np.zeros((m + 1, m)) for t in targets}
        # the robots holding a1, by target t2: a Poisson observer finds them in proportion to the time they hold it,
        # λ_t2 H_t2 — those bound for a congested exit wait longer at a1's end (their all-occupied waits, per target)
        share_t: dict = {}
        for a1 in {k[1] for d in div_t.values() for k in d}:
            kinds = []
            for t2 in targets:
                if lam_t[t2][a1] > 0:
                    w_sec, n_dec = wait_t[t2][:, a1]
                    w2 = w_sec / n_dec if wait_in_hold[a1] > 0 and n_dec > 0 else 0.0
                    h2 = max(hold[a1] - wait_in_hold[a1] + w2, 1e-9)
                    kinds.append((t2, lam_t[t2][a1] * h2, h2))
            tot = sum(x[1] for x in kinds)
            if tot > 0:
                share_t[a1] = [(t2, v / tot, h2) for t2, v, h2 in kinds]
        for t in targets:
            acc = out[t]
            qt = q_first[t]
            for (b1, a1, c), f in div_t[t].items():
                if lanes[a1] > 1:  # the age law of one holder (module text); on several lanes not modelled
                    continue
                occ = occupied[b1 + 1, a1] / qt[b1 + 1, a1] if qt[b1 + 1, a1] > 0 else 0.0
                # its one holder is of a1's direction (on a single-lane section: with its share of the slot)
                f = f * min(occ, 1.0) * own_dir[a1]
                for t2, s, h1 in share_t.get(a1, ()):
                    if f * s < REMEET_NEGLIGIBLE:
                        continue
                    mg = self.merge(b1, a1, c, t, t2)
                    if mg is None:
                        continue
                    r_arcs, a, h_arcs = mg
                    b_r = r_arcs[-1]
                    t_r = (start_wait[b1] if b1 >= 0 else 0.0) + node_time[b_r] + pre[b_r] + travel[b_r] \
                        + sum(hold[x] + node_time[x] for x in r_arcs[:-1])
                    t_h = h1 + sum(hold[x] + node_time[x] for x in h_arcs[1:])
                    if wait_var is not None and MEET_SPREAD:
                        var = sum(wait_var[x] for x in r_arcs[:-1]) + sum(wait_var[x] for x in h_arcs[1:])
                        p = meet_spread(t_r - t_h, math.sqrt(var), h1, hold[a]) * room[a]
                    else:
                        p = meet_probability(t_r - t_h, h1, hold[a]) * room[a]
                    if p > 0:
                        acc[b_r + 1, a] += f * s * p
            for (b, a), v in dec_t[t].items():
                if acc[b + 1, a] > 0:
                    acc[b + 1, a] = min(1.0, acc[b + 1, a] / v) if v > 0 else 0.0
            # merges at turns the trips to t do not decide at (another a*) add nothing
            mask = np.zeros((m + 1, m), dtype=bool)
            for (b, a) in dec_t[t]:
                mask[b + 1, a] = True
            acc[~mask] = 0.0
        return out
