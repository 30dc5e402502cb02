"""The one shared state of the studio: two shapes, the settings, the frame, the selection.

Panes observe its past-tense signals and change it only through commands pushed on
``document.undo_stack``; drags preview through :meth:`Document.preview_shape` and push
one command at release (STYLE.md).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QUndoStack

from fdstudio import core
from fdstudio.core import MorphSettings

from .view_state import ViewState

__all__ = ["SHAPES", "Document", "other"]

SHAPES = ("start", "end")


def other(which: str) -> str:
    """The other shape's name."""
    return "end" if which == "start" else "start"


def _frozen(z: np.ndarray) -> np.ndarray:
    a = np.array(z, dtype=complex, copy=True)
    a.setflags(write=False)
    return a


class Document(QObject):
    """Start and end shapes, interpolation settings, current frame and selected k.

    Signals (emitted only when a value really changed):

    - ``shape_changed(which)`` — a shape's vertices changed (edit, preview, undo).
    - ``active_changed(which)`` — the shape being edited switched.
    - ``settings_changed()`` — the interpolation settings changed.
    - ``sequence_changed()`` — the in-between frames are stale (after a shape or
      settings change); read them again with :meth:`sequence`.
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

    def __init__(
        self,
        start: np.ndarray | None = None,
        end: np.ndarray | None = None,
        settings: MorphSettings | None = None,
        parent: QObject | None = None,
    ) -> None:
        super().__init__(parent)
        self.undo_stack = QUndoStack(self)
        self._shapes: dict[str, np.ndarray] = {}
        self._reference: dict[str, np.ndarray] = {}
        self._cache: dict[Any, Any] = {}
        self._active = "start"
        self._settings = settings or MorphSettings()
        self._frame = 0
        self._selected_k = 2
        self._view = ViewState()
        self._filter_preview: tuple[str, int] | None = None
        self._path = ""
        self._previews: set[str] = set()
        z0 = core.preset("star:5") if start is None else core.clean(start)
        z1 = core.preset("heart") if end is None else core.clean(end)
        self._shapes = {"start": _frozen(z0), "end": _frozen(z1)}
        self._reference = {w: _frozen(core.descriptors(z)) for w, z in self._shapes.items()}

    # -- reading ----------------------------------------------------------------
    def shape(self, which: str | None = None) -> np.ndarray:
        """The vertices of ``which`` (default: the active shape), read-only."""
        return self._shapes[which or self._active]

    def n(self, which: str | None = None) -> int:
        return int(self.shape(which).size)

    @property
    def active(self) -> str:
        return self._active

    @property
    def settings(self) -> MorphSettings:
        return self._settings

    @property
    def frame(self) -> int:
        return self._frame

    @property
    def selected_k(self) -> int:
        return self._selected_k

    @property
    def path(self) -> str:
        return self._path

    @property
    def previewing(self) -> bool:
        """Whether a drag is under way (between ``begin_preview`` and ``end_preview``)."""
        return bool(self._previews)

    @property
    def view(self) -> ViewState:
        """The view choices saved with the project (grid, ghost, onion, compare …)."""
        return self._view

    @property
    def filter_preview(self) -> tuple[str, int] | None:
        """The filter previewed now, ``("nu", ν)`` or ``("keep", n)``, or None. Transient:
        never saved, cleared when the document is replaced."""
        return self._filter_preview

    def descriptors(self, which: str | None = None) -> np.ndarray:
        """c = fft(z)/N of ``which`` (cached, read-only)."""
        which = which or self._active
        key = ("c", which)
        if key not in self._cache:
            self._cache[key] = _frozen(core.descriptors(self._shapes[which]))
        return self._cache[key]

    def reference_descriptors(self, which: str | None = None) -> np.ndarray:
        """The spectrum of ``which`` as it was loaded (what "restore" goes back to)."""
        return self._reference[which or self._active]

    def matched_pair(self) -> tuple[np.ndarray, np.ndarray]:
        """Both shapes at one N, one direction and matched start vertices (§10-11)."""
        if "pair" not in self._cache:
            s = self._settings
            a, b = core.match_pair(
                self._shapes["start"], self._shapes["end"], n=s.common_n,
                method=s.resample_method, align_start=s.align, match_orientation=s.align,
            )
            self._cache["pair"] = (_frozen(a), _frozen(b))
        return self._cache["pair"]

    def sequence(self) -> np.ndarray:
        """All Q + 1 frames under the current settings (cached until a change)."""
        if "seq" not in self._cache:
            a, b = self.matched_pair()
            s = self._settings
            z = core.interpolate(a, b, s.frames, s.mode, **s.interpolation_options())
            self._cache["seq"] = _frozen(z)
        return self._cache["seq"]

    def cached_sequence(self) -> np.ndarray | None:
        """The frames if :meth:`sequence` would return them without computing, else None."""
        return self._cache.get("seq")

    def offer_sequence(self, pair: tuple[np.ndarray, np.ndarray], settings: MorphSettings,
                       frames: np.ndarray) -> bool:
        """Cache frames computed elsewhere (the timeline's worker thread) for ``pair`` and
        ``settings``; kept only if both are still the current ones. Returns whether kept.

        The array is taken over, not copied (a 1000 × 4096 copy can stall the GUI thread
        for a good part of a second): it is made read-only here and must not be changed.
        """
        if "seq" in self._cache or settings != self._settings:
            return False
        if self._cache.get("pair") is not pair:
            return False
        z = np.asarray(frames, dtype=complex)
        z.setflags(write=False)
        self._cache["seq"] = z
        return True

    def distance_between_shapes(self) -> float:
        """D = d(c0, cQ) of the matched pair (k ≠ 0)."""
        a, b = self.matched_pair()
        return float(core.distance(core.descriptors(a), core.descriptors(b)))

    # -- changing (commands and previews call these) ----------------------------
    def _invalidate(self, which: str | None) -> None:
        if which is not None:
            self._cache.pop(("c", which), None)
        self._cache.pop("pair", None)
        self._cache.pop("seq", None)

    def apply_shape(self, which: str, z: np.ndarray) -> None:
        """Set a shape's vertices. Commands call this; panes push commands instead."""
        if which not in SHAPES:
            raise ValueError(f"unknown shape {which!r}")
        z = np.asarray(z, dtype=complex)
        if z.ndim != 1 or z.size < 3:
            raise core.CurveError("a shape needs at least 3 vertices")
        old = self._shapes[which]
        if old.shape == z.shape and np.array_equal(old, z):
            return
        self._shapes[which] = _frozen(z)
        self._invalidate(which)
        self.shape_changed.emit(which)
        self.sequence_changed.emit()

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
        if settings == self._settings:
            return
        pair_keys = ("common_n", "resample_method", "align")
        pair_changed = any(getattr(settings, k) != getattr(self._settings, k) for k in pair_keys)
        self._settings = settings
        if pair_changed:
            self._cache.pop("pair", None)
        self._cache.pop("seq", None)
        if self._frame > settings.frames:
            self._frame = settings.frames
            self.frame_changed.emit(self._frame)
        self.settings_changed.emit()
        self.sequence_changed.emit()

    def set_active(self, which: str) -> None:
        """Choose the shape being edited (a view choice, not an undoable edit)."""
        if which not in SHAPES:
            raise ValueError(f"unknown shape {which!r}")
        if which != self._active:
            self._active = which
            self.active_changed.emit(which)

    def set_frame(self, q: int) -> None:
        """Show frame q (clamped to 0 … Q)."""
        q = int(min(max(int(q), 0), self._settings.frames))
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

    def mark_reference(self, which: str | None = None) -> None:
        """Take the current spectrum as what "restore" goes back to (on load/import)."""
        for w in SHAPES if which is None else (which,):
            self._reference[w] = _frozen(core.descriptors(self._shapes[w]))

    def apply_reference(self, which: str, descriptors: np.ndarray) -> None:
        """Set the spectrum "restore" goes back to; the import command's undo puts the
        previous reference back with this."""
        if which not in SHAPES:
            raise ValueError(f"unknown shape {which!r}")
        self._reference[which] = _frozen(descriptors)

    # -- whole-document state (project files, autosave) -------------------------
    def state(self) -> dict[str, Any]:
        """A plain snapshot: arrays, settings and view; what project files store."""
        return {
            "start": np.array(self._shapes["start"]),
            "end": np.array(self._shapes["end"]),
            "active": self._active,
            "settings": self._settings,
            "frame": self._frame,
            "selected_k": self._selected_k,
            "view": self._view.to_dict(),
        }

    def load_state(self, state: dict[str, Any], path: str = "") -> None:
        """Replace everything (New/Open/recovery); clears undo history.

        ``state`` must be valid (io.project validates files before calling this), so a
        bad file never reaches the open document.
        """
        start = core.clean(state["start"])
        end = core.clean(state["end"])
        settings = state.get("settings") or MorphSettings()
        if not isinstance(settings, MorphSettings):
            settings = MorphSettings.from_dict(settings)
        self._shapes = {"start": _frozen(start), "end": _frozen(end)}
        self._settings = settings
        self._active = state.get("active", "start") if state.get("active") in SHAPES else "start"
        self._frame = int(min(max(int(state.get("frame", 0)), 0), settings.frames))
        self._selected_k = int(state.get("selected_k", 2))
        view = state.get("view")
        old_view, had_preview = self._view, self._filter_preview is not None
        self._view = view if isinstance(view, ViewState) else ViewState.from_dict(view or {})
        self._filter_preview = None  # transient: a replaced document previews nothing
        for which in sorted(self._previews):  # a drag under way is abandoned
            self.end_preview(which)
        self._cache.clear()
        self.mark_reference()
        self.undo_stack.clear()
        self.undo_stack.setClean()
        self.set_path(path)
        self.document_reset.emit()
        self.shape_changed.emit("start")
        self.shape_changed.emit("end")
        self.settings_changed.emit()
        self.sequence_changed.emit()
        self.frame_changed.emit(self._frame)
        self.selected_k_changed.emit(self._selected_k)
        self.active_changed.emit(self._active)
        for name in old_view.changed_fields(self._view):  # every pane hears of the view
            self.view_changed.emit(name)
        if had_preview:
            self.filter_preview_changed.emit()
