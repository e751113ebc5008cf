"""Defects a stranger found on a production hall of their own (2026-12-24): a run halted before its
warm-up ended, and the warnings that blamed the arrival rate or the model for a freeze."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
import yaml

from helpers import run_cli, write_yaml
from robotraffic.report.sim_tables import pooled_occupancy, saturation_line
from robotraffic.scenario import parse_scenario
from robotraffic.sim import simulate

DATA = os.path.join(os.path.dirname(__file__), "data")


def _frozen_early(warmup: float) -> dict:
    # tests/data/hall-hw.yaml (a stranger's hall): gridlocked from t = 50.9 s, halted by the watchdog at 180 s
    doc = yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml")))
    doc["simulation"]["warmup"] = warmup
    return doc


def _hall_fleet(robots: int, rate: float, duration: float, warmup: float) -> dict:
    """tests/data/hall-hw.yaml as a fleet under avoid-deadlocks with docks of any capacity (it does not freeze)."""
    doc = yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml")))
    doc["simulation"].update({"traffic_control": "avoid-deadlocks", "fleet": {"robots": robots, "start": "spread"},
                              "arrival_rate": rate, "duration": duration, "warmup": warmup})
    for n in doc["network"]["nodes"]:
        n.pop("capacity", None)
    return doc


def test_a_run_halted_before_its_warm_up_measured_no_place(tmp_path, capsys):
    doc = _frozen_early(300.0)
    res = simulate(parse_scenario(doc))
    assert res[0].halted and res[0].end_time < 300.0
    # before: busy / max(end − warm-up, 1e-12) — fractions of 1e13 and passes/h of 1e16
    assert all(math.isnan(r[2]) and math.isnan(r[3]) and math.isnan(r[4]) for r in res[0].occupancy)
    assert all(math.isnan(r[3]) for r in pooled_occupancy(res))
    code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, doc), "--out", tmp_path / "rep")
    assert code == 0, err
    text = (tmp_path / "rep" / "summary.md").read_text()
    assert text.count("Not measured: every replication ended before the warm-up did") == 2, text
    assert "e+1" not in (tmp_path / "rep" / "occupancy.csv").read_text()
    assert all(line.endswith(",,,") for line in (tmp_path / "rep" / "occupancy.csv").read_text().splitlines()[1:])
    assert not (tmp_path / "rep" / "figures" / "occupancy_map.png").exists()  # it was a solid yellow canvas
    assert "occupancy_map.png" not in text
    assert "carried it" not in err  # the model was not blamed for a run that froze
    assert text.count("**Warning") >= 2 and ".**\n**Warning" not in text  # a paragraph each, not merged


def test_a_run_past_its_warm_up_keeps_its_place_statistics():
    res = simulate(parse_scenario(_frozen_early(0.0)))
    assert res[0].halted
    rows = [r for r in res[0].occupancy if r[0] == "section"]
    assert rows and all(0.0 <= r[2] <= 1.0 + 1e-9 and math.isfinite(r[3]) for r in rows)


def test_a_freeze_is_not_called_saturation():
    doc = _frozen_early(0.0)
    sc = parse_scenario(doc)
    res = simulate(sc)
    assert res[0].halted and res[0].halt_reason in ("deadlock", "gridlock")
    line = saturation_line(sc, res)
    assert line is not None and "halted by a" in line and "cannot keep up" not in line, line


def test_check_and_summary_state_what_drives_the_traffic(tmp_path, capsys):
    doc = yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml")))
    f = write_yaml(tmp_path, doc)
    code, out, err = run_cli(capsys, "check", f)
    assert code == 0, err
    assert "fleet mode (30 robots, 0.1 tasks/s, dwell 20 s)" in out, out  # before: "fleet mode, 3600 s"
    doc["simulation"].update({"mode": "open", "arrival_rate": 0.02, "traffic_control": "avoid-deadlocks"})
    doc["simulation"].pop("fleet")
    doc["simulation"]["duration"] = 600
    f = write_yaml(tmp_path, doc, "open.yaml")
    code, _, err = run_cli(capsys, "run", f, "--out", tmp_path / "rep", "--no-figures")
    assert code == 0, err
    assert "open mode (arrival rate 0.02 trips/s), routing" in (tmp_path / "rep" / "summary.md").read_text()


def test_sweep_counts_a_gridlock_once_as_run_does(tmp_path, capsys):
    f = write_yaml(tmp_path, _frozen_early(0.0))
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.stall_timeout=120", "--replications", "1", "--no-figures",
                           "--out", tmp_path / "sw")
    assert code == 0, err
    import pandas as pd

    row = pd.read_csv(tmp_path / "sw" / "sweep.csv").iloc[0]
    kinds = [d.kind for d in simulate(parse_scenario(_frozen_early(0.0)))[0].deadlocks]
    assert row["gridlocks"] == 1 and kinds.count("gridlock") == 1
    assert row["deadlocks"] == kinds.count("deadlock")  # before: every record, the gridlock too


def test_sweep_says_when_the_target_half_width_was_not_reached(tmp_path, capsys):
    doc = yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml")))
    doc["simulation"].update({"mode": "open", "arrival_rate": 0.05, "traffic_control": "avoid-deadlocks",
                              "duration": 900, "warmup": 100})
    doc["simulation"].pop("fleet")
    f = write_yaml(tmp_path, doc)
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.crossing_time=1", "--replications", "2",
                           "--target-halfwidth", "0.001", "--max-replications", "4", "--no-figures",
                           "--out", tmp_path / "sw")
    assert code == 0, err
    assert "was not reached at point 0" in err and "after 4 replications" in err, err
    assert "**Warning: the target — the 95 % interval of mean_wait within ± 0.001 — was not reached" in \
        (tmp_path / "sw" / "summary.md").read_text()
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.crossing_time=1", "--replications", "2",
                           "--target-halfwidth", "1000", "--no-figures", "--out", tmp_path / "sw2")
    assert code == 0 and "not reached" not in err, err
    assert "The target — the 95 % interval of mean_wait within ± 1000 — was reached at every point." in \
        (tmp_path / "sw2" / "summary.md").read_text()


def test_sweep_refuses_replication_options_that_contradict(tmp_path, capsys):
    f = write_yaml(tmp_path, yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml"))))
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.crossing_time=1", "--replications", "4",
                           "--target-halfwidth", "1", "--max-replications", "2", "--out", tmp_path / "a")
    assert code == 2 and "--max-replications: 2 is fewer than the 4 replications" in err, err
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.crossing_time=1", "--max-replications", "4",
                           "--out", tmp_path / "b")
    assert code == 2 and "--max-replications: applies only with --target-halfwidth" in err, err
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_fleet_size_refuses_a_size_given_twice(tmp_path, capsys):
    f = write_yaml(tmp_path, yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml"))))
    code, _, err = run_cli(capsys, "fleet-size", f, "--robots", "5,5", "--out", tmp_path / "fs")
    assert code == 2 and "--robots: 5 is given twice" in err, err  # before: "1 runs over 1 fleet sizes"
    assert not (tmp_path / "fs").exists()


def test_check_names_a_fleet_far_larger_than_the_network_and_an_implausible_speed(tmp_path, capsys):
    from robotraffic.layout_checks import network_places

    doc = yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml")))
    sc = parse_scenario(doc)
    # by hand: lanes per direction of every section (one for single-lane or one-way ones), crossings' capacity 1
    lanes = sum(e.lanes * (1 if (e.oneway or e.single_lane) else 2) for e in sc.network.edges)
    crossings = sum(1 for n in sc.network.nodes if n.kind == "crossing" and n.capacity is None)
    assert network_places(sc.network) == lanes + crossings + sum(
        n.capacity for n in sc.network.nodes if n.kind != "dock" and n.capacity is not None)
    code, out, err = run_cli(capsys, "check", write_yaml(tmp_path, doc))
    assert code == 0 and "note: simulation." not in out, out
    doc["simulation"]["fleet"]["robots"] = 1_000_000
    doc["simulation"]["speed"] = 1e6
    code, out, err = run_cli(capsys, "check", write_yaml(tmp_path, doc, "big.yaml"))
    assert code == 0, err
    assert "simulation.fleet.robots: 1,000,000 robots for a network of" in out
    assert "simulation.speed: 1e+06 m/s, faster than AGVs drive" in out


def test_a_usage_error_does_not_take_an_option_value_for_the_file(capsys):
    code, _, err = run_cli(capsys, "schema", "--out", "out/s2.json")
    assert code == 2 and err.strip() == "robotraffic: error: robotraffic schema: --out: no such option", err


def test_check_counts_in_the_singular(tmp_path, capsys):
    code, out, err = run_cli(capsys, "check", os.path.join(DATA, "hall-hw.yaml"))
    assert code == 0, err
    assert "1 obstacle," in out and "2 landmarks" in out and "1 path study" in out, out


def test_a_lif_file_converts_under_its_file_name_without_the_double_suffix(tmp_path):
    import json

    from robotraffic.interchange import convert_layout, lif_document
    from robotraffic.network import RoadNetwork

    sc = parse_scenario(yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml"))))
    doc, _ = lif_document(sc, RoadNetwork(sc))
    (tmp_path / "x.lif.json").write_text(json.dumps(doc))
    assert convert_layout(tmp_path / "x.lif.json").document["name"] == sc.name  # its layoutName first (2026-12-24)
    for lay in doc["layouts"]:
        del lay["layoutName"]  # without one, the file's name
    for file, name in (("hall.lif.json", "hall"), ("hall.json", "hall"), ("my hall.LIF.json", "my_hall")):
        (tmp_path / file).write_text(json.dumps(doc))
        assert convert_layout(tmp_path / file).document["name"] == name  # before: "hall.lif"


def _one_server(rate: float) -> dict:
    # one one-lane section of 10 m at 1 m/s: a server of 0.1 trips/s; a queue at the dock otherwise
    return {"name": "one-server", "seed": 5,
            "network": {"nodes": [{"id": "s", "x": 0, "y": 0, "kind": "dock"}, {"id": "t", "x": 10, "y": 0, "kind": "dock"}],
                        "edges": [{"from": "s", "to": "t", "oneway": True}]},
            "demand": [{"from": "s", "to": "t"}],
            "simulation": {"mode": "open", "arrival_rate": rate, "duration": 100_000, "warmup": 500,
                           "crossing_time": 0.0},
            "limits": {"max_waiting": 100_000}}


def test_a_queue_that_grows_is_saturation_though_most_trips_were_delivered():
    # ρ = 1.1: the queue grows by 0.01 trips/s, 500 ± 105 (random walk) in each half of the run, against a
    # threshold of 4 √N + 5 ≈ 100; the share delivered is about 1 / 1.1 = 91 %, above the 90 % rule alone
    sc = parse_scenario(_one_server(0.11))
    res = simulate(sc)
    n0, nm, n1, growing = res[0].growth()
    assert growing and n0 < nm < n1, (n0, nm, n1)
    line = saturation_line(sc, res)
    assert line is not None and "grew steadily" in line, line  # before: None ("carried it")
    # ρ = 0.8: an M/D/1 queue, a few trips in the system at any time — no growth, no saturation
    sc = parse_scenario(_one_server(0.08))
    res = simulate(sc)
    assert not res[0].growth()[3] and saturation_line(sc, res) is None, res[0].growth()


def test_set_reads_exponent_numbers_as_numbers(tmp_path, capsys):
    from robotraffic.sweep import parse_set

    assert parse_set("simulation.arrival_rate=5e-2,0.1,1E-3") == ("simulation.arrival_rate", [0.05, 0.1, 0.001])
    f = write_yaml(tmp_path, _one_server(0.05))
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.arrival_rate=5e-2,0.02", "--replications", "1",
                           "--no-figures", "--out", tmp_path / "sw")
    assert code == 0, err  # before: internal error, '<' not supported between 'float' and 'str'
    import pandas as pd

    assert sorted(pd.read_csv(tmp_path / "sw" / "sweep.csv")["simulation.arrival_rate"]) == [0.02, 0.05]


def test_tolerance_nan_and_a_rate_that_offers_nothing(tmp_path, capsys):
    doc = _one_server(0.05)
    doc["validation"] = {"tolerance": float("nan")}
    code, _, err = run_cli(capsys, "check", write_yaml(tmp_path, doc))
    assert code == 2 and err.rstrip().endswith("validation.tolerance: Input should be a finite number"), err
    doc = _one_server(1e-9)
    code, out, err = run_cli(capsys, "check", write_yaml(tmp_path, doc, "tiny.yaml"))
    assert code == 0 and "simulation.arrival_rate: 1e-09 /s over the 99500 s after the warm-up offers about" in out, out


def test_fleet_summary_gives_the_loaded_trip_time_and_the_fleet_caveat(tmp_path, capsys):
    doc = _hall_fleet(4, 0.02, 3000, 300)
    code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, doc), "--out", tmp_path / "rep", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "rep" / "summary.md").read_text()
    import pandas as pd

    trips = pd.read_csv(tmp_path / "rep" / "trips.csv")
    done = trips[trips["arrive"].notna() & (trips["depart"] >= 300)]
    loaded = done[done["kind"] != "empty"]
    row = next(ln for ln in text.splitlines() if ln.startswith("| mean trip time of the loaded trips"))
    assert row.endswith(f"| {(loaded['arrive'] - loaded['depart']).mean():.1f} s |"), row
    assert "| mean trip time (loaded and empty trips) |" in text
    assert "tables measure it in open mode" in text


def _line_of_docks(demand):
    # six docks on 3 m spurs off a straight aisle of crossings 10 m apart
    nodes = [{"id": f"c{i}", "x": 10 * i, "y": 0} for i in range(6)] + \
        [{"id": f"D{i}", "x": 10 * i, "y": 3, "kind": "dock"} for i in range(6)]
    edges = [{"from": f"c{i}", "to": f"c{i + 1}"} for i in range(5)] + [{"from": f"c{i}", "to": f"D{i}"} for i in range(6)]
    return parse_scenario({"name": "line", "network": {"nodes": nodes, "edges": edges}, "demand": demand})


def _dispatch_monte_carlo(net, pairs, k, tasks, seed):
    """An independent replay of the simulation's dispatch with k robots always idle: each task goes to the idle
    robot nearest its origin (shortest-way distance, the first robot on a tie), which then stands at the
    task's destination. Returns {(d, o): share of the tasks with an empty trip d -> o}."""
    from robotraffic.shortest_ways import target_tree

    rng = np.random.default_rng(seed)
    share = np.array([s for *_, s in pairs]) / sum(s for *_, s in pairs)
    h = {o: target_tree(net, net.index[o]).h0 for o, _, _ in pairs}
    pos = list(rng.choice([b for _, b, _ in pairs], size=k, p=share))
    count: dict = {}
    for j in rng.choice(len(pairs), size=tasks, p=share):
        o, d, _ = pairs[j]
        i = min(range(k), key=lambda r: (h[o][net.index[pos[r]]], r))
        if pos[i] != o:
            count[(pos[i], o)] = count.get((pos[i], o), 0) + 1
        pos[i] = d
    return {key: v / tasks for key, v in count.items()}


def test_empty_trips_follow_the_nearest_idle_robot_dispatch():

    from robotraffic.loads.congestion import empty_trip_shares
    from robotraffic.network import RoadNetwork

    sym = [{"from": f"D{i}", "to": f"D{j}"} for i in range(6) for j in range(6) if i != j]
    asym = [{"from": "D0", "to": f"D{j}", "share": 1} for j in range(1, 6)] + \
        [{"from": f"D{j}", "to": "D5", "share": 0.5} for j in range(1, 5)]
    for demand in (sym, asym):
        sc = _line_of_docks(demand)
        net, pairs = RoadNetwork(sc), sc.od_pairs()
        # every robot busy (offered load ≥ fleet): the robot that frees first, at the last destination: π_d π_o
        got = empty_trip_shares(net, pairs, 4, 10.0)
        dest = {b: sum(s for _, bb, s in pairs if bb == b) for _, b, _ in pairs}
        orig = {a: sum(s for aa, _, s in pairs if aa == a) for a, _, _ in pairs}
        for (d, o), v in got.items():
            assert v == pytest.approx(dest[d] * orig[o], abs=1e-12)
        # every robot idle (offered load 0): against the replay. One robot stands where the last task ended,
        # exactly the destination law; with more, the product-form placement is an approximation (measured:
        # L1 distance 0.04-0.05 over the pairs at k = 2 to 30; the replay's own noise ≈ 0.01 at 40,000 tasks)
        for k, tol in ((1, 0.02), (2, 0.08), (10, 0.08)):
            mc = _dispatch_monte_carlo(net, pairs, k, 40_000, seed=k)
            got = empty_trip_shares(net, pairs, k, 0.0)
            l1 = sum(abs(mc.get(x, 0.0) - got.get(x, 0.0)) for x in set(mc) | set(got))
            assert l1 < tol, (k, l1)
            assert abs(sum(mc.values()) - sum(got.values())) < 0.03  # the share of tasks that need an empty trip
    # the independent-placement law it replaced: k robots at iid destinations put one at most docks; the
    # replay's symmetric 10-robot fleet needs an empty trip for 35 % of the tasks, iid placement says 16 %
    sc = _line_of_docks(sym)
    mc = _dispatch_monte_carlo(RoadNetwork(sc), sc.od_pairs(), 10, 40_000, seed=3)
    assert abs(sum(mc.values()) - (5 / 6) ** 10) > 0.1  # P(no robot at the origin) of 10 iid robots, 6 docks


def test_fleet_fixed_point_empty_trips_against_the_simulation(monkeypatch):
    # a 10-robot fleet at light traffic: most tasks find a robot at or near their origin. Simulated empty
    # trips per second, against the fixed point's by the dispatch and by the plain mixture π_d π_o it replaced
    # (measured on a stranger's 3 x 4 grid at 0.03 tasks/s: 0.0126 simulated, 0.0113 now, 0.0250 before)
    import robotraffic.loads.congestion.fixed_point as cong
    from robotraffic.loads.congestion import predict_congestion
    from robotraffic.network import RoadNetwork

    sc = parse_scenario(_hall_fleet(10, 0.02, 40_000, 500))
    net = RoadNetwork(sc)
    res = simulate(sc, net)
    span = res[0].end_time - 500
    empty = [t for t in res[0].trips if t.kind == "empty" and t.arrive is not None and t.depart >= 500]
    sim = len(empty) / span
    sigma = math.sqrt(len(empty)) / span  # Poisson count of the empty trips

    def rate(fp):
        return sum(r for r, k in zip(fp.rates, fp.kinds) if k == "empty")

    now = rate(predict_congestion(sc, net))
    monkeypatch.setattr(cong, "EMPTY_BY_DISPATCH", False)
    before = rate(predict_congestion(sc, net))
    assert abs(now - sim) < abs(before - sim) - 3 * sigma, (now, before, sim, sigma)
    assert abs(now - sim) < 0.25 * sim, (now, sim)


PHYSV = """
name: physv
seed: 1
network:
  nodes:
    - {id: S, x: 0, y: 0, kind: dock}
    - {id: E, x: 40, y: 0, kind: dock}
  edges:
    - {from: S, to: E, width: 1.2}
  landmarks:
    - {id: L1, x: 10, y: 5}
    - {id: L2, x: 30, y: 5}
robot:
  odometry_noise: {k_left: 1.0e-4, k_right: 1.0e-4}
  wheel_base: 0.5
  range_sensor: {sigma: 0.02, max_range: 100, period: 1.0}
localization:
  tolerance: {across: 0.05}
  paths:
    - {id: v50, control_points: [[0, 0], [40, 0]], speed: 0.50}
"""


def test_a_speed_limit_keeps_the_tolerance_at_the_speeds_below_it():
    # a stranger's 40 m path (2026-12-24): σ across is not monotone in the speed near the path's end (where the
    # last fix falls) — 0.0498 m at 0.5099 m/s, 0.0503 m at 0.50 against 0.05 — and the bisection said 0.510
    from robotraffic.localization.paths import CHECK_STEPS, PathStudy, speed_limit
    from robotraffic.localization.study import build_path, run_studies

    sc = parse_scenario(yaml.safe_load(PHYSV))
    st = run_studies(sc, maps=False)
    assert st.results[0].max_across > 0.05  # at 0.50 m/s the tolerance is broken
    v = next(r[4] for r in st.speed_limits if r[0] == "path")
    assert 0 < v < 0.50, v  # before: 0.510
    lms = np.array([[m.x, m.y] for m in sc.network.landmarks])
    ps = PathStudy(build_path(sc, sc.localization.paths[0]), sc.robot, lms, sc.network.obstacles)
    # every speed the limit promises: v itself, 1 % steps below it, and the cap an overlay writes
    for u in (v, *(v * (1 - 0.01 * j) for j in range(1, CHECK_STEPS + 1)), math.floor(v * 100) / 100):
        assert ps.run(u, 1.0, record=False).max_across <= 0.05, u
    assert ps.run(0.5099, 1.0, record=False).max_across <= 0.05 < ps.run(0.50, 1.0, record=False).max_across
    assert speed_limit(ps, 0.05, 1.0) == v


def test_an_overlay_run_names_capped_sections_still_over_the_tolerance(tmp_path, capsys):
    # tests/data/lhall.yaml with the overlay its first run wrote: the fleet enters some capped sections with
    # more error than a section study's fix-sized start, so a cap alone does not keep them within the tolerance
    f, ov = os.path.join(DATA, "lhall.yaml"), os.path.join(DATA, "lhall-overlay.yaml")
    code, _, err = run_cli(capsys, "run", f, "--overlay", ov, "--out", tmp_path / "rep", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "rep" / "summary.md").read_text()
    import pandas as pd

    pe = pd.read_csv(tmp_path / "rep" / "position_error.csv")
    caps = yaml.safe_load(open(ov))["speed_limits"]
    tol = yaml.safe_load(open(f))["localization"]["tolerance"]["across"]
    over = pe[(pe["element_type"] == "section") & pe["element"].isin(caps) & (pe["sigma_across_max"] > tol)]
    assert len(over), "the fixture no longer has a capped section over the tolerance"
    line = next(ln for ln in text.splitlines() if ln.startswith("**Warning: capped sections still over"))
    for name in over["element"]:
        assert f"{name} (cap {caps[name]:g} m/s" in line, (name, line)
    # a section already driven at the corridor rule's cap is not told to be capped at it again
    crit = pd.read_csv(tmp_path / "rep" / "critical_points.csv")
    for _, row in crit.iterrows():
        if row["element_type"] == "section" and row["element"] in caps:
            assert f"cap speed on {row['element']} at {caps[row['element']]:.2f}" not in str(row["recommendation"])


def test_the_path_table_gives_each_period_and_says_the_default_robot(tmp_path, capsys):
    doc = yaml.safe_load(PHYSV)
    doc["localization"]["paths"].append({"id": "trig", "control_points": [[0, 0], [40, 0]], "speed": 1.0,
                                         "period": 0.1, "trigger": True})
    doc["localization"]["tolerance"]["along"] = 0.01
    code, _, err = run_cli(capsys, "uncertainty", write_yaml(tmp_path, doc), "--out", tmp_path / "u", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "u" / "summary.md").read_text()
    assert "| v50 | 40.0 | 0.5 | 1 | " in text and "| trig | 40.0 | 1 | 0.1 (triggered) | " in text, text
    assert "`tolerance.along` (0.01 m) is not a rule of the speed limits" in text
    assert "A triggered path fixes as soon as σ across reaches the tolerance" in text
    assert "no `robot:` section" not in text
    doc.pop("robot")
    code, _, err = run_cli(capsys, "uncertainty", write_yaml(tmp_path, doc, "b.yaml"), "--out", tmp_path / "b",
                           "--no-figures")
    assert code == 0, err
    assert "**The scenario has no `robot:` section**, so these are the default robot's errors" in \
        (tmp_path / "b" / "summary.md").read_text()


def test_lif_without_meta_information_or_with_another_version_says_so(tmp_path):
    import json

    from robotraffic.interchange import convert_layout, lif_document
    from robotraffic.network import RoadNetwork

    sc = parse_scenario(yaml.safe_load(open(os.path.join(DATA, "hall-hw.yaml"))))
    doc, _ = lif_document(sc, RoadNetwork(sc))
    f = tmp_path / "a.lif.json"
    f.write_text(json.dumps(doc))
    assert not any("lifVersion" in w or "metaInformation" in w for w in convert_layout(f).warnings)
    doc["metaInformation"]["lifVersion"] = "9.9.9"
    f.write_text(json.dumps(doc))
    assert any("lifVersion '9.9.9' is not a LIF 1.x version" in w for w in convert_layout(f).warnings)
    doc.pop("metaInformation")
    f.write_text(json.dumps(doc))
    assert any(w.startswith("no metaInformation") for w in convert_layout(f).warnings)


def test_a_crossing_recommendation_names_the_section_its_risk_comes_from(tmp_path, capsys):
    code, _, err = run_cli(capsys, "run", os.path.join(DATA, "lhall.yaml"), "--out", tmp_path / "rep", "--no-figures")
    assert code == 0, err
    import pandas as pd

    crit = pd.read_csv(tmp_path / "rep" / "critical_points.csv")
    sec_p = dict(zip(crit[crit["element_type"] == "section"]["element"], crit[crit["element_type"] == "section"]["p_violation"]))
    rows = crit[(crit["element_type"] == "node") & crit["recommendation"].str.startswith("add a landmark near crossing")]
    assert len(rows)
    for _, row in rows.iterrows():
        src = row["recommendation"].split("its risk is that of section ")[1].split(",")[0]
        assert sec_p[src] == row["p_violation"], (row["element"], src)  # the node's p_violation is that section's


def test_a_fleet_too_small_for_the_tasks_is_predicted_at_the_rate_it_serves():
    # 3 robots for 0.1 tasks/s on the stranger's hall: the simulation serves about robots / task cycle and the
    # rest queue; the fixed point assumed all 0.1 served (a stranger's grid: node error 0.0357 → 0.0107 and trip
    # time +13.0 → +3.0 % with the served rate)
    from robotraffic.loads.congestion import predict_congestion
    from robotraffic.network import RoadNetwork

    sc = parse_scenario(_hall_fleet(3, 0.1, 20_000, 500))
    net = RoadNetwork(sc)
    res = simulate(sc, net)
    served = res[0].tasks_served / (res[0].end_time - 500)
    assert served < 0.08  # the fleet cannot keep up
    fp = predict_congestion(sc, net)
    assert fp.terms["fleet_capped"] and fp.terms["offered_rate"] == 0.1
    sigma = math.sqrt(res[0].tasks_served) / (res[0].end_time - 500)
    assert abs(fp.arrival_rate - served) < 0.05 * served + 3 * sigma, (fp.arrival_rate, served, sigma)


def test_a_huge_fleet_places_at_most_empty_kmax_idle_robots():
    # a stranger's 10^6-robot fleet: the placement law is computed for at most EMPTY_KMAX idle robots (k² work
    # per convolution; before, 10^6 idle robots meant convolutions of 10^6 terms — no answer)
    from robotraffic.loads.congestion.dispatch import EMPTY_KMAX, empty_trip_shares
    from robotraffic.network import RoadNetwork

    sc = _line_of_docks([{"from": f"D{i}", "to": f"D{j}"} for i in range(6) for j in range(6) if i != j])
    net, pairs = RoadNetwork(sc), sc.od_pairs()
    big = empty_trip_shares(net, pairs, 1_000_000, 0.0)
    cap = empty_trip_shares(net, pairs, EMPTY_KMAX, 0.0)
    assert big.keys() == cap.keys() and all(abs(big[k] - cap[k]) < 1e-12 for k in big)
    # with equal shares every placement is about equally likely, so a task finds its origin empty about
    # (M − 1) / (k + M − 1) of the time (M = 6 docks; the line's ends make the weights a little unequal: 0.0176)
    assert sum(cap.values()) == pytest.approx(5 / (EMPTY_KMAX + 5), rel=0.15)


def test_a_far_too_optimistic_plan_says_to_compare_plans_by_the_fleet():
    from robotraffic.report.landmark_report import OPTIMISM, _levels

    assert "compare plans" in _levels(0.753, 0.753 * 8.6e-5, (0.753, 0.0826))  # a stranger's plan: ×8.6e-05 vs ×0.11
    assert "compare plans" not in _levels(0.78, 0.16, (19.6, 2.92))  # the bundled warehouse's: ×0.2 vs ×0.15
    assert OPTIMISM > 1
