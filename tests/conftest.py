"""Shared test set-up: Qt offscreen, Qt's test-mode paths (no user files touched)."""

from __future__ import annotations

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest


@pytest.fixture(autouse=True, scope="session")
def _qt_test_paths():
    """QStandardPaths/QSettings in test mode, so autosave and settings go to a scratch place."""
    try:
        from PySide6.QtCore import QStandardPaths
    except ImportError:  # pragma: no cover - core tests without Qt
        yield
        return
    QStandardPaths.setTestModeEnabled(True)
    yield


@pytest.fixture(autouse=True)
def _collect_between_tests():
    """Cycles are collected between tests, never inside a Qt call: CPython's automatic
    collection can run while Qt holds a signal-slot lock and deadlock in ``~QObject``
    (fdstudio/ui/collector.py says how; the studio collects from its event loop)."""
    import gc

    threshold = gc.get_threshold()
    gc.disable()
    yield
    try:
        from fdstudio.ui.collector import collect_if_due
    except ImportError:  # pragma: no cover - core tests without Qt
        gc.collect(0)
        return
    collect_if_due(threshold)


@pytest.fixture(autouse=True)
def _no_remembered_folder():
    """Each test starts with no "last folder used" (Save As and Export remember one)."""
    yield
    try:
        from PySide6.QtCore import QSettings
    except ImportError:  # pragma: no cover - core tests without Qt
        return
    QSettings("fdstudio", "FD Studio").remove("files/last_folder")


@pytest.fixture
def document(qapp):
    """A fresh Document (star → heart, default settings)."""
    from fdstudio.model import Document

    return Document()


@pytest.fixture
def pg_fast_drags(monkeypatch):
    """pyqtgraph's minimum drag time and mouse rate limit set to zero for synthetic drags
    (STYLE.md "Plot drags"). Use it before building the widgets; restored afterwards."""
    import pyqtgraph as pg
    from pyqtgraph.GraphicsScene import GraphicsScene

    old_rate = pg.getConfigOption("mouseRateLimit")
    original_init = GraphicsScene.__init__

    def init(self, *args, **kwargs):
        original_init(self, *args, **kwargs)
        self.minDragTime = 0.0

    monkeypatch.setattr(GraphicsScene, "__init__", init)
    pg.setConfigOptions(mouseRateLimit=0)
    yield
    pg.setConfigOptions(mouseRateLimit=old_rate)


DOCUMENT_SIGNALS = (
    "shape_changed", "active_changed", "settings_changed", "sequence_changed",
    "frame_changed", "selected_k_changed", "document_reset", "path_changed", "view_changed",
)


@pytest.fixture
def signal_log(document):
    """Every signal the ``document`` fixture emits, as ``(name, args)`` tuples in order."""
    log: list[tuple[str, tuple]] = []
    for name in DOCUMENT_SIGNALS:
        getattr(document, name).connect(lambda *args, _n=name: log.append((_n, args)))
    return log


class MessageBoxes:
    """Answers QMessageBox's static dialogs (question, critical, warning, information,
    about) without showing them, and records every call as ``(kind, title, text)``."""

    def __init__(self, monkeypatch):
        from PySide6.QtWidgets import QMessageBox

        self._ok = QMessageBox.StandardButton.Ok
        self.calls: list[tuple[str, str, str]] = []
        #: what ``question`` returns; tests set it (Save, Discard, Cancel, Yes …)
        self.answer = QMessageBox.StandardButton.Discard
        for kind in ("question", "critical", "warning", "information"):
            monkeypatch.setattr(QMessageBox, kind, staticmethod(self._make(kind)))
        monkeypatch.setattr(QMessageBox, "about", staticmethod(
            lambda parent, title, text: self.calls.append(("about", title, text))))

    def _make(self, kind):
        def ask(parent, title, text, *args, **kwargs):
            self.calls.append((kind, title, text))
            return self.answer if kind == "question" else self._ok
        return ask

    def of(self, kind: str) -> list[tuple[str, str, str]]:
        return [c for c in self.calls if c[0] == kind]


@pytest.fixture
def dialogs(monkeypatch):
    """Patched QMessageBox statics (see :class:`MessageBoxes`); question answers Discard."""
    return MessageBoxes(monkeypatch)


@pytest.fixture
def errors(monkeypatch):
    """QMessageBox.critical answered (Ok) and recorded as ``(title, text)`` pairs."""
    from PySide6.QtWidgets import QMessageBox

    seen = []

    def critical(parent, title, text, *args, **kwargs):
        seen.append((title, text))
        return QMessageBox.StandardButton.Ok

    monkeypatch.setattr(QMessageBox, "critical", staticmethod(critical))
    return seen


@pytest.fixture
def b_doc(qapp):
    """A Document of the compound-B-to-8 example, its undo stack empty: the B's holes 0 and 1
    inside its outer 2."""
    from fdstudio.io.project import load_project
    from fdstudio.model import Document
    from fdstudio.resources import resource_path

    doc = Document()
    doc.load_state(load_project(resource_path("examples") / "compound-B-to-8.fdstudio"))
    doc.undo_stack.clear()
    assert doc.key(0).holes == (True, True, False)
    return doc


@pytest.fixture
def settings(tmp_path):
    """Throw-away QSettings (``settings.ini`` in tmp_path), the ones a test's MainWindow uses."""
    from PySide6.QtCore import QSettings

    return QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat)


@pytest.fixture
def make_main_window(qtbot, dialogs, settings, tmp_path):
    """``make_main_window(size=None, show=True, **kwargs)``: a MainWindow over ``settings``
    (message boxes answered by ``dialogs``), its autosave file ``tmp_path/autosave.fdstudio``
    unless ``autosave_path`` is given; resized to ``size`` if given, then shown and exposed
    unless ``show`` is false. ``kwargs`` go to MainWindow."""
    from fdstudio.ui.main_window import MainWindow

    def make(size: tuple[int, int] | None = None, show: bool = True, **kwargs) -> MainWindow:
        kwargs.setdefault("autosave_path", tmp_path / "autosave.fdstudio")
        w = MainWindow(settings=settings, **kwargs)
        qtbot.addWidget(w)
        if size is not None:
            w.resize(*size)
        if show:
            w.show()
            qtbot.waitExposed(w)
        return w
    return make


@pytest.fixture
def main_window(make_main_window, pg_fast_drags):
    """A shown MainWindow with throw-away settings and autosave file (fast synthetic drags)."""
    return make_main_window()
