"""openTCS plant models (the kernel's XML persistence format) in.

An openTCS model file is ``<model version="7.0.0" name="...">`` with ``point``, ``path``,
``vehicle``, ``locationType``, ``location``, ``block`` and ``visualLayout`` children
(XSD ``model-7.0.0.xsd`` of openTCS 6.x/7; models of openTCS 5 (``model-0.0.5.xsd``) name the
point coordinates ``xPosition``/``yPosition`` instead of ``positionX``/``positionY``, and are
read too). Lengths are millimetres, velocities mm/s.

Mapping (:func:`convert_opentcs`):

- ``point`` → node at (positionX, positionY) / 1000 m. ``PARK_POSITION`` points are where
  the fleet starts (``simulation.fleet.start``, used in fleet mode); ``HALT_POSITION`` points
  are plain crossings.
- ``path`` → arcs: ``maxVelocity > 0`` drivable from ``sourcePoint`` to ``destinationPoint``
  at up to maxVelocity / 1000 m/s, ``maxReverseVelocity > 0`` drivable back from destination
  to source at its own limit; a path with both is a two-way section, with one a oneway
  section. ``length`` (mm) becomes the section length. Paths with ``locked="true"`` and paths
  drivable in neither direction are left out with a warning.
- ``location`` with ``link``s → its linked points are docks (locked locations are left out).
- vehicles, blocks, peripheral operations, envelopes, properties and the visual layout are
  not modelled (one warning names what was read past).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

from ..errors import ScenarioError
from ._build import Arc, Converted, assemble, number, read_bytes, scenario_id, some

__all__ = ["convert_opentcs"]

# attributes and children that carry what a scenario needs; the layout ones are drawing only
_USED = {
    "point": {"name", "positionX", "positionY", "xPosition", "yPosition", "type", "pointLayout", "outgoingPath"},
    "path": {"name", "sourcePoint", "destinationPoint", "length", "maxVelocity", "maxReverseVelocity", "locked",
             "pathLayout"},
    "location": {"name", "type", "locked", "link", "positionX", "positionY", "positionZ", "xPosition", "yPosition",
                 "zPosition", "locationLayout"},
}
_MODEL_CHILDREN = {"point", "path", "location", "locationType", "visualLayout", "property"}


def _root(path: str | Path) -> ET.Element:
    file = str(path)
    raw = read_bytes(path)
    if raw.lstrip()[:1] in (b"{", b"["):
        raise ScenarioError("not an openTCS plant model: the file is JSON, not XML (a VDA LIF file is --from lif)",
                            file=file)
    try:
        root = ET.fromstring(raw)
    except ET.ParseError as exc:
        line, col = exc.position
        msg = re.sub(r":\s*line \d+, column \d+$", "", str(exc))
        raise ScenarioError(f"not well-formed XML: line {line} column {col + 1}: {msg}", file=file) from None
    tag = _tag(root)
    if tag != "model":
        hint = " (a GraphML file is --from graphml)" if tag == "graphml" else ""
        raise ScenarioError(f"not an openTCS plant model: the root element is <{tag}>, not <model>{hint}", file=file)
    return root


def _attr(el: ET.Element, names: tuple[str, ...], where: tuple, file: str, what: str, *, required: bool = True):
    for n in names:
        if n in el.attrib:
            return n, el.attrib[n]
    if required:
        raise ScenarioError(f"missing ({what})", (*where, names[0]), file=file)
    return names[0], None


def _bool(el: ET.Element, name: str, where: tuple, file: str) -> bool:
    v = el.get(name, "false").strip().lower()
    if v not in ("true", "false", "1", "0"):
        raise ScenarioError(f"must be true or false, not {el.get(name)!r}", (*where, name), file=file)
    return v in ("true", "1")


class _ReadPast:
    """Counts of attributes and child elements read past, for one warning line."""

    def __init__(self) -> None:
        self.counts: dict[str, int] = {}

    def add(self, label: str) -> None:
        self.counts[label] = self.counts.get(label, 0) + 1

    def note(self, kind: str, el: ET.Element) -> None:
        for a, v in el.attrib.items():
            if a in ("positionZ", "zPosition") and v.strip() in ("0", ""):
                continue  # the plane: nothing read past
            if a == "vehicleOrientationAngle" and v.strip().lower() == "nan":
                continue  # "any orientation": nothing read past
            if a not in _USED[kind]:
                self.add(f"{kind} {a}")
        for c in el:
            if _tag(c) not in _USED[kind]:
                self.add(f"{kind} {_tag(c)}")


def _tag(el: ET.Element) -> str:
    """The element's local name (a namespace, if any, dropped)."""
    return el.tag.rsplit("}", 1)[-1]


def _children(el: ET.Element, tag: str) -> list[ET.Element]:
    """Direct children with local name ``tag``."""
    return [c for c in el if _tag(c) == tag]


def _points(root: ET.Element, file: str, past: _ReadPast) -> tuple[list[dict], dict[str, str], list[str]]:
    """(nodes in metres, point name -> node id, park positions)."""
    nodes: list[dict] = []
    points: dict[str, str] = {}
    index: dict[str, int] = {}
    taken: set[str] = set()
    park: list[str] = []
    for i, p in enumerate(_children(root, "point")):
        w = ("point", i)
        pname = p.get("name")
        if not pname:
            raise ScenarioError("missing (a point needs a name)", (*w, "name"), file=file)
        if pname in index:
            raise ScenarioError(f"duplicate point name {pname!r} (also point.{index[pname]})", (*w, "name"), file=file)
        index[pname] = i
        coords = []
        for names in (("positionX", "xPosition"), ("positionY", "yPosition")):
            key, v = _attr(p, names, w, file, f"point {pname!r} needs its position in mm")
            coords.append(number(v, (*w, key), file, f"millimetres, point {pname!r}") / 1000.0)
        kind = p.get("type", "HALT_POSITION")
        if kind not in ("HALT_POSITION", "PARK_POSITION", "REPORT_POSITION"):
            raise ScenarioError(f"must be HALT_POSITION or PARK_POSITION, not {kind!r} (point {pname!r})",
                                (*w, "type"), file=file)
        past.note("point", p)
        nid = scenario_id(pname)
        if nid in taken:
            raise ScenarioError(f"point name {pname!r} becomes {nid!r} without whitespace, which another point has",
                                (*w, "name"), file=file)
        taken.add(nid)
        points[pname] = nid
        nodes.append({"id": nid, "x": coords[0], "y": coords[1]})
        if kind == "PARK_POSITION":
            park.append(nid)
    if not nodes:
        raise ScenarioError("the model has no points", ("point",), file=file)
    return nodes, points, park


def _paths(root: ET.Element, points: dict[str, str], file: str, past: _ReadPast, warnings: list[str]) -> list[Arc]:
    """One arc per drivable direction of every unlocked path."""
    arcs: list[Arc] = []
    locked: list[str] = []
    dead: list[str] = []
    index: dict[str, int] = {}
    taken: set[str] = set()
    for i, el in enumerate(_children(root, "path")):
        w = ("path", i)
        pname = el.get("name")
        if not pname:
            raise ScenarioError("missing (a path needs a name)", (*w, "name"), file=file)
        if pname in index:
            raise ScenarioError(f"duplicate path name {pname!r} (also path.{index[pname]})", (*w, "name"), file=file)
        index[pname] = i
        ends = []
        for key in ("sourcePoint", "destinationPoint"):
            _, ref = _attr(el, (key,), w, file, f"path {pname!r} needs its {key}")
            if ref not in points:
                raise ScenarioError(f"path {pname!r} {'starts' if key == 'sourcePoint' else 'ends'} at point {ref!r}, "
                                    "which the model does not have", (*w, key), file=file)
            ends.append(points[ref])
        speeds = []
        for key in ("maxVelocity", "maxReverseVelocity"):
            _, v = _attr(el, (key,), w, file, f"path {pname!r} needs its {key} in mm/s")
            mm_s = number(v, (*w, key), file, f"mm/s, path {pname!r}")
            if mm_s < 0:
                raise ScenarioError(f"path {pname!r}: {key} is {v} mm/s; it must be >= 0 (0: not drivable this way)",
                                    (*w, key), file=file)
            speeds.append(mm_s / 1000.0)
        length = None
        if el.get("length") is not None:
            mm = number(el.get("length"), (*w, "length"), file, f"millimetres, path {pname!r}")
            if mm < 0:
                raise ScenarioError(f"path {pname!r}: length is {el.get('length')} mm; it must be >= 0 (0: not "
                                    "given, the straight distance is used)", (*w, "length"), file=file)
            length = mm / 1000.0 if mm > 0 else None
        if _bool(el, "locked", w, file):
            locked.append(pname)
            continue
        past.note("path", el)
        if speeds[0] <= 0 and speeds[1] <= 0:
            dead.append(pname)
            continue
        sid = scenario_id(pname)
        if sid in taken:
            raise ScenarioError(f"path name {pname!r} becomes {sid!r} without whitespace, which another path has",
                                (*w, "name"), file=file)
        taken.add(sid)
        if speeds[0] > 0:
            arcs.append(Arc(sid, ends[0], ends[1], length, speeds[0], f"path {pname!r}"))
        if speeds[1] > 0:  # reverse: from the destination back to the source
            arcs.append(Arc(sid, ends[1], ends[0], length, speeds[1], f"path {pname!r} (reverse)"))
    if locked:
        warnings.append(f"left out {len(locked)} locked path(s): {some(locked)}")
    if dead:
        warnings.append(f"left out {len(dead)} path(s) with maxVelocity and maxReverseVelocity 0 (drivable in "
                        f"neither direction): {some(dead)}")
    return arcs


def _docks(root: ET.Element, points: dict[str, str], file: str, past: _ReadPast, warnings: list[str]) -> list[str]:
    """The node ids of the points linked to unlocked locations."""
    docks: list[str] = []
    closed: list[str] = []
    unlinked: list[str] = []
    for i, loc in enumerate(_children(root, "location")):
        w = ("location", i)
        lname = loc.get("name") or f"location.{i}"
        links = _children(loc, "link")
        for j, link in enumerate(links):
            _, ref = _attr(link, ("point",), (*w, "link", j), file, f"a link of location {lname!r} needs its point")
            if ref not in points:
                raise ScenarioError(f"location {lname!r} links to point {ref!r}, which the model does not have",
                                    (*w, "link", j, "point"), file=file)
        if _bool(loc, "locked", w, file):
            closed.append(lname)
            continue
        past.note("location", loc)
        if not links:
            unlinked.append(lname)
        docks += [points[link.get("point")] for link in links]
    if closed:
        warnings.append(f"left out {len(closed)} locked location(s): {some(closed)}")
    if unlinked:
        warnings.append(f"{len(unlinked)} location(s) link to no point and give no dock: {some(unlinked)}")
    return docks


def convert_opentcs(path: str | Path, *, name: str | None = None) -> Converted:
    """A scenario document from an openTCS plant model (XML, as saved by the Model Editor).

    Parameters
    ----------
    path : path
        The model file (``*.xml``).
    name : str, optional
        Scenario name; default the file's stem.

    Returns
    -------
    Converted
        The document (not yet validated as a scenario) and the warnings.

    Raises
    ------
    ScenarioError
        Bad input, naming the file and the element (``path.3.destinationPoint``).
    """
    file = str(path)
    root = _root(path)
    warnings: list[str] = []
    version = root.get("version", "")
    if version and not re.fullmatch(r"(0\.0\.\d|[5-7]\.\d+\.\d+)", version):
        warnings.append(f"model version {version} is not one this reader follows (0.0.x, 6.0.0, 7.0.0); read as 7.0.0")
    past = _ReadPast()
    for child in root:
        if _tag(child) not in _MODEL_CHILDREN | {"vehicle", "block"}:
            past.add(f"{_tag(child)} elements")
    nodes, points, park = _points(root, file, past)
    arcs = _paths(root, points, file, past, warnings)
    docks = _docks(root, points, file, past, warnings)
    for tag, why in (("vehicle", "the fleet is set in simulation.fleet"),
                     ("block", "crossings hold one robot by default; set capacity instead")):
        n = len(_children(root, tag))
        if n:
            warnings.append(f"{n} {tag}(s) not modelled ({why})")
    if past.counts:
        warnings.append("read past (not modelled): " + ", ".join(f"{k} x{n}" for k, n in sorted(past.counts.items())))
    document = assemble(name or scenario_id(Path(file).stem) or "plant", nodes, arcs, docks, file=file,
                        where=("path",), docks_where=("location",), docks_what="the points linked to locations",
                        warnings=warnings, park=park)
    src = f"openTCS plant model {root.get('name', '')!r} (version {version or 'unknown'})"
    return Converted(document, warnings, src)
