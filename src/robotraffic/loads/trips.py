"""Compiled trip sampler of the simple rules (edge-simple, node-simple) for Monte Carlo ξ.

One trip from s to t: at node u with used set U (edge-simple: road sections; node-simple:
visited nodes, the origin included) every arc e = (u, x) whose bit is not in U is a
candidate with d = l(e) + ssw(x, t) on the arcs whose bit is not in U ∪ {bit(e)}; candidates
with d = ∞ are dropped and one is drawn with p ∝ 1/d
(:func:`~robotraffic.shortest_ways.choice_weight` and
:func:`~robotraffic.shortest_ways.pick`, the same functions the simulation uses), consuming
one uniform when there are two or more candidates.

ssw is answered as by :class:`~robotraffic.shortest_ways.SswCache`, from the same target tree
(:func:`~robotraffic.shortest_ways.target_tree`): h0[x] when x's tree way avoids the mask;
w + h0[y] for the first tight arc (x, y) outside the mask whose tree way avoids it; a
remembered way of x found with a subset of the mask removed that avoids the mask; else an A*
search (heuristic h0; heap order (f, larger g first, lower node); stopping at the first node
whose tree way avoids the mask) whose result is remembered (6 per node, newest first): the
functions of :mod:`._astar_numba`, shared with the congestion kernel. Under edge-simple this
is SswCache's algorithm, so the sampled trips are those of the one-trip-at-a-time Python
sampler for the same uniforms.

The kernel functions (here and in :mod:`._astar_numba`) are plain Python written in the subset
numba compiles. They run
either compiled (``numba.njit(cache=True)``, compiled on the first Monte Carlo call, cached on
disk) or as they are (the fallback: ``ROBOTRAFFIC_NUMBA=0`` or numba missing). Both consume
the same stream of uniforms in the same order and do the same IEEE operations, so they give
the same numbers for the same seed. Masks are int64 words of 63 bits each (no sign bit, so
Python ints and int64 agree); the fallback runs on Python lists, the compiled path on arrays.
"""

from __future__ import annotations

import math
import os
import time

import numpy as np

from ..network import RoadNetwork
from ..shortest_ways import choice_weight, pick, tight_arcs, target_tree
from . import _astar_numba
from ._astar_numba import ssw, ssw_fast, ssw_slow

__all__ = ["TripSampler", "use_numba", "BITS_PER_WORD"]

BITS_PER_WORD = _astar_numba.BITS  # bits per int64 mask word (no sign bit)
MEMO_PER_NODE = 6
MEMO_BYTES = 64 * 2**20
"""Remembered ways are kept only while they fit in this many bytes (per target)."""

OK, OUT_OF_UNIFORMS, TOO_LONG, STUCK = 0, 1, 2, 3


def use_numba() -> bool:
    """Whether the compiled path is used: numba importable and ``ROBOTRAFFIC_NUMBA`` not 0/false/no/off."""
    if os.environ.get("ROBOTRAFFIC_NUMBA", "1").strip().lower() in ("0", "false", "no", "off"):
        return False
    import importlib.util

    return importlib.util.find_spec("numba") is not None


# ------------------------------------------------------------------------------ kernel (numba subset)
def sample_trips(n_trips, s, t, max_steps, start_mask, W, out_start, out_arc, tail, head, weight, arc_word,
                 arc_mask, h0, tree, tight_start, tight_arc, memo_n, memo_r, memo_u, memo_v, K, uni, pos,
                 rem, vcnt, acnt, path, cand_arc, cand_w, g, gst, closed, via, hf, hg, hv, stats, used,
                 vis_ind, vis, vis2, arc1, arc2):
    """Sample up to ``n_trips`` trips from s to t, adding each trip's counts to the sums
    ``vis_ind`` (visited at all), ``vis``/``vis2`` (visits, squared) and ``arc1``/``arc2``
    (traversals, squared).

    Returns
    -------
    (status, trips, pos, steps)
        status OK; OUT_OF_UNIFORMS when ``uni[pos:]`` ran out in the middle of a trip (that
        trip is undone and ``pos`` is its first uniform); TOO_LONG when a trip exceeded
        ``max_steps``; STUCK when a node had no candidate (impossible under the simple rules).
    """
    n_uni = len(uni)
    steps_total = 0
    for trip in range(n_trips):
        pos0 = pos
        for w in range(W):
            rem[w] = start_mask[w]
        u = s
        vcnt[s] = 1
        n_path = 0
        status = OK
        while u != t:
            if n_path >= max_steps:
                status = TOO_LONG
                break
            k = 0
            for j in range(out_start[u], out_start[u + 1]):
                a = out_arc[j]
                aw = arc_word[a]
                am = arc_mask[a]
                if rem[aw] & am:
                    continue
                rem[aw] |= am
                h = ssw_fast(head[a], t, rem, W, head, weight, arc_word, arc_mask, h0, tree, tight_start,
                             tight_arc, stats)
                if h < 0.0:
                    h = ssw_slow(head[a], t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask,
                                 h0, tree, True, memo_n, memo_r, memo_u, memo_v, K, g, gst, closed, via, hf, hg, hv,
                                 stats, used)
                rem[aw] ^= am
                d = weight[a] + h
                if d < math.inf:
                    cand_arc[k] = a
                    cand_w[k] = choice_weight(d)
                    k += 1
            if k == 0:
                status = STUCK
                break
            if k == 1:
                a = cand_arc[0]
            else:
                if pos >= n_uni:
                    status = OUT_OF_UNIFORMS
                    break
                a = cand_arc[pick(cand_w, k, uni[pos])]
                pos += 1
            rem[arc_word[a]] |= arc_mask[a]
            u = head[a]
            path[n_path] = a
            n_path += 1
            vcnt[u] += 1
            acnt[a] += 1
        if status != OK:  # undo the unfinished trip
            vcnt[s] = 0
            for j in range(n_path):
                vcnt[head[path[j]]] = 0
                acnt[path[j]] = 0
            return status, trip, pos0 if status == OUT_OF_UNIFORMS else pos, steps_total
        steps_total += n_path
        # add the trip's counts once per node and arc touched, then clear them
        c = vcnt[s]
        vis_ind[s] += 1.0
        vis[s] += c
        vis2[s] += c * c
        vcnt[s] = 0
        for j in range(n_path):
            a = path[j]
            x = head[a]
            c = vcnt[x]
            if c > 0:
                vis_ind[x] += 1.0
                vis[x] += c
                vis2[x] += c * c
                vcnt[x] = 0
            c = acnt[a]
            if c > 0:
                arc1[a] += c
                arc2[a] += c * c
                acnt[a] = 0
    return OK, n_trips, pos, steps_total


_INLINED = (choice_weight, pick)  # small and called per candidate: inlined into the kernel
_compiled = None


def compiled_kernel():
    """``sample_trips`` compiled by numba (on the first call; cached on disk by numba)."""
    global _compiled
    if _compiled is None:
        import numba
        from numba.extending import register_jitable

        _astar_numba.register()
        for f in _INLINED:
            register_jitable(inline="always")(f)
        _compiled = numba.njit(cache=True)(sample_trips)
    return _compiled


# ------------------------------------------------------------------------------ driver
class TripSampler:
    """Trips of one simple rule towards one target; the remembered ways persist between calls.

    Parameters
    ----------
    net : RoadNetwork
    rule : {"edge-simple", "node-simple"}
    target : int
    compiled : bool, optional
        Use the numba kernel (default: :func:`use_numba`).
    """

    def __init__(self, net: RoadNetwork, rule: str, target: int, *, compiled: bool | None = None):
        if rule == "edge-simple":
            arc_bit = net.arc_section
            nbits = net.n_sections
        elif rule == "node-simple":
            arc_bit = net.head
            nbits = net.n_nodes
        else:
            raise ValueError(rule)
        self.net, self.rule, self.t = net, rule, target
        self.compiled = use_numba() if compiled is None else compiled
        n, m = net.n_nodes, net.n_arcs
        W = max(1, (nbits + BITS_PER_WORD - 1) // BITS_PER_WORD)
        self.W = W
        self.arc_word = (arc_bit // BITS_PER_WORD).astype(np.int64)
        self.arc_mask = np.left_shift(np.int64(1), (arc_bit % BITS_PER_WORD).astype(np.int64))
        tt = target_tree(net, target)
        tree = np.zeros((n, W), dtype=np.int64)
        for x in tt.order:
            a = int(tt.next_arc[x])
            if a >= 0:
                tree[x] = tree[int(net.head[a])]
                tree[x, self.arc_word[a]] |= self.arc_mask[a]
        tight = tight_arcs(net, tt)
        out_arc = np.concatenate([net.out_arcs[u] for u in range(n)]).astype(np.int64) if m else np.zeros(0, np.int64)
        self.K = int(max(0, min(MEMO_PER_NODE, MEMO_BYTES // max(1, n * W * 16))))
        K = self.K
        bits_per_trip = nbits + 1
        arrays = dict(
            out_start=np.r_[0, np.cumsum([len(net.out_arcs[u]) for u in range(n)])].astype(np.int64),
            out_arc=out_arc, tail=net.tail.astype(np.int64), head=net.head.astype(np.int64),
            weight=net.weight.astype(float), arc_word=self.arc_word, arc_mask=self.arc_mask,
            h0=np.asarray(tt.h0, dtype=float), tree=tree.ravel(),
            tight_start=np.r_[0, np.cumsum([len(x) for x in tight])].astype(np.int64),
            tight_arc=np.array([a for x in tight for a in x], dtype=np.int64),
            memo_n=np.zeros(n, np.int64), memo_r=np.zeros(n * K * W, np.int64),
            memo_u=np.zeros(n * K * W, np.int64), memo_v=np.zeros(n * K),
            rem=np.zeros(W, np.int64), vcnt=np.zeros(n, np.int64), acnt=np.zeros(m, np.int64),
            path=np.zeros(bits_per_trip, np.int64), cand_arc=np.zeros(max(1, m), np.int64),
            cand_w=np.zeros(max(1, m)), g=np.zeros(n), gst=np.zeros(n, np.int64),
            closed=np.zeros(n, np.int64), via=np.full(n, -1, np.int64), hf=np.zeros(m + 2),
            hg=np.zeros(m + 2), hv=np.zeros(m + 2, np.int64), stats=np.zeros(3, np.int64),
            used=np.zeros(W, np.int64),
        )
        if not self.compiled:  # the fallback runs the same source on Python lists (fast element access)
            arrays = {k: v.tolist() for k, v in arrays.items()}
        self.arrays = arrays

    @property
    def searches(self) -> int:
        """A* searches so far."""
        return int(self.arrays["stats"][0])

    @property
    def queries(self) -> int:
        """ssw queries so far."""
        return int(self.arrays["stats"][1])

    def ssw(self, x: int, removed_bits) -> float:
        """ssw(x, t) without the arcs whose bit is in ``removed_bits`` (section indices under
        edge-simple, node indices under node-simple), by the kernel's functions run uncompiled
        on this sampler's tables (remembered ways included): for tests and inspection."""
        A = self.arrays
        rem = [0] * self.W
        for b in removed_bits:
            rem[int(b) // BITS_PER_WORD] |= 1 << (int(b) % BITS_PER_WORD)
        rem = rem if not self.compiled else np.array(rem, dtype=np.int64)
        return float(ssw(x, self.t, rem, self.W, A["out_start"], A["out_arc"], A["tail"], A["head"], A["weight"],
                         A["arc_word"], A["arc_mask"], A["h0"], A["tree"], A["tight_start"], A["tight_arc"], True,
                         A["memo_n"], A["memo_r"], A["memo_u"], A["memo_v"], self.K, A["g"], A["gst"], A["closed"],
                         A["via"], A["hf"], A["hg"], A["hv"], A["stats"], A["used"]))

    def start_mask(self, s: int) -> np.ndarray:
        mask = np.zeros(self.W, dtype=np.int64)
        if self.rule == "node-simple":
            mask[s // BITS_PER_WORD] |= np.int64(1) << np.int64(s % BITS_PER_WORD)
        return mask

    def sample(self, s: int, samples: int, rng: np.random.Generator, *, max_steps: int = 100_000,
               deadline: float | None = None, chunk_trips: int = 200, block: int = 4096, on_error=None,
               stop_every: int = 0, stop=None):
        """Sample ``samples`` trips from node ``s``.

        Uniforms come from ``rng.random`` in blocks; a trip cut by the end of a block is
        redone from its first uniform with the next block appended, so the trips depend only
        on the stream (the seed), not on block sizes.

        Parameters
        ----------
        block : int
            Uniforms drawn at a time (does not change the trips).
        on_error : callable(status) -> Exception, optional
            Builds the exception raised for TOO_LONG (``max_steps``), the deadline ("slow") or STUCK.
        stop_every, stop : int, callable(sums, trips) -> bool, optional
            After every ``stop_every`` trips ``stop`` is asked whether to end here (the precision
            rule of ``method: auto``); the trips are those of the stream either way, so stopping at
            N trips gives what ``samples=N`` gives.

        Returns
        -------
        (sums, steps)
            ``sums = (vis_ind, vis, vis2, arc1, arc2)`` float arrays, ``steps`` sampled steps.
        """
        net = self.net
        n, m = net.n_nodes, net.n_arcs
        A = self.arrays
        sums = [np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(m), np.zeros(m)]
        if not self.compiled:
            sums = [x.tolist() for x in sums]
        kernel = compiled_kernel() if self.compiled else sample_trips
        start = self.start_mask(s)
        start = start if self.compiled else start.tolist()
        uni = rng.random(block)
        if not self.compiled:
            uni = uni.tolist()
        pos = 0
        done = 0
        steps = 0
        while done < samples:
            b = min(chunk_trips, samples - done)
            if stop_every > 0:
                b = min(b, stop_every - done % stop_every)
            status, trips, pos, st = kernel(
                b, s, self.t, max_steps, start, self.W, A["out_start"], A["out_arc"], A["tail"], A["head"],
                A["weight"], A["arc_word"], A["arc_mask"], A["h0"], A["tree"], A["tight_start"], A["tight_arc"],
                A["memo_n"], A["memo_r"], A["memo_u"], A["memo_v"], self.K, uni, pos, A["rem"], A["vcnt"],
                A["acnt"], A["path"], A["cand_arc"], A["cand_w"], A["g"], A["gst"], A["closed"], A["via"],
                A["hf"], A["hg"], A["hv"], A["stats"], A["used"], *sums,
            )
            done += trips
            steps += st
            if status == OUT_OF_UNIFORMS:
                more = rng.random(block)
                if self.compiled:
                    uni = np.concatenate([uni[pos:], more])
                else:
                    uni = uni[pos:] + more.tolist()
                pos = 0
                continue
            if status != OK:
                if on_error is not None:
                    raise on_error(status)
                raise RuntimeError(f"trip sampler status {status}")
            if stop is not None and stop_every > 0 and done % stop_every == 0 and done < samples and stop(sums, done):
                break
            if deadline is not None and time.monotonic() > deadline and done < samples:
                if on_error is not None:
                    raise on_error("slow")
                raise TimeoutError("trip sampler ran past its deadline")
        return tuple(np.asarray(x, dtype=float) for x in sums), steps
