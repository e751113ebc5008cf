"""Figures of a report (matplotlib, Agg backend; nothing is shown on screen)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from ..network import RoadNetwork  # noqa: E402
from ..scenario import Scenario  # noqa: E402

__all__ = ["loads_map"]


def loads_map(
    path: Path,
    scenario: Scenario,
    net: RoadNetwork,
    node_xi: np.ndarray,
    section_xi: np.ndarray,
    title: str,
) -> None:
    """The network with sections coloured and thickened by their load and nodes by ξ (Figs. 3-4).

    Parameters
    ----------
    node_xi : ndarray (n_nodes,)
        Visit probability of each node (demand-weighted).
    section_xi : ndarray (n_sections,)
        Expected traversals per trip of each section, both directions summed.
    """
    fig, ax = plt.subplots(figsize=(7.5, 6.0), dpi=110)
    for poly in scenario.network.obstacles:
        ax.add_patch(Polygon(np.array(poly), closed=True, facecolor="0.85", edgecolor="0.5", zorder=0))
    vmax = max(float(section_xi.max(initial=0.0)), float(node_xi.max(initial=0.0)), 1e-12)
    cmap = plt.get_cmap("viridis")
    segs = [net.xy[[s.u, s.v]] for s in net.sections]
    widths = 1.0 + 7.0 * section_xi / vmax
    lc = LineCollection(segs, colors=cmap(section_xi / vmax), linewidths=widths, zorder=1)
    ax.add_collection(lc)
    dock = np.array([k == "dock" for k in net.kind])
    sc = ax.scatter(
        net.xy[~dock, 0], net.xy[~dock, 1], c=node_xi[~dock], cmap=cmap, vmin=0, vmax=vmax,
        s=40 + 260 * node_xi[~dock] / vmax, edgecolors="k", zorder=2, label="crossing",
    )
    ax.scatter(
        net.xy[dock, 0], net.xy[dock, 1], c=node_xi[dock], cmap=cmap, vmin=0, vmax=vmax,
        s=140, marker="s", edgecolors="k", zorder=2, label="dock",
    )
    for i, nid in enumerate(net.node_ids):
        ax.annotate(nid, net.xy[i], xytext=(5, 5), textcoords="offset points", fontsize=8, zorder=3)
    if scenario.network.landmarks:
        lm = np.array([[m.x, m.y] for m in scenario.network.landmarks])
        ax.scatter(lm[:, 0], lm[:, 1], marker="*", s=120, c="tab:red", zorder=3, label="landmark")
    cb = fig.colorbar(sc, ax=ax)
    cb.set_label("load ξ (node: visit probability; section: passes per trip)")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.margins(0.08)
    ax.set_title(title, fontsize=10)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def validation_scatter(path: Path, rows: list[tuple], title: str) -> None:
    """Empirical fraction against analytic ξ with Wilson interval bars, nodes and sections."""
    fig, ax = plt.subplots(figsize=(6.0, 5.6), dpi=110)
    for etype, marker, colour in (("node", "o", "tab:blue"), ("section", "s", "tab:orange")):
        sel = [r for r in rows if r[2] == etype]
        if not sel:
            continue
        x = np.array([r[4] for r in sel])
        y = np.array([r[5] for r in sel])
        lo = np.array([r[7] for r in sel])
        hi = np.array([r[8] for r in sel])
        bad = np.array([not r[10] for r in sel])
        ax.errorbar(x, y, yerr=[np.maximum(y - lo, 0), np.maximum(hi - y, 0)], fmt=marker, ms=4,
                    color=colour, alpha=0.7, label=f"{etype}s", elinewidth=0.8)
        if bad.any():
            ax.scatter(x[bad], y[bad], s=70, facecolors="none", edgecolors="red", zorder=3)
    top = max(1.0, max((max(r[4], r[8]) for r in rows), default=1.0))
    ax.plot([0, top], [0, top], color="0.4", lw=1, ls="--", label="empirical = analytic")
    ax.set_xlabel("analytic ξ (probability per trip)")
    ax.set_ylabel("simulated fraction of trips")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
