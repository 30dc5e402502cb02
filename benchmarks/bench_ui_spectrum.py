"""Spectrum drag: one c(k) change → every handler → curve editor and both plots repainted.

Issue 4 §5: median ≤ 8 ms at N = 4096 and ≤ 33 ms at N = 65 536. One step is what a
spectrum drag does on each mouse move, entered where the scene hands it to the pane (the
stem tip's ``sigHandleDragged``): the new c(k), ``CoefficientDrag.move`` (vertices moved by
``Δc·e^{2πi·kn/N}``, ``Document.preview_shape``), every connected handler (spectrum pane,
curve editor, teaching overlay), then a synchronous ``repaint()`` of the curve editor and of
the spectrum plots, and ``processEvents`` (which paints whatever else became dirty: the
complex plane, the inspector). The baseline, interleaved in the same run, is the same
repaint without a change. The curve editor is the real
``fdstudio.ui.curve_editor.CurveEditor`` when it imports, else a plain ``pg.PlotWidget``
drawing the shape; rows are given with each, so the pane's own share is visible.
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


def _curve_editor(document, real: bool = True):
    """The real curve editor, or a stand-in PlotWidget that redraws the shape."""
    try:
        if not real:
            raise ImportError
        from fdstudio.ui.curve_editor import CurveEditor

        return CurveEditor(document), "CurveEditor"
    except Exception:  # not written yet, or broken: measure with the stand-in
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


def _measure(n: int, spectrum_range: str, repeats: int, real: bool = True) -> dict[str, object]:
    from PySide6.QtCore import QPointF
    from PySide6.QtWidgets import QApplication, QHBoxLayout, QWidget

    from fdstudio import core
    from fdstudio.model import Document
    from fdstudio.ui.overlays.teaching import TeachingOverlay
    from fdstudio.ui.spectrum import SpectrumEditor

    app = QApplication.instance()
    doc = Document(core.preset(f"fig1e@{n}"), core.preset(f"heart@{n}"))
    doc.set_view(spectrum_range=spectrum_range)
    doc.set_selected_k(5)
    top = QWidget()
    lay = QHBoxLayout(top)
    editor, editor_kind = _curve_editor(doc, real)
    pane = SpectrumEditor(doc)
    lay.addWidget(editor)
    lay.addWidget(pane)
    overlay = TeachingOverlay(doc, editor.plot_item)
    top.resize(1280, 800)
    top.show()
    for _ in range(5):
        app.processEvents()

    tips = pane.plots.tips
    x, y = tips.handle_position(5)
    tips.sigHandleDragStarted.emit(5, QPointF(x, y))  # what a press on the c(5) tip starts
    dy = 0.05 * abs(complex(doc.descriptors()[5]))

    def paint() -> None:
        editor.repaint()
        pane.plots.repaint()
        app.processEvents()

    def step(i: int) -> None:
        tips.sigHandleDragged.emit(QPointF(x, y + dy * np.sin(0.37 * (i + 1))))
        paint()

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
    limit = LIMITS_MS.get(n)
    label = "all" if spectrum_range == "all" else "±" + spectrum_range
    top.close()
    del overlay
    return {
        "benchmark": f"drag c(5), N = {n:,}, k range {label}, with {editor_kind}",
        "ours": f"{med * 1e3:.3g} ms",
        "baseline": f"{base * 1e3:.3g} ms (repaint, no change)",
        "ratio": f"{med / base:.2f}×" if base > 0 else "",
        "target": f"≤ {limit:g} ms" if limit and spectrum_range != "all" else "",
        "met": ("yes" if med * 1e3 <= limit else "NO") if limit and spectrum_range != "all"
        else "",
        "note": f"{repeats} repeats; {pane.plots.shown_keys().size} stems drawn",
    }


def run() -> list[dict[str, object]]:
    _app()
    repeats = 30 if QUICK else 40
    rows = []
    for real in (True, False):
        for n in (4096, 65536):
            rows.append(_measure(n, "16", repeats, real))
    for n in (4096, 65536):
        rows.append(_measure(n, "all", repeats, False))
    for r in rows:
        print(r, flush=True)
    return rows


if __name__ == "__main__":
    run()
