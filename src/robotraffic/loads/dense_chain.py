"""The fundamental matrix of a small absorbing chain, dense (numpy only, no scipy import).

:func:`robotraffic.loads.markov.markov_loads` factors I - Q with SuperLU (scipy.sparse.linalg)
and gets the diagonal blocks N[B, B] by a block-tridiagonal recursion. On a chain of at most
:data:`DENSE_MAX_STATES` states (the rule comparison of a small network's summary: the 5 × 5
grid's no-backtrack chain has 81) one dense inverse N = (I - Q)⁻¹ is cheaper than importing
scipy.sparse and its linalg (≈ 0.25 s of start-up), and gives every quantity at once:

* expected visits of state j from the start s: y_j = N[s, j];
* the diagonal blocks N[B, B] of the visit probabilities (``markov.py``: N[s, B] = fᵀ N[B, B]).

The numbers are those of the sparse path up to rounding (a different elimination order):
``tests/test_dense_chain.py`` checks them against it to 1e-12 relative on random networks and
the bundled scenarios, zeros exactly where the sparse path has them. Which path runs depends
on the chain's size only, never on what the process imported before, so a network's loads are
the same bytes in every command.
"""

from __future__ import annotations

import numpy as np

__all__ = ["DENSE_MAX_STATES", "fundamental_matrix", "reachable_states"]

DENSE_MAX_STATES = 256
"""Chains of at most this many states are solved dense (k³ ≈ 1.7·10⁷ operations at most)."""


def reachable_states(n_states: int, rows: np.ndarray, cols: np.ndarray, start: int) -> np.ndarray:
    """Boolean (n_states,): the states reachable from ``start`` along transitions rows → cols
    (breadth-first); N[start, j] is exactly 0 for every other j."""
    succ: list[list[int]] = [[] for _ in range(n_states)]
    for r, c in zip(rows.tolist(), cols.tolist()):
        succ[r].append(c)
    seen = np.zeros(n_states, dtype=bool)
    seen[start] = True
    frontier = [start]
    while frontier:
        nxt = []
        for s in frontier:
            for c in succ[s]:
                if not seen[c]:
                    seen[c] = True
                    nxt.append(c)
        frontier = nxt
    return seen


def fundamental_matrix(n_states: int, rows: np.ndarray, cols: np.ndarray, probs: np.ndarray) -> np.ndarray:
    """N = (I - Q)⁻¹ of the chain with transitions Q[rows, cols] = probs (absorbing states
    have no row entries), dense.

    Parameters
    ----------
    n_states : int
        k, at most :data:`DENSE_MAX_STATES` in practice.
    rows, cols : ndarray (T,) of int
        Transition ends; probs (T,) their probabilities (each transient row sums to 1 with
        the absorption).

    Returns
    -------
    ndarray (k, k)
        N[i, j] = expected visits of state j starting from state i (the start counted once).
    """
    a = np.eye(n_states)
    np.subtract.at(a, (rows, cols), probs)  # I - Q; duplicate transitions add, as in a sparse matrix
    return np.linalg.inv(a)
