"""What keeps drags cheap: screen-space level of detail, items left alone when unchanged,
throttled and debounced reactions (the onion skin, the status bar's D)."""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
import pytest
from PySide6.QtTest import QTest

from fdstudio import core
from fdstudio.model import Document
from fdstudio.ui.curve import CurveEditor
from fdstudio.ui.items.scatter import Spots, nearly_equal
from fdstudio.ui.items.screen import handle_layout, thin_markers, visible_polyline
from fdstudio.ui.theme import LARGE_N, MIN_HANDLE_SPACING_PX


# -- screen-space helpers (pure numpy) ---------------------------------------------------------
def _segments_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from each point p to the nearest segment a[j]–b[j]."""
    d = b - a
    t = np.clip(((p[:, None] - a[None, :]) * np.conj(d)[None, :]).real
                / np.maximum(np.abs(d) ** 2, 1e-300)[None, :], 0.0, 1.0)
    return np.abs(a[None, :] + t * d[None, :] - p[:, None]).min(axis=1)


@pytest.mark.parametrize("cell", [0.5, 1.0])
def test_thinned_outline_stays_within_a_cell_of_every_vertex(cell):
    rng = np.random.default_rng(3)
    t = np.linspace(0, 2 * np.pi, 20_000)
    z = 200 * np.exp(1j * t) * (1 + 0.05 * np.sin(9 * t)) + 300 + 300j
    z = z + rng.normal(scale=0.02, size=z.size) + 1j * rng.normal(scale=0.02, size=z.size)
    keep = visible_polyline(z.real, z.imag, (0.0, 0.0, 600.0, 600.0), cell)
    assert keep[0] == 0 and keep[-1] == z.size - 1 and np.all(np.diff(keep) > 0)
    assert keep.size < z.size / 3
    kept = z[keep]
    sample = z[::37]
    assert _segments_distance(sample, kept[:-1], kept[1:]).max() <= cell * np.sqrt(2) + 1e-9


def test_clipping_keeps_everything_that_shows():
    # a circle much larger than the view: only the arcs crossing it are drawn in full
    t = np.linspace(0, 2 * np.pi, 50_001)
    z = 1000 * np.exp(1j * t) + 50 + 1000j
    rect = (0.0, 0.0, 100.0, 100.0)
    keep = visible_polyline(z.real, z.imag, rect, cell=1e-9, margin=8.0)
    assert keep.size < z.size / 10
    inside = np.flatnonzero((z.real >= -8) & (z.real <= 108) & (z.imag >= -8) & (z.imag <= 108))
    assert np.isin(inside, keep).all()  # every vertex in (or near) the view is kept
    # and each dropped run lies beyond one edge of the grown view, so its chord does too
    kept = z[keep]
    a, b = kept[:-1], kept[1:]
    x0, y0, x1, y1 = -8, -8, 108, 108
    beyond = (((a.real < x0) & (b.real < x0)) | ((a.real > x1) & (b.real > x1))
              | ((a.imag < y0) & (b.imag < y0)) | ((a.imag > y1) & (b.imag > y1)))
    gaps = np.diff(keep) > 1
    assert beyond[gaps].all()


def test_handle_layout_needs_room_between_handles():
    t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    z = 100 * np.exp(1j * t) + 150 + 150j  # ~1.6 px apart
    rect = (0.0, 0.0, 300.0, 300.0)
    assert handle_layout(z.real, z.imag, rect, MIN_HANDLE_SPACING_PX, 2048, 7) is None
    big = 4 * (z - 150 - 150j) + 150 + 500j  # ~6.3 px apart, partly outside the view
    idx = handle_layout(big.real, big.imag, rect, MIN_HANDLE_SPACING_PX, 2048, 7)
    assert idx is not None and 0 < idx.size < z.size
    assert handle_layout(big.real, big.imag, rect, MIN_HANDLE_SPACING_PX, 10, 7) is None


def test_thin_markers_one_per_cell():
    x = np.repeat(np.arange(10.0), 50) + np.tile(np.linspace(0, 0.9, 50), 10)
    y = np.full(x.size, 5.0)
    idx = thin_markers(x, y, (0.0, 0.0, 20.0, 20.0), 1.0, 0.0)
    assert idx.size == 10 and np.all(np.diff(idx) > 0)


# -- the curve editor at large N ---------------------------------------------------------------
@pytest.fixture
def big_editor(qtbot, pg_fast_drags):
    doc = Document(core.preset("fig1e@4096"), core.preset("heart@4096"))
    ed = CurveEditor(doc)
    qtbot.addWidget(ed)
    ed.resize(700, 600)
    ed.show()
    qtbot.waitExposed(ed)
    ed.fit()
    return doc, ed


def test_large_shape_outline_is_thinned_and_handles_wait_for_zoom(big_editor):
    doc, ed = big_editor
    g = ed.shapes["start"]
    x, y = g.curve.getData()
    z = np.asarray(doc.shape())
    assert x.size < z.size + 1  # thinned
    assert complex(x[0], y[0]) == z[0] and complex(x[-1], y[-1]) == z[0]  # closed
    assert not g.handles_drawn()  # 4096 handles on ~2000 px of outline would overlap
    # zoom in on vertex 100: the handles in view appear, each at its vertex
    c = z[100]
    ed.view_box.setRange(xRange=(c.real - 0.05, c.real + 0.05),
                         yRange=(c.imag - 0.05, c.imag + 0.05), padding=0)
    assert g.handles_drawn()
    hx, hy = g.handles.getData()
    assert 0 < hx.size < z.size
    assert np.isin(hx + 1j * hy, z).all()
    assert np.any(np.isclose(hx + 1j * hy, c))
    # outside the view the outline is reduced to chords, inside it keeps its vertices
    x, y = g.curve.getData()
    assert x.size < 1000


def test_large_shape_vertex_drag_without_visible_handles(big_editor):
    doc, ed = big_editor
    z = np.asarray(doc.shape())
    i = 1024
    vp = ed.plot_widget.viewport()
    scene = ed.view_box.mapViewToScene(pg.QtCore.QPointF(z[i].real, z[i].imag))
    p0 = ed.plot_widget.mapFromScene(scene)
    seen = []
    doc.preview_started.connect(lambda w: seen.append(("started", w)))
    doc.preview_ended.connect(lambda w: seen.append(("ended", w)))
    QTest.mousePress(vp, pg.QtCore.Qt.MouseButton.LeftButton, pg.QtCore.Qt.KeyboardModifier(0),
                     p0)
    for dy in range(1, 21, 4):
        QTest.mouseMove(vp, p0 + pg.QtCore.QPoint(0, -dy))
    assert ed.shapes["start"].selected.isVisible()  # the dragged vertex is marked
    assert doc.previewing and seen == [("started", "start")]
    QTest.mouseRelease(vp, pg.QtCore.Qt.MouseButton.LeftButton,
                       pg.QtCore.Qt.KeyboardModifier(0), p0 + pg.QtCore.QPoint(0, -20))
    moved = np.flatnonzero(np.asarray(doc.shape()) != z)
    assert moved.size == 1 and doc.undo_stack.count() == 1
    assert not doc.previewing and seen == [("started", "start"), ("ended", "start")]


def test_empty_markers_are_hidden(big_editor):
    _doc, ed = big_editor
    assert not ed.hover_item.isVisible()
    assert not ed.shapes["start"].selected.isVisible()
    ed.set_selection([3])
    assert ed.shapes["start"].selected.isVisible()
    ed.clear_selection()
    assert not ed.shapes["start"].selected.isVisible()


def test_small_shapes_keep_every_vertex_and_handle(qtbot, document, pg_fast_drags):
    assert document.n() <= LARGE_N
    ed = CurveEditor(document)
    qtbot.addWidget(ed)
    ed.resize(700, 600)
    ed.show()
    ed.fit()
    g = ed.shapes["start"]
    x, y = g.curve.getData()
    assert x.size == document.n() + 1
    hx, hy = g.handles.getData()
    np.testing.assert_array_equal(hx + 1j * hy, document.shape())


# -- spots left alone when unchanged -----------------------------------------------------------
def test_spots_move_in_place_and_ignore_rounding_noise(qapp):
    s = Spots(size=8)
    assert not s.isVisible() or len(s.data) == 0
    assert s.set_points([1.0, 2.0], [3.0, 4.0])
    assert s.isVisible()
    data = s.data
    assert not s.set_points([1.0 + 1e-15, 2.0], [3.0, 4.0])  # rounding noise: no change
    assert s.set_points([1.5, 2.0], [3.0, 4.0])
    assert s.data is data  # written in place
    assert s.data["x"].tolist() == [1.5, 2.0]
    s.set_points([], [])
    assert not s.isVisible()
    assert nearly_equal(np.array([1.0]), np.array([1.0 + 1e-14]))
    assert not nearly_equal(np.array([1.0]), np.array([1.0 + 1e-9]))


# -- onion skin: new frames during a drag are throttled ----------------------------------------
def test_onion_throttles_frames_arriving_during_a_drag(qtbot, document):
    from fdstudio.ui.overlays.onion import THROTTLE_MS, OnionSkinOverlay

    plot = pg.PlotWidget()
    qtbot.addWidget(plot)
    overlay = OnionSkinOverlay(document, plot.getPlotItem())
    start = np.array(document.shape())
    calls = []
    original = overlay.redraw
    overlay.redraw = lambda *a: (calls.append(1), original(*a))
    for i in range(10):  # ten preview steps in a row, as fast as a drag sends them
        document.preview_shape("start", start * (1 + 0.01 * (i + 1)))
    assert len(calls) <= 2  # the first at once, the rest coalesced
    qtbot.waitUntil(lambda: not overlay._data_timer.isActive(), timeout=THROTTLE_MS * 20)
    frames = document.sequence()
    x, y = overlay.current.getData()
    np.testing.assert_allclose((x + 1j * y)[:-1], frames[document.frame])


# -- status bar: D after the drag --------------------------------------------------------------
def test_status_bar_distance_waits_for_the_shapes_to_hold_still(qtbot, document):
    from fdstudio.ui.status_bar import DISTANCE_DEBOUNCE_MS, StatusBar

    bar = StatusBar(document)
    qtbot.addWidget(bar)
    seen = []
    original = document.distance_between_shapes
    document.distance_between_shapes = lambda: (seen.append(1), original())[1]
    start = np.array(document.shape())
    for i in range(20):
        document.preview_shape("start", start * (1 + 0.01 * (i + 1)))
    assert not seen  # nothing while the shapes keep changing
    qtbot.waitUntil(lambda: bool(seen), timeout=DISTANCE_DEBOUNCE_MS * 20)
    assert len(seen) == 1
    assert bar.distance_label.text() == f"D {original():.4g}"
    qtbot.waitUntil(lambda: "area" in bar.shape_label.text())


# -- the frame store during a drag ---------------------------------------------------------------
def test_frame_store_waits_for_a_large_drag_to_hold_still(qtbot):
    from fdstudio.model.frames import (
        DRAG_DEBOUNCE_MS,
        DRAG_LIVE_SAMPLES,
        frame_store,
        sequence_samples,
    )

    doc = Document(core.preset("fig1e@2048"), core.preset("heart@2048"))
    assert sequence_samples(doc) > DRAG_LIVE_SAMPLES
    store = frame_store(doc)
    assert store.wait(30)
    computed = []
    store.frames_ready.connect(lambda: computed.append(1))
    start = np.array(doc.shape())
    seen = []
    doc.preview_started.connect(lambda w: seen.append(("started", w)))
    doc.preview_ended.connect(lambda w: seen.append(("ended", w)))
    doc.begin_preview("start")
    doc.begin_preview("start")  # said twice: one signal
    assert doc.previewing and seen == [("started", "start")]
    for i in range(5):  # a drag's previews: nothing recomputed yet
        doc.preview_shape("start", start * (1 + 0.01 * (i + 1)))
    assert store.pending() and not computed
    qtbot.waitUntil(lambda: bool(computed), timeout=DRAG_DEBOUNCE_MS * 40)
    assert len(computed) == 1  # once, when the drag held still
    assert store.wait(30)
    np.testing.assert_allclose(store.frames(), doc.sequence())
    # reading the frames mid-drag brings them up to date at once
    doc.preview_shape("start", start * 0.5)
    assert store.pending()
    frames = store.frames()
    assert not store.pending()
    assert store.wait(30)
    np.testing.assert_allclose(store.frames() if frames is None else frames, doc.sequence())
    # the end of the drag brings the last position up at once, without waiting
    doc.preview_shape("start", start * 0.75)
    assert store.pending()
    doc.end_preview("start")
    assert not doc.previewing and seen[-1] == ("ended", "start")
    assert not store.pending()
    assert store.wait(30)
    np.testing.assert_allclose(store.frames(), doc.sequence())
    # outside a drag (commands, keys), every change is recomputed at once
    doc.preview_shape("start", start)
    assert not store.pending()


def test_real_drags_bracket_their_previews(qtbot):
    """A coefficient drag says when it starts and ends, once, cancelled or not."""
    from fdstudio.ui.spectrum.drag import CoefficientDrag

    doc = Document()
    seen = []
    doc.preview_started.connect(lambda w: seen.append(("started", w, doc.previewing)))
    doc.preview_ended.connect(lambda w: seen.append(("ended", w, doc.previewing)))
    drag = CoefficientDrag(doc)
    drag.start("end", 3)
    drag.move(drag.start_value + 0.1)
    assert seen == [("started", "end", True)]
    drag.finish()
    assert seen == [("started", "end", True), ("ended", "end", False)]
    assert doc.undo_stack.count() == 1
    # a cancelled drag ends its preview too
    seen.clear()
    drag.start("start", 2)
    drag.move(drag.start_value * 2)
    drag.cancel()
    assert doc.previewing
    drag.finish()
    assert seen == [("started", "start", True), ("ended", "start", False)]
    # a document replaced under a drag ends it
    doc.begin_preview("start")
    doc.load_state(doc.state())
    assert not doc.previewing
