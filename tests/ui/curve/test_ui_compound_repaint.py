"""A drag of one contour of a many-contour key repaints only around it (issue 12 §5), and
what is on screen afterwards is what a full repaint draws."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyqtgraph as pg
import pytest
from PySide6.QtCore import QEvent, QObject, QPointF, Qt
from PySide6.QtGui import QGuiApplication, QPainterPath, QPolygonF
from PySide6.QtTest import QTest

from fdstudio import core
from fdstudio.model.key_commands import AddKeyCommand
from fdstudio.model.keyframes import Key
from fdstudio.ui.curve import CurveEditor
from fdstudio.ui.items.contours import closed_contours, compound_path

COUNT, N = 16, 64  # contours on a 4 × 4 grid, vertices a contour


def grid_shape(seed: int) -> core.Shape:
    rng = np.random.default_rng(seed)
    t = 2 * np.pi * np.arange(N) / N
    zs = []
    for k in range(COUNT):
        c = 3.0 * (k % 4) + 3.0j * (k // 4)
        r = 1.0 + 0.25 * rng.random() * np.cos(int(rng.integers(3, 8)) * t + rng.random())
        zs.append(c + r * np.exp(1j * t))
    return core.Shape(zs, [False] * COUNT)


class PaintRects(QObject):
    """The rectangles of the paint events a widget receives."""

    def __init__(self, widget) -> None:
        super().__init__()
        self.rects: list = []
        widget.installEventFilter(self)

    def eventFilter(self, obj, ev) -> bool:
        if ev.type() == QEvent.Type.Paint:
            self.rects.append(ev.rect())
        return False


@pytest.fixture
def grid_doc(document):
    document.apply_key(0, Key.from_shape(grid_shape(1)))
    document.apply_key(1, Key.from_shape(grid_shape(2)))
    document.undo_stack.clear()
    return document


@pytest.fixture
def editor(make_editor, grid_doc):
    return make_editor(grid_doc, size=(640, 600))


def on_screen(widget):
    """What the window shows of ``widget`` now (its backing store), not a fresh render."""
    window = widget.window()
    pos = widget.mapTo(window, widget.rect().topLeft())
    shot = QGuiApplication.primaryScreen().grabWindow(window.winId(), pos.x(), pos.y(),
                                                      widget.width(), widget.height())
    return shot.toImage()


def moved(z: np.ndarray, j: int, step: int) -> np.ndarray:
    """Contour j of ``z`` grown a little and shifted (inside the grid)."""
    lo, hi = j * N, (j + 1) * N
    c = z[lo:hi].mean()
    out = np.array(z)
    out[lo:hi] = c + (z[lo:hi] - c) * (1 + 0.04 * (step % 3)) + 0.03 * step * (1 + 1j)
    return out


def test_closed_contours_and_the_fill_path_are_each_contour_on_its_own():
    rng = np.random.default_rng(0)
    z = rng.random(30) + 1j * rng.random(30)
    offsets = (0, 7, 10, 22, 30)
    spans = list(zip(offsets[:-1], offsets[1:], strict=True))
    closed, connect = closed_contours(z, offsets)
    want = np.concatenate([np.append(z[a:b], z[a]) for a, b in spans])
    np.testing.assert_array_equal(closed, want)
    ends = np.cumsum([b - a + 1 for a, b in spans]) - 1
    assert connect.tolist() == [i not in ends for i in range(want.size)]
    path = compound_path(z, offsets)
    ref = QPainterPath()
    ref.setFillRule(Qt.FillRule.WindingFill)
    for a, b in spans:
        ref.addPolygon(QPolygonF([QPointF(v.real, v.imag) for v in z[a:b]]))
        ref.closeSubpath()
    assert path == ref and path.fillRule() == Qt.FillRule.WindingFill


@pytest.mark.parametrize("contour", [0, 9])  # the selected contour (handles), another one
def test_a_drag_of_one_contour_repaints_around_it_and_leaves_what_a_full_repaint_draws(
        qtbot, editor, grid_doc, contour):
    view = editor.plot_widget.viewport()
    rects = PaintRects(view)
    start = np.array(grid_doc.shape())
    grid_doc.begin_preview("start")
    for step in range(1, 6):
        rects.rects.clear()
        grid_doc.preview_shape("start", moved(start, contour, step))
        QTest.qWait(5)
        assert rects.rects, "the step was not painted"
        if step > 1:  # the first step widens the shape's rectangle: one whole repaint
            area = sum(r.width() * r.height() for r in rects.rects)
            assert area < 0.15 * view.width() * view.height()
    shown = on_screen(view)
    full = view.grab().toImage()  # every item drawn afresh
    assert shown.convertToFormat(full.format()) == full
    # the outline's path is the one pyqtgraph makes from its data
    curve = editor.shapes["start"].curve
    x, y = curve.getData()
    assert curve.getPath() == pg.functions.arrayToQPath(x, y, connect=curve.opts["connect"])
    grid_doc.end_preview("start")


def test_a_drag_that_moves_a_contour_out_of_the_shape_still_repaints_it(qtbot, editor,
                                                                        grid_doc):
    view = editor.plot_widget.viewport()
    start = np.array(grid_doc.shape())
    grid_doc.begin_preview("start")
    for step in range(1, 8):  # contour 0 runs off the grid's lower left, further each step
        z = np.array(start)
        z[:N] = start[:N] - 0.4 * step * (1 + 1j)
        grid_doc.preview_shape("start", z)
        QTest.qWait(5)
    full = view.grab().toImage()
    assert on_screen(view).convertToFormat(full.format()) == full
    g = editor.shapes["start"]
    assert g.fill.boundingRect().contains(g.fill.path().boundingRect())
    assert g.curve.boundingRect().contains(g.fill.path().boundingRect())
    grid_doc.end_preview("start")


def test_dashed_lines_across_the_moved_contour_are_repainted_whole(qtbot, document):
    """A small key's ghost is dashed, and Qt restarts dashes where a clip cuts them: a
    drag across it repaints everything, so the dashes are where a full repaint puts
    them."""
    small = core.Shape(list(grid_shape(1).contours[:4]), [False] * 4)
    document.apply_key(0, Key.from_shape(small))
    document.apply_key(1, Key.from_shape(core.Shape(list(grid_shape(2).contours[:4]),
                                                    [False] * 4)))
    ed = CurveEditor(document)
    qtbot.addWidget(ed)
    ed.resize(640, 600)
    ed.show()
    qtbot.waitExposed(ed)
    ed.fit()
    QTest.qWait(20)
    assert ed.shapes["end"].curve.opts["pen"].style() == Qt.PenStyle.DashLine
    view = ed.plot_widget.viewport()
    start = np.array(document.shape())
    document.begin_preview("start")
    for step in range(1, 6):
        document.preview_shape("start", moved(start, 1, step))
        QTest.qWait(5)
    full = view.grab().toImage()
    assert on_screen(view).convertToFormat(full.format()) == full
    document.end_preview("start")


def test_in_the_window_with_the_teaching_overlay_the_screen_is_a_full_repaint(
        make_main_window):
    """The teaching overlay's base circle is dashed and crosses the dragged letter: a
    partial repaint would restart its dashes at the clip's edge (seen on screen)."""
    w = make_main_window(size=(1024, 700))
    example = Path(__file__).resolve().parents[3] / "resources/examples/compound-Hi-to-Oh.fdstudio"
    assert w.open_path(example)
    QTest.qWait(300)  # the frames computed, the overlays drawn
    assert w.overlays["teaching"].is_visible()
    doc, view = w.document, w.curve_editor.plot_widget.viewport()
    o = doc.key(doc.current_key).offsets
    start = np.array(doc.shape())
    doc.begin_preview(doc.active)
    for step in range(1, 8):  # the last contour, a little further each step
        z = np.array(start)
        z[o[-2]:o[-1]] += 0.01 * step * (1 + 1j)
        doc.preview_shape(doc.active, z)
        QTest.qWait(10)
    QTest.qWait(100)
    full = view.grab().toImage()
    inside = view.rect().adjusted(4, 4, -4, -4)  # the focus frame is drawn on the edge
    shown = on_screen(view).convertToFormat(full.format())
    assert shown.copy(inside) == full.copy(inside)
    doc.end_preview(doc.active)


def test_neighbour_keys_are_not_redrawn_while_the_current_key_is_dragged(qtbot, grid_doc):
    grid_doc.undo_stack.push(AddKeyCommand(grid_doc, grid_shape(3)))
    grid_doc.undo_stack.push(AddKeyCommand(grid_doc, grid_shape(4)))
    ed = CurveEditor(grid_doc)
    qtbot.addWidget(ed)
    ed.show()
    grid_doc.set_current_key(1)  # keys 0 and 3 ghosted beside the pair 1 → 2
    assert ed.neighbours.keys == (0, 3)
    drawn = ed.neighbours.curve.getData()[0]
    z = np.array(grid_doc.shape())
    grid_doc.begin_preview(grid_doc.active)
    grid_doc.preview_shape(grid_doc.active, moved(z, 2, 1))
    assert ed.neighbours.curve.getData()[0] is drawn  # not set again
    grid_doc.end_preview(grid_doc.active)
    # an edit of a neighbour key is drawn
    grid_doc.apply_key(0, grid_doc.key(0).with_points(moved(grid_doc.key(0).points, 1, 1)))
    assert ed.neighbours.keys == (0, 3)
    x, _ = ed.neighbours.curve.getData()
    np.testing.assert_array_equal(x[: COUNT * (N + 1)],
                                  closed_contours(grid_doc.key(0).points,
                                                  grid_doc.key(0).offsets)[0].real)


def test_a_dragged_shape_is_painted_without_its_cache_and_gets_it_back(editor, grid_doc):
    """Between preview_started and preview_ended the dragged shape's items are painted
    directly (a pixmap cache would be re-rendered at every step); the other shape's keep
    their cache, and the cache is back when the drag ends — also on a cancel."""
    from PySide6.QtWidgets import QGraphicsItem

    cached = QGraphicsItem.CacheMode.DeviceCoordinateCache
    dragged, other = editor.shapes["start"], editor.shapes["end"]

    def modes(g):
        return {it.cacheMode() for it in (g.curve, g.fill, g.handles, g.selected,
                                          g.start_mark)}

    assert modes(dragged) == modes(other) == {cached}
    z = np.array(grid_doc.shape("start"))
    grid_doc.begin_preview("start")
    assert modes(dragged) == {QGraphicsItem.CacheMode.NoCache}
    assert modes(other) == {cached}
    grid_doc.preview_shape("start", moved(z, 1, 1))
    QTest.qWait(5)
    grid_doc.preview_shape("start", z)  # cancelled: the start value again
    grid_doc.end_preview("start")
    assert modes(dragged) == modes(other) == {cached}
    assert grid_doc.undo_stack.count() == 0


def test_the_same_vertices_given_again_keep_the_drawn_contours(editor, grid_doc):
    """A role or contour switch, or the handlers of one load, give a shape its vertices
    again: its polygons (the outline's and the fill's, one list) stand as they are, and
    the fill is the key's compound path; an array written in place is drawn anew."""
    g = editor.shapes["start"]
    z, layout = np.asarray(grid_doc.shape("start")), editor.layout("start")
    polygons = g._polygons
    assert g.fill.polygons is g.curve.polygons is polygons and len(polygons) == COUNT
    assert g.fill.path() == compound_path(z, layout[0])
    g.set_shape(z, layout)
    g.set_contour(3)
    g.set_active(False)
    g.set_active(True)
    assert g._polygons is polygons
    x, y = g.curve.getData()
    closed, _ = closed_contours(z, layout[0])
    assert np.array_equal(x, closed.real) and np.array_equal(y, closed.imag)
    w = np.array(z)
    g.set_shape(w, layout)
    w[5] += 1.0  # written in place and given again: drawn from what it holds now
    g.set_shape(w, layout)
    x, y = g.curve.getData()
    assert x[5] == w[5].real and g.fill.path() == compound_path(w, layout[0])
