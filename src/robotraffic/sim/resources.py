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
        self._account()
        self.holders[robot] = direction
        if direction >= 0:
            self.direction = direction
        # every entry after the warm-up counts with its whole wait, whenever the wait began: at
        # saturation the robots that enter a place have mostly queued since before the warm-up ended
        self.entries += 1
        self.wait_total += self.env.now - since

    # -- requests
    def is_free(self, direction: int = -1) -> bool:
        """Whether a robot arriving now would get a slot at once (nobody queued before it)."""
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
        if self.queue:
            self.grant()
        if self.watchers:
            watchers, self.watchers = self.watchers, []
            for r, token in watchers:
                if r.token == token:
                    r.woken()

    def grant(self) -> None:
        """Serve queued robots in order while the head of the queue is admitted."""
        q = self.queue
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
