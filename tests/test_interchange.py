"""Layouts from VDA LIF and openTCS plant models (issue 14, first half), and LIF export.

The small fixtures tests/data/lif-small.json and tests/data/opentcs-small.xml are written by
hand from the specifications (LIF 1.0.0 section 8; openTCS model-7.0.0.xsd); the expected
sections below are read off those files by hand, and the expected loads are closed forms of
the choice rule (DESIGN §3), not outputs of the code.
"""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import pytest
import yaml
from helpers import ONE_LINE, node_dict, run_cli

from robotraffic.interchange import convert_layout, lif_document
from robotraffic.loads import od_loads
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario, parse_scenario

DATA = Path(__file__).parent / "data"
LIF = DATA / "lif-small.json"
TCS = DATA / "opentcs-small.xml"
D_N2 = math.dist((5, 0), (7.5, 4))  # N1-N2 and N2-N3 of lif-small.json (and P2-P3, P3-P4 of opentcs-small.xml)


def sections(doc):
    """{id: (from, to, oneway, speed_limit, length)} of a scenario document."""
    return {e["id"]: (e["from"], e["to"], bool(e.get("oneway", False)), e.get("speed_limit"), e.get("length"))
            for e in doc["network"]["edges"]}


def xi(doc, s, t, rule="edge-simple"):
    sc = parse_scenario(doc)
    net = RoadNetwork(sc)
    return node_dict(net, od_loads(net, s, t, rule=rule, method="exact").node_xi)


def choice(d_take, d_other):
    """Probability of the candidate at distance d_take against one other at d_other (the 1/d rule)."""
    return (1 / d_take) / (1 / d_take + 1 / d_other)


def convert(capsys, tmp_path, src, *args, name="s.yaml"):
    out = tmp_path / name
    code, so, se = run_cli(capsys, "convert", src, "--out", out, *args)
    return code, so, se, out


# ----------------------------------------------------------------------------- LIF import


def test_lif_small_for_the_tugger_maps_edges_pairs_and_speeds_as_written(tmp_path, capsys):
    code, so, se, out = convert(capsys, tmp_path, LIF, "--vehicle-type", "acme.tugger")
    assert code == 0, se
    doc = yaml.safe_load(out.read_text())
    assert [(n["id"], n["x"], n["y"], n.get("kind", "crossing")) for n in doc["network"]["nodes"]] == [
        ("D1", 0, 0, "dock"), ("N1", 5, 0, "crossing"), ("N2", 7.5, 4, "crossing"), ("N3", 10, 0, "crossing"),
        ("D2", 15, 0, "dock")]
    assert sections(doc) == {
        "D1-N1": ("D1", "N1", False, 1.0, None),   # the opposing pair D1-N1 / N1-D1
        "N1-N3": ("N1", "N3", False, 0.5, None),
        "N1-N2": ("N1", "N2", True, 0.8, None),    # one edge, one arc
        "N2-N3": ("N2", "N3", True, None, None),
        "N3-D2": ("N3", "D2", False, None, None),
    }
    assert "demand" not in doc  # every dock reaches every other: the scenario default
    # the properties the scenario cannot hold are named, with counts read off the file
    # rotationAllowed only where true (one tugger edge, line 51 of the file): false loses nothing
    assert "rotationAllowed (1 edge)" in se and "trajectory (1 edge)" in se and "theta (1 node)" in se
    assert "actions (1 node)" in se and "stationPosition" not in se
    assert out.read_text().startswith("# converted by robotraffic from lif-small.json: VDA LIF 1.0.0")
    assert run_cli(capsys, "check", out)[0] == 0


def test_lif_small_loads_follow_the_one_way_detour(tmp_path, capsys):
    """Closed forms of edge-simple on the converted layout: the detour N1→N2→N3 is one-way."""
    assert convert(capsys, tmp_path, LIF, "--vehicle-type", "acme.tugger")[0] == 0
    doc = yaml.safe_load((tmp_path / "s.yaml").read_text())
    there = xi(doc, "D1", "D2")
    # at N1 (D1-N1 used both ways): N3 at d = 5 + 5, N2 at d = |N1N2| + |N2N3| + 5
    p_n2 = choice(2 * D_N2 + 5, 10)
    assert there["N2"] == pytest.approx(p_n2, abs=1e-12) and there["N1"] == there["N3"] == pytest.approx(1)
    back = xi(doc, "D2", "D1")
    assert back["N2"] == 0 and back["N1"] == pytest.approx(1)  # N3→N2 is not drivable


def test_lif_vehicle_type_chooses_nodes_edges_and_speeds(tmp_path, capsys):
    code, so, se, out = convert(capsys, tmp_path, LIF, "--vehicle-type", "acme.forklift")
    assert code == 0, se
    doc = yaml.safe_load(out.read_text())
    assert [n["id"] for n in doc["network"]["nodes"]] == ["D1", "N1", "N3", "D2"]
    assert sections(doc) == {"D1-N1": ("D1", "N1", False, 0.6, None), "N1-N3": ("N1", "N3", False, None, None),
                             "N3-D2": ("N3", "D2", False, None, None)}
    assert "left out 1 node(s) vehicle type 'acme.forklift' may not use: N2" in se
    assert "left out 2 edge(s) vehicle type 'acme.forklift' may not use: N1-N2, N2-N3" in se


def test_lif_two_vehicle_types_without_the_option_is_one_line_listing_them(tmp_path, capsys):
    code, so, se, out = convert(capsys, tmp_path, LIF)
    assert code == 2 and ONE_LINE.match(se), se
    assert "acme.tugger, acme.forklift" in se and "--vehicle-type" in se and str(LIF) in se
    assert not out.exists()
    code, _, se, _ = convert(capsys, tmp_path, LIF, "--vehicle-type", "acme.crane")
    assert code == 2 and ONE_LINE.match(se) and "--vehicle-type: no vehicle type 'acme.crane'" in se


def _two_level_lif() -> dict:
    """LIF 2.x draft spelling (mobileRobotType...Properties, mobileRobotTypeId, maximumSpeed), two layouts
    joined by a transition edge (endNodeId in the other layout, allowed by the specification)."""
    def node(nid, x, y):
        return {"nodeId": nid, "mapId": "m", "nodePosition": {"x": x, "y": y},
                "mobileRobotTypeNodeProperties": [{"mobileRobotTypeId": "amr"}]}

    def edge(eid, a, b, speed=None):
        prop = {"mobileRobotTypeId": "amr", "reachOrientationBeforeEntering": True}
        if speed is not None:
            prop["maximumSpeed"] = speed
        return {"edgeId": eid, "startNodeId": a, "endNodeId": b, "mobileRobotTypeEdgeProperties": [prop]}

    ground = {"layoutId": "ground", "layoutVersion": "1",
              "nodes": [node("G1", 0, 0), node("G2", 4, 3), node("LIFT-G", 8, 0)],
              "edges": [edge("g12", "G1", "G2", 0.9), edge("g21", "G2", "G1", 0.9), edge("g2l", "G2", "LIFT-G"),
                        edge("glg2", "LIFT-G", "G2"), edge("up", "LIFT-G", "LIFT-1")],
              "stations": [{"stationId": "s1", "interactionNodeIds": ["G1"]},
                           {"stationId": "s2", "interactionNodeIds": ["LIFT-G", "G2"]}]}
    first = {"layoutId": "first", "layoutVersion": "1", "nodes": [node("LIFT-1", 8, 0), node("F1", 0, 0)],
             "edges": [edge("f", "LIFT-1", "F1"), edge("fb", "F1", "LIFT-1")],
             "stations": [{"stationId": "s3", "interactionNodeIds": ["F1"]},
                          {"stationId": "s4", "interactionNodeIds": ["LIFT-1"]}]}
    return {"metaInformation": {"projectIdentification": "levels", "creator": "t", "exportTimestamp": "x",
                                "lifVersion": "2.0.0"}, "layouts": [ground, first]}


def test_lif_layouts_choose_and_transition_edges_are_left_out(tmp_path, capsys):
    f = tmp_path / "levels.json"
    f.write_text(json.dumps(_two_level_lif()))
    code, _, se, out = convert(capsys, tmp_path, f)
    assert code == 2 and ONE_LINE.match(se) and "2 layouts (ground, first); choose one with --layout" in se
    assert not out.exists()
    code, _, se, _ = convert(capsys, tmp_path, f, "--layout", "roof")
    assert code == 2 and ONE_LINE.match(se) and "--layout: no layout 'roof'; the file has ground, first" in se
    code, _, se, out = convert(capsys, tmp_path, f, "--layout", "ground")
    assert code == 0, se
    doc = yaml.safe_load(out.read_text())
    assert sections(doc) == {"g12": ("G1", "G2", False, 0.9, None), "g2l": ("G2", "LIFT-G", False, None, None)}
    assert [n["id"] for n in doc["network"]["nodes"] if n.get("kind") == "dock"] == ["G1", "G2", "LIFT-G"]
    assert "left out 1 edge(s) to or from another layout" in se and "up" in se
    assert "reachOrientationBeforeEntering (4 edges)" in se


def test_lif_2_0_origins_and_mobile_robot_types(tmp_path, capsys):
    """LIF 2.0.0: origins[].layouts[], mobileRobotTypes [{manufacturer, seriesName}] -> id 'manufacturer.seriesName'."""
    d = _two_level_lif()
    for lay in d["layouts"]:
        for obj in lay["nodes"] + lay["edges"]:
            for key in ("mobileRobotTypeNodeProperties", "mobileRobotTypeEdgeProperties"):
                for p in obj.get(key, []):
                    del p["mobileRobotTypeId"]
                    p["mobileRobotTypes"] = [{"manufacturer": "ACME", "seriesName": "AMR 1"},
                                             {"manufacturer": "ACME", "seriesName": "AMR 2"}]
    d = {"metaInformation": d["metaInformation"], "origins": [{"originId": "o", "layouts": d["layouts"]}]}
    f = tmp_path / "o.json"
    f.write_text(json.dumps(d))
    code, _, se, _ = convert(capsys, tmp_path, f, "--layout", "first")
    assert code == 2 and "ACME.AMR 1, ACME.AMR 2" in se
    code, _, se, out = convert(capsys, tmp_path, f, "--layout", "first", "--vehicle-type", "ACME.AMR 2")
    assert code == 0, se
    assert sections(yaml.safe_load(out.read_text())) == {"f": ("LIFT-1", "F1", False, None, None)}


def test_lif_one_way_layout_lists_the_reachable_dock_pairs(tmp_path, capsys):
    d = json.loads(LIF.read_text())
    lay = d["layouts"][0]
    lay["edges"] = [e for e in lay["edges"] if e["edgeId"] != "N3-N1"]  # N1→N3 now one-way: no way back
    lay["edges"] = [e for e in lay["edges"] if e["edgeId"] != "D2-N3"]
    f = tmp_path / "oneway.json"
    f.write_text(json.dumps(d))
    code, _, se, out = convert(capsys, tmp_path, f, "--vehicle-type", "acme.tugger")
    assert code == 0, se
    doc = yaml.safe_load(out.read_text())
    assert doc["demand"] == [{"from": "D1", "to": "D2", "share": 1.0}]
    assert "1 of 2 ordered dock pairs cannot be reached" in se
    assert run_cli(capsys, "check", out)[0] == 0


# ----------------------------------------------------------------------------- openTCS import


def test_opentcs_small_maps_points_paths_and_locations_as_written(tmp_path, capsys):
    code, so, se, out = convert(capsys, tmp_path, TCS)
    assert code == 0, se
    doc = yaml.safe_load(out.read_text())
    assert [(n["id"], n["x"], n["y"], n.get("kind", "crossing")) for n in doc["network"]["nodes"]] == [
        ("P1", 0, 0, "dock"), ("P2", 5, 0, "crossing"), ("P3", 7.5, 4, "crossing"), ("P4", 10, 0, "crossing"),
        ("P5", 15, 0, "dock")]
    assert sections(doc) == {
        "P1---P2": ("P1", "P2", False, 1.0, 5.0),      # maxVelocity and maxReverseVelocity 1000 mm/s
        "P2---P4": ("P2", "P4", False, 0.5, 5.0),      # two opposing one-way paths
        "P2---P3": ("P2", "P3", True, 0.8, 4.717),     # forwards only
        "P4---P3": ("P3", "P4", True, 0.6, 4.717),     # maxVelocity 0: reverse only, destination to source
        "P4---P5": ("P4", "P5", False, 1.0, 5.2),      # a curve: its length, not the straight 5 m
    }
    assert doc["simulation"] == {"fleet": {"start": ["P3"]}}  # the PARK_POSITION
    assert "left out 1 locked path(s): P1 --- P3" in se
    assert "1 vehicle(s) not modelled" in se and "1 block(s) not modelled" in se and "path property x1" in se
    assert run_cli(capsys, "check", out)[0] == 0


def test_opentcs_small_loads_follow_lengths_and_directions(tmp_path, capsys):
    assert convert(capsys, tmp_path, TCS)[0] == 0
    doc = yaml.safe_load((tmp_path / "s.yaml").read_text())
    there = xi(doc, "P1", "P5")
    # at P2: P4 at d = 5 + 5.2; P3 at d = 4.717 + 4.717 + 5.2 (the path lengths, not the straight ones)
    assert there["P3"] == pytest.approx(choice(2 * 4.717 + 5.2, 10.2), abs=1e-12)
    back = xi(doc, "P5", "P1")
    assert back["P3"] == 0  # P4→P3 is not drivable


def test_opentcs_5_models_name_coordinates_xposition(tmp_path, capsys):
    """model-0.0.5.xsd (openTCS 5): xPosition/yPosition, length optional."""
    f = tmp_path / "old.xml"
    f.write_text('<?xml version="1.0"?>\n<model version="0.0.5" name="old">\n'
                 '<point name="A" xPosition="0" yPosition="0" type="HALT_POSITION"/>\n'
                 '<point name="B" xPosition="3000" yPosition="4000" type="HALT_POSITION"/>\n'
                 '<path name="A --- B" sourcePoint="A" destinationPoint="B" maxVelocity="1500" '
                 'maxReverseVelocity="1500" locked="false"/>\n'
                 '<location name="L A" type="t" locked="false"><link point="A"/></location>\n'
                 '<location name="L B" type="t" locked="false"><link point="B"/></location>\n</model>\n')
    code, _, se, out = convert(capsys, tmp_path, f)
    assert code == 0, se
    doc = yaml.safe_load(out.read_text())
    assert sections(doc) == {"A---B": ("A", "B", False, 1.5, None)}
    assert parse_scenario(doc).network.nodes[1].x == 3.0


# ----------------------------------------------------------------------------- bad input


def _bad_lif(tmp_path, mutate, name="bad.json"):
    d = json.loads(LIF.read_text())
    mutate(d)
    f = tmp_path / name
    f.write_text(json.dumps(d))
    return f


LIF_CASES = [
    ("edge to a node that does not exist",
     lambda d: d["layouts"][0]["edges"][3].__setitem__("endNodeId", "N9"),
     "layouts.0.edges.3.endNodeId: edge 'N3-N1' ends at node 'N9', which no layout of the file has"),
    ("no layouts", lambda d: d.pop("layouts"), "layouts: not a LIF file: no layouts"),
    ("empty layouts", lambda d: d.__setitem__("layouts", []), "layouts: the file has no layouts"),
    ("coordinate not a number", lambda d: d["layouts"][0]["nodes"][1]["nodePosition"].__setitem__("x", "5 m"),
     "layouts.0.nodes.1.nodePosition.x: must be a number (metres), not '5 m'"),
    ("missing position", lambda d: d["layouts"][0]["nodes"][2].pop("nodePosition"),
     "layouts.0.nodes.2.nodePosition: missing"),
    ("station at an unknown node", lambda d: d["layouts"][0]["stations"][1].__setitem__("interactionNodeIds", ["X"]),
     "layouts.0.stations.1.interactionNodeIds.0: station 'S-OUT' interacts at node 'X'"),
    ("duplicate node id", lambda d: d["layouts"][0]["nodes"][1].__setitem__("nodeId", "D1"),
     "layouts.0.nodes.1.nodeId: duplicate nodeId 'D1'"),
    ("speed not positive", lambda d: d["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"][0].__setitem__(
        "maxSpeed", -1), "layouts.0.edges.0.vehicleTypeEdgeProperties.0.maxSpeed: must be a positive number"),
    ("no stations", lambda d: d["layouts"][0].pop("stations"), "layouts.0.stations: 0 dock(s)"),
]


@pytest.mark.parametrize("case", LIF_CASES, ids=[c[0] for c in LIF_CASES])
def test_bad_lif_is_one_line_naming_file_and_field_and_writes_nothing(tmp_path, capsys, case):
    _, mutate, expected = case
    f = _bad_lif(tmp_path, mutate)
    out = tmp_path / "s.yaml"
    previous = "# converted by robotraffic from an earlier layout\nprevious\n"  # convert may replace its own output
    out.write_text(previous)
    code, so, se = run_cli(capsys, "convert", f, "--vehicle-type", "acme.tugger", "--out", out)
    assert code == 2 and ONE_LINE.match(se), se
    assert se.startswith(f"robotraffic: error: {f}: {expected}"), se
    assert out.read_text() == previous and sorted(p.name for p in tmp_path.iterdir()) == ["bad.json", "s.yaml"]


def test_malformed_json_and_files_of_another_format(tmp_path, capsys):
    f = tmp_path / "broken.json"
    f.write_text('{"metaInformation": {}, "layouts": [ {"layoutId": "a",, } ]}')
    code, _, se, out = convert(capsys, tmp_path, f)
    assert code == 2 and ONE_LINE.match(se) and f"{f}: not valid JSON: line 1 column 55" in se
    code, _, se, _ = convert(capsys, tmp_path, TCS, "--from", "lif")
    assert code == 2 and ONE_LINE.match(se) and "not valid JSON" in se and "--from opentcs" in se
    code, _, se, _ = convert(capsys, tmp_path, LIF, "--from", "opentcs")
    assert code == 2 and ONE_LINE.match(se) and "not an openTCS plant model: the file is JSON" in se
    g = tmp_path / "n.graphml"
    g.write_text('<?xml version="1.0"?><graphml xmlns="http://graphml.graphdrawing.org/xmlns"><graph/></graphml>')
    code, _, se, _ = convert(capsys, tmp_path, g, "--from", "opentcs")
    assert code == 2 and ONE_LINE.match(se) and "the root element is <graphml>, not <model>" in se
    code, _, se, _ = convert(capsys, tmp_path, g, "--from", "lif")
    assert code == 2 and ONE_LINE.match(se) and "not valid JSON" in se and "--from graphml" in se
    code, _, se, _ = convert(capsys, tmp_path, LIF, "--from", "graphml")
    assert code == 2 and ONE_LINE.match(se) and "not readable as GraphML" in se and "--from lif" in se
    code, _, se, _ = convert(capsys, tmp_path, TCS, "--from", "graphml")
    assert code == 2 and ONE_LINE.match(se) and "not readable as GraphML" in se and "--from opentcs" in se
    code, _, se, _ = convert(capsys, tmp_path, tmp_path / "missing.json")
    assert code == 2 and ONE_LINE.match(se) and "missing.json: no such file" in se
    code, _, se, _ = convert(capsys, tmp_path, LIF, "--from", "dxf")
    assert code == 2 and ONE_LINE.match(se) and "--from: use graphml, csv, lif or opentcs, not 'dxf'" in se
    code, _, se, _ = convert(capsys, tmp_path, TCS, "--layout", "x")
    assert code == 2 and ONE_LINE.match(se) and "--layout: only for --from lif" in se
    assert not (tmp_path / "s.yaml").exists()


def _bad_tcs(tmp_path, old, new):
    text = TCS.read_text()
    assert old in text
    f = tmp_path / "bad.xml"
    f.write_text(text.replace(old, new, 1))
    return f


TCS_CASES = [
    ("path to a point that does not exist", ('destinationPoint="P5"', 'destinationPoint="P9"'),
     "path.5.destinationPoint: path 'P4 --- P5' ends at point 'P9', which the model does not have"),
    ("coordinate not a number", ('name="P2" positionX="5000"', 'name="P2" positionX="5 m"'),
     "point.1.positionX: must be a number (millimetres, point 'P2'), not '5 m'"),
    ("velocity not a number", ('maxVelocity="800"', 'maxVelocity="fast"'),
     "path.3.maxVelocity: must be a number (mm/s, path 'P2 --- P3'), not 'fast'"),
    ("negative velocity", ('maxVelocity="800"', 'maxVelocity="-800"'),
     "path.3.maxVelocity: path 'P2 --- P3': maxVelocity is -800 mm/s; it must be >= 0 (0: not drivable this way)"),
    ("missing coordinate", ('name="P4" positionX="10000" positionY="0"', 'name="P4" positionX="10000"'),
     "point.3.positionY: missing"),
    ("link to an unknown point", ('<link point="P1"/>', '<link point="Q1"/>'),
     "location.0.link.0.point: location 'Goods in' links to point 'Q1'"),
    ("malformed XML", ('</path>\n    <vehicle', '</pth>\n    <vehicle'), "not well-formed XML: line"),
    ("not a plant model", ('<model version="7.0.0" name="robotraffic-small-plant">', '<plant>'),
     "not an openTCS plant model: the root element is <plant>"),
    ("bad point type", ('type="PARK_POSITION"', 'type="CHARGE_POSITION"'),
     "point.2.type: must be HALT_POSITION or PARK_POSITION, not 'CHARGE_POSITION'"),
]


@pytest.mark.parametrize("case", TCS_CASES, ids=[c[0] for c in TCS_CASES])
def test_bad_opentcs_is_one_line_naming_file_and_element_and_writes_nothing(tmp_path, capsys, case):
    _, (old, new), expected = case
    if new == "<plant>":
        f = tmp_path / "bad.xml"
        f.write_text(TCS.read_text().replace(old, new).replace("</model>", "</plant>"))
    else:
        f = _bad_tcs(tmp_path, old, new)
    code, so, se, out = convert(capsys, tmp_path, f)
    assert code == 2 and ONE_LINE.match(se), se
    assert se.startswith(f"robotraffic: error: {f}: {expected}"), se
    assert not out.exists() and not list(tmp_path.glob(".*.tmp"))


# ----------------------------------------------------------------------------- export and round trips


def _check_lif_1_0(doc):
    """The required fields of LIF 1.0.0 section 8 (non-italic rows of its tables) and their references."""
    meta = doc["metaInformation"]
    assert {"projectIdentification", "creator", "exportTimestamp", "lifVersion"} <= set(meta)
    assert meta["lifVersion"] == "1.0.0"
    assert all(isinstance(v, str) for v in meta.values())
    ids = {"layout": set(), "node": set(), "edge": set(), "station": set()}
    for lay in doc["layouts"]:
        assert isinstance(lay["layoutId"], str) and isinstance(lay["layoutVersion"], str)
        ids["layout"].add(lay["layoutId"])
        for n in lay["nodes"]:
            assert isinstance(n["nodeId"], str) and isinstance(n["mapId"], str) and n["nodeId"] not in ids["node"]
            assert isinstance(n["nodePosition"]["x"], float) and isinstance(n["nodePosition"]["y"], float)
            assert n["vehicleTypeNodeProperties"] and all(isinstance(p["vehicleTypeId"], str)
                                                           for p in n["vehicleTypeNodeProperties"])
            ids["node"].add(n["nodeId"])
        for e in lay["edges"]:
            assert e["edgeId"] not in ids["edge"] and {e["startNodeId"], e["endNodeId"]} <= ids["node"]
            props = e["vehicleTypeEdgeProperties"]
            assert props and all(isinstance(p["vehicleTypeId"], str) and isinstance(p["rotationAllowed"], bool)
                                 for p in props)
            assert all(p.get("maxSpeed", 1) > 0 for p in props)
            ids["edge"].add(e["edgeId"])
        for s in lay.get("stations", []):
            assert s["stationId"] not in ids["station"] and s["interactionNodeIds"]
            assert set(s["interactionNodeIds"]) <= ids["node"]
            ids["station"].add(s["stationId"])


def test_lif_round_trip_keeps_every_xi(tmp_path, capsys):
    """convert → loads; export → convert → loads: identical node and edge loads (bytes)."""
    assert convert(capsys, tmp_path, LIF, "--vehicle-type", "acme.tugger", name="one.yaml")[0] == 0
    assert run_cli(capsys, "loads", tmp_path / "one.yaml", "--out", tmp_path / "r1", "--no-figures")[0] == 0
    code, so, se = run_cli(capsys, "export", tmp_path / "one.yaml", "--to", "lif", "--out", tmp_path / "two.json")
    assert code == 0 and se == "", se
    exported = json.loads((tmp_path / "two.json").read_text())
    _check_lif_1_0(exported)
    # every section's forward edge keeps its id; two-way sections add the reverse edge
    edges = {e["edgeId"]: (e["startNodeId"], e["endNodeId"]) for e in exported["layouts"][0]["edges"]}
    assert edges == {"D1-N1": ("D1", "N1"), "N1-D1": ("N1", "D1"), "N1-N3": ("N1", "N3"), "N3-N1": ("N3", "N1"),
                     "N1-N2": ("N1", "N2"), "N2-N3": ("N2", "N3"), "N3-D2": ("N3", "D2"), "D2-N3": ("D2", "N3")}
    assert convert(capsys, tmp_path, tmp_path / "two.json", name="three.yaml")[0] == 0
    assert run_cli(capsys, "loads", tmp_path / "three.yaml", "--out", tmp_path / "r2", "--no-figures")[0] == 0
    one, three = (yaml.safe_load((tmp_path / f).read_text()) for f in ("one.yaml", "three.yaml"))
    assert one == three
    for f in ("node_loads.csv", "edge_loads.csv", "node_loads_by_od.csv"):
        assert (tmp_path / "r1" / f).read_bytes() == (tmp_path / "r2" / f).read_bytes(), f


def test_scenario_export_convert_keeps_every_xi_and_warns_what_lif_cannot_hold(tmp_path, capsys):
    """tiny-grid.yaml: straight sections, default demand; single_lane and capacities are lost (and said so)."""
    src = DATA / "tiny-grid.yaml"
    code, so, se = run_cli(capsys, "export", src, "--to", "lif", "--out", tmp_path / "g.json")
    assert code == 0
    assert "4 section(s) lose their single_lane" in se and "2 node(s) lose their capacity" in se
    _check_lif_1_0(json.loads((tmp_path / "g.json").read_text()))
    assert convert(capsys, tmp_path, tmp_path / "g.json", "--name", "tiny-grid")[0] == 0
    sc, back = load_scenario(src), load_scenario(tmp_path / "s.yaml")
    net, net2 = RoadNetwork(sc), RoadNetwork(back)
    assert list(net.node_ids) == list(net2.node_ids) and [s.id for s in net.sections] == [s.id for s in net2.sections]
    for a, b, _ in sc.od_pairs():
        r1, r2 = (od_loads(n, a, b, rule="edge-simple", method="exact") for n in (net, net2))
        assert r1.node_xi.tolist() == r2.node_xi.tolist() and r1.arc_traversals.tolist() == r2.arc_traversals.tolist()


def test_export_names_lengths_weights_demand_and_opposing_oneways(tmp_path, capsys):
    d = {"name": "w", "network": {
        "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 10, "y": 0, "kind": "waypoint"},
                  {"id": "C", "x": 20, "y": 0, "kind": "dock"}],
        "edges": [{"from": "A", "to": "B", "length": 12, "lanes": 2}, {"from": "B", "to": "C", "oneway": True},
                  {"from": "C", "to": "B", "oneway": True, "weight": 30}]},
        "demand": [{"from": "A", "to": "C"}]}
    sc = parse_scenario(d)
    doc, warnings = lif_document(sc, RoadNetwork(sc), vehicle_type="x.y", timestamp="2024-03-01T00:00:00.00Z")
    _check_lif_1_0(doc)
    text = "\n".join(warnings)
    for part in ("1 section(s) lose their length", "A-B", "lose their weight", "C-B", "lose their lanes",
                 "opposing oneway pair (reads back as one two-way section): B-C/C-B", "1 waypoint(s)",
                 "the demand (1 pair(s))"):
        assert part in text, part
    assert [e["edgeId"] for e in doc["layouts"][0]["edges"]] == ["A-B", "B-A", "B-C", "C-B"]
    assert doc["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"][0]["vehicleTypeId"] == "x.y"


def test_reverse_edge_ids_never_collide(tmp_path):
    d = {"name": "c", "network": {
        "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 1, "y": 0, "kind": "dock"},
                  {"id": "C", "x": 2, "y": 0}],
        "edges": [{"from": "A", "to": "B", "id": "s"}, {"from": "B", "to": "C", "id": "s-reverse"}]}}
    sc = parse_scenario(d)
    doc, _ = lif_document(sc, RoadNetwork(sc))
    ids = [e["edgeId"] for e in doc["layouts"][0]["edges"]]
    assert ids == ["s", "s-reverse-2", "s-reverse", "s-reverse-reverse"] and len(set(ids)) == len(ids)


def test_export_graphml_then_convert_keeps_the_network(tmp_path, capsys):
    assert convert(capsys, tmp_path, TCS)[0] == 0
    code, so, se = run_cli(capsys, "export", tmp_path / "s.yaml", "--to", "graphml", "--out", tmp_path / "n.graphml")
    assert code == 0, se
    assert convert(capsys, tmp_path, tmp_path / "n.graphml", "--name", "opentcs-small", name="back.yaml")[0] == 0
    one, back = (RoadNetwork(load_scenario(tmp_path / f)) for f in ("s.yaml", "back.yaml"))
    assert [(s.id, s.u, s.v, s.length, s.oneway, s.speed_limit) for s in one.sections] == \
        [(s.id, s.u, s.v, s.length, s.oneway, s.speed_limit) for s in back.sections]


def test_export_bad_target_is_one_line(tmp_path, capsys):
    assert convert(capsys, tmp_path, TCS)[0] == 0
    code, _, se = run_cli(capsys, "export", tmp_path / "s.yaml", "--to", "dxf", "--out", tmp_path / "x")
    assert code == 2 and ONE_LINE.match(se) and "--to: use lif or graphml, not 'dxf'" in se
    code, _, se = run_cli(capsys, "export", tmp_path / "s.yaml", "--to", "lif", "--out", tmp_path)
    assert code == 2 and ONE_LINE.match(se) and "is a folder" in se


def test_converted_small_layouts_load_and_run(tmp_path, capsys):
    for src, extra in ((LIF, ("--vehicle-type", "acme.tugger")), (TCS, ())):
        out = tmp_path / f"{src.stem}.yaml"
        assert run_cli(capsys, "convert", src, "--out", out, *extra)[0] == 0
        doc = yaml.safe_load(out.read_text())
        doc["simulation"] = {**doc.get("simulation", {}), "duration": 600.0, "routing": "statistical"}
        out.write_text(yaml.safe_dump(doc, sort_keys=False))
        assert run_cli(capsys, "loads", out, "--out", tmp_path / f"{src.stem}-loads", "--no-figures")[0] == 0
        code, so, se = run_cli(capsys, "run", out, "--out", tmp_path / f"{src.stem}-run", "--no-figures")
        assert code == 0, se
        assert (tmp_path / f"{src.stem}-run" / "trips.csv").read_text().count("\n") > 5


def test_the_old_names_stay_importable():
    from robotraffic import interchange
    from robotraffic.interchange import export_graphml, network_from_csv, network_from_graphml  # noqa: F401

    assert {"network_from_graphml", "network_from_csv", "export_graphml"} <= set(interchange.__all__)


def test_convert_layout_api_returns_the_validated_document_and_warnings():
    conv = convert_layout(TCS)
    assert conv.document["name"] == "opentcs-small" and any("locked" in w for w in conv.warnings)
    doc = copy.deepcopy(conv.document)
    assert parse_scenario(doc).network.edges[0].speed_limit == 1.0


def _mutations(rng, node, path=()):
    """Every (path, replacement) of a JSON tree, one random replacement per place."""
    junk = [None, True, -1, 0, 1e308, "x", "", [], {}, [1, "a"], {"x": "y"}, float("nan")]
    out = [(path, junk[rng.integers(len(junk))])]
    if isinstance(node, dict):
        for k, v in node.items():
            out += _mutations(rng, v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _mutations(rng, v, (*path, i))
    return out


def test_fuzzed_lif_and_opentcs_files_are_bad_input_or_valid_never_a_crash(tmp_path, capsys):
    """Every place of lif-small.json replaced by junk, and every attribute of opentcs-small.xml:
    the exit code is 0 (a scenario check accepts) or 2 (one line), never 1 (seed 5)."""
    import numpy as np

    rng = np.random.default_rng(5)
    base = json.loads(LIF.read_text())
    codes = {0: 0, 2: 0}
    for path, junk in _mutations(rng, base)[1:]:
        d = copy.deepcopy(base)
        node = d
        for part in path[:-1]:
            node = node[part]
        node[path[-1]] = junk
        f = tmp_path / "f.json"
        f.write_text(json.dumps(d))
        code, so, se = run_cli(capsys, "convert", f, "--vehicle-type", "acme.tugger", "--out", tmp_path / "f.yaml")
        assert code in (0, 2), (path, junk, se)
        assert code == 0 or ONE_LINE.match(se), (path, junk, se)
        codes[code] += 1
    import re

    text = TCS.read_text()
    attrs = list(re.finditer(r'(\w+)="([^"]*)"', text))
    for m in attrs:
        junk = ["", "x", "-5", "1e400", "NaN", "true"][rng.integers(6)]
        f = tmp_path / "f.xml"
        f.write_text(text[:m.start(2)] + junk + text[m.end(2):])
        code, so, se = run_cli(capsys, "convert", f, "--out", tmp_path / "f.yaml")
        assert code in (0, 2), (m.group(0), junk, se)
        assert code == 0 or ONE_LINE.match(se), (m.group(0), junk, se)
        codes[code] += 1
    assert codes[0] > 20 and codes[2] > 20, codes
    f = tmp_path / "deep.json"
    f.write_text("[" * 100000 + "]" * 100000)
    code, _, se = run_cli(capsys, "convert", f, "--out", tmp_path / "f.yaml")
    assert code == 2 and ONE_LINE.match(se), se
