"""Defects a stranger found on a layout of their own (2026-12-23): small messages and captions."""

from __future__ import annotations

import pytest
from conftest import SCENARIOS
from helpers import doc, run_cli

from robotraffic.cli import work_estimate
from robotraffic.scenario import parse_scenario

PAPER = SCENARIOS / "paper-four-docks.yaml"


@pytest.mark.parametrize("value, shown", [("0", "0"), ("-2", "-2"), ("two", "'two'")])
def test_a_bad_workers_value_is_named_with_what_was_given(capsys, tmp_path, value, shown):
    # a number as --replications' message gives it (got 0), text quoted (a stranger of 2026-12-25 read '0' as odd)
    code, _, err = run_cli(capsys, "sweep", PAPER, "--set", "simulation.arrival_rate=0.1,0.2", "--workers", value,
                           "--out", tmp_path / "s")
    assert code == 2
    assert err.strip().endswith(f"(got {shown})") and err.count("\n") == 1, err
    assert not (tmp_path / "s").exists()


def test_the_work_estimate_writes_long_durations_in_full():
    d = doc([("s", 0, 0, "dock"), ("t", 10, 0, "dock")], [{"from": "s", "to": "t"}], demand=[{"from": "s", "to": "t"}])
    d["simulation"] = {"mode": "open", "arrival_rate": 0.03, "duration": 2e6}
    hops, how = work_estimate(parse_scenario(d))
    assert "× 2,000,000 s ×" in how and "e+" not in how, how
    assert hops == pytest.approx(0.03 * 2e6 * 1)  # one section per trip


def test_the_nodes_figure_names_docks_only_when_it_draws_some(tmp_path, monkeypatch):
    import matplotlib.axes

    from robotraffic.report.congestion_figures import congestion_nodes

    row = {"node": "x", "kind": "crossing", "visits": 40, "fraction": 0.4, "ci_low": 0.3, "ci_high": 0.5,
           "paper": 0.5, "shortest": 0.4, "congestion": 0.41, "congestion (measured q)": 0.4}
    seen = []
    orig = matplotlib.axes.Axes.set_xlabel
    monkeypatch.setattr(matplotlib.axes.Axes, "set_xlabel",
                        lambda self, text, *a, **k: (seen.append(text), orig(self, text, *a, **k))[1])
    congestion_nodes(tmp_path / "a.png", [row], "t")
    assert seen and "docks" not in seen[-1], seen
    congestion_nodes(tmp_path / "b.png", [row, {**row, "node": "D1", "kind": "dock"}], "t")
    assert "docks in grey italics" in seen[-1], seen


def test_the_validation_scatter_keeps_its_legend_off_the_points(tmp_path, monkeypatch):
    """A label of a point far above the diagonal (upper left) was half hidden under the legend: the
    legend now stands below the axes, so it covers no point or label."""
    from matplotlib.figure import Figure

    from robotraffic.report.figures import validation_scatter

    saved = []
    real = Figure.savefig
    monkeypatch.setattr(Figure, "savefig", lambda self, *a, **k: (saved.append(self), real(self, *a, **k))[1])
    rows = [("D4", "D1", "node", "t2", 0.05, 0.95, 100, 0.9, 1.0, 0.0, False),
            ("A", "B", "node", "n", 0.5, 0.5, 100, 0.4, 0.6, 1.0, True)]
    validation_scatter(tmp_path / "v.png", rows, "t")
    fig = saved[-1]
    ax = fig.axes[0]
    r = fig.canvas.get_renderer()
    assert ax.get_legend().get_window_extent(r).y1 < ax.get_window_extent(r).y0


def test_an_error_in_a_list_entry_names_the_node_or_section(tmp_path, capsys):
    """`network.nodes.8.kind` made the author count the list; the line now names the node (or section)."""
    d = doc([("a", 0, 0, "dock"), ("D3", 3, 0, "dock")], [{"from": "a", "to": "D3"}], demand=[{"from": "a", "to": "D3"}])
    d["network"]["nodes"][1]["kind"] = "dok"
    code, _, err = run_cli(capsys, "check", _write(tmp_path, d))
    assert code == 2 and "network.nodes.1.kind: Input should be 'dock', 'crossing' or 'waypoint' (node 'D3')" in err, err
    d["network"]["nodes"][1]["kind"] = "dock"
    d["network"]["edges"][0]["length"] = -1
    code, _, err = run_cli(capsys, "check", _write(tmp_path, d))
    assert code == 2 and "network.edges.0.length: Input should be greater than 0 (section a-D3)" in err, err


def _write(tmp_path, d):
    import yaml

    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(d, sort_keys=False))
    return p


def test_sweep_figures_cut_intervals_of_few_replications_and_the_summary_says_why(tmp_path, monkeypatch):
    """Two replications gave a mean wait of 0.25 s with an interval up to 27,412 s: the figure was a flat line
    under one bar. The frame now stops at 3 × the largest mean (the title says so) and the summary explains."""
    import pandas as pd
    from matplotlib.figure import Figure

    from robotraffic.report.sweep_report import CUT_FACTOR, _figure

    saved = []
    real = Figure.savefig
    monkeypatch.setattr(Figure, "savefig", lambda self, *a, **k: (saved.append(self), real(self, *a, **k))[1])
    summary = pd.DataFrame({"simulation.arrival_rate": [0.1, 0.2], "mean_wait_mean": [0.25, 0.5],
                            "mean_wait_ci_low": [0.0, 0.4], "mean_wait_ci_high": [27412.66, 0.6]})
    _figure(tmp_path / "w.png", summary, ["simulation.arrival_rate"], "mean_wait")
    ax = saved[-1].axes[0]
    assert ax.get_ylim() == (0.0, CUT_FACTOR * 0.5) and "intervals cut at 3 × the largest mean" in ax.get_title()
    # the title fits the figure (a stranger saw it clipped at both ends)
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    r = FigureCanvasAgg(saved[-1]).get_renderer()
    box = ax.title.get_window_extent(r)
    assert box.x0 >= 0 and box.x1 <= saved[-1].bbox.width, (box, saved[-1].bbox.width)
    summary["mean_wait_ci_high"] = [0.3, 0.6]
    _figure(tmp_path / "w2.png", summary, ["simulation.arrival_rate"], "mean_wait")
    assert "cut" not in saved[-1].axes[0].get_title()


def test_a_sweep_of_two_replications_explains_its_wide_intervals(tmp_path, capsys):
    code, _, err = run_cli(capsys, "sweep", PAPER, "--set", "simulation.arrival_rate=0.02,0.04", "--set",
                           "simulation.duration=600", "--replications", "2", "--no-figures", "--out", tmp_path / "s")
    assert code == 0, err
    text = (tmp_path / "s" / "summary.md").read_text()
    assert "With 2 replications a 95 % interval takes t = 12.7 (1 degree of freedom)" in text


def test_an_unknown_endpoint_names_its_section_too(tmp_path, capsys):
    d = doc([("a", 0, 0, "dock"), ("b", 3, 0, "dock")], [{"from": "a", "to": "b"}, {"from": "a", "to": "n99"}])
    code, _, err = run_cli(capsys, "check", _write(tmp_path, d))
    assert code == 2 and "network.edges.1.to: unknown node 'n99' (section a-n99)" in err, err
