"""Figures of a report (matplotlib, Agg backend; nothing is shown on screen).

The figures are :class:`matplotlib.figure.Figure` objects on an Agg canvas (:func:`new_figure`),
without pyplot: pyplot's import (its backend machinery and figure registry) is ≈ 0.1 s that a
report does not need, and nothing here is shown or kept after it is saved. ``plt`` is still
importable from this module (``from .figures import plt``) for the report modules that use it;
it loads pyplot on first use.

:func:`save` writes a figure laid out by ``tight_layout`` with one draw: ``tight_layout`` leaves
a placeholder layout engine behind, for which ``savefig`` would first draw the whole figure
once without rendering (text layout, the legend's "best" place) before drawing it for real;
that first draw changes nothing already laid out, so it is skipped (the PNGs are the same bytes
as before, tested). The PNGs are compressed at zlib level :data:`PNG_COMPRESS_LEVEL` (same
pixels as PIL's default level, other bytes).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import matplotlib

matplotlib.use("Agg")
import matplotlib as mpl  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from .figures_words import COLOUR_SCALE_WORDS, LOADS_CMAP  # noqa: E402, F401

if TYPE_CHECKING:
    from ..network import RoadNetwork
    from ..scenario import Scenario

__all__ = ["loads_map", "loads_map_draft", "loads_map_ahead", "loads_map_finish", "validation_scatter", "ellipses", "map_matrix_image", "path_coordinates", "LOADS_CMAP",
           "COLOUR_SCALE_WORDS", "new_figure", "save", "warm_up", "PNG_COMPRESS_LEVEL"]


def __getattr__(name: str) -> Any:
    if name == "plt":  # pyplot on first use, for the report modules that draw with it
        import matplotlib.pyplot as plt

        globals()["plt"] = plt
        return plt
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def new_figure(nrows: int = 1, ncols: int = 1, *, figsize: tuple[float, float], dpi: float,
               layout: str | None = None, **subplot_kw: Any) -> tuple[Figure, Any]:
    """``plt.subplots(nrows, ncols, figsize=..., dpi=..., layout=..., **kw)`` without pyplot: a
    :class:`~matplotlib.figure.Figure` on an Agg canvas and its axes (the same pixels)."""
    fig = Figure(figsize=figsize, dpi=dpi, layout=layout)
    FigureCanvasAgg(fig)
    return fig, fig.subplots(nrows, ncols, **subplot_kw)


def warm_up() -> None:
    """Load what the first figure of a process would: the fonts (a one-letter figure drawn to
    memory), PIL's PNG writer, and the modules of the scenario and network whose objects the
    figures receive. The figure helper of ``figure_worker.py`` calls it while the command computes."""
    import io

    from .. import network  # noqa: F401  (the scenario models and numpy with it)

    fig, ax = new_figure(figsize=(1.0, 1.0), dpi=20)
    ax.set_title("x", fontsize=10)
    ax.annotate("x", (0.5, 0.5), fontsize=7, bbox={"boxstyle": "round,pad=0.15", "fc": "white"})
    save(fig, io.BytesIO(), tight=False)


PNG_COMPRESS_LEVEL = 3
"""zlib level of the PNGs :func:`save` writes. The pixels do not depend on it; level 3 (zlib's
fast matcher) encodes the 5 × 5 grid's load map in ≈ 2/3 of the time of PIL's default 6, for a
file ≈ 7 % larger."""


def save(fig: Figure, path: Any, *, tight: bool = True) -> None:
    """Lay out (``tight_layout`` unless ``tight`` is False: a constrained figure lays itself out
    while drawing) and write the PNG with one draw of the figure.

    ``path`` is a file name or a binary file object (the figure helper's buffer); a file name
    not ending in ``.png`` is saved in the format its suffix names."""
    legends = _best_legends(fig)
    try:
        if tight:
            for leg in legends:
                leg._find_best_position = _layout_stand_in(leg)
            fig.tight_layout()
            fig.set_layout_engine(None)  # the layout is done: no second, unrendered draw in savefig
        for leg in legends:
            leg._find_best_position = _once_per_draw(leg)
        if isinstance(path, (str, os.PathLike)) and not os.fspath(path).lower().endswith(".png"):
            fig.savefig(path)
        else:
            fig.savefig(path, format="png", pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL})
    finally:
        for leg in legends:
            leg.__dict__.pop("_find_best_position", None)


# ------------------------------------------------------------------------------ legend "best", once
# A legend placed with loc="best" tries the ten places in its axes and scores each against every
# line, marker and text there (Legend._find_best_position): ≈ 14 % of the load map's time, and
# matplotlib does it three times a figure — in tight_layout (for the legend's extent) and twice
# while drawing (the legend's extent, then its box). The two of one draw see the same layout and
# artists, so the second takes the first's answer. The layout's one needs no answer when the
# legend fits inside its axes with its padding: then it lies inside the axes wherever it goes,
# and the axes' tight box (the axes and everything sticking out of it) is the same for every
# place; tight_layout sees the upper right place instead. Same pixels (tested against pyplot's
# figures). These use matplotlib internals: where they are missing the legend is left alone.
def _best_legends(fig: Figure) -> list:
    out = []
    for ax in fig.axes:
        leg = ax.get_legend()
        if (leg is not None and getattr(leg, "_loc", None) == 0 and getattr(leg, "isaxes", False)
                and all(hasattr(leg, a) for a in ("_find_best_position", "_get_anchored_bbox", "borderaxespad",
                                                  "_fontsize"))):
            out.append(leg)
    return out


def _layout_stand_in(leg):
    find = type(leg)._find_best_position.__get__(leg)

    def best(width, height, renderer):
        parent = leg.get_bbox_to_anchor()
        pad = leg.borderaxespad * renderer.points_to_pixels(leg._fontsize)
        if width <= parent.width - 2 * pad and height <= parent.height - 2 * pad:
            from matplotlib.transforms import Bbox

            return leg._get_anchored_bbox(1, Bbox.from_bounds(0, 0, width, height), parent, renderer)
        return find(width, height, renderer)

    return best


def _once_per_draw(leg):
    find = type(leg)._find_best_position.__get__(leg)
    memo: dict = {}

    def best(width, height, renderer):
        key = (width, height, tuple(leg.get_bbox_to_anchor().bounds),
               leg.parent.transData.get_affine().get_matrix().tobytes(), id(renderer))
        if key not in memo:
            memo.clear()
            memo[key] = find(width, height, renderer)
        return memo[key]

    return best


PARALLEL_GAP = 0.025
"""Sections between the same two nodes (a one-way pair, parallel lanes given as sections) are drawn side by
side, this share of the network's extent apart: on top of each other one hid the other's load and their
arrowheads merged into a two-way mark."""


def section_segments(net: RoadNetwork) -> list[np.ndarray]:
    """The line drawn for each section, ``[[x_u, y_u], [x_v, y_v]]`` in metres: the straight line between its
    nodes, shifted sideways where several sections join the same two nodes (:data:`PARALLEL_GAP`), the k-th of
    n by (k − (n − 1)/2) × gap along the normal of the line from the lower to the higher node index."""
    segs = [net.xy[[s.u, s.v]].astype(float) for s in net.sections]
    span = np.ptp(net.xy, axis=0) if len(net.xy) else np.zeros(2)
    gap = PARALLEL_GAP * max(float(np.max(span)) if span.size else 0.0, 1e-9)
    for members in _parallel_groups(net):
        first = net.sections[members[0]]
        u, v = min(first.u, first.v), max(first.u, first.v)
        d = net.xy[v] - net.xy[u]
        length = float(np.hypot(*d))
        if length <= 0:
            continue
        normal = np.array([-d[1], d[0]]) / length
        for k, i in enumerate(members):
            segs[i] = segs[i] + (k - (len(members) - 1) / 2) * gap * normal
    return segs


def _parallel_groups(net: RoadNetwork) -> list[list[int]]:
    """Indices of the sections that join the same two nodes, by pair, two or more a pair (sorted)."""
    groups: dict[tuple[int, int], list[int]] = {}
    for s in net.sections:
        groups.setdefault((min(s.u, s.v), max(s.u, s.v)), []).append(s.index)
    return [sorted(m) for m in groups.values() if len(m) > 1]


def oneway_arrows(ax, net: RoadNetwork, color="k", lw: float = 1.2, head: tuple[float, float] = (0.8, 0.4),
                  zorder: float = 2.5, segs: list[np.ndarray] | None = None) -> None:
    """An arrowhead at the middle of every one-way section, pointing the way it may be driven
    (from ``u`` to ``v``), on the line :func:`section_segments` draws; ``head``: (length, width) of the head in
    font-size units; ``segs``: the figure's :func:`section_segments` when it has them already."""
    segs = section_segments(net) if segs is None else segs
    place = {}  # sections drawn side by side: their arrowheads staggered along the line, not side by side
    for members in _parallel_groups(net):
        for k, i in enumerate(members):
            place[i] = 0.5 + 0.16 * (k - (len(members) - 1) / 2)
    for s in net.sections:
        if s.oneway:
            a, b = segs[s.index]
            t = place.get(s.index, 0.5)
            mid, step = a + t * (b - a), (b - a) * 0.08
            ax.annotate("", xy=mid + step, xytext=mid - step, zorder=zorder, gid="oneway-arrow",
                        arrowprops={"arrowstyle": f"-|>,head_length={head[0]},head_width={head[1]}", "color": color,
                                    "lw": lw, "shrinkA": 0, "shrinkB": 0})


MAP_FIGSIZE = (7.5, 6.8)
"""Inches of the loads and occupancy maps (the legend below the axes takes the bottom 0.8), unless the layout is
much wider than high or higher than wide (:func:`map_figsize`)."""
LABEL_NODES = 120
"""Maps label every node up to this many nodes; past it the docks only (if no more than this many), else none:
on a 25 × 25 grid the labels of 665 nodes ran together into bands."""


def map_figsize(net: RoadNetwork, scenario: Scenario | None = None) -> tuple[float, float]:
    """The map's inches: :data:`MAP_FIGSIZE`, but for a layout whose height / width is below 0.55 or above 1.6 (a
    640 m × 24 m corridor was a smear across a square frame) an axes of that shape, 5.9 in wide, between 2.2 and
    8 in high, plus 2.2 in for the title, the axis label and the legend."""
    return _figsize_of(_map_shape(net, scenario))


def _figsize_of(r: float) -> tuple[float, float]:
    """:func:`map_figsize` of a layout whose :func:`_map_shape` is ``r``."""
    if 0.55 <= r <= 1.6:
        return MAP_FIGSIZE
    return (7.5, float(np.clip(5.9 * r, 2.2, 8.0)) + 2.2)


STRETCH_RATIO = 0.2
"""A layout whose height / width (or width / height) is below this is drawn with its short axis stretched to the
axes (not to scale, and the map says so): to scale, a 640 m × 24 m corridor was a line of overlapping markers."""


def _map_shape(net: RoadNetwork, scenario: Scenario | None = None) -> float:
    """Height / width of what a map draws — the nodes, and the scenario's landmarks and obstacles (the walls of a
    constriction, the landmarks beside a road: drawn to scale, they must fit) — with the maps' margins (1 for a
    single point)."""
    pts = [np.asarray(net.xy, dtype=float).reshape(-1, 2)]
    if scenario is not None:
        pts += [np.array([[m.x, m.y]], dtype=float) for m in scenario.network.landmarks]
        pts += [np.asarray(poly, dtype=float).reshape(-1, 2) for poly in scenario.network.obstacles]
    xy = np.vstack(pts)
    if len(xy) < 2:
        return 1.0
    span = np.ptp(xy, axis=0) * 1.16 + 1e-9
    return float(span[1] / span[0])


def map_labels(net: RoadNetwork) -> tuple[list[int], str]:
    """The nodes a map labels and, when it leaves some out, the words saying so (:data:`LABEL_NODES`)."""
    n = len(net.node_ids)
    if n <= LABEL_NODES:
        return list(range(n)), ""
    docks = [i for i, k in enumerate(net.kind) if k == "dock"]
    if 0 < len(docks) <= LABEL_NODES:
        return docks, f"labels: the {len(docks)} docks only ({n} nodes)"
    return [], f"no labels: {n} nodes (node ids in the CSVs)"


def marker_scale(net: RoadNetwork) -> float:
    """Factor on the maps' marker areas: 1 up to 150 nodes, then √(150 / n), at least 0.15 (markers of a 665-node
    grid overlapped one another)."""
    return float(np.clip(np.sqrt(150.0 / max(len(net.node_ids), 1)), 0.15, 1.0))
MAP_LEGEND = {"loc": "upper center", "bbox_to_anchor": (0.5, -0.09), "ncol": 2, "fontsize": 8, "frameon": False}
"""Where the maps' legend goes: below the axes, so that it never hides a node or section (inside, on a
dense grid every place covers some)."""


def loads_map(
    path: Path,
    scenario: Scenario,
    net: RoadNetwork,
    node_xi: np.ndarray,
    section_xi: np.ndarray,
    title: str,
    label: str = "load ξ (node: visit probability; section: passes per trip)",
    scale: float | None = None,
    no_value: str | None = None,
) -> None:
    """The network with sections coloured and thickened by their load and nodes by ξ (Figs. 3-4).

    With another ``label`` it draws any per-node and per-section value (the occupancy map).
    Drawn in two steps, :func:`loads_map_draft` (everything that does not depend on the values)
    and :func:`loads_map_finish` (the values, the colour bar, the legend, the layout and the PNG),
    so that the figure helper can draft the map while the command computes the loads.

    Parameters
    ----------
    node_xi : ndarray (n_nodes,)
        Visit probability of each node (demand-weighted).
    section_xi : ndarray (n_sections,)
        Expected traversals per trip of each section, both directions summed.
    scale : float, optional
        The value drawn as the top of the colour scale (the occupancy map: 1, always full); by
        default the largest value drawn.
    no_value : str, optional
        Allows NaN in ``node_xi``: such a node is drawn hollow (no colour) and the legend says why with this
        text (the occupancy map: a dock or waypoint without a capacity has no busy fraction).
    """
    loads_map_finish(loads_map_draft(scenario, net), path, node_xi, section_xi, title, label, scale=scale,
                     no_value=no_value)


def loads_map_draft(scenario: Scenario, net: RoadNetwork) -> dict[str, Any]:
    """The part of :func:`loads_map` that does not depend on the values: the figure, the obstacles,
    the sections (lines with stand-in colours and widths), the lane lines, the one-way arrows, the
    node markers (stand-in colours and sizes), the node and landmark labels and the legend's
    one-way / single-lane entries, made in the order :func:`loads_map` always made them (the
    legend lists the axes' artists in that order). Returns the state :func:`loads_map_finish`
    completes; a draft is finished once."""
    shape = _map_shape(net, scenario)
    fig, ax = new_figure(figsize=_figsize_of(shape), dpi=110)
    for poly in scenario.network.obstacles:
        ax.add_patch(Polygon(np.array(poly), closed=True, facecolor="0.85", edgecolor="0.5", zorder=0))
    k = marker_scale(net)
    cmap = mpl.colormaps[LOADS_CMAP]
    segs = section_segments(net)
    single = np.array([s.single_lane for s in net.sections], dtype=bool)
    lines = []
    for sel, style, gid in ((~single, "solid", "sections"), (single, (0, (1.2, 0.8)), "single-lane")):
        if sel.any():  # colours and widths set by loads_map_finish
            lc = LineCollection([segs[i] for i in np.flatnonzero(sel)], colors="k", linewidths=1.0,
                                linestyles=style, zorder=1, gid=gid, capstyle="butt")
            ax.add_collection(lc)
            lines.append((sel, lc))
    multi = np.array([s.lanes > 1 and not s.single_lane for s in net.sections], dtype=bool)
    if multi.any():  # a white centre line, as painted between the lanes of a road
        ax.add_collection(LineCollection([segs[i] for i in np.flatnonzero(multi)], colors="white",
                                         linewidths=0.8, linestyles=(0, (4, 3)), zorder=1.2, gid="multi-lane"))
    oneway_arrows(ax, net, segs=segs)
    dock = np.array([k == "dock" for k in net.kind])
    way = np.array([k == "waypoint" for k in net.kind])
    cross = ~dock & ~way
    zeros = np.zeros(len(dock))
    edge = None if k >= 1 else 0.5  # marker outlines thinner with the markers (None: matplotlib's)
    sc = ax.scatter(  # values, colour limits and sizes set by loads_map_finish
        net.xy[cross, 0], net.xy[cross, 1], c=zeros[cross], cmap=cmap, vmin=0, vmax=1,
        s=(40 + zeros[cross]) * k, edgecolors="k", linewidths=edge, zorder=2,
        label="crossing" if cross.any() else "_no crossings",  # no legend entry for markers it does not draw
    )
    sw = None
    if way.any():  # waypoints (no capacity limit): a diamond, coloured and sized as the crossings
        sw = ax.scatter(net.xy[way, 0], net.xy[way, 1], c=zeros[way], cmap=cmap, vmin=0, vmax=1,
                        s=(40 + zeros[way]) * k, marker="D", edgecolors="k", linewidths=edge, zorder=2,
                        label="waypoint")
    sd = ax.scatter(
        net.xy[dock, 0], net.xy[dock, 1], c=zeros[dock], cmap=cmap, vmin=0, vmax=1,
        s=140 * k, marker="s", edgecolors="k", linewidths=edge, zorder=2, label="dock",
    )
    box = {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "0.6", "lw": 0.4, "alpha": 0.9}
    labelled, left_out = map_labels(net)
    for i in labelled:  # beside the marker (radius up to ~9 pt), not under it
        ax.annotate(net.node_ids[i], net.xy[i], xytext=(10, 8), textcoords="offset points", fontsize=7, zorder=5,
                    bbox=box, gid="node-label")
    if left_out:
        ax.text(0.005, 0.005, left_out, transform=ax.transAxes, fontsize=7, color="0.35", ha="left", va="bottom",
                zorder=6, gid="label-note")
    if scenario.network.landmarks:
        lm = np.array([[m.x, m.y] for m in scenario.network.landmarks])
        ax.scatter(lm[:, 0], lm[:, 1], marker="*", s=120, c="tab:red", zorder=3, label="landmark")
        for m in scenario.network.landmarks:
            ax.annotate(m.id, (m.x, m.y), xytext=(7, -12), textcoords="offset points", fontsize=7, color="tab:red",
                        zorder=5, bbox=box, gid="landmark-label")
    if any(s.oneway for s in net.sections):
        ax.plot([], [], color="k", marker=">", ls="-", lw=1, ms=5, label="one-way (arrow: direction)")
    if single.any():
        ax.plot([], [], color="0.3", ls=(0, (1.2, 0.8)), lw=3, label="single lane (both ways, one at a time)")
    lanes = sorted({s.lanes for s in net.sections if s.lanes > 1 and not s.single_lane})
    cb = fig.colorbar(sc, ax=ax)  # its limits follow the markers' (set_clim in loads_map_finish)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return {"fig": fig, "ax": ax, "cmap": cmap, "lines": lines, "dock": dock, "way": way, "crossings": sc,
            "waypoints": sw, "docks": sd, "marker_scale": k, "shape": shape,
            "colorbar": cb, "lanes": lanes, "n": (net.n_nodes, net.n_sections)}


DRAFT_TICKS = 12
"""Ticks :func:`loads_map_ahead` makes on each axis of a draft (matplotlib makes them as a draw
needs them, copying the first one; a draw uses as many as it has tick places and ignores the rest)."""


def loads_map_ahead(draft: dict[str, Any]) -> None:
    """Work of the first draw done on a :func:`loads_map_draft` before the values are known, in
    the figure helper while the command computes: the tick artists of the map's axes and of the
    colour bar (:data:`DRAFT_TICKS` each) and the text layout of every label of the axes (node and
    landmark labels, axis labels), whose sizes matplotlib caches per renderer (the figure's
    canvas keeps its renderer while the figure's size and dpi stay). Nothing drawn or laid out:
    the PNG is the same pixels with or without it (tested)."""
    fig, ax, cb = draft["fig"], draft["ax"], draft["colorbar"]
    for axis in (ax.xaxis, ax.yaxis, cb.ax.xaxis, cb.ax.yaxis):
        axis.get_major_ticks(DRAFT_TICKS)
    get_layout = getattr(type(ax.xaxis.label), "_get_layout", None)
    if get_layout is None:  # matplotlib internals differ: the draw lays the texts out itself
        return
    renderer = fig.canvas.get_renderer()
    for text in (*ax.texts, ax.xaxis.label, ax.yaxis.label):
        if text.get_text():
            get_layout(text, renderer)


def loads_map_finish(draft: dict[str, Any], path: Path, node_xi: np.ndarray, section_xi: np.ndarray, title: str,
                     label: str = "load ξ (node: visit probability; section: passes per trip)",
                     scale: float | None = None, no_value: str | None = None) -> None:
    """Complete a :func:`loads_map_draft` with the values and save it (see :func:`loads_map`):
    ``vmax`` = ``scale``, by default the largest value (at least 1e-12); section colours ``cmap(ξ / vmax)`` and widths
    1 + 7 ξ / vmax pt; crossing markers (waypoints: diamonds) coloured by ξ on [0, vmax], of area
    40 + 260 ξ / vmax pt²; dock markers coloured by ξ; then the colour bar, the labels, the legend, the layout and the PNG."""
    node_xi, section_xi = np.asarray(node_xi, dtype=float), np.asarray(section_xi, dtype=float)
    hollow = np.isnan(node_xi) if no_value is not None else np.zeros(len(node_xi), dtype=bool)
    if draft["n"] != (len(node_xi), len(section_xi)) or not (np.isfinite(node_xi[~hollow]).all()
                                                            and np.isfinite(section_xi).all()):
        raise ValueError("loads_map_finish: the values do not fit the draft (or are not finite)")
    # a node without a value: masked, so drawn in the colour map's 'bad' colour — none: an outline only
    node_xi = np.ma.masked_array(np.where(hollow, 0.0, node_xi), mask=hollow)
    fig, ax, cmap, dock = draft["fig"], draft["ax"], draft["cmap"], draft["dock"]
    vmax = scale if scale is not None else max(float(section_xi.max(initial=0.0)),
                                               float(node_xi.filled(0.0).max(initial=0.0)), 1e-12)
    k = draft.get("marker_scale", 1.0)
    widths = (1.0 + 7.0 * section_xi / vmax) * max(k, 0.35)
    for sel, lc in draft["lines"]:
        lc.set_color(cmap(section_xi[sel] / vmax))
        lc.set_linewidth(widths[sel])
    sc, sd = draft["crossings"], draft["docks"]
    way = draft["way"]
    cross = ~dock & ~way
    sc.set_array(node_xi[cross])
    sc.set_clim(0, vmax)
    sc.set_sizes(np.ma.ravel((40 + 260 * node_xi[cross] / vmax) * k))
    if draft["waypoints"] is not None:
        sw = draft["waypoints"]
        sw.set_array(node_xi[way])
        sw.set_clim(0, vmax)
        sw.set_sizes(np.ma.ravel((40 + 260 * node_xi[way] / vmax) * k))
    sd.set_array(node_xi[dock])
    sd.set_clim(0, vmax)
    handles, labels = ax.get_legend_handles_labels()
    if hollow.any():
        from matplotlib.lines import Line2D

        white = cmap.with_extremes(bad="white")  # a masked value: white inside the outline
        for coll in (sc, draft["waypoints"], sd):
            if coll is not None:
                coll.set_cmap(white)
        marker = "s" if hollow[dock].any() else "D"
        handles.append(Line2D([], [], ls="none", marker=marker, markersize=9, markerfacecolor="white",
                              markeredgecolor="k"))
        labels.append(no_value)
    legend_kw: dict[str, Any] = {}
    if draft["lanes"]:
        from matplotlib.legend_handler import HandlerTuple
        from matplotlib.lines import Line2D

        handles.append((Line2D([], [], color="0.3", lw=3), Line2D([], [], color="white", lw=0.8, ls=(0, (4, 3)))))
        labels.append(f"{' or '.join(map(str, draft['lanes']))} lanes per direction (white centre line)")
        legend_kw["handler_map"] = {tuple: HandlerTuple(ndivide=None)}
    # a short map (an elongated layout's): a smaller label, which must fit the colour bar's height
    draft["colorbar"].set_label(label, fontsize=10 if fig.get_figheight() >= 5 else 7)
    r = draft.get("shape", 1.0)
    ax.margins(0.08)
    if STRETCH_RATIO <= r <= 1 / STRETCH_RATIO:
        ax.set_aspect("equal", adjustable="datalim")
        ax.autoscale_view()
    else:  # the short side stretched to the axes: say so
        ax.autoscale_view()
        ax.text(0.995, 0.005, "not to scale: " + ("y" if r < 1 else "x") + " stretched", transform=ax.transAxes,
                fontsize=7, color="0.35", ha="right", va="bottom", zorder=6, gid="scale-note")
    ax.set_title(title, fontsize=10)
    where = MAP_LEGEND
    if tuple(fig.get_size_inches()) != MAP_FIGSIZE:  # an elongated layout's map: below the axes by a fixed 0.45 in
        h_in = ax.get_position().height * fig.get_figheight()  # (its fraction of a short axes was over the x label)
        where = {**MAP_LEGEND, "bbox_to_anchor": (0.5, -0.45 / max(h_in, 0.5))}
    ax.legend(handles, labels, **where, **legend_kw)
    save(fig, path)


def _label_offset(at, width: float, height: float, placed: list, frame) -> tuple[float, float]:
    """Offset (points) of a label of ``width`` × ``height`` points for the point ``at`` (points from the figure's
    lower left): the first of a ring of places right and left of it, nearest first, whose box overlaps neither the
    boxes in ``placed`` nor leaves ``frame`` (x0, y0, x1, y1); else the one overlapping least. The box is added to
    ``placed``."""
    places = [(dx, dy) for dy in (-16, 12, -30, 26, -44, 40, 54, -58) for dx in (12, -12 - width)]

    def box(off):
        x0, y0 = at[0] + off[0], at[1] + off[1]
        return (x0, y0, x0 + width, y0 + height)

    def cost(off):
        b = box(off)
        over = sum(max(0.0, min(b[2], q[2]) - max(b[0], q[0])) * max(0.0, min(b[3], q[3]) - max(b[1], q[1]))
                   for q in placed)
        outside = (max(0.0, frame[0] - b[0]) + max(0.0, b[2] - frame[2])) * height + \
                  (max(0.0, frame[1] - b[1]) + max(0.0, b[3] - frame[3])) * width
        return over + outside

    best = next((off for off in places if cost(off) == 0), None) or min(places, key=cost)
    placed.append(box(best))
    return best


def validation_scatter(path: Path, rows: list[tuple], title: str, label_worst: int = 4) -> list[str]:
    """Empirical fraction against analytic ξ with Wilson interval bars, nodes and sections.

    Disagreeing loads (Holm-corrected test) are circled in red, with a legend entry; the
    ``label_worst`` largest departures |simulated − analytic| among them (or among all, when
    none disagrees) are labelled with their element and pair. Returns those labels.
    """
    fig, ax = new_figure(figsize=(6.0, 6.2), dpi=110)
    any_bad = False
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
            ax.scatter(x[bad], y[bad], s=70, facecolors="none", edgecolors="red", zorder=3,
                       label=None if any_bad else "disagrees (exact test, Holm-corrected 5 %)")
            any_bad = True
    top = max(1.0, max((max(r[4], r[8]) for r in rows), default=1.0))
    ax.plot([0, top], [0, top], color="0.4", lw=1, ls="--", label="empirical = analytic")
    pool = [r for r in rows if not r[10]] or list(rows)
    worst = sorted(pool, key=lambda r: (-abs(r[5] - r[4]), r[2], r[3], r[0], r[1]))[:label_worst]
    labels = []
    placed: list[tuple[float, float, float, float]] = []  # the labels' boxes so far, points from the figure's corner
    ax.autoscale_view()
    to_pt = 72.0 / fig.dpi
    for r in worst:
        if abs(r[5] - r[4]) <= 0:
            continue
        text = f"{r[3]} ({r[0]}→{r[1]})"
        labels.append(text)
        at = ax.transData.transform((r[4], r[5])) * to_pt
        offset = _label_offset(at, 4.3 * len(text), 10.0, placed, ax.bbox.extents * to_pt)
        ax.annotate(text, (r[4], r[5]), xytext=offset, textcoords="offset points", fontsize=7,
                    color="darkred", arrowprops={"arrowstyle": "-", "color": "0.5", "lw": 0.6}, zorder=4,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.85})
    ax.set_xlabel("analytic ξ (probability per trip)")
    ax.set_ylabel("simulated fraction of trips")
    ax.set_title(title, fontsize=10)
    # below the axes: inside, the legend hid the labels of points far above the diagonal (upper left)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2, frameon=False)
    save(fig, path)
    return labels


def _world(ax, scenario, path_xy=None):
    for poly in scenario.network.obstacles:
        ax.add_patch(Polygon(np.array(poly), closed=True, facecolor="0.85", edgecolor="0.5", zorder=0))
    if scenario.network.landmarks:
        lm = np.array([[m.x, m.y] for m in scenario.network.landmarks])
        ax.scatter(lm[:, 0], lm[:, 1], marker="*", s=140, c="tab:red", zorder=4, label="landmark")
    if path_xy is not None:
        ax.plot(path_xy[:, 0], path_xy[:, 1], color="0.3", lw=1, ls="--", label="planned path", zorder=1)


ELLIPSE_STYLE = {"predict": ("tab:orange", "-"), "fix": ("tab:blue", "-"), "range": ("tab:purple", "-."),
                 "no-fix": ("tab:red", "--")}
"""Colour and line style of the ellipses per event of uncertainty.csv."""


def ellipses(path: Path, scenario, study, path_xy: np.ndarray, title: str, scale: float = 3.0) -> None:
    """3σ position ellipses at the measurement points, before and after each fix (Fig. 7)."""
    from matplotlib.patches import Ellipse

    fig, ax = new_figure(figsize=(8, 4.8), dpi=110)
    _world(ax, scenario, path_xy)
    rows = study.rows
    span = float(np.ptp(path_xy, axis=0).max()) or 1.0
    biggest = max((max(r[4], r[5]) for r in rows), default=0.0) * scale
    exaggerate = max(1, int(round(span / 40 / biggest))) if biggest > 0 else 1
    single = getattr(study, "single_range", set())
    events: set[str] = set()
    for i, r in enumerate(rows):
        if r[-1] == "predict" and not (i + 1 < len(rows) and rows[i + 1][-1] in ("fix", "no-fix")):
            continue
        t, s, x, y, sx, sy, cxy = r[:7]
        cov = np.array([[sx * sx, cxy], [cxy, sy * sy]])
        vals, vecs = np.linalg.eigh(cov)
        ang = np.degrees(np.arctan2(vecs[1, 1], vecs[0, 1]))
        w, h = 2 * scale * exaggerate * np.sqrt(np.maximum(vals[::-1], 0))
        event = "range" if i in single else r[-1]
        colour, ls = ELLIPSE_STYLE[event]
        ax.add_patch(Ellipse((x, y), w, h, angle=ang, fill=False, lw=0.8, color=colour, ls=ls, gid=event))
        events.add(event)
    mag = f", drawn {exaggerate}x" if exaggerate > 1 else ""
    for event, words in (("predict", "before a measurement"), ("fix", "after a fix (two landmarks)"),
                         ("range", "after one landmark's range (one landmark in view)"),
                         ("no-fix", "no fix possible (no landmark in view, or no usable pair)")):
        if event in events:
            colour, ls = ELLIPSE_STYLE[event]
            ax.plot([], [], color=colour, ls=ls, label=f"{scale:g}σ {words}{mag}")
    # the frame: the path and its ellipses with a margin, not the whole hall (a short path's ellipses were specks);
    # the landmarks in view of the path's sensor range stay in it
    reach = max((0.5 * max(p.width, p.height) for p in ax.patches if isinstance(p, Ellipse)), default=0.0)
    lo, hi = path_xy.min(axis=0), path_xy.max(axis=0)
    pad = max(0.15 * span, 2.0, reach)
    lo, hi = lo - pad, hi + pad
    rng = float(getattr(getattr(scenario.robot, "range_sensor", None), "max_range", 0.0) or 0.0)
    for m in scenario.network.landmarks:
        d = np.min(np.hypot(path_xy[:, 0] - m.x, path_xy[:, 1] - m.y))
        if rng and d <= min(rng, 2 * span + pad):
            lo, hi = np.minimum(lo, [m.x - 2, m.y - 2]), np.maximum(hi, [m.x + 2, m.y + 2])
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    # equal scales widen one of these limits to the panel's shape; with autoscaling off matplotlib says
    # so on stderr ("Ignoring fixed x limits ..."). On again, no autoscale is pending (the limits were set
    # after every artist), so the frame stays as set and only the equal aspect widens it.
    ax.set_autoscale_on(True)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(title, fontsize=10)
    # below the axes (as the maps' legend): inside, "best" still hid a landmark or a node label
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)
    save(fig, path)


def sigma_profile(path: Path, runs: list, labels: list[str], tolerance: float, title: str) -> None:
    """σ across (solid) and along (dotted) the course against distance (Figs. 8 and 9)."""
    fig, ax = new_figure(figsize=(8, 4.2), dpi=110)
    for run, label, colour in zip(runs, labels, ("tab:blue", "tab:green", "tab:purple", "tab:brown")):
        s = np.array([r[1] for r in run.rows])
        ax.plot(s, [r[8] for r in run.rows], color=colour, lw=1.2, label=f"across, {label}")
        ax.plot(s, [r[7] for r in run.rows], color=colour, lw=0.8, ls=":", label=f"along, {label}")
    ax.axhline(tolerance, color="tab:red", lw=1, ls="--", label=f"tolerance across {tolerance:g} m")
    ax.set_xlabel("distance along the path s [m]")
    ax.set_ylabel("standard deviation [m]")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, loc="best", ncol=2)  # upper right hid a σ that grows to the path's end
    save(fig, path)


def path_coordinates(points: np.ndarray, path_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Along-track distance s and signed across-track offset d (left of the course positive) of
    ``points`` relative to the polyline ``path_xy``, by the nearest point on the polyline.

    >>> s, d = path_coordinates(np.array([[2.0, 0.1], [5.0, -0.2]]), np.array([[0.0, 0.0], [10.0, 0.0]]))
    >>> [round(float(v), 6) for v in (*s, *d)]
    [2.0, 5.0, 0.1, -0.2]
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    a, b = path_xy[:-1], path_xy[1:]
    ab = b - a
    seg_len = np.linalg.norm(ab, axis=1)
    start = np.concatenate([[0.0], np.cumsum(seg_len)[:-1]])
    s_out, d_out = np.empty(len(pts)), np.empty(len(pts))
    for k in range(0, len(pts), 2048):
        p = pts[k:k + 2048, None, :]
        t = np.clip(((p - a) * ab).sum(axis=2) / np.maximum(seg_len ** 2, 1e-24), 0.0, 1.0)
        foot = a + t[..., None] * ab
        dist = np.linalg.norm(p - foot, axis=2)
        j = dist.argmin(axis=1)
        rows = np.arange(len(j))
        rel = p[:, 0, :] - a[j]
        cross = ab[j, 0] * rel[:, 1] - ab[j, 1] * rel[:, 0]
        s_out[k:k + 2048] = start[j] + t[rows, j] * seg_len[j]
        d_out[k:k + 2048] = np.sign(cross) * dist[rows, j]
    return s_out, d_out


def map_matrix_image(path: Path, scenario, freq: np.ndarray, extent, path_xy: np.ndarray, title: str,
                     tolerance: float | None = None, along: tuple | None = None) -> None:
    """The map matrix: probability that a realised trajectory crosses each cell.

    Two panels: the hall zoomed to the visited cells (plus a margin), and path coordinates —
    distance along the course against the offset across it in centimetres — where a band a few
    centimetres wide along a path of tens of metres is still visible. ``along`` = (path_freq,
    (s0, s1, d0, d1)): the trajectories counted on cells along the path
    (:func:`~robotraffic.localization.map_matrix` with ``along=True``); without it the hall's
    cells are placed by their centres (which stripes where the path is slanted or curved).
    """
    nrow, ncol = freq.shape
    x0, x1, y0, y1 = extent
    cw, ch = (x1 - x0) / max(ncol, 1), (y1 - y0) / max(nrow, 1)
    rr, cc = np.nonzero(freq > 0)
    fig, (ax, ax2) = new_figure(2, 1, figsize=(8, 7.4), dpi=110, gridspec_kw={"height_ratios": [1.1, 1]},
                                layout="constrained")
    vmax = max(float(freq.max()), 1e-12)
    im = ax.imshow(np.ma.masked_equal(freq, 0.0), origin="lower", extent=extent, cmap="magma_r",
                   vmin=0, vmax=vmax, aspect="equal", interpolation="nearest")
    _world(ax, scenario, path_xy)
    if len(rr):
        cx, cy = x0 + (cc + 0.5) * cw, y0 + (rr + 0.5) * ch
        lo = np.array([cx.min(), cy.min()]) - max(cw, ch)
        hi = np.array([cx.max(), cy.max()]) + max(cw, ch)
        margin = 0.05 * float((hi - lo).max()) + 0.5
        lo, hi = lo - margin, hi + margin
        # widen the shorter side to the panel's shape (about 1.8 : 1), so the panel is filled at equal scales
        centre, span = (lo + hi) / 2, hi - lo
        span = np.maximum(span, np.array([span[1] * 1.8, span[0] / 1.8]))
        ax.set_xlim(centre[0] - span[0] / 2, centre[0] + span[0] / 2)
        ax.set_ylim(centre[1] - span[1] / 2, centre[1] + span[1] / 2)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{title}: in the hall (zoomed to the visited cells)", fontsize=10)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="upper right")
    if along is not None and along[0].any():
        pfreq, (s0, s1, d0, d1) = along
        nz = np.flatnonzero(pfreq.any(axis=1))
        ch2 = (d1 - d0) / pfreq.shape[0]
        lo_d, hi_d = d0 + nz[0] * ch2, d0 + (nz[-1] + 1) * ch2
        half = 100 * max(abs(lo_d), abs(hi_d)) * 1.15
        ax2.imshow(np.ma.masked_equal(pfreq, 0.0), origin="lower", cmap="magma_r", vmin=0, vmax=vmax,
                   extent=(s0, s1, 100 * d0, 100 * d1), aspect="auto", interpolation="nearest")
        ax2.axhline(0, color="0.3", lw=0.8, ls="--", label="planned path")
        if tolerance is not None and 300 * tolerance <= 2 * half:
            for sign in (1, -1):
                ax2.axhline(sign * 300 * tolerance, color="tab:blue", lw=0.8, ls=":",
                            label=f"±3 × tolerance across ({3 * tolerance:g} m)" if sign > 0 else None)
        ax2.set_xlim(max(s0, -0.01 * s1), s1)
        ax2.set_ylim(-half, half)
        ax2.legend(fontsize=7, loc="upper right")
    elif len(rr):
        s, d = path_coordinates(np.column_stack([cx, cy]), path_xy)
        d_cm = 100 * d
        ds = max(cw, ch)
        s_edges = np.arange(s.min() - ds / 2, s.max() + ds, ds) if s.max() > s.min() else np.array([s.min() - ds, s.min() + ds])
        half = max(float(np.abs(d_cm).max()) + 50 * ds, 100 * ds) * 1.15  # cm, to the outer cell edges
        d_edges = np.linspace(-half, half, max(int(2 * half / (100 * ds)) + 1, 2) + 1)
        grid = np.zeros((len(d_edges) - 1, len(s_edges) - 1))
        i = np.clip(np.searchsorted(d_edges, d_cm) - 1, 0, grid.shape[0] - 1)
        j = np.clip(np.searchsorted(s_edges, s) - 1, 0, grid.shape[1] - 1)
        np.maximum.at(grid, (i, j), freq[rr, cc])
        ax2.imshow(np.ma.masked_equal(grid, 0.0), origin="lower", cmap="magma_r", vmin=0, vmax=vmax,
                   extent=(s_edges[0], s_edges[-1], d_edges[0], d_edges[-1]), aspect="auto", interpolation="nearest")
        ax2.axhline(0, color="0.3", lw=0.8, ls="--", label="planned path")
        if tolerance is not None and 300 * tolerance <= 2 * half:
            for sign in (1, -1):
                ax2.axhline(sign * 300 * tolerance, color="tab:blue", lw=0.8, ls=":",
                            label=f"±3 × tolerance across ({3 * tolerance:g} m)" if sign > 0 else None)
        ax2.set_ylim(d_edges[0], d_edges[-1])
        ax2.legend(fontsize=7, loc="upper right")
    ax2.set_xlabel("distance along the path s [m]")
    ax2.set_ylabel("offset across the path [cm]")
    ax2.set_title("the same trajectories on cells along the path (across the course stretched)" if along is not None
                  else "the same cells in path coordinates (across the course stretched)", fontsize=10)
    cb = fig.colorbar(im, ax=[ax, ax2], shrink=0.8)
    cb.set_label("probability of crossing the cell")
    save(fig, path, tight=False)
