"""Sweep report: sweep.csv, sweep_summary.csv, sweep_failures.csv, sweep_timings.csv, figures."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..sweep import (INTERVAL_METHOD, METRICS, TARGET_LEAST, SweepResult, halted_by_saturation, served_share,
                     sorted_values)
from .csvio import write_csv
from .folder import atomic_folder

__all__ = ["write_sweep_report", "point_saturation", "saturated_points"]

PLOTTED = ["throughput_per_hour", "tasks_per_hour", "mean_wait", "mean_trip_time", "deadlocks", "sigma_across_max", "p_violation"]


METRIC_WORDS = {
    "throughput_per_hour": "throughput [trips/h]", "tasks_per_hour": "tasks served per hour [tasks/h]",
    "tasks_served": "tasks served [tasks]", "trips": "trips completed", "unfinished": "trips unfinished at the end",
    "mean_wait": "mean wait per trip [s]", "p95_wait": "95th percentile wait [s]",
    "mean_trip_time": "mean trip time [s]", "deadlocks": "deadlocks per run", "halted": "halted runs",
    "gridlocks": "gridlocks per run", "gridlock_time": "time of the first gridlock [s]",
    "sigma_across_max": "largest σ across the course [m]", "p_violation": "violation probability (fraction)",
}
KEY_WORDS = {
    "seed": "seed", "simulation.fleet.robots": "fleet size [robots]", "simulation.arrival_rate": "arrival rate [trips/s]",
    "simulation.speed": "speed [m/s]", "simulation.duration": "simulated time [s]", "simulation.warmup": "warm-up [s]",
    "simulation.dwell": "dwell at a dock [s]", "simulation.crossing_time": "time to pass a crossing [s]",
    "simulation.stall_timeout": "stall timeout [s]", "simulation.trips": "trips simulated",
    "simulation.routing": "routing", "simulation.traffic_control": "traffic control",
    "simulation.fleet.backlog": "backlog of tasks", "simulation.replications": "replications",
    "robot.range_sensor.period": "sensor period [s]", "robot.range_sensor.sigma": "range noise σ [m]",
    "robot.range_sensor.max_range": "sensor range [m]", "robot.wheel_base": "wheel base [m]",
    "robot.wheel_diameter": "wheel diameter [m]", "robot.odometry_noise.k_left": "left wheel noise [m²/m]",
    "robot.odometry_noise.k_right": "right wheel noise [m²/m]", "loads.rule": "choice rule",
}


def metric_words(metric: str) -> str:
    """A metric of sweep.csv in words with its unit: ``mean_wait`` -> ``mean wait per trip [s]``."""
    return METRIC_WORDS.get(metric, metric.replace("_", " "))


FLEET_KEY_WORDS = {"simulation.arrival_rate": "task arrival rate [tasks/s]"}
"""The keys whose words differ in fleet mode (the arrival rate is of tasks, each an empty and a loaded trip)."""


def key_words(key: str, mode: str = "open") -> str:
    """A swept scenario key in words with its unit: ``simulation.fleet.robots`` -> ``fleet size [robots]``;
    ``mode``: the scenario's simulation mode (``simulation.arrival_rate`` is trips/s in open mode, tasks/s in
    fleet mode)."""
    if mode == "fleet" and key in FLEET_KEY_WORDS:
        return FLEET_KEY_WORDS[key]
    if key in KEY_WORDS:
        return KEY_WORDS[key]
    return key.split(".")[-1].replace("_", " ")


FROZE_MARK = "unknown (runs froze)"
"""The ``saturated`` mark of a point whose runs froze and delivered less than ``sim_tables.SERVED_SHARE``: whether
the traffic would have been carried is not known from runs a freeze halted."""


def point_saturation(result: SweepResult, scenario) -> dict[int, tuple[float, str]]:
    """Per point of the summary: (delivered share, mark). The delivered share is what reached its
    destination after the warm-up over what was offered after it (``tasks_served`` / ``tasks_offered``,
    means over the replications; NaN with a backlog, where nothing is offered in excess) — the same
    count as `run`'s saturation sentence. The mark names what saturated — ``simulation`` (that share
    below ``sim_tables.SERVED_SHARE``), ``fixed point`` (the point's congestion fixed point saturated,
    arrival-rate sweeps under shortest-unless-occupied routing, the routing it models), :data:`FROZE_MARK` where
    runs froze and the share is low for that — or is empty."""
    from .sim_tables import SERVED_SHARE, pct

    out: dict[int, tuple[float, str]] = {}
    if not len(result.summary):
        return out
    base_open = scenario.simulation.mode == "open"
    for d in result.summary.to_dict("records"):
        p = int(d["point"])
        open_mode = d["simulation.mode"] == "open" if "simulation.mode" in d else base_open  # the mode may be swept
        share = _fleet_served_share(d)  # open mode: every trip is a task
        marks = []
        halted = int(d.get("saturated_runs", 0) or 0)
        growing = float(d.get("growing_mean", 0) or 0) >= 0.5  # at least half the runs' queues grew steadily
        froze = int(d.get("frozen_runs", 0) or 0)
        if froze and share < SERVED_SHARE and not halted:
            # runs a deadlock or gridlock halted deliver less for that, not for want of capacity or robots (a
            # stranger's frozen points read "simulation (11 % of the tasks served)", with waits that looked good)
            marks.append(FROZE_MARK)
        elif open_mode and (share < SERVED_SHARE or halted or growing):
            marks.append("simulation" + (f" ({halted} of {d['replications']} runs halted)" if halted
                                         else " (queues growing)" if growing and share >= SERVED_SHARE else ""))
        elif not open_mode and share < SERVED_SHARE:
            marks.append(f"simulation ({pct(share)} of the tasks served)")
        routing = d.get("simulation.routing", scenario.simulation.routing)
        if result.congestion_status.get(p) == "saturated" and routing == "shortest-unless-occupied":
            marks.append("fixed point")  # the model of that routing only (another's fixed point is a comparison)
        out[p] = (share, ", ".join(marks))
    return out


def over_100(sat: dict[int, tuple[float, str]]) -> str:
    """The sentence that explains a delivered / offered share above 100 % (shown as 101 % or more), or ''.

    Trips under way or queued at their origin when the measured span begins are delivered in it but were
    offered before it: a backlog left by the warm-up drains. ``--warmup mser5`` starts the span later, often
    while such a backlog is still there."""
    over = sorted(p for p, (share, _) in sat.items() if np.isfinite(share) and share >= 1.005)
    if not over:
        return ""
    return (f" Above 100 % (point{'s' if len(over) > 1 else ''} {', '.join(map(str, over))}): trips under way or "
            "queued at their origin when the measured span began were delivered in it, offered before it — a "
            "backlog of the warm-up draining; a longer warm-up (or run) brings the share to 100 %.")


def _value_words(v) -> str:
    """A swept value as the scenario and sweep.csv write it (a switch ``true``, not Python's ``True``)."""
    return ("true" if v else "false") if isinstance(v, (bool, np.bool_)) else str(v)


def point_words(result: SweepResult, row: dict) -> str:
    """``k=v, ...`` of a point's swept values as they were given (a table's float 1.0 of ``capacity=1`` is 1, a
    switch ``false``, not Python's ``False``)."""
    parts = []
    for k in result.keys:
        v = row[k]
        given = result.grid.get(k, [])
        for g in given:  # the value as given, when the table's is the same number or word
            try:
                same = (g == v) or (not isinstance(g, (bool, str)) and float(g) == float(v))
            except (TypeError, ValueError):
                same = False
            if same:
                v = g
                break
        parts.append(f"{k}={_value_words(v)}")
    return ", ".join(parts)


def warmup_sentence(result: SweepResult, scenario) -> str:
    """Where the measured span of the runs starts: the scenario's warm-up, or (``--warmup mser5``) MSER-5's
    cut per run, with its range over the runs."""
    w = scenario.simulation.warmup
    if result.warmup != "mser5":
        if w <= 0:
            return ("Warm-up: none (`simulation.warmup` is 0): every run is measured from its start, empty network "
                    "included (`measured_from` in `sweep.csv`; `--warmup mser5` cuts it per run).")
        return (f"Warm-up: the first {w:g} s of every run are not counted (`simulation.warmup`; `measured_from` "
                "in `sweep.csv`).")
    col = result.runs["measured_from"] if "measured_from" in result.runs else pd.Series(dtype=float)
    col = col.dropna()
    if not len(col):
        return "Warm-up: MSER-5 (White 1997) per run; no run completed a trip, so none was cut."
    cut = int((col > w + 1e-9).sum())
    return (f"Warm-up: MSER-5 (White 1997) on each run's sequence of trip waits, never before the scenario's warm-up "
            f"({w:g} s): the measured span starts at t = {col.min():.0f}–{col.max():.0f} s (mean {col.mean():.0f} s), "
            f"later than {w:g} s in {cut} of {len(col)} runs (`measured_from` in `sweep.csv`).")


def _fleet_served_share(d: dict) -> float:
    """Fleet mode: tasks served / tasks offered (means over the replications; NaN with a backlog,
    where nothing is offered in excess, or when nothing arrived). NaN compares False."""
    return served_share(float(d.get("tasks_served_mean", np.nan)), float(d.get("tasks_offered_mean", np.nan)))


COLLAPSE_SHARE = 0.8
"""An arrival-rate sweep whose served rate at a higher offered rate is below this share of the best
served at a lower one has collapsed: offering more, the network serves less."""


def collapse_lines(result: SweepResult, scenario) -> list[str]:
    """Arrival-rate sweeps: one line per group of the other swept keys where the served rate (trips/h in
    open mode, tasks/h in fleet mode; means over the replications) falls below :data:`COLLAPSE_SHARE` of
    the best served at a lower arrival rate — more traffic offered, less served (robots in each other's
    way), the arrival-rate counterpart of fleet-size's collapse."""
    from ..congestion_error import RATE_KEY

    if RATE_KEY not in result.keys or not len(result.summary):
        return []
    metric = "tasks_per_hour_mean" if scenario.simulation.mode == "fleet" else "throughput_per_hour_mean"
    others = [k for k in result.keys if k != RATE_KEY]
    groups = result.summary.groupby(others, sort=True) if others else [((), result.summary)]
    out = []
    for label, grp in groups:
        grp = grp.sort_values(RATE_KEY)
        best_rate, best = None, -np.inf
        frozen = grp["frozen_runs"].tolist() if "frozen_runs" in grp else [0] * len(grp)
        reps_of = grp["replications"].tolist() if "replications" in grp else [0] * len(grp)
        for rate, served, froze, reps in zip(grp[RATE_KEY].tolist(), grp[metric].tolist(), frozen, reps_of):
            if not np.isfinite(served):
                continue
            if best_rate is not None and served < COLLAPSE_SHARE * best:
                unit = "tasks/h" if scenario.simulation.mode == "fleet" else "trips/h"
                where = ", ".join(f"{k}={v}" for k, v in zip(others, label if isinstance(label, tuple) else (label,)))
                # runs that froze serve nothing after the freeze: that, not ordinary congestion, is the collapse
                why = (f"{int(froze)} of {int(reps)} runs froze there (a deadlock or gridlock), and a frozen run "
                       "serves nothing after it" if froze else "robots in each other's way")
                out.append((f"{where}: " if where else "") + f"served {best:.0f} {unit} at arrival rate {best_rate:g}, "
                           f"only {served:.0f} at {rate:g} — offering more, the network serves less ({why}); run "
                           "below the rate of the best")
                break
            if served > best:
                best_rate, best = rate, served
    return out


def freeze_counts(result: SweepResult) -> dict[int, tuple[int, int]]:
    """Per point with ``frozen_runs``: (runs halted by a deadlock or a gridlock, runs whose gridlocks operator moves
    cleared — ``on_gridlock: clear`` — and that ran to their end)."""
    runs = result.runs
    if not len(runs):
        return {}
    halted = (runs["halted"] > 0) & ~halted_by_saturation(runs)
    cleared = (runs["gridlocks"] > 0) & (runs["halted"] == 0)
    out = {}
    for p, grp in runs.assign(_h=halted, _c=cleared).groupby("point"):
        h, c = int(grp["_h"].sum()), int(grp["_c"].sum())
        if h or c:
            out[int(p)] = (h, c)
    return out


def _freeze_words(halted: int, cleared: int, n: int) -> str:
    """What the frozen runs of a point were and what their figures mean, in words."""
    parts = []
    if halted:
        parts.append(f"{halted} of {n} runs halted by a deadlock or gridlock (their throughput counts the whole shift: "
                     "nothing is served after the freeze; their trip times and waits the time before it)")
    if cleared:
        parts.append(f"{cleared} of {n} runs gridlocked and operator moves cleared it (on_gridlock: clear; they ran "
                     "to their end, and their throughput includes robots moved by hand)")
    return "; ".join(parts)


def frozen_points(result: SweepResult) -> list[str]:
    """The warnings of ``robotraffic sweep``: one line per point whose runs froze (``frozen_runs``)."""
    if not len(result.summary):
        return []
    counts = freeze_counts(result)
    return [f"point {d['point']} (" + point_words(result, d) + "): "
            + _freeze_words(*counts.get(int(d["point"]), (d["frozen_runs"], 0)), d["replications"])
            for d in result.summary.to_dict("records") if d["frozen_runs"] > 0]


def docks_words(result: SweepResult, point: int, replications: int, most: int = 5) -> str:
    """``origins that did not send out their trips: S4 (in 2 of 3 runs)``: the point's ``result.docks`` (open
    mode, ``SimResult.dock_backlogs``), '' when none."""
    at = (result.docks or {}).get(point)
    if not at:
        return ""
    ranked = sorted(at.items(), key=lambda x: (-x[1], x[0]))
    return "origins that did not send out their trips: " + ", ".join(
        f"{d} (in {n} of {replications} runs)" for d, n in ranked[:most]) + (
        f" and {len(ranked) - most} more" if len(ranked) > most else "")


def saturated_points(result: SweepResult, scenario) -> list[str]:
    """The warnings of ``robotraffic sweep``: one line per point where something saturated."""
    from .sim_tables import pct

    lines = []
    for p, (share, mark) in point_saturation(result, scenario).items():
        if not mark or mark.startswith(FROZE_MARK):  # the frozen points have their own warning lines
            continue
        row = _summary_row(result, p)
        where = point_words(result, row)
        what = []
        if "simulation" in mark and row.get("simulation.mode", scenario.simulation.mode) == "fleet":  # mode swept
            served = _fleet_served_share(row)
            what.append(f"the fleet served {pct(served)} of the tasks that arrived (offered more than served"
                        + ("; runs froze there: see below" if row.get("frozen_runs", 0) > 0 else "") + ")")
        elif "queues growing" in mark:
            grew = round(float(row.get("growing_mean", 0) or 0) * int(row["replications"]))
            what.append(f"the queues grew in {grew} of its {int(row['replications'])} runs (the trips in the system "
                        f"grew steadily, or an origin did not send out its trips), although {pct(share)} of the trips "
                        "offered after the warm-up were delivered: no steady state, a longer run delivers less")
        elif "simulation" in mark:
            what.append(f"the simulation delivered {pct(share)} of the trips offered after the warm-up "
                        "(offered more than served" + ("; runs froze there: see below" if row.get("frozen_runs", 0) > 0
                                                       else "") + ")")
            if row.get("saturated_runs", 0) > 0:
                what.append(f"{int(row['saturated_runs'])} of {int(row['replications'])} runs halted by saturation "
                            "(more than limits.max_waiting trips in the system)")
        docks = docks_words(result, p, int(row["replications"]))
        if docks and "simulation" in mark:
            what.append(docks)
        if "fixed point" in mark and "simulation" not in mark:
            lines.append(f"point {p} ({where}): the congestion fixed point saturated, but the simulation delivered the "
                         "traffic offered — the model failed first, not the network")
            continue
        if "fixed point" in mark:
            what.append("the congestion fixed point is saturated")
        lines.append(f"point {p} ({where}) saturated: " + "; ".join(what))
    return lines


def _summary_row(result: SweepResult, point: int) -> dict:
    """The summary row of a point as a dict of its own column types (a row taken with ``iloc`` of an
    all-numeric frame is upcast to float: 4 robots would read ``4.0``)."""
    return result.summary[result.summary["point"] == point].to_dict("records")[0]


def _never_ran(result: SweepResult) -> str:
    """An interrupted sweep's points without a finished run, in words ('' when every point has one): the grid's
    points in the order given, as the sweep numbers them."""
    from ..sweep import grid_points

    keys = [k for k in result.keys if k in result.grid]
    if not keys or len(keys) != len(result.keys):
        return ""
    done = set(result.runs["point"].astype(int)) if len(result.runs) else set()
    if len(result.failures):
        done |= set(result.failures["point"].astype(int))
    missing = [(p, vals) for p, vals in enumerate(grid_points({k: result.grid[k] for k in keys})) if p not in done]
    if not missing:
        return ""
    shown = "; ".join(f"{p} ({', '.join(f'{k}={_value_words(v)}' for k, v in vals.items())})" for p, vals in missing[:6])
    more = f"; and {len(missing) - 6} more" if len(missing) > 6 else ""
    return f"; no run finished at point{'s' if len(missing) > 1 else ''} {shown}{more}"


def _finite_runs(result: SweepResult, point: int, metric: str) -> int:
    """How many of a point's runs gave ``metric`` a value (a run with no trip after the warm-up gives none)."""
    runs = result.runs
    if not len(runs) or metric not in runs:
        return 0
    return int(np.isfinite(runs.loc[runs["point"] == point, metric].to_numpy(dtype=float)).sum())


def _bound(v: float) -> str:
    """An interval's end: 2 decimals, but 3 significant digits where 2 decimals would read 0.00 for a small
    positive end (the log-scale interval of two or three runs can reach 1e-5 … 1e6) or run long."""
    return f"{v:.2f}" if v == 0 or 0.01 <= abs(v) < 1e5 else f"{v:.3g}"


def _mean_ci(d: dict, metric: str, n_ok: int | None = None) -> str:
    """``mean (low, high)`` of a summary row; — where the runs gave no value (e.g. no trip completed after the
    warm-up). ``n_ok``: the runs that gave a value, said when fewer than the point's replications (the mean and
    its interval are theirs)."""
    m, lo, hi = (float(d.get(f"{metric}{k}", np.nan)) for k in ("_mean", "_ci_low", "_ci_high"))
    if not np.isfinite(m):
        return "—"
    text = f"{m:.2f} ({_bound(lo)}, {_bound(hi)})" if np.isfinite(lo) and np.isfinite(hi) else f"{m:.2f}"
    reps = int(d.get("replications", 0) or 0)
    if n_ok is not None and n_ok < reps:
        text += f" [{n_ok} of {reps} runs had trips]"
    return text


def _frame_rows(df: pd.DataFrame):
    for row in df.itertuples(index=False):
        yield tuple(None if (isinstance(v, float) and np.isnan(v)) else v for v in row)


def _offered_per_hour(summary: pd.DataFrame, x_key: str, metric: str, mode: str):
    """(x, y) of the offered rate per hour, 3600 λ, for a sweep over ``simulation.arrival_rate`` on the
    metric that counts what was offered: trips/h in open mode (λ in trips/s), tasks/h in fleet mode
    (λ in tasks/s); None otherwise. Served below it means the fleet did not keep up."""
    want = {"open": "throughput_per_hour", "fleet": "tasks_per_hour"}.get(mode)
    if x_key != "simulation.arrival_rate" or metric != want:
        return None
    x = np.unique(pd.to_numeric(summary[x_key], errors="coerce").dropna().to_numpy(dtype=float))
    if not len(x):
        return None
    return x, 3600.0 * x


CUT_FACTOR = 3.0
"""A sweep figure's frame stops at this multiple of its largest mean when an interval reaches beyond it."""


def _figure(path: Path, summary: pd.DataFrame, keys: list[str], metric: str, mode: str = "open",
            tolerance: float | None = None) -> None:
    """One metric's mean and interval per point against the first swept key (groups by the others); ``tolerance``
    (metres) draws ``localization.tolerance.across`` as a line on the σ-across figure."""
    from .figures import plt

    x_key = keys[0]
    fig, ax = plt.subplots(figsize=(6.5, 4.2), dpi=110)
    groups = list(summary.groupby(keys[1:], sort=True)) if len(keys) > 1 else [((), summary)]
    # words or switches on the x axis (a traffic control, a routing, true / false) have no order between them:
    # markers at one place per value, the groups side by side, not joined by lines
    categorical = not pd.api.types.is_numeric_dtype(summary[x_key]) or pd.api.types.is_bool_dtype(summary[x_key])
    if categorical:
        cats = [_value_words(v) for v in dict.fromkeys(summary[x_key].tolist())]
        place = {c: k for k, c in enumerate(cats)}
    means, highs = [], []
    marked = False  # the frozen points' legend entry made
    for gi, (label, grp) in enumerate(groups):
        grp = grp.sort_values(x_key)
        y = grp[f"{metric}_mean"].to_numpy(dtype=float)
        lo = grp[f"{metric}_ci_low"].to_numpy(dtype=float)
        hi = grp[f"{metric}_ci_high"].to_numpy(dtype=float)
        yerr = np.vstack([np.nan_to_num(y - lo), np.nan_to_num(hi - y)])
        means += list(y)
        highs += list(hi)
        name = ", ".join(f"{key_words(k, mode)} = {v}"
                         for k, v in zip(keys[1:], label if isinstance(label, tuple) else (label,)))
        if categorical:
            dodge = 0.12 * (gi - (len(groups) - 1) / 2)
            x = [place[_value_words(v)] + dodge for v in grp[x_key]]
            ax.errorbar(x, y, yerr=yerr, marker="o", ls="none", capsize=3, label=name or None)
        else:
            x = grp[x_key].to_numpy(dtype=float)
            ax.errorbar(x, y, yerr=yerr, marker="o", capsize=3, label=name or None)
        # points where runs froze (a deadlock or gridlock halted or gridlocked them): a red cross, as fleet-size's
        frozen = grp["frozen_runs"].to_numpy(dtype=float) > 0 if "frozen_runs" in grp else np.zeros(len(grp), bool)
        if frozen.any():
            ax.scatter(np.asarray(x, dtype=float)[frozen], y[frozen], marker="x", s=70, color="tab:red", zorder=5,
                       linewidths=2, label=None if marked else "runs froze there (deadlock or gridlock)")
            marked = True
    offered = _offered_per_hour(summary, x_key, metric, mode)
    if offered is not None:
        ax.plot(*offered, linestyle="--", color="0.45", linewidth=1.0,
                label="offered (3600 × arrival rate): served = offered until saturation")
    if tolerance is not None and metric == "sigma_across_max":
        ax.axhline(tolerance, linestyle=":", color="tab:red", linewidth=1.2,
                   label=f"tolerance across: {tolerance:g} m (localization.tolerance.across)")
        highs.append(tolerance)
        means.append(tolerance)
    if categorical:
        ax.set_xticks(range(len(cats)), cats)
        ax.set_xlim(-0.5, len(cats) - 0.5)
    ax.set_xlabel(key_words(x_key, mode))
    ax.set_ylabel(metric_words(metric))
    what = metric_words(metric).split(" [")[0]
    cut = ""
    top = max((v for v in means if np.isfinite(v)), default=0.0)
    if offered is not None:
        top = max(top, float(np.max(offered[1])))
    if top > 0 and max((v for v in highs if np.isfinite(v)), default=0.0) > CUT_FACTOR * top:
        # an interval of two or three replications can be thousands of times the mean: it would flatten the
        # means into the axis; the frame stops at CUT_FACTOR × the largest mean and the title says so
        low = min((v for v in means if np.isfinite(v)), default=0.0)
        ax.set_ylim(bottom=0.0 if low >= 0 else 1.1 * low, top=CUT_FACTOR * top)  # a metric ≥ 0 starts at 0
        cut = f"\n(intervals cut at {CUT_FACTOR:g} × the largest mean: few replications)"
    if not cut and all(v == 0 for v in means + highs if np.isfinite(v)):
        ax.set_ylim(bottom=0.0, top=1.0)  # every value 0 (no deadlock anywhere): not an axis of ±0.04 around it
    ax.set_title(f"{what[0].upper()}{what[1:]} against {key_words(x_key, mode).split(' [')[0]}:\n"
                 f"mean and 95 % interval over replications (t on log scale){cut}", fontsize=10)
    if len(keys) > 1 or offered is not None or marked or (tolerance is not None and metric == "sigma_across_max"):
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def congestion_part(tmp: Path, scenario, result: SweepResult, figures: bool) -> list[str]:
    """congestion_error.csv, ``figures/congestion_error.png`` and the summary's lines for a sweep that
    compared the load models (:mod:`robotraffic.congestion_error`); nothing for any other sweep."""
    from ..congestion_error import RATE_KEY
    from .congestion_figures import MODEL_STYLE, congestion_error, error_caption

    table = result.congestion_error
    if table is None:
        return []
    write_csv(tmp / "congestion_error.csv", list(table.columns), _frame_rows(table))
    keys = result.keys
    lines = ["## Load models against the simulation", "",
             "Per point, the node-visit mean absolute error of each load model against the simulated visit "
             "fractions — pairs with at least 30 trips, nodes other than origin and destination, the replications "
             "pooled, exactly as validation.csv of `robotraffic run` with the point's value and replications — "
             "beside the binomial noise (mean standard error √(p̂(1−p̂)/n); a correct model's error is about 0.8 "
             "times it). `congestion_error.csv` has the mean and largest error per point and model "
             "(docs/loads.md, \"Congestion loads\").", ""]
    names = [m for m in MODEL_STYLE if len(table) and (table["model"] == m).any()]
    head = "| " + " | ".join(["point", *keys, *names, "noise", "rows", "fixed point", "frozen runs"]) + " |"
    frozen = ({int(d["point"]): int(d["frozen_runs"]) for d in result.summary.to_dict("records")}
              if len(result.summary) else {})
    body = []
    for p in sorted(set(result.congestion_status) | set(table["point"].tolist())):
        sel = table[table["point"] == p]
        params = result.runs[result.runs["point"] == p].iloc[0] if len(result.runs) else {}
        vals = {m: sel[sel["model"] == m]["mae"] for m in names}
        cells = [f"{float(v.iloc[0]):.4f}" if len(v) else "—" for v in vals.values()]
        noise = f"{float(sel['noise'].iloc[0]):.4f}" if len(sel) else "—"
        n = str(int(sel["rows"].iloc[0])) if len(sel) else "0"
        body.append("| " + " | ".join([str(p), *(str(params[k]) for k in keys), *cells, noise, n,
                                       str(result.congestion_status.get(p, "—")), str(frozen.get(p, 0))]) + " |")
    lines += [head, "|---|" + "---|" * len(keys) + "---:|" * (len(names) + 2) + "---|---:|", *body]
    if any(c == "—" for row in body for c in row.split(" | ")[1 + len(keys):1 + len(keys) + len(names)]):
        lines += ["", "—: the model has no value at that point (a saturated or unconverged fixed point gives no "
                  "steady state to compare)."]
    if any(frozen.get(p, 0) for p in result.congestion_status):
        lines += ["", "Where runs froze (gridlock, or halted) the simulated loads are those of the traffic before "
                  "it froze; neither congestion model describes circular waits, so read those points with care."]
    missing = [p for p in sorted(result.congestion_status) if not (table["point"] == p).any()]
    if missing and len(table):
        lines += ["", f"Point(s) {', '.join(map(str, missing))}: no pair completed 30 trips there (or no load model "
                  "had values), so nothing is compared and congestion_error.csv has no row for them (simulate "
                  "longer or with more replications)."]
    if not len(table):
        lines += ["", "No pair completed 30 trips at any point, or no load model had values (the congestion "
                  "models are not computed past the state budget): nothing to compare, and congestion_error.csv "
                  "has only its header (simulate longer)."]
    if figures and len(table):
        rows = [{**d, "arrival_rate": d[RATE_KEY]} for d in table.to_dict("records")]
        others = [k for k in keys if k != RATE_KEY]
        if others:
            for d in rows:
                d["group"] = ", ".join(f"{key_words(k, scenario.simulation.mode).split(' [')[0]} = {d[k]}"
                                       for k in others)
        fig = "figures/congestion_error.png"
        (tmp / "figures").mkdir(exist_ok=True)
        congestion_error(tmp / fig, rows, f"{scenario.name}: node-visit error of the load models against the "
                         f"arrival rate\n(routing {scenario.simulation.routing}, {scenario.simulation.mode} mode)",
                         group="group" if others else None, x_label=key_words(RATE_KEY, scenario.simulation.mode),
                         notes={float(result.runs[result.runs["point"] == p][RATE_KEY].iloc[0]): st
                                for p, st in result.congestion_status.items() if st != "converged"})
        lines += ["", f"![Node-visit error of the load models]({fig})", "", error_caption()]
    return lines + [""]


def target_line(result: SweepResult) -> str | None:
    """``--target-halfwidth``: whether every point reached it, naming the ones that did not (one sentence, no
    final stop; None without a target)."""
    t = result.target
    if not t:
        return None
    what = f"the 95 % interval of {t['metric']} within ± {t['halfwidth']:g}"
    if not t["missed"]:
        return f"the target — {what} — was reached at every point"
    where = "; ".join(f"point {p} (± {'—' if not math.isfinite(hw) else f'{hw:.3g}'} after {n} replications"
                      + (f", fewer than the {TARGET_LEAST} it takes to judge it" if n < TARGET_LEAST else "") + ")"
                      for p, n, hw in t["missed"])
    return (f"the target — {what} — was not reached at {where}: `--max-replications` {t['max_replications']} "
            "stopped it; raise it, or run longer replications")


def write_sweep_report(dest: str | Path, scenario, result: SweepResult, *, argv: list[str], figures: bool = True,
                       wall_seconds: float = 0.0, executor: str = "local", workers: int = 1) -> Path:
    dest = Path(dest)
    keys = result.keys
    with atomic_folder(dest) as tmp:
        write_csv(tmp / "sweep.csv", list(result.runs.columns), _frame_rows(result.runs))
        if len(result.summary):
            write_csv(tmp / "sweep_summary.csv", list(result.summary.columns), _frame_rows(result.summary))
        else:
            write_csv(tmp / "sweep_summary.csv", ["point", *keys], [])
        write_csv(tmp / "sweep_failures.csv", list(result.failures.columns), _frame_rows(result.failures))
        write_csv(tmp / "sweep_timings.csv", list(result.timings.columns), _frame_rows(result.timings))
        parts = []
        for k in keys:
            # the values asked for, sorted as numbers (an interrupted sweep may have finished none of them)
            vals = sorted_values(result.grid[k] if k in result.grid else
                                 (result.runs[k].unique() if len(result.runs) else []))
            parts.append(k + " ∈ {" + ", ".join(_value_words(v) for v in vals) + "}")
        given_order = [(k, list(result.grid[k])) for k in keys
                       if k in result.grid and list(result.grid[k]) != list(sorted_values(result.grid[k]))]
        lines = [
            f"# Sweep of {scenario.name}",
            "",
            f"Grid: {' × '.join(parts) or '—'}; {len(result.runs)} runs completed, {len(result.failures)} failed"
            + (" — **interrupted**: the finished runs are kept" + _never_ran(result) if result.interrupted else "")
            + "."
            + ("" if not given_order else " The values are listed sorted; the points are numbered in the order given ("
               + "; ".join(f"{k}: {', '.join(_value_words(x) for x in v)}" for k, v in given_order) + ")."),
            f"Executor {executor}, {workers} worker(s); wall clock {wall_seconds:.1f} s up to the report (writing it "
            "and its figures not counted; timings in `sweep_timings.csv`).",
            "",
            "Replication r of every point uses the same random streams (common random numbers), spawned "
            "from the scenario seed, so the results do not depend on the order or the executor.",
            "",
            warmup_sentence(result, scenario),
            "",
        ]
        if len(result.summary):
            frozen = [d for d in result.summary.to_dict("records") if d["frozen_runs"] > 0]
            if frozen:
                counts = freeze_counts(result)
                lines += ["**Warning: the traffic froze at "
                          + "; ".join(f"point {d['point']} (" + point_words(result, d) + "): "
                                      + _freeze_words(*counts.get(int(d["point"]), (d["frozen_runs"], 0)),
                                                      d["replications"]) for d in frozen)
                          + ".** (`frozen_runs` in `sweep_summary.csv`; `halted`, `halt_reason`, `gridlocks`, "
                          "`gridlock_time` in `sweep.csv`.)", ""]
            halted = [d for d in result.summary.to_dict("records") if d.get("saturated_runs", 0) > 0]
            if halted:
                lines += ["**Warning: runs halted by saturation (more than `limits.max_waiting` trips in the system) at "
                          + "; ".join(f"point {d['point']} (" + point_words(result, d)
                                      + f"): {d['saturated_runs']} of {d['replications']} runs" for d in halted)
                          + ".** The network does not serve the traffic offered there; their figures cover only the "
                          "time before the halt (`saturated_runs` in `sweep_summary.csv`, `halt_reason` in `sweep.csv`).",
                          ""]
            from .sim_tables import SERVED_SHARE, pct

            sat = point_saturation(result, scenario)

            def where(p: int) -> str:
                return f"point {p} (" + point_words(result, _summary_row(result, p)) + ")"

            simulated = [p for p, (_, m) in sat.items() if "simulation" in m]
            model_only = [p for p, (_, m) in sat.items() if m and "simulation" not in m and not m.startswith(FROZE_MARK)]
            if simulated:
                lines += ["**Warning: saturated at " + "; ".join(
                    f"{where(p)}: {sat[p][1]}" + (f" — {w}" if (w := docks_words(
                        result, p, int(_summary_row(result, p)["replications"]))) else "") for p in simulated)
                          + ".** The waits there are those of the trips that got through, not of the traffic offered "
                          "(`saturated` column below).", ""]
            if model_only:
                lines += ["The congestion fixed point saturated at " + "; ".join(where(p) for p in model_only)
                          + ", where the simulation delivered the traffic offered: there the model failed first, not "
                          "the network, and the simulated figures are the reference (`fixed point` in the `saturated` "
                          "column below).", ""]
            for line in collapse_lines(result, scenario):
                lines += [f"**Collapse: {line}.**", ""]
            tline = target_line(result)
            if tline:
                lines += [f"**Warning: {tline}.**" if result.target["missed"] else f"{tline[0].upper()}{tline[1:]}.", ""]
            lines += ["| point | " + " | ".join(keys) + " | replications | mean wait [s] (95 % CI) | "
                      "throughput [trips/h] | tasks served [tasks/h] | delivered / offered | saturated | frozen runs |",
                      "|---|" + "---|" * len(keys) + "---:|---:|---:|---:|---:|---|---:|"]
            for d in result.summary.to_dict("records"):
                share, mark = sat.get(int(d["point"]), (float("nan"), ""))
                lines.append(
                    f"| {d['point']} | " + " | ".join(str(d[k]) for k in keys) + f" | {d['replications']} | "
                    f"{_mean_ci(d, 'mean_wait', _finite_runs(result, int(d['point']), 'mean_wait'))} | "
                    f"{d['throughput_per_hour_mean']:.1f} | {d['tasks_per_hour_mean']:.1f} | "
                    f"{'—' if not np.isfinite(share) else pct(share)} | "
                    f"{('**' + mark + '**') if mark else '—'} | {d['frozen_runs']} |"
                )
            lines += ["", "Tasks served are the loaded trips in fleet mode (every trip in open mode); the empty "
                      "trips that bring a robot to its next task count in the throughput only. Throughput and tasks "
                      "served count what reached its destination after the warm-up, whenever it appeared; the mean "
                      "wait, the trips that appeared after it. Delivered / offered: the trips (tasks in fleet "
                      "mode) delivered after the warm-up over those offered after it, as `run` counts them (means "
                      "over the replications; — with a backlog, where nothing is offered in excess). Saturated: "
                      f"`simulation` where that share is below {100 * SERVED_SHARE:.0f} % (offered more than "
                      "served), `fixed point` where the point's congestion fixed point saturated"
                      + (f", `{FROZE_MARK}` where runs froze (halted by a deadlock or a gridlock) and that share is "
                         "low for that — its waits are those of the trips before the freeze"
                         if any(m.startswith(FROZE_MARK) for _, m in sat.values()) else "") + "." + over_100(sat),
                      "", INTERVAL_METHOD]
            few = int(result.summary["replications"].min()) if len(result.summary) else 0
            if 2 <= few <= 3:
                from scipy import stats

                lines += ["", f"With {few} replications a 95 % interval takes t = {stats.t.ppf(0.975, few - 1):.1f} "
                          f"({few - 1} degree{'s' if few > 2 else ''} of freedom) and is very wide (on the log scale "
                          "it can reach thousands of times the mean): five or more replications give a usable one."]
        if len(result.failures):
            lines += ["", "Failed runs (parameters, replication, seed, error):", ""]
            for d in result.failures.to_dict("records"):
                lines.append("- " + ", ".join(f"{k}={v}" for k, v in d.items()))
        if figures and len(result.summary) and keys:
            (tmp / "figures").mkdir()
            for m in PLOTTED:
                if result.summary[f"{m}_mean"].notna().any():
                    f = f"figures/sweep_{m}.png"
                    _figure(tmp / f, result.summary, keys, m, scenario.simulation.mode, tolerance=(
                        scenario.localization.tolerance.across
                        if scenario.localization is not None and "localization.tolerance.across" not in keys
                        else None))
                    lines += ["", f"![{metric_words(m)}]({f})", "",
                              f"*{metric_words(m)} against {key_words(keys[0], scenario.simulation.mode)} "
                              f"(`{keys[0]}`), with 95 % "
                              "intervals: look for where it bends.*"]
        cong = congestion_part(tmp, scenario, result, figures)
        if cong:
            lines += ["", *cong]
        lines += ["", "## Reproduce", "", f"`robotraffic {' '.join(argv)}`", ""]
        (tmp / "summary.md").write_text("\n".join(lines), encoding="utf-8")
        (tmp / "manifest.json").write_text(json.dumps({
            "scenario": scenario.name, "seed": scenario.seed, "command": argv, "metrics": METRICS,
            "wall_seconds": round(wall_seconds, 3), "executor": executor, "workers": workers,
        }, indent=2) + "\n", encoding="utf-8")
    return dest
