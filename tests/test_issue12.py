"""Issue 12: results a reader can trust (checks that hold, one-line errors, honest figures and tables)."""

from __future__ import annotations

import csv

import re

import pytest
import yaml

from conftest import SCENARIOS
from helpers import ONE_LINE, run_cli
from helpers import write_yaml as write

PAPER = SCENARIOS / "paper-two-docks.yaml"


def fleet_doc(nodes, edges, demand, **fleet):
    return {
        "name": "f",
        "network": {"nodes": [{"id": n[0], "x": n[1], "y": n[2], "kind": n[3] if len(n) > 3 else "crossing"}
                              for n in nodes], "edges": edges},
        "demand": demand,
        "simulation": {"mode": "fleet", "duration": 2000, "fleet": {"robots": 3, **fleet}},
    }


# ----------------------------------------------------------------------------- 10: check covers empty trips


TRAP = fleet_doc(
    [("A", 0, 0, "dock"), ("B", 20, 0, "dock"), ("T", 10, 10, "dock"), ("c", 10, 0)],
    [{"from": "A", "to": "c"}, {"from": "c", "to": "B"}, {"from": "c", "to": "T", "oneway": True}],
    [{"from": "A", "to": "B"}, {"from": "A", "to": "T"}],
    start=["A"],
)
ISOLATED = fleet_doc(
    [("A", 0, 0, "dock"), ("B", 20, 0, "dock"), ("Z", 50, 50, "dock"), ("Y", 60, 50, "dock"), ("c", 10, 0)],
    [{"from": "A", "to": "c"}, {"from": "c", "to": "B"}, {"from": "Z", "to": "Y"}],
    [{"from": "A", "to": "B"}],
)


@pytest.mark.parametrize("doc, path, node", [
    (TRAP, "demand.1.to", "'T'"),                 # a dock that can be entered but not left
    (ISOLATED, "simulation.fleet.start", "'Z'"),  # an isolated dock under start: spread
])
def test_check_refuses_docks_a_robot_cannot_leave_for_an_origin(doc, path, node, tmp_path, capsys):
    f = write(tmp_path, doc)
    code, _, err = run_cli(capsys, "check", f)
    assert code == 2
    assert ONE_LINE.match(err), err
    assert f"{f}: {path}: " in err and node in err and "'A'" in err
    code, _, err = run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")
    assert code == 2 and "internal error" not in err
    assert not (tmp_path / "r").exists()


def test_the_same_layouts_are_fine_in_open_mode_and_with_a_leavable_start(tmp_path, capsys):
    d = yaml.safe_load(yaml.safe_dump(ISOLATED))
    d["simulation"]["mode"] = "open"  # open mode: robots appear at the origin, no empty trips
    assert run_cli(capsys, "check", write(tmp_path, d))[0] == 0
    d = yaml.safe_load(yaml.safe_dump(ISOLATED))
    d["simulation"]["fleet"]["start"] = ["A", "B"]
    assert run_cli(capsys, "check", write(tmp_path, d))[0] == 0


# ----------------------------------------------------------------------------- 11: options like file fields


@pytest.mark.parametrize("args, option", [
    (["run", PAPER, "--seed", "-1"], "--seed"),
    (["run", PAPER, "--seed", "abc"], "--seed"),
    (["run", PAPER, "--replications", "0"], "--replications"),
    (["run", PAPER, "--workers", "0"], "--workers"),
    (["run", PAPER, "--bogus"], "--bogus"),
    (["loads", PAPER, "--out"], "--out"),
    (["sweep", PAPER, "--set", "simulation.arrival_rate=0.1", "--replications", "0"], "--replications"),
    (["sweep", PAPER, "--set", "simulation.arrival_rate=0.1", "--max-replications", "1"], "--max-replications"),
    (["sweep", PAPER, "--set", "simulation.arrival_rate=0.1", "--target-halfwidth", "-1"], "--target-halfwidth"),
    (["sweep", PAPER], "--set"),
    (["fleet-size", SCENARIOS / "warehouse.yaml", "--robots", "2", "--replications", "0"], "--replications"),
    (["fleet-size", SCENARIOS / "warehouse.yaml", "--robots", "2", "--workers", "-3"], "--workers"),
    (["plan-landmarks", PAPER, "--budget", "0"], "--budget"),
])
def test_bad_options_are_one_line_exit_2_naming_the_option(args, option, tmp_path, capsys):
    code, out, err = run_cli(capsys, *args, *([] if args[-1] == "--out" else ["--out", tmp_path / "r"]))
    assert code == 2, err
    assert ONE_LINE.match(err), err
    assert f": {option}: " in err
    assert str(args[1]) in err
    assert not (tmp_path / "r").exists()


def test_out_must_not_replace_a_file(tmp_path, capsys):
    f = tmp_path / "precious.txt"
    f.write_text("keep me")
    code, _, err = run_cli(capsys, "loads", PAPER, "--out", f)
    assert code == 2 and ONE_LINE.match(err) and ": --out: " in err
    assert f.read_text() == "keep me"


def test_valid_overrides_still_apply(tmp_path, capsys):
    code, _, err = run_cli(capsys, "run", PAPER, "--seed", "5", "--replications", "2", "--out", tmp_path / "r",
                           "--no-figures")
    assert code == 0, err
    import json

    import pandas as pd

    assert json.loads((tmp_path / "r" / "manifest.json").read_text())["seed"] == 5
    assert list(pd.read_csv(tmp_path / "r" / "sim_meta.csv")["replication"]) == [0, 1]


# ----------------------------------------------------------------------------- 7: grid values sorted as numbers


def test_sweep_grid_values_sort_as_numbers(tmp_path, capsys):
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": 60}
    f = write(tmp_path, d)
    code, _, err = run_cli(capsys, "sweep", f, "--set", "seed=16,2,1,12,4", "--out", tmp_path / "s", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "s" / "summary.md").read_text()
    assert "seed ∈ {1, 2, 4, 12, 16}" in text


# ----------------------------------------------------------------------------- 12: demand [] stated


def test_summary_says_when_demand_is_every_dock_pair(tmp_path, capsys):
    assert run_cli(capsys, "loads", SCENARIOS / "paper-four-docks.yaml", "--out", tmp_path / "a", "--no-figures")[0] == 0
    text = (tmp_path / "a" / "summary.md").read_text()
    assert "none given in the scenario, so every ordered pair of the 4 docks" in text
    assert "12 origin-destination pairs" in text
    assert run_cli(capsys, "loads", PAPER, "--out", tmp_path / "b", "--no-figures")[0] == 0
    assert "from the scenario's `demand:` list" in (tmp_path / "b" / "summary.md").read_text()


# ----------------------------------------------------------------------------- 13: estimate of the work


def test_check_and_run_estimate_the_work_and_run_refuses_above_max_hops(tmp_path, capsys):
    from robotraffic.cli import work_estimate
    from robotraffic.scenario import load_scenario

    code, out, _ = run_cli(capsys, "check", SCENARIOS / "paper-four-docks.yaml")
    assert code == 0 and "section traversals (hops) per replication" in out
    # four docks, every pair: 0.02/s x 144,000 s (40 h) x 3 sections per trip = 8,640 (the run does about 10,000)
    hops, _ = work_estimate(load_scenario(SCENARIOS / "paper-four-docks.yaml"))
    assert hops == pytest.approx(0.02 * 144_000 * 3)
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": 36000, "arrival_rate": 0.05}
    d["limits"] = {"max_hops": 500}
    f = write(tmp_path, d)
    code, out, err = run_cli(capsys, "check", f)
    assert code == 0 and "more than limits.max_hops=500" in out
    # refused up front (a saturated network might never reach the engine's hop limit): one line, exit 2
    code, out, err = run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1, err
    assert lines[0].startswith(f"robotraffic: error: {f}: simulation.arrival_rate × simulation.duration: ")
    assert "about 3,600 hops per replication > limits.max_hops=500" in lines[0]
    assert not (tmp_path / "r").exists()


def test_fleet_backlog_estimate_counts_robots_and_cycle_time():
    from robotraffic.cli import work_estimate
    from robotraffic.scenario import parse_scenario

    d = yaml.safe_load(PAPER.read_text())  # A -> C: l in the middle, 2 sections of 20 m each way
    d["simulation"] = {"mode": "fleet", "duration": 1000, "speed": 1.0, "crossing_time": 0.0, "dwell": 20,
                       "fleet": {"robots": 3, "backlog": True, "start": ["A"]}}
    hops, how = work_estimate(parse_scenario(d))
    # a cycle: 2 loaded + 2 empty sections, 80 s of driving + 20 s dwell => 4 hops per 100 s per robot
    assert hops == pytest.approx(3 * 1000 * 4 / 100)
    assert "backlog" in how


# ----------------------------------------------------------------------------- 14: fresh landmark ids


def test_planned_landmark_ids_collide_with_nothing(tmp_path, capsys):
    d = {
        "name": "p",
        "network": {
            "nodes": [{"id": "P1", "x": 0, "y": 0, "kind": "dock"}, {"id": "P2", "x": 20, "y": 0, "kind": "dock"},
                      {"id": "m", "x": 10, "y": 0}],
            "edges": [{"from": "P1", "to": "m", "id": "P3", "width": 0.5}, {"from": "m", "to": "P2", "width": 0.5}],
            "obstacles": [[[4, 2], [6, 2], [6, 4], [4, 4]], [[14, -4], [16, -4], [16, -2], [14, -2]]],
            "landmarks": [{"id": "P4", "x": 10, "y": 5}],
        },
        "robot": {"odometry_noise": {"k_left": 1e-3, "k_right": 1e-3}},
        "localization": {"tolerance": {"across": 0.02}},
    }
    f = write(tmp_path, d)
    code, _, err = run_cli(capsys, "plan-landmarks", f, "--budget", "3", "--out", tmp_path / "l", "--no-figures")
    assert code == 0, err
    planned = yaml.safe_load((tmp_path / "l" / "p-planned.yaml").read_text())
    ids = [m["id"] for m in planned["network"]["landmarks"]]
    new = ids[1:]
    assert new, "the planner chose no landmark; the test needs one"
    assert not set(new) & {"P1", "P2", "P3", "P4", "m", "m-P2"}
    assert len(set(ids)) == len(ids)


# ----------------------------------------------------------------------------- 15: GraphML round trip


def test_graphml_round_trip_keeps_every_attribute_the_importer_reads(tmp_path, capsys):
    from robotraffic.interchange import export_graphml
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario

    d = {
        "name": "g",
        "network": {
            "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock", "capacity": 2},
                      {"id": "b", "x": 10, "y": 0, "capacity": 3},
                      {"id": "w", "x": 10, "y": 10, "kind": "waypoint"},
                      {"id": "C", "x": 20, "y": 0, "kind": "dock"}],
            "edges": [{"from": "A", "to": "b", "id": "ab", "length": 11, "weight": {"forward": 12, "backward": 13},
                       "speed_limit": 0.7, "lanes": 2, "width": 1.5, "priority": 2},
                      {"from": "b", "to": "C", "single_lane": True, "priority": -1},
                      {"from": "b", "to": "w", "oneway": True, "weight": 9},
                      {"from": "w", "to": "C"}],
        },
    }
    sc = parse_scenario(d)
    net = RoadNetwork(sc)
    export_graphml(tmp_path / "n.graphml", net)
    assert run_cli(capsys, "convert", tmp_path / "n.graphml", "--out", tmp_path / "s.yaml")[0] == 0
    back = RoadNetwork(parse_scenario(yaml.safe_load((tmp_path / "s.yaml").read_text())))

    def nodes(n):
        return [(i, k, c, tuple(xy)) for i, k, c, xy in zip(n.node_ids, n.kind, n.capacity, n.xy.tolist())]

    def sections(n):
        import math

        return {s.id: (n.node_ids[s.u], n.node_ids[s.v], s.length, s.weight_forward,
                       None if math.isnan(s.weight_backward) else s.weight_backward, s.oneway, s.lanes,
                       s.speed_limit, s.width, s.priority, s.single_lane) for s in n.sections}

    assert nodes(back) == nodes(net)
    assert sections(back) == sections(net)


# ----------------------------------------------------------------------------- figures: what they show, said


@pytest.fixture
def saved_figures(monkeypatch):
    """Every matplotlib figure saved during the test, to read its labels and artists."""
    from matplotlib.figure import Figure

    figs = []
    real = Figure.savefig

    def spy(self, *a, **k):
        figs.append(self)
        return real(self, *a, **k)

    monkeypatch.setattr(Figure, "savefig", spy)
    return figs


def test_occupancy_caption_and_colour_map_agree(tmp_path, capsys, saved_figures):
    from matplotlib.collections import LineCollection

    from robotraffic.report.figures_words import COLOUR_SCALE_WORDS

    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": 600}
    assert run_cli(capsys, "run", write(tmp_path, d), "--out", tmp_path / "r")[0] == 0
    text = (tmp_path / "r" / "summary.md").read_text()
    caption = next(ln for ln in text.splitlines() if ln.startswith("*Occupancy map"))
    assert "darker" not in caption and "yellow at 1, always full: a fixed scale" in caption
    assert "yellow" in COLOUR_SCALE_WORDS  # the colour map is the loads map's
    fig = next(f for f in saved_figures if "occupancy" in f.axes[0].get_title())
    lc = next(c for c in fig.axes[0].collections if isinstance(c, LineCollection))
    colours, widths = lc.get_colors(), lc.get_linewidths()
    i = int(max(range(len(colours)), key=lambda k: widths[k]))
    # a fixed scale (stranger, 2026-12-23: a lightly used network was drawn bright yellow): the thickest
    # section is 1 + 7 b pt wide and coloured cmap(b), b its busier direction's busy fraction in occupancy.csv
    occ = {(r["element_type"], r["element"]): float(r["busy_fraction"])
           for r in csv.DictReader((tmp_path / "r" / "occupancy.csv").open()) if r["busy_fraction"]}
    b = max(v for (k, _e), v in occ.items() if k in ("section", "section_direction"))
    assert 0 < b < 0.9 and widths[i] == pytest.approx(1 + 7 * b, abs=1e-9)
    import matplotlib as mpl

    from robotraffic.report.figures_words import LOADS_CMAP

    assert tuple(colours[i]) == pytest.approx(tuple(mpl.colormaps[LOADS_CMAP](b)), abs=1e-9)
    assert "busy fraction" in fig.axes[1].get_ylabel()  # the colour bar says what the colour is


def _row(o, t, etype, el, xa, xe, agree):
    return (o, t, etype, el, xa, xe, 100, max(xe - 0.05, 0), min(xe + 0.05, 1), 0.5, agree)


def test_validation_scatter_explains_red_circles_and_names_the_worst(tmp_path, saved_figures):
    from robotraffic.report.figures import validation_scatter

    rows = [_row("A", "C", "node", "l", 0.5, 0.52, True), _row("A", "C", "node", "k", 0.5, 0.2, False),
            _row("A", "C", "section", "f-l", 0.3, 0.65, False), _row("A", "C", "section", "A-l", 0.9, 0.88, True),
            _row("A", "C", "section", "l-k", 0.3, 0.25, False)]
    labels = validation_scatter(tmp_path / "v.png", rows, "t", label_worst=2)
    ax = saved_figures[-1].axes[0]
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("disagrees" in t for t in legend)
    assert labels == ["f-l (A→C)", "k (A→C)"]
    assert {t.get_text() for t in ax.texts} == set(labels)


def test_ellipses_without_a_fix_are_not_drawn_as_after_a_fix(tmp_path, saved_figures):
    from types import SimpleNamespace

    import numpy as np

    from robotraffic.report.figures import ellipses
    from robotraffic.scenario import parse_scenario

    sc = parse_scenario(yaml.safe_load(PAPER.read_text()))
    rows = []
    for i, ev in enumerate(["predict", "fix", "predict", "no-fix", "predict", "no-fix"]):
        s = float(i // 2 * 5)
        rows.append((s, s, s, 0.0, 0.05 + 0.02 * i, 0.02, 0.0, 0.05, 0.02, ev))
    ellipses(tmp_path / "e.png", sc, SimpleNamespace(rows=rows), np.array([[0.0, 0.0], [10.0, 0.0]]), "t")
    ax = saved_figures[-1].axes[0]
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("after a fix" in t for t in legend) and any("no fix" in t for t in legend)
    style = {p.get_gid(): (tuple(p.get_edgecolor()), p.get_linestyle()) for p in ax.patches if p.get_gid()}
    assert style["no-fix"] != style["fix"]


def test_sweep_figures_speak_in_words_with_units(tmp_path, capsys, saved_figures):
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"] = {"duration": 300}
    code, _, err = run_cli(capsys, "sweep", write(tmp_path, d), "--set", "simulation.arrival_rate=0.01,0.02",
                           "--replications", "2", "--out", tmp_path / "s")
    assert code == 0, err
    assert saved_figures
    for fig in saved_figures:
        ax = fig.axes[0]
        assert ax.get_xlabel() == "arrival rate [trips/s]"
        for text in (ax.get_ylabel(), ax.get_title()):
            assert "_" not in text, text
    ylabels = {f.axes[0].get_ylabel() for f in saved_figures}
    assert "mean wait per trip [s]" in ylabels and "throughput [trips/h]" in ylabels


# ----------------------------------------------------------------------------- 23: no empty tables


def _tables_without_rows(text: str) -> list[str]:
    lines = text.splitlines()
    bad = []
    for i in range(len(lines) - 1):
        if lines[i].startswith("|") and re.fullmatch(r"\|[-:|]+\|", lines[i + 1]):
            if i + 2 >= len(lines) or not lines[i + 2].startswith("|"):
                bad.append(lines[i])
    return bad


def test_a_table_without_rows_becomes_a_sentence(tmp_path, capsys):
    d = {"name": "two", "network": {"nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"},
                                              {"id": "B", "x": 10, "y": 0, "kind": "dock"}],
                                    "edges": [{"from": "A", "to": "B"}]},
         "simulation": {"duration": 300}}
    f = write(tmp_path, d)
    assert run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")[0] == 0
    text = (tmp_path / "r" / "summary.md").read_text()
    assert not _tables_without_rows(text), _tables_without_rows(text)
    assert "No crossings or waypoints" in text


def test_markdown_table_helper():
    from robotraffic.report.markdown import table

    assert table("| a |", "|---|", [], "None.") == ["None."]
    assert table("| a |", "|---|", iter(["| 1 |"]), "None.") == ["| a |", "|---|", "| 1 |"]


def test_one_landmark_range_updates_are_not_drawn_as_fixes(tmp_path, saved_figures):
    """A measurement with a single landmark in view is a range along its line of sight, not a position
    fix: the study marks those rows, and the ellipse figure draws and names them apart. Independent
    count: landmarks within the sensor's range of each measurement point (no obstacles)."""
    import math

    import numpy as np

    from robotraffic.localization import PathStudy, PlannedPath
    from robotraffic.report.figures import ellipses
    from robotraffic.scenario import RobotConfig, parse_scenario

    lms = np.array([[5.0, 2.0], [28.0, 2.0], [28.0, -2.0]])  # one at the start, a pair at the end
    rb = RobotConfig(range_sensor={"max_range": 6.0, "period": 1.0, "sigma": 0.01})
    res = PathStudy(PlannedPath([[0.0, 0.0], [32.0, 0.0]]), rb, lms, []).run(1.0)
    seen = {"fix": set(), "range": set(), "no-fix": set()}
    for i, r in enumerate(res.rows):
        if r[-1] == "predict":
            continue
        n = sum(math.hypot(r[2] - lx, r[3] - ly) <= 6.0 for lx, ly in lms)
        seen["range" if n == 1 else r[-1]].add(i)
        assert (n == 0) == (r[-1] == "no-fix") and (n == 1) == (i in res.single_range)
    assert all(seen.values())  # each kind happens on this course
    sc = parse_scenario(yaml.safe_load(PAPER.read_text()))
    ellipses(tmp_path / "e.png", sc, res, np.array([[0.0, 0.0], [32.0, 0.0]]), "t")
    ax = saved_figures[-1].axes[0]
    gids = [p.get_gid() for p in ax.patches if p.get_gid() in ("fix", "range", "no-fix")]
    assert gids.count("range") == len(seen["range"]) and gids.count("fix") == len(seen["fix"])
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("one landmark" in t for t in legend) and any("two landmarks" in t for t in legend)
