"""Result records of the analytic loads ξ."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["ODLoads", "LoadsResult", "section_loads"]


@dataclass
class ODLoads:
    """Loads of the trips from one origin to one destination.

    Attributes
    ----------
    node_xi : ndarray (n_nodes,)
        ξ_u, probability that a trip visits node u (origin and destination: 1).
    node_visits : ndarray (n_nodes,)
        Expected number of visits per trip (the origin counts its start as one visit).
    arc_traversals : ndarray (n_arcs,)
        Expected traversals per trip of each arc (section direction); a probability
        under the simple rules.
    trips_enumerated : int or None
        Exact enumeration: complete trips with positive probability (merged states still
        count every distinct trip); Monte Carlo: sampled trips.
    states : int
        Exact: states (node, used set) expanded; Markov: transient chain states; Monte Carlo: steps.
    bound : float or None
        Exact enumeration: probability mass pruned by ``eps``, so ξ_eps ≤ ξ ≤ ξ_eps + bound.
    node_xi_se, node_visits_se, arc_traversals_se : ndarray or None
        Monte Carlo standard errors (σ/√N).
    note : str
        Why this method was used (``method: auto`` explains its choice here).
    """

    origin: str
    destination: str
    share: float
    rule: str
    method: str
    node_xi: np.ndarray
    node_visits: np.ndarray
    arc_traversals: np.ndarray
    trips_enumerated: int | None = None
    states: int = 0
    bound: float | None = None
    node_xi_se: np.ndarray | None = None
    node_visits_se: np.ndarray | None = None
    arc_traversals_se: np.ndarray | None = None
    note: str = ""


@dataclass
class LoadsResult:
    """Per-pair loads and their demand-weighted totals (Σ share · ξ)."""

    rule: str
    per_od: list[ODLoads]
    node_xi: np.ndarray
    node_visits: np.ndarray
    arc_traversals: np.ndarray
    seconds: float = 0.0
    notes: list[str] = field(default_factory=list)

    def edge_loads_frame(self, net, *, per_od: bool = False):
        """Section loads by section id as a pandas DataFrame, columns as ``edge_loads.csv``.

        ``arc_traversals`` (here and on each :class:`ODLoads` of ``per_od``) is indexed by the
        network's arcs (section directions, ``net.tail``/``net.head``); this sums them per road
        section: ``xi_forward`` in the section's ``from`` → ``to`` direction, ``xi_backward``
        against it, ``xi`` both (expected passes per trip).

        Parameters
        ----------
        net : RoadNetwork
            The network the loads were computed on.
        per_od : bool
            False: the demand-weighted totals (``edge_loads.csv``: edge, from, to, xi_forward,
            xi_backward, xi). True: one block per origin-destination pair with origin,
            destination and share first (``edge_loads_by_od.csv``).

        Returns
        -------
        pandas.DataFrame

        Examples
        --------
        >>> from robotraffic import RoadNetwork, analytic_loads, load_scenario
        >>> sc = load_scenario("scenarios/paper-two-docks.yaml")
        >>> net = RoadNetwork(sc)
        >>> df = analytic_loads(sc, net).edge_loads_frame(net)
        >>> df.columns.tolist()
        ['edge', 'from', 'to', 'xi_forward', 'xi_backward', 'xi']
        >>> df.set_index("edge").loc["A-l", ["xi_forward", "xi_backward"]].round(4).tolist()
        [0.4001, 0.0434]
        """
        import pandas as pd

        if getattr(net, "n_arcs", None) != len(self.arc_traversals):
            raise ValueError(f"edge_loads_frame(net): the loads are of a network of {len(self.arc_traversals)} section "
                             f"directions, not this one's {getattr(net, 'n_arcs', type(net).__name__)}: pass the "
                             "RoadNetwork they were computed on")

        def rows(trav, prefix=()):
            fwd, bwd = section_loads(net, trav)
            return [(*prefix, sec.id, net.node_ids[sec.u], net.node_ids[sec.v], fwd[sec.index], bwd[sec.index],
                     fwd[sec.index] + bwd[sec.index]) for sec in net.sections]

        cols = ["edge", "from", "to", "xi_forward", "xi_backward", "xi"]
        if not per_od:
            return pd.DataFrame(rows(self.arc_traversals), columns=cols)
        out = [r for od in self.per_od for r in rows(od.arc_traversals, (od.origin, od.destination, od.share))]
        return pd.DataFrame(out, columns=["origin", "destination", "share", *cols])

    def node_loads_frame(self, net, *, per_od: bool = False):
        """Node loads by node id as a pandas DataFrame, columns as ``node_loads.csv``: ``xi`` the probability that
        a trip visits the node, ``visits`` its expected visits per trip (``per_od=True``: one block per
        origin-destination pair, origin, destination and share first, as ``node_loads_by_od.csv``).

        Examples
        --------
        >>> from robotraffic import RoadNetwork, analytic_loads, load_scenario
        >>> sc = load_scenario("scenarios/paper-two-docks.yaml")
        >>> net = RoadNetwork(sc)
        >>> df = analytic_loads(sc, net).node_loads_frame(net)
        >>> df.columns.tolist()
        ['node', 'kind', 'xi', 'visits']
        """
        import pandas as pd

        if getattr(net, "n_nodes", None) != len(self.node_xi):
            raise ValueError(f"node_loads_frame(net): the loads are of a network of {len(self.node_xi)} nodes, not "
                             f"this one's {getattr(net, 'n_nodes', type(net).__name__)}: pass the RoadNetwork they "
                             "were computed on")
        ids = list(net.node_ids)
        if not per_od:
            return pd.DataFrame({"node": ids, "kind": list(net.kind), "xi": self.node_xi, "visits": self.node_visits})
        out = [(od.origin, od.destination, od.share, nid, float(x), float(v)) for od in self.per_od
               for nid, x, v in zip(ids, od.node_xi, od.node_visits)]
        return pd.DataFrame(out, columns=["origin", "destination", "share", "node", "xi", "visits"])

    @property
    def bound(self) -> float | None:
        """Largest pruned mass over the pairs (exact), or None where none was exact."""
        bounds = [od.bound for od in self.per_od if od.bound is not None]
        return max(bounds) if bounds else None


def section_loads(net, arc_traversals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per road section: expected traversals forward (``from``→``to``) and backward."""
    fwd = np.zeros(net.n_sections)
    bwd = np.zeros(net.n_sections)
    f = net.arc_forward
    np.add.at(fwd, net.arc_section[f], arc_traversals[f])
    np.add.at(bwd, net.arc_section[~f], arc_traversals[~f])
    return fwd, bwd
