"""Issue 12: results a reader can trust (checks that hold, one-line errors, honest figures and tables)."""

from __future__ import annotations

import re

import pytest
import yaml

from conftest import SCENARIOS
from robotraffic.cli import main

PAPER = SCENARIOS / "paper-two-docks.yaml"
ONE_LINE = re.compile(r"^robotraffic: error: [^\n]+: [^\n]+\n$")


def run_cli(capsys, *args):
    code = main([str(a) for a in args])
    cap = capsys.readouterr()
    return code, cap.out, cap.err


def write(tmp_path, doc, name="s.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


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
