"""Generated scenario documents: grids of aisles for tests, benchmarks and studies."""

from __future__ import annotations

from typing import Any

__all__ = ["grid_document", "grid_node_id"]


def grid_node_id(row: int, col: int) -> str:
    """Id of the crossing at (row, col) of a generated grid: ``r{row}c{col}``."""
    return f"r{row}c{col}"


def grid_document(
    rows: int,
    cols: int,
    *,
    spacing: float = 10.0,
    docks: list[tuple[int, int]] | None = None,
    demand: list[tuple[tuple[int, int], tuple[int, int], float]] | None = None,
    name: str | None = None,
    **sections: Any,
) -> dict[str, Any]:
    """A scenario document (a plain dict) of a ``rows`` × ``cols`` grid of crossings.

    Parameters
    ----------
    spacing : float
        Metres between neighbouring crossings.
    docks : list of (row, col), optional
        Grid positions that are docks instead of crossings; default the two opposite
        corners (0, 0) and (rows-1, cols-1).
    demand : list of ((row, col), (row, col), share), optional
        Default: from the first dock to the last.
    **sections
        Extra keys put on every road section (``lanes``, ``speed_limit`` ...).

    Examples
    --------
    >>> doc = grid_document(3, 3)
    >>> len(doc["network"]["edges"])
    12
    """
    docks = docks if docks is not None else [(0, 0), (rows - 1, cols - 1)]
    dock_set = set(docks)
    nodes = [
        {
            "id": grid_node_id(r, c), "x": c * spacing, "y": r * spacing,
            "kind": "dock" if (r, c) in dock_set else "crossing",
        }
        for r in range(rows)
        for c in range(cols)
    ]
    edges = []
    for r in range(rows):
        for c in range(cols):
            if c + 1 < cols:
                edges.append({"from": grid_node_id(r, c), "to": grid_node_id(r, c + 1), **sections})
            if r + 1 < rows:
                edges.append({"from": grid_node_id(r, c), "to": grid_node_id(r + 1, c), **sections})
    if demand is None:
        demand = [(docks[0], docks[-1], 1.0)]
    return {
        "name": name or f"grid-{rows}x{cols}",
        "network": {"nodes": nodes, "edges": edges},
        "demand": [
            {"from": grid_node_id(*a), "to": grid_node_id(*b), "share": share} for a, b, share in demand
        ],
    }
