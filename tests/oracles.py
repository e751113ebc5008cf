"""Independent reference implementations, written apart from the engine.

They share nothing with ``robotraffic.loads``: graphs are plain networkx objects built here
from the scenario document, shortest ways are networkx Dijkstra on restricted views, trips
are enumerated one by one by depth-first search, and the memoryless chains are solved with
dense numpy linear algebra, one absorbing problem per node.
"""

from __future__ import annotations

import math
from typing import Any

import networkx as nx
import numpy as np


def build_graph(doc: dict[str, Any]) -> nx.DiGraph:
    """DiGraph with arc attributes ``w`` (weight) and ``sec`` (section id) from a scenario document."""
    g = nx.DiGraph()
    pos = {}
    for n in doc["network"]["nodes"]:
        g.add_node(str(n["id"]))
        pos[str(n["id"])] = (n["x"], n["y"])
    for e in doc["network"]["edges"]:
        a, b = str(e["from"]), str(e["to"])
        sec = e.get("id") or f"{a}-{b}"
        length = e.get("length")
        if length is None:
            length = math.dist(pos[a], pos[b])
        w = e.get("weight", length)
        if isinstance(w, dict):
            wf, wb = w["forward"], w["backward"]
        else:
            wf = wb = w
        g.add_edge(a, b, w=float(wf), sec=sec)
        if not e.get("oneway", False):
            g.add_edge(b, a, w=float(wb), sec=sec)
    return g


def _ssw(g: nx.DiGraph, x: str, t: str, removed_secs: set[str], removed_nodes: set[str]) -> float:
    if x == t:
        return 0.0
    view = nx.subgraph_view(
        g,
        filter_node=lambda v: v not in removed_nodes or v in (x, t),
        filter_edge=lambda a, b: g[a][b]["sec"] not in removed_secs,
    )
    try:
        return nx.dijkstra_path_length(view, x, t, weight="w")
    except nx.NetworkXNoPath:
        return math.inf


def choice(g, u, t, used_secs, visited, rule):
    """[(next node, section, probability)] at u by the paper's rule."""
    out = []
    for x in sorted(g.successors(u)):
        sec = g[u][x]["sec"]
        if rule in ("edge-simple", "node-simple") and sec in used_secs:
            continue
        if rule == "node-simple" and x in visited:
            continue
        if rule == "no-backtrack" and sec in used_secs:  # used_secs = {last section}
            continue
        rem_s = set(used_secs) | {sec}
        rem_n = set(visited) if rule == "node-simple" else set()
        d = g[u][x]["w"] + _ssw(g, x, t, rem_s, rem_n)
        if math.isfinite(d):
            out.append((x, sec, 1.0 / d))
    tot = sum(v for _, _, v in out)
    return [(x, sec, v / tot) for x, sec, v in out]


def brute_force_simple(doc, s, t, rule="edge-simple"):
    """Enumerate every trip of a simple rule by DFS; returns (xi, visits, arc_trav, n_trips).

    xi/visits are dicts node -> value; arc_trav dict (a, b) -> expected traversals.
    """
    g = build_graph(doc)
    xi = {v: 0.0 for v in g}
    visits = {v: 0.0 for v in g}
    trav = {(a, b): 0.0 for a, b in g.edges}
    trips = 0

    def dfs(u, used, visited, path, prob):
        nonlocal trips
        if u == t:
            trips += 1
            for v in set(path):
                xi[v] += prob
            for v in path:
                visits[v] += prob
            for a, b in zip(path, path[1:]):
                trav[(a, b)] += prob
            return
        for x, sec, p in choice(g, u, t, used, visited, rule):
            dfs(x, used | {sec}, visited | {x}, path + [x], prob * p)

    dfs(s, frozenset(), frozenset({s}), [s], 1.0)
    return xi, visits, trav, trips


def dense_chain(doc, s, t, rule):
    """Memoryless rules solved densely: (xi, visits, arc_trav).

    States: nodes (unrestricted) or (arrival arc) plus a start state (no-backtrack).
    Visit probability of node v: absorption probability in the chain where every state at
    v absorbs, one dense solve per node.
    """
    g = build_graph(doc)
    if rule == "unrestricted":
        states = list(g.nodes)
        node_of = {v: v for v in states}
        start = s

        def moves(st):
            return [(x, x, (st, x), p) for x, sec, p in choice(g, st, t, set(), set(), rule)]
    else:
        states = ["START"] + [(a, b) for a, b in g.edges]
        node_of = {st: (s if st == "START" else st[1]) for st in states}
        start = "START"

        def moves(st):
            u = s if st == "START" else st[1]
            last = set() if st == "START" else {g[st[0]][st[1]]["sec"]}
            return [((u, x), x, (u, x), p) for x, sec, p in choice(g, u, t, last, set(), rule)]

    idx = {st: i for i, st in enumerate(states)}
    k = len(states)
    q = np.zeros((k, k))
    arc_of = {}
    for st in states:
        if node_of[st] == t:
            continue
        for nxt, _x, arc, p in moves(st):
            q[idx[st], idx[nxt]] += p
            arc_of[(idx[st], idx[nxt])] = arc
    nmat = np.linalg.inv(np.eye(k) - q)
    y = nmat[idx[start]]
    visits = {v: 0.0 for v in g}
    for st in states:
        visits[node_of[st]] += y[idx[st]]
    trav = {(a, b): 0.0 for a, b in g.edges}
    for (i, j), arc in arc_of.items():
        trav[arc] += y[i] * q[i, j]
    xi = {}
    for v in g:
        if v in (s, t):
            xi[v] = 1.0
            continue
        absorb = np.array([node_of[st] in (v, t) for st in states])
        hit = np.array([node_of[st] == v for st in states], dtype=float)
        a = np.eye(k) - np.where(absorb[:, None], 0.0, q)
        h = np.linalg.solve(a, hit)
        xi[v] = float(h[idx[start]])
    return xi, visits, trav
