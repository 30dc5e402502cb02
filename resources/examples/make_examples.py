"""Write the example projects of File ▸ Examples (resources/examples/*.fdstudio).

Run from the repository root::

    .venv/bin/python resources/examples/make_examples.py

Every example is made through the same code the studio runs (core presets, the SVG,
image and glyph importers) and saved with :func:`fdstudio.io.project.save_project`,
so each file is an ordinary project. The paper's Fig. 2-4 do not name their shapes;
we use the ones docs/figures.py draws (star → heart; Fig. 1(e) → a six-pointed star
scaled ×4). ``sources/cat.png`` is drawn here with Pillow; ``sources/fish.svg`` is
hand-made.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if __package__ in (None, ""):  # run as a script from a checkout
    sys.path.insert(0, str(HERE.parent.parent))

from fdstudio.core import FIG1_C1, MorphSettings, circle, fig1, match_pair, preset  # noqa: E402
from fdstudio.io.project import save_project  # noqa: E402

N = 64
Q = 19

#: Fig. 1: each panel's shape runs into its base circle |z| = c(1); the selected k is
#: the harmonic the panel is about.
FIG1_SELECTED = {"a": 2, "b": 2, "c": 5, "d": -13, "e": 11}


def _state(start, end, settings: MorphSettings, selected_k: int = 2, view=None) -> dict:
    return {"start": np.asarray(start, complex), "end": np.asarray(end, complex),
            "settings": settings, "active": "start", "frame": 0, "selected_k": selected_k,
            "view": dict(view or {})}


def cat_png(path: Path, size: int = 240) -> None:
    """A cat's head silhouette, anti-aliased (drawn 4× and reduced), black on white."""
    from PIL import Image, ImageDraw

    ss = 4
    s = size * ss
    img = Image.new("L", (s, s), 255)
    d = ImageDraw.Draw(img)
    u = s / 240
    d.ellipse((40 * u, 70 * u, 200 * u, 215 * u), fill=0)  # head
    d.polygon([(52 * u, 120 * u), (60 * u, 22 * u), (112 * u, 80 * u)], fill=0)  # ears
    d.polygon([(188 * u, 120 * u), (180 * u, 22 * u), (128 * u, 80 * u)], fill=0)
    d.ellipse((86 * u, 120 * u, 106 * u, 140 * u), fill=255)  # eyes: holes, ignored
    d.ellipse((134 * u, 120 * u, 154 * u, 140 * u), fill=255)
    img.resize((size, size), Image.Resampling.LANCZOS).save(path, optimize=True)


def examples() -> dict[str, dict]:
    """File name → project state, for every example."""
    from fdstudio.io.glyph import load_glyph
    from fdstudio.io.raster import load_image
    from fdstudio.io.svg import load_svg

    out: dict[str, dict] = {}
    hfs = MorphSettings(mode="hfs", frames=Q, law="linear", ratio=3.0)
    for letter, k in FIG1_SELECTED.items():
        out[f"fig1{letter}.fdstudio"] = _state(fig1(letter, N), circle(N, FIG1_C1), hfs, k)
    out["fig2-hfs.fdstudio"] = _state(preset("star:5", N), preset("heart", N), hfs)
    z0, zq = match_pair(preset("fig1e", N), 4.0 * preset("star:6:0.5", N), n=N)
    cast = MorphSettings(mode="cast", frames=Q, law="uniform", nu=6, phases=(8, 3, 8),
                         phase_modes=("hfs", "linear", "hfs"))
    out["fig3-casting.fdstudio"] = _state(z0, zq, cast, 6)
    out["fig4-hfs.fdstudio"] = _state(z0, zq, hfs, 6)
    family = "DejaVu Sans"
    letters = MorphSettings(mode="cast", frames=24, law="ease", nu=6)
    out["letters-C-to-S.fdstudio"] = _state(load_glyph("C", family, 128),
                                            load_glyph("S", family, 128), letters)
    cat = HERE / "sources" / "cat.png"
    cat_png(cat)
    icon = MorphSettings(mode="hfs", frames=24, law="ease")
    out["fish-to-cat.fdstudio"] = _state(load_svg(HERE / "sources" / "fish.svg", 128),
                                         load_image(cat, 128), icon)
    return out


def main() -> None:
    for name, state in examples().items():
        save_project(HERE / name, state)
        print(name)


if __name__ == "__main__":
    main()
