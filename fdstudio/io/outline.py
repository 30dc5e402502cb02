"""What the SVG, image and glyph importers share: the outline value, the error base,
capped file reading and the last step to N vertices (docs/math.md §10-11).

Conventions of every importer:

- the y axis points up (the maths convention of the curve editor); SVG, images and Qt
  paths have y pointing down, so they are flipped, which keeps what the user sees —
  a shape drawn clockwise on screen in the source is clockwise in FD Studio;
- an outline keeps the direction it has in the source: ``Outline.orientation`` is +1
  for counter-clockwise (as seen), −1 for clockwise;
- the chosen outline is sampled densely, then resampled to N by arc length
  (``core.resample``) from its first vertex;
- by default it is then centred (its N vertices' mean, c(0), at 0) and scaled so its
  farthest vertex is at distance 1, the size of the preset shapes, so an icon measured in
  pixels and a scan measured in thousands of pixels morph at one scale.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fdstudio import core

from .points_common import InputError

__all__ = ["ShapeImportError", "Outline", "read_capped", "display_name", "one_line", "finish",
           "pick"]


class ShapeImportError(InputError):
    """Base of the importers' errors (SvgError, ImageError, GlyphError).

    A subclass of :class:`fdstudio.io.points.InputError` (so a ``ValueError``): the CLI
    and the GUI catch one type for every loader; the message is one line meant for the
    user and names the file."""


@dataclass(frozen=True)
class Outline:
    """One closed outline found in a source file (dense vertices, y up).

    ``label`` says where it came from ("path #logo, subpath 2", "component of 1 234 px").
    The compound readers also say which drawing element it belongs to (``element``,
    numbered from 0 in document order; -1 when unknown), whether that element is filled
    (``filled``; a stroke without fill is False) with which ``fill_rule`` (``"nonzero"``
    or ``"evenodd"``), and whether it is a hole (``hole``: known for images, where an
    inner boundary is one; None where the fill rule decides).
    """

    points: np.ndarray
    label: str = ""
    element: int = -1
    filled: bool = True
    fill_rule: str = "nonzero"
    hole: bool | None = None

    @property
    def area(self) -> float:
        """Signed area, positive counter-clockwise (as seen on screen)."""
        return float(core.signed_area(self.points))

    @property
    def orientation(self) -> int:
        """+1 counter-clockwise, −1 clockwise, 0 degenerate."""
        return core.orientation(self.points)

    @property
    def direction(self) -> str:
        return {1: "counter-clockwise", -1: "clockwise"}.get(self.orientation, "degenerate")


def one_line(text: object) -> str:
    """``text`` on one line (messages from parsers sometimes span several)."""
    return " ".join(str(text).split())


def display_name(source: str | os.PathLike | bytes | None, name: str | None = None) -> str:
    """How a source is named in messages: ``name`` if given, else the path as given (a
    part too long to read cut in its middle: :func:`fdstudio.io.reporting.shown_path`)."""
    from .reporting import shown_path

    if name:
        return shown_path(str(name))
    if isinstance(source, str | os.PathLike):
        return shown_path(str(source))
    return "<data>"


def read_capped(path: str | os.PathLike, cap: int, error: type[ShapeImportError],
                what: str) -> bytes:
    """The bytes of ``path``, refusing a missing, unreadable, special, empty or oversized
    file (through :func:`fdstudio.io.reading.read_file`: a FIFO or a device is refused
    before it is opened, so nothing blocks)."""
    from .reading import ReadError, read_file

    p = Path(path)
    try:
        return read_file(p, cap, allow_empty=False)
    except ReadError as exc:
        problem = exc.problem
        if exc.kind == "folder":
            problem = f"is a folder, not a{'n' if what[0] in 'aeiou' else ''} {what} file"
        elif exc.kind == "too-large":
            problem = f"{problem} for {what} files"
        raise error(f"{display_name(p)}: {problem}") from None


def pick(outlines: list[Outline], index: int | None, where: str,
         error: type[ShapeImportError], noun: str = "outline") -> Outline:
    """The outline at ``index`` (0-based), or the largest by area when None."""
    if not outlines:
        raise error(f"{where}: no closed {noun} found")
    if index is None:
        return max(outlines, key=lambda o: abs(o.area))
    if not isinstance(index, int | np.integer) or isinstance(index, bool):
        raise error(f"{where}: the {noun} index must be a whole number")
    if not 0 <= index < len(outlines):
        span = "#0" if len(outlines) == 1 else f"#0-#{len(outlines) - 1}"
        raise error(f"{where}: there is no {noun} #{index}; the file has {len(outlines)} "
                    f"({span})")
    return outlines[int(index)]


def finish(points: np.ndarray, n: int | None, where: str, error: type[ShapeImportError],
           normalize: bool = True) -> np.ndarray:
    """Clean, optionally normalise, and resample a dense outline to ``n`` vertices.

    Parameters
    ----------
    points : complex dense outline (y up).
    n : the vertex count; None keeps ``limits.DEFAULT_IMPORT_N``.
    where : the file name for messages.
    normalize : after resampling, centre on the mean vertex (c(0) = 0) and scale the
        farthest vertex to distance 1.

    Raises
    ------
    ``error`` (a ShapeImportError) with a one-line message naming ``where``.
    """
    from .limits import DEFAULT_IMPORT_N

    n = DEFAULT_IMPORT_N if n is None else n
    if isinstance(n, bool) or not isinstance(n, int | np.integer):
        raise error(f"{where}: N must be a whole number")
    try:
        z = core.resample(core.clean(points), int(n))
        if normalize:
            z = z - z.mean()  # c(0) = 0 at this N
            r = float(np.abs(z).max())
            if not np.isfinite(r) or r <= 0:
                raise core.CurveError("the outline has no extent")
            z = z / r
        z = core.clean(z)
    except core.CurveError as exc:
        raise error(f"{where}: {one_line(exc)}") from None
    if not np.all(np.isfinite(z)):
        raise error(f"{where}: the outline has coordinates that are not finite")
    return z
