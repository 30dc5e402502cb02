"""Teaching overlay (push/pull markers, three-term curve, filter preview) and epicycles."""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
import pytest

from fdstudio import core
from fdstudio.core import teaching
from fdstudio.model import Document, SetCoefficientCommand


@pytest.fixture
def doc(qapp):
    d = Document(core.preset("fig1e@128"), core.preset("heart"))
    return d


@pytest.fixture
def overlay(qtbot, doc):
    from fdstudio.ui.overlays.teaching import TeachingOverlay

    plot = pg.PlotWidget()
    qtbot.addWidget(plot)
    ov = TeachingOverlay(doc, plot.getPlotItem())
    ov.widget = plot
    return ov


def cyclic_maxima(r):
    return np.nonzero((r > np.roll(r, 1)) & (r > np.roll(r, -1)))[0]


@pytest.mark.parametrize("k", [2, 3, 5, -1, -4, -13])
def test_marker_count_is_abs_k_minus_1(overlay, doc, k):
    doc.set_selected_k(k)
    assert overlay.marker_count() == abs(k - 1)
    x, y = overlay.markers.getData()
    assert x.size == abs(k - 1)
    # the markers are the maxima of |z − c(0)| of the curve of c(0), c(1), c(k) alone
    c = doc.descriptors()
    pts = overlay.marker_positions()
    m = 50_000
    s = np.arange(m) * 2 * np.pi / m
    z3 = teaching.three_term_curve(c[0], c[1], c[k], k, s=s)
    r = np.abs(z3 - c[0])
    peaks = z3[cyclic_maxima(r)]
    if abs(c[k]) > 1e-9:  # fig1e has c(2), c(3), c(−4), c(5); the others are zero
        assert peaks.size == abs(k - 1)
        d = np.abs(pts[:, None] - peaks[None, :]).min(axis=1)
        assert d.max() < 2 * np.pi / m * (abs(c[1]) + abs(k * c[k])) * 1.01
    # the three-term curve and the base circle are drawn
    cx, cy = overlay.curve.getData()
    assert cx.size > 256
    bx, by = overlay.circle.getData()
    assert np.allclose(np.hypot(bx - c[0].real, by - c[0].imag), abs(c[1]))


@pytest.mark.parametrize("k", [-13, 4, -2])
def test_markers_with_a_nonzero_coefficient_everywhere(overlay, doc, k):
    doc.undo_stack.push(SetCoefficientCommand(doc, "start", k, 0.4 * np.exp(0.9j)))
    doc.set_selected_k(k)
    c = doc.descriptors()
    pts = overlay.marker_positions()
    assert pts.size == abs(k - 1)
    assert np.allclose(np.abs(pts - c[0]), abs(c[1]) + abs(c[k]))


def test_no_markers_for_position_and_circle(overlay, doc):
    for k in (1, 0):
        doc.set_selected_k(k)
        assert overlay.marker_count() == 0
    assert "position" in overlay.explanation()


def test_follows_edits_and_the_active_shape(overlay, doc):
    doc.set_selected_k(5)
    before = overlay.marker_positions()
    doc.undo_stack.push(SetCoefficientCommand(doc, "start", 5, 0.3 * np.exp(0.5j)))
    after = overlay.marker_positions()
    assert not np.allclose(np.sort_complex(before), np.sort_complex(after))
    doc.set_active("end")
    c = doc.descriptors("end")
    assert np.allclose(np.abs(overlay.marker_positions() - c[0]), abs(c[1]) + abs(c[5]))


def test_set_visible(overlay, doc):
    doc.set_selected_k(-4)
    overlay.set_visible(False)
    assert overlay.marker_count() == 0
    assert not overlay.markers.isVisible() and not overlay.circle.isVisible()
    overlay.set_visible(True)
    assert overlay.marker_count() == 5 and overlay.curve.isVisible()
    doc.set_selected_k(3)  # hidden or not, it follows the document
    overlay.set_visible(False)
    doc.set_selected_k(-13)
    overlay.set_visible(True)
    assert overlay.marker_count() == 14


def test_filter_preview_is_drawn_from_the_document(overlay, doc):
    z0 = np.array(doc.shape())
    assert not overlay.preview.isVisible()
    doc.set_filter_preview(("nu", 3))
    x, y = overlay.preview.getData()
    want = core.synthesize(core.lowpass(doc.descriptors(), 3))
    assert np.allclose(x[:-1] + 1j * y[:-1], want)
    doc.set_filter_preview(("keep", 2))
    x, y = overlay.preview.getData()
    assert np.allclose(x[:-1] + 1j * y[:-1], core.synthesize(core.keep_largest(
        doc.descriptors(), 2)))
    doc.set_filter_preview(None)
    assert not overlay.preview.isVisible()
    assert np.array_equal(doc.shape(), z0)  # a preview never changes the document


def test_pane_and_overlay_through_the_document(qtbot, doc, pg_fast_drags):
    """The pane's filter tab drives the overlay's preview via the document only."""
    from fdstudio.ui.overlays.teaching import TeachingOverlay
    from fdstudio.ui.spectrum import SpectrumEditor

    plot = pg.PlotWidget()
    qtbot.addWidget(plot)
    ov = TeachingOverlay(doc, plot.getPlotItem())
    pane = SpectrumEditor(doc)
    qtbot.addWidget(pane)
    pane.show()
    qtbot.waitExposed(pane)
    pane.show_tab("filters")
    pane.filters.nu_spin.setValue(2)
    assert ov.preview.isVisible()
    pane.show_tab("epicycles")
    assert not ov.preview.isVisible()


# -- epicycles ----------------------------------------------------------------------------
@pytest.fixture
def epi(qtbot, doc):
    from fdstudio.ui.spectrum import EpicycleView

    w = EpicycleView(doc)
    qtbot.addWidget(w)
    w.resize(500, 400)
    w.show()
    qtbot.waitExposed(w)
    return w


@pytest.mark.parametrize("by", ["magnitude", "frequency"])
def test_epicycle_chain_end_traces_the_curve(epi, doc, by):
    epi.set_order(by)
    z = np.asarray(doc.shape())
    n = z.size
    assert epi.terms.value() == n - 1
    for i in (0, 1, 17, 64, 127):
        epi.set_time(2 * np.pi * i / n)
        joints = epi.chain_points()
        assert joints.size == n
        assert abs(joints[-1] - z[i]) < 1e-12
        x, y = epi.pen_tip.getData()
        assert x[0] + 1j * y[0] == pytest.approx(z[i], abs=1e-12)
    assert epi.energy_fraction() == pytest.approx(1.0)


def test_epicycle_terms_energy_and_trail(epi, doc):
    c = doc.descriptors()
    epi.set_order("magnitude")
    epi.set_terms(1)
    assert epi.energy_fraction() == pytest.approx(abs(c[1]) ** 2 / np.sum(np.abs(c[1:]) ** 2))
    assert "% energy" in epi.energy.text() and epi.energy.text().startswith("1 of 127")
    x, y = epi.trail.getData()
    circle = c[0] + c[1] * np.exp(2j * np.pi * np.arange(c.size) / c.size)
    assert np.allclose(x[:-1] + 1j * y[:-1], circle)
    epi.set_terms(5)  # fig1e: c(1) and five harmonics
    assert epi.energy_fraction() == pytest.approx(
        1 - abs(c[11]) ** 2 / np.sum(np.abs(c[1:]) ** 2))
    epi.set_terms(6)
    assert epi.energy_fraction() == pytest.approx(1.0)
    x, y = epi.trail.getData()
    assert np.allclose(x[:-1] + 1j * y[:-1], doc.shape())


def test_epicycles_play_and_stop_when_hidden(epi, doc, qtbot):
    t0 = epi.time()
    epi.play.setChecked(True)
    assert epi.is_playing()
    qtbot.wait(120)
    assert epi.time() != t0
    epi.hide()
    assert not epi.is_playing()
    epi.show()
    assert epi.is_playing()
    epi.play.setChecked(False)
    assert not epi.is_playing()


def test_epicycles_follow_shape_changes_only_when_visible(epi, doc, settle):
    epi.hide()
    doc.undo_stack.push(SetCoefficientCommand(doc, "start", 7, 0.5))
    assert epi._dirty
    epi.show()
    settle()
    assert not epi._dirty
    epi.set_time(0.0)
    assert epi.chain_points()[-1] == pytest.approx(doc.shape()[0], abs=1e-12)


def test_overlay_on_the_real_curve_editor(qtbot, doc):
    """The contract: TeachingOverlay(document, curve_editor.plot_item)."""
    from fdstudio.ui.curve import CurveEditor
    from fdstudio.ui.overlays.teaching import TeachingOverlay

    editor = CurveEditor(doc)
    qtbot.addWidget(editor)
    ov = TeachingOverlay(doc, editor.plot_item)
    doc.set_selected_k(-13)
    assert ov.marker_count() == 14
    assert ov.markers in editor.plot_item.items
    ov.set_visible(False)
    assert not ov.curve.isVisible()


@pytest.mark.parametrize("k", [2, 5, -4])
def test_pushed_and_pulled_points_are_drawn_apart_with_a_legend(overlay, doc, k):
    """Pushed-out points are the maxima of |z − c(0)|, pulled-in the minima (docs/math.md §2),
    in two differently drawn scatters, each named in the overlay's legend."""
    doc.set_selected_k(k)
    c = doc.descriptors()
    pushed, pulled = overlay.marker_positions(), overlay.pulled_positions()
    assert pushed.size == pulled.size == abs(k - 1)
    r_out, r_in = np.abs(pushed - c[0]), np.abs(pulled - c[0])
    assert np.allclose(r_out, abs(c[1]) + abs(c[k]))
    assert np.allclose(r_in, abs(abs(c[1]) - abs(c[k])))
    assert overlay.markers.opts["symbol"] != overlay.pulled.opts["symbol"]
    assert "o" not in (overlay.markers.opts["symbol"], overlay.pulled.opts["symbol"])
    entries = overlay.legend_entries()
    assert entries[0].startswith("base circle") and len(entries) == 4
    assert any(e.startswith("pushed out") for e in entries)
    assert any(e.startswith("pulled in") for e in entries)
    sentence = overlay.explanation()
    assert "push" in sentence and " out " in sentence and "pull" in sentence and " in " in sentence
    overlay.set_visible(False)
    assert overlay.legend_entries() == [] and not overlay.legend.isVisible()
