"""Undoable edits of one shape's vertices, one class per curve-editor tool.

Each command is a :class:`~fdstudio.model.commands.SetShapeCommand` whose new value is
computed once, when it is built, from the value before (``old``, by default the
document's now). A drag previews through ``Document.preview_shape`` and passes the
value at drag start as ``old``, so undo goes back to where the drag began.

The small geometry helpers (:func:`moved`, :func:`similarity` …) are what the curve
editor previews with, so a preview and the command it ends in are the same numbers.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Iterable

import numpy as np

from fdstudio import core

from .commands import SetShapeCommand
from .document import Document, other
from .key_commands import KeyCommandError
from .keyframes import Key

__all__ = [
    "moved",
    "similarity",
    "inserted",
    "deleted",
    "with_start",
    "sketched",
    "aligned_to",
    "MoveVerticesCommand",
    "MoveShapeCommand",
    "RotateShapeCommand",
    "ScaleShapeCommand",
    "InsertVertexCommand",
    "DeleteVerticesCommand",
    "SketchShapeCommand",
    "ReverseDirectionCommand",
    "SetStartVertexCommand",
    "ResampleCommand",
    "AlignToOtherCommand",
    "PresetShapeCommand",
    "PRESET_LABELS",
    "ADDED_CONTOUR_POINTS",
    "with_contour",
    "contour_inserted",
    "contour_deleted",
    "contour_resampled",
    "contour_aligned",
    "with_added_contour",
    "circle_contour",
    "without_contour",
    "reversed_contour",
    "with_role",
]

#: The presets offered by File ▸ New shape and Shape ▸ Preset, with their menu labels.
PRESET_LABELS: dict[str, str] = {
    "circle": "Circle",
    "polygon:6": "Hexagon",
    "star:5": "Star",
    "heart": "Heart",
    "fig1a": "Fig. 1(a): c(2) = 1",
    "fig1b": "Fig. 1(b): c(2) = e^{jπ/3}",
    "fig1c": "Fig. 1(c): c(5) = 1",
    "fig1d": "Fig. 1(d): c(−13) = 1",
    "fig1e": "Fig. 1(e): five harmonics",
}


# -- geometry ------------------------------------------------------------------------
def _indices(indices: Iterable[int], n: int) -> np.ndarray:
    idx = np.unique(np.asarray(list(indices), dtype=np.int64))
    if idx.size and (idx[0] < 0 or idx[-1] >= n):
        raise core.CurveError(f"vertex index out of range 0 … {n - 1}")
    return idx


def moved(z: np.ndarray, indices: Iterable[int], delta: complex) -> np.ndarray:
    """``z`` with the vertices at ``indices`` moved by ``delta``."""
    out = np.array(z, dtype=complex)
    out[_indices(indices, out.size)] += complex(delta)
    return out


def similarity(z: np.ndarray, factor: complex = 1.0, offset: complex = 0.0,
               pivot: complex | None = None) -> np.ndarray:
    """``pivot + factor·(z − pivot) + offset``: move, rotate (|factor| = 1) or scale.

    ``pivot`` defaults to the centroid of the vertices, c(0).
    """
    z = np.asarray(z, dtype=complex)
    p = complex(np.mean(z)) if pivot is None else complex(pivot)
    return p + complex(factor) * (z - p) + complex(offset)


def inserted(z: np.ndarray, index: int, point: complex) -> np.ndarray:
    """``z`` with a new vertex ``point`` at position ``index`` (1 … N; N appends it
    on the closing edge, between the last vertex and the first)."""
    z = np.asarray(z, dtype=complex)
    if not 1 <= index <= z.size:
        raise core.CurveError(f"a vertex is inserted at 1 … {z.size}, not {index}")
    return np.insert(z, int(index), complex(point))


def deleted(z: np.ndarray, indices: Iterable[int]) -> np.ndarray:
    """``z`` without the vertices at ``indices``; refused below 3 vertices."""
    z = np.asarray(z, dtype=complex)
    idx = _indices(indices, z.size)
    left = z.size - idx.size
    if left < 3:
        raise core.CurveError(
            f"a closed curve needs at least 3 vertices: deleting {idx.size} of {z.size} "
            f"would leave {left}"
        )
    out = np.delete(z, idx)
    if np.unique(out).size < 3:
        raise core.CurveError("a closed curve needs at least 3 distinct vertices")
    return out


def with_start(z: np.ndarray, index: int) -> np.ndarray:
    """The same polygon counted from vertex ``index`` (same direction)."""
    z = np.asarray(z, dtype=complex)
    return np.roll(z, -(int(index) % z.size))


def sketched(stroke: Iterable[complex], n: int) -> np.ndarray:
    """A freehand stroke closed and resampled to ``n`` vertices by arc length (§10)."""
    z = core.clean(np.asarray(list(stroke), dtype=complex))
    return core.resample(z, n)


def aligned_to(z: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``z`` re-indexed to run the way ``reference`` runs and start where it best matches
    it (docs/math.md §11): the direction first (sign of the area), then the cyclic start shift
    by FFT cross-correlation (:func:`fdstudio.core.align`). ``reference`` is brought to
    ``z``'s vertex count by arc length for the comparison only; ``z``'s vertices keep
    their positions."""
    z = np.asarray(z, dtype=complex)
    ref = core.to_common_n(np.asarray(reference, dtype=complex), z.size, "arclength")
    oz, oref = core.orientation(z), core.orientation(ref)
    if oz and oref and oz != oref:
        z = core.reverse(z)
    alignment = core.align(ref, z, allow_reverse=not (oz and oref))
    return core.apply_alignment(z, alignment)


def _base(document: Document, which: str, old: np.ndarray | None) -> np.ndarray:
    return np.array(document.shape(which) if old is None else old, dtype=complex)


def _vertices(n: int) -> str:
    return "vertex" if n == 1 else f"{n} vertices"


# -- commands ------------------------------------------------------------------------
class MoveVerticesCommand(SetShapeCommand):
    """Move some vertices by one offset ("Move vertex", "Move 4 vertices")."""

    def __init__(self, document: Document, which: str, indices: Iterable[int],
                 delta: complex, old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        idx = _indices(indices, base.size)
        self.indices = idx
        self.delta = complex(delta)
        super().__init__(document, which, moved(base, idx, delta),
                         f"Move {_vertices(idx.size)}", old=base)


class MoveShapeCommand(SetShapeCommand):
    """Translate the whole shape ("Move shape")."""

    def __init__(self, document: Document, which: str, delta: complex,
                 old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        self.delta = complex(delta)
        super().__init__(document, which, base + self.delta, "Move shape", old=base)


class RotateShapeCommand(SetShapeCommand):
    """Rotate the whole shape about ``pivot`` (default its centroid) by ``degrees``
    counter-clockwise ("Rotate shape by 30°")."""

    def __init__(self, document: Document, which: str, degrees: float,
                 pivot: complex | None = None, old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        self.degrees = float(degrees)
        factor = cmath.exp(1j * math.radians(self.degrees))
        super().__init__(document, which, similarity(base, factor, pivot=pivot),
                         f"Rotate shape by {self.degrees:.3g}°", old=base)


class ScaleShapeCommand(SetShapeCommand):
    """Scale the whole shape about ``pivot`` (default its centroid) by ``factor`` > 0
    ("Scale shape by 1.5×")."""

    def __init__(self, document: Document, which: str, factor: float,
                 pivot: complex | None = None, old: np.ndarray | None = None) -> None:
        if not (math.isfinite(factor) and factor > 0):
            raise core.CurveError("the scale factor must be a positive number")
        base = _base(document, which, old)
        self.factor = float(factor)
        super().__init__(document, which, similarity(base, self.factor, pivot=pivot),
                         f"Scale shape by {self.factor:.3g}×", old=base)


class InsertVertexCommand(SetShapeCommand):
    """Insert a vertex at position ``index`` ("Insert vertex"), e.g. on the edge from
    vertex ``index − 1`` to vertex ``index``."""

    def __init__(self, document: Document, which: str, index: int, point: complex,
                 old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        self.index = int(index)
        super().__init__(document, which, inserted(base, index, point), "Insert vertex",
                         old=base)


class DeleteVerticesCommand(SetShapeCommand):
    """Delete vertices ("Delete vertex", "Delete 3 vertices"); building it raises
    :class:`fdstudio.core.CurveError` when fewer than 3 vertices would remain."""

    def __init__(self, document: Document, which: str, indices: Iterable[int],
                 old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        idx = _indices(indices, base.size)
        self.indices = idx
        super().__init__(document, which, deleted(base, idx),
                         f"Delete {_vertices(idx.size)}", old=base)


class SketchShapeCommand(SetShapeCommand):
    """Replace the shape by a freehand stroke, closed and resampled to ``n`` vertices
    by arc length ("Sketch shape"); raises CurveError for a degenerate stroke."""

    def __init__(self, document: Document, which: str, stroke: Iterable[complex],
                 n: int | None = None, old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        n = base.size if n is None else int(n)
        super().__init__(document, which, sketched(stroke, n), "Sketch shape", old=base)


class ReverseDirectionCommand(SetShapeCommand):
    """Run the shape the other way, keeping its start vertex ("Reverse direction")."""

    def __init__(self, document: Document, which: str, old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        super().__init__(document, which, core.reverse(base), "Reverse direction", old=base)


class SetStartVertexCommand(SetShapeCommand):
    """Count the shape from vertex ``index`` ("Set start vertex")."""

    def __init__(self, document: Document, which: str, index: int,
                 old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        self.index = int(index) % base.size
        super().__init__(document, which, with_start(base, self.index), "Set start vertex",
                         old=base)


class ResampleCommand(SetShapeCommand):
    """Bring the shape to ``n`` vertices by arc length or by inserting pseudo-vertices on
    the longest edges (docs/math.md §10) ("Resample to 128")."""

    def __init__(self, document: Document, which: str, n: int, method: str = "arclength",
                 old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        self.n = int(n)
        self.method = method
        if method == "arclength":
            new = core.resample(base, self.n)
            text = f"Resample to {self.n}"
        else:
            new = core.to_common_n(base, self.n, method)
            text = f"Resample to {self.n} (pseudo-vertices)"
            if self.n < base.size:
                text = f"Resample to {self.n}"
        super().__init__(document, which, new, text, old=base)


class AlignToOtherCommand(SetShapeCommand):
    """Re-index the shape to match the other one's direction and start vertex
    ("Align to end shape"); see :func:`aligned_to`."""

    def __init__(self, document: Document, which: str, old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        ref = document.shape(other(which))
        super().__init__(document, which, aligned_to(base, ref),
                         f"Align to {other(which)} shape", old=base)


class PresetShapeCommand(SetShapeCommand):
    """Replace the shape by a preset (``core.preset`` spec) at ``n`` vertices
    ("New star shape")."""

    def __init__(self, document: Document, which: str, spec: str, n: int | None = None,
                 old: np.ndarray | None = None) -> None:
        base = _base(document, which, old)
        self.spec = spec
        n = base.size if n is None else int(n)
        label = PRESET_LABELS.get(spec, spec).split(":")[0]
        super().__init__(document, which, core.preset(spec, n), f"New {label} shape",
                         old=base)


# -- contours of a key (issue 12 §3) ---------------------------------------------------
# Each helper builds a new :class:`~fdstudio.model.keyframes.Key` from a key and is pushed
# as one :class:`~fdstudio.model.key_commands.SetKeyCommand`. A compound key is kept in
# the normal form of :class:`fdstudio.core.Shape` (docs/math.md §14): outer contours run
# counter-clockwise, holes clockwise, so a contour handed in the wrong way round is
# reversed (keeping its vertex 0). A helper that cannot be done raises KeyCommandError
# with a message for the user.

#: Vertices of a contour added by "Add Contour" (the engine's per-contour minimum is 16).
ADDED_CONTOUR_POINTS = 32


def _key(contours: list[np.ndarray], holes: list[bool]) -> Key:
    try:
        return Key.from_contours(contours, holes)
    except core.CurveError as exc:
        raise KeyCommandError(str(exc)) from None


def _parts(key: Key, j: int) -> tuple[list[np.ndarray], list[bool]]:
    count = len(key.holes)
    if not 0 <= j < count:
        raise KeyCommandError(f"there is no contour {j + 1} (the shape has {count})")
    return [np.array(c) for c in key.contours()], list(key.holes)


def _curve(fn, *args):
    try:
        return fn(*args)
    except core.CurveError as exc:
        raise KeyCommandError(str(exc)) from None


def with_contour(key: Key, j: int, z: np.ndarray) -> Key:
    """``key`` with contour j's vertices replaced by ``z`` (its role kept; on a compound
    key ``z`` is oriented as the role says). A single-contour key stays as drawn."""
    parts, holes = _parts(key, j)
    parts[j] = _curve(core.clean, z)
    return _key(parts, holes)


def contour_inserted(key: Key, j: int, index: int, point: complex) -> Key:
    """A vertex ``point`` inserted into contour j at position ``index`` (1 … N_j; N_j
    is the closing edge), see :func:`inserted`."""
    parts, _ = _parts(key, j)
    return with_contour(key, j, _curve(inserted, parts[j], index, point))


def contour_deleted(key: Key, j: int, indices: Iterable[int]) -> Key:
    """Contour j without its vertices at ``indices`` (counted inside the contour);
    refused below 3 vertices (delete the contour instead)."""
    parts, _ = _parts(key, j)
    try:
        z = deleted(parts[j], indices)
    except core.CurveError as exc:
        what = f"contour {j + 1}: " if len(key.holes) > 1 else ""  # name it among several
        raise KeyCommandError(f"{what}{exc}") from None
    return with_contour(key, j, z)


def contour_resampled(key: Key, j: int, n: int, method: str = "arclength") -> Key:
    """Contour j brought to ``n`` vertices (arc length, or pseudo-vertices; docs/math.md §10)."""
    parts, _ = _parts(key, j)
    n = int(n)
    if n < 3:
        raise KeyCommandError(f"a contour needs at least 3 vertices, not {n}")
    if method == "arclength":
        z = _curve(core.resample, parts[j], n)
    else:
        z = _curve(core.to_common_n, parts[j], n, method)
    return with_contour(key, j, z)


def contour_aligned(key: Key, j: int, reference: np.ndarray) -> Key:
    """Contour j re-indexed to start where it best matches ``reference`` (its partner on
    the other shape), see :func:`aligned_to`; on a compound key its direction is its
    role's, so only the start vertex moves."""
    parts, _ = _parts(key, j)
    return with_contour(key, j, _curve(aligned_to, parts[j], reference))


def circle_contour(centre: complex, radius: float, n: int = ADDED_CONTOUR_POINTS) -> np.ndarray:
    """A counter-clockwise circle of ``n`` vertices starting on the right of ``centre``."""
    if not (np.isfinite(radius) and radius > 0 and np.isfinite(complex(centre))):
        raise KeyCommandError("a new contour needs a finite centre and a positive radius")
    t = 2 * np.pi * np.arange(int(n)) / int(n)
    return complex(centre) + float(radius) * np.exp(1j * t)


def with_added_contour(key: Key, z: np.ndarray, hole: bool = False) -> Key:
    """``key`` with a new contour ``z`` after the others (an outer unless ``hole``; a
    hole must lie inside an outer contour)."""
    parts, holes = [np.array(c) for c in key.contours()], list(key.holes)
    new = _key(parts + [np.asarray(z, dtype=complex)], holes + [False])
    return with_role(new, len(holes), True) if hole else new


def _descendants(key: Key, j: int) -> list[int]:
    parents = key.shape().parents() if len(key.holes) > 1 else (None,)
    out: list[int] = []
    todo = [j]
    while todo:
        p = todo.pop()
        kids = [i for i, q in enumerate(parents) if q == p]
        out += kids
        todo += kids
    return sorted(out)


def without_contour(key: Key, j: int) -> tuple[Key, list[int]]:
    """``key`` without contour j and the contours nested inside it (an outer's holes
    would otherwise be holes of nothing); returns the new key and the indices removed.
    Refused for the last contour and when only holes would be left."""
    parts, holes = _parts(key, j)
    gone = sorted({j, *_descendants(key, j)})
    if len(gone) == len(holes):
        raise KeyCommandError("a shape keeps at least one contour: this one cannot be "
                              "deleted (replace the shape instead)")
    keep = [i for i in range(len(holes)) if i not in gone]
    if all(holes[i] for i in keep):
        raise KeyCommandError("a shape needs at least one outer contour: deleting contour "
                              f"{j + 1} would leave only holes")
    return _key([parts[i] for i in keep], [holes[i] for i in keep]), gone


def with_role(key: Key, j: int, hole: bool) -> Key:
    """Contour j made a hole (``hole``) or an outer contour: its vertices reversed
    (vertex 0 kept) so it runs clockwise as a hole, counter-clockwise as an outer.

    A hole must lie inside an outer contour (the innermost contour around it is an outer)
    and must not hold other contours; an outer must not be the shape's last one.
    """
    parts, holes = _parts(key, j)
    hole = bool(hole)
    if holes[j] == hole:
        raise KeyCommandError(f"contour {j + 1} is already {'a hole' if hole else 'an outer'}")
    if hole:
        parents = key.shape().parents() if len(holes) > 1 else (None,)
        p = parents[j]
        if p is None or holes[p]:
            where = ("it lies inside no other contour" if p is None
                     else f"contour {p + 1}, around it, is a hole itself")
            raise KeyCommandError(f"contour {j + 1} cannot be a hole: a hole must lie inside "
                                  f"an outer contour, and {where}")
        inner = _descendants(key, j)
        if inner:
            names = ", ".join(str(i + 1) for i in inner)
            raise KeyCommandError(f"contour {j + 1} cannot be a hole: it holds contour "
                                  f"{names} (delete them or move them out first)")
    holes[j] = hole
    return _key(parts, holes)


def reversed_contour(key: Key, j: int) -> Key:
    """Run contour j the other way, keeping its vertex 0.

    A key whose direction is free (:attr:`Key.free_direction`: one outer contour, kept as
    drawn) is reversed as drawn (as :class:`ReverseDirectionCommand`). Otherwise a
    contour's direction is its role — counter-clockwise fills,
    clockwise cuts a hole (non-zero winding, docs/math.md §14) — so reversing contour j turns
    an outer into a hole and a hole into an outer, with :func:`with_role`'s checks.
    """
    parts, holes = _parts(key, j)
    if key.free_direction:
        return Key.single(core.reverse(parts[0]))
    return with_role(key, j, not holes[j])
