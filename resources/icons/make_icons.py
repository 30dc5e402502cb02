"""Draw FD Studio's icon from its own Fourier descriptors, then render every PNG size.

The outline is genuinely ours: a closed curve synthesised by ``fdstudio.core`` from a
spectrum with the frequencies of the paper's Fig. 1(e) (k = 2, 3, −4, 5, 11 over the
circle c(1)), with amplitudes chosen to keep it a simple, friendly curve. Behind it,
dashed, the base circle c(0) + c(1)e^{is}; on it, the start vertex.

Run from the repository root (writes next to this file)::

    .venv/bin/python resources/icons/make_icons.py

Outputs ``fdstudio.svg`` and ``fdstudio-{16,32,48,64,128,256,512}.png``. PNGs are
rendered from the SVG with Qt's QSvgRenderer (QtSvg ships in PySide6-Essentials); sizes
of 32 px and less use a simplified drawing (no circle, no dot, thicker line), which reads
better at that size.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))  # the package beside resources/

from fdstudio.core import synthesize  # noqa: E402

SIZES = (16, 32, 48, 64, 128, 256, 512)
NAME = "fdstudio"
#: c(k) of the icon's curve, with c(1) = 1 (the paper's Fig. 1(e) frequencies): c(−4)
#: pulls the circle at five points, the small k = 2, 3, 5, 11 terms give it a hand-drawn
#: asymmetry. Multiplying every c(k) by ROTATION turns the whole curve (the start vertex up).
SPECTRUM = {
    1: 1.0,
    2: 0.06,
    3: 0.03 * np.exp(1j * np.pi / 4),
    -4: 0.18,
    5: 0.015,
    11: 0.004,
}
ROTATION = 1j  # e^{jπ/2}
N = 512  # vertices drawn (smooth at 512 px)


def curve(n: int = N) -> np.ndarray:
    """The icon's outline: ``z = N·ifft(c)`` with :data:`SPECTRUM`, centred on c(0) = 0."""
    c = np.zeros(n, dtype=complex)
    for k, v in SPECTRUM.items():
        c[k] = ROTATION * v
    return synthesize(c)


def _path(z: np.ndarray, scale: float, cx: float, cy: float) -> str:
    x = cx + scale * z.real
    y = cy - scale * z.imag  # SVG's y points down
    pts = " ".join(f"{a:.2f},{b:.2f}" for a, b in zip(x, y, strict=True))
    return f"M{pts}Z"


def svg(simple: bool = False) -> str:
    """The icon as SVG text on a 512×512 canvas (``simple`` for 32 px and less)."""
    z = curve()
    z = z - complex(z.real.max() + z.real.min(), z.imag.max() + z.imag.min()) / 2  # bbox centre
    radius = float(np.abs(z).max())
    scale = (178 if not simple else 206) / radius
    cx = cy = 256.0
    path = _path(z, scale, cx, cy)
    stroke = 14 if not simple else 30
    parts = [
        '<svg xmlns="http://www.w3.org/2000/svg" width="512" height="512" '
        'viewBox="0 0 512 512">',
        "<title>FD Studio</title>",
        "<defs>",
        '<linearGradient id="bg" x1="0" y1="0" x2="0" y2="1">'
        '<stop offset="0" stop-color="#263b6b"/><stop offset="1" stop-color="#131d38"/>'
        "</linearGradient>",
        '<linearGradient id="fill" x1="0" y1="0" x2="1" y2="1">'
        '<stop offset="0" stop-color="#5aa9ff"/><stop offset="1" stop-color="#ff7a5c"/>'
        "</linearGradient>",
        "</defs>",
        '<rect x="16" y="16" width="480" height="480" rx="96" ry="96" fill="url(#bg)"/>',
    ]
    if not simple:
        r = abs(SPECTRUM[1]) * scale
        ox, oy = cx - scale * z.mean().real, cy + scale * z.mean().imag  # c(0) after centring
        parts.append(
            f'<circle cx="{ox:.2f}" cy="{oy:.2f}" r="{r:.2f}" fill="none" stroke="#9fb3d9" '
            'stroke-width="5" stroke-dasharray="14 12" stroke-opacity="0.7"/>'
        )
    parts.append(
        f'<path d="{path}" fill="url(#fill)" fill-opacity="1" stroke="#ffffff" '
        f'stroke-width="{stroke}" stroke-linejoin="round"/>'
    )
    if not simple:
        sx, sy = cx + scale * z[0].real, cy - scale * z[0].imag
        parts.append(
            f'<circle cx="{sx:.2f}" cy="{sy:.2f}" r="22" fill="#f2b134" stroke="#ffffff" '
            'stroke-width="7"/>'
        )
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


def render_png(svg_text: str, size: int, path: Path) -> None:
    """Render SVG text to a ``size``×``size`` PNG with QSvgRenderer (no widgets)."""
    from PySide6.QtCore import QByteArray, QRectF, Qt
    from PySide6.QtGui import QGuiApplication, QImage, QPainter
    from PySide6.QtSvg import QSvgRenderer

    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    _app = QGuiApplication.instance() or QGuiApplication([])
    renderer = QSvgRenderer(QByteArray(svg_text.encode()))
    if not renderer.isValid():
        raise RuntimeError("the icon SVG does not parse")
    image = QImage(size, size, QImage.Format.Format_ARGB32_Premultiplied)
    image.fill(Qt.GlobalColor.transparent)
    painter = QPainter(image)
    painter.setRenderHint(QPainter.RenderHint.Antialiasing)
    painter.setRenderHint(QPainter.RenderHint.SmoothPixmapTransform)
    renderer.render(painter, QRectF(0, 0, size, size))
    painter.end()
    if not image.save(str(path), "PNG"):
        raise OSError(f"cannot write {path}")


def main(out: Path = HERE) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    full, simple = svg(), svg(simple=True)
    svg_path = out / f"{NAME}.svg"
    svg_path.write_text(full, encoding="utf-8")
    written = [svg_path]
    for size in SIZES:
        png = out / f"{NAME}-{size}.png"
        render_png(simple if size <= 32 else full, size, png)
        written.append(png)
    return written


if __name__ == "__main__":
    for p in main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE):
        print(p)
