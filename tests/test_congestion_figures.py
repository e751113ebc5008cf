"""The congestion figures (issue 11): congestion_nodes.png of `run`, congestion_error.png and
congestion_error.csv of an arrival-rate sweep — drawn, and the numbers behind them equal to
independent computations from trips.csv and validation.csv."""

from __future__ import annotations

import csv
import importlib.util
import math
from collections import defaultdict

import numpy as np
import pytest
import yaml

from conftest import ROOT, SCENARIOS
from helpers import run_cli
from robotraffic.report.congestion_figures import MODEL_STYLE, congestion_nodes

PAPER = SCENARIOS / "paper-four-docks.yaml"
MODEL_COLUMNS = {"paper": "xi_analytic", "shortest": "xi_shortest", "congestion": "xi_congestion",
                 "congestion (measured q)": "xi_congestion_measured"}
Z = 1.959963984540054


@pytest.fixture
def saved(monkeypatch):
    """(path, figure) of every matplotlib figure saved during the test."""
    from matplotlib.figure import Figure

    out = []
    real = Figure.savefig

    def spy(self, path, *a, **k):
        out.append((str(path), self))
        return real(self, path, *a, **k)

    monkeypatch.setattr(Figure, "savefig", spy)
    return out


def _figure(saved, name):
    figs = [f for p, f in saved if p.endswith(name)]
    assert len(figs) == 1, [p for p, _ in saved]
    return figs[0]


def _read(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _scenario(tmp_path, name="s.yaml", **sim):
    d = yaml.safe_load(PAPER.read_text())
    d["simulation"].update(sim)
    p = tmp_path / name
    p.write_text(yaml.safe_dump(d))
    return p


def _wilson(k, n):
    p = k / n
    centre = (p + Z * Z / (2 * n)) / (1 + Z * Z / n)
    half = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / (1 + Z * Z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def test_congestion_nodes_figure_draws_the_pooled_fractions_of_trips_csv(tmp_path, capsys, saved):
    warmup = 300.0
    f = _scenario(tmp_path, duration=20_000, arrival_rate=0.1, warmup=warmup)
    code, _, err = run_cli(capsys, "run", f, "--out", tmp_path / "r")
    assert code == 0, err
    out = tmp_path / "r"
    assert (out / "figures" / "congestion_nodes.png").stat().st_size > 5000
    text = (out / "summary.md").read_text().split("\n")
    i = text.index("![Load models against the simulation, node by node](figures/congestion_nodes.png)")
    assert text[i + 2].startswith("*") and text[i + 2].endswith("*")
    # independent: the simulated visits per pair from trips.csv (completed trips that departed after the
    # warm-up, a node counted once per trip), pairs with >= 30 trips, each node over the pairs it is inside
    trips, visits = defaultdict(int), defaultdict(lambda: defaultdict(int))
    for r in _read(out / "trips.csv"):
        if r["arrive"] == "" or float(r["depart"]) < warmup:
            continue
        key = (r["origin"], r["destination"])
        trips[key] += 1
        for v in set(r["path"].split()):
            visits[key][v] += 1
    pairs = {k: n for k, n in trips.items() if n >= 30}
    assert len(pairs) == 12
    nodes = ["A", "B", "C", "D", "e", "f", "g", "l", "n", "k", "m"]
    want = {}
    for v in nodes:
        inner = [k for k in pairs if v not in k]
        n = sum(pairs[k] for k in inner)
        k_ = sum(visits[k][v] for k in inner)
        want[v] = (k_ / n, *_wilson(k_, n), n)
    # the models' totals: every pair's ξ of validation.csv weighted by its trips
    val = [r for r in _read(out / "validation.csv") if r["element_type"] == "node"]
    assert {(r["origin"], r["destination"]): int(r["trips"]) for r in val} == pairs
    model = {m: {} for m in MODEL_COLUMNS}
    for m, col in MODEL_COLUMNS.items():
        for v in nodes:
            rows = [r for r in val if r["element"] == v]
            model[m][v] = sum(int(r["trips"]) * float(r[col]) for r in rows) / sum(int(r["trips"]) for r in rows)
    # what the figure drew: x ticks in order of the simulated fraction, the bar and each model's markers
    ax = _figure(saved, "congestion_nodes.png").axes[0]
    drawn = [t.get_text() for t in ax.get_xticklabels()]
    # left out: the docks B and D, which no trip passes (one section each) and no model sends a trip through
    idle = sorted(v for v in nodes if want[v][0] == 0 and all(model[m][v] == 0 for m in model))
    assert idle == ["B", "D"] and "Left out: 2 node(s) that no trip passed" in text[i + 2]
    assert sorted(drawn) == sorted(set(nodes) - set(idle))
    assert [want[v][0] for v in drawn] == sorted(want[v][0] for v in drawn)
    bar = ax.containers[0]
    data_line, _caps, (segments,) = bar.lines
    assert np.allclose(data_line.get_ydata(), [want[v][0] for v in drawn], rtol=0, atol=1e-12)
    ends = np.array([[s[0][1], s[1][1]] for s in segments.get_segments()])
    assert np.allclose(ends, [[want[v][1], want[v][2]] for v in drawn], rtol=0, atol=1e-12)
    labels = {c.get_label(): c for c in ax.collections}
    for m, (words, _, _) in MODEL_STYLE.items():
        coll = next(c for lab, c in labels.items() if lab.startswith(words))
        y = coll.get_offsets()[:, 1]
        assert np.allclose(y, [model[m][v] for v in drawn], rtol=0, atol=1e-9), m
        # the legend's MAE is validation.csv's over the node rows without the structural zeros (no simulated
        # visit, every model 0), to the summary table's 4 decimals
        kept = [r for r in val if not (float(r["xi_empirical"]) == 0
                                       and all(float(r[c]) == 0 for c in MODEL_COLUMNS.values()))]
        assert len(kept) < len(val)
        mae = np.mean([abs(float(r[MODEL_COLUMNS[m]]) - float(r["xi_empirical"])) for r in kept])
        assert f"MAE {mae:.4f}" in coll.get_label()
    # the fixed point and the measured-q model are near the simulation, the paper's ξ is not (σ of a
    # node total ≤ 0.5/√n ≈ 0.005 here: 5σ)
    for v in nodes:
        sigma = 0.5 / math.sqrt(want[v][3])
        assert abs(model["congestion (measured q)"][v] - want[v][0]) < 5 * sigma + 0.01, v
    assert max(abs(model["paper"][v] - want[v][0]) for v in nodes) > 0.2


def test_congestion_nodes_keeps_the_worst_nodes_of_a_large_network(tmp_path, saved):
    rng = np.random.default_rng(5)
    rows = []
    for i in range(50):
        frac = float(rng.uniform(0.05, 0.95))
        err = 0.001 * i  # node n49 has the largest error, n0 the smallest
        rows.append({"node": f"n{i}", "kind": "crossing", "pairs": 3, "trips": 900, "visits": int(frac * 900),
                     "fraction": frac, "ci_low": frac - 0.03, "ci_high": frac + 0.03,
                     "paper": frac + 0.3 - err,  # the paper's ξ errs most at n0: it does not choose the nodes
                     "shortest": frac - err / 2, "congestion": frac + err / 4, "congestion (measured q)": frac})
    shown = congestion_nodes(tmp_path / "c.png", rows, "t", top=40)
    assert sorted(shown, key=lambda v: int(v[1:])) == [f"n{i}" for i in range(10, 50)]
    by = {r["node"]: r for r in rows}
    assert [by[v]["fraction"] for v in shown] == sorted(by[v]["fraction"] for v in shown)
    assert "40 of 50 nodes where the routing's models err most" in _figure(saved, "c.png").axes[0].get_title()


def _errors_from_validation(path):
    """Per model (mae, max_error, noise, rows) over the node rows of a validation.csv, by hand, without the
    structural zeros: rows with no simulated visit where every model with values has ξ = 0."""
    val = [r for r in _read(path) if r["element_type"] == "node"]
    present = [c for c in MODEL_COLUMNS.values() if all(r[c] != "" for r in val)]
    val = [r for r in val if not (float(r["xi_empirical"]) == 0 and all(float(r[c]) == 0 for c in present))]
    emp = np.array([float(r["xi_empirical"]) for r in val])
    n = np.array([int(r["trips"]) for r in val])
    noise = float(np.mean(np.sqrt(emp * (1 - emp) / n)))
    out = {}
    for m, col in MODEL_COLUMNS.items():
        xi = np.array([float(r[col]) if r[col] != "" else math.nan for r in val])
        if np.isfinite(xi).all():
            e = np.abs(xi - emp)
            out[m] = (float(e.mean()), float(e.max()), noise, len(val))
    return out


def test_sweep_congestion_error_is_the_validation_error_of_a_run_of_the_point(tmp_path, capsys, saved):
    f = _scenario(tmp_path, duration=15_000, warmup=200)
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.arrival_rate=0.04,0.1", "--replications", "2",
                           "--workers", "2", "--out", tmp_path / "s")
    assert code == 0, err
    rows = _read(tmp_path / "s" / "congestion_error.csv")
    assert list(rows[0]) == ["point", "simulation.arrival_rate", "model", "mae", "max_error", "noise", "rows"]
    figure = _figure(saved, "congestion_error.png")
    summary = (tmp_path / "s" / "summary.md").read_text()
    assert "![Node-visit error of the load models](figures/congestion_error.png)" in summary
    for point, rate in ((0, 0.04), (1, 0.1)):
        # the same point as a run with the same replications (replication r: the same random streams)
        g = _scenario(tmp_path, f"p{point}.yaml", duration=15_000, warmup=200, arrival_rate=rate)
        code, _, err = run_cli(capsys, "run", g, "--replications", "2", "--no-figures", "--out", tmp_path / f"r{point}")
        assert code == 0, err
        want = _errors_from_validation(tmp_path / f"r{point}" / "validation.csv")
        got = {r["model"]: r for r in rows if int(r["point"]) == point}
        assert set(want) == set(got) and {"paper", "shortest", "congestion (measured q)"} <= set(want)
        for m, (mae, mx, noise, n) in want.items():
            r = got[m]
            assert float(r["simulation.arrival_rate"]) == rate
            # validation.csv's ξ are written %.10g: each of |ξ − ξ_sim| is off by up to 1e-10 from rounding
            assert float(r["mae"]) == pytest.approx(mae, rel=1e-9, abs=1e-10)
            assert float(r["max_error"]) == pytest.approx(mx, rel=1e-9, abs=1e-10)
            assert float(r["noise"]) == pytest.approx(noise, rel=1e-9)
            assert int(r["rows"]) == n
    # the figure's lines are the CSV's numbers, one per model, against the rate
    ax = figure.axes[0]
    assert ax.get_xlabel() == "arrival rate [trips/s]" and ax.get_yscale() == "log"
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    for m, (words, _, _) in MODEL_STYLE.items():
        pts = sorted((float(r["simulation.arrival_rate"]), float(r["mae"])) for r in rows if r["model"] == m)
        if pts:
            assert np.allclose(lines[words].get_xdata(), [p[0] for p in pts])
            assert np.allclose(lines[words].get_ydata(), [p[1] for p in pts], rtol=1e-9)
    noise_line = next(ln for lab, ln in lines.items() if lab.startswith("binomial noise"))
    noise = {float(r["simulation.arrival_rate"]): float(r["noise"]) for r in rows}  # one per rate
    assert np.allclose(noise_line.get_xdata(), sorted(noise))
    assert np.allclose(noise_line.get_ydata(), [noise[x] for x in sorted(noise)], rtol=1e-9)


def test_sweeps_without_the_arrival_rate_compare_no_models(tmp_path, capsys):
    f = _scenario(tmp_path, duration=300)
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.duration=300,400", "--no-figures",
                           "--out", tmp_path / "s")
    assert code == 0, err
    assert not (tmp_path / "s" / "congestion_error.csv").exists()
    assert "Load models against the simulation" not in (tmp_path / "s" / "summary.md").read_text()


def test_bench_congestion_draws_its_table_with_the_same_function(tmp_path, saved):
    spec = importlib.util.spec_from_file_location("bench_congestion", ROOT / "benchmarks" / "bench_congestion.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    table = [{"layout": lay, "rate": r, "paper": 0.2 + r, "shortest": 0.02 + r, "measured": 0.003 + r / 10,
              "fixed": 0.004 + r / 10, "noise": 0.003} for lay in ("hall3x3", "hall4x4") for r in (0.1, 0.2, 0.3)]
    bench.figure(str(tmp_path / "b.png"), table)
    assert (tmp_path / "b.png").stat().st_size > 5000
    ax = _figure(saved, "b.png").axes[0]
    from matplotlib.colors import to_rgba

    colour = to_rgba(MODEL_STYLE["congestion"][1])
    fixed = {ln.get_linestyle(): ln for ln in ax.get_lines() if to_rgba(ln.get_color()) == colour}
    for ls, lay in zip(("-", "--"), ("hall3x3", "hall4x4")):  # one line style per layout, in sorted order
        assert np.allclose(fixed[ls].get_ydata(), [0.004 + r / 10 for r in (0.1, 0.2, 0.3)])
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    # each model once, then the line style of each layout (a model × layout list ran off the figure)
    assert texts.count(MODEL_STYLE["congestion"][0]) == 1
    assert [t for t in texts if t.startswith("line style")] == ["line style: hall3x3", "line style: hall4x4"]
    assert len([t for t in texts if t.startswith("binomial noise")]) == 1
    # the noise lines follow their layout's line style too (the legend's "line style" entries say which is which)
    grey = to_rgba("0.45")
    assert sorted(ln.get_linestyle() for ln in ax.get_lines() if to_rgba(ln.get_color()) == grey) == ["-", "--"]


def test_bench_congestion_cache_simulates_again_when_the_scenario_changed(tmp_path, capsys):
    # A stranger edited a layout file between runs and got the old simulations back (the cache was keyed by
    # file name, rate, trips and seed alone): a digest of the scenario kept beside each file now decides
    from robotraffic.generators import hall_document
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario

    spec = importlib.util.spec_from_file_location("bench_congestion", ROOT / "benchmarks" / "bench_congestion.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    bench.SIM_CACHE = str(tmp_path / "cache")
    doc = hall_document(2, 2, spur_docks=3)
    sc = bench.open_mode(parse_scenario(doc), 0.05, duration=600.0)
    net = RoadNetwork(sc)
    first = bench._simulated(sc, net, "mine.yaml", 10)
    assert "simulation read from" not in capsys.readouterr().err
    again = bench._simulated(sc, net, "mine.yaml", 10)
    assert "simulation read from" in capsys.readouterr().err
    assert [r.arrive for r in again[0].completed()] == [r.arrive for r in first[0].completed()]
    doc["network"]["edges"][0]["length"] = 9.0  # the same file name, another layout
    sc2 = bench.open_mode(parse_scenario(doc), 0.05, duration=600.0)
    bench._simulated(sc2, RoadNetwork(sc2), "mine.yaml", 10)
    assert "the scenario changed" in capsys.readouterr().err
    assert bench._simulated(sc2, RoadNetwork(sc2), "mine.yaml", 10)  # kept anew: read back
    assert "simulation read from" in capsys.readouterr().err


def test_a_saturated_fixed_point_has_no_row_and_the_summary_says_so(tmp_path):
    from robotraffic.report.sweep_report import write_sweep_report
    from robotraffic.scenario import load_scenario
    from robotraffic.sweep import sweep

    sc = load_scenario(_scenario(tmp_path, duration=8_000))
    res = sweep(sc, {"simulation.arrival_rate": [0.05, 0.4]}, replications=1)
    assert res.congestion_status == {0: "converged", 1: "saturated"}  # the prediction of the loads command
    models = {p: set(g["model"]) for p, g in res.congestion_error.groupby("point")}
    assert models[0] == set(MODEL_COLUMNS) and models[1] == set(MODEL_COLUMNS) - {"congestion"}
    write_sweep_report(tmp_path / "s", sc, res, argv=["sweep"])
    text = (tmp_path / "s" / "summary.md").read_text()
    header = next(line for line in text.split("\n") if line.endswith("| fixed point | frozen runs |"))
    row = next(line for line in text.split("\n") if line.startswith("| 1 | 0.4 |") and line.count("|") == header.count("|"))
    cells = dict(zip(header.split("|"), row.split("|")))
    assert cells[" congestion "] == " — " and cells[" fixed point "] == " saturated "


def test_one_rate_alone_still_shows_its_noise_and_a_missing_point_is_said(tmp_path, saved):
    """A stranger's sweep: its one compared point drew no noise line (one point makes no line) on an x-axis
    0.19-0.21 wide, and a point with no pair of 30 trips was left out of congestion_error.csv silently."""
    from types import SimpleNamespace

    import pandas as pd

    from robotraffic.report.congestion_figures import congestion_error
    from robotraffic.report.sweep_report import congestion_part

    rows = [{"arrival_rate": 0.2, "model": m, "mae": 0.01 * (i + 1), "noise": 0.004} for i, m in enumerate(MODEL_STYLE)]
    congestion_error(tmp_path / "e.png", rows, "t")
    ax = _figure(saved, "e.png").axes[0]
    noise = next(ln for ln in ax.get_lines() if ln.get_label().startswith("binomial noise"))
    assert noise.get_marker() == "_" and list(noise.get_ydata()) == [0.004]
    assert ax.get_xlim() == (0.0, 0.4)
    table = pd.DataFrame([{"point": 1, "simulation.arrival_rate": 0.2, "model": "paper", "mae": 0.1,
                           "max_error": 0.2, "noise": 0.004, "rows": 5}])
    runs = pd.DataFrame([{"point": 0, "simulation.arrival_rate": 0.03}, {"point": 1, "simulation.arrival_rate": 0.2}])
    res = SimpleNamespace(congestion_error=table, keys=["simulation.arrival_rate"], runs=runs,
                          summary=pd.DataFrame(), congestion_status={0: "converged", 1: "converged"})
    text = "\n".join(congestion_part(tmp_path, SimpleNamespace(name="t"), res, figures=False))
    assert "Point(s) 0: no pair completed 30 trips there" in text
    res.congestion_status = {1: "converged"}
    assert "no pair completed 30 trips there" not in "\n".join(congestion_part(tmp_path, None, res, figures=False))


def test_zero_errors_are_left_off_the_log_scale_and_the_caption_says_so(tmp_path, saved):
    """A stranger's saturated point had the shortest-way error and the noise both 0 (every fraction 0 or 1):
    on the log axis they were drawn as lines plunging off the frame."""
    from robotraffic.report.congestion_figures import congestion_error, error_caption

    rows = [{"arrival_rate": 0.2, "model": "shortest", "mae": 0.01, "noise": 0.004},
            {"arrival_rate": 1.0, "model": "shortest", "mae": 0.0, "noise": 0.0}]
    congestion_error(tmp_path / "z.png", rows, "t")
    lines = {ln.get_label(): ln for ln in _figure(saved, "z.png").axes[0].get_lines()}
    assert list(lines[MODEL_STYLE["shortest"][0]].get_xdata()) == [0.2]
    assert list(next(ln for k, ln in lines.items() if k.startswith("binomial noise")).get_xdata()) == [0.2]
    assert "is not drawn" in error_caption()
