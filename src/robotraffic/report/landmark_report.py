"""The report of ``robotraffic plan-landmarks``: the improved scenario and a before/after comparison."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from ..loads.result import section_loads
from ..localization.violation import DEFINITION
from ..planning import CRITICAL_COLUMNS
from .markdown import table
from .csvio import write_csv
from .folder import atomic_folder

__all__ = ["write_landmark_report"]


def _before_after_figure(path: Path, scenario, net, res, new, crit_before, crit_after) -> None:
    """Two panels on one scale: sections by load × violation probability before and after the plan,
    with the obstacles (racks), node names, and the landmarks (existing and planned) by name."""
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Polygon

    from .figures import map_labels, marker_scale, plt, section_segments

    fwd, bwd = section_loads(net, res.arc_traversals)
    xi = fwd + bwd
    pb = {r[1]: r[3] for r in crit_before if r[0] == "section"}
    pa = {r[1]: r[3] for r in crit_after if r[0] == "section"}
    old = [(m.id, m.x, m.y) for m in scenario.network.landmarks]
    planned = [(m["id"], m["x"], m["y"]) for m in new]
    # the drawing's extent: network, obstacles, landmarks, plus a margin; nothing else
    pts = [net.xy] + [np.array(p, dtype=float) for p in scenario.network.obstacles]
    pts += [np.array([[x, y] for _, x, y in old + planned], dtype=float).reshape(-1, 2)]
    allp = np.vstack(pts)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    margin = 0.06 * float(max(hi - lo)) + 1.0
    lo, hi = lo - margin, hi + margin
    span = hi - lo
    panel_w = 5.2
    panel_h = float(np.clip(panel_w * span[1] / span[0], 2.2, 8.0))
    # a flat hall: widen the y range to the panel's shape rather than leave the figure empty around it
    centre = (lo + hi) / 2
    span = np.maximum(span, np.array([span[1] * panel_w / panel_h, span[0] * panel_h / panel_w]))
    lo, hi = centre - span / 2, centre + span / 2
    fig, axes = plt.subplots(1, 2, figsize=(2 * panel_w + 1.6, panel_h + 1.1), dpi=100, sharex=True, sharey=True,
                             layout="constrained")
    scale = float(np.array([xi[s.index] * pb.get(s.id, 0.0) for s in net.sections]).max(initial=0))
    scale = scale if scale > 1e-12 else 1.0  # nothing at risk: a plain 0-1 scale, not 1e-12
    box = {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "0.6", "lw": 0.4, "alpha": 0.9}
    for ax, probs, title, extra in ((axes[0], pb, "before", []), (axes[1], pa, "after", planned)):
        for poly in scenario.network.obstacles:
            ax.add_patch(Polygon(np.array(poly), closed=True, facecolor="0.85", edgecolor="0.5", zorder=0,
                                 gid="obstacle"))
        vals = np.array([xi[s.index] * probs.get(s.id, 0.0) for s in net.sections])
        lc = LineCollection(section_segments(net), array=vals, cmap="inferno_r",
                            linewidths=2 + 6 * np.minimum(vals / scale, 1.0), zorder=1)
        lc.set_clim(0, scale)
        ax.add_collection(lc)
        ax.scatter(net.xy[:, 0], net.xy[:, 1], s=14 * marker_scale(net), c="k", zorder=2)
        labelled, left_out = map_labels(net)
        for i in labelled:
            ax.annotate(net.node_ids[i], net.xy[i], xytext=(5, 5), textcoords="offset points", fontsize=7, zorder=5,
                        bbox=box, gid="node-label")
        if left_out:
            ax.text(0.005, 0.005, left_out, transform=ax.transAxes, fontsize=7, color="0.35", ha="left", va="bottom",
                    zorder=6)
        if old:
            ax.scatter([x for _, x, _ in old], [y for _, _, y in old], marker="*", s=120, c="tab:blue",
                       label="landmark", zorder=3)
        if extra:
            ax.scatter([x for _, x, _ in extra], [y for _, _, y in extra], marker="*", s=220, c="tab:green",
                       edgecolors="k", label="planned landmark", zorder=4)
        pt = span[0] / (panel_w * 72.0)  # metres per typographic point, about (the panel is panel_w inches wide)
        taken = [net.xy[i] + np.array([5 + 3.5 * len(nid), 8]) * pt for i, nid in enumerate(net.node_ids)]
        taken += [net.xy[i] for i in range(len(net.node_ids))]
        for lid, x, y in old + list(extra):
            offset = _label_offset(np.array([x, y]), len(lid), taken, pt)
            taken.append(np.array([x, y]) + (np.array(offset) + [3.5 * len(lid), 4]) * pt)
            ax.annotate(lid, (x, y), xytext=offset, textcoords="offset points", fontsize=7, zorder=5,
                        color="tab:green" if (lid, x, y) in extra else "tab:blue", bbox=box, gid="landmark-label")
        ax.set_title(title if not extra else f"{title}: {len(extra)} planned landmark(s)", fontsize=10)
        ax.set_xlabel("x [m]")
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal", adjustable="box")
        if ax.get_legend_handles_labels()[0]:  # below the panel: inside it hides node labels
            ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, frameon=False)
    axes[0].set_ylabel("y [m]")
    cax = axes[1].inset_axes([1.04, 0.0, 0.035, 1.0])  # exactly as tall as the panel, clear of its labels
    cb = fig.colorbar(lc, cax=cax)
    cb.set_label("ξ · p_violation", fontsize=9, labelpad=6)
    fig.suptitle("Road sections by traffic load ξ × violation probability, one colour scale for both panels",
                 fontsize=10)
    fig.savefig(path, bbox_inches="tight", pad_inches=0.1)
    plt.close(fig)


LABEL_OFFSETS = ((6, -12), (-8, -14), (6, 6), (-14, 6), (8, -3), (-16, -3))
"""Where a landmark's label may go, in points from its star (below right first, as before)."""


def _label_offset(at: np.ndarray, chars: int, taken: list, pt: float) -> tuple[int, int]:
    """The offset of :data:`LABEL_OFFSETS` whose label centre (``chars`` characters of 7-point text) lies
    farthest from the centres already ``taken`` (node labels, nodes, earlier landmark labels), metres."""
    if not taken:
        return LABEL_OFFSETS[0]
    pts = np.array(taken)

    def clearance(off) -> float:
        centre = at + (np.array(off, dtype=float) + [3.5 * chars, 4.0]) * pt
        return float(np.min(np.hypot(*(pts - centre).T)))

    usual = clearance(LABEL_OFFSETS[0])
    if usual >= 20 * pt:  # nothing within a label's length of the usual place
        return LABEL_OFFSETS[0]
    best = max(LABEL_OFFSETS, key=clearance)
    # keep the usual place unless another is clearly better (two character widths)
    return LABEL_OFFSETS[0] if usual >= clearance(best) - 7 * pt else best


NEGLIGIBLE = 1e-6
"""An objective (expected section passes per trip over the half width) below this — one pass in a million trips —
is already negligible: a plan then moves numbers below any meaning, and the summary says so."""


def negligible(before: float) -> bool:
    """Whether the violation the planner minimises was negligible before the plan (the fleet's measure is said
    beside it, not judged: it samples other covariances)."""
    return before < NEGLIGIBLE


def unreached_line(scenario, unreached: list[tuple[str, float]], kinds: list[str]) -> str:
    """The sections the candidate sites cannot reach (:func:`robotraffic.planning.out_of_reach`), in words."""
    from ..scenario import RobotConfig

    reach = (scenario.robot or RobotConfig()).range_sensor.max_range
    if len(unreached) == 1:
        who = f"section {unreached[0][0]} carries {100 * unreached[0][1]:.1f} % of the violation left after the plan"
    else:
        who = ("sections " + ", ".join(f"{name} ({100 * share:.1f} %)" for name, share in unreached)
               + " carry most of the violation left after the plan")
    more = "" if "grid" in kinds else "add grid to --candidates (`--candidates " + ",".join([*kinds, "grid"]) + "`) or "
    return (f"{who}, and no candidate site ({', '.join(kinds)}) is within the range sensor's {reach:g} m of it: no "
            f"budget lowers it — {more}place a landmark near it by hand")


def write_landmark_report(dest, scenario, planned, net, res, new, before, after, trace, crit_before, crit_after, *,
                          argv, figures=True, measured: tuple[float, float] | None = None,
                          unreached: list[tuple[str, float]] = (), kinds: list[str] = ()) -> Path:
    dest = Path(dest)
    with atomic_folder(dest) as tmp:
        doc = planned.model_dump(by_alias=True, exclude_none=True)
        (tmp / f"{scenario.name}-planned.yaml").write_text(
            f"# {scenario.name} with {len(new)} planned landmark(s) from robotraffic plan-landmarks\n"
            + yaml.safe_dump(doc, sort_keys=False, allow_unicode=True), encoding="utf-8")
        write_csv(tmp / "planned_landmarks.csv", ["step", "id", "x", "y", "objective"],
                  [(t[0], new[t[0] - 1]["id"], t[1], t[2], t[3]) for t in trace])
        write_csv(tmp / "critical_points_before.csv", CRITICAL_COLUMNS, crit_before)
        write_csv(tmp / "critical_points_after.csv", CRITICAL_COLUMNS, crit_after)
        lines = [
            f"# Landmark plan for {scenario.name}",
            "",
            f"Objective Σ ξ_e · p_violation,e over road sections — the expected number of section passes per trip "
            f"on which the across-track error exceeds half the width (ξ_e passes per trip times the probability per "
            f"pass; not a probability, it can exceed 1): **{before:.4g} → {after:.4g}** with {len(new)} new "
            "landmark(s).",
            "",
            *([] if scenario.robot is not None else [
                "**The scenario has no `robot:` section**, so the plan is for the default robot (`robotraffic "
                "schema` gives its wheel, encoder, odometry-noise and range-sensor values) and the default "
                "tolerance; add your robot's for a plan that means something for your fleet. The planned "
                "scenario keeps the robot you gave (none).", ""]),
            (f"Measured by the fleet simulation of the scenario before and of the planned scenario (same seed, "
             f"the same p_violation definition, `position_error.csv`): **{measured[0]:.4g} → {measured[1]:.4g}**. "
             + (("The fleet confirms the improvement" + _levels(before, after, measured) + ".")
                if measured[1] < measured[0] else
                "The fleet does **not** confirm the improvement: the robots do not enter the sections as the "
                "planner's section study assumes (fix-sized covariance at the driving speed).")
             if measured is not None else "Not measured by the fleet simulation."),
            "",
            *([f"**Out of the candidates' reach:** {unreached_line(scenario, list(unreached), list(kinds))}.", ""]
              if unreached else []),
            *([f"**The planner's sections find the violation negligible before the plan** ({before:.3g} expected "
               f"passes per trip over the half width, under one in a million trips), **but the fleet measured "
               f"{measured[0]:.3g}**: its robots enter the sections with the error accrued since their last fix, "
               "which the planner's section study (a fix-sized start) does not see, so the planner cannot rank sites "
               "by so small a number here — judge the plan by the fleet's figure.", ""]
              if negligible(before) and measured is not None and not negligible(measured[0]) else []),
            *([f"**The violation is already negligible before the plan** ({before:.3g} expected passes per trip over "
               f"the half width by the planner's sections, under one in a million trips"
               f"{'' if measured is None else f'; the fleet measured {measured[0]:.3g}'}), so the landmarks below lower "
               "numbers that mean little. The sections are wide "
               "enough for the error; the tolerance of the path studies (`localization.tolerance.across`, `robotraffic "
               "uncertainty`) is the stricter test of where a landmark is needed.", ""]
              if negligible(before) and (measured is None or negligible(measured[0])) else []),
            f"Definition: {DEFINITION}.",
            "",
            "Greedy choice with lazy re-evaluation: each step adds the candidate that lowers the objective most. "
            "The objective is not submodular, so there is no approximation guarantee; it never increases.",
            "",
        ]
        lines += table("| step | landmark | x [m] | y [m] | objective after |", "|---:|---|---:|---:|---:|",
                       [f"| {t[0]} | {new[t[0] - 1]['id']} | {t[1]:.2f} | {t[2]:.2f} | {t[3]:.4g} |" for t in trace],
                       "No landmark chosen: no candidate site lowers the objective.")
        if figures:
            (tmp / "figures").mkdir()
            _before_after_figure(tmp / "figures" / "landmarks_before_after.png", scenario, net, res, new,
                                 crit_before, crit_after)
            lines += ["", "![before and after](figures/landmarks_before_after.png)", "",
                      "*Sections drawn by load × violation probability before and after (racks grey, nodes and landmarks by name): the planned landmarks "
                      "(green) should sit where the dark sections were"
                      + (" — here no section is dark: nothing was at risk." if negligible(before) else ".")
                      + "*"]
        lines += ["", f"Improved scenario: `{scenario.name}-planned.yaml`; "
                  "`critical_points_before.csv`, `critical_points_after.csv`.", "",
                  "## Reproduce", "", f"`robotraffic {' '.join(argv)}`", ""]
        (tmp / "summary.md").write_text("\n".join(lines), encoding="utf-8")
        (tmp / "manifest.json").write_text(json.dumps({"scenario": scenario.name, "seed": scenario.seed,
                                                       "command": argv, "objective_before": before,
                                                       "objective_after": after,
                                                       "objective_measured_before": None if measured is None else measured[0],
                                                       "objective_measured_after": None if measured is None else measured[1]}, indent=2) + "\n")
    return dest


def _levels(before: float, after: float, measured: tuple[float, float]) -> str:
    """Why the planner's and the fleet's objectives differ in level, and their ratios (comparable)."""
    if not (before > 0 and measured[0] > 0):
        return ""
    claimed, got = after / before, measured[1] / measured[0]
    far = (f"; here the planner claims more than {OPTIMISM:g} times the improvement the fleet measured (its ratio "
           f"is below 1/{OPTIMISM:g} of the fleet's), so compare plans (budgets, candidate sets) by the fleet's "
           "figure, not the planner's" if got > OPTIMISM * claimed else "")
    return (f" (after / before: ×{claimed:.2g} claimed, ×{got:.2g} measured). The "
            "levels differ because the planner's section study starts every section from a fix-sized covariance, "
            "while the fleet's robots enter sections with the error they have accrued since their last fix, so "
            f"the fleet's p_violation is the one to quote{far}")


OPTIMISM = 10.0
"""A plan whose claimed after/before ratio is this many times below the fleet's measured one is said to be
judged by the fleet's figure."""
