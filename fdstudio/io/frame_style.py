"""How a frame is drawn and where, without Qt: style, view, mapping, colours, SVG text.

:class:`Style` (size, margin, colours, fill rule), :class:`View` and :func:`fit_view`
(the data box shown), :class:`Mapping` (data → pixels, y up), :class:`FrameGeometry`
(a style and a view: a frame's pixel coordinates), :func:`parse_colour`, and the SVG
text of a frame (:func:`svg_frame` and its parts). The vector writers (SVG sequence and
contact sheet, animated SVG, Lottie) need nothing else, so they work where PySide6 is
not installed; :mod:`fdstudio.io.frame_render` adds the drawing with QPainter (PNG, GIF,
MP4, PDF, sprites) and re-exports everything here under its old names.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from .colours import named_colour

__all__ = [
    "RGBA",
    "MITER_LIMIT",
    "Style",
    "View",
    "parse_colour",
    "colour_hex",
    "fit_view",
    "export_view",
    "ROUNDING",
    "Mapping",
    "FrameGeometry",
    "svg_path_data",
    "svg_style_attrs",
    "svg_open",
    "svg_shape_data",
    "contour_bounds",
    "svg_frame",
]

RGBA = tuple[int, int, int, int]

#: Stroke miter limit (in stroke widths), SVG's default: sharper corners are bevelled.
MITER_LIMIT = 4.0

_NAMED_NONE = ("none", "transparent", "")


def parse_colour(value: str | Sequence[int] | None) -> RGBA | None:
    """A colour as (r, g, b, a) 0-255, or None for "none"/"transparent".

    Accepts ``#rgb``, ``#rrggbb``, ``#rrggbbaa`` (CSS order: alpha last), SVG colour
    names (``steelblue``) and (r, g, b[, a]) tuples.

    Raises
    ------
    ValueError with a message for the user.
    """
    if value is None:
        return None
    if not isinstance(value, str):
        v = tuple(int(c) for c in value)
        if len(v) not in (3, 4) or any(not 0 <= c <= 255 for c in v):
            raise ValueError(f"a colour needs 3 or 4 values 0-255, got {value!r}")
        return v + (255,) if len(v) == 3 else v  # type: ignore[return-value]
    text = value.strip().lower()
    if text in _NAMED_NONE:
        return None
    if text.startswith("#"):
        h = text[1:]
        if len(h) in (3, 4):
            h = "".join(c * 2 for c in h)
        if len(h) in (6, 8) and all(c in "0123456789abcdef" for c in h):
            r, g, b = (int(h[i : i + 2], 16) for i in (0, 2, 4))
            a = int(h[6:8], 16) if len(h) == 8 else 255
            return (r, g, b, a)
        raise ValueError(f"bad colour {value!r}: use #rgb, #rrggbb or #rrggbbaa")
    rgb = named_colour(text)
    if rgb is None:
        raise ValueError(f"unknown colour {value!r}")
    return rgb


def colour_hex(rgba: RGBA) -> str:
    """``#rrggbb`` of a colour (alpha dropped: SVG takes it as an opacity)."""
    return "#{:02x}{:02x}{:02x}".format(*rgba[:3])



@dataclass(frozen=True)
class Style:
    """How a frame is drawn. Colours are strings (see :func:`parse_colour`) or None.

    ``margin`` is in pixels on every side; ``background`` None is transparent;
    ``fill_rule`` "nonzero" or "evenodd" decides how self-crossing frames are filled.
    """

    width: int = 800
    height: int = 800
    margin: float = 24.0
    stroke_width: float = 2.0
    stroke: str | None = "#1b1b1b"
    fill: str | None = None
    background: str | None = "#ffffff"
    fill_rule: str = "nonzero"
    antialias: bool = True

    def __post_init__(self) -> None:
        if not (isinstance(self.width, int) and isinstance(self.height, int)):
            raise ValueError("width and height must be whole numbers of pixels")
        if not (1 <= self.width <= 16384 and 1 <= self.height <= 16384):
            raise ValueError("width and height must be between 1 and 16384 pixels")
        if self.margin < 0 or 2 * self.margin >= min(self.width, self.height):
            raise ValueError("the margin must be >= 0 and leave room for the drawing")
        if self.stroke_width < 0:
            raise ValueError("the stroke width must be >= 0")
        if self.fill_rule not in ("nonzero", "evenodd"):
            raise ValueError("the fill rule must be nonzero or evenodd")
        for name in ("stroke", "fill", "background"):
            parse_colour(getattr(self, name))

    def rgba(self, name: str) -> RGBA | None:
        return parse_colour(getattr(self, name))

    def resized(self, width: int, height: int, margin: float | None = None) -> Style:
        return replace(self, width=width, height=height,
                       margin=self.margin if margin is None else margin)


#: Below this fraction of the animation's largest extent (or of its coordinates'
#: magnitude) a frame's size is rounding noise: a frame that small (a circle half way to
#: itself turned 180°, 1e-16 across) is drawn as the point it is, never magnified to fill
#: the image. Every format maps frames through :class:`FrameGeometry`, so this is the one
#: place the rule lives.
ROUNDING = 1e-9


@dataclass(frozen=True)
class View:
    """A data-space box (y up) shown in every frame, so nothing jumps.

    ``floor`` (data units): a frame (or contour) smaller than this on both sides is
    rounding noise, drawn as the point it is (see :class:`Mapping`); by default
    :data:`ROUNDING` of the box's largest extent or of its coordinates' magnitude,
    whichever is larger. ``each`` True: the box is the whole animation's, and each frame
    is fitted on its own (``fixed_view=false``), its box never under that floor.
    """

    x0: float
    y0: float
    x1: float
    y1: float
    each: bool = False
    floor: float = -1.0  # -1: computed from the box

    def __post_init__(self) -> None:
        if self.floor < 0:
            object.__setattr__(self, "floor", ROUNDING * max(
                self.x1 - self.x0, self.y1 - self.y0, abs(self.x0), abs(self.x1),
                abs(self.y0), abs(self.y1)))


def fit_view(frames: np.ndarray, within: View | None = None, each: bool = False) -> View:
    """The bounding box of all frames (or one frame), never of zero size.

    A side thinner than :data:`ROUNDING` of the box's extent, or than its
    :attr:`View.floor` (the larger of the box's own and ``within``'s, the animation's
    box), is widened by the box's extent (at least that floor): a line gets a square
    view, and a frame whose size is rounding noise a box in which it is a point.
    ``each`` marks the view as the animation's, each frame fitted on its own.
    """
    z = np.asarray(frames, dtype=complex)
    x0, x1 = float(z.real.min()), float(z.real.max())
    y0, y1 = float(z.imag.min()), float(z.imag.max())
    floor = View(x0, y0, x1, y1).floor
    if within is not None:
        floor = max(floor, within.floor)
    span = max(x1 - x0, y1 - y0, floor) or 1e-12  # 1e-12: a single point at 0
    thin = max(ROUNDING * span, floor)
    if x1 - x0 < thin:
        x0, x1 = x0 - span / 2, x1 + span / 2
    if y1 - y0 < thin:
        y0, y1 = y0 - span / 2, y1 + span / 2
    return View(x0, y0, x1, y1, each, floor)


def export_view(frames: np.ndarray, shown: np.ndarray, fixed: bool) -> View:
    """The view of an export of ``shown`` (some of an animation's ``frames``): their
    bounding box (``fixed``), or each frame fitted on its own (``fixed`` False) — in
    both, never a box under rounding of the whole animation's (:data:`ROUNDING`), so a
    collapsed frame stays a point, also when it is the only one exported."""
    whole = fit_view(frames)
    return fit_view(shown, within=whole) if fixed else replace(whole, each=True)


@dataclass(frozen=True)
class Mapping:
    """Data → pixel: ``px = ox + s·x``, ``py = oy − s·y`` (equal scale, centred, y up).

    ``floor`` (data units, 0: none): vertices whose bounding box is smaller on both sides
    are rounding noise of a point (a collapsed frame) and map to that point, the centre
    of their box — drawn as nothing, never as a tangle of sub-pixel mitres.
    """

    scale: float
    ox: float
    oy: float
    floor: float = 0.0

    @classmethod
    def fit(cls, view: View, left: float, top: float, width: float, height: float,
            margin: float) -> Mapping:
        w = max(width - 2 * margin, 1e-9)
        h = max(height - 2 * margin, 1e-9)
        s = min(w / (view.x1 - view.x0), h / (view.y1 - view.y0))
        cx, cy = (view.x0 + view.x1) / 2, (view.y0 + view.y1) / 2
        return cls(s, left + width / 2 - s * cx, top + height / 2 + s * cy, view.floor)

    def points(self, z: np.ndarray) -> np.ndarray:
        """(N, 2) float pixel coordinates of complex vertices."""
        z = np.asarray(z, dtype=complex)
        out = np.empty((z.size, 2))
        if self.floor > 0 and z.size and _collapsed(z, self.floor):
            x0, x1 = z.real.min(), z.real.max()
            y0, y1 = z.imag.min(), z.imag.max()
            out[:, 0] = self.ox + self.scale * (x0 + x1) / 2
            out[:, 1] = self.oy - self.scale * (y0 + y1) / 2
            return out
        np.multiply(z.real, self.scale, out=out[:, 0])
        out[:, 0] += self.ox
        np.multiply(z.imag, -self.scale, out=out[:, 1])
        out[:, 1] += self.oy
        return out


def _collapsed(z: np.ndarray, floor: float) -> bool:
    """True when the vertices' bounding box is under ``floor`` on both sides."""
    return bool(np.ptp(z.real) < floor and np.ptp(z.imag) < floor)


class FrameGeometry:
    """Where a frame goes, without drawing it: one :class:`Style`, one fixed :class:`View`.

    What the SVG, animated-SVG and Lottie writers need, and the part of
    :class:`~fdstudio.io.frame_render.FrameRenderer` (its subclass, which draws with Qt)
    that needs no Qt, so both map a frame onto the very same pixels.

    Parameters
    ----------
    style : the drawing options.
    view : the data box every frame is fitted into (:func:`fit_view` of all frames
        for a fixed view); a view marked ``each`` (:func:`export_view`) or None fits
        each frame on its own (never magnifying rounding noise: see :data:`ROUNDING`).
    offsets : a compound shape's layout (C + 1 ints: contour j is ``z[offsets[j]:
        offsets[j + 1]]``); None: one outline.
    """

    def __init__(self, style: Style, view: View | None = None, offsets=None) -> None:
        self.style = style
        self.view = view
        self.offsets = contour_bounds(offsets)
        self._stroke = style.rgba("stroke")
        self._fill = style.rgba("fill")
        self._background = style.rgba("background")

    @property
    def transparent(self) -> bool:
        """True when the background is not fully opaque (the output needs alpha)."""
        return self._background is None or self._background[3] < 255

    def mapping(self, z: np.ndarray, left: float = 0.0, top: float = 0.0,
                width: float | None = None, height: float | None = None,
                margin: float | None = None) -> Mapping:
        st = self.style
        view = self.view
        if view is None:
            view = fit_view(z)
        elif view.each:
            view = fit_view(z, within=view)
        return Mapping.fit(view, left, top, st.width if width is None else width,
                           st.height if height is None else height,
                           st.margin if margin is None else margin)


# -- SVG -------------------------------------------------------------------------
def svg_path_data(pts: np.ndarray, decimals: int = 2) -> str:
    """``M x,y L x,y … Z`` of (N, 2) pixel points."""
    pts = np.round(np.asarray(pts, dtype=float), decimals)
    pts[pts == 0] = 0.0  # no "-0"
    body = " ".join(f"{x:g},{y:g}" for x, y in pts.tolist())
    return f"M{body.replace(' ', ' L', 1)} Z" if len(pts) else ""


def _svg_paint(rgba: RGBA | None, what: str) -> str:
    if rgba is None:
        return f'{what}="none"'
    out = f'{what}="{colour_hex(rgba)}"'
    if rgba[3] < 255:
        out += f' {what}-opacity="{rgba[3] / 255:.3g}"'
    return out


def svg_style_attrs(style: Style) -> str:
    """The fill/stroke attributes of a path drawn in ``style``."""
    stroke = style.rgba("stroke") if style.stroke_width > 0 else None
    attrs = [_svg_paint(style.rgba("fill"), "fill"), _svg_paint(stroke, "stroke")]
    if stroke is not None:
        attrs.append(f'stroke-width="{style.stroke_width:g}" stroke-linejoin="miter" '
                     f'stroke-miterlimit="{MITER_LIMIT:g}"')
    attrs.append(f'fill-rule="{style.fill_rule}"')
    return " ".join(attrs)


def svg_open(width: float, height: float, background: RGBA | None) -> list[str]:
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:g}" height="{height:g}" '
        f'viewBox="0 0 {width:g} {height:g}">',
    ]
    if background is not None:
        lines.append(f'<rect width="100%" height="100%" {_svg_paint(background, "fill")}/>')
    return lines


def contour_bounds(offsets) -> list[tuple[int, int]] | None:
    """``[(start, stop), …]`` of each contour of a layout; None for one outline."""
    if offsets is None or len(offsets) <= 2:
        return None
    o = [int(x) for x in offsets]
    return list(zip(o[:-1], o[1:], strict=True))


def svg_shape_data(pts: np.ndarray, bounds: list[tuple[int, int]] | None,
                   decimals: int = 2) -> str:
    """Path data of a frame's pixel points: one subpath per contour of ``bounds``."""
    if bounds is None:
        return svg_path_data(pts, decimals)
    return " ".join(svg_path_data(pts[a:b], decimals) for a, b in bounds)


def svg_frame(z: np.ndarray, renderer: FrameGeometry, title: str = "",
              decimals: int = 2) -> str:
    """One frame as a standalone SVG document, the same geometry as :meth:`render`;
    pixel coordinates with ``decimals`` digits after the point."""
    st = renderer.style
    lines = svg_open(st.width, st.height, st.rgba("background"))
    if title:
        lines.append(f"<title>{title}</title>")
    pts = renderer.mapping(z).points(z)
    d = svg_shape_data(pts, renderer.offsets, decimals)
    lines.append(f'<path d="{d}" {svg_style_attrs(st)}/>')
    lines.append("</svg>")
    return "\n".join(lines) + "\n"

