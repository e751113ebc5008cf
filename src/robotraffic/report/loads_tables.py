"""The loads CSVs of DESIGN §5 as pure functions of a :class:`LoadsResult`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..loads import LoadsResult, section_loads
from ..network import RoadNetwork
from .csvio import write_columns, write_csv

__all__ = ["write_loads_csvs", "NODE_COLUMNS", "EDGE_COLUMNS", "META_COLUMNS"]

NODE_COLUMNS = ["node", "kind", "xi", "visits"]
NODE_OD_COLUMNS = ["origin", "destination", "share", "node", "xi", "visits"]
EDGE_COLUMNS = ["edge", "from", "to", "xi_forward", "xi_backward", "xi"]
EDGE_OD_COLUMNS = ["origin", "destination", "share", "edge", "from", "to", "xi_forward", "xi_backward", "xi"]
META_COLUMNS = ["origin", "destination", "rule", "method", "trips_enumerated", "states", "bound"]


def _edge_columns(net: RoadNetwork, trav: np.ndarray) -> list:
    """Columns edge, from, to, xi_forward, xi_backward, xi (one row per section, in section order)."""
    fwd, bwd = section_loads(net, trav)
    idx = np.array([sec.index for sec in net.sections], dtype=np.int64)
    ids = net.node_ids
    f, b = fwd[idx], bwd[idx]
    return [[sec.id for sec in net.sections], [ids[sec.u] for sec in net.sections],
            [ids[sec.v] for sec in net.sections], f, b, f + b]


def _stacked(parts: list[list]) -> list:
    """Columns of several tables one under the other."""
    return [np.concatenate(col) if isinstance(col[0], np.ndarray) else [v for p in col for v in p]
            for col in zip(*parts)]


def write_loads_csvs(folder: Path, net: RoadNetwork, res: LoadsResult) -> None:
    """``node_loads.csv``, ``node_loads_by_od.csv``, ``edge_loads.csv``, ``edge_loads_by_od.csv``, ``loads_meta.csv``.

    Built column by column (:func:`~robotraffic.report.csvio.write_columns`); the same bytes as
    writing one row tuple per node or section.
    """
    n, n_sec = net.n_nodes, net.n_sections
    ids = list(net.node_ids)
    write_columns(folder / "node_loads.csv", NODE_COLUMNS, [ids, list(net.kind), res.node_xi, res.node_visits])
    write_columns(
        folder / "node_loads_by_od.csv", NODE_OD_COLUMNS,
        _stacked([[[od.origin] * n, [od.destination] * n, [od.share] * n, ids, od.node_xi, od.node_visits]
                  for od in res.per_od]) if res.per_od else [[]] * len(NODE_OD_COLUMNS),
    )
    write_columns(folder / "edge_loads.csv", EDGE_COLUMNS, _edge_columns(net, res.arc_traversals))
    write_columns(
        folder / "edge_loads_by_od.csv", EDGE_OD_COLUMNS,
        _stacked([[[od.origin] * n_sec, [od.destination] * n_sec, [od.share] * n_sec,
                   *_edge_columns(net, od.arc_traversals)] for od in res.per_od])
        if res.per_od else [[]] * len(EDGE_OD_COLUMNS),
    )
    write_csv(
        folder / "loads_meta.csv", META_COLUMNS,
        (
            (od.origin, od.destination, od.rule, od.method, od.trips_enumerated, od.states, od.bound)
            for od in res.per_od
        ),
    )
