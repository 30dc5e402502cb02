"""Scrubbing a 1000-frame, 4096-vertex sequence: set_frame → onion skin + timeline repainted.

Issue 5 §2: each frame shown in at most 16 ms (median). One step is what scrubbing does:
``Document.set_frame(q)`` at a random q, every connected handler (the onion-skin overlay
sets the current frame and 2 + 2 neighbours in the curve editor; the scrubber, the frame
label and the four plots' current-frame lines in the timeline; the compare view when on),
then ``processEvents``, in which Qt paints every widget the change made dirty (what the
user sees); a second row forces a synchronous ``repaint()`` of the whole curve editor and
the whole timeline pane first (the worst case). The baseline, interleaved in the same
run, is a bare pyqtgraph PlotWidget given one 4096-vertex curve (``setData`` + paint) —
the least any frame change can cost. The curve editor is the real ``CurveEditor`` when it imports,
else a ``pg.PlotWidget``. Also measured: how long the 1000 × 4096 frames and their
quality curves take in the worker thread, and the longest the event loop went without
running a 5 ms timer meanwhile (the window never freezes). ``BENCH_QUICK=1``: fewer steps.
"""

from __future__ import annotations

import os
import random
import statistics
import time

import numpy as np

TITLE = "Timeline: scrubbing 1000 frames × 4096 vertices"
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")
LIMIT_MS = 16.0
N = 4096
FRAMES = 999  # Q: 1000 frames


def _app():
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PySide6.QtWidgets import QApplication

    return QApplication.instance() or QApplication([])


def _editor(document):
    try:
        from fdstudio.ui.curve import CurveEditor

        editor = CurveEditor(document)
        return editor, editor.plot_item, "CurveEditor"
    except Exception:
        import pyqtgraph as pg

        w = pg.PlotWidget()
        z = np.concatenate((document.shape("start"), document.shape("start")[:1]))
        w.plot(z.real, z.imag)
        return w, w.getPlotItem(), "pg.PlotWidget stand-in"


def _responsiveness(app, document, store) -> tuple[float, float]:
    """Seconds until frames + quality are ready after a change, and the longest
    gap between ticks of a 5 ms timer meanwhile (ms)."""
    from PySide6.QtCore import QTimer

    from fdstudio.model import SetSettingsCommand

    ticks: list[float] = []
    timer = QTimer()
    timer.setInterval(5)
    timer.timeout.connect(lambda: ticks.append(time.perf_counter()))
    timer.start()
    t0 = time.perf_counter()
    document.undo_stack.push(SetSettingsCommand(document, document.settings.replace(
        frames=FRAMES, mode="hfs", law="linear")))
    ticks.append(time.perf_counter())
    while store.frames() is None or store.quality() is None:
        app.processEvents()
        time.sleep(0.001)
    elapsed = time.perf_counter() - t0
    timer.stop()
    gaps = np.diff(ticks) if len(ticks) > 1 else np.array([elapsed])
    return elapsed, float(gaps.max() * 1000)


def run() -> list[dict]:
    app = _app()
    import pyqtgraph as pg

    from fdstudio import core
    from fdstudio.core import MorphSettings
    from fdstudio.model import Document
    from fdstudio.model.frames import frame_store
    from fdstudio.ui.overlays.onion import OnionSkinOverlay
    from fdstudio.ui.timeline import TimelinePane

    doc = Document(core.preset(f"star:5@{N}"), core.preset(f"heart@{N}"),
                   MorphSettings(mode="hfs", frames=19))
    editor, plot_item, editor_kind = _editor(doc)
    overlay = OnionSkinOverlay(doc, plot_item)
    pane = TimelinePane(doc)
    editor.resize(640, 560)
    pane.resize(1280, 330)
    editor.show()
    pane.show()
    store = frame_store(doc)
    compute_s, worst_gap_ms = _responsiveness(app, doc, store)
    assert store.frames().shape == (FRAMES + 1, N)

    bare = pg.PlotWidget()
    bare.resize(640, 560)
    bare_curve = bare.plot()
    bare.show()
    frames = store.frames()
    for _ in range(5):
        app.processEvents()

    rng = random.Random(5)
    steps = 30 if QUICK else 120

    def scrub(q: int, forced: bool) -> float:
        t0 = time.perf_counter()
        doc.set_frame(q)
        if forced:
            editor.repaint()
            pane.repaint()
        app.processEvents()  # Qt paints every widget made dirty
        return time.perf_counter() - t0

    def baseline(q: int, forced: bool) -> float:
        z = frames[q]
        t0 = time.perf_counter()
        bare_curve.setData(z.real, z.imag)
        if forced:
            bare.repaint()
        app.processEvents()
        return time.perf_counter() - t0

    rows = []
    cases = (("plots tab", False, lambda: pane.tabs.setCurrentIndex(0)),
             ("plots tab, forced full repaint", True, lambda: pane.tabs.setCurrentIndex(0)),
             ("contact sheet tab", False, lambda: pane.tabs.setCurrentIndex(1)),
             ("plots + compare view", False, lambda: (pane.tabs.setCurrentIndex(0),
                                                      doc.set_view(compare=True))))
    for label, forced, setup in cases:
        setup()
        for _ in range(10):
            app.processEvents()
        store2 = pane.compare.other
        while pane.compare.isVisible() and (store2.frames() is None or store2.busy()):
            app.processEvents()
            time.sleep(0.001)
        for q in (1, 2, 3):  # warm-up
            scrub(q, forced)
            baseline(q, forced)
        ours, base = [], []
        for _ in range(steps):
            q = rng.randrange(0, FRAMES + 1)
            ours.append(scrub(q, forced))
            base.append(baseline(q, forced))
        med = statistics.median(ours) * 1000
        bmed = statistics.median(base) * 1000
        rows.append({
            "view": label, "N": N, "frames": FRAMES + 1, "steps": steps,
            "median ms": round(med, 2), "p90 ms": round(float(np.percentile(ours, 90)) * 1000, 2),
            "baseline ms": round(bmed, 2), "ratio": round(med / bmed, 2),
            "limit ms": LIMIT_MS, "met": "yes" if med <= LIMIT_MS else "NO",
            "editor": editor_kind,
        })
    rows.append({"view": "frames + quality in the worker", "N": N, "frames": FRAMES + 1,
                 "median ms": round(compute_s * 1000, 1),
                 "p90 ms": f"longest event-loop gap {worst_gap_ms:.0f} ms"})
    overlay.detach()
    for w in (editor, pane, bare):
        w.close()
    return rows


if __name__ == "__main__":
    for r in run():
        print(r)
