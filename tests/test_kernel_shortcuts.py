"""Shortcuts of loads/kernel.py against their general paths: the one-integer key of
``merge_children`` (against byte strings) and the unpackbits read of blocked arcs (against Dijkstra).

The order of the merged children fixes the order of every later float sum of the enumeration,
so the shortcut must give the very same (count, first index, inverse), not just the same sets.
"""

from __future__ import annotations

import numpy as np

from robotraffic.loads import kernel


def _general(cmask, x):
    key = np.concatenate([cmask, x[:, None].astype(np.uint64)], axis=1)
    kview = np.ascontiguousarray(key).view(np.dtype((np.void, key.dtype.itemsize * key.shape[1]))).ravel()
    ukeys, first_idx, inv = np.unique(kview, return_index=True, return_inverse=True)
    return len(ukeys), first_idx, inv


def test_one_word_masks_merge_as_byte_strings_do():
    rng = np.random.default_rng(5)
    for trial in range(400):
        c = int(rng.integers(1, 3000))
        bits = int(rng.integers(1, 57))
        masks = rng.integers(0, 2 ** bits, c, dtype=np.uint64)
        masks = np.where(rng.random(c) < 0.6, masks[rng.integers(0, max(c // 4, 1), c)], masks)  # many repeats
        x = rng.integers(0, int(rng.integers(1, 256)), c).astype(np.int64)
        x = np.where(rng.random(c) < 0.5, x, x[0])
        got = kernel.merge_children(masks[:, None], x)
        want = _general(masks[:, None], x)
        assert got[0] == want[0] and np.array_equal(got[1], want[1]) and np.array_equal(got[2], want[2]), trial


def test_masks_outside_the_shortcut_take_the_general_path():
    rng = np.random.default_rng(6)
    top = np.array([1 << 60, 1 << 60, 3], dtype=np.uint64)[:, None]  # the top byte in use
    two_words = rng.integers(0, 2 ** 40, (50, 2), dtype=np.uint64)
    for cmask, x in ((top, np.array([1, 1, 2])), (two_words, rng.integers(0, 25, 50)),
                     (np.array([[5], [5]], dtype=np.uint64), np.array([300, 300]))):
        got, want = kernel.merge_children(cmask, x), _general(cmask, x)
        assert got[0] == want[0] and np.array_equal(got[1], want[1]) and np.array_equal(got[2], want[2])


def test_blocked_arcs_of_multi_word_masks_bit_for_bit():
    """batch_ssw reads each query's blocked arcs from the masks' bytes (unpackbits): on networks of
    more than 64 sections or nodes (two-word masks) its answers are scipy's Dijkstra on the network
    without the blocked sections, bit for bit, as on one-word ones (test_lean_loads)."""
    from robotraffic.generators import grid_document
    from robotraffic.network import RoadNetwork
    from robotraffic.scenario import parse_scenario

    rng = np.random.default_rng(23)
    d = grid_document(7, 7)  # 84 sections, 49 nodes
    for e in d["network"]["edges"]:
        e["weight"] = {"forward": float(rng.uniform(0.3, 3.0)), "backward": float(rng.uniform(0.3, 3.0))}
    net = RoadNetwork(parse_scenario(d))
    for target in (0, 24, 48):
        ra = kernel.rule_arrays(net, "edge-simple", target)
        assert ra.words == 2
        c = 300
        masks = np.zeros((c, 2), dtype=np.uint64)
        blocked_sets = []
        for i in range(c):
            bits = rng.choice(net.n_sections, size=int(rng.integers(0, 30)), replace=False)
            for b in bits:
                masks[i, b // 64] |= np.uint64(1) << np.uint64(b % 64)
            blocked_sets.append([int(b) for b in bits])
        sources = rng.integers(0, net.n_nodes, c)
        got = kernel.batch_ssw(ra, masks, sources)
        for i in range(c):
            assert got[i] == net.distances_to(target, blocked_sets[i])[sources[i]], (target, i)
