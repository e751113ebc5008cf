"""The fleet simulation: robots on capacity-limited road sections and crossings (SimPy).

One hop of a robot (DESIGN §3): standing at node u (holding u's slot if u is
capacity-limited), it asks the traffic control (:mod:`robotraffic.sim.control`) for a road
section — the routing policy proposes, the control admits — and obtains a slot of that
section direction (it keeps u until then), releases u, drives the section in
length / min(speed, speed_limit) seconds, obtains the slot of the node at the far end once
the control admits it (keeping the section until then), releases the section and, at a
crossing, spends ``crossing_time`` seconds passing it.

Every wait is checked for a circular wait and every run has a watchdog for stalled robots
(:mod:`robotraffic.sim.deadlock`); what they find is recorded and resolved, cleared by an
operator move, or ends the replication cleanly. A run never hangs and never freezes
silently. This module holds the SimPy processes; records live in
:mod:`robotraffic.sim.records`.
"""

from __future__ import annotations

import bisect
import math
from collections import deque
from collections.abc import Callable

import numpy as np
import simpy

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..scenario import Scenario
from .control import make_control
from .deadlock import _waits, blocked_set, operator_move, resolve, stalled_set
from .records import CLEARED, RETRY, TRIP_COLUMNS, DeadlockRecord, HopRecord, Robot, SimResult, TripState, halted_by
from .resources import Slot
from .routing import SswCache, candidates, make_policy

__all__ = ["FleetSimulation", "SimResult", "Robot", "simulation_seeds", "TRIP_COLUMNS"]

# positions of the streams spawned from the scenario seed (0 is the loads' Monte Carlo)
STREAM_REPLICATIONS = 1

FAIR_WAIT = 0.25
"""A robot that has watched a single-lane section for this share of ``simulation.stall_timeout`` (150 s of the default
600 s) gets it held free when it next empties (``resources.Slot`` turn-taking; avoid-deadlocks only)."""
FAIR_HOLD = 5.0
"""... for this many crossing times (at least 5 s): long enough to win the crossing before the section."""


def simulation_seeds(seed: int, replication: int) -> tuple[np.random.SeedSequence, ...]:
    """(arrivals, routing, sensor) streams of one replication, spawned from the scenario seed."""
    root = np.random.SeedSequence(seed).spawn(STREAM_REPLICATIONS + 1)[STREAM_REPLICATIONS]
    rep = root.spawn(replication + 1)[replication]
    return tuple(rep.spawn(3))


class _Halt(Exception):
    """A deadlock or gridlock that is not to be cleared ends the replication."""


class FleetSimulation:
    """One replication of a scenario's simulation.

    Parameters
    ----------
    scenario : Scenario
    net : RoadNetwork
    replication : int
        Index of the replication; selects the random streams.
    on_traverse : callable, optional
        ``on_traverse(robot_id, arc, t_start, t_end)`` after every section traversal (the
        per-robot position-error state plugs in here).
    """

    def __init__(self, scenario: Scenario, net: RoadNetwork, replication: int = 0,
                 on_traverse: Callable | None = None, cache: SswCache | None = None):
        self.sc = scenario
        self.cfg = scenario.simulation
        self.net = net
        self.replication = replication
        self.env = simpy.Environment()
        s_arr, s_route, s_sensor = simulation_seeds(scenario.seed, replication)
        self.rng_arrivals = np.random.default_rng(s_arr)
        self.rng_routing = np.random.default_rng(s_route)
        self.rng_sensor = np.random.default_rng(s_sensor)
        self.cache = cache or SswCache(net)
        self.policy = make_policy(self.cfg.routing)
        self.on_traverse = on_traverse
        env = self.env
        self.node_slot: list[Slot | None] = [
            Slot(env, nid, "node", cap) if cap is not None else None
            for nid, cap in zip(net.node_ids, net.capacity)
        ]
        self.node_presence = [Slot(env, nid, "node", math.inf) for nid in net.node_ids]  # unlimited places: stats only
        self.arc_slot: list[Slot] = []
        self.arc_dir: list[int] = []
        shared: dict[int, Slot] = {}
        for a in range(net.n_arcs):
            sec = net.sections[int(net.arc_section[a])]
            fwd = bool(net.arc_forward[a])
            if sec.single_lane:
                if sec.index not in shared:
                    shared[sec.index] = Slot(env, sec.id, "section", sec.lanes)
                self.arc_slot.append(shared[sec.index])
                self.arc_dir.append(0 if fwd else 1)
            else:
                self.arc_slot.append(Slot(env, f"{sec.id}:{'forward' if fwd else 'backward'}", "section_direction", sec.lanes))
                self.arc_dir.append(-1)
        speed = self.cfg.speed
        self.travel = [
            float(net.length[a]) / min(speed, net.sections[int(net.arc_section[a])].speed_limit or math.inf)
            for a in range(net.n_arcs)
        ]
        self.arc_bit = [1 << int(s) for s in net.arc_section]
        self.arc_head = [int(h) for h in net.head]
        self.arc_sec = [int(s) for s in net.arc_section]
        self.arc_tail = [int(x) for x in net.tail]
        self.arc_len = [float(x) for x in net.length]
        self.arc_prio = [net.sections[int(s)].priority for s in net.arc_section]
        self.is_crossing = [k == "crossing" for k in net.kind]
        self.approach: dict[tuple[int, int], list[float]] = {}  # (section, node) -> [entries, wait]
        self.result = SimResult(replication=replication, warmup=self.cfg.warmup)
        self._trip_no = 0
        self._active: dict[int, TripState] = {}
        self._warm = self.cfg.warmup
        self._pairs = scenario.od_pairs()
        self._pair_p = np.array([p for _, _, p in self._pairs])
        self._pair_cdf = self._choice_cdf(self._pair_p)
        self._robots: list[Robot] = []
        self._open_robots: dict[int, Robot] = {}
        self._arrivals_done = False
        self._tasks: deque[tuple[int, int]] = deque()  # waiting tasks, first come first served
        self._task_count = 0
        self._max_hops = scenario.limits.max_hops
        self._max_waiting = scenario.limits.max_waiting
        self._t_last = 0.0  # when the last trip arrived (the end of a run of N trips)
        self._last_cands = None
        self._moves_at = [-1.0, 0]  # (time, operator moves at that instant)
        self.control = make_control(self.cfg.traffic_control, self)
        if self.cfg.traffic_control == "avoid-deadlocks":  # turn-taking on single-lane sections (resources.Slot)
            fair = (self.cfg.stall_timeout * FAIR_WAIT, FAIR_HOLD * max(self.cfg.crossing_time, 1.0))
            for slot in shared.values():
                slot.fair = fair
        self._hop_log: list[HopRecord] | None = [] if "hops" in self.cfg.record else None  # docs/replay.md
        self.result.hop_records = self._hop_log
        self._lifted_from = -1

    # ------------------------------------------------------------------ slots
    def _arc_free(self, a: int) -> bool:
        return self.arc_slot[a].is_free(self.arc_dir[a])

    def robot_places(self) -> dict[int, list[str]]:
        """Where every robot is right now: the node presences and section slots that list it."""
        places: dict[int, list[str]] = {}
        seen: set[int] = set()
        for slot in [*self.node_presence, *self.arc_slot]:
            if id(slot) in seen:
                continue
            seen.add(id(slot))
            for robot in slot.holders:
                places.setdefault(robot.id, []).append(slot.name)
        return places

    def check_invariants(self) -> list[str]:
        """Violated invariants right now (capacity, direction locks); empty when all hold."""
        bad = []
        for slot in {id(s): s for s in [*self.arc_slot, *(s for s in self.node_slot if s)]}.values():
            if len(slot.holders) > slot.capacity:
                bad.append(f"{slot.name}: {len(slot.holders)} robots > capacity {slot.capacity}")
            dirs = {d for d in slot.holders.values() if d >= 0}
            if len(dirs) > 1:
                bad.append(f"{slot.name}: robots in both directions of a single-lane section")
        return bad

    def place_name(self, robot: Robot) -> str:
        """Where a robot is, in words: a node id, or the section direction it is on."""
        if robot.arc >= 0:
            return self.arc_slot[robot.arc].name
        return self.net.node_ids[robot.node]

    def take_off(self, robot: Robot) -> None:
        """Remove a robot from every slot it holds (an operator lifts it out)."""
        self._lifted_from = robot.node
        if robot.arc >= 0:
            if self._hop_log is not None:  # it waited at the end of the section: that hop ends here
                self._lifted_from = self.arc_head[robot.arc]
                self._log_hop(robot, robot.node, self._lifted_from, robot.last_move, self.env.now)
            slot = self.arc_slot[robot.arc]
            if robot in slot.holders:
                slot.release(robot)
            robot.arc = -1
        if robot.reserved is not None:
            slot = self.arc_slot[robot.reserved]
            if robot in slot.holders:
                slot.release(robot)
            robot.reserved = None
        ns = self.node_slot[robot.node]
        if ns is not None and robot in ns.holders:
            ns.release(robot)
        pres = self.node_presence[robot.node]
        if robot in pres.holders:
            pres.release(robot)

    def put_at(self, robot: Robot, node: int) -> None:
        """Place a robot at a node (after :meth:`take_off`)."""
        now = self.env.now
        ns = self.node_slot[node]
        if ns is not None:
            ns._take(robot, -1, now)
        self.node_presence[node]._take(robot, -1, now)
        if self._hop_log is not None:  # an operator move: a jump, t_start == t_end
            self._log_hop(robot, self._lifted_from, node, now, now)
        robot.node = node
        robot.last_move = now

    def _log_hop(self, robot: Robot, u: int, x: int, t_start: float, t_end: float | None) -> None:
        self._hop_log.append(HopRecord(self.replication, robot.id, None if robot.trip is None else robot.trip.trip,
                                       u, x, t_start, t_end))

    def _parked(self) -> list[Robot]:
        """Fleet robots without a trip that hold a capacity-limited node."""
        out = []
        for r in self._robots:
            if r.trip is None:
                ns = self.node_slot[r.node]
                if ns is not None and r in ns.holders:
                    out.append(r)
        return out

    def robots(self) -> list[Robot]:
        """The robots in the system now (fleet: all; open mode: those on a trip)."""
        return self._robots if self._robots else list(self._open_robots.values())

    # ------------------------------------------------------------------ waiting and deadlocks
    def _wait(self, robot: Robot, queue: list, watch: list, ctx, since: float | None = None):
        """Make the robot wait: queued on ``queue`` slots, woken by releases of ``watch`` slots."""
        ev = self.env.event()
        robot.event = ev
        robot.wait_since = self.env.now if since is None else since
        robot.waiting_on = [s for s, _, _, _ in queue]
        robot.watching = list(watch)
        robot.wait_ctx = ctx
        for slot, direction, prio, payload in queue:
            slot.enqueue(robot, direction, prio, robot.token, payload)
        for slot in watch:
            slot.watch(robot)
        self._check_deadlock(robot)
        return ev

    def _check_deadlock(self, start: Robot) -> None:
        """Search the wait-for graph from a robot that starts waiting; resolve what it finds."""
        if self.result.halted:  # events of the halting instant still run before SimPy stops
            return
        dead = blocked_set(start)
        if dead is None:
            return
        members = sorted(dead, key=lambda r: r.id)
        resources = " ".join(sorted({s.name for r in members for s in _waits(r)}))
        robots = " ".join(str(r.id) for r in members)
        text, requeued = resolve(self, members, dead)
        if text.startswith("unresolved"):
            self._stalled(members, "deadlock", resources, text)
            return
        self.result.deadlocks.append(
            DeadlockRecord(self.env.now, self.replication, "deadlock", robots, resources, text))
        if requeued is not None:
            self._check_deadlock(requeued)  # the wait a resolution creates is checked like any other

    def _stalled(self, members: list[Robot], kind: str, resources: str, text: str, since: float | None = None) -> None:
        """A set nothing resolves: clear it by an operator move or end the replication."""
        now = self.env.now
        res = self.result
        robots = " ".join(str(r.id) for r in members)
        if math.isnan(res.gridlock_time):  # the first freeze nothing resolved
            res.gridlock_time = since if since is not None else now
        if self.cfg.on_gridlock == "clear":
            if self._moves_at[0] != now:
                self._moves_at = [now, 0]
            self._moves_at[1] += 1
            if self._moves_at[1] > max(20, 2 * len(self.robots())):  # they re-form at once: moving robots is futile
                res.deadlocks.append(DeadlockRecord(
                    now, self.replication, kind, robots, resources,
                    f"{text}; unresolved: {self._moves_at[1] - 1} operator moves at this instant did not clear it;"
                    " run ended"))
                res.halted = True
                res.halt_reason = kind
                raise _Halt(f"{kind} of robots {robots}: operator moves do not clear it")
            how, moved = operator_move(self, members)
            res.deadlocks.append(DeadlockRecord(now, self.replication, kind, robots, resources, f"{text}; {how}"))
            if moved is not None:
                return
            text = f"{text}; {how}"
        else:
            res.deadlocks.append(DeadlockRecord(now, self.replication, kind, robots, resources, f"{text}; run ended"))
        res.halted = True
        res.halt_reason = kind
        raise _Halt(f"{kind} of robots {robots}: {text}")

    def _watchdog(self):
        """Every stall_timeout / 4 s: robots waiting that long on each other are a gridlock."""
        env = self.env
        timeout = self.cfg.stall_timeout
        while True:
            yield env.timeout(timeout / 4)
            robots = self.robots()
            if not self._active and self._arrivals_done:
                return
            if self.result.halted:
                return
            stalled = stalled_set(robots, env.now, timeout, self._parked())
            if stalled:
                members = sorted(stalled, key=lambda r: r.id)
                since = max(r.last_move for r in members)
                places = " ".join(sorted({self.place_name(r) for r in members}))
                idle = [r for r in members if r.waiting_on is None]  # parked at a place with a capacity, no task
                if idle:  # not a circular wait: robots queued behind a robot that has nothing to do
                    waiting = [r for r in members if r.waiting_on is not None]
                    what = (f"{len(waiting)} robot(s) ({' '.join(str(r.id) for r in waiting)}) queued behind "
                            + ", ".join(f"idle robot {r.id} at {self.place_name(r)}" for r in idle)
                            + " (no task to leave a place with a capacity: nothing dispatches it), none moved since "
                            f"t={since:.1f} s")
                else:
                    what = f"{len(members)} robots waiting on each other, none moved since t={since:.1f} s"
                self._stalled(members, "gridlock", places, what, since)

    # ------------------------------------------------------------------ driving
    def _drive(self, robot: Robot, s: int, t: int, kind: str):
        """Generator: one trip from s to t. Records it when done (or leaves it active).

        Returns False if the robot cannot go on (no admissible section towards t), else True.
        """
        env = self.env
        ctl = self.control
        self._trip_no += 1
        trip = TripState(self._trip_no, robot.id, kind, s, t, env.now)
        self._active[trip.trip] = trip
        robot.trip = trip
        robot.reroutes = 0
        ctl.new_segment(robot)
        u = s
        used = 0
        path = trip.path
        node_slot = self.node_slot
        presence = self.node_presence
        count_reroutes = self.policy.name == "shortest-unless-occupied"
        ns = node_slot[s]
        if ns is not None and robot not in ns.holders:
            t0 = env.now
            while True:
                ok, queue, watch = ctl.may_enter_origin(robot, s, t)
                if ok:
                    ns._take(robot, -1, t0)
                    ctl.entered_node(robot, s)
                    break
                res = yield self._wait(robot, queue, watch, ("node", s, t, 0), since=t0)
                if res is RETRY:
                    continue
                if res is CLEARED:
                    u, ns, used = self._moved_by_operator(robot, path)
                break
            trip.wait += env.now - t0
            robot.last_move = env.now
        if robot not in presence[u].holders:
            presence[u]._take(robot, -1, env.now)
        while u != t:
            arc = robot.reserved  # taken together with this node (avoid-deadlocks)
            if arc is None:
                arc = yield from self._take_section(robot, u, t, used, trip)
                if arc is None:  # an operator moved it: the trip goes on from there
                    u, ns, used = self._moved_by_operator(robot, path)
                    continue
                if arc < 0:
                    trip.reroutes = robot.reroutes
                    return False
                if robot.reset_used:  # backed out of a deadlock: the trip's used set restarts
                    robot.reset_used = False
                    used = 0
            if count_reroutes and ctl.is_reroute(robot, arc, self._last_cands):
                robot.reroutes += 1
            trip.reroutes = robot.reroutes
            ctl.entered_arc(robot, arc)
            robot.arc = arc
            if ns is not None:
                ns.release(robot)
            presence[u].release(robot)
            robot.last_move = t_start = env.now
            yield env.timeout(self.travel[arc])
            if self.on_traverse is not None:
                self.on_traverse(robot.id, arc, t_start, env.now)
            x = self.arc_head[arc]
            ns = node_slot[x]
            if ns is not None:
                t0 = env.now
                cleared = False
                while True:
                    ok, queue, watch = ctl.may_enter_node(robot, x, arc, t, used | self.arc_bit[arc])
                    if ok:
                        ns._take(robot, -1, t0)
                        break
                    res = yield self._wait(robot, queue, watch, ("node", x, t, used | self.arc_bit[arc]), since=t0)
                    if res is RETRY:
                        continue
                    cleared = res is CLEARED
                    break
                w = env.now - t0
                trip.wait += w
                if cleared:
                    u, ns, used = self._moved_by_operator(robot, path)
                    continue
                ctl.entered_node(robot, x)
                if env.now >= self._warm:  # an entry after the warm-up, with its whole wait (as Slot's statistics)
                    key = (self.arc_sec[arc], x)
                    ap = self.approach.get(key)
                    if ap is None:
                        ap = self.approach[key] = [0, 0.0]
                    ap[0] += 1
                    ap[1] += w
            self.arc_slot[arc].release(robot)
            robot.arc = -1
            presence[x]._take(robot, -1, env.now)
            robot.last_move = env.now
            robot.resolutions = 0
            self.result.hops += 1
            if self._hop_log is not None:
                self._log_hop(robot, u, x, t_start, env.now)
            if self.result.hops > self._max_hops:
                raise BudgetExceeded(
                    f"the simulation exceeded limits.max_hops={self._max_hops} section traversals in replication "
                    f"{self.replication}; shorten simulation.duration or raise the limit"
                )
            used |= self.arc_bit[arc]
            trip.length += self.arc_len[arc]
            path.append(x)
            u = x
            robot.node = x
            if self.is_crossing[x] and self.cfg.crossing_time > 0:
                yield env.timeout(self.cfg.crossing_time)
        del self._active[trip.trip]
        robot.trip = None
        self._finish(trip.record(self.replication, env.now))
        return True

    def _moved_by_operator(self, robot: Robot, path: list[int]) -> tuple[int, Slot | None, int]:
        """An operator put the robot at ``robot.node``: its trip goes on from there with a fresh
        used set and a new plan. Returns (node, its slot, used set)."""
        u = robot.node
        path.append(u)
        self.control.new_segment(robot)
        return u, self.node_slot[u], 0

    def _take_section(self, robot: Robot, u: int, t: int, used: int, trip: TripState):
        """Generator: obtain a section out of u (the control decides). Returns the arc, None
        when an operator moved the robot meanwhile, or -1 when no section leads on to t."""
        env = self.env
        ctl = self.control
        cands = candidates(self.cache, u, t, used) if ctl.wants_candidates else ctl.plan_at(robot, u, t, used)
        self._last_cands = cands
        if not cands:
            self.result.warnings.append(
                f"replication {self.replication}: robot {robot.id} at {self.net.node_ids[u]} has no section that "
                f"leads to {self.net.node_ids[t]}; it stopped there"
            )
            return -1
        t0 = env.now
        arc = None
        while True:
            arc, queue, watch = ctl.choose_arc(robot, u, t, used, cands)
            if arc is not None:
                self.arc_slot[arc]._take(robot, self.arc_dir[arc], t0)
                break
            res = yield self._wait(robot, queue, watch, (u, t, used, cands if ctl.wants_candidates else None),
                                   since=t0)
            if res is RETRY:
                continue
            arc = None if res is CLEARED else res  # granted: the slot was taken for it
            break
        trip.wait += env.now - t0
        return arc

    def _finish(self, rec) -> None:
        self.result.trips.append(rec)
        self._t_last = rec.arrive
        if rec.depart < self._warm:
            return
        net = self.net
        key = (net.node_ids[rec.origin], net.node_ids[rec.destination])
        emp = self.result.empirical.get(key)
        if emp is None:
            # counts as Python lists during the run (cheaper per trip), numpy arrays from _close on
            emp = self.result.empirical[key] = {"trips": 0, "nodes": [0] * net.n_nodes, "sections": [0] * net.n_sections}
        emp["trips"] += 1
        nodes = emp["nodes"]
        for v in set(rec.path):
            nodes[v] += 1
        arc_sec = self.arc_sec
        # sections from the path driven (an operator move is no section)
        secs = {arc_sec[a] for a in map(net.arc_of.get, zip(rec.path, rec.path[1:])) if a is not None}
        sections = emp["sections"]
        for k in secs:
            sections[k] += 1

    def _leave(self, robot: Robot, node: int) -> None:
        ns = self.node_slot[node]
        if ns is not None and robot in ns.holders:
            ns.release(robot)
        if robot in self.node_presence[node].holders:
            self.node_presence[node].release(robot)

    # ------------------------------------------------------------------ open mode
    def _open_trip(self, robot: Robot, s: int, t: int):
        self._open_robots[robot.id] = robot
        arrived = yield from self._drive(robot, s, t, "trip")
        if arrived:
            self._leave(robot, t)
            del self._open_robots[robot.id]
            self.control.left(robot)

    @staticmethod
    def _choice_cdf(p: np.ndarray) -> list[float] | None:
        """The normalised cumulative sums ``Generator.choice(n, p=p)`` searches, or None where it
        would refuse ``p`` (then it is called, and says why)."""
        if len(p) == 0 or not np.all(p >= 0) or abs(float(p.sum()) - 1.0) > np.sqrt(np.finfo(np.float64).eps):
            return None
        cdf = p.cumsum()
        cdf /= cdf[-1]
        return cdf.tolist()

    def _draw_pair(self) -> tuple[int, int]:
        # what rng.choice(n, p=p) does for one draw (numpy's Generator: cdf = p.cumsum(), cdf /= cdf[-1],
        # one random(), searchsorted side="right"), without its per-call validation of p (tested equal)
        cdf = self._pair_cdf
        if cdf is None:
            k = int(self.rng_arrivals.choice(len(self._pairs), p=self._pair_p))
        else:
            k = bisect.bisect_right(cdf, self.rng_arrivals.random())
        a, b, _ = self._pairs[k]
        return self.net.index[a], self.net.index[b]

    def _open_arrivals(self, n_max: int | None):
        env = self.env
        rate = self.cfg.arrival_rate
        n = 0
        while n_max is None or n < n_max:
            yield env.timeout(self.rng_arrivals.exponential(1.0 / rate))
            s, t = self._draw_pair()
            self.result.arrivals.append((env.now, s, t))
            n += 1
            robot = Robot(n, s, env.now)
            env.process(self._open_trip(robot, s, t))
            if len(self._open_robots) >= self._max_waiting:  # (the new trip registers when its process starts)
                res = self.result
                res.halted = True
                res.halt_reason = "saturation"
                raise _Halt(f"{len(self._open_robots) + 1} trips in the system, the one just arrived included "
                            f"(past limits.max_waiting={self._max_waiting}): the arrivals outrun what the network serves at "
                            f"{rate:g} trips/s")
        self._arrivals_done = True

    # ------------------------------------------------------------------ fleet mode
    def _fleet_setup(self, n_tasks: int | None) -> None:
        net = self.net
        fleet = self.cfg.fleet
        if fleet.start == "spread":  # round the docks, skipping any that is full
            docks = [net.index[d] for d in net.docks()]
            room = {d: (math.inf if self.node_slot[d] is None else self.node_slot[d].capacity) for d in docks}
            starts = []
            k = 0
            while len(starts) < fleet.robots and any(room.values()):
                d = docks[k % len(docks)]
                if room[d] > 0:
                    starts.append(d)
                    room[d] -= 1
                k += 1
        else:
            starts = [net.index[x] for x in fleet.start]
        for i in range(fleet.robots):
            r = Robot(i + 1, starts[i % len(starts)])
            ns = self.node_slot[r.node]
            if ns is not None:
                ns._take(r, -1, 0.0)  # may exceed a dock's capacity only if the scenario puts them there
            self.node_presence[r.node]._take(r, -1, 0.0)
            if self._hop_log is not None:
                self.result.robot_starts[r.id] = r.node
            self._robots.append(r)
            self.env.process(self._fleet_robot(r))
        self._n_tasks = n_tasks
        if not fleet.backlog:  # with a backlog, tasks are drawn whenever a robot becomes idle
            self.env.process(self._fleet_arrivals())

    def _new_task(self) -> tuple[int, int] | None:
        if self._n_tasks is not None and self._task_count >= self._n_tasks:
            self._arrivals_done = True
            return None
        self._task_count += 1
        task = self._draw_pair()
        self.result.arrivals.append((self.env.now, *task))
        return task

    def _fleet_arrivals(self):
        env = self.env
        rate = self.cfg.arrival_rate
        while True:
            yield env.timeout(self.rng_arrivals.exponential(1.0 / rate))
            task = self._new_task()
            if task is None:
                return
            idle = [r for r in self._robots if r.idle]
            if idle:
                h0 = self.cache.target(task[0]).h0
                robot = min(idle, key=lambda r: (h0[r.node], r.id))
                self._assign(robot, task)
            else:
                self._tasks.append(task)

    def _assign(self, robot: Robot, task) -> None:
        robot.idle = False
        robot.task = task
        ev, robot.event = robot.event, None
        if ev is not None:
            ev.succeed()

    def _fleet_robot(self, robot: Robot):
        env = self.env
        backlog = self.cfg.fleet.backlog
        while True:
            if robot.task is None:
                task = self._new_task() if backlog else (self._tasks.popleft() if self._tasks else None)
                if task is None:
                    robot.idle = True
                    robot.event = env.event()
                    yield robot.event
                    continue
                robot.task = task
                robot.idle = False
            s, t = robot.task
            if robot.node != s:
                if not (yield from self._drive(robot, robot.node, s, "empty")):
                    return
            if not (yield from self._drive(robot, s, t, "loaded")):
                return
            if self.cfg.dwell > 0:
                yield env.timeout(self.cfg.dwell)
            robot.task = None

    # ------------------------------------------------------------------ running
    def start(self) -> None:
        """Start the processes (arrivals or fleet) and the warm-up reset."""
        cfg = self.cfg
        if cfg.mode == "open":
            self.env.process(self._open_arrivals(cfg.trips))
        else:
            self._fleet_setup(cfg.trips)
        if cfg.warmup > 0:
            self.env.process(self._warmup())
        self.env.process(self._watchdog())

    def _warmup(self):
        yield self.env.timeout(self.cfg.warmup)
        for slot in self._all_slots():
            slot.reset_stats()

    def _all_slots(self) -> list[Slot]:
        seen: dict[int, Slot] = {}
        for s in [*self.arc_slot, *(s for s in self.node_slot if s), *self.node_presence]:
            seen[id(s)] = s
        return list(seen.values())

    def run(self, progress: Callable[[float], None] | None = None, chunks: int = 50) -> SimResult:
        """Run to the end (duration, or all trips done) and return the records."""
        self.start()
        end = self.cfg.effective_duration
        try:
            if end is None:
                self.env.run()
            else:
                step = end / chunks
                k = 0
                while self.env.now < end:
                    k += 1
                    self.env.run(until=min(end, k * step))
                    if progress is not None:
                        progress(self.env.now)
        except _Halt as exc:
            self.result.warnings.append(
                f"replication {self.replication}: {halted_by(self.result.halt_reason)} at t={self.env.now:.1f} s: "
                f"{exc}"
            )
        self._close()
        return self.result

    def _close(self) -> None:
        res = self.result
        for emp in res.empirical.values():  # the counts of _finish as float arrays (exact: integers)
            emp["nodes"] = np.array(emp["nodes"], dtype=float)
            emp["sections"] = np.array(emp["sections"], dtype=float)
        res.end_time = self.env.now
        if self.cfg.effective_duration is None and not self._active and not res.halted:
            res.end_time = self._t_last  # N trips done; the watchdog's last tick is not part of the run
        by_id = {r.id: r for r in self.robots()}
        for trip in sorted(self._active.values(), key=lambda r: r.trip):
            robot = by_id.get(trip.robot)
            if robot is not None and robot.waiting_on is not None and robot.trip is trip:
                trip.wait += self.env.now - robot.wait_since  # the wait it is in at the end counts too
            res.trips.append(trip.record(self.replication, None))  # with what it accrued
        self._active.clear()
        if self._hop_log is not None:  # hops under way at the end: t_end None
            for robot in sorted(self.robots(), key=lambda r: r.id):
                if robot.arc >= 0:
                    self._log_hop(robot, robot.node, self.arc_head[robot.arc], robot.last_move, None)
        stuck = stalled_set(self.robots(), self.env.now, 0.0, self._parked())
        res.stuck_robots = len(stuck)
        timeout = self.cfg.stall_timeout
        # under way (past the first section of the trip: a robot still at its origin is in the origin's
        # queue, which the saturation line counts), waiting, in no stalled set, not moved for stall_timeout
        starving = sorted(((self.env.now - r.last_move, r.id, r) for r in self.robots()
                           if r not in stuck and r.trip is not None and len(r.trip.path) > 1 and r.waiting_on is not None
                           and self.env.now - r.last_move >= timeout), key=lambda x: (-x[0], x[1]))
        res.starved = (len(starving), starving[0][0] if starving else 0.0)
        if res.operator_moves and not res.halted:
            res.warnings.append(
                f"replication {self.replication}: {res.operator_moves} operator move(s) cleared {res.gridlocks} "
                "freeze(s) (gridlocks, or deadlocks no re-routing resolved); the throughput includes robots moved "
                "by hand"
            )
        if res.stuck_robots and not res.halted:
            res.warnings.append(f"replication {self.replication}: {res.stuck_robots} robot(s) blocked at the end")
        if res.starved[0] and (not res.halted or res.halt_reason == "saturation"):  # a freeze says its own
            _, _, r0 = starving[0]
            at = (f"at the end of {self.arc_slot[r0.arc].name}" if r0.arc >= 0 else f"at {self.net.node_ids[r0.node]}")
            res.starved_warning = (
                f"replication {self.replication}: {res.starved[0]} robot(s) waiting at the end had not moved for "
                f"stall_timeout ({timeout:g} s) or longer (the longest {res.starved[1]:.0f} s: robot {r0.id} {at}, bound "
                f"for {self.net.node_ids[r0.trip.destination]}) while the traffic "
                "around them moved: avoid-deadlocks admits a move by safety, not by how long a robot has waited "
                "(progress, not bounded waiting: docs/simulation.md)")
            res.warnings.append(res.starved_warning)
        span = max(self.env.now - self._warm, 1e-12)
        hours = span / 3600.0
        net = self.net
        for slot in self._all_slots():
            slot._account()
        measured = self.env.now > self._warm
        if not measured:  # ended (halted) before the warm-up did: no place was measured
            span = hours = math.nan

        def mean_wait(total: float, entries: int) -> float:
            return (total / entries if entries else 0.0) if measured else math.nan

        rows = []
        for i, nid in enumerate(net.node_ids):
            slot = self.node_slot[i] or self.node_presence[i]
            cap = slot.capacity if math.isfinite(slot.capacity) else 1.0
            rows.append(("node", nid, slot.busy / span / cap, slot.entries / hours,
                         mean_wait(slot.wait_total, slot.entries)))
        arcs_of: list[list[int]] = [[] for _ in net.sections]
        for a, k in enumerate(self.arc_sec):
            arcs_of[k].append(a)
        for sec in net.sections:
            arcs = arcs_of[sec.index]
            slots = list({id(self.arc_slot[a]): self.arc_slot[a] for a in arcs}.values())
            cap = sum(s.capacity for s in slots)
            busy = sum(s.busy for s in slots)
            ent = sum(s.entries for s in slots)
            wt = sum(s.wait_total for s in slots)
            rows.append(("section", sec.id, busy / span / cap, ent / hours, mean_wait(wt, ent)))
            if not sec.single_lane:
                for s in slots:
                    rows.append(("section_direction", s.name, s.busy / span / s.capacity, s.entries / hours,
                                 mean_wait(s.wait_total, s.entries)))
        for (sec_i, x), (ent, wt) in sorted(self.approach.items()):
            rows.append(("approach", f"{net.sections[sec_i].id}>{net.node_ids[x]}", math.nan, ent / hours,
                         mean_wait(wt, ent)))
        res.occupancy = rows
