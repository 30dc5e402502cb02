"""Golden frames: every bundled example and the paper's figures, rendered once and kept.

tests/test_golden_frames.py renders each case again with the current code, through the
same entry point, and asks for max |Δ| ≤ 1e-12 of the shape's box (issue 22's safeguard
for the "one animation model" redesign). The baseline was made at commit edac850.

Re-baseline on purpose (a change that is meant to move frames) from the repository root::

    PYTHONPATH=. .venv/bin/python tests/data/golden/make_golden.py            # every case
    PYTHONPATH=. .venv/bin/python tests/data/golden/make_golden.py fig3-casting  # some

and commit the new .npz files in the same commit as the change. That commit's message
must name every example whose frames changed and say why; re-baseline only those (a
case that moved but is not named is the bug this test is for).

The cases:

- ``example-NAME.npz``: ``python -m fdstudio render example:NAME -o OUT.npz`` for every
  resources/examples/NAME.fdstudio (the paper's Fig. 1 (a)-(e), 2, 3, 4 as projects, the
  keyframe animations and the compound shapes), each with its own saved settings;
- ``export-fig2.npz``: ``python -m fdstudio export`` of Fig. 2's pair and settings from
  presets (star:5 → heart, HFS, Q = 19, linear law r = 3, N = 64);
- ``paper-fig1.npz`` … ``paper-fig4.npz``: the sequences docs/figures.py draws for the
  guide (Fig. 1's five panels as five frames; Fig. 3 and 4 use the end shape ×5, where
  the example projects use ×4), from its ``fig1_panels`` and ``figN_frames``.

Each file holds what the render gives: ``frames`` (complex, F × N), and for the CLI cases
also ``descriptors``, ``k``, ``offsets``, ``holes`` and ``keys`` (not ``meta``: it names
the version and settings, which may gain fields without any frame changing).
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
EXAMPLES = ROOT / "resources" / "examples"
FIGURES = ROOT / "docs" / "figures.py"

#: The arrays of a CLI .npz that are compared (``meta`` is left out, see above).
CLI_ARRAYS = ("frames", "descriptors", "k", "offsets", "holes", "keys")

#: ``fdstudio export`` arguments of the cases made from presets.
EXPORTS = {
    "export-fig2": ["--start", "star:5", "--end", "heart", "--mode", "hfs", "--frames", "19",
                    "--law", "linear", "--ratio", "3", "--points", "64"],
}

PAPER = ("paper-fig1", "paper-fig2", "paper-fig3", "paper-fig4")


def example_names() -> list[str]:
    """The bundled examples' names (resources/examples/NAME.fdstudio), sorted."""
    return sorted(p.stem for p in EXAMPLES.glob("*.fdstudio"))


def case_names() -> list[str]:
    """Every case this script renders (the stem of its baseline file)."""
    return [f"example-{n}" for n in example_names()] + list(EXPORTS) + list(PAPER)


def _cli(args: list[str], out: Path) -> dict[str, np.ndarray]:
    """Run ``python -m fdstudio ARGS -o OUT.npz`` on this checkout; its arrays."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])])
    env.setdefault("QT_QPA_PLATFORM", "offscreen")
    cmd = [sys.executable, "-m", "fdstudio", *args, "-o", str(out), "--quiet", "--force"]
    done = subprocess.run(cmd, env=env, cwd=ROOT, capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd[2:])} exited {done.returncode}: {done.stderr}")
    with np.load(out, allow_pickle=False) as z:
        return {name: z[name] for name in CLI_ARRAYS if name in z.files}


def _figures():
    spec = importlib.util.spec_from_file_location("_golden_figures", FIGURES)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def render(name: str) -> dict[str, np.ndarray]:
    """The arrays of case ``name`` as the current code renders them."""
    if name.startswith("paper-"):
        figures = _figures()
        if name == "paper-fig1":
            frames = np.stack([z for _, z, _ in figures.fig1_panels()])
        else:
            frames = getattr(figures, name[len("paper-"):] + "_frames")()
        return {"frames": np.asarray(frames, dtype=complex)}
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out.npz"
        if name.startswith("example-"):
            return _cli(["render", "example:" + name[len("example-"):]], out)
        return _cli(["export", *EXPORTS[name]], out)


def box_size(frames: np.ndarray) -> float:
    """The shape's box: the larger side of the box around every vertex of every frame."""
    z = np.asarray(frames).ravel()
    return float(max(np.ptp(z.real), np.ptp(z.imag)))


def main(argv: list[str]) -> int:
    names = argv or case_names()
    unknown = sorted(set(names) - set(case_names()))
    if unknown:
        print(f"unknown cases: {', '.join(unknown)}", file=sys.stderr)
        return 2
    for name in names:
        path = HERE / f"{name}.npz"
        np.savez_compressed(path, **render(name))
        print(f"{path.relative_to(ROOT)}  {path.stat().st_size:>9,} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
