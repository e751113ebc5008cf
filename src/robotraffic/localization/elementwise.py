"""The one helper that lets the error-state maths run on NumPy arrays and, compiled, on scalars.

The per-robot error state of the fleet (:mod:`.fleet`) is written once, as plain arithmetic
on its entries. Run by NumPy, every entry is an array over robots; compiled by numba
(:mod:`._fleet_numba`), every entry is one robot's float. The only construct the two do not
share is the elementwise choice, so it is spelt :func:`select`: ``np.where`` here, and a
scalar ``x if cond else y`` in the compiled kernel (registered there as a numba overload).
Plain ``+ − × ÷``, ``np.sqrt`` and ``np.maximum`` round identically in both, so the two paths
give the same numbers bit for bit (tested).
"""

from __future__ import annotations

import numpy as np

__all__ = ["select"]


def select(cond, x, y):
    """``x`` where ``cond``, else ``y``, elementwise (``np.where``; a scalar branch when compiled)."""
    return np.where(cond, x, y)
