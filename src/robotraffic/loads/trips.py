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
search (heuristic h0; heap order (f, larger g first, lower node)) whose result is remembered
(6 per node, newest first). Under edge-simple this is literally SswCache's algorithm, so the
sampled trips are those of the one-trip-at-a-time Python sampler for the same uniforms.

The kernel functions below are plain Python written in the subset numba compiles. They run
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

__all__ = ["TripSampler", "use_numba", "BITS_PER_WORD"]

BITS_PER_WORD = 63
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
def _astar(x, t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0, tree, g, gst, closed,
           via, hf, hg, hv, stats, used):
    """ssw(x, t) avoiding the bits in ``rem`` by A* (heuristic h0); the bits of the way found
    are written to ``used``. Returns ∞ when there is none.

    The search stops at the first node v taken from the heap whose tree way avoids ``rem``
    (or at t): h0 is consistent, so the smallest key f(v) = g(v) + h0(v) is a lower bound of
    the answer, and the way to v followed by v's tree way has exactly that length.

    The binary heap (keys f, then larger g first, then lower node: the order of SswCache's
    ``(f, -g, node)`` tuples) is written out inline: calls in this loop cost more than the work.
    """
    stats[2] += 1
    for w in range(len(used)):
        used[w] = 0
    if not h0[x] < math.inf:
        return math.inf
    stats[0] += 1
    stamp = stats[0]
    g[x] = 0.0
    gst[x] = stamp
    hf[0] = h0[x]
    hg[0] = 0.0
    hv[0] = x
    size = 1
    while size > 0:
        # pop the top
        gv = hg[0]
        v = hv[0]
        size -= 1
        if size > 0:
            lf, lg, lv = hf[size], hg[size], hv[size]
            i = 0
            while True:
                c = 2 * i + 1
                if c >= size:
                    break
                if c + 1 < size and (hf[c + 1] < hf[c] or (hf[c + 1] == hf[c] and (
                        hg[c + 1] > hg[c] or (hg[c + 1] == hg[c] and hv[c + 1] < hv[c])))):
                    c += 1
                if hf[c] < lf or (hf[c] == lf and (hg[c] > lg or (hg[c] == lg and hv[c] < lv))):
                    hf[i] = hf[c]
                    hg[i] = hg[c]
                    hv[i] = hv[c]
                    i = c
                else:
                    break
            hf[i] = lf
            hg[i] = lg
            hv[i] = lv
        if closed[v] == stamp:
            continue
        done = v == t
        if not done:
            done = True
            for w in range(W):
                if tree[v * W + w] & rem[w]:
                    done = False
                    break
        if done:
            res = gv if v == t else gv + h0[v]
            for w in range(W):
                used[w] = tree[v * W + w]
            while v != x:
                a = via[v]
                used[arc_word[a]] |= arc_mask[a]
                v = tail[a]
            return res
        closed[v] = stamp
        for k in range(out_start[v], out_start[v + 1]):
            a = out_arc[k]
            if rem[arc_word[a]] & arc_mask[a]:
                continue
            y = head[a]
            if closed[y] == stamp:
                continue
            hy = h0[y]
            if not hy < math.inf:
                continue
            ng = gv + weight[a]
            if gst[y] != stamp or ng < g[y]:
                g[y] = ng
                gst[y] = stamp
                via[y] = a
                # push (ng + hy, ng, y)
                nf = ng + hy
                i = size
                size += 1
                while i > 0:
                    p = (i - 1) >> 1
                    if nf < hf[p] or (nf == hf[p] and (ng > hg[p] or (ng == hg[p] and y < hv[p]))):
                        hf[i] = hf[p]
                        hg[i] = hg[p]
                        hv[i] = hv[p]
                        i = p
                    else:
                        break
                hf[i] = nf
                hg[i] = ng
                hv[i] = y
    return math.inf


def _ssw_fast(x, t, rem, W, head, weight, arc_word, arc_mask, h0, tree, tight_start, tight_arc, stats):
    """The cheap answers of ssw(x, t) without the bits in ``rem`` (W words): 0 at t, h0[x] when
    x's tree way avoids ``rem``, w + h0[y] for the first tight arc (x, y) outside ``rem`` whose
    tree way avoids it; -1.0 when none applies (then :func:`_ssw_slow`)."""
    stats[1] += 1
    if x == t:
        return 0.0
    free = True
    base = x * W
    for w in range(W):
        if tree[base + w] & rem[w]:
            free = False
            break
    if free:
        return h0[x]
    for k in range(tight_start[x], tight_start[x + 1]):
        a = tight_arc[k]
        if rem[arc_word[a]] & arc_mask[a]:
            continue
        y = head[a]
        free = True
        for w in range(W):
            if tree[y * W + w] & rem[w]:
                free = False
                break
        if free:
            return weight[a] + h0[y]
    return -1.0


def _ssw_slow(x, t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0, tree,
              memo_n, memo_r, memo_u, memo_v, K, g, gst, closed, via, hf, hg, hv, stats, used):
    """ssw(x, t) when :func:`_ssw_fast` has no answer: a remembered way of x, else A* (remembered).

    Together the two are :meth:`SswCache.ssw`'s order: tree way, tight arcs, remembered ways, A*.
    """
    # remembered ways of x: found with r0 ⊆ rem removed, using no bit of rem
    for j in range(memo_n[x]):
        e = (x * K + j) * W
        ok = True
        for w in range(W):
            if memo_r[e + w] & ~rem[w] or memo_u[e + w] & rem[w]:
                ok = False
                break
        if ok:
            return memo_v[x * K + j]
    v = _astar(x, t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0, tree, g, gst, closed,
               via, hf, hg, hv, stats, used)
    if K > 0:  # remember, newest first, at most K per node
        nk = memo_n[x] + 1 if memo_n[x] < K else K
        for j in range(nk - 1, 0, -1):
            memo_v[x * K + j] = memo_v[x * K + j - 1]
            e1, e0 = (x * K + j) * W, (x * K + j - 1) * W
            for w in range(W):
                memo_r[e1 + w] = memo_r[e0 + w]
                memo_u[e1 + w] = memo_u[e0 + w]
        memo_v[x * K] = v
        e = x * K * W
        for w in range(W):
            memo_r[e + w] = rem[w]
            memo_u[e + w] = used[w]
        memo_n[x] = nk
    return v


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
                h = _ssw_fast(head[a], t, rem, W, head, weight, arc_word, arc_mask, h0, tree, tight_start,
                              tight_arc, stats)
                if h < 0.0:
                    h = _ssw_slow(head[a], t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask,
                                  h0, tree, memo_n, memo_r, memo_u, memo_v, K, g, gst, closed, via, hf, hg, hv,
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


_INLINED = (_ssw_fast, choice_weight, pick)  # small and called per candidate: inlined into the kernel
_CALLED = (_astar, _ssw_slow)
_compiled = None


def compiled_kernel():
    """``sample_trips`` compiled by numba (on the first call; cached on disk by numba)."""
    global _compiled
    if _compiled is None:
        import numba
        from numba.extending import register_jitable

        for f in _INLINED:
            register_jitable(inline="always")(f)
        for f in _CALLED:
            register_jitable(f)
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
        return int(self.arrays["stats"][2])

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
        h = _ssw_fast(x, self.t, rem, self.W, A["head"], A["weight"], A["arc_word"], A["arc_mask"], A["h0"],
                      A["tree"], A["tight_start"], A["tight_arc"], A["stats"])
        if h < 0.0:
            h = _ssw_slow(x, self.t, rem, self.W, A["out_start"], A["out_arc"], A["tail"], A["head"], A["weight"],
                          A["arc_word"], A["arc_mask"], A["h0"], A["tree"], A["memo_n"], A["memo_r"], A["memo_u"],
                          A["memo_v"], self.K, A["g"], A["gst"], A["closed"], A["via"], A["hf"], A["hg"], A["hv"],
                          A["stats"], A["used"])
        return float(h)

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
