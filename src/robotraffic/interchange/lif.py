"""VDA LIF (VDMA Layout Interchange Format) in and out.

LIF is the layout companion of VDA 5050: a JSON document with ``metaInformation`` and
``layouts`` (LIF 1.0.0, March 2024, and the 2.x drafts) or ``origins[].layouts`` (2.0.0),
each layout a graph of ``nodes`` (``nodePosition`` x, y in metres), directed ``edges``
(``startNodeId`` → ``endNodeId``) and ``stations`` (``interactionNodeIds``). What a vehicle
type may use is given per node and edge by ``vehicleTypeNodeProperties`` /
``vehicleTypeEdgeProperties`` (1.0: ``vehicleTypeId``, ``maxSpeed`` in m/s) or
``mobileRobotType...Properties`` (2.x: ``mobileRobotTypeId`` or ``mobileRobotTypes``
[{manufacturer, seriesName}], ``maximumSpeed``).

Import (:func:`convert_lif`): one layout and one vehicle type; every node the type may use, every
edge it may use as an arc (an opposing pair of edges is one two-way section, see
:func:`robotraffic.interchange._build.assemble`), its maximum speed as ``speed_limit``;
stations make their interaction nodes docks. What a scenario cannot hold (orientations,
rotations, actions, load restrictions, trajectories, ...) is named in one warning.

Export (:func:`lif_document`): a LIF 1.0.0 document with one layout: every node, one edge per
drivable direction of each section, one station per dock. docs/interchange.md has the
mapping tables and the specification files they follow.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import ScenarioError
from ._build import Arc, Converted, assemble, number, read_bytes, scenario_id, some

if TYPE_CHECKING:
    from ..network import RoadNetwork
    from ..scenario import Scenario

__all__ = ["convert_lif", "lif_document", "LIF_VERSION", "DEFAULT_VEHICLE_TYPE"]

LIF_VERSION = "1.0.0"
"""The LIF version :func:`lif_document` writes."""

DEFAULT_VEHICLE_TYPE = "robotraffic.robot"
"""vehicleTypeId of exported documents (LIF suggests ``manufacturer.seriesName``)."""

_NODE_PROPS = ("vehicleTypeNodeProperties", "mobileRobotTypeNodeProperties")
_EDGE_PROPS = ("vehicleTypeEdgeProperties", "mobileRobotTypeEdgeProperties")
_TYPE_KEYS = {"vehicleTypeId", "mobileRobotTypeId", "mobileRobotTypes"}
# keys that only describe (names, descriptions, map ids, display positions): read past silently
_QUIET = {
    "layout": {"layoutName", "layoutVersion", "layoutLevelId", "layoutDescription", "layoutDescriptor"},
    "node": {"nodeName", "nodeDescription", "nodeDescriptor", "mapId"},
    "edge": {"edgeName", "edgeDescription", "edgeDescriptor"},
    "station": {"stationName", "stationType", "stationDescription", "stationDescriptor", "stationHeight",
                "stationPosition"},
}
_USED = {
    "layout": {"layoutId", "nodes", "edges", "stations"},
    "node": {"nodeId", "nodePosition", *_NODE_PROPS},
    "edge": {"edgeId", "startNodeId", "endNodeId", *_EDGE_PROPS},
    "station": {"stationId", "interactionNodeIds"},
    "node property": set(_TYPE_KEYS),
    "edge property": {*_TYPE_KEYS, "maxSpeed", "maximumSpeed", "physicalLineGuidedProperty"},
}
# properties the specification defines that robotraffic does not model (warned about as "ignored")
_SPEC = {
    "node property": {"theta", "actions", "allowedDeviationXY", "loadRestriction", "requiredActions",
                      "feasibleActions", "forbiddenActionTypes"},
    "edge property": {"vehicleOrientation", "mobileRobotOrientation", "mobileRobotOrientations", "orientationType",
                      "rotationAllowed", "reachOrientationBeforeEntering", "rotationAtStartNodeAllowed",
                      "rotationAtEndNodeAllowed", "maxRotationSpeed", "maximumRotationSpeed", "minHeight", "maxHeight",
                      "minimumLoadHandlingDeviceHeight", "maximumMobileRobotHeight", "loadRestriction", "actions",
                      "requiredActions", "feasibleActions", "forbiddenActionTypes", "trajectory", "reentryAllowed",
                      "corridor"},
}


def _read(path: str | Path) -> dict:
    file = str(path)
    raw = read_bytes(path)
    try:
        doc = json.loads(raw.decode("utf-8-sig"))
    except UnicodeDecodeError:
        raise ScenarioError("not a LIF file: not UTF-8 text", file=file) from None
    except RecursionError:
        raise ScenarioError("not a LIF file: JSON nested too deeply", file=file) from None
    except json.JSONDecodeError as exc:
        hint = " (it looks like XML: an openTCS model is --from opentcs)" if raw.lstrip()[:1] == b"<" else ""
        raise ScenarioError(f"not valid JSON: line {exc.lineno} column {exc.colno}: {exc.msg}{hint}",
                            file=file) from None
    if not isinstance(doc, dict):
        raise ScenarioError(f"not a LIF file: the document is a JSON {type(doc).__name__}, not an object with "
                            "metaInformation and layouts", file=file)
    return doc


def _layouts(doc: dict, file: str) -> list[tuple[tuple, dict]]:
    """(field path, layout) of every layout: ``layouts[]`` (1.0, 2.x drafts) or ``origins[].layouts[]`` (2.0)."""
    if "layouts" in doc:
        ls = doc["layouts"]
        if not isinstance(ls, list):
            raise ScenarioError("must be a list of layouts", ("layouts",), file=file)
        found = [(("layouts", i), lay) for i, lay in enumerate(ls)]
    elif "origins" in doc:
        if not isinstance(doc["origins"], list):
            raise ScenarioError("must be a list of origins", ("origins",), file=file)
        found = []
        for oi, o in enumerate(doc["origins"]):
            if not isinstance(o, dict) or not isinstance(o.get("layouts", []), list):
                raise ScenarioError("must be an origin with a list of layouts", ("origins", oi), file=file)
            found += [(("origins", oi, "layouts", li), lay) for li, lay in enumerate(o.get("layouts", []))]
    else:
        keys = ", ".join(sorted(map(str, doc))[:6]) or "nothing"
        raise ScenarioError(f"not a LIF file: no layouts (a LIF document has metaInformation and layouts; this one "
                            f"has {keys})", ("layouts",), file=file)
    if not found:
        raise ScenarioError("the file has no layouts", ("layouts",) if "layouts" in doc else ("origins",), file=file)
    for where, lay in found:
        if not isinstance(lay, dict):
            raise ScenarioError("must be a layout object", where, file=file)
        if not isinstance(lay.get("layoutId"), str) or not lay["layoutId"]:
            raise ScenarioError("missing (a layout needs a layoutId string)", (*where, "layoutId"), file=file)
    return found


def _type_ids(prop: Any, where: tuple, file: str) -> list[str]:
    """The vehicle-type ids a vehicleType...Property applies to."""
    if not isinstance(prop, dict):
        raise ScenarioError("must be an object", where, file=file)
    if "vehicleTypeId" in prop or "mobileRobotTypeId" in prop:
        key = "vehicleTypeId" if "vehicleTypeId" in prop else "mobileRobotTypeId"
        if not isinstance(prop[key], str):
            raise ScenarioError("must be a string", (*where, key), file=file)
        return [prop[key]]
    if "mobileRobotTypes" in prop:
        types = prop["mobileRobotTypes"]
        if not isinstance(types, list) or not all(isinstance(t, dict) for t in types):
            raise ScenarioError("must be a list of {manufacturer, seriesName}", (*where, "mobileRobotTypes"), file=file)
        return [f"{t.get('manufacturer', '')}.{t.get('seriesName', '')}" for t in types]
    raise ScenarioError("names no vehicle type (vehicleTypeId, mobileRobotTypeId or mobileRobotTypes)", where,
                        file=file)


def _props(obj: dict, keys: tuple[str, ...], where: tuple, file: str) -> tuple[str | None, list[tuple[tuple, dict, list]]]:
    """(key used, [(field path, property, type ids)]) of a node's or edge's vehicle-type properties."""
    key = next((k for k in keys if k in obj), None)
    if key is None:
        return None, []
    props = obj[key]
    if not isinstance(props, list):
        raise ScenarioError("must be a list", (*where, key), file=file)
    return key, [((*where, key, j), p, _type_ids(p, (*where, key, j), file)) for j, p in enumerate(props)]


def _string(obj: dict, key: str, where: tuple, file: str, what: str) -> str:
    v = obj.get(key)
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        v = str(v)
    if not isinstance(v, str) or not v:
        raise ScenarioError(f"missing ({what} needs a {key} string)" if v is None else f"must be a string, not {v!r}",
                            (*where, key), file=file)
    return v


def _list(obj: dict, key: str, where: tuple, file: str, required: bool = True) -> list:
    if key not in obj:
        if required:
            raise ScenarioError("missing", (*where, key), file=file)
        return []
    v = obj[key]
    if not isinstance(v, list):
        raise ScenarioError(f"must be a list, not {type(v).__name__}", (*where, key), file=file)
    return v


class _Ignored:
    """Counts of keys read past, for one warning line."""

    def __init__(self) -> None:
        self.spec: dict[str, int] = {}
        self.unknown: dict[str, int] = {}

    def note(self, kind: str, obj: dict) -> None:
        for k in obj:
            if k in _USED.get(kind, ()) or k in _QUIET.get(kind, ()):
                continue
            bucket = self.spec if k in _SPEC.get(kind, ()) else self.unknown
            label = (k, kind.split()[0])
            bucket[label] = bucket.get(label, 0) + 1

    def lines(self) -> list[str]:
        def show(bucket: dict) -> str:
            return ", ".join(f"{k} ({n} {kind}{'s' if n > 1 else ''})" for (k, kind), n in sorted(bucket.items()))

        out = []
        if self.spec:
            out.append("ignored, as robotraffic does not model them (sections are straight lines between their "
                       "nodes; robots have no orientation, actions or load sets): " + show(self.spec))
        if self.unknown:
            out.append("ignored keys the LIF specification does not define: " + show(self.unknown))
        return out


def convert_lif(path: str | Path, *, layout: str | None = None, vehicle_type: str | None = None,
                name: str | None = None) -> Converted:
    """A scenario document from one layout of a LIF file, for one vehicle type.

    Parameters
    ----------
    path : path
        The LIF JSON file.
    layout : str, optional
        layoutId; needed when the file has more than one layout.
    vehicle_type : str, optional
        vehicleTypeId (2.0: ``manufacturer.seriesName``); needed when the layout serves more
        than one vehicle type.
    name : str, optional
        Scenario name; default the file's stem.

    Returns
    -------
    Converted
        The document (not yet validated as a scenario) and the warnings.

    Raises
    ------
    ScenarioError
        Bad input, naming the file and the field (``layouts.0.edges.3.endNodeId``).
    """
    file = str(path)
    doc = _read(path)
    found = _layouts(doc, file)
    ids = [lay["layoutId"] for _, lay in found]
    if layout is None:
        if len(found) > 1:
            raise ScenarioError(f"{len(found)} layouts ({some(ids, 10)}); choose one with --layout",
                                found[0][0][:-1], file=file)
        where, lay = found[0]
    else:
        match = [(w, lay) for w, lay in found if lay["layoutId"] == layout]
        if not match:
            raise ScenarioError(f"no layout {layout!r}; the file has {some(ids, 10)}", ("--layout",), file=file)
        where, lay = match[0]
    lid = lay["layoutId"]
    warnings: list[str] = []
    ignored = _Ignored()
    ignored.note("layout", lay)
    if len(found) > 1:
        warnings.append(f"layout {lid!r} of {len(found)} ({some(ids)}); the others are left out")
    elsewhere: set[str] = set()
    for w, other in found:
        if other is not lay:
            for n in other.get("nodes", []) if isinstance(other.get("nodes"), list) else []:
                if isinstance(n, dict) and isinstance(n.get("nodeId"), str):
                    elsewhere.add(n["nodeId"])

    raw_nodes = _list(lay, "nodes", where, file)
    raw_edges = _list(lay, "edges", where, file)
    raw_stations = _list(lay, "stations", where, file, required=False)
    if not raw_nodes:
        raise ScenarioError(f"layout {lid!r} has no nodes", (*where, "nodes"), file=file)

    # vehicle types: every id named on a node or an edge, in order of appearance
    node_props, edge_props, types = [], [], {}
    for i, n in enumerate(raw_nodes):
        if not isinstance(n, dict):
            raise ScenarioError("must be a node object", (*where, "nodes", i), file=file)
        node_props.append(_props(n, _NODE_PROPS, (*where, "nodes", i), file))
        for _, _, t in node_props[-1][1]:
            types.update(dict.fromkeys(t))
    for i, e in enumerate(raw_edges):
        if not isinstance(e, dict):
            raise ScenarioError("must be an edge object", (*where, "edges", i), file=file)
        edge_props.append(_props(e, _EDGE_PROPS, (*where, "edges", i), file))
        for _, _, t in edge_props[-1][1]:
            types.update(dict.fromkeys(t))
    type_ids = list(types)
    if vehicle_type is not None and vehicle_type not in types:
        raise ScenarioError(f"no vehicle type {vehicle_type!r} in layout {lid!r}; it has "
                            f"{some(type_ids, 10) or 'none'}", ("--vehicle-type",), file=file)
    if vehicle_type is None and len(type_ids) > 1:
        raise ScenarioError(f"layout {lid!r} serves {len(type_ids)} vehicle types ({some(type_ids, 10)}); choose "
                            "one with --vehicle-type", (*where, "nodes", 0, node_props[0][0] or _NODE_PROPS[0]),
                            file=file)
    vt = vehicle_type if vehicle_type is not None else (type_ids[0] if type_ids else None)
    if vt is None:
        warnings.append("no vehicle type properties on any node or edge; every node and edge is used")

    def prop_for(props: list, where: tuple) -> tuple[tuple, dict] | None:
        """(field path, property) of the chosen vehicle type (``{}`` when the file names no types at all)."""
        if vt is None:
            return where, {}
        return next(((w, p) for w, p, t in props if vt in t), None)

    nodes: list[dict] = []
    node_ids: dict[str, int] = {}
    sanitized: dict[str, str] = {}
    excluded_nodes: list[str] = []
    for i, n in enumerate(raw_nodes):
        nw = (*where, "nodes", i)
        nid = _string(n, "nodeId", nw, file, "a node")
        if nid in node_ids:
            raise ScenarioError(f"duplicate nodeId {nid!r} (also nodes.{node_ids[nid]})", (*nw, "nodeId"), file=file)
        node_ids[nid] = i
        pos = n.get("nodePosition")
        if not isinstance(pos, dict):
            raise ScenarioError("missing (a node needs nodePosition {x, y} in metres)" if pos is None
                                else "must be an object {x, y}", (*nw, "nodePosition"), file=file)
        x = number(pos.get("x"), (*nw, "nodePosition", "x"), file, "metres")
        y = number(pos.get("y"), (*nw, "nodePosition", "y"), file, "metres")
        ignored.note("node", n)
        found_prop = prop_for(node_props[i][1], nw)
        if found_prop is None:
            excluded_nodes.append(nid)
            continue
        ignored.note("node property", found_prop[1])
        sid = scenario_id(nid)
        if sid in sanitized.values():
            raise ScenarioError(f"node id {nid!r} becomes {sid!r} without whitespace, which another node has",
                                (*nw, "nodeId"), file=file)
        sanitized[nid] = sid
        nodes.append({"id": sid, "x": x, "y": y})
    if excluded_nodes:
        warnings.append(f"left out {len(excluded_nodes)} node(s) vehicle type {vt!r} may not use: "
                        f"{some(excluded_nodes)}")
    if not nodes:
        raise ScenarioError(f"vehicle type {vt!r} may use no node of layout {lid!r}", (*where, "nodes"), file=file)
    renamed = [f"{a!r} -> {b!r}" for a, b in sanitized.items() if a != b]
    if renamed:
        warnings.append(f"{len(renamed)} node id(s) contain whitespace, replaced: {some(renamed, 3)}")

    arcs: list[Arc] = []
    edge_ids: dict[str, int] = {}
    section_ids: set[str] = set()
    other_layout: list[str] = []
    not_for_type: list[str] = []
    for i, e in enumerate(raw_edges):
        ew = (*where, "edges", i)
        eid = _string(e, "edgeId", ew, file, "an edge")
        if eid in edge_ids:
            raise ScenarioError(f"duplicate edgeId {eid!r} (also edges.{edge_ids[eid]})", (*ew, "edgeId"), file=file)
        edge_ids[eid] = i
        ends = []
        for key in ("startNodeId", "endNodeId"):
            ref = _string(e, key, ew, file, "an edge")
            if ref not in node_ids and ref not in elsewhere:
                raise ScenarioError(f"edge {eid!r} {'starts' if key == 'startNodeId' else 'ends'} at node {ref!r}, "
                                    "which no layout of the file has", (*ew, key), file=file)
            ends.append(ref)
        ignored.note("edge", e)
        if any(r not in node_ids for r in ends):
            other_layout.append(eid)
            continue
        found_prop = prop_for(edge_props[i][1], ew)
        if found_prop is None or any(r not in sanitized for r in ends):
            not_for_type.append(eid)
            continue
        pw, prop = found_prop
        ignored.note("edge property", prop)
        speed = None
        for key in ("maxSpeed", "maximumSpeed"):
            if prop.get(key) is not None:
                speed = number(prop[key], (*pw, key), file, "m/s", positive=True)
        length = None
        plg = prop.get("physicalLineGuidedProperty")
        if isinstance(plg, dict) and plg.get("length") is not None:
            length = number(plg["length"], (*pw, "physicalLineGuidedProperty", "length"), file, "metres",
                            positive=True)
        sid = scenario_id(eid)
        if sid in section_ids:
            raise ScenarioError(f"edge id {eid!r} becomes {sid!r} without whitespace, which another edge has",
                                (*ew, "edgeId"), file=file)
        section_ids.add(sid)
        arcs.append(Arc(sid, sanitized[ends[0]], sanitized[ends[1]], length, speed, f"edge {eid!r}"))
    if other_layout:
        warnings.append(f"left out {len(other_layout)} edge(s) to or from another layout (layout transitions are "
                        f"not modelled): {some(other_layout)}")
    if not_for_type:
        warnings.append(f"left out {len(not_for_type)} edge(s) vehicle type {vt!r} may not use: {some(not_for_type)}")

    docks: list[str] = []
    station_ids: dict[str, int] = {}
    off: list[str] = []
    for i, st in enumerate(raw_stations):
        sw = (*where, "stations", i)
        if not isinstance(st, dict):
            raise ScenarioError("must be a station object", sw, file=file)
        stid = _string(st, "stationId", sw, file, "a station")
        if stid in station_ids:
            raise ScenarioError(f"duplicate stationId {stid!r} (also stations.{station_ids[stid]})",
                                (*sw, "stationId"), file=file)
        station_ids[stid] = i
        ignored.note("station", st)
        refs = _list(st, "interactionNodeIds", sw, file)
        if not refs:
            raise ScenarioError(f"station {stid!r} has no interaction node (the list must not be empty)",
                                (*sw, "interactionNodeIds"), file=file)
        for j, ref in enumerate(refs):
            if not isinstance(ref, str) or (ref not in node_ids and ref not in elsewhere):
                raise ScenarioError(f"station {stid!r} interacts at node {ref!r}, which no layout of the file has",
                                    (*sw, "interactionNodeIds", j), file=file)
            if ref in sanitized:
                docks.append(sanitized[ref])
            else:
                off.append(f"{stid}@{ref}")
    if off:
        warnings.append(f"left out {len(off)} station interaction node(s) in another layout or not for vehicle type "
                        f"{vt!r}: {some(off)}")
    warnings += ignored.lines()
    scenario_name = name or scenario_id(Path(file).stem) or "layout"
    document = assemble(scenario_name, nodes, arcs, docks, file=file, where=where,
                        docks_where=(*where, "stations"), docks_what=f"the interaction nodes of layout {lid!r}'s "
                        f"stations{'' if vt is None else f' that vehicle type {vt!r} may use'}",
                        warnings=warnings)
    version = doc.get("metaInformation", {}).get("lifVersion") if isinstance(doc.get("metaInformation"), dict) else None
    src = f"VDA LIF {version or '(no lifVersion)'}, layout {lid!r}" + (f", vehicle type {vt!r}" if vt else "")
    return Converted(document, warnings, src)


def _timestamp() -> str:
    """ISO 8601 UTC with centiseconds (``2024-03-01T10:00:00.00Z``); ``SOURCE_DATE_EPOCH`` fixes it."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    t = (_dt.datetime.fromtimestamp(int(epoch), _dt.timezone.utc) if epoch and epoch.isdigit()
         else _dt.datetime.now(_dt.timezone.utc))
    return t.strftime("%Y-%m-%dT%H:%M:%S.") + f"{t.microsecond // 10000:02d}Z"


def lif_document(scenario: Scenario, net: RoadNetwork, *, vehicle_type: str = DEFAULT_VEHICLE_TYPE,
                 timestamp: str | None = None) -> tuple[dict, list[str]]:
    """A LIF 1.0.0 document of a scenario's road network, and what it could not hold.

    One layout (``layoutId`` = scenario name), every node with its position, one edge per
    drivable direction of each road section (a two-way section ``s`` from u to v gives the
    edges ``s`` (u→v) and ``v-u`` when ``s`` is the default id ``u-v``, else ``s-reverse``),
    ``maxSpeed`` = the section's speed_limit, one station per dock. Converting the document
    back gives the same nodes, docks, sections and ids, hence the same ξ, for every scenario
    whose sections have their straight length and default weights.

    Returns
    -------
    (dict, list of str)
        The document and one warning line per kind of information LIF cannot carry.

    Examples
    --------
    >>> from robotraffic.scenario import parse_scenario
    >>> from robotraffic.network import RoadNetwork
    >>> sc = parse_scenario({"name": "t", "network": {
    ...     "nodes": [{"id": "A", "x": 0, "y": 0, "kind": "dock"}, {"id": "B", "x": 3, "y": 4, "kind": "dock"}],
    ...     "edges": [{"from": "A", "to": "B", "speed_limit": 0.5}]}})
    >>> doc, warnings = lif_document(sc, RoadNetwork(sc), timestamp="2024-03-01T00:00:00.00Z")
    >>> [(e["edgeId"], e["startNodeId"], e["endNodeId"]) for e in doc["layouts"][0]["edges"]]
    [('A-B', 'A', 'B'), ('B-A', 'B', 'A')]
    >>> doc["layouts"][0]["edges"][0]["vehicleTypeEdgeProperties"][0]["maxSpeed"], warnings
    (0.5, [])
    """
    vt = {"vehicleTypeId": vehicle_type}
    ids = list(net.node_ids)
    xy = net.xy.tolist()
    nodes = [{"nodeId": nid, "mapId": scenario.name, "nodePosition": {"x": float(x), "y": float(y)},
              "vehicleTypeNodeProperties": [dict(vt)]} for nid, (x, y) in zip(ids, xy)]
    taken = {s.id for s in net.sections}
    edges: list[dict] = []
    lost: dict[str, list[str]] = {}
    opposing: dict[tuple[int, int], str] = {}
    for s in net.sections:
        u, v = ids[s.u], ids[s.v]
        prop = {**vt, "rotationAllowed": False}
        if s.speed_limit is not None:
            prop["maxSpeed"] = float(s.speed_limit)
        edges.append({"edgeId": s.id, "startNodeId": u, "endNodeId": v, "vehicleTypeEdgeProperties": [prop]})
        straight = math.dist(xy[s.u], xy[s.v])
        if not math.isclose(s.length, straight, rel_tol=1e-9, abs_tol=1e-9):
            lost.setdefault("length (LIF 1.0 edges have none; the straight distance is used)", []).append(s.id)
        if not math.isclose(s.weight_forward, s.length, rel_tol=1e-12) or (
                not s.oneway and not math.isclose(s.weight_backward, s.length, rel_tol=1e-12)):
            lost.setdefault("weight (routing uses the length)", []).append(s.id)
        for attr, default in (("lanes", 1), ("width", None), ("priority", 0), ("single_lane", False)):
            if getattr(s, attr) != default:
                lost.setdefault(attr, []).append(s.id)
        if s.oneway:
            key = (min(s.u, s.v), max(s.u, s.v))
            if key in opposing:
                lost.setdefault("opposing oneway pair (reads back as one two-way section)", []).append(
                    f"{opposing[key]}/{s.id}")
            opposing[key] = s.id
            continue
        rid = f"{v}-{u}" if s.id == f"{u}-{v}" else f"{s.id}-reverse"
        base, k = rid, 2
        while rid in taken:
            rid, k = f"{base}-{k}", k + 1
        taken.add(rid)
        edges.append({"edgeId": rid, "startNodeId": v, "endNodeId": u,
                      "vehicleTypeEdgeProperties": [dict(prop)]})
    stations = [{"stationId": nid, "interactionNodeIds": [nid], "stationName": nid,
                 "stationPosition": {"x": float(x), "y": float(y)}}
                for nid, kind, (x, y) in zip(ids, net.kind, xy) if kind == "dock"]
    warnings = [f"{len(v)} section(s) lose their {k}: {some(v)}" for k, v in lost.items()]
    caps = [n.id for n in scenario.network.nodes if n.capacity is not None]
    if caps:
        warnings.append(f"{len(caps)} node(s) lose their capacity (LIF has none): {some(caps)}")
    way = [n.id for n in scenario.network.nodes if n.kind == "waypoint"]
    if way:
        warnings.append(f"{len(way)} waypoint(s) read back as crossings (LIF has no node kinds): {some(way)}")
    if scenario.demand:
        warnings.append(f"the demand ({len(scenario.demand)} pair(s)) is not part of a layout; reading the file back "
                        "gives every ordered pair of docks equal shares")
    for what, items in (("obstacles", scenario.network.obstacles), ("landmarks", scenario.network.landmarks)):
        if items:
            warnings.append(f"{len(items)} {what} are not part of a LIF layout and are left out")
    doc = {
        "metaInformation": {"projectIdentification": scenario.name, "creator": "robotraffic",
                            "exportTimestamp": timestamp or _timestamp(), "lifVersion": LIF_VERSION},
        "layouts": [{"layoutId": scenario.name, "layoutName": scenario.name, "layoutVersion": "1",
                     "nodes": nodes, "edges": edges, "stations": stations}],
    }
    return doc, warnings
