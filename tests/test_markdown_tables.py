"""Every markdown table the reports write is well formed: the header, the separator and every row
have the same number of cells (a stranger found a sweep summary whose header had an empty cell and
one column more than its separator). Checked on the bundled example reports and on a sweep where no
load model has values."""

from __future__ import annotations

import re

import yaml

from conftest import ROOT, SCENARIOS
from helpers import run_cli, write_yaml


def _cells(line: str) -> int:
    return len(re.split(r"(?<!\\)\|", line.strip())[1:-1])


def table_problems(text: str) -> list[str]:
    out = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("|") and i + 1 < len(lines) and re.match(r"^\|(\s*:?-+:?\s*\|)+\s*$", lines[i + 1]):
            n = _cells(lines[i])
            if "|  |" in lines[i] or "| |" in lines[i]:
                out.append(f"line {i + 1}: an empty header cell: {lines[i]}")
            j = i + 1
            while j < len(lines) and lines[j].startswith("|"):
                if _cells(lines[j]) != n:
                    out.append(f"line {j + 1}: {_cells(lines[j])} cells, header {n}: {lines[j][:120]}")
                j += 1
            i = j
        else:
            i += 1
    return out


def test_bundled_reports_tables_are_well_formed():
    files = sorted((ROOT / "reports").glob("*/summary.md"))
    assert len(files) >= 8
    problems = {str(f.relative_to(ROOT)): table_problems(f.read_text()) for f in files}
    assert not any(problems.values()), {k: v for k, v in problems.items() if v}


def test_table_check_finds_a_broken_table():
    assert table_problems("| a | b |\n|---|---:|\n| 1 | 2 |\n") == []
    assert len(table_problems("| a |  | b |\n|---|---:|\n| 1 | 2 |\n")) == 3  # the empty cell, two short lines


def test_sweep_with_nothing_to_compare_writes_well_formed_tables(tmp_path, capsys):
    d = yaml.safe_load((SCENARIOS / "paper-four-docks.yaml").read_text())
    d["simulation"]["duration"] = 200.0  # too short for 30 trips a pair: no model is compared
    code, _, err = run_cli(capsys, "sweep", write_yaml(tmp_path, d), "--set", "simulation.arrival_rate=0.02,0.05",
                           "--out", tmp_path / "s", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "s" / "summary.md").read_text()
    assert "## Load models against the simulation" in text and "nothing to compare" in text
    assert table_problems(text) == [] and "nan" not in text
