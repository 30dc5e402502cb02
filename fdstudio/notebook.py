"""Shapes, sequences and spectra that show themselves in Jupyter — no Qt needed.

::

    from fdstudio import core, notebook
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    notebook.show(core.interpolate(a, b, 19, "hfs"))      # an inline animated SVG
    notebook.spectrum(core.descriptors(a))               # |c(k)| as a stem plot

:func:`show` draws frames (or one shape) as the animated-SVG export does
(:mod:`fdstudio.io.anim_svg`, whose text builder it reuses): one view fitted to every
frame, SMIL animation, so it plays in the notebook with no script and no widget.
:func:`spectrum` draws ``|c(k)|`` against k as an SVG stem plot. Both return small
objects with ``_repr_svg_`` and ``_repr_html_`` (Jupyter picks one), a ``.svg`` string
and ``save(path)``.

Only numpy is imported: this module works where Qt cannot start (a server, CI).
"""

from __future__ import annotations

import os
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .core import frequencies
from .io.anim_common import contour_groups
from .io.anim_svg import anim_svg_text, path_data
from .io.frame_style import fit_view

__all__ = ["SVGFigure", "SpectrumFigure", "show", "spectrum"]

#: Colours as SVG/CSS takes them: a name, #rgb, #rrggbb, rgb(…) or "none".
_COLOUR = re.compile(r"^(#[0-9a-fA-F]{3,8}|[a-zA-Z]+|rgba?\([0-9., %]+\))$")


def _colour(value: str | None, what: str) -> str:
    if value is None:
        return "none"
    text = str(value).strip()
    if not _COLOUR.match(text):
        raise ValueError(f"{what}: {value!r} is not a colour (use a name, #rrggbb or none)")
    return text


@dataclass(frozen=True)
class SVGFigure:
    """An SVG picture that Jupyter shows inline (``_repr_svg_``, ``_repr_html_``)."""

    svg: str

    def _repr_svg_(self) -> str:
        return self.svg

    def _repr_html_(self) -> str:
        # inline <svg> (not <img>): SMIL runs, and the classic notebook and JupyterLab
        # both render it; the XML declaration is not allowed inside HTML
        return "<div>" + self.svg.split("?>", 1)[-1].strip() + "</div>"

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the SVG to ``path`` (e.g. ``morph.anim.svg``); returns the path."""
        p = Path(path)
        p.write_text(self.svg, encoding="utf-8")
        return p


@dataclass(frozen=True, eq=False)
class SpectrumFigure(SVGFigure):
    """A spectrum's stem plot, with the values drawn: ``k`` (sorted) and ``magnitude``."""

    k: np.ndarray
    magnitude: np.ndarray


def _fit(frames: np.ndarray, width: int, height: int, margin: float):
    """Data → pixels for all frames at once, as the exports fit them: the bounding box
    of every frame, equal scale, centred, y up (:class:`fdstudio.io.render.Mapping`)."""
    v = fit_view(frames)
    x0, y0, x1, y1 = v.x0, v.y0, v.x1, v.y1
    s = min((width - 2 * margin) / (x1 - x0), (height - 2 * margin) / (y1 - y0))
    ox = width / 2 - s * (x0 + x1) / 2
    oy = height / 2 + s * (y0 + y1) / 2
    return lambda z: np.column_stack([ox + s * z.real, oy - s * z.imag])


def show(
    frames,
    *,
    size: int = 320,
    margin: float | None = None,
    fill: str | None = "#4682b4",
    stroke: str | None = "#1b1b1b",
    stroke_width: float = 1.5,
    background: str | None = "#ffffff",
    fps: float = 12.0,
    calc: str = "discrete",
    loop: bool = True,
    precision: int = 1,
    offsets: Sequence[int] | None = None,
    holes: Sequence[bool] | None = None,
) -> SVGFigure:
    """An inline animation of frames (Q+1, N), or a picture of one shape (N,).

    Parameters
    ----------
    frames : complex array (Q+1, N) — :func:`fdstudio.core.interpolate` — or (N,).
    size : width and height in pixels.
    margin : pixels around the drawing (default 3 % of the size).
    fill, stroke, background : SVG colours or None.
    stroke_width : outline width in pixels.
    fps : frames per second.
    calc : ``"discrete"`` (each frame held 1/fps) or ``"linear"`` (morph between).
    loop : repeat forever.
    precision : decimals of pixel coordinates.
    offsets, holes : a compound shape (contour j is ``frames[:, offsets[j]:offsets[j+1]]``;
        holes with the outer contour before them).

    Returns
    -------
    SVGFigure
        Shown by Jupyter as the last value of a cell; ``.svg`` is the text.

    Raises
    ------
    ValueError for frames or options that cannot be drawn.
    """
    z = np.asarray(frames, dtype=complex)
    if z.ndim == 1:
        z = z[None, :]
    if z.ndim != 2 or z.shape[1] < 3:
        raise ValueError(f"frames must be (Q+1, N) or (N,) with N >= 3, got shape {z.shape}")
    if not np.isfinite(z).all():
        raise ValueError("the frames hold non-finite coordinates (NaN or infinity)")
    if not (isinstance(size, int) and 16 <= size <= 4096):
        raise ValueError(f"size must be a whole number of pixels 16-4096, got {size!r}")
    if not (isinstance(precision, int) and 0 <= precision <= 6):
        raise ValueError(f"precision must be 0-6, got {precision!r}")
    if stroke_width < 0:
        raise ValueError("stroke_width must be >= 0")
    m = max(1.0, round(0.03 * size)) if margin is None else float(margin)
    if not 0 <= m < size / 2:
        raise ValueError("the margin must be >= 0 and leave room for the drawing")
    groups = contour_groups(z.shape[1], offsets, holes)
    to_px = _fit(z, size, size, m)
    paths: list[list[str]] = [[] for _ in groups]
    for frame in z:
        pts = to_px(frame)
        for g, group in enumerate(groups):
            paths[g].append(path_data([pts[a:b] for a, b in group], precision))
    stroke_c = _colour(stroke, "stroke") if stroke_width > 0 else "none"
    paint = f'fill="{_colour(fill, "fill")}" stroke="{stroke_c}" fill-rule="nonzero"'
    if stroke_c != "none":
        paint += (f' stroke-width="{stroke_width:g}" stroke-linejoin="miter" '
                  'stroke-miterlimit="4"')
    bg = None if background is None else f'fill="{_colour(background, "background")}"'
    return SVGFigure(anim_svg_text(paths, size, size, fps=fps, calc=calc, loop=loop,
                                   paint=paint, background=bg))


def spectrum(
    c,
    *,
    width: int = 560,
    height: int = 240,
    include_position: bool = False,
    kmax: int | None = None,
    colour: str = "#4682b4",
    highlight: Sequence[int] = (),
    title: str | None = None,
) -> SpectrumFigure:
    """A stem plot of ``|c(k)|`` against the signed frequency k.

    Parameters
    ----------
    c : descriptors in FFT order (:func:`fdstudio.core.descriptors`), shape (N,).
    width, height : the picture's size in pixels.
    include_position : draw c(0) too (left out by default: the centroid is position,
        not shape, and would dwarf the rest).
    kmax : show only ``|k| <= kmax``.
    colour : the stems' colour; ``highlight`` lists frequencies drawn in orange.
    title : a caption above the plot.

    Returns
    -------
    SpectrumFigure
        With ``.k`` and ``.magnitude``, the values drawn.
    """
    c = np.asarray(c, dtype=complex)
    if c.ndim != 1 or c.size < 2:
        raise ValueError(f"descriptors must be one spectrum (N,), got shape {c.shape}")
    if not np.isfinite(c).all():
        raise ValueError("the descriptors hold non-finite values")
    k = frequencies(c.size)
    order = np.argsort(k, kind="stable")
    k, mag = k[order], np.abs(c[order])
    keep = np.ones(k.size, bool)
    if not include_position:
        keep &= k != 0
    if kmax is not None:
        keep &= np.abs(k) <= int(kmax)
    k, mag = k[keep], mag[keep]
    if k.size == 0:
        raise ValueError("no frequency left to draw")
    colour = _colour(colour, "colour")
    left, right, top, bottom = 44.0, 12.0, 28.0 if title else 12.0, 30.0
    pw, ph = width - left - right, height - top - bottom
    kmin, khi = int(k.min()), int(k.max())
    span = max(khi - kmin, 1)
    top_value = float(mag.max()) or 1.0

    def x_of(kk):
        return left + (kk - kmin + 0.5) / (span + 1) * pw

    def y_of(v):
        return top + ph * (1 - v / top_value)

    base = top + ph
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="11">',
             '<rect width="100%" height="100%" fill="#ffffff"/>']
    if title:
        safe = title.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
        lines.append(f'<text x="{width / 2:g}" y="16" text-anchor="middle" '
                     f'font-size="13">{safe}</text>')
    lines.append(f'<line x1="{left:g}" y1="{base:.1f}" x2="{width - right:g}" '
                 f'y2="{base:.1f}" stroke="#555"/>')
    lines.append(f'<line x1="{left:g}" y1="{top:g}" x2="{left:g}" y2="{base:.1f}" '
                 'stroke="#555"/>')
    lines.append(f'<text x="{left - 4:g}" y="{top + 4:g}" text-anchor="end">'
                 f'{top_value:.3g}</text>')
    lines.append(f'<text x="{left - 4:g}" y="{base:.1f}" text-anchor="end">0</text>')
    lines.append(f'<text x="12" y="{top + ph / 2:.1f}" transform="rotate(-90 12 '
                 f'{top + ph / 2:.1f})" text-anchor="middle">|c(k)|</text>')
    step = max(1, int(np.ceil(span / 12)))
    for tick in range(kmin - kmin % step, khi + 1, step):
        if kmin <= tick <= khi:
            label = f"−{-tick}" if tick < 0 else str(tick)
            lines.append(f'<text x="{x_of(tick):.1f}" y="{base + 14:.1f}" '
                         f'text-anchor="middle">{label}</text>')
    lines.append(f'<text x="{left + pw / 2:.1f}" y="{height - 3:g}" '
                 'text-anchor="middle">k</text>')
    marked = {int(h) for h in highlight}
    radius = max(1.2, min(3.0, pw / (span + 1) / 3))
    for kk, v in zip(k.tolist(), mag.tolist(), strict=True):
        col = "#e67e22" if kk in marked else colour
        x, y = x_of(kk), y_of(v)
        lines.append(f'<line x1="{x:.1f}" y1="{base:.1f}" x2="{x:.1f}" y2="{y:.1f}" '
                     f'stroke="{col}" stroke-width="1.2"><title>c({kk}): |c| = {v:.4g}'
                     '</title></line>')
        if v > 0:
            lines.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="{radius:.1f}" fill="{col}"/>')
    lines.append("</svg>")
    return SpectrumFigure("\n".join(lines) + "\n", k, mag)
