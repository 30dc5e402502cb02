"""screen.drop_flat: the vertices within ``tol`` pixels of their neighbours' chord are
dropped, the drawn polyline stays within ``passes × tol`` of every vertex, and ends,
fixed vertices and turns back are kept."""

from __future__ import annotations

import numpy as np
import pytest

from fdstudio.ui.items.screen import drop_flat


def _segments_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = b - a
    t = np.clip(((p[:, None] - a[None, :]) * np.conj(d)[None, :]).real
                / np.maximum(np.abs(d) ** 2, 1e-300)[None, :], 0.0, 1.0)
    return np.abs(a[None, :] + t * d[None, :] - p[:, None]).min(axis=1)


@pytest.mark.parametrize(("tol", "passes"), [(0.25, 1), (0.25, 2), (0.5, 3)])
def test_the_polyline_stays_within_passes_times_tol_of_every_vertex(tol, passes):
    rng = np.random.default_rng(5)
    t = np.linspace(0, 2 * np.pi, 3000)
    z = 120 * np.exp(1j * t) * (1 + 0.3 * np.sin(7 * t)) + 200 + 200j
    z = z + rng.normal(scale=0.05, size=z.size) + 1j * rng.normal(scale=0.05, size=z.size)
    idx = drop_flat(z.real, z.imag, np.arange(z.size), tol, passes)
    assert idx[0] == 0 and idx[-1] == z.size - 1 and np.all(np.diff(idx) > 0)
    assert idx.size < 0.8 * z.size
    kept = z[idx]
    assert _segments_distance(z, kept[:-1], kept[1:]).max() <= passes * tol + 1e-9


def test_a_line_keeps_its_ends_and_fixed_vertices_and_turns_back():
    x = np.arange(11, dtype=float)
    y = np.zeros(11)
    fixed = np.zeros(11, dtype=bool)
    fixed[5] = True
    idx = drop_flat(x, y, np.arange(11), 0.25, passes=4, fixed=fixed)
    assert idx[0] == 0 and idx[-1] == 10 and 5 in idx
    assert idx.size < 11
    # a hairpin: vertex 2 lies on the line through its neighbours, beyond them: kept
    x2, y2 = np.array([0.0, 1.0, 3.0, 2.0, 2.0]), np.array([0.0, 0.0, 0.0, 0.0, 5.0])
    assert 2 in drop_flat(x2, y2, np.arange(5), 0.25, passes=2)


def test_a_subset_of_the_indices_given():
    t = np.linspace(0, 2 * np.pi, 500)
    z = 50 * np.exp(1j * t)
    given = np.arange(0, 500, 3)
    idx = drop_flat(z.real, z.imag, given, 0.25, passes=2)
    assert np.isin(idx, given).all() and idx[0] == given[0] and idx[-1] == given[-1]
