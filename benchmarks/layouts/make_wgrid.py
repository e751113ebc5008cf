"""Write a warehouse-like development layout (issue 11, one-lane grid in heavy traffic).

``python benchmarks/layouts/make_wgrid.py ROWS COLS DOCK_ROWS OUT`` writes a scenario of a ROWS × COLS
grid of one-lane two-way aisles 5 m apart (1.2 m wide, as scenarios/warehouse.yaml), crossings of
capacity 1, a west dock (x = −5 m) and an east dock (x = 5·COLS m) on each of the rows DOCK_ROWS
(comma-separated), demand every west dock → every east dock with share 1; speed 1 m/s, crossing
time 1 s, shortest-unless-occupied routing, avoid-deadlocks (the default) — the warehouse's
settings, on a grid small enough for the fixed point's exact enumeration.
"""

from __future__ import annotations

import sys

import yaml


def wgrid_document(rows: int, cols: int, dock_rows: list[int], spacing: float = 5.0) -> dict:
    """Scenario document of the warehouse-like grid (see the module docstring)."""
    nid = lambda r, c: f"r{r}c{c}"  # noqa: E731
    nodes = [{"id": nid(r, c), "x": c * spacing, "y": r * spacing} for r in range(rows) for c in range(cols)]
    edges = []
    for r in range(rows):
        for c in range(cols):
            if c + 1 < cols:
                edges.append({"from": nid(r, c), "to": nid(r, c + 1), "width": 1.2})
            if r + 1 < rows:
                edges.append({"from": nid(r, c), "to": nid(r + 1, c), "width": 1.2})
    west = [f"W{k + 1}" for k in range(len(dock_rows))]
    east = [f"E{k + 1}" for k in range(len(dock_rows))]
    for w, e, r in zip(west, east, dock_rows):
        nodes.append({"id": w, "x": -spacing, "y": r * spacing, "kind": "dock"})
        nodes.append({"id": e, "x": cols * spacing, "y": r * spacing, "kind": "dock"})
        edges.append({"from": w, "to": nid(r, 0), "width": 1.2})
        edges.append({"from": e, "to": nid(r, cols - 1), "width": 1.2})
    return {
        "name": f"wgrid{rows}x{cols}",
        "seed": 2026,
        "network": {"nodes": nodes, "edges": edges},
        "demand": [{"from": w, "to": e, "share": 1} for w in west for e in east],
        "loads": {"rule": "no-backtrack", "method": "exact"},
        "simulation": {"mode": "open", "duration": 3600, "warmup": 300, "arrival_rate": 0.1, "speed": 1.0,
                       "crossing_time": 1.0, "routing": "shortest-unless-occupied"},
    }


if __name__ == "__main__":
    rows, cols = int(sys.argv[1]), int(sys.argv[2])
    dock_rows = [int(x) for x in sys.argv[3].split(",")]
    with open(sys.argv[4], "w") as f:
        f.write(f"# generated: python benchmarks/layouts/make_wgrid.py {' '.join(sys.argv[1:])}\n")
        yaml.safe_dump(wgrid_document(rows, cols, dock_rows), f, sort_keys=False)
