"""Curve editor: a vertex drag step at N = 4096 → the editor repainted (median ≤ 8 ms).

Issue 3 §6, and issue 12 §5 for a compound key: the same rows on a two-key document
whose keys are 50-contour shapes of 200 vertices a contour (:func:`compound_document`,
10 000 vertices; a vertex of contour 0, the selected one, is dragged). Rows:

- *mouse move → repaint*: the whole path of one step of a real drag — a synthetic mouse
  move on the viewport (QTest), pyqtgraph's scene dispatch, the editor's vertex gesture,
  ``Document.preview_shape``, every handler, then ``processEvents`` until the viewport
  has painted once (a paint-event counter on the viewport checks it; if the event loop
  has not painted, ``viewport().repaint()`` forces it). A ``repaint()`` straight after
  the change would paint twice — once synchronously, once more when the scene processes
  its dirty items — which is not what the app does;
- *preview_shape → repaint*: the same without the mouse dispatch (the document changes,
  the handlers redraw, the plot repaints);
- *baseline*: a bare ``viewport().repaint()`` of the same plot with no change (one
  paint), interleaved in the same run; the ratio column divides by it.

Medians over ``REPEATS`` (≥ 30) steps. Set ``BENCH_QUICK=1`` for fewer.
"""

from __future__ import annotations

import os
import statistics
import time

import numpy as np

TITLE = "Curve editor: vertex drag → repaint"
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")
REPEATS = 30 if QUICK else 120
LIMIT_MS = 8.0
NOTES = """
On the 50-contour key (issue 12 §5) a step moves one contour, and the editor repaints
only a rectangle around it (the outline, fill and start marks keep a widened bounding
rectangle during a drag; the contours outside the rectangle are not stroked or filled),
so a step costs less than the baseline, which repaints the whole view: a ratio below 1.
The first step of a drag repaints everything once. Where a dashed curve crosses the
rectangle (a small key's ghost, the neighbour keys, the teaching overlay's base circle)
the whole view is repainted, as Qt restarts dashes at a clip's edge.
"""
COMPOUND = (50, 200)  # contours, vertices a contour (issue 12 §5)


def _app():
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6.QtWidgets import QApplication

    return QApplication.instance() or QApplication([])


def compound_document(contours: int = COMPOUND[0], n: int = COMPOUND[1]):
    """A two-key document whose keys are ``contours``-contour shapes of ``n`` vertices a
    contour (smooth star-like blobs on a grid, the end key another such shape), key 0
    current, nothing on the undo stack."""
    from fdstudio import core
    from fdstudio.model import Document
    from fdstudio.model.keyframes import Key

    def shape(seed: int) -> core.Shape:
        rng = np.random.default_rng(seed)
        side = int(np.ceil(np.sqrt(contours)))
        t = 2 * np.pi * np.arange(n) / n
        zs = []
        for k in range(contours):
            c = 3.0 * (k % side) + 3.0j * (k // side)
            r = 1.0 + 0.25 * rng.random() * np.cos(int(rng.integers(3, 8)) * t + rng.random())
            zs.append(c + r * np.exp(1j * t))
        return core.Shape(zs, [False] * contours)

    doc = Document(core.preset(f"circle@{n}"), core.preset(f"heart@{n}"))
    doc.apply_key(0, Key.from_shape(shape(1)))
    doc.apply_key(1, Key.from_shape(shape(2)))
    doc.undo_stack.clear()
    assert doc.key(0).compound and len(doc.key(0).holes) == contours
    assert doc.n() == contours * n
    return doc


def _build(n: int, doc=None):
    import pyqtgraph as pg
    from PySide6.QtTest import QTest

    from fdstudio import core
    from fdstudio.model import Document
    from fdstudio.ui.curve import CurveEditor

    pg.setConfigOptions(mouseRateLimit=0)
    if doc is None:
        doc = Document(core.preset(f"circle@{n}"), core.preset(f"heart@{n}"))
    editor = CurveEditor(doc)
    editor.plot_widget.scene().minDragTime = 0.0
    editor.resize(800, 700)
    editor.show()
    QTest.qWaitForWindowExposed(editor)
    editor.fit()
    _settle()
    return doc, editor


def _settle() -> None:
    from PySide6.QtWidgets import QApplication

    for _ in range(3):
        QApplication.processEvents()


class _PaintCounter:
    """Counts the viewport's paint events (an event filter)."""

    def __init__(self, widget) -> None:
        from PySide6.QtCore import QEvent, QObject

        counter = self

        class Filter(QObject):
            def eventFilter(self, obj, ev):
                if ev.type() == QEvent.Type.Paint:
                    counter.count += 1
                return False

        self.count = 0
        self._filter = Filter()
        widget.installEventFilter(self._filter)


def _repaint(editor) -> None:
    from PySide6.QtWidgets import QApplication

    editor.plot_widget.viewport().repaint()
    QApplication.processEvents()


def _step(fn, editor, counter: _PaintCounter) -> tuple[float, int]:
    """Time ``fn`` and the one repaint it causes; (ms, paints seen)."""
    from PySide6.QtWidgets import QApplication

    before = counter.count
    t0 = time.perf_counter()
    fn()
    QApplication.processEvents()
    if counter.count == before:
        editor.plot_widget.viewport().repaint()
    ms = (time.perf_counter() - t0) * 1e3
    return ms, counter.count - before


def _bare(editor, counter: _PaintCounter) -> tuple[float, int]:
    before = counter.count
    t0 = time.perf_counter()
    editor.plot_widget.viewport().repaint()
    ms = (time.perf_counter() - t0) * 1e3
    return ms, counter.count - before


def measure(n: int = 4096, repeats: int = REPEATS,
            compound: bool = False) -> list[dict[str, object]]:
    """Time drag steps and bare repaints, interleaved; one row each. ``compound``: on the
    :func:`compound_document` (``COMPOUND`` contours × vertices), a vertex of contour 0."""
    import pyqtgraph as pg

    rate_limit = pg.getConfigOption("mouseRateLimit")
    try:
        return _measure(n, repeats, compound)
    finally:
        pg.setConfigOptions(mouseRateLimit=rate_limit)


def _measure(n: int, repeats: int, compound: bool = False) -> list[dict[str, object]]:
    from PySide6.QtCore import QPoint, QPointF, Qt
    from PySide6.QtTest import QTest

    if compound:
        doc, editor = _build(n, compound_document())
        label = f"{COMPOUND[0]} contours × {COMPOUND[1]}"
        i = COMPOUND[1] // 4  # the top of contour 0
    else:
        doc, editor = _build(n)
        label = str(n)
        i = n // 4  # the top of the circle
    view = editor.plot_widget.viewport()
    z = np.asarray(doc.shape())
    scene = editor.view_box.mapViewToScene(QPointF(z[i].real, z[i].imag))
    p0 = editor.plot_widget.mapFromScene(scene)
    left = Qt.MouseButton.LeftButton
    QTest.mousePress(view, left, Qt.KeyboardModifier.NoModifier, p0)
    QTest.mouseMove(view, p0 + QPoint(0, -2))  # starts the gesture
    _repaint(editor)
    assert doc.previewing, "the press did not start a vertex drag"

    counter = _PaintCounter(view)
    mouse, preview, bare, paints = [], [], [], {"mouse": 0, "preview": 0, "bare": 0}
    start = np.array(doc.shape())
    for r in range(repeats):
        offset = QPoint(int(10 * np.cos(r / 5)), -20 - (r % 15))
        ms, k = _step(lambda o=offset: QTest.mouseMove(view, p0 + o), editor, counter)
        mouse.append(ms)
        paints["mouse"] += k
        z1 = start.copy()
        z1[i] += complex(0.001 * (r % 7), 0.002)
        ms, k = _step(lambda z1=z1: doc.preview_shape("start", z1), editor, counter)
        preview.append(ms)
        paints["preview"] += k
        ms, k = _bare(editor, counter)
        bare.append(ms)
        paints["bare"] += k
    QTest.keyClick(editor.plot_widget, Qt.Key.Key_Escape)  # cancel: nothing pushed
    QTest.mouseRelease(view, left, Qt.KeyboardModifier.NoModifier, p0)
    assert doc.undo_stack.count() == 0
    editor.close()

    base = statistics.median(bare)
    rows = []
    for key, name, samples in (("mouse", "mouse move → repaint", mouse),
                               ("preview", "preview_shape → repaint", preview),
                               ("bare", "baseline: bare repaint", bare)):
        med = statistics.median(samples)
        timed = key != "bare"
        rows.append({
            "step": name, "N": label, "repeats": len(samples), "median ms": round(med, 3),
            "ratio to baseline": round(med / base, 2),
            "paints per step": round(paints[key] / len(samples), 2),
            "limit ms": LIMIT_MS if timed else "",
            "ok": ("yes" if med <= LIMIT_MS else "NO") if timed else "",
        })
    return rows


def run() -> list[dict[str, object]]:
    _app()
    rows = measure(4096) + measure(COMPOUND[0] * COMPOUND[1], compound=True)
    for r in rows:
        print(f"{r['step']:<26} N={r['N']}  median {r['median ms']:.3f} ms  "
              f"×{r['ratio to baseline']} of baseline  {r['paints per step']} paint(s)/step  "
              f"{r['ok']}")
    return rows


if __name__ == "__main__":
    run()
