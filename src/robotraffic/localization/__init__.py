"""Position error (paper §3): dead reckoning, two-landmark range fixes, path studies.

Public API for scripting and notebooks::

    integrate_odometry(pose0, n_left, n_right, *, wheel_diameter, gear_ratio, encoder_pulses, wheel_base)
    propagate_covariance(cov0, poses, *, wheel_base, k_left, k_right)
    straight_covariance(cov0, heading, length, *, wheel_base, k_left, k_right)
    two_range_fix(landmark1, landmark2, r1, r2, sigma, near=None)    -> FixResult
    ekf_range_update(pose, cov, landmarks, ranges, sigma)             -> (pose, cov)
    PlannedPath(control_points), PathStudy(path, robot, landmarks, obstacles)
    speed_limit(study, tolerance), map_matrix(study, speed, period, cell=, samples=, rng=)
"""

from .fixes import FixResult, circle_intersections, ekf_range_update, reset_fix, two_range_fix
from .landmarks import Visibility, across_sigma, along_sigma, best_update
from .odometry import (
    conversion_factor,
    integrate_odometry,
    paper_growth,
    propagate_covariance,
    straight_covariance,
    turn_covariance,
    wheel_diameters,
)
from .paths import PathStudy, PlannedPath, StudyResult, map_matrix, speed_limit

__all__ = [
    "FixResult", "circle_intersections", "ekf_range_update", "reset_fix", "two_range_fix",
    "Visibility", "across_sigma", "along_sigma", "best_update",
    "conversion_factor", "integrate_odometry", "paper_growth", "propagate_covariance",
    "straight_covariance", "turn_covariance", "wheel_diameters",
    "PathStudy", "PlannedPath", "StudyResult", "map_matrix", "speed_limit",
]
