"""The congestion figures (issue 11): node visits of the four load models against the simulation.

* :func:`node_totals` and :func:`congestion_nodes` — ``figures/congestion_nodes.png`` of ``run``:
  per node, the paper's ξ, the shortest-way load, congestion ξ (fixed point) and congestion ξ
  with measured q as markers, and the simulated visit fraction with its 95 % Wilson interval.
* :func:`congestion_error` — ``figures/congestion_error.png`` of ``sweep --set
  simulation.arrival_rate=...`` (and of ``benchmarks/bench_congestion.py --figure``): the
  node-visit mean absolute error of each model against the arrival rate, with the binomial noise.

**Totals over the compared pairs.** A node's totals pool the rows of ``validation.csv`` for that
node: the pairs with at least ``min_trips`` trips in which the node is neither origin nor
destination (there it is visited by definition, so docks that are only ends of trips do not
appear). With n_p the trips of pair p and k_p those that visited the node,

    simulated fraction = Σ_p k_p / Σ_p n_p,    model total = Σ_p n_p ξ_p / Σ_p n_p,

i.e. every pair weighted by its simulated trips — its demand share as the simulation realised it
(open mode: n_p is Poisson with mean share_p · rate · time). The model total is then exactly the
expected simulated fraction under the model given the trips, and the simulated fraction is one
proportion k/n whose 95 % interval is Wilson's, as in validation.csv (conservative for a pool of
pairs with different ξ: the pooled count's variance is at most binomial).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..validation import MODEL_COLUMNS, wilson_interval

__all__ = ["node_totals", "congestion_nodes", "congestion_error", "MODEL_STYLE", "TOP_NODES", "nodes_caption",
           "error_caption"]

MODEL_STYLE = {
    "paper": ("the paper's ξ (random choices)", "tab:red", "v"),
    "shortest": ("shortest-way loads (q = 0)", "tab:orange", "s"),
    "congestion": ("congestion ξ, fixed point (no simulation)", "tab:blue", "o"),
    "congestion (measured q)": ("congestion ξ, q measured in the run", "tab:green", "x"),
}
"""Legend words, colour and marker of each load model (keys as :data:`robotraffic.validation.MODEL_COLUMNS`)."""

TOP_NODES = 40
"""With more nodes than this, the nodes figure shows the TOP_NODES where the models other than the paper's ξ err most."""


def node_totals(table: dict, kinds: dict[str, str] | None = None) -> list[dict]:
    """Per node, the totals over the compared pairs of a validation table (see the module text).

    Parameters
    ----------
    table : dict
        :attr:`robotraffic.validation.Validation.table` (one array per column of validation.csv).
    kinds : dict, optional
        node id -> kind (``dock``, ``crossing``, ``waypoint``), copied into the rows.

    Returns
    -------
    list of dict
        One per node with at least one row, in node-id order: ``node``, ``kind``, ``pairs``,
        ``trips`` (Σ n_p), ``visits`` (Σ k_p), ``fraction`` (Σk / Σn), ``ci_low``, ``ci_high``
        (Wilson 95 % of Σk of Σn) and one entry per model of :data:`MODEL_COLUMNS` (Σ n_p ξ_p / Σ n_p;
        NaN where the model has no value for some pair).
    """
    etype = np.asarray(table["element_type"], dtype=object)
    sel = np.flatnonzero(etype == "node")
    if not len(sel):
        return []
    names = np.asarray(table["element"], dtype=object)[sel]
    n = np.asarray(table["trips"], dtype=float)[sel]
    k = np.rint(np.asarray(table["xi_empirical"], dtype=float)[sel] * n)  # k/n was written; n ≤ 2^53
    models = {name: np.asarray(table[col], dtype=float)[sel] for name, col in MODEL_COLUMNS.items()}
    out = []
    for node in sorted(set(names.tolist())):
        i = np.flatnonzero(names == node)
        trips, visits = int(n[i].sum()), int(k[i].sum())
        lo, hi = wilson_interval(visits, trips)
        row = {"node": node, "kind": (kinds or {}).get(node, ""), "pairs": len(i), "trips": trips, "visits": visits,
               "fraction": visits / trips, "ci_low": lo, "ci_high": hi}
        for name, xi in models.items():
            row[name] = float(np.dot(n[i], xi[i]) / trips) if np.isfinite(xi[i]).all() else math.nan
        out.append(row)
    return out


def _models_present(rows: Sequence[dict]) -> list[str]:
    return [m for m in MODEL_STYLE if rows and all(np.isfinite(r[m]) for r in rows)]


def congestion_nodes(path: Path, rows: Sequence[dict], title: str, subtitle: str = "",
                     errors: dict[str, float] | None = None,
                     top: int = TOP_NODES) -> list[str]:
    """Draw ``figures/congestion_nodes.png``: per node (x, ordered by the simulated fraction) each
    model's total as a marker and the simulated fraction with its 95 % Wilson interval. Nodes that no
    simulated trip passed and no model sends a trip through (spur docks) are left out.

    Parameters
    ----------
    rows : sequence of dict
        From :func:`node_totals`.
    errors : dict, optional
        Model name -> node-visit mean absolute error over the rows of validation.csv, shown in the
        legend (the summary's table).
    top : int
        With more nodes, only the ``top`` with the largest |model − simulated| of the models other
        than the paper's ξ (the routing's models) are drawn, busier nodes first on ties (said in the
        title).

    Returns
    -------
    list of str
        The nodes drawn, left to right.
    """
    from .figures import plt

    models = _models_present(rows)
    rows = [r for r in rows if r["visits"] > 0 or any(r[m] > 0 for m in models)]
    shown = rows
    if len(rows) > top:
        # ranked by the models of the fleet's routing (the paper's ξ, far off wherever robots take
        # the shortest way, would pick the nodes nobody drives through), busier nodes first on ties
        ranked = [m for m in models if m != "paper"] or models

        def worst(r):
            return max((abs(r[m] - r["fraction"]) for m in ranked), default=0.0)
        shown = sorted(rows, key=lambda r: (-worst(r), -r["fraction"], r["node"]))[:top]
    shown = sorted(shown, key=lambda r: (r["fraction"], r["node"]))
    x = np.arange(len(shown))
    width = max(6.5, 0.36 * len(shown) + 2.5)
    fig, ax = plt.subplots(figsize=(width, 4.8), dpi=110)
    frac = np.array([r["fraction"] for r in shown])
    lo = np.array([r["ci_low"] for r in shown])
    hi = np.array([r["ci_high"] for r in shown])
    ax.errorbar(x, frac, yerr=[np.maximum(frac - lo, 0), np.maximum(hi - frac, 0)], fmt="_", ms=14, mew=2,
                color="k", ecolor="k", elinewidth=1.2, capsize=4, zorder=3,
                label="simulated fraction, 95 % Wilson interval")
    half = (len(models) + 1) // 2  # the models left and right of the simulated bar, which keeps the middle
    offsets = [0.14 * (j - half) if j < half else 0.14 * (j - half + 1) for j in range(len(models))]
    for off, m in zip(offsets, models):
        words, colour, marker = MODEL_STYLE[m]
        if errors and m in errors and np.isfinite(errors[m]):
            words += f" — MAE {errors[m]:.4f} (validation rows)"  # the precision of the summary's table
        y = np.array([r[m] for r in shown])
        ax.scatter(x + off, y, marker=marker, s=34, color=colour, zorder=4, label=words,
                   linewidths=1.6 if marker == "x" else 0.8, edgecolors=None if marker == "x" else "k")
    ax.set_xticks(x)
    ax.set_xticklabels([r["node"] for r in shown], rotation=90 if len(shown) > 16 else 0, fontsize=8)
    for lab, r in zip(ax.get_xticklabels(), shown):
        if r["kind"] == "dock":
            lab.set_color("0.45")
            lab.set_fontstyle("italic")
    ax.set_xlim(-0.7, len(shown) - 0.3)
    ax.set_ylim(-0.04, 1.04)
    ax.grid(axis="y", color="0.9", lw=0.6)
    ax.set_axisbelow(True)
    docks = any(r["kind"] == "dock" for r in shown)
    ax.set_xlabel("node (ordered by simulated fraction" + ("; docks in grey italics)" if docks else ")"))
    ax.set_ylabel("probability that a trip visits the node")
    more = (f"; the {len(shown)} of {len(rows)} nodes where the routing's models err most" if len(shown) < len(rows)
            else "")
    ax.set_title(f"{title}\n{subtitle + '; ' if subtitle else ''}per node over the compared pairs (trip-weighted){more}",
                 fontsize=10)
    ax.legend(fontsize=7.5, loc="upper left", framealpha=0.92)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return [r["node"] for r in shown]


def nodes_caption(n_nodes: int, n_shown: int, absent: Sequence[str], idle: Sequence[str] = ()) -> str:
    """The summary's caption under ``congestion_nodes.png`` (one line in asterisks)."""
    text = ("*Load models against the simulation, node by node: the black bar is the simulated fraction of trips "
            "that visited the node with its 95 % Wilson interval, pooled over the compared pairs in which the node "
            "is neither origin nor destination (each pair weighted by its trips; docks in grey); the markers are "
            "the models' values for the same trips. A marker within the interval is a model the simulation cannot "
            "tell from the truth at that node as a whole; a model's errors in single pairs can cancel in the pool, "
            "so the legend's error, over the rows of validation.csv (per pair and node), can be larger than the "
            "distances drawn.")
    if idle:
        text += (f" Left out: {len(idle)} node(s) that no trip passed through — as neither its origin nor its "
                 "destination, which do not count — and no model sends a trip through "
                 f"({', '.join(idle[:8])}{', ...' if len(idle) > 8 else ''}).")
    if n_shown < n_nodes - len(idle):
        text += (f" Only the {n_shown} of {n_nodes - len(idle)} other nodes where the shortest-way and congestion "
                 "models err most are drawn (busier nodes first where they tie).")
    if absent:
        text += f" Models without a value for every pair are left out: {', '.join(absent)}."
    return text + "*"


def congestion_error(path: Path, rows: Sequence[dict], title: str, *, x_label: str = "arrival rate [trips/s]",
                     noise_label: str = "binomial noise: mean s.e. √(p̂(1−p̂)/n) (an exact model's MAE is ≈ 0.8 × it)",
                     group: str | None = None, notes: dict[float, str] | None = None) -> None:
    """Draw ``figures/congestion_error.png``: node-visit mean absolute error of each model against
    the arrival rate (log scale), with the binomial noise level.

    Parameters
    ----------
    rows : sequence of dict
        ``arrival_rate``, ``model`` (a key of :data:`MODEL_STYLE`), ``mae``, ``noise`` and, when
        ``group`` is given, that key (one line per model and group: a layout, or another swept key).
    notes : dict, optional
        Arrival rate -> the fixed point's status where it has no value (``saturated``, ``not
        converged``), said in its legend entry.
    """
    from .figures import plt

    import textwrap

    from matplotlib.lines import Line2D

    fig, ax = plt.subplots(figsize=(7.0, 6.2), dpi=110)
    groups = sorted({str(r[group]) for r in rows}) if group else [None]
    styles = ["-", "--", ":", "-."]
    # the models once (colour and marker), the groups once (line style): a model × group list ran off the
    # figure's sides with two swept keys
    seen: set[str] = set()
    for gi, g in enumerate(groups):
        sel = [r for r in rows if g is None or str(r[group]) == g]
        ls = styles[gi % len(styles)]
        for m, (words, colour, marker) in MODEL_STYLE.items():
            if m == "congestion" and notes:
                by: dict[str, list[str]] = {}
                for x, st in sorted(notes.items()):
                    by.setdefault(st, []).append(f"{x:g}")
                words += "; " + "; ".join(f"{st} at {', '.join(xs)}" for st, xs in by.items())
            pts = sorted((float(r["arrival_rate"]), float(r["mae"])) for r in sel if r["model"] == m
                         and np.isfinite(r["mae"]) and r["mae"] > 0)  # 0 has no place on the log scale
            if pts:
                xs, ys = zip(*pts)
                ax.plot(xs, ys, ls=ls, marker=marker, color=colour, ms=6, mfc="none" if marker != "x" else colour,
                        label=words if m not in seen else None)
                seen.add(m)
        noise: dict[float, float] = {}
        for r in sel:  # one noise level per rate (the same simulated fractions for every model)
            if np.isfinite(r["noise"]) and r["noise"] > 0:
                noise.setdefault(float(r["arrival_rate"]), float(r["noise"]))
        if noise:
            xs, ys = zip(*sorted(noise.items()))
            # a short dash at each rate, so one point alone still shows its noise level
            # grey, in the group's line style (one group: dashed, to tell it from the models' solid lines)
            noise_ls = ls if len(groups) > 1 else (0, (4, 2))
            ax.plot(xs, ys, ls=noise_ls, color="0.45", lw=1.4, marker="_", ms=14, mew=1.6,
                    label=noise_label if "noise" not in seen else None)
            seen.add("noise")
    rates = {float(r["arrival_rate"]) for r in rows}
    if len(rates) == 1 and next(iter(rates)) > 0:  # one rate: from 0 to twice it, not a sliver around it
        ax.set_xlim(0, 2 * next(iter(rates)))
    ax.set_xlabel(x_label)
    ax.set_ylabel("node-visit mean absolute error")
    ax.set_title(title, fontsize=10)
    if ax.get_legend_handles_labels()[0]:
        ax.set_yscale("log")
        ax.grid(which="both", axis="y", color="0.92", lw=0.6)
        handles, labels = ax.get_legend_handles_labels()
        labels = [textwrap.fill(t, 100) for t in labels]
        if len(groups) > 1:  # one entry per line style, after the models
            handles += [Line2D([], [], color="0.3", ls=styles[gi % len(styles)]) for gi in range(len(groups))]
            labels += [f"line style: {g}" for g in groups]
        ax.legend(handles, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=1,
                  frameon=False)
    else:  # every error 0 (each pair has one way: every model gives the simulated fractions exactly)
        ax.set_yticks([])
        ax.text(0.5, 0.5, "every model's node-visit error is 0 wherever it was compared\n"
                "(congestion_error.csv): nothing to draw on a log scale",
                transform=ax.transAxes, ha="center", va="center", fontsize=10, color="0.3")
    fig.tight_layout()
    fig.savefig(path, bbox_inches="tight")  # the legend below the axes, whole
    plt.close(fig)


def error_caption() -> str:
    """The sweep summary's caption under ``congestion_error.png``."""
    return ("*Node-visit mean absolute error of each load model against the simulated fractions, per arrival rate "
            "(log scale; pairs with at least 30 trips, nodes other than origin and destination, replications "
            "pooled): the paper's ξ is right only where every choice is random, the shortest way only in light "
            "traffic; congestion ξ should follow the grey binomial noise, which a correct model cannot beat. "
            "A value of 0 — every compared fraction exactly 0 or 1 and the model equal to it — has no place on "
            "the log scale and is not drawn (congestion_error.csv has it).*")
