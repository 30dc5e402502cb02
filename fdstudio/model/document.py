"""The one shared state of the studio: an animation through keys, the frame, the selection.

The Document holds an ordered list of keys (each a shape, compound allowed) and one
:class:`~fdstudio.model.keyframes.Segment` (settings, contour pairs, pins) per segment
(docs/math.md §15). Two keys is the two-shape document FD Studio always had: the panes read
and edit the *current pair* — keys ``i`` and ``i + 1`` of the current segment — as the
``"start"`` and ``"end"`` shapes, with that segment's settings as :attr:`Document.settings`.

Panes observe its past-tense signals and change it only through commands pushed on
``document.undo_stack``; drags preview through :meth:`Document.preview_shape` and push
one command at release (STYLE.md).

The read-only accessors and caches are the Document's base,
:class:`~fdstudio.model.document_reading.DocumentReading` (it imports nothing of this
module); here are the signals, the state and every method that changes it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

import numpy as np
from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QUndoStack

from fdstudio import core
from fdstudio.core import MorphSettings
from fdstudio.core.animation import pair_of
from fdstudio.io.project import DocumentState

# the read-only accessors and caches; SequenceJob is re-exported from here
from .document_reading import DocumentReading, SequenceJob, _frozen
from .keyframes import ChainCache, Key, Keyframes, Segment
from .view_state import ViewState

__all__ = ["SHAPES", "Document", "SequenceJob", "other"]

SHAPES = ("start", "end")


def other(which: str) -> str:
    """The other shape's name."""
    return "end" if which == "start" else "start"


class Document(DocumentReading, QObject):
    """Keys and segments, the current pair, the frame and the selected k.

    Signals (emitted only when a value really changed):

    - ``shape_changed(which)`` — a shape of the current pair changed (edit, preview, undo,
      or another pair became current).
    - ``active_changed(which)`` — the shape being edited switched.
    - ``settings_changed()`` — the current segment's settings changed.
    - ``sequence_changed()`` — the frames are stale (after a shape or settings change);
      read them again with :meth:`sequence`.
    - ``frame_changed(q)`` — the current frame changed.
    - ``selected_k_changed(k)`` — the selected frequency changed.
    - ``document_reset()`` — everything was replaced (New, Open, recovery).
    - ``path_changed(path)`` — the file the document is saved to changed.
    - ``view_changed(name)`` — the field ``name`` of the saved :class:`ViewState` changed
      (once per field that really changed).
    - ``filter_preview_changed()`` — the transient filter preview changed (not saved).
    - ``preview_started(which)`` / ``preview_ended(which)`` — a drag of ``which`` began
      (its moves arrive through :meth:`preview_shape` at mouse rate) / ended (released,
      cancelled or abandoned). Caches that are costly to refresh wait for the drag to
      hold still in between (:mod:`fdstudio.model.frames`).
    - ``keys_changed()`` — keys were added, deleted, moved in time or reordered, or the
      loop was switched (the key markers, the frame count).
    - ``key_shape_changed(i)`` — key i's shape changed (whether in the current pair or not).
    - ``segment_changed(i)`` — segment i's settings, pairs or pins changed.
    - ``current_key_changed(i)`` — the current key (the active end of the current pair)
      changed.
    """

    shape_changed = Signal(str)
    active_changed = Signal(str)
    settings_changed = Signal()
    sequence_changed = Signal()
    frame_changed = Signal(int)
    selected_k_changed = Signal(int)
    document_reset = Signal()
    path_changed = Signal(str)
    view_changed = Signal(str)
    filter_preview_changed = Signal()
    preview_started = Signal(str)
    preview_ended = Signal(str)
    keys_changed = Signal()
    key_shape_changed = Signal(int)
    segment_changed = Signal(int)
    current_key_changed = Signal(int)

    def __init__(
        self,
        start: np.ndarray | None = None,
        end: np.ndarray | None = None,
        settings: MorphSettings | None = None,
        parent: QObject | None = None,
    ) -> None:
        super().__init__(parent)
        self.undo_stack = QUndoStack(self)
        self._cache: dict[Any, Any] = {}
        self._chains = ChainCache()
        self._generation = 0  # bumped whenever the frames change (worker results check it)
        self._active = "start"
        self._pair = 0
        self._frame = 0
        self._selected_k = 2
        self._view = ViewState()
        self._filter_preview: tuple[str, int] | None = None
        self._path = ""
        self._previews: set[str] = set()
        z0 = core.preset("star:5") if start is None else core.clean(start)
        z1 = core.preset("heart") if end is None else core.clean(end)
        # File ▸ New: two outlines under the paper's rules (saved with the project)
        self._kf = Keyframes((Key.single(z0), Key.single(z1)),
                             (Segment(settings or MorphSettings()),), as_drawn=True)
        self._reference: list[np.ndarray] = [_frozen(core.descriptors(k.points))
                                             for k in self._kf.keys]

    # -- changing (commands and previews call these) ----------------------------
    def apply_keyframes(self, kf: Keyframes, current_key: int | None = None,
                        active: str | None = None) -> None:
        """Replace the keys and segments (every key command calls this, and the shape and
        settings edits through :meth:`apply_shape` / :meth:`apply_settings`).

        ``current_key`` (and ``active``) choose the current pair afterwards; by default
        the current pair keeps its index, clamped to the segments there are.
        """
        old = self._kf
        old_start, old_end = self.shape("start"), self.shape("end")
        old_settings, old_current = self.settings, self.current_key
        old_frames = old.key_frames()
        if kf == old and current_key in (None, old_current) and active in (None, self._active):
            return
        # references ("restore") follow their keys
        if kf.count == old.count:  # keys edited in place: "restore" goes back as before
            refs = list(self._reference)
        else:
            refs = []
            for k in kf.keys:
                j = next((j for j, o in enumerate(old.keys) if o.same(k)), None)
                refs.append(self._reference[j] if j is not None  # a key kept (or copied)
                            else _frozen(core.descriptors(k.points)))  # a new key
        self._kf = kf
        self._reference = refs
        new_active = active or self._active
        if current_key is not None:
            pair = pair_of(current_key, new_active, kf.count, kf.loop)
            if pair is None:
                new_active = "start" if new_active == "end" else "end"
                pair = pair_of(current_key, new_active, kf.count, kf.loop)
            assert pair is not None
            self._pair = pair
        self._pair = min(self._pair, kf.segment_count - 1)
        changed_frames = kf.key_frames() != old_frames or kf.loop != old.loop
        edited = [i for i, (a, b) in enumerate(zip(kf.keys, old.keys, strict=False))
                  if not a.same(b)]
        self._cache.pop("pair", None)  # the chain keeps the matching; the pair is a view
        self._cache.pop("seq", None)
        self._generation += 1
        if self._frame > kf.total_frames():
            self._frame = kf.total_frames()
            self.frame_changed.emit(self._frame)
        # one key's vertices changed is a shape edit; anything else changes the list
        if kf.count != old.count or changed_frames or len(edited) > 1:
            self.keys_changed.emit()
        for i, k in enumerate(kf.keys):
            if i >= old.count or not k.same(old.keys[i]):
                self.key_shape_changed.emit(i)
        for i, seg in enumerate(kf.segments):
            if i >= old.segment_count or seg != old.segments[i]:
                self.segment_changed.emit(i)
        if new_active != self._active:
            self._active = new_active
            self.active_changed.emit(new_active)
        for which, before in (("start", old_start), ("end", old_end)):
            z = self.shape(which)
            if z is not before and not (z.shape == before.shape and np.array_equal(z, before)):
                self.shape_changed.emit(which)
        if self.current_key != old_current:
            self.current_key_changed.emit(self.current_key)
        if self.settings != old_settings:
            self.settings_changed.emit()
        self.sequence_changed.emit()

    def apply_shape(self, which: str, z: np.ndarray) -> None:
        """Set a shape's vertices. Commands call this; panes push commands instead.

        On a compound key, as many vertices as the key has keep its contour layout; any
        other count makes the key one contour.
        """
        i = self._index(which) if which in SHAPES else None
        if i is None:
            raise ValueError(f"unknown shape {which!r}")
        z = np.asarray(z, dtype=complex)
        if z.ndim != 1 or z.size < 3:
            raise core.CurveError("a shape needs at least 3 vertices")
        old = self._kf.keys[i].points
        if old.shape == z.shape and np.array_equal(old, z):
            return
        self.apply_key(i, self._kf.keys[i].with_points(z))

    def apply_key_points(self, i: int, z: np.ndarray) -> None:
        """:meth:`apply_shape` on key i. When key i is not in the current pair, the pair
        starting (or, for the last key, ending) at it becomes current first, so the
        panes show the key that changes (an undo goes back to where the edit was)."""
        z = np.asarray(z, dtype=complex)
        if z.ndim != 1 or z.size < 3:
            raise core.CurveError("a shape needs at least 3 vertices")
        if not 0 <= i < self._kf.count:
            raise ValueError(f"key {i} does not exist (there are {self._kf.count})")
        old = self._kf.keys[i].points
        if old.shape == z.shape and np.array_equal(old, z):
            return
        self.focus_key(i)
        self.apply_key(i, self._kf.keys[i].with_points(z))

    def focus_key(self, i: int) -> None:
        """Make key i part of the current pair (nothing changes if it already is)."""
        if i not in (self._index("start"), self._index("end")):
            self.set_current_key(i)

    def apply_key(self, i: int, key: Key) -> None:
        """Set key i (a compound shape allowed); one ``shape_changed`` per end of the
        current pair it is."""
        if key.same(self._kf.keys[i]):
            return
        self.apply_keyframes(self._kf.replace_key(i, key))

    def preview_shape(self, which: str, z: np.ndarray) -> None:
        """Show ``z`` live during a drag, outside the undo stack.

        The pane remembers the value at drag start, previews here, and at release
        pushes one command from that value to the final one (a cancelled drag
        previews the start value again and pushes nothing).
        """
        self.apply_shape(which, z)

    def begin_preview(self, which: str) -> None:
        """A drag of ``which`` starts: its moves will arrive through :meth:`preview_shape`."""
        if which not in SHAPES:
            raise ValueError(f"unknown shape {which!r}")
        if which not in self._previews:
            self._previews.add(which)
            self.preview_started.emit(which)

    def end_preview(self, which: str) -> None:
        """The drag of ``which`` is over (call it before pushing the drag's command)."""
        if which in self._previews:
            self._previews.discard(which)
            self.preview_ended.emit(which)

    def apply_settings(self, settings: MorphSettings) -> None:
        """Set the current segment's settings (a change of the matching settings, common
        N, resampling or alignment, is made to every segment: matching is done once along
        the chain)."""
        self.apply_segment_settings(self._pair, settings)

    def apply_segment_settings(self, i: int, settings: MorphSettings) -> None:
        """Set segment i's settings (its Q moves every later key by the difference)."""
        seg = self._kf.segments[i]
        if settings == seg.settings:
            return
        self.apply_keyframes(self._kf.replace_segment(i, replace(seg, settings=settings)))

    def set_current_key(self, i: int) -> None:
        """Make key i the one edited: the current pair is the segment starting at key i
        (ending there for the last key of an open animation). A view choice."""
        if not 0 <= i < self._kf.count:
            raise ValueError(f"key {i} does not exist (there are {self._kf.count})")
        active = "start" if i < self._kf.segment_count else "end"
        if i == self.current_key and active == self._active:
            return
        pair = pair_of(i, active, self._kf.count, self._kf.loop)
        assert pair is not None
        old_start, old_end, old_settings = self.shape("start"), self.shape("end"), self.settings
        pair_changed = pair != self._pair
        self._pair = pair
        if pair_changed:
            self._cache.pop("pair", None)
        if active != self._active:
            self._active = active
            self.active_changed.emit(active)
        for which, before in (("start", old_start), ("end", old_end)):
            if self.shape(which) is not before:
                self.shape_changed.emit(which)
        self.current_key_changed.emit(i)
        if self.settings != old_settings:
            self.settings_changed.emit()

    def set_active(self, which: str) -> None:
        """Choose the shape being edited (a view choice, not an undoable edit)."""
        if which not in SHAPES:
            raise ValueError(f"unknown shape {which!r}")
        if which != self._active:
            before = self.current_key
            self._active = which
            self.active_changed.emit(which)
            if self.current_key != before:
                self.current_key_changed.emit(self.current_key)

    def set_frame(self, q: int) -> None:
        """Show frame q (clamped to 0 … the last frame of the animation)."""
        q = int(min(max(int(q), 0), self.total_frames()))
        if q != self._frame:
            self._frame = q
            self.frame_changed.emit(q)

    def set_selected_k(self, k: int) -> None:
        """Select frequency k (wrapped into the active shape's range)."""
        n = self.n()
        ks = core.frequencies(n)
        k = int(k)
        lo, hi = int(ks.min()), int(ks.max())
        k = min(max(k, lo), hi)
        if k != self._selected_k:
            self._selected_k = k
            self.selected_k_changed.emit(k)

    def set_view(self, **fields: Any) -> None:
        """Change view fields (not an undoable edit); ``view_changed(name)`` once for each
        field that really changed. ``ValueError`` for an unknown field or a bad value."""
        self._replace_view(self._view.replace(**fields))

    def _replace_view(self, view: ViewState) -> None:
        old, self._view = self._view, view
        for name in old.changed_fields(view):
            self.view_changed.emit(name)

    def set_filter_preview(self, preview: tuple[str, int] | None) -> None:
        """Preview a filter (``("nu", ν)`` low-pass, ``("keep", n)`` largest n) or none."""
        if preview is not None:
            kind, value = preview
            if kind not in ("nu", "keep"):
                raise ValueError(f"unknown filter preview {kind!r}; choose nu or keep")
            preview = (str(kind), int(value))
        if preview != self._filter_preview:
            self._filter_preview = preview
            self.filter_preview_changed.emit()

    def set_path(self, path: str) -> None:
        if path != self._path:
            self._path = path
            self.path_changed.emit(path)

    def mark_key_reference(self, i: int) -> None:
        """Take key i's spectrum as what "restore" goes back to."""
        self._reference[i] = _frozen(core.descriptors(self._kf.keys[i].points))

    def apply_key_reference(self, i: int, descriptors: np.ndarray) -> None:
        """Set the spectrum "restore" goes back to for key i."""
        self._reference[i] = _frozen(descriptors)

    def mark_reference(self, which: str | None = None) -> None:
        """Take the current spectrum as what "restore" goes back to (on load/import)."""
        if which is None:
            self._reference = [_frozen(core.descriptors(k.points)) for k in self._kf.keys]
            return
        i = self._index(which)
        self._reference[i] = _frozen(core.descriptors(self._kf.keys[i].points))

    def apply_reference(self, which: str, descriptors: np.ndarray) -> None:
        """Set the spectrum "restore" goes back to; the import command's undo puts the
        previous reference back with this."""
        if which not in SHAPES:
            raise ValueError(f"unknown shape {which!r}")
        self._reference[self._index(which)] = _frozen(descriptors)

    # -- whole-document state (project files, autosave) -------------------------
    def state(self) -> DocumentState:
        """The whole document as one frozen value: what project files and autosave store."""
        return DocumentState(self._kf, self.current_key, self._active, self._frame,
                             self._selected_k, self._view.to_dict())

    def load_state(self, state: DocumentState | Mapping[str, Any], path: str = "") -> None:
        """Replace everything (New/Open/recovery); clears undo history.

        ``state`` must be valid (io.project validates files before calling this), so a
        bad file never reaches the open document. A mapping is the state dict of 0.2
        (:meth:`DocumentState.from_dict`).
        """
        state = DocumentState.from_dict(state)
        kf = state.keyframes
        active = state.active if state.active in SHAPES else "start"
        current = int(state.current_key)
        pair = pair_of(current, active, kf.count, kf.loop)
        if pair is None:
            active = "start" if active == "end" else "end"
            pair = pair_of(current, active, kf.count, kf.loop) or 0
        self._kf = kf
        self._pair = pair
        self._active = active
        self._chains.clear()
        self._generation += 1
        self._frame = int(min(max(int(state.frame), 0), kf.total_frames()))
        self._selected_k = int(state.selected_k)
        view = state.view
        old_view, had_preview = self._view, self._filter_preview is not None
        self._view = view if isinstance(view, ViewState) else ViewState.from_dict(dict(view))
        self._filter_preview = None  # transient: a replaced document previews nothing
        for which in sorted(self._previews):  # a drag under way is abandoned
            self.end_preview(which)
        self._cache.clear()
        self.mark_reference()
        self.undo_stack.clear()
        self.undo_stack.setClean()
        self.set_path(path)
        self.document_reset.emit()
        self.keys_changed.emit()
        self.shape_changed.emit("start")
        self.shape_changed.emit("end")
        self.settings_changed.emit()
        self.sequence_changed.emit()
        self.frame_changed.emit(self._frame)
        self.selected_k_changed.emit(self._selected_k)
        self.active_changed.emit(self._active)
        self.current_key_changed.emit(self.current_key)
        for name in old_view.changed_fields(self._view):  # every pane hears of the view
            self.view_changed.emit(name)
        if had_preview:
            self.filter_preview_changed.emit()
