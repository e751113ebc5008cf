"""Issue 12, items 4, 6, 8, 9, 17, 18, 20, 25: numbers and figures a reader can trust."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from robotraffic.sweep import METRICS, summarise


# ----------------------------------------------------------------------------- 6: intervals respect the support


def _runs(values: dict[str, list[float]]) -> pd.DataFrame:
    n = len(next(iter(values.values())))
    d = {"point": [0] * n, "replication": list(range(n))}
    d.update({m: values.get(m, [1.0] * n) for m in METRICS})
    return pd.DataFrame(d)


def test_sweep_intervals_never_go_below_zero():
    # a skewed non-negative metric: one run with 5 deadlocks, three with none (t-interval: (-2.7, 5.2))
    runs = _runs({"deadlocks": [0.0, 0.0, 0.0, 5.0], "mean_wait": [0.1, 0.2, 0.1, 9.0],
                  "throughput_per_hour": [0.0, 0.0, 1.0, 30.0], "gridlocks": [0.0] * 4, "halted": [0.0] * 4})
    s = summarise(runs, []).iloc[0]
    for m in ("deadlocks", "mean_wait", "throughput_per_hour"):
        assert 0 < s[f"{m}_ci_low"] <= s[f"{m}_mean"] <= s[f"{m}_ci_high"], m
    assert s["gridlocks_ci_low"] == s["gridlocks_ci_high"] == 0.0  # every run 0: the interval is [0, 0]


def test_positive_interval_covers_an_exponential_mean():
    from robotraffic.sweep import positive_interval

    # M = 4000 intervals of n = 10 exponential observations (mean 1). Binomial standard error of the
    # coverage: sqrt(0.95 * 0.05 / M) = 0.0034. The log-scale t-interval is known to undercover a little
    # for data this skewed (about 0.932 at n = 10), so the tolerance is 0.03 below and 4 SE either side.
    rng = np.random.default_rng(12)
    m_int, n = 4000, 10
    se = math.sqrt(0.95 * 0.05 / m_int)
    hits = 0
    for _ in range(m_int):
        lo, hi = positive_interval(rng.exponential(1.0, n))
        assert lo > 0
        hits += lo <= 1.0 <= hi
    cov = hits / m_int
    assert 0.95 - 0.03 - 4 * se <= cov <= 0.95 + 4 * se, cov


# ----------------------------------------------------------------------------- 9: a tie for the middle crossing


def test_middle_crossing_tie_is_said_and_all_tied_named():
    from helpers import doc
    from robotraffic.network import RoadNetwork
    from robotraffic.report import rule_comparison
    from robotraffic.scenario import parse_scenario

    sc = parse_scenario(doc([("A", 0, 0, "dock"), ("B", 30, 0, "dock"), ("M1", 10, 0), ("M2", 20, 0)],
                            [{"from": "A", "to": "M1"}, {"from": "M1", "to": "M2"}, {"from": "M2", "to": "B"}]))
    text = rule_comparison(sc, RoadNetwork(sc))
    intro = text.split("\n")[2]
    assert "tie" in intro and "**M1**" in intro and "**M2**" in intro
    # both crossings carry every trip: the load columns name the tie as well
    row = next(line for line in text.split("\n") if line.startswith("| edge-simple"))
    assert "M1, M2 (1.000), a tie of 2" in row
