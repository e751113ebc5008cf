"""Road networks in and out as GraphML.

Import builds the ``network:`` mapping of a scenario document (validated like a scenario
file); export writes the network with its loads, occupancy and position error as GraphML
attributes, so results open in Gephi or networkx (``networkx.read_graphml``).

Node attributes ``x, y`` (metres; optional ``kind, capacity``), edge attributes the keys of a
road section (``id, length, weight_forward, weight_backward, oneway, lanes, speed_limit,
width, priority, single_lane``); export writes every one of them, so export → import keeps
the network. An undirected GraphML gives two-way sections, a directed one oneway sections
unless the edge has ``oneway=false``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ScenarioError

__all__ = ["network_from_graphml", "export_graphml"]

_SECTION_KEYS = ["id", "length", "speed_limit", "lanes", "width", "priority", "oneway", "single_lane"]
NODE_KEYS = ("x", "y", "kind", "capacity")
"""The node attributes (GraphML) or columns (``nodes.csv``, with ``id``) an import reads."""
EDGE_KEYS = (*_SECTION_KEYS, "weight", "weight_forward", "weight_backward")
"""The edge attributes (GraphML) or columns (``sections.csv``, with ``from, to``) an import reads."""
# what `export_graphml` writes besides: results, which an import leaves out without a word
_NODE_RESULTS = ("xi", "visits", "busy_fraction", "mean_wait", "sigma_across_mean")
_EDGE_RESULTS = ("xi", "xi_forward", "xi_backward", "busy_fraction", "throughput_per_hour", "sigma_across_max",
                 "p_violation")


def unread(found, known: tuple, what: str, where: str, results: tuple = ()) -> list[str]:
    """One warning naming the attributes or columns ``found`` that an import does not read (neither ``known``
    nor the ``results`` an export writes besides), with the nearest known name for a likely typo; [] when none."""
    import difflib

    extra = sorted({str(k) for k in found} - set(known) - set(results))
    if not extra:
        return []
    hints = []
    for k in extra:
        close = difflib.get_close_matches(k, known, n=1, cutoff=0.75)
        hints.append(f"{k} (did you mean {close[0]}?)" if close else k)
    return [f"{where}: {what} not read, left out of the scenario: {', '.join(hints)} (read: {', '.join(known)})"]


def _clean(v: Any) -> Any:
    if isinstance(v, (np.generic,)):
        v = v.item()
    if isinstance(v, float) and math.isnan(v):
        return None
    if isinstance(v, str) and v.strip().lower() in ("true", "false"):
        return v.strip().lower() == "true"
    return v


def _edge(a: str, b: str, attrs: dict, default_oneway: bool) -> dict:
    e: dict[str, Any] = {"from": str(a), "to": str(b)}
    for k in _SECTION_KEYS:
        v = _clean(attrs.get(k))
        if v is not None and v != "":
            e[k] = v
    if "id" in e:
        e["id"] = str(e["id"])
    wf, wb = _clean(attrs.get("weight_forward")), _clean(attrs.get("weight_backward"))
    w = _clean(attrs.get("weight"))
    if wf is not None and wb is not None:
        e["weight"] = {"forward": float(wf), "backward": float(wb)}
    elif w is not None:
        e["weight"] = float(w)
    elif wf is not None:  # a oneway section exported with its one weight
        e["weight"] = float(wf)
    if default_oneway and "oneway" not in e:
        e["oneway"] = True
    for k in ("lanes", "priority"):
        if k in e:
            e[k] = int(e[k])
    for k in ("oneway", "single_lane"):  # a layout file's 0 / 1 (an int-typed GraphML key, a CSV column)
        if isinstance(e.get(k), (int, float)) and not isinstance(e[k], bool) and e[k] in (0, 1):
            e[k] = bool(e[k])
        elif isinstance(e.get(k), str) and e[k].strip() in ("0", "1"):  # a CSV column with other text in it
            e[k] = e[k].strip() == "1"
    return e


def _node(nid: Any, attrs: dict, file: str, where: tuple) -> dict:
    try:
        n = {"id": str(nid), "x": float(attrs["x"]), "y": float(attrs["y"])}
    except (KeyError, TypeError, ValueError):
        raise ScenarioError(f"node {nid!r} needs numeric x and y", where, file=file) from None
    kind = _clean(attrs.get("kind"))
    if kind:
        n["kind"] = str(kind)
    cap = _clean(attrs.get("capacity"))
    if cap is not None and cap != "":
        n["capacity"] = int(cap)
    return n


def _format_hint(path: str | Path) -> str:
    """What the file looks like instead, for the error line (empty when nothing is recognised)."""
    try:
        head = Path(path).read_bytes()[:4096].lstrip()
    except OSError:
        return ""
    if head[:1] in (b"{", b"["):
        return " (it looks like JSON: a VDA LIF layout is --from lif)"
    if b"<model" in head or b"<plantModel" in head:
        return " (it looks like an openTCS plant model: --from opentcs)"
    return ""


def network_from_graphml(path: str | Path) -> dict:
    """The ``network:`` mapping of a scenario from a GraphML file."""
    return read_graphml(path)[0]


def read_graphml(path: str | Path) -> tuple[dict, str | None, list[str]]:
    """(the ``network:`` mapping, the graph's ``name`` attribute or None — ``export`` writes the scenario's —,
    warnings: node and edge attributes not read) of a GraphML file."""
    import networkx as nx

    file = str(path)
    try:
        g = nx.read_graphml(path)
    except FileNotFoundError:
        raise ScenarioError("no such file", file=file) from None
    except Exception as exc:  # noqa: BLE001 - any parse failure is bad input
        raise ScenarioError(f"not readable as GraphML: {' '.join(str(exc).split())[:200]}{_format_hint(path)}",
                            file=file) from None
    nodes = [_node(n, d, file, ("nodes", str(n))) for n, d in g.nodes(data=True)]
    directed = g.is_directed()
    # the sections in the file's order (networkx lists a node's edges together), so that a network
    # exported and read back keeps its order, hence the rows of every table
    # and an undirected edge from its source to its target, as the file has it
    order = _edge_order(path)
    found = []
    for a, b, d in g.edges(data=True):
        if not directed and (str(a), str(b)) not in order and (str(b), str(a)) in order:
            a, b = b, a
        found.append((order.get((str(a), str(b)), len(order)), a, b, d))
    edges = [_edge(a, b, d, directed) for _, a, b, d in sorted(found, key=lambda e: e[0])]
    name = g.graph.get("name")
    where = Path(file).name
    notes = (unread({k for _, d in g.nodes(data=True) for k in d}, NODE_KEYS, "node attribute(s)", where, _NODE_RESULTS)
             + unread({k for _, _, d in g.edges(data=True) for k in d}, EDGE_KEYS, "edge attribute(s)", where,
                      _EDGE_RESULTS))
    return ({"nodes": nodes, "edges": edges}, (str(name).strip() or None) if name is not None else None, notes)


def _edge_order(path: str | Path) -> dict[tuple[str, str], int]:
    """(source, target) → position of its first ``<edge>`` element in the file."""
    from xml.etree.ElementTree import iterparse

    order: dict[tuple[str, str], int] = {}
    for _event, el in iterparse(str(path)):
        if el.tag.rsplit("}", 1)[-1] == "edge":
            order.setdefault((el.get("source", ""), el.get("target", "")), len(order))
        el.clear()
    return order


def export_graphml(path: Path, net, loads=None, occupancy: list[tuple] | None = None,
                   position: list[tuple] | None = None, name: str | None = None) -> None:
    """Write the network with results as GraphML attributes (one edge per road section).

    The bytes are those of ``networkx.write_graphml`` of a DiGraph with these attributes
    (:func:`_write_graphml`, tested against networkx); writing directly saves importing
    networkx (≈ 0.2-0.3 s) in every report.
    """
    nodes: dict[str, dict[str, Any]] = {}
    edges: list[tuple[str, str, dict[str, Any]]] = []  # in the scenario's section order
    occ = {(r[0], r[1]): r for r in (occupancy or [])}
    pos = {(r[0], r[1]): r for r in (position or [])}
    for i, nid in enumerate(net.node_ids):
        attrs: dict[str, Any] = {"x": float(net.xy[i, 0]), "y": float(net.xy[i, 1]), "kind": net.kind[i]}
        if net.capacity[i] is not None:
            attrs["capacity"] = int(net.capacity[i])
        if loads is not None:
            attrs["xi"] = float(loads.node_xi[i])
            attrs["visits"] = float(loads.node_visits[i])
        if ("node", nid) in occ:
            attrs["busy_fraction"] = float(occ[("node", nid)][2])
            attrs["mean_wait"] = float(occ[("node", nid)][4])
        if ("node", nid) in pos and not math.isnan(pos[("node", nid)][3]):
            attrs["sigma_across_mean"] = float(pos[("node", nid)][3])
        nodes[nid] = attrs
    if loads is not None:
        from ..loads import section_loads

        fwd, bwd = section_loads(net, loads.arc_traversals)
    for s in net.sections:
        attrs = {"id": s.id, "length": float(s.length), "oneway": bool(s.oneway), "lanes": int(s.lanes),
                 "priority": int(s.priority), "single_lane": bool(s.single_lane),
                 "weight_forward": float(s.weight_forward)}
        if not s.oneway:
            attrs["weight_backward"] = float(s.weight_backward)
        if s.width is not None:
            attrs["width"] = float(s.width)
        if s.speed_limit is not None:
            attrs["speed_limit"] = float(s.speed_limit)
        if loads is not None:
            attrs.update(xi_forward=float(fwd[s.index]), xi_backward=float(bwd[s.index]),
                         xi=float(fwd[s.index] + bwd[s.index]))
        if ("section", s.id) in occ:
            attrs["busy_fraction"] = float(occ[("section", s.id)][2])
            attrs["throughput_per_hour"] = float(occ[("section", s.id)][3])
        if ("section", s.id) in pos:
            r = pos[("section", s.id)]
            for k, col in (("sigma_across_max", 4), ("p_violation", 5)):
                if not (isinstance(r[col], float) and math.isnan(r[col])):
                    attrs[k] = float(r[col])
        edges.append((net.node_ids[s.u], net.node_ids[s.v], attrs))  # at most one section per pair of nodes
    _write_graphml(path, nodes, edges, {"name": name} if name else None)


# GraphML type names of networkx's writer (its xml_type table: the last entry per Python type wins)
_XML_TYPE = {str: "string", int: "long", float: "double", bool: "boolean"}


def _indent(elem, level: int = 0) -> None:
    """networkx's GraphMLWriter.indent: two spaces per level, in place."""
    i = "\n" + level * "  "
    if len(elem):
        if not elem.text or not elem.text.strip():
            elem.text = i + "  "
        if not elem.tail or not elem.tail.strip():
            elem.tail = i
        for elem in elem:
            _indent(elem, level + 1)
        if not elem.tail or not elem.tail.strip():
            elem.tail = i
    else:
        if level and (not elem.tail or not elem.tail.strip()):
            elem.tail = i


def _write_graphml(path: Path, nodes: dict[str, dict[str, Any]], edges: list[tuple[str, str, dict[str, Any]]],
                   graph: dict[str, Any] | None = None) -> None:
    """A directed graph as ``networkx.write_graphml`` (no lxml: the ElementTree writer) writes it.

    ``nodes``: node id → attributes, in node order; ``edges``: (tail, head, attributes), written
    in the order given (networkx writes a DiGraph's in its adjacency order; given in that order,
    the bytes are the same). Keys get ids d0, d1, … in order of first use (nodes first, then
    edges) and are listed newest first; data text is ``str(value)``.
    """
    from xml.etree.ElementTree import Element, ElementTree

    root = Element("graphml", {"xmlns": "http://graphml.graphdrawing.org/xmlns",
                               "xmlns:xsi": "http://www.w3.org/2001/XMLSchema-instance",
                               "xsi:schemaLocation": "http://graphml.graphdrawing.org/xmlns "
                                                     "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd"})
    keys: dict[tuple[str, str, str], str] = {}
    attrs_of_graph = graph or {}
    graph = Element("graph", edgedefault="directed")
    pending: list[tuple[Any, dict[str, Any], str]] = []
    if attrs_of_graph:  # networkx numbers the graph's keys first (d0 ...) and writes its data after the edges
        pending.append((graph, attrs_of_graph, "graph"))
    for nid, attrs in nodes.items():
        el = Element("node", id=str(nid))
        pending.append((el, attrs, "node"))
        graph.append(el)
    for u, v, attrs in edges:
        el = Element("edge", source=str(u), target=str(v))
        pending.append((el, attrs, "edge"))
        graph.append(el)
    for el, attrs, scope in pending:
        for name, value in attrs.items():
            kk = (str(name), _XML_TYPE[type(value)], scope)
            if kk not in keys:
                keys[kk] = f"d{len(keys)}"
                root.insert(0, Element("key", **{"id": keys[kk], "for": scope, "attr.name": kk[0],
                                                 "attr.type": kk[1]}))
            data = Element("data", key=keys[kk])
            data.text = str(value)
            el.append(data)  # the graph's data after its nodes and edges, as networkx writes it
    root.append(graph)
    _indent(root)
    with open(path, "wb") as fh:
        ElementTree(root).write(fh, encoding="utf-8", xml_declaration=True)
