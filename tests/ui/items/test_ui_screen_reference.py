"""screen.visible_polyline, drop_flat and to_pixels pick exactly the vertices (and give
exactly the pixel coordinates) of their rules written out plainly: a first visit of a
scrubbed frame is drawn with the same vertices however the helpers compute them."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtGui import QTransform

from fdstudio.ui.items.screen import drop_flat, to_pixels, visible_polyline


def _visible_reference(px, py, rect, cell, margin, fixed):
    """visible_polyline's rule, one boolean mask and one gather an edge."""
    n = px.size
    idx = np.arange(n)
    if n <= 3 or not cell > 0:
        return idx
    x0, y0, x1, y1 = rect[0] - margin, rect[1] - margin, rect[2] + margin, rect[3] + margin
    with np.errstate(invalid="ignore"):
        # an edge is looked at when the minimum or maximum lies beyond it (a NaN one: not)
        for coord, beyond, wide in ((px, lambda v: v < x0, px.min() < x0),
                                    (px, lambda v: v > x1, px.max() > x1),
                                    (py, lambda v: v < y0, py.min() < y0),
                                    (py, lambda v: v > y1, py.max() > y1)):
            if not wide:
                continue
            out = beyond(coord[idx])
            if idx.size <= 3 or not out.any():
                continue
            keep = np.ones(idx.size, dtype=bool)
            keep[1:-1] = ~(out[:-2] & out[1:-1] & out[2:])
            if fixed is not None:
                keep |= fixed[idx]
            idx = idx[keep]
        if idx.size <= 3:
            return idx
        qx, qy = np.floor(px[idx] / cell), np.floor(py[idx] / cell)
    same = (qx[1:] == qx[:-1]) & (qy[1:] == qy[:-1])
    keep = np.ones(idx.size, dtype=bool)
    keep[1:-1] = ~(same[:-1] & same[1:])
    if fixed is not None:
        keep |= fixed[idx]
    return idx[keep]


def _drop_flat_reference(px, py, idx, tol, passes, fixed):
    """drop_flat's rule: every inner vertex tested, then every other place let go."""
    for k in range(passes):
        if idx.size <= 3:
            break
        x, y = px[idx], py[idx]
        ax, ay = x[:-2], y[:-2]
        dx, dy = x[2:] - ax, y[2:] - ay
        cx, cy = x[1:-1] - ax, y[1:-1] - ay
        l2 = dx * dx + dy * dy
        dot = cx * dx + cy * dy
        cross = dx * cy - dy * cx
        with np.errstate(invalid="ignore"):
            flat = (l2 > 0) & (dot >= 0) & (dot <= l2) & (cross * cross <= tol * tol * l2)
        flat[(k % 2)::2] = False
        if fixed is not None:
            flat &= ~fixed[idx[1:-1]]
        keep = np.ones(idx.size, dtype=bool)
        keep[1:-1] = ~flat
        idx = idx[keep]
    return idx


def _polylines(seed: int):
    rng = np.random.default_rng(seed)
    for trial in range(240):
        n = int(rng.integers(0, 600))
        t = np.linspace(0, 2 * np.pi, n)
        kind = trial % 4
        if kind == 0:  # scattered, much of it outside the view
            px, py = rng.normal(200, 150, n), rng.normal(200, 150, n)
        elif kind == 1:  # a noisy outline, dense on screen
            px = 200 + 180 * np.cos(t) * (1 + 0.3 * np.sin(5 * t)) + rng.normal(0, 0.1, n)
            py = 200 + 180 * np.sin(t) + rng.normal(0, 0.1, n)
        elif kind == 2:  # on quarter pixels: vertices on cell edges, repeated vertices
            px = np.round(rng.normal(100, 30, n) * 4) / 4
            py = np.round(rng.normal(100, 30, n) * 4) / 4
        else:  # a random walk: runs in one cell
            px = np.cumsum(rng.normal(0, 0.3, n)) + 50
            py = np.cumsum(rng.normal(0, 0.3, n)) + 50
        if trial % 11 == 0 and n:
            px[n // 2] = np.nan
        fixed = rng.random(n) < 0.05 if trial % 3 else None
        rect = (0.0, 0.0, float(rng.integers(50, 500)), float(rng.integers(50, 500)))
        yield px, py, fixed, rect, (0.5, 1.0, 2.0)[trial % 3]


@pytest.mark.parametrize("seed", [1, 2])
def test_visible_polyline_and_drop_flat_keep_the_vertices_of_their_rules(seed):
    for px, py, fixed, rect, cell in _polylines(seed):
        keep = visible_polyline(px, py, rect, cell, fixed=fixed)
        np.testing.assert_array_equal(
            keep, _visible_reference(px, py, rect, cell, 8.0, fixed))
        for tol, passes in ((0.25, 2), (0.5, 3), (0.1, 1)):
            np.testing.assert_array_equal(
                drop_flat(px, py, keep, tol, passes, fixed),
                _drop_flat_reference(px, py, keep, tol, passes, fixed))


def test_to_pixels_of_a_view_that_does_not_rotate_is_the_affine_map():
    rng = np.random.default_rng(4)
    for k in range(60):
        z = rng.normal(0, 10.0 ** (k % 7 - 3), 500) + 1j * rng.normal(0, 10.0 ** (k % 5), 500)
        z[:4] = [0.0, -0.0, 1e-300, -5.0 + 2.0j]
        for tr in (QTransform(rng.normal(0, 50), 0.0, 0.0, -rng.normal(0, 50),
                              rng.normal(0, 500), rng.normal(0, 500)),
                   QTransform(3.0, 0.5, -0.25, 2.0, 7.0, -1.0)):
            px, py = to_pixels(z, tr)
            x, y = z.real, z.imag
            np.testing.assert_array_equal(px, tr.m11() * x + tr.m21() * y + tr.dx())
            np.testing.assert_array_equal(py, tr.m12() * x + tr.m22() * y + tr.dy())
