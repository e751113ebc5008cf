"""Fleet-size report (``robotraffic fleet-size``): fleet_size.csv, the runs, a figure and the summary."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..sweep import FLEET_KEY, FLEET_SIZE_COLUMNS, METRICS, SweepResult, knee_and_collapse, ran_through
from .csvio import write_csv
from .folder import atomic_folder
from .sweep_report import _frame_rows

__all__ = ["write_fleet_size_report", "fleet_size_figure"]


def _num(v: float, digits: int = 1) -> str:
    return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def _best(table: pd.DataFrame):
    """The row of the fleet size that served the most tasks per hour, None when none served any."""
    t = ran_through(table)
    return t.loc[t["tasks_per_hour"].idxmax()] if len(t) else None


def all_froze(table: pd.DataFrame) -> bool:
    """Whether every fleet size tried had runs halted by a freeze (so none is a knee)."""
    return bool(len(table)) and bool((table["halted_runs"] > 0).all())


def congestion_limited(table: pd.DataFrame) -> bool:
    """Whether larger fleets than the best tried served no more: congestion, not the robots, limits it."""
    best = _best(table)
    return best is not None and int(ran_through(table)["robots"].max()) > int(best["robots"])


def froze_beyond(table: pd.DataFrame, robots: int) -> list[int]:
    """The fleet sizes larger than ``robots`` tried whose runs halted by a freeze."""
    return [int(r) for r, h in zip(table["robots"], table["halted_runs"]) if int(r) > robots and h > 0]


def knee_words(table: pd.DataFrame, verdict: dict) -> str:
    """What the larger fleets that froze say about the knee: '' when none froze; the knee "may lie beyond"
    them when it does not serve the tasks offered (a larger fleet without the freezes might serve more);
    when it does (served / offered at least ``SERVED_SHARE``) no fleet can serve more than is offered, so
    the knee stands and the freezes are a warning about the larger fleets only."""
    from .sim_tables import SERVED_SHARE

    beyond = froze_beyond(table, verdict["knee"]) if verdict["knee"] is not None else []
    if not beyond:
        return ""
    sizes = ", ".join(map(str, beyond))
    if verdict["knee_share"] >= SERVED_SHARE:
        return (f"the larger fleets {sizes} had runs that froze; the knee already serves the tasks offered "
                f"(served / offered {100 * verdict['knee_share']:.0f} %), so it stands")
    return f"the larger fleets {sizes} had runs that froze, so the knee may lie beyond them once the freezes are removed"


def guarantee_line(scenario, table: pd.DataFrame) -> str:
    """When runs froze under avoid-deadlocks on a layout outside its guarantee: which places put it
    outside and the remedy (check and run say the same); '' otherwise."""
    if scenario.simulation.traffic_control != "avoid-deadlocks" or not (table["halted_runs"] > 0).any():
        return ""
    from ..sim.control import guarantee_problems, guarantee_remedy

    problems = guarantee_problems(scenario)
    if not problems:
        return ""
    return ("the layout is outside avoid-deadlocks' guarantee (" + "; ".join(problems) + f"), which is why runs "
            f"can freeze; {guarantee_remedy(scenario.simulation.on_gridlock)}")


def shortfall_reason(table: pd.DataFrame, robots: int) -> str:
    """Why a fleet of ``robots`` serves too few of the tasks offered, in words: too few robots when a larger
    fleet tried serves more tasks per hour; the network when the best tried is this fleet or a smaller one
    (more robots serve no more) and the largest tried is past it."""
    row = table[table["robots"] == robots]
    if len(row) and int(row["halted_runs"].iloc[0]) > 0:
        return (f"{int(row['halted_runs'].iloc[0])} of its {int(row['replications'].iloc[0])} runs froze — halted by a "
                "deadlock or gridlock nothing cleared, after which nothing is served")
    best = _best(table)
    if best is None:
        return "every fleet size tried froze" if all_froze(table) else "no task served"
    if int(best["robots"]) > robots:
        return f"too few robots for the task rate: {int(best['robots'])} robots serve {best['tasks_per_hour']:.1f} tasks/h"
    if congestion_limited(table):
        return (f"not for want of robots: the most served is {best['tasks_per_hour']:.1f} tasks/h, with "
                f"{int(best['robots'])} robots, and larger fleets serve no more — congestion limits it (the "
                "robots and their empty trips in each other's way)")
    frozen = froze_beyond(table, int(best["robots"]))
    if frozen:
        return (f"the most served without a freeze is {best['tasks_per_hour']:.1f} tasks/h, with "
                f"{int(best['robots'])} robots; the larger fleets tried ({', '.join(map(str, frozen))} robots) froze, "
                "so whether more robots would serve more is not known: remove the freezes first (`robotraffic check` "
                "names the places outside the avoid-deadlocks guarantee)")
    return "the largest fleet tried: try larger fleets to tell whether robots or the network limit it"


def offered_per_hour(scenario) -> float | None:
    """Tasks offered per hour (fleet mode without a backlog: the arrival rate), None with a backlog."""
    cfg = scenario.simulation
    return None if cfg.fleet.backlog else 3600.0 * cfg.arrival_rate


def none_serves(table: pd.DataFrame, scenario) -> float | None:
    """The tasks offered per hour when no fleet size tried served :data:`~.sim_tables.SERVED_SHARE` of them,
    else None (and None with a backlog, where nothing is offered in excess)."""
    from .sim_tables import SERVED_SHARE

    offered = offered_per_hour(scenario)
    if offered is None or not len(table) or not (table["served_share"] < SERVED_SHARE).all():
        return None
    return offered


def fleet_size_figure(path: Path, name: str, table: pd.DataFrame, knee: int | None,
                      offered: float | None = None) -> None:
    """Tasks served per hour against fleet size, 95 % intervals; frozen points, the knee and (without a
    backlog) the tasks offered per hour marked."""
    from .figures import plt

    t = table[table["tasks_per_hour"].notna()].sort_values("robots")
    x = t["robots"].to_numpy(dtype=float)
    y = t["tasks_per_hour"].to_numpy(dtype=float)
    lo = t["ci_low"].to_numpy(dtype=float)
    hi = t["ci_high"].to_numpy(dtype=float)
    yerr = np.vstack([np.nan_to_num(y - lo), np.nan_to_num(hi - y)])
    fig, ax = plt.subplots(figsize=(6.5, 4.2), dpi=110)
    ax.errorbar(x, y, yerr=yerr, marker="o", capsize=3, label="mean, 95 % t-interval over replications")
    bad = ((t["gridlocks"] > 0) | (t["halted_runs"] > 0)).to_numpy()
    if bad.any():
        ax.plot(x[bad], y[bad], "x", color="tab:red", markersize=10, mew=2, label="runs froze (gridlock or halt)")
    if knee is not None:
        ax.axvline(knee, color="0.5", linestyle=":", label=f"knee: {knee} robots")
    if offered is not None:
        ax.axhline(offered, color="tab:green", linestyle="--", lw=1, label=f"tasks offered: {offered:.1f} per hour")
    ax.set_xlabel("fleet size [robots]")
    ax.set_ylabel("tasks served per hour [tasks/h]")
    top = float(np.nanmax(np.concatenate([y, hi, [offered or 0.0]]))) if len(y) else 1.0
    ax.set_ylim(-0.04 * max(top, 1.0), 1.08 * max(top, 1.0))  # room for markers at 0 (a fleet that froze)
    ax.set_title(f"{name}: tasks served per hour against fleet size", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _beyond_knee(table: pd.DataFrame, verdict: dict) -> str:
    """What robots beyond the knee do: add little, or (the largest fleet serving fewer tasks per hour than the
    best) take throughput away."""
    t = table[table["tasks_per_hour"].notna()].sort_values("robots")
    last = t.iloc[-1]
    if int(last["robots"]) > verdict["best"] and last["tasks_per_hour"] < 0.98 * verdict["best_tph"]:
        drop = 100 * (1 - last["tasks_per_hour"] / verdict["best_tph"])
        why = ("its runs froze" if last["halted_runs"] > 0 else "and the waits grow"
               if last["mean_wait"] > float(table.loc[table["robots"] == verdict["best"], "mean_wait"].iloc[0])
               else "")
        return (f"robots beyond the best add nothing: with {int(last['robots'])} robots tasks/h fall to "
                f"{last['tasks_per_hour']:.1f} ({drop:.0f} % fewer)" + (f", {why}." if why else "."))
    return "robots beyond it add little throughput."


def write_fleet_size_report(dest: str | Path, scenario, result: SweepResult, table: pd.DataFrame, *,
                            argv: list[str], figures: bool = True, wall_seconds: float = 0.0,
                            executor: str = "local", workers: int = 1, settings: list | None = None) -> Path:
    """Write the fleet-size report folder atomically; ``settings``: the command's ``--set`` changes (key, the
    file's value, the value), named under the title and kept in the manifest."""
    dest = Path(dest)
    verdict = knee_and_collapse(table)
    cfg = scenario.simulation
    with atomic_folder(dest) as tmp:
        write_csv(tmp / "fleet_size.csv", FLEET_SIZE_COLUMNS, _frame_rows(table[FLEET_SIZE_COLUMNS]))
        write_csv(tmp / "sweep.csv", list(result.runs.columns), _frame_rows(result.runs))
        write_csv(tmp / "sweep_failures.csv", list(result.failures.columns), _frame_rows(result.failures))
        lines = [f"# Fleet size of {scenario.name}", ""]
        if settings:
            from . import settings_paragraph

            lines += [settings_paragraph(settings), ""]
        frozen = table[(table["gridlocks"] > 0) | (table["halted_runs"] > 0)]
        if len(frozen):
            lines += ["**Warning: the traffic froze at "
                      + "; ".join(f"{int(r.robots)} robots ({int(r.gridlocks)} freeze(s), {int(r.halted_runs)} of "
                                  f"{int(r.replications)} runs halted)" for r in frozen.itertuples())
                      + ".** A run halted by a freeze serves nothing after it: its tasks/h count the whole shift, "
                      "and a fleet size with halted runs is no knee (`halted`, `gridlocks`, `gridlock_time` per run in "
                      "`sweep.csv`).", ""]
        from .sim_tables import SERVED_SHARE, pct

        short = table[table["served_share"] < SERVED_SHARE]  # NaN (a backlog) compares False
        if len(short):
            lines += ["**Warning: the fleet does not keep up with the tasks offered at "
                      + "; ".join(f"{int(r.robots)} robots ({pct(r.served_share)} of the tasks that arrived "
                                  f"were served: {shortfall_reason(table, int(r.robots))})" for r in short.itertuples())
                      + ".** Tasks pile up there: its waits and tasks/h are those of a saturated fleet, not of the "
                      "traffic offered (`served_share` in `fleet_size.csv`).", ""]
            offered = none_serves(table, scenario)
            best = _best(table)
            if offered is not None:
                lines += [f"**No fleet size tried serves the {offered:.1f} tasks/h offered**"
                          + (f" — and more robots than {int(best['robots'])} do not help (the larger fleets tried "
                             "served no more): past that, congestion, not the number of robots, is the limit."
                             if congestion_limited(table) else
                             " — and every fleet size tried froze: deadlocks or gridlocks, not the number of robots, "
                             "are the limit (see the layout's capacities and `robotraffic check`)."
                             if all_froze(table) else
                             " — and the larger fleets tried froze: deadlocks or gridlocks, not the number of robots, "
                             "are the limit (see the layout's capacities and `robotraffic check`)."
                             if best is not None and froze_beyond(table, int(best["robots"]))
                             else ": try larger fleets."), ""]
        from ..layout_checks import oversized_fleets

        places, big = oversized_fleets(scenario.network, table["robots"])
        if big:
            lines += [f"**Note: {', '.join(f'{n:,}' for n in big)} robots for a network of {places} places** (section "
                      "lanes and capacity-limited nodes): at most that many drive at once, the others wait at their "
                      "docks, which the simulation lets hold any number — such a fleet is not one a hall can park.", ""]
        reps = sorted({int(n) for n in table["replications"]})
        lines += [
            f"Fleet sizes {', '.join(str(int(n)) for n in table['robots'])} robots, "
            f"{'/'.join(map(str, reps))} replication(s) each, "
            f"{'%g s simulated' % cfg.effective_duration if cfg.effective_duration else '%d trips' % (cfg.trips or 0)} "
            f"(warm-up {cfg.warmup:g} s excluded), traffic control {cfg.traffic_control}; "
            f"{len(result.runs)} runs completed, {len(result.failures)} failed"
            + (" — **interrupted**: the finished runs are kept" if result.interrupted else "") + ".",
            f"Executor {executor}, {workers} worker(s); wall clock {wall_seconds:.1f} s up to the report (writing it "
            "and its figures not counted).",
            "",
            "Tasks served are the loaded trips (a robot carrying a task to its destination) completed after the "
            "warm-up; the empty trips to a task's origin do not count. Tasks/h is their number per hour of "
            "simulated time after the warm-up, averaged over replications; the interval is the 95 % Student-t "
            "interval over replications (none for a single replication), its lower end clipped at 0 because "
            "a throughput cannot be negative. Replication r of every fleet size uses the same random streams "
            "(common random numbers), so fleet sizes are compared on the same tasks.",
            "",
            "| robots | replications | tasks/h (95 % CI) | served / offered | mean trip time [s] | mean wait [s] "
            "| gridlocks | halted runs |",
            "|---:|---:|---:|---:|---:|---:|---:|---:|",
        ]
        for r in table.itertuples():
            ci = "" if math.isnan(r.ci_low) else f" ({r.ci_low:.1f}, {r.ci_high:.1f})"
            share = "—" if not np.isfinite(r.served_share) else pct(r.served_share)
            lines.append(f"| {int(r.robots)} | {int(r.replications)} | {_num(r.tasks_per_hour)}{ci} | {share} | "
                         f"{_num(r.mean_trip_time)} | {_num(r.mean_wait, 2)} | {int(r.gridlocks)} | {int(r.halted_runs)} |")
        lines += ["", "Served / offered: the tasks served after the warm-up over the tasks that arrived after it "
                  "(means over replications; — with a backlog, where a task is drawn whenever a robot is free); "
                  f"below {100 * SERVED_SHARE:.0f} % the fleet is too small for the task rate. Mean trip time and "
                  "wait: the mean over replications of each run's mean, loaded and empty trips (`robotraffic run` "
                  "pools the trips of all replications instead, so its figure differs a little).", ""]
        if verdict["knee"] is None:
            lines.append("**Knee: none** — " + ("every fleet size tried had runs halted by a deadlock or gridlock "
                                                "(below), so none is a recommendation." if all_froze(table)
                                                else "no fleet size served any task."))
        else:
            lines.append(
                f"**Knee: {verdict['knee']} robots** — the smallest fleet whose tasks/h "
                f"({verdict['knee_tph']:.1f}) is within 5 % of the best ({verdict['best_tph']:.1f} tasks/h with "
                f"{verdict['best']} robots); "
                + (knee_words(table, verdict) + "."
                   if froze_beyond(table, verdict["knee"]) else
                   ("it is the largest fleet tested, but it serves the tasks offered (served / offered "
                    f"{100 * verdict['knee_share']:.0f} %): the task rate, not the fleet, sets the throughput."
                    if verdict["knee_share"] >= SERVED_SHARE else
                    "it is the largest fleet tested and tasks/h may still rise: try larger fleets.")
                   if verdict["knee"] == int(table["robots"].max())
                   else _beyond_knee(table, verdict)))
        lines.append("")
        why = guarantee_line(scenario, table)
        if why:
            lines += [f"**Why runs froze:** {why[0].upper()}{why[1:]}.", ""]
        if verdict["collapse"] or verdict["frozen"]:
            what = []
            if verdict["collapse"]:
                what.append(f"after the best, {', '.join(map(str, verdict['collapse']))} robots serve more than 20 % "
                            "fewer tasks per hour than the best: the fleet gets in its own way")
            if verdict["frozen"]:
                halted = [n for n in verdict["frozen"] if int(table.loc[table["robots"] == n, "halted_runs"].iloc[0]) > 0]
                cleared = [n for n in verdict["frozen"] if n not in halted]
                if halted:
                    what.append(f"at {', '.join(map(str, halted))} robots runs halted by a freeze")
                if cleared:
                    what.append(f"at {', '.join(map(str, cleared))} robots the traffic gridlocked and operator moves "
                                "cleared it (on_gridlock: clear: the runs went on, with robots moved by hand — their "
                                "tasks/h are those of a fleet with an operator at hand)")
            only_cleared = not verdict["collapse"] and all(
                int(table.loc[table["robots"] == n, "halted_runs"].iloc[0]) == 0 for n in verdict["frozen"])
            lines.append(("**Freezes cleared by hand:** " if only_cleared else "**Collapse:** ") + "; ".join(what) + ".")
        else:
            lines.append("No collapse: no fleet size after the best serves more than 20 % fewer tasks per hour, "
                         "and no run gridlocked or halted.")
        if figures and table["tasks_per_hour"].notna().any():
            (tmp / "figures").mkdir()
            fleet_size_figure(tmp / "figures" / "fleet_size.png", scenario.name, table, verdict["knee"],
                              offered_per_hour(scenario))
            lines += ["", "![Tasks per hour against fleet size](figures/fleet_size.png)", "",
                      "*Tasks served per hour against fleet size, 95 % intervals over replications: the curve "
                      "flattens at the knee; a drop after the best, or a red cross, is where the fleet jams.*"]
        if len(result.failures):
            lines += ["", "Failed runs (parameters, replication, seed, error):", ""]
            for d in result.failures.to_dict("records"):
                lines.append("- " + ", ".join(f"{k}={v}" for k, v in d.items()))
        lines += ["", "Files: `fleet_size.csv` (one row per fleet size), `sweep.csv` (one row per run, the columns of "
                  f"`robotraffic sweep --set {FLEET_KEY}=...`), `sweep_failures.csv`.",
                  "", "## Reproduce", "", f"`robotraffic {' '.join(argv)}`", ""]
        (tmp / "summary.md").write_text("\n".join(lines), encoding="utf-8")
        (tmp / "manifest.json").write_text(json.dumps({
            "scenario": scenario.name, "seed": scenario.seed, "command": argv, "metrics": METRICS,
            **({"settings": {k: v for k, _, v in settings}} if settings else {}),
            "knee": verdict["knee"], "collapse": verdict["collapse"], "frozen": verdict["frozen"],
            "timings_seconds": {"fleet_size": round(wall_seconds, 3)}, "executor": executor, "workers": workers,
        }, indent=2) + "\n", encoding="utf-8")
    return dest
