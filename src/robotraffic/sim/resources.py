"""Capacity-limited places of the simulation: crossings, docks, section directions.

A :class:`Slot` holds up to ``capacity`` robots. A free slot is taken synchronously (no
SimPy event), so an uncongested hop costs two timeouts; a robot that must wait is queued
with a SimPy event that the releasing robot triggers. Queues are ordered by
(-priority, arrival order): crossings serve robots arriving on higher-priority sections
first, then first come first served; sections are first come first served.

A ``single_lane`` section is one Slot shared by both directions with a direction lock: it
admits a robot only while nobody is on it in the other direction.

One robot may wait on several slots at once (the first that frees wins); its queue entries
carry a token and stale ones are skipped.

Turn-taking (``fair``, set on single-lane sections under avoid-deadlocks): a robot that only watches a
single-lane section — at a crossing's entry, it must take the crossing and its exit together — loses
the lane to every robot that needs no crossing first whenever the lane frees, so a stream the other
way (robots leaving a dock) could hold it for hours. When such a lane frees and a watcher has waited
``fair[0]`` seconds or more, it is held free for the longest-waiting one for ``fair[1]`` seconds: the
others are refused meanwhile (a robot queued on it is served only after), and the reservation ends when
that robot enters or the time runs out (it cannot deadlock: it lapses).

Traffic control hooks: a slot may have a ``gate`` — ``gate(robot, slot, direction, payload)``
is asked before the head of the queue is served and may refuse (the robot then waits on
something else, see :mod:`robotraffic.sim.control`) — and ``watchers``: robots that are not
queued here but want to decide again whenever a robot leaves this slot.

Statistics, from the warm-up on: time-integral of the number of holders, entries, and the
total wait of the robots that entered (the whole wait of each entry after the warm-up, also
the part before it).
"""

from __future__ import annotations

import heapq
import zlib
from typing import Any

__all__ = ["Slot"]


class Slot:
    __slots__ = (
        "name", "kind", "capacity", "holders", "direction", "queue", "seq", "env",
        "busy", "last_t", "entries", "wait_total", "gate", "watchers", "index", "needers",
        "fair", "reserved", "reserved_until", "reservations",
    )

    def __hash__(self) -> int:
        # by name through crc32 (str hashes change from process to process, addresses from
        # run to run): sets of slots iterate in the same order in every run
        return zlib.crc32(self.name.encode())

    def __init__(self, env, name: str, kind: str, capacity: float):
        self.env = env
        self.name = name
        self.kind = kind
        self.capacity = capacity
        self.holders: dict[Any, int] = {}  # robot -> direction
        self.direction = -1
        self.queue: list = []
        self.seq = 0
        self.busy = 0.0
        self.last_t = 0.0
        self.entries = 0
        self.wait_total = 0.0
        self.gate = None
        self.watchers: list = []  # (robot, token)
        self.index = -1
        self.needers: dict = {}  # robot -> times its traffic-control plan still has to pass here
        self.fair: tuple[float, float] | None = None  # (seconds waited, seconds held): turn-taking, see above
        self.reserved = None  # the robot the slot is held free for, until ``reserved_until``
        self.reserved_until = 0.0
        self.reservations = 0  # made (statistics; its count also tells a lapse from a later reservation)

    # -- state
    def admits(self, direction: int) -> bool:
        if len(self.holders) >= self.capacity:
            return False
        return not self.holders or self.direction < 0 or self.direction == direction

    def _account(self) -> None:
        now = self.env.now
        self.busy += len(self.holders) * (now - self.last_t)
        self.last_t = now

    def _take(self, robot, direction: int, since: float) -> None:
        if self.reserved is robot:
            self.reserved = None
        self._account()
        self.holders[robot] = direction
        if direction >= 0:
            self.direction = direction
        # every entry after the warm-up counts with its whole wait, whenever the wait began: at
        # saturation the robots that enter a place have mostly queued since before the warm-up ended
        self.entries += 1
        self.wait_total += self.env.now - since

    # -- requests
    def is_free(self, direction: int = -1, robot=None) -> bool:
        """Whether a robot arriving now would get a slot at once (nobody queued before it, and the slot not held
        free for another robot — the one it is held for, ``robot``, gets it before the queue)."""
        if self.reserved is not None and self.env.now < self.reserved_until:
            return robot is self.reserved and self.admits(direction)
        # a reservation that ran out is cleared by its lapse (due now), which serves the queue and wakes the
        # watchers: clearing it here, in another robot's look, lost that wake-up (robots waited on an empty
        # section for ever, reported as a deadlock)
        q = self.queue
        while q and q[0][2].token != q[0][4]:
            heapq.heappop(q)  # drop stale entries at the head
        return not q and self.admits(direction)

    def try_take(self, robot, direction: int = -1) -> bool:
        """Take a slot now if one is free (and the direction lock allows)."""
        if self.is_free(direction):
            self._take(robot, direction, self.env.now)
            return True
        return False

    def enqueue(self, robot, direction: int, priority: int, token: int, payload: Any) -> None:
        """Queue a waiting robot; when granted, ``robot.wake(payload)`` is called."""
        self.seq += 1
        heapq.heappush(self.queue, (-priority, self.seq, robot, direction, token, payload))

    def watch(self, robot) -> None:
        """Wake ``robot`` (``robot.woken()``) the next time a robot leaves this slot."""
        self.watchers.append((robot, robot.token))

    def release(self, robot) -> None:
        self._account()
        del self.holders[robot]
        if not self.holders:
            self.direction = -1
            if self.fair is not None and self.watchers and (self.reserved is None
                                                             or self.env.now >= self.reserved_until):
                self._reserve()
        if self.queue:
            self.grant()
        self._wake_watchers()

    def _reserve(self) -> None:
        """Hold the empty slot free for the watcher that has waited longest, if ``fair[0]`` s or more."""
        now = self.env.now
        waited, hold = self.fair
        best = None
        for r, token in self.watchers:
            if r.token == token and r.waiting_on is not None and now - r.wait_since >= waited:
                if best is None or (r.wait_since, r.id) < (best.wait_since, best.id):
                    best = r
        if best is None:
            return
        self.reserved, self.reserved_until = best, now + hold
        self.reservations += 1
        mark = self.reservations
        self.env.timeout(hold).callbacks.append(lambda _ev: self._lapse(mark))

    def _lapse(self, mark: int) -> None:
        """The reservation ``mark`` ran out unused: serve the queue and wake the watchers as at a release."""
        if self.reserved is None or self.reservations != mark:
            return
        self.reserved = None
        if self.queue:
            self.grant()
        self._wake_watchers()

    def _wake_watchers(self) -> None:
        if self.watchers:
            watchers, self.watchers = self.watchers, []
            for r, token in watchers:
                if r.token == token:
                    r.woken()

    def grant(self) -> None:
        """Serve queued robots in order while the head of the queue is admitted (while the slot is held free
        for a robot, only that one, wherever it is in the queue)."""
        q = self.queue
        if self.reserved is not None and self.env.now < self.reserved_until:
            for k, (_, _, robot, direction, token, payload) in enumerate(q):
                if robot is self.reserved and robot.token == token and self.admits(direction):
                    del q[k]
                    heapq.heapify(q)
                    if self.gate is None or self.gate(robot, self, direction, payload):
                        self._take(robot, direction, robot.wait_since)
                        robot.granted(self, payload)
                    break
            return
        while q:
            _, _, robot, direction, token, payload = q[0]
            if robot.token != token:  # stale entry of a robot served elsewhere or re-routed
                heapq.heappop(q)
                continue
            if not self.admits(direction):
                break
            heapq.heappop(q)
            if self.gate is not None and not self.gate(robot, self, direction, payload):
                continue  # the traffic control refused: the robot now waits on what blocks it
            self._take(robot, direction, robot.wait_since)
            robot.granted(self, payload)

    def reset_stats(self) -> None:
        self._account()
        self.busy = 0.0
        self.last_t = self.env.now
        self.entries = 0
        self.wait_total = 0.0
