"""Defects found by stranger-testers (2026-12-24, second session) and leftovers of the earlier rounds."""

from __future__ import annotations

import os

import yaml

from helpers import run_cli

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = os.path.join(ROOT, "scenarios", "paper-four-docks.yaml")

GRAPHML = """<?xml version='1.0' encoding='utf-8'?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
  <key id="x" for="node" attr.name="x" attr.type="double"/>
  <key id="y" for="node" attr.name="y" attr.type="double"/>
  <key id="k" for="node" attr.name="kind" attr.type="string"/>
  <graph edgedefault="undirected">
    <node id="A"><data key="x">0</data><data key="y">0</data><data key="k">dock</data></node>
    <node id="m"><data key="x">10</data><data key="y">0</data></node>
    <node id="B"><data key="x">20</data><data key="y">0</data><data key="k">dock</data></node>
    <node id="n"><data key="x">10</data><data key="y">8</data></node>
    <edge source="m" target="B"/>
    <edge source="n" target="B"/>
    <edge source="A" target="m"/>
    <edge source="A" target="n"/>
  </graph>
</graphml>
"""


def test_a_graphml_layout_keeps_the_order_of_its_sections(tmp_path, capsys):
    # networkx lists a node's edges together (A-m, A-n, m-B, n-B): the file's order is m-B, n-B, A-m, A-n
    src = tmp_path / "hall.graphml"
    src.write_text(GRAPHML)
    code, _, se = run_cli(capsys, "convert", src, "--out", tmp_path / "hall.yaml")
    assert code == 0, se
    edges = yaml.safe_load((tmp_path / "hall.yaml").read_text())["network"]["edges"]
    assert [(e["from"], e["to"]) for e in edges] == [("m", "B"), ("n", "B"), ("A", "m"), ("A", "n")]


def test_export_then_convert_gives_the_same_tables(tmp_path, capsys):
    # the paper's workspace lists its sections in no node order; exported to GraphML and read back, the loads
    # tables were the same numbers in another row order
    code, _, se = run_cli(capsys, "export", PAPER, "--to", "graphml", "--out", tmp_path / "p.graphml")
    assert code == 0, se
    code, _, se = run_cli(capsys, "convert", tmp_path / "p.graphml", "--out", tmp_path / "p.yaml")
    assert code == 0, se
    back = yaml.safe_load((tmp_path / "p.yaml").read_text())
    one = yaml.safe_load(open(PAPER))
    assert [(e["from"], e["to"]) for e in back["network"]["edges"]] == \
        [(e["from"], e["to"]) for e in one["network"]["edges"]]
    (tmp_path / "p.yaml").write_text(yaml.safe_dump({**one, "network": back["network"]}, sort_keys=False))
    for name, scen in (("a", PAPER), ("b", tmp_path / "p.yaml")):
        code, _, se = run_cli(capsys, "loads", scen, "--out", tmp_path / name, "--no-figures")
        assert code == 0, se
    assert (tmp_path / "a" / "edge_loads.csv").read_text() == (tmp_path / "b" / "edge_loads.csv").read_text()
