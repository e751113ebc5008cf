"""The road network: docks, crossings and road sections over a networkx DiGraph.

A two-way road section is *one* section with two arcs (one per direction of travel), each
with its own weight ``l(e)`` (direction-dependent weights model crossing priority, §2 and
Fig. 2 of the paper). A oneway section has one arc. Shortest ways are computed by Dijkstra
or by the paper's "Ford" algorithm (Bellman-Ford); both hide used sections or visited nodes
through a weight function or a mask instead of copying the graph.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Collection, Iterable
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from .scenario import DirectedWeight, Scenario

if TYPE_CHECKING:
    import networkx as nx
    import scipy.sparse as sp

# networkx (the ``graph`` view, Dijkstra of ``shortest_way``) and scipy.sparse (``distances_to``)
# are imported where they are used: together ≈ 0.5 s of start-up that ``robotraffic loads`` on
# an edge-simple rule never needs.

__all__ = ["Section", "RoadNetwork", "ford_distances", "check_network"]


@dataclass(frozen=True)
class Section:
    """A road section between nodes ``u`` and ``v`` (node indices).

    Attributes
    ----------
    weight_forward, weight_backward : float
        Routing weight l(e) from u to v and from v to u (``backward`` is ``nan`` when oneway).
    length : float
        Metres.
    """

    id: str
    index: int
    u: int
    v: int
    length: float
    weight_forward: float
    weight_backward: float
    oneway: bool
    lanes: int
    speed_limit: float | None
    width: float | None
    priority: int
    single_lane: bool


class RoadNetwork:
    """Nodes and road sections of a scenario, as arrays and as a :class:`networkx.DiGraph`.

    Node order and section order are those of the scenario file; arcs are numbered section
    by section, forward (``from`` → ``to``) first, then backward.

    Parameters
    ----------
    scenario : Scenario
        A validated scenario.

    Attributes
    ----------
    tail, head : ndarray of int
        Arc end nodes.
    weight, length : ndarray of float
        Arc routing weight l(e) and length in metres.
    arc_section : ndarray of int
        Section index of each arc.
    arc_forward : ndarray of bool
        Whether the arc runs in the section's ``from`` → ``to`` direction.
    """

    def __init__(self, scenario: Scenario | str):
        from .scenario import as_scenario

        scenario = as_scenario(scenario, "RoadNetwork")
        net = scenario.network
        self.node_ids: list[str] = [n.id for n in net.nodes]
        self.index: dict[str, int] = {nid: i for i, nid in enumerate(self.node_ids)}
        self.kind: list[str] = [n.kind for n in net.nodes]
        self.capacity: list[int | None] = [n.effective_capacity for n in net.nodes]
        self.xy = np.array([[n.x, n.y] for n in net.nodes], dtype=float)
        sections: list[Section] = []
        tail, head, weight, length, arc_sec, fwd = [], [], [], [], [], []
        for k, e in enumerate(net.edges):
            u, v = self.index[e.from_], self.index[e.to]
            ln = e.length if e.length is not None else float(np.hypot(*(self.xy[u] - self.xy[v])))
            if isinstance(e.weight, DirectedWeight):
                wf, wb = e.weight.forward, e.weight.backward
            elif e.weight is not None:
                wf = wb = float(e.weight)
            else:
                wf = wb = ln
            if e.oneway:
                wb = math.nan
            sections.append(
                Section(
                    id=e.section_id, index=k, u=u, v=v, length=ln, weight_forward=wf,
                    weight_backward=wb, oneway=e.oneway, lanes=e.lanes, speed_limit=e.speed_limit,
                    width=e.width, priority=e.priority, single_lane=e.single_lane,
                )
            )
            tail.append(u); head.append(v); weight.append(wf); length.append(ln); arc_sec.append(k); fwd.append(True)
            if not e.oneway:
                tail.append(v); head.append(u); weight.append(wb); length.append(ln); arc_sec.append(k); fwd.append(False)
        self.sections = sections
        self.section_index = {s.id: s.index for s in sections}
        self.tail = np.array(tail, dtype=np.int64)
        self.head = np.array(head, dtype=np.int64)
        self.weight = np.array(weight, dtype=float)
        self.length = np.array(length, dtype=float)
        self.arc_section = np.array(arc_sec, dtype=np.int64)
        self.arc_forward = np.array(fwd, dtype=bool)
        self.arc_of: dict[tuple[int, int], int] = {
            (int(a), int(b)): i for i, (a, b) in enumerate(zip(self.tail, self.head))
        }
        n = len(self.node_ids)
        order = np.lexsort((self.arc_section, self.tail))
        self.out_arcs: list[np.ndarray] = [order[self.tail[order] == u] for u in range(n)]
        self.in_arcs: list[np.ndarray] = [np.flatnonzero(self.head == u) for u in range(n)]

    # ------------------------------------------------------------------ basic facts
    @property
    def n_nodes(self) -> int:
        return len(self.node_ids)

    @property
    def n_sections(self) -> int:
        return len(self.sections)

    @property
    def n_arcs(self) -> int:
        return len(self.tail)

    def docks(self) -> list[str]:
        return [nid for nid, k in zip(self.node_ids, self.kind) if k == "dock"]

    @cached_property
    def graph(self) -> nx.DiGraph:
        """Directed graph on node ids; arc data: ``weight``, ``length``, ``section``, ``arc``."""
        import networkx as nx

        g = nx.DiGraph()
        for i, nid in enumerate(self.node_ids):
            g.add_node(nid, kind=self.kind[i], x=float(self.xy[i, 0]), y=float(self.xy[i, 1]))
        for a in range(self.n_arcs):
            g.add_edge(
                self.node_ids[self.tail[a]], self.node_ids[self.head[a]],
                weight=float(self.weight[a]), length=float(self.length[a]),
                section=self.sections[self.arc_section[a]].id, arc=a,
            )
        return g

    @cached_property
    def section_incidence(self) -> list[list[int]]:
        """Sections incident to each node."""
        inc: list[list[int]] = [[] for _ in range(self.n_nodes)]
        for s in self.sections:
            inc[s.u].append(s.index)
            inc[s.v].append(s.index)
        return inc

    # ------------------------------------------------------------------ shortest ways
    def _weight_fn(self, avoid_sections: Collection[str], avoid_nodes: Collection[str]):
        def w(u: str, v: str, d: dict) -> float | None:
            if d["section"] in avoid_sections or v in avoid_nodes or u in avoid_nodes:
                return None
            return d["weight"]

        return w

    def shortest_way(
        self,
        source: str,
        target: str,
        *,
        method: str = "dijkstra",
        avoid_sections: Collection[str] = (),
        avoid_nodes: Collection[str] = (),
    ) -> tuple[float, list[str]]:
        """Shortest way from ``source`` to ``target`` by weight l(e).

        Parameters
        ----------
        method : {"dijkstra", "ford"}
            Dijkstra (networkx) or the paper's Ford algorithm (Bellman-Ford, every arc
            relaxed in numbered order, at most |V| rounds).
        avoid_sections : ids of road sections not to use (both directions)
        avoid_nodes : ids of nodes not to enter (the source and target excepted)

        Returns
        -------
        (distance, path)
            ``(inf, [])`` when the target cannot be reached.
        """
        avoid_nodes = set(avoid_nodes) - {source, target}
        if method == "dijkstra":
            import networkx as nx

            try:
                d, path = nx.single_source_dijkstra(
                    self.graph, source, target, weight=self._weight_fn(set(avoid_sections), avoid_nodes)
                )
            except nx.NetworkXNoPath:
                return math.inf, []
            return float(d), list(path)
        if method == "ford":
            blocked = np.zeros(self.n_arcs, dtype=bool)
            secs = {self.section_index[s] for s in avoid_sections}
            nodes = {self.index[x] for x in avoid_nodes}
            for a in range(self.n_arcs):
                if int(self.arc_section[a]) in secs or int(self.tail[a]) in nodes or int(self.head[a]) in nodes:
                    blocked[a] = True
            dist, pred = ford_distances(self.tail, self.head, self.weight, self.index[source], self.n_nodes, blocked)
            t = self.index[target]
            if not math.isfinite(dist[t]):
                return math.inf, []
            path = [t]
            while path[-1] != self.index[source]:
                path.append(int(self.tail[pred[path[-1]]]))
            return float(dist[t]), [self.node_ids[i] for i in reversed(path)]
        raise ValueError(f"unknown shortest-way method {method!r}")

    @cached_property
    def _reverse_csr(self) -> sp.csr_matrix:
        # entry (head, tail) = weight: Dijkstra from t on it gives distances *to* t
        import scipy.sparse as sp

        return sp.csr_matrix(
            (self.weight, (self.head, self.tail)), shape=(self.n_nodes, self.n_nodes)
        )

    def distances_to(
        self, target: int, removed_sections: Iterable[int] = (), predecessors: bool = False
    ) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
        """Shortest-way distance from every node to node index ``target`` (inf if none).

        ``removed_sections`` (section indices) are hidden in both directions. With
        ``predecessors``, also return each node's next node on one shortest way (-1 at the
        target and where there is no way). Uses
        :func:`scipy.sparse.csgraph.dijkstra` on the reversed graph; removed arcs get weight
        inf, which the solver treats as absent.
        """
        import scipy.sparse as sp
        from scipy.sparse.csgraph import dijkstra as _cs_dijkstra

        removed = list(removed_sections)
        mat = self._reverse_csr
        if removed:
            w = self.weight.copy()
            w[np.isin(self.arc_section, removed)] = np.inf
            mat = sp.csr_matrix((w, (self.head, self.tail)), shape=mat.shape)
        if predecessors:
            dist, pred = _cs_dijkstra(mat, directed=True, indices=target, return_predecessors=True)
            return dist, np.where(pred < 0, -1, pred).astype(np.int64)
        return _cs_dijkstra(mat, directed=True, indices=target)

    def arc_path(self, nodes: list[str]) -> list[int]:
        """Arc indices along a node path."""
        return [self.arc_of[(self.index[a], self.index[b])] for a, b in zip(nodes, nodes[1:])]


def ford_distances(
    tail: np.ndarray,
    head: np.ndarray,
    weight: np.ndarray,
    source: int,
    n_nodes: int,
    blocked: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The paper's Ford algorithm: relax every arc, in numbered order, up to |V| times.

    ``d(s) = 0``, ``d(u≠s) = ∞`` (eq. 1); for an arc e from x to y, if d(y) > d(x) + l(e)
    then d(y) = d(x) + l(e) (eq. 2). Stops early when a round changes nothing.

    Returns
    -------
    dist : ndarray (n_nodes,)
    pred : ndarray (n_nodes,) of int
        The arc by which each node was last improved (-1 for none).
    """
    dist = np.full(n_nodes, math.inf)
    pred = np.full(n_nodes, -1, dtype=np.int64)
    dist[source] = 0.0
    arcs = [(int(t), int(h), float(w)) for t, h, w in zip(tail, head, weight)]
    for _ in range(n_nodes):
        changed = False
        for a, (x, y, w) in enumerate(arcs):
            if blocked is not None and blocked[a]:
                continue
            if dist[y] > dist[x] + w:
                dist[y] = dist[x] + w
                pred[y] = a
                changed = True
        if not changed:
            break
    return dist, pred


def dijkstra_distances(
    out_arcs: list[np.ndarray], head: np.ndarray, weight: np.ndarray, source: int, blocked: np.ndarray | None = None
) -> np.ndarray:
    """Plain heap Dijkstra over arc arrays (a small reference used by tests and benchmarks)."""
    dist = np.full(len(out_arcs), math.inf)
    dist[source] = 0.0
    heap = [(0.0, source)]
    while heap:
        d, u = heapq.heappop(heap)
        if d > dist[u]:
            continue
        for a in out_arcs[u]:
            if blocked is not None and blocked[a]:
                continue
            v = int(head[a])
            nd = d + float(weight[a])
            if nd < dist[v]:
                dist[v] = nd
                heapq.heappush(heap, (nd, v))
    return dist


def check_network(net, scenario, where: str) -> None:
    """Refuse a ``net`` that is not a :class:`RoadNetwork` or not ``scenario``'s (another scenario's network gave
    KeyErrors deep in the simulation, or loads of the wrong nodes): a TypeError / ValueError naming ``where``."""
    if not isinstance(net, RoadNetwork):
        raise TypeError(f"{where}: net must be a RoadNetwork, not {type(net).__name__}")
    ids = [n.id for n in scenario.network.nodes]
    if list(net.node_ids) != ids or net.n_sections != len(scenario.network.edges):
        raise ValueError(f"{where}: net is the RoadNetwork of another network ({net.n_nodes} nodes, {net.n_sections} "
                         f"sections; the scenario {scenario.name!r} has {len(ids)} and {len(scenario.network.edges)}): "
                         "pass RoadNetwork(scenario)")
