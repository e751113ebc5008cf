"""The path studies of a scenario (``localization:``): rows, speed limits, map matrices."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..scenario import RobotConfig, Scenario
from .paths import PathStudy, PlannedPath, RoadPath, StudyResult, map_matrix, road_departure, speed_limit

__all__ = ["run_studies", "Studies", "localization_seed", "section_start_covariance", "UNCERTAINTY_COLUMNS",
           "SPEED_LIMIT_COLUMNS", "build_path", "path_departure", "section_half_width"]

UNCERTAINTY_COLUMNS = ["path", "t", "s", "x", "y", "sigma_x", "sigma_y", "cov_xy", "sigma_along", "sigma_across", "event"]
SPEED_LIMIT_COLUMNS = ["element_type", "element", "tolerance", "period", "v_max"]
STREAM_LOCALIZATION = 2


def section_start_covariance(robot: RobotConfig) -> np.ndarray:
    """Covariance a robot brings onto a road section: about one range fix, diag(σ², σ², (0.5°)²)."""
    sig = robot.range_sensor.sigma
    return np.diag([sig**2, sig**2, np.radians(0.5) ** 2])


def localization_seed(seed: int) -> np.random.SeedSequence:
    """The path studies' Monte Carlo stream (child 2 of the scenario seed)."""
    return np.random.SeedSequence(seed).spawn(STREAM_LOCALIZATION + 1)[STREAM_LOCALIZATION]


def build_path(scenario: Scenario, spec) -> PlannedPath | RoadPath:
    """The geometry of a path study: a spline through ``control_points``, or the road through
    ``nodes`` (straight on the section centre lines, arcs of ``corner_radius`` at the corners)."""
    if spec.nodes is not None:
        pos = {n.id: (n.x, n.y) for n in scenario.network.nodes}
        return RoadPath([pos[n] for n in spec.nodes], spec.corner_radius)
    return PlannedPath(spec.control_points)


def section_half_width(scenario: Scenario, width: float | None) -> float:
    """Half a section's ``width``; without one, 3 × ``localization.tolerance.across`` (the
    3σ corridor the planner uses too)."""
    if width is not None:
        return width / 2
    tol = scenario.localization.tolerance.across if scenario.localization else 0.10
    return 3 * tol


def path_departure(scenario: Scenario, spec, path, step: float = 0.05) -> str | None:
    """A warning line when the path leaves its road sections by more than their half width.

    The road sections of a ``nodes`` path are the sections it drives; a spline's are all the
    sections of the network (it may use any). The path is sampled every ``step`` metres; the
    worst point is named with its distance from the nearest section centre line.
    """
    nodes = {n.id: n for n in scenario.network.nodes}
    edges = list(scenario.network.edges)
    if spec.nodes is not None:
        driven = set(zip(spec.nodes, spec.nodes[1:]))
        edges = [e for e in edges if (e.from_, e.to) in driven or (not e.oneway and (e.to, e.from_) in driven)]
    if not edges:
        return None
    segs = np.array([[[nodes[e.from_].x, nodes[e.from_].y], [nodes[e.to].x, nodes[e.to].y]] for e in edges])
    hw = np.array([section_half_width(scenario, e.width) for e in edges])
    n = int(min(200_000, max(200, np.ceil(path.length / step)))) + 1
    s = np.linspace(0.0, path.length, n)
    xy, _ = path.at(s)
    excess, i, k, dist = road_departure(xy, segs, hw)
    if excess <= 1e-9:
        return None
    return (f"path {spec.id!r} leaves its road sections: at s = {s[i]:.1f} m, ({xy[i, 0]:.2f}, {xy[i, 1]:.2f}), it is "
            f"{dist:.2f} m from the centre line of the nearest section {edges[k].section_id} (half width "
            f"{hw[k]:.2f} m, so {excess:.2f} m outside)"
            + ("; give the path as nodes: [...] to follow the road" if spec.nodes is None else
               "; lower corner_radius"))


@dataclass
class Studies:
    robot: RobotConfig
    results: list[StudyResult] = field(default_factory=list)
    slow: dict[str, list[StudyResult]] = field(default_factory=dict)  # path -> runs at lower speeds
    maps: dict[str, tuple[np.ndarray, tuple]] = field(default_factory=dict)
    speed_limits: list[tuple] = field(default_factory=list)
    paths: dict[str, PlannedPath | RoadPath] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)  # paths that leave their road sections
    landmark_ids: list[str] = field(default_factory=list)  # the scenario's, in order (fixes name them by index)
    landmark_xy: list[tuple[float, float]] = field(default_factory=list)  # their positions, metres

    def uncertainty_rows(self):
        for res in self.results:
            for r in res.rows:
                yield (res.path, *r)


def _check_budget(scenario: Scenario, i: int, spec, path, st, period: float, maps: bool) -> None:
    """Raise :class:`BudgetExceeded` when path study ``i`` (its covariance samples) or its map matrix
    (trajectory points, densified to half a cell, and cells) would pass ``limits``."""
    loc, lim = scenario.localization, scenario.limits
    # the slowest study (a quarter of the speed) samples every min(step, v T / 4) metres
    steps = path.length / min(st.step, spec.speed * 0.25 * period / 4)
    if steps > lim.max_study_steps:
        raise BudgetExceeded(
            f"localization.paths.{i}: the study of {spec.id!r} needs about {steps:.0f} covariance samples, "
            f"more than limits.max_study_steps={lim.max_study_steps}; shorten the path or raise the limit"
        )
    cell = loc.map_matrix.cell
    points = loc.map_matrix.samples * path.length / min(st.step, spec.speed * period / 4)
    # the trajectories are densified to half a cell, and the hall is gridded at the cell size
    dense = loc.map_matrix.samples * path.length / min(st.step, spec.speed * period / 4, cell / 2)
    xy = path.at(np.linspace(0.0, path.length, 201))[0]
    cells = ((np.ptp(xy[:, 0]) / cell + 8) * (np.ptp(xy[:, 1]) / cell + 8)
             + (path.length / cell + 1) * 16)  # hall cells, and path-coordinate cells at least
    if maps and points <= lim.max_map_points and max(dense, cells) > lim.max_map_points:
        raise BudgetExceeded(
            f"localization.map_matrix.cell: the map matrix of {spec.id!r} at cells of {cell:g} m needs about "
            f"{max(dense, cells):.2g} trajectory points or cells, more than limits.max_map_points="
            f"{lim.max_map_points}; use a larger cell"
        )
    if maps and points > lim.max_map_points:
        raise BudgetExceeded(
            f"localization.map_matrix.samples: the map matrix of {spec.id!r} needs about {points:.2g} "
            f"trajectory points, more than limits.max_map_points={lim.max_map_points}; lower "
            "localization.map_matrix.samples"
        )


def check_study_budgets(scenario: Scenario, maps: bool = True) -> None:
    """The budgets of every path study of ``scenario`` (:func:`_check_budget`), checked before any work:
    what ``check`` reports and ``run`` / ``uncertainty`` refuse up front."""
    loc = scenario.localization
    if loc is None:
        return
    robot = scenario.robot or RobotConfig()
    for i, spec in enumerate(loc.paths):
        path = build_path(scenario, spec)
        st = PathStudy(path, robot, np.zeros((0, 2)), [], name=spec.id)
        _check_budget(scenario, i, spec, path, st, spec.period or robot.range_sensor.period, maps)


def run_studies(scenario: Scenario, net: RoadNetwork | None = None, *, sections: bool = True,
                maps: bool = True) -> Studies:
    """Every path study of the scenario, the map matrices and the speed limits (``robotraffic uncertainty``).

    Speed limits: per path and (with ``sections``) per road section, the largest speed whose σ
    across stays below ``localization.tolerance.across`` with the sensor period.

    Parameters
    ----------
    scenario : Scenario
        Its ``localization.paths`` (a spline through ``control_points`` or the road through
        ``nodes``), ``robot`` (default robot when absent) and landmarks.
    net : RoadNetwork, optional
        Needed for the per-section speed limits.
    sections : bool
        Also the speed limit of every road section (when there are landmarks).
    maps : bool
        Also the Monte Carlo map matrices (the slow part).

    Returns
    -------
    Studies
        ``results`` (one :class:`StudyResult` per path: dense rows as ``uncertainty.csv``),
        ``speed_limits`` (rows of ``speed_limits.csv``), ``maps``, ``paths`` (geometry) and
        ``warnings`` (paths that leave their road sections by more than their half width).

    Examples
    --------
    >>> import yaml
    >>> from robotraffic import parse_scenario, run_studies
    >>> doc = yaml.safe_load(open("scenarios/paper-two-docks.yaml"))
    >>> doc["robot"] = {}
    >>> doc["localization"] = {"paths": [{"id": "road", "nodes": ["A", "l", "f"]},
    ...                                  {"id": "cut", "control_points": [[0, 20], [20, 20], [20, 30]]}]}
    >>> st = run_studies(parse_scenario(doc), maps=False)
    >>> [(r.path, round(st.paths[r.path].length, 2)) for r in st.results]
    [('road', 29.57), ('cut', 31.9)]
    >>> st.warnings[0][:41]
    "path 'cut' leaves its road sections: at s"
    """
    from ..scenario import as_scenario

    scenario = as_scenario(scenario, "run_studies")
    loc = scenario.localization
    robot = scenario.robot or RobotConfig()
    out = Studies(robot=robot, landmark_ids=[m.id for m in scenario.network.landmarks],
                  landmark_xy=[(float(m.x), float(m.y)) for m in scenario.network.landmarks])
    if loc is None:
        return out
    lms = np.array([[m.x, m.y] for m in scenario.network.landmarks], dtype=float).reshape(-1, 2)
    obstacles = scenario.network.obstacles
    tol = loc.tolerance.across
    seeds = localization_seed(scenario.seed).spawn(max(len(loc.paths), 1))
    for i, spec in enumerate(loc.paths):
        path = build_path(scenario, spec)
        out.paths[spec.id] = path
        warning = path_departure(scenario, spec, path)
        if warning:
            out.warnings.append(warning)
        st = PathStudy(path, robot, lms, obstacles, name=spec.id)
        period = spec.period or robot.range_sensor.period
        _check_budget(scenario, i, spec, path, st, period, maps)
        res = st.run(spec.speed, period, tolerance=tol, trigger=spec.trigger)
        out.results.append(res)
        # slower runs fix every period; a triggered path gets its full-speed run by that rule too, so that the
        # comparison of speeds (the slowing-down figure) is of one rule, the one the speed limits use
        out.slow[spec.id] = [st.run(spec.speed * f, period, record=True)
                             for f in ((1.0, 0.5, 0.25) if spec.trigger else (0.5, 0.25))]
        if maps:
            out.maps[spec.id] = map_matrix(
                st, spec.speed, period, cell=loc.map_matrix.cell, samples=loc.map_matrix.samples,
                rng=np.random.default_rng(seeds[i]), along=True,
            )
        out.speed_limits.append(("path", spec.id, tol, period, speed_limit(st, tol, period)))
    if sections and net is not None and len(lms):
        period = robot.range_sensor.period
        for sec in net.sections:
            st = PathStudy(PlannedPath([net.xy[sec.u], net.xy[sec.v]]), robot, lms, obstacles, name=sec.id,
                           cov0=section_start_covariance(robot))
            out.speed_limits.append(("section", sec.id, tol, period, speed_limit(st, tol, period)))
    return out
