"""Screenshots of the spectrum pane: ``docs/screenshots/spectrum.png``, its epicycle tab
(``spectrum-epicycles.png``) and, when the main window imports, the whole window with the
teaching overlay (``spectrum-window.png``).

The shape is the paper's Fig. 1(e) (c(1) plus c(2), c(3), c(−4), c(5), c(11)) with c(5)
selected and the end shape's spectrum ghosted. Runs offscreen (``QT_QPA_PLATFORM=offscreen``,
the default here) or under Xvfb (``xvfb-run python scripts/screenshot_spectrum.py``).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")  # no X server: grab offscreen


def _settle(app, rounds: int = 10) -> None:
    for _ in range(rounds):
        app.processEvents()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "screenshots")
    parser.add_argument("--k", type=int, default=5, help="the selected frequency")
    ns = parser.parse_args(argv)

    from PySide6.QtCore import QSettings
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance() or QApplication(["fdstudio-screenshot"])
    from fdstudio import core
    from fdstudio.model import Document
    from fdstudio.ui.spectrum import SpectrumEditor

    ns.out.mkdir(parents=True, exist_ok=True)
    doc = Document(core.preset("fig1e"), core.preset("fig1c"))
    doc.set_selected_k(ns.k)
    doc.set_view(spectrum_ghost=True)
    pane = SpectrumEditor(doc)
    pane.resize(720, 820)
    pane.show()
    _settle(app)
    path = ns.out / "spectrum.png"
    pane.grab().save(str(path))
    print(f"wrote {path}")
    pane.show_tab("epicycles")
    pane.epicycles.set_terms(4)
    pane.epicycles.set_time(0.9)
    _settle(app)
    path = ns.out / "spectrum-epicycles.png"
    pane.grab().save(str(path))
    print(f"wrote {path}")
    pane.close()

    try:
        from fdstudio.ui.main_window import MainWindow
    except ImportError as exc:  # the studio's window lands in its own issue
        print(f"no main window yet ({exc}); pane only")
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        settings = QSettings(str(Path(tmp) / "settings.ini"), QSettings.Format.IniFormat)
        doc2 = Document(core.preset("fig1e"), core.preset("fig1c"))
        doc2.set_selected_k(ns.k)
        win = MainWindow(doc2, settings=settings, autosave_path=Path(tmp) / "autosave")
        win.resize(1500, 950)
        win.show()
        _settle(app, 20)
        path = ns.out / "spectrum-window.png"
        win.grab().save(str(path))
        print(f"wrote {path}")
        doc2.undo_stack.setClean()  # nothing to save: closing must not ask
        win.hide()
        win.deleteLater()
        _settle(app)
    return 0


if __name__ == "__main__":
    sys.exit(main())
