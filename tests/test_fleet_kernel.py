"""Issue 13: one home for the error-state maths, and the fleet's two kernels (NumPy, numba).

Independent references: the information form of the EKF, P⁺ = (P⁻¹ + HᵀR⁻¹H)⁻¹ with
K = P⁺HᵀR⁻¹; the Joseph form; and the odometry Jacobians of ``propagate_covariance`` step by
step. On a straight run the N-step Jacobian propagation is a polynomial of degree 2 in 1/N
(sums of powers of the step index), so its Lagrange extrapolation to 1/N → 0 from N = 1, 2, 3
is the continuum covariance up to rounding (a fourth point changes it by ~1e-15).
"""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from robotraffic.localization import propagate_covariance, straight_covariance, turn_covariance, two_range_fix
from robotraffic.localization.fixes import ekf_gain, ekf_range_step, ekf_range_update, ekf_two_ranges, reset_two_ranges
from robotraffic.localization.fleet import (
    REC_FIELDS, STATE_FIELDS, EventArrays, _constants, advance, fleet_position_errors, kernel_name,
)
from robotraffic.localization.odometry import paper_growth, paper_step, straight_step
from robotraffic.scenario import RobotConfig

KERNELS = ["numpy", "numba"]
REL = 1e-12


def spd(rng, n=3, scale=1e-3):
    a = rng.normal(size=(n, n))
    return a @ a.T * scale + np.eye(n) * scale * 0.1


def info_form(p, h, r):
    """P⁺ = (P⁻¹ + HᵀR⁻¹H)⁻¹ and K = P⁺HᵀR⁻¹: the EKF without S⁻¹."""
    post = np.linalg.inv(np.linalg.inv(p) + h.T @ np.linalg.inv(r) @ h)
    return post, post @ h.T @ np.linalg.inv(r)


def entries(p):
    return p[0, 0], p[0, 1], p[0, 2], p[1, 1], p[1, 2], p[2, 2]


def matrix(xx, xy, xf, yy, yf, ff):
    return np.array([[xx, xy, xf], [xy, yy, yf], [xf, yf, ff]])


def close(a, b, rel=REL):
    """Equal to ``rel`` relative to the larger matrix norm (entries can be zero)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.abs(a - b).max() <= rel * max(np.abs(a).max(), np.abs(b).max())


def jacobian_straight(cov0, heading, length, *, wheel_base, k_left, k_right, ns=(1, 2, 3)):
    """Step-by-step odometry-Jacobian propagation, extrapolated to infinitely many steps."""
    vals = []
    for n in ns:
        s = np.linspace(0.0, length, n + 1)
        poses = np.column_stack([s * math.cos(heading), s * math.sin(heading), np.full(n + 1, heading)])
        vals.append(propagate_covariance(cov0, poses, wheel_base=wheel_base, k_left=k_left, k_right=k_right)[-1])
    h = 1.0 / np.asarray(ns, dtype=float)
    out = np.zeros((3, 3))
    for j in range(len(ns)):
        out += np.prod([h[k] / (h[k] - h[j]) for k in range(len(ns)) if k != j]) * vals[j]
    return out


# ---- the EKF gain: one function, against independent forms ----------------------------------------------------

@pytest.mark.parametrize("k", [1, 2, 3])
def test_ekf_gain_against_the_information_form_and_joseph(k):
    rng = np.random.default_rng(10 + k)
    p = spd(rng)
    h = rng.normal(size=(k, 3))
    r = spd(rng, k, 1e-4)
    gain = ekf_gain(p, h, r)
    post_info, gain_info = info_form(p, h, r)
    assert close(gain, gain_info)
    standard = (np.eye(3) - gain @ h) @ p
    ikh = np.eye(3) - gain @ h
    joseph = ikh @ p @ ikh.T + gain @ r @ gain.T
    assert close(standard, post_info) and close(joseph, post_info)


def test_ekf_range_step_gain_is_the_one_gain_and_update_matches_information_form():
    rng = np.random.default_rng(3)
    pose = np.array([3.0, 1.0, 0.2])
    p = spd(rng)
    lms = np.array([[0.0, 5.0], [8.0, -2.0]])
    ranges = np.linalg.norm(lms - pose[:2], axis=1) + np.array([0.01, -0.02])
    new_pose, new_cov, gain, h = ekf_range_step(pose, p, lms, ranges, 0.05)
    assert np.array_equal(gain, ekf_gain(p, h, 0.05**2 * np.eye(2)))
    post, _ = info_form(p, h, 0.05**2 * np.eye(2))
    assert close(new_cov, post)
    assert np.array_equal(ekf_range_update(pose, p, lms, ranges, 0.05)[1], new_cov)
    unit = (pose[:2] - lms) / np.linalg.norm(pose[:2] - lms, axis=1)[:, None]
    assert np.allclose(h[:, :2], unit, rtol=0, atol=1e-15) and np.all(h[:, 2] == 0)


def test_entrywise_two_range_update_equals_the_matrix_gain():
    rng = np.random.default_rng(5)
    for _ in range(20):
        p = spd(rng)
        ang = rng.uniform(0, 2 * math.pi, 2)
        rows = np.column_stack([np.cos(ang), np.sin(ang)])
        r1, r2 = rng.uniform(1e-4, 1e-2, 2)
        out = ekf_two_ranges(*entries(p), *rows[0], *rows[1], r1, r2)
        h = np.zeros((2, 3))
        h[:, :2] = rows
        post, gain_info = info_form(p, h, np.diag([r1, r2]))
        assert close(np.array(out[:6]).reshape(3, 2), gain_info)
        assert close(matrix(*out[6:]), post)
        # one range (second row unmeasured: (0, 0) with r = 1e12) is the one-row EKF
        one = ekf_two_ranges(*entries(p), *rows[0], 0.0, 0.0, r1, 1e12)
        post1, _ = info_form(p, h[:1], np.array([[r1]]))
        assert close(matrix(*one[6:]), post1, 1e-10)
    # no range at all: an exact no-op
    none = ekf_two_ranges(*entries(p), 0.0, 0.0, 0.0, 0.0, 1e12, 1e12)
    assert matrix(*none[6:]).tolist() == p.tolist()


def test_reset_two_ranges_is_the_fix_covariance_of_two_range_fix():
    l1, l2, truth, sigma = np.array([0.0, 0.0]), np.array([10.0, 2.0]), np.array([4.0, 6.0]), 0.03
    r1, r2 = np.linalg.norm(truth - l1), np.linalg.norm(truth - l2)
    fix = two_range_fix(l1, l2, r1, r2, sigma, near=truth)
    u = (truth - np.array([l1, l2])) / np.array([[r1], [r2]])
    g00, g01, g10, g11, xx, yy, xy = reset_two_ranges(u[0, 0], u[0, 1], u[1, 0], u[1, 1], sigma**2)
    assert close([[xx, xy], [xy, yy]], fix.covariance)
    assert close([[g00, g01], [g10, g11]], np.linalg.inv(u))


# ---- covariance growth over a section: one entrywise form, against the Jacobians ----------------------------------

@pytest.mark.parametrize("heading", [0.0, 0.7, -2.3])
def test_straight_step_equals_closed_form_and_step_by_step_jacobians(heading):
    rng = np.random.default_rng(7)
    p0 = spd(rng)
    kw = dict(wheel_base=0.5, k_left=1e-4, k_right=3e-4)
    length = 12.0
    a_c, b_c, q_c = (1e-4 + 3e-4) / 4, (3e-4 - 1e-4) / (2 * 0.5), (1e-4 + 3e-4) / 0.25
    got = matrix(*straight_step(*entries(p0), length, math.cos(heading), math.sin(heading), a_c, b_c, q_c))
    assert close(got, straight_covariance(p0, heading, length, **kw), 1e-14)
    assert close(got, jacobian_straight(p0, heading, length, **kw))
    # the extrapolation is exact: a fourth point moves it by rounding only
    assert close(jacobian_straight(p0, heading, length, ns=(1, 2, 3, 4), **kw), jacobian_straight(p0, heading, length, **kw),
                 1e-13)


def test_paper_step_equals_paper_growth():
    rng = np.random.default_rng(8)
    p0 = spd(rng)
    kw = dict(k_left=1e-4, k_right=3e-4, wheel_base=0.5)
    gamma = math.sqrt(4e-4 / 4)
    for s in (0.0, 0.4, 7.5):
        ref = paper_growth(p0, s, **kw)
        xx, xy, xf, yy, yf = paper_step(*entries(p0)[:5], s, gamma)
        assert close(matrix(xx, xy, xf, yy, yf, ref[2, 2]), ref, 1e-14)
    iso = paper_step(0.0, 0.0, 0.0, 0.0, 0.0, 5.0, gamma)
    assert iso[0] == iso[3] == pytest.approx((gamma * 5.0) ** 2, rel=1e-15) and iso[1] == 0.0


# ---- the kernels: a section, a fix, both paths ----------------------------------------------------------------------

def _events(passes, hrows):
    """EventArrays for robots given as lists of events (ds, turn variance, first, end, h index)."""
    cols = {k: [] for k in ("ds", "c", "s", "tv", "first", "h", "end", "pass_")}
    r_first, r_count, p = [], [], 0
    for events in passes:
        r_first.append(len(cols["ds"]))
        r_count.append(len(events))
        for ds, heading, tv, first, end, hid in events:
            for k, v in zip(cols, (ds, math.cos(heading), math.sin(heading), tv, first, hid, end, p if end else -1)):
                cols[k].append(v)
            p += end
    null = len(hrows)
    for k, v in zip(cols, (0.0, 1.0, 0.0, 0.0, False, null, False, -1)):
        cols[k].append(v)
    h = np.vstack([np.asarray(hrows, float).reshape(-1, 4), np.zeros((1, 4))])
    v1, v2 = (h[:, 0] != 0) | (h[:, 1] != 0), (h[:, 2] != 0) | (h[:, 3] != 0)
    n = len(cols["ds"])
    return EventArrays(
        ds=np.array(cols["ds"]), c=np.array(cols["c"]), s=np.array(cols["s"]), tv=np.array(cols["tv"]),
        first=np.array(cols["first"]), tf=np.zeros(n), tbx=np.zeros(n), tby=np.zeros(n),
        h=np.array(cols["h"], dtype=np.int64), end=np.array(cols["end"]), pass_=np.array(cols["pass_"], dtype=np.int64),
        h1x=h[:, 0].copy(), h1y=h[:, 1].copy(), h2x=h[:, 2].copy(), h2y=h[:, 3].copy(),
        r1=np.where(v1, 0.02**2, 1e12), r2=np.where(v2, 0.02**2, 1e12), v1=v1.astype(float), v2=v2.astype(float),
        r_first=np.array(r_first, dtype=np.int64), r_count=np.array(r_count, dtype=np.int64),
    ), p


def _start(p0, n_rob):
    st = np.zeros((len(STATE_FIELDS), n_rob))
    for i, v in enumerate(entries(p0)):
        st[i] = v
    return st


@pytest.mark.parametrize("kernel", KERNELS)
def test_kernel_covariance_after_a_section_and_after_a_fix(kernel):
    rb = RobotConfig(odometry_noise={"k_left": 1e-4, "k_right": 3e-4}, range_sensor={"sigma": 0.02})
    kw = dict(wheel_base=rb.wheel_base, k_left=1e-4, k_right=3e-4)
    consts = _constants(rb)
    rng = np.random.default_rng(1)
    p0 = spd(rng, scale=1e-4)
    hd, turn = 0.9, 1.2  # a turn of 1.2 rad onto heading 0.9, then 3 sensor instants over 10 m
    tv = turn * (1e-4 + 3e-4) / (2 * rb.wheel_base)
    ang = np.array([0.3, 2.1])
    rows = np.concatenate([np.cos(ang), np.sin(ang)])[[0, 2, 1, 3]]  # h1x h1y h2x h2y
    plain = [(2.5, hd, tv, True, False, 1), (3.7, hd, 0.0, False, False, 1), (3.8, hd, 0.0, False, True, 1)]
    fixed = [(2.5, hd, tv, True, False, 1), (3.7, hd, 0.0, False, False, 0), (3.8, hd, 0.0, False, True, 1)]
    ev, n_pass = _events([plain, fixed], [rows, [0, 0, 0, 0]])
    rec, _, _ = advance(ev, _start(p0, 2), consts, np.random.default_rng(2), n_pass, kernel=kernel)
    got = [matrix(*rec[i, :6]) for i in range(2)]
    # independent: the turn on the spot, then the Jacobians over the whole section
    turned = turn_covariance(p0, turn, **kw)
    assert close(got[0], jacobian_straight(turned, hd, 10.0, **kw))
    # with the fix after 6.2 m: the information-form EKF in between
    h = np.zeros((2, 3))
    h[:, :2] = rows.reshape(2, 2)
    mid, _ = info_form(jacobian_straight(turned, hd, 6.2, **kw), h, 0.02**2 * np.eye(2))
    assert close(got[1], jacobian_straight(mid, hd, 3.8, **kw))
    # σ across recorded: the max over the pass and at its end, from the covariance before each fix
    n = np.array([-math.sin(hd), math.cos(hd)])
    assert rec[0, REC_FIELDS.index("across")] == pytest.approx(math.sqrt(n @ got[0][:2, :2] @ n), rel=1e-12)
    assert rec[0, REC_FIELDS.index("worst")] == rec[0, REC_FIELDS.index("across")]
    pre_fix = jacobian_straight(turned, hd, 6.2, **kw)
    assert rec[1, REC_FIELDS.index("worst")] == pytest.approx(math.sqrt(n @ pre_fix[:2, :2] @ n), rel=1e-12)


def test_kernel_reset_fix_replaces_the_position_block():
    rb = RobotConfig(fix="reset", range_sensor={"sigma": 0.02})
    ang = np.array([0.3, 2.1])
    rows = np.concatenate([np.cos(ang), np.sin(ang)])[[0, 2, 1, 3]]
    ev, n_pass = _events([[(1.0, 0.0, 0.0, True, False, 0), (0.0, 0.0, 0.0, False, True, 1)]], [rows, [0, 0, 0, 0]])
    p0 = spd(np.random.default_rng(4), scale=1e-4)
    for kernel in KERNELS:
        rec, _, _ = advance(ev, _start(p0, 1), _constants(rb), np.random.default_rng(2), n_pass, kernel=kernel)
        u = rows.reshape(2, 2)
        fix = 0.02**2 * np.linalg.inv(u.T @ u)
        got = matrix(*rec[0, :6])
        assert close(got[:2, :2], fix) and got[0, 2] == got[1, 2] == 0.0
        assert got[2, 2] == straight_covariance(p0, 0.0, 1.0, wheel_base=0.5, k_left=1e-4, k_right=1e-4)[2, 2]


# ---- the two kernels give the same numbers, bit for bit ------------------------------------------------------------

def _fleet(robot):
    from helpers import doc

    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import FleetSimulation
    from robotraffic.localization.fleet import FleetErrorLog

    d = doc(
        [("A", 0, 0, "dock"), ("B", 30, 0, "dock"), ("C", 30, 20, "dock"), ("D", 0, 20)],
        [{"from": "A", "to": "B", "width": 0.3}, {"from": "B", "to": "C"}, {"from": "C", "to": "D"},
         {"from": "D", "to": "A"}, {"from": "A", "to": "C"}],
        demand=[{"from": a, "to": b} for a in "ABC" for b in "ABC" if a != b],
        simulation={"mode": "fleet", "duration": 900.0, "fleet": {"robots": 6, "backlog": True}, "dwell": 3.0},
        robot={"range_sensor": {"sigma": 0.02, "max_range": 18, "period": 1.0}, **robot},
    )
    d["network"]["landmarks"] = [{"id": f"L{i}", "x": x, "y": y}
                                 for i, (x, y) in enumerate([(5, 4), (15, -4), (25, 4), (10, 16), (28, 12)])]
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    log = FleetErrorLog()
    sim = FleetSimulation(sc, net, on_traverse=log)
    sim.run()
    return sc, net, log, sim.rng_sensor.bit_generator.state


@pytest.mark.parametrize("robot", [
    {}, {"fix": "reset"}, {"error_model": "paper"},
    {"systematic": {"diameter_ratio": 1.002, "wheel_base_ratio": 0.998}},
    {"fix": "reset", "error_model": "paper", "systematic": {"diameter_ratio": 0.997}},
], ids=["ekf", "reset", "paper", "systematic", "reset-paper-systematic"])
def test_numpy_and_numba_kernels_agree_bit_for_bit(robot):
    sc, net, log, state = _fleet(robot)
    out = []
    for kernel in KERNELS:
        rng = np.random.default_rng()
        rng.bit_generator.state = state
        out.append(fleet_position_errors(sc, net, log, rng, kernel=kernel))
    a, b = out
    assert a.passes == b.passes > 50
    assert np.array(a.rows, dtype=object).shape == np.array(b.rows, dtype=object).shape
    for ra, rb in zip(a.rows, b.rows):
        assert ra[:3] == rb[:3]
        assert np.array_equal(np.array(ra[3:], float), np.array(rb[3:], float), equal_nan=True)
    assert np.array_equal(a.nees_last, b.nees_last) and a.nees_mean == b.nees_mean
    assert math.isfinite(a.nees_mean)


def test_kernel_selection(monkeypatch):
    from robotraffic.localization.fleet import NUMBA_MIN_STEPS

    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", "0")
    assert kernel_name() == kernel_name(steps=10**6) == "numpy"
    assert kernel_name("numba") == "numba"
    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", "1")
    assert kernel_name(steps=1) == "numba"
    monkeypatch.delenv("ROBOTRAFFIC_NUMBA")
    assert kernel_name(steps=NUMBA_MIN_STEPS) == kernel_name() == "numba"
    assert kernel_name(steps=NUMBA_MIN_STEPS - 1) == "numpy"  # a short run: not worth importing numba
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "numba" else real(name, *a))
    assert kernel_name(steps=10**6) == "numpy"  # numba missing
    monkeypatch.setenv("ROBOTRAFFIC_NUMBA", "1")
    assert kernel_name() == "numpy"
    with pytest.raises(ValueError):
        kernel_name("fortran")


def test_numba_is_not_imported_by_the_cli_or_the_fleet_module():
    code = ("import sys, robotraffic.cli, robotraffic.localization, robotraffic.localization.fleet; "
            "print('numba' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_fix_table_picks_the_pair_with_the_smallest_fix_sigma_across():
    """Against brute force: every visible pair's σ²(HᵀH)⁻¹ from two_range_fix, projected on the normal."""
    from robotraffic.localization import Visibility
    from robotraffic.localization.fleet import _FixTable

    rng = np.random.default_rng(11)
    lms = rng.uniform(0, 30, (9, 2))
    vis = Visibility(lms, [[[12, 12], [16, 12], [16, 16], [12, 16]]], max_range=14.0)
    from types import SimpleNamespace

    table = _FixTable(SimpleNamespace(n_arcs=0), vis, 0.02, 0.5)
    pts = rng.uniform(0, 30, (300, 2))
    ang = rng.uniform(0, 2 * math.pi, 300)
    normal = np.column_stack([-np.sin(ang), np.cos(ang)])
    h = table._best_pairs(pts, normal)
    n_pair = n_single = 0
    for p, nrm, rows in zip(pts, normal, h):
        seen = vis.visible(p)
        scores = []
        for x in range(len(seen)):
            for y in range(x + 1, len(seen)):
                l1, l2 = lms[seen[x]], lms[seen[y]]
                f = two_range_fix(l1, l2, np.linalg.norm(p - l1), np.linalg.norm(p - l2), 1.0, near=p)
                if f.ok and abs(np.linalg.det(range_rows(p, [l1, l2]))) ** 2 > 1e-12:
                    scores.append(nrm @ f.covariance @ nrm)
        if scores:
            n_pair += 1
            u = rows[:, :2]
            assert nrm @ np.linalg.inv(u.T @ u) @ nrm == pytest.approx(min(scores), rel=1e-9)
        elif len(seen):
            n_single += 1
            assert np.allclose(rows[0, :2], range_rows(p, [lms[seen[0]]])[0], atol=1e-15) and not rows[1].any()
        else:
            assert not rows.any()
    assert n_pair > 50 and n_single > 5


def range_rows(p, lms):
    from robotraffic.localization.fixes import range_jacobian

    return range_jacobian(p, np.asarray(lms, float))


@pytest.mark.parametrize("kernel", KERNELS)
def test_fleet_sigma_across_after_two_sections_equals_step_by_step_jacobians(kernel):
    """The whole pipeline on a hand-made log: A→B (30 m, east), a 90° turn, B→C (20 m, north)."""
    from helpers import doc

    from robotraffic.localization.fleet import FleetErrorLog
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario

    k_l, k_r = 1e-4, 3e-4
    sc = parse_scenario(doc([("A", 0, 0, "dock"), ("B", 30, 0), ("C", 30, 20, "dock")],
                            [{"from": "A", "to": "B"}, {"from": "B", "to": "C"}], demand=[{"from": "A", "to": "C"}],
                            robot={"odometry_noise": {"k_left": k_l, "k_right": k_r}}))
    net = RoadNetwork(sc)
    arc = {(net.node_ids[net.tail[a]], net.node_ids[net.head[a]]): a for a in range(net.n_arcs)}
    log = FleetErrorLog()
    log(0, arc["A", "B"], 0.0, 30.0)
    log(0, arc["B", "C"], 31.5, 51.5)
    stats = fleet_position_errors(sc, net, log, np.random.default_rng(0), kernel=kernel)
    rows = {r[1]: r for r in stats.rows}
    kw = dict(wheel_base=0.5, k_left=k_l, k_right=k_r)
    p0 = np.diag([0.02**2, 0.02**2, math.radians(0.5) ** 2])
    at_b = jacobian_straight(p0, 0.0, 30.0, **kw)
    at_c = jacobian_straight(turn_covariance(at_b, math.pi / 2, **kw), math.pi / 2, 20.0, **kw)
    assert rows["B"][4] == pytest.approx(math.sqrt(at_b[1, 1]), rel=REL)  # across east-bound: y
    assert rows["C"][4] == pytest.approx(math.sqrt(at_c[0, 0]), rel=REL)  # across north-bound: x
    assert rows["B-C"][4] == rows["C"][4] and rows["A-B"][4] == rows["B"][4]  # no fix: σ grows along a pass
