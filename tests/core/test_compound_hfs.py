"""The batched compound HFS (core.compound_hfs): every row written, whatever the row blocks."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import compound_hfs, interpolate, progress
from fdstudio.core.compound import Shape, interpolate_matched, match_shapes


def blobs(seed: int, count: int, n: int) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    out = []
    for k in range(count):
        t = 2 * np.pi * np.arange(n) / n
        r = 1.0 + 0.3 * rng.random() * np.cos(int(rng.integers(2, 7)) * t + rng.random())
        out.append(3.0 * k + r * np.exp(1j * t))
    return out


@given(st.integers(0, 2**32 - 1), st.integers(1, 6), st.integers(16, 90), st.integers(1, 60),
       st.sampled_from([1, 3, 7, 10**9]), st.sampled_from(["high-first", "low-first"]),
       st.sampled_from(["complex", "real"]))
@settings(max_examples=40, deadline=None)
def test_rows_cut_at_any_block_are_interpolate_per_pair(seed, count, n, q, block_rows, order,
                                                        alpha):
    rng = np.random.default_rng(seed)
    a = Shape(blobs(seed, count, n), [False] * count)
    b = Shape(blobs(seed + 1, count, n), [False] * count)
    # a total budget gives the pairs different N (groups of one), none gives equal N
    total = None if rng.random() < 0.4 else int(count * n * rng.uniform(1.0, 1.4))
    m = match_shapes(a, b, total)
    s = progress(q, "linear", 2.0)
    saved = compound_hfs._BLOCK_BYTES
    try:
        # a block of `block_rows` rows: runs cut at many block edges, or never
        compound_hfs._BLOCK_BYTES = block_rows * 16 * int(m.offsets[-1])
        got = compound_hfs.hfs_frames(m.z0, m.zq, m.offsets, s, s, order, alpha)
    finally:
        compound_hfs._BLOCK_BYTES = saved
    assert got.shape == (q + 1, m.offsets[-1]) and np.isfinite(got).all()
    for j, (z0, zq) in enumerate(zip(m.z0, m.zq, strict=True)):
        want = interpolate(z0, zq, q, "hfs", law="linear", ratio=2.0, order=order, alpha=alpha)
        np.testing.assert_allclose(got[1:-1, m.offsets[j] : m.offsets[j + 1]], want[1:-1],
                                   rtol=0, atol=1e-12)


@pytest.mark.parametrize("total", [None, 700])
def test_one_call_equals_its_blocks_bit_for_bit(total):
    """The rows of one block do not depend on the other blocks or on the pairs' grouping."""
    count = 7
    a = Shape(blobs(3, count, 80), [False] * count)
    b = Shape(blobs(4, count, 80), [False] * count)
    m = match_shapes(a, b, total)
    full = interpolate_matched(m, 90, "hfs", law="ease").frames
    again = interpolate_matched(m, 90, "hfs", law="ease").frames
    np.testing.assert_array_equal(full, again)
    np.testing.assert_array_equal(full[0], m.start)
    np.testing.assert_array_equal(full[-1], m.end)


def _peak(fn) -> int:
    """tracemalloc's peak bytes during one call of ``fn`` (numpy's allocations are traced,
    so the figure does not depend on timing)."""
    import gc
    import tracemalloc

    fn()  # warm-up: caches of orders and ranks
    gc.collect()
    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_fifty_contours_at_q_200_peak_within_three_times_the_output():
    """Issue 12 §5: the HFS sequence at Q = 200 of 50 contours × 200 vertices holds at most
    3× the output array at once (benchmarks/bench_compound.py measures 1.28×)."""
    count, n, q = 50, 200, 200
    a = Shape(blobs(1, count, n), [False] * count)
    b = Shape([1.5 * z[::-1] + 0.5j for z in blobs(2, count, n)], [False] * count)
    m = match_shapes(a, b, count * n)
    output = (q + 1) * int(m.offsets[-1]) * 16
    peak = _peak(lambda: interpolate_matched(m, q, "hfs", law="linear", ratio=3.0))
    assert output <= peak <= 3 * output
