"""Defects a first-time user found (stranger test of 2026-12-16): report folder permissions, the
start-place count, the freeze wording of the summary."""

from __future__ import annotations

import os
import stat

import yaml

from helpers import ONE_LINE, run_cli, write_yaml

DATA = os.path.join(os.path.dirname(__file__), "data")


def test_report_folder_follows_the_umask(tmp_path, capsys):
    old = os.umask(0o022)
    try:
        code, _, err = run_cli(capsys, "loads", os.path.join(DATA, "tiny-grid.yaml"), "--out", tmp_path / "rep",
                               "--no-figures")
    finally:
        os.umask(old)
    assert code == 0, err
    mode = stat.S_IMODE(os.stat(tmp_path / "rep").st_mode)
    assert mode == 0o755, oct(mode)  # mkdtemp alone gives 0700: nobody else could read the report


def test_start_overflow_names_every_robot_sent_there(tmp_path, capsys):
    doc = yaml.safe_load(open(os.path.join(DATA, "tiny-grid.yaml")))
    doc["simulation"]["fleet"] = {"robots": 5, "start": ["r0c0", "r1c3"]}
    # robots 0, 2, 4 start at r0c0 (start[i mod 2]): 3 robots for room 1
    code, _, err = run_cli(capsys, "check", write_yaml(tmp_path, doc))
    assert code == 2 and ONE_LINE.match(err), err
    assert "puts 3 of the 5 robots at 'r0c0'" in err and "simulation.fleet.start.0" in err


def test_summary_tells_watchdog_gridlocks_from_unresolved_deadlocks(tmp_path, capsys):
    # hold-and-wait on the tiny grid deadlocks within seconds (tests/data/tiny-grid.yaml), long
    # before stall_timeout: the watchdog finds nothing, the freeze is a deadlock nothing resolved
    doc = yaml.safe_load(open(os.path.join(DATA, "tiny-grid.yaml")))
    doc["simulation"].update({"traffic_control": "hold-and-wait", "on_gridlock": "halt", "stall_timeout": 3000})
    code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, doc), "--out", tmp_path / "rep", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "rep" / "summary.md").read_text()
    kinds = [ln.split(",")[2] for ln in (tmp_path / "rep" / "deadlocks.csv").read_text().splitlines()[1:]]
    assert "gridlock" not in kinds and "deadlock" in kinds
    row = next(ln for ln in text.splitlines() if ln.startswith("| gridlocks (found by the watchdog"))
    assert row.rstrip(" |").endswith("| 0")
    assert "| freezes (gridlocks, and deadlocks no re-routing resolved" in text


def test_critical_points_say_when_the_robot_is_the_default(tmp_path, capsys):
    doc = yaml.safe_load(open(os.path.join(DATA, "tiny-grid.yaml")))
    doc.pop("robot", None)
    code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, doc), "--out", tmp_path / "a", "--no-figures")
    assert code == 0, err
    assert "no `robot:` section" in (tmp_path / "a" / "summary.md").read_text()
    doc["robot"] = {"wheel_base": 0.6}
    code, _, err = run_cli(capsys, "run", write_yaml(tmp_path, doc, "b.yaml"), "--out", tmp_path / "b", "--no-figures")
    assert code == 0, err
    text = (tmp_path / "b" / "summary.md").read_text()
    assert "## Critical points" in text and "no `robot:` section" not in text


def test_unknown_keys_suggest_the_key_their_section_allows(tmp_path, capsys):
    doc = yaml.safe_load(open(os.path.join(DATA, "tiny-grid.yaml")))
    doc["simulation"]["fleet"]["robts"] = 3  # 'robots' of simulation.fleet, not a key of another section
    code, _, err = run_cli(capsys, "check", write_yaml(tmp_path, doc))
    assert code == 2 and ONE_LINE.match(err), err
    assert err.rstrip().endswith("simulation.fleet.robts: unknown key (did you mean 'robots'?)"), err
    doc = yaml.safe_load(open(os.path.join(DATA, "tiny-grid.yaml")))
    doc["simulation"]["zzzz"] = 1  # nothing close: no suggestion
    code, _, err = run_cli(capsys, "check", write_yaml(tmp_path, doc, "b.yaml"))
    assert code == 2 and err.rstrip().endswith("simulation.zzzz: unknown key"), err


def test_a_reader_that_leaves_early_is_not_a_failure():
    import subprocess
    import sys

    # `robotraffic check X | true`: the pipe closes before check writes; exit 0, nothing on stderr
    code = ("import os, sys; r, w = os.pipe(); os.close(r); os.dup2(w, 1); "
            "from robotraffic.cli import main; sys.exit(main(['check', sys.argv[1]]))")
    p = subprocess.run([sys.executable, "-c", code, os.path.join(DATA, "tiny-grid.yaml")], capture_output=True, text=True)
    assert p.returncode == 0 and p.stderr == "", (p.returncode, p.stderr)
