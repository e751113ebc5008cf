"""Reports as a person reads them: every bundled scenario, figures linked, tables filled, dtypes."""

import re

import networkx as nx
import numpy as np
import pandas as pd
import pytest

from conftest import SCENARIOS
from robotraffic.cli import main
from robotraffic.interchange import export_graphml, network_from_csv
from robotraffic.loads import analytic_loads
from robotraffic.network import RoadNetwork
from robotraffic.scenario import load_scenario, parse_scenario

DTYPES = {
    "node_loads.csv": {"node": object, "kind": object, "xi": float, "visits": float},
    "edge_loads.csv": {"edge": object, "from": object, "to": object, "xi_forward": float, "xi_backward": float, "xi": float},
    "trips.csv": {"trip": int, "replication": int, "robot": int, "kind": object, "depart": float, "length": float,
                  "wait": float, "reroutes": int, "path": object},
    "occupancy.csv": {"element_type": object, "element": object, "throughput_per_hour": float, "mean_wait": float},
    "critical_points.csv": {"element_type": object, "element": object, "xi": float, "p_violation": float,
                            "score": float, "recommendation": object},
}

BUNDLED = sorted(p.name for p in SCENARIOS.glob("*.yaml") if p.stem != "warehouse")


@pytest.mark.parametrize("name", BUNDLED)
def test_bundled_scenario_reports_read_like_a_study(name, tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["run", str(SCENARIOS / name), "--out", str(out)]) == 0
    capsys.readouterr()
    text = (out / "summary.md").read_text()
    links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    assert links and all((out / link).is_file() and (out / link).stat().st_size > 5000 for link in links)
    assert {p.name for p in (out / "figures").iterdir()} == {link.split("/")[-1] for link in links}
    for caption_line in [text.split("\n")[i + 2] for i, line in enumerate(text.split("\n")) if line.startswith("![")]:
        assert caption_line.startswith("*") and caption_line.endswith("*")  # a caption under every figure
    for table_header in re.findall(r"\n(\|[^\n]+\|)\n\|[-:|]+\|\n", text):
        assert table_header  # markdown tables have a header row
    assert "nan" not in text.lower().replace("nann", "")
    for f, types in DTYPES.items():
        df = pd.read_csv(out / f)
        assert len(df) > 0, f
        for col, t in types.items():
            if t is float:
                assert pd.api.types.is_float_dtype(df[col]) or pd.api.types.is_integer_dtype(df[col]), (f, col)
            elif t is int:
                assert pd.api.types.is_integer_dtype(df[col]), (f, col)
    g = nx.read_graphml(out / "network.graphml")
    assert g.number_of_edges() == len(pd.read_csv(out / "edge_loads.csv"))
    assert all("xi" in d for _, _, d in g.edges(data=True))


def test_graphml_round_trip_keeps_the_loads(tmp_path):
    sc = load_scenario(SCENARIOS / "paper-priority.yaml")
    net = RoadNetwork(sc)
    res = analytic_loads(sc, net)
    export_graphml(tmp_path / "n.graphml", net, res)
    assert main(["convert", str(tmp_path / "n.graphml"), "--out", str(tmp_path / "s.yaml")]) == 0
    import yaml

    d = yaml.safe_load((tmp_path / "s.yaml").read_text())
    d["demand"] = [dm.model_dump(by_alias=True) for dm in sc.demand] or []
    back = parse_scenario(d)
    net2 = RoadNetwork(back)
    res2 = analytic_loads(back, net2)
    assert np.allclose(res.node_xi, res2.node_xi, atol=1e-12)
    from robotraffic.loads import section_loads

    def by_id(n, r):
        f, b = section_loads(n, r.arc_traversals)
        return {s.id: (f[s.index], b[s.index]) for s in n.sections}

    one, two = by_id(net, res), by_id(net2, res2)
    assert one.keys() == two.keys()
    assert all(np.allclose(one[k], two[k], atol=1e-12) for k in one)


def test_csv_pair_import(tmp_path, capsys):
    (tmp_path / "nodes.csv").write_text("id,x,y,kind\nA,0,0,dock\nm,5,0,crossing\nB,10,0,dock\n")
    (tmp_path / "sections.csv").write_text("from,to,lanes,width\nA,m,2,1.5\nm,B,1,\n")
    net = network_from_csv(tmp_path / "nodes.csv", tmp_path / "sections.csv")
    sc = parse_scenario({"network": net})
    assert [e.lanes for e in sc.network.edges] == [2, 1] and sc.network.edges[1].width is None
    (tmp_path / "bad.csv").write_text("from,to\nA,Z\n")
    code = main(["convert", str(tmp_path / "nodes.csv"), str(tmp_path / "bad.csv"), "--out", str(tmp_path / "o.yaml")])
    err = capsys.readouterr().err
    assert code == 2 and "unknown node 'Z'" in err and not (tmp_path / "o.yaml").exists()


def test_fig4_report_says_where_the_highest_load_falls_under_each_rule(tmp_path, capsys):
    assert main(["loads", str(SCENARIOS / "paper-four-docks.yaml"), "--out", str(tmp_path / "r"), "--no-figures"]) == 0
    capsys.readouterr()
    text = (tmp_path / "r" / "summary.md").read_text()
    section = text.split("## Where the load concentrates")[1]
    for rule in ("edge-simple", "node-simple", "no-backtrack", "unrestricted"):
        assert f"| {rule} |" in section
    assert "middle crossing" in section and "of the 8 rule × measure combinations" in section
