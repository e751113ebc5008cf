"""Records of a fleet simulation: robots, trips, deadlocks and gridlocks, one replication's result.

Trip and deadlock records are named tuples, so they read as ``trip.arrive`` and still
unpack and sort like the flat rows of the CSVs (DESIGN §5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

__all__ = [
    "RETRY", "CLEARED", "Robot", "TripRecord", "DeadlockRecord", "SimResult", "TripState", "TRIP_COLUMNS",
    "DEADLOCK_COLUMNS", "HopRecord", "HOP_COLUMNS", "dock_backlogs", "DOCK_BACKLOG_LEAST",
]

TRIP_COLUMNS = [
    "trip", "replication", "robot", "kind", "origin", "destination", "depart", "arrive", "length", "wait",
    "reroutes", "path",
]
DEADLOCK_COLUMNS = ["time", "replication", "kind", "robots", "resources", "resolution"]
HOP_COLUMNS = ["replication", "robot", "trip", "from", "to", "t_start", "t_end"]


class _Signal:
    __slots__ = ("name",)

    def __init__(self, name: str):
        self.name = name

    def __repr__(self) -> str:  # pragma: no cover
        return self.name


RETRY = _Signal("RETRY")  # a wait ended without a grant: decide again
CLEARED = _Signal("CLEARED")  # an operator moved the robot out of a gridlock: continue from robot.node


DOCK_BACKLOG_LEAST = 20
"""Trips offered at an origin after the warm-up below which :meth:`SimResult.dock_backlogs` does not judge it
(a shortfall of one or two trips under way at the end is no queue)."""


def dock_backlogs(counts: dict[int, tuple[int, int, int]], share: float,
                  least: int = DOCK_BACKLOG_LEAST) -> list[tuple[int, int, int, int]]:
    """Origins (open mode) that did not send out their trips: (origin, offered, delivered, waiting at the end)
    of :meth:`SimResult.origin_counts` (or their sums over replications) for each origin with at least
    ``least`` trips offered whose delivered trips fell below ``share`` × offered and whose queue at the end
    holds at least half of the shortfall (the rest is under way). The network-wide count
    (``sim_tables.saturation_line``) hides one dock whose first section cannot take its traffic while the
    other docks deliver theirs; ``share`` is the same ``sim_tables.SERVED_SHARE`` applied per origin. Sorted
    by shortfall, largest first."""
    out = [(o, n, d, q) for o, (n, d, q) in counts.items() if n >= least and d < share * n and q >= (n - d) / 2]
    return sorted(out, key=lambda x: (x[2] - x[1], x[0]))


class TripRecord(NamedTuple):
    """One trip. ``origin``, ``destination`` and ``path`` are node indices of the network.

    ``arrive`` is None for a trip still under way at the end (its length, wait and re-routes
    are what it accrued until then). ``length`` in metres, times in seconds.
    """

    trip: int
    replication: int
    robot: int
    kind: str  # trip (open mode) | empty | loaded (fleet mode)
    origin: int
    destination: int
    depart: float
    arrive: float | None
    length: float
    wait: float
    reroutes: int
    path: tuple[int, ...]


class DeadlockRecord(NamedTuple):
    """A circular wait found when a robot started waiting (``kind="deadlock"``) or a set of
    robots found stalled by the watchdog (``kind="gridlock"``); ``robots`` and ``resources``
    are space-separated ids, ``resolution`` says what was done."""

    time: float
    replication: int
    kind: str
    robots: str
    resources: str
    resolution: str


class HopRecord(NamedTuple):
    """One hop of a robot (``simulation.record: [hops]``; docs/replay.md): node indices, seconds.

    A driven hop leaves node ``origin`` at ``t_start`` (the robot releases it and enters the
    section) and ends at ``t_end`` when the robot enters node ``target`` at the far end; it
    drives length / min(speed, speed_limit) seconds and waits at the end of the section for
    the rest. ``t_end`` is None for a hop still under way when the run ended. A row with
    ``t_start == t_end`` whose nodes are not the two ends of a section is an operator move
    (``on_gridlock: clear``): the robot is carried from ``origin`` to ``target`` at once. The
    time at a node between two hops (crossing passage, waits, dwell) is no hop. ``trip`` is
    None for a robot moved while it had no trip.
    """

    replication: int
    robot: int
    trip: int | None
    origin: int
    target: int
    t_start: float
    t_end: float | None


class TripState:
    """A trip under way: what it has accrued so far (kept current after every hop and wait)."""

    __slots__ = ("trip", "robot", "kind", "origin", "destination", "depart", "length", "wait", "reroutes", "path")

    def __init__(self, trip: int, robot: int, kind: str, origin: int, destination: int, depart: float):
        self.trip = trip
        self.robot = robot
        self.kind = kind
        self.origin = origin
        self.destination = destination
        self.depart = depart
        self.length = 0.0
        self.wait = 0.0
        self.reroutes = 0
        self.path = [origin]

    def record(self, replication: int, arrive: float | None) -> TripRecord:
        return TripRecord(self.trip, replication, self.robot, self.kind, self.origin, self.destination, self.depart,
                          arrive, self.length, self.wait, self.reroutes, tuple(self.path))


class Robot:
    """A robot of the simulation and its waiting state.

    ``token`` increases whenever a wait ends; queue and watch entries carry the token they
    were made with, so stale ones are skipped. ``route``/``need`` are the traffic control's
    plan (avoid-deadlocks): the arcs the robot will drive if nobody blocks it, up to the next
    place that never blocks, and the capacity-limited slots it must still enter on the way.
    """

    __slots__ = (
        "id", "token", "wait_since", "event", "waiting_on", "watching", "wait_ctx", "node", "reroutes", "idle",
        "task", "reset_used", "last_move", "route", "need", "ni", "trip", "resolutions", "arc",
        "rank", "deviated", "reserved", "came_by", "decided", "all_busy",
    )

    def __hash__(self) -> int:
        # by id, not by memory address: sets of robots iterate in the same order in every run
        # (equality stays identity), so the same seed gives the same simulation
        return self.id

    def __init__(self, rid: int, node: int, now: float = 0.0):
        self.id = rid
        self.token = 0
        self.wait_since = 0.0
        self.event = None
        self.waiting_on: list | None = None  # slots queued on (None: not waiting)
        self.watching: list = []  # slots whose release wakes this robot to decide again
        self.wait_ctx = None
        self.node = node
        self.reroutes = 0
        self.reset_used = False
        self.idle = True
        self.task = None
        self.last_move = now
        self.route: list[int] = []
        self.need: list = []
        self.ni = 0
        self.trip: TripState | None = None
        self.resolutions = 0
        self.arc = -1  # the section direction it is on, -1 at a node
        self.deviated = False
        self.reserved: int | None = None  # the exit section taken with a capacity-limited node (avoid-deadlocks)
        self.rank = float(rid)  # position in the traffic control's escape order (avoid-deadlocks)
        self.came_by = -1  # the arc it arrived by at its current node (-1: the trip started here)
        self.decided = None  # key (trip, node, used set) of the last decision counted (congestion counters)
        self.all_busy = None  # (arrival arc, first section) of a decision that found every candidate occupied

    @property
    def waiting(self) -> bool:
        return self.waiting_on is not None

    def granted(self, slot, payload) -> None:
        """A slot it queued for was given to it: wake its process with ``payload``."""
        self._end_wait(payload)  # every other queue entry of this wait is now stale

    def woken(self) -> None:
        """Something it watched changed: end the wait so that it decides again."""
        self._end_wait(RETRY)

    def _end_wait(self, payload) -> None:
        self.token += 1
        self.waiting_on = None
        self.watching = []
        self.wait_ctx = None
        ev, self.event = self.event, None
        if ev is not None:
            ev.succeed(payload)

    def __repr__(self) -> str:  # pragma: no cover
        return f"Robot({self.id})"


@dataclass
class SimResult:
    """Records of one replication.

    ``halt_reason`` is ``""`` for a run that reached its end, else ``"deadlock"`` (a circular
    wait nothing could resolve) or ``"gridlock"`` (robots stalled for ``stall_timeout``, with
    ``on_gridlock: halt``); ``gridlock_time`` is when the first freeze began — a gridlock, or a
    deadlock no re-routing resolved (NaN if none).
    ``stuck_robots``: robots waiting at the end that belong to a stalled set (in it, or
    queued behind it). ``starved``: (robots, longest s) — robots under way (past their origin) waiting at the end that
    had not moved for ``stall_timeout`` or longer while they were in no stalled set (the traffic
    around them kept moving: avoid-deadlocks admits by safety, not by waiting time).
    ``operator_moves``: robots moved out of a deadlock or gridlock by ``on_gridlock: clear``.
    """

    replication: int
    trips: list[TripRecord] = field(default_factory=list)
    occupancy: list[tuple] = field(default_factory=list)
    deadlocks: list[DeadlockRecord] = field(default_factory=list)
    arrivals: list[tuple[float, int, int]] = field(default_factory=list)  # (time, origin, destination) of trips / tasks
    empirical: dict[tuple[str, str], dict] = field(default_factory=dict)
    hops: int = 0
    halted: bool = False
    halt_reason: str = ""
    gridlock_time: float = math.nan
    stuck_robots: int = 0
    starved: tuple[int, float] = (0, 0.0)
    starved_warning: str = ""  # the warning of those robots, one of ``warnings`` ('' when none was written)
    operator_moves: int = 0
    end_time: float = 0.0
    warmup: float = 0.0
    warnings: list[str] = field(default_factory=list)
    # shortest-unless-occupied decisions after the warm-up (congestion.measured_q): per (arrival arc, first
    # section of the shortest way) [decisions, found it not free]; per (arrival arc, other candidate) when the
    # first was not free [checks, not free (occupied or refused), tried by the traffic control, refused]; per
    # (arrival arc, first section, arc taken) when all were occupied
    decisions: dict[tuple[int, int], list[int]] = field(default_factory=dict)
    alt_checks: dict[tuple[int, int], list[int]] = field(default_factory=dict)
    wait_choices: dict[tuple[int, int, int], int] = field(default_factory=dict)
    # decisions and alt_checks per (arrival arc, section direction, destination node): avoid-deadlocks refuses a
    # move by its whole plan, so q depends on the target (congestion.measured_q(by_target=True))
    target_decisions: dict[tuple[int, int, int], list[int]] = field(default_factory=dict)
    target_alt_checks: dict[tuple[int, int, int], list[int]] = field(default_factory=dict)
    position_errors: object = None  # localization.fleet.ErrorStats when the scenario has a robot
    error_seconds: float = 0.0
    hop_records: list[HopRecord] | None = None  # with simulation.record: [hops]; None when not recorded
    robot_starts: dict[int, int] = field(default_factory=dict)  # fleet robot -> start node, when recording

    def completed(self) -> list[TripRecord]:
        """Trips that arrived and departed at or after the warm-up."""
        return [r for r in self.trips if r.arrive is not None and r.depart >= self.warmup]

    @property
    def trips_completed(self) -> int:
        return len(self.completed())

    def in_system(self, t: float) -> int:
        """Trips that had appeared by time ``t`` (seconds) and not yet reached their destination."""
        return sum(1 for r in self.trips if r.depart <= t and (r.arrive is None or r.arrive > t))

    def growth(self, start: float | None = None) -> tuple[int, int, int, bool]:
        """(trips in the system at ``start`` — default the warm-up's end —, midway to the end, at the end,
        growing). Growing: the count rose in both halves by more than 4 √N_mid + 5 (a stable system's count
        fluctuates about its mean, by √N for Poisson numbers): a queue without a steady state, whatever share
        of the offered trips it delivered in the run's time (a long queue still delivers most of them when
        the run is short)."""
        t0 = self.warmup if start is None else start
        t1 = self.end_time
        if t1 <= t0:
            return 0, 0, 0, False
        n0, nm, n1 = (self.in_system(t) for t in (t0, (t0 + t1) / 2, t1))
        return n0, nm, n1, min(n1 - nm, nm - n0) > 4 * math.sqrt(max(nm, 1)) + 5

    def origin_counts(self, start: float | None = None) -> dict[int, tuple[int, int, int]]:
        """Per origin (node index): (trips offered there after ``start`` — default the warm-up's end —, trips
        from it delivered after it, whenever they appeared, trips still waiting there at the end)."""
        t0 = self.warmup if start is None else start
        counts: dict[int, list[int]] = {}
        for t, o, _ in self.arrivals:
            if t >= t0:
                counts.setdefault(o, [0, 0, 0])[0] += 1
        for r in self.trips:
            if r.arrive is not None and r.arrive >= t0:
                counts.setdefault(r.origin, [0, 0, 0])[1] += 1
            elif r.arrive is None and len(r.path) == 1:
                counts.setdefault(r.origin, [0, 0, 0])[2] += 1
        return {o: (c[0], c[1], c[2]) for o, c in counts.items()}

    def dock_backlogs(self, share: float, start: float | None = None) -> list[tuple[int, int, int, int]]:
        """:func:`dock_backlogs` of this replication's :meth:`origin_counts`."""
        return dock_backlogs(self.origin_counts(start), share)

    def delivered(self, start: float | None = None) -> list:
        """Trips that reached their destination at or after ``start`` (default: the warm-up's end),
        whenever they appeared: what the network delivered in the measured time, the throughput's count.
        In steady state it differs from :meth:`completed` only by the trips under way at the two ends;
        past saturation the origins' queues serve the trips of the warm-up first, so few of the trips
        that appeared after it complete while the network still delivers."""
        t0 = self.warmup if start is None else start
        return [r for r in self.trips if r.arrive is not None and r.arrive >= t0]

    @property
    def tasks_served(self) -> int:
        """Loaded trips (fleet mode) or trips (open mode: every trip is a task) delivered after the warm-up
        (:meth:`delivered`: reached their destination then, whenever they appeared)."""
        return sum(1 for r in self.delivered() if r.kind != "empty")

    @property
    def deadlocks_resolved(self) -> int:
        return sum(1 for d in self.deadlocks if d.kind == "deadlock" and not d.resolution.startswith("unresolved"))

    @property
    def gridlocks(self) -> int:
        """Freezes no re-routing resolved: the watchdog's gridlocks and the deadlocks left
        ``unresolved`` (then cleared by an operator move or ending the run)."""
        return sum(1 for d in self.deadlocks if d.kind == "gridlock" or "unresolved" in d.resolution)

    def trips_frame(self, net):
        """The trips as a pandas DataFrame with node ids, columns as ``trips.csv`` (DESIGN §5).

        ``trips`` holds :class:`TripRecord` tuples of node *indices*; this names them by id
        (``origin``, ``destination`` and ``path``, the latter space-separated like the CSV) and
        sorts the rows by trip number. ``arrive`` is NaN for a trip still under way at the end.

        Parameters
        ----------
        net : RoadNetwork
            The network the replication ran on (maps indices to ids).

        Returns
        -------
        pandas.DataFrame
            Columns ``TRIP_COLUMNS``: trip, replication, robot, kind, origin, destination,
            depart, arrive, length, wait, reroutes, path.

        Examples
        --------
        >>> from robotraffic import RoadNetwork, parse_scenario, simulate
        >>> sc = parse_scenario({"network": {"nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"},
        ...                                           {"id": "B", "x": 10, "y": 0, "kind": "dock"}],
        ...                                 "edges": [{"from": "A", "to": "B"}]},
        ...                     "demand": [{"from": "A", "to": "B"}], "simulation": {"trips": 2}})
        >>> net = RoadNetwork(sc)
        >>> df = simulate(sc, net)[0].trips_frame(net)
        >>> df.columns.tolist()[:6]
        ['trip', 'replication', 'robot', 'kind', 'origin', 'destination']
        >>> df[["origin", "destination", "path"]].values.tolist()
        [['A', 'B', 'A B'], ['A', 'B', 'A B']]
        """
        import pandas as pd

        ids = getattr(net, "node_ids", None)
        top = max((max(r.path, default=-1) for r in self.trips), default=-1)
        if ids is None or top >= len(ids):
            raise ValueError("trips_frame(net): pass the RoadNetwork the replication ran on (its trips visit node "
                             f"index {top}, " + (f"this network has {len(ids)} nodes)" if ids is not None
                                                 else f"not a {type(net).__name__})"))

        ids = net.node_ids
        rows = [(*r[:4], ids[r.origin], ids[r.destination], r.depart, math.nan if r.arrive is None else r.arrive,
                 r.length, r.wait, r.reroutes, " ".join(ids[v] for v in r.path))
                for r in sorted(self.trips, key=lambda r: (r.replication, r.trip))]
        return pd.DataFrame(rows, columns=TRIP_COLUMNS)

    def shift_span(self, start: float, duration: float | None) -> float:
        """Seconds from ``start`` over which the run's deliveries count, for its throughput: to its end, or —
        halted by a deadlock or a gridlock, after which nothing moves — to the end of the shift it was to
        run (``duration``, seconds; a run bounded by a trip count has none: to the halt). A frozen fleet
        serves nothing after the freeze, so its tasks per hour are those of the whole shift, not of the
        minutes before it (a halt by saturation, open mode, stopped a network that still delivered: to the halt)."""
        end = self.end_time
        if self.halted and self.halt_reason in ("deadlock", "gridlock") and duration:
            end = max(end, duration)
        return max(end - start, 0.0)

    @property
    def frozen(self) -> bool:
        """Halted, a gridlock seen, robots cleared by operator moves or blocked at the end:
        a replication whose figures need a caveat."""
        return self.halted or self.gridlocks > 0 or self.operator_moves > 0 or self.stuck_robots > 0


def halted_by(reason: str | None) -> str:
    """``halted by a deadlock`` / ``a gridlock`` / ``saturation`` (open mode: the trips in the system
    passed ``limits.max_waiting``): the words of a halt reason in the warnings and summaries."""
    if reason == "saturation":
        return "halted by saturation"
    return f"halted by a {reason or 'stop'}"
