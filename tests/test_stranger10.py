"""Defects found by this session's strangers (and leftovers of earlier ones), one test each."""

from __future__ import annotations

from robotraffic.report.sweep_report import over_100


def test_a_delivered_share_above_100_percent_is_explained():
    """A point whose delivered / offered share reads 101 % or more gets the sentence saying why (the warm-up's
    backlog delivered in the measured span); 100 % (rounded) and NaN (a backlog) get none."""
    assert over_100({0: (1.0, ""), 1: (0.999, ""), 2: (float("nan"), "")}) == ""
    text = over_100({0: (1.0, ""), 3: (1.04, ""), 5: (1.2, "")})
    assert "points 3, 5" in text and "backlog" in text
    assert "point 4:" not in text and over_100({4: (1.004, "")}) == ""  # shown as 100 %
