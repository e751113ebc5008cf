"""The one-integer key of ``kernel.merge_children`` against its general path (byte strings).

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
