"""The exporters in the writer registry: ``fdstudio export -o OUT.png|svg|gif|pdf``."""

from __future__ import annotations

import importlib

import numpy as np
import pytest
from PIL import Image

from fdstudio import core, io


@pytest.fixture(autouse=True)
def export_formats():
    """The exporters registered for each test, and the registry put back afterwards (the
    registry is process-wide; other tests see only what the CLI itself registers)."""
    saved = dict(io._WRITERS)
    from fdstudio.io import export_formats as module

    importlib.reload(module)  # (re-)registers its writers
    yield module
    io._WRITERS.clear()
    io._WRITERS.update(saved)


def frames(q: int = 5) -> np.ndarray:
    a, b = core.match_pair(core.preset("star:5"), core.preset("heart"))
    return core.interpolate(a, b, q, "hfs")


def test_registered_extensions():
    for ext in (".png", ".svg", ".gif", ".mp4", ".pdf"):
        assert ext in io.writer_extensions()
        assert io.writer_description(ext)
    # the vertex-data writers stay the CLI's own
    assert io.get_writer(".npz").__module__ == "fdstudio.io.vertex_data"


def test_png_sequence_through_the_registry(tmp_path):
    io.write_frames(tmp_path / "f.png", frames(5), options={"mode": "hfs", "width": 64,
                                                            "height": 48})
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [f"f_{q:04d}.png" for q in range(6)]
    assert Image.open(tmp_path / "f_0003.png").size == (64, 48)


def test_sheet_and_gif_and_pdf(tmp_path):
    io.write_frames(tmp_path / "s.sheet.png", frames(5), options={"width": 300})
    assert Image.open(tmp_path / "s.sheet.png").size[0] == 300
    io.write_frames(tmp_path / "a.gif", frames(5), options={"fps": 5, "width": 80, "height": 80})
    img = Image.open(tmp_path / "a.gif")
    assert img.n_frames == 6 and img.info["duration"] == 200
    io.write_frames(tmp_path / "s.pdf", frames(5))
    assert (tmp_path / "s.pdf").read_bytes().startswith(b"%PDF")
    io.write_frames(tmp_path / "s.sheet.svg", frames(5))
    assert (tmp_path / "s.sheet.svg").read_text().count("<g id=") == 6


def test_numbered_files_kept_unless_forced(tmp_path):
    keep = tmp_path / "f_0002.png"
    keep.write_bytes(b"precious")
    with pytest.raises(io.OutputExists):
        io.write_frames(tmp_path / "f.png", frames(4))
    assert keep.read_bytes() == b"precious"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f_0002.png"]
    io.write_frames(tmp_path / "f.png", frames(4), options={"force": True})
    assert keep.read_bytes() != b"precious"


def test_options_from_reads_drawing_choices(export_formats):
    o = export_formats.options_from({"mode": "cast", "Q": 19, "width": 320, "height": 200,
                                     "background": "none", "fill": "#ff0000", "fps": 25,
                                     "first": 2}, single_file=True)
    assert (o.style.width, o.style.height, o.style.background, o.style.fill) == (
        320, 200, "none", "#ff0000")
    assert o.fps == 25 and o.first == 2 and o.overwrite is True
    assert export_formats.options_from({}, single_file=False).overwrite is False


def test_cli_refusals_exit_2(tmp_path, capsys):
    cli = pytest.importorskip("fdstudio.cli")
    out = tmp_path / "a.gif"
    args = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs", "--frames", "4",
            "-o", str(out), "--quiet"]
    assert cli.run_cli(args) == 0
    assert Image.open(out).n_frames == 5
    before = out.read_bytes()
    assert cli.run_cli(args) == 2
    assert "exists" in capsys.readouterr().err
    assert out.read_bytes() == before
    assert cli.run_cli(args + ["--force"]) == 0
    seq = ["export", "--start", "star:5", "--end", "heart", "--mode", "hfs", "--frames", "4",
           "-o", str(tmp_path / "f.png"), "--quiet"]
    assert cli.run_cli(seq) == 0
    assert cli.run_cli(seq) == 2  # numbered frames exist
    assert "already exist" in capsys.readouterr().err
