"""Compiled congestion enumeration: states, candidates and shortest ways all in numba.

The state table of :mod:`._congestion_kernel` (states (u, U, b), candidate sets of (u, U),
the child of every candidate) lives here in flat int64 arrays with an open-addressing hash
map, and states are expanded inside the compiled loop: the candidates of a state are
:func:`robotraffic.shortest_ways.candidates` and its first section
``congestion._Decisions.candidates``, with ssw answered by :func:`._astar_numba.ssw`, a port of
:meth:`robotraffic.shortest_ways.SswCache.ssw` shared with the trip sampler (tree way, tight
arcs, remembered ways — six per node, newest first —, then A* with heap order (f, larger g
first, lower node), here stopping at the target: ``early=False``) and the ``plan`` first arc by a port of :meth:`SswCache.route` (whose A* is
skipped where one candidate's d is the least by a clear margin: a shortest way without U
starts with a candidate of least d, so that search could only return it). The queries
come in the reference's order, so the remembered ways and every ssw value are those of the
Python cache: the same floats. The remembered ways are kept per cache and target
(``cache._compiled``), shared by every pair towards that target, as the Python cache shares
its own (which these queries then do not fill: a later Python query of the same cache may
remember other ways of equal length, which can differ in the last bit).

Masks are int64 words of 63 bits (no sign bit). Arrays are grown by the Python driver when
the kernel reports that an expansion might not fit (``GROW``); the kernel then redoes the
layer from its start (nothing of it was done).

:func:`_layers` is ``_congestion_kernel._layers`` with the expansion inlined; the numbers are
those of the reference (tests/test_congestion_engine.py).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import BudgetExceeded
from ..shortest_ways import choice_weight, target_tree, tight_arcs
from . import _astar_numba
from ._astar_numba import BITS, astar, graph_arrays, ssw
from ._congestion_kernel import (C_DEC, C_LOOK, C_STATES, C_TRIPS, C_TURN, C_WAIT, _Buffers, _dense_wait_weights,
                                 _np_sum, _take_dict)

MEMO_PER_NODE = 6  # SswCache.MEMO_PER_NODE
DONE, BUDGET, GROW = 0, 1, 3
ROUTE_MARGIN = 1e-9
"""Relative and absolute margin (metres) by which the least d of a state must beat the others
for the plan's first arc to be taken as that candidate without an A* search (see ``_expand``)."""
# table counters (tc): states, candidate sets, candidate arcs, slots; stats (ss): A* searches, ssw queries
T_STATES, T_SETS, T_CARCS, T_SLOTS = 0, 1, 2, 3


# ------------------------------------------------------------------------------ the state table
def _slot_of(hk, hv, W, u, b, words):
    """Hash slot of key (u, b, words): where it is, or the empty slot where it goes."""
    cap = len(hv)
    h = u * 1000003 + (b + 7) * 7919
    for w in range(W):
        h = h * 1099511628211 + words[w]
    h = (h ^ (h >> 29)) & (cap - 1)
    while True:
        if hv[h] < 0:
            return h
        if hk[h, 0] == u and hk[h, 1] == b:
            same = True
            for w in range(W):
                if hk[h, 2 + w] != words[w]:
                    same = False
                    break
            if same:
                return h
        h = (h + 1) & (cap - 1)


def _new_state(hk, hv, W, u, b, words, tc, st_u, st_b, st_cs, st_slot, st_used):
    h = _slot_of(hk, hv, W, u, b, words)
    if hv[h] >= 0:
        return hv[h]
    i = tc[T_STATES]
    tc[T_STATES] += 1
    hk[h, 0] = u
    hk[h, 1] = b
    for w in range(W):
        hk[h, 2 + w] = words[w]
        st_used[i, w] = words[w]
    hv[h] = i
    st_u[i] = u
    st_b[i] = b
    st_cs[i] = -1
    st_slot[i] = -1
    return i


def _expand(sid, s, t, plan, W, hk, hv, tc, st_u, st_b, st_cs, st_slot, st_used, set_start, set_n, set_k, set_arc,
            set_d, slot_child, slot_new, inc, next_arc, rem, kid, out_start, out_arc, tail, head, arc_word,
            arc_mask, weight, h0, tree, tight_start, tight_arc, memo_n, memo_r, memo_u, memo_v, K, g, gst, closed,
            via, hf, hg, hv_, ss, used):
    """Candidate set (computed where (u, U) is new) and children of state ``sid``."""
    u = st_u[sid]
    uw = st_used[sid]
    h = _slot_of(hk, hv, W, u, -2, uw)  # candidate sets: key (u, -2, U)
    if hv[h] >= 0:
        c = hv[h]
    else:
        c = tc[T_SETS]
        tc[T_SETS] += 1
        hk[h, 0] = u
        hk[h, 1] = -2
        for w in range(W):
            hk[h, 2 + w] = uw[w]
        hv[h] = c
        a0 = tc[T_CARCS]
        set_start[c] = a0
        n = 0
        for j in range(out_start[u], out_start[u + 1]):  # shortest_ways.candidates
            a = out_arc[j]
            if uw[arc_word[a]] & arc_mask[a]:
                continue
            for w in range(W):
                rem[w] = uw[w]
            rem[arc_word[a]] |= arc_mask[a]
            d = weight[a] + ssw(head[a], t, rem, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask, h0,
                                tree, tight_start, tight_arc, False, memo_n, memo_r, memo_u, memo_v, K, g, gst,
                                closed, via, hf, hg, hv_, ss, used)
            if d < math.inf:
                set_arc[a0 + n] = a
                set_d[a0 + n] = d
                n += 1
        set_n[c] = n
        tc[T_CARCS] += n
        k = -1
        if n > 0:
            best = 0  # shortest_ways.shortest: the first of least d
            for i in range(1, n):
                if set_d[a0 + i] < set_d[a0 + best]:
                    best = i
            k = best
            if plan:  # the first arc of SswCache.route(u, t, U), where it is a candidate
                r0 = -1
                if u != t and h0[u] < math.inf:
                    free = True
                    for w in range(W):
                        if tree[u * W + w] & uw[w]:
                            free = False
                            break
                    if free:
                        r0 = next_arc[u]
                    else:
                        # a shortest way from u without U starts with a candidate of least d, so when
                        # that least d is clear of the others by far more than rounding, the route's
                        # first arc is ``best`` without searching for it
                        second = math.inf
                        for i in range(n):
                            if i != best and set_d[a0 + i] < second:
                                second = set_d[a0 + i]
                        if second > set_d[a0 + best] * (1.0 + ROUTE_MARGIN) + ROUTE_MARGIN:
                            r0 = set_arc[a0 + best]
                        else:
                            v, r0 = astar(u, t, uw, W, out_start, out_arc, tail, head, weight, arc_word, arc_mask,
                                          h0, tree, False, g, gst, closed, via, hf, hg, hv_, ss, used)
                            if not v < math.inf:
                                r0 = -1
                if r0 >= 0:
                    for i in range(n):
                        if set_arc[a0 + i] == r0:
                            k = i
                            break
        set_k[c] = k
    st_cs[sid] = c
    n = set_n[c]
    a0 = set_start[c]
    sl = tc[T_SLOTS]
    tc[T_SLOTS] += n
    st_slot[sid] = sl
    for i in range(n):
        a = set_arc[a0 + i]
        x = head[a]
        fresh = x != s
        if fresh:
            for w in range(W):
                if inc[x * W + w] & uw[w]:
                    fresh = False
                    break
        slot_new[sl + i] = fresh
        if x == t:
            slot_child[sl + i] = -1
        else:
            for w in range(W):
                kid[w] = uw[w]
            kid[arc_word[a]] |= arc_mask[a]
            slot_child[sl + i] = _new_state(hk, hv, W, x, a, kid, tc, st_u, st_b, st_cs, st_slot, st_used)


def _rule(row, k, a0, n, a_star, m, set_arc, set_d, q, qa, rate, rate_rows, wr, has_wr, rf, wrf, ww_key, ww_tab, has_ww,
          p, w, pw, inv):
    """The decision at a state: its choice probabilities into ``p`` (congestion.choice_probabilities),
    who is taken after an all-occupied wait into ``pw``; returns (q(b, a*), P(all occupied),
    E[wait | all occupied]) — ``_Decisions.state`` statement by statement."""
    qf = q[row, a_star]
    use_rate = True
    if has_ww:
        r = ww_key[row * m + a_star]
        if r >= 0:
            tot = 0.0
            for j in range(n):
                w[j] = ww_tab[r, set_arc[a0 + j]]
                tot += w[j]
            use_rate = not tot > 0
    if use_rate:
        rr = row if rate_rows > 1 else 0
        for j in range(n):
            w[j] = rate[rr, set_arc[a0 + j]]
        w[k] = rf[rr, a_star]  # a* as the first section (rf is rate unless the caller sets it apart)
    for j in range(n):
        p[j] = 0.0
    if n == 1:
        p[0] = 1.0
    else:
        p[k] = 1.0 - qf
        if qf > 0.0:
            n_o = n - 1
            ab = 1.0
            for j in range(n):
                if j != k:
                    ab *= qa[row, set_arc[a0 + j]]
                    inv[j] = choice_weight(set_d[a0 + j])  # the paper's 1/d (shortest_ways)
            for mask in range(1, 1 << n_o):
                pr = 1.0
                tot = 0.0
                jo = 0
                for j in range(n):
                    if j == k:
                        continue
                    if mask >> jo & 1:
                        pr *= 1.0 - qa[row, set_arc[a0 + j]]
                        tot += inv[j]
                    else:
                        pr *= qa[row, set_arc[a0 + j]]
                    jo += 1
                if pr == 0.0:
                    continue
                f = qf * pr / tot
                jo = 0
                for j in range(n):
                    if j == k:
                        continue
                    if mask >> jo & 1:
                        p[j] += f * inv[j]
                    jo += 1
            if ab > 0.0:
                tot = _np_sum(w, n)
                if tot > 0:
                    cc = qf * ab
                    for j in range(n):
                        p[j] += cc * w[j] / tot
                else:
                    p[k] += qf * ab
    pab = qf
    for j in range(n):
        if j != k:
            pab *= qa[row, set_arc[a0 + j]]
    wc = 0.0
    if pab > 0 and has_wr:
        tot = 0.0
        for j in range(n):
            tot += wrf[row, a_star] if j == k else wr[row, set_arc[a0 + j]]
        wc = 1.0 / tot if tot > 0 else math.inf
    if pab > 0:
        wsum = 0.0
        for j in range(n):
            wsum += w[j]
        for j in range(n):
            if wsum > 0:
                pw[j] = pab * w[j] / wsum
            else:
                pw[j] = pab if j == k else 0.0
    return qf, pab, wc


def _record(ms, row, k, a0, n, a_star, qf, pab, wc, m, set_arc, pw, po, waited, dv, dseen, dorder, lv, lseen, lorder,
            wv, wseen, worder, cnt, acc):
    """Add one decision of weight ``ms`` (its mass; 1 per sampled decision) to the decision,
    look and wait sums, each a dictionary keyed (b + 1) m + a in order of first use."""
    key = row * m + a_star
    if dseen[key] == 0:
        dseen[key] = 1
        dorder[cnt[C_DEC]] = key
        cnt[C_DEC] += 1
    dv[key] += ms
    if qf > 0:
        for j in range(n):
            if j != k:
                key = row * m + set_arc[a0 + j]
                if lseen[key] == 0:
                    lseen[key] = 1
                    lorder[cnt[C_LOOK]] = key
                    cnt[C_LOOK] += 1
                lv[key] += ms * qf
    if pab > 0:
        acc[1] += ms * pab
        if wseen[row] == 0:
            wseen[row] = 1
            worder[cnt[C_WAIT]] = row
            cnt[C_WAIT] += 1
        wv[row, 0] += ms * pab
        wv[row, 1] += ms * pab * wc
        for j in range(n):
            waited[set_arc[a0 + j]] += ms * pw[po + j]


def _layers(ids, mass, s, t, plan, W, m, maxdeg, hk, hv, tc, st_u, st_b, st_cs, st_slot, st_used, set_start, set_n,
            set_k, set_arc, set_d, slot_child, slot_new, inc, next_arc, rem, kid, out_start, out_arc, tail, head,
            arc_word, arc_mask, weight, h0, tree, tight_start, tight_arc, memo_n, memo_r, memo_u, memo_v, K, g, gst,
            closed, via, hf, hg, hv_, ss, used,
            q, qa, rate, rate_rows, wr, has_wr, rf, wrf, ww_key, ww_tab, has_ww, eps, max_states,
            visits, first, trav, waited, dv, dseen, dorder, lv, lseen, lorder, tv, tseen, torder, wv, wseen, worder,
            cnt, acc, pos, p, w, pw, inv):
    """``_congestion_kernel._layers`` with the expansion of new states inlined; GROW when the
    arrays might not hold the layer's expansions (the caller grows them and calls again)."""
    while len(ids) > 0:
        st = cnt[C_STATES] + len(ids)
        if st > max_states:
            return BUDGET, ids, mass
        todo = 0
        for i in range(len(ids)):
            if st_cs[ids[i]] < 0:
                todo += 1
        if todo > 0:
            need = todo * maxdeg
            if (tc[T_STATES] + need > len(st_u) or tc[T_SETS] + todo > len(set_n)
                    or tc[T_CARCS] + need > len(set_arc) or tc[T_SLOTS] + need > len(slot_child)
                    or 2 * (tc[T_STATES] + tc[T_SETS] + need + todo) > len(hv) or tc[T_STATES] + need > len(pos)):
                return GROW, ids, mass
            for i in range(len(ids)):
                if st_cs[ids[i]] < 0:
                    _expand(ids[i], s, t, plan, W, hk, hv, tc, st_u, st_b, st_cs, st_slot, st_used, set_start, set_n,
                            set_k, set_arc, set_d, slot_child, slot_new, inc, next_arc, rem, kid, out_start, out_arc,
                            tail, head, arc_word, arc_mask, weight, h0, tree, tight_start, tight_arc, memo_n, memo_r,
                            memo_u, memo_v, K, g, gst, closed, via, hf, hg, hv_, ss, used)
        cnt[C_STATES] = st
        cap = 0
        for i in range(len(ids)):
            cap += set_n[st_cs[ids[i]]]
        nids = np.empty(cap, np.int64)
        nmass = np.empty(cap)
        nn = 0
        for i in range(len(ids)):
            sid = ids[i]
            ms = mass[i]
            c = st_cs[sid]
            n = set_n[c]
            if n == 0:
                acc[0] += ms
                continue
            row = st_b[sid] + 1
            k = set_k[c]
            a0 = set_start[c]
            a_star = set_arc[a0 + k]
            qf, pab, wc = _rule(row, k, a0, n, a_star, m, set_arc, set_d, q, qa, rate, rate_rows, wr, has_wr, rf, wrf,
                                ww_key, ww_tab, has_ww, p, w, pw, inv)
            _record(ms, row, k, a0, n, a_star, qf, pab, wc, m, set_arc, pw, 0, waited, dv, dseen, dorder, lv, lseen,
                    lorder, wv, wseen, worder, cnt, acc)
            sl = st_slot[sid]
            for j in range(n):
                pa = p[j]
                if pa <= 0.0:
                    continue
                cm = ms * pa
                a = set_arc[a0 + j]
                trav[a] += cm
                key = row * m + a
                if tseen[key] == 0:
                    tseen[key] = 1
                    torder[cnt[C_TURN]] = key
                    cnt[C_TURN] += 1
                tv[key] += cm
                x = head[a]
                visits[x] += cm
                if slot_new[sl + j]:
                    first[x] += cm
                if x == t:
                    cnt[C_TRIPS] += 1
                    continue
                ch = slot_child[sl + j]
                if pos[ch] < 0:
                    pos[ch] = nn
                    nids[nn] = ch
                    nmass[nn] = 0.0
                    nn += 1
                nmass[pos[ch]] += cm
        for j in range(nn):
            pos[nids[j]] = -1
        if eps > 0:
            kk = 0
            for j in range(nn):
                if nmass[j] < eps:
                    acc[0] += nmass[j]
                else:
                    nids[kk] = nids[j]
                    nmass[kk] = nmass[j]
                    kk += 1
            nn = kk
        ids = nids[:nn]
        mass = nmass[:nn]
    return DONE, ids, mass


def _sample(n_trips, trip, s, t, plan, W, m, maxdeg, max_len, max_total, hk, hv, tc, st_u, st_b, st_cs, st_slot,
            st_used, set_start, set_n, set_k, set_arc, set_d, slot_child, slot_new, inc, next_arc, rem, kid, out_start,
            out_arc, tail, head, arc_word, arc_mask, weight, h0, tree, tight_start, tight_arc, memo_n, memo_r, memo_u,
            memo_v, K, g, gst, closed, via, hf, hg, hv_, ss, used,
            q, qa, rate, rate_rows, wr, has_wr, rf, wrf, ww_key, ww_tab, has_ww, uni, upos,
            vis_ind, vis, vis2, arc1, waited, dv, dseen, dorder, lv, lseen, lorder, tv, tseen, torder, wv, wseen, worder,
            cnt, acc, vcnt, path, p, w, pw, inv, stamp, mc_stamp, mc_f, mc_cum, mc_pw):
    """Trips ``trip`` .. ``n_trips - 1`` of ``congestion._monte_carlo``'s reference, one uniform
    ``uni[upos]`` per step. Returns (status, next trip, upos): DONE; GROW (the arrays or the
    uniforms might not hold the next trip: the caller makes room and calls again from it);
    BUDGET (more than ``max_total`` steps). ``cnt[C_STATES]`` counts the steps."""
    while trip < n_trips:
        if (upos + max_len > len(uni) or tc[T_STATES] + max_len * maxdeg > len(st_u)
                or tc[T_SETS] + max_len > len(set_n) or tc[T_CARCS] + max_len * maxdeg > len(set_arc)
                or tc[T_SLOTS] + max_len * maxdeg > len(slot_child)
                or 2 * (tc[T_STATES] + tc[T_SETS] + max_len * (maxdeg + 1)) > len(hv)):
            return GROW, trip, upos
        sid = 0
        u = s
        vcnt[s] = 1
        n_path = 0
        while u != t:
            if st_cs[sid] < 0:
                _expand(sid, s, t, plan, W, hk, hv, tc, st_u, st_b, st_cs, st_slot, st_used, set_start, set_n,
                        set_k, set_arc, set_d, slot_child, slot_new, inc, next_arc, rem, kid, out_start, out_arc,
                        tail, head, arc_word, arc_mask, weight, h0, tree, tight_start, tight_arc, memo_n, memo_r,
                        memo_u, memo_v, K, g, gst, closed, via, hf, hg, hv_, ss, used)
            c = st_cs[sid]
            n = set_n[c]
            if n == 0:
                break
            row = st_b[sid] + 1
            k = set_k[c]
            a0 = set_start[c]
            a_star = set_arc[a0 + k]
            sl = st_slot[sid]
            if mc_stamp[sid] != stamp:  # the state's rule, once per call (q is fixed within it)
                qf, pab, wc = _rule(row, k, a0, n, a_star, m, set_arc, set_d, q, qa, rate, rate_rows, wr, has_wr, rf,
                                    wrf, ww_key, ww_tab, has_ww, p, w, pw, inv)
                tot = 0.0  # np.cumsum(p)
                for j in range(n):
                    tot += p[j]
                    mc_cum[sl + j] = tot
                    mc_pw[sl + j] = pw[j]
                mc_f[sid, 0] = qf
                mc_f[sid, 1] = pab
                mc_f[sid, 2] = wc
                mc_stamp[sid] = stamp
            else:
                qf, pab, wc = mc_f[sid, 0], mc_f[sid, 1], mc_f[sid, 2]
            _record(1.0, row, k, a0, n, a_star, qf, pab, wc, m, set_arc, mc_pw, sl, waited, dv, dseen, dorder, lv,
                    lseen, lorder, wv, wseen, worder, cnt, acc)
            # np.searchsorted(cum, r * cum[-1], side="right"), capped at n - 1
            x = uni[upos] * mc_cum[sl + n - 1]
            upos += 1
            lo, hi = 0, n
            while lo < hi:
                mid = (lo + hi) >> 1
                if x < mc_cum[sl + mid]:
                    hi = mid
                else:
                    lo = mid + 1
            j = lo if lo < n - 1 else n - 1
            a = set_arc[a0 + j]
            key = row * m + a
            if tseen[key] == 0:
                tseen[key] = 1
                torder[cnt[C_TURN]] = key
                cnt[C_TURN] += 1
            tv[key] += 1.0
            path[n_path] = a
            n_path += 1
            u = head[a]
            vcnt[u] += 1
            sid = slot_child[sl + j]
            cnt[C_STATES] += 1
            if cnt[C_STATES] > max_total:
                return BUDGET, trip, upos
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
            arc1[a] += 1.0
        trip += 1
    return DONE, trip, upos


_INLINED = (_slot_of, _np_sum, choice_weight, _rule, _record)
_CALLED = (_new_state, _expand)
_compiled: dict = {}


def compiled(name: str):
    """The numba-compiled kernel function ``name`` (compiled on first use, cached on disk)."""
    f = _compiled.get(name)
    if f is None:
        import numba
        from numba.extending import register_jitable

        if not _compiled.get("_registered"):
            _astar_numba.register()
            for h in _INLINED:
                register_jitable(inline="always")(h)
            for h in _CALLED:
                register_jitable(h)
            _compiled["_registered"] = True
        f = _compiled[name] = numba.njit(cache=True)(globals()[name])
    return f


# ------------------------------------------------------------------------------ drivers
class SswArrays:
    """The arrays of :class:`~robotraffic.shortest_ways.SswCache` for one target, for the kernel
    (remembered ways included; one per cache and target, shared by the pairs towards it)."""

    def __init__(self, net, t: int):
        n, m = net.n_nodes, net.n_arcs
        ga = graph_arrays(net)
        W = ga["W"]
        self.W, self.t = W, t
        self.arc_word, self.arc_mask = ga["arc_word"], ga["arc_mask"]
        tt = target_tree(net, t)
        tree = np.zeros((n, W), dtype=np.int64)
        for x in tt.order:
            a = int(tt.next_arc[x])
            if a >= 0:
                tree[x] = tree[int(net.head[a])]
                tree[x, self.arc_word[a]] |= self.arc_mask[a]
        self.tree = tree.ravel()
        inc = np.zeros((n, W), dtype=np.int64)
        for s_ in net.sections:
            for node in (s_.u, s_.v):
                inc[node, s_.index // BITS] |= np.int64(1) << np.int64(s_.index % BITS)
        self.inc = inc.ravel()
        self.out_arc, self.out_start = ga["out_arc"], ga["out_start"]
        self.tail, self.head, self.weight = ga["tail"], ga["head"], ga["weight"]
        self.h0 = np.asarray(tt.h0, dtype=np.float64)
        self.next_arc = np.asarray(tt.next_arc, dtype=np.int64)
        tight = tight_arcs(net, tt)
        self.tight_start = np.r_[0, np.cumsum([len(x) for x in tight])].astype(np.int64)
        self.tight_arc = np.array([a for x in tight for a in x], dtype=np.int64)
        K = self.K = MEMO_PER_NODE
        self.memo_n = np.zeros(n, np.int64)
        self.memo_r = np.zeros(n * K * W, np.int64)
        self.memo_u = np.zeros(n * K * W, np.int64)
        self.memo_v = np.zeros(n * K)
        self.g, self.gst = np.zeros(n), np.zeros(n, np.int64)
        self.closed, self.via = np.zeros(n, np.int64), np.full(n, -1, np.int64)
        self.hf, self.hg, self.hv = np.zeros(m + 2), np.zeros(m + 2), np.zeros(m + 2, np.int64)
        self.ss = np.zeros(3, np.int64)  # A* searches, ssw queries, search stamp
        self.used, self.rem, self.kid = (np.zeros(W, np.int64) for _ in range(3))

    def args(self) -> tuple:
        return (self.inc, self.next_arc, self.rem, self.kid, self.out_start, self.out_arc, self.tail, self.head,
                self.arc_word, self.arc_mask, self.weight, self.h0, self.tree, self.tight_start, self.tight_arc,
                self.memo_n, self.memo_r, self.memo_u, self.memo_v, self.K, self.g, self.gst, self.closed, self.via,
                self.hf, self.hg, self.hv, self.ss, self.used)


def ssw_arrays(cache, t: int) -> SswArrays:
    """The cache's compiled arrays for target ``t`` (made on first use)."""
    per = getattr(cache, "_compiled", None)
    if per is None:
        per = cache._compiled = {}
    arr = per.get(t)
    if arr is None:
        arr = per[t] = SswArrays(cache.net, t)
    return arr


class Table:
    """States of one pair's trips in arrays (see the module text); grown by :meth:`grow`."""

    def __init__(self, net, s: int, t: int, W: int, cap: int = 1024):
        self.s, self.t, self.W = s, t, W
        self.maxdeg = max(1, max((len(a) for a in net.out_arcs), default=1))
        self.tc = np.zeros(4, np.int64)
        self.hk = np.zeros((4 * cap, W + 2), np.int64)
        self.hv = np.full(4 * cap, -1, np.int64)
        self.st_u, self.st_b, self.st_cs, self.st_slot = (np.zeros(cap, np.int64) for _ in range(4))
        self.st_used = np.zeros((cap, W), np.int64)
        self.set_start, self.set_n, self.set_k = (np.zeros(cap, np.int64) for _ in range(3))
        self.set_arc, self.set_d = np.zeros(cap, np.int64), np.zeros(cap)
        self.slot_child, self.slot_new = np.zeros(cap, np.int64), np.zeros(cap, np.bool_)
        self.pos = np.full(cap, -1, np.int64)
        # the sampler's per-call memo of each state's rule: stamp, (q(b, a*), P(all occupied), wait), cum p, pw
        self.mc_calls = 0
        self.mc_stamp = np.zeros(cap, np.int64)
        self.mc_f = np.zeros((cap, 3))
        self.mc_cum, self.mc_pw = np.zeros(cap), np.zeros(cap)

    def grow(self, extra: int) -> None:
        """Room for ``extra`` more states, sets, arcs and slots (at least doubling what is short)."""
        tc = self.tc

        def bigger(a, used_n, fill=0):
            need = used_n + extra
            if need <= len(a):
                return a
            new = np.full((max(need, 2 * len(a)),) + a.shape[1:], fill, dtype=a.dtype)
            new[: len(a)] = a
            return new

        ns = int(tc[T_STATES])
        self.st_u, self.st_b, self.st_cs, self.st_slot = (bigger(a, ns) for a in
                                                           (self.st_u, self.st_b, self.st_cs, self.st_slot))
        self.st_used = bigger(self.st_used, ns)
        self.pos = bigger(self.pos, ns, -1)
        nc = int(tc[T_SETS])
        self.set_start, self.set_n, self.set_k = (bigger(a, nc) for a in (self.set_start, self.set_n, self.set_k))
        self.set_arc, self.set_d = bigger(self.set_arc, int(tc[T_CARCS])), bigger(self.set_d, int(tc[T_CARCS]))
        self.slot_child = bigger(self.slot_child, int(tc[T_SLOTS]))
        self.slot_new = bigger(self.slot_new, int(tc[T_SLOTS]))
        self.mc_stamp, self.mc_f = bigger(self.mc_stamp, ns), bigger(self.mc_f, ns)
        self.mc_cum, self.mc_pw = bigger(self.mc_cum, int(tc[T_SLOTS])), bigger(self.mc_pw, int(tc[T_SLOTS]))
        need = 2 * (ns + nc + 2 * extra)
        if need > len(self.hv):  # rehash into a table of twice the size
            cap = len(self.hv)
            while cap < need:
                cap *= 2
            hk, hv = np.zeros((cap, self.W + 2), np.int64), np.full(cap, -1, np.int64)
            compiled("_rehash")(self.hk, self.hv, hk, hv, self.W)
            self.hk, self.hv = hk, hv

    def state_args(self) -> tuple:
        return (self.hk, self.hv, self.tc, self.st_u, self.st_b, self.st_cs, self.st_slot, self.st_used,
                self.set_start, self.set_n, self.set_k, self.set_arc, self.set_d, self.slot_child, self.slot_new)


def _rehash(hk, hv, hk2, hv2, W):
    for h in range(len(hv)):
        if hv[h] >= 0:
            j = _slot_of(hk2, hv2, W, hk[h, 0], hk[h, 1], hk[h, 2:])
            hk2[j] = hk[h]
            hv2[j] = hv[h]


def _pair_setup(net, s: int, t: int, dec, kernel: str):
    """What both drivers hand a kernel for the pair s → t: the target's ssw arrays, the pair's state
    table and its scratch buffers, the compiled kernel ``kernel``, the decision rule's arrays
    (:func:`_rule_arrays`) and the dense wait weights (:func:`_dense_wait_weights`)."""
    sa = ssw_arrays(dec.cache, t)
    tab = dec.compiled_table(s, sa.W)
    return sa, tab, _shared_buffers(net.n_arcs, net.n_nodes), compiled(kernel), _rule_arrays(dec), \
        _dense_wait_weights(dec, net.n_arcs)


_BUFFERS: dict[tuple[int, int], _Buffers] = {}
"""The dense accumulators, one set per network shape (arcs, nodes), shared by every pair's enumeration. They
hold (n_arcs + 1) × n_arcs entries each and every enumeration leaves them zero (:func:`_take_all`); a set per
pair, as before, touched a few pages of each for every pair and kept them: 5 GB on a stranger's 278-section
corridor with 1,560 pairs. An enumeration that did not finish (an exception between the kernel and
``_take_all``) leaves its set marked busy, and the next one gets a fresh set."""


def _shared_buffers(m: int, n_nodes: int) -> _Buffers:
    buf = _BUFFERS.get((m, n_nodes))
    if buf is None or buf.busy:
        if buf is None and len(_BUFFERS) >= 2:  # another network's: let it go
            _BUFFERS.clear()
        buf = _BUFFERS[(m, n_nodes)] = _Buffers(m, n_nodes)
    buf.busy = True
    return buf


def exact(net, s: int, t: int, dec, *, eps: float, max_states: int):
    """The merged enumeration of one pair, compiled throughout; the fields of
    :class:`~robotraffic.loads.congestion.CongestionLoads` as a dict."""
    n_nodes, m = net.n_nodes, net.n_arcs
    sa, tab, buf, kern, (q, qa, rate, wr, has_wr, rf, wrf), (ww_key, ww_tab, has_ww) = _pair_setup(
        net, s, t, dec, "_layers")
    visits, first, trav, waited = np.zeros(n_nodes), np.zeros(n_nodes), np.zeros(m), np.zeros(m)
    visits[s] = 1.0
    cnt = np.zeros(6, np.int64)
    acc = np.zeros(2)
    _root(tab, s)
    ids = np.zeros(1, dtype=np.int64)
    mass = np.array([1.0])
    p, w, pw, inv = buf.scratch
    searches0, queries0 = int(sa.ss[0]), int(sa.ss[1])
    while True:
        status, ids, mass = kern(
            ids, mass, s, t, dec.first == "plan", tab.W, m, tab.maxdeg, *tab.state_args(), *sa.args(),
            q, qa, rate, rate.shape[0], wr, has_wr, rf, wrf, ww_key, ww_tab, has_ww, float(eps), int(max_states),
            visits, first, trav, waited, buf.dv, buf.dseen, buf.dorder, buf.lv, buf.lseen, buf.lorder,
            buf.tv, buf.tseen, buf.torder, buf.wv, buf.wseen, buf.worder, cnt, acc, tab.pos, p, w, pw, inv,
        )
        if status == GROW:
            tab.grow(len(ids) * tab.maxdeg + 1)
            continue
        break
    dec.cache.searches += int(sa.ss[0]) - searches0
    dec.cache.queries += int(sa.ss[1]) - queries0
    waits, dicts = _take_all(buf, cnt, m)
    if status == BUDGET:
        raise BudgetExceeded(
            f"congestion loads ({net.node_ids[s]}->{net.node_ids[t]}): more than {max_states} states (node, "
            "used set, arrival arc); use method monte-carlo or eps > 0"
        )
    xi = first.copy()
    xi[s] = xi[t] = 1.0
    visits[t] = 1.0
    return dict(
        node_xi=xi, node_visits=visits, arc_traversals=trav, trips_enumerated=int(cnt[C_TRIPS]),
        states=int(cnt[C_STATES]), bound=float(acc[0]), turns=dicts[0], decisions=dicts[1], alt_looks=dicts[2],
        all_busy=float(acc[1]), waits=waits, waited=waited,
    )


def monte_carlo(net, s: int, t: int, dec, *, samples: int, seed, max_steps: int, block: int = 1 << 16):
    """``congestion._monte_carlo`` compiled: the same trips for the same seed (one uniform per
    step from ``np.random.default_rng(seed)``, drawn in blocks); the fields as a dict."""
    n_nodes, m = net.n_nodes, net.n_arcs
    sa, tab, buf, kern, (q, qa, rate, wr, has_wr, rf, wrf), (ww_key, ww_tab, has_ww) = _pair_setup(
        net, s, t, dec, "_sample")
    _root(tab, s)
    rng = np.random.default_rng(seed)
    max_len = net.n_sections + 1  # a trip uses each section once at most
    uni = rng.random(max(block, max_len))
    vis_ind, vis, vis2 = np.zeros(n_nodes), np.zeros(n_nodes), np.zeros(n_nodes)
    arc1, waited = np.zeros(m), np.zeros(m)
    cnt = np.zeros(6, np.int64)
    acc = np.zeros(2)
    vcnt = np.zeros(n_nodes, np.int64)
    path = np.zeros(max_len, np.int64)
    p, w, pw, inv = buf.scratch
    tab.mc_calls += 1
    trip, upos = 0, 0
    searches0, queries0 = int(sa.ss[0]), int(sa.ss[1])
    while True:
        status, trip, upos = kern(
            samples, trip, s, t, dec.first == "plan", tab.W, m, tab.maxdeg, max_len, max_steps * samples,
            *tab.state_args(), *sa.args(), q, qa, rate, rate.shape[0], wr, has_wr, rf, wrf, ww_key, ww_tab, has_ww, uni,
            upos,
            vis_ind, vis, vis2, arc1, waited, buf.dv, buf.dseen, buf.dorder, buf.lv, buf.lseen, buf.lorder,
            buf.tv, buf.tseen, buf.torder, buf.wv, buf.wseen, buf.worder, cnt, acc, vcnt, path, p, w, pw, inv,
            tab.mc_calls, tab.mc_stamp, tab.mc_f, tab.mc_cum, tab.mc_pw,
        )
        if status != GROW:
            break
        if upos + max_len > len(uni):
            uni = np.concatenate([uni[upos:], rng.random(max(block, max_len))])
            upos = 0
        tab.grow(max_len * (tab.maxdeg + 1) + 1)
    dec.cache.searches += int(sa.ss[0]) - searches0
    dec.cache.queries += int(sa.ss[1]) - queries0
    waits, dicts = _take_all(buf, cnt, m)
    if status == BUDGET:
        raise BudgetExceeded(f"congestion loads ({net.node_ids[s]}->{net.node_ids[t]}): a sampled trip is too long")
    return dict(vis_ind=vis_ind, vis=vis, vis2=vis2, arc1=arc1, waited=waited, steps=int(cnt[C_STATES]),
                turns=dicts[0], decisions=dicts[1], alt_looks=dicts[2], all_busy=float(acc[1]), waits=waits)


def _rule_arrays(dec):
    f64 = np.float64
    q = np.ascontiguousarray(dec.q, dtype=f64)
    qa = np.ascontiguousarray(dec.q_alt, dtype=f64)
    rate = np.ascontiguousarray(dec.rate, dtype=f64)
    if rate.ndim == 1:
        rate = rate.reshape(1, -1)
    has_wr = dec.wait_rate is not None
    wr = np.ascontiguousarray(dec.wait_rate, dtype=f64) if has_wr else np.zeros((1, 1))
    # the rates of a* as the first section (the fixed point: thinned by its own refusal law); default the same
    rf = rate
    if getattr(dec, "rate_first", None) is not None:
        rf = np.ascontiguousarray(dec.rate_first, dtype=f64).reshape(rate.shape)
    wrf = wr
    if has_wr and getattr(dec, "wait_rate_first", None) is not None:
        wrf = np.ascontiguousarray(dec.wait_rate_first, dtype=f64)
    return q, qa, rate, wr, has_wr, rf, wrf


def _root(tab: Table, s: int) -> None:
    """The origin's state (u = s, U = ∅, b = -1) is state 0."""
    if tab.tc[T_STATES] == 0:
        compiled("_new_state")(tab.hk, tab.hv, tab.W, s, -1, np.zeros(tab.W, np.int64), tab.tc, tab.st_u, tab.st_b,
                               tab.st_cs, tab.st_slot, tab.st_used)


def _take_all(buf, cnt, m: int):
    """The waits and the turn, decision and look dictionaries out of the buffers (which are cleared)."""
    rows = buf.worder[: int(cnt[C_WAIT])]
    waits = {int(r) - 1: [float(v0), float(v1)] for r, (v0, v1) in zip(rows.tolist(), buf.wv[rows].tolist())}
    buf.wv[rows] = 0.0
    buf.wseen[rows] = 0
    dicts = [_take_dict(vals, seen, order, int(cnt[c]), m) for vals, seen, order, c in (
        (buf.tv, buf.tseen, buf.torder, C_TURN), (buf.dv, buf.dseen, buf.dorder, C_DEC),
        (buf.lv, buf.lseen, buf.lorder, C_LOOK))]
    buf.busy = False  # zero again: the next enumeration may take the set
    return waits, dicts
