"""End-to-end driver run by test_e2e_xvfb.py in a real X session (xcb platform).

It uses the app as a person would: the real main window, the real import dialog
(accepted with its defaults), a real mouse drag on a spectrum stem, the timeline's
mode box driven from the keyboard, the frame scrubber, and the export path the Export
dialog runs. It prints one JSON line of what it saw.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from PySide6.QtCore import QPoint, QPointF, Qt, QTimer
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication, QDialog


def settle(n: int = 5) -> None:
    for _ in range(n):
        QApplication.processEvents()
        QTest.qWait(10)


def main() -> int:
    svg, out_dir = Path(sys.argv[1]), Path(sys.argv[2])
    app = QApplication(sys.argv[:1])
    app.setApplicationName("FD Studio e2e")
    from fdstudio import core
    from fdstudio.io.export import ExportOptions
    from fdstudio.io.frame_render import Style
    from fdstudio.ui.export_dialog import perform_export
    from fdstudio.ui.main_window import MainWindow

    result: dict = {"platform": app.platformName()}
    win = MainWindow()
    win.resize(1300, 900)
    win.show()
    QTest.qWaitForWindowExposed(win)
    settle()
    doc = win.document

    # 1. import the SVG as the start shape through the real dialog, accepted as shown
    def accept_dialog():
        w = QApplication.activeModalWidget()
        if isinstance(w, QDialog):
            result["import_dialog"] = type(w).__name__
            if getattr(w, "offers_compound", False):  # the single-outline path is tested here
                w.one_outline.setChecked(True)
            w.accept()
        else:
            QTimer.singleShot(100, accept_dialog)

    doc.set_active("start")
    QTimer.singleShot(300, accept_dialog)
    result["imported"] = bool(win.run_import(str(svg)))
    settle()
    result["undo_text_import"] = doc.undo_stack.undoText()
    z_imported = np.array(doc.shape("start"))
    result["n_start"] = int(z_imported.size)

    # 2. drag the |c(3)| stem tip upwards with the mouse
    plots = win.spectrum.plots
    vb = plots.amp_vb
    c_before = core.descriptors(z_imported)
    x, y = plots.tips.handle_position(3)
    p0 = plots.mapFromScene(vb.mapViewToScene(QPointF(x, y)))
    p1 = p0 + QPoint(0, -40)
    vp = plots.viewport()
    QTest.mouseMove(vp, p0)
    settle()
    QTest.mousePress(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, p0)
    for i in range(1, 9):
        QTest.mouseMove(vp, QPoint(p0.x(), round(p0.y() + i * (p1.y() - p0.y()) / 8)))
        settle(2)
    QTest.mouseRelease(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, p1)
    settle()
    c_after = core.descriptors(np.array(doc.shape("start")))
    changed = np.nonzero(np.abs(c_after - c_before) > 1e-9)[0]
    result["edited_k"] = [int(k) for k in core.frequencies(c_after.size)[changed]]
    result["amp_before"] = float(abs(c_before[3]))
    result["amp_after"] = float(abs(c_after[3]))
    result["undo_text_edit"] = doc.undo_stack.undoText()

    # 3. preview HFS: choose it in the timeline's mode box with the keyboard, then scrub
    box = win.timeline.controls.mode
    box.setFocus()
    for _ in range(box.count()):
        if box.currentData() == "hfs":
            break
        QTest.keyClick(box, Qt.Key.Key_Down)
        settle(2)
    result["mode"] = doc.settings.mode
    q_mid = doc.settings.frames // 2
    win.timeline.scrubber.setValue(q_mid)
    settle()
    result["frame"] = doc.frame
    result["frames"] = doc.settings.frames
    seq = doc.sequence()
    a, b = doc.matched_pair()
    expected = core.interpolate(a, b, doc.settings.frames, "hfs",
                                **doc.settings.interpolation_options())
    result["sequence_matches_core"] = bool(np.allclose(seq, expected, atol=1e-12))
    shot = out_dir / "e2e-window.png"
    win.grab().save(str(shot))
    result["screenshot"] = str(shot)

    # 4. export an animated GIF by the Export dialog's own code path
    gif = out_dir / "morph.gif"
    style = Style(width=240, height=200, margin=10, stroke="#000000", fill=None,
                  background="#ffffff", stroke_width=2.0)
    result["exported"] = bool(perform_export(win, doc, "gif", str(gif),
                                             ExportOptions(style=style)))
    result["gif"] = str(gif)
    doc.undo_stack.setClean()
    win.close()
    settle()
    print("E2E " + json.dumps(result), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
