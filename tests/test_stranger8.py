"""Defects found by stranger-testers (2026-12-24, second session) and leftovers of the earlier rounds."""

from __future__ import annotations

import csv
import os

import pytest
import yaml

from helpers import run_cli

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = os.path.join(ROOT, "scenarios", "paper-four-docks.yaml")

GRAPHML = """<?xml version='1.0' encoding='utf-8'?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
  <key id="x" for="node" attr.name="x" attr.type="double"/>
  <key id="y" for="node" attr.name="y" attr.type="double"/>
  <key id="k" for="node" attr.name="kind" attr.type="string"/>
  <graph edgedefault="undirected">
    <node id="A"><data key="x">0</data><data key="y">0</data><data key="k">dock</data></node>
    <node id="m"><data key="x">10</data><data key="y">0</data></node>
    <node id="B"><data key="x">20</data><data key="y">0</data><data key="k">dock</data></node>
    <node id="n"><data key="x">10</data><data key="y">8</data></node>
    <edge source="m" target="B"/>
    <edge source="n" target="B"/>
    <edge source="A" target="m"/>
    <edge source="A" target="n"/>
  </graph>
</graphml>
"""


def test_a_graphml_layout_keeps_the_order_of_its_sections(tmp_path, capsys):
    # networkx lists a node's edges together (A-m, A-n, m-B, n-B): the file's order is m-B, n-B, A-m, A-n
    src = tmp_path / "hall.graphml"
    src.write_text(GRAPHML)
    code, _, se = run_cli(capsys, "convert", src, "--out", tmp_path / "hall.yaml")
    assert code == 0, se
    edges = yaml.safe_load((tmp_path / "hall.yaml").read_text())["network"]["edges"]
    assert [(e["from"], e["to"]) for e in edges] == [("m", "B"), ("n", "B"), ("A", "m"), ("A", "n")]


def test_export_then_convert_gives_the_same_tables(tmp_path, capsys):
    # the paper's workspace lists its sections in no node order; exported to GraphML and read back, the loads
    # tables were the same numbers in another row order
    code, _, se = run_cli(capsys, "export", PAPER, "--to", "graphml", "--out", tmp_path / "p.graphml")
    assert code == 0, se
    code, _, se = run_cli(capsys, "convert", tmp_path / "p.graphml", "--out", tmp_path / "p.yaml")
    assert code == 0, se
    back = yaml.safe_load((tmp_path / "p.yaml").read_text())
    one = yaml.safe_load(open(PAPER))
    assert [(e["from"], e["to"]) for e in back["network"]["edges"]] == \
        [(e["from"], e["to"]) for e in one["network"]["edges"]]
    (tmp_path / "p.yaml").write_text(yaml.safe_dump({**one, "network": back["network"]}, sort_keys=False))
    for name, scen in (("a", PAPER), ("b", tmp_path / "p.yaml")):
        code, _, se = run_cli(capsys, "loads", scen, "--out", tmp_path / name, "--no-figures")
        assert code == 0, se
    assert (tmp_path / "a" / "edge_loads.csv").read_text() == (tmp_path / "b" / "edge_loads.csv").read_text()


SLOWING = os.path.join(ROOT, "scenarios", "paper-slowing-down.yaml")


def test_fix_points_say_which_landmarks_and_how_good_the_fix_was(tmp_path, capsys, caplog):
    import csv
    import math

    code, _, se = run_cli(capsys, "uncertainty", SLOWING, "--out", tmp_path / "u")
    assert code == 0, se
    # matplotlib's "Ignoring fixed x limits to fulfill fixed data aspect" (a logging warning) reached the
    # user's terminal
    assert se.strip() == "", se
    assert not [r for r in caplog.records if r.levelno >= 30], [r.getMessage() for r in caplog.records]
    doc = yaml.safe_load(open(SLOWING))
    where = {m["id"]: (m["x"], m["y"]) for m in doc["network"]["landmarks"]}
    fixes = list(csv.DictReader(open(tmp_path / "u" / "fix_points.csv")))
    rows = list(csv.DictReader(open(tmp_path / "u" / "uncertainty.csv")))
    assert fixes and list(fixes[0]) == ["path", "s", "x", "y", "landmarks", "angle", "sigma_across_before",
                                        "sigma_across_after"]
    for f in fixes:
        ids = f["landmarks"].split()
        assert 1 <= len(ids) <= 2 and all(i in where for i in ids)
        x, y = float(f["x"]), float(f["y"])
        if len(ids) == 2:  # the angle between the two lines of sight, by hand
            (ax, ay), (bx, by) = where[ids[0]], where[ids[1]]
            a1, a2 = math.atan2(ay - y, ax - x), math.atan2(by - y, bx - x)
            d = abs(math.degrees(a1 - a2)) % 360
            assert float(f["angle"]) == pytest.approx(min(d, 360 - d), abs=1e-6)
        # σ across before and after: the uncertainty.csv rows of the same place (predict, then fix)
        at = [r for r in rows if r["path"] == f["path"] and abs(float(r["s"]) - float(f["s"])) < 1e-9]
        assert float(f["sigma_across_before"]) == pytest.approx(float(next(r for r in at if r["event"] == "predict")
                                                                      ["sigma_across"]), rel=1e-9, abs=1e-15)
        assert float(f["sigma_across_after"]) == pytest.approx(float(next(r for r in at if r["event"] == "fix")
                                                                     ["sigma_across"]), rel=1e-9, abs=1e-15)
        assert float(f["sigma_across_after"]) <= float(f["sigma_across_before"]) + 1e-12


TWO = os.path.join(ROOT, "scenarios", "paper-two-docks.yaml")


def test_a_folder_that_is_no_report_is_not_emptied(tmp_path, capsys):
    # `--out` on a folder of the user's deleted everything in it
    keep = tmp_path / "precious"
    (keep / "sub").mkdir(parents=True)
    (keep / "notes.txt").write_text("mine")
    (keep / "sub" / "data.csv").write_text("a,b\n")
    code, so, se = run_cli(capsys, "loads", TWO, "--out", keep, "--no-figures")
    assert code == 2 and se.count("\n") == 1 and "--out" in se and "no earlier report" in se, se
    assert (keep / "notes.txt").read_text() == "mine" and (keep / "sub" / "data.csv").exists()
    # an empty folder and an earlier report are fine (the report replaces the latter)
    (tmp_path / "empty").mkdir()
    for out in (tmp_path / "empty", tmp_path / "empty"):
        code, _, se = run_cli(capsys, "loads", TWO, "--out", out, "--no-figures")
        assert code == 0, se
    from robotraffic.report.folder import atomic_folder

    with pytest.raises(FileExistsError):  # the Python API is guarded too
        with atomic_folder(keep):
            pass
    assert (keep / "notes.txt").exists()


def test_too_many_replications_are_refused_before_any_work(tmp_path, capsys):
    # a billion replications filled 20 GB with the sweep's task list before the first run
    cases = [("run", TWO, "--replications", "100000000"),
             ("sweep", TWO, "--set", "simulation.arrival_rate=0.02,0.05", "--replications", "6000"),
             ("sweep", TWO, "--set", "simulation.arrival_rate=0.02,0.05", "--target-halfwidth", "1",
              "--max-replications", "6000")]
    for args in cases:
        code, _, se = run_cli(capsys, *args, "--out", tmp_path / "r")
        assert code == 2 and se.count("\n") == 1 and "limits.max_runs=10,000" in se, (args, se)
        assert not (tmp_path / "r").exists()
    doc = yaml.safe_load(open(TWO))
    doc["limits"] = {"max_runs": 4}
    doc["simulation"] = {"duration": 600.0, "arrival_rate": 0.02}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    sweep = ("sweep", tmp_path / "s.yaml", "--set", "simulation.arrival_rate=0.02,0.05", "--out", tmp_path / "r")
    code, _, se = run_cli(capsys, *sweep, "--replications", "3")
    assert code == 2 and "2 points × 3 replications = 6 runs > limits.max_runs=4" in se, se
    code, _, se = run_cli(capsys, *sweep, "--replications", "2")
    assert code == 0, se


def test_too_long_a_duration_names_the_duration(tmp_path, capsys):
    doc = yaml.safe_load(open(TWO))
    doc["simulation"] = {"duration": 1e12, "arrival_rate": 0.05}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "run", tmp_path / "s.yaml", "--out", tmp_path / "r")
    assert code == 2 and "simulation.arrival_rate × simulation.duration:" in se and "limits.max_hops" in se, se


CROSSDOCK = os.path.join(ROOT, "tests", "data", "crossdock.yaml")


def _crossdock(**simulation) -> dict:
    doc = yaml.safe_load(open(CROSSDOCK))
    doc["simulation"].update(simulation)
    return doc


def test_a_model_only_saturation_is_not_called_the_networks(tmp_path, capsys):
    # at 0.08 trips/s the fixed point saturates while the simulation delivers 99 %: the sweep said
    # "saturated ... the waits there are those of the trips that got through"
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(_crossdock(replications=1)))
    code, _, se = run_cli(capsys, "sweep", tmp_path / "s.yaml", "--set", "simulation.arrival_rate=0.08",
                          "--out", tmp_path / "sw")
    assert code == 0, se
    text = (tmp_path / "sw" / "summary.md").read_text()
    assert "the model failed first, not the network" in text and "got through" not in text, text
    assert "the congestion fixed point saturated, but the simulation delivered the traffic offered" in se, se


def test_a_saturated_fleet_prediction_names_the_offered_rate_and_no_served_one(tmp_path, capsys):
    # 20 robots under hold-and-wait: the fixed point saturated and the summary said the fleet "serves about
    # 0.00621" of the 0.08 tasks/s (a rate from the last, diverging iterate) and "simulate it" in a run report
    doc = _crossdock(mode="fleet", arrival_rate=0.08, fleet={"robots": 20, "start": "spread"},
                     traffic_control="hold-and-wait", replications=1, duration=2400, warmup=600)
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "loads", tmp_path / "s.yaml", "--out", tmp_path / "l", "--no-figures")
    assert code == 0, se
    text = (tmp_path / "l" / "summary.md").read_text()
    if "**saturated**" in text:
        assert "saturated at the 0.08 tasks/s offered" in se, se
        assert "serves about" not in text and "cannot say how many it serves" in text
        assert "busiest utilisation in its last iterate" in text
    from robotraffic.report.congestion_tables import congestion_markdown
    from types import SimpleNamespace

    sat = SimpleNamespace(status="saturated", max_utilisation=3.0, arrival_rate=0.05, iterations=4,
                          saturated=["section direction a->b"], kinds=["trip"], terms={})
    before = congestion_markdown(sat, [], [], None)
    assert "simulate it (`robotraffic run`) to know" in before  # loads: no simulation yet
    after = congestion_markdown(sat, [], [], None, carried=True)
    assert "simulate it" not in after and "the model failed first, not the network" in after


def test_fleet_size_tells_too_few_robots_from_congestion():
    import pandas as pd

    from robotraffic.report.fleet_report import shortfall_reason

    t = pd.DataFrame({"robots": [4, 8, 20, 30, 40], "tasks_per_hour": [62.0, 111.0, 178.9, 162.0, 151.6],
                      "replications": [2] * 5, "halted_runs": [0] * 5})
    assert shortfall_reason(t, 8).startswith("too few robots for the task rate: 20 robots serve 178.9 tasks/h")
    for n in (20, 30, 40):  # before: "too few robots for the task rate" at 40 robots, which serve fewer than 20
        assert shortfall_reason(t, n).startswith("not for want of robots"), n
    rising = t.assign(tasks_per_hour=[62.0, 111.0, 150.0, 170.0, 180.0])
    assert shortfall_reason(rising, 40).startswith("the largest fleet tried")


def test_fleet_size_says_when_no_fleet_serves_the_tasks_and_names_implausible_fleets(tmp_path, capsys):
    doc = _crossdock(mode="fleet", arrival_rate=0.08, fleet={"robots": 8, "start": "spread"}, replications=1,
                     duration=2400, warmup=600)
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    code, so, se = run_cli(capsys, "fleet-size", tmp_path / "s.yaml", "--robots", "4,8", "--out", tmp_path / "f")
    assert code == 0, se
    share = [float(r["served_share"]) for r in csv.DictReader(open(tmp_path / "f" / "fleet_size.csv"))]
    assert max(share) < 0.9, share  # 4 and 8 robots are too few for 0.08 tasks/s on this hall
    assert "no fleet size tried serves the 288.0 tasks/h offered" in so, so
    assert "**No fleet size tried serves the 288.0 tasks/h offered**" in (tmp_path / "f" / "summary.md").read_text()
    code, so, se = run_cli(capsys, "fleet-size", tmp_path / "s.yaml", "--robots", "8,10000", "--out", tmp_path / "g",
                           "--no-figures")
    assert code == 0 and "--robots: 10,000 robots for a network of" in se, se
    assert "**Note: 10,000 robots for a network of" in (tmp_path / "g" / "summary.md").read_text()


def test_set_names_list_items_by_id_and_says_what_a_section_key_is(tmp_path, capsys):
    doc = _crossdock(duration=900, warmup=100, replications=1)
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    s = tmp_path / "s.yaml"
    code, _, se = run_cli(capsys, "sweep", s, "--set", "network.edges.C1-C2.lanes=1,2", "--out", tmp_path / "a",
                          "--no-figures")
    assert code == 0, se  # before: "invalid literal for int() with base 10: 'C1-C2'"
    i = next(j for j, e in enumerate(doc["network"]["edges"]) if (e["from"], e["to"]) == ("C1", "C2"))
    code, _, se = run_cli(capsys, "sweep", s, "--set", f"network.edges.{i}.lanes=1,2", "--out", tmp_path / "b",
                          "--no-figures")
    assert code == 0, se
    body = lambda f: [ln.split(",", 2)[2] for ln in (tmp_path / f / "sweep.csv").read_text().splitlines()[1:]]
    assert body("a") == body("b")  # the id and the index set the same section
    for key, words in (("network.edges.XX.lanes=1", "network.edges has no item with id 'XX'"),
                       ("network.edges.99.lanes=1", "no index 99"),
                       ("simulation=0.1", "simulation is a section of settings, not one value")):
        code, _, se = run_cli(capsys, "sweep", s, "--set", key, "--out", tmp_path / "c")
        assert code == 2 and se.count("\n") == 1 and words in se and "int()" not in se, (key, se)


def test_a_sweep_says_where_its_measured_span_starts(tmp_path, capsys):
    # `--warmup mser5` left no trace but the Reproduce line
    doc = yaml.safe_load(open(TWO))
    doc["simulation"] = {"duration": 3600.0, "arrival_rate": 0.05, "warmup": 120.0}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    base = ("sweep", tmp_path / "s.yaml", "--set", "simulation.arrival_rate=0.02,0.05", "--replications", "2",
            "--no-figures")
    for how in ("fixed", "mser5"):
        code, _, se = run_cli(capsys, *base, "--warmup", how, "--out", tmp_path / how)
        assert code == 0, se
        starts = [float(r["measured_from"]) for r in csv.DictReader(open(tmp_path / how / "sweep.csv"))]
        text = (tmp_path / how / "summary.md").read_text()
        assert len(starts) == 4 and all(s >= 120.0 for s in starts)
        if how == "fixed":
            assert starts == [120.0] * 4 and "Warm-up: the first 120 s of every run are not counted" in text
        else:
            assert "Warm-up: MSER-5 (White 1997)" in text
            assert f"starts at t = {min(starts):.0f}–{max(starts):.0f} s" in text, text


def test_the_summary_shows_whether_the_trips_in_the_system_keep_rising(tmp_path, capsys):
    # a run at its limit (trips in the system 18 -> 60, below the growth test's threshold) read as calm
    doc = yaml.safe_load(open(TWO))
    doc["simulation"] = {"duration": 2000.0, "arrival_rate": 0.1, "warmup": 200.0, "replications": 2}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "run", tmp_path / "s.yaml", "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    trips = list(csv.DictReader(open(tmp_path / "r" / "trips.csv")))
    ends = {int(r["replication"]): float(r["end_time"]) for r in csv.DictReader(open(tmp_path / "r" / "sim_meta.csv"))}

    def count(rep: int, t: float) -> int:  # appeared by t, not arrived by t (trips.csv, by hand)
        return sum(1 for r in trips if int(r["replication"]) == rep and float(r["depart"]) <= t
                   and (r["arrive"] == "" or float(r["arrive"]) > t))

    want = "; ".join(" → ".join(str(count(k, t)) for t in (200.0, (200.0 + ends[k]) / 2, ends[k])) for k in (0, 1))
    row = next(ln for ln in (tmp_path / "r" / "summary.md").read_text().splitlines() if "trips in the system" in ln)
    assert row.endswith(f"| {want} |"), (row, want)


def test_a_landmark_label_moves_off_a_node_label():
    import numpy as np

    from robotraffic.report.landmark_report import LABEL_OFFSETS, _label_offset

    pt = 0.05  # metres per point
    at = np.array([10.0, 10.0])
    default = at + (np.array(LABEL_OFFSETS[0], dtype=float) + [7.0, 4.0]) * pt  # a 2-character label's centre
    assert _label_offset(at, 2, [np.array([0.0, 0.0])], pt) == LABEL_OFFSETS[0]  # nothing near: the usual place
    moved = _label_offset(at, 2, [default], pt)  # a node label right there (the stranger's "P3" over "IN7")
    assert moved != LABEL_OFFSETS[0]
    centre = at + (np.array(moved, dtype=float) + [7.0, 4.0]) * pt
    assert np.hypot(*(centre - default)) > 7 * pt


DATA = os.path.join(ROOT, "tests", "data")


def test_an_opentcs_length_rounded_to_the_millimetre_is_no_unit_slip(tmp_path, capsys):
    # openTCS keeps whole millimetres: a diagonal path of 4716.99 mm is stored 4716 or 4717; 4716 warned
    # "a unit slip?" though it is half a millimetre short, 4000 (a real slip) must still warn
    src = open(os.path.join(DATA, "opentcs-small.xml")).read()
    for length, warned in (("4716", False), ("4000", True)):
        f = tmp_path / f"p{length}.xml"
        f.write_text(src.replace('sourcePoint="P2" destinationPoint="P3" length="4717"',
                                 f'sourcePoint="P2" destinationPoint="P3" length="{length}"'))
        code, _, se = run_cli(capsys, "convert", f, "--out", tmp_path / f"p{length}.yaml")
        assert code == 0, se
        assert ("unit slip" in se) is warned, (length, se)


def test_lif_numbers_and_ids_must_have_their_json_types(tmp_path, capsys):
    import json

    base = json.load(open(os.path.join(DATA, "lif-small.json")))
    cases = []
    d = json.loads(json.dumps(base))
    d["layouts"][0]["nodes"][1]["nodePosition"]["x"] = "5"  # text where the spec has a number: was taken as 5.0
    cases.append((d, "layouts.0.nodes.1.nodePosition.x: must be a number (metres), not '5'"))
    d = json.loads(json.dumps(base))
    old = d["layouts"][0]["nodes"][0]["nodeId"]
    text = json.dumps(d).replace(f'"{old}"', "7")  # an integer id and its references: was "no layout has node 7"
    cases.append((json.loads(text), "layouts.0.nodes.0.nodeId: must be a string, not 7"))
    d = json.loads(json.dumps(base))
    del d["layouts"][0]["nodes"][1]["nodePosition"]["y"]
    cases.append((d, "layouts.0.nodes.1.nodePosition.y: missing (metres)"))  # was "not None"
    for i, (doc, words) in enumerate(cases):
        f = tmp_path / f"l{i}.json"
        f.write_text(json.dumps(doc))
        code, _, se = run_cli(capsys, "convert", f, "--out", tmp_path / f"l{i}.yaml", "--vehicle-type", "acme.tugger")
        assert code == 2 and se.count("\n") == 1 and words in se, (words, se)


def _slowing(**path) -> dict:
    doc = yaml.safe_load(open(SLOWING))
    doc["localization"]["paths"][0].update(path)
    doc["localization"]["map_matrix"] = {"cell": 0.2, "samples": 50}
    return doc


def test_no_landmarks_and_paths_no_speed_helps_are_said(tmp_path, capsys):
    doc = _slowing()
    doc["network"]["landmarks"] = []
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "uncertainty", tmp_path / "s.yaml", "--out", tmp_path / "u", "--no-figures")
    assert code == 0, se
    text = (tmp_path / "u" / "summary.md").read_text()
    assert "**The scenario has no landmarks**" in text  # before: silent, v_max 0.000 in the table
    row = next(ln for ln in text.splitlines() if ln.startswith("| constriction |"))
    assert row.endswith("| none |"), row
    assert "No speed meets the tolerance on 1 path(s): constriction" in text


def test_an_exact_start_records_no_fix_and_a_triggered_path_compares_speeds_under_one_rule(tmp_path, capsys):
    import csv as _csv

    from robotraffic.localization.study import run_studies
    from robotraffic.scenario import parse_scenario

    for trigger in (False, True):
        doc = _slowing(trigger=trigger)
        (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
        code, _, se = run_cli(capsys, "uncertainty", tmp_path / "s.yaml", "--out", tmp_path / f"u{trigger}")
        assert code == 0, se
        fixes = list(_csv.DictReader(open(tmp_path / f"u{trigger}" / "fix_points.csv")))
        # a measurement at a definite start (σ = 0) changes nothing: it was recorded as a fix at s = 0
        assert fixes and all(float(f["sigma_across_before"]) > 0 for f in fixes), fixes[:2]
        st = run_studies(parse_scenario(doc), maps=False)
        slow = st.slow["constriction"]
        res = st.results[0]
        if trigger:  # the slowing-down figure: the full speed by the periodic rule, then half and a quarter
            assert [r.speed for r in slow] == [res.speed, res.speed / 2, res.speed / 4]
            every = res.speed * res.period
            assert [round(f[0], 9) for f in slow[0].fixes] == \
                [round(every * k, 9) for k in range(1, int((st.paths["constriction"].length + 1e-9) // every) + 1)]
            tol = doc["localization"]["tolerance"]["across"]
            assert all(f[4] >= tol - 1e-3 for f in res.fixes)  # triggered: where σ reached the tolerance (0.05 m steps)
        else:
            assert [r.speed for r in slow] == [res.speed / 2, res.speed / 4]


def test_grid_sites_stay_near_the_hall_and_a_negligible_plan_says_so(tmp_path, capsys):
    import numpy as np

    from robotraffic.network import RoadNetwork
    from robotraffic.planning import candidate_sites
    from robotraffic.scenario import parse_scenario

    doc = yaml.safe_load(open(CROSSDOCK))
    sc = parse_scenario(doc)
    net = RoadNetwork(sc)
    sites = candidate_sites(sc, net, ["grid"], 5.0)
    known = np.vstack([net.xy, *(np.asarray(p, dtype=float) for p in doc["network"]["obstacles"]),
                       np.array([[m["x"], m["y"]] for m in doc["network"]["landmarks"]], dtype=float)])
    assert len(sites) and np.all(sites >= known.min(axis=0) - 2.5 - 1e-9) and np.all(sites <= known.max(axis=0) + 2.5 + 1e-9)
    # corridors far wider than the error: the planner's objective is ~1e-17 (it optimised 6e-17 -> 3e-37 and
    # said "the fleet confirms the improvement")
    d = yaml.safe_load(open(os.path.join(ROOT, "scenarios", "paper-constriction.yaml")))
    for e in d["network"]["edges"]:
        e["width"] = 3.0
    (tmp_path / "w.yaml").write_text(yaml.safe_dump(d))
    code, so, se = run_cli(capsys, "plan-landmarks", tmp_path / "w.yaml", "--budget", "1", "--out", tmp_path / "p",
                           "--no-figures")
    assert code == 0, se
    text = (tmp_path / "p" / "summary.md").read_text()
    import re

    before = float(re.search(r"\*\*([0-9.eE+-]+) → ", text).group(1))
    assert (before < 1e-6) == ("**The violation is already negligible before the plan**" in text), (before, text[:400])
    assert before < 1e-6 and "negligible before" in so


def test_check_names_an_unreachable_landmark_and_a_path_through_a_rack(tmp_path, capsys):
    doc = _slowing(control_points=[[0, 0], [10, 4.5], [20, 0]])  # bends into the upper box of the constriction
    doc["network"]["landmarks"].append({"id": "Lfar", "x": 5000.0, "y": -3000.0})
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    code, so, se = run_cli(capsys, "check", tmp_path / "s.yaml")
    assert code == 0, se
    assert "network.landmarks: Lfar (" in so and "no robot ever ranges it" in so, so
    from shapely.geometry import Point, Polygon

    inside = any(Polygon(p).contains(Point(10, 4.5)) for p in doc["network"]["obstacles"])
    assert inside  # the control point itself is in a box: the oracle for the note below
    assert "localization.paths.0: path 'constriction' runs through obstacle" in so, so
    (tmp_path / "t.yaml").write_text(yaml.safe_dump(yaml.safe_load(open(SLOWING))))
    code, so, _ = run_cli(capsys, "check", tmp_path / "t.yaml")
    assert "ranges it" not in so and "runs through obstacle" not in so  # the bundled scenario has neither


def test_the_python_api_says_what_it_takes(tmp_path):
    import robotraffic
    from robotraffic import RoadNetwork, analytic_loads, load_scenario

    net = RoadNetwork(TWO)  # a path is a scenario file (was: 'str' object has no attribute 'network')
    sc = load_scenario(TWO)
    assert net.node_ids == RoadNetwork(sc).node_ids
    with pytest.raises(TypeError, match="analytic_loads takes a Scenario"):
        analytic_loads(net, sc)  # swapped
    with pytest.raises(TypeError, match="RoadNetwork takes a Scenario"):
        RoadNetwork(5)
    with pytest.raises(TypeError, match="net must be a RoadNetwork"):
        robotraffic.study(sc, sc)
    other = RoadNetwork(os.path.join(ROOT, "scenarios", "paper-constriction.yaml"))
    with pytest.raises(ValueError, match="pass the RoadNetwork"):
        analytic_loads(sc, net).edge_loads_frame(other)
    runs = robotraffic.simulate(parse := load_scenario(TWO), RoadNetwork(parse))
    with pytest.raises(ValueError, match="pass the RoadNetwork the replication ran on"):
        runs[0].trips_frame(other)
    # the README's robotraffic.generators.grid_document without importing the submodule first
    assert robotraffic.generators.grid_document(2, 3)["name"]
    for bad in ((0, 0), (-2, 3), (1, 1)):
        with pytest.raises(ValueError, match="a grid needs at least"):
            robotraffic.generators.grid_document(*bad)


def test_switches_take_true_or_false_and_sections_take_settings(tmp_path, capsys):
    for value, words in (("'no'", "must be true or false, not 'no'"), ("1", "must be true or false, not 1")):
        text = open(SLOWING).read().replace("speed: 1.0}", f"speed: 1.0, trigger: {value}}}")
        (tmp_path / "s.yaml").write_text(text)
        code, _, se = run_cli(capsys, "check", tmp_path / "s.yaml")
        assert code == 2 and "localization.paths.0.trigger: " + words in se, se
    text = open(SLOWING).read().replace("tolerance: {across: 0.05}", "tolerance: 0.05")
    (tmp_path / "t.yaml").write_text(text)
    code, _, se = run_cli(capsys, "check", tmp_path / "t.yaml")
    assert code == 2 and "localization.tolerance: must be a mapping of settings" in se and "instance of" not in se, se
    # a layout's 0 / 1 for oneway (a CSV column read as numbers) is still a switch
    (tmp_path / "n.csv").write_text("id,x,y,kind\nA,0,0,dock\nB,10,0,dock\nc,5,5,crossing\n")
    (tmp_path / "e.csv").write_text("from,to,oneway\nA,B,0\nA,c,1\nc,B,1\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "n.csv", tmp_path / "e.csv", "--out", tmp_path / "c.yaml")
    assert code == 0, se
    assert [e.get("oneway") for e in yaml.safe_load((tmp_path / "c.yaml").read_text())["network"]["edges"]] == \
        [False, True, True]


def test_export_checks_its_target_first_and_warns_of_a_misleading_name(tmp_path, capsys):
    code, _, se = run_cli(capsys, "export", TWO, "--to", "lif", "--out", tmp_path / "no" / "dir" / "x.json")
    assert code == 2 and se.count("\n") == 1 and "is not an existing folder" in se, se  # before: 5 warnings first
    code, _, se = run_cli(capsys, "export", TWO, "--to", "graphml", "--out", tmp_path / "g.json")
    assert code == 0 and "give --from graphml when reading it back" in se, se
    code, _, se = run_cli(capsys, "export", TWO, "--to", "graphml", "--out", tmp_path / "g.graphml")
    assert code == 0 and "--from" not in se


def test_a_lif_layout_keeps_its_own_name(tmp_path, capsys):
    import json

    src = os.path.join(DATA, "lif-small.json")
    code, _, se = run_cli(capsys, "convert", src, "--out", tmp_path / "a.yaml", "--vehicle-type", "acme.tugger")
    assert code == 0, se
    name = json.load(open(src))["layouts"][0]["layoutName"]  # "Hall 1"
    assert yaml.safe_load((tmp_path / "a.yaml").read_text())["name"] == name.replace(" ", "_")
    code, _, se = run_cli(capsys, "convert", src, "--out", tmp_path / "b.yaml", "--vehicle-type", "acme.tugger",
                          "--name", "mine")
    assert code == 0 and yaml.safe_load((tmp_path / "b.yaml").read_text())["name"] == "mine"


def test_two_vehicle_types_are_pointed_at_where_the_second_is_named(tmp_path, capsys):
    import json

    d = json.load(open(os.path.join(DATA, "lif-small.json")))
    lay = d["layouts"][0]
    for n in lay["nodes"]:  # one vehicle type on every node, a second only on the last edge
        n["vehicleTypeNodeProperties"] = [p for p in n["vehicleTypeNodeProperties"] if p["vehicleTypeId"] == "acme.tugger"]
    for e in lay["edges"]:
        e["vehicleTypeEdgeProperties"] = [p for p in e["vehicleTypeEdgeProperties"] if p["vehicleTypeId"] == "acme.tugger"]
    last = len(lay["edges"]) - 1
    lay["edges"][last]["vehicleTypeEdgeProperties"].append({**lay["edges"][last]["vehicleTypeEdgeProperties"][0],
                                                            "vehicleTypeId": "acme.forklift"})
    (tmp_path / "l.json").write_text(json.dumps(d))
    code, _, se = run_cli(capsys, "convert", tmp_path / "l.json", "--out", tmp_path / "l.yaml")
    assert code == 2 and f"layouts.0.edges.{last}.vehicleTypeEdgeProperties.1:" in se, se  # was nodes.0


def test_the_unfinished_trips_say_how_many_never_left_their_origin(tmp_path, capsys):
    doc = yaml.safe_load(open(TWO))
    doc["simulation"] = {"duration": 1500.0, "arrival_rate": 0.6, "warmup": 100.0}  # far past what it serves
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "run", tmp_path / "s.yaml", "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    trips = list(csv.DictReader(open(tmp_path / "r" / "trips.csv")))
    left = [t for t in trips if t["arrive"] == ""]
    waiting = [t for t in left if len(t["path"].split()) <= 1]
    assert waiting  # the oracle: trips.csv, by hand
    row = next(ln for ln in (tmp_path / "r" / "summary.md").read_text().splitlines() if ln.startswith("| trips unfinished"))
    assert row == f"| trips unfinished at the end | {len(left)} ({len(waiting)} of them still waiting at their origin) |", row


def test_an_earlier_report_with_the_users_files_in_it_is_not_emptied(tmp_path, capsys):
    import json

    out = tmp_path / "r"
    code, _, se = run_cli(capsys, "loads", TWO, "--out", out, "--no-figures")
    assert code == 0, se
    listed = json.loads((out / "manifest.json").read_text())["files"]
    assert sorted(listed) == sorted(str(p.relative_to(out)) for p in out.rglob("*")
                                    if p.is_file() and p.name != "manifest.json")
    (out / "my_analysis.xlsx").write_text("mine")
    (out / ".DS_Store").write_text("finder")
    code, _, se = run_cli(capsys, "loads", TWO, "--out", out, "--no-figures")
    assert code == 2 and "robotraffic did not write (my_analysis.xlsx)" in se and ".DS_Store" not in se, se
    assert (out / "my_analysis.xlsx").read_text() == "mine"
    (out / "my_analysis.xlsx").unlink()
    code, _, se = run_cli(capsys, "loads", TWO, "--out", out, "--no-figures")  # hidden files go with the folder
    assert code == 0, se
    fake = tmp_path / "fake"  # a manifest that is not robotraffic's
    fake.mkdir()
    (fake / "manifest.json").write_text("{}")
    (fake / "summary.md").write_text("hi")
    (fake / "thesis.docx").write_text("years")
    code, _, se = run_cli(capsys, "loads", TWO, "--out", fake, "--no-figures")
    assert code == 2 and (fake / "thesis.docx").exists(), se


def test_a_graphml_round_trip_keeps_the_scenario_name(tmp_path, capsys):
    code, _, se = run_cli(capsys, "export", TWO, "--to", "graphml", "--out", tmp_path / "any.graphml")
    assert code == 0, se
    code, _, se = run_cli(capsys, "convert", tmp_path / "any.graphml", "--out", tmp_path / "b.yaml")
    assert code == 0, se
    assert yaml.safe_load((tmp_path / "b.yaml").read_text())["name"] == yaml.safe_load(open(TWO))["name"]  # was "any"
    (tmp_path / "plain.graphml").write_text(GRAPHML)  # a GraphML without a name: the file's
    code, _, se = run_cli(capsys, "convert", tmp_path / "plain.graphml", "--out", tmp_path / "c.yaml")
    assert code == 0 and yaml.safe_load((tmp_path / "c.yaml").read_text())["name"] == "plain", se


def test_a_swept_switch_reads_as_the_scenario_writes_it(tmp_path, capsys):
    code, _, se = run_cli(capsys, "sweep", TWO, "--set", "network.edges.0.oneway=true,false", "--replications", "1",
                          "--out", tmp_path / "s", "--no-figures")
    assert code == 0, se
    first = (tmp_path / "s" / "summary.md").read_text().splitlines()[2]
    assert "∈ {false, true}" in first and "True" not in first and "(network.edges.0.oneway: true, false)" in first, first
