"""The main window: wires the three panes to one Document and does nothing else.

The panes (:mod:`fdstudio.ui.curve`, :mod:`fdstudio.ui.spectrum`,
:mod:`fdstudio.ui.timeline`), the overlays over the curve editor
(:mod:`fdstudio.ui.overlays`) and the import/export dialogs are imported when the first
window is built (:func:`_import_panes`), not with this module: the launcher shows the
window's shell — title, size, a skeleton of the panes saying "Loading…" — before numpy,
scipy and pyqtgraph are imported (``MainWindow(deferred=True)``, see
:mod:`fdstudio.launch`). A broken pane still fails loudly: its error reaches whoever
builds the window. File handling lives in :mod:`fdstudio.ui.project_files`, the status
bar in :mod:`fdstudio.ui.status_bar`; the shell's skeleton, the window's placement and its
menus and toolbar in :mod:`fdstudio.ui.window` (the first two imported when the first
window is made, :func:`_import_shell`; the menus with the panes).
"""

from __future__ import annotations

import importlib
import os
import sys
import traceback
from collections.abc import Callable
from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, QEvent, QSettings, QTimer, Signal
from PySide6.QtGui import QCloseEvent, QDragEnterEvent, QDropEvent, QKeyEvent
from PySide6.QtWidgets import QApplication, QMainWindow, QMessageBox, QSplitter, QWidget

import fdstudio

if TYPE_CHECKING:  # imported for real by _import_shell and _import_panes
    from PySide6.QtCore import Qt

    from fdstudio.io.project import SUFFIX
    from fdstudio.model import Document
    from fdstudio.model.autosave import AUTOSAVE_INTERVAL_MS

    from .curve import CurveEditor
    from .export_dialog import run_export
    from .focus_frame import PaneFocusFrame
    from .guide import GuideWindow
    from .import_dialog import run_glyph_import, run_import
    from .overlays.onion import OnionSkinOverlay
    from .overlays.teaching import TeachingOverlay
    from .project_files import ProjectFiles
    from .spectrum import SpectrumEditor
    from .status_bar import StatusBar
    from .timeline import TimelinePane
    from .window.menus import build_menus, build_toolbar, fill_recent, fit_toolbar
    from .window.placement import DEFAULT_SIZE, FRAME_MARGIN, WindowPlacement, fitted_size
    from .window.shell import LoadingSkeleton

if TYPE_CHECKING:  # for the annotations only
    from PySide6.QtGui import QAction, QActionGroup
    from PySide6.QtWidgets import QMenu, QToolBar

__all__ = ["MainWindow", "PAPER_REFERENCE", "DEFAULT_SIZE", "FRAME_MARGIN", "fitted_size"]

PAPER_REFERENCE = (
    "O. Bertrand, R. Queval and H. Maître, “Shape interpolation using Fourier descriptors "
    "with application to animation graphics”, Signal Processing 3 (1981)."
)


#: What :func:`_import_shell` puts in this module, and where from: the shell's pieces, Qt's
#: widgets only (nothing of numpy, scipy, pyqtgraph, nor Qt's namespace).
_SHELL = {
    "LoadingSkeleton": ".window.shell",
    "WindowPlacement": ".window.placement",
    "fitted_size": ".window.placement",
    "DEFAULT_SIZE": ".window.placement",
    "FRAME_MARGIN": ".window.placement",
}

#: What :func:`_import_panes` puts in this module, and where from (the same names as the
#: ``TYPE_CHECKING`` block above): the first paint needs none of them.
_PANES = {
    # binding Qt's namespace (its hundred enums) alone takes 15-25 ms: the shell does without
    "Qt": "PySide6.QtCore",
    "SUFFIX": "fdstudio.io.project",
    "Document": "fdstudio.model",
    "AUTOSAVE_INTERVAL_MS": "fdstudio.model.autosave",
    "PaneFocusFrame": ".focus_frame",
    "CurveEditor": ".curve",
    "run_export": ".export_dialog",
    "GuideWindow": ".guide",
    "run_glyph_import": ".import_dialog",
    "run_import": ".import_dialog",
    "OnionSkinOverlay": ".overlays.onion",
    "TeachingOverlay": ".overlays.teaching",
    "ProjectFiles": ".project_files",
    "SpectrumEditor": ".spectrum",
    "StatusBar": ".status_bar",
    "TimelinePane": ".timeline",
    "build_menus": ".window.menus",
    "build_toolbar": ".window.menus",
    "fit_toolbar": ".window.menus",
    "fill_recent": ".window.menus",
}


def _import(names: dict[str, str]) -> None:
    """Import ``names`` (name: module) into this module. A name already in the module
    (imported before, or replaced by a test's monkeypatch) is kept; one that cannot be
    imported raises, every time."""
    module = globals()
    for name, where in names.items():
        if name not in module:
            module[name] = getattr(importlib.import_module(where, __package__), name)


def _import_shell() -> None:
    """Import the shell's pieces (:data:`_SHELL`) into this module: the first
    :class:`MainWindow` does it, before anything is shown."""
    _import(_SHELL)


def _import_panes() -> None:
    """Import the panes, overlays and dialogs (numpy, scipy, pyqtgraph …) into this module.

    The first window's :meth:`MainWindow.finish` does it (for the launcher, after the
    shell has painted). A name already in the module (imported before, or replaced by a
    test's monkeypatch) is kept; one that cannot be imported raises, every time.
    """
    _import(_PANES)


def __getattr__(name: str):
    """``main_window.SpectrumEditor``, ``main_window.fitted_size`` and the like before any
    window was built."""
    if name in _SHELL:
        _import_shell()
        return globals()[name]
    if name in _PANES:
        _import_panes()
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class MainWindow(QMainWindow):
    """Curve editor | spectrum editor over the timeline, sharing one Document.

    Parameters
    ----------
    document : the Document (a new one by default).
    settings : where geometry, splitter sizes and recent files are kept (default: the
        application's QSettings; tests pass a scratch file).
    autosave_path, autosave_interval_ms : the autosave file and period (30 s).
    deferred : build only the shell now — title, size, restored geometry and a
        :class:`LoadingSkeleton` — and the panes, menus, toolbar and status bar
        (:meth:`finish`) just after the shell's first paint. For the launcher: a window
        made the normal way is complete when the constructor returns.

    Signals: ``ready()`` once :meth:`finish` has built the window (see :meth:`when_ready`).
    Until then the window closes at once (nothing can have been edited), keys pressed are
    replayed to the built window, and a dropped file is opened once it is built.
    """

    ready = Signal()
    #: a deferred window not painted by then is built all the same (milliseconds)
    UNPAINTED_MS = 3000

    # set by build_menus and build_toolbar (fdstudio.ui.window.menus.MenuWindow)
    recent_menu: QMenu
    examples_menu: QMenu
    view_menu: QMenu
    save_action: QAction
    undo_action: QAction
    redo_action: QAction
    toolbar_undo_action: QAction
    toolbar_redo_action: QAction
    active_group: QActionGroup
    active_actions: dict[str, QAction]
    toolbar: QToolBar
    _toolbar_text_order: list[QAction]

    def __init__(self, document: Document | None = None, parent: QWidget | None = None, *,
                 settings: QSettings | None = None,
                 autosave_path: str | os.PathLike[str] | None = None,
                 autosave_interval_ms: int | None = None, deferred: bool = False) -> None:
        _import_shell()
        super().__init__(parent)
        self.settings = settings if settings is not None else QSettings("fdstudio", "FD Studio")
        self._placement = WindowPlacement(self, self.settings)
        self._build_args = (document, autosave_path, autosave_interval_ms)
        self._finished = False  # built by finish()
        self._ready = False  # … and its children shown (see _become_ready)
        self._closed = False
        self._shown = False
        self._restored = False
        self._on_ready: list[Callable[[], object]] = []
        self._early_keys: list[QKeyEvent] = []
        self.setWindowTitle("FD Studio")
        self.setAcceptDrops(True)
        #: what the shell shows until the panes are built (None after, or if not deferred)
        self.skeleton: LoadingSkeleton | None = None
        if not deferred:
            self.finish()
            return
        self.skeleton = LoadingSkeleton()
        self.setCentralWidget(self.skeleton)
        self._placement.place(shell=True)
        # build once the shell is on screen; the timer in case it is never painted
        # (never shown, minimised, a platform that does not paint)
        self.skeleton.painted.connect(lambda: QTimer.singleShot(0, self._finish_deferred))
        self._unpainted = QTimer(self)
        self._unpainted.setSingleShot(True)
        self._unpainted.timeout.connect(self._finish_deferred)
        self._unpainted.start(self.UNPAINTED_MS)

    def finish(self) -> None:
        """Build the document, panes, menus, toolbar, status bar, autosave and focus frame
        (at once for a window made the normal way; after the first paint when deferred)."""
        if self._finished or self._closed:
            return
        _import_panes()
        document, autosave_path, autosave_interval_ms = self._build_args
        if autosave_interval_ms is None:
            autosave_interval_ms = AUTOSAVE_INTERVAL_MS
        self.document = document or Document(parent=self)
        self._guide: GuideWindow | None = None
        doc = self.document
        self.curve_editor = CurveEditor(doc)
        self.spectrum = SpectrumEditor(doc)
        self.timeline = TimelinePane(doc)
        plot_item = self.curve_editor.plot_item
        teaching = TeachingOverlay(doc, plot_item)
        self.overlays: dict[str, TeachingOverlay | OnionSkinOverlay] = {
            "teaching": teaching, "onion": OnionSkinOverlay(doc, plot_item)}

        self.top_splitter = QSplitter(Qt.Orientation.Horizontal)
        self.top_splitter.setObjectName("top_splitter")
        self.top_splitter.addWidget(self.curve_editor)
        self.top_splitter.addWidget(self.spectrum)
        self.top_splitter.setSizes([700, 560])
        self.outer_splitter = QSplitter(Qt.Orientation.Vertical)
        self.outer_splitter.setObjectName("outer_splitter")
        self.outer_splitter.addWidget(self.top_splitter)
        self.outer_splitter.addWidget(self.timeline)
        self.outer_splitter.setSizes([600, 300])
        self.setCentralWidget(self.outer_splitter)  # deletes the skeleton, if any
        self.skeleton = None

        self.status = StatusBar(doc, self)
        self.setStatusBar(self.status)
        self.files = ProjectFiles(self, doc, self.settings, autosave_path=autosave_path,
                                  autosave_interval_ms=autosave_interval_ms,
                                  before_save=self._store_views)
        self.files.autosaver.failed.connect(lambda msg: self.status.showMessage(msg, 8000))
        build_menus(self)
        build_toolbar(self)
        for pane in (self.curve_editor, self.spectrum, self.timeline):
            pane.status_message.connect(self.status.show_hover)
        # the teaching overlay explains the contour the spectrum shows
        self.spectrum.contour_changed.connect(teaching.set_contour)
        # one selected contour for both editors: Tab or a click in the curve editor shows
        # its c(k); the spectrum's contour picker selects it for the vertex tools
        self.curve_editor.contour_changed.connect(self.spectrum.set_contour)
        self.spectrum.contour_changed.connect(self.curve_editor.set_contour)
        doc.document_reset.connect(lambda: self.curve_editor.set_contour(self.spectrum.contour))
        self.curve_editor.cursor_moved.connect(self.status.show_cursor)
        # the pane that has the keys: outlined, and named in the status bar
        self.focus_frame = PaneFocusFrame(self, {
            "curve editor": self.curve_editor, "spectrum": self.spectrum,
            "timeline": self.timeline})
        self.focus_frame.pane_changed.connect(self.status.show_keys)
        # Tab goes curve → spectrum → timeline (the widgets that take ←/→)
        QWidget.setTabOrder(self.curve_editor.plot_widget, self.spectrum.plots)
        QWidget.setTabOrder(self.spectrum.plots, self.timeline.scrubber)
        self.files.modified_changed.connect(lambda _m: self._update_title())
        doc.active_changed.connect(self._on_active_changed)
        self._on_active_changed(doc.active)
        for splitter in (self.top_splitter, self.outer_splitter):
            splitter.setChildrenCollapsible(False)  # no pane squashed to nothing
        self.setMinimumSize(0, 0)  # the shell's guess: every pane's minimum is known now
        self._placement.place()
        self._placement.restore((self.top_splitter, self.outer_splitter))
        self._update_title()
        self._finished = True
        if self.isVisible():
            # the new children of a shown window are shown by queued calls: be ready after
            # them (a shortcut of a hidden menu would not take the keys replayed)
            QTimer.singleShot(0, self._become_ready)
        else:
            self._become_ready()

    def _become_ready(self) -> None:
        if self._closed or self._ready:
            return
        if self.isActiveWindow() and QApplication.focusWidget() is None:
            self.focusNextChild()  # the pane a window shown complete starts with
        fit_toolbar(self)  # (a shell already at its final size gets no resize event)
        self._ready = True
        self.ready.emit()
        self._replay_keys()
        callbacks, self._on_ready = self._on_ready, []
        for callback in callbacks:
            callback()

    def _finish_deferred(self) -> None:
        self._unpainted.stop()
        try:
            self.finish()
        except Exception:
            # a pane that cannot be built fails loudly, never a skeleton left on screen
            traceback.print_exc()
            sys.stderr.flush()
            self._closed = True
            QCoreApplication.exit(1)

    def is_ready(self) -> bool:
        """Whether :meth:`finish` has built the window (and it is shown, if the shell
        was)."""
        return self._ready

    def when_ready(self, callback: Callable[[], object]) -> None:
        """Call ``callback()`` once the window is built (now, if it already is)."""
        if self._ready:
            callback()
        else:
            self._on_ready.append(callback)

    # -- resizing, keys typed while loading ----------------------------------------------
    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        if self._finished:
            fit_toolbar(self)

    def _replay_keys(self) -> None:
        """Send the keys typed while the panes were built to them (the window's shortcuts
        take keys only while it is active: if it is not, at its next activation)."""
        if not self._early_keys or not self.isActiveWindow():
            return
        keys, self._early_keys = self._early_keys, []
        for ev in keys:
            QApplication.sendEvent(QApplication.focusWidget() or self, ev)

    def changeEvent(self, event: QEvent) -> None:
        super().changeEvent(event)
        if getattr(self, "_ready", False) and event.type() == QEvent.Type.ActivationChange:
            self._replay_keys()

    def _keep_key(self, event: QKeyEvent) -> None:
        """A key typed before the panes are built: replayed to them once they are."""
        self._early_keys.append(QKeyEvent(event.type(), event.key(), event.modifiers(),
                                          event.text(), event.isAutoRepeat(), event.count()))
        event.accept()

    def keyPressEvent(self, event: QKeyEvent) -> None:
        if self._ready:
            super().keyPressEvent(event)
        else:
            self._keep_key(event)

    def keyReleaseEvent(self, event: QKeyEvent) -> None:
        if self._ready:
            super().keyReleaseEvent(event)
        else:
            self._keep_key(event)

    def _on_undo_text(self, text: str) -> None:
        self.toolbar_undo_action.setToolTip(f"Undo {text}" if text else "Undo")

    def _on_redo_text(self, text: str) -> None:
        self.toolbar_redo_action.setToolTip(f"Redo {text}" if text else "Redo")

    def _fill_recent(self) -> None:
        fill_recent(self)

    # -- behaviour -------------------------------------------------------------------
    def _on_active_changed(self, which: str) -> None:
        # not with signals blocked: the group unchecks the other through them (both kept
        # their bullet before); the actions act on triggered, which setChecked never emits
        self.active_actions[which].setChecked(True)

    def _update_title(self) -> None:
        self.setWindowTitle(self.files.title())

    def _store_views(self) -> None:
        self.curve_editor.store_view()  # its zoom is kept only when a file is written

    def open_path(self, path: str | os.PathLike[str]) -> bool:
        """Open a project (``fdstudio FILE``, drops, recent files, macOS file events).

        Before :meth:`finish` the path is kept and opened once the window is built
        (returns False: not opened yet).
        """
        if not self._ready:
            self.when_ready(lambda: self.files.open_path(path))
            return False
        return self.files.open_path(path)

    def offer_recovery(self) -> bool:
        return self.files.offer_recovery()

    def run_import(self, path: str | None = None) -> bool:
        done = bool(run_import(self, self.document, path) if path else
                    run_import(self, self.document))
        return self._after_import(done)

    def run_glyph_import(self) -> bool:
        return self._after_import(bool(run_glyph_import(self, self.document)))

    def _after_import(self, done: bool) -> bool:
        """An imported compound shape is shown on its first outer contour, as an opened
        one is (a B's holes come first in its list)."""
        if done:
            self.spectrum.set_contour(self.spectrum.first_outer_contour())
        return done

    def run_export(self) -> bool:
        return bool(run_export(self, self.document))

    def show_guide(self) -> None:
        """Open the user guide (docs/guide.md) in a window of its own."""
        if self._guide is None:
            self._guide = GuideWindow(self)
        self._guide.show()
        self._guide.raise_()

    def show_about(self) -> None:
        QMessageBox.about(
            self, "About FD Studio",
            f"<h3>FD Studio {fdstudio.__version__}</h3>"
            "<p>Design, teach and animate closed curves through their Fourier "
            "descriptors: edit a shape or its spectrum, and morph it into another by "
            "linear interpolation, high-frequency substitution or casting.</p>"
            f"<p>After {PAPER_REFERENCE}</p>")

    def show_paper(self) -> None:
        QMessageBox.information(
            self, "The paper",
            f"{PAPER_REFERENCE}\n\nFD Studio follows its definitions: c = fft(z)/N, the "
            "distance d(c, c′) = Σ|c(k) − c′(k)|², progress laws δ(q), high-frequency "
            "substitution (§3.2), casting with cut-off ν and phases Q1/Q2/Q3 (§3.3) and "
            "incremental synthesis (§3.4). Vertices are counted from 0.")

    # -- drops -----------------------------------------------------------------------
    def dragEnterEvent(self, ev: QDragEnterEvent) -> None:
        if any(u.isLocalFile() for u in ev.mimeData().urls()):
            ev.acceptProposedAction()
        else:
            ev.ignore()

    def dropEvent(self, ev: QDropEvent) -> None:
        paths = [u.toLocalFile() for u in ev.mimeData().urls() if u.isLocalFile()]
        if not paths:
            ev.ignore()
            return
        ev.acceptProposedAction()
        self.when_ready(lambda: self.open_dropped(paths[0]))

    def open_dropped(self, path: str) -> bool:
        """A dropped project opens; any other file goes to the importer."""
        if path.lower().endswith(SUFFIX):
            return self.files.open_path(path)
        return self.run_import(path)

    # -- settings and quitting ---------------------------------------------------------
    def showEvent(self, event) -> None:
        super().showEvent(event)
        self._placement.shown()

    def save_settings(self) -> None:
        """Keep the window's geometry, state and splitters for the next session."""
        self._placement.save((self.top_splitter, self.outer_splitter))

    def closeEvent(self, ev: QCloseEvent) -> None:
        if not self._finished:
            # closed while loading: nothing was edited, nothing to save; never built
            self._closed = True
            self._on_ready.clear()
            ev.accept()
            return
        if not self.files.maybe_save():
            ev.ignore()
            return
        self.save_settings()
        self.files.shutdown()
        self._closed = True  # (closed before _become_ready: no callback runs)
        ev.accept()
