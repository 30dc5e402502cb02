"""Writes auto_glyph_pairs.npz: compound glyph outlines for tests/core/test_compound_auto.py.

Stored so the core tests need no font (and no Qt): each shape as ``fdstudio.io.shapes.
load_compound("glyph:TEXT")`` gives it (normalised, the default compound budget), its
points, offsets and holes. Run from the repository root with QT_QPA_PLATFORM=offscreen:
``python tests/core/data/make_auto_glyphs.py``.
"""

from pathlib import Path

import numpy as np

from fdstudio.io.glyph import default_family
from fdstudio.io.shapes import load_compound

TEXTS = ["$", "S", "ox", "yz", "ab", "cd", "fi", "ol", "B", "8"]

if __name__ == "__main__":
    out = {"family": np.array(default_family())}
    for t in TEXTS:
        s = load_compound(f"glyph:{t}")
        out[f"{t}/points"] = s.points
        out[f"{t}/offsets"] = s.offsets
        out[f"{t}/holes"] = np.array(s.holes)
    np.savez_compressed(Path(__file__).with_name("auto_glyph_pairs.npz"), **out)
