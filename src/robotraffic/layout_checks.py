"""Checks of a layout's geometry that the scenario schema cannot make.

:func:`unjoined_crossings`: road sections that cross (or overlap) each other away from a shared
node. The road graph knows only its nodes: two robots on such sections pass through each other
where the aisles meet, and no crossing capacity or priority applies there. A real crossing needs a
node at the meeting point, splitting both sections.

:func:`simulation_notes`: settings of ``simulation:`` that are valid but implausible for this layout —
far more robots than the network has places to drive in, a speed no AGV drives.

:func:`obstacle_findings`: obstacles (racks, walls) that a road section runs through, that hold a
node or a landmark inside, or whose outline crosses itself — a robot would drive through a rack, a
landmark inside one is seen by nobody (its walls block every line of sight).

:func:`landmark_notes`: landmarks given twice, and landmarks standing inside a road section's driving corridor
(:func:`landmarks_in_corridors`: closer to its centre line than half its ``width``, or than
:data:`SITE_CLEARANCE` without one).
"""

from __future__ import annotations

import math

__all__ = ["unjoined_crossings", "crossing_notes", "obstacle_findings", "obstacle_notes", "layout_notes",
           "simulation_notes", "network_places", "oversized_fleets", "landmark_notes", "localization_notes",
           "obstacle_polygons", "landmarks_in_corridors", "SITE_CLEARANCE"]


def unjoined_crossings(network, limit: int = 50) -> list[tuple[str, str, float, float]]:
    """Pairs of road sections whose straight centre lines (node to node, metres) meet at a point
    that is not a node both share: ``(section a, section b, x, y)`` with (x, y) a point where they
    meet, sorted by section ids; at most ``limit``. Uses shapely's STRtree (bounding boxes first),
    so a layout of thousands of sections is checked in well under a second."""
    import shapely
    from shapely.geometry import LineString

    nodes = {n.id: (float(n.x), float(n.y)) for n in network.nodes}
    edges = [e for e in network.edges if e.from_ in nodes and e.to in nodes and nodes[e.from_] != nodes[e.to]]
    lines = [LineString([nodes[e.from_], nodes[e.to]]) for e in edges]
    if len(lines) < 2:
        return []
    tree = shapely.STRtree(lines)
    left, right = tree.query(lines, predicate="intersects")
    out = []
    for i, j in zip(left.tolist(), right.tolist()):
        if i >= j:
            continue
        a, b = edges[i], edges[j]
        shared = {a.from_, a.to} & {b.from_, b.to}
        if len(shared) == 2:
            continue  # two sections between the same nodes (parallel ways): they meet at their ends
        if shared:  # straight lines from one node meet elsewhere only when they overlap: same heading
            (s0,) = shared
            o = nodes[s0]
            pa = nodes[a.to if a.from_ == s0 else a.from_]
            pb = nodes[b.to if b.from_ == s0 else b.from_]
            ua, ub = (pa[0] - o[0], pa[1] - o[1]), (pb[0] - o[0], pb[1] - o[1])
            cross = ua[0] * ub[1] - ua[1] * ub[0]
            dot = ua[0] * ub[0] + ua[1] * ub[1]
            scale = (ua[0] ** 2 + ua[1] ** 2) ** 0.5 * (ub[0] ** 2 + ub[1] ** 2) ** 0.5
            if not (abs(cross) <= 1e-9 * scale and dot > 0):
                continue
            near = pa if ua[0] ** 2 + ua[1] ** 2 <= ub[0] ** 2 + ub[1] ** 2 else pb  # the shorter one's far end
            out.append((_sid(a), _sid(b), round(near[0], 3), round(near[1], 3)))
            continue
        p = lines[i].intersection(lines[j]).representative_point()
        out.append((_sid(a), _sid(b), round(float(p.x), 3), round(float(p.y), 3)))
    out.sort()
    return out[:limit]


def _sid(edge) -> str:
    return edge.id or f"{edge.from_}-{edge.to}"


def crossing_notes(network) -> list[str]:
    """One sentence when road sections cross away from a shared node (:func:`unjoined_crossings`): what
    ``check`` notes, ``run`` warns and the summary says under the network."""
    found = unjoined_crossings(network)
    if not found:
        return []
    at = {(round(float(n.x), 3), round(float(n.y), 3)): n.id for n in network.nodes}

    def where(a: str, b: str, x: float, y: float) -> str:
        node = at.get((x, y))  # a section that runs through a node overlaps the sections that end there
        return f"{a} and {b} at ({x:g}, {y:g})" + (f", where {a if node not in a.split('-') else b} runs through "
                                                   f"node {node}" if node is not None else "")

    shown = "; ".join(where(*f) for f in found[:5])
    more = f" and {len(found) - 5} more" if len(found) > 5 else ""
    through = any((x, y) in at for _, _, x, y in found)
    return [f"road sections cross without a node where they meet: {shown}{more}; robots on them pass through "
            "each other there (no crossing capacity or priority applies): put a crossing node at each point and "
            "split the sections" + (" (a section that runs through a node: split it at that node)" if through else "")]


def obstacle_polygons(network, invalid: list[str] | None = None) -> list:
    """The obstacles as shapely polygons (metres), one per ``network.obstacles`` entry, in order; an outline that
    crosses itself is read as the area it encloses (``buffer(0)``) and, when ``invalid`` is given, named there
    (``obstacles.i (why)``)."""
    from shapely.geometry import Polygon
    from shapely.validation import explain_validity

    polys = []
    for i, pts in enumerate(network.obstacles):
        poly = Polygon([(float(x), float(y)) for x, y in pts])
        if not poly.is_valid:
            if invalid is not None:
                invalid.append(f"obstacles.{i} ({explain_validity(poly)})")
            poly = poly.buffer(0)
        polys.append(poly)
    return polys


def obstacle_findings(network) -> dict[str, list[str]]:
    """What of the layout lies inside an obstacle (polygon interior, metres): ``sections`` a centre line
    runs through (more than touching the outline), ``nodes`` and ``landmarks`` strictly inside, and
    ``invalid`` obstacles whose outline crosses itself (index in ``network.obstacles``)."""
    from shapely.geometry import LineString, Point

    out: dict[str, list[str]] = {"sections": [], "nodes": [], "landmarks": [], "invalid": []}
    polys = obstacle_polygons(network, out["invalid"])
    if not polys:
        return out
    nodes = {n.id: (float(n.x), float(n.y)) for n in network.nodes}
    for nid, xy in nodes.items():
        if any(p.contains(Point(xy)) for p in polys):
            out["nodes"].append(nid)
    for lm in network.landmarks:
        if any(p.contains(Point(float(lm.x), float(lm.y))) for p in polys):
            out["landmarks"].append(lm.id)
    for e in network.edges:
        if e.from_ in nodes and e.to in nodes and nodes[e.from_] != nodes[e.to]:
            line = LineString([nodes[e.from_], nodes[e.to]])
            if any(line.intersection(p).length > 1e-6 for p in polys):
                out["sections"].append(_sid(e))
    return out


def obstacle_notes(network) -> list[str]:
    """One sentence per kind of :func:`obstacle_findings`: what ``check`` notes, ``run`` warns and the summary
    says under the network."""
    f = obstacle_findings(network)

    def some(items: list[str]) -> str:
        return ", ".join(items[:6]) + (f" and {len(items) - 6} more" if len(items) > 6 else "")

    out = []
    if f["sections"]:
        out.append(f"road sections run through an obstacle: {some(f['sections'])} (the robots would drive through "
                   "a rack or wall; the obstacle still blocks the landmarks' line of sight)")
    if f["nodes"]:
        out.append(f"nodes lie inside an obstacle: {some(f['nodes'])}")
    if f["landmarks"]:
        out.append(f"landmarks lie inside an obstacle, where its walls hide them from every robot: {some(f['landmarks'])}")
    if f["invalid"]:
        out.append(f"obstacle outlines cross themselves: {some(f['invalid'])} (read as the area they enclose)")
    return out


LANDMARK_SAME_PLACE = 0.05
"""Metres: two landmarks closer than this stand at the same place (:func:`landmark_notes`)."""


def landmark_notes(network) -> list[str]:
    """Landmarks at the same place (closer than :data:`LANDMARK_SAME_PLACE`): a fix takes each as an
    independent range, so a landmark given twice (a copy-paste slip) makes the fixes look better than one
    landmark gives; and landmarks inside a driving corridor (:func:`landmarks_in_corridors`). One sentence
    (no final stop) per kind, or none."""
    lms = [(m.id, float(m.x), float(m.y)) for m in network.landmarks]
    same = [(a[0], b[0], ((a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2) ** 0.5)
            for i, a in enumerate(lms) for b in lms[i + 1:]
            if (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2 < LANDMARK_SAME_PLACE ** 2]
    out = []
    if same:
        pairs = ", ".join(f"{a} and {b} ({d:.2f} m apart)" for a, b, d in same[:5]) + (", ..." if len(same) > 5 else "")
        out.append(f"landmarks at the same place: {pairs} — a fix takes each as an independent range, which "
                   "overstates what one landmark there gives; remove the copy")
    inside = landmarks_in_corridors(network)
    if inside:
        widths = {_sid(e): e.width for e in network.edges}
        where = ", ".join(f"{lm} on {sec} ({d:.2f} m from its centre line, " + (
            f"half its width {hw:g} m)" if widths.get(sec) is not None else
            f"which has no width: within {hw:g} m of it)") for lm, sec, d, hw in inside[:5]) + (
            ", ..." if len(inside) > 5 else "")
        out.append(f"landmarks stand in a road section's driving corridor: {where} — a robot would drive into "
                   "them; move them beside the aisle (`plan-landmarks` keeps its sites out of the corridors)")
    return out


SITE_CLEARANCE = 0.5
"""Metres a landmark keeps from the centre line of a section without a ``width`` (with one: half of it) — the
candidate sites of ``plan-landmarks`` (``planning.candidate_sites``) and the landmarks ``check`` names
(:func:`landmarks_in_corridors`)."""


def landmarks_in_corridors(network) -> list[tuple[str, str, float, float]]:
    """Landmarks closer to a road section's centre line than half its ``width`` (metres), or than
    :data:`SITE_CLEARANCE` where it has none: a post or reflector there stands in the robots' way. Returns
    (landmark id, section id, distance from the centre line, the clearance it lacks: half the width or
    :data:`SITE_CLEARANCE`), the nearest such section per landmark, in the landmarks' order."""
    nodes = {n.id: (float(n.x), float(n.y)) for n in network.nodes}
    out = []
    for lm in network.landmarks:
        px, py = float(lm.x), float(lm.y)
        best = None
        for e in network.edges:
            if e.from_ not in nodes or e.to not in nodes:
                continue
            clear = e.width / 2 if e.width is not None else SITE_CLEARANCE
            (ax, ay), (bx, by) = nodes[e.from_], nodes[e.to]
            dx, dy = bx - ax, by - ay
            t = ((px - ax) * dx + (py - ay) * dy) / max(dx * dx + dy * dy, 1e-12)
            t = min(1.0, max(0.0, t))
            d = math.hypot(ax + t * dx - px, ay + t * dy - py)
            if d < clear - 1e-9 and (best is None or d < best[2]):
                best = (lm.id, _sid(e), d, clear)
        if best is not None:
            out.append(best)
    return out


SHORT_LENGTH_TOLERANCE = 1e-3
"""Metres a section's ``length`` may fall short of the straight line between its nodes without a note (layouts in
whole millimetres, such as openTCS plant models, round it)."""


def localization_notes(scenario) -> list[str]:
    """Position-error settings that cannot work, one sentence each (no final stop): a landmark farther than the
    range sensor's ``max_range`` from every road section (no robot ever ranges it), a section ``length`` shorter
    than the line between its nodes (the simulation and the position error then disagree), and a planned path
    (``localization.paths``) that runs through an obstacle (its points sampled every 0.1 m)."""
    import numpy as np

    from .network import RoadNetwork
    from .scenario import RobotConfig

    out: list[str] = []
    net = scenario.network
    robot = scenario.robot or RobotConfig()
    reach = robot.range_sensor.max_range
    if net.landmarks and net.edges:
        from .planning import _segment_distance

        rn = RoadNetwork(scenario)
        a = np.array([rn.xy[sec.u] for sec in rn.sections])
        b = np.array([rn.xy[sec.v] for sec in rn.sections])
        far = []
        for m in net.landmarks:
            d = float(np.min(_segment_distance(np.array([m.x, m.y], dtype=float), a, b)))
            if d > reach:
                far.append(f"{m.id} ({d:.0f} m)")
        if far:
            out.append(f"network.landmarks: {', '.join(far[:5])}{', ...' if len(far) > 5 else ''} farther than the range "
                       f"sensor's max_range ({reach:g} m) from every road section: no robot ever ranges "
                       f"{'it' if len(far) == 1 else 'them'}")
    pos = {n.id: (n.x, n.y) for n in net.nodes}
    short = []
    for i, e in enumerate(net.edges):
        if e.length is None:
            continue
        (x0, y0), (x1, y1) = pos[e.from_], pos[e.to]
        straight = math.hypot(x1 - x0, y1 - y0)
        if e.length < straight * (1 - 1e-9) - SHORT_LENGTH_TOLERANCE:
            short.append(f"network.edges.{i} ({e.section_id}: {e.length:g} m, its nodes {straight:.4g} m apart)")
    if short:
        out.append(f"{'; '.join(short[:5])}{'; ...' if len(short) > 5 else ''}: a length shorter than the straight line "
                   "between its nodes — the simulation times the trips over the length, the position error follows "
                   "the nodes' positions, so the two disagree there (a longer length is a curve: fine)")
    loc = scenario.localization
    if loc is not None:
        out += path_speed_notes(scenario)
    if loc is not None and net.obstacles:
        from shapely.geometry import Point

        from .localization.study import build_path

        polys = obstacle_polygons(net)
        for i, spec in enumerate(loc.paths):
            try:
                path = build_path(scenario, spec)
            except Exception:  # noqa: BLE001 - a path the study refuses is reported there
                continue
            xy, _ = path.at(np.linspace(0.0, path.length, max(2, int(path.length / 0.1) + 1)))
            hit = next(((x, y, k) for x, y in xy for k, poly in enumerate(polys) if poly.contains(Point(x, y))), None)
            if hit is not None:
                out.append(f"localization.paths.{i}: path {spec.id!r} runs through obstacle {hit[2]} "
                           f"(network.obstacles.{hit[2]}) at ({hit[0]:.2f}, {hit[1]:.2f}): no robot can drive it")
    return out


def path_speed_notes(scenario) -> list[str]:
    """Path studies through ``nodes`` at a speed the robots do not drive there, one sentence per path (no final
    stop). A section is driven at min(``simulation.speed``, its ``speed_limit``) (m/s; DESIGN: travel time =
    length / min(speed, speed_limit)); the error across grows with the distance driven between fixes, so a study
    at another speed rates an error the fleet does not have. Named: a ``speed`` given above the speed driven on
    some of the path's sections, and a ``speed`` left at its default (1 m/s) where the sections are driven at
    another (a study faster or slower on purpose — the paper's slowing down — gives its speed and is not named
    unless it exceeds a section's limit)."""
    loc = scenario.localization
    cfg = scenario.simulation
    drive = float(cfg.speed) if cfg is not None else None
    by_ends: dict = {}
    for e in scenario.network.edges:
        by_ends.setdefault((e.from_, e.to), e)
        if not e.oneway:
            by_ends.setdefault((e.to, e.from_), e)
    out = []
    for i, spec in enumerate(loc.paths):
        if not spec.nodes:
            continue
        driven = []
        for u, v in zip(spec.nodes, spec.nodes[1:]):
            e = by_ends.get((u, v))
            if e is None:
                continue  # a path the study refuses is reported there
            speeds = [x for x in (e.speed_limit, drive) if x is not None]
            if speeds:
                driven.append((float(min(speeds)), e.section_id))
        given = "speed" in spec.model_fields_set
        faster = sorted({sid for v, sid in driven if spec.speed > v * (1 + 1e-9)})
        other = sorted({v for v, _ in driven if abs(spec.speed - v) > 1e-9 * v})
        if given and faster:
            low = min(v for v, sid in driven if sid in faster)
            out.append(f"localization.paths.{i}: path {spec.id!r} is studied at {spec.speed:g} m/s, faster than the "
                       f"robots drive {', '.join(faster[:5])}{', ...' if len(faster) > 5 else ''} (down to {low:g} "
                       "m/s, min(simulation.speed, speed_limit)): its error there is not the fleet's")
        elif not given and other:
            out.append(f"localization.paths.{i}: path {spec.id!r} is studied at the default speed {spec.speed:g} "
                       f"m/s; the robots drive its sections at {', '.join(f'{v:g}' for v in other[:4])} m/s "
                       "(min(simulation.speed, speed_limit)): give the path `speed:` to study what they drive")
    return out


def layout_notes(network) -> list[str]:
    """Every note of this module (:func:`crossing_notes`, :func:`obstacle_notes`, :func:`landmark_notes`),
    one sentence each."""
    return crossing_notes(network) + obstacle_notes(network) + landmark_notes(network)


PLACES_FACTOR = 2
"""A fleet of more than this many times :func:`network_places` robots is named by :func:`simulation_notes`."""

FEW_TRIPS = 10
"""Fewer trips (tasks) than this expected after the warm-up are named by :func:`simulation_notes`."""

AGV_SPEED = 5.0
"""m/s; a ``simulation.speed`` above it is named (AGVs drive about 0.5–2 m/s)."""


def network_places(network) -> int:
    """Robots the network holds on its road sections and capacity-limited nodes at once: every section's
    lanes per direction (one lane for a single-lane section, one direction for a one-way one) plus the
    capacities of the nodes that have one. Docks and nodes without a capacity hold any number."""
    lanes = sum(e.lanes * (1 if (e.oneway or e.single_lane) else 2) for e in network.edges)
    return int(lanes + sum(n.effective_capacity for n in network.nodes
                           if n.effective_capacity is not None and n.kind != "dock"))


def oversized_fleets(network, sizes) -> tuple[int, list[int]]:
    """(:func:`network_places`, the fleet sizes of ``sizes`` larger than :data:`PLACES_FACTOR` times it): fleets
    most of whose robots can only wait at their docks."""
    places = network_places(network)
    return places, [int(n) for n in sizes if places and n > PLACES_FACTOR * places]


def demand_notes(scenario) -> list[str]:
    """The ``demand`` entries that do not count as written, one sentence each (no final stop): a pair with
    share 0 (left out: it carries no trips) and a pair listed again (its shares are summed, as
    :meth:`~robotraffic.scenario.Scenario.od_pairs` merges them)."""
    out, first = [], {}
    for k, d in enumerate(scenario.demand or []):
        pair = (d.from_, d.to)
        if pair in first:
            out.append(f"demand[{k}]: {d.from_} -> {d.to} is listed again (also demand[{first[pair]}]): the shares "
                       "of the pair are summed")
        else:
            first[pair] = k
        if d.share == 0:
            out.append(f"demand[{k}]: {d.from_} -> {d.to} has share 0: it carries no trips and is left out")
    return out


def simulation_notes(scenario) -> list[str]:
    """Valid but implausible simulation settings for the scenario's layout, one sentence each (no final
    stop): a fleet larger than :data:`PLACES_FACTOR` × :func:`network_places` (the rest only wait at their
    docks, and the run costs the time of every robot), fewer than :data:`FEW_TRIPS` trips expected after the
    warm-up, a speed above :data:`AGV_SPEED`."""
    cfg, out = scenario.simulation, []
    places, big = oversized_fleets(scenario.network, [cfg.fleet.robots])
    if cfg.mode == "fleet" and big:
        out.append(f"simulation.fleet.robots: {cfg.fleet.robots:,} robots for a network of {places} places "
                   "(section lanes and capacity-limited nodes): at most that many can drive at once, the others "
                   "only wait at their docks — `fleet-size` finds the fleet the tasks need")
    span = (cfg.effective_duration or 0.0) - cfg.warmup
    expected = cfg.arrival_rate * span
    if span > 0 and not (cfg.mode == "fleet" and cfg.fleet.backlog) and expected < FEW_TRIPS:
        what = "trips" if cfg.mode == "open" else "tasks"
        out.append(f"simulation.arrival_rate: {cfg.arrival_rate:g} /s over the {span:g} s after the warm-up offers about "
                   f"{expected:.2g} {what}: too few to measure loads, waits or a validation")
    if cfg.speed > AGV_SPEED:
        out.append(f"simulation.speed: {cfg.speed:g} m/s, faster than AGVs drive (about 0.5–2 m/s): travel times are "
                   "the section lengths over it")
    return out
