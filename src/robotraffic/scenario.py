"""Scenario files: YAML in, frozen pydantic models out.

A scenario file is loaded with :func:`yaml.safe_load` (after a guard against alias bombs),
validated by the pydantic models below (unknown keys are errors) and then cross-checked
(node references, duplicates, reachability of every demand pair). Everything below this
boundary trusts its input. The format is documented in ``README.md`` and DESIGN §2;
``robotraffic schema`` prints it as JSON Schema.

Units: metres, seconds, metres per second, radians.
"""

from __future__ import annotations

import difflib
import math
import os
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    field_validator, model_validator,
)

from .errors import ScenarioError, format_path

__all__ = [
    "Scenario",
    "Node",
    "Edge",
    "Network",
    "Demand",
    "LoadsConfig",
    "SimulationConfig",
    "RobotConfig",
    "LocalizationConfig",
    "Limits",
    "load_scenario",
    "parse_scenario",
    "scenario_schema",
    "apply_overlay",
    "load_overlay",
    "MAX_FILE_BYTES",
    "MAX_YAML_NODES",
]

MAX_FILE_BYTES = 20 * 1024 * 1024
"""Scenario files larger than this are refused (20 MiB)."""
MAX_YAML_NODES = 2_000_000
"""Refuse YAML documents whose alias-expanded size exceeds this many nodes."""


def _as_id(v: Any) -> Any:
    # YAML reads `id: 1` as an int; ids are strings. Booleans are not ids.
    if isinstance(v, bool):
        raise ValueError("must be a string id, not a boolean")
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        if not v or any(c.isspace() for c in v):
            raise ValueError(f"id {v!r} must be non-empty and contain no whitespace")
    return v


def _not_bool(v: Any) -> Any:
    # pydantic reads a boolean as the number 1 or 0 (YAML `true`, `--set key=true`); a number field refuses it
    if isinstance(v, bool):
        raise ValueError("a number is required, not a boolean")
    return v


def _only_bool(v: Any) -> Any:
    # pydantic reads "no", "on", 1, "1" as booleans; a scenario switch takes YAML's true/false only (YAML 1.1
    # reads unquoted yes/no/on/off as booleans before this sees them)
    if not isinstance(v, bool):
        raise ValueError(f"must be true or false, not {v!r}")
    return v


Switch = Annotated[bool, BeforeValidator(_only_bool)]
"""A boolean field that refuses numbers and text ("no" was read as false, 1 as true)."""

NotBool = BeforeValidator(_not_bool)
"""Metadata of every numeric field type: booleans are refused, not read as 1 or 0. It goes after the
``Field`` constraints (a before-validator runs first wherever it stands), so the JSON Schema keeps
``minimum`` / ``exclusiveMinimum``."""
Id = Annotated[str, BeforeValidator(_as_id)]
Finite = Annotated[float, Field(allow_inf_nan=False), NotBool]
PosFinite = Annotated[float, Field(gt=0, allow_inf_nan=False), NotBool]
MAX_ARRIVAL_RATE = 1000.0
"""Trips (tasks) per second at most: a thousand a second is far past any fleet (1e308 passed the schema and the
fixed point's and the figures' arithmetic overflowed, with numpy warnings on the terminal)."""
NonNegFinite = Annotated[float, Field(ge=0, allow_inf_nan=False), NotBool]
Point = tuple[Finite, Finite]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class Node(_Model):
    """A docking node, crossing or waypoint at (x, y) metres."""

    id: Id = Field(description="node id: a string without whitespace, unique among nodes")
    x: Finite = Field(description="x coordinate, metres")
    y: Finite = Field(description="y coordinate, metres")
    kind: Literal["dock", "crossing", "waypoint"] = Field(
        default="crossing",
        description="dock (tasks start and end here), crossing (capacity-limited, default 1 robot) or waypoint",
    )
    capacity: Annotated[int, Field(ge=1, le=100_000), NotBool] | None = Field(
        default=None, description="robots at once (at most 100,000); crossing default 1, dock and waypoint unlimited"
    )

    @property
    def effective_capacity(self) -> int | None:
        """Robots at once; ``None`` means unlimited."""
        if self.capacity is not None:
            return self.capacity
        return 1 if self.kind == "crossing" else None


class DirectedWeight(_Model):
    forward: PosFinite = Field(description="routing weight from `from` to `to`")
    backward: PosFinite = Field(description="routing weight from `to` to `from`")


class Edge(_Model):
    """A road section between two nodes; two-way unless ``oneway``."""

    from_: Id = Field(alias="from", description="node id at one end (the start of a one-way section)")
    to: Id = Field(description="node id at the other end")
    id: Id | None = Field(default=None, description='section id; default "<from>-<to>"')
    length: PosFinite | None = Field(default=None, description="metres; default Euclidean")
    weight: PosFinite | DirectedWeight | None = Field(
        default=None, description="routing weight l(e); default = length, both ways"
    )
    speed_limit: PosFinite | None = Field(default=None, description="m/s")
    lanes: Annotated[int, Field(ge=1, le=64), NotBool] = Field(default=1, description="robots at once per direction "
                                                                 "(at most 64: beyond, the congestion laws' work grows "
                                                                 "with it for no road that exists)")
    width: PosFinite | None = Field(default=None, description="metres")
    priority: Annotated[int, NotBool] = Field(default=0, description="higher enters a crossing first")
    oneway: Switch = Field(default=False, description="drivable only from `from` to `to`")
    single_lane: Switch = Field(default=False, description="both directions share one lane")

    @property
    def section_id(self) -> str:
        return self.id if self.id is not None else f"{self.from_}-{self.to}"


class Landmark(_Model):
    id: Id = Field(description="landmark id, unique")
    x: Finite = Field(description="x coordinate, metres")
    y: Finite = Field(description="y coordinate, metres")


class Network(_Model):
    nodes: Annotated[list[Node], Field(min_length=2)] = Field(
        description="docks, crossings and waypoints (at least 2)",
    )
    edges: Annotated[list[Edge], Field(min_length=1)] = Field(description="road sections between nodes (at least 1)")
    obstacles: list[Annotated[list[Point], Field(min_length=3)]] = Field(
        default=[],
        description="polygons [[x, y], ...] in metres (racks, walls): they block line of sight and are drawn",
    )
    landmarks: list[Landmark] = Field(
        default=[],
        description="points the robots measure ranges to for position fixes",
    )


class Demand(_Model):
    """Origin-destination share; shares are normalised to sum 1."""

    from_: Id = Field(alias="from", description="origin dock")
    to: Id = Field(description="destination dock")
    share: NonNegFinite = Field(default=1.0, description="relative share of the trips (normalised over all pairs)")


class LoadsConfig(_Model):
    rule: Literal["edge-simple", "node-simple", "no-backtrack", "unrestricted"] = Field(
        default="edge-simple",
        description="choice rule of the analytic loads: edge-simple (the paper: no section twice), node-simple (no "
        "node twice), no-backtrack (only the section just used is excluded), unrestricted",
    )
    method: Literal["auto", "exact", "monte-carlo"] = Field(
        default="auto",
        description="auto (exact when the enumeration is small, else monte-carlo), exact or monte-carlo",
    )
    eps: Annotated[float, Field(ge=0, lt=1, allow_inf_nan=False), NotBool] = Field(
        default=0.0,
        description="exact method: prune partial trips with probability below eps (0 = no pruning); the pruned mass "
        "is reported as a certified error bound",
    )
    samples: Annotated[int, Field(ge=1), NotBool] = Field(
        default=100_000,
        description="monte-carlo method: number of sampled trips per origin-destination pair",
    )
    se_target: Annotated[float, Field(ge=0, lt=1, allow_inf_nan=False), NotBool] = Field(
        default=0.003,
        description="method auto, where it samples: stop a pair's Monte Carlo once the largest standard error of "
        "its node loads is at most this (checked every 1000 trips; samples is the cap); 0 = always samples trips",
    )


class FleetConfig(_Model):
    robots: Annotated[int, Field(ge=1), NotBool] = Field(default=1, description="number of robots (fleet mode)")
    start: Literal["spread"] | list[Id] = Field(
        default="spread",
        description="where robots start: spread (round the docks, skipping full ones) or a list of node ids, one per "
        "robot (a shorter list is used in turn: robot i starts at the (i mod n)-th; `check` says where more robots "
        "start than a place holds)",
    )
    backlog: Switch = Field(
        default=False,
        description="a task is always waiting: whenever a robot becomes idle it gets the next task at once (instead "
        "of Poisson task arrivals at arrival_rate)",
    )


class SimulationConfig(_Model):
    mode: Literal["open", "fleet"] = Field(
        default="open",
        description="open: each Poisson trip is a robot that appears at its origin and leaves at its destination; "
        "fleet: a fixed fleet serves tasks (empty trip to the origin, loaded trip, dwell)",
    )
    duration: PosFinite | None = Field(default=None, description="simulated seconds")
    trips: Annotated[int, Field(ge=1), NotBool] | None = Field(default=None, description="stop after N trips")
    warmup: NonNegFinite = Field(
        default=0.0,
        description="seconds at the start that are not counted in the statistics",
    )
    arrival_rate: Annotated[float, Field(gt=0, le=MAX_ARRIVAL_RATE, allow_inf_nan=False), NotBool] = Field(
        default=0.05,
        description="trips (open mode) or tasks (fleet mode) per second in total, Poisson, split by the demand "
                    f"shares; at most {MAX_ARRIVAL_RATE:g}",
    )
    fleet: FleetConfig = Field(
        default=FleetConfig(),
        description="fleet mode: number of robots, start places, backlog",
    )
    speed: PosFinite = Field(default=1.0, description="robot speed, m/s, capped by each section's speed_limit")
    crossing_time: NonNegFinite = Field(default=1.0, description="seconds to pass a crossing")
    dwell: NonNegFinite = Field(
        default=10.0,
        description="seconds a robot dwells at the destination dock after each loaded trip (fleet mode)",
    )
    routing: Literal["shortest-unless-occupied", "statistical", "shortest"] = Field(
        default="shortest-unless-occupied",
        description="shortest-unless-occupied (take the shortest way unless its next section is full), statistical "
        "(draw from the choice rule, so loads converge to the analytic ξ) or shortest (always the "
        "shortest way)",
    )
    traffic_control: Literal["avoid-deadlocks", "hold-and-wait"] = Field(
        default="avoid-deadlocks",
        description="avoid-deadlocks: a robot enters a place only if it can still reach a place that never blocks "
        "(no circular wait can form); hold-and-wait: enter whenever there is room, deadlocks are detected and resolved",
    )
    stall_timeout: Annotated[float, Field(ge=1.0, allow_inf_nan=False), NotBool] = Field(
        default=600.0,
        description="seconds (at least 1) without any move of a set of robots waiting on each other => gridlock; "
        "the watchdog looks every stall_timeout / 4 s",
    )
    on_gridlock: Literal["halt", "clear"] = Field(
        default="halt",
        description="halt: end the replication cleanly at a gridlock (or an unresolvable deadlock); "
        "clear: an operator moves one robot to the nearest free place (counted)",
    )
    replications: Annotated[int, Field(ge=1), NotBool] = Field(
        default=1,
        description="independent replications (seeds spawned from the scenario seed)",
    )
    record: list[Literal["hops"]] = Field(
        default_factory=list,
        description="extra records to keep: hops (every section traversal, written to hops.csv; implied by run "
        "--replay; docs/replay.md)",
    )

    @field_validator("stall_timeout", mode="before")
    @classmethod
    def _no_bool(cls, v: Any) -> Any:
        if isinstance(v, bool):
            raise ValueError("must be a number of seconds, not true/false")
        return v

    @field_validator("record", mode="before")
    @classmethod
    def _record_list(cls, v: Any) -> Any:
        if isinstance(v, str):  # record: hops reads as [hops]
            v = [v]
        if isinstance(v, (list, tuple)):
            for x in v:
                if x != "hops":
                    raise ValueError(f"unknown record {x!r}; the one allowed value is hops")
        return v

    @model_validator(mode="after")
    def _one_stop_rule(self) -> SimulationConfig:
        if self.duration is not None and self.trips is not None:
            raise ValueError("give either duration or trips, not both")
        return self

    @property
    def effective_duration(self) -> float | None:
        if self.duration is None and self.trips is None:
            return 3600.0
        return self.duration

    @property
    def traffic_words(self) -> str:
        """What drives the traffic, in words: ``arrival rate 0.1 trips/s`` (open mode) or ``30 robots,
        0.1 tasks/s, dwell 20 s`` (fleet mode; ``a backlog of tasks`` with ``fleet.backlog``)."""
        if self.mode == "open":
            return f"arrival rate {self.arrival_rate:g} trips/s"
        n = self.fleet.robots
        tasks = "a backlog of tasks" if self.fleet.backlog else f"{self.arrival_rate:g} tasks/s"
        return f"{n} robot{'s' if n != 1 else ''}, {tasks}, dwell {self.dwell:g} s"


class OdometryNoise(_Model):
    k_left: NonNegFinite = Field(
        default=1.0e-4,
        description="variance of the left wheel's travelled distance per metre, m²/m",
    )
    k_right: NonNegFinite = Field(
        default=1.0e-4,
        description="variance of the right wheel's travelled distance per metre, m²/m",
    )


class Systematic(_Model):
    diameter_ratio: PosFinite = Field(
        default=1.0,
        description="Borenstein's E_d: ratio of the right to the left wheel diameter (1 = no error)",
    )
    wheel_base_ratio: PosFinite = Field(
        default=1.0,
        description="Borenstein's E_b: actual over nominal wheel base (1 = no error)",
    )


class RangeSensor(_Model):
    sigma: PosFinite = Field(default=0.02, description="standard deviation of one range measurement, metres")
    max_range: PosFinite = Field(default=30.0, description="landmarks farther than this (metres) are not measured")
    period: PosFinite = Field(default=1.0, description="seconds between measurements (two ranges each)")


class RobotConfig(_Model):
    wheel_diameter: PosFinite = Field(default=0.15, description="wheel diameter D, metres")
    gear_ratio: PosFinite = Field(default=1.0, description="gear ratio g between motor and wheel")
    encoder_pulses: Annotated[int, Field(ge=1), NotBool] = Field(
        default=2048,
        description="encoder pulses per motor revolution; resolution c = pi D / (g pulses)",
    )
    wheel_base: PosFinite = Field(default=0.5, description="distance between the wheels d, metres")
    odometry_noise: OdometryNoise = Field(default=OdometryNoise(), description="random odometry error per wheel")
    systematic: Systematic = Field(
        default=Systematic(),
        description="systematic odometry error (wheel diameters, wheel base)",
    )
    range_sensor: RangeSensor = Field(default=RangeSensor(), description="the range sensor used for landmark fixes")
    error_model: Literal["odometry", "paper"] = Field(
        default="odometry",
        description="odometry (full covariance propagation) or paper (§3.1: linear growth, shape kept)",
    )
    fix: Literal["ekf", "reset"] = Field(
        default="ekf",
        description="ekf (fuse the fix with the prior) or reset (replace the estimate by the fix, as §3.2)",
    )


class Tolerance(_Model):
    across: PosFinite = Field(default=0.10, description="1σ limit of the position error across the course, metres")
    along: PosFinite | None = Field(
        default=None,
        description="1σ limit along the course, metres (optional; the studies use `across`)",
    )


class PathSpec(_Model):
    """A path study: a spline through ``control_points`` or the road through ``nodes`` (exactly one)."""

    id: Id = Field(description="path id, unique (it names the study's figure files: no / or \\, not . or ..)")
    control_points: Annotated[list[Point], Field(min_length=2)] | None = Field(
        default=None,
        description="spline control points [[x, y], ...] in metres (at least 2); an interpolating spline through "
        "them (give this or nodes)",
    )
    nodes: Annotated[list[Id], Field(min_length=2)] | None = Field(
        default=None,
        description="node ids of the road driven; consecutive nodes joined by a road section in that direction; "
        "straight along the section centre lines with rounded corners",
    )
    corner_radius: PosFinite = Field(
        default=1.0, description="metres; radius of the arcs at the corners of a nodes path"
    )
    speed: PosFinite = Field(default=1.0, description="driving speed along the path, m/s")
    period: PosFinite | None = Field(
        default=None,
        description="seconds between measurements on this path; default robot.range_sensor.period",
    )
    trigger: Switch = Field(
        default=False,
        description="take a fix as soon as σ across reaches the tolerance (at most once per measurement period), "
        "instead of every period",
    )

    @field_validator("id")
    @classmethod
    def _file_name_safe(cls, v: str) -> str:
        if "/" in v or "\\" in v or v in (".", ".."):
            raise ValueError(f"{v!r} cannot name a file (the study's figures are figures/ellipses_<id>.png): "
                             "no / or \\, not . or ..")
        return v


class MapMatrix(_Model):
    cell: PosFinite = Field(default=0.05, description="cell size of the map matrix, metres")
    samples: Annotated[int, Field(ge=1), NotBool] = Field(
        default=2000,
        description="Monte Carlo trajectories sampled for the map matrix",
    )


class LocalizationConfig(_Model):
    tolerance: Tolerance = Field(default=Tolerance(), description="position-error tolerances")
    paths: list[PathSpec] = Field(default=[], description="planned paths to study (§3)")
    map_matrix: MapMatrix = Field(
        default=MapMatrix(),
        description="map matrix settings (where realised trajectories run)",
    )


class ValidationConfig(_Model):
    """How the simulated loads are judged against the load models (validation.csv)."""

    tolerance: Annotated[float, Field(gt=0, le=1, allow_inf_nan=False), NotBool] = Field(
        default=0.02,
        description="equivalence margin: a row is within_tolerance true when the 95 % interval of the simulated "
        "fraction lies inside [ξ − tolerance, ξ + tolerance] of the routing's load model, false when it lies "
        "wholly outside, undecided otherwise",
    )


class Limits(_Model):
    """Work budgets; each names the setting to raise in its error message."""

    max_states: Annotated[int, Field(ge=1), NotBool] = Field(
        default=3_000_000, description="exact enumeration: states (node, used set) at most"
    )
    auto_exact_states: Annotated[int, Field(ge=1), NotBool] = Field(
        default=400_000, description="method auto: exact below this many states, else monte-carlo"
    )
    max_samples: Annotated[int, Field(ge=1), NotBool] = Field(
        default=20_000_000, description="monte-carlo: sampled trips at most"
    )
    max_steps: Annotated[int, Field(ge=1), NotBool] = Field(
        default=100_000, description="monte-carlo: steps of one sampled trip at most"
    )
    loads_seconds: PosFinite = Field(default=900.0, description="analytic loads: wall-clock seconds at most")
    max_hops: Annotated[int, Field(ge=1), NotBool] = Field(
        default=50_000_000, description="simulation: section traversals per replication at most"
    )
    max_runs: Annotated[int, Field(ge=1), NotBool] = Field(
        default=10_000, description="simulation: replications at most, over all the points of a sweep or fleet-size"
    )
    max_waiting: Annotated[int, Field(ge=1), NotBool] = Field(
        default=2_000, description="simulation, open mode: trips in the system (under way or waiting at their "
        "origin) at most; past it the arrivals outrun the network and the replication ends, saturated"
    )
    max_study_steps: Annotated[int, Field(ge=1), NotBool] = Field(
        default=2_000_000, description="path studies: covariance samples per path at most"
    )
    max_map_points: Annotated[int, Field(ge=1), NotBool] = Field(
        default=200_000_000, description="map matrix: samples x trajectory points at most"
    )


class Scenario(_Model):
    """A whole scenario file (DESIGN §2)."""

    name: Id = Field(default="scenario", description="scenario name; default report folder reports/<name>/")
    seed: Annotated[int, Field(ge=0), NotBool] = Field(
        default=0,
        description="master seed; replications use numpy SeedSequence(seed).spawn",
    )
    network: Network = Field(description="the road network: nodes, sections, obstacles, landmarks")
    demand: list[Demand] = Field(
        default=[], description="origin-destination shares; default: every ordered pair of docks, equal"
    )
    loads: LoadsConfig = Field(default=LoadsConfig(), description="analytic loads ξ: choice rule and method")
    simulation: SimulationConfig = Field(default=SimulationConfig(), description="the fleet simulation")
    robot: RobotConfig | None = Field(
        default=None,
        description="robot and sensor model; when present every simulated robot carries a position-error state",
    )
    localization: LocalizationConfig | None = Field(
        default=None,
        description="path studies of the position error (§3)",
    )
    validation: ValidationConfig = Field(
        default=ValidationConfig(), description="the tolerance the simulated loads are judged by"
    )
    limits: Limits = Field(default=Limits(), description="work budgets; each error message names the one to raise")

    @field_validator("name")
    @classmethod
    def _name_is_a_folder_name(cls, v: str) -> str:
        # it names the default report folder reports/<name>/: a path in it would write elsewhere
        if "/" in v or "\\" in v or v.startswith("."):
            raise ValueError("must not contain / or \\ nor start with a dot: it names the default report folder "
                             "reports/<name>/")
        return v

    def od_pairs(self) -> list[tuple[str, str, float]]:
        """Demand as (origin, destination, normalised share), merged per pair, in file order.

        Without a ``demand`` list every ordered pair of distinct docks gets an equal share.
        """
        if self.demand:
            merged: dict[tuple[str, str], float] = {}
            for d in self.demand:
                merged[(d.from_, d.to)] = merged.get((d.from_, d.to), 0.0) + d.share
        else:
            docks = [n.id for n in self.network.nodes if n.kind == "dock"]
            merged = {(a, b): 1.0 for a in docks for b in docks if a != b}
        total = sum(merged.values())
        return [(a, b, s / total) for (a, b), s in merged.items() if s > 0]


# --------------------------------------------------------------------------- loading


def _yaml_expanded_size(node: yaml.Node, limit: int) -> int:
    """Number of YAML nodes after alias expansion, counted without expanding (memoised)."""
    memo: dict[int, int] = {}

    def size(n: yaml.Node) -> int:
        key = id(n)
        if key in memo:
            return memo[key]
        memo[key] = 1  # cycle guard; recursive aliases are refused by the constructor anyway
        if isinstance(n, yaml.SequenceNode):
            total = 1 + sum(size(c) for c in n.value)
        elif isinstance(n, yaml.MappingNode):
            total = 1 + sum(size(k) + size(v) for k, v in n.value)
        else:
            total = 1
        total = min(total, limit + 1)
        memo[key] = total
        return total

    return size(node)


def _duplicate_key(root: yaml.Node) -> tuple[tuple, str, int] | None:
    """The mapping key given twice first in a composed YAML document (by the line of its second occurrence):
    (path of the mapping, key, that line), or None. YAML loaders keep the last silently (a second
    ``paths:`` replaced the first)."""
    found: list[tuple[int, tuple, str]] = []
    seen: set[int] = set()
    stack: list[tuple[yaml.Node, tuple]] = [(root, ())]
    while stack:
        n, path = stack.pop()
        if id(n) in seen:  # an alias: checked where it was defined
            continue
        seen.add(id(n))
        if isinstance(n, yaml.MappingNode):
            keys: set = set()
            for k, v in n.value:
                if isinstance(k, yaml.ScalarNode):
                    if k.value in keys and k.value != "<<":
                        found.append((k.start_mark.line + 1, path, k.value))
                    keys.add(k.value)
                    stack.append((v, (*path, k.value)))
        elif isinstance(n, yaml.SequenceNode):
            stack.extend((c, (*path, i)) for i, c in enumerate(n.value))
    if not found:
        return None
    line, path, key = min(found, key=lambda f: f[0])
    return path, key, line


# libyaml's parser when PyYAML has it (the same resolver and constructors, ~7x faster on large layouts);
# errors are always reported by the pure-Python parser, whose messages the one-line errors quote
_FAST_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _read_document(text: str, file: str, what: str = "a scenario is a YAML mapping with a network") -> Any:
    """The YAML document of ``file`` (``what``: the words for an empty file)."""
    loader = _FAST_LOADER
    try:
        try:
            root = yaml.compose(text, Loader=loader)
        except yaml.YAMLError:
            loader = yaml.SafeLoader
            root = yaml.compose(text, Loader=loader)  # raises again, with the usual message
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ScenarioError(f"not valid YAML{where}: {problem}", file=file) from None
    if root is None:
        raise ScenarioError(f"the file is empty; {what}", file=file)
    dup = _duplicate_key(root)
    if dup is not None:
        path, key, line = dup
        raise ScenarioError(f"key {key!r} given twice (again at line {line}); YAML would keep only the last: give "
                            "it once", (*path, key), file=file)
    if _yaml_expanded_size(root, MAX_YAML_NODES) > MAX_YAML_NODES:
        raise ScenarioError(
            f"the document expands to more than {MAX_YAML_NODES} YAML nodes (alias bomb?); refused",
            file=file,
        )
    try:
        return yaml.load(text, Loader=loader)
    except (yaml.YAMLError, RecursionError) as exc:
        raise ScenarioError(f"not valid YAML: {str(exc).splitlines()[0]}", file=file) from None


def _is_union_tag(part: Any) -> bool:
    """pydantic names union branches in error locations; they mean nothing to a user."""
    if not isinstance(part, str):
        return False
    if any(c in part for c in "[](),-='"):
        return True
    return part in {"float", "int", "str", "bool"} or part in {c.__name__ for c in _all_models()}


def _all_models() -> list[type]:
    out, todo = [], [_Model]
    while todo:
        c = todo.pop()
        out.append(c)
        todo.extend(c.__subclasses__())
    return out


def _models_in(annotation) -> list[type[BaseModel]]:
    """The pydantic models an annotation can hold (through Optional, list, dict, unions)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    out: list[type[BaseModel]] = []
    for arg in typing.get_args(annotation):
        out += _models_in(arg)
    return out


def _did_you_mean(loc: tuple) -> str:
    """`` (did you mean 'x'?)`` for an unknown key at ``loc``: the closest key its section allows."""
    models: list[type[BaseModel]] = [Scenario]
    for step in loc[:-1]:
        if isinstance(step, int):
            continue
        nxt: list[type[BaseModel]] = []
        for m in models:
            for name, f in m.model_fields.items():
                if step in (name, f.alias):
                    nxt += _models_in(f.annotation)
        models = nxt
    keys = sorted({f.alias or name for m in models for name, f in m.model_fields.items()})
    close = difflib.get_close_matches(str(loc[-1]), keys, n=2, cutoff=0.6) if loc else []
    return f" (did you mean {' or '.join(repr(k) for k in close)}?)" if close else ""


def _pydantic_error(exc: ValidationError, file: str, data: Any = None) -> ScenarioError:
    """The first problem of a validation error as one line; ``data`` (the document) lets it name the
    node or section of an error inside ``network.nodes.N`` / ``network.edges.N`` (:func:`_element_hint`)."""
    errors = exc.errors(include_url=False)

    def field_loc(err) -> tuple:
        return tuple(p for p in err["loc"] if not _is_union_tag(p))

    def union_parent(err) -> tuple:
        loc = []
        for p in err["loc"]:
            if _is_union_tag(p):
                break
            loc.append(p)
        return tuple(loc)

    # among the branches of a union, the deepest error is the one the author meant
    first_parent = union_parent(errors[0])
    branch = [e for e in errors if union_parent(e) == first_parent]
    err = max(branch, key=lambda e: len(e["loc"]))
    msg = err["msg"]
    if err["type"] == "extra_forbidden":
        msg = "unknown key" + _did_you_mean(field_loc(err))
    elif err["type"] == "missing":
        msg = "required key is missing"
    elif err["type"] == "value_error":
        msg = msg.removeprefix("Value error, ")
    elif err["type"] in ("model_type", "model_attributes_type", "dict_type"):  # a value where settings belong
        got = err.get("input")
        msg = (f"must be a mapping of settings (`key: value` lines under it), not {got!r}"
               if not isinstance(got, dict) else msg)
    msg += _element_hint(data, field_loc(err))
    others = list(dict.fromkeys(union_parent(e) for e in errors if union_parent(e) != first_parent))
    if others:  # named by their fields, so that a second fix needs no second run to find it
        shown = ", ".join(format_path(o) for o in others[:3]) + (", ..." if len(others) > 3 else "")
        msg += f" (and {len(others)} more problem{'s' if len(others) > 1 else ''}: at {shown})"
    return ScenarioError(msg, path=field_loc(err), file=file)


def _element_hint(data: Any, path: tuple) -> str:
    """`` (node 'D3')`` or `` (section a-b)`` for an error inside ``network.nodes.N`` or ``network.edges.N``
    whose entry names itself, so the author need not count the list; else ''."""
    if len(path) < 3 or path[0] != "network" or path[1] not in ("nodes", "edges") or not isinstance(path[2], int):
        return ""
    try:
        entry = data["network"][path[1]][path[2]]
    except (KeyError, IndexError, TypeError):
        return ""
    if not isinstance(entry, Mapping):
        return ""
    if path[1] == "nodes":
        nid = entry.get("id")
        return f" (node {nid!r})" if isinstance(nid, (str, int)) and not isinstance(nid, bool) else ""
    a, b = entry.get("from"), entry.get("to")
    if isinstance(entry.get("id"), str):
        return f" (section {entry['id']})"
    return f" (section {a}-{b})" if isinstance(a, (str, int)) and isinstance(b, (str, int)) else ""


def parse_scenario(data: Any, file: str = "<scenario>") -> Scenario:
    """Validate a decoded document (a mapping) into a :class:`Scenario`.

    Raises
    ------
    ScenarioError
        With the field path of the first problem.
    """
    if not isinstance(data, Mapping):
        kind = type(data).__name__
        raise ScenarioError(f"a scenario must be a YAML mapping, not a {kind}", file=file)
    try:
        scenario = Scenario.model_validate(data)
    except ValidationError as exc:
        raise _pydantic_error(exc, file, data) from None
    except RecursionError:
        raise ScenarioError("the document is nested too deeply", file=file) from None
    try:
        _cross_check(scenario)
    except ScenarioError as exc:
        exc.file = file
        if "(section " not in exc.message and "(node " not in exc.message:
            exc.message += _element_hint(data, exc.path)
        raise
    return scenario


def as_scenario(obj: Any, where: str) -> Scenario:
    """A :class:`Scenario` from ``obj``: itself, or the scenario file at a path (:func:`load_scenario`).
    Anything else is a ``TypeError`` naming ``where`` (the function or class asked) and what it got."""
    if isinstance(obj, Scenario):
        return obj
    if isinstance(obj, (str, os.PathLike)):
        return load_scenario(obj)
    raise TypeError(f"{where} takes a Scenario (robotraffic.load_scenario(path)) or the path of a scenario file, "
                    f"not {type(obj).__name__}")


def load_scenario(path: str | os.PathLike[str]) -> Scenario:
    """Read, validate and cross-check a scenario file.

    Parameters
    ----------
    path : path-like
        A YAML scenario file (DESIGN §2).

    Returns
    -------
    Scenario
        Frozen, validated models.

    Raises
    ------
    ScenarioError
        One line naming the file, the field path and what is wrong.
    """
    file = str(path)
    p = Path(path)
    try:
        size = p.stat().st_size
        if p.is_dir():
            raise ScenarioError("is a directory, not a scenario file", file=file)
        if size > MAX_FILE_BYTES:
            raise ScenarioError(f"file is {size} bytes; scenario files are limited to {MAX_FILE_BYTES}", file=file)
        raw = p.read_bytes()
    except FileNotFoundError:
        raise ScenarioError("no such file", file=file) from None
    except PermissionError:
        raise ScenarioError("permission denied", file=file) from None
    except OSError as exc:
        raise ScenarioError(f"cannot read: {exc.strerror or exc}", file=file) from None
    if b"\x00" in raw:
        raise ScenarioError("binary data, not a YAML text file", file=file)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"not UTF-8 text (byte {exc.start})", file=file) from None
    return parse_scenario(_read_document(text, file), file=file)


# --------------------------------------------------------------------------- cross-checks


def _cross_check(sc: Scenario) -> None:
    """Checks that span fields: references, duplicates, geometry, reachability."""
    net = sc.network
    nodes: dict[str, Node] = {}
    for i, n in enumerate(net.nodes):
        if n.id in nodes:
            raise ScenarioError(f"duplicate node id {n.id!r}", ("network", "nodes", i, "id"))
        nodes[n.id] = n
    section_ids: dict[str, int] = {}
    pairs: dict[tuple[str, str], int] = {}
    for i, e in enumerate(net.edges):
        for key, ref in (("from", e.from_), ("to", e.to)):
            if ref not in nodes:
                raise ScenarioError(f"unknown node {ref!r}", ("network", "edges", i, key))
        if e.from_ == e.to:
            raise ScenarioError(f"self-loop at node {e.from_!r}", ("network", "edges", i))
        sid = e.section_id
        if sid in section_ids:
            raise ScenarioError(
                f"duplicate section id {sid!r} (also network.edges.{section_ids[sid]})",
                ("network", "edges", i, "id" if e.id is not None else "from"),
            )
        section_ids[sid] = i
        arcs = [(e.from_, e.to)] if e.oneway else [(e.from_, e.to), (e.to, e.from_)]
        for arc in arcs:
            if arc in pairs:
                raise ScenarioError(
                    f"a second road section from {arc[0]!r} to {arc[1]!r} (first: network.edges.{pairs[arc]});"
                    " give parallel lanes as `lanes` on one section",
                    ("network", "edges", i),
                )
        for arc in arcs:
            pairs[arc] = i
        if e.length is None:
            a, b = nodes[e.from_], nodes[e.to]
            if math.hypot(a.x - b.x, a.y - b.y) <= 0:
                raise ScenarioError(
                    f"nodes {e.from_!r} and {e.to!r} share a position, so the default length is 0; give a length",
                    ("network", "edges", i, "length"),
                )
        if e.oneway and e.single_lane:
            raise ScenarioError("a oneway section cannot also be single_lane", ("network", "edges", i, "single_lane"))
        if e.oneway and isinstance(e.weight, DirectedWeight):
            raise ScenarioError(
                "a oneway section has no backward weight; give a single number",
                ("network", "edges", i, "weight"),
            )
    lm_ids: set[str] = set()
    for i, lm in enumerate(net.landmarks):
        if lm.id in lm_ids:
            raise ScenarioError(f"duplicate landmark id {lm.id!r}", ("network", "landmarks", i, "id"))
        lm_ids.add(lm.id)
    for i, d in enumerate(sc.demand):
        for key, ref in (("from", d.from_), ("to", d.to)):
            if ref not in nodes:
                raise ScenarioError(f"unknown node {ref!r}", ("demand", i, key))
            if nodes[ref].kind != "dock":
                raise ScenarioError(
                    f"node {ref!r} is a {nodes[ref].kind}, demand runs between docks", ("demand", i, key)
                )
        if d.from_ == d.to:
            raise ScenarioError(f"origin and destination are both {d.from_!r}", ("demand", i))
    if sc.demand and sum(d.share for d in sc.demand) <= 0:
        raise ScenarioError("shares sum to 0; at least one share must be positive", ("demand",))
    if not sc.demand and sum(1 for n in net.nodes if n.kind == "dock") < 2:
        raise ScenarioError("no demand given and fewer than two docks to spread it over", ("demand",))
    fleet = sc.simulation.fleet
    if isinstance(fleet.start, list):
        for i, ref in enumerate(fleet.start):
            if ref not in nodes:
                raise ScenarioError(f"unknown node {ref!r}", ("simulation", "fleet", "start", i))
    if sc.simulation.mode == "fleet":
        if isinstance(fleet.start, list) and fleet.start:
            count: dict[str, int] = {}
            for i in range(fleet.robots):  # robot i starts at start[i mod len(start)]
                ref = fleet.start[i % len(fleet.start)]
                count[ref] = count.get(ref, 0) + 1
            for j, ref in enumerate(fleet.start):
                cap = nodes[ref].effective_capacity
                if cap is not None and count.get(ref, 0) > cap:
                    raise ScenarioError(
                        f"puts {count[ref]} of the {fleet.robots} robots at {ref!r} (robot i starts at "
                        f"start[i mod {len(fleet.start)}]), which has room for {cap}",
                        ("simulation", "fleet", "start", j),
                    )
        elif fleet.start == "spread":
            room = [n.effective_capacity for n in net.nodes if n.kind == "dock"]
            if None not in room and sum(room) < fleet.robots:
                raise ScenarioError(
                    f"{fleet.robots} robots, but the docks have room for {sum(room)} (start: spread puts them on docks)",
                    ("simulation", "fleet", "robots"),
                )
    if sc.simulation.trips is None and sc.simulation.warmup >= (sc.simulation.effective_duration or math.inf):
        raise ScenarioError("warmup must be shorter than duration", ("simulation", "warmup"))
    if sc.localization is not None:
        seen: set[str] = set()
        for i, p in enumerate(sc.localization.paths):
            if p.id in seen:
                raise ScenarioError(f"duplicate path id {p.id!r}", ("localization", "paths", i, "id"))
            seen.add(p.id)
            _check_path(p, i, nodes, pairs)
    _check_reachability(sc)


def _check_path(p: PathSpec, i: int, nodes: dict[str, Node], arcs: dict[tuple[str, str], int]) -> None:
    """A path study gives exactly one of control_points and nodes; a nodes path drives existing
    road sections in their direction, and each corner arc fits half the shorter adjacent section."""
    loc = ("localization", "paths", i)
    if (p.control_points is None) == (p.nodes is None):
        raise ScenarioError(
            "give exactly one of control_points (a spline) and nodes (the road through these node ids)"
            + (", not both" if p.nodes is not None else ""), loc)
    if p.nodes is None:
        cps = [tuple(pt) for pt in p.control_points]
        distinct = [pt for j, pt in enumerate(cps) if j == 0 or pt != cps[j - 1]]
        if len(distinct) < 2:
            raise ScenarioError("a spline needs at least two distinct control points (these all lie at "
                                f"{list(cps[0])})", (*loc, "control_points"))
        return
    for j, ref in enumerate(p.nodes):
        if ref not in nodes:
            raise ScenarioError(f"unknown node {ref!r}", (*loc, "nodes", j))
    for j, (a, b) in enumerate(zip(p.nodes, p.nodes[1:])):
        if (a, b) not in arcs:
            raise ScenarioError(f"no road section from {a!r} to {b!r} (in that direction)", (*loc, "nodes", j + 1))
    xy = [(nodes[n].x, nodes[n].y) for n in p.nodes]
    for j in range(1, len(xy) - 1):
        (x0, y0), (x1, y1), (x2, y2) = xy[j - 1], xy[j], xy[j + 1]
        l1, l2 = math.hypot(x1 - x0, y1 - y0), math.hypot(x2 - x1, y2 - y1)
        if l1 <= 0 or l2 <= 0:
            raise ScenarioError(f"nodes {p.nodes[j - 1 if l1 <= 0 else j]!r} and {p.nodes[j if l1 <= 0 else j + 1]!r}"
                                " share a position; a path needs a direction between them", (*loc, "nodes", j))
        cos = ((x1 - x0) * (x2 - x1) + (y1 - y0) * (y2 - y1)) / (l1 * l2)
        theta = math.acos(max(-1.0, min(1.0, cos)))
        if theta > math.pi - 1e-9:
            raise ScenarioError(f"the path turns back at node {p.nodes[j]!r}; a path study cannot reverse",
                                (*loc, "nodes", j))
        need = p.corner_radius * math.tan(theta / 2)
        room = min(l1, l2) / 2
        if need > room + 1e-9:
            raise ScenarioError(
                f"the corner arc at node {p.nodes[j]!r} ({math.degrees(theta):.0f}° turn) starts {need:.3g} m before "
                f"the node, more than half the shorter adjacent section ({room:.3g} m); use corner_radius at most "
                f"{room / math.tan(theta / 2):.3g}", (*loc, "corner_radius"))


def _reach(succ: dict[str, list[str]], node: str) -> set[str]:
    """Nodes reachable from ``node`` (itself included): breadth-first over ``succ``."""
    seen = {node}
    frontier = [node]
    while frontier:
        nxt = []
        for u in frontier:
            for v in succ.get(u, ()):
                if v not in seen:
                    seen.add(v)
                    nxt.append(v)
        frontier = nxt
    return seen


def _check_reachability(sc: Scenario) -> None:
    # plain breadth-first search (importing networkx for it cost every command ≈ 0.2 s)
    succ: dict[str, list[str]] = {n.id: [] for n in sc.network.nodes}
    for e in sc.network.edges:
        succ.setdefault(e.from_, []).append(e.to)
        if not e.oneway:
            succ.setdefault(e.to, []).append(e.from_)
    reach: dict[str, set[str]] = {}

    def reachable(a: str) -> set[str]:
        if a not in reach:
            reach[a] = _reach(succ, a)
        return reach[a]

    demand = sc.demand or []
    for i, d in enumerate(demand):
        if d.to not in reachable(d.from_):
            raise ScenarioError(f"{d.to!r} cannot be reached from {d.from_!r}", ("demand", i))
    if not demand:
        for a, b, _ in sc.od_pairs():
            if b not in reachable(a):
                raise ScenarioError(
                    f"no demand given, and dock {b!r} cannot be reached from dock {a!r}; give a demand list",
                    ("demand",),
                )
    if sc.simulation.mode == "fleet":
        _check_empty_trips(sc, reachable)


def _check_empty_trips(sc: Scenario, reachable) -> None:
    """Fleet mode: a robot drives empty from wherever it may stand to any origin of the demand.

    A robot stands at a start place (``start: spread``: every dock) or at a destination of the
    demand after a task; every origin must be reachable from each of them. ``reachable(node)``
    is the set of nodes reachable from ``node``, itself included.
    """
    pairs = sc.od_pairs()
    origins = list(dict.fromkeys(a for a, _, _ in pairs))
    places: dict[str, tuple[str, tuple]] = {}  # node -> (why a robot may stand there, field path)
    start = sc.simulation.fleet.start
    if start == "spread":
        for n in sc.network.nodes:
            if n.kind == "dock":
                places.setdefault(n.id, ("a start place (start: spread puts robots on every dock)",
                                         ("simulation", "fleet", "start")))
    else:
        for i, ref in enumerate(start):
            places.setdefault(ref, ("a start place", ("simulation", "fleet", "start", i)))
    if sc.demand:
        for i, d in enumerate(sc.demand):
            if d.share > 0:
                places.setdefault(d.to, ("a destination of the demand", ("demand", i, "to")))
    else:
        for _, b, _ in pairs:
            places.setdefault(b, ("a destination of the demand", ("demand",)))
    for node, (why, loc) in places.items():
        reach = reachable(node)
        for o in origins:
            if o not in reach:
                raise ScenarioError(
                    f"a robot at {node!r} ({why}) could be sent empty to the origin {o!r}, "
                    f"which cannot be reached from {node!r}; connect them or change the demand",
                    loc,
                )


def scenario_schema() -> dict[str, Any]:
    """JSON Schema of the scenario format (by alias: ``from``, not ``from_``)."""
    schema = Scenario.model_json_schema(by_alias=True)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "robotraffic scenario"
    return schema


def load_overlay(scenario: Scenario, path: str | os.PathLike[str],
                 file: str = "<scenario>") -> tuple[Scenario, dict[str, float]]:
    """Read a speed-limit overlay file ``{speed_limits: {section_id: m/s}}`` once and apply it: the
    capped scenario and the overlay's caps {section id: m/s} as given (what ``run --overlay`` reports).

    Each listed section gets speed_limit = min(its own limit, the overlay's value).
    """
    ofile = str(path)
    p = Path(path)
    try:
        text = p.read_bytes().decode("utf-8")
    except FileNotFoundError:
        raise ScenarioError("no such file", file=ofile) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"cannot read: {exc}", file=ofile) from None
    data = _read_document(text, ofile, "an overlay is a mapping with the one key speed_limits: {section: m/s}")
    if not isinstance(data, Mapping) or set(data) != {"speed_limits"} or not isinstance(data["speed_limits"], Mapping):
        raise ScenarioError("an overlay is a mapping with the one key speed_limits: {section: m/s}", file=ofile)
    doc = scenario.model_dump(by_alias=True, exclude_none=True)
    by_id = {Edge.model_validate(e).section_id: e for e in doc["network"]["edges"]}
    caps: dict[str, float] = {}
    for sid, v in data["speed_limits"].items():
        if str(sid) not in by_id:
            raise ScenarioError(f"unknown section {sid!r} in {file}", ("speed_limits", str(sid)), file=ofile)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise ScenarioError("must be a positive number of m/s", ("speed_limits", str(sid)), file=ofile)
        caps[str(sid)] = float(v)
        e = by_id[str(sid)]
        e["speed_limit"] = min(float(v), e.get("speed_limit", math.inf))
    return parse_scenario(doc, file=file), caps


def apply_overlay(scenario: Scenario, path: str | os.PathLike[str], file: str = "<scenario>") -> Scenario:
    """Apply a speed-limit overlay file ``{speed_limits: {section_id: m/s}}`` to a scenario
    (:func:`load_overlay` without its caps)."""
    return load_overlay(scenario, path, file)[0]
