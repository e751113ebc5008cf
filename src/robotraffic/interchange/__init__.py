"""Layouts in and out, one module per format (DESIGN §1).

- :mod:`.graphml` — GraphML import and export (every report's ``network.graphml``)
- :mod:`.csvpair` — a nodes CSV and a sections CSV
- :mod:`.lif` — VDA LIF (Layout Interchange Format) import and export
- :mod:`.opentcs` — openTCS plant models (XML) import

:func:`convert_layout` reads any of them into a validated scenario document; the command
line's ``robotraffic convert`` and ``robotraffic export`` are thin wrappers. The mapping
tables are in docs/interchange.md.
"""

from __future__ import annotations

from pathlib import Path

from importlib import import_module
from typing import TYPE_CHECKING

from ..errors import ScenarioError

if TYPE_CHECKING:
    from ._build import Converted

_LAZY = {"Converted": "._build", "network_from_csv": ".csvpair", "export_graphml": ".graphml",
         "network_from_graphml": ".graphml", "convert_lif": ".lif", "lif_document": ".lif",
         "convert_opentcs": ".opentcs"}
"""Names re-exported from the format modules, imported on first use (every report writes
network.graphml; the LIF and openTCS readers load only when a command converts)."""


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

__all__ = [
    "FORMATS", "Converted", "convert_layout", "guess_format", "network_from_graphml", "network_from_csv",
    "export_graphml", "convert_lif", "lif_document", "convert_opentcs",
]

FORMATS = ("graphml", "csv", "lif", "opentcs")
"""Layout formats ``convert_layout`` reads."""


def guess_format(path: str | Path) -> str | None:
    """The format of a layout file from its name; ``.xml`` is GraphML when it says so, else openTCS.

    >>> guess_format("hall.graphml"), guess_format("nodes.csv"), guess_format("plant.lif.json")
    ('graphml', 'csv', 'lif')
    """
    suffix = Path(path).suffix.lower()
    if suffix in (".graphml", ".csv"):
        return suffix[1:]
    if suffix in (".json", ".lif"):
        return "lif"
    if suffix == ".xml":
        try:
            with open(path, "rb") as fh:
                head = fh.read(4096)
        except OSError:
            return None
        return "graphml" if b"<graphml" in head else "opentcs"
    return None


def convert_layout(source: str | Path, fmt: str | None = None, *, sections: str | Path | None = None,
                   layout: str | None = None, vehicle_type: str | None = None,
                   name: str | None = None) -> Converted:
    """A validated scenario document from a layout file.

    Parameters
    ----------
    source : path
        The layout: GraphML, a nodes CSV (with ``sections``), a LIF JSON file or an openTCS model.
    fmt : {"graphml", "csv", "lif", "opentcs"}, optional
        Default: :func:`guess_format`.
    sections : path, optional
        The sections CSV of the CSV pair.
    layout, vehicle_type : str, optional
        LIF only: which layout and vehicle type.
    name : str, optional
        Scenario name; default a LIF layout's ``layoutName``, else the file's stem.

    Raises
    ------
    ScenarioError
        Bad input (the file, the field, what is wrong); also when the converted document is
        not a scenario ``robotraffic check`` accepts.
    """
    from ..scenario import parse_scenario
    from ._build import Converted, scenario_id
    from .csvpair import read_csv_pair
    from .graphml import read_graphml
    from .lif import convert_lif
    from .opentcs import convert_opentcs

    file = str(source)
    fmt = fmt or guess_format(source) or ("csv" if sections is not None else None)
    if fmt is None:
        raise ScenarioError("cannot tell the format from the file name; give --from graphml, csv, lif or opentcs",
                            ("--from",), file=file)
    if fmt not in FORMATS:
        raise ScenarioError(f"use graphml, csv, lif or opentcs, not {fmt!r}", ("--from",), file=file)
    for opt, value in (("--layout", layout), ("--vehicle-type", vehicle_type)):
        if value is not None and fmt != "lif":
            raise ScenarioError(f"only for --from lif (this is {fmt})", (opt,), file=file)
    if sections is not None and fmt != "csv":
        raise ScenarioError(f"a second file (SECTIONS) is only for --from csv (this is {fmt})", file=file)
    base = Path(file).name
    for suffix in (Path(file).suffix, ".lif"):  # hall.lif.json -> hall (a double suffix names the format)
        if suffix and base.lower().endswith(suffix.lower()) and len(base) > len(suffix):
            base = base[: -len(suffix)]
    stem = name or scenario_id(base) or "layout"
    unread: list[str] = []  # what a GraphML or CSV import did not read: a misspelt key may be an error's cause
    rows: dict = {}  # the CSV pair: the file of each list of the document
    if fmt == "lif":
        conv = convert_lif(source, layout=layout, vehicle_type=vehicle_type, name=name, default_name=stem)
    elif fmt == "opentcs":
        conv = convert_opentcs(source, name=stem)
    elif fmt == "graphml":
        network, own, unread = read_graphml(source)
        conv = Converted({"name": name or (scenario_id(own) if own else "") or stem, "network": network}, unread,
                         "GraphML")
    else:
        if not Path(source).exists():
            raise ScenarioError("no such file", file=str(source))
        if sections is None:
            raise ScenarioError("the CSV pair needs the sections CSV as a second file: convert nodes.csv "
                                "sections.csv", file=file)
        network, unread = read_csv_pair(source, sections)
        conv = Converted({"name": stem, "network": network}, unread, f"CSV pair (sections: {sections})")
        rows = {"nodes": source, "edges": sections}
    try:
        parse_scenario(conv.document, file=file)  # what check would refuse is bad input, named by field
    except ScenarioError as exc:
        path = exc.path
        if len(path) >= 3 and path[0] == "network" and path[1] in rows and isinstance(path[2], int):
            from .csvpair import line_note  # a row of either CSV: name that file and its line

            exc.file = str(rows[path[1]])
            exc.message += line_note(rows[path[1]], path[2])
        if unread:
            exc.message += "; note: " + "; ".join(unread)
        raise
    return conv
