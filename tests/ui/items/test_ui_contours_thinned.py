"""contours.thinned, vectorised across contours, keeps exactly the vertices the
per-contour loop kept (every step-th of each contour from its first), so the onion skin's
ghosts draw the same pixels."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio.ui.items.contours import thinned


def _per_contour(z, offsets, most):
    o = [int(v) for v in offsets]
    if z.size <= most:
        return z, tuple(o)
    n = max(int(z.size), 1)
    parts, out = [], [0]
    for a, b in zip(o[:-1], o[1:], strict=True):
        c = z[a:b]
        keep = max(4, most * c.size // n)
        if c.size > keep:
            c = c[:: -(-c.size // keep)]
        parts.append(c)
        out.append(out[-1] + c.size)
    return np.concatenate(parts), tuple(out)


@pytest.mark.parametrize("seed", range(40))
def test_thinned_keeps_the_vertices_of_the_per_contour_loop(seed):
    rng = np.random.default_rng(seed)
    count = int(rng.integers(1, 80))
    sizes = rng.integers(3, 8, count) if seed % 3 == 0 else rng.integers(1, 400, count)
    if seed % 5 == 0:
        sizes[0] = 6000  # one large contour among small ones
    o = np.concatenate([[0], np.cumsum(sizes)])
    z = rng.normal(size=o[-1]) + 1j * rng.normal(size=o[-1])
    most = int(rng.integers(1, 4000))
    want, want_o = _per_contour(z, o, most)
    got, got_o = thinned(z, tuple(int(v) for v in o), most)
    assert got_o == want_o
    np.testing.assert_array_equal(got, want)


def test_thinned_leaves_a_small_frame_as_it_is():
    z = np.arange(10) + 0j
    got, o = thinned(z, (0, 4, 10), 1024)
    assert got is z and o == (0, 4, 10)
