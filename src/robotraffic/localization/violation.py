"""The one definition of a section's violation probability (used by every table and the planner).

A robot's across-track position error on a road section is Gaussian, N(μ, σ²), with σ the σ
across of its filter and μ the deterministic bias of its estimate (Borenstein's systematic
errors E_d, E_b; μ = 0 without them). The section is violated where the error leaves the
corridor, |error| > w/2 with w/2 = half the section ``width`` (or 3 × ``localization.tolerance
.across`` where no width is given). For one pass of a robot over the section::

    p = max over the pass of P(|N(μ, σ²)| > w/2)       (= 2 (1 − Φ(w/2 / σ_max)) when μ = 0)

i.e. the probability taken at the worst point of the pass. A section's ``p_violation`` is the
mean of p over its passes: in the fleet simulation over every pass of every robot; in the
planner (critical points, landmark placement) over the one pass of the section study, a robot
entering the section with a fix-sized covariance at its driving speed.
"""

from __future__ import annotations

import numpy as np
from scipy.special import ndtr

__all__ = ["violation_probability", "half_width", "DEFINITION"]

DEFINITION = ("p_violation: probability that the across-track error, Gaussian N(μ, σ²) with μ the systematic "
              "bias, leaves the corridor (|error| > width/2, or 3 × tolerance where no width is given), taken "
              "at the worst point of a pass and averaged over the passes")


def half_width(width: float | None, tolerance_across: float | None) -> float:
    """w/2: half the section width, or 3 × the across tolerance (default 0.10 m) without a width."""
    if width is not None:
        return width / 2
    return 3 * (tolerance_across if tolerance_across is not None else 0.10)


def violation_probability(sigma, half_w, bias=0.0):
    """P(|N(bias, sigma²)| > half_w), elementwise (numpy arrays or floats).

    >>> round(float(violation_probability(0.1, 0.1)), 4)   # 1σ corridor: 2 (1 − Φ(1))
    0.3173
    """
    sigma = np.maximum(np.asarray(sigma, dtype=float), 1e-300)
    half_w = np.asarray(half_w, dtype=float)
    bias = np.asarray(bias, dtype=float)
    return ndtr((-half_w - bias) / sigma) + ndtr((bias - half_w) / sigma)
