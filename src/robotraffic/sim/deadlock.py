"""Deadlocks and gridlocks: the wait-for search, resolution, the stall watchdog, operator moves.

Wait-for graph: a waiting robot points to the holders of every slot it queues on or
watches. A robot waiting on several slots needs only one, and a full slot frees when any
holder moves, so a waiting robot will move only if it reaches, in this graph, a robot that
is not waiting (:func:`blocked_set` returns the robots that cannot, or None).

A *deadlock* is such a set found when a robot starts waiting; a *gridlock* is a set of
waiting robots none of which has moved for ``stall_timeout`` seconds while each waits only
on robots of the set (:func:`stalled_set`) — the watchdog's net under everything else
(waits that no search saw close, resolutions that lead nowhere, partial stalls in which
some robots of a hall still drive).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable
from typing import TYPE_CHECKING

from .records import CLEARED
from .routing import candidates

if TYPE_CHECKING:  # pragma: no cover
    from .engine import FleetSimulation
    from .records import Robot

__all__ = ["blocked_set", "is_live", "stalled_set", "resolve", "operator_move", "MAX_FUTILE"]

MAX_FUTILE = 3  # re-routes of one robot without a completed hop before resolution gives up on it


def _waits(robot: Robot):
    if robot.waiting_on:
        yield from robot.waiting_on
    if robot.watching:
        yield from robot.watching


def blocked_set(start: Robot) -> set | None:
    """The robots reachable from ``start`` in the wait-for graph if none of them is free to move.

    Returns None as soon as a robot that is not waiting is reachable (the wait will end).
    """
    seen = {start}
    stack = [start]
    while stack:
        q = stack.pop()
        if q.waiting_on is None:
            return None
        for slot in _waits(q):
            if slot.reserved is not None:  # held free for a robot (turn-taking): it frees when that one enters or it lapses
                return None
            for h in slot.holders:
                if h not in seen:
                    seen.add(h)
                    stack.append(h)
    return seen


def is_live(robot: Robot) -> bool:
    """Whether the robot is moving, or waits on a chain that ends in a robot that is."""
    return robot.waiting_on is None or blocked_set(robot) is None


def stalled_set(robots: Iterable[Robot], now: float, timeout: float, parked: Iterable[Robot] = ()) -> set:
    """Waiting robots that have not moved for ``timeout`` s and wait only on each other.

    The largest such set: start from every robot waiting that long, drop any that waits on
    a slot with a holder outside the set, repeat until nothing changes. ``parked``: robots
    without a trip that hold a capacity-limited place (idle on a dock with a capacity): they
    count as stalled when they have not moved for ``timeout`` and somebody of the set waits
    on them (a robot that will not leave unless given a task blocks like a waiting one).
    """
    s = {r for r in robots if r.waiting_on is not None and now - r.last_move >= timeout}
    idle = {r for r in parked if r.waiting_on is None and now - r.last_move >= timeout}
    s |= idle
    changed = True
    while changed and s:
        changed = False
        for r in list(s):
            if r in idle:
                continue
            if any(slot.reserved is not None or any(h not in s for h in slot.holders) for slot in _waits(r)):
                s.discard(r)
                changed = True
    waited_on = {h for r in s if r not in idle for slot in _waits(r) for h in slot.holders}
    s = {r for r in s if r not in idle or r in waited_on}
    return s if any(r not in idle for r in s) else set()


def resolve(sim: FleetSimulation, members: list[Robot], dead: set) -> tuple[str, Robot | None]:
    """Re-route one robot of a deadlock; returns (what was done, the robot re-queued or None).

    First choice: a robot waiting at a node takes another *admissible* section (the trip's
    edge-simple restriction kept) whose slot is free now, or held by a robot outside the
    deadlock that is itself able to move. Otherwise a robot backs out through any section of
    its node with such a slot (the trip then restarts its used set). A robot re-routed
    ``MAX_FUTILE`` times without completing a hop is not chosen again (re-routing it back
    and forth leads nowhere). Robots waiting at the end of a section for the node ahead
    cannot turn. The text starts with ``unresolved`` when nothing could be done.
    """
    live_cache: dict[Robot, bool] = {}

    def usable(a: int) -> bool:
        slot = sim.arc_slot[a]
        if slot.is_free(sim.arc_dir[a]):
            return True
        for h in slot.holders:
            if h in dead:
                continue
            if h not in live_cache:
                live_cache[h] = is_live(h)
            if live_cache[h]:
                return True
        return False

    for restricted in (True, False):
        for q in members:
            if q.wait_ctx is None or q.wait_ctx[0] == "node" or q.resolutions >= MAX_FUTILE:
                continue  # waits at the end of a section for the node ahead: cannot turn
            u, t, used, cands = q.wait_ctx
            if not isinstance(cands, list):
                cands = candidates(sim.cache, u, t, used)
            if restricted:
                options = [(d, a) for a, d in cands if usable(a)]
            else:
                options = []
                for a, x, bit, w in sim.cache.out[u]:
                    if usable(a):
                        d = w + sim.cache.ssw(x, t, bit)
                        if d < math.inf:
                            options.append((d, a))
            if not options:
                continue
            _, a = min(options)
            slot = sim.arc_slot[a]
            q.token += 1  # withdraws every queued request of q (they are now stale)
            q.watching = []
            q.reroutes += 1
            q.resolutions += 1
            q.reset_used = not restricted
            how = "rerouted" if restricted else "backed out"
            sec = sim.net.sections[int(sim.net.arc_section[a])].id
            text = f"{how} robot {q.id} at {sim.net.node_ids[u]} to {sec}"
            if slot.try_take(q, sim.arc_dir[a]):
                q.granted(slot, a)
                return text, None
            q.waiting_on = [slot]
            slot.enqueue(q, sim.arc_dir[a], 0, q.token, a)
            return text, q
    if any(q.resolutions >= MAX_FUTILE for q in members):
        return "unresolved: re-routing these robots back and forth leads nowhere", None
    return "unresolved: no robot of the deadlock can move to a free section", None


def operator_move(sim: FleetSimulation, members: Iterable[Robot]) -> tuple[str, Robot | None]:
    """Clear a stalled set the way an operator would: drive one robot to the nearest free place.

    The robot of the set with the lowest id that has somewhere to go is taken off the slots
    it holds and put at the nearest node (fewest sections away, ignoring who is in the way:
    it is carried or driven by hand, as SUMO teleports) without a capacity limit — a dock,
    say, where it blocks nobody — from which its trip's destination can be reached, or failing
    that the nearest capacity-limited node with room; its trip continues from there with a
    fresh used set. Returns (what was done, the robot) or (a text starting with
    ``unresolved``, None).
    """
    for sinks_only in (True, False):
        for r in sorted(members, key=lambda q: q.id):
            goal = _nearest_room(sim, r, sinks_only)
            if goal is None:
                continue
            where = sim.place_name(r)
            sim.take_off(r)
            sim.put_at(r, goal)
            r.resolutions = 0
            sim.result.operator_moves += 1
            r._end_wait(CLEARED)
            return f"cleared: robot {r.id} moved by the operator from {where} to {sim.net.node_ids[goal]}", r
    return "unresolved: no robot of the set has a free place to be moved to", None


def _nearest_room(sim: FleetSimulation, r: Robot, sinks_only: bool) -> int | None:
    """The nearest node (fewest sections away) with room, from which r's destination can be reached."""
    net = sim.net
    t = r.trip.destination if r.trip is not None else None
    start = r.node if r.arc < 0 else sim.arc_head[r.arc]
    seen = {start}
    todo = deque([start])
    while todo:
        v = todo.popleft()
        if v != r.node:
            ns = sim.node_slot[v]
            if ns is None:
                room = True
            else:
                room = not sinks_only and r not in ns.holders and len(ns.holders) < ns.capacity and not ns.queue
            if room and (t is None or sim.cache.target(t).h0[v] < math.inf):
                return v
        for a in net.out_arcs[v]:
            y = int(net.head[a])
            if y not in seen:
                seen.add(y)
                todo.append(y)
    return None

