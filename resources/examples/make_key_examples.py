"""Write the example animations of File ▸ Examples: projects of three keys or more.

Run from the repository root::

    .venv/bin/python resources/examples/make_key_examples.py

- ``cycle-circle-star-heart.fdstudio``: circle → star → heart → back to the circle, a
  loop whose three segments each use another mode (HFS, linear, casting).
- ``letters-S-U-N.fdstudio``: the letters S, U and N (DejaVu Sans glyphs through the
  studio's glyph importer), casting then linear.

Compound shapes (several contours, holes; docs/math.md §14), two keys each:

- ``compound-B-to-8.fdstudio``: the letters B and 8, each an outer with two holes.
- ``compound-ring-to-disc.fdstudio``: a ring icon into a filled disc — the hole has no
  partner and shrinks to a point.
- ``compound-Hi-to-Oh.fdstudio``: the strings "Hi" and "Oh": contours appear, vanish and
  pair across the two words (the i's dot, the O's and h's holes).
- ``compound-two-blobs-to-one.fdstudio``: two blobs merge into one (one shrinks away).
- ``compound-pins-untwist.fdstudio``: an arrow pointing right turns to point up. Start
  vertex alignment alone matches the outlines by place, so the tip slides round to a
  side and most in-betweens cross themselves; three pins (the tip and the tail's two
  corners, docs/math.md §16, as Flash's shape hints) say what corresponds, and every vertex
  then turns the same quarter turn — no frame crosses itself.

Each is saved with :func:`fdstudio.io.project.save_project` as a version-2 project, so
each file is an ordinary project (``make_examples.py`` writes the two-shape ones).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if __package__ in (None, ""):  # run as a script from a checkout
    sys.path.insert(0, str(HERE.parent.parent))

from fdstudio.core import MorphSettings, preset  # noqa: E402
from fdstudio.io.project import save_project  # noqa: E402

N = 128


def _key(shape, frame: int) -> dict:
    """A key of a state: a single outline (an array) or a compound ``core.Shape``."""
    if isinstance(shape, np.ndarray):
        return {"contours": [np.asarray(shape, complex)], "holes": (False,), "frame": frame}
    return {"contours": [np.asarray(z, complex) for z in shape.contours],
            "holes": tuple(bool(h) for h in shape.holes), "frame": frame}


def _state(keys, segments, loop=False, pins=None) -> dict:
    frames = [0]
    for s in segments[: len(keys) - 1]:
        frames.append(frames[-1] + s.frames)
    pins = pins or [[] for _ in segments]
    return {
        "keys": [_key(z, f) for z, f in zip(keys, frames, strict=True)],
        "segments": [{"settings": s, "pairs": [], "pins": list(p)}
                     for s, p in zip(segments, pins, strict=True)],
        "loop": loop, "current_key": 0, "active": "start", "frame": 0, "selected_k": 2,
        "view": {"loop": True},
    }


def examples() -> dict[str, dict]:
    """File name → project state, for every key example."""
    from fdstudio.io.glyph import load_glyph

    out: dict[str, dict] = {}
    cycle = [preset("circle", N), preset("star:5", N), preset("heart", N)]
    out["cycle-circle-star-heart.fdstudio"] = _state(cycle, [
        MorphSettings(mode="hfs", frames=16, law="ease"),
        MorphSettings(mode="linear", frames=19, law="linear"),
        MorphSettings(mode="cast", frames=19, law="uniform", nu=6, phases=(8, 3, 8)),
    ], loop=True)
    family = "DejaVu Sans"
    letters = [load_glyph(c, family, N) for c in "SUN"]
    out["letters-S-U-N.fdstudio"] = _state(letters, [
        MorphSettings(mode="cast", frames=24, law="ease", nu=6),
        MorphSettings(mode="linear", frames=24, law="ease"),
    ])
    out.update(compound_examples())
    return out


def compound_examples() -> dict[str, dict]:
    """File name → project state, for the compound-shape examples."""
    from fdstudio.core import Shape
    from fdstudio.io.shapes import load_compound

    def glyphs(text: str):
        return load_compound(f"glyph:{text}", total_points=4 * N)

    t = np.linspace(0, 2 * np.pi, N, endpoint=False)
    circle = np.exp(1j * t)
    ring = Shape([circle, 0.55 * circle[::-1]])
    disc = Shape([1.1 * circle])
    blobs = Shape([0.45 * circle - 0.6, 0.3 * circle + 0.65 + 0.2j])
    one = Shape([np.exp(1j * t) * (1 + 0.15 * np.cos(2 * t)) * 0.9])
    return {
        "compound-B-to-8.fdstudio": _state([glyphs("B"), glyphs("8")], [
            MorphSettings(mode="hfs", frames=20, law="ease")]),
        "compound-ring-to-disc.fdstudio": _state([ring, disc], [
            MorphSettings(mode="linear", frames=16, law="ease")]),
        "compound-Hi-to-Oh.fdstudio": _state([glyphs("Hi"), glyphs("Oh")], [
            MorphSettings(mode="linear", frames=24, law="ease")]),
        "compound-two-blobs-to-one.fdstudio": _state([blobs, one], [
            MorphSettings(mode="cast", frames=20, law="ease")]),
        "compound-pins-untwist.fdstudio": untwist_example(),
    }


#: The arrow of ``compound-pins-untwist``: tail corners, the head's corners, the tip.
ARROW = ((-0.8, -0.15), (0.5, -0.15), (0.5, -0.8), (1.0, 0.0), (0.5, 0.8), (0.5, 0.15),
         (-0.8, 0.15))
#: Its pins: the tip and the two tail corners, each to the same point turned a quarter.
ARROW_PINS = (ARROW[3], ARROW[0], ARROW[6])


def untwist_example() -> dict:
    """An arrow turning a quarter turn, linear, with the three pins that keep it whole."""
    from fdstudio.core import to_common_n

    right = to_common_n(np.array([complex(x, y) for x, y in ARROW]), N, "arclength")
    up = 1j * right
    pins = [((x, y), (-y, x)) for x, y in ARROW_PINS]  # (x, y) turned by 90°
    return _state([right, up], [MorphSettings(mode="linear", frames=16, law="ease")],
                  pins=[pins])


def main() -> None:
    for name, state in examples().items():
        save_project(HERE / name, state)
        print(name)


if __name__ == "__main__":
    main()
