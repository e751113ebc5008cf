"""Issue 12, items 2, 3 and 27: fleet error model and systematic errors, one p_violation, pinned claims."""

import math

import numpy as np
import pytest

from helpers import doc
from robotraffic.localization import PathStudy, PlannedPath, integrate_odometry, straight_covariance
from robotraffic.localization.study import section_start_covariance
from robotraffic.localization.violation import violation_probability
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario
from robotraffic.sim import simulate

LMS2 = [{"id": "L0", "x": 8, "y": 6}, {"id": "L1", "x": 21, "y": 5}]  # never in line with the robot


def _one_pass(robot, landmarks=(), width=1.0, duration=40.0):
    """One robot, one pass A -> B along 30 m of x axis (the pass back does not finish in time)."""
    d = doc(
        [("A", 0, 0, "dock"), ("B", 30, 0, "dock")],
        [{"from": "A", "to": "B", "width": width, "lanes": 5}],
        demand=[{"from": "A", "to": "B"}, {"from": "B", "to": "A"}],
        simulation={"mode": "fleet", "duration": duration, "fleet": {"robots": 1, "backlog": True}, "dwell": 0.0},
        robot={"range_sensor": {"sigma": 0.02, "max_range": 40, "period": 1.0}, **robot},
    )
    d["network"]["landmarks"] = list(landmarks)
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    res = simulate(sc, net)[0]
    return sc, net, {r[1]: r for r in res.position_errors.rows}


# ---- item 2: error_model and systematic errors in the fleet state ---------------------------------------------

def test_fleet_error_model_paper_differs_from_odometry():
    _, _, odo = _one_pass({"error_model": "odometry"}, LMS2)
    _, _, pap = _one_pass({"error_model": "paper"}, LMS2)
    assert odo["A-B"][2] == pap["A-B"][2] == 1
    assert pap["A-B"][4] != pytest.approx(odo["A-B"][4], rel=1e-3)


@pytest.mark.parametrize("model", ["paper", "odometry"])
def test_fleet_matches_the_path_study_on_a_straight_section(model):
    """Same robot, same landmarks, same start covariance: the fleet's σ across at the worst point of the
    pass equals the path study's (an independent implementation: PathStudy with paper_growth or the
    closed form, fixes chosen with the prior)."""
    sc, _, pe = _one_pass({"error_model": model}, LMS2)
    st = PathStudy(PlannedPath([[0, 0], [30, 0]]), sc.robot, [[8, 6], [21, 5]], [], step=0.25,
                   cov0=section_start_covariance(sc.robot))
    res = st.run(1.0, 1.0)
    assert pe["A-B"][4] == pytest.approx(res.max_across, rel=1e-6)


def test_fleet_systematic_diameter_ratio_biases_the_estimate():
    """No fixes, tiny wheel noise: the across bias of the estimate is the true robot's drift, taken from
    integrate_odometry with E_d (independent code path); p_violation = P(|N(μ, σ²)| > w/2) at the end."""
    ratio, k, width = 1.001, 1e-6, 2.0
    noise = {"odometry_noise": {"k_left": k, "k_right": k}}
    _, _, nominal = _one_pass(noise, width=width)
    _, _, biased = _one_pass({**noise, "systematic": {"diameter_ratio": ratio}}, width=width)
    c = math.pi * 0.15 / 2048
    steps = 3000
    pulses = np.full(steps, 30.0 / c / steps)
    true = integrate_odometry([0, 0, 0], pulses, pulses, wheel_diameter=0.15, gear_ratio=1.0, encoder_pulses=2048,
                              wheel_base=0.5, diameter_ratio=ratio)
    mu = -true[-1, 1]  # estimate (on the x axis) minus truth, across
    assert abs(mu) > 0.5
    p0 = section_start_covariance(_default_robot())
    sig = math.sqrt(straight_covariance(p0, 0.0, 30.0, wheel_base=0.5, k_left=k, k_right=k)[1, 1])
    expected = float(violation_probability(sig, width / 2, mu))
    assert biased["A-B"][5] == pytest.approx(expected, rel=2e-3)
    assert nominal["A-B"][5] == pytest.approx(float(violation_probability(sig, width / 2)), rel=1e-6)
    assert biased["A-B"][5] > 2 * nominal["A-B"][5]
    assert biased["A-B"][4] == pytest.approx(nominal["A-B"][4], rel=1e-12)  # σ is not changed by a bias


def _default_robot():
    from robotraffic.scenario import RobotConfig

    return RobotConfig()


# ---- item 3: one p_violation -----------------------------------------------------------------------------------

def test_fleet_and_critical_points_give_one_p_violation():
    """A single pass from a fix-sized start is exactly the planner's section study: same number."""
    from robotraffic.planning import section_risks

    sc, net, pe = _one_pass({"odometry_noise": {"k_left": 1e-6, "k_right": 1e-6}}, width=1.0)
    risk = section_risks(sc, net)[0]
    assert 0.01 < risk.p_violation < 0.99
    assert pe["A-B"][5] == pytest.approx(risk.p_violation, rel=1e-6)


def test_plan_landmarks_reports_claimed_and_measured(tmp_path, capsys):
    import json

    import yaml

    from conftest import SCENARIOS
    from robotraffic.cli import main

    d = yaml.safe_load((SCENARIOS / "paper-constriction.yaml").read_text())
    d["network"]["landmarks"] = []
    f = tmp_path / "c.yaml"
    f.write_text(yaml.safe_dump(d))
    assert main(["plan-landmarks", str(f), "--budget", "2", "--out", str(tmp_path / "p"), "--no-figures"]) == 0
    man = json.loads((tmp_path / "p" / "manifest.json").read_text())
    text = (tmp_path / "p" / "summary.md").read_text()
    assert man["objective_after"] <= man["objective_before"]
    mb, ma = man["objective_measured_before"], man["objective_measured_after"]
    assert f"{mb:.4g} → {ma:.4g}" in text and "Measured by the fleet simulation" in text
    assert "worst point of a pass" in text
    capsys.readouterr()


def test_both_tables_state_the_one_definition(tmp_path, capsys):
    from conftest import SCENARIOS
    from robotraffic.cli import main
    from robotraffic.localization.violation import DEFINITION

    assert main(["run", str(SCENARIOS / "paper-constriction.yaml"), "--out", str(tmp_path / "r"), "--no-figures"]) == 0
    text = (tmp_path / "r" / "summary.md").read_text()
    assert text.count(DEFINITION) >= 2  # fleet position-error table and critical points
    capsys.readouterr()


# ---- item 27: mutations that survived ---------------------------------------------------------------------------

def test_unequal_wheel_noise_coupling_against_monte_carlo():
    """k_left ≠ k_right: cov(along, across) = (k_R − k_L) s² / (4d) ≠ 0; its sign is pinned by a Monte Carlo
    of the wheel increments (tolerance 4 standard errors of the sample covariance)."""
    from robotraffic.localization import propagate_covariance

    rng = np.random.default_rng(11)
    k_l, k_r, d, s_total, n, runs = 1e-5, 4e-4, 0.5, 2.0, 100, 20000
    ds = s_total / n
    wl = ds + rng.standard_normal((runs, n)) * math.sqrt(k_l * ds)
    wr = ds + rng.standard_normal((runs, n)) * math.sqrt(k_r * ds)
    phi = np.cumsum((wr - wl) / d, axis=1)
    x = np.sum((wl + wr) / 2 * np.cos(phi), axis=1)
    y = np.sum((wl + wr) / 2 * np.sin(phi), axis=1)
    cxy = np.cov(x, y)[0, 1]
    se = math.sqrt(np.var((x - x.mean()) * (y - y.mean()), ddof=1) / runs)
    closed = (k_r - k_l) / (2 * d) * s_total**2 / 2
    assert closed > 8 * se  # the term is resolved by the Monte Carlo
    assert abs(cxy - closed) < 4 * se + 0.02 * closed
    xs = np.linspace(0, s_total, 2001)
    poses = np.column_stack([xs, np.zeros_like(xs), np.zeros_like(xs)])
    jac = propagate_covariance(np.zeros((3, 3)), poses, wheel_base=d, k_left=k_l, k_right=k_r)[-1]
    assert abs(jac[0, 1] - cxy) < 4 * se + 0.02 * closed
    sc = straight_covariance(np.zeros((3, 3)), 0.0, s_total, wheel_base=d, k_left=k_l, k_right=k_r)
    assert abs(sc[0, 1] - cxy) < 4 * se + 0.02 * closed


def test_wilson_interval_coverage_by_simulation():
    """95 % Wilson intervals cover the true p in about 95 % of binomial draws (fixed seed); tolerance
    4 binomial standard errors of the coverage estimate plus the interval's known ±1.5 % oscillation."""
    from robotraffic.validation import wilson_interval

    rng = np.random.default_rng(5)
    draws = 4000
    se = math.sqrt(0.95 * 0.05 / draws)
    for n, p in [(50, 0.3), (200, 0.1), (100, 0.5), (400, 0.02)]:
        ks = rng.binomial(n, p, draws)
        cover = np.mean([lo <= p <= hi for lo, hi in (wilson_interval(int(k), n) for k in ks)])
        assert abs(cover - 0.95) < 4 * se + 0.015, (n, p, cover)
    lo, hi = wilson_interval(30, 100)
    assert lo == pytest.approx(0.2189, abs=1e-4) and hi == pytest.approx(0.3958, abs=1e-4)  # textbook values
