"""The replay of a simulation: ``hops.csv``, ``replay.html`` and ``figures/replay.gif`` (docs/replay.md).

Where a robot is at time t follows from its hop records (:class:`robotraffic.sim.records.HopRecord`)
alone: between hops it stands at the node it last entered (its start before the first);
during a hop from u to x that started at t0 it drives the straight line from u to x at a
constant pace, covering the fraction f = min(1, (t − t0) / τ) with τ = length / min(speed,
speed_limit) the section's travel time, then waits at the end until it enters x at t_end.
An operator move (t_start == t_end) is a jump. In open mode a robot is there from its trip's
departure until its arrival; in fleet mode all the time.

The page and the figure draw the same positions; ``replay.html`` computes them in its own
JavaScript from the same rule, and ``window.replay.positions()`` reports what it drew (the
browser test checks that against hops.csv).
"""

from __future__ import annotations

import bisect
import json
import math
from importlib import resources
from pathlib import Path

import numpy as np

from ..network import RoadNetwork
from ..scenario import Scenario
from ..sim.records import HOP_COLUMNS, SimResult
from .csvio import write_csv

__all__ = ["HOP_COLUMNS", "hop_rows", "write_hops_csv", "replay_data", "write_replay_html", "replay_gif",
           "replay_markdown", "MAX_HTML_BYTES", "MAX_HOPS_HTML", "GIF_FRAMES", "positions_at"]

MAX_HTML_BYTES = 20_000_000  # replay.html stays under this (about 20 MB)
MAX_HOPS_HTML = 500_000  # hop rows embedded at most (about 31 bytes each in JSON)
GIF_FRAMES = 120  # frames of figures/replay.gif at most
_KIND_CODE = {"trip": 0, "empty": 1, "loaded": 2}


def recorded(results: list[SimResult] | None) -> bool:
    """Whether the runs kept their hops (``simulation.record: [hops]`` or ``run --replay``)."""
    return bool(results) and all(r.hop_records is not None for r in results)


def hop_rows(net: RoadNetwork, results: list[SimResult]):
    """Rows of ``hops.csv``: (replication, robot, trip, from, to, t_start, t_end), node ids.

    Sorted by replication and robot; each robot's hops in the order it drove them
    (chronological). ``t_end`` is empty for a hop still under way at the end of the run.
    """
    ids = net.node_ids
    for res in sorted(results, key=lambda r: r.replication):
        for h in sorted(res.hop_records or [], key=lambda h: h.robot):  # stable: keeps each robot's order
            yield (h.replication, h.robot, h.trip, ids[h.origin], ids[h.target], h.t_start, h.t_end)


def write_hops_csv(folder: Path, net: RoadNetwork, results: list[SimResult]) -> None:
    write_csv(folder / "hops.csv", HOP_COLUMNS, hop_rows(net, results))


def _travel(scenario: Scenario, net: RoadNetwork) -> dict[tuple[int, int], float]:
    """Travel time τ of every arc (u, x): length / min(speed, speed_limit), seconds."""
    speed = scenario.simulation.speed
    out = {}
    for a in range(net.n_arcs):
        sec = net.sections[int(net.arc_section[a])]
        out[(int(net.tail[a]), int(net.head[a]))] = float(net.length[a]) / min(speed, sec.speed_limit or math.inf)
    return out


def _robots(res: SimResult, mode: str, until: float) -> list[dict]:
    """Per robot: start node, when it is there, its hops up to ``until`` (t_start < until)."""
    hops: dict[int, list] = {}
    for h in res.hop_records or []:
        if h.t_start < until:
            hops.setdefault(h.robot, []).append(h)
    kinds = {t.trip: t.kind for t in res.trips}
    out = []
    if mode == "fleet":
        starts = dict(res.robot_starts)
        for rid in sorted(set(starts) | set(hops)):
            hs = hops.get(rid, [])
            start = starts.get(rid, hs[0].origin if hs else 0)
            out.append({"id": rid, "start": start, "appear": 0.0, "leave": None, "hops": hs})
    else:  # open: one robot per trip, there from departure to arrival
        for t in sorted(res.trips, key=lambda t: t.robot):
            if t.depart >= until:
                continue
            out.append({"id": t.robot, "start": t.origin, "appear": t.depart, "leave": t.arrive,
                        "hops": hops.get(t.robot, [])})
    trips: dict[int, list] = {}
    for t in sorted(res.trips, key=lambda t: (t.robot, t.depart, t.trip)):
        if t.depart < until:
            trips.setdefault(t.robot, []).append(
                [round(t.depart, 4), None if t.arrive is None else round(t.arrive, 4), _KIND_CODE.get(t.kind, 0)])
    for r in out:
        r["hops"] = [[h.origin, h.target, round(h.t_start, 4), None if h.t_end is None else round(h.t_end, 4),
                      h.trip, _KIND_CODE.get(kinds.get(h.trip), 0)] for h in r["hops"]]
        r["trips"] = trips.get(r["id"], [])  # [depart, arrive (null: under way), kind code]: what it is doing
        r["appear"] = round(r["appear"], 4)
        r["leave"] = None if r["leave"] is None else round(r["leave"], 4)
    return out


def _cut_time(results: list[SimResult], budget: int) -> float:
    """The time T up to which every replication is kept: hops starting before T number at most ``budget``."""
    starts = sorted(h.t_start for r in results for h in r.hop_records or [])
    if len(starts) <= budget:
        return math.inf
    return starts[budget]


def replay_data(scenario: Scenario, net: RoadNetwork, results: list[SimResult], budget: int = MAX_HOPS_HTML) -> dict:
    """What ``replay.html`` embeds: the network, per replication the robots and their hops, the events.

    Sampling rule: when all replications together have more than ``budget`` hops, every
    replication is kept from t = 0 up to the same time T, the start time of hop number
    ``budget + 1`` in time order; later hops, trips and events are left out and ``left_out``
    says so. With fewer hops nothing is left out (T = the end of each run).
    """
    cut = _cut_time(results, budget)
    travel = _travel(scenario, net)
    caps = [c if c is not None else None for c in net.capacity]
    sections = []
    for s in net.sections:
        lanes = s.lanes if (s.single_lane or s.oneway) else 2 * s.lanes
        sections.append({"id": s.id, "u": s.u, "v": s.v, "capacity": lanes, "oneway": s.oneway,
                         "single_lane": s.single_lane, "lanes": s.lanes})
    reps = []
    total = shown = 0
    for res in sorted(results, key=lambda r: r.replication):
        total += len(res.hop_records or [])
        end = min(res.end_time, cut)
        robots = _robots(res, scenario.simulation.mode, cut)
        shown += sum(len(r["hops"]) for r in robots)
        events = [[round(d.time, 4), d.kind, [int(x) for x in d.robots.split()], d.resources.split(), d.resolution]
                  for d in sorted(res.deadlocks, key=lambda d: d.time) if d.time <= end]
        reps.append({"replication": res.replication, "end": round(end, 4), "end_time": round(res.end_time, 4),
                     "halted": res.halted, "robots": robots, "events": events})
    left_out = ""
    if math.isfinite(cut):
        left_out = (f"sampled: the replay shows t = 0 to {cut:.1f} s of every replication ({shown:,} of {total:,} "
                    f"hops); the later hops, trips, deadlocks and gridlocks are left out to keep the file under "
                    f"{MAX_HTML_BYTES / 1e6:.0f} MB (hops.csv has them all)")
    return {
        "name": scenario.name,
        "mode": scenario.simulation.mode,
        "speed": scenario.simulation.speed,
        "nodes": [{"id": nid, "x": float(x), "y": float(y), "kind": k, "capacity": c}
                  for nid, (x, y), k, c in zip(net.node_ids, net.xy.tolist(), net.kind, caps)],
        "sections": sections,
        "travel": [[u, x, round(t, 6)] for (u, x), t in sorted(travel.items())],
        "obstacles": [[list(p) for p in poly] for poly in scenario.network.obstacles],
        "replications": reps,
        "left_out": left_out,
        "hops_shown": shown,
        "hops_total": total,
    }


def _html(data: dict) -> str:
    template = resources.files("robotraffic.report").joinpath("replay_template.html").read_text(encoding="utf-8")
    blob = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    head, tail = template.split("__DATA__", 1)  # one pass each: neither the name nor the data is searched
    return head.replace("__TITLE__", _escape(data["name"]), 1) + blob + tail


def _escape(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def write_replay_html(path: Path, scenario: Scenario, net: RoadNetwork, results: list[SimResult]) -> dict:
    """Write ``replay.html`` (one self-contained file) and return the data embedded.

    The hop budget halves until the page fits in :data:`MAX_HTML_BYTES`.
    """
    budget = MAX_HOPS_HTML
    while True:
        data = replay_data(scenario, net, results, budget)
        text = _html(data)
        if len(text.encode("utf-8")) <= MAX_HTML_BYTES or budget < 1000:
            break
        budget //= 2
    Path(path).write_text(text, encoding="utf-8")
    return data


IDLE = 3  # drawn kind code of a robot whose trip has ended (dwelling, idle, between trips)


def _kind_now(trips: list, t: float) -> int:
    """Kind code drawn for a robot at time t: the kind of the trip it is on (``trips`` rows
    [depart, arrive or None, kind], sorted by depart; 2 loaded), :data:`IDLE` between trips."""
    on = IDLE
    for depart, arrive, kind in trips:
        if depart > t:
            break
        on = kind if arrive is None or t < arrive else IDLE
    return on


def positions_at(net: RoadNetwork, travel: dict, robots: list[dict], t: float,
                 starts: list[list[float]] | None = None, kinds: dict | None = None) -> dict[int, tuple[float, float]]:
    """Where each robot present at time t is drawn (the rule of the module docstring), metres.

    ``starts``: each robot's hop start times (computed when not given). ``kinds``: when given,
    filled with robot -> kind code of the trip of its current or last hop (2 loaded).
    """
    out = {}
    xy = net.xy
    for k, r in enumerate(robots):
        if t < r["appear"] or (r["leave"] is not None and t >= r["leave"]):
            continue
        hs = r["hops"]
        i = bisect.bisect_right(starts[k] if starts is not None else [h[2] for h in hs], t) - 1
        if kinds is not None:
            kinds[r["id"]] = _kind_now(r.get("trips", []), t)
        if i < 0:
            p = xy[r["start"]]
        else:
            u, x, t0, t1 = hs[i][:4]
            if t1 is None or t < t1:
                tau = travel.get((u, x))
                f = 1.0 if not tau else min(1.0, (t - t0) / tau)
                p = xy[u] + f * (xy[x] - xy[u])
            else:
                p = xy[x]
        out[r["id"]] = (float(p[0]), float(p[1]))
    return out


def replay_gif(path: Path, scenario: Scenario, net: RoadNetwork, data: dict, frames: int = GIF_FRAMES) -> dict:
    """``figures/replay.gif``: replication 0 (the first) in at most ``frames`` frames, evenly spaced in time.

    matplotlib draws the map once (network, axes, labels); every frame is that picture with
    the robots drawn on it by Pillow (what matplotlib's PillowWriter writes with, without
    redrawing the axes 120 times: about 2 ms a frame instead of 0.1-0.4 s). One fixed palette
    for all frames, so the file is small and the same for the same run.

    Returns {"frames", "step", "end"} for the summary.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Polygon
    from PIL import Image, ImageDraw, ImageFont

    from .figures import oneway_arrows, section_segments

    rep = data["replications"][0]
    end = max(rep["end"], 1e-9)
    n = max(2, min(frames, int(end) + 1))
    times = np.linspace(0.0, end, n)
    travel = {(u, x): t for u, x, t in data["travel"]}
    fig, ax = plt.subplots(figsize=(6.0, 4.8), dpi=80)
    for poly in scenario.network.obstacles:
        ax.add_patch(Polygon(np.array(poly), closed=True, facecolor="0.88", edgecolor="0.6", zorder=0))
    segs = section_segments(net)
    ax.add_collection(LineCollection(segs, colors="0.6", linewidths=1.5, zorder=1))
    oneway_arrows(ax, net, color="0.25", lw=1.0, head=(0.6, 0.3), zorder=1.5, segs=segs)  # as on the maps
    dock = np.array([k == "dock" for k in net.kind])
    ax.scatter(net.xy[~dock, 0], net.xy[~dock, 1], s=14, c="0.45", zorder=2)
    ax.scatter(net.xy[dock, 0], net.xy[dock, 1], s=40, marker="s", c="0.3", zorder=2)
    pad = 0.05 * max(float(np.ptp(net.xy[:, 0])), float(np.ptp(net.xy[:, 1])), 1.0)
    # the node labels sit up and right of their node: room for them at the right and top edges
    ax.set_xlim(net.xy[:, 0].min() - pad, net.xy[:, 0].max() + 2.5 * pad)
    ax.set_ylim(net.xy[:, 1].min() - pad, net.xy[:, 1].max() + 1.5 * pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if net.n_nodes <= 40:
        for i, nid in enumerate(net.node_ids):
            ax.annotate(nid, net.xy[i], xytext=(4, 4), textcoords="offset points", fontsize=6, color="0.35")
    ax.set_title(f"{data['name']}: replay of replication {rep['replication']}", fontsize=9)
    # what the robots' colours mean (drawn by Pillow below, in these colours): a stranger found it only in the docs
    from matplotlib.lines import Line2D

    def robot(colour, label, ring=False):
        return Line2D([], [], ls="none", marker="o", markersize=8 if ring else 5, label=label,
                      markerfacecolor="none" if ring else colour, markeredgecolor=colour if ring else "k",
                      markeredgewidth=1.5 if ring else 0.8)

    fig.legend(handles=[robot("#1f77b4", "empty trip (open mode: a trip)"), robot("#ff7f0e", "loaded"),
                        robot("#a0a0a0", "idle or dwelling"), robot("#d62728", "in a deadlock or gridlock", True)],
               loc="lower right", ncol=2, fontsize=6, frameon=False, borderaxespad=0.2)
    fig.tight_layout(rect=(0, 0.08, 1, 1))  # room at the bottom for the clock and the legend
    fig.canvas.draw()
    base = Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[..., :3].copy())
    height = base.size[1]
    to_px = ax.transData.transform
    radius = max(2.5, min(6.0, 0.45 * float(np.diff(to_px([[0, 0], [1, 0]])[:, 0])[0])))
    plt.close(fig)
    colours = {"empty": (31, 119, 180), "loaded": (255, 127, 14), "idle": (160, 160, 160), "ring": (214, 39, 40),
               "ink": (0, 0, 0)}
    palette = base.quantize(colors=60, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    entries = palette.getpalette()[: 60 * 3]  # the map's colours, then the robots' exactly
    for c in colours.values():
        entries += list(c)
    palette.putpalette(entries + [255, 255, 255] * (256 - len(entries) // 3))
    font = ImageFont.load_default()
    window = max(end / n, 1.0)
    starts = [[h[2] for h in r["hops"]] for r in rep["robots"]]
    images = []
    for t in times:
        t = float(t)
        kinds: dict = {}
        pos = positions_at(net, travel, rep["robots"], t, starts, kinds)
        im = base.copy()
        draw = ImageDraw.Draw(im)
        pts = {r: to_px([p])[0] for r, p in pos.items()}
        for r, (x, y) in pts.items():
            y = height - y
            fill = colours["loaded"] if kinds[r] == 2 else colours["idle"] if kinds[r] == IDLE else colours["empty"]
            draw.ellipse([x - radius, y - radius, x + radius, y + radius], fill=fill, outline=colours["ink"])
        for ev in rep["events"]:
            if t - window <= ev[0] <= t:
                for r in ev[2]:
                    if r in pts:
                        x, y = pts[r][0], height - pts[r][1]
                        q = radius + 5
                        draw.ellipse([x - q, y - q, x + q, y + q], outline=colours["ring"], width=2)
        draw.text((10, height - 16), f"t = {t:8.1f} s   {len(pos)} robot{'' if len(pos) == 1 else 's'}", fill=colours["ink"], font=font)
        images.append(im.quantize(palette=palette, dither=Image.Dither.NONE))
    images[0].save(str(path), save_all=True, append_images=images[1:], duration=125, loop=0, optimize=False)
    return {"frames": n, "step": float(times[1] - times[0]), "end": end}


def replay_markdown(results: list[SimResult], data: dict | None, gif: dict | None, gif_path: str | None) -> list[str]:
    """The summary's "Replay" part: the files, what the replay shows, what it left out."""
    total = sum(len(r.hop_records or []) for r in results)
    open_ = sum(1 for r in results for h in (r.hop_records or []) if h.t_end is None)
    lines = ["## Replay", "",
             f"`hops.csv`: {total:,} hops ({total - open_:,} completed, the simulation table's count, and "
             f"{open_:,} still under way at the end), every section a robot drove from node to node (t_start when it left "
             "the node, t_end when it entered the next; empty t_end: still under way at the end; docs/replay.md)."]
    if data is not None:
        reps = len(data["replications"])
        lines += ["", f"[`replay.html`](replay.html): open it in a browser (one file, no network needed); it moves "
                  f"every robot over simulated time, colours places by occupancy and marks deadlocks and gridlocks; "
                  f"{reps} replication(s) to choose from, play/pause, speed and a time slider."]
        lines += ["", f"Left out: {data['left_out']}." if data["left_out"]
                  else "Left out: nothing (every hop is in the replay)."]
    if gif is not None and gif_path:
        lines += ["", f"![Replay]({gif_path})", "",
                  f"*Replay of replication {data['replications'][0]['replication']}: {gif['frames']} frames, one every "
                  f"{gif['step']:.1f} s of simulated time from t = 0 to {gif['end']:.1f} s; blue: robots (empty or "
                  "open-mode trip), orange: loaded, grey: between trips (idle or dwelling), red rings: robots of a "
                  "deadlock or gridlock.*"]
    return lines
