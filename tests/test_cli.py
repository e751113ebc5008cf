"""The command line: reports, exit codes and one-line errors for bad input."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from conftest import SCENARIOS
from helpers import run_cli
from robotraffic.generators import grid_document

PAPER = SCENARIOS / "paper-two-docks.yaml"


def write(tmp_path, text, name="s.yaml"):
    p = tmp_path / name
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text if isinstance(text, str) else yaml.safe_dump(text))
    return p


def test_check_and_schema(capsys):
    code, out, _ = run_cli(capsys, "check", PAPER)
    assert code == 0 and "valid scenario" in out
    code, out, _ = run_cli(capsys, "schema")
    schema = json.loads(out)
    assert code == 0 and "network" in schema["properties"] and "from" in json.dumps(schema)


def test_loads_report_files_columns_and_determinism(tmp_path, capsys):
    a, b = tmp_path / "a", tmp_path / "b"
    assert run_cli(capsys, "loads", SCENARIOS / "paper-production.yaml", "--out", a)[0] == 0
    assert run_cli(capsys, "loads", SCENARIOS / "paper-production.yaml", "--out", b, "--no-figures")[0] == 0
    expected = {
        "node_loads.csv": ["node", "kind", "xi", "visits"],
        "node_loads_by_od.csv": ["origin", "destination", "share", "node", "xi", "visits"],
        "edge_loads.csv": ["edge", "from", "to", "xi_forward", "xi_backward", "xi"],
        "edge_loads_by_od.csv": ["origin", "destination", "share", "edge", "from", "to", "xi_forward", "xi_backward", "xi"],
        "loads_meta.csv": ["origin", "destination", "rule", "method", "trips_enumerated", "states", "bound"],
    }
    for name, cols in expected.items():
        assert list(pd.read_csv(a / name).columns) == cols
        assert (a / name).read_bytes() == (b / name).read_bytes()
    assert (a / "figures" / "loads_map.png").stat().st_size > 10_000
    assert "figures/loads_map.png" in (a / "summary.md").read_text()
    man = json.loads((a / "manifest.json").read_text())
    assert len(man["scenario_sha256"]) == 64 and man["seed"] == 7
    nodes = pd.read_csv(a / "node_loads.csv")
    by_od = pd.read_csv(a / "node_loads_by_od.csv")
    # totals are the share-weighted sums of the per-pair loads; shares sum to 1
    weighted = (by_od.xi * by_od.share).groupby(by_od.node).sum()
    assert (nodes.set_index("node").xi - weighted).abs().max() < 1e-9
    assert by_od.groupby(["origin", "destination"]).share.first().sum() == pytest.approx(1.0)
    meta = pd.read_csv(a / "loads_meta.csv")
    assert (meta.method == "exact").all() and (meta.bound == 0).all()


def test_console_script_exit_codes(tmp_path):
    exe = Path(sys.executable).parent / "robotraffic"
    ok = subprocess.run([exe, "loads", PAPER, "--out", tmp_path / "r", "--no-figures"], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    bad = subprocess.run([exe, "check", tmp_path / "missing.yaml"], capture_output=True, text=True)
    assert bad.returncode == 2
    assert bad.stderr.strip().splitlines() == [f"robotraffic: error: {tmp_path / 'missing.yaml'}: no such file"]
    assert "Traceback" not in bad.stderr


def _doc():
    return yaml.safe_load(PAPER.read_text())


def _mut(fn):
    d = _doc()
    fn(d)
    return d


BOMB = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{c}: &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n" for p, c in zip("abcdefgh", "bcdefghi")
)

BAD = {
    "empty": ("", "(document)|empty"),
    "not-a-mapping": ("- 1\n- 2\n", "mapping"),
    "binary": (b"\x89PNG\r\n\x1a\n\x00\x00\x00", "binary"),
    "bad-utf8": (b"name: \xff\xfe\n", "UTF-8"),
    "malformed": ("name: [unclosed\n", "not valid YAML"),
    "alias-bomb": (BOMB, "alias"),
    "unknown-key": (_mut(lambda d: d.update(colour="red")), "colour: unknown key"),
    "unknown-nested-key": (_mut(lambda d: d["network"]["edges"][0].update(lenght=3)), "network.edges.0.lenght: unknown key"),
    "negative-length": (_mut(lambda d: d["network"]["edges"][2].update(length=-1)), "network.edges.2.length"),
    "nan-length": (_mut(lambda d: d["network"]["edges"][2].update(length=float("nan"))), "network.edges.2.length"),
    "inf-coordinate": (_mut(lambda d: d["network"]["nodes"][1].update(x=float("inf"))), "network.nodes.1.x"),
    "string-number": (_mut(lambda d: d["network"]["nodes"][1].update(x="far")), "network.nodes.1.x"),
    "unknown-node": (_mut(lambda d: d["network"]["edges"][1].update(to="Z")), "network.edges.1.to: unknown node 'Z'"),
    "duplicate-node": (_mut(lambda d: d["network"]["nodes"].append(dict(d["network"]["nodes"][0]))), "network.nodes.11.id: duplicate"),
    "self-loop": (_mut(lambda d: d["network"]["edges"].append({"from": "e", "to": "e"})), "self-loop"),
    "parallel-section": (_mut(lambda d: d["network"]["edges"].append({"from": "l", "to": "A", "id": "x"})), "network.edges.14: a second road section"),
    "parallel-oneway": (_mut(lambda d: d["network"]["edges"].append({"from": "A", "to": "l", "id": "x", "oneway": True})), "network.edges.14: a second road section from 'A' to 'l'"),
    "whitespace-id": (_mut(lambda d: d["network"]["nodes"][4].update(id="e 1")), "network.nodes.4.id"),
    "negative-share": (_mut(lambda d: d["demand"][0].update(share=-1)), "demand.0.share"),
    "demand-not-dock": (_mut(lambda d: d["demand"][0].update(to="l")), "demand.0.to: node 'l' is a crossing"),
    "unreachable": (_mut(lambda d: d["network"]["edges"][:] and d["network"]["edges"].__setitem__(slice(None), [e for e in d["network"]["edges"] if "C" not in (e["from"], e["to"])])), "demand.0: 'C' cannot be reached"),
    "bad-rule": (_mut(lambda d: d["loads"].update(rule="random")), "loads.rule"),
    "eps-too-big": (_mut(lambda d: d["loads"].update(eps=2)), "loads.eps"),
    "no-network": ({"name": "x"}, "network: required key is missing"),
    "zero-lanes": (_mut(lambda d: d["network"]["edges"][0].update(lanes=0)), "network.edges.0.lanes"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_is_one_line_exit_2_and_writes_nothing(case, tmp_path, capsys):
    content, fragment = BAD[case]
    path = write(tmp_path, content)
    out_dir = tmp_path / "report"
    code, _, err = run_cli(capsys, "loads", path, "--out", out_dir)
    lines = err.strip().splitlines()
    assert code == 2, err
    assert len(lines) == 1 and lines[0].startswith(f"robotraffic: error: {path}: "), err
    assert any(f in lines[0] for f in fragment.split("|")), lines[0]
    assert "Traceback" not in err
    assert not out_dir.exists()
    assert [p.name for p in tmp_path.iterdir()] == ["s.yaml"]


def test_missing_file_and_directory(tmp_path, capsys):
    code, _, err = run_cli(capsys, "check", tmp_path)
    assert code == 2 and "directory" in err


def test_budget_message_names_the_setting_and_points_to_monte_carlo(tmp_path, capsys):
    d = grid_document(6, 6)
    d["loads"] = {"method": "exact"}
    d["limits"] = {"max_states": 20_000}
    code, _, err = run_cli(capsys, "loads", write(tmp_path, d), "--out", tmp_path / "r")
    assert code == 2
    assert "limits.max_states=20000" in err and "monte-carlo" in err and "eps" in err
    assert not (tmp_path / "r").exists()


def test_failed_run_keeps_the_previous_report(tmp_path, capsys):
    out_dir = tmp_path / "r"
    assert run_cli(capsys, "loads", PAPER, "--out", out_dir, "--no-figures")[0] == 0
    before = (out_dir / "node_loads.csv").read_bytes()
    d = _doc()
    d["loads"] = {"method": "exact"}
    d["limits"] = {"max_states": 3}
    assert run_cli(capsys, "loads", write(tmp_path, d, "b.yaml"), "--out", out_dir)[0] == 2
    assert (out_dir / "node_loads.csv").read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.yaml", "r"]
