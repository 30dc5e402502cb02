"""Start-up (issue 15 §5): the window's shell is painted before numpy, scipy and pyqtgraph
are imported, and the panes are built right after that first paint.

The launcher runs in a subprocess (a fresh interpreter, so ``sys.modules`` says what was
imported before the first paint) with a scratch HOME; ``MainWindow(deferred=True)`` is also
driven in-process: keys, a close and a file arriving while the panes are being built.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QMimeData, QPointF, QSize, Qt, QUrl
from PySide6.QtGui import QColor, QDropEvent, QImage, QPalette
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication

from fdstudio.io.project import load_project
from fdstudio.ui.main_window import LoadingSkeleton, MainWindow, fitted_size

ROOT = Path(__file__).resolve().parents[3]
EXAMPLE = ROOT / "resources" / "examples" / "compound-B-to-8.fdstudio"
HEAVY = ("numpy", "scipy", "pyqtgraph", "fdstudio.core", "fdstudio.model", "fdstudio.io")

#: runs fdstudio.launch.launch_gui with QApplication.exec replaced by: note what is
#: imported at the first paint, wait for the complete window, describe it as JSON
_LAUNCH = """
import json, sys
from PySide6.QtCore import QEvent, QObject
from PySide6.QtWidgets import QApplication, QMainWindow

HEAVY = %(heavy)r
report = {}

class Watch(QObject):
    def eventFilter(self, obj, ev):
        if ev.type() == QEvent.Type.Paint and "first_paint" not in report:
            w = obj.window() if hasattr(obj, "window") else None
            if isinstance(w, QMainWindow):
                report["first_paint"] = {
                    "heavy": [m for m in HEAVY if m in sys.modules],
                    "title": w.windowTitle(), "size": [w.width(), w.height()],
                    "room": [w.screen().availableGeometry().width(),
                             w.screen().availableGeometry().height()],
                    "central": w.centralWidget().objectName(),
                    "menus": len(w.menuBar().actions())}
        return False

def fake_exec(*_args):
    app = QApplication.instance()
    app.installEventFilter(Watch(app))
    window = next(w for w in app.topLevelWidgets() if isinstance(w, QMainWindow))
    while not (window.is_ready() and window.timeline.frames() is not None):
        app.processEvents()
    for _ in range(20):
        app.processEvents()
    report["complete"] = {
        "title": window.windowTitle(), "size": [window.width(), window.height()],
        "central": window.centralWidget().objectName(),
        "menus": [a.text() for a in window.menuBar().actions()],
        "path": window.document.path,
        "playing": window.timeline.player.is_playing(),
        "frames": len(window.timeline.frames()),
        "toolbar": [b.toolButtonStyle().name for b in
                    (window.toolbar.widgetForAction(a) for a in window.toolbar.actions())
                    if hasattr(b, "toolButtonStyle")]}
    report["closed"] = window.close()  # as a user quits: the settings are saved
    print(json.dumps(report), flush=True)
    return 0

QApplication.exec = fake_exec
%(entry)s
"""
#: how the window is started: ``make run`` (fdstudio.launch) and ``fdstudio`` (__main__)
ENTRIES = {"launch": "from fdstudio.launch import main\nsys.exit(main())",
           "fdstudio": "from fdstudio.__main__ import main\nsys.exit(main())"}


def _launch(tmp_path, *args: str, code: str | None = None, entry: str = "launch",
            screen: tuple[int, int] | None = None) -> subprocess.CompletedProcess:
    home = tmp_path / "home"
    home.mkdir(exist_ok=True)
    platform = "offscreen"
    if screen is not None:  # a screen of that size (the offscreen platform's is 800×600)
        config = tmp_path / "screen.json"
        config.write_text(json.dumps({"screens": [{
            "name": "screen", "x": 0, "y": 0, "width": screen[0], "height": screen[1],
            "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]}), encoding="utf-8")
        platform = f"offscreen:configfile={config}"
    env = dict(os.environ, HOME=str(home), XDG_CONFIG_HOME=str(home / ".config"),
               XDG_DATA_HOME=str(home / ".local" / "share"),
               XDG_CACHE_HOME=str(home / ".cache"), QT_QPA_PLATFORM=platform,
               PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    program = code if code is not None else _LAUNCH % {"heavy": HEAVY,
                                                        "entry": ENTRIES[entry]}
    return subprocess.run([sys.executable, "-c", program, *args], capture_output=True,
                          text=True, timeout=120, env=env, cwd=ROOT)


@pytest.mark.parametrize("entry", sorted(ENTRIES))
def test_the_launcher_paints_before_the_heavy_imports_then_builds_the_window(tmp_path,
                                                                            entry):
    project = tmp_path / "mine.fdstudio"
    project.write_bytes(EXAMPLE.read_bytes())
    out = _launch(tmp_path, str(project), "--play", entry=entry)
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout.strip().splitlines()[-1])
    first, done = report["first_paint"], report["complete"]
    # the first paint: the shell, with nothing of numpy, scipy, pyqtgraph or the model
    assert first["heavy"] == []
    assert first["title"] == "FD Studio"
    assert first["central"] == "loading_skeleton"
    assert first["menus"] == 0
    # then the complete window, at the size the shell had, on the file named, playing
    assert done["central"] == "outer_splitter"
    assert [m.replace("&", "") for m in done["menus"]] == [
        "File", "Edit", "View", "Shape", "Frequency", "Timeline", "Help"]
    assert Path(done["path"]).resolve() == project.resolve()
    assert done["title"] == "mine.fdstudio — FD Studio"
    assert done["playing"] is True
    assert done["frames"] > 1
    # the shell opened at the size that fits the screen (the first start: no minimum size
    # is known from a last session, so the built window may grow to its panes' minimum)
    fitted = fitted_size(QSize(*first["room"]), QSize(0, 0))
    assert first["size"] == [fitted.width(), fitted.height()]
    assert done["size"][0] >= first["size"][0] and done["size"][1] >= first["size"][1]


@pytest.mark.parametrize("screen", [(1024, 700), (1600, 1000)])
def test_the_second_start_paints_at_the_final_size_with_the_final_toolbar(tmp_path,
                                                                          screen):
    first = json.loads(_launch(tmp_path, screen=screen).stdout.strip().splitlines()[-1])
    again = json.loads(_launch(tmp_path, screen=screen).stdout.strip().splitlines()[-1])
    assert first["closed"] and again["closed"]
    assert again["first_paint"]["size"] == again["complete"]["size"]
    assert again["complete"]["size"] == first["complete"]["size"]
    assert again["complete"]["toolbar"] == first["complete"]["toolbar"]
    assert "ToolButtonTextBesideIcon" in again["complete"]["toolbar"]


@pytest.mark.parametrize("args", [[], ["--play"], [f"example:{EXAMPLE.stem}"]])
def test_fdstudio_opens_the_window_without_importing_the_cli(tmp_path, args):
    out = _launch(tmp_path, *args, entry="fdstudio")
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout.strip().splitlines()[-1])
    assert report["first_paint"]["heavy"] == []
    assert report["complete"]["central"] == "outer_splitter"
    if args and args[0].startswith("example:"):  # opened as a copy of the example
        assert report["complete"]["title"].startswith(f"{EXAMPLE.stem} (example copy)")


def test_a_pane_that_cannot_be_built_ends_the_launch_with_an_error(tmp_path):
    code = ("import sys; sys.modules['fdstudio.ui.timeline'] = None\n"
            "from fdstudio.launch import launch_gui\n"
            "sys.exit(launch_gui([]))\n")
    out = _launch(tmp_path, code=code)
    assert out.returncode == 1
    assert "ModuleNotFoundError" in out.stderr and "fdstudio.ui.timeline" in out.stderr


def test_importing_the_window_module_imports_no_pane():
    code = ("import sys\nimport fdstudio.launch, fdstudio.ui.main_window\n"
            f"print([m for m in {HEAVY!r} if m in sys.modules])\n"
            "print([m for m in sys.modules if m.startswith('fdstudio.ui.') and m not in "
            "('fdstudio.ui.main_window', 'fdstudio.ui.theme')])\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, env={**os.environ, "QT_QPA_PLATFORM": "offscreen"})
    assert out.returncode == 0, out.stderr
    assert out.stdout.split("\n")[:2] == ["[]", "[]"]


def test_the_icon_set_before_the_first_show_is_the_small_sizes(qapp):
    from fdstudio.resources import app_icon, icon_paths

    small = {s.width() for s in app_icon(largest=64).availableSizes()}
    every = {s.width() for s in app_icon().availableSizes()}
    assert small == {s for s in icon_paths() if s <= 64} and small
    assert every == set(icon_paths()) and max(every) > 64


# -- MainWindow(deferred=True) in-process ----------------------------------------------
@pytest.fixture
def shell(make_main_window):
    w = make_main_window(show=False, deferred=True)
    yield w
    if w.is_ready():
        w.files.shutdown()


def test_the_shell_has_the_title_size_and_skeleton_and_no_panes(shell):
    assert not shell.is_ready()
    assert shell.windowTitle() == "FD Studio"
    assert isinstance(shell.centralWidget(), LoadingSkeleton)
    assert not hasattr(shell, "document") and not hasattr(shell, "curve_editor")
    assert shell.menuBar().actions() == []
    assert shell.acceptDrops()


@pytest.mark.parametrize("dark", [False, True])
def test_the_skeleton_paints_the_panes_in_the_palettes_colours(qtbot, dark):
    skeleton = LoadingSkeleton()
    qtbot.addWidget(skeleton)
    if dark:
        palette = QPalette(skeleton.palette())
        for role, name in ((QPalette.ColorRole.Window, "#2b2b2b"),
                           (QPalette.ColorRole.Base, "#1e1e1e"),
                           (QPalette.ColorRole.Text, "#e0e0e0"),
                           (QPalette.ColorRole.WindowText, "#e0e0e0")):
            palette.setColor(role, QColor(name))
        skeleton.setPalette(palette)
    skeleton.resize(1000, 640)
    image = QImage(skeleton.size(), QImage.Format.Format_ARGB32)
    image.fill(QColor("#123456"))
    skeleton.render(image)
    base = skeleton.palette().color(skeleton.palette().ColorRole.Base)
    rects = skeleton.pane_rects()
    # every pane's outline is inside the widget, the top two side by side over the timeline
    for rect in rects.values():
        assert skeleton.rect().contains(rect)
    assert rects["curve"].right() < rects["spectrum"].left()
    assert rects["curve"].bottom() < rects["timeline"].top()
    assert rects["timeline"].contains(rects["plots"])
    # the plots' background where the curve editor, the spectrum and the timeline's plots
    # will be (a point away from the "Loading…" text)
    for name in ("curve", "spectrum", "plots"):
        r = rects[name]
        point = r.topLeft() + (r.bottomRight() - r.topLeft()) / 5
        assert QColor(image.pixel(point)) == base, name
    # "Loading…" is written in the middle of the curve editor's place: text-coloured pixels
    centre = rects["curve"].center()
    ink = [image.pixelColor(x, y).lightness() for x in range(centre.x() - 40, centre.x() + 40)
           for y in range(centre.y() - 8, centre.y() + 8)]
    if dark:
        assert max(ink) > base.lightness() + 60
    else:
        assert min(ink) < base.lightness() - 60


def test_finish_builds_the_window_after_the_first_paint(shell, qtbot):
    shell.show()
    QTest.qWaitForWindowExposed(shell)
    qtbot.waitUntil(shell.is_ready, timeout=20000)
    assert shell.centralWidget() is shell.outer_splitter
    assert shell.windowTitle() == shell.files.title()
    assert [a.text().replace("&", "") for a in shell.menuBar().actions()][0] == "File"
    assert shell.toolbar.isVisible() and shell.statusBar() is shell.status
    assert shell.focus_frame is not None
    assert shell.timeline.frames() is not None or shell.timeline.store.busy()
    # the shell's skeleton is gone with the placeholder central widget
    assert shell.findChild(LoadingSkeleton) is None


def test_a_shell_never_painted_is_built_all_the_same(qtbot, dialogs, settings, tmp_path,
                                                    monkeypatch):
    monkeypatch.setattr(MainWindow, "UNPAINTED_MS", 50)
    w = MainWindow(settings=settings, autosave_path=tmp_path / "a.fdstudio", deferred=True)
    qtbot.addWidget(w)
    assert not w.isVisible() and not w.is_ready()
    qtbot.waitUntil(w.is_ready, timeout=20000)
    assert w.centralWidget() is w.outer_splitter
    w.files.shutdown()


def test_finish_twice_builds_once(qtbot, dialogs, settings, tmp_path):
    w = MainWindow(settings=settings, autosave_path=tmp_path / "a.fdstudio")
    qtbot.addWidget(w)
    curve = w.curve_editor
    w.finish()
    assert w.curve_editor is curve and len(w.menuBar().actions()) == 7
    w.files.shutdown()


def test_when_ready_runs_after_finish_or_at_once(shell, qtbot):
    calls = []
    shell.when_ready(lambda: calls.append(shell.is_ready()))
    assert calls == []
    shell.show()
    qtbot.waitUntil(shell.is_ready, timeout=20000)
    assert calls == [True]
    shell.when_ready(lambda: calls.append("now"))
    assert calls == [True, "now"]


def test_keys_pressed_while_loading_reach_the_built_window(shell, qtbot):
    # Ctrl+2 (Edit ▸ Select End Shape) typed before any pane or menu exists
    QTest.keyClick(shell, Qt.Key.Key_2, Qt.KeyboardModifier.ControlModifier)
    assert not shell.is_ready()
    shell.show()
    shell.activateWindow()
    QTest.qWaitForWindowActive(shell)
    qtbot.waitUntil(shell.is_ready, timeout=20000)
    qtbot.waitUntil(lambda: shell.document.active == "end", timeout=2000)
    assert shell.active_actions["end"].isChecked()
    # the keys go where a window shown complete has them first: the curve editor
    assert QApplication.focusWidget() is shell.curve_editor.plot_widget


def test_a_close_while_loading_closes_at_once_and_never_builds(shell, qtbot, settings,
                                                               tmp_path):
    shell.show()
    assert shell.close()
    assert not shell.isVisible()
    QTest.qWait(200)
    assert not shell.is_ready() and not hasattr(shell, "document")
    assert not (tmp_path / "autosave.fdstudio").exists()
    assert settings.value("window/geometry") is None


def test_a_file_opened_while_loading_is_opened_once_built(shell, qtbot, tmp_path):
    project = tmp_path / "mine.fdstudio"
    project.write_bytes(EXAMPLE.read_bytes())
    assert shell.open_path(str(project)) is False  # not yet: kept
    shell.show()
    qtbot.waitUntil(shell.is_ready, timeout=20000)
    assert Path(shell.document.path).resolve() == project.resolve()
    assert shell.windowTitle() == "mine.fdstudio — FD Studio"
    np.testing.assert_array_equal(shell.document.shape("start"), load_project(project)["start"])


def test_a_file_dropped_while_loading_is_opened_once_built(shell, qtbot, tmp_path):
    project = tmp_path / "dropped.fdstudio"
    project.write_bytes(EXAMPLE.read_bytes())
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(project))])
    ev = QDropEvent(QPointF(50, 50), Qt.DropAction.CopyAction, mime,
                    Qt.MouseButton.NoButton, Qt.KeyboardModifier.NoModifier)
    shell.dropEvent(ev)
    assert ev.isAccepted()
    shell.show()
    qtbot.waitUntil(shell.is_ready, timeout=20000)
    assert Path(shell.document.path).resolve() == project.resolve()
    assert not shell.files.is_modified()


def _toolbar_styles(window) -> list:
    buttons = [window.toolbar.widgetForAction(a) for a in window.toolbar.actions()]
    return [b.toolButtonStyle() for b in buttons if hasattr(b, "toolButtonStyle")]


def test_the_second_start_opens_the_shell_at_the_final_size(qtbot, dialogs, settings,
                                                            tmp_path):
    first = MainWindow(settings=settings, autosave_path=tmp_path / "a.fdstudio")
    qtbot.addWidget(first)
    first.show()
    QTest.qWaitForWindowExposed(first)
    built = first.size()
    styles = _toolbar_styles(first)
    assert Qt.ToolButtonStyle.ToolButtonTextBesideIcon in styles
    assert first.close()
    assert isinstance(settings.value("window/minimum_size"), QSize)
    again = MainWindow(settings=settings, autosave_path=tmp_path / "b.fdstudio",
                       deferred=True)
    qtbot.addWidget(again)
    assert again.size() == built  # the shell, before any pane exists
    again.show()
    qtbot.waitUntil(again.is_ready, timeout=20000)
    assert again.size() == built
    # with no resize after the panes came, the toolbar still has its text where it fits,
    # as on the window built at once
    assert _toolbar_styles(again) == styles
    again.files.shutdown()
