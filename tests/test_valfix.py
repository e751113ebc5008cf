"""Input strictness and labels found by a stranger's test of the tool (issue 11 follow-up): booleans
are not numbers, sweep values are named in their errors, congestion_pairs.csv has one row per kind."""

from __future__ import annotations

import csv
import typing

import pytest
from pydantic import BaseModel, TypeAdapter, ValidationError

from helpers import run_cli, write_yaml
from robotraffic import scenario as scenario_module
from test_congestion_report import ladder


def _models() -> list[type[BaseModel]]:
    return [m for m in vars(scenario_module).values()
            if isinstance(m, type) and issubclass(m, BaseModel) and m.__module__ == scenario_module.__name__]


def _accepts(adapter: TypeAdapter, value) -> bool:
    try:
        adapter.validate_python(value)
    except ValidationError:
        return False
    return True


def _reads_as_number(adapter: TypeAdapter, value) -> bool:
    """The field takes ``value`` and keeps it a number (a boolean field turns 1 into True)."""
    try:
        got = adapter.validate_python(value)
    except ValidationError:
        return False
    return isinstance(got, (int, float)) and not isinstance(got, bool)


def test_no_numeric_field_reads_a_boolean_as_a_number():
    """Every field of the scenario models that takes the number 1 (or 1e-3, for fields below 1) must
    refuse True, and every field taking 0 must refuse False — by the field's own type and constraints
    (boolean fields such as ``oneway`` turn 1 into True and are not numeric)."""
    numeric = 0
    for model in _models():
        hints = typing.get_type_hints(model, include_extras=True)
        for name, info in model.model_fields.items():
            adapter = TypeAdapter(hints[name])
            for number, boolean in ((1, True), (1e-3, True), (0, False)):
                if _reads_as_number(adapter, number):
                    numeric += 1
                    assert not _accepts(adapter, boolean), f"{model.__name__}.{name} accepts {boolean}"
    assert numeric > 40  # the check saw the numeric fields (x, y, length, arrival_rate, seed, ...)


@pytest.mark.parametrize("value", ["true", "false"])
def test_a_boolean_arrival_rate_is_one_line_exit_2(tmp_path, capsys, value):
    d = ladder(True)
    text = write_yaml(tmp_path, d).read_text().replace("arrival_rate: 0.02", f"arrival_rate: {value}")
    f = tmp_path / "bool.yaml"
    f.write_text(text)
    code, out, err = run_cli(capsys, "run", f, "--out", tmp_path / "r", "--no-figures")
    assert code == 2 and not (tmp_path / "r").exists()
    assert err == f"robotraffic: error: {f}: simulation.arrival_rate: a number is required, not a boolean\n"


def test_the_schema_keeps_the_numeric_bounds():
    """The boolean guard stands after the constraints, so `robotraffic schema` still states them."""
    from robotraffic.scenario import scenario_schema

    props = scenario_schema()["$defs"]["SimulationConfig"]["properties"]
    assert props["arrival_rate"]["exclusiveMinimum"] == 0 and props["arrival_rate"]["type"] == "number"
    assert props["replications"]["minimum"] == 1 and props["replications"]["type"] == "integer"
    assert not any(k in p for p in props.values() for k in ("gt", "ge", "lt", "le"))


@pytest.mark.parametrize("values, line", [
    ("0.05,-0.1", "--set simulation.arrival_rate=-0.1: must be greater than 0"),
    ("true", "--set simulation.arrival_rate=true: a number is required, not a boolean"),
    ("0.05,0.1,0.050", "--set simulation.arrival_rate=0.05,0.1,0.050: 0.05 is given twice (a sweep point is run "
                       "once; add replications instead)"),
])
def test_a_refused_sweep_value_is_named_on_one_line(tmp_path, capsys, values, line):
    f = write_yaml(tmp_path, ladder(True, duration=200.0))
    code, out, err = run_cli(capsys, "sweep", f, "--set", f"simulation.arrival_rate={values}", "--out",
                             tmp_path / "s", "--no-figures")
    assert code == 2 and err == f"robotraffic: error: {f}: {line}\n"  # one line, no blank line before it
    assert not (tmp_path / "s").exists()


def test_a_key_in_two_set_options_is_refused(tmp_path, capsys):
    f = write_yaml(tmp_path, ladder(True, duration=200.0))
    code, _, err = run_cli(capsys, "sweep", f, "--set", "simulation.arrival_rate=0.01", "--set",
                           "simulation.arrival_rate=0.02", "--out", tmp_path / "s", "--no-figures")
    assert code == 2 and err.startswith(f"robotraffic: error: {f}: --set simulation.arrival_rate: the key is set by two --set options") and err.count("\n") == 1


def test_an_interrupted_sweep_without_runs_shows_the_grid(tmp_path):
    """The summary's grid line lists the values asked for, not those of the finished runs (none here)."""
    import pandas as pd

    from robotraffic.report.sweep_report import write_sweep_report
    from robotraffic.scenario import parse_scenario
    from robotraffic.sweep import METRICS, SweepResult

    keys = ["simulation.arrival_rate"]
    res = SweepResult(runs=pd.DataFrame(columns=["point", *keys, "replication", *METRICS]), summary=pd.DataFrame(),
                      failures=pd.DataFrame(columns=["point", *keys, "replication", "seed", "error"]),
                      timings=pd.DataFrame(columns=["point", "replication", "seconds"]), keys=keys,
                      interrupted=True, grid={"simulation.arrival_rate": [0.1, 0.05]})
    write_sweep_report(tmp_path / "s", parse_scenario(ladder(True)), res, argv=[], figures=False)
    text = (tmp_path / "s" / "summary.md").read_text()
    assert "Grid: simulation.arrival_rate ∈ {0.05, 0.1}; 0 runs completed" in text and "**interrupted**" in text


def test_the_grid_line_lists_the_values_in_the_order_of_the_points(tmp_path, capsys):
    """Values given in descending order: the grid line lists them sorted (issue 12) and says that the points
    are numbered in the order given, as the points table shows them."""
    f = write_yaml(tmp_path, ladder(True, duration=200.0))
    code, _, _ = run_cli(capsys, "sweep", f, "--set", "simulation.arrival_rate=0.02,0.01", "--set",
                         "simulation.speed=1.5,1.0", "--out", tmp_path / "s", "--no-figures")
    assert code == 0
    text = (tmp_path / "s" / "summary.md").read_text()
    assert "Grid: simulation.arrival_rate ∈ {0.01, 0.02} × simulation.speed ∈ {1.0, 1.5};" in text
    assert ("the points are numbered in the order given (simulation.arrival_rate: 0.02, 0.01; "
            "simulation.speed: 1.5, 1.0)") in text
    lines = text.splitlines()
    first = next(i for i, ln in enumerate(lines) if ln.startswith("| point |"))  # the points table
    rows = [[c.strip() for c in ln.split("|")[2:4]] for ln in lines[first + 2:first + 6]]
    assert rows == [["0.02", "1.5"], ["0.02", "1.0"], ["0.01", "1.5"], ["0.01", "1.0"]]


def _fleet_ladder() -> dict:
    d = ladder(True, duration=2000.0)
    d["network"]["nodes"].append({"id": "C", "x": 0, "y": -10, "kind": "dock"})
    d["network"]["edges"].append({"from": "A", "to": "C"})
    d["demand"] = [{"from": "A", "to": "B"}, {"from": "C", "to": "B"}]
    d["simulation"].update({"mode": "fleet", "fleet": {"robots": 2}, "arrival_rate": 0.01})
    return d


def test_congestion_pairs_have_a_kind_column_and_a_plain_status(tmp_path, capsys):
    """Fleet mode: the loaded pairs A→B, C→B and the empty trips B→A, B→C (from each destination to each
    origin); one row per (origin, destination, kind), the status column holds only the status."""
    code, _, err = run_cli(capsys, "loads", write_yaml(tmp_path, _fleet_ladder()), "--out", tmp_path / "a",
                           "--no-figures")
    assert code == 0, err
    text = (tmp_path / "a" / "congestion_pairs.csv").read_text().splitlines()
    assert text[0] == "origin,destination,kind,predicted_trip_time,predicted_wait,status"
    rows = [line.split(",") for line in text[1:]]
    assert sorted((r[0], r[1], r[2]) for r in rows) == [("A", "B", "loaded"), ("B", "A", "empty"),
                                                       ("B", "C", "empty"), ("C", "B", "loaded")]
    assert {r[5] for r in rows} == {"converged"}
    summary = (tmp_path / "a" / "summary.md").read_text()
    assert "routing at 0.01 tasks/s" in summary and "trips/s" not in summary.split("## Loads under congestion")[1]
    # open mode: one row per pair, kind trip, rate in trips/s
    code, _, err = run_cli(capsys, "loads", write_yaml(tmp_path, ladder(True), "o.yaml"), "--out", tmp_path / "o",
                           "--no-figures")
    assert code == 0, err
    text = (tmp_path / "o" / "congestion_pairs.csv").read_text().splitlines()
    assert sorted(line.split(",")[2] for line in text[1:]) == ["trip", "trip"]
    assert "routing at 0.02 trips/s" in (tmp_path / "o" / "summary.md").read_text()


def test_sweep_labels_name_tasks_in_fleet_mode():
    from robotraffic.report.sweep_report import key_words

    assert key_words("simulation.arrival_rate") == "arrival rate [trips/s]"
    assert key_words("simulation.arrival_rate", "open") == "arrival rate [trips/s]"
    assert key_words("simulation.arrival_rate", "fleet") == "task arrival rate [tasks/s]"
    assert key_words("simulation.fleet.robots", "fleet") == "fleet size [robots]"


def test_no_tolerance_verdict_where_the_congestion_models_are_not_computed(tmp_path, capsys, monkeypatch):
    """A ladder with a 58-section spur chain and a congestion state budget of 1 merged state
    (study.CONGESTION_MAX_STATES, patched): under shortest-unless-occupied neither congestion model is
    computed, so within_tolerance is empty in every row and the summary says so instead of naming a
    model it did not judge."""
    import importlib

    study = importlib.import_module("robotraffic.study")  # the module (the package exports a function of that name)
    monkeypatch.setattr(study, "CONGESTION_MAX_STATES", 1)
    d = ladder(True, duration=6000.0)
    d["simulation"]["routing"] = "shortest-unless-occupied"
    prev = "x"
    for i in range(1, 59):
        d["network"]["nodes"].append({"id": f"s{i}", "x": 10, "y": -5.0 * i})
        d["network"]["edges"].append({"from": prev, "to": f"s{i}"})
        prev = f"s{i}"
    code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, d), "--out", tmp_path / "r", "--no-figures")
    assert code == 0, err
    rows = list(csv.DictReader((tmp_path / "r" / "validation.csv").open()))
    assert rows and {r["within_tolerance"] for r in rows} == {""}
    assert {r["xi_congestion"] for r in rows} == {""} and {r["xi_congestion_measured"] for r in rows} == {""}
    text = (tmp_path / "r" / "summary.md").read_text()
    assert "`within_tolerance` in validation.csv is empty: **congestion**" in text
    assert "judges **" not in text
    # the spur's 2 × 58 structural zeros are left out of the paper model's error: x and y of both pairs remain
    assert "over 4 node row(s); 116 node row(s) where the simulation counted no visit" in text


def test_values_valid_only_together_are_accepted():
    """The per-value check uses each field's own type and bounds only: warm-up 300 s is refused against the
    file's 200 s duration, yet fine with the swept 1000 s; a point where it is not is refused with its values."""
    from robotraffic.errors import ScenarioError
    from robotraffic.scenario import parse_scenario
    from robotraffic.sweep import expand_grid

    sc = parse_scenario(ladder(True, duration=200.0))
    points = expand_grid(sc, {"simulation.warmup": [300], "simulation.duration": [1000]}, file="f.yaml")
    assert [p for p, _ in points] == [{"simulation.warmup": 300, "simulation.duration": 1000}]
    with pytest.raises(ScenarioError) as exc:
        expand_grid(sc, {"simulation.warmup": [300], "simulation.duration": [1000, 250]}, file="f.yaml")
    assert str(exc.value) == ("f.yaml: simulation.warmup: warmup must be shorter than duration "
                              "(with --set simulation.warmup=300, simulation.duration=250)")
