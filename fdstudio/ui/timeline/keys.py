"""The animation's keys on the timeline: markers' gestures and the key menu (issue 13 §2).

A click on a key marker goes to its frame; a drag moves the key in time, one
:class:`~fdstudio.model.key_commands.MoveKeyCommand` at release; a right click on a
marker or the scrubber opens the key menu (make a key from this frame, duplicate,
delete, copy these settings to all segments, loop). A command the model refuses
(:class:`~fdstudio.model.key_commands.KeyCommandError`) changes nothing and its message
goes to ``message(str)`` for the status bar and the settings' message line.

The playhead chooses the segment whose settings are shown (and edited): when the frame
moves into another segment, that segment becomes the document's current pair, the end
being edited staying the same (start or end). That switch repaints the curve and spectrum
editors and the settings (about 12 ms at 1024 vertices, on top of the frame's own 8 ms),
so it is coalesced (:class:`PlayheadFollower`): while the playhead is scrubbed it is made
once the playhead rests (:data:`REST_MS` without a frame change, at once when the
scrubber's handle is released); during playback, which crosses a boundary once a
segment, it is made as the boundary is crossed, at most once per :data:`REST_MS`.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from PySide6.QtCore import QObject, QPoint, QTimer, Signal
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QMenu, QWidget

from fdstudio.model.key_commands import (
    AddKeyCommand,
    CopySettingsToAllCommand,
    DeleteKeyCommand,
    DuplicateKeyCommand,
    KeyCommandError,
    MoveKeyCommand,
    SetLoopCommand,
)

from .player import Player, Scrubber

__all__ = ["KeyActions", "PlayheadFollower", "follow_playhead", "REST_MS"]

#: How long (ms) the playhead stays on a frame before the segment under it becomes current.
REST_MS = 150


def follow_playhead(document) -> bool:
    """Make the segment under the playhead the current pair (keeping the edited end).
    Returns whether it changed."""
    seg = document.segment_at(document.frame)
    if seg == document.current_segment:
        return False
    active = document.active
    document.set_current_key(seg)  # the pair starting at key seg, its start edited
    if active == "end":
        document.set_active("end")
    return True


class PlayheadFollower(QObject):
    """Makes the segment under the playhead current, coalesced (see the module's note).

    ``pending()`` says whether a switch waits for the playhead to rest; ``flush()`` makes
    it now (the scrubber's release, a pause).
    """

    def __init__(self, document, player: Player | None = None,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.player = player
        self._last = float("-inf")  # when the last switch was made (perf_counter)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(REST_MS)
        self._timer.timeout.connect(self._on_rest)
        document.frame_changed.connect(self._on_frame_changed)
        document.document_reset.connect(self.cancel)
        if player is not None:
            player.playing_changed.connect(lambda playing: playing or self.flush())

    def pending(self) -> bool:
        return self._timer.isActive()

    def cancel(self) -> None:
        """Forget a waiting switch (the current key was chosen by hand)."""
        self._timer.stop()

    def flush(self) -> bool:
        """Make the segment under the playhead current now; returns whether it changed."""
        self.cancel()
        changed = follow_playhead(self.document)
        if changed:
            self._last = time.perf_counter()
        return changed

    def _on_rest(self) -> None:
        if self.document.previewing:
            self._timer.start()  # a shape is being dragged: never swap it from under the hand
            return
        self.flush()

    def _on_frame_changed(self, q: int) -> None:
        doc = self.document
        if doc.segment_at(q) == doc.current_segment:
            self.cancel()  # back in the segment shown: nothing to switch
            return
        playing = self.player is not None and self.player.is_playing()
        if playing and (time.perf_counter() - self._last) * 1000 >= REST_MS:
            # playback: the segment played is the one shown. Made inside the tick, its
            # repaint joins the frame's own paint pass (measured: a crossing frame ~5 ms
            # late at 24 fps; made after that paint, a second pass made the next tick
            # up to 50 ms late)
            self.flush()
        elif playing:
            if not self._timer.isActive():
                self._timer.start()  # short segments played fast: one switch per REST_MS
        else:
            self._timer.start()  # scrubbing: (re)start, switch once the playhead rests


class KeyActions(QObject):
    """Key markers' gestures and the key menu, for one scrubber and one document."""

    message = Signal(str)

    def __init__(self, document, scrubber: Scrubber, parent: QObject | None = None,
                 player: Player | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.scrubber = scrubber
        self.follower = PlayheadFollower(document, player, self)
        scrubber.sliderReleased.connect(self.follower.flush)
        scrubber.key_clicked.connect(self.go_to_key)
        scrubber.key_moved.connect(self.move_key)
        scrubber.menu_requested.connect(self._on_menu_requested)
        document.keys_changed.connect(self.refresh)
        document.document_reset.connect(self.refresh)
        self.refresh()

    # -- model → scrubber ---------------------------------------------------------------
    def refresh(self) -> None:
        doc = self.document
        frames = doc.key_frames()
        self.scrubber.set_keys(frames[: doc.key_count()],
                               frames[-1] if doc.loop else None)

    # -- gestures -----------------------------------------------------------------------
    def go_to_key(self, i: int) -> None:
        """Go to key i's frame; key i becomes the one edited."""
        doc = self.document
        doc.set_frame(doc.key_frames()[i])
        self.follower.cancel()
        doc.set_current_key(i)

    def move_key(self, i: int, frame: int) -> bool:
        """Move key i to ``frame`` (one undo step); a refused move says why."""
        return self._push(lambda: MoveKeyCommand(self.document, i, frame))

    def _push(self, make: Callable[[], object]) -> bool:
        try:
            cmd = make()
        except KeyCommandError as exc:
            self.message.emit(f"Not done: {exc}")
            return False
        self.document.undo_stack.push(cmd)
        return True

    def _show_current_key(self) -> bool:
        """After a key menu step: if the key now edited (the copy a Duplicate made, the key
        after a deleted one) is not under the playhead, the playhead goes to it — else the
        settings row showed one segment and the playhead stood in another."""
        doc = self.document
        self.follower.cancel()
        if doc.segment_at(doc.frame) != doc.current_segment:
            doc.set_frame(doc.key_frames()[doc.current_key])
            self.follower.cancel()
        return True

    # -- the key menu -------------------------------------------------------------------
    def menu(self, frame: int, key: int = -1, parent: QWidget | None = None,
             into: QMenu | None = None) -> QMenu:
        """The key menu for a right click at ``frame`` (on key marker ``key``, or -1).

        Without a marker under the click, Duplicate and Delete act on the key at or before
        the frame and Copy on the segment holding it. ``into``: an existing menu to fill
        (emptied first), as the Timeline ▸ Keys submenu is each time it opens.
        """
        if into is not None:
            into.clear()
            menu = into
        else:
            menu = QMenu(parent or self.scrubber)
        self._fill(menu, frame, key)
        return menu

    def _fill(self, menu: QMenu, frame: int, key: int) -> None:
        doc = self.document
        frame = int(frame)
        frames = doc.key_frames()
        i = key if key >= 0 else doc.key_at(frame)
        seg = doc.segment_at(frames[i] if key >= 0 else frame)

        def add(name: str, text: str, tip: str, make: Callable[[], object],
                enabled: bool = True) -> QAction:
            act = menu.addAction(text)
            act.setToolTip(tip)
            act.setStatusTip(tip)
            act.setEnabled(enabled)
            act.triggered.connect(lambda: self._push(make) and self._show_current_key())
            # the entry is also an attribute of the menu, ``menu.<name>`` (any QMenu: the
            # Keys submenu is filled too, so no subclass declares them)
            setattr(menu, name, act)
            return act

        inside = 0 < frame < doc.total_frames() and frame not in frames
        add("add_key", f"Add Key Here (frame {frame})",
            "Make the in-between at this frame an editable key; its segment "
            "splits in two", lambda: AddKeyCommand(doc, at_frame=frame),
            enabled=inside and key < 0)
        add("duplicate", f"Duplicate Key {i + 1}", "A copy of the key follows it (a hold)",
            lambda: DuplicateKeyCommand(doc, i))
        add("delete", f"Delete Key {i + 1}", "Remove the key; its two segments become one",
            lambda: DeleteKeyCommand(doc, i), enabled=doc.key_count() > 2)
        menu.addSeparator()
        add("copy", f"Copy {doc.segment_name(seg)} Settings to All Segments",
            "Every segment takes these settings, keeping its own length",
            lambda: CopySettingsToAllCommand(doc, seg),
            enabled=doc.segment_count() > 1)
        loop = add("loop", "Loop Animation", "The last key runs back into key 1",
                   lambda: SetLoopCommand(doc, not doc.loop))
        loop.setCheckable(True)
        loop.setChecked(doc.loop)

    def keys_menu(self, parent: QWidget | None = None) -> QMenu:
        """The Timeline menu's "Keys" submenu: the key menu at the playhead, made anew each
        time it opens (its entries name the key and segment there)."""
        sub = QMenu("&Keys", parent)
        sub.setToolTipsVisible(True)
        sub.aboutToShow.connect(lambda: self.menu(self.document.frame, into=sub))
        self.menu(self.document.frame, into=sub)  # not empty before it is first opened
        return sub

    def _on_menu_requested(self, frame: int, key: int, pos: QPoint) -> None:
        self.menu(frame, key).exec(pos)
