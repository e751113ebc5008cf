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
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import ScenarioError
from ._build import Arc, Converted, assemble, id_clash, not_in_layout, number, read_bytes, scenario_id, some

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
        hint = ""
        if raw.lstrip()[:1] == b"<":
            hint = (" (it looks like GraphML: --from graphml)" if b"<graphml" in raw[:4096]
                    else " (it looks like XML: an openTCS model is --from opentcs)")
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
    v = obj.get(key)  # LIF ids are strings: a number is refused here rather than missed as a reference later
    if not isinstance(v, str) or not v:
        article = "an" if key[:1].lower() in "aeio" else "a"  # an endNodeId, a startNodeId
        raise ScenarioError(f"missing ({what} needs {article} {key} string)" if v is None
                            else f"must be a string, not {v!r}", (*where, key), file=file)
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
            if k == "rotationAllowed" and obj[k] is False:
                continue  # required in LIF 1.0; false is what a robot without orientation means: nothing lost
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


@dataclass
class _Reading:
    """What the readers of one layout share: where it is, the chosen vehicle type, what was read so far."""

    file: str
    where: tuple
    lid: str
    vt: str | None
    elsewhere: set[str]
    warnings: list[str] = field(default_factory=list)
    ignored: _Ignored = field(default_factory=_Ignored)
    node_index: dict[str, int] = field(default_factory=dict)  # every nodeId of the layout -> its index
    kept: dict[str, str] = field(default_factory=dict)  # nodeId the vehicle type may use -> scenario id

    def prop_for(self, props: list, where: tuple) -> tuple[tuple, dict] | None:
        """(field path, property) of the chosen vehicle type; ``{}`` when the file names no types at all."""
        if self.vt is None:
            return where, {}
        return next(((w, p) for w, p, t in props if self.vt in t), None)

    def known(self, ref: Any) -> bool:
        return isinstance(ref, str) and (ref in self.node_index or ref in self.elsewhere)


def _choose_layout(found: list[tuple[tuple, dict]], layout: str | None, file: str) -> tuple[tuple, dict]:
    ids = [lay["layoutId"] for _, lay in found]
    if layout is None:
        if len(found) > 1:
            raise ScenarioError(f"{len(found)} layouts ({some(ids, 10)}); choose one with --layout",
                                found[0][0][:-1], file=file)
        return found[0]
    match = [(w, lay) for w, lay in found if lay["layoutId"] == layout]
    if not match:
        raise ScenarioError(f"no layout {layout!r}; the file has {some(ids, 10)}", ("--layout",), file=file)
    return match[0]


def _objects(items: list, kind: str, where: tuple, file: str) -> None:
    for i, obj in enumerate(items):
        if not isinstance(obj, dict):
            raise ScenarioError(f"must be a{'n' if kind[0] in 'aeiou' else ''} {kind} object",
                                (*where, f"{kind}s", i), file=file)


def _vehicle_type(node_props: list, edge_props: list, vehicle_type: str | None, r: _Reading) -> str | None:
    """The vehicle type to convert for: the option, or the only one the layout names (``None``: it names none)."""
    types: dict[str, None] = {}
    for _, props in (*node_props, *edge_props):
        for _, _, t in props:
            types.update(dict.fromkeys(t))
    type_ids = list(types)
    if vehicle_type is not None:
        if vehicle_type not in types:
            raise ScenarioError(f"no vehicle type {vehicle_type!r} in layout {r.lid!r}; it has "
                                f"{some(type_ids, 10) or 'none'}", ("--vehicle-type",), file=r.file)
        return vehicle_type
    if len(type_ids) > 1:
        # the field of the first property that names another type than the first one named
        second = next((w for _, props in (*node_props, *edge_props) for w, _, t in props
                       if any(x != type_ids[0] for x in t)), (*r.where, "nodes", 0, node_props[0][0] or _NODE_PROPS[0]))
        raise ScenarioError(f"layout {r.lid!r} serves {len(type_ids)} vehicle types ({some(type_ids, 10)}); choose "
                            "one with --vehicle-type", second, file=r.file)
    if not type_ids:
        r.warnings.append("no vehicle type properties on any node or edge; every node and edge is used")
    return type_ids[0] if type_ids else None


def _nodes(raw: list, props: list, r: _Reading) -> list[dict]:
    """Scenario nodes of the nodes the vehicle type may use; fills ``r.node_index`` and ``r.kept``."""
    nodes: list[dict] = []
    taken: dict[str, str] = {}  # scenario id -> the id given
    excluded: list[str] = []
    for i, n in enumerate(raw):
        nw = (*r.where, "nodes", i)
        nid = _string(n, "nodeId", nw, r.file, "a node")
        if nid in r.node_index:
            raise ScenarioError(f"duplicate nodeId {nid!r} (also nodes.{r.node_index[nid]})", (*nw, "nodeId"),
                                file=r.file)
        r.node_index[nid] = i
        pos = n.get("nodePosition")
        if not isinstance(pos, dict):
            raise ScenarioError("missing (a node needs nodePosition {x, y} in metres)" if pos is None
                                else "must be an object {x, y}", (*nw, "nodePosition"), file=r.file)
        x = number(pos.get("x"), (*nw, "nodePosition", "x"), r.file, "metres", text=False)
        y = number(pos.get("y"), (*nw, "nodePosition", "y"), r.file, "metres", text=False)
        r.ignored.note("node", n)
        found = r.prop_for(props[i][1], nw)
        if found is None:
            excluded.append(nid)
            continue
        r.ignored.note("node property", found[1])
        sid = scenario_id(nid)
        if sid in taken:
            raise ScenarioError(id_clash("node", nid, sid, taken[sid]), (*nw, "nodeId"), file=r.file)
        taken[sid] = nid
        r.kept[nid] = sid
        nodes.append({"id": sid, "x": x, "y": y})
    if excluded:
        r.warnings.append(f"left out {len(excluded)} node(s) vehicle type {r.vt!r} may not use: {some(excluded)}")
    if not nodes:
        raise ScenarioError(f"vehicle type {r.vt!r} may use no node of layout {r.lid!r}", (*r.where, "nodes"),
                            file=r.file)
    renamed = [f"{a!r} -> {b!r}" for a, b in r.kept.items() if a != b]
    if renamed:
        r.warnings.append(f"{len(renamed)} node id(s) contain whitespace, replaced: {some(renamed, 3)}")
    return nodes


def _edges(raw: list, props: list, r: _Reading) -> list[Arc]:
    """One arc per edge the vehicle type may use, with its maximum speed (and line-guided length)."""
    arcs: list[Arc] = []
    edge_index: dict[str, int] = {}
    taken: dict[str, str] = {}  # scenario id -> the id given
    other_layout: list[str] = []
    not_for_type: list[str] = []
    for i, e in enumerate(raw):
        ew = (*r.where, "edges", i)
        eid = _string(e, "edgeId", ew, r.file, "an edge")
        if eid in edge_index:
            raise ScenarioError(f"duplicate edgeId {eid!r} (also edges.{edge_index[eid]})", (*ew, "edgeId"),
                                file=r.file)
        edge_index[eid] = i
        ends = []
        for key in ("startNodeId", "endNodeId"):
            ref = _string(e, key, ew, r.file, "an edge")
            if not r.known(ref):
                raise ScenarioError(f"edge {eid!r} {'starts' if key == 'startNodeId' else 'ends'} at node {ref!r}, "
                                    "which no layout of the file has", (*ew, key), file=r.file)
            ends.append(ref)
        r.ignored.note("edge", e)
        if any(ref not in r.node_index for ref in ends):
            other_layout.append(eid)
            continue
        found = r.prop_for(props[i][1], ew)
        if found is None or any(ref not in r.kept for ref in ends):
            not_for_type.append(eid)
            continue
        pw, prop = found
        r.ignored.note("edge property", prop)
        speed = None
        for key in ("maxSpeed", "maximumSpeed"):
            if prop.get(key) is not None:
                speed = number(prop[key], (*pw, key), r.file, "m/s", positive=True, text=False)
        length = None
        plg = prop.get("physicalLineGuidedProperty")
        if isinstance(plg, dict) and plg.get("length") is not None:
            length = number(plg["length"], (*pw, "physicalLineGuidedProperty", "length"), r.file, "metres", text=False,
                            positive=True)
        sid = scenario_id(eid)
        if sid in taken:
            raise ScenarioError(id_clash("edge", eid, sid, taken[sid]), (*ew, "edgeId"), file=r.file)
        taken[sid] = eid
        arcs.append(Arc(sid, r.kept[ends[0]], r.kept[ends[1]], length, speed, f"edge {eid!r}"))
    if other_layout:
        r.warnings.append(f"left out {len(other_layout)} edge(s) to or from another layout (layout transitions are "
                          f"not modelled): {some(other_layout)}")
    if not_for_type:
        r.warnings.append(f"left out {len(not_for_type)} edge(s) vehicle type {r.vt!r} may not use: "
                          f"{some(not_for_type)}")
    return arcs


def _docks(raw: list, r: _Reading) -> list[str]:
    """The scenario ids of the stations' interaction nodes (in station order)."""
    docks: list[str] = []
    station_index: dict[str, int] = {}
    off: list[str] = []
    for i, st in enumerate(raw):
        sw = (*r.where, "stations", i)
        stid = _string(st, "stationId", sw, r.file, "a station")
        if stid in station_index:
            raise ScenarioError(f"duplicate stationId {stid!r} (also stations.{station_index[stid]})",
                                (*sw, "stationId"), file=r.file)
        station_index[stid] = i
        r.ignored.note("station", st)
        refs = _list(st, "interactionNodeIds", sw, r.file)
        if not refs:
            raise ScenarioError(f"station {stid!r} has no interaction node (the list must not be empty)",
                                (*sw, "interactionNodeIds"), file=r.file)
        for j, ref in enumerate(refs):
            if not r.known(ref):
                raise ScenarioError(f"station {stid!r} interacts at node {ref!r}, which no layout of the file has",
                                    (*sw, "interactionNodeIds", j), file=r.file)
            if ref in r.kept:
                docks.append(r.kept[ref])
            else:
                off.append(f"{stid}@{ref}")
    if off:
        r.warnings.append(f"left out {len(off)} station interaction node(s) in another layout or not for vehicle "
                          f"type {r.vt!r}: {some(off)}")
    return docks


def convert_lif(path: str | Path, *, layout: str | None = None, vehicle_type: str | None = None,
                name: str | None = None, default_name: str | None = None) -> Converted:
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
        Scenario name; default the layout's ``layoutName``, else ``default_name``, else the file's stem.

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
    where, lay = _choose_layout(found, layout, file)
    elsewhere = {n["nodeId"] for _, other in found if other is not lay and isinstance(other.get("nodes"), list)
                 for n in other["nodes"] if isinstance(n, dict) and isinstance(n.get("nodeId"), str)}
    r = _Reading(file, where, lay["layoutId"], None, elsewhere)
    r.ignored.note("layout", lay)
    if len(found) > 1:
        r.warnings.append(f"layout {r.lid!r} of {len(found)} ({some([x['layoutId'] for _, x in found])}); the "
                          "others are left out")
    raw_nodes = _list(lay, "nodes", where, file)
    raw_edges = _list(lay, "edges", where, file)
    raw_stations = _list(lay, "stations", where, file, required=False)
    if not raw_nodes:
        raise ScenarioError(f"layout {r.lid!r} has no nodes", (*where, "nodes"), file=file)
    for items, kind in ((raw_nodes, "node"), (raw_edges, "edge"), (raw_stations, "station")):
        _objects(items, kind, where, file)
    node_props = [_props(n, _NODE_PROPS, (*where, "nodes", i), file) for i, n in enumerate(raw_nodes)]
    edge_props = [_props(e, _EDGE_PROPS, (*where, "edges", i), file) for i, e in enumerate(raw_edges)]
    r.vt = _vehicle_type(node_props, edge_props, vehicle_type, r)
    nodes = _nodes(raw_nodes, node_props, r)
    arcs = _edges(raw_edges, edge_props, r)
    docks = _docks(raw_stations, r)
    r.warnings += r.ignored.lines()
    own = lay.get("layoutName") if isinstance(lay.get("layoutName"), str) else ""  # the layout's own name first
    document = assemble(name or scenario_id(own) or default_name or scenario_id(Path(file).stem) or "layout", nodes,
                        arcs, docks, file=file,
                        where=where, docks_where=(*where, "stations"),
                        docks_what=f"the interaction nodes of layout {r.lid!r}'s stations"
                        + ("" if r.vt is None else f" that vehicle type {r.vt!r} may use"), warnings=r.warnings)
    meta = doc.get("metaInformation")
    version = meta.get("lifVersion") if isinstance(meta, dict) else None
    if not isinstance(meta, dict):  # required by LIF 1.0; the layout is still readable without it
        r.warnings.append("no metaInformation (LIF 1.0 requires it, with lifVersion): read as LIF 1.0")
    elif not (isinstance(version, str) and version.split(".")[0] == LIF_VERSION.split(".")[0]):
        r.warnings.append(f"metaInformation.lifVersion {version!r} is not a LIF {LIF_VERSION.split('.')[0]}.x version: "
                          f"read as LIF {LIF_VERSION}")
    src = f"VDA LIF {version or '(no lifVersion)'}, layout {r.lid!r}" + (f", vehicle type {r.vt!r}" if r.vt else "")
    return Converted(document, r.warnings, src)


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
    warnings += not_in_layout(scenario, "LIF")
    doc = {
        "metaInformation": {"projectIdentification": scenario.name, "creator": "robotraffic",
                            "exportTimestamp": timestamp or _timestamp(), "lifVersion": LIF_VERSION},
        "layouts": [{"layoutId": scenario.name, "layoutName": scenario.name, "layoutVersion": "1",
                     "nodes": nodes, "edges": edges, "stations": stations}],
    }
    return doc, warnings
