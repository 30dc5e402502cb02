"""SVG outlines: every closed outline of a file, the largest by default (issue 6).

Why svgelements (and not svgpathtools or our own parser): it is pure Python (no
compiled part to package), it implements the whole path grammar — M, L, H, V, C, S, Q,
T, A and Z, absolute and relative, arcs included — and the basic shapes (rect with
rounded corners, circle, ellipse, polygon, polyline, line), it applies every transform
(nested groups, ``viewBox``, units, ``<use>``) and CSS ``display: none``, and it gives
vectorised ``npoint`` sampling of each segment. svgpathtools parses paths well but
leaves transforms and shapes to the caller.

Safety. svgelements parses with ``xml.etree.ElementTree.iterparse``, which expands
internal entities. Before svgelements sees a byte we therefore (1) refuse any file with
a document type declaration — the carrier of entity-expansion bombs ("billion laughs")
and of external entities (``<!ENTITY x SYSTEM "file:///etc/passwd">``) — checking both
the raw bytes and, with an expat parser of our own, whatever encoding the file declares;
and (2) count the elements the tree becomes once every ``<use>`` is inlined, refusing
reference cycles, "use bombs" and deep nesting (caps in :mod:`fdstudio.io.limits`).
This is what defusedxml would do for us, in thirty lines, so no new dependency.

Coordinates. SVG's y axis points down; outlines are returned with y up (y is negated)
so shapes appear upright in the curve editor, and the direction seen on screen is kept:
a path drawn clockwise in an SVG viewer is clockwise here (``Outline.orientation``).

Outlines are the closed subpaths of every shape element, in document order, numbered
from 0 (``file.svg#2`` on the CLI). A subpath is closed when it ends with ``Z`` or
returns to its first point; a filled element's open subpath (a path without ``Z``, an
open polyline) is closed implicitly, as SVG fills it. Open subpaths of elements without
fill (strokes) and zero-area outlines are skipped; a file with none closed is an error.

Compound import (:func:`read_svg_shape`, issue 12): every filled element of the drawing
with all its subpaths, each element filled by its own ``fill-rule`` (``evenodd``: holes
by nesting depth; ``nonzero``: by winding, see :meth:`fdstudio.core.Shape.from_contours`),
the elements together making one :class:`~fdstudio.core.Shape`. ``file.svg#INDEX`` keeps
element INDEX only (elements are numbered from 0, in document order, among those with a
closed outline). Elements without fill (strokes) are skipped with a note.
"""

from __future__ import annotations

import io
import os
import re
import threading
import time
import xml.etree.ElementTree as ET
import xml.parsers.expat
from dataclasses import replace
from typing import NoReturn

import numpy as np

from . import limits
from .outline import Outline, ShapeImportError, display_name, finish, one_line, pick, read_capped

__all__ = ["SvgError", "ImportCancelled", "read_svg_outlines", "load_svg", "check_xml_safe",
           "svg_contours", "read_svg_shape"]


class SvgError(ShapeImportError):
    """An SVG file that cannot be imported; one line, naming the file."""


class ImportCancelled(SvgError):
    """The user cancelled the import (``cancel`` was set)."""


_DTD_RE = re.compile(rb"<!\s*(doctype|entity)", re.IGNORECASE)
_XLINK_HREF = "{http://www.w3.org/1999/xlink}href"
_SVG_NS = "http://www.w3.org/2000/svg"
_SVG_ROOT = "{" + _SVG_NS + "}svg"


class _Refused(Exception):
    pass


def _refuse(*_args: object) -> NoReturn:
    raise _Refused("dtd")


def check_xml_safe(data: bytes, where: str) -> None:
    """Refuse DTDs, entity declarations and external entities in ``data``.

    Raises
    ------
    SvgError naming ``where``.
    """
    message = (f"{where}: refused: the file declares a DTD or entities (<!DOCTYPE>/<!ENTITY>), "
               "which SVG import does not allow (entity-expansion and external-entity attacks)")
    if _DTD_RE.search(data[:1_000_000]) or _DTD_RE.search(data):
        raise SvgError(message)
    parser = xml.parsers.expat.ParserCreate()
    parser.StartDoctypeDeclHandler = _refuse
    parser.EntityDeclHandler = _refuse
    parser.ExternalEntityRefHandler = _refuse
    parser.SetParamEntityParsing(xml.parsers.expat.XML_PARAM_ENTITY_PARSING_NEVER)
    try:
        parser.Parse(data, True)
    except _Refused:
        raise SvgError(message) from None
    except xml.parsers.expat.ExpatError as exc:
        raise SvgError(f"{where}: not a well-formed XML file ({one_line(exc)})") from None
    except (ValueError, UnicodeError, LookupError) as exc:  # unknown encodings
        raise SvgError(f"{where}: cannot decode the file ({one_line(exc)})") from None


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def _check_structure(root: ET.Element, where: str) -> int:
    """Count the elements after ``<use>`` expansion; refuse cycles, bombs, depth and more
    shapes than outlines are offered. Returns the shape count after expansion."""
    if _local(root.tag) != "svg":
        raise SvgError(f"{where}: not an SVG file (the root element is <{_local(root.tag)}>)")
    if root.tag not in ("svg", _SVG_ROOT):
        ns = str(root.tag)[1:].partition("}")[0]
        raise SvgError(f"{where}: not an SVG file (the root element is in the namespace "
                       f"{ns[:60]!r}, not {_SVG_NS!r})")
    by_id: dict[str, ET.Element] = {}
    for el in root.iter():
        i = el.get("id")
        if i is not None:
            by_id.setdefault(i, el)
    memo: dict[int, tuple[int, int]] = {}
    active: set[int] = set()
    cap = limits.MAX_SVG_ELEMENTS
    shape_cap = limits.MAX_SVG_OUTLINES

    def size(el: ET.Element, depth: int) -> tuple[int, int]:
        """(elements, shape elements) under ``el`` once every <use> is inlined."""
        if depth > limits.MAX_SVG_DEPTH:
            raise SvgError(f"{where}: elements are nested too deeply (more than "
                           f"{limits.MAX_SVG_DEPTH} levels, <use> included)")
        key = id(el)
        if key in memo:
            return memo[key]
        if key in active:
            raise SvgError(f"{where}: a <use> element refers to itself (a reference cycle)")
        active.add(key)
        total, shapes = 1, int(_local(el.tag) in _SHAPES)
        for child in el:
            t, n = size(child, depth + 1)
            total += t
            shapes += n
            if total > cap:
                break
        if _local(el.tag) == "use":
            href = el.get("href") or el.get(_XLINK_HREF) or ""
            target = by_id.get(href[1:]) if href.startswith("#") else None
            if target is not None:
                t, n = size(target, depth + 1)
                total += t
                shapes += n
        active.discard(key)
        if total > cap:
            raise SvgError(f"{where}: too many elements once <use> references are expanded "
                           f"(more than {cap:,})")
        if shapes > shape_cap:
            # svgelements would build every one (49,000 <use>d circles: 1 GB, 10 s)
            raise SvgError(f"{where}: too many shapes (more than {shape_cap:,}, <use> "
                           "references expanded)")
        memo[key] = (total, shapes)
        return total, shapes

    return size(root, 0)[1]


_NUMBER_RE = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")
_DRAW_RE = re.compile(r"[ZzLlHhVvCcSsQqTtAa]")
_MOVE_RE = re.compile(r"[Mm]")
_TRANSFORMS = ("transform", "gradientTransform", "patternTransform")
#: a CSS ``transform:`` declaration's value (svgelements parses it like the attribute)
_CSS_TRANSFORM_RE = re.compile(r"transform\s*:([^;}]*)", re.IGNORECASE)
_SHAPES = ("path", "rect", "circle", "ellipse", "line", "polyline", "polygon")


def _count(pattern: re.Pattern[str], text: str) -> int:
    return sum(1 for _ in pattern.finditer(text))


def _check_costs(root: ET.Element, where: str) -> int:
    """Refuse what would make svgelements slow, before it sees the file; return the
    number of subpaths beyond each path's first (for the dense-sampling share).

    Counted on the raw attribute text (linear regular expressions): transform lengths,
    CSS size, and path segments — a lower bound per ``d``: each drawing command is at
    least one segment, and implicit repeats need at least one number each (an arc, the
    longest, seven)."""
    css = 0
    transforms = 0
    segments = 0
    outlines = 0
    cap = limits.MAX_SVG_SEGMENTS
    one = limits.MAX_SVG_TRANSFORM_CHARS

    def css_transforms(text: str, what: str) -> int:
        total = 0
        for m in _CSS_TRANSFORM_RE.finditer(text):
            size = len(m.group(1))
            if size > one:
                raise SvgError(f"{where}: a CSS transform in {what} is too long ({size:,} "
                               f"characters; the limit is {one:,})")
            total += size
        return total

    for el in root.iter():
        tag = _local(el.tag)
        if tag == "style":
            text = "".join(el.itertext())
            css += len(text)
            if css > limits.MAX_SVG_CSS_CHARS:
                break
            transforms += css_transforms(text, "<style>")
        for name in _TRANSFORMS:
            value = el.get(name)
            if value is not None:
                if len(value) > one:
                    raise SvgError(f"{where}: a {name} attribute is too long ({len(value):,} "
                                   f"characters; the limit is {one:,})")
                transforms += len(value)
        style = el.get("style")
        if style is not None:
            css_attr = len(style)
            if css_attr > limits.MAX_SVG_CSS_CHARS:
                raise SvgError(f"{where}: a style attribute is too long ({css_attr:,} "
                               f"characters; the limit is {limits.MAX_SVG_CSS_CHARS:,})")
            transforms += css_transforms(style, "a style attribute")
        if transforms > limits.MAX_SVG_TRANSFORM_TOTAL:
            raise SvgError(f"{where}: too much transform text (more than "
                           f"{limits.MAX_SVG_TRANSFORM_TOTAL:,} characters in all)")
        d = el.get("d") if tag == "path" else None
        if d:
            draws = _count(_DRAW_RE, d)
            if draws <= cap:  # the number count only matters when the letters are few
                draws = max(draws, _count(_NUMBER_RE, d) // 7)
            segments += draws
            outlines += max(_count(_MOVE_RE, d) - 1, 0)  # subpaths beyond the first
            if segments > cap:
                raise SvgError(f"{where}: too many path segments (more than {cap:,})")
    if css > limits.MAX_SVG_CSS_CHARS:
        raise SvgError(f"{where}: the <style> CSS is too large ({css:,} characters; the "
                       f"limit is {limits.MAX_SVG_CSS_CHARS:,})")
    return outlines


def _normalise_points(root: ET.Element, where: str) -> bool:
    """Rewrite polygon/polyline ``points`` as plain "x,y" pairs; True if any was found.

    svgelements reads ``points`` with a regular expression that backtracks cubically on
    a long run of digits (800 digits: 10 s), so a small file could hang the import. Our
    number pattern is linear; the pairs it finds are what SVG's grammar gives (an odd
    last number is dropped, as the specification says).
    """
    found = False
    total = 0
    for el in root.iter():
        if _local(el.tag) in ("polygon", "polyline") and "points" in el.attrib:
            nums = _NUMBER_RE.findall(el.attrib["points"])
            total += len(nums) // 2
            if total > limits.MAX_SVG_SEGMENTS:
                raise SvgError(f"{where}: too many path segments (more than "
                               f"{limits.MAX_SVG_SEGMENTS:,})")
            pairs = [f"{nums[i]},{nums[i + 1]}" for i in range(0, len(nums) - 1, 2)]
            el.set("points", " ".join(pairs))
            found = True
    return found


def _parse(data: bytes, where: str):
    import svgelements as se

    check_xml_safe(data, where)
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise SvgError(f"{where}: not a well-formed XML file ({one_line(exc)})") from None
    shapes = _check_structure(root, where) + _check_costs(root, where)
    if _normalise_points(root, where):
        data = ET.tostring(root, encoding="utf-8")
    try:
        svg = se.SVG.parse(io.BytesIO(data), reify=True)
    except RecursionError:
        raise SvgError(f"{where}: elements are nested too deeply") from None
    except Exception as exc:  # svgelements raises many types on odd attribute values
        raise SvgError(f"{where}: cannot read the SVG ({type(exc).__name__}: "
                       f"{one_line(exc)[:200]})") from None
    if not isinstance(svg, se.SVG):
        raise SvgError(f"{where}: not an SVG file (no <svg> root element)")
    return svg, shapes


def _subpaths(segments):
    """Split a segment list at Move segments: lists of (non-Move) segments with the
    subpath's first point."""
    import svgelements as se

    current: list = []
    first = None
    for seg in segments:
        if isinstance(seg, se.Move):
            if current:
                yield first, current
            current = []
            first = seg.end
            continue
        if first is None:
            first = seg.start
        current.append(seg)
        if isinstance(seg, se.Close):
            yield first, current
            current = []
            first = seg.end  # a segment after Z starts from the subpath's first point
    if current:
        yield first, current


def _pt(p) -> complex:
    return complex(float(p[0]), float(p[1]))


def _sample(first, segs, dense: int) -> tuple[np.ndarray, bool]:
    """Dense vertices (y down, as in the file) of one subpath, and whether it is closed."""
    import svgelements as se

    est = []
    for seg in segs:
        if isinstance(seg, se.Linear) or seg.start is None:
            est.append(abs(_pt(seg.end) - _pt(seg.start)) if seg.start is not None else 0.0)
        else:
            p = np.asarray(seg.npoint(np.linspace(0.0, 1.0, 17)), dtype=float)
            est.append(float(np.abs(np.diff(p[:, 0] + 1j * p[:, 1])).sum()))
    total = sum(e for e in est if np.isfinite(e))
    parts = [np.array([_pt(first)])]
    for seg, length in zip(segs, est, strict=True):
        if isinstance(seg, se.Linear) or seg.start is None:
            parts.append(np.array([_pt(seg.end)]))
            continue
        k = 8
        if total > 0 and np.isfinite(length):
            k = int(min(max(np.ceil(dense * length / total), 8), dense))
        p = np.asarray(seg.npoint(np.linspace(0.0, 1.0, k + 1)[1:]), dtype=float)
        parts.append(p[:, 0] + 1j * p[:, 1])
    z = np.concatenate(parts)
    closed = isinstance(segs[-1], se.Close)
    if not closed and z.size > 2:
        scale = float(np.abs(z - z[0]).max())
        closed = abs(z[-1] - z[0]) <= 1e-9 * max(scale, 1e-300)
    return z, closed


def _label(el, number: int, count: int) -> str:
    name = type(el).__name__.lower()
    name = {"simpleline": "line"}.get(name, name)
    ident = getattr(el, "id", None)
    text = f"{name} #{ident}" if ident else name
    return f"{text}, subpath {number + 1}" if count > 1 else text


def _three_distinct(z: np.ndarray) -> bool:
    """At least three distinct vertices, in linear time (np.unique sorts: half the cost
    of a file of many small shapes)."""
    others = z[z != z[0]]
    return others.size > 0 and bool(np.any(others != others[0]))


def _dense_share(shapes: int) -> int:
    """Dense samples per outline when the file may hold ``shapes`` outlines."""
    share = limits.SVG_DENSE_TOTAL // max(shapes, 1)
    return int(min(max(share, limits.SVG_MIN_DENSE_SAMPLES), limits.SVG_DENSE_SAMPLES))


def _fill_of(el) -> tuple[bool, str]:
    """(filled, fill rule) of a shape element as svgelements computed them (CSS,
    presentation attributes and inheritance applied): ``fill="none"`` is not filled; a
    colour, a gradient or a pattern is."""
    fill = getattr(el, "fill", None)
    filled = fill is not None and getattr(fill, "value", None) is not None
    values = getattr(el, "values", None) or {}
    rule = str(values.get("fill-rule", "nonzero") or "nonzero").strip().lower()
    return filled, ("evenodd" if rule == "evenodd" else "nonzero")


def _outlines_of(svg, where: str, shapes: int = 1, deadline: float | None = None,
                 cancel: threading.Event | None = None) -> tuple[list[Outline], int]:
    """The outlines of every shape element, and the count of open subpaths left out.

    A subpath is kept when it is closed (``Z``, or back at its first point) or when its
    element is filled: SVG fills an open subpath as if it were closed, so it is closed
    implicitly (Material Design Icons' ``octagon.svg`` ends without ``Z``). An open subpath
    of an element without fill (a stroke) is left out and counted.
    """
    import svgelements as se

    outlines: list[Outline] = []
    open_count = 0
    n_segments = 0
    element = 0
    dense = _dense_share(shapes)
    budget = limits.SVG_TIME_BUDGET_S
    for el in svg.elements():
        if cancel is not None and cancel.is_set():
            raise ImportCancelled(f"{where}: the import was cancelled")
        if deadline is not None and time.thread_time() > deadline:
            raise SvgError(f"{where}: the import takes too long (more than {budget:g} s); "
                           "simplify the drawing or keep fewer shapes")
        if not isinstance(el, se.Shape):
            continue
        try:
            path = se.Path(el)
            path.reify()
            segs = list(path.segments(transformed=True))
        except Exception as exc:
            raise SvgError(f"{where}: cannot read a <{type(el).__name__.lower()}> "
                           f"({one_line(exc)[:200]})") from None
        n_segments += len(segs)
        if n_segments > limits.MAX_SVG_SEGMENTS:
            raise SvgError(f"{where}: too many path segments (more than "
                           f"{limits.MAX_SVG_SEGMENTS:,})")
        filled, rule = _fill_of(el)
        subs = list(_subpaths(segs))
        found = False
        for number, (first, sub) in enumerate(subs):
            if first is None or not sub:
                continue
            try:
                with np.errstate(all="ignore"):
                    z, closed = _sample(first, sub, dense)
            except Exception as exc:
                raise SvgError(f"{where}: cannot sample a path ({one_line(exc)[:200]})") from None
            if not closed and not filled:
                open_count += 1
                continue
            if not np.all(np.isfinite(z)):
                raise SvgError(f"{where}: a path has coordinates that are not finite")
            if np.abs(z).max() > limits.MAX_COORDINATE:
                raise SvgError(f"{where}: coordinates too large (beyond ±"
                               f"{limits.MAX_COORDINATE:.0e} after transforms)")
            z = np.conj(z)  # y down (SVG) -> y up, keeping the direction seen on screen
            o = Outline(z, _label(el, number, len(subs)), element, filled, rule)
            if not _three_distinct(z) or o.orientation == 0:
                continue
            outlines.append(o)
            found = True
            if len(outlines) > limits.MAX_SVG_OUTLINES:
                raise SvgError(f"{where}: too many closed outlines (more than "
                               f"{limits.MAX_SVG_OUTLINES:,})")
        element += found  # elements are numbered among those with an outline
    return outlines, open_count


def read_svg_outlines(source: str | os.PathLike | bytes, name: str | None = None,
                      cancel: threading.Event | None = None) -> list[Outline]:
    """Every closed outline of an SVG file, in document order (dense vertices, y up).

    Parameters
    ----------
    source : a path, or the file's bytes.
    name : how to name the file in messages (default: the path).
    cancel : set from another thread to stop the import between shapes (the GUI runs
        it off its thread with a Cancel button); raises :class:`ImportCancelled`.

    Raises
    ------
    SvgError (a ValueError) with one line naming the file: unreadable, too large, not
    XML, DTD/entities, use bombs, too costly (transforms, CSS, segments, time), nothing
    closed …
    """
    return _read_outlines(source, name, cancel)[0]


def _read_outlines(source: str | os.PathLike | bytes, name: str | None,
                   cancel: threading.Event | None) -> tuple[list[Outline], int]:
    where = display_name(source, name)
    if isinstance(source, bytes | bytearray | memoryview):
        data = bytes(source)
        if len(data) > limits.MAX_SVG_BYTES:
            raise SvgError(f"{where}: file too large ({len(data):,} bytes; the limit for SVG "
                           f"files is {limits.MAX_SVG_BYTES:,})")
        if not data:
            raise SvgError(f"{where}: the file is empty")
    else:
        data = read_capped(source, limits.MAX_SVG_BYTES, SvgError, "SVG")
    deadline = time.thread_time() + limits.SVG_TIME_BUDGET_S
    svg, shapes = _parse(data, where)
    outlines, open_count = _outlines_of(svg, where, shapes, deadline, cancel)
    if not outlines:
        if open_count:
            raise SvgError(f"{where}: no closed outline: {open_count} path(s) are open strokes (no "
                           "fill, no Z and not returning to their start)")
        raise SvgError(f"{where}: no closed outline found (no path, rect, circle, ellipse, "
                       "polygon or closed polyline with an area)")
    return [replace(o, label=f"#{i}: {o.label}") for i, o in enumerate(outlines)], open_count


def load_svg(source: str | os.PathLike | bytes, n: int | None = None,
             index: int | None = None, normalize: bool = True,
             name: str | None = None) -> np.ndarray:
    """One outline of an SVG file as N vertices equally spaced by arc length.

    Parameters
    ----------
    source : a path or the file's bytes.
    n : the vertex count (default ``limits.DEFAULT_IMPORT_N``).
    index : which closed outline (0-based, document order); None: the largest by area.
    normalize : centre and scale to unit size (see :mod:`fdstudio.io.outline`).
    name : how to name the file in messages.

    Returns
    -------
    complex array (n,), y up, in the direction seen in the file.
    """
    where = display_name(source, name)
    outline = pick(read_svg_outlines(source, name), index, where, SvgError)
    return finish(outline.points, n, where, SvgError, normalize)


def svg_contours(outlines: list[Outline], index: int | None, where: str,
                 notes: list[str] | None = None, open_strokes: int = 0
                 ) -> tuple[list[np.ndarray], list[bool]]:
    """The filled contours of a drawing's outlines, each element by its own fill rule.

    Parameters
    ----------
    outlines : from :func:`read_svg_outlines` (they say their element, fill and rule).
    index : keep element ``index`` only (0-based); None: every filled element.
    where : the file's name, for messages.
    notes : a list the skipped elements are described in (one line each), if given.
    open_strokes : how many open subpaths without fill were left out (noted).

    Returns
    -------
    (contours, holes): complex arrays (y up, source units) and which are holes; outer
    contours counter-clockwise, holes clockwise. Overlapping elements add up under the
    non-zero rule, so together they fill the union of what each element fills.

    Raises
    ------
    SvgError when there is no such element, or no element bounds a filled area.
    """
    from fdstudio.core import CurveError, Shape

    elements: dict[int, list[Outline]] = {}
    for o in outlines:
        elements.setdefault(o.element, []).append(o)
    order = sorted(elements)
    if index is not None:
        if not 0 <= index < len(order):
            span = "#0" if len(order) == 1 else f"#0-#{len(order) - 1}"
            raise SvgError(f"{where}: there is no element #{index}; the drawing has "
                           f"{len(order)} ({span})")
        chosen = [order[index]]
    else:
        chosen = [e for e in order if any(o.filled for o in elements[e])]
        strokes = [e for e in order if e not in chosen]
        if not chosen:
            chosen = strokes  # line art only: its closed outlines are the drawing
            if notes is not None and strokes:
                notes.append(f"{where}: no element is filled; the {len(strokes)} closed "
                             "stroke outline(s) are used as filled shapes")
        elif notes is not None:
            for e in strokes:
                label = elements[e][0].label.partition(": ")[2] or elements[e][0].label
                notes.append(f"{where}: element #{order.index(e)} ({label.partition(',')[0]}) "
                             "is a stroke without fill; skipped")
    if notes is not None and open_strokes and index is None:
        notes.append(f"{where}: {open_strokes} open stroke(s) without fill skipped")
    contours: list[np.ndarray] = []
    holes: list[bool] = []
    for e in chosen:
        group = elements[e]
        try:
            part = Shape.from_contours([o.points for o in group], group[0].fill_rule)
        except CurveError as exc:
            if notes is not None:
                notes.append(f"{where}: element #{order.index(e)} skipped ({exc})")
            continue
        contours.extend(part.contours)
        holes.extend(part.holes)
    if not contours or all(holes):
        raise SvgError(f"{where}: no element bounds a filled area")
    return contours, holes


def read_svg_shape(source: str | os.PathLike | bytes, index: int | None = None,
                   name: str | None = None, notes: list[str] | None = None,
                   cancel: threading.Event | None = None
                   ) -> tuple[list[np.ndarray], list[bool]]:
    """Every filled contour of an SVG drawing with its holes, in the file's own units.

    See :func:`svg_contours` (``index``, ``notes``) and :func:`read_svg_outlines`
    (``source``, ``name``, ``cancel``, and every cap and refusal, which apply unchanged).
    The contours are dense (each curved subpath sampled finely) with y up; bring them to
    a vertex budget and normalise them with :func:`fdstudio.io.shapes.load_compound`.
    """
    where = display_name(source, name)
    outlines, open_strokes = _read_outlines(source, name, cancel)
    return svg_contours(outlines, index, where, notes, open_strokes)
