"""Road networks from a CSV pair: ``nodes.csv`` and ``sections.csv``.

``nodes.csv`` has columns ``id, x, y`` (metres) and optional ``kind, capacity``;
``sections.csv`` has ``from, to`` and optional ``id, length, weight, weight_forward,
weight_backward, oneway, lanes, speed_limit, width, priority, single_lane`` (the keys of a
scenario's road section, DESIGN §2). Lines starting with ``#`` are comments.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import ScenarioError
from .graphml import EDGE_KEYS, NODE_KEYS, _edge, _node, unread

__all__ = ["network_from_csv", "read_csv_pair"]


def network_from_csv(nodes_csv: str | Path, sections_csv: str | Path) -> dict:
    """The ``network:`` mapping of a scenario from a nodes CSV and a sections CSV."""
    return read_csv_pair(nodes_csv, sections_csv)[0]


def read_csv_pair(nodes_csv: str | Path, sections_csv: str | Path) -> tuple[dict, list[str]]:
    """(the ``network:`` mapping, warnings: the columns not read) of a nodes CSV and a sections CSV."""
    import pandas as pd

    out = {}
    notes: list[str] = []
    for key, path, need in (("nodes", nodes_csv, ["id", "x", "y"]), ("edges", sections_csv, ["from", "to"])):
        try:
            df = pd.read_csv(path, dtype={"id": str, "from": str, "to": str}, comment="#")  # "# ..." rows: notes
        except FileNotFoundError:
            raise ScenarioError("no such file", file=str(path)) from None
        except Exception as exc:  # noqa: BLE001
            raise ScenarioError(f"not readable as CSV: {' '.join(str(exc).split())[:200]}", file=str(path)) from None
        missing = [c for c in need if c not in df.columns]
        if missing:
            other = ["from", "to"] if key == "nodes" else ["id", "x", "y"]
            swapped = all(c in df.columns for c in other)
            raise ScenarioError(f"missing column(s) {', '.join(missing)}"
                                + (" — it looks like the other file of the pair: give the nodes CSV first, then the "
                                   "sections CSV" if swapped else ""), file=str(path))
        out[key] = df.to_dict("records")
        known = ("id", *NODE_KEYS) if key == "nodes" else ("from", "to", *EDGE_KEYS)
        notes += unread(df.columns, known, "column(s)", Path(path).name)
    nodes = []
    for i, r in enumerate(out["nodes"]):
        try:
            nodes.append(_node(r["id"], r, str(nodes_csv), ("network", "nodes", i)))
        except ScenarioError as exc:
            exc.message += line_note(nodes_csv, i)
            raise
    edges = [_edge(r["from"], r["to"], r, False) for r in out["edges"]]
    return {"nodes": nodes, "edges": edges}, notes


def data_lines(path: str | Path) -> list[int]:
    """The file line (1-based) of each data row pandas reads from a CSV: the header is the first non-blank line,
    blank lines and ``#`` comment lines are skipped (pandas' ``skip_blank_lines``, ``comment="#"``)."""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = [k for k, text in enumerate(f, start=1) if text.strip() and not text.lstrip().startswith("#")]
    return lines[1:]


def line_note(path: str | Path, row: int) -> str:
    """`` (line N)``: where data row ``row`` (0-based, as pandas numbers them) stands in the file; "" past its end."""
    lines = data_lines(path)
    return f" (line {lines[row]})" if 0 <= row < len(lines) else ""
