"""Defects found by a stranger-tester on a hospital basement of their own (2026-12-24, third session;
fixture tests/data/basement.yaml: single-lane side corridors, a one-way loop, lifts of capacity 2)."""

from __future__ import annotations

import csv
import os

import pytest
import yaml

from helpers import run_cli

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASEMENT = os.path.join(ROOT, "tests", "data", "basement.yaml")


def basement(**simulation) -> dict:
    with open(BASEMENT) as f:
        doc = yaml.safe_load(f)
    doc["simulation"].update(simulation)
    return doc


def write(tmp_path, doc, name="s.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


def rows(path) -> list[dict]:
    with open(path) as f:
        return list(csv.DictReader(f))


def test_fleet_size_counts_a_frozen_run_over_its_whole_shift_and_never_takes_it_for_the_knee(tmp_path, capsys):
    # the stranger's fleet: at 8 robots every run deadlocked within the first 2,900 s of a 14,400 s shift (the
    # lifts' capacity 2 is outside the avoid-deadlocks guarantee); counted up to the halt, 8 robots served
    # 85.8 tasks/h and were "the knee", against 54.7 for 4 robots that ran the whole shift
    doc = basement(mode="fleet", fleet={"robots": 8, "start": "spread"}, dwell=30, arrival_rate=0.03)
    code, so, se = run_cli(capsys, "fleet-size", write(tmp_path, doc), "--robots", "4,8", "--replications", "2",
                           "--out", tmp_path / "fs", "--no-figures")
    assert code == 0, se
    runs = rows(tmp_path / "fs" / "sweep.csv")
    cfg = doc["simulation"]
    shift = cfg["duration"] - cfg["warmup"]
    frozen = [r for r in runs if r["halted"] == "1" and r["halt_reason"] in ("deadlock", "gridlock")]
    assert frozen, "the fixture no longer freezes at 8 robots: the test guards nothing"
    for r in runs:
        # tasks/h: the tasks served after the warm-up over the whole shift for a frozen run (nothing is served
        # after the freeze), as for a run that went to the end
        assert float(r["tasks_per_hour"]) == pytest.approx(3600 * int(r["tasks_served"]) / shift, rel=1e-9)
    table = {int(r["robots"]): r for r in rows(tmp_path / "fs" / "fleet_size.csv")}
    halted = {n for n, r in table.items() if int(r["halted_runs"]) > 0}
    assert 8 in halted and 4 not in halted
    assert "knee at 4 robots" in so
    summary = (tmp_path / "fs" / "summary.md").read_text()
    assert "**Knee: 4 robots**" in summary
    assert "count only what was served before" not in summary + se
    assert "its tasks/h count the whole shift" in summary
    assert "the larger fleets tried (8 robots) froze, so whether more robots would serve more is not known" in se


def test_a_frozen_run_summary_counts_tasks_per_hour_over_the_shift(tmp_path, capsys):
    doc = basement(mode="fleet", fleet={"robots": 8, "start": "spread"}, dwell=30, arrival_rate=0.03,
                   replications=1)
    code, _, se = run_cli(capsys, "run", write(tmp_path, doc), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    summary = (tmp_path / "r" / "summary.md").read_text()
    line = next(x for x in summary.splitlines() if x.startswith("| tasks/h"))
    trips = rows(tmp_path / "r" / "trips.csv")
    cfg = doc["simulation"]
    served = sum(1 for t in trips if t["kind"] == "loaded" and t["arrive"] and float(t["arrive"]) >= cfg["warmup"])
    assert "halted" in summary and "counts its whole shift" in line, line
    assert f"{3600 * served / (cfg['duration'] - cfg['warmup']):.1f} tasks/h" in line


def test_robots_starved_in_a_run_halted_by_saturation_are_reported(tmp_path, capsys):
    # at 0.2 trips/s the basement saturates (halted at t ≈ 11,900 s); a robot bound for LIFT2 had waited at the
    # end of its section since t ≈ 600 s while the robots leaving LIFT2 kept its single lane busy the other way.
    # The starvation line was written only for runs that were not halted: the summary said nothing of it
    doc = basement(arrival_rate=0.2, replications=1)
    code, _, se = run_cli(capsys, "run", write(tmp_path, doc), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    assert "halted by saturation" in se
    line = next(x for x in se.splitlines() if "had not moved for stall_timeout" in x)
    longest = float(line.split("the longest ")[1].split(" s")[0])
    assert longest > 6000  # ten stall_timeouts (600 s by default)
    assert "bound for LIFT2" in line
    assert "had not moved for stall_timeout" in (tmp_path / "r" / "summary.md").read_text()


def test_a_section_shorter_than_the_line_between_its_nodes_is_named(tmp_path, capsys):
    # the simulation timed trips over the 1 m given, the position error followed the nodes 20 m apart, without a
    # word; lengths unrelated to the positions are the loads' weights of abstract graphs, so a note, not an error
    doc = basement()
    edge = next(e for e in doc["network"]["edges"] if (e["from"], e["to"]) == ("M0", "M1"))
    i = doc["network"]["edges"].index(edge)
    edge["length"] = 1
    code, so, se = run_cli(capsys, "check", write(tmp_path, doc))
    assert code == 0
    assert f"network.edges.{i} (M0-M1: 1 m, its nodes 20 m apart): a length shorter than the straight line" in so + se
    for ok in (20 - 0.0004, 25):  # a whole-millimetre layout's rounding; a curve is longer
        edge["length"] = ok
        code, so, se = run_cli(capsys, "check", write(tmp_path, doc))
        assert code == 0 and "shorter than the straight line" not in so + se


def test_sweep_refuses_to_sweep_the_replications_it_sets_itself(tmp_path, capsys):
    code, _, se = run_cli(capsys, "sweep", write(tmp_path, basement()), "--set", "simulation.replications=1,2",
                          "--out", tmp_path / "x")
    assert code == 2 and "simulation.replications: cannot be swept" in se and "--replications" in se
    assert not (tmp_path / "x").exists()


NODES_CSV = "id,x,y,kind\nPHARM,0,-10,dock\nM0,0,0,crossing\nM1,20,0,crossing\nKITCHEN,20,-10,dock\nLIFT,20,10,dock\n"


def test_convert_names_the_columns_and_attributes_it_does_not_read(tmp_path, capsys):
    # a typo'd column dropped every single_lane without a word: the side corridors came back two-way
    (tmp_path / "nodes.csv").write_text(NODES_CSV)
    (tmp_path / "sections.csv").write_text("from,to,singel_lane,speed_limit\nPHARM,M0,1,0.5\nM0,M1,0,\n"
                                           "M1,KITCHEN,1,0.5\nM1,LIFT,0,\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "nodes.csv", tmp_path / "sections.csv",
                          "--out", tmp_path / "d.yaml")
    assert code == 0, se
    assert "sections.csv: column(s) not read, left out of the scenario: singel_lane (did you mean single_lane?)" in se
    assert "singel_lane" in (tmp_path / "d.yaml").read_text().split("network:")[0]  # the file's note says it too
    graphml = (tmp_path / "d.yaml").read_text()
    assert "single_lane" not in graphml.split("network:")[1]
    # GraphML: an unknown edge attribute is named; the results an export writes (xi, busy_fraction, ...) are not
    code, _, se = run_cli(capsys, "export", tmp_path / "d.yaml", "--to", "graphml", "--out", tmp_path / "g.graphml")
    assert code == 0, se
    text = (tmp_path / "g.graphml").read_text().replace('attr.name="single_lane"', 'attr.name="singlelane"')
    (tmp_path / "typo.graphml").write_text(text)
    code, _, se = run_cli(capsys, "convert", tmp_path / "typo.graphml", "--out", tmp_path / "t.yaml")
    assert code == 0 and "edge attribute(s) not read, left out of the scenario: singlelane (did you mean single_lane?)" in se
    rep = tmp_path / "r"
    assert run_cli(capsys, "loads", BASEMENT, "--out", rep, "--no-figures")[0] == 0
    code, _, se = run_cli(capsys, "convert", rep / "network.graphml", "--out", tmp_path / "back.yaml")
    assert code == 0 and "not read" not in se, se


def test_convert_names_the_csv_file_and_line_of_a_bad_row(tmp_path, capsys):
    (tmp_path / "nodes.csv").write_text(NODES_CSV)
    (tmp_path / "sections.csv").write_text("from,to\nPHARM,M0\nM0,M1\nM1,KITCHN\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "nodes.csv", tmp_path / "sections.csv",
                          "--out", tmp_path / "d.yaml")
    assert code == 2 and "Traceback" not in se
    assert "sections.csv: network.edges.2.to: unknown node 'KITCHN'" in se and "(line 4)" in se, se
    # a switch column with 0 / 1 and one bad word: the bad word is named, not the first 1
    (tmp_path / "sections.csv").write_text("from,to,single_lane\nPHARM,M0,1\nM0,M1,0\nM1,KITCHEN,yes\nM1,LIFT,0\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "nodes.csv", tmp_path / "sections.csv",
                          "--out", tmp_path / "d.yaml")
    assert code == 2 and "network.edges.2.single_lane: must be true or false, not 'yes'" in se and "(line 4)" in se, se
    (tmp_path / "sections.csv").write_text("from,to,single_lane\nPHARM,M0,1\nM0,M1,0\nM1,KITCHEN,true\nM1,LIFT,0\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "nodes.csv", tmp_path / "sections.csv",
                          "--out", tmp_path / "d.yaml")
    assert code == 0, se
    edges = yaml.safe_load((tmp_path / "d.yaml").read_text())["network"]["edges"]
    assert [e.get("single_lane", False) for e in edges] == [True, False, True, False]


def test_plan_landmarks_says_when_no_candidate_reaches_the_worst_section(tmp_path, capsys):
    # S1-KITCHEN carried 0.0461 of the 0.0462 objective: the plan placed 2 of 3 landmarks, lowered it to 0.0461
    # and said nothing of why; no corner or crossing site is within the range sensor's 25 m of it
    code, _, se = run_cli(capsys, "plan-landmarks", BASEMENT, "--budget", "3", "--out", tmp_path / "p", "--no-figures")
    assert code == 0, se
    line = next(x for x in se.splitlines() if "no budget lowers it" in x)
    assert "section S1-KITCHEN carries" in line and "within the range sensor's 25 m" in line
    assert "--candidates corners,crossings,grid" in line
    summary = (tmp_path / "p" / "summary.md").read_text()
    assert "**Out of the candidates' reach:**" in summary
    s1 = next(r for r in rows(tmp_path / "p" / "critical_points_after.csv") if r["element"] == "S1")
    assert "near waypoint S1" in s1["recommendation"]  # S1 is a waypoint, not a crossing
    # with grid sites in reach the objective falls by orders of magnitude and nothing is out of reach
    code, so, se = run_cli(capsys, "plan-landmarks", BASEMENT, "--budget", "3", "--candidates",
                           "corners,crossings,grid", "--out", tmp_path / "g", "--no-figures")
    assert code == 0 and "no budget lowers it" not in se
    after = float(so.split("->")[1].split("claimed")[0])
    assert after < 1e-6


def test_plan_landmarks_does_not_call_negligible_what_the_fleet_measures(tmp_path, capsys):
    # without a robot: section the planner's objective is 3e-7 (negligible) while the fleet measured 7.3e-4,
    # and the summary said "already negligible ... the fleet measured 0.000735" and that the planner's ratio was
    # "more than 10 times the fleet's" where it was the fleet's that was larger
    doc = basement()
    del doc["robot"]
    code, so, se = run_cli(capsys, "plan-landmarks", write(tmp_path, doc), "--budget", "3", "--out", tmp_path / "p",
                           "--no-figures")
    assert code == 0, se
    summary = (tmp_path / "p" / "summary.md").read_text()
    before = yaml.safe_load((tmp_path / "p" / "manifest.json").read_text())
    assert before["objective_before"] < 1e-6 <= before["objective_measured_before"]
    assert "already negligible" not in summary and "but the fleet measured" in summary
    assert "not by the fleet's" in so
    claimed = before["objective_after"] / before["objective_before"]
    got = before["objective_measured_after"] / before["objective_measured_before"]
    assert got > 10 * claimed and "the planner claims more than 10 times the improvement the fleet measured" in summary


def test_an_overlay_whose_caps_stay_over_the_tolerance_is_said_on_stderr(tmp_path, capsys):
    # the summary's bold warning had no line on stderr, unlike the others (the stranger's overlay, from a run)
    overlay = tmp_path / "overlay.yaml"
    overlay.write_text("speed_limits:\n  LB-LC: 0.88\n  LD-LA: 0.05\n  M0-M1: 0.35\n  M1-S1: 0.99\n  M2-M3: 0.27\n")
    code, _, se = run_cli(capsys, "run", BASEMENT, "--overlay", overlay, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    summary = (tmp_path / "r" / "summary.md").read_text()
    assert "**Warning: capped sections still over their rule's target in the fleet:** M0-M1 (cap 0.35 m/s" in summary
    assert "warning: capped sections still over their rule's target in the fleet: M0-M1 (cap 0.35 m/s" in se


def test_fix_positions_are_written_to_the_nanometre(tmp_path, capsys):
    # cos(π/2) put a fix at x = 6.123e-17 m on a path along the y axis
    code, _, se = run_cli(capsys, "uncertainty", BASEMENT, "--out", tmp_path / "u", "--no-figures")
    assert code == 0, se
    fixes = rows(tmp_path / "u" / "fix_points.csv")
    assert fixes and all("e-" not in r["x"] and "e-" not in r["y"] for r in fixes)
    assert any(r["x"] == "0" for r in fixes)


def test_validation_labels_do_not_overlap():
    import numpy as np

    from robotraffic.report.figures import _label_offset

    placed: list = []
    frame = (0.0, 0.0, 400.0, 400.0)
    at = np.array([200.0, 60.0])  # four labelled points at one place, as on the stranger's scatter
    boxes = []
    for _ in range(4):
        off = _label_offset(at, 90.0, 10.0, placed, frame)
        boxes.append((at[0] + off[0], at[1] + off[1], at[0] + off[0] + 90.0, at[1] + off[1] + 10.0))
    for i, a in enumerate(boxes):
        assert frame[0] <= a[0] and a[2] <= frame[2] and frame[1] <= a[1] and a[3] <= frame[3]
        for b in boxes[i + 1:]:
            assert min(a[2], b[2]) <= max(a[0], b[0]) or min(a[3], b[3]) <= max(a[1], b[1]), (a, b)


def test_the_summary_explains_a_capacity_dock_with_a_long_wait_and_no_robot_present(tmp_path, capsys):
    # LIFT2 (capacity 2): busy fraction 0 and a mean wait of 2293 s, PHARM (no capacity): 347 robots present and
    # wait 0 — one queue of trips at their origin, shown in two ways; the summary now says which is which
    doc = basement(arrival_rate=0.05, replications=1, duration=3600)
    code, _, se = run_cli(capsys, "run", write(tmp_path, doc), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    summary = (tmp_path / "r" / "summary.md").read_text()
    assert "at a dock with a capacity (LIFT1, LIFT2, LIFT3) it takes the dock together with its first section" in summary


def test_a_single_lane_section_is_held_free_for_a_robot_that_watched_it_long_enough():
    import simpy

    from robotraffic.sim.records import Robot
    from robotraffic.sim.resources import Slot

    env = simpy.Environment()
    lane = Slot(env, "LT-LIFT2", "section", 1)
    lane.fair = (100.0, 5.0)
    out, w = Robot(1, 0), Robot(2, 0)  # a robot leaving the dock; one at the crossing's entry, watching the lane
    w.waiting_on, w.wait_since = [], 0.0
    w.event = env.event()
    env.run(until=50.0)
    assert lane.try_take(out, 1)
    lane.watch(w)
    lane.release(out)  # w has waited 50 s < 100 s: no reservation, the next robot from the dock takes the lane
    assert lane.reserved is None and lane.is_free(1, Robot(3, 0))
    env.run(until=150.0)
    w.waiting_on, w.event = [], env.event()
    assert lane.try_take(out, 1)
    lane.watch(w)
    lane.release(out)  # 150 s: held free for w for 5 s
    assert lane.reserved is w
    assert not lane.is_free(1, Robot(3, 0)) and not lane.is_free(1)  # the dock's robots wait
    assert lane.is_free(0, w)
    env.run(until=156.0)  # w did not come (it may not win its crossing): the reservation lapses
    assert lane.reserved is None and lane.is_free(1, Robot(3, 0))


def test_robots_bound_for_a_lift_behind_a_single_lane_are_no_longer_starved(tmp_path, capsys):
    # at 0.06 trips/s the robots leaving the lifts kept their single lanes busy: 63 robots had not moved for 600 s
    # or more at the end (the longest 5,452 s, bound for LIFT2); at 0.08 72 % of the trips offered were delivered
    # (89 % with turn-taking)
    doc = basement(arrival_rate=0.06, replications=1)
    code, _, se = run_cli(capsys, "run", write(tmp_path, doc), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    assert "had not moved for stall_timeout" not in se and "saturated" not in se.replace("fixed point is saturated", "")
    trips = rows(tmp_path / "r" / "trips.csv")
    late = [t for t in trips if t["destination"] == "LIFT2" and t["arrive"] and float(t["arrive"]) > 10_000]
    assert late  # deliveries to LIFT2 go on to the end of the shift


# ---------------------------------------------------------------- a second stranger: a tugger layout of their own
TUGGER = os.path.join(ROOT, "tests", "data", "tugger.yaml")


def test_convert_and_export_never_replace_the_input_or_a_file_they_did_not_write(tmp_path, capsys):
    # `convert layout.lif.json --out tugger.yaml` replaced the hand-written scenario; `export tugger.yaml --to lif
    # --out tugger.yaml` overwrote the scenario being read
    sc = tmp_path / "tugger.yaml"
    sc.write_text(open(TUGGER).read())
    before = sc.read_bytes()
    code, _, se = run_cli(capsys, "export", sc, "--to", "lif", "--out", sc)
    assert code == 2 and "is the file being read" in se and sc.read_bytes() == before
    lif = tmp_path / "t.lif.json"
    assert run_cli(capsys, "export", sc, "--to", "lif", "--out", lif)[0] == 0
    assert run_cli(capsys, "export", sc, "--to", "lif", "--out", lif)[0] == 0  # its own earlier export: replaced
    code, _, se = run_cli(capsys, "convert", lif, "--out", sc)
    assert code == 2 and "exists and is not a file `robotraffic convert` wrote" in se and "--force" in se
    assert sc.read_bytes() == before
    out = tmp_path / "back.yaml"
    assert run_cli(capsys, "convert", lif, "--out", out)[0] == 0
    assert run_cli(capsys, "convert", lif, "--out", out)[0] == 0  # an earlier conversion: replaced
    mine = tmp_path / "notes.graphml"
    mine.write_text("my notes")
    code, _, se = run_cli(capsys, "export", sc, "--to", "graphml", "--out", mine)
    assert code == 2 and mine.read_text() == "my notes"
    assert run_cli(capsys, "export", sc, "--to", "graphml", "--out", mine, "--force")[0] == 0
    assert mine.read_text() != "my notes"


def test_a_scenario_name_cannot_send_its_report_outside_reports(tmp_path, capsys):
    doc = yaml.safe_load(open(TUGGER))
    for bad in ("../../../ESCAPED", "a/b", ".hidden", "a\\\\b"):
        doc["name"] = bad
        code, _, se = run_cli(capsys, "check", write(tmp_path, doc))
        assert code == 2 and "name: must not contain / or \\ nor start with a dot" in se, (bad, se)
    from robotraffic.interchange._build import scenario_id

    assert scenario_id("Hall 3/North") == "Hall_3_North" and scenario_id("../x") == "_x"


def test_lanes_and_capacities_have_a_bound_the_schema_states(tmp_path, capsys):
    # lanes: 100000000 passed check, then loads ran out of memory ("internal error: SystemError")
    doc = {"network": {"nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 10, "y": 0, "kind": "dock"}],
                       "edges": [{"from": "A", "to": "B", "lanes": 100_000_000}]}, "simulation": {"duration": 100}}
    code, _, se = run_cli(capsys, "check", write(tmp_path, doc))
    assert code == 2 and "network.edges.0.lanes: Input should be less than or equal to 64" in se
    doc["network"]["edges"][0]["lanes"] = 64
    doc["network"]["nodes"][0]["capacity"] = 10**12
    code, _, se = run_cli(capsys, "check", write(tmp_path, doc))
    assert code == 2 and "network.nodes.0.capacity: Input should be less than or equal to 100000" in se


def test_sweep_option_mistakes_are_one_line_errors(tmp_path, capsys):
    sc = write(tmp_path, basement())
    code, _, se = run_cli(capsys, "sweep", sc, "--set", "simulation.arrival_rate=[0.01,0.02]", "--out", tmp_path / "x")
    assert code == 2 and "--set simulation.arrival_rate: '[0.01' is not a value" in se and "internal error" not in se
    code, _, se = run_cli(capsys, "sweep", sc, "--set", "simulation.arrival_rate=0.01", "--scheduler",
                          "tcp://127.0.0.1:1", "--out", tmp_path / "x")
    assert code == 2 and "--scheduler: applies only with --executor dask" in se
    assert not (tmp_path / "x").exists()


def test_the_python_sweep_and_simulate_check_their_arguments():
    import robotraffic
    from robotraffic import RoadNetwork, analytic_loads, load_scenario, simulate, validate

    sc = load_scenario(os.path.join(ROOT, "scenarios", "paper-four-docks.yaml"))
    grid = {"simulation.arrival_rate": [0.02]}
    for kwargs, words in (({"executor": "bogus"}, "executor must be 'local' or 'dask'"),
                          ({"replications": -1}, "replications must be a whole number of at least 1"),
                          ({"replications": 0}, "replications must be a whole number of at least 1"),
                          ({"workers": 0}, "workers must be a whole number of at least 1"),
                          ({"target_halfwidth": -1}, "target_halfwidth must be a positive finite number"),
                          ({"scheduler": "tcp://x:1"}, "scheduler applies only with executor='dask'")):
        with pytest.raises(ValueError, match=words):
            robotraffic.sweep(sc, grid, **{"replications": 1, **kwargs})
    with pytest.raises(TypeError, match="must be a list of values, not str"):
        robotraffic.sweep(sc, {"simulation.arrival_rate": "0.01,0.02"}, 1)
    with pytest.raises(ValueError, match="is empty"):
        robotraffic.sweep(sc, {"simulation.arrival_rate": []}, 1)
    with pytest.raises(ValueError, match="replications must be a whole number"):
        simulate(sc, replications=-1)
    with pytest.raises(TypeError, match="net must be a RoadNetwork, not int"):
        simulate(sc, 5)
    net = RoadNetwork(sc)
    runs = simulate(os.path.join(ROOT, "scenarios", "paper-four-docks.yaml"), net, replications=1)  # a path too
    with pytest.raises(TypeError, match="pass \\[result\\]"):
        validate(sc, net, runs[0], analytic_loads(sc, net))
    res = robotraffic.sweep(os.path.join(ROOT, "scenarios", "paper-four-docks.yaml"), grid, 1)
    assert len(res.runs) == 1


def test_fleet_size_with_larger_fleets_frozen_says_the_knee_may_lie_beyond(tmp_path, capsys):
    # 1 → 15.6, 2 → 29.1, 4 → 53.8 tasks/h (4 with a run that froze): "2 robots: not for want of robots" was wrong
    code, so, se = run_cli(capsys, "fleet-size", TUGGER, "--robots", "1,2,4,8", "--replications", "3",
                           "--out", tmp_path / "f", "--no-figures")
    assert code == 0, se
    table = {int(r["robots"]): r for r in rows(tmp_path / "f" / "fleet_size.csv")}
    frozen = sorted(n for n, r in table.items() if int(r["halted_runs"]) > 0)
    knee = int(so.split("knee at ")[1].split(" robots")[0])
    assert frozen and min(frozen) > knee and all(int(table[n]["halted_runs"]) == 0 for n in table if n <= knee)
    assert "among the sizes that ran without a freeze" in so and "the knee may lie beyond" in so
    assert "not for want of robots" not in se


def test_a_sweep_tells_runs_cleared_by_operator_moves_from_halted_ones(tmp_path, capsys):
    code, _, se = run_cli(capsys, "sweep", TUGGER, "--set", "simulation.on_gridlock=halt,clear", "--set",
                          "simulation.fleet.robots=12", "--replications", "2", "--out", tmp_path / "s", "--no-figures")
    assert code == 0, se
    runs = rows(tmp_path / "s" / "sweep.csv")
    cleared = [r for r in runs if r["simulation.on_gridlock"] == "clear"]
    assert cleared and all(r["halted"] == "0" and int(r["gridlocks"]) > 0 for r in cleared)
    line = next(x for x in se.splitlines() if "simulation.on_gridlock=clear" in x and "gridlocked" in x)
    assert "operator moves cleared it" in line and "halted" not in line


def test_check_names_the_remedy_for_capacity_docks_and_the_rule_table_says_waypoints():
    from robotraffic import load_scenario
    from robotraffic.report.sim_tables import _control_sentence

    assert "the remedy: give those places no capacity" in _control_sentence(load_scenario(TUGGER))


def test_node_loads_frame_is_node_loads_csv(tmp_path, capsys):
    # the API had edge_loads_frame and trips_frame but no node frame
    import pandas as pd

    from robotraffic import RoadNetwork, analytic_loads, load_scenario

    code, _, se = run_cli(capsys, "loads", BASEMENT, "--out", tmp_path / "l", "--no-figures")
    assert code == 0, se
    sc = load_scenario(BASEMENT)
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    for per_od, name in ((False, "node_loads.csv"), (True, "node_loads_by_od.csv")):
        got = res.node_loads_frame(net, per_od=per_od)
        want = pd.read_csv(tmp_path / "l" / name, dtype={"node": str, "origin": str, "destination": str})
        assert got.columns.tolist() == want.columns.tolist()
        pd.testing.assert_frame_equal(got.reset_index(drop=True), want, check_dtype=False, rtol=1e-9)
    with pytest.raises(ValueError, match="pass the RoadNetwork they were computed on"):
        res.node_loads_frame(RoadNetwork(load_scenario(os.path.join(ROOT, "scenarios", "paper-two-docks.yaml"))))


def test_sweeping_a_path_study_says_it_changes_nothing(tmp_path, capsys):
    code, _, se = run_cli(capsys, "sweep", BASEMENT, "--set", "localization.paths.kitchen-corridor.speed=0.5,1",
                          "--replications", "1", "--out", tmp_path / "s", "--no-figures")
    assert code == 0 and "--set localization.paths.kitchen-corridor.speed:" in se and "changes nothing" in se
    runs = rows(tmp_path / "s" / "sweep.csv")
    assert runs[0]["sigma_across_max"] == runs[1]["sigma_across_max"]  # the fleet's figures, unchanged indeed


# ---------------------------------------------------------------- a third stranger: a cold store of their own
def test_the_api_refuses_another_scenarios_network_loads_and_results():
    from robotraffic import RoadNetwork, analytic_loads, load_scenario, simulate, validate

    sc = load_scenario(BASEMENT)
    other = load_scenario(os.path.join(ROOT, "scenarios", "paper-four-docks.yaml"))
    net, onet = RoadNetwork(sc), RoadNetwork(other)
    for call in (lambda: simulate(sc, onet), lambda: analytic_loads(sc, onet)):  # were KeyError deep inside
        with pytest.raises(ValueError, match="is the RoadNetwork of another network .* pass RoadNetwork\\(scenario\\)"):
            call()
    runs = simulate(sc.model_copy(update={"simulation": sc.simulation.model_copy(update={"duration": 900.0})}),
                    net, replications=1)
    res = analytic_loads(sc, net)
    with pytest.raises(ValueError, match="loads are of another network"):  # was a verdict from the wrong loads
        validate(sc, net, runs, analytic_loads(other))
    with pytest.raises(ValueError, match="is the RoadNetwork of another network"):
        validate(other, net, runs, res)
    with pytest.raises(ValueError, match="results are of another network"):
        validate(other, onet, runs, analytic_loads(other))


def test_a_saturated_fixed_point_beside_starved_robots_is_not_called_the_models_failure(tmp_path, capsys):
    # the summary said "the simulation ... delivered the traffic offered ..., so the model failed first, not the
    # network" while 30 robots had not moved for stall_timeout (one for 2,010 s)
    from types import SimpleNamespace

    from robotraffic.report import run_carried
    from robotraffic.report.congestion_tables import SIM_CARRIED, SIM_STARVED, _after_saturation

    doc = basement(arrival_rate=0.06, replications=1)
    code, _, se = run_cli(capsys, "run", write(tmp_path, doc), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    from robotraffic import load_scenario, simulate

    sc = load_scenario(write(tmp_path, doc, "x.yaml"))
    runs = simulate(sc, replications=1)
    assert runs[0].starved[0] == 0 and run_carried(SimpleNamespace(scenario=sc, runs=runs)) is True
    runs[0].starved = (30, 2010.0)
    assert run_carried(SimpleNamespace(scenario=sc, runs=runs)) == "starved"
    assert _after_saturation("starved", False) == SIM_STARVED != SIM_CARRIED and "failed first" not in SIM_STARVED


def test_fleet_size_says_when_operator_moves_cleared_the_freezes(tmp_path, capsys):
    doc = yaml.safe_load(open(TUGGER))
    doc["simulation"]["on_gridlock"] = "clear"
    code, so, se = run_cli(capsys, "fleet-size", write(tmp_path, doc), "--robots", "4,8", "--replications", "2",
                           "--out", tmp_path / "f", "--no-figures")
    assert code == 0, se
    table = {int(r["robots"]): r for r in rows(tmp_path / "f" / "fleet_size.csv")}
    cleared = [n for n, r in table.items() if int(r["gridlocks"]) > 0 and int(r["halted_runs"]) == 0]
    assert cleared, table
    for n in cleared:
        line = next(x for x in se.splitlines() if x.startswith(f"robotraffic: warning: {n} robots: ") and "freeze" in x)
        assert "operator moves cleared" in line and "nothing is served after a freeze" not in line
    assert "operator moves cleared it" in (tmp_path / "f" / "summary.md").read_text()


def test_csv_errors_count_lines_as_the_file_has_them_and_keep_the_typo_note(tmp_path, capsys):
    (tmp_path / "n.csv").write_text("id,x,y,kind\nIN,0,0,dock\n\nA,10,0,crosing\nD1,10,10,dock\n")  # a blank line
    (tmp_path / "s.csv").write_text("from,to\nIN,A\nA,D1\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "n.csv", tmp_path / "s.csv", "--out", tmp_path / "d.yaml")
    assert code == 2 and "network.nodes.1.kind" in se and "(line 4)" in se, se
    (tmp_path / "n.csv").write_text("id,x,y,kidn\nIN,0,0,dock\nA,10,0,crossing\nD1,10,10,dock\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "n.csv", tmp_path / "s.csv", "--out", tmp_path / "d.yaml")
    assert code == 2 and "kidn (did you mean kind?)" in se, se  # the cause, beside the error it leads to
    code, _, se = run_cli(capsys, "convert", tmp_path / "s.csv", tmp_path / "n.csv", "--out", tmp_path / "d.yaml")
    assert code == 2 and "give the nodes CSV first" in se
    (tmp_path / "n.csv").write_text("id,x,y,kind\nIN,0,0,dock\nA,abc,0,crossing\nD1,10,10,dock\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "n.csv", tmp_path / "s.csv", "--out", tmp_path / "d.yaml")
    assert code == 2 and "needs numeric x and y (line 3)" in se


def test_export_does_not_replace_a_reports_file_nor_a_file_of_the_other_format(tmp_path, capsys):
    rep = tmp_path / "r"
    assert run_cli(capsys, "loads", BASEMENT, "--out", rep, "--no-figures")[0] == 0
    before = (rep / "network.graphml").read_bytes()
    code, _, se = run_cli(capsys, "export", BASEMENT, "--to", "graphml", "--out", rep / "network.graphml")
    assert code == 2 and "is part of the report in" in se and (rep / "network.graphml").read_bytes() == before
    lif = tmp_path / "b.lif.json"
    assert run_cli(capsys, "export", BASEMENT, "--to", "lif", "--out", lif)[0] == 0
    code, _, se = run_cli(capsys, "export", BASEMENT, "--to", "graphml", "--out", lif)
    assert code == 2 and "is not a GraphML file `robotraffic export` wrote" in se


def test_an_empty_set_value_is_named_not_read_as_null(tmp_path, capsys):
    code, _, se = run_cli(capsys, "sweep", BASEMENT, "--set", "simulation.arrival_rate=0.01,,0.02", "--out", tmp_path / "x")
    assert code == 2 and "an empty value between commas" in se and "null" not in se


def test_csv_comment_lines_are_skipped_and_counted_out_of_line_numbers(tmp_path, capsys):
    (tmp_path / "n.csv").write_text("id,x,y,kind\n# the west docks\nIN,0,0,dock\nA,10,0,crossing\nD1,10,10,dock\n")
    (tmp_path / "s.csv").write_text("from,to\n# the spur\nIN,A\nA,D9\n")
    code, _, se = run_cli(capsys, "convert", tmp_path / "n.csv", tmp_path / "s.csv", "--out", tmp_path / "d.yaml")
    assert code == 2 and "network.edges.1.to: unknown node 'D9'" in se and "(line 4)" in se, se
    (tmp_path / "s.csv").write_text("from,to\n# the spur\nIN,A\nA,D1\n")
    assert run_cli(capsys, "convert", tmp_path / "n.csv", tmp_path / "s.csv", "--out", tmp_path / "d.yaml")[0] == 0
    edges = yaml.safe_load((tmp_path / "d.yaml").read_text())["network"]["edges"]
    assert [(e["from"], e["to"]) for e in edges] == [("IN", "A"), ("A", "D1")]  # no "# the spur-nan" section



def test_an_overlay_cap_is_judged_by_the_rule_that_set_it(tmp_path):
    # a corridor-rule cap (3σ within half the width) was listed as "over the tolerance" against the tolerance rule
    from robotraffic import load_scenario
    from robotraffic.report import _caps_still_over, overlay_rules

    sc = load_scenario(BASEMENT)
    ov = tmp_path / "o.yaml"
    ov.write_text("speed_limits:\n  M0-M1: 0.35  # tolerance: sigma across <= localization.tolerance.across\n"
                  "  M2-M3: 0.27  # corridor: 3 sigma across within half the width\n")
    rules = overlay_rules(str(ov))
    assert rules == {"M0-M1": "tolerance", "M2-M3": "corridor"}
    width = next(e.width for e in sc.network.edges if e.section_id == "M2-M3")
    tol = sc.localization.tolerance.across
    between = (tol + width / 6) / 2  # over the tolerance, within the corridor rule's target (half width / 3)
    assert tol < between < width / 6
    pos = [("section", "M0-M1", 5, 0.1, between, 0.0, 1.0), ("section", "M2-M3", 5, 0.1, between, 0.0, 1.0)]
    text = _caps_still_over(sc, {"M0-M1": 0.35, "M2-M3": 0.27}, pos, rules)
    assert "M0-M1 (cap 0.35 m/s, tolerance rule" in text and "M2-M3" not in text


def test_a_section_the_study_calls_safe_but_the_fleet_does_not_is_flagged():
    # c-D2: "no action: violation probability 7.3e-12" while the fleet measured p_violation 0.081 there
    from robotraffic.planning import with_fleet

    rows = [("section", "c-D2", 0.33, 7.3e-12, 2.4e-12, "no action: violation probability 7.3e-12 at the current speed"),
            ("section", "a-b", 0.5, 1e-5, 5e-6, "no action: violation probability 1.0e-05 at the current speed"),
            ("node", "c", 0.4, 0.0, 0.0, "no action: violation probability 0.0e+00 at the current speed")]
    pos = [("section", "c-D2", 10, 0.36, 0.52, 0.081, 1.0), ("section", "a-b", 10, 0.01, 0.02, 0.005, 1.0)]
    out = with_fleet(rows, pos)
    assert out[0][5].startswith("review: the section study finds 7.3e-12") and "fleet measured p_violation 0.081" in out[0][5]
    assert out[1] == rows[1] and out[2] == rows[2]  # 0.005 < 10 × the 1e-3 threshold; nodes unchanged
    assert with_fleet(rows, None) == rows


def test_landmark_advice_counts_the_landmarks_already_in_reach():
    # "add a landmark near section D1-a (around x=20.0 m, y=0.0 m)" with L1 at (20, 2): what it lacks is a second
    from robotraffic import RoadNetwork
    from robotraffic.planning import _add_landmark
    from robotraffic.scenario import RobotConfig, parse_scenario

    def sc(landmarks):
        return parse_scenario({"network": {
            "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 40, "y": 0, "kind": "dock"}],
            "edges": [{"from": "A", "to": "B"}], "landmarks": landmarks}})

    robot = RobotConfig()  # range sensor reach 30 m
    for lms, words in (([], "add a landmark near section A-B (around"),
                       ([{"id": "L1", "x": 20, "y": 2}], "add a second landmark in view of section A-B"),
                       ([{"id": "L1", "x": 20, "y": 2}, {"id": "L2", "x": 25, "y": -3}], "crosses those of L1, L2"),
                       ([{"id": "L1", "x": 20, "y": 200}], "add a landmark near section A-B (around")):  # out of reach
        s = sc(lms)
        net = RoadNetwork(s)
        assert _add_landmark(s, net, net.sections[0], robot).startswith(words) or \
            words in _add_landmark(s, net, net.sections[0], robot), lms
