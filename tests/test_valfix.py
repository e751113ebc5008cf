"""Input strictness and labels found by a stranger's test of the tool (issue 11 follow-up): booleans
are not numbers, sweep values are named in their errors, congestion_pairs.csv has one row per kind."""

from __future__ import annotations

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
