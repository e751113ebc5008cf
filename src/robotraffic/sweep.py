"""Replications and parameter sweeps, locally or on a Dask cluster.

A sweep is the full factorial grid of ``--set KEY=V1,V2,...`` values (dotted keys into the
scenario, each point validated like the file itself) times ``replications``. Replication r of
every point uses the random streams of replication r of the scenario seed
(``SeedSequence(seed)``, see :func:`robotraffic.sim.simulation_seeds`): results depend neither
on the order of the runs, nor on the number of workers, nor on the executor — and points are
compared under common random numbers.

Each run is an independent task returning headline metrics; served tasks (loaded trips in fleet
mode, trips in open mode) are counted apart from empty repositioning trips. Per point the summary
counts the runs that froze (halted by a deadlock or a gridlock, or a gridlock seen: ``frozen_runs``)
and those halted by saturation (open mode, more than ``limits.max_waiting`` trips in the system:
``saturated_runs``; ``halt_reason`` in sweep.csv says which) and gives the mean,
the standard deviation and a 95 % interval of the mean of every metric. Every metric is
non-negative (counts, rates, times, probabilities), so the interval is the Student-t interval
on the log scale (delta method, :func:`positive_interval`):
x̄ · exp(± t_{0.975, n−1} · s / (x̄ √n)), which never leaves (0, ∞) and is not clipped; it is
[0, 0] when every replication gave 0. A single replication gets a batch-means interval for the
waits instead (20 batches of the trip sequence, the same log-scale interval over the batch means). Warm-up: the scenario's fixed ``warmup``, or MSER-5 (White 1997): the
truncation d of the sequence of batch means of 5 minimising
MSER(d) = Σ_{i>d} (Y_i − Ȳ_d)² / (n − d)², searched over the first half.
"""

from __future__ import annotations

import itertools
import math
import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
import yaml
from pydantic import ValidationError
from scipy import stats

from .errors import ScenarioError
from .scenario import Scenario, _pydantic_error, parse_scenario

__all__ = [
    "sweep", "parse_set", "parse_grid", "apply_settings", "sorted_values", "grid_points", "expand_grid", "run_point", "summarise", "t_interval", "positive_interval", "INTERVAL_METHOD", "mser5", "batch_means_interval",
    "SweepResult", "METRICS", "FLEET_KEY", "FLEET_SIZE_COLUMNS", "fleet_size_table", "knee_and_collapse", "served_share",
]

METRICS = [
    "trips", "unfinished", "throughput_per_hour", "tasks_served", "tasks_per_hour", "mean_trip_time", "mean_wait",
    "p95_wait", "deadlocks", "halted", "gridlocks", "gridlock_time", "sigma_across_max", "p_violation",
    "tasks_offered", "growing", "measured_from",
]


NOT_TARGETS = {"measured_from": "the second the measured span starts (the warm-up, or MSER-5's cut)",
               "halted": "a 0/1 flag per run", "growing": "a 0/1 flag per run",
               "tasks_offered": "what the arrivals brought, not what the network did"}
"""Columns of sweep.csv that ``target_halfwidth`` does not take as its metric (a stranger's ``--metric
measured_from``, a constant, was accepted and 'reached')."""


_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def _scalar(text: str) -> Any:
    """A ``--set`` value as a YAML scalar, except that a number in exponent form without a dot (``5e-2``,
    which YAML 1.1 reads as a string) is the number it reads as.

    >>> _scalar("5e-2"), _scalar("0.05"), _scalar("7"), _scalar("true"), _scalar("abc")
    (0.05, 0.05, 7, True, 'abc')
    """
    try:
        v = yaml.safe_load(text)
    except yaml.YAMLError:  # a bracket, a quote left open, ...: not a scalar
        raise ScenarioError(f"{text!r} is not a value: give plain values separated by commas, KEY=V1,V2 "
                            "(no brackets or quotes)", ("--set",)) from None
    if isinstance(v, (list, dict)):
        raise ScenarioError(f"{text!r} is not a single value: give plain values separated by commas, KEY=V1,V2 "
                            "(no brackets)", ("--set",))
    if isinstance(v, str) and _NUMBER.fullmatch(v.strip()):
        return float(v)
    return v


def parse_set(text: str) -> tuple[str, list[Any]]:
    """``KEY=V1,V2`` → (key, [values]); values are read as YAML scalars (numbers, booleans, strings)."""
    if "=" not in text:
        raise ScenarioError("expected KEY=V1,V2,... (no '=')", (f"--set {text}",))
    key, _, vals = text.partition("=")
    key = key.strip()
    if not key or not vals.strip():
        raise ScenarioError("expected KEY=V1,V2,... (" + ("no key" if not key else "no value") + ")",
                            (f"--set {text}",))
    if any(not v.strip() for v in vals.split(",")):
        raise ScenarioError(f"an empty value between commas in {vals.strip()!r}: give KEY=V1,V2,...", (f"--set {key}",))
    try:
        values = [_scalar(v.strip()) for v in vals.split(",")]
    except ScenarioError as exc:
        raise ScenarioError(exc.message, (f"--set {key}",)) from None
    seen: list[Any] = []
    for v in values:
        if any(v == w and (type(v) is type(w) or _is_number(v) and _is_number(w)) for w in seen):  # 1 and 1.0 too
            raise ScenarioError(f"{_show(v)} is given twice (a sweep point is run once; add replications instead)",
                                file=f"--set {key}={vals.strip()}")
        seen.append(v)
    return key, values


def parse_grid(texts: list[str]) -> dict[str, list[Any]]:
    """The grid of repeated ``--set KEY=V1,V2`` options (:func:`parse_set`); a key set twice is an error."""
    grid: dict[str, list[Any]] = {}
    for text in texts:
        key, values = parse_set(text)
        if key in grid:
            raise ScenarioError("the key is set by two --set options; give its values in one", file=f"--set {key}")
        grid[key] = values
    return grid


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _show(v: Any) -> str:
    """A --set value as the user typed it (YAML scalars: ``true``, ``0.05``, ``abc``)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    return "null" if v is None else str(v)


def setting_words(value: Any) -> str:
    """A scenario's value as a ``--set`` would give it: ``0.1``, ``144000`` (not ``144000.0``), ``true``; ``not
    given`` for None."""
    if value is None:
        return "not given"
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return _show(value)


def was_words(was: Any, value: Any) -> str:
    """What a ``--set`` changed, in words beside its value: ``the file: 0.02``, or ``as in the file`` where the
    file already gave that value (``check``'s line and the reports' ``Changed on the command line``)."""
    return "as in the file" if setting_words(was) == setting_words(value) else f"the file: {setting_words(was)}"


def _grid_words(via: str, key: str, value: Any) -> str:
    """A grid value as its caller gave it: ``--set KEY=VALUE`` on the command line, ``grid['KEY'] = VALUE`` in
    the Python API (whose user typed no ``--set``)."""
    if via == "--set":
        return f"--set {key}={_show(value)}"
    return f"grid[{key!r}] = {value!r}"


def _set_error(exc: ScenarioError, key: str, value: Any, via: str = "--set") -> ScenarioError:
    """``--set KEY=VALUE: must be ...``: a value the scenario refuses, named as typed, not as the file's field."""
    msg = exc.message
    for was, now in (("Input should be ", "must be "), ("Value error, ", "")):
        if msg.startswith(was):
            msg = now + msg[len(was):]
    # a key the scenario does not know is wrong whatever its values: named without them
    words = (f"--set {key}" if via == "--set" else f"grid[{key!r}]") if msg.startswith("unknown key") else \
        _grid_words(via, key, value)
    named = exc.file and exc.file != "<scenario>"  # the Python API's scenario object has no file
    return ScenarioError(msg, file=f"{exc.file}: {words}" if named else words)


def sorted_values(values) -> list[Any]:
    """Grid values in order: numbers as numbers (1, 2, 4, 12, 16), then everything else as text.

    >>> sorted_values([16, 2, 1, 12, 4])
    [1, 2, 4, 12, 16]
    >>> sorted_values(["b", 0.5, "a", 3])
    [0.5, 3, 'a', 'b']
    """
    def key(v):
        if isinstance(v, np.generic):
            v = v.item()
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            return (0, float(v), "")
        return (1, 0.0, str(v))

    return sorted(values, key=key)


def _item(items: list, part: str, key: str, where: str) -> int:
    """The index in a list of the scenario (nodes, sections, landmarks, paths, ...) that ``part`` names: a list
    index, or an item's ``id`` (a section without one by its default id, ``from-to``)."""
    try:
        i = int(part)
    except ValueError:
        for j, item in enumerate(items):
            if isinstance(item, dict) and (item.get("id") == part or (
                    item.get("id") is None and f"{item.get('from')}-{item.get('to')}" == part)):
                return j
        raise ScenarioError(f"{where} has no item with id {part!r} (give an id or a list index, "
                            f"0 to {len(items) - 1})", tuple(key.split("."))) from None
    if not -len(items) <= i < len(items):
        raise ScenarioError(f"{where} has {len(items)} items, no index {i}", tuple(key.split(".")))
    return i


def _apply(doc: dict, key: str, value: Any) -> None:
    """Set the dotted ``key`` of a scenario document to ``value``; list items by index or id
    (``network.edges.C1-C2.lanes``)."""
    parts = key.split(".")
    node = doc
    for i, part in enumerate(parts[:-1]):
        if isinstance(node, list):
            node = node[_item(node, part, key, ".".join(parts[:i]))]
            continue
        if node.get(part) is None:
            node[part] = {}
        node = node[part]
        if not isinstance(node, (dict, list)):
            raise ScenarioError(f"{'.'.join(parts[: i + 1])} is not a mapping, so it has no key {parts[i + 1]!r}",
                                tuple(parts))
    last = parts[-1]
    if isinstance(node, list):
        node[_item(node, last, key, ".".join(parts[:-1]))] = value
    else:
        if isinstance(node.get(last), dict) and not isinstance(value, dict):
            first = next(iter(node[last]), "KEY")
            raise ScenarioError(f"cannot set it to {value!r}: {key} is a section of settings, not one value; set one "
                                f"of its keys (such as {key}.{first}=...)", tuple(parts))
        node[last] = value


def _served_share() -> float:
    from .report.sim_tables import SERVED_SHARE

    return SERVED_SHARE


def _set(doc: dict, key: str, value: Any) -> None:
    """:func:`_apply`, a slip of the key's shape (an index into a mapping, ...) a :class:`ScenarioError`."""
    try:
        _apply(doc, key, value)
    except ScenarioError:
        raise
    except (IndexError, ValueError, TypeError) as exc:
        raise ScenarioError(f"cannot set {key}={value!r}: {exc}", tuple(key.split("."))) from None


def grid_points(grid: dict[str, list[Any]]) -> list[dict[str, Any]]:
    """The factorial grid's points, ``{key: value}`` each, numbered as the sweep numbers them (``point`` in
    sweep.csv): the product of the values in the order given, the last key fastest."""
    keys = list(grid)
    return [dict(zip(keys, values)) for values in itertools.product(*(grid[k] for k in keys))]


def expand_grid(scenario: Scenario, grid: dict[str, list[Any]], file: str = "<scenario>",
                via: str = "--set") -> list[tuple[dict, dict]]:
    """Every point of the factorial grid as (parameters, validated scenario document).

    ``via``: how an error names a refused value — ``"--set"`` (the command line, ``--set KEY=VALUE``) or
    ``"grid"`` (the Python API, ``grid['KEY'] = VALUE``)."""
    base = scenario.model_dump(by_alias=True, exclude_none=True)
    keys = list(grid)
    if "simulation.replications" in keys:  # every point runs the sweep's replications: the value would be ignored
        raise ScenarioError("cannot be swept: every point runs the sweep's replications (the command's "
                            "--replications, the API's replications=); give those instead",
                            ("simulation", "replications"))
    # each value alone first, by the field's own type and bounds, so a refused value is named
    # (``--set simulation.arrival_rate=-0.1: must be greater than 0``); checks across fields (warm-up
    # against duration, ...) depend on the other swept values and are left to the points below
    _refuse_same_setting(base, keys, via)
    for k in keys:
        for v in grid[k]:
            _check_value(base, k, v, file, via)
    points = []
    for params in grid_points(grid):
        doc = yaml.safe_load(yaml.safe_dump(base))  # a deep copy in plain types
        for k, v in params.items():
            _set(doc, k, v)
        try:
            parse_scenario(doc, file=file)  # validate now: a bad value is bad input, not a failed run
        except ScenarioError as exc:  # each value passed alone: the combination is refused
            exc.message += (" (with --set " + ", ".join(f"{k}={_show(v)}" for k, v in params.items()) if via == "--set"
                            else " (with " + ", ".join(_grid_words(via, k, v) for k, v in params.items())) + ")"
            raise
        points.append((params, doc))
    return points


def _check_value(base: dict, key: str, value: Any, file: str, via: str) -> None:
    """``key`` set to ``value`` alone in the scenario document ``base`` (not changed): a value its field refuses
    is a :class:`ScenarioError` naming it as typed (:func:`_set_error`); a refusal elsewhere (a check across
    fields) is left to the caller's validation of the whole."""
    path = tuple(key.split("."))
    doc = yaml.safe_load(yaml.safe_dump(base))
    _set(doc, key, value)
    try:
        Scenario.model_validate(doc)
    except ValidationError as exc:
        err = _pydantic_error(exc, file)
        if tuple(str(p) for p in err.path[: len(path)]) == path:
            raise _set_error(err, key, value, via) from None


def canonical_key(doc: dict, key: str) -> str:
    """``key`` with every list item named by its index (``network.edges.K4.lanes`` → ``network.edges.3.lanes``;
    a negative index counted from the front), so that two spellings of one setting compare equal; a part that
    names no item is left as written (setting it is the error)."""
    parts = key.split(".")
    node: Any = doc
    out = []
    for part in parts:
        if isinstance(node, list):
            try:
                i = _item(node, part, key, key)
            except ScenarioError:
                return ".".join(out + parts[len(out):])
            i = i % len(node)
            out.append(str(i))
            node = node[i]
        else:
            out.append(part)
            node = node.get(part) if isinstance(node, dict) else None
    return ".".join(out)


def _refuse_same_setting(base: dict, keys: list[str], via: str = "--set") -> None:
    """Two keys that name one setting (by an item's id and by its index, ``-1`` and the last index): a
    :class:`ScenarioError` — the grid would run the second over the first, and a report name both."""
    seen: dict[str, str] = {}
    for k in keys:
        c = canonical_key(base, k)
        if c in seen:
            words = f"--set {k}" if via == "--set" else f"grid[{k!r}]"
            raise ScenarioError(f"the same setting as {seen[c]} ({c}); give it once", file=words)
        seen[c] = k


def _lookup(doc: dict, key: str) -> Any:
    """The value at the dotted ``key`` of a scenario document (list items by index or id, as :func:`_apply`), or
    None where the document does not give it."""
    node: Any = doc
    for part in key.split("."):
        if isinstance(node, list):
            try:
                node = node[_item(node, part, key, key)]
            except ScenarioError:
                return None
        elif isinstance(node, dict):
            node = node.get(part)
        else:
            return None
        if node is None:
            return None
    return node


def apply_settings(scenario: Scenario, settings: dict[str, Any],
                   file: str = "<scenario>") -> tuple[Scenario, list[tuple[str, Any, Any]]]:
    """The scenario with each dotted key of ``settings`` set to its value — one value each, the ``--set
    KEY=VALUE`` of ``run``, ``loads``, ``uncertainty`` and ``check`` — validated like the file (a refused value
    named as typed, ``FILE: --set KEY=VALUE: must be ...``).

    Returns the new scenario and, per key in the order given, (key, the scenario's value before, or None where
    it gave none, the value set)."""
    from .scenario import parse_scenario

    base = scenario.model_dump(by_alias=True, exclude_none=True)
    _refuse_same_setting(base, list(settings))
    for k, v in settings.items():
        _check_value(base, k, v, file, "--set")
    doc = yaml.safe_load(yaml.safe_dump(base))
    changes = []
    for k, v in settings.items():
        was = _lookup(doc, k)
        _set(doc, k, v)
        changes.append((k, was, v))
    try:
        new = parse_scenario(doc, file=file)
    except ScenarioError as exc:  # each value passed alone: the combination is refused
        exc.message += " (with --set " + ", ".join(f"{k}={_show(v)}" for k, v in settings.items()) + ")"
        raise
    return new, changes


def mser5(values: np.ndarray) -> int:
    """MSER-5 truncation point (number of leading observations to delete)."""
    y = np.asarray(values, dtype=float)
    nb = len(y) // 5
    if nb < 4:
        return 0
    b = y[: nb * 5].reshape(nb, 5).mean(axis=1)
    best_d, best = 0, math.inf
    for d in range(nb // 2):
        tail = b[d:]
        score = float(((tail - tail.mean()) ** 2).sum()) / (len(tail) ** 2)
        if score < best:
            best, best_d = score, d
    return best_d * 5


def batch_means_interval(values: np.ndarray, batches: int = 20, level: float = 0.95) -> tuple[float, float]:
    """Batch-means confidence interval of the mean of a (correlated) non-negative sequence
    (:func:`positive_interval` over the batch means)."""
    y = np.asarray(values, dtype=float)
    if len(y) < 2 * batches:
        return math.nan, math.nan
    means = np.array([b.mean() for b in np.array_split(y, batches)])
    return positive_interval(means, level)


INTERVAL_METHOD = (
    "95 % intervals of the mean over replications are Student-t intervals on the log scale (delta method): "
    "x̄ · exp(± t(0.975, n−1) · s / (x̄ √n)). Every metric is non-negative, and these intervals stay within "
    "(0, ∞) without clipping; [0, 0] when every replication gave 0. For skewed metrics (waits, deadlock "
    "counts) with few replications the coverage is somewhat below 95 % (about 93 % for exponential data, "
    "n = 10); a single replication gets a batch-means interval of the waits (20 batches)."
)


def positive_interval(x: np.ndarray, level: float = 0.95) -> tuple[float, float]:
    """Interval of the mean of independent non-negative observations: the Student-t interval of
    log x̄ by the delta method, x̄ · exp(± t_{(1+level)/2, n−1} s / (x̄ √n)).

    It lies in (0, ∞) whenever x̄ > 0, is (0, 0) when every observation is 0, and falls back to
    :func:`t_interval` when an observation is negative (not a non-negative metric).

    >>> lo, hi = positive_interval(np.array([0.0, 0.0, 0.0, 5.0]))
    >>> 0 < lo < 1.25 < hi
    True
    """
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    n = len(x)
    if n < 2:
        return math.nan, math.nan
    if (x < 0).any():
        return t_interval(x, level)
    m = float(x.mean())
    if m == 0.0:
        return 0.0, 0.0
    h = stats.t.ppf(0.5 + level / 2, n - 1) * x.std(ddof=1) / (m * math.sqrt(n))
    return m * math.exp(-h), m * math.exp(h)


def t_interval(x: np.ndarray, level: float = 0.95) -> tuple[float, float]:
    """Student-t interval of the mean of independent observations."""
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    n = len(x)
    if n < 2:
        return math.nan, math.nan
    half = stats.t.ppf(0.5 + level / 2, n - 1) * x.std(ddof=1) / math.sqrt(n)
    return float(x.mean() - half), float(x.mean() + half)


def run_point(doc: dict, replication: int, warmup: str = "fixed", congestion: bool = False) -> dict[str, Any]:
    """One run (point document, replication index) → headline metrics. Top level: picklable.

    ``congestion``: also ``_congestion``, what the comparison of the load models needs
    (:mod:`robotraffic.congestion_error`: the run's counts; replication 0 adds the point's fixed point)."""
    from .network import RoadNetwork
    from .study import run_one

    sc = parse_scenario(doc)
    net = RoadNetwork(sc)
    t0 = time.perf_counter()
    res = run_one(sc, net, replication)
    cfg = sc.simulation
    trips = sorted(res.trips, key=lambda r: r[6])
    done = [r for r in trips if r[7] is not None]
    start = cfg.warmup
    if warmup == "mser5" and done:
        cut = mser5(np.array([r[9] for r in done]))
        start = max(start, done[cut][6]) if cut < len(done) else start
    kept = [r for r in done if r[6] >= start]
    # open mode: the origins that did not send out their trips (the summary names them where a point saturates)
    backlogs = res.dock_backlogs(_served_share(), start) if cfg.mode == "open" else []
    waits = np.array([r[9] for r in kept])
    durations = np.array([r[7] - r[6] for r in kept])
    # a run halted by a deadlock or gridlock serves nothing after it: its rates count the whole shift
    span = max(res.shift_span(start, cfg.effective_duration), 1e-12)
    lost = max(start + span - max(res.end_time, start), 0.0)  # seconds of the shift after such a halt
    # served = delivered in the measured span (reached the destination after `start`, whenever the trip
    # appeared): past saturation the origins serve the warm-up's trips first, and counting only the
    # trips that appeared after `start` would read as a collapse while the network still delivers
    delivered = res.delivered(start)
    tasks = sum(1 for r in delivered if r.kind != "empty")  # loaded trips (fleet mode), every trip (open mode)
    out: dict[str, Any] = {
        "trips": len(kept),
        "unfinished": sum(1 for r in trips if r[7] is None),
        "throughput_per_hour": 3600.0 * len(delivered) / span,
        "tasks_served": tasks,
        "tasks_per_hour": 3600.0 * tasks / span,
        "mean_trip_time": float(durations.mean()) if len(kept) else math.nan,
        "mean_wait": float(waits.mean()) if len(kept) else math.nan,
        "p95_wait": float(np.percentile(waits, 95)) if len(kept) else math.nan,
        "deadlocks": sum(1 for d in res.deadlocks if d.kind == "deadlock"),  # as run's summary: not the gridlocks
        "halted": int(res.halted),
        "halt_reason": res.halt_reason if res.halted else "",
        "gridlocks": res.gridlocks,
        "gridlock_time": res.gridlock_time,
        "sigma_across_max": math.nan,
        "p_violation": math.nan,
        # what arrived in the measured span: trips (open mode), tasks (fleet mode; with a backlog tasks
        # are drawn as robots free up, so nothing is offered in excess: empty)
        # — and after a freeze (the run halted) the tasks the arrival rate would still have brought
        "tasks_offered": (math.nan if cfg.mode == "fleet" and cfg.fleet.backlog
                          else sum(1 for a in res.arrivals if a[0] >= start) + cfg.arrival_rate * lost),
        # open mode: 1 when the trips in the system grew steadily (SimResult.growth) or an origin did not send
        # out its trips (SimResult.dock_backlogs: its queue grows while the others deliver), 0 else
        "growing": int(res.growth(start)[3] or bool(backlogs)) if cfg.mode == "open" else 0,
        # seconds: where the measured span starts (the scenario's warm-up, or MSER-5's cut when later)
        "measured_from": float(start),
        "_waits": waits,
        "_docks": [net.node_ids[o] for o, *_ in backlogs],
        "_seconds": time.perf_counter() - t0,
    }
    pe = res.position_errors
    if pe is not None:
        secs = [r for r in pe.rows if r[0] == "section" and r[2]]
        out["sigma_across_max"] = max((r[4] for r in secs), default=math.nan)
        pv = [(r[5], r[2]) for r in secs if not math.isnan(r[5])]
        out["p_violation"] = sum(v * n for v, n in pv) / sum(n for _, n in pv) if pv else math.nan
    if congestion:
        from .congestion_error import point_prediction, run_counts

        from .errors import BudgetExceeded

        pred = None
        if replication == 0:
            try:
                pred = point_prediction(sc, net)
            except BudgetExceeded as exc:  # the run stands; the point is not compared
                pred = f"the fixed point is out of reach of the limits: {exc}"
        out["_congestion"] = {"counts": run_counts(res), "prediction": pred}
    return out


@dataclass
class SweepResult:
    """``runs``: one row per run; ``summary``: one row per point; ``failures`` and ``timings``."""

    runs: pd.DataFrame
    summary: pd.DataFrame
    failures: pd.DataFrame
    timings: pd.DataFrame
    keys: list[str] = field(default_factory=list)
    interrupted: bool = False
    grid: dict = field(default_factory=dict)  # the swept keys -> their values, as given
    congestion_error: pd.DataFrame | None = None  # congestion_error.csv (arrival-rate sweeps, small networks)
    congestion_status: dict = field(default_factory=dict)  # point -> the fixed point's status
    # --target-halfwidth: {"metric", "halfwidth", "max_replications", "missed": [(point, replications, half-width)]}
    target: dict | None = None
    warmup: str = "fixed"  # "fixed" (the scenario's simulation.warmup) or "mser5" (cut per run, `measured_from`)
    # open mode: point -> {dock id: runs in which that origin did not send out its trips (SimResult.dock_backlogs)}
    docks: dict = field(default_factory=dict)


def halted_by_saturation(grp: pd.DataFrame) -> pd.Series:
    """Per run: True where it was halted by saturation (``halt_reason`` ``saturation``)."""
    if "halt_reason" not in grp:
        return pd.Series(False, index=grp.index)
    return (grp["halted"] > 0) & (grp["halt_reason"].fillna("").astype(str) == "saturation")


def summarise(runs: pd.DataFrame, keys: list[str], waits: dict[tuple[int, int], np.ndarray] | None = None,
              level: float = 0.95) -> pd.DataFrame:
    """Per point: n, runs that froze (halted by a deadlock or gridlock, or gridlocked), runs halted by
    saturation, mean, std and the log-scale interval (:func:`positive_interval`) of every metric (batch
    means of the waits when n = 1)."""
    rows = []
    for point, grp in runs.groupby("point", sort=True):
        saturated = halted_by_saturation(grp)
        frozen = int((((grp["halted"] > 0) & ~saturated) | (grp["gridlocks"] > 0)).sum())
        row: dict[str, Any] = {"point": point, **{k: grp[k].iloc[0] for k in keys}, "replications": len(grp),
                               "frozen_runs": frozen, "saturated_runs": int(saturated.sum())}
        for m in METRICS:
            x = grp[m].to_numpy(dtype=float)
            ok = x[~np.isnan(x)]
            row[f"{m}_mean"] = float(ok.mean()) if len(ok) else math.nan
            row[f"{m}_std"] = float(ok.std(ddof=1)) if len(ok) > 1 else math.nan
            lo, hi = positive_interval(ok, level)
            if len(ok) == 1 and m == "mean_wait" and waits is not None:
                rep = int(grp["replication"].to_numpy()[~np.isnan(x)][0])  # the run that has the value
                lo, hi = batch_means_interval(waits.get((int(point), rep), np.zeros(0)), level=level)
            row[f"{m}_ci_low"], row[f"{m}_ci_high"] = lo, hi
        rows.append(row)
    return pd.DataFrame(rows)


def _ignore_interrupts() -> None:
    """Worker processes leave Ctrl-C and SIGTERM to the parent, which stops the sweep cleanly."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


SCHEDULER_TIMEOUT = 10.0
"""Seconds to wait for the dask scheduler given by ``scheduler`` before giving up."""


def _executor_map(tasks, executor: str, workers: int, scheduler: str | None, on_done: Callable):
    """Run tasks (key, fn, args) and call on_done(key, result or exception) as they complete."""
    tasks = list(tasks)
    workers = max(1, min(workers, len(tasks)))  # no more processes than runs (--workers 100000 started them all)
    if executor == "dask":
        _dask_map(tasks, workers, scheduler, on_done)
        return
    if workers <= 1:
        for key, fn, args in tasks:
            try:
                res = fn(*args)
            except Exception as exc:  # noqa: BLE001
                res = exc
            on_done(key, res)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed

    pool = ProcessPoolExecutor(max_workers=workers, initializer=_ignore_interrupts)
    try:
        futures = {pool.submit(fn, *args): key for key, fn, args in tasks}
        for fut in as_completed(futures):
            key = futures[fut]
            try:
                res = fut.result()
            except Exception as exc:  # noqa: BLE001
                res = exc
            on_done(key, res)
    except KeyboardInterrupt:
        _stop_workers(pool)
        raise
    pool.shutdown(wait=True)


def _dask_map(tasks, workers: int, scheduler: str | None, on_done: Callable) -> None:
    """:func:`_executor_map` on a dask cluster: the scheduler given, or a LocalCluster of ``workers`` processes.

    Ctrl-C is the parent's to handle (it cancels the runs, ends our own workers and closes the cluster). A
    LocalCluster's workers are told to ignore SIGINT once they are up — else a terminal's Ctrl-C reaches
    them too and they print tracebacks while they close (starting them with SIGINT ignored would lose a
    Ctrl-C pressed during the start: the disposition is the parent's too, and multiprocessing's spawn does
    not pass on a blocked mask). Their warnings at that moment (each cancelled run, each busy worker
    ended) are noise to a user: logging is off from the Ctrl-C until the cluster is closed.
    """
    import logging

    from distributed import Client, LocalCluster, as_completed

    client = cluster = None
    was = None  # logging's disable level before a Ctrl-C silenced it
    try:
        if scheduler:
            try:
                client = Client(scheduler, timeout=SCHEDULER_TIMEOUT)
            except (OSError, TimeoutError) as exc:  # nobody listens there, or not a dask scheduler
                raise ScenarioError(f"cannot reach a dask scheduler at {scheduler} within {SCHEDULER_TIMEOUT:g} s "
                                    f"({' '.join(str(exc).split())[:160]}); start one (`dask scheduler`) or leave "
                                    "--scheduler out for a LocalCluster", ("--scheduler",)) from None
        else:
            cluster = LocalCluster(n_workers=max(workers, 1), threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.ERROR)
            client = Client(cluster)
            try:  # in each worker's main thread (its event loop's): from now on Ctrl-C is the parent's
                client.run(_ignore_interrupts)
            except Exception:  # noqa: BLE001 - a worker of another shape: its Ctrl-C only prints more
                pass
        futures = {client.submit(fn, *args, pure=False): key for key, fn, args in tasks}
        try:
            for fut in as_completed(list(futures)):
                key = futures[fut]
                try:
                    on_done(key, fut.result())
                except Exception as exc:  # noqa: BLE001 - a failed run is reported, the rest go on
                    on_done(key, exc)
        except KeyboardInterrupt:
            was = logging.root.manager.disable
            logging.disable(logging.CRITICAL)
            client.cancel(list(futures))
            raise
    except KeyboardInterrupt:
        if was is None:
            was = logging.root.manager.disable
            logging.disable(logging.CRITICAL)
        if cluster is not None:
            _end_local_workers(cluster)
        raise
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
        if was is not None:
            logging.disable(was)


def _end_local_workers(cluster) -> None:
    """Ctrl-C on our own LocalCluster: end its worker processes at once (their runs are cancelled).

    Its nannies would otherwise wait 4 s for a busy worker before killing it. A worker process found in
    an unexpected shape of ``distributed``'s objects is left to the cluster's own close."""
    import os
    import signal

    for nanny in list(getattr(cluster, "workers", {}).values()):
        proc = getattr(getattr(nanny, "process", None), "process", None)
        pid = getattr(proc, "pid", None)
        if isinstance(pid, int) and pid > 0:
            try:
                os.kill(pid, signal.SIGTERM)
            except OSError:  # already gone
                pass


def _stop_workers(pool) -> None:
    """Ctrl-C: drop the queued runs and end the running ones now.

    The workers ignore SIGINT (the parent decides), so ``shutdown(cancel_futures=True)`` alone let each
    finish the run it had — 8–15 s on the warehouse before the report of the finished runs was written.
    Their runs are lost either way (the report keeps the finished ones)."""
    procs = list((getattr(pool, "_processes", None) or {}).values())  # pid -> Process: private, stable since 3.2
    pool.shutdown(wait=False, cancel_futures=True)
    terminate = getattr(pool, "terminate_workers", None)  # Python 3.14
    if terminate is not None:
        try:
            terminate()
        except Exception:  # noqa: BLE001 - already shut down
            pass
    for proc in procs:
        if proc.is_alive():
            proc.terminate()
    for proc in procs:
        proc.join(timeout=5)


def _positive_int(v: Any) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v >= 1


def _check_arguments(grid, replications, executor, workers, scheduler, target_halfwidth, max_replications) -> None:
    """:func:`sweep`'s arguments as the command line checks its options (a ValueError / TypeError naming the
    argument; before, the API ran 0 runs for ``replications=-1``, locally for ``executor="bogus"``, ...)."""
    if not isinstance(grid, dict) or not grid:
        raise TypeError("grid must be a dict of dotted scenario keys to lists of values, "
                        "e.g. {'simulation.arrival_rate': [0.01, 0.02]}")
    for k, vals in grid.items():
        if isinstance(vals, (str, bytes)) or not isinstance(vals, (list, tuple, np.ndarray)):
            raise TypeError(f"grid[{k!r}] must be a list of values, not {type(vals).__name__} "
                            f"({vals!r}); e.g. [0.01, 0.02]")
        if len(vals) == 0:
            raise ValueError(f"grid[{k!r}] is empty: give at least one value")
    if replications is not None and not _positive_int(replications):
        raise ValueError(f"replications must be a whole number of at least 1 (or None: the scenario's), "
                         f"not {replications!r}")
    if executor not in ("local", "dask"):
        raise ValueError(f"executor must be 'local' or 'dask', not {executor!r}")
    if not _positive_int(workers):
        raise ValueError(f"workers must be a whole number of at least 1, not {workers!r}")
    if scheduler and executor != "dask":
        raise ValueError("scheduler applies only with executor='dask'")
    if target_halfwidth is not None and not (isinstance(target_halfwidth, (int, float)) and not
                                             isinstance(target_halfwidth, bool) and
                                             math.isfinite(target_halfwidth) and target_halfwidth > 0):
        raise ValueError(f"target_halfwidth must be a positive finite number, not {target_halfwidth!r}")
    if not _positive_int(max_replications):
        raise ValueError(f"max_replications must be a whole number of at least 1, not {max_replications!r}")


def sweep(
    scenario: Scenario,
    grid: dict[str, list[Any]],
    replications: int | None = None,
    *,
    executor: str = "local",
    workers: int = 1,
    scheduler: str | None = None,
    warmup: str = "fixed",
    target_halfwidth: float | None = None,
    target_metric: str = "mean_wait",
    max_replications: int = 100,
    progress: Callable[[int, int], None] | None = None,
    file: str = "<scenario>",
    congestion: bool | None = None,
) -> SweepResult:
    """Run the factorial grid × replications; returns runs, per-point summary, failures, timings.

    Parameters
    ----------
    grid : dict
        Dotted scenario keys → lists of values (``{"simulation.fleet.robots": [4, 8]}``).
    replications : int, optional
        Per point (default ``simulation.replications``).
    executor : {"local", "dask"}
        ``local``: this process (``workers=1``) or a process pool; ``dask``: the scheduler at
        ``scheduler``, or a ``distributed.LocalCluster`` of ``workers`` processes.
    warmup : {"fixed", "mser5"}
    target_halfwidth : float, optional
        Keep adding replications (doubling, up to ``max_replications``) to every point whose
        95 % interval (log scale, :func:`positive_interval`) of ``target_metric`` is wider than ± this value,
        or that has fewer than :data:`TARGET_LEAST` replications.

    A run that raises is recorded in ``failures`` with its parameters and replication; the
    others complete. On KeyboardInterrupt the finished runs are returned with
    ``interrupted=True``.

    ``congestion``: compare the load models with the simulated node visits per point
    (``result.congestion_error``, :mod:`robotraffic.congestion_error`); default: when
    ``simulation.arrival_rate`` is swept (points past the congestion state budget,
    ``study.CONGESTION_MAX_STATES``, are not compared). Not made when interrupted.

    Examples
    --------
    >>> from robotraffic import load_scenario          # doctest: +SKIP
    >>> res = sweep(load_scenario("scenarios/paper-four-docks.yaml"),
    ...             {"simulation.arrival_rate": [0.01, 0.02]}, replications=3)  # doctest: +SKIP
    """
    from .scenario import as_scenario

    scenario = as_scenario(scenario, "sweep")
    _check_arguments(grid, replications, executor, workers, scheduler, target_halfwidth, max_replications)
    if warmup not in ("fixed", "mser5"):
        raise ScenarioError(f"warmup must be fixed or mser5, not {warmup!r}", ("--warmup",))
    if target_metric not in METRICS:
        raise ScenarioError(f"unknown metric {target_metric!r}; one of {', '.join(METRICS)}", ("--metric",))
    if target_metric in NOT_TARGETS:
        raise ScenarioError(f"{target_metric} is {NOT_TARGETS[target_metric]}, not a measure whose interval a target "
                            "can narrow; give one of " + ", ".join(m for m in METRICS if m not in NOT_TARGETS),
                            ("--metric",))
    points = expand_grid(scenario, grid, file=file, via="grid")  # the command line checked its --set already
    keys = list(grid)
    if congestion is None:
        from .congestion_error import wanted as compare_models

        congestion = compare_models(scenario, grid)
    payloads: dict[tuple[int, int], dict] = {}
    n_rep = replications or scenario.simulation.replications
    rows: dict[tuple[int, int], dict] = {}
    failures: list[dict] = []
    timings: list[dict] = []
    waits: dict[tuple[int, int], np.ndarray] = {}
    interrupted = False
    done_count = [0]
    docks: dict[tuple[int, int], list[str]] = {}

    def run_batch(wanted: list[tuple[int, int]]) -> None:
        tasks = [((p, r), run_point, (points[p][1], r, warmup, congestion)) for p, r in wanted]
        total = len(tasks)

        def on_done(key, res):
            p, r = key
            params = points[p][0]
            if isinstance(res, BaseException):
                failures.append({"point": p, **params, "replication": r, "seed": params.get("seed", scenario.seed),
                                 "error": f"{type(res).__name__}: {' '.join(str(res).split())}"})
            else:
                waits[key] = res.pop("_waits")
                docks[key] = res.pop("_docks", [])
                if "_congestion" in res:
                    payloads[key] = res.pop("_congestion")
                timings.append({"point": p, "replication": r, "seconds": res.pop("_seconds")})
                rows[key] = {"point": p, **params, "replication": r, **res}
            done_count[0] += 1
            if progress is not None:
                progress(done_count[0], total)

        _executor_map(tasks, executor, workers, scheduler, on_done)

    try:
        run_batch([(p, r) for p in range(len(points)) for r in range(n_rep)])
        reps = {p: n_rep for p in range(len(points))}
        while target_halfwidth is not None:
            more = []
            for p in range(len(points)):
                wide = reps[p] < TARGET_LEAST or _half_width(rows, p, reps[p], target_metric) > target_halfwidth
                if wide and reps[p] < max_replications:
                    new = min(max_replications, 2 * reps[p])
                    more += [(p, r) for r in range(reps[p], new)]
                    reps[p] = new
            if not more:
                break
            run_batch(more)
    except KeyboardInterrupt:
        interrupted = True
    target = None
    if target_halfwidth is not None:
        missed = []
        for p in range(len(points)):
            done_p = [r for (pp, r) in rows if pp == p]
            hw = _half_width(rows, p, max(done_p, default=-1) + 1, target_metric)
            if not hw <= target_halfwidth or len(done_p) < TARGET_LEAST:
                missed.append((p, len(done_p), hw))
        target = {"metric": target_metric, "halfwidth": target_halfwidth, "max_replications": max_replications,
                  "missed": missed}
    runs = pd.DataFrame([rows[k] for k in sorted(rows)], columns=["point", *keys, "replication", *METRICS, "halt_reason"])
    summary = summarise(runs, keys, waits) if len(runs) else pd.DataFrame()
    fail_df = pd.DataFrame(failures, columns=list(dict.fromkeys(["point", *keys, "replication", "seed", "error"])))
    fail_df = fail_df.sort_values(["point", "replication"]).reset_index(drop=True) if len(fail_df) else fail_df
    time_df = pd.DataFrame(sorted(timings, key=lambda t: (t["point"], t["replication"])),
                           columns=["point", "replication", "seconds"])
    by_point: dict[int, dict[str, int]] = {}
    for (p, _r), ids in sorted(docks.items()):
        for d in ids:
            by_point.setdefault(p, {})[d] = by_point.get(p, {}).get(d, 0) + 1
    out = SweepResult(runs=runs, summary=summary, failures=fail_df, timings=time_df, keys=keys,
                      interrupted=interrupted, grid={k: list(v) for k, v in grid.items()}, target=target,
                      warmup=warmup, docks=by_point)
    if congestion and payloads and not interrupted:
        from .congestion_error import error_table

        out.congestion_error, out.congestion_status = error_table(points, keys, payloads)
    return out


TARGET_LEAST = 5
"""Replications below which ``target_halfwidth`` is not judged met, however narrow the interval: two or three runs
that happen to agree (a stranger's two runs both served 191 tasks: [208.36, 208.36]) say nothing of the spread; a
point with fewer keeps doubling (up to ``max_replications``, else it is named as missed)."""


def _half_width(rows: dict, p: int, n: int, metric: str) -> float:
    """Half the width of the 95 % interval (:func:`positive_interval`) of ``metric`` over the first ``n``
    replications of point ``p`` (inf when there is none: fewer than two finite values)."""
    x = [rows[(p, r)][metric] for r in range(n) if (p, r) in rows]
    lo, hi = positive_interval(np.array(x, dtype=float))
    return math.inf if math.isnan(lo) else (hi - lo) / 2


FLEET_KEY = "simulation.fleet.robots"
FLEET_SIZE_COLUMNS = ["robots", "replications", "tasks_per_hour", "ci_low", "ci_high", "mean_trip_time", "mean_wait",
                      "gridlocks", "halted_runs", "served_share"]


def served_share(served: float, offered: float) -> float:
    """Tasks served over tasks offered (means over replications): NaN where nothing was offered or
    either count is missing (a backlog offers nothing in excess). NaN compares False."""
    return served / offered if math.isfinite(offered) and offered > 0 and math.isfinite(served) else math.nan


def fleet_size_table(result: SweepResult, robots: list[int] | None = None, level: float = 0.95) -> pd.DataFrame:
    """One row per fleet size of a sweep over ``simulation.fleet.robots`` (``robotraffic fleet-size``).

    ``tasks_per_hour``: mean over replications of the served tasks per hour after the warm-up;
    ``ci_low``/``ci_high``: Student-t interval over replications (NaN for one), ``ci_low`` clipped
    at 0 (a throughput is never negative); ``mean_trip_time``/``mean_wait``: means over
    replications of the per-run means; ``gridlocks``: summed over the runs; ``halted_runs``: runs
    that ended early; ``served_share``: tasks served after the warm-up over the tasks that arrived after
    it (means over replications, as ``sweep``'s delivered / offered; NaN with a backlog, where nothing is
    offered in excess). Fleet sizes in ``robots`` whose runs all failed get a row with 0 replications.
    """
    runs = result.runs
    sizes = set(robots or [])
    if len(runs):
        sizes |= {int(v) for v in runs[FLEET_KEY]}
    sizes = sorted(sizes)
    rows = []
    for n in sizes:
        grp = runs[runs[FLEET_KEY] == n] if len(runs) else runs
        tph = grp["tasks_per_hour"].to_numpy(dtype=float) if len(grp) else np.zeros(0)
        lo, hi = t_interval(tph, level)
        if not math.isnan(lo):
            lo = max(lo, 0.0)

        def mean(col):
            x = grp[col].to_numpy(dtype=float) if len(grp) else np.zeros(0)
            x = x[~np.isnan(x)]
            return float(x.mean()) if len(x) else math.nan

        rows.append({
            "robots": int(n), "replications": len(grp), "tasks_per_hour": mean("tasks_per_hour"), "ci_low": lo,
            "ci_high": hi, "mean_trip_time": mean("mean_trip_time"), "mean_wait": mean("mean_wait"),
            "gridlocks": int(grp["gridlocks"].sum()) if len(grp) else 0,
            "halted_runs": int((grp["halted"] > 0).sum()) if len(grp) else 0,
            "served_share": served_share(mean("tasks_served"), mean("tasks_offered")),
        })
    return pd.DataFrame(rows, columns=FLEET_SIZE_COLUMNS)


def ran_through(table: pd.DataFrame) -> pd.DataFrame:
    """The rows of a fleet-size table that served tasks and none of whose runs halted (a halted run froze: a deadlock
    or a gridlock nothing cleared) — the sizes that can be a recommendation, whatever the others served."""
    return table[table["tasks_per_hour"].notna() & (table["halted_runs"] == 0)]


def knee_and_collapse(table: pd.DataFrame, within: float = 0.05, drop: float = 0.20) -> dict[str, Any]:
    """The knee and any collapse of a fleet-size table.

    Only fleet sizes none of whose runs halted count for ``best`` and ``knee`` (a halted run froze: a
    deadlock or a gridlock nothing cleared). ``best``: the fleet size with the most tasks/h (the smallest on a tie); ``knee``: the smallest
    fleet whose tasks/h is within ``within`` (5 %) of the best (None when nothing was served);
    ``collapse``: fleet sizes after the best whose tasks/h is more than ``drop`` (20 %) below it;
    ``frozen``: fleet sizes with gridlocks or halted runs; ``knee_share``: the knee's ``served_share``
    (NaN without a knee or with a backlog).
    """
    frozen = [int(r) for r, g, h in zip(table["robots"], table["gridlocks"], table["halted_runs"]) if g > 0 or h > 0]
    ok = ran_through(table).sort_values("robots")
    out: dict[str, Any] = {"best": None, "best_tph": math.nan, "knee": None, "knee_tph": math.nan, "collapse": [],
                           "frozen": frozen, "knee_share": math.nan}
    if not len(ok):
        return out
    robots = ok["robots"].to_numpy(dtype=int)
    tph = ok["tasks_per_hour"].to_numpy(dtype=float)
    i = int(np.argmax(tph))  # the first maximum: the smallest fleet on a tie
    out["best"], out["best_tph"] = int(robots[i]), float(tph[i])
    if tph[i] <= 0:
        return out
    k = next(j for j in range(len(tph)) if tph[j] >= (1 - within) * tph[i])
    out["knee"], out["knee_tph"] = int(robots[k]), float(tph[k])
    if "served_share" in ok:
        out["knee_share"] = float(ok["served_share"].to_numpy(dtype=float)[k])
    out["collapse"] = [int(robots[j]) for j in range(i + 1, len(tph)) if tph[j] < (1 - drop) * tph[i]]
    return out
