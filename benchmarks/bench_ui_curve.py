"""Curve editor: a vertex drag step at N = 4096 → the editor repainted (median ≤ 8 ms).

Issue 3 §6. Rows:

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


def _app():
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6.QtWidgets import QApplication

    return QApplication.instance() or QApplication([])


def _build(n: int):
    import pyqtgraph as pg
    from PySide6.QtTest import QTest

    from fdstudio import core
    from fdstudio.model import Document
    from fdstudio.ui.curve import CurveEditor

    pg.setConfigOptions(mouseRateLimit=0)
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


def measure(n: int = 4096, repeats: int = REPEATS) -> list[dict[str, object]]:
    """Time drag steps and bare repaints, interleaved; one row each."""
    import pyqtgraph as pg

    rate_limit = pg.getConfigOption("mouseRateLimit")
    try:
        return _measure(n, repeats)
    finally:
        pg.setConfigOptions(mouseRateLimit=rate_limit)


def _measure(n: int, repeats: int) -> list[dict[str, object]]:
    from PySide6.QtCore import QPoint, QPointF, Qt
    from PySide6.QtTest import QTest

    doc, editor = _build(n)
    view = editor.plot_widget.viewport()
    z = np.asarray(doc.shape())
    i = n // 4  # the top of the circle
    scene = editor.view_box.mapViewToScene(QPointF(z[i].real, z[i].imag))
    p0 = editor.plot_widget.mapFromScene(scene)
    left = Qt.MouseButton.LeftButton
    QTest.mousePress(view, left, Qt.KeyboardModifier.NoModifier, p0)
    QTest.mouseMove(view, p0 + QPoint(0, -2))  # starts the gesture
    _repaint(editor)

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
            "step": name, "N": n, "repeats": len(samples), "median ms": round(med, 3),
            "ratio to baseline": round(med / base, 2),
            "paints per step": round(paints[key] / len(samples), 2),
            "limit ms": LIMIT_MS if timed else "",
            "ok": ("yes" if med <= LIMIT_MS else "NO") if timed else "",
        })
    return rows


def run() -> list[dict[str, object]]:
    _app()
    rows = measure(4096)
    for r in rows:
        print(f"{r['step']:<26} N={r['N']}  median {r['median ms']:.3f} ms  "
              f"×{r['ratio to baseline']} of baseline  {r['paints per step']} paint(s)/step  "
              f"{r['ok']}")
    return rows


if __name__ == "__main__":
    run()
