"""The merged-state engine of the congestion loads (:mod:`robotraffic.loads.congestion`).

A pair's states (node u, used sections U, arrival arc b) are stored once in a
:class:`StateTable` — integer ids, the candidate set of each (u, U) (arcs, d, index of the
shortest way's first section a*), and per candidate the child state it leads to — and grown
only when a state is first reached. Between iterates of the fixed point only q changes, so
the table is built once and every later enumeration is numpy on integer arrays:

* :func:`decision_probabilities` — the choice rule of every state of a layer at once
  (:func:`robotraffic.loads.congestion.choice_probabilities` vectorised over states with the
  same number of candidates: the same IEEE operations in the same order, so the same bits);
* :func:`exact` — the layer-by-layer merged enumeration of ``congestion._exact``'s reference
  (tests/congestion_reference.py): the states of a layer in the order the reference's
  dictionaries hold them (first contribution first), merged masses summed in the same order,
  the same pruning, and every accumulator summed once at the end by ``np.bincount`` over the
  records in the reference's order — so ξ, turns, decisions, looks, waits and the state
  counts are those of the reference to the last bit, and the shortest-way cache is queried in
  the same sequence (its remembered ways, hence its answers, are the same);
* :func:`sample` — Monte Carlo trips over the same table, the same uniform per step.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import BudgetExceeded
from ..shortest_ways import choice_weights

SCALAR_CANDIDATES = 8
"""States with at least this many candidates take the scalar rule (numpy sums of 8 or more
numbers are not left to right; such states are rare)."""


class _Grow:
    """A numpy array grown by amortised doubling; ``view`` is its filled part."""

    __slots__ = ("a", "n")

    def __init__(self, dtype, cap: int = 256):
        self.a = np.empty(cap, dtype=dtype)
        self.n = 0

    def extend(self, vals) -> int:
        """Append ``vals``; returns the index of the first."""
        k = len(vals)
        at = self.n
        if at + k > len(self.a):
            new = np.empty(max(2 * len(self.a), at + k), dtype=self.a.dtype)
            new[:at] = self.a[:at]
            self.a = new
        self.a[at:at + k] = vals
        self.n = at + k
        return at

    @property
    def view(self) -> np.ndarray:
        return self.a[: self.n]


class CandidateSets:
    """Candidate sets of (u, U) towards one target in flat arrays (shared by every origin).

    ``start[c]``, ``n[c]``: slice of set c in ``arc``/``d``; ``k[c]``: index of a* in it (-1: empty).
    """

    def __init__(self):
        self.index: dict[tuple[int, int], int] = {}
        self.start = _Grow(np.int64)
        self.n = _Grow(np.int64)
        self.k = _Grow(np.int64)
        self.arc = _Grow(np.int64)
        self.d = _Grow(np.float64)

    def add(self, key: tuple[int, int], arcs: list[int], ds: list[float], k: int) -> int:
        c = self.index[key] = self.n.n
        self.start.extend([self.arc.n])
        self.n.extend([len(arcs)])
        self.k.extend([k])
        self.arc.extend(arcs)
        self.d.extend(ds)
        return c


class StateTable:
    """The states (u, U, b) of the trips from one origin to the decisions' target.

    Per state: ``u``, ``b``, ``used`` (Python int bit mask of sections), ``cs`` (candidate set,
    -1 until first expanded), ``slot`` (first of its candidate slots, -1 until expanded). Per
    slot: ``child`` (state id; -1 the target; -2 not created yet) and ``new`` (the head is
    visited for the first time: none of its sections in U and it is not the origin).
    """

    def __init__(self, net, s: int, t: int):
        self.s, self.t = s, t
        self.head = np.asarray(net.head, dtype=np.int64)
        self.head_l = [int(h) for h in net.head]
        self.bit = [1 << int(x) for x in net.arc_section]
        inc = [0] * net.n_nodes
        for sec in net.sections:
            inc[sec.u] |= 1 << sec.index
            inc[sec.v] |= 1 << sec.index
        self.inc = inc
        self.index: dict[tuple[int, int, int], int] = {}
        self.used: list[int] = []
        self.u = _Grow(np.int64)
        self.b = _Grow(np.int64)
        self.cs = _Grow(np.int64)
        self.slot = _Grow(np.int64)
        self.child = _Grow(np.int64)
        self.new = _Grow(np.bool_)

    def state(self, u: int, used: int, b: int) -> int:
        key = (u, used, b)
        i = self.index.get(key)
        if i is None:
            i = self.index[key] = len(self.used)
            self.used.append(used)
            self.u.extend([u])
            self.b.extend([b])
            self.cs.extend([-1])
            self.slot.extend([-1])
        return i

    def expand(self, ids: np.ndarray, dec) -> np.ndarray:
        """Candidate sets of ``ids``, computed in this order where new (by ``dec.candidates``, so
        the shortest-way cache sees the reference's queries in the reference's order), and the
        child state of every candidate slot (created, not expanded: that needs no ssw)."""
        cs = self.cs.view[ids]
        todo = np.flatnonzero(cs < 0)
        if len(todo):
            sets = dec.sets
            inc, s, t, head, bit = self.inc, self.s, self.t, self.head_l, self.bit
            for j in todo.tolist():
                i = int(ids[j])
                u, used = int(self.u.a[i]), self.used[i]
                c = sets.index.get((u, used))
                if c is None:
                    arcs, ds, k = dec.candidates(u, used)
                    c = sets.add((u, used), arcs, ds, k)
                else:
                    st = int(sets.start.a[c])
                    arcs = sets.arc.a[st:st + int(sets.n.a[c])].tolist()
                self.cs.a[i] = c
                cs[j] = c
                self.new.extend([not (used & inc[head[a]]) and head[a] != s for a in arcs])
                kids = [-1 if head[a] == t else self.state(head[a], used | bit[a], a) for a in arcs]
                self.slot.a[i] = self.child.extend(kids)
        return cs

    def children(self, slots: np.ndarray, owners: np.ndarray, arcs: np.ndarray) -> np.ndarray:
        """Child state of each slot (created where new); -1 where the head is the target."""
        ch = self.child.view[slots]
        todo = np.flatnonzero(ch == -2)
        if len(todo):
            t, head, bit = self.t, self.head_l, self.bit
            for j in todo.tolist():
                a = int(arcs[j])
                x = head[a]
                c = -1 if x == t else self.state(x, self.used[int(owners[j])] | bit[a], a)
                self.child.a[int(slots[j])] = c
                ch[j] = c
        return ch


def decision_probabilities(d: np.ndarray, k: np.ndarray, q_first: np.ndarray, q_other: np.ndarray,
                           wait_weight: np.ndarray) -> np.ndarray:
    """:func:`~robotraffic.loads.congestion.choice_probabilities` of S states with n candidates each.

    Parameters
    ----------
    d, q_other, wait_weight : ndarray (S, n)
        Per state as the scalar function's arguments (d in metres).
    k : ndarray (S,) of int
        Index of a* in each row.
    q_first : ndarray (S,)

    Returns
    -------
    ndarray (S, n)
        Row i equals ``choice_probabilities(d[i], k[i], q_first[i], q_other[i], wait_weight[i])``
        bit for bit: the same products and left-to-right sums (n < 8), element by element.
    """
    S, n = d.shape
    p = np.zeros((S, n))
    if n == 1:
        p[:, 0] = 1.0
        return p
    rows = np.arange(S)
    p[rows, k] = 1.0 - q_first
    live = np.flatnonzero(q_first > 0.0)
    if len(live) == 0:
        return p
    d, k, qf, q_other, w = d[live], k[live], q_first[live], q_other[live], wait_weight[live]
    r = np.arange(len(live))
    cols = np.arange(n - 1)
    others = np.where(cols[None, :] < k[:, None], cols[None, :], cols[None, :] + 1)  # (L, n - 1)
    inv = choice_weights(d[r[:, None], others])  # the paper's 1/d (shortest_ways)
    qo = q_other[r[:, None], others]
    n_o = n - 1
    all_busy = np.ones(len(live))
    for j in range(n_o):
        all_busy = all_busy * qo[:, j]
    pl = p[live]
    for mask in range(1, 1 << n_o):
        pr = np.ones(len(live))
        tot = np.zeros(len(live))
        for j in range(n_o):
            if mask >> j & 1:
                pr = pr * (1.0 - qo[:, j])
                tot = tot + inv[:, j]
            else:
                pr = pr * qo[:, j]
        f = qf * pr / tot  # pr = 0 adds +0.0: the scalar rule's skip
        for j in range(n_o):
            if mask >> j & 1:
                pl[r, others[:, j]] += f * inv[:, j]
    busy = np.flatnonzero(all_busy > 0)
    if len(busy):
        wb = w[busy]
        tot = np.zeros(len(busy))
        for j in range(n):
            tot = tot + wb[:, j]
        c = qf[busy] * all_busy[busy]
        pos = tot > 0
        if pos.any():
            bp = busy[pos]
            pl[bp] += c[pos][:, None] * wb[pos] / tot[pos][:, None]
        if (~pos).any():
            bz = busy[~pos]
            pl[bz, k[bz]] += c[~pos]
    p[live] = pl
    return p


def _first_order(keys: np.ndarray):
    """(unique keys in order of first occurrence, index of each record's key in that list)."""
    uniq, first, inv = np.unique(keys, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    rank = np.empty(len(order), dtype=np.int64)
    rank[order] = np.arange(len(order))
    return uniq[order], rank[inv.ravel()]


def _sum_dict(keys: np.ndarray, vals: np.ndarray, m: int) -> dict:
    """{(b, a): Σ vals} over records with key (b + 1) m + a, summed left to right, keys in order
    of first occurrence (the reference's ``dict.get(key, 0.0) + v``)."""
    if len(keys) == 0:
        return {}
    uniq, idx = _first_order(keys)
    sums = np.bincount(idx, vals, minlength=len(uniq))
    return {(int(key) // m - 1, int(key) % m): v for key, v in zip(uniq.tolist(), sums.tolist())}


def _gather_layer(tab: StateTable, dec, ids: np.ndarray, cs: np.ndarray):
    """Flat candidate slots of the states ``ids`` and their decision probabilities.

    Returns (nc, off, owner, arcs, p, qf, pab, wc, pw, k): per state its number of candidates,
    first flat slot, q(b, a*), P(all occupied), E[wait | all occupied]; per flat slot its state
    position, arc, probability and P(taken after an all-occupied wait).
    """
    sets = dec.sets
    nc = sets.n.view[cs]
    k = sets.k.view[cs]
    start = sets.start.view[cs]
    S = len(ids)
    tot = int(nc.sum())
    owner = np.repeat(np.arange(S), nc)
    off = np.cumsum(nc) - nc
    jj = np.arange(tot) - off[owner]
    cidx = start[owner] + jj
    arcs = sets.arc.view[cidx]
    d = sets.d.view[cidx]
    b = tab.b.view[ids]
    row = b + 1
    srow = row[owner]
    a_star = arcs[off + k]
    q, qa = dec.q, dec.q_alt
    qf = q[row, a_star].astype(float)
    qo = qa[srow, arcs].astype(float)
    rate = dec.rate
    w = (rate[srow, arcs] if rate.ndim == 2 else rate[arcs]).astype(float)
    rf = getattr(dec, "rate_first", None)  # a* as the first section (the fixed point: its own refusal law)
    if rf is not None:
        w[off + k] = rf[row, a_star] if rf.ndim == 2 else rf[a_star]
    if dec.wait_weights:  # measured outcomes of all-occupied waits, where there are any
        ww_all = dec.wait_weights
        a_l, b_l, off_l, nc_l = arcs.tolist(), b.tolist(), off.tolist(), nc.tolist()
        for i in range(S):
            ww = ww_all.get((b_l[i], a_l[off_l[i] + int(k[i])]))
            if ww:
                o = off_l[i]
                wl = [float(ww.get(a, 0.0)) for a in a_l[o:o + nc_l[i]]]
                if sum(wl) > 0:
                    w[o:o + nc_l[i]] = wl
    p = np.empty(tot)
    pab = qf.copy()
    for nv in np.unique(nc).tolist():
        sel = np.flatnonzero(nc == nv)
        idx = off[sel][:, None] + np.arange(nv)[None, :]
        if nv >= SCALAR_CANDIDATES:
            from .congestion import choice_probabilities

            for i, ix in zip(sel.tolist(), idx):
                p[ix] = choice_probabilities(d[ix].tolist(), int(k[i]), float(qf[i]), qo[ix].tolist(), w[ix])
        else:
            p[idx] = decision_probabilities(d[idx], k[sel], qf[sel], qo[idx], w[idx])
        # P(all occupied) = q(b, a*) Π_{c ≠ a*} q'(b, c), left to right
        ks = k[sel]
        v = pab[sel]
        for j in range(nv):
            other = ks != j
            v = np.where(other, v * qo[idx[:, j]], v)
        pab[sel] = v
    wc = np.zeros(S)
    pw = np.zeros(tot)
    busy = np.flatnonzero(pab > 0)
    if len(busy):
        in_busy = np.zeros(S, dtype=bool)
        in_busy[busy] = True
        slot_busy = in_busy[owner]
        if dec.wait_rate is not None:
            wr_all = dec.wait_rate[srow, arcs].astype(float)
            wrf = getattr(dec, "wait_rate_first", None)
            if wrf is not None:
                wr_all[off + k] = wrf[row, a_star]
            wr = wr_all[slot_busy]
            tot_r = _row_sums(wr, owner[slot_busy], S)[busy]
            with np.errstate(divide="ignore"):
                wc[busy] = np.where(tot_r > 0, 1.0 / np.where(tot_r > 0, tot_r, 1.0), math.inf)
        wsum = _row_sums(w[slot_busy], owner[slot_busy], S)
        ob = owner[slot_busy]
        share = pab[ob] * w[slot_busy] / np.where(wsum[ob] > 0, wsum[ob], 1.0)
        at_k = (np.arange(tot)[slot_busy] - off[ob]) == k[ob]
        pw[slot_busy] = np.where(wsum[ob] > 0, share, np.where(at_k, pab[ob], 0.0))
    return nc, off, owner, arcs, p, qf, pab, wc, pw, k


def _row_sums(vals: np.ndarray, owner: np.ndarray, S: int) -> np.ndarray:
    """Σ of each state's slot values, left to right from 0 (Python's ``sum``)."""
    return np.bincount(owner, vals, minlength=S)


def exact(net, s: int, t: int, dec, *, eps: float, max_states: int):
    """Merged-state enumeration of one pair (see the module text). Returns the fields of
    :class:`~robotraffic.loads.congestion.CongestionLoads` as a dict."""
    n_nodes, m = net.n_nodes, net.n_arcs
    tab = dec.table(s)
    head = tab.head
    ids = np.array([tab.state(s, 0, -1)], dtype=np.int64)
    mass = np.array([1.0])
    rec: dict[str, list] = {k: [] for k in ("dk", "dv", "lk", "lv", "ab", "wk", "w0", "w1", "wa", "wv",
                                              "ea", "ek", "ex", "ev", "fn")}
    rec["ex"].append(np.array([s], dtype=np.int64))  # visits[s] = 1 before any step
    rec["ev"].append(np.array([1.0]))
    states = 0
    bound = 0.0
    trips = 0
    while len(ids):
        states += len(ids)
        if states > max_states:
            raise BudgetExceeded(
                f"congestion loads ({net.node_ids[s]}->{net.node_ids[t]}): more than {max_states} states (node, "
                "used set, arrival arc); use method monte-carlo or eps > 0"
            )
        cs = tab.expand(ids, dec)
        empty = dec.sets.n.view[cs] == 0
        if empty.any():  # no way on: the trip stops (cannot happen with finite ssw)
            for v in mass[empty].tolist():
                bound += v
            ids, mass, cs = ids[~empty], mass[~empty], cs[~empty]
            if not len(ids):
                break
        nc, off, owner, arcs, p, qf, pab, wc, pw, k = _gather_layer(tab, dec, ids, cs)
        b = tab.b.view[ids]
        a_star = arcs[off + k]
        rec["dk"].append((b + 1) * m + a_star)
        rec["dv"].append(mass)
        slot_state = np.arange(len(owner)) - off[owner]
        lsel = (qf[owner] > 0) & (slot_state != k[owner])
        if lsel.any():
            o = owner[lsel]
            rec["lk"].append((b[o] + 1) * m + arcs[lsel])
            rec["lv"].append(mass[o] * qf[o])
        busy = pab > 0
        if busy.any():
            mp = mass[busy] * pab[busy]
            rec["ab"].append(mp)
            rec["wk"].append(b[busy] + 1)
            rec["w0"].append(mp)
            rec["w1"].append(mp * wc[busy])
            sb = busy[owner]
            rec["wa"].append(arcs[sb])
            rec["wv"].append(mass[owner[sb]] * pw[sb])
        go = p > 0.0
        eo = owner[go]
        ea = arcs[go]
        cm = mass[eo] * p[go]
        slots = tab.slot.view[ids][eo] + slot_state[go]
        rec["ea"].append(ea)
        rec["ek"].append((b[eo] + 1) * m + ea)
        x = head[ea]
        rec["ex"].append(x)
        rec["ev"].append(cm)
        rec["fn"].append(tab.new.view[slots])
        ch = tab.children(slots, ids[eo], ea)
        at_t = ch < 0
        trips += int(at_t.sum())
        on = ~at_t
        if not on.any():
            break
        uniq, idx = _first_order(ch[on])
        nmass = np.bincount(idx, cm[on], minlength=len(uniq))
        if eps > 0:
            small = nmass < eps
            if small.any():
                for v in nmass[small].tolist():
                    bound += v
                uniq, nmass = uniq[~small], nmass[~small]
        ids, mass = uniq, nmass
    cat = {k: (np.concatenate(v) if v else np.zeros(0)) for k, v in rec.items()}
    ex, ev = cat["ex"].astype(np.int64), cat["ev"]
    visits = np.bincount(ex, ev, minlength=n_nodes)
    fn = cat["fn"].astype(bool)
    fx = ex[1:][fn]
    first = np.bincount(fx, ev[1:][fn], minlength=n_nodes)
    trav = np.bincount(cat["ea"].astype(np.int64), ev[1:], minlength=m)
    waited = np.bincount(cat["wa"].astype(np.int64), cat["wv"], minlength=m)
    all_busy = float(np.bincount(np.zeros(len(cat["ab"]), dtype=np.int64), cat["ab"], minlength=1)[0])
    waits: dict = {}
    if len(cat["wk"]):
        uniq, idx = _first_order(cat["wk"].astype(np.int64))
        s0 = np.bincount(idx, cat["w0"], minlength=len(uniq)).tolist()
        s1 = np.bincount(idx, cat["w1"], minlength=len(uniq)).tolist()
        waits = {int(r) - 1: [v0, v1] for r, v0, v1 in zip(uniq.tolist(), s0, s1)}
    xi = first.copy()
    xi[s] = xi[t] = 1.0
    visits[t] = 1.0
    return dict(
        node_xi=xi, node_visits=visits, arc_traversals=trav, trips_enumerated=trips, states=states, bound=bound,
        turns=_sum_dict(cat["ek"].astype(np.int64), ev[1:], m),
        decisions=_sum_dict(cat["dk"].astype(np.int64), cat["dv"], m),
        alt_looks=_sum_dict(cat["lk"].astype(np.int64), cat["lv"], m),
        all_busy=all_busy, waits=waits, waited=waited,
    )


# ------------------------------------------------------------------------------ compiled enumeration
# Shared with the compiled engine (loads/_congestion_numba.py), which is used when numba is
# there; :func:`exact` above is the fallback (ROBOTRAFFIC_NUMBA=0): the same numbers
# (tests/test_congestion_engine.py compares both with the reference).
# counters in ``cnt``: keys seen of decisions, looks, turns, waits; states; trips
C_DEC, C_LOOK, C_TURN, C_WAIT, C_STATES, C_TRIPS = 0, 1, 2, 3, 4, 5


def _np_sum(w, n):
    """numpy's sum of w[0:n] (``ndarray.sum``): left to right below 8 terms, else 8 partial sums."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += w[i]
        return res
    r0, r1, r2, r3, r4, r5, r6, r7 = w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7]
    i = 8
    while i < n - (n % 8):
        r0 += w[i]
        r1 += w[i + 1]
        r2 += w[i + 2]
        r3 += w[i + 3]
        r4 += w[i + 4]
        r5 += w[i + 5]
        r6 += w[i + 6]
        r7 += w[i + 7]
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += w[i]
        i += 1
    return res


class _Buffers:
    """Dense accumulators of one table, kept zero between enumerations (only touched entries reset)."""

    def __init__(self, m: int, n_nodes: int):
        km = (m + 1) * m
        self.dv, self.lv, self.tv = np.zeros(km), np.zeros(km), np.zeros(km)
        self.dseen, self.lseen, self.tseen = (np.zeros(km, np.int8) for _ in range(3))
        self.dorder, self.lorder, self.torder = (np.zeros(km, np.int64) for _ in range(3))
        self.wv = np.zeros((m + 1, 2))
        self.wseen = np.zeros(m + 1, np.int8)
        self.worder = np.zeros(m + 1, np.int64)
        self.scratch = [np.zeros(max(1, m)) for _ in range(4)]
        self.busy = False  # taken by an enumeration that has not yet cleared it (the compiled driver's sharing)


def _take_dict(vals: np.ndarray, seen: np.ndarray, order: np.ndarray, count: int, m: int) -> dict:
    keys = order[:count]
    out = {(key // m - 1, key % m): v for key, v in zip(keys.tolist(), vals[keys].tolist())}
    vals[keys] = 0.0
    seen[keys] = 0
    return out


def _dense_wait_weights(dec, m: int):
    ww = dec.wait_weights
    if not ww:
        return np.full(1, -1, np.int64), np.zeros((1, 1)), False
    items = [(key, d) for key, d in ww.items() if d]
    key_of = np.full((m + 1) * m, -1, np.int64)
    tab = np.zeros((max(1, len(items)), m))
    for r, ((b, a), d) in enumerate(items):
        key_of[(b + 1) * m + a] = r
        for c, v in d.items():
            tab[r, c] = float(v)
    return key_of, tab, True
