"""`fdstudio export` writes images and animations through the same exporters as the GUI."""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageSequence

from fdstudio.cli import run_cli

BASE = ["export", "--start", "circle", "--end", "star:5", "--frames", "9", "-q"]


def test_gif_has_every_frame_at_the_asked_size(tmp_path):
    out = tmp_path / "m.gif"
    assert run_cli([*BASE, "--mode", "hfs", "-O", "size=160", "-o", str(out)]) == 0
    frames = [np.asarray(f.convert("L")) for f in ImageSequence.Iterator(Image.open(out))]
    assert len(frames) == 10
    assert all(f.shape == (160, 160) for f in frames)
    # the default style: a dark outline on white, nothing in the corners
    assert all(f[0, 0] == 255 and (f < 128).sum() > 100 for f in frames)
    assert not np.array_equal(frames[0], frames[-1])


def test_png_sequence_transparent_and_force(tmp_path, capsys):
    out = tmp_path / "f.png"
    args = [*BASE, "--mode", "cast", "--phases", "3,3,3", "-O", "width=120", "-O", "height=80",
            "-O", "background=none", "-o", str(out)]
    assert run_cli(args) == 0
    files = sorted(tmp_path.glob("f_*.png"))
    assert [p.name for p in files] == [f"f_{q:04d}.png" for q in range(10)]
    first = np.asarray(Image.open(files[0]).convert("RGBA"))
    assert first.shape == (80, 120, 4)
    assert first[0, 0, 3] == 0  # transparent background
    assert (first[..., 3] > 0).sum() > 50  # the outline is drawn
    before = files[0].stat().st_mtime_ns
    capsys.readouterr()
    assert run_cli(args) == 2  # the numbered files exist: refused without --force
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("fdstudio: error:") and "--force" in err[0]
    assert files[0].stat().st_mtime_ns == before
    assert run_cli([*args, "--force"]) == 0


def test_contact_sheet(tmp_path):
    out = tmp_path / "s.sheet.png"
    assert run_cli([*BASE, "--mode", "linear", "-o", str(out)]) == 0
    img = Image.open(out)
    assert img.width > 200 and img.height > 200
