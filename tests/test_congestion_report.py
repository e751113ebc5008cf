"""Congestion models in the reports (issue 11): validation.csv's model columns and tolerance verdict,
congestion.csv / congestion_pairs.csv of `loads` on a scenario with a simulation section."""

from __future__ import annotations

import csv

import numpy as np

from helpers import run_cli, write_yaml
from robotraffic.validation import within_tolerance


def read(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def ladder(sim: bool, duration: float = 20000.0) -> dict:
    """Two docks joined by a short way (A-x-B, 20 m) and a long one (A-y-B, 30 m): the shortest way
    is unique, so its loads are 1 on x and 0 on y for both directions (hand value)."""
    d = {
        "name": "ladder", "seed": 3,
        "network": {
            "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 20, "y": 0, "kind": "dock"},
                      {"id": "x", "x": 10, "y": 0}, {"id": "y", "x": 10, "y": 11.18034}],
            "edges": [{"from": "A", "to": "x"}, {"from": "x", "to": "B"}, {"from": "A", "to": "y"},
                      {"from": "y", "to": "B"}],
        },
        "loads": {"rule": "edge-simple", "method": "exact"},
    }
    if sim:
        d["simulation"] = {"mode": "open", "duration": duration, "arrival_rate": 0.02}
    return d


def test_within_tolerance_is_the_interval_inside_the_margin():
    lo = np.array([0.40, 0.45, 0.39, 0.10, 0.10, 0.42])
    hi = np.array([0.44, 0.48, 0.44, 0.50, 0.12, 0.44])
    xi = np.array([0.42, 0.46, 0.42, 0.30, np.nan, 0.46])
    # margins [ξ-0.02, ξ+0.02]: [0.40, 0.44] holds row 0 exactly; [0.44, 0.48] holds row 1; row 2 starts
    # below 0.40; row 3 is wider than 0.04; NaN never; row 5 [0.42, 0.44] starts below 0.44
    assert within_tolerance(lo, hi, xi, 0.02).tolist() == [True, True, False, False, False, False]


def test_validation_has_the_model_columns_and_shortest_way_hand_values(tmp_path, capsys):
    code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, ladder(True)), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    rows = read(tmp_path / "r" / "validation.csv")
    assert rows and {"xi_shortest", "xi_congestion", "xi_congestion_measured", "within_tolerance"} <= rows[0].keys()
    for r in rows:
        if r["element_type"] == "node":
            assert float(r["xi_shortest"]) == {"x": 1.0, "y": 0.0}[r["element"]]
            # at 0.02 trips/s the 20 m section is rarely occupied: congestion ξ lies between shortest and paper
            lo, hi = sorted([float(r["xi_shortest"]), float(r["xi_analytic"])])
            assert lo - 1e-12 <= float(r["xi_congestion"]) <= hi + 1e-12
            assert lo - 1e-12 <= float(r["xi_congestion_measured"]) <= hi + 1e-12
    text = (tmp_path / "r" / "summary.md").read_text()
    assert "| congestion (measured q) |" in text and "judges **congestion**" in text


def test_loads_with_a_simulation_section_writes_the_congestion_prediction(tmp_path, capsys):
    code, _, err = run_cli(capsys, "loads", write_yaml(tmp_path, ladder(True)), "--out", tmp_path / "a", "--no-figures")
    assert code == 0, err
    cong = read(tmp_path / "a" / "congestion.csv")
    paper = {r["node"]: float(r["xi"]) for r in read(tmp_path / "a" / "node_loads.csv")}
    assert [r["element"] for r in cong] == ["A", "B", "x", "y", "A-x", "x-B", "A-y", "y-B"] or len(cong) == 8
    for r in cong:
        if r["element_type"] == "node":
            assert float(r["xi_paper"]) == paper[r["element"]]
        if r["element"] in ("x", "y"):
            assert float(r["xi_shortest"]) == {"x": 1.0, "y": 0.0}[r["element"]]
    pairs = read(tmp_path / "a" / "congestion_pairs.csv")
    assert {(p["origin"], p["destination"]) for p in pairs} == {("A", "B"), ("B", "A")}
    for p in pairs:
        assert p["status"] == "converged"
        # travel 20 m at 1 m/s plus the crossing at x (1 s): a light-traffic trip is not faster
        assert 21.0 <= float(p["predicted_trip_time"]) < 23.0
    code, _, err = run_cli(capsys, "loads", write_yaml(tmp_path, ladder(False), "b.yaml"), "--out", tmp_path / "b",
                           "--no-figures")
    assert code == 0, err
    assert not (tmp_path / "b" / "congestion.csv").exists()


def test_tolerance_is_a_scenario_key_with_a_one_line_error(tmp_path, capsys):
    d = ladder(True)
    d["validation"] = {"tolerance": 0}
    code, _, err = run_cli(capsys, "check", write_yaml(tmp_path, d))
    assert code == 2 and "validation.tolerance" in err
