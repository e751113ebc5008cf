"""The report of ``robotraffic plan-landmarks``: the improved scenario and a before/after comparison."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from ..loads import section_loads
from ..localization.violation import DEFINITION
from ..planning import CRITICAL_COLUMNS
from .markdown import table
from .csvio import write_csv
from .folder import atomic_folder

__all__ = ["write_landmark_report"]


def _before_after_figure(path: Path, scenario, net, res, new, crit_before, crit_after) -> None:
    from .figures import plt

    fwd, bwd = section_loads(net, res.arc_traversals)
    xi = fwd + bwd
    pb = {r[1]: r[3] for r in crit_before if r[0] == "section"}
    pa = {r[1]: r[3] for r in crit_after if r[0] == "section"}
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), dpi=100)
    from matplotlib.collections import LineCollection

    for ax, probs, title, extra in ((axes[0], pb, "before", []), (axes[1], pa, "after", new)):
        vals = np.array([xi[s.index] * probs.get(s.id, 0.0) for s in net.sections])
        vmax = max(float(vals.max(initial=0.0)), 1e-12)
        lc = LineCollection([net.xy[[s.u, s.v]] for s in net.sections], array=vals, cmap="inferno_r",
                            linewidths=2 + 6 * vals / vmax)
        lc.set_clim(0, max(float(np.array([xi[s.index] * pb.get(s.id, 0.0) for s in net.sections]).max(initial=0)), 1e-12))
        ax.add_collection(lc)
        lms = [(m.x, m.y) for m in scenario.network.landmarks]
        if lms:
            ax.scatter(*np.array(lms).T, marker="*", s=120, c="tab:blue", label="landmark", zorder=3)
        if extra:
            ax.scatter([m["x"] for m in extra], [m["y"] for m in extra], marker="*", s=220, c="tab:green",
                       edgecolors="k", label="planned landmark", zorder=4)
        ax.set_title(f"{title}: load × violation probability per section", fontsize=10)
        ax.set_xlabel("x [m]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.autoscale_view()
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, loc="upper right")
    axes[0].set_ylabel("y [m]")
    cb = fig.colorbar(lc, ax=axes, shrink=0.8)
    cb.set_label("ξ · p_violation (same scale on both)")
    fig.savefig(path)
    plt.close(fig)


def write_landmark_report(dest, scenario, planned, net, res, new, before, after, trace, crit_before, crit_after, *,
                          argv, figures=True, measured: tuple[float, float] | None = None) -> Path:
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
            f"Objective Σ ξ_e · p_violation,e over road sections (load-weighted probability that the across-track "
            f"error exceeds half the width): **{before:.4g} → {after:.4g}** with {len(new)} new landmark(s).",
            "",
            (f"Measured by the fleet simulation of the scenario before and of the planned scenario (same seed, "
             f"the same p_violation definition, `position_error.csv`): **{measured[0]:.4g} → {measured[1]:.4g}**. "
             + ("The fleet confirms the improvement." if measured[1] < measured[0] else
                "The fleet does **not** confirm the improvement: the robots do not enter the sections as the "
                "planner's section study assumes (fix-sized covariance at the driving speed).")
             if measured is not None else "Not measured by the fleet simulation."),
            "",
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
                      "*Sections drawn by load × violation probability before and after: the planned landmarks "
                      "(green) should sit where the dark sections were.*"]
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
