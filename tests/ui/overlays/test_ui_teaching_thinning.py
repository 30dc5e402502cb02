"""The teaching overlay's push/pull markers are thinned on screen (issue 15 §2): at large
|c(k)| no two drawn markers overlap, measured in device pixels of the real view."""

from __future__ import annotations

import itertools

import numpy as np
import pyqtgraph as pg
import pytest
from PySide6.QtCore import QPointF

from fdstudio import core
from fdstudio.model import Document, SetCoefficientCommand
from fdstudio.ui.overlays.teaching import MARKER_SPACING_PX, TeachingOverlay, thin_markers


@pytest.fixture
def shown(qtbot, qapp):
    doc = Document(core.preset("fig1e@128"), core.preset("heart"))
    plot = pg.PlotWidget()
    qtbot.addWidget(plot)
    plot.resize(500, 500)
    plot.getPlotItem().setAspectLocked(True)
    plot.show()
    qtbot.waitExposed(plot)
    ov = TeachingOverlay(doc, plot.getPlotItem())
    return doc, plot, ov


def frame(plot, doc, qapp, centre=None, half=None) -> None:
    """Show the whole three-term curve (or ``centre ± half``), as Fit would."""
    c = doc.descriptors()
    k = doc.selected_k
    if centre is None:
        centre, half = complex(c[0]), 1.1 * (abs(c[1]) + abs(c[k]))
    plot.getPlotItem().setRange(xRange=(centre.real - half, centre.real + half),
                                yRange=(centre.imag - half, centre.imag + half), padding=0)
    qapp.processEvents()


def device_points(plot, z: np.ndarray) -> np.ndarray:
    vb = plot.getPlotItem().getViewBox()
    out = []
    for p in z:
        q = vb.mapViewToDevice(QPointF(float(p.real), float(p.imag)))
        out.append(complex(q.x(), q.y()))
    return np.array(out)


def min_gap(points: np.ndarray) -> float:
    if points.size < 2:
        return np.inf
    return float(min(abs(a - b) for a, b in itertools.combinations(points, 2)))


def set_large(doc, k: int, ratio: float) -> None:
    c1 = complex(doc.descriptors()[1])
    doc.undo_stack.push(SetCoefficientCommand(doc, "start", k, ratio * abs(c1) * np.exp(0.7j)))
    doc.set_selected_k(k)


@pytest.mark.parametrize("k,ratio", [(-30, 1.0), (41, 0.98), (-60, 1.1), (25, 1.02)])
def test_no_two_drawn_markers_overlap_at_large_c(shown, qapp, k, ratio):
    doc, plot, ov = shown
    set_large(doc, k, ratio)
    frame(plot, doc, qapp)
    pushed, pulled = ov.drawn_markers()
    # all extrema are still taught (docs/math.md §2) ...
    assert ov.marker_positions().size == ov.pulled_positions().size == abs(k - 1)
    # ... but on screen, pushed and pulled together, none within a marker's size
    drawn = device_points(plot, np.concatenate([pushed, pulled]))
    assert min_gap(drawn) >= MARKER_SPACING_PX - 0.5
    assert drawn.size < 2 * abs(k - 1)  # crowded: some were left out
    assert pushed.size >= 1 and pulled.size >= 1  # both kinds still shown
    # what is drawn is what the scatters hold
    x, y = ov.markers.getData()
    assert np.allclose(np.sort_complex(x + 1j * y), np.sort_complex(pushed))
    # each drawn marker is one of the taught extrema
    assert all(np.abs(ov.marker_positions() - p).min() < 1e-12 for p in pushed)
    assert all(np.abs(ov.pulled_positions() - p).min() < 1e-12 for p in pulled)


def test_near_equal_radii_leave_one_pulled_marker_at_the_centre(shown, qapp):
    """|c(k)| = |c(1)|: every minimum lies on c(0); one square is drawn there, not 30."""
    doc, plot, ov = shown
    set_large(doc, -30, 1.0)
    frame(plot, doc, qapp)
    _, pulled = ov.drawn_markers()
    assert pulled.size == 1
    assert abs(pulled[0] - doc.descriptors()[0]) < 1e-9


def test_spread_markers_are_all_drawn_and_zooming_in_brings_back_the_thinned(shown, qapp):
    doc, plot, ov = shown
    doc.set_selected_k(5)  # fig1e's own c(5): 4 + 4 markers well apart
    frame(plot, doc, qapp)
    pushed, pulled = ov.drawn_markers()
    assert pushed.size == pulled.size == 4
    set_large(doc, 41, 0.97)
    frame(plot, doc, qapp)
    few = ov.drawn_markers()[1].size
    assert few < 40
    c = doc.descriptors()
    r_in = abs(abs(c[1]) - abs(c[41]))
    frame(plot, doc, qapp, complex(c[0]), 1.2 * r_in)  # zoomed onto the pulled-in ring
    # more pulled-in markers are drawn now, still apart
    pushed, pulled = ov.drawn_markers()
    assert pulled.size > few
    assert min_gap(device_points(plot, np.concatenate([pushed, pulled]))) >= \
        MARKER_SPACING_PX - 0.5


def test_thousands_of_extrema_thin_to_a_ring_of_markers_apart():
    """|k − 1| = 30 000 extrema on two rings: what is kept is a few dozen markers, none
    closer than the spacing (the first of each small screen square is the only one tried)."""
    n = 30_000
    s = np.arange(n) * 2 * np.pi / n
    ring = np.exp(1j * s)
    up, down = thin_markers(ring, 0.5 * ring, (0.005, 0.005))
    kept = np.concatenate([ring[up], 0.5 * ring[down]]) / 0.005
    assert 30 < kept.size < 200
    d = np.abs(kept[:, None] - kept[None, :])
    assert d[np.triu_indices(kept.size, 1)].min() >= MARKER_SPACING_PX


def test_thin_markers_rule_on_values():
    """Pushed first, then pulled, greedy: kept centres are ≥ spacing apart; an
    unusable pixel size (a view not laid out) keeps all."""
    s = np.arange(40) * 2 * np.pi / 40
    ring = np.exp(1j * s)  # 40 points, 0.157 apart
    up, down = thin_markers(ring, 0.5 * ring, (0.02, 0.02), spacing=13.0)  # 7.85 px apart
    kept = np.concatenate([ring[up], 0.5 * ring[down]]) / 0.02
    assert min_gap(kept) >= 13.0
    # the ring is 314 px round: between 314/26 and 314/13 markers fit on it
    assert up[0] and 12 <= up.sum() <= 24 and 0 < down.sum() < 40
    assert all(m.all() for m in thin_markers(ring, ring, (0.0, 0.0)))
    assert all(m.all() for m in thin_markers(ring, ring, (np.nan, 1.0)))


def test_legend_shows_the_symbols_when_a_scatter_is_thinned_to_nothing(shown, qapp):
    """A tiny base circle (a compound key's hole): the one pulled-in point lies within a
    marker of the pushed-out one, so it is not drawn; the legend still draws its square
    (not pyqtgraph's crossed-out eye of a hidden item), and a click on a sample hides
    nothing."""
    doc, plot, ov = shown
    doc.set_selected_k(2)
    c = doc.descriptors()
    half = 400 * (abs(c[1]) + abs(c[2]))  # the whole three-term curve within a few pixels
    frame(plot, doc, qapp, complex(c[0]), half)
    pushed, pulled = ov.drawn_markers()
    assert pushed.size == 1 and pulled.size == 0 and not ov.pulled.isVisible()
    samples = {label.text: sample for sample, label in ov.legend.items}
    square = samples["pulled in by c(2)"].item
    assert square.isVisible() and square.opts["symbol"] == ov.pulled.opts["symbol"] == "s"
    assert samples["pushed out by c(2)"].item.opts["symbol"] == "d"

    class Click:
        ignored = False

        def button(self):
            from PySide6.QtCore import Qt
            return Qt.MouseButton.LeftButton

        def ignore(self):
            self.ignored = True

        def accept(self):
            pass

    for sample in samples.values():
        ev = Click()
        sample.mouseClickEvent(ev)
        assert ev.ignored
    assert ov.curve.isVisible() and ov.markers.isVisible() and ov.circle.isVisible()


def test_legend_is_two_rows_and_leaves_the_view_free(shown, qapp):
    """Two columns: on a small curve editor the legend covers at most a fifth of the
    view's height (four rows of it hid the pulled-in point of the "Hi" at 1024 × 700)."""
    doc, plot, ov = shown
    plot.resize(430, 330)  # the curve editor at 1024 × 700
    doc.set_selected_k(2)
    frame(plot, doc, qapp)
    qapp.processEvents()
    assert len(ov.legend_entries()) == 4 and ov.legend.rowCount == 2
    view = plot.getPlotItem().getViewBox().boundingRect()
    box = ov.legend.boundingRect()
    assert box.height() <= 0.2 * view.height(), (box.height(), view.height())
    assert box.width() <= 0.9 * view.width()
