"""The curve editor's edits: each user action becomes one command on ``undo_stack``.

A mixin of :class:`fdstudio.ui.curve.editor.CurveEditor`, as
:class:`~fdstudio.ui.curve.actions.EditorActions` is:
its methods read the editor's state — ``document``, ``which``, the vertex ``selection``,
the selected ``contour`` and its ``contour_range()``, the view's ``snap()`` and
``view_box`` — and change the document only by pushing commands, then set the selection
and say what was done on ``status_message``. The vertex edits act on the selected contour
— a single outline is contour 1 of 1 — and are pushed by :meth:`CurveEdits._push_contour`:
the vertices of the key when the contour is all of them, else one whole-key step
(:class:`~fdstudio.model.key_commands.SetKeyCommand`). The texts name the contour when the
key has several ("Resample contour 2 to 40"), and the shape when it has one ("Resample to
128").
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from PySide6.QtCore import QPointF
from PySide6.QtGui import QUndoCommand

from fdstudio import core
from fdstudio.model import SetShapeCommand, SwapShapesCommand
from fdstudio.model import curve_commands as cc
from fdstudio.model.document import other
from fdstudio.model.key_commands import KeyCommandError, SetKeyCommand
from fdstudio.model.keyframes import Key

from ..theme import HIT_RADIUS_PX
from .dialogs import ResampleDialog
from .hit_tests import nearest_contour_edge, nearest_vertex, to_pixels

if TYPE_CHECKING:
    from .host import EditorHost as _Host  # the editor's members, for mypy (see host.py)
else:
    _Host = object

__all__ = ["CurveEdits", "ON_VERTEX_PX"]

#: A double-click this near a vertex (pixels) is on it, not on the edge beside it.
ON_VERTEX_PX = HIT_RADIUS_PX / 2


class CurveEdits(_Host):
    """The edits of the curve editor (mixed into it; every method pushes at most one
    command, or one whole-key step)."""

    # -- a double-click on an edge inserts a vertex -----------------------------------
    def double_click(self, pos: QPointF) -> bool:
        """Insert a vertex on the edge under ``pos`` (ViewBox pixels); True if handled."""
        if self.tool not in ("vertex", "select"):
            return False
        if self._on_a_vertex(pos):
            self.status_message.emit(
                "Double-click an edge beside a vertex, not the vertex, to insert one")
            return True
        return self._insert_in_contour(pos)

    def _on_a_vertex(self, pos: QPointF) -> bool:
        """Whether a double-click at ``pos`` is on a vertex rather than on an edge.

        "On" is its marker (half the hit radius), and only where its edges are long enough
        on screen to aim beside it: where vertices lie a few pixels apart (the B's 282 at
        the default zoom, 3 px) every point of an edge is that near a vertex, and a
        double-click inserts on the nearest edge as drawn."""
        z = np.asarray(self.document.shape())
        t = self.view_box.childTransform()
        v = nearest_vertex(z, t, pos, ON_VERTEX_PX)
        if v is None:
            return False
        offsets, _ = self.layout()
        j = self.contour_of(v)
        lo, hi = int(offsets[j]), int(offsets[j + 1])
        n = hi - lo
        ends = z[[lo + (v - lo - 1) % n, v, lo + (v - lo + 1) % n]]
        px, py = to_pixels(ends, t)
        edges = np.hypot(np.diff(px), np.diff(py))
        return bool(edges.min() >= 2 * ON_VERTEX_PX + 2)

    def _insert_in_contour(self, pos: QPointF) -> bool:
        """A vertex on the nearest contour's edge (that contour becomes the selected one)."""
        z = np.asarray(self.document.shape())
        offsets, _ = self.layout()
        hit = nearest_contour_edge(z, offsets, self.view_box.childTransform(), pos,
                                   HIT_RADIUS_PX)
        if hit is None:
            return False
        j, i, t = hit
        c = z[offsets[j]:offsets[j + 1]]
        point = self.snap(complex(c[i] + t * (c[(i + 1) % c.size] - c[i])))
        if self._push_contour(j, cc.inserted(c, i + 1, point), "Insert vertex"):
            self.set_contour(j)
            offsets = self.layout()[0]
            self.set_selection([offsets[j] + i + 1])
            label = self._contour_label(j)
            self.status_message.emit(  # the hover's "Vertex 58 of 282" is out of date
                f"Vertex inserted: {i + 2} of {offsets[j + 1] - offsets[j]}"
                f"{f' of {label}' if label else ''} — Ctrl+Z removes it")
        return True

    # -- pushing ----------------------------------------------------------------------
    def _push(self, build: Callable[[], QUndoCommand]) -> bool:
        try:
            cmd = build()
        except (core.CurveError, KeyCommandError) as exc:
            self.status_message.emit(f"Not done: {exc}")
            return False
        self.document.undo_stack.push(cmd)
        return True

    def _push_key(self, build: Callable[[Key], Key], text: str) -> bool:
        """Push the key being edited, rebuilt by ``build``, as one whole-key step."""
        doc = self.document
        i = doc.key_index(self.which)
        return self._push(lambda: SetKeyCommand(doc, i, build(doc.key(i)), text))

    def _push_contour(self, j: int, z: np.ndarray, text: str) -> bool:
        """Push contour j of the key being edited replaced by ``z`` (one undo step).

        A contour that is all of the key's vertices (a single outline) is the key's
        vertices: pushed as they are (:class:`~fdstudio.model.SetShapeCommand`, the key
        kept as drawn, as every per-shape command of the model does). Any other contour
        goes through :func:`~fdstudio.model.curve_commands.with_contour` (its role's
        direction; the layout follows its vertex count) as one whole-key step."""
        offsets, _ = self.layout()
        if (int(offsets[j]), int(offsets[j + 1])) == (0, int(offsets[-1])):
            return self._push(lambda: SetShapeCommand(self.document, self.which, z, text))
        return self._push_key(lambda key: cc.with_contour(key, j, z), text)

    def _contour_label(self, j: int | None = None) -> str | None:
        """"contour 3" when the key has several contours; None when contour j is the
        whole shape (the texts then speak of the shape, as they always did)."""
        return self._contour_name(j) if self.contour_count() > 1 else None

    # -- the selected vertices, the start vertex, N, the alignment --------------------
    def delete_selected(self) -> bool:
        """Delete the selected vertices; refused (with a message) below 3 vertices."""
        if self.selection.size == 0:
            self.status_message.emit("Select vertices to delete first")
            return False
        sel = self.selection.copy()
        j = self.contour
        lo, hi = self.contour_range()
        if self.contour_count() > 1 and hi - lo - sel.size < 3:
            # another contour is left, so Delete Contour is the way to remove this one
            self.status_message.emit(
                f"Not done: {self._contour_name()} needs at least 3 vertices: deleting "
                f"{sel.size} of {hi - lo} would leave {hi - lo - sel.size} (Delete "
                "Contour removes it whole)")
            return False
        z = np.asarray(self.document.shape())[lo:hi]
        try:
            new = cc.deleted(z, sel - lo)
        except core.CurveError as exc:
            self.status_message.emit(f"Not done: {exc}")
            return False
        text = f"Delete {'vertex' if sel.size == 1 else f'{sel.size} vertices'}"
        if self._push_contour(j, new, text):
            self.clear_selection()
            return True
        return False

    def reverse_direction(self) -> bool:
        """Run the selected contour the other way (a single outline: the shape), see
        :meth:`reverse_contour`."""
        return self.reverse_contour()

    def set_start_vertex(self, index: int | None = None) -> bool:
        """Make ``index`` (default: the one selected vertex) the start vertex."""
        if index is None:
            if self.selection.size != 1:
                self.status_message.emit("Select exactly one vertex to make it the start")
                return False
            index = int(self.selection[0])
        return self._contour_start(int(index) % self.document.n())

    def _contour_start(self, index: int) -> bool:
        """The contour holding ``index`` starts there (its vertices rolled inside its own
        range: the layout and direction are kept)."""
        j = self.contour_of(index)
        offsets, _ = self.layout()
        lo, hi = int(offsets[j]), int(offsets[j + 1])
        if index == lo:
            return False
        z = np.array(self.document.shape(), dtype=complex)
        z[lo:hi] = np.roll(z[lo:hi], lo - index)
        text = (f"Contour {j + 1} starts at vertex {index - lo}" if self._contour_label(j)
                else "Set start vertex")
        ok = self._push(lambda: SetShapeCommand(self.document, self.which, z, text))
        if ok:
            self.set_contour(j)
            self.set_selection([lo])
        return ok

    def resample(self, n: int | None = None, method: str | None = None) -> bool:
        """Resample to ``n`` vertices by ``method``; asks for both when ``n`` is None."""
        lo, hi = self.contour_range()
        now = hi - lo
        label = self._contour_label()
        if n is None:
            subject = f"{(label or 'the shape').capitalize()} has"
            answer = ResampleDialog.ask(self, now,
                                        method or self.document.settings.resample_method,
                                        subject=subject)
            if answer is None:
                return False
            n, method = answer
        method = method or "arclength"
        what = label or "the shape"
        if n == now:
            self.status_message.emit(f"Not done: {what} has {n} vertices already")
            return False
        j, z = self.contour, np.asarray(self.document.shape())[lo:hi]
        try:  # (N ≥ 3 is checked there: "N must be at least 3")
            new = (core.resample(z, n) if method == "arclength"
                   else core.to_common_n(z, n, method))
        except core.CurveError as exc:
            self.status_message.emit(f"Not done: {exc}")
            return False
        if label:
            text = f"Resample {label} to {n}"
        else:  # the shape's own text (ResampleCommand's)
            pseudo = method != "arclength" and n >= now
            text = f"Resample to {n}" + (" (pseudo-vertices)" if pseudo else "")
        ok = self._push_contour(j, new, text)
        if ok:
            self.clear_selection()
            self.status_message.emit(f"{what[:1].upper()}{what[1:]} resampled to {n} "
                                     f"vertices (it had {now}) — Ctrl+Z undoes it")
        return ok

    def align_to_other(self) -> bool:
        """Align the selected contour to its partner on the other shape (the contour the
        animation pairs it with; a single outline's partner is the other outline): its
        start vertex moves, and its direction is its role's (a single outline's: the
        partner's)."""
        doc = self.document
        j = self.contour
        key = doc.key(doc.key_index(self.which))
        theirs = doc.key(doc.key_index(other(self.which)))
        try:  # the pairs the animation uses (the crossing check included)
            pairs = doc.key_chain().chain.pair(doc.current_segment).pairs
        except (core.CurveError, ValueError) as exc:
            self.status_message.emit(f"Not done: {exc}")
            return False
        mine, their = (0, 1) if self.which == "start" else (1, 0)
        partner = next((p[their] for p in pairs if p[mine] == j), None)
        if partner is None:
            self.status_message.emit(
                f"Not done: {self._contour_name()} has no partner on the {other(self.which)} "
                f"shape (it {'shrinks to' if self.which == 'start' else 'grows from'} a "
                "point), so there is nothing to align it to")
            return False
        ref = np.array(theirs.contours()[partner])
        mine_z = np.array(key.contours()[j])
        new = cc.contour_aligned(key, j, ref).contours()[j]
        label = self._contour_label(j)
        partner_name = (f"contour {partner + 1} of the {other(self.which)} shape"
                        if len(theirs.holes) > 1 else f"the {other(self.which)} shape")
        if new.shape == mine_z.shape and np.array_equal(new, mine_z):
            self.status_message.emit(
                f"{(label or 'the shape').capitalize()} already starts where it best "
                f"matches its partner, {partner_name}")
            return False
        text = (f"Align {label} to {partner_name}" if label
                else f"Align to {other(self.which)} shape")
        ok = self._push_contour(j, new, text)
        if ok:
            self.clear_selection()
            self.status_message.emit(f"{text}: it now starts where it best "
                                     "matches its partner — Ctrl+Z undoes it")
        return ok

    # -- contours ---------------------------------------------------------------------
    def add_contour(self) -> bool:
        """Add a contour: a circle of :data:`~fdstudio.model.curve_commands.ADDED_CONTOUR_POINTS`
        vertices at the centre of the view, an eighth of the view across, as an outer.
        It becomes the selected contour with every vertex selected, so a drag moves it."""
        (x0, x1), (y0, y1) = self.view_box.viewRange()
        middle = complex((x0 + x1) / 2, (y0 + y1) / 2)
        radius = min(x1 - x0, y1 - y0) / 16
        centre = self.snap(self._clear_place(middle, radius))
        j = self.contour_count()
        if not self._push_key(lambda key: cc.with_added_contour(
                key, cc.circle_contour(centre, radius)), "Add contour"):
            return False
        self.set_contour(j)
        self.select_all()
        where = ("at the centre of the view" if abs(centre - middle) < radius / 4 else
                 "near the centre of the view, clear of the other outlines")
        self.status_message.emit(
            f"Contour {j + 1} added, a circle {where}: drag one of its selected vertices "
            "to move it; Make Hole cuts it out of the contour around it")
        return True

    def _clear_place(self, middle: complex, radius: float) -> complex:
        """The point nearest ``middle``, on a grid of about a radius, where a circle of
        ``radius`` keeps half a radius from every outline of the key and stays in view;
        ``middle`` itself when none is (second review: on the B the circle landed on the
        crossbar and the animation crossed itself from frame 0)."""
        z = np.asarray(self.document.shape())
        offsets, _ = self.layout()
        a = z
        b = np.concatenate([np.roll(z[lo:hi], -1)
                            for lo, hi in zip(offsets[:-1], offsets[1:], strict=True)])
        ab = b - a
        len2 = np.maximum(np.abs(ab) ** 2, 1e-300)
        (x0, x1), (y0, y1) = self.view_box.viewRange()

        def clearance(p: complex) -> float:
            t = np.clip(((p - a) * np.conj(ab)).real / len2, 0.0, 1.0)
            return float(np.min(np.abs(a + t * ab - p)))

        step = 1.25 * radius
        grid = [middle + step * complex(i, k) for i in range(-8, 9) for k in range(-8, 9)]
        grid.sort(key=lambda p: abs(p - middle))
        for p in grid:
            inside = (x0 + 1.2 * radius < p.real < x1 - 1.2 * radius
                      and y0 + 1.2 * radius < p.imag < y1 - 1.2 * radius)
            if inside and clearance(p) >= 1.5 * radius:
                return p
        return middle

    def delete_contour(self) -> bool:
        """Delete the selected contour and the contours inside it (refused for the last)."""
        j = self.contour
        try:
            new, gone = cc.without_contour(self.document.key(self.document.key_index()), j)
        except KeyCommandError as exc:
            self.status_message.emit(f"Not done: {exc}")
            return False
        inner = len(gone) - 1
        text = f"Delete contour {j + 1}" + (
            f" and the {inner} inside it" if inner > 1 else
            " and the one inside it" if inner else "")
        if not self._push_key(lambda _key: new, text):
            return False
        self.clear_selection()
        self.shapes[self.which].set_contour(min(j, self.contour_count() - 1))
        self.set_selection([])
        self._update_actions()
        self._emit_contour()
        self.status_message.emit(f"{text} — Ctrl+Z brings it back; now on "
                                 f"{self._contour_name()}")
        return True

    def reverse_contour(self) -> bool:
        """Run the selected contour the other way (vertex 0 kept), by the model's
        :func:`~fdstudio.model.curve_commands.reversed_contour`: a single outline is kept
        as drawn, so it just runs the other way ("Reverse direction"); among several
        contours direction is role — counter-clockwise fills, clockwise is a hole — so an
        outer becomes a hole (it must lie inside an outer) and a hole an outer."""
        j = self.contour
        label = self._contour_label(j)
        becomes = "an outer" if self.contour_is_hole() else "a hole"
        lo, hi = self.contour_range()
        sel = self.selection.copy()
        text = f"Reverse contour {j + 1} (now {becomes})" if label else "Reverse direction"
        if not self._push_key(lambda key: cc.reversed_contour(key, j), text):
            return False
        n = hi - lo
        self.set_selection(lo + (n - (sel - lo)) % n)
        if label:
            self.status_message.emit(f"Contour {j + 1} runs the other way: it is now {becomes}")
        return True

    def set_contour_hole(self, hole: bool) -> bool:
        """Make the selected contour a hole (``hole``) or an outer contour."""
        j = self.contour
        what = "a hole" if hole else "an outer"
        lo, hi = self.contour_range()
        sel = self.selection.copy()
        if not self._push_key(lambda key: cc.with_role(key, j, hole),
                              f"Make contour {j + 1} {what}"):
            return False
        n = hi - lo  # reversed, vertex 0 kept
        self.set_selection(lo + (n - (sel - lo)) % n)
        self.status_message.emit(
            f"Contour {j + 1} is now {what} (it runs "
            f"{'clockwise' if hole else 'counter-clockwise'})")
        return True

    def make_hole(self) -> bool:
        return self.set_contour_hole(True)

    def make_outer(self) -> bool:
        return self.set_contour_hole(False)

    # -- the whole shape --------------------------------------------------------------
    def swap_shapes(self) -> None:
        self.document.undo_stack.push(SwapShapesCommand(self.document))

    def apply_preset(self, spec: str) -> bool:
        n = self.document.n()
        if spec.startswith("fig1") and n < 27:
            n = 64  # the Fig. 1 spectra use c(−13)
        # a new shape is one contour, the key whole (the preset's N vertices as the new
        # vertices of a key of several contours would be cut at the old contours'
        # lengths: a circle became three arcs, two "holes")
        label = cc.PRESET_LABELS.get(spec, spec).split(":")[0]
        ok = self._push_key(lambda _key: Key.single(core.preset(spec, n)), f"New {label} shape")
        if ok:
            self.clear_selection()
            self.fit()
        return ok
