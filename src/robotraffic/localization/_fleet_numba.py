"""The compiled error-state kernel (numba): :func:`~.fleet.event_step` over scalars, robot by robot.

Imported only when the fleet's error states are computed with numba selected
(:func:`~.fleet.kernel_name`), never at package import. The maths is not written here:
:func:`~.fleet.event_step` and the entrywise functions it calls (:func:`~.odometry.straight_step`,
:func:`~.odometry.paper_step`, :func:`~.fixes.ekf_two_ranges`, :func:`~.fixes.reset_two_ranges`)
are registered as jitable, so numba compiles the very source NumPy runs; only
:func:`~.elementwise.select` gets a scalar implementation. Compiled on first use and cached
(``cache=True``, in ``__pycache__`` beside this file). numba invalidates a cache only when
*this* file changes, so the kernel's cache name carries a hash of the sources it compiles.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numba
from numba.extending import overload, register_jitable

from . import elementwise, fixes, fleet, odometry

for _fn in (odometry.straight_step, odometry.paper_step, fixes.ekf_two_ranges, fixes.reset_two_ranges,
            fleet.event_step):
    register_jitable(_fn)


@overload(elementwise.select)
def _select_scalar(cond, x, y):
    def impl(cond, x, y):
        return x if cond else y

    return impl


def _sources_hash() -> str:
    here = Path(__file__).parent
    h = hashlib.sha1()
    for name in ("elementwise.py", "fixes.py", "odometry.py", "fleet.py", "_fleet_numba.py"):
        h.update((here / name).read_bytes())
    return h.hexdigest()[:12]


def _advance_chunk(r_first, r_count, j0, j1, e_ds, e_c, e_s, e_tv, e_first, e_tf, e_tbx, e_tby, e_h, e_end,
                   e_pass, h1x, h1y, h2x, h2y, r1t, r2t, v1t, v2t, noise, state, consts, rec, ev_across, ev_mu,
                   keep_events):
    step = fleet.event_step
    n_rob = state.shape[1]
    for r in range(n_rob):
        st = (state[0, r], state[1, r], state[2, r], state[3, r], state[4, r], state[5, r], state[6, r],
              state[7, r], state[8, r], state[9, r], state[10, r], state[11, r], state[12, r], state[13, r],
              state[14, r], state[15, r], state[16, r], state[17, r], state[18, r])
        base = r_first[r]
        for j in range(j0, min(j1, r_count[r])):
            e = base + j
            hid = e_h[e]
            q = j - j0
            st, across, mu = step(st, e_ds[e], e_c[e], e_s[e], e_tv[e], e_first[e], e_tf[e], e_tbx[e], e_tby[e],
                                  h1x[hid], h1y[hid], h2x[hid], h2y[hid], r1t[hid], r2t[hid], v1t[hid], v2t[hid],
                                  noise[q, 0, r], noise[q, 1, r], noise[q, 2, r], noise[q, 3, r], noise[q, 4, r],
                                  noise[q, 5, r], consts)
            if keep_events:
                ev_across[e] = across
                ev_mu[e] = mu
            if e_end[e]:
                p = e_pass[e]
                for i in range(9):
                    rec[p, i] = st[i]
                rec[p, 9] = st[18]
                rec[p, 10] = across
        for i in range(19):
            state[i, r] = st[i]


_advance_chunk.__qualname__ = _advance_chunk.__name__ = f"_advance_chunk_{_sources_hash()}"
_kernel = numba.njit(cache=True)(_advance_chunk)


def advance_chunk(ev, j0, j1, noise, state, consts, rec, ev_across, ev_mu, keep_events) -> None:
    """Events j0..j1 of every robot (the compiled counterpart of ``fleet._advance_chunk_numpy``)."""
    _kernel(ev.r_first, ev.r_count, j0, j1, ev.ds, ev.c, ev.s, ev.tv, ev.first, ev.tf, ev.tbx, ev.tby, ev.h, ev.end,
            ev.pass_, ev.h1x, ev.h1y, ev.h2x, ev.h2y, ev.r1, ev.r2, ev.v1, ev.v2, noise, state,
            tuple(float(c) if not isinstance(c, bool) else c for c in consts), rec, ev_across, ev_mu,
            bool(keep_events))
