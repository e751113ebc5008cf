"""critical_points.csv, the speed-limit overlay and the planning part of summary.md."""

from __future__ import annotations

from pathlib import Path

import yaml

from ..localization.violation import DEFINITION
from ..planning import CRITICAL_COLUMNS, RULE_APPLIED, RULE_CORRIDOR, RULE_TOLERANCE
from .markdown import table
from .csvio import write_csv

__all__ = ["write_plan_files", "plan_markdown"]


def write_plan_files(folder: Path, rows: list[tuple], rules: dict[str, tuple[float, str]]) -> None:
    """``critical_points.csv`` and ``speed_limits_overlay.yaml``: the caps of ``rules``
    (:func:`robotraffic.planning.speed_overlay_rules`), each with a comment naming the rule that set it."""
    write_csv(folder / "critical_points.csv", CRITICAL_COLUMNS, rows)
    body = "speed_limits: {}\n" if not rules else "speed_limits:\n" + "".join(
        "  " + yaml.safe_dump({k: v}, default_flow_style=False).strip() + f"  # {rule}\n"
        for k, (v, rule) in sorted(rules.items()))
    kept = any(rule == RULE_APPLIED for _v, rule in rules.values())
    (folder / "speed_limits_overlay.yaml").write_text(
        "# Speed caps from two rules, the lower where both cap a section (the comment names the one that set it):\n"
        f"#   {RULE_TOLERANCE}\n#   {RULE_CORRIDOR}\n"
        + (f"# and the caps of the overlay applied:\n#   {RULE_APPLIED}\n" if kept else "")
        + "# apply with: robotraffic run SCENARIO --overlay THIS_FILE\n" + body, encoding="utf-8")


def plan_markdown(rows: list[tuple], rules: dict[str, tuple[float, str]], k: int = 10,
                  default_robot: bool = False, empty_line: str = "") -> str:
    """The summary's critical points and the overlay's caps by rule (``rules``: as :func:`write_plan_files`);
    ``empty_line``: fleet mode's sentence on the empty trips ξ leaves out (``sim_tables.empty_trips_line``)."""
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
    if empty_line:
        lines += [empty_line, ""]
    if default_robot:
        lines += ["**The scenario has no `robot:` section**, so p_violation is that of the default robot "
                  "(`robotraffic schema` gives its wheel, encoder, odometry-noise and range-sensor values); "
                  "add your robot's for recommendations that mean something for your fleet.", ""]
    lines += table("| rank | type | element | ξ | p_violation | score | recommendation |",
                   "|---:|---|---|---:|---:|---:|---|",
                   [f"| {i} | {r[0]} | {r[1]} | {r[2]:.4f} | {r[3]:.2e} | {r[4]:.2e} | {r[5]} |"
                    for i, r in enumerate(rows[:k], 1)],
                   "No critical points: no node or section carries load.")
    by_rule: dict[str, int] = {}
    for _v, rule in rules.values():
        by_rule[rule.split(":")[0]] = by_rule.get(rule.split(":")[0], 0) + 1
    lines += ["", f"{len(rules)} speed cap(s) written to `speed_limits_overlay.yaml`"
              + (" (" + ", ".join(f"{n} kept from the overlay applied" if r == "applied" else f"{n} by the {r} rule"
                                  for r, n in sorted(by_rule.items())) + ")" if rules else "")
              + "; `robotraffic run SCENARIO --overlay speed_limits_overlay.yaml` measures their cost in throughput. "
              "Two rules cap speeds, and the overlay takes the lower cap where both apply (each cap's comment names "
              "its rule, or that it was kept from the overlay applied): the recommendations above follow the corridor rule (3σ across within half the section "
              "width, the violation this table ranks), the speed-limit study the tolerance rule (σ across at most "
              "`localization.tolerance.across`). A section can therefore need no action here and still be capped "
              "by the tolerance, or be capped here where no speed meets the tolerance.",
              "", "File: `critical_points.csv`."]
    return "\n".join(lines)
