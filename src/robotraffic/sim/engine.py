"""The fleet simulation: robots on capacity-limited road sections and crossings (SimPy).

One hop of a robot (DESIGN §3): standing at node u (holding u's slot if u is
capacity-limited), it chooses a road section by its routing policy and obtains a slot of
that section direction (hold and wait: it keeps u until then), releases u, drives the
section in length / min(speed, speed_limit) seconds, obtains the slot of the node at the
far end (keeping the section until then), releases the section and, at a crossing, spends
``crossing_time`` seconds passing it.

Deadlocks: whenever a robot starts waiting, the wait-for graph (waiting robot → holders of
the slots it waits for) is searched from it. If no robot that is not itself waiting can be
reached, none of them will ever move: a deadlock. It is recorded and resolved by re-routing
a robot of the set that waits at a node and has another admissible section whose slot is
free or held by a robot outside the set; if there is none the run ends cleanly (the report
is still written). So a run never hangs.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import simpy

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..scenario import Scenario
from .resources import Slot
from .routing import SswCache, candidates, make_policy, shortest

__all__ = ["FleetSimulation", "SimResult", "simulation_seeds", "TRIP_COLUMNS"]

TRIP_COLUMNS = [
    "trip", "replication", "robot", "kind", "origin", "destination", "depart", "arrive", "length", "wait",
    "reroutes", "path",
]

# positions of the streams spawned from the scenario seed (0 is the loads' Monte Carlo)
STREAM_REPLICATIONS = 1


def simulation_seeds(seed: int, replication: int) -> tuple[np.random.SeedSequence, ...]:
    """(arrivals, routing, sensor) streams of one replication, spawned from the scenario seed."""
    root = np.random.SeedSequence(seed).spawn(STREAM_REPLICATIONS + 1)[STREAM_REPLICATIONS]
    rep = root.spawn(replication + 1)[replication]
    return tuple(rep.spawn(3))


class _Halt(Exception):
    """An unresolvable deadlock ends the run."""


class Robot:
    __slots__ = (
        "id", "token", "wait_since", "event", "waiting_on", "wait_ctx", "node", "reroutes", "idle", "task", "reset_used",
    )

    def __init__(self, rid: int, node: int):
        self.id = rid
        self.token = 0
        self.wait_since = 0.0
        self.event = None
        self.waiting_on: list[Slot] | None = None
        self.wait_ctx = None  # (u, t, used, cands) when waiting at a node for a section
        self.node = node
        self.reroutes = 0
        self.reset_used = False
        self.idle = True
        self.task = None

    def granted(self, slot: Slot, payload) -> None:
        self.token += 1  # every other queue entry of this wait is now stale
        self.waiting_on = None
        self.wait_ctx = None
        ev, self.event = self.event, None
        ev.succeed(payload)

    def __repr__(self) -> str:  # pragma: no cover
        return f"Robot({self.id})"


@dataclass
class SimResult:
    """Flat records of one replication."""

    replication: int
    trips: list[tuple] = field(default_factory=list)
    occupancy: list[tuple] = field(default_factory=list)
    deadlocks: list[tuple] = field(default_factory=list)
    arrivals: list[tuple[float, int, int]] = field(default_factory=list)  # (time, origin, destination) of trips / tasks
    empirical: dict[tuple[str, str], dict] = field(default_factory=dict)
    hops: int = 0
    halted: bool = False
    end_time: float = 0.0
    warnings: list[str] = field(default_factory=list)
    position_errors: object = None  # localization.fleet.ErrorStats when the scenario has a robot
    error_seconds: float = 0.0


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
        self.arc_len = [float(x) for x in net.length]
        self.arc_prio = [net.sections[int(s)].priority for s in net.arc_section]
        self.is_crossing = [k == "crossing" for k in net.kind]
        self.approach: dict[tuple[int, int], list[float]] = {}  # (section, node) -> [entries, wait]
        self.result = SimResult(replication=replication)
        self._trip_no = 0
        self._active: dict[int, list] = {}
        self._warm = self.cfg.warmup
        self._pairs = scenario.od_pairs()
        self._pair_p = np.array([p for _, _, p in self._pairs])
        self._robots: list[Robot] = []
        self._tasks: deque[tuple[int, int]] = deque()  # waiting tasks, first come first served
        self._task_count = 0
        self._max_hops = scenario.limits.max_hops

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

    # ------------------------------------------------------------------ waiting and deadlocks
    def _wait(self, robot: Robot, slots_payloads: list[tuple[Slot, int, int, object]], ctx):
        ev = self.env.event()
        robot.event = ev
        robot.wait_since = self.env.now
        robot.waiting_on = [s for s, _, _, _ in slots_payloads]
        robot.wait_ctx = ctx
        for slot, direction, prio, payload in slots_payloads:
            slot.enqueue(robot, direction, prio, robot.token, payload)
        self._check_deadlock(robot)
        return ev

    def _check_deadlock(self, start: Robot) -> None:
        seen = {start}
        stack = [start]
        while stack:
            q = stack.pop()
            if q.waiting_on is None:
                return  # someone who will move is reachable
            for slot in q.waiting_on:
                for h in slot.holders:
                    if h not in seen:
                        seen.add(h)
                        stack.append(h)
        members = sorted(seen, key=lambda r: r.id)
        resources = sorted({s.name for r in members for s in r.waiting_on})
        resolution = self._resolve(members, seen)
        self.result.deadlocks.append(
            (self.env.now, self.replication, " ".join(str(r.id) for r in members), " ".join(resources), resolution)
        )
        if resolution.startswith("unresolved"):
            self.result.halted = True
            raise _Halt(resolution)

    def _resolve(self, members: list[Robot], dead: set[Robot]) -> str:
        """Re-route one robot of a deadlock; the text says how (or that nothing could move).

        First choice: a robot waiting at a node takes another *admissible* section (the
        trip's edge-simple restriction kept) whose slot is free or held by a robot outside
        the deadlock. Otherwise a robot backs out through any section of its node with such
        a slot (an operator's move: the trip then restarts its used set from that section).
        Robots waiting at the end of a section for the node ahead cannot turn.
        """
        def usable(a: int) -> bool:
            slot = self.arc_slot[a]
            return slot.admits(self.arc_dir[a]) or any(h not in dead for h in slot.holders)

        for restricted in (True, False):
            for q in members:
                if q.wait_ctx is None:
                    continue
                u, t, used, cands = q.wait_ctx
                if restricted:
                    options = [(d, a) for a, d in cands if usable(a)]
                else:
                    options = []
                    for a, x, bit, w in self.cache.out[u]:
                        if usable(a):
                            d = w + self.cache.ssw(x, t, bit)
                            if d < math.inf:
                                options.append((d, a))
                if not options:
                    continue
                _, a = min(options)
                slot = self.arc_slot[a]
                q.token += 1  # withdraws every queued request of q (they are now stale)
                q.reroutes += 1
                q.reset_used = not restricted
                if slot.try_take(q, self.arc_dir[a]):
                    q.granted(slot, a)
                else:
                    q.waiting_on = [slot]
                    slot.enqueue(q, self.arc_dir[a], 0, q.token, a)
                how = "rerouted" if restricted else "backed out"
                sec = self.net.sections[int(self.net.arc_section[a])].id
                return f"{how} robot {q.id} at {self.net.node_ids[u]} to {sec}"
        return "unresolved: no robot of the deadlock can move to a free section; run ended"

    # ------------------------------------------------------------------ driving
    def _drive(self, robot: Robot, s: int, t: int, kind: str):
        """Generator: one trip from s to t. Records it when done (or leaves it active)."""
        env = self.env
        net = self.net
        self._trip_no += 1
        trip_id = self._trip_no
        depart = env.now
        rec = [trip_id, self.replication, robot.id, kind, s, t, depart, None, 0.0, 0.0, 0, [s]]
        self._active[trip_id] = rec
        robot.reroutes = 0
        u = s
        used = 0
        path = rec[11]
        node_slot = self.node_slot
        presence = self.node_presence
        cache = self.cache
        rng = self.rng_routing
        wait = 0.0
        length = 0.0
        ns = node_slot[s]
        if ns is not None and robot not in ns.holders:
            if not ns.try_take(robot):
                t0 = env.now
                yield self._wait(robot, [(ns, -1, 0, None)], None)
                wait += env.now - t0
        if robot not in presence[s].holders:
            presence[s]._take(robot, -1, env.now)
        while u != t:
            cands = candidates(cache, u, t, used)
            arc, wait_arcs = self.policy.choose(cands, self._arc_free, rng)
            if arc is not None:
                self.arc_slot[arc]._take(robot, self.arc_dir[arc], env.now)
                if self.policy.name == "shortest-unless-occupied" and arc != shortest(cands):
                    robot.reroutes += 1
            else:
                t0 = env.now
                arc = yield self._wait(
                    robot, [(self.arc_slot[a], self.arc_dir[a], 0, a) for a in wait_arcs], (u, t, used, cands)
                )
                wait += env.now - t0
                if robot.reset_used:  # backed out of a deadlock: the trip's used set restarts
                    robot.reset_used = False
                    used = 0
            if ns is not None:
                ns.release(robot)
            presence[u].release(robot)
            t_start = env.now
            yield env.timeout(self.travel[arc])
            if self.on_traverse is not None:
                self.on_traverse(robot.id, arc, t_start, env.now)
            x = self.arc_head[arc]
            ns = node_slot[x]
            if ns is not None and not ns.try_take(robot):
                t0 = env.now
                yield self._wait(robot, [(ns, -1, self.arc_prio[arc], None)], None)
                w = env.now - t0
                wait += w
                if t0 >= self._warm:
                    ap = self.approach.setdefault((int(net.arc_section[arc]), x), [0, 0.0])
                    ap[0] += 1
                    ap[1] += w
            elif ns is not None and env.now >= self._warm:
                ap = self.approach.setdefault((int(net.arc_section[arc]), x), [0, 0.0])
                ap[0] += 1
            self.arc_slot[arc].release(robot)
            presence[x]._take(robot, -1, env.now)
            self.result.hops += 1
            if self.result.hops > self._max_hops:
                raise BudgetExceeded(
                    f"the simulation exceeded limits.max_hops={self._max_hops} section traversals in replication "
                    f"{self.replication}; shorten simulation.duration or raise the limit"
                )
            used |= self.arc_bit[arc]
            length += self.arc_len[arc]
            path.append(x)
            u = x
            robot.node = x
            if self.is_crossing[x] and self.cfg.crossing_time > 0:
                yield env.timeout(self.cfg.crossing_time)
        rec[7] = env.now
        rec[8] = length
        rec[9] = wait
        rec[10] = robot.reroutes
        del self._active[trip_id]
        self._finish(rec, used)

    def _finish(self, rec: list, used: int) -> None:
        self.result.trips.append(tuple(rec))
        if rec[6] < self._warm:
            return
        key = (self.net.node_ids[rec[4]], self.net.node_ids[rec[5]])
        emp = self.result.empirical.get(key)
        if emp is None:
            emp = self.result.empirical[key] = {
                "trips": 0, "nodes": np.zeros(self.net.n_nodes), "sections": np.zeros(self.net.n_sections),
            }
        emp["trips"] += 1
        for v in set(rec[11]):
            emp["nodes"][v] += 1
        k = 0
        while used:
            if used & 1:
                emp["sections"][k] += 1
            used >>= 1
            k += 1

    def _leave(self, robot: Robot, node: int) -> None:
        ns = self.node_slot[node]
        if ns is not None and robot in ns.holders:
            ns.release(robot)
        if robot in self.node_presence[node].holders:
            self.node_presence[node].release(robot)

    # ------------------------------------------------------------------ open mode
    def _open_trip(self, robot: Robot, s: int, t: int):
        yield from self._drive(robot, s, t, "trip")
        self._leave(robot, t)

    def _draw_pair(self) -> tuple[int, int]:
        k = int(self.rng_arrivals.choice(len(self._pairs), p=self._pair_p))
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
            robot = Robot(n, s)
            env.process(self._open_trip(robot, s, t))

    # ------------------------------------------------------------------ fleet mode
    def _fleet_setup(self, n_tasks: int | None) -> None:
        net = self.net
        fleet = self.cfg.fleet
        if fleet.start == "spread":
            starts = [net.index[d] for d in net.docks()]
        else:
            starts = [net.index[x] for x in fleet.start]
        for i in range(fleet.robots):
            r = Robot(i + 1, starts[i % len(starts)])
            ns = self.node_slot[r.node]
            if ns is not None:
                ns._take(r, -1, 0.0)  # may exceed a dock's capacity only if the scenario puts them there
            self.node_presence[r.node]._take(r, -1, 0.0)
            self._robots.append(r)
            self.env.process(self._fleet_robot(r))
        self._n_tasks = n_tasks
        if not fleet.backlog:  # with a backlog, tasks are drawn whenever a robot becomes idle
            self.env.process(self._fleet_arrivals())

    def _new_task(self) -> tuple[int, int] | None:
        if self._n_tasks is not None and self._task_count >= self._n_tasks:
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
                yield from self._drive(robot, robot.node, s, "empty")
            yield from self._drive(robot, s, t, "loaded")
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
            self.result.warnings.append(f"replication {self.replication}: deadlock at t={self.env.now:.1f} s: {exc}")
        self._close()
        return self.result

    def _close(self) -> None:
        res = self.result
        res.end_time = self.env.now
        for rec in sorted(self._active.values(), key=lambda r: r[0]):
            rec = list(rec)
            rec[10] = 0
            res.trips.append(tuple(rec))
        self._active.clear()
        span = max(self.env.now - self._warm, 1e-12)
        hours = span / 3600.0
        net = self.net
        for slot in self._all_slots():
            slot._account()
        rows = []
        for i, nid in enumerate(net.node_ids):
            slot = self.node_slot[i] or self.node_presence[i]
            cap = slot.capacity if math.isfinite(slot.capacity) else 1.0
            rows.append(("node", nid, slot.busy / span / cap, slot.entries / hours,
                         slot.wait_total / slot.entries if slot.entries else 0.0))
        for sec in net.sections:
            arcs = [a for a in range(net.n_arcs) if int(net.arc_section[a]) == sec.index]
            slots = list({id(self.arc_slot[a]): self.arc_slot[a] for a in arcs}.values())
            cap = sum(s.capacity for s in slots)
            busy = sum(s.busy for s in slots)
            ent = sum(s.entries for s in slots)
            wt = sum(s.wait_total for s in slots)
            rows.append(("section", sec.id, busy / span / cap, ent / hours, wt / ent if ent else 0.0))
            if not sec.single_lane:
                for s in slots:
                    rows.append(("section_direction", s.name, s.busy / span / s.capacity, s.entries / hours,
                                 s.wait_total / s.entries if s.entries else 0.0))
        for (sec_i, x), (ent, wt) in sorted(self.approach.items()):
            rows.append(("approach", f"{net.sections[sec_i].id}>{net.node_ids[x]}", math.nan, ent / hours,
                         wt / ent if ent else 0.0))
        res.occupancy = rows
