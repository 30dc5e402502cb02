"""Spectrum drag: one c(k) change → every handler → curve editor and both plots repainted.

Issue 4 §5: median ≤ 8 ms at N = 4096 and ≤ 33 ms at N = 65 536. One step is what a
spectrum drag does on each mouse move, entered where the scene hands it to the pane (the
stem tip's ``sigHandleDragged``): the new c(k), ``CoefficientDrag.move`` (vertices moved by
``Δc·e^{2πi·kn/N}``, ``Document.preview_shape``), every connected handler (spectrum pane,
curve editor, teaching overlay), then ``processEvents``, which paints every widget the
change made dirty — the curve editor's plot, both spectrum plots, the complex plane, the
inspector — once each (a paint counter on the viewports checks that the curve editor and
the spectrum plots really were painted in every step). The baseline, interleaved in the
same run, is a bare repaint of the same views without a change (``update()`` on their
viewports, then ``processEvents``). The curve editor is the real
``fdstudio.ui.curve.CurveEditor`` when it imports, else a plain ``pg.PlotWidget``
drawing the shape; rows are given with each, so the pane's own share is visible.
The last two rows (issue 12 §5, ≤ 8 ms) drag c(5) of contour 1 of bench_ui_curve's
50-contour × 200-vertex key: the pane shows and edits that contour's spectrum, the
other 49 contours stay put (checked every step).
Set ``BENCH_QUICK=1`` for fewer repeats.
"""

from __future__ import annotations

import os
import statistics
import time

import numpy as np

TITLE = "Spectrum pane: drag → repaint"
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")
LIMITS_MS = {4096: 8.0, 65536: 33.0}


def _app():
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6.QtWidgets import QApplication

    return QApplication.instance() or QApplication([])


def _curve_editor(document, mode: str):
    """(widget, name): the real curve editor ("real", falling back to the stand-in when it
    does not import), a stand-in PlotWidget redrawing the shape ("standin"), or none."""
    if mode == "none":
        return None, "no curve editor (the spectrum pane's own share)"
    if mode == "real":
        try:
            from fdstudio.ui.curve import CurveEditor

            return CurveEditor(document), "CurveEditor"
        except Exception:  # not written yet, or broken: measure with the stand-in
            pass
    import pyqtgraph as pg

    w = pg.PlotWidget()
    curve = w.plot(pen="b")
    w.plot_item = w.getPlotItem()

    def redraw(which: str) -> None:
        if which == document.active:
            z = np.asarray(document.shape())
            curve.setData(z.real, z.imag, skipFiniteCheck=True)

    document.shape_changed.connect(redraw)
    redraw(document.active)
    return w, "stand-in pg.PlotWidget"


class _PaintCounter:
    """Counts Paint events on a viewport (proof that a step really repainted it)."""

    def __init__(self, viewport) -> None:
        from PySide6.QtCore import QEvent, QObject

        counter = self

        class Filter(QObject):
            def eventFilter(self, obj, ev) -> bool:
                if ev.type() == QEvent.Type.Paint:
                    counter.count += 1
                return False

        self.count = 0
        self._filter = Filter()
        viewport.installEventFilter(self._filter)


def _compound_document():
    """bench_ui_curve's 50-contour × 200-vertex two-key document (one definition)."""
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parent / "bench_ui_curve.py"
    spec = importlib.util.spec_from_file_location("bench_ui_curve_for_spectrum", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.compound_document(), module.COMPOUND


def _measure(n: int, spectrum_range: str, repeats: int, mode: str,
             compound: bool = False) -> dict[str, object]:
    """One row; ``compound``: on bench_ui_curve's 50-contour key (``n`` ignored), c(5) of
    its contour 0 (the pane's contour picker's first), the other 49 contours unmoved."""
    from PySide6.QtCore import QPointF
    from PySide6.QtWidgets import QApplication, QGraphicsView, QHBoxLayout, QWidget

    from fdstudio import core
    from fdstudio.model import Document
    from fdstudio.ui.overlays.teaching import TeachingOverlay
    from fdstudio.ui.spectrum import SpectrumEditor

    app = QApplication.instance()
    if compound:
        doc, (contours, per) = _compound_document()
        n = contours * per
    else:
        doc = Document(core.preset(f"fig1e@{n}"), core.preset(f"heart@{n}"))
    doc.set_view(spectrum_range=spectrum_range)
    doc.set_selected_k(5)
    top = QWidget()
    lay = QHBoxLayout(top)
    editor, editor_kind = _curve_editor(doc, mode)
    pane = SpectrumEditor(doc)
    overlay = None
    if editor is not None:
        lay.addWidget(editor)
        overlay = TeachingOverlay(doc, editor.plot_item)
    lay.addWidget(pane)
    top.resize(1280 if editor is not None else 640, 800)  # the pane gets 640 px either way
    top.show()
    for _ in range(5):
        app.processEvents()

    tips = pane.plots.tips
    x, y = tips.handle_position(5)
    tips.sigHandleDragStarted.emit(5, QPointF(x, y))  # what a press on the c(5) tip starts
    # the blobs' c(5) can be ~0: move it by a share of the contour's c(1) instead, and
    # above 0 (an amplitude dragged below 0 stays 0, so the shape would not move)
    dy = 0.05 * abs(complex(pane.spectrum()[1 if compound else 5]))
    bias = 1.5 if compound else 0.0
    assert not compound or (len(doc.key(doc.key_index()).holes) > 1
                            and pane.contour_range() == (0, per))
    start = np.array(doc.shape())

    editor_views = []
    if editor is not None:
        editor_views = [v for v in editor.findChildren(QGraphicsView) if v.isVisible()]
        if isinstance(editor, QGraphicsView):
            editor_views.append(editor)
    counters = [_PaintCounter(v.viewport()) for v in editor_views[:1] + [pane.plots]]
    views = editor_views + [pane.plots, pane.complex_view]

    def paint() -> None:
        for v in views:
            v.viewport().update()
        app.processEvents()

    def step(i: int) -> None:
        before = [c.count for c in counters]
        tips.sigHandleDragged.emit(QPointF(x, y + dy * (bias + np.sin(0.37 * (i + 1)))))
        app.processEvents()
        painted = [c.count - b for c, b in zip(counters, before, strict=True)]
        assert min(painted) >= 1, f"a view was not repainted: {painted}"
        if compound:  # contour 0 moved, the other contours did not
            z = np.asarray(doc.shape())
            assert not np.array_equal(z[:per], start[:per])
            assert np.array_equal(z[per:], start[per:])

    for i in range(5):  # warm-up (FFT plans, caches, first paint)
        step(i)
        paint()
    t_step, t_base = [], []
    for i in range(repeats):
        t0 = time.perf_counter()
        step(i)
        t_step.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        paint()
        t_base.append(time.perf_counter() - t0)
    pane.cancel_drag()
    tips.sigHandleDragFinished.emit()
    assert doc.undo_stack.count() == 0
    med, base = statistics.median(t_step), statistics.median(t_base)
    limit = LIMITS_MS.get(n) if mode != "none" and spectrum_range != "all" else None
    if compound:
        limit = LIMITS_MS[4096] if mode != "none" else None  # issue 12 §5: ≤ 8 ms
    label = "all" if spectrum_range == "all" else "±" + spectrum_range
    stems = pane.plots.shown_keys().size
    top.close()
    del overlay
    what = (f"contour 1 of {contours} × {per} (N = {n:,} in all)" if compound
            else f"N = {n:,}")
    return {
        "benchmark": f"drag c(5), {what}, k range {label}, with {editor_kind}",
        "ours": f"{med * 1e3:.3g} ms",
        "baseline": f"{base * 1e3:.3g} ms (bare repaint)",
        "ratio": f"{med / base:.2f}×" if base > 0 else "",
        "target": f"≤ {limit:g} ms" if limit else "",
        "met": ("yes" if med * 1e3 <= limit else "NO") if limit else "",
        "note": f"median of {repeats}; {stems} stems drawn",
    }


def run() -> list[dict[str, object]]:
    _app()
    repeats = 30 if QUICK else 40
    rows = []
    for mode, ranges in (("real", ("16",)), ("none", ("16", "all"))):
        for spectrum_range in ranges:
            for n in (4096, 65536):
                rows.append(_measure(n, spectrum_range, repeats, mode))
                print(rows[-1], flush=True)
    for mode in ("real", "none"):  # issue 12 §5: a 50-contour key
        rows.append(_measure(0, "16", repeats, mode, compound=True))
        print(rows[-1], flush=True)
    return rows


if __name__ == "__main__":
    run()
