"""The loads CSVs of DESIGN §5 as pure functions of a :class:`LoadsResult`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..loads import LoadsResult, section_loads
from ..network import RoadNetwork
from .csvio import write_csv

__all__ = ["write_loads_csvs", "NODE_COLUMNS", "EDGE_COLUMNS", "META_COLUMNS"]

NODE_COLUMNS = ["node", "kind", "xi", "visits"]
NODE_OD_COLUMNS = ["origin", "destination", "share", "node", "xi", "visits"]
EDGE_COLUMNS = ["edge", "from", "to", "xi_forward", "xi_backward", "xi"]
EDGE_OD_COLUMNS = ["origin", "destination", "share", "edge", "from", "to", "xi_forward", "xi_backward", "xi"]
META_COLUMNS = ["origin", "destination", "rule", "method", "trips_enumerated", "states", "bound"]


def _edge_rows(net: RoadNetwork, trav: np.ndarray, prefix: tuple = ()):
    fwd, bwd = section_loads(net, trav)
    for sec in net.sections:
        yield (
            *prefix, sec.id, net.node_ids[sec.u], net.node_ids[sec.v],
            fwd[sec.index], bwd[sec.index], fwd[sec.index] + bwd[sec.index],
        )


def write_loads_csvs(folder: Path, net: RoadNetwork, res: LoadsResult) -> None:
    """``node_loads.csv``, ``node_loads_by_od.csv``, ``edge_loads.csv``, ``edge_loads_by_od.csv``, ``loads_meta.csv``."""
    write_csv(
        folder / "node_loads.csv", NODE_COLUMNS,
        ((nid, net.kind[i], res.node_xi[i], res.node_visits[i]) for i, nid in enumerate(net.node_ids)),
    )
    write_csv(
        folder / "node_loads_by_od.csv", NODE_OD_COLUMNS,
        (
            (od.origin, od.destination, od.share, nid, od.node_xi[i], od.node_visits[i])
            for od in res.per_od
            for i, nid in enumerate(net.node_ids)
        ),
    )
    write_csv(folder / "edge_loads.csv", EDGE_COLUMNS, _edge_rows(net, res.arc_traversals))
    write_csv(
        folder / "edge_loads_by_od.csv", EDGE_OD_COLUMNS,
        (row for od in res.per_od for row in _edge_rows(net, od.arc_traversals, (od.origin, od.destination, od.share))),
    )
    write_csv(
        folder / "loads_meta.csv", META_COLUMNS,
        (
            (od.origin, od.destination, od.rule, od.method, od.trips_enumerated, od.states, od.bound)
            for od in res.per_od
        ),
    )
