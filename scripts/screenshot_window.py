"""Screenshot the main window on the bundled example (docs/screenshots/window.png).

Usage::

    QT_QPA_PLATFORM=offscreen python scripts/screenshot_window.py
    xvfb-run -s "-screen 0 1400x1000x24" python scripts/screenshot_window.py --dark
    python scripts/screenshot_window.py --example fig2-hfs --out /tmp/w.png --frame 9

The window uses throw-away settings and autosave locations, so nothing of the user's is
read or written. ``--dark`` switches to a dark Fusion palette (UI.md: both readable).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def dark_palette():
    from PySide6.QtGui import QColor, QPalette

    p = QPalette()
    roles = {
        QPalette.ColorRole.Window: "#2b2d30", QPalette.ColorRole.WindowText: "#e6e6e6",
        QPalette.ColorRole.Base: "#1e1f22", QPalette.ColorRole.AlternateBase: "#2b2d30",
        QPalette.ColorRole.Text: "#e6e6e6", QPalette.ColorRole.Button: "#3c3f41",
        QPalette.ColorRole.ButtonText: "#e6e6e6", QPalette.ColorRole.Highlight: "#2f65ca",
        QPalette.ColorRole.HighlightedText: "#ffffff", QPalette.ColorRole.ToolTipBase: "#3c3f41",
        QPalette.ColorRole.ToolTipText: "#e6e6e6", QPalette.ColorRole.PlaceholderText: "#8c8c8c",
    }
    for role, color in roles.items():
        p.setColor(role, QColor(color))
    for role in (QPalette.ColorRole.Text, QPalette.ColorRole.WindowText,
                 QPalette.ColorRole.ButtonText):
        p.setColor(QPalette.ColorGroup.Disabled, role, QColor("#7a7a7a"))
    return p


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--example", default="fig3-casting",
                        help="an example in resources/examples (default fig3-casting)")
    parser.add_argument("--out", default=None, help="the PNG to write")
    parser.add_argument("--dark", action="store_true", help="dark palette")
    parser.add_argument("--frame", type=int, default=None, help="show this frame")
    parser.add_argument("--size", default="1400x950", help="window size WxH")
    args = parser.parse_args(argv)

    from PySide6.QtCore import QSettings, QStandardPaths
    from PySide6.QtWidgets import QApplication

    QStandardPaths.setTestModeEnabled(True)
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setApplicationName("FD Studio")
    if args.dark:
        app.setStyle("Fusion")
        app.setPalette(dark_palette())

    from fdstudio.ui.main_window import MainWindow

    scratch = Path(tempfile.mkdtemp(prefix="fdstudio-shot-"))
    window = MainWindow(settings=QSettings(str(scratch / "s.ini"), QSettings.Format.IniFormat),
                        autosave_path=scratch / "autosave.fdstudio")
    example = ROOT / "resources" / "examples" / f"{args.example}.fdstudio"
    if not window.open_path(example):
        print(f"cannot open {example}", file=sys.stderr)
        return 1
    if args.frame is not None:
        window.document.set_frame(args.frame)
    w, h = (int(v) for v in args.size.lower().split("x"))
    window.resize(w, h)
    window.show()
    for _ in range(10):
        app.processEvents()
    window.curve_editor.fit() if hasattr(window.curve_editor, "fit") else None
    for _ in range(10):
        app.processEvents()
    suffix = "-dark" if args.dark else ""
    out = Path(args.out) if args.out else ROOT / "docs" / "screenshots" / f"window{suffix}.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    if not window.grab().save(str(out)):
        print(f"cannot write {out}", file=sys.stderr)
        return 1
    print(out)
    window.files.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
