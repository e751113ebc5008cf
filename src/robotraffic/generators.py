"""Generated scenario documents: grids of aisles for tests, benchmarks and studies."""

from __future__ import annotations

import math
from typing import Any

__all__ = ["grid_document", "grid_node_id", "hall_document"]


def grid_node_id(row: int, col: int) -> str:
    """Id of the crossing at (row, col) of a generated grid: ``r{row}c{col}``."""
    return f"r{row}c{col}"


def _grid_edges(rows: int, cols: int, sections: dict[str, Any]) -> list[dict[str, Any]]:
    """Two-way sections between neighbouring crossings of a rows x cols grid, with extra keys."""
    edges: list[dict[str, Any]] = []
    for r in range(rows):
        for c in range(cols):
            if c + 1 < cols:
                edges.append({"from": grid_node_id(r, c), "to": grid_node_id(r, c + 1), **sections})
            if r + 1 < rows:
                edges.append({"from": grid_node_id(r, c), "to": grid_node_id(r + 1, c), **sections})
    return edges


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
    if isinstance(rows, bool) or isinstance(cols, bool) or not (isinstance(rows, int) and isinstance(cols, int)):
        raise TypeError(f"rows and cols must be whole numbers of crossings, got {rows!r} x {cols!r}")
    if rows < 1 or cols < 1 or rows * cols < 2:
        raise ValueError(f"a grid needs at least 1 x 2 crossings (two docks), got {rows} x {cols}")
    if not spacing > 0:
        raise ValueError(f"spacing must be a positive number of metres, got {spacing!r}")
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
    edges = _grid_edges(rows, cols, sections)
    if demand is None:
        demand = [(docks[0], docks[-1], 1.0)]
    return {
        "name": name or f"grid-{rows}x{cols}",
        "network": {"nodes": nodes, "edges": edges},
        "demand": [
            {"from": grid_node_id(*a), "to": grid_node_id(*b), "share": share} for a, b, share in demand
        ],
    }


def _border(rows: int, cols: int) -> list[tuple[int, int, float, float]]:
    """Border crossings of a grid, clockwise from (0, 0), with the outward unit direction."""
    out = [(0, c, 0.0, -1.0) for c in range(cols - 1)]
    out += [(r, cols - 1, 1.0, 0.0) for r in range(rows - 1)]
    out += [(rows - 1, c, 0.0, 1.0) for c in range(cols - 1, 0, -1)]
    out += [(r, 0, -1.0, 0.0) for r in range(rows - 1, 0, -1)]
    return out


def hall_document(
    rows: int,
    cols: int,
    *,
    spacing: float = 5.0,
    spur_docks: int = 8,
    spur_length: float = 3.0,
    robots: int = 20,
    duration: float = 3600.0,
    seed: int = 0,
    crossing_capacity: int = 1,
    name: str | None = None,
    **sections: Any,
) -> dict[str, Any]:
    """A fleet scenario document (a plain dict): a hall of aisles with docks on dead-end spurs.

    A ``rows`` × ``cols`` grid of crossings (ids :func:`grid_node_id`) and ``spur_docks``
    docks ``dock0``, ``dock1``, ... each at the end of a short spur: one two-way section of
    ``spur_length`` metres pointing out of the hall from a border crossing. The docks'
    crossings are spread evenly around the border (clockwise from (0, 0), half a step in,
    so corners are avoided when there is room). Demand: every ordered pair of docks, equal
    shares. The ``simulation`` block runs ``robots`` robots in fleet mode with a backlog
    (a task is always waiting), dwell 10 s, crossing time 1 s, speed 1 m/s and
    shortest-unless-occupied routing.

    Parameters
    ----------
    rows, cols : int
        Crossings per column and per row; at least 2 each.
    spacing : float
        Metres between neighbouring crossings.
    spur_docks : int
        Number of docks, at most the number of border crossings, 2(rows-1) + 2(cols-1).
    spur_length : float
        Metres from a dock to its border crossing.
    robots : int
        Fleet size.
    duration : float
        Simulated seconds.
    seed : int
        Master seed of the scenario.
    crossing_capacity : int
        Robots at once on every crossing.
    name : str, optional
        Default ``hall-{rows}x{cols}``.
    **sections
        Extra keys put on every aisle section between crossings (``lanes``, ``speed_limit`` ...);
        the spurs stay plain two-way sections.

    Examples
    --------
    >>> doc = hall_document(3, 4, spur_docks=4, robots=6)
    >>> len(doc["network"]["nodes"]), len(doc["network"]["edges"]), len(doc["demand"])
    (16, 21, 12)
    >>> [e for e in doc["network"]["edges"] if e["to"] == "dock0"]
    [{'from': 'r0c1', 'to': 'dock0', 'length': 3.0}]
    >>> doc["simulation"]["fleet"]
    {'robots': 6, 'backlog': True}
    >>> from robotraffic.scenario import parse_scenario
    >>> parse_scenario(doc).simulation.mode
    'fleet'
    """
    if rows < 2 or cols < 2:
        raise ValueError(f"a hall needs at least 2 x 2 crossings, got {rows} x {cols}")
    border = _border(rows, cols)
    if not 1 <= spur_docks <= len(border):
        raise ValueError(f"spur_docks must be between 1 and {len(border)} (border crossings), got {spur_docks}")
    nodes: list[dict[str, Any]] = [
        {"id": grid_node_id(r, c), "x": c * spacing, "y": r * spacing, "kind": "crossing",
         "capacity": crossing_capacity}
        for r in range(rows)
        for c in range(cols)
    ]
    edges = _grid_edges(rows, cols, sections)
    docks = []
    step = len(border) / spur_docks
    for k in range(spur_docks):
        r, c, dx, dy = border[math.floor((k + 0.5) * step)]
        dock = f"dock{k}"
        docks.append(dock)
        nodes.append({"id": dock, "x": c * spacing + dx * spur_length, "y": r * spacing + dy * spur_length,
                      "kind": "dock"})
        edges.append({"from": grid_node_id(r, c), "to": dock, "length": float(spur_length)})
    share = 1.0 / (spur_docks * (spur_docks - 1)) if spur_docks > 1 else 1.0
    return {
        "name": name or f"hall-{rows}x{cols}",
        "seed": seed,
        "network": {"nodes": nodes, "edges": edges},
        "demand": [{"from": a, "to": b, "share": share} for a in docks for b in docks if a != b],
        "simulation": {
            "mode": "fleet",
            "duration": float(duration),
            "fleet": {"robots": robots, "backlog": True},
            "speed": 1.0,
            "crossing_time": 1.0,
            "dwell": 10.0,
            "routing": "shortest-unless-occupied",
        },
    }
