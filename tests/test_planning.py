"""Planning: violation probabilities, critical points, speed overlay, landmark placement."""

import math

import numpy as np
import pytest
import yaml
from scipy.stats import norm

from conftest import SCENARIOS
from helpers import doc
from robotraffic.cli import main
from robotraffic.loads import analytic_loads
from robotraffic.localization import straight_covariance
from robotraffic.network import RoadNetwork
from robotraffic.planning import candidate_sites, critical_points, plan_landmarks, section_risks, speed_overlay
from robotraffic.scenario import apply_overlay, parse_scenario


def corridor(landmarks=(), width=0.5, length=20.0):
    """Two sections A-x-B along the x axis, with the given landmarks and default robot."""
    d = doc(
        [("A", 0, 0, "dock"), ("x", length / 2, 0), ("B", length, 0, "dock")],
        [{"from": "A", "to": "x", "width": width}, {"from": "x", "to": "B", "width": width}],
        demand=[{"from": "A", "to": "B"}],
        robot={},
    )
    d["network"]["landmarks"] = [{"id": f"L{i}", "x": p[0], "y": p[1]} for i, p in enumerate(landmarks)]
    return parse_scenario(d)


def test_violation_probability_without_landmarks_is_the_gaussian_tail():
    sc = corridor()
    net = RoadNetwork(sc)
    risks = section_risks(sc, net)
    p0 = np.diag([0.02**2, 0.02**2, math.radians(0.5) ** 2])
    end = straight_covariance(p0, 0.0, 10.0, wheel_base=0.5, k_left=1e-4, k_right=1e-4)
    sigma = math.sqrt(end[1, 1])
    assert risks[0].sigma_max == pytest.approx(sigma, rel=1e-6)
    assert risks[0].p_violation == pytest.approx(2 * norm.sf(0.25 / sigma), rel=1e-6)


def test_critical_points_rank_by_load_times_risk_and_landmarks_help():
    sc = corridor()
    net = RoadNetwork(sc)
    loads = analytic_loads(sc, net)
    rows = critical_points(sc, net, loads)
    scores = [r[4] for r in rows]
    assert scores == sorted(scores, reverse=True)
    assert all(abs(r[4] - r[2] * r[3]) < 1e-15 for r in rows)
    assert rows[0][3] > 0.1 and "landmark" in rows[0][5]  # no landmark: slowing down cannot help
    lit = corridor(landmarks=[(5, 3), (5, -3), (15, 3), (15, -3)])
    rows_lit = critical_points(lit, RoadNetwork(lit), loads)
    assert max(r[3] for r in rows_lit) < 1e-3 * max(r[3] for r in rows)


def test_speed_cap_recommendation_and_overlay(tmp_path):
    # one landmark pair far apart along the aisle: slowing down keeps the error within the width
    sc = corridor(landmarks=[(10, 6), (10, -6)], width=0.12)
    net = RoadNetwork(sc)
    rows = critical_points(sc, net, analytic_loads(sc, net), threshold=1e-6)
    caps = speed_overlay(rows)["speed_limits"]
    assert caps and all(0 < v < 1.0 for v in caps.values()), rows
    f = tmp_path / "overlay.yaml"
    f.write_text(yaml.safe_dump({"speed_limits": caps}))
    capped = apply_overlay(sc, f)
    risks_before = section_risks(sc, net)
    risks_after = section_risks(capped, RoadNetwork(capped))
    for sec in net.sections:
        if sec.id in caps:
            assert risks_after[sec.index].p_violation < risks_before[sec.index].p_violation


def test_overlay_errors_are_bad_input(tmp_path, capsys):
    f = tmp_path / "o.yaml"
    f.write_text("speed_limits: {nope: 0.5}\n")
    code = main(["run", str(SCENARIOS / "paper-two-docks.yaml"), "--overlay", str(f), "--out", str(tmp_path / "r")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "speed_limits.nope" in err[0] and str(f) in err[0]


def test_landmark_plan_never_increases_the_objective_and_helps():
    sc = corridor(width=0.4)
    net = RoadNetwork(sc)
    loads = analytic_loads(sc, net)
    sites = candidate_sites(sc, net, ["grid"], spacing=5.0)
    chosen, before, after, trace = plan_landmarks(sc, net, loads, sites, 2)
    assert 1 <= len(chosen) <= 2 and after < before
    values = [before] + [t[3] for t in trace]
    assert all(b <= a + 1e-15 for a, b in zip(values, values[1:]))


def test_plan_landmarks_command(tmp_path, capsys):
    d = yaml.safe_load((SCENARIOS / "paper-constriction.yaml").read_text())
    d["network"]["landmarks"] = []
    f = tmp_path / "c.yaml"
    f.write_text(yaml.safe_dump(d))
    assert main(["plan-landmarks", str(f), "--budget", "2", "--out", str(tmp_path / "p")]) == 0
    out = tmp_path / "p"
    planned = yaml.safe_load((out / "paper-constriction-planned.yaml").read_text())
    assert [lm["id"] for lm in planned["network"]["landmarks"]] == ["P1", "P2"]
    parse_scenario(planned)  # the improved scenario is valid
    assert (out / "figures" / "landmarks_before_after.png").exists()
    assert "→" in (out / "summary.md").read_text()
    capsys.readouterr()
