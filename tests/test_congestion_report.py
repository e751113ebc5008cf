"""Congestion models in the reports (issue 11): validation.csv's model columns and tolerance verdict,
congestion.csv / congestion_pairs.csv of `loads` on a scenario with a simulation section."""

from __future__ import annotations

import csv

import numpy as np
import pytest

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
    lo = np.array([0.40, 0.45, 0.39, 0.10, 0.10, 0.42, 0.10, 0.47])
    hi = np.array([0.44, 0.48, 0.44, 0.50, 0.12, 0.44, 0.20, 0.49])
    xi = np.array([0.42, 0.46, 0.42, 0.30, np.nan, 0.46, 0.30, 0.44])
    # margins [ξ-0.02, ξ+0.02]: [0.40, 0.44] holds row 0 exactly; [0.44, 0.48] holds row 1; row 2 starts
    # below 0.40 but overlaps; row 3 is wider than 0.04; NaN: no verdict; row 5 [0.42, 0.44] starts below
    # 0.44 and overlaps; row 6 ends at 0.20 < 0.28: wholly below; row 7 starts at 0.47 > 0.46: wholly above
    assert within_tolerance(lo, hi, xi, 0.02).tolist() == [
        "true", "true", "undecided", "undecided", "", "undecided", "false", "false"]


def test_three_valued_verdict_on_wilson_intervals_by_hand():
    """Wilson intervals in closed form: k = 0 of n gives [0, z²/(n + z²)]; k = n/2 gives
    0.5 ± z √(1/(4n) + z²/(4n²)) / (1 + z²/n). The verdict of validate() (through wilson_intervals)
    must match the hand intervals against ξ ± 0.02."""
    from robotraffic.validation import wilson_intervals

    z2 = 1.959963984540054 ** 2
    k = np.array([0, 0, 500, 500, 5000, 5000, 5000])
    n = np.array([60, 1000, 1000, 1000, 10000, 10000, 10000])
    xi = np.array([0.0, 0.0, 0.3, 0.5, 0.5, 0.515, 0.47])
    lo, hi = wilson_intervals(k, n)
    assert hi[0] == pytest.approx(z2 / (60 + z2), abs=1e-15)  # 0.0602 > 0.02: cannot tell
    assert hi[1] == pytest.approx(z2 / (1000 + z2), abs=1e-15)  # 0.0038 ≤ 0.02: within
    half = [z2 ** 0.5 * (1 / (4 * m) + z2 / (4 * m * m)) ** 0.5 / (1 + z2 / m) for m in (1000, 10000)]
    assert half[0] == pytest.approx(0.0309, abs=1e-4) and half[1] == pytest.approx(0.0098, abs=1e-4)
    assert lo[2] == pytest.approx(0.5 - half[0], abs=1e-15)
    # n = 1000 at 0.5: [0.469, 0.531] lies wholly above 0.3 + 0.02; wider than 0.04, so only undecided at
    # ξ = 0.5; n = 10000: [0.4902, 0.5098] inside [0.48, 0.52]; at ξ = 0.515 it overlaps 0.495; at ξ = 0.47
    # it starts above 0.49: wholly outside
    assert within_tolerance(lo, hi, xi, 0.02).tolist() == [
        "undecided", "true", "false", "undecided", "true", "undecided", "false"]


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


def _error_table(summary: str) -> list[str]:
    """The rows of the summary's per-model error table."""
    lines = summary.splitlines()
    start = lines.index("| model | mean abs. error | max abs. error | binomial noise | within | outside | undecided |")
    out = []
    for line in lines[start + 2:]:
        if not line.startswith("| "):
            break
        out.append(line)
    return out


def test_an_unused_spur_leaves_the_model_errors_unchanged(tmp_path, capsys):
    """Structural zeros (no simulated visit, every model ξ = 0) are left out of the per-model errors: the
    ladder with an unused two-node spur at x (no dock on it, so no trip can pass) has the same trips and
    must give the same error table as the ladder itself, although averaging the spur's zero rows in would
    halve the paper model's mean error."""
    base = ladder(True)
    base["simulation"]["routing"] = "shortest-unless-occupied"
    spur = ladder(True)
    spur["simulation"]["routing"] = "shortest-unless-occupied"
    spur["network"]["nodes"] += [{"id": "s1", "x": 10, "y": -8}, {"id": "s2", "x": 10, "y": -16}]
    spur["network"]["edges"] += [{"from": "x", "to": "s1"}, {"from": "s1", "to": "s2"}]
    for name, d in (("a", base), ("b", spur)):
        code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, d, f"{name}.yaml"), "--out", tmp_path / name,
                               "--no-figures")
        assert code == 0, err
    assert (tmp_path / "a" / "trips.csv").read_bytes() == (tmp_path / "b" / "trips.csv").read_bytes()
    with_spur = (tmp_path / "b" / "summary.md").read_text()
    table = _error_table((tmp_path / "a" / "summary.md").read_text())
    assert len(table) == 4 and _error_table(with_spur) == table
    assert table[3].startswith("| congestion (measured q) |")  # fitted on the same run: the summary says so
    assert "from this same run's counts (fitted on the simulation it is compared with)" in with_spur
    assert "4 node row(s) where the simulation counted no visit and every model gives ξ = 0" in with_spur
    rows = [r for r in read(tmp_path / "b" / "validation.csv") if r["element_type"] == "node"]
    spur_rows = [r for r in rows if r["element"] in ("s1", "s2")]
    assert len(spur_rows) == 4 and all(float(r[c]) == 0.0 for r in spur_rows for c in
                                       ("xi_empirical", "xi_analytic", "xi_shortest", "xi_congestion",
                                        "xi_congestion_measured"))
    # the rule matters: over all node rows the paper model's error is half the table's
    kept = [abs(float(r["xi_analytic"]) - float(r["xi_empirical"])) for r in rows if r not in spur_rows]
    every = [abs(float(r["xi_analytic"]) - float(r["xi_empirical"])) for r in rows]
    assert f"| paper | {np.mean(kept):.4f} |" in table[0]
    assert np.mean(every) == pytest.approx(np.mean(kept) / 2, rel=1e-12)
    assert {r["within_tolerance"] for r in rows} <= {"true", "false", "undecided"}


def test_within_tolerance_never_judges_empty_xi():
    """The routing's model, the measured-q model when the fixed point has no values, else none (the
    congestion models are not computed on large networks): within_tolerance then stays empty."""
    from robotraffic.validation import judged_model

    nan = np.full(3, np.nan)
    full = np.full(3, 0.5)
    t = {"trips": np.full(3, 40), "xi_analytic": full, "xi_shortest": nan, "xi_congestion": nan,
         "xi_congestion_measured": nan}
    assert judged_model("statistical", t) == "paper"
    assert judged_model("shortest", t) is None
    assert judged_model("shortest-unless-occupied", t) is None
    t["xi_congestion_measured"] = full
    assert judged_model("shortest-unless-occupied", t) == "congestion (measured q)"
    t["xi_congestion"] = np.array([0.5, np.nan, 0.5])
    assert judged_model("shortest-unless-occupied", t) == "congestion (measured q)"
    t["xi_congestion"] = full
    t["xi_shortest"] = full
    assert judged_model("shortest-unless-occupied", t) == "congestion"
    assert judged_model("shortest", t) == "shortest"
