"""The animation's keys on the timeline: markers' gestures and the key menu (issue 13 §2).

A click on a key marker goes to its frame; a drag moves the key in time, one
:class:`~fdstudio.model.key_commands.MoveKeyCommand` at release; a right click on a
marker or the scrubber opens the key menu (make a key from this frame, duplicate,
delete, copy these settings to all segments, loop). A command the model refuses
(:class:`~fdstudio.model.key_commands.KeyCommandError`) changes nothing and its message
goes to ``message(str)`` for the status bar and the settings' message line.

The playhead chooses the segment whose settings are shown (and edited): when the frame
moves into another segment, that segment becomes the document's current pair, the end
being edited staying the same (start or end).
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QObject, QPoint, Signal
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

from .player import Scrubber

__all__ = ["KeyActions", "follow_playhead"]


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


class KeyActions(QObject):
    """Key markers' gestures and the key menu, for one scrubber and one document."""

    message = Signal(str)

    def __init__(self, document, scrubber: Scrubber, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.scrubber = scrubber
        scrubber.key_clicked.connect(self.go_to_key)
        scrubber.key_moved.connect(self.move_key)
        scrubber.menu_requested.connect(self._on_menu_requested)
        document.keys_changed.connect(self.refresh)
        document.document_reset.connect(self.refresh)
        document.frame_changed.connect(lambda _q: follow_playhead(document))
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

    # -- the key menu -------------------------------------------------------------------
    def menu(self, frame: int, key: int = -1, parent: QWidget | None = None) -> QMenu:
        """The key menu for a right click at ``frame`` (on key marker ``key``, or -1).

        Without a marker under the click, Duplicate and Delete act on the key at or before
        the frame and Copy on the segment holding it.
        """
        doc = self.document
        frame = int(frame)
        frames = doc.key_frames()
        i = key if key >= 0 else doc.key_at(frame)
        seg = doc.segment_at(frames[i] if key >= 0 else frame)
        menu = QMenu(parent or self.scrubber)

        def add(text: str, tip: str, make: Callable[[], object], enabled: bool = True
                ) -> QAction:
            act = menu.addAction(text)
            act.setToolTip(tip)
            act.setStatusTip(tip)
            act.setEnabled(enabled)
            act.triggered.connect(lambda: self._push(make))
            return act

        inside = 0 < frame < doc.total_frames() and frame not in frames
        menu.add_key = add(f"Add Key Here (frame {frame})",
                           "Make the in-between at this frame an editable key; its segment "
                           "splits in two", lambda: AddKeyCommand(doc, at_frame=frame),
                           enabled=inside and key < 0)
        menu.duplicate = add(f"Duplicate Key {i + 1}", "A copy of the key follows it (a hold)",
                             lambda: DuplicateKeyCommand(doc, i))
        menu.delete = add(f"Delete Key {i + 1}", "Remove the key; its two segments become one",
                          lambda: DeleteKeyCommand(doc, i), enabled=doc.key_count() > 2)
        menu.addSeparator()
        menu.copy = add(f"Copy {doc.segment_name(seg)} Settings to All Segments",
                        "Every segment takes these settings, keeping its own length",
                        lambda: CopySettingsToAllCommand(doc, seg),
                        enabled=doc.segment_count() > 1)
        menu.loop = add("Loop Animation", "The last key runs back into key 1",
                        lambda: SetLoopCommand(doc, not doc.loop))
        menu.loop.setCheckable(True)
        menu.loop.setChecked(doc.loop)
        return menu

    def _on_menu_requested(self, frame: int, key: int, pos: QPoint) -> None:
        self.menu(frame, key).exec(pos)
