"""Render the paper's Fig. 1-4 straight from ``fdstudio.core`` as PNG contact sheets.

Headless: numpy, the engine and Pillow only — no Qt, no widgets, no display. The user
guide (docs/guide.md) shows these images, so it has real figures made by the same
engine the studio runs::

    .venv/bin/python docs/figures.py                 # writes docs/screenshots/fig1..4.png
    .venv/bin/python docs/figures.py --out /tmp/figs # somewhere else

What is drawn (Bertrand, Queval & Maître 1981; docs/math.md §12):

- fig1.png: the five spectra of Fig. 1, all with c(1) = FIG1_C1 (= 3), each over its
  base circle |z − c(0)| = |c(1)| (dashed) with a dot at every maximum of |z − c(0)|,
  the |k − 1| points where c(k) pushes (k >= 2) or pulls (k <= −1) the circle.
- fig2.png: HFS, N = 64, Q = 19, increasing linear law r = δ(Q)/δ(1) = 3, star → heart
  (the app's default pair and settings).
- fig3.png: casting, N = 64, Q1 = Q3 = 8, Q2 = 3, ν = 6, phases HFS/linear/HFS with the
  uniform law (the paper's "uniform movement"), Fig. 1(e) → a six-pointed star ×5.
- fig4.png: HFS, N = 64, Q = 19, linear law r = 3, on the same two shapes as Fig. 3.

The paper does not say which shapes its Fig. 2-4 use; ours are named above.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

if __package__ in (None, ""):  # run as a script from a checkout: find the package beside docs/
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fdstudio.core import (
    FIG1_C1,
    descriptors,
    fig1,
    frequencies,
    interpolate,
    match_pair,
    preset,
)

__all__ = [
    "FIG34_START",
    "FIG34_END",
    "FIG34_END_SCALE",
    "FIG2_START",
    "FIG2_END",
    "fig1_panels",
    "fig2_frames",
    "fig3_frames",
    "fig4_frames",
    "push_points",
    "main",
]

N = 64
Q = 19
FIG2_START, FIG2_END = "star:5", "heart"
#: Fig. 3 and 4 need shapes with real high-frequency content, so that HFS (Fig. 4)
#: visibly jars where casting (Fig. 3) stays smooth: Fig. 1(e) into a six-pointed star
#: scaled by FIG34_END_SCALE to about the same size.
FIG34_START, FIG34_END = "fig1e", "star:6:0.5"
FIG34_END_SCALE = 5.0

_INK = (30, 34, 44)
_MUTED = (150, 156, 168)
_START = np.array((33, 102, 172), dtype=float)  # start shape hue (blue)
_END = np.array((214, 96, 77), dtype=float)  # end shape hue (red)
_ACCENT = (230, 159, 0)  # the selected frequency's accent (orange)
_BG = (255, 255, 255)
_SS = 3  # supersampling factor for anti-aliased lines


def _font(size: int) -> ImageFont.ImageFont:
    for name in ("DejaVuSans.ttf", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"):
        try:
            return ImageFont.truetype(name, size)
        except OSError:
            continue
    return ImageFont.load_default(size=size)


def push_points(z: np.ndarray) -> np.ndarray:
    """Indices of the strict local maxima of ``|z − c(0)|`` around the closed curve.

    With ``c(1) = R`` and one more harmonic c(k) there are exactly ``|k − 1|`` of them
    (docs/math.md §2): where c(k) pushes (k >= 2) or pulls (k <= −1) the circle.
    """
    r = np.abs(z - z.mean())
    return np.flatnonzero((r > np.roll(r, 1)) & (r >= np.roll(r, -1)))


def fig1_panels(n: int = 256) -> list[tuple[str, np.ndarray, str]]:
    """The five shapes of Fig. 1 as ``(letter, z, caption)``, densely sampled for drawing."""
    captions = {
        "a": "c(2) = 1",
        "b": "c(2) = e^(jπ/3)",
        "c": "c(5) = 1: 4 pushes",
        "d": "c(−13) = 1: 14 pulls",
        "e": "c(2), c(3), c(−4), c(5), c(11)",
    }
    return [(x, fig1(x, n), captions[x]) for x in "abcde"]


def _pair(start: str, end: str, end_scale: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The matched pair at N (one direction, aligned start vertices), as the app makes it."""
    return match_pair(preset(start, N), end_scale * preset(end, N), n=N)


def fig2_frames() -> np.ndarray:
    """Fig. 2: HFS, N = 64, Q = 19, increasing linear law (r = 3)."""
    z0, zq = _pair(FIG2_START, FIG2_END)
    return interpolate(z0, zq, Q, "hfs", law="linear", ratio=3.0)


def fig3_frames() -> np.ndarray:
    """Fig. 3: casting, N = 64, Q1 = Q3 = 8, Q2 = 3, ν = 6 (HFS, linear, HFS; uniform)."""
    z0, zq = _pair(FIG34_START, FIG34_END, FIG34_END_SCALE)
    return interpolate(z0, zq, Q, "cast", nu=6, phases=(8, 3, 8), law="uniform")


def fig4_frames() -> np.ndarray:
    """Fig. 4: HFS, N = 64, Q = 19, linear law r = 3, on Fig. 3's shapes."""
    z0, zq = _pair(FIG34_START, FIG34_END, FIG34_END_SCALE)
    return interpolate(z0, zq, Q, "hfs", law="linear", ratio=3.0)


class _Cell:
    """Maps curve coordinates into one square cell of a supersampled sheet."""

    def __init__(self, x0: int, y0: int, size: int, centre: complex, half: float) -> None:
        self.x0, self.y0, self.size = x0, y0, size
        self.centre, self.half = centre, half

    def xy(self, z: np.ndarray) -> list[tuple[float, float]]:
        u = (np.asarray(z) - self.centre) / (2 * self.half)
        x = self.x0 + (0.5 + u.real) * self.size
        y = self.y0 + (0.5 - u.imag) * self.size  # y up, like the curve editor
        return list(zip(x.tolist(), y.tolist(), strict=True))


def _closed(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    return points + points[:1]


def _colour(t: float) -> tuple[int, int, int]:
    c = (1 - t) * _START + t * _END
    return tuple(int(round(v)) for v in c)


def _view(shapes: Sequence[np.ndarray]) -> tuple[complex, float]:
    """One fixed view for every cell of a sheet (so nothing jumps between frames)."""
    allz = np.concatenate([np.asarray(s).ravel() for s in shapes])
    lo = complex(allz.real.min(), allz.imag.min())
    hi = complex(allz.real.max(), allz.imag.max())
    centre = (lo + hi) / 2
    half = max(hi.real - lo.real, hi.imag - lo.imag) / 2 * 1.08
    return centre, half or 1.0


def contact_sheet(
    frames: np.ndarray,
    title: str,
    cols: int = 10,
    cell: int = 120,
    marks: Sequence[int] = (),
) -> Image.Image:
    """All frames of a sequence in a grid, frame numbers underneath, like Figs. 2-4.

    ``marks`` are frame numbers to underline (e.g. casting's z'0 and z'Q).
    """
    frames = np.asarray(frames)
    count = frames.shape[0]
    rows = -(-count // cols)
    pad, label_h, title_h = 8, 18, 30
    width = cols * cell + (cols + 1) * pad
    height = title_h + rows * (cell + label_h) + (rows + 1) * pad
    img = Image.new("RGB", (width * _SS, height * _SS), _BG)
    draw = ImageDraw.Draw(img)
    centre, half = _view(frames)
    small = _font(11 * _SS)
    draw.text((pad * _SS, 7 * _SS), title, fill=_INK, font=_font(14 * _SS))
    for q in range(count):
        r, c = divmod(q, cols)
        x0 = (pad + c * (cell + pad)) * _SS
        y0 = (title_h + pad + r * (cell + label_h + pad)) * _SS
        box = _Cell(x0, y0, cell * _SS, centre, half)
        t = q / max(count - 1, 1)
        pts = _closed(box.xy(frames[q]))
        draw.line(pts, fill=_colour(t), width=int(1.6 * _SS), joint="curve")
        start = box.xy(frames[q][:1])[0]
        rad = 2.2 * _SS
        draw.ellipse((start[0] - rad, start[1] - rad, start[0] + rad, start[1] + rad),
                     fill=_colour(t))
        label = f"{q}"
        tw = draw.textlength(label, font=small)
        ly = y0 + cell * _SS + 2 * _SS
        draw.text((x0 + (cell * _SS - tw) / 2, ly), label,
                  fill=_ACCENT if q in marks else _MUTED, font=small)
        if q in marks:
            draw.line((x0 + cell * _SS * 0.3, ly + 15 * _SS, x0 + cell * _SS * 0.7,
                       ly + 15 * _SS), fill=_ACCENT, width=_SS)
    return img.resize((width, height), Image.LANCZOS)


def fig1_sheet(cell: int = 200) -> Image.Image:
    """Fig. 1 (a)-(e): each shape over its base circle, the push/pull points dotted."""
    panels = fig1_panels()
    pad, label_h, title_h = 10, 22, 30
    cols = len(panels)
    width = cols * cell + (cols + 1) * pad
    height = title_h + cell + label_h + 2 * pad
    img = Image.new("RGB", (width * _SS, height * _SS), _BG)
    draw = ImageDraw.Draw(img)
    draw.text((pad * _SS, 7 * _SS), f"Fig. 1 — the same c(1) = {FIG1_C1:g}, one more harmonic "
              "(dashed: the base circle; dots: maxima of |z − c(0)|)",
              fill=_INK, font=_font(13 * _SS))
    half = max(float(np.abs(z - z.mean()).max()) for _, z, _ in panels) * 1.1
    font = _font(12 * _SS)
    for i, (letter, z, caption) in enumerate(panels):
        x0 = (pad + i * (cell + pad)) * _SS
        y0 = (title_h + pad) * _SS
        c0 = descriptors(z)[0]
        box = _Cell(x0, y0, cell * _SS, c0, half)
        radius = abs(descriptors(z)[1])
        circle = c0 + radius * np.exp(2j * np.pi * np.arange(180) / 180)
        cpts = box.xy(circle)
        for j in range(0, len(cpts) - 1, 2):  # dashed
            draw.line((cpts[j], cpts[j + 1]), fill=_MUTED, width=_SS)
        draw.line(_closed(box.xy(z)), fill=tuple(int(v) for v in _START),
                  width=int(2 * _SS), joint="curve")
        spec = descriptors(z)
        k = frequencies(z.size)
        extra = [int(kk) for kk in k[np.abs(spec) > 1e-9] if kk not in (0, 1)]
        if len(extra) == 1:  # a single harmonic: mark the |k − 1| push/pull points
            rad = 3.2 * _SS
            for x, y in box.xy(z[push_points(z)]):
                draw.ellipse((x - rad, y - rad, x + rad, y + rad), fill=_ACCENT)
        text = f"({letter}) {caption}"
        tw = draw.textlength(text, font=font)
        draw.text((x0 + (cell * _SS - tw) / 2, y0 + cell * _SS + 3 * _SS), text,
                  fill=_INK, font=font)
    return img.resize((width, height), Image.LANCZOS)


def render_all(out: Path) -> list[Path]:
    """Write fig1.png … fig4.png into ``out``; returns the paths written."""
    out.mkdir(parents=True, exist_ok=True)
    sheets = {
        "fig1.png": fig1_sheet(),
        "fig2.png": contact_sheet(
            fig2_frames(),
            f"Fig. 2 — HFS, N = {N}, Q = {Q}, linear law r = 3 ({FIG2_START} → {FIG2_END})",
        ),
        "fig3.png": contact_sheet(
            fig3_frames(),
            f"Fig. 3 — casting, N = {N}, Q1 = Q3 = 8, Q2 = 3, ν = 6 "
            f"({FIG34_START} → {FIG34_END_SCALE:g}·{FIG34_END}; underlined: z'0 and z'Q)",
            marks=(8, 11),
        ),
        "fig4.png": contact_sheet(
            fig4_frames(),
            f"Fig. 4 — HFS, N = {N}, Q = {Q}, linear law r = 3, on Fig. 3's shapes",
        ),
    }
    written = []
    for name, img in sheets.items():
        path = out / name
        tmp = path.with_suffix(".tmp.png")
        img.save(tmp, optimize=True)
        tmp.replace(path)
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "screenshots",
                        help="folder for fig1.png … fig4.png (default docs/screenshots)")
    args = parser.parse_args(argv)
    for path in render_all(args.out):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
