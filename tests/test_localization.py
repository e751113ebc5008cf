"""Position error against closed forms and Monte Carlo (independent code paths)."""

import math

import numpy as np
import pytest

from robotraffic.localization import (
    PathStudy, PlannedPath, Visibility, conversion_factor, ekf_range_update, integrate_odometry,
    map_matrix, paper_growth, propagate_covariance, speed_limit, straight_covariance, two_range_fix,
)
from robotraffic.scenario import RobotConfig

GEOM = dict(wheel_diameter=0.15, gear_ratio=1.0, encoder_pulses=2048, wheel_base=0.5)


def test_encoder_integration_straight_and_conversion_factor():
    c = conversion_factor(0.15, 2.0, 1000)
    assert c == pytest.approx(math.pi * 0.15 / 2000)
    p = integrate_odometry([1.0, 2.0, math.pi / 2], [100] * 10, [100] * 10, **GEOM)
    step = math.pi * 0.15 / 2048 * 100
    assert p.shape == (11, 3)
    assert np.allclose(p[-1], [1.0, 2.0 + 10 * step, math.pi / 2])


def test_encoder_integration_uses_the_new_heading():
    # one step turning right wheel only: dphi = dW/d, and x uses cos of the *new* heading
    p = integrate_odometry([0, 0, 0], [0], [2048], **GEOM)
    dw = math.pi * 0.15
    assert p[1, 2] == pytest.approx(dw / 0.5)
    assert p[1, 0] == pytest.approx(dw / 2 * math.cos(dw / 0.5))
    assert p[1, 1] == pytest.approx(dw / 2 * math.sin(dw / 0.5))


def test_diameter_ratio_bends_a_straight_run_into_a_circle():
    # equal pulses, E_d = D_R/D_L = 1.01: the true path is an arc of radius (d/2)(D_R+D_L)/(D_R-D_L)
    ed, n = 1.01, 20000
    p = integrate_odometry([0, 0, 0], [10] * n, [10] * n, **GEOM, diameter_ratio=ed)
    d_l, d_r = 2 * 0.15 / (ed + 1), 2 * 0.15 / (1 / ed + 1)
    radius = 0.5 / 2 * (d_r + d_l) / (d_r - d_l)
    theta = p[-1, 2]
    assert theta > 0  # bends left: the right wheel is larger
    assert p[-1, 0] == pytest.approx(radius * math.sin(theta), rel=1e-3)
    assert p[-1, 1] == pytest.approx(radius * (1 - math.cos(theta)), rel=1e-3)


def test_straight_line_covariance_closed_forms():
    k, d, s_total, n = 1e-4, 0.5, 10.0, 4000
    xs = np.linspace(0, s_total, n + 1)
    poses = np.column_stack([xs, np.zeros_like(xs), np.zeros_like(xs)])
    cov = propagate_covariance(np.zeros((3, 3)), poses, wheel_base=d, k_left=k, k_right=k)[-1]
    q = 2 * k / d**2
    assert cov[1, 1] == pytest.approx(q * s_total**3 / 3, rel=2e-3)
    assert cov[1, 2] == pytest.approx(q * s_total**2 / 2, rel=2e-3)
    assert cov[2, 2] == pytest.approx(q * s_total, rel=1e-9)
    assert cov[0, 0] == pytest.approx(2 * k * s_total / 4, rel=1e-9)
    closed = straight_covariance(np.zeros((3, 3)), 0.0, s_total, wheel_base=d, k_left=k, k_right=k)
    assert np.allclose(closed, cov, rtol=2e-3, atol=1e-12)
    # rotated heading: the same covariance in the rotated frame
    rot = straight_covariance(np.zeros((3, 3)), math.pi / 2, s_total, wheel_base=d, k_left=k, k_right=k)
    assert rot[0, 0] == pytest.approx(closed[1, 1]) and rot[1, 1] == pytest.approx(closed[0, 0])


def test_first_order_model_against_monte_carlo_of_the_nonlinear_odometry():
    """Across track the first-order model holds; along track it understates the Monte Carlo."""
    rng = np.random.default_rng(3)
    k, d, s_total, n, runs = 1e-4, 0.5, 10.0, 400, 4000
    ds = s_total / n
    wl = ds + rng.standard_normal((runs, n)) * math.sqrt(k * ds)
    wr = ds + rng.standard_normal((runs, n)) * math.sqrt(k * ds)
    phi = np.cumsum((wr - wl) / d, axis=1)
    x = np.sum((wl + wr) / 2 * np.cos(phi), axis=1)
    y = np.sum((wl + wr) / 2 * np.sin(phi), axis=1)
    q = 2 * k / d**2
    var_y, var_x = y.var(ddof=1), x.var(ddof=1)
    se_rel = math.sqrt(2 / (runs - 1))  # relative standard error of a sample variance (normal data)
    assert var_y == pytest.approx(q * s_total**3 / 3, rel=4 * se_rel + 0.05)
    ratio = var_x / (2 * k * s_total / 4)
    assert 1.5 < ratio < 3.0  # documented limit: about 2x at 10 m (docs/localization.md)


def test_two_range_fix_gdop_and_covariance_against_noisy_solves():
    l1, l2, truth, sigma = np.array([0.0, 0.0]), np.array([10.0, 0.0]), np.array([4.0, 6.0]), 0.02
    r1, r2 = np.linalg.norm(truth - l1), np.linalg.norm(truth - l2)
    fix = two_range_fix(l1, l2, r1, r2, sigma, near=truth)
    assert np.allclose(fix.position, truth)
    u1, u2 = (truth - l1) / r1, (truth - l2) / r2
    sin_g = abs(u1[0] * u2[1] - u1[1] * u2[0])
    assert fix.gdop == pytest.approx(math.sqrt(2) / sin_g)
    rng = np.random.default_rng(5)
    sols = []
    for e1, e2 in rng.standard_normal((20_000, 2)) * sigma:
        f = two_range_fix(l1, l2, r1 + e1, r2 + e2, sigma, near=truth)
        sols.append(f.position)
    emp = np.cov(np.array(sols).T)
    se = math.sqrt(2 / 20_000)
    for i in range(2):
        assert emp[i, i] == pytest.approx(fix.covariance[i, i], rel=5 * se + 0.01)
    assert emp[0, 1] == pytest.approx(fix.covariance[0, 1], abs=5 * se * math.sqrt(emp[0, 0] * emp[1, 1]) + 1e-9)
    ann = two_range_fix(l1, l2, r1, r2, sigma, near=truth, method="annulus")
    assert np.allclose(ann.covariance, fix.covariance, rtol=1e-2)


def test_degenerate_geometry_gives_no_fix():
    # robot in line with both landmarks
    f = two_range_fix([0, 0], [10, 0], 15.0, 5.0, 0.02)
    assert not f.ok and math.isinf(f.gdop) and np.allclose(f.position, [15, 0], atol=1e-6)
    assert np.isinf(f.covariance).all() and f.covariance.shape == (2, 2)
    # circles that do not meet
    f = two_range_fix([0, 0], [10, 0], 3.0, 3.0, 0.02)
    assert not f.ok and "intersect" in f.reason and np.isnan(f.position).all() and f.solutions.shape == (0, 2)
    # two landmarks far apart and the robot between them: tangent circles
    f = two_range_fix([0, 0], [10, 0], 4.0, 6.0, 0.02)
    assert not f.ok and math.isinf(f.gdop)


def test_ekf_update_equals_the_information_form():
    rng = np.random.default_rng(2)
    a = rng.standard_normal((3, 3))
    prior = a @ a.T * 0.01 + np.eye(3) * 1e-3
    pose = np.array([3.0, 4.0, 0.3])
    lms = np.array([[0.0, 0.0], [8.0, 1.0], [2.0, 9.0]])
    sigma = 0.05
    ranges = np.linalg.norm(lms - pose[:2], axis=1) + np.array([0.01, -0.02, 0.0])
    new_pose, new_cov = ekf_range_update(pose, prior, lms, ranges, sigma)
    h = np.zeros((3, 3))
    h[:, :2] = (pose[:2] - lms) / np.linalg.norm(pose[:2] - lms, axis=1)[:, None]
    info = np.linalg.inv(np.linalg.inv(prior) + h.T @ h / sigma**2)
    assert np.allclose(new_cov, info, rtol=1e-9, atol=1e-15)
    innov = ranges - np.linalg.norm(pose[:2] - lms, axis=1)
    assert np.allclose(new_pose, pose + info @ h.T @ innov / sigma**2)


def test_visibility_obstacles_and_corners():
    vis = Visibility(np.array([[5.0, 5.0], [10.0, 0.0], [2.0, 2.0]]), [[[4, 4], [6, 4], [6, 6], [4, 6]]], max_range=9.0)
    seen = vis.visible([0.0, 0.0])
    assert 2 in seen  # in the open
    assert 1 not in seen  # out of range (10 m > 9 m)
    # the square's far corner (6, 6) behind its own body is hidden; its near corner is visible
    vis2 = Visibility(np.array([[6.0, 6.0], [4.0, 4.0]]), [[[4, 4], [6, 4], [6, 6], [4, 6]]], max_range=30)
    assert list(vis2.visible([0.0, 0.0])) == [1]


def robot(**kw):
    return RobotConfig(**kw)


def test_paper_model_keeps_the_ellipse_shape():
    p0 = np.array([[4e-4, 1e-4, 0], [1e-4, 1e-4, 0], [0, 0, 1e-5]])
    p = paper_growth(p0, [0.0, 2.0, 5.0], k_left=1e-4, k_right=1e-4, wheel_base=0.5)
    ratios = p[:, :2, :2] / p0[:2, :2]
    assert np.allclose(ratios[1], ratios[1][0, 0]) and np.allclose(ratios[2], ratios[2][0, 0])
    sig = np.sqrt(np.trace(p[:, :2, :2], axis1=1, axis2=2) / 2)
    gamma = math.sqrt(2e-4 / 4)
    assert np.allclose(np.diff(sig) / np.diff([0.0, 2.0, 5.0]), gamma)  # linear in distance


def study(**robot_kw):
    path = PlannedPath([[0, 0], [10, 1], [20, 0]])
    lms = [[10, 3], [10, -3]]
    obs = [[[8, 3], [12, 3], [12, 6], [8, 6]], [[8, -3], [12, -3], [12, -6], [8, -6]]]
    return PathStudy(path, robot(**robot_kw), lms, obs)


def test_path_study_rows_events_and_fix_spacing():
    st = study()
    res = st.run(1.0, 1.0)
    events = [r[-1] for r in res.rows]
    assert {"predict", "fix"} <= set(events)
    fixes = [r for r in res.rows if r[-1] == "fix"]
    s_fix = np.array([r[1] for r in fixes])
    assert np.allclose(np.diff(s_fix), 1.0, atol=1e-6)  # one fix per second at 1 m/s
    # between fixes sigma across grows, at a fix it drops
    pre = [r for r in res.rows if r[-1] == "predict"]
    assert max(r[8] for r in pre) > min(r[8] for r in fixes)


def test_slowing_down_shrinks_the_error_and_the_speed_limit_is_monotone():
    st = study(range_sensor={"sigma": 0.02, "max_range": 30, "period": 2.0})
    fast, slow = st.run(2.0).max_across, st.run(0.5).max_across
    assert slow < fast
    tols = [0.02, 0.04, 0.08, 0.16]
    limits = [speed_limit(st, t) for t in tols]
    assert all(a <= b + 1e-9 for a, b in zip(limits, limits[1:])), limits
    v = limits[1]
    if 0 < v < 10:
        assert st.run(v).max_across <= tols[1] + 1e-12
        assert st.run(v * 1.05).max_across > tols[1]


def test_map_matrix_is_a_frequency_along_the_path():
    st = study()
    freq, (x0, x1, y0, y1) = map_matrix(st, 1.0, 1.0, cell=0.05, samples=300, rng=np.random.default_rng(1))
    assert freq.min() >= 0 and freq.max() <= 1
    # every trajectory crosses the column of cells at x = 15 m exactly once or more: sum >= 1
    col = int((15.0 - x0) / 0.05)
    assert freq[:, col].sum() >= 1.0 - 1e-9
    # far from the path nobody passes
    assert freq[0, :].max() == 0 and freq[-1, :].max() == 0


def test_map_matrix_along_the_path_has_no_stripes():
    """Counted on cells along the path (rows centred on it), a robot whose σ across stays far below
    the cell keeps to the central row all along a curved path: every column's central cell is crossed
    by nearly every trajectory (P(|d| > 2.5 cm) < 1e-6 for σ < 1 cm: 2.5σ, P < 0.013 at a point, smaller for a whole column;
    count; bound 0.99). The hall's cells placed by their centres (what the figure drew before) leave
    columns with no central cell at all on a slanted course. The hall grid is unchanged by ``along``."""
    path = PlannedPath([[0, 0], [10, 1], [20, 0]])
    lms = [[x, y] for x in range(0, 21, 4) for y in (-3, 3)]
    st = PathStudy(path, robot(range_sensor={"sigma": 0.002, "max_range": 10.0, "period": 0.5}), lms, [])
    res = st.run(1.0, 0.5)
    assert max(r[8] for r in res.rows) < 0.01  # σ across below 1 cm everywhere
    kw = dict(cell=0.05, samples=200)
    freq, extent = map_matrix(st, 1.0, 0.5, rng=np.random.default_rng(3), **kw)
    freq2, extent2, pfreq, (s0, s1, d0, d1) = map_matrix(st, 1.0, 0.5, rng=np.random.default_rng(3), along=True, **kw)
    assert np.array_equal(freq, freq2) and extent == extent2
    assert pfreq.shape[0] % 2 == 1 and d0 == pytest.approx(-d1) and s0 <= 0.0 <= path.length <= s1
    centre = pfreq[pfreq.shape[0] // 2]
    cols = np.arange(pfreq.shape[1])
    inside = (s0 + cols * 0.05 >= 0.0) & (s0 + (cols + 1) * 0.05 <= path.length)
    assert centre[inside].min() >= 0.99
    assert pfreq.sum(axis=0)[inside].min() >= 1.0 - 1e-12  # every trajectory crosses every column


@pytest.mark.parametrize("ends", [((0.0, 0.0), (20.0, 0.0)), ((20.0, 0.0), (0.0, 0.0))])
def test_map_matrix_along_the_path_puts_a_drift_on_its_side(ends):
    """A systematic wheel-diameter error bends the true course to one side of the plan (no fixes):
    in the hall the trajectories' mass lies above or below y = 0; along the path it must lie on the
    same side of the course — left (d > 0) when the hall's side is left of the driving direction.
    Driving +x, left is +y; driving −x, left is −y."""
    st = PathStudy(PlannedPath([list(ends[0]), list(ends[1])]), robot(systematic={"diameter_ratio": 1.01}), [], [])
    freq, (x0, x1, y0, y1), pfreq, (s0, s1, d0, d1) = map_matrix(st, 1.0, 1.0, cell=0.05, samples=100,
                                                                 rng=np.random.default_rng(0), along=True)
    yc = y0 + (np.arange(freq.shape[0]) + 0.5) * (y1 - y0) / freq.shape[0]
    dc = d0 + (np.arange(pfreq.shape[0]) + 0.5) * (d1 - d0) / pfreq.shape[0]
    y_side = np.sign((freq.sum(axis=1) * yc).sum())
    d_side = np.sign((pfreq.sum(axis=1) * dc).sum())
    left_is_up = ends[1][0] > ends[0][0]
    assert y_side != 0 and d_side == (y_side if left_is_up else -y_side)
    # and by as much: the mean offset of the crossed cells agrees (same trajectories, same cell size)
    assert abs((pfreq.sum(axis=1) * dc).sum() / pfreq.sum()) == pytest.approx(
        abs((freq.sum(axis=1) * yc).sum() / freq.sum()), rel=0.05)


def _fleet_doc(landmarks, robots=1, duration=200.0, width=1.0):
    from helpers import doc

    return doc(
        [("A", 0, 0, "dock"), ("B", 30, 0, "dock")],
        [{"from": "A", "to": "B", "width": width, "lanes": 50}],
        demand=[{"from": "A", "to": "B"}, {"from": "B", "to": "A"}],
        simulation={"mode": "fleet", "duration": duration, "fleet": {"robots": robots, "backlog": True}, "dwell": 0.0},
        robot={"range_sensor": {"sigma": 0.02, "max_range": 40, "period": 1.0}},
    ), landmarks


def _fleet_run(landmarks, **kw):
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import simulate

    d, lms = _fleet_doc(landmarks, **kw)
    d["network"]["landmarks"] = lms
    sc = parse_scenario(d)
    return sc, simulate(sc, RoadNetwork(sc))[0]


def test_fleet_error_without_landmarks_follows_the_straight_closed_form():
    sc, res = _fleet_run([], robots=1, duration=40.0)
    pe = {r[1]: r for r in res.position_errors.rows}
    # one pass A->B (30 m) from the initial covariance, no fixes possible
    p0 = np.diag([0.02**2, 0.02**2, math.radians(0.5) ** 2])
    end = straight_covariance(p0, 0.0, 30.0, wheel_base=0.5, k_left=1e-4, k_right=1e-4)
    assert pe["A-B"][2] >= 1
    assert pe["A-B"][4] == pytest.approx(math.sqrt(end[1, 1]), rel=1e-9)


def test_fleet_error_state_is_consistent_nees_and_fixes_bound_the_error():
    lms = [{"id": f"L{i}", "x": x, "y": y} for i, (x, y) in enumerate([(5, 4), (15, -4), (25, 4), (10, -4), (20, 4)])]
    sc, res = _fleet_run(lms, robots=200, duration=300.0)
    stats = res.position_errors
    last = stats.nees_last
    assert len(last) == 200
    # NEES of independent robots is chi-square with 3 degrees of freedom: mean 3, var 6; 4σ
    assert abs(last.mean() - 3.0) < 4 * math.sqrt(6 / len(last))
    pe = {r[1]: r for r in stats.rows}
    no_fix = math.sqrt(straight_covariance(np.zeros((3, 3)), 0.0, 30.0, wheel_base=0.5, k_left=1e-4, k_right=1e-4)[1, 1])
    assert pe["A-B"][4] < 0.05 * no_fix  # fixes every second keep σ across a few centimetres (no fix: 2.7 m)
    assert pe["A-B"][5] < 1e-12  # P(|N(0, σ²)| > 0.5 m) with σ a few centimetres (3σ never reaches it)
    # node rows: the passes that end there, their NEES at the end; every pass ends at one node, so the
    # pass-weighted NEES over the nodes equals that over the sections; no corridor, no p_violation
    nodes = [r for r in stats.rows if r[0] == "node" and r[2]]
    secs = [r for r in stats.rows if r[0] == "section" and r[2]]
    assert sum(r[2] for r in nodes) == sum(r[2] for r in secs) == stats.passes
    assert sum(r[2] * r[6] for r in nodes) == pytest.approx(sum(r[2] * r[6] for r in secs), rel=1e-12)
    assert all(math.isnan(r[5]) and math.isfinite(r[6]) for r in nodes)


def test_fleet_p_violation_with_a_narrow_section():
    sc, res = _fleet_run([], robots=3, duration=200.0, width=0.05)
    pe = {r[1]: r for r in res.position_errors.rows}
    assert 0.99 < pe["A-B"][5] < 1.0  # without fixes σ across (up to 2.7 m) dwarfs the 2.5 cm half width


def test_visibility_point_and_matrix_forms_agree():
    rng = np.random.default_rng(4)
    lms = rng.uniform(0, 20, (12, 2))
    obstacles = [[[5, 5], [9, 5], [9, 9], [5, 9]], [[12, 2], [15, 2], [15, 6]]]
    vis = Visibility(lms, obstacles, max_range=14.0)
    pts = rng.uniform(0, 20, (60, 2))
    mat = vis.visible_matrix(pts)
    for i, p in enumerate(pts):
        assert set(vis.visible(p)) == set(np.flatnonzero(mat[i]))
    assert 0 < mat.mean() < 1


def test_uncertainty_and_run_reports(tmp_path, capsys):
    from conftest import SCENARIOS
    from robotraffic.cli import main

    sc = SCENARIOS / "paper-constriction.yaml"
    assert main(["uncertainty", str(sc), "--out", str(tmp_path / "u")]) == 0
    u = tmp_path / "u"
    import pandas as pd

    unc = pd.read_csv(u / "uncertainty.csv")
    assert list(unc.columns) == ["path", "t", "s", "x", "y", "sigma_x", "sigma_y", "cov_xy", "sigma_along",
                                 "sigma_across", "event"]
    assert set(unc.event) == {"predict", "fix"}
    lim = pd.read_csv(u / "speed_limits.csv")
    assert list(lim.columns) == ["element_type", "element", "tolerance", "period", "v_max"]
    assert set(lim.element_type) == {"path", "section"} and (lim.v_max > 0).all()
    text = (u / "summary.md").read_text()
    for fig in ("ellipses", "sigma", "slowing", "map_matrix"):
        assert f"figures/{fig}_constriction.png" in text and (u / "figures" / f"{fig}_constriction.png").exists()
    # the binding section caps: `uncertainty` does not write the overlay file, so it must not say it did
    assert "Binding speed limits" in text and not (u / "speed_limits_overlay.yaml").exists()
    assert "`robotraffic run` writes them to `speed_limits_overlay.yaml`" in text
    assert main(["run", str(sc), "--out", str(tmp_path / "r"), "--no-figures"]) == 0
    assert (tmp_path / "r" / "speed_limits_overlay.yaml").exists()
    assert "; written to `speed_limits_overlay.yaml`" in (tmp_path / "r" / "summary.md").read_text()
    pe = pd.read_csv(tmp_path / "r" / "position_error.csv")
    assert list(pe.columns) == ["element_type", "element", "passes", "sigma_across_mean", "sigma_across_max",
                                "p_violation", "nees_mean"]
    assert (tmp_path / "r" / "uncertainty.csv").read_bytes() == (u / "uncertainty.csv").read_bytes()
    capsys.readouterr()


def test_path_study_without_landmarks_is_pure_dead_reckoning_from_a_definite_start():
    st = PathStudy(PlannedPath([[0, 0], [30, 0]]), robot(), [], [])
    res = st.run(1.0, 1.0)
    q = 2e-4 / 0.5**2
    for r in res.rows[::50]:
        s = r[1]
        assert r[8] == pytest.approx(math.sqrt(q * s**3 / 3), rel=1e-9, abs=1e-15)  # across
        assert r[7] == pytest.approx(math.sqrt(2e-4 * s / 4), rel=1e-9, abs=1e-15)  # along
    assert {r[-1] for r in res.rows} == {"predict", "no-fix"}
