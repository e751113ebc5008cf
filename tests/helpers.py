"""Small helpers shared by the tests."""

from __future__ import annotations

import re

import numpy as np
import yaml

from robotraffic.cli import main
from robotraffic.loads import od_loads
from robotraffic.network import RoadNetwork
from robotraffic.scenario import parse_scenario


def doc(nodes, edges, demand=None, **extra):
    """A scenario document from compact node tuples (id, x, y[, kind]) and edge dicts."""
    ns = []
    for n in nodes:
        d = {"id": n[0], "x": n[1], "y": n[2]}
        if len(n) > 3:
            d["kind"] = n[3]
        ns.append(d)
    out = {"name": "t", "network": {"nodes": ns, "edges": edges}}
    if demand is not None:
        out["demand"] = demand
    out.update(extra)
    return out


def engine(document, s, t, rule, method="exact", **kw):
    sc = parse_scenario(document)
    net = RoadNetwork(sc)
    return net, od_loads(net, s, t, rule=rule, method=method, **kw)


def arc_dict(net, trav):
    return {(net.node_ids[net.tail[a]], net.node_ids[net.head[a]]): float(trav[a]) for a in range(net.n_arcs)}


def node_dict(net, values):
    return {nid: float(values[i]) for i, nid in enumerate(net.node_ids)}


def assert_close_dicts(a, b, tol):
    assert a.keys() == b.keys()
    bad = {k: (a[k], b[k]) for k in a if not np.isclose(a[k], b[k], rtol=0, atol=tol)}
    assert not bad, bad


ONE_LINE = re.compile(r"^robotraffic: error: [^\n]+: [^\n]+\n$")  # the one-line bad-input error


def run_cli(capsys, *args):
    """Run the command line in-process: (exit code, stdout, stderr)."""
    code = main([str(a) for a in args])
    cap = capsys.readouterr()
    return code, cap.out, cap.err


def write_yaml(tmp_path, doc, name="s.yaml"):
    """Write a scenario document as YAML (keys in the given order); returns the path."""
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc, sort_keys=False))
    return p


def _sigint_default() -> None:  # in the child, before exec: a disposition of SIG_DFL survives exec
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)


INTERRUPTIBLE = {"preexec_fn": _sigint_default}
"""Popen keywords for a command a test interrupts with SIGINT: the child starts with SIGINT at its default, as from
a terminal, whatever this process inherited (a test run started in the background, `nohup`, or by a CI runner as a
background job ignores SIGINT, and Python then installs no KeyboardInterrupt handler: the command ran to the end)."""
