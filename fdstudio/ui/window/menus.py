"""The main window's menus and toolbar, built once its panes are.

:func:`build_menus` fills the menu bar (File, Edit, View, the panes' own menus, Help) and
:func:`build_toolbar` the toolbar, from the window's actions and slots and the panes'
``menu_actions()`` / ``toolbar_actions()``; :func:`fit_toolbar` puts text beside the
toolbar's icons as far as the window's width allows; :func:`fill_recent` fills Open Recent.
Imported with the panes (:func:`fdstudio.ui.main_window._import_panes`), after the shell's
first paint. ``window`` is the :class:`~fdstudio.ui.main_window.MainWindow` being built
(this module does not import it: the window module imports this one), met through
:class:`MenuWindow`.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Protocol, cast

from PySide6.QtCore import QSize, Qt
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QMainWindow, QMenu, QMenuBar, QToolBar, QToolButton

from ..actions import make_action
from ..examples import add_examples_menu
from ..icons import icon
from ..pairing import PAIRING_SHORTCUT, open_pairing_window

if TYPE_CHECKING:  # pragma: no cover
    from fdstudio.model import Document

    from ..curve import CurveEditor
    from ..overlays.onion import OnionSkinOverlay
    from ..overlays.teaching import TeachingOverlay
    from ..project_files import ProjectFiles
    from ..spectrum import SpectrumEditor
    from ..status_bar import StatusBar
    from ..timeline import TimelinePane

__all__ = ["MenuWindow", "build_menus", "build_toolbar", "fit_toolbar", "fill_recent"]

_Key = QKeySequence.StandardKey


class MenuWindow(Protocol):
    """What the menus and the toolbar ask of the window
    (:class:`fdstudio.ui.main_window.MainWindow` is one: a QMainWindow, the actions'
    parent). The plain attributes are the ones set here."""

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

    @property
    def files(self) -> ProjectFiles: ...

    @property
    def document(self) -> Document: ...

    @property
    def curve_editor(self) -> CurveEditor: ...

    @property
    def spectrum(self) -> SpectrumEditor: ...

    @property
    def timeline(self) -> TimelinePane: ...

    @property
    def status(self) -> StatusBar: ...

    @property
    def overlays(self) -> Mapping[str, TeachingOverlay | OnionSkinOverlay]: ...

    def menuBar(self) -> QMenuBar: ...

    def addToolBar(self, title: str, /) -> QToolBar: ...

    def width(self) -> int: ...

    def close(self) -> bool: ...

    def run_import(self, path: str | None = None) -> bool: ...

    def run_glyph_import(self) -> bool: ...

    def run_export(self) -> bool: ...

    def show_guide(self) -> None: ...

    def show_about(self) -> None: ...

    def show_paper(self) -> None: ...

    def _fill_recent(self) -> None: ...

    def _on_undo_text(self, text: str) -> None: ...

    def _on_redo_text(self, text: str) -> None: ...


def _qt(window: MenuWindow) -> QMainWindow:
    """``window`` as the actions' parent."""
    return cast(QMainWindow, window)  # its one kind, MainWindow, is a QMainWindow


def _fill(menu: QMenu, actions: list[QAction]) -> None:
    for a in actions:
        menu.addAction(a)


def build_menus(window: MenuWindow) -> None:
    """The menu bar: File, Edit, View, the panes' own menus (Shape, Frequency,
    Timeline), Help."""
    parent = _qt(window)
    bar = window.menuBar()
    files = window.files
    stack = window.document.undo_stack
    # File
    m = bar.addMenu("&File")
    m.addAction(make_action(parent, "&New", files.new, shortcut=_Key.New,
                            tip="Start again from the default shapes (asks to save first)"))
    presets = m.addMenu("New Shape from &Preset")
    presets.setToolTipsVisible(True)
    _fill(presets, window.curve_editor.preset_actions())
    m.addSeparator()
    m.addAction(make_action(parent, "&Open…", files.open, shortcut=_Key.Open,
                            tip="Open an FD Studio project (.fdstudio)"))
    window.recent_menu = m.addMenu("Open &Recent")
    window.recent_menu.aboutToShow.connect(window._fill_recent)
    window.examples_menu = m.addMenu("E&xamples")
    window.examples_menu.setToolTipsVisible(True)
    add_examples_menu(window.examples_menu, window.files.open_path)
    m.addSeparator()
    window.save_action = make_action(parent, "&Save", files.save, shortcut=_Key.Save,
                                     tip="Save the project")
    m.addAction(window.save_action)
    m.addAction(make_action(parent, "Save &As…", files.save_as, shortcut=_Key.SaveAs,
                            tip="Save the project under a new name"))
    m.addSeparator()
    m.addAction(make_action(
        parent, "&Import…", window.run_import, shortcut="Ctrl+I",
        tip="Import a shape from points, SVG, an image or a glyph"))
    m.addAction(make_action(
        parent, "Import &Letter…", window.run_glyph_import,
        tip="Import the outline of a letter or short word in an installed font"))
    m.addAction(make_action(
        parent, "&Export…", window.run_export, shortcut="Ctrl+E",
        tip="Export frames, a contact sheet or an animation"))
    m.addSeparator()
    m.addAction(make_action(parent, "&Quit", window.close, shortcut=[_Key.Quit, "Ctrl+Q"],
                            tip="Quit FD Studio (asks to save first)"))
    # Edit
    m = bar.addMenu("&Edit")
    window.undo_action = stack.createUndoAction(parent, "&Undo")
    window.undo_action.setShortcuts(QKeySequence.keyBindings(_Key.Undo))
    window.redo_action = stack.createRedoAction(parent, "&Redo")
    redo_keys = QKeySequence.keyBindings(_Key.Redo)
    for extra in ("Ctrl+Y", "Ctrl+Shift+Z"):  # both, on every platform
        if QKeySequence(extra) not in redo_keys:
            redo_keys.append(QKeySequence(extra))
    window.redo_action.setShortcuts(redo_keys)
    m.addAction(window.undo_action)
    m.addAction(window.redo_action)
    m.addSeparator()
    window.active_group = QActionGroup(parent)
    window.active_group.setExclusionPolicy(QActionGroup.ExclusionPolicy.Exclusive)
    window.active_actions = {}
    for which, key in (("start", "Ctrl+1"), ("end", "Ctrl+2")):
        def select(w: str = which) -> None:
            window.document.set_active(w)
        a = make_action(parent, f"Select {which.title()} Shape", select, shortcut=key,
                        tip=f"Edit the {which} shape (the other one is shown as a ghost)",
                        checkable=True)
        window.active_group.addAction(a)
        window.active_actions[which] = a
        m.addAction(a)
    # View
    m = bar.addMenu("&View")
    _fill(m, window.curve_editor.view_actions())
    labels = {"teaching": "Show &Teaching Overlay", "onion": "Show &Onion Skin"}
    for key, overlay in window.overlays.items():
        a = make_action(parent, labels[key], checkable=True, checked=True,
                        tip="Draw it over the curve editor")
        a.toggled.connect(overlay.set_visible)
        m.addAction(a)
    m.addSeparator()
    m.addAction(make_action(
        parent, "&Pairs and Pins…",
        lambda: open_pairing_window(parent, window.document, window.status.show_hover),
        shortcut=PAIRING_SHORTCUT,
        tip="Which contour becomes which in the current segment, and pins (shape hints) "
            "that say which points correspond"))
    window.view_menu = m
    # the panes' own menus
    m = bar.addMenu("&Shape")
    m.setToolTipsVisible(True)
    _fill(m, window.curve_editor.menu_actions())
    preset_sub = m.addMenu("&Preset")
    _fill(preset_sub, window.curve_editor.preset_actions())
    for title, pane in (("F&requency", window.spectrum), ("&Timeline", window.timeline)):
        m = bar.addMenu(title)
        m.setToolTipsVisible(True)
        _fill(m, pane.menu_actions())
    # Help
    m = bar.addMenu("&Help")
    m.addAction(make_action(parent, "&Guide", window.show_guide, shortcut=_Key.HelpContents,
                            tip="The user guide: Fourier descriptors taught with the app"))
    m.addAction(make_action(parent, "&About FD Studio", window.show_about))
    m.addAction(make_action(parent, "The &Paper…", window.show_paper,
                            tip="The 1981 paper FD Studio is built on"))


def build_toolbar(window: MenuWindow) -> None:
    """The toolbar: Undo, Redo, then the curve editor's and the timeline's actions, with
    icons (text beside them as the width allows: :func:`fit_toolbar`)."""
    parent = _qt(window)
    tb = window.addToolBar("Tools")
    tb.setObjectName("tools_toolbar")
    # fixed labels (the menu's say "Undo Move vertex"; a toolbar button would jump)
    stack = window.document.undo_stack
    window.toolbar_undo_action = make_action(parent, "Undo", stack.undo, enabled=False,
                                             tip="Undo")
    window.toolbar_redo_action = make_action(parent, "Redo", stack.redo, enabled=False,
                                             tip="Redo")
    stack.canUndoChanged.connect(window.toolbar_undo_action.setEnabled)
    stack.canRedoChanged.connect(window.toolbar_redo_action.setEnabled)
    stack.undoTextChanged.connect(window._on_undo_text)
    stack.redoTextChanged.connect(window._on_redo_text)
    tb.addAction(window.toolbar_undo_action)
    tb.addAction(window.toolbar_redo_action)
    for pane in (window.curve_editor, window.timeline):
        tb.addSeparator()
        for a in pane.toolbar_actions():
            tb.addAction(a)
    window.toolbar = tb
    ce = window.curve_editor
    names = {window.toolbar_undo_action: "undo", window.toolbar_redo_action: "redo",
             ce.reverse_action: "reverse", ce.start_action: "start",
             ce.resample_action: "resample", ce.align_action: "align",
             ce.swap_action: "swap", window.timeline.export_action: "export",
             **{a: name for name, a in ce.tool_actions.items()}}
    for a, name in names.items():
        a.setIcon(icon(name))
    tb.setIconSize(QSize(20, 20))
    tb.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonIconOnly)
    # text beside the icons in this order, as far as the width allows
    window._toolbar_text_order = [*ce.tool_actions.values(), window.timeline.export_action,
                                  window.timeline.play_action, ce.swap_action,
                                  ce.align_action, ce.resample_action, ce.reverse_action,
                                  ce.start_action]
    window.view_menu.addSeparator()
    window.view_menu.addAction(tb.toggleViewAction())


def fit_toolbar(window: MenuWindow) -> None:
    """Text beside the toolbar's icons where the window is wide enough (no » menu)."""
    tb = window.toolbar
    icon_only = Qt.ToolButtonStyle.ToolButtonIconOnly
    beside = Qt.ToolButtonStyle.ToolButtonTextBesideIcon
    widgets = [tb.widgetForAction(a) for a in tb.actions()]
    widgets = [w for w in widgets if w is not None]
    for w in widgets:
        if isinstance(w, QToolButton):
            w.setToolButtonStyle(icon_only)
    layout = tb.layout()
    spacing = layout.spacing() if layout is not None else 4
    # the toolbar's handle and margins, and a little slack so the » never appears
    used = sum(w.sizeHint().width() + spacing for w in widgets) + 24
    room = window.width() - used
    for a in window._toolbar_text_order:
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


def fill_recent(window: MenuWindow) -> None:
    """File ▸ Open Recent, filled as it is about to show."""
    parent = _qt(window)
    menu = window.recent_menu
    menu.clear()
    paths = window.files.recent.paths()
    for p in paths:
        def open_recent(p: str = p) -> bool:
            return window.files.open_path(p)
        menu.addAction(make_action(parent, Path(p).name, open_recent, tip=p))
    if paths:
        menu.addSeparator()
        menu.addAction(make_action(parent, "Clear Menu", window.files.recent.clear))
    else:
        menu.addAction(make_action(parent, "No recent projects", enabled=False))
