"""Write the example animations of File ▸ Examples: projects of three keys or more.

Run from the repository root::

    .venv/bin/python resources/examples/make_key_examples.py

- ``cycle-circle-star-heart.fdstudio``: circle → star → heart → back to the circle, a
  loop whose three segments each use another mode (linear, HFS, casting).
- ``letters-S-U-N.fdstudio``: the letters S, U and N (DejaVu Sans glyphs through the
  studio's glyph importer), casting then HFS.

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


def _state(keys, segments, loop=False) -> dict:
    frames = [0]
    for s in segments[: len(keys) - 1]:
        frames.append(frames[-1] + s.frames)
    return {
        "keys": [{"contours": [np.asarray(z, complex)], "holes": (False,), "frame": f}
                 for z, f in zip(keys, frames, strict=True)],
        "segments": [{"settings": s, "pairs": [], "pins": []} for s in segments],
        "loop": loop, "current_key": 0, "active": "start", "frame": 0, "selected_k": 2,
        "view": {"loop": True},
    }


def examples() -> dict[str, dict]:
    """File name → project state, for every key example."""
    from fdstudio.io.glyph import load_glyph

    out: dict[str, dict] = {}
    cycle = [preset("circle", N), preset("star:5", N), preset("heart", N)]
    out["cycle-circle-star-heart.fdstudio"] = _state(cycle, [
        MorphSettings(mode="linear", frames=16, law="ease"),
        MorphSettings(mode="hfs", frames=19, law="linear", ratio=3.0),
        MorphSettings(mode="cast", frames=19, law="uniform", nu=6, phases=(8, 3, 8)),
    ], loop=True)
    family = "DejaVu Sans"
    letters = [load_glyph(c, family, N) for c in "SUN"]
    out["letters-S-U-N.fdstudio"] = _state(letters, [
        MorphSettings(mode="cast", frames=24, law="ease", nu=6),
        MorphSettings(mode="hfs", frames=24, law="ease"),
    ])
    return out


def main() -> None:
    for name, state in examples().items():
        save_project(HERE / name, state)
        print(name)


if __name__ == "__main__":
    main()
