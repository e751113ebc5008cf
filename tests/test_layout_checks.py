"""Road sections that cross away from a shared node: found, said by `check` and `run`, and only those."""

from __future__ import annotations

import yaml

from conftest import SCENARIOS
from helpers import run_cli, write_yaml
from robotraffic.generators import grid_document
from robotraffic.layout_checks import unjoined_crossings
from robotraffic.scenario import parse_scenario


def _net(nodes, edges):
    """The network of a layout whose only docks are the first two nodes (the others crossings), with a
    demand between them: the rest may be disconnected, as layout mistakes are."""
    return parse_scenario({"network": {"nodes": [{"id": i, "x": x, "y": y, "kind": "dock" if k < 2 else "crossing"}
                                                 for k, (i, x, y, _) in enumerate(nodes)],
                                       "edges": edges},
                           "demand": [{"from": nodes[0][0], "to": nodes[1][0]}]}).network


def test_crossings_overlaps_and_joined_sections():
    # an X of two sections without a node in the middle: they cross at (5, 5)
    x = _net([("a", 0, 0, "dock"), ("b", 10, 10, "dock"), ("c", 0, 10, "dock"), ("d", 10, 0, "dock")],
             [{"from": "a", "to": "b"}, {"from": "c", "to": "d"}])
    assert unjoined_crossings(x) == [("a-b", "c-d", 5.0, 5.0)]
    # the same with a crossing node m: four sections meeting at m, nothing to say
    m = _net([("a", 0, 0, "dock"), ("b", 10, 10, "dock"), ("c", 0, 10, "dock"), ("d", 10, 0, "dock"),
              ("m", 5, 5, "crossing")],
             [{"from": "a", "to": "m"}, {"from": "m", "to": "b"}, {"from": "c", "to": "m"}, {"from": "m", "to": "d"}])
    assert unjoined_crossings(m) == []
    # two sections from one node along the same heading overlap (the shorter one's end lies on the other);
    # at a right angle, or a straight continuation, they do not
    o = _net([("a", 0, 0, "dock"), ("b", 10, 0, "dock"), ("c", 4, 0, "crossing"), ("d", 0, 7, "dock"),
              ("e", -3, 0, "dock")],
             [{"from": "a", "to": "b"}, {"from": "a", "to": "c"}, {"from": "a", "to": "d"}, {"from": "a", "to": "e"}])
    assert unjoined_crossings(o) == [("a-b", "a-c", 4.0, 0.0)]
    # a T: a section ending on another's middle without a node there meets it (a node is missing)
    t = _net([("a", 0, 0, "dock"), ("b", 10, 0, "dock"), ("c", 5, 5, "dock"), ("p", 5, 0.0, "crossing")],
             [{"from": "a", "to": "b"}, {"from": "c", "to": "p"}])
    assert unjoined_crossings(t) == [("a-b", "c-p", 5.0, 0.0)]


def test_bundled_layouts_and_grids_have_none():
    for f in sorted(SCENARIOS.glob("*.yaml")):
        sc = parse_scenario(yaml.safe_load(f.read_text()))
        assert unjoined_crossings(sc.network) == [], f.name
    assert unjoined_crossings(parse_scenario(grid_document(12, 12)).network) == []


def test_check_and_run_say_so(tmp_path, capsys):
    d = {"name": "x", "network": {
        "nodes": [{"id": "a", "x": 0, "y": 0, "kind": "dock"}, {"id": "b", "x": 10, "y": 10, "kind": "dock"},
                  {"id": "c", "x": 0, "y": 10, "kind": "dock"}, {"id": "d", "x": 10, "y": 0, "kind": "dock"},
                  {"id": "e", "x": 20, "y": 5, "kind": "dock"}],
        "edges": [{"from": "a", "to": "b"}, {"from": "c", "to": "d"}, {"from": "b", "to": "e"}, {"from": "d", "to": "e"}]},
        "simulation": {"duration": 300}}
    p = write_yaml(tmp_path, d)
    code, out, _ = run_cli(capsys, "check", p)
    assert code == 0 and "road sections cross without a node where they meet: a-b and c-d at (5, 5)" in out
    code, _, err = run_cli(capsys, "run", p, "--out", tmp_path / "r", "--no-figures")
    assert code == 0 and "robotraffic: warning: road sections cross without a node" in err
    # the summary says it too, under the network (the stranger found it on the terminal only)
    text = (tmp_path / "r" / "summary.md").read_text()
    assert "**Layout: Road sections cross without a node where they meet: a-b and c-d at (5, 5);" in text
    code, _, err = run_cli(capsys, "loads", p, "--out", tmp_path / "l", "--no-figures")
    assert code == 0, err
    assert "**Layout: Road sections cross" in (tmp_path / "l" / "summary.md").read_text()
    # and a layout without such sections says nothing
    d["network"]["edges"] = [{"from": "a", "to": "c"}, {"from": "c", "to": "b"}, {"from": "b", "to": "e"},
                             {"from": "d", "to": "e"}]
    code, _, _ = run_cli(capsys, "run", write_yaml(tmp_path, d, "ok.yaml"), "--out", tmp_path / "r2", "--no-figures")
    assert code == 0 and "**Layout:" not in (tmp_path / "r2" / "summary.md").read_text()


def test_a_section_through_a_node_is_named_as_such():
    """A second stranger's n10-n12 ran straight through node n11: the note said to put a node where one is."""
    from robotraffic.layout_checks import crossing_notes
    from robotraffic.scenario import parse_scenario

    d = {"name": "t", "network": {"nodes": [{"id": "n10", "x": 0, "y": 6, "kind": "dock"}, {"id": "n11", "x": 6, "y": 6},
                                            {"id": "n12", "x": 12, "y": 6, "kind": "dock"}],
                                  "edges": [{"from": "n10", "to": "n11"}, {"from": "n11", "to": "n12"},
                                            {"from": "n10", "to": "n12"}]}}
    (line,) = crossing_notes(parse_scenario(d).network)
    assert "n10-n11 and n10-n12 at (6, 6), where n10-n12 runs through node n11" in line
    assert line.endswith("(a section that runs through a node: split it at that node)")
