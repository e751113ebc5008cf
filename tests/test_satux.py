"""Saturation and model verdicts said plainly (stranger-test defects after issue 11).

One test per item: a work estimate above limits.max_hops refused up front; saturation on stderr and
in the summary's first lines; the terminal verdict naming the routing's model; the congestion
section under other routings; the note outside the validated utilisation range; the progress of
the congestion fixed point.
"""

from __future__ import annotations

import csv
import math
from types import SimpleNamespace

import pytest
import yaml

from conftest import SCENARIOS
from helpers import run_cli
from helpers import write_yaml as write

TWO = SCENARIOS / "paper-two-docks.yaml"
FOUR = SCENARIOS / "paper-four-docks.yaml"


def _doc(path, **simulation):
    d = yaml.safe_load(path.read_text())
    d["simulation"] = {**d.get("simulation", {}), **simulation}
    return d


def _warnings(err: str) -> list[str]:
    return [ln for ln in err.splitlines() if ln.startswith("robotraffic: warning:")]


def _rows(path) -> list[dict]:
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


# 1. a mistyped rate is refused before any work

@pytest.mark.parametrize("simulation,field", [
    ({"duration": 36000, "arrival_rate": 1000}, "simulation.arrival_rate × simulation.duration"),  # the stranger's r1000.yaml
    ({"trips": 100_000, "arrival_rate": 0.1}, "simulation.trips"),
])
def test_a_work_estimate_above_max_hops_is_refused_up_front(tmp_path, capsys, simulation, field):
    from robotraffic.cli import work_estimate
    from robotraffic.scenario import parse_scenario

    d = _doc(TWO, **simulation)
    d["limits"] = {"max_hops": 100_000}
    f = write(tmp_path, d)
    hops, _ = work_estimate(parse_scenario(d))
    # A -> l -> C: 2 sections per trip
    expected = 2 * (simulation.get("trips") or simulation["arrival_rate"] * simulation["duration"])
    assert hops == pytest.approx(expected)
    for cmd in (["run", f], ["sweep", f, "--set", "seed=1,2"]):
        code, out, err = run_cli(capsys, *cmd, "--out", tmp_path / "o", "--no-figures")
        lines = err.strip().splitlines()
        assert code == 2 and len(lines) == 1, err
        assert lines[0].startswith(f"robotraffic: error: {f}: {field}: ")
        assert f"about {expected:,.0f} hops per replication > limits.max_hops=100,000" in lines[0]
        assert "raise limits.max_hops" in lines[0]
        assert not (tmp_path / "o").exists()


def test_fleet_size_refuses_the_fleet_size_over_the_limit(tmp_path, capsys):
    d = _doc(FOUR, mode="fleet", duration=3600, fleet={"robots": 2, "backlog": True}, dwell=5)
    d["limits"] = {"max_hops": 1000}
    f = write(tmp_path, d)
    code, out, err = run_cli(capsys, "fleet-size", f, "--robots", "1,8", "--out", tmp_path / "o", "--no-figures")
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1, err
    assert f"{f}: simulation.duration: at --robots 8: 8 robots" in lines[0]
    assert not (tmp_path / "o").exists()


# 2. saturation said on stderr and in the summary's first lines

def test_a_saturated_run_warns_and_the_summary_opens_with_it(tmp_path, capsys):
    sim = {"duration": 300, "warmup": 0, "arrival_rate": 2.0, "routing": "shortest-unless-occupied"}
    f = write(tmp_path, _doc(TWO, **sim))
    code, out, err = run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    trips = _rows(tmp_path / "r" / "trips.csv")
    done = sum(1 for t in trips if t["arrive"] != "")
    left = len(trips) - done
    # capacity bound: every trip leaves A by one of its single-lane sections (20 m, 14.1 m, 14.1 m at 1 m/s),
    # each holding one robot at a time, so at most 300 s x (1/20 + 2/14.14) trips (+3 in flight) leave A
    assert done <= 300 * (1 / 20 + 2 / math.hypot(10, 10)) + 3
    warn = _warnings(err)
    sim_warn = [w for w in warn if "the simulation is saturated" in w]
    assert len(sim_warn) == 1, warn
    assert f"{done} delivered in that time" in sim_warn[0] and f"{left} unfinished at the end" in sim_warn[0]
    fp = [w for w in warn if "congestion fixed point is saturated" in w]
    assert len(fp) == 1, warn
    statuses = {r["status"] for r in _rows(tmp_path / "r" / "congestion_pairs.csv")}
    assert any("saturated" in s for s in statuses)
    head = (tmp_path / "r" / "summary.md").read_text().split("## Analytic loads")[0]
    assert "**Warning: The simulation is saturated" in head
    assert "**Warning: The congestion fixed point is saturated" in head
    # the same scenario in light traffic: no warning
    f2 = write(tmp_path, _doc(TWO, **{**sim, "arrival_rate": 0.005, "duration": 2000}), "light.yaml")
    code, out, err = run_cli(capsys, "run", f2, "--out", tmp_path / "l", "--no-figures")
    assert code == 0 and not _warnings(err), err
    assert "**Warning" not in (tmp_path / "l" / "summary.md").read_text().split("## Analytic loads")[0]


def test_a_fleet_that_cannot_keep_up_warns(tmp_path, capsys):
    sim = {"mode": "fleet", "fleet": {"robots": 1}, "dwell": 5, "duration": 2000, "warmup": 0, "arrival_rate": 0.1}
    f = write(tmp_path, _doc(FOUR, **sim))
    code, out, err = run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    served = sum(int(r["tasks_served"]) for r in _rows(tmp_path / "r" / "sim_meta.csv"))
    # one robot: every task takes its dwell and at least 20 m at 1 m/s (the nearest docks are 20 m apart via
    # a crossing), so it serves at most 2000 / 25 = 80 tasks of the ~200 that arrive
    assert served <= 2000 / 25
    warn = [w for w in _warnings(err) if "the fleet is saturated" in w]
    assert len(warn) == 1 and f"{served} were delivered in that time" in warn[0], err
    assert "**Warning: The fleet is saturated" in (tmp_path / "r" / "summary.md").read_text().split("## Analytic")[0]
    f2 = write(tmp_path, _doc(FOUR, **{**sim, "arrival_rate": 0.002}), "light.yaml")
    code, out, err = run_cli(capsys, "run", f2, "--out", tmp_path / "l", "--no-figures")
    assert code == 0 and not [w for w in _warnings(err) if "saturated" in w], err


def test_a_sweep_marks_the_saturated_points_in_its_main_table(tmp_path, capsys):
    f = write(tmp_path, _doc(TWO, duration=300, warmup=0, arrival_rate=0.005))
    code, out, err = run_cli(capsys, "sweep", f, "--set", "simulation.arrival_rate=0.005,2", "--replications", "1",
                             "--out", tmp_path / "s", "--no-figures")
    assert code == 0, err
    runs = {r["simulation.arrival_rate"]: r for r in _rows(tmp_path / "s" / "sweep.csv")}
    warn = _warnings(err)
    assert len([w for w in warn if "point 1 (simulation.arrival_rate=2" in w and "saturated" in w]) == 1, warn
    assert not [w for w in warn if "point 0 " in w], warn
    text = (tmp_path / "s" / "summary.md").read_text()
    table = [ln for ln in text.splitlines() if ln.startswith("| 0 |") or ln.startswith("| 1 |")][:2]
    busy = runs["2.0"] if "2.0" in runs else runs["2"]
    share = int(busy["tasks_served"]) / int(busy["tasks_offered"])  # delivered / offered, as run counts it
    assert share < 0.9
    assert f"| {100 * share:.0f} % | **simulation" in table[1], table
    assert table[0].endswith("| — | 0 |"), table
    assert "**Warning: saturated at point 1" in text


# 3. the terminal verdict names the routing's model

def _node_mae(rows, col):
    """Node rows without the structural zeros (simulated 0 and every model's ξ 0: docs/loads.md)."""
    models = ("xi_analytic", "xi_shortest", "xi_congestion", "xi_congestion_measured")
    node = [r for r in rows if r["element_type"] == "node"
            and not (float(r["xi_empirical"]) == 0 and all(r[m] == "" or float(r[m]) == 0 for m in models))]
    return sum(abs(float(r[col]) - float(r["xi_empirical"])) for r in node) / len(node), node


def test_the_terminal_verdict_names_the_routings_model_beside_the_exact_test(tmp_path, capsys):
    f = write(tmp_path, _doc(FOUR, duration=20000, routing="shortest-unless-occupied"))
    code, out, err = run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    rows = _rows(tmp_path / "r" / "validation.csv")
    col = "xi_congestion" if all(r["xi_congestion"] != "" for r in rows) else "xi_congestion_measured"
    model = "congestion ξ (fixed point)" if col == "xi_congestion" else "congestion ξ (measured q)"
    mae, node = _node_mae(rows, col)
    ok = sum(1 for r in node if r["within_tolerance"].lower() == "true")
    paper = "agrees" if all(r["agree"].lower() == "true" for r in rows) else "departs"
    line = next(ln for ln in out.splitlines() if "trips completed in all" in ln)
    assert f"validation (shortest-unless-occupied routing): {model} mean error {mae:.4f}" in line, line
    undecided = sum(1 for r in node if r["within_tolerance"].lower() == "undecided")
    assert (f"within ±0.02 on {ok} of the {len(node)} compared node rows ({100 * ok / len(node):.0f} %)" in line
            if undecided < len(node) else
            f"the ±0.02 test cannot tell on any of the {len(node)} compared node rows (too few trips)" in line), line
    assert line.index(model) < line.index(f"the paper's ξ {paper} (exact test)"), line


def test_under_statistical_routing_the_verdict_leads_with_the_papers_exact_test():
    from robotraffic.report.sim_tables import verdict_line
    from robotraffic.validation import Validation

    nan = float("nan")
    table = {"element_type": ["node", "node", "section"], "within_tolerance": [True, False, True],
             "trips": [100, 100, 100], "xi_empirical": [0.5, 0.2, 0.5], "xi_analytic": [0.5, 0.3, 0.5],
             "xi_shortest": [nan] * 3, "xi_congestion": [nan] * 3, "xi_congestion_measured": [nan] * 3,
             "ci_low": [0.4, 0.13, 0.4], "ci_high": [0.6, 0.29, 0.6]}
    v = Validation(rows=[], verdict="agrees", pairs=1, disagreeing=0, min_trips=30, table=table, judged="paper")
    assert verdict_line(v, "statistical") == ("validation: the paper's ξ agrees (exact test); the paper's ξ mean error "
                                              # |0.5-0.5| and |0.3-0.2| -> 0.05; (sqrt(.25/100) + sqrt(.16/100)) / 2
                                              "0.0500 against binomial noise 0.0450, within "
                                              "±0.02 on 1 of the 2 compared node rows (50 %), outside on 1")
    table["within_tolerance"] = ["undecided", "undecided", True]  # nothing told: not "within on 0 %"
    assert verdict_line(v, "statistical").endswith("the ±0.02 test cannot tell on any of the 2 compared node rows "
                                                   "(too few trips)")
    v.pairs = 0
    assert verdict_line(v, "statistical") == ("validation (statistical routing): not enough trips (no pair with 30 trips): simulate longer or "
                                                   "more replications")


# 4. the congestion section under other routings

def test_other_routings_say_the_congestion_model_is_of_another_routing(tmp_path, capsys):
    f = write(tmp_path, _doc(TWO, duration=3000, routing="shortest"))
    code, out, err = run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "r" / "summary.md").read_text()
    part = text.split("## Loads under congestion")[1]
    assert "predicts **shortest-unless-occupied** routing, which this scenario does not use" in part
    assert "Shortest-unless-occupied routing at" not in part
    assert "traffic on the shortest ways departs from the paper's statistical model" in text
    assert "congestion-driven" not in text
    assert "validation (shortest routing): shortest-way loads" in out


# 5. outside the validated range

def _pred(status="converged", u=0.6):
    return SimpleNamespace(status=status, max_utilisation=u, arrival_rate=0.2, iterations=12,
                           saturated=["section direction a->b"] if status == "saturated" else [], kinds=["trip"])


def test_the_range_note_follows_the_validated_utilisation():
    from robotraffic.report.congestion_tables import VALIDATED_UTILISATION, congestion_markdown, congestion_warning

    above, below = VALIDATED_UTILISATION + 0.01, VALIDATED_UTILISATION - 0.01
    assert "outside the range docs/loads.md validates" in congestion_warning(_pred(u=above))
    assert congestion_warning(_pred(u=below)) is None
    assert "**outside the validated range**" in congestion_markdown(_pred(u=above), [], [], None)
    assert "outside the validated range" not in congestion_markdown(_pred(u=below), [], [], None)
    # a busiest utilisation just above the line is not rounded onto it (a stranger read "0.60 … That is above 0.6")
    near = VALIDATED_UTILISATION + 0.0004
    text = congestion_markdown(_pred(u=near), [], [], None)
    assert f"busiest utilisation {near:.4f}." in text and "That is above" in text
    assert f"{near:.4f}" in congestion_warning(_pred(u=near))
    assert f"busiest utilisation {below:.2f}." in congestion_markdown(_pred(u=below), [], [], None)
    assert "saturated" in congestion_warning(_pred("saturated", 1.3)) and "a->b" in congestion_warning(_pred("saturated", 1.3))


def test_loads_warns_where_the_fixed_point_is_past_the_validated_range(tmp_path, capsys):
    from robotraffic.report.congestion_tables import VALIDATED_UTILISATION

    for rate in (0.05, 0.2):  # docs/loads.md: the paper's four docks, predicted busiest 0.14 and 0.58
        f = write(tmp_path, _doc(FOUR, arrival_rate=rate, routing="shortest-unless-occupied"), f"r{rate}.yaml")
        code, out, err = run_cli(capsys, "loads", f, "--out", tmp_path / f"l{rate}", "--no-figures")
        assert code == 0, err
        cong = _rows(tmp_path / f"l{rate}" / "congestion.csv")
        busiest = max(float(r["utilisation"]) for r in cong if r["utilisation"] != "")
        status = _rows(tmp_path / f"l{rate}" / "congestion_pairs.csv")[0]["status"]
        head = (tmp_path / f"l{rate}" / "summary.md").read_text().split("## Analytic loads")[0]
        if status.startswith("converged") and busiest > VALIDATED_UTILISATION:
            assert any("outside the range docs/loads.md validates" in w for w in _warnings(err)), (busiest, err)
            assert "outside the range docs/loads.md validates" in head
        elif status.startswith("converged"):
            assert not _warnings(err), (busiest, err)
        assert (rate, status.startswith("converged"), busiest > VALIDATED_UTILISATION) in (
            (0.05, True, False), (0.2, True, True)), (rate, status, busiest)


# 6. progress

def test_the_congestion_model_has_its_own_progress_and_no_none():
    from rich.progress import Progress

    from robotraffic.cli import _progress
    from robotraffic.scenario import parse_scenario
    from robotraffic.study import study

    calls = []
    st = study(parse_scenario(_doc(FOUR, duration=600)), planning=False, compare_rules=False,
               progress=lambda stage, done, total: calls.append((stage, done, total)))
    cong = [(d, t) for s, d, t in calls if s == "congestion model"]
    assert cong and all(t is not None and 0 < d <= t for d, t in cong)
    assert [d for d, _ in cong] == sorted(d for d, _ in cong)
    assert cong[-1][0] == pytest.approx(st.congestion.iterations)  # the iterates the fixed point made
    prog = Progress(disable=True)
    col = _progress().columns[2]  # the stage's done/total column
    none, some = prog.add_task("planning", total=None), prog.add_task("loads", total=12, completed=5)
    tasks = {t.id: t for t in prog.tasks}
    assert col.render(tasks[none]).plain == ""
    assert col.render(tasks[some]).plain == "5/12"


def test_an_arrival_rate_the_network_cannot_serve_ends_the_run_saturated(tmp_path, capsys):
    """Found by a stranger: 5000 trips/s passed the hop estimate and ran for more than ten minutes,
    as the trips piling up at their origins make every decision dearer. Past limits.max_waiting trips
    in the system the replication ends, halted by saturation, in seconds; below it nothing changes."""
    from robotraffic.scenario import parse_scenario
    from robotraffic.sim import simulate

    d = {"name": "sat", "network": {
        "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 10, "y": 0, "kind": "dock"},
                  {"id": "C", "x": 5, "y": 5, "kind": "dock"}],
        "edges": [{"from": "A", "to": "B", "single_lane": True}, {"from": "B", "to": "C"}, {"from": "A", "to": "C"}]},
        "simulation": {"mode": "open", "arrival_rate": 50, "duration": 1800}, "limits": {"max_waiting": 300}}
    res = simulate(parse_scenario(d))[0]
    assert res.halted and res.halt_reason == "saturation" and res.end_time < 60
    in_system = sum(1 for t in res.trips if t.arrive is None)
    assert in_system >= 299 and any("halted by saturation" in w and "max_waiting=300" in w for w in res.warnings)
    # 0.05 trips/s: never near the limit, the run goes to its end
    d["simulation"]["arrival_rate"] = 0.05
    low = simulate(parse_scenario(d))[0]
    assert not low.halted and low.end_time == 1800
    d["simulation"]["arrival_rate"] = 50
    code, _, err = run_cli(capsys, "run", write(tmp_path, d), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    assert "halted by saturation" in err and "the simulation is saturated" in err
    assert "halted by saturation" in (tmp_path / "r" / "summary.md").read_text()


def test_a_saturated_fixed_point_with_a_backlog_is_the_models_failure_not_the_fleets():
    """Found by a stranger: a 14-robot backlog fleet that ran cleanly was headed "the fleet cannot carry
    this traffic" because the fixed point saturated at the fleet's own task rate. With a backlog nothing
    is offered in excess; the words say the model found no steady state."""
    from robotraffic.report.congestion_tables import congestion_markdown, congestion_warning

    sat = _pred("saturated")
    sat.kinds = ["loaded", "empty"]
    plain, backlog = congestion_warning(sat), congestion_warning(sat, backlog=True)
    assert "not for certain that the network cannot carry it" in plain and "saturated at 0.2 tasks/s" in plain
    assert "cannot carry" not in backlog and "no steady state" in backlog and "fleet's own task rate (0.2 tasks/s)" in backlog
    assert "the simulation is the reference" in congestion_markdown(sat, [], [], None, backlog=True)
    assert "simulate it (`robotraffic run`) to know" in congestion_markdown(sat, [], [], None)
    # a run whose own simulation carried the traffic: the model failed, said so
    assert "the model failed first, not the network" in congestion_warning(sat, carried=True)
    assert "the simulation saturates as well" in congestion_warning(sat, carried=False)
    one = _pred("saturated")
    one.arrival_rate = 1
    assert "saturated at 1 trip/s" in congestion_warning(one)


def test_a_sweep_counts_runs_halted_by_saturation_apart_from_frozen_ones(tmp_path, capsys):
    """Left by the last session: a sweep counted runs halted by saturation among the runs that froze
    ("gridlock, or halted"), though nothing gridlocked. sweep.csv now names the halt reason, the
    summary counts ``saturated_runs`` apart from ``frozen_runs`` and says which warning applies."""
    import pandas as pd

    d = {"name": "sat", "network": {
        "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 10, "y": 0, "kind": "dock"},
                  {"id": "C", "x": 5, "y": 5, "kind": "dock"}],
        "edges": [{"from": "A", "to": "B", "single_lane": True}, {"from": "B", "to": "C"}, {"from": "A", "to": "C"}]},
        "simulation": {"mode": "open", "arrival_rate": 0.05, "duration": 600, "replications": 2},
        "limits": {"max_waiting": 300}}
    code, _, err = run_cli(capsys, "sweep", write(tmp_path, d), "--set", "simulation.arrival_rate=0.05,50",
                           "--out", tmp_path / "s", "--no-figures")
    assert code == 0, err
    runs = pd.read_csv(tmp_path / "s" / "sweep.csv", keep_default_na=False)
    high = runs[runs["simulation.arrival_rate"] == 50]
    low = runs[runs["simulation.arrival_rate"] == 0.05]
    assert list(high["halt_reason"]) == ["saturation", "saturation"] and (high["halted"] == 1).all()
    assert list(low["halt_reason"]) == ["", ""] and (low["halted"] == 0).all()
    summary = pd.read_csv(tmp_path / "s" / "sweep_summary.csv")
    assert list(summary["saturated_runs"]) == [0, 2] and list(summary["frozen_runs"]) == [0, 0]
    text = (tmp_path / "s" / "summary.md").read_text()
    assert "runs halted by saturation" in text and "runs froze" not in text
    assert "2 of 2 runs halted by saturation" in err
