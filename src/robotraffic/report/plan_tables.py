"""critical_points.csv, the speed-limit overlay and the planning part of summary.md."""

from __future__ import annotations

from pathlib import Path

import yaml

from ..localization.violation import DEFINITION
from ..planning import CRITICAL_COLUMNS, speed_overlay
from .markdown import table
from .csvio import write_csv

__all__ = ["write_plan_files", "plan_markdown"]


def write_plan_files(folder: Path, rows: list[tuple], limits: dict[str, float] | None = None) -> None:
    """``critical_points.csv`` and ``speed_limits_overlay.yaml`` (the critical points' caps and the
    binding section limits of the speed-limit study, ``limits``)."""
    write_csv(folder / "critical_points.csv", CRITICAL_COLUMNS, rows)
    overlay = speed_overlay(rows, limits)
    (folder / "speed_limits_overlay.yaml").write_text(
        "# Speed caps from the critical points and the binding section limits of speed_limits.csv;\n"
        "# apply with: robotraffic run SCENARIO --overlay THIS_FILE\n"
        + yaml.safe_dump(overlay, sort_keys=True), encoding="utf-8")


def plan_markdown(rows: list[tuple], k: int = 10, limits: dict[str, float] | None = None,
                  default_robot: bool = False) -> str:
    lines = [
        "## Critical points and recommendations",
        "",
        "Nodes and sections ranked by traffic load ξ × probability that the across-track position error "
        "exceeds half the section width (or 3 × the tolerance) at the driving speed. Landmarks belong where "
        "the load is high and the error large (§2, §3.3).",
        "",
        f"Definition ({'the same in `position_error.csv`'}): {DEFINITION}. Here the pass is the section study "
        "(a robot entering with a fix-sized covariance at its driving speed); the fleet table averages over the "
        "simulated passes, so the two agree where the robots enter as the study assumes.",
        "",
    ]
    if default_robot:
        lines += ["**The scenario has no `robot:` section**, so p_violation is that of the default robot "
                  "(`robotraffic schema` gives its wheel, encoder, odometry-noise and range-sensor values); "
                  "add your robot's for recommendations that mean something for your fleet.", ""]
    lines += table("| rank | type | element | ξ | p_violation | score | recommendation |",
                   "|---:|---|---|---:|---:|---:|---|",
                   [f"| {i} | {r[0]} | {r[1]} | {r[2]:.4f} | {r[3]:.2e} | {r[4]:.2e} | {r[5]} |"
                    for i, r in enumerate(rows[:k], 1)],
                   "No critical points: no node or section carries load.")
    caps = speed_overlay(rows, limits)["speed_limits"]
    lines += ["", f"{len(caps)} speed cap(s) written to `speed_limits_overlay.yaml`; "
              "`robotraffic run SCENARIO --overlay speed_limits_overlay.yaml` measures their cost in throughput.",
              "", "File: `critical_points.csv`."]
    return "\n".join(lines)
