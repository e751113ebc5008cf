"""Vectorised building blocks of the choice rule for the simple rules.

A partial trip of the ``edge-simple`` rule is the state (node u, set U of used road
sections); of the ``node-simple`` rule (node u, set V of visited nodes). Both sets are bit
masks stored as ``(S, W)`` arrays of uint64 words. Each arc carries one *bit*: its section
(edge-simple) or its head node (node-simple). An arc is admissible from a state iff its bit
is not in the mask, taking it sets the bit, and the shortest way ssw(x, t) of the choice rule
is computed on the arcs whose bit is not in the child's mask.

The shortest ways of many states at once are computed by a batched Ford (Bellman-Ford)
relaxation over numpy arrays: one row per node, one column per state, every arc relaxed per
sweep in the order of its head's distance to the target, until nothing changes.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np

from ..network import RoadNetwork
from ..shortest_ways import target_tree, tree_masks

__all__ = ["RuleArrays", "rule_arrays", "batch_ssw", "set_bit", "has_bit", "expand", "merge_children"]


@dataclass(frozen=True)
class RuleArrays:
    """Arc arrays and bit layout of one simple rule towards one target."""

    rule: str
    n: int
    tail: np.ndarray
    head: np.ndarray
    weight: np.ndarray
    arc_bit: np.ndarray  # bit index of each arc
    words: int  # uint64 words per mask
    target: int
    h0: np.ndarray  # distances to target on the whole network
    sweep_order: np.ndarray  # arcs by h0[head] ascending
    out_arcs: list[np.ndarray]
    incidence: np.ndarray  # (n, words) sections incident to each node (edge-simple)
    tree_mask: np.ndarray  # (n, words) bits of one whole-network shortest way from each node


def rule_arrays(net: RoadNetwork, rule: str, target: int) -> RuleArrays:
    """Bit layout and distance tables of ``rule`` (edge-simple or node-simple) towards ``target``."""
    if rule == "edge-simple":
        arc_bit = net.arc_section.copy()
        nbits = net.n_sections
    elif rule == "node-simple":
        arc_bit = net.head.copy()
        nbits = net.n_nodes
    else:  # pragma: no cover - guarded by callers
        raise ValueError(rule)
    words = max(1, (nbits + 63) // 64)
    tt = target_tree(net, target)
    h0 = tt.h0
    order = np.argsort(h0[net.head], kind="stable")
    inc = np.zeros((net.n_nodes, words), dtype=np.uint64)
    if rule == "edge-simple":  # sections incident to each node, in the same bit layout as the masks
        for sec in net.sections:
            for node in (sec.u, sec.v):
                inc[node, sec.index // 64] |= np.uint64(1) << np.uint64(sec.index % 64)
    tree = tree_masks(net, tt, arc_bit, words)
    return RuleArrays(
        rule=rule, n=net.n_nodes, tail=net.tail, head=net.head, weight=net.weight,
        arc_bit=arc_bit, words=words, target=target, h0=h0, sweep_order=order,
        out_arcs=net.out_arcs, incidence=inc, tree_mask=tree,
    )


def has_bit(masks: np.ndarray, bit: int) -> np.ndarray:
    """Boolean (S,): whether each mask in ``masks`` (S, W) has ``bit`` set."""
    word, b = divmod(int(bit), 64)
    return ((masks[:, word] >> np.uint64(b)) & np.uint64(1)).astype(bool)


def set_bit(masks: np.ndarray, bits: np.ndarray) -> np.ndarray:
    """Copy of ``masks`` (S, W) with ``bits[i]`` set in row i."""
    out = masks.copy()
    words = bits // 64
    vals = np.left_shift(np.uint64(1), (bits % 64).astype(np.uint64))
    out[np.arange(len(bits)), words] |= vals
    return out


def batch_ssw(ra: RuleArrays, masks: np.ndarray, sources: np.ndarray) -> np.ndarray:
    """ssw(x_i, t) on the arcs not blocked by mask i, for every i at once.

    Parameters
    ----------
    ra : RuleArrays
    masks : ndarray (C, W) uint64
        Blocked bits of each query (an arc is blocked when its bit is set).
    sources : ndarray (C,) int
        Start node x_i of each query.

    Returns
    -------
    ndarray (C,)
        Shortest-way weight from x_i to the target, ``inf`` when there is none.

    Notes
    -----
    A query whose start node's whole-network shortest way is not blocked needs no search:
    removing arcs only lengthens ways, so ``h0[x]`` is its answer. The rest are solved by a
    batched Ford relaxation, ``D[v] = min(D[v], l(e) + D[w])`` over every unblocked arc
    e = (v, w), with ``D[t] = 0``, swept until a fixed point.
    """
    c = len(sources)
    out = np.empty(c)
    if c == 0:
        return out
    # fast path: the whole-network shortest way from the start is not blocked
    free = ~(masks & ra.tree_mask[sources]).any(axis=1) & np.isfinite(ra.h0[sources])
    out[free] = ra.h0[sources[free]]
    todo = np.flatnonzero(~free)
    if len(todo) == 0:
        return out
    m_sub = masks[todo]
    bits = ra.arc_bit
    if sys.byteorder == "little":  # every mask's bits as bytes (bit k of word w at 64 w + k), then each arc's
        flags = np.unpackbits(np.ascontiguousarray(m_sub).view(np.uint8), axis=1, bitorder="little")
        blocked = flags[:, bits].T.view(bool)  # (arcs, C)
    else:
        blocked = ((m_sub[:, bits // 64] >> (bits % 64).astype(np.uint64)) & np.uint64(1)).astype(bool).T
    out[todo] = _ford_columns(ra, blocked, sources[todo])
    return out


def _ford_columns(ra: RuleArrays, blocked: np.ndarray, sources: np.ndarray) -> np.ndarray:
    """Batched Ford (Gauss-Seidel sweeps in ``sweep_order``), one column per query.

    A blocked arc gets weight inf (``l + D = inf`` for every D, as if absent). The result is
    the least fixed point of D[v] = min(D[v], l(e) + D[w]): for every node the smallest
    right-to-left float sum over its ways to the target, whatever the relaxation order.
    """
    n, c = ra.n, blocked.shape[1]
    dist = np.full((n, c), np.inf)
    dist[ra.target] = 0.0
    cols = np.arange(c)
    active = cols
    order = ra.sweep_order
    sweep = list(zip(ra.tail[order].tolist(), ra.head[order].tolist(), order.tolist()))  # (tail, head, arc)
    pen_all = np.where(blocked, np.inf, ra.weight[:, None])  # (arcs, C): l(e), or inf where blocked
    d, pen = dist, pen_all
    cand = np.empty(c)
    add, minimum = np.add, np.minimum
    while True:
        before = d.copy()
        tmp = cand[: d.shape[1]]
        rows, pens = list(d), list(pen)  # row views, made once per sweep instead of three per arc
        for x, y, a in sweep:
            row = rows[x]
            add(rows[y], pens[a], out=tmp)
            minimum(row, tmp, out=row)
        changed = np.flatnonzero((d != before).any(axis=0))
        if d is not dist:
            dist[:, active] = d
        if len(changed) == 0:
            break
        if len(changed) < 0.5 * d.shape[1]:
            active = active[changed]
            d = dist[:, active]
            pen = pen_all[:, active]
    return dist[sources, cols]


def expand(ra: RuleArrays, nodes: np.ndarray, masks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Admissible (state, arc) pairs of a batch of states: arcs out of each state's node
    whose bit is not in its mask. Returns (parent index, arc), grouped by node then arc."""
    par_parts, arc_parts = [], []
    order = np.argsort(nodes, kind="stable")
    uniq, starts = np.unique(nodes[order], return_index=True)
    ends = np.append(starts[1:], len(order))
    for u, a0, a1 in zip(uniq, starts, ends):
        idx = order[a0:a1]
        sub = masks[idx]
        for a in ra.out_arcs[u]:
            free = ~has_bit(sub, ra.arc_bit[a])
            if free.any():
                par_parts.append(idx[free])
                arc_parts.append(np.full(int(free.sum()), a, dtype=np.int64))
    if not par_parts:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.concatenate(par_parts), np.concatenate(arc_parts)


def merge_children(cmask: np.ndarray, x: np.ndarray) -> tuple[int, np.ndarray, np.ndarray]:
    """Identical children (same mask, same node): (number of distinct, first index of each, inverse).

    The distinct children come in the order of their keys' bytes (mask words, then node, each
    little-endian), which fixes the order of the next layer and so of every later float sum. A
    one-word mask with its top byte clear and nodes below 256 (networks of up to 56 sections or
    nodes) keeps that order in one integer: byte-swapped, the mask's bytes run from the most
    significant down and leave the lowest byte, the first byte of the node, free. Sorting that
    integer is sorting the bytes, ≈ 2.5 × faster than comparing byte strings (the same result,
    tested against the general path).
    """
    if (cmask.shape[1] == 1 and len(x) and sys.byteorder == "little" and not (cmask[:, 0] >> np.uint64(56)).any()
            and 0 <= x.min() and x.max() < 256):
        key1 = cmask[:, 0].byteswap() | x.astype(np.uint64)
        ukeys, first_idx, inv = np.unique(key1, return_index=True, return_inverse=True)
        return len(ukeys), first_idx, inv.ravel()
    key = np.concatenate([cmask, x[:, None].astype(np.uint64)], axis=1)
    kview = np.ascontiguousarray(key).view(np.dtype((np.void, key.dtype.itemsize * key.shape[1]))).ravel()
    ukeys, first_idx, inv = np.unique(kview, return_index=True, return_inverse=True)
    return len(ukeys), first_idx, inv
