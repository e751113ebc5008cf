"""Defects found by a stranger-tester on a machining hall of their own (2026-12-25, tenth session: a two-lane main
aisle, a one-way machine aisle at 0.5 m/s, a single-lane storage bypass used both ways, demand shares 3:2:1)."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

from robotraffic.report.sim_tables import fleet_over_tolerance


def _scenario(across):
    return SimpleNamespace(localization=SimpleNamespace(tolerance=SimpleNamespace(across=across)))


def test_the_fleets_sigma_over_the_tolerance_is_named():
    # the fleet's robots ran to σ across 0.054 m on s2-s3 with a tolerance of 0.05 m, while the summary said every
    # section meets the tolerance (the section studies start from a fix-sized error): pooled rows (type, element,
    # passes, mean σ, max σ, p_violation, ...), column 4 the largest σ across of a pass
    pe = [("section", "s2-s3", 29, 0.0403, 0.0540, 0.0, 0.0), ("section", "c2-n2", 47, 0.0397, 0.0440, 0.0, 0.0),
          ("section", "main4", 44, 0.0429, 0.0501, 0.0, 0.0), ("node", "s2", 30, 0.05, 0.09, 0.0, 0.0),
          ("section", "idle", 0, math.nan, math.nan, math.nan, math.nan)]
    text = fleet_over_tolerance(_scenario(0.05), pe)
    assert "exceeded `localization.tolerance.across` (0.05 m, 1σ) during a pass on 2 section(s): " \
           "s2-s3 (0.0540 m), main4 (0.0501 m)." in text, text
    assert "c2-n2" not in text and "s2 (" not in text  # below the tolerance; a node is no section
    assert fleet_over_tolerance(_scenario(0.06), pe) == ""  # every pass within
    assert fleet_over_tolerance(SimpleNamespace(localization=None), pe) == ""
    assert fleet_over_tolerance(_scenario(0.05), None) == ""
    many = [("section", f"e{i}", 5, 0.1, 0.2 + i / 100, 0.0, 0.0) for i in range(7)]
    assert "on 7 section(s): e6 (0.2600 m), e5" in fleet_over_tolerance(_scenario(0.05), many)
    assert "and 2 more (`position_error.csv`)" in fleet_over_tolerance(_scenario(0.05), many)


def test_set_errors_name_the_file_once_and_the_key_once(tmp_path, capsys):
    import yaml

    from conftest import SCENARIOS
    from helpers import run_cli

    s = SCENARIOS / "paper-four-docks.yaml"
    for arg, line in (
            # an unknown key is wrong whatever its values: the file named, the values not
            ("simulation.arival_rate=0.1,0.2",
             f"{s}: --set simulation.arival_rate: unknown key (did you mean 'arrival_rate'?)"),
            ("simulation.arrival_rate=0,0.1", f"{s}: --set simulation.arrival_rate=0: must be greater than 0"),
            # the path once, then what is wrong
            ("network.edges.XX.lanes=1,2", f"{s}: network.edges.XX.lanes: network.edges has no item with id 'XX'"),
            ("simulation.arrival_rate", f"{s}: --set simulation.arrival_rate: expected KEY=V1,V2,... (no '=')"),
            ("simulation.speed.x=1", f"{s}: simulation.speed.x: simulation.speed is not a mapping, so it has no "
                                     "key 'x'")):
        code, _, se = run_cli(capsys, "sweep", s, "--set", arg, "--out", tmp_path / "x")
        assert code == 2 and se.count("\n") == 1 and line in se, (arg, se)
        assert not (tmp_path / "x").exists()
    # a file with two problems names the second one's field, not only that there is one
    bad = tmp_path / "two.yaml"
    bad.write_text(yaml.safe_dump({"name": "x", "network": {"nodes": [], "edges": []}}))
    code, _, se = run_cli(capsys, "check", bad)
    assert code == 2 and "network.nodes: " in se and "(and 1 more problem: at network.edges)" in se, se


def _paths_scenario(*paths):
    from robotraffic.scenario import parse_scenario

    return parse_scenario({
        "name": "aisle",
        "network": {"nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 10, "y": 0},
                              {"id": "C", "x": 20, "y": 0, "kind": "dock"}],
                    "edges": [{"from": "A", "to": "B", "speed_limit": 0.5}, {"from": "B", "to": "C"}],
                    "landmarks": [{"id": "L1", "x": 5, "y": 3}, {"id": "L2", "x": 15, "y": 3}]},
        "simulation": {"speed": 1.2},
        "robot": {},
        "localization": {"paths": list(paths)}})


def test_a_path_studied_faster_than_its_sections_are_driven_is_named():
    # a stranger studied the machine aisle at 1.5 m/s on sections limited to 0.5 m/s: nothing said so; and a path
    # left at the default 1 m/s was studied where the robots drive 1.2 m/s. A section is driven at
    # min(simulation.speed, speed_limit): A-B at 0.5, B-C at 1.2
    from robotraffic.layout_checks import path_speed_notes

    (fast,) = path_speed_notes(_paths_scenario({"id": "p", "nodes": ["C", "B", "A"], "speed": 1.5}))
    assert fast.startswith("localization.paths.0: path 'p' is studied at 1.5 m/s, faster than the robots drive "
                           "A-B, B-C (down to 0.5 m/s"), fast
    (part,) = path_speed_notes(_paths_scenario({"id": "p", "nodes": ["A", "B", "C"], "speed": 1.0}))
    assert "faster than the robots drive A-B (down to 0.5 m/s" in part  # B-C is driven at 1.2: slower on purpose
    (default,) = path_speed_notes(_paths_scenario({"id": "q", "nodes": ["A", "B", "C"]}))
    assert "studied at the default speed 1 m/s; the robots drive its sections at 0.5, 1.2 m/s" in default, default
    # a speed given at or below every section's: a study on purpose (the paper's slowing down), not named
    assert path_speed_notes(_paths_scenario({"id": "p", "nodes": ["A", "B", "C"], "speed": 0.5})) == []
    assert path_speed_notes(_paths_scenario({"id": "s", "control_points": [[0, 1], [20, 1]], "speed": 3})) == []


def test_a_landmark_inside_a_driving_corridor_is_named(tmp_path, capsys):
    # a stranger's L6 stood 0.67 m from the centre line of a 1.5 m wide aisle (half width 0.75 m): check said nothing
    import yaml

    from helpers import run_cli
    from robotraffic.layout_checks import landmarks_in_corridors
    from robotraffic.scenario import parse_scenario

    doc = {"name": "aisle",
           "network": {"nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 10, "y": 0},
                                 {"id": "C", "x": 10, "y": 10, "kind": "dock"}],
                       "edges": [{"from": "A", "to": "B", "width": 1.5}, {"from": "B", "to": "C"}],
                       "landmarks": [{"id": "L6", "x": 4, "y": 0.67},    # 0.67 m from A-B's centre line: inside
                                     {"id": "L7", "x": 6, "y": -0.8},    # 0.80 m: beside the aisle
                                     {"id": "L8", "x": 10.2, "y": 5},    # 0.2 m from B-C, which has no width
                                     {"id": "L10", "x": 9.4, "y": 5},    # 0.6 m from B-C: beside it
                                     {"id": "L9", "x": 10.5, "y": 0.3}]}}  # past A-B's end: 0.58 m from B
    found = landmarks_in_corridors(parse_scenario(doc).network)
    # without a width, the clearance plan-landmarks keeps its sites at (0.5 m)
    assert [(lm, sec) for lm, sec, _, _ in found] == [("L6", "A-B"), ("L8", "B-C"), ("L9", "A-B")]
    assert math.isclose(found[1][2], 0.2, abs_tol=1e-12) and found[1][3] == 0.5
    found = [f for f in found if f[0] != "L8"]
    assert math.isclose(found[0][2], 0.67, abs_tol=1e-12) and found[0][3] == 0.75
    assert math.isclose(found[1][2], math.hypot(0.5, 0.3), abs_tol=1e-12)
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    code, so, se = run_cli(capsys, "check", path)
    assert code == 0, se
    assert "landmarks stand in a road section's driving corridor: L6 on A-B (0.67 m from its centre line, half " \
           "its width 0.75 m), L8 on B-C (0.20 m from its centre line, which has no width: within 0.5 m of it), " \
           "L9 on A-B (0.58 m" in so + se, so + se
    doc["network"]["landmarks"] = [{"id": "L7", "x": 6, "y": -0.8}]
    path.write_text(yaml.safe_dump(doc))
    code, so, se = run_cli(capsys, "check", path)
    assert code == 0 and "driving corridor" not in so + se


def test_the_sweeps_sigma_figure_draws_the_tolerance(tmp_path, monkeypatch):
    # a stranger's σ-across figure had no line for localization.tolerance.across: nothing to read the points against
    import matplotlib.axes
    import pandas as pd

    from robotraffic.report.sweep_report import _figure

    drawn = []
    real = matplotlib.axes.Axes.axhline
    monkeypatch.setattr(matplotlib.axes.Axes, "axhline",
                        lambda self, y=0, *a, **k: (drawn.append((y, k.get("label"))), real(self, y, *a, **k))[1])
    summary = pd.DataFrame({"simulation.speed": [0.5, 1.0], "sigma_across_max_mean": [0.08, 0.15],
                            "sigma_across_max_ci_low": [0.07, 0.14], "sigma_across_max_ci_high": [0.09, 0.16],
                            "mean_wait_mean": [1.0, 2.0], "mean_wait_ci_low": [0.5, 1.5], "mean_wait_ci_high": [1.5, 2.5]})
    _figure(tmp_path / "s.png", summary, ["simulation.speed"], "sigma_across_max", tolerance=0.05)
    assert drawn == [(0.05, "tolerance across: 0.05 m (localization.tolerance.across)")]
    _figure(tmp_path / "w.png", summary, ["simulation.speed"], "mean_wait", tolerance=0.05)  # not on other metrics
    _figure(tmp_path / "n.png", summary, ["simulation.speed"], "sigma_across_max")  # no localization: no line
    assert len(drawn) == 1 and (tmp_path / "s.png").stat().st_size > 0


def test_run_loads_and_check_take_set(tmp_path, capsys):
    # a stranger had to copy and edit the file to run one other arrival rate: run had no --set (sweep has). The
    # report of a changed scenario must say so: the summary under its title, the manifest's settings
    import json

    import yaml

    from conftest import SCENARIOS
    from helpers import run_cli

    s = SCENARIOS / "paper-four-docks.yaml"
    code, so, se = run_cli(capsys, "run", s, "--set", "simulation.arrival_rate=0.05", "--set",
                           "simulation.duration=2000", "--no-figures", "--out", tmp_path / "r")
    assert code == 0, se
    text = (tmp_path / "r" / "summary.md").read_text()
    assert "**Changed on the command line:** `simulation.arrival_rate` = 0.05 (the file: 0.02); " \
           "`simulation.duration` = 2000 (the file: 144000)." in text, text[:600]
    assert "open mode (arrival rate 0.05 trips/s)" in text and "2000 s simulated each" in text  # it ran so changed
    man = json.loads((tmp_path / "r" / "manifest.json").read_text())
    assert man["settings"] == {"simulation.arrival_rate": 0.05, "simulation.duration": 2000}
    # the same run from a file edited by hand gives the same CSVs (the --set is the edit, nothing else)
    doc = yaml.safe_load(s.read_text())
    doc["simulation"].update(arrival_rate=0.05, duration=2000)
    edited = tmp_path / "edited.yaml"
    edited.write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "run", edited, "--no-figures", "--out", tmp_path / "e")
    assert code == 0, se
    for f in ("node_loads.csv", "edge_loads.csv", "validation.csv", "congestion.csv"):
        assert (tmp_path / "r" / f).read_bytes() == (tmp_path / "e" / f).read_bytes(), f
    assert "settings" not in json.loads((tmp_path / "e" / "manifest.json").read_text())
    # loads: a section's lanes by its id
    code, _, se = run_cli(capsys, "loads", s, "--set", "network.edges.0.lanes=2", "--no-figures",
                          "--out", tmp_path / "l")
    assert code == 0, se
    assert "`network.edges.0.lanes` = 2 (the file: 1)" in (tmp_path / "l" / "summary.md").read_text()
    # check names them; bad values are bad input, and several values are a sweep's
    code, so, _ = run_cli(capsys, "check", s, "--set", "simulation.warmup=100")
    assert code == 0 and "with --set simulation.warmup=100 (the file: 0)" in so, so
    for args, line in (
            (["simulation.arrival_rate=0.1,0.2"], f"{s}: --set simulation.arrival_rate: run takes one value per key "
                                                  "(got 2); `robotraffic sweep` runs several"),
            (["simulation.arrival_rate=-1"], f"{s}: --set simulation.arrival_rate=-1: must be greater than 0"),
            (["simulation.arival_rate=1"], f"{s}: --set simulation.arival_rate: unknown key"),
            # a check across fields names the settings together
            (["simulation.warmup=5000"], f"{s}: simulation.warmup: warmup must be shorter than duration (with --set "
                                         "simulation.warmup=5000, simulation.duration=2000)"),
            (["simulation.duration=2000", "simulation.duration=3000"],
             f"{s}: --set simulation.duration: the key is set by two --set options; give it once")):
        argv = ["run", s, "--no-figures", "--out", tmp_path / "bad"]
        for a in args:
            argv += ["--set", a]
        if args == ["simulation.warmup=5000"]:
            argv += ["--set", "simulation.duration=2000"]
        code, _, se = run_cli(capsys, *argv)
        assert code == 2 and se.count("\n") == 1 and line in se, (args, se)
        assert not (tmp_path / "bad").exists()


def test_the_occupancy_map_draws_a_dock_without_capacity_white_not_idle(tmp_path):
    # a stranger read the docks as idle (the darkest colour, busy 0) where they have no capacity and so no fraction
    import numpy as np
    import pytest

    from conftest import SCENARIOS
    from robotraffic.network import RoadNetwork
    from robotraffic.report.figures import loads_map, loads_map_draft, loads_map_finish
    from robotraffic.scenario import load_scenario

    sc = load_scenario(SCENARIOS / "paper-production.yaml")
    net = RoadNetwork(sc)
    dock = np.array([k == "dock" for k in net.kind])
    node = np.where(dock, np.nan, 0.5)
    draft = loads_map_draft(sc, net)
    loads_map_finish(draft, tmp_path / "o.png", node, np.full(len(net.sections), 0.2), "t", "busy", scale=1.0,
                     no_value="white: no capacity")
    faces = draft["docks"].get_facecolors()
    assert len(faces) == dock.sum() and np.allclose(faces[:, :3], 1.0)  # white
    assert not np.allclose(draft["crossings"].get_facecolors()[:, :3], 1.0)  # the crossings keep their colour
    assert "white: no capacity" in [t.get_text() for t in draft["ax"].get_legend().get_texts()]
    with pytest.raises(ValueError, match="not finite"):  # without no_value a NaN is a bug, not a white marker
        loads_map(tmp_path / "n.png", sc, net, node, np.full(len(net.sections), 0.2), "t")


def test_dock_backlogs_counts_by_hand():
    from robotraffic.sim.records import DOCK_BACKLOG_LEAST, dock_backlogs

    counts = {0: (100, 70, 25),   # 70 % delivered, 25 of the 30 short still at the dock: flagged
              1: (100, 95, 3),    # 95 %: delivered
              2: (100, 70, 10),   # 70 %, but 20 of the 30 short are under way: the network's, not the dock's
              3: (DOCK_BACKLOG_LEAST - 1, 0, DOCK_BACKLOG_LEAST - 1),  # too few trips to judge
              4: (40, 35, 5)}     # 87.5 % with its 5 short all waiting: flagged
    assert dock_backlogs(counts, 0.9) == [(0, 100, 70, 25), (4, 40, 35, 5)]
    assert dock_backlogs(counts, 0.8) == [(0, 100, 70, 25)]


def test_a_dock_whose_queue_grows_is_named_while_the_network_delivers(tmp_path, capsys):
    # a stranger's run at 0.16 trips/s said "the network carried the traffic" while 52 trips queued at one dock,
    # its spur busy 97 % of the time (a 2-hour run: the network-wide share 96 %, the count in the system
    # 22 -> 50 -> 79 just under its 4 sqrt(N) + 5 rule). Here dock D's spur is driven at 0.04 m/s: 5 m take 125 s
    # a pass, and D sends 0.25 x 0.04 = 0.01 trips/s, so its first section's utilisation is 1.25 — no steady
    # state: of its ~114 trips after the warm-up about 91 leave — while A, B and C (rho ~ 0.03) deliver theirs
    import yaml

    from helpers import run_cli
    from robotraffic.report.sim_tables import SERVED_SHARE, offered_served
    from robotraffic.scenario import load_scenario

    doc = {"name": "slow-dock", "seed": 5,
           "network": {"nodes": [{"id": "H", "x": 0, "y": 0},
                                 {"id": "A", "x": -10, "y": 0, "kind": "dock"},
                                 {"id": "B", "x": 10, "y": 0, "kind": "dock"},
                                 {"id": "C", "x": 0, "y": 10, "kind": "dock"},
                                 {"id": "D", "x": 0, "y": -5, "kind": "dock"}],
                       "edges": [{"from": "A", "to": "H", "lanes": 2}, {"from": "B", "to": "H", "lanes": 2},
                                 {"from": "C", "to": "H", "lanes": 2},
                                 {"from": "D", "to": "H", "speed_limit": 0.04}]},
           "demand": [{"from": "A", "to": "B", "share": 1}, {"from": "B", "to": "C", "share": 1},
                      {"from": "C", "to": "A", "share": 1}, {"from": "D", "to": "A", "share": 1}],
           "simulation": {"mode": "open", "arrival_rate": 0.04, "duration": 12000, "warmup": 600,
                          "crossing_time": 0.5}}
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "run", path, "--no-figures", "--out", tmp_path / "r")
    assert code == 0, se
    from robotraffic.network import RoadNetwork
    from robotraffic.sim import simulate

    sc = load_scenario(path)
    res = simulate(sc, RoadNetwork(sc))
    offered, done, _, _ = offered_served(sc, res)
    assert done >= SERVED_SHARE * offered and not res[0].growth()[3]  # the network-wide rules see nothing
    assert "the simulation is saturated at a dock — D: " in se, se
    text = (tmp_path / "r" / "summary.md").read_text()
    assert "**Warning: The simulation is saturated at a dock — D: " in text
    assert "A: " not in text.split("saturated at a dock")[1].split(".**")[0]  # the fast docks are not named


def test_places_outside_the_guarantee_for_one_reason_share_one_sentence():
    # a stranger's check printed "a task destination 'Nk' has capacity 1 and a robot starts there, ..." seven times
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim.control import guarantee_problems

    def doc(n_dest):
        nodes = [{"id": "H", "x": 0, "y": 0}, {"id": "S", "x": -5, "y": 0, "kind": "dock"}]
        nodes += [{"id": f"N{i}", "x": 5, "y": 3 * i, "kind": "dock", "capacity": 1} for i in range(n_dest)]
        edges = [{"from": "S", "to": "H"}] + [{"from": f"N{i}", "to": "H"} for i in range(n_dest)]
        return parse_scenario({"name": "x", "network": {"nodes": nodes, "edges": edges},
                               "demand": [{"from": "S", "to": f"N{i}", "share": 1} for i in range(n_dest)],
                               "simulation": {"mode": "fleet", "fleet": {
                                   "robots": n_dest, "start": [f"N{i}" for i in range(n_dest)]}}})

    many = guarantee_problems(doc(3))
    assert many == ["task destinations 'N0', 'N1' and 'N2' have capacity 1 and a robot starts at each, but no task "
                    "starts from them: those robots may stay idle there while robots bound for them queue; start the "
                    "fleet elsewhere (`simulation.fleet.start`)"], many
    assert guarantee_problems(doc(1)) == [
        "a task destination 'N0' has capacity 1 and a robot starts there, but no task starts from it: that robot may "
        "stay idle there while robots bound for it queue; start the fleet elsewhere (`simulation.fleet.start`)"]


def test_a_target_half_width_is_not_met_by_two_runs_that_agree():
    # a stranger's two runs at 25 robots both served 191 tasks: the interval [208.36, 208.36] "reached" a ±5 target
    # at 2 runs. Two equal values must not end the doubling: a point is judged from TARGET_LEAST replications on
    import pandas as pd

    from robotraffic.report.sweep_report import target_line
    from robotraffic.sweep import TARGET_LEAST, SweepResult, _half_width

    rows = {(0, 0): {"tasks_per_hour": 191.0}, (0, 1): {"tasks_per_hour": 191.0}}
    assert _half_width(rows, 0, 2, "tasks_per_hour") == 0.0  # the interval itself is [x, x]
    assert TARGET_LEAST == 5
    res = SweepResult(runs=pd.DataFrame(), summary=pd.DataFrame(), failures=pd.DataFrame(), timings=pd.DataFrame(),
                      keys=[], target={"metric": "tasks_per_hour", "halfwidth": 5.0, "max_replications": 4,
                                       "missed": [(0, 4, 0.0)]})
    assert "point 0 (± 0 after 4 replications, fewer than the 5 it takes to judge it)" in target_line(res)


def test_the_sweep_doubles_past_two_agreeing_runs(tmp_path):
    # the same through sweep(): deadlocks are 0 in every run of this light hall, so the interval is [0, 0] from
    # the first two runs; the doubling goes on to 8 (>= 5) and then the target is met
    from robotraffic.scenario import load_scenario
    from robotraffic.sweep import sweep

    from conftest import SCENARIOS

    sc = load_scenario(SCENARIOS / "paper-four-docks.yaml")
    res = sweep(sc, {"simulation.duration": [600.0]}, 2, target_halfwidth=1.0, target_metric="deadlocks",
                max_replications=16, congestion=False)
    assert res.summary.iloc[0]["replications"] == 8 and res.target["missed"] == []
    assert set(res.runs["deadlocks"]) == {0}


def test_fleet_mode_critical_points_say_xi_leaves_out_the_empty_trips(tmp_path, capsys):
    # a stranger's busiest section (m1-n1, 157 passes/h) ranked low by xi: 85 % of its passes were empty trips,
    # which xi (the demand's loaded trips) does not count, and no summary said so. The shares are counted here
    # from trips.csv and the scenario's sections, not by the report's code
    import re

    import pandas as pd
    import yaml

    from helpers import run_cli

    doc = yaml.safe_load((Path(__file__).parent / "data" / "hall-hw.yaml").read_text())
    doc["simulation"].update(duration=1500, traffic_control="avoid-deadlocks")
    doc["simulation"]["fleet"]["robots"] = 8
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "run", path, "--no-figures", "--out", tmp_path / "r")
    assert code == 0, se
    trips = pd.read_csv(tmp_path / "r" / "trips.csv")
    trips = trips[trips.depart >= doc["simulation"]["warmup"]]
    sec = {}
    for e in doc["network"]["edges"]:
        sid = e.get("id", f"{e['from']}-{e['to']}")
        sec[(e["from"], e["to"])] = sid
        if not e.get("oneway"):
            sec[(e["to"], e["from"])] = sid
    passes = []
    for kind, p in zip(trips.kind, trips.path):
        nodes = p.split()
        passes += [(sec[(u, v)], kind == "empty") for u, v in zip(nodes, nodes[1:])]
    df = pd.DataFrame(passes, columns=["section", "is_empty"])
    assert df.is_empty.any() and not df.is_empty.all()
    by = df.groupby("section").is_empty.agg(["sum", "size"]).reset_index()
    by = by.sort_values(["sum", "size", "section"], ascending=False)  # ties: the larger id, as the report
    top, e, n = by.iloc[0]["section"], by.iloc[0]["sum"], by.iloc[0]["size"]
    text = (tmp_path / "r" / "summary.md").read_text()
    m = re.search(r"empty trips to each task's origin drove (\d+) % of the section passes of the trips that "
                  r"appeared after the warm-up — (\d+) of the (\d+) on (\S+), the section they drove most", text)
    assert m, text[text.find("## Critical"):][:800]
    assert int(m.group(1)) == round(100 * df.is_empty.mean())
    assert (int(m.group(2)), int(m.group(3)), m.group(4)) == (e, n, top)


def test_a_sweep_point_whose_runs_froze_is_not_called_saturated():
    # a stranger's points whose runs all deadlocked read "simulation (11 % of the tasks served)" in the saturated
    # column and "saturated ... offered more than served" on stderr; their waits (those before the freeze) looked
    # better than the healthy points'
    import pandas as pd

    from robotraffic.report.sweep_report import FROZE_MARK, point_saturation, saturated_points
    from robotraffic.sweep import SweepResult

    def row(point, served, frozen):
        return {"point": point, "replications": 2, "tasks_served_mean": served, "tasks_offered_mean": 100.0,
                "frozen_runs": frozen, "saturated_runs": 0, "growing_mean": 0.0, "simulation.routing": "shortest"}

    summary = pd.DataFrame([row(0, 11.0, 2), row(1, 50.0, 0), row(2, 99.0, 1)])
    res = SweepResult(runs=pd.DataFrame(), summary=summary, failures=pd.DataFrame(), timings=pd.DataFrame(),
                      keys=["simulation.routing"])
    sc = SimpleNamespace(simulation=SimpleNamespace(mode="fleet", routing="shortest",
                                                    fleet=SimpleNamespace(backlog=False)))
    marks = {p: m for p, (_, m) in point_saturation(res, sc).items()}
    assert marks == {0: FROZE_MARK, 1: "simulation (50 % of the tasks served)", 2: ""}
    lines = saturated_points(res, sc)
    assert len(lines) == 1 and lines[0].startswith("point 1 "), lines


CROSSDOCK = Path(__file__).parent / "data" / "crossdock-stranger12.yaml"


def test_the_strangers_crossdock_names_its_saturated_dock_and_the_fleet_sizes_that_help(tmp_path, capsys):
    # the stranger's own file: open mode at 0.16 trips/s for 2 h — the network delivered 96 %, dock S4 79 % with
    # 48 trips queued at the end (its spur busy 97 % of the time), and the summary had said the network carried it
    from helpers import run_cli

    code, _, se = run_cli(capsys, "run", CROSSDOCK, "--set", "simulation.mode=open", "--set",
                          "simulation.arrival_rate=0.16", "--set", "simulation.duration=7200", "--no-figures",
                          "--out", tmp_path / "r")
    assert code == 0, se
    assert "the simulation is saturated at a dock — S4: " in se, se
    assert "so the model failed first, not the network" not in (tmp_path / "r" / "summary.md").read_text()
    # fleet-size: 10 -> 25 robots raised tasks/h (174 -> 233), 40 served no more; "more robots do not help" was
    # said of every size
    code, so, se = run_cli(capsys, "fleet-size", CROSSDOCK, "--robots", "10,25,40", "--replications", "3",
                           "--no-figures", "--out", tmp_path / "f")
    assert code == 0, se
    text = (tmp_path / "f" / "summary.md").read_text()
    assert "— and more robots than 25 do not help (the larger fleets tried served no more)" in text, text[:800]


def test_a_sweep_figure_of_zeros_starts_at_zero(tmp_path, monkeypatch):
    # a stranger's sweep_deadlocks.png drew all-zero data on an axis from -0.04 to 0.04
    import matplotlib.figure
    import pandas as pd

    from robotraffic.report.sweep_report import _figure

    seen = []
    real = matplotlib.figure.Figure.savefig
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig",
                        lambda self, *a, **k: (seen.append(self.axes[0].get_ylim()), real(self, *a, **k))[1])
    summary = pd.DataFrame({"simulation.speed": [0.5, 1.0], "deadlocks_mean": [0.0, 0.0],
                            "deadlocks_ci_low": [0.0, 0.0], "deadlocks_ci_high": [0.0, 0.0]})
    _figure(tmp_path / "d.png", summary, ["simulation.speed"], "deadlocks")
    assert seen == [(0.0, 1.0)]
    _figure(tmp_path / "e.png", summary.assign(deadlocks_mean=[0.0, 2.0], deadlocks_ci_high=[0.0, 3.0]),
            ["simulation.speed"], "deadlocks")
    assert seen[1][1] > 3.0 and seen[1][0] < 0.0  # data that is not all zero: matplotlib's own limits


def test_detours_are_counted_against_the_shortest_way_in_metres(tmp_path, capsys):
    # a stranger found 165 of 576 trips driving more than 1.5 x the shortest way (the worst 4.1 x) at light
    # traffic, said nowhere. Counted here with networkx over the scenario's section lengths
    import re

    import networkx as nx
    import pandas as pd

    from helpers import run_cli
    from robotraffic.scenario import load_scenario

    code, _, se = run_cli(capsys, "run", CROSSDOCK, "--set", "simulation.mode=open", "--set",
                          "simulation.arrival_rate=0.08", "--set", "simulation.duration=2400", "--no-figures",
                          "--out", tmp_path / "r")
    assert code == 0, se
    sc = load_scenario(CROSSDOCK)
    xy = {n.id: (n.x, n.y) for n in sc.network.nodes}
    g = nx.DiGraph()
    for e in sc.network.edges:
        ln = e.length if e.length is not None else math.dist(xy[e.from_], xy[e.to])
        for u, v in [(e.from_, e.to)] + ([] if e.oneway else [(e.to, e.from_)]):
            if not g.has_edge(u, v) or g[u][v]["length"] > ln:
                g.add_edge(u, v, length=ln)
    trips = pd.read_csv(tmp_path / "r" / "trips.csv")
    trips = trips[(trips.depart >= sc.simulation.warmup) & trips.arrive.notna()]
    ratio = [ln / nx.shortest_path_length(g, o, d, weight="length")
             for o, d, ln in zip(trips.origin, trips.destination, trips.length)]
    over = [x for x in ratio if x > 1.5 + 1e-9]
    assert over, "this layout's side aisles send trips round at 0.08 trips/s"
    text = (tmp_path / "r" / "summary.md").read_text()
    m = re.search(r"\*\*Detours:\*\* (\d+) of the (\d+) trips .* drove more than 1.5 × the shortest way between "
                  r"their origin and destination(?:, (\d+) more than 3 ×)?; the longest \S+ → \S+, \d+ m against \d+ m "
                  r"\(([\d.]+) ×", text)
    assert m, text[text.find("## Simulation"):][:3000]
    assert (int(m.group(1)), int(m.group(2))) == (len(over), len(ratio))
    assert int(m.group(3) or 0) == sum(1 for x in over if x > 3.0)
    assert float(m.group(4)) == round(max(ratio), 1 if max(ratio) >= 2 else 2)  # 1.54 x is not "1.5 x"


def test_no_congestion_skips_both_congestion_models(tmp_path, capsys):
    # a stranger's fleet too small for its tasks: congestion 123 s of a 128 s run (the simulation 1.4 s), and no
    # way to skip it
    import csv
    import json

    from conftest import SCENARIOS
    from helpers import run_cli

    s = SCENARIOS / "paper-four-docks.yaml"
    code, _, se = run_cli(capsys, "run", s, "--set", "simulation.arrival_rate=0.1", "--set",
                          "simulation.duration=8000", "--no-congestion", "--no-figures", "--out", tmp_path / "r")
    assert code == 0, se
    folder = tmp_path / "r"
    assert not (folder / "congestion.csv").exists() and not (folder / "congestion_pairs.csv").exists()
    assert "The congestion fixed point was not computed: asked not to (`--no-congestion`" in \
        (folder / "summary.md").read_text()
    rows = list(csv.DictReader(open(folder / "validation.csv")))
    assert rows and all(r["xi_congestion"] == "" and r["xi_congestion_measured"] == "" for r in rows)
    assert all(r["xi_shortest"] != "" for r in rows)  # the shortest-way loads are no congestion model: kept
    assert "congestion" not in json.loads((folder / "manifest.json").read_text())["timings_seconds"]
    code, _, se = run_cli(capsys, "loads", s, "--no-congestion", "--no-figures", "--out", tmp_path / "l")
    assert code == 0 and not (tmp_path / "l" / "congestion.csv").exists(), se


def test_a_fleet_slowed_by_the_overlay_is_not_said_to_lack_robots_alone(tmp_path, capsys):
    # a stranger's run with the speed-limit overlay served 69 tasks/h against 231 without it, and the summary said
    # only "the 25 robots cannot keep up with this arrival rate"
    import yaml

    from helpers import run_cli

    doc = yaml.safe_load(CROSSDOCK.read_text())
    doc["simulation"]["duration"] = 1500
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    ids = [e.get("id", f"{e['from']}-{e['to']}") for e in doc["network"]["edges"]]
    overlay = tmp_path / "caps.yaml"
    overlay.write_text(yaml.safe_dump({"speed_limits": {i: 0.1 for i in ids}}))
    code, _, se = run_cli(capsys, "run", path, "--overlay", overlay, "--no-congestion", "--no-figures",
                          "--out", tmp_path / "r")
    assert code == 0, se
    line = (f"cannot keep up with this arrival rate on the network as the speed-limit overlay caps it (on {len(ids)} "
            "section(s)): a run without `--overlay` shows what the caps cost")
    assert line in se and line in (tmp_path / "r" / "summary.md").read_text(), se


def test_one_setting_named_twice_or_by_an_option_too_is_refused(tmp_path, capsys):
    # a stranger's --set network.edges.K4.lanes=2 --set network.edges.3.lanes=3 (K4 is item 3) ran, the summary
    # naming both with a wrong "file" value; in a sweep the first key's column was ignored. --seed 11 --set seed=12
    # ran seed 11 under a summary saying 12
    from conftest import SCENARIOS
    from helpers import run_cli
    from robotraffic.scenario import load_scenario
    from robotraffic.sweep import canonical_key

    s = SCENARIOS / "paper-four-docks.yaml"
    doc = load_scenario(s).model_dump(by_alias=True, exclude_none=True)
    first = doc["network"]["edges"][0]
    fid = first.get("id") or f"{first['from']}-{first['to']}"
    n = len(doc["network"]["edges"])
    assert canonical_key(doc, f"network.edges.{fid}.lanes") == "network.edges.0.lanes"
    assert canonical_key(doc, "network.edges.-1.lanes") == f"network.edges.{n - 1}.lanes"
    assert canonical_key(doc, "network.edges.nope.lanes") == "network.edges.nope.lanes"  # its error comes later
    for cmd in (["run", s, "--no-figures"], ["sweep", s, "--no-figures"]):
        vals = "2" if cmd[0] == "run" else "1,2"
        code, _, se = run_cli(capsys, *cmd, "--set", f"network.edges.{fid}.lanes={vals}", "--set",
                              f"network.edges.0.lanes={vals}", "--out", tmp_path / "x")
        assert code == 2 and se.count("\n") == 1 and (
            f"{s}: --set network.edges.0.lanes: the same setting as network.edges.{fid}.lanes "
            "(network.edges.0.lanes); give it once") in se, se
    code, _, se = run_cli(capsys, "run", s, "--seed", "3", "--set", "seed=4", "--out", tmp_path / "x")
    assert code == 2 and f"{s}: --seed: --set seed sets it too; give one of them" in se, se
    code, _, se = run_cli(capsys, "run", s, "--replications", "3", "--set", "simulation.replications=2",
                          "--out", tmp_path / "x")
    assert code == 2 and "--replications: --set simulation.replications sets it too" in se, se
    assert not (tmp_path / "x").exists()
    code, so, _ = run_cli(capsys, "check", s, "--set", "simulation.arrival_rate=0.02")  # the file's own value
    assert code == 0 and "--set simulation.arrival_rate=0.02 (as in the file)" in so, so
    for args, line in ((["simulation.arrival_rate"], "--set simulation.arrival_rate: expected KEY=VALUE (no '=')"),
                       (["simulation.arrival_rate=0.1,0.1"], "--set simulation.arrival_rate: loads takes one value "
                                                             "per key (got 2); `robotraffic sweep` runs several")):
        code, _, se = run_cli(capsys, "loads", s, "--set", *args, "--out", tmp_path / "x")
        assert code == 2 and f"{s}: {line}" in se, se


def test_the_sweep_warns_of_growing_queues_as_such():
    # a stranger's point 3 was warned "saturated: the simulation delivered 93 % of the trips offered (offered more
    # than served)" — 93 % is above the 90 % share; what saturated it was its queues growing in 1 of 2 runs
    import pandas as pd

    from robotraffic.report.sweep_report import point_saturation, saturated_points
    from robotraffic.sweep import SweepResult

    summary = pd.DataFrame([{"point": 0, "replications": 2, "tasks_served_mean": 93.0, "tasks_offered_mean": 100.0,
                             "frozen_runs": 0, "saturated_runs": 0, "growing_mean": 0.5,
                             "simulation.arrival_rate": 0.1}])
    res = SweepResult(runs=pd.DataFrame(), summary=summary, failures=pd.DataFrame(), timings=pd.DataFrame(),
                      keys=["simulation.arrival_rate"])
    sc = SimpleNamespace(simulation=SimpleNamespace(mode="open", routing="shortest",
                                                    fleet=SimpleNamespace(backlog=False)))
    assert point_saturation(res, sc)[0][1] == "simulation (queues growing)"
    line = saturated_points(res, sc)[0]
    assert "the queues grew in 1 of its 2 runs" in line and "offered more than served" not in line, line


def test_fleet_size_takes_set_too(tmp_path, capsys):
    # a stranger's `fleet-size --set ...` answered "no such option"
    import json

    from helpers import run_cli

    code, _, se = run_cli(capsys, "fleet-size", CROSSDOCK, "--robots", "4,8", "--replications", "1", "--set",
                          "simulation.duration=1200", "--no-figures", "--out", tmp_path / "f")
    assert code == 0, se
    text = (tmp_path / "f" / "summary.md").read_text()
    assert "**Changed on the command line:** `simulation.duration` = 1200 (the file: 3600)." in text
    assert "1200 s simulated" in text
    assert json.loads((tmp_path / "f" / "manifest.json").read_text())["settings"] == {"simulation.duration": 1200}
    code, _, se = run_cli(capsys, "fleet-size", CROSSDOCK, "--robots", "4,8", "--set", "simulation.fleet.robots=6",
                          "--out", tmp_path / "g")
    assert code == 2 and "--set simulation.fleet.robots: --robots gives the fleet sizes" in se, se


def test_a_target_on_a_constant_column_is_refused(tmp_path, capsys):
    # a stranger's --target-halfwidth with --metric measured_from (the warm-up, the same in every run) was accepted
    from conftest import SCENARIOS
    from helpers import run_cli

    code, _, se = run_cli(capsys, "sweep", SCENARIOS / "paper-four-docks.yaml", "--set", "simulation.arrival_rate=0.02",
                          "--target-halfwidth", "1", "--metric", "measured_from", "--out", tmp_path / "s")
    assert code == 2 and se.count("\n") == 1 and "--metric: measured_from is the second the measured span starts" \
        in se, se
    assert not (tmp_path / "s").exists()


def test_a_set_that_changes_nothing_in_this_mode_says_so(capsys):
    # a stranger's open-mode --set simulation.fleet.robots=6 was accepted without a word
    from conftest import SCENARIOS
    from helpers import run_cli

    code, _, se = run_cli(capsys, "check", SCENARIOS / "paper-four-docks.yaml", "--set", "simulation.fleet.robots=6")
    assert code == 0 and "--set simulation.fleet.robots: open mode has no fleet, so this changes nothing" in se, se
    code, _, se = run_cli(capsys, "check", SCENARIOS / "paper-four-docks.yaml", "--set", "simulation.arrival_rate=0.03")
    assert code == 0 and "changes nothing" not in se, se


def test_the_sweep_names_the_dock_that_did_not_send_out_its_trips(tmp_path, capsys):
    # the stranger's cross-dock at 0.16 trips/s in open mode (its crossdock-open16.yaml: no fleet, no dwell) as a
    # sweep point: S4 saturates while the network delivers 95 %
    import yaml

    from helpers import run_cli

    doc = yaml.safe_load(CROSSDOCK.read_text())
    doc["simulation"].update(mode="open", duration=7200, arrival_rate=0.16)
    for k in ("fleet", "dwell"):
        doc["simulation"].pop(k, None)
    path = tmp_path / "open16.yaml"
    path.write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "sweep", path, "--set", "simulation.arrival_rate=0.16", "--no-figures",
                          "--out", tmp_path / "s")
    assert code == 0, se
    assert "origins that did not send out their trips: S4 (in 1 of 1 runs)" in se, se
    text = (tmp_path / "s" / "summary.md").read_text()
    assert "— origins that did not send out their trips: S4 (in 1 of 1 runs).**" in text, text[:1500]
    # the same from the fleet-mode file with the mode swept to open: each point is judged in its own mode (the base
    # scenario's fleet mode had made it "the simulation delivered the traffic offered")
    code, _, se = run_cli(capsys, "sweep", CROSSDOCK, "--set", "simulation.mode=open", "--set",
                          "simulation.arrival_rate=0.16", "--set", "simulation.duration=7200", "--no-figures",
                          "--out", tmp_path / "m")
    assert code == 0 and "saturated: the queues grew in 1 of its 1 runs" in se, se
    assert "origins that did not send out their trips: S4" in se, se
