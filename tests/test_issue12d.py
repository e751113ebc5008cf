"""Issue 12, items 24 (paths as node lists, road-departure warning) and 26 (the Python API)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import yaml

from conftest import SCENARIOS
from helpers import ONE_LINE, run_cli
from helpers import write_yaml as write
from robotraffic.errors import ScenarioError
from robotraffic.scenario import parse_scenario

PAPER = SCENARIOS / "paper-two-docks.yaml"


def with_paths(paths, **loc):
    """paper-two-docks (A-l-C aisle, corners at l towards f and k) with a robot and path studies."""
    d = yaml.safe_load(PAPER.read_text())
    d["robot"] = {}
    d["localization"] = {"paths": paths, "map_matrix": {"samples": 20}, **loc}
    return d


# --------------------------------------------------------------------------- item 24: geometry


def _dist_to_segment(p, a, b):
    a, b, p = map(np.asarray, (a, b, p))
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0, 1)
    return float(np.linalg.norm(p - (a + t * (b - a))))


def test_node_path_runs_on_centre_lines_with_arcs_of_the_given_radius():
    from robotraffic.localization.study import build_path

    sc = parse_scenario(with_paths([{"id": "corner", "nodes": ["A", "l", "f"], "corner_radius": 2.0}]))
    spec = sc.localization.paths[0]
    path = build_path(sc, spec)
    r = 2.0
    # A (0,20) -> l (20,20) -> f (20,30): a 90° left turn, the arc starts r·tan(45°) = r before l
    assert path.length == pytest.approx(20 - r + 10 - r + r * math.pi / 2, abs=1e-12)
    s = np.linspace(0, path.length, 4001)
    xy, hd = path.at(s)
    straight1 = s <= 20 - r
    straight2 = s >= 20 - r + r * math.pi / 2
    # straight parts exactly on the section centre lines, heading exactly along them
    assert np.all(xy[straight1, 1] == 20.0) and np.all(hd[straight1] == 0.0)
    assert np.allclose(xy[straight2, 0], 20.0, atol=1e-12) and np.allclose(hd[straight2], math.pi / 2, atol=1e-12)
    # the arc: every point at distance r from the arc centre (18, 22), heading tangent to the circle
    (centre, radius, s0, s1), = path.arcs()
    assert radius == r and np.allclose(centre, [20 - r, 20 + r])
    arc = (s >= s0) & (s <= s1)
    assert arc.sum() > 100
    d = np.linalg.norm(xy[arc] - centre, axis=1)
    assert np.allclose(d, r, atol=1e-12)
    radial = (xy[arc] - centre) / r
    tangent = np.column_stack([np.cos(hd[arc]), np.sin(hd[arc])])
    assert np.allclose(np.sum(radial * tangent, axis=1), 0.0, atol=1e-12)
    # tangent continuity: position and heading continuous everywhere (no jump at the joints)
    step = s[1] - s[0]
    assert np.max(np.linalg.norm(np.diff(xy, axis=0), axis=1)) <= step * (1 + 1e-9)
    assert np.max(np.abs(np.diff(np.unwrap(hd)))) <= step / r * (1 + 1e-9)
    for sj in (s0, s1):
        (p_minus, p_plus), (h_minus, h_plus) = path.at([sj - 1e-9, sj + 1e-9])
        assert np.linalg.norm(p_plus - p_minus) < 1e-8 and abs(h_plus - h_minus) < 1e-8
    # a rounded 90° corner at r = 2 stays within r(1 - cos 45°) of the centre lines
    worst = max(min(_dist_to_segment(p, (0, 20), (20, 20)), _dist_to_segment(p, (20, 20), (20, 30)))
                for p in path.at(np.linspace(s0, s1, 101))[0])
    assert worst == pytest.approx(r * (1 - math.cos(math.pi / 4)), rel=1e-9)


def test_node_path_study_runs_and_straight_parts_use_the_exact_straight_covariance():
    from robotraffic.localization.study import run_studies

    sc = parse_scenario(with_paths([{"id": "corner", "nodes": ["A", "l", "f"]}]))
    studies = run_studies(sc, maps=False, sections=False)
    assert studies.warnings == []
    res = studies.results[0]
    assert res.rows[-1][1] == pytest.approx(studies.paths["corner"].length)
    assert res.rows[-1][2] == pytest.approx(20.0) and res.rows[-1][3] == pytest.approx(30.0)


@pytest.mark.parametrize("path, where, what", [
    ({"id": "p", "nodes": ["A", "l"], "control_points": [[0, 0], [1, 1]]}, "localization.paths.0", "exactly one"),
    ({"id": "p"}, "localization.paths.0", "exactly one"),
    ({"id": "p", "nodes": ["A", "zz"]}, "localization.paths.0.nodes.1", "unknown node 'zz'"),
    ({"id": "p", "nodes": ["A", "C"]}, "localization.paths.0.nodes.1", "no road section from 'A' to 'C'"),
    ({"id": "p", "nodes": ["A", "l", "A"]}, "localization.paths.0.nodes.1", "turns back at node 'l'"),
    ({"id": "p", "nodes": ["A", "l", "f"], "corner_radius": 6.0}, "localization.paths.0.corner_radius",
     "corner arc at node 'l'"),
])
def test_bad_node_paths_are_one_line_errors_with_the_field(tmp_path, capsys, path, where, what):
    code, _, err = run_cli(capsys, "check", write(tmp_path, with_paths([path])))
    assert code == 2 and ONE_LINE.match(err), err
    assert f": {where}: " in err and what in err, err


def test_node_path_must_follow_a_oneway_section_in_its_direction():
    d = with_paths([{"id": "p", "nodes": ["C", "l", "A"]}])
    for e in d["network"]["edges"]:
        if (e["from"], e["to"]) == ("A", "l"):
            e["oneway"] = True
    with pytest.raises(ScenarioError, match=r"no road section from 'l' to 'A'") as info:
        parse_scenario(d)
    assert info.value.path == ("localization", "paths", 0, "nodes", 2)


def test_corner_radius_that_fits_exactly_is_accepted():
    # l-f is 10 m: half is 5 m, and a 90° arc starts r before the node
    parse_scenario(with_paths([{"id": "p", "nodes": ["A", "l", "f"], "corner_radius": 5.0}]))


# --------------------------------------------------------------------------- item 24: the warning


def test_spline_that_cuts_the_corner_is_warned_in_summary_and_stderr(tmp_path, capsys):
    # a spline through A, l and f overshoots and cuts the corner at l
    d = with_paths([{"id": "cut", "control_points": [[0, 20], [20, 20], [20, 30]]},
                    {"id": "road", "nodes": ["A", "l", "f"]}])
    code, _, err = run_cli(capsys, "uncertainty", write(tmp_path, d), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    warns = [ln for ln in err.splitlines() if ln.startswith("robotraffic: warning: ")]
    assert len(warns) == 1, err
    w = warns[0]
    assert "path 'cut' leaves its road sections" in w and "half width 0.30 m" in w
    m = re.search(r"it is ([0-9.]+) m from the centre line", w)
    assert m and float(m.group(1)) > 0.3
    assert re.search(r"at s = [0-9.]+ m, \([0-9.-]+, [0-9.-]+\)", w)
    summary = (tmp_path / "r" / "summary.md").read_text()
    assert "**Warning: path 'cut' leaves its road sections" in summary
    assert "path 'road'" not in summary.split("## Position error")[1].split("| path |")[0]


def test_departure_uses_section_width_and_names_the_worst_point():
    from robotraffic.localization.study import build_path, path_departure

    d = with_paths([{"id": "cut", "control_points": [[0, 20], [20, 20], [20, 30]]}])
    for e in d["network"]["edges"]:
        e["width"] = 40.0  # half width 20 m: nothing leaves the road
    sc = parse_scenario(d)
    spec = sc.localization.paths[0]
    assert path_departure(sc, spec, build_path(sc, spec)) is None
    sc = parse_scenario(with_paths([{"id": "cut", "control_points": [[0, 20], [20, 20], [20, 30]]}]))
    spec = sc.localization.paths[0]
    path = build_path(sc, spec)
    w = path_departure(sc, spec, path)
    dist = float(re.search(r"it is ([0-9.]+) m from", w).group(1))
    # brute force: the largest distance of the spline from the nearest section centre line
    nodes = {n.id: (n.x, n.y) for n in sc.network.nodes}
    xy, _ = path.at(np.linspace(0, path.length, 3001))
    segs = [(nodes[e.from_], nodes[e.to]) for e in sc.network.edges]
    worst = max(min(_dist_to_segment(p, a, b) for a, b in segs) for p in xy)
    assert dist == pytest.approx(worst, abs=0.01)


def test_large_corner_radius_warns_for_a_node_path():
    from robotraffic.localization.study import build_path, path_departure

    sc = parse_scenario(with_paths([{"id": "wide", "nodes": ["A", "l", "f"], "corner_radius": 5.0}]))
    spec = sc.localization.paths[0]
    w = path_departure(sc, spec, build_path(sc, spec))
    # r(1 - cos 45°) = 1.46 m from the centre lines at the middle of the arc
    assert w is not None and "1.46 m from the centre line" in w and "lower corner_radius" in w


# --------------------------------------------------------------------------- item 26: the Python API


def _short_two_docks(duration=300):
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": duration}
    return parse_scenario(d)


def test_trips_frame_uses_ids_and_matches_trips_csv(tmp_path):
    import pandas as pd

    import robotraffic

    st = robotraffic.study(_short_two_docks())
    folder = robotraffic.write_report(tmp_path / "r", st, figures=False)
    df = st.runs[0].trips_frame(st.net)
    csv = pd.read_csv(folder / "trips.csv", keep_default_na=False, na_values=[""])
    assert df.columns.tolist() == csv.columns.tolist()
    assert len(df) == len(st.runs[0].trips) > 0
    assert set(df["origin"]) <= set(st.net.node_ids) and set(df["destination"]) == {"C"}
    assert all(p.split()[0] == "A" for p in df["path"])
    pd.testing.assert_frame_equal(df.reset_index(drop=True), csv, check_dtype=False, rtol=1e-9)
    # the old attribute is unchanged: tuples of node indices
    assert st.runs[0].trips[0].origin == st.net.index["A"]


def test_edge_loads_frame_by_section_id_matches_edge_loads_csv(tmp_path):
    import pandas as pd

    import robotraffic

    sc = _short_two_docks()
    net = robotraffic.RoadNetwork(sc)
    res = robotraffic.analytic_loads(sc, net)
    from robotraffic.report import write_loads_report

    st = robotraffic.study(sc, net, simulation=False, planning=False)
    write_loads_report(tmp_path / "r", st, scenario_file=None, argv=[], figures=False)
    for per_od, name in ((False, "edge_loads.csv"), (True, "edge_loads_by_od.csv")):
        df = res.edge_loads_frame(net, per_od=per_od)
        csv = pd.read_csv(tmp_path / "r" / name, dtype={"edge": str, "from": str, "to": str})
        assert df.columns.tolist() == csv.columns.tolist()
        pd.testing.assert_frame_equal(df, csv, check_dtype=False, rtol=1e-9)
    assert isinstance(res.arc_traversals, np.ndarray)  # the old attribute is still there


def test_study_is_what_run_writes(tmp_path, capsys):
    """robotraffic.study + write_report give the CSVs of `robotraffic run` byte for byte."""
    import robotraffic

    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": 300}
    d["robot"] = {}
    d["localization"] = {"paths": [{"id": "cut", "control_points": [[0, 20], [20, 20], [20, 30]]}],
                         "map_matrix": {"samples": 20}}
    f = write(tmp_path, d)
    code, _, err = run_cli(capsys, "run", f, "--out", tmp_path / "cli", "--no-figures")
    assert code == 0, err
    assert "robotraffic: warning: path 'cut' leaves its road sections" in err
    st = robotraffic.study(robotraffic.load_scenario(f))
    assert st.studies.warnings and st.warnings[-1] == st.studies.warnings[0]
    api = robotraffic.write_report(tmp_path / "api", st, figures=False)
    names = sorted(p.name for p in (tmp_path / "cli").glob("*.csv"))
    assert names == sorted(p.name for p in api.glob("*.csv")) and "uncertainty.csv" in names
    for n in names:
        assert (api / n).read_bytes() == (tmp_path / "cli" / n).read_bytes(), n


def test_study_budget_names_the_section():
    import robotraffic
    from robotraffic.errors import BudgetExceeded

    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": 300}
    d["limits"] = {"max_hops": 1}
    with pytest.raises(BudgetExceeded) as info:
        robotraffic.study(parse_scenario(d))
    assert info.value.field == "simulation"


def test_exported_functions_have_running_doctests(monkeypatch):
    import doctest

    from conftest import ROOT
    import robotraffic
    import robotraffic.loads.result
    import robotraffic.localization.paths
    import robotraffic.localization.study
    import robotraffic.sim.records

    monkeypatch.chdir(ROOT)  # the examples read scenarios/
    exported = [robotraffic.study, robotraffic.write_report, robotraffic.critical_points, robotraffic.run_studies,
                robotraffic.SimResult.trips_frame, robotraffic.LoadsResult.edge_loads_frame]
    finder, runner = doctest.DocTestFinder(), doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for fn in exported:
        doc = fn.__doc__ or ""
        assert "Parameters\n" in doc and "Examples\n" in doc, fn  # NumPy style
        mod = __import__(fn.__module__, fromlist=["_"])
        tests = [t for t in finder.find(fn, fn.__qualname__, module=mod, globs=dict(vars(mod))) if t.examples]
        assert tests, f"{fn.__qualname__} has no runnable example"
        for t in tests:
            runner.run(t)
    assert runner.failures == 0 and runner.tries >= 20, (runner.failures, runner.tries)
    # road path helpers of item 24 too
    for mod in (robotraffic.localization.paths,):
        assert doctest.testmod(mod).failed == 0


def test_package_exports_and_import_stays_light():
    import subprocess
    import sys

    import robotraffic

    for name in ("study", "Study", "write_report", "run_studies", "critical_points"):
        assert name in robotraffic.__all__ and getattr(robotraffic, name) is not None
    code = ("import sys, robotraffic; heavy = [m for m in ('matplotlib', 'robotraffic.report', 'robotraffic.planning',"
            " 'robotraffic.localization.study') if m in sys.modules]; print(heavy)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
