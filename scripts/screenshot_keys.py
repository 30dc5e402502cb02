"""Screenshots of the animation and compound-shape features: docs/screenshots/keys-window.png
(a three-key loop, the key markers on the scrubber), keys-timeline.png (the timeline pane
alone), compound-B-to-8.png (the window on the letters B and 8: the curve editor, holes and
all), pairing-Hi-to-Oh.png and pairing-pins.png (the Pairs and Pins window).

Usage::

    QT_QPA_PLATFORM=offscreen python scripts/screenshot_keys.py [--out-dir DIR]

Each shot opens a bundled example in the real main window (throw-away settings), as
File ▸ Examples does.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def _settle(app, rounds: int = 20) -> None:
    for _ in range(rounds):
        app.processEvents()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out-dir", default=str(ROOT / "docs" / "screenshots"))
    args = parser.parse_args(argv)
    out = Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)

    from PySide6.QtCore import QSettings, QStandardPaths
    from PySide6.QtWidgets import QApplication

    QStandardPaths.setTestModeEnabled(True)
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setApplicationName("FD Studio")

    from fdstudio.model.frames import frame_store
    from fdstudio.ui.main_window import MainWindow

    examples = ROOT / "resources" / "examples"
    scratch = Path(tempfile.mkdtemp(prefix="fdstudio-shot-"))

    def window_on(name: str, frame: int) -> MainWindow:
        win = MainWindow(settings=QSettings(str(scratch / f"{name}.ini"),
                                            QSettings.Format.IniFormat),
                         autosave_path=scratch / f"{name}.fdstudio")
        if not win.open_path(examples / f"{name}.fdstudio"):
            raise SystemExit(f"could not open the example {name}")
        win.resize(1400, 980)
        win.show()
        frame_store(win.document).wait(60)
        win.document.set_frame(frame)
        win.timeline.keys.follower.flush()  # the playhead at rest: its segment is shown
        frame_store(win.document).wait(60)
        _settle(app)
        return win

    # the loop circle → star → heart → circle, the playhead inside the second segment
    doc_frames = None
    win = window_on("cycle-circle-star-heart", 0)
    doc_frames = win.document.key_frames()
    q = (doc_frames[1] + doc_frames[2]) // 2
    win.document.set_frame(q)
    win.timeline.keys.follower.flush()
    frame_store(win.document).wait(60)
    _settle(app)
    win.grab().save(str(out / "keys-window.png"))
    win.timeline.grab().save(str(out / "keys-timeline.png"))
    print("wrote", out / "keys-window.png", "and", out / "keys-timeline.png",
          f"(frame {q}, keys at {list(doc_frames)})")
    win.close()

    win = window_on("compound-B-to-8", 0)
    win.grab().save(str(out / "compound-B-to-8.png"))  # the curve editor, with its panes
    print("wrote", out / "compound-B-to-8.png")
    win.close()

    # View ▸ Pairs and Pins… on "Hi" → "Oh" (contours appear and vanish) and on the arrow
    # whose three pins keep its quarter turn whole
    from fdstudio.ui.pairing import open_pairing_window

    for name, shot in (("compound-Hi-to-Oh", "pairing-Hi-to-Oh.png"),
                       ("compound-pins-untwist", "pairing-pins.png")):
        win = window_on(name, 0)
        pairing = open_pairing_window(win, win.document)
        pairing.show()
        _settle(app, 40)
        pairing.grab().save(str(out / shot))
        print("wrote", out / shot)
        pairing.close()
        win.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
