"""Issue 24 §3: the largest request each budget accepts peaks under 2 GiB (slow).

Each case runs ``python -m fdstudio export …`` in a child process, one at a time, and
measures its peak resident memory: ``ru_maxrss`` of that child alone (``os.wait4``), and
for MP4, whose encoder is a second process alive at the same time, the sum of the
process tree's resident sizes sampled every 20 ms (psutil). The budgets are
:mod:`fdstudio.io.limits`; docs/robustness.md ("Output budgets") has the figures.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from fdstudio.io import limits
from fdstudio.io.formats import FORMATS

ROOT = Path(__file__).resolve().parents[2]
#: The target of issue 24: any accepted request peaks under this.
CEILING = 2 * 1024**3


def peak_of(args, tree: bool = False) -> tuple[int, str]:
    """(peak bytes, stderr) of ``fdstudio ARGS`` in a child process; asserts exit 0."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), QT_QPA_PLATFORM="offscreen")
    log = tempfile.TemporaryFile()  # not a pipe: a child that says much never blocks
    proc = subprocess.Popen([sys.executable, "-m", "fdstudio", *map(str, args)], cwd=ROOT,
                            env=env, stdout=subprocess.DEVNULL, stderr=log)
    sampled = 0
    root = None
    if tree:
        import psutil

        root = psutil.Process(proc.pid)
    while True:
        # os.wait4 (not Popen.poll, which would reap the child without its usage)
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG if tree else 0)
        if pid:
            break
        total = 0
        try:
            for p in [root, *root.children(recursive=True)]:
                try:
                    total += p.memory_info().rss
                except psutil.Error:
                    pass
        except psutil.Error:
            pass
        sampled = max(sampled, total)
        time.sleep(0.02)
    proc.returncode = os.waitstatus_to_exitcode(status)
    log.seek(0)
    err = log.read().decode()
    log.close()
    assert proc.returncode == 0, err
    return max(usage.ru_maxrss * 1024, sampled), err


def export(out, frames, *extra, mode="linear"):
    return ["export", "--start", "circle", "--end", "star:5", "--mode", mode, "--frames",
            frames, "-o", out, "--quiet", *extra]


SIDE = limits.MAX_SIDE
GIF_SIDE = int(limits.FRAME_PIXELS["gif"] ** 0.5)
MP4_SIDE = int(limits.FRAME_PIXELS["mp4"] ** 0.5)
N_MAX = limits.MAX_SAMPLES // 64  # Q = 63 at this N fills the sample budget exactly

CASES = {
    # images: the largest frame, the largest contact-sheet page, the largest sprite sheet
    "image: a 16384² PNG frame": ("f.png", export("{out}", "1", "-O", f"size={SIDE}",
                                                  "-O", "last=0")),
    "image: a 16384-wide contact sheet": ("s.sheet.png", export(
        "{out}", "99", "-O", f"width={SIDE}", "-O", "columns=12")),
    "image: a 16384² sprite sheet": ("s.sprites.png", export(
        "{out}", "15", "-O", f"size={(SIDE - 2) // 4 - 2}")),
    # animations: the largest GIF frame, streamed; Lottie at its budget
    "animation: GIF frames at 8192²": ("a.gif", export("{out}", "2", "-O", f"size={GIF_SIDE}")),
    "animation: Lottie at its budget": ("a.lottie.json", export(
        "{out}", "63", "--points", str(limits.TEXT_MAX_SAMPLES // 64))),
    # vertex data: frames and descriptors at the sample budget, the costliest modes
    "vertex data: polar at N = 262,144": ("v.npz", export("{out}", "63", "--points",
                                                         str(N_MAX), mode="polar")),
    "vertex data: cast at N = 262,144": ("v.npz", export("{out}", "63", "--points",
                                                        str(N_MAX), mode="cast")),
    "vertex data: 100,001 frames": ("v.npz", export(
        "{out}", "100000", "--points", str(limits.MAX_SAMPLES // 100_001), mode="polar")),
}


@pytest.mark.slow
@pytest.mark.parametrize("case", list(CASES))
def test_largest_accepted_request_peaks_under_2_gib(tmp_path, case):
    name, args = CASES[case]
    out = tmp_path / name
    peak, err = peak_of([str(out) if a == "{out}" else a for a in args])
    assert err == ""
    written = sorted(p.name for p in tmp_path.iterdir())
    assert written and not any(n.startswith(".fdstudio") for n in written), written
    assert peak < CEILING, f"{case}: peak {peak / 2**20:,.0f} MiB"


@pytest.mark.slow
@pytest.mark.skipif(FORMATS["mp4"].available() is not None, reason="no ffmpeg here")
def test_largest_mp4_peaks_under_2_gib_with_its_encoder(tmp_path):
    """Python and ffmpeg together (libx264's lookahead holds dozens of frames)."""
    out = tmp_path / "v.mp4"
    peak, err = peak_of(export(out, "59", "-O", f"size={MP4_SIDE}"), tree=True)
    assert err == "" and out.stat().st_size > 0
    assert peak < CEILING, f"peak {peak / 2**20:,.0f} MiB"


@pytest.mark.slow
def test_auto_at_its_budget_peaks_under_2_gib(tmp_path):
    """auto scores up to 60 candidates: at its own budget (2**18 samples)."""
    out = tmp_path / "a.npz"
    n = 4096
    peak, err = peak_of(export(out, str(limits.AUTO_MAX_SAMPLES // n - 1), "--points", str(n),
                               mode="auto"))
    assert out.is_file()
    assert peak < CEILING, f"peak {peak / 2**20:,.0f} MiB"


# -- the PNG encoder in bands (what keeps a 16384² frame at its QImage) ---------------------


@pytest.mark.parametrize("band", [1, 7 * 300 * 4, 64 * 300 * 4])
@pytest.mark.parametrize("background", ["#ffffff", None])
def test_png_bands_give_the_pixels_of_qts_writer(tmp_path, monkeypatch, band, background):
    """Bands of 1, 7 and 64 rows (and a file written band by band, as a frame past
    ``_BAND_BYTES`` is): the very pixels of Qt's own PNG writer, opaque and transparent."""
    import io

    import numpy as np
    from PIL import Image

    from fdstudio import core
    from fdstudio.io import frame_render as render

    monkeypatch.setattr(render, "_BAND_BYTES", band)
    monkeypatch.setattr(render, "_IDAT_BYTES", 4096)  # several IDAT chunks too
    z = core.interpolate(*core.match_pair(core.preset("star:5@512"), core.preset("heart")),
                         2, "hfs")
    st = render.Style(width=300, height=221, margin=8, background=background, fill="#ff8800")
    renderer = render.FrameRenderer(st, render.fit_view(z))
    img = renderer.render(z[1])
    path = tmp_path / "f.png"
    render.write_png(img, path, renderer.transparent)  # 300 × 221 is past the tiny band
    qts = np.asarray(Image.open(io.BytesIO(render.png_from_qimage_qt(img, renderer.transparent))))
    for data in (path.read_bytes(), render.png_from_qimage(img, renderer.transparent)):
        ours = Image.open(io.BytesIO(data))
        assert ours.size == (300, 221) and ours.mode == ("RGBA" if background is None else "RGB")
        np.testing.assert_array_equal(np.asarray(ours), qts)
    pixels = np.random.default_rng(7).integers(0, 256, (53, 41, 4), dtype=np.uint8)
    back = np.asarray(Image.open(io.BytesIO(render.png_encode(pixels, 6))))
    np.testing.assert_array_equal(back, pixels)
