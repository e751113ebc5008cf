"""Issue 12, items 4, 6, 8, 9, 17, 18, 20, 25: numbers and figures a reader can trust."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
import yaml

from robotraffic.sweep import METRICS, summarise


# ----------------------------------------------------------------------------- 6: intervals respect the support


def _runs(values: dict[str, list[float]]) -> pd.DataFrame:
    n = len(next(iter(values.values())))
    d = {"point": [0] * n, "replication": list(range(n))}
    d.update({m: values.get(m, [1.0] * n) for m in METRICS})
    return pd.DataFrame(d)


def test_sweep_intervals_never_go_below_zero():
    # a skewed non-negative metric: one run with 5 deadlocks, three with none (t-interval: (-2.7, 5.2))
    runs = _runs({"deadlocks": [0.0, 0.0, 0.0, 5.0], "mean_wait": [0.1, 0.2, 0.1, 9.0],
                  "throughput_per_hour": [0.0, 0.0, 1.0, 30.0], "gridlocks": [0.0] * 4, "halted": [0.0] * 4})
    s = summarise(runs, []).iloc[0]
    for m in ("deadlocks", "mean_wait", "throughput_per_hour"):
        assert 0 < s[f"{m}_ci_low"] <= s[f"{m}_mean"] <= s[f"{m}_ci_high"], m
    assert s["gridlocks_ci_low"] == s["gridlocks_ci_high"] == 0.0  # every run 0: the interval is [0, 0]


def test_positive_interval_covers_an_exponential_mean():
    from robotraffic.sweep import positive_interval

    # M = 4000 intervals of n = 10 exponential observations (mean 1). Binomial standard error of the
    # coverage: sqrt(0.95 * 0.05 / M) = 0.0034. The log-scale t-interval is known to undercover a little
    # for data this skewed (about 0.932 at n = 10), so the tolerance is 0.03 below and 4 SE either side.
    rng = np.random.default_rng(12)
    m_int, n = 4000, 10
    se = math.sqrt(0.95 * 0.05 / m_int)
    hits = 0
    for _ in range(m_int):
        lo, hi = positive_interval(rng.exponential(1.0, n))
        assert lo > 0
        hits += lo <= 1.0 <= hi
    cov = hits / m_int
    assert 0.95 - 0.03 - 4 * se <= cov <= 0.95 + 4 * se, cov


# ----------------------------------------------------------------------------- 9: a tie for the middle crossing


def test_middle_crossing_tie_is_said_and_all_tied_named():
    from helpers import doc
    from robotraffic.network import RoadNetwork
    from robotraffic.report import rule_comparison
    from robotraffic.scenario import parse_scenario
    from robotraffic.study import rule_loads

    sc = parse_scenario(doc([("A", 0, 0, "dock"), ("B", 30, 0, "dock"), ("M1", 10, 0), ("M2", 20, 0)],
                            [{"from": "A", "to": "M1"}, {"from": "M1", "to": "M2"}, {"from": "M2", "to": "B"}]))
    net = RoadNetwork(sc)
    text = rule_comparison(net, rule_loads(sc, net))
    intro = text.split("\n")[2]
    assert "tie" in intro and "**M1**" in intro and "**M2**" in intro
    # both crossings carry every trip: the load columns name the tie as well
    row = next(line for line in text.split("\n") if line.startswith("| edge-simple"))
    assert "M1, M2 (1.000), a tie of 2" in row


# ----------------------------------------------------------------------------- 8: busiest places, docks apart


def _section(text: str, heading: str) -> list[str]:
    lines = text.split("\n")
    i = lines.index(heading)
    out = []
    for line in lines[i + 1:]:
        if line.startswith("#"):
            break
        out.append(line)
    return out


def test_busiest_places_rank_capacity_limited_places_and_list_docks_apart(tmp_path):
    import yaml

    from robotraffic.cli import main

    nodes = [("A", 0, 0, "dock"), ("B", 40, 0, "dock"), ("C", 20, 20, "dock"), ("c1", 10, 0), ("c2", 30, 0),
             ("c3", 20, 0)]
    sc = {"name": "busy", "seed": 3,
          "network": {"nodes": [{"id": n, "x": x, "y": y, "kind": k} for n, x, y, *kk in nodes
                                for k in [kk[0] if kk else "crossing"]],
                      "edges": [{"from": "A", "to": "c1"}, {"from": "c1", "to": "c3"}, {"from": "c3", "to": "c2"},
                                {"from": "c2", "to": "B"}, {"from": "c3", "to": "C"}]},
          "simulation": {"mode": "fleet", "duration": 1500, "fleet": {"robots": 6, "backlog": True}, "dwell": 60}}
    f = tmp_path / "busy.yaml"
    f.write_text(yaml.safe_dump(sc, sort_keys=False))
    assert main(["run", str(f), "--out", str(tmp_path / "r"), "--no-figures"]) == 0
    part = _section((tmp_path / "r" / "summary.md").read_text(), "### Busiest places")
    tables, cur = [], []
    for line in part:
        if line.startswith("|"):
            cur.append(line)
        elif cur:
            tables.append(cur)
            cur = []
    ranked = [[c.strip() for c in row.strip("|").split("|")] for row in tables[0][2:]]
    assert ranked and all(r[1] not in {"A", "B", "C"} for r in ranked)          # no dock among them
    assert any(r[0] == "crossing" for r in ranked)                               # crossings do appear
    busy = [float(r[2]) for r in ranked]
    assert busy == sorted(busy, reverse=True) and all(0 <= b <= 1 for b in busy)  # utilisation in [0, 1]
    docks = [[c.strip() for c in row.strip("|").split("|")] for row in tables[1][2:]]
    assert {r[0] for r in docks} == {"A", "B", "C"} and "mean robots present" in tables[1][0]


# ----------------------------------------------------------------------------- 4: speed limits that say something


def _slowing_down_with_a_blind_section(tmp_path):
    """The paper's slowing-down study plus a section E-F 50 m long, out of the range of both landmarks."""
    import yaml

    from conftest import SCENARIOS

    d = yaml.safe_load((SCENARIOS / "paper-slowing-down.yaml").read_text())
    d["network"]["nodes"].append({"id": "F", "x": 70, "y": 0, "kind": "dock"})
    d["network"]["edges"].append({"from": "E", "to": "F", "width": 1.2})
    d["robot"]["range_sensor"]["max_range"] = 15
    d["localization"]["map_matrix"]["samples"] = 50
    d["simulation"]["duration"] = 600
    f = tmp_path / "slow.yaml"
    f.write_text(yaml.safe_dump(d, sort_keys=False))
    return f


def test_speed_limits_list_binding_caps_say_add_a_landmark_and_fill_the_overlay(tmp_path):
    import yaml

    from robotraffic.cli import main

    f = _slowing_down_with_a_blind_section(tmp_path)
    out = tmp_path / "r"
    assert main(["run", str(f), "--out", str(out), "--no-figures"]) == 0
    text = (out / "summary.md").read_text()
    limits = {r.split(",")[1]: float(r.split(",")[4]) for r in (out / "speed_limits.csv").read_text().split("\n")[1:]
              if r.startswith("section")}
    assert limits["E-F"] == 0.0 and 0 < limits["S-m"] < 1 and 0 < limits["m-E"] < 1
    assert "| E-F | 0.000 |" not in text                      # no speed works: not a speed limit
    assert "No speed meets the tolerance: add a landmark" in text and "E-F" in text.split("add a landmark")[1].split("\n")[0]
    assert "| S-m | " in text and "| m-E | " in text          # the binding limits are listed
    overlay = yaml.safe_load((out / "speed_limits_overlay.yaml").read_text())["speed_limits"]
    assert set(overlay) >= {"S-m", "m-E"} and "E-F" not in overlay
    assert overlay["S-m"] <= limits["S-m"] and overlay["m-E"] <= limits["m-E"]


# ----------------------------------------------------------------------------- figures (17, 18, 20)


@pytest.fixture
def captured(monkeypatch):
    """The figures a report function saves, kept open for inspection (pyplot's and pyplot-free ones)."""
    from matplotlib.figure import Figure

    from robotraffic.report import figures

    figs = []
    real = Figure.savefig

    def spy(self, *a, **k):
        figs.append(self)
        return real(self, *a, **k)

    monkeypatch.setattr(Figure, "savefig", spy)
    close = figures.plt.close
    monkeypatch.setattr(figures.plt, "close", lambda fig=None: None)  # pyplot's figures stay drawable
    yield figs
    for f in figs:
        close(f)


def _by_gid(fig, gid):
    return [a for ax in fig.axes for a in (*ax.collections, *ax.texts, *ax.lines, *ax.patches) if a.get_gid() == gid]


def test_loads_map_draws_oneway_arrows_single_lane_dashed_and_labels_clear(tmp_path, captured):
    from conftest import ROOT
    from robotraffic.loads import analytic_loads, section_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.report.figures import loads_map
    from robotraffic.scenario import parse_scenario

    doc = yaml.safe_load((ROOT / "tests" / "data" / "hall-small.yaml").read_text())
    doc["network"]["landmarks"] = [{"id": "L7", "x": 25, "y": 8}]
    sc = parse_scenario(doc)
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    fwd, bwd = section_loads(net, res.arc_traversals)
    loads_map(tmp_path / "m.png", sc, net, res.node_xi, fwd + bwd, "t")
    fig = captured[-1]
    assert len(_by_gid(fig, "oneway-arrow")) == sum(s.oneway for s in net.sections) == 2
    dashed = _by_gid(fig, "single-lane")
    assert len(dashed) == 1 and len(dashed[0].get_segments()) == sum(s.single_lane for s in net.sections) == 3
    assert dashed[0].get_linestyle()[0][1] is not None             # a dash pattern, not a solid line
    assert [t.get_text() for t in _by_gid(fig, "landmark-label")] == ["L7"]
    labels = _by_gid(fig, "node-label")
    assert {t.get_text() for t in labels} == set(net.node_ids)
    for t in labels:
        assert t.get_bbox_patch() is not None and t.get_bbox_patch().get_facecolor()[:3] == (1.0, 1.0, 1.0)
        assert min(abs(c) for c in t.xyann) >= 8 and t.get_zorder() > 2  # beside the marker and above it
    labels_text = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any("one-way" in s for s in labels_text) and any("single lane" in s for s in labels_text)
    assert not _by_gid(fig, "multi-lane") and not any("lanes per direction" in s for s in labels_text)
    # sections of two lanes per direction get a white centre line (and a legend entry); only those
    two = [i for i, e in enumerate(doc["network"]["edges"]) if not e.get("single_lane") and not e.get("oneway")][:4]
    for i in two:
        doc["network"]["edges"][i]["lanes"] = 2
    sc = parse_scenario(doc)
    net = RoadNetwork(sc)
    loads_map(tmp_path / "m2.png", sc, net, res.node_xi, fwd + bwd, "t")
    fig = captured[-1]
    (centre,) = _by_gid(fig, "multi-lane")
    drawn = {tuple(map(tuple, np.round(seg, 9))) for seg in centre.get_segments()}
    want = {tuple(map(tuple, np.round(net.xy[[s.u, s.v]], 9))) for s in net.sections if s.lanes == 2}
    assert len(two) == 4 and drawn == want
    assert any("2 lanes per direction" in t.get_text() for t in fig.axes[0].get_legend().get_texts())


def test_loads_map_draws_waypoints_apart_from_crossings(tmp_path, captured):
    """A waypoint (no capacity limit) is not drawn, nor named in the legend, as a crossing."""
    from conftest import ROOT
    from robotraffic.loads import analytic_loads, section_loads
    from robotraffic.network import RoadNetwork
    from robotraffic.report.figures import loads_map
    from robotraffic.scenario import parse_scenario

    doc = yaml.safe_load((ROOT / "tests" / "data" / "hall-small.yaml").read_text())
    inner = [n for n in doc["network"]["nodes"] if n.get("kind", "crossing") == "crossing"][:2]
    for n in inner:
        n["kind"] = "waypoint"
        n.pop("capacity", None)
    sc = parse_scenario(doc)
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    fwd, bwd = section_loads(net, res.arc_traversals)
    loads_map(tmp_path / "m.png", sc, net, res.node_xi, fwd + bwd, "t")
    ax = captured[-1].axes[0]
    by_label = {c.get_label(): c for c in ax.collections if c.get_label() in ("crossing", "waypoint", "dock")}
    way = [i for i, k in enumerate(net.kind) if k == "waypoint"]
    cross = [i for i, k in enumerate(net.kind) if k == "crossing"]
    assert len(way) == 2 and cross
    np.testing.assert_allclose(by_label["waypoint"].get_offsets(), net.xy[way])
    np.testing.assert_allclose(by_label["crossing"].get_offsets(), net.xy[cross])
    np.testing.assert_allclose(by_label["waypoint"].get_array(), np.asarray(res.node_xi)[way])
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "waypoint" in legend and "crossing" in legend


def test_map_matrix_of_a_narrow_band_is_drawn_where_it_can_be_seen(tmp_path, captured):
    from robotraffic.report.figures import map_matrix_image
    from robotraffic.scenario import parse_scenario

    sc = parse_scenario({"network": {"nodes": [{"id": "S", "x": 0, "y": 0, "kind": "dock"},
                                               {"id": "E", "x": 60, "y": 0, "kind": "dock"}],
                                     "edges": [{"from": "S", "to": "E"}]}})
    cell = 0.02
    extent = (-0.5, 60.5, -1.0, 1.0)
    freq = np.zeros((int(2.0 / cell), int(61.0 / cell)))
    yc = -1.0 + (np.arange(freq.shape[0]) + 0.5) * cell
    xc = -0.5 + (np.arange(freq.shape[1]) + 0.5) * cell
    band = np.abs(yc) < 0.04                                     # a band 8 cm wide along 60 m
    freq[np.ix_(band, (xc >= 0) & (xc <= 60))] = 0.5
    path_xy = np.column_stack([np.linspace(0, 60, 400), np.zeros(400)])
    map_matrix_image(tmp_path / "m.png", sc, freq, extent, path_xy, "t", tolerance=0.05)
    fig = captured[-1]
    across = [ax for ax in fig.axes if "across" in ax.get_ylabel()]
    assert len(across) == 1, [ax.get_ylabel() for ax in fig.axes]
    lo, hi = across[0].get_ylim()
    assert lo <= -4 and hi >= 4 and hi - lo <= 40               # in cm: the band fills a good part of the panel
    assert across[0].get_xlim()[0] <= 0.5 and across[0].get_xlim()[1] >= 59.5
    hall = [ax for ax in fig.axes if ax.get_ylabel() == "y [m]"][0]
    assert hall.get_xlim()[0] >= -10 and hall.get_xlim()[1] <= 70   # zoomed to the visited cells plus a margin


def test_landmarks_before_after_draws_racks_names_and_a_clear_colour_bar(tmp_path, captured):
    from robotraffic.cli import main

    f = _slowing_down_with_a_blind_section(tmp_path)
    assert main(["plan-landmarks", str(f), "--budget", "2", "--out", str(tmp_path / "p")]) == 0
    fig = next(g for g in captured if g is not None and any(a.get_title().startswith("before") for a in g.axes))
    panels = [a for a in fig.axes if a.get_xlabel() == "x [m]"]
    assert len(panels) == 2
    planned = yaml.safe_load((tmp_path / "p" / "paper-slowing-down-planned.yaml").read_text())
    new_ids = [m["id"] for m in planned["network"]["landmarks"]][2:]
    for ax, lms in zip(panels, (["L1", "L2"], ["L1", "L2", *new_ids])):
        assert sum(p.get_gid() == "obstacle" for p in ax.patches) == 2              # both racks
        assert {t.get_text() for t in ax.texts if t.get_gid() == "node-label"} == {"S", "m", "E", "F"}
        assert sorted(t.get_text() for t in ax.texts if t.get_gid() == "landmark-label") == sorted(lms)
        # cropped: the limits hug the drawing (x from 0 to 70 m, racks and landmarks within |y| <= 6 m)
        x0, x1 = ax.get_xlim()
        assert -10 <= x0 <= 0 and 70 <= x1 <= 80
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    cax = next(a for a in [*fig.axes, *panels[1].child_axes] if a not in panels)
    label = cax.yaxis.label.get_window_extent(renderer)
    ticks = [t.get_window_extent(renderer) for t in cax.get_yticklabels() if t.get_text()]
    assert ticks and not any(label.overlaps(t) for t in ticks)
    assert label.height <= cax.get_window_extent(renderer).height * 1.05               # the label fits beside the bar
    assert cax.get_window_extent(renderer).height <= panels[1].get_window_extent(renderer).height * 1.01


# ----------------------------------------------------------------------------- 25: every scenario key described


def test_every_property_in_the_schema_has_a_description(capsys):
    import json

    from robotraffic.cli import main

    assert main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    missing = []

    def walk(where, node):
        for key, prop in node.get("properties", {}).items():
            if not str(prop.get("description", "")).strip():
                missing.append(f"{where}.{key}")

    walk("scenario", schema)
    for name, node in schema.get("$defs", {}).items():
        walk(name, node)
    assert not missing, missing
    backlog = schema["$defs"]["FleetConfig"]["properties"]["backlog"]["description"]
    assert "whenever a robot becomes idle it gets the next task at once" in backlog


def test_readme_lists_every_scenario_key():
    from conftest import ROOT
    from robotraffic.scenario import scenario_schema

    readme = (ROOT / "README.md").read_text()
    section = readme.split("## The scenario format", 1)[1]
    schema = scenario_schema()
    keys = set(schema["properties"]) | {k for d in schema["$defs"].values() for k in d.get("properties", {})}
    undocumented = sorted(k for k in keys if f"| `{k}`" not in section and f"`.{k}`" not in section
                          and f".{k}` |" not in section)
    assert not undocumented, undocumented
    assert "a task is always waiting: whenever a robot becomes idle it gets the next task at once" in section


def test_sweep_summary_states_the_interval_method(tmp_path):
    from helpers import doc
    from robotraffic.report.sweep_report import write_sweep_report
    from robotraffic.scenario import parse_scenario
    from robotraffic.sweep import sweep

    sc = parse_scenario(doc([("A", 0, 0, "dock"), ("B", 10, 0, "dock")], [{"from": "A", "to": "B"}],
                            simulation={"mode": "open", "duration": 600, "arrival_rate": 0.05}))
    res = sweep(sc, {"simulation.speed": [1.0, 2.0]}, 3)
    assert (res.summary["mean_wait_ci_low"] >= 0).all() and (res.summary["deadlocks_ci_low"] >= 0).all()
    out = write_sweep_report(tmp_path / "s", sc, res, argv=["sweep"], executor="local", workers=1, wall_seconds=1.0,
                             figures=False)
    text = (out / "summary.md").read_text()
    assert "log scale" in text and "x̄ · exp(± t(0.975, n−1) · s / (x̄ √n))" in text
