"""PNG sequence export at N = 256, 1024, 4096: the shipped encoder against Qt's and matplotlib.

Issue 14 §2: ``fdstudio.io.export.export_frames`` writing a PNG sequence (200 frames of
1024×1024, fill and outline, one fixed view) must be at least 4× a plain matplotlib loop
on the same frames, with exactly the same pixels as before. Three exports of each
sequence, alternating so they see the same machine:

- **shipped**: frames drawn by QPainter, encoded by :func:`fdstudio.io.frame_render.png_encode`
  (PNG's "Up" row filter by numpy, deflate level 1 with the run-length strategy, by
  zlib-ng, a dependency of the package) in a pool of threads while the next
  frames are drawn; "shipped, zlib" is the same with the standard zlib (the fallback
  where zlib-ng cannot be imported);
- **Qt writer**: the same export with Qt's PNG writer (libpng's adaptive row filters,
  zlib level 1) — what FD Studio shipped before;
- **matplotlib**: the faster of two loops (one figure reused with fixed limits, or a new
  figure a frame; Agg, the same size, view, fill and outline), as in ``bench_export.py``.

"same pixels" decodes every file of the shipped export and of the Qt-writer export and
compares them byte for byte (yes = all frames identical). Each fps is the median over
the repeats; "cores used" is CPU time over wall time; "load" the 1-minute load average
before the row (other work on the machine slows every column). ``BENCH_QUICK=1``: 40
frames, one repeat.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from fdstudio import core

TITLE = "Export: PNG sequence encoders vs matplotlib (N = 256, 1024, 4096)"
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")
SIZE = 1024
TARGET = 4.0
HERE = Path(__file__).resolve().parent


def _mpl():
    """The matplotlib loops of bench_export.py (one definition of the baseline)."""
    spec = importlib.util.spec_from_file_location("_bench_export", HERE / "bench_export.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _frames(n: int, count: int) -> np.ndarray:
    a, b = core.match_pair(core.preset(f"star:5@{n}"), core.preset(f"heart@{n}"))
    return core.interpolate(a, b, count - 1, "hfs", law="linear", ratio=3.0)


def _export(frames: np.ndarray, folder: Path, qt_writer: bool,
            stdlib_zlib: bool = False) -> tuple[float, float]:
    """(wall s, CPU s) of one PNG-sequence export; ``qt_writer``: Qt's libpng encoder;
    ``stdlib_zlib``: the shipped encoder with the standard zlib."""
    import zlib

    from fdstudio.io import frame_render as render
    from fdstudio.io.export import ExportOptions, export_frames
    from fdstudio.io.frame_render import Style

    style = Style(width=SIZE, height=SIZE, margin=24, stroke_width=2.0, stroke="#1b1b1b",
                  fill="#f0a860", background="#ffffff")
    folder.mkdir(exist_ok=True)
    saved, saved_deflate = render.png_from_qimage, render._deflate
    if qt_writer:
        render.png_from_qimage = render.png_from_qimage_qt
    if stdlib_zlib:
        render._deflate = zlib
    try:
        c0, t0 = time.process_time(), time.perf_counter()
        export_frames(frames, folder / "frame.png", "png",
                      ExportOptions(style=style, overwrite=True))
        return time.perf_counter() - t0, time.process_time() - c0
    finally:
        render.png_from_qimage, render._deflate = saved, saved_deflate


def _same_pixels(a: Path, b: Path) -> str:
    from PIL import Image

    names = sorted(p.name for p in a.glob("frame_*.png"))
    if names != sorted(p.name for p in b.glob("frame_*.png")) or not names:
        return "NO (different files)"
    for name in names:
        if not np.array_equal(np.asarray(Image.open(a / name)), np.asarray(Image.open(b / name))):
            return f"NO ({name})"
    return f"yes ({len(names)} frames)"


def _kb(folder: Path) -> float:
    return statistics.median(p.stat().st_size for p in folder.glob("frame_*.png")) / 1024


def _load() -> str:
    try:
        return f"{os.getloadavg()[0]:.2f}"
    except (AttributeError, OSError):  # pragma: no cover - not Unix
        return "?"


def run() -> list[dict]:
    count = 40 if QUICK else 200
    repeats = 1 if QUICK else 2
    mpl = _mpl()
    rows = []
    for n in (256, 1024, 4096):
        frames = _frames(n, count)
        tmp = Path(tempfile.mkdtemp(prefix="fdstudio-bench-png-"))
        try:
            load = _load()
            _export(frames[:5], tmp / "warm", False)  # warm-up: Qt, the thread pool
            runs: dict[str, list[tuple[float, float]]] = {"shipped": [], "zlib": [], "qt": []}
            reused, naive = [], []
            for _ in range(repeats):
                runs["shipped"].append(_export(frames, tmp / "shipped", False))
                runs["zlib"].append(_export(frames, tmp / "zlib", False, True))
                runs["qt"].append(_export(frames, tmp / "qt", True))
                reused.append(mpl._mpl_reused(frames, tmp))
                naive.append(mpl._mpl_naive(frames, tmp))
            same = _same_pixels(tmp / "shipped", tmp / "qt")
            if _same_pixels(tmp / "zlib", tmp / "qt") != same:
                same += "; NO with zlib"
            kb = {k: _kb(tmp / k) for k in runs}
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        fps_mpl = max(count / statistics.median(reused), count / statistics.median(naive))
        fps = {k: count / statistics.median(t for t, _ in v) for k, v in runs.items()}
        cores = {k: statistics.median(c / t for t, c in v) for k, v in runs.items()}
        ratio = fps["shipped"] / fps_mpl
        from fdstudio.io import frame_render

        rows.append({
            "N": n, "frames": count, "size": f"{SIZE}²",
            "deflate": frame_render._deflate.__name__.split(".")[0],
            "shipped fps": round(fps["shipped"], 1), "shipped, zlib fps": round(fps["zlib"], 1),
            "Qt writer fps": round(fps["qt"], 1),
            "matplotlib fps (best)": round(fps_mpl, 1), "speed-up": round(ratio, 2),
            "target": f"≥ {TARGET:g}×", "met": "yes" if ratio >= TARGET else "NO",
            "vs Qt writer": round(fps["shipped"] / fps["qt"], 2), "same pixels": same,
            "PNG KB shipped / Qt": f"{kb['shipped']:.1f} / {kb['qt']:.1f}",
            "cores used": round(cores["shipped"], 2), "load": load,
        })
    return rows


if __name__ == "__main__":
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    for r in run():
        print(r)
