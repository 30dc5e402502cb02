"""Screenshots of the timeline (docs/screenshots/timeline.png, timeline-sheet.png,
timeline-window.png) and an exported contact sheet (docs/screenshots/contact-sheet.png).

Usage::

    QT_QPA_PLATFORM=offscreen python scripts/screenshot_timeline.py
    python scripts/screenshot_timeline.py --example fig2-hfs --frame 9 --out-dir /tmp/shots

The timeline pane is shown on the example (default: the paper's Fig. 3, casting) with the
compare view on (casting against HFS, the paper's Figs. 3 and 4); the contact sheet is
written by the exporter itself (``fdstudio.io.export``), the same file File ▸ Export…
makes. The main window is shot too when it exists, with throw-away settings.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def _settle(app, rounds: int = 15) -> None:
    for _ in range(rounds):
        app.processEvents()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--example", default="fig3-casting",
                        help="an example in resources/examples (default fig3-casting)")
    parser.add_argument("--frame", type=int, default=9, help="the frame shown (default 9)")
    parser.add_argument("--out-dir", default=str(ROOT / "docs" / "screenshots"))
    args = parser.parse_args(argv)
    out = Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)

    from PySide6.QtCore import QSettings, QStandardPaths
    from PySide6.QtWidgets import QApplication

    QStandardPaths.setTestModeEnabled(True)
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setApplicationName("FD Studio")

    from fdstudio.io.export import ExportOptions, export_frames
    from fdstudio.io.frame_render import Style
    from fdstudio.io.project import load_project
    from fdstudio.model import Document
    from fdstudio.model.frames import frame_store
    from fdstudio.ui.timeline import TimelinePane

    example = ROOT / "resources" / "examples" / f"{args.example}.fdstudio"
    state = load_project(example)
    doc = Document()
    doc.load_state(state, str(example))
    doc.set_frame(args.frame)
    doc.set_view(compare=True, compare_mode="hfs" if doc.settings.mode == "cast" else "cast")

    pane = TimelinePane(doc)
    pane.resize(1400, 380)
    pane.show()
    frame_store(doc).wait(30)
    pane.compare.other.wait(30)
    _settle(app)
    pane.grab().save(str(out / "timeline.png"))
    pane.tabs.setCurrentIndex(1)
    _settle(app)
    pane.grab().save(str(out / "timeline-sheet.png"))
    print("wrote", out / "timeline.png", "and", out / "timeline-sheet.png")

    sheet = out / "contact-sheet.png"
    style = Style(width=1000, height=1000, margin=10, stroke_width=1.6, stroke="#1b1b1b",
                  fill=None, background="#ffffff")
    export_frames(frame_store(doc).frames(), sheet, "sheet-png",
                  ExportOptions(style=style, columns=5, overwrite=True))
    print("wrote", sheet)

    try:
        from fdstudio.ui.main_window import MainWindow
    except ImportError:
        return 0
    scratch = Path(tempfile.mkdtemp(prefix="fdstudio-shot-"))
    try:
        window = MainWindow(settings=QSettings(str(scratch / "s.ini"),
                                               QSettings.Format.IniFormat),
                            autosave_path=scratch / "autosave.fdstudio")
    except TypeError:  # an older main window without those arguments
        window = MainWindow()
    opened = window.open_path(example) if hasattr(window, "open_path") else False
    if not opened:
        window.document.load_state(state, str(example))
    window.document.set_frame(args.frame)
    window.document.set_view(onion=3)
    window.resize(1400, 980)
    window.show()
    frame_store(window.document).wait(30)
    _settle(app)
    window.grab().save(str(out / "timeline-window.png"))
    print("wrote", out / "timeline-window.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
