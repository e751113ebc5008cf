"""The path studies of a scenario (``localization:``): rows, speed limits, map matrices."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import BudgetExceeded
from ..network import RoadNetwork
from ..scenario import RobotConfig, Scenario
from .paths import PathStudy, PlannedPath, StudyResult, map_matrix, speed_limit

__all__ = ["run_studies", "Studies", "localization_seed", "section_start_covariance", "UNCERTAINTY_COLUMNS", "SPEED_LIMIT_COLUMNS"]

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


@dataclass
class Studies:
    robot: RobotConfig
    results: list[StudyResult] = field(default_factory=list)
    slow: dict[str, list[StudyResult]] = field(default_factory=dict)  # path -> runs at lower speeds
    maps: dict[str, tuple[np.ndarray, tuple]] = field(default_factory=dict)
    speed_limits: list[tuple] = field(default_factory=list)
    paths: dict[str, PlannedPath] = field(default_factory=dict)

    def uncertainty_rows(self):
        for res in self.results:
            for r in res.rows:
                yield (res.path, *r)


def run_studies(scenario: Scenario, net: RoadNetwork | None = None, *, sections: bool = True,
                maps: bool = True) -> Studies:
    """Every path study of the scenario, the map matrices and the speed limits.

    Speed limits: per path and (with ``sections``) per road section, the largest speed whose σ
    across stays below ``localization.tolerance.across`` with the sensor period.
    """
    loc = scenario.localization
    robot = scenario.robot or RobotConfig()
    out = Studies(robot=robot)
    if loc is None:
        return out
    lms = np.array([[m.x, m.y] for m in scenario.network.landmarks], dtype=float).reshape(-1, 2)
    obstacles = scenario.network.obstacles
    tol = loc.tolerance.across
    seeds = localization_seed(scenario.seed).spawn(max(len(loc.paths), 1))
    lim = scenario.limits
    for i, spec in enumerate(loc.paths):
        path = PlannedPath(spec.control_points)
        out.paths[spec.id] = path
        st = PathStudy(path, robot, lms, obstacles, name=spec.id)
        period = spec.period or robot.range_sensor.period
        # the slowest study (a quarter of the speed) samples every min(step, v T / 4) metres
        steps = path.length / min(st.step, spec.speed * 0.25 * period / 4)
        if steps > lim.max_study_steps:
            raise BudgetExceeded(
                f"localization.paths.{i}: the study of {spec.id!r} needs about {steps:.0f} covariance samples, "
                f"more than limits.max_study_steps={lim.max_study_steps}; shorten the path or raise the limit"
            )
        points = loc.map_matrix.samples * path.length / min(st.step, spec.speed * period / 4)
        if maps and points > lim.max_map_points:
            raise BudgetExceeded(
                f"localization.map_matrix.samples: the map matrix of {spec.id!r} needs about {points:.2g} "
                f"trajectory points, more than limits.max_map_points={lim.max_map_points}; lower "
                "localization.map_matrix.samples"
            )
        res = st.run(spec.speed, period, tolerance=tol, trigger=spec.trigger)
        out.results.append(res)
        out.slow[spec.id] = [st.run(spec.speed * f, period, record=True) for f in (0.5, 0.25)]
        if maps:
            out.maps[spec.id] = map_matrix(
                st, spec.speed, period, cell=loc.map_matrix.cell, samples=loc.map_matrix.samples,
                rng=np.random.default_rng(seeds[i]),
            )
        out.speed_limits.append(("path", spec.id, tol, period, speed_limit(st, tol, period)))
    if sections and net is not None and len(lms):
        period = robot.range_sensor.period
        for sec in net.sections:
            st = PathStudy(PlannedPath([net.xy[sec.u], net.xy[sec.v]]), robot, lms, obstacles, name=sec.id,
                           cov0=section_start_covariance(robot))
            out.speed_limits.append(("section", sec.id, tol, period, speed_limit(st, tol, period)))
    return out
