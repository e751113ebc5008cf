"""Traffic control: which robot may enter which place, as objects with one hook each.

The engine asks its control two questions: at a node, *which section may this robot take
now* (:meth:`TrafficControl.choose_arc`), and on a section, *may it enter the node ahead
now* (:meth:`TrafficControl.may_enter_node`). A refusal comes with what to wait for: slots
to queue on (granted in queue order when they free) and slots to watch (a release there
wakes the robot to decide again).

``hold-and-wait`` (:class:`HoldAndWait`) admits whenever the place has room: the routing
policy alone decides, deadlocks can form and are handled by :mod:`robotraffic.sim.deadlock`.

``avoid-deadlocks`` (:class:`AvoidDeadlocks`) is a Banker's-style admission (Habermann 1969;
Reveliotis's single-unit resource allocation systems), with the places that never block as
the escape. Every robot has a *plan*: the sections its routing policy will take if nobody is
in the way, up to the next node without a capacity limit (a *sink*: a robot there holds
nothing anyone else needs). A robot enters a capacity-limited node only together with the
section it leaves by, so a robot in a node always moves on and only section directions
appear in plans. A state is **safe** when the robots can be ordered so that each, once the
robots before it are gone, finds every section of its plan empty — the escape graph
(h → v when h holds a section of v's plan) is acyclic. A move is admitted only if the state
after it is safe; every robot keeps a rank, a topological order of that graph's edges into
robots that hold a section (only those can be on a cycle; a robot holding nothing may carry a
stale rank, see :meth:`AvoidDeadlocks._holds`), so the check is a look at the ranks of the
mover's neighbours, repaired locally when needed
(:meth:`AvoidDeadlocks.escapes`). Safe states have no circular wait, and in a safe state the
first robot of the order can always make its next planned move, so the fleet never stops
(docs/simulation.md gives the proof sketch and the layouts where it holds). The repair is
bounded (``budget`` robots); a repair that runs out refuses, which keeps the guarantee.
"""

from __future__ import annotations

import heapq
import math
from typing import TYPE_CHECKING

from .routing import Candidate, candidates, draw, shortest

if TYPE_CHECKING:  # pragma: no cover
    from .engine import FleetSimulation
    from .records import Robot
    from .resources import Slot

__all__ = ["TrafficControl", "HoldAndWait", "AvoidDeadlocks", "CONTROLS", "make_control", "guarantee_problems"]

Need = list  # [(slot, direction), ...]


class TrafficControl:
    """Admission of robots to places; one object per simulation.

    ``choose_arc(robot, u, t, used, cands)`` returns ``(arc, None, None)`` to take ``arc``
    now, or ``(None, queue, watch)``: ``queue`` a list of ``(slot, direction, priority,
    payload)`` to queue on, ``watch`` a list of slots whose release should wake the robot.
    ``may_enter_node(robot, x, arc)`` returns ``(True, None, None)`` or the same refusal.
    ``entered_arc`` / ``entered_node`` are called after the robot took the slot.
    """

    name = "control"
    wants_candidates = True  # the engine computes the candidates at every node for choose_arc

    def __init__(self, sim: FleetSimulation):
        self.sim = sim
        self.counting = sim.policy.name == "shortest-unless-occupied"  # congestion counters

    def plan_at(self, robot: Robot, u: int, t: int, used: int):
        """Without ``wants_candidates``: something true while the robot has a way on (its plan)."""
        raise NotImplementedError

    def is_reroute(self, robot: Robot, arc: int, cands) -> bool:
        """Whether taking ``arc`` left the shortest way (counted in ``reroutes``)."""
        return arc != shortest(cands)

    def choose_arc(self, robot: Robot, u: int, t: int, used: int, cands: list[Candidate]):
        raise NotImplementedError

    def may_enter_node(self, robot: Robot, x: int, arc: int, t: int, used: int):
        raise NotImplementedError

    def may_enter_origin(self, robot: Robot, s: int, t: int):
        """A robot appearing at (or starting from outside) its origin's capacity-limited slot."""
        raise NotImplementedError

    def entered_arc(self, robot: Robot, arc: int) -> None:
        self._note_taken(robot, arc)

    def entered_node(self, robot: Robot, x: int) -> None:
        pass

    def new_segment(self, robot: Robot) -> None:
        """The robot's plan is void (a new trip, an operator move)."""
        robot.came_by = -1

    def left(self, robot: Robot) -> None:
        """The robot left the system (open mode: it reached its destination)."""

    # ---------------------------------------------------------------- congestion counters
    def _note_decision(self, robot: Robot, u: int, used: int, pref: int, blocked: bool, alts) -> None:
        """Count a shortest-unless-occupied decision once (its first evaluation) after the warm-up.

        ``pref`` is the first section of the shortest way, ``blocked`` whether it was not free
        (occupied, or refused by the control), ``alts`` (arc, free[, tried, refused]) of the other
        candidates, looked at only when ``blocked``: free means not occupied and not refused;
        tried, that the control was asked to admit it (it was free and drawn), refused, that it
        said no. Per (arrival arc, section direction): ``decisions`` [decisions, not free],
        ``alt_checks`` [looks, not free, tried, refused]; ``target_decisions`` / ``target_alt_checks``
        the same per (arrival arc, section direction, the trip's destination).
        """
        key = (robot.trip.trip if robot.trip is not None else -1, u, used)
        if robot.decided == key:
            return
        robot.decided = key
        robot.all_busy = None
        sim = self.sim
        if sim.env.now < sim._warm:
            return
        b = robot.came_by
        res = sim.result
        c = res.decisions.get((b, pref))
        if c is None:
            c = res.decisions[(b, pref)] = [0, 0]
        c[0] += 1
        t = robot.trip.destination if robot.trip is not None else -1
        ct = res.target_decisions.get((b, pref, t))  # the same counts per target (refusals depend on the plan)
        if ct is None:
            ct = res.target_decisions[(b, pref, t)] = [0, 0]
        ct[0] += 1
        if not blocked:
            return
        c[1] += 1
        ct[1] += 1
        any_free = False
        for a, free, *how in alts:
            k = res.alt_checks.get((b, a))
            if k is None:
                k = res.alt_checks[(b, a)] = [0, 0, 0, 0]
            kt = res.target_alt_checks.get((b, a, t))
            if kt is None:
                kt = res.target_alt_checks[(b, a, t)] = [0, 0, 0, 0]
            k[0] += 1
            kt[0] += 1
            if free:
                any_free = True
            else:
                k[1] += 1
                kt[1] += 1
            if how and how[0]:
                k[2] += 1
                kt[2] += 1
                if how[1]:
                    k[3] += 1
                    kt[3] += 1
        if not any_free:
            robot.all_busy = (b, pref)

    def _note_taken(self, robot: Robot, arc: int) -> None:
        """The robot entered ``arc``: its next decision's arrival arc; the outcome of an all-occupied wait."""
        robot.came_by = arc
        if robot.all_busy is not None:
            key = (*robot.all_busy, arc)
            res = self.sim.result
            res.wait_choices[key] = res.wait_choices.get(key, 0) + 1
            robot.all_busy = None


class HoldAndWait(TrafficControl):
    """Enter whenever there is room; the routing policy decides among the candidates."""

    name = "hold-and-wait"

    def may_enter_origin(self, robot, s, t):
        ns = self.sim.node_slot[s]
        if ns.is_free():
            return True, None, None
        return False, [(ns, -1, 0, None)], []

    def choose_arc(self, robot, u, t, used, cands):
        sim = self.sim
        arc, wait_arcs = sim.policy.choose(cands, sim._arc_free, sim.rng_routing)
        if self.counting:  # the same state the policy just saw: nothing moved meanwhile
            pref = shortest(cands)
            blocked = not sim._arc_free(pref)
            self._note_decision(robot, u, used, pref, blocked,
                                [(a, sim._arc_free(a)) for a, _ in cands if a != pref] if blocked else ())
        if arc is not None:
            return arc, None, None
        return None, [(sim.arc_slot[a], sim.arc_dir[a], 0, a) for a in wait_arcs], []

    def may_enter_node(self, robot, x, arc, t, used):
        ns = self.sim.node_slot[x]
        if ns.is_free():
            return True, None, None
        return False, [(ns, -1, self.sim.arc_prio[arc], None)], []


class AvoidDeadlocks(TrafficControl):
    """Admit a move only into a safe state (see the module text)."""

    name = "avoid-deadlocks"
    wants_candidates = False  # the plan says where the robot goes; candidates only when it deviates

    def __init__(self, sim: FleetSimulation, budget: int = 256):
        super().__init__(sim)
        self.budget = budget
        self.renumbers = 0
        # plans are a function of (node, target, used sections) unless the policy draws them
        self._memo: dict | None = None if sim.policy.name == "statistical" else {}
        self._tree_plans: dict[int, dict[int, list[int]]] = {}  # target -> node -> its tree plan
        self.sink = [s is None for s in sim.node_slot]
        self.open_mode = sim.cfg.mode == "open"
        self._park: dict[int, Need] = {}
        self.searches = 0
        self.refusals = 0
        # ranks are distinct: ``_owner`` maps a rank to the robot in the system that has it; a
        # robot gets one (``_top`` + 1) when its first trip starts, gives it back when it leaves
        self._owner: dict[float, Robot] = {}
        self._top = 0.0
        # section slots granted from a queue to a robot whose process has not yet resumed
        # (it holds the slot, ``robot.arc`` is not yet set)
        self._granted: dict[Robot, Slot] = {}
        self.plan_keeps = 0  # preferred plans not taken on a section because they would be unsafe
        for slot in sim._all_slots():
            if slot.kind != "node" or math.isfinite(slot.capacity):
                slot.gate = self._gate

    # ---------------------------------------------------------------- plans
    def _step(self, cands: list[Candidate]) -> int:
        if self.sim.policy.name == "statistical":
            return draw(cands, self.sim.rng_routing)
        return shortest(cands)

    def route_from(self, x: int, t: int, used: int, first: int | None = None) -> list[int]:
        """Arcs the robot drives from x if unobstructed, up to the first sink or t.

        ``first``: the first arc is given (a deviation); the rest follows the policy.
        """
        key = None
        if self._memo is not None:
            if first is None and x != t:  # the tree way when it avoids ``used``: no search, no memo
                tg = self.sim.cache.target(t)
                if not tg.tree[x] & used and tg.h0[x] < math.inf:
                    return self._tree_plan(tg, x, t)
            key = (x, t, used, first)
            hit = self._memo.get(key)
            if hit is not None:
                return hit
            if len(self._memo) > 20_000:  # bounded: plans of past (node, target, used) states
                self._memo.clear()
        sim = self.sim
        if sim.policy.name != "statistical":  # one shortest way (tree or A*), cut at the first sink
            if first is not None:
                head = sim.arc_head[first]
                if head == t or self.sink[head]:
                    arcs = [first]
                else:
                    # the rest is the plan from head with the first arc's section used: the same cut
                    # shortest way, shared with the robot's own query once it is there (one A* for both)
                    arcs = [first, *self.route_from(head, t, used | sim.arc_bit[first])]
                self._memo[key] = arcs
                return arcs
            else:
                full = sim.cache.route(x, t, used) or []
            arcs = []
            for a in full:
                arcs.append(a)
                v = sim.arc_head[a]
                if v == t or self.sink[v]:
                    break
            if key is not None:
                self._memo[key] = arcs
            return arcs
        arcs: list[int] = []
        v, u_set = x, used
        while True:
            if first is not None:
                a, first = first, None
            else:
                cands = candidates(sim.cache, v, t, u_set)
                if not cands:
                    if key is not None:
                        self._memo[key] = arcs
                    return arcs
                a = self._step(cands)
            arcs.append(a)
            u_set |= sim.arc_bit[a]
            v = sim.arc_head[a]
            if v == t or self.sink[v] or len(arcs) > sim.net.n_arcs:
                if key is not None:
                    self._memo[key] = arcs
                return arcs

    def _tree_plan(self, tg, x: int, t: int) -> list[int]:
        """The arcs of x's tree way to t (``SswCache.route`` when it avoids the removed set), up to
        the first sink or t: what :meth:`route_from` gives then. Computed once per (x, t) and
        shared (plans are never changed in place, only replaced)."""
        plans = self._tree_plans.get(t)
        if plans is None:
            plans = self._tree_plans[t] = {}
        arcs = plans.get(x)
        if arcs is None:
            head, sink, nxt = self.sim.arc_head, self.sink, tg.next_arc
            arcs = []
            v = x
            while True:
                a = nxt[v]
                arcs.append(a)
                v = head[a]
                if v == t or sink[v]:
                    break
            plans[x] = arcs
        return arcs

    def need_of(self, route: list[int]) -> Need:
        """The section-direction slots of a route. Capacity-limited nodes are not in it: under
        this control a robot enters one only together with the section it leaves by (the
        "don't block the box" rule), so a robot in a node always moves on."""
        sim = self.sim
        return [(sim.arc_slot[a], sim.arc_dir[a]) for a in route]  # a list per plan: cheap next to the route

    def park_need(self, x: int) -> Need:
        """Slots of the shortest way from x to the nearest sink (a robot with no plan at a limited place)."""
        need = self._park.get(x)
        if need is None:
            sim = self.sim
            dist = {x: 0.0}
            via: dict[int, int] = {}
            heap = [(0.0, x)]
            goal = None
            while heap:
                d, v = heapq.heappop(heap)
                if d > dist.get(v, math.inf):
                    continue
                if v != x and self.sink[v]:
                    goal = v
                    break
                for a, y, _bit, w in sim.cache.out[v]:
                    if d + w < dist.get(y, math.inf):
                        dist[y] = d + w
                        via[y] = a
                        heapq.heappush(heap, (d + w, y))
            route: list[int] = []
            if goal is not None:
                v = goal
                while v != x:
                    a = via[v]
                    route.append(a)
                    v = int(sim.net.tail[a])
                route.reverse()
            need = self.need_of(route) if goal is not None else [(None, -1)]  # no sink reachable: never escapes
            self._park[x] = need
        return need

    def _remaining(self, robot: Robot) -> tuple[Need, int]:
        if robot.ni < len(robot.need):
            return robot.need, robot.ni
        if robot.trip is not None or self.sink[robot.node] or self.open_mode:
            return [], 0  # mid-trip with the plan done: its next place is a sink (or it leaves)
        return self.park_need(robot.node), 0

    @staticmethod
    def _drop(s: Slot, robot: Robot) -> None:
        k = s.needers.get(robot, 0)
        if k <= 1:
            s.needers.pop(robot, None)
        else:
            s.needers[robot] = k - 1

    def _set_plan(self, robot: Robot, route: list[int], need: Need) -> None:
        """Replace the robot's plan, keeping every slot's ``needers`` (plans that pass it) exact."""
        old = robot.need
        for s, _ in old[robot.ni:]:  # _drop, inlined
            if s is not None:
                nd = s.needers
                k = nd.get(robot, 0)
                if k <= 1:
                    nd.pop(robot, None)
                else:
                    nd[robot] = k - 1
        for s, _ in need:
            if s is not None:
                nd = s.needers
                nd[robot] = nd.get(robot, 0) + 1
        robot.route = route
        robot.need = need
        robot.ni = 0

    def _advance(self, robot: Robot) -> None:
        s = robot.need[robot.ni][0]
        if s is not None:
            self._drop(s, robot)
        robot.ni += 1

    def new_segment(self, robot: Robot) -> None:
        robot.came_by = -1
        self._set_plan(robot, [], [])
        if not self._registered(robot):  # a robot new to the control: a rank nobody has (it holds nothing)
            self._set_rank(robot, math.floor(self._top) + 1.0)

    def _ensure_plan(self, robot: Robot, u: int, t: int, used: int) -> None:
        if robot.route and self.sim.arc_tail[robot.route[0]] == u:
            if self._memo is None:
                return
            # the plan goes on unless the shortest way from here (a function of (u, t, used) only)
            # starts differently — ways of equal length after an A* plan: the first section of the
            # shortest way is then the same at every visit of a state (congestion loads rely on it)
            fresh = self.route_from(u, t, used)
            if not fresh or fresh[0] == robot.route[0]:
                return
            self._replan(robot, fresh)
            return
        self._replan(robot, self.route_from(u, t, used))

    def _replan(self, robot: Robot, route: list[int]) -> None:
        """Give the robot a new plan — at once if it holds no section, else only if safe.

        A robot that holds no section has no edge out of it in the escape graph, so its plan
        (edges into it) cannot close a cycle; its rank is set when it next moves. A robot on a
        section (at its end, waiting for the node ahead) keeps the robots behind it waiting:
        its new plan is taken only if the state with it stays safe (the check of a move into
        the section it already holds), else it keeps the plan it was admitted with.
        """
        need = self.need_of(route)
        if robot.arc >= 0:
            ok, _ = self.escapes(robot, self.sim.arc_slot[robot.arc], need, 0)
            if not ok:
                self.plan_keeps += 1
                return
        self._set_plan(robot, route, need)

    # ---------------------------------------------------------------- safety
    def _held(self, robot: Robot) -> list:
        sim = self.sim
        out = []
        if robot.arc >= 0:
            out.append(sim.arc_slot[robot.arc])
        if robot.reserved is not None:
            out.append(sim.arc_slot[robot.reserved])
        g = self._granted.get(robot)
        if g is not None:
            out.append(g)
        return out

    def _holds(self, robot: Robot) -> bool:
        """Whether the robot holds a section slot (on it, reserved with a node, or granted).

        Only such robots have edges out of them in the escape graph, so only they can be on a
        cycle, and the ranks are kept a topological order of the edges *into* them: a robot
        that holds nothing may keep a stale rank (its plan is set without a check, see
        :meth:`_replan`), and its rank bounds nobody's move.
        """
        return robot.arc >= 0 or robot.reserved is not None or robot in self._granted

    def _renumber(self) -> None:
        """Ranks 0, 1, 2, ... in the present order (ranks are distinct, so the order is kept)."""
        self._owner.clear()
        for k, r in enumerate(sorted(self.sim.robots(), key=lambda q: q.rank)):
            r.rank = float(k)
            self._owner[r.rank] = r
        self._top = float(len(self._owner))
        self.renumbers += 1

    def _registered(self, robot: Robot) -> bool:
        return self._owner.get(robot.rank) is robot

    def _set_rank(self, robot: Robot, value: float) -> None:
        if self._owner.get(robot.rank) is robot:
            del self._owner[robot.rank]
        robot.rank = value
        self._owner[value] = robot
        if value > self._top:
            self._top = value

    def _free_rank(self, value: float, lo: float, hi: float) -> float | None:
        """A rank no other robot has, in the open interval (lo, hi), starting from ``value``
        (inside it); None when floating point leaves none (renumber then)."""
        owner = self._owner
        while value in owner:
            value = value + 1.0 if hi == math.inf else 0.5 * (value + hi)
            if not lo < value < hi:
                return None
        return value

    def left(self, robot: Robot) -> None:
        """The robot left the system (open mode: it reached its destination)."""
        if self._owner.get(robot.rank) is robot:
            del self._owner[robot.rank]

    def _after(self, mover: Robot, target: Slot) -> list:
        """The section slots ``mover`` holds after moving into ``target``: the target, and the
        section it stands on (at the end of a section it keeps it until it is in the node ahead;
        entering from a queue, its process may take a moment to let go)."""
        if mover.arc >= 0:
            s = self.sim.arc_slot[mover.arc]
            if s is not target:
                return [target, s]
        return [target]

    def escapes(self, mover: Robot, target: Slot, need: Need, i0: int) -> tuple[bool, Slot | None]:
        """Whether the state with ``mover`` moved into ``target`` (its plan then ``need[i0:]``) is safe.

        Returns (safe, first slot of its plan held by another robot); that slot is what to
        watch when refused.

        The *escape graph* has an edge h → v when h holds a slot of v's plan (v can pass
        only after h has gone). The state is safe when the graph is acyclic: removing robots
        in a topological order, each finds its plan empty. Every robot keeps a ``rank``, a
        topological order of the current graph (ranks are distinct). The move changes only
        the mover's edges: it now follows the holders of its plan's slots (``lo``: their
        highest rank) and precedes the robots that hold a section and whose plans pass a slot
        it holds afterwards — ``target`` and the section it stands on (``hi``: their lowest
        rank; a robot holding nothing has no edge out, cannot close a cycle, and may carry a
        stale rank, see :meth:`_holds`). If lo < hi a
        rank between keeps the order; else the order is repaired locally as in Pearce and
        Kelly's dynamic topological sort (2006), or a cycle is found: unsafe.
        """
        lo = -math.inf
        blocked = None
        for s, _ in (need[i0:] if i0 else need):
            if s is None:
                return False, None
            hs = s.holders
            if hs:
                for h in hs:
                    if h is not mover:
                        if blocked is None:
                            blocked = s
                        if h.rank > lo:
                            lo = h.rank
        hi = math.inf
        after = self._after(mover, target)
        granted = self._granted
        for s in after:
            for w in s.needers:
                # w is not mover and w.rank < hi and self._holds(w), inlined
                if w.rank < hi and w is not mover and (w.arc >= 0 or w.reserved is not None or w in granted):
                    hi = w.rank
        if lo < hi:
            r = mover.rank
            if lo < r < hi and self._owner.get(r) is mover:  # registered
                return True, blocked
            if lo == -math.inf:
                want = hi - 1.0
            elif hi == math.inf:
                want = lo + 1.0
            else:
                want = 0.5 * (lo + hi)
            value = self._free_rank(want, lo, hi) if lo < want < hi else None
            if value is None:
                self._renumber()
                return self.escapes(mover, target, need, i0)
            self._set_rank(mover, value)
            return True, blocked
        self.searches += 1
        return self._repair(mover, after, need, i0, lo), blocked

    def _repair(self, mover: Robot, after: list, need: Need, i0: int, lo: float) -> bool:
        """Repair the order: the robots the mover waits for (ranked from ``lower`` up) first,
        then the mover, then the robots that wait for it (ranked up to ``lo``).

        ``after``: the section slots the mover holds after the move. The back set always
        holds the mover's blocker ranked ``lo`` and the forward set the robots of ``low``, so
        both are non-empty and the pooled ranks lie in [lower, lo]. Robots of the forward set
        only move up and those of the back set only down (the k-th smallest of a set is at
        most the k-th smallest of a superset), so edges to robots outside both sets keep
        their order; all ranks being distinct, the new order is strict.
        """
        low = [w for s in after for w in s.needers if w is not mover and w.rank <= lo and self._holds(w)]
        lower = min(w.rank for w in low)
        budget = self.budget
        # forward: robots that (transitively) wait for the mover, ranked at most lo
        fwd: set = set()
        stack = list(low)
        while stack:
            v = stack.pop()
            if v in fwd:
                continue
            fwd.add(v)
            if len(fwd) > budget:
                return False
            for s in self._held(v):
                for y in s.needers:
                    if y is mover:
                        return False  # the mover waits for a robot that waits for it
                    if y not in fwd and y.rank <= lo and self._holds(y):
                        stack.append(y)
        # backward: robots the mover (transitively) waits for, ranked at least `lower`
        back: set = set()
        stack = []
        for k in range(i0, len(need)):
            for h in need[k][0].holders:
                if h is not mover and h.rank >= lower:
                    stack.append(h)
        while stack:
            v = stack.pop()
            if v in back:
                continue
            if v in fwd:
                return False
            back.add(v)
            if len(back) > budget:
                return False
            vneed, vi = self._remaining(v)
            for k in range(vi, len(vneed)):
                s = vneed[k][0]
                if s is None:
                    return False
                if s in after:
                    return False  # v waits for a place the mover holds, and the mover waits for v
                for h in s.holders:
                    if h is not v and h is not mover and h not in back and h.rank >= lower:
                        stack.append(h)
        # the pooled ranks of both sets, back ones first, then the mover between them and the forward ones
        order = sorted(back, key=lambda r: r.rank) + sorted(fwd, key=lambda r: r.rank)
        pool = sorted(r.rank for r in order)
        nb = len(back)
        a, b = pool[nb - 1], pool[nb]
        for r in order:  # give the pooled ranks back, then hand them out in the new order
            if self._owner.get(r.rank) is r:
                del self._owner[r.rank]
        for r, value in zip(order, pool):
            self._set_rank(r, value)
        x_rank = self._free_rank(0.5 * (a + b), a, b) if a < 0.5 * (a + b) < b else None
        if x_rank is None:
            self._renumber()  # keeps the new order of the sets; the mover is placed again
            return self.escapes(mover, after[0], need, i0)[0]
        self._set_rank(mover, x_rank)
        return True

    # ---------------------------------------------------------------- hooks
    def _try_arc(self, robot: Robot, a: int, u: int, t: int, used: int):
        """(admitted, plan route, plan need, blocker) for taking arc a now (slot has room)."""
        sim = self.sim
        slot = sim.arc_slot[a]
        if robot.route and robot.route[0] == a and robot.ni < len(robot.need) and robot.need[robot.ni][0] is slot:
            route, need, i = robot.route, robot.need, robot.ni
        else:
            route = self.route_from(u, t, used, first=a)
            need, i = self.need_of(route), 0
        ok, blocker = self.escapes(robot, slot, need, i + 1)
        return ok, route, need, i, blocker

    def plan_at(self, robot, u, t, used):
        self._ensure_plan(robot, u, t, used)
        return robot.route

    def is_reroute(self, robot, arc, cands) -> bool:
        return robot.deviated

    def choose_arc(self, robot, u, t, used, cands):
        return self._pick(robot, u, t, used, queue_full=True)

    def _pick(self, robot, u, t, used, queue_full: bool):
        """The section to take from u now: the plan's, else (shortest-unless-occupied) a free
        admissible other one drawn ∝ 1/d. Returns (arc, None, None) or (None, queue, watch);
        full slots are queued on when ``queue_full``, else watched."""
        sim = self.sim
        self._ensure_plan(robot, u, t, used)
        robot.deviated = False
        if not robot.route:
            return None, [], []
        pref = robot.route[0]
        queue, watch = [], []
        slot = sim.arc_slot[pref]
        if slot.is_free(sim.arc_dir[pref], robot):
            ok, route, need, i, blocker = self._try_arc(robot, pref, u, t, used)
            if ok:
                if self.counting:
                    self._note_decision(robot, u, used, pref, False, ())
                return pref, None, None
            self.refusals += 1
            if blocker is not None:
                watch.append(blocker)
        elif queue_full:
            queue.append((slot, sim.arc_dir[pref], 0, pref))
        else:
            watch.append(slot)
        if sim.policy.name != "shortest-unless-occupied":
            return None, queue, watch
        free = []
        alts = [c for c in candidates(sim.cache, u, t, used) if c[0] != pref]
        for a, dist in alts:
            s = sim.arc_slot[a]
            if s.is_free(sim.arc_dir[a], robot):
                free.append((a, dist))
            elif queue_full:
                queue.append((s, sim.arc_dir[a], 0, a))
            else:
                watch.append(s)
        free_set = {a for a, _ in free}
        refused: set = set()
        # draw ∝ 1/d among the free ones, dropping any the control refuses and drawing again:
        # the same law as drawing ∝ 1/d among the admissible ones, with one plan per draw
        taken = None
        while free:
            a = draw(free, sim.rng_routing)
            ok, route, need, i, blocker = self._try_arc(robot, a, u, t, used)
            if ok:
                self._set_plan(robot, route, need)
                robot.deviated = True
                taken = a
                break
            refused.add(a)
            self.refusals += 1
            if blocker is not None:
                watch.append(blocker)
            free = [c for c in free if c[0] != a]
        if self.counting:  # a free candidate the control refused counts as not free, as the first section does
            self._note_decision(robot, u, used, pref, True,
                                [(a, a in free_set and a not in refused, a == taken or a in refused, a in refused)
                                 for a, _ in alts])
        if taken is not None:
            return taken, None, None
        return None, queue, watch

    def _reserve_exit(self, robot: Robot, x: int, t: int, used: int):
        """Before entering the capacity-limited node x: take the section it will leave x by.

        Returns (True, None, None) with the exit taken (``robot.reserved``), or a refusal
        whose ``watch`` lists the exits that are full and what blocks the others.
        """
        sim = self.sim
        arc, _queue, watch = self._pick(robot, x, t, used, queue_full=False)
        if arc is None:
            return False, [], watch
        sim.arc_slot[arc]._take(robot, sim.arc_dir[arc], sim.env.now)
        robot.reserved = arc
        self._bookkeep(robot, arc)
        return True, None, None

    def may_enter_origin(self, robot, s, t):
        sim = self.sim
        ns = sim.node_slot[s]
        if not ns.is_free():
            return False, [(ns, -1, 0, None)], []
        return self._reserve_exit(robot, s, t, 0)

    def may_enter_node(self, robot, x, arc, t, used):
        sim = self.sim
        ns = sim.node_slot[x]
        if not ns.is_free():
            return False, [(ns, -1, sim.arc_prio[arc], None)], []
        if x == t:
            return True, None, None
        return self._reserve_exit(robot, x, t, used)

    def _gate(self, robot: Robot, slot: Slot, direction: int, payload) -> bool:
        """Asked by a slot before it grants ``robot``; a refusal makes the robot watch what blocks it."""
        ctx = robot.wait_ctx
        if ctx is None:
            return True
        if slot.kind == "node":
            _, x, t, used = ctx
            if x == t:
                return True
            ok, _queue, watch = self._reserve_exit(robot, x, t, used)
            if ok:
                return True
        else:
            u, t, used, _cands = ctx
            ok, route, need, i, blocker = self._try_arc(robot, payload, u, t, used)
            if ok:
                if route is not robot.route:  # the plan it was admitted with, at once
                    self._set_plan(robot, route, need)
                    robot.deviated = True
                self._granted[robot] = slot  # it holds the slot from now on, robot.arc follows
                return True
            watch = [blocker] if blocker is not None else []
        self.refusals += 1
        for w in watch:
            w.watch(robot)
            robot.watching.append(w)
        return False

    def _bookkeep(self, robot: Robot, arc: int) -> None:
        if robot.route and robot.route[0] == arc and robot.ni < len(robot.need):
            robot.route = robot.route[1:]
            self._advance(robot)
        else:  # defensive: the plan did not start with this arc
            self._set_plan(robot, [], [])

    def entered_arc(self, robot, arc):
        self._note_taken(robot, arc)
        self._granted.pop(robot, None)
        if robot.reserved == arc:  # taken with the node before it; the plan already moved on
            robot.reserved = None
            return
        self._bookkeep(robot, arc)


CONTROLS: dict[str, type[TrafficControl]] = {c.name: c for c in (HoldAndWait, AvoidDeadlocks)}


def make_control(name: str, sim: FleetSimulation) -> TrafficControl:
    return CONTROLS[name](sim)


def guarantee_problems(scenario) -> list[str]:
    """Why a scenario's layout and fleet fall outside the avoid-deadlocks guarantee (empty: inside).

    The guarantee (docs/simulation.md) needs every robot to be able to leave any place it
    stops at without a plan: in fleet mode robots dwell and wait for tasks at docks and start
    at their ``start`` places, so those must have no capacity limit. (Open mode: robots
    appear only when admitted and leave at their destination, so capacity-limited docks are
    fine.)
    """
    sim = scenario.simulation
    if sim.mode != "fleet":
        return []
    nodes = {n.id: n for n in scenario.network.nodes}
    used: dict[str, str] = {}
    origins = set()
    for a, b, _ in scenario.od_pairs():
        used.setdefault(a, "a task origin")
        used.setdefault(b, "a task destination")
        origins.add(a)
    if sim.fleet.start == "spread":
        starts = [n.id for n in scenario.network.nodes if n.kind == "dock"][: sim.fleet.robots]
    else:
        starts = list(sim.fleet.start)[: sim.fleet.robots]
    for x in starts:
        used.setdefault(x, "a start place")
    groups: dict[tuple, list[str]] = {}  # places of one kind of problem: one sentence each (a stranger's seven
    for nid, why in used.items():         # capacity-1 destinations read the same sentence seven times)
        cap = nodes[nid].effective_capacity
        if cap is None:
            continue
        if why == "a start place" and nodes[nid].kind != "dock":
            groups.setdefault(("idle-start", why, nodes[nid].kind, cap), []).append(nid)
        elif nid in starts and nid not in origins:
            groups.setdefault(("parked", why, None, cap), []).append(nid)
        else:
            groups.setdefault(("dwell", why, None, cap), []).append(nid)
    out = []
    for (what, why, kind, cap), nids in groups.items():
        one = len(nids) == 1
        places = _listed(nids)
        whys = why if one else why.replace("a ", "", 1).replace("place", "places").replace("origin", "origins") \
            .replace("destination", "destinations")
        if what == "idle-start":
            # e.g. an openTCS PARK_POSITION point: a robot holds it until its first task
            out.append(f"{whys} {places} {'is a' if one else 'are'} {kind}{'' if one else 's'} with capacity {cap:g} "
                       f"(a robot starts {'there' if one else 'at each'} without an exit and stays until its first "
                       "task; robots that must pass wait for it)")
        elif what == "parked":
            # a robot started there is sent away only by a task, and tasks go to the idle robot nearest their origin
            out.append(f"{whys} {places} {'has' if one else 'have'} capacity {cap:g} and a robot starts "
                       f"{'there' if one else 'at each'}, but no task starts from {'it' if one else 'them'}: "
                       f"{'that robot' if one else 'those robots'} may stay idle there while robots bound for "
                       f"{'it' if one else 'them'} queue; start the fleet elsewhere "
                       "(`simulation.fleet.start`)")  # a stranger's 40 robots froze at t = 194 s so
        else:
            out.append(f"{whys} {places} {'has' if one else 'have'} capacity {cap:g} (a robot dwelling or idle "
                       "there can block)")
    return sorted(out)


def _listed(nids: list[str], most: int = 8) -> str:
    """``'N1'``, ``'N1' and 'N2'``, ``'N1', 'N2' and 'N3'``; past ``most`` + 2: ``... and 4 more``."""
    shown = [repr(n) for n in nids[:most]] if len(nids) > most + 2 else [repr(n) for n in nids]
    if len(nids) > most + 2:
        return ", ".join(shown) + f" and {len(nids) - most} more"
    return shown[0] if len(shown) == 1 else ", ".join(shown[:-1]) + " and " + shown[-1]


GUARANTEE_REMEDY = ("the remedy: give those places no capacity (a dock without `capacity` holds any number, so "
                    "robots dwell and wait there without blocking), or keep it and expect freezes — a robot at a "
                    "full dock at the end of a single-lane spur and one leaving it can wait for each other; "
                    "`simulation.on_gridlock: clear` then moves one on, as an operator would")
"""What to do about :func:`guarantee_problems`, in words (check's line and the run summary)."""


def guarantee_remedy(on_gridlock: str) -> str:
    """:data:`GUARANTEE_REMEDY` for a scenario's ``simulation.on_gridlock``: with ``clear`` already set it does not
    recommend setting it."""
    if on_gridlock == "clear":
        return GUARANTEE_REMEDY.replace("; `simulation.on_gridlock: clear` then moves one on, as an operator would",
                                        " (this scenario's `on_gridlock: clear` moves one on, as an operator would)")
    return GUARANTEE_REMEDY


def escape_cycle(control: AvoidDeadlocks) -> list | None:
    """A cycle of the escape graph now (robots, first repeated at the end), or None: the state is safe.

    Recomputed from scratch, without the ranks: an edge h → v when h holds a section slot of
    v's remaining plan. For tests and debugging (O(robots × plan)).
    """
    succ: dict = {}
    for h, v, _ in _escape_edges(control):
        succ.setdefault(h, set()).add(v)
    state: dict = {}
    for root in sorted(succ, key=lambda r: r.id):
        if root in state:
            continue
        path = [root]
        state[root] = 1
        iters = [iter(sorted(succ.get(root, ()), key=lambda r: r.id))]
        while iters:
            w = next(iters[-1], None)
            if w is None:
                state[path.pop()] = 2
                iters.pop()
                continue
            if state.get(w) == 1:
                return path[path.index(w):] + [w]
            if w not in state:
                state[w] = 1
                path.append(w)
                iters.append(iter(sorted(succ.get(w, ()), key=lambda r: r.id)))
    return None


def rank_violations(control: AvoidDeadlocks) -> list[tuple]:
    """Edges h → v of the escape graph into a robot v that holds a section, with rank(h) ≥ rank(v).

    The invariant the admission keeps (stronger than acyclicity, and what makes each check
    local): the ranks order every edge into a robot that holds something. Empty when it holds.
    For tests and debugging.
    """
    return [(h, v, s) for h, v, s in _escape_edges(control) if control._holds(v) and not h.rank < v.rank]


def _escape_edges(control: AvoidDeadlocks):
    """The escape graph's edges now, recomputed from scratch: (h, v, slot) when h holds a section
    slot of v's remaining plan."""
    for v in control.sim.robots():
        need, i = control._remaining(v)
        for k in range(i, len(need)):
            s = need[k][0]
            if s is None:
                continue
            for h in s.holders:
                if h is not v:
                    yield h, v, s
