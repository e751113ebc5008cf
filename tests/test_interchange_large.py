"""The two larger layout fixtures (a few hundred nodes each): tests/data/lif-hall.json and opentcs-hall.xml.

The expected sections are built here from the generator's hall (robotraffic.generators) by
the rules tests/data/make_layouts.py states, not read back from the converter.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
import yaml
from helpers import run_cli

from robotraffic.generators import grid_node_id, hall_document

DATA = Path(__file__).parent / "data"


def _make_layouts():
    spec = importlib.util.spec_from_file_location("make_layouts", DATA / "make_layouts.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


ML = _make_layouts()


def _row(a: str, b: str) -> int | None:
    if a.startswith("r") and b.startswith("r") and a.split("c")[0] == b.split("c")[0]:
        return int(a[1:].split("c")[0])
    return None


def _sections(doc):
    return {e["id"]: (e["from"], e["to"], bool(e.get("oneway", False)), e.get("speed_limit"), e.get("length"))
            for e in doc["network"]["edges"]}


def test_the_committed_fixtures_are_what_make_layouts_writes():
    for fname, make in ML.FILES.items():
        assert (DATA / fname).read_text(encoding="utf-8") == make(), fname


def _converted(capsys, tmp_path, src, *args):
    out = tmp_path / f"{src.stem}.yaml"
    code, so, se = run_cli(capsys, "convert", src, "--out", out, *args)
    assert code == 0, se
    assert run_cli(capsys, "check", out)[0] == 0
    return out, yaml.safe_load(out.read_text()), se


def _short(out: Path) -> None:
    """Fast settings for the big layouts: the memoryless rule (sparse linear algebra), the pairs among the
    first three docks, 300 s simulated; the network stays as converted."""
    doc = yaml.safe_load(out.read_text())
    docks = [n["id"] for n in doc["network"]["nodes"] if n.get("kind") == "dock"][:3]
    doc["demand"] = [{"from": a, "to": b} for a in docks for b in docks if a != b]
    doc["loads"] = {"rule": "no-backtrack"}
    doc["simulation"] = {**doc.get("simulation", {}), "duration": 300.0}
    out.write_text(yaml.safe_dump(doc, sort_keys=False))


def test_lif_hall_converts_to_the_hall_with_one_way_rows(tmp_path, capsys):
    p = ML.LIF_HALL
    hall = hall_document(p["rows"], p["cols"], spacing=p["spacing"], spur_docks=p["spur_docks"])
    expected = {}
    for e in hall["network"]["edges"]:
        a, b = e["from"], e["to"]
        r = _row(a, b)
        if r is not None:  # even rows eastbound, odd rows westbound, 0.8 m/s
            a, b = (a, b) if r % 2 == 0 else (b, a)
            expected[f"{a}-{b}"] = (a, b, True, 0.8, None)
        else:  # columns 1.2 m/s and spurs unlimited, both ways
            expected[f"{a}-{b}"] = (a, b, False, None if b.startswith("dock") else 1.2, None)
    out, doc, se = _converted(capsys, tmp_path, DATA / "lif-hall.json", "--vehicle-type", "acme.tugger")
    assert len(doc["network"]["nodes"]) == p["rows"] * p["cols"] + p["spur_docks"] == 296
    assert _sections(doc) == expected
    assert [n["id"] for n in doc["network"]["nodes"] if n.get("kind") == "dock"] == [
        f"dock{k}" for k in range(p["spur_docks"])]
    assert "demand" not in doc  # alternating one-way rows and two-way columns: every dock reaches every other
    _short(out)
    code, so, se = run_cli(capsys, "loads", out, "--out", tmp_path / "loads", "--no-figures")
    assert code == 0, se
    lines = (tmp_path / "loads" / "node_loads.csv").read_text().splitlines()
    assert len(lines) == 1 + 296 and lines[0] == "node,kind,xi,visits"


def test_lif_hall_for_the_forklift_keeps_columns_and_spurs_and_lists_reachable_pairs(tmp_path, capsys):
    import networkx as nx

    p = ML.LIF_HALL
    out, doc, se = _converted(capsys, tmp_path, DATA / "lif-hall.json", "--vehicle-type", "acme.forklift")
    assert len(doc["network"]["edges"]) == (p["rows"] - 1) * p["cols"] + p["spur_docks"]  # no row aisles
    assert f"left out {p['rows'] * (p['cols'] - 1)} edge(s) vehicle type 'acme.forklift' may not use" in se
    # reachable dock pairs: docks on spurs of the same column (an independent count with networkx)
    hall = hall_document(p["rows"], p["cols"], spacing=p["spacing"], spur_docks=p["spur_docks"])
    g = nx.Graph((e["from"], e["to"]) for e in hall["network"]["edges"] if _row(e["from"], e["to"]) is None)
    docks = [f"dock{k}" for k in range(p["spur_docks"])]
    pairs = [(a, b) for a in docks for b in docks if a != b and nx.has_path(g, a, b)]
    assert [(d["from"], d["to"]) for d in doc["demand"]] == pairs and pairs


@pytest.mark.slow  # ≈ 10-13 s: a few hundred nodes converted and simulated (make test-slow)
def test_opentcs_hall_converts_and_runs(tmp_path, capsys):
    p = ML.OPENTCS_HALL
    rows, cols = p["rows"], p["cols"]
    hall = hall_document(rows, cols, spacing=p["spacing"], spur_docks=p["spur_docks"])
    expected = {}
    for e in hall["network"]["edges"]:
        a, b = e["from"], e["to"]
        length = e.get("length", p["spacing"])
        if (a, b) == ML.LOCKED:
            continue
        if b.startswith("dock"):
            expected[f"{a}---{b}"] = (a, b, False, 0.5, length)
        elif _row(a, b) is not None:  # 1000 / 700 mm/s: the lower limit
            expected[f"{a}---{b}"] = (a, b, False, 0.7, length)
        else:  # two opposing 900 mm/s paths: one two-way section with the first path's name
            expected[f"{a}---{b}"] = (a, b, False, 0.9, length)
    out, doc, se = _converted(capsys, tmp_path, DATA / "opentcs-hall.xml")
    assert len(doc["network"]["nodes"]) == rows * cols + p["spur_docks"] == 310
    assert _sections(doc) == expected
    assert sorted(doc["simulation"]["fleet"]["start"]) == sorted(
        grid_node_id(r, c) for r in (0, rows - 1) for c in (0, cols - 1))
    assert "left out 1 locked path(s): r7c9 --- r7c10" in se
    assert f"{rows * (cols - 1) - 1} two-way section(s) whose directions have different maximum speeds" in se
    _short(out)
    code, so, se = run_cli(capsys, "run", out, "--out", tmp_path / "run", "--no-figures")
    assert code == 0, se
    assert (tmp_path / "run" / "trips.csv").read_text().count("\n") > 5
    assert (tmp_path / "run" / "node_loads.csv").read_text().count("\n") == 1 + 310


@pytest.mark.slow  # ≈ 10-13 s: a few hundred nodes converted and simulated (make test-slow)
def test_lif_hall_runs(tmp_path, capsys):
    out, doc, se = _converted(capsys, tmp_path, DATA / "lif-hall.json", "--vehicle-type", "acme.tugger")
    _short(out)
    code, so, se = run_cli(capsys, "run", out, "--out", tmp_path / "run", "--no-figures")
    assert code == 0, se
    assert (tmp_path / "run" / "trips.csv").read_text().count("\n") > 5
