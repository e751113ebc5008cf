"""Defects found by this session's strangers (and leftovers of earlier ones), one test each."""

from __future__ import annotations

import numpy as np
import pytest

from robotraffic.report.sweep_report import over_100


def test_a_delivered_share_above_100_percent_is_explained():
    """A point whose delivered / offered share reads 101 % or more gets the sentence saying why (the warm-up's
    backlog delivered in the measured span); 100 % (rounded) and NaN (a backlog) get none."""
    assert over_100({0: (1.0, ""), 1: (0.999, ""), 2: (float("nan"), "")}) == ""
    text = over_100({0: (1.0, ""), 3: (1.04, ""), 5: (1.2, "")})
    assert "points 3, 5" in text and "backlog" in text
    assert "point 4:" not in text and over_100({4: (1.004, "")}) == ""  # shown as 100 %


# ---------------------------------------------------------------- stranger B: a picking area with single-lane connectors
def test_a_reservation_that_runs_out_wakes_its_watchers_even_if_another_robot_looked_first():
    """Turn-taking's reservation of a single-lane section runs out at ``reserved_until``; a robot that asked
    ``is_free`` at that very time cleared it, and the lapse due then found nothing to do — the robots waiting
    on the empty section were never woken (a stranger's fleet froze at t = 1,497 s, reported as a deadlock)."""
    import simpy

    from robotraffic.sim.records import Robot
    from robotraffic.sim.resources import Slot

    env = simpy.Environment()
    lane = Slot(env, "W2-C5", "section", 1)
    lane.fair = (10.0, 5.0)
    out, w, v = Robot(1, 0), Robot(2, 0), Robot(3, 0)
    env.run(until=20.0)
    w.waiting_on, w.wait_since, w.event = [], 0.0, env.event()
    assert lane.try_take(out, 1)
    lane.watch(w)
    looks = []
    # another robot looks at the lane at t = 25, scheduled before the reservation's lapse: it runs first then
    env.timeout(5.0).callbacks.append(lambda _e: looks.append(lane.is_free(1, Robot(4, 0))))
    lane.release(out)  # w has watched 20 s: held free for it until 25 s
    assert lane.reserved is w and lane.reserved_until == 25.0
    w.waiting_on, w.event = [], env.event()  # w was refused its crossing meanwhile: it watches again
    lane.watch(w)
    v.waiting_on, v.event = [], env.event()
    lane.watch(v)
    woken = []
    w.event.callbacks.append(lambda _e: woken.append(("w", env.now)))
    v.event.callbacks.append(lambda _e: woken.append(("v", env.now)))
    env.run(until=30.0)
    assert looks == [True]  # the reservation had run out: free for anyone
    assert sorted(woken) == [("v", 25.0), ("w", 25.0)]  # and the lapse woke both watchers
    assert lane.reserved is None


def test_a_fleet_inside_the_guarantee_with_single_lane_connectors_does_not_freeze(tmp_path, capsys):
    """The stranger's picking area (tests/data/picking.yaml: a two-lane loop, one-way aisles, two single-lane
    two-way connectors, backlog, no dock capacities — `check`: inside the guarantee) with 24 robots: replication 2
    halted by a 'deadlock' at t = 1,497 s (robots waiting on an empty connector, the lost wake-up above)."""
    import os

    from helpers import run_cli

    src = os.path.join(os.path.dirname(__file__), "data", "picking.yaml")
    code, _, se = run_cli(capsys, "run", src, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    assert "halted" not in se and "deadlock" not in se and "gridlock" not in se, se
    assert not (tmp_path / "r" / "deadlocks.csv").exists() or len(
        (tmp_path / "r" / "deadlocks.csv").read_text().splitlines()) <= 1


def test_a_share_just_below_the_saturation_line_is_not_printed_on_it():
    """89.5 % served was flagged "below 90 %" and printed "90 %": one decimal where whole per cent would cross
    the line, whole per cent elsewhere."""
    from robotraffic.report.sim_tables import SERVED_SHARE, pct

    assert SERVED_SHARE == 0.9
    assert pct(1375 / 1536) == "89.5 %" and pct(0.8996) == "90.0 %"  # below the line: never "90 %"
    assert pct(0.9) == "90 %" and pct(0.904) == "90 %" and pct(0.5) == "50 %" and pct(1.0) == "100 %"


def _fleet_table(rows):
    import pandas as pd

    return pd.DataFrame([{"robots": n, "replications": 5, "tasks_per_hour": tph, "served_share": share,
                          "gridlocks": 0, "halted_runs": halted} for n, tph, share, halted in rows])


def test_the_knee_stands_when_it_serves_the_tasks_offered_whatever_larger_fleets_did():
    """10–32 robots served 100 % of the 144 tasks/h offered, 48 froze once: the summary said the knee "may lie
    beyond" 48 — it cannot, no fleet serves more than is offered. Where the knee serves too few it may."""
    from robotraffic.report.fleet_report import knee_words
    from robotraffic.sweep import knee_and_collapse

    table = _fleet_table([(4, 72.6, 0.5, 0), (10, 143.8, 1.0, 0), (32, 144.4, 1.0, 0), (48, 120.0, 0.83, 1)])
    verdict = knee_and_collapse(table)
    assert verdict["knee"] == 10
    words = knee_words(table, verdict)
    assert "48" in words and "stands" in words and "may lie beyond" not in words
    short = _fleet_table([(4, 72.6, 0.5, 0), (10, 100.0, 0.7, 0), (48, 20.0, 0.1, 1)])
    v2 = knee_and_collapse(short)
    assert v2["knee"] == 10 and "may lie beyond" in knee_words(short, v2)
    assert knee_words(_fleet_table([(4, 72.6, 0.5, 0), (10, 143.8, 1.0, 0)]), knee_and_collapse(
        _fleet_table([(4, 72.6, 0.5, 0), (10, 143.8, 1.0, 0)]))) == ""


def test_fleet_size_says_why_runs_froze_on_a_layout_outside_the_guarantee(tmp_path, capsys):
    """A capacity-1 dock at the end of a single-lane spur (outside avoid-deadlocks' guarantee: `check` says so)
    froze the stranger's fleets; fleet-size reported the freezes but not why."""
    import os

    import yaml
    from helpers import run_cli

    doc = yaml.safe_load(open(os.path.join(os.path.dirname(__file__), "data", "picking.yaml")))
    for n in doc["network"]["nodes"]:
        if n["id"] == "P1":
            n["capacity"] = 1
    for e in doc["network"]["edges"]:
        if {e["from"], e["to"]} == {"P1", "C2"}:
            e["single_lane"] = True
            e.pop("lanes", None)
    doc["simulation"]["duration"] = 3600
    doc["simulation"]["warmup"] = 300
    f = tmp_path / "p.yaml"
    f.write_text(yaml.safe_dump(doc))
    code, so, se = run_cli(capsys, "fleet-size", f, "--robots", "8,24", "--replications", "2", "--no-figures",
                           "--out", tmp_path / "fs")
    assert code == 0, se
    summary = (tmp_path / "fs" / "summary.md").read_text()
    import pandas as pd

    assert pd.read_csv(tmp_path / "fs" / "fleet_size.csv")["halted_runs"].sum() > 0  # runs froze (seeded)
    assert "**Why runs froze:** The layout is outside avoid-deadlocks' guarantee" in summary and "P1" in summary
    assert "outside avoid-deadlocks' guarantee" in se


# ---------------------------------------------------------------- stranger A: analytic loads on graphs of their own
def _grid_doc(eps: float) -> dict:
    """A 4 × 3 grid of crossings 10 m apart with four docks (W, E, N, Sd) and uneven demand (stranger A's s3)."""
    nodes = [{"id": f"g{i}{j}", "x": 10 * i, "y": 10 * j} for i in range(4) for j in range(3)]
    nodes += [{"id": "W", "x": -5, "y": 0, "kind": "dock"}, {"id": "E", "x": 35, "y": 20, "kind": "dock"},
              {"id": "N", "x": 10, "y": 25, "kind": "dock"}, {"id": "Sd", "x": 20, "y": -5, "kind": "dock"}]
    edges = [{"from": f"g{i}{j}", "to": f"g{i + 1}{j}"} for i in range(3) for j in range(3)]
    edges += [{"from": f"g{i}{j}", "to": f"g{i}{j + 1}"} for i in range(4) for j in range(2)]
    edges += [{"from": "W", "to": "g00"}, {"from": "E", "to": "g32"}, {"from": "N", "to": "g12"},
              {"from": "Sd", "to": "g20"}]
    demand = [{"from": "W", "to": "E", "share": 6}, {"from": "E", "to": "W", "share": 3},
              {"from": "W", "to": "N", "share": 1}, {"from": "Sd", "to": "N", "share": 2},
              {"from": "N", "to": "Sd", "share": 0.5}, {"from": "E", "to": "Sd", "share": 1.5}]
    return {"name": "s3-grid", "seed": 3, "network": {"nodes": nodes, "edges": edges}, "demand": demand,
            "loads": {"rule": "edge-simple", "method": "exact", "eps": eps}}


def test_pruned_loads_are_shown_as_lower_bounds_with_their_upper_ends(tmp_path, capsys):
    """With eps = 0.05 the summary ranked the pruned (lower-bound) loads as loads — g00 first at 0.598 while the
    exact busiest crossing is another — and the rule table pruned node-simple too without a word. Now the totals'
    bound Σ share × bound is given, every row has its upper end, the table's rules their pruning, the map says
    'lower bounds'; and the exact loads (eps = 0) lie inside [value, at most] for every row shown."""
    import yaml
    from helpers import run_cli

    from robotraffic.loads import analytic_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.report import total_bound
    from robotraffic.scenario import parse_scenario

    f = tmp_path / "g.yaml"
    f.write_text(yaml.safe_dump(_grid_doc(0.05)))
    code, _, se = run_cli(capsys, "loads", f, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    summary = (tmp_path / "r" / "summary.md").read_text()
    pruned = analytic_loads(parse_scenario(_grid_doc(0.05)))
    tb = total_bound(pruned)
    assert tb == pytest.approx(sum(od.share * od.bound for od in pruned.per_od)) and tb > 0.1
    assert "**Pruned: the loads below are lower bounds**" in summary and f"{tb:.3g} higher" in summary
    exact_sc = parse_scenario(_grid_doc(0.0))
    exact = analytic_loads(exact_sc)
    net = RoadNetwork(exact_sc)
    rows = [r for r in summary.split("### Most loaded crossings and waypoints")[1].split("###")[0].splitlines()
            if r.startswith("| g")]
    assert rows
    for r in rows:
        nid, lo, _visits, hi = [c.strip() for c in r.strip("|").split("|")]
        true = float(exact.node_xi[net.index[nid]])
        assert float(lo) - 5e-5 <= true <= float(hi) + 5e-5  # the exact ξ inside [shown, at most]
    table = summary.split("rule by rule")[1]
    assert "pruned: each load up to" in table and "| exact |" in table and "**Pruned rules:** edge-simple, node-simple" in table
    # eps 0: no column, no warning
    f.write_text(yaml.safe_dump(_grid_doc(0.0)))
    code, _, se = run_cli(capsys, "loads", f, "--out", tmp_path / "r0", "--no-figures")
    s0 = (tmp_path / "r0" / "summary.md").read_text()
    assert code == 0 and "lower bounds" not in s0 and "at most" not in s0


def test_sections_between_the_same_two_nodes_are_drawn_side_by_side():
    """Two one-way sections p→q and q→p were drawn on top of each other (one colour, their arrowheads merged
    into a two-way mark): each is shifted sideways by half the gap, in opposite directions, the same length."""
    from robotraffic.network import RoadNetwork
    from robotraffic.report.figures import PARALLEL_GAP, section_segments
    from robotraffic.scenario import parse_scenario

    doc = {"name": "pair", "network": {"nodes": [{"id": "p", "x": 0, "y": 0, "kind": "dock"},
                                                  {"id": "q", "x": 20, "y": 0, "kind": "dock"},
                                                  {"id": "r", "x": 10, "y": 10}],
                                        "edges": [{"id": "pq", "from": "p", "to": "q", "oneway": True},
                                                  {"id": "qp", "from": "q", "to": "p", "oneway": True},
                                                  {"from": "p", "to": "r"}, {"from": "r", "to": "q"}]}}
    net = RoadNetwork(parse_scenario(doc))
    segs = section_segments(net)
    gap = PARALLEL_GAP * 20.0
    pq, qp = segs[net.section_index["pq"]], segs[net.section_index["qp"]]
    assert np.allclose(pq[:, 1], -gap / 2) and np.allclose(qp[:, 1], gap / 2)  # apart by the gap, across the line
    assert np.allclose(pq[:, 0], [0, 20]) and np.allclose(qp[:, 0], [20, 0])
    assert np.allclose(segs[net.section_index["p-r"]], [[0, 0], [10, 10]])  # alone between its nodes: not moved


def test_demand_entries_that_do_not_count_as_written_are_named():
    """A pair with share 0 was dropped and a pair listed twice summed, silently: check and the summary say so."""
    from robotraffic.layout_checks import demand_notes
    from robotraffic.report import demand_sentence
    from robotraffic.scenario import parse_scenario

    doc = _grid_doc(0.0)
    doc["demand"] += [{"from": "W", "to": "E", "share": 1}, {"from": "N", "to": "W", "share": 0}]
    sc = parse_scenario(doc)
    notes = demand_notes(sc)
    assert notes == ["demand[6]: W -> E is listed again (also demand[0]): the shares of the pair are summed",
                     "demand[7]: N -> W has share 0: it carries no trips and is left out"]
    assert len(sc.od_pairs()) == 6 and dict(((a, b), s) for a, b, s in sc.od_pairs())[("W", "E")] == pytest.approx(7 / 15)
    assert "listed again" in demand_sentence(sc) and "share 0" in demand_sentence(sc)
    assert demand_notes(parse_scenario(_grid_doc(0.0))) == []


def test_python_api_grid_errors_name_the_grid_not_a_command_line_option():
    """robotraffic.sweep(grid={...}) with a bad key or value said '--set simulation.arrival_rat=0.1: ...', an
    option its user never typed; the command line keeps its --set wording."""
    import os

    from robotraffic import sweep
    from robotraffic.errors import ScenarioError
    from robotraffic.scenario import load_scenario

    sc = load_scenario(os.path.join(os.path.dirname(os.path.dirname(__file__)), "scenarios", "paper-four-docks.yaml"))
    with pytest.raises(ScenarioError) as e:
        sweep(sc, {"simulation.arrival_rat": [0.1]}, replications=1)
    assert e.value.one_line().startswith("grid['simulation.arrival_rat']: unknown key")  # whatever its values
    with pytest.raises(ScenarioError) as e:
        sweep(sc, {"simulation.arrival_rate": [-1]}, replications=1)
    assert "grid['simulation.arrival_rate'] = -1: must be greater than 0" in e.value.one_line()
    assert "--set" not in e.value.one_line()


def test_validation_frame_is_validation_csv_as_a_dataframe(tmp_path, capsys):
    """Validation.table was a dict of arrays; frame() gives validation.csv's rows and columns as pandas reads them."""
    import os

    import pandas as pd
    from helpers import run_cli

    from robotraffic import RoadNetwork, analytic_loads, load_scenario, simulate, validate
    from robotraffic.validation import VALIDATION_COLUMNS

    path = os.path.join(os.path.dirname(os.path.dirname(__file__)), "scenarios", "paper-four-docks.yaml")
    sc = load_scenario(path)
    net = RoadNetwork(sc)
    v = validate(sc, net, simulate(sc, net), analytic_loads(sc, net))
    f = v.frame()
    assert list(f.columns) == VALIDATION_COLUMNS and len(f) == len(v.rows)
    code, _, se = run_cli(capsys, "run", path, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    csv = pd.read_csv(tmp_path / "r" / "validation.csv")
    assert len(csv) == len(f)
    assert np.allclose(csv["xi_empirical"].to_numpy(), f["xi_empirical"].astype(float).to_numpy(), atol=1e-9)
    assert (csv["trips"].to_numpy() == f["trips"].astype(int).to_numpy()).all()


def test_a_sweep_over_words_draws_markers_per_value_not_a_line_between_them(tmp_path, monkeypatch):
    """traffic_control=avoid-deadlocks,hold-and-wait was drawn as a line from one control to the other, as if
    there were values between them: each value is a place on the axis, the groups side by side, no line."""
    import pandas as pd

    from robotraffic.report import sweep_report
    from robotraffic.report.figures import plt

    rows = [{"point": i, "simulation.traffic_control": c, "simulation.arrival_rate": r, "replications": 3,
             "mean_wait_mean": 1.0 + i, "mean_wait_ci_low": 0.5 + i, "mean_wait_ci_high": 1.5 + i}
            for i, (c, r) in enumerate([(c, r) for c in ("avoid-deadlocks", "hold-and-wait") for r in (0.05, 0.1)])]
    summary = pd.DataFrame(rows).astype({"simulation.traffic_control": "string"})
    made = []
    monkeypatch.setattr(plt, "close", lambda fig: made.append(fig))
    sweep_report._figure(tmp_path / "w.png", summary, ["simulation.traffic_control", "simulation.arrival_rate"],
                         "mean_wait")
    ax = made[-1].axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["avoid-deadlocks", "hold-and-wait"]
    data = [ln for ln in ax.get_lines() if ln.get_marker() == "o"]
    assert data and all(ln.get_linestyle() == "None" for ln in data)
    xs = sorted(float(x) for ln in data for x in ln.get_xdata())
    assert np.allclose(xs, [-0.06, 0.06, 0.94, 1.06])  # at 0 and 1, each group dodged by ±0.06
    # numbers stay a line
    num = pd.DataFrame([{**r, "simulation.traffic_control": 0.1 * (k + 1)} for k, r in enumerate(rows)])
    sweep_report._figure(tmp_path / "n.png", num, ["simulation.traffic_control"], "mean_wait")
    assert any(ln.get_linestyle() == "-" for ln in made[-1].axes[0].get_lines())


# ---------------------------------------------------------------- stranger C: large layouts
def test_the_fixed_point_keeps_its_stored_states_within_a_bound_and_gives_the_same_numbers(monkeypatch):
    """Each pair's decisions kept every state they built from iterate to iterate: 24 GB by the third iterate on a
    stranger's four grids joined by single-lane bridges (the OOM killer ended it). Past KEEP_STATES a pair's states
    are freed after its enumeration and built again — the same numbers, exact and sampled pairs alike."""
    from robotraffic.generators import hall_document
    from robotraffic.loads.congestion import fixed_point, predict_congestion
    from robotraffic.loads.congestion import decisions as D
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario

    doc = hall_document(3, 3, lanes=2)
    doc["simulation"] = {**doc.get("simulation", {}), "mode": "open", "arrival_rate": 0.75}
    sc = parse_scenario(doc)
    net = RoadNetwork(sc)
    made = []

    class Recorded(D._Decisions):
        def __init__(self, *a, **k):
            super().__init__(*a, **k)
            made.append(self)

    monkeypatch.setattr(fixed_point, "_Decisions", Recorded)
    runs = {}
    for keep in (10**9, 300):
        monkeypatch.setattr(fixed_point, "KEEP_STATES", keep)
        made.clear()
        # max_states 60: some pairs are sampled (Monte Carlo), the others enumerated
        runs[keep] = predict_congestion(sc, net, max_states=60, samples=2_000, max_iter=8)
        held = sum(d.kept_states() for d in made)
        if keep == 300:
            assert held <= 300
        else:
            assert held > 300  # kept without a bound: the bound above is a real one
    a, b = runs[10**9], runs[300]
    assert {od.method for od in a.per_od} == {"exact", "monte-carlo"}
    assert np.array_equal(a.q, b.q) and np.array_equal(a.trip_time, b.trip_time)
    assert all(np.array_equal(x.node_xi, y.node_xi) for x, y in zip(a.per_od, b.per_od))


def test_the_summary_lists_the_largest_pairs_and_counts_the_rest(monkeypatch):
    """A fleet of 40 docks has 1,560 pairs: the summary's table of them ran to 1,600 lines ahead of the results.
    Past PAIR_ROWS it lists the largest shares and says how many more (every pair in loads_meta.csv)."""
    from robotraffic import report
    from robotraffic.loads import analytic_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario

    sc = parse_scenario(_grid_doc(0.0))
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    monkeypatch.setattr(report, "PAIR_ROWS", 4)
    text = report.loads_markdown(sc, net, res, None)
    rows = [r for r in text.splitlines() if r.startswith("| ") and r.count("|") == 9 and "origin" not in r]
    assert [(r.split("|")[1].strip(), r.split("|")[2].strip()) for r in rows] == [
        ("W", "E"), ("E", "W"), ("Sd", "N"), ("E", "Sd")]  # shares 6, 3, 2, 1.5 of 14
    assert "… and 2 more pairs" in text and "In all 6 pairs: 6 exact." in text
    monkeypatch.setattr(report, "PAIR_ROWS", 40)
    assert "more pairs" not in report.loads_markdown(sc, net, res, None)


def test_absurd_rates_and_options_are_refused_in_one_line(tmp_path, capsys):
    """arrival_rate 1e308 passed (numpy overflow warnings on the terminal, exit 0); --metric without
    --target-halfwidth was ignored; a 1e300 s duration printed a 300-digit hop count; --workers 100000 said
    '100000 worker(s)' for two runs."""
    import os

    from helpers import run_cli

    paper = os.path.join(os.path.dirname(os.path.dirname(__file__)), "scenarios", "paper-four-docks.yaml")
    code, _, se = run_cli(capsys, "sweep", paper, "--set", "simulation.arrival_rate=1e308,0.1", "--out", tmp_path / "a")
    assert code == 2 and "--set simulation.arrival_rate=1e+308: must be less than or equal to 1000" in se
    assert "Warning" not in se and len(se.strip().splitlines()) == 1
    code, _, se = run_cli(capsys, "sweep", paper, "--set", "simulation.arrival_rate=0.05", "--metric", "p95_wait",
                          "--out", tmp_path / "b")
    assert code == 2 and "--metric: applies only with --target-halfwidth" in se
    import yaml

    doc = yaml.safe_load(open(paper))
    doc["simulation"]["duration"] = 1e300
    f = tmp_path / "huge.yaml"
    f.write_text(yaml.safe_dump(doc))
    code, _, se = run_cli(capsys, "run", f, "--out", tmp_path / "c")
    assert code == 2 and "hops per replication > limits.max_hops" in se
    import re

    assert not re.search(r"\d[\d,]{20,}", se) and "e+298 hops" in se  # no 300-digit number
    code, _, se = run_cli(capsys, "sweep", paper, "--set", "simulation.arrival_rate=0.05", "--replications", "2",
                          "--workers", "100000", "--no-figures", "--out", tmp_path / "d")
    assert code == 0, se
    assert "Executor local, 2 worker(s)" in (tmp_path / "d" / "summary.md").read_text()


def _line_of_docks(n: int, spacing: float = 16.0) -> dict:
    """A corridor: n crossings on a line, a dock 10 m off each (stranger C's 640 m × 24 m corridor, shorter)."""
    nodes = [{"id": f"c{i}", "x": spacing * i, "y": 0} for i in range(n)]
    nodes += [{"id": f"D{i}", "x": spacing * i, "y": 10 if i % 2 else -10, "kind": "dock"} for i in range(n)]
    edges = [{"from": f"c{i}", "to": f"c{i + 1}"} for i in range(n - 1)]
    edges += [{"from": f"c{i}", "to": f"D{i}"} for i in range(n)]
    return {"name": "corridor", "network": {"nodes": nodes, "edges": edges}}


def test_maps_of_large_and_elongated_layouts_stay_readable(tmp_path):
    """665 labels ran together into bands on a 25 × 25 grid, and a 640 m × 24 m corridor was a line across a square
    frame: past LABEL_NODES only the docks are labelled (the map says so), markers shrink with the node count, an
    elongated layout gets a figure of its shape and, past STRETCH_RATIO, its short axis stretched (said on the map).
    A layout of ordinary shape keeps the usual figure."""
    from robotraffic.network import RoadNetwork
    from robotraffic.report import figures as F
    from robotraffic.scenario import parse_scenario

    small = RoadNetwork(parse_scenario(_line_of_docks(8, spacing=3.0)))  # 21 m × 20 m: ordinary
    assert F.map_figsize(small) == F.MAP_FIGSIZE and F.map_labels(small) == (list(range(16)), "")
    assert F.marker_scale(small) == 1.0
    big = RoadNetwork(parse_scenario(_line_of_docks(70)))  # 140 nodes, 1,104 m × 20 m
    labelled, note = F.map_labels(big)
    assert [big.node_ids[i] for i in labelled] == [f"D{i}" for i in range(70)] and "70 docks only (140 nodes)" in note
    assert F.marker_scale(big) == pytest.approx(np.sqrt(150 / 140) if 140 > 150 else 1.0)
    w, h = F.map_figsize(big)
    assert w == 7.5 and h == pytest.approx(2.2 + 2.2)  # an axes of the shortest height, plus the title and legend
    seen = []
    real_save = F.save

    def keep(fig, path, **kw):
        seen.append(fig)
        real_save(fig, path, **kw)

    F.save, saved_save = keep, F.save
    try:
        F.loads_map(tmp_path / "m.png", parse_scenario(_line_of_docks(70)), big, np.linspace(0, 1, big.n_nodes),
                    np.linspace(0, 1, big.n_sections), "corridor")
    finally:
        F.save = saved_save
    texts = {t.get_gid(): t.get_text() for t in seen[0].axes[0].texts if t.get_gid() in ("label-note", "scale-note")}
    assert texts == {"label-note": note, "scale-note": "not to scale: y stretched"}
    assert len([t for t in seen[0].axes[0].texts if t.get_gid() == "node-label"]) == 70
    from PIL import Image

    assert Image.open(tmp_path / "m.png").size[1] < 0.7 * Image.open(tmp_path / "m.png").size[0]
    assert F.marker_scale(RoadNetwork(parse_scenario(_line_of_docks(300)))) == pytest.approx(np.sqrt(150 / 600))


def test_a_map_is_shaped_by_what_it_draws_obstacles_and_landmarks_included():
    """The paper's constriction (nodes on a 20 m line, walls and landmarks 6 m off it) was drawn stretched as if
    the layout were the line: its shape counts the obstacles and landmarks, so it keeps the usual figure."""
    import os

    from robotraffic.network import RoadNetwork
    from robotraffic.report import figures as F
    from robotraffic.scenario import load_scenario

    root = os.path.dirname(os.path.dirname(__file__))
    sc = load_scenario(os.path.join(root, "scenarios", "paper-constriction.yaml"))
    net = RoadNetwork(sc)
    assert F._map_shape(net) < F.STRETCH_RATIO  # the nodes alone: a line
    assert F.map_figsize(net, sc) == F.MAP_FIGSIZE and F.STRETCH_RATIO <= F._map_shape(net, sc)


# ---------------------------------------------------------------- stranger D: a distribution centre with capacity-1 docks
def test_a_robot_idle_on_a_capacity_dock_is_named_as_such_not_as_a_circular_wait(tmp_path, capsys):
    """40 robots spread over the docks put robot 10 on DN80, a capacity-1 dock no task starts from: it stayed idle
    there while robot 1, bound for DN80, queued — reported as '2 robots waiting on each other'. The gridlock now says
    who queues behind which idle robot, and check says why before any run."""
    import os

    from helpers import run_cli

    src = os.path.join(os.path.dirname(__file__), "data", "dc_capacity.yaml")
    code, so, _ = run_cli(capsys, "check", src)
    assert code == 0 and "'DN80' has capacity 1 and a robot starts there, but no task starts from it" in so
    code, _, se = run_cli(capsys, "run", src, "--out", tmp_path / "r", "--no-figures")
    assert code == 0
    line = next(x for x in se.splitlines() if "replication 0: halted by a gridlock" in x)
    assert "queued behind idle robot 10 at DN80" in line and "waiting on each other" not in line


def test_a_sweep_point_with_runs_without_trips_says_so_and_its_interval_reads_right():
    """'12.89 (0.00, 4249989.61)' — a positive lower end printed 0.00 beside the text's '(0, ∞)' — and '62.06' with
    no interval for a point of 3 replications of which 2 had no trip: small ends in significant digits, and the
    runs that had trips named. The single run's batch-means interval is that run's, not replication 0's."""
    import pandas as pd

    from robotraffic.report.sweep_report import _mean_ci
    from robotraffic.sweep import positive_interval, summarise

    lo, hi = positive_interval(np.array([0.01, 25.0, 13.66]))
    text = _mean_ci({"mean_wait_mean": 12.89, "mean_wait_ci_low": lo, "mean_wait_ci_high": hi, "replications": 3},
                    "mean_wait", 3)
    assert "(0.00," not in text and f"({lo:.3g}," in text and "runs had trips" not in text
    assert _mean_ci({"mean_wait_mean": 62.06, "mean_wait_ci_low": np.nan, "mean_wait_ci_high": np.nan,
                     "replications": 3}, "mean_wait", 1) == "62.06 [1 of 3 runs had trips]"
    from robotraffic.sweep import METRICS

    runs = pd.DataFrame([{"point": 0, "k": 1, "replication": r, **{m: 0.0 for m in METRICS},
                          "mean_wait": (np.nan if r != 2 else 4.0), "halt_reason": ""} for r in range(3)])
    waits = {(0, 2): np.linspace(1.0, 7.0, 400), (0, 0): np.zeros(0)}
    row = summarise(runs, ["k"], waits).iloc[0]
    assert np.isfinite(row["mean_wait_ci_low"]) and row["mean_wait_ci_low"] < 4.0 < row["mean_wait_ci_high"]


def test_landmark_advice_does_not_count_a_landmark_behind_a_wall_as_in_view():
    """A tunnel section M100-M125 with LM4 3 m off it behind an obstacle: the advice said 'LM3, LM4 are in reach but
    give no good fix' — LM4 gives no fix at all there (the wall hides it). In view means within range and
    unobstructed from at least half of the section (Visibility, the same test the fixes use)."""
    from robotraffic import RoadNetwork
    from robotraffic.planning import _add_landmark
    from robotraffic.scenario import RobotConfig, parse_scenario

    def sc(obstacles):
        return parse_scenario({"network": {
            "nodes": [{"id": "M100", "x": 100, "y": 7.5, "kind": "dock"}, {"id": "M125", "x": 125, "y": 7.5, "kind": "dock"}],
            "edges": [{"from": "M100", "to": "M125"}], "obstacles": obstacles,
            "landmarks": [{"id": "LM3", "x": 112, "y": 2}, {"id": "LM4", "x": 120, "y": 15}]}})

    robot = RobotConfig()
    wall = [[[110, 9.5], [130, 9.5], [130, 12], [110, 12]]]
    open_, walled = sc([]), sc(wall)
    net = RoadNetwork(open_)
    assert "crosses those of LM3, LM4" in _add_landmark(open_, net, net.sections[0], robot)  # both in view
    text = _add_landmark(walled, RoadNetwork(walled), RoadNetwork(walled).sections[0], robot)
    assert text.startswith("add a second landmark in view of section M100-M125") and "only LM3 is in view" in text
    assert "LM4 within 30 m of it but out of view" in text


def test_sweep_figures_mark_the_points_where_runs_froze(tmp_path, monkeypatch):
    """hold-and-wait points whose runs all froze were drawn like any other (fleet-size marks them): a red cross."""
    import pandas as pd

    from robotraffic.report import sweep_report
    from robotraffic.report.figures import plt

    rows = [{"point": i, "simulation.arrival_rate": r, "replications": 3, "frozen_runs": f,
             "mean_wait_mean": 1.0 + i, "mean_wait_ci_low": 0.5 + i, "mean_wait_ci_high": 1.5 + i}
            for i, (r, f) in enumerate([(0.05, 0), (0.1, 0), (0.2, 3)])]
    made = []
    monkeypatch.setattr(plt, "close", lambda fig: made.append(fig))
    sweep_report._figure(tmp_path / "w.png", pd.DataFrame(rows), ["simulation.arrival_rate"], "mean_wait")
    ax = made[-1].axes[0]
    crosses = [c for c in ax.collections if c.get_label().startswith("runs froze")]
    assert len(crosses) == 1 and np.allclose(crosses[0].get_offsets(), [[0.2, 3.0]])


def test_the_docks_table_breaks_ties_by_passes(tmp_path, capsys):
    """Places without a capacity were ranked by robots present alone: at 0.000 (an origin's robots leave at once) an
    unused waypoint was listed and the busiest origin left out. Ties as shown go to the busier by passes/h."""
    import os

    from helpers import run_cli

    src = os.path.join(os.path.dirname(os.path.dirname(__file__)), "scenarios", "paper-production.yaml")
    code, _, se = run_cli(capsys, "run", src, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, se
    text = (tmp_path / "r" / "summary.md").read_text().split("Docks and other places without a capacity")[1]
    rows = [r.strip("|").split("|") for r in text.split("\n\n")[1].splitlines()[2:]]
    keys = [(-float(r[2]), -float(r[3])) for r in rows]
    assert keys == sorted(keys) and len({k[0] for k in keys}) < len(keys)  # ordered, and there are ties


def test_an_interrupted_sweep_names_the_points_that_never_ran():
    """The interrupted sweep's summary said 'interrupted' but not which points had no run (both 200-robot points)."""
    from types import SimpleNamespace

    import pandas as pd

    from robotraffic.report.sweep_report import _never_ran

    grid = {"simulation.fleet.robots": [50, 200], "simulation.traffic_control": ["avoid-deadlocks", "hold-and-wait"]}
    res = SimpleNamespace(keys=list(grid), grid=grid, runs=pd.DataFrame({"point": [0, 0, 1]}),
                          failures=pd.DataFrame(columns=["point"]))
    assert _never_ran(res) == ("; no run finished at points 2 (simulation.fleet.robots=200, "
                               "simulation.traffic_control=avoid-deadlocks); 3 (simulation.fleet.robots=200, "
                               "simulation.traffic_control=hold-and-wait)")
    res.runs = pd.DataFrame({"point": [0, 1, 2, 3]})
    assert _never_ran(res) == ""
