"""The main window: wires the three panes to one Document and does nothing else.

The panes (:mod:`fdstudio.ui.curve`, :mod:`fdstudio.ui.spectrum`,
:mod:`fdstudio.ui.timeline`), the overlays over the curve editor
(:mod:`fdstudio.ui.overlays`) and the import/export dialogs are imported when the first
window is built (:func:`_import_panes`), not with this module: the launcher shows the
window's shell — title, size, a skeleton of the panes saying "Loading…" — before numpy,
scipy and pyqtgraph are imported (``MainWindow(deferred=True)``, see
:mod:`fdstudio.launch`). A broken pane still fails loudly: its error reaches whoever
builds the window. File handling lives in :mod:`fdstudio.ui.project_files`, the status
bar in :mod:`fdstudio.ui.status_bar`.
"""

from __future__ import annotations

import importlib
import os
import sys
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import (
    QCoreApplication,
    QEvent,
    QPoint,
    QRect,
    QRectF,
    QSettings,
    QSize,
    QTimer,
    Signal,
)
from PySide6.QtGui import (
    QActionGroup,
    QCloseEvent,
    QColor,
    QDragEnterEvent,
    QDropEvent,
    QKeyEvent,
    QKeySequence,
    QPainter,
    QPainterPath,
    QPaintEvent,
    QPalette,
    QPen,
)
from PySide6.QtWidgets import (
    QApplication,
    QMainWindow,
    QMenu,
    QMessageBox,
    QSplitter,
    QToolButton,
    QWidget,
)

import fdstudio

if TYPE_CHECKING:  # the panes and dialogs: imported for real by _import_panes
    from PySide6.QtCore import Qt

    from fdstudio.io.project import SUFFIX
    from fdstudio.model import Document
    from fdstudio.model.autosave import AUTOSAVE_INTERVAL_MS

    from .actions import make_action
    from .curve import CurveEditor
    from .examples import add_examples_menu
    from .export_dialog import run_export
    from .focus_frame import PaneFocusFrame
    from .guide import GuideWindow
    from .icons import icon
    from .import_dialog import run_glyph_import, run_import
    from .overlays.onion import OnionSkinOverlay
    from .overlays.teaching import TeachingOverlay
    from .pairing import PAIRING_SHORTCUT, open_pairing_window
    from .project_files import ProjectFiles
    from .spectrum import SpectrumEditor
    from .status_bar import StatusBar
    from .timeline import TimelinePane

__all__ = ["MainWindow", "PAPER_REFERENCE", "DEFAULT_SIZE", "FRAME_MARGIN", "fitted_size"]

PAPER_REFERENCE = (
    "O. Bertrand, R. Queval and H. Maître, “Shape interpolation using Fourier descriptors "
    "with application to animation graphics”, Signal Processing 3 (1981)."
)

_Key = QKeySequence.StandardKey


#: the size the window opens at on a screen with room for it
DEFAULT_SIZE = QSize(1400, 950)
#: what a window manager adds around the window (title bar and borders): the window's
#: minimum size plus this fits a 1024×700 screen in every mode
FRAME_MARGIN = QSize(16, 40)


def fitted_size(available: QSize, minimum: QSize, preferred: QSize = DEFAULT_SIZE) -> QSize:
    """The size to open at: ``preferred``, shrunk to the available screen area (less a
    margin for the window frame), never below ``minimum``.

    Parameters
    ----------
    available : the screen's available geometry (without panels and docks).
    minimum : the window's minimum size hint.
    preferred : the size wanted on a large screen.
    """
    room = (available - FRAME_MARGIN).expandedTo(QSize(1, 1))
    return preferred.boundedTo(room).expandedTo(minimum.boundedTo(available))


#: What :func:`_import_panes` puts in this module, and where from (the same names as the
#: ``TYPE_CHECKING`` block above): the first paint needs none of them.
_PANES = {
    # binding Qt's namespace (its hundred enums) alone takes 15-25 ms: the shell does without
    "Qt": "PySide6.QtCore",
    "SUFFIX": "fdstudio.io.project",
    "Document": "fdstudio.model",
    "AUTOSAVE_INTERVAL_MS": "fdstudio.model.autosave",
    "make_action": ".actions",
    "PaneFocusFrame": ".focus_frame",
    "icon": ".icons",
    "CurveEditor": ".curve",
    "add_examples_menu": ".examples",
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
    "open_pairing_window": ".pairing",
    "PAIRING_SHORTCUT": ".pairing",
}


def _import_panes() -> None:
    """Import the panes, overlays and dialogs (numpy, scipy, pyqtgraph …) into this module.

    The first window's :meth:`MainWindow.finish` does it (for the launcher, after the
    shell has painted). A name already in the module (imported before, or replaced by a
    test's monkeypatch) is kept; one that cannot be imported raises, every time.
    """
    module = globals()
    for name, where in _PANES.items():
        if name not in module:
            module[name] = getattr(importlib.import_module(where, __package__), name)


def __getattr__(name: str):
    """``main_window.SpectrumEditor`` and the like before any window was built."""
    if name in _PANES:
        _import_panes()
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class LoadingSkeleton(QWidget):
    """What the window shows until its panes are built: their outlines and "Loading…".

    Drawn in the palette's colours where the built window will have them: a band for the
    menu bar and the toolbar, the curve editor and the spectrum side by side (plot
    background) over the timeline (its controls, then its plots), the status bar's band.
    ``painted`` is emitted after the first paint (the launcher then builds the panes).
    """

    painted = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("loading_skeleton")
        self._painted = False

    def pane_rects(self) -> dict[str, QRect]:
        """Curve editor, spectrum, timeline and the timeline's plots, in this widget's
        coordinates (the proportions the window opens with)."""
        line = self.fontMetrics().height()
        top = line + 6 + 36  # the menu bar and the toolbar (20 px icons)
        bottom = line + 8  # the status bar
        r = self.rect().adjusted(2, top, -2, -bottom)
        gap = 4
        # the splitter's 600 : 300, but the timeline no lower than about its minimum
        top_h = r.height() - max(r.height() // 3, min(250, r.height() // 2))
        curve_w = round(r.width() * 700 / 1260)
        timeline = QRect(r.left(), r.top() + top_h + gap, r.width(), r.height() - top_h - gap)
        plots_h = round(timeline.height() * 0.55)
        return {
            "curve": QRect(r.left(), r.top(), curve_w - gap, top_h),
            "spectrum": QRect(r.left() + curve_w, r.top(), r.width() - curve_w, top_h),
            "timeline": timeline,
            "plots": timeline.adjusted(6, timeline.height() - plots_h, -6, -6),
        }

    def paintEvent(self, event: QPaintEvent) -> None:
        # QPainter's setPen/setBrush (and QColor(QColor)) are not called: resolving their
        # overloads binds Qt's whole namespace, 15-25 ms before the first paint
        p = QPainter(self)  # its pen: the palette's text colour, its font: the widget's
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        palette = self.palette()
        fill = palette.brush(QPalette.ColorRole.Base)  # theme.background_color
        line = QPen()
        line.setColor(QColor.fromRgba(palette.color(QPalette.ColorRole.Text).rgba()))
        line.setWidthF(1.0)
        rects = self.pane_rects()
        p.setOpacity(0.16)
        for name in ("curve", "spectrum", "plots", "timeline"):
            path = QPainterPath()
            path.addRoundedRect(QRectF(rects[name]).adjusted(0.5, 0.5, -0.5, -0.5), 3, 3)
            if name != "timeline":  # the timeline's controls are on the window's colour
                p.setOpacity(1.0)
                p.fillPath(path, fill)
                p.setOpacity(0.16)
            p.strokePath(path, line)
        p.setOpacity(0.6)
        font = p.font()
        font.setPointSizeF(font.pointSizeF() * 1.25)
        p.setFont(font)
        text, fm, curve = "Loading…", p.fontMetrics(), rects["curve"]
        p.drawText(curve.center() + QPoint(-fm.horizontalAdvance(text) // 2,
                                           (fm.ascent() - fm.descent()) // 2), text)
        p.end()
        if not self._painted:
            self._painted = True
            self.painted.emit()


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

    def __init__(self, document: Document | None = None, parent: QWidget | None = None, *,
                 settings: QSettings | None = None,
                 autosave_path: str | os.PathLike[str] | None = None,
                 autosave_interval_ms: int | None = None, deferred: bool = False) -> None:
        super().__init__(parent)
        self.settings = settings if settings is not None else QSettings("fdstudio", "FD Studio")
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
        self._place(shell=True)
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
        self.overlays = {"teaching": TeachingOverlay(doc, plot_item),
                         "onion": OnionSkinOverlay(doc, plot_item)}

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
        self._build_menus()
        self._build_toolbar()
        for pane in (self.curve_editor, self.spectrum, self.timeline):
            pane.status_message.connect(self.status.show_hover)
        # the teaching overlay explains the contour the spectrum shows
        self.spectrum.contour_changed.connect(self.overlays["teaching"].set_contour)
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
        self._place()
        self._restore_settings()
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
        self._fit_toolbar()  # (a shell already at its final size gets no resize event)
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

    # -- building --------------------------------------------------------------------
    def _fill(self, menu: QMenu, actions: list) -> None:
        for a in actions:
            menu.addAction(a)

    def _build_menus(self) -> None:
        bar = self.menuBar()
        files = self.files
        stack = self.document.undo_stack
        # File
        m = bar.addMenu("&File")
        m.addAction(make_action(self, "&New", files.new, shortcut=_Key.New,
                                tip="Start again from the default shapes (asks to save first)"))
        presets = m.addMenu("New Shape from &Preset")
        presets.setToolTipsVisible(True)
        self._fill(presets, self.curve_editor.preset_actions())
        m.addSeparator()
        m.addAction(make_action(self, "&Open…", files.open, shortcut=_Key.Open,
                                tip="Open an FD Studio project (.fdstudio)"))
        self.recent_menu = m.addMenu("Open &Recent")
        self.recent_menu.aboutToShow.connect(self._fill_recent)
        self.examples_menu = m.addMenu("E&xamples")
        self.examples_menu.setToolTipsVisible(True)
        add_examples_menu(self.examples_menu, self.files.open_path)
        m.addSeparator()
        self.save_action = make_action(self, "&Save", files.save, shortcut=_Key.Save,
                                       tip="Save the project")
        m.addAction(self.save_action)
        m.addAction(make_action(self, "Save &As…", files.save_as, shortcut=_Key.SaveAs,
                                tip="Save the project under a new name"))
        m.addSeparator()
        m.addAction(make_action(
            self, "&Import…", self.run_import, shortcut="Ctrl+I",
            tip="Import a shape from points, SVG, an image or a glyph"))
        m.addAction(make_action(
            self, "Import &Letter…", self.run_glyph_import,
            tip="Import the outline of a letter or short word in an installed font"))
        m.addAction(make_action(
            self, "&Export…", self.run_export, shortcut="Ctrl+E",
            tip="Export frames, a contact sheet or an animation"))
        m.addSeparator()
        m.addAction(make_action(self, "&Quit", self.close, shortcut=[_Key.Quit, "Ctrl+Q"],
                                tip="Quit FD Studio (asks to save first)"))
        # Edit
        m = bar.addMenu("&Edit")
        self.undo_action = stack.createUndoAction(self, "&Undo")
        self.undo_action.setShortcuts(QKeySequence.keyBindings(_Key.Undo))
        self.redo_action = stack.createRedoAction(self, "&Redo")
        redo_keys = QKeySequence.keyBindings(_Key.Redo)
        for extra in ("Ctrl+Y", "Ctrl+Shift+Z"):  # both, on every platform
            if QKeySequence(extra) not in redo_keys:
                redo_keys.append(QKeySequence(extra))
        self.redo_action.setShortcuts(redo_keys)
        m.addAction(self.undo_action)
        m.addAction(self.redo_action)
        m.addSeparator()
        self.active_group = QActionGroup(self)
        self.active_group.setExclusionPolicy(QActionGroup.ExclusionPolicy.Exclusive)
        self.active_actions = {}
        for which, key in (("start", "Ctrl+1"), ("end", "Ctrl+2")):
            a = make_action(self, f"Select {which.title()} Shape",
                            lambda w=which: self.document.set_active(w), shortcut=key,
                            tip=f"Edit the {which} shape (the other one is shown as a ghost)",
                            checkable=True)
            self.active_group.addAction(a)
            self.active_actions[which] = a
            m.addAction(a)
        # View
        m = bar.addMenu("&View")
        self._fill(m, self.curve_editor.view_actions())
        labels = {"teaching": "Show &Teaching Overlay", "onion": "Show &Onion Skin"}
        for key, overlay in self.overlays.items():
            a = make_action(self, labels[key], checkable=True, checked=True,
                            tip="Draw it over the curve editor")
            a.toggled.connect(overlay.set_visible)
            m.addAction(a)
        m.addSeparator()
        m.addAction(make_action(
            self, "&Pairs and Pins…",
            lambda: open_pairing_window(self, self.document, self.status.show_hover),
            shortcut=PAIRING_SHORTCUT,
            tip="Which contour becomes which in the current segment, and pins (shape hints) "
                "that say which points correspond"))
        self.view_menu = m
        # the panes' own menus
        m = bar.addMenu("&Shape")
        m.setToolTipsVisible(True)
        self._fill(m, self.curve_editor.menu_actions())
        preset_sub = m.addMenu("&Preset")
        self._fill(preset_sub, self.curve_editor.preset_actions())
        for title, pane in (("F&requency", self.spectrum), ("&Timeline", self.timeline)):
            m = bar.addMenu(title)
            m.setToolTipsVisible(True)
            self._fill(m, pane.menu_actions())
        # Help
        m = bar.addMenu("&Help")
        m.addAction(make_action(self, "&Guide", self.show_guide, shortcut=_Key.HelpContents,
                                tip="The user guide: Fourier descriptors taught with the app"))
        m.addAction(make_action(self, "&About FD Studio", self.show_about))
        m.addAction(make_action(self, "The &Paper…", self.show_paper,
                                tip="The 1981 paper FD Studio is built on"))

    def _build_toolbar(self) -> None:
        tb = self.addToolBar("Tools")
        tb.setObjectName("tools_toolbar")
        # fixed labels (the menu's say "Undo Move vertex"; a toolbar button would jump)
        stack = self.document.undo_stack
        self.toolbar_undo_action = make_action(self, "Undo", stack.undo, enabled=False,
                                               tip="Undo")
        self.toolbar_redo_action = make_action(self, "Redo", stack.redo, enabled=False,
                                               tip="Redo")
        stack.canUndoChanged.connect(self.toolbar_undo_action.setEnabled)
        stack.canRedoChanged.connect(self.toolbar_redo_action.setEnabled)
        stack.undoTextChanged.connect(self._on_undo_text)
        stack.redoTextChanged.connect(self._on_redo_text)
        tb.addAction(self.toolbar_undo_action)
        tb.addAction(self.toolbar_redo_action)
        for pane in (self.curve_editor, self.timeline):
            tb.addSeparator()
            for a in pane.toolbar_actions():
                tb.addAction(a)
        self.toolbar = tb
        ce = self.curve_editor
        names = {self.toolbar_undo_action: "undo", self.toolbar_redo_action: "redo",
                 ce.reverse_action: "reverse", ce.start_action: "start",
                 ce.resample_action: "resample", ce.align_action: "align",
                 ce.swap_action: "swap", self.timeline.export_action: "export",
                 **{a: name for name, a in ce.tool_actions.items()}}
        for a, name in names.items():
            a.setIcon(icon(name))
        tb.setIconSize(QSize(20, 20))
        tb.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonIconOnly)
        # text beside the icons in this order, as far as the width allows
        self._toolbar_text_order = [*ce.tool_actions.values(), self.timeline.export_action,
                                    self.timeline.play_action, ce.swap_action,
                                    ce.align_action, ce.resample_action, ce.reverse_action,
                                    ce.start_action]
        self.view_menu.addSeparator()
        self.view_menu.addAction(tb.toggleViewAction())

    def _fit_toolbar(self) -> None:
        """Text beside the toolbar's icons where the window is wide enough (no » menu)."""
        tb = self.toolbar
        icon_only = Qt.ToolButtonStyle.ToolButtonIconOnly
        beside = Qt.ToolButtonStyle.ToolButtonTextBesideIcon
        widgets = [tb.widgetForAction(a) for a in tb.actions()]
        widgets = [w for w in widgets if w is not None]
        for w in widgets:
            if isinstance(w, QToolButton):
                w.setToolButtonStyle(icon_only)
        spacing = tb.layout().spacing() if tb.layout() is not None else 4
        # the toolbar's handle and margins, and a little slack so the » never appears
        used = sum(w.sizeHint().width() + spacing for w in widgets) + 24
        room = self.width() - used
        for a in self._toolbar_text_order:
            b = tb.widgetForAction(a)
            if not isinstance(b, QToolButton):
                continue
            narrow = b.sizeHint().width()
            b.setToolButtonStyle(beside)
            extra = b.sizeHint().width() - narrow
            if extra > room:
                b.setToolButtonStyle(icon_only)
                break
            room -= extra

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        if self._finished:
            self._fit_toolbar()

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
        menu = self.recent_menu
        menu.clear()
        paths = self.files.recent.paths()
        for p in paths:
            menu.addAction(make_action(self, Path(p).name, lambda p=p: self.files.open_path(p),
                                       tip=p))
        if paths:
            menu.addSeparator()
            menu.addAction(make_action(self, "Clear Menu", self.files.recent.clear))
        else:
            menu.addAction(make_action(self, "No recent projects", enabled=False))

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
    def _place(self, shell: bool = False) -> None:
        """Open at a size that fits the screen, or at the last one if it still fits.

        Called by the shell and again by :meth:`finish`, once every pane's minimum size
        is known: a shown window is then only refitted if the panes need more room. The
        shell takes the built window's minimum size from the last session (so it opens
        at its final size); the very first start may grow once the panes are built.
        """
        if shell:  # the built window's minimum, as last time
            last = self.settings.value("window/minimum_size")
            if isinstance(last, QSize):
                self.setMinimumSize(last)  # finish() lets the panes' minimum rule again
        self._fitted = fitted_size(self.screen().availableGeometry().size(), self._minimum())
        if self.isVisible():
            if not self._restored and self.size() != self._fitted:
                self.resize(self._fitted)
            elif not self._fits():
                self._refit()
            return
        self.resize(self._fitted)
        geometry = self.settings.value("window/geometry")
        if geometry is not None:
            self._restored = True
            # the last size only if it still fits (a smaller screen, a projector …): checked
            # again at the first show, once every pane's minimum size is known
            if not self.restoreGeometry(geometry) or not self._fits():
                self._refit()

    def _restore_settings(self) -> None:
        s = self.settings
        state = s.value("window/state")
        if state is not None:
            self.restoreState(state)
        for splitter in (self.top_splitter, self.outer_splitter):
            value = s.value(f"window/{splitter.objectName()}")
            if value is not None:
                splitter.restoreState(value)

    def _refit(self) -> None:
        from PySide6.QtCore import Qt  # (not imported with the module: see _PANES)

        self.setWindowState(Qt.WindowState.WindowNoState)
        self.resize(self._fitted)
        self.move(self.screen().availableGeometry().topLeft())

    def showEvent(self, event) -> None:
        super().showEvent(event)
        if not self._shown:
            self._shown = True
            if not self._fits():
                self._fitted = fitted_size(self.screen().availableGeometry().size(),
                                           self._minimum())
                self._refit()

    def _minimum(self) -> QSize:
        """The least size the window can have (the shell's: the built window's, last time)."""
        return self.minimumSizeHint().expandedTo(self.minimumSize())

    def _fits(self) -> bool:
        """Whether the window's size fits the available geometry of its screen (or is no
        larger than the window can be made)."""
        room = self.screen().availableGeometry().size().expandedTo(self._minimum())
        return self.width() <= room.width() and self.height() <= room.height()

    def save_settings(self) -> None:
        s = self.settings
        s.setValue("window/geometry", self.saveGeometry())
        s.setValue("window/state", self.saveState())
        s.setValue("window/minimum_size", self.minimumSizeHint())  # for the next shell
        for splitter in (self.top_splitter, self.outer_splitter):
            s.setValue(f"window/{splitter.objectName()}", splitter.saveState())
        s.sync()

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
