"""PNG export of 200 frames at 1024×1024: FD Studio's exporter against a plain matplotlib loop.

Issue 5 §4: frames per second of ``fdstudio.io.export.export_frames`` (QPainter,
antialiased, fill + outline, one fixed view; each frame drawn on the calling thread and
encoded by ``frame_render.png_encode`` — PNG's Up filter and zlib level 1, run-length —
in a pool of threads while the next frames are drawn; ``bench_png_sequence.py`` compares
it with Qt's libpng writer) against a plain matplotlib loop on the same frames (Agg backend,
1024×1024 pixels, the same fixed view, fill and outline), in two forms: one figure with
fixed limits reused (``ax.fill``, ``fig.savefig``, remove the patch, per frame) and a new
figure per frame (``plt.close`` after); the baseline is whichever is faster. Target: at
least 4×. A second row per N writes the same export's PNGs with Pillow instead
(``Image.fromarray(…).save(…, compress_level=1)``), to show the choice of writer.
The runs alternate (ours, Pillow, matplotlib, …) so all see the same machine; each
number is the median over the repeats. "cores used" is the export's CPU time over its
wall time (2.0 = two cores busy throughout); "load" is the 1-minute load average before
the row's runs (other work on the machine slows every column). ``BENCH_QUICK=1``: 40
frames, one repeat.
"""

from __future__ import annotations

import os
import shutil
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from fdstudio import core

TITLE = "Export: PNG sequence vs matplotlib"
QUICK = os.environ.get("BENCH_QUICK", "") not in ("", "0")
SIZE = 1024
TARGET = 4.0


def _frames(n: int, count: int) -> np.ndarray:
    a, b = core.match_pair(core.preset(f"star:5@{n}"), core.preset(f"heart@{n}"))
    return core.interpolate(a, b, count - 1, "hfs", law="linear", ratio=3.0)


def _ours(frames: np.ndarray, folder: Path) -> tuple[float, float]:
    """(wall seconds, CPU seconds) of one PNG-sequence export into ``folder``."""
    from fdstudio.io.export import ExportOptions, export_frames
    from fdstudio.io.frame_render import Style

    style = Style(width=SIZE, height=SIZE, margin=24, stroke_width=2.0, stroke="#1b1b1b",
                  fill="#f0a860", background="#ffffff")
    folder.mkdir(exist_ok=True)
    c0, t0 = time.process_time(), time.perf_counter()
    export_frames(frames, folder / "frame.png", "png", ExportOptions(style=style, overwrite=True))
    return time.perf_counter() - t0, time.process_time() - c0


def _pillow_write_png(img, target, alpha=True, level=1) -> None:
    """``render.write_png`` done by Pillow instead of Qt (for the comparison row)."""
    from PIL import Image

    from fdstudio.io import frame_render as render

    view, owner = render.qimage_pixels(img, alpha)
    Image.fromarray(view).save(target, format="PNG", compress_level=level)
    del view, owner


def _ours_with_pillow(frames: np.ndarray, folder: Path) -> tuple[float, float]:
    from fdstudio.io import frame_render as render

    saved = render.write_png
    render.write_png = _pillow_write_png
    try:
        return _ours(frames, folder)
    finally:
        render.write_png = saved


def _mpl_setup():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _limits(frames: np.ndarray):
    x0, x1 = float(frames.real.min()), float(frames.real.max())
    y0, y1 = float(frames.imag.min()), float(frames.imag.max())
    pad = 24 / (SIZE - 48) * max(x1 - x0, y1 - y0)
    return (x0 - pad, x1 + pad), (y0 - pad, y1 + pad)


def _mpl_reused(frames: np.ndarray, folder: Path) -> float:
    """One figure; per frame ``ax.fill`` the frame, ``savefig``, remove the patch."""
    plt = _mpl_setup()
    xl, yl = _limits(frames)
    fig = plt.figure(figsize=(SIZE / 100, SIZE / 100), dpi=100)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_axis_off()
    ax.set_xlim(*xl)
    ax.set_ylim(*yl)
    ax.set_aspect("equal")
    ax.set_autoscale_on(False)
    t0 = time.perf_counter()
    for q, z in enumerate(frames):
        patches = ax.fill(z.real, z.imag, facecolor="#f0a860", edgecolor="#1b1b1b",
                          linewidth=1.5)
        fig.savefig(folder / f"mpl_{q:04d}.png", dpi=100)
        for patch in patches:
            patch.remove()
    elapsed = time.perf_counter() - t0
    plt.close(fig)
    return elapsed


def _mpl_naive(frames: np.ndarray, folder: Path) -> float:
    plt = _mpl_setup()
    xl, yl = _limits(frames)
    t0 = time.perf_counter()
    for q, z in enumerate(frames):
        fig, ax = plt.subplots(figsize=(SIZE / 100, SIZE / 100), dpi=100)
        ax.fill(z.real, z.imag, facecolor="#f0a860", edgecolor="#1b1b1b", linewidth=1.5)
        ax.set_xlim(*xl)
        ax.set_ylim(*yl)
        ax.set_aspect("equal")
        ax.set_axis_off()
        fig.savefig(folder / f"naive_{q:04d}.png", dpi=100)
        plt.close(fig)
    return time.perf_counter() - t0


def _check(folder: Path) -> str:
    from PIL import Image

    ours = Image.open(folder / "qt" / "frame_0010.png")
    theirs = Image.open(folder / "mpl_0010.png")
    a = np.asarray(ours.convert("L")) < 250
    b = np.asarray(theirs.convert("L")) < 250
    iou = float((a & b).sum() / max((a | b).sum(), 1))
    return f"{ours.size[0]}×{ours.size[1]} vs {theirs.size[0]}×{theirs.size[1]}, ink IoU {iou:.2f}"


def _median_kb(folder: Path) -> float:
    return statistics.median(p.stat().st_size for p in folder.glob("frame_*.png")) / 1024


def _load() -> str:
    try:
        return f"{os.getloadavg()[0]:.2f}"
    except (AttributeError, OSError):  # pragma: no cover - not Unix
        return "?"


def run() -> list[dict]:
    count = 40 if QUICK else 200
    repeats = 1 if QUICK else 3
    rows = []
    for n in (256, 1024, 4096):
        frames = _frames(n, count)
        tmp = Path(tempfile.mkdtemp(prefix="fdstudio-bench-export-"))
        try:
            load = _load()
            runs: dict[str, list[tuple[float, float]]] = {"qt": [], "pillow": []}
            mpl, naive = [], []
            _ours(frames[:5], tmp / "warm")  # warm-up: Qt, thread pool
            for _ in range(repeats):
                runs["qt"].append(_ours(frames, tmp / "qt"))
                runs["pillow"].append(_ours_with_pillow(frames, tmp / "pillow"))
                mpl.append(_mpl_reused(frames, tmp))
                naive.append(_mpl_naive(frames, tmp))
            check = _check(tmp)
            kb = {k: _median_kb(tmp / k) for k in runs}
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        # the baseline is the faster of the two matplotlib loops
        fps_reused = count / statistics.median(mpl)
        fps_naive = count / statistics.median(naive)
        fps_mpl = max(fps_reused, fps_naive)
        writers = {"qt": "png_encode (Up filter, zlib RLE), level 1 — shipped",
                   "pillow": "Pillow, compress_level=1 — comparison"}
        for key, times in runs.items():
            wall = statistics.median(t for t, _ in times)
            cpu = statistics.median(c / t for t, c in times)
            fps = count / wall
            ratio = fps / fps_mpl
            rows.append({
                "N": n, "frames": count, "size": f"{SIZE}²", "PNG writer": writers[key],
                "fdstudio fps": round(fps, 1), "matplotlib fps (best)": round(fps_mpl, 1),
                "speed-up": round(ratio, 2), "target": f"≥ {TARGET:g}×",
                "met": "yes" if ratio >= TARGET else "NO",
                "mpl reused / new figure fps": f"{fps_reused:.1f} / {fps_naive:.1f}",
                "PNG KB (median)": round(kb[key], 1), "cores used": round(cpu, 2),
                "load": load, "check": check,
            })
    return rows


if __name__ == "__main__":
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    for r in run():
        print(r)
