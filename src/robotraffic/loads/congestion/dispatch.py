"""Fleet mode: the empty trips of the simulation's dispatch (the nearest idle robot), for the fixed point."""

from __future__ import annotations

import numpy as np

from ...network import RoadNetwork

EMPTY_EPS = 1e-6  # a dock no task starts from: robots pile up there (w = π_d / ε) unless the nearest rule empties it
EMPTY_ITER = 200  # iterations of the idle robots' placement weights (`empty_trip_shares`)
# idle robots placed at most (`empty_trip_shares`): with k idle among M docks a task finds its origin empty
# about (M − 1) / (k + M − 1) of the time (equal shares), so beyond a few hundred the empty trips are few and
# the cost (k² per convolution) is not worth it
EMPTY_KMAX = 300


def empty_trip_shares(net: RoadNetwork, pairs: list[tuple[str, str, float]], robots: int,
                      offered_load: float, state: dict | None = None) -> dict[tuple[str, str], float]:
    """Fleet mode without a backlog: per task, the probability of an empty trip d → o (d ≠ o) under the
    simulation's dispatch (`FleetSimulation._fleet_arrivals`): a task that finds robots idle goes to the idle
    robot nearest its origin o (shortest way, ties by robot id); one that finds all busy waits and goes, first
    come first served, to the robot that frees first, which stands at the destination of its last task.

    Where the idle robots stand: every task takes one from a dock (its origin's, when one stands there) and
    leaves it at its destination, so the idle robots' numbers n_x at the docks are a zero-range process; with
    the task's robot taken from its origin it has the product-form law P(n) ∝ Π_x w_x^{n_x} over the ways of
    placing the k idle robots, w_x = π_d(x) / π_o(x) (destination over origin share: where robots are left
    more often than taken they pile up; with equal shares every placement is equally likely — not the
    binomial placement of independent robots, which puts a robot at most docks). The number k idle that a
    task finds follows the M/M/N law of N = ``robots`` with the offered load A = task rate × mean task cycle
    (robot-seconds per second): P(j busy) ∝ A^j / j! for j < N, and k = 0 with the rest (A^N / N! · N / (N − A)).

    With k idle, the chance that every dock of a set S is empty is h_k(w over the docks outside S) / h_k(w)
    (h_k the complete homogeneous symmetric polynomial of degree k); the nearest robot stands at distance
    level D_l from o (the docks at that shortest-way distance) with P(the nearer docks empty) − P(the nearer
    and level l empty), at dock d of the level in proportion to w_d; none is needed at o itself. With k = 0
    it stands at d with probability π_d (the one that frees first). The nearest-robot rule (a task whose origin
    is empty takes a robot from elsewhere) enters the placement by iteration: w_x = (robots left at x per task)
    / (robots taken from x per task given some stand there), the latter from the placement law itself — for a
    dock no task starts from, the rule is its only way out. The approximation: the product form itself
    (exact for the zero-range process without the rule), checked against a Monte Carlo of the dispatch
    (tests/test_stranger7.py). ``state``: a dict that keeps the placement weights from call to call (the
    fixed point's iterates change the offered load a little each time: a warm start).

    Returns ``{(d, o): probability per task}``; the missing mass is the tasks whose robot stood at o.
    """
    from ...shortest_ways import target_tree

    w0 = state.get("w") if state is not None else None  # the placement weights of the last call: a warm start
    orig: dict[str, float] = {}
    dest: dict[str, float] = {}
    for a, b, sh in pairs:
        orig[a] = orig.get(a, 0.0) + sh
        dest[b] = dest.get(b, 0.0) + sh
    n = int(robots)
    if offered_load >= n or n < 1:
        law = {0: 1.0}
    else:
        terms = [1.0]
        for j in range(1, n + 1):
            terms.append(terms[-1] * offered_load / j)
            if j > offered_load and terms[-1] < 1e-300:  # the rest vanish (a fleet far larger than its load)
                break
        busy_all = len(terms) == n + 1
        queued = terms[n] * n / (n - offered_load) if busy_all else 0.0
        tot = sum(terms[:n]) + queued
        law = {n - j: terms[j] / tot for j in range(min(n, len(terms)))}
        law[0] = law.get(0, 0.0) + queued / tot
    if max(law) > EMPTY_KMAX:  # more idle robots than that are placed as EMPTY_KMAX (their empty trips are few)
        capped: dict[int, float] = {}
        for k, pk in law.items():
            capped[min(k, EMPTY_KMAX)] = capped.get(min(k, EMPTY_KMAX), 0.0) + pk
        law = capped
    docks = sorted(dest, key=lambda x: net.index[x])  # idle robots stand where tasks end
    ks = [k for k in law if k > 0]
    kmax = max(ks, default=0)

    powers = np.arange(kmax + 1)

    def h(weights: np.ndarray) -> np.ndarray:
        """h_0 … h_kmax of ``weights`` (h_k = Σ over placements of k robots of Π w^n): the coefficients of
        Π_x 1 / (1 − w_x z), one geometric series x^j at a time."""
        out_ = np.zeros(kmax + 1)
        out_[0] = 1.0
        for x in weights:
            out_ = np.convolve(out_, float(x) ** powers)[: kmax + 1]
        return out_

    geo = {}
    for o_ in orig:
        h0 = target_tree(net, net.index[o_]).h0
        dist = np.array([round(float(h0[net.index[x]]), 9) for x in docks])
        levels = sorted(set(dist.tolist()))
        geo[o_] = (dist, levels, [np.flatnonzero(dist == lv) for lv in levels])

    def serving(w: np.ndarray, h_all: np.ndarray) -> dict:
        """o -> array (docks, k): P(the robot for a task at o is taken from dock x | k idle), k = 0 … kmax."""
        res_: dict = {}
        for o_, (dist, levels, at_level) in geo.items():
            # P(every dock nearer than level l empty) = h_k(docks of level ≥ l) / h_k(all): the farthest first
            far = [np.zeros(kmax + 1) for _ in range(len(levels) + 1)]
            far[-1][0] = 1.0
            for li in range(len(levels) - 1, -1, -1):
                acc = far[li + 1]
                for ix in at_level[li]:
                    acc = np.convolve(acc, float(w[ix]) ** powers)[: kmax + 1]
                far[li] = acc
            take = np.zeros((len(docks), kmax + 1))
            for li, at in enumerate(at_level):
                wl = w[at].sum()
                if wl > 0:
                    nearest = np.divide(far[li] - far[li + 1], h_all, out=np.zeros(kmax + 1), where=h_all > 0)
                    take[at] += np.outer(w[at] / wl, nearest)
            res_[o_] = take
        return res_

    # the weights: w_x = (robots left at x per task) / (robots taken from x per task, when some stand there),
    # the nearest-robot rule included by iterating (a dock no task starts from is emptied by it alone)
    pd_arr = np.array([dest[x] for x in docks])
    if w0 is not None and len(w0) == len(docks):
        w = np.asarray(w0, dtype=float).copy()
    else:
        w = pd_arr / np.maximum(np.array([orig.get(x, 0.0) for x in docks]), EMPTY_EPS)
        w /= w.max()
    if ks:
        p_idle = np.array([law.get(k, 0.0) for k in range(kmax + 1)])  # P(k idle), k ≥ 1
        p_idle[0] = 0.0
        for _ in range(EMPTY_ITER):
            h_all = h(w)
            take = serving(w, h_all)
            taken = sum(po * (take[o_] @ p_idle) for o_, po in orig.items())
            held = np.array([p_idle @ (1.0 - np.divide(h(np.delete(w, ix)), h_all, out=np.ones(kmax + 1),
                                                    where=h_all > 0)) for ix in range(len(docks))])
            mu = np.divide(taken, held, out=np.full(len(docks), EMPTY_EPS), where=held > 0)
            new_w = pd_arr / np.maximum(mu, EMPTY_EPS)
            new_w /= new_w.max()
            done = np.allclose(new_w, w, rtol=1e-6, atol=1e-9)
            w = 0.5 * w + 0.5 * new_w
            if done:
                break
    if state is not None:
        state["w"] = w
    take = serving(w, h(w)) if ks else {}
    out: dict[tuple[str, str], float] = {}
    for o_, po in orig.items():
        for k, pk in law.items():
            if pk <= 0:
                continue
            for ix, d_ in enumerate(docks):
                if d_ == o_:
                    continue  # a robot already at the origin drives no empty trip
                pr = take[o_][ix, k] if k > 0 else dest[d_]
                if pr > 0:
                    out[(d_, o_)] = out.get((d_, o_), 0.0) + po * pk * pr
    return out
