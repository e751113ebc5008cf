"""Defects a stranger found on layouts of their own (2026-12-23, late): saturated place statistics,
fleet sizes that cannot keep up, robots piling up at places without a capacity, empty trip figures."""

from __future__ import annotations

import csv
import math

from helpers import doc, run_cli
from helpers import write_yaml as write

WARMUP = 300.0
DURATION = 1500.0


def _line(rate: float, waypoint_capacity: int | None = None) -> dict:
    """Dock A → waypoint w → dock B, one lane one way each (10 m at 1 m/s: 10 s a section); Poisson
    trips A → B at ``rate`` (open mode: a robot appears at A and leaves at B)."""
    w = {"id": "w", "x": 10, "y": 0, "kind": "waypoint"}
    if waypoint_capacity is not None:
        w["capacity"] = waypoint_capacity
    d = doc([("A", 0, 0, "dock"), ("B", 20, 0, "dock")],
            [{"from": "A", "to": "w", "oneway": True}, {"from": "w", "to": "B", "oneway": True}],
            demand=[{"from": "A", "to": "B"}])
    d["network"]["nodes"].insert(1, w)
    d["simulation"] = {"mode": "open", "arrival_rate": rate, "duration": DURATION, "warmup": WARMUP,
                       "record": ["hops"], "speed": 1.0}
    d["limits"] = {"max_waiting": 100_000}
    return d


def _rows(path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_place_statistics_count_entries_after_the_warm_up_whose_wait_began_before(tmp_path, capsys):
    """At saturation the robots entering a section after the warm-up have queued since before it ended;
    occupancy.csv counted only the entries whose wait began after it, so the saturated section read
    0 passes/h and 0 s of wait. Oracle: hops.csv, an independent record of every section entry (a hop
    starts when the robot leaves u, i.e. enters the section)."""
    d = _line(0.5)  # 0.5 trips/s into a section that serves one robot per 10 s: ρ = 5
    code, _, err = run_cli(capsys, "run", write(tmp_path, d), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    hours = (DURATION - WARMUP) / 3600.0
    hops = _rows(tmp_path / "r" / "hops.csv")
    occ = {(r["element_type"], r["element"]): r for r in _rows(tmp_path / "r" / "occupancy.csv")}
    for sec, (u, x) in {"A-w": ("A", "w"), "w-B": ("w", "B")}.items():
        entries = sum(1 for h in hops if h["from"] == u and h["to"] == x and float(h["t_start"]) >= WARMUP)
        assert entries > 50  # a saturated section keeps serving: about (1500 − 300) / 10 = 120 entries
        row = occ[("section_direction", f"{sec}:forward")]
        assert float(row["throughput_per_hour"]) * hours == _approx(entries), (sec, row, entries)
    # the wait to enter A-w: the queue at the origin grows by ~0.4 robots a second, so the robots entering
    # after the warm-up have waited hundreds of seconds (the old count: 0)
    assert float(occ[("section_direction", "A-w:forward")]["mean_wait"]) > 100.0


def _approx(v: float):
    import pytest

    return pytest.approx(v, abs=1e-6)


def test_a_waypoint_without_capacity_where_robots_pile_up_is_named(tmp_path, capsys):
    """w feeds a section slower than the one into it? No: here both sections take 10 s, so the queue
    forms at A. Make w-B slower (a speed limit), and robots pile up at w, a node without a capacity:
    the model holds any number of robots there, which the summary and stderr now say."""
    d = _line(0.08)
    d["network"]["edges"][1]["speed_limit"] = 0.5  # w-B: 20 s a robot, A-w 10 s: w collects the difference
    code, _, err = run_cli(capsys, "run", write(tmp_path, d), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    occ = {(r["element_type"], r["element"]): r for r in _rows(tmp_path / "r" / "occupancy.csv")}
    present = float(occ[("node", "w")]["busy_fraction"])  # nodes without a capacity: mean robots present
    assert present >= 1.0
    assert "robots queued at places without a capacity" in err and "w (waypoint)" in err
    summary = (tmp_path / "r" / "summary.md").read_text()
    assert "Robots queued at places without a capacity" in summary
    # with capacity 1 the waypoint no longer piles up and nothing is said
    d = _line(0.08, waypoint_capacity=1)
    d["network"]["edges"][1]["speed_limit"] = 0.5
    code, _, err = run_cli(capsys, "run", write(tmp_path, d, "c.yaml"), "--out", tmp_path / "c", "--no-figures")
    assert code == 0, err
    assert "places without a capacity" not in err


def test_no_completed_trip_gives_dashes_not_nan(tmp_path, capsys):
    """A run in which no trip that appeared after the warm-up completed printed ``nan s`` for the trip time
    and waits: now a dash and a sentence saying why."""
    d = _line(0.5)
    d["simulation"].update(duration=400.0, warmup=390.0)  # trips of the last 10 s cannot finish (20 s a trip)
    code, _, err = run_cli(capsys, "run", write(tmp_path, d), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    summary = (tmp_path / "r" / "summary.md").read_text()
    assert "nan" not in summary.split("## Simulation")[1].split("###")[0]
    assert "| mean trip time | — s |" in summary and "No trip that appeared after the warm-up completed" in summary


def test_fleet_size_says_when_a_fleet_cannot_keep_up(tmp_path, capsys):
    """fleet-size said nothing when a fleet served a fraction of the tasks that arrived (sweep marked it
    'saturated'): fleet_size.csv now has served_share = tasks served / tasks offered after the warm-up,
    the summary and stderr warn below 90 %. Oracle: sweep.csv's own counts."""
    d = doc([("A", 0, 0, "dock"), ("B", 5, 0, "dock")], [{"from": "A", "to": "B"}],
            demand=[{"from": "A", "to": "B"}, {"from": "B", "to": "A"}])
    # 5 s a traversal, one lane each way (0.2 robots/s a direction): one robot, with an empty trip before
    # half of its tasks and its dwell, serves well under 0.1 tasks/s; ten serve them all
    d["simulation"] = {"mode": "fleet", "arrival_rate": 0.1, "duration": 3600.0, "warmup": 300.0,
                       "fleet": {"robots": 1, "start": ["A"]}}
    code, _, err = run_cli(capsys, "fleet-size", write(tmp_path, d), "--robots", "1,10", "--replications", "2",
                           "--out", tmp_path / "f", "--no-figures")
    assert code == 0, err
    table = {int(r["robots"]): r for r in _rows(tmp_path / "f" / "fleet_size.csv")}
    runs = _rows(tmp_path / "f" / "sweep.csv")
    for n, row in table.items():
        mine = [r for r in runs if int(float(r["simulation.fleet.robots"])) == n]
        served = sum(float(r["tasks_served"]) for r in mine) / len(mine)
        offered = sum(float(r["tasks_offered"]) for r in mine) / len(mine)
        assert math.isclose(float(row["served_share"]), served / offered, rel_tol=1e-9)
    assert float(table[1]["served_share"]) < 0.9 <= float(table[10]["served_share"])
    assert "1 robots: the fleet served" in err and "10 robots: the fleet served" not in err
    summary = (tmp_path / "f" / "summary.md").read_text()
    assert "the fleet does not keep up with the tasks offered at 1 robots" in summary


def _factory() -> dict:
    """Two docks joined through two crossings by a long straight aisle with no landmark: the error grows
    along it, so the speed-limit study caps it."""
    d = doc([("A", 0, 0, "dock"), ("c1", 30, 0), ("c2", 60, 0), ("B", 90, 0, "dock")],
            [{"from": "A", "to": "c1", "width": 0.6}, {"from": "c1", "to": "c2", "width": 0.6},
             {"from": "c2", "to": "B", "width": 0.6}],
            demand=[{"from": "A", "to": "B"}, {"from": "B", "to": "A"}])
    d["network"]["landmarks"] = [{"id": "L1", "x": 0, "y": 2}, {"id": "L2", "x": 90, "y": 2}]
    d["simulation"] = {"mode": "open", "arrival_rate": 0.01, "duration": 1200.0, "warmup": 0.0}
    return d


def test_run_with_an_overlay_names_it_and_the_overlay_it_writes_keeps_its_caps(tmp_path, capsys):
    """``run --overlay`` did not say an overlay was applied, and its own speed_limits_overlay.yaml held only
    the caps still binding on the capped network: applied to the original scenario it dropped the others."""
    import yaml

    from conftest import ROOT

    path = tmp_path / "factory.yaml"  # a stranger's layout (14 nodes, two paths studied), 2 h shortened to 20 min
    d = yaml.safe_load((ROOT / "tests" / "data" / "stranger-factory.yaml").read_text())
    d["simulation"].update(duration=1200, warmup=200)
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    code, _, err = run_cli(capsys, "run", path, "--out", tmp_path / "a", "--no-figures")
    assert code == 0, err
    first = yaml.safe_load((tmp_path / "a" / "speed_limits_overlay.yaml").read_text())["speed_limits"]
    assert first, "the long aisle should need a cap"
    code, _, err = run_cli(capsys, "run", path, "--overlay", tmp_path / "a" / "speed_limits_overlay.yaml",
                           "--out", tmp_path / "b", "--no-figures")
    assert code == 0, err
    second = yaml.safe_load((tmp_path / "b" / "speed_limits_overlay.yaml").read_text())["speed_limits"]
    for sid, v in first.items():
        assert second[sid] <= v  # kept (or lowered by the new study)
    summary = (tmp_path / "b" / "summary.md").read_text()
    assert "**Speed-limit overlay applied:**" in summary and f"{len(first)} cap(s)" in summary
    assert "Speed-limit overlay applied" not in (tmp_path / "a" / "summary.md").read_text()
    # the report keeps a copy of what it applied (it may be read from the folder it replaces), and every cap of
    # the overlay it writes names the rule that set it (stranger 2: two rules, contradictory without it)
    assert yaml.safe_load((tmp_path / "b" / "applied_overlay.yaml").read_text())["speed_limits"] == first
    for text in ((tmp_path / d / "speed_limits_overlay.yaml").read_text() for d in ("a", "b")):
        caps = [ln for ln in text.splitlines() if ln.startswith("  ")]
        assert caps and all(("# tolerance:" in ln) or ("# corridor:" in ln) or ("# applied:" in ln) for ln in caps)
    (tmp_path / "empty.yaml").write_text("")
    code, _, err = run_cli(capsys, "run", path, "--overlay", tmp_path / "empty.yaml", "--out", tmp_path / "c")
    assert code == 2 and "the file is empty; an overlay is a mapping" in err, err


def test_graphml_export_names_what_a_layout_cannot_hold(tmp_path, capsys):
    d = _factory()
    d["network"]["obstacles"] = [[[40, 5], [50, 5], [50, 8], [40, 8]]]
    code, _, err = run_cli(capsys, "export", write(tmp_path, d), "--to", "graphml", "--out", tmp_path / "n.graphml")
    assert code == 0, err
    assert "the demand (2 pair(s)) is not part of a layout" in err
    assert "1 obstacles are not part of a GraphML layout" in err and "2 landmarks are not part of a GraphML" in err
    # the LIF export says the same (one home for the words)
    code, _, err = run_cli(capsys, "export", write(tmp_path, d), "--to", "lif", "--out", tmp_path / "n.json")
    assert code == 0 and "2 landmarks are not part of a LIF layout" in err


def test_sweep_warnings_keep_integer_keys_integers(tmp_path, capsys):
    """``simulation.fleet.robots=4.0`` in the warnings: a summary row taken with iloc is upcast to float."""
    d = doc([("A", 0, 0, "dock"), ("B", 5, 0, "dock")], [{"from": "A", "to": "B"}],
            demand=[{"from": "A", "to": "B"}, {"from": "B", "to": "A"}])
    d["simulation"] = {"mode": "fleet", "arrival_rate": 0.2, "duration": 1200.0, "warmup": 0.0,
                       "fleet": {"robots": 1, "start": ["A"]}}
    code, _, err = run_cli(capsys, "sweep", write(tmp_path, d), "--set", "simulation.fleet.robots=1,2",
                           "--out", tmp_path / "s", "--no-figures")
    assert code == 0, err
    assert "simulation.fleet.robots=1)" in err and "robots=1.0" not in err


def test_an_all_zero_error_figure_says_so_without_a_python_warning(tmp_path, recwarn):
    from robotraffic.report.congestion_figures import congestion_error

    rows = [{"arrival_rate": 0.05, "model": m, "mae": 0.0, "noise": 0.0}
            for m in ("paper", "shortest", "congestion", "congestion (measured q)")]
    congestion_error(tmp_path / "e.png", rows, "t")
    assert (tmp_path / "e.png").stat().st_size > 0
    assert not [w for w in recwarn if "No artists with labels" in str(w.message)]


def _with_path(**path) -> dict:
    d = _factory()
    d["localization"] = {"paths": [{"id": "p", **path}]}
    return d


def test_a_spline_of_one_repeated_point_is_bad_input_not_an_internal_error(tmp_path, capsys):
    """Stranger 2: ``control_points: [[0, 8], [0, 8]]`` passed check and crashed the study (a spline of order 0)."""
    path = write(tmp_path, _with_path(control_points=[[0, 8], [0, 8], [0, 8]]))
    code, _, err = run_cli(capsys, "check", path)
    assert code == 2 and "localization.paths.0.control_points" in err and "two distinct" in err, err
    assert err.count("\n") == 1 and "Traceback" not in err
    ok = write(tmp_path, _with_path(control_points=[[0, 8], [0, 8], [10, 8]]), "ok.yaml")  # a repeat, then on
    assert run_cli(capsys, "check", ok)[0] == 0


def test_a_map_matrix_cell_too_small_is_refused_before_any_work(tmp_path, capsys):
    """Stranger 2: ``map_matrix.cell: 0.0001`` ran 20 s, then died allocating 56 GiB. The trajectories are
    densified to half a cell and the hall is gridded at the cell: both counted against limits.max_map_points."""
    d = _with_path(control_points=[[0, 0], [30, 0], [60, 0]])
    d["localization"]["map_matrix"] = {"cell": 0.0001, "samples": 500}
    code, _, err = run_cli(capsys, "uncertainty", write(tmp_path, d), "--out", tmp_path / "u")
    assert code == 2 and "localization.map_matrix.cell" in err and "use a larger cell" in err, err
    assert not (tmp_path / "u").exists() and "localization: localization" not in err
    # check says so too, and run refuses before any work (verifier: check said valid, run worked 4 s first)
    code, out, err = run_cli(capsys, "check", write(tmp_path, d))
    assert code == 2 and "localization.map_matrix.cell" in err and "valid scenario" not in out, (out, err)
    code, out, err = run_cli(capsys, "run", write(tmp_path, d), "--out", tmp_path / "r")
    assert code == 2 and "localization.map_matrix.cell" in err and "simulation work" not in out, (out, err)


def test_triggered_fixes_come_no_faster_than_the_sensor_period():
    """Stranger 2: with ``trigger: true`` and σ across at the tolerance with one landmark in view, a range update
    was taken at every 0.05 m sample (20 Hz for a 1 s sensor). Oracle: consecutive measurements (fixes or
    failed tries) at least v·T apart, whatever the tolerance."""
    import numpy as np

    from robotraffic.localization.paths import PathStudy, PlannedPath
    from robotraffic.scenario import RobotConfig

    robot = RobotConfig()
    lms = np.array([[0.0, 2.0], [40.0, 2.0]])  # far apart: after a while only one is in reach
    st = PathStudy(PlannedPath([[0.0, 0.0], [20.0, 0.0], [40.0, 0.0]]), robot, lms, [], name="p")
    speed, period = 1.0, robot.range_sensor.period
    res = st.run(speed, period, tolerance=1e-6, trigger=True)  # a tolerance no fix can meet: try at every chance
    measured = [r[1] for r in res.rows if r[9] in ("fix", "no-fix")]
    assert len(measured) >= 10
    gaps = np.diff(measured)
    assert gaps.min() >= speed * period - 1e-9, gaps.min()


def test_candidate_landmark_sites_stay_out_of_the_driving_corridors():
    """Stranger 2: grid sites 0.25 m off the centre line of 1.2 m-wide aisles were chosen. Oracle: every site's
    distance to every section, by brute force over points along it, at least the section's half width (0.5 m
    where it has none)."""
    import numpy as np

    from robotraffic.network import RoadNetwork
    from robotraffic.planning import candidate_sites
    from robotraffic.scenario import parse_scenario

    d = _factory()
    d["network"]["edges"][1]["width"] = 1.2
    del d["network"]["edges"][2]["width"]  # c2-B: no width, 0.5 m clearance
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    sites = candidate_sites(sc, net, ["grid", "crossings"], 1.0)  # rows y = −1, 0, 1 around the line y = 0
    assert len(sites) > 100
    for sec in net.sections:
        u, v = net.xy[sec.u], net.xy[sec.v]
        along = u + np.linspace(0, 1, 2001)[:, None] * (v - u)
        dist = np.min(np.linalg.norm(sites[:, None, :] - along[None, :, :], axis=2), axis=1)
        need = sec.width / 2 if sec.width else 0.5
        assert dist.min() >= need - 1e-3, (sec.id, dist.min())
    # the row on the line is gone between the docks; the rows 1 m off are kept, except within 0.6 m of c1-c2
    on_line = np.isclose(sites[:, 1], 0.0)
    assert not np.any(on_line & (sites[:, 0] >= 0) & (sites[:, 0] <= 90))
    assert np.isclose(sites[:, 1], 1.0).sum() >= 90


def test_opentcs_lengths_negative_or_shorter_than_the_points_are_said(tmp_path, capsys):
    """Stranger 2: ``length="-5"`` silently became the straight distance, ``length="5"`` mm on a 5 m path was
    taken as 5 mm. A negative length is bad input; one shorter than the straight distance is replaced by it,
    with a warning."""
    from conftest import ROOT

    src = (ROOT / "tests" / "data" / "opentcs-small.xml").read_text()
    first = 'name="P1 --- P2" sourcePoint="P1" destinationPoint="P2" length="5000"'
    assert first in src
    bad = tmp_path / "neg.xml"
    bad.write_text(src.replace(first, first.replace('length="5000"', 'length="-5"')))
    code, _, err = run_cli(capsys, "convert", bad, "--from", "opentcs", "--out", tmp_path / "n.yaml")
    assert code == 2 and "path.0.length" in err and "-5 mm" in err and not (tmp_path / "n.yaml").exists(), err
    short = tmp_path / "short.xml"
    short.write_text(src.replace(first, first.replace('length="5000"', 'length="5"')))
    code, _, err = run_cli(capsys, "convert", short, "--from", "opentcs", "--out", tmp_path / "s.yaml")
    assert code == 0 and "shorter than the straight distance" in err and "0.005 m < 5 m" in err, err
    import yaml

    edges = yaml.safe_load((tmp_path / "s.yaml").read_text())["network"]["edges"]
    e = next(e for e in edges if {e["from"], e["to"]} == {"P1", "P2"})
    assert e.get("length", 5.0) == 5.0  # the straight distance (P1 (0, 0), P2 (5, 0))


def test_check_notes_obstacles_on_the_road_and_landmarks_inside_them(tmp_path, capsys):
    """Stranger 2: a rack over a crossing and its sections, a self-crossing outline and a landmark inside a rack
    all passed check without a word. Oracle: the geometry by hand (the rack spans x 25-35, the line y = 0)."""
    d = _factory()
    d["network"]["obstacles"] = [[[25, -2], [35, -2], [35, 2], [25, 2]],  # over c1 (30, 0) and both its sections
                                 [[50, 5], [60, 10], [60, 5], [50, 10]]]  # a bow tie, off the road
    d["network"]["landmarks"].append({"id": "Lin", "x": 30, "y": 1.5})  # inside the first rack
    code, out, err = run_cli(capsys, "check", write(tmp_path, d))
    assert code == 0, err
    assert "road sections run through an obstacle: A-c1, c1-c2" in out
    assert "nodes lie inside an obstacle: c1" in out
    assert "landmarks lie inside an obstacle, where its walls hide them from every robot: Lin" in out
    assert "obstacle outlines cross themselves: obstacles.1" in out
    d["network"]["obstacles"] = [[[25, 1], [35, 1], [35, 2], [25, 2]]]  # beside the road: nothing to say
    d["network"]["landmarks"].pop()
    code, out, _ = run_cli(capsys, "check", write(tmp_path, d, "ok.yaml"))
    assert code == 0 and "obstacle" not in out.split("network:")[1].split("\n", 1)[1].split("demand")[0]


def test_a_key_given_twice_is_bad_input(tmp_path, capsys):
    """Stranger 2: ``paths:`` given twice under ``localization:`` — YAML keeps the last silently."""
    text = ("name: t\nnetwork:\n  nodes:\n    - {id: A, x: 0, y: 0, kind: dock}\n    - {id: B, x: 10, y: 0, kind: dock}\n"
            "  edges:\n    - {from: A, to: B}\nlocalization:\n  paths:\n    - {id: p, nodes: [A, B]}\n"
            "  paths:\n    - {id: q, nodes: [B, A]}\n")
    (tmp_path / "d.yaml").write_text(text)
    code, _, err = run_cli(capsys, "check", tmp_path / "d.yaml")
    assert code == 2 and "localization.paths: key 'paths' given twice (again at line 11)" in err, err
    (tmp_path / "n.yaml").write_text(text.replace("    - {id: B, x: 10", "    - {id: B, id: C, x: 10"))  # line 5
    code, _, err = run_cli(capsys, "check", tmp_path / "n.yaml")
    assert code == 2 and "network.nodes.1.id: key 'id' given twice" in err, err


def test_convert_names_the_right_node_of_an_id_clash_and_a_missing_csv(tmp_path, capsys):
    """Stranger 2: 'R 1' then 'R_1' said "node id 'R_1' becomes 'R_1' …" (the second is unchanged; the first
    became it); a missing nodes CSV asked for the sections CSV instead of saying it is missing."""
    import json

    doc = {"metaInformation": {"projectIdentification": "x", "creator": "t", "exportTimestamp": "2026-01-01T00:00:00Z",
                               "lifVersion": "1.0.0"},
           "layouts": [{"layoutId": "L", "nodes": [
               {"nodeId": "R 1", "nodePosition": {"x": 0, "y": 0}, "vehicleTypeNodeProperties": []},
               {"nodeId": "R_1", "nodePosition": {"x": 5, "y": 0}, "vehicleTypeNodeProperties": []}],
               "edges": [], "stations": []}]}
    (tmp_path / "l.json").write_text(json.dumps(doc))
    code, _, err = run_cli(capsys, "convert", tmp_path / "l.json", "--from", "lif", "--out", tmp_path / "l.yaml")
    assert code == 2 and "node id 'R_1' is what node 'R 1' becomes without whitespace" in err, err
    code, _, err = run_cli(capsys, "convert", tmp_path / "nodes.csv", "--out", tmp_path / "c.yaml")
    assert code == 2 and err.strip().endswith("nodes.csv: no such file"), err
