"""Planning (§2 end, §3.3): critical points, speed limits per section, landmark placement.

**Violation probability of an element.** A robot drives each road section straight at its
speed, min(simulation.speed, speed_limit), measuring every sensor period; its across-track
error is Gaussian with the σ across of the section study (:class:`PathStudy`, starting from a
fix-sized covariance). The section is violated where the error exceeds half its ``width``
(or ``localization.tolerance.across`` × 3 where no width is given — a 3σ corridor):

    p_violation = max over the section of 2 (1 − Φ(w/2 / σ_across(s))).

A crossing takes the largest p_violation at the ends of its sections.

**Critical points** rank nodes and sections by traffic load × violation probability,
score = ξ · p_violation, with ξ the demand-weighted analytic load (visit probability of a
node, passes per trip of a section), and say what to do: cap the speed (the largest speed
whose 3σ across stays within the half width, by bisection), or add a landmark where even
slowing down does not help (below ``MIN_USEFUL_SPEED``).

**Landmark placement** chooses up to K of the candidate sites greedily, each time the one that
lowers the load-weighted violation Σ ξ_e p_e the most, re-evaluating only the best
candidates first (lazy greedy). The objective is not submodular in general (a pair of
landmarks can do what neither does alone), so the greedy choice carries no approximation
guarantee; each step is an exact evaluation, so the objective never increases.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from .layout_checks import SITE_CLEARANCE  # metres a candidate site keeps from a section without a width
from .loads.result import LoadsResult, section_loads
from .localization.paths import PathStudy, PlannedPath, speed_limit
from .localization.landmarks import Visibility
from .localization.study import section_start_covariance
from .localization.violation import half_width, violation_probability
from .network import RoadNetwork
from .scenario import RobotConfig, Scenario

__all__ = ["ElementRisk", "section_risks", "critical_points", "speed_overlay", "speed_overlay_rules", "binding_speed_limits", "candidate_sites",
           "plan_landmarks",
           "CRITICAL_COLUMNS", "MIN_USEFUL_SPEED"]

CRITICAL_COLUMNS = ["element_type", "element", "xi", "p_violation", "score", "recommendation"]
MIN_USEFUL_SPEED = 0.2  # m/s: below this a speed cap is no remedy, a landmark is


@dataclass
class ElementRisk:
    sigma_max: float
    half_width: float
    p_violation: float
    speed: float


def _half_width(scenario: Scenario, width: float | None) -> float:
    return half_width(width, scenario.localization.tolerance.across if scenario.localization else None)


def _p_violation(sigma: np.ndarray, half_w: float) -> float:
    """The one definition (localization.violation): at the worst point of the section's pass."""
    return float(np.max(violation_probability(sigma, half_w)))


def _section_risk(scenario: Scenario, net: RoadNetwork, sec, robot: RobotConfig, lms: np.ndarray) -> ElementRisk:
    """One section driven straight at min(speed, speed_limit) with fixes from ``lms``."""
    v = min(scenario.simulation.speed, sec.speed_limit or math.inf)
    st = PathStudy(PlannedPath([net.xy[sec.u], net.xy[sec.v]]), robot, lms, scenario.network.obstacles,
                   step=0.25, name=sec.id, cov0=section_start_covariance(robot))
    sig = np.array([r[8] for r in st.run(v, robot.range_sensor.period, record=True).rows])
    hw = _half_width(scenario, sec.width)
    return ElementRisk(float(sig.max()), hw, _p_violation(sig, hw), v)


def section_risks(scenario: Scenario, net: RoadNetwork, landmarks: np.ndarray | None = None) -> list[ElementRisk]:
    """Per section: max σ across, half width, violation probability at the driving speed."""
    robot = scenario.robot or RobotConfig()
    lms = (np.array([[m.x, m.y] for m in scenario.network.landmarks], dtype=float).reshape(-1, 2)
           if landmarks is None else np.asarray(landmarks, dtype=float).reshape(-1, 2))
    return [_section_risk(scenario, net, sec, robot, lms) for sec in net.sections]


def _node_risks(net: RoadNetwork, risks: list[ElementRisk]) -> np.ndarray:
    p = np.zeros(net.n_nodes)
    for sec, r in zip(net.sections, risks):
        p[sec.u] = max(p[sec.u], r.p_violation)
        p[sec.v] = max(p[sec.v], r.p_violation)
    return p


CRITICAL_THRESHOLD = 1e-3
"""Violation probability per pass below which a critical point needs no action (:func:`critical_points`)."""


IN_VIEW_POINTS = 21
"""Points along a section at which the landmark advice tests each landmark's view (range and obstacles)."""


def _add_landmark(scenario: Scenario, net: RoadNetwork, sec, robot: RobotConfig) -> str:
    """The advice to add a landmark for section ``sec``, by the landmarks already in the range sensor's reach of it:
    none — near the section (around its middle); one — a second in view (a fix ranges two); two or more — one where
    the lines of sight cross better (those in reach give no good fix there)."""
    reach = robot.range_sensor.max_range
    a, b = net.xy[[sec.u]], net.xy[[sec.v]]
    mid = (a[0] + b[0]) / 2
    lms = scenario.network.landmarks
    # in view: within the sensor's range and not behind an obstacle from at least half of the section (a landmark
    # hidden by a wall, or in range of one end only, was counted "in reach" of the whole section)
    ts = np.linspace(0.0, 1.0, IN_VIEW_POINTS)
    pts = a[0][None, :] + ts[:, None] * (b[0] - a[0])[None, :]
    seen = Visibility(np.array([[m.x, m.y] for m in lms], dtype=float).reshape(-1, 2), scenario.network.obstacles,
                      reach).visible_matrix(pts) if lms else np.zeros((len(ts), 0), dtype=bool)
    share = seen.mean(axis=0) if len(lms) else np.zeros(0)
    near = [m.id for m, f in zip(lms, share) if f >= 0.5]
    hidden = [m.id for m, f in zip(lms, share) if f < 0.5
              and float(_segment_distance(np.array([m.x, m.y], dtype=float), a, b)[0]) <= reach]
    where = f"(around x={mid[0]:.1f} m, y={mid[1]:.1f} m)"
    also = (f" ({', '.join(hidden[:3])}{', ...' if len(hidden) > 3 else ''} within {reach:g} m of it but out of view "
            "on most of it: behind an obstacle, or in range of a part only)") if hidden else ""
    if not near:
        return f"add a landmark near section {sec.id} {where}{also}"
    if len(near) == 1:
        return (f"add a second landmark in view of section {sec.id} {where}: only {near[0]} is in view (within the "
                f"range sensor's {reach:g} m, unobstructed) on most of it, and a fix ranges two{also}")
    return (f"add a landmark near section {sec.id} {where} where its line of sight crosses those of "
            f"{', '.join(near[:3])}{', ...' if len(near) > 3 else ''} better: they are in view but give no good fix "
            f"there{also}")


def critical_points(scenario: Scenario, net: RoadNetwork, loads: LoadsResult, risks: list[ElementRisk] | None = None,
                    *, advise: int = 10, threshold: float = CRITICAL_THRESHOLD) -> list[tuple]:
    """Rows of ``critical_points.csv``, most critical first; recommendations for the top ``advise``."""
    risks = risks if risks is not None else section_risks(scenario, net)
    fwd, bwd = section_loads(net, loads.arc_traversals)
    sec_xi = fwd + bwd
    node_p = _node_risks(net, risks)
    rows = []
    for sec, r in zip(net.sections, risks):
        rows.append(["section", sec.id, float(sec_xi[sec.index]), r.p_violation, float(sec_xi[sec.index]) * r.p_violation])
    for i, nid in enumerate(net.node_ids):
        if net.kind[i] == "dock":
            continue
        rows.append(["node", nid, float(loads.node_xi[i]), float(node_p[i]), float(loads.node_xi[i] * node_p[i])])
    rows.sort(key=lambda r: (-r[4], r[0], r[1]))
    robot = scenario.robot or RobotConfig()
    lms = np.array([[m.x, m.y] for m in scenario.network.landmarks], dtype=float).reshape(-1, 2)
    out = []
    for k, row in enumerate(rows):
        etype, name, xi, p, score = row
        if p < threshold:
            text = f"no action: violation probability {p:.1e} at the current speed"
        elif k >= advise:
            text = "review: critical, but below the top ranks"
        elif etype == "section":
            sec = net.sections[net.section_index[name]]
            r = risks[sec.index]
            st = PathStudy(PlannedPath([net.xy[sec.u], net.xy[sec.v]]), robot, lms, scenario.network.obstacles,
                           step=0.25, name=name, cov0=section_start_covariance(robot))
            vmax = speed_limit(st, r.half_width / 3, robot.range_sensor.period, v_high=max(r.speed, 0.05))
            cap = math.floor(vmax * 100) / 100
            if vmax >= MIN_USEFUL_SPEED and cap >= r.speed - 1e-9:  # already driven at that cap (an overlay set it)
                text = (f"{_add_landmark(scenario, net, sec, robot)}: it is "
                        f"already driven at {r.speed:g} m/s, the cap the corridor rule gives")
            elif vmax >= MIN_USEFUL_SPEED:
                text = f"cap speed on {name} at {cap:.2f} m/s (3σ across within {r.half_width:g} m)"
            else:
                why = ("slowing down does not help" if vmax <= 0 else
                       f"it would take slowing to {vmax:.2f} m/s, below the useful {MIN_USEFUL_SPEED:g} m/s")
                text = f"{_add_landmark(scenario, net, sec, robot)}: {why}"
        else:
            i = net.index[name]
            # a node's p_violation is the largest of its sections' (`_node_risks`): name the one it comes from,
            # whose σ may peak anywhere along it — a landmark at the crossing helps where the peak is near it
            worst = max((sec for sec in net.sections if i in (sec.u, sec.v)),
                        key=lambda sec: (risks[sec.index].p_violation, sec.id), default=None)
            src = f" — its risk is that of section {worst.id}, see that row" if worst is not None else ""
            text = f"add a landmark near {net.kind[i]} {name} (x={net.xy[i, 0]:.1f} m, y={net.xy[i, 1]:.1f} m){src}"
        out.append((etype, name, xi, p, score, text))
    return out


FLEET_REVIEW = 10.0
"""A section the section study calls "no action" is flagged for review when the fleet measured a ``p_violation``
at least this many times the critical points' threshold there (:func:`with_fleet`)."""


def with_fleet(rows: list[tuple], position: list[tuple] | None, threshold: float = CRITICAL_THRESHOLD) -> list[tuple]:
    """Critical-point rows (:func:`critical_points`) with the fleet's measure beside the section study's: a section
    the study finds safe ("no action") where the fleet measured ``p_violation`` ≥ :data:`FLEET_REVIEW` × threshold
    (``position``: the rows of position_error.csv) gets "review" advice naming both — the study starts every
    section from a fix-sized covariance, the fleet's robots enter with the error they accrued before it."""
    if not position:
        return rows
    fleet = {r[1]: float(r[5]) for r in position if r[0] == "section" and r[2] and not math.isnan(float(r[5]))}
    out = []
    for row in rows:
        etype, name, xi, p, score, text = row
        measured = fleet.get(name) if etype == "section" else None
        if measured is not None and p < threshold and measured >= FLEET_REVIEW * threshold:  # "no action" rows
            text = (f"review: the section study finds {p:.1e} at the current speed, but the fleet measured "
                    f"p_violation {measured:.2g} (position_error.csv): its robots enter with the error accrued on the "
                    "sections before it — a landmark in view before its entry helps")
        out.append((etype, name, xi, p, score, text))
    return out


def binding_speed_limits(scenario: Scenario, net: RoadNetwork, speed_limits: list[tuple]) -> tuple[dict, list[str]]:
    """Split the section rows of ``speed_limits.csv`` into binding caps and hopeless sections.

    A section's v_max is *binding* when it is positive and below the speed driven there,
    min(simulation.speed, speed_limit): the cap (rounded down to 0.01 m/s, never below the bisection's
    lowest speed) keeps σ across within the tolerance. v_max = 0 means no speed meets the tolerance:
    a landmark is needed, a cap cannot help. Returns ({section: cap}, [sections with no speed]).
    """
    caps: dict[str, float] = {}
    hopeless: list[str] = []
    for row in speed_limits:
        if row[0] != "section" or row[1] not in net.section_index:
            continue
        v = float(row[4])
        if not v > 0:
            hopeless.append(row[1])
            continue
        sec = net.sections[net.section_index[row[1]]]
        driven = min(scenario.simulation.speed, sec.speed_limit or math.inf)
        if v < driven:
            caps[row[1]] = max(math.floor(v * 100) / 100, 0.05)
    return caps, sorted(hopeless)


RULE_TOLERANCE = "tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)"
RULE_CORRIDOR = "corridor: 3 sigma across within half the width (critical_points.csv)"
RULE_APPLIED = "applied: kept from the overlay this run applied (applied_overlay.yaml)"


def speed_overlay_rules(rows: list[tuple], limits: dict[str, float] | None = None,
                        applied: dict[str, float] | None = None) -> dict[str, tuple[float, str]]:
    """Per section the speed cap of the overlay and the rule that set it: the binding ``limits`` of the
    speed-limit study (:func:`binding_speed_limits`, :data:`RULE_TOLERANCE`), the caps of critical-point
    rows (:data:`RULE_CORRIDOR`) and the caps of an overlay already ``applied`` (:data:`RULE_APPLIED`);
    where several cap a section, the lowest (the first rule on a tie)."""
    out: dict[str, tuple[float, str]] = {}

    def add(name: str, v: float, rule: str) -> None:
        if name not in out or v < out[name][0]:
            out[name] = (v, rule)

    for name, v in (limits or {}).items():
        add(name, v, RULE_TOLERANCE)
    for etype, name, _xi, _p, _s, text in rows:
        if etype == "section" and text.startswith("cap speed"):
            add(name, float(text.split(" at ")[1].split(" m/s")[0]), RULE_CORRIDOR)
    for name, v in (applied or {}).items():
        add(name, v, RULE_APPLIED)
    return out


def speed_overlay(rows: list[tuple], limits: dict[str, float] | None = None,
                  applied: dict[str, float] | None = None) -> dict:
    """The caps of :func:`speed_overlay_rules` as a scenario overlay: {"speed_limits": {section: v}}."""
    return {"speed_limits": {k: v for k, (v, _r) in speed_overlay_rules(rows, limits, applied).items()}}


def new_landmark_ids(scenario: Scenario, n: int, prefix: str = "P") -> list[str]:
    """``n`` fresh landmark ids P1, P2, ... that collide with no node, section, landmark or path id.

    >>> from robotraffic.scenario import parse_scenario
    >>> sc = parse_scenario({"network": {"nodes": [{"id": "P1", "x": 0, "y": 0, "kind": "dock"},
    ...     {"id": "P2", "x": 1, "y": 0, "kind": "dock"}], "edges": [{"from": "P1", "to": "P2"}]}})
    >>> new_landmark_ids(sc, 2)
    ['P3', 'P4']
    """
    net = scenario.network
    taken = {x.id for x in net.nodes} | {e.section_id for e in net.edges} | {m.id for m in net.landmarks}
    if scenario.localization is not None:
        taken |= {p.id for p in scenario.localization.paths}
    out: list[str] = []
    k = 1
    while len(out) < n:
        if f"{prefix}{k}" not in taken:
            out.append(f"{prefix}{k}")
        k += 1
    return out




def candidate_sites(scenario: Scenario, net: RoadNetwork, kinds: list[str], spacing: float = 5.0,
                    counts: dict | None = None) -> np.ndarray:
    """Candidate landmark positions: obstacle corners, crossings (offset 1 m off the aisle), a grid of
    ``spacing`` metres over the box of the nodes, obstacles and landmarks, half a spacing beyond —
    leaving out every site inside a driving corridor (closer to a section than half its ``width``, or
    than :data:`SITE_CLEARANCE` where it has none): a landmark there would stand in the robots' way.
    ``counts``, when given, receives ``{"sites": found, "in_corridors": left out}``."""
    pts = []
    if "corners" in kinds:
        for poly in scenario.network.obstacles:
            pts.extend(poly)
    if "crossings" in kinds:
        for i, k in enumerate(net.kind):
            if k == "crossing":
                pts.append((net.xy[i, 0] + 1.0, net.xy[i, 1] + 1.0))
    if "grid" in kinds:
        # over the hall as the scenario knows it — its nodes, racks and landmarks — and half a spacing beyond, where
        # a wall may stand (a whole spacing beyond the outermost node put sites outside the building)
        known = [net.xy, *(np.asarray(poly, dtype=float).reshape(-1, 2) for poly in scenario.network.obstacles),
                 np.array([[m.x, m.y] for m in scenario.network.landmarks], dtype=float).reshape(-1, 2)]
        every = np.vstack(known)
        # half a spacing beyond the known hall; a whole one across a hall narrower than a spacing (a corridor
        # of nodes on one line), where half a spacing would leave only the row on its centre line
        margin = np.where(np.ptp(every, axis=0) < spacing, spacing, spacing / 2)
        lo, hi = every.min(axis=0) - margin, every.max(axis=0) + margin
        anchor = net.xy.min(axis=0)  # the lattice is the nodes' (rows through them), clipped to that box
        first = anchor + np.ceil((lo - anchor) / spacing - 1e-9) * spacing
        for x in np.arange(first[0], hi[0] + 1e-9, spacing):
            for y in np.arange(first[1], hi[1] + 1e-9, spacing):
                pts.append((float(x), float(y)))
    arr = np.unique(np.round(np.array(pts, dtype=float).reshape(-1, 2), 6), axis=0)
    if len(arr) and net.sections:
        a = np.array([net.xy[sec.u] for sec in net.sections])
        b = np.array([net.xy[sec.v] for sec in net.sections])
        clear = np.array([sec.width / 2 if sec.width else SITE_CLEARANCE for sec in net.sections])
        keep = np.array([bool(np.all(_segment_distance(p, a, b) >= clear - 1e-9)) for p in arr])
        if counts is not None:
            counts.update(sites=len(arr), in_corridors=int((~keep).sum()))
        arr = arr[keep]
    return arr


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from point p to each segment a_i b_i."""
    ab = b - a
    t = np.clip(((p - a) * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-12), 0.0, 1.0)
    return np.linalg.norm(a + t[:, None] * ab - p, axis=1)


def out_of_reach(scenario: Scenario, net: RoadNetwork, rows: list[tuple], objective: float, sites: np.ndarray,
                 share: float = 0.5) -> list[tuple[str, float]]:
    """The road sections that carry at least ``share`` of ``objective`` (rows of :func:`critical_points`,
    Σ ξ_e p_e over sections) with no candidate site within the range sensor's ``max_range`` (metres) of any point
    of them: no site of the candidate set can lower them, however large the budget. Returns (section id, its
    share of the objective), the largest first; [] when the objective is 0."""
    if not objective > 0:
        return []
    reach = (scenario.robot or RobotConfig()).range_sensor.max_range
    pts = np.asarray(sites, dtype=float).reshape(-1, 2)
    out = []
    for etype, name, _xi, _p, score, *_ in rows:
        if etype != "section" or score < share * objective:
            continue
        sec = net.sections[net.section_index[name]]
        a, b = net.xy[[sec.u]], net.xy[[sec.v]]
        near = min((float(_segment_distance(q, a, b)[0]) for q in pts), default=math.inf)
        if near > reach:
            out.append((name, score / objective))
    return out


def plan_landmarks(scenario: Scenario, net: RoadNetwork, loads: LoadsResult, candidates: np.ndarray, budget: int,
                   *, risks: list[ElementRisk] | None = None, progress=None):
    """Greedy (lazy) choice of up to ``budget`` sites; returns (chosen sites, objective before, after, trace).

    Objective: Σ_e ξ_e · p_violation,e over the loaded road sections. A candidate only changes
    the sections within the sensor's ``max_range`` of it, so only those are re-studied.
    ``risks``: :func:`section_risks` with the scenario's landmarks, when already computed.
    ``progress(done, total)``: called after each candidate studied, ``total`` the section studies of
    the first step (which studies every candidate) plus those of the later steps so far.
    """
    robot = scenario.robot or RobotConfig()
    fwd, bwd = section_loads(net, loads.arc_traversals)
    sec_xi = fwd + bwd
    loaded = [s for s in net.sections if sec_xi[s.index] > 0]
    a = np.array([net.xy[s.u] for s in loaded]).reshape(-1, 2)
    b = np.array([net.xy[s.v] for s in loaded]).reshape(-1, 2)
    current = np.array([[m.x, m.y] for m in scenario.network.landmarks], dtype=float).reshape(-1, 2)

    def risk(sec, lms) -> float:
        return _section_risk(scenario, net, sec, robot, lms).p_violation

    p_now = np.array([risks[sec.index].p_violation if risks is not None else risk(sec, current) for sec in loaded])
    xi = np.array([sec_xi[sec.index] for sec in loaded])
    base = float((xi * p_now).sum())
    value = base
    chosen: list[np.ndarray] = []
    near = [np.flatnonzero(_segment_distance(c, a, b) <= robot.range_sensor.max_range) for c in candidates]

    studies = [0, sum(len(n) for n in near)]  # section studies done, and the first step's

    def gain_of(i: int, lms: np.ndarray) -> tuple[float, np.ndarray]:
        idx = near[i]
        new = np.array([risk(loaded[j], lms) for j in idx])
        studies[0] += len(idx)
        studies[1] = max(studies[1], studies[0])
        if progress is not None:
            progress(studies[0], studies[1])
        return float((xi[idx] * (p_now[idx] - new)).sum()), new

    heap = [(-math.inf, i) for i in range(len(candidates)) if len(near[i])]
    heapq.heapify(heap)
    trace = []
    while len(chosen) < budget and heap:
        best = None
        while heap:
            _, i = heapq.heappop(heap)
            lms = np.vstack([current, *chosen, candidates[i][None]])
            gain, new = gain_of(i, lms)
            if not heap or gain >= -heap[0][0] - 1e-15:
                best = (gain, i, new)
                break
            heapq.heappush(heap, (-gain, i))
        if best is None or best[0] <= 0:
            break
        gain, i, new = best
        chosen.append(candidates[i])
        p_now[near[i]] = new
        value = float((xi * p_now).sum())
        trace.append((len(chosen), float(candidates[i][0]), float(candidates[i][1]), value))
    return np.array(chosen).reshape(-1, 2), base, value, trace


def fleet_objective(scenario: Scenario, loads: LoadsResult) -> tuple[float, dict[str, float]]:
    """The planner's objective Σ ξ_e · p_violation,e measured by the fleet simulation of ``scenario``.

    p_violation,e is the fleet's (``position_error.csv``, the same definition as the planner's), pooled
    over the replications by passes; a section no robot drove in the simulation contributes 0 (say so when
    reading the number). Returns (objective, per-section p_violation).
    The robot defaults apply when the scenario has no ``robot:`` section (as in the planner).
    """
    from .sim import simulate

    sc = scenario if scenario.robot is not None else scenario.model_copy(update={"robot": RobotConfig()})
    net = RoadNetwork(sc)
    results = simulate(sc, net)
    fwd, bwd = section_loads(net, loads.arc_traversals)
    sec_xi = fwd + bwd
    num = {s.id: 0.0 for s in net.sections}
    den = {s.id: 0 for s in net.sections}
    for res in results:
        for row in res.position_errors.rows:
            if row[0] == "section" and row[2]:
                num[row[1]] += row[5] * row[2]
                den[row[1]] += row[2]
    p = {k: num[k] / den[k] for k in num if den[k]}
    return float(sum(sec_xi[s.index] * p.get(s.id, 0.0) for s in net.sections)), p
