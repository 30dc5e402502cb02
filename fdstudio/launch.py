"""Start the GUI (``make run``, ``fdstudio`` with no subcommand, ``fdstudio FILE.fdstudio``)."""

from __future__ import annotations

import os
import sys
from typing import cast


def _no_display() -> bool:
    if sys.platform != "linux":
        return False
    if os.environ.get("QT_QPA_PLATFORM", "").split(":")[0] in ("offscreen", "minimal", "vnc"):
        return False
    return not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def _qt_missing() -> str | None:
    """Why the window cannot start here for want of PySide6 or pyqtgraph (one line), or None.

    The engine alone (README, "Installing") has neither; its commands still work. Told
    without importing fdstudio.io (numpy, scipy), which the first paint must not wait
    for, and without importing pyqtgraph (imported after it).
    """
    import importlib.util

    headless = "the headless commands work without them (fdstudio export --help)"
    try:
        from PySide6 import QtWidgets  # noqa: F401
    except ImportError as exc:
        if (isinstance(exc, ModuleNotFoundError)
                and (exc.name or "").split(".")[0] in ("PySide6", "shiboken6")):
            return (f"the window needs PySide6 and pyqtgraph; PySide6 is not installed here "
                    f"(pip install PySide6-Essentials pyqtgraph); {headless}")
        reason = " ".join(str(exc).split())  # installed, but e.g. a system library is missing
        return f"the window needs PySide6, which does not load here ({reason}); {headless}"
    if importlib.util.find_spec("pyqtgraph") is None:
        return (f"the window needs pyqtgraph, which is not installed here "
                f"(pip install pyqtgraph); {headless}")
    return None


def launch_gui(args: list[str]) -> int:
    """Open the main window, on ``args[0]`` if a project file is given.

    The window's shell (title, size, a skeleton of the panes) is painted before numpy,
    scipy and pyqtgraph are imported; the panes are built right after that first paint
    (``MainWindow(deferred=True)``), and only then is an autosave left by a crash offered,
    the file named on the command line opened and ``--play`` started. If the autosave is
    recovered, the file named on the command line is not opened over it.
    """
    if _no_display():
        print(
            "fdstudio: no display found (DISPLAY/WAYLAND_DISPLAY unset) — the window cannot "
            "open here; use the headless command instead, e.g. `fdstudio export --help`, "
            "or run under xvfb-run",
            file=sys.stderr,
        )
        return 2
    why = _qt_missing()
    if why is not None:
        print(f"fdstudio: error: {why}", file=sys.stderr)
        return 2
    from PySide6.QtWidgets import QApplication

    # the Qt applications fdstudio makes are QApplications (here and io.qt_offscreen)
    app = cast(QApplication, QApplication.instance() or QApplication(sys.argv[:1]))
    app.setApplicationName("FD Studio")
    app.setOrganizationName("fdstudio")
    from fdstudio.ui.collector import GarbageCollector

    GarbageCollector(app)  # cycles collected from the event loop, never inside a Qt call
    from fdstudio.resources import APP_ID, app_icon

    app.setDesktopFileName(APP_ID)
    app.setWindowIcon(app_icon(largest=64))  # every size once built (see app_icon)

    from fdstudio.ui.main_window import MainWindow

    window = MainWindow(deferred=True)
    if sys.platform == "darwin":
        from fdstudio.ui.file_open import install_file_open_handler

        # double-clicked .fdstudio files (opened once the window is built); elsewhere
        # they come on the command line, and an application-wide Python event filter
        # would slow every event (the first paint by 20-30 ms)
        install_file_open_handler(app, window.open_path)
    window.when_ready(lambda: app.setWindowIcon(app_icon()))
    window.when_ready(lambda: after_start(window, args))
    window.show()
    return app.exec()


def after_start(window, args: list[str]) -> None:
    """Once the window is built: offer an autosave, open the file named, ``--play``."""
    recovered = window.offer_recovery()
    files = [a for a in args if not a.startswith("-")]
    if files and not recovered:
        window.open_path(files[0])
    if "--play" in args:
        start_playing(window)


def start_playing(window) -> bool:
    """Play the timeline (``make run`` opens on an example that already animates)."""
    player = getattr(getattr(window, "timeline", None), "player", None)
    if player is None:
        return False
    player.play()
    return player.is_playing()


def main() -> int:
    return launch_gui(sys.argv[1:])


if __name__ == "__main__":
    sys.exit(main())
