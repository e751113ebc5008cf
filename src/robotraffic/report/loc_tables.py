"""Position-error CSVs (uncertainty.csv, speed_limits.csv, fix_points.csv) and their summary."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..localization.study import SPEED_LIMIT_COLUMNS, UNCERTAINTY_COLUMNS, Studies
from ..planning import MIN_USEFUL_SPEED
from .csvio import write_csv
from .markdown import table

__all__ = ["write_loc_csvs", "loc_markdown", "write_loc_figures"]


def write_loc_csvs(folder: Path, studies: Studies) -> None:
    write_csv(folder / "uncertainty.csv", UNCERTAINTY_COLUMNS, studies.uncertainty_rows())
    write_csv(folder / "speed_limits.csv", SPEED_LIMIT_COLUMNS, studies.speed_limits)
    write_csv(folder / "fix_points.csv", FIX_COLUMNS,
              (fix_row(res.path, f, studies) for res in studies.results for f in res.fixes))


FIX_COLUMNS = ["path", "s", "x", "y", "landmarks", "angle", "sigma_across_before", "sigma_across_after"]
"""fix_points.csv: where each fix was taken (metres), the landmarks it ranged (ids, space-separated), the angle
between the two lines of sight at the robot (degrees; 90 is the best geometry, near 0 or 180 a poor one;
empty for a single range), and σ across the course before and after it (metres)."""


def fix_row(path: str, fix: tuple, studies: Studies) -> tuple:
    """One row of fix_points.csv from a fix of :class:`~robotraffic.localization.paths.StudyResult`."""
    s, x, y, used, before, after = fix
    ids = studies.landmark_ids
    names = " ".join(ids[i] if i < len(ids) else str(i) for i in used)
    angle: float | str = ""
    if len(used) == 2 and len(ids) > max(used):
        angle = _sight_angle((x, y), studies.landmark_xy[used[0]], studies.landmark_xy[used[1]])
    # positions to the nanometre: cos(π/2) puts a robot at x = 6.1e-17 m on a path along the y axis
    return (path, s, round(float(x), COORD_DECIMALS) + 0.0, round(float(y), COORD_DECIMALS) + 0.0, names, angle,
            before, after)


COORD_DECIMALS = 9
"""Decimals of the metres of fix positions in fix_points.csv (a nanometre): below it a coordinate is rounding."""


def _sight_angle(at, p, q) -> float | str:
    """Degrees between the lines of sight from ``at`` to ``p`` and to ``q`` (0-180)."""
    u = np.subtract(p, at)
    v = np.subtract(q, at)
    nu, nv = float(np.hypot(*u)), float(np.hypot(*v))
    if nu == 0 or nv == 0:
        return ""
    c = float(np.clip(np.dot(u, v) / (nu * nv), -1.0, 1.0))
    return float(np.degrees(np.arccos(c)))


def write_loc_figures(folder: Path, scenario, studies: Studies) -> dict[str, list[tuple[str, str]]]:
    """Figures per path; returns path id -> [(file, caption)]."""
    from .figures import ellipses, map_matrix_image, sigma_profile

    tol = scenario.localization.tolerance.across
    out: dict[str, list[tuple[str, str]]] = {}
    for res in studies.results:
        pid = res.path
        xy, _ = studies.paths[pid].at(np.linspace(0, studies.paths[pid].length, 400))
        figs = []
        f = f"figures/ellipses_{pid}.png"
        ellipses(folder / f, scenario, res, xy, f"{pid}: 3σ ellipses at the measurement points ({res.speed:g} m/s)")
        figs.append((f, "Ellipses at each measurement: before it (orange), after a two-landmark fix (blue), after a "
                     "single landmark's range where only one is in view (purple dash-dot: it shrinks the error along "
                     "that line of sight only), and red dashed where no fix was possible (no landmark in view, or no "
                     "usable pair), so the error keeps growing; look where they widen across the course."))
        f = f"figures/sigma_{pid}.png"
        sigma_profile(folder / f, [res], [f"{res.speed:g} m/s"], tol, f"{pid}: σ against distance (dead reckoning between fixes)")
        figs.append((f, "Dead reckoning grows the error between fixes; compare σ across with the tolerance line."))
        slow = studies.slow.get(pid, [])
        if slow:
            f = f"figures/slowing_{pid}.png"
            triggered = len(slow) > 2 and slow[0].speed == res.speed  # its full-speed run fixes every period here
            runs = slow if triggered else [res, *slow]
            sigma_profile(folder / f, runs, [f"{r.speed:g} m/s" for r in runs], tol,
                          f"{pid}: effect of slowing down (fix every {res.period:g} s)")
            figs.append((f, "Slower driving puts the fixes closer together and keeps σ across lower (Fig. 9)."
                         + (" The path is triggered, but every curve here fixes every period — the rule the speed "
                            "limits use — so that the speeds compare under one rule." if triggered else "")))
        if pid in studies.maps:
            freq, extent, *along = studies.maps[pid]
            f = f"figures/map_matrix_{pid}.png"
            map_matrix_image(folder / f, scenario, freq, extent, xy, f"{pid}: map matrix", tolerance=tol,
                             along=tuple(along) if along else None)
            figs.append((f, "Where the realised trajectories run: a wide band means a large position error. Top: "
                         "the hall, zoomed to the visited cells; bottom: the same trajectories on cells of the same size "
                         "along the path and across it (offset in cm), where a narrow band is still visible."))
        out[pid] = figs
    return out


def loc_markdown(scenario, studies: Studies, figures: dict[str, list[tuple[str, str]]],
                 speed_caps: tuple[dict, list] | None = None, overlay: bool = True) -> str:
    """The position-error part of ``summary.md``; ``speed_caps``: the binding section caps and the
    sections no speed helps (:func:`robotraffic.planning.binding_speed_limits`, computed by the study);
    ``overlay``: whether this report writes ``speed_limits_overlay.yaml`` (``run`` does, ``uncertainty``
    does not)."""
    loc = scenario.localization
    rb = studies.robot
    lines = [
        "## Position error along the planned paths",
        "",
        f"Error model **{rb.error_model}**, fix **{rb.fix}**; two ranges (σ = {rb.range_sensor.sigma:g} m, "
        f"within {rb.range_sensor.max_range:g} m, line of sight) every {rb.range_sensor.period:g} s; "
        f"odometry noise k = {rb.odometry_noise.k_left:g} / {rb.odometry_noise.k_right:g} m²/m, "
        f"wheel base {rb.wheel_base:g} m (a path's own `period` overrides the sensor's; the table gives each). "
        f"Tolerance across the course: {loc.tolerance.across:g} m (1σ)"
        + (f"; `tolerance.along` ({loc.tolerance.along:g} m) is not a rule of the speed limits, which keep σ across "
           "only — σ along is in the table and `uncertainty.csv`" if getattr(loc.tolerance, "along", None) else "")
        + ".",
        "",
        *([] if scenario.robot is not None else [
            "**The scenario has no `robot:` section**, so these are the default robot's errors (`robotraffic schema` "
            "gives its wheel, encoder, odometry-noise and range-sensor values); add your robot's for figures that "
            "mean something for your fleet.", ""]),
        "| path | length [m] | speed [m/s] | period [s] | fixes | max σ across [m] | max σ along [m] | share of the path over "
        "tolerance | v_max [m/s] |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    vmax = {(r[0], r[1]): r[4] for r in studies.speed_limits}
    warnings = getattr(studies, "warnings", [])
    if warnings:
        lines[2:2] = [*(f"**Warning: {w}.**" for w in warnings), ""]
    for res in studies.results:
        rows = res.rows
        s = np.array([r[1] for r in rows])
        across = np.array([r[8] for r in rows])
        along = np.array([r[7] for r in rows])
        over = float(np.mean(across > loc.tolerance.across)) if len(rows) else 0.0
        spec = next((p for p in loc.paths if p.id == res.path), None)
        period = (spec.period if spec is not None and spec.period else rb.range_sensor.period)
        trig = " (triggered)" if spec is not None and spec.trigger else ""
        v = vmax.get(("path", res.path), float("nan"))
        lines.append(
            f"| {res.path} | {studies.paths[res.path].length:.1f} | {res.speed:g} | {period:g}{trig} | {len(res.fixes)} | "
            f"{across.max():.4f} | {along.max():.4f} | {over:.1%} | {'none' if v == 0 else f'{v:.3f}'} |"
        )
        del s
    no_path = [res.path for res in studies.results if vmax.get(("path", res.path)) == 0]
    if not scenario.network.landmarks:
        lines[2:2] = ["**The scenario has no landmarks** (`network.landmarks`): no fix is possible, so σ across grows "
                      "with the distance driven on every path and section, and no speed keeps it under the "
                      "tolerance — v_max is none everywhere; place landmarks (`robotraffic plan-landmarks`).", ""]
    if no_path:
        lines += ["", f"No speed meets the tolerance on {len(no_path)} path(s): {', '.join(no_path)} (v_max none: σ across "
                  "stays over the tolerance at every speed studied) — add a landmark in view of them."]
    if any(p.trigger for p in loc.paths):
        lines += ["", "A triggered path fixes as soon as σ across reaches the tolerance, so it runs just over it between "
                  "the trigger and the measurement; its v_max is that of a fix every period (the rule the speed limits "
                  "use), not of the trigger."]
    if any(r[0] == "section" for r in studies.speed_limits):
        caps, hopeless = speed_caps if speed_caps is not None else ({}, [])
        vmax_sec = {r[1]: r[4] for r in studies.speed_limits if r[0] == "section"}
        binding = sorted(caps, key=lambda sid: (vmax_sec[sid], sid))
        lines += ["", "Binding speed limits on road sections (the largest speed keeping σ across under the tolerance, "
                  "where it is below the speed driven there; "
                  + ("written to `speed_limits_overlay.yaml`" if overlay else
                     "`robotraffic run` writes them to `speed_limits_overlay.yaml`") + "):", ""]
        lines += table("| section | v_max [m/s] | cap [m/s] |", "|---|---:|---:|",
                       [f"| {sid} | {vmax_sec[sid]:.3f} | {caps[sid]:.2f}"
                        + (f" (below {MIN_USEFUL_SPEED:g} m/s: a landmark is the better remedy)"
                           if caps[sid] < MIN_USEFUL_SPEED else "") + " |" for sid in binding[:8]],
                       ("No section needs a speed cap: every section's study (a pass from a fix-sized error at the speed "
                        "driven there) meets the tolerance.")
                       if not hopeless else "No speed cap would help any other section: each either meets the "
                       "tolerance at the speed driven there or meets it at no speed (below).")
        if len(binding) > 8:
            lines += ["", f"… and {len(binding) - 8} more (`speed_limits.csv`)."]
        if hopeless:
            lines += ["", f"No speed meets the tolerance: add a landmark — {len(hopeless)} section(s): "
                      + ", ".join(hopeless) + " (v_max = 0 in `speed_limits.csv`)."]
    for pid, figs in figures.items():
        for f, caption in figs:
            lines += ["", f"![{pid}]({f})", "", f"*{caption}*"]
    lines += ["", "Files: `uncertainty.csv` (dense σ along the paths, `event` = predict / fix / no-fix), "
              "`speed_limits.csv`, `fix_points.csv`."]
    return "\n".join(lines)
