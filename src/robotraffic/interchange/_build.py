"""Shared assembly of a scenario document from a layout read out of a fleet-manager format.

Fleet managers (VDA LIF, openTCS) describe a layout as points and *directed* connections
(arcs). robotraffic's road section is either oneway (one arc) or two-way (both arcs, one
resource pair, "used in both directions" under the choice rules of DESIGN §3). The readers
turn their file into :class:`Arc` records; :func:`assemble` pairs opposing arcs into
two-way sections, drops what a scenario cannot hold (with a warning) and writes the
scenario document.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import ScenarioError

MAX_LAYOUT_BYTES = 20 * 1024 * 1024
"""Layout files larger than this are refused (20 MiB, like scenario files)."""

ZERO_LENGTH = 0.001
"""Metres given to a connection between two points at the same position (a scenario needs a length > 0)."""


@dataclass(frozen=True)
class Arc:
    """One drivable direction between two nodes, as the source file gives it.

    Attributes
    ----------
    id : str
        Section id to use when this arc opens a section.
    u, v : str
        Node ids: drivable from ``u`` to ``v``.
    length : float or None
        Metres; ``None``: the straight distance between the nodes.
    speed : float or None
        Maximum speed in m/s; ``None``: no limit.
    label : str
        How the source names the element, for warnings (``"edge 'E1'"``).
    """

    id: str
    u: str
    v: str
    length: float | None
    speed: float | None
    label: str


@dataclass
class Converted:
    """A scenario document converted from a layout file.

    Attributes
    ----------
    document : dict
        The scenario document (``name``, ``network``, maybe ``demand`` and ``simulation``).
    warnings : list of str
        One line each: what was left out or changed on the way.
    source : str
        One line naming the file, its format and the choices made (layout, vehicle type).
    """

    document: dict
    warnings: list[str] = field(default_factory=list)
    source: str = ""



ROUNDING = 1e-3
"""Metres by which a connection's length may fall short of the straight distance between its points before it is
called a unit slip: openTCS stores whole millimetres, so a diagonal path is up to half a millimetre short. Within
it the straight distance is taken without a word."""

def scenario_id(text: str) -> str:
    """A scenario id (no whitespace) from a name in a layout file.

    openTCS names paths ``"Point-0001 --- Point-0002"``; the spaces around ``---`` go, other
    runs of whitespace become ``_``.

    >>> scenario_id("Point-0001 --- Point-0002"), scenario_id("rack 12")
    ('Point-0001---Point-0002', 'rack_12')
    """
    out = "_".join(re.sub(r"\s*---\s*", "---", text.strip()).split())
    return out.replace("/", "_").replace("\\", "_").lstrip(".")  # a name is also a folder name (reports/<name>/)


def id_clash(kind: str, given: str, becomes: str, other: str) -> str:
    """The words for two ids that are the same once whitespace is replaced (``scenario_id``): ``given``
    becomes ``becomes``, which ``other`` (given earlier) already became."""
    if given == becomes:
        return f"{kind} id {given!r} is what {kind} {other!r} becomes without whitespace; rename one of them"
    if other == becomes:
        return f"{kind} id {given!r} becomes {becomes!r} without whitespace, which another {kind} is called"
    return f"{kind} id {given!r} becomes {becomes!r} without whitespace, as {kind} {other!r} does; rename one of them"


def some(items: Sequence[str], n: int = 5) -> str:
    """The first ``n`` items joined by commas, with ``...`` when there are more."""
    return ", ".join(items[:n]) + (f", ... ({len(items)} in all)" if len(items) > n else "")


def not_in_layout(scenario, fmt: str) -> list[str]:
    """The warnings of an export for what is part of a scenario but not of a layout file: the demand
    (reading the file back gives every ordered pair of docks equal shares), obstacles and landmarks."""
    out = []
    if scenario.demand:
        out.append(f"the demand ({len(scenario.demand)} pair(s)) is not part of a layout; reading the file back "
                   "gives every ordered pair of docks equal shares")
    for what, items in (("obstacles", scenario.network.obstacles), ("landmarks", scenario.network.landmarks)):
        if items:
            out.append(f"{len(items)} {what} are not part of a {fmt} layout and are left out")
    return out


def read_bytes(path: str | Path) -> bytes:
    """The file's bytes; a missing, unreadable or oversized file is bad input."""
    file = str(path)
    try:
        size = Path(path).stat().st_size
        if size > MAX_LAYOUT_BYTES:
            raise ScenarioError(f"file is {size / 2**20:.0f} MiB, more than the {MAX_LAYOUT_BYTES // 2**20} MiB "
                                "a layout file may have", file=file)
        return Path(path).read_bytes()
    except FileNotFoundError:
        raise ScenarioError("no such file", file=file) from None
    except IsADirectoryError:
        raise ScenarioError("is a folder, not a layout file", file=file) from None
    except OSError as exc:
        raise ScenarioError(f"cannot read: {exc.strerror or exc}", file=file) from None


def number(value: Any, where: tuple, file: str, what: str, *, positive: bool = False, text: bool = True) -> float:
    """A finite number (a JSON number, or numeric text where ``text``: XML attributes are text); anything else
    is bad input at ``where`` ("missing" when absent)."""
    if value is None:
        raise ScenarioError(f"missing ({what})", where, file=file)
    if isinstance(value, bool):
        ok = False
    elif isinstance(value, (int, float)):
        ok = True
    elif isinstance(value, str) and text:
        try:
            value = float(value)
            ok = True
        except ValueError:
            ok = False
    else:
        ok = False
    if ok:
        value = float(value)
        ok = math.isfinite(value) and (value > 0 or not positive)
    if not ok:
        need = "a positive number" if positive else "a number"
        raise ScenarioError(f"must be {need} ({what}), not {value!r}", where, file=file)
    return value


def _reachable_pairs(docks: list[str], arcs: Iterable[tuple[str, str]]) -> list[tuple[str, str]]:
    adj: dict[str, list[str]] = {}
    for u, v in arcs:
        adj.setdefault(u, []).append(v)
    out = []
    for a in docks:
        seen = {a}
        stack = [a]
        while stack:
            for w in adj.get(stack.pop(), ()):
                if w not in seen:
                    seen.add(w)
                    stack.append(w)
        out += [(a, b) for b in docks if b != a and b in seen]
    return out


def assemble(
    name: str,
    nodes: list[dict],
    arcs: list[Arc],
    docks: list[str],
    *,
    file: str,
    where: tuple,
    docks_where: tuple,
    docks_what: str,
    warnings: list[str],
    park: Sequence[str] = (),
) -> dict:
    """The scenario document of a layout: nodes, arcs paired into sections, docks, demand.

    Parameters
    ----------
    name : str
        Scenario name.
    nodes : list of dict
        ``{"id", "x", "y"}`` in metres, in file order.
    arcs : list of Arc
        Drivable directions in file order. An arc u→v followed (anywhere later) by an arc v→u
        becomes one two-way section with the first arc's id; a second arc u→v is dropped
        (a scenario has one section per direction between two nodes).
    docks : list of str
        Node ids that become docks (``kind: dock``), in order; at least two.
    where : tuple
        Field path of the layout in the file, for the error when no road section is left.
    docks_where, docks_what : tuple, str
        Field path and wording for the error when there are fewer than two docks.
    warnings : list of str
        Appended to.
    park : sequence of str
        Node ids where robots park: ``simulation.fleet.start`` (used in fleet mode).

    Notes
    -----
    A two-way section takes the lower speed limit of its two arcs when they differ (a
    section has one limit) and, when their lengths differ, the first arc's length with the
    directed weights ``{forward: l_uv, backward: l_vu}``, so routing (and every ξ) sees each
    direction's own length. Without an explicit demand every ordered pair of docks has an
    equal share (the scenario default); when some dock cannot be reached from another, the
    document lists the reachable pairs instead.
    """
    pos = {n["id"]: (n["x"], n["y"]) for n in nodes}
    dock_set = set(docks)
    docks = list(dict.fromkeys(docks))
    if len(docks) < 2:
        raise ScenarioError(f"{len(docks)} dock(s): robotraffic needs at least two docks (from {docks_what}) for "
                            "its trips", docks_where, file=file)
    sections: list[dict] = []
    by_arc: dict[tuple[str, str], int] = {}
    open_: dict[tuple[str, str], int] = {}
    first_arc: dict[int, Arc] = {}
    dups: list[str] = []
    loops: list[str] = []
    speed_diff: list[str] = []
    zero: list[str] = []
    short: list[str] = []
    for a in arcs:
        if a.u == a.v:
            loops.append(a.label)
            continue
        if (a.u, a.v) in by_arc:
            dups.append(f"{a.label} (kept {first_arc[by_arc[(a.u, a.v)]].label})")
            continue
        straight = math.dist(pos[a.u], pos[a.v])
        length = a.length
        if length is not None and length < straight - ROUNDING:  # no way between two points is shorter
            short.append(f"{a.label} {length:g} m < {straight:g} m")
            length = None
        elif length is not None and length < straight:  # a length rounded to whole millimetres (openTCS)
            length = straight
        if length is None and straight <= 0:
            length = ZERO_LENGTH
            zero.append(a.label)
        k = open_.pop((a.v, a.u), None)
        if k is not None:  # the opposing arc of a oneway section: the section becomes two-way
            s, f = sections[k], first_arc[k]
            del s["oneway"]
            by_arc[(a.u, a.v)] = k
            if a.speed != f.speed:
                lim = min(x for x in (a.speed, f.speed) if x is not None)
                speed_diff.append(f"{f.label} {_speed(f.speed)} / {a.label} {_speed(a.speed)} -> {lim:g} m/s")
                s["speed_limit"] = lim
            lf = s.get("length", straight)
            lb = length if length is not None else straight
            if not math.isclose(lf, lb, rel_tol=1e-9, abs_tol=1e-12):
                s["length"] = lf
                s["weight"] = {"forward": lf, "backward": lb}
            continue
        s = {"id": a.id, "from": a.u, "to": a.v}
        if length is not None:
            s["length"] = length
        if a.speed is not None:
            s["speed_limit"] = a.speed
        s["oneway"] = True
        by_arc[(a.u, a.v)] = open_[(a.u, a.v)] = len(sections)
        first_arc[len(sections)] = a
        sections.append(s)
    if loops:
        warnings.append(f"left out {len(loops)} connection(s) from a node to itself: {some(loops)}")
    if dups:
        warnings.append(f"left out {len(dups)} second connection(s) in the same direction between the same two "
                        f"nodes (a scenario has one road section per direction; give lanes instead): {some(dups)}")
    if speed_diff:
        warnings.append(f"{len(speed_diff)} two-way section(s) whose directions have different maximum speeds take "
                        f"the lower one as speed_limit: {some(speed_diff, 3)}")
    if short:
        warnings.append(f"{len(short)} connection(s) give a length shorter than the straight distance between their "
                        f"points (a unit slip?); the straight distance is used: {some(short, 3)}")
    if zero:
        warnings.append(f"{len(zero)} connection(s) join two nodes at the same position; given length "
                        f"{ZERO_LENGTH:g} m: {some(zero)}")
    if not sections:
        raise ScenarioError("no drivable connection left to make a road section of", where, file=file)
    doc: dict[str, Any] = {
        "name": name,
        "network": {
            "nodes": [{**n, **({"kind": "dock"} if n["id"] in dock_set else {})} for n in nodes],
            "edges": sections,
        },
    }
    pairs = _reachable_pairs(docks, by_arc)
    if len(pairs) < len(docks) * (len(docks) - 1):
        if not pairs:
            raise ScenarioError(f"no dock can be reached from another along the drivable connections (docks: "
                                f"{some(docks)})", docks_where, file=file)
        warnings.append(f"{len(docks) * (len(docks) - 1) - len(pairs)} of {len(docks) * (len(docks) - 1)} ordered dock "
                        "pairs cannot be reached along the drivable connections; the demand lists the "
                        f"{len(pairs)} reachable pairs, equal shares")
        doc["demand"] = [{"from": a, "to": b, "share": 1.0} for a, b in pairs]
    if park:
        doc["simulation"] = {"fleet": {"start": list(dict.fromkeys(park))}}
    return doc


def _speed(v: float | None) -> str:
    return "unlimited" if v is None else f"{v:g} m/s"
