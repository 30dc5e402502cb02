"""The timeline pane: how one shape becomes the other, played, judged and compared.

Rows (UI.md): the settings of the mode; the transport (first, previous, play/pause, next,
last, loop, ping-pong, fps), the scrubber with its "frame q/Q" label, the onion-skin
count and the compare toggle; then the plots along q and the contact sheet, with the
compare view beside them when it is on. Settings go through commands; the frame, the
playback choices and the onion count are view state (``document.set_view``).
"""

from __future__ import annotations

from PySide6.QtCore import QEvent, QSize, Qt, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import (
    QDoubleSpinBox,
    QHBoxLayout,
    QLabel,
    QSpinBox,
    QStyle,
    QTabWidget,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from fdstudio.model.frames import frame_store
from fdstudio.model.view_state import FPS_RANGE, MAX_ONION

from ..icons import icon
from .compare import CompareView
from .contact_sheet import ContactSheet
from .controls import SettingsControls
from .keys import KeyActions
from .player import Player, Scrubber
from .plots import TimelinePlots
from .suggest import SuggestController

__all__ = ["TimelinePane", "CompareWindow"]


class _Stretchy(QWidget):
    """A widget whose preferred width is set from outside (the tab row's free width)."""

    want = 0

    def sizeHint(self) -> QSize:
        hint = super().sizeHint()
        return QSize(max(hint.width(), self.want), hint.height())


class _FrameLabel(QLabel):
    """The "frame q/Q" label, its size fixed to fit the widest q for the current Q.

    A label whose size can change asks its layout to be set up again on every new text,
    and in the tab row's corner that repaints the whole tab widget — the transport's
    buttons, the tab bar, every timeline plot — at each step of a scrub (~1.4 ms, issue 22
    §8). With its minimum and maximum size equal, Qt asks nothing of the layout and
    repaints the label alone.
    """

    MIN_WIDTH = 92

    def __init__(self) -> None:
        super().__init__()
        self._total = 0
        self.setMinimumWidth(self.MIN_WIDTH)

    def fit(self, total: int) -> None:
        """Fix the size to what the widest "frame q/total" needs (q of total's digits)."""
        self._total = int(total)
        fm = self.fontMetrics()
        widest = max("0123456789", key=fm.horizontalAdvance)
        digits = len(str(abs(self._total)))
        text = self.text()
        self.setMinimumSize(0, 0)
        self.setMaximumSize(16777215, 16777215)
        self.setText(f"frame {widest * digits}/{self._total}")
        hint = self.sizeHint()
        self.setText(text)
        self.setFixedSize(max(self.MIN_WIDTH, hint.width()), hint.height())

    def changeEvent(self, event: QEvent) -> None:
        super().changeEvent(event)
        if event.type() in (QEvent.Type.FontChange, QEvent.Type.StyleChange):
            self.fit(self._total)


class CompareWindow(QWidget):
    """Compare Modes in a window of its own, big enough for both sequences side by side.

    Closing it turns Compare Modes off (``closed``); the window is a child of the pane so it
    goes with the main window and stays on top of it.
    """

    closed = Signal()

    def __init__(self, view: CompareView, parent: QWidget) -> None:
        super().__init__(parent, Qt.WindowType.Window)
        self.view = view
        self.setWindowTitle("FD Studio — Compare Modes")
        lay = QVBoxLayout(self)
        lay.setContentsMargins(6, 6, 6, 6)
        lay.addWidget(view)
        self.resize(820, 480)

    def closeEvent(self, event) -> None:
        super().closeEvent(event)
        self.closed.emit()


class TimelinePane(QWidget):
    """Mode and parameters, scrubber and player, plots, contact sheet, compare view.

    Parameters
    ----------
    document : the shared :class:`~fdstudio.model.Document`.

    Signals
    -------
    status_message(str) : a sentence for the status bar (a refused key command).
    """

    status_message = Signal(str)

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.store = frame_store(document)
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.controls = SettingsControls(document)
        self.player = Player(document, self)
        self._make_actions()

        self.scrubber = Scrubber()
        self.keys = KeyActions(document, self.scrubber, self, player=self.player)
        self.keys.message.connect(self.status_message)
        self.keys.message.connect(self.controls.show_message)
        self.suggest = SuggestController(document, self)  # issue 16 §3
        self.suggest.message.connect(self.status_message)
        self.frame_label = _FrameLabel()
        self.frame_label.setToolTip("The frame shown in the curve editor, of Q")
        self.fps = QDoubleSpinBox()
        self.fps.setRange(*FPS_RANGE)
        self.fps.setDecimals(1)
        self.fps.setSuffix(" fps")
        self.fps.setKeyboardTracking(False)
        self.fps.setToolTip("Playback speed, frames per second")
        self.onion = QSpinBox()
        self.onion.setRange(0, MAX_ONION)
        self.onion.setPrefix("onion ±")
        self.onion.setToolTip("Onion skin: frames drawn, fading, before and after the current "
                              "one in the curve editor")
        self.busy = QLabel("computing frames…")
        self.busy.setStyleSheet("color: gray;")
        self.busy.setVisible(False)

        # the transport sits in the tab bar's row: one row less on a small screen
        bar = _Stretchy()
        transport = QHBoxLayout(bar)
        transport.setContentsMargins(8, 0, 0, 0)
        transport.setSpacing(3)
        for act in (self.first_action, self.prev_action, self.play_action, self.next_action,
                    self.last_action, self.loop_action, self.pingpong_action):
            transport.addWidget(self._button(act))
        transport.addWidget(self.scrubber, 1)
        transport.addWidget(self.frame_label)
        transport.addWidget(self.busy)
        # the holes box: a setting, here where the scrubber yields room (the settings rows
        # and the column beside them are full at 1024 px)
        transport.addWidget(self.controls.holes)
        transport.addWidget(self._button(self.compare_action))
        transport.addWidget(self.suggest.button)
        # playback speed and onion skin beside the parameters, where there is room; the
        # scrubber keeps the width (Export is in the toolbar and the File menu)
        playback = QVBoxLayout()
        playback.setSpacing(2)
        playback.addWidget(self.fps)
        playback.addWidget(self.onion)
        # the area combo (docs/math.md §22) in this column's third row, level with Pacing:
        # the controls' three rows are full with casting's parameters at 1024 px
        playback.addWidget(self.controls.area)
        playback.addStretch(1)

        self.plots = TimelinePlots(document)
        self.suggest.applied.connect(self.plots.mark_fixed)  # what a Suggest fixed
        self.sheet = ContactSheet(document)
        self.tabs = QTabWidget()
        self.tabs.setDocumentMode(True)
        self.tabs.addTab(self.plots, "Plots")
        self.tabs.addTab(self.sheet, "Contact sheet")
        self.tabs.setCornerWidget(bar, Qt.Corner.TopRightCorner)
        self.transport = bar
        # QTabWidget counts a corner widget only once shown; the window's first size needs it
        self.tabs.setMinimumWidth(bar.minimumSizeHint().width()
                                  + self.tabs.tabBar().sizeHint().width() + 8)
        # a corner widget gets its size hint: make that all the row beside the tabs, so the
        # scrubber is long on a wide window
        self.tabs.installEventFilter(self)
        # the compare view is a window of its own: beside the plots it was a thumbnail
        # (made on first use: most sessions never open it, and start-up is faster without)
        self._compare_window: CompareWindow | None = None

        lay = QVBoxLayout(self)
        lay.setContentsMargins(6, 2, 6, 2)
        lay.setSpacing(4)
        top = QHBoxLayout()
        top.setSpacing(10)
        top.addWidget(self.controls, 1)
        top.addLayout(playback)
        lay.addLayout(top)
        lay.addWidget(self.tabs, 1)

        self.scrubber.valueChanged.connect(document.set_frame)
        self.fps.valueChanged.connect(lambda v: document.set_view(fps=float(v)))
        self.onion.valueChanged.connect(lambda v: document.set_view(onion=int(v)))
        self.player.playing_changed.connect(self._on_playing_changed)
        document.frame_changed.connect(self._on_frame_changed)
        document.settings_changed.connect(self._on_settings_changed)
        document.keys_changed.connect(self._on_settings_changed)
        document.view_changed.connect(self._on_view_changed)
        self.store.quality_ready.connect(self._on_quality)
        self.store.frames_ready.connect(self._on_quality)
        self.store.busy_changed.connect(self._on_busy)
        self.store.failed.connect(self._on_failed)
        self._on_settings_changed()
        self._on_view_changed()
        self._on_quality()

    @property
    def compare_window(self) -> CompareWindow:
        """The Compare Modes window (made on first use)."""
        if self._compare_window is None:
            self._compare_window = CompareWindow(CompareView(self.document), self)
            self._compare_window.closed.connect(
                lambda: self.document.set_view(compare=False))
        return self._compare_window

    @property
    def compare(self) -> CompareView:
        """The compare view inside :attr:`compare_window`."""
        return self.compare_window.view

    # -- actions ------------------------------------------------------------------
    def _action(self, text: str, tip: str, slot, keys=None, icon=None,
                checkable: bool = False) -> QAction:
        act = QAction(text, self)
        act.setToolTip(tip)
        act.setStatusTip(tip)
        if icon is not None:
            act.setIcon(self.style().standardIcon(icon))
        if keys is not None:
            act.setShortcut(QKeySequence(keys))
            act.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        act.setCheckable(checkable)
        (act.toggled if checkable else act.triggered).connect(slot)
        self.addAction(act)
        return act

    def _make_actions(self) -> None:
        sp = QStyle.StandardPixmap
        doc = self.document
        self.play_action = self._action("Play", "Play or pause (Space)", self._toggle_play,
                                        Qt.Key.Key_Space, sp.SP_MediaPlay)
        self.first_action = self._action("First Frame", "Go to frame 0 (Home)",
                                         lambda: doc.set_frame(0), Qt.Key.Key_Home,
                                         sp.SP_MediaSkipBackward)
        self.last_action = self._action("Last Frame", "Go to the last frame (End)",
                                        lambda: doc.set_frame(doc.total_frames()),
                                        Qt.Key.Key_End, sp.SP_MediaSkipForward)
        self.prev_action = self._action("Previous Frame", "One frame back (←)",
                                        lambda: self.step_frame(-1), Qt.Key.Key_Left,
                                        sp.SP_MediaSeekBackward)
        self.next_action = self._action("Next Frame", "One frame on (→)",
                                        lambda: self.step_frame(1), Qt.Key.Key_Right,
                                        sp.SP_MediaSeekForward)
        self.loop_action = self._action("Loop", "Loop: start again after the last frame",
                                        lambda on: doc.set_view(loop=bool(on)), checkable=True)
        self.loop_action.setIcon(icon("loop"))
        self.pingpong_action = self._action("Ping-pong", "Ping-pong: play forwards then "
                                            "backwards",
                                            lambda on: doc.set_view(pingpong=bool(on)),
                                            checkable=True)
        self.pingpong_action.setIcon(icon("pingpong"))
        self.compare_action = self._action("Compare Modes", "Show another mode beside this one, "
                                           "on the same shapes, in sync",
                                           lambda on: doc.set_view(compare=bool(on)),
                                           checkable=True)
        self.export_sheet_action = self._action("Export Contact Sheet…", "Write every frame in "
                                                "a grid (PNG, SVG or PDF)",
                                                lambda: self._export("sheet-png"))
        self.export_action = self._action("Export…", "Write the frames: PNG/SVG sequence, GIF, "
                                          "MP4, contact sheet, vertex data, matched pair",
                                          lambda: self._export(None))

    def _button(self, action: QAction) -> QToolButton:
        b = QToolButton()
        b.setDefaultAction(action)
        b.setAutoRaise(True)
        b.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        if action.icon().isNull():
            b.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
        return b

    def menu_actions(self) -> list[QAction]:
        """The Timeline menu: transport, the keys at the playhead (add, duplicate, delete,
        copy settings, loop), loop and ping-pong, compare, exports."""
        def sep() -> QAction:
            a = QAction(self)
            a.setSeparator(True)
            return a

        if not hasattr(self, "keys_menu"):
            self.keys_menu = self.keys.keys_menu(self)
        return [self.play_action, self.first_action, self.prev_action, self.next_action,
                self.last_action, sep(), self.keys_menu.menuAction(), sep(),
                self.loop_action, self.pingpong_action, sep(),
                self.compare_action, sep(), self.export_sheet_action, self.export_action]

    def toolbar_actions(self) -> list[QAction]:
        return [self.play_action, self.export_action]

    # -- playing ------------------------------------------------------------------
    def _toggle_play(self) -> None:
        self.player.toggle()

    def step_frame(self, delta: int) -> None:
        self.player.pause()
        self.document.set_frame(self.document.frame + int(delta))

    def _on_playing_changed(self, playing: bool) -> None:
        sp = QStyle.StandardPixmap
        self.play_action.setText("Pause" if playing else "Play")
        self.play_action.setIcon(self.style().standardIcon(sp.SP_MediaPause if playing
                                                           else sp.SP_MediaPlay))

    def _export(self, fmt: str | None) -> None:
        self.player.pause()
        from fdstudio.ui.export_dialog import run_export

        run_export(self.window(), self.document, fmt=fmt)

    # -- model → widgets ----------------------------------------------------------
    def _on_frame_changed(self, q: int) -> None:
        self.scrubber.blockSignals(True)
        self.scrubber.setValue(q)
        self.scrubber.blockSignals(False)
        self.frame_label.setText(f"frame {q}/{self.document.total_frames()}")

    def _on_settings_changed(self) -> None:
        # the scrubber runs over the whole animation (Q for two keys)
        self.scrubber.blockSignals(True)
        self.scrubber.set_last(self.document.total_frames())
        self.scrubber.blockSignals(False)
        self.frame_label.fit(self.document.total_frames())
        self._on_frame_changed(self.document.frame)

    def _on_view_changed(self, _name: str = "") -> None:
        view = self.document.view
        p = self.player
        p.loop = view.loop
        p.pingpong = view.pingpong
        p.set_fps(view.fps)
        compare = view.compare
        widgets = (self.loop_action, self.pingpong_action, self.compare_action, self.fps,
                   self.onion)
        blocked = [w.blockSignals(True) for w in widgets]
        self.loop_action.setChecked(p.loop)
        self.pingpong_action.setChecked(p.pingpong)
        self.compare_action.setChecked(compare)
        self.fps.setValue(p.fps)
        self.onion.setValue(view.onion)
        for w, b in zip(widgets, blocked, strict=True):
            w.blockSignals(b)
        if compare and self._compare_window is None:
            self.compare_window  # noqa: B018 - made now, to be shown
        if self._compare_window is not None and self._compare_window.isVisible() != compare:
            self.compare_window.setVisible(compare)
            if compare:
                self.compare_window.raise_()

    def _on_quality(self) -> None:
        q = self.store.quality()
        flags = [] if q is None else [int(i) for i in (q.crossings > 0).nonzero()[0]]
        self.scrubber.set_flags(flags)
        if self.store.frames() is not None:
            self.busy.setVisible(self.store.busy())

    def _on_busy(self, busy: bool) -> None:
        self.busy.setText("computing frames…")
        self.busy.setToolTip("")
        self.busy.setVisible(busy)

    def _on_failed(self, message: str) -> None:
        self._on_quality()  # no frames: no flag of the frames before
        self.busy.setToolTip(message)
        self.busy.setText(message)
        self.busy.setVisible(True)

    # -- reading (tests, scripts) -------------------------------------------------
    def frames(self):
        """The frames the timeline shows (None while they are computed)."""
        return self.store.frames()

    def eventFilter(self, obj, event) -> bool:
        if obj is self.tabs and event.type() == QEvent.Type.Resize:
            want = self.tabs.width() - self.tabs.tabBar().sizeHint().width() - 12
            if want != self.transport.want:
                self.transport.want = want
                self.transport.updateGeometry()
        return super().eventFilter(obj, event)

    def keyPressEvent(self, event) -> None:
        # the shortcuts above cover the keys whenever focus is inside the pane; this is
        # for the pane itself having focus on platforms where they do not fire
        key = event.key()
        if key == Qt.Key.Key_Space:
            self._toggle_play()
        elif key == Qt.Key.Key_Left:
            self.step_frame(-1)
        elif key == Qt.Key.Key_Right:
            self.step_frame(1)
        else:
            super().keyPressEvent(event)
            return
        event.accept()
