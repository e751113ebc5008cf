"""Routing policies of the fleet simulation: which candidate a robot takes at each node.

A robot at node u on a trip to t, having used the road sections U (the edge-simple
restriction of the trip), has the candidates e = (u, x) with e ∉ U and
d(u, x) = l(e) + ssw(x, t) on the network without U ∪ {e} finite (DESIGN §3). The candidates,
their distances, the 1/d draw and the shortest choice live in :mod:`robotraffic.shortest_ways`
(shared with ``loads/``); they are re-exported here for the simulation's modules.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..shortest_ways import Candidate, SswCache, candidates, draw, shortest

__all__ = ["SswCache", "Candidate", "candidates", "draw", "shortest", "POLICIES", "make_policy"]


class Policy:
    """Routing policy: one hook, :meth:`choose`.

    ``choose(cands, is_free, rng)`` returns ``(arc, None)`` to take a free arc now, or
    ``(None, arcs)`` to wait until the first of ``arcs`` has a free slot.
    """

    name = "policy"

    def choose(self, cands: list[Candidate], is_free: Callable[[int], bool], rng: np.random.Generator):
        raise NotImplementedError


class ShortestPolicy(Policy):
    """Always the shortest way; wait for it when it is occupied."""

    name = "shortest"

    def choose(self, cands, is_free, rng):
        a = shortest(cands)
        return (a, None) if is_free(a) else (None, [a])


class StatisticalPolicy(Policy):
    """Always draw from the full inverse-distance distribution, then wait if needed."""

    name = "statistical"

    def choose(self, cands, is_free, rng):
        a = draw(cands, rng)
        return (a, None) if is_free(a) else (None, [a])


class ShortestUnlessOccupiedPolicy(Policy):
    """The shortest way's first section if free; else a free other candidate ∝ 1/d; else wait for any."""

    name = "shortest-unless-occupied"

    def choose(self, cands, is_free, rng):
        a = shortest(cands)
        if is_free(a):
            return a, None
        free = [c for c in cands if c[0] != a and is_free(c[0])]
        if free:
            return draw(free, rng), None
        return None, [c[0] for c in cands]


POLICIES: dict[str, type[Policy]] = {
    p.name: p for p in (ShortestPolicy, StatisticalPolicy, ShortestUnlessOccupiedPolicy)
}


def make_policy(name: str) -> Policy:
    return POLICIES[name]()
